//! The exact integrator's walk over a communication step (issue 12): the recurrence of
//! [`dynamics::sdof::ExactBank`] for both parts' modes side by side, stepped from load sample to
//! load sample without a call per sample.
//!
//! The lanes are the load channels (per side n modes and the reaction channel, whose lane has zero
//! coefficients and is never read), so a sample row enters the recurrence as it is. Per mode,
//! y' = Φ₁₁y + Φ₁₂v + c₀f₀ + c₁f₁ and v' = Φ₂₁y + Φ₂₂v + d₀f₀ + d₁f₁, summed left to right as
//! `ExactBank::step` sums them: the same bits (tested below).

use dynamics::sdof::{ExactBank, Oscillator};
use serde::{Deserialize, Serialize};

use crate::forcing::Forcing;
use crate::variables::MAX_MODES;

/// Lanes: the load channels of both parts (2·(MAX_MODES + 1) = 26), rounded up to whole vectors.
const LANES: usize = 28;

/// One value per load channel of both parts.
type Lanes = [f64; LANES];

/// `ExactBank::new(osc, h)`'s coefficients, one array per coefficient over the lanes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(crate) struct ExactLanes {
    /// Step length, s.
    pub(crate) h: f64,
    /// Φ₁₁, Φ₁₂, Φ₂₁, Φ₂₂, c₀, c₁, d₀, d₁ per lane (zero in the reaction lanes and beyond 2·(n + 1)).
    k: [Lanes; 8],
}

impl ExactLanes {
    /// The coefficients of `ExactBank::new(osc, h)`, read off its `step` with unit inputs: each
    /// output is then one coefficient times 1 plus zeros, so the coefficient itself.
    pub(crate) fn new(osc: &[Oscillator], h: f64) -> Self {
        let bank = ExactBank::new(osc, h);
        let n = osc.len().min(MAX_MODES);
        let mut k = [[0.0; LANES]; 8];
        for i in 0..n {
            // Unit y, unit v, unit f₀, unit f₁ in mode i: (y', v') = (k[c], k[c + 2]) for the
            // coefficient pairs (Φ₁₁, Φ₂₁), (Φ₁₂, Φ₂₂), (c₀, d₀), (c₁, d₁).
            for (probe, (cy, cv)) in [(0, 2), (1, 3), (4, 6), (5, 7)].into_iter().enumerate() {
                let unit = |p: usize| {
                    let mut e = vec![0.0; n];
                    if p == probe {
                        e[i] = 1.0;
                    }
                    e
                };
                let (mut y, mut v) = (unit(0), unit(1));
                bank.step(&mut y, &mut v, &unit(2), &unit(3));
                for side in 0..2 {
                    k[cy][side * (n + 1) + i] = y[i];
                    k[cv][side * (n + 1) + i] = v[i];
                }
            }
        }
        Self { h, k }
    }

    /// Advance the first L lanes of (y, v) by h under loads varying linearly from f0 to f1; f0
    /// becomes f1.
    #[inline(always)]
    fn step<const L: usize>(&self, y: &mut Lanes, v: &mut Lanes, f0: &mut Lanes, f1: &Lanes) {
        let [p11, p12, p21, p22, c0, c1, d0, d1] = &self.k;
        for l in 0..L.min(LANES) {
            let (yl, vl, g0, g1) = (y[l], v[l], f0[l], f1[l]);
            y[l] = p11[l] * yl + p12[l] * vl + c0[l] * g0 + c1[l] * g1;
            v[l] = p21[l] * yl + p22[l] * vl + d0[l] * g0 + d1[l] * g1;
            f0[l] = g1;
        }
    }
}

/// The cached coefficients for step h (first within 1e-9 relative), else new ones (at most 8 kept,
/// the oldest dropped first).
#[inline(always)]
fn lanes_for<'a>(cache: &'a mut Vec<ExactLanes>, osc: &[Oscillator], h: f64) -> &'a ExactLanes {
    let idx = match cache.iter().position(|b| (b.h - h).abs() <= 1e-9 * h) {
        Some(i) => i,
        None => {
            if cache.len() >= 8 {
                cache.remove(0);
            }
            cache.push(ExactLanes::new(osc, h));
            cache.len() - 1
        }
    };
    &cache[idx]
}

