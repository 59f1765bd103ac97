//! An instance loaded into this process: the FMI 2.0 C calls, each checked against the state machine first.

use std::collections::HashSet;
use std::ffi::{c_char, CString};
use std::sync::Arc;

use crate::fmi2::binding::{
    c_text, fmi2Boolean, fmi2CallbackFunctions, fmi2Component, fmi2FMUstate, fmi2Status, fmi2StatusKind,
    Binding, FMI2_CO_SIMULATION, FMI2_FALSE, FMI2_TRUE,
};
use crate::fmi2::callbacks::LogContext;
use crate::fmi2::description::{BaseType, Causality, ModelDescription};
use crate::fmi2::fmu::{file_uri, Fmu};
use crate::fmi2::import_error::{Fmi2Error, Status};

use super::{Backend, Instance, State, StateId, StepStatus, INPUTS_SET_STATE};

/// `fmi2Terminated` (`fmi2StatusKind`).
const FMI2_TERMINATED: fmi2StatusKind = fmi2_export::types::fmi2Terminated;
/// `fmi2LastSuccessfulTime` (`fmi2StatusKind`).
const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = fmi2_export::types::fmi2LastSuccessfulTime;

struct Saved {
    pointer: fmi2FMUstate,
    state: State,
}

/// An instance of a unit loaded into this process.
pub(crate) struct Local {
    pub(super) name: String,
    component: fmi2Component,
    state: State,
    inputs_set_since_step: bool,
    binding: Arc<Binding>,
    pub(super) description: Arc<ModelDescription>,
    outputs: HashSet<(BaseType, u32)>,
    saved: Vec<Option<Saved>>,
    bool_buffer: Vec<i32>,
    // Alive until after fmi2FreeInstance: some units keep these pointers.
    _strings: [CString; 3],
    _callbacks: Box<fmi2CallbackFunctions>,
    log: Box<LogContext>,
    _fmu: Fmu,
}

// SAFETY: FMI 2.0 instances are independent and may be used from any thread, one call at a time;
// `&mut self` on every call guarantees the latter. The log context is synchronised.
unsafe impl Send for Local {}

impl Fmu {
    /// Instantiates the unit in this process as co-simulation slave `name`; `logging` turns on the
    /// unit's debug logging.
    pub fn instantiate(&self, name: &str, logging: bool) -> Result<Instance, Fmi2Error> {
        self.instantiate_local(name, logging).map(|local| Instance {
            backend: Backend::Local(local),
        })
    }

    fn instantiate_local(&self, name: &str, logging: bool) -> Result<Local, Fmi2Error> {
        let argument = |message: String| Fmi2Error::Argument {
            instance: name.to_string(),
            function: "fmi2Instantiate",
            message,
        };
        let description = self.description_arc();
        let c_name =
            CString::new(name).map_err(|_| argument("the instance name contains a NUL byte".into()))?;
        let guid = CString::new(description.guid.clone())
            .map_err(|_| argument("the GUID contains a NUL byte".into()))?;
        let uri = CString::new(file_uri(&self.resources()))
            .map_err(|_| argument("the resource path contains a NUL byte".into()))?;
        let log = LogContext::new(name);
        let callbacks = Box::new(log.callbacks());
        let binding = self.binding().ok_or_else(|| {
            argument(
                "the unit was opened for isolated instances only (its binary is not loaded in this process)"
                    .into(),
            )
        })?;
        // SAFETY: all pointers are valid NUL-terminated strings / a callback table that outlive the
        // instance (they are kept in it).
        let component = unsafe {
            (binding.instantiate)(
                c_name.as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                FMI2_FALSE,
                if logging { FMI2_TRUE } else { FMI2_FALSE },
            )
        };
        if component.is_null() {
            let message = log.take();
            return Err(Fmi2Error::Status {
                instance: name.to_string(),
                function: "fmi2Instantiate",
                status: Status::Error,
                message: if message.is_empty() {
                    "returned NULL".to_string()
                } else {
                    format!("returned NULL: {message}")
                },
            });
        }
        let outputs = description
            .model_variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
            .map(|v| (v.base_type(), v.value_reference))
            .collect();
        Ok(Local {
            name: name.to_string(),
            component,
            state: State::Instantiated,
            inputs_set_since_step: false,
            binding,
            description,
            outputs,
            saved: Vec::new(),
            bool_buffer: Vec::new(),
            _strings: [c_name, guid, uri],
            _callbacks: callbacks,
            log,
            _fmu: self.clone(),
        })
    }
}

impl Local {
    /// The current FMI state.
    pub fn state(&self) -> State {
        self.state
    }

