//! The bridge model at run time: M·ü + C·u̇ + K·u = F(t) with Rayleigh damping C = αM + βK, stepped
//! by Newmark-β (average acceleration) on the full FE system or on the first `n_modes` modes.
//! F(t) collects the moving wheelset loads (element shape functions, track eccentricity) and the
//! deck wind (steady + buffeting).

mod memo;
mod modal;
mod outputs;
mod parameters;
mod step_memo;
mod wind;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use dynamics::banded::SparseSym;
use dynamics::envelope::EnvelopeCholesky;
use dynamics::newmark::Newmark;
use dynamics::wind::WindField;
use fmi2_export::{Environment, UnitError, UnitResult};
use serde::{Deserialize, Serialize};

use crate::external;
use crate::structure::{FeModel, Location};
use crate::variables::{MAX_MODAL_DOF, MAX_SPANS};
use modal::{Modal, TrackValues};
use outputs::PlacementMemo;
pub use outputs::{Inputs, Outputs};
pub use parameters::Parameters;
use step_memo::{StateTag, StepMemo};
pub use wind::DeckWind;
use wind::{deck_wind, gauss_points, GaussPoint, WindMemo};

/// What does not change after initialisation (shared between FMU-state snapshots).
#[derive(Debug, PartialEq, Serialize, Deserialize)]
struct Core {
    fe: FeModel,
    alpha: f64,
    beta: f64,
    modal: Option<Modal>,
    k_factor: Option<EnvelopeCholesky>,
    wind: Option<DeckWind>,
    track_y: f64,
    track_z: f64,
    n_spans: usize,
    /// Gauss points of every deck element, for the distributed wind loads.
    gauss: Vec<GaussPoint>,
    /// The last time's wind loads.
    wind_memo: WindMemo,
    /// The last full-FE step's load-free right-hand side, and the states' tags.
    step_memo: StepMemo,
    /// The loads' elements and weights at the last positions.
    placement_memo: PlacementMemo,
    /// Where each span's midspan lies on the track (None if the span has no nodes).
    midspans: Vec<Option<Location>>,
    /// M and K without the band's zeros, for the full-FE step's products (same results, less work).
    m_sparse: SparseSym,
    k_sparse: SparseSym,
}

/// The integrated state: full (u, v, a over all DOFs) or modal (q, q̇, q̈).
#[derive(Debug, PartialEq, Serialize, Deserialize)]
struct State {
    u: Vec<f64>,
    v: Vec<f64>,
    a: Vec<f64>,
}

/// The initialised model.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct Model {
    core: Arc<Core>,
    state: State,
    time: f64,
    /// Factorised effective matrices per internal step length (bits of h).
    cache: Vec<(u64, Arc<EnvelopeCholesky>)>,
    /// Modal only: the physical motion at the track nodes for the current state (empty for full FE).
    track: TrackValues,
    /// Internal steps taken.
    pub steps: u64,
    /// Which state `state` is (for the step memo); a deserialised state is unknown.
    #[serde(skip)]
    tag: StateTag,
}

fmi2_export::clone_by_fields!(State { u, v, a });
fmi2_export::clone_by_fields!(Model {
    core,
    state,
    time,
    cache,
    track,
    steps,
    tag
});

fn err(m: impl Into<String>) -> UnitError {
    UnitError::new(m)
}

fn resolve(path: &str, env: &Environment) -> PathBuf {
    let p = Path::new(path);
    if p.is_relative() {
        if let Some(r) = &env.resource_dir {
            let candidate = r.join(p);
            if candidate.exists() {
                return candidate;
            }
        }
    }
    p.to_path_buf()
}

impl Model {
    /// Build the FE model (built-in or external), damping, solver and wind; start in static
    /// equilibrium under the loads and the wind at `t0`.
    pub fn new(p: &Parameters, env: &Environment, inputs: &Inputs, t0: f64) -> UnitResult<Self> {
        let fe = if p.mass_matrix.is_empty() && p.stiffness_matrix.is_empty() && p.dof_map.is_empty() {
            p.bridge_spec().and_then(|s| s.assemble()).map_err(err)?
        } else {
            if p.mass_matrix.is_empty() || p.stiffness_matrix.is_empty() || p.dof_map.is_empty() {
                return Err(err(
                    "external matrices need all three of mass_matrix, stiffness_matrix and dof_map",
                ));
            }
            external::read(
                &resolve(&p.mass_matrix, env),
                &resolve(&p.stiffness_matrix, env),
                &resolve(&p.dof_map, env),
            )
            .map_err(err)?
        };
        Self::from_fe(p, fe, inputs, t0)
    }

