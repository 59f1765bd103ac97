//! The windshield's modal state, gangway force and load histories against hand computations from
//! the model's equations (doc/model.html): closed-form step responses of eq. 19, the end-wall
//! reaction Fy = Σ n_y Σ_k (s_k/b)(F_k − m_k ẅ_k) − k_y dy − c_y vy, Fz = −k_z dz − c_z vz, and
//! the load histories' own definitions (first sample after t by a linear scan, time invariance).
#![allow(clippy::unwrap_used, clippy::expect_used)]

use std::f64::consts::PI;
use std::path::Path;

use fmi2_export::{Environment, NoLog};
use windshield::load::{Projection, SampledLoad, SyntheticLoad, SyntheticSpec};
use windshield::mapping::Surface;
use windshield::modal::{default_data, ModalData, DEFAULT_LAYOUT};
use windshield::model::{Inputs, Model, Parameters};
use windshield::pressure::PressureRecord;

/// Three modes (f Hz, ζ, M kg) and three test points (s m, h m, S m², φ_1…φ_3): small enough to
/// check every sum by hand, with distinct levers s_k/b and mode shapes of both signs (three modes,
/// not two: a state laid out per side as 2n values must not look right by accident for n = 2).
const MODES: [(f64, f64, f64); 3] = [(9.0, 0.05, 1.6), (23.0, 0.08, 0.9), (41.0, 0.03, 0.7)];
const N: usize = MODES.len();
const POINTS: [(f64, f64, f64, [f64; N]); 3] = [
    (0.05, 0.8, 0.30, [0.7, 1.1, -0.6]),
    (0.12, 1.9, 0.45, [1.0, -0.4, 0.8]),
    (0.20, 2.9, 0.25, [0.5, 0.9, 1.2]),
];
/// Surface width b (m) and rubber mass per area ρ_s (kg/m²) of the parameter defaults.
const B: f64 = 0.24;
const RHO_S: f64 = 21.6;

fn write_data(dir: &Path) {
    let mut modes = String::from("mode,frequency_hz,damping_ratio,modal_mass_kg\n");
    for (i, (f, z, m)) in MODES.iter().enumerate() {
        modes.push_str(&format!("{},{f},{z},{m}\n", i + 1));
    }
    let mut shapes = String::from("point,s_m,h_m,area_m2,phi_1,phi_2,phi_3\n");
    for (k, (s, h, a, phi)) in POINTS.iter().enumerate() {
        shapes.push_str(&format!(
            "{},{s},{h},{a},{},{},{}\n",
            k + 1,
            phi[0],
            phi[1],
            phi[2]
        ));
    }
    std::fs::write(dir.join("modes.csv"), modes).unwrap();
    std::fs::write(dir.join("shapes.csv"), shapes).unwrap();
}

fn params(dir: &Path) -> Parameters {
    Parameters {
        modal_data: dir.display().to_string(),
        n_modes: N as i32,
        // Speed 0 below: the synthetic load q·[…] is exactly 0 but its generator is in the loop.
        load_source: "synthetic+inputs".into(),
        integrator: "exact".into(),
        stiffness_y: 4.0e4,
        stiffness_z: 7.0e4,
        damping_y: 300.0,
        damping_z: 800.0,
        mp_point: [1; 12],
        ..Parameters::table_defaults()
    }
}

/// The hand solution of one side at time t from rest under constant forcing (eq. 19): per mode
/// (y, ẏ, ÿ) of ÿ + 2ζωẏ + ω²y = f, y(0) = ẏ(0) = 0, with
/// f_i = (1/M_i) Σ_k φ_i(k)·(−S_k p_k) + (Γ_i/M_i)(2ζ_iω_i v_b + ω_i² u_b), Γ_i = Σ_k φ_i(k) ρ_s S_k s_k/b.
fn side_by_hand(p: &[f64; 3], ub: f64, vb: f64, t: f64) -> [[f64; 3]; N] {
    let mut out = [[0.0; 3]; N];
    for (i, &(f_hz, zeta, m)) in MODES.iter().enumerate() {
        let w = 2.0 * PI * f_hz;
        let gamma: f64 = POINTS
            .iter()
            .map(|&(s, _, a, phi)| phi[i] * RHO_S * a * s / B)
            .sum();
        let pressure: f64 = POINTS
            .iter()
            .zip(p)
            .map(|(&(_, _, a, phi), pk)| phi[i] * -a * pk)
            .sum();
        let f = pressure / m + gamma / m * (2.0 * zeta * w * vb + w * w * ub);
        out[i] = step_response(f, w, zeta, t);
    }
    out
}