/// The modal state in lanes and the loads at the start of the current internal step.
struct Walk<'a> {
    cache: &'a mut Vec<ExactLanes>,
    osc: &'a [Oscillator],
    y: Lanes,
    v: Lanes,
    /// Loads at `tau`.
    f0: Lanes,
    tau: f64,
    steps: u64,
}

impl Walk<'_> {
    /// One exact step of the first L lanes from tau to `to` with the loads f0 → f1 (skipped when
    /// shorter than round-off).
    #[inline(always)]
    fn advance<const L: usize>(&mut self, to: f64, f1: &Lanes) {
        let h = to - self.tau;
        if h > 1e-12 * to.abs().max(1.0) {
            let bank = lanes_for(self.cache, self.osc, h);
            bank.step::<L>(&mut self.y, &mut self.v, &mut self.f0, f1);
            self.steps += 1;
        } else {
            self.f0 = *f1;
        }
        self.tau = to;
    }
}

/// Advance the state x (per side y_1…y_n, ẏ_1…ẏ_n) exactly from t to t_end under `forcing`, an
/// internal step between consecutive load samples (the loads are linear in between); returns the
/// internal steps taken.
pub(crate) fn advance(
    cache: &mut Vec<ExactLanes>,
    forcing: &Forcing,
    x: &mut [f64],
    t: f64,
    t_end: f64,
) -> u64 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above), the only requirement of advance_avx2.
        return unsafe { advance_avx2(cache, forcing, x, t, t_end) };
    }
    advance_lanes(cache, forcing, x, t, t_end)
}

/// [`advance`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn advance_avx2(cache: &mut Vec<ExactLanes>, forcing: &Forcing, x: &mut [f64], t: f64, t_end: f64) -> u64 {
    advance_lanes(cache, forcing, x, t, t_end)
}

/// [`advance`] with the recurrence over 16 lanes (up to 7 modes) or all.
#[inline(always)]
fn advance_lanes(cache: &mut Vec<ExactLanes>, forcing: &Forcing, x: &mut [f64], t: f64, t_end: f64) -> u64 {
    if 2 * (forcing.osc.len() + 1) <= 16 {
        walk::<16>(cache, forcing, x, t, t_end)
    } else {
        walk::<LANES>(cache, forcing, x, t, t_end)
    }
}

