//! The synthetic aerodynamic load (ASSUMED model, not CFD; resources/modal/README.md): 12
//! band-limited processes at the seed's CFD sampling mixed into the modal load channels.

use serde::{Deserialize, Serialize};

use crate::load::Projection;
use crate::mapping::Surface;
use crate::modal::ModalData;
use crate::noise_bank::{NoiseBank, LANES};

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
    /// Channels of both sides.
    channels: usize,
    /// Mean channel values per side, zero beyond the channels.
    mean: [[f64; MIX_WIDTH]; 2],
    /// Per side and process that process's coefficient in each channel of the side (each side's
    /// channels use that side's processes), zero beyond the channels.
    coef: [[[f64; MIX_WIDTH]; PROCESSES]; 2],
    /// Per side: 1 common + SYNTHETIC_BANDS processes (`dynamics::noise::BandLimitedNoise`'s).
    noise: NoiseBank,
    /// Grid index of the first sample kept.
    first: u64,
    /// Samples × channels, row-major; `offset` values at the front are already dropped.
    buffer: Vec<f64>,
    offset: usize,
}

const PROCESSES: usize = 1 + SYNTHETIC_BANDS;
/// Most channels per side (MAX_MODES + 1 = 13 modes and reaction, rounded up to whole vectors).
const MIX_WIDTH: usize = 16;
const _: () = assert!(LANES == 2 * PROCESSES);

/// A [`SyntheticLoad`]'s samples with the bookkeeping of [`SyntheticLoad::bracket`] done once.
#[derive(Clone, Copy, Debug)]
pub struct SyntheticView<'a> {
    t0: f64,
    dt: f64,
    /// Grid index of samples[0].
    first: u64,
    /// Largest grid index a bracket may start at.
    last: u64,
    samples: &'a [f64],
    channels: usize,
}

impl<'a> SyntheticView<'a> {
    /// [`SyntheticLoad::bracket`] at t: the same samples and the same fraction u.
    #[inline]
    pub fn bracket(&self, t: f64) -> (&'a [f64], &'a [f64], f64) {
        let nc = self.channels;
        let x = (t - self.t0) / self.dt;
        let j = (x as u64).clamp(self.first, self.last);
        let u = (x - j as f64).clamp(0.0, 1.0);
        let a = (j - self.first) as usize * nc;
        let (va, vb) = self.samples[a..a + 2 * nc].split_at(nc);
        (va, vb, u)
    }
}

/// The samples of [`SyntheticLoad::samples_between`]: (time, all channels) of grid indices j, j + 1, … while
/// the time t0 + j·dt lies before t_b and the next sample exists.
#[derive(Clone, Debug)]
pub struct Samples<'a> {
    t0: f64,
    dt: f64,
    /// Time of sample j.
    t: f64,
    j: u64,
    t_b: f64,
    /// Grid index of rows[0].
    first: u64,
    /// One past the last grid index kept.
    end: u64,
    rows: &'a [f64],
    channels: usize,
}