/// (y, ẏ, ÿ) at t of ÿ + 2ζωẏ + ω²y = f from rest: y = (f/ω²)[1 − e^{−ζωt}(cos ω_d t + (ζω/ω_d) sin ω_d t)].
fn step_response(f: f64, w: f64, zeta: f64, t: f64) -> [f64; 3] {
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let (e, (sn, cs)) = ((-zeta * w * t).exp(), (wd * t).sin_cos());
    [
        f / (w * w) * (1.0 - e * (cs + zeta * w / wd * sn)),
        f / wd * e * sn,
        f * e * (cs - zeta * w / wd * sn),
    ]
}

/// Hand value of (Fy, Fz) at t and the sum of the magnitudes of its terms (the rounding scale).
fn forces_by_hand(p: &[[f64; 3]; 2], u: &Inputs, par: &Parameters, t: f64) -> ((f64, f64), f64) {
    let (mut fy, mut scale) = (0.0, 0.0);
    for (side, n_y) in [(0, 1.0), (1, -1.0)] {
        let modal = side_by_hand(&p[side], n_y * u.dy, n_y * u.vy, t);
        for (k, &(s, _, a, phi)) in POINTS.iter().enumerate() {
            let f_k = -a * p[side][k];
            let acc: f64 = (0..N).map(|i| phi[i] * modal[i][2]).sum();
            let inertia = RHO_S * a * acc;
            fy += n_y * s / B * (f_k - inertia);
            scale += s / B * (f_k.abs() + inertia.abs());
        }
    }
    let bellows_y = -par.stiffness_y * u.dy - par.damping_y * u.vy;
    let fz = -par.stiffness_z * u.dz - par.damping_z * u.vz;
    let scale = scale + bellows_y.abs() + fz.abs();
    ((fy + bellows_y, fz), scale)
}

fn env(start_time: f64) -> Environment {
    Environment {
        instance_name: "hand".into(),
        start_time,
        ..Environment::default()
    }
}

fn inputs(p: &[[f64; 3]; 2]) -> Inputs {
    let mut u = Inputs {
        speed: 0.0,
        dy: 0.004,
        dz: -0.003,
        vy: 0.05,
        vz: 0.02,
        ..Inputs::default()
    };
    for (row, side) in u.p.iter_mut().zip(p) {
        row[..3].copy_from_slice(side);
    }
    u
}

/// Modal coordinates, responses and velocities of both sides against the closed-form step response.
#[test]
fn modal_state_of_both_sides_is_the_closed_form_step_response() {
    let dir = tempfile::tempdir().unwrap();
    write_data(dir.path());
    let par = params(dir.path());
    let mut model = Model::new(&par, &env(0.0), &NoLog).unwrap();
    let p = [[150.0, -80.0, 220.0], [-60.0, 310.0, 40.0]];
    let u = inputs(&p);
    let h = 1e-3;
    for n in 1..=300 {
        let t = n as f64 * h;
        model.step(t, &u, &par).unwrap();
        for (side, n_y) in [(0, 1.0), (1, -1.0)] {
            let modal = side_by_hand(&p[side], n_y * u.dy, n_y * u.vy, t);
            // Exact discrete solution of a linear ODE: only rounding (≈ 1e-16 per operation over
            // a few thousand sub-steps) separates it from the closed form; 1e-9 of the static
            // deflection f/ω² (ẏ: f/ω) leaves that a factor of 1e3; f_i = ÿ_i(0).
            let rest = side_by_hand(&p[side], n_y * u.dy, n_y * u.vy, 0.0);
            let omega = |i: usize| 2.0 * PI * MODES[i].0;
            let y_scale = (0..N)
                .map(|i| rest[i][2].abs() / omega(i).powi(2))
                .fold(0.0, f64::max);
            let v_scale = (0..N).map(|i| rest[i][2].abs() / omega(i)).fold(0.0, f64::max);
            for (i, m) in modal.iter().enumerate() {
                let q = model.q(side, i);
                assert!(
                    (q - m[0]).abs() < 1e-9 * y_scale,
                    "t = {t}, side {side}, mode {i}: q = {q} vs {}",
                    m[0]
                );
            }
            assert_eq!(model.q(side, N), 0.0, "no mode beyond n_modes");
            for (k, &(_, _, _, phi)) in POINTS.iter().enumerate() {
                let (w, v) = model.response(side, k);
                let w_hand: f64 = (0..N).map(|i| phi[i] * modal[i][0]).sum();
                let v_hand: f64 = (0..N).map(|i| phi[i] * modal[i][1]).sum();
                assert!(
                    (w - w_hand).abs() < 1e-9 * y_scale,
                    "t = {t}, side {side}, point {k}: w {w} vs {w_hand}"
                );
                assert!(
                    (v - v_hand).abs() < 1e-9 * v_scale,
                    "t = {t}, side {side}, point {k}: v {v} vs {v_hand}"
                );
            }
        }
    }
}

