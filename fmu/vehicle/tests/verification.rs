//! Verification of the vehicle unit against closed forms and the interface contract.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use fmi2_export::{Environment, NoLog};
use vehicle::car::CarMatrices;
use vehicle::data::{VehicleData, BUNDLED};
use vehicle::model::Parameters;
use vehicle::Vehicle;

fn env(stop: f64) -> Environment {
    Environment {
        stop_time: Some(stop),
        ..Environment::default()
    }
}

fn unit(p: Parameters, stop: f64) -> Vehicle {
    let mut v = Vehicle::with_params(p);
    v.init(&env(stop), &NoLog).unwrap();
    v
}

fn rigid_perfect() -> Parameters {
    Parameters {
        irregularity: "none".into(),
        ..Parameters::default()
    }
}

#[test]
fn static_wheel_loads_are_half_the_axle_loads() {
    let mut v = unit(rigid_perfect(), 1.0);
    for step in 1..=200 {
        v.advance(step as f64 * 1e-3, &NoLog).unwrap();
    }
    let m = v.model().unwrap();
    let formation: Vec<char> = Parameters::default().formation.chars().collect();
    for (i, &letter) in formation.iter().enumerate() {
        let axle = if letter == 'M' { 135e3 } else { 120e3 };
        for j in 0..4 {
            let w = &m.outputs().wheel[4 * i + j];
            for side in 0..2 {
                let rel = (w.p[side] - axle / 2.0).abs() / (axle / 2.0);
                assert!(
                    rel < 1e-9,
                    "car {} wheelset {j} side {side}: {} N vs {} N",
                    i + 1,
                    w.p[side],
                    axle / 2.0
                );
                assert!(w.q[side].abs() < 1e-6, "Q = {}", w.q[side]);
            }
            assert!(
                (w.on_track[1] + axle).abs() < 1e-6 * axle,
                "Fz = {}",
                w.on_track[1]
            );
            assert!(w.on_track[1] < 0.0);
        }
    }
}

/// ω² of a two-DOF chain: masses (m1, m2), K = [[k11, k12], [k12, k22]].
fn two_dof(m1: f64, m2: f64, k11: f64, k12: f64, k22: f64) -> [f64; 2] {
    // det(K − ω² M) = 0: m1 m2 λ² − (k11 m2 + k22 m1) λ + (k11 k22 − k12²) = 0.
    let a = m1 * m2;
    let b = -(k11 * m2 + k22 * m1);
    let c = k11 * k22 - k12 * k12;
    let d = (b * b - 4.0 * a * c).sqrt();
    let to_hz = |l: f64| l.sqrt() / (2.0 * std::f64::consts::PI);
    [to_hz((-b - d) / (2.0 * a)), to_hz((-b + d) / (2.0 * a))]
}

#[test]
fn body_bounce_and_pitch_frequencies_match_the_two_dof_closed_form() {
    let mut data = VehicleData::parse(BUNDLED, "bundled").unwrap();
    for (_, ct) in data.car.iter_mut() {
        // Longitudinal secondary springs at their lever arms couple body and bogie pitch; without them
        // bounce (body z + bogies in phase) and pitch (body θ + bogies in antiphase) are exact two-DOF systems.
        ct.secondary_longitudinal_stiffness = 0.0;
    }
    for (name, ct) in &data.car {
        let cm = CarMatrices::assemble(ct, &data.general).unwrap();
        let f = cm.rigid_track_frequencies();
        let (ksz, kpz, ls) = (
            ct.secondary_vertical_stiffness,
            ct.primary_vertical_stiffness,
            ct.half_bogie_spacing,
        );
        // Bounce: body m_c on 4 air springs (4 k_sz), two bogies 2 m_b on 8 axle-box springs (8 k_pz).
        let bounce = two_dof(
            ct.body_mass,
            2.0 * ct.bogie_mass,
            4.0 * ksz,
            -4.0 * ksz,
            4.0 * ksz + 8.0 * kpz,
        );
        // Pitch: body I_cy with air springs at ±l_s, bogies in antiphase (2 m_b): V = 2k_sz(q − l_s θ)² + 4k_pz q².
        let pitch = two_dof(
            ct.body_pitch_inertia,
            2.0 * ct.bogie_mass,
            4.0 * ksz * ls * ls,
            -4.0 * ksz * ls,
            4.0 * ksz + 8.0 * kpz,
        );
        for (what, target) in [
            ("bounce", bounce[0]),
            ("bounce 2", bounce[1]),
            ("pitch", pitch[0]),
            ("pitch 2", pitch[1]),
        ] {
            let nearest = f
                .iter()
                .copied()
                .min_by(|a, b| (a - target).abs().total_cmp(&(b - target).abs()))
                .unwrap();
            println!("car {name}: {what} closed form {target:.5} Hz, model {nearest:.5} Hz");
            assert!(
                (nearest / target - 1.0).abs() < 1e-6,
                "car {name} {what}: {nearest} vs {target} Hz"
            );
        }
    }
}

