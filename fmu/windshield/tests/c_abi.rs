//! The windshield shared library driven through its exported C functions, as an importer would.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod support;

use fmi2_export::glue::*;
use fmi2_export::{Environment, NoLog, Unit};
use support::{file_uri, logged, resources, Fmu};
use windshield::variables::vr;
use windshield::Windshield;

const H: f64 = 1e-3;

fn mp_vrs() -> Vec<u32> {
    (1..=12)
        .flat_map(|j| [vr::MP_W + j, vr::MP_V + j])
        .chain([vr::FY, vr::W + 6, vr::Q + 101])
        .collect()
}

/// A harmonic pressure on the left part's units 1–20 and a lateral car-end motion, at step n.
fn inputs(n: usize) -> (Vec<u32>, Vec<f64>) {
    let t = n as f64 * H;
    let mut vrs: Vec<u32> = (1..=20).map(|k| vr::P_IN + k).collect();
    let mut vals: Vec<f64> = (1..=20)
        .map(|k| 150.0 * (2.0 * std::f64::consts::PI * 13.0 * t + k as f64).sin())
        .collect();
    vrs.extend([vr::BASE_DY, vr::BASE_VY]);
    vals.extend([0.002 * (5.0 * t).sin(), 0.01 * (5.0 * t).cos()]);
    (vrs, vals)
}

/// Instantiate and initialise through the C ABI with the given integrator.
fn start(fmu: &Fmu, name: &str, integrator: &str) -> fmi2Component {
    let c = fmu.instantiate(name, Some(&file_uri(&resources())));
    assert!(!c.is_null(), "instantiate failed");
    assert_eq!(fmu.setup(c, 0.0), fmi2OK);
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), fmi2OK);
    assert_eq!(fmu.set_string(c, vr::INTEGRATOR, integrator), fmi2OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), fmi2OK);
    c
}

fn run_c(fmu: &Fmu, c: fmi2Component, from: usize, steps: usize) -> Vec<Vec<f64>> {
    (from..from + steps)
        .map(|n| {
            let (vrs, vals) = inputs(n);
            assert_eq!(fmu.set_real(c, &vrs, &vals), fmi2OK);
            assert_eq!(fmu.do_step(c, n as f64 * H, H), fmi2OK);
            let (s, out) = fmu.get_real(c, &mp_vrs());
            assert_eq!(s, fmi2OK);
            out
        })
        .collect()
}

#[test]
fn normal_sequence_matches_the_rust_model() {
    let fmu = Fmu::load();
    for integrator in ["rk45", "exact"] {
        let c = start(&fmu, "seq", integrator);
        let via_c = run_c(&fmu, c, 0, 300);
        assert_eq!(fmu.call("fmi2Terminate", c), fmi2OK);
        fmu.free(c);

        let mut w = Windshield::default();
        w.params.integrator = integrator.into();
        let env = Environment {
            resource_dir: Some(resources()),
            ..Environment::default()
        };
        w.initialize(&env, &NoLog).unwrap();
        for (n, row) in via_c.iter().enumerate() {
            let (vrs, vals) = inputs(n);
            for (r, v) in vrs.iter().zip(&vals) {
                w.set_real(*r, *v).unwrap();
            }
            w.do_step(n as f64 * H, H, &NoLog).unwrap();
            for (r, got) in mp_vrs().iter().zip(row) {
                let want = w.get_real(*r).unwrap();
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1e-9),
                    "{integrator} step {n} vr {r}: {got} vs {want}"
                );
            }
        }
        assert!(
            via_c.last().unwrap()[10].abs() > 1e-6,
            "the response must not be trivial"
        );
    }
}

#[test]
fn resource_uri_with_spaces_is_decoded() {
    let fmu = Fmu::load();
    let dir = tempfile::tempdir().unwrap();
    let res = dir.path().join("my resources");
    std::fs::create_dir_all(res.join("modal")).unwrap();
    for f in ["modes.csv", "shapes.csv"] {
        std::fs::copy(resources().join("modal").join(f), res.join("modal").join(f)).unwrap();
    }
    let c = fmu.instantiate("spaces", Some(&file_uri(&res)));
    assert!(!c.is_null());
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), fmi2OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), fmi2OK);
    fmu.free(c);
    // Without the files there, initialisation fails and says which file.
    std::fs::remove_file(res.join("modal/shapes.csv")).unwrap();
    let c = fmu.instantiate("missing", Some(&file_uri(&res)));
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), fmi2OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), fmi2Error);
    assert!(logged("missing", "shapes.csv"));
    fmu.free(c);
}

