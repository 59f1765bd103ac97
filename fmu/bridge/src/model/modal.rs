//! Mode superposition: the first modes of (K, M), the generalised forces Φᵀ·F, the modal Newmark
//! step, and the physical values at the track nodes and midspans that the outputs read.
//!
//! The outputs are what made the modal path slow through the FMI interface: evaluated DOF by DOF
//! from all modes, 80 rows of Φ per load and state vector. Now the physical displacement and
//! velocity at every track node are computed once per new state ([`TrackValues`], one row of Φ per
//! node DOF), the loads' outputs interpolate them like the full FE path, and the midspans use rows
//! precomputed at initialisation (Σ_j N_j(ξ)·Φ_j over the midspan element's DOFs).

use std::sync::Arc;

use dynamics::beam::point_weights;
use dynamics::eigen::lowest_modes;
use dynamics::newmark::Newmark;
use serde::{Deserialize, Serialize};

use super::{Inputs, Model};
use crate::structure::{FeModel, Location};

/// The first modes: ω², the M-normalised shapes and the rows the outputs need.
#[derive(Debug, PartialEq, Serialize, Deserialize)]
pub(super) struct Modal {
    /// ω² per mode, rad²/s².
    pub(super) omega2: Vec<f64>,
    /// Φ row by row: shapes[d·n_modes + i] = φ_i at DOF d.
    shapes: Vec<f64>,
    /// Modes superposed.
    pub(super) n_modes: usize,
    /// Index of each span's first node in the flattened track nodes.
    node_base: Vec<usize>,
    /// Φ at the track nodes, node by node: node_shapes[5·n_modes·g + 5i + j] = φ_i at DOF j of
    /// track node g (0 where fixed), so one node's values read one contiguous block.
    node_shapes: Vec<f64>,
    /// Per span, the rows of the midspan's centroid v and w (Σ_j N_j(ξ)·Φ_j), if it has a midspan.
    mid: Vec<Option<[Vec<f64>; 2]>>,
}

/// Physical displacement and velocity at the track nodes' DOFs (v, w, θx, θy, θz; 0 where fixed),
/// nodes flattened span by span, for the current modal coordinates: computed for the nodes the
/// loads sat on at the last step (`known`); the others are evaluated when asked.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct TrackValues {
    u: Vec<[f64; 5]>,
    v: Vec<[f64; 5]>,
    known: Vec<bool>,
}

fmi2_export::clone_by_fields!(TrackValues { u, v, known });

/// Σ p_i·q_i in index order.
#[inline]
fn dot(p: &[f64], q: &[f64]) -> f64 {
    p.iter().zip(q).map(|(p, q)| p * q).sum()
}

impl Modal {
    /// The lowest `n_modes` modes of the model (dense eigensolution) and the output rows.
    pub(super) fn new(fe: &FeModel, n_modes: usize) -> Result<Self, String> {
        let n = fe.n_dof();
        let modes = lowest_modes(&fe.k, &fe.m, n_modes)?;
        let mut shapes = vec![0.0; n * n_modes];
        for d in 0..n {
            for i in 0..n_modes {
                shapes[d * n_modes + i] = modes.shapes[(d, i)];
            }
        }
        let track = &fe.track;
        let mut node_base = Vec::with_capacity(track.spans.len());
        let mut count = 0;
        for nodes in &track.spans {
            node_base.push(count);
            count += nodes.len();
        }
        let mut node_shapes = vec![0.0; 5 * n_modes * count];
        for (g, node) in track.spans.iter().flatten().enumerate() {
            for (j, d) in node.dofs.iter().enumerate() {
                if let Some(d) = *d {
                    for i in 0..n_modes {
                        node_shapes[5 * (n_modes * g + i) + j] = shapes[d * n_modes + i];
                    }
                }
            }
        }
        let mut modal = Self {
            omega2: modes.omega2,
            shapes,
            n_modes,
            node_base,
            node_shapes,
            mid: Vec::new(),
        };
        modal.mid = (0..track.spans.len())
            .map(|s| {
                let loc = track.midspan(s).and_then(|x| track.locate(x))?;
                let dofs = track.element_dofs(&loc);
                let w = point_weights(loc.xi, loc.length);
                let row = |wt: &[f64; 10]| -> Vec<f64> {
                    (0..n_modes)
                        .map(|i| {
                            dofs.iter()
                                .zip(wt)
                                .map(|(d, c)| d.map_or(0.0, |d| c * modal.phi(d, i)))
                                .sum()
                        })
                        .collect()
                };
                Some([row(&w.v), row(&w.w)])
            })
            .collect();
        Ok(modal)
    }

    /// φ_i at DOF `dof`.
    #[inline]
    pub(super) fn phi(&self, dof: usize, i: usize) -> f64 {
        self.shapes[dof * self.n_modes + i]
    }

    /// Row `dof` of Φ (all modes at one DOF).
    #[inline]
    fn row(&self, dof: usize) -> &[f64] {
        &self.shapes[dof * self.n_modes..(dof + 1) * self.n_modes]
    }

    /// Generalised forces f_i = φ_iᵀ·F (only the loaded DOFs contribute).
    pub(super) fn project(&self, f: &[f64]) -> Vec<f64> {
        let mut fq = vec![0.0; self.n_modes];
        for (d, &fd) in f.iter().enumerate() {
            if fd != 0.0 {
                for (acc, p) in fq.iter_mut().zip(self.row(d)) {
                    *acc += p * fd;
                }
            }
        }
        fq
    }

