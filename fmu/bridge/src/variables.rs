//! The bridge's variable table and value-reference layout (the one source of truth).

use fmi2_export::{DefaultExperiment, ModelInfo, UnitDefinition, Value, VarType, Variability, Variable};

use crate::model::Parameters;

/// Wheelset loads the interface exposes (16 cars × 4 wheelsets).
pub const MAX_LOADS: usize = 64;
/// Spans whose midspan outputs the interface exposes.
pub const MAX_SPANS: usize = 20;
/// Most beam elements per span (memory and time grow with it; 64 resolves far beyond the wheel base).
pub const MAX_ELEMENTS_PER_SPAN: usize = 64;
/// Most beam elements per pier.
pub const MAX_PIER_ELEMENTS: usize = 32;
/// Most frequency lines of the wind field.
pub const MAX_WIND_FREQUENCIES: usize = dynamics::wind::MAX_FREQUENCIES;
/// Most degrees of freedom for mode superposition (the eigensolver is dense: 4000 DOF take 128 MB).
pub const MAX_MODAL_DOF: usize = 4000;

/// Value references.
pub mod vr {
    /// Integer n_spans.
    pub const N_SPANS: u32 = 1;
    /// Integer elements_per_span.
    pub const ELEMENTS_PER_SPAN: u32 = 2;
    /// Integer pier_elements.
    pub const PIER_ELEMENTS: u32 = 3;
    /// Integer n_modes.
    pub const N_MODES: u32 = 4;
    /// Integer wind_seed.
    pub const WIND_SEED: u32 = 5;
    /// Integer wind_frequencies.
    pub const WIND_FREQUENCIES: u32 = 6;
    /// Boolean rigid_supports.
    pub const RIGID_SUPPORTS: u32 = 10;
    /// Boolean wind_barrier.
    pub const WIND_BARRIER: u32 = 11;
    /// Boolean buffeting.
    pub const BUFFETING: u32 = 12;
    /// String mass_matrix.
    pub const MASS_MATRIX: u32 = 15;
    /// String stiffness_matrix.
    pub const STIFFNESS_MATRIX: u32 = 16;
    /// String dof_map.
    pub const DOF_MAP: u32 = 17;
    /// Inputs `load[k].x` = LOAD_X + k.
    pub const LOAD_X: u32 = 1000;
    /// Inputs `load[k].Fy`.
    pub const LOAD_FY: u32 = 1100;
    /// Inputs `load[k].Fz`.
    pub const LOAD_FZ: u32 = 1200;
    /// Inputs `load[k].Mx`.
    pub const LOAD_MX: u32 = 1300;
    /// Outputs `load[k].dy`; dz, rx, vy, vz, wx, sy, sz follow at +100 each.
    pub const LOAD_DY: u32 = 2000;
    /// Outputs `span[s].mid.dy` = MID + s; dz, ay, az at +100 each.
    pub const MID: u32 = 3000;
    /// Outputs `load[k].ay`; az, ax follow at +100 each.
    pub const LOAD_AY: u32 = 4000;
    /// Integer output n_dof.
    pub const N_DOF: u32 = 3900;
    /// Integer output steps.
    pub const STEPS: u32 = 3901;
}

