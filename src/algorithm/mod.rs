//! Master algorithms behind one interface ([`Algorithm`]): Jacobi, Gauss–Seidel and iterative strong
//! coupling with rollback; and the run loop ([`run`]) that advances a system over communication
//! points `start + n·h`.

mod after;
mod coupled;
mod gauss_seidel;
mod iterative;
mod jacobi;
mod quasi_newton;

pub use coupled::{Coupled, Ports, Route, Slot};
pub use gauss_seidel::GaussSeidel;
pub use iterative::{Iterative, IterativeOptions, NonConvergence, Predictor, ToleranceScale};
pub use jacobi::Jacobi;

use std::collections::HashSet;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use crate::fmi2::{Fmi2Error, Status};
use crate::system::Resolved;

/// What one macro step took.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StepStats {
    /// How many times each unit stepped (1 for the non-iterative algorithms).
    pub iterations: u32,
    /// Whether the coupled values converged (always true for the non-iterative algorithms).
    pub converged: bool,
    /// The last scaled change of the coupled inputs (≤ 1 means converged; 0 if not iterating).
    pub residual: f64,
    /// The iteration diverged and the step was taken explicitly instead (`OnFault::Continue`).
    pub fell_back: bool,
}

/// A strategy that advances all units over one macro step.
pub trait Algorithm: Send {
    /// A short name ("jacobi", "gauss-seidel", "iterative").
    fn name(&self) -> &'static str;

    /// Called once after initialization; checks the units can do what the algorithm needs.
    fn prepare(&mut self, _coupled: &mut Coupled) -> Result<(), RunError> {
        Ok(())
    }

    /// Advances every unit from `t` to `t + h`; on return every observed value is at `t + h`.
    fn step(&mut self, coupled: &mut Coupled, t: f64, h: f64) -> Result<StepStats, RunError>;
}

