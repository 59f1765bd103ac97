//! The windshield model: two lateral parts, each N decoupled modal oscillators (seed 000, eq. 19)
//! ÿ_i + 2ζ_iω_i ẏ_i + ω_i² y_i = (1/M_i) Σ_k φ_i(k) F_k + (Γ_i/M_i)(2ζ_iω_i u̇_b + ω_i² u_b),
//! with the physical response w(k, t) = Σ_i φ_i(k) y_i(t) (eq. 23).
//!
//! The base term is the absolute-coordinate form of −Γ_i·ü_b (y_abs = y_rel + Γ_i u_b/M_i), which
//! needs only the displacement and velocity inputs of the car ends.

use std::path::PathBuf;
use std::sync::Arc;

use dynamics::dopri::Tolerances;
use dynamics::sdof::Oscillator;
use fmi2_export::{Environment, Log, UnitError, UnitResult};
use serde::{Deserialize, Serialize};

use crate::exact::ExactLanes;
use crate::forcing::{Forcing, Held, ModalRhs};
use crate::load::{Projection, SampledLoad, SyntheticLoad, SyntheticSpec, SYNTHETIC_BAND};
use crate::mapping::Surface;
use crate::modal::ModalData;
use crate::pressure::Side;
use crate::rk45::Rk45;
use crate::variables::{DEFAULT_MP_POINTS, MAX_MODES, MAX_POINTS, MEASURING_POINTS};

/// The parameters, as set through the variable table.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Parameters {
    /// Folder with modes.csv and shapes.csv, or a .uff/.unv file; empty = bundled default.
    pub modal_data: String,
    /// UFF: outward normal axis of the part, e.g. `+Z`.
    pub modal_normal: String,
    /// UFF: CSV mapping nodes to test points; empty = every node with shape data.
    pub modal_points: String,
    /// Modes superposed.
    pub n_modes: i32,
    /// '+'-separated load sources.
    pub load_source: String,
    /// CFD pressure CSV, or a STAR-CCM+ export (folder/glob of XYZ tables, or a monitor table).
    pub pressure_file: String,
    /// STAR-CCM+ exports: CSV of each side's origin and s, h axes in the CFD coordinates.
    pub probe_frames: String,
    /// STAR-CCM+ monitor table: CSV of each probe's name and X, Y, Z.
    pub probe_coordinates: String,
    /// Gangway index from the head car.
    pub position: i32,
    /// Seed of the synthetic load.
    pub seed: i32,
    /// `rk45` or `exact`.
    pub integrator: String,
    /// rk45 relative tolerance.
    pub rtol: f64,
    /// rk45 absolute tolerance.
    pub atol: f64,
    /// Air density, kg/m³.
    pub rho_air: f64,
    /// Width b of a lateral part, m.
    pub surface_width: f64,
    /// Height H of a lateral part, m.
    pub surface_height: f64,
    /// Rubber mass per area, kg/m².
    pub surface_density: f64,
    /// Synthetic load sample interval, s.
    pub load_dt: f64,
    /// Repeat the pressure file.
    pub pressure_repeat: bool,
    /// Factor on the synthetic fluctuation.
    pub synthetic_scale: f64,
    /// Bellows lateral stiffness, N/m.
    pub stiffness_y: f64,
    /// Bellows vertical stiffness, N/m.
    pub stiffness_z: f64,
    /// Bellows lateral damping, N·s/m.
    pub damping_y: f64,
    /// Bellows vertical damping, N·s/m.
    pub damping_z: f64,
    /// Test point of each measuring point.
    pub mp_point: [i32; MEASURING_POINTS],
}

/// The inputs, held over a communication step.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Train speed, m/s.
    pub speed: f64,
    /// Relative car-end displacement, lateral and vertical, m.
    pub dy: f64,
    /// Vertical relative displacement, m.
    pub dz: f64,
    /// Rate of dy, m/s.
    pub vy: f64,
    /// Rate of dz, m/s.
    pub vz: f64,
    /// Extra outer-minus-inner pressure per area unit, per side, Pa.
    pub p: [[f64; MAX_POINTS]; 2],
}

