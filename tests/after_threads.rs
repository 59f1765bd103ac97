//! Which thread steps the units outside the iterated group: with `threads` > 1 and no connection
//! between them they step on the pool `Iterative::prepare` starts (threads `railcosim-after-<i>`);
//! when one feeds another, in order on the caller's thread. Seen through the units' log messages (the
//! master's logger callback passes them to the `log` crate on the thread of the FMI call); this
//! binary installs a logger of its own, so it holds this one test.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::sync::Mutex;

use railcosim::algorithm::{run, Discard, Iterative, IterativeOptions, OnFault, RunSettings};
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

/// The threads that logged faulty.c's mode-1 message in an iterative run of the pair a, b (the
/// group) and c, d (after it, both failing at t = 0.5 s) on `threads` threads; `chained` connects
/// c's output to d's input.
fn failing_threads(threads: usize, chained: bool) -> Vec<String> {
    let folder = common::faulty();
    let mut b = System::builder("four");
    for (name, mode) in [("a", 0), ("b", 0), ("c", 1), ("d", 1)] {
        b = b.component(name, folder).parameter(&format!("{name}.mode"), mode);
    }
    b = b
        .connect("a.x", "b.u")
        .connect("b.x", "a.u")
        .connect("a.x", "c.u");
    b = if chained {
        b.connect("c.x", "d.u")
    } else {
        b.connect("b.x", "d.u")
    };
    let resolved = b.build().unwrap().resolve().unwrap();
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
    let mut algorithm = Iterative::new(IterativeOptions {
        group: vec![0, 1],
        ..IterativeOptions::default()
    })
    .with_threads(threads);
    run(&resolved, &mut algorithm, &settings, &mut Discard, &mut |_, _| {}).unwrap_err();
    SEEN.lock()
        .unwrap()
        .iter()
        .filter(|(_, m)| m.contains("failing with fmi2Error"))
        .map(|(t, _)| t.clone())
        .collect()
}

/// Independent units after the group step on the named pool threads; chained ones, or one thread,
/// step in order on the caller (reference: `Iterative::after_pool` names its threads
/// `railcosim-after-<i>`; in order, c fails first and d is not stepped).
#[test]
fn units_after_the_group_step_on_the_pool_unless_one_feeds_another() {
    log::set_boxed_logger(Box::new(Capture)).unwrap();
    log::set_max_level(log::LevelFilter::Trace);
    let caller = std::thread::current().name().unwrap_or("").to_string();

    let parallel = failing_threads(2, false);
    assert!(!parallel.is_empty(), "a failing unit logged its message");
    assert!(
        parallel.iter().all(|t| t.starts_with("railcosim-after-")),
        "{parallel:?}"
    );

    assert_eq!(
        failing_threads(2, true),
        [caller.clone()],
        "chained: in order on the caller"
    );
    assert_eq!(
        failing_threads(1, false),
        [caller],
        "one thread: in order on the caller"
    );
}