#[test]
fn perfect_straight_track_without_wind_gives_no_lateral_response() {
    let mut p = rigid_perfect();
    p.n_cars = 3;
    p.formation = "MTM".into();
    let mut v = unit(p, 2.0);
    for step in 1..=2000 {
        v.advance(step as f64 * 1e-3, &NoLog).unwrap();
    }
    let m = v.model().unwrap();
    for i in 0..3 {
        let d = m.body_displacement(i).unwrap();
        assert!(
            d[0].abs() < 1e-12 && d[2].abs() < 1e-12 && d[4].abs() < 1e-12,
            "car {i}: {d:?}"
        );
        assert!(m.outputs().accel[i][0].abs() < 1e-9);
        assert!(
            m.outputs().safety[i].q_max < 1e-6,
            "{}",
            m.outputs().safety[i].q_max
        );
    }
    for w in &m.outputs().wheel[..12] {
        assert!(w.q[0].abs() < 1e-6 && w.on_track[0].abs() < 1e-6, "{w:?}");
        assert!((w.p[0] - w.p[1]).abs() < 1e-6);
    }
}

/// Welch PSD (Hann, circular segments of a periodic record), one-sided per rad/m, at bins k·ΔΩ.
fn welch(x: &[f64], dx: f64, seg: usize) -> Vec<f64> {
    use dynamics::wind::fft;
    let n = x.len();
    let w: Vec<f64> = (0..seg)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / seg as f64).cos())
        .collect();
    let u: f64 = w.iter().map(|v| v * v).sum();
    let mut psd = vec![0.0; seg / 2];
    let starts: Vec<usize> = (0..n).step_by(seg / 2).collect();
    for &s in &starts {
        let mut buf: Vec<(f64, f64)> = (0..seg).map(|i| (x[(s + i) % n] * w[i], 0.0)).collect();
        fft(&mut buf);
        for (k, p) in psd.iter_mut().enumerate().skip(1) {
            // One-sided, per cycle/m: 2Δx|X|²/Σw²; per rad/m: divide by 2π.
            *p += 2.0 * dx * (buf[k].0.powi(2) + buf[k].1.powi(2)) / u / (2.0 * std::f64::consts::PI);
        }
    }
    psd.iter().map(|p| p / starts.len() as f64).collect()
}

