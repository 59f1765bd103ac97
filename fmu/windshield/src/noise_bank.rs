//! The synthetic load's band-limited processes, all stepped together (issue 12).
//!
//! Each lane is the process of [`dynamics::noise::BandLimitedNoise`] — xoshiro256++ seeded by
//! SplitMix64 (`rand_xoshiro`'s `seed_from_u64`), rand's uniform `f64` on [0, 1) mapped to
//! [−√3, √3), Butterworth high- and low-pass biquads, unit-variance scale, the same warm-up — by the
//! same operations, so the same samples to the bit (tested against it below). The lanes are stored
//! side by side (structure of arrays), so one sample of every lane is a few loops over `LANES`
//! values that the compiler vectorises, instead of `LANES` calls each walking its own state.

use serde::{Deserialize, Serialize};

/// Processes in the bank (per side 1 common + 5 band processes).
pub const LANES: usize = 12;

/// Biquad coefficients b0, b1, b2, a1, a2 (a0 normalised to 1), as `dynamics::noise`'s RBJ
/// Butterworth section.
fn butterworth(cutoff: f64, dt: f64, high_pass: bool) -> [f64; 5] {
    let w0 = 2.0 * std::f64::consts::PI * cutoff * dt;
    let alpha = w0.sin() / std::f64::consts::SQRT_2;
    let c = w0.cos();
    let a0 = 1.0 + alpha;
    let b = if high_pass {
        [(1.0 + c) / 2.0, -(1.0 + c), (1.0 + c) / 2.0]
    } else {
        [(1.0 - c) / 2.0, 1.0 - c, (1.0 - c) / 2.0]
    };
    [b[0] / a0, b[1] / a0, b[2] / a0, -2.0 * c / a0, (1.0 - alpha) / a0]
}

/// One biquad step y = b0 x + b1 x₁ + b2 x₂ − a1 y₁ − a2 y₂ with state [x₁, x₂, y₁, y₂].
#[inline]
fn biquad(c: &[f64; 5], x: f64, s: &mut [f64; 4]) -> f64 {
    let y = c[0] * x + c[1] * s[0] + c[2] * s[1] - c[3] * s[2] - c[4] * s[3];
    *s = [x, s[0], y, s[2]];
    y
}

/// SplitMix64's output sequence from `x` (rand_xoshiro's `SplitMix64`).
fn splitmix_next(x: &mut u64) -> u64 {
    *x = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    let mut z = *x;
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// One xoshiro256++ step of a lane's state (s0, s1, s2, s3): its next 64-bit output.
#[inline(always)]
fn xoshiro_next(s0: &mut u64, s1: &mut u64, s2: &mut u64, s3: &mut u64) -> u64 {
    let result = s0.wrapping_add(*s3).rotate_left(23).wrapping_add(*s0);
    let t = *s1 << 17;
    *s2 ^= *s0;
    *s3 ^= *s1;
    *s1 ^= *s2;
    *s0 ^= *s3;
    *s2 ^= t;
    *s3 = s3.rotate_left(45);
    result
}

/// `Xoshiro256PlusPlus::seed_from_u64(seed)`'s state: four SplitMix64 outputs (an all-zero state,
/// which SplitMix64 never gives for four outputs in a row, would be re-seeded from 0).
fn xoshiro_state(seed: u64) -> [u64; 4] {
    let mut x = seed;
    let s = [0; 4].map(|_: u64| splitmix_next(&mut x));
    if s == [0; 4] {
        return xoshiro_state(0);
    }
    s
}

/// `LANES` band-limited processes with a common band and sample interval.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseBank {
    /// xoshiro256++ state word w of every lane: `rng[w][lane]`.
    rng: [[u64; LANES]; 4],
    /// High-pass and low-pass coefficients.
    sections: [[f64; 5]; 2],
    /// Section states: `state[section][k][lane]`, k = x₁, x₂, y₁, y₂.
    state: [[[f64; LANES]; 4]; 2],
    /// Unit-variance factor.
    scale: f64,
}

impl NoiseBank {
    /// The processes `BandLimitedNoise::new(f_low, f_high, dt, ·).fork(seeds[lane])` would give,
    /// warmed up as `fork` does.
    pub fn new(f_low: f64, f_high: f64, dt: f64, seeds: [u64; LANES]) -> Result<Self, String> {
        if !(dt > 0.0 && dt.is_finite()) {
            return Err(format!("noise sample interval must be > 0 s, got {dt}"));
        }
        if !(f_low > 0.0 && f_low < f_high && f_high < 0.5 / dt) {
            return Err(format!(
                "noise band must satisfy 0 < f_low < f_high < 1/(2 dt) = {} Hz, got {f_low}–{f_high} Hz",
                0.5 / dt
            ));
        }
        let sections = [butterworth(f_low, dt, true), butterworth(f_high, dt, false)];
        // Variance of filtered unit white noise = Σ h[n]² over the impulse response.
        let mut state = [[0.0; 4]; 2];
        let mut energy = 0.0;
        let mut tail = 0.0;
        for n in 0..50_000_000usize {
            let x = if n == 0 { 1.0 } else { 0.0 };
            let hp = biquad(&sections[0], x, &mut state[0]);
            let h = biquad(&sections[1], hp, &mut state[1]);
            energy += h * h;
            tail = 0.999 * tail + h * h;
            if n > 100 && tail < 1e-16 * energy {
                break;
            }
        }
        let mut rng = [[0; LANES]; 4];
        for (lane, &seed) in seeds.iter().enumerate() {
            for (w, v) in xoshiro_state(seed).into_iter().enumerate() {
                rng[w][lane] = v;
            }
        }
        let mut bank = Self {
            rng,
            sections,
            state: [[[0.0; LANES]; 4]; 2],
            scale: 1.0 / energy.sqrt(),
        };
        // Run past the start-up transient (five time constants of the high-pass edge).
        let warm_up = (5.0 / (2.0 * std::f64::consts::PI * f_low * dt)).ceil() as usize;
        let mut discard = [[0.0; LANES]; 64];
        let mut left = warm_up;
        while left > 0 {
            let k = left.min(discard.len());
            bank.fill(&mut discard[..k]);
            left -= k;
        }
        Ok(bank)
    }

