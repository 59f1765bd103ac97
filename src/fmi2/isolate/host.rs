//! The child side of isolation (`railcosim unit-host`): serves one instance over the socket on stdin.

use std::io::{self, BufReader};
use std::os::fd::AsFd;
use std::os::unix::net::UnixStream;
use std::path::Path;
use std::sync::Mutex;

use crate::fmi2::fmu::Fmu;
use crate::fmi2::import_error::Fmi2Error;
use crate::fmi2::instance::{Instance, StateId};

use super::protocol::{
    read_frame, write_frame, Hello, LogLine, Payload, Request, Response, WireError, MAGIC, PROTOCOL,
};

/// The host's logger: keeps every record for the next answer.
struct Capture {
    lines: Mutex<Vec<LogLine>>,
}

impl Capture {
    fn take(&self) -> Vec<LogLine> {
        self.lines
            .lock()
            .map(|mut l| std::mem::take(&mut *l))
            .unwrap_or_default()
    }
}

impl log::Log for Capture {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::max_level()
    }

    fn log(&self, record: &log::Record) {
        if self.enabled(record.metadata()) {
            if let Ok(mut lines) = self.lines.lock() {
                lines.push(LogLine {
                    level: record.level(),
                    target: record.target().to_string(),
                    text: record.args().to_string(),
                });
            }
        }
    }

    fn flush(&self) {}
}

static CAPTURE: Capture = Capture {
    lines: Mutex::new(Vec::new()),
};

/// The unit's process (`railcosim unit-host <folder>`): opens the unpacked unit in `folder` and serves
/// one instance over the socket on stdin until it is freed or the socket closes; `log_level` is the
/// master's maximum log level.
pub fn serve(folder: &Path, log_level: log::LevelFilter) -> Result<(), String> {
    // Installing fails only if a logger exists, which this process never has.
    let _ = log::set_logger(&CAPTURE);
    log::set_max_level(log_level);
    // Ctrl-C at a terminal reaches the whole process group: the master then stops the run at the next
    // communication point and frees this unit, so the host itself ignores it.
    if let Err(e) = ctrlc::set_handler(|| {}) {
        log::warn!("unit host: Ctrl-C is not ignored: {e}");
    }
    let fd = io::stdin()
        .as_fd()
        .try_clone_to_owned()
        .map_err(|e| format!("unit host: no stdin: {e}"))?;
    let mut socket = UnixStream::from(fd);
    let mut reader = BufReader::new(
        socket
            .try_clone()
            .map_err(|e| format!("unit host: cannot clone stdin: {e}"))?,
    );
    let mut buffer = Vec::new();
    let fmu = Fmu::open(folder).map_err(|e| e.to_string());
    let hello = Hello {
        magic: MAGIC.to_string(),
        protocol: PROTOCOL,
        opened: fmu.as_ref().map(drop).map_err(Clone::clone),
    };
    write_frame(&mut socket, &mut buffer, &hello).map_err(|e| format!("unit host: {e}"))?;
    let Ok(fmu) = fmu else {
        return Ok(());
    };
    let mut instance: Option<Instance> = None;
    loop {
        let request: Request = match read_frame(&mut reader, &mut buffer) {
            Ok(request) => request,
            Err(e) if e.kind() == io::ErrorKind::UnexpectedEof => return Ok(()),
            Err(e) => return Err(format!("unit host: {e}")),
        };
        let free = matches!(request, Request::Free);
        let result = handle(&fmu, &mut instance, request);
        let response = Response {
            result,
            state: instance.as_ref().map(Instance::state),
            log: CAPTURE.take(),
        };
        write_frame(&mut socket, &mut buffer, &response).map_err(|e| format!("unit host: {e}"))?;
        if free {
            return Ok(());
        }
    }
}

fn wire(error: Fmi2Error) -> WireError {
    match error {
        Fmi2Error::Status { status, message, .. } => WireError::Status { status, message },
        Fmi2Error::State { state, .. } => WireError::State {
            state: state.to_string(),
        },
        Fmi2Error::Argument { message, .. } => WireError::Argument { message },
        e @ Fmi2Error::Process { .. } => WireError::Argument {
            message: e.to_string(),
        },
    }
}

/// Makes one call on the host's instance.
fn handle(fmu: &Fmu, slot: &mut Option<Instance>, request: Request) -> Result<Payload, WireError> {
    let done = |r: Result<(), Fmi2Error>| r.map(|()| Payload::Done).map_err(wire);
    let request = match request {
        Request::Instantiate { name, logging } => {
            if slot.is_some() {
                return Err(WireError::Argument {
                    message: "the unit host has an instance already".into(),
                });
            }
            *slot = Some(fmu.instantiate(&name, logging).map_err(wire)?);
            return Ok(Payload::Done);
        }
        Request::Free => {
            *slot = None;
            return Ok(Payload::Done);
        }
        other => other,
    };
    let Some(inst) = slot.as_mut() else {
        return Err(WireError::Argument {
            message: "the unit host has no instance".into(),
        });
    };
    match request {
        Request::SetDebugLogging { on, categories } => {
            let categories: Vec<&str> = categories.iter().map(String::as_str).collect();
            done(inst.set_debug_logging(on, &categories))
        }
        Request::SetupExperiment {
            tolerance,
            start,
            stop,
        } => done(inst.setup_experiment(tolerance, start, stop)),
        Request::EnterInitializationMode => done(inst.enter_initialization_mode()),
        Request::ExitInitializationMode => done(inst.exit_initialization_mode()),
        Request::DoStep {
            time,
            step,
            no_rollback,
        } => done(inst.do_step(time, step, no_rollback)),
        Request::Terminate => done(inst.terminate()),
        Request::Reset => done(inst.reset()),
        Request::StepStatus => inst.step_status().map(Payload::StepStatus).map_err(wire),
        Request::GetReal { vrs, n } => {
            let mut values = vec![0.0; n];
            inst.get_real(&vrs, &mut values).map_err(wire)?;
            Ok(Payload::Reals(values))
        }
        Request::GetInteger { vrs, n } => {
            let mut values = vec![0; n];
            inst.get_integer(&vrs, &mut values).map_err(wire)?;
            Ok(Payload::Integers(values))
        }
        Request::GetBoolean { vrs, n } => {
            let mut values = vec![false; n];
            inst.get_boolean(&vrs, &mut values).map_err(wire)?;
            Ok(Payload::Booleans(values))
        }
        Request::GetString { vrs } => inst.get_string(&vrs).map(Payload::Strings).map_err(wire),
        Request::SetReal { vrs, values } => done(inst.set_real(&vrs, &values)),
        Request::SetInteger { vrs, values } => done(inst.set_integer(&vrs, &values)),
        Request::SetBoolean { vrs, values } => done(inst.set_boolean(&vrs, &values)),
        Request::SetString { vrs, values } => {
            let values: Vec<&str> = values.iter().map(String::as_str).collect();
            done(inst.set_string(&vrs, &values))
        }
        Request::SaveState { reuse } => inst
            .save_state(reuse.map(StateId))
            .map(|id| Payload::Saved(id.0))
            .map_err(wire),
        Request::RestoreState { id } => done(inst.restore_state(StateId(id))),
        Request::FreeState { id } => done(inst.free_state(StateId(id))),
        Request::Instantiate { .. } | Request::Free => Err(WireError::Argument {
            message: "unreachable request".into(),
        }),
    }
}
