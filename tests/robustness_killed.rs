//! Killed runs: `railcosim run` stopped by SIGKILL leaves a CSV whose every line is a complete row;
//! stopped by SIGINT (Ctrl-C) it also stops cleanly at the next communication point, frees its units
//! and says where it stopped. See `docs/robustness.md`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::os::unix::process::ExitStatusExt;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

/// Starts a long windshield run (600 s of simulated time, every output recorded) writing `csv`.
fn long_run(csv: &Path) -> Child {
    Command::new(common::railcosim_bin())
        .args([
            "run",
            common::windshield().to_str().unwrap(),
            "--stop",
            "600",
            "-q",
            "-o",
            csv.to_str().unwrap(),
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// Waits until the run has written some rows (at most 20 s), then another `extra`.
fn wait_for_rows(csv: &Path, extra: Duration) {
    let began = Instant::now();
    while began.elapsed() < Duration::from_secs(20) {
        if std::fs::read(csv)
            .map(|b| b.iter().filter(|&&c| c == b'\n').count() > 20)
            .unwrap_or(false)
        {
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    std::thread::sleep(extra);
}

/// Every newline-terminated line has the header's column count of numbers and times increase; an
/// unterminated tail (Linux may cut a multi-page write(2) when SIGKILL arrives) is a strict prefix of a
/// row, which readers skip (`railcosim::report::table::ResultTable` does). Returns (rows, last time).
fn check_complete_rows(csv: &Path) -> (usize, f64) {
    let text = std::fs::read_to_string(csv).unwrap();
    let complete = &text[..text.rfind('\n').map_or(0, |i| i + 1)];
    let tail = &text[complete.len()..];
    let columns_in_header = text.lines().next().unwrap().split(',').count();
    assert!(
        tail.split(',').count() <= columns_in_header,
        "the unterminated tail is longer than a row: {tail:?}"
    );
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .from_reader(complete.as_bytes());
    let columns = reader.headers().unwrap().len();
    assert!(
        columns > 10,
        "expected every output recorded, got {columns} columns"
    );
    let mut rows = 0;
    let mut last = f64::NEG_INFINITY;
    for (n, record) in reader.records().enumerate() {
        let record = record.unwrap();
        assert_eq!(
            record.len(),
            columns,
            "row {n} has {} of {columns} fields",
            record.len()
        );
        for field in record.iter() {
            let x: f64 = field
                .parse()
                .unwrap_or_else(|_| panic!("row {n}: {field:?} is no number"));
            assert!(x.is_finite(), "row {n}: {field}");
        }
        let t: f64 = record[0].parse().unwrap();
        assert!(t > last, "row {n}: time {t} after {last}");
        last = t;
        rows += 1;
    }
    (rows, last)
}

#[test]
fn a_run_killed_with_sigkill_leaves_only_complete_rows() {
    let dir = common::scratch("robustness-sigkill");
    let csv = dir.join("killed.csv");
    let mut child = long_run(&csv);
    wait_for_rows(&csv, Duration::from_millis(1000));
    child.kill().unwrap();
    let status = child.wait().unwrap();
    assert_eq!(
        status.signal(),
        Some(9),
        "the run should have been killed mid-way: {status:?}"
    );
    let (rows, last) = check_complete_rows(&csv);
    assert!(rows > 20, "only {rows} rows");
    println!("SIGKILL: {rows} complete rows up to t = {last} s, no torn line");
}

#[test]
fn a_run_interrupted_with_sigint_leaves_only_complete_rows() {
    let dir = common::scratch("robustness-sigint");
    let csv = dir.join("interrupted.csv");
    let mut child = long_run(&csv);
    wait_for_rows(&csv, Duration::from_millis(1000));
    let kill = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let began = Instant::now();
    let status = loop {
        if let Some(s) = child.try_wait().unwrap() {
            break s;
        }
        if began.elapsed() > Duration::from_secs(10) {
            child.kill().unwrap();
            panic!("the run did not stop within 10 s of SIGINT");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let (rows, last) = check_complete_rows(&csv);
    assert!(rows > 20, "only {rows} rows");
    // A clean stop: an ordinary exit (not death by the signal) with one line saying where.
    assert_eq!(
        status.signal(),
        None,
        "ended by the signal instead of stopping: {status:?}"
    );
    assert_eq!(status.code(), Some(1), "{status:?}");
    let mut stderr = String::new();
    std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut stderr).unwrap();
    assert!(stderr.contains("interrupted at t = "), "stderr: {stderr}");
    let said: f64 = stderr
        .split("interrupted at t = ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap();
    // The CSV ends at the communication point the master names.
    assert!((said - last).abs() < 1e-9, "said t = {said}, last row t = {last}");
    println!(
        "SIGINT: exit {status:?}, {rows} complete rows up to t = {last} s, stderr: {}",
        stderr.trim()
    );
}
