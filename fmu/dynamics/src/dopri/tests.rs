//! Tests of DOPRI5: order, step control and dense output against exact solutions and Hairer's code.

#![allow(clippy::unwrap_used)]
use super::*;

struct Harmonic {
    omega: f64,
}
impl Ode for Harmonic {
    fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = y[1];
        dy[1] = -self.omega * self.omega * y[0];
    }
}

struct Exponential;
impl Ode for Exponential {
    fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
        dy[0] = -y[0];
    }
}

fn tol(rtol: f64) -> Tolerances {
    Tolerances {
        rtol,
        atol: rtol * 1e-3,
        h_max: f64::INFINITY,
    }
}

#[test]
fn undamped_oscillator_matches_cosine_within_tolerance() {
    let ode = Harmonic {
        omega: 2.0 * std::f64::consts::PI,
    };
    for rtol in [1e-4, 1e-7, 1e-10] {
        let mut d = Dopri5::new(0.0, vec![1.0, 0.0], tol(rtol));
        d.advance_to(&ode, 3.0).unwrap();
        let err = (d.y()[0] - (2.0 * std::f64::consts::PI * 3.0).cos()).abs();
        // Global error accumulates over ~3 periods: allow 100× the local tolerance.
        assert!(err < 100.0 * rtol, "rtol {rtol}: error {err}");
        assert!((d.t() - 3.0).abs() < 1e-15);
    }
}

#[test]
fn fifth_order_convergence_with_fixed_small_tolerances() {
    let ode = Exponential;
    let mut errs = vec![];
    for rtol in [1e-5, 1e-7, 1e-9] {
        let mut d = Dopri5::new(0.0, vec![1.0], tol(rtol));
        d.advance_to(&ode, 2.0).unwrap();
        errs.push(((d.y()[0] - (-2.0f64).exp()).abs(), d.stats().accepted));
    }
    // Tighter tolerance ⇒ smaller error and more steps.
    assert!(errs[2].0 < errs[1].0 && errs[1].0 < errs[0].0);
    assert!(errs[2].1 > errs[1].1 && errs[1].1 > errs[0].1);
    // Work grows like tol^(-1/5): 100× tighter ⇒ about 2.5× the steps.
    let ratio = errs[2].1 as f64 / errs[1].1 as f64;
    assert!(ratio > 1.8 && ratio < 3.5, "step ratio {ratio}");
}

#[test]
fn fixed_steps_converge_at_fifth_order() {
    // One accepted step per output point (tolerances so loose the controller never rejects and
    // every step is clipped to the next point): the global error of a p-th order method falls
    // by 2^p when h halves. DOPRI5 propagates the 5th-order solution (2^5 = 32); the embedded
    // 4th-order one would give 16.
    let ode = Exponential;
    let loose = Tolerances {
        rtol: 1.0,
        atol: 1.0,
        h_max: f64::INFINITY,
    };
    let error = |h: f64| {
        let mut d = Dopri5::new(0.0, vec![1.0], loose);
        let n = (2.0 / h).round() as usize;
        for i in 1..=n {
            d.advance_to(&ode, i as f64 * h).unwrap();
        }
        assert_eq!(d.stats().accepted, n as u64, "one step per point");
        (d.y()[0] - (-2.0f64).exp()).abs()
    };
    let (e1, e2, e3) = (error(0.2), error(0.1), error(0.05));
    let orders = [(e1 / e2).log2(), (e2 / e3).log2()];
    assert!(
        orders.iter().all(|p| (*p - 5.0).abs() < 0.3),
        "observed orders {orders:?} ({e1:e}, {e2:e}, {e3:e})"
    );
}

