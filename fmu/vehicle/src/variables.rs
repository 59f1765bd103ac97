//! The vehicle's variable table and value-reference layout (the one source of truth).

use fmi2_export::{DefaultExperiment, ModelInfo, UnitDefinition, Value, VarType, Variability, Variable};

use crate::model::Parameters;

/// Cars the interface exposes.
pub const MAX_CARS: usize = 16;
/// Wheelsets the interface exposes (4 per car).
pub const MAX_WHEELSETS: usize = 4 * MAX_CARS;
/// Gangways the interface exposes.
pub const MAX_GANGWAYS: usize = MAX_CARS - 1;

/// Track inputs per wheelset: dy, dz, rx, vy, vz, wx, sy, sz, ay, az, ax.
pub const TRACK_INPUTS: usize = 11;

/// Value references.
pub mod vr {
    /// Integer n_cars.
    pub const N_CARS: u32 = 1;
    /// Integer irregularity_seed.
    pub const IRREGULARITY_SEED: u32 = 2;
    /// Integer wind_seed.
    pub const WIND_SEED: u32 = 3;
    /// Integer wind_frequencies.
    pub const WIND_FREQUENCIES: u32 = 4;
    /// String formation.
    pub const FORMATION: u32 = 10;
    /// String vehicle_data.
    pub const VEHICLE_DATA: u32 = 11;
    /// String irregularity.
    pub const IRREGULARITY: u32 = 12;
    /// String contact.
    pub const CONTACT: u32 = 13;
    /// Boolean wind_barrier.
    pub const WIND_BARRIER: u32 = 15;
    /// Boolean buffeting.
    pub const BUFFETING: u32 = 16;
    /// Boolean stop_on_lift_off.
    pub const STOP_ON_LIFT_OFF: u32 = 17;
    /// Inputs `wheelset[k].track.dy` = TRACK + k; dz, rx, vy, vz, wx, sy, sz at +100 each.
    pub const TRACK: u32 = 1000;
    /// Inputs `wheelset[k].track.ay` = TRACK_ACC + k; az, ax at +100 each.
    pub const TRACK_ACC: u32 = 4000;
    /// String track_acceleration.
    pub const TRACK_ACCELERATION: u32 = 14;

    /// Base reference of track input component `c` (the order of `Inputs::track`).
    pub const fn track(c: usize) -> u32 {
        if c < 8 {
            TRACK + 100 * c as u32
        } else {
            TRACK_ACC + 100 * (c as u32 - 8)
        }
    }
    /// Inputs `gangway[j].Fy` = GANGWAY_F + j; Fz at +100.
    pub const GANGWAY_F: u32 = 1800;
    /// Outputs `wheelset[k].x` = WHEEL + k; Fy, Fz, Mx, Q_left, Q_right, P_left, P_right at +100 each.
    pub const WHEEL: u32 = 2000;
    /// Outputs `gangway[j].dy` = GANGWAY + j; dz, vy, vz at +100 each.
    pub const GANGWAY: u32 = 2800;
    /// Outputs `car[i].ay` = CAR + i; az, Q_max, derailment_max, offload_max, overturning_max at +100.
    pub const CAR: u32 = 3200;
    /// Output train.speed.
    pub const TRAIN_SPEED: u32 = 3900;
    /// Integer output n_dof.
    pub const N_DOF: u32 = 3901;
    /// Integer output steps.
    pub const STEPS: u32 = 3902;
}

/// What a Real value reference other than a parameter names (indices 0-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RealSlot {
    /// Input `wheelset[k+1].track.<c>`, c in the order of `Inputs::track`.
    Track(usize, usize),
    /// Input `gangway[j+1].Fy` (c = 0) or `.Fz` (c = 1).
    GangwayForce(usize, usize),
    /// Output `wheelset[k+1].<c>`: x, Fy, Fz, Mx, Q_left, Q_right, P_left, P_right.
    Wheel(usize, usize),
    /// Output `gangway[j+1].<c>`: dy, dz, vy, vz.
    Gangway(usize, usize),
    /// Output `car[i+1].<c>`: ay, az, Q_max, derailment_max, offload_max, overturning_max.
    Car(usize, usize),
    /// Output `train.speed`.
    TrainSpeed,
}