/// The profile's Welch PSD (24 seeds per level, each level its own seeds) per octave band against
/// the estimator's expected value: the lines' power 2S(Ω_j)ΔΩ spread by the Hann window's spectral
/// kernel |W|² (the phases are random, so cross terms vanish in the mean). The band sums may differ
/// from it only by sampling error: 4 standard errors of the mean over the seeds. The printed ratio
/// to the unsmoothed spectrum shows the window's own bias at the steep low-wavenumber bands.
#[test]
fn irregularity_psd_matches_the_german_spectra() {
    use dynamics::irregularity::{Component, GermanSpectrum, Profile, ProfileSpec};
    use std::f64::consts::PI;
    let seg = 8192;
    let seeds = 24;
    for (level, spectrum, first_seed) in [
        ("low", GermanSpectrum::low(), 1000),
        ("high", GermanSpectrum::high(), 5000),
    ] {
        let mut spec = ProfileSpec::with_defaults(spectrum, 0);
        let n = 1usize << spec.log2_points;
        let lines_per_bin = n / seg;
        let line_step = 2.0 * PI / spec.period();
        // |W(θ)|² of the Hann window at θ = 2π·m/n, m = line offset from a bin's centre.
        let reach = 40 * lines_per_bin as i64;
        let window: Vec<f64> = (0..seg)
            .map(|i| 0.5 - 0.5 * (2.0 * PI * i as f64 / seg as f64).cos())
            .collect();
        let u: f64 = window.iter().map(|v| v * v).sum();
        let kernel: Vec<f64> = (-reach..=reach)
            .map(|m| {
                let th = 2.0 * PI * m as f64 / n as f64;
                let (re, im) = window.iter().enumerate().fold((0.0, 0.0), |(re, im), (i, w)| {
                    (re + w * (th * i as f64).cos(), im + w * (th * i as f64).sin())
                });
                re * re + im * im
            })
            .collect();
        let mut per_seed: Vec<[Vec<f64>; 4]> = Vec::new();
        for seed in 0..seeds {
            spec.seed = first_seed + seed;
            let p = Profile::generate(&spec).unwrap();
            per_seed.push(Component::ALL.map(|c| welch(&p.grid(c), spec.dx, seg)));
        }
        let d_omega = 2.0 * PI / (seg as f64 * spec.dx);
        let (w_min, w_max) = (2.0 * PI / spec.lambda_max, 2.0 * PI / spec.lambda_min);
        // Octave bands (wavelengths 96 … 1.5 m) and the last half band 1.5 … 1 m.
        let edges = [96.0, 48.0, 24.0, 12.0, 6.0, 3.0, 1.5, 1.0];
        for (c, comp) in Component::ALL.iter().enumerate() {
            let line_power = |j: i64| {
                let w = j as f64 * line_step;
                if j > 0 && w >= w_min && w <= w_max {
                    2.0 * spectrum.psd(*comp, w) * line_step
                } else {
                    0.0
                }
            };
            for pair in edges.windows(2) {
                let (w_lo, w_hi) = (2.0 * PI / pair[0], 2.0 * PI / pair[1]);
                let bins: Vec<usize> = (1..seg / 2)
                    .filter(|&k| {
                        let w = k as f64 * d_omega;
                        w >= w_lo && w < w_hi - 0.5 * d_omega
                    })
                    .collect();
                let target: f64 = bins
                    .iter()
                    .map(|&k| spectrum.psd(*comp, k as f64 * d_omega))
                    .sum();
                // E|X_k|² = Σ_j (a_j²/4)|W(Ω_j − Ω_k)|², in welch()'s normalisation 2Δx/(Σw²·2π).
                let expected: f64 = bins
                    .iter()
                    .map(|&k| {
                        let centre = (k * lines_per_bin) as i64;
                        (-reach..=reach)
                            .map(|m| line_power(centre + m) / 4.0 * kernel[(m + reach) as usize])
                            .sum::<f64>()
                            * 2.0
                            * spec.dx
                            / u
                            / (2.0 * PI)
                    })
                    .sum();
                let sums: Vec<f64> = per_seed
                    .iter()
                    .map(|s| bins.iter().map(|&k| s[c][k]).sum())
                    .collect();
                let mean = sums.iter().sum::<f64>() / seeds as f64;
                let sd = (sums.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (seeds - 1) as f64).sqrt();
                let standard_error = sd / (seeds as f64).sqrt();
                println!(
                    "{level} {comp:?} {:>5.1}-{:>4.1} m: sample/expected = {:.4} ± {:.4}, sample/spectrum = {:.4}",
                    pair[0],
                    pair[1],
                    mean / expected,
                    standard_error / expected,
                    mean / target
                );
                assert!(
                    (mean - expected).abs() < 4.0 * standard_error + 1e-9 * expected,
                    "{level} {comp:?} band {pair:?}: {mean} vs expected {expected} (standard error {standard_error})"
                );
            }
        }
    }
}

