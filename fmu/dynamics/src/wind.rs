//! The shared fluctuating wind field u(x, t) (along-wind, i.e. lateral to the track) and w(x, t)
//! (vertical) along a line at height Z, by harmonic superposition (Shinozuka & Deodatis, Appl. Mech.
//! Rev. 44, 1991): u_j(t) = Σ_l √(2 S(n_l) Δn) · Re[s_j(l) e^{i 2π n_l t}], where s_j(l) = Σ_m L_jm(n_l)
//! e^{iφ_ml} uses the Cholesky factor L of the Davenport coherence matrix exp(−C n |x_j − x_k| / U).
//!
//! For stations equally spaced by Δx the coherence matrix is ρ^{|j−k|} with ρ = exp(−C n Δx / U) and
//! its Cholesky factor is known in closed form (L_j0 = ρ^j, L_jm = ρ^{j−m}√(1−ρ²) for m ≥ 1), so
//! s_j = ρ·s_{j−1} + √(1−ρ²)·e^{iφ_j}: exact, O(stations × frequencies). Stations are counted from
//! `x_start` and each station's phases come from its own seeded generator, so a unit asking for a
//! sub-range of stations gets exactly the same u(x, t), w(x, t) as one asking for all of them.
//! Spectra (physics.md §4): Simiu/Kaimal n·S_u/u*² = 200f/(1+50f)^{5/3}, Panofsky n·S_w/u*² =
//! 6f/(1+4f)², f = nZ/U, u* = κU/ln(Z/z0) (log law, κ = 0.4).

use std::f64::consts::PI;

use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use rustfft::{num_complex::Complex, FftPlanner};
use serde::{Deserialize, Serialize};

/// Von Kármán's constant κ of the log law.
pub const KARMAN: f64 = 0.4;

/// Everything that defines the field; two units with equal specs and seeds see the same wind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindSpec {
    /// Mean wind speed Ū at height Z, m/s.
    pub mean_speed: f64,
    /// Height Z above ground, m.
    pub height: f64,
    /// Terrain roughness length z0, m.
    pub roughness_length: f64,
    /// Davenport decay coefficient C (16 by default, lit.).
    pub coherence_c: f64,
    /// Highest frequency represented, Hz.
    pub f_max: f64,
    /// Number of frequency lines N (a power of two); Δn = f_max/N, period 1/Δn.
    pub n_frequencies: usize,
    /// Time samples per period = `oversampling`·N (a power of two ≥ 2).
    pub oversampling: usize,
    /// x of station 0, m (the start of the station chain).
    pub x_start: f64,
    /// Station spacing Δx, m.
    pub dx: f64,
    /// Seed.
    pub seed: u64,
}

/// Most frequency lines of a field built from unit parameters.
pub const MAX_FREQUENCIES: usize = 16_384;

/// The site and discretisation of the field: the parameter set both the vehicle and the bridge take,
/// so equal values in both units give the same u(x, t), w(x, t).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindSite {
    /// Height Z above ground, m.
    pub height: f64,
    /// Terrain roughness length z0, m.
    pub roughness_length: f64,
    /// Davenport decay coefficient C.
    pub coherence_c: f64,
    /// Highest frequency represented, Hz.
    pub f_max: f64,
    /// Frequency lines N (a power of two, 2 … MAX_FREQUENCIES).
    pub frequencies: i32,
    /// x of station 0, m.
    pub x_start: f64,
    /// Station spacing Δx, m.
    pub dx: f64,
}

impl Default for WindSite {
    /// Z = 25 m, z0 = 0.05 m, C = 16, 0–10 Hz in 1024 lines (period 102.4 s), stations every 4 m
    /// from x = −1000 m.
    fn default() -> Self {
        Self {
            height: 25.0,
            roughness_length: 0.05,
            coherence_c: 16.0,
            f_max: 10.0,
            frequencies: 1024,
            x_start: -1000.0,
            dx: 4.0,
        }
    }
}

