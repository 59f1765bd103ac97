//! Verification of the bridge model against closed forms: simply supported span frequencies with
//! mesh convergence, static deflection, Frýba's moving force, Rayleigh free decay, full FE vs mode
//! superposition, Matrix Market round trip, steady wind, bad parameters.
//! Run with `--nocapture` to see the measured figures.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::f64::consts::PI;

use bridge::model::{Inputs, Model, Parameters};
use bridge::structure::FeModel;
use bridge::Bridge;
use dynamics::eigen::lowest_modes;
use dynamics::wind::WindSite;
use fmi2_export::{Environment, Unit};

mod support;
use support::crossing;

/// One textbook simply supported span on rigid bearings, no overhang, undamped, no wind.
fn single_span(elements: i32) -> Parameters {
    Parameters {
        n_spans: 1,
        rigid_supports: true,
        span_length: 31.5,
        bearing_spacing: 31.5,
        elements_per_span: elements,
        damping_ratio: 0.0,
        track_eccentricity: 0.0,
        track_height: 0.0,
        ..Parameters::default()
    }
}

fn closed_form(n: f64, p: &Parameters, i: f64) -> f64 {
    let l = p.bearing_spacing;
    n * n * PI / (2.0 * l * l) * (p.deck_e * i / p.deck_mass()).sqrt()
}

/// Share of a mode's generalised mass (φᵀMφ = 1) in component c of the deck (0 = v, 1 = w,
/// 2 = θx), by the lumped deck mass (or mass moment) of the track-line nodes.
fn share(fe: &FeModel, phi: &[f64], c: usize, p: &Parameters) -> f64 {
    let mut e = 0.0;
    for nodes in &fe.track.spans {
        let dx = (nodes[nodes.len() - 1].x - nodes[0].x) / (nodes.len() - 1) as f64;
        for (i, n) in nodes.iter().enumerate() {
            let end = if i == 0 || i == nodes.len() - 1 { 0.5 } else { 1.0 };
            if let Some(d) = n.dofs[c] {
                let mass = if c == 2 { p.deck_mass_moment } else { p.deck_mass() };
                e += end * dx * mass * phi[d] * phi[d];
            }
        }
    }
    e
}

/// (first three vertical, first lateral, first torsional) FE frequencies of a mesh, Hz.
fn span_frequencies(p: &Parameters) -> ([f64; 3], f64, f64) {
    let fe = p.bridge_spec().unwrap().assemble().unwrap();
    let modes = lowest_modes(&fe.k, &fe.m, 14.min(fe.n_dof())).unwrap();
    let (mut vertical, mut lateral, mut torsion) = (Vec::new(), Vec::new(), Vec::new());
    for i in 0..modes.omega2.len() {
        let phi: Vec<f64> = modes.shapes.column(i).iter().copied().collect();
        let f = modes.frequency_hz(i);
        if share(&fe, &phi, 1, p) > 0.9 {
            vertical.push(f);
        } else if share(&fe, &phi, 0, p) > 0.9 {
            lateral.push(f);
        } else if share(&fe, &phi, 2, p) > 0.9 {
            torsion.push(f);
        }
    }
    ([vertical[0], vertical[1], vertical[2]], lateral[0], torsion[0])
}

