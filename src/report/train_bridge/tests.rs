//! Tests of the seed 001 report and comparison on constructed runs with known answers.

#![allow(clippy::unwrap_used)]
use super::*;
use crate::report::safety::Role;
use crate::report::table::Series;
use std::f64::consts::PI;

/// A 16-car run with known answers; `k` scales the wind-driven parts.
fn synthetic(k: f64, gangways: bool) -> ResultTable {
    let n = 4000;
    let dt = 1e-3;
    let time: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let mut series = Vec::new();
    let mut push = |name: String, values: Vec<f64>| {
        series.push(Series {
            name,
            unit: None,
            values,
        })
    };
    let ramp = |last: f64| -> Vec<f64> { (0..n).map(|i| last * i as f64 / (n - 1) as f64).collect() };
    let sine = |a: f64, f: f64| -> Vec<f64> { time.iter().map(|t| a * (2.0 * PI * f * t).sin()).collect() };
    for i in 1..=16 {
        let c = i as f64;
        push(format!("train.car[{i}].Q_max"), ramp(k * (10_000.0 + 500.0 * c)));
        push(format!("train.car[{i}].derailment_max"), ramp(k * 0.01 * c));
        push(format!("train.car[{i}].offload_max"), ramp(k * 0.2));
        push(format!("train.car[{i}].overturning_max"), ramp(k * 0.3));
        push(format!("train.car[{i}].ay"), sine(0.1, 4.0));
        push(format!("train.car[{i}].az"), sine(0.1 * k, 10.0));
    }
    push(format!("{B138}.ay"), sine(0.25 * k, 5.1));
    push(format!("{B138}.az"), sine(0.6, 5.1));
    push(format!("{B138}.dy"), sine(0.75e-3 * k, 0.5));
    push(format!("{B138}.dz"), sine(2e-3, 0.5));
    if gangways {
        for j in 1..=15 {
            push(format!("gangway{j}.mp[6].w"), sine(1e-3 * j as f64, 12.0));
            push(format!("gangway{j}.mp[10].w"), sine(0.5e-3 * j as f64, 12.0));
        }
    }
    ResultTable { time, series }
}

fn info(scenario: &str) -> RunInfo {
    RunInfo {
        scenario: scenario.into(),
        formation: "MTMTTMTMMTMTTMTM".into(),
        wall_s: 12.5,
        steps: 4000,
        iterations_mean: 2.4,
        algorithm: "iterative".into(),
    }
}

#[test]
fn report_and_comparison_of_constructed_runs() {
    let dir = tempfile::tempdir().unwrap();
    // RAILCOSIM_REPORT_KEEP=<folder> keeps the pages for looking at them.
    let root =
        std::env::var_os("RAILCOSIM_REPORT_KEEP").map_or(dir.path().to_path_buf(), std::path::PathBuf::from);
    let (bd, od, cd) = (root.join("b"), root.join("o"), root.join("b"));
    let bt = synthetic(1.0, true);
    let ot = synthetic(2.0, false);
    let b = report(&bd, &bt, &info("seed001")).unwrap();
    let o = report(&od, &ot, &info("seed001-nobarrier")).unwrap();
    assert!(b.barrier && !o.barrier);
    // Running maxima: the last value. Car 8 (middle): 10 000 + 4 000 N = 14 kN, Q/P 0.08.
    let mid = &b.cars[7];
    assert_eq!(
        (mid.role, mid.q_max_kn, mid.derailment),
        (Role::Middle, 14.0, 0.08)
    );
    // Sperling: ay 0.1 m/s² at 4 Hz lateral 2.008274; az 0.1 m/s² at 10 Hz vertical 1.631226.
    assert!((mid.sperling_lateral - 2.008274).abs() < 1e-5);
    assert!((mid.sperling_vertical - 1.631226).abs() < 1e-5);
    assert!((b.bridge.b138.dy_max_mm - 0.75).abs() < 1e-6);
    assert_eq!(b.windshields.len(), 15);
    assert!((b.windshields[14].mp6_w_max_mm - 15.0).abs() < 1e-2);
    assert!(o.windshields.is_empty());

    // summary.json holds exactly the agreed keys.
    let j: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(bd.join("summary.json")).unwrap()).unwrap();
    let keys: Vec<&str> = j.as_object().unwrap().keys().map(|k| k.as_str()).collect();
    assert_eq!(keys.len(), 4);
    for k in ["cars", "bridge", "windshields", "run"] {
        assert!(keys.contains(&k), "{k}");
    }
    let car: Vec<&str> = j["cars"][0]
        .as_object()
        .unwrap()
        .keys()
        .map(|k| k.as_str())
        .collect();
    assert_eq!(car.len(), 10, "{car:?}");
    assert_eq!(j["cars"][0]["role"], "head");
    assert_eq!(j["cars"][15]["role"], "tail");
    assert_eq!(j["cars"][7]["Q_max_kN"], 14.0);
    assert!(j["bridge"]["B138"]["dy_max_mm"].is_number());
    assert_eq!(j["run"]["steps"], 4000);
    assert_eq!(j["run"]["algorithm"], "iterative");

    // summary.md: Table 3 rows with the seed's numbers beside ours.
    let md = std::fs::read_to_string(bd.join("summary.md")).unwrap();
    assert!(md.contains("| head (car 1, M) | 10.50 (18.29) |"), "{md}");
    assert!(md.contains("| middle (car 8, M) | 14.00 (16.14) |"));
    assert!(md.contains("0.750"));
    let md = std::fs::read_to_string(od.join("summary.md")).unwrap();
    // Without barrier the seed's value is derived: 18.29 / (1 − 0.435) = 32.37.
    assert!(md.contains("21.00 (32.37)"), "{md}");
    assert!(md.contains("no windshield"));

    let files = compare(&cd, &b, &bt, &o, &ot).unwrap();
    assert!(files.iter().all(|f| f.is_file()), "{files:?}");
    let cmp = std::fs::read_to_string(cd.join("comparison.md")).unwrap();
    // Q of car 1: 10.5 kN with, 21 kN without → 50.0 % (seed 43.5 %).
    assert!(cmp.contains("| head (car 1) | 50.0 % (43.5 %) |"), "{cmp}");
    assert!(cmp.contains("(30.2 %)") && cmp.contains("(4.3 %)"));

    // The page: well-formed, both sections, every linked figure exists, nothing external.
    for d in [&bd, &od] {
        let page = d.join("report.html");
        html::check_page(&page).unwrap();
        let text = std::fs::read_to_string(&page).unwrap();
        assert!(text.matches("<svg").count() >= 10);
    }
    let text = std::fs::read_to_string(cd.join("report.html")).unwrap();
    let names: Vec<String> = html::read_sections(&text).into_iter().map(|s| s.0).collect();
    assert_eq!(names, ["scenario", "comparison"]);
    // Regenerating keeps one comparison section.
    compare(&cd, &b, &bt, &o, &ot).unwrap();
    let text = std::fs::read_to_string(cd.join("report.html")).unwrap();
    assert_eq!(html::read_sections(&text).len(), 2);
    assert!(text.contains("<title>railcosim — seed001</title>"));
}

#[test]
fn missing_columns_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let mut t = synthetic(1.0, false);
    t.series.retain(|s| s.name != format!("{B138}.dz"));
    let e = report(dir.path(), &t, &info("seed001")).unwrap_err();
    assert!(e.contains("bridge.span[6].mid.dz"), "{e}");
}
