//! A 16-car train (64 wheelsets, CRH2-like axle layout) crossing the default 10-span bridge at
//! 200 km/h: 13 s of simulated time in 1 ms steps, full FE and mode superposition.
//! Run: `cargo bench -p bridge --bench crossing` (criterion, 10 samples per case); the first lines
//! printed give one timed run per case with its real-time factor.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::time::{Duration, Instant};

use bridge::model::Parameters;
use bridge::Bridge;
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use fmi2_export::Environment;

const SPEED: f64 = 200.0 / 3.6;
const DT: f64 = 1e-3;
const T_END: f64 = 13.0;

/// Wheelset offsets behind the train front: car c of 25 m, bogie centres 17.5 m apart, 2.5 m wheelbase.
fn offsets() -> Vec<(f64, f64)> {
    let formation = "MTMTTMTMMTMTTMTM";
    let mut v = Vec::new();
    for (c, kind) in formation.chars().enumerate() {
        let front = 25.0 * c as f64 + 2.5;
        let axle = if kind == 'M' { -135e3 } else { -120e3 };
        for off in [0.0, 2.5, 17.5, 20.0] {
            v.push((front + off, axle));
        }
    }
    v
}

fn setup(n_modes: i32) -> Bridge {
    let mut b = Bridge::with_params(Parameters {
        n_modes,
        ..Parameters::default()
    });
    for (k, (off, _)) in offsets().iter().enumerate() {
        b.inputs.x[k] = -off;
    }
    b.init(&Environment::default()).unwrap();
    b
}

fn crossing(mut b: Bridge) -> f64 {
    let loads = offsets();
    let steps = (T_END / DT).round() as usize;
    let mut peak: f64 = 0.0;
    for i in 1..=steps {
        let t = i as f64 * DT;
        for (k, (off, fz)) in loads.iter().enumerate() {
            b.inputs.x[k] = SPEED * t - off;
            b.inputs.fz[k] = *fz;
        }
        b.advance(t).unwrap();
        peak = peak.max(b.outputs.mid[5][1].abs());
    }
    peak
}

fn bench(c: &mut Criterion) {
    for (name, n_modes) in [("full FE", 0), ("modal 100", 100)] {
        let t0 = Instant::now();
        let b = setup(n_modes);
        let init = t0.elapsed();
        let t1 = Instant::now();
        let peak = crossing(b.clone());
        let wall = t1.elapsed().as_secs_f64();
        println!(
            "{name}: {} DOF, initialisation {:.3} s, 13 s crossing in {wall:.3} s wall = real-time factor {:.2} (span 6 midspan |dz|max {:.3} mm)",
            b.model().map_or(0, |m| m.n_dof()),
            init.as_secs_f64(),
            T_END / wall,
            1e3 * peak
        );
        let mut g = c.benchmark_group("crossing");
        g.sample_size(10)
            .warm_up_time(Duration::from_millis(100))
            .measurement_time(Duration::from_secs(1));
        g.bench_function(name, |bch| {
            bch.iter_batched(|| b.clone(), crossing, BatchSize::LargeInput)
        });
        g.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
