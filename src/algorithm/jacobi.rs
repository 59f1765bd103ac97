//! Jacobi coupling: every unit steps from the values of the previous communication point, optionally
//! in parallel threads.

use super::{Algorithm, Coupled, RunError, StepStats};

/// Jacobi (parallel-in-time-step) coupling.
#[derive(Debug, Clone, Copy, Default)]
pub struct Jacobi {
    /// Threads to step the units in (0 or 1: sequentially).
    pub threads: usize,
}

impl Algorithm for Jacobi {
    fn name(&self) -> &'static str {
        "jacobi"
    }

    fn step(&mut self, coupled: &mut Coupled, t: f64, h: f64) -> Result<StepStats, RunError> {
        for u in 0..coupled.slots.len() {
            coupled.gather(u);
        }
        let threads = self.threads.min(coupled.slots.len());
        if threads <= 1 {
            for slot in &mut coupled.slots {
                slot.advance(t, h, true).map_err(|e| RunError::unit(t, e))?;
            }
        } else {
            let chunk = coupled.slots.len().div_ceil(threads);
            let results: Vec<Result<(), RunError>> = std::thread::scope(|scope| {
                let handles: Vec<_> = coupled
                    .slots
                    .chunks_mut(chunk)
                    .map(|slots| {
                        scope.spawn(move || {
                            for slot in slots {
                                slot.advance(t, h, true).map_err(|e| RunError::unit(t, e))?;
                            }
                            Ok(())
                        })
                    })
                    .collect();
                handles
                    .into_iter()
                    .map(|h| {
                        h.join()
                            .unwrap_or_else(|_| Err(RunError::Settings("a stepping thread panicked".into())))
                    })
                    .collect()
            });
            for r in results {
                r?;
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