#[test]
fn dense_output_is_accurate_inside_a_step() {
    let ode = Harmonic { omega: 1.0 };
    let mut d = Dopri5::new(0.0, vec![1.0, 0.0], tol(1e-9));
    d.advance_past(&ode, 1.0).unwrap();
    assert!(d.t() >= 1.0);
    let mut out = [0.0; 2];
    let tm = 0.5 * (d.t_old + d.t);
    d.interpolate(tm, &mut out);
    assert!((out[0] - tm.cos()).abs() < 1e-7, "{}", (out[0] - tm.cos()).abs());
    assert!((out[1] + tm.sin()).abs() < 1e-7);
}

#[test]
fn clipping_at_output_points_keeps_the_step_history() {
    let ode = Harmonic { omega: 1.0 };
    let mut a = Dopri5::new(0.0, vec![1.0, 0.0], tol(1e-6));
    a.advance_to(&ode, 10.0).unwrap();
    let mut b = Dopri5::new(0.0, vec![1.0, 0.0], tol(1e-6));
    for n in 1..=1000 {
        b.advance_to(&ode, n as f64 * 0.01).unwrap();
    }
    // 1000 output points must not force ~1000 tiny restarted steps per point.
    assert!(b.stats().accepted <= a.stats().accepted + 1000, "{:?}", b.stats());
    assert!(b.h_next() > 0.05, "step history lost: h_next {}", b.h_next());
    assert!((a.y()[0] - b.y()[0]).abs() < 1e-4);
}

/// ẏ = −y counting its evaluations and recording the times it is evaluated at.
struct Counted {
    calls: std::cell::RefCell<Vec<f64>>,
}
impl Ode for Counted {
    fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
        self.calls.borrow_mut().push(t);
        dy[0] = -y[0];
    }
}

/// DOPRI5 is first-same-as-last: a trial step costs 6 new evaluations, plus one at the start
/// and one for the initial-step guess (Hairer's HINIT): 2 + 6·(accepted + rejected). The
/// counter must equal the evaluations the right-hand side actually saw.
#[test]
fn evaluation_count_is_that_of_a_fsal_method() {
    let ode = Counted {
        calls: std::cell::RefCell::new(Vec::new()),
    };
    let mut d = Dopri5::new(0.0, vec![1.0], tol(1e-8));
    d.advance_to(&ode, 5.0).unwrap();
    let st = d.stats();
    let seen = ode.calls.borrow().len() as u64;
    assert_eq!(st.evaluations, seen);
    assert_eq!(seen, 2 + 6 * (st.accepted + st.rejected), "{st:?}");
    // A second call reuses the last stage (FSAL): no new start evaluation, no new guess.
    d.advance_to(&ode, 6.0).unwrap();
    let st2 = d.stats();
    assert_eq!(st2.evaluations, 2 + 6 * (st2.accepted + st2.rejected), "{st2:?}");
    assert_eq!(st2.evaluations, ode.calls.borrow().len() as u64);
    // Stage times lie within [t, t + h] of the steps: none beyond the requested end.
    assert!(ode
        .calls
        .borrow()
        .iter()
        .all(|&t| (0.0..=6.0 + 1e-12).contains(&t)));
}

/// The step never exceeds h_max: an accurate-enough tolerance would take ~10 steps over [0, 2],
/// h_max = 0.01 forces at least 200.
#[test]
fn the_largest_step_is_respected() {
    let ode = Exponential;
    let mut t = tol(1e-4);
    t.h_max = 0.01;
    let mut d = Dopri5::new(0.0, vec![1.0], t);
    d.advance_past(&ode, 2.0).unwrap();
    assert!(d.stats().accepted >= 200, "{:?}", d.stats());
    assert!((d.y()[0] - (-d.t()).exp()).abs() < 1e-9);
    let mut free = Dopri5::new(0.0, vec![1.0], tol(1e-4));
    free.advance_past(&ode, 2.0).unwrap();
    assert!(free.stats().accepted < 40, "{:?}", free.stats());
}

