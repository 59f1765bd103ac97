//! Why a unit could not be imported ([`ImportError`]) or why a call on an instance failed
//! ([`Fmi2Error`]).

use std::fmt;
use std::path::PathBuf;

use super::error::DescriptionError;

/// Why an FMU could not be opened, read or loaded.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// A file or folder could not be read or written.
    #[error("{}: {action}: {source}", path.display())]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// What was being done.
        action: &'static str,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// The file is not a readable zip archive.
    #[error("{}: not a valid .fmu (zip) archive: {source}", archive.display())]
    Zip {
        /// The archive.
        archive: PathBuf,
        /// What the zip reader said.
        #[source]
        source: zip::result::ZipError,
    },
    /// An entry would be written outside the unpacking folder, or is a link.
    #[error("{}: entry \"{entry}\" refused: {reason}", archive.display())]
    UnsafeEntry {
        /// The archive.
        archive: PathBuf,
        /// The entry's name as stored.
        entry: String,
        /// Why it is refused.
        reason: &'static str,
    },
    /// The archive unpacks to more than the limit, or an entry is compressed suspiciously well.
    #[error("{}: {message}", archive.display())]
    TooLarge {
        /// The archive.
        archive: PathBuf,
        /// Which bound was exceeded.
        message: String,
    },
    /// `modelDescription.xml` is missing.
    #[error("{}: no modelDescription.xml at the root of the unit", root.display())]
    NoDescription {
        /// The archive or folder.
        root: PathBuf,
    },
    /// `modelDescription.xml` is invalid.
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// No binary for this platform.
    #[error("{}: no binary for {platform}: {} is missing{}", root.display(), expected.display(), if available.is_empty() { String::new() } else { format!(" (the unit has binaries for: {})", available.join(", ")) })]
    NoBinary {
        /// The archive or folder.
        root: PathBuf,
        /// The platform folder we need (e.g. linux64).
        platform: &'static str,
        /// The path we looked for, relative to the unit.
        expected: PathBuf,
        /// The platform folders the unit does have.
        available: Vec<String>,
    },
    /// The binary could not be loaded.
    #[error("{}: cannot load: {source}", library.display())]
    Library {
        /// The shared library.
        library: PathBuf,
        /// What the dynamic loader said.
        #[source]
        source: libloading::Error,
    },
    /// A required function is not exported.
    #[error("{}: missing symbol {symbol}: {source}", library.display())]
    MissingSymbol {
        /// The shared library.
        library: PathBuf,
        /// The function's name.
        symbol: &'static str,
        /// What the dynamic loader said.
        #[source]
        source: libloading::Error,
    },
    /// The unit is not an FMI 2.0 co-simulation unit we can run.
    #[error("{}: {message}", root.display())]
    Unsupported {
        /// The archive or folder.
        root: PathBuf,
        /// Why.
        message: String,
    },
}

/// An `fmi2Status`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, serde::Serialize, serde::Deserialize)]
pub enum Status {
    /// `fmi2OK`.
    Ok,
    /// `fmi2Warning`.
    Warning,
    /// `fmi2Discard`.
    Discard,
    /// `fmi2Error`.
    Error,
    /// `fmi2Fatal`.
    Fatal,
    /// `fmi2Pending`.
    Pending,
}

impl Status {
    /// The status a C `fmi2Status` value stands for (unknown values count as fatal).
    pub fn from_c(value: i32) -> Status {
        match value {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            5 => Status::Pending,
            _ => Status::Fatal,
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Status::Ok => "fmi2OK",
            Status::Warning => "fmi2Warning",
            Status::Discard => "fmi2Discard",
            Status::Error => "fmi2Error",
            Status::Fatal => "fmi2Fatal",
            Status::Pending => "fmi2Pending",
        })
    }
}

/// Why a call on an instance failed: the unit's answer with its logged message, or a call the master
/// refused to make.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum Fmi2Error {
    /// The unit answered a status other than OK/Warning.
    #[error("{instance}: {function} returned {status}{}", if message.is_empty() { String::new() } else { format!(": {message}") })]
    Status {
        /// The instance name.
        instance: String,
        /// The FMI function.
        function: &'static str,
        /// What it answered.
        status: Status,
        /// What the unit logged during the call (errors and warnings, joined), possibly empty.
        message: String,
    },
    /// The call is not allowed in the instance's current state; it was not made.
    #[error("{instance}: {function} is not allowed in state {state}")]
    State {
        /// The instance name.
        instance: String,
        /// The FMI function.
        function: &'static str,
        /// The instance's state.
        state: &'static str,
    },
    /// The arguments are unusable (e.g. a string with a NUL byte, lengths that differ).
    #[error("{instance}: {function}: {message}")]
    Argument {
        /// The instance name.
        instance: String,
        /// The FMI function.
        function: &'static str,
        /// What is wrong.
        message: String,
    },
    /// The unit's own process (with isolation) died, stopped answering or could not be started; the
    /// instance makes no further calls.
    #[error("unit \"{instance}\"{} {message}", pid.map_or(String::new(), |p| format!(" (process {p})")))]
    Process {
        /// The instance name.
        instance: String,
        /// The FMI function that was being called.
        function: &'static str,
        /// The process id, if the process was started.
        pid: Option<u32>,
        /// What happened, e.g. `died in fmi2DoStep: killed by signal 11 (SIGSEGV)`.
        message: String,
    },
}

impl Fmi2Error {
    /// The unit's status, if the unit answered.
    pub fn status(&self) -> Option<Status> {
        match self {
            Fmi2Error::Status { status, .. } => Some(*status),
            _ => None,
        }
    }
}
