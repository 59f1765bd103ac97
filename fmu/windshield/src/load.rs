//! Aerodynamic load histories projected on the modes, linear between samples.
//!
//! Each history has, per side, `n_modes` channels of modal load per unit modal mass
//! (1/M_i)·Σ_k φ_i(k)·F_k (m/s²) followed by one channel of the lever-weighted force Σ_k (s_k/b)·F_k
//! (N) that the reaction on car j+1's end wall needs; F_k is the outward force on area unit k.

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::mapping::{area_unit_weights, Surface, GRID_SPACING};
use crate::modal::ModalData;
use crate::pressure::{PressureRecord, Side};

pub use crate::synthetic::{
    cp_mean, cp_rms, position_factor, Samples, SyntheticLoad, SyntheticSpec, SyntheticView, SYNTHETIC_BAND,
    SYNTHETIC_BANDS,
};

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
            .map(|i| {
                data.points
                    .iter()
                    .map(|p| p.phi[i] / data.modes[i].modal_mass_kg)
                    .collect()
            })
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
///
/// The samples never change after construction and are shared (`Arc`) between clones, so an FMU
/// state snapshot of a unit with a long record copies two pointers, not the record.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SampledLoad {
    times: Arc<[f64]>,
    /// n_times × n_channels, row-major.
    values: Arc<[f64]>,
    channels: usize,
    repeat: bool,
    /// The sample interval when the samples are equally spaced (CFD output usually is).
    uniform_dt: Option<f64>,
    /// The shortest interval between samples, s (computed once: it was a scan per step).
    min_dt: Option<f64>,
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
            let idx: Vec<usize> = (0..record.side.len())
                .filter(|&j| record.side[j] == side)
                .collect();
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
        let times = &record.times;
        let dt = (times[times.len() - 1] - times[0]) / (times.len() - 1) as f64;
        let uniform = times
            .iter()
            .enumerate()
            .all(|(i, &t)| (t - (times[0] + i as f64 * dt)).abs() <= 1e-9 * dt);
        Ok(Self {
            times: times.as_slice().into(),
            values: values.into(),
            channels: 2 * nc,
            repeat,
            uniform_dt: uniform.then_some(dt),
            min_dt: times.windows(2).map(|w| w[1] - w[0]).reduce(f64::min),
        })
    }

    /// The number of samples at or before tf (a guess from the uniform spacing, corrected).
    fn locate(&self, tf: f64) -> usize {
        let n = self.times.len();
        let Some(dt) = self.uniform_dt else {
            return self.times.partition_point(|&x| x <= tf);
        };
        let mut i = (((tf - self.times[0]) / dt).floor() + 1.0).clamp(0.0, n as f64) as usize;
        while i < n && self.times[i] <= tf {
            i += 1;
        }
        while i > 0 && self.times[i - 1] > tf {
            i -= 1;
        }
        i
    }

    /// The shortest interval between samples, s.
    pub fn sample_interval(&self) -> Option<f64> {
        self.min_dt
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
        let i = self.locate(tf);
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

    /// Call `f(time, row)` for every sample strictly between t_a and t_b, in time order.
    pub fn for_each_sample(&self, t_a: f64, t_b: f64, mut f: impl FnMut(f64, &[f64])) {
        let nc = self.channels;
        let mut t = self.next_breakpoint(t_a);
        let (_, mut offset) = self.fold(t_a);
        let n = self.times.len();
        let mut i = self.locate(t - offset).saturating_sub(1);
        while t < t_b {
            f(t, &self.values[i * nc..(i + 1) * nc]);
            i += 1;
            if i == n {
                if !self.repeat {
                    return;
                }
                i = 0;
                offset += self.period();
            }
            t = self.times[i] + offset;
        }
    }

    /// The first sample time strictly after t (∞ past the end of a non-repeating record).
    pub fn next_breakpoint(&self, t: f64) -> f64 {
        let (tf, offset) = self.fold(t);
        let mut i = self.locate(tf);
        // Folding rounds: step on until the breakpoint lies strictly after t in unfolded time.
        loop {
            let candidate = if i < self.times.len() {
                self.times[i] + offset
            } else if let (true, Some(&ti)) = (self.repeat, self.times.get(i - self.times.len())) {
                ti + self.period() + offset
            } else {
                return f64::INFINITY;
            };
            if candidate > t {
                return candidate;
            }
            i += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::modal::{default_data, DEFAULT_LAYOUT};

    fn surface() -> Surface {
        DEFAULT_LAYOUT.surface()
    }

    #[test]
    fn uniform_file_pressure_projects_like_a_hand_sum() {
        let data = default_data();
        let proj = Projection::new(&data, 6, surface().width);
        // A uniform 100 Pa on the left part only, at CFD points on a 6 × 10 grid.
        let mut text = String::from("time");
        let pts: Vec<(f64, f64)> = (0..60)
            .map(|j| (0.02 + 0.04 * (j % 6) as f64, 0.175 + 0.35 * (j / 6) as f64))
            .collect();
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
            let expected: f64 = data
                .points
                .iter()
                .map(|p| -p.phi[i] * p.area * 100.0)
                .sum::<f64>()
                / data.modes[i].modal_mass_kg;
            assert!(
                (out[i] - expected).abs() < 1e-9 * expected.abs().max(1.0),
                "mode {i}: {} vs {expected}",
                out[i]
            );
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
        let rec =
            PressureRecord::parse("time,a\nside,left\ns_m,0.1\nh_m,1\n0,0\n1,10\n2,0\n", "p.csv").unwrap();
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
    fn clones_share_the_samples() {
        let data = default_data();
        let proj = Projection::new(&data, 1, 0.24);
        let rec = PressureRecord::parse(
            "time,a\nside,left\ns_m,0.1\nh_m,1\n0,0\n1e-3,10\n3e-3,0\n",
            "p.csv",
        )
        .unwrap();
        let load = SampledLoad::from_record(&rec, &data, &proj, surface(), false, "p.csv").unwrap();
        let copy = load.clone();
        assert!(Arc::ptr_eq(&load.values, &copy.values) && Arc::ptr_eq(&load.times, &copy.times));
        // The shortest interval is computed once, as the scan over the samples gave it.
        assert_eq!(load.sample_interval(), Some(1e-3));
    }

    #[test]
    fn breakpoints_of_a_repeated_record_always_advance() {
        let data = default_data();
        let proj = Projection::new(&data, 1, 0.24);
        let mut text = String::from("time,a\nside,left\ns_m,0.1\nh_m,1\n");
        for n in 0..10_000 {
            text.push_str(&format!("{},{}\n", n as f64 * 5e-5, n % 7));
        }
        let rec = PressureRecord::parse(&text, "p.csv").unwrap();
        let load = SampledLoad::from_record(&rec, &data, &proj, surface(), true, "p.csv").unwrap();
        let (mut t, mut count) = (0.0, 0);
        while t < 6.0 {
            let next = load.next_breakpoint(t);
            assert!(next > t && next - t < 5.0001e-5, "t = {t}: next {next}");
            t = next;
            count += 1;
        }
        assert_eq!(count, 120_000);
    }

    /// Equally spaced samples (decimal times n·5e-5) take locate's uniform fast path with dt = span/(n−1),
    /// one sample moved by 1e-6·dt does not, and both locate like the partition point (the definition).
    #[test]
    fn equally_spaced_samples_are_recognised_as_uniform() {
        let data = default_data();
        let proj = Projection::new(&data, 1, 0.24);
        let record = |shift: f64| {
            let mut text = String::from("time,a\nside,left\ns_m,0.1\nh_m,1\n");
            for n in 0..2000 {
                let t = n as f64 * 5e-5 + if n == 700 { shift * 5e-5 } else { 0.0 };
                text.push_str(&format!("{t},{}\n", n % 3));
            }
            let rec = PressureRecord::parse(&text, "p.csv").unwrap();
            SampledLoad::from_record(&rec, &data, &proj, surface(), false, "p.csv").unwrap()
        };
        let uniform = record(0.0);
        // Equally spaced samples are uniform, dt = span/(n − 1) = 1999·5e-5/1999 up to the rounding
        // of the decimal times.
        let dt = uniform.uniform_dt.unwrap();
        assert!((dt - 5e-5).abs() < 1e-18, "dt = {dt:e}");
        assert_eq!(
            record(1e-6).uniform_dt,
            None,
            "one sample off the grid by 1e-6·dt"
        );
        for load in [uniform, record(1e-6)] {
            for m in -3..8003 {
                let t = m as f64 * 1.25e-5;
                let expected = load.times.partition_point(|&x| x <= t);
                assert_eq!(load.locate(t), expected, "t = {t}");
            }
        }
    }
}