/// The slot of `vr` from its block vr / 100 (base of an array variable) and index vr % 100 (1-based
/// element), or None.
#[inline]
pub fn real_slot(vr: u32) -> Option<RealSlot> {
    const TRACK: u32 = vr::TRACK / 100;
    const TRACK_ACC: u32 = vr::TRACK_ACC / 100;
    const GANGWAY_F: u32 = vr::GANGWAY_F / 100;
    const WHEEL: u32 = vr::WHEEL / 100;
    const GANGWAY: u32 = vr::GANGWAY / 100;
    const CAR: u32 = vr::CAR / 100;
    // Last blocks: first + components − 1.
    const TRACK_END: u32 = TRACK + 7;
    const TRACK_ACC_END: u32 = TRACK_ACC + 2;
    const GANGWAY_F_END: u32 = GANGWAY_F + 1;
    const WHEEL_END: u32 = WHEEL + 7;
    const GANGWAY_END: u32 = GANGWAY + 3;
    const CAR_END: u32 = CAR + 5;
    if vr == vr::TRAIN_SPEED {
        return Some(RealSlot::TrainSpeed);
    }
    let (block, e) = (vr / 100, ((vr % 100) as usize).checked_sub(1)?);
    let (first, count) = match block {
        TRACK..=TRACK_END => (TRACK, MAX_WHEELSETS),
        TRACK_ACC..=TRACK_ACC_END => (TRACK_ACC, MAX_WHEELSETS),
        GANGWAY_F..=GANGWAY_F_END => (GANGWAY_F, MAX_GANGWAYS),
        WHEEL..=WHEEL_END => (WHEEL, MAX_WHEELSETS),
        GANGWAY..=GANGWAY_END => (GANGWAY, MAX_GANGWAYS),
        CAR..=CAR_END => (CAR, MAX_CARS),
        _ => return None,
    };
    if e >= count {
        return None;
    }
    let c = (block - first) as usize;
    Some(match first {
        TRACK => RealSlot::Track(e, c),
        TRACK_ACC => RealSlot::Track(e, c + 8),
        GANGWAY_F => RealSlot::GangwayForce(e, c),
        WHEEL => RealSlot::Wheel(e, c),
        GANGWAY => RealSlot::Gangway(e, c),
        _ => RealSlot::Car(e, c),
    })
}

fmi2_export::real_parameters! {
    Parameters;
    speed = 20, "speed", "m/s", Some(0.0), "Constant train speed V (default 200 km/h, at most 200 m/s); passed on as train.speed";
    x0 = 21, "x0", "m", None, "Position of the leading wheelset at t = 0 (x = 0 at the first abutment's bearing line)";
    wind_speed = 22, "wind_speed", "m/s", Some(0.0), "Mean crosswind U perpendicular to the track, blowing towards +y (at most 100 m/s); 0 = no wind";
    lambda_min = 23, "irregularity_lambda_min", "m", Some(0.0), "Shortest wavelength of the track irregularity";
    lambda_max = 24, "irregularity_lambda_max", "m", Some(0.0), "Longest wavelength of the track irregularity (at most the 1638.4 m period of the profile)";
    dt_max = 25, "dt_max", "s", Some(0.0), "Largest internal Newmark step; each communication step is split into equal steps no longer than this";
    wind.height = 26, "wind_height", "m", Some(0.0), "Height Z above ground in the wind spectra (f = nZ/U); the bridge's wind_height: same values, same wind";
    wind.roughness_length = 27, "roughness_length", "m", Some(0.0), "Terrain roughness length z0 (u* = 0.4 U/ln(Z/z0)); the bridge's roughness_length";
    wind.coherence_c = 28, "coherence_c", "1", Some(0.0), "Davenport coherence decay coefficient C; the bridge's coherence_c";
    wind.f_max = 29, "wind_f_max", "Hz", Some(0.0), "Highest frequency of the fluctuating wind; the bridge's wind_f_max";
    wind.dx = 30, "wind_dx", "m", Some(0.0), "Spacing of the wind field's stations along x; the bridge's wind_dx";
    wind.x_start = 31, "wind_x_start", "m", None, "x of the first wind station (the start of the station chain shared with the bridge)";
}

