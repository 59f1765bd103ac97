#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};

use super::*;
use crate::unit::{no_variable, UnitError};
use crate::variables::UnitDefinition;

// ---------------------------------------------------------------- toy units

/// A damped oscillator m·x'' + c·x' + k·x = F, integrated by RK4 with `n_sub` sub-steps.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Toy {
    m: f64,
    k: f64,
    c: f64,
    x0: f64,
    f: f64,
    x: f64,
    v: f64,
    n_sub: i32,
    panic: bool,
    damped: bool,
    label: String,
    fail_at: f64,
    t_seen: f64,
    resource_dir: String,
}

mod vr {
    pub const M: u32 = 0;
    pub const K: u32 = 1;
    pub const F: u32 = 2;
    pub const X: u32 = 3;
    pub const V: u32 = 4;
    pub const X0: u32 = 5;
    pub const N_SUB: u32 = 6;
    pub const PANIC: u32 = 7;
    pub const LABEL: u32 = 8;
    pub const FAIL_AT: u32 = 9;
    pub const C: u32 = 10;
    /// The damping the toy refuses in `set_real`.
    pub const REFUSED_C: f64 = 13.0;
    pub const T_SEEN: u32 = 11;
    pub const RESOURCES: u32 = 12;
    pub const DAMPED: u32 = 13;
}

fn boolean_input(name: &str, vr: u32, start: bool) -> Variable {
    Variable {
        name: name.into(),
        vr,
        var_type: VarType::Boolean,
        causality: Causality::Input,
        variability: Variability::Discrete,
        initial: None,
        start: Some(Value::Boolean(start)),
        unit: None,
        min: None,
        max: None,
        description: String::new(),
    }
}

impl Unit for Toy {
    fn model_info() -> ModelInfo {
        ModelInfo {
            model_name: "Toy".into(),
            model_identifier: "toy".into(),
            description: "damped oscillator for the glue tests".into(),
            version: "1".into(),
            units: vec![
                UnitDefinition::new("kg", 1, 0, 0, 0),
                UnitDefinition::new("N/m", 1, 0, -2, 0),
                UnitDefinition::new("N.s/m", 1, 0, -1, 0),
                UnitDefinition::new("N", 1, 1, -2, 0),
                UnitDefinition::new("m", 0, 1, 0, 0),
                UnitDefinition::new("m/s", 0, 1, -1, 0),
                UnitDefinition::new("s", 0, 0, 1, 0),
            ],
            log_categories: vec![("logToy".into(), "toy traces".into())],
            default_experiment: None,
            variables: vec![
                Variable::parameter("m", vr::M, Value::Real(1.0), "mass").with_unit("kg"),
                Variable::parameter("k", vr::K, Value::Real(4.0), "stiffness")
                    .with_unit("N/m")
                    .with_range(Some(0.0), None)
                    .with_variability(Variability::Tunable),
                Variable::input("F", vr::F, 0.0, "N", "force"),
                Variable::output("x", vr::X, "m", "position"),
                Variable::output("v", vr::V, "m/s", "velocity"),
                Variable::parameter("x0", vr::X0, Value::Real(1.0), "initial position").with_unit("m"),
                Variable::parameter("n_sub", vr::N_SUB, Value::Integer(10), "sub-steps")
                    .with_range(Some(1.0), Some(1000.0)),
                boolean_input("panic", vr::PANIC, false),
                Variable::parameter("label", vr::LABEL, Value::String("toy".into()), "a label"),
                Variable::parameter("fail_at", vr::FAIL_AT, Value::Real(1e9), "fail from this time")
                    .with_unit("s")
                    .with_variability(Variability::Tunable),
                Variable::parameter("c", vr::C, Value::Real(0.1), "damping").with_unit("N.s/m"),
                Variable::output("t_seen", vr::T_SEEN, "s", "end of the last step"),
                Variable {
                    name: "resource_dir".into(),
                    vr: vr::RESOURCES,
                    var_type: VarType::String,
                    causality: Causality::Local,
                    variability: Variability::Discrete,
                    initial: None,
                    start: None,
                    unit: None,
                    min: None,
                    max: None,
                    description: String::new(),
                },
                boolean_input("damped", vr::DAMPED, true),
            ],
        }
    }

    fn new(env: &Environment, _log: &dyn Log) -> UnitResult<Self> {
        if env.instance_name == "panic-new" {
            panic!("toy panic in new");
        }
        if env.instance_name == "fail-new" {
            return Err(UnitError::new("toy refuses to be created"));
        }
        // Everything neutral (NaN or sentinel): only the glue's start values make it usable.
        Ok(Self {
            m: f64::NAN,
            k: f64::NAN,
            c: f64::NAN,
            x0: f64::NAN,
            f: f64::NAN,
            x: f64::NAN,
            v: f64::NAN,
            n_sub: -1,
            panic: true,
            damped: false,
            label: String::new(),
            fail_at: f64::NAN,
            t_seen: f64::NAN,
            resource_dir: env
                .resource_dir
                .as_ref()
                .map(|p| p.to_string_lossy().into_owned())
                .unwrap_or_default(),
        })
    }

