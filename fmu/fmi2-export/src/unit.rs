//! The contract between a plain-Rust model and the FMI glue: a unit knows nothing of C.

use std::path::PathBuf;

use serde::{de::DeserializeOwned, Serialize};

use crate::variables::ModelInfo;

/// A value reference as FMI defines it.
pub type ValueReference = u32;

/// Severity of a message a unit logs (mirrors the fmi2Status values that carry messages).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Severity {
    /// Informative trace, shown only when debug logging is on.
    Info,
    /// Something worth attention; the result is still valid.
    Warning,
    /// The call failed; the instance may be reset or freed.
    Error,
}

/// Where a unit sends log messages; the glue forwards them to the importer's logger.
pub trait Log {
    /// Log `message` under the declared log category `category`.
    fn log(&self, severity: Severity, category: &str, message: &str);

    /// Informative message in the `logEvents` category.
    fn info(&self, message: &str) {
        self.log(Severity::Info, crate::variables::CATEGORY_EVENTS, message);
    }

    /// Warning in the `logStatusWarning` category.
    fn warning(&self, message: &str) {
        self.log(Severity::Warning, crate::variables::CATEGORY_WARNING, message);
    }
}

/// A log sink that discards everything (for plain-Rust use of a unit).
#[derive(Clone, Copy, Debug, Default)]
pub struct NoLog;

impl Log for NoLog {
    fn log(&self, _severity: Severity, _category: &str, _message: &str) {}
}

/// Why a unit call failed; the glue logs `message` and answers `fmi2Error`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct UnitError {
    /// Human-readable reason naming what and where.
    pub message: String,
}

impl UnitError {
    /// A new error with the given reason.
    pub fn new(message: impl Into<String>) -> Self {
        Self {
            message: message.into(),
        }
    }
}

/// Shorthand for the result type of unit calls.
pub type UnitResult<T> = Result<T, UnitError>;

/// Facts the importer gave at instantiation and in `fmi2SetupExperiment`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Environment {
    /// The instance name passed to `fmi2Instantiate`.
    pub instance_name: String,
    /// The FMU's `resources/` folder, decoded from the resource location URI, if one was given.
    pub resource_dir: Option<PathBuf>,
    /// Start time from `fmi2SetupExperiment`, s.
    pub start_time: f64,
    /// Stop time from `fmi2SetupExperiment`, s, if defined.
    pub stop_time: Option<f64>,
    /// Tolerance from `fmi2SetupExperiment`, if defined.
    pub tolerance: Option<f64>,
}

/// A co-simulation unit: a plain Rust model the glue exports as an FMI 2.0 CS FMU.
///
/// The glue owns the state machine, checks value references, types, causalities and finiteness
/// before calling `set_*`, and applies the start values of the variable table after `new`.
/// `Clone` gives FMU-state snapshots; serde gives their serialisation.
pub trait Unit: Clone + Send + Serialize + DeserializeOwned + 'static {
    /// The static description: identity, variables, units, categories, default experiment.
    fn model_info() -> ModelInfo;

    /// A fresh instance with its fields in a neutral state (start values are applied afterwards).
    fn new(env: &Environment, log: &dyn Log) -> UnitResult<Self>;

    /// Leave initialization mode: validate parameters, load data, compute initial outputs.
    fn initialize(&mut self, env: &Environment, log: &dyn Log) -> UnitResult<()>;

    /// Advance from `current_time` by `step_size` (> 0), inputs held as last set.
    fn do_step(&mut self, current_time: f64, step_size: f64, log: &dyn Log) -> UnitResult<()>;

    /// Value of a Real variable.
    fn get_real(&self, vr: ValueReference) -> UnitResult<f64>;
    /// Set a Real variable (already checked: known, settable now, finite).
    fn set_real(&mut self, vr: ValueReference, value: f64) -> UnitResult<()>;

    /// Values of the Real variables `vrs` into `out` (as long): `get_real` of each, in one call.
    fn get_reals(&self, vrs: &[ValueReference], out: &mut [f64]) -> UnitResult<()> {
        for (&vr, slot) in vrs.iter().zip(out) {
            *slot = self.get_real(vr)?;
        }
        Ok(())
    }
    /// Set the Real variables `vrs` to `values` (as long) in order: `set_real` of each, in one call;
    /// stops at the first failure.
    fn set_reals(&mut self, vrs: &[ValueReference], values: &[f64]) -> UnitResult<()> {
        for (&vr, &value) in vrs.iter().zip(values) {
            self.set_real(vr, value)?;
        }
        Ok(())
    }

    /// Value of an Integer variable.
    fn get_integer(&self, vr: ValueReference) -> UnitResult<i32> {
        Err(no_variable("Integer", vr))
    }
    /// Set an Integer variable.
    fn set_integer(&mut self, vr: ValueReference, _value: i32) -> UnitResult<()> {
        Err(no_variable("Integer", vr))
    }

    /// Value of a Boolean variable.
    fn get_boolean(&self, vr: ValueReference) -> UnitResult<bool> {
        Err(no_variable("Boolean", vr))
    }
    /// Set a Boolean variable.
    fn set_boolean(&mut self, vr: ValueReference, _value: bool) -> UnitResult<()> {
        Err(no_variable("Boolean", vr))
    }

    /// Value of a String variable.
    fn get_string(&self, vr: ValueReference) -> UnitResult<String> {
        Err(no_variable("String", vr))
    }
    /// Set a String variable.
    fn set_string(&mut self, vr: ValueReference, _value: &str) -> UnitResult<()> {
        Err(no_variable("String", vr))
    }
}

/// The error for a value reference a unit does not handle for a type.
#[cold]
pub fn no_variable(kind: &str, vr: ValueReference) -> UnitError {
    UnitError::new(format!("no {kind} variable with value reference {vr}"))
}

/// The error for a non-finite value given to an input.
#[cold]
pub fn not_finite(vr: ValueReference, value: f64) -> UnitError {
    UnitError::new(format!(
        "input with value reference {vr}: {value} is not a finite number"
    ))
}

/// The error for setting a variable that is neither an input nor a parameter.
#[cold]
pub fn not_settable(vr: ValueReference) -> UnitError {
    UnitError::new(format!("variable with value reference {vr} cannot be set"))
}
