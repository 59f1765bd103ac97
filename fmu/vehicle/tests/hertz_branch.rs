//! The `contact = "hertz"` branch of the run-time model and the vertical-buffeting wind load, against
//! references worked out by hand: the static equilibrium's total wheel load = the car's weight, a car
//! carried rigidly by a raised and rolled track (rail heights dz ± b·rx), a track moving sideways at
//! vy + V·sy (and the creep offset f22·sy/k_y of a skewed track), the wheel forces' difference
//! k_y·g from the gauge irregularity (y_L,R = y_a ± g/2), the car's vertical momentum balance under
//! Newmark's average acceleration (converged contact forces), seed 001 eq. 6 for the wind load at
//! the static start, and the resource-directory lookup of a relative `vehicle_data` path.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::needless_range_loop)]

use std::path::PathBuf;

use fmi2_export::{Environment, NoLog};
use vehicle::data::BUNDLED;
use vehicle::model::Parameters;
use vehicle::Vehicle;

/// Speed V (the parameters' default), m/s.
const V: f64 = 200.0 / 3.6;
/// Gravity and rolling radius r0 (resources/crh2.toml).
const G: f64 = 9.81;
const R0: f64 = 0.43;
/// Masses of the motor car M (resources/crh2.toml): body, bogie, wheelset, kg.
const M_BODY: f64 = 39045.87155963302;
const M_BOGIE: f64 = 3200.0;
const M_WHEELSET: f64 = 2400.0;
/// The motor car's weight: four axle loads of 135 kN (seed 001 §3.4, the data file's scaling).
const WEIGHT: f64 = 4.0 * 135e3;
/// Static wheel load of the motor car, N.
const P_STATIC: f64 = 135e3 / 2.0;
/// Height of the body CG above the rail: r0 + h_bw + h_sb + h_cs = 0.43 − 0.05 + 0.3 + 0.8 m.
const H_BODY: f64 = R0 - 0.05 + 0.3 + 0.8;
/// Contact data (resources/crh2.toml): f22, N; k_y per wheel, N/m.
const F22: f64 = 1.2e7;
const K_Y: f64 = 2.0e7;

fn env(stop: f64) -> Environment {
    Environment {
        stop_time: Some(stop),
        ..Environment::default()
    }
}

/// One motor car on the Hertz contact, initialised.
fn hertz_car(irregularity: &str, dt_max: f64) -> Vehicle {
    let mut v = Vehicle::with_params(Parameters {
        n_cars: 1,
        formation: "M".into(),
        contact: "hertz".into(),
        irregularity: irregularity.into(),
        dt_max,
        ..Parameters::default()
    });
    v.init(&env(30.0), &NoLog).unwrap();
    v
}

/// Hertz compression δ = G·P^{2/3}, G = 4.57·R^−0.149·1e-8 m/N^{2/3} (doc/model.html).
fn compression(p: f64) -> f64 {
    4.57 * R0.powf(-0.149) * 1e-8 * p.powf(2.0 / 3.0)
}

/// The initial Hertz equilibrium on an irregular track carries the car's weight: ΣP = 4 × 135 kN
/// (vertical force balance of the static solve; the rail heights change only how it is shared).
#[test]
fn the_initial_hertz_equilibrium_carries_the_weight_on_an_irregular_track() {
    let v = hertz_car("german_high", 1e-3);
    let o = v.model().unwrap().outputs();
    let total: f64 = o.wheel[..4].iter().map(|w| w.p[0] + w.p[1]).sum();
    println!("ΣP − W = {:.3e} N", total - WEIGHT);
    // The fixed point stops at |Δu| < 1e-14 m, k_H ≈ 1.2e9 N/m: a residual ≪ 1 mN per wheel.
    assert!(
        (total - WEIGHT).abs() < 1e-8 * WEIGHT,
        "ΣP = {total} N vs the weight {WEIGHT} N"
    );
    // The irregularity does load the wheels unevenly (else the check would be the flat-track one).
    let spread = o.wheel[..4]
        .iter()
        .flat_map(|w| w.p)
        .map(|p| (p - P_STATIC).abs())
        .fold(0.0, f64::max);
    assert!(spread > 100.0, "largest |P − P_s| = {spread} N");
    // The force on the track is the wheels' (ΣFz = −ΣP): the static state carries the car's weight.
    let fz: f64 = o.wheel[..4].iter().map(|w| w.on_track[1]).sum();
    assert!((fz + WEIGHT).abs() < 1e-8 * WEIGHT, "ΣFz = {fz} N");
}

