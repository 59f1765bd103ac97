//! The fuzz targets' bodies, one per parser, shared by `fuzz/fuzz_targets/*.rs` (libFuzzer) and the
//! corpus replay `tests/fuzz_corpus.rs` (stable, in the normal test suite). Each takes arbitrary
//! bytes and must return: an `Err` from the parser is fine; a panic, an abort, a hang or an absurd
//! allocation is a finding. The `vehicle_data` target is in `harness_vehicle.rs`: the windshield and
//! vehicle crates both export the FMI 2.0 C functions (`#[no_mangle]`), so no binary may link both.

use std::io::Write as _;
use std::path::Path;

/// The byte that splits a `modal` input into `modes.csv` (before) and `shapes.csv` (after).
pub const MODAL_SEPARATOR: u8 = 0;

/// `modelDescription.xml` text: parsed, then validated.
pub fn model_description(data: &[u8]) {
    if let Ok(xml) = std::str::from_utf8(data) {
        let _ = railcosim::fmi2::ModelDescription::from_str(xml, "fuzz.xml");
    }
}

/// `.ssd` text (SSP 1.0 system structure).
pub fn ssp(data: &[u8]) {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = railcosim::ssp::parse(text, "fuzz.ssd", Path::new("/nonexistent/railcosim-fuzz"));
    }
}

/// The windshield's modal data: `modes.csv`, [`MODAL_SEPARATOR`], `shapes.csv`.
pub fn modal(data: &[u8]) {
    let (modes, shapes) = match data.iter().position(|&b| b == MODAL_SEPARATOR) {
        Some(at) => (&data[..at], &data[at + 1..]),
        None => (data, &[][..]),
    };
    if let (Ok(modes), Ok(shapes)) = (std::str::from_utf8(modes), std::str::from_utf8(shapes)) {
        let _ = windshield::modal::ModalData::parse(modes, "modes.csv", shapes, "shapes.csv");
    }
}

/// The windshield's CFD pressure file (`time,<points…>`, `side`, `s_m`, `h_m`, samples).
pub fn pressure(data: &[u8]) {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = windshield::pressure::PressureRecord::parse(text, "fuzz.csv");
    }
}

/// A Matrix Market file (an FE tool's mass or stiffness matrix).
pub fn matrix_market(data: &[u8]) {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = dynamics::matrix_market::parse(text, "fuzz.mtx");
    }
}

/// The limits the `archive` target opens archives with (small, so bombs are cheap to detect).
pub const ARCHIVE_LIMITS: railcosim::fmi2::ArchiveLimits = railcosim::fmi2::ArchiveLimits {
    max_total_bytes: 1 << 20,
    max_ratio: 100,
    ratio_floor_bytes: 1 << 12,
    max_entries: 64,
};

/// An FMU archive: written to a temporary file and opened (unpacked into a temporary folder that is
/// deleted again when the unpacked unit is dropped).
pub fn archive(data: &[u8]) {
    let Ok(mut file) = tempfile::Builder::new()
        .prefix("railcosim-fuzz-")
        .suffix(".fmu")
        .tempfile()
    else {
        return;
    };
    if file.write_all(data).and_then(|()| file.flush()).is_err() {
        return;
    }
    let _ = railcosim::fmi2::archive::open(file.path(), &ARCHIVE_LIMITS);
}