    /// As [`Model::new`] for a given assembled model.
    pub fn from_fe(p: &Parameters, fe: FeModel, inputs: &Inputs, t0: f64) -> UnitResult<Self> {
        for (name, v) in [
            ("track_eccentricity", p.track_eccentricity),
            ("track_height", p.track_height),
        ] {
            if !v.is_finite() {
                return Err(err(format!("{name} must be finite, got {v}")));
            }
        }
        if !(p.dt_max > 0.0 && p.dt_max.is_finite()) {
            return Err(err(format!(
                "dt_max must be a finite number > 0 s, got {}",
                p.dt_max
            )));
        }
        let n = fe.n_dof();
        if fe.track.spans.len() > MAX_SPANS {
            return Err(err(format!(
                "the DOF map has {} spans, at most {MAX_SPANS} are supported",
                fe.track.spans.len()
            )));
        }
        let (alpha, beta) = p.rayleigh().map_err(err)?;
        p.wind_spec().map_err(err)?;
        let n_modes =
            usize::try_from(p.n_modes).map_err(|_| err(format!("n_modes must be ≥ 0, got {}", p.n_modes)))?;
        if n_modes > n {
            return Err(err(format!(
                "n_modes = {n_modes} exceeds the {n} degrees of freedom of the model"
            )));
        }
        if n_modes > 0 && n > MAX_MODAL_DOF {
            return Err(err(format!(
                "mode superposition needs the dense eigensolution of the {n}-DOF model; at most {MAX_MODAL_DOF} DOF \
                 are supported (use n_modes = 0, Newmark on the full banded system, or fewer elements)"
            )));
        }
        let (modal, k_factor) = if n_modes > 0 {
            (Some(Modal::new(&fe, n_modes).map_err(err)?), None)
        } else {
            let f =
                fe.k.cholesky()
                    .map_err(|e| err(format!("stiffness matrix: {e}")))?;
            (None, Some(f))
        };
        let gauss = gauss_points(&fe.track);
        let wind = deck_wind(p, &fe.track, &gauss).map_err(err)?;
        let midspans = (0..fe.track.spans.len())
            .map(|s| fe.track.midspan(s).and_then(|x| fe.track.locate(x)))
            .collect();
        let n_state = if n_modes > 0 { n_modes } else { n };
        let core = Core {
            m_sparse: SparseSym::from_band(&fe.m),
            k_sparse: SparseSym::from_band(&fe.k),
            n_spans: fe.track.spans.len(),
            fe,
            alpha,
            beta,
            modal,
            k_factor,
            wind,
            track_y: p.track_eccentricity,
            track_z: p.track_height,
            gauss,
            wind_memo: WindMemo::default(),
            step_memo: StepMemo::default(),
            placement_memo: PlacementMemo::default(),
            midspans,
        };
        let mut model = Model {
            core: Arc::new(core),
            state: State {
                u: vec![0.0; n_state],
                v: vec![0.0; n_state],
                a: vec![0.0; n_state],
            },
            time: t0,
            cache: Vec::new(),
            track: TrackValues::default(),
            steps: 0,
            tag: StateTag::default(),
        };
        model.static_start(inputs)?;
        Ok(model)
    }

    /// Number of degrees of freedom of the FE model.
    pub fn n_dof(&self) -> usize {
        self.core.fe.n_dof()
    }

    /// The fluctuating wind field over the deck, if buffeting.
    pub fn wind_field(&self) -> Option<&WindField> {
        self.core.wind.as_ref()?.field.as_ref()
    }

    /// The deck's wind loads, if wind_speed > 0.
    pub fn deck_wind(&self) -> Option<&DeckWind> {
        self.core.wind.as_ref()
    }

    /// The assembled FE model.
    pub fn fe(&self) -> &FeModel {
        &self.core.fe
    }

    /// Rayleigh (α, β).
    pub fn rayleigh(&self) -> (f64, f64) {
        (self.core.alpha, self.core.beta)
    }

    /// Natural frequencies of the superposed modes, Hz (empty for the full solution).
    pub fn modal_frequencies_hz(&self) -> Vec<f64> {
        self.core.modal.as_ref().map_or_else(Vec::new, |m| {
            m.omega2
                .iter()
                .map(|w2| w2.sqrt() / (2.0 * std::f64::consts::PI))
                .collect()
        })
    }

