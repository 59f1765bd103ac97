//! Writing one `.fmu`: a zip with `/` separators and no links, written to a temporary file in the
//! destination folder and renamed into place, so an interrupted run leaves no torn archive.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use super::PackageError;

/// A file to store under `resources/`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct Resource {
    /// The path inside `resources/`, with `/` separators.
    pub name: String,
    /// The file on disk.
    pub file: PathBuf,
}

/// What goes into one archive.
pub(crate) struct Contents<'a> {
    pub model_identifier: &'a str,
    pub model_description: &'a [u8],
    pub library: &'a Path,
    pub resources: &'a [Resource],
    pub index_html: &'a str,
}

/// Every file below `dir`, sorted by archive name; no folder → no resources.
pub(crate) fn collect_resources(dir: &Path) -> Result<Vec<Resource>, PackageError> {
    let mut resources = Vec::new();
    match std::fs::symlink_metadata(dir) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(resources),
        Err(source) => {
            return Err(PackageError::Io {
                action: "read",
                path: dir.to_path_buf(),
                source,
            })
        }
        Ok(m) if m.file_type().is_symlink() => {
            return Err(PackageError::ResourceLink {
                path: dir.to_path_buf(),
            })
        }
        Ok(_) => {}
    }
    walk(dir, "", &mut resources)?;
    resources.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(resources)
}

fn walk(dir: &Path, prefix: &str, out: &mut Vec<Resource>) -> Result<(), PackageError> {
    let io = |action: &'static str, path: &Path| {
        let path = path.to_path_buf();
        move |source| PackageError::Io { action, path, source }
    };
    for entry in std::fs::read_dir(dir).map_err(io("list folder", dir))? {
        let entry = entry.map_err(io("list folder", dir))?;
        let path = entry.path();
        let kind = entry.file_type().map_err(io("read", &path))?;
        let Some(name) = entry
            .file_name()
            .to_str()
            .filter(|n| !n.contains('\\'))
            .map(str::to_string)
        else {
            return Err(PackageError::ResourceName { path });
        };
        let name = format!("{prefix}{name}");
        if kind.is_symlink() {
            return Err(PackageError::ResourceLink { path });
        } else if kind.is_dir() {
            walk(&path, &format!("{name}/"), out)?;
        } else if kind.is_file() {
            out.push(Resource { name, file: path });
        }
    }
    Ok(())
}

/// Writes the archive to `path` atomically (temporary file + rename).
pub(crate) fn write_fmu(path: &Path, contents: &Contents<'_>) -> Result<(), PackageError> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let io = |action: &'static str, at: &Path| {
        let at = at.to_path_buf();
        move |source| PackageError::Io {
            action,
            path: at,
            source,
        }
    };
    let temp = tempfile::Builder::new()
        .prefix(&format!(".{}.", contents.model_identifier))
        .suffix(".fmu.partial")
        .tempfile_in(dir)
        .map_err(io("create temporary file in", dir))?;
    let zip_error = |source| PackageError::Zip {
        path: path.to_path_buf(),
        source,
    };

    let mut zip = ZipWriter::new(temp.as_file());
    let deflate = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    let file = deflate.unix_permissions(0o644);
    let binary = deflate.unix_permissions(0o755);

    zip.start_file("modelDescription.xml", file).map_err(zip_error)?;
    zip.write_all(contents.model_description)
        .map_err(io("write", path))?;

    zip.start_file(
        format!("binaries/linux64/{}.so", contents.model_identifier),
        binary,
    )
    .map_err(zip_error)?;
    let mut library = File::open(contents.library).map_err(io("read", contents.library))?;
    std::io::copy(&mut library, &mut zip).map_err(io("read", contents.library))?;

    zip.start_file("documentation/index.html", file)
        .map_err(zip_error)?;
    zip.write_all(contents.index_html.as_bytes())
        .map_err(io("write", path))?;

    for resource in contents.resources {
        zip.start_file(format!("resources/{}", resource.name), file)
            .map_err(zip_error)?;
        let mut source = File::open(&resource.file).map_err(io("read", &resource.file))?;
        std::io::copy(&mut source, &mut zip).map_err(io("read", &resource.file))?;
    }
    zip.finish().map_err(zip_error)?;

    temp.as_file().sync_all().map_err(io("write", temp.path()))?;
    set_readable(temp.path()).map_err(io("set permissions of", temp.path()))?;
    temp.persist(path).map_err(|e| PackageError::Io {
        action: "rename into place",
        path: path.to_path_buf(),
        source: e.error,
    })?;
    Ok(())
}

/// Temporary files are private (0600); an FMU is an ordinary readable file.
fn set_readable(path: &Path) -> std::io::Result<()> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o644))
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        Ok(())
    }
}