/// Advance `v` with a communication step `h` to `t_end`, setting the track inputs from `f(t)`
/// (all four wheelsets alike) before each step.
fn run_with_track(v: &mut Vehicle, h: f64, t_end: f64, f: impl Fn(f64) -> [f64; 11]) {
    let n = (t_end / h).round() as usize;
    for s in 0..n {
        let t = s as f64 * h;
        let row = f(t);
        for k in 0..4 {
            v.inputs.track[k] = row;
        }
        v.advance((s + 1) as f64 * h, &NoLog).unwrap();
    }
}

/// A track raised by dz and rolled by rx under every wheelset carries the car rigidly: rail heights
/// z_L,R = dz ± b·rx, so the settled body sits at z = dz, φ = rx, y = −H·rx (a rigid roll about the
/// rail level, H the body CG height), and the wheel loads return to P_s.
#[test]
fn a_raised_and_rolled_track_carries_the_car_rigidly() {
    let (dz, rx) = (2e-3, 1.5e-3);
    let mut v = hertz_car("none", 1e-3);
    // Ease the track in over 1 s (rates = the ramp's slope), then hold it for 24 s.
    let ramp = 1.0;
    run_with_track(&mut v, 1e-2, 25.0, |t| {
        let (s, ds) = if t < ramp {
            (t / ramp, 1.0 / ramp)
        } else {
            (1.0, 0.0)
        };
        let mut r = [0.0; 11];
        r[1] = dz * s;
        r[2] = rx * s;
        r[4] = dz * ds;
        r[5] = rx * ds;
        r
    });
    let m = v.model().unwrap();
    let d = m.body_displacement(0).unwrap();
    let want = [-H_BODY * rx, dz, rx, 0.0, 0.0];
    // The ramp's transient (slowest: the lower sway–roll mode, decaying at ≈ 0.6/s) is down to
    // ~1e-9 of the offsets after 24 s; 1e-8 m (rad) is 5e-6 of them.
    for c in 0..5 {
        assert!(
            (d[c] - want[c]).abs() < 1e-8,
            "body DOF {c}: {} vs {}",
            d[c],
            want[c]
        );
    }
    for w in &m.outputs().wheel[..4] {
        for side in 0..2 {
            assert!(
                (w.p[side] - P_STATIC).abs() < 1e-3,
                "wheel load {} vs P_s",
                w.p[side]
            );
            assert!(w.q[side].abs() < 1e-2, "lateral force {}", w.q[side]);
        }
    }
}

/// Body lateral displacement after `t_end` s of a track moving sideways with the material rate vy and
/// the slope sy under every wheelset (dy = (vy + V·sy)·t at each communication point).
fn sideways(vy: f64, sy: f64, h: f64, t_end: f64) -> (f64, Vehicle) {
    let mut v = hertz_car("none", 1e-3);
    run_with_track(&mut v, h, t_end, |t| {
        let mut r = [0.0; 11];
        r[0] = (vy + V * sy) * t;
        r[3] = vy;
        r[6] = sy;
        r
    });
    let y = v.model().unwrap().body_displacement(0).unwrap()[0];
    (y, v)
}

