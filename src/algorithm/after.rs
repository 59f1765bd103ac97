//! The units outside the iterative algorithm's group: stepped once per macro step after the group
//! has converged, in order, each with the newest values (a Gauss–Seidel step) — on a pool of threads
//! where that gives the same values.
//!
//! The order is cut into stages: a unit starts a new stage when it takes an input from a unit before
//! it in the current stage. Within a stage no unit reads another one's output from this step, so
//! gathering every input of the stage first and then stepping its units in any order, or at once,
//! gives exactly what stepping them one after another does (an input from a unit later in the order
//! still sees that unit's value of the last step, as it does in order). Without an after → after
//! connection the whole order is one stage; a chain of them falls back to stepping one by one.
//!
//! A stage with several units steps them on `threads` threads: the caller and the threads of a pool
//! kept for the run take its units one at a time until none is left (so a thread the machine starts
//! late delays no one else's share; each instance is used by one thread at a time, as FMI 2.0 allows
//! for different instances). The observed values are read afterwards on the caller in order, and the
//! error of the first failing unit in order is returned, as stepping in order would: the units after it
//! have then stepped too, but keep the values of the last step (they are not read).

use std::ops::Range;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex, PoisonError};

use crate::fmi2::Fmi2Error;

use super::{Coupled, RunError, Slot};

/// The units stepped after the group, in order, and the stages they can step in parallel in.
#[derive(Debug, Clone, Default)]
pub struct After {
    /// The units, in order.
    units: Vec<usize>,
    /// The stages, as ranges of `units`.
    stages: Vec<Range<usize>>,
    /// Per unit of the system, its stage + 1 (0: not stepped after the group).
    stage_of: Vec<usize>,
    /// Threads a stage steps on (the caller included).
    threads: usize,
    /// The threads besides the caller's, kept for the run.
    pool: Option<Arc<rayon::ThreadPool>>,
}

impl After {
    /// The `units` (in order) of `coupled`, to step on up to `threads` threads (0 or 1: on the
    /// caller's); starts the pool if a stage has several units.
    pub fn new(coupled: &Coupled, units: Vec<usize>, threads: usize) -> Result<After, RunError> {
        let (stages, stage_of) = stages(coupled.slots.len(), &units, |u, from| {
            (0..coupled.incoming(u)).any(|k| coupled.incoming_from(u, k) == from)
        });
        let widest = stages.iter().map(ExactSizeIterator::len).max().unwrap_or(0);
        let threads = threads.min(widest).max(1);
        // The calling thread steps units too: threads − 1 workers.
        let pool = super::stepping_pool(threads - 1, "railcosim-after", threads)?;
        log::debug!(
            "{} units step after the group, in {} stages, on {threads} threads",
            units.len(),
            stages.len()
        );
        Ok(After {
            units,
            stages,
            stage_of,
            threads,
            pool,
        })
    }

    /// Steps every unit from `t` to `t + h` with the newest values, as in order.
    pub fn step(&self, coupled: &mut Coupled, t: f64, h: f64) -> Result<(), RunError> {
        for (s, stage) in self.stages.iter().enumerate() {
            let units = &self.units[stage.clone()];
            match &self.pool {
                Some(pool) if units.len() > 1 => self.step_parallel(pool, coupled, s + 1, units, t, h)?,
                _ => {
                    for &u in units {
                        coupled.gather(u);
                        coupled.slots[u]
                            .advance(t, h, true)
                            .map_err(|e| RunError::unit(t, e))?;
                    }
                }
            }
        }
        Ok(())
    }