    /// The next sample of every lane.
    #[inline]
    pub fn sample(&mut self, out: &mut [f64; LANES]) {
        // xoshiro256++ next_u64, then rand's Standard f64: (v >> 11) as f64 · 2⁻⁵³.
        let [s0, s1, s2, s3] = &mut self.rng;
        let mut bits = [0u64; LANES];
        for l in 0..LANES {
            bits[l] = xoshiro_next(&mut s0[l], &mut s1[l], &mut s2[l], &mut s3[l]) >> 11;
        }
        // Coefficients in locals: the compiler reloaded them from `self` in every iteration.
        let [[h0, h1, h2, h3, h4], [l0, l1, l2, l3, l4]] = self.sections;
        let scale = self.scale;
        let [[hx1, hx2, hy1, hy2], [lx1, lx2, ly1, ly2]] = &mut self.state;
        for l in 0..LANES {
            // Uniform on [−√3, √3): zero mean, unit variance.
            let x = ((1.0 / (1u64 << 53) as f64) * exact_f64(bits[l]) - 0.5) * (2.0 * 3f64.sqrt());
            let y = h0 * x + h1 * hx1[l] + h2 * hx2[l] - h3 * hy1[l] - h4 * hy2[l];
            (hx2[l], hx1[l], hy2[l], hy1[l]) = (hx1[l], x, hy1[l], y);
            let z = l0 * y + l1 * lx1[l] + l2 * lx2[l] - l3 * ly1[l] - l4 * ly2[l];
            (lx2[l], lx1[l], ly2[l], ly1[l]) = (lx1[l], y, ly1[l], z);
            out[l] = scale * z;
        }
    }
}

impl NoiseBank {
    /// The next `out.len()` samples of every lane, `out[m][lane]`: those of as many
    /// [`NoiseBank::sample`] calls, by the same operations per lane (with AVX2 four lanes at a time
    /// over the whole block, the states in registers).
    pub fn fill(&mut self, out: &mut [[f64; LANES]]) {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above), the only requirement of fill_avx2.
            unsafe { self.fill_avx2(out) };
            return;
        }
        for row in out {
            self.sample(row);
        }
    }

    /// [`NoiseBank::fill`] compiled for AVX2.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn fill_avx2(&mut self, out: &mut [[f64; LANES]]) {
        for group in 0..LANES / 4 {
            self.fill_lanes::<4>(4 * group, out);
        }
    }

    /// Lanes first … first + W − 1 of the next `out.len()` samples, by `sample`'s operations.
    #[inline(always)]
    fn fill_lanes<const W: usize>(&mut self, first: usize, out: &mut [[f64; LANES]]) {
        let lanes = first..first + W;
        let take = |a: &[u64; LANES]| -> [u64; W] { std::array::from_fn(|j| a[first + j]) };
        let takef = |a: &[f64; LANES]| -> [f64; W] { std::array::from_fn(|j| a[first + j]) };
        let [s0, s1, s2, s3] = &self.rng;
        let (mut s0, mut s1, mut s2, mut s3) = (take(s0), take(s1), take(s2), take(s3));
        let [[h0, h1, h2, h3, h4], [l0, l1, l2, l3, l4]] = self.sections;
        let scale = self.scale;
        let [[hx1, hx2, hy1, hy2], [lx1, lx2, ly1, ly2]] = &self.state;
        let (mut hx1, mut hx2, mut hy1, mut hy2) = (takef(hx1), takef(hx2), takef(hy1), takef(hy2));
        let (mut lx1, mut lx2, mut ly1, mut ly2) = (takef(lx1), takef(lx2), takef(ly1), takef(ly2));
        for row in out.iter_mut() {
            let mut z_out = [0.0; W];
            for l in 0..W {
                let result = xoshiro_next(&mut s0[l], &mut s1[l], &mut s2[l], &mut s3[l]);
                let x = ((1.0 / (1u64 << 53) as f64) * exact_f64(result >> 11) - 0.5) * (2.0 * 3f64.sqrt());
                let y = h0 * x + h1 * hx1[l] + h2 * hx2[l] - h3 * hy1[l] - h4 * hy2[l];
                (hx2[l], hx1[l], hy2[l], hy1[l]) = (hx1[l], x, hy1[l], y);
                let z = l0 * y + l1 * lx1[l] + l2 * lx2[l] - l3 * ly1[l] - l4 * ly2[l];
                (lx2[l], lx1[l], ly2[l], ly1[l]) = (lx1[l], y, ly1[l], z);
                z_out[l] = scale * z;
            }
            row[lanes.clone()].copy_from_slice(&z_out);
        }
        for (a, v) in self.rng.iter_mut().zip([s0, s1, s2, s3]) {
            a[lanes.clone()].copy_from_slice(&v);
        }
        let [[a, b, c, d], [e, f, g, h]] = &mut self.state;
        for (a, v) in [a, b, c, d, e, f, g, h]
            .into_iter()
            .zip([hx1, hx2, hy1, hy2, lx1, lx2, ly1, ly2])
        {
            a[lanes.clone()].copy_from_slice(&v);
        }
    }
}

