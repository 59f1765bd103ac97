//! The 16-car CRH2 train alone on rigid track at 200 km/h: 13 s of simulated time in 1 ms
//! communication steps (German low irregularity; with and without 20 m/s crosswind and buffeting).
//! Run: `cargo bench -p vehicle --bench run` (criterion, 10 samples per case); the first lines printed
//! give one timed run per case with its real-time factor.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::{Duration, Instant};

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use fmi2_export::{Environment, NoLog};
use vehicle::model::Parameters;
use vehicle::Vehicle;

const DT: f64 = 1e-3;
const T_END: f64 = 13.0;

fn setup(wind_speed: f64) -> Vehicle {
    let mut v = Vehicle::with_params(Parameters {
        wind_speed,
        ..Parameters::default()
    });
    let env = Environment {
        stop_time: Some(T_END),
        ..Environment::default()
    };
    v.init(&env, &NoLog).unwrap();
    v
}

fn run(mut v: Vehicle) -> f64 {
    let n = (T_END / DT).round() as usize;
    for s in 1..=n {
        v.advance(s as f64 * DT, &NoLog).unwrap();
    }
    v.model().unwrap().outputs().safety[0].q_max
}

fn bench(c: &mut Criterion) {
    for (name, u) in [("no wind", 0.0), ("U = 20 m/s, buffeting", 20.0)] {
        let t = Instant::now();
        let q = run(setup(u));
        let wall = t.elapsed().as_secs_f64();
        println!(
            "vehicle, 16 cars, {name}: 13 s in 1 ms steps took {wall:.3} s wall (real-time factor {:.1}), head car Q_max {:.2} kN",
            T_END / wall,
            q / 1e3
        );
    }
    let mut g = c.benchmark_group("vehicle_16_cars_13s_1ms");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.bench_function("rigid_track_no_wind", |b| {
        b.iter_batched(|| setup(0.0), run, BatchSize::LargeInput)
    });
    g.bench_function("rigid_track_wind_20", |b| {
        b.iter_batched(|| setup(20.0), run, BatchSize::LargeInput)
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