const TRACK_IN: [(&str, &str, &str); TRACK_INPUTS] = [
    ("dy", "m", "Lateral displacement of the track centre line at wheelset[k].x (bridge load[k].dy)"),
    ("dz", "m", "Vertical displacement of the track centre line at wheelset[k].x, up positive (bridge load[k].dz)"),
    ("rx", "rad", "Track roll (cross-level rotation of the deck) at wheelset[k].x (bridge load[k].rx)"),
    ("vy", "m/s", "Rate of dy at the fixed point x (bridge load[k].vy); speed*sy is added for the rate along the moving wheelset"),
    ("vz", "m/s", "Rate of dz at the fixed point x (bridge load[k].vz); speed*sz is added for the rate along the moving wheelset"),
    ("wx", "rad/s", "Rate of rx (bridge load[k].wx)"),
    ("sy", "1", "Slope d(dy)/dx of the track at wheelset[k].x (bridge load[k].sy; optional, 0 if unconnected)"),
    ("sz", "1", "Slope d(dz)/dx of the track at wheelset[k].x (bridge load[k].sz; optional, 0 if unconnected)"),
    ("ay", "m/s2", "Acceleration of dy at the fixed point x (bridge load[k].ay; used when track_acceleration = input)"),
    ("az", "m/s2", "Acceleration of dz at the fixed point x (bridge load[k].az; used when track_acceleration = input)"),
    ("ax", "rad/s2", "Acceleration of rx (bridge load[k].ax; used when track_acceleration = input)"),
];

const WHEEL_OUT: [(&str, &str, &str); 8] = [
    ("x", "m", "Position of wheelset k along the track (-10000 for wheelsets beyond n_cars, which carry no force)"),
    ("Fy", "N", "Lateral force wheelset k exerts on the track (= -(Q_left + Q_right))"),
    ("Fz", "N", "Vertical force wheelset k exerts on the track (< 0 at rest: its share of the train's weight)"),
    ("Mx", "N.m", "Moment about the track centre line (rail level) wheelset k exerts on the track, -b(P_left - P_right)"),
    ("Q_left", "N", "Lateral rail-on-wheel force of the left wheel (+y side), +y positive; half the wheelset's lateral force"),
    ("Q_right", "N", "Lateral rail-on-wheel force of the right wheel (-y side), +y positive; half the wheelset's lateral force"),
    ("P_left", "N", "Vertical rail-on-wheel force (wheel load) of the left wheel (+y side), up positive"),
    ("P_right", "N", "Vertical rail-on-wheel force (wheel load) of the right wheel (-y side), up positive"),
];

const GANGWAY_OUT: [(&str, &str, &str); 4] = [
    ("dy", "m", "Lateral relative displacement at the gangway centre: car j+1's front end minus car j's rear end (from static equilibrium)"),
    ("dz", "m", "Vertical relative displacement at the gangway centre: car j+1's front end minus car j's rear end (from static equilibrium)"),
    ("vy", "m/s", "Rate of gangway[j].dy"),
    ("vz", "m/s", "Rate of gangway[j].dz"),
];

const CAR_OUT: [(&str, &str, &str); 6] = [
    ("ay", "m/s2", "Lateral car-body acceleration at the floor point above the car centre (for the Sperling index)"),
    ("az", "m/s2", "Vertical car-body acceleration at the floor point above the car centre (for the Sperling index)"),
    ("Q_max", "N", "Largest wheelset lateral force |Q_left + Q_right| of the car so far (seed eq. 7, limit 10 + P0/3 kN, P0 the static axle load)"),
    ("derailment_max", "1", "Largest derailment factor |Q|/P of a wheel of the car so far (seed eq. 8, limit 0.8)"),
    ("offload_max", "1", "Largest offload factor (P_static - P)/P_static of a wheel of the car so far (seed eq. 9, limit 0.6)"),
    ("overturning_max", "1", "Largest overturning factor |P_left - P_right|/(P_left + P_right) of a wheelset of the car so far (seed eq. 10, limit 0.8)"),
];

