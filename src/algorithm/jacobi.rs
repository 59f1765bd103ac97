//! Jacobi coupling: every unit steps from the values of the previous communication point, optionally
//! in parallel on a pool of threads kept for the whole run.

use std::sync::Arc;

use rayon::prelude::*;

use super::{Algorithm, Coupled, RunError, StepStats};

/// Jacobi (parallel-in-time-step) coupling.
#[derive(Debug, Clone, Default)]
pub struct Jacobi {
    /// Threads to step the units in (0 or 1: sequentially).
    pub threads: usize,
    pool: Option<Arc<rayon::ThreadPool>>,
}

impl Jacobi {
    /// Jacobi coupling stepping the units on `threads` threads (0 or 1: sequentially).
    pub fn with_threads(threads: usize) -> Jacobi {
        Jacobi { threads, pool: None }
    }
}

impl Algorithm for Jacobi {
    fn name(&self) -> &'static str {
        "jacobi"
    }

    fn prepare(&mut self, coupled: &mut Coupled) -> Result<(), RunError> {
        let threads = self.threads.min(coupled.slots.len());
        let workers = if threads > 1 { threads } else { 0 };
        self.pool = super::stepping_pool(workers, "railcosim-jacobi", threads)?;
        Ok(())
    }

    fn step(&mut self, coupled: &mut Coupled, t: f64, h: f64) -> Result<StepStats, RunError> {
        for u in 0..coupled.slots.len() {
            coupled.gather(u);
        }
        match &self.pool {
            None => {
                for slot in &mut coupled.slots {
                    slot.advance(t, h, true).map_err(|e| RunError::unit(t, e))?;
                }
            }
            Some(pool) => {
                let chunk = coupled.slots.len().div_ceil(pool.current_num_threads());
                pool.install(|| {
                    coupled.slots.par_chunks_mut(chunk).try_for_each(|slots| {
                        slots
                            .iter_mut()
                            .try_for_each(|slot| slot.advance(t, h, true).map_err(|e| RunError::unit(t, e)))
                    })
                })?;
            }
        }
        Ok(StepStats {
            iterations: 1,
            converged: true,
            residual: 0.0,
            fell_back: false,
        })
    }
}