/// Dense output over a whole step against cos t, −sin t at asymmetric points (s and 1 − s differ),
/// and exactly the step's end values at s = 0 and s = 1. The continuous extension of DOPRI5 is
/// 4th order: its error is of the size of the local error, below 1e-7 at rtol 1e-9 here.
#[test]
fn dense_output_over_the_whole_step() {
    let ode = Harmonic { omega: 1.0 };
    let mut d = Dopri5::new(0.0, vec![1.0, 0.0], tol(1e-9));
    let mut out = [0.0; 2];
    d.interpolate(0.3, &mut out);
    assert_eq!(out, [1.0, 0.0], "before any step: the state");
    assert!(d.covers(0.0) && !d.covers(0.1));
    d.advance_past(&ode, 1.0).unwrap();
    let (t0, t1) = (d.t_old, d.t());
    assert!(t1 > t0 && d.covers(t0) && d.covers(t1) && !d.covers(t1 + 1e-9) && !d.covers(t0 - 1e-9));
    d.interpolate(t1, &mut out);
    assert!((out[0] - d.y()[0]).abs() < 1e-15 && (out[1] - d.y()[1]).abs() < 1e-15);
    for s in [0.0, 0.1, 0.27, 0.5, 0.73, 0.95] {
        let tm = t0 + s * (t1 - t0);
        d.interpolate(tm, &mut out);
        assert!(
            (out[0] - tm.cos()).abs() < 1e-7,
            "s {s}: {} vs {}",
            out[0],
            tm.cos()
        );
        assert!(
            (out[1] + tm.sin()).abs() < 1e-7,
            "s {s}: {} vs {}",
            out[1],
            -tm.sin()
        );
    }
}

/// After a restart at a new state the integration follows the exact solution from that state.
#[test]
fn restart_continues_from_the_new_state() {
    let ode = Harmonic { omega: 2.0 };
    let mut d = Dopri5::new(0.0, vec![1.0, 0.0], tol(1e-9));
    d.advance_to(&ode, 1.0).unwrap();
    let h = d.h_next();
    d.restart(1.0, &[0.0, 2.0]);
    assert_eq!(d.y(), &[0.0, 2.0]);
    assert_eq!(d.h_next(), h, "the step history is kept");
    let mut out = [0.0; 2];
    d.interpolate(1.0, &mut out);
    assert_eq!(out, [0.0, 2.0]);
    d.advance_to(&ode, 2.5).unwrap();
    // y = sin(2(t − 1)), ẏ = 2 cos(2(t − 1)).
    assert!((d.y()[0] - 3f64.sin()).abs() < 1e-7, "{}", d.y()[0]);
    assert!((d.y()[1] - 2.0 * 3f64.cos()).abs() < 1e-7);
}

/// ẏ = y², y(0) = 1 blows up at t = 1: the integrator must stop with an error near t = 1.
#[test]
fn a_finite_time_blow_up_is_reported() {
    struct Blow;
    impl Ode for Blow {
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[0] * y[0];
        }
    }
    let mut d = Dopri5::new(0.0, vec![1.0], tol(1e-6));
    let err = d.advance_to(&Blow, 2.0).unwrap_err();
    let t = match err {
        DopriError::StepTooSmall { t } | DopriError::NonFinite { t } => t,
    };
    assert!((t - 1.0).abs() < 1e-3, "{err}");
    // It followed y = 1/(1 − t) deep into the blow-up before giving up.
    assert!(d.y()[0] > 1e6, "{} {:?} {:?}", d.t(), d.y(), d.stats());
    assert!(err.to_string().contains("rk45"));
}