fmi2_export::real_parameters! {
    Parameters;
    span_length = 20, "span_length", "m", Some(0.0), "Girder length of one span, end to end (default 32.6 m, seed 001 §3.1)";
    bearing_spacing = 21, "bearing_spacing", "m", Some(0.0), "Distance between the bearing lines of a span = calculated span L (default 31.5 m); the girder overhangs (span_length - bearing_spacing)/2 at each end";
    joint_gap = 22, "joint_gap", "m", Some(0.0), "Gap between the girder ends of adjacent spans (default 0.2 m); a load in the gap sees the nearer girder end";
    pier_height = 23, "pier_height", "m", Some(0.0), "Pier height from the fixed base to the bearings (default 20 m)";
    deck_e = 24, "deck.E", "Pa", Some(0.0), "Young's modulus of the girder";
    deck_poisson = 25, "deck.nu", "1", Some(0.0), "Poisson's ratio of the girder (G = E/(2(1+nu)))";
    deck_area = 26, "deck.A", "m2", Some(0.0), "Cross-section area of the girder (32 m box girder of published train-bridge codes)";
    deck_iy = 27, "deck.Iy", "m4", Some(0.0), "Second moment for vertical bending (about the lateral axis)";
    deck_iz = 28, "deck.Iz", "m4", Some(0.0), "Second moment for lateral bending (about the vertical axis)";
    deck_j = 29, "deck.J", "m4", Some(0.0), "Torsion constant of the girder";
    deck_density = 30, "deck.density", "kg/m3", Some(0.0), "Girder density; mass per length = deck.density*deck.A + added_mass";
    added_mass = 31, "added_mass", "kg/m", Some(0.0), "Second-phase dead load (ballast, track, barriers) per length; default 14 t/m gives 36.22 t/m in total and a first vertical span frequency of 5.11 Hz (ASSUMED to meet physics.md's 5.1 Hz)";
    deck_mass_moment = 32, "deck.mass_moment", "kg.m2/m", Some(0.0), "Mass moment of inertia about the deck axis per length (ASSUMED: density*(Iy+Iz) + added_mass*(3.5 m)^2)";
    pier_e = 33, "pier.E", "Pa", Some(0.0), "Young's modulus of the piers";
    pier_poisson = 34, "pier.nu", "1", Some(0.0), "Poisson's ratio of the piers";
    pier_area = 35, "pier.A", "m2", Some(0.0), "Pier area (ASSUMED solid round-ended section 3 m along the track x 7 m across: 19.07 m2)";
    pier_iy = 36, "pier.Iy", "m4", Some(0.0), "Pier second moment for longitudinal sway, about the lateral axis (ASSUMED section: 12.98 m4)";
    pier_ix = 37, "pier.Ix", "m4", Some(0.0), "Pier second moment for lateral sway, about the track axis (ASSUMED section: 66.25 m4)";
    pier_j = 38, "pier.J", "m4", Some(0.0), "Pier torsion constant (ASSUMED section, rectangle formula: 46.0 m4)";
    pier_density = 39, "pier.density", "kg/m3", Some(0.0), "Pier density";
    damping_ratio = 40, "damping_ratio", "1", Some(0.0), "Rayleigh damping ratio zeta at damping_f1 and damping_f2";
    damping_f1 = 41, "damping_f1", "Hz", Some(0.0), "First Rayleigh target frequency; 0 = the closed-form first vertical span frequency (pi/2L^2)sqrt(E Iy/m)";
    damping_f2 = 42, "damping_f2", "Hz", Some(0.0), "Second Rayleigh target frequency; 0 = the closed-form first torsional span frequency (1/2L)sqrt(G J/mass_moment)";
    track_eccentricity = 43, "track_eccentricity", "m", None, "Lateral offset y of the loaded track's centre line from the deck centroid, positive leeward (+y)";
    track_height = 44, "track_height", "m", None, "Height of the track centre line above the deck centroid (1.14 m deck top + 0.5 m track)";
    dt_max = 45, "dt_max", "s", Some(0.0), "Largest internal Newmark step; each communication step is split into equal steps no longer than this";
    wind_speed = 46, "wind_speed", "m/s", Some(0.0), "Mean crosswind U (blowing towards +y); 0 = no wind. The steady loads scale with (U/wind_reference_speed)^2";
    air_density = 47, "air_density", "kg/m3", Some(0.0), "Air density rho for the buffeting slope terms";
    wind.height = 48, "wind_height", "m", Some(0.0), "Height Z of the deck above ground in the wind spectra (f = nZ/U); the vehicle's parameter of the same name: same values, same wind";
    wind.roughness_length = 49, "roughness_length", "m", Some(0.0), "Terrain roughness length z0 (u* = 0.4 U/ln(Z/z0)); the vehicle's parameter of the same name: same values, same wind";
    wind.coherence_c = 50, "coherence_c", "1", Some(0.0), "Davenport coherence decay coefficient C; the vehicle's parameter of the same name: same values, same wind";
    wind.f_max = 51, "wind_f_max", "Hz", Some(0.0), "Highest frequency of the fluctuating wind; the vehicle's parameter of the same name: same values, same wind";
    wind.dx = 52, "wind_dx", "m", Some(0.0), "Spacing of the wind field's stations along x; the vehicle's parameter of the same name: same values, same wind";
    wind.x_start = 53, "wind_x_start", "m", None, "x of the first wind station (the start of the station chain shared with the vehicle)";
    drag_barrier = 54, "wind.drag_barrier", "N/m", None, "Steady lateral deck load per length at wind_reference_speed with barrier (seed 001 Table 2: 2690.99)";
    lift_barrier = 55, "wind.lift_barrier", "N/m", None, "Steady vertical (up) deck load per length with barrier (seed 001 Table 2: 3908.66)";
    moment_barrier = 56, "wind.moment_barrier", "N.m/m", None, "Steady deck moment about +x per length with barrier (seed 001 Table 2: 10703.05)";
    drag_open = 57, "wind.drag_open", "N/m", None, "Steady lateral deck load per length without barrier (ASSUMED from seed Table 1: C_D 2.45 on H 2.85 m, 0.5 rho U^2 at 20 m/s)";
    lift_open = 58, "wind.lift_open", "N/m", None, "Steady lift per length without barrier (ASSUMED from seed Table 1: C_L 0.12 on B 12.2 m)";
    moment_open = 59, "wind.moment_open", "N.m/m", None, "Steady moment per length without barrier (ASSUMED from seed Table 1: C_M 0.11 on B^2)";
    wind_reference_speed = 60, "wind.reference_speed", "m/s", Some(0.0), "Wind speed at which the steady loads are given (seed 001: 20 m/s)";
    deck_width = 61, "wind.deck_width", "m", Some(0.0), "Deck width B, the reference length of the slope coefficients";
    drag_slope = 62, "wind.dCD", "1/rad", None, "dC_D/d(alpha) of the deck (ASSUMED 0)";
    lift_slope = 63, "wind.dCL", "1/rad", None, "dC_L/d(alpha) of the deck (ASSUMED 4.0, typical box girder)";
    moment_slope = 64, "wind.dCM", "1/rad", None, "dC_M/d(alpha) of the deck (ASSUMED 1.0)";
}