    /// Φ·x over all DOFs.
    pub(super) fn physical(&self, x: &[f64], n: usize) -> Vec<f64> {
        (0..n)
            .map(|d| (0..self.n_modes).map(|i| self.phi(d, i) * x[i]).sum())
            .collect()
    }

    /// Number of track nodes.
    fn track_nodes(&self) -> usize {
        self.node_shapes.len() / (5 * self.n_modes).max(1)
    }

    /// Track node `g`'s physical displacement and velocity for modal (q, q̇): Σ_i q_i·φ_i in mode
    /// order, as a row-by-row dot product sums.
    fn node_values(&self, g: usize, q: &[f64], qd: &[f64]) -> ([f64; 5], [f64; 5]) {
        let block = &self.node_shapes[5 * self.n_modes * g..5 * self.n_modes * (g + 1)];
        let (mut u, mut v) = ([0.0; 5], [0.0; 5]);
        for ((p, qi), qdi) in block.chunks_exact(5).zip(q).zip(qd) {
            for j in 0..5 {
                u[j] += p[j] * qi;
                v[j] += p[j] * qdi;
            }
        }
        (u, v)
    }

    /// Global index of the first node of the element at `loc`.
    fn first_node(&self, loc: &Location) -> usize {
        self.node_base[loc.span] + loc.node
    }

    /// Forget `tv`'s values and compute those of the nodes of the elements at `locs` (all nodes
    /// if `locs` is None) for modal (q, q̇).
    pub(super) fn track_values(
        &self,
        q: &[f64],
        qd: &[f64],
        locs: Option<&mut dyn Iterator<Item = Location>>,
        tv: &mut TrackValues,
    ) {
        let n = self.track_nodes();
        tv.u.resize(n, [0.0; 5]);
        tv.v.resize(n, [0.0; 5]);
        tv.known.clear();
        tv.known.resize(n, false);
        let fill = |g: usize, tv: &mut TrackValues| {
            if !tv.known[g] {
                (tv.u[g], tv.v[g]) = self.node_values(g, q, qd);
                tv.known[g] = true;
            }
        };
        match locs {
            None => (0..n).for_each(|g| fill(g, tv)),
            Some(locs) => {
                for loc in locs {
                    let g = self.first_node(&loc);
                    fill(g, tv);
                    fill(g + 1, tv);
                }
            }
        }
    }

    /// Displacement and velocity at the 10 DOFs of the element at `loc`: from `tv` where known,
    /// else evaluated from modal (q, q̇) (the same sums, so the same values).
    pub(super) fn element_values(
        &self,
        tv: &TrackValues,
        loc: &Location,
        q: &[f64],
        qd: &[f64],
    ) -> ([f64; 10], [f64; 10]) {
        let g = self.first_node(loc);
        let mut u = [0.0; 10];
        let mut v = [0.0; 10];
        for (a, g) in [g, g + 1].into_iter().enumerate() {
            let (un, vn) = if tv.known.get(g) == Some(&true) {
                (tv.u[g], tv.v[g])
            } else {
                self.node_values(g, q, qd)
            };
            u[5 * a..5 * a + 5].copy_from_slice(&un);
            v[5 * a..5 * a + 5].copy_from_slice(&vn);
        }
        (u, v)
    }

    /// Acceleration at the 10 DOFs of the element at `loc` for modal q̈.
    pub(super) fn element_accelerations(&self, loc: &Location, qdd: &[f64]) -> [f64; 10] {
        let g = self.first_node(loc);
        let mut a = [0.0; 10];
        for (i, g) in [g, g + 1].into_iter().enumerate() {
            a[5 * i..5 * i + 5].copy_from_slice(&self.node_values(g, qdd, qdd).0);
        }
        a
    }

    /// Midspan dy, dz, ay, az of span `s` (zeros if it has no midspan) for modal (q, q̈).
    pub(super) fn midspan(&self, s: usize, q: &[f64], qdd: &[f64]) -> [f64; 4] {
        match self.mid.get(s) {
            Some(Some([v, w])) => [dot(v, q), dot(w, q), dot(v, qdd), dot(w, qdd)],
            _ => [0.0; 4],
        }
    }
}

impl Model {
    /// One modal Newmark step to `t`: q̈ + (α + βω²)q̇ + ω²q = φᵀF per mode.
    pub(super) fn modal_step(&mut self, nm: &Newmark, t: f64, inputs: &Inputs) {
        let core = Arc::clone(&self.core);
        let Some(md) = &core.modal else { return };
        let fq = self.modal_forces(md, t, inputs);
        let st = &mut self.state;
        for i in 0..md.n_modes {
            // M-normalised shapes, Rayleigh damping is modal.
            let (c, k) = (core.alpha + core.beta * md.omega2[i], md.omega2[i]);
            let ke = nm.effective(1.0, c, k);
            nm.step_sdof(1.0, c, ke, fq[i], &mut st.u[i], &mut st.v[i], &mut st.a[i]);
        }
        self.tag = core.step_memo.fresh_tag();
        self.steps += 1;
    }

    /// Recompute the track nodes' physical values after the modal state changed, for the nodes
    /// under the loads at `inputs` (all nodes if None); no-op for full FE.
    pub(super) fn refresh_track_values(&mut self, inputs: Option<&Inputs>) {
        let core = Arc::clone(&self.core);
        let Some(md) = &core.modal else { return };
        let track = &core.fe.track;
        match inputs {
            None => md.track_values(&self.state.u, &self.state.v, None, &mut self.track),
            Some(inputs) => {
                let mut locs = inputs.x.iter().filter_map(|&x| track.locate(x));
                md.track_values(&self.state.u, &self.state.v, Some(&mut locs), &mut self.track);
            }
        }
    }
}