/// [`advance`] stepping the first L lanes.
#[inline(always)]
fn walk<const L: usize>(
    cache: &mut Vec<ExactLanes>,
    forcing: &Forcing,
    x: &mut [f64],
    t: f64,
    t_end: f64,
) -> u64 {
    let osc = forcing.osc;
    let n = osc.len().min(MAX_MODES);
    let nc = n + 1;
    let mut walk = Walk {
        cache,
        osc,
        y: [0.0; LANES],
        v: [0.0; LANES],
        f0: [0.0; LANES],
        tau: t,
        steps: 0,
    };
    for (side, xs) in x.chunks_exact((2 * n).max(1)).take(2).enumerate() {
        walk.y[side * nc..side * nc + n].copy_from_slice(&xs[..n]);
        walk.v[side * nc..side * nc + n].copy_from_slice(&xs[n..]);
    }
    let mut all = [0.0; LANES];
    forcing.loads(t, &mut all[..2 * nc]);
    walk.f0 = all;
    let m = 2 * nc;
    let (held, q_dyn) = (&forcing.held[..m], forcing.q_dyn);
    let mut f1 = [0.0; LANES];
    // Walk the samples of the one time-varying source directly; merge breakpoints when both.
    match (forcing.synthetic, forcing.file) {
        (Some(syn), None) => {
            for (ts, row) in syn.samples_between(t, t_end) {
                for ((f, h), r) in f1[..m].iter_mut().zip(held).zip(row) {
                    *f = h + q_dyn * r;
                }
                walk.advance::<L>(ts, &f1);
            }
        }
        (None, Some(file)) => file.for_each_sample(t, t_end, |ts, row| {
            for ((f, h), r) in f1[..m].iter_mut().zip(held).zip(row) {
                *f = h + r;
            }
            walk.advance::<L>(ts, &f1);
        }),
        (syn, file) => loop {
            let tau = walk.tau;
            let next = syn
                .map_or(f64::INFINITY, |s| s.next_breakpoint(tau))
                .min(file.map_or(f64::INFINITY, |f| f.next_breakpoint(tau)));
            if next >= t_end {
                break;
            }
            forcing.loads(next, &mut all[..m]);
            walk.advance::<L>(next, &all);
        },
    }
    forcing.loads(t_end, &mut all[..m]);
    walk.advance::<L>(t_end, &all);
    for (side, xs) in x.chunks_exact_mut((2 * n).max(1)).take(2).enumerate() {
        xs[..n].copy_from_slice(&walk.y[side * nc..side * nc + n]);
        xs[n..].copy_from_slice(&walk.v[side * nc..side * nc + n]);
    }
    walk.steps
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::load::{Projection, SyntheticLoad, SyntheticSpec};
    use crate::modal::{default_data, DEFAULT_LAYOUT};

    fn oscillators(n: usize) -> Vec<Oscillator> {
        default_data().modes[..n]
            .iter()
            .map(|m| Oscillator {
                omega: m.omega(),
                zeta: m.damping_ratio,
            })
            .collect()
    }

    /// The lanes step like `ExactBank::step` on each part, to the bit, for 1 to 12 modes and step
    /// lengths from the load's 5e-5 s to 0.02 s, with states and loads of many magnitudes and signs.
    #[test]
    fn lanes_step_like_the_exact_bank_to_the_bit() {
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut rand = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 10f64.powi((seed % 9) as i32 - 4)
        };
        for n in 1..=MAX_MODES {
            let osc = oscillators(n.min(default_data().modes.len()));
            let n = osc.len();
            for h in [5e-5, 1.3e-4, 1e-3, 0.02] {
                let bank = ExactBank::new(&osc, h);
                let lanes = ExactLanes::new(&osc, h);
                let nc = n + 1;
                let (mut y, mut v) = ([0.0; LANES], [0.0; LANES]);
                let mut want: Vec<(Vec<f64>, Vec<f64>)> = vec![(vec![0.0; n], vec![0.0; n]); 2];
                for _ in 0..200 {
                    let (mut f0, mut f1) = ([0.0; LANES], [0.0; LANES]);
                    for l in 0..2 * nc {
                        (f0[l], f1[l]) = (rand(), rand());
                    }
                    for (side, (wy, wv)) in want.iter_mut().enumerate() {
                        let s = side * nc..side * nc + n;
                        bank.step(wy, wv, &f0[s.clone()], &f1[s]);
                    }
                    let mut f = f0;
                    lanes.step::<LANES>(&mut y, &mut v, &mut f, &f1);
                    assert_eq!(f, f1);
                    for (side, (wy, wv)) in want.iter().enumerate() {
                        for i in 0..n {
                            assert_eq!(y[side * nc + i].to_bits(), wy[i].to_bits(), "n {n}, h {h}");
                            assert_eq!(v[side * nc + i].to_bits(), wv[i].to_bits(), "n {n}, h {h}");
                        }
                        // The reaction lanes stay at rest.
                        assert_eq!((y[side * nc + n], v[side * nc + n]), (0.0, 0.0));
                    }
                }
                assert!((0..2 * nc).all(|l| (y[l] != 0.0) == (l % nc != n)));
            }
        }
    }

    /// The walk as the model stepped before (a closure per load sample from
    /// `SyntheticLoad::for_each_sample`, `ExactBank::step` per part, the loads held + q·row over all
    /// channels): the same states and internal step counts, to the bit, over 300 communication
    /// steps of 1 ms and of 0.37 ms with the held constants changing every step.
    #[test]
    fn the_walk_is_the_per_sample_exact_bank_steps_to_the_bit() {
        for n in [6, 9] {
            walk_against_the_exact_bank(n);
        }
    }

    fn walk_against_the_exact_bank(n: usize) {
        let data = default_data();
        let nc = n + 1;
        let proj = Projection::new(&data, n, DEFAULT_LAYOUT.width);
        let surface = DEFAULT_LAYOUT.surface();
        let spec = SyntheticSpec {
            dt: 5e-5,
            seed: 7,
            position: 2,
            scale: 1.0,
            t0: 0.0,
        };
        let osc = oscillators(n);
        for h_comm in [1e-3, 3.7e-4] {
            let mut s = SyntheticLoad::new(spec, &data, &proj, surface).unwrap();
            let (mut x, mut x_ref) = (vec![0.0; 4 * n], vec![0.0; 4 * n]);
            let (mut x_portable, mut cache_portable) = (x.clone(), Vec::new());
            let (mut cache, mut banks) = (Vec::new(), Vec::<ExactBank>::new());
            let mut t = 0.0;
            for m in 0..300 {
                let t_end = (m + 1) as f64 * h_comm;
                s.trim(t);
                s.ensure(t_end + 1e-4);
                let held: Vec<f64> = (0..2 * nc).map(|c| ((m * 7 + c) % 5) as f64 - 2.0).collect();
                let forcing = Forcing {
                    osc: &osc,
                    held: &held,
                    q_dyn: 1890.0,
                    synthetic: Some(&s),
                    file: None,
                };
                let steps = advance(&mut cache, &forcing, &mut x, t, t_end);
                // Compiled without AVX2 (what `advance` runs on a CPU without it).
                advance_lanes(&mut cache_portable, &forcing, &mut x_portable, t, t_end);
                assert_eq!(x_portable, x);
                // The previous algorithm.
                let (mut f0, mut f1) = (vec![0.0; 2 * nc], vec![0.0; 2 * nc]);
                let mut tau = t;
                let mut steps_ref = 0;
                forcing.loads(tau, &mut f0);
                let mut step = |tau: &mut f64, to: f64, f0: &mut Vec<f64>, f1: &mut Vec<f64>| {
                    let h = to - *tau;
                    if h > 1e-12 * to.abs().max(1.0) {
                        let i = match banks.iter().position(|b| (b.h - h).abs() <= 1e-9 * h) {
                            Some(i) => i,
                            None => {
                                banks.push(ExactBank::new(&osc, h));
                                banks.len() - 1
                            }
                        };
                        for (side, xs) in x_ref.chunks_exact_mut(2 * n).enumerate() {
                            let (ys, vs) = xs.split_at_mut(n);
                            let ch = side * nc..side * nc + n;
                            banks[i].step(ys, vs, &f0[ch.clone()], &f1[ch]);
                        }
                        steps_ref += 1;
                    }
                    std::mem::swap(f0, f1);
                    *tau = to;
                };
                s.for_each_sample(tau, t_end, |ts, row| {
                    for ((o, h), r) in f1.iter_mut().zip(&held).zip(row) {
                        *o = h + 1890.0 * r;
                    }
                    step(&mut tau, ts, &mut f0, &mut f1);
                });
                forcing.loads(t_end, &mut f1);
                step(&mut tau, t_end, &mut f0, &mut f1);
                assert_eq!(steps, steps_ref, "step {m}");
                assert!(banks.len() <= 8);
                for (a, b) in x.iter().zip(&x_ref) {
                    assert_eq!(a.to_bits(), b.to_bits(), "h {h_comm}, step {m}");
                }
                t = t_end;
            }
            assert!(x.iter().all(|v| *v != 0.0));
        }
    }
}
