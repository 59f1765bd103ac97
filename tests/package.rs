//! The packager on a fake workspace: no cargo build, a fake shared library, real archive checks.

#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use std::collections::BTreeSet;
use std::fs;
use std::io::Read;
use std::path::{Path, PathBuf};

use railcosim::package::{package_units, PackageError, PackageOptions};

const FAKE_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Fake &amp; Friends" guid="{00000000-0000-5000-8000-000000000001}"
  description="A unit that does nothing" generationTool="railcosim tests" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="fake" canHandleVariableCommunicationStepSize="true"
    canGetAndSetFMUstate="true" canSerializeFMUstate="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
  </UnitDefinitions>
  <LogCategories><Category name="logAll"/></LogCategories>
  <DefaultExperiment startTime="0" stopTime="2.5" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="force" valueReference="0" causality="input" description="load &lt;F&gt;">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gap.x[1]" valueReference="1" causality="output" initial="exact">
      <Real unit="m" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="mode&lt;n&gt;" valueReference="2" causality="parameter" variability="fixed">
      <Integer start="3"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#;

const FRAGMENT: &str = "<p>The fake unit obeys <em>x</em>(t) = x<sub>0</sub> &minus; F/k.</p>\n";

/// A temporary workspace with one unit `id` (modelIdentifier `model_identifier`) and its library.
struct Workspace {
    dir: tempfile::TempDir,
}

impl Workspace {
    fn new() -> Workspace {
        let ws = Workspace {
            dir: tempfile::tempdir().unwrap(),
        };
        ws.add_unit("fake", FAKE_XML);
        ws
    }

    fn root(&self) -> &Path {
        self.dir.path()
    }

    fn add_unit(&self, id: &str, xml: &str) {
        let root = self.root();
        fs::create_dir_all(root.join("modelDescription")).unwrap();
        fs::write(root.join("modelDescription").join(format!("{id}.xml")), xml).unwrap();
        let unit = root.join("fmu").join(id);
        fs::create_dir_all(unit.join("doc")).unwrap();
        fs::write(unit.join("doc/model.html"), FRAGMENT).unwrap();
        fs::create_dir_all(unit.join("resources/sub/dir")).unwrap();
        fs::write(unit.join("resources/modes.csv"), "mode,frequency\n1,2.5\n").unwrap();
        fs::write(unit.join("resources/sub/dir/data.txt"), "deep").unwrap();
        fs::create_dir_all(self.library_dir()).unwrap();
        fs::write(
            self.library_dir().join(format!("lib{id}.so")),
            format!("\x7fELF fake library of {id}"),
        )
        .unwrap();
    }

    fn library_dir(&self) -> PathBuf {
        self.root().join("libs")
    }

    fn out(&self) -> PathBuf {
        self.root().join("out")
    }

    fn options(&self) -> PackageOptions {
        PackageOptions {
            root: self.root().to_path_buf(),
            out: self.out(),
            units: Vec::new(),
            build: false,
            library_dir: Some(self.library_dir()),
        }
    }
}

fn entries(fmu: &Path) -> zip::ZipArchive<fs::File> {
    zip::ZipArchive::new(fs::File::open(fmu).unwrap()).unwrap()
}

