//! How a unit's process ended, in words: the status it exited with or the signal that killed it.

use std::io;
use std::os::unix::process::ExitStatusExt;
use std::process::ExitStatus;

/// How a process ended, as the error message says it.
pub(super) fn describe(status: &io::Result<ExitStatus>) -> String {
    match status {
        Ok(status) => match (status.code(), status.signal()) {
            (Some(code), _) => format!("exited with status {code}"),
            (None, Some(signal)) => format!(
                "killed by signal {signal} ({}{})",
                signal_name(signal),
                if status.core_dumped() { ", core dumped" } else { "" }
            ),
            (None, None) => format!("ended ({status})"),
        },
        Err(e) => format!("ended, its exit status is unknown ({e})"),
    }
}

/// The names of the signals a crashing or killed unit ends with (POSIX numbers as on Linux).
fn signal_name(signal: i32) -> &'static str {
    match signal {
        1 => "SIGHUP",
        2 => "SIGINT",
        3 => "SIGQUIT",
        4 => "SIGILL",
        5 => "SIGTRAP",
        6 => "SIGABRT",
        7 => "SIGBUS",
        8 => "SIGFPE",
        9 => "SIGKILL",
        11 => "SIGSEGV",
        13 => "SIGPIPE",
        14 => "SIGALRM",
        15 => "SIGTERM",
        24 => "SIGXCPU",
        25 => "SIGXFSZ",
        31 => "SIGSYS",
        _ => "signal",
    }
}
