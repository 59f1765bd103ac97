//! The importer's logger of one instance: its callbacks, name and per-category filter.

use super::*;

/// The importer's logger with this instance's name and filter.
pub(super) struct Logger {
    pub(super) callbacks: fmi2CallbackFunctions,
    pub(super) name: CString,
    pub(super) categories: Vec<(String, CString)>,
    pub(super) enabled: Vec<bool>,
    /// Where `logCalls` is among the categories (asked at every call, by [`Logger::trace`]).
    calls: Option<usize>,
}

// SAFETY: the callbacks and the environment pointer belong to the importer, which by FMI rules
// never calls into one instance from two threads at once; we only hand the pointer back to it.
unsafe impl Send for Logger {}

impl Logger {
    pub(super) fn new(
        callbacks: fmi2CallbackFunctions,
        name: CString,
        categories: &[String],
        on: bool,
    ) -> Self {
        let categories: Vec<_> = categories
            .iter()
            .map(|c| (c.clone(), CString::new(c.as_str()).unwrap_or_default()))
            .collect();
        let enabled = vec![on; categories.len()];
        let calls = categories.iter().position(|(n, _)| n == CATEGORY_CALLS);
        Self {
            callbacks,
            name,
            categories,
            enabled,
            calls,
        }
    }

    pub(super) fn position(&self, category: &str) -> Option<usize> {
        self.categories.iter().position(|(n, _)| n == category)
    }

    pub(super) fn status_category(status: fmi2Status) -> &'static str {
        match status {
            fmi2OK => CATEGORY_EVENTS,
            fmi2Warning | fmi2Discard => CATEGORY_WARNING,
            fmi2Error => CATEGORY_ERROR,
            _ => CATEGORY_FATAL,
        }
    }

    /// Send a message; errors always pass, others only if their category is enabled (or `force`).
    pub(super) fn emit(&self, status: fmi2Status, category: &str, message: &str, force: bool) {
        let Some(logger) = self.callbacks.logger else {
            return;
        };
        let idx = self
            .position(category)
            .or_else(|| self.position(Self::status_category(status)));
        let Some(idx) = idx else { return };
        let pass = force || status >= fmi2Error || self.enabled.get(idx).copied().unwrap_or(false);
        if !pass {
            return;
        }
        let text = CString::new(message.replace('\0', "\\0")).unwrap_or_default();
        let Some((_, cat)) = self.categories.get(idx) else {
            return;
        };
        // SAFETY: the logger is the importer's; all strings are NUL-terminated and live across the call.
        unsafe {
            logger(
                self.callbacks.componentEnvironment,
                self.name.as_ptr(),
                status,
                cat.as_ptr(),
                c"%s".as_ptr(),
                text.as_ptr(),
            );
        }
    }

    /// The outcome message of a call (always logged).
    pub(super) fn report(&self, status: fmi2Status, message: &str) {
        self.emit(status, Self::status_category(status), message, true);
    }

    /// A trace of an FMI call in `logCalls` (built only when that category is on).
    pub(super) fn trace(&self, message: impl FnOnce() -> String) {
        let on = self.calls.and_then(|i| self.enabled.get(i).copied());
        if on == Some(true) {
            self.emit(fmi2OK, CATEGORY_CALLS, &message(), false);
        }
    }
}

impl Log for Logger {
    fn log(&self, severity: Severity, category: &str, message: &str) {
        let status = match severity {
            Severity::Info => fmi2OK,
            Severity::Warning => fmi2Warning,
            Severity::Error => fmi2Error,
        };
        self.emit(status, category, message, false);
    }
}