#[test]
fn span_frequencies_match_the_closed_form_with_mesh_convergence() {
    let mut previous: Option<f64> = None;
    for elements in [4, 8, 16] {
        let p = single_span(elements);
        let (v, lat, tor) = span_frequencies(&p);
        let exact_v: Vec<f64> = (1..=3).map(|n| closed_form(n as f64, &p, p.deck_iy)).collect();
        let exact_l = closed_form(1.0, &p, p.deck_iz);
        let err: Vec<f64> = (0..3).map(|i| v[i] / exact_v[i] - 1.0).collect();
        let err_l = lat / exact_l - 1.0;
        println!(
            "{elements:2} elements: vertical {:.4} {:.4} {:.4} Hz (closed form {:.4} {:.4} {:.4}; errors {:+.3e} {:+.3e} {:+.3e}), lateral {:.4} Hz vs {:.4} ({:+.3e}), torsion {:.4} Hz vs {:.4}",
            v[0], v[1], v[2], exact_v[0], exact_v[1], exact_v[2], err[0], err[1], err[2], lat, exact_l, err_l, tor, p.first_torsional_hz()
        );
        if elements >= 8 {
            for e in err.iter().chain([&err_l]) {
                assert!(e.abs() < 0.005, "frequency error {e} with {elements} elements");
            }
        }
        // Linear torsion elements with consistent mass over-estimate ω by (kh)²/24 + O((kh)⁴),
        // k = π/L, h = L/n (the bar's dispersion relation); the next term is below 3 % of it at n ≥ 4.
        let err_t = tor / p.first_torsional_hz() - 1.0;
        let leading = (PI / elements as f64).powi(2) / 24.0;
        assert!(
            (err_t / leading - 1.0).abs() < 0.05,
            "torsion error {err_t:+.4e} vs (kh)²/24 = {leading:.4e} at {elements} elements"
        );
        // Convergence: the third vertical frequency's error shrinks with refinement.
        if let Some(prev) = previous {
            assert!(
                err[2].abs() < prev.abs(),
                "no convergence: {} then {}",
                prev,
                err[2]
            );
        }
        previous = Some(err[2]);
    }
}

#[test]
fn default_deck_mass_gives_5_1_hz() {
    let p = Parameters::default();
    println!(
        "deck mass {:.0} kg/m, first vertical closed form {:.3} Hz",
        p.deck_mass(),
        p.first_vertical_hz()
    );
    assert!((p.first_vertical_hz() - 5.1).abs() < 0.05);
    // The 10-span FE model: on rigid supports its lowest vertical mode is the simply supported span's
    // (the 0.55 m overhangs sit at the bearings, where the mode barely moves); on piers the span
    // rides on the piers' axial springs, all spans in phase. Independent check: Rayleigh–Ritz with the
    // shapes a·sin(πx/L) (deck bending) and δ (the span's support translation, each pier's top moving
    // δ with its axial stiffness EA/h and a third of its mass, one pier per span):
    // M = [[mL/2, 2mL/π], [2mL/π, m·span_length + m_p h/3]], K = diag(EIπ⁴/(2L³), EA/h).
    let first_vertical = |p: &Parameters| {
        let fe = p.bridge_spec().unwrap().assemble().unwrap();
        let modes = lowest_modes(&fe.k, &fe.m, 60).unwrap();
        (0..modes.omega2.len())
            .find(|&i| {
                let phi: Vec<f64> = modes.shapes.column(i).iter().copied().collect();
                let total: f64 = (0..3).map(|c| share(&fe, &phi, c, p)).sum();
                // A deck mode (most of the unit modal mass in the deck), mostly vertical; the pier-sway
                // modes' deck shares are round-off, whose ratios mean nothing.
                total > 0.5 && share(&fe, &phi, 1, p) > 0.9 * total
            })
            .map(|i| modes.frequency_hz(i))
            .unwrap()
    };
    let rigid = first_vertical(&Parameters {
        rigid_supports: true,
        ..p.clone()
    });
    let on_piers = first_vertical(&p);
    let (m, l) = (p.deck_mass(), p.bearing_spacing);
    let mass = [
        [m * l / 2.0, 2.0 * m * l / PI],
        [
            2.0 * m * l / PI,
            m * p.span_length + p.pier_density * p.pier_area * p.pier_height / 3.0,
        ],
    ];
    let stiff = [
        p.deck_e * p.deck_iy * PI.powi(4) / (2.0 * l.powi(3)),
        p.pier_e * p.pier_area / p.pier_height,
    ];
    // det(K − λM) = 0: a λ² + b λ + c = 0, the lower root.
    let a = mass[0][0] * mass[1][1] - mass[0][1] * mass[1][0];
    let b = -(stiff[0] * mass[1][1] + stiff[1] * mass[0][0]);
    let c = stiff[0] * stiff[1];
    let ritz = ((-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a)).sqrt() / (2.0 * PI);
    println!(
        "10-span model: first vertical mode {on_piers:.4} Hz on piers (Ritz {ritz:.4}), {rigid:.4} Hz on rigid supports"
    );
    assert!(
        (rigid / p.first_vertical_hz() - 1.0).abs() < 1e-3,
        "{rigid} Hz vs {}",
        p.first_vertical_hz()
    );
    // The Ritz shapes leave out the piers' bending and the deck's local deformation at the bearings.
    assert!(
        (on_piers / ritz - 1.0).abs() < 5e-3,
        "{on_piers} Hz vs Ritz {ritz} Hz"
    );
}

