//! Shared by the windshield's FMI tests: the built shared library, a C-ABI driver and a logger.
#![allow(dead_code, clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;

use fmi2_export::glue::*;
use fmi2_export::Unit;
use libloading::Library;

/// The cdylib in this test binary's profile folder, built once per test binary (`cargo test` of
/// this package alone does not put it there; `cargo build` is a no-op when it is current).
pub fn library_path() -> PathBuf {
    static BUILT: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    BUILT
        .get_or_init(|| {
            let exe = std::env::current_exe().unwrap();
            let profile_dir = exe.parent().and_then(|deps| deps.parent()).unwrap();
            let target_dir = profile_dir.parent().unwrap();
            let mut cargo =
                std::process::Command::new(std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into()));
            cargo
                .args(["build", "-p", "windshield", "--lib"])
                .env("CARGO_TARGET_DIR", target_dir)
                .current_dir(env!("CARGO_MANIFEST_DIR"));
            if profile_dir.file_name().is_some_and(|n| n == "release") {
                cargo.arg("--release");
            }
            assert!(
                cargo.status().unwrap().success(),
                "cargo build -p windshield failed"
            );
            profile_dir.join(format!(
                "{}windshield{}",
                std::env::consts::DLL_PREFIX,
                std::env::consts::DLL_SUFFIX
            ))
        })
        .clone()
}

/// The crate's resources folder.
pub fn resources() -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/resources"))
}

/// Messages the FMU logged: (instance, status, category, message).
pub static MESSAGES: Mutex<Vec<(String, c_int, String, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    _env: *mut c_void,
    name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    message: *const c_char,
) {
    assert_eq!(
        CStr::from_ptr(format).to_str(),
        Ok("%s"),
        "the message must not be the format"
    );
    let text = |p: *const c_char| {
        if p.is_null() {
            String::from("<null>")
        } else {
            CStr::from_ptr(p).to_string_lossy().into_owned()
        }
    };
    MESSAGES
        .lock()
        .unwrap()
        .push((text(name), status, text(category), text(message)));
}

type Fixed =
    unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);
type Variadic = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, ...);

