//! Interface quasi-Newton acceleration of the iteration: IQN-ILS (Degroote, Bathe & Vierendeels,
//! Comput. Struct. 87, 2009), with the columns of the previous macro steps reused (IQN-ILS(q)).
//!
//! The sweep is a fixed-point map x̃ = H(x) of the iterated values with residual r = x̃ − x. From the
//! differences of the iterates, V = [Δr_i] and W = [Δx̃_i], the next guess is x̃ + W·α with α the least
//! squares solution of V·α ≈ −r: the secant approximation of the inverse Jacobian of the residual.
//! The residuals are weighted by 1/tolerance, the scale of the convergence test (atol + rtol·|x|),
//! so values in different units count alike. Dependent columns (the newest kept first) are dropped in the QR
//! factorisation (modified Gram–Schmidt).
//!
//! Adaptive mixing (optional): the residual the columns do not explain, r + ΔR·α, is plain-iterated
//! by IQN-ILS (factor 1). Where the map's gain along the guess's error is nearly a scalar μ
//! (x̃ − x* ≈ μ·(x − x*)), the factor β = 1/(1 − μ) lands on the fixed point instead: Anderson
//! acceleration's mixing parameter (Walker & Ni, SIAM J. Numer. Anal. 49, 2011). μ is estimated
//! along each step's first secant, Δr ≈ (μ − 1)·Δx with Δx = Δx̃ − Δr, and β is used at the next
//! step's first update (before that step has a secant of its own).
//!
//! The columns are taken newest first, so a new column changes the whole factorisation; but a new
//! macro step only drops the oldest step's columns from the end of the sequence, and Gram–Schmidt
//! treats each column from the ones before it alone: the step's first update reuses the factorisation
//! of the last one (exactly: the same operations on the same numbers). Buffers are kept between
//! updates.

/// Relative size below which a column counts as dependent on the ones before it.
const DEPENDENT: f64 = 1e-10;

/// One macro step's columns: weighted Δr and Δx̃, oldest first.
type Columns = (Vec<Vec<f64>>, Vec<Vec<f64>>);

/// The quasi-Newton state of the iteration.
#[derive(Debug, Clone, Default)]
pub struct QuasiNewton {
    /// Macro steps whose columns are reused.
    reuse: usize,
    /// This step's columns (newest last): weighted Δr and Δx̃.
    v: Vec<Vec<f64>>,
    w: Vec<Vec<f64>>,
    /// Columns of the previous steps, newest step first.
    old: Vec<Columns>,
    /// The previous iterate's weighted residual and x̃, if this step had one.
    previous_r: Vec<f64>,
    previous_x: Vec<f64>,
    has_previous: bool,
    /// The weights of this step.
    weights: Vec<f64>,
    /// This iterate's weighted residual.
    rw: Vec<f64>,
    /// The QR factorisation of the columns seen so far.
    factor: Factor,
    /// The update W·α.
    out: Vec<f64>,
    /// Buffers of columns no longer used.
    spare: Vec<Vec<f64>>,
    /// Adaptive mixing of the unexplained residual at a step's first update (module docs).
    adaptive: bool,
    /// The mixing factor β = 1/(1 − μ) from the last step's first secant, once known.
    beta: Option<f64>,
    /// The weighted residual the columns do not explain, r + V·α.
    unexplained: Vec<f64>,
}

/// The range β is kept to: 0.5 is μ → −1 (the limit of a convergent map), 2 is μ = 0.5.
const BETA_RANGE: (f64, f64) = (0.5, 2.0);

/// Modified Gram–Schmidt QR of the independent columns among the first `seen` of the sequence.
#[derive(Debug, Clone, Default)]
struct Factor {
    /// Orthonormal columns, one per kept column.
    q: Vec<Vec<f64>>,
    /// Column j of R (entries 0 ..= j), one per kept column.
    r: Vec<Vec<f64>>,
    /// The position in the sequence of each kept column.
    kept: Vec<usize>,
    /// Columns of the sequence factorised.
    seen: usize,
    /// −Qᵀr and α.
    b: Vec<f64>,
    alpha: Vec<f64>,
}

