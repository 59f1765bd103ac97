//! Importing FMI 2.0 co-simulation units: reading and validating `modelDescription.xml`.
//!
//! Later parts of the import (archive, binding, instance) live beside this module.

mod description;
mod error;
mod locate;
mod read;
mod validate;

pub use description::{
    BaseType, BaseUnit, BooleanVariable, Causality, CoSimulation, DefaultExperiment, DependencyKind,
    DisplayUnit, EnumerationItem, EnumerationType, EnumerationVariable, Initial, IntegerType,
    IntegerVariable, LogCategory, ModelDescription, ModelStructure, RealType, RealVariable, ScalarVariable,
    SimpleType, SimpleTypeKind, StringVariable, Unit, Unknown, Variability, VariableKind,
    VariableNamingConvention,
};
pub use error::{DescriptionError, Rule};

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]
mod tests;