/// ẏ = t·y (exact y = e^{(t² − t₀²)/2}): the stage times c_i = 1/5, 3/10, 4/5, 8/9, 1, 1 enter only
/// through f's explicit t, which the autonomous tests above never see. At fixed steps the global
/// error must fall as h⁵; a wrong c_i breaks an order condition (Σ b_i c_i^k = 1/(k+1), …) and
/// the order drops to 2 or less. ẏ = 5t⁴ + 3t² is integrated exactly whatever the steps (the
/// quadrature conditions hold up to degree 4): y(1) = 2 to round-off.
#[test]
fn time_dependent_problems_see_the_right_stage_times() {
    struct Growth;
    impl Ode for Growth {
        fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = t * y[0];
        }
    }
    struct Quartic;
    impl Ode for Quartic {
        fn rhs(&self, t: f64, _y: &[f64], dy: &mut [f64]) {
            dy[0] = 5.0 * t.powi(4) + 3.0 * t * t;
        }
    }
    let loose = Tolerances {
        rtol: 1.0,
        atol: 1.0,
        h_max: f64::INFINITY,
    };
    let error = |h: f64| {
        // From t = 0.5 (f(0) = 0 would make the first step guess tiny): y = e^{(t² − 1/4)/2}.
        let mut d = Dopri5::new(0.5, vec![1.0], loose);
        let n = (1.5 / h).round() as usize;
        for i in 1..=n {
            d.advance_to(&Growth, 0.5 + i as f64 * h).unwrap();
        }
        assert!(d.stats().accepted <= n as u64 + 2, "{:?}", d.stats());
        (d.y()[0] - 1.875f64.exp()).abs()
    };
    let (e1, e2, e3) = (error(0.15), error(0.075), error(0.0375));
    let orders = [(e1 / e2).log2(), (e2 / e3).log2()];
    assert!(
        orders.iter().all(|p| (*p - 5.0).abs() < 0.5),
        "observed orders {orders:?} ({e1:e}, {e2:e}, {e3:e})"
    );
    let mut d = Dopri5::new(0.0, vec![0.0], loose);
    d.advance_to(&Quartic, 1.0).unwrap();
    assert!((d.y()[0] - 2.0).abs() < 1e-14, "{}", d.y()[0]);
}

/// Step counts against Hairer's own DOPRI5 (the Fortran code, as wrapped by SciPy 1.17.1's
/// `scipy.integrate.ode(f).set_integrator("dopri5", rtol, atol = rtol·1e-3)`, read from its
/// IWORK(18), IWORK(19) = accepted, rejected): the same step-size controller (Lund stabilisation
/// β = 0.04, safety 0.9, factors 0.2 … 10) and starting step (HINIT) give the same step sequence.
/// All three counts (evaluations = IWORK(17)) agree exactly, the end states to the round-off of a
/// different operation order (1e-10); a changed controller constant moves the counts by tens.
/// Regenerate the numbers with `python3 scripts/dopri5_reference.py`.
#[test]
fn step_counts_are_those_of_hairers_dopri5() {
    struct VanDerPol;
    impl Ode for VanDerPol {
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = y[1];
            dy[1] = (1.0 - y[0] * y[0]) * y[1] - y[0];
        }
    }
    struct Arenstorf;
    impl Ode for Arenstorf {
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            let (mu, mp) = (0.012277471, 1.0 - 0.012277471);
            let d1 = ((y[0] + mu).powi(2) + y[1] * y[1]).powf(1.5);
            let d2 = ((y[0] - mp).powi(2) + y[1] * y[1]).powf(1.5);
            dy[0] = y[2];
            dy[1] = y[3];
            dy[2] = y[0] + 2.0 * y[3] - mp * (y[0] + mu) / d1 - mu * (y[0] - mp) / d2;
            dy[3] = y[1] - 2.0 * y[2] - mp * y[1] / d1 - mu * y[1] / d2;
        }
    }
    let t_arenstorf = 17.065_216_560_157_962;
    let y_arenstorf = vec![0.994, 0.0, 0.0, -2.001_585_106_379_082_5];
    // (rtol, accepted, rejected, evaluations, y0 at the end) from the Fortran code.
    for (rtol, acc, rej, nfcn, y_end) in [
        (1e-4, 76, 22, 590, 2.008_230_675_868_113_7),
        (1e-7, 283, 45, 1970, 2.008_149_733_366_298_8),
    ] {
        let mut d = Dopri5::new(0.0, vec![2.0, 0.0], tol(rtol));
        d.advance_to(&VanDerPol, 20.0).unwrap();
        let st = d.stats();
        assert_eq!(
            (st.accepted, st.rejected, st.evaluations),
            (acc, rej, nfcn),
            "van der Pol rtol {rtol}"
        );
        assert!(
            (d.y()[0] - y_end).abs() < 1e-10,
            "{rtol}: {} vs {y_end}",
            d.y()[0]
        );
    }
    for (rtol, acc, rej, nfcn, y_end) in [
        (1e-4, 79, 15, 566, 0.996_070_221_049_195_4),
        (1e-7, 299, 37, 2018, 0.994_001_149_775_790_7),
    ] {
        let mut d = Dopri5::new(0.0, y_arenstorf.clone(), tol(rtol));
        d.advance_to(&Arenstorf, t_arenstorf).unwrap();
        let st = d.stats();
        assert_eq!(
            (st.accepted, st.rejected, st.evaluations),
            (acc, rej, nfcn),
            "Arenstorf rtol {rtol}"
        );
        assert!(
            (d.y()[0] - y_end).abs() < 1e-10,
            "{rtol}: {} vs {y_end}",
            d.y()[0]
        );
    }
}

