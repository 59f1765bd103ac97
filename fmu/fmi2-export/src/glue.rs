//! The generic C glue: every FMI 2.0 co-simulation function, for any [`Unit`].
//!
//! [`export_fmu!`](crate::export_fmu) emits the 34 `extern "C"` symbols, each delegating to the
//! generic function of the same name here. Every function catches panics, checks the instance
//! pointer, the state machine, value references, types and values, and logs through the importer's
//! logger. Any call answering `fmi2Error` puts the instance into the error state, from which only
//! `fmi2FreeInstance`, `fmi2Reset`, `fmi2SetFMUstate`, getters (for diagnostics) and the FMU-state
//! and logging functions are accepted. We never answer `fmi2Pending` or `fmi2Fatal`.
//!
//! # Safety
//! The `unsafe fn`s here take the raw pointers of the FMI 2.0 C API: each must be NULL or valid as
//! the standard specifies for that argument (arrays of `nvr` elements, NUL-terminated strings,
//! components from `fmi2Instantiate` of the same unit type, FMU states from this FMU).
#![allow(
    non_camel_case_types,
    non_upper_case_globals,
    non_snake_case,
    clippy::missing_safety_doc
)]

use std::any::{Any, TypeId};
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use serde::{Deserialize, Serialize};

use crate::description::{self, causality_name, effective_initial, type_name, variability_name};
use crate::unit::{Environment, Log, Severity, Unit, UnitResult};
use crate::variables::{
    Causality, Initial, ModelInfo, Value, VarType, Variability, Variable, CATEGORY_CALLS, CATEGORY_ERROR,
    CATEGORY_EVENTS, CATEGORY_FATAL, CATEGORY_WARNING,
};
use crate::vr_index::VrIndex;

pub use crate::types::*;

mod limits;
mod logger;
mod positions;
mod state;
mod values;

use limits::Limits;
use logger::Logger;
use positions::Positions;
pub use state::*;
pub use values::*;

const INSTANCE_MAGIC: u64 = 0x7261_696c_2d66_6d75; // "rail-fmu"
const SNAPSHOT_MAGIC: u64 = 0x7261_696c_2d73_6e70; // "rail-snp"
const SERIAL_MAGIC: u64 = 0x7261_696c_7374_0001; // "railst" + format version 1

/// The validated, prepared description of a unit type. Each instance builds and owns its own, so
/// nothing is kept per process and unloading the library frees everything.
struct Model {
    info: ModelInfo,
    guid: String,
    index: VrIndex,
    categories: Vec<String>,
    /// Per variable (in `info.variables` order), what a Real value set is checked against.
    limits: Vec<Limits>,
}

impl Model {
    fn new(info: ModelInfo) -> Result<Self, String> {
        description::validate(&info)?;
        let guid = description::guid(&info);
        let index = VrIndex::new(&info.variables);
        let categories = description::log_categories(&info);
        let limits = info.variables.iter().map(Limits::of).collect();
        Ok(Self {
            info,
            guid,
            index,
            categories,
            limits,
        })
    }

    /// The position of a variable in `info.variables`.
    fn position(&self, t: VarType, vr: u32) -> Result<usize, String> {
        self.index
            .get(t, vr)
            .filter(|&i| i < self.info.variables.len())
            .ok_or_else(|| format!("unknown {} value reference {vr}", type_name(t)))
    }

    fn lookup(&self, t: VarType, vr: u32) -> Result<&Variable, String> {
        self.index
            .get(t, vr)
            .and_then(|i| self.info.variables.get(i))
            .ok_or_else(|| format!("unknown {} value reference {vr}", type_name(t)))
    }
}

/// The glue's state machine (FMI 2.0 §4.2.4, without the pending/asynchronous states).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
enum Phase {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
}

impl Phase {
    /// This phase's bit in [`Limits::settable`].
    fn bit(self) -> u8 {
        1 << self as u8
    }
}