/// Which integrator advances the modal equations.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
enum Integrator {
    /// Dormand–Prince on the whole state (`dynamics::dopri::Dopri5`'s algorithm, to the bit);
    /// `held` are the forcing constants it was run with.
    Rk45 { dopri: Box<Rk45>, held: Vec<f64> },
    /// Exact discrete solution; a few cached transition matrices per step length.
    Exact { cache: Vec<ExactLanes> },
}

/// Largest rk45 step, s (bounds how far ahead the synthetic load is generated).
const RK45_H_MAX: f64 = 0.02;
/// Most internal steps (load samples or rk45 steps) one communication step may take.
const MAX_INTERNAL_STEPS: f64 = 1e7;

/// The initialised model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Model {
    /// Immutable after initialisation: shared between FMU-state snapshots.
    data: Arc<ModalData>,
    osc: Vec<Oscillator>,
    /// Γ_i = Σ_k φ_i(k)·m_k·s_k/b, kg.
    gamma: Vec<f64>,
    /// (Γ_i/M_i, 2ζ_iω_i, ω_i²) per mode, formed once (the products the step formed per call, in
    /// the same order: (2·ζ)·ω and ω·ω).
    base: Vec<[f64; 3]>,
    proj: Arc<Projection>,
    synthetic: Option<SyntheticLoad>,
    file: Option<SampledLoad>,
    integrator: Integrator,
    /// State per side: y_1…y_n, ẏ_1…ẏ_n.
    x: Vec<f64>,
    t: f64,
    steps: u64,
}

fn fail(message: String) -> UnitError {
    UnitError::new(message)
}

impl Parameters {
    /// The parameter defaults of the variable table (the glue applies the same start values).
    pub fn table_defaults() -> Self {
        Self {
            modal_data: String::new(),
            modal_normal: "+Z".into(),
            modal_points: String::new(),
            n_modes: 6,
            load_source: "synthetic".into(),
            pressure_file: String::new(),
            probe_frames: String::new(),
            probe_coordinates: String::new(),
            position: 1,
            seed: 1,
            integrator: "rk45".into(),
            rtol: 1e-6,
            atol: 1e-9,
            rho_air: 1.225,
            surface_width: 0.24,
            surface_height: 3.5,
            surface_density: 21.6,
            load_dt: 5e-5,
            pressure_repeat: false,
            synthetic_scale: 1.0,
            stiffness_y: 5e4,
            stiffness_z: 5e4,
            damping_y: 500.0,
            damping_z: 500.0,
            mp_point: DEFAULT_MP_POINTS,
        }
    }