/// The bundled with-barrier coefficients were computed from seed Table 2 (resources/crh2.toml), so the
/// first check shows only that the data file and ½ρV_R²A·C invert each other at the seed's operating
/// point (a data-entry check, not aerodynamics); the formula at another operating point and the wheels
/// carrying each car's side force and lift are the model's own checks.
#[test]
fn steady_crosswind_gives_the_table_2_forces_and_the_wheels_carry_them() {
    use vehicle::model::car_wind;
    let data = VehicleData::parse(BUNDLED, "bundled").unwrap();
    let (u, v) = (20.0, 200.0 / 3.6);
    let set = &data.aerodynamics.barrier;
    for (name, c, len, table) in [
        ("head", &set.head, 25.7, [14205.59, 2827.35, -4336.22]),
        ("middle", &set.middle, 25.0, [3824.56, 2394.35, -1589.80]),
        ("tail", &set.tail, 25.7, [-6345.59, 899.84, -211.10]),
    ] {
        let w = car_wind(&data, c, len, u, v);
        for k in 0..3 {
            assert!(
                (w.steady[k] - table[k]).abs() < 0.01,
                "{name} {k}: {} vs {}",
                w.steady[k],
                table[k]
            );
        }
        // ½ρV_R²AC at another operating point.
        let (u2, v2) = (13.0, 70.0);
        let w2 = car_wind(&data, c, len, u2, v2);
        let expect = 0.5 * 1.225 * (v2 * v2 + u2 * u2) * len * 3.7 * c.side;
        assert!(
            (w2.steady[0] - expect).abs() < 1e-9 * expect.abs(),
            "{name}: {} vs {expect}",
            w2.steady[0]
        );
    }
    // In the simulation the wheels of each car carry its side force and lift (steady wind, no buffeting).
    let mut p = rigid_perfect();
    p.n_cars = 3;
    p.formation = "MTM".into();
    p.wind_speed = u;
    p.buffeting = false;
    let mut veh = unit(p, 1.0);
    for step in 1..=500 {
        veh.advance(step as f64 * 1e-3, &NoLog).unwrap();
    }
    let m = veh.model().unwrap();
    for i in 0..3 {
        let fy: f64 = m.outputs().wheel[4 * i..4 * i + 4]
            .iter()
            .map(|w| w.on_track[0])
            .sum();
        let fz: f64 = m.outputs().wheel[4 * i..4 * i + 4]
            .iter()
            .map(|w| w.on_track[1])
            .sum();
        let steady = m.core().cars[i].wind.steady;
        let axle = if i == 1 { 120e3 } else { 135e3 };
        println!(
            "car {}: side force {:.2} N, wheel sum {fy:.2} N",
            i + 1,
            steady[0]
        );
        assert!(
            (fy - steady[0]).abs() < 1e-6 * steady[0].abs(),
            "car {i}: {fy} vs {}",
            steady[0]
        );
        assert!((fz + 4.0 * axle - steady[1]).abs() < 1e-6 * axle, "car {i}: {fz}");
        // Leeward (+y, left) wheels are loaded, windward unloaded.
        let w = &m.outputs().wheel[4 * i];
        assert!(i == 2 || w.p[0] > w.p[1], "car {i}: {:?}", w.p);
    }
}

fn init_error(p: Parameters) -> String {
    let mut v = Vehicle::with_params(p);
    match v.init(&env(1.0), &NoLog) {
        Ok(()) => panic!("initialisation should fail"),
        Err(e) => e.message,
    }
}

