//! Writing `.ssd` files and `.ssp` archives (flat systems: components, connectors, connections with
//! their transformations and declared units, inline parameter values).

use std::collections::{HashMap, HashSet};
use std::io::Write;
use std::path::{Path, PathBuf};

use super::{escape, real_text, run_element, value_element, ANNOTATION_TYPE, RUN_ANNOTATION_TYPE};
use crate::fmi2::{BaseUnit, Causality, Fmu};
use crate::system::{Component, NamedUnit, System, SystemError};

/// The `ssd:Units` element defining every unit the connectors and parameters declare (empty if none).
fn units_element(system: &System) -> String {
    let mut units: Vec<&NamedUnit> = Vec::new();
    let declared = system
        .connections
        .iter()
        .flat_map(|k| [&k.transformation.from_unit, &k.transformation.to_unit])
        .flatten()
        .chain(system.parameter_units.iter().map(|(_, _, u)| u));
    for u in declared {
        if !units.iter().any(|v| v.name == u.name) {
            units.push(u);
        }
    }
    if units.is_empty() {
        return String::new();
    }
    let mut s = String::from("  <ssd:Units>\n");
    for u in units {
        s.push_str(&format!("    <ssc:Unit name=\"{}\">", escape(&u.name)));
        if let Some(b) = &u.base {
            s.push_str(&base_unit_element(b));
        }
        s.push_str("</ssc:Unit>\n");
    }
    s.push_str("  </ssd:Units>\n");
    s
}

fn base_unit_element(b: &BaseUnit) -> String {
    let mut s = String::from("<ssc:BaseUnit");
    for (symbol, e) in b.exponents() {
        if e != 0 {
            s.push_str(&format!(" {symbol}=\"{e}\""));
        }
    }
    s.push_str(&format!(
        " factor=\"{}\" offset=\"{}\"/>",
        real_text(b.factor),
        real_text(b.offset)
    ));
    s
}

