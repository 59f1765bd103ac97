//! FMPy validates the packaged windshield FMU and simulates it to the same outputs as the Rust model.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod support;

use std::path::PathBuf;
use std::process::Command;

use fmi2_export::{Environment, NoLog, Unit};
use railcosim::package::{package_units, PackageOptions};
use windshield::variables::vr;
use windshield::Windshield;

/// The Python with FMPy: `$RAILCOSIM_PYTHON`, else the workspace's `.venv` (made by scripts/test.sh).
fn python() -> PathBuf {
    let p = std::env::var_os("RAILCOSIM_PYTHON")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../../.venv/bin/python")));
    assert!(
        p.exists(),
        "no Python with FMPy at {}: run scripts/test.sh (it creates .venv with FMPy) or set RAILCOSIM_PYTHON",
        p.display()
    );
    p
}

#[test]
fn fmpy_validates_and_simulates_like_the_rust_model() {
    let out = tempfile::tempdir().unwrap();
    let library_dir = support::library_path().parent().unwrap().to_path_buf();
    let options = PackageOptions {
        out: out.path().to_path_buf(),
        units: vec!["windshield".into()],
        build: false,
        library_dir: Some(library_dir),
        ..PackageOptions::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
    };
    let fmus = package_units(&options).unwrap();
    let csv = out.path().join("fmpy.csv");
    let (stop, step) = (0.5, 1e-3);
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fmpy_simulate.py");
    let status = Command::new(python())
        .args([
            script,
            fmus[0].to_str().unwrap(),
            csv.to_str().unwrap(),
            &stop.to_string(),
            &step.to_string(),
        ])
        .status()
        .unwrap();
    assert!(
        status.success(),
        "FMPy validation or simulation failed ({status})"
    );

    let text = std::fs::read_to_string(&csv).unwrap();
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 501, "FMPy records t = 0 and every step");

    // The same experiment on the Rust-side model: inputs set at each communication point.
    let mut w = Windshield::default();
    w.params.integrator = "exact".into();
    let env = Environment {
        resource_dir: Some(support::resources()),
        ..Environment::default()
    };
    let set_inputs = |w: &mut Windshield, t: f64| {
        for k in 1..=20u32 {
            w.set_real(
                vr::P_IN + k,
                150.0 * (2.0 * std::f64::consts::PI * 13.0 * t + k as f64).sin(),
            )
            .unwrap();
        }
    };
    set_inputs(&mut w, 0.0);
    w.initialize(&env, &NoLog).unwrap();
    let outputs: Vec<u32> = (1..=12).map(|j| vr::MP_W + j).chain([vr::FY]).collect();
    let mut worst: f64 = 0.0;
    let mut scale: f64 = 0.0;
    for (n, row) in rows.iter().enumerate() {
        let t = n as f64 * step;
        assert!((row[0] - t).abs() < 1e-12, "time column {} vs {t}", row[0]);
        if n > 0 {
            w.do_step(t - step, step, &NoLog).unwrap();
        }
        for (r, got) in outputs.iter().zip(&row[1..]) {
            let want = w.get_real(*r).unwrap();
            worst = worst.max((got - want).abs() / want.abs().max(1e-9));
            scale = scale.max(want.abs());
        }
        set_inputs(&mut w, t);
    }
    assert!(scale > 1e-5, "trivial response");
    // numpy's and Rust's sin() may differ by an ulp in the input pressures; nothing else differs.
    assert!(
        worst < 1e-9,
        "FMPy vs Rust model: worst relative difference {worst}"
    );
}