const TRACK_OUT: [(&str, &str, &str); 8] = [
    (
        "dy",
        "m",
        "Lateral displacement of the track centre line at load[k].x (0 off the bridge)",
    ),
    (
        "dz",
        "m",
        "Vertical displacement of the track centre line at load[k].x, up positive",
    ),
    (
        "rx",
        "rad",
        "Roll (cross-level rotation) of the deck at load[k].x",
    ),
    (
        "vy",
        "m/s",
        "Rate of dy at the fixed point x (add speed*sy for the rate along the moving wheelset)",
    ),
    (
        "vz",
        "m/s",
        "Rate of dz at the fixed point x (add speed*sz for the rate along the moving wheelset)",
    ),
    ("wx", "rad/s", "Rate of rx at the fixed point x"),
    ("sy", "1", "Slope d(dy)/dx of the track at load[k].x"),
    ("sz", "1", "Slope d(dz)/dx of the track at load[k].x"),
];

const TRACK_ACC_OUT: [(&str, &str, &str); 3] = [
    (
        "ay",
        "m/s2",
        "Lateral acceleration of the track centre line at the fixed point x (material, no convective part)",
    ),
    (
        "az",
        "m/s2",
        "Vertical acceleration of the track centre line at the fixed point x (material, no convective part)",
    ),
    (
        "ax",
        "rad/s2",
        "Roll acceleration of the deck at the fixed point x",
    ),
];

