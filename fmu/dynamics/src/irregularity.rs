//! Random track irregularity from the German high-speed spectra (Guo, Xia, De Roeck & Liu, Comput.
//! Struct. 2012; physics.md §2), sampled by the spectral representation
//! r(x) = Σ_k √(2 S(Ω_k) ΔΩ) cos(Ω_k x + φ_k), φ_k uniform in [0, 2π), seeded.
//!
//! Ω in rad/m, S one-sided in m²/(rad/m) (variance = ∫ S dΩ over the band). The lines Ω_k = k·ΔΩ,
//! ΔΩ = 2π/L_p, are evaluated on a periodic grid of 2^m points by one FFT per component (with the
//! exact first and second derivatives along x); between grid points r and r' are cubic-Hermite
//! interpolated, r'' linearly. The profile repeats after L_p.
//!
//! Cross-level convention (Zhai, *Vehicle–Track Coupled Dynamics*, ch. 2): S_c, with its b⁻², is the
//! spectrum of the cross-level **angle** θ_c (rad); the rail heights are z_L,R = z_v ± b·θ_c, so the
//! height difference between the rails is 2b·θ_c. Gauge g is the deviation of the rail distance:
//! y_L,R = y_a ± g/2 (left rail at +y).

use std::f64::consts::PI;

use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use serde::{Deserialize, Serialize};

use rustfft::{num_complex::Complex, FftPlanner};

/// The four irregularity components.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Component {
    /// Vertical profile z_v (mean of the two rails), m.
    Vertical,
    /// Alignment y_a (mean of the two rails), m.
    Alignment,
    /// Cross-level angle θ_c, rad (left rail up positive).
    CrossLevel,
    /// Gauge deviation g, m.
    Gauge,
}

impl Component {
    /// All four in storage order.
    pub const ALL: [Component; 4] = [
        Component::Vertical,
        Component::Alignment,
        Component::CrossLevel,
        Component::Gauge,
    ];
}

/// The German spectra's constants (physics.md §2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GermanSpectrum {
    /// A_v, m·rad.
    pub a_v: f64,
    /// A_a, m·rad.
    pub a_a: f64,
    /// A_g, m·rad.
    pub a_g: f64,
    /// Ω_c, rad/m.
    pub omega_c: f64,
    /// Ω_r, rad/m.
    pub omega_r: f64,
    /// Ω_s, rad/m.
    pub omega_s: f64,
    /// b, m (half distance of the contact points in the cross-level spectrum).
    pub b: f64,
}

impl GermanSpectrum {
    /// Low interference (the seed's choice, §3.3).
    pub fn low() -> Self {
        Self {
            a_v: 4.032e-7,
            a_a: 2.119e-7,
            a_g: 5.32e-8,
            omega_c: 0.8246,
            omega_r: 0.0206,
            omega_s: 0.4380,
            b: 0.75,
        }
    }

    /// High interference.
    pub fn high() -> Self {
        Self {
            a_v: 1.080e-6,
            a_a: 6.125e-7,
            a_g: 1.032e-7,
            ..Self::low()
        }
    }

    /// One-sided PSD S(Ω) of `c` at Ω (rad/m): m²/(rad/m), cross-level rad²/(rad/m).
    pub fn psd(&self, c: Component, w: f64) -> f64 {
        let w2 = w * w;
        let (wc2, wr2, ws2) = (self.omega_c.powi(2), self.omega_r.powi(2), self.omega_s.powi(2));
        let base = wc2 / ((w2 + wr2) * (w2 + wc2));
        match c {
            // S_v = A_v Ω_c² / ((Ω²+Ω_r²)(Ω²+Ω_c²))
            Component::Vertical => self.a_v * base,
            // S_a = A_a Ω_c² / ((Ω²+Ω_r²)(Ω²+Ω_c²))
            Component::Alignment => self.a_a * base,
            // S_c = (A_v/b²) Ω_c² Ω² / ((Ω²+Ω_r²)(Ω²+Ω_c²)(Ω²+Ω_s²))
            Component::CrossLevel => self.a_v / (self.b * self.b) * base * w2 / (w2 + ws2),
            // S_g = A_g Ω_c² Ω² / ((Ω²+Ω_r²)(Ω²+Ω_c²)(Ω²+Ω_s²))
            Component::Gauge => self.a_g * base * w2 / (w2 + ws2),
        }
    }
}

