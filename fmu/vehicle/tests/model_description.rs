//! The committed modelDescription/vehicle.xml is exactly what the variable table generates.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use fmi2_export::Unit;
use vehicle::Vehicle;

#[test]
fn committed_model_description_matches_the_variable_table() {
    let info = Vehicle::model_info();
    fmi2_export::validate(&info).unwrap();
    let xml = fmi2_export::model_description_xml(&info);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../modelDescription/vehicle.xml");
    if std::env::var_os("RAILCOSIM_BLESS").is_some() {
        std::fs::write(path, &xml).unwrap();
    }
    let committed = std::fs::read_to_string(path).expect("modelDescription/vehicle.xml");
    assert!(
        committed == xml,
        "modelDescription/vehicle.xml drifted from the variable table: regenerate it with \
         RAILCOSIM_BLESS=1 cargo test -p vehicle --test model_description"
    );
}

#[test]
fn parameter_defaults_equal_the_table_start_values() {
    // The glue applies the table's start values; the Rust-side defaults must say the same.
    let unit = Vehicle::default();
    for v in Vehicle::model_info().variables {
        let Some(start) = v.start else { continue };
        let got = match start {
            fmi2_export::Value::Real(_) => fmi2_export::Value::Real(unit.get_real(v.vr).unwrap()),
            fmi2_export::Value::Integer(_) => fmi2_export::Value::Integer(unit.get_integer(v.vr).unwrap()),
            fmi2_export::Value::Boolean(_) => fmi2_export::Value::Boolean(unit.get_boolean(v.vr).unwrap()),
            fmi2_export::Value::String(_) => fmi2_export::Value::String(unit.get_string(v.vr).unwrap()),
        };
        assert_eq!(got, start, "{}", v.name);
    }
}
