//! The positions of the last array of value references a call named: a master repeats the same
//! arrays every step, so `fmi2GetReal`/`fmi2SetReal` look their variables up once, not per call.

use super::*;

/// The last array of Real value references asked and its variables' positions in the table.
#[derive(Default)]
pub(super) struct Positions {
    vrs: Vec<fmi2ValueReference>,
    at: Vec<usize>,
}

impl Positions {
    /// The positions of `vrs`, from the last call's when the array is the same; None if one is not a
    /// Real variable (the caller then reports the first error in order).
    pub(super) fn of(&mut self, model: &Model, vrs: &[fmi2ValueReference]) -> Option<&[usize]> {
        if self.vrs.as_slice() != vrs {
            self.vrs.clear();
            self.at.clear();
            for &r in vrs {
                self.at.push(model.position(VarType::Real, r).ok()?);
            }
            self.vrs.extend_from_slice(vrs);
        }
        Some(&self.at)
    }
}
