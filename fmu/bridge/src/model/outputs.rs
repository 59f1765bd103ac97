//! What the bridge exchanges: the loads' inputs, their distribution onto the nodes (element shape
//! functions, track eccentricity, deck wind) and the outputs, track motion at each load and deck
//! motion at each midspan.

use dynamics::beam::{point_weights, PointWeights};
use serde::{Deserialize, Serialize};

use std::sync::Arc;

use super::memo::LastValue;
use super::modal::Modal;
use super::wind::{GaussPoint, WindAt};
use super::Model;
use crate::structure::{Location, TrackLine};
use crate::variables::{MAX_LOADS, MAX_SPANS};

/// Inputs held over a communication step: per load x, Fy, Fz, Mx.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Position along the track, m.
    pub x: Vec<f64>,
    /// Lateral force on the track, N.
    pub fy: Vec<f64>,
    /// Vertical force on the track, N.
    pub fz: Vec<f64>,
    /// Moment about the track axis, N·m.
    pub mx: Vec<f64>,
}

impl Default for Inputs {
    fn default() -> Self {
        Self {
            x: vec![0.0; MAX_LOADS],
            fy: vec![0.0; MAX_LOADS],
            fz: vec![0.0; MAX_LOADS],
            mx: vec![0.0; MAX_LOADS],
        }
    }
}

/// Track motion at one load and deck motion at one midspan.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    /// Track displacement dy, dz, rx per load.
    pub d: Vec<[f64; 3]>,
    /// Track velocity vy, vz, wx per load (∂/∂t at fixed x).
    pub v: Vec<[f64; 3]>,
    /// Track slopes ∂dy/∂x, ∂dz/∂x per load.
    pub slope: Vec<[f64; 2]>,
    /// Track acceleration ay, az, ẇx per load (∂²/∂t² at fixed x).
    pub a: Vec<[f64; 3]>,
    /// Midspan dy, dz, ay, az per span (deck centroid).
    pub mid: Vec<[f64; 4]>,
}

fmi2_export::clone_by_fields!(Inputs { x, fy, fz, mx });
fmi2_export::clone_by_fields!(Outputs { d, v, slope, a, mid });

/// Σ_j c_j·x_j with weights from [`free_weights`] (fixed DOFs contribute nothing).
#[inline]
fn interpolate(weights: &[f64; 10], x: &[f64; 10]) -> f64 {
    weights.iter().zip(x).map(|(c, x)| c * x).sum()
}

/// The shape-function weights at (ξ, length) with those of the element's fixed DOFs set to 0.
fn free_weights(dofs: &[Option<usize>; 10], xi: f64, length: f64) -> PointWeights {
    let mut w = point_weights(xi, length);
    for (j, d) in dofs.iter().enumerate() {
        if d.is_none() {
            for c in [&mut w.v, &mut w.w, &mut w.rx, &mut w.v_slope, &mut w.w_slope] {
                c[j] = 0.0;
            }
        }
    }
    w
}

/// Where a load acts: its element, the element's 10 equation numbers and the shape-function weights.
#[derive(Clone, Debug)]
pub(super) struct Placed {
    loc: Location,
    dofs: [Option<usize>; 10],
    w: PointWeights,
}

impl Placed {
    fn at(track: &TrackLine, x: f64) -> Option<Self> {
        let loc = track.locate(x)?;
        let dofs = track.element_dofs(&loc);
        Some(Self {
            loc,
            dofs,
            w: free_weights(&dofs, loc.xi, loc.length),
        })
    }
}

/// Every load's placement for the last positions asked (bits of each x), shared by a model and its
/// FMU-state snapshots: the sweeps of a macro step set the same positions.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct PlacementMemo(LastValue<Vec<u64>, Vec<Option<Placed>>>);

impl Model {
    /// The placement of every load at the positions of `inputs`.
    fn placements(&self, inputs: &Inputs) -> Arc<Vec<Option<Placed>>> {
        let track = &self.core.fe.track;
        let key = inputs.x.iter().map(|x| x.to_bits()).collect();
        self.core
            .placement_memo
            .0
            .get(key, || inputs.x.iter().map(|&x| Placed::at(track, x)).collect())
    }