    fn positive(&self) -> [(&'static str, f64); 7] {
        [
            ("rtol", self.rtol),
            ("atol", self.atol),
            ("rho_air", self.rho_air),
            ("surface_width", self.surface_width),
            ("surface_height", self.surface_height),
            ("surface_density", self.surface_density),
            ("load_dt", self.load_dt),
        ]
    }
}

fn resolve(path: &str, env: &Environment) -> PathBuf {
    let p = PathBuf::from(path);
    match (&env.resource_dir, p.is_relative()) {
        (Some(dir), true) if !p.exists() => dir.join(p),
        _ => p,
    }
}

/// Modal data: the given folder, or the bundled default (from the FMU's resources, else built in).
fn load_modal_data(p: &Parameters, env: &Environment, log: &dyn Log) -> UnitResult<ModalData> {
    if !p.modal_data.is_empty() {
        let map = match p.modal_points.as_str() {
            "" => None,
            f => {
                let path = resolve(f, env);
                let name = path.display().to_string();
                let text = std::fs::read_to_string(&path)
                    .map_err(|e| fail(format!("cannot read modal_points '{name}': {e}")))?;
                Some((crate::uff::points::read_map(&text, &name).map_err(fail)?, name))
            }
        };
        let options = crate::uff::Options {
            normal: crate::uff::points::Normal::parse(&p.modal_normal).map_err(fail)?,
            surface: Surface {
                width: p.surface_width,
                height: p.surface_height,
            },
            map,
        };
        let (data, notes) = crate::modal::read(&resolve(&p.modal_data, env), &options).map_err(fail)?;
        for note in notes {
            match note {
                crate::uff::Note::Info(m) => log.info(&m),
                crate::uff::Note::Warning(m) => log.warning(&m),
            }
        }
        return Ok(data);
    }
    match &env.resource_dir {
        Some(dir) => ModalData::from_folder(&dir.join("modal")).map_err(fail),
        None => {
            log.info("no resource location given: using the built-in copy of the default modal data");
            ModalData::parse(
                include_str!("../resources/modal/modes.csv"),
                "built-in modes.csv",
                include_str!("../resources/modal/shapes.csv"),
                "built-in shapes.csv",
            )
            .map_err(fail)
        }
    }
}

impl Model {
    /// Validate the parameters, read the data and build the model at `env.start_time`.
    pub fn new(p: &Parameters, env: &Environment, log: &dyn Log) -> UnitResult<Self> {
        for (name, v) in p.positive() {
            if !(v > 0.0 && v.is_finite()) {
                return Err(fail(format!("parameter {name} must be > 0, got {v}")));
            }
        }
        for (name, v) in [
            ("synthetic_scale", p.synthetic_scale),
            ("stiffness_y", p.stiffness_y),
            ("stiffness_z", p.stiffness_z),
            ("damping_y", p.damping_y),
            ("damping_z", p.damping_z),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(fail(format!("parameter {name} must be ≥ 0, got {v}")));
            }
        }
        if p.rtol > 0.1 {
            return Err(fail(format!(
                "parameter rtol = {} is too loose (at most 0.1)",
                p.rtol
            )));
        }
        if !(1..=15).contains(&p.position) {
            return Err(fail(format!(
                "parameter position must lie in 1 … 15 (gangway index of a train of at most 16 cars), got {}",
                p.position
            )));
        }
        let (mut synthetic, mut from_file) = (false, false);
        for token in p.load_source.split(['+', ',']).map(str::trim) {
            match token {
                "synthetic" => synthetic = true,
                "file" => from_file = true,
                "inputs" => {}
                other => {
                    return Err(fail(format!(
                        "parameter load_source: unknown source '{other}' in '{}' (use synthetic, file, inputs, joined by '+')",
                        p.load_source
                    )))
                }
            }
        }
        let surface = Surface {
            width: p.surface_width,
            height: p.surface_height,
        };
        let mut data = load_modal_data(p, env, log)?;
        let available = data.modes.len();
        if p.n_modes < 1 || p.n_modes as usize > available.min(MAX_MODES) {
            return Err(fail(format!(
                "parameter n_modes = {} but the modal data has {available} modes (allowed 1 … {})",
                p.n_modes,
                available.min(MAX_MODES)
            )));
        }
        if data.points.len() > MAX_POINTS {
            return Err(fail(format!(
                "the modal data has {} test points; the interface exposes at most {MAX_POINTS}",
                data.points.len()
            )));
        }
        for (k, pt) in data.points.iter().enumerate() {
            if !surface.contains(pt.s, pt.h) {
                return Err(fail(format!(
                    "test point {} at s = {} m, h = {} m lies outside the surface 0…{} m × 0…{} m",
                    k + 1,
                    pt.s,
                    pt.h,
                    surface.width,
                    surface.height
                )));
            }
        }
        for (j, &k) in p.mp_point.iter().enumerate() {
            if k < 1 || k as usize > data.points.len() {
                return Err(fail(format!(
                    "parameter mp[{}].point = {k} but the modal data has test points 1 … {}",
                    j + 1,
                    data.points.len()
                )));
            }
        }
        let n = p.n_modes as usize;
        data.modes.truncate(n);
        for pt in &mut data.points {
            pt.phi.truncate(n);
        }
        for (i, m) in data.modes.iter().enumerate() {
            if m.damping_ratio >= 1.0 {
                log.warning(&format!(
                    "mode {} has damping ratio {} ≥ 1 (overdamped)",
                    i + 1,
                    m.damping_ratio
                ));
            }
        }
        if data.points.len() < MAX_POINTS {
            log.info(&format!(
                "modal data has {} test points: outputs and inputs for points {} … {MAX_POINTS} are unused",
                data.points.len(),
                data.points.len() + 1
            ));
        }
        let osc: Vec<Oscillator> = data
            .modes
            .iter()
            .map(|m| Oscillator {
                omega: m.omega(),
                zeta: m.damping_ratio,
            })
            .collect();
        let gamma = (0..n)
            .map(|i| {
                data.points
                    .iter()
                    .map(|pt| pt.phi[i] * p.surface_density * pt.area * pt.s / p.surface_width)
                    .sum()
            })
            .collect();
        let proj = Projection::new(&data, n, p.surface_width);
        let synthetic = if synthetic {
            if SYNTHETIC_BAND.1 >= 0.5 / p.load_dt {
                return Err(fail(format!(
                    "parameter load_dt = {} s is too coarse for the synthetic load's {} Hz band (need < {} s)",
                    p.load_dt,
                    SYNTHETIC_BAND.1,
                    0.5 / SYNTHETIC_BAND.1
                )));
            }
            log.info("load source 'synthetic': an ASSUMED band-limited pressure model, not CFD data");
            let spec = SyntheticSpec {
                dt: p.load_dt,
                seed: p.seed as u32 as u64,
                position: p.position as u32,
                scale: p.synthetic_scale,
                t0: env.start_time,
            };
            let mut s = SyntheticLoad::new(spec, &data, &proj, surface).map_err(fail)?;
            // Samples for the start time, so the outputs read before the first step include the load.
            s.ensure(env.start_time);
            Some(s)
        } else {
            None
        };
        let file = if from_file {
            if p.pressure_file.is_empty() {
                return Err(fail(
                    "load_source contains 'file' but parameter pressure_file is empty".into(),
                ));
            }
            let path = resolve(&p.pressure_file, env);
            let given = |f: &str| (!f.is_empty()).then(|| resolve(f, env));
            let (frames, coordinates) = (given(&p.probe_frames), given(&p.probe_coordinates));
            let loaded =
                crate::starccm::read_pressure(&path, frames.as_deref(), coordinates.as_deref(), surface)
                    .map_err(fail)?;
            let name = path.display().to_string();
            if loaded.layout != crate::starccm::Layout::OurCsv {
                log.info(&format!(
                    "{name}: read as {}: {} probes, {} samples",
                    loaded.layout,
                    loaded.record.names.len(),
                    loaded.record.times.len()
                ));
            }
            for w in &loaded.warnings {
                log.warning(w);
            }
            let record = loaded.record;
            let load = SampledLoad::from_record(&record, &data, &proj, surface, p.pressure_repeat, &name)
                .map_err(fail)?;
            if load.span().0 > env.start_time {
                return Err(fail(format!(
                    "{name}: the record starts at {} s, after the start time {} s",
                    load.span().0,
                    env.start_time
                )));
            }
            for side in Side::BOTH {
                if !record.side.contains(&side) {
                    log.warning(&format!(
                        "{name}: no points on the {} part: it gets no file load",
                        side.name()
                    ));
                }
            }
            Some(load)
        } else {
            None
        };
        let integrator = match p.integrator.as_str() {
            "rk45" => Integrator::Rk45 {
                dopri: Box::new(Rk45::new(
                    env.start_time,
                    vec![0.0; 4 * n],
                    Tolerances {
                        rtol: p.rtol,
                        atol: p.atol,
                        h_max: RK45_H_MAX,
                    },
                )),
                held: Vec::new(),
            },
            "exact" => Integrator::Exact { cache: Vec::new() },
            other => {
                return Err(fail(format!(
                    "parameter integrator must be 'rk45' or 'exact', got '{other}'"
                )));
            }
        };
        let base = osc
            .iter()
            .zip(&gamma)
            .zip(&data.modes)
            .map(|((o, g), m)| [g / m.modal_mass_kg, 2.0 * o.zeta * o.omega, o.omega * o.omega])
            .collect();
        Ok(Self {
            data: Arc::new(data),
            osc,
            gamma,
            base,
            proj: Arc::new(proj),
            synthetic,
            file,
            integrator,
            x: vec![0.0; 4 * n],
            t: env.start_time,
            steps: 0,
        })
    }