fn run_moving_force(p: &Parameters, speed: f64, force: f64, dt: f64) -> Vec<(f64, f64)> {
    let mut b = Bridge::with_params(p.clone());
    b.inputs.fz[0] = force;
    b.inputs.x[0] = 0.0;
    b.init(&Environment::default()).unwrap();
    let l = p.bearing_spacing;
    let n = (l / speed / dt).ceil() as usize;
    let mut out = Vec::with_capacity(n);
    for i in 1..=n {
        let t = i as f64 * dt;
        b.inputs.x[0] = (speed * t).min(l);
        b.advance(t).unwrap();
        out.push((t, b.outputs.mid[0][1]));
    }
    out
}

/// Frýba's series for the midspan deflection of a simply supported beam under a constant force
/// moving at speed v (undamped): w = w0 Σ_j sin(jπ/2)/(j²(j²−α²)) [sin jωt − (α/j) sin j²ω1t],
/// w0 = 2FL³/(π⁴EI), ω = πv/L, α = ω/ω1.
fn fryba_midspan(f: f64, l: f64, ei: f64, m: f64, v: f64, t: f64) -> f64 {
    let w0 = 2.0 * f * l.powi(3) / (PI.powi(4) * ei);
    let omega = PI * v / l;
    let omega1 = PI * PI / (l * l) * (ei / m).sqrt();
    let alpha = omega / omega1;
    let mut s = 0.0;
    for j in 1..=199 {
        let jf = j as f64;
        let sj = (jf * PI / 2.0).sin();
        s += sj / (jf * jf * (jf * jf - alpha * alpha))
            * ((jf * omega * t).sin() - alpha / jf * (jf * jf * omega1 * t).sin());
    }
    w0 * s
}

#[test]
fn moving_force_matches_frybas_series() {
    let p = single_span(16);
    let (l, ei, m) = (p.bearing_spacing, p.deck_e * p.deck_iy, p.deck_mass());
    let f = -100e3;
    let w_static = f * l.powi(3) / (48.0 * ei);
    let f1 = p.first_vertical_hz();
    for alpha in [0.1, 0.5, 0.62] {
        let v = alpha * 2.0 * f1 * l;
        let dt = 2e-4;
        let fe = run_moving_force(&p, v, f, dt);
        let daf_fe = fe.iter().map(|(_, w)| w / w_static).fold(f64::MIN, f64::max);
        let t_end = l / v;
        let daf_series = (0..=20000)
            .map(|i| fryba_midspan(f, l, ei, m, v, t_end * i as f64 / 20000.0) / w_static)
            .fold(f64::MIN, f64::max);
        println!("alpha {alpha}: v = {v:.1} m/s, DAF FE {daf_fe:.4}, Frýba series {daf_series:.4}, difference {:+.3} %", 100.0 * (daf_fe / daf_series - 1.0));
        assert!((daf_fe / daf_series - 1.0).abs() < 0.01);
    }
}

#[test]
fn static_midspan_deflection_is_fl3_over_48ei() {
    let p = single_span(8);
    let mut b = Bridge::with_params(p.clone());
    let f = -250e3;
    b.inputs.x[0] = p.bearing_spacing / 2.0;
    b.inputs.fz[0] = f;
    b.init(&Environment::default()).unwrap();
    let exact = f * p.bearing_spacing.powi(3) / (48.0 * p.deck_e * p.deck_iy);
    let got = b.outputs.d[0][1];
    println!("static midspan deflection {got:.6e} m vs FL³/48EI {exact:.6e} m");
    assert!((got / exact - 1.0).abs() < 1e-9);
    assert!((b.outputs.mid[0][1] / exact - 1.0).abs() < 1e-9);
}