/// How a profile is generated.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProfileSpec {
    /// The spectra.
    pub spectrum: GermanSpectrum,
    /// Shortest wavelength, m (default 1).
    pub lambda_min: f64,
    /// Longest wavelength, m (default 120).
    pub lambda_max: f64,
    /// Grid spacing, m (default 0.05).
    pub dx: f64,
    /// log2 of the grid points (default 15: period 2^15·0.05 = 1638.4 m).
    pub log2_points: u32,
    /// Seed.
    pub seed: u64,
}

impl ProfileSpec {
    /// Defaults: wavelengths 1–120 m, 0.05 m grid, period 1638.4 m.
    pub fn with_defaults(spectrum: GermanSpectrum, seed: u64) -> Self {
        Self {
            spectrum,
            lambda_min: 1.0,
            lambda_max: 120.0,
            dx: 0.05,
            log2_points: 15,
            seed,
        }
    }

    /// Period L_p of the profile, m.
    pub fn period(&self) -> f64 {
        self.dx * (1u64 << self.log2_points) as f64
    }
}

/// One sample of the rail geometry at a point x.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Sample {
    /// Values of (z_v, y_a, θ_c, g).
    pub r: [f64; 4],
    /// d/dx.
    pub d1: [f64; 4],
    /// d²/dx².
    pub d2: [f64; 4],
}

impl Sample {
    /// Rail heights (left, right) z_v ± b·θ_c, m.
    pub fn rail_heights(&self, b: f64) -> (f64, f64) {
        (self.r[0] + b * self.r[2], self.r[0] - b * self.r[2])
    }

    /// Rail lateral positions (left, right) y_a ± g/2, m.
    pub fn rail_lateral(&self) -> (f64, f64) {
        (self.r[1] + 0.5 * self.r[3], self.r[1] - 0.5 * self.r[3])
    }
}

/// The spectral lines of component `c` (index `ci`): (k, amplitude √(2 S(Ω_k) ΔΩ), phase φ_k) with
/// Ω_k = k·ΔΩ inside [2π/λ_max, 2π/λ_min]; r(x) = Σ a_k cos(Ω_k x + φ_k).
fn lines(spec: &ProfileSpec, ci: usize, c: Component) -> Vec<(usize, f64, f64)> {
    let n = 1usize << spec.log2_points;
    let d_omega = 2.0 * PI / spec.period();
    let (w_lo, w_hi) = (2.0 * PI / spec.lambda_max, 2.0 * PI / spec.lambda_min);
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(
        spec.seed
            .wrapping_mul(0x9E37_79B9_7F4A_7C15)
            .wrapping_add((ci as u64 + 1).wrapping_mul(0xD1B5_4A32_D192_ED03)),
    );
    let mut out = Vec::new();
    for k in 1..n / 2 {
        // One phase drawn per line whether or not it is in the band (the sample of a line does not
        // depend on the band).
        let phi = rng.gen::<f64>() * 2.0 * PI;
        let w = k as f64 * d_omega;
        if w < w_lo || w > w_hi {
            continue;
        }
        out.push((k, (2.0 * spec.spectrum.psd(c, w) * d_omega).sqrt(), phi));
    }
    out
}

/// A generated periodic profile of the four components with their derivatives.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Profile {
    spec: ProfileSpec,
    n: usize,
    /// Per grid point and component: value, first and second derivative (one point's data together,
    /// so that a sample reads two neighbouring points).
    points: Vec<[[f64; 3]; 4]>,
}

