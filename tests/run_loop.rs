//! The run loop and the coupling algorithms on foreign units whose answers are known by hand: the
//! Modelica Reference FMU `Feedthrough` (every output equals its input, `tests/fixtures/reference-fmus`)
//! and the C fixture `faulty` (x = t; fmi2Discard on request, `tests/fixtures/faulty.c`). Library
//! calls, no CLI and no Python: the counts, times and statuses of [`RunSummary`] against hand
//! computations.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;
#[path = "support/reference_fmus.rs"]
mod reference;

use std::path::{Path, PathBuf};

use railcosim::algorithm::{
    run, Algorithm, Coupled, Iterative, IterativeOptions, Jacobi, Observer, OnFault, RunError, RunSettings,
    RunSummary, StepStats,
};
use railcosim::record::Table;
use railcosim::system::System;

fn settings(start: f64, stop: f64, step: f64, on_fault: OnFault) -> RunSettings {
    RunSettings {
        start,
        stop,
        step,
        tolerance: None,
        logging: false,
        isolate: false,
        on_fault,
    }
}

/// Runs `system` recording `columns`; the summary (or the error) and the rows observed.
fn simulate(
    system: &System,
    algorithm: &mut dyn Algorithm,
    settings: &RunSettings,
    columns: &[&str],
) -> (Result<RunSummary, RunError>, Table) {
    let resolved = system.resolve().unwrap();
    let mut table = Table::new(columns);
    let summary = run(&resolved, algorithm, settings, &mut table, &mut |_, _| {});
    (summary, table)
}

fn feedthrough() -> PathBuf {
    reference::build("Feedthrough")
}

/// A Boolean, an Integer and a Real output of one Feedthrough reach the inputs of a second one: its
/// outputs equal the first one's inputs (true, 7, 3.25) at every communication point.
#[test]
fn boolean_integer_and_real_connections_carry_their_values() {
    let fmu = feedthrough();
    let system = System::builder("chain")
        .component("a", &fmu)
        .component("b", &fmu)
        .parameter("a.Boolean_input", true)
        .parameter("a.Int32_input", 7)
        .parameter("a.Float64_continuous_input", 3.25)
        .connect("a.Boolean_output", "b.Boolean_input")
        .connect("a.Int32_output", "b.Int32_input")
        .connect("a.Float64_continuous_output", "b.Float64_continuous_input")
        .build()
        .unwrap();
    let columns = [
        "b.Boolean_output",
        "b.Int32_output",
        "b.Float64_continuous_output",
    ];
    let (summary, table) = simulate(
        &system,
        &mut Jacobi::default(),
        &settings(0.0, 1.0, 0.25, OnFault::Stop),
        &columns,
    );
    assert_eq!(summary.unwrap().steps, 4);
    assert_eq!(table.rows.len(), 5);
    for (t, row) in table.time.iter().zip(&table.rows) {
        assert_eq!(row, &[1.0, 7.0, 3.25], "at t = {t} s");
    }
}

/// A run whose stop time is its start time takes no step and ends where it started (t = 2 s), the
/// one point observed as the last.
#[test]
fn a_run_of_no_step_ends_at_its_start_time() {
    let system = System::builder("one")
        .component("a", feedthrough())
        .build()
        .unwrap();
    let (summary, table) = simulate(
        &system,
        &mut Jacobi::default(),
        &settings(2.0, 2.0, 0.1, OnFault::Stop),
        &["a.Float64_continuous_output"],
    );
    let summary = summary.unwrap();
    assert_eq!((summary.steps, summary.end_time), (0, 2.0));
    assert!(summary.iterations.is_empty());
    assert_eq!(table.time, [2.0]);
}

