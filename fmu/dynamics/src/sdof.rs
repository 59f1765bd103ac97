//! Exact discrete solution of a linear single-degree-of-freedom (modal) oscillator.
//!
//! ÿ + 2ζω ẏ + ω² y = f(τ), f linear over the step: x(h) = x_p(h) + Φ(h)·(x(0) − x_p(0)), with
//! Φ = e^{Ah} = a₀I + a₁A (Cayley–Hamilton) and the particular solution y_p = α + βτ.

use serde::{Deserialize, Serialize};

/// Modal oscillator parameters: circular frequency ω (rad/s) and damping ratio ζ.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Oscillator {
    /// Circular natural frequency ω, rad/s (> 0).
    pub omega: f64,
    /// Damping ratio ζ (≥ 0).
    pub zeta: f64,
}

/// The exact transition over one step of fixed length h.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ExactStep {
    /// Step length, s.
    pub h: f64,
    osc: Oscillator,
    phi: [f64; 4],
}

/// sin(x)/x, accurate near 0.
fn sinc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 - x * x / 6.0
    } else {
        x.sin() / x
    }
}

/// sinh(x)/x, accurate near 0.
fn sinhc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        1.0 + x * x / 6.0
    } else {
        x.sinh() / x
    }
}

impl ExactStep {
    /// The transition matrix Φ(h) = e^{Ah} of the oscillator for step h.
    pub fn new(osc: Oscillator, h: f64) -> Self {
        let Oscillator { omega: w, zeta: z } = osc;
        let decay = (-z * w * h).exp();
        let disc = 1.0 - z * z;
        // a₁ = e^{−ζωh}·sin(ω_d h)/ω_d and a₀ = e^{−ζωh}·(cos ω_d h + ζω·sin(ω_d h)/ω_d), continued
        // through ζ = 1 into the overdamped sinh/cosh forms.
        let (a0, a1) = if disc >= 0.0 {
            let wd = w * disc.sqrt();
            let s = h * sinc(wd * h);
            (decay * ((wd * h).cos() + z * w * s), decay * s)
        } else {
            let mu = w * (-disc).sqrt();
            let s = h * sinhc(mu * h);
            (decay * ((mu * h).cosh() + z * w * s), decay * s)
        };
        let phi = [a0, a1, -w * w * a1, a0 - 2.0 * z * w * a1];
        Self { h, osc, phi }
    }

    /// Advance (y, v) by h under a load per unit modal mass varying linearly from f0 to f1.
    #[inline]
    pub fn step(&self, y: &mut f64, v: &mut f64, f0: f64, f1: f64) {
        let w2 = self.osc.omega * self.osc.omega;
        let beta = (f1 - f0) / (self.h * w2);
        let alpha = (f0 - 2.0 * self.osc.zeta * self.osc.omega * beta) / w2;
        let dy = *y - alpha;
        let dv = *v - beta;
        let [p11, p12, p21, p22] = self.phi;
        *y = alpha + beta * self.h + p11 * dy + p12 * dv;
        *v = beta + p21 * dy + p22 * dv;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn osc(f_hz: f64, zeta: f64) -> Oscillator {
        Oscillator {
            omega: 2.0 * PI * f_hz,
            zeta,
        }
    }

    #[test]
    fn free_vibration_matches_closed_form_for_all_damping_regimes() {
        for zeta in [0.0, 0.0625, 0.5, 0.999_999, 1.0, 1.000_001, 2.0] {
            let o = osc(12.02, zeta);
            let h = 1e-3;
            let st = ExactStep::new(o, h);
            let (mut y, mut v) = (1.0, 0.0);
            for _ in 0..200 {
                st.step(&mut y, &mut v, 0.0, 0.0);
            }
            let t = 0.2;
            let w = o.omega;
            let expected = if zeta < 1.0 - 1e-9 {
                let wd = w * (1.0 - zeta * zeta).sqrt();
                (-zeta * w * t).exp() * ((wd * t).cos() + zeta * w / wd * (wd * t).sin())
            } else if zeta > 1.0 + 1e-9 {
                let mu = w * (zeta * zeta - 1.0).sqrt();
                (-zeta * w * t).exp() * ((mu * t).cosh() + zeta * w / mu * (mu * t).sinh())
            } else {
                (-w * t).exp() * (1.0 + w * t)
            };
            assert!((y - expected).abs() < 1e-9, "ζ={zeta}: {y} vs {expected}");
        }
    }

    #[test]
    fn ramp_load_is_integrated_exactly() {
        // Undamped: ÿ + ω²y = s·t from rest has y = s/ω²·(t − sin(ωt)/ω).
        let o = osc(5.0, 0.0);
        let w = o.omega;
        let s = 3.0;
        let h = 0.013;
        let st = ExactStep::new(o, h);
        let (mut y, mut v) = (0.0, 0.0);
        for n in 0..100 {
            let t0 = n as f64 * h;
            st.step(&mut y, &mut v, s * t0, s * (t0 + h));
        }
        let t = 100.0 * h;
        let expected = s / (w * w) * (t - (w * t).sin() / w);
        let expected_v = s / (w * w) * (1.0 - (w * t).cos());
        assert!((y - expected).abs() < 1e-12 * expected.abs().max(1.0), "{y} vs {expected}");
        assert!((v - expected_v).abs() < 1e-11, "{v} vs {expected_v}");
    }

    #[test]
    fn constant_load_settles_at_static_deflection() {
        let o = osc(12.02, 0.0625);
        let st = ExactStep::new(o, 0.01);
        let (mut y, mut v) = (0.0, 0.0);
        for _ in 0..2000 {
            st.step(&mut y, &mut v, 7.0, 7.0);
        }
        assert!((y - 7.0 / (o.omega * o.omega)).abs() < 1e-12);
    }
}
