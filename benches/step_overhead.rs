//! The master's per-step overhead: a chain of trivial units (the oscillator fixture) with ~500
//! connected variables, one Jacobi macro step (gather, set, fmi2DoStep, get) per iteration.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

#[path = "../tests/common/mod.rs"]
mod common;

use criterion::{criterion_group, criterion_main, Criterion};
use railcosim::algorithm::{Algorithm, Coupled, GaussSeidel, Jacobi};
use railcosim::system::System;

fn chain(units: usize) -> railcosim::system::Resolved {
    let folder = &common::oscillator().0;
    let mut b = System::builder("chain");
    for i in 0..units {
        b = b
            .component(&format!("u{i}"), folder)
            .parameter(&format!("u{i}.kc"), 1.0);
    }
    for i in 0..units {
        let prev = (i + units - 1) % units;
        let next = (i + 1) % units;
        b = b
            .connect(&format!("u{prev}.x"), &format!("u{i}.x_in"))
            .connect(&format!("u{prev}.v"), &format!("u{i}.v_in"))
            .connect(&format!("u{next}.F_out"), &format!("u{i}.F_in"));
    }
    b.build().unwrap().resolve().unwrap()
}

fn bench(c: &mut Criterion) {
    let resolved = chain(167);
    println!(
        "{} units, {} connections",
        resolved.components.len(),
        resolved.links.len()
    );
    for (name, mut algorithm) in [
        ("jacobi", Box::new(Jacobi::default()) as Box<dyn Algorithm>),
        ("jacobi on 2 threads", Box::new(Jacobi::with_threads(2))),
        ("gauss-seidel", Box::new(GaussSeidel::default())),
    ] {
        let mut coupled = Coupled::instantiate(&resolved, false).unwrap();
        coupled.initialize(&resolved, 0.0, None, None).unwrap();
        algorithm.prepare(&mut coupled).unwrap();
        let mut n = 0u64;
        c.bench_function(&format!("{name} step, 167 units, 501 connections"), |b| {
            b.iter(|| {
                #[allow(clippy::cast_precision_loss)]
                let t = n as f64 * 1e-3;
                algorithm.step(&mut coupled, t, 1e-3).unwrap();
                n += 1;
            });
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