#[test]
fn track_eccentricity_twists_the_deck() {
    // A vertical force at the eccentric track gives torsion T = y_t·F_z; roll at midspan of a span
    // with torsion held at both ends: θ = T L / (4 G J).
    let p = Parameters {
        track_eccentricity: 2.5,
        track_height: 1.64,
        ..single_span(8)
    };
    let mut b = Bridge::with_params(p.clone());
    let f = -100e3;
    b.inputs.x[0] = p.bearing_spacing / 2.0;
    b.inputs.fz[0] = f;
    b.init(&Environment::default()).unwrap();
    let g = p.deck_e / (2.0 * (1.0 + p.deck_poisson));
    let theta = 2.5 * f * p.bearing_spacing / (4.0 * g * p.deck_j);
    let d = b.outputs.d[0];
    assert!((d[2] / theta - 1.0).abs() < 1e-9, "{} vs {theta}", d[2]);
    let w = f * p.bearing_spacing.powi(3) / (48.0 * p.deck_e * p.deck_iy);
    assert!((d[1] - (w + 2.5 * theta)).abs() < 1e-12);
    assert!((d[0] - (-1.64 * theta)).abs() < 1e-12);
}

fn peaks(series: &[f64]) -> Vec<f64> {
    (1..series.len() - 1)
        .filter(|&i| series[i] > series[i - 1] && series[i] >= series[i + 1] && series[i] > 0.0)
        .map(|i| {
            // Parabolic refinement of the peak value.
            let (a, b, c) = (series[i - 1], series[i], series[i + 1]);
            b - 0.125 * (c - a).powi(2) / (a - 2.0 * b + c)
        })
        .collect()
}

#[test]
fn rayleigh_free_decay_gives_the_target_damping() {
    let p = Parameters {
        damping_ratio: 0.02,
        track_eccentricity: 0.0,
        track_height: 0.0,
        ..single_span(8)
    };
    let fe = p.bridge_spec().unwrap().assemble().unwrap();
    let modes = lowest_modes(&fe.k, &fe.m, 12).unwrap();
    // Mode 1 (first vertical) and the first torsional mode (the default targets).
    let mut targets = Vec::new();
    for i in 0..12 {
        let phi: Vec<f64> = modes.shapes.column(i).iter().copied().collect();
        if (targets.is_empty() && share(&fe, &phi, 1, &p) > 0.9)
            || (targets.len() == 1 && share(&fe, &phi, 2, &p) > 0.9)
        {
            targets.push((i, phi));
        }
    }
    assert_eq!(targets.len(), 2);
    for (i, phi) in targets {
        let mut model = Model::from_fe(&p, fe.clone(), &Inputs::default(), 0.0).unwrap();
        model.set_state(&phi, &vec![0.0; phi.len()]).unwrap();
        let f = modes.frequency_hz(i);
        let dt = 1e-3;
        let mut rec = Vec::new();
        let mut out = bridge::model::Outputs::default();
        let mut inputs = Inputs::default();
        inputs.x[0] = p.bearing_spacing / 2.0;
        let n = (10.0 / f / dt) as usize;
        for s in 1..=n {
            model.step(s as f64 * dt, &inputs, dt).unwrap();
            model.outputs(&inputs, &mut out);
            // Vertical mode: midspan w; torsional mode: roll at midspan.
            rec.push(if i == 0 { out.mid[0][1] } else { out.d[0][2] });
        }
        let pk = peaks(&rec.iter().map(|x| x * rec[0].signum()).collect::<Vec<_>>());
        let cycles = pk.len() - 1;
        let delta = (pk[0] / pk[cycles]).ln() / cycles as f64;
        let zeta = delta / (4.0 * PI * PI + delta * delta).sqrt();
        println!(
            "mode {} at {f:.3} Hz: free-decay zeta {:.5} over {cycles} cycles (target {})",
            i + 1,
            zeta,
            p.damping_ratio
        );
        assert!((zeta / p.damping_ratio - 1.0).abs() < 0.05);
    }
}

fn three_spans() -> Parameters {
    Parameters {
        n_spans: 3,
        elements_per_span: 8,
        pier_elements: 3,
        ..Parameters::default()
    }
}

