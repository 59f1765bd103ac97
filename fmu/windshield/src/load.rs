//! Aerodynamic load histories projected on the modes, linear between samples.
//!
//! Each history has, per side, `n_modes` channels of modal load per unit modal mass
//! (1/M_i)·Σ_k φ_i(k)·F_k (m/s²) followed by one channel of the lever-weighted force Σ_k (s_k/b)·F_k
//! (N) that the reaction on car j+1's end wall needs; F_k is the outward force on area unit k.

use std::collections::VecDeque;

use dynamics::noise::BandLimitedNoise;
use serde::{Deserialize, Serialize};

use crate::mapping::{area_unit_weights, Surface, GRID_SPACING};
use crate::modal::ModalData;
use crate::pressure::{PressureRecord, Side};

/// Per-point projection coefficients: channel c of side σ gets Σ_k proj[c][k]·F_k.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Projection {
    /// Modes used.
    pub n_modes: usize,
    /// rows: n_modes + 1 channels; columns: test points.
    pub rows: Vec<Vec<f64>>,
}

impl Projection {
    /// φ_i(k)/M_i for the modes and s_k/b for the reaction channel.
    pub fn new(data: &ModalData, n_modes: usize, width: f64) -> Self {
        let mut rows: Vec<Vec<f64>> = (0..n_modes)
            .map(|i| data.points.iter().map(|p| p.phi[i] / data.modes[i].modal_mass_kg).collect())
            .collect();
        rows.push(data.points.iter().map(|p| p.s / width).collect());
        Self { n_modes, rows }
    }

    /// Channels per side.
    pub fn channels(&self) -> usize {
        self.n_modes + 1
    }

    /// Add the projection of outward unit forces `f[k]` (N) into `out` (one side's channels).
    pub fn apply(&self, f: &[f64], out: &mut [f64]) {
        for (o, row) in out.iter_mut().zip(&self.rows) {
            *o += row.iter().zip(f).map(|(a, b)| a * b).sum::<f64>();
        }
    }
}

/// A load history given by samples (from a pressure file), optionally repeated periodically.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SampledLoad {
    times: Vec<f64>,
    /// n_times × n_channels, row-major.
    values: Vec<f64>,
    channels: usize,
    repeat: bool,
}

impl SampledLoad {
    /// Map a pressure record onto the area units (eqs. 1–2) and project it on the modes.
    pub fn from_record(
        record: &PressureRecord,
        data: &ModalData,
        proj: &Projection,
        surface: Surface,
        repeat: bool,
        file: &str,
    ) -> Result<Self, String> {
        for (j, &(s, h)) in record.coords.iter().enumerate() {
            if !surface.contains(s, h) {
                return Err(format!(
                    "{file}: point '{}' (column {}) at s = {s} m, h = {h} m lies outside the surface \
                     0…{} m × 0…{} m",
                    record.names[j],
                    j + 2,
                    surface.width,
                    surface.height
                ));
            }
        }
        let nc = proj.channels();
        // For each side: G (channels × aero points of that side) = proj · diag(−S) · W.
        let mut g_side: Vec<(Vec<usize>, Vec<Vec<f64>>)> = Vec::new();
        for side in Side::BOTH {
            let idx: Vec<usize> = (0..record.side.len()).filter(|&j| record.side[j] == side).collect();
            let coords: Vec<(f64, f64)> = idx.iter().map(|&j| record.coords[j]).collect();
            let w = area_unit_weights(surface, &data.points, &coords, GRID_SPACING)?;
            let mut g = vec![vec![0.0; idx.len()]; nc];
            for (c, row) in proj.rows.iter().enumerate() {
                for (k, wk) in w.iter().enumerate() {
                    // F_k = −S_k·P̄_k: an outer-minus-inner pressure pushes the rubber inwards.
                    let coef = -row[k] * data.points[k].area;
                    for (j, wkj) in wk.iter().enumerate() {
                        g[c][j] += coef * wkj;
                    }
                }
            }
            g_side.push((idx, g));
        }
        let mut values = Vec::with_capacity(record.times.len() * 2 * nc);
        for p in &record.values {
            for (idx, g) in &g_side {
                for row in g {
                    values.push(row.iter().zip(idx).map(|(a, &j)| a * p[j]).sum());
                }
            }
        }
        Ok(Self {
            times: record.times.clone(),
            values,
            channels: 2 * nc,
            repeat,
        })
    }

    /// First and last sample time, s.
    pub fn span(&self) -> (f64, f64) {
        (self.times[0], self.times[self.times.len() - 1])
    }

    /// Whether the record repeats periodically.
    pub fn repeats(&self) -> bool {
        self.repeat
    }

