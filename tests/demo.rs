//! The main job end to end on a short run: packaging, the two-gangway system, results and report.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use railcosim::demo::{windshield_seed, DemoOptions};
use railcosim::report::table::ResultTable;

#[test]
fn demo_writes_results_summary_and_plots() {
    let out = tempfile::tempdir().unwrap();
    let fmu_out = tempfile::tempdir().unwrap();
    let mut options = DemoOptions {
        out: out.path().to_path_buf(),
        stop: 0.5,
        ..DemoOptions::default()
    };
    options.package.out = fmu_out.path().to_path_buf();
    let report = windshield_seed(&options).unwrap();
    let table = ResultTable::read(&report.results).unwrap();
    assert_eq!(table.time.len(), 501, "t = 0 and 500 steps of 1 ms");
    assert!((table.time[500] - 0.5).abs() < 1e-12);
    for c in ["gangway1", "gangway2"] {
        assert!(table.get(&format!("{c}.mp[6].w")).is_some());
        assert!(table.get(&format!("{c}.left.q[1]")).is_some());
    }
    // The two gangways see different (position-dependent, seeded) loads.
    let a = &table.get("gangway1.mp[6].w").unwrap().values;
    let b = &table.get("gangway2.mp[6].w").unwrap().values;
    assert!(a.iter().zip(b).any(|(x, y)| x != y));
    let summary = std::fs::read_to_string(&report.summary).unwrap();
    assert!(summary.contains("| 12 | right |") && summary.contains("16.74 s"));
    for p in &report.plots {
        let svg = std::fs::read_to_string(p).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("polyline"),
            "{}",
            p.display()
        );
    }
    // The system file the demo wrote runs again through the SSP reader.
    let system = railcosim::ssp::read(&out.path().join("windshield_seed.ssd")).unwrap();
    assert_eq!(system.components.len(), 2);
}
