//! Robustness of every packaged unit, driven through its C ABI as a foreign importer would drive it:
//! a misuse battery (NULL instances, forbidden states, unknown references, non-finite and absurd
//! values, bad steps, invalid parameters, missing or corrupt resources), concurrent instances on
//! threads, and memory (valgrind in a child process, and resident-set growth over many cycles).
//!
//! The units are every `modelDescription/<id>.xml`, packaged with `railcosim::package` and unpacked,
//! so a new unit is covered without touching this file. See `docs/robustness.md`.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Mutex, OnceLock};
use std::time::Instant;

use railcosim::fmi2::archive::{unpack, ArchiveLimits};
use railcosim::fmi2::binding::{
    fmi2CallbackFunctions, fmi2CallbackLogger, fmi2Component, fmi2FMUstate, fmi2Status, FMI2_CO_SIMULATION,
};
use railcosim::fmi2::{file_uri, Binding, Causality, ModelDescription, Variability, VariableKind};
use railcosim::package::{package_units, PackageOptions};

const OK: fmi2Status = 0;
const ERROR: fmi2Status = 3;
const FATAL: fmi2Status = 4;

// ---------------------------------------------------------------------------------------------
// The units

/// One packaged and unpacked unit.
struct UnitFiles {
    id: String,
    root: PathBuf,
    md: ModelDescription,
}

impl UnitFiles {
    fn from_root(id: &str, root: &Path) -> UnitFiles {
        let md = ModelDescription::from_file(root.join("modelDescription.xml")).unwrap();
        UnitFiles {
            id: id.to_string(),
            root: root.to_path_buf(),
            md,
        }
    }

    fn library(&self) -> PathBuf {
        self.root
            .join("binaries")
            .join(railcosim::fmi2::PLATFORM)
            .join(format!(
                "{}{}",
                self.md.co_simulation.model_identifier,
                std::env::consts::DLL_SUFFIX
            ))
    }

    fn resources(&self) -> PathBuf {
        self.root.join("resources")
    }

    fn step(&self) -> f64 {
        self.md
            .default_experiment
            .as_ref()
            .and_then(|d| d.step_size)
            .unwrap_or(1e-3)
    }

    fn start(&self) -> f64 {
        self.md
            .default_experiment
            .as_ref()
            .and_then(|d| d.start_time)
            .unwrap_or(0.0)
    }

    fn vars(&self, causality: Causality, base: &str) -> Vec<&railcosim::fmi2::ScalarVariable> {
        self.md
            .model_variables
            .iter()
            .filter(|v| v.causality == causality && kind_name(&v.kind) == base)
            .collect()
    }

    fn real_outputs(&self) -> Vec<u32> {
        self.vars(Causality::Output, "Real")
            .iter()
            .map(|v| v.value_reference)
            .collect()
    }
}

fn kind_name(k: &VariableKind) -> &'static str {
    match k {
        VariableKind::Real(_) => "Real",
        VariableKind::Integer(_) | VariableKind::Enumeration(_) => "Integer",
        VariableKind::Boolean(_) => "Boolean",
        VariableKind::String(_) => "String",
    }
}

/// Every unit of the workspace, packaged (built if needed) and unpacked once per test binary.
fn units() -> &'static [UnitFiles] {
    static CELL: OnceLock<Vec<UnitFiles>> = OnceLock::new();
    CELL.get_or_init(|| {
        let base = Path::new(env!("CARGO_TARGET_TMPDIR")).join("robustness-abi");
        let _ = std::fs::remove_dir_all(&base);
        let options = PackageOptions {
            out: base.join("fmu"),
            ..PackageOptions::default()
        };
        let fmus = package_units(&options).unwrap();
        assert!(
            fmus.len() >= 2,
            "expected at least the windshield and the bridge, got {fmus:?}"
        );
        fmus.iter()
            .map(|fmu| {
                let id = fmu.file_stem().unwrap().to_string_lossy().into_owned();
                let root = base.join("unpacked").join(&id);
                unpack(fmu, &root, &ArchiveLimits::default()).unwrap();
                UnitFiles::from_root(&id, &root)
            })
            .collect()
    })
}

// ---------------------------------------------------------------------------------------------
// A C-ABI instance with a private message sink

/// What the unit logged to one instance, plus any breach of the logging rules.
#[derive(Default)]
struct Sink {
    messages: Mutex<Vec<(fmi2Status, String)>>,
    violations: Mutex<Vec<String>>,
}

unsafe extern "C" fn sink_logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    // No panics here: this is called from C.
    if env.is_null() {
        return;
    }
    let sink = &*env.cast::<Sink>();
    let text = |p: *const c_char| {
        if p.is_null() {
            None
        } else {
            Some(CStr::from_ptr(p).to_string_lossy().into_owned())
        }
    };
    let mut bad = Vec::new();
    if text(format).as_deref() != Some("%s") {
        bad.push(format!("format is {:?}, not \"%s\"", text(format)));
    }
    if category.is_null() {
        bad.push("NULL category".to_string());
    }
    let message = text(message).unwrap_or_default();
    if let Ok(mut v) = sink.violations.lock() {
        v.extend(bad.into_iter().map(|b| format!("{b} (message {message:?})")));
    }
    if let Ok(mut m) = sink.messages.lock() {
        m.push((status, message));
    }
}

type Fixed =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);

/// Test-only: a non-variadic function called through the variadic logger type (same registers for
/// these pointer/int arguments on x86_64 SysV and aarch64 Linux).
fn callbacks(sink: &Sink) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(unsafe { std::mem::transmute::<Fixed, fmi2CallbackLogger>(sink_logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: (sink as *const Sink).cast_mut().cast(),
    }
}

/// An instance (or a failed instantiation) of one unit.
struct Inst<'a> {
    b: &'a Binding,
    c: fmi2Component,
    sink: Box<Sink>,
}

// SAFETY: FMI instances may move between threads; one thread uses an instance at a time.
unsafe impl Send for Inst<'_> {}