impl Profile {
    /// Generate all four components.
    pub fn generate(spec: &ProfileSpec) -> Result<Self, String> {
        if !(spec.dx > 0.0 && spec.dx.is_finite()) {
            return Err(format!("irregularity: grid spacing must be > 0, got {}", spec.dx));
        }
        if !(spec.lambda_min > 0.0 && spec.lambda_max > spec.lambda_min && spec.lambda_max.is_finite()) {
            return Err(format!(
                "irregularity: need 0 < lambda_min < lambda_max, got {} and {} m",
                spec.lambda_min, spec.lambda_max
            ));
        }
        if !(4..=22).contains(&spec.log2_points) {
            return Err(format!(
                "irregularity: log2_points must be 4 … 22, got {}",
                spec.log2_points
            ));
        }
        if spec.lambda_min < 2.0 * spec.dx {
            return Err(format!(
                "irregularity: lambda_min {} m is shorter than two grid spacings ({} m)",
                spec.lambda_min, spec.dx
            ));
        }
        if spec.lambda_max > spec.period() {
            return Err(format!(
                "irregularity: lambda_max {} m exceeds the profile period {} m",
                spec.lambda_max,
                spec.period()
            ));
        }
        let n = 1usize << spec.log2_points;
        let d_omega = 2.0 * PI / spec.period();
        let mut points = vec![[[0.0; 3]; 4]; n];
        let ifft = FftPlanner::<f64>::new().plan_fft_inverse(n);
        for (ci, &c) in Component::ALL.iter().enumerate() {
            // c_k = √(2 S(Ω_k) ΔΩ) e^{iφ_k} on the lines inside the band.
            let mut coef = vec![(0.0f64, 0.0f64); n];
            for (k, a, phi) in lines(spec, ci, c) {
                coef[k] = (a * phi.cos(), a * phi.sin());
            }
            for order in 0..3 {
                // (iΩ)^order c_k, then Re Σ_k c_k e^{+i2πkp/N}: the inverse DFT, unnormalised.
                let mut buf: Vec<Complex<f64>> = coef
                    .iter()
                    .enumerate()
                    .map(|(k, &(re, im))| {
                        let w = k as f64 * d_omega;
                        let z = match order {
                            0 => (re, im),
                            1 => (-w * im, w * re),
                            _ => (-w * w * re, -w * w * im),
                        };
                        Complex::new(z.0, z.1)
                    })
                    .collect();
                ifft.process(&mut buf);
                for (point, b) in points.iter_mut().zip(&buf) {
                    point[ci][order] = b.re;
                }
            }
        }
        Ok(Self {
            spec: *spec,
            n,
            points,
        })
    }

    /// The spec it was generated from.
    pub fn spec(&self) -> &ProfileSpec {
        &self.spec
    }

    /// Grid values of one component (period `spec().period()`, spacing `spec().dx`).
    pub fn grid(&self, c: Component) -> Vec<f64> {
        let i = Component::ALL.iter().position(|&x| x == c).unwrap_or(0);
        self.points.iter().map(|point| point[i][0]).collect()
    }