impl WindSite {
    /// The field's spec for mean speed `u` and a unit's integer `seed` (4 samples per line; the rest
    /// is checked when the field is generated).
    pub fn spec(&self, u: f64, seed: i32) -> Result<WindSpec, String> {
        let n = usize::try_from(self.frequencies)
            .ok()
            .filter(|n| (2..=MAX_FREQUENCIES).contains(n))
            .ok_or_else(|| {
                format!(
                    "wind_frequencies must lie in 2 … {MAX_FREQUENCIES}, got {}",
                    self.frequencies
                )
            })?;
        Ok(WindSpec {
            mean_speed: u,
            height: self.height,
            roughness_length: self.roughness_length,
            coherence_c: self.coherence_c,
            f_max: self.f_max,
            n_frequencies: n,
            oversampling: 4,
            x_start: self.x_start,
            dx: self.dx,
            seed: seed as u32 as u64,
        })
    }
}

impl WindSpec {
    /// The shared defaults ([`WindSite::default`]) for mean speed `u` and `seed`, 4096 samples per
    /// period.
    pub fn with_defaults(u: f64, seed: u64) -> Self {
        let s = WindSite::default();
        Self {
            mean_speed: u,
            height: s.height,
            roughness_length: s.roughness_length,
            coherence_c: s.coherence_c,
            f_max: s.f_max,
            n_frequencies: s.frequencies as usize,
            oversampling: 4,
            x_start: s.x_start,
            dx: s.dx,
            seed,
        }
    }

    /// Friction velocity u* = κŪ/ln(Z/z0), m/s.
    pub fn friction_velocity(&self) -> f64 {
        KARMAN * self.mean_speed / (self.height / self.roughness_length).ln()
    }

    /// One-sided along-wind spectrum S_u(n), m²/s²/Hz (Simiu/Kaimal).
    pub fn s_u(&self, n: f64) -> f64 {
        let us = self.friction_velocity();
        let f = n * self.height / self.mean_speed;
        us * us * 200.0 * f / (1.0 + 50.0 * f).powf(5.0 / 3.0) / n
    }

    /// One-sided vertical spectrum S_w(n), m²/s²/Hz (Panofsky).
    pub fn s_w(&self, n: f64) -> f64 {
        let us = self.friction_velocity();
        let f = n * self.height / self.mean_speed;
        us * us * 6.0 * f / (1.0 + 4.0 * f).powi(2) / n
    }

    /// Davenport coherence exp(−C n Δx / Ū) at frequency n (Hz) and separation Δx (m).
    pub fn coherence(&self, n: f64, separation: f64) -> f64 {
        (-self.coherence_c * n * separation.abs() / self.mean_speed).exp()
    }

    /// Frequency line l (1 … N), Hz.
    pub fn frequency(&self, l: usize) -> f64 {
        l as f64 * self.f_max / self.n_frequencies as f64
    }

    /// Time step of the stored series, s.
    pub fn dt(&self) -> f64 {
        self.period() / (self.oversampling * self.n_frequencies) as f64
    }

    /// Period of the field 1/Δn, s.
    pub fn period(&self) -> f64 {
        self.n_frequencies as f64 / self.f_max
    }

    fn validate(&self) -> Result<(), String> {
        for (name, v) in [
            ("mean wind speed", self.mean_speed),
            ("height", self.height),
            ("roughness length", self.roughness_length),
            ("coherence coefficient", self.coherence_c),
            ("f_max", self.f_max),
            ("station spacing", self.dx),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(format!("wind field: {name} must be a finite number > 0, got {v}"));
            }
        }
        if self.height <= self.roughness_length {
            return Err(format!(
                "wind field: height {} m must exceed the roughness length {} m",
                self.height, self.roughness_length
            ));
        }
        if !self.n_frequencies.is_power_of_two() || self.n_frequencies < 2 {
            return Err(format!(
                "wind field: number of frequencies must be a power of two ≥ 2, got {}",
                self.n_frequencies
            ));
        }
        if !self.oversampling.is_power_of_two() || self.oversampling < 2 {
            return Err(format!(
                "wind field: oversampling must be a power of two ≥ 2, got {}",
                self.oversampling
            ));
        }
        if !self.x_start.is_finite() {
            return Err("wind field: x_start must be finite".into());
        }
        Ok(())
    }
}