    /// The load vector F(t) over all DOFs: the moving loads, then the wind.
    pub(super) fn load_vector(&self, t: f64, inputs: &Inputs) -> Vec<f64> {
        let mut f = vec![0.0; self.core.fe.n_dof()];
        self.add_moving_loads(inputs, &mut f);
        if let Some(w) = self.wind_at(t) {
            add_wind(&self.core.gauss, &w.loads, &mut f);
        }
        f
    }

    /// The deck wind's load vector F_wind(t) over all DOFs (zero without wind).
    pub(super) fn wind_vector(&self, t: f64) -> Vec<f64> {
        let mut f = vec![0.0; self.core.fe.n_dof()];
        if let Some(w) = self.wind_at(t) {
            add_wind(&self.core.gauss, &w.loads, &mut f);
        }
        f
    }

    /// Generalised forces at `t`: φ_iᵀ·F of the moving loads plus the wind's (memoised by t).
    pub(super) fn modal_forces(&self, md: &Modal, t: f64, inputs: &Inputs) -> Vec<f64> {
        let mut f = vec![0.0; self.core.fe.n_dof()];
        self.add_moving_loads(inputs, &mut f);
        let mut fq = md.project(&f);
        if let Some(w) = self.wind_at(t) {
            for (q, qw) in fq.iter_mut().zip(&w.modal) {
                *q += qw;
            }
        }
        fq
    }

    /// Add the wheelset loads, moved from the track to the centroid, to `f`.
    pub(super) fn add_moving_loads(&self, inputs: &Inputs, f: &mut [f64]) {
        let core = &self.core;
        let placed = self.placements(inputs);
        for (k, at) in placed.iter().enumerate() {
            let (fy, fz, mx) = (inputs.fy[k], inputs.fz[k], inputs.mx[k]);
            if fy == 0.0 && fz == 0.0 && mx == 0.0 {
                continue;
            }
            let Some(at) = at else {
                continue;
            };
            // Force at the track (y_t, z_t) moved to the centroid: M_x,c = M_x + y_t·F_z − z_t·F_y.
            let mxc = mx + core.track_y * fz - core.track_z * fy;
            distribute(f, at, fy, fz, mxc);
        }
    }

    /// The deck wind's loads at `t` per Gauss point (and their generalised forces if modal), from
    /// the memo when `t` was the last time evaluated; None without wind.
    fn wind_at(&self, t: f64) -> Option<Arc<WindAt>> {
        let core = &self.core;
        let wind = core.wind.as_ref()?;
        Some(core.wind_memo.get(t, || {
            let at = wind.field.as_ref().map(|field| (field, field.time_point(t)));
            let loads: Vec<[f64; 3]> = core
                .gauss
                .iter()
                .enumerate()
                .map(|(i, g)| {
                    let (u, w) = at
                        .as_ref()
                        .map_or((0.0, 0.0), |(field, tp)| field.sample_at(&wind.stations[i], tp));
                    let [qy, qz, mx] = wind.per_length(u, w);
                    [g.weight * qy, g.weight * qz, g.weight * mx]
                })
                .collect();
            let modal = core.modal.as_ref().map_or_else(Vec::new, |md| {
                let mut f = vec![0.0; core.fe.n_dof()];
                add_wind(&core.gauss, &loads, &mut f);
                md.project(&f)
            });
            WindAt { loads, modal }
        }))
    }

    /// Displacement and velocity at the 10 DOFs of the element at `loc` (0 where fixed).
    fn element_values(&self, loc: &Location, dofs: &[Option<usize>; 10]) -> ([f64; 10], [f64; 10]) {
        match &self.core.modal {
            Some(md) => md.element_values(&self.track, loc, &self.state.u, &self.state.v),
            None => {
                let at = |x: &[f64]| dofs.map(|d| d.map_or(0.0, |d| x[d]));
                (at(&self.state.u), at(&self.state.v))
            }
        }
    }