const ANY_PHASE: &[Phase] = &[
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepComplete,
    Phase::Terminated,
    Phase::Error,
];
const GET_PHASES: &[Phase] = &[
    Phase::InitializationMode,
    Phase::StepComplete,
    Phase::Terminated,
    Phase::Error,
];
const SET_PHASES: &[Phase] = &[
    Phase::Instantiated,
    Phase::InitializationMode,
    Phase::StepComplete,
];
const STATUS_PHASES: &[Phase] = &[Phase::StepComplete, Phase::Terminated, Phase::Error];

/// Everything besides the unit that a snapshot must restore.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
struct GlueState {
    phase: Phase,
    /// The current communication point.
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
}

impl GlueState {
    fn fresh() -> Self {
        Self {
            phase: Phase::Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }
}

#[repr(C)]
struct Instance<U> {
    magic: u64,
    model: Model,
    log: Logger,
    /// Instance name and resource folder; the experiment fields live in `glue`.
    env: Environment,
    glue: GlueState,
    unit: U,
    strings: Vec<CString>,
    /// The last `fmi2GetReal` array's positions.
    get_positions: Positions,
    /// The last `fmi2SetReal` array's positions.
    set_positions: Positions,
}

impl<U: Unit> Instance<U> {
    fn environment(&self) -> Environment {
        Environment {
            start_time: self.glue.start_time,
            stop_time: self.glue.stop_time,
            tolerance: self.glue.tolerance,
            ..self.env.clone()
        }
    }

    fn require(&self, allowed: &[Phase]) -> Result<(), String> {
        if allowed.contains(&self.glue.phase) {
            Ok(())
        } else {
            Err(format!("not allowed in state {:?}", self.glue.phase))
        }
    }

    fn fail(&mut self, message: &str) {
        self.glue.phase = Phase::Error;
        self.log.report(fmi2Error, message);
    }
}

#[allow(dead_code)]
fn assert_instances_are_send<U: Unit>() {
    fn is_send<T: Send>() {}
    is_send::<Instance<U>>();
}

#[repr(C)]
struct SnapshotHeader {
    magic: u64,
    type_id: TypeId,
    guid: String,
}

/// An FMU state: the unit's clone and the glue state, tagged so foreign pointers are refused.
#[repr(C)]
struct Snapshot<U> {
    header: SnapshotHeader,
    glue: GlueState,
    unit: U,
}

fn payload_text(payload: &(dyn Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "non-string panic payload".to_string()
    }
}

/// Run `f` on the instance behind `c` with panic guard and error bookkeeping.
unsafe fn guarded<U: Unit>(
    c: fmi2Component,
    fname: &'static str,
    f: impl FnOnce(&mut Instance<U>) -> Result<fmi2Status, String>,
) -> fmi2Status {
    let p = c.cast::<Instance<U>>();
    if p.is_null() || (*p).magic != INSTANCE_MAGIC {
        return fmi2Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: checked non-NULL and tagged as our instance above.
        let inst = unsafe { &mut *p };
        inst.log.trace(|| fname.to_string());
        f(inst)
    }));
    let message = match result {
        Ok(Ok(status)) => return status,
        Ok(Err(message)) => format!("{fname}: {message}"),
        Err(payload) => {
            let text = format!("panic in {fname}: {}", payload_text(payload.as_ref()));
            let _ = catch_unwind(AssertUnwindSafe(move || drop(payload)));
            text
        }
    };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: as above; the closure that borrowed the instance has ended.
        unsafe { &mut *p }.fail(&message);
    }));
    fmi2Error
}

unsafe fn slice<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(format!("{what} is NULL with nvr = {n}"))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(format!("{what} is NULL with nvr = {n}"))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

unsafe fn c_str<'a>(p: fmi2String, what: &str) -> Result<&'a str, String> {
    if p.is_null() {
        return Err(format!("{what} is NULL"));
    }
    CStr::from_ptr(p)
        .to_str()
        .map_err(|_| format!("{what} is not valid UTF-8"))
}