/// u and w series at equally spaced stations, periodic in time; sampled by bilinear interpolation.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WindField {
    spec: WindSpec,
    first_station: usize,
    stations: usize,
    samples: usize,
    u: Vec<f32>,
    w: Vec<f32>,
}

/// A station's generator for component `c` (0 = u, 1 = w): depends only on seed, station and c.
fn station_rng(seed: u64, station: usize, c: u64) -> Xoshiro256PlusPlus {
    let mix = seed
        .wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add((station as u64).wrapping_mul(0xBF58_476D_1CE4_E5B9))
        .wrapping_add(c.wrapping_mul(0x94D0_49BB_1331_11EB));
    Xoshiro256PlusPlus::seed_from_u64(mix)
}

/// A position among a field's stations: the neighbours j, j2 and the fraction fx between them.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct StationPoint {
    j: usize,
    j2: usize,
    fx: f64,
}

/// A time among a field's samples: the neighbours p, q (periodic) and the fraction ft between them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TimePoint {
    p: usize,
    q: usize,
    ft: f64,
}

impl WindField {
    /// Generate the stations covering [x_from, x_to] (x_from ≥ x_start).
    pub fn generate(spec: &WindSpec, x_from: f64, x_to: f64) -> Result<Self, String> {
        spec.validate()?;
        if !(x_from.is_finite() && x_to.is_finite() && x_to >= x_from) {
            return Err(format!("wind field: bad range {x_from} … {x_to} m"));
        }
        if x_from < spec.x_start {
            return Err(format!(
                "wind field: range starts at {x_from} m, before the station chain's start {} m",
                spec.x_start
            ));
        }
        let first = ((x_from - spec.x_start) / spec.dx).floor() as usize;
        let last = ((x_to - spec.x_start) / spec.dx).ceil() as usize + 1;
        let stations = last - first + 1;
        let n = spec.n_frequencies;
        let samples = spec.oversampling * n;
        let dn = spec.f_max / n as f64;
        let rho: Vec<f64> = (1..=n)
            .map(|l| spec.coherence(spec.frequency(l), spec.dx))
            .collect();
        let amp_u: Vec<f64> = (1..=n)
            .map(|l| (2.0 * spec.s_u(spec.frequency(l)) * dn).sqrt())
            .collect();
        let amp_w: Vec<f64> = (1..=n)
            .map(|l| (2.0 * spec.s_w(spec.frequency(l)) * dn).sqrt())
            .collect();
        let mut field = Self {
            spec: spec.clone(),
            first_station: first,
            stations,
            samples,
            u: Vec::new(),
            w: Vec::new(),
        };
        let ifft = FftPlanner::<f64>::new().plan_fft_inverse(samples);
        let mut scratch = vec![Complex::default(); ifft.get_inplace_scratch_len()];
        for (c, amp) in [(0u64, &amp_u), (1, &amp_w)] {
            let mut s = vec![(0.0f64, 0.0f64); n];
            let mut out = Vec::with_capacity(stations * samples);
            let mut buf = vec![Complex::default(); samples];
            for g in 0..=last {
                let mut rng = station_rng(spec.seed, g, c);
                for l in 0..n {
                    let phi = rng.gen::<f64>() * 2.0 * PI;
                    let e = (phi.cos(), phi.sin());
                    // s_g = ρ s_{g−1} + √(1−ρ²) e^{iφ} (closed-form Cholesky of ρ^{|j−k|}).
                    s[l] = if g == 0 {
                        e
                    } else {
                        let r = rho[l];
                        let q = (1.0 - r * r).max(0.0).sqrt();
                        (r * s[l].0 + q * e.0, r * s[l].1 + q * e.1)
                    };
                }
                if g < first {
                    continue;
                }
                buf.iter_mut().for_each(|b| *b = Complex::default());
                for l in 0..n {
                    buf[l + 1] = Complex::new(amp[l] * s[l].0, amp[l] * s[l].1);
                }
                // u(pΔt) = Re Σ_l c_l e^{+i2πlp/M}: the inverse DFT, unnormalised.
                ifft.process_with_scratch(&mut buf, &mut scratch);
                out.extend(buf.iter().map(|b| b.re as f32));
            }
            if c == 0 {
                field.u = out;
            } else {
                field.w = out;
            }
        }
        Ok(field)
    }