#[test]
fn mode_superposition_agrees_with_the_full_solution() {
    let full = crossing(&three_spans(), &Environment::default());
    let n_dof = three_spans().bridge_spec().unwrap().assemble().unwrap().n_dof();
    // All modes: the same equations in another basis (Rayleigh damping is modal) ⇒ agreement to round-off.
    let all = crossing(
        &Parameters {
            n_modes: n_dof as i32,
            ..three_spans()
        },
        &Environment::default(),
    );
    // 120 modes: displacements agree; accelerations keep the truncated high modes' share.
    let some = crossing(
        &Parameters {
            n_modes: 120,
            ..three_spans()
        },
        &Environment::default(),
    );
    for (c, name) in [
        (0, "midspan dz"),
        (1, "midspan dy"),
        (2, "track dz under the load"),
        (3, "track dy under the load"),
        (4, "midspan az"),
    ] {
        let peak = full.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
        let diff = |m: &[[f64; 5]]| {
            full.iter()
                .zip(m)
                .map(|(a, b)| (a[c] - b[c]).abs())
                .fold(0.0, f64::max)
                / peak
        };
        let (d_all, d_some) = (diff(&all), diff(&some));
        println!("{name}: peak {peak:.4e}; max |full − modal| / peak: all {n_dof} modes {d_all:.2e}, 120 modes {:.3} %", 100.0 * d_some);
        assert!(d_all < 1e-6, "{name}");
        if c < 4 {
            assert!(d_some < 0.01, "{name}");
        }
    }
}