impl<'a> Inst<'a> {
    fn new(b: &'a Binding, guid: &str, resources: Option<&Path>) -> Inst<'a> {
        Self::raw(b, guid, resources.map(file_uri).as_deref(), FMI2_CO_SIMULATION)
    }

    fn raw(b: &'a Binding, guid: &str, uri: Option<&str>, fmu_type: c_int) -> Inst<'a> {
        let sink = Box::<Sink>::default();
        let cb = callbacks(&sink);
        let name = CString::new("robust").unwrap();
        let guid = CString::new(guid).unwrap();
        let uri = uri.map(|u| CString::new(u).unwrap());
        let c = unsafe {
            (b.instantiate)(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
                &cb,
                0,
                0,
            )
        };
        Inst { b, c, sink }
    }

    /// Messages logged since the last call, drained.
    fn drain(&self) -> Vec<(fmi2Status, String)> {
        std::mem::take(&mut *self.sink.messages.lock().unwrap())
    }

    fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            (self.b.setup_experiment)(
                self.c,
                0,
                0.0,
                start,
                i32::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        }
    }

    fn enter(&self) -> fmi2Status {
        unsafe { (self.b.enter_initialization_mode)(self.c) }
    }

    fn exit(&self) -> fmi2Status {
        unsafe { (self.b.exit_initialization_mode)(self.c) }
    }

    fn terminate(&self) -> fmi2Status {
        unsafe { (self.b.terminate)(self.c) }
    }

    fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.b.do_step)(self.c, t, h, 0) }
    }

    fn set_real(&self, vr: &[u32], v: &[f64]) -> fmi2Status {
        unsafe { (self.b.set_real)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    fn set_integer(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { (self.b.set_integer)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    fn set_boolean(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        unsafe { (self.b.set_boolean)(self.c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    fn set_string(&self, vr: u32, v: &[u8]) -> fmi2Status {
        let s = CString::new(v).unwrap();
        let p = s.as_ptr();
        unsafe { (self.b.set_string)(self.c, &vr, 1, &p) }
    }

    fn get_real(&self, vr: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; vr.len()];
        let s = unsafe { (self.b.get_real)(self.c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    fn get_state(&self) -> (fmi2Status, fmi2FMUstate) {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let r = unsafe { (self.b.get_fmu_state)(self.c, &mut s) };
        (r, s)
    }

    fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { (self.b.set_fmu_state)(self.c, s) }
    }

    fn free_state(&self, mut s: fmi2FMUstate) -> fmi2Status {
        unsafe { (self.b.free_fmu_state)(self.c, &mut s) }
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        // fmi2FreeInstance(NULL) is a no-op, so a failed instantiation is freed too.
        unsafe { (self.b.free_instance)(self.c) };
    }
}

/// Instantiate, set up at the default start time (and `stop`), initialise.
fn started<'a>(u: &UnitFiles, b: &'a Binding, stop: Option<f64>) -> Inst<'a> {
    let i = Inst::new(b, &u.md.guid, Some(&u.resources()));
    assert!(!i.c.is_null(), "{}: instantiate failed: {:?}", u.id, i.drain());
    assert_eq!(i.setup(u.start(), stop), OK, "{}: {:?}", u.id, i.drain());
    assert_eq!(i.enter(), OK, "{}: {:?}", u.id, i.drain());
    assert_eq!(i.exit(), OK, "{}: {:?}", u.id, i.drain());
    i
}

// ---------------------------------------------------------------------------------------------
// The misuse battery

/// Counts cases and collects failures (instead of stopping at the first).
struct Battery {
    unit: String,
    cases: usize,
    failures: Vec<String>,
}

impl Battery {
    fn valid(&mut self, what: &str, status: fmi2Status) -> bool {
        self.cases += 1;
        if (0..=5).contains(&status) {
            true
        } else {
            self.failures
                .push(format!("{what}: status {status} is no fmi2Status"));
            false
        }
    }

    /// The call must fail with fmi2Error/fmi2Fatal (and, if the instance exists, log an error).
    fn error(&mut self, what: &str, status: fmi2Status, inst: Option<&Inst>) {
        if !self.valid(what, status) {
            return;
        }
        if status != ERROR && status != FATAL {
            self.failures
                .push(format!("{what}: expected fmi2Error, got {status}"));
        }
        if let Some(i) = inst {
            let logged = i.drain();
            if !logged.iter().any(|(s, m)| *s >= ERROR && !m.is_empty()) {
                self.failures
                    .push(format!("{what}: error without a logged reason ({logged:?})"));
            }
        }
    }

    /// Any status is fine; an error must be logged.
    fn any(&mut self, what: &str, status: fmi2Status, inst: &Inst) {
        if !self.valid(what, status) {
            return;
        }
        let logged = inst.drain();
        if status >= ERROR && !logged.iter().any(|(s, m)| *s >= ERROR && !m.is_empty()) {
            self.failures
                .push(format!("{what}: error status {status} without a logged reason"));
        }
    }

    /// Steps once; the step may fail, but if it succeeds every Real output must be finite.
    fn step_finite(&mut self, what: &str, inst: &Inst, u: &UnitFiles, t: f64) {
        let s = inst.step(t, u.step());
        self.any(&format!("{what}: fmi2DoStep"), s, inst);
        if s == OK {
            let outs = u.real_outputs();
            let (g, v) = inst.get_real(&outs);
            self.any(&format!("{what}: fmi2GetReal outputs"), g, inst);
            if g == OK {
                if let Some((r, x)) = outs.iter().zip(&v).find(|(_, x)| !x.is_finite()) {
                    self.failures.push(format!(
                        "{what}: the step succeeded but output vr {r} is {x} (silent non-finite output)"
                    ));
                }
            }
        }
    }
}

/// The snapshots the battery restores before each case (one per phase of the state machine).
struct Phases {
    instantiated: fmi2FMUstate,
    init_mode: fmi2FMUstate,
    stepping: fmi2FMUstate,
    terminated: fmi2FMUstate,
}

fn null_instance_cases(b: &Binding, bat: &mut Battery) {
    let n = std::ptr::null_mut();
    let vr = [0u32];
    let mut r = [0.0f64];
    let mut i = [0i32];
    let mut s: [*const c_char; 1] = [std::ptr::null()];
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    let mut buf = [0 as c_char; 16];
    let mut status: fmi2Status = 0;
    unsafe {
        bat.error(
            "NULL: fmi2SetDebugLogging",
            (b.set_debug_logging)(n, 1, 0, std::ptr::null()),
            None,
        );
        bat.error(
            "NULL: fmi2SetupExperiment",
            (b.setup_experiment)(n, 0, 0.0, 0.0, 0, 0.0),
            None,
        );
        bat.error(
            "NULL: fmi2EnterInitializationMode",
            (b.enter_initialization_mode)(n),
            None,
        );
        bat.error(
            "NULL: fmi2ExitInitializationMode",
            (b.exit_initialization_mode)(n),
            None,
        );
        bat.error("NULL: fmi2Terminate", (b.terminate)(n), None);
        bat.error("NULL: fmi2Reset", (b.reset)(n), None);
        bat.error(
            "NULL: fmi2GetReal",
            (b.get_real)(n, vr.as_ptr(), 1, r.as_mut_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2GetInteger",
            (b.get_integer)(n, vr.as_ptr(), 1, i.as_mut_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2GetBoolean",
            (b.get_boolean)(n, vr.as_ptr(), 1, i.as_mut_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2GetString",
            (b.get_string)(n, vr.as_ptr(), 1, s.as_mut_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2SetReal",
            (b.set_real)(n, vr.as_ptr(), 1, r.as_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2SetInteger",
            (b.set_integer)(n, vr.as_ptr(), 1, i.as_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2SetBoolean",
            (b.set_boolean)(n, vr.as_ptr(), 1, i.as_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2SetString",
            (b.set_string)(n, vr.as_ptr(), 1, s.as_ptr()),
            None,
        );
        bat.error("NULL: fmi2GetFMUstate", (b.get_fmu_state)(n, &mut st), None);
        bat.error("NULL: fmi2SetFMUstate", (b.set_fmu_state)(n, st), None);
        bat.error("NULL: fmi2FreeFMUstate", (b.free_fmu_state)(n, &mut st), None);
        bat.error(
            "NULL: fmi2SerializedFMUstateSize",
            (b.serialized_fmu_state_size)(n, st, &mut size),
            None,
        );
        bat.error(
            "NULL: fmi2SerializeFMUstate",
            (b.serialize_fmu_state)(n, st, buf.as_mut_ptr(), 16),
            None,
        );
        bat.error(
            "NULL: fmi2DeSerializeFMUstate",
            (b.deserialize_fmu_state)(n, buf.as_ptr(), 16, &mut st),
            None,
        );
        bat.error(
            "NULL: fmi2GetDirectionalDerivative",
            (b.get_directional_derivative)(n, vr.as_ptr(), 1, vr.as_ptr(), 1, r.as_ptr(), r.as_mut_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2SetRealInputDerivatives",
            (b.set_real_input_derivatives)(n, vr.as_ptr(), 1, i.as_ptr(), r.as_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2GetRealOutputDerivatives",
            (b.get_real_output_derivatives)(n, vr.as_ptr(), 1, i.as_ptr(), r.as_mut_ptr()),
            None,
        );
        bat.error("NULL: fmi2DoStep", (b.do_step)(n, 0.0, 1e-3, 0), None);
        bat.error("NULL: fmi2CancelStep", (b.cancel_step)(n), None);
        bat.error("NULL: fmi2GetStatus", (b.get_status)(n, 0, &mut status), None);
        bat.error(
            "NULL: fmi2GetRealStatus",
            (b.get_real_status)(n, 2, r.as_mut_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2GetIntegerStatus",
            (b.get_integer_status)(n, 0, i.as_mut_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2GetBooleanStatus",
            (b.get_boolean_status)(n, 3, i.as_mut_ptr()),
            None,
        );
        bat.error(
            "NULL: fmi2GetStringStatus",
            (b.get_string_status)(n, 0, s.as_mut_ptr()),
            None,
        );
        (b.free_instance)(n);
        bat.cases += 1; // fmi2FreeInstance(NULL) returned
                        // A pointer that is not an instance of this FMU (a stack word) is refused, not dereferenced
                        // beyond its tag.
        let mut word = [0u64; 64];
        let fake: fmi2Component = word.as_mut_ptr().cast();
        bat.error(
            "foreign pointer: fmi2DoStep",
            (b.do_step)(fake, 0.0, 1e-3, 0),
            None,
        );
        bat.error("foreign pointer: fmi2Terminate", (b.terminate)(fake), None);
        (b.free_instance)(fake);
        bat.cases += 1;
        let ver = CStr::from_ptr((b.get_version)()).to_string_lossy().into_owned();
        bat.cases += 1;
        if ver != "2.0" {
            bat.failures.push(format!("fmi2GetVersion = {ver:?}"));
        }
        let _ = CStr::from_ptr((b.get_types_platform)());
        bat.cases += 1;
    }
}

fn instantiate_cases(u: &UnitFiles, b: &Binding, bat: &mut Battery) {
    let res = file_uri(&u.resources());
    for (what, guid, fmu_type) in [
        (
            "fmi2Instantiate with a wrong GUID",
            "{00000000-0000-0000-0000-000000000000}",
            FMI2_CO_SIMULATION,
        ),
        ("fmi2Instantiate as Model Exchange", u.md.guid.as_str(), 0),
        ("fmi2Instantiate with fmuType 7", u.md.guid.as_str(), 7),
    ] {
        let i = Inst::raw(b, guid, Some(&res), fmu_type);
        bat.cases += 1;
        if !i.c.is_null() {
            bat.failures.push(format!("{what}: an instance was returned"));
        } else if !i.drain().iter().any(|(s, _)| *s >= ERROR) {
            bat.failures.push(format!("{what}: NULL without a logged reason"));
        }
    }
    // NULL callbacks and NULL GUID.
    unsafe {
        let name = CString::new("x").unwrap();
        let guid = CString::new(u.md.guid.as_str()).unwrap();
        let c = (b.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        bat.cases += 1;
        if !c.is_null() {
            bat.failures
                .push("fmi2Instantiate with NULL callbacks returned an instance".into());
            (b.free_instance)(c);
        }
        let sink = Box::<Sink>::default();
        let cb = callbacks(&sink);
        let c = (b.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            std::ptr::null(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        bat.cases += 1;
        if !c.is_null() {
            bat.failures
                .push("fmi2Instantiate with a NULL GUID returned an instance".into());
            (b.free_instance)(c);
        }
        // NULL instance name is tolerated or refused, never a crash.
        let c = (b.instantiate)(
            std::ptr::null(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            &cb,
            0,
            0,
        );
        bat.cases += 1;
        (b.free_instance)(c);
        // A resource location that is no URI.
        let bad = CString::new("not a uri \u{1}").unwrap();
        let c = (b.instantiate)(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            bad.as_ptr(),
            &cb,
            0,
            0,
        );
        bat.cases += 1;
        (b.free_instance)(c);
    }
}

/// Calls the standard forbids in each phase (§4.2.4), each answered with fmi2Error and a reason.
fn state_cases(u: &UnitFiles, i: &Inst, p: &Phases, bat: &mut Battery) {
    let t0 = u.start();
    let h = u.step();
    let input = u
        .vars(Causality::Input, "Real")
        .first()
        .map(|v| v.value_reference);
    let output = u
        .vars(Causality::Output, "Real")
        .first()
        .map(|v| v.value_reference);
    let restore = |s: fmi2FMUstate| {
        assert_eq!(
            i.set_state(s),
            OK,
            "{}: restoring a snapshot failed: {:?}",
            u.id,
            i.drain()
        );
        i.drain();
    };
    restore(p.instantiated);
    bat.error("instantiated: fmi2DoStep", i.step(t0, h), Some(i));
    restore(p.instantiated);
    bat.error("instantiated: fmi2Terminate", i.terminate(), Some(i));
    restore(p.instantiated);
    bat.error("instantiated: fmi2ExitInitializationMode", i.exit(), Some(i));
    if let Some(o) = output {
        restore(p.instantiated);
        bat.error(
            "instantiated: fmi2GetReal of an output",
            i.get_real(&[o]).0,
            Some(i),
        );
    }
    restore(p.instantiated);
    bat.error(
        "instantiated: fmi2SetupExperiment with NaN start",
        i.setup(f64::NAN, None),
        Some(i),
    );
    restore(p.instantiated);
    bat.error(
        "instantiated: fmi2SetupExperiment with stop < start",
        i.setup(1.0, Some(0.5)),
        Some(i),
    );

    restore(p.init_mode);
    bat.error(
        "initialization mode: fmi2SetupExperiment",
        i.setup(t0, None),
        Some(i),
    );
    restore(p.init_mode);
    bat.error(
        "initialization mode: fmi2EnterInitializationMode",
        i.enter(),
        Some(i),
    );
    restore(p.init_mode);
    bat.error("initialization mode: fmi2DoStep", i.step(t0, h), Some(i));
    restore(p.init_mode);
    bat.error("initialization mode: fmi2Terminate", i.terminate(), Some(i));

    restore(p.stepping);
    bat.error("step complete: fmi2SetupExperiment", i.setup(t0, None), Some(i));
    restore(p.stepping);
    bat.error("step complete: fmi2EnterInitializationMode", i.enter(), Some(i));
    restore(p.stepping);
    bat.error("step complete: fmi2ExitInitializationMode", i.exit(), Some(i));
    // Every fixed parameter of every type, and the first output of every type, set after initialisation.
    for v in u.md.model_variables.iter().filter(|v| {
        (v.causality == Causality::Parameter && v.variability == Variability::Fixed)
            || v.causality == Causality::CalculatedParameter
    }) {
        restore(p.stepping);
        let what = format!("step complete: set fixed parameter '{}'", v.name);
        bat.error(&what, set_start(i, v), Some(i));
    }
    for base in ["Real", "Integer", "Boolean", "String"] {
        if let Some(v) = u.vars(Causality::Output, base).first() {
            restore(p.stepping);
            bat.error(
                &format!("step complete: set {base} output '{}'", v.name),
                set_start(i, v),
                Some(i),
            );
        }
    }

    restore(p.terminated);
    bat.error("terminated: fmi2Terminate again", i.terminate(), Some(i));
    restore(p.terminated);
    bat.error("terminated: fmi2DoStep", i.step(t0, h), Some(i));
    restore(p.terminated);
    bat.error("terminated: fmi2ExitInitializationMode", i.exit(), Some(i));
    if let Some(r) = input {
        restore(p.terminated);
        bat.error(
            "terminated: fmi2SetReal of an input",
            i.set_real(&[r], &[0.0]),
            Some(i),
        );
    }

    // The error state: only free, reset, state restore (and getters) are accepted.
    let into_error = || {
        restore(p.stepping);
        assert_eq!(i.step(t0, -1.0), ERROR);
        i.drain();
    };
    into_error();
    bat.error("error: fmi2DoStep", i.step(t0, h), Some(i));
    into_error();
    bat.error("error: fmi2Terminate", i.terminate(), Some(i));
    into_error();
    let (s, st) = i.get_state();
    bat.error("error: fmi2GetFMUstate", s, Some(i));
    if !st.is_null() {
        bat.failures
            .push("error: fmi2GetFMUstate returned a state".into());
    }
    if let Some(r) = input {
        into_error();
        bat.error(
            "error: fmi2SetReal of an input",
            i.set_real(&[r], &[0.0]),
            Some(i),
        );
    }
    into_error();
    bat.error("error: fmi2EnterInitializationMode", i.enter(), Some(i));
    into_error();
    let s = unsafe { (i.b.reset)(i.c) };
    bat.cases += 1;
    if s != OK {
        bat.failures
            .push(format!("error: fmi2Reset answered {s}, expected fmi2OK"));
    }
    i.drain();

    // Unsupported functions answer fmi2Error with a reason.
    let vr = [0u32];
    let order = [1i32];
    let mut r = [0.0f64];
    unsafe {
        restore(p.stepping);
        bat.error(
            "fmi2GetDirectionalDerivative",
            (i.b.get_directional_derivative)(i.c, vr.as_ptr(), 1, vr.as_ptr(), 1, r.as_ptr(), r.as_mut_ptr()),
            Some(i),
        );
        restore(p.stepping);
        bat.error("fmi2CancelStep", (i.b.cancel_step)(i.c), Some(i));
        restore(p.stepping);
        bat.error(
            "fmi2GetRealOutputDerivatives",
            (i.b.get_real_output_derivatives)(i.c, vr.as_ptr(), 1, order.as_ptr(), r.as_mut_ptr()),
            Some(i),
        );
        restore(p.stepping);
        let mut st: fmi2Status = 0;
        bat.error(
            "fmi2GetStatus(fmi2DoStepStatus)",
            (i.b.get_status)(i.c, 0, &mut st),
            Some(i),
        );
        restore(p.stepping);
        bat.error(
            "fmi2GetRealStatus(kind 99)",
            (i.b.get_real_status)(i.c, 99, r.as_mut_ptr()),
            Some(i),
        );
        // FMU-state misuse.
        restore(p.stepping);
        bat.error(
            "fmi2GetFMUstate(NULL)",
            (i.b.get_fmu_state)(i.c, std::ptr::null_mut()),
            Some(i),
        );
        restore(p.stepping);
        bat.error(
            "fmi2SetFMUstate(NULL)",
            (i.b.set_fmu_state)(i.c, std::ptr::null_mut()),
            Some(i),
        );
        restore(p.stepping);
        let mut word = [0u64; 64];
        bat.error(
            "fmi2SetFMUstate(foreign pointer)",
            (i.b.set_fmu_state)(i.c, word.as_mut_ptr().cast()),
            Some(i),
        );
        restore(p.stepping);
        let garbage: Vec<c_char> = (0..256).map(|k| (k * 37 % 251) as c_char).collect();
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        bat.error(
            "fmi2DeSerializeFMUstate(garbage)",
            (i.b.deserialize_fmu_state)(i.c, garbage.as_ptr(), garbage.len(), &mut st),
            Some(i),
        );
        restore(p.stepping);
        bat.error(
            "fmi2DeSerializeFMUstate(0 bytes)",
            (i.b.deserialize_fmu_state)(i.c, garbage.as_ptr(), 0, &mut st),
            Some(i),
        );
        restore(p.stepping);
        let mut small = [0 as c_char; 4];
        bat.error(
            "fmi2SerializeFMUstate into a 4-byte buffer",
            (i.b.serialize_fmu_state)(i.c, p.stepping, small.as_mut_ptr(), small.len()),
            Some(i),
        );
        // A serialised state truncated by one byte.
        restore(p.stepping);
        let mut size = 0usize;
        if (i.b.serialized_fmu_state_size)(i.c, p.stepping, &mut size) == OK && size > 1 {
            let mut bytes = vec![0 as c_char; size];
            if (i.b.serialize_fmu_state)(i.c, p.stepping, bytes.as_mut_ptr(), size) == OK {
                let mut st: fmi2FMUstate = std::ptr::null_mut();
                let s = (i.b.deserialize_fmu_state)(i.c, bytes.as_ptr(), size - 1, &mut st);
                bat.error("fmi2DeSerializeFMUstate(truncated by one byte)", s, Some(i));
                if !st.is_null() {
                    i.free_state(st);
                }
            }
        }
        // Debug logging for an unknown category is a warning, not a failure.
        restore(p.stepping);
        let cat = CString::new("no-such-category").unwrap();
        let cats = [cat.as_ptr()];
        let s = (i.b.set_debug_logging)(i.c, 1, 1, cats.as_ptr());
        bat.any("fmi2SetDebugLogging(unknown category)", s, i);
        let cats = [std::ptr::null::<c_char>()];
        restore(p.stepping);
        bat.error(
            "fmi2SetDebugLogging(NULL category)",
            (i.b.set_debug_logging)(i.c, 1, 1, cats.as_ptr()),
            Some(i),
        );
    }
}

/// Sets `v` to its start value (or a zero) with the setter of its type.
fn set_start(i: &Inst, v: &railcosim::fmi2::ScalarVariable) -> fmi2Status {
    let vr = [v.value_reference];
    match &v.kind {
        VariableKind::Real(r) => i.set_real(&vr, &[r.start.unwrap_or(0.0)]),
        VariableKind::Integer(x) => i.set_integer(&vr, &[x.start.unwrap_or(0)]),
        VariableKind::Enumeration(x) => i.set_integer(&vr, &[x.start.unwrap_or(1)]),
        VariableKind::Boolean(x) => i.set_boolean(&vr, &[i32::from(x.start.unwrap_or(false))]),
        VariableKind::String(x) => {
            i.set_string(v.value_reference, x.start.clone().unwrap_or_default().as_bytes())
        }
    }
}

/// Unknown value references of every type, type confusion, NULL arrays.
fn reference_cases(u: &UnitFiles, i: &Inst, p: &Phases, bat: &mut Battery) {
    let restore = || {
        assert_eq!(i.set_state(p.stepping), OK);
        i.drain();
    };
    let max_vr =
        u.md.model_variables
            .iter()
            .map(|v| v.value_reference)
            .max()
            .unwrap_or(0);
    let known = |base: &str, vr: u32| {
        u.md.model_variables
            .iter()
            .any(|v| kind_name(&v.kind) == base && v.value_reference == vr)
    };
    for unknown in [max_vr + 1, max_vr + 1000, u32::MAX] {
        let vr = [unknown];
        let mut r = [0.0f64];
        let mut n = [0i32];
        let mut s = [std::ptr::null::<c_char>()];
        unsafe {
            restore();
            bat.error(
                &format!("fmi2GetReal vr {unknown}"),
                (i.b.get_real)(i.c, vr.as_ptr(), 1, r.as_mut_ptr()),
                Some(i),
            );
            restore();
            bat.error(
                &format!("fmi2SetReal vr {unknown}"),
                (i.b.set_real)(i.c, vr.as_ptr(), 1, r.as_ptr()),
                Some(i),
            );
            restore();
            bat.error(
                &format!("fmi2GetInteger vr {unknown}"),
                (i.b.get_integer)(i.c, vr.as_ptr(), 1, n.as_mut_ptr()),
                Some(i),
            );
            restore();
            bat.error(
                &format!("fmi2SetInteger vr {unknown}"),
                (i.b.set_integer)(i.c, vr.as_ptr(), 1, n.as_ptr()),
                Some(i),
            );
            restore();
            bat.error(
                &format!("fmi2GetBoolean vr {unknown}"),
                (i.b.get_boolean)(i.c, vr.as_ptr(), 1, n.as_mut_ptr()),
                Some(i),
            );
            restore();
            bat.error(
                &format!("fmi2SetBoolean vr {unknown}"),
                (i.b.set_boolean)(i.c, vr.as_ptr(), 1, n.as_ptr()),
                Some(i),
            );
            restore();
            bat.error(
                &format!("fmi2GetString vr {unknown}"),
                (i.b.get_string)(i.c, vr.as_ptr(), 1, s.as_mut_ptr()),
                Some(i),
            );
            let e = CString::new("").unwrap();
            let sv = [e.as_ptr()];
            restore();
            bat.error(
                &format!("fmi2SetString vr {unknown}"),
                (i.b.set_string)(i.c, vr.as_ptr(), 1, sv.as_ptr()),
                Some(i),
            );
        }
    }
    // A call of one type on a variable of another type (where the vr is not also of that type).
    for v in &u.md.model_variables {
        let vr = [v.value_reference];
        let base = kind_name(&v.kind);
        let mut r = [0.0f64];
        let mut n = [0i32];
        unsafe {
            if base != "Real" && !known("Real", v.value_reference) {
                restore();
                bat.error(
                    &format!("fmi2GetReal on {base} '{}'", v.name),
                    (i.b.get_real)(i.c, vr.as_ptr(), 1, r.as_mut_ptr()),
                    Some(i),
                );
            }
            if base != "Integer" && !known("Integer", v.value_reference) {
                restore();
                bat.error(
                    &format!("fmi2GetInteger on {base} '{}'", v.name),
                    (i.b.get_integer)(i.c, vr.as_ptr(), 1, n.as_mut_ptr()),
                    Some(i),
                );
            }
        }
        if base != "Real" && v.causality == Causality::Input {
            restore();
            bat.error(
                &format!("fmi2SetReal on {base} input '{}'", v.name),
                i.set_real(&vr, &[0.0]),
                Some(i),
            );
        }
    }
    // NULL arrays with nvr > 0; nvr = 0 with NULL arrays is fine.
    if let Some(v) = u.vars(Causality::Output, "Real").first() {
        let vr = [v.value_reference];
        unsafe {
            restore();
            bat.error(
                "fmi2GetReal with NULL values",
                (i.b.get_real)(i.c, vr.as_ptr(), 1, std::ptr::null_mut()),
                Some(i),
            );
            restore();
            bat.error(
                "fmi2GetReal with NULL vr",
                (i.b.get_real)(i.c, std::ptr::null(), 1, [0.0].as_mut_ptr()),
                Some(i),
            );
            restore();
            let s = (i.b.get_real)(i.c, std::ptr::null(), 0, std::ptr::null_mut());
            bat.any("fmi2GetReal with nvr = 0", s, i);
        }
    }
    // Duplicate references in one call: any status, no crash.
    if let Some(v) = u.vars(Causality::Input, "Real").first() {
        restore();
        let r = v.value_reference;
        bat.any(
            "fmi2SetReal with a duplicated input vr",
            i.set_real(&[r, r, r], &[0.0, 0.0, 0.0]),
            i,
        );
    }
    // A String setter with a value that is not UTF-8 and one with NULL.
    if let Some(v) =
        u.md.model_variables
            .iter()
            .find(|v| kind_name(&v.kind) == "String" && v.causality == Causality::Parameter)
    {
        assert_eq!(i.set_state(p.init_mode), OK);
        i.drain();
        bat.any(
            &format!("fmi2SetString '{}' not UTF-8", v.name),
            i.set_string(v.value_reference, b"\xff\xfe"),
            i,
        );
        assert_eq!(i.set_state(p.init_mode), OK);
        i.drain();
        let vr = [v.value_reference];
        let sv = [std::ptr::null::<c_char>()];
        let s = unsafe { (i.b.set_string)(i.c, vr.as_ptr(), 1, sv.as_ptr()) };
        bat.error(&format!("fmi2SetString '{}' NULL", v.name), s, Some(i));
    }
}

/// Non-finite and absurd values on every input; absurd ones may be accepted, but the next step then
/// fails or yields finite outputs.
fn input_cases(u: &UnitFiles, i: &Inst, p: &Phases, bat: &mut Battery) {
    let t0 = u.start();
    for v in
        u.md.model_variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
    {
        let vr = [v.value_reference];
        match &v.kind {
            VariableKind::Real(_) => {
                for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                    assert_eq!(i.set_state(p.stepping), OK);
                    i.drain();
                    bat.error(
                        &format!("input '{}' = {x}", v.name),
                        i.set_real(&vr, &[x]),
                        Some(i),
                    );
                }
                for x in [1e300, -1e300] {
                    assert_eq!(i.set_state(p.stepping), OK);
                    i.drain();
                    let what = format!("input '{}' = {x:e}", v.name);
                    let s = i.set_real(&vr, &[x]);
                    bat.any(&what, s, i);
                    if s == OK {
                        bat.step_finite(&what, i, u, t0);
                    }
                }
            }
            VariableKind::Integer(_) | VariableKind::Enumeration(_) => {
                for x in [i32::MIN, i32::MAX] {
                    assert_eq!(i.set_state(p.stepping), OK);
                    i.drain();
                    let what = format!("input '{}' = {x}", v.name);
                    let s = i.set_integer(&vr, &[x]);
                    bat.any(&what, s, i);
                    if s == OK {
                        bat.step_finite(&what, i, u, t0);
                    }
                }
            }
            VariableKind::Boolean(_) => {
                assert_eq!(i.set_state(p.stepping), OK);
                i.drain();
                let what = format!("input '{}' = 77 (true)", v.name);
                let s = i.set_boolean(&vr, &[77]);
                bat.any(&what, s, i);
                if s == OK {
                    bat.step_finite(&what, i, u, t0);
                }
            }
            VariableKind::String(_) => {}
        }
    }
    // All Real inputs absurd at once.
    let all: Vec<u32> = u
        .vars(Causality::Input, "Real")
        .iter()
        .map(|v| v.value_reference)
        .collect();
    if !all.is_empty() {
        for x in [1e300, -1e300, 1e30] {
            assert_eq!(i.set_state(p.stepping), OK);
            i.drain();
            let what = format!("every Real input = {x:e}");
            let s = i.set_real(&all, &vec![x; all.len()]);
            bat.any(&what, s, i);
            if s == OK {
                bat.step_finite(&what, i, u, t0);
            }
        }
    }
}

/// Bad communication steps.
fn step_cases(u: &UnitFiles, b: &Binding, i: &Inst, p: &Phases, bat: &mut Battery) {
    let t0 = u.start();
    let h = u.step();
    let cases: [(&str, f64, f64); 9] = [
        ("h = 0", t0, 0.0),
        ("h < 0", t0, -h),
        ("h = NaN", t0, f64::NAN),
        ("h = +inf", t0, f64::INFINITY),
        ("h = 1e300 (would need ~1e300 internal steps)", t0, 1e300),
        ("t = NaN", f64::NAN, h),
        ("t skips ahead by 10 h", t0 + 10.0 * h, h),
        ("t goes back by h", t0 - h, h),
        ("t = -inf", f64::NEG_INFINITY, h),
    ];
    for (what, t, hh) in cases {
        assert_eq!(i.set_state(p.stepping), OK);
        i.drain();
        let s = i.step(t, hh);
        bat.error(&format!("fmi2DoStep {what}"), s, Some(i));
    }
    // After two good steps, going back to a communication point already passed.
    assert_eq!(i.set_state(p.stepping), OK);
    i.drain();
    assert_eq!(i.step(t0, h), OK, "{}: {:?}", u.id, i.drain());
    assert_eq!(i.step(t0 + h, h), OK, "{}: {:?}", u.id, i.drain());
    bat.error(
        "fmi2DoStep back to the previous point",
        i.step(t0 + h, h),
        Some(i),
    );
    // Past the stop time.
    let stop = t0 + 2.0 * h;
    let s = started(u, b, Some(stop));
    bat.error("fmi2DoStep past the stop time", s.step(t0, 3.0 * h), Some(&s));
    let s = started(u, b, Some(stop));
    assert_eq!(s.step(t0, h), OK);
    assert_eq!(s.step(t0 + h, h), OK);
    bat.error(
        "fmi2DoStep after reaching the stop time",
        s.step(stop, h),
        Some(&s),
    );
    bat.cases += 1; // fmi2FreeInstance of an instance in the error state, on drop
}

/// Invalid (and boundary) values of every parameter, set in initialisation mode: refused at once, or
/// refused by fmi2ExitInitializationMode with a reason, or accepted with finite outputs.
fn parameter_cases(u: &UnitFiles, i: &Inst, p: &Phases, bat: &mut Battery) {
    let t0 = u.start();
    for v in
        u.md.model_variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
    {
        let vr = [v.value_reference];
        let mut tries: Vec<(String, Box<dyn Fn() -> fmi2Status + '_>, bool)> = Vec::new();
        match &v.kind {
            VariableKind::Real(r) => {
                tries.push(("NaN".into(), Box::new(move || i.set_real(&vr, &[f64::NAN])), true));
                tries.push((
                    "-inf".into(),
                    Box::new(move || i.set_real(&vr, &[f64::NEG_INFINITY])),
                    true,
                ));
                if let Some(lo) = r.min {
                    let below = if lo == 0.0 { -1.0 } else { lo - lo.abs().max(1.0) };
                    tries.push((
                        format!("min - 1 ({below})"),
                        Box::new(move || i.set_real(&vr, &[below])),
                        true,
                    ));
                    tries.push((
                        format!("min ({lo})"),
                        Box::new(move || i.set_real(&vr, &[lo])),
                        false,
                    ));
                }
                if let Some(hi) = r.max {
                    let above = hi + hi.abs().max(1.0);
                    tries.push((
                        format!("max + 1 ({above})"),
                        Box::new(move || i.set_real(&vr, &[above])),
                        true,
                    ));
                }
                if r.min.is_none() {
                    tries.push((
                        "-1e300".into(),
                        Box::new(move || i.set_real(&vr, &[-1e300])),
                        false,
                    ));
                }
                if r.max.is_none() {
                    tries.push(("1e300".into(), Box::new(move || i.set_real(&vr, &[1e300])), false));
                }
            }
            VariableKind::Integer(x) => {
                if let Some(lo) = x.min.filter(|&m| m > i32::MIN) {
                    tries.push((
                        format!("min - 1 ({})", lo - 1),
                        Box::new(move || i.set_integer(&vr, &[lo - 1])),
                        true,
                    ));
                    tries.push((
                        format!("min ({lo})"),
                        Box::new(move || i.set_integer(&vr, &[lo])),
                        false,
                    ));
                }
                if let Some(hi) = x.max.filter(|&m| m < i32::MAX) {
                    tries.push((
                        format!("max + 1 ({})", hi + 1),
                        Box::new(move || i.set_integer(&vr, &[hi + 1])),
                        true,
                    ));
                    tries.push((
                        format!("max ({hi})"),
                        Box::new(move || i.set_integer(&vr, &[hi])),
                        false,
                    ));
                }
                if x.min.is_none() {
                    tries.push((
                        "i32::MIN".into(),
                        Box::new(move || i.set_integer(&vr, &[i32::MIN])),
                        false,
                    ));
                }
            }
            VariableKind::String(_) => {
                let r = v.value_reference;
                for text in [
                    "",
                    "garbage \u{1}§ \"'<>",
                    "/no/such/file.csv",
                    "../../../../etc/passwd",
                ] {
                    tries.push((
                        format!("{text:?}"),
                        Box::new(move || i.set_string(r, text.as_bytes())),
                        false,
                    ));
                }
            }
            VariableKind::Boolean(_) | VariableKind::Enumeration(_) => {}
        }
        for (label, set, must_refuse_at_set) in tries {
            assert_eq!(i.set_state(p.init_mode), OK);
            i.drain();
            let what = format!("parameter '{}' = {label}", v.name);
            let s = set();
            if must_refuse_at_set {
                bat.error(&what, s, Some(i));
                continue;
            }
            bat.any(&what, s, i);
            if s != OK {
                continue;
            }
            let e = i.exit();
            bat.any(&format!("{what}: fmi2ExitInitializationMode"), e, i);
            if e == OK {
                bat.step_finite(&what, i, u, t0);
            }
        }
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    if !from.is_dir() {
        return;
    }
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dest = to.join(e.file_name());
        if e.path().is_dir() {
            copy_dir(&e.path(), &dest);
        } else {
            std::fs::copy(e.path(), &dest).unwrap();
        }
    }
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    if let Ok(entries) = std::fs::read_dir(dir) {
        for e in entries.flatten() {
            if e.path().is_dir() {
                out.extend(files(&e.path()));
            } else {
                out.push(e.path());
            }
        }
    }
    out.sort();
    out
}

/// Instantiate and initialise with the resources at `uri`; any outcome but a crash is fine, and
/// every failure is logged.
fn resource_case(u: &UnitFiles, b: &Binding, what: &str, uri: Option<&str>, bat: &mut Battery) {
    let i = Inst::raw(b, &u.md.guid, uri, FMI2_CO_SIMULATION);
    bat.cases += 1;
    if i.c.is_null() {
        if !i.drain().iter().any(|(s, _)| *s >= ERROR) {
            bat.failures
                .push(format!("{what}: fmi2Instantiate answered NULL without a reason"));
        }
        return;
    }
    i.drain();
    for (name, s) in [
        ("fmi2SetupExperiment", i.setup(u.start(), None)),
        ("fmi2EnterInitializationMode", i.enter()),
    ] {
        bat.any(&format!("{what}: {name}"), s, &i);
        if s != OK {
            return;
        }
    }
    let e = i.exit();
    bat.any(&format!("{what}: fmi2ExitInitializationMode"), e, &i);
    if e == OK {
        bat.step_finite(what, &i, u, u.start());
    }
}

fn resource_cases(u: &UnitFiles, b: &Binding, bat: &mut Battery) {
    let scratch = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("robustness-abi")
        .join("resources")
        .join(&u.id);
    let _ = std::fs::remove_dir_all(&scratch);
    resource_case(u, b, "no resource location", None, bat);
    let missing = scratch.join("missing");
    resource_case(
        u,
        b,
        "a resource folder that does not exist",
        Some(&file_uri(&missing)),
        bat,
    );
    let originals = files(&u.resources());
    for (k, file) in originals.iter().enumerate() {
        let rel = file.strip_prefix(u.resources()).unwrap();
        for variant in ["deleted", "empty", "truncated", "garbage"] {
            let dir = scratch.join(format!("{k}-{variant}"));
            copy_dir(&u.resources(), &dir);
            let target = dir.join(rel);
            let bytes = std::fs::read(file).unwrap();
            match variant {
                "deleted" => std::fs::remove_file(&target).unwrap(),
                "empty" => std::fs::write(&target, b"").unwrap(),
                "truncated" => std::fs::write(&target, &bytes[..bytes.len() / 2]).unwrap(),
                _ => {
                    let junk: Vec<u8> = bytes
                        .iter()
                        .enumerate()
                        .map(|(n, b)| b ^ (n as u8).wrapping_mul(151) ^ 0x5a)
                        .collect();
                    std::fs::write(&target, junk).unwrap();
                }
            }
            resource_case(
                u,
                b,
                &format!("resource {} {variant}", rel.display()),
                Some(&file_uri(&dir)),
                bat,
            );
        }
    }
    let _ = std::fs::remove_dir_all(&scratch);
}

/// The floor of cases per unit this battery asserts: every variable is tried at least twice (wrong
/// type, bad value, …) beyond the 100 state-machine, step and resource cases of any unit (measured:
/// bridge 3 924 for 1 814 variables, vehicle 6 394 for 2 458, windshield 1 058 for 416, sprung_mass
/// 253 for 15).
fn case_floor(variables: usize) -> usize {
    100 + 2 * variables
}

#[test]
fn misuse_battery_through_the_c_abi_of_every_unit() {
    let _guard = serial();
    let mut report = Vec::new();
    let mut all_failures = Vec::new();
    for u in units() {
        let began = Instant::now();
        let b = Binding::load(&u.library()).unwrap();
        let mut bat = Battery {
            unit: u.id.clone(),
            cases: 0,
            failures: Vec::new(),
        };
        null_instance_cases(&b, &mut bat);
        instantiate_cases(u, &b, &mut bat);

        // Snapshots of each phase, taken from one instance.
        let i = Inst::new(&b, &u.md.guid, Some(&u.resources()));
        assert!(!i.c.is_null(), "{}: {:?}", u.id, i.drain());
        let snap = |what: &str| {
            let (s, st) = i.get_state();
            assert_eq!(s, OK, "{}: fmi2GetFMUstate {what}: {:?}", u.id, i.drain());
            st
        };
        let instantiated = snap("instantiated");
        assert_eq!(i.setup(u.start(), None), OK);
        assert_eq!(i.enter(), OK);
        let init_mode = snap("initialization mode");
        assert_eq!(i.exit(), OK, "{}: {:?}", u.id, i.drain());
        let stepping = snap("step complete");
        assert_eq!(i.terminate(), OK);
        let terminated = snap("terminated");
        let phases = Phases {
            instantiated,
            init_mode,
            stepping,
            terminated,
        };
        let t = Instant::now();
        state_cases(u, &i, &phases, &mut bat);
        println!(
            "{}: state_cases {:.2} s, {} cases so far",
            u.id,
            t.elapsed().as_secs_f64(),
            bat.cases
        );
        let t = Instant::now();
        reference_cases(u, &i, &phases, &mut bat);
        println!(
            "{}: reference_cases {:.2} s, {} cases so far",
            u.id,
            t.elapsed().as_secs_f64(),
            bat.cases
        );
        let t = Instant::now();
        input_cases(u, &i, &phases, &mut bat);
        println!(
            "{}: input_cases {:.2} s, {} cases so far",
            u.id,
            t.elapsed().as_secs_f64(),
            bat.cases
        );
        let t = Instant::now();
        step_cases(u, &b, &i, &phases, &mut bat);
        println!(
            "{}: step_cases {:.2} s, {} cases so far",
            u.id,
            t.elapsed().as_secs_f64(),
            bat.cases
        );
        let t = Instant::now();
        parameter_cases(u, &i, &phases, &mut bat);
        println!(
            "{}: parameter_cases {:.2} s, {} cases so far",
            u.id,
            t.elapsed().as_secs_f64(),
            bat.cases
        );
        for st in [
            phases.instantiated,
            phases.init_mode,
            phases.stepping,
            phases.terminated,
        ] {
            assert_eq!(i.free_state(st), OK);
        }
        let violations = std::mem::take(&mut *i.sink.violations.lock().unwrap());
        bat.failures.extend(
            violations
                .into_iter()
                .map(|v| format!("logging rule broken: {v}")),
        );
        drop(i);
        bat.cases += 1; // freeing the instance after all of the above
        let t = Instant::now();
        resource_cases(u, &b, &mut bat);
        println!(
            "{}: resource_cases {:.2} s, {} cases so far",
            u.id,
            t.elapsed().as_secs_f64(),
            bat.cases
        );

        let line = format!(
            "{}: {} misuse cases, {} failures, {:.1} s",
            bat.unit,
            bat.cases,
            bat.failures.len(),
            began.elapsed().as_secs_f64()
        );
        println!("{line}");
        for f in &bat.failures {
            println!("  {f}");
        }
        report.push(line);
        let floor = case_floor(u.md.model_variables.len());
        assert!(
            bat.cases >= floor,
            "{}: only {} cases (floor {floor})",
            bat.unit,
            bat.cases
        );
        all_failures.extend(bat.failures.into_iter().map(|f| format!("{}: {f}", bat.unit)));
    }
    assert!(
        all_failures.is_empty(),
        "{}\n{} failures:\n{}",
        report.join("\n"),
        all_failures.len(),
        all_failures
            .iter()
            .take(60)
            .cloned()
            .collect::<Vec<_>>()
            .join("\n")
    );
}

// ---------------------------------------------------------------------------------------------
// Threads, leaks, memory growth

/// Tests that measure the process (RSS) must not overlap the others of this binary.
static SERIAL: Mutex<()> = Mutex::new(());

fn serial() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// A deterministic small excitation of every Real input: instance `k`, step `n`.
fn excitation(u: &UnitFiles, k: usize, n: usize) -> (Vec<u32>, Vec<f64>) {
    let mut vrs = Vec::new();
    let mut vals = Vec::new();
    for (j, v) in u.vars(Causality::Input, "Real").iter().enumerate() {
        let VariableKind::Real(r) = &v.kind else { continue };
        let base = r.start.unwrap_or(0.0);
        let phase = 0.3 * n as f64 + k as f64 + 0.1 * j as f64;
        let mut x = base + 0.01 * (1.0 + base.abs()) * phase.sin();
        if let Some(lo) = r.min {
            x = x.max(lo);
        }
        if let Some(hi) = r.max {
            x = x.min(hi);
        }
        vrs.push(v.value_reference);
        vals.push(x);
    }
    (vrs, vals)
}

/// One instance `k` from instantiation to free: the bits of every Real output after every step.
fn run_instance(u: &UnitFiles, b: &Binding, k: usize, steps: usize) -> Vec<u64> {
    let i = started(u, b, None);
    let outs = u.real_outputs();
    let (t0, h) = (u.start(), u.step());
    let mut bits = Vec::with_capacity(steps * outs.len());
    for n in 0..steps {
        let (vrs, vals) = excitation(u, k, n);
        assert_eq!(i.set_real(&vrs, &vals), OK, "{}: {:?}", u.id, i.drain());
        assert_eq!(i.step(t0 + n as f64 * h, h), OK, "{}: {:?}", u.id, i.drain());
        let (s, v) = i.get_real(&outs);
        assert_eq!(s, OK, "{}: {:?}", u.id, i.drain());
        bits.extend(v.iter().map(|x| x.to_bits()));
    }
    assert_eq!(i.terminate(), OK);
    bits
}

const THREADS: usize = 8;
const THREAD_STEPS: usize = 40;

#[test]
fn eight_instances_on_threads_match_running_them_one_by_one() {
    let _guard = serial();
    for u in units() {
        let b = Binding::load(&u.library()).unwrap();
        let began = Instant::now();
        let sequential: Vec<Vec<u64>> = (0..THREADS)
            .map(|k| run_instance(u, &b, k, THREAD_STEPS))
            .collect();
        let t_seq = began.elapsed();
        let began = Instant::now();
        let concurrent: Vec<Vec<u64>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..THREADS)
                .map(|k| {
                    let b = &b;
                    s.spawn(move || run_instance(u, b, k, THREAD_STEPS))
                })
                .collect();
            handles.into_iter().map(|h| h.join().unwrap()).collect()
        });
        let t_par = began.elapsed();
        for k in 0..THREADS {
            assert!(
                sequential[k] == concurrent[k],
                "{}: instance {k} on a thread differs from its run alone",
                u.id
            );
        }
        let nonzero = sequential[0]
            .iter()
            .filter(|&&x| f64::from_bits(x) != 0.0)
            .count();
        assert!(
            nonzero > 0,
            "{}: every output is zero: the comparison would be trivial",
            u.id
        );
        assert!(
            sequential[0] != sequential[1],
            "{}: instances 0 and 1 should see different inputs",
            u.id
        );
        println!(
            "{}: {THREADS} instances x {THREAD_STEPS} steps, {} output values each, bit-identical; one by one {:.2} s, on threads {:.2} s",
            u.id,
            sequential[0].len(),
            t_seq.as_secs_f64(),
            t_par.as_secs_f64()
        );
    }
}

/// One instantiate / initialise / step / state / free cycle.
fn cycle(u: &UnitFiles, b: &Binding, steps: usize) {
    let i = started(u, b, None);
    let (t0, h) = (u.start(), u.step());
    for n in 0..steps {
        let (vrs, vals) = excitation(u, 0, n);
        assert_eq!(i.set_real(&vrs, &vals), OK);
        assert_eq!(i.step(t0 + n as f64 * h, h), OK);
    }
    let (s, st) = i.get_state();
    assert_eq!(s, OK);
    let mut size = 0usize;
    assert_eq!(unsafe { (b.serialized_fmu_state_size)(i.c, st, &mut size) }, OK);
    assert_eq!(i.free_state(st), OK);
    let strings: Vec<u32> =
        u.md.model_variables
            .iter()
            .filter(|v| kind_name(&v.kind) == "String")
            .map(|v| v.value_reference)
            .collect();
    let mut out = vec![std::ptr::null::<c_char>(); strings.len()];
    assert_eq!(
        unsafe { (b.get_string)(i.c, strings.as_ptr(), strings.len(), out.as_mut_ptr()) },
        OK
    );
    // One error on the way out, so the error path is covered too.
    assert_eq!(i.step(t0, -1.0), ERROR);
    assert_eq!(unsafe { (b.reset)(i.c) }, OK);
}

/// Cycles per unit under valgrind (CI-sized; the issue asks 10 000 outside CI).
const VALGRIND_CYCLES: usize = 20;
const CYCLE_STEPS: usize = 5;

/// A child process's unit, library and cycle count from `{prefix}_ROOT`, `{prefix}_ID` and
/// `{prefix}_CYCLES` (default `cycles`); `None` unless a parent set the first two.
fn child_unit(prefix: &str, cycles: usize) -> Option<(UnitFiles, Binding, usize)> {
    let root = std::env::var_os(format!("{prefix}_ROOT"))?;
    let id = std::env::var_os(format!("{prefix}_ID"))?;
    let cycles = std::env::var(format!("{prefix}_CYCLES"))
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(cycles);
    let u = UnitFiles::from_root(&id.to_string_lossy(), Path::new(&root));
    let b = Binding::load(&u.library()).unwrap();
    Some((u, b, cycles))
}

/// The child side of [`no_definitely_lost_bytes_under_valgrind`]: does nothing unless the parent set
/// `RAILCOSIM_LEAK_ROOT`.
#[test]
fn leak_cycles_child() {
    let Some((u, b, cycles)) = child_unit("RAILCOSIM_LEAK", VALGRIND_CYCLES) else {
        return;
    };
    for _ in 0..cycles {
        cycle(&u, &b, CYCLE_STEPS);
    }
    // Both ways are checked: kept loaded (valgrind can name the frames of a leak) and unloaded
    // (nothing may be kept per process: an importer may load and unload the library repeatedly).
    if std::env::var_os("RAILCOSIM_LEAK_UNLOAD").is_some() {
        drop(b);
    } else {
        static KEEP: Mutex<Vec<Binding>> = Mutex::new(Vec::new());
        KEEP.lock().unwrap().push(b);
    }
}

/// "definitely lost: 1,234 bytes in 5 blocks" → 1234; "All heap blocks were freed" → 0.
fn definitely_lost(valgrind_stderr: &str) -> Option<u64> {
    if valgrind_stderr.contains("All heap blocks were freed") {
        return Some(0);
    }
    let line = valgrind_stderr.lines().find(|l| l.contains("definitely lost:"))?;
    let after = line.split("definitely lost:").nth(1)?;
    let number: String = after
        .trim()
        .split(' ')
        .next()?
        .chars()
        .filter(char::is_ascii_digit)
        .collect();
    number.parse().ok()
}

#[test]
fn no_definitely_lost_bytes_under_valgrind() {
    // Serialised with the RSS test: collecting the children's output allocates in this process.
    let _guard = serial();
    let have = Command::new("valgrind")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        have,
        "valgrind is needed for this test (apt-get install valgrind)"
    );
    let exe = std::env::current_exe().unwrap();
    // (unit, unload the library at the end?, cycles)
    let runs: Vec<(&UnitFiles, bool, usize)> = units()
        .iter()
        .flat_map(|u| [(u, false, VALGRIND_CYCLES), (u, true, UNLOAD_CYCLES)])
        .collect();
    let results: Vec<(String, bool, usize, Result<(u64, f64), String>)> = std::thread::scope(|s| {
        let handles: Vec<_> = runs
            .iter()
            .map(|&(u, unload, cycles)| {
                let exe = &exe;
                s.spawn(move || {
                    let began = Instant::now();
                    let out = Command::new("valgrind")
                        .args([
                            "--leak-check=full",
                            "--error-exitcode=3",
                            "--errors-for-leak-kinds=definite",
                        ])
                        .arg(exe)
                        .args(["--exact", "leak_cycles_child", "--test-threads=1", "--nocapture"])
                        .env("RAILCOSIM_LEAK_ROOT", &u.root)
                        .env("RAILCOSIM_LEAK_ID", &u.id)
                        .env("RAILCOSIM_LEAK_CYCLES", cycles.to_string())
                        .env(
                            if unload {
                                "RAILCOSIM_LEAK_UNLOAD"
                            } else {
                                "RAILCOSIM_LEAK_NO_UNLOAD"
                            },
                            "1",
                        )
                        .output()
                        .unwrap();
                    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
                    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
                    let r = match (out.status.code(), definitely_lost(&stderr)) {
                        (Some(0), Some(lost)) | (Some(3), Some(lost)) if stdout.contains("1 passed") => {
                            Ok((lost, began.elapsed().as_secs_f64()))
                        }
                        (code, lost) => Err(format!(
                            "exit {code:?}, definitely lost {lost:?}\n{stdout}\n{stderr}"
                        )),
                    };
                    (u.id.clone(), unload, cycles, r)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    for (id, unload, cycles, r) in &results {
        let mode = if *unload {
            "then dlclose"
        } else {
            "library kept loaded"
        };
        match r {
            Ok((lost, secs)) => println!(
                "{id}: {cycles} cycles ({CYCLE_STEPS} steps each) under valgrind, {mode}: {lost} bytes definitely lost ({secs:.1} s)"
            ),
            Err(e) => panic!("{id}: valgrind run ({mode}) failed: {e}"),
        }
    }
    for (id, unload, _, r) in &results {
        let lost = r.as_ref().map(|(l, _)| *l).unwrap_or(u64::MAX);
        let mode = if *unload {
            "then dlclose"
        } else {
            "library kept loaded"
        };
        assert_eq!(lost, 0, "{id} ({mode}): definitely lost bytes");
    }
}

/// Cycles of the run that unloads the library at the end.
const UNLOAD_CYCLES: usize = 4;

fn vm_rss_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap();
    let line = status.lines().find(|l| l.starts_with("VmRSS:")).unwrap();
    line.split_whitespace().nth(1).unwrap().parse().unwrap()
}

const RSS_WARMUP: usize = 30;
const RSS_CYCLES: usize = 300;

/// The measured cycles are cut into this many equal windows.
const RSS_WINDOWS: usize = 3;

/// Allowed recurring growth of the resident set over the measured cycles: 32 pages. A leak recurs in
/// every window, so the smallest window's growth times the number of windows is what a leak adds; a
/// leak of 1 KiB per cycle gives 300 KiB and is caught. An allocator's one-off step (the heap's top
/// moving once, as seen on a CI machine: +144 KiB in one window) does not recur and is reported only.
const RSS_BOUND_KIB: u64 = 128;

/// The child side of [`resident_memory_is_flat_across_cycles`]: cycles one unit in a process of its
/// own and prints VmRSS at every window's end; does nothing unless the parent set `RAILCOSIM_RSS_ROOT`.
#[test]
fn rss_cycles_child() {
    let Some((u, b, cycles)) = child_unit("RAILCOSIM_RSS", RSS_CYCLES) else {
        return;
    };
    for _ in 0..RSS_WARMUP {
        cycle(&u, &b, CYCLE_STEPS);
    }
    println!("rss-checkpoint 0 {}", vm_rss_kib());
    let per_window = cycles.div_ceil(RSS_WINDOWS).max(1);
    let mut done = 0;
    while done < cycles {
        for _ in 0..per_window.min(cycles - done) {
            cycle(&u, &b, CYCLE_STEPS);
        }
        done += per_window.min(cycles - done);
        println!("rss-checkpoint {done} {}", vm_rss_kib());
    }
}

/// The (cycle, VmRSS KiB) checkpoints a child printed.
fn rss_checkpoints(stdout: &str) -> Vec<(usize, u64)> {
    stdout
        .lines()
        .filter_map(|l| {
            // The harness may print "test … " before the first checkpoint on the same line.
            let at = l.find("rss-checkpoint ")?;
            let mut w = l[at + "rss-checkpoint ".len()..].split_whitespace();
            Some((w.next()?.parse().ok()?, w.next()?.parse().ok()?))
        })
        .collect()
}

#[test]
fn resident_memory_is_flat_across_cycles() {
    let _guard = serial();
    // The 10 000 cycles by hand: RAILCOSIM_RSS_CYCLES=10000 (CI runs RSS_CYCLES).
    let cycles: usize = std::env::var("RAILCOSIM_RSS_CYCLES")
        .ok()
        .and_then(|c| c.parse().ok())
        .unwrap_or(RSS_CYCLES);
    let exe = std::env::current_exe().unwrap();
    let mut report = Vec::new();
    for u in units() {
        // A process of its own: no other test's threads, heap or captured output in the measure.
        let began = Instant::now();
        let out = Command::new(&exe)
            .args(["--exact", "rss_cycles_child", "--test-threads=1", "--nocapture"])
            .env("RAILCOSIM_RSS_ROOT", &u.root)
            .env("RAILCOSIM_RSS_ID", &u.id)
            .env("RAILCOSIM_RSS_CYCLES", cycles.to_string())
            .output()
            .unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout);
        let points = rss_checkpoints(&stdout);
        assert!(
            out.status.success() && points.len() == RSS_WINDOWS + 1,
            "{}: the child run failed: {:?}\n{stdout}\n{}",
            u.id,
            out.status.code(),
            String::from_utf8_lossy(&out.stderr)
        );
        let windows: Vec<u64> = points.windows(2).map(|w| w[1].1.saturating_sub(w[0].1)).collect();
        let recurring = windows.iter().min().copied().unwrap_or(0) * RSS_WINDOWS as u64;
        let line = format!(
            "{}: VmRSS {} KiB after {RSS_WARMUP} cycles, {} KiB after {cycles} more; growth per window {windows:?} KiB, recurring {recurring} KiB ({:.1} s)",
            u.id,
            points[0].1,
            points[RSS_WINDOWS].1,
            began.elapsed().as_secs_f64()
        );
        println!("{line}");
        report.push((u.id.clone(), recurring, line));
    }
    for (id, recurring, line) in report {
        assert!(
            recurring <= RSS_BOUND_KIB,
            "{id}: resident memory grows every window: {line}"
        );
    }
}