/// DOPRI5's continuous extension is of order 4: a solution that is a polynomial of degree 4
/// (ẏ = 4t³ − 6t² + 1, y = t⁴ − 2t³ + t) is interpolated exactly inside every step, to round-off.
#[test]
fn dense_output_is_exact_for_a_quartic_solution() {
    struct Poly;
    impl Ode for Poly {
        fn rhs(&self, t: f64, _y: &[f64], dy: &mut [f64]) {
            dy[0] = 4.0 * t.powi(3) - 6.0 * t * t + 1.0;
        }
    }
    let exact = |t: f64| t.powi(4) - 2.0 * t.powi(3) + t;
    let mut d = Dopri5::new(0.0, vec![0.0], tol(1e-3));
    let mut out = [0.0];
    while d.t() < 3.0 {
        let t_stop = d.t() + 0.4;
        d.advance_past(&Poly, t_stop).unwrap();
        let (t0, t1) = (d.t_old, d.t());
        for s in [0.13, 0.5, 0.77] {
            let tm = t0 + s * (t1 - t0);
            d.interpolate(tm, &mut out);
            assert!(
                (out[0] - exact(tm)).abs() < 1e-12 * exact(tm).abs().max(1.0),
                "t {tm}: {} vs {}",
                out[0],
                exact(tm)
            );
        }
    }
}

/// Where f is not finite (here for y > 1.5 with ẏ = 1) the trial steps are rejected and shrunk
/// until the step underflows just before the boundary: counted as rejections, with the FSAL
/// identity of the evaluations intact.
#[test]
fn a_region_where_f_is_not_finite_is_approached_by_rejected_steps() {
    struct Wall;
    impl Ode for Wall {
        fn rhs(&self, _t: f64, y: &[f64], dy: &mut [f64]) {
            dy[0] = if y[0] > 1.5 { f64::NAN } else { 1.0 };
        }
    }
    let mut d = Dopri5::new(0.0, vec![0.0], tol(1e-6));
    let err = d.advance_to(&Wall, 3.0).unwrap_err();
    assert!(
        matches!(err, DopriError::StepTooSmall { t } if (t - 1.5).abs() < 1e-6),
        "{err}"
    );
    let st = d.stats();
    assert!(st.rejected >= 10, "{st:?}");
    assert_eq!(st.evaluations, 2 + 6 * (st.accepted + st.rejected), "{st:?}");
}