/// A NaN input passed through is a non-finite output at every point: with `OnFault::Continue` the
/// run goes on and counts one fault per point — 5 for 0 … 1 s by 0.25 s (the start and 4 steps);
/// with `OnFault::Stop` it stops at the start.
#[test]
fn non_finite_outputs_are_counted_at_every_point_or_stop_the_run() {
    let system = System::builder("nan")
        .component("a", feedthrough())
        .parameter("a.Float64_continuous_input", f64::NAN)
        .build()
        .unwrap();
    let columns = ["a.Float64_continuous_output"];
    let (summary, table) = simulate(
        &system,
        &mut Jacobi::default(),
        &settings(0.0, 1.0, 0.25, OnFault::Continue),
        &columns,
    );
    let summary = summary.unwrap();
    assert_eq!((summary.steps, summary.faults), (4, 5));
    assert_eq!(table.rows.len(), 5);
    assert!(table.rows.iter().all(|r| r[0].is_nan()));

    let (error, table) = simulate(
        &system,
        &mut Jacobi::default(),
        &settings(0.0, 1.0, 0.25, OnFault::Stop),
        &columns,
    );
    let error = error.unwrap_err();
    assert!(
        matches!(&error, RunError::NonFinite { time, component, .. } if *time == 0.0 && component == "a"),
        "{error}"
    );
    assert_eq!(table.rows.len(), 1, "the start point is recorded");
}

/// Records every observation: (n, t, last, value of the one observed variable).
struct Points {
    unit: usize,
    vr: u32,
    slot: usize,
    seen: Vec<(u64, f64, bool, f64)>,
}

impl Observer for Points {
    fn attach(&mut self, _: &railcosim::system::Resolved, coupled: &mut Coupled) -> Result<(), RunError> {
        self.slot = coupled.observe(self.unit, railcosim::fmi2::BaseType::Real, self.vr);
        Ok(())
    }
    fn observe(
        &mut self,
        n: u64,
        t: f64,
        last: bool,
        coupled: &Coupled,
        _: &StepStats,
    ) -> Result<(), RunError> {
        let x = coupled.value(self.unit, railcosim::fmi2::BaseType::Real, self.slot);
        self.seen.push((n, t, last, x));
        Ok(())
    }
}

/// faulty.c mode 8 from t = 0.5 s with h = 0.1 s: the step from 0.5 s reaches 0.55 s, answers
/// fmi2Discard and asks to end the simulation. The run ends cleanly after 6 steps at 0.55 s, named
/// by the unit, and the last point (n = 6, flagged last) shows x = t = 0.55 read after the discard.
#[test]
fn a_discard_asking_to_terminate_ends_the_run_at_the_last_successful_time() {
    let system = System::builder("discard")
        .component("faulty", common::faulty())
        .parameter("faulty.mode", 8)
        .build()
        .unwrap();
    let resolved = system.resolve().unwrap();
    let mut points = Points {
        unit: 0,
        vr: 0,
        slot: 0,
        seen: Vec::new(),
    };
    let summary = run(
        &resolved,
        &mut Jacobi::default(),
        &settings(0.0, 1.0, 0.1, OnFault::Stop),
        &mut points,
        &mut |_, _| {},
    )
    .unwrap();
    assert_eq!(summary.steps, 6);
    assert!((summary.end_time - 0.55).abs() < 1e-12, "{}", summary.end_time);
    assert_eq!(summary.terminated_by.as_deref(), Some("faulty"));
    assert_eq!(summary.iterations.len(), 6);
    assert_eq!(points.seen.len(), 7, "{:?}", points.seen);
    for (i, &(n, t, last, x)) in points.seen.iter().enumerate() {
        let want = if i == 6 { 0.55 } else { 0.1 * i as f64 };
        assert_eq!((n, last), (i as u64, i == 6), "{:?}", points.seen);
        assert!(
            (t - want).abs() < 1e-12 && (x - want).abs() < 1e-12,
            "{:?}",
            points.seen
        );
    }
}

/// A copy of the unit at `fmu` (a `.fmu` built by `reference::build`, unpacked beside it) that does
/// not declare canGetAndSetFMUstate.
fn without_state(fmu: &Path, name: &str) -> PathBuf {
    let folder = fmu.with_extension("");
    let copy = common::scratch(name).join("unit");
    let mut stack = vec![folder.clone()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            let to = copy.join(path.strip_prefix(&folder).unwrap());
            if path.is_dir() {
                std::fs::create_dir_all(&to).unwrap();
                stack.push(path);
            } else {
                std::fs::create_dir_all(to.parent().unwrap()).unwrap();
                std::fs::copy(&path, &to).unwrap();
            }
        }
    }
    let xml = copy.join("modelDescription.xml");
    let text = std::fs::read_to_string(&xml).unwrap();
    assert!(text.contains("canGetAndSetFMUstate=\"true\""));
    std::fs::write(
        &xml,
        text.replace("canGetAndSetFMUstate=\"true\"", "canGetAndSetFMUstate=\"false\""),
    )
    .unwrap();
    copy
}