fn read_entry(archive: &mut zip::ZipArchive<fs::File>, name: &str) -> Vec<u8> {
    let mut entry = archive.by_name(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    let mut bytes = Vec::new();
    entry.read_to_end(&mut bytes).unwrap();
    bytes
}

#[test]
fn writes_an_fmu_with_the_standard_layout() {
    let ws = Workspace::new();
    let written = package_units(&ws.options()).unwrap();
    let fmu = ws.out().join("fake.fmu");
    assert_eq!(written, vec![fmu.clone()]);

    let mut archive = entries(&fmu);
    let names: BTreeSet<String> = archive.file_names().map(str::to_string).collect();
    let expected: BTreeSet<String> = [
        "modelDescription.xml",
        "binaries/linux64/fake.so",
        "documentation/index.html",
        "resources/modes.csv",
        "resources/sub/dir/data.txt",
    ]
    .into_iter()
    .map(str::to_string)
    .collect();
    assert_eq!(names, expected);
    for i in 0..archive.len() {
        let entry = archive.by_index(i).unwrap();
        assert!(!entry.name().contains('\\'), "{}", entry.name());
        assert!(!entry.name().starts_with('/'), "{}", entry.name());
        assert_eq!(
            entry.compression(),
            zip::CompressionMethod::Deflated,
            "{}",
            entry.name()
        );
        let mode = entry.unix_mode().unwrap_or(0);
        assert_ne!(mode & 0o170000, 0o120000, "{} is a link", entry.name());
        assert!(entry.is_file(), "{}", entry.name());
    }

    assert_eq!(
        read_entry(&mut archive, "modelDescription.xml"),
        FAKE_XML.as_bytes(),
        "byte-identical"
    );
    assert_eq!(
        read_entry(&mut archive, "binaries/linux64/fake.so"),
        fs::read(ws.library_dir().join("libfake.so")).unwrap()
    );
    assert_eq!(
        read_entry(&mut archive, "resources/modes.csv"),
        b"mode,frequency\n1,2.5\n"
    );
    assert_eq!(read_entry(&mut archive, "resources/sub/dir/data.txt"), b"deep");

    // Nothing half-written is left beside the archive.
    let leftovers: Vec<_> = fs::read_dir(ws.out())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(leftovers, vec![std::ffi::OsString::from("fake.fmu")]);
}

#[test]
fn documentation_lists_every_variable_and_embeds_the_fragment() {
    let ws = Workspace::new();
    package_units(&ws.options()).unwrap();
    let mut archive = entries(&ws.out().join("fake.fmu"));
    let html = String::from_utf8(read_entry(&mut archive, "documentation/index.html")).unwrap();
    assert!(html.starts_with("<!DOCTYPE html>"));
    assert!(html.contains("<title>Fake &amp; Friends"), "title escaped");
    assert!(html.contains("A unit that does nothing"));
    for name in ["force", "gap.x[1]", "mode&lt;n&gt;"] {
        assert!(
            html.contains(&format!("<code>{name}</code>")),
            "variable {name} missing"
        );
    }
    assert!(!html.contains("mode<n>"), "names are escaped");
    assert!(html.contains("load &lt;F&gt;"), "descriptions are escaped");
    assert!(html.contains("0.25"), "start values shown");
    assert!(html.contains(FRAGMENT.trim_end()), "fragment verbatim");
    assert!(html.contains("kg·m·s<sup>-2</sup>"), "unit table");
    assert!(html.contains("2.5"), "default experiment");
    for forbidden in ["<script", "http://", "https://", "<link"] {
        assert!(!html.contains(forbidden), "not self-contained: {forbidden}");
    }
}

#[test]
fn a_missing_doc_fragment_fails_naming_the_file() {
    let ws = Workspace::new();
    fs::remove_file(ws.root().join("fmu/fake/doc/model.html")).unwrap();
    let err = package_units(&ws.options()).unwrap_err();
    assert!(matches!(err, PackageError::MissingDoc { .. }), "{err:?}");
    assert!(err.to_string().contains("fmu/fake/doc/model.html"), "{err}");
    assert!(!ws.out().join("fake.fmu").exists());
}

#[test]
fn a_fragment_with_external_references_fails() {
    let ws = Workspace::new();
    fs::write(
        ws.root().join("fmu/fake/doc/model.html"),
        "<img src=\"https://example.org/eq.png\">",
    )
    .unwrap();
    let err = package_units(&ws.options()).unwrap_err();
    assert!(matches!(err, PackageError::DocNotSelfContained { .. }), "{err:?}");
    assert!(err.to_string().contains("model.html"), "{err}");
}

#[test]
fn a_mismatched_model_identifier_fails_naming_the_file() {
    let ws = Workspace::new();
    ws.add_unit("other", FAKE_XML);
    let mut options = ws.options();
    options.units = vec!["other".to_string()];
    let err = package_units(&options).unwrap_err();
    assert!(matches!(err, PackageError::IdentifierMismatch { .. }), "{err:?}");
    let text = err.to_string();
    assert!(
        text.contains("modelDescription/other.xml") && text.contains("\"fake\""),
        "{text}"
    );
}

#[test]
fn an_invalid_description_fails_naming_file_line_and_rule() {
    let ws = Workspace::new();
    let broken = FAKE_XML.replace(
        r#"causality="input" description"#,
        r#"causality="input" variability="constant" description"#,
    );
    fs::write(ws.root().join("modelDescription/fake.xml"), broken).unwrap();
    let err = package_units(&ws.options()).unwrap_err();
    let text = err.to_string();
    assert!(text.contains("modelDescription/fake.xml:13:"), "{text}");
    assert!(text.contains("causality/variability"), "{text}");
}

#[test]
fn units_can_be_selected_and_unknown_ones_are_reported() {
    let ws = Workspace::new();
    ws.add_unit(
        "second",
        &FAKE_XML.replace("modelIdentifier=\"fake\"", "modelIdentifier=\"second\""),
    );
    let all = package_units(&ws.options()).unwrap();
    assert_eq!(all, vec![ws.out().join("fake.fmu"), ws.out().join("second.fmu")]);

    let mut options = ws.options();
    options.units = vec!["second".to_string()];
    options.out = ws.root().join("only");
    assert_eq!(
        package_units(&options).unwrap(),
        vec![ws.root().join("only/second.fmu")]
    );

    options.units = vec!["nope".to_string()];
    let err = package_units(&options).unwrap_err();
    let text = err.to_string();
    assert!(text.contains("nope") && text.contains("fake, second"), "{text}");
}

#[test]
fn no_units_is_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let mut options = PackageOptions::new(dir.path());
    options.build = false;
    let err = package_units(&options).unwrap_err();
    assert!(matches!(err, PackageError::NoUnits { .. }), "{err:?}");
}