    /// Physical displacement vector (full DOFs) of the current state.
    pub fn displacement(&self) -> Vec<f64> {
        self.physical(&self.state.u)
    }

    /// Physical velocity vector (full DOFs) of the current state.
    pub fn velocity(&self) -> Vec<f64> {
        self.physical(&self.state.v)
    }

    /// Physical acceleration vector (full DOFs) of the current state.
    pub fn acceleration(&self) -> Vec<f64> {
        self.physical(&self.state.a)
    }

    /// Set the state (full DOF displacement and velocity; zero acceleration balance recomputed).
    pub fn set_state(&mut self, u: &[f64], v: &[f64]) -> UnitResult<()> {
        let core = Arc::clone(&self.core);
        let n = core.fe.n_dof();
        if u.len() != n || v.len() != n {
            return Err(err("state vector of the wrong length"));
        }
        match &core.modal {
            None => {
                self.state.u = u.to_vec();
                self.state.v = v.to_vec();
                // a = M⁻¹(−C v − K u) for zero load.
                let mut ku = vec![0.0; n];
                let mut mv = vec![0.0; n];
                core.fe.k.mul_vec(u, &mut ku);
                let mut kv = vec![0.0; n];
                core.fe.k.mul_vec(v, &mut kv);
                core.fe.m.mul_vec(v, &mut mv);
                let mut rhs: Vec<f64> = (0..n)
                    .map(|i| -(ku[i] + core.alpha * mv[i] + core.beta * kv[i]))
                    .collect();
                let mf = core
                    .fe
                    .m
                    .cholesky()
                    .map_err(|e| err(format!("mass matrix: {e}")))?;
                mf.solve_in_place(&mut rhs);
                self.state.a = rhs;
            }
            Some(md) => {
                // q = Φᵀ M u.
                let mut mu = vec![0.0; n];
                let mut mvv = vec![0.0; n];
                core.fe.m.mul_vec(u, &mut mu);
                core.fe.m.mul_vec(v, &mut mvv);
                for i in 0..md.n_modes {
                    let q: f64 = (0..n).map(|d| md.phi(d, i) * mu[d]).sum();
                    let qd: f64 = (0..n).map(|d| md.phi(d, i) * mvv[d]).sum();
                    let c = core.alpha + core.beta * md.omega2[i];
                    self.state.u[i] = q;
                    self.state.v[i] = qd;
                    self.state.a[i] = -c * qd - md.omega2[i] * q;
                }
            }
        }
        self.tag = core.step_memo.fresh_tag();
        self.refresh_track_values(None);
        Ok(())
    }

    fn physical(&self, x: &[f64]) -> Vec<f64> {
        match &self.core.modal {
            None => x.to_vec(),
            Some(md) => md.physical(x, self.core.fe.n_dof()),
        }
    }

    fn static_start(&mut self, inputs: &Inputs) -> UnitResult<()> {
        let core = Arc::clone(&self.core);
        let f = self.load_vector(self.time, inputs);
        match (&core.modal, &core.k_factor) {
            (Some(md), _) => {
                for i in 0..md.n_modes {
                    let fi: f64 = f.iter().enumerate().map(|(d, fd)| md.phi(d, i) * fd).sum();
                    self.state.u[i] = fi / md.omega2[i];
                }
            }
            (None, Some(kf)) => {
                let mut u = f;
                kf.solve_in_place(&mut u);
                self.state.u = u;
            }
            (None, None) => return Err(err("internal: no solver")),
        }
        self.state.v.iter_mut().for_each(|x| *x = 0.0);
        self.state.a.iter_mut().for_each(|x| *x = 0.0);
        self.tag = core.step_memo.fresh_tag();
        self.refresh_track_values(Some(inputs));
        Ok(())
    }

    fn effective_factor(&mut self, nm: &Newmark) -> UnitResult<Arc<EnvelopeCholesky>> {
        let key = nm.h.to_bits();
        if let Some((_, f)) = self.cache.iter().find(|(k, _)| *k == key) {
            return Ok(Arc::clone(f));
        }
        let core = &self.core;
        // K̂ = K + a0·M + a1·C = (1 + a1β)K + (a0 + a1α)M.
        let k_hat = core
            .fe
            .k
            .combine(1.0 + nm.a1 * core.beta, &core.fe.m, nm.a0 + nm.a1 * core.alpha)
            .ok_or_else(|| err("internal: M and K layouts differ"))?;
        let f = Arc::new(
            k_hat
                .cholesky()
                .map_err(|e| err(format!("effective stiffness: {e}")))?,
        );
        if self.cache.len() >= 4 {
            self.cache.remove(0);
        }
        self.cache.push((key, Arc::clone(&f)));
        Ok(f)
    }

