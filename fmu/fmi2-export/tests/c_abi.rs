//! The example FMU (`examples/integrator_fmu.rs`, built by `cargo test` as a cdylib) driven through
//! its exported C symbols, as an importer would.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

include!("../examples/shared/integrator_unit.rs");

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmi2_export::glue::*;
use libloading::{Library, Symbol};

const ALL_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

fn library_path() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    let profile_dir = exe.parent().and_then(|deps| deps.parent()).unwrap();
    let name = format!(
        "{}integrator_fmu{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    );
    profile_dir.join("examples").join(name)
}

static MESSAGES: Mutex<Vec<(c_int, String, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    assert_eq!(env as usize, 0x1234, "componentEnvironment not passed back");
    assert_eq!(CStr::from_ptr(format).to_str(), Ok("%s"));
    let category = CStr::from_ptr(category).to_string_lossy().into_owned();
    let message = CStr::from_ptr(message).to_string_lossy().into_owned();
    MESSAGES.lock().unwrap().push((status, category, message));
}

type Fixed =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);
type Variadic = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Setup = unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status;
type OnComponent = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type GetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status;
type SetReal = unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);
type Text = unsafe extern "C" fn() -> *const c_char;

#[test]
fn exported_symbols_drive_a_simulation() {
    let path = library_path();
    let lib = unsafe { Library::new(&path) }.unwrap_or_else(|e| panic!("loading {}: {e}", path.display()));
    for name in ALL_FUNCTIONS {
        let symbol = unsafe { lib.get::<*const c_void>(name.as_bytes()) };
        assert!(symbol.is_ok(), "{name} is not exported");
    }
    unsafe {
        let platform: Symbol<Text> = lib.get(b"fmi2GetTypesPlatform").unwrap();
        assert_eq!(CStr::from_ptr(platform()).to_str(), Ok("default"));
        let version: Symbol<Text> = lib.get(b"fmi2GetVersion").unwrap();
        assert_eq!(CStr::from_ptr(version()).to_str(), Ok("2.0"));

        let instantiate: Symbol<Instantiate> = lib.get(b"fmi2Instantiate").unwrap();
        let setup: Symbol<Setup> = lib.get(b"fmi2SetupExperiment").unwrap();
        let enter: Symbol<OnComponent> = lib.get(b"fmi2EnterInitializationMode").unwrap();
        let exit: Symbol<OnComponent> = lib.get(b"fmi2ExitInitializationMode").unwrap();
        let terminate: Symbol<OnComponent> = lib.get(b"fmi2Terminate").unwrap();
        let get_real: Symbol<GetReal> = lib.get(b"fmi2GetReal").unwrap();
        let set_real: Symbol<SetReal> = lib.get(b"fmi2SetReal").unwrap();
        let do_step: Symbol<DoStep> = lib.get(b"fmi2DoStep").unwrap();
        let free: Symbol<Free> = lib.get(b"fmi2FreeInstance").unwrap();

        // Test-only: a non-variadic Rust function called through the variadic logger type (same
        // registers for these pointer/int arguments on x86_64 SysV and aarch64 Linux).
        let callbacks = fmi2CallbackFunctions {
            logger: Some(std::mem::transmute::<Fixed, Variadic>(logger)),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: 0x1234 as *mut c_void,
        };
        let name = CString::new("i1").unwrap();
        let guid = CString::new(fmi2_export::guid(&Integrator::model_info())).unwrap();
        let res = CString::new("file:///tmp/res%20dir/").unwrap();
        let c = instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            res.as_ptr(),
            &callbacks,
            0,
            1,
        );
        assert!(!c.is_null(), "{:?}", MESSAGES.lock().unwrap());
        assert_eq!(setup(c, 0, 0.0, 0.0, 1, 1.0), fmi2OK);
        assert_eq!(enter(c), fmi2OK);
        assert_eq!(exit(c), fmi2OK);
        for n in 0..10 {
            assert_eq!(do_step(c, f64::from(n) * 0.1, 0.1, 1), fmi2OK);
        }
        let mut y = f64::NAN;
        assert_eq!(get_real(c, &2, 1, &mut y), fmi2OK);
        // gain 2 and u 1 are the start values the glue applied.
        assert!((y - 2.0).abs() < 1e-12, "y = {y}");
        assert_eq!(set_real(c, &1, 1, &f64::NAN), fmi2Error);
        assert_eq!(
            terminate(c),
            fmi2Error,
            "the instance is in the error state after fmi2Error"
        );
        free(c);
        free(null_mut());

        let wrong = CString::new("{wrong}").unwrap();
        let c = instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            wrong.as_ptr(),
            null(),
            &callbacks,
            0,
            0,
        );
        assert!(c.is_null());
    }
    let messages = MESSAGES.lock().unwrap().clone();
    assert!(messages
        .iter()
        .any(|(s, c, m)| *s == fmi2OK && c == "logEvents" && m == "stepped"));
    assert!(messages
        .iter()
        .any(|(s, _, m)| *s == fmi2Error && m.contains("fmi2SetReal") && m.contains("'u'")));
    assert!(messages
        .iter()
        .any(|(s, _, m)| *s == fmi2Error && m.contains("fmi2Instantiate") && m.contains("{wrong}")));
}
