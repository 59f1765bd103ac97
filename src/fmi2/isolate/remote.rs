//! The parent side of isolation: an instance whose calls are made in the unit's own child process.

use std::io::{self, BufReader};
use std::os::fd::OwnedFd;
use std::os::unix::net::UnixStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::fmi2::description::ModelDescription;
use crate::fmi2::fmu::Fmu;
use crate::fmi2::import_error::Fmi2Error;
use crate::fmi2::instance::{Instance, State, StateId, StepStatus, INPUTS_SET_STATE};

use super::exit::describe;
use super::protocol::{
    read_frame, write_frame, Hello, LogLine, Payload, Request, Response, WireError, MAGIC, PROTOCOL,
};
use super::{call_timeout, HOST_ENV, HOST_SUBCOMMAND};

/// How long `Drop` waits for a unit's process to terminate and free its instance.
const FREE_TIMEOUT: Duration = Duration::from_secs(10);

/// How long the parent waits for a process that closed its socket to exit before killing it.
const EXIT_GRACE: Duration = Duration::from_secs(5);

/// The static name of a state as the child's [`Fmi2Error::State`] spelled it.
fn state_name(text: &str) -> &'static str {
    State::ALL
        .iter()
        .map(|s| s.name())
        .chain([INPUTS_SET_STATE])
        .find(|name| *name == text)
        .unwrap_or("unknown")
}

/// The parent side: one instance running in a child process.
pub(crate) struct Remote {
    name: String,
    description: Arc<ModelDescription>,
    state: State,
    pid: u32,
    child: Child,
    socket: UnixStream,
    /// The same socket, buffered for reading (a frame usually arrives in one read).
    reader: BufReader<UnixStream>,
    buffer: Vec<u8>,
    /// The process has ended (and was waited for): no further calls.
    dead: bool,
    // Kept alive until the child has exited: it uses the unpacked folder.
    _fmu: Fmu,
}

impl Fmu {
    /// Instantiates the unit as co-simulation slave `name` in a child process of its own (the
    /// program named by `RAILCOSIM_UNIT_HOST`, else the running executable, as `unit-host <folder>`).
    pub fn instantiate_isolated(&self, name: &str, logging: bool) -> Result<Instance, Fmi2Error> {
        const F: &str = "fmi2Instantiate";
        let not_started = |message: String| Fmi2Error::Process {
            instance: name.to_string(),
            function: F,
            pid: None,
            message,
        };
        let host = match std::env::var_os(HOST_ENV) {
            Some(p) if !p.is_empty() => PathBuf::from(p),
            _ => std::env::current_exe()
                .map_err(|e| not_started(format!("could not be started: no path to this program: {e}")))?,
        };
        let (ours, theirs) = UnixStream::pair()
            .map_err(|e| not_started(format!("could not be started: no socket pair: {e}")))?;
        let child = Command::new(&host)
            .arg(HOST_SUBCOMMAND)
            .arg(self.root())
            .arg("--log-level")
            .arg(log::max_level().to_string())
            .stdin(Stdio::from(OwnedFd::from(theirs)))
            .stdout(Stdio::from(io::stderr()))
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| {
                not_started(format!(
                    "could not be started ({} {HOST_SUBCOMMAND}): {e}",
                    host.display()
                ))
            })?;
        let reader = match ours.try_clone() {
            Ok(clone) => BufReader::new(clone),
            Err(e) => {
                let mut child = child;
                let _ = child.kill();
                let _ = child.wait();
                return Err(not_started(format!(
                    "could not be started: cannot clone its socket: {e}"
                )));
            }
        };
        let mut remote = Remote {
            name: name.to_string(),
            description: self.description_arc(),
            state: State::Instantiated,
            pid: child.id(),
            child,
            socket: ours,
            reader,
            buffer: Vec::new(),
            dead: false,
            _fmu: self.clone(),
        };
        if let Err(e) = remote.socket.set_read_timeout(call_timeout()) {
            return Err(remote.fail(F, &format!("could not be given a timeout ({e}) and was killed")));
        }
        remote.handshake(&host)?;
        let request = Request::Instantiate {
            name: name.to_string(),
            logging,
        };
        match remote.call(F, &request)? {
            Payload::Done => Ok(Instance::remote(remote)),
            _ => Err(remote.unexpected(F)),
        }
    }
}