/// Hairer's starting step (HINIT; Solving ODEs I, §II.4) by hand, read from the times at which f
/// is evaluated (the guess h₀ is tried at t₀ + h₀, the first step's 6th stage is at t₀ + h):
/// ẏ = −y, y₀ = 1, sc = atol + rtol: d₀ = d₁ = 1/sc ⇒ h₀ = 0.01; d₂ = |f(h₀) − f₀|/sc/h₀ = 1/sc ⇒
/// h₁ = (0.01/d₂)^{1/5}, h = min(100h₀, h₁). With f₀ = 0 (ẏ = t at t = 0): h₀ = 10⁻⁶,
/// d₂ = 10⁻⁶/sc/10⁻⁶ ⇒ the same h₁, h = min(10⁻⁴, h₁) = 10⁻⁴.
#[test]
fn the_starting_step_is_hairers() {
    struct Ramp;
    impl Ode for Ramp {
        fn rhs(&self, t: f64, _y: &[f64], dy: &mut [f64]) {
            dy[0] = t;
        }
    }
    let (rtol, atol): (f64, f64) = (1e-6, 1e-9);
    let sc = atol + rtol;
    let h1 = (0.01 * sc).powf(0.2);
    let ode = Counted {
        calls: std::cell::RefCell::new(Vec::new()),
    };
    let t = Tolerances {
        rtol,
        atol,
        h_max: f64::INFINITY,
    };
    let mut d = Dopri5::new(0.0, vec![1.0], t);
    d.advance_past(&ode, 1.0).unwrap();
    let calls = ode.calls.borrow();
    assert!((calls[1] - 0.01).abs() < 1e-15, "h0 {}", calls[1]);
    assert!(
        (calls[6] - h1.min(1.0)).abs() < 1e-12 * h1,
        "h {} vs {h1}",
        calls[6]
    );
    // Ramp: y₀ = 1, f₀ = 0.
    struct Times<'a>(&'a std::cell::RefCell<Vec<f64>>);
    impl Ode for Times<'_> {
        fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
            self.0.borrow_mut().push(t);
            Ramp.rhs(t, y, dy);
        }
    }
    let seen = std::cell::RefCell::new(Vec::new());
    let mut d = Dopri5::new(0.0, vec![1.0], t);
    d.advance_past(&Times(&seen), 1.0).unwrap();
    let seen = seen.borrow();
    assert!((seen[1] - 1e-6).abs() < 1e-18, "h0 {}", seen[1]);
    let d2 = 1e-6 / sc / 1e-6;
    let h1 = (0.01 / d2).powf(0.2);
    assert!(
        (seen[6] - h1.min(1e-4)).abs() < 1e-15,
        "h {} vs {}",
        seen[6],
        h1.min(1e-4)
    );
    // ẏ = −10y: h₀ = 0.01·d₀/d₁ = 10⁻³, f(h₀) − f₀ = 0.1 ⇒ d₂ = 100/sc > d₁ (d₂ decides h₁);
    // ẏ = 0: d₁ = d₂ = 0 ⇒ h₀ = 10⁻⁶, h₁ = max(10⁻³h₀, 10⁻⁶) = 10⁻⁶, h = min(100h₀, h₁) = 10⁻⁶.
    struct Fast<'a>(&'a std::cell::RefCell<Vec<f64>>, f64);
    impl Ode for Fast<'_> {
        fn rhs(&self, t: f64, y: &[f64], dy: &mut [f64]) {
            self.0.borrow_mut().push(t);
            dy[0] = self.1 * y[0];
        }
    }
    for (rate, h0, h) in [(-10.0, 1e-3, (0.01 * sc / 100.0).powf(0.2)), (0.0, 1e-6, 1e-6)] {
        let seen = std::cell::RefCell::new(Vec::new());
        let mut d = Dopri5::new(0.0, vec![1.0], t);
        d.advance_past(&Fast(&seen, rate), 1.0).unwrap();
        let seen = seen.borrow();
        assert!(
            (seen[1] - h0).abs() < 1e-12 * h0,
            "rate {rate}: h0 {} vs {h0}",
            seen[1]
        );
        assert!(
            (seen[6] - h).abs() < 1e-12 * h,
            "rate {rate}: h {} vs {h}",
            seen[6]
        );
    }
}