impl<'a> Iterator for Samples<'a> {
    type Item = (f64, &'a [f64]);

    #[inline]
    fn next(&mut self) -> Option<Self::Item> {
        if !(self.t < self.t_b && self.j >= self.first && self.j + 1 < self.end) {
            return None;
        }
        let a = (self.j - self.first) as usize * self.channels;
        let row = self.rows.get(a..a + self.channels)?;
        let t = self.t;
        self.j += 1;
        self.t = self.t0 + self.j as f64 * self.dt;
        Some((t, row))
    }
}

impl SyntheticLoad {
    /// Build the generator for the given modal data and surface.
    pub fn new(
        spec: SyntheticSpec,
        data: &ModalData,
        proj: &Projection,
        surface: Surface,
    ) -> Result<Self, String> {
        let nc = proj.channels();
        if nc > MIX_WIDTH {
            return Err(format!(
                "the synthetic load takes at most {} modes, got {}",
                MIX_WIDTH - 1,
                proj.n_modes
            ));
        }
        let intensity = spec.scale * position_factor(spec.position);
        let mut mean = [[0.0; MIX_WIDTH]; 2];
        let mut coef = [[[0.0; MIX_WIDTH]; PROCESSES]; 2];
        let w = std::f64::consts::FRAC_1_SQRT_2;
        for si in 0..2 {
            for (k, p) in data.points.iter().enumerate() {
                let eta = (p.h / surface.height).clamp(0.0, 1.0);
                let band = ((eta * SYNTHETIC_BANDS as f64) as usize).min(SYNTHETIC_BANDS - 1);
                // F_k = −S_k·p_k (outer-minus-inner pressure pushes inwards), per unit q.
                let f_mean = -p.area * cp_mean(eta);
                let f_fluct = -p.area * cp_rms(eta) * intensity;
                for (c, row) in proj.rows.iter().enumerate() {
                    mean[si][c] += row[k] * f_mean;
                    coef[si][0][c] += row[k] * f_fluct * w;
                    coef[si][1 + band][c] += row[k] * f_fluct * w;
                }
            }
        }
        let seeds = std::array::from_fn(|r| {
            splitmix(splitmix(splitmix(spec.seed) ^ spec.position as u64) ^ r as u64)
        });
        let noise = NoiseBank::new(SYNTHETIC_BAND.0, SYNTHETIC_BAND.1, spec.dt, seeds)?;
        Ok(Self {
            t0: spec.t0,
            dt: spec.dt,
            channels: 2 * nc,
            mean,
            coef,
            noise,
            first: 0,
            buffer: Vec::new(),
            offset: 0,
        })
    }

    fn index(&self, t: f64) -> u64 {
        ((t - self.t0) / self.dt).floor().max(0.0) as u64
    }

    fn samples(&self) -> u64 {
        ((self.buffer.len() - self.offset) / self.channels) as u64
    }

