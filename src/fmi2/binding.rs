//! The FMI 2.0 C API of one unit's shared library: its C types and all 34 `fmi2*` functions, bound
//! with libloading.
#![allow(non_camel_case_types, non_snake_case)]

use std::ffi::c_char;
use std::path::{Path, PathBuf};

use libloading::Library;

use super::import_error::ImportError;

pub use fmi2_export::types::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2ComponentEnvironment, fmi2FMUstate,
    fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2String, fmi2Type, fmi2ValueReference,
};

/// `fmi2CoSimulation`.
pub const FMI2_CO_SIMULATION: fmi2Type = fmi2_export::types::fmi2CoSimulation;
/// `fmi2True`.
pub const FMI2_TRUE: fmi2Boolean = fmi2_export::types::fmi2True;
/// `fmi2False`.
pub const FMI2_FALSE: fmi2Boolean = fmi2_export::types::fmi2False;

/// The variadic logger as the FMU sees it (the function itself, not the nullable field type).
pub type fmi2CallbackLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);

type GetTypesPlatform = unsafe extern "C" fn() -> *const c_char;
type SetDebugLogging =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type FreeInstance = unsafe extern "C" fn(fmi2Component);
type SetupExperiment =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status;
type Plain = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type GetReal =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Real) -> fmi2Status;
type GetInteger =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Integer) -> fmi2Status;
type GetBoolean =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2Boolean) -> fmi2Status;
type GetString =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *mut fmi2String) -> fmi2Status;
type SetReal =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Real) -> fmi2Status;
type SetInteger =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Integer) -> fmi2Status;
type SetBoolean =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2Boolean) -> fmi2Status;
type SetString =
    unsafe extern "C" fn(fmi2Component, *const fmi2ValueReference, usize, *const fmi2String) -> fmi2Status;
type GetFmuState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type SetFmuState = unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
type FreeFmuState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type SerializedSize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
type Serialize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
type Deserialize =
    unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
type DirectionalDerivative = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
    *mut fmi2Real,
) -> fmi2Status;
type InputDerivatives = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *const fmi2Real,
) -> fmi2Status;
type OutputDerivatives = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
    *mut fmi2Real,
) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
type GetStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
type GetRealStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
type GetIntegerStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status;
type GetBooleanStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
type GetStringStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status;

/// The loaded library and every `fmi2*` function of the FMI 2.0 co-simulation API.
///
/// The function pointers stay valid as long as this value (which owns the library) lives.
pub struct Binding {
    /// The shared library's path.
    pub path: PathBuf,
    /// `fmi2GetTypesPlatform`.
    pub get_types_platform: GetTypesPlatform,
    /// `fmi2GetVersion`.
    pub get_version: GetTypesPlatform,
    /// `fmi2SetDebugLogging`.
    pub set_debug_logging: SetDebugLogging,
    /// `fmi2Instantiate`.
    pub instantiate: Instantiate,
    /// `fmi2FreeInstance`.
    pub free_instance: FreeInstance,
    /// `fmi2SetupExperiment`.
    pub setup_experiment: SetupExperiment,
    /// `fmi2EnterInitializationMode`.
    pub enter_initialization_mode: Plain,
    /// `fmi2ExitInitializationMode`.
    pub exit_initialization_mode: Plain,
    /// `fmi2Terminate`.
    pub terminate: Plain,
    /// `fmi2Reset`.
    pub reset: Plain,
    /// `fmi2GetReal`.
    pub get_real: GetReal,
    /// `fmi2GetInteger`.
    pub get_integer: GetInteger,
    /// `fmi2GetBoolean`.
    pub get_boolean: GetBoolean,
    /// `fmi2GetString`.
    pub get_string: GetString,
    /// `fmi2SetReal`.
    pub set_real: SetReal,
    /// `fmi2SetInteger`.
    pub set_integer: SetInteger,
    /// `fmi2SetBoolean`.
    pub set_boolean: SetBoolean,
    /// `fmi2SetString`.
    pub set_string: SetString,
    /// `fmi2GetFMUstate`.
    pub get_fmu_state: GetFmuState,
    /// `fmi2SetFMUstate`.
    pub set_fmu_state: SetFmuState,
    /// `fmi2FreeFMUstate`.
    pub free_fmu_state: FreeFmuState,
    /// `fmi2SerializedFMUstateSize`.
    pub serialized_fmu_state_size: SerializedSize,
    /// `fmi2SerializeFMUstate`.
    pub serialize_fmu_state: Serialize,
    /// `fmi2DeSerializeFMUstate`.
    pub deserialize_fmu_state: Deserialize,
    /// `fmi2GetDirectionalDerivative`.
    pub get_directional_derivative: DirectionalDerivative,
    /// `fmi2SetRealInputDerivatives`.
    pub set_real_input_derivatives: InputDerivatives,
    /// `fmi2GetRealOutputDerivatives`.
    pub get_real_output_derivatives: OutputDerivatives,
    /// `fmi2DoStep`.
    pub do_step: DoStep,
    /// `fmi2CancelStep`.
    pub cancel_step: Plain,
    /// `fmi2GetStatus`.
    pub get_status: GetStatus,
    /// `fmi2GetRealStatus`.
    pub get_real_status: GetRealStatus,
    /// `fmi2GetIntegerStatus`.
    pub get_integer_status: GetIntegerStatus,
    /// `fmi2GetBooleanStatus`.
    pub get_boolean_status: GetBooleanStatus,
    /// `fmi2GetStringStatus`.
    pub get_string_status: GetStringStatus,
    // Last, so that it is dropped after nothing else can use the pointers above.
    _library: Library,
}

