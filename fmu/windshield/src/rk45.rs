//! The windshield's Dormand–Prince 5(4) integrator (issue 12): the algorithm of
//! [`dynamics::dopri::Dopri5`] operation for operation — the same trial steps, error norm, step-size
//! controller and dense output, so the same results to the bit (tested against it below and in
//! tests/rk45_bits.rs) — with what the windshield's 1 ms communication steps pay for taken out:
//!
//! - no allocation per call (`Dopri5` allocates the first-same-as-last derivative when a call starts
//!   after a restart, and clones it on every accepted step and at the end of every call);
//! - accepted steps swap buffers instead of copying the state and k7 → k1;
//! - every loop runs over slices re-cut to the state length, so the bounds checks go and the stage
//!   sums vectorise (each component's expression and evaluation order is `Dopri5`'s).
//!
//! Only what the model uses: [`Rk45::restart`], [`Rk45::advance_past`], [`Rk45::interpolate`],
//! [`Rk45::covers`] and the counters.

use dynamics::dopri::{DopriError, Ode, Stats, Tolerances};
use serde::{Deserialize, Serialize};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// The integrator: state, the last accepted step's dense-output coefficients, the step history.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rk45 {
    t: f64,
    y: Vec<f64>,
    /// Whether k[0] holds f(t, y) (first-same-as-last); false after a restart.
    f_valid: bool,
    h_next: f64,
    tol: Tolerances,
    t_old: f64,
    h_old: f64,
    /// Continuous extension coefficients r1..r5 of the last accepted step.
    rcont: [Vec<f64>; 5],
    stats: Stats,
    k: [Vec<f64>; 7],
    ytmp: Vec<f64>,
}

impl Rk45 {
    /// A new integrator at (t0, y0).
    pub fn new(t0: f64, y0: Vec<f64>, tol: Tolerances) -> Self {
        let n = y0.len();
        let zero = || vec![0.0; n];
        Self {
            t: t0,
            f_valid: false,
            h_next: 0.0,
            tol,
            t_old: t0,
            h_old: 0.0,
            rcont: [y0.clone(), zero(), zero(), zero(), zero()],
            stats: Stats::default(),
            k: [zero(), zero(), zero(), zero(), zero(), zero(), zero()],
            ytmp: zero(),
            y: y0,
        }
    }

    /// Time of the integrator's state, s (may lie beyond the last requested output time).
    pub fn t(&self) -> f64 {
        self.t
    }

    /// State at [`Rk45::t`].
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// Work counters.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Restart at (t, y), keeping the step-size history.
    pub fn restart(&mut self, t: f64, y: &[f64]) {
        self.t = t;
        self.y.copy_from_slice(y);
        self.f_valid = false;
        self.t_old = t;
        self.h_old = 0.0;
        self.rcont[0].copy_from_slice(y);
        for r in &mut self.rcont[1..] {
            r.iter_mut().for_each(|v| *v = 0.0);
        }
    }

    /// Dense output: the state at `t_out` ∈ [t_old, t] of the last accepted step.
    pub fn interpolate(&self, t_out: f64, out: &mut [f64]) {
        if self.h_old == 0.0 {
            out.copy_from_slice(&self.y);
            return;
        }
        let s = (t_out - self.t_old) / self.h_old;
        let s1 = 1.0 - s;
        let n = out.len();
        let [r1, r2, r3, r4, r5] = &self.rcont;
        let (r1, r2, r3, r4, r5) = (&r1[..n], &r2[..n], &r3[..n], &r4[..n], &r5[..n]);
        for i in 0..n {
            out[i] = r1[i] + s * (r2[i] + s1 * (r3[i] + s * (r4[i] + s1 * r5[i])));
        }
    }

    /// Whether `t_out` is covered by the last accepted step, so [`Rk45::interpolate`] applies.
    pub fn covers(&self, t_out: f64) -> bool {
        t_out >= self.t_old && t_out <= self.t
    }

