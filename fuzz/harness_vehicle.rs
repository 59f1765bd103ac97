//! The `vehicle_data` fuzz target's body (apart from `harness.rs`, which links the windshield crate:
//! the two units' FMI 2.0 C functions would clash in one binary).

/// The vehicle's parameter file (TOML), parsed and checked.
pub fn vehicle_data(data: &[u8]) {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(vehicle) = vehicle::data::VehicleData::parse(text, "fuzz.toml") {
            let _ = vehicle.check();
        }
    }
}
