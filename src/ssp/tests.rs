//! Unit tests of the SSP reader and writer on hand-written text.
#![allow(clippy::unwrap_used, clippy::panic)]

use std::path::Path;

use super::*;
use crate::system::RunDefaults;

#[test]
fn round_trip_in_text() {
    let system = System::builder("s")
        .component("a", "/units/a.fmu")
        .component("b", "/units/a.fmu")
        .parameter("a.k", 39.47841760435743)
        .parameter("a.n", 3)
        .parameter("b.flag", true)
        .parameter("b.label", "x<y & \"z\"")
        .connect("a.x", "b.x_in")
        .connect("b.F_out", "a.F_in")
        .experiment(0.0, 2.5, 1e-3)
        .build()
        .unwrap_or_else(|e| panic!("{e}"));
    let mut system = system;
    system.run = RunDefaults {
        algorithm: Some("iterative".into()),
        rtol: Some(1e-4),
        atol: Some(1e-7),
        tolerance_scale: Some("peak".into()),
        max_iterations: Some(30),
        predictor: Some("linear".into()),
        quasi_newton: Some(2),
        mixing: Some("adaptive".into()),
        order: vec!["b".into(), "a".into()],
        iterate: vec!["a".into(), "b".into()],
        record: vec!["a.x".into(), "b.*".into()],
        report: Some("train-bridge".into()),
    };
    let text = to_ssd(&system, &|c| c.source.display().to_string(), None);
    let back = parse(&text, "mem.ssd", Path::new("/")).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(back.components, system.components);
    assert_eq!(back.connections, system.connections);
    assert_eq!(back.experiment, system.experiment);
    assert_eq!(back.run, system.run);
    assert_eq!(back.name, "s");
}

#[test]
fn errors_name_file_and_element() {
    let bad = "<ssd:SystemStructureDescription xmlns:ssd=\"x\" version=\"1.0\" name=\"s\">\n<ssd:System name=\"s\">\n<ssd:Connections>\n<ssd:Connection startConnector=\"x\" endElement=\"b\" endConnector=\"u\"/>\n</ssd:Connections></ssd:System></ssd:SystemStructureDescription>";
    let err = parse(bad, "bad.ssd", Path::new("/"))
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(err.contains("bad.ssd: <Connection> at line 4"), "{err}");
    let malformed = "<ssd:SystemStructureDescription version=\"1.0\" name=\"s\"><a></b>";
    let err = parse(malformed, "m.ssd", Path::new("/"))
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(err.contains("malformed XML"), "{err}");
}

#[test]
fn percent_decoding_never_splits_a_character() {
    // Found by the ssp fuzz target: a '%' followed by a multi-byte character sliced the text
    // inside that character and panicked.
    assert_eq!(percent_decode("/units/b%2ɜ.fmu"), "/units/b%2ɜ.fmu");
    assert_eq!(percent_decode("%ɜ"), "%ɜ");
    assert_eq!(percent_decode("b%20c%2F%41"), "b c/A");
    assert_eq!(percent_decode("%+1%4"), "%+1%4");
    assert_eq!(percent_decode("%e2%82%ac%"), "€%");
}

const NS: &str = "xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\" \
    xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\" \
    xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"";

fn parse_ok(text: &str, base: &Path) -> System {
    parse(text, "mem.ssd", base).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn a_referenced_ssd_is_a_nested_system_and_system_parameters_follow_connectors() {
    let dir = tempfile::tempdir().unwrap();
    let inner = format!(
        "<ssd:SystemStructureDescription {NS} version=\"1.0\" name=\"inner\"><ssd:System name=\"inner\">\
         <ssd:Connectors><ssd:Connector name=\"u\" kind=\"input\"/><ssd:Connector name=\"gain\" kind=\"parameter\"/></ssd:Connectors>\
         <ssd:Elements><ssd:Component name=\"c\" source=\"c.fmu\"/></ssd:Elements>\
         <ssd:Connections><ssd:Connection startConnector=\"u\" endElement=\"c\" endConnector=\"x\"/>\
         <ssd:Connection startConnector=\"gain\" endElement=\"c\" endConnector=\"k\"/></ssd:Connections>\
         </ssd:System></ssd:SystemStructureDescription>"
    );
    std::fs::create_dir_all(dir.path().join("sub")).unwrap();
    std::fs::write(dir.path().join("sub/inner.ssd"), inner).unwrap();
    let outer = format!(
        "<ssd:SystemStructureDescription {NS} version=\"1.0\" name=\"outer\"><ssd:System name=\"outer\">\
         <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version=\"1.0\" name=\"p\">\
         <ssv:Parameters><ssv:Parameter name=\"s.gain\"><ssv:Real value=\"2.5\"/></ssv:Parameter>\
         <ssv:Parameter name=\"a.mode\"><ssv:Enumeration value=\"3\"/></ssv:Parameter></ssv:Parameters>\
         </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>\
         <ssd:Elements><ssd:Component name=\"a\" source=\"a.fmu\"/>\
         <ssd:Component name=\"s\" type=\"application/x-ssp-definition\" source=\"sub/inner.ssd\"/></ssd:Elements>\
         <ssd:Connections><ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"s\" endConnector=\"u\"/></ssd:Connections>\
         </ssd:System></ssd:SystemStructureDescription>"
    );
    let system = parse_ok(&outer, dir.path());
    let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(names, ["a", "s_c"]);
    assert_eq!(
        system.components[1].source,
        dir.path().join("sub/c.fmu"),
        "relative to the inner .ssd"
    );
    assert_eq!(system.connections.len(), 1);
    assert_eq!(system.connections[0].from.to_string(), "a.y");
    assert_eq!(system.connections[0].to.to_string(), "s_c.x");
    assert_eq!(
        system.components[0].parameters,
        vec![("mode".to_string(), Value::Integer(3))]
    );
    assert_eq!(
        system.components[1].parameters,
        vec![("k".to_string(), Value::Real(2.5))],
        "via s.gain"
    );
}

#[test]
fn a_transformation_and_declared_units_survive_writing_and_reading() {
    let text = format!(
        "<ssd:SystemStructureDescription {NS} version=\"1.0\" name=\"t\"><ssd:System name=\"t\"><ssd:Elements>\
         <ssd:Component name=\"a\" source=\"a.fmu\"><ssd:Connectors><ssd:Connector name=\"y\" kind=\"output\"><ssc:Real unit=\"mm\"/></ssd:Connector></ssd:Connectors></ssd:Component>\
         <ssd:Component name=\"b\" source=\"b.fmu\"/></ssd:Elements>\
         <ssd:Connections><ssd:Connection startElement=\"a\" startConnector=\"y\" endElement=\"b\" endConnector=\"u\" suppressUnitConversion=\"true\">\
         <ssc:LinearTransformation factor=\"0.5\" offset=\"-2\"/></ssd:Connection></ssd:Connections></ssd:System>\
         <ssd:Units><ssc:Unit name=\"mm\"><ssc:BaseUnit m=\"1\" factor=\"0.001\"/></ssc:Unit></ssd:Units>\
         </ssd:SystemStructureDescription>"
    );
    let system = parse_ok(&text, Path::new("/"));
    let t = &system.connections[0].transformation;
    assert_eq!((t.factor, t.offset, t.convert_units), (0.5, -2.0, false));
    assert_eq!(t.from_unit.as_ref().map(|u| u.name.as_str()), Some("mm"));
    let written = to_ssd(&system, &|c| c.source.display().to_string(), None);
    let back = parse_ok(&written, Path::new("/"));
    assert_eq!(back.connections, system.connections);
}