    fn period(&self) -> f64 {
        let n = self.times.len();
        self.times[n - 1] - self.times[0] + (self.times[1] - self.times[0])
    }

    /// (time folded into the first period, period offset).
    fn fold(&self, t: f64) -> (f64, f64) {
        let t0 = self.times[0];
        if !self.repeat || t < t0 {
            return (t, 0.0);
        }
        let p = self.period();
        let k = ((t - t0) / p).floor();
        (t - k * p, k * p)
    }

    /// Add the history at t into `out`.
    pub fn add_to(&self, t: f64, out: &mut [f64]) {
        let (tf, _) = self.fold(t);
        let n = self.times.len();
        let nc = self.channels;
        let row = |i: usize| &self.values[i * nc..(i + 1) * nc];
        if tf <= self.times[0] {
            out.iter_mut().zip(row(0)).for_each(|(o, v)| *o += v);
            return;
        }
        let i = self.times.partition_point(|&x| x <= tf);
        let (a, b, ta, tb) = if i >= n {
            if !self.repeat {
                out.iter_mut().zip(row(n - 1)).for_each(|(o, v)| *o += v);
                return;
            }
            (n - 1, 0, self.times[n - 1], self.times[0] + self.period())
        } else {
            (i - 1, i, self.times[i - 1], self.times[i])
        };
        let u = (tf - ta) / (tb - ta);
        for ((o, va), vb) in out.iter_mut().zip(row(a)).zip(row(b)) {
            *o += va + u * (vb - va);
        }
    }

    /// The first sample time strictly after t (∞ past the end of a non-repeating record).
    pub fn next_breakpoint(&self, t: f64) -> f64 {
        let (tf, offset) = self.fold(t);
        let i = self.times.partition_point(|&x| x <= tf);
        if i < self.times.len() {
            self.times[i] + offset
        } else if self.repeat {
            self.times[0] + self.period() + offset
        } else {
            f64::INFINITY
        }
    }
}

/// Synthetic-load settings (ASSUMED model, not CFD; documented in resources/modal/README.md).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SyntheticSpec {
    /// Sample interval, s.
    pub dt: f64,
    /// Seed of the random processes.
    pub seed: u64,
    /// Gangway index from the head car (1 = first).
    pub position: u32,
    /// Factor on the fluctuating pressure coefficient.
    pub scale: f64,
    /// Start time, s.
    pub t0: f64,
}

/// Lower and upper edge of the synthetic pressure fluctuation band, Hz.
pub const SYNTHETIC_BAND: (f64, f64) = (1.0, 80.0);
/// Horizontal bands of the synthetic load with their own fluctuation (pressure curves at one height
/// are "basically the same", seed 000 §2.2).
pub const SYNTHETIC_BANDS: usize = 5;

/// Mean outer-minus-inner pressure coefficient at relative height η = h/H (suction near the opening).
pub fn cp_mean(eta: f64) -> f64 {
    -(0.05 + 0.10 * (1.0 - eta).powi(2))
}

/// RMS of the fluctuating coefficient at relative height η (largest near the lower opening).
pub fn cp_rms(eta: f64) -> f64 {
    0.02 + 0.08 * (1.0 - eta).powi(2)
}

/// Intensity of the fluctuation at gangway `position` (gangway 2 livelier than 1, seed 000 §5).
pub fn position_factor(position: u32) -> f64 {
    if position <= 1 {
        1.0
    } else {
        1.3
    }
}