/// Iterative coupling rolls its units back, so it refuses a unit that cannot save its state — in
/// the whole system and in a coupling group that holds it — and accepts it outside the group.
#[test]
fn iterative_coupling_refuses_a_unit_that_cannot_save_its_state() {
    let stateless = without_state(&feedthrough(), "stateless");
    let system = System::builder("pair")
        .component("plain", &stateless)
        .component("saving", feedthrough())
        .connect(
            "plain.Float64_continuous_output",
            "saving.Float64_continuous_input",
        )
        .connect(
            "saving.Float64_continuous_output",
            "plain.Float64_continuous_input",
        )
        .build()
        .unwrap();
    for group in [vec![], vec![0], vec![0, 1]] {
        let mut iterative = Iterative::new(IterativeOptions {
            group: group.clone(),
            ..IterativeOptions::default()
        });
        let (error, _) = simulate(
            &system,
            &mut iterative,
            &settings(0.0, 0.1, 0.05, OnFault::Stop),
            &[],
        );
        let error = error.unwrap_err();
        assert!(
            matches!(&error, RunError::Settings(m) if m.contains("\"plain\" does not declare canGetAndSetFMUstate")),
            "group {group:?}: {error}"
        );
    }
    let mut iterative = Iterative::new(IterativeOptions {
        group: vec![1],
        ..IterativeOptions::default()
    });
    let (summary, _) = simulate(
        &system,
        &mut iterative,
        &settings(0.0, 0.1, 0.05, OnFault::Stop),
        &[],
    );
    assert_eq!(summary.unwrap().steps, 2, "outside the group it only steps");
}

/// Two Feedthroughs in a loop, b's output entering a as factor·y + offset.
fn feedthrough_loop(factor: f64, offset: f64) -> System {
    let fmu = feedthrough();
    let mut system = System::builder("loop")
        .component("a", &fmu)
        .component("b", &fmu)
        .connect("a.Float64_continuous_output", "b.Float64_continuous_input")
        .connect("b.Float64_continuous_output", "a.Float64_continuous_input")
        .build()
        .unwrap();
    system.connections[1].transformation.factor = factor;
    system.connections[1].transformation.offset = offset;
    system
}

/// Two Feedthroughs in a loop, b's output entering a as 2·y + 1: one Gauss–Seidel sweep maps the
/// guess g to 2g + 1, so the change r = g + 1 of the iterated value doubles exactly from sweep to
/// sweep (the relaxed guess g + r = 2g + 1 has change 2r). With the divergence factor 10⁶ the 21st
/// sweep is the first whose change exceeds 10⁶ times the first (2²⁰ > 10⁶ > 2¹⁹): Stop reports 21
/// sweeps and a growth of exactly 2²⁰; Continue takes each step explicitly after them (22 unit
/// steps, one fault and one unconverged step each), the explicit sweep giving y(t + h) = 2y(t) + 1
/// from y(0) = 1: 1, 3, 7, 15, 31.
#[test]
fn a_diverging_iteration_is_detected_at_the_sweep_that_exceeds_the_divergence_factor() {
    let system = feedthrough_loop(2.0, 1.0);
    let (error, _) = simulate(
        &system,
        &mut Iterative::new(IterativeOptions::default()),
        &settings(0.0, 0.4, 0.1, OnFault::Stop),
        &[],
    );
    let error = error.unwrap_err();
    let RunError::Diverged {
        time,
        iterations,
        first,
        last,
    } = error
    else {
        panic!("expected a diverging iteration, got {error}");
    };
    assert_eq!((time, iterations), (0.0, 21));
    assert_eq!(last, first * f64::from(1u32 << 20), "{first} → {last}");

    let lenient = IterativeOptions {
        on_divergence: OnFault::Continue,
        ..IterativeOptions::default()
    };
    let (summary, table) = simulate(
        &system,
        &mut Iterative::new(lenient),
        &settings(0.0, 0.4, 0.1, OnFault::Continue),
        &["b.Float64_continuous_output"],
    );
    let summary = summary.unwrap();
    assert_eq!(summary.iterations, [22, 22, 22, 22]);
    assert_eq!((summary.faults, summary.not_converged), (4, 4));
    assert_eq!(
        table.column("b.Float64_continuous_output").unwrap(),
        [1.0, 3.0, 7.0, 15.0, 31.0]
    );
}

