//! The wheelsets' prescribed motion from a moving track (displacement contact): the rate along the
//! moving wheelset ∂y/∂t + V·∂y/∂x, the track acceleration through the wheelset inertia (given by the
//! bridge or differenced from its rates), and the built-in irregularity's V·r′, V²·r″ against the
//! same rail geometry fed through the track inputs. References: the wheelset's force balance
//! R = M_w q̈_w − F_s with the data file's masses, and the chain rule along x = x₀ + V·t.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use fmi2_export::{Environment, NoLog};
use vehicle::model::{Outputs, Parameters};
use vehicle::Vehicle;

/// CRH2 wheelset mass and roll inertia (resources/crh2.toml), rolling radius r0.
const M_W: f64 = 2400.0;
const I_W: f64 = 1200.0;
const R0: f64 = 0.43;

fn one_car(track_acceleration: &str, irregularity: &str) -> Vehicle {
    let mut v = Vehicle::with_params(Parameters {
        n_cars: 1,
        formation: "M".into(),
        irregularity: irregularity.into(),
        track_acceleration: track_acceleration.into(),
        ..Parameters::default()
    });
    let env = Environment {
        stop_time: Some(10.0),
        ..Environment::default()
    };
    v.init(&env, &NoLog).unwrap();
    v
}

fn outputs(v: &Vehicle) -> Outputs {
    v.model().unwrap().outputs().clone()
}

/// Largest |a − b| over the four wheelsets' forces (Fy, Fz, Mx and the four wheel forces).
fn force_difference(a: &Outputs, b: &Outputs) -> f64 {
    let mut d = 0.0f64;
    for k in 0..4 {
        let (x, y) = (&a.wheel[k], &b.wheel[k]);
        for c in 0..3 {
            d = d.max((x.on_track[c] - y.on_track[c]).abs());
        }
        for s in 0..2 {
            d = d.max((x.q[s] - y.q[s]).abs()).max((x.p[s] - y.p[s]).abs());
        }
    }
    d
}

/// A track acceleration (ay, az, ax) under one wheelset changes only that wheelset's forces, by its
/// inertia: ΔFy = −m_w·ay, ΔFz = −m_w·az, ΔMx = −(I_w·ax − r0·m_w·ay), ΔQ = ½m_w·ay per wheel.
#[test]
fn track_accelerations_act_through_the_wheelset_inertia() {
    let (ay, az, ax) = (1.0, 0.5, 0.2);
    let mut a = one_car("input", "none");
    let mut b = one_car("input", "none");
    b.inputs.track[1][8..11].copy_from_slice(&[ay, az, ax]);
    a.advance(1e-3, &NoLog).unwrap();
    b.advance(1e-3, &NoLog).unwrap();
    let (oa, ob) = (outputs(&a), outputs(&b));
    let d = |c: usize| ob.wheel[1].on_track[c] - oa.wheel[1].on_track[c];
    let want = [-M_W * ay, -M_W * az, -(I_W * ax - R0 * M_W * ay)];
    for c in 0..3 {
        assert!(
            (d(c) - want[c]).abs() < 1e-6,
            "component {c}: {} vs {}",
            d(c),
            want[c]
        );
    }
    for s in 0..2 {
        let dq = ob.wheel[1].q[s] - oa.wheel[1].q[s];
        assert!((dq - 0.5 * M_W * ay).abs() < 1e-6, "wheel {s}: ΔQ {dq}");
    }
    for k in [0, 2, 3] {
        assert_eq!(oa.wheel[k], ob.wheel[k], "wheelset {k} untouched");
    }
    assert_eq!(
        oa.accel, ob.accel,
        "the track acceleration does not drive the car body"
    );
}

/// `difference`: the acceleration is (v_n − v_{n−1})/h of the material rates over the last
/// communication step, so a track moving with constant acceleration a₀ (dy = ½a₀t², vy = a₀t, and
/// the same vertically and in roll) gives the forces that `input` gives with (ay, az, ax) = a₀.
#[test]
fn differenced_rates_give_the_constant_acceleration_of_the_track() {
    let a0 = [2.0, -1.5, 0.3];
    let h = 1e-3;
    let mut diff = one_car("difference", "none");
    let mut given = one_car("input", "none");
    let mut worst = 0.0f64;
    let mut scale = 0.0f64;
    for n in 0..20 {
        let t = n as f64 * h;
        for v in [&mut diff, &mut given] {
            for k in 0..4 {
                for c in 0..3 {
                    v.inputs.track[k][c] = 0.5 * a0[c] * t * t;
                    v.inputs.track[k][3 + c] = a0[c] * t;
                    v.inputs.track[k][8 + c] = a0[c];
                }
            }
            v.advance(t + h, &NoLog).unwrap();
        }
        if n >= 1 {
            // From the second step on the difference has a previous step to difference against.
            let (od, og) = (outputs(&diff), outputs(&given));
            worst = worst.max(force_difference(&od, &og));
            scale = scale.max(M_W * a0[0]);
        }
    }
    assert!(worst < 1e-6 * scale, "largest force difference {worst} N");
}