    /// Track motion at each load and deck motion at each midspan.
    pub fn outputs(&self, inputs: &Inputs, out: &mut Outputs) {
        let core = &self.core;
        out.d.resize(MAX_LOADS, [0.0; 3]);
        out.v.resize(MAX_LOADS, [0.0; 3]);
        out.slope.resize(MAX_LOADS, [0.0; 2]);
        out.a.resize(MAX_LOADS, [0.0; 3]);
        out.mid.resize(MAX_SPANS, [0.0; 4]);
        let placed = self.placements(inputs);
        for (k, at) in placed.iter().enumerate() {
            self.outputs_at(at.as_ref(), k, out);
        }
        for s in 0..MAX_SPANS {
            out.mid[s] = [0.0; 4];
            if s >= core.n_spans {
                continue;
            }
            if let Some(md) = &core.modal {
                out.mid[s] = md.midspan(s, &self.state.u, &self.state.a);
                continue;
            }
            let Some(loc) = core.midspans[s] else {
                continue;
            };
            let dofs = core.fe.track.element_dofs(&loc);
            let w = free_weights(&dofs, loc.xi, loc.length);
            let at = |x: &[f64]| dofs.map(|d| d.map_or(0.0, |d| x[d]));
            let (u, a) = (at(&self.state.u), at(&self.state.a));
            out.mid[s] = [
                interpolate(&w.v, &u),
                interpolate(&w.w, &u),
                interpolate(&w.v, &a),
                interpolate(&w.w, &a),
            ];
        }
    }

    /// The outputs at load k alone (what a new position `load[k].x` changes); `out` must be sized
    /// by [`Model::outputs`].
    pub fn load_outputs(&self, inputs: &Inputs, k: usize, out: &mut Outputs) {
        let placed = self.placements(inputs);
        self.outputs_at(placed.get(k).and_then(Option::as_ref), k, out);
    }

    /// The outputs of load k placed at `at` (zero off the deck).
    fn outputs_at(&self, at: Option<&Placed>, k: usize, out: &mut Outputs) {
        let core = &self.core;
        let Some(Placed { loc, dofs, w }) = at else {
            out.d[k] = [0.0; 3];
            out.v[k] = [0.0; 3];
            out.slope[k] = [0.0; 2];
            out.a[k] = [0.0; 3];
            return;
        };
        let (u, v) = self.element_values(loc, dofs);
        let (yt, zt) = (core.track_y, core.track_z);
        // Track point = centroid motion + θx × (0, y_t, z_t): dy = v − z_t·θx, dz = w + y_t·θx.
        let (dv, dw, rx) = (
            interpolate(&w.v, &u),
            interpolate(&w.w, &u),
            interpolate(&w.rx, &u),
        );
        out.d[k] = [dv - zt * rx, dw + yt * rx, rx];
        let (vv, vw, vr) = (
            interpolate(&w.v, &v),
            interpolate(&w.w, &v),
            interpolate(&w.rx, &v),
        );
        out.v[k] = [vv - zt * vr, vw + yt * vr, vr];
        out.slope[k] = [interpolate(&w.v_slope, &u), interpolate(&w.w_slope, &u)];
        let a = self.element_accelerations(loc, dofs);
        let (av, aw, ar) = (
            interpolate(&w.v, &a),
            interpolate(&w.w, &a),
            interpolate(&w.rx, &a),
        );
        out.a[k] = [av - zt * ar, aw + yt * ar, ar];
    }

    /// Acceleration at the 10 DOFs of the element at `loc` (0 where fixed).
    fn element_accelerations(&self, loc: &Location, dofs: &[Option<usize>; 10]) -> [f64; 10] {
        match &self.core.modal {
            Some(md) => md.element_accelerations(loc, &self.state.a),
            None => dofs.map(|d| d.map_or(0.0, |d| self.state.a[d])),
        }
    }
}

/// Add the Gauss points' wind loads (F_y, F_z, M_x at the centroid) to `f` with the shape
/// functions, as [`distribute`] does for a point load.
fn add_wind(gauss: &[GaussPoint], loads: &[[f64; 3]], f: &mut [f64]) {
    for (g, [fy, fz, mx]) in gauss.iter().zip(loads) {
        let [nv, nw, nr] = &g.n;
        for (i, d) in g.dofs.iter().enumerate() {
            if let Some(d) = d {
                f[*d] += nv[i] * fy + nw[i] * fz + nr[i] * mx;
            }
        }
    }
}

/// Add a point load (F_y, F_z, M_x at the centroid) at `loc` to the nodal load vector with the
/// element's shape functions (Hermitian for v, w; linear for θx): f = Nᵀ·F (virtual work).
fn distribute(f: &mut [f64], at: &Placed, fy: f64, fz: f64, mx: f64) {
    let Placed { dofs, w, .. } = at;
    for (i, d) in dofs.iter().enumerate() {
        if let Some(d) = d {
            f[*d] += w.v[i] * fy + w.w[i] * fz + w.rx[i] * mx;
        }
    }
}