    fn initialize(&mut self, env: &Environment, log: &dyn Log) -> UnitResult<()> {
        if self.m.is_nan() || self.m <= 0.0 {
            return Err(UnitError::new(format!("mass m = {} must be positive", self.m)));
        }
        self.x = self.x0;
        self.v = 0.0;
        self.t_seen = env.start_time;
        log.log(
            Severity::Info,
            "logToy",
            &format!("initialized; stop = {:?}", env.stop_time),
        );
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &dyn Log) -> UnitResult<()> {
        if self.panic {
            panic!("toy panic at t = {t}");
        }
        if t >= self.fail_at {
            return Err(UnitError::new(format!("toy failure at t = {t}")));
        }
        log.info(&format!("step %s%n from {t} nul\0here"));
        let c = if self.damped { self.c } else { 0.0 };
        let acc = |x: f64, v: f64| (self.f - c * v - self.k * x) / self.m;
        let dt = h / f64::from(self.n_sub);
        let (mut x, mut v) = (self.x, self.v);
        for _ in 0..self.n_sub {
            let (k1x, k1v) = (v, acc(x, v));
            let (k2x, k2v) = (v + 0.5 * dt * k1v, acc(x + 0.5 * dt * k1x, v + 0.5 * dt * k1v));
            let (k3x, k3v) = (v + 0.5 * dt * k2v, acc(x + 0.5 * dt * k2x, v + 0.5 * dt * k2v));
            let (k4x, k4v) = (v + dt * k3v, acc(x + dt * k3x, v + dt * k3v));
            x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        self.x = x;
        self.v = v;
        self.t_seen = t + h;
        Ok(())
    }

    fn get_real(&self, r: u32) -> UnitResult<f64> {
        Ok(match r {
            vr::M => self.m,
            vr::K => self.k,
            vr::F => self.f,
            vr::X => self.x,
            vr::V => self.v,
            vr::X0 => self.x0,
            vr::FAIL_AT => self.fail_at,
            vr::C => self.c,
            vr::T_SEEN => self.t_seen,
            _ => return Err(no_variable("Real", r)),
        })
    }

    fn set_real(&mut self, r: u32, value: f64) -> UnitResult<()> {
        match r {
            vr::M => self.m = value,
            vr::K => self.k = value,
            vr::F => self.f = value,
            vr::X0 => self.x0 = value,
            vr::FAIL_AT => self.fail_at = value,
            // A value the description admits and the unit refuses: the glue must name the variable.
            vr::C if value == vr::REFUSED_C => return Err(UnitError::new("the toy refuses this damping")),
            vr::C => self.c = value,
            _ => return Err(no_variable("Real", r)),
        }
        Ok(())
    }

    fn get_integer(&self, r: u32) -> UnitResult<i32> {
        match r {
            vr::N_SUB => Ok(self.n_sub),
            _ => Err(no_variable("Integer", r)),
        }
    }

    fn set_integer(&mut self, r: u32, value: i32) -> UnitResult<()> {
        match r {
            vr::N_SUB => {
                self.n_sub = value;
                Ok(())
            }
            _ => Err(no_variable("Integer", r)),
        }
    }

    fn get_boolean(&self, r: u32) -> UnitResult<bool> {
        match r {
            vr::PANIC => Ok(self.panic),
            vr::DAMPED => Ok(self.damped),
            _ => Err(no_variable("Boolean", r)),
        }
    }

    fn set_boolean(&mut self, r: u32, value: bool) -> UnitResult<()> {
        match r {
            vr::PANIC => self.panic = value,
            vr::DAMPED => self.damped = value,
            _ => return Err(no_variable("Boolean", r)),
        }
        Ok(())
    }

    fn get_string(&self, r: u32) -> UnitResult<String> {
        match r {
            vr::LABEL => Ok(self.label.clone()),
            vr::RESOURCES => Ok(self.resource_dir.clone()),
            _ => Err(no_variable("String", r)),
        }
    }

    fn set_string(&mut self, r: u32, value: &str) -> UnitResult<()> {
        match r {
            vr::LABEL => {
                self.label = value.to_string();
                Ok(())
            }
            _ => Err(no_variable("String", r)),
        }
    }
}

/// A second, unrelated unit: counts its steps.
#[derive(Clone, Debug, Serialize, Deserialize)]
struct Counter {
    count: i32,
}

impl Unit for Counter {
    fn model_info() -> ModelInfo {
        ModelInfo {
            model_name: "Counter".into(),
            model_identifier: "counter".into(),
            description: String::new(),
            version: "1".into(),
            units: vec![],
            log_categories: vec![],
            default_experiment: None,
            variables: vec![Variable {
                name: "count".into(),
                vr: 0,
                var_type: VarType::Integer,
                causality: Causality::Output,
                variability: Variability::Discrete,
                initial: None,
                start: None,
                unit: None,
                min: None,
                max: None,
                description: String::new(),
            }],
        }
    }
    fn new(_env: &Environment, _log: &dyn Log) -> UnitResult<Self> {
        Ok(Self { count: 0 })
    }
    fn initialize(&mut self, _env: &Environment, _log: &dyn Log) -> UnitResult<()> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64, _log: &dyn Log) -> UnitResult<()> {
        self.count += 1;
        Ok(())
    }
    fn get_real(&self, r: u32) -> UnitResult<f64> {
        Err(no_variable("Real", r))
    }
    fn set_real(&mut self, r: u32, _value: f64) -> UnitResult<()> {
        Err(no_variable("Real", r))
    }
    fn get_integer(&self, r: u32) -> UnitResult<i32> {
        if r == 0 {
            Ok(self.count)
        } else {
            Err(no_variable("Integer", r))
        }
    }
}

// ---------------------------------------------------------------- test logger

/// One logger call as received.
#[derive(Clone, Debug)]
struct Logged {
    name: String,
    status: c_int,
    category: String,
    format: String,
    message: String,
}

#[derive(Default)]
struct Sink(Mutex<Vec<Logged>>);

unsafe fn text(p: *const c_char) -> String {
    assert!(!p.is_null(), "logger got a NULL string");
    CStr::from_ptr(p).to_string_lossy().into_owned()
}

unsafe extern "C" fn test_logger(
    env: *mut c_void,
    name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    let sink = &*(env as *const Sink);
    sink.0.lock().unwrap().push(Logged {
        name: text(name),
        status,
        category: text(category),
        format: text(format),
        message: text(message),
    });
}

type Fixed =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);
type Variadic = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

fn callbacks(sink: &Sink) -> fmi2CallbackFunctions {
    // Test-only: stable Rust cannot define a variadic function. On x86_64 SysV (and aarch64 Linux)
    // calling a non-variadic function through a variadic pointer with these pointer/int arguments
    // passes them in the same registers, so the glue's `"%s", msg` call reaches `test_logger` intact.
    let logger: Variadic = unsafe { std::mem::transmute::<Fixed, Variadic>(test_logger) };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink as *const Sink as *mut c_void,
    }
}

fn cs(s: &str) -> CString {
    CString::new(s).unwrap()
}

// ---------------------------------------------------------------- harness

struct Fmu {
    c: fmi2Component,
    sink: Box<Sink>,
}

// SAFETY (test): an instance is only used by one thread at a time.
unsafe impl Send for Fmu {}

fn toy_guid() -> String {
    crate::description::guid(&Toy::model_info())
}

fn try_instantiate(
    name: &str,
    fmu_type: fmi2Type,
    guid: &str,
    resources: Option<&str>,
    logging_on: bool,
) -> (fmi2Component, Box<Sink>) {
    let sink = Box::new(Sink::default());
    let cb = callbacks(&sink);
    let (name, guid) = (cs(name), cs(guid));
    let res = resources.map(cs);
    let c = unsafe {
        fmi2_instantiate::<Toy>(
            name.as_ptr(),
            fmu_type,
            guid.as_ptr(),
            res.as_ref().map_or(null(), |r| r.as_ptr()),
            &cb,
            fmi2False,
            fmi2Boolean::from(logging_on),
        )
    };
    // The callbacks struct, name, GUID and URI die on return: the instance must have copied them.
    (c, sink)
}

impl Fmu {
    fn new() -> Self {
        Self::with_logging(true)
    }

    fn with_logging(on: bool) -> Self {
        let (c, sink) = try_instantiate("toy1", fmi2CoSimulation, &toy_guid(), None, on);
        assert!(!c.is_null(), "instantiate failed: {:?}", sink.0.lock().unwrap());
        Self { c, sink }
    }

    fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            fmi2_setup_experiment::<Toy>(
                self.c,
                fmi2False,
                0.0,
                start,
                fmi2Boolean::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    fn enter(&self) -> fmi2Status {
        unsafe { fmi2_enter_initialization_mode::<Toy>(self.c) }
    }

    fn exit(&self) -> fmi2Status {
        unsafe { fmi2_exit_initialization_mode::<Toy>(self.c) }
    }

    /// Setup, enter and exit initialization, all expected to succeed.
    fn init(&self, start: f64, stop: Option<f64>) {
        assert_eq!(self.setup(start, stop), fmi2OK);
        assert_eq!(self.enter(), fmi2OK);
        assert_eq!(self.exit(), fmi2OK, "{:?}", self.messages());
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { fmi2_do_step::<Toy>(self.c, t, h, fmi2False) }
    }

    fn get_real(&self, r: u32) -> f64 {
        let mut x = f64::NAN;
        let s = unsafe { fmi2_get_real::<Toy>(self.c, &r, 1, &mut x) };
        assert_eq!(s, fmi2OK, "{:?}", self.messages());
        x
    }

    fn set_real(&self, r: u32, x: f64) -> fmi2Status {
        unsafe { fmi2_set_real::<Toy>(self.c, &r, 1, &x) }
    }

    fn set_integer(&self, r: u32, x: i32) -> fmi2Status {
        unsafe { fmi2_set_integer::<Toy>(self.c, &r, 1, &x) }
    }

    fn set_boolean(&self, r: u32, x: fmi2Boolean) -> fmi2Status {
        unsafe { fmi2_set_boolean::<Toy>(self.c, &r, 1, &x) }
    }

    fn get_strings(&self, vrs: &[u32]) -> (fmi2Status, Vec<fmi2String>) {
        let mut out = vec![null(); vrs.len()];
        let s = unsafe { fmi2_get_string::<Toy>(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        (s, out)
    }

    fn last_successful_time(&self) -> (fmi2Status, f64) {
        let mut t = f64::NAN;
        let s = unsafe { fmi2_get_real_status::<Toy>(self.c, fmi2LastSuccessfulTime, &mut t) };
        (s, t)
    }

    fn reset(&self) -> fmi2Status {
        unsafe { fmi2_reset::<Toy>(self.c) }
    }

    fn logged(&self) -> Vec<Logged> {
        self.sink.0.lock().unwrap().clone()
    }

    fn messages(&self) -> Vec<String> {
        self.logged().into_iter().map(|l| l.message).collect()
    }

    fn clear_log(&self) {
        self.sink.0.lock().unwrap().clear();
    }

    /// The single error message logged since the last `clear_log`, checked to name `needles`.
    fn expect_error(&self, needles: &[&str]) {
        let errors: Vec<_> = self
            .logged()
            .into_iter()
            .filter(|l| l.status == fmi2Error)
            .collect();
        assert_eq!(errors.len(), 1, "expected one error, got {errors:?}");
        let e = &errors[0];
        assert_eq!(e.category, "logStatusError");
        assert_eq!(e.format, "%s");
        assert_eq!(e.name, "toy1");
        for n in needles {
            assert!(e.message.contains(n), "'{n}' not in '{}'", e.message);
        }
        self.clear_log();
    }

    /// Put the instance back into a usable, initialized state after an expected error.
    fn restart(&self) {
        assert_eq!(self.reset(), fmi2OK);
        self.init(0.0, None);
        self.clear_log();
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { fmi2_free_instance::<Toy>(self.c) };
    }
}

/// The closed-form free response of the toy with its start values (m 1, k 4, c 0.1, x0 1).
fn exact_x(t: f64) -> f64 {
    let gamma = 0.05;
    let wd = (4.0f64 - gamma * gamma).sqrt();
    (-gamma * t).exp() * ((wd * t).cos() + gamma / wd * (wd * t).sin())
}

// ---------------------------------------------------------------- tests

#[test]
fn platform_and_version() {
    unsafe {
        assert_eq!(CStr::from_ptr(fmi2_get_types_platform()).to_str(), Ok("default"));
        assert_eq!(CStr::from_ptr(fmi2_get_version()).to_str(), Ok("2.0"));
    }
}

#[test]
fn normal_sequence() {
    let fmu = Fmu::new();
    assert_eq!(fmu.setup(0.0, Some(1.0)), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    // Start values were applied by the glue (Toy::new leaves NaN and sentinels).
    assert_eq!(fmu.get_real(vr::K), 4.0);
    assert_eq!(fmu.get_real(vr::M), 1.0);
    assert_eq!(fmu.get_real(vr::F), 0.0);
    let mut n = 0;
    assert_eq!(
        unsafe { fmi2_get_integer::<Toy>(fmu.c, &vr::N_SUB, 1, &mut n) },
        fmi2OK
    );
    assert_eq!(n, 10);
    let mut b = [7; 2];
    let vrs = [vr::PANIC, vr::DAMPED];
    assert_eq!(
        unsafe { fmi2_get_boolean::<Toy>(fmu.c, vrs.as_ptr(), 2, b.as_mut_ptr()) },
        fmi2OK
    );
    assert_eq!(b, [fmi2False, fmi2True]);
    let (s, strs) = fmu.get_strings(&[vr::LABEL]);
    assert_eq!(s, fmi2OK);
    assert_eq!(unsafe { CStr::from_ptr(strs[0]) }.to_str(), Ok("toy"));
    assert_eq!(fmu.exit(), fmi2OK);

    let h = 0.01;
    for i in 0..100 {
        let t = f64::from(i) * h;
        assert_eq!(fmu.step(t, h), fmi2OK, "step {i}: {:?}", fmu.messages());
        // The unit saw the master's t and h.
        assert_eq!(fmu.get_real(vr::T_SEEN), t + h);
    }
    let x = fmu.get_real(vr::X);
    assert!(
        (x - exact_x(1.0)).abs() < 1e-8,
        "x(1) = {x}, exact {}",
        exact_x(1.0)
    );
    assert_eq!(fmu.last_successful_time(), (fmi2OK, 99.0 * h + h));
    let mut term = 7;
    assert_eq!(
        unsafe { fmi2_get_boolean_status::<Toy>(fmu.c, fmi2Terminated, &mut term) },
        fmi2OK
    );
    assert_eq!(term, fmi2False);
    // The stop time is reached: one more step is refused.
    assert_eq!(fmu.step(1.0, h), fmi2Error);
    fmu.expect_error(&["fmi2DoStep", "stop time"]);

    let fmu = Fmu::new();
    fmu.init(0.0, Some(1.0));
    assert_eq!(fmu.step(0.0, 0.5), fmi2OK);
    assert_eq!(unsafe { fmi2_terminate::<Toy>(fmu.c) }, fmi2OK);
    assert_eq!(fmu.get_real(vr::T_SEEN), 0.5);
    assert_eq!(fmu.step(0.5, 0.5), fmi2Error);
    fmu.expect_error(&["fmi2DoStep", "Terminated"]);
    assert!(fmu.logged().iter().all(|l| l.status != fmi2Error));
}

#[test]
fn nonzero_start_time_and_communication_points_from_the_master() {
    let fmu = Fmu::new();
    fmu.init(100.0, Some(100.3));
    // 100 + 3·0.1 accumulates differently from the master's 100 + n·0.1: both are accepted.
    for n in 0..3 {
        let t = 100.0 + f64::from(n) * 0.1;
        assert_eq!(fmu.step(t, 0.1), fmi2OK, "{:?}", fmu.messages());
    }
    assert_eq!(fmu.last_successful_time(), (fmi2OK, 100.0 + 2.0 * 0.1 + 0.1));
}

#[test]
fn logger_gets_percent_s_and_the_message_as_argument() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
    let logged = fmu.logged();
    let step = logged
        .iter()
        .find(|l| l.message.starts_with("step "))
        .expect("no step message");
    assert_eq!(step.message, "step %s%n from 0 nul\\0here");
    assert_eq!(step.format, "%s");
    assert_eq!(step.category, "logEvents");
    assert_eq!(step.status, fmi2OK);
    assert_eq!(step.name, "toy1");
    let init = logged
        .iter()
        .find(|l| l.message.starts_with("initialized"))
        .unwrap();
    assert_eq!(init.category, "logToy");
    // Every category used is declared.
    let declared = crate::description::log_categories(&Toy::model_info());
    assert!(
        logged.iter().all(|l| declared.contains(&l.category)),
        "{logged:?}"
    );
    // loggingOn traces the calls.
    assert!(logged
        .iter()
        .any(|l| l.category == "logCalls" && l.message.contains("fmi2DoStep")));
}

#[test]
fn debug_logging_filter() {
    let fmu = Fmu::with_logging(false);
    fmu.init(0.0, None);
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
    assert!(fmu.logged().is_empty(), "{:?}", fmu.logged());

    let cats = [cs("logEvents")];
    let ptrs: Vec<_> = cats.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(
        unsafe { fmi2_set_debug_logging::<Toy>(fmu.c, fmi2True, 1, ptrs.as_ptr()) },
        fmi2OK
    );
    assert_eq!(fmu.step(0.1, 0.1), fmi2OK);
    let logged = fmu.logged();
    assert!(logged.iter().any(|l| l.message.starts_with("step ")));
    assert!(logged.iter().all(|l| l.category == "logEvents"), "{logged:?}");
    fmu.clear_log();

    let cats = [cs("logEvents"), cs("noSuchCategory")];
    let ptrs: Vec<_> = cats.iter().map(|c| c.as_ptr()).collect();
    assert_eq!(
        unsafe { fmi2_set_debug_logging::<Toy>(fmu.c, fmi2False, 2, ptrs.as_ptr()) },
        fmi2Warning
    );
    let logged = fmu.logged();
    assert_eq!(logged.len(), 1);
    assert_eq!(logged[0].status, fmi2Warning);
    assert!(logged[0].message.contains("noSuchCategory"));
    fmu.clear_log();
    // logEvents was switched off despite the unknown name; errors are still logged.
    assert_eq!(fmu.step(0.2, 0.1), fmi2OK);
    assert!(fmu.logged().is_empty());
    assert_eq!(fmu.step(0.2, -1.0), fmi2Error);
    fmu.expect_error(&["fmi2DoStep"]);

    let fmu = Fmu::with_logging(false);
    assert_eq!(
        unsafe { fmi2_set_debug_logging::<Toy>(fmu.c, fmi2True, 0, null()) },
        fmi2OK
    );
    fmu.init(0.0, None);
    assert!(fmu.logged().iter().any(|l| l.category == "logCalls"));
    assert_eq!(
        unsafe { fmi2_set_debug_logging::<Toy>(fmu.c, fmi2True, 2, null()) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2SetDebugLogging", "NULL"]);
}

#[test]
fn calls_out_of_order() {
    let fmu = Fmu::new();
    fmu.clear_log();
    assert_eq!(fmu.step(0.0, 0.1), fmi2Error);
    fmu.expect_error(&["fmi2DoStep", "Instantiated"]);
    // Any error leaves the instance in the error state until reset.
    assert_eq!(fmu.enter(), fmi2Error);
    fmu.expect_error(&["fmi2EnterInitializationMode", "Error"]);
    assert_eq!(fmu.reset(), fmi2OK);

    assert_eq!(unsafe { fmi2_terminate::<Toy>(fmu.c) }, fmi2Error);
    fmu.expect_error(&["fmi2Terminate", "Instantiated"]);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.exit(), fmi2Error);
    fmu.expect_error(&["fmi2ExitInitializationMode", "Instantiated"]);
    assert_eq!(fmu.reset(), fmi2OK);
    let mut x = 0.0;
    assert_eq!(
        unsafe { fmi2_get_real::<Toy>(fmu.c, &vr::X, 1, &mut x) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2GetReal", "Instantiated"]);

    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Error);
    fmu.expect_error(&["fmi2DoStep", "InitializationMode"]);

    fmu.restart();
    assert_eq!(fmu.setup(0.0, None), fmi2Error);
    fmu.expect_error(&["fmi2SetupExperiment", "StepComplete"]);
    fmu.restart();
    assert_eq!(fmu.enter(), fmi2Error);
    fmu.expect_error(&["fmi2EnterInitializationMode", "StepComplete"]);
}

#[test]
fn reset_restores_start_values() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    assert_eq!(fmu.set_real(vr::K, 9.0), fmi2OK);
    assert_eq!(fmu.step(0.0, 0.5), fmi2OK);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(fmu.get_real(vr::K), 4.0);
    assert!(fmu.get_real(vr::X).is_nan(), "the unit is fresh");
    assert_eq!(fmu.exit(), fmi2OK);
    assert_eq!(fmu.step(0.0, 0.5), fmi2OK);
}

#[test]
fn bad_value_references_and_types() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    fmu.clear_log();
    assert_eq!(fmu.set_real(999, 1.0), fmi2Error);
    fmu.expect_error(&["fmi2SetReal", "999", "Real"]);
    fmu.restart();
    // vr 6 is an Integer: not a Real.
    assert_eq!(fmu.set_real(vr::N_SUB, 1.0), fmi2Error);
    fmu.expect_error(&["unknown Real value reference 6"]);
    fmu.restart();
    let mut x = 0.0;
    assert_eq!(
        unsafe { fmi2_get_real::<Toy>(fmu.c, &vr::N_SUB, 1, &mut x) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2GetReal", "unknown Real value reference 6"]);
    fmu.restart();
    let mut i = 0;
    assert_eq!(
        unsafe { fmi2_get_integer::<Toy>(fmu.c, &vr::X, 1, &mut i) },
        fmi2Error
    );
    fmu.expect_error(&["unknown Integer value reference 3"]);
}

/// A repeated array of value references reuses its looked-up positions but answers exactly as a fresh
/// lookup: the same references in another order, an unknown reference in an array of the same length,
/// and a bad value in a repeated array.
#[test]
fn repeated_value_reference_arrays_answer_as_fresh_ones() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    fmu.clear_log();
    let get = |vrs: [u32; 2]| {
        let mut out = [f64::NAN; 2];
        let s = unsafe { fmi2_get_real::<Toy>(fmu.c, vrs.as_ptr(), 2, out.as_mut_ptr()) };
        (s, out)
    };
    let set = |vrs: [u32; 2], vals: [f64; 2]| unsafe {
        fmi2_set_real::<Toy>(fmu.c, vrs.as_ptr(), 2, vals.as_ptr())
    };
    assert_eq!(set([vr::F, vr::K], [2.0, 9.0]), fmi2OK);
    assert_eq!(set([vr::F, vr::K], [3.0, 8.0]), fmi2OK);
    assert_eq!(set([vr::K, vr::F], [7.0, 4.0]), fmi2OK);
    assert_eq!(get([vr::F, vr::K]), (fmi2OK, [4.0, 7.0]));
    assert_eq!(get([vr::F, vr::K]), (fmi2OK, [4.0, 7.0]));
    assert_eq!(get([vr::K, vr::F]), (fmi2OK, [7.0, 4.0]));
    assert_eq!(get([vr::K, 999]).0, fmi2Error);
    fmu.expect_error(&["fmi2GetReal", "unknown Real value reference 999"]);
    fmu.restart();
    assert_eq!(set([vr::F, vr::K], [1.0, 2.0]), fmi2OK);
    assert_eq!(set([vr::F, vr::K], [5.0, -1.0]), fmi2Error);
    fmu.expect_error(&["'k'", "outside"]);
    assert_eq!(
        fmu.get_real(vr::F),
        1.0,
        "the array with a bad value changed nothing"
    );
    fmu.restart();
    assert_eq!(set([vr::F, vr::K], [1.0, 2.0]), fmi2OK);
    assert_eq!(set([vr::F, 999], [1.0, 2.0]), fmi2Error);
    fmu.expect_error(&["fmi2SetReal", "999"]);
    fmu.restart();
    assert_eq!(set([vr::F, vr::K], [6.0, 3.0]), fmi2OK);
    assert_eq!(get([vr::F, vr::K]), (fmi2OK, [6.0, 3.0]));
}

/// A value the unit refuses inside an array (the batch `set_reals` fails): the error names the
/// variable, as a single `set_real` would; the instance works again after a reset.
#[test]
fn a_value_the_unit_refuses_in_an_array_is_named() {
    let fmu = Fmu::new();
    let vrs = [vr::F, vr::C];
    for _ in 0..2 {
        assert_eq!(fmu.setup(0.0, None), fmi2OK);
        assert_eq!(fmu.enter(), fmi2OK);
        fmu.clear_log();
        let vals = [2.5, vr::REFUSED_C];
        assert_eq!(
            unsafe { fmi2_set_real::<Toy>(fmu.c, vrs.as_ptr(), 2, vals.as_ptr()) },
            fmi2Error
        );
        fmu.expect_error(&["fmi2SetReal", "setting 'c' failed", "refuses this damping"]);
        assert_eq!(fmu.reset(), fmi2OK);
    }
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    let vals = [1.5, 0.2];
    assert_eq!(
        unsafe { fmi2_set_real::<Toy>(fmu.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        fmi2OK
    );
    assert_eq!((fmu.get_real(vr::F), fmu.get_real(vr::C)), (1.5, 0.2));
}

#[test]
fn non_finite_and_out_of_range_inputs() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    fmu.clear_log();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(fmu.set_real(vr::F, bad), fmi2Error);
        fmu.expect_error(&["fmi2SetReal", "'F'", "not finite"]);
        fmu.restart();
    }
    // An array with one bad element changes nothing.
    let vrs = [vr::F, vr::K];
    let vals = [5.0, -1.0];
    assert_eq!(
        unsafe { fmi2_set_real::<Toy>(fmu.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        fmi2Error
    );
    fmu.expect_error(&["'k'", "outside"]);
    assert_eq!(fmu.get_real(vr::F), 0.0);
    fmu.restart();

    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.set_integer(vr::N_SUB, 0), fmi2Error);
    fmu.expect_error(&["fmi2SetInteger", "'n_sub'", "outside"]);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(fmu.set_integer(vr::N_SUB, 1000), fmi2OK);
}

#[test]
fn boolean_nonzero_is_true() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    assert_eq!(fmu.set_boolean(vr::DAMPED, 0), fmi2OK);
    let mut b = 7;
    assert_eq!(
        unsafe { fmi2_get_boolean::<Toy>(fmu.c, &vr::DAMPED, 1, &mut b) },
        fmi2OK
    );
    assert_eq!(b, fmi2False);
    assert_eq!(fmu.set_boolean(vr::DAMPED, -42), fmi2OK);
    assert_eq!(
        unsafe { fmi2_get_boolean::<Toy>(fmu.c, &vr::DAMPED, 1, &mut b) },
        fmi2OK
    );
    assert_eq!(b, fmi2True);
}

#[test]
fn setting_by_causality_and_state() {
    let fmu = Fmu::new();
    fmu.clear_log();
    // Fixed parameters and inputs in Instantiated and InitializationMode.
    assert_eq!(fmu.set_real(vr::M, 2.0), fmi2OK);
    assert_eq!(fmu.set_real(vr::F, 1.0), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    assert_eq!(fmu.set_real(vr::M, 1.0), fmi2OK);
    assert_eq!(fmu.exit(), fmi2OK);
    // After initialization: inputs and tunable parameters only.
    assert_eq!(fmu.set_real(vr::F, 0.5), fmi2OK);
    assert_eq!(fmu.set_real(vr::K, 5.0), fmi2OK);
    assert_eq!(fmu.set_real(vr::M, 3.0), fmi2Error);
    fmu.expect_error(&["fmi2SetReal", "'m'", "fixed", "StepComplete"]);
    fmu.restart();
    let s = cs("other");
    let p = s.as_ptr();
    assert_eq!(
        unsafe { fmi2_set_string::<Toy>(fmu.c, &vr::LABEL, 1, &p) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2SetString", "'label'"]);
    fmu.restart();
    // Outputs never.
    assert_eq!(fmu.set_real(vr::X, 0.0), fmi2Error);
    fmu.expect_error(&["fmi2SetReal", "'x'", "output"]);
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real(vr::X, 0.0), fmi2Error);
    fmu.clear_log();
    // Calculated locals never.
    let fmu = Fmu::new();
    assert_eq!(
        unsafe { fmi2_set_string::<Toy>(fmu.c, &vr::RESOURCES, 1, &p) },
        fmi2Error
    );
    // NULL string values and arrays.
    let fmu = Fmu::new();
    let np: fmi2String = null();
    assert_eq!(
        unsafe { fmi2_set_string::<Toy>(fmu.c, &vr::LABEL, 1, &np) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2SetString", "NULL"]);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(unsafe { fmi2_set_real::<Toy>(fmu.c, null(), 1, &1.0) }, fmi2Error);
    fmu.expect_error(&["fmi2SetReal", "vr is NULL"]);
    assert_eq!(fmu.reset(), fmi2OK);
    assert_eq!(
        unsafe { fmi2_set_real::<Toy>(fmu.c, &vr::F, 1, null()) },
        fmi2Error
    );
    fmu.expect_error(&["value is NULL"]);
    assert_eq!(fmu.reset(), fmi2OK);
    // nvr = 0 with NULL arrays is fine.
    assert_eq!(unsafe { fmi2_set_real::<Toy>(fmu.c, null(), 0, null()) }, fmi2OK);
    fmu.init(0.0, None);
    assert_eq!(
        unsafe { fmi2_get_real::<Toy>(fmu.c, null(), 2, null_mut()) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2GetReal", "NULL"]);
}

#[test]
fn bad_steps() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    fmu.clear_log();
    for h in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        assert_eq!(fmu.step(0.0, h), fmi2Error, "h = {h}");
        fmu.expect_error(&["fmi2DoStep", "step size"]);
        fmu.restart();
    }
    // The first communication point must be the start time.
    assert_eq!(fmu.step(0.5, 0.1), fmi2Error);
    fmu.expect_error(&["fmi2DoStep", "currentCommunicationPoint 0.5", "time 0.0"]);
    fmu.restart();
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
    // Going back, repeating or leaving a gap.
    for t in [0.0, 0.05, 0.2, f64::NAN] {
        assert_eq!(fmu.step(t, 0.1), fmi2Error, "t = {t}");
        fmu.expect_error(&["fmi2DoStep", "currentCommunicationPoint"]);
        fmu.restart();
        assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
    }
    // Within 1e-9 relative is fine.
    assert_eq!(fmu.step(0.1 + 1e-12, 0.1), fmi2OK);
}

#[test]
fn unit_errors_and_failed_steps() {
    let fmu = Fmu::new();
    assert_eq!(fmu.set_real(vr::M, 0.0), fmi2OK);
    assert_eq!(fmu.setup(0.0, None), fmi2OK);
    assert_eq!(fmu.enter(), fmi2OK);
    fmu.clear_log();
    assert_eq!(fmu.exit(), fmi2Error);
    fmu.expect_error(&["fmi2ExitInitializationMode", "mass m = 0 must be positive"]);
    assert_eq!(fmu.step(0.0, 0.1), fmi2Error);
    fmu.expect_error(&["fmi2DoStep", "Error"]);

    fmu.restart();
    assert_eq!(fmu.set_real(vr::FAIL_AT, 0.2), fmi2OK);
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
    assert_eq!(fmu.step(0.1, 0.1), fmi2OK);
    fmu.clear_log();
    assert_eq!(fmu.step(0.2, 0.1), fmi2Error);
    fmu.expect_error(&["fmi2DoStep", "t = 0.2", "toy failure"]);
    // Diagnostics in the error state: the last successful time and the values.
    let (s, t) = fmu.last_successful_time();
    assert_eq!((s, t), (fmi2OK, 0.1 + 0.1));
    assert!(fmu.get_real(vr::X).is_finite());
    assert_eq!(fmu.set_real(vr::F, 1.0), fmi2Error);
    fmu.expect_error(&["fmi2SetReal", "Error"]);
}

#[test]
fn panics_become_errors() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    assert_eq!(fmu.set_boolean(vr::PANIC, fmi2True), fmi2OK);
    fmu.clear_log();
    assert_eq!(fmu.step(0.0, 0.1), fmi2Error);
    fmu.expect_error(&["panic in fmi2DoStep: toy panic at t = 0"]);
    // Still usable for Reset (and FreeInstance in Drop).
    fmu.restart();
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);

    let (c, sink) = try_instantiate("panic-new", fmi2CoSimulation, &toy_guid(), None, false);
    assert!(c.is_null());
    let logged = sink.0.lock().unwrap().clone();
    assert_eq!(logged.len(), 1);
    assert!(
        logged[0]
            .message
            .contains("panic in fmi2Instantiate: toy panic in new"),
        "{logged:?}"
    );
    assert_eq!(logged[0].name, "panic-new");
}

#[test]
fn instantiate_refusals() {
    let guid = toy_guid();
    let cases: [(&str, fmi2Type, &str, Option<&str>, &str); 5] = [
        (
            "toy1",
            fmi2CoSimulation,
            "{00000000-0000-0000-0000-000000000000}",
            None,
            "GUID",
        ),
        ("toy1", fmi2ModelExchange, &guid, None, "fmuType 0"),
        ("toy1", fmi2CoSimulation, &guid, Some("http://x"), "http://x"),
        (
            "toy1",
            fmi2CoSimulation,
            &guid,
            Some("file://server/share"),
            "remote host",
        ),
        (
            "fail-new",
            fmi2CoSimulation,
            &guid,
            None,
            "toy refuses to be created",
        ),
    ];
    for (name, ty, g, res, needle) in cases {
        let (c, sink) = try_instantiate(name, ty, g, res, false);
        assert!(c.is_null(), "{needle}");
        let logged = sink.0.lock().unwrap().clone();
        assert_eq!(logged.len(), 1, "{logged:?}");
        assert_eq!(logged[0].status, fmi2Error);
        assert_eq!(logged[0].category, "logStatusError");
        assert!(logged[0].message.starts_with("fmi2Instantiate"), "{logged:?}");
        assert!(logged[0].message.contains(needle), "{logged:?}");
    }
    // A NULL callbacks struct or GUID: NULL, no crash.
    let name = cs("x");
    let c = unsafe { fmi2_instantiate::<Toy>(name.as_ptr(), fmi2CoSimulation, null(), null(), null(), 0, 0) };
    assert!(c.is_null());
}

#[test]
fn resource_location_reaches_the_unit() {
    for (uri, expected) in [
        (Some("file:///tmp/a%20b/"), "/tmp/a b"),
        (Some("file:/tmp/x"), "/tmp/x"),
        (Some("file://localhost/tmp/x"), "/tmp/x"),
        (Some(""), ""),
        (None, ""),
    ] {
        let (c, sink) = try_instantiate("toy1", fmi2CoSimulation, &toy_guid(), uri, false);
        assert!(!c.is_null(), "{uri:?}");
        let fmu = Fmu { c, sink };
        fmu.init(0.0, None);
        let (s, strs) = fmu.get_strings(&[vr::RESOURCES]);
        assert_eq!(s, fmi2OK);
        assert_eq!(unsafe { CStr::from_ptr(strs[0]) }.to_str(), Ok(expected));
    }
}

#[test]
fn null_component() {
    let c = null_mut();
    let mut x = 0.0;
    let mut state: fmi2FMUstate = null_mut();
    unsafe {
        fmi2_free_instance::<Toy>(c);
        assert_eq!(fmi2_set_debug_logging::<Toy>(c, 1, 0, null()), fmi2Error);
        assert_eq!(fmi2_setup_experiment::<Toy>(c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!(fmi2_enter_initialization_mode::<Toy>(c), fmi2Error);
        assert_eq!(fmi2_exit_initialization_mode::<Toy>(c), fmi2Error);
        assert_eq!(fmi2_terminate::<Toy>(c), fmi2Error);
        assert_eq!(fmi2_reset::<Toy>(c), fmi2Error);
        assert_eq!(fmi2_get_real::<Toy>(c, &vr::X, 1, &mut x), fmi2Error);
        assert_eq!(fmi2_set_real::<Toy>(c, &vr::F, 1, &x), fmi2Error);
        assert_eq!(fmi2_do_step::<Toy>(c, 0.0, 0.1, 0), fmi2Error);
        assert_eq!(fmi2_get_fmu_state::<Toy>(c, &mut state), fmi2Error);
        assert_eq!(fmi2_cancel_step::<Toy>(c), fmi2Error);
        assert_eq!(
            fmi2_get_real_status::<Toy>(c, fmi2LastSuccessfulTime, &mut x),
            fmi2Error
        );
    }
    assert!(state.is_null());
}

#[test]
fn unsupported_functions() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    fmu.clear_log();
    let mut x = 0.0;
    let order = 1;
    let calls: [(&str, fmi2Status); 4] = unsafe {
        [
            (
                "fmi2GetDirectionalDerivative",
                fmi2_get_directional_derivative::<Toy>(fmu.c, &vr::X, 1, &vr::F, 1, &1.0, &mut x),
            ),
            (
                "fmi2SetRealInputDerivatives",
                fmi2_set_real_input_derivatives::<Toy>(fmu.c, &vr::F, 1, &order, &1.0),
            ),
            (
                "fmi2GetRealOutputDerivatives",
                fmi2_get_real_output_derivatives::<Toy>(fmu.c, &vr::X, 1, &order, &mut x),
            ),
            ("fmi2CancelStep", fmi2_cancel_step::<Toy>(fmu.c)),
        ]
    };
    for (name, status) in calls {
        assert_eq!(status, fmi2Error, "{name}");
        let logged = fmu.logged();
        assert!(logged
            .iter()
            .any(|l| l.message.starts_with(name) && l.message.contains("not supported")));
    }
    fmu.restart();
    let mut st = 0;
    let mut i = 0;
    let mut s: fmi2String = null();
    assert_eq!(
        unsafe { fmi2_get_status::<Toy>(fmu.c, fmi2DoStepStatus, &mut st) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2GetStatus"]);
    fmu.restart();
    assert_eq!(
        unsafe { fmi2_get_integer_status::<Toy>(fmu.c, fmi2DoStepStatus, &mut i) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2GetIntegerStatus"]);
    fmu.restart();
    assert_eq!(
        unsafe { fmi2_get_string_status::<Toy>(fmu.c, fmi2PendingStatus, &mut s) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2GetStringStatus"]);
    fmu.restart();
    assert_eq!(
        unsafe { fmi2_get_real_status::<Toy>(fmu.c, fmi2DoStepStatus, &mut x) },
        fmi2Error
    );
    fmu.expect_error(&["fmi2GetRealStatus"]);
}

#[test]
fn get_string_buffer_lives_until_the_next_call() {
    let fmu = Fmu::new();
    let label = cs("first label");
    let p = label.as_ptr();
    assert_eq!(
        unsafe { fmi2_set_string::<Toy>(fmu.c, &vr::LABEL, 1, &p) },
        fmi2OK
    );
    drop(label);
    fmu.init(0.0, None);
    let (s, a) = fmu.get_strings(&[vr::LABEL, vr::RESOURCES, vr::LABEL]);
    assert_eq!(s, fmi2OK);
    // Other calls in between do not disturb the buffer.
    assert_eq!(fmu.step(0.0, 0.1), fmi2OK);
    let read = |p: fmi2String| unsafe { CStr::from_ptr(p) }.to_str().unwrap().to_string();
    assert_eq!(
        [read(a[0]), read(a[1]), read(a[2])],
        ["first label", "", "first label"]
    );
    let (s, b) = fmu.get_strings(&[vr::LABEL]);
    assert_eq!(s, fmi2OK);
    assert_eq!(read(b[0]), "first label");
}

fn trajectory(fmu: &Fmu, from: u32, n: u32, h: f64) -> Vec<u64> {
    (from..from + n)
        .flat_map(|i| {
            assert_eq!(fmu.step(f64::from(i) * h, h), fmi2OK, "{:?}", fmu.messages());
            [fmu.get_real(vr::X).to_bits(), fmu.get_real(vr::V).to_bits()]
        })
        .collect()
}

#[test]
fn fmu_state_round_trip_is_bit_for_bit() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    assert_eq!(fmu.set_real(vr::F, 0.3), fmi2OK);
    let h = 0.01;
    trajectory(&fmu, 0, 10, h);
    let mut state: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2_get_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
    assert!(!state.is_null());
    let a = trajectory(&fmu, 10, 20, h);
    // Change a tunable parameter and an input after the snapshot: restoring undoes them too.
    assert_eq!(fmu.set_real(vr::K, 7.0), fmi2OK);
    assert_eq!(fmu.set_real(vr::F, -1.0), fmi2OK);
    assert_eq!(unsafe { fmi2_set_fmu_state::<Toy>(fmu.c, state) }, fmi2OK);
    assert_eq!(fmu.last_successful_time(), (fmi2OK, 9.0 * h + h));
    let b = trajectory(&fmu, 10, 20, h);
    assert_eq!(a, b);

    // Overwrite the existing state in place.
    let before = state;
    assert_eq!(unsafe { fmi2_get_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
    assert_eq!(state, before);
    let c = trajectory(&fmu, 30, 5, h);
    assert_eq!(unsafe { fmi2_set_fmu_state::<Toy>(fmu.c, state) }, fmi2OK);
    assert_eq!(c, trajectory(&fmu, 30, 5, h));

    // Restore out of the error state.
    assert_eq!(fmu.step(123.0, h), fmi2Error);
    assert_eq!(unsafe { fmi2_set_fmu_state::<Toy>(fmu.c, state) }, fmi2OK);
    assert_eq!(c, trajectory(&fmu, 30, 5, h));

    assert_eq!(unsafe { fmi2_free_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
    assert!(state.is_null());
    assert_eq!(unsafe { fmi2_free_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
    assert_eq!(unsafe { fmi2_free_fmu_state::<Toy>(fmu.c, null_mut()) }, fmi2OK);
}

#[test]
fn foreign_fmu_states_are_refused() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    fmu.clear_log();
    // A state of another FMU type.
    let sink = Sink::default();
    let cb = callbacks(&sink);
    let (name, guid) = (
        cs("counter"),
        cs(&crate::description::guid(&Counter::model_info())),
    );
    let other = unsafe {
        fmi2_instantiate::<Counter>(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), null(), &cb, 0, 0)
    };
    assert!(!other.is_null());
    let mut foreign: fmi2FMUstate = null_mut();
    assert_eq!(
        unsafe { fmi2_get_fmu_state::<Counter>(other, &mut foreign) },
        fmi2OK
    );
    assert_eq!(unsafe { fmi2_set_fmu_state::<Toy>(fmu.c, foreign) }, fmi2Error);
    fmu.expect_error(&["fmi2SetFMUstate", "another FMU"]);
    fmu.restart();
    // Garbage memory.
    let mut garbage = Box::new([0u64; 16]);
    let gp = garbage.as_mut_ptr().cast::<c_void>();
    assert_eq!(unsafe { fmi2_set_fmu_state::<Toy>(fmu.c, gp) }, fmi2Error);
    fmu.expect_error(&["fmi2SetFMUstate", "not an FMU state"]);
    fmu.restart();
    assert_eq!(unsafe { fmi2_set_fmu_state::<Toy>(fmu.c, null_mut()) }, fmi2Error);
    fmu.expect_error(&["fmi2SetFMUstate", "NULL"]);
    unsafe {
        assert_eq!(fmi2_free_fmu_state::<Counter>(other, &mut foreign), fmi2OK);
        fmi2_free_instance::<Counter>(other);
    }
}

fn serialize_state(fmu: &Fmu, state: fmi2FMUstate, extra: usize) -> Vec<u8> {
    let mut size = 0usize;
    assert_eq!(
        unsafe { fmi2_serialized_fmu_state_size::<Toy>(fmu.c, state, &mut size) },
        fmi2OK
    );
    assert!(size > 0);
    let mut buf = vec![0xAAu8; size + extra];
    let s = unsafe { fmi2_serialize_fmu_state::<Toy>(fmu.c, state, buf.as_mut_ptr().cast(), buf.len()) };
    assert_eq!(s, fmi2OK);
    assert!(buf[size..].iter().all(|&b| b == 0));
    buf
}

fn deserialize_state(fmu: &Fmu, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut state: fmi2FMUstate = null_mut();
    let s =
        unsafe { fmi2_de_serialize_fmu_state::<Toy>(fmu.c, bytes.as_ptr().cast(), bytes.len(), &mut state) };
    (s, state)
}

#[test]
fn serialization_round_trip_is_bit_for_bit() {
    let fmu = Fmu::new();
    fmu.init(0.0, Some(10.0));
    let h = 0.02;
    trajectory(&fmu, 0, 7, h);
    let mut state: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2_get_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
    let a = trajectory(&fmu, 7, 15, h);
    let bytes = serialize_state(&fmu, state, 16);
    assert_eq!(unsafe { fmi2_free_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);

    // Into a brand-new instance.
    let fresh = Fmu::new();
    let (s, restored) = deserialize_state(&fresh, &bytes);
    assert_eq!(s, fmi2OK, "{:?}", fresh.messages());
    assert_eq!(unsafe { fmi2_set_fmu_state::<Toy>(fresh.c, restored) }, fmi2OK);
    assert_eq!(fresh.last_successful_time(), (fmi2OK, 6.0 * h + h));
    assert_eq!(a, trajectory(&fresh, 7, 15, h));
    // The stop time travelled with the state.
    assert_eq!(fresh.step(22.0 * h, 10.0), fmi2Error);
    let mut restored = restored;
    assert_eq!(
        unsafe { fmi2_free_fmu_state::<Toy>(fresh.c, &mut restored) },
        fmi2OK
    );

    // A buffer too small.
    let mut state: fmi2FMUstate = null_mut();
    fmu.restart();
    assert_eq!(unsafe { fmi2_get_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
    let mut small = [0u8; 4];
    let s = unsafe { fmi2_serialize_fmu_state::<Toy>(fmu.c, state, small.as_mut_ptr().cast(), small.len()) };
    assert_eq!(s, fmi2Error);
    fmu.expect_error(&["fmi2SerializeFMUstate", "smaller"]);
    assert_eq!(unsafe { fmi2_free_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
}

#[test]
fn garbage_deserialization_is_an_error() {
    let fmu = Fmu::new();
    fmu.init(0.0, None);
    let mut state: fmi2FMUstate = null_mut();
    assert_eq!(unsafe { fmi2_get_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
    let good = serialize_state(&fmu, state, 0);
    assert_eq!(unsafe { fmi2_free_fmu_state::<Toy>(fmu.c, &mut state) }, fmi2OK);
    fmu.clear_log();

    let mut cases: Vec<(&str, Vec<u8>)> = vec![
        ("empty", vec![]),
        ("zeros", vec![0; 64]),
        ("ones", vec![0xFF; 300]),
        ("truncated", good[..good.len() - 3].to_vec()),
        ("trailing", [good.clone(), vec![1, 2, 3]].concat()),
    ];
    let mut bad_magic = good.clone();
    bad_magic[0] ^= 0x55;
    cases.push(("magic", bad_magic));
    // A valid serialization of another FMU's state.
    let mut other_guid = good.clone();
    let g = toy_guid();
    let pos = other_guid
        .windows(g.len())
        .position(|w| w == g.as_bytes())
        .unwrap();
    other_guid[pos + 1] = if other_guid[pos + 1] == b'0' { b'1' } else { b'0' };
    cases.push(("guid", other_guid));
    // Pseudo-random bytes (xorshift).
    let mut seed = 0x9E37_79B9_7F4A_7C15u64;
    for _ in 0..20 {
        let len = (seed % 200) as usize;
        let bytes: Vec<u8> = (0..len)
            .map(|_| {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                seed as u8
            })
            .collect();
        cases.push(("random", bytes));
    }
    for (what, bytes) in cases {
        let (s, st) = deserialize_state(&fmu, &bytes);
        assert_eq!(s, fmi2Error, "{what}");
        assert!(st.is_null(), "{what}");
        fmu.expect_error(&["fmi2DeSerializeFMUstate"]);
        fmu.restart();
    }
    assert_eq!(
        unsafe { fmi2_de_serialize_fmu_state::<Toy>(fmu.c, null(), 10, &mut state) },
        fmi2Error
    );
}

#[test]
fn instances_are_independent_across_threads() {
    let run = |f: f64| {
        let fmu = Fmu::new();
        fmu.init(0.0, None);
        assert_eq!(fmu.set_real(vr::F, f), fmi2OK);
        trajectory(&fmu, 0, 200, 0.005)
    };
    let alone = run(0.7);
    let threads: Vec<_> = [0.7, -2.0, 0.7, 5.0]
        .into_iter()
        .map(|f| std::thread::spawn(move || run(f)))
        .collect();
    let results: Vec<_> = threads.into_iter().map(|t| t.join().unwrap()).collect();
    assert_eq!(results[0], alone);
    assert_eq!(results[2], alone);
    assert_ne!(results[1], alone);

    // An instance created on one thread and used on another.
    let fmu = Fmu::new();
    let moved = std::thread::spawn(move || {
        fmu.init(0.0, None);
        fmu.set_real(vr::F, 0.7);
        let t = trajectory(&fmu, 0, 200, 0.005);
        drop(fmu);
        t
    });
    assert_eq!(moved.join().unwrap(), alone);
}

#[test]
fn invalid_model_is_refused_at_instantiation() {
    #[derive(Clone, Debug, Serialize, Deserialize)]
    struct Broken;
    impl Unit for Broken {
        fn model_info() -> ModelInfo {
            let mut info = Counter::model_info();
            info.variables.push(info.variables[0].clone());
            info
        }
        fn new(_env: &Environment, _log: &dyn Log) -> UnitResult<Self> {
            Ok(Self)
        }
        fn initialize(&mut self, _env: &Environment, _log: &dyn Log) -> UnitResult<()> {
            Ok(())
        }
        fn do_step(&mut self, _t: f64, _h: f64, _log: &dyn Log) -> UnitResult<()> {
            Ok(())
        }
        fn get_real(&self, r: u32) -> UnitResult<f64> {
            Err(no_variable("Real", r))
        }
        fn set_real(&mut self, r: u32, _value: f64) -> UnitResult<()> {
            Err(no_variable("Real", r))
        }
    }
    let sink = Sink::default();
    let cb = callbacks(&sink);
    let name = cs("b");
    let guid = cs("{x}");
    let c = unsafe {
        fmi2_instantiate::<Broken>(name.as_ptr(), fmi2CoSimulation, guid.as_ptr(), null(), &cb, 0, 0)
    };
    assert!(c.is_null());
    let logged = sink.0.lock().unwrap().clone();
    assert_eq!(logged.len(), 1);
    assert!(
        logged[0].message.contains("invalid model description"),
        "{logged:?}"
    );
    assert!(logged[0].message.contains("used twice"), "{logged:?}");
}