impl Remote {
    pub(crate) fn name(&self) -> &str {
        &self.name
    }

    pub(crate) fn state(&self) -> State {
        self.state
    }

    pub(crate) fn description(&self) -> &ModelDescription {
        &self.description
    }

    pub(crate) fn pid(&self) -> u32 {
        self.pid
    }

    fn process_error(&self, function: &'static str, message: String) -> Fmi2Error {
        Fmi2Error::Process {
            instance: self.name.clone(),
            function,
            pid: Some(self.pid),
            message,
        }
    }

    /// Reads the host's first frame: it is a unit host of this protocol and has opened the unit.
    fn handshake(&mut self, host: &Path) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2Instantiate";
        let hello: Hello = match read_frame(&mut self.reader, &mut self.buffer) {
            Ok(hello) => hello,
            Err(e) => {
                let mut error = self.died(F, &e);
                if let Fmi2Error::Process { message, .. } = &mut error {
                    if message.contains("killed by signal") {
                        message.push_str(" while opening the unit (before it said hello)");
                    } else {
                        message.push_str(&format!(
                            " before it said hello (is {} a railcosim binary? {HOST_ENV} names the unit host)",
                            host.display()
                        ));
                    }
                }
                return Err(error);
            }
        };
        if hello.magic != MAGIC || hello.protocol != PROTOCOL {
            return Err(self.fail(
                F,
                &format!(
                    "is not a unit host of protocol {PROTOCOL} ({} answered \"{}\" {}) and was killed",
                    host.display(),
                    hello.magic,
                    hello.protocol
                ),
            ));
        }
        if let Err(why) = hello.opened {
            self.dead = true;
            self.state = State::Fatal;
            let _ = self.reap();
            return Err(self.process_error(F, format!("could not open the unit in its process: {why}")));
        }
        Ok(())
    }

    /// Kills and waits for the process; the error says `message`.
    fn fail(&mut self, function: &'static str, message: &str) -> Fmi2Error {
        self.dead = true;
        self.state = State::Fatal;
        let _ = self.child.kill();
        let _ = self.child.wait();
        self.process_error(function, message.to_string())
    }

    fn unexpected(&mut self, function: &'static str) -> Fmi2Error {
        self.fail(
            function,
            &format!("answered {function} with a reply of another call and was killed"),
        )
    }

    /// Waits for the process (which has closed its socket) to exit, killing it after a grace time.
    fn reap(&mut self) -> io::Result<ExitStatus> {
        let deadline = Instant::now() + EXIT_GRACE;
        loop {
            if let Some(status) = self.child.try_wait()? {
                return Ok(status);
            }
            if Instant::now() >= deadline {
                let _ = self.child.kill();
                return self.child.wait();
            }
            std::thread::sleep(Duration::from_millis(1));
        }
    }

    /// The call could not be made or answered: the process has died, hangs or talks nonsense.
    fn died(&mut self, function: &'static str, cause: &io::Error) -> Fmi2Error {
        match cause.kind() {
            io::ErrorKind::WouldBlock | io::ErrorKind::TimedOut => {
                let limit = call_timeout().map_or(0.0, |t| t.as_secs_f64());
                self.fail(
                    function,
                    &format!("did not answer {function} within {limit} s and was killed"),
                )
            }
            io::ErrorKind::InvalidData => self.fail(
                function,
                &format!("sent an unreadable answer to {function} ({cause}) and was killed"),
            ),
            _ => {
                self.dead = true;
                self.state = State::Fatal;
                let _ = self.socket.shutdown(std::net::Shutdown::Both);
                let status = self.reap();
                self.process_error(function, format!("died in {function}: {}", describe(&status)))
            }
        }
    }

    /// Sends one request and waits for its answer; replays the call's log records here.
    fn call(&mut self, function: &'static str, request: &Request) -> Result<Payload, Fmi2Error> {
        if self.dead {
            return Err(Fmi2Error::State {
                instance: self.name.clone(),
                function,
                state: "fatal (the unit's process has ended)",
            });
        }
        if let Err(e) = write_frame(&mut self.socket, &mut self.buffer, request) {
            return Err(self.died(function, &e));
        }
        let response: Response = match read_frame(&mut self.reader, &mut self.buffer) {
            Ok(response) => response,
            Err(e) => return Err(self.died(function, &e)),
        };
        replay(&response.log);
        if let Some(state) = response.state {
            self.state = state;
        }
        response.result.map_err(|e| match e {
            WireError::Status { status, message } => Fmi2Error::Status {
                instance: self.name.clone(),
                function,
                status,
                message,
            },
            WireError::State { state } => Fmi2Error::State {
                instance: self.name.clone(),
                function,
                state: state_name(&state),
            },
            WireError::Argument { message } => Fmi2Error::Argument {
                instance: self.name.clone(),
                function,
                message,
            },
        })
    }

    fn call_done(&mut self, function: &'static str, request: &Request) -> Result<(), Fmi2Error> {
        match self.call(function, request)? {
            Payload::Done => Ok(()),
            _ => Err(self.unexpected(function)),
        }
    }

    pub(crate) fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Fmi2Error> {
        let categories = categories.iter().map(|c| (*c).to_string()).collect();
        self.call_done(
            "fmi2SetDebugLogging",
            &Request::SetDebugLogging { on, categories },
        )
    }

    pub(crate) fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<(), Fmi2Error> {
        self.call_done(
            "fmi2SetupExperiment",
            &Request::SetupExperiment {
                tolerance,
                start,
                stop,
            },
        )
    }

    pub(crate) fn enter_initialization_mode(&mut self) -> Result<(), Fmi2Error> {
        self.call_done("fmi2EnterInitializationMode", &Request::EnterInitializationMode)
    }

    pub(crate) fn exit_initialization_mode(&mut self) -> Result<(), Fmi2Error> {
        self.call_done("fmi2ExitInitializationMode", &Request::ExitInitializationMode)
    }

    pub(crate) fn do_step(&mut self, time: f64, step: f64, no_rollback: bool) -> Result<(), Fmi2Error> {
        self.call_done(
            "fmi2DoStep",
            &Request::DoStep {
                time,
                step,
                no_rollback,
            },
        )
    }

    pub(crate) fn terminate(&mut self) -> Result<(), Fmi2Error> {
        self.call_done("fmi2Terminate", &Request::Terminate)
    }

    pub(crate) fn reset(&mut self) -> Result<(), Fmi2Error> {
        self.call_done("fmi2Reset", &Request::Reset)
    }

    pub(crate) fn step_status(&mut self) -> Result<StepStatus, Fmi2Error> {
        const F: &str = "fmi2GetBooleanStatus";
        match self.call(F, &Request::StepStatus)? {
            Payload::StepStatus(status) => Ok(status),
            _ => Err(self.unexpected(F)),
        }
    }

    /// Copies a returned array into `out`, which the host filled to the requested length.
    fn fill<T: Copy>(&mut self, function: &'static str, got: &[T], out: &mut [T]) -> Result<(), Fmi2Error> {
        if got.len() == out.len() {
            out.copy_from_slice(got);
            Ok(())
        } else {
            Err(self.unexpected(function))
        }
    }

    pub(crate) fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2GetReal";
        let request = Request::GetReal {
            vrs: vrs.to_vec(),
            n: values.len(),
        };
        match self.call(F, &request)? {
            Payload::Reals(got) => self.fill(F, &got, values),
            _ => Err(self.unexpected(F)),
        }
    }

    pub(crate) fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2GetInteger";
        let request = Request::GetInteger {
            vrs: vrs.to_vec(),
            n: values.len(),
        };
        match self.call(F, &request)? {
            Payload::Integers(got) => self.fill(F, &got, values),
            _ => Err(self.unexpected(F)),
        }
    }

    pub(crate) fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), Fmi2Error> {
        const F: &str = "fmi2GetBoolean";
        let request = Request::GetBoolean {
            vrs: vrs.to_vec(),
            n: values.len(),
        };
        match self.call(F, &request)? {
            Payload::Booleans(got) => self.fill(F, &got, values),
            _ => Err(self.unexpected(F)),
        }
    }

    pub(crate) fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, Fmi2Error> {
        const F: &str = "fmi2GetString";
        match self.call(F, &Request::GetString { vrs: vrs.to_vec() })? {
            Payload::Strings(got) if got.len() == vrs.len() => Ok(got),
            _ => Err(self.unexpected(F)),
        }
    }

    pub(crate) fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Fmi2Error> {
        let request = Request::SetReal {
            vrs: vrs.to_vec(),
            values: values.to_vec(),
        };
        self.call_done("fmi2SetReal", &request)
    }

    pub(crate) fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Fmi2Error> {
        let request = Request::SetInteger {
            vrs: vrs.to_vec(),
            values: values.to_vec(),
        };
        self.call_done("fmi2SetInteger", &request)
    }

    pub(crate) fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Fmi2Error> {
        let request = Request::SetBoolean {
            vrs: vrs.to_vec(),
            values: values.to_vec(),
        };
        self.call_done("fmi2SetBoolean", &request)
    }

    pub(crate) fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Fmi2Error> {
        let request = Request::SetString {
            vrs: vrs.to_vec(),
            values: values.iter().map(|s| (*s).to_string()).collect(),
        };
        self.call_done("fmi2SetString", &request)
    }

    pub(crate) fn save_state(&mut self, reuse: Option<StateId>) -> Result<StateId, Fmi2Error> {
        const F: &str = "fmi2GetFMUstate";
        let request = Request::SaveState {
            reuse: reuse.map(|id| id.0),
        };
        match self.call(F, &request)? {
            Payload::Saved(index) => Ok(StateId(index)),
            _ => Err(self.unexpected(F)),
        }
    }

    pub(crate) fn restore_state(&mut self, id: StateId) -> Result<(), Fmi2Error> {
        self.call_done("fmi2SetFMUstate", &Request::RestoreState { id: id.0 })
    }

    pub(crate) fn free_state(&mut self, id: StateId) -> Result<(), Fmi2Error> {
        self.call_done("fmi2FreeFMUstate", &Request::FreeState { id: id.0 })
    }
}

impl Drop for Remote {
    fn drop(&mut self) {
        if self.dead {
            return;
        }
        // The host terminates (if needed) and frees the instance, then exits; bounded in time.
        let limit = call_timeout().map_or(FREE_TIMEOUT, |t| t.min(FREE_TIMEOUT));
        let _ = self.socket.set_read_timeout(Some(limit));
        if let Err(e) = self.call_done("fmi2FreeInstance", &Request::Free) {
            log::warn!("{e}");
        }
        if !self.dead {
            self.dead = true;
            let _ = self.socket.shutdown(std::net::Shutdown::Both);
            match self.reap() {
                Ok(status) if status.success() => {}
                status => log::warn!(
                    "unit \"{}\" (process {}) {} after fmi2FreeInstance",
                    self.name,
                    self.pid,
                    describe(&status)
                ),
            }
        }
    }
}

/// Logs the records a call produced in the unit's process, as if they had been logged here.
fn replay(lines: &[LogLine]) {
    for line in lines {
        if line.level <= log::max_level() {
            log::logger().log(
                &log::Record::builder()
                    .level(line.level)
                    .target(&line.target)
                    .args(format_args!("{}", line.text))
                    .build(),
            );
        }
    }
}
