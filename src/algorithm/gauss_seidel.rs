//! Gauss–Seidel coupling: units step one after another in a given order, each with the newest values
//! of the units before it.

use super::{Algorithm, Coupled, RunError, StepStats};

/// Gauss–Seidel (sequential) coupling.
#[derive(Debug, Clone, Default)]
pub struct GaussSeidel {
    /// Unit indices in stepping order; empty means the system's order. Units left out step last, in
    /// the system's order.
    pub order: Vec<usize>,
}

impl GaussSeidel {
    /// Gauss–Seidel in the order of the component names given.
    pub fn by_names(coupled_names: &[String], order: &[&str]) -> Result<GaussSeidel, RunError> {
        let mut indices = Vec::new();
        for name in order {
            let i = coupled_names.iter().position(|n| n == name).ok_or_else(|| {
                RunError::Settings(format!("Gauss–Seidel order: unknown component \"{name}\""))
            })?;
            if !indices.contains(&i) {
                indices.push(i);
            }
        }
        Ok(GaussSeidel { order: indices })
    }
}

impl Algorithm for GaussSeidel {
    fn name(&self) -> &'static str {
        "gauss-seidel"
    }

    fn prepare(&mut self, coupled: &mut Coupled) -> Result<(), RunError> {
        let n = coupled.slots.len();
        if let Some(&bad) = self.order.iter().find(|&&i| i >= n) {
            return Err(RunError::Settings(format!("Gauss–Seidel order: no unit {bad}")));
        }
        for i in 0..n {
            if !self.order.contains(&i) {
                self.order.push(i);
            }
        }
        Ok(())
    }

    fn step(&mut self, coupled: &mut Coupled, t: f64, h: f64) -> Result<StepStats, RunError> {
        for &u in &self.order {
            coupled.gather(u);
            coupled.slots[u]
                .advance(t, h, true)
                .map_err(|e| RunError::unit(t, e))?;
        }
        Ok(StepStats {
            iterations: 1,
            converged: true,
            residual: 0.0,
            fell_back: false,
        })
    }
}
