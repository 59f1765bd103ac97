//! Packaging the workspace units as FMI 2.0 co-simulation archives (`.fmu`).
//!
//! A unit is a `modelDescription/<id>.xml` in the workspace root, a cdylib crate `<id>` (built into
//! `lib<id>.so`), optional resources in `fmu/<id>/resources/` and the model's equations as an HTML
//! fragment in `fmu/<id>/doc/model.html`.

mod archive;
mod html;

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::fmi2::{DescriptionError, ModelDescription, Rule};

/// What to package, from where, to where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PackageOptions {
    /// The workspace root (holds `modelDescription/` and `fmu/`).
    pub root: PathBuf,
    /// The folder the `.fmu` files are written to (created if missing).
    pub out: PathBuf,
    /// The units to package by identifier; empty means every unit found.
    pub units: Vec<String>,
    /// Whether to run `cargo build --release -p <id>` for each unit first.
    pub build: bool,
    /// Where `lib<id>.so` is; `None` means `<target dir>/release`.
    pub library_dir: Option<PathBuf>,
}

impl PackageOptions {
    /// Every unit of the workspace at `root`, built, into `<target dir>/fmu`.
    pub fn new(root: impl Into<PathBuf>) -> PackageOptions {
        let root = root.into();
        let out = target_dir(&root).join("fmu");
        PackageOptions {
            root,
            out,
            units: Vec::new(),
            build: true,
            library_dir: None,
        }
    }
}

impl Default for PackageOptions {
    /// The workspace this crate was compiled in.
    fn default() -> PackageOptions {
        PackageOptions::new(env!("CARGO_MANIFEST_DIR"))
    }
}