/// The gangway force on car j+1's end against the doc's Σ n_y Σ_k (s_k/b)(F_k − m_k ẅ_k) − k dy − c v.
#[test]
fn gangway_force_is_the_lever_share_of_load_minus_inertia_plus_the_bellows() {
    let dir = tempfile::tempdir().unwrap();
    write_data(dir.path());
    let par = params(dir.path());
    let mut model = Model::new(&par, &env(0.0), &NoLog).unwrap();
    let p = [[150.0, -80.0, 220.0], [-60.0, 310.0, 40.0]];
    let u = inputs(&p);
    // t = 0 first: the outputs an FMI master reads right after initialisation (state at rest,
    // ÿ_i = f_i), before the synthetic generator has produced a sample.
    let h = 1e-3;
    for n in 0..=300 {
        let t = n as f64 * h;
        if n > 0 {
            model.step(t, &u, &par).unwrap();
        }
        let (fy, fz) = model.forces(&u, &par);
        let ((fy_hand, fz_hand), scale) = forces_by_hand(&p, &u, &par, t);
        // Same rounding argument as for the modal state; the terms summed are O(scale).
        assert!(
            (fy - fy_hand).abs() < 1e-9 * scale,
            "t = {t}: Fy = {fy} vs {fy_hand} (scale {scale})"
        );
        assert!(
            (fz - fz_hand).abs() < 1e-12 * scale,
            "t = {t}: Fz = {fz} vs {fz_hand}"
        );
    }
    // Fz by hand once more: −7e4·(−0.003) − 800·0.02 = 210 − 16 = 194 N.
    assert!((model.forces(&u, &par).1 - 194.0).abs() < 1e-9);
}

fn surface() -> Surface {
    Surface {
        width: DEFAULT_LAYOUT.width,
        height: DEFAULT_LAYOUT.height,
    }
}

/// The synthetic load started at t0 = 0.37 s, trimmed and extended as a run does, equals the one
/// started at 0 shifted by t0 (its definition depends on t − t0 only); and adds nothing before any sample.
#[test]
fn synthetic_load_depends_only_on_the_time_since_its_start() {
    let data = default_data();
    let proj = Projection::new(&data, 6, surface().width);
    let spec = |t0: f64| SyntheticSpec {
        dt: 5e-5,
        seed: 11,
        position: 2,
        scale: 1.0,
        t0,
    };
    let t0 = 0.37;
    let mut a = SyntheticLoad::new(spec(0.0), &data, &proj, surface()).unwrap();
    let mut b = SyntheticLoad::new(spec(t0), &data, &proj, surface()).unwrap();
    let mut out = vec![0.0; 14];
    b.add_to(t0, 1.0, &mut out);
    assert_eq!(out, vec![0.0; 14], "no samples yet: nothing to add");
    let h = 1e-3;
    let mut largest: f64 = 0.0;
    for n in 0..200 {
        let tau = n as f64 * h;
        // As Model::step does: drop what the step no longer needs, generate a little past its end.
        a.trim(tau);
        b.trim(t0 + tau);
        a.ensure(tau + h + 0.02);
        b.ensure(t0 + tau + h + 0.02);
        for m in 0..7 {
            // Off the grid (x.3 samples), so both sides interpolate between the same two samples.
            let tm = tau + (m as f64 * 3.0 + 0.3) * 5e-5;
            let (mut oa, mut ob) = (vec![0.0; 14], vec![0.0; 14]);
            a.add_to(tm, 1.0, &mut oa);
            b.add_to(t0 + tm, 1.0, &mut ob);
            for c in 0..14 {
                largest = largest.max(oa[c].abs());
                // (t0 + τ) − t0 differs from τ by rounding, ~1e-16 s = 2e-12 of a sample interval.
                assert!(
                    (oa[c] - ob[c]).abs() <= 1e-9 * oa[c].abs().max(1e-3),
                    "τ = {tm}, channel {c}: {} vs {}",
                    oa[c],
                    ob[c]
                );
            }
        }
    }
    assert!(largest > 0.0, "the comparison saw a load");
}

