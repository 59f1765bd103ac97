#![no_main]

#[path = "../harness_vehicle.rs"]
mod harness_vehicle;

libfuzzer_sys::fuzz_target!(|data: &[u8]| harness_vehicle::vehicle_data(data));