/// Why a run stopped early.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// A unit answered an error (or the master refused a call the state forbids).
    #[error("{}{source}", if time.is_nan() { String::new() } else { format!("at t = {time} s: ") })]
    Unit {
        /// The communication point at the start of the failing step, s.
        time: f64,
        /// The call and the unit's message.
        #[source]
        source: Fmi2Error,
    },
    /// Iterative coupling did not converge and the options make that an error.
    #[error("at t = {time} s: the coupled inputs did not converge in {iterations} iterations (scaled change {residual:.3e} > 1)")]
    NotConverged {
        /// The communication point at the start of the step, s.
        time: f64,
        /// Iterations made.
        iterations: u32,
        /// The last scaled change.
        residual: f64,
    },
    /// A unit produced a NaN or infinite value (reported at the communication point it appeared).
    #[error("at t = {time} s: {component}.{variable} = {value} (not finite); the run stops (--on-fault continue goes on)")]
    NonFinite {
        /// The communication point, s.
        time: f64,
        /// The component.
        component: String,
        /// The variable.
        variable: String,
        /// The value (NaN or ±inf).
        value: f64,
    },
    /// Iterative coupling diverged: the coupled values grew from sweep to sweep (or became non-finite).
    #[error("at t = {time} s: the coupling iteration diverges: the largest change of a coupled value grew from {first:.3e} to {last:.3e} in {iterations} sweeps; the run stops (--on-fault continue takes the step explicitly)")]
    Diverged {
        /// The communication point at the start of the step, s.
        time: f64,
        /// Sweeps made.
        iterations: u32,
        /// The smallest change of a coupled value seen in the step.
        first: f64,
        /// The last change.
        last: f64,
    },
    /// A unit answered `fmi2DoStep` with `fmi2Discard` without asking to end the simulation.
    #[error("at t = {time} s: {component}: fmi2DoStep returned fmi2Discard without asking to end the simulation (fmi2Terminated is {terminated}); its last successful time is {}{}", last_successful_time.map_or_else(|| "not given".to_string(), |t| format!("{t} s")), if message.is_empty() { String::new() } else { format!(": {message}") })]
    Discarded {
        /// The communication point at the start of the discarded step, s.
        time: f64,
        /// The component.
        component: String,
        /// `fmi2GetBooleanStatus(fmi2Terminated)` as answered ("false" or "not given").
        terminated: &'static str,
        /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`, s.
        last_successful_time: Option<f64>,
        /// What the unit logged.
        message: String,
    },
    /// The run's settings are unusable.
    #[error("{0}")]
    Settings(String),
    /// The observer (recorder) failed.
    #[error("recording: {0}")]
    Record(#[from] std::io::Error),
    /// The run was asked to stop (Ctrl-C); every completed step was recorded.
    #[error("interrupted at t = {time} s; the results up to there are kept")]
    Interrupted {
        /// The last communication point reached, s.
        time: f64,
    },
}

impl RunError {
    /// A unit error at `time`.
    pub fn unit(time: f64, source: Fmi2Error) -> RunError {
        RunError::Unit { time, source }
    }
}

/// Start, stop, step and what to tell the units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings {
    /// Start time, s.
    pub start: f64,
    /// Stop time, s.
    pub stop: f64,
    /// Macro (communication) step, s.
    pub step: f64,
    /// Tolerance passed to `fmi2SetupExperiment`, if any.
    pub tolerance: Option<f64>,
    /// Turn on the units' debug logging.
    pub logging: bool,
    /// Run every unit in a child process of its own, so a unit that crashes cannot take the master down.
    pub isolate: bool,
    /// What a numerical fault (a non-finite value, a diverging iteration) does.
    pub on_fault: OnFault,
}

/// What the master does when it detects a numerical fault.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum OnFault {
    /// Stop the run with an error naming the time, the unit and the cause.
    #[default]
    Stop,
    /// Report the fault (time, unit, cause) as a warning and go on.
    Continue,
}

impl RunSettings {
    /// The number of macro steps: the last communication point is `stop` (a final partial step is
    /// shortened to land on it).
    pub fn steps(&self) -> Result<u64, RunError> {
        let span = self.stop - self.start;
        if !(self.step > 0.0 && self.step.is_finite()) {
            return Err(RunError::Settings(format!(
                "the step size must be positive, not {}",
                self.step
            )));
        }
        if !(span >= 0.0 && span.is_finite()) {
            return Err(RunError::Settings(format!(
                "the stop time {} must not be before the start time {}",
                self.stop, self.start
            )));
        }
        let n = (span / self.step * (1.0 - 1e-12)).ceil();
        if n > 1e12 {
            return Err(RunError::Settings(format!("{n} steps are too many")));
        }
        // n is a non-negative whole number below 1e12.
        #[allow(clippy::cast_possible_truncation, clippy::cast_sign_loss)]
        Ok(n as u64)
    }

    /// Communication point `n`: `start + n·h`, the last one exactly `stop`.
    pub fn point(&self, n: u64, steps: u64) -> f64 {
        if n >= steps {
            self.stop
        } else {
            // Step counts are far below 2^53.
            #[allow(clippy::cast_precision_loss)]
            let t = self.start + n as f64 * self.step;
            t
        }
    }
}

/// Receives the state after initialization and after every macro step.
pub trait Observer {
    /// Called once before the first step, to choose what to observe.
    fn attach(&mut self, _resolved: &Resolved, _coupled: &mut Coupled) -> Result<(), RunError> {
        Ok(())
    }
    /// Called at `t` = start and after each step (step index `n`, 0 for the start; `last` for the
    /// final point).
    fn observe(
        &mut self,
        n: u64,
        t: f64,
        last: bool,
        coupled: &Coupled,
        stats: &StepStats,
    ) -> Result<(), RunError>;
    /// Called once at the end (also after an error).
    fn finish(&mut self) -> Result<(), RunError> {
        Ok(())
    }
}

/// What a run did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunSummary {
    /// Macro steps taken.
    pub steps: u64,
    /// Iterations per step (for the iterative algorithm; all 1 otherwise).
    pub iterations: Vec<u32>,
    /// Steps that did not converge (accepted with a warning).
    pub not_converged: u64,
    /// The time reached, s.
    pub end_time: f64,
    /// Numerical faults reported and gone past (`OnFault::Continue`): non-finite values and
    /// diverged iterations, one per variable and communication point.
    pub faults: u64,
    /// The component that ended the run early by answering `fmi2Discard` with `fmi2Terminated`
    /// (the run then ends at its `fmi2LastSuccessfulTime`, [`RunSummary::end_time`]).
    pub terminated_by: Option<String>,
}

/// A pool of `workers` threads named `name-{i}` kept for a run (None for no workers); `threads`
/// is the count the error message gives.
fn stepping_pool(
    workers: usize,
    name: &'static str,
    threads: usize,
) -> Result<Option<Arc<rayon::ThreadPool>>, RunError> {
    if workers == 0 {
        return Ok(None);
    }
    rayon::ThreadPoolBuilder::new()
        .num_threads(workers)
        .thread_name(move |i| format!("{name}-{i}"))
        .build()
        .map(|pool| Some(Arc::new(pool)))
        .map_err(|e| RunError::Settings(format!("cannot start {threads} stepping threads: {e}")))
}

/// Instantiates, initializes and runs `resolved` with `algorithm`; the observer sees every step.
/// On an error the observer has received every completed step (and `finish`).
pub fn run(
    resolved: &Resolved,
    algorithm: &mut dyn Algorithm,
    settings: &RunSettings,
    observer: &mut dyn Observer,
    progress: &mut dyn FnMut(u64, u64),
) -> Result<RunSummary, RunError> {
    run_cancellable(
        resolved,
        algorithm,
        settings,
        observer,
        progress,
        &AtomicBool::new(false),
    )
}

/// [`run`], stopping with [`RunError::Interrupted`] at the next communication point once `cancel`
/// is set (units are freed, the observer finished).
pub fn run_cancellable(
    resolved: &Resolved,
    algorithm: &mut dyn Algorithm,
    settings: &RunSettings,
    observer: &mut dyn Observer,
    progress: &mut dyn FnMut(u64, u64),
    cancel: &AtomicBool,
) -> Result<RunSummary, RunError> {
    let steps = settings.steps()?;
    let mut coupled = Coupled::instantiate_with(resolved, settings.logging, settings.isolate)?;
    observer.attach(resolved, &mut coupled)?;
    let result = run_steps(
        resolved,
        algorithm,
        settings,
        observer,
        progress,
        &mut coupled,
        steps,
        cancel,
    );
    let finished = observer.finish();
    let summary = result?;
    finished?;
    coupled.terminate()?;
    Ok(summary)
}

fn run_steps(
    resolved: &Resolved,
    algorithm: &mut dyn Algorithm,
    settings: &RunSettings,
    observer: &mut dyn Observer,
    progress: &mut dyn FnMut(u64, u64),
    coupled: &mut Coupled,
    steps: u64,
    cancel: &AtomicBool,
) -> Result<RunSummary, RunError> {
    coupled.initialize(resolved, settings.start, Some(settings.stop), settings.tolerance)?;
    algorithm.prepare(coupled)?;
    let mut summary = RunSummary {
        end_time: settings.start,
        ..RunSummary::default()
    };
    let initial = StepStats {
        iterations: 0,
        converged: true,
        residual: 0.0,
        fell_back: false,
    };
    observer.observe(0, settings.start, steps == 0, coupled, &initial)?;
    let mut reported = HashSet::new();
    summary.faults += check_finite(coupled, settings.start, settings.on_fault, &mut reported)?;
    for n in 0..steps {
        let t = settings.point(n, steps);
        if cancel.load(Ordering::Relaxed) {
            return Err(RunError::Interrupted { time: t });
        }
        let t_next = settings.point(n + 1, steps);
        let stats = match algorithm.step(coupled, t, t_next - t) {
            Ok(stats) => stats,
            Err(e) => {
                let Some(u) = discarded_by(&e, coupled) else {
                    return Err(e);
                };
                let end = end_on_discard(coupled, u, t, t_next)?;
                coupled.time = end;
                summary.steps = n + 1;
                summary.end_time = end;
                summary.iterations.push(1);
                summary.terminated_by = Some(coupled.names[u].clone());
                observer.observe(n + 1, end, true, coupled, &initial)?;
                summary.faults += check_finite(coupled, end, settings.on_fault, &mut reported)?;
                progress(steps, steps);
                return Ok(summary);
            }
        };
        coupled.time = t_next;
        summary.steps = n + 1;
        summary.end_time = t_next;
        summary.iterations.push(stats.iterations);
        if !stats.converged {
            summary.not_converged += 1;
        }
        observer.observe(n + 1, t_next, n + 1 == steps, coupled, &stats)?;
        summary.faults += check_finite(coupled, t_next, settings.on_fault, &mut reported)?;
        summary.faults += u64::from(stats.fell_back);
        progress(n + 1, steps);
    }
    Ok(summary)
}

/// The unit whose `fmi2DoStep` answered `fmi2Discard`, if that is what `error` is.
fn discarded_by(error: &RunError, coupled: &Coupled) -> Option<usize> {
    match error {
        RunError::Unit {
            source:
                Fmi2Error::Status {
                    instance,
                    function: "fmi2DoStep",
                    status: Status::Discard,
                    ..
                },
            ..
        } => coupled.names.iter().position(|n| n == instance),
        _ => None,
    }
}

/// Unit `u` discarded the step from `t` to `t_next`: if it asks to end the simulation
/// (`fmi2Terminated`), reads its values at `fmi2LastSuccessfulTime` and returns that time (the
/// other units keep the values read last); otherwise the run stops with [`RunError::Discarded`].
fn end_on_discard(coupled: &mut Coupled, u: usize, t: f64, t_next: f64) -> Result<f64, RunError> {
    let name = coupled.names[u].clone();
    let slot = &mut coupled.slots[u];
    let status = slot.instance.step_status().map_err(|e| RunError::unit(t, e))?;
    // A time outside the step is not one the unit reached in it; the step's start is.
    let reached = status
        .last_successful_time
        .filter(|&tl| tl >= t && tl <= t_next)
        .unwrap_or(t);
    if status.terminated != Some(true) {
        return Err(RunError::Discarded {
            time: t,
            component: name,
            terminated: if status.terminated.is_some() {
                "false"
            } else {
                "not given"
            },
            last_successful_time: status.last_successful_time,
            message: status.message,
        });
    }
    slot.read_observed().map_err(|e| RunError::unit(reached, e))?;
    log::warn!(
        "{name} asked to end the simulation at t = {reached} s (fmi2DoStep answered fmi2Discard, \
         fmi2Terminated is true); the run ends there{}",
        if status.message.is_empty() {
            String::new()
        } else {
            format!(": {}", status.message)
        }
    );
    Ok(reached)
}

/// Stops at the first non-finite observed value (after it was recorded), or with
/// [`OnFault::Continue`] warns once per variable and counts every occurrence.
fn check_finite(
    coupled: &Coupled,
    t: f64,
    on_fault: OnFault,
    reported: &mut HashSet<(usize, String)>,
) -> Result<u64, RunError> {
    let found = coupled.non_finite();
    let count = found.len() as u64;
    for (u, variable, value) in found {
        let component = coupled.names.get(u).cloned().unwrap_or_default();
        if on_fault == OnFault::Stop {
            return Err(RunError::NonFinite {
                time: t,
                component,
                variable,
                value,
            });
        }
        if reported.insert((u, variable.clone())) {
            log::warn!(
                "at t = {t} s: {component}.{variable} = {value} (not finite); recorded as is, going on \
                 (--on-fault continue; later occurrences are counted, not shown)"
            );
        }
    }
    Ok(count)
}

/// An observer that keeps nothing.
#[derive(Debug, Default)]
pub struct Discard;

impl Observer for Discard {
    fn observe(
        &mut self,
        _n: u64,
        _t: f64,
        _last: bool,
        _c: &Coupled,
        _s: &StepStats,
    ) -> Result<(), RunError> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(start: f64, stop: f64, step: f64) -> RunSettings {
        RunSettings {
            start,
            stop,
            step,
            tolerance: None,
            logging: false,
            isolate: false,
            on_fault: OnFault::Stop,
        }
    }

    /// Communication points start + n·h, the last one exactly stop: 0 … 1 by 0.3 is 0, 0.3, 0.6, 0.9
    /// and 1 (four steps, the last shortened); 0 … 1 by 0.1 is ten steps although 1/0.1 rounds to
    /// 10.000000000000002; an empty span is no step.
    #[test]
    fn steps_and_points_land_on_the_stop_time() {
        let s = settings(0.0, 1.0, 0.3);
        let n = s.steps().unwrap_or(0);
        assert_eq!(n, 4);
        let points: Vec<f64> = (0..=n).map(|i| s.point(i, n)).collect();
        for (got, want) in points.iter().zip([0.0, 0.3, 0.6, 0.9, 1.0]) {
            assert!((got - want).abs() < 1e-15, "{points:?}");
        }
        assert_eq!(s.point(n + 3, n), 1.0);
        assert_eq!(settings(0.0, 1.0, 0.1).steps().ok(), Some(10));
        assert_eq!(settings(2.0, 2.0, 0.1).steps().ok(), Some(0));
        let s = settings(10.0, 12.0, 0.5);
        assert_eq!(s.steps().ok(), Some(4));
        assert_eq!(s.point(1, 4), 10.5);
    }

    #[test]
    fn unusable_settings_are_refused() {
        for (start, stop, step) in [
            (0.0, 1.0, 0.0),
            (0.0, 1.0, -0.1),
            (0.0, 1.0, f64::INFINITY),
            (0.0, 1.0, f64::NAN),
            (1.0, 0.0, 0.1),
            (0.0, f64::INFINITY, 0.1),
            (0.0, f64::NAN, 0.1),
            (0.0, 1e3, 1e-10),
        ] {
            assert!(
                matches!(settings(start, stop, step).steps(), Err(RunError::Settings(_))),
                "{start} {stop} {step}"
            );
        }
        // About 1e12 steps are still allowed: the limit is just above.
        let n = settings(0.0, 1.0, 1e-12).steps().unwrap_or(0);
        assert!(n.abs_diff(1_000_000_000_000) <= 1, "{n}");
    }

    /// Ports keep one slot per variable and base type, in the order added; Integer values are rounded
    /// (and clamped to i32), Booleans are "≠ 0"; `values` lists Real, then Integer, then Boolean slots
    /// and `set_values` takes them back in that order.
    #[test]
    fn ports_store_each_base_type_in_its_own_slots() {
        use crate::fmi2::BaseType;
        let mut p = Ports::default();
        assert_eq!(p.add(BaseType::Real, 5), 0);
        assert_eq!(p.add(BaseType::Integer, 7), 0);
        assert_eq!(p.add(BaseType::Real, 9), 1);
        assert_eq!(p.add(BaseType::Integer, 8), 1);
        assert_eq!(p.add(BaseType::Boolean, 5), 0);
        assert_eq!(p.add(BaseType::Boolean, 6), 1);
        assert_eq!(p.add(BaseType::Real, 5), 0, "added once");
        p.set(BaseType::Real, 1, -2.5);
        p.set(BaseType::Integer, 0, 2.6);
        p.set(BaseType::Integer, 1, -1e12);
        p.set(BaseType::Boolean, 0, 0.5);
        p.set(BaseType::Boolean, 1, 0.0);
        assert_eq!(p.get(BaseType::Real, 1), -2.5);
        assert_eq!(p.get(BaseType::Integer, 0), 3.0);
        assert_eq!(p.get(BaseType::Integer, 1), f64::from(i32::MIN));
        assert_eq!(
            (p.get(BaseType::Boolean, 0), p.get(BaseType::Boolean, 1)),
            (1.0, 0.0)
        );
        assert!(p.get(BaseType::Real, 2).is_nan() && p.get(BaseType::Integer, 5).is_nan());
        let mut v = Vec::new();
        p.values(&mut v);
        assert_eq!(v, [0.0, -2.5, 3.0, f64::from(i32::MIN), 1.0, 0.0]);
        assert_eq!(p.set_values(&[1.5, 2.0, -4.4, 7.0, 0.0, 3.0]), 6);
        v.clear();
        p.values(&mut v);
        assert_eq!(v, [1.5, 2.0, -4.0, 7.0, 0.0, 1.0]);
        assert_eq!(p.non_finite().count(), 0);
        p.set(BaseType::Real, 0, f64::NAN);
        assert_eq!(p.non_finite().map(|(vr, _)| vr).collect::<Vec<_>>(), [5]);
    }

    #[test]
    fn gauss_seidel_order_by_names_keeps_the_first_mention() {
        let names: Vec<String> = ["a", "b", "c"].iter().map(|s| s.to_string()).collect();
        let gs = GaussSeidel::by_names(&names, &["c", "a", "c"]);
        assert_eq!(gs.map(|g| g.order).ok(), Some(vec![2, 0]));
        assert!(matches!(
            GaussSeidel::by_names(&names, &["d"]),
            Err(RunError::Settings(_))
        ));
    }
}
