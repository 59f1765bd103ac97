//! The train at run time: per car M·ü + C·u̇ + K·u = F(t) on the 15 free DOFs (body, bogies), the
//! wheelsets prescribed by the rail (displacement compatibility: bridge track motion + irregularity),
//! Newmark-β (average acceleration) inside each communication step, wheel–rail forces from the
//! wheelsets' force and moment balance, aerodynamic loads (steady + buffeting, seed eq. 6) and the
//! running maxima of the safety indices (seed eqs. 7–10).

use std::path::PathBuf;
use std::sync::Arc;

use dynamics::irregularity::{GermanSpectrum, Profile, ProfileSpec};
use dynamics::newmark::Newmark;
use dynamics::wind::WindField;
use fmi2_export::{Environment, Log, UnitError, UnitResult};
use serde::{Deserialize, Serialize};

pub use crate::aero::car_wind;
use crate::car::{diagonal_mul, fw_mul, wf_mul, ww_mul, CarMatrices, Mff, Vf, Vw, NF};
use crate::data::{VehicleData, BUNDLED, BUNDLED_NAME};
use crate::hertz::{HertzCar, M27, V27};
use crate::variables::{MAX_CARS, MAX_GANGWAYS, MAX_WHEELSETS};
use at_time::AtTime;

mod at_time;
mod contact;
mod outputs;
mod parameters;

pub use outputs::{Outputs, Safety, WheelForces};
pub use parameters::*;

/// Aerodynamics of one car.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CarWind {
    /// Steady side force, lift, moment on the body (N, N, N·m).
    pub steady: [f64; 3],
    /// Steady resistance, N (reported, not applied).
    pub resistance: f64,
    /// Coefficient of u in the buffeting (ρ A U C_S, ρ A U C_L, ρ A U H C_M), N·s/m.
    pub u_coef: [f64; 3],
    /// Coefficient of w (½ρA V_R² C'/U …), N·s/m.
    pub w_coef: [f64; 3],
}

/// One car's fixed data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Car {
    /// Index into the car-type matrices.
    pub kind: usize,
    /// Its letter.
    pub letter: char,
    /// Length, m.
    pub length: f64,
    /// x of the car centre at t = 0, m.
    pub centre0: f64,
    /// Aerodynamics.
    pub wind: CarWind,
}

/// What does not change after initialisation (shared between FMU-state snapshots).
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct Core {
    /// The data file as read.
    pub data: VehicleData,
    /// Matrices per car type.
    pub kinds: Vec<CarMatrices>,
    /// The cars, head first.
    pub cars: Vec<Car>,
    /// Irregularity, if any.
    pub profile: Option<Profile>,
    /// Fluctuating wind, if buffeting.
    pub field: Option<WindField>,
    /// Contact matrices per car type under `contact = "hertz"`.
    pub hertz: Option<Vec<HertzCar>>,
    /// Mean wind speed U, m/s.
    pub wind_speed: f64,
    /// Speed V, m/s.
    pub speed: f64,
    /// Track accelerations from the inputs (`track_acceleration = input`), else differenced.
    pub track_acc_input: bool,
    /// Irregularity and aerodynamic loads of the last times evaluated.
    #[serde(skip)]
    at_time: at_time::TimeMemo,
}

/// Newmark state of one car's free DOFs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct CarState {
    u: Vf,
    v: Vf,
    a: Vf,
}

/// The initialised model.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct Model {
    core: Arc<Core>,
    state: Vec<CarState>,
    /// Time, s.
    pub time: f64,
    /// Inverse effective stiffness per internal step length (bits of h) and car type.
    cache: Vec<(u64, Arc<Vec<Mff>>)>,
    /// Track velocity along the wheelset at the previous communication point and that point's step.
    prev_track_v: Vec<[f64; 3]>,
    prev_h: f64,
    /// Wheel loads currently ≤ 0 (warned once per episode).
    unloaded: Vec<[bool; 2]>,
    /// Internal steps taken.
    pub steps: u64,
    /// Warnings since the last call of `take_events`.
    events: Vec<String>,
    outputs: Outputs,
    /// Full 27-DOF (u, v, a) per car under `contact = "hertz"`.
    full: Vec<[V27; 3]>,
    /// Inverse effective 27 × 27 matrices per step length and car type (hertz).
    hcache: Vec<(u64, Arc<Vec<M27>>)>,
}