/// A track moving sideways is followed at its rate along the wheelset vy + V·sy: with the material
/// rate vy the car translates with the rails (no creep, y = vy·t); on a skewed track (slope sy, rails
/// at rest) the wheels slip laterally at V·sy, so each sits f22·sy/k_y behind its rail (creep force
/// f22·ξ = f22·sy balanced by the lateral contact spring), y = V·sy·t − f22·sy/k_y.
#[test]
fn a_sideways_moving_track_is_followed_at_vy_plus_v_times_the_slope() {
    let (w, t_end, h) = (0.05, 24.0, 0.02);
    let (y_moving, vm) = sideways(w, 0.0, h, t_end);
    let (y_skewed, vs) = sideways(0.0, w / V, h, t_end);
    // The start-up transient (slowest: the lower sway–roll mode, decaying at ≈ 0.6/s) is down to
    // ~2e-9 m after 24 s; the trapezoidal rule is exact for motion at constant velocity. 1e-8 m is
    // 2 % of the creep offset (5.4e-4 m) and of the lag v·H/2 a rail held over each step would leave.
    assert!(
        (y_moving - w * t_end).abs() < 1e-8,
        "moving track: y = {y_moving} vs {}",
        w * t_end
    );
    let creep_offset = F22 * (w / V) / K_Y;
    assert!(
        (y_skewed - (w * t_end - creep_offset)).abs() < 1e-8,
        "skewed track: y = {y_skewed} vs {} (creep offset {creep_offset} m)",
        w * t_end - creep_offset
    );
    // The wheel forces: the moving track pushes nothing; on the skewed track the creep force −f22·sy
    // per wheel is balanced by the contact spring, so Q = 0 too.
    for veh in [&vm, &vs] {
        for wf in &veh.model().unwrap().outputs().wheel[..4] {
            for side in 0..2 {
                assert!(wf.q[side].abs() < 1e-2, "Q = {}", wf.q[side]);
            }
        }
    }
}

/// The two wheels of a wheelset see rails y_a ± g/2 (gauge irregularity g), the same wheel motion
/// and rail velocity, so their lateral forces differ by exactly k_y·g (and the wheelset's sum does
/// not depend on g).
#[test]
fn the_gauge_irregularity_splits_the_wheel_lateral_forces_by_k_y_times_g() {
    let mut v = hertz_car("german_high", 1e-3);
    let mut largest = 0.0f64;
    for s in 1..=200 {
        v.advance(s as f64 * 1e-3, &NoLog).unwrap();
        let m = v.model().unwrap();
        let profile = m.core().profile.as_ref().unwrap();
        for w in &m.outputs().wheel[..4] {
            let g = profile.sample(w.x).r[3];
            let want = K_Y * g;
            let got = w.q[0] - w.q[1];
            // Roundoff of Q ≈ k_y·(mm) ≈ 2e4 N at 1e-16 relative; 1e-6 N is generous.
            assert!(
                (got - want).abs() < 1e-6 + 1e-9 * want.abs(),
                "t = {} s, x = {}: Q_L − Q_R = {got} vs k_y·g = {want}",
                m.time,
                w.x
            );
            largest = largest.max(want.abs());
        }
    }
    assert!(
        largest > 10.0,
        "the gauge irregularity is felt: k_y·g up to {largest} N"
    );
}

/// A step that does not go forward (zero, backward, NaN) is refused on the Hertz branch too.
#[test]
fn the_hertz_branch_refuses_a_step_that_is_not_forward() {
    let mut v = hertz_car("none", 1e-3);
    v.advance(0.01, &NoLog).unwrap();
    let before = v.model().unwrap().clone();
    for t_end in [0.01, 0.005, f64::NAN] {
        let e = v.advance(t_end, &NoLog).unwrap_err();
        assert!(e.message.contains("is not forward"), "to {t_end}: {}", e.message);
        assert_eq!(v.model().unwrap(), &before, "to {t_end}: state untouched");
    }
}

