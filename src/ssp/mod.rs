//! SSP 1.0 system structure files: reading `SystemStructure.ssd` as SSP tools write it ([`read`]:
//! nested systems flattened, `.ssv` parameter values, `.ssm` mappings, linear transformations and unit
//! conversion on connections) and writing it ([`write`]), and `.ssp` archives (the `.ssd` plus the
//! units under `resources/`).
//!
//! The step size, which SSP 1.0 does not define, is kept in an annotation of type
//! `org.railcosim.experiment` on `DefaultExperiment`, which other tools ignore.

mod dom;
mod read;
mod ssv;
#[cfg(test)]
mod tests;
mod write;

use std::path::{Path, PathBuf};
use std::sync::Arc;

pub use read::{parse, NESTED_SEPARATOR};
pub use write::{to_ssd, write_ssd, write_ssp, write_ssp_folder};

use crate::fmi2::{archive, ArchiveLimits, Value};
use crate::system::{Keep, RunDefaults, System, SystemError};

const ANNOTATION_TYPE: &str = "org.railcosim.experiment";
const RUN_ANNOTATION_TYPE: &str = "org.railcosim.run";

/// Reads a system from an `.ssd` file, an `.ssp` archive, or a folder holding `SystemStructure.ssd`.
pub fn read(path: &Path) -> Result<System, SystemError> {
    let io = |action: &'static str| {
        let path = path.to_path_buf();
        move |source| SystemError::Io { path, action, source }
    };
    if path.is_dir() {
        return read(&path.join("SystemStructure.ssd"));
    }
    let is_archive = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
    if is_archive {
        let temp = tempfile::Builder::new()
            .prefix("railcosim-ssp-")
            .tempdir()
            .map_err(io("cannot create a temporary folder"))?;
        archive::unpack(path, temp.path(), &ArchiveLimits::default()).map_err(|source| {
            SystemError::Import {
                file: path.display().to_string(),
                component: "(the .ssp archive)".to_string(),
                source: Box::new(source),
            }
        })?;
        let ssd = temp.path().join("SystemStructure.ssd");
        let text =
            std::fs::read_to_string(&ssd).map_err(io("cannot read SystemStructure.ssd in the archive"))?;
        let origin = format!("{}/SystemStructure.ssd", path.display());
        let mut system = parse(&text, &origin, temp.path())?;
        system.keep = Keep(Some(Arc::new(temp)));
        return Ok(system);
    }
    let text = std::fs::read_to_string(path).map_err(io("cannot read"))?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    parse(&text, &path.display().to_string(), &base)
}

fn attr<'a>(attrs: &'a [(String, String)], name: &str) -> Option<&'a str> {
    attrs.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
}

/// The run settings of an `rc:Run` annotation element.
fn run_defaults(attrs: &[(String, String)]) -> Result<RunDefaults, String> {
    let number = |key: &str| -> Result<Option<f64>, String> {
        attr(attrs, key)
            .map(|t| {
                t.trim()
                    .parse::<f64>()
                    .map_err(|_| format!("{key}=\"{t}\" is not a number"))
            })
            .transpose()
    };
    let list = |key: &str, separator: char| -> Vec<String> {
        attr(attrs, key)
            .map(|t| {
                t.split(separator)
                    .map(str::trim)
                    .filter(|x| !x.is_empty())
                    .map(String::from)
                    .collect()
            })
            .unwrap_or_default()
    };
    let whole = |key: &str| -> Result<Option<u32>, String> {
        attr(attrs, key)
            .map(|t| {
                t.trim()
                    .parse::<u32>()
                    .map_err(|_| format!("{key}=\"{t}\" is not a whole number"))
            })
            .transpose()
    };
    Ok(RunDefaults {
        algorithm: attr(attrs, "algorithm").map(String::from),
        rtol: number("rtol")?,
        atol: number("atol")?,
        tolerance_scale: attr(attrs, "toleranceScale").map(String::from),
        max_iterations: whole("maxIterations")?,
        predictor: attr(attrs, "predictor").map(String::from),
        quasi_newton: whole("quasiNewton")?,
        mixing: attr(attrs, "mixing").map(String::from),
        order: list("order", ','),
        iterate: list("iterate", ','),
        record: list("record", ' '),
        report: attr(attrs, "report").map(String::from),
    })
}

/// The `rc:Run` annotation element of `run`.
fn run_element(run: &RunDefaults) -> String {
    let mut s = String::from("<rc:Run xmlns:rc=\"urn:railcosim:run\"");
    let mut put = |key: &str, value: String| s.push_str(&format!(" {key}=\"{}\"", escape(&value)));
    if let Some(a) = &run.algorithm {
        put("algorithm", a.clone());
    }
    if let Some(x) = run.rtol {
        put("rtol", real_text(x));
    }
    if let Some(x) = run.atol {
        put("atol", real_text(x));
    }
    if let Some(s) = &run.tolerance_scale {
        put("toleranceScale", s.clone());
    }
    if let Some(n) = run.max_iterations {
        put("maxIterations", n.to_string());
    }
    if let Some(p) = &run.predictor {
        put("predictor", p.clone());
    }
    if let Some(n) = run.quasi_newton {
        put("quasiNewton", n.to_string());
    }
    if let Some(m) = &run.mixing {
        put("mixing", m.clone());
    }
    if !run.order.is_empty() {
        put("order", run.order.join(","));
    }
    if !run.iterate.is_empty() {
        put("iterate", run.iterate.join(","));
    }
    if !run.record.is_empty() {
        put("record", run.record.join(" "));
    }
    if let Some(r) = &run.report {
        put("report", r.clone());
    }
    s.push_str("/>");
    s
}

/// A component `source` as a path: relative to `base` unless absolute; `file:` URIs are decoded.
fn resolve_source(base: &Path, source: &str) -> PathBuf {
    let path = source
        .strip_prefix("file://")
        .or_else(|| source.strip_prefix("file:"))
        .unwrap_or(source);
    let decoded = percent_decode(path);
    let p = Path::new(&decoded);
    if p.is_absolute() {
        p.to_path_buf()
    } else {
        base.join(p)
    }
}

fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if let (b'%', Some(&[hi, lo])) = (bytes[i], bytes.get(i + 1..i + 3)) {
            if let (Some(hi), Some(lo)) = (hex_digit(hi), hex_digit(lo)) {
                out.push(hi << 4 | lo);
                i += 3;
                continue;
            }
        }
        out.push(bytes[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The value of one hexadecimal digit.
fn hex_digit(b: u8) -> Option<u8> {
    char::from(b).to_digit(16).and_then(|d| u8::try_from(d).ok())
}

fn escape(text: &str) -> String {
    quick_xml::escape::escape(text).into_owned()
}

fn value_element(value: &Value, unit: Option<&str>) -> String {
    match value {
        Value::Real(x) => match unit {
            Some(u) => format!("<ssv:Real value=\"{}\" unit=\"{}\"/>", real_text(*x), escape(u)),
            None => format!("<ssv:Real value=\"{}\"/>", real_text(*x)),
        },
        Value::Integer(i) => format!("<ssv:Integer value=\"{i}\"/>"),
        Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
        Value::String(s) => format!("<ssv:String value=\"{}\"/>", escape(s)),
    }
}

/// A Real in the shortest text that reads back to the same number (xs:double syntax).
fn real_text(x: f64) -> String {
    if x.is_nan() {
        "NaN".into()
    } else if x.is_infinite() {
        if x > 0.0 {
            "INF".into()
        } else {
            "-INF".into()
        }
    } else {
        format!("{x:?}")
    }
}