    /// Generate samples so that every t ≤ `t_max` can be interpolated.
    pub fn ensure(&mut self, t_max: f64) {
        let Some(start) = self.grow(t_max) else {
            return;
        };
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above), the only requirement of rows_avx2.
            unsafe { self.rows_avx2(start) };
            return;
        }
        self.rows(start);
    }

    /// Room for the rows up to `t_max` at the buffer's end; where they start (None: none needed).
    fn grow(&mut self, t_max: f64) -> Option<usize> {
        let need = self.index(t_max) + 2;
        let have = self.first + self.samples();
        if need < have {
            return None;
        }
        let count = (need + 1 - have) as usize;
        let start = self.buffer.len();
        self.buffer.resize(start + count * self.channels, 0.0);
        Some(start)
    }

    /// [`SyntheticLoad::rows`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn rows_avx2(&mut self, start: usize) {
        self.rows(start);
    }

    /// The rows of the buffer from `start` on: the processes in blocks (one call per block), then
    /// each row by [`SyntheticLoad::mix`] at the narrowest width holding a side's channels.
    #[inline(always)]
    fn rows(&mut self, start: usize) {
        let nc = self.channels.max(1);
        let Self {
            noise,
            mean,
            coef,
            buffer,
            ..
        } = self;
        let rest = &mut buffer[start..];
        // Small blocks: zeroing the block costs more than the calls it saves beyond 8 rows.
        let mut block = [[0.0; LANES]; 8];
        let mut at = 0;
        while at + nc <= rest.len() {
            let etas = &mut block[..((rest.len() - at) / nc).min(8)];
            noise.fill(etas);
            let out = &mut rest[at..];
            match nc / 2 {
                0..=4 => Self::mix_rows::<4>(mean, coef, etas, nc, out),
                5..=8 => Self::mix_rows::<8>(mean, coef, etas, nc, out),
                _ => Self::mix_rows::<MIX_WIDTH>(mean, coef, etas, nc, out),
            }
            at += etas.len() * nc;
        }
    }

    /// [`SyntheticLoad::mix`] for the rows of `nc` channels at the start of `out`, one per sample
    /// of the processes; `out` runs on to the buffer's end.
    #[inline(always)]
    fn mix_rows<const W: usize>(
        mean: &[[f64; MIX_WIDTH]; 2],
        coef: &[[[f64; MIX_WIDTH]; PROCESSES]; 2],
        etas: &[[f64; LANES]],
        nc: usize,
        out: &mut [f64],
    ) {
        for (r, eta) in etas.iter().enumerate() {
            Self::mix::<W>(mean, coef, eta, nc, &mut out[r * nc..]);
        }
    }

    /// One row of `nc` channels at the start of `out` from one sample of the processes: per
    /// channel v = mean + c_0·η_0 + c_1·η_1 + … in that order (each side's channels with that
    /// side's processes), W channels of a side at once. A side is stored as all W lanes where the
    /// buffer has room (the lanes past the side's channels land on values written after it, so
    /// a fixed-size store replaces a call to memcpy); the buffer's last side as its channels.
    #[inline(always)]
    fn mix<const W: usize>(
        mean: &[[f64; MIX_WIDTH]; 2],
        coef: &[[[f64; MIX_WIDTH]; PROCESSES]; 2],
        eta: &[f64; LANES],
        nc: usize,
        out: &mut [f64],
    ) {
        let per_side = (nc / 2).min(W);
        for (side, x) in eta.chunks_exact(PROCESSES).enumerate() {
            let mut v: [f64; W] = std::array::from_fn(|c| mean[side][c]);
            for (c, &x) in coef[side].iter().zip(x) {
                for j in 0..W {
                    v[j] += c[j] * x;
                }
            }
            let o = side * per_side;
            match out
                .get_mut(o..o + W)
                .and_then(|d| <&mut [f64; W]>::try_from(d).ok())
            {
                Some(lanes) => *lanes = v,
                None => {
                    for (o, v) in out[o..o + per_side].iter_mut().zip(v) {
                        *o = v;
                    }
                }
            }
        }
    }

    /// Drop samples no longer needed for times ≥ t.
    pub fn trim(&mut self, t: f64) {
        let keep_from = self.index(t).saturating_sub(1).min(self.first + self.samples());
        if keep_from > self.first {
            self.offset += (keep_from - self.first) as usize * self.channels;
            self.first = keep_from;
        }
        // Compact once the dropped part dominates, so trimming costs O(1) amortised and the buffer
        // (which every FMU-state snapshot copies) stays within twice the samples still needed.
        if self.offset * 2 > self.buffer.len() {
            self.buffer.drain(..self.offset);
            self.offset = 0;
        }
    }

    /// Add `scale` × the history at t into `out` (t must be covered by [`SyntheticLoad::ensure`]).
    pub fn add_to(&self, t: f64, scale: f64, out: &mut [f64]) {
        if let Some((va, vb, u)) = self.bracket(t) {
            for ((o, a), b) in out.iter_mut().zip(va).zip(vb) {
                *o += scale * (a + u * (b - a));
            }
        }
    }

    /// The samples bracketing t (all channels) and the fraction u ∈ [0, 1] of the way from the first
    /// to the second; None before two samples exist. The history at t is `a + u·(b − a)`.
    #[inline]
    pub fn bracket(&self, t: f64) -> Option<(&[f64], &[f64], f64)> {
        let nc = self.channels;
        let available = self.samples();
        if available < 2 {
            return None;
        }
        let x = (t - self.t0) / self.dt;
        // `x as u64` is ⌊x⌋ for x ≥ 0 and 0 for x < 0 or NaN (saturating): ⌊x⌋.max(0) without the
        // libm call.
        let j = (x as u64).clamp(self.first, self.first + available - 2);
        let u = (x - j as f64).clamp(0.0, 1.0);
        let a = self.offset + (j - self.first) as usize * nc;
        let ab = self.buffer.get(a..a + 2 * nc)?;
        let (va, vb) = ab.split_at(nc);
        Some((va, vb, u))
    }

    /// The samples as they stand, for many [`SyntheticView::bracket`] calls while the buffer does
    /// not change (one rk45 communication step); None before two samples exist.
    pub fn view(&self) -> Option<SyntheticView<'_>> {
        let available = self.samples();
        (available >= 2).then(|| SyntheticView {
            t0: self.t0,
            dt: self.dt,
            first: self.first,
            last: self.first + available - 2,
            samples: &self.buffer[self.offset..],
            channels: self.channels,
        })
    }

    /// The samples strictly between t_a and t_b (covered by `ensure`) with their times, in time
    /// order: those [`SyntheticLoad::for_each_sample`] visits.
    pub fn samples_between(&self, t_a: f64, t_b: f64) -> Samples<'_> {
        let t = self.next_breakpoint(t_a);
        Samples {
            t0: self.t0,
            dt: self.dt,
            t,
            j: ((t - self.t0) / self.dt).round() as u64,
            t_b,
            first: self.first,
            end: self.first + self.samples(),
            rows: &self.buffer[self.offset..],
            channels: self.channels,
        }
    }

    /// Call `f(time, row)` for every sample strictly between t_a and t_b (covered by `ensure`).
    pub fn for_each_sample(&self, t_a: f64, t_b: f64, mut f: impl FnMut(f64, &[f64])) {
        let nc = self.channels;
        let mut t = self.next_breakpoint(t_a);
        let mut j = ((t - self.t0) / self.dt).round() as u64;
        while t < t_b && j >= self.first && j + 1 < self.first + self.samples() {
            let a = self.offset + (j - self.first) as usize * nc;
            f(t, &self.buffer[a..a + nc]);
            j += 1;
            t = self.t0 + j as f64 * self.dt;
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
        DEFAULT_LAYOUT.surface()
    }
    /// The rows are the previous algorithm's (coefficients per channel and process built point by
    /// point, each channel summed mean + c_0·η_0 + … + c_5·η_5 from the same process samples), to
    /// the bit, for 1, 3, 6 and 12 modes, at both gangway intensities.
    #[test]
    fn rows_are_the_channel_sums_of_the_processes_to_the_bit() {
        let data = default_data();
        for (n, position) in [(1, 1), (3, 2), (6, 1), (6, 3), (12, 2)] {
            let n = n.min(data.modes.len());
            let proj = Projection::new(&data, n, surface().width);
            let spec = SyntheticSpec {
                dt: 5e-5,
                seed: 11,
                position,
                scale: 1.0,
                t0: 0.0,
            };
            let mut s = SyntheticLoad::new(spec, &data, &proj, surface()).unwrap();
            let mut noise = s.noise.clone();
            // Compiled without AVX2 (what `ensure` runs on a CPU without it): the same rows.
            let mut portable = s.clone();
            if let Some(start) = portable.grow(0.1) {
                portable.rows(start);
            }
            // The previous construction and sum.
            let nc = proj.channels();
            let intensity = position_factor(position);
            let (mut mean, mut coef) = (vec![0.0; 2 * nc], vec![0.0; 2 * nc * PROCESSES]);
            let w = std::f64::consts::FRAC_1_SQRT_2;
            for si in 0..2 {
                for (k, p) in data.points.iter().enumerate() {
                    let eta = (p.h / surface().height).clamp(0.0, 1.0);
                    let band = ((eta * SYNTHETIC_BANDS as f64) as usize).min(SYNTHETIC_BANDS - 1);
                    let (f_mean, f_fluct) = (-p.area * cp_mean(eta), -p.area * cp_rms(eta) * intensity);
                    for (c, row) in proj.rows.iter().enumerate() {
                        let ch = si * nc + c;
                        mean[ch] += row[k] * f_mean;
                        coef[ch * PROCESSES] += row[k] * f_fluct * w;
                        coef[ch * PROCESSES + 1 + band] += row[k] * f_fluct * w;
                    }
                }
            }
            // Grown in two parts (the first part's last row ends the buffer then): the same rows.
            s.ensure(0.037);
            s.ensure(0.1);
            let mut x = [0.0; LANES];
            for j in 0..s.samples() as usize {
                noise.sample(&mut x);
                let row = &s.buffer[s.offset + j * 2 * nc..][..2 * nc];
                for ch in 0..2 * nc {
                    let side = ch / nc;
                    let mut v = mean[ch];
                    for r in 0..PROCESSES {
                        v += coef[ch * PROCESSES + r] * x[side * PROCESSES + r];
                    }
                    assert_eq!(row[ch].to_bits(), v.to_bits(), "n {n}, sample {j}, channel {ch}");
                }
            }
            assert_eq!(s.samples(), 2003);
            assert_eq!(portable, s);
        }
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
