//! The committed modelDescription.xml is exactly what the variable table generates.
#![allow(clippy::unwrap_used, clippy::expect_used)]

use fmi2_export::Unit;
use oscillator::Oscillator;

#[test]
fn committed_model_description_matches_the_variable_table() {
    let info = Oscillator::model_info();
    fmi2_export::validate(&info).unwrap();
    let xml = fmi2_export::model_description_xml(&info);
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/modelDescription.xml");
    if std::env::var_os("RAILCOSIM_BLESS").is_some() {
        std::fs::write(path, &xml).unwrap();
    }
    let committed = std::fs::read_to_string(path).expect("modelDescription.xml");
    assert!(
        committed == xml,
        "modelDescription.xml drifted: regenerate with RAILCOSIM_BLESS=1 cargo test -p oscillator"
    );
}
