//! Importing units: archives, descriptions, binaries, instances and their state machine, and the
//! errors for bad input.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod common;

use std::io::Write;

use railcosim::fmi2::{Fmi2Error, Fmu, ImportError, State, Status};

#[test]
fn the_oscillator_runs_from_a_folder_and_from_an_archive() {
    let (folder, archive) = common::oscillator();
    for path in [folder, archive] {
        let fmu = Fmu::open(path).unwrap();
        assert_eq!(fmu.description().model_name, "oscillator");
        let md = fmu.description();
        let vr = |name: &str| md.variable(name).unwrap().value_reference;
        let (k, x0, x) = (vr("k"), vr("x0"), vr("x"));
        let mut a = fmu.instantiate("a", false).unwrap();
        let mut b = fmu.instantiate("b", false).unwrap();
        for inst in [&mut a, &mut b] {
            inst.setup_experiment(None, 0.0, None).unwrap();
            inst.set_real(&[k, x0], &[4.0, 1.0]).unwrap();
            inst.enter_initialization_mode().unwrap();
            inst.exit_initialization_mode().unwrap();
        }
        let h = 1e-3;
        for n in 0..1000 {
            a.do_step(f64::from(n) * h, h, true).unwrap();
        }
        let mut out = [0.0];
        a.get_real(&[x], &mut out).unwrap();
        // ω = 2, x = cos(2t); the trapezoidal rule's phase error is (ωh)²/12 per radian.
        assert!((out[0] - 2f64.cos()).abs() < 1e-5, "x(1) = {}", out[0]);
        b.get_real(&[x], &mut out).unwrap();
        assert_eq!(out[0], 1.0, "instances are independent");
    }
}

#[test]
fn the_state_machine_is_enforced_before_calls_reach_the_unit() {
    let fmu = Fmu::open(&common::oscillator().0).unwrap();
    let x = fmu.description().variable("x").unwrap().value_reference;
    let x_in = fmu.description().variable("x_in").unwrap().value_reference;
    let mut inst = fmu.instantiate("s", false).unwrap();
    let err = inst.do_step(0.0, 0.1, true).unwrap_err();
    assert!(
        matches!(
            err,
            Fmi2Error::State {
                state: "instantiated",
                ..
            }
        ),
        "{err}"
    );
    let mut out = [0.0];
    assert!(inst.get_real(&[x], &mut out).is_err());
    inst.enter_initialization_mode().unwrap();
    assert!(inst.setup_experiment(None, 0.0, None).is_err());
    inst.exit_initialization_mode().unwrap();
    inst.set_real(&[x_in], &[1.0]).unwrap();
    let err = inst.get_real(&[x], &mut out).unwrap_err();
    assert!(
        err.to_string()
            .contains("outputs may be read only after fmi2DoStep"),
        "{err}"
    );
    inst.do_step(0.0, 0.1, true).unwrap();
    inst.get_real(&[x], &mut out).unwrap();
    inst.terminate().unwrap();
    assert_eq!(inst.state(), State::Terminated);
    assert!(inst.do_step(0.1, 0.1, true).is_err());
}

#[test]
fn fmu_states_roll_back_bit_for_bit() {
    let fmu = Fmu::open(&common::oscillator().0).unwrap();
    let md = fmu.description();
    let (x0, x) = (
        md.variable("x0").unwrap().value_reference,
        md.variable("x").unwrap().value_reference,
    );
    let mut inst = fmu.instantiate("r", false).unwrap();
    inst.set_real(&[x0], &[1.0]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 0.1, false).unwrap();
    let saved = inst.save_state(None).unwrap();
    let mut first = [0.0];
    inst.do_step(0.1, 0.1, false).unwrap();
    inst.get_real(&[x], &mut first).unwrap();
    inst.restore_state(saved).unwrap();
    let again = inst.save_state(Some(saved)).unwrap();
    assert_eq!(again, saved);
    inst.do_step(0.1, 0.1, false).unwrap();
    let mut second = [0.0];
    inst.get_real(&[x], &mut second).unwrap();
    assert_eq!(first[0].to_bits(), second[0].to_bits());
    inst.free_state(saved).unwrap();
}

#[test]
fn a_failing_step_carries_the_units_logged_message() {
    let fmu = Fmu::open(&common::oscillator().0).unwrap();
    let fail_at = fmu.description().variable("fail_at").unwrap().value_reference;
    let mut inst = fmu.instantiate("failing", false).unwrap();
    inst.set_real(&[fail_at], &[0.25]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 0.1, true).unwrap();
    inst.do_step(0.1, 0.1, true).unwrap();
    let err = inst.do_step(0.2, 0.1, true).unwrap_err();
    assert_eq!(err.status(), Some(Status::Error));
    let text = err.to_string();
    assert!(text.contains("failing: fmi2DoStep returned fmi2Error"), "{text}");
    assert!(text.contains("fixture failure requested at t = 0.25"), "{text}");
    assert_eq!(inst.state(), State::Error);
}

#[test]
fn the_windshield_unit_opens_and_steps() {
    let fmu = Fmu::open(common::windshield()).unwrap();
    assert_eq!(fmu.description().co_simulation.model_identifier, "windshield");
    let fy = fmu.description().variable("Fy").unwrap().value_reference;
    let mut inst = fmu.instantiate("ws1", false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 0.01, true).unwrap();
    let mut out = [f64::NAN];
    inst.get_real(&[fy], &mut out).unwrap();
    assert!(out[0].is_finite());
}