/// The wheelset's rate is the track's along the moving wheelset, ∂y/∂t + V·∂y/∂x: a deck rate
/// vy = V·s at zero slope and a slope s at zero rate give the same forces (also vertically).
#[test]
fn the_rate_along_the_wheelset_adds_speed_times_slope() {
    let speed = Parameters::default().speed;
    let (sy, sz) = (2e-4, -3e-4);
    let mut by_rate = one_car("input", "none");
    let mut by_slope = one_car("input", "none");
    for k in 0..4 {
        by_rate.inputs.track[k][3] = speed * sy;
        by_rate.inputs.track[k][4] = speed * sz;
        by_slope.inputs.track[k][6] = sy;
        by_slope.inputs.track[k][7] = sz;
    }
    let still = {
        let mut v = one_car("input", "none");
        v.advance(1e-3, &NoLog).unwrap();
        outputs(&v)
    };
    by_rate.advance(1e-3, &NoLog).unwrap();
    by_slope.advance(1e-3, &NoLog).unwrap();
    let (r, s) = (outputs(&by_rate), outputs(&by_slope));
    let moved = force_difference(&r, &still);
    assert!(moved > 10.0, "a moving rail must move the forces: {moved} N");
    assert!(
        force_difference(&r, &s) < 1e-9 * moved.max(1.0),
        "{}",
        force_difference(&r, &s)
    );
}

/// Largest force difference between the built-in irregularity and the same rail fed as track inputs
/// over 0.04 s at communication step `h`, and the largest lateral wheelset force.
fn built_in_vs_fed(h: f64) -> (f64, f64) {
    let mut built_in = one_car("input", "german_low");
    let profile = built_in.model().unwrap().core().profile.clone().unwrap();
    let mut fed = one_car("input", "none");
    let mut json = serde_json::to_value(built_in.model().unwrap()).unwrap();
    json["core"]["profile"] = serde_json::Value::Null;
    *fed.model_mut().unwrap() = serde_json::from_value(json).unwrap();
    let speed = Parameters::default().speed;
    let (mut worst, mut peak) = (0.0f64, 0.0f64);
    for n in 0..(0.04 / h).round() as usize {
        let t = n as f64 * h;
        for k in 0..4 {
            // Leading wheelset at x0 = 0 at t = 0; the others 2.5, 17.5, 20 m behind (car_geometry.rs).
            let x = speed * t - [0.0, 2.5, 17.5, 20.0][k];
            // Displacement and rate at the step's start (extrapolated by the unit), the acceleration
            // (held) at its end, where the forces are evaluated.
            let (s, end) = (profile.sample(x), profile.sample(x + speed * h));
            for (c, comp) in [(0, 1), (1, 0), (2, 2)] {
                fed.inputs.track[k][c] = s.r[comp];
                fed.inputs.track[k][3 + c] = speed * s.d1[comp];
                fed.inputs.track[k][8 + c] = speed * speed * end.d2[comp];
            }
        }
        built_in.advance(t + h, &NoLog).unwrap();
        fed.advance(t + h, &NoLog).unwrap();
        let (a, b) = (outputs(&built_in), outputs(&fed));
        worst = worst.max(force_difference(&a, &b));
        for k in 0..4 {
            peak = peak.max(a.wheel[k].on_track[0].abs());
        }
    }
    (worst, peak)
}

/// The built-in irregularity drives the wheelsets like the same rail geometry given as track
/// inputs: r, V·r′ (rate), V²·r″ (acceleration) per component (y ← alignment, z ← vertical,
/// roll ← cross-level), sampled at each wheelset's position at each communication point. The fed
/// unit is the built-in one's model with the profile removed (same initial state). The fed rate is
/// held over a step while the built-in profile is sampled exactly, so the two differ by O(h):
/// the difference must halve with the step and be below 1 % of the lateral force at 0.1 ms.
#[test]
fn the_irregularity_moves_the_wheelsets_as_the_same_rail_given_as_track_inputs() {
    let (e1, peak) = built_in_vs_fed(1e-4);
    let (e2, _) = built_in_vs_fed(5e-5);
    println!(
        "lateral wheelset force up to {peak:.1} N; built-in vs fed {e1:.2} N (h 0.1 ms), {e2:.2} N (0.05 ms)"
    );
    assert!(
        peak > 500.0,
        "the irregularity must load the wheels laterally: {peak} N"
    );
    assert!(e1 < 1e-2 * peak, "built-in vs fed: {e1} N of {peak} N");
    assert!(e2 < 0.6 * e1, "first order in h: {e2} N vs {e1} N");
}

/// Track inputs set before initialisation (FMI: inputs set in initialisation mode hold at the start
/// time) are the track the car starts on in equilibrium: a track raised by 2 mm and shifted by 1 mm
/// carries the car rigidly, so the wheel forces equal the flat track's from the start, with no jolt.
#[test]
fn the_car_starts_in_equilibrium_on_the_track_given_at_initialisation() {
    let env = Environment {
        stop_time: Some(10.0),
        ..Environment::default()
    };
    let params = Parameters {
        n_cars: 1,
        formation: "M".into(),
        irregularity: "none".into(),
        ..Parameters::default()
    };
    let mut flat = Vehicle::with_params(params.clone());
    let mut offset = Vehicle::with_params(params);
    for k in 0..4 {
        offset.inputs.track[k][0] = 1e-3;
        offset.inputs.track[k][1] = 2e-3;
    }
    flat.init(&env, &NoLog).unwrap();
    offset.init(&env, &NoLog).unwrap();
    let mut worst = 0.0f64;
    for n in 1..=50 {
        flat.advance(n as f64 * 1e-3, &NoLog).unwrap();
        offset.advance(n as f64 * 1e-3, &NoLog).unwrap();
        worst = worst.max(force_difference(&outputs(&flat), &outputs(&offset)));
    }
    assert!(worst < 1e-6, "wheel forces differ by {worst} N");
    let (a, b) = (
        flat.model().unwrap().body_displacement(0).unwrap(),
        offset.model().unwrap().body_displacement(0).unwrap(),
    );
    assert!(
        (b[1] - a[1] - 2e-3).abs() < 1e-12 && (b[0] - a[0] - 1e-3).abs() < 1e-12,
        "{a:?} {b:?}"
    );
}