#[test]
fn a_missing_library_fails_and_keeps_the_previous_archive() {
    let ws = Workspace::new();
    package_units(&ws.options()).unwrap();
    let before = fs::read(ws.out().join("fake.fmu")).unwrap();
    fs::remove_file(ws.library_dir().join("libfake.so")).unwrap();
    let err = package_units(&ws.options()).unwrap_err();
    assert!(err.to_string().contains("libfake.so"), "{err}");
    assert_eq!(fs::read(ws.out().join("fake.fmu")).unwrap(), before);
}

#[test]
fn archives_are_reproducible_and_replace_old_ones() {
    let ws = Workspace::new();
    package_units(&ws.options()).unwrap();
    let first = fs::read(ws.out().join("fake.fmu")).unwrap();
    package_units(&ws.options()).unwrap();
    assert_eq!(fs::read(ws.out().join("fake.fmu")).unwrap(), first);
}

#[test]
fn units_without_resources_are_packaged() {
    let ws = Workspace::new();
    fs::remove_dir_all(ws.root().join("fmu/fake/resources")).unwrap();
    package_units(&ws.options()).unwrap();
    let archive = entries(&ws.out().join("fake.fmu"));
    assert!(archive.file_names().all(|n| !n.starts_with("resources/")));
    assert_eq!(archive.len(), 3);
}

#[cfg(unix)]
#[test]
fn links_in_resources_are_refused() {
    let ws = Workspace::new();
    std::os::unix::fs::symlink("/etc/hostname", ws.root().join("fmu/fake/resources/link")).unwrap();
    let err = package_units(&ws.options()).unwrap_err();
    assert!(matches!(err, PackageError::ResourceLink { .. }), "{err:?}");
    assert!(err.to_string().contains("resources/link"), "{err}");
}

/// The committed descriptions of this workspace (whichever exist) are valid FMI 2.0 for the importer,
/// with a modelIdentifier matching their file name.
#[test]
fn committed_descriptions_are_valid() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    let Ok(entries) = fs::read_dir(&dir) else { return };
    for entry in entries {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "xml") {
            let md = railcosim::fmi2::ModelDescription::from_file(&path).unwrap_or_else(|e| panic!("{e}"));
            let stem = path.file_stem().unwrap().to_str().unwrap();
            assert_eq!(md.co_simulation.model_identifier, stem, "{}", path.display());
        }
    }
}
