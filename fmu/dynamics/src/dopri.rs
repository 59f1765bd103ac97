//! Dormand–Prince 5(4) with error control and dense output (the method of MATLAB's `ode45`).
//!
//! Dormand & Prince, J. Comput. Appl. Math. 6 (1980); step control and the continuous extension as in
//! Hairer, Nørsett & Wanner, *Solving ODEs I*, §II.4–II.6 (DOPRI5).

use serde::{Deserialize, Serialize};

/// A first-order system ẏ = f(t, y).
pub trait Ode {
    /// Write f(t, y) into `dy`.
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]);
}

/// Error-control settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// Largest step, s (∞ for none).
    pub h_max: f64,
}

/// Counters of the work done.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Right-hand-side evaluations.
    pub evaluations: u64,
}

/// Why an integration failed.
#[derive(Clone, Debug, PartialEq)]
pub enum DopriError {
    /// The step size fell below what floating point resolves at this time.
    StepTooSmall {
        /// Time at which it happened, s.
        t: f64,
    },
    /// The state became NaN or infinite.
    NonFinite {
        /// Time at which it happened, s.
        t: f64,
    },
}

impl std::fmt::Display for DopriError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DopriError::StepTooSmall { t } => write!(f, "rk45 step size underflow at t = {t} s"),
            DopriError::NonFinite { t } => write!(f, "rk45 state became non-finite at t = {t} s"),
        }
    }
}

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

/// The integrator: its state, the last accepted step's dense-output coefficients and the step history.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Dopri5 {
    t: f64,
    y: Vec<f64>,
    /// Derivative at (t, y) (first-same-as-last); `None` when it must be re-evaluated.
    f: Option<Vec<f64>>,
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

