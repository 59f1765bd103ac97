//! Accept/reject tests for the description reader, one small document per rule.

use super::*;

const HEAD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Tiny" guid="{1234}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="tiny" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Speed"><Real unit="m/s" min="0"/></SimpleType>
    <SimpleType name="Mode"><Enumeration><Item name="off" value="1"/><Item name="on" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
"#;

/// A document with the given ModelVariables body and ModelStructure body.
fn doc(variables: &str, structure: &str) -> String {
    format!(
        "{HEAD}  <ModelVariables>\n{variables}\n  </ModelVariables>\n  <ModelStructure>\n{structure}\n  </ModelStructure>\n</fmiModelDescription>\n"
    )
}

fn parse(xml: &str) -> Result<ModelDescription, DescriptionError> {
    ModelDescription::from_str(xml, "tiny.xml")
}

#[track_caller]
fn rejects(xml: &str, rule: Rule) -> DescriptionError {
    match parse(xml) {
        Ok(_) => panic!("accepted, expected a {rule} error:\n{xml}"),
        Err(e) => {
            assert_eq!(e.rule(), Some(rule), "wrong rule: {e}");
            let text = e.to_string();
            assert!(text.starts_with("tiny.xml"), "message must name the file: {text}");
            assert!(text.contains(rule.name()), "message must name the rule: {text}");
            e
        }
    }
}

const X: &str = r#"    <ScalarVariable name="x" valueReference="1" causality="output" initial="exact"><Real unit="m" start="0"/></ScalarVariable>"#;
const X_OUT: &str = r#"    <Outputs><Unknown index="1"/></Outputs>"#;

#[test]
fn accepts_a_minimal_description_and_looks_variables_up() {
    let xml = doc(
        &format!(
            "{X}\n    <ScalarVariable name=\"k\" valueReference=\"1\" causality=\"parameter\" variability=\"fixed\"><Integer start=\"3\"/></ScalarVariable>"
        ),
        X_OUT,
    );
    let md = parse(&xml).unwrap();
    assert_eq!(md.model_name, "Tiny");
    assert_eq!(md.co_simulation.model_identifier, "tiny");
    assert!(md.co_simulation.can_handle_variable_communication_step_size);
    assert!(
        !md.co_simulation.can_get_and_set_fmu_state,
        "flags default to false"
    );
    assert_eq!(md.co_simulation.max_output_derivative_order, 0);
    assert_eq!(
        md.variable_naming_convention,
        VariableNamingConvention::Structured
    );
    let x = md.variable("x").unwrap();
    assert_eq!(x.line, Some(13));
    assert_eq!(x.variability, Variability::Continuous, "default variability");
    assert_eq!(md.by_vr(BaseType::Real, 1).unwrap().name, "x");
    // Same value reference, other base type: a different variable.
    assert_eq!(md.by_vr(BaseType::Integer, 1).unwrap().name, "k");
    assert!(md.by_vr(BaseType::Boolean, 1).is_none());
    assert!(md.variable("nope").is_none());
    assert_eq!(md.unit("m/s").unwrap().base_unit.as_ref().unwrap().s, -1);
    assert_eq!(md.unit("m/s").unwrap().base_unit.as_ref().unwrap().factor, 1.0);
    assert_eq!(md.unit("m/s").unwrap().display_units[0].factor, 3.6);
    assert_eq!(md.model_structure.outputs[0].index, 1);
    assert_eq!(md.model_structure.outputs[0].dependencies, None);
}

#[test]
fn defaults_causality_to_local_and_derives_initial() {
    let xml = doc(
        &format!("{X}\n    <ScalarVariable name=\"l\" valueReference=\"2\"><Real/></ScalarVariable>"),
        X_OUT,
    );
    let md = parse(&xml).unwrap();
    let l = md.variable("l").unwrap();
    assert_eq!(l.causality, Causality::Local);
    assert_eq!(l.initial, None);
    assert_eq!(l.initial_or_default(), Some(Initial::Calculated));
}

