//! Iterative strong coupling (intersystem iteration): every unit's state is saved, the units step, the
//! coupled values are exchanged, and — until their largest change is below atol + rtol·|value| — the
//! states are restored and the step is repeated with the new (optionally Aitken-relaxed) values.
//! |value| is the value's own magnitude, or (scale `peak`) the largest it has had in the run so far.
//!
//! A sweep steps the units either all from the same guesses (Jacobi sweep: every connection is
//! iterated) or one after another in a given order (Gauss–Seidel sweep: a unit gets the values of the
//! units stepped before it in the same sweep, and only the connections from units later in the order
//! are iterated). The Gauss–Seidel sweep of a two-unit force/displacement split is the classic
//! Dirichlet–Neumann iteration: one scalar interface force per connection, which Aitken's relaxation
//! makes converge in a few sweeps even where the plain iteration diverges.

use std::ops::Range;

use super::after::After;
use super::quasi_newton::QuasiNewton;
use super::{Algorithm, Coupled, OnFault, Route, RunError, StepStats};

/// What to do when a step does not converge within the iteration limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NonConvergence {
    /// Stop the run with [`RunError::NotConverged`].
    #[default]
    Error,
    /// Log a warning and accept the last iterate.
    Warn,
}

/// What the relative tolerance is relative to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ToleranceScale {
    /// The value's own magnitude in this iteration: |x|.
    #[default]
    Value,
    /// The largest magnitude the value has had at the converged steps so far, or now if larger: a
    /// value passing through zero keeps the tolerance of its peak, as results are compared.
    Peak,
}

/// Settings of the iteration.
#[derive(Debug, Clone, PartialEq)]
pub struct IterativeOptions {
    /// Absolute tolerance of the iterated values.
    pub atol: f64,
    /// Relative tolerance of the iterated values.
    pub rtol: f64,
    /// What `rtol` is relative to.
    pub scale: ToleranceScale,
    /// Most sweeps (unit steps) per macro step.
    pub max_iterations: u32,
    /// Aitken's dynamic relaxation (else the fixed factor `relaxation`).
    pub aitken: bool,
    /// The relaxation factor (fixed, or Aitken's first).
    pub relaxation: f64,
    /// What a step that does not converge does.
    pub on_non_convergence: NonConvergence,
    /// The iteration diverges once the largest change of a coupled value exceeds this multiple of
    /// the smallest such change seen in the step (or is not finite).
    pub divergence: f64,
    /// What a diverging step does: stop with [`RunError::Diverged`], or warn and take the step
    /// explicitly (one sweep from the values at the step's start).
    pub on_divergence: OnFault,
    /// Sweep the units one after another (Gauss–Seidel) rather than all from the same guesses.
    pub gauss_seidel: bool,
    /// The sweep order by unit index (empty: the system's order; missing units are appended).
    pub order: Vec<usize>,
    /// The strongly coupled group by unit index (empty: every unit): only these units are iterated
    /// and rolled back; the others step once per macro step after the group has converged, in
    /// `order`, with the newest values (a Gauss–Seidel step), and their outputs enter the group one
    /// macro step late.
    pub group: Vec<usize>,
}

impl Default for IterativeOptions {
    fn default() -> IterativeOptions {
        IterativeOptions {
            atol: 1e-10,
            rtol: 1e-8,
            scale: ToleranceScale::Value,
            max_iterations: 50,
            aitken: false,
            relaxation: 1.0,
            on_non_convergence: NonConvergence::Error,
            divergence: 1e6,
            on_divergence: OnFault::Stop,
            gauss_seidel: true,
            order: Vec::new(),
            group: Vec::new(),
        }
    }
}

/// How the first guess of a macro step is made from the converged values of the previous steps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Predictor {
    /// The values at t (what Jacobi would use).
    #[default]
    Constant,
    /// Linear extrapolation from t − h and t: 2·x(t) − x(t − h).
    Linear,
    /// Quadratic extrapolation from t − 2h, t − h and t: 3·x(t) − 3·x(t − h) + x(t − 2h).
    Quadratic,
}