impl std::fmt::Debug for Binding {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Binding")
            .field("path", &self.path)
            .finish_non_exhaustive()
    }
}

/// One symbol, copied out of the library as a plain function pointer.
///
/// # Safety
/// `T` must be the function type the symbol has in the FMI 2.0 headers.
unsafe fn symbol<T: Copy>(library: &Library, path: &Path, name: &'static str) -> Result<T, ImportError> {
    let mut bytes = name.as_bytes().to_vec();
    bytes.push(0);
    library
        .get::<T>(&bytes)
        .map(|s| *s)
        .map_err(|source| ImportError::MissingSymbol {
            library: path.to_path_buf(),
            symbol: name,
            source,
        })
}

impl Binding {
    /// Loads the shared library at `path` and binds every `fmi2*` function; fails naming the first
    /// missing symbol.
    pub fn load(path: &Path) -> Result<Binding, ImportError> {
        // SAFETY: loading runs the library's initialisers; an FMU binary is trusted code the user chose
        // to run. The symbol types are those of the FMI 2.0 headers.
        unsafe {
            let library = Library::new(path).map_err(|source| ImportError::Library {
                library: path.to_path_buf(),
                source,
            })?;
            let l = &library;
            Ok(Binding {
                path: path.to_path_buf(),
                get_types_platform: symbol(l, path, "fmi2GetTypesPlatform")?,
                get_version: symbol(l, path, "fmi2GetVersion")?,
                set_debug_logging: symbol(l, path, "fmi2SetDebugLogging")?,
                instantiate: symbol(l, path, "fmi2Instantiate")?,
                free_instance: symbol(l, path, "fmi2FreeInstance")?,
                setup_experiment: symbol(l, path, "fmi2SetupExperiment")?,
                enter_initialization_mode: symbol(l, path, "fmi2EnterInitializationMode")?,
                exit_initialization_mode: symbol(l, path, "fmi2ExitInitializationMode")?,
                terminate: symbol(l, path, "fmi2Terminate")?,
                reset: symbol(l, path, "fmi2Reset")?,
                get_real: symbol(l, path, "fmi2GetReal")?,
                get_integer: symbol(l, path, "fmi2GetInteger")?,
                get_boolean: symbol(l, path, "fmi2GetBoolean")?,
                get_string: symbol(l, path, "fmi2GetString")?,
                set_real: symbol(l, path, "fmi2SetReal")?,
                set_integer: symbol(l, path, "fmi2SetInteger")?,
                set_boolean: symbol(l, path, "fmi2SetBoolean")?,
                set_string: symbol(l, path, "fmi2SetString")?,
                get_fmu_state: symbol(l, path, "fmi2GetFMUstate")?,
                set_fmu_state: symbol(l, path, "fmi2SetFMUstate")?,
                free_fmu_state: symbol(l, path, "fmi2FreeFMUstate")?,
                serialized_fmu_state_size: symbol(l, path, "fmi2SerializedFMUstateSize")?,
                serialize_fmu_state: symbol(l, path, "fmi2SerializeFMUstate")?,
                deserialize_fmu_state: symbol(l, path, "fmi2DeSerializeFMUstate")?,
                get_directional_derivative: symbol(l, path, "fmi2GetDirectionalDerivative")?,
                set_real_input_derivatives: symbol(l, path, "fmi2SetRealInputDerivatives")?,
                get_real_output_derivatives: symbol(l, path, "fmi2GetRealOutputDerivatives")?,
                do_step: symbol(l, path, "fmi2DoStep")?,
                cancel_step: symbol(l, path, "fmi2CancelStep")?,
                get_status: symbol(l, path, "fmi2GetStatus")?,
                get_real_status: symbol(l, path, "fmi2GetRealStatus")?,
                get_integer_status: symbol(l, path, "fmi2GetIntegerStatus")?,
                get_boolean_status: symbol(l, path, "fmi2GetBooleanStatus")?,
                get_string_status: symbol(l, path, "fmi2GetStringStatus")?,
                _library: library,
            })
        }
    }

    /// `fmi2GetVersion()`, e.g. "2.0".
    pub fn version(&self) -> String {
        // SAFETY: the function returns a static NUL-terminated string (or NULL from a broken unit).
        unsafe { c_text((self.get_version)()) }
    }

    /// `fmi2GetTypesPlatform()`, "default" for standard units.
    pub fn types_platform(&self) -> String {
        // SAFETY: as for `version`.
        unsafe { c_text((self.get_types_platform)()) }
    }
}

/// A C string as Rust text (empty for NULL).
///
/// # Safety
/// `p` is NULL or a valid NUL-terminated string.
pub(crate) unsafe fn c_text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        std::ffi::CStr::from_ptr(p).to_string_lossy().into_owned()
    }
}
