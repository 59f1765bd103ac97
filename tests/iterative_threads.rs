//! The iterative algorithm's units outside the iterated group stepped on several threads
//! (`Iterative::with_threads`): the values are bit for bit those of stepping them in order — also
//! where one of them takes an input from another (the later one still steps after it) — and a unit
//! failing on a worker thread stops the run with the error stepping in order gives.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use railcosim::algorithm::{run, GaussSeidel, Iterative, IterativeOptions, OnFault, RunError, RunSettings};
use railcosim::record::Table;
use railcosim::system::System;

/// Two masses coupled by a spring (`left` gets the force, `right` the displacement and velocity),
/// and probes p1 … p4: oscillators whose base (x_in, v_in) follows the given sources, p1's force
/// acting back on the right mass one step late.
fn system(bases: [&str; 4], extra: &[(&str, &str)], fail: &[(&str, f64)]) -> System {
    let fmu = &common::oscillator().0;
    let mut b = System::builder("probed")
        .component("left", fmu)
        .component("right", fmu)
        .parameter("left.k", 39.48)
        .parameter("left.x0", 1.0)
        .parameter("right.k", 39.48)
        .parameter("right.kc", 157.9)
        .parameter("left.linear_inputs", true)
        .parameter("right.linear_inputs", true)
        .connect("right.F_out", "left.F_in")
        .connect("left.x", "right.x_in")
        .connect("left.v", "right.v_in")
        .connect("p1.F_out", "right.F_in");
    for (i, base) in bases.iter().enumerate() {
        let p = format!("p{}", i + 1);
        #[allow(clippy::cast_precision_loss)]
        let k = 60.0 + 25.0 * i as f64;
        b = b
            .component(&p, fmu)
            .parameter(&format!("{p}.k"), k)
            .parameter(&format!("{p}.kc"), 20.0)
            .parameter(&format!("{p}.dc"), 0.5)
            .connect(&format!("{base}.x"), &format!("{p}.x_in"))
            .connect(&format!("{base}.v"), &format!("{p}.v_in"));
    }
    for (from, to) in extra {
        b = b.connect(from, to);
    }
    for (unit, at) in fail {
        b = b.parameter(&format!("{unit}.fail_at"), *at);
    }
    b.build().unwrap()
}

const COLUMNS: [&str; 6] = ["left.x", "right.x", "p1.x", "p2.x", "p3.x", "p4.x"];

fn settings() -> RunSettings {
    RunSettings {
        start: 0.0,
        stop: 0.5,
        step: 1e-3,
        tolerance: None,
        logging: false,
        isolate: false,
        on_fault: OnFault::Stop,
    }
}

fn options(group: Vec<usize>) -> IterativeOptions {
    IterativeOptions {
        atol: 1e-12,
        rtol: 1e-10,
        group,
        ..IterativeOptions::default()
    }
}

/// The recorded columns (as bits) of a run, and its error if it stopped.
fn simulate(
    system: &System,
    algorithm: &mut dyn railcosim::algorithm::Algorithm,
) -> (Vec<Vec<u64>>, Option<String>) {
    let resolved = system.resolve().unwrap();
    let mut table = Table::new(&COLUMNS);
    let result = run(&resolved, algorithm, &settings(), &mut table, &mut |_, _| {});
    let error = result.err().map(|e| {
        assert!(matches!(e, RunError::Unit { .. }), "{e}");
        e.to_string()
    });
    let columns = COLUMNS
        .iter()
        .map(|c| table.column(c).unwrap().iter().map(|v| v.to_bits()).collect())
        .collect();
    (columns, error)
}

fn iterative(group: Vec<usize>, threads: usize) -> Iterative {
    Iterative::new(options(group)).with_threads(threads)
}

/// No probe takes an input from another: all four step at once on 2 or 3 threads, with the values of
/// stepping them in order (bit for bit); with the left mass alone iterated (the right mass stepping
/// after it too) that is the Gauss–Seidel step in the system's order, the independent reference.
#[test]
fn units_after_the_group_step_in_parallel_with_the_values_of_stepping_them_in_order() {
    let s = system(["left", "right", "left", "right"], &[], &[]);
    let (in_order, error) = simulate(&s, &mut iterative(vec![0, 1], 1));
    assert!(error.is_none());
    for c in &in_order[2..] {
        assert!(
            c.iter().any(|&b| f64::from_bits(b).abs() > 1e-3),
            "the probes move"
        );
    }
    assert_eq!(simulate(&s, &mut Iterative::new(options(vec![0, 1]))).0, in_order);
    for threads in [2, 3, 8] {
        assert_eq!(
            simulate(&s, &mut iterative(vec![0, 1], threads)).0,
            in_order,
            "{threads} threads"
        );
    }
    let gauss_seidel = simulate(&s, &mut GaussSeidel::default()).0;
    assert_eq!(simulate(&s, &mut iterative(vec![0], 2)).0, gauss_seidel);
    assert_eq!(simulate(&s, &mut iterative(vec![0], 1)).0, gauss_seidel);
}

/// p2 follows p1 and p4 follows p2 (after → after), p1's force input comes from p3 (later in the
/// order: its value of the last step): the later units still step after the ones they read, and
/// the values are those of Gauss–Seidel in the system's order with the left mass iterated alone
/// (stages [right, p1], [p2, p3], [p4]), and of one thread with both masses iterated.
#[test]
fn a_unit_fed_by_another_unit_after_the_group_still_steps_after_it() {
    let s = system(["left", "p1", "left", "p2"], &[("p3.F_out", "p1.F_in")], &[]);
    let gauss_seidel = simulate(&s, &mut GaussSeidel::default()).0;
    for threads in [1, 2, 3] {
        assert_eq!(
            simulate(&s, &mut iterative(vec![0], threads)).0,
            gauss_seidel,
            "{threads} threads"
        );
    }
    let in_order = simulate(&s, &mut iterative(vec![0, 1], 1)).0;
    assert_eq!(simulate(&s, &mut iterative(vec![0, 1], 2)).0, in_order);
    // The chain matters: stepping p2 from p1's value of the last step would differ.
    let lagged = system(["left", "left", "left", "left"], &[("p3.F_out", "p1.F_in")], &[]);
    assert_ne!(simulate(&lagged, &mut iterative(vec![0, 1], 1)).0[3], in_order[3]);
}

/// Units failing on worker threads: the run stops with the error of the first failing one in order,
/// as stepping in order does, after the same recorded steps.
#[test]
fn a_unit_failing_on_a_worker_thread_stops_the_run_with_the_error_in_order() {
    for (fail, first) in [
        (&[("p4", 0.25)][..], "p4"),
        (&[("p2", 0.25), ("p4", 0.25)], "p2"),
        (&[("p3", 0.3), ("p4", 0.25)], "p4"),
    ] {
        let s = system(["left", "right", "left", "right"], &[], fail);
        let (in_order, error) = simulate(&s, &mut iterative(vec![0, 1], 1));
        let error = error.expect("the run fails");
        assert!(error.contains(&format!("{first}: fmi2DoStep")), "{error}");
        for threads in [2, 4] {
            assert_eq!(
                simulate(&s, &mut iterative(vec![0, 1], threads)),
                (in_order.clone(), Some(error.clone())),
                "{threads} threads, failing {fail:?}"
            );
        }
    }
}