/// Why packaging failed.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    /// No `modelDescription/*.xml` was found.
    #[error("no units: no modelDescription/<id>.xml in {}", dir.display())]
    NoUnits {
        /// The folder searched.
        dir: PathBuf,
    },
    /// A unit asked for by name does not exist.
    #[error("no unit \"{name}\": {} does not exist (units: {})", file.display(), if available.is_empty() { "none".to_string() } else { available.join(", ") })]
    UnknownUnit {
        /// The name asked for.
        name: String,
        /// The description file that would define it.
        file: PathBuf,
        /// The units that exist.
        available: Vec<String>,
    },
    /// A description file is not valid FMI 2.0.
    #[error(transparent)]
    Description(#[from] DescriptionError),
    /// The description's `modelIdentifier` does not match its file name.
    #[error("{}: modelIdentifier is \"{found}\" but the file name says \"{expected}\"", file.display())]
    IdentifierMismatch {
        /// The description file.
        file: PathBuf,
        /// The identifier from the file name.
        expected: String,
        /// The identifier in the file.
        found: String,
    },
    /// The unit's documentation fragment is missing.
    #[error("{}: missing: every unit documents its model equations in this HTML fragment", file.display())]
    MissingDoc {
        /// The fragment that should exist.
        file: PathBuf,
    },
    /// The unit's documentation fragment would make the page depend on something outside it.
    #[error("{}: contains {what}; documentation/index.html must be self-contained", file.display())]
    DocNotSelfContained {
        /// The fragment.
        file: PathBuf,
        /// What was found.
        what: &'static str,
    },
    /// A resource is a symbolic link (FMUs hold no links).
    #[error("{}: is a symbolic link; resources must be plain files and folders", path.display())]
    ResourceLink {
        /// The link.
        path: PathBuf,
    },
    /// A resource's name cannot be stored portably in the archive.
    #[error("{}: resource names must be UTF-8 without backslashes", path.display())]
    ResourceName {
        /// The resource.
        path: PathBuf,
    },
    /// Cargo could not be started.
    #[error("cannot run {}: {source}", cargo.to_string_lossy())]
    CargoSpawn {
        /// The cargo executable.
        cargo: OsString,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// `cargo build` failed.
    #[error("cargo build --release -p {unit} failed ({status})")]
    Build {
        /// The unit.
        unit: String,
        /// Cargo's exit status.
        status: std::process::ExitStatus,
    },
    /// The unit's shared library is not where it should be.
    #[error("{}: missing: the shared library of unit \"{unit}\" (is crate \"{unit}\" a cdylib?)", file.display())]
    MissingLibrary {
        /// The unit.
        unit: String,
        /// The expected library file.
        file: PathBuf,
    },
    /// A file operation failed.
    #[error("{}: cannot {action}: {source}", path.display())]
    Io {
        /// What was being done.
        action: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// Writing the zip archive failed.
    #[error("{}: cannot write archive: {source}", path.display())]
    Zip {
        /// The archive being written.
        path: PathBuf,
        /// What the zip writer said.
        #[source]
        source: zip::result::ZipError,
    },
}

fn io_error(action: &'static str, path: &Path) -> impl FnOnce(std::io::Error) -> PackageError {
    let path = path.to_path_buf();
    move |source| PackageError::Io { action, path, source }
}

/// Everything one unit's archive is made of, checked before anything is built.
#[derive(Debug)]
struct Unit {
    id: String,
    description_xml: Vec<u8>,
    description: ModelDescription,
    fragment: String,
    resources: Vec<archive::Resource>,
}

/// Packages the units selected by `options`; returns the paths of the written `.fmu` files.
///
/// All units are checked (description, identifier, documentation fragment, resources) before the
/// first build, so a mistake in any of them costs no build time.
pub fn package_units(options: &PackageOptions) -> Result<Vec<PathBuf>, PackageError> {
    let ids = discover(&options.root, &options.units)?;
    let units = ids
        .iter()
        .map(|id| prepare(&options.root, id))
        .collect::<Result<Vec<Unit>, _>>()?;
    let library_dir = options
        .library_dir
        .clone()
        .unwrap_or_else(|| target_dir(&options.root).join("release"));
    std::fs::create_dir_all(&options.out).map_err(io_error("create folder", &options.out))?;
    let mut written = Vec::new();
    for unit in &units {
        if options.build {
            cargo_build(&options.root, &unit.id)?;
        }
        let library = library_dir.join(format!("lib{}.so", unit.id));
        if !library.is_file() {
            return Err(PackageError::MissingLibrary {
                unit: unit.id.clone(),
                file: library,
            });
        }
        let page = html::render(&unit.description, &unit.fragment);
        let path = options.out.join(format!("{}.fmu", unit.id));
        archive::write_fmu(
            &path,
            &archive::Contents {
                model_identifier: &unit.id,
                model_description: &unit.description_xml,
                library: &library,
                resources: &unit.resources,
                index_html: &page,
            },
        )?;
        written.push(path);
    }
    Ok(written)
}

/// The unit identifiers: every `modelDescription/<id>.xml`, or the ones asked for.
fn discover(root: &Path, wanted: &[String]) -> Result<Vec<String>, PackageError> {
    let dir = root.join("modelDescription");
    let mut available = Vec::new();
    match std::fs::read_dir(&dir) {
        Ok(entries) => {
            for entry in entries {
                let entry = entry.map_err(io_error("list folder", &dir))?;
                let path = entry.path();
                if path.extension().is_some_and(|e| e == "xml") && path.is_file() {
                    if let Some(stem) = path.file_stem().and_then(|s| s.to_str()) {
                        available.push(stem.to_string());
                    }
                }
            }
        }
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(io_error("list folder", &dir)(e)),
    }
    available.sort();
    if wanted.is_empty() {
        if available.is_empty() {
            return Err(PackageError::NoUnits { dir });
        }
        return Ok(available);
    }
    let mut selected = Vec::new();
    for name in wanted {
        if !available.contains(name) {
            return Err(PackageError::UnknownUnit {
                name: name.clone(),
                file: dir.join(format!("{name}.xml")),
                available: available.clone(),
            });
        }
        if !selected.contains(name) {
            selected.push(name.clone());
        }
    }
    Ok(selected)
}

fn prepare(root: &Path, id: &str) -> Result<Unit, PackageError> {
    let description_file = root.join("modelDescription").join(format!("{id}.xml"));
    let description_xml = std::fs::read(&description_file).map_err(io_error("read", &description_file))?;
    let origin = description_file.display().to_string();
    let Ok(text) = std::str::from_utf8(&description_xml) else {
        return Err(DescriptionError::Invalid {
            file: origin,
            line: None,
            rule: Rule::Xml,
            message: "the file is not UTF-8 encoded".to_string(),
        }
        .into());
    };
    let description = ModelDescription::from_str(text, &origin)?;
    if description.co_simulation.model_identifier != id {
        return Err(PackageError::IdentifierMismatch {
            file: description_file,
            expected: id.to_string(),
            found: description.co_simulation.model_identifier.clone(),
        });
    }
    let unit_dir = root.join("fmu").join(id);
    let fragment_file = unit_dir.join("doc").join("model.html");
    let fragment = match std::fs::read_to_string(&fragment_file) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            return Err(PackageError::MissingDoc { file: fragment_file })
        }
        Err(e) => return Err(io_error("read", &fragment_file)(e)),
    };
    if let Some(what) = html::fragment_problem(&fragment) {
        return Err(PackageError::DocNotSelfContained {
            file: fragment_file,
            what,
        });
    }
    let resources = archive::collect_resources(&unit_dir.join("resources"))?;
    Ok(Unit {
        id: id.to_string(),
        description_xml,
        description,
        fragment,
        resources,
    })
}

/// `CARGO_TARGET_DIR` (relative to the current folder) if set, else `<root>/target`.
fn target_dir(root: &Path) -> PathBuf {
    match std::env::var_os("CARGO_TARGET_DIR") {
        Some(dir) if !dir.is_empty() => {
            let dir = PathBuf::from(dir);
            if dir.is_absolute() {
                dir
            } else {
                std::env::current_dir().map(|cwd| cwd.join(&dir)).unwrap_or(dir)
            }
        }
        _ => root.join("target"),
    }
}

fn cargo_build(root: &Path, id: &str) -> Result<(), PackageError> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| OsString::from("cargo"));
    let mut command = Command::new(&cargo);
    command.args(["build", "--release", "-p", id]).current_dir(root);
    if std::env::var_os("CARGO_TARGET_DIR").is_some() {
        // Resolved the same way as where the library is looked for.
        command.env("CARGO_TARGET_DIR", target_dir(root));
    }
    let status = command
        .status()
        .map_err(|source| PackageError::CargoSpawn { cargo, source })?;
    if status.success() {
        Ok(())
    } else {
        Err(PackageError::Build {
            unit: id.to_string(),
            status,
        })
    }
}
