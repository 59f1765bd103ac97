//! Interface quasi-Newton acceleration of the iteration: IQN-ILS (Degroote, Bathe & Vierendeels,
//! Comput. Struct. 87, 2009), with the columns of the previous macro steps reused (IQN-ILS(q)).
//!
//! The sweep is a fixed-point map x̃ = H(x) of the iterated values with residual r = x̃ − x. From the
//! differences of the iterates, V = [Δr_i] and W = [Δx̃_i], the next guess is x̃ + W·α with α the least
//! squares solution of V·α ≈ −r: the secant approximation of the inverse Jacobian of the residual.
//! The residuals are weighted by 1/tolerance, the scale of the convergence test (atol + rtol·|x|),
//! so values in different units count alike. Dependent columns (the newest kept first) are dropped in the QR
//! factorisation (modified Gram–Schmidt).

/// Relative size below which a column counts as dependent on the ones before it.
const DEPENDENT: f64 = 1e-10;

/// The quasi-Newton state of the iteration.
#[derive(Debug, Clone, Default)]
pub struct QuasiNewton {
    /// Macro steps whose columns are reused.
    reuse: usize,
    /// This step's columns (newest last): weighted Δr and Δx̃.
    v: Vec<Vec<f64>>,
    w: Vec<Vec<f64>>,
    /// Columns of the previous steps, newest step first.
    old: Vec<(Vec<Vec<f64>>, Vec<Vec<f64>>)>,
    /// The previous iterate's weighted residual and x̃.
    previous: Option<(Vec<f64>, Vec<f64>)>,
    /// The weights of this step.
    weights: Vec<f64>,
}

impl QuasiNewton {
    /// IQN-ILS reusing the columns of the last `reuse` macro steps.
    pub fn new(reuse: usize) -> QuasiNewton {
        QuasiNewton {
            reuse,
            ..QuasiNewton::default()
        }
    }

    /// A new macro step: this step's columns go to the reused ones.
    pub fn start_step(&mut self) {
        let v = std::mem::take(&mut self.v);
        let w = std::mem::take(&mut self.w);
        if self.reuse > 0 && !v.is_empty() {
            self.old.insert(0, (v, w));
            self.old.truncate(self.reuse);
        }
        self.previous = None;
        self.weights.clear();
    }

    /// The next guess from the last one's x̃ and residual r = x̃ − guess, each value weighted by
    /// 1/`tolerance` (its convergence tolerance); `omega` relaxes the first update when no columns
    /// are known. Weights are fixed at the step's first call.
    pub fn update(&mut self, guess: &mut [f64], x_tilde: &[f64], r: &[f64], tolerance: &[f64], omega: f64) {
        let n = guess.len();
        if self.weights.len() != n {
            self.weights = tolerance.iter().map(|s| 1.0 / s).collect();
            self.old.retain(|(v, _)| v.first().is_some_and(|c| c.len() == n));
        }
        let rw: Vec<f64> = r.iter().zip(&self.weights).map(|(r, w)| r * w).collect();
        if let Some((pr, px)) = self.previous.take() {
            self.v.push(rw.iter().zip(&pr).map(|(a, b)| a - b).collect());
            self.w.push(x_tilde.iter().zip(&px).map(|(a, b)| a - b).collect());
        }
        self.previous = Some((rw.clone(), x_tilde.to_vec()));
        let columns: Vec<(&Vec<f64>, &Vec<f64>)> = self
            .v
            .iter()
            .zip(&self.w)
            .rev()
            .chain(self.old.iter().flat_map(|(v, w)| v.iter().zip(w).rev()))
            .collect();
        match least_squares(&columns, &rw) {
            Some(update) => {
                for ((g, x), d) in guess.iter_mut().zip(x_tilde).zip(update) {
                    *g = x + d;
                }
            }
            None => {
                for (g, r) in guess.iter_mut().zip(r) {
                    *g += omega * r;
                }
            }
        }
    }
}

/// W·α with α minimising |V·α + r| over the independent columns (V, W) in order; None if none is.
fn least_squares(columns: &[(&Vec<f64>, &Vec<f64>)], r: &[f64]) -> Option<Vec<f64>> {
    let mut q: Vec<Vec<f64>> = Vec::new();
    let mut rr: Vec<Vec<f64>> = Vec::new();
    let mut kept: Vec<&Vec<f64>> = Vec::new();
    for &(v, w) in columns {
        let norm0 = dot(v, v).sqrt();
        if !(norm0 > 0.0 && norm0.is_finite()) {
            continue;
        }
        let mut u = v.clone();
        let mut coefficients = Vec::with_capacity(q.len() + 1);
        for qi in &q {
            let c = dot(qi, &u);
            for (a, b) in u.iter_mut().zip(qi) {
                *a -= c * b;
            }
            coefficients.push(c);
        }
        let norm = dot(&u, &u).sqrt();
        if norm <= DEPENDENT * norm0 {
            continue;
        }
        u.iter_mut().for_each(|a| *a /= norm);
        coefficients.push(norm);
        q.push(u);
        rr.push(coefficients);
        kept.push(w);
    }
    if q.is_empty() {
        return None;
    }
    // R·α = −Qᵀr, R upper triangular with column j's entries in rr[j].
    let m = q.len();
    let b: Vec<f64> = q.iter().map(|qi| -dot(qi, r)).collect();
    let mut alpha = vec![0.0; m];
    for i in (0..m).rev() {
        let mut s = b[i];
        for (j, a) in alpha.iter().enumerate().skip(i + 1) {
            s -= rr[j][i] * a;
        }
        alpha[i] = s / rr[i][i];
    }
    let mut out = vec![0.0; r.len()];
    for (a, w) in alpha.iter().zip(kept) {
        for (o, x) in out.iter_mut().zip(w) {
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
}