/// The model's static description.
pub fn model_info() -> ModelInfo {
    let p = Parameters::default();
    let mut v = vec![
        Variable::parameter("n_cars", vr::N_CARS, Value::Integer(p.n_cars), "Number of cars (1 … 16)")
            .with_range(Some(1.0), Some(MAX_CARS as f64)),
        Variable::parameter("irregularity_seed", vr::IRREGULARITY_SEED, Value::Integer(p.irregularity_seed), "Seed of the random track irregularity"),
        Variable::parameter("wind_seed", vr::WIND_SEED, Value::Integer(p.wind_seed), "Seed of the fluctuating wind field (the bridge's wind_seed: same seed, same wind)"),
        Variable::parameter("wind_frequencies", vr::WIND_FREQUENCIES, Value::Integer(p.wind.frequencies), "Frequency lines of the wind field (a power of two); the field repeats after wind_frequencies/wind_f_max seconds; the bridge's wind_frequencies")
            .with_range(Some(2.0), Some(dynamics::wind::MAX_FREQUENCIES as f64)),
        Variable::parameter("formation", vr::FORMATION, Value::String(p.formation.clone()), "Car-type letters head first, one per car (types defined in vehicle_data: M motor, T trailer)"),
        Variable::parameter("vehicle_data", vr::VEHICLE_DATA, Value::String(p.vehicle_data.clone()), "Vehicle data file (TOML, see resources/crh2.toml); empty = the bundled CRH2 data"),
        Variable::parameter("irregularity", vr::IRREGULARITY, Value::String(p.irregularity.clone()), "Track irregularity: german_low, german_high or none"),
        Variable::parameter("contact", vr::CONTACT, Value::String(p.contact.clone()), "Wheel-rail model: displacement (displacement compatibility: the wheelsets follow the rail) or hertz (all 27 DOF free, Hertzian vertical contact with lift-off, linear Kalker creep and lateral contact stiffness)"),
        Variable::parameter("track_acceleration", vr::TRACK_ACCELERATION, Value::String(p.track_acceleration.clone()), "Track acceleration under the wheelsets (their inertia, displacement contact): input (the bridge's material accelerations wheelset[k].track.ay/az/ax) or difference (backward difference of vy/vz/wx between communication points, for bridges that give no accelerations)"),
        Variable::parameter("wind_barrier", vr::WIND_BARRIER, Value::Boolean(p.wind_barrier), "Wind barrier on the bridge (selects the aerodynamic coefficients with or without barrier)"),
        Variable::parameter("buffeting", vr::BUFFETING, Value::Boolean(p.buffeting), "Add buffeting (seed eq. 6) from the shared fluctuating wind field to the steady wind (when wind_speed > 0)"),
        Variable::parameter("stop_on_lift_off", vr::STOP_ON_LIFT_OFF, Value::Boolean(p.stop_on_lift_off), "A wheel lift-off (hertz) or wheel unloading to P <= 0 (displacement) fails fmi2DoStep with its time and wheel, instead of a logged warning and going on"),
    ];
    for r in REAL_PARAMETERS {
        v.push(r.variable(p.real(r.vr).unwrap_or(0.0)));
    }
    for (c, (name, unit, d)) in TRACK_IN.iter().enumerate() {
        for k in 1..=MAX_WHEELSETS {
            v.push(Variable::input(
                format!("wheelset[{k}].track.{name}"),
                vr::track(c) + k as u32,
                0.0,
                unit,
                *d,
            ));
        }
    }
    for (c, name) in ["Fy", "Fz"].iter().enumerate() {
        for j in 1..=MAX_GANGWAYS {
            v.push(Variable::input(
                format!("gangway[{j}].{name}"),
                vr::GANGWAY_F + 100 * c as u32 + j as u32,
                0.0,
                "N",
                format!("{} force the windshield exerts on car j+1's front end (car j's rear end gets the opposite)", if c == 0 { "Lateral" } else { "Vertical" }),
            ));
        }
    }
    for (c, (name, unit, d)) in WHEEL_OUT.iter().enumerate() {
        for k in 1..=MAX_WHEELSETS {
            v.push(Variable::output(
                format!("wheelset[{k}].{name}"),
                vr::WHEEL + 100 * c as u32 + k as u32,
                unit,
                *d,
            ));
        }
    }
    for (c, (name, unit, d)) in GANGWAY_OUT.iter().enumerate() {
        for j in 1..=MAX_GANGWAYS {
            v.push(Variable::output(
                format!("gangway[{j}].{name}"),
                vr::GANGWAY + 100 * c as u32 + j as u32,
                unit,
                *d,
            ));
        }
    }
    for (c, (name, unit, d)) in CAR_OUT.iter().enumerate() {
        for i in 1..=MAX_CARS {
            v.push(Variable::output(
                format!("car[{i}].{name}"),
                vr::CAR + 100 * c as u32 + i as u32,
                unit,
                *d,
            ));
        }
    }
    v.push(Variable::output(
        "train.speed",
        vr::TRAIN_SPEED,
        "m/s",
        "Train speed (the parameter speed, passed on to the windshields)",
    ));
    for (name, r, d) in [
        (
            "n_dof",
            vr::N_DOF,
            "Free degrees of freedom integrated (15 per car; the 12 wheelset DOFs follow the rail)",
        ),
        ("steps", vr::STEPS, "Internal Newmark steps taken so far"),
    ] {
        let mut o = Variable::output(name, r, "1", d);
        o.var_type = VarType::Integer;
        o.unit = None;
        o.variability = Variability::Discrete;
        v.push(o);
    }
    ModelInfo {
        model_name: "vehicle".into(),
        model_identifier: "vehicle".into(),
        description: "CRH2-type train of up to 16 cars (27 DOF each: body, 2 bogies, 4 wheelsets) with linear suspensions, displacement-compatible wheel-rail interaction, German track irregularity, crosswind with buffeting and the safety indices of seed 001".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        units: vec![
            UnitDefinition::new("1", 0, 0, 0, 0),
            UnitDefinition::new("m", 0, 1, 0, 0),
            UnitDefinition::new("s", 0, 0, 1, 0),
            UnitDefinition::new("Hz", 0, 0, -1, 0),
            UnitDefinition::new("m/s", 0, 1, -1, 0),
            UnitDefinition::new("m/s2", 0, 1, -2, 0),
            UnitDefinition::new("rad", 0, 0, 0, 1),
            UnitDefinition::new("rad/s", 0, 0, -1, 1),
            UnitDefinition::new("rad/s2", 0, 0, -2, 1),
            UnitDefinition::new("N", 1, 1, -2, 0),
            UnitDefinition::new("N.m", 1, 2, -2, 0),
        ],
        log_categories: vec![],
        default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: 13.0, tolerance: 1e-6, step_size: 1e-3 }),
        variables: v,
    }
}