impl Factor {
    /// Forgets the columns from position `len` of the sequence on.
    fn truncate(&mut self, len: usize, spare: &mut Vec<Vec<f64>>) {
        let keep = self.kept.iter().take_while(|&&p| p < len).count();
        self.kept.truncate(keep);
        spare.extend(self.q.drain(keep..));
        spare.extend(self.r.drain(keep..));
        self.seen = self.seen.min(len);
    }

    /// Orthogonalises column `v` (position `seen` of the sequence) against the kept ones; keeps it
    /// unless it is zero, not finite or dependent on them.
    fn push(&mut self, v: &[f64], spare: &mut Vec<Vec<f64>>) {
        let position = self.seen;
        self.seen += 1;
        let norm0 = dot(v, v).sqrt();
        if !(norm0 > 0.0 && norm0.is_finite()) {
            return;
        }
        let mut u = spare.pop().unwrap_or_default();
        u.clear();
        u.extend_from_slice(v);
        let mut coefficients = spare.pop().unwrap_or_default();
        coefficients.clear();
        for qi in &self.q {
            let c = dot(qi, &u);
            for (a, b) in u.iter_mut().zip(qi) {
                *a -= c * b;
            }
            coefficients.push(c);
        }
        let norm = dot(&u, &u).sqrt();
        if norm <= DEPENDENT * norm0 {
            spare.push(u);
            spare.push(coefficients);
            return;
        }
        u.iter_mut().for_each(|a| *a /= norm);
        coefficients.push(norm);
        self.q.push(u);
        self.r.push(coefficients);
        self.kept.push(position);
    }

    /// Adds Σ α_k·column_k over the kept columns to `out`, the columns given in sequence order.
    fn add_combination<'a>(&self, columns: impl Iterator<Item = &'a Vec<f64>>, out: &mut [f64]) {
        let mut kept = self.kept.iter().zip(&self.alpha).peekable();
        for (position, column) in columns.enumerate() {
            let Some(&(&p, &a)) = kept.peek() else { break };
            if p == position {
                for (o, x) in out.iter_mut().zip(column) {
                    *o += a * x;
                }
                kept.next();
            }
        }
    }

    /// α minimising |V·α + r| over the kept columns (R·α = −Qᵀr); false if none is kept.
    fn solve(&mut self, r: &[f64]) -> bool {
        let m = self.q.len();
        if m == 0 {
            return false;
        }
        self.b.clear();
        self.b.extend(self.q.iter().map(|qi| -dot(qi, r)));
        self.alpha.clear();
        self.alpha.resize(m, 0.0);
        for i in (0..m).rev() {
            let mut s = self.b[i];
            for (j, a) in self.alpha.iter().enumerate().skip(i + 1) {
                s -= self.r[j][i] * a;
            }
            self.alpha[i] = s / self.r[i][i];
        }
        true
    }
}

/// The columns (V, W), newest first: this step's, then the previous steps'.
fn sequence<'a>(
    v: &'a [Vec<f64>],
    w: &'a [Vec<f64>],
    old: &'a [Columns],
) -> impl Iterator<Item = (&'a Vec<f64>, &'a Vec<f64>)> + 'a {
    v.iter()
        .zip(w)
        .rev()
        .chain(old.iter().flat_map(|(v, w)| v.iter().zip(w).rev()))
}

impl QuasiNewton {
    /// IQN-ILS reusing the columns of the last `reuse` macro steps.
    pub fn new(reuse: usize) -> QuasiNewton {
        QuasiNewton {
            reuse,
            ..QuasiNewton::default()
        }
    }

    /// The same with adaptive mixing of the residual the columns do not explain (module docs).
    pub fn with_adaptive_mixing(mut self) -> QuasiNewton {
        self.adaptive = true;
        self
    }

    /// The mixing factor β of the next step's first update (None: not estimated, or not adaptive).
    pub fn mixing(&self) -> Option<f64> {
        self.beta.filter(|_| self.adaptive)
    }

