//! The seed 001 paper's published numbers (Tables 3 and 4, §4.3–4.4.3) and what they imply for a run.

use crate::report::safety::Role;

/// Seed 001 Table 3 (with barrier): Q kN, derailment, offload, overturning, ay, az m/s²,
/// Sperling lateral, vertical; for the head, middle and tail car.
pub const SEED_TABLE3: [(Role, [f64; 8]); 3] = [
    (Role::Head, [18.29, 0.15, 0.20, 0.21, 0.28, 0.35, 1.42, 1.19]),
    (Role::Middle, [16.14, 0.15, 0.25, 0.28, 0.33, 0.39, 1.41, 1.19]),
    (Role::Tail, [15.02, 0.13, 0.24, 0.12, 0.17, 0.28, 1.23, 1.05]),
];

/// Seed 001 Table 4: the barrier's reduction of Q, derailment, offload, overturning, %.
pub const SEED_TABLE4: [(Role, [f64; 4]); 3] = [
    (Role::Head, [43.5, 41.5, 26.6, 21.8]),
    (Role::Middle, [30.2, 33.0, 22.4, 20.6]),
    (Role::Tail, [4.30, 1.30, 21.5, 21.9]),
];

/// Seed 001 §4.4.2: the barrier's reduction of the lateral and vertical Sperling index, % (the
/// middle car: lateral "1.04–6.3 %", vertical "basically the same" as head and tail — not a number).
pub const SEED_SPERLING_REDUCTION: [(Role, [Option<f64>; 2]); 3] = [
    (Role::Head, [Some(1.18), Some(35.4)]),
    (Role::Middle, [None, None]),
    (Role::Tail, [Some(5.52), Some(36.3)]),
];

/// Seed 001 §4.3–4.4.3, node B138 with barrier: ay m/s², az m/s², dy mm (dz not given).
pub const SEED_B138_BARRIER: [f64; 3] = [0.262, 0.624, 0.750];
/// The same without barrier.
pub const SEED_B138_OPEN: [f64; 3] = [0.238, 0.577, 0.522];

/// The seed's per-role values for this run: Table 3 with barrier; without barrier, Table 3 divided
/// by (1 − Table 4 reduction) where the seed gives a reduction (accelerations: not given).
pub(super) fn seed_values(role: Role, barrier: bool) -> [Option<f64>; 8] {
    let Some((_, t3)) = SEED_TABLE3.iter().find(|(r, _)| *r == role) else {
        return [None; 8];
    };
    if barrier {
        return t3.map(Some);
    }
    let mut out = [None; 8];
    if let Some((_, t4)) = SEED_TABLE4.iter().find(|(r, _)| *r == role) {
        for k in 0..4 {
            out[k] = Some(t3[k] / (1.0 - t4[k] / 100.0));
        }
    }
    if let Some((_, s)) = SEED_SPERLING_REDUCTION.iter().find(|(r, _)| *r == role) {
        for k in 0..2 {
            out[6 + k] = s[k].map(|r| t3[6 + k] / (1.0 - r / 100.0));
        }
    }
    out
}
