//! A safe instance of a unit: every call returns `Result`, the FMI state is tracked and calls the
//! state forbids are refused before they reach the unit, and `Drop` terminates and frees.

use super::description::{BaseType, ModelDescription};
use super::import_error::Fmi2Error;
use super::isolate::Remote;
use super::value::Value;

mod local;

use local::Local;

/// The states of the FMI 2.0 co-simulation state machine (standard §4.2.4) the master can observe.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum State {
    /// After `fmi2Instantiate` or `fmi2Reset`.
    Instantiated,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode,
    /// Ready for `fmi2DoStep`.
    StepComplete,
    /// `fmi2DoStep` answered `fmi2Discard`.
    StepFailed,
    /// After `fmi2Terminate`.
    Terminated,
    /// A call answered `fmi2Error`.
    Error,
    /// A call answered `fmi2Fatal`: nothing may be called any more.
    Fatal,
}

/// The state an output read is refused in when inputs were set after the last step.
pub(crate) const INPUTS_SET_STATE: &str =
    "stepComplete with inputs set since the last step (outputs may be read only after fmi2DoStep)";

impl State {
    /// Every state.
    pub(crate) const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The state's name as in the standard.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepFailed => "stepFailed",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }
}

/// What a unit says after answering `fmi2DoStep` with `fmi2Discard`.
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct StepStatus {
    /// `fmi2GetBooleanStatus(fmi2Terminated)`; `None` if the unit did not answer it.
    pub terminated: Option<bool>,
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`, s; `None` if the unit did not answer it.
    pub last_successful_time: Option<f64>,
    /// What the unit logged while answering.
    pub message: String,
}

/// A handle to an FMU state saved with [`Instance::save_state`] (valid for that instance only).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct StateId(pub(crate) usize);

/// One instance of a unit: loaded into this process, or (with [`Fmu::instantiate_isolated`]) running
/// in a child process of its own. Both answer the same calls with the same results and messages.
///
/// [`Fmu::instantiate_isolated`]: super::Fmu::instantiate_isolated
pub struct Instance {
    backend: Backend,
}

enum Backend {
    Local(Local),
    Remote(Remote),
}

impl std::fmt::Debug for Instance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Instance")
            .field("name", &self.name())
            .field("state", &self.state())
            .field("isolated", &self.is_isolated())
            .finish_non_exhaustive()
    }
}

/// Calls the same method on whichever backend the instance has.
macro_rules! dispatch {
    ($self:ident, $backend:ident => $call:expr) => {
        match &mut $self.backend {
            Backend::Local($backend) => $call,
            Backend::Remote($backend) => $call,
        }
    };
}

impl Instance {
    pub(crate) fn remote(remote: Remote) -> Instance {
        Instance {
            backend: Backend::Remote(remote),
        }
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        match &self.backend {
            Backend::Local(l) => &l.name,
            Backend::Remote(r) => r.name(),
        }
    }

    /// The current FMI state.
    pub fn state(&self) -> State {
        match &self.backend {
            Backend::Local(l) => l.state(),
            Backend::Remote(r) => r.state(),
        }
    }

    /// The unit's description.
    pub fn description(&self) -> &ModelDescription {
        match &self.backend {
            Backend::Local(l) => &l.description,
            Backend::Remote(r) => r.description(),
        }
    }

    /// Whether the unit runs in a child process of its own.
    pub fn is_isolated(&self) -> bool {
        matches!(self.backend, Backend::Remote(_))
    }

    /// The child process's id, if the unit is isolated.
    pub fn process_id(&self) -> Option<u32> {
        match &self.backend {
            Backend::Local(_) => None,
            Backend::Remote(r) => Some(r.pid()),
        }
    }

    /// `fmi2SetDebugLogging` for all categories (`categories` empty) or the ones named.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.set_debug_logging(on, categories))
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.setup_experiment(tolerance, start_time, stop_time))
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.enter_initialization_mode())
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.exit_initialization_mode())
    }

    /// `fmi2DoStep` from `current_time` by `step_size`; `no_rollback` is
    /// `noSetFMUStatePriorToCurrentPoint`.
    pub fn do_step(&mut self, current_time: f64, step_size: f64, no_rollback: bool) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.do_step(current_time, step_size, no_rollback))
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.terminate())
    }

    /// `fmi2Reset`: back to [`State::Instantiated`] with the start values.
    pub fn reset(&mut self) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.reset())
    }

    /// After `fmi2DoStep` answered `fmi2Discard`: whether the unit asks to end the simulation
    /// (`fmi2Terminated`) and the time it reached (`fmi2LastSuccessfulTime`).
    pub fn step_status(&mut self) -> Result<StepStatus, Fmi2Error> {
        dispatch!(self, b => b.step_status())
    }

    /// `fmi2GetReal` of the variables `vrs` into `values`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.get_real(vrs, values))
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.get_integer(vrs, values))
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.get_boolean(vrs, values))
    }

    /// `fmi2GetString` (copied out before the unit may reuse its buffer).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, Fmi2Error> {
        dispatch!(self, b => b.get_string(vrs))
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.set_real(vrs, values))
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.set_integer(vrs, values))
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.set_boolean(vrs, values))
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.set_string(vrs, values))
    }

    /// Reads one variable by (type, value reference).
    pub fn get(&mut self, base: BaseType, vr: u32) -> Result<Value, Fmi2Error> {
        Ok(match base {
            BaseType::Real => {
                let mut v = [0.0];
                self.get_real(&[vr], &mut v)?;
                Value::Real(v[0])
            }
            BaseType::Integer => {
                let mut v = [0];
                self.get_integer(&[vr], &mut v)?;
                Value::Integer(v[0])
            }
            BaseType::Boolean => {
                let mut v = [false];
                self.get_boolean(&[vr], &mut v)?;
                Value::Boolean(v[0])
            }
            BaseType::String => Value::String(self.get_string(&[vr])?.into_iter().next().unwrap_or_default()),
        })
    }

    /// Sets one variable by value reference; the value's type selects the function.
    pub fn set(&mut self, vr: u32, value: &Value) -> Result<(), Fmi2Error> {
        match value {
            Value::Real(x) => self.set_real(&[vr], &[*x]),
            Value::Integer(i) => self.set_integer(&[vr], &[*i]),
            Value::Boolean(b) => self.set_boolean(&[vr], &[*b]),
            Value::String(s) => self.set_string(&[vr], &[s.as_str()]),
        }
    }

    /// Whether the unit declares `canGetAndSetFMUstate`.
    pub fn can_save_state(&self) -> bool {
        self.description().co_simulation.can_get_and_set_fmu_state
    }

    /// `fmi2GetFMUstate`: saves the unit's state, into the slot `reuse` if given (overwriting it).
    pub fn save_state(&mut self, reuse: Option<StateId>) -> Result<StateId, Fmi2Error> {
        dispatch!(self, b => b.save_state(reuse))
    }

    /// `fmi2SetFMUstate`: restores a saved state (and the FMI state it was saved in).
    pub fn restore_state(&mut self, id: StateId) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.restore_state(id))
    }

    /// `fmi2FreeFMUstate` of a saved state.
    pub fn free_state(&mut self, id: StateId) -> Result<(), Fmi2Error> {
        dispatch!(self, b => b.free_state(id))
    }
}