fn describe(v: &Variable) -> String {
    format!(
        "{} variable '{}' (vr {}, {} {})",
        type_name(v.var_type),
        v.name,
        v.vr,
        causality_name(v.causality),
        variability_name(v.variability)
    )
}

/// Whether the glue applies a variable's start value after `Unit::new`.
fn applies_start(v: &Variable) -> bool {
    v.variability != Variability::Constant
        && match v.causality {
            Causality::Parameter | Causality::Input => true,
            Causality::Local => matches!(effective_initial(v), Some(Initial::Exact | Initial::Approx)),
            Causality::CalculatedParameter | Causality::Output => false,
        }
}

fn check_settable(v: &Variable, phase: Phase) -> Result<(), String> {
    let init = effective_initial(v);
    let ok = v.variability != Variability::Constant
        && match v.causality {
            Causality::Output | Causality::CalculatedParameter => false,
            Causality::Input => true,
            Causality::Parameter => phase != Phase::StepComplete || v.variability == Variability::Tunable,
            Causality::Local => match phase {
                Phase::Instantiated => matches!(init, Some(Initial::Exact | Initial::Approx)),
                Phase::InitializationMode => init == Some(Initial::Exact),
                _ => false,
            },
        };
    if ok {
        Ok(())
    } else {
        Err(format!("{} cannot be set in state {phase:?}", describe(v)))
    }
}

fn check_value(v: &Variable, value: &Value) -> Result<(), String> {
    let x = match value {
        Value::Real(x) if !x.is_finite() => {
            return Err(format!("value {x} for {} is not finite", describe(v)));
        }
        Value::Real(x) => *x,
        Value::Integer(i) => f64::from(*i),
        Value::Boolean(_) | Value::String(_) => return Ok(()),
    };
    if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
        return Err(format!(
            "value {x} for {} is outside [{}, {}]",
            describe(v),
            v.min.map_or("-inf".to_string(), |m| m.to_string()),
            v.max.map_or("inf".to_string(), |m| m.to_string()),
        ));
    }
    Ok(())
}

fn set_value<U: Unit>(unit: &mut U, v: &Variable, value: &Value) -> UnitResult<()> {
    match value {
        Value::Real(x) => unit.set_real(v.vr, *x),
        Value::Integer(i) => unit.set_integer(v.vr, *i),
        Value::Boolean(b) => unit.set_boolean(v.vr, *b),
        Value::String(s) => unit.set_string(v.vr, s),
    }
}

/// `U::new` followed by the start values of the variable table.
fn fresh_unit<U: Unit>(model: &Model, env: &Environment, log: &Logger) -> Result<U, String> {
    let mut unit = U::new(env, log).map_err(|e| format!("creating the unit failed: {e}"))?;
    for v in model.info.variables.iter().filter(|v| applies_start(v)) {
        if let Some(start) = &v.start {
            set_value(&mut unit, v, start)
                .map_err(|e| format!("applying the start value of '{}' failed: {e}", v.name))?;
        }
    }
    Ok(unit)
}