/// A coupled value that becomes non-finite is never taken as converged: with the return link's
/// offset +∞ the change ∞ − g scales to ∞/∞ = NaN, which must count as not converged (not be dropped
/// by a maximum) and end the step as a divergence at its first sweep (non-finite outputs at the
/// communication points are gone past, so the iteration's own test is what is checked).
#[test]
fn a_non_finite_coupled_value_is_a_divergence_not_convergence() {
    let system = feedthrough_loop(1.0, f64::INFINITY);
    let (error, _) = simulate(
        &system,
        &mut Iterative::new(IterativeOptions::default()),
        &settings(0.0, 0.2, 0.1, OnFault::Continue),
        &[],
    );
    match error {
        Err(RunError::Diverged { time, iterations, .. }) => {
            assert_eq!((time, iterations), (0.0, 1));
        }
        Err(e) => panic!("expected a divergence at the first sweep, got {e}"),
        Ok(_) => panic!("a run with an infinite coupled value must not succeed"),
    }
}

/// The rows a recorder keeps in memory for the report are the table its CSV reads back as, exactly:
/// VanDerPol's states (many different magnitudes), a Feedthrough's Real, Integer and Boolean values
/// (and Enumeration) values at extreme magnitudes and −0, the iterations column, every third row.
#[test]
fn a_recorders_kept_table_equals_its_csv_read_back() {
    use railcosim::record::Recorder;
    use railcosim::report::table::ResultTable;
    let system = System::builder("kept")
        .component("vdp", reference::build("VanDerPol"))
        .component("f", feedthrough())
        .parameter("f.Float64_continuous_input", -0.0)
        .parameter("f.Float64_discrete_input", 3.25e20)
        .parameter("f.Int32_input", -7)
        .parameter("f.Boolean_input", true)
        .build()
        .unwrap();
    let resolved = system.resolve().unwrap();
    let dir = common::scratch("kept_table");
    let path = dir.join("kept.csv");
    let file = std::fs::File::create(&path).unwrap();
    let mut recorder = Recorder::new(
        std::io::BufWriter::new(file),
        vec!["vdp.x*".into(), "f.*_output".into()],
        3,
    )
    .with_iterations(true)
    .keep_table(true);
    let mut algorithm = Jacobi::default();
    let summary = run(
        &resolved,
        &mut algorithm,
        &settings(0.0, 2.0, 0.01, OnFault::Stop),
        &mut recorder,
        &mut |_, _| {},
    )
    .unwrap();
    assert_eq!(summary.steps, 200);
    let kept = recorder.take_table().unwrap();
    assert!(
        recorder.take_table().is_none(),
        "the kept rows are handed over once"
    );
    drop(recorder);
    let read = ResultTable::read(&path).unwrap();
    // Rows 0, 3, …, 198 and the last (200): 68 rows; iterations, x0, x1 and the five outputs.
    assert_eq!(read.time.len(), 68);
    assert_eq!(read.series.len(), 8);
    assert!(read
        .get("f.Float64_discrete_output")
        .unwrap()
        .values
        .iter()
        .all(|&v| v == 3.25e20));
    assert_eq!(kept, read);
    let zero = &kept.get("f.Float64_continuous_output").unwrap().values;
    assert!(
        zero.iter().all(|v| v.to_bits() == (-0.0f64).to_bits()),
        "−0 survives both ways"
    );
}