    /// The four components and their x-derivatives at x (periodic).
    pub fn sample(&self, x: f64) -> Sample {
        let h = self.spec.dx;
        let s = rem_euclid_pow2(x / h, self.n as f64);
        // s ≥ 0 (or NaN): the cast is its floor.
        let p = (s as usize).min(self.n - 1);
        let q = (p + 1) % self.n;
        let t = s - p as f64;
        // Cubic Hermite basis on [0, 1] and its derivative.
        let (t2, t3) = (t * t, t * t * t);
        let (h00, h10, h01, h11) = (
            2.0 * t3 - 3.0 * t2 + 1.0,
            t3 - 2.0 * t2 + t,
            -2.0 * t3 + 3.0 * t2,
            t3 - t2,
        );
        let (d00, d10, d01, d11) = (
            6.0 * t2 - 6.0 * t,
            3.0 * t2 - 4.0 * t + 1.0,
            -6.0 * t2 + 6.0 * t,
            3.0 * t2 - 2.0 * t,
        );
        let mut out = Sample::default();
        let (Some(a), Some(b)) = (self.points.get(p), self.points.get(q)) else {
            return out;
        };
        for (i, ([r_p, r1_p, r2_p], [r_q, r1_q, r2_q])) in a.iter().zip(b).enumerate() {
            out.r[i] = h00 * r_p + h10 * h * r1_p + h01 * r_q + h11 * h * r1_q;
            out.d1[i] = (d00 * r_p + d01 * r_q) / h + d10 * r1_p + d11 * r1_q;
            out.d2[i] = (1.0 - t) * r2_p + t * r2_q;
        }
        out
    }
}

/// s.rem_euclid(n) for a power of two n, bit for bit: s − n·trunc(s/n) is exact (s/n and the product
/// are exact, and so is a difference that is representable, as fmod's is), with fmod's sign of zero;
/// trunc by an integer cast where it is exact.
fn rem_euclid_pow2(s: f64, n: f64) -> f64 {
    let k = s / n;
    let r = if k.abs() < 4.0e15 {
        (s - n * (k as i64 as f64)).copysign(s)
    } else {
        s % n
    };
    if r < 0.0 {
        r + n
    } else {
        r
    }
}

#[cfg(test)]
#[allow(clippy::panic)]
mod tests {
    use super::*;

    #[test]
    fn variance_equals_the_integral_of_the_spectrum_over_the_band() {
        let spec = ProfileSpec::with_defaults(GermanSpectrum::low(), 7);
        let p = Profile::generate(&spec).unwrap_or_else(|e| panic!("{e}"));
        let d_omega = 2.0 * PI / spec.period();
        for c in Component::ALL {
            let g = p.grid(c);
            let var = g.iter().map(|v| v * v).sum::<f64>() / g.len() as f64;
            let mut target = 0.0;
            let mut k = 1;
            while (k as f64) * d_omega <= 2.0 * PI / spec.lambda_min {
                let w = k as f64 * d_omega;
                if w >= 2.0 * PI / spec.lambda_max {
                    target += spec.spectrum.psd(c, w) * d_omega;
                }
                k += 1;
            }
            assert!((var / target - 1.0).abs() < 1e-9, "{c:?}: {var} vs {target}");
        }
    }

