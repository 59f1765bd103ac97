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
