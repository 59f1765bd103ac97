//! The published outputs against their definitions, computed by hand from the published wheel forces:
//! force on the track −(ΣQ, ΣP, b(P_L − P_R)), the running safety maxima of seed eqs. 7–10 (static
//! wheel load from the seed's axle loads, 135 kN motor), under both contact models; and the gangway
//! displacement from the car ends' rigid-body motion u_y = y + ψ·r_x − φ·h_g, u_z = z − θ·r_x.
#![allow(clippy::unwrap_used, clippy::needless_range_loop)]

use fmi2_export::{Environment, NoLog};
use vehicle::car::Vf;
use vehicle::model::Parameters;
use vehicle::Vehicle;

/// Contact-point half distance b (resources/crh2.toml).
const B: f64 = 0.75;
/// Static wheel load of a motor car: half of seed 001's 135 kN axle load.
const P_STATIC: f64 = 135e3 / 2.0;

fn car(contact: &str, n_cars: i32, formation: &str, wind_speed: f64) -> Vehicle {
    let irregularity = if wind_speed > 0.0 { "german_low" } else { "none" };
    let mut v = Vehicle::with_params(Parameters {
        irregularity: irregularity.into(),
        n_cars,
        formation: formation.into(),
        contact: contact.into(),
        wind_speed,
        ..Parameters::default()
    });
    let env = Environment {
        stop_time: Some(10.0),
        ..Environment::default()
    };
    v.init(&env, &NoLog).unwrap();
    v
}

/// Every step evaluates once (communication step = dt_max), so the running maxima are the maxima of
/// the formulas over the published wheel forces.
#[test]
fn track_forces_and_safety_maxima_follow_from_the_wheel_forces() {
    for contact in ["displacement", "hertz"] {
        let mut v = car(contact, 1, "M", 20.0);
        let h = v.params.dt_max;
        let mut want = [0.0f64; 4];
        let mut checked = 0;
        // n = 0: the evaluation at the initial state (the maxima start from it).
        for n in 0..=300 {
            if n > 0 {
                v.advance(n as f64 * h, &NoLog).unwrap();
            }
            let o = v.model().unwrap().outputs();
            for k in 0..4 {
                let w = &o.wheel[k];
                let (q, p) = (w.q, w.p);
                let got = w.on_track;
                let by_hand = [-(q[0] + q[1]), -(p[0] + p[1]), -B * (p[0] - p[1])];
                for c in 0..3 {
                    let tol = 1e-9 * by_hand[c].abs().max(1.0);
                    assert!(
                        (got[c] - by_hand[c]).abs() < tol,
                        "{contact}: wheelset {k} component {c}: {got:?} vs {by_hand:?}"
                    );
                }
                want[0] = want[0].max((q[0] + q[1]).abs());
                for s in 0..2 {
                    if p[s] > 0.0 {
                        want[1] = want[1].max(q[s].abs() / p[s]);
                    }
                    want[2] = want[2].max((P_STATIC - p[s]) / P_STATIC);
                }
                want[3] = want[3].max((p[0] - p[1]).abs() / (p[0] + p[1]));
                checked += 1;
            }
            let s = &o.safety[0];
            let got = [s.q_max, s.derailment_max, s.offload_max, s.overturning_max];
            for c in 0..4 {
                assert!(
                    (got[c] - want[c]).abs() <= 1e-9 * want[c].abs().max(1e-9),
                    "{contact} step {n}: index {c}: {got:?} vs {want:?}"
                );
            }
        }
        assert!(
            checked == 1204 && want.iter().all(|x| *x > 0.0),
            "{contact}: {want:?}"
        );
    }
}

/// Gangway 1 joins car 1's rear end (r_x = −L₁/2) and car 2's front end (r_x = +L₂/2) at the gangway
/// height h_g: with car 1 yawed by ψ, rolled by φ and pitched by θ from equilibrium and car 2 at rest,
/// dy = −(ψ·(−L₁/2) − φ·h_g), dz = −(−θ·(−L₁/2)) (head car 25.7 m; h_g set to 0.6 m in a copy of
/// the bundled data, whose 0 would hide the roll term).
#[test]
fn gangway_displacement_is_the_relative_motion_of_the_car_ends() {
    let hg = 0.6;
    let text = vehicle::data::BUNDLED.replace("gangway_height = 0.0 ", &format!("gangway_height = {hg} "));
    assert_ne!(
        text,
        vehicle::data::BUNDLED,
        "the bundled data names gangway_height"
    );
    let path = std::env::temp_dir().join(format!("crh2_hg_{}.toml", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let mut v = Vehicle::with_params(Parameters {
        n_cars: 2,
        formation: "MT".into(),
        irregularity: "none".into(),
        vehicle_data: path.display().to_string(),
        ..Parameters::default()
    });
    v.init(&Environment::default(), &NoLog).unwrap();
    let (psi, phi, theta) = (1e-3, 2e-3, -1.5e-3);
    let mut d = Vf::zeros();
    d[2] = phi;
    d[3] = theta;
    d[4] = psi;
    v.model_mut().unwrap().set_free_displacement(0, d);
    // A step of 1 ns from rest: the state moves by ≈ a·dt²/2 ≈ 1e-18, far below the values checked.
    v.advance(1e-9, &NoLog).unwrap();
    let half = 0.5 * v.model().unwrap().core().cars[0].length;
    let g = v.model().unwrap().outputs().gangway[0];
    let want = [-(psi * -half - phi * hg), -(-theta * -half)];
    for c in 0..2 {
        assert!(
            (g[c] - want[c]).abs() < 1e-9,
            "component {c}: {g:?} vs {want:?} (L/2 = {half} m)"
        );
    }
    assert_eq!(half, 12.85, "head car 25.7 m");
    std::fs::remove_file(&path).unwrap();
}

/// Wheelsets beyond n_cars are parked at x = −10000 m with no force (the variable's documented value),
/// read through the FMI getter after initialisation and after a step; the train's own are on the track.
#[test]
fn wheelsets_beyond_the_train_are_parked_far_off_the_bridge() {
    use fmi2_export::Unit;
    use vehicle::variables::vr;
    let mut v = car("displacement", 1, "M", 0.0);
    for stepped in [false, true] {
        if stepped {
            v.advance(1e-3, &NoLog).unwrap();
        }
        for k in [5u32, 64] {
            assert_eq!(
                v.get_real(vr::WHEEL + k).unwrap(),
                -10000.0,
                "wheelset {k}, stepped {stepped}"
            );
            for c in 1..4 {
                assert_eq!(
                    v.get_real(vr::WHEEL + 100 * c + k).unwrap(),
                    0.0,
                    "force {c} of wheelset {k}"
                );
            }
        }
        assert!(
            v.get_real(vr::WHEEL + 1).unwrap() > -100.0,
            "wheelset 1 is on the track"
        );
    }
}