    /// r, r′ and r″ of the sampled profile against the spectral sum r(x) = Σ a_k cos(Ω_k x + φ_k) and its
    /// analytic derivatives −Σ a_k Ω_k sin(·), −Σ a_k Ω_k² cos(·), evaluated directly (no FFT, no
    /// interpolation), on and between grid points. Tolerances relative to each quantity's RMS:
    /// on the grid the FFT is exact (1e-9); between grid points cubic Hermite for r, r′ errs by
    /// ≈ (ΔxΩ_max)⁴/384 and (ΔxΩ_max)³/24 and the linear r″ by (ΔxΩ_max)²/8 at the shortest wave.
    #[test]
    fn value_slope_and_curvature_equal_the_analytic_derivatives_of_the_spectral_sum() {
        for (spec, seed) in [(GermanSpectrum::low(), 11u64), (GermanSpectrum::high(), 5)] {
            let mut ps = ProfileSpec::with_defaults(spec, seed);
            ps.lambda_min = 2.0;
            let p = Profile::generate(&ps).unwrap_or_else(|e| panic!("{e}"));
            let d_omega = 2.0 * PI / ps.period();
            let hw = ps.dx * 2.0 * PI / ps.lambda_min;
            for (ci, &c) in Component::ALL.iter().enumerate() {
                let ls = lines(&ps, ci, c);
                let rms = |order: i32| {
                    (ls.iter()
                        .map(|&(k, a, _)| (a * (k as f64 * d_omega).powi(order)).powi(2))
                        .sum::<f64>()
                        / 2.0)
                        .sqrt()
                };
                for (x, on_grid) in [
                    (40.0 * ps.dx, true),
                    (1234.0 * ps.dx, true),
                    (61.2345, false),
                    (333.3333, false),
                ] {
                    let (mut r, mut r1, mut r2) = (0.0, 0.0, 0.0);
                    for &(k, a, phi) in &ls {
                        let w = k as f64 * d_omega;
                        let arg = w * x + phi;
                        r += a * arg.cos();
                        r1 -= a * w * arg.sin();
                        r2 -= a * w * w * arg.cos();
                    }
                    let s = p.sample(x);
                    let tol = if on_grid {
                        [1e-9, 1e-9, 1e-9]
                    } else {
                        [
                            hw.powi(4) / 384.0 * 4.0,
                            hw.powi(3) / 24.0 * 4.0,
                            hw.powi(2) / 8.0 * 4.0,
                        ]
                    };
                    for (order, (got, want)) in [(s.r[ci], r), (s.d1[ci], r1), (s.d2[ci], r2)]
                        .into_iter()
                        .enumerate()
                    {
                        let e = (got - want).abs() / rms(order as i32);
                        assert!(e <= tol[order], "{c:?} order {order} at x = {x}: {got} vs {want} (error {e:.2e} of the RMS, tol {:.1e})", tol[order]);
                    }
                }
            }
        }
    }

    #[test]
    fn interpolated_derivative_matches_finite_differences() {
        let spec = ProfileSpec::with_defaults(GermanSpectrum::high(), 3);
        let p = Profile::generate(&spec).unwrap_or_else(|e| panic!("{e}"));
        let x = 123.4567;
        let e = 1e-4;
        let (a, b, m) = (p.sample(x - e), p.sample(x + e), p.sample(x));
        for i in 0..4 {
            let fd = (b.r[i] - a.r[i]) / (2.0 * e);
            assert!(
                (fd - m.d1[i]).abs() <= 1e-3 * m.d1[i].abs().max(1e-6),
                "{i}: {fd} vs {}",
                m.d1[i]
            );
        }
    }

    /// ∫₀^∞ S dΩ of each German spectrum against its closed form by partial fractions:
    /// ∫ dΩ/((Ω²+a²)(Ω²+b²)) = π/(2ab(a+b)) and ∫ Ω² dΩ/((Ω²+a²)(Ω²+b²)(Ω²+c²)) = π/(2(a+b)(b+c)(c+a)).
    /// The numerical integral (Ω = tan θ, 200 000-point midpoint rule) is good to ~1e-6.
    #[test]
    fn spectra_integrate_to_their_closed_forms() {
        for sp in [GermanSpectrum::low(), GermanSpectrum::high()] {
            let (a, b, c) = (sp.omega_r, sp.omega_c, sp.omega_s);
            let two = PI / (2.0 * a * b * (a + b)) * b * b;
            let three = PI / (2.0 * (a + b) * (b + c) * (c + a)) * b * b;
            let want = [
                (Component::Vertical, sp.a_v * two),
                (Component::Alignment, sp.a_a * two),
                (Component::CrossLevel, sp.a_v / (sp.b * sp.b) * three),
                (Component::Gauge, sp.a_g * three),
            ];
            let n = 200_000;
            for (comp, w) in want {
                let got: f64 = (0..n)
                    .map(|i| {
                        let th = (i as f64 + 0.5) / n as f64 * PI / 2.0;
                        sp.psd(comp, th.tan()) / th.cos().powi(2) * PI / 2.0 / n as f64
                    })
                    .sum();
                assert!((got / w - 1.0).abs() < 1e-5, "{comp:?}: {got} vs {w}");
            }
        }
    }