    /// Hairer's starting step, with f0 = f(t, y) in k[0] (k[1] is scratch).
    fn initial_step(&mut self, ode: &impl Ode, t_end: f64) -> f64 {
        let n = self.y.len();
        let (atol, rtol) = (self.tol.atol, self.tol.rtol);
        let sc = |y: f64| atol + rtol * y.abs();
        let [f0, f1, ..] = &mut self.k;
        let (y, f0) = (&self.y[..n], &f0[..n]);
        let mut d0 = 0.0;
        let mut d1 = 0.0;
        for i in 0..n {
            let s = sc(y[i]);
            d0 += (y[i] / s).powi(2);
            d1 += (f0[i] / s).powi(2);
        }
        let nn = n.max(1) as f64;
        d0 = (d0 / nn).sqrt();
        d1 = (d1 / nn).sqrt();
        let span = (t_end - self.t).abs();
        let mut h0 = if d0 < 1e-10 || d1 < 1e-10 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        h0 = h0.min(span).min(self.tol.h_max);
        let yt = &mut self.ytmp[..n];
        for i in 0..n {
            yt[i] = y[i] + h0 * f0[i];
        }
        ode.rhs(self.t + h0, yt, f1);
        self.stats.evaluations += 1;
        let f1 = &f1[..n];
        let mut d2 = 0.0;
        for i in 0..n {
            d2 += ((f1[i] - f0[i]) / sc(y[i])).powi(2);
        }
        d2 = (d2 / nn).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        (100.0 * h0).min(h1).min(span).min(self.tol.h_max)
    }

    /// Integrate until the state time reaches or passes `t_end`, without clipping the last step:
    /// read the state at `t_end` with [`Rk45::interpolate`] (`Dopri5::advance_past`).
    pub fn advance_past(&mut self, ode: &impl Ode, t_end: f64) -> Result<(), DopriError> {
        if self.t >= t_end {
            return Ok(());
        }
        if !self.f_valid {
            ode.rhs(self.t, &self.y, &mut self.k[0]);
            self.stats.evaluations += 1;
        }
        // Valid again only once the loop ends on an accepted step (as Dopri5 keeps it only then).
        self.f_valid = false;
        if self.h_next <= 0.0 {
            self.h_next = self.initial_step(ode, t_end);
        }
        let mut h = self.h_next;
        let mut reject = false;
        let mut fac_old: f64 = 1e-4;
        while self.t < t_end {
            let h_try = h.min(self.tol.h_max);
            if h_try.abs() <= 1e-14 * self.t.abs().max(1.0) {
                return Err(DopriError::StepTooSmall { t: self.t });
            }
            let err = self.try_step(ode, h_try);
            if !err.is_finite() {
                if h_try < 1e-300 {
                    return Err(DopriError::NonFinite { t: self.t });
                }
                h = h_try * 0.1;
                reject = true;
                self.stats.rejected += 1;
                continue;
            }
            // Lund stabilisation as in Hairer's DOPRI5 (β = 0.04): fac = err^(0.2 − 0.75β) / fac_old^β.
            let fac11 = err.powf(0.17);
            let fac = (fac11 / fac_old.powf(0.04) / 0.9).clamp(1.0 / 10.0, 5.0);
            let h_new = h_try / fac;
            if err <= 1.0 {
                fac_old = err.max(1e-4);
                self.accept(h_try);
                h = if reject { h_new.min(h_try) } else { h_new };
                reject = false;
            } else {
                h = h_try / (fac11 / 0.9).min(10.0);
                reject = true;
                self.stats.rejected += 1;
            }
        }
        self.h_next = h;
        self.f_valid = true;
        Ok(())
    }