/// SampledLoad::next_breakpoint against a linear scan for the first sample strictly after t, on a
/// record judged uniform (jitter 4e-10 of dt) queried between the grid and the jittered samples.
#[test]
fn next_breakpoint_is_the_first_sample_after_t_on_a_jittered_uniform_record() {
    let data = default_data();
    let proj = Projection::new(&data, 1, surface().width);
    let dt = 1e-3;
    let n = 200;
    // Jitter ±4e-13 s = ±4e-10·dt (inside the uniform test's 1e-9·dt); the ends stay on the grid.
    let jitter = |i: usize| {
        if i == 0 || i == n - 1 {
            0.0
        } else {
            [4e-13, -4e-13, 0.0][i % 3]
        }
    };
    let mut text = String::from("time,a\nside,left\ns_m,0.1\nh_m,1\n");
    for i in 0..n {
        text.push_str(&format!("{},{}\n", i as f64 * dt + jitter(i), i % 5));
    }
    let rec = PressureRecord::parse(&text, "p.csv").unwrap();
    let load = SampledLoad::from_record(&rec, &data, &proj, surface(), false, "p.csv").unwrap();
    let reference = |t: f64| {
        rec.times
            .iter()
            .copied()
            .find(|&x| x > t)
            .unwrap_or(f64::INFINITY)
    };
    let mut checked = 0;
    for i in 0..n {
        let grid = i as f64 * dt;
        for t in [grid - 2e-13, grid + 2e-13, grid + 0.5 * dt, rec.times[i]] {
            assert_eq!(load.next_breakpoint(t), reference(t), "t = {t:e} (sample {i})");
            checked += 1;
        }
    }
    assert_eq!(checked, 4 * n);
}

/// With no fluctuation (synthetic_scale 0) the synthetic load is the steady p_k = ½ρV²·C̄p(h_k/H),
/// C̄p = −(0.05 + 0.10(1 − η)²): both sides' modal coordinates are its closed-form step response.
#[test]
fn steady_synthetic_load_is_half_rho_v_squared_times_the_mean_coefficient() {
    let dir = tempfile::tempdir().unwrap();
    write_data(dir.path());
    let par = Parameters {
        load_source: "synthetic".into(),
        synthetic_scale: 0.0,
        rho_air: 1.2,
        ..params(dir.path())
    };
    let mut model = Model::new(&par, &env(0.0), &NoLog).unwrap();
    let u = Inputs {
        speed: 97.0,
        ..Inputs::default()
    };
    let q = 0.5 * 1.2 * 97.0 * 97.0;
    let p: Vec<f64> = POINTS
        .iter()
        .map(|&(_, h, _, _)| q * -(0.05 + 0.10 * (1.0 - h / 3.5_f64).powi(2)))
        .collect();
    let p = [p[0], p[1], p[2]];
    let rest = side_by_hand(&p, 0.0, 0.0, 0.0);
    let y_scale = (0..N)
        .map(|i| rest[i][2].abs() / (2.0 * PI * MODES[i].0).powi(2))
        .fold(0.0, f64::max);
    for n in 1..=120 {
        let t = n as f64 * 2.5e-3;
        model.step(t, &u, &par).unwrap();
        let modal = side_by_hand(&p, 0.0, 0.0, t);
        for side in 0..2 {
            for (i, m) in modal.iter().enumerate() {
                // The exact integrator on a constant load: rounding only (see the step-response test).
                let y = model.q(side, i);
                assert!(
                    (y - m[0]).abs() < 1e-9 * y_scale,
                    "t = {t}, side {side}, mode {i}: {y} vs {}",
                    m[0]
                );
            }
        }
    }
}