/// `v as f64` for v < 2⁵³ (exact), by integer and floating-point operations the compiler can
/// vectorise (SSE2 has no 64-bit integer to double conversion): the high and low 32-bit halves
/// placed in the mantissas of 2⁸⁴ and 2⁵², each offset subtracted exactly, the halves added (exact,
/// as v has at most 53 significant bits).
#[inline]
fn exact_f64(v: u64) -> f64 {
    let hi = f64::from_bits(0x4530_0000_0000_0000 | (v >> 32)) - f64::from_bits(0x4530_0000_0000_0000);
    let lo =
        f64::from_bits(0x4330_0000_0000_0000 | (v & 0xffff_ffff)) - f64::from_bits(0x4330_0000_0000_0000);
    hi + lo
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use dynamics::noise::BandLimitedNoise;

    /// Every lane gives the samples of the BandLimitedNoise fork with its seed, to the bit, for
    /// the synthetic load's band at two sample intervals and seeds that differ in few bits.
    #[test]
    fn lanes_are_the_band_limited_noise_processes_to_the_bit() {
        for (dt, base) in [(5e-5, 0u64), (2e-4, 0x9e37_79b9_7f4a_7c15)] {
            let seeds: [u64; LANES] = std::array::from_fn(|l| base ^ (l as u64) ^ ((l as u64) << 40));
            let template = BandLimitedNoise::new(1.0, 80.0, dt, 17).unwrap();
            let mut reference: Vec<BandLimitedNoise> = seeds.iter().map(|&s| template.fork(s)).collect();
            let mut bank = NoiseBank::new(1.0, 80.0, dt, seeds).unwrap();
            let mut out = [0.0; LANES];
            for n in 0..50_000 {
                bank.sample(&mut out);
                for (l, r) in reference.iter_mut().enumerate() {
                    assert_eq!(
                        out[l].to_bits(),
                        r.sample().to_bits(),
                        "dt {dt}, sample {n}, lane {l}"
                    );
                }
            }
        }
    }

    /// A block of samples is the samples one by one, to the bit, in blocks of 0 to 70 samples
    /// (with AVX2 where the CPU has it) and by the lane-group kernel compiled without AVX2.
    #[test]
    fn blocks_are_the_samples_one_by_one_to_the_bit() {
        let seeds: [u64; LANES] = std::array::from_fn(|l| 0x1234_5678 ^ ((l as u64) << 20));
        let mut one = NoiseBank::new(1.0, 80.0, 5e-5, seeds).unwrap();
        let (mut block, mut by2, mut by4) = (one.clone(), one.clone(), one.clone());
        let mut out = vec![[0.0; LANES]; 70];
        let mut want = [0.0; LANES];
        for n in 0..400 {
            let out = &mut out[..n % 71];
            block.fill(out);
            let mut portable = out.to_vec();
            for g in 0..LANES / 2 {
                by2.fill_lanes::<2>(2 * g, &mut portable);
            }
            assert_eq!(portable, out, "lane pairs");
            for g in 0..LANES / 4 {
                by4.fill_lanes::<4>(4 * g, &mut portable);
            }
            assert_eq!(portable, out, "lane quadruples");
            for row in out.iter() {
                one.sample(&mut want);
                for l in 0..LANES {
                    assert_eq!(row[l].to_bits(), want[l].to_bits(), "block {n}, lane {l}");
                }
            }
        }
        assert_eq!(block, one);
        assert_eq!((by2 == one, by4 == one), (true, true));
    }

    #[test]
    fn bad_bands_are_refused_as_band_limited_noise_refuses_them() {
        for (f_low, f_high, dt) in [
            (0.0, 10.0, 1e-3),
            (10.0, 5.0, 1e-3),
            (1.0, 600.0, 1e-3),
            (1.0, 10.0, 0.0),
        ] {
            let ours = NoiseBank::new(f_low, f_high, dt, [1; LANES]).unwrap_err();
            let theirs = BandLimitedNoise::new(f_low, f_high, dt, 1).unwrap_err();
            assert_eq!(ours, theirs);
        }
    }
}
