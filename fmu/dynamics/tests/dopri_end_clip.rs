//! `Dopri5::advance_to` ends exactly on t_end: a proposed step whose end lies within 10⁻¹²·max(|t_end|, 1)
//! of t_end — short of it or past it — is stretched or shrunk onto t_end, so the interval ends in one
//! step, with neither a sliver step after it nor an overshoot. The controller is steered there through
//! the public API: after a first `advance_to`, [`Dopri5::h_next`] is the step the next call tries
//! first, and t_end is put just beside its end.
#![allow(clippy::unwrap_used)]

use dynamics::dopri::{Dopri5, Ode, Tolerances};

/// ẏ = 1: y = t, which both embedded formulas integrate exactly, so every trial step is accepted.
struct Clock;

impl Ode for Clock {
    fn rhs(&self, _t: f64, _y: &[f64], dy: &mut [f64]) {
        dy[0] = 1.0;
    }
}

/// An integrator at t = 1 s (y = 1) and the step it proposes next.
fn at_one() -> (Dopri5, f64) {
    let tol = Tolerances {
        rtol: 1e-6,
        atol: 1e-9,
        h_max: f64::INFINITY,
    };
    let mut d = Dopri5::new(0.0, vec![0.0], tol);
    d.advance_to(&Clock, 1.0).unwrap();
    assert_eq!(d.t(), 1.0);
    let h = d.h_next();
    assert!(h > 0.1, "the exact problem lets the step grow: {h}");
    (d, h)
}

/// The proposed step would end half the clip threshold past t_end: it is shrunk onto t_end (one
/// step, t = t_end exactly, y = t_end), not taken beyond it.
#[test]
fn a_step_ending_just_past_t_end_is_shrunk_onto_it() {
    let (mut d, h) = at_one();
    let end = 1.0 + h;
    let t_end = end - 0.5e-12 * end;
    assert!(t_end < end);
    let before = d.stats().accepted;
    d.advance_to(&Clock, t_end).unwrap();
    assert_eq!(d.t(), t_end, "ends on t_end, not at {end}");
    assert_eq!(d.stats().accepted, before + 1);
    assert!((d.y()[0] - t_end).abs() < 1e-12 * t_end);
}

/// The proposed step would end half the clip threshold short of t_end: it is stretched onto t_end
/// (one step), with no sliver step of 5·10⁻¹³·t_end after it.
#[test]
fn a_step_ending_just_short_of_t_end_is_stretched_onto_it() {
    let (mut d, h) = at_one();
    let end = 1.0 + h;
    let t_end = end + 0.5e-12 * end;
    assert!(t_end > end);
    let before = d.stats().accepted;
    d.advance_to(&Clock, t_end).unwrap();
    assert_eq!(d.t(), t_end);
    assert_eq!(d.stats().accepted, before + 1, "one step, no sliver after it");
    assert!((d.y()[0] - t_end).abs() < 1e-12 * t_end);
}

/// The largest step also bounds the last step onto t_end. ẏ = 1, y(0) = 0, h_max = 0.3, to t = 1: HINIT
/// gives 10⁻⁴ (d0 = 0 ⇒ h₀ = 10⁻⁶; h₁ = (0.01/10⁹)^{1/5} ≈ 0.0063; min(100·h₀, h₁)), the exact problem
/// grows each step tenfold (the factor's bound 10): 10⁻⁴, 10⁻³, 10⁻², 0.1 (t = 0.1111), then 0.3, 0.3 and
/// the remainder 0.2889 — 7 steps. Taking the whole remainder 0.8889 at once would be 5.
#[test]
fn the_last_step_onto_t_end_respects_the_largest_step() {
    let tol = Tolerances {
        rtol: 1e-6,
        atol: 1e-9,
        h_max: 0.3,
    };
    let mut d = Dopri5::new(0.0, vec![0.0], tol);
    d.advance_to(&Clock, 1.0).unwrap();
    assert_eq!(d.t(), 1.0);
    assert_eq!(
        d.stats().accepted,
        7,
        "steps 1e-4, 1e-3, 1e-2, 0.1, 0.3, 0.3, 0.2889"
    );
    assert!((d.y()[0] - 1.0).abs() < 1e-12);
}