/// Iterative coupling with rollback.
#[derive(Debug, Clone, Default)]
pub struct Iterative {
    /// The settings.
    pub options: IterativeOptions,
    /// The first guess of each macro step (set with [`Iterative::with_predictor`]).
    predictor: Predictor,
    /// Interface quasi-Newton updates instead of relaxation (set with [`Iterative::with_quasi_newton`]).
    quasi_newton: Option<QuasiNewton>,
    /// The values the last sweep produced (x̃), for the quasi-Newton update.
    x_tilde: Vec<f64>,
    /// The iterated values at the starts of the previous macro steps, newest first.
    history: Vec<Vec<f64>>,
    /// The iterated connections: (destination unit, index of the connection into it).
    iterated: Vec<(usize, usize)>,
    /// The iterated connections, resolved.
    routes: Vec<Route>,
    /// Per member (in sweep order), the range of its iterated connections in `iterated`.
    spans: Vec<Range<usize>>,
    /// Per unit, its connections that are not iterated (gathered before each of its steps).
    plain: Vec<Vec<Route>>,
    /// The iterated units, in sweep order.
    members: Vec<usize>,
    /// The units stepped once after the group, in order (set up in `prepare`).
    after: After,
    /// Threads to step the units after the group on ([`Iterative::with_threads`]).
    threads: usize,
    /// The guesses of the iterated values, in `iterated` order.
    guess: Vec<f64>,
    first_guess: Vec<f64>,
    residual: Vec<f64>,
    previous_residual: Vec<f64>,
    /// Per iterated value, its largest magnitude at the converged steps so far (scale `peak`).
    peak: Vec<f64>,
    /// Per iterated value, atol + rtol·|value| of the last sweep: its convergence tolerance.
    tolerance: Vec<f64>,
}

impl Iterative {
    /// Iterative coupling with `options`.
    pub fn new(options: IterativeOptions) -> Iterative {
        Iterative {
            options,
            ..Iterative::default()
        }
    }

    /// The same coupling with the first guess of each step made by `predictor`.
    pub fn with_predictor(mut self, predictor: Predictor) -> Iterative {
        self.predictor = predictor;
        self
    }

    /// The same coupling with IQN-ILS updates reusing the last `reuse` macro steps' secant columns
    /// (the relaxation factor still makes the first update of a run), with `adaptive` mixing of the
    /// residual the columns do not explain (module `quasi_newton`).
    pub fn with_quasi_newton(mut self, reuse: usize, adaptive: bool) -> Iterative {
        let qn = QuasiNewton::new(reuse);
        self.quasi_newton = Some(if adaptive { qn.with_adaptive_mixing() } else { qn });
        self
    }

    /// The same coupling stepping the units outside the group on up to `threads` threads (0 or 1:
    /// in order on the caller's), where that gives the same values as in order: a unit that takes an
    /// input from an earlier one of them still steps after it (module `after`).
    pub fn with_threads(mut self, threads: usize) -> Iterative {
        self.threads = threads;
        self
    }

    /// The first guess from the values at t (`first_guess`) and the history; records the values.
    fn predict(&mut self) {
        let x = &self.first_guess;
        self.guess.clone_from(x);
        let same = |v: &Vec<f64>| v.len() == x.len();
        match (self.predictor, self.history.first(), self.history.get(1)) {
            (Predictor::Quadratic, Some(x1), Some(x2)) if same(x1) && same(x2) => {
                for (((g, a), b), c) in self.guess.iter_mut().zip(x).zip(x1).zip(x2) {
                    *g = 3.0 * a - 3.0 * b + c;
                }
            }
            (Predictor::Linear | Predictor::Quadratic, Some(x1), _) if same(x1) => {
                for ((g, a), b) in self.guess.iter_mut().zip(x).zip(x1) {
                    *g = 2.0 * a - b;
                }
            }
            _ => {}
        }
        let keep = match self.predictor {
            Predictor::Constant => 0,
            Predictor::Linear => 1,
            Predictor::Quadratic => 2,
        };
        if keep > 0 {
            let mut slot = if self.history.len() >= keep {
                self.history.pop().unwrap_or_default()
            } else {
                Vec::new()
            };
            slot.clone_from(x);
            self.history.insert(0, slot);
        }
    }

    fn sweep(&mut self, coupled: &mut Coupled, t: f64, h: f64) -> Result<(), RunError> {
        let o = &self.options;
        if !o.gauss_seidel {
            for &u in &self.members {
                coupled.gather(u);
            }
        }
        for (&u, span) in self.members.iter().zip(&self.spans) {
            if o.gauss_seidel {
                coupled.gather_routes(&self.plain[u]);
            }
            let span = span.clone();
            coupled.set_routes(&self.routes[span.clone()], &self.guess[span]);
            coupled.slots[u]
                .advance(t, h, false)
                .map_err(|e| RunError::unit(t, e))?;
        }
        Ok(())
    }

    /// Steps the units outside the group once, with the newest values, as in order.
    fn step_after(&mut self, coupled: &mut Coupled, t: f64, h: f64) -> Result<(), RunError> {
        self.after.step(coupled, t, h)
    }