fmi2_export::clone_by_fields!(Model {
    core,
    state,
    time,
    cache,
    prev_track_v,
    prev_h,
    unloaded,
    steps,
    events,
    outputs,
    full,
    hcache
});

fn fail(message: String) -> UnitError {
    UnitError::new(message)
}

fn non_finite(t: f64, car: usize, kind: &str, dof: usize, value: f64) -> UnitError {
    fail(format!(
        "vehicle: non-finite state at t = {t} s: car {}, {kind} of DOF {} = {value}; the integration \
         diverged (inputs beyond the model's range, or dt_max too coarse)",
        car + 1,
        dof + 1
    ))
}

/// Nonzero if a value is NaN or infinite (its exponent field all ones, so that exponent + 1 carries
/// into the sign bit); an OR over the values, without branches.
fn non_finite_bit(values: &[f64]) -> u64 {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    values
        .iter()
        .fold(0, |m, v| m | ((v.to_bits() & EXPONENT) + (1 << 52)))
        & (1 << 63)
}

/// Material rates of the track under each wheelset (vy, vz, wx): the bridge's velocity at the load point.
fn material_rates(inputs: &Inputs) -> Vec<[f64; 3]> {
    inputs.track.iter().map(|t| [t[3], t[4], t[5]]).collect()
}

fn resolve(path: &str, env: &Environment) -> PathBuf {
    let p = PathBuf::from(path);
    match (&env.resource_dir, p.is_relative()) {
        (Some(dir), true) if !p.exists() => dir.join(p),
        _ => p,
    }
}

/// Read the vehicle data: the given file, or the bundled one (FMU resources, else compiled in).
pub fn load_data(p: &Parameters, env: &Environment, log: &dyn Log) -> UnitResult<VehicleData> {
    if !p.vehicle_data.is_empty() {
        let path = resolve(&p.vehicle_data, env);
        let text = std::fs::read_to_string(&path)
            .map_err(|e| fail(format!("vehicle_data: cannot read {}: {e}", path.display())))?;
        return VehicleData::parse(&text, &path.display().to_string()).map_err(fail);
    }
    if let Some(dir) = &env.resource_dir {
        let path = dir.join(BUNDLED_NAME);
        if let Ok(text) = std::fs::read_to_string(&path) {
            return VehicleData::parse(&text, &path.display().to_string()).map_err(fail);
        }
    }
    log.info("vehicle: using the built-in copy of the bundled CRH2 data");
    VehicleData::parse(BUNDLED, "(built-in crh2.toml)").map_err(fail)
}

