//! A complete FMU in a few lines: the unit type plus `export_fmu!` (built as a cdylib).

include!("shared/integrator_unit.rs");

fmi2_export::export_fmu!(Integrator);