#[test]
fn bad_parameters_fail_with_precise_messages() {
    let e = init_error(Parameters {
        n_cars: 0,
        ..Parameters::default()
    });
    assert_eq!(e, "n_cars must be 1 … 16, got 0");
    let e = init_error(Parameters {
        n_cars: 17,
        ..Parameters::default()
    });
    assert_eq!(e, "n_cars must be 1 … 16, got 17");
    let e = init_error(Parameters {
        n_cars: 3,
        formation: "MXT".into(),
        ..Parameters::default()
    });
    assert!(
        e.contains("letter 'X' at position 2 is not a car type of vehicle_data (defined: M, T)"),
        "{e}"
    );
    let e = init_error(Parameters {
        n_cars: 3,
        formation: "MTMT".into(),
        ..Parameters::default()
    });
    assert!(e.contains("formation 'MTMT' has 4 letters but n_cars = 3"), "{e}");
    let e = init_error(Parameters {
        speed: 1e300,
        ..Parameters::default()
    });
    assert_eq!(e, "speed must be 0 … 200 m/s, got 1e300");
    let e = init_error(Parameters {
        wind_speed: -1.0,
        ..Parameters::default()
    });
    assert_eq!(e, "wind_speed must be 0 … 100 m/s (0 = no wind), got -1.0");
    let e = init_error(Parameters {
        irregularity: "swiss".into(),
        ..Parameters::default()
    });
    assert!(
        e.contains("irregularity must be 'german_low', 'german_high' or 'none', got 'swiss'"),
        "{e}"
    );
    let dir = std::env::temp_dir().join(format!("vehicle-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let broken = dir.join("broken.toml");
    std::fs::write(&broken, "[general\ngravity = 9.81\n").unwrap();
    let e = init_error(Parameters {
        vehicle_data: broken.display().to_string(),
        ..Parameters::default()
    });
    assert!(
        e.starts_with(&format!("vehicle_data {}:", broken.display())) && e.contains("line 1"),
        "{e}"
    );
    let negative = dir.join("negative.toml");
    std::fs::write(
        &negative,
        BUNDLED.replacen("bogie_mass = 3200.0 ", "bogie_mass = -3200.0 ", 1),
    )
    .unwrap();
    let e = init_error(Parameters {
        vehicle_data: negative.display().to_string(),
        ..Parameters::default()
    });
    assert!(
        e.contains("car.M.bogie_mass must be a finite number > 0, got -3200"),
        "{e}"
    );
    let unknown = dir.join("unknown.toml");
    std::fs::write(
        &unknown,
        BUNDLED.replacen("[general]\n", "[general]\nspeling = 1.0\n", 1),
    )
    .unwrap();
    let e = init_error(Parameters {
        vehicle_data: unknown.display().to_string(),
        ..Parameters::default()
    });
    assert!(e.contains("unknown field `speling`"), "{e}");
    let e = init_error(Parameters {
        vehicle_data: dir.join("missing.toml").display().to_string(),
        ..Parameters::default()
    });
    assert!(
        e.contains("vehicle_data: cannot read") && e.contains("missing.toml"),
        "{e}"
    );
    std::fs::remove_dir_all(&dir).ok();
    // NaN track input.
    let mut v = unit(rigid_perfect(), 1.0);
    v.inputs.track[4][1] = f64::NAN;
    let e = v.advance(1e-3, &NoLog).unwrap_err().message;
    assert_eq!(
        e,
        "input wheelset[5].track.dz is NaN: track inputs must be finite"
    );
    use fmi2_export::Unit;
    let e = v
        .set_real(vehicle::variables::vr::TRACK + 3, f64::NAN)
        .unwrap_err()
        .message;
    assert!(e.contains("is not a finite number"), "{e}");
}

#[test]
fn hertz_static_compression_and_crosswind_lift_off() {
    use std::sync::Mutex;
    use vehicle::hertz::{hertz_g, static_compression};
    // At rest on perfect track each wheel carries half its axle load through δ = G·P^{2/3}.
    let mut p = rigid_perfect();
    p.n_cars = 2;
    p.formation = "MT".into();
    p.contact = "hertz".into();
    let mut v = unit(p.clone(), 1.0);
    for s in 1..=200 {
        v.advance(s as f64 * 1e-3, &NoLog).unwrap();
    }
    let m = v.model().unwrap();
    let g = hertz_g(0.43);
    let h = &m.core().hertz.as_ref().unwrap()[0];
    for (i, axle) in [(0, 135e3), (1, 120e3)] {
        for j in 0..4 {
            let w = &m.outputs().wheel[4 * i + j];
            for side in 0..2 {
                assert!(
                    (w.p[side] / (axle / 2.0) - 1.0).abs() < 1e-6,
                    "car {i} ws {j}: {:?}",
                    w.p
                );
                assert!(w.q[side].abs() < 1e-6, "{:?}", w.q);
            }
        }
    }
    let delta = static_compression(g, 67.5e3);
    assert!((h.delta_static[0] - g * 67.5e3f64.powf(2.0 / 3.0)).abs() < 1e-15);
    println!(
        "G = {g:.4e} m/N^(2/3), static compression at 67.5 kN: {:.4} mm",
        delta * 1e3
    );
    assert!((delta - 4.57e-8 * 0.43f64.powf(-0.149) * 67.5e3f64.powf(2.0 / 3.0)).abs() < 1e-12);

    // A strong crosswind without barrier unloads the windward (right, −y) wheels: lift-off is reported,
    // loads never go negative.
    struct Collect(Mutex<Vec<String>>);
    impl fmi2_export::Log for Collect {
        fn log(&self, _s: fmi2_export::Severity, _c: &str, m: &str) {
            self.0.lock().unwrap().push(m.to_string());
        }
    }
    let log = Collect(Mutex::new(Vec::new()));
    p.n_cars = 1;
    p.formation = "T".into();
    p.wind_speed = 90.0;
    p.wind_barrier = false;
    p.buffeting = false;
    let mut v = unit(p.clone(), 1.0);
    let mut p_min = f64::INFINITY;
    let mut first_event_step = None;
    for s in 1..=1000 {
        v.advance(s as f64 * 1e-3, &log).unwrap();
        for w in &v.model().unwrap().outputs().wheel[..4] {
            p_min = p_min.min(w.p[0].min(w.p[1]));
            assert!(w.p.iter().chain(&w.q).all(|x| x.is_finite()));
        }
        if first_event_step.is_none() && !log.0.lock().unwrap().is_empty() {
            first_event_step = Some(s);
        }
    }
    // With stop_on_lift_off the same run fails in the step of the first lift-off, naming it.
    p.stop_on_lift_off = true;
    let mut stopping = unit(p, 1.0);
    let first = first_event_step.unwrap();
    for s in 1..first {
        stopping.advance(s as f64 * 1e-3, &NoLog).unwrap();
    }
    let e = stopping.advance(first as f64 * 1e-3, &NoLog).unwrap_err().message;
    println!("stop_on_lift_off: {e}");
    assert!(
        e.contains("lift-off of the right wheel") && e.contains("stop_on_lift_off"),
        "{e}"
    );
    assert!(
        e.contains(&log.0.lock().unwrap()[0].replace("vehicle: ", "")),
        "{e}"
    );
    let events = log.0.lock().unwrap();
    println!(
        "minimum wheel load {p_min} N; {} warnings, first: {:?}",
        events.len(),
        events.first()
    );
    assert!(p_min >= 0.0);
    assert!(
        events.iter().any(|e| e.contains("lift-off of the right wheel")),
        "{events:?}"
    );
}

#[test]
fn a_non_finite_state_fails_the_step_naming_car_and_dof() {
    let mut p = rigid_perfect();
    p.n_cars = 2;
    p.formation = "MT".into();
    let mut v = unit(p, 1.0);
    v.advance(1e-3, &NoLog).unwrap();
    // Finite inputs at the edge of the number range overflow the Newmark update.
    v.inputs.gangway[0] = [f64::MAX, f64::MAX];
    let e = v.advance(2e-3, &NoLog).unwrap_err().message;
    println!("{e}");
    assert!(e.contains("non-finite state at t = 0.00"), "{e}");
    assert!(e.contains("car 1") || e.contains("car 2"), "{e}");
}

#[test]
fn free_decay_of_the_secondary_vertical_stage_matches_the_sdof_closed_form() {
    // Primary springs made rigid: the body bounces on the four air springs alone, an SDOF system
    // m_c ü + 4c_sz u̇ + 4k_sz u = 0 with ζ = 4c_sz / (2√(4k_sz m_c)), ω_d = ω√(1 − ζ²).
    let mut text = BUNDLED.to_string();
    text = text.replace(
        "primary_vertical_stiffness = 1.04e6",
        "primary_vertical_stiffness = 1.0e12",
    );
    let dir = std::env::temp_dir().join(format!("vehicle-decay-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("rigid_primary.toml");
    std::fs::write(&file, &text).unwrap();
    let mut p = rigid_perfect();
    p.n_cars = 1;
    p.formation = "T".into();
    p.vehicle_data = file.display().to_string();
    p.dt_max = 1e-4;
    let mut v = unit(p, 5.0);
    std::fs::remove_dir_all(&dir).ok();
    let data = VehicleData::parse(&text, "test").unwrap();
    let ct = &data.car["T"];
    let (m, k, c) = (
        ct.body_mass,
        4.0 * ct.secondary_vertical_stiffness,
        4.0 * ct.secondary_vertical_damping,
    );
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    let mut d = vehicle::car::Vf::zeros();
    d[1] = 0.01;
    v.model_mut().unwrap().set_free_displacement(0, d);
    // z(t) of the body; the extremes of a free decay from rest are T_d/2 apart with ratio e^{−ζωT_d/2}.
    let dt = 1e-3;
    let mut z = vec![0.01];
    for s in 1..=3000 {
        v.advance(s as f64 * dt, &NoLog).unwrap();
        z.push(v.model().unwrap().body_displacement(0).unwrap()[1]);
    }
    let extremes: Vec<(f64, f64)> = (1..z.len() - 1)
        .filter(|&i| (z[i] - z[i - 1]) * (z[i + 1] - z[i]) < 0.0)
        .map(|i| {
            // Parabola through three samples.
            let (a, b, cc) = (z[i - 1], z[i], z[i + 1]);
            let off = 0.5 * (a - cc) / (a - 2.0 * b + cc);
            ((i as f64 + off) * dt, b - 0.25 * (a - cc) * off)
        })
        .collect();
    let (t1, z1) = extremes[0];
    let half_period = std::f64::consts::PI / wd;
    let ratio = (z1 / 0.01).abs();
    let expected = (-zeta * w * half_period).exp();
    println!("ζ = {zeta:.4}, f_d = {:.4} Hz: first extreme at {t1:.4} s (closed form {half_period:.4} s), ratio {ratio:.5} (closed form {expected:.5})", wd / (2.0 * std::f64::consts::PI));
    assert!(z1 < 0.0);
    assert!((t1 / half_period - 1.0).abs() < 5e-3, "{t1} vs {half_period}");
    assert!((ratio / expected - 1.0).abs() < 2e-2, "{ratio} vs {expected}");
}

#[test]
fn gangway_forces_act_equal_and_opposite_on_the_two_car_ends() {
    let mut p = rigid_perfect();
    p.n_cars = 2;
    p.formation = "MT".into();
    let mut v = unit(p, 5.0);
    v.inputs.gangway[0] = [2000.0, -1000.0];
    for s in 1..=5000 {
        v.advance(s as f64 * 1e-3, &NoLog).unwrap();
    }
    let m = v.model().unwrap();
    let fy: f64 = m.outputs().wheel[..8].iter().map(|w| w.on_track[0]).sum();
    let fz: f64 = m.outputs().wheel[..8].iter().map(|w| w.on_track[1]).sum();
    let g = m.outputs().gangway[0];
    println!(
        "gangway 1: dy {:.3e} m, dz {:.3e} m; wheel sums Fy {fy:.3e} N, Fz + weight {:.3e} N",
        g[0],
        g[1],
        fz + 4.0 * (135e3 + 120e3)
    );
    // Internal force: the track sees no net load from it (up to the still decaying sway, < 1 % of the
    // gangway force after 5 s); car 2's front end is pushed +y and down, car 1's rear −y and up.
    assert!(
        fy.abs() < 20.0 && (fz + 4.0 * (135e3 + 120e3)).abs() < 20.0,
        "{fy} {fz}"
    );
    assert!(g[0] > 1e-3 && g[1] < -1e-3, "{g:?}");
    assert!(g[2].abs() < 1e-3 && g[3].abs() < 1e-3, "settling: {g:?}");
}

/// The wind parameters shared with the bridge, at values other than the defaults, set by their FMI
/// names (the bridge's verification tests set the same names to the same values).
pub const SHARED_WIND: [(&str, f64); 8] = [
    ("wind_speed", 25.0),
    ("wind_height", 40.0),
    ("roughness_length", 0.3),
    ("coherence_c", 10.0),
    ("wind_f_max", 5.0),
    ("wind_dx", 2.5),
    ("wind_x_start", -400.0),
    ("wind_frequencies", 512.0),
];

#[test]
fn buffeting_samples_the_shared_wind_field_at_the_moving_cars() {
    use dynamics::wind::{WindField, WindSpec};
    use fmi2_export::{Unit, VarType};
    let mut p = rigid_perfect();
    p.n_cars = 2;
    p.formation = "MT".into();
    p.x0 = 100.0;
    let mut v = Vehicle::with_params(p.clone());
    let info = vehicle::variables::model_info();
    for (name, value) in SHARED_WIND.iter().chain(&[("wind_seed", 11.0)]) {
        let var = info.variables.iter().find(|x| x.name == *name).unwrap();
        match var.var_type {
            VarType::Integer => v.set_integer(var.vr, *value as i32).unwrap(),
            _ => v.set_real(var.vr, *value).unwrap(),
        }
    }
    v.init(&env(2.0), &NoLog).unwrap();
    let field = v.model().unwrap().core().field.as_ref().unwrap();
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
    // An independently generated range over the bridge gives identical samples at the cars.
    let bridge_side = WindField::generate(&expected, 0.0, 330.0).unwrap();
    for (x, t) in [(50.0, 0.3), (101.7, 1.25), (200.0, 1.9)] {
        let (a, b) = (field.sample(x, t), bridge_side.sample(x, t));
        assert!(
            (a.0 - b.0).abs() < 1e-6 && (a.1 - b.1).abs() < 1e-6,
            "{a:?} vs {b:?}"
        );
    }
    p.wind_speed = 20.0;
    p.wind_seed = 7;
    // Buffeting makes the side force fluctuate around the steady value; without it the force is steady.
    let series = |buffeting: bool| {
        let mut q = p.clone();
        q.buffeting = buffeting;
        let mut v = unit(q, 2.0);
        let mut s = Vec::new();
        for k in 1..=2000 {
            v.advance(k as f64 * 1e-3, &NoLog).unwrap();
            s.push(
                v.model().unwrap().outputs().wheel[..4]
                    .iter()
                    .map(|w| w.on_track[0])
                    .sum::<f64>(),
            );
        }
        s
    };
    let (steady, gusty) = (series(false), series(true));
    let spread =
        |s: &[f64]| s.iter().cloned().fold(f64::MIN, f64::max) - s.iter().cloned().fold(f64::MAX, f64::min);
    println!(
        "head car lateral force spread over 2 s: steady {:.3e} N, with buffeting {:.1} N",
        spread(&steady),
        spread(&gusty)
    );
    assert!(spread(&steady) < 1e-3);
    assert!(spread(&gusty) > 100.0);
}

/// No-barrier loads by the yaw law C(β) = C·sinⁿβ (aero.rs, docs/validation.md §1.3): n = 1 gives
/// ½ρV_R·U·A·C (head car 23.4 kN side force at the seed's operating point), n = 0 the previous
/// ½ρV_R²AC (69.0 kN), n = 2 the cross-flow ½ρU²AC (7.9 kN); the u-buffeting coefficient is ∂F/∂U
/// (central difference).
#[test]
fn yaw_law_of_the_no_barrier_loads_and_its_buffeting_slope() {
    use vehicle::model::car_wind;
    let data = VehicleData::parse(BUNDLED, "bundled").unwrap();
    let (u, v, len): (f64, f64, f64) = (20.0, 200.0 / 3.6, 25.7);
    let area = len * 3.7;
    let vr = (u * u + v * v).sqrt();
    let mut c = data.aerodynamics.open.head;
    assert_eq!(c.yaw_exponent, 1.0, "bundled no-barrier yaw exponent");
    for (n, expect) in [
        (1.0, 0.5 * 1.225 * vr * u * area * 0.34),
        (0.0, 0.5 * 1.225 * vr * vr * area * 0.34),
        (2.0, 0.5 * 1.225 * u * u * area * 0.34),
    ] {
        c.yaw_exponent = n;
        let w = car_wind(&data, &c, len, u, v);
        assert!(
            (w.steady[0] - expect).abs() < 1e-9 * expect,
            "n = {n}: {} vs {expect}",
            w.steady[0]
        );
        let e = 1e-4;
        let slope = (car_wind(&data, &c, len, u + e, v).steady[0]
            - car_wind(&data, &c, len, u - e, v).steady[0])
            / (2.0 * e);
        assert!(
            (w.u_coef[0] - slope).abs() < 1e-6 * slope.abs(),
            "n = {n}: ∂F/∂U {} vs {slope}",
            w.u_coef[0]
        );
    }
    // Seed eq. 6 literally (the operating-point coefficients, n = 0): the u-term ½ρAV_R²·C·2ū/V_R²
    // = ρAūC, the w-term ½ρAV_R²·C'·w/Ū (H·A for the moment).
    c.yaw_exponent = 0.0;
    (c.d_side, c.d_lift, c.d_moment) = (0.8, -1.3, 0.45);
    let wind = car_wind(&data, &c, len, u, v);
    let rho = 1.225;
    let by_eq6 = [
        (rho * area * u * c.side, 0.5 * rho * area * vr * vr * c.d_side / u),
        (rho * area * u * c.lift, 0.5 * rho * area * vr * vr * c.d_lift / u),
        (
            rho * area * 3.7 * u * c.moment,
            0.5 * rho * area * 3.7 * vr * vr * c.d_moment / u,
        ),
    ];
    for (i, (du, dw)) in by_eq6.into_iter().enumerate() {
        assert!(
            (wind.u_coef[i] - du).abs() < 1e-9 * du.abs(),
            "u-term {i}: {} vs {du}",
            wind.u_coef[i]
        );
        assert!(
            (wind.w_coef[i] - dw).abs() < 1e-9 * dw.abs(),
            "w-term {i}: {} vs {dw}",
            wind.w_coef[i]
        );
    }
    c.yaw_exponent = 1.0;
    let head = car_wind(&data, &c, len, u, v).steady[0];
    assert!(
        (head - 23_384.0).abs() < 10.0,
        "head car side force without barrier {head} N"
    );
}