const MID_OUT: [(&str, &str, &str); 4] = [
    ("dy", "m", "Lateral displacement of the deck centroid at midspan"),
    ("dz", "m", "Vertical displacement of the deck centroid at midspan"),
    (
        "ay",
        "m/s2",
        "Lateral acceleration of the deck centroid at midspan",
    ),
    (
        "az",
        "m/s2",
        "Vertical acceleration of the deck centroid at midspan",
    ),
];

/// The model's static description.
pub fn model_info() -> ModelInfo {
    let p = Parameters::default();
    let int = |name: &str, vr: u32, v: i32, min: f64, max: usize, d: &str| {
        Variable::parameter(name, vr, Value::Integer(v), d).with_range(Some(min), Some(max as f64))
    };
    let mut v = vec![
        int("n_spans", vr::N_SPANS, p.n_spans, 1.0, MAX_SPANS, "Number of simply supported spans"),
        int("elements_per_span", vr::ELEMENTS_PER_SPAN, p.elements_per_span, 2.0, MAX_ELEMENTS_PER_SPAN, "Euler-Bernoulli beam elements between the bearings of a span (plus one per overhang)"),
        int("pier_elements", vr::PIER_ELEMENTS, p.pier_elements, 1.0, MAX_PIER_ELEMENTS, "Beam elements per pier"),
        int("n_modes", vr::N_MODES, p.n_modes, 0.0, MAX_MODAL_DOF, "0 = Newmark on the full FE system; n > 0 = mode superposition of the first n modes of K phi = w^2 M phi (dense eigensolver: models of at most 4000 DOF)"),
        Variable::parameter("wind_seed", vr::WIND_SEED, Value::Integer(p.wind_seed), "Seed of the fluctuating wind field (the vehicle's wind_seed: same seed, same wind)"),
        int("wind_frequencies", vr::WIND_FREQUENCIES, p.wind.frequencies, 2.0, MAX_WIND_FREQUENCIES, "Frequency lines of the wind field (a power of two); the field repeats after wind_frequencies/wind_f_max seconds; the vehicle's wind_frequencies"),
        Variable::parameter("rigid_supports", vr::RIGID_SUPPORTS, Value::Boolean(p.rigid_supports), "Bearings on rigid ground instead of piers (textbook simply supported spans)"),
        Variable::parameter("wind_barrier", vr::WIND_BARRIER, Value::Boolean(p.wind_barrier), "Wind barrier on the deck (selects the steady deck loads with or without barrier)"),
        Variable::parameter("buffeting", vr::BUFFETING, Value::Boolean(p.buffeting), "Add buffeting from the fluctuating wind field to the steady wind (when wind_speed > 0)"),
        Variable::parameter("mass_matrix", vr::MASS_MATRIX, Value::String(p.mass_matrix.clone()), "External mass matrix: Matrix Market coordinate real symmetric (%%MatrixMarket header or .mtx) or Harwell-Boeing RSA/RUA as Ansys HBMAT writes it (any other file); empty = the built-in beam model"),
        Variable::parameter("stiffness_matrix", vr::STIFFNESS_MATRIX, Value::String(p.stiffness_matrix.clone()), "External stiffness matrix (Matrix Market or Harwell-Boeing, as mass_matrix), same DOFs as mass_matrix"),
        Variable::parameter("dof_map", vr::DOF_MAP, Value::String(p.dof_map.clone()), "DOF map of the deck's track-line nodes: a CSV (header span,x,v,w,rx,ry,rz; 1-based rows of M and K, 0 = fixed) or an Ansys HBMAT .mapping file with NAME.nodes.csv (node,span,x[,coupled]) beside it"),
    ];
    for r in REAL_PARAMETERS {
        v.push(r.variable(p.real(r.vr).unwrap_or(0.0)));
    }
    let inputs = [
        (
            vr::LOAD_X,
            "x",
            "m",
            "Position of wheelset k along the track (x = 0 at the first abutment's bearing line)",
        ),
        (
            vr::LOAD_FY,
            "Fy",
            "N",
            "Lateral force wheelset k exerts on the track",
        ),
        (
            vr::LOAD_FZ,
            "Fz",
            "N",
            "Vertical force wheelset k exerts on the track (its weight: < 0)",
        ),
        (
            vr::LOAD_MX,
            "Mx",
            "N.m",
            "Moment about the track axis wheelset k exerts on the track",
        ),
    ];
    for (base, name, unit, d) in inputs {
        for k in 1..=MAX_LOADS {
            v.push(Variable::input(
                format!("load[{k}].{name}"),
                base + k as u32,
                0.0,
                unit,
                d,
            ));
        }
    }
    for (c, (name, unit, d)) in TRACK_OUT.iter().enumerate() {
        for k in 1..=MAX_LOADS {
            v.push(Variable::output(
                format!("load[{k}].{name}"),
                vr::LOAD_DY + 100 * c as u32 + k as u32,
                unit,
                *d,
            ));
        }
    }
    for (c, (name, unit, d)) in TRACK_ACC_OUT.iter().enumerate() {
        for k in 1..=MAX_LOADS {
            v.push(Variable::output(
                format!("load[{k}].{name}"),
                vr::LOAD_AY + 100 * c as u32 + k as u32,
                unit,
                *d,
            ));
        }
    }
    for (c, (name, unit, d)) in MID_OUT.iter().enumerate() {
        for s in 1..=MAX_SPANS {
            v.push(Variable::output(
                format!("span[{s}].mid.{name}"),
                vr::MID + 100 * c as u32 + s as u32,
                unit,
                format!("{d} of span {s} (0 beyond n_spans; span 6 is the seed's node B138)"),
            ));
        }
    }
    for (name, r, d) in [
        ("n_dof", vr::N_DOF, "Degrees of freedom of the FE model"),
        ("steps", vr::STEPS, "Internal Newmark steps taken so far"),
    ] {
        let mut o = Variable::output(name, r, "1", d);
        o.var_type = VarType::Integer;
        o.unit = None;
        o.variability = Variability::Discrete;
        v.push(o);
    }
    ModelInfo {
        model_name: "bridge".into(),
        model_identifier: "bridge".into(),
        description: "Multi-span simply supported box-girder bridge on piers: 3-D Euler-Bernoulli beam FE, Rayleigh damping, Newmark-beta or mode superposition, moving wheelset loads and deck wind (seed 001)".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        units: vec![
            UnitDefinition::new("1", 0, 0, 0, 0),
            UnitDefinition::new("m", 0, 1, 0, 0),
            UnitDefinition::new("m2", 0, 2, 0, 0),
            UnitDefinition::new("m4", 0, 4, 0, 0),
            UnitDefinition::new("s", 0, 0, 1, 0),
            UnitDefinition::new("Hz", 0, 0, -1, 0),
            UnitDefinition::new("m/s", 0, 1, -1, 0),
            UnitDefinition::new("m/s2", 0, 1, -2, 0),
            UnitDefinition::new("rad", 0, 0, 0, 1),
            UnitDefinition::new("rad/s", 0, 0, -1, 1),
            UnitDefinition::new("rad/s2", 0, 0, -2, 1),
            UnitDefinition::new("1/rad", 0, 0, 0, -1),
            UnitDefinition::new("N", 1, 1, -2, 0),
            UnitDefinition::new("N/m", 1, 0, -2, 0),
            UnitDefinition::new("N.m", 1, 2, -2, 0),
            UnitDefinition::new("N.m/m", 1, 1, -2, 0),
            UnitDefinition::new("Pa", 1, -1, -2, 0),
            UnitDefinition::new("kg/m", 1, -1, 0, 0),
            UnitDefinition::new("kg/m3", 1, -3, 0, 0),
            UnitDefinition::new("kg.m2/m", 1, 1, 0, 0),
        ],
        log_categories: vec![],
        default_experiment: Some(DefaultExperiment { start_time: 0.0, stop_time: 13.0, tolerance: 1e-6, step_size: 1e-3 }),
        variables: v,
    }
}