    /// The spec it was generated from.
    pub fn spec(&self) -> &WindSpec {
        &self.spec
    }

    /// x of the first and last stored station, m.
    pub fn range(&self) -> (f64, f64) {
        let x0 = self.spec.x_start + self.first_station as f64 * self.spec.dx;
        (x0, x0 + (self.stations - 1) as f64 * self.spec.dx)
    }

    /// The stored series of station `i` (0-based within the range) for u and w.
    pub fn station_series(&self, i: usize) -> Option<(&[f32], &[f32])> {
        let r = i * self.samples..(i + 1) * self.samples;
        Some((self.u.get(r.clone())?, self.w.get(r)?))
    }

    /// (u, w) at (x, t), m/s: bilinear in x and t, periodic in t, clamped to the stored stations in x.
    pub fn sample(&self, x: f64, t: f64) -> (f64, f64) {
        self.sample_at(&self.station_point(x), &self.time_point(t))
    }

    /// Where x lies among the stored stations (clamped to them).
    pub fn station_point(&self, x: f64) -> StationPoint {
        let (x0, _) = self.range();
        let sx = ((x - x0) / self.spec.dx).clamp(0.0, (self.stations - 1) as f64);
        let j = (sx.floor() as usize).min(self.stations.saturating_sub(2));
        let fx = if self.stations > 1 { sx - j as f64 } else { 0.0 };
        StationPoint {
            j,
            j2: (j + 1).min(self.stations - 1),
            fx,
        }
    }

    /// Where t lies among the samples of one period.
    pub fn time_point(&self, t: f64) -> TimePoint {
        let st = (t / self.spec.dt()).rem_euclid(self.samples as f64);
        let p = (st.floor() as usize).min(self.samples - 1);
        TimePoint {
            p,
            q: (p + 1) % self.samples,
            ft: st - p as f64,
        }
    }

    /// (u, w) at a station point and a time point (many points at one time: the time part once).
    pub fn sample_at(&self, s: &StationPoint, tp: &TimePoint) -> (f64, f64) {
        let TimePoint { p, q, ft } = *tp;
        let at = |data: &[f32], station: usize| {
            let base = station * self.samples;
            (1.0 - ft) * data[base + p] as f64 + ft * data[base + q] as f64
        };
        let (j, j2, fx) = (s.j, s.j2, s.fx);
        let u = (1.0 - fx) * at(&self.u, j) + fx * at(&self.u, j2);
        let w = (1.0 - fx) * at(&self.w, j) + fx * at(&self.w, j2);
        (u, w)
    }
}

