//! The wire protocol between the master and a unit host: its messages and their length-prefixed frames.

use std::io::{self, Read, Write};
use std::os::unix::net::UnixStream;

use serde::de::DeserializeOwned;
use serde::{Deserialize, Serialize};

use crate::fmi2::import_error::Status;
use crate::fmi2::instance::{State, StepStatus};

/// The first frame of a host: this text and [`PROTOCOL`].
pub(super) const MAGIC: &str = "railcosim unit host";

/// The protocol's version; a host of another version is refused.
pub(super) const PROTOCOL: u32 = 1;

/// The largest frame either side accepts, bytes.
const MAX_FRAME: usize = 1 << 30;

/// One call of the parent, mirroring an [`Instance`](crate::fmi2::Instance) method.
#[derive(Debug, Serialize, Deserialize)]
pub(super) enum Request {
    Instantiate {
        name: String,
        logging: bool,
    },
    SetDebugLogging {
        on: bool,
        categories: Vec<String>,
    },
    SetupExperiment {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInitializationMode,
    ExitInitializationMode,
    DoStep {
        time: f64,
        step: f64,
        no_rollback: bool,
    },
    Terminate,
    Reset,
    StepStatus,
    GetReal {
        vrs: Vec<u32>,
        n: usize,
    },
    GetInteger {
        vrs: Vec<u32>,
        n: usize,
    },
    GetBoolean {
        vrs: Vec<u32>,
        n: usize,
    },
    GetString {
        vrs: Vec<u32>,
    },
    SetReal {
        vrs: Vec<u32>,
        values: Vec<f64>,
    },
    SetInteger {
        vrs: Vec<u32>,
        values: Vec<i32>,
    },
    SetBoolean {
        vrs: Vec<u32>,
        values: Vec<bool>,
    },
    SetString {
        vrs: Vec<u32>,
        values: Vec<String>,
    },
    SaveState {
        reuse: Option<usize>,
    },
    RestoreState {
        id: usize,
    },
    FreeState {
        id: usize,
    },
    Free,
}

/// The host's first frame.
#[derive(Debug, Serialize, Deserialize)]
pub(super) struct Hello {
    pub(super) magic: String,
    pub(super) protocol: u32,
    /// Whether the host could open the unit, and why not.
    pub(super) opened: Result<(), String>,
}

/// What a successful call returns.
#[derive(Debug, Serialize, Deserialize)]
pub(super) enum Payload {
    Done,
    Reals(Vec<f64>),
    Integers(Vec<i32>),
    Booleans(Vec<bool>),
    Strings(Vec<String>),
    Saved(usize),
    StepStatus(StepStatus),
}

/// An [`Fmi2Error`](crate::fmi2::Fmi2Error) on the wire (the instance name and function are the parent's own).
#[derive(Debug, Serialize, Deserialize)]
pub(super) enum WireError {
    Status { status: Status, message: String },
    State { state: String },
    Argument { message: String },
}

/// One log record the unit or its host produced during a call.
#[derive(Debug, Serialize, Deserialize)]
pub(super) struct LogLine {
    pub(super) level: log::Level,
    pub(super) target: String,
    pub(super) text: String,
}

/// The answer to one [`Request`].
#[derive(Debug, Serialize, Deserialize)]
pub(super) struct Response {
    pub(super) result: Result<Payload, WireError>,
    /// The instance's FMI state after the call (none before instantiation).
    pub(super) state: Option<State>,
    pub(super) log: Vec<LogLine>,
}

pub(super) fn write_frame<T: Serialize>(
    stream: &mut UnixStream,
    buffer: &mut Vec<u8>,
    message: &T,
) -> io::Result<()> {
    let mut frame = std::mem::take(buffer);
    frame.clear();
    frame.extend_from_slice(&[0; 4]);
    let mut frame =
        postcard::to_extend(message, frame).map_err(|e| io::Error::new(io::ErrorKind::InvalidInput, e))?;
    let length = u32::try_from(frame.len() - 4)
        .ok()
        .filter(|&n| n as usize <= MAX_FRAME)
        .ok_or_else(|| io::Error::new(io::ErrorKind::InvalidInput, "frame too large"))?;
    frame[..4].copy_from_slice(&length.to_le_bytes());
    let written = stream.write_all(&frame);
    *buffer = frame;
    written
}

pub(super) fn read_frame<T: DeserializeOwned>(stream: &mut impl Read, buffer: &mut Vec<u8>) -> io::Result<T> {
    let mut length = [0; 4];
    stream.read_exact(&mut length)?;
    let length = u32::from_le_bytes(length) as usize;
    if length > MAX_FRAME {
        return Err(io::Error::new(
            io::ErrorKind::InvalidData,
            format!("a frame of {length} bytes"),
        ));
    }
    buffer.clear();
    buffer.resize(length, 0);
    stream.read_exact(buffer)?;
    postcard::from_bytes(buffer).map_err(|e| io::Error::new(io::ErrorKind::InvalidData, e))
}