    /// The power-of-two remainder equals `f64::rem_euclid` bit for bit (sign of zero included) on and
    /// around multiples of the period, for tiny, negative, huge and non-finite arguments.
    #[test]
    fn power_of_two_remainder_equals_rem_euclid_bit_for_bit() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
        for n in [16.0, 4096.0, 32768.0, 4_194_304.0] {
            let mut xs = vec![
                0.0,
                -0.0,
                1e-300,
                -1e-300,
                1e-20,
                -1e-20,
                n,
                -n,
                3.0 * n,
                -3.0 * n,
                4.1e15 * n,
            ];
            xs.extend([
                -4.1e15 * n,
                1e300,
                -1e300,
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::NAN,
            ]);
            for _ in 0..200_000 {
                let (m, e): (f64, i32) = (rng.gen::<f64>() - 0.5, rng.gen_range(-60..70));
                let x = m * 2f64.powi(e) * n;
                xs.extend([x, x.round(), (x / n).round() * n, (x / n).round() * n + 1e-9 * x]);
            }
            for x in xs {
                let (got, want) = (rem_euclid_pow2(x, n), x.rem_euclid(n));
                assert!(
                    got.to_bits() == want.to_bits() || (got.is_nan() && want.is_nan()),
                    "{x} mod {n}: {got} vs {want}"
                );
            }
        }
    }

    /// The published constants of the German high-speed spectra (low and high interference; physics.md §2).
    #[test]
    fn spectrum_constants_are_the_published_ones() {
        let (lo, hi) = (GermanSpectrum::low(), GermanSpectrum::high());
        assert_eq!((lo.a_v, lo.a_a, lo.a_g), (4.032e-7, 2.119e-7, 5.32e-8));
        assert_eq!((hi.a_v, hi.a_a, hi.a_g), (1.080e-6, 6.125e-7, 1.032e-7));
        for s in [lo, hi] {
            assert_eq!(
                (s.omega_c, s.omega_r, s.omega_s, s.b),
                (0.8246, 0.0206, 0.4380, 0.75)
            );
        }
    }

    #[test]
    fn rail_positions_from_the_components() {
        // z_v = 2 mm, θ_c = 1 mrad, b = 0.75 m: rails at 2.75 and 1.25 mm; y_a = −1 mm, g = 4 mm:
        // rails at +1 and −3 mm.
        let s = Sample {
            r: [2e-3, -1e-3, 1e-3, 4e-3],
            ..Sample::default()
        };
        let (zl, zr) = s.rail_heights(0.75);
        let (yl, yr) = s.rail_lateral();
        for (got, want) in [(zl, 2.75e-3), (zr, 1.25e-3), (yl, 1e-3), (yr, -3e-3)] {
            assert!((got - want).abs() < 1e-15, "{got} vs {want}");
        }
    }

    /// The profile repeats after L_p, equals its grid at grid points, and the band excludes the lines
    /// outside [2π/λ_max, 2π/λ_min] (a profile restricted to 10–20 m has no power at the 1–2 m lines).
    #[test]
    fn periodic_on_the_grid_and_band_limited() {
        let mut spec = ProfileSpec::with_defaults(GermanSpectrum::low(), 9);
        spec.log2_points = 12;
        let p = Profile::generate(&spec).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(p.spec(), &spec);
        let lp = spec.period();
        assert!((lp - 0.05 * 4096.0).abs() < 1e-12);
        for x in [3.3, 77.77, -12.5] {
            let (a, b) = (p.sample(x), p.sample(x + lp));
            for i in 0..4 {
                assert!((a.r[i] - b.r[i]).abs() < 1e-12 * a.r[i].abs().max(1e-9));
                assert!((a.d1[i] - b.d1[i]).abs() < 1e-9 * a.d1[i].abs().max(1e-9));
            }
        }
        for (ci, c) in Component::ALL.iter().enumerate() {
            let g = p.grid(*c);
            assert_eq!(g.len(), 4096);
            assert_eq!(p.sample(17.0 * spec.dx).r[ci], g[17]);
            assert_eq!(p.sample(4095.0 * spec.dx).r[ci], g[4095]);
        }
        let d_omega = 2.0 * PI / lp;
        let (w_lo, w_hi) = (2.0 * PI / spec.lambda_max, 2.0 * PI / spec.lambda_min);
        for (ci, c) in Component::ALL.iter().enumerate() {
            let ls = lines(&spec, ci, *c);
            assert!(!ls.is_empty());
            assert!(ls.iter().all(|&(k, _, phi)| {
                let w = k as f64 * d_omega;
                w >= w_lo && w <= w_hi && (0.0..2.0 * PI).contains(&phi)
            }));
            // Every line of the band is there: count by hand.
            let want = (1..2048)
                .filter(|&k| (w_lo..=w_hi).contains(&(k as f64 * d_omega)))
                .count();
            assert_eq!(ls.len(), want);
        }
    }

    #[test]
    fn invalid_specs_are_refused() {
        let ok = ProfileSpec::with_defaults(GermanSpectrum::low(), 1);
        let bad = [
            ProfileSpec { dx: 0.0, ..ok },
            ProfileSpec {
                dx: f64::INFINITY,
                ..ok
            },
            ProfileSpec {
                lambda_min: 0.0,
                ..ok
            },
            ProfileSpec {
                lambda_max: 0.5,
                ..ok
            },
            ProfileSpec {
                lambda_max: f64::INFINITY,
                ..ok
            },
            ProfileSpec { log2_points: 3, ..ok },
            ProfileSpec {
                log2_points: 23,
                ..ok
            },
            ProfileSpec {
                lambda_min: 0.09,
                ..ok
            },
            ProfileSpec {
                log2_points: 11,
                ..ok
            },
            ProfileSpec {
                lambda_min: 5.0,
                lambda_max: 5.0,
                ..ok
            },
        ];
        for s in bad {
            assert!(Profile::generate(&s).is_err(), "{s:?}");
        }
        // The limits themselves are allowed: λ_min = 2Δx, λ_max = L_p, 4 and 22 points exponents.
        for s in [
            ProfileSpec {
                lambda_min: 0.1,
                ..ok
            },
            ProfileSpec {
                lambda_max: ok.period(),
                ..ok
            },
            ProfileSpec {
                log2_points: 4,
                dx: 10.0,
                lambda_min: 20.0,
                lambda_max: 160.0,
                ..ok
            },
        ] {
            assert!(Profile::generate(&s).is_ok(), "{s:?}");
        }
    }

    /// The phases φ_k are uniform on [0, 2π): over the ~2 000 lines of a component the means of cos φ
    /// and sin φ are 0 within 5 standard errors (1/√(2N) each), and the phases reach both ends.
    #[test]
    fn phases_are_uniform_on_the_circle() {
        let spec = ProfileSpec::with_defaults(GermanSpectrum::low(), 21);
        for (ci, c) in Component::ALL.iter().enumerate() {
            let ls = lines(&spec, ci, *c);
            let n = ls.len() as f64;
            let (mc, ms) = ls.iter().fold((0.0, 0.0), |(a, b), &(_, _, p)| {
                (a + p.cos() / n, b + p.sin() / n)
            });
            let bound = 5.0 / (2.0 * n).sqrt();
            assert!(
                mc.abs() < bound && ms.abs() < bound,
                "{c:?}: mean cos {mc}, sin {ms} (bound {bound})"
            );
            let (lo, hi) = ls
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), &(_, _, p)| (a.min(p), b.max(p)));
            assert!(lo < 0.1 && hi > 2.0 * PI - 0.1, "{c:?}: phases {lo} … {hi}");
        }
    }
}