/// An in-place iterative radix-2 FFT, X_k = Σ x_n e^{−i2πkn/N}, `data.len()` a power of two: the
/// spectral tests' analysis, independent of the rustfft transforms that generate the fields.
pub fn fft(data: &mut [(f64, f64)]) {
    let n = data.len();
    if n < 2 {
        return;
    }
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            data.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        let (wr, wi) = (ang.cos(), ang.sin());
        for start in (0..n).step_by(len) {
            let (mut cr, mut ci) = (1.0, 0.0);
            for k in 0..len / 2 {
                let a = data[start + k];
                let b = data[start + k + len / 2];
                let t = (b.0 * cr - b.1 * ci, b.0 * ci + b.1 * cr);
                data[start + k] = (a.0 + t.0, a.1 + t.1);
                data[start + k + len / 2] = (a.0 - t.0, a.1 - t.1);
                let nr = cr * wr - ci * wi;
                ci = cr * wi + ci * wr;
                cr = nr;
            }
        }
        len <<= 1;
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn spec(seed: u64) -> WindSpec {
        WindSpec {
            n_frequencies: 512,
            x_start: 0.0,
            ..WindSpec::with_defaults(20.0, seed)
        }
    }

    #[test]
    fn fft_matches_direct_dft() {
        let x: Vec<(f64, f64)> = (0..16)
            .map(|i| ((i as f64 * 0.7).sin(), (i as f64 * 0.3).cos()))
            .collect();
        let mut y = x.clone();
        fft(&mut y);
        for (k, yk) in y.iter().enumerate() {
            let (mut r, mut i) = (0.0, 0.0);
            for (n, xn) in x.iter().enumerate() {
                let a = -2.0 * PI * (k * n) as f64 / 16.0;
                r += xn.0 * a.cos() - xn.1 * a.sin();
                i += xn.0 * a.sin() + xn.1 * a.cos();
            }
            assert!((yk.0 - r).abs() < 1e-9 && (yk.1 - i).abs() < 1e-9);
        }
    }

    /// Sampling is bilinear between the stored station series (hand interpolation of the stored
    /// samples at a station, between stations, past the last station and across the period), and
    /// a station point reused at several times samples as a fresh one.
    #[test]
    fn samples_interpolate_the_stored_series_bilinearly() {
        let s = spec(3);
        let field = WindField::generate(&s, 0.0, 60.0).unwrap();
        let (x0, x1) = field.range();
        let (dt, m) = (s.dt(), field.samples);
        let series = |i: usize, p: usize| {
            let (u, w) = field.station_series(i).unwrap();
            (f64::from(u[p % m]), f64::from(w[p % m]))
        };
        let lerp = |a: (f64, f64), b: (f64, f64), f: f64| (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1));
        for (x, t) in [
            (x0 + 2.0 * s.dx, 7.0 * dt),
            (x0 + 2.25 * s.dx, 7.5 * dt),
            (x1 + 30.0, (m as f64 - 0.5) * dt),
        ] {
            let sx = ((x - x0) / s.dx).min((field.stations - 1) as f64);
            let j = (sx.floor() as usize).min(field.stations - 2);
            let (fx, st) = (sx - j as f64, (t / dt) % m as f64);
            let (p, ft) = (st.floor() as usize, st - st.floor());
            let at = |i| lerp(series(i, p), series(i, p + 1), ft);
            let want = lerp(at(j), at(j + 1), fx);
            let got = field.sample(x, t);
            let scale = want.0.abs().max(want.1.abs()).max(1e-3);
            assert!(
                (got.0 - want.0).abs() < 1e-12 * scale && (got.1 - want.1).abs() < 1e-12 * scale,
                "{x} {t}"
            );
        }
        let point = field.station_point(x0 + 3.4 * s.dx);
        for t in [0.3, 5.0, 123.4] {
            assert_eq!(
                field.sample_at(&point, &field.time_point(t)),
                field.sample(x0 + 3.4 * s.dx, t)
            );
        }
    }

    #[test]
    fn same_seed_same_wind_in_any_sub_range() {
        let s = spec(7);
        let all = WindField::generate(&s, 0.0, 200.0).unwrap();
        let part = WindField::generate(&s, 100.0, 120.0).unwrap();
        for &(x, t) in &[(100.0, 0.3), (110.5, 7.77), (118.0, 55.0)] {
            assert_eq!(all.sample(x, t), part.sample(x, t));
        }
        let other = WindField::generate(&spec(8), 100.0, 120.0).unwrap();
        assert_ne!(other.sample(110.0, 3.0), part.sample(110.0, 3.0));
    }

    /// Band-averaged auto- and cross-spectra of stations 0, 1, 3 from the periodic records
    /// (a record of one period is exactly periodic: its DFT gives the lines without leakage).
    fn spectra(field: &WindField, comp: usize, a: usize, b: usize) -> Vec<(f64, f64, f64)> {
        let m = field.samples;
        let dft = |i: usize| {
            let (u, w) = field.station_series(i).unwrap();
            let data = if comp == 0 { u } else { w };
            let mut buf: Vec<(f64, f64)> = data.iter().map(|&v| (v as f64, 0.0)).collect();
            fft(&mut buf);
            buf
        };
        let (xa, xb) = (dft(a), dft(b));
        let _ = m;
        (1..=field.spec.n_frequencies)
            .map(|l| {
                let (p, q) = (xa[l], xb[l]);
                (
                    p.0 * p.0 + p.1 * p.1,
                    q.0 * q.0 + q.1 * q.1,
                    p.0 * q.0 + p.1 * q.1,
                )
            })
            .collect()
    }

    #[test]
    fn simulated_spectra_and_coherence_match_the_targets() {
        // Average over 16 seeds and bands of 32 lines: the sample PSD and coherence vs the targets.
        let seeds = 16;
        let band = 32;
        let s0 = spec(1);
        let n = s0.n_frequencies;
        let dn = s0.f_max / n as f64;
        let m = (s0.oversampling * n) as f64;
        for comp in 0..2 {
            let mut acc = vec![(0.0, 0.0, 0.0); n];
            for seed in 0..seeds {
                let f = WindField::generate(&spec(100 + seed), 0.0, 8.0).unwrap();
                // Stations 0 and 1 are Δx = 4 m apart.
                for (l, v) in spectra(&f, comp, 0, 1).into_iter().enumerate() {
                    acc[l].0 += v.0;
                    acc[l].1 += v.1;
                    acc[l].2 += v.2;
                }
            }
            for b in 0..(n / band).min(8) {
                let lines = b * band..(b + 1) * band;
                let (mut pa, mut target, mut cross, mut pb, mut coh_t) = (0.0, 0.0, 0.0, 0.0, 0.0);
                for l in lines.clone() {
                    let freq = s0.frequency(l + 1);
                    // |X_l|² = (M/2)²·A_l² for a cosine of amplitude A_l; PSD = A_l²/(2Δn).
                    let scale = 2.0 / (m * m) / dn / seeds as f64;
                    pa += acc[l].0 * scale;
                    pb += acc[l].1 * scale;
                    cross += acc[l].2 * scale;
                    let st = if comp == 0 { s0.s_u(freq) } else { s0.s_w(freq) };
                    target += st;
                    coh_t += st * s0.coherence(freq, s0.dx);
                }
                let ratio = pa / target;
                assert!(
                    (ratio - 1.0).abs() < 0.15,
                    "comp {comp} band {b}: PSD ratio {ratio}"
                );
                let ratio_b = pb / target;
                assert!(
                    (ratio_b - 1.0).abs() < 0.15,
                    "comp {comp} band {b}: PSD ratio {ratio_b}"
                );
                // Co-coherence, spectrum-weighted over the band.
                let coh = cross / (pa * pb).sqrt();
                let coh_target = coh_t / target;
                // Sampling error of a co-coherence estimate from K lines is ≈ (1 − γ²)/√K: allow 3 of them.
                let tol =
                    3.0 * (1.0 - coh_target * coh_target) / ((seeds as usize * band) as f64).sqrt() + 0.01;
                assert!(
                    (coh - coh_target).abs() < tol,
                    "comp {comp} band {b}: coherence {coh} vs {coh_target}"
                );
            }
        }
    }

    #[test]
    fn variance_is_that_of_the_spectrum() {
        // At the chain's first station s_0(l) = e^{iφ_l} (|s_0| = 1), and over one period the lines are
        // orthogonal, so the sample variance is Σ S(n_l)Δn exactly; only the f32 storage rounds it.
        let s = spec(3);
        let f = WindField::generate(&s, s.x_start, s.x_start).unwrap();
        let (u, w) = f.station_series(0).unwrap();
        let dn = s.f_max / s.n_frequencies as f64;
        let variance = |x: &[f32]| x.iter().map(|&v| (v as f64).powi(2)).sum::<f64>() / x.len() as f64;
        let target_u: f64 = (1..=s.n_frequencies).map(|l| s.s_u(s.frequency(l)) * dn).sum();
        let target_w: f64 = (1..=s.n_frequencies).map(|l| s.s_w(s.frequency(l)) * dn).sum();
        assert!(
            (variance(u) / target_u - 1.0).abs() < 1e-5,
            "{} vs {target_u}",
            variance(u)
        );
        assert!(
            (variance(w) / target_w - 1.0).abs() < 1e-5,
            "{} vs {target_w}",
            variance(w)
        );
        assert!(WindField::generate(
            &WindSpec {
                mean_speed: 0.0,
                ..s.clone()
            },
            0.0,
            1.0
        )
        .is_err());
    }
}