    /// A new macro step: this step's columns go to the reused ones.
    pub fn start_step(&mut self) {
        let v = std::mem::take(&mut self.v);
        let w = std::mem::take(&mut self.w);
        if self.reuse > 0 && !v.is_empty() {
            self.old.insert(0, (v, w));
            for (v, w) in self.old.drain(self.reuse.min(self.old.len())..) {
                self.spare.extend(v);
                self.spare.extend(w);
            }
        } else {
            self.spare.extend(v);
            self.spare.extend(w);
        }
        // The sequence is now a prefix of the one factorised last.
        let len = self.old.iter().map(|(v, _)| v.len()).sum();
        self.factor.truncate(len, &mut self.spare);
        self.has_previous = false;
        self.weights.clear();
    }

    /// The next guess from the last one's x̃ and residual r = x̃ − guess, each value weighted by
    /// 1/`tolerance` (its convergence tolerance); `omega` relaxes the first update when no columns
    /// are known (β instead once adaptive mixing has estimated it). Weights are fixed at the step's
    /// first call.
    pub fn update(&mut self, guess: &mut [f64], x_tilde: &[f64], r: &[f64], tolerance: &[f64], omega: f64) {
        let n = guess.len();
        if self.weights.len() != n {
            self.weights.clear();
            self.weights.extend(tolerance.iter().map(|s| 1.0 / s));
            let before = self.old.len();
            self.old.retain(|(v, _)| v.first().is_some_and(|c| c.len() == n));
            if self.old.len() != before {
                self.factor.truncate(0, &mut self.spare);
            }
        }
        self.rw.clear();
        self.rw.extend(r.iter().zip(&self.weights).map(|(r, w)| r * w));
        if self.has_previous {
            let mut dv = self.spare.pop().unwrap_or_default();
            dv.clear();
            dv.extend(self.rw.iter().zip(&self.previous_r).map(|(a, b)| a - b));
            let mut dw = self.spare.pop().unwrap_or_default();
            dw.clear();
            dw.extend(x_tilde.iter().zip(&self.previous_x).map(|(a, b)| a - b));
            if self.adaptive && self.v.is_empty() {
                self.estimate_mixing(&dv, &dw);
            }
            self.v.push(dv);
            self.w.push(dw);
            // The new column comes first: everything is factorised again.
            self.factor.truncate(0, &mut self.spare);
        }
        self.previous_r.clone_from(&self.rw);
        self.previous_x.clear();
        self.previous_x.extend_from_slice(x_tilde);
        // β mixes the step's first update only: later ones have the step's own secants.
        let beta = self.mixing().filter(|_| self.v.is_empty());
        self.has_previous = true;
        let factor = &mut self.factor;
        for (v, _) in sequence(&self.v, &self.w, &self.old).skip(factor.seen) {
            factor.push(v, &mut self.spare);
        }
        if factor.solve(&self.rw) {
            self.out.clear();
            self.out.resize(n, 0.0);
            let w = sequence(&self.v, &self.w, &self.old).map(|(_, w)| w);
            factor.add_combination(w, &mut self.out);
            for ((g, x), d) in guess.iter_mut().zip(x_tilde).zip(&self.out) {
                *g = x + d;
            }
            if let Some(beta) = beta {
                self.mix_unexplained(guess, beta);
            }
        } else {
            let omega = beta.unwrap_or(omega);
            for (g, r) in guess.iter_mut().zip(r) {
                *g += omega * r;
            }
        }
    }

    /// Adds (β − 1)·(r + ΔR·α) to the guess x̃ + W·α (Anderson mixing; weighted residuals back to
    /// values by the tolerances).
    fn mix_unexplained(&mut self, guess: &mut [f64], beta: f64) {
        self.unexplained.clone_from(&self.rw);
        let v = sequence(&self.v, &self.w, &self.old).map(|(v, _)| v);
        self.factor.add_combination(v, &mut self.unexplained);
        for ((g, e), w) in guess.iter_mut().zip(&self.unexplained).zip(&self.weights) {
            *g += (beta - 1.0) * e / w;
        }
    }

