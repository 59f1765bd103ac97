//! The modal equations' right-hand side: the loads of a communication step (held inputs plus the
//! time-varying sources) and eq. 19 for rk45.

use dynamics::dopri::Ode;
use dynamics::sdof::Oscillator;

use crate::load::{SampledLoad, SyntheticLoad, SyntheticView};
use crate::variables::MAX_MODES;

/// Everything the right-hand side needs at one instant.
pub(crate) struct Forcing<'a> {
    pub(crate) osc: &'a [Oscillator],
    pub(crate) held: &'a [f64],
    pub(crate) q_dyn: f64,
    pub(crate) synthetic: Option<&'a SyntheticLoad>,
    pub(crate) file: Option<&'a SampledLoad>,
}

impl Forcing<'_> {
    /// All load channels at t: per side n modal loads per unit mass and the reaction channel.
    pub(crate) fn loads(&self, t: f64, out: &mut [f64]) {
        out.copy_from_slice(self.held);
        if let Some(s) = self.synthetic {
            s.add_to(t, self.q_dyn, out);
        }
        if let Some(f) = self.file {
            f.add_to(t, out);
        }
    }
}

/// The right-hand side for rk45, with what does not change over a communication step formed once:
/// the modal coefficients 2ζω and ω² (the products rhs formed per call, in the same order: (2·ζ)·ω
/// and ω·ω), the held constants in a fixed-size array, the synthetic samples' view.
pub(crate) struct ModalRhs<'a> {
    forcing: Forcing<'a>,
    /// (2ζ_iω_i, ω_i²) per mode.
    coef: [(f64, f64); MAX_MODES],
    /// The held constants, zero beyond 2·(n + 1).
    held: [f64; 2 * (MAX_MODES + 1)],
    /// The synthetic load when it is the only time-varying source and has samples.
    view: Option<SyntheticView<'a>>,
}

impl<'a> ModalRhs<'a> {
    pub(crate) fn new(forcing: Forcing<'a>) -> Self {
        let mut coef = [(0.0, 0.0); MAX_MODES];
        for (c, o) in coef.iter_mut().zip(forcing.osc) {
            *c = (2.0 * o.zeta * o.omega, o.omega * o.omega);
        }
        let mut held = [0.0; 2 * (MAX_MODES + 1)];
        held[..forcing.held.len()].copy_from_slice(forcing.held);
        let view = match (forcing.synthetic, forcing.file) {
            (Some(s), None) => s.view(),
            _ => None,
        };
        Self {
            forcing,
            coef,
            held,
            view,
        }
    }
}

impl Ode for ModalRhs<'_> {
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        let n = self.forcing.osc.len();
        let nc = n + 1;
        let coef = &self.coef[..n];
        // Eq. 19: ÿ = f/M − 2ζω ẏ − ω² y, with f/M the loads of Forcing::loads by the same operations
        // (held + q·(a + u·(b − a)) on the synthetic-only path, fused into the loop; the reaction
        // channels, which the modal equations do not read, are not formed).
        if let Some(view) = &self.view {
            let (va, vb, u) = view.bracket(t);
            let q = self.forcing.q_dyn;
            for side in 0..2 {
                let (xy, xv) = y[2 * n * side..2 * n * (side + 1)].split_at(n);
                let (dd, dv) = dy[2 * n * side..2 * n * (side + 1)].split_at_mut(n);
                let ch = side * nc..side * nc + n;
                let (h, a, b) = (&self.held[ch.clone()], &va[ch.clone()], &vb[ch]);
                for i in 0..n {
                    let (c1, c2) = coef[i];
                    dd[i] = xv[i];
                    dv[i] = (h[i] + q * (a[i] + u * (b[i] - a[i]))) - c1 * xv[i] - c2 * xy[i];
                }
            }
            return;
        }
        let mut loads = self.held;
        if self.forcing.synthetic.is_some() || self.forcing.file.is_some() {
            self.forcing.loads(t, &mut loads[..2 * nc]);
        }
        for side in 0..2 {
            let (xy, xv) = y[2 * n * side..2 * n * (side + 1)].split_at(n);
            let (dd, dv) = dy[2 * n * side..2 * n * (side + 1)].split_at_mut(n);
            let a = &loads[side * nc..side * nc + n];
            for i in 0..n {
                let (c1, c2) = coef[i];
                dd[i] = xv[i];
                dv[i] = a[i] - c1 * xv[i] - c2 * xy[i];
            }
        }
    }
}

/// The forcing constants of `Model::held` (2·(n_modes + 1) of them), without an allocation.
pub(crate) struct Held {
    pub(crate) values: [f64; 2 * (MAX_MODES + 1)],
    pub(crate) len: usize,
}

impl std::ops::Deref for Held {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::load::{Projection, SyntheticSpec};
    use crate::modal::{default_data, DEFAULT_LAYOUT};

    /// The rk45 right-hand side on the fused synthetic path, on the general path (Forcing::loads)
    /// and by the formula it replaced (loads, then ÿ = f/M − 2·ζ·ω·ẏ − ω·ω·y per call): the same
    /// bits, at times across many samples and before the first kept one (clamped).
    #[test]
    fn the_fused_synthetic_path_gives_the_bits_of_the_loads_formula() {
        let data = default_data();
        let n = 6;
        let nc = n + 1;
        let proj = Projection::new(&data, n, DEFAULT_LAYOUT.width);
        let surface = DEFAULT_LAYOUT.surface();
        let spec = SyntheticSpec {
            dt: 5e-5,
            seed: 4,
            position: 3,
            scale: 1.0,
            t0: 0.1,
        };
        let mut s = SyntheticLoad::new(spec, &data, &proj, surface).unwrap();
        s.ensure(0.2);
        s.trim(0.15);
        let osc: Vec<Oscillator> = data.modes[..n]
            .iter()
            .map(|m| Oscillator {
                omega: m.omega(),
                zeta: m.damping_ratio,
            })
            .collect();
        let held: Vec<f64> = (0..2 * nc).map(|k| 0.3 * k as f64 - 1.0).collect();
        let forcing = || Forcing {
            osc: &osc,
            held: &held,
            q_dyn: 1960.0,
            synthetic: Some(&s),
            file: None,
        };
        let fast = ModalRhs::new(forcing());
        assert!(fast.view.is_some());
        let mut general = ModalRhs::new(forcing());
        general.view = None;
        let y: Vec<f64> = (0..4 * n).map(|k| ((k * 7 % 11) as f64 - 5.0) * 1e-4).collect();
        let (mut d_fast, mut d_general) = (vec![0.0; 4 * n], vec![0.0; 4 * n]);
        for m in 0..2000 {
            let t = 0.149 + m as f64 * 2.3e-5;
            fast.rhs(t, &y, &mut d_fast);
            general.rhs(t, &y, &mut d_general);
            let mut a = vec![0.0; 2 * nc];
            forcing().loads(t, &mut a);
            let mut want = vec![0.0; 4 * n];
            for side in 0..2 {
                let x = &y[2 * n * side..2 * n * (side + 1)];
                let d = &mut want[2 * n * side..2 * n * (side + 1)];
                for (i, o) in osc.iter().enumerate() {
                    d[i] = x[n + i];
                    d[n + i] =
                        a[side * nc + i] - 2.0 * o.zeta * o.omega * x[n + i] - o.omega * o.omega * x[i];
                }
            }
            assert_eq!(d_fast, want, "t = {t}");
            assert_eq!(d_general, want, "t = {t}");
        }
    }
}
