//! The compact per-variable table behind the per-value checks of `fmi2SetReal`.

use super::*;

/// A variable's settable phases and range, compact for the per-value checks of `fmi2SetReal`.
pub(super) struct Limits {
    /// Bit `Phase::bit()` set where [`check_settable`] allows setting.
    settable: u8,
    /// Declared minimum (−∞ if none).
    min: f64,
    /// Declared maximum (+∞ if none).
    max: f64,
}

impl Limits {
    /// The row of `v`.
    pub(super) fn of(v: &Variable) -> Self {
        let settable = ANY_PHASE
            .iter()
            .filter(|&&p| check_settable(v, p).is_ok())
            .fold(0, |bits, p| bits | p.bit());
        Self {
            settable,
            min: v.min.unwrap_or(f64::NEG_INFINITY),
            max: v.max.unwrap_or(f64::INFINITY),
        }
    }

    /// Whether `x` may be set in `phase` (finite, within the range): the checks of
    /// [`check_settable`] and [`check_value`], without their messages.
    pub(super) fn admits(&self, phase: Phase, x: f64) -> bool {
        self.settable & phase.bit() != 0 && x.is_finite() && x >= self.min && x <= self.max
    }
}