#[test]
fn reads_from_a_file_and_names_it_in_errors() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tiny.xml");
    std::fs::write(&path, doc(X, X_OUT)).unwrap();
    assert_eq!(
        ModelDescription::from_file(&path).unwrap().origin,
        path.display().to_string()
    );
    let missing = dir.path().join("absent.xml");
    let err = ModelDescription::from_file(&missing).unwrap_err();
    assert!(matches!(err, DescriptionError::Io { .. }));
    assert!(err.to_string().contains("absent.xml"), "{err}");
}

#[test]
fn accepts_a_byte_order_mark() {
    parse(&format!("\u{feff}{}", doc(X, X_OUT))).unwrap();
}

#[test]
fn rejects_malformed_xml_with_a_line() {
    let xml = doc(X, X_OUT).replace("</ModelVariables>", "</ModelVariablez>");
    let err = rejects(&xml, Rule::Xml);
    assert_eq!(err.line(), Some(14), "{err}");
}

#[test]
fn rejects_other_fmi_versions() {
    let xml = doc(X, X_OUT).replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"");
    let err = rejects(&xml, Rule::FmiVersion);
    assert_eq!(err.line(), Some(2));
    let xml = doc(X, X_OUT).replace("fmiVersion=\"2.0\" ", "");
    rejects(&xml, Rule::Schema);
}

#[test]
fn rejects_a_missing_co_simulation_element() {
    let xml = doc(X, X_OUT).replace(
        r#"<CoSimulation modelIdentifier="tiny" canHandleVariableCommunicationStepSize="true"/>"#,
        r#"<ModelExchange modelIdentifier="tiny"/>"#,
    );
    rejects(&xml, Rule::CoSimulation);
}

#[test]
fn rejects_a_model_identifier_that_is_no_c_identifier() {
    let xml = doc(X, X_OUT).replace("modelIdentifier=\"tiny\"", "modelIdentifier=\"../tiny\"");
    rejects(&xml, Rule::ModelIdentifier);
}

#[test]
fn rejects_schema_errors_with_the_line_of_the_variable() {
    let bad = r#"    <ScalarVariable name="y" valueReference="-2"><Real/></ScalarVariable>"#;
    let err = rejects(&doc(&format!("{X}\n{bad}"), X_OUT), Rule::Schema);
    assert_eq!(err.line(), Some(14), "{err}");
    let bad = r#"    <ScalarVariable name="y" valueReference="2" causality="inputs"><Real start="1"/></ScalarVariable>"#;
    let err = rejects(&doc(&format!("{X}\n{bad}"), X_OUT), Rule::Schema);
    assert_eq!(err.line(), Some(14), "{err}");
    assert!(err.to_string().contains("inputs"), "{err}");
}

#[test]
fn rejects_variables_without_exactly_one_type() {
    let none = r#"    <ScalarVariable name="y" valueReference="2"></ScalarVariable>"#;
    rejects(&doc(&format!("{X}\n{none}"), X_OUT), Rule::VariableType);
    let two = r#"    <ScalarVariable name="y" valueReference="2"><Real/><Boolean/></ScalarVariable>"#;
    rejects(&doc(&format!("{X}\n{two}"), X_OUT), Rule::VariableType);
}

#[test]
fn rejects_duplicate_names() {
    let dup = r#"    <ScalarVariable name="x" valueReference="2"><Real/></ScalarVariable>"#;
    let err = rejects(&doc(&format!("{X}\n{dup}"), X_OUT), Rule::UniqueName);
    assert_eq!(err.line(), Some(14));
    assert!(err.to_string().contains("first at line 13"), "{err}");
}