impl Model {
    /// Validate the parameters, read the data and build the model at `env.start_time`.
    pub fn new(p: &Parameters, inputs: &Inputs, env: &Environment, log: &dyn Log) -> UnitResult<Self> {
        if !(1..=MAX_CARS as i32).contains(&p.n_cars) {
            return Err(fail(format!("n_cars must be 1 … {MAX_CARS}, got {}", p.n_cars)));
        }
        let n = p.n_cars as usize;
        for (name, v) in [("speed", p.speed), ("x0", p.x0), ("wind_speed", p.wind_speed)] {
            if !v.is_finite() {
                return Err(fail(format!("{name} must be a finite number, got {v}")));
            }
        }
        if !(0.0..=MAX_SPEED).contains(&p.speed) {
            return Err(fail(format!(
                "speed must be 0 … {MAX_SPEED} m/s, got {:?}",
                p.speed
            )));
        }
        if !(0.0..=MAX_WIND).contains(&p.wind_speed) {
            return Err(fail(format!(
                "wind_speed must be 0 … {MAX_WIND} m/s (0 = no wind), got {:?}",
                p.wind_speed
            )));
        }
        if p.x0.abs() > MAX_X0 {
            return Err(fail(format!("x0 must lie within ±{MAX_X0} m, got {:?}", p.x0)));
        }
        if !(p.dt_max > 0.0 && p.dt_max.is_finite()) {
            return Err(fail(format!(
                "dt_max must be a finite number > 0 s, got {}",
                p.dt_max
            )));
        }
        if p.contact != "displacement" && p.contact != "hertz" {
            return Err(fail(format!(
                "contact must be 'displacement' (displacement compatibility) or 'hertz', got '{}'",
                p.contact
            )));
        }
        if p.track_acceleration != "input" && p.track_acceleration != "difference" {
            return Err(fail(format!(
                "track_acceleration must be 'input' (the bridge's wheelset[k].track.ay/az/ax) or 'difference' \
                 (backward difference of the track rates), got '{}'",
                p.track_acceleration
            )));
        }
        let data = load_data(p, env, log)?;
        let letters: Vec<char> = p.formation.chars().collect();
        if letters.len() != n {
            return Err(fail(format!(
                "formation '{}' has {} letters but n_cars = {n}: give one car-type letter per car",
                p.formation,
                letters.len()
            )));
        }
        let defined: Vec<String> = data.car.keys().cloned().collect();
        let mut kinds = Vec::new();
        let mut kind_letters = Vec::new();
        for (name, ct) in &data.car {
            kinds.push(
                CarMatrices::assemble(ct, &data.general)
                    .map_err(|e| fail(format!("car type {name}: {e}")))?,
            );
            kind_letters.push(name.clone());
        }
        let g = &data.general;
        let mut cars = Vec::with_capacity(n);
        let mut centre = p.x0;
        for (i, &ch) in letters.iter().enumerate() {
            let Some(kind) = kind_letters.iter().position(|l| l.starts_with(ch)) else {
                return Err(fail(format!(
                    "formation '{}': letter '{ch}' at position {} is not a car type of vehicle_data (defined: {})",
                    p.formation,
                    i + 1,
                    defined.join(", ")
                )));
            };
            let length = if i == 0 || i + 1 == n {
                g.head_tail_length
            } else {
                g.intermediate_length
            };
            if i == 0 {
                centre = p.x0 - kinds[kind].wheelset_x[0];
            } else {
                centre -= 0.5 * (cars.last().map_or(length, |c: &Car| c.length) + length);
            }
            let set = if p.wind_barrier {
                &data.aerodynamics.barrier
            } else {
                &data.aerodynamics.open
            };
            let coef = if i == 0 {
                &set.head
            } else if i + 1 == n {
                &set.tail
            } else {
                &set.middle
            };
            cars.push(Car {
                kind,
                letter: ch,
                length,
                centre0: centre,
                wind: car_wind(&data, coef, length, p.wind_speed, p.speed),
            });
        }
        let spectrum = match p.irregularity.as_str() {
            "german_low" => Some(GermanSpectrum::low()),
            "german_high" => Some(GermanSpectrum::high()),
            "none" => None,
            other => {
                return Err(fail(format!(
                    "irregularity must be 'german_low', 'german_high' or 'none', got '{other}'"
                )))
            }
        };
        let profile = match spectrum {
            Some(mut s) => {
                s.b = g.contact_half_distance;
                let mut spec = ProfileSpec::with_defaults(s, p.irregularity_seed as u32 as u64);
                spec.lambda_min = p.lambda_min;
                spec.lambda_max = p.lambda_max;
                Some(Profile::generate(&spec).map_err(fail)?)
            }
            None => None,
        };
        let t0 = env.start_time;
        let field = if p.wind_speed > 0.0 && p.buffeting {
            let t_end = match env.stop_time {
                Some(t) => t,
                None => {
                    log.info("vehicle: no stop time given; wind field generated for 60 s of travel");
                    t0 + 60.0
                }
            };
            let spec = p
                .wind
                .spec(p.wind_speed, p.wind_seed)
                .map_err(|e| fail(format!("vehicle: {e}")))?;
            let last = cars.last().map_or(p.x0, |c| c.centre0);
            let x_from = (last + p.speed * t0 - 20.0).max(spec.x_start);
            let x_to = (p.x0 + p.speed * t_end + 20.0).max(x_from);
            Some(WindField::generate(&spec, x_from, x_to).map_err(|e| fail(format!("vehicle: {e}")))?)
        } else {
            None
        };
        let state = cars
            .iter()
            .map(|c| CarState {
                u: kinds[c.kind].u_static,
                v: Vf::zeros(),
                a: Vf::zeros(),
            })
            .collect();
        let hertz = if p.contact == "hertz" {
            let mut h = Vec::with_capacity(kinds.len());
            for km in &kinds {
                h.push(HertzCar::new(km, &data.general, &data.contact, p.speed).map_err(fail)?);
            }
            Some(h)
        } else {
            None
        };
        let core = Core {
            data,
            kinds,
            cars,
            profile,
            field,
            hertz,
            wind_speed: p.wind_speed,
            speed: p.speed,
            track_acc_input: p.track_acceleration == "input",
            at_time: at_time::TimeMemo::default(),
        };
        let mut m = Self {
            core: Arc::new(core),
            state,
            time: t0,
            cache: Vec::new(),
            prev_track_v: vec![[0.0; 3]; MAX_WHEELSETS],
            prev_h: 0.0,
            unloaded: vec![[false; 2]; MAX_WHEELSETS],
            steps: 0,
            events: Vec::new(),
            outputs: Outputs::default(),
            full: Vec::new(),
            hcache: Vec::new(),
        };
        // The start on the track as the inputs give it at initialisation (FMI: inputs set in
        // initialisation mode hold at the start time), in quasi-static equilibrium.
        m.check_inputs(inputs)?;
        m.prev_track_v = material_rates(inputs);
        m.init_static(inputs)?;
        m.init_accelerations(inputs);
        if m.core.hertz.is_some() {
            m.init_hertz(inputs)?;
        }
        let acc = m.track_acceleration(inputs, &m.prev_track_v);
        m.evaluate(inputs, 0.0, &acc, true);
        Ok(m)
    }

