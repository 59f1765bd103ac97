//! Process isolation (`railcosim run --isolate`): every instance runs in a child process of its own,
//! `railcosim unit-host <unit folder>`, so a unit that segfaults, aborts or exits cannot take the
//! master down; the call that found the process gone fails with [`Fmi2Error::Process`] saying which
//! unit died, in which call and how.
//!
//! The parent ([`Remote`], behind [`Instance`]) and the child ([`serve`]) talk over a Unix socket pair
//! that is the child's stdin (its stdout goes to the master's stderr, so a unit that prints cannot
//! corrupt the protocol): frames of a little-endian `u32` length and a postcard message. Each request
//! mirrors one [`Instance`] call; the child makes it on an ordinary in-process [`Instance`] and answers
//! with the result, its FMI state and every log record the call produced, which the parent logs
//! again, so messages and errors read exactly as without isolation.
//!
//! [`Fmi2Error::Process`]: super::Fmi2Error::Process
//! [`Instance`]: super::Instance

use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

mod exit;
mod host;
mod protocol;
mod remote;

pub use host::serve;
pub(crate) use remote::Remote;

/// The environment variable naming the program that hosts units (default: the running executable).
pub const HOST_ENV: &str = "RAILCOSIM_UNIT_HOST";

/// The hidden `railcosim` subcommand that hosts one unit.
pub const HOST_SUBCOMMAND: &str = "unit-host";

/// The limit on one call's answer, ms (0: none).
static CALL_TIMEOUT_MS: AtomicU64 = AtomicU64::new(0);

/// Sets how long the master waits for an isolated unit's answer to one call before it kills the
/// unit's process and fails the call (`None`, the default: no limit). Applies to units started later.
pub fn set_call_timeout(timeout: Option<Duration>) {
    let ms = timeout.map_or(0, |t| u64::try_from(t.as_millis()).unwrap_or(u64::MAX).max(1));
    CALL_TIMEOUT_MS.store(ms, Ordering::Relaxed);
}

fn call_timeout() -> Option<Duration> {
    match CALL_TIMEOUT_MS.load(Ordering::Relaxed) {
        0 => None,
        ms => Some(Duration::from_millis(ms)),
    }
}
