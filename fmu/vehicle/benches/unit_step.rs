//! One macro step of the vehicle unit as a master drives it (issue 12): set the 8 track inputs of
//! each of the 64 wheelsets through `Unit::set_real`, `do_step` 1 ms, read the 4 wheel–rail forces
//! of every wheelset and the 32 car-body accelerations; and an FMU-state save + restore (the `Clone`
//! the glue's fmi2Get/SetFMUstate do). The default 16-car train, 20 m/s crosswind, German low
//! irregularity, 4 s into the run.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use fmi2_export::{Environment, NoLog, Unit};
use vehicle::model::Parameters;
use vehicle::Vehicle;

/// Value references (modelDescription/vehicle.xml): track inputs 1000 + 100·c + k (dy, dz, rx, vy,
/// vz, wx, sy, sz), wheelset forces 2000 + 100·c + k (x, Fy, Fz, Mx), car accelerations 3200/3300 + i.
const TRACK: u32 = 1000;
const FORCES: u32 = 2000;
const CAR_AY: u32 = 3200;

/// A small track motion that changes with time, as a bridge would give.
fn set_track(v: &mut Vehicle, t: f64) {
    for k in 1..=64u32 {
        let phase = 0.1 * f64::from(k) + 30.0 * t;
        for c in 0..8u32 {
            let scale = [1e-4, 5e-4, 1e-5, 1e-3, 5e-3, 1e-4, 1e-5, 1e-4][c as usize];
            v.set_real(TRACK + 100 * c + k, scale * (phase + f64::from(c)).sin())
                .unwrap();
        }
    }
}

fn macro_step(v: &mut Vehicle, t: f64) -> f64 {
    set_track(v, t + 1e-3);
    v.do_step(t, 1e-3, &NoLog).unwrap();
    let mut acc = 0.0;
    for k in 1..=64 {
        for c in 0..4 {
            acc += v.get_real(FORCES + 100 * c + k).unwrap();
        }
    }
    for i in 1..=16 {
        acc += v.get_real(CAR_AY + i).unwrap() + v.get_real(CAR_AY + 100 + i).unwrap();
    }
    acc
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("vehicle_unit");
    g.sample_size(10);
    let mut v = Vehicle::with_params(Parameters {
        wind_speed: 20.0,
        ..Parameters::default()
    });
    let env = Environment {
        stop_time: Some(13.0),
        ..Environment::default()
    };
    v.init(&env, &NoLog).unwrap();
    let mut t = 0.0;
    while t < 4.0 - 1e-9 {
        macro_step(&mut v, t);
        t += 1e-3;
    }
    g.bench_function("macro step (64 wheelsets in, forces out)", |b| {
        b.iter_batched(|| v.clone(), |mut v| macro_step(&mut v, t), BatchSize::SmallInput)
    });
    g.bench_function("state save + restore", |b| {
        let mut snapshot = v.clone();
        let mut unit = v.clone();
        b.iter(|| {
            snapshot = unit.clone();
            unit = snapshot.clone();
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