/// Σm·z of the car relative to its static state (body and bogies from the free DOFs, wheelsets from
/// the published loads through the Hertz law, z_wc = z_rail − (G·P^{2/3} − δ_s), averaged over the two
/// wheels) and the net vertical force ΣP − M·g, at the model's current time. `rail(k)` is the mean
/// rail height under wheelset k.
fn vertical_momentum_terms(v: &Vehicle, rail: impl Fn(usize) -> f64) -> (f64, f64) {
    let m = v.model().unwrap();
    let u = m.free_displacement(0).unwrap();
    let ds = compression(P_STATIC);
    let mut mz = M_BODY * u[1] + M_BOGIE * (u[6] + u[11]);
    let mut force = -(M_BODY + 2.0 * M_BOGIE + 4.0 * M_WHEELSET) * G;
    for k in 0..4 {
        let w = &m.outputs().wheel[k];
        let mut zw = 0.0;
        for side in 0..2 {
            assert!(w.p[side] > 0.0, "the wheels stay on the rail");
            zw += 0.5 * (rail(k) - (compression(w.p[side]) - ds));
            force += w.p[side];
        }
        mz += M_WHEELSET * zw;
    }
    (mz, force)
}

/// Largest |(4/h²)(Z_{n+1} − 2Z_n + Z_{n−1}) − (F_{n+1} + 2F_n + F_{n−1})| over a series of (Σm·z, F).
fn three_point_residual(series: &[(f64, f64)], h: f64) -> f64 {
    let mut worst = 0.0f64;
    for n in 1..series.len() - 1 {
        let (a, b, c) = (series[n - 1], series[n], series[n + 1]);
        let lhs = 4.0 / (h * h) * (c.0 - 2.0 * b.0 + a.0);
        let rhs = c.1 + 2.0 * b.1 + a.1;
        worst = worst.max((lhs - rhs).abs());
    }
    worst
}

/// Under Newmark's average acceleration every DOF obeys u_{n+1} − 2u_n + u_{n−1} =
/// (h²/4)(a_{n+1} + 2a_n + a_{n−1}); summed with the masses over the vertical DOFs (a rigid vertical
/// translation deforms no suspension element) the accelerations are Newton's law for the car,
/// Σm·a_z = ΣP − M·g, with P the converged wheel loads. The dip's rate is fed half as the material
/// rate vz, half as V·sz: the rail height moves along the wheelset at vz + V·sz.
#[test]
fn converged_wheel_loads_satisfy_the_car_vertical_momentum_balance() {
    let h = 1e-3;
    let mut v = hertz_car("none", h);
    // A cosine dip of 0.3 mm over 40 ms under the leading wheelset.
    let (depth, len, t0) = (0.3e-3, 0.04, 0.01);
    let dip = |t: f64| -> (f64, f64) {
        if (t0..t0 + len).contains(&t) {
            let a = 2.0 * std::f64::consts::PI * (t - t0) / len;
            (
                -0.5 * depth * (1.0 - a.cos()),
                -0.5 * depth * a.sin() * 2.0 * std::f64::consts::PI / len,
            )
        } else {
            (0.0, 0.0)
        }
    };
    let mut series = Vec::new();
    let mut deepest = 0.0f64;
    for s in 0..120 {
        let (z, rate) = dip(s as f64 * h);
        v.inputs.track[0][1] = z;
        v.inputs.track[0][4] = 0.5 * rate;
        v.inputs.track[0][7] = 0.5 * rate / V;
        v.advance((s + 1) as f64 * h, &NoLog).unwrap();
        // The rail under wheelset 0 at the end of the step: dz extrapolated with vz + V·sz.
        series.push(vertical_momentum_terms(&v, |k| {
            if k == 0 {
                z + rate * h
            } else {
                0.0
            }
        }));
        let p = v.model().unwrap().outputs().wheel[0].p[0];
        deepest = deepest.max((p - P_STATIC).abs());
    }
    assert!(
        deepest > 0.1 * P_STATIC,
        "the dip loads the wheels: |ΔP| up to {deepest} N"
    );
    let worst = three_point_residual(&series, h);
    // Converged to |Δu| ≤ 1e-13·(1 + |u|) m: k_H·1e-13 ≈ 1e-4 N per wheel; roundoff of Σm·z
    // (≈ 1e-13 kg·m) times 4/h² ≈ 4e-7 N. 0.05 N is a wide margin over both.
    println!("momentum residual up to {worst:.3e} N, |ΔP| up to {deepest:.0} N");
    assert!(worst < 0.05, "momentum residual up to {worst} N");
}