#[test]
fn accepts_aliases_but_not_conflicting_start_values() {
    // FMI 2.0: same base type and value reference = alias of one value.
    let alias = r#"    <ScalarVariable name="x_alias" valueReference="1"><Real/></ScalarVariable>"#;
    let md = parse(&doc(&format!("{X}\n{alias}"), X_OUT)).unwrap();
    let names: Vec<&str> = md.aliases(BaseType::Real, 1).map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["x", "x_alias"]);
    assert_eq!(md.by_vr(BaseType::Real, 1).unwrap().name, "x");
    let same = r#"    <ScalarVariable name="x2" valueReference="1" initial="exact"><Real start="0"/></ScalarVariable>"#;
    parse(&doc(&format!("{X}\n{same}"), X_OUT)).unwrap();
    let conflict = r#"    <ScalarVariable name="x2" valueReference="1" initial="exact"><Real start="5"/></ScalarVariable>"#;
    let err = rejects(&doc(&format!("{X}\n{conflict}"), X_OUT), Rule::ValueReference);
    assert!(err.to_string().contains("\"x\""), "{err}");
    // Enumeration shares the Integer value references.
    let int = r#"    <ScalarVariable name="i" valueReference="7" causality="parameter" variability="fixed"><Integer start="1"/></ScalarVariable>"#;
    let en = r#"    <ScalarVariable name="e" valueReference="7" causality="parameter" variability="fixed"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>"#;
    rejects(&doc(&format!("{X}\n{int}\n{en}"), X_OUT), Rule::ValueReference);
}

fn one(attributes: &str, element: &str) -> String {
    doc(&format!("{X}\n    <ScalarVariable name=\"v\" valueReference=\"9\" {attributes}>{element}</ScalarVariable>"), X_OUT)
}