/// The synthetic modal load's variance per channel against its definition with unit-variance,
/// independent processes: Var = ½(Σ_k a_k)² + ½Σ_bands(Σ_{k in band} a_k)², a_k = (φ(k)/M)(−S_k)C′p(η_k)·1.3.
#[test]
fn synthetic_fluctuation_has_the_variance_of_its_definition() {
    let data = default_data();
    let proj = Projection::new(&data, 6, surface().width);
    let spec = SyntheticSpec {
        dt: 5e-5,
        seed: 5,
        position: 2,
        scale: 1.0,
        t0: 0.0,
    };
    let mut load = SyntheticLoad::new(spec, &data, &proj, surface()).unwrap();
    // 30 s: about 2·79 Hz·30 s ≈ 4700 independent samples of a 1–80 Hz process, so a sample
    // variance is within √(2/4700) ≈ 2 % (1σ) of the true one; 12 % is 6σ.
    let samples = 600_000;
    let mut sums = vec![(0.0, 0.0); 14];
    for n in 0..samples {
        let t = n as f64 * 5e-5;
        if n % 20_000 == 0 {
            load.trim(t);
            load.ensure(t + 1.01);
        }
        let mut out = vec![0.0; 14];
        load.add_to(t, 1.0, &mut out);
        for (s, v) in sums.iter_mut().zip(&out) {
            s.0 += v;
            s.1 += v * v;
        }
    }
    let cp_rms = |eta: f64| (0.02 + 0.08 * (1.0 - eta).powi(2)) * 1.3;
    let mut checked = 0;
    for (c, &(sum, sq)) in sums.iter().enumerate() {
        let mean = sum / samples as f64;
        let var = sq / samples as f64 - mean * mean;
        // Channel c of a side: modes 0…5 (φ_i/M_i), then the reaction (s_k/b); both sides alike.
        let coef = |k: usize| match c % 7 {
            6 => data.points[k].s / surface().width,
            i => data.points[k].phi[i] / data.modes[i].modal_mass_kg,
        };
        let (mut common, mut bands, mut size) = (0.0, [0.0; 5], 0.0);
        for (k, pt) in data.points.iter().enumerate() {
            let eta = pt.h / surface().height;
            let a = coef(k) * -pt.area * cp_rms(eta);
            common += a;
            bands[((eta * 5.0) as usize).min(4)] += a;
            size += a.abs();
        }
        let expected = 0.5 * common * common + 0.5 * bands.iter().map(|b| b * b).sum::<f64>();
        // A shape antisymmetric in h cancels to rounding (mode 6 here): a floor of 1e-9·(Σ|a_k|)².
        assert!(
            (var - expected).abs() < 0.12 * expected + 1e-9 * size * size,
            "channel {c}: variance {var:e} vs {expected:e}"
        );
        if expected > 1e-6 * size * size {
            checked += 1;
        }
    }
    // Modes 1–5 and the reaction channel on both sides carry the fluctuation.
    assert!(checked >= 10, "{checked} channels with a fluctuation");
}

/// A repeated record starting at 0.5 s has period span + one interval = 0.4 s: values and
/// breakpoints in later periods are those of the first, by hand (pressures 0, 10, 40, 20 Pa).
#[test]
fn a_repeated_record_starting_late_has_the_period_span_plus_one_interval() {
    let data = default_data();
    let proj = Projection::new(&data, 1, surface().width);
    let text = "time,a\nside,left\ns_m,0.1\nh_m,1\n0.5,0\n0.6,10\n0.7,40\n0.8,20\n";
    let rec = PressureRecord::parse(text, "p.csv").unwrap();
    let load = SampledLoad::from_record(&rec, &data, &proj, surface(), true, "p.csv").unwrap();
    // One CFD point: every area unit averages its pressure p, so mode 1 gets −Σ_k φ_1(k)S_k p / M_1.
    let g: f64 = data.points.iter().map(|pt| -pt.phi[0] * pt.area).sum::<f64>() / data.modes[0].modal_mass_kg;
    for (t, p) in [
        (0.65, 25.0),
        (0.85, 10.0),
        (0.95, 5.0),
        (1.15, 30.0),
        (1.25, 10.0),
        (1.55, 30.0),
        (2.05, 10.0),
    ] {
        let mut out = vec![0.0; 4];
        load.add_to(t, &mut out);
        assert!(
            (out[0] - g * p).abs() < 1e-9 * (g * 40.0).abs(),
            "t = {t}: {} vs {}",
            out[0],
            g * p
        );
    }
    for (t, next) in [(0.85, 0.9), (0.95, 1.0), (1.15, 1.2), (1.25, 1.3), (1.65, 1.7)] {
        let b = load.next_breakpoint(t);
        assert!((b - next).abs() < 1e-12, "after {t}: {b} vs {next}");
    }
}