/// The Hertz start on an irregular track: at rest on the rails (net force ΣP − M·g = 0), the
/// wheelsets moving with the rail, so the car's vertical momentum is Π_0 = m_w·V·Σ z_v′(x_j); the
/// first step then obeys the Newmark update M(Z_1 − Z_0) = h·Π_0 + (h²/4)(F_0 + F_1) (the initial
/// accelerations from the equation of motion), and the later steps the three-point relation.
#[test]
fn the_hertz_start_carries_the_rails_momentum_into_the_first_step() {
    let h = 1e-3;
    let mut v = hertz_car("german_high", h);
    let xs: Vec<f64> = v.model().unwrap().outputs().wheel[..4]
        .iter()
        .map(|w| w.x)
        .collect();
    let rail_at = |v: &Vehicle, k: usize| {
        let m = v.model().unwrap();
        m.core()
            .profile
            .as_ref()
            .unwrap()
            .sample(m.outputs().wheel[k].x)
            .r[0]
    };
    let profile = v.model().unwrap().core().profile.clone().unwrap();
    let momentum: f64 = xs.iter().map(|&x| M_WHEELSET * V * profile.sample(x).d1[0]).sum();
    let mut series = vec![vertical_momentum_terms(&v, |k| rail_at(&v, k))];
    for s in 1..=60 {
        v.advance(s as f64 * h, &NoLog).unwrap();
        series.push(vertical_momentum_terms(&v, |k| rail_at(&v, k)));
    }
    let (z0, f0) = series[0];
    let (z1, f1) = series[1];
    assert!(f0.abs() < 1e-8 * WEIGHT, "static start: ΣP − Mg = {f0} N");
    assert!(
        momentum.abs() * h > 1e-3,
        "the rails move: Π_0 = {momentum} kg·m/s"
    );
    // In force units, (4/h²)(Z_1 − Z_0 − h·Π_0) = F_0 + F_1; roundoff as in the three-point relation.
    let first = 4.0 / (h * h) * (z1 - z0 - h * momentum) - (f0 + f1);
    let worst = three_point_residual(&series, h);
    println!("first step residual {first:.3e} N, later {worst:.3e} N (Π_0 = {momentum:.2} kg·m/s)");
    assert!(first.abs() < 0.05, "first step: residual {first} N");
    assert!(worst < 0.05, "later steps: residual {worst} N");
}

/// The bundled data with derivative coefficients dC/dα ≠ 0 on the barrier head car.
fn data_with_slopes() -> String {
    let head = "[aerodynamics.barrier.head]";
    let at = BUNDLED.find(head).unwrap();
    let rest = &BUNDLED[at..];
    let end = rest.find("yaw_exponent").unwrap();
    let block = &rest[..end];
    let patched = block
        .replace("d_side = 0.0", "d_side = 0.8")
        .replace("d_lift = 0.0", "d_lift = -1.3")
        .replace("d_moment = 0.0", "d_moment = 0.45");
    assert_ne!(block, patched);
    format!("{}{}{}", &BUNDLED[..at], patched, &rest[end..])
}