    /// One stage (`mark` = its index + 1) of `units`, on the caller and the pool.
    fn step_parallel(
        &self,
        pool: &rayon::ThreadPool,
        coupled: &mut Coupled,
        mark: usize,
        units: &[usize],
        t: f64,
        h: f64,
    ) -> Result<(), RunError> {
        for &u in units {
            coupled.gather(u);
        }
        let work: Vec<Mutex<Task<'_>>> = coupled
            .slots
            .iter_mut()
            .enumerate()
            .filter(|(u, _)| self.stage_of.get(*u) == Some(&mark))
            .map(|(unit, slot)| {
                Mutex::new(Task {
                    unit,
                    slot,
                    failed: None,
                })
            })
            .collect();
        let next = AtomicUsize::new(0);
        let take = || {
            while let Some(task) = work.get(next.fetch_add(1, Ordering::Relaxed)) {
                let mut task = task.lock().unwrap_or_else(PoisonError::into_inner);
                task.failed = task.slot.write_and_step(t, h, true).err();
            }
        };
        pool.in_place_scope(|scope| {
            for _ in 1..self.threads.min(work.len()) {
                scope.spawn(|_| take());
            }
            take();
        });
        let mut done: Vec<Task<'_>> = work
            .into_iter()
            .map(|m| m.into_inner().unwrap_or_else(PoisonError::into_inner))
            .collect();
        for &u in units {
            if let Some(task) = done.iter_mut().find(|task| task.unit == u) {
                if let Some(e) = task.failed.take() {
                    return Err(RunError::unit(t, e));
                }
                task.slot.read_observed().map_err(|e| RunError::unit(t, e))?;
            }
        }
        Ok(())
    }
}

/// The stages of `units` (in order, of a system of `n` units) as ranges of `units`, and per unit of
/// the system its stage + 1 (0: not among `units`); `feeds(u, v)` says whether unit `u` takes an
/// input from unit `v`. A unit starts a new stage when it is fed by another one of the current stage.
fn stages(
    n: usize,
    units: &[usize],
    feeds: impl Fn(usize, usize) -> bool,
) -> (Vec<Range<usize>>, Vec<usize>) {
    let mut stage_of = vec![0; n];
    let mut stages: Vec<Range<usize>> = Vec::new();
    for (i, &u) in units.iter().enumerate() {
        let start = stages.last().map_or(0, |s| s.start);
        let depends = units[start..i].iter().any(|&v| v != u && feeds(u, v));
        match stages.last_mut() {
            Some(stage) if !depends => stage.end = i + 1,
            _ => stages.push(i..i + 1),
        }
        if let Some(s) = stage_of.get_mut(u) {
            *s = stages.len();
        }
    }
    (stages, stage_of)
}

/// One unit of a stage stepped in parallel, and how its step failed.
struct Task<'a> {
    unit: usize,
    slot: &'a mut Slot,
    failed: Option<Fmi2Error>,
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Units 1 … 6 after the group (0): none feeds another — one stage; 3 fed by 2, 5 fed by 3 and
    /// 2 fed by 6 (a later unit, whose value of the last step it takes) — stages [1, 2], [3, 4],
    /// [5, 6]; a unit fed by itself or by the group only stays in its stage.
    #[test]
    fn a_unit_fed_by_another_of_its_stage_starts_the_next() {
        let units = [1, 2, 3, 4, 5, 6];
        let (s, of) = stages(7, &units, |u, v| v == 0 || u == v);
        assert_eq!((s.len(), s.first()), (1, Some(&(0..6))));
        assert_eq!(of, [0, 1, 1, 1, 1, 1, 1]);
        let links = [(3, 2), (5, 3), (2, 6), (4, 4), (1, 0)];
        let (s, of) = stages(7, &units, |u, v| links.contains(&(u, v)));
        assert_eq!(s, [0..2, 2..4, 4..6]);
        assert_eq!(of, [0, 1, 1, 2, 2, 3, 3]);
        // In another order: 6, 2 (fed by 6), 3 (fed by 2), 1, 5 (fed by 3), 4.
        let (s, _) = stages(7, &[6, 2, 3, 1, 5, 4], |u, v| links.contains(&(u, v)));
        assert_eq!(s, [0..1, 1..2, 2..4, 4..6]);
        let (s, of) = stages(3, &[], |_, _| true);
        assert!(s.is_empty() && of == [0, 0, 0]);
    }
}
