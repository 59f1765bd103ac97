//! The callbacks the master gives every instance: the logger (C formats, Rust routes the message to the
//! `log` crate under the instance's name and keeps its recent errors) and calloc/free.

use std::collections::VecDeque;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

use super::binding::{fmi2CallbackFunctions, fmi2CallbackLogger};
use super::import_error::Status;

extern "C" {
    /// The variadic logger in `logger.c`: formats and calls `LogContext::sink`.
    fn railcosim_fmi2_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
    fn calloc(count: usize, size: usize) -> *mut c_void;
    fn free(pointer: *mut c_void);
}

/// How many recent warning/error messages an instance keeps for its errors.
const KEPT_MESSAGES: usize = 16;

/// The component environment of one instance. `logger.c` reads the first field, so it stays first.
#[repr(C)]
pub(crate) struct LogContext {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    /// The instance name, as the master knows it.
    pub name: String,
    pending: AtomicBool,
    recent: Mutex<VecDeque<String>>,
}

impl LogContext {
    /// A fresh context for the instance `name`.
    pub fn new(name: &str) -> Box<LogContext> {
        Box::new(LogContext {
            sink: rust_sink,
            name: name.to_string(),
            pending: AtomicBool::new(false),
            recent: Mutex::new(VecDeque::new()),
        })
    }

    /// Forget the messages kept so far (called before each FMI call).
    pub fn clear(&self) {
        if self.pending.swap(false, Ordering::AcqRel) {
            if let Ok(mut recent) = self.recent.lock() {
                recent.clear();
            }
        }
    }

    /// The warning/error messages logged since the last [`LogContext::clear`], joined with "; ".
    pub fn take(&self) -> String {
        self.pending.store(false, Ordering::Release);
        match self.recent.lock() {
            Ok(mut recent) => {
                let all: Vec<String> = recent.drain(..).collect();
                all.join("; ")
            }
            Err(_) => String::new(),
        }
    }

    fn keep(&self, message: String) {
        if let Ok(mut recent) = self.recent.lock() {
            if recent.len() == KEPT_MESSAGES {
                recent.pop_front();
            }
            recent.push_back(message);
            self.pending.store(true, Ordering::Release);
        }
    }

    /// The callback table for `fmi2Instantiate`, pointing back at this context.
    pub fn callbacks(&self) -> fmi2CallbackFunctions {
        // SAFETY (of the transmute): the C function has exactly the variadic signature of
        // fmi2CallbackLogger; only the Rust declaration's spelling differs.
        let logger: fmi2CallbackLogger = railcosim_fmi2_logger;
        fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: Some(alloc_zeroed),
            freeMemory: Some(free_memory),
            stepFinished: None,
            componentEnvironment: std::ptr::from_ref(self).cast_mut().cast(),
        }
    }
}

unsafe extern "C" fn alloc_zeroed(count: usize, size: usize) -> *mut c_void {
    // SAFETY: plain C calloc.
    unsafe { calloc(count, size) }
}

unsafe extern "C" fn free_memory(pointer: *mut c_void) {
    // SAFETY: the pointer came from `alloc_zeroed` (or is NULL), as the standard requires.
    unsafe { free(pointer) }
}

/// Receives one formatted message from `logger.c`.
unsafe extern "C" fn rust_sink(
    env: *mut c_void,
    instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let text = |p: *const c_char| {
        if p.is_null() {
            String::new()
        } else {
            // SAFETY: the unit passes NUL-terminated strings (or NULL).
            unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
        }
    };
    let status = Status::from_c(status);
    let category = text(category);
    let message = text(message);
    // SAFETY: `env` is the LogContext we passed to fmi2Instantiate, alive until after fmi2FreeInstance.
    let context = unsafe { env.cast::<LogContext>().as_ref() };
    let name = match context {
        Some(c) => c.name.clone(),
        None => text(instance),
    };
    // Error messages travel with the failing call's `Fmi2Error` (the user sees them there, once);
    // the log shows them only when asked for (-v).
    let level = match status {
        Status::Ok | Status::Pending => log::Level::Debug,
        Status::Warning => log::Level::Warn,
        Status::Discard | Status::Error | Status::Fatal => log::Level::Info,
    };
    log::log!(target: "fmu", level, "[{name}] {category}: {message}");
    if status >= Status::Warning {
        if let Some(context) = context {
            context.keep(message);
        }
    }
}