    /// Advance from the current time to `t_end` in ⌈(t_end − t)/dt_max⌉ equal Newmark steps.
    pub fn step(&mut self, t_end: f64, inputs: &Inputs, dt_max: f64) -> UnitResult<()> {
        let span = t_end - self.time;
        if !(span > 0.0) {
            return Err(err(format!(
                "step to {t_end} s does not advance from {} s",
                self.time
            )));
        }
        let n_sub = (span / dt_max - 1e-9).ceil().max(1.0) as usize;
        let h = span / n_sub as f64;
        let nm = Newmark::average_acceleration(h);
        let t0 = self.time;
        match self.core.modal.is_some() {
            false => {
                let fact = self.effective_factor(&nm)?;
                for s in 1..=n_sub {
                    let t = t0 + h * s as f64;
                    self.full_step(&nm, &fact, t, inputs);
                }
            }
            true => {
                for s in 1..=n_sub {
                    let t = t0 + h * s as f64;
                    self.modal_step(&nm, t, inputs);
                }
            }
        }
        self.time = t_end;
        let kinds = [
            ("displacement", &self.state.u),
            ("velocity", &self.state.v),
            ("acceleration", &self.state.a),
        ];
        for (kind, x) in kinds {
            // All finite (the common case) in one pass without early exit; then which one is not.
            if x.iter().fold(true, |ok, v| ok & v.is_finite()) {
                continue;
            }
            if let Some(d) = x.iter().position(|v| !v.is_finite()) {
                let coordinate = if self.core.modal.is_some() {
                    "modal coordinate"
                } else {
                    "DOF"
                };
                return Err(err(format!(
                    "the solution became non-finite in the step to t = {t_end} s: {kind} of {coordinate} {} = {}; \
                     the loads or inputs are beyond the model's range",
                    d + 1,
                    x[d]
                )));
            }
        }
        self.refresh_track_values(Some(inputs));
        Ok(())
    }

    fn full_step(&mut self, nm: &Newmark, fact: &EnvelopeCholesky, t: f64, inputs: &Inputs) {
        let core = Arc::clone(&self.core);
        let free = core
            .step_memo
            .get(self.tag, nm.h, t, || self.load_free_rhs(nm, t));
        // F̂ = F_loads,n+1 + (F_wind,n+1 + M(a0u + a2v + a3a) + C(a1u + a4v + a5a)).
        let mut u_new = vec![0.0; core.fe.n_dof()];
        self.add_moving_loads(inputs, &mut u_new);
        for (u, f) in u_new.iter_mut().zip(free.iter()) {
            *u += f;
        }
        fact.solve_in_place(&mut u_new);
        let st = &mut self.state;
        for (((&un, u), v), a) in u_new.iter().zip(&mut st.u).zip(&mut st.v).zip(&mut st.a) {
            nm.update(un, u, v, a);
        }
        self.tag = core.step_memo.fresh_tag();
        self.steps += 1;
    }

    /// F_wind(t) + M(a0u + a2v + a3a) + C(a1u + a4v + a5a) with C = αM + βK: the part of the
    /// effective load that the moving loads do not change.
    fn load_free_rhs(&self, nm: &Newmark, t: f64) -> Vec<f64> {
        let core = &self.core;
        let n = core.fe.n_dof();
        let st = &self.state;
        let (xm, xk): (Vec<f64>, Vec<f64>) =
            st.u.iter()
                .zip(&st.v)
                .zip(&st.a)
                .map(|((&u, &v), &a)| {
                    let c = nm.a1 * u + nm.a4 * v + nm.a5 * a;
                    (nm.a0 * u + nm.a2 * v + nm.a3 * a + core.alpha * c, core.beta * c)
                })
                .unzip();
        let mut ym = vec![0.0; n];
        let mut yk = vec![0.0; n];
        core.m_sparse.mul_vec(&xm, &mut ym);
        core.k_sparse.mul_vec(&xk, &mut yk);
        let mut f = self.wind_vector(t);
        for ((f, ym), yk) in f.iter_mut().zip(&ym).zip(&yk) {
            *f += ym + yk;
        }
        f
    }

    /// Current time, s.
    pub fn time(&self) -> f64 {
        self.time
    }
}