#[test]
fn applies_the_causality_variability_table() {
    let ok = [
        (
            r#"causality="parameter" variability="fixed""#,
            r#"<Real start="1"/>"#,
        ),
        (
            r#"causality="parameter" variability="tunable""#,
            r#"<Real start="1"/>"#,
        ),
        (
            r#"causality="calculatedParameter" variability="fixed""#,
            r#"<Real/>"#,
        ),
        (r#"causality="input""#, r#"<Real start="1"/>"#),
        (
            r#"causality="input" variability="discrete""#,
            r#"<Integer start="1"/>"#,
        ),
        (r#"variability="constant""#, r#"<Real start="1"/>"#),
        (r#"causality="independent""#, r#"<Real/>"#),
        (r#"variability="discrete""#, r#"<Boolean/>"#),
        (r#"causality="local" variability="tunable""#, r#"<Real/>"#),
    ];
    for (attributes, element) in ok {
        parse(&one(attributes, element)).unwrap_or_else(|e| panic!("{attributes}: {e}"));
    }
    let bad = [
        (r#"causality="parameter""#, r#"<Real start="1"/>"#),
        (
            r#"causality="parameter" variability="discrete""#,
            r#"<Real start="1"/>"#,
        ),
        (
            r#"causality="calculatedParameter" variability="constant""#,
            r#"<Real start="1"/>"#,
        ),
        (
            r#"causality="input" variability="constant""#,
            r#"<Real start="1"/>"#,
        ),
        (r#"causality="input" variability="fixed""#, r#"<Real start="1"/>"#),
        (r#"causality="independent" variability="discrete""#, r#"<Real/>"#),
        (
            r#"causality="independent" variability="discrete""#,
            r#"<Integer/>"#,
        ),
        (r#"causality="local""#, r#"<Integer/>"#),
        (r#"causality="input""#, r#"<Boolean start="true"/>"#),
    ];
    for (attributes, element) in bad {
        let err = rejects(&one(attributes, element), Rule::CausalityVariability);
        assert_eq!(err.line(), Some(14), "{err}");
    }
    let second_time = r#"    <ScalarVariable name="t" valueReference="20" causality="independent"><Real/></ScalarVariable>
    <ScalarVariable name="t2" valueReference="21" causality="independent"><Real/></ScalarVariable>"#;
    rejects(
        &doc(&format!("{X}\n{second_time}"), X_OUT),
        Rule::CausalityVariability,
    );
}

#[test]
fn applies_the_initial_table() {
    let ok = [
        (
            r#"causality="parameter" variability="fixed" initial="exact""#,
            r#"<Real start="1"/>"#,
        ),
        (
            r#"causality="calculatedParameter" variability="fixed" initial="approx""#,
            r#"<Real start="1"/>"#,
        ),
        (r#"variability="fixed" initial="calculated""#, r#"<Real/>"#),
        (r#"initial="approx""#, r#"<Real start="1"/>"#),
        (
            r#"variability="constant" initial="exact""#,
            r#"<Real start="1"/>"#,
        ),
    ];
    for (attributes, element) in ok {
        parse(&one(attributes, element)).unwrap_or_else(|e| panic!("{attributes}: {e}"));
    }
    let bad = [
        (
            r#"causality="parameter" variability="fixed" initial="approx""#,
            r#"<Real start="1"/>"#,
        ),
        (
            r#"causality="calculatedParameter" variability="fixed" initial="exact""#,
            r#"<Real start="1"/>"#,
        ),
        (r#"causality="input" initial="exact""#, r#"<Real start="1"/>"#),
        (r#"causality="independent" initial="calculated""#, r#"<Real/>"#),
        (r#"variability="constant" initial="calculated""#, r#"<Real/>"#),
        (r#"variability="tunable" initial="exact""#, r#"<Real start="1"/>"#),
    ];
    for (attributes, element) in bad {
        rejects(&one(attributes, element), Rule::Initial);
    }
}

#[test]
fn requires_and_forbids_start_values() {
    let bad = [
        (r#"causality="input""#, "<Real/>"),
        (r#"causality="parameter" variability="fixed""#, "<Real/>"),
        (r#"variability="constant""#, "<Real/>"),
        (r#"initial="exact""#, "<Real/>"),
        (r#"initial="calculated""#, r#"<Real start="1"/>"#),
        // Default initial of a continuous local is calculated: no start.
        ("", r#"<Real start="1"/>"#),
        (
            r#"causality="calculatedParameter" variability="fixed""#,
            r#"<Real start="1"/>"#,
        ),
        (r#"causality="independent""#, r#"<Real start="0"/>"#),
    ];
    for (attributes, element) in bad {
        rejects(&one(attributes, element), Rule::Start);
    }
    parse(&one(
        r#"causality="input" variability="discrete""#,
        r#"<String start="a"/>"#,
    ))
    .unwrap();
}

#[test]
fn checks_bounds() {
    parse(&one(
        r#"causality="input""#,
        r#"<Real min="0" max="2" start="1"/>"#,
    ))
    .unwrap();
    rejects(
        &one(r#"causality="input""#, r#"<Real min="0" max="2" start="3"/>"#),
        Rule::Bounds,
    );
    rejects(
        &one(r#"causality="input""#, r#"<Real min="2" max="0" start="1"/>"#),
        Rule::Bounds,
    );
    // min inherited from the declared type Speed (min 0).
    rejects(
        &one(
            r#"causality="input""#,
            r#"<Real declaredType="Speed" start="-1"/>"#,
        ),
        Rule::Bounds,
    );
    rejects(
        &one(
            r#"causality="input" variability="discrete""#,
            r#"<Integer max="2" start="3"/>"#,
        ),
        Rule::Bounds,
    );
}

#[test]
fn checks_declared_types() {
    let md = parse(&one(
        r#"causality="input""#,
        r#"<Real declaredType="Speed" start="1"/>"#,
    ))
    .unwrap();
    assert_eq!(md.effective_unit(md.variable("v").unwrap()), Some("m/s"));
    parse(&one(
        r#"causality="input" variability="discrete""#,
        r#"<Enumeration declaredType="Mode" start="1"/>"#,
    ))
    .unwrap();
    rejects(
        &one(r#"causality="input""#, r#"<Real declaredType="Nope" start="1"/>"#),
        Rule::DeclaredType,
    );
    rejects(
        &one(
            r#"causality="input" variability="discrete""#,
            r#"<Enumeration declaredType="Speed" start="1"/>"#,
        ),
        Rule::DeclaredType,
    );
    // Enumeration needs a declaredType at all.
    rejects(
        &one(
            r#"causality="input" variability="discrete""#,
            r#"<Enumeration start="1"/>"#,
        ),
        Rule::Schema,
    );
}

#[test]
fn checks_units() {
    parse(&one(
        r#"causality="input""#,
        r#"<Real unit="m/s" displayUnit="km/h" start="1"/>"#,
    ))
    .unwrap();
    let err = rejects(
        &one(r#"causality="input""#, r#"<Real unit="N" start="1"/>"#),
        Rule::Unit,
    );
    assert!(err.to_string().contains("\"N\""), "{err}");
    rejects(
        &one(
            r#"causality="input""#,
            r#"<Real unit="m" displayUnit="km/h" start="1"/>"#,
        ),
        Rule::Unit,
    );
    let xml = one(r#"causality="input""#, r#"<Real start="1"/>"#).replace(
        r#"<Unit name="m"><BaseUnit m="1"/></Unit>"#,
        r#"<Unit name="m"/><Unit name="m"/>"#,
    );
    rejects(&xml, Rule::UniqueDefinition);
    let xml = one(r#"causality="input""#, r#"<Real start="1"/>"#)
        .replace(r#"<Real unit="m/s" min="0"/>"#, r#"<Real unit="kN"/>"#);
    rejects(&xml, Rule::Unit);
}

#[test]
fn checks_derivatives() {
    let states = r#"    <ScalarVariable name="der(x)" valueReference="2" causality="output"><Real derivative="1"/></ScalarVariable>"#;
    let structure = r#"    <Outputs><Unknown index="1"/><Unknown index="2"/></Outputs>
    <Derivatives><Unknown index="2" dependencies="1" dependenciesKind="dependent"/></Derivatives>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>"#;
    let md = parse(&doc(&format!("{X}\n{states}"), structure)).unwrap();
    assert_eq!(md.model_structure.derivatives[0].dependencies, Some(vec![1]));
    assert_eq!(
        md.model_structure.derivatives[0].dependencies_kind,
        Some(vec![DependencyKind::Dependent])
    );
    let bad = states.replace("derivative=\"1\"", "derivative=\"5\"");
    rejects(&doc(&format!("{X}\n{bad}"), structure), Rule::Derivative);
    let no_derivative = structure.replace(
        "<Derivatives><Unknown index=\"2\"",
        "<Derivatives><Unknown index=\"1\"",
    );
    rejects(
        &doc(&format!("{X}\n{states}"), &no_derivative),
        Rule::ModelStructure,
    );
}

#[test]
fn checks_model_structure() {
    let y = r#"    <ScalarVariable name="y" valueReference="2" causality="output"><Real/></ScalarVariable>
    <ScalarVariable name="p" valueReference="3" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>"#;
    let vars = format!("{X}\n{y}");
    parse(&doc(
        &vars,
        r#"<Outputs><Unknown index="1"/><Unknown index="2" dependencies="" /></Outputs>"#,
    ))
    .unwrap();
    let cases = [
        // Out of range.
        r#"<Outputs><Unknown index="1"/><Unknown index="2"/><Unknown index="4"/></Outputs>"#,
        r#"<Outputs><Unknown index="1"/><Unknown index="2"/><Unknown index="0"/></Outputs>"#,
        // Not an output.
        r#"<Outputs><Unknown index="1"/><Unknown index="2"/><Unknown index="3"/></Outputs>"#,
        // An output missing.
        r#"<Outputs><Unknown index="1"/></Outputs>"#,
        // Listed twice.
        r#"<Outputs><Unknown index="1"/><Unknown index="2"/><Unknown index="2"/></Outputs>"#,
        // Bad dependencies.
        r#"<Outputs><Unknown index="1"/><Unknown index="2" dependencies="9"/></Outputs>"#,
        r#"<Outputs><Unknown index="1"/><Unknown index="2" dependencies="1 x"/></Outputs>"#,
        r#"<Outputs><Unknown index="1"/><Unknown index="2" dependencies="1" dependenciesKind="dependent fixed"/></Outputs>"#,
        r#"<Outputs><Unknown index="1"/><Unknown index="2" dependencies="1" dependenciesKind="sometimes"/></Outputs>"#,
        r#"<Outputs><Unknown index="1"/><Unknown index="2"/></Outputs><InitialUnknowns><Unknown index="7"/></InitialUnknowns>"#,
    ];
    for structure in cases {
        rejects(&doc(&vars, structure), Rule::ModelStructure);
    }
    let err = rejects(
        &doc(
            &vars,
            r#"    <Outputs><Unknown index="1"/><Unknown index="3"/></Outputs>"#,
        ),
        Rule::ModelStructure,
    );
    assert_eq!(err.line(), Some(18), "{err}");
    assert!(err.to_string().contains("\"p\""), "{err}");
}

/// A description in the style FMPy/OpenModelica write: vendor annotations, tool attributes, per-variable
/// annotations, comments, `author`/`copyright`, an unused ModelExchange element.
#[test]
fn accepts_a_realistic_tool_generated_description() {
    let xml = r#"<?xml version="1.0" encoding="UTF-8"?>
<!-- generated by a tool -->
<fmiModelDescription
  xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
  fmiVersion="2.0"
  modelName="Modelica.Mechanics.Examples.Oscillator"
  guid="{8c4e810f-3df3-4a00-8276-176fa3c9f9e0}"
  description="Damped oscillator"
  author="A. Modeller"
  copyright="(c) 2024"
  license="BSD"
  version="1.0"
  generationTool="OpenModelica Compiler OMCompiler v1.22.0"
  generationDateAndTime="2024-03-01T12:00:00Z"
  variableNamingConvention="structured"
  numberOfEventIndicators="0"
  someToolAttribute="ignored">
  <ModelExchange modelIdentifier="Oscillator"/>
  <CoSimulation
    modelIdentifier="Oscillator"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="false"
    canGetAndSetFMUstate="1"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false">
    <SourceFiles><File name="model.c"/></SourceFiles>
  </CoSimulation>
  <UnitDefinitions>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="degC"><BaseUnit K="1" offset="273.15"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Modelica.SIunits.Force"><Real quantity="Force" unit="N"/></SimpleType>
    <SimpleType name="Modelica.SIunits.Position"><Real quantity="Length" unit="m" displayUnit="mm"/></SimpleType>
    <SimpleType name="StateSelect"><Enumeration>
      <Item name="never" value="1" description="Do not use as state at all."/>
      <Item name="avoid" value="2"/>
      <Item name="default" value="3"/>
    </Enumeration></SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="logEvents"/>
    <Category name="logStatusError"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-06" stepSize="0.002"/>
  <VendorAnnotations>
    <Tool name="OpenModelica"><Settings solver="dassl" nested="deep"><Deeper/></Settings></Tool>
    <Tool name="FMPy"><anything at="all">text</anything></Tool>
  </VendorAnnotations>
  <ModelVariables>
    <!-- Index of variable = "1" -->
    <ScalarVariable name="x" valueReference="0" description="position" causality="output" initial="exact">
      <Real declaredType="Modelica.SIunits.Position" start="1.0"/>
      <Annotations><Tool name="OpenModelica"><Hidden/></Tool></Annotations>
    </ScalarVariable>
    <!-- Index of variable = "2" -->
    <ScalarVariable name="der(x)" valueReference="1" causality="local">
      <Real derivative="1" unit="m"/>
    </ScalarVariable>
    <!-- Index of variable = "3" -->
    <ScalarVariable name="F" valueReference="2" causality="input" description="force &amp; more">
      <Real declaredType="Modelica.SIunits.Force" start="0"/>
    </ScalarVariable>
    <!-- Index of variable = "4" -->
    <ScalarVariable name="k" valueReference="3" causality="parameter" variability="tunable">
      <Real unit="N" start="4e1" min="0"/>
    </ScalarVariable>
    <!-- Index of variable = "5": an alias of x -->
    <ScalarVariable name="pos" valueReference="0" causality="local">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- Index of variable = "6" -->
    <ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1"/>
    </ScalarVariable>
    <!-- Index of variable = "7" -->
    <ScalarVariable name="stateSelect" valueReference="1" variability="constant">
      <Enumeration declaredType="StateSelect" start="3"/>
    </ScalarVariable>
    <!-- Index of variable = "8" -->
    <ScalarVariable name="on" valueReference="0" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="label" valueReference="0" causality="parameter" variability="fixed">
      <String start="hello"/>
    </ScalarVariable>
    <ScalarVariable name="time" valueReference="99" causality="independent"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies="" dependenciesKind=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="2" dependencies="1 3 4" dependenciesKind="dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="2" dependencies="1 3 4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;
    let md = ModelDescription::from_str(xml, "Oscillator.xml").unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(md.author.as_deref(), Some("A. Modeller"));
    assert_eq!(md.co_simulation.model_identifier, "Oscillator");
    assert!(md.co_simulation.can_get_and_set_fmu_state, "xs:boolean accepts 1");
    assert_eq!(md.co_simulation.max_output_derivative_order, 1);
    assert_eq!(md.model_variables.len(), 10);
    assert_eq!(md.log_categories.len(), 2);
    assert_eq!(
        md.unit("degC").unwrap().base_unit.as_ref().unwrap().offset,
        273.15
    );
    let de = md.default_experiment.as_ref().unwrap();
    assert_eq!(
        (de.start_time, de.stop_time, de.tolerance, de.step_size),
        (Some(0.0), Some(10.0), Some(1e-6), Some(0.002))
    );
    let f = md.variable("F").unwrap();
    assert_eq!(f.description.as_deref(), Some("force & more"));
    assert_eq!(md.effective_unit(f), Some("N"));
    assert_eq!(md.by_vr(BaseType::Real, 0).unwrap().name, "x");
    assert_eq!(md.aliases(BaseType::Real, 0).count(), 2);
    assert_eq!(md.by_vr(BaseType::Integer, 0).unwrap().name, "n");
    assert_eq!(md.by_vr(BaseType::Integer, 1).unwrap().name, "stateSelect");
    assert_eq!(md.by_vr(BaseType::Boolean, 0).unwrap().name, "on");
    assert_eq!(md.by_vr(BaseType::String, 0).unwrap().name, "label");
    match &md.variable("stateSelect").unwrap().kind {
        VariableKind::Enumeration(e) => {
            assert_eq!((e.declared_type.as_str(), e.start), ("StateSelect", Some(3)))
        }
        other => panic!("{other:?}"),
    }
    match &md.simple_type("StateSelect").unwrap().kind {
        SimpleTypeKind::Enumeration(e) => assert_eq!(
            e.items[0].description.as_deref(),
            Some("Do not use as state at all.")
        ),
        other => panic!("{other:?}"),
    }
    assert_eq!(md.model_structure.outputs[0].dependencies, Some(vec![]));
    assert_eq!(
        md.model_structure.derivatives[0].dependencies,
        Some(vec![1, 3, 4])
    );
    assert_eq!(md.variable("time").unwrap().line, Some(93));
}