    /// The fixed data.
    pub fn core(&self) -> &Core {
        &self.core
    }

    /// Outputs at the current time.
    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    /// Warnings collected since the last call.
    pub fn take_events(&mut self) -> Vec<String> {
        std::mem::take(&mut self.events)
    }

    /// The first NaN or infinite displacement, velocity or acceleration, as an error naming the car
    /// and the degree of freedom.
    pub fn check_state(&self) -> UnitResult<()> {
        let reduced = self.state.iter().fold(0, |m, s| {
            m | non_finite_bit(s.u.as_slice())
                | non_finite_bit(s.v.as_slice())
                | non_finite_bit(s.a.as_slice())
        });
        let full = self
            .full
            .iter()
            .flatten()
            .fold(0, |m, x| m | non_finite_bit(x.as_slice()));
        if reduced | full == 0 {
            return Ok(());
        }
        let kinds = ["displacement", "velocity", "acceleration"];
        let reduced = self
            .state
            .iter()
            .map(|s| [s.u.as_slice(), s.v.as_slice(), s.a.as_slice()]);
        let full = self.full.iter().map(|f| f.each_ref().map(|x| x.as_slice()));
        for (i, xs) in reduced.enumerate().chain(full.enumerate()) {
            for (kind, x) in kinds.iter().zip(xs) {
                if let Some(d) = x.iter().position(|v| !v.is_finite()) {
                    return Err(non_finite(self.time, i, kind, d, x[d]));
                }
            }
        }
        Ok(())
    }