fn scratch_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("vehh-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The static start includes the buffeting load of seed 001 eq. 6 at the car centre (yaw exponent 0):
/// F = ½ρV_R²A·C + ρAU·C·u + ½ρV_R²A·C'·w/U (×H for the moment), carried by the wheels: ΣFy = F_y,
/// ΣFz = F_lift − W, ΣMx = M_x − H_cg·F_y (moment balance about the rail-level axis).
#[test]
fn the_static_start_carries_the_vertical_buffeting_load_of_seed_eq_6() {
    let dir = scratch_dir("wind");
    let path = dir.join("slopes.toml");
    std::fs::write(&path, data_with_slopes()).unwrap();
    let (u_mean, x0) = (20.0, 30.0);
    for contact in ["displacement", "hertz"] {
        let mut v = Vehicle::with_params(Parameters {
            n_cars: 1,
            formation: "M".into(),
            contact: contact.into(),
            irregularity: "none".into(),
            vehicle_data: path.display().to_string(),
            wind_speed: u_mean,
            x0,
            ..Parameters::default()
        });
        v.init(&env(2.0), &NoLog).unwrap();
        let m = v.model().unwrap();
        // The car centre lies l_s + l_w = 10 m behind the leading wheelset.
        let (u, w) = m.core().field.as_ref().unwrap().sample(x0 - 10.0, 0.0);
        assert!(w.abs() > 0.05, "a vertical gust to see: w = {w}");
        let (rho, len, href) = (1.225, 25.7, 3.7);
        let area = len * href;
        let vr2 = V * V + u_mean * u_mean;
        let coef = |c: f64, dc: f64, arm: f64| {
            arm * (0.5 * rho * vr2 * area * c
                + rho * area * u_mean * c * u
                + 0.5 * rho * vr2 * area * dc * w / u_mean)
        };
        // Barrier head car (resources/crh2.toml) with the slopes above.
        let fy = coef(0.0699582056897, 0.8, 1.0);
        let fl = coef(0.0139238379298, -1.3, 1.0);
        let mx = coef(-0.00577150359092, 0.45, href);
        let o = m.outputs();
        let sum = |c: usize| o.wheel[..4].iter().map(|w| w.on_track[c]).sum::<f64>();
        let want = [fy, fl - WEIGHT, mx - H_BODY * fy];
        println!(
            "{contact}: Σ on_track {:?} vs eq. 6 {want:?}",
            [sum(0), sum(1), sum(2)]
        );
        for c in 0..3 {
            let tol = 1e-7 * want[c].abs().max(1e3);
            assert!(
                (sum(c) - want[c]).abs() < tol,
                "{contact}: component {c}: {} vs {} by eq. 6",
                sum(c),
                want[c]
            );
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

/// A relative `vehicle_data` path that does not exist in the working directory is looked up in the
/// FMU's resource folder; one that exists is taken as it is.
#[test]
fn a_relative_vehicle_data_path_falls_back_to_the_resource_folder() {
    let dir = scratch_dir("resources");
    let name = "vehh_resource_only.toml";
    std::fs::write(dir.join(name), data_with_slopes()).unwrap();
    assert!(
        !PathBuf::from(name).exists(),
        "{name} must not exist in the working directory"
    );
    let init = |vehicle_data: &str| {
        let mut v = Vehicle::with_params(Parameters {
            n_cars: 1,
            formation: "M".into(),
            irregularity: "none".into(),
            vehicle_data: vehicle_data.into(),
            ..Parameters::default()
        });
        let e = Environment {
            resource_dir: Some(dir.clone()),
            ..env(1.0)
        };
        v.init(&e, &NoLog).map(|_| v)
    };
    let v = init(name).unwrap();
    let head = &v.model().unwrap().core().data.aerodynamics.barrier.head;
    assert_eq!((head.d_side, head.d_lift, head.d_moment), (0.8, -1.3, 0.45));
    // Tests run in the package directory, where resources/crh2.toml exists (the resource folder
    // has no such file): the bundled slopes (0) come from the working directory.
    let v = init("resources/crh2.toml").unwrap();
    let head = &v.model().unwrap().core().data.aerodynamics.barrier.head;
    assert_eq!(head.d_side, 0.0);
    std::fs::remove_dir_all(&dir).ok();
}