impl Dopri5 {
    /// A new integrator at (t0, y0).
    pub fn new(t0: f64, y0: Vec<f64>, tol: Tolerances) -> Self {
        let n = y0.len();
        let zero = || vec![0.0; n];
        Self {
            t: t0,
            f: None,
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

    /// State at [`Dopri5::t`].
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// Work counters.
    pub fn stats(&self) -> Stats {
        self.stats
    }

    /// Step size the controller proposes next, s (0 before the first step).
    pub fn h_next(&self) -> f64 {
        self.h_next
    }

    /// Restart at (t, y) — e.g. after the right-hand side changed — keeping the step-size history.
    pub fn restart(&mut self, t: f64, y: &[f64]) {
        self.t = t;
        self.y.copy_from_slice(y);
        self.f = None;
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
        let [r1, r2, r3, r4, r5] = &self.rcont;
        for i in 0..out.len() {
            out[i] = r1[i] + s * (r2[i] + s1 * (r3[i] + s * (r4[i] + s1 * r5[i])));
        }
    }

    /// Whether `t_out` is covered by the last accepted step, so [`Dopri5::interpolate`] applies.
    pub fn covers(&self, t_out: f64) -> bool {
        t_out >= self.t_old && t_out <= self.t
    }

    fn initial_step(&mut self, ode: &impl Ode, f0: &[f64], t_end: f64) -> f64 {
        let n = self.y.len();
        let sc = |y: f64| self.tol.atol + self.tol.rtol * y.abs();
        let mut d0 = 0.0;
        let mut d1 = 0.0;
        for i in 0..n {
            let s = sc(self.y[i]);
            d0 += (self.y[i] / s).powi(2);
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
        for i in 0..n {
            self.ytmp[i] = self.y[i] + h0 * f0[i];
        }
        let mut f1 = vec![0.0; n];
        ode.rhs(self.t + h0, &self.ytmp, &mut f1);
        self.stats.evaluations += 1;
        let mut d2 = 0.0;
        for i in 0..n {
            d2 += ((f1[i] - f0[i]) / sc(self.y[i])).powi(2);
        }
        d2 = (d2 / nn).sqrt() / h0;
        let h1 = if d1.max(d2) <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(0.2)
        };
        (100.0 * h0).min(h1).min(span).min(self.tol.h_max)
    }

    /// Integrate until the state time reaches `t_end` exactly (the last step is clipped; the step
    /// proposal is kept for the next call so the step-size history is not restarted).
    pub fn advance_to(&mut self, ode: &impl Ode, t_end: f64) -> Result<(), DopriError> {
        self.integrate(ode, t_end, true)
    }

    /// Integrate until the state time reaches or passes `t_end`, without clipping the last step:
    /// read the state at `t_end` with [`Dopri5::interpolate`] (ode45's dense output).
    pub fn advance_past(&mut self, ode: &impl Ode, t_end: f64) -> Result<(), DopriError> {
        self.integrate(ode, t_end, false)
    }

    fn integrate(&mut self, ode: &impl Ode, t_end: f64, clip: bool) -> Result<(), DopriError> {
        let n = self.y.len();
        if self.t >= t_end {
            return Ok(());
        }
        let f0 = match self.f.take() {
            Some(f) => f,
            None => {
                let mut f = vec![0.0; n];
                ode.rhs(self.t, &self.y, &mut f);
                self.stats.evaluations += 1;
                f
            }
        };
        self.k[0].copy_from_slice(&f0);
        if self.h_next <= 0.0 {
            self.h_next = self.initial_step(ode, &f0, t_end);
        }
        let mut h = self.h_next;
        let mut reject = false;
        let mut fac_old: f64 = 1e-4;
        while self.t < t_end {
            // The largest step bounds the trial step before the end check (as in Hairer's DOPRI5).
            let h_capped = h.min(self.tol.h_max);
            let clipped = clip && self.t + h_capped >= t_end - 1e-12 * t_end.abs().max(1.0);
            let h_try = if clipped { t_end - self.t } else { h_capped };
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
                let h_prop = if reject { h_new.min(h_try) } else { h_new };
                // A step clipped to reach t_end does not shrink the history.
                h = if clipped { h_prop.max(h) } else { h_prop };
                reject = false;
            } else {
                h = h_try / (fac11 / 0.9).min(10.0);
                reject = true;
                self.stats.rejected += 1;
            }
        }
        self.h_next = h;
        self.f = Some(self.k[6].clone());
        Ok(())
    }

    /// One trial step of size h from (t, y) with k[0] = f(t, y); returns the scaled error norm.
    fn try_step(&mut self, ode: &impl Ode, h: f64) -> f64 {
        let n = self.y.len();
        let t = self.t;
        let (k0, rest) = self.k.split_at_mut(1);
        let [k2, k3, k4, k5, k6, k7] = rest else {
            return f64::NAN;
        };
        let k1 = &k0[0];
        let y = &self.y;
        let yt = &mut self.ytmp;
        for i in 0..n {
            yt[i] = y[i] + h * A21 * k1[i];
        }
        ode.rhs(t + C2 * h, yt, k2);
        for i in 0..n {
            yt[i] = y[i] + h * (A31 * k1[i] + A32 * k2[i]);
        }
        ode.rhs(t + C3 * h, yt, k3);
        for i in 0..n {
            yt[i] = y[i] + h * (A41 * k1[i] + A42 * k2[i] + A43 * k3[i]);
        }
        ode.rhs(t + C4 * h, yt, k4);
        for i in 0..n {
            yt[i] = y[i] + h * (A51 * k1[i] + A52 * k2[i] + A53 * k3[i] + A54 * k4[i]);
        }
        ode.rhs(t + C5 * h, yt, k5);
        for i in 0..n {
            yt[i] = y[i] + h * (A61 * k1[i] + A62 * k2[i] + A63 * k3[i] + A64 * k4[i] + A65 * k5[i]);
        }
        ode.rhs(t + h, yt, k6);
        for i in 0..n {
            yt[i] = y[i] + h * (A71 * k1[i] + A73 * k3[i] + A74 * k4[i] + A75 * k5[i] + A76 * k6[i]);
        }
        ode.rhs(t + h, yt, k7);
        self.stats.evaluations += 6;
        let mut err = 0.0;
        for i in 0..n {
            let e = h * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            let sk = self.tol.atol + self.tol.rtol * y[i].abs().max(yt[i].abs());
            err += (e / sk).powi(2);
        }
        (err / n.max(1) as f64).sqrt()
    }

    /// Accept the trial step: move the state, build the dense-output coefficients, reuse k7 as k1.
    fn accept(&mut self, h: f64) {
        let n = self.y.len();
        let [k1, _k2, k3, k4, k5, k6, k7] = &self.k;
        let [r1, r2, r3, r4, r5] = &mut self.rcont;
        for i in 0..n {
            let y0 = self.y[i];
            let y1 = self.ytmp[i];
            let dy = y1 - y0;
            let bspl = h * k1[i] - dy;
            r1[i] = y0;
            r2[i] = dy;
            r3[i] = bspl;
            r4[i] = dy - h * k7[i] - bspl;
            r5[i] = h * (D1 * k1[i] + D3 * k3[i] + D4 * k4[i] + D5 * k5[i] + D6 * k6[i] + D7 * k7[i]);
        }
        self.t_old = self.t;
        self.h_old = h;
        self.t += h;
        self.y.copy_from_slice(&self.ytmp);
        let k7c = self.k[6].clone();
        self.k[0].copy_from_slice(&k7c);
        self.stats.accepted += 1;
    }
}

#[cfg(test)]
mod tests;