#[test]
fn matrix_market_round_trip_gives_the_same_response() {
    let p = Parameters {
        n_spans: 2,
        ..three_spans()
    };
    let fe = p.bridge_spec().unwrap().assemble().unwrap();
    let dir = tempfile::tempdir().unwrap();
    bridge::external::write(&fe, dir.path()).unwrap();
    let built_in = crossing(&p, &Environment::default());
    let ext = Parameters {
        mass_matrix: dir.path().join("mass.mtx").display().to_string(),
        stiffness_matrix: dir.path().join("stiffness.mtx").display().to_string(),
        dof_map: "dof_map.csv".into(),
        ..p.clone()
    };
    // The DOF map is found relative to the resource folder.
    let env = Environment {
        resource_dir: Some(dir.path().to_path_buf()),
        ..Environment::default()
    };
    let external = crossing(&ext, &env);
    let diff = built_in
        .iter()
        .zip(&external)
        .map(|(a, b)| (0..5).map(|c| (a[c] - b[c]).abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    println!("Matrix Market round trip: max output difference {diff:e}");
    assert_eq!(built_in, external);
}

#[test]
fn steady_wind_gives_the_uniform_load_deflection() {
    let p = Parameters {
        wind_speed: 20.0,
        buffeting: false,
        wind_barrier: true,
        ..single_span(8)
    };
    let mut b = Bridge::with_params(p.clone());
    b.init(&Environment::default()).unwrap();
    let l = p.bearing_spacing;
    let exact_y = 5.0 * p.drag_barrier * l.powi(4) / (384.0 * p.deck_e * p.deck_iz);
    let exact_z = 5.0 * p.lift_barrier * l.powi(4) / (384.0 * p.deck_e * p.deck_iy);
    println!(
        "steady wind midspan dy {:.4e} (5qL⁴/384EIz {exact_y:.4e}), dz {:.4e} ({exact_z:.4e})",
        b.outputs.mid[0][0], b.outputs.mid[0][1]
    );
    assert!((b.outputs.mid[0][0] / exact_y - 1.0).abs() < 1e-6);
    assert!((b.outputs.mid[0][1] / exact_z - 1.0).abs() < 1e-6);
    // (U/20)² scaling.
    let mut b2 = Bridge::with_params(Parameters {
        wind_speed: 10.0,
        ..p
    });
    b2.init(&Environment::default()).unwrap();
    assert!((b2.outputs.mid[0][0] / exact_y - 0.25).abs() < 1e-6);
}

#[test]
fn buffeting_is_deterministic_and_excites_the_deck() {
    let p = Parameters {
        wind_speed: 20.0,
        n_spans: 2,
        wind: WindSite {
            frequencies: 256,
            ..WindSite::default()
        },
        ..three_spans()
    };
    let run = |p: &Parameters| {
        let mut b = Bridge::with_params(p.clone());
        b.init(&Environment::default()).unwrap();
        let mut ay: f64 = 0.0;
        for i in 1..=500 {
            b.advance(i as f64 * 2e-3).unwrap();
            ay = ay.max(b.outputs.mid[0][2].abs());
        }
        (ay, b.outputs.mid[0][0])
    };
    let a = run(&p);
    let b = run(&p);
    let c = run(&Parameters {
        wind_seed: 2,
        ..p.clone()
    });
    println!("buffeting: max |ay| {:.4e} m/s², dy {:.4e} m", a.0, a.1);
    assert_eq!(a, b);
    assert_ne!(a, c);
    assert!(a.0 > 0.0);
}

#[test]
fn bad_parameters_fail_with_a_precise_message() {
    let env = Environment::default();
    let fails = |p: Parameters, needle: &str| {
        let Err(e) = Model::new(&p, &env, &Inputs::default(), 0.0) else {
            panic!("parameters accepted; expected an error naming '{needle}'");
        };
        assert!(e.message.contains(needle), "'{}' lacks '{needle}'", e.message);
    };
    fails(
        Parameters {
            span_length: -1.0,
            ..Parameters::default()
        },
        "span_length",
    );
    fails(
        Parameters {
            deck_iy: 0.0,
            ..Parameters::default()
        },
        "Iy",
    );
    fails(
        Parameters {
            added_mass: -30_000.0,
            ..Parameters::default()
        },
        "mass per length",
    );
    fails(
        Parameters {
            pier_height: 0.0,
            ..Parameters::default()
        },
        "pier_height",
    );
    fails(
        Parameters {
            elements_per_span: 1 << 30,
            ..Parameters::default()
        },
        "elements_per_span must lie in 2 … 64",
    );
    fails(
        Parameters {
            wind: WindSite {
                frequencies: i32::MAX,
                ..WindSite::default()
            },
            ..Parameters::default()
        },
        "wind_frequencies must lie in 2 … 16384",
    );
    // 20 spans × 64 elements: ~9000 DOF; a dense eigensolution would take GB and hours.
    fails(
        Parameters {
            n_spans: 20,
            elements_per_span: 64,
            n_modes: 10,
            ..Parameters::default()
        },
        "at most 4000 DOF",
    );
    fails(
        Parameters {
            n_modes: 100_000,
            ..single_span(4)
        },
        "exceeds",
    );
    fails(
        Parameters {
            dt_max: 0.0,
            ..single_span(4)
        },
        "dt_max",
    );
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.mtx");
    std::fs::write(
        &bad,
        "%%MatrixMarket matrix coordinate real symmetric\n3 3 1\n1 1 abc\n",
    )
    .unwrap();
    let s = bad.display().to_string();
    fails(
        Parameters {
            mass_matrix: s.clone(),
            stiffness_matrix: s.clone(),
            dof_map: s.clone(),
            ..Parameters::default()
        },
        "bad.mtx:3",
    );
    fails(
        Parameters {
            mass_matrix: s,
            ..Parameters::default()
        },
        "all three",
    );
    // NaN and infinite loads are refused at the interface.
    let mut b = Bridge::default();
    assert!(b.set_real(bridge::variables::vr::LOAD_FZ + 1, f64::NAN).is_err());
    assert!(b
        .set_real(bridge::variables::vr::LOAD_X + 3, f64::INFINITY)
        .is_err());
}

#[test]
fn a_non_finite_state_fails_the_step_naming_the_dof() {
    let p = single_span(8);
    let mut b = Bridge::with_params(p.clone());
    b.inputs.x[0] = p.bearing_spacing / 2.0;
    b.init(&Environment::default()).unwrap();
    b.advance(0.01).unwrap();
    // A finite force at the edge of the number range overflows the Newmark update.
    b.inputs.fz[0] = -f64::MAX;
    let e = b.advance(0.02).unwrap_err().message;
    println!("{e}");
    assert!(
        e.contains("non-finite in the step to t = 0.02 s") && e.contains("of DOF "),
        "{e}"
    );
}

/// The vehicle's shared wind parameters (fmu/vehicle/tests/verification.rs, SHARED_WIND), set on the
/// bridge by the same FMI names and values: the deck's field has the spec the vehicle's has.
#[test]
fn the_deck_wind_comes_from_the_parameters_the_vehicle_shares() {
    use dynamics::wind::{WindField, WindSpec};
    use fmi2_export::VarType;
    let shared: [(&str, f64); 9] = [
        ("wind_speed", 25.0),
        ("wind_height", 40.0),
        ("roughness_length", 0.3),
        ("coherence_c", 10.0),
        ("wind_f_max", 5.0),
        ("wind_dx", 2.5),
        ("wind_x_start", -400.0),
        ("wind_frequencies", 512.0),
        ("wind_seed", 11.0),
    ];
    let mut b = Bridge::with_params(Parameters {
        n_spans: 2,
        ..three_spans()
    });
    let info = bridge::variables::model_info();
    for (name, value) in shared {
        let var = info.variables.iter().find(|x| x.name == name).unwrap();
        match var.var_type {
            VarType::Integer => b.set_integer(var.vr, value as i32).unwrap(),
            _ => b.set_real(var.vr, value).unwrap(),
        }
    }
    b.init(&Environment::default()).unwrap();
    let field = b.model().unwrap().wind_field().unwrap();
    let expected = WindSpec {
        mean_speed: 25.0,
        height: 40.0,
        roughness_length: 0.3,
        coherence_c: 10.0,
        f_max: 5.0,
        n_frequencies: 512,
        oversampling: 4,
        x_start: -400.0,
        dx: 2.5,
        seed: 11,
    };
    assert_eq!(*field.spec(), expected);
    let independent = WindField::generate(&expected, 0.0, 70.0).unwrap();
    for (x, t) in [(3.0, 0.3), (31.7, 1.25), (60.0, 50.9)] {
        let (a, c) = (field.sample(x, t), independent.sample(x, t));
        assert!(
            (a.0 - c.0).abs() < 1e-6 && (a.1 - c.1).abs() < 1e-6,
            "{a:?} vs {c:?}"
        );
    }
}

/// Seed eq. 6 on the deck, by hand from the parameters: with barrier F̄ = Table 2 · (U/20)², the
/// u-term F̄·2u/U (½ρA V_R²·C·2ūu/V_R² with V_R = U), the w-term ½ρU·B·C'·w (B² for the moment).
#[test]
fn deck_buffeting_loads_follow_seed_eq_6() {
    let p = Parameters {
        n_spans: 1,
        rigid_supports: true,
        wind_speed: 25.0,
        ..Parameters::default()
    };
    let mut b = Bridge::with_params(p.clone());
    b.init(&Environment::default()).unwrap();
    let wind = b.model().unwrap().deck_wind().unwrap();
    let (u, w) = (3.1, -1.7);
    let scale = (25.0_f64 / 20.0).powi(2);
    let half_rho_u = 0.5 * 1.225 * 25.0;
    let (bw, slopes) = (p.deck_width, [0.0, 4.0, 1.0]);
    let expected = [
        2690.99 * scale * (1.0 + 2.0 * u / 25.0) + half_rho_u * bw * slopes[0] * w,
        3908.66 * scale * (1.0 + 2.0 * u / 25.0) + half_rho_u * bw * slopes[1] * w,
        10703.05 * scale * (1.0 + 2.0 * u / 25.0) + half_rho_u * bw * bw * slopes[2] * w,
    ];
    let got = wind.per_length(u, w);
    for c in 0..3 {
        assert!(
            (got[c] / expected[c] - 1.0).abs() < 1e-12,
            "component {c}: {} vs {}",
            got[c],
            expected[c]
        );
    }
    assert_eq!(wind.per_length(0.0, 0.0)[0], 2690.99 * scale);
}

/// The model's Rayleigh coefficients are those of ζ at the two target frequencies (physics.md §3):
/// α = 2ζω₁ω₂/(ω₁ + ω₂), β = 2ζ/(ω₁ + ω₂), here with the closed-form first vertical and torsional
/// span frequencies (damping_f1 = damping_f2 = 0).
#[test]
fn the_model_damps_with_the_rayleigh_coefficients_of_its_targets() {
    let p = Parameters {
        n_spans: 1,
        rigid_supports: true,
        ..Parameters::default()
    };
    let mut b = Bridge::with_params(p.clone());
    b.init(&Environment::default()).unwrap();
    let (w1, w2) = (
        2.0 * PI * p.first_vertical_hz(),
        2.0 * PI * p.first_torsional_hz(),
    );
    let zeta = 0.02;
    let (alpha, beta) = b.model().unwrap().rayleigh();
    let (a, c) = (2.0 * zeta * w1 * w2 / (w1 + w2), 2.0 * zeta / (w1 + w2));
    assert!(
        (alpha / a - 1.0).abs() < 1e-12 && (beta / c - 1.0).abs() < 1e-12,
        "({alpha}, {beta}) vs ({a}, {c})"
    );
}
