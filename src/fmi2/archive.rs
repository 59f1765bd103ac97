//! Opening a unit: a `.fmu` archive is unpacked into a private temporary folder (refusing entries that
//! would escape it and bounding the unpacked size); an already unpacked folder is used as it is.

use std::fs::File;
use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};

use super::import_error::ImportError;

/// Bounds on what an archive may unpack to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ArchiveLimits {
    /// The largest total unpacked size, bytes.
    pub max_total_bytes: u64,
    /// The largest ratio of unpacked to compressed size of one entry (checked above `ratio_floor_bytes`).
    pub max_ratio: u64,
    /// Entries smaller than this are not ratio-checked (small files compress arbitrarily well).
    pub ratio_floor_bytes: u64,
    /// The largest number of entries.
    pub max_entries: usize,
}

impl Default for ArchiveLimits {
    /// 2 GiB in total, ratio 1000 above 1 MiB, 100 000 entries.
    fn default() -> ArchiveLimits {
        ArchiveLimits {
            max_total_bytes: 2 << 30,
            max_ratio: 1000,
            ratio_floor_bytes: 1 << 20,
            max_entries: 100_000,
        }
    }
}

/// A unit's files on disk: its root folder, and the temporary folder that holds it (deleted on drop)
/// if it was unpacked from an archive.
#[derive(Debug)]
pub struct UnpackedFmu {
    /// Where the archive or folder came from (used in messages).
    pub origin: PathBuf,
    root: PathBuf,
    _temp: Option<tempfile::TempDir>,
}

impl UnpackedFmu {
    /// The folder holding `modelDescription.xml`, `binaries/`, `resources/`.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// The `resources/` folder.
    pub fn resources(&self) -> PathBuf {
        self.root.join("resources")
    }
}

/// Opens `path`: an archive is unpacked into a private temporary folder within `limits`; a folder is
/// used in place.
pub fn open(path: &Path, limits: &ArchiveLimits) -> Result<UnpackedFmu, ImportError> {
    let metadata = std::fs::metadata(path).map_err(|source| ImportError::Io {
        path: path.to_path_buf(),
        action: "cannot open",
        source,
    })?;
    if metadata.is_dir() {
        let root = path.canonicalize().map_err(|source| ImportError::Io {
            path: path.to_path_buf(),
            action: "cannot resolve",
            source,
        })?;
        return Ok(UnpackedFmu {
            origin: path.to_path_buf(),
            root,
            _temp: None,
        });
    }
    let temp = tempfile::Builder::new()
        .prefix("railcosim-fmu-")
        .tempdir()
        .map_err(|source| ImportError::Io {
            path: std::env::temp_dir(),
            action: "cannot create a temporary folder",
            source,
        })?;
    unpack(path, temp.path(), limits)?;
    Ok(UnpackedFmu {
        origin: path.to_path_buf(),
        root: temp.path().to_path_buf(),
        _temp: Some(temp),
    })
}

/// Unpacks the archive `archive` into the existing folder `dest`.
pub fn unpack(archive: &Path, dest: &Path, limits: &ArchiveLimits) -> Result<(), ImportError> {
    let io = |action: &'static str, path: &Path| {
        let path = path.to_path_buf();
        move |source| ImportError::Io { path, action, source }
    };
    let zip_err = |source| ImportError::Zip {
        archive: archive.to_path_buf(),
        source,
    };
    let file = File::open(archive).map_err(io("cannot open", archive))?;
    let mut zip = zip::ZipArchive::new(file).map_err(zip_err)?;
    if zip.len() > limits.max_entries {
        return Err(ImportError::TooLarge {
            archive: archive.to_path_buf(),
            message: format!("{} entries (the limit is {})", zip.len(), limits.max_entries),
        });
    }
    let mut total: u64 = 0;
    let mut buffer = vec![0u8; 64 * 1024];
    for index in 0..zip.len() {
        let mut entry = zip.by_index(index).map_err(zip_err)?;
        let name = entry.name().to_string();
        let refuse = |reason: &'static str| ImportError::UnsafeEntry {
            archive: archive.to_path_buf(),
            entry: name.clone(),
            reason,
        };
        if entry.is_symlink() {
            return Err(refuse("symbolic links are not allowed in a unit"));
        }
        let relative = safe_relative(&name).map_err(refuse)?;
        let target = dest.join(&relative);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(io("cannot create folder", &target))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(io("cannot create folder", parent))?;
        }
        let compressed = entry.compressed_size().max(1);
        let mut out = File::create(&target).map_err(io("cannot create", &target))?;
        let mut written: u64 = 0;
        loop {
            let n = entry
                .read(&mut buffer)
                .map_err(|e| zip_err(zip::result::ZipError::Io(e)))?;
            if n == 0 {
                break;
            }
            written += n as u64;
            total += n as u64;
            if total > limits.max_total_bytes {
                return Err(ImportError::TooLarge {
                    archive: archive.to_path_buf(),
                    message: format!(
                        "unpacks to more than {} bytes (the limit) at entry \"{name}\"",
                        limits.max_total_bytes
                    ),
                });
            }
            if written > limits.ratio_floor_bytes && written / compressed > limits.max_ratio {
                return Err(ImportError::TooLarge {
                    archive: archive.to_path_buf(),
                    message: format!(
                        "entry \"{name}\" expands more than {}-fold ({compressed} compressed bytes): a zip bomb?",
                        limits.max_ratio
                    ),
                });
            }
            out.write_all(&buffer[..n]).map_err(io("cannot write", &target))?;
        }
    }
    Ok(())
}

/// The entry name as a relative path that stays inside the folder, or why not.
fn safe_relative(name: &str) -> Result<PathBuf, &'static str> {
    if name.contains('\\') {
        return Err("backslashes are not path separators in a zip; the name is ambiguous");
    }
    if name.contains('\0') {
        return Err("NUL byte in the name");
    }
    let path = Path::new(name);
    let mut relative = PathBuf::new();
    for component in path.components() {
        match component {
            Component::Normal(part) => {
                let text = part.to_string_lossy();
                if text.len() >= 2 && text.as_bytes()[1] == b':' {
                    return Err("drive letters would leave the unpacking folder");
                }
                relative.push(part);
            }
            Component::CurDir => {}
            Component::ParentDir => return Err("\"..\" would leave the unpacking folder"),
            Component::RootDir | Component::Prefix(_) => {
                return Err("absolute paths would leave the unpacking folder")
            }
        }
    }
    if relative.as_os_str().is_empty() {
        return Err("empty name");
    }
    Ok(relative)
}

#[cfg(test)]
mod tests {
    use super::safe_relative;

    #[test]
    fn names_that_escape_are_refused() {
        assert!(safe_relative("binaries/linux64/a.so").is_ok());
        assert!(safe_relative("./a/b").is_ok());
        assert!(safe_relative("../evil").is_err());
        assert!(safe_relative("a/../../evil").is_err());
        assert!(safe_relative("/etc/passwd").is_err());
        assert!(safe_relative("C:/x").is_err());
        assert!(safe_relative("a\\..\\b").is_err());
        assert!(safe_relative("").is_err());
    }
}