    /// The residuals r = x̃ − guess and their tolerances atol + rtol·|value| (into `residual`,
    /// `tolerance`); the largest scaled change |r|/tolerance (∞ if one is NaN: ∞ − ∞, ∞/∞ is no
    /// convergence) and the largest |r| (∞ if one is not finite). Maxima in lanes: the same numbers
    /// in any order.
    fn residuals(&mut self) -> (f64, f64) {
        const LANES: usize = 4;
        let n = self.x_tilde.len();
        let (atol, rtol) = (self.options.atol, self.options.rtol);
        let peak_scale = self.options.scale == ToleranceScale::Peak;
        self.peak.resize(n, 0.0);
        self.residual.resize(n, 0.0);
        self.tolerance.resize(n, 0.0);
        let (mut scaled, mut change) = ([0.0f64; LANES], [0.0f64; LANES]);
        let (mut nan, mut infinite) = ([false; LANES], [false; LANES]);
        let values = self
            .x_tilde
            .iter()
            .zip(&self.guess)
            .zip(&self.peak)
            .zip(self.residual.iter_mut().zip(self.tolerance.iter_mut()));
        for (k, (((&new, &g), &peak), (r_out, tolerance))) in values.enumerate() {
            let r = new - g;
            let magnitude = if peak_scale {
                new.abs().max(peak)
            } else {
                new.abs()
            };
            *r_out = r;
            *tolerance = atol + rtol * magnitude;
            let s = r.abs() / *tolerance;
            let lane = k % LANES;
            nan[lane] |= s.is_nan();
            infinite[lane] |= !r.is_finite();
            scaled[lane] = scaled[lane].max(s);
            change[lane] = change[lane].max(r.abs());
        }
        let max = |a: [f64; LANES], bad: [bool; LANES]| {
            if bad.contains(&true) {
                f64::INFINITY
            } else {
                a.into_iter().fold(0.0, f64::max)
            }
        };
        (max(scaled, nan), max(change, infinite))
    }

    /// A diverging step: [`RunError::Diverged`], or (continue) one explicit sweep from the first
    /// guesses after restoring the states.
    fn diverged(
        &mut self,
        coupled: &mut Coupled,
        t: f64,
        h: f64,
        iterations: u32,
        first: f64,
        last: f64,
    ) -> Result<StepStats, RunError> {
        let error = RunError::Diverged {
            time: t,
            iterations,
            first,
            last,
        };
        if self.options.on_divergence == OnFault::Stop {
            return Err(error);
        }
        log::warn!("{error}");
        log::warn!("at t = {t} s: taking this step explicitly (one sweep from the values at t)");
        for &u in &self.members {
            coupled.slots[u].restore().map_err(|e| RunError::unit(t, e))?;
        }
        self.guess.clone_from(&self.first_guess);
        self.sweep(coupled, t, h)?;
        self.step_after(coupled, t, h)?;
        Ok(StepStats {
            iterations: iterations + 1,
            converged: false,
            residual: last,
            fell_back: true,
        })
    }
}