/// The `.ssd` text of `system`; `source_of` gives each component's `source` attribute. Connectors are
/// written for the connected variables and the parameters, typed from the opened units where given.
pub fn to_ssd(system: &System, source_of: &dyn Fn(&Component) -> String, units: Option<&[Fmu]>) -> String {
    let mut s = String::new();
    s.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    s.push_str(&format!(
        "<ssd:SystemStructureDescription xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" version=\"1.0\" name=\"{}\" \
         generationTool=\"railcosim\">\n",
        escape(&system.name)
    ));
    s.push_str(&format!("  <ssd:System name=\"{}\">\n", escape(&system.name)));
    s.push_str("    <ssd:Elements>\n");
    for (i, c) in system.components.iter().enumerate() {
        s.push_str(&format!(
            "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"{}\">\n",
            escape(&c.name),
            escape(&source_of(c))
        ));
        let mut connectors: Vec<(String, &'static str)> = Vec::new();
        let mut declared: HashMap<String, String> = HashMap::new();
        let mut seen = HashSet::new();
        for k in &system.connections {
            let t = &k.transformation;
            for (end, kind, unit) in [(&k.from, "output", &t.from_unit), (&k.to, "input", &t.to_unit)] {
                if end.component == c.name {
                    if let Some(u) = unit {
                        declared.insert(end.variable.clone(), u.name.clone());
                    }
                    if seen.insert(end.variable.clone()) {
                        connectors.push((end.variable.clone(), kind));
                    }
                }
            }
        }
        let fmu = units.and_then(|u| u.get(i));
        let typed = |name: &str, default_kind: &'static str| -> (String, Option<&'static str>) {
            let Some(v) = fmu.and_then(|f| f.description().variable(name)) else {
                return (default_kind.to_string(), None);
            };
            let kind = match v.causality {
                Causality::Input => "input",
                Causality::Output => "output",
                Causality::Parameter => "parameter",
                Causality::CalculatedParameter => "calculatedParameter",
                _ => default_kind,
            };
            let ty = match v.kind.type_name() {
                "Real" => "Real",
                "Integer" => "Integer",
                "Boolean" => "Boolean",
                "String" => "String",
                _ => "Integer",
            };
            (kind.to_string(), Some(ty))
        };
        if !connectors.is_empty() {
            s.push_str("        <ssd:Connectors>\n");
            for (name, kind) in &connectors {
                let (kind, ty) = typed(name, kind);
                if let Some(unit) = declared.get(name) {
                    s.push_str(&format!(
                        "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:Real unit=\"{}\"/></ssd:Connector>\n",
                        escape(name),
                        escape(unit)
                    ));
                    continue;
                }
                match ty {
                    Some(ty) => s.push_str(&format!(
                        "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:{ty}/></ssd:Connector>\n",
                        escape(name)
                    )),
                    None => s.push_str(&format!(
                        "          <ssd:Connector name=\"{}\" kind=\"{kind}\"/>\n",
                        escape(name)
                    )),
                }
            }
            s.push_str("        </ssd:Connectors>\n");
        }
        if !c.parameters.is_empty() {
            s.push_str("        <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            <ssd:ParameterValues>\n");
            s.push_str(&format!(
                "              <ssv:ParameterSet version=\"1.0\" name=\"{}\">\n                <ssv:Parameters>\n",
                escape(&c.name)
            ));
            for (name, value) in &c.parameters {
                let unit = system
                    .parameter_units
                    .iter()
                    .find(|(comp, p, _)| *comp == c.name && p == name)
                    .map(|(_, _, u)| u.name.as_str());
                s.push_str(&format!(
                    "                  <ssv:Parameter name=\"{}\">{}</ssv:Parameter>\n",
                    escape(name),
                    value_element(value, unit)
                ));
            }
            s.push_str("                </ssv:Parameters>\n              </ssv:ParameterSet>\n");
            s.push_str("            </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        </ssd:ParameterBindings>\n");
        }
        s.push_str("      </ssd:Component>\n");
    }
    s.push_str("    </ssd:Elements>\n");
    if !system.connections.is_empty() {
        s.push_str("    <ssd:Connections>\n");
        for k in &system.connections {
            let t = &k.transformation;
            s.push_str(&format!(
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"{}",
                escape(&k.from.component),
                escape(&k.from.variable),
                escape(&k.to.component),
                escape(&k.to.variable),
                if t.convert_units { "" } else { " suppressUnitConversion=\"true\"" }
            ));
            if t.is_identity() {
                s.push_str("/>\n");
            } else {
                s.push_str(&format!(
                    ">\n        <ssc:LinearTransformation factor=\"{}\" offset=\"{}\"/>\n      </ssd:Connection>\n",
                    real_text(t.factor),
                    real_text(t.offset)
                ));
            }
        }
        s.push_str("    </ssd:Connections>\n");
    }
    s.push_str("  </ssd:System>\n");
    s.push_str(&units_element(system));
    let e = system.experiment;
    if e.start.is_some() || e.stop.is_some() || e.step.is_some() || !system.run.is_empty() {
        s.push_str("  <ssd:DefaultExperiment");
        if let Some(t) = e.start {
            s.push_str(&format!(" startTime=\"{}\"", real_text(t)));
        }
        if let Some(t) = e.stop {
            s.push_str(&format!(" stopTime=\"{}\"", real_text(t)));
        }
        let mut annotations = String::new();
        if let Some(h) = e.step {
            annotations.push_str(&format!(
                "      <ssc:Annotation type=\"{ANNOTATION_TYPE}\">\n        \
                 <rc:Experiment xmlns:rc=\"urn:railcosim:experiment\" stepSize=\"{}\"/>\n      </ssc:Annotation>\n",
                real_text(h)
            ));
        }
        if !system.run.is_empty() {
            annotations.push_str(&format!(
                "      <ssc:Annotation type=\"{RUN_ANNOTATION_TYPE}\">\n        {}\n      </ssc:Annotation>\n",
                run_element(&system.run)
            ));
        }
        if annotations.is_empty() {
            s.push_str("/>\n");
        } else {
            s.push_str(&format!(
                ">\n    <ssd:Annotations>\n{annotations}    </ssd:Annotations>\n  </ssd:DefaultExperiment>\n"
            ));
        }
    }
    s.push_str("</ssd:SystemStructureDescription>\n");
    s
}

/// Writes `system` to the `.ssd` file `path`, with sources relative to its folder where possible.
pub fn write_ssd(system: &System, path: &Path, units: Option<&[Fmu]>) -> Result<(), SystemError> {
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    let base = base.canonicalize().unwrap_or(base);
    let source_of = |c: &Component| {
        let source = c.source.canonicalize().unwrap_or_else(|_| c.source.clone());
        match source.strip_prefix(&base) {
            Ok(relative) => relative.to_string_lossy().replace('\\', "/"),
            Err(_) => source.to_string_lossy().into_owned(),
        }
    };
    let text = to_ssd(system, &source_of, units);
    std::fs::write(path, text).map_err(|source| SystemError::Io {
        path: path.to_path_buf(),
        action: "cannot write",
        source,
    })
}

