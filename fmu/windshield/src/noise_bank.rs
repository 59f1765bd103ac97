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
        let mut discard = [0.0; LANES];
        for _ in 0..warm_up {
            bank.sample(&mut discard);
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
            let result = s0[l].wrapping_add(s3[l]).rotate_left(23).wrapping_add(s0[l]);
            let t = s1[l] << 17;
            s2[l] ^= s0[l];
            s3[l] ^= s1[l];
            s1[l] ^= s2[l];
            s0[l] ^= s3[l];
            s2[l] ^= t;
            s3[l] = s3[l].rotate_left(45);
            bits[l] = result >> 11;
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
