//! Generic FMI 2.0 co-simulation export layer: a type implementing [`Unit`] becomes an FMU.

pub mod description;
pub mod unit;
pub mod uri;
pub mod variables;

pub use unit::{Environment, Log, NoLog, Severity, Unit, UnitError, UnitResult, ValueReference};
pub use variables::{
    Causality, DefaultExperiment, Initial, ModelInfo, UnitDefinition, Value, VarType, Variability, Variable,
};
pub use description::{guid, model_description_xml, validate};
pub use uri::resource_dir_from_uri;