/// Each distinct unit source with its name inside an `.ssp`: `resources/<file stem>.fmu`.
fn resource_names(system: &System) -> Vec<(PathBuf, String)> {
    let mut names: Vec<(PathBuf, String)> = Vec::new();
    for c in &system.components {
        if names.iter().any(|(p, _)| p == &c.source) {
            continue;
        }
        let stem = c
            .source
            .file_stem()
            .map_or("unit".to_string(), |s| s.to_string_lossy().into_owned());
        let mut name = format!("resources/{stem}.fmu");
        let mut n = 2;
        while names.iter().any(|(_, m)| m == &name) {
            name = format!("resources/{stem}-{n}.fmu");
            n += 1;
        }
        names.push((c.source.clone(), name));
    }
    names
}

/// The `.ssd` text of `system` with its units under `names`, and each unit's bytes (folders zipped).
fn packed(system: &System, units: Option<&[Fmu]>) -> std::io::Result<(String, Vec<(String, Vec<u8>)>)> {
    let names = resource_names(system);
    let source_of = |c: &Component| {
        names
            .iter()
            .find(|(p, _)| p == &c.source)
            .map(|(_, n)| n.clone())
            .unwrap_or_default()
    };
    let ssd = to_ssd(system, &source_of, units);
    let mut files = Vec::new();
    for (source, name) in &names {
        let bytes = if source.is_dir() {
            zip_folder_to_bytes(source)?
        } else {
            std::fs::read(source)?
        };
        files.push((name.clone(), bytes));
    }
    Ok((ssd, files))
}

/// Writes `system` as an `.ssp` archive: `SystemStructure.ssd` and each distinct unit as
/// `resources/<file name>` (units given as folders are zipped).
pub fn write_ssp(system: &System, path: &Path, units: Option<&[Fmu]>) -> Result<(), SystemError> {
    let io = |action: &'static str| {
        let path = path.to_path_buf();
        move |source| SystemError::Io { path, action, source }
    };
    let zip_io = |e: zip::result::ZipError| std::io::Error::other(e.to_string());
    let (ssd, files) = packed(system, units).map_err(io("cannot read a unit"))?;
    let file = std::fs::File::create(path).map_err(io("cannot create"))?;
    let mut zip = zip::ZipWriter::new(file);
    let options =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    // The units are zip archives already: deflating them again costs time and saves nothing.
    let stored = options.compression_method(zip::CompressionMethod::Stored);
    zip.start_file("SystemStructure.ssd", options)
        .map_err(zip_io)
        .map_err(io("cannot write"))?;
    zip.write_all(ssd.as_bytes()).map_err(io("cannot write"))?;
    for (name, bytes) in &files {
        zip.start_file(name.as_str(), stored)
            .map_err(zip_io)
            .map_err(io("cannot write"))?;
        zip.write_all(bytes).map_err(io("cannot write"))?;
    }
    zip.finish().map_err(zip_io).map_err(io("cannot write"))?;
    Ok(())
}

/// Writes `system` as an unpacked SSP: the folder `root` with `SystemStructure.ssd` and
/// `resources/<unit>.fmu` (what [`read`] takes as a folder).
pub fn write_ssp_folder(system: &System, root: &Path, units: Option<&[Fmu]>) -> Result<(), SystemError> {
    let io = |path: &Path, action: &'static str| {
        let path = path.to_path_buf();
        move |source| SystemError::Io { path, action, source }
    };
    let (ssd, files) = packed(system, units).map_err(io(root, "cannot read a unit"))?;
    let resources = root.join("resources");
    std::fs::create_dir_all(&resources).map_err(io(&resources, "cannot create"))?;
    let ssd_path = root.join("SystemStructure.ssd");
    std::fs::write(&ssd_path, ssd).map_err(io(&ssd_path, "cannot write"))?;
    for (name, bytes) in files {
        let path = root.join(name);
        std::fs::write(&path, bytes).map_err(io(&path, "cannot write"))?;
    }
    Ok(())
}

fn zip_folder_to_bytes(folder: &Path) -> std::io::Result<Vec<u8>> {
    let zip_io = |e: zip::result::ZipError| std::io::Error::other(e.to_string());
    let mut zip = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let options =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut stack = vec![folder.to_path_buf()];
    let mut files = Vec::new();
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir)? {
            let path = entry?.path();
            if path.is_dir() {
                stack.push(path);
            } else {
                files.push(path);
            }
        }
    }
    files.sort();
    for path in files {
        let Ok(relative) = path.strip_prefix(folder) else {
            continue;
        };
        zip.start_file(relative.to_string_lossy().replace('\\', "/"), options)
            .map_err(zip_io)?;
        zip.write_all(&std::fs::read(&path)?)?;
    }
    Ok(zip.finish().map_err(zip_io)?.into_inner())
}
