//! Decoding the `fmuResourceLocation` URI given to `fmi2Instantiate`.

use std::path::PathBuf;

/// The local folder a resource-location URI names: `file:///abs`, `file:/abs` or
/// `file://localhost/abs`, percent-decoded, trailing slash removed; an empty URI gives `None`.
pub fn resource_dir_from_uri(uri: &str) -> Result<Option<PathBuf>, String> {
    if uri.is_empty() {
        return Ok(None);
    }
    let Some((scheme, rest)) = uri.split_once(':') else {
        return Err(format!("resource location '{uri}' is not a URI"));
    };
    if !scheme.eq_ignore_ascii_case("file") {
        return Err(format!(
            "resource location '{uri}' has scheme '{scheme}'; only file: URIs are supported"
        ));
    }
    let path = if let Some(after) = rest.strip_prefix("//") {
        // An authority is present: it must be empty or localhost.
        let (host, path) = match after.find('/') {
            Some(i) => after.split_at(i),
            None => (after, ""),
        };
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(format!(
                "resource location '{uri}' names the remote host '{host}'; only local files are supported"
            ));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(format!(
            "resource location '{uri}' does not name an absolute path"
        ));
    }
    let bytes: Vec<u8> = percent_encoding::percent_decode_str(path).collect();
    let mut decoded = bytes_to_path(bytes)
        .map_err(|()| format!("resource location '{uri}' does not decode to a valid path"))?;
    while decoded.len() > 1 && decoded.ends_with(b"/") {
        decoded.pop();
    }
    Ok(Some(from_bytes(decoded)))
}

fn bytes_to_path(bytes: Vec<u8>) -> Result<Vec<u8>, ()> {
    if bytes.contains(&0) || (!cfg!(unix) && std::str::from_utf8(&bytes).is_err()) {
        return Err(());
    }
    Ok(bytes)
}

#[cfg(unix)]
fn from_bytes(bytes: Vec<u8>) -> PathBuf {
    use std::os::unix::ffi::OsStringExt;
    PathBuf::from(std::ffi::OsString::from_vec(bytes))
}

#[cfg(not(unix))]
fn from_bytes(bytes: Vec<u8>) -> PathBuf {
    PathBuf::from(String::from_utf8_lossy(&bytes).into_owned())
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::expect_used)]
    use super::*;
    use std::path::Path;

    fn ok(uri: &str) -> PathBuf {
        resource_dir_from_uri(uri).unwrap().unwrap()
    }

    #[test]
    fn triple_slash_with_escapes_and_trailing_slash() {
        assert_eq!(ok("file:///tmp/a%20b/").as_os_str(), "/tmp/a b");
        assert_eq!(ok("file:///tmp/a%20b").as_os_str(), "/tmp/a b");
    }

    #[test]
    fn single_slash_and_localhost() {
        assert_eq!(ok("file:/tmp/x"), Path::new("/tmp/x"));
        assert_eq!(ok("file:/tmp/x/"), Path::new("/tmp/x"));
        assert_eq!(ok("file://localhost/tmp/x"), Path::new("/tmp/x"));
        assert_eq!(ok("FILE://LocalHost/tmp/x/"), Path::new("/tmp/x"));
        assert_eq!(ok("file:///"), Path::new("/"));
    }

    #[test]
    fn utf8_percent_escapes() {
        assert_eq!(ok("file:///tmp/Br%C3%BCcke%2Bzug").as_os_str(), "/tmp/Brücke+zug");
    }

    #[test]
    fn empty_is_none() {
        assert_eq!(resource_dir_from_uri("").unwrap(), None);
    }

    #[test]
    fn rejected() {
        for uri in [
            "http://x",
            "https://example.invalid/res",
            "/tmp/x",
            "file:tmp/x",
            "file://server/share",
            "file:///tmp/a%00b",
        ] {
            assert!(resource_dir_from_uri(uri).is_err(), "{uri} accepted");
        }
    }
}
