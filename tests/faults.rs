//! Numerical faults seen from the command line (issue 6, item 6): a unit that answers NaN with
//! fmi2OK (the foreign C fixture, mode 6) and a diverging coupling iteration are detected, reported
//! with time and cause, and stop the run — or, with `--on-fault continue`, are reported and gone past.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::path::Path;
use std::process::Output;

use railcosim::report::table::ResultTable;
use railcosim::system::System;

use common::{error_line, railcosim, stderr};

fn run_nan_unit(dir: &Path, extra: &[&str]) -> (Output, ResultTable) {
    let csv = dir.join("out.csv");
    let mut args = vec![
        "run",
        common::faulty().to_str().unwrap(),
        "--set",
        "faulty.mode=6",
        "--stop",
        "1",
        "--step",
        "0.01",
        "-q",
        "-o",
        csv.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    let out = railcosim(&args);
    let table = ResultTable::read(&csv).unwrap();
    (out, table)
}

#[test]
fn a_nan_output_with_fmi2ok_stops_the_run_at_its_time() {
    for isolate in [false, true] {
        let dir = common::scratch(&format!("fault-nan-stop-{isolate}"));
        let extra: &[&str] = if isolate { &["--isolate"] } else { &[] };
        let (out, table) = run_nan_unit(&dir, extra);
        assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
        let line = error_line(&out);
        assert!(line.contains("faulty.x = NaN (not finite)"), "{line}");
        let x = &table.get("faulty.x").unwrap().values;
        // The row where the value appeared is recorded, and the message names its time.
        let last = *table.time.last().unwrap();
        assert!(x.last().unwrap().is_nan());
        assert!(x[..x.len() - 1].iter().all(|v| v.is_finite()));
        assert!((last - 0.51).abs() < 1e-9, "stopped at {last}");
        assert!(line.contains(&format!("at t = {last} s")), "{line}");
        assert!(
            line.contains(&format!("{} rows kept", table.time.len())),
            "{line}"
        );
    }
}

#[test]
fn a_nan_output_is_reported_once_and_counted_with_on_fault_continue() {
    let dir = common::scratch("fault-nan-continue");
    let (out, table) = run_nan_unit(&dir, &["--on-fault", "continue"]);
    let text = stderr(&out);
    assert!(out.status.success(), "{text}");
    let warnings: Vec<&str> = text.lines().filter(|l| l.contains("faulty.x = NaN")).collect();
    assert_eq!(warnings.len(), 1, "{text}");
    assert!(warnings[0].contains("at t = 0.51"), "{}", warnings[0]);
    let x = &table.get("faulty.x").unwrap().values;
    assert_eq!(table.time.len(), 101);
    let bad = x.iter().filter(|v| v.is_nan()).count();
    assert_eq!(bad, 50, "t = 0.51 … 1.0");
    assert!(
        text.contains(&format!("{bad} numerical faults were gone past")),
        "{text}"
    );
}

fn diverging_pair(dir: &Path) -> std::path::PathBuf {
    let folder = &common::oscillator().0;
    let system = System::builder("stiff")
        .component("left", folder)
        .component("right", folder)
        .parameter("left.x0", 1.0)
        .parameter("left.c", 1.0)
        .parameter("right.c", 2.0)
        .parameter("right.kc", 100.0)
        .parameter("right.dc", 100.0)
        .parameter("left.linear_inputs", true)
        .parameter("right.linear_inputs", true)
        .connect("right.F_out", "left.F_in")
        .connect("left.x", "right.x_in")
        .connect("left.v", "right.v_in")
        .experiment(0.0, 0.5, 0.05)
        .build()
        .unwrap();
    let ssd = dir.join("stiff.ssd");
    railcosim::ssp::write_ssd(&system, &ssd, None).unwrap();
    ssd
}

#[test]
fn a_diverging_iteration_stops_the_run_or_is_stepped_explicitly() {
    let dir = common::scratch("fault-diverging");
    let ssd = diverging_pair(&dir);
    let csv = dir.join("out.csv");
    let base = [
        "run",
        ssd.to_str().unwrap(),
        "--algorithm",
        "iterative",
        "--relaxation",
        "3",
        "--max-iterations",
        "200",
        "-q",
        "-o",
        csv.to_str().unwrap(),
    ];
    let out = railcosim(&base);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    let line = error_line(&out);
    assert!(
        line.contains("at t = 0 s: the coupling iteration diverges"),
        "{line}"
    );
    assert!(line.contains("1 rows kept"), "{line}");

    let mut lenient = base.to_vec();
    lenient.extend(["--on-fault", "continue"]);
    let out = railcosim(&lenient);
    let text = stderr(&out);
    assert!(out.status.success(), "{text}");
    assert!(
        text.contains("the coupling iteration diverges") && text.contains("taking this step explicitly"),
        "{text}"
    );
    assert!(text.contains("10 numerical faults were gone past"), "{text}");
    let fallen = ResultTable::read(&csv).unwrap();

    let explicit_csv = dir.join("explicit.csv");
    let out = railcosim(&[
        "run",
        ssd.to_str().unwrap(),
        "--algorithm",
        "gauss-seidel",
        "-q",
        "-o",
        explicit_csv.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let explicit = ResultTable::read(&explicit_csv).unwrap();
    assert_eq!(fallen.time, explicit.time);
    for (a, b) in fallen.series.iter().zip(&explicit.series) {
        assert_eq!(a.values, b.values, "{}", a.name);
    }
}