    fn allow(&self, function: &'static str, allowed: &[State]) -> Result<(), Fmi2Error> {
        if allowed.contains(&self.state) {
            Ok(())
        } else {
            Err(Fmi2Error::State {
                instance: self.name.clone(),
                function,
                state: self.state.name(),
            })
        }
    }

    /// Maps the unit's answer to `Result`, moving to the error states as the standard says.
    fn check(&mut self, function: &'static str, status: fmi2Status) -> Result<Status, Fmi2Error> {
        let status = Status::from_c(status);
        match status {
            Status::Ok => Ok(status),
            Status::Warning => {
                // The unit has logged why; the logger has routed it. Nothing to carry.
                self.log.clear();
                Ok(status)
            }
            Status::Discard | Status::Error | Status::Fatal | Status::Pending => {
                match status {
                    Status::Fatal => self.state = State::Fatal,
                    Status::Error | Status::Pending => self.state = State::Error,
                    _ if function == "fmi2DoStep" => self.state = State::StepFailed,
                    _ => {}
                }
                Err(Fmi2Error::Status {
                    instance: self.name.clone(),
                    function,
                    status,
                    message: self.log.take(),
                })
            }
        }
    }

    /// `fmi2SetDebugLogging` for all categories (`categories` empty) or the ones named.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2SetDebugLogging";
        self.allow(
            F,
            &[
                State::Instantiated,
                State::InitializationMode,
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
                State::Error,
            ],
        )?;
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c))
            .collect::<Result<_, _>>()
            .map_err(|_| self.argument(F, "a category contains a NUL byte"))?;
        let pointers: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        self.log.clear();
        // SAFETY: valid component and an array of `len` C strings.
        let status = unsafe {
            (self.binding.set_debug_logging)(
                self.component,
                if on { FMI2_TRUE } else { FMI2_FALSE },
                pointers.len(),
                pointers.as_ptr(),
            )
        };
        self.check(F, status).map(drop)
    }

    fn argument(&self, function: &'static str, message: &str) -> Fmi2Error {
        Fmi2Error::Argument {
            instance: self.name.clone(),
            function,
            message: message.to_string(),
        }
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2SetupExperiment";
        self.allow(F, &[State::Instantiated])?;
        self.log.clear();
        // SAFETY: valid component.
        let status = unsafe {
            (self.binding.setup_experiment)(
                self.component,
                i32::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start_time,
                i32::from(stop_time.is_some()),
                stop_time.unwrap_or(0.0),
            )
        };
        self.check(F, status).map(drop)
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2EnterInitializationMode";
        self.allow(F, &[State::Instantiated])?;
        self.log.clear();
        // SAFETY: valid component.
        let status = unsafe { (self.binding.enter_initialization_mode)(self.component) };
        self.check(F, status)?;
        self.state = State::InitializationMode;
        Ok(())
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2ExitInitializationMode";
        self.allow(F, &[State::InitializationMode])?;
        self.log.clear();
        // SAFETY: valid component.
        let status = unsafe { (self.binding.exit_initialization_mode)(self.component) };
        self.check(F, status)?;
        self.state = State::StepComplete;
        self.inputs_set_since_step = false;
        Ok(())
    }

    /// `fmi2DoStep` from `current_time` by `step_size`; `no_rollback` is
    /// `noSetFMUStatePriorToCurrentPoint`.
    pub fn do_step(&mut self, current_time: f64, step_size: f64, no_rollback: bool) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2DoStep";
        self.allow(F, &[State::StepComplete])?;
        self.log.clear();
        // SAFETY: valid component.
        let status = unsafe {
            (self.binding.do_step)(
                self.component,
                current_time,
                step_size,
                if no_rollback { FMI2_TRUE } else { FMI2_FALSE },
            )
        };
        self.inputs_set_since_step = false;
        self.check(F, status).map(drop)
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2Terminate";
        self.allow(F, &[State::StepComplete, State::StepFailed])?;
        self.log.clear();
        // SAFETY: valid component.
        let status = unsafe { (self.binding.terminate)(self.component) };
        self.check(F, status)?;
        self.state = State::Terminated;
        Ok(())
    }

    /// After `fmi2DoStep` answered `fmi2Discard`: `fmi2GetBooleanStatus(fmi2Terminated)` and
    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)` (each `None` where the unit does not answer it).
    pub fn step_status(&mut self) -> Result<StepStatus, Fmi2Error> {
        self.allow(
            "fmi2GetBooleanStatus",
            &[State::StepComplete, State::StepFailed, State::Terminated],
        )?;
        self.log.clear();
        let mut terminated: fmi2Boolean = FMI2_FALSE;
        // SAFETY: valid component and a pointer to one fmi2Boolean.
        let status =
            unsafe { (self.binding.get_boolean_status)(self.component, FMI2_TERMINATED, &mut terminated) };
        // A status query the unit does not answer leaves its state as it was (standard §4.2.3).
        let terminated = (Status::from_c(status) <= Status::Warning).then_some(terminated != FMI2_FALSE);
        let mut time = f64::NAN;
        // SAFETY: valid component and a pointer to one fmi2Real.
        let status =
            unsafe { (self.binding.get_real_status)(self.component, FMI2_LAST_SUCCESSFUL_TIME, &mut time) };
        let last_successful_time =
            (Status::from_c(status) <= Status::Warning && time.is_finite()).then_some(time);
        let message = self.log.take();
        Ok(StepStatus {
            terminated,
            last_successful_time,
            message,
        })
    }

    /// `fmi2Reset`: back to [`State::Instantiated`] with the start values.
    pub fn reset(&mut self) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2Reset";
        self.allow(
            F,
            &[
                State::Instantiated,
                State::InitializationMode,
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
                State::Error,
            ],
        )?;
        self.log.clear();
        // SAFETY: valid component.
        let status = unsafe { (self.binding.reset)(self.component) };
        self.check(F, status)?;
        self.state = State::Instantiated;
        self.inputs_set_since_step = false;
        Ok(())
    }

    const GET_STATES: [State; 5] = [
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];
    const SET_STATES: [State; 3] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
    ];

    fn before_get(
        &self,
        function: &'static str,
        base: BaseType,
        vrs: &[u32],
        n: usize,
    ) -> Result<(), Fmi2Error> {
        self.allow(function, &Self::GET_STATES)?;
        if vrs.len() != n {
            return Err(self.argument(function, "the value and value-reference arrays differ in length"));
        }
        if self.inputs_set_since_step
            && self.state == State::StepComplete
            && vrs.iter().any(|vr| self.outputs.contains(&(base, *vr)))
        {
            return Err(Fmi2Error::State {
                instance: self.name.clone(),
                function,
                state: INPUTS_SET_STATE,
            });
        }
        Ok(())
    }

    fn before_set(&mut self, function: &'static str, vrs: &[u32], n: usize) -> Result<(), Fmi2Error> {
        self.allow(function, &Self::SET_STATES)?;
        if vrs.len() != n {
            return Err(self.argument(function, "the value and value-reference arrays differ in length"));
        }
        if self.state == State::StepComplete {
            self.inputs_set_since_step = true;
        }
        self.log.clear();
        Ok(())
    }

    /// `fmi2GetReal` of the variables `vrs` into `values`.
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2GetReal";
        self.before_get(F, BaseType::Real, vrs, values.len())?;
        self.log.clear();
        // SAFETY: arrays of equal length `vrs.len()`.
        let status =
            unsafe { (self.binding.get_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr()) };
        self.check(F, status).map(drop)
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2GetInteger";
        self.before_get(F, BaseType::Integer, vrs, values.len())?;
        self.log.clear();
        // SAFETY: arrays of equal length.
        let status = unsafe {
            (self.binding.get_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check(F, status).map(drop)
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2GetBoolean";
        self.before_get(F, BaseType::Boolean, vrs, values.len())?;
        self.log.clear();
        let mut buffer = std::mem::take(&mut self.bool_buffer);
        buffer.clear();
        buffer.resize(vrs.len(), 0);
        // SAFETY: arrays of equal length.
        let status = unsafe {
            (self.binding.get_boolean)(self.component, vrs.as_ptr(), vrs.len(), buffer.as_mut_ptr())
        };
        for (v, b) in values.iter_mut().zip(&buffer) {
            *v = *b != 0;
        }
        self.bool_buffer = buffer;
        self.check(F, status).map(drop)
    }

    /// `fmi2GetString` (copied out before the unit may reuse its buffer).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, Fmi2Error> {
        const F: &str = "fmi2GetString";
        self.before_get(F, BaseType::String, vrs, vrs.len())?;
        self.log.clear();
        let mut pointers: Vec<*const c_char> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: arrays of equal length.
        let status = unsafe {
            (self.binding.get_string)(self.component, vrs.as_ptr(), vrs.len(), pointers.as_mut_ptr())
        };
        self.check(F, status)?;
        // SAFETY: the unit returned NUL-terminated strings valid until its next call.
        Ok(pointers.iter().map(|p| unsafe { c_text(*p) }).collect())
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2SetReal";
        self.before_set(F, vrs, values.len())?;
        // SAFETY: arrays of equal length.
        let status =
            unsafe { (self.binding.set_real)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(F, status).map(drop)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2SetInteger";
        self.before_set(F, vrs, values.len())?;
        // SAFETY: arrays of equal length.
        let status =
            unsafe { (self.binding.set_integer)(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check(F, status).map(drop)
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2SetBoolean";
        self.before_set(F, vrs, values.len())?;
        let buffer: Vec<i32> = values.iter().map(|&b| i32::from(b)).collect();
        // SAFETY: arrays of equal length.
        let status =
            unsafe { (self.binding.set_boolean)(self.component, vrs.as_ptr(), vrs.len(), buffer.as_ptr()) };
        self.check(F, status).map(drop)
    }

    /// `fmi2SetString`.
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2SetString";
        let owned: Vec<CString> = values
            .iter()
            .map(|s| CString::new(*s))
            .collect::<Result<_, _>>()
            .map_err(|_| self.argument(F, "a string contains a NUL byte"))?;
        self.before_set(F, vrs, values.len())?;
        let pointers: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: arrays of equal length of valid C strings.
        let status =
            unsafe { (self.binding.set_string)(self.component, vrs.as_ptr(), vrs.len(), pointers.as_ptr()) };
        self.check(F, status).map(drop)
    }

    /// Whether the unit declares `canGetAndSetFMUstate`.
    pub fn can_save_state(&self) -> bool {
        self.description.co_simulation.can_get_and_set_fmu_state
    }

    fn require_state_support(&self, function: &'static str) -> Result<(), Fmi2Error> {
        if self.can_save_state() {
            Ok(())
        } else {
            Err(self.argument(
                function,
                "the unit does not declare canGetAndSetFMUstate=\"true\"",
            ))
        }
    }

    /// `fmi2GetFMUstate`: saves the unit's state, into the slot `reuse` if given (overwriting it).
    pub fn save_state(&mut self, reuse: Option<StateId>) -> Result<StateId, Fmi2Error> {
        const F: &str = "fmi2GetFMUstate";
        self.require_state_support(F)?;
        self.allow(
            F,
            &[
                State::InitializationMode,
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
            ],
        )?;
        let index = match reuse {
            Some(StateId(i)) if i < self.saved.len() => i,
            _ => {
                self.saved.push(None);
                self.saved.len() - 1
            }
        };
        let mut pointer = self.saved[index]
            .as_ref()
            .map_or(std::ptr::null_mut(), |s| s.pointer);
        self.log.clear();
        // SAFETY: `pointer` is NULL or a state this instance returned earlier (then overwritten).
        let status = unsafe { (self.binding.get_fmu_state)(self.component, &mut pointer) };
        let state = self.state;
        let result = self.check(F, status);
        if !pointer.is_null() {
            self.saved[index] = Some(Saved { pointer, state });
        }
        result.map(|_| StateId(index))
    }

    /// `fmi2SetFMUstate`: restores a saved state (and the FMI state it was saved in).
    pub fn restore_state(&mut self, id: StateId) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2SetFMUstate";
        self.require_state_support(F)?;
        self.allow(
            F,
            &[
                State::InitializationMode,
                State::StepComplete,
                State::StepFailed,
                State::Terminated,
                State::Error,
            ],
        )?;
        let Some(Some(saved)) = self.saved.get(id.0) else {
            return Err(self.argument(F, "no such saved state"));
        };
        let (pointer, state) = (saved.pointer, saved.state);
        self.log.clear();
        // SAFETY: a state this instance returned.
        let status = unsafe { (self.binding.set_fmu_state)(self.component, pointer) };
        self.check(F, status)?;
        self.state = state;
        self.inputs_set_since_step = false;
        Ok(())
    }

    /// `fmi2FreeFMUstate` of a saved state.
    pub fn free_state(&mut self, id: StateId) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2FreeFMUstate";
        if self.state == State::Fatal {
            return Err(self.argument(F, "the instance is in state fatal"));
        }
        let Some(saved) = self.saved.get_mut(id.0).and_then(Option::take) else {
            return Ok(());
        };
        let mut pointer = saved.pointer;
        self.log.clear();
        // SAFETY: a state this instance returned, freed once (the slot is emptied).
        let status = unsafe { (self.binding.free_fmu_state)(self.component, &mut pointer) };
        self.check(F, status).map(drop)
    }
}

impl Drop for Local {
    fn drop(&mut self) {
        if self.state == State::Fatal {
            // The standard allows no further call, not even fmi2FreeInstance.
            return;
        }
        if matches!(self.state, State::StepComplete | State::StepFailed) {
            if let Err(e) = self.terminate() {
                log::warn!("{e}");
            }
        }
        for index in 0..self.saved.len() {
            if let Err(e) = self.free_state(StateId(index)) {
                log::warn!("{e}");
            }
        }
        if self.state != State::Fatal {
            // SAFETY: the component came from fmi2Instantiate and is freed once.
            unsafe { (self.binding.free_instance)(self.component) };
        }
    }
}
