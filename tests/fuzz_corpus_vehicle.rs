//! Replays the committed inputs of the `vehicle_data` fuzz target (its own binary: the vehicle and
//! windshield crates cannot be linked together, see `fuzz_replay`).
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod fuzz_replay;
#[path = "../fuzz/harness_vehicle.rs"]
mod harness_vehicle;

use fuzz_replay::replay;

#[test]
fn vehicle_data_corpus() {
    replay("vehicle_data", harness_vehicle::vehicle_data);
}