#[test]
fn misuse_is_answered_with_errors_and_log_messages() {
    let fmu = Fmu::load();
    let null = std::ptr::null_mut();
    assert_eq!(fmu.do_step(null, 0.0, H), fmi2Error);
    assert_eq!(fmu.call("fmi2Terminate", null), fmi2Error);
    fmu.free(null);

    let fresh = |name: &str| {
        let c = fmu.instantiate(name, Some(&file_uri(&resources())));
        assert!(!c.is_null());
        c
    };
    // DoStep before initialisation.
    let c = fresh("early");
    assert_eq!(fmu.do_step(c, 0.0, H), fmi2Error);
    assert!(logged("early", "fmi2DoStep"));
    fmu.free(c);
    // Terminate before initialisation.
    let c = fresh("term");
    assert_eq!(fmu.call("fmi2Terminate", c), fmi2Error);
    fmu.free(c);
    // Unknown value reference, output set, NaN input, h ≤ 0, wrong communication point.
    let cases: Vec<(&str, Box<dyn Fn(fmi2Component) -> fmi2Status>, &str)> = vec![
        ("unknown", Box::new(|c| fmu.get_real(c, &[99_999]).0), "99999"),
        ("output", Box::new(|c| fmu.set_real(c, &[vr::FY], &[1.0])), "Fy"),
        (
            "nan",
            Box::new(|c| fmu.set_real(c, &[vr::SPEED], &[f64::NAN])),
            "speed",
        ),
        (
            "inf",
            Box::new(|c| fmu.set_real(c, &[vr::P_IN + 3], &[f64::INFINITY])),
            "left.p[3]",
        ),
        ("h0", Box::new(|c| fmu.do_step(c, 0.0, 0.0)), "fmi2DoStep"),
        ("hneg", Box::new(|c| fmu.do_step(c, 0.0, -H)), "fmi2DoStep"),
        ("skip", Box::new(|c| fmu.do_step(c, 0.5, H)), "fmi2DoStep"),
        (
            "fixed",
            Box::new(|c| fmu.set_integer(c, &[vr::N_MODES], &[3])),
            "n_modes",
        ),
    ];
    for (name, call, needle) in cases {
        let c = start(&fmu, name, "exact");
        assert_eq!(call(c), fmi2Error, "{name}");
        assert!(logged(name, needle), "{name}: no log line naming {needle}");
        fmu.free(c);
    }
    // Invalid parameter: more modes than the data has → error at fmi2ExitInitializationMode.
    let c = fresh("modes");
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), fmi2OK);
    assert_eq!(fmu.set_integer(c, &[vr::N_MODES], &[10]), fmi2OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), fmi2Error);
    assert!(logged("modes", "n_modes = 10"));
    fmu.free(c);
    // Beyond the declared maximum the glue refuses the value itself.
    let c = fresh("modes2");
    assert_eq!(fmu.set_integer(c, &[vr::N_MODES], &[13]), fmi2Error);
    fmu.free(c);
    let c = fresh("modes3");
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), fmi2OK);
    assert_eq!(fmu.set_string(c, vr::LOAD_SOURCE, "hurricane"), fmi2OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), fmi2Error);
    assert!(logged("modes3", "hurricane"));
    fmu.free(c);
}

#[test]
fn two_instances_on_two_threads_match_one_alone() {
    let fmu = Fmu::load();
    let alone = {
        let c = start(&fmu, "alone", "rk45");
        let r = run_c(&fmu, c, 0, 400);
        fmu.free(c);
        r
    };
    let a = start(&fmu, "a", "rk45");
    let b = start(&fmu, "b", "rk45");
    let (pa, pb) = (a as usize, b as usize);
    let fmu_ref = &fmu;
    let (ra, rb) = std::thread::scope(|s| {
        let ta = s.spawn(move || run_c(fmu_ref, pa as fmi2Component, 0, 400));
        let tb = s.spawn(move || run_c(fmu_ref, pb as fmi2Component, 0, 400));
        (ta.join().unwrap(), tb.join().unwrap())
    });
    fmu.free(a);
    fmu.free(b);
    let bits = |r: &Vec<Vec<f64>>| r.iter().flatten().map(|v| v.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&ra), bits(&alone));
    assert_eq!(bits(&rb), bits(&alone));
}

#[test]
fn fmu_state_round_trip_continues_bit_for_bit() {
    let fmu = Fmu::load();
    let bits = |r: &Vec<Vec<f64>>| r.iter().flatten().map(|v| v.to_bits()).collect::<Vec<_>>();
    for integrator in ["rk45", "exact"] {
        let c = start(&fmu, "state", integrator);
        run_c(&fmu, c, 0, 150);
        let (s, state) = fmu.get_state(c);
        assert_eq!(s, fmi2OK);
        let first = run_c(&fmu, c, 150, 200);
        assert_eq!(fmu.set_state(c, state), fmi2OK);
        let again = run_c(&fmu, c, 150, 200);
        assert_eq!(
            bits(&first),
            bits(&again),
            "{integrator}: restored state diverged"
        );

        // Serialise, restore into a second, fresh instance, continue there.
        let bytes = fmu.serialize(c, state);
        let other = start(&fmu, "other", integrator);
        let (s, restored) = fmu.deserialize(other, &bytes);
        assert_eq!(s, fmi2OK);
        assert_eq!(fmu.set_state(other, restored), fmi2OK);
        let elsewhere = run_c(&fmu, other, 150, 200);
        assert_eq!(
            bits(&first),
            bits(&elsewhere),
            "{integrator}: deserialised state diverged"
        );
        // Garbage is refused without harm.
        let (s, _) = fmu.deserialize(other, &bytes[..bytes.len() / 2]);
        assert_eq!(s, fmi2Error);
        assert_eq!(fmu.free_state(c, state), fmi2OK);
        fmu.free(c);
        fmu.free(other);
    }
}