impl Algorithm for Iterative {
    fn name(&self) -> &'static str {
        "iterative"
    }

    fn prepare(&mut self, coupled: &mut Coupled) -> Result<(), RunError> {
        let n = coupled.slots.len();
        if let Some(&bad) = self.options.group.iter().find(|&&i| i >= n) {
            return Err(RunError::Settings(format!("coupling group: no unit {bad}")));
        }
        let in_group = |u: usize| self.options.group.is_empty() || self.options.group.contains(&u);
        if let Some(slot) = coupled
            .slots
            .iter()
            .enumerate()
            .filter(|&(u, _)| in_group(u))
            .map(|(_, s)| s)
            .find(|s| !s.instance.can_save_state())
        {
            return Err(RunError::Settings(format!(
                "iterative coupling needs every unit to save and restore its state, but \"{}\" does not declare \
                 canGetAndSetFMUstate=\"true\"; use jacobi or gauss-seidel",
                slot.instance.name()
            )));
        }
        if !(self.options.divergence > 1.0) {
            return Err(RunError::Settings(format!(
                "the divergence factor must be > 1, not {}",
                self.options.divergence
            )));
        }
        if self.options.max_iterations == 0 {
            return Err(RunError::Settings(
                "the maximum number of iterations must be at least 1".into(),
            ));
        }
        if let Some(&bad) = self.options.order.iter().find(|&&i| i >= n) {
            return Err(RunError::Settings(format!("iteration order: no unit {bad}")));
        }
        for i in 0..n {
            if !self.options.order.contains(&i) {
                self.options.order.push(i);
            }
        }
        let group = &self.options.group;
        let in_group = |u: usize| group.is_empty() || group.contains(&u);
        self.members = self
            .options
            .order
            .iter()
            .copied()
            .filter(|&u| in_group(u))
            .collect();
        let after = self
            .options
            .order
            .iter()
            .copied()
            .filter(|&u| !in_group(u))
            .collect();
        self.after = After::new(coupled, after, self.threads)?;
        let position = |u: usize| self.members.iter().position(|&x| x == u).unwrap_or(0);
        self.iterated.clear();
        for &u in &self.members {
            for k in 0..coupled.incoming(u) {
                let from = coupled.incoming_from(u, k);
                // Values from outside the group are those of the last macro step: not iterated.
                if in_group(from) && (!self.options.gauss_seidel || position(from) >= position(u)) {
                    self.iterated.push((u, k));
                }
            }
        }
        self.routes = self.iterated.iter().map(|&(u, k)| coupled.route(u, k)).collect();
        self.spans = self
            .members
            .iter()
            .map(|&u| {
                let start = self.iterated.iter().position(|&(v, _)| v == u).unwrap_or(0);
                let len = self.iterated.iter().filter(|&&(v, _)| v == u).count();
                start..start + len
            })
            .collect();
        let iterated: std::collections::HashSet<(usize, usize)> = self.iterated.iter().copied().collect();
        self.plain = (0..n)
            .map(|u| {
                (0..coupled.incoming(u))
                    .filter(|&k| !iterated.contains(&(u, k)))
                    .map(|k| coupled.route(u, k))
                    .collect()
            })
            .collect();
        Ok(())
    }

    fn step(&mut self, coupled: &mut Coupled, t: f64, h: f64) -> Result<StepStats, RunError> {
        let fail = |e| RunError::unit(t, e);
        let (aitken, max_iterations) = (self.options.aitken, self.options.max_iterations);
        for &u in &self.members {
            coupled.slots[u].save().map_err(fail)?;
        }
        // The values at t (what Jacobi would use); the first guess extrapolates them by the predictor.
        coupled.route_values(&self.routes, &mut self.first_guess);
        self.predict();
        if let Some(qn) = &mut self.quasi_newton {
            qn.start_step();
        }
        let mut omega = self.options.relaxation;
        let mut residual = f64::INFINITY;
        let mut smallest = f64::INFINITY;
        let mut iterations = 0;
        while iterations < max_iterations {
            if iterations > 0 {
                for &u in &self.members {
                    coupled.slots[u].restore().map_err(fail)?;
                }
            }
            iterations += 1;
            self.sweep(coupled, t, h)?;
            std::mem::swap(&mut self.residual, &mut self.previous_residual);
            coupled.route_values(&self.routes, &mut self.x_tilde);
            let (scaled, change) = self.residuals();
            residual = scaled;
            if residual <= 1.0 {
                for (p, x) in self.peak.iter_mut().zip(&self.x_tilde) {
                    *p = p.max(x.abs());
                }
                self.step_after(coupled, t, h)?;
                return Ok(StepStats {
                    iterations,
                    converged: true,
                    residual,
                    fell_back: false,
                });
            }
            // The scaled change saturates near 1/rtol as values blow up; the absolute one does not.
            smallest = smallest.min(change);
            if !change.is_finite() || change > self.options.divergence * smallest {
                return self.diverged(coupled, t, h, iterations, smallest, change);
            }
            if let Some(qn) = &mut self.quasi_newton {
                qn.update(
                    &mut self.guess,
                    &self.x_tilde,
                    &self.residual,
                    &self.tolerance,
                    omega,
                );
                continue;
            }
            if aitken && iterations > 1 {
                let mut num = 0.0;
                let mut den = 0.0;
                for (r, p) in self.residual.iter().zip(&self.previous_residual) {
                    let d = r - p;
                    num += p * d;
                    den += d * d;
                }
                if den > 0.0 {
                    omega = -omega * num / den;
                }
            }
            for (g, r) in self.guess.iter_mut().zip(&self.residual) {
                *g += omega * r;
            }
        }
        if residual.is_nan() || self.options.on_non_convergence == NonConvergence::Error {
            return Err(RunError::NotConverged {
                time: t,
                iterations,
                residual,
            });
        }
        log::warn!(
            "at t = {t} s: the coupled values did not converge in {iterations} iterations (scaled change \
             {residual:.3e}); accepting the last iterate"
        );
        self.step_after(coupled, t, h)?;
        Ok(StepStats {
            iterations,
            converged: false,
            residual,
            fell_back: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn guesses(predictor: Predictor, values: &[f64]) -> Vec<f64> {
        let mut it = Iterative::new(IterativeOptions::default()).with_predictor(predictor);
        values
            .iter()
            .map(|&v| {
                it.first_guess = vec![v];
                it.predict();
                it.guess[0]
            })
            .collect()
    }

    #[test]
    fn predictors_extrapolate_the_previous_steps() {
        let x = [1.0, 2.0, 4.0, 7.0];
        assert_eq!(guesses(Predictor::Constant, &x), x);
        assert_eq!(guesses(Predictor::Linear, &x), [1.0, 3.0, 6.0, 10.0]);
        // Quadratic: linear until three values are known; exact on x = 1 + n(n+1)/2.
        assert_eq!(guesses(Predictor::Quadratic, &x), [1.0, 3.0, 7.0, 11.0]);
    }
}