fn write_zip(path: &std::path::Path, entries: &[(&str, &[u8])]) {
    let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    for (name, data) in entries {
        zip.start_file(*name, zip::write::SimpleFileOptions::default())
            .unwrap();
        zip.write_all(data).unwrap();
    }
    zip.finish().unwrap();
}

fn open_err(path: &std::path::Path) -> ImportError {
    match Fmu::open(path) {
        Ok(_) => panic!("{} opened", path.display()),
        Err(e) => e,
    }
}

#[test]
fn bad_units_give_clear_errors() {
    let dir = common::scratch("bad-units");
    let (folder, _) = common::oscillator();
    let xml = std::fs::read(folder.join("modelDescription.xml")).unwrap();

    // A zip entry escaping the folder.
    let evil = dir.join("evil.fmu");
    write_zip(
        &evil,
        &[("modelDescription.xml", &xml), ("../../escaped.txt", b"x")],
    );
    let err = open_err(&evil);
    assert!(matches!(err, ImportError::UnsafeEntry { .. }), "{err}");
    assert!(err.to_string().contains("\"../../escaped.txt\""), "{err}");
    assert!(!dir.join("escaped.txt").exists() && !dir.parent().unwrap().join("escaped.txt").exists());
    let absolute = dir.join("absolute.fmu");
    write_zip(&absolute, &[("/tmp/railcosim-absolute.txt", b"x")]);
    assert!(open_err(&absolute).to_string().contains("absolute paths"));

    // A zip bomb: one highly compressible entry.
    let bomb = dir.join("bomb.fmu");
    {
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&bomb).unwrap());
        let o = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        zip.start_file("resources/zeros.bin", o).unwrap();
        zip.write_all(&vec![0u8; 8 << 20]).unwrap();
        zip.finish().unwrap();
    }
    let err = open_err(&bomb);
    assert!(err.to_string().contains("zip bomb"), "{err}");

    // Malformed XML.
    let malformed = dir.join("malformed.fmu");
    write_zip(
        &malformed,
        &[(
            "modelDescription.xml",
            b"<fmiModelDescription fmiVersion=\"2.0\">\n<CoSimulation>",
        )],
    );
    let err = open_err(&malformed);
    assert!(matches!(err, ImportError::Description(_)), "{err}");
    assert!(
        err.to_string().contains("malformed.fmu/modelDescription.xml"),
        "{err}"
    );

    // No modelDescription.xml.
    let empty = dir.join("empty.fmu");
    write_zip(&empty, &[("resources/a.txt", b"x")]);
    assert!(matches!(open_err(&empty), ImportError::NoDescription { .. }));

    // A missing binary, and a unit for another platform only.
    let missing = dir.join("missing.fmu");
    write_zip(&missing, &[("modelDescription.xml", &xml)]);
    let err = open_err(&missing);
    assert!(
        err.to_string()
            .contains("binaries/linux64/oscillator.so is missing"),
        "{err}"
    );
    let windows = dir.join("windows.fmu");
    write_zip(
        &windows,
        &[
            ("modelDescription.xml", &xml),
            ("binaries/win64/oscillator.dll", b"MZ"),
        ],
    );
    let err = open_err(&windows);
    assert!(
        err.to_string().contains("the unit has binaries for: win64"),
        "{err}"
    );

    // A binary that is not a shared library, and one without the FMI functions.
    let garbage = dir.join("garbage");
    std::fs::create_dir_all(garbage.join("binaries/linux64")).unwrap();
    std::fs::write(garbage.join("modelDescription.xml"), &xml).unwrap();
    std::fs::write(garbage.join("binaries/linux64/oscillator.so"), b"not an ELF file").unwrap();
    assert!(matches!(open_err(&garbage), ImportError::Library { .. }));
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
        "/lib64/libm.so.6",
    ]
    .into_iter()
    .find(|p| std::path::Path::new(p).exists())
    .expect("libm");
    std::fs::copy(libm, garbage.join("binaries/linux64/oscillator.so")).unwrap();
    let err = open_err(&garbage);
    assert!(
        matches!(
            err,
            ImportError::MissingSymbol {
                symbol: "fmi2GetTypesPlatform",
                ..
            }
        ),
        "{err}"
    );
    assert!(
        err.to_string().contains("missing symbol fmi2GetTypesPlatform"),
        "{err}"
    );
}

#[test]
fn a_truncated_archive_is_refused_with_a_clear_error() {
    let dir = common::scratch("truncated-units");
    let whole = std::fs::read(&common::oscillator().1).unwrap();
    // Cut in the middle of the entries, just before the end-of-central-directory record, and by one byte.
    for (name, keep) in [
        ("half", whole.len() / 2),
        ("no-end-record", whole.len() - 22),
        ("one-byte-short", whole.len() - 1),
        ("empty", 0),
    ] {
        let path = dir.join(format!("{name}.fmu"));
        std::fs::write(&path, &whole[..keep]).unwrap();
        let err = open_err(&path);
        let text = err.to_string();
        println!("{name}: {text}");
        assert!(text.contains(&format!("{name}.fmu")), "{name}: {text}");
        assert!(
            matches!(err, ImportError::Zip { .. } | ImportError::Io { .. }),
            "{name}: expected an archive error, got {err:?}"
        );
    }
}