/// Callbacks with our logger. Test-only: a non-variadic function called through the variadic
/// logger type (same registers for these pointer/int arguments on x86_64 SysV and aarch64 Linux).
pub fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        logger: Some(unsafe { std::mem::transmute::<Fixed, Variadic>(logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

/// Messages logged by `instance` that contain `needle`.
pub fn logged(instance: &str, needle: &str) -> bool {
    MESSAGES
        .lock()
        .unwrap()
        .iter()
        .any(|(i, _, _, m)| i == instance && m.contains(needle))
}

/// The exported functions of the windshield library.
pub struct Fmu {
    lib: Library,
}

macro_rules! sym {
    ($self:ident, $name:literal, $ty:ty) => {
        unsafe { *$self.lib.get::<$ty>($name).unwrap() }
    };
}

impl Fmu {
    /// Load the library.
    pub fn load() -> Self {
        let path = library_path();
        let lib =
            unsafe { Library::new(&path) }.unwrap_or_else(|e| panic!("loading {}: {e}", path.display()));
        Self { lib }
    }

    /// fmi2Instantiate with the model's GUID and the given resource URI.
    pub fn instantiate(&self, name: &str, resource_uri: Option<&str>) -> fmi2Component {
        let f = sym!(
            self,
            b"fmi2Instantiate",
            unsafe extern "C" fn(
                fmi2String,
                fmi2Type,
                fmi2String,
                fmi2String,
                *const fmi2CallbackFunctions,
                fmi2Boolean,
                fmi2Boolean,
            ) -> fmi2Component
        );
        let name = CString::new(name).unwrap();
        let guid = CString::new(fmi2_export::guid(&windshield::Windshield::model_info())).unwrap();
        let uri = resource_uri.map(|u| CString::new(u).unwrap());
        let cb = Box::leak(Box::new(callbacks()));
        unsafe {
            f(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
                cb,
                0,
                1,
            )
        }
    }

    /// fmi2SetupExperiment(start, no tolerance, no stop).
    pub fn setup(&self, c: fmi2Component, start: f64) -> fmi2Status {
        let f = sym!(
            self,
            b"fmi2SetupExperiment",
            unsafe extern "C" fn(fmi2Component, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status
        );
        unsafe { f(c, 0, 0.0, start, 0, 0.0) }
    }

    /// A function taking only the component.
    pub fn call(&self, name: &str, c: fmi2Component) -> fmi2Status {
        let f = unsafe {
            *self
                .lib
                .get::<unsafe extern "C" fn(fmi2Component) -> fmi2Status>(name.as_bytes())
                .unwrap()
        };
        unsafe { f(c) }
    }

    /// fmi2SetReal.
    pub fn set_real(&self, c: fmi2Component, vr: &[u32], v: &[f64]) -> fmi2Status {
        let f = sym!(
            self,
            b"fmi2SetReal",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *const f64) -> fmi2Status
        );
        unsafe { f(c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    /// fmi2GetReal.
    pub fn get_real(&self, c: fmi2Component, vr: &[u32]) -> (fmi2Status, Vec<f64>) {
        let f = sym!(
            self,
            b"fmi2GetReal",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *mut f64) -> fmi2Status
        );
        let mut out = vec![f64::NAN; vr.len()];
        let s = unsafe { f(c, vr.as_ptr(), vr.len(), out.as_mut_ptr()) };
        (s, out)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&self, c: fmi2Component, vr: &[u32], v: &[i32]) -> fmi2Status {
        let f = sym!(
            self,
            b"fmi2SetInteger",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *const i32) -> fmi2Status
        );
        unsafe { f(c, vr.as_ptr(), vr.len(), v.as_ptr()) }
    }

    /// fmi2SetString.
    pub fn set_string(&self, c: fmi2Component, vr: u32, v: &str) -> fmi2Status {
        let f = sym!(
            self,
            b"fmi2SetString",
            unsafe extern "C" fn(fmi2Component, *const u32, usize, *const fmi2String) -> fmi2Status
        );
        let s = CString::new(v).unwrap();
        let p = s.as_ptr();
        unsafe { f(c, &vr, 1, &p) }
    }

    /// fmi2DoStep.
    pub fn do_step(&self, c: fmi2Component, t: f64, h: f64) -> fmi2Status {
        let f = sym!(
            self,
            b"fmi2DoStep",
            unsafe extern "C" fn(fmi2Component, f64, f64, fmi2Boolean) -> fmi2Status
        );
        unsafe { f(c, t, h, 1) }
    }

    /// fmi2GetFMUstate into a new state.
    pub fn get_state(&self, c: fmi2Component) -> (fmi2Status, fmi2FMUstate) {
        let f = sym!(
            self,
            b"fmi2GetFMUstate",
            unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status
        );
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let r = unsafe { f(c, &mut s) };
        (r, s)
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&self, c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
        let f = sym!(
            self,
            b"fmi2SetFMUstate",
            unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status
        );
        unsafe { f(c, s) }
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&self, c: fmi2Component, mut s: fmi2FMUstate) -> fmi2Status {
        let f = sym!(
            self,
            b"fmi2FreeFMUstate",
            unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status
        );
        unsafe { f(c, &mut s) }
    }

    /// Serialise a state to bytes.
    pub fn serialize(&self, c: fmi2Component, s: fmi2FMUstate) -> Vec<u8> {
        let size_f = sym!(
            self,
            b"fmi2SerializedFMUstateSize",
            unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status
        );
        let ser = sym!(
            self,
            b"fmi2SerializeFMUstate",
            unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut u8, usize) -> fmi2Status
        );
        let mut n = 0usize;
        assert_eq!(unsafe { size_f(c, s, &mut n) }, fmi2OK);
        let mut buf = vec![0u8; n];
        assert_eq!(unsafe { ser(c, s, buf.as_mut_ptr(), n) }, fmi2OK);
        buf
    }

    /// Deserialise bytes into a new state.
    pub fn deserialize(&self, c: fmi2Component, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
        let de = sym!(
            self,
            b"fmi2DeSerializeFMUstate",
            unsafe extern "C" fn(fmi2Component, *const u8, usize, *mut fmi2FMUstate) -> fmi2Status
        );
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let r = unsafe { de(c, bytes.as_ptr(), bytes.len(), &mut s) };
        (r, s)
    }

    /// fmi2FreeInstance.
    pub fn free(&self, c: fmi2Component) {
        let f = sym!(self, b"fmi2FreeInstance", unsafe extern "C" fn(fmi2Component));
        unsafe { f(c) }
    }
}

/// `file://` URI of a folder, percent-encoding spaces and '%'.
pub fn file_uri(path: &std::path::Path) -> String {
    let s = path.display().to_string().replace('%', "%25").replace(' ', "%20");
    format!("file://{s}/")
}