    /// Body displacement of car `i` relative to static equilibrium (y, z, φ, θ, ψ).
    pub fn body_displacement(&self, i: usize) -> Option<[f64; 5]> {
        let s = self.state.get(i)?;
        let us = self.core.kinds[self.core.cars[i].kind].u_static;
        Some([
            s.u[0] - us[0],
            s.u[1] - us[1],
            s.u[2] - us[2],
            s.u[3] - us[3],
            s.u[4] - us[4],
        ])
    }

    /// Free-DOF displacement of car `i` relative to static equilibrium.
    pub fn free_displacement(&self, i: usize) -> Option<Vf> {
        let s = self.state.get(i)?;
        Some(s.u - self.core.kinds[self.core.cars[i].kind].u_static)
    }

    /// Set the free-DOF displacement of car `i` relative to static equilibrium (tests: free decay).
    pub fn set_free_displacement(&mut self, i: usize, d: Vf) {
        if let Some(s) = self.state.get_mut(i) {
            s.u = self.core.kinds[self.core.cars[i].kind].u_static + d;
        }
    }

    fn check_inputs(&self, inputs: &Inputs) -> UnitResult<()> {
        let track = inputs.track.iter().fold(0, |m, row| m | non_finite_bit(row));
        let gangway = inputs.gangway.iter().fold(0, |m, row| m | non_finite_bit(row));
        if track | gangway == 0 {
            return Ok(());
        }
        for (k, row) in inputs.track.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                if !v.is_finite() {
                    let name = ["dy", "dz", "rx", "vy", "vz", "wx", "sy", "sz", "ay", "az", "ax"][c];
                    return Err(fail(format!(
                        "input wheelset[{}].track.{name} is {v}: track inputs must be finite",
                        k + 1
                    )));
                }
            }
        }
        for (j, row) in inputs.gangway.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                if !v.is_finite() {
                    return Err(fail(format!(
                        "input gangway[{}].{} is {v}: gangway forces must be finite",
                        j + 1,
                        ["Fy", "Fz"][c]
                    )));
                }
            }
        }
        Ok(())
    }

    /// Prescribed wheelset motion of car `i` at time t (= self.time + tau, `at` = [`Model::at_time`]
    /// of t): q_w, q̇_w, q̈_w.
    fn wheelsets(
        &self,
        i: usize,
        inputs: &Inputs,
        tau: f64,
        track_acc: &[[f64; 3]],
        at: &AtTime,
    ) -> (Vw, Vw, Vw) {
        let v = self.core.speed;
        let (mut q, mut qd, mut qdd) = (Vw::zeros(), Vw::zeros(), Vw::zeros());
        for j in 0..4 {
            let k = 4 * i + j;
            let tr = &inputs.track[k];
            let rate = [tr[3] + v * tr[6], tr[4] + v * tr[7], tr[5]];
            let acc = track_acc.get(k).copied().unwrap_or([0.0; 3]);
            for c in 0..3 {
                // Bridge track motion, extrapolated over the step with its rate along the wheelset.
                q[3 * j + c] = tr[c] + rate[c] * tau;
                qd[3 * j + c] = rate[c];
                qdd[3 * j + c] = acc[c];
            }
            if let Some(s) = at.irregularity.get(k) {
                // Wheelset y ← alignment y_a, z ← vertical profile z_v, φ ← cross-level angle θ_c.
                for (c, comp) in [(0, 1), (1, 0), (2, 2)] {
                    q[3 * j + c] += s.r[comp];
                    qd[3 * j + c] += v * s.d1[comp];
                    qdd[3 * j + c] += v * v * s.d2[comp];
                }
            }
        }
        (q, qd, qdd)
    }

    /// External forces on the free DOFs of car `i` at time t (gravity, wind from `at` =
    /// [`Model::at_time`] of t, gangways).
    fn external(&self, i: usize, inputs: &Inputs, at: &AtTime) -> Vf {
        let core = &self.core;
        let car = &core.cars[i];
        let km = &core.kinds[car.kind];
        let mut f = km.f_gravity;
        let aero = at.aero.get(i).copied().unwrap_or(car.wind.steady);
        f[0] += aero[0];
        f[1] += aero[1];
        f[2] += aero[2];
        // Gangway j (0-based) joins car j's rear end and car j+1's front end; F acts on the front end.
        let hg = core.data.general.gangway_height;
        let half = 0.5 * car.length;
        let mut apply = |fy: f64, fz: f64, rx: f64| {
            // Generalised forces gᵀF at r = (rx, 0, hg): y, z, φ (−r_z F_y), θ (−r_x F_z), ψ (r_x F_y).
            f[0] += fy;
            f[1] += fz;
            f[2] -= hg * fy;
            f[3] -= rx * fz;
            f[4] += rx * fy;
        };
        if i > 0 {
            let g = inputs.gangway[i - 1];
            apply(g[0], g[1], half);
        }
        if i + 1 < core.cars.len() {
            let g = inputs.gangway[i];
            apply(-g[0], -g[1], -half);
        }
        f
    }

    fn inverse_effective(&mut self, nm: &Newmark) -> UnitResult<Arc<Vec<Mff>>> {
        let key = nm.h.to_bits();
        if let Some((_, m)) = self.cache.iter().find(|(k, _)| *k == key) {
            return Ok(m.clone());
        }
        let mut inv = Vec::with_capacity(self.core.kinds.len());
        for km in &self.core.kinds {
            // K̂ = K + a0 M + a1 C (Bathe Table 9.3).
            let k_hat = km.k_ff + km.m_ff * nm.a0 + km.c_ff * nm.a1;
            let chol = k_hat
                .cholesky()
                .ok_or_else(|| fail("vehicle: effective stiffness not positive definite".into()))?;
            inv.push(chol.inverse());
        }
        let arc = Arc::new(inv);
        if self.cache.len() > 4 {
            self.cache.remove(0);
        }
        self.cache.push((key, arc.clone()));
        Ok(arc)
    }

    /// Start in the quasi-static equilibrium K_ff u = F_ext − K_fw q_w on the initial rail geometry
    /// and steady wind (no start-up jolt from the irregularity or the steady wind).
    fn init_static(&mut self, inputs: &Inputs) -> UnitResult<()> {
        let acc = vec![[0.0; 3]; MAX_WHEELSETS];
        let at = self.at_time(self.time);
        for i in 0..self.core.cars.len() {
            let (q, _, _) = self.wheelsets(i, inputs, 0.0, &acc, &at);
            let f = self.external(i, inputs, &at);
            let km = &self.core.kinds[self.core.cars[i].kind];
            let u = km
                .static_solve(&(f - km.k_fw * q))
                .ok_or_else(|| fail("vehicle: the car's stiffness matrix is singular".into()))?;
            self.state[i].u = u;
        }
        Ok(())
    }

    /// Consistent initial accelerations M a = F − C v − K u (at rest on the track as set).
    fn init_accelerations(&mut self, inputs: &Inputs) {
        let acc = vec![[0.0; 3]; MAX_WHEELSETS];
        let at = self.at_time(self.time);
        for i in 0..self.core.cars.len() {
            let (q, qd, _) = self.wheelsets(i, inputs, 0.0, &acc, &at);
            let f = self.external(i, inputs, &at);
            let km = &self.core.kinds[self.core.cars[i].kind];
            let s = &self.state[i];
            let r = f - km.k_fw * q - km.c_fw * qd - km.k_ff * s.u - km.c_ff * s.v;
            let a = Vf::from_fn(|d, _| r[d] / km.m_ff[(d, d)]);
            self.state[i].a = a;
        }
    }

    /// Advance to `t_end` with the inputs held (bridge motion extrapolated with its rates).
    pub fn step(&mut self, t_end: f64, inputs: &Inputs, dt_max: f64) -> UnitResult<()> {
        self.check_inputs(inputs)?;
        if self.core.hertz.is_some() {
            return self.step_hertz(t_end, inputs, dt_max);
        }
        let big_h = t_end - self.time;
        if big_h.is_nan() || big_h <= 0.0 {
            return Err(fail(format!(
                "vehicle: step to {t_end} s from {} s is not forward",
                self.time
            )));
        }
        let n = ((big_h / dt_max) - 1e-9).ceil().max(1.0) as usize;
        let h = big_h / n as f64;
        let nm = Newmark::average_acceleration(h);
        let inv = self.inverse_effective(&nm)?;
        let rates = material_rates(inputs);
        let track_acc = self.track_acceleration(inputs, &rates);
        let mut kin = Vec::with_capacity(self.core.cars.len());
        for s in 1..=n {
            let tau = s as f64 * h;
            let at = self.at_time(self.time + tau);
            kin.clear();
            for i in 0..self.core.cars.len() {
                kin.push(self.wheelsets(i, inputs, tau, &track_acc, &at));
                let (q, qd, _) = kin[i];
                let f_ext = self.external(i, inputs, &at);
                let core = &self.core;
                let km = &core.kinds[core.cars[i].kind];
                let kinv = &inv[core.cars[i].kind];
                let st = &mut self.state[i];
                // F = F_ext − K_fw q_w − C_fw q̇_w (the wheelsets drive the car through the primary suspension).
                let f = f_ext - fw_mul(&km.k_fw, &q) - fw_mul(&km.c_fw, &qd);
                // F̂ = F + M(a0 u + a2 v + a3 a) + C(a1 u + a4 v + a5 a).
                let mterm = st.u * nm.a0 + st.v * nm.a2 + st.a * nm.a3;
                let cterm = st.u * nm.a1 + st.v * nm.a4 + st.a * nm.a5;
                let f_hat = f + diagonal_mul(&km.m_ff, &mterm) + km.c_ff * cterm;
                let u_new = kinv * f_hat;
                let a_new = (u_new - st.u) * nm.a0 - st.v * nm.a2 - st.a * nm.a3;
                st.v += st.a * nm.a6 + a_new * nm.a7;
                st.a = a_new;
                st.u = u_new;
            }
            self.steps += 1;
            self.evaluate_with(inputs, tau, &kin, &at, s == n);
        }
        self.time = t_end;
        self.prev_track_v = rates;
        self.prev_h = big_h;
        Ok(())
    }

    /// Track acceleration under each wheelset (material: at the fixed point, without the convective
    /// V·s part, whose slope jumps at span joints make V²w'' an impulse, docs/validation.md §1.1): the
    /// bridge's (`input`), or the backward difference of its rates between communication points.
    fn track_acceleration(&self, inputs: &Inputs, rates: &[[f64; 3]]) -> Vec<[f64; 3]> {
        if self.core.track_acc_input {
            return inputs.track.iter().map(|t| [t[8], t[9], t[10]]).collect();
        }
        if self.prev_h <= 0.0 {
            return vec![[0.0; 3]; MAX_WHEELSETS];
        }
        rates
            .iter()
            .zip(&self.prev_track_v)
            .map(|(a, b)| {
                [
                    (a[0] - b[0]) / self.prev_h,
                    (a[1] - b[1]) / self.prev_h,
                    (a[2] - b[2]) / self.prev_h,
                ]
            })
            .collect()
    }

    /// Number of free DOFs integrated.
    pub fn n_dof(&self) -> usize {
        NF * self.core.cars.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The finiteness test flags exactly the NaN and infinite values, in any position of a slice.
    #[test]
    fn the_non_finite_bit_flags_nan_and_infinity_only() {
        let finite = [
            0.0,
            -0.0,
            1.0,
            -2.5e300,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            5e-324,
            -5e-324,
        ];
        assert_eq!(non_finite_bit(&finite), 0);
        assert_eq!(non_finite_bit(&[]), 0);
        for bad in [
            f64::NAN,
            -f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::from_bits(0x7ff0_0000_0000_0001),
        ] {
            for i in 0..=finite.len() {
                let mut x = finite.to_vec();
                x.insert(i, bad);
                assert_ne!(non_finite_bit(&x), 0, "{bad} at {i}");
            }
        }
    }
}