fn splitmix(mut x: u64) -> u64 {
    x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    x = (x ^ (x >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    x = (x ^ (x >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    x ^ (x >> 31)
}

/// The synthetic load p_k(t) = q·[C̄p(k) + C′p(k)·ξ_k(t)], ξ_k = √½·η_common + √½·η_band(k),
/// generated lazily on a uniform grid; values are per unit dynamic pressure q (Pa).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SyntheticLoad {
    t0: f64,
    dt: f64,
    channels: usize,
    /// Per side: mean channel values, and channel × process coefficients.
    mean: Vec<f64>,
    coef: Vec<Vec<f64>>,
    /// Per side: 1 common + SYNTHETIC_BANDS processes.
    noise: Vec<BandLimitedNoise>,
    first: u64,
    buffer: VecDeque<f64>,
}

impl SyntheticLoad {
    /// Build the generator for the given modal data and surface.
    pub fn new(spec: SyntheticSpec, data: &ModalData, proj: &Projection, surface: Surface) -> Result<Self, String> {
        let nc = proj.channels();
        let n_proc = 1 + SYNTHETIC_BANDS;
        let intensity = spec.scale * position_factor(spec.position);
        let mut mean = vec![0.0; 2 * nc];
        let mut coef = vec![vec![0.0; n_proc]; 2 * nc];
        let mut noise = Vec::new();
        let w = std::f64::consts::FRAC_1_SQRT_2;
        for (si, _side) in Side::BOTH.iter().enumerate() {
            for (k, p) in data.points.iter().enumerate() {
                let eta = (p.h / surface.height).clamp(0.0, 1.0);
                let band = ((eta * SYNTHETIC_BANDS as f64) as usize).min(SYNTHETIC_BANDS - 1);
                // F_k = −S_k·p_k (outer-minus-inner pressure pushes inwards), per unit q.
                let f_mean = -p.area * cp_mean(eta);
                let f_fluct = -p.area * cp_rms(eta) * intensity;
                for (c, row) in proj.rows.iter().enumerate() {
                    let ch = si * nc + c;
                    mean[ch] += row[k] * f_mean;
                    coef[ch][0] += row[k] * f_fluct * w;
                    coef[ch][1 + band] += row[k] * f_fluct * w;
                }
            }
            for r in 0..n_proc {
                let s = splitmix(splitmix(splitmix(spec.seed) ^ spec.position as u64) ^ (si * n_proc + r) as u64);
                noise.push(BandLimitedNoise::new(SYNTHETIC_BAND.0, SYNTHETIC_BAND.1, spec.dt, s)?);
            }
        }
        Ok(Self {
            t0: spec.t0,
            dt: spec.dt,
            channels: 2 * nc,
            mean,
            coef,
            noise,
            first: 0,
            buffer: VecDeque::new(),
        })
    }

    fn index(&self, t: f64) -> u64 {
        ((t - self.t0) / self.dt).floor().max(0.0) as u64
    }

    /// Generate samples so that every t ≤ `t_max` can be interpolated.
    pub fn ensure(&mut self, t_max: f64) {
        let need = self.index(t_max) + 2;
        let nc = self.channels;
        let half = nc / 2;
        let n_proc = 1 + SYNTHETIC_BANDS;
        let mut eta = vec![0.0; self.noise.len()];
        while self.first + (self.buffer.len() / nc) as u64 <= need {
            for (e, n) in eta.iter_mut().zip(self.noise.iter_mut()) {
                *e = n.sample();
            }
            for ch in 0..nc {
                let side = ch / half;
                let x = &eta[side * n_proc..(side + 1) * n_proc];
                let v = self.mean[ch] + self.coef[ch].iter().zip(x).map(|(a, b)| a * b).sum::<f64>();
                self.buffer.push_back(v);
            }
        }
    }

    /// Drop samples no longer needed for times ≥ t.
    pub fn trim(&mut self, t: f64) {
        let keep_from = self.index(t).saturating_sub(1);
        while self.first < keep_from && !self.buffer.is_empty() {
            self.buffer.drain(..self.channels);
            self.first += 1;
        }
    }

    /// Add `scale` × the history at t into `out` (t must be covered by [`SyntheticLoad::ensure`]).
    pub fn add_to(&self, t: f64, scale: f64, out: &mut [f64]) {
        let nc = self.channels;
        let available = (self.buffer.len() / nc) as u64;
        if available < 2 {
            return;
        }
        let x = (t - self.t0) / self.dt;
        let j = (x.floor().max(0.0) as u64).clamp(self.first, self.first + available - 2);
        let u = (x - j as f64).clamp(0.0, 1.0);
        let a = ((j - self.first) as usize) * nc;
        for (c, o) in out.iter_mut().enumerate().take(nc) {
            let va = self.buffer[a + c];
            let vb = self.buffer[a + nc + c];
            *o += scale * (va + u * (vb - va));
        }
    }

    /// The first sample time strictly after t.
    pub fn next_breakpoint(&self, t: f64) -> f64 {
        let x = (t - self.t0) / self.dt;
        let mut j = x.floor() + 1.0;
        // A time within rounding of a sample belongs to that sample.
        if (j - x) < 1e-9 {
            j += 1.0;
        }
        self.t0 + j * self.dt
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::modal::{default_data, DEFAULT_LAYOUT};

    fn surface() -> Surface {
        Surface {
            width: DEFAULT_LAYOUT.width,
            height: DEFAULT_LAYOUT.height,
        }
    }

    #[test]
    fn uniform_file_pressure_projects_like_a_hand_sum() {
        let data = default_data();
        let proj = Projection::new(&data, 6, surface().width);
        // A uniform 100 Pa on the left part only, at CFD points on a 6 × 10 grid.
        let mut text = String::from("time");
        let pts: Vec<(f64, f64)> = (0..60).map(|j| (0.02 + 0.04 * (j % 6) as f64, 0.175 + 0.35 * (j / 6) as f64)).collect();
        for j in 0..60 {
            text.push_str(&format!(",p{j}"));
        }
        text.push_str("\nside");
        text.push_str(&",left".repeat(60));
        text.push_str("\ns_m");
        pts.iter().for_each(|p| text.push_str(&format!(",{}", p.0)));
        text.push_str("\nh_m");
        pts.iter().for_each(|p| text.push_str(&format!(",{}", p.1)));
        text.push_str(&format!("\n0{}\n1{}\n", ",100".repeat(60), ",100".repeat(60)));
        let rec = PressureRecord::parse(&text, "p.csv").unwrap();
        let load = SampledLoad::from_record(&rec, &data, &proj, surface(), false, "p.csv").unwrap();
        let mut out = vec![0.0; 14];
        load.add_to(0.5, &mut out);
        for i in 0..6 {
            let expected: f64 = data.points.iter().map(|p| -p.phi[i] * p.area * 100.0).sum::<f64>() / data.modes[i].modal_mass_kg;
            assert!((out[i] - expected).abs() < 1e-9 * expected.abs().max(1.0), "mode {i}: {} vs {expected}", out[i]);
            assert_eq!(out[7 + i], 0.0, "right side must see nothing");
        }
        let reaction: f64 = data.points.iter().map(|p| -p.area * 100.0 * p.s / 0.24).sum();
        assert!((out[6] - reaction).abs() < 1e-9);
    }

    #[test]
    fn points_off_the_surface_are_rejected() {
        let data = default_data();
        let proj = Projection::new(&data, 3, 0.24);
        let rec = PressureRecord::parse("time,a\nside,left\ns_m,0.3\nh_m,1\n0,1\n1,2\n", "p.csv").unwrap();
        let e = SampledLoad::from_record(&rec, &data, &proj, surface(), false, "p.csv").unwrap_err();
        assert!(e.contains("'a'") && e.contains("outside the surface"), "{e}");
    }

    #[test]
    fn sampled_load_interpolates_and_repeats() {
        let data = default_data();
        let proj = Projection::new(&data, 1, 0.24);
        let rec = PressureRecord::parse("time,a\nside,left\ns_m,0.1\nh_m,1\n0,0\n1,10\n2,0\n", "p.csv").unwrap();
        let load = SampledLoad::from_record(&rec, &data, &proj, surface(), true, "p.csv").unwrap();
        let at = |t: f64| {
            let mut o = vec![0.0; 4];
            load.add_to(t, &mut o);
            o[0]
        };
        let peak = at(1.0);
        assert!((at(0.5) - 0.5 * peak).abs() < 1e-12);
        // Period 3 s (span 2 s + one interval): 2 → 3 goes from the last sample back to the first.
        assert!((at(3.5) - at(0.5)).abs() < 1e-12);
        assert!((at(2.5)).abs() < 1e-12);
        assert_eq!(load.next_breakpoint(0.2), 1.0);
        assert_eq!(load.next_breakpoint(2.2), 3.0);
        assert_eq!(load.next_breakpoint(3.2), 4.0);
    }

    #[test]
    fn synthetic_load_is_deterministic_and_position_dependent() {
        let data = default_data();
        let proj = Projection::new(&data, 6, 0.24);
        let spec = SyntheticSpec {
            dt: 5e-5,
            seed: 3,
            position: 1,
            scale: 1.0,
            t0: 0.0,
        };
        let run = |spec: SyntheticSpec| {
            let mut s = SyntheticLoad::new(spec, &data, &proj, surface()).unwrap();
            s.ensure(2.0);
            let xs: Vec<f64> = (0..40_000)
                .map(|n| {
                    let mut o = vec![0.0; 14];
                    s.add_to(n as f64 * 5e-5, 1.0, &mut o);
                    o[0]
                })
                .collect();
            let m = xs.iter().sum::<f64>() / xs.len() as f64;
            let var = xs.iter().map(|x| (x - m).powi(2)).sum::<f64>() / xs.len() as f64;
            (xs, m, var)
        };
        let (a, ma, va) = run(spec);
        let (b, _, _) = run(spec);
        assert_eq!(a, b);
        let (_, mb, vb) = run(SyntheticSpec { position: 2, ..spec });
        // Same mean, stronger fluctuation at gangway 2 (1.3² in variance, within sampling error).
        assert!((ma - mb).abs() < 0.2 * ma.abs());
        assert!(vb / va > 1.3 && vb / va < 2.1, "variance ratio {}", vb / va);
        // The mean modal load equals the hand projection of the mean pressure coefficient.
        let expected: f64 = data
            .points
            .iter()
            .map(|p| -p.area * cp_mean(p.h / 3.5) * p.phi[0])
            .sum::<f64>()
            / data.modes[0].modal_mass_kg;
        assert!((ma - expected).abs() < 0.1 * expected.abs(), "{ma} vs {expected}");
    }
}