/// rk45 with all nine bundled modes (the most the data has; a right-hand side sized for fewer
/// would fail): every modal coordinate follows the closed-form step response to well within rtol.
#[test]
fn rk45_with_all_nine_bundled_modes_follows_the_closed_form_step_response() {
    let par = Parameters {
        n_modes: 9,
        load_source: "inputs".into(),
        integrator: "rk45".into(),
        rtol: 1e-10,
        atol: 1e-15,
        ..Parameters::table_defaults()
    };
    let mut model = Model::new(&par, &env(0.0), &NoLog).unwrap();
    let data =
        ModalData::from_folder(&Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/modal")).unwrap();
    assert_eq!(data.modes.len(), 9);
    let mut u = Inputs::default();
    let npts = data.points.len();
    for k in 0..npts {
        u.p[0][k] = 120.0 + 15.0 * k as f64;
        u.p[1][k] = -90.0 + 11.0 * (k % 7) as f64;
    }
    // f_i = (1/M_i) Σ_k φ_i(k)·(−S_k p_k) per side (no base motion).
    let f: Vec<[f64; 2]> = (0..9)
        .map(|i| {
            let side = |s: usize| {
                data.points
                    .iter()
                    .zip(&u.p[s])
                    .map(|(pt, pk)| pt.phi[i] * -pt.area * pk)
                    .sum::<f64>()
                    / data.modes[i].modal_mass_kg
            };
            [side(0), side(1)]
        })
        .collect();
    let y_scale = (0..9)
        .map(|i| f[i][0].abs().max(f[i][1].abs()) / data.modes[i].omega().powi(2))
        .fold(0.0, f64::max);
    let h = 2e-3;
    for n in 1..=100 {
        let t = n as f64 * h;
        model.step(t, &u, &par).unwrap();
        for (i, (m, fi)) in data.modes.iter().zip(&f).enumerate() {
            for (side, &f_side) in fi.iter().enumerate() {
                let y = step_response(f_side, m.omega(), m.damping_ratio, t)[0];
                // rtol 1e-10 per step, accumulated over a few hundred steps: 1e-6 is a wide margin.
                let q = model.q(side, i);
                assert!(
                    (q - y).abs() < 1e-6 * y_scale,
                    "t = {t}, side {side}, mode {i}: {q} vs {y}"
                );
            }
        }
    }
}

/// An infinite pressure on the right part's point 1 makes that part's y_1 non-finite first (state
/// layout per side: y_1…y_n, ẏ_1…ẏ_n): the error names the right part, mode 1, while the left stays finite.
#[test]
fn a_non_finite_state_is_reported_with_its_part_and_mode() {
    let dir = tempfile::tempdir().unwrap();
    write_data(dir.path());
    let par = Parameters {
        load_source: "inputs".into(),
        ..params(dir.path())
    };
    let mut model = Model::new(&par, &env(0.0), &NoLog).unwrap();
    let mut u = inputs(&[[150.0, -80.0, 220.0], [0.0; 3]]);
    u.p[1][0] = f64::INFINITY;
    let e = model.step(1e-3, &u, &par).unwrap_err().to_string();
    assert!(e.contains("right part, mode 1, y = "), "{e}");
    assert!(
        (0..N).all(|i| model.q(0, i).is_finite()),
        "the left part is untouched"
    );
}

/// The outputs read right after initialisation include the synthetic load: at 97 m/s with the state
/// at rest, Fy at t0 equals its limit after a first step of 1 ns (the state moves by ≈ a·dt², the
/// load by ṗ·1 ns), also with a start time other than 0. (The steady part alone gives Fy = 0 here:
/// equal on both sides; the fluctuation, independent per side, does not.)
#[test]
fn the_force_read_at_the_start_time_includes_the_synthetic_load() {
    let dir = tempfile::tempdir().unwrap();
    write_data(dir.path());
    let par = Parameters {
        load_source: "synthetic".into(),
        ..params(dir.path())
    };
    let u = Inputs {
        speed: 97.0,
        ..Inputs::default()
    };
    for t0 in [0.0, 0.37] {
        let mut model = Model::new(&par, &env(t0), &NoLog).unwrap();
        let (at_start, _) = model.forces(&u, &par);
        model.step(t0 + 1e-9, &u, &par).unwrap();
        let (after, _) = model.forces(&u, &par);
        assert!(
            after.abs() > 1.0,
            "the steady load must move the gangway: {after} N"
        );
        assert!(
            (at_start - after).abs() < 1e-6 * after.abs(),
            "t0 = {t0}: {at_start} N at the start, {after} N after 1 ns"
        );
    }
}