    /// β = 1/(1 − μ) from a step's first secant (weighted Δr, Δx̃): the gain along Δx = Δx̃ − Δr by
    /// least squares of Δr ≈ (μ − 1)·Δx; kept to [`BETA_RANGE`], unchanged if not finite or μ ≥ 1.
    fn estimate_mixing(&mut self, dv: &[f64], dw: &[f64]) {
        let (mut rx, mut xx) = (0.0, 0.0);
        for ((dr, dxt), w) in dv.iter().zip(dw).zip(&self.weights) {
            let dx = w * dxt - dr;
            rx += dr * dx;
            xx += dx * dx;
        }
        let beta = -xx / rx;
        if beta.is_finite() && beta > 0.0 {
            self.beta = Some(beta.clamp(BETA_RANGE.0, BETA_RANGE.1));
        }
    }
}

/// W·α with α minimising |V·α + r| over the independent columns (V, W) in order; None if none is
/// (the factorisation from scratch, for the tests).
#[cfg(test)]
fn least_squares(columns: &[(&Vec<f64>, &Vec<f64>)], r: &[f64]) -> Option<Vec<f64>> {
    let mut factor = Factor::default();
    let mut spare = Vec::new();
    for (v, _) in columns {
        factor.push(v, &mut spare);
    }
    if !factor.solve(r) {
        return None;
    }
    let mut out = vec![0.0; r.len()];
    for (&p, a) in factor.kept.iter().zip(&factor.alpha) {
        for (o, x) in out.iter_mut().zip(columns[p].1) {
            *o += a * x;
        }
    }
    Some(out)
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// On a linear fixed-point map x̃ = A·x + b of dimension n the secant update is exact after n
    /// independent differences: IQN-ILS reaches the fixed point (A − I)⁻¹(−b) in at most n + 1
    /// updates, where plain iteration with a spectral radius > 1 diverges.
    #[test]
    fn solves_a_linear_fixed_point_in_n_plus_one_updates() {
        let a = [[1.5, 0.3, 0.0], [-0.2, 0.8, 0.4], [0.1, 0.0, -1.2]];
        let b = [1.0, -2.0, 0.5];
        let map = |x: &[f64]| -> Vec<f64> {
            (0..3)
                .map(|i| (0..3).map(|j| a[i][j] * x[j]).sum::<f64>() + b[i])
                .collect()
        };
        let mut qn = QuasiNewton::new(0);
        qn.start_step();
        let mut x = vec![0.0; 3];
        let mut last = f64::INFINITY;
        for _ in 0..5 {
            let xt = map(&x);
            let r: Vec<f64> = xt.iter().zip(&x).map(|(a, b)| a - b).collect();
            last = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            if last < 1e-12 {
                break;
            }
            qn.update(&mut x, &xt, &r, &[1.0; 3], 0.5);
        }
        assert!(last < 1e-12, "residual {last} after n + 1 updates");
        // The fixed point solves (I − A)x = b.
        for i in 0..3 {
            let lhs = x[i] - (0..3).map(|j| a[i][j] * x[j]).sum::<f64>();
            assert!((lhs - b[i]).abs() < 1e-10, "{lhs} vs {}", b[i]);
        }
    }

    /// Reused columns from a previous step of the same linear map make the first update exact.
    #[test]
    fn reused_columns_solve_the_next_step_at_once() {
        let a = [[0.9, -0.4], [0.3, 1.1]];
        let map = |x: &[f64], b: &[f64]| -> Vec<f64> {
            (0..2)
                .map(|i| (0..2).map(|j| a[i][j] * x[j]).sum::<f64>() + b[i])
                .collect()
        };
        let mut qn = QuasiNewton::new(1);
        for (step, b) in [[1.0, 2.0], [-0.5, 0.7]].iter().enumerate() {
            qn.start_step();
            let mut x = vec![0.0; 2];
            let mut sweeps = 0;
            loop {
                let xt = map(&x, b);
                let r: Vec<f64> = xt.iter().zip(&x).map(|(a, b)| a - b).collect();
                sweeps += 1;
                if r.iter().all(|v| v.abs() < 1e-12) {
                    break;
                }
                qn.update(&mut x, &xt, &r, &[1.0; 2], 0.5);
                assert!(sweeps < 10);
            }
            // Step 1: relaxation, then two secant updates; step 2: the reused columns are exact.
            assert_eq!(sweeps, if step == 0 { 4 } else { 2 }, "step {step}");
        }
    }

    /// A small deterministic generator of values in [−1, 1).
    /// atol + rtol·|x| per value: the iteration's tolerance with scale `value`.
    fn tolerance(x: &[f64], atol: f64, rtol: f64) -> Vec<f64> {
        x.iter().map(|v| atol + rtol * v.abs()).collect()
    }

    fn noise(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        // The top 53 bits as a fraction.
        #[allow(clippy::cast_precision_loss)]
        let f = (*seed >> 11) as f64 / (1u64 << 53) as f64;
        2.0 * f - 1.0
    }

    /// A nonlinear fixed-point map of dimension 12 (a contraction plus a small quadratic term)
    /// whose right-hand side moves from step to step.
    fn map(x: &[f64], step: usize) -> Vec<f64> {
        let n = x.len();
        (0..n)
            .map(|i| {
                let j = (i + 1) % n;
                let k = (i + 5) % n;
                1.3 * x[i] - 0.4 * x[j] + 0.2 * x[k] + 0.05 * x[j] * x[j] + (i + step) as f64 * 0.1
            })
            .collect()
    }

    /// Against an independent reference: every update's guess is x̃ + W·α with α the dense least
    /// squares solution (nalgebra's SVD) of V·α ≈ −r over the sequence of columns, this step's
    /// newest first then the reused steps', V weighted by the step's weights — over several macro
    /// steps that reuse (and drop) columns of the previous ones.
    #[test]
    fn updates_match_a_dense_least_squares_solution() {
        let n = 20;
        let (atol, rtol) = (1e-3, 1e-2);
        let mut qn = QuasiNewton::new(2);
        // The reference's own copy of the columns: (weighted Δr, Δx̃) per step, newest step first.
        let mut steps: Vec<Columns> = Vec::new();
        let mut seed = 7;
        let mut x: Vec<f64> = (0..n).map(|_| noise(&mut seed)).collect();
        let mut compared = 0;
        for step in 0..6 {
            qn.start_step();
            steps.insert(0, (Vec::new(), Vec::new()));
            steps.truncate(3);
            let mut weights = Vec::new();
            let mut previous: Option<(Vec<f64>, Vec<f64>)> = None;
            for _ in 0..3 {
                let xt = map(&x, step);
                let r: Vec<f64> = xt.iter().zip(&x).map(|(a, b)| a - b).collect();
                if weights.is_empty() {
                    weights = xt.iter().map(|v: &f64| 1.0 / (atol + rtol * v.abs())).collect();
                }
                let rw: Vec<f64> = r.iter().zip(&weights).map(|(a, b)| a * b).collect();
                if let Some((pr, px)) = &previous {
                    steps[0].0.push(rw.iter().zip(pr).map(|(a, b)| a - b).collect());
                    steps[0].1.push(xt.iter().zip(px).map(|(a, b)| a - b).collect());
                }
                previous = Some((rw.clone(), xt.clone()));
                let columns: Vec<(&Vec<f64>, &Vec<f64>)> =
                    steps.iter().flat_map(|(v, w)| v.iter().zip(w).rev()).collect();
                let mut next = x.clone();
                qn.update(&mut next, &xt, &r, &tolerance(&xt, atol, rtol), 0.5);
                if !columns.is_empty() {
                    let m = columns.len();
                    let vm = nalgebra::DMatrix::from_fn(n, m, |i, j| columns[j].0[i]);
                    let wm = nalgebra::DMatrix::from_fn(n, m, |i, j| columns[j].1[i]);
                    let b = -nalgebra::DVector::from_vec(rw.clone());
                    let svd = vm.svd(true, true);
                    let s = &svd.singular_values;
                    let condition = s.max() / s.min();
                    assert!(condition < 1e8, "independent columns: condition {condition:e}");
                    let alpha = svd.solve(&b, 0.0).unwrap();
                    let want = nalgebra::DVector::from_vec(xt.clone()) + wm * alpha;
                    for i in 0..n {
                        let scale = 1.0 + want[i].abs();
                        assert!(
                            (next[i] - want[i]).abs() < 1e-14 * condition.max(1.0) * scale,
                            "step {step}, {m} columns, condition {condition:e}, x[{i}] = {} vs {}",
                            next[i],
                            want[i]
                        );
                    }
                    compared += 1;
                }
                x = next;
            }
        }
        assert!(compared >= 12, "{compared} updates compared");
    }

    /// The step's first update reuses the last factorisation: the guesses are bit for bit those of
    /// factorising the (shortened) sequence from scratch, as `least_squares` does.
    #[test]
    fn the_reused_factorisation_is_the_one_from_scratch() {
        let n = 12;
        let (atol, rtol) = (1e-3, 1e-2);
        let mut fresh = QuasiNewton::new(2);
        let mut kept = QuasiNewton::new(2);
        let mut seed = 11;
        let mut x: Vec<f64> = (0..n).map(|_| noise(&mut seed)).collect();
        for step in 0..6 {
            fresh.start_step();
            kept.start_step();
            // Forgetting the factorisation makes `fresh` factorise every sequence from scratch.
            fresh.factor = Factor::default();
            for _ in 0..4 {
                let xt = map(&x, step);
                let r: Vec<f64> = xt.iter().zip(&x).map(|(a, b)| a - b).collect();
                let mut a = x.clone();
                let mut b = x.clone();
                fresh.factor = Factor::default();
                fresh.update(&mut a, &xt, &r, &tolerance(&xt, atol, rtol), 0.5);
                kept.update(&mut b, &xt, &r, &tolerance(&xt, atol, rtol), 0.5);
                assert_eq!(
                    a.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                    b.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
                    "step {step}"
                );
                x = b;
            }
        }
    }

    #[test]
    fn dependent_columns_are_dropped() {
        let v1 = vec![1.0, 0.0];
        let w1 = vec![2.0, 0.0];
        let v2 = vec![2.0, 0.0];
        let w2 = vec![9.0, 9.0];
        let out = least_squares(&[(&v1, &w1), (&v2, &w2)], &[3.0, 1.0]).unwrap();
        // α = −3 on the first column only: W·α = (−6, 0).
        assert_eq!(out, vec![-6.0, 0.0]);
        assert!(least_squares(&[(&vec![0.0, 0.0], &w1)], &[1.0, 1.0]).is_none());
    }

    /// One sweep of x̃ = μ·x + b per value (a scalar gain μ) and, unless converged (as the iteration
    /// stops there), the update.
    fn scalar_sweep(qn: &mut QuasiNewton, x: &mut [f64], mu: f64, b: &[f64], tol: &[f64]) {
        let xt: Vec<f64> = x.iter().zip(b).map(|(x, b)| mu * x + b).collect();
        let r: Vec<f64> = xt.iter().zip(x.iter()).map(|(a, g)| a - g).collect();
        if r.iter().any(|v| v.abs() > 1e-12) {
            qn.update(x, &xt, &r, tol, 1.0);
        }
    }

    /// With a scalar gain μ the map's fixed point is b/(1 − μ): from the second step on, adaptive
    /// mixing makes the first update land on it (β = 1/(1 − μ) from the first step's secant), with
    /// or without reused columns; plain IQN-ILS misses it by the gain times the unexplained part.
    #[test]
    fn adaptive_mixing_lands_on_a_scalar_gain_fixed_point() {
        let (n, mu) = (6, -0.3);
        let tol: Vec<f64> = (0..n).map(|i| 1e-3 * (1.0 + i as f64)).collect();
        for reuse in [0, 2] {
            let (mut adaptive, mut plain) = (
                QuasiNewton::new(reuse).with_adaptive_mixing(),
                QuasiNewton::new(reuse),
            );
            let mut seed = 3;
            let (mut xa, mut xp) = (vec![0.0; n], vec![0.0; n]);
            for step in 0..4 {
                let b: Vec<f64> = (0..n).map(|_| noise(&mut seed)).collect();
                adaptive.start_step();
                plain.start_step();
                scalar_sweep(&mut adaptive, &mut xa, mu, &b, &tol);
                scalar_sweep(&mut plain, &mut xp, mu, &b, &tol);
                let miss = |x: &[f64]| {
                    x.iter()
                        .zip(&b)
                        .fold(0.0f64, |m, (x, b)| m.max((x - b / (1.0 - mu)).abs()))
                };
                if step > 0 {
                    assert!(
                        miss(&xa) < 1e-14,
                        "reuse {reuse}, step {step}: adaptive misses by {}",
                        miss(&xa)
                    );
                    assert!(
                        miss(&xp) > 1e-3,
                        "reuse {reuse}, step {step}: plain misses by {}",
                        miss(&xp)
                    );
                }
                for _ in 0..3 {
                    scalar_sweep(&mut adaptive, &mut xa, mu, &b, &tol);
                    scalar_sweep(&mut plain, &mut xp, mu, &b, &tol);
                }
            }
        }
    }

    /// β is 1/(1 − μ) of the first secant, kept to [0.5, 2], and not taken from a map with μ ≥ 1.
    #[test]
    fn the_mixing_factor_is_one_over_one_minus_the_gain() {
        for (mu, want) in [
            (-0.3, Some(1.0 / 1.3)),
            (0.4, Some(1.0 / 0.6)),
            (0.8, Some(2.0)),
            (-3.0, Some(0.5)),
            (1.5, None),
        ] {
            let mut qn = QuasiNewton::new(1).with_adaptive_mixing();
            qn.start_step();
            let b = [0.5, -1.0, 2.0];
            let mut x = vec![0.0; 3];
            scalar_sweep(&mut qn, &mut x, mu, &b, &[1e-2, 1.0, 3.0]);
            assert_eq!(qn.mixing(), None, "μ = {mu}: no secant yet");
            scalar_sweep(&mut qn, &mut x, mu, &b, &[1e-2, 1.0, 3.0]);
            match (qn.mixing(), want) {
                (Some(beta), Some(want)) => {
                    assert!((beta - want).abs() < 1e-12, "μ = {mu}: β = {beta}, want {want}")
                }
                (got, want) => assert_eq!(got, want, "μ = {mu}"),
            }
        }
        assert_eq!(QuasiNewton::new(1).mixing(), None);
    }

    /// Adaptive mixing changes a step's first update only: the later ones are plain IQN-ILS's, bit for
    /// bit, on a map that is not a scalar gain.
    #[test]
    fn adaptive_mixing_leaves_the_later_updates_alone() {
        let n = 8;
        let (mut adaptive, mut plain) = (QuasiNewton::new(1).with_adaptive_mixing(), QuasiNewton::new(1));
        let mut seed = 11;
        let x0: Vec<f64> = (0..n).map(|_| noise(&mut seed)).collect();
        for step in 0..3 {
            adaptive.start_step();
            plain.start_step();
            // The same guess into both at the step's second sweep: the first updates differ once β is known.
            let mut xs = [x0.clone(), x0.clone()];
            for (k, x) in xs.iter_mut().enumerate() {
                let qn = if k == 0 { &mut adaptive } else { &mut plain };
                for sweep in 0..3 {
                    if sweep == 1 {
                        x.clone_from(&x0.iter().map(|v| 0.9 * v).collect());
                    }
                    // A contraction (gain ≈ −0.3, so β is estimated), not a scalar one.
                    let xt: Vec<f64> = (0..n)
                        .map(|i| {
                            let (j, k) = ((i + 1) % n, (i + 5) % n);
                            -0.3 * x[i] + 0.2 * x[j] - 0.1 * x[k]
                                + 0.05 * x[j] * x[j]
                                + (i + step) as f64 * 0.1
                        })
                        .collect();
                    let r: Vec<f64> = xt.iter().zip(x.iter()).map(|(a, b)| a - b).collect();
                    qn.update(x, &xt, &r, &tolerance(&xt, 1e-3, 1e-2), 0.5);
                }
            }
            assert_eq!(xs[0], xs[1], "step {step}");
        }
        assert!(adaptive.mixing().is_some());
    }
}