    /// Modes in use.
    pub fn n_modes(&self) -> usize {
        self.osc.len()
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The first input pressure on a test point the modal data does not have, if any is nonzero.
    pub fn unused_input(&self, u: &Inputs) -> Option<String> {
        let npts = self.data.points.len();
        Side::BOTH.iter().enumerate().find_map(|(si, side)| {
            u.p[si][npts..].iter().position(|&v| v != 0.0).map(|k| {
                format!(
                    "input {}.p[{}] = {} Pa, but the modal data has only {npts} test points",
                    side.name(),
                    npts + k + 1,
                    u.p[si][npts + k]
                )
            })
        })
    }

    /// The forcing constants held over a step: input pressures and base motion, per channel.
    fn held(&self, u: &Inputs) -> Held {
        let nc = self.n_modes() + 1;
        let mut held = Held {
            values: [0.0; 2 * (MAX_MODES + 1)],
            len: 2 * nc,
        };
        let npts = self.data.points.len();
        for ((si, side), out) in Side::BOTH
            .iter()
            .enumerate()
            .zip(held.values.chunks_exact_mut(nc))
        {
            // F_k = −S_k·p_k (outer-minus-inner pressure pushes inwards). With no pressure on this
            // side the projection only adds zeros to the channels' 0.0: skipped, same values.
            let p = &u.p[si][..npts];
            // Some p_k ≠ 0 (−0.0 is zero, NaN is not, as for `!=`), without a branch per value.
            if p.iter().fold(0, |bits, &pk| bits | (pk.to_bits() << 1)) != 0 {
                let mut f = [0.0; MAX_POINTS];
                for ((fk, pt), pk) in f.iter_mut().zip(&self.data.points).zip(p) {
                    *fk = -pt.area * pk;
                }
                self.proj.apply(&f[..npts], out);
            }
            // Base motion normal to this part: u_b = n_y·dy; (Γ_i/M_i)(2ζ_iω_i u̇_b + ω_i² u_b).
            let (ub, vb) = (side.normal_y() * u.dy, side.normal_y() * u.vy);
            for (o, &[g, two_zeta_omega, omega2]) in out.iter_mut().zip(&self.base) {
                *o += g * (two_zeta_omega * vb + omega2 * ub);
            }
        }
        held
    }

    fn dynamic_pressure(u: &Inputs, p: &Parameters) -> f64 {
        0.5 * p.rho_air * u.speed * u.speed
    }

    /// Advance from the current time to t_end with inputs held.
    pub fn step(&mut self, t_end: f64, u: &Inputs, p: &Parameters) -> UnitResult<()> {
        // The finest grid the step walks: load samples, or rk45's largest step.
        let finest = [
            self.synthetic.as_ref().map(|_| p.load_dt),
            self.file.as_ref().and_then(SampledLoad::sample_interval),
        ]
        .into_iter()
        .flatten()
        .fold(RK45_H_MAX, f64::min);
        let internal = (t_end - self.t) / finest;
        if internal > MAX_INTERNAL_STEPS {
            return Err(fail(format!(
                "a communication step of {} s needs {internal:.3e} internal steps of {finest} s (at most \
                 {MAX_INTERNAL_STEPS:e}): use shorter communication steps",
                t_end - self.t
            )));
        }
        if let Some(f) = &self.file {
            let (_, last) = f.span();
            if !f.repeats() && t_end > last + 1e-9 * last.abs().max(1.0) {
                return Err(fail(format!(
                    "the pressure file ends at {last} s; a step to {t_end} s needs more (set pressure_repeat = true to repeat it)"
                )));
            }
        }
        let held = self.held(u);
        let q_dyn = Self::dynamic_pressure(u, p);
        if let Some(s) = &mut self.synthetic {
            // rk45's last step may end up to RK45_H_MAX past t_end; the exact walk ends at t_end.
            let ahead = match self.integrator {
                Integrator::Rk45 { .. } => RK45_H_MAX,
                Integrator::Exact { .. } => 0.0,
            };
            s.trim(self.t);
            s.ensure(t_end + ahead + 2.0 * p.load_dt);
        }
        let forcing = Forcing {
            osc: &self.osc,
            held: &held,
            q_dyn,
            synthetic: self.synthetic.as_ref(),
            file: self.file.as_ref(),
        };
        match &mut self.integrator {
            Integrator::Rk45 { dopri, held: used } => {
                let forcing = ModalRhs::new(forcing);
                let continues = used[..] == held[..] && dopri.covers(self.t) && dopri.stats().accepted > 0;
                if !continues {
                    dopri.restart(self.t, &self.x);
                    used.clear();
                    used.extend_from_slice(&held);
                }
                if dopri.t() < t_end {
                    dopri
                        .advance_past(&forcing, t_end)
                        .map_err(|e| fail(e.to_string()))?;
                }
                dopri.interpolate(t_end, &mut self.x);
                self.steps = dopri.stats().accepted;
            }
            Integrator::Exact { cache } => {
                self.steps += crate::exact::advance(cache, &forcing, &mut self.x, self.t, t_end);
            }
        }
        if let Some(k) = self.x.iter().position(|v| !v.is_finite()) {
            let n = self.n_modes();
            let (side, i) = (k / (2 * n), k % (2 * n));
            let (what, mode) = if i < n { ("y", i + 1) } else { ("dy/dt", i - n + 1) };
            return Err(fail(format!(
                "the modal state became non-finite in the step to t = {t_end} s: {} part, mode {mode}, {what} = {}; \
                 the loads or inputs are beyond the model's range",
                ["left", "right"][side.min(1)],
                self.x[k]
            )));
        }
        self.t = t_end;
        Ok(())
    }

    /// Number of test points per side.
    pub fn n_points(&self) -> usize {
        self.data.points.len()
    }

    /// Modal coordinate y_i (i from 0) of a side (0 left, 1 right), m; 0 beyond n_modes.
    pub fn q(&self, side: usize, i: usize) -> f64 {
        let n = self.n_modes();
        if i < n {
            self.x[2 * n * side + i]
        } else {
            0.0
        }
    }

    /// Eq. 23 at test point k (from 0) of a side: (w, ẇ) = Σ_i φ_i(k)·(y_i, ẏ_i); 0 beyond the data.
    pub fn response(&self, side: usize, k: usize) -> (f64, f64) {
        let n = self.n_modes();
        let Some(pt) = self.data.points.get(k) else {
            return (0.0, 0.0);
        };
        let x = &self.x[2 * n * side..2 * n * (side + 1)];
        let (y, yd) = x.split_at(n);
        let w = pt.phi.iter().zip(y).map(|(a, b)| a * b).sum();
        let v = pt.phi.iter().zip(yd).map(|(a, b)| a * b).sum();
        (w, v)
    }

    /// Integrator steps so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The rk45 integrator's work counters (None for the exact integrator).
    pub fn rk45_stats(&self) -> Option<dynamics::dopri::Stats> {
        match &self.integrator {
            Integrator::Rk45 { dopri, .. } => Some(dopri.stats()),
            Integrator::Exact { .. } => None,
        }
    }

    /// (Fy, Fz): the force the windshield exerts on car j+1's front end at the current time, N.
    pub fn forces(&self, u: &Inputs, p: &Parameters) -> (f64, f64) {
        let n = self.n_modes();
        let nc = n + 1;
        let held = self.held(u);
        let forcing = Forcing {
            osc: &self.osc,
            held: &held,
            q_dyn: Self::dynamic_pressure(u, p),
            synthetic: self.synthetic.as_ref(),
            file: self.file.as_ref(),
        };
        let mut loads = [0.0; 2 * (MAX_MODES + 1)];
        let loads = &mut loads[..2 * nc];
        forcing.loads(self.t, loads);
        let mut fy = 0.0;
        for (si, side) in Side::BOTH.iter().enumerate() {
            let x = &self.x[2 * n * si..2 * n * (si + 1)];
            let (y, yd) = x.split_at(n);
            // Lever share of (aerodynamic force − inertia) on car j+1's wall; Γ_i = Σ_k φ_i m_k s_k/b.
            let inertia: f64 = self
                .base
                .iter()
                .enumerate()
                .map(|(i, &[_, two_zeta_omega, omega2])| {
                    let ydd = loads[si * nc + i] - two_zeta_omega * yd[i] - omega2 * y[i];
                    self.gamma[i] * ydd
                })
                .sum();
            fy += side.normal_y() * (loads[si * nc + n] - inertia);
        }
        (
            fy - p.stiffness_y * u.dy - p.damping_y * u.vy,
            Self::force_z(u, p),
        )
    }

    /// Fz of [`Model::forces`]: the bellows alone (the rubber's modes act laterally), N.
    pub fn force_z(u: &Inputs, p: &Parameters) -> f64 {
        -p.stiffness_z * u.dz - p.damping_z * u.vz
    }
}