    /// One trial step of size h from (t, y) with k[0] = f(t, y); returns the scaled error norm.
    fn try_step(&mut self, ode: &impl Ode, h: f64) -> f64 {
        let n = self.y.len();
        let t = self.t;
        let [k1, k2, k3, k4, k5, k6, k7] = &mut self.k;
        let y = &self.y[..n];
        let yt = &mut self.ytmp[..n];
        let k1 = &k1[..n];
        for i in 0..n {
            yt[i] = y[i] + h * A21 * k1[i];
        }
        ode.rhs(t + C2 * h, yt, k2);
        let k2 = &mut k2[..n];
        for i in 0..n {
            yt[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
        }
        ode.rhs(t + C3 * h, yt, k3);
        let k3 = &k3[..n];
        for i in 0..n {
            yt[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
        }
        ode.rhs(t + C4 * h, yt, k4);
        let k4 = &k4[..n];
        for i in 0..n {
            yt[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
        }
        ode.rhs(t + C5 * h, yt, k5);
        let k5 = &k5[..n];
        for i in 0..n {
            yt[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
        }
        ode.rhs(t + h, yt, k6);
        let k6 = &k6[..n];
        for i in 0..n {
            yt[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
        }
        ode.rhs(t + h, yt, k7);
        let k7 = &k7[..n];
        self.stats.evaluations += 6;
        let (atol, rtol) = (self.tol.atol, self.tol.rtol);
        // The scaled squares component by component (a vectorised loop), into k2 (no longer read:
        // accept does not use it and the next trial step rewrites it), then summed in Dopri5's
        // order.
        let squares = k2;
        for i in 0..n {
            let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            let sk = atol + rtol * y[i].abs().max(yt[i].abs());
            squares[i] = (e / sk).powi(2);
        }
        let mut err = 0.0;
        for q in squares.iter() {
            err += q;
        }
        (err / n.max(1) as f64).sqrt()
    }

    /// Accept the trial step: dense-output coefficients, then the new state and k7 as k1 by swaps.
    fn accept(&mut self, h: f64) {
        let n = self.y.len();
        {
            let [k1, _k2, k3, k4, k5, k6, k7] = &self.k;
            let (k1, k3, k4, k5, k6, k7) = (&k1[..n], &k3[..n], &k4[..n], &k5[..n], &k6[..n], &k7[..n]);
            let [r1, r2, r3, r4, r5] = &mut self.rcont;
            let (r1, r2, r3, r4, r5) = (
                &mut r1[..n],
                &mut r2[..n],
                &mut r3[..n],
                &mut r4[..n],
                &mut r5[..n],
            );
            let (y, yt) = (&self.y[..n], &self.ytmp[..n]);
            for i in 0..n {
                let y0 = y[i];
                let y1 = yt[i];
                let dy = y1 - y0;
                let bspl = h * k1[i] - dy;
                r1[i] = y0;
                r2[i] = dy;
                r3[i] = bspl;
                r4[i] = dy - h * k7[i] - bspl;
                r5[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
            }
        }
        self.t_old = self.t;
        self.h_old = h;
        self.t += h;
        // ytmp and k7 are rewritten by the next trial step before they are read.
        std::mem::swap(&mut self.y, &mut self.ytmp);
        self.k.swap(0, 6);
        self.stats.accepted += 1;
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use dynamics::dopri::Dopri5;

    /// Damped oscillators with a forcing that has kinks (a piecewise-linear load, as the
    /// windshield's), and a jump of the forcing level between calls.
    struct Kinked {
        level: f64,
    }
    impl Ode for Kinked {
        fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
            let n = y.len() / 2;
            let x = (t / 5e-5).fract();
            for i in 0..n {
                let w = 60.0 + 25.0 * i as f64;
                dy[i] = y[n + i];
                dy[n + i] = self.level * (1.0 + x) * (i as f64 + 1.0) - 0.1 * w * y[n + i] - w * w * y[i];
            }
        }
    }

    /// The same sequence of restarts, calls and dense outputs gives the same bits as Dopri5.
    #[test]
    fn matches_dopri5_to_the_bit() {
        let tol = Tolerances {
            rtol: 1e-6,
            atol: 1e-9,
            h_max: 0.02,
        };
        let n = 10;
        let mut a = Dopri5::new(0.0, vec![0.0; 2 * n], tol);
        let mut b = Rk45::new(0.0, vec![0.0; 2 * n], tol);
        let (mut xa, mut xb) = (vec![0.0; 2 * n], vec![0.0; 2 * n]);
        for step in 0..400 {
            let (t, t_end) = (step as f64 * 1e-3, (step + 1) as f64 * 1e-3);
            let ode = Kinked {
                level: 1.0 + (step / 3) as f64 * 0.01,
            };
            // Restart when the forcing changed (as the model does), else continue.
            if step % 3 == 0 || !a.covers(t) {
                a.restart(t, &xa);
                b.restart(t, &xb);
            }
            if a.t() < t_end {
                a.advance_past(&ode, t_end).unwrap();
            }
            if b.t() < t_end {
                b.advance_past(&ode, t_end).unwrap();
            }
            a.interpolate(t_end, &mut xa);
            b.interpolate(t_end, &mut xb);
            assert_eq!(xa, xb, "step {step}");
            assert_eq!(a.stats(), b.stats(), "step {step}");
            assert_eq!((a.t(), a.y()), (b.t(), b.y()), "step {step}");
        }
        assert!(a.stats().rejected > 0, "the test should exercise rejections");
    }
}
