//! The command line: `run` and `info`, and one clear `error:` line (never a panic) for bad input.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use railcosim::system::System;

use common::{error_line as one_error_line, railcosim};

#[test]
fn info_shows_the_variable_table() {
    let out = railcosim(&["info", common::oscillator().1.to_str().unwrap()]);
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("16 variables"), "{text}");
    let line = text.lines().find(|l| l.starts_with("F_out ")).unwrap();
    for word in ["output", "continuous", "Real", "N"] {
        assert!(line.contains(word), "{line}");
    }
    assert!(
        text.lines()
            .any(|l| l.starts_with("k ") && l.contains("parameter") && l.contains("N/m")),
        "{text}"
    );
}

#[test]
fn a_unit_failing_mid_run_stops_the_run_and_keeps_the_rows() {
    let dir = common::scratch("cli-fail");
    let folder = &common::oscillator().0;
    let system = System::builder("failing")
        .component("a", folder)
        .component("b", folder)
        .parameter("a.x0", 1.0)
        .parameter("b.fail_at", 0.0505)
        .connect("a.x", "b.x_in")
        .experiment(0.0, 1.0, 0.01)
        .build()
        .unwrap();
    let ssd = dir.join("failing.ssd");
    railcosim::ssp::write_ssd(&system, &ssd, None).unwrap();
    let csv = dir.join("out.csv");
    let out = railcosim(&["run", ssd.to_str().unwrap(), "-o", csv.to_str().unwrap(), "-q"]);
    let line = one_error_line(&out);
    assert!(
        line.contains("at t = 0.05 s: b: fmi2DoStep returned fmi2Error"),
        "{line}"
    );
    assert!(line.contains("fixture failure requested at t = 0.0505"), "{line}");
    assert!(line.contains("6 rows kept"), "{line}");
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 7, "{text}");
    assert!(lines[0].starts_with("time [s],a.x [m]"), "{}", lines[0]);
    assert!(lines[6].starts_with("0.05,"), "{}", lines[6]);
    assert!(text.ends_with('\n'));
}

#[test]
fn bad_systems_give_one_clear_error_line() {
    let dir = common::scratch("cli-bad");
    let folder = &common::oscillator().0;
    let write = |name: &str, system: &System| {
        let path = dir.join(name);
        railcosim::ssp::write_ssd(system, &path, None).unwrap();
        path.to_str().unwrap().to_string()
    };
    let base = || System::builder("s").component("a", folder).component("b", folder);
    let cases = [
        (
            write(
                "unknown.ssd",
                &base().connect("a.nope", "b.x_in").build().unwrap(),
            ),
            "unknown variable \"nope\"",
        ),
        (
            write("causality.ssd", &base().connect("a.x", "b.v").build().unwrap()),
            "has causality output; a connection ends at an input",
        ),
        (
            write(
                "twice.ssd",
                &base()
                    .connect("a.x", "b.x_in")
                    .connect("a.v", "b.x_in")
                    .build()
                    .unwrap(),
            ),
            "is already fed by \"a.x\"",
        ),
        (
            write(
                "type.ssd",
                &base().connect("a.linear_inputs", "b.x_in").build().unwrap(),
            ),
            "type mismatch",
        ),
        (
            write("param.ssd", &base().parameter("a.x", 1.0).build().unwrap()),
            "cannot be given a start value",
        ),
    ];
    for (path, expected) in &cases {
        let line = one_error_line(&railcosim(&[
            "run",
            path,
            "-o",
            dir.join("x.csv").to_str().unwrap(),
        ]));
        assert!(line.contains(expected), "{line}");
        assert!(line.contains(path.as_str()), "the error names the file: {line}");
    }
    let malformed = dir.join("malformed.ssd");
    std::fs::write(&malformed, "<ssd:SystemStructureDescription version=\"1.0\" name=\"s\">\n<ssd:System name=\"s\">\n</ssd:Elements>").unwrap();
    let line = one_error_line(&railcosim(&["run", malformed.to_str().unwrap()]));
    assert!(
        line.contains("malformed XML") && line.contains("line 3"),
        "{line}"
    );
    let line = one_error_line(&railcosim(&["info", dir.join("missing.fmu").to_str().unwrap()]));
    assert!(line.contains("missing.fmu: cannot open"), "{line}");
    let line = one_error_line(&railcosim(&[
        "run",
        cases[0].0.as_str(),
        "--algorithm",
        "iterative",
        "--stop",
        "-1",
    ]));
    assert!(!line.is_empty());
}

/// Two oscillators coupled by a force and a displacement (0.1 s at 0.01 s), named `name`.
fn oscillator_pair_system(name: &str) -> System {
    let folder = &common::oscillator().0;
    System::builder(name)
        .component("left", folder)
        .component("right", folder)
        .parameter("left.x0", 1.0)
        .parameter("right.kc", 10.0)
        .connect("right.F_out", "left.F_in")
        .connect("left.x", "right.x_in")
        .experiment(0.0, 0.1, 0.01)
        .build()
        .unwrap()
}

