//! The complete seed-001 run (15 windshields) and the run without windshields, as whole processes
//! (`railcosim run <scenario> --fmu-dir <units> -q`): what a user waits for, start-up included.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};

/// The workspace's units packaged once (release builds) into the bench's scratch folder.
fn units() -> PathBuf {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bench-units");
    let options = railcosim::package::PackageOptions {
        units: ["bridge", "vehicle", "windshield"].map(String::from).to_vec(),
        out: out.clone(),
        ..railcosim::package::PackageOptions::default()
    };
    railcosim::package::package_units(&options).unwrap();
    out
}

/// One run of `scenario`; panics (fails the bench) if it does not succeed.
fn run(scenario: &str, units: &Path, out: &Path) {
    let status = Command::new(env!("CARGO_BIN_EXE_railcosim"))
        .args(["run", scenario, "-q", "--fmu-dir"])
        .arg(units)
        .arg("--out-dir")
        .arg(out)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .status()
        .unwrap();
    assert!(status.success(), "railcosim run {scenario} failed");
}

fn bench(c: &mut Criterion) {
    let units = units();
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bench-seed001");
    let mut g = c.benchmark_group("seed001_whole_process");
    g.sample_size(10).measurement_time(Duration::from_secs(60));
    g.bench_function("seed001 (15 windshields)", |b| {
        b.iter(|| run("seed001", &units, &out))
    });
    g.bench_function("seed001 without windshields", |b| {
        b.iter(|| run("benches/scenarios/seed001-nowindshields.toml", &units, &out))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
