//! The size of a serialised FMU state of the windshield against a hand bound: the synthetic load's
//! generator keeps only the samples the next communication step can reach.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod support;

use fmi2_export::glue::*;
use support::{file_uri, resources, Fmu};
use windshield::variables::vr;

const H: f64 = 1e-3;

/// Serialised state size after 40 steps of H at 100 m/s with the given load source.
fn snapshot_bytes(fmu: &Fmu, load_source: &str) -> usize {
    let c = fmu.instantiate(load_source, Some(&file_uri(&resources())));
    assert!(!c.is_null(), "instantiate failed");
    assert_eq!(fmu.setup(c, 0.0), fmi2OK);
    assert_eq!(fmu.call("fmi2EnterInitializationMode", c), fmi2OK);
    assert_eq!(fmu.set_string(c, vr::LOAD_SOURCE, load_source), fmi2OK);
    assert_eq!(fmu.call("fmi2ExitInitializationMode", c), fmi2OK);
    assert_eq!(fmu.set_real(c, &[vr::SPEED], &[100.0]), fmi2OK);
    for n in 0..40 {
        assert_eq!(fmu.do_step(c, n as f64 * H, H), fmi2OK);
    }
    let (s, state) = fmu.get_state(c);
    assert_eq!(s, fmi2OK);
    let bytes = fmu.serialize(c, state).len();
    assert_eq!(fmu.free_state(c, state), fmi2OK);
    fmu.free(c);
    bytes
}

/// The synthetic load adds at most 2 × (⌈(H + 0.02 s + 2·dt)/dt⌉ + 5) samples × 14 channels × 8 bytes
/// (look-ahead of rk45's largest step; trimming compacts once half the buffer is stale) plus its
/// filters, over the same unit with inputs only (defaults: 6 modes, dt = 5e-5 s).
#[test]
fn a_state_snapshot_holds_only_the_synthetic_samples_the_next_step_can_reach() {
    let fmu = Fmu::load();
    let without = snapshot_bytes(&fmu, "inputs");
    let with = snapshot_bytes(&fmu, "synthetic");
    let dt = 5e-5;
    let samples = 2.0 * (((H + 0.02 + 2.0 * dt) / dt).ceil() + 5.0);
    // 12 processes × (two biquads: 10 coefficients + 8 states, a scale, a 32-byte RNG) ≈ 2.4 kB;
    // means and coefficients 14 × 7 values: 16 kB leaves room for the encoding.
    let bound = samples * 14.0 * 8.0 + 16_384.0;
    assert!(
        ((with - without) as f64) < bound,
        "synthetic load adds {} bytes to the {without}-byte state; bound {bound}",
        with - without
    );
    assert!(with > without, "the generator's state is in the snapshot");
    eprintln!("snapshot: {without} bytes with inputs only, {with} with the synthetic load (bound {bound})");
}
