//! Which thread steps a unit under Jacobi coupling: with `threads` > 1 the units step on the pool the
//! algorithm starts in `prepare` (threads named `railcosim-jacobi-<i>`), sequentially on the caller's
//! thread. Seen through the units' log messages, which the master's logger callback passes to the
//! `log` crate on the thread of the FMI call (`src/fmi2/callbacks.rs`); this binary installs a
//! logger of its own, so it holds this one test.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::sync::Mutex;

use railcosim::algorithm::{run, Discard, Jacobi, OnFault, RunError, RunSettings};
use railcosim::system::System;

/// (thread name, message) of every record of the `fmu` target.
static SEEN: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, record: &log::Record) {
        if record.target() == "fmu" {
            let thread = std::thread::current().name().unwrap_or("").to_string();
            SEEN.lock().unwrap().push((thread, record.args().to_string()));
        }
    }
    fn flush(&self) {}
}

/// The threads that logged faulty.c's mode-1 message ("failing with fmi2Error") in a Jacobi run of
/// two such units on `threads` threads (the run fails at t = 0.5 s).
fn failing_threads(threads: usize) -> Vec<String> {
    let folder = common::faulty();
    let system = System::builder("pair")
        .component("one", folder)
        .component("two", folder)
        .parameter("one.mode", 1)
        .parameter("two.mode", 1)
        .build()
        .unwrap();
    let resolved = system.resolve().unwrap();
    SEEN.lock().unwrap().clear();
    let settings = RunSettings {
        start: 0.0,
        stop: 1.0,
        step: 0.1,
        tolerance: None,
        logging: false,
        isolate: false,
        on_fault: OnFault::Stop,
    };
    let error = run(
        &resolved,
        &mut Jacobi::with_threads(threads),
        &settings,
        &mut Discard,
        &mut |_, _| {},
    )
    .unwrap_err();
    assert!(
        matches!(&error, RunError::Unit { time, .. } if (*time - 0.5).abs() < 1e-12),
        "{error}"
    );
    SEEN.lock()
        .unwrap()
        .iter()
        .filter(|(_, m)| m.contains("failing with fmi2Error"))
        .map(|(t, _)| t.clone())
        .collect()
}

/// Parallel Jacobi steps the units on its own named pool threads, sequential Jacobi on the calling
/// thread (reference: `Jacobi::prepare` names its threads `railcosim-jacobi-<i>`).
#[test]
fn parallel_jacobi_steps_the_units_on_its_pool_and_sequential_jacobi_on_the_caller() {
    log::set_boxed_logger(Box::new(Capture)).unwrap();
    log::set_max_level(log::LevelFilter::Trace);
    let caller = std::thread::current().name().unwrap_or("").to_string();

    let parallel = failing_threads(2);
    assert!(!parallel.is_empty(), "the failing unit logged its message");
    assert!(
        parallel.iter().all(|t| t.starts_with("railcosim-jacobi-")),
        "{parallel:?}"
    );

    let sequential = failing_threads(1);
    assert_eq!(
        sequential,
        [caller],
        "the first unit fails, the second is not stepped"
    );
}
