//! Replays every committed fuzz input (`fuzz/corpus/<target>/*` and the fixed crash reproducers
//! `fuzz/regressions/<target>/*`) through the fuzz targets' own harness functions, on stable Rust:
//! none may panic (see `fuzz/README.md`). The `vehicle_data` target is in `fuzz_corpus_vehicle`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

mod fuzz_replay;
#[path = "../fuzz/harness.rs"]
mod harness;

use fuzz_replay::replay;

#[test]
fn model_description_corpus() {
    replay("model_description", harness::model_description);
}

#[test]
fn ssp_corpus() {
    replay("ssp", harness::ssp);
}

#[test]
fn modal_corpus() {
    replay("modal", harness::modal);
}

#[test]
fn pressure_corpus() {
    replay("pressure", harness::pressure);
}

#[test]
fn matrix_market_corpus() {
    replay("matrix_market", harness::matrix_market);
}

#[test]
fn archive_corpus() {
    replay("archive", harness::archive);
}
