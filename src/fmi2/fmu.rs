//! An opened unit: its files, its validated description and its loaded binary, shared by all of its
//! instances.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::archive::{self, ArchiveLimits, UnpackedFmu};
use super::binding::Binding;
use super::description::ModelDescription;
use super::import_error::ImportError;

/// The platform folder under `binaries/` this build loads from.
pub const PLATFORM: &str = if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
    "linux64"
} else if cfg!(all(target_os = "windows", target_pointer_width = "64")) {
    "win64"
} else if cfg!(all(target_os = "macos", target_pointer_width = "64")) {
    "darwin64"
} else {
    "unsupported"
};

/// The shared library suffix on this platform.
const LIBRARY_SUFFIX: &str = std::env::consts::DLL_SUFFIX;

#[derive(Debug)]
struct Inner {
    // Field order: the binding is dropped before the files (the library lives in the folder).
    description: Arc<ModelDescription>,
    /// `None` when opened for isolated instances only (the binary is loaded in their processes).
    binding: Option<Arc<Binding>>,
    files: UnpackedFmu,
}

/// An opened FMI 2.0 co-simulation unit; cheap to clone (all clones share the unpacked files and the
/// loaded library).
#[derive(Debug, Clone)]
pub struct Fmu {
    inner: Arc<Inner>,
}

impl Fmu {
    /// Opens a `.fmu` archive or an unpacked unit folder with the default [`ArchiveLimits`].
    pub fn open(path: impl AsRef<Path>) -> Result<Fmu, ImportError> {
        Fmu::open_with(path.as_ref(), &ArchiveLimits::default())
    }

    /// Opens a unit, unpacking an archive within `limits`.
    pub fn open_with(path: &Path, limits: &ArchiveLimits) -> Result<Fmu, ImportError> {
        let files = archive::open(path, limits)?;
        let description = read_description(&files)?;
        let binding = load_binary(&files, &description)?;
        Ok(Fmu {
            inner: Arc::new(Inner {
                description: Arc::new(description),
                binding: Some(Arc::new(binding)),
                files,
            }),
        })
    }

    /// Opens a unit for isolated instances only ([`Fmu::instantiate_isolated`]): unpacked and its
    /// description read, the binary's presence checked, but the binary is not loaded into this
    /// process, so a library that crashes while loading cannot take the caller down.
    pub fn open_unloaded(path: impl AsRef<Path>) -> Result<Fmu, ImportError> {
        let files = archive::open(path.as_ref(), &ArchiveLimits::default())?;
        let description = read_description(&files)?;
        binary_path(&files, &description)?;
        Ok(Fmu {
            inner: Arc::new(Inner {
                description: Arc::new(description),
                binding: None,
                files,
            }),
        })
    }

    /// The unit's validated model description.
    pub fn description(&self) -> &ModelDescription {
        &self.inner.description
    }

    /// The description, shared.
    pub(crate) fn description_arc(&self) -> Arc<ModelDescription> {
        Arc::clone(&self.inner.description)
    }

    /// The loaded binary, shared (`None` after [`Fmu::open_unloaded`]).
    pub(crate) fn binding(&self) -> Option<Arc<Binding>> {
        self.inner.binding.clone()
    }

    /// The folder the unit's files are in.
    pub fn root(&self) -> &Path {
        self.inner.files.root()
    }

    /// The archive or folder it was opened from.
    pub fn origin(&self) -> &Path {
        &self.inner.files.origin
    }

    /// The `resources/` folder (which may not exist).
    pub fn resources(&self) -> PathBuf {
        self.inner.files.resources()
    }
}

/// Reads the description of the unpacked unit `files`, naming the archive in errors.
pub fn read_description(files: &UnpackedFmu) -> Result<ModelDescription, ImportError> {
    let file = files.root().join("modelDescription.xml");
    if !file.is_file() {
        return Err(ImportError::NoDescription {
            root: files.origin.clone(),
        });
    }
    let bytes = std::fs::read(&file).map_err(|source| ImportError::Io {
        path: file.clone(),
        action: "cannot read",
        source,
    })?;
    let origin = files.origin.join("modelDescription.xml").display().to_string();
    let text = String::from_utf8(bytes).map_err(|e| ImportError::Unsupported {
        root: files.origin.clone(),
        message: format!("modelDescription.xml is not UTF-8 text: {e}"),
    })?;
    Ok(ModelDescription::from_str(&text, &origin)?)
}

/// Loads `binaries/<platform>/<modelIdentifier><suffix>` and checks it is an FMI 2.0 binary.
fn load_binary(files: &UnpackedFmu, description: &ModelDescription) -> Result<Binding, ImportError> {
    let library = binary_path(files, description)?;
    check_binding(Binding::load(&library)?, files, description)
}

/// Where the binary for this platform is, or why it is missing.
fn binary_path(files: &UnpackedFmu, description: &ModelDescription) -> Result<PathBuf, ImportError> {
    let identifier = &description.co_simulation.model_identifier;
    let relative = Path::new("binaries")
        .join(PLATFORM)
        .join(format!("{identifier}{LIBRARY_SUFFIX}"));
    let library = files.root().join(&relative);
    if !library.is_file() {
        let mut available: Vec<String> = std::fs::read_dir(files.root().join("binaries"))
            .map(|dir| {
                dir.filter_map(Result::ok)
                    .map(|e| e.file_name().to_string_lossy().into_owned())
                    .collect()
            })
            .unwrap_or_default();
        available.sort();
        return Err(ImportError::NoBinary {
            root: files.origin.clone(),
            platform: PLATFORM,
            expected: relative,
            available,
        });
    }
    Ok(library)
}

/// Checks the loaded `binding` is an FMI 2.0 binary for the default types platform.
fn check_binding(
    binding: Binding,
    files: &UnpackedFmu,
    description: &ModelDescription,
) -> Result<Binding, ImportError> {
    let version = binding.version();
    if !version.starts_with("2.") {
        return Err(ImportError::Unsupported {
            root: files.origin.clone(),
            message: format!("fmi2GetVersion returned \"{version}\", expected \"2.0\""),
        });
    }
    let platform = binding.types_platform();
    if platform != "default" {
        return Err(ImportError::Unsupported {
            root: files.origin.clone(),
            message: format!("fmi2GetTypesPlatform returned \"{platform}\", expected \"default\""),
        });
    }
    if description.co_simulation.needs_execution_tool {
        log::warn!(
            "{}: needsExecutionTool=\"true\": the unit may need its tool installed",
            files.origin.display()
        );
    }
    Ok(binding)
}

/// The `file:` URI of a folder, percent-encoded, with a trailing slash.
pub fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    let text = path.to_string_lossy();
    if !text.starts_with('/') {
        uri.push('/');
    }
    for byte in text.bytes() {
        let c = byte as char;
        if c.is_ascii_alphanumeric() || "/-._~".contains(c) {
            uri.push(c);
        } else {
            uri.push_str(&format!("%{byte:02X}"));
        }
    }
    if !uri.ends_with('/') {
        uri.push('/');
    }
    uri
}