#[cfg(test)]
mod tests {
    use fmi2_export::variables::array_index;

    use super::*;

    /// The slot of every reference below 10 000 as a search through the array variables' bases finds it.
    #[test]
    fn real_slots_are_those_of_the_variable_bases() {
        let search = |r: u32| {
            type Make = fn(usize, usize) -> RealSlot;
            let arrays: [(u32, usize, usize, Make); 4] = [
                (vr::GANGWAY_F, 2, MAX_GANGWAYS, RealSlot::GangwayForce),
                (vr::WHEEL, 8, MAX_WHEELSETS, RealSlot::Wheel),
                (vr::GANGWAY, 4, MAX_GANGWAYS, RealSlot::Gangway),
                (vr::CAR, 6, MAX_CARS, RealSlot::Car),
            ];
            let track = (0..TRACK_INPUTS)
                .find_map(|c| array_index(r, vr::track(c), MAX_WHEELSETS).map(|k| RealSlot::Track(k, c)));
            let arrays = arrays.iter().find_map(|&(base, n, count, make)| {
                (0..n).find_map(|c| array_index(r, base + 100 * c as u32, count).map(|e| make(e, c)))
            });
            track
                .or(arrays)
                .or((r == vr::TRAIN_SPEED).then_some(RealSlot::TrainSpeed))
        };
        let mut found = 0;
        for r in 0..10_000 {
            assert_eq!(real_slot(r), search(r), "value reference {r}");
            found += usize::from(search(r).is_some());
        }
        let inputs = MAX_WHEELSETS * TRACK_INPUTS + 2 * MAX_GANGWAYS;
        let outputs = 8 * MAX_WHEELSETS + 4 * MAX_GANGWAYS + 6 * MAX_CARS + 1;
        assert_eq!(found, inputs + outputs);
        let names = model_info().variables;
        for (r, slot) in [
            (1001, RealSlot::Track(0, 0)),
            (4264, RealSlot::Track(63, 10)),
            (3716, RealSlot::Car(15, 5)),
        ] {
            assert_eq!(real_slot(r), Some(slot));
            assert!(names.iter().any(|v| v.vr == r), "{r}");
        }
    }
}