/// The oscillator pair written as `pair.ssd` in `dir`.
fn oscillator_pair(dir: &std::path::Path) -> std::path::PathBuf {
    let ssd = dir.join("pair.ssd");
    railcosim::ssp::write_ssd(&oscillator_pair_system("pair"), &ssd, None).unwrap();
    ssd
}

#[test]
fn run_records_selected_variables_every_nth_step_with_iterations() {
    let dir = common::scratch("cli-run");
    let ssd = oscillator_pair(&dir);
    let csv = dir.join("pair.csv");
    let out = railcosim(&[
        "run",
        ssd.to_str().unwrap(),
        "--algorithm",
        "iterative",
        "--aitken",
        "--record",
        "left.x*",
        "--record",
        "*.F_out",
        "--every",
        "3",
        "--record-iterations",
        "-o",
        csv.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let summary = String::from_utf8_lossy(&out.stderr);
    assert!(
        summary.contains("10 steps of 0.01 s with iterative") && summary.contains("iterations per step"),
        "{summary}"
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(
        lines[0],
        "time [s],iterations,left.x0 [m],left.x_in [m],left.x [m],left.F_out [N],right.F_out [N]"
    );
    let times: Vec<&str> = lines[1..].iter().map(|l| l.split(',').next().unwrap()).collect();
    assert_eq!(times, ["0", "0.03", "0.06", "0.09", "0.1"]);
}

/// A `--record` pattern that matches no variable is refused by name, also after one that matches.
#[test]
fn a_record_pattern_matching_nothing_is_refused_by_name() {
    let dir = common::scratch("cli-record-none");
    let ssd = oscillator_pair(&dir);
    let csv = dir.join("pair.csv");
    let out = railcosim(&[
        "run",
        ssd.to_str().unwrap(),
        "--record",
        "left.x*",
        "--record",
        "*.F_ou?x",
        "-o",
        csv.to_str().unwrap(),
    ]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("'*.F_ou?x' matches no variable"), "{err}");
    assert!(!err.contains("'left.x*'"), "{err}");
}

/// `--predictor` and `--quasi-newton` reach the iteration: a linear first guess and IQN-ILS updates
/// change the iterates (each step still converges to the tolerance), and an unknown predictor is
/// refused with the choices.
#[test]
fn run_takes_the_iteration_predictor() {
    let dir = common::scratch("cli-predictor");
    let ssd = oscillator_pair(&dir);
    let run = |predictor: &str, extra: &[&str]| {
        let csv = dir.join(format!("{predictor}{}.csv", extra.len()));
        let out = railcosim(
            &[
                "run",
                ssd.to_str().unwrap(),
                "--algorithm",
                "iterative",
                "--atol",
                "1e-12",
                "--predictor",
                predictor,
                "-o",
                csv.to_str().unwrap(),
            ]
            .iter()
            .chain(extra)
            .copied()
            .collect::<Vec<_>>(),
        );
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        std::fs::read_to_string(&csv).unwrap()
    };
    let loose = ["--tolerance", "1e-3"];
    let (constant, linear) = (run("constant", &loose), run("linear", &loose));
    assert_ne!(constant, linear, "the linear predictor changed nothing");
    // IQN-ILS converges to the same values as relaxation within the iteration's tolerance (rtol 1e-9).
    let tight = ["--tolerance", "1e-9"];
    let relaxed = run("constant", &tight);
    let quasi_newton = run("constant", &["--tolerance", "1e-9", "--quasi-newton", "1"]);
    assert_ne!(relaxed, quasi_newton, "--quasi-newton changed nothing");
    let last = |text: &str| -> Vec<f64> {
        text.lines()
            .last()
            .unwrap()
            .split(',')
            .map(|v| v.parse().unwrap())
            .collect()
    };
    for (a, b) in last(&relaxed).iter().zip(last(&quasi_newton)) {
        assert!((a - b).abs() <= 1e-7 * a.abs().max(1e-3), "{a} vs {b}");
    }
    // Adaptive mixing changes the iterates (here the one iterated value, without reused secants that
    // would explain all of it), not the values they converge to; it needs quasi-Newton updates.
    let own = run("constant", &["--tolerance", "1e-9", "--quasi-newton", "0"]);
    let mixed = run(
        "constant",
        &[
            "--tolerance",
            "1e-9",
            "--quasi-newton",
            "0",
            "--mixing",
            "adaptive",
        ],
    );
    assert_ne!(own, mixed, "--mixing adaptive changed nothing");
    for (a, b) in last(&relaxed).iter().zip(last(&mixed)) {
        assert!((a - b).abs() <= 1e-7 * a.abs().max(1e-3), "{a} vs {b}");
    }
    let out = railcosim(&[
        "run",
        ssd.to_str().unwrap(),
        "--algorithm",
        "iterative",
        "--mixing",
        "adaptive",
    ]);
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && text.contains("add --quasi-newton"),
        "{text}"
    );
    let out = railcosim(&["run", ssd.to_str().unwrap(), "--predictor", "cubic"]);
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && text.contains("'cubic'") && text.contains("constant, linear, quadratic"),
        "{text}"
    );
}

/// A system's own `predictor` and `quasi_newton` run settings (an `.ssd` annotation, a scenario's
/// `[run]`) drive the iteration as the command-line flags do; `--predictor constant
/// --no-quasi-newton` overrides them; an unknown predictor in the file is refused by name.
#[test]
fn the_systems_predictor_and_quasi_newton_settings_drive_the_iteration() {
    let dir = common::scratch("cli-run-settings");
    let write = |name: &str, predictor: &str, quasi_newton: Option<u32>| {
        let mut system = oscillator_pair_system(name);
        system.run.algorithm = Some("iterative".into());
        system.run.rtol = Some(1e-3);
        system.run.atol = Some(1e-12);
        system.run.predictor = Some(predictor.into());
        system.run.quasi_newton = quasi_newton;
        let ssd = dir.join(format!("{name}.ssd"));
        railcosim::ssp::write_ssd(&system, &ssd, None).unwrap();
        ssd
    };
    let run = |ssd: &std::path::Path, extra: &[&str]| {
        let csv = ssd.with_extension(format!("{}.csv", extra.len()));
        let mut args = vec!["run", ssd.to_str().unwrap(), "-o", csv.to_str().unwrap()];
        args.extend_from_slice(extra);
        let out = railcosim(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        std::fs::read_to_string(&csv).unwrap()
    };
    let plain = write("plain", "constant", None);
    let own = write("own", "linear", Some(1));
    let by_flags = run(&plain, &["--predictor", "linear", "--quasi-newton", "1"]);
    assert_eq!(run(&own, &[]), by_flags, "the file's settings act as the flags");
    assert_ne!(run(&plain, &[]), by_flags, "the settings change the iterates");
    assert_eq!(
        run(&own, &["--predictor", "constant", "--no-quasi-newton"]),
        run(&plain, &[]),
        "the command line overrides the file"
    );
    let bad = write("bad", "cubic", None);
    let out = railcosim(&["run", bad.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success()
            && text.contains("predictor \"cubic\"")
            && text.contains("constant, linear or quadratic"),
        "{text}"
    );
}

/// `--tolerance-scale peak` measures each iterated value's change against its largest magnitude so
/// far: the oscillators' forces and positions pass through zero, where a tolerance relative to the
/// value itself shrinks to atol, so the peak scale needs fewer sweeps and still stays within the
/// tolerance of the peak of a tightly iterated run. The system's `tolerance_scale` acts as the flag;
/// an unknown scale is refused by name.
#[test]
fn the_peak_tolerance_scale_keeps_the_peaks_accuracy_with_fewer_sweeps() {
    let dir = common::scratch("cli-tolerance-scale");
    let write = |name: &str, scale: Option<&str>| {
        let mut system = oscillator_pair_system(name);
        system.run.algorithm = Some("iterative".into());
        system.run.rtol = Some(1e-4);
        system.run.atol = Some(1e-14);
        system.run.tolerance_scale = scale.map(String::from);
        let ssd = dir.join(format!("{name}.ssd"));
        railcosim::ssp::write_ssd(&system, &ssd, None).unwrap();
        ssd
    };
    let run = |ssd: &std::path::Path, extra: &[&str]| -> Vec<Vec<f64>> {
        let csv = ssd.with_extension(format!("{}.csv", extra.join("")));
        let mut args = vec![
            "run",
            ssd.to_str().unwrap(),
            "--stop",
            "2",
            "--record-iterations",
            "-o",
            csv.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let out = railcosim(&args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let text = std::fs::read_to_string(&csv).unwrap();
        text.lines()
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect()
    };
    let plain = write("plain", None);
    let value = run(&plain, &[]);
    let peak = run(&plain, &["--tolerance-scale", "peak"]);
    let tight = run(&plain, &["--tolerance", "1e-11"]);
    let sweeps = |rows: &[Vec<f64>]| rows.iter().map(|r| r[1]).sum::<f64>();
    assert!(
        sweeps(&peak) < sweeps(&value),
        "peak {} sweeps, value {}",
        sweeps(&peak),
        sweeps(&value)
    );
    for c in 2..tight[0].len() {
        let top = tight.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
        let worst = peak
            .iter()
            .zip(&tight)
            .map(|(a, b)| (a[c] - b[c]).abs())
            .fold(0.0, f64::max);
        assert!(worst <= 1e-4 * top, "column {c}: {worst} of peak {top}");
    }
    let own = write("own", Some("peak"));
    assert_eq!(run(&own, &[]), peak, "the file's setting acts as the flag");
    assert_eq!(
        run(&own, &["--tolerance-scale", "value"]),
        value,
        "the command line overrides the file"
    );
    let bad = write("bad", Some("largest"));
    let out = railcosim(&["run", bad.to_str().unwrap()]);
    let text = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success()
            && text.contains("tolerance_scale \"largest\"")
            && text.contains("value or peak"),
        "{text}"
    );
}
