//! The load-free part of the full FE Newmark step, kept for the repeated steps of one coupling
//! iteration: every sweep restores the same state at the same time, and only the moving loads change.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::memo::LastValue;

/// Identifies one integrated state: a fresh number for every state the model reaches, kept by the
/// FMU-state snapshots that copy it; 0 (unknown, never memoised) for a deserialised state. Not part
/// of equality.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct StateTag(u64);

impl PartialEq for StateTag {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// (state, bits of the internal step h, bits of the step's end time t).
type Key = (u64, u64, u64);

/// The last step's F_wind(t) + M(a0u + a2v + a3a) + C(a1u + a4v + a5a), shared by a model and its
/// FMU-state snapshots, with the source of fresh [`StateTag`]s. Not serialised, not compared.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct StepMemo {
    last: LastValue<Key, Vec<f64>>,
    #[serde(skip)]
    tags: Tags,
}

/// The counter behind [`StepMemo::fresh_tag`] (not compared).
#[derive(Debug, Default)]
struct Tags(AtomicU64);

impl PartialEq for Tags {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl StepMemo {
    /// A tag no other state of this model has had.
    pub(super) fn fresh_tag(&self) -> StateTag {
        StateTag(self.tags.0.fetch_add(1, Ordering::Relaxed) + 1)
    }

    /// The load-free right-hand side of the step of length `h` to `t` from the state `tag`: from the
    /// memo if it is the last one asked, else from `make`.
    pub(super) fn get(
        &self,
        tag: StateTag,
        h: f64,
        t: f64,
        make: impl FnOnce() -> Vec<f64>,
    ) -> Arc<Vec<f64>> {
        if tag.0 == 0 {
            return Arc::new(make());
        }
        self.last.get((tag.0, h.to_bits(), t.to_bits()), make)
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::panic)]
    use super::*;

    /// The memo answers the same state, step and time, and recomputes for any other or an unknown state.
    #[test]
    fn the_memo_answers_only_the_same_state_step_and_time() {
        let memo = StepMemo::default();
        let (a, b) = (memo.fresh_tag(), memo.fresh_tag());
        assert_ne!(a.0, b.0);
        assert_eq!(*memo.get(a, 1e-3, 0.5, || vec![1.0]), [1.0]);
        assert_eq!(*memo.get(a, 1e-3, 0.5, || panic!("recomputed")), [1.0]);
        assert_eq!(*memo.get(b, 1e-3, 0.5, || vec![2.0]), [2.0]);
        assert_eq!(*memo.get(b, 5e-4, 0.5, || vec![3.0]), [3.0]);
        assert_eq!(*memo.get(b, 5e-4, 0.501, || vec![4.0]), [4.0]);
        assert_eq!(*memo.get(StateTag::default(), 5e-4, 0.501, || vec![5.0]), [5.0]);
        assert_eq!(*memo.get(StateTag::default(), 5e-4, 0.501, || vec![6.0]), [6.0]);
    }
}