/// `fmi2GetTypesPlatform`: `"default"`.
pub fn fmi2_get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`: `"2.0"`.
pub fn fmi2_get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// `fmi2Instantiate`: a new instance of `U`, or NULL (with a logged reason).
#[allow(clippy::too_many_arguments)]
pub unsafe fn fmi2_instantiate<U: Unit>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    let callbacks = *functions;
    let name = if instance_name.is_null() {
        CString::default()
    } else {
        CStr::from_ptr(instance_name).to_owned()
    };
    let standard: Vec<String> = description::STANDARD_LOG_CATEGORIES
        .iter()
        .map(|(n, _)| (*n).to_string())
        .collect();
    let early = Logger::new(callbacks, name.clone(), &standard, logging_on != 0);
    let result = catch_unwind(AssertUnwindSafe(|| {
        instantiate::<U>(
            name,
            fmu_type,
            fmu_guid,
            fmu_resource_location,
            callbacks,
            logging_on != 0,
        )
    }));
    let message = match result {
        Ok(Ok(c)) => return c,
        Ok(Err(message)) => format!("fmi2Instantiate: {message}"),
        Err(payload) => format!("panic in fmi2Instantiate: {}", payload_text(payload.as_ref())),
    };
    let _ = catch_unwind(AssertUnwindSafe(|| early.report(fmi2Error, &message)));
    std::ptr::null_mut()
}

unsafe fn instantiate<U: Unit>(
    name: CString,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    fmu_resource_location: fmi2String,
    callbacks: fmi2CallbackFunctions,
    logging_on: bool,
) -> Result<fmi2Component, String> {
    let model = Model::new(U::model_info()).map_err(|e| format!("invalid model description: {e}"))?;
    if fmu_type != fmi2CoSimulation {
        return Err(format!(
            "fmuType {fmu_type} is not fmi2CoSimulation ({fmi2CoSimulation}); this FMU supports co-simulation only"
        ));
    }
    let given = c_str(fmu_guid, "fmuGUID")?;
    if given != model.guid {
        return Err(format!(
            "GUID {given} does not match this FMU's GUID {}",
            model.guid
        ));
    }
    let resource_dir = if fmu_resource_location.is_null() {
        None
    } else {
        crate::uri::resource_dir_from_uri(c_str(fmu_resource_location, "fmuResourceLocation")?)?
    };
    let log = Logger::new(callbacks, name, &model.categories, logging_on);
    let env = Environment {
        instance_name: log.name.to_string_lossy().into_owned(),
        resource_dir,
        ..Environment::default()
    };
    log.trace(|| format!("fmi2Instantiate: {} ({})", model.info.model_name, model.guid));
    let unit = fresh_unit::<U>(&model, &env, &log)?;
    let inst = Box::new(Instance {
        magic: INSTANCE_MAGIC,
        model,
        log,
        env,
        glue: GlueState::fresh(),
        unit,
        strings: Vec::new(),
        get_positions: Positions::default(),
        set_positions: Positions::default(),
    });
    Ok(Box::into_raw(inst).cast())
}

/// `fmi2FreeInstance`: release the instance; NULL is a no-op.
pub unsafe fn fmi2_free_instance<U: Unit>(c: fmi2Component) {
    let p = c.cast::<Instance<U>>();
    if p.is_null() || (*p).magic != INSTANCE_MAGIC {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: made by Box::into_raw in fmi2_instantiate and tagged; the tag is cleared first.
        let mut inst = unsafe { Box::from_raw(p) };
        inst.log.trace(|| "fmi2FreeInstance".to_string());
        inst.magic = 0;
        drop(inst);
    }));
}

/// `fmi2SetDebugLogging`: per-category switch; unknown category names are ignored with a warning.
pub unsafe fn fmi2_set_debug_logging<U: Unit>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n_categories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    guarded::<U>(c, "fmi2SetDebugLogging", |inst| {
        let on = logging_on != 0;
        if n_categories == 0 {
            inst.log.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(fmi2OK);
        }
        let names = slice(categories, n_categories, "categories")?;
        let mut positions = Vec::new();
        let mut unknown = Vec::new();
        for &p in names {
            let name = c_str(p, "a category name")?;
            match inst.log.position(name) {
                Some(i) => positions.push(i),
                None => unknown.push(name.to_string()),
            }
        }
        for i in positions {
            if let Some(e) = inst.log.enabled.get_mut(i) {
                *e = on;
            }
        }
        if unknown.is_empty() {
            Ok(fmi2OK)
        } else {
            inst.log.report(
                fmi2Warning,
                &format!(
                    "fmi2SetDebugLogging: unknown log categories ignored: {}",
                    unknown.join(", ")
                ),
            );
            Ok(fmi2Warning)
        }
    })
}

/// `fmi2SetupExperiment`: store start, stop and tolerance for `Unit::initialize`.
pub unsafe fn fmi2_setup_experiment<U: Unit>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    guarded::<U>(c, "fmi2SetupExperiment", |inst| {
        inst.require(&[Phase::Instantiated])?;
        if !start_time.is_finite() {
            return Err(format!("startTime {start_time} is not finite"));
        }
        let stop = (stop_time_defined != 0).then_some(stop_time);
        if let Some(stop) = stop {
            if !stop.is_finite() || stop < start_time {
                return Err(format!(
                    "stopTime {stop} must be finite and not before startTime {start_time}"
                ));
            }
        }
        let tol = (tolerance_defined != 0).then_some(tolerance);
        if let Some(tol) = tol {
            if !(tol.is_finite() && tol > 0.0) {
                return Err(format!("tolerance {tol} must be positive and finite"));
            }
        }
        inst.glue.start_time = start_time;
        inst.glue.time = start_time;
        inst.glue.stop_time = stop;
        inst.glue.tolerance = tol;
        Ok(fmi2OK)
    })
}

/// `fmi2EnterInitializationMode`.
pub unsafe fn fmi2_enter_initialization_mode<U: Unit>(c: fmi2Component) -> fmi2Status {
    guarded::<U>(c, "fmi2EnterInitializationMode", |inst| {
        inst.require(&[Phase::Instantiated])?;
        inst.glue.time = inst.glue.start_time;
        inst.glue.phase = Phase::InitializationMode;
        Ok(fmi2OK)
    })
}

/// `fmi2ExitInitializationMode`: runs `Unit::initialize`.
pub unsafe fn fmi2_exit_initialization_mode<U: Unit>(c: fmi2Component) -> fmi2Status {
    guarded::<U>(c, "fmi2ExitInitializationMode", |inst| {
        inst.require(&[Phase::InitializationMode])?;
        let env = inst.environment();
        inst.unit
            .initialize(&env, &inst.log)
            .map_err(|e| format!("initialization failed: {e}"))?;
        inst.glue.phase = Phase::StepComplete;
        Ok(fmi2OK)
    })
}

/// `fmi2Terminate`.
pub unsafe fn fmi2_terminate<U: Unit>(c: fmi2Component) -> fmi2Status {
    guarded::<U>(c, "fmi2Terminate", |inst| {
        inst.require(&[Phase::StepComplete])?;
        inst.glue.phase = Phase::Terminated;
        Ok(fmi2OK)
    })
}

/// `fmi2Reset`: back to the freshly instantiated state with a new unit and its start values.
pub unsafe fn fmi2_reset<U: Unit>(c: fmi2Component) -> fmi2Status {
    guarded::<U>(c, "fmi2Reset", |inst| {
        inst.require(ANY_PHASE)?;
        let env = Environment {
            instance_name: inst.env.instance_name.clone(),
            resource_dir: inst.env.resource_dir.clone(),
            ..Environment::default()
        };
        inst.unit = fresh_unit::<U>(&inst.model, &env, &inst.log)?;
        inst.glue = GlueState::fresh();
        inst.strings.clear();
        Ok(fmi2OK)
    })
}

/// `fmi2DoStep`: `current_communication_point` must be the instance's current time.
pub unsafe fn fmi2_do_step<U: Unit>(
    c: fmi2Component,
    current_communication_point: fmi2Real,
    communication_step_size: fmi2Real,
    _no_set_fmu_state_prior_to_current_point: fmi2Boolean,
) -> fmi2Status {
    guarded::<U>(c, "fmi2DoStep", |inst| {
        inst.require(&[Phase::StepComplete])?;
        let (t, h) = (current_communication_point, communication_step_size);
        inst.log.trace(|| format!("fmi2DoStep(t = {t:?}, h = {h:?})"));
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("communication step size {h} must be positive and finite"));
        }
        let now = inst.glue.time;
        let tol = |x: f64| 1e-9 * x.abs().max(1.0);
        if !t.is_finite() || (t - now).abs() > tol(now) {
            return Err(format!(
                "currentCommunicationPoint {t:?} does not match the FMU's time {now:?}"
            ));
        }
        let end = t + h;
        if let Some(stop) = inst.glue.stop_time {
            if end > stop + tol(stop) {
                return Err(format!(
                    "a step from {t:?} by {h:?} passes the stop time {stop:?}"
                ));
            }
        }
        inst.unit
            .do_step(t, h, &inst.log)
            .map_err(|e| format!("step from t = {t:?} with h = {h:?} failed: {e}"))?;
        inst.glue.time = end;
        Ok(fmi2OK)
    })
}

fn unsupported(what: &str) -> Result<fmi2Status, String> {
    Err(format!("{what} is not supported by this FMU"))
}

/// `fmi2GetDirectionalDerivative`: not supported (`fmi2Error`).
pub unsafe fn fmi2_get_directional_derivative<U: Unit>(
    c: fmi2Component,
    _v_unknown_ref: *const fmi2ValueReference,
    _n_unknown: usize,
    _v_known_ref: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetDirectionalDerivative", |_| {
        unsupported("providing directional derivatives")
    })
}

/// `fmi2SetRealInputDerivatives`: not supported (`fmi2Error`).
pub unsafe fn fmi2_set_real_input_derivatives<U: Unit>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guarded::<U>(c, "fmi2SetRealInputDerivatives", |_| {
        unsupported("interpolating inputs")
    })
}

/// `fmi2GetRealOutputDerivatives`: not supported (`fmi2Error`).
pub unsafe fn fmi2_get_real_output_derivatives<U: Unit>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetRealOutputDerivatives", |_| {
        unsupported("providing output derivatives")
    })
}

/// `fmi2CancelStep`: not supported (`fmi2Error`; steps never run asynchronously).
pub unsafe fn fmi2_cancel_step<U: Unit>(c: fmi2Component) -> fmi2Status {
    guarded::<U>(c, "fmi2CancelStep", |_| unsupported("cancelling a step"))
}

fn no_status(kind: fmi2StatusKind, t: &str) -> Result<fmi2Status, String> {
    Err(format!(
        "status kind {kind} is not available as {t}; this FMU never answers fmi2Pending"
    ))
}

/// `fmi2GetStatus`: no kind is available (`fmi2Error`).
pub unsafe fn fmi2_get_status<U: Unit>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetStatus", |inst| {
        inst.require(STATUS_PHASES)?;
        no_status(s, "fmi2Status")
    })
}

/// `fmi2GetRealStatus`: `fmi2LastSuccessfulTime` is the current communication point.
pub unsafe fn fmi2_get_real_status<U: Unit>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetRealStatus", |inst| {
        inst.require(STATUS_PHASES)?;
        if s != fmi2LastSuccessfulTime {
            return no_status(s, "fmi2Real");
        }
        if value.is_null() {
            return Err("value is NULL".to_string());
        }
        *value = inst.glue.time;
        Ok(fmi2OK)
    })
}

/// `fmi2GetIntegerStatus`: no kind is available (`fmi2Error`).
pub unsafe fn fmi2_get_integer_status<U: Unit>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetIntegerStatus", |inst| {
        inst.require(STATUS_PHASES)?;
        no_status(s, "fmi2Integer")
    })
}

/// `fmi2GetBooleanStatus`: `fmi2Terminated` is always false (the unit never asks to stop).
pub unsafe fn fmi2_get_boolean_status<U: Unit>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetBooleanStatus", |inst| {
        inst.require(STATUS_PHASES)?;
        if s != fmi2Terminated {
            return no_status(s, "fmi2Boolean");
        }
        if value.is_null() {
            return Err("value is NULL".to_string());
        }
        *value = fmi2False;
        Ok(fmi2OK)
    })
}

/// `fmi2GetStringStatus`: no kind is available (`fmi2Error`).
pub unsafe fn fmi2_get_string_status<U: Unit>(
    c: fmi2Component,
    s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded::<U>(c, "fmi2GetStringStatus", |inst| {
        inst.require(STATUS_PHASES)?;
        no_status(s, "fmi2String")
    })
}

#[cfg(test)]
#[path = "glue_tests.rs"]
mod tests;
