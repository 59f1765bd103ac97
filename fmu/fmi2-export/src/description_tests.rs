#![allow(clippy::unwrap_used, clippy::expect_used, clippy::panic)]

use super::*;
use crate::variables::{DefaultExperiment, UnitDefinition};

/// A parsed XML element: name, attributes in order, children.
#[derive(Debug)]
struct Node {
    name: String,
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
}

impl Node {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }
    fn child(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }
    fn child_names(&self) -> Vec<&str> {
        self.children.iter().map(|c| c.name.as_str()).collect()
    }
}

/// Parse with quick-xml into a tree; fails the test on malformed XML.
fn parse(xml: &str) -> Node {
    use quick_xml::events::{BytesStart, Event};
    use quick_xml::Reader;
    fn node(e: &BytesStart) -> Node {
        let name = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
        let attrs = e
            .attributes()
            .map(|a| {
                let a = a.unwrap();
                let k = String::from_utf8(a.key.as_ref().to_vec()).unwrap();
                (k, a.unescape_value().unwrap().into_owned())
            })
            .collect();
        Node {
            name,
            attrs,
            children: Vec::new(),
        }
    }
    let mut reader = Reader::from_str(xml);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Node> = Vec::new();
    let mut root = None;
    loop {
        match reader.read_event().unwrap() {
            Event::Start(e) => stack.push(node(&e)),
            Event::Empty(e) => {
                let n = node(&e);
                match stack.last_mut() {
                    Some(parent) => parent.children.push(n),
                    None => root = Some(n),
                }
            }
            Event::End(_) => {
                let n = stack.pop().unwrap();
                match stack.last_mut() {
                    Some(parent) => parent.children.push(n),
                    None => root = Some(n),
                }
            }
            Event::Text(t) => assert!(t.unescape().unwrap().trim().is_empty(), "stray text"),
            Event::Eof => break,
            _ => {}
        }
    }
    assert!(stack.is_empty(), "unclosed elements");
    root.expect("no root element")
}

fn real(
    name: &str,
    vr: u32,
    c: Causality,
    v: Variability,
    i: Option<Initial>,
    start: Option<f64>,
) -> Variable {
    Variable {
        name: name.into(),
        vr,
        var_type: VarType::Real,
        causality: c,
        variability: v,
        initial: i,
        start: start.map(Value::Real),
        unit: None,
        min: None,
        max: None,
        description: String::new(),
    }
}

/// A model exercising every kind of variable.
fn sample() -> ModelInfo {
    let mut count = Variable::parameter("n", 10, Value::Integer(3), "count").with_range(Some(1.0), Some(8.0));
    count.variability = Variability::Tunable;
    ModelInfo {
        model_name: "Sample <&> \"model\"".into(),
        model_identifier: "sample".into(),
        description: "A sample for 'tests' & checks".into(),
        version: "1.2".into(),
        units: vec![
            UnitDefinition::new("m", 0, 1, 0, 0),
            UnitDefinition::new("N", 1, 1, -2, 0),
            UnitDefinition::new("1", 0, 0, 0, 0),
        ],
        log_categories: vec![("logSolver".into(), "solver traces".into())],
        default_experiment: Some(DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            tolerance: 1e-6,
            step_size: 1e-3,
        }),
        variables: vec![
            Variable::parameter("k", 1, Value::Real(1e-5), "stiffness").with_unit("N"),
            Variable::input("F", 2, 0.1 + 0.2, "N", "force"),
            Variable::output("x", 3, "m", "position"),
            real(
                "kk",
                4,
                Causality::CalculatedParameter,
                Variability::Fixed,
                None,
                None,
            ),
            real(
                "v",
                5,
                Causality::Output,
                Variability::Continuous,
                Some(Initial::Approx),
                Some(0.5),
            ),
            real(
                "e",
                6,
                Causality::Output,
                Variability::Continuous,
                Some(Initial::Exact),
                Some(-2.0),
            ),
            real(
                "a",
                7,
                Causality::Local,
                Variability::Continuous,
                Some(Initial::Exact),
                Some(1.0),
            ),
            count,
            Variable {
                name: "on".into(),
                vr: 11,
                var_type: VarType::Boolean,
                causality: Causality::Input,
                variability: Variability::Discrete,
                initial: None,
                start: Some(Value::Boolean(true)),
                unit: None,
                min: None,
                max: None,
                description: String::new(),
            },
            Variable::parameter("label", 12, Value::String("a<b".into()), "a label"),
            real("c", 13, Causality::Output, Variability::Constant, None, Some(2.5)),
        ],
    }
}

#[test]
fn xml_is_well_formed_with_root_attributes() {
    let info = sample();
    let xml = model_description_xml(&info);
    assert!(xml.starts_with("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"));
    let root = parse(&xml);
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attr("fmiVersion"), Some("2.0"));
    assert_eq!(root.attr("modelName"), Some("Sample <&> \"model\""));
    assert_eq!(root.attr("description"), Some("A sample for 'tests' & checks"));
    assert_eq!(root.attr("version"), Some("1.2"));
    assert_eq!(root.attr("variableNamingConvention"), Some("structured"));
    assert_eq!(root.attr("generationTool"), Some("railcosim fmi2-export"));
    assert_eq!(root.attr("generationDateAndTime"), None);
    assert_eq!(root.attr("guid"), Some(guid(&info).as_str()));
}

#[test]
fn element_order_and_cosimulation_flags() {
    let root = parse(&model_description_xml(&sample()));
    assert_eq!(
        root.child_names(),
        [
            "CoSimulation",
            "UnitDefinitions",
            "LogCategories",
            "DefaultExperiment",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    let cs = root.child("CoSimulation").unwrap();
    for (k, v) in [
        ("modelIdentifier", "sample"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canNotUseMemoryManagementFunctions", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canInterpolateInputs", "false"),
        ("providesDirectionalDerivative", "false"),
    ] {
        assert_eq!(cs.attr(k), Some(v), "{k}");
    }
    let de = root.child("DefaultExperiment").unwrap();
    assert_eq!(de.attr("startTime"), Some("0.0"));
    assert_eq!(de.attr("stopTime"), Some("10.0"));
    assert_eq!(de.attr("tolerance"), Some("1e-6"));
    assert_eq!(de.attr("stepSize"), Some("0.001"));
}

#[test]
fn unit_definitions_omit_zero_exponents() {
    let root = parse(&model_description_xml(&sample()));
    let units = root.child("UnitDefinitions").unwrap();
    assert_eq!(units.children.len(), 3);
    let n = &units.children[1];
    assert_eq!(n.attr("name"), Some("N"));
    let base = n.child("BaseUnit").unwrap();
    assert_eq!(
        base.attrs,
        [
            ("kg".into(), "1".into()),
            ("m".into(), "1".into()),
            ("s".into(), "-2".into())
        ]
    );
    let one = &units.children[2];
    assert_eq!(one.attr("name"), Some("1"));
    assert!(one.children.is_empty());
}

#[test]
fn log_categories_standard_then_extra() {
    let root = parse(&model_description_xml(&sample()));
    let names: Vec<_> = root
        .child("LogCategories")
        .unwrap()
        .children
        .iter()
        .map(|c| c.attr("name").unwrap().to_string())
        .collect();
    assert_eq!(
        names,
        [
            "logEvents",
            "logStatusWarning",
            "logStatusError",
            "logStatusFatal",
            "logCalls",
            "logSolver"
        ]
    );
}

#[test]
fn scalar_variables_attributes_and_starts() {
    let root = parse(&model_description_xml(&sample()));
    let vars = &root.child("ModelVariables").unwrap().children;
    assert_eq!(vars.len(), 11);
    let k = &vars[0];
    assert_eq!(k.attr("name"), Some("k"));
    assert_eq!(k.attr("valueReference"), Some("1"));
    assert_eq!(k.attr("description"), Some("stiffness"));
    assert_eq!(k.attr("causality"), Some("parameter"));
    assert_eq!(k.attr("variability"), Some("fixed"));
    assert_eq!(k.attr("initial"), Some("exact"));
    let kr = k.child("Real").unwrap();
    assert_eq!(kr.attr("start"), Some("1e-5"));
    assert_eq!(kr.attr("unit"), Some("N"));

    let f = &vars[1];
    assert_eq!(f.attr("causality"), Some("input"));
    assert_eq!(f.attr("initial"), None);
    assert_eq!(
        f.child("Real").unwrap().attr("start"),
        Some("0.30000000000000004")
    );

    let x = &vars[2];
    assert_eq!(x.attr("initial"), Some("calculated"));
    assert_eq!(x.child("Real").unwrap().attr("start"), None);

    let v = &vars[4];
    assert_eq!(v.child("Real").unwrap().attr("start"), Some("0.5"));

    let n = vars[7].child("Integer").unwrap();
    assert_eq!(
        (n.attr("start"), n.attr("min"), n.attr("max")),
        (Some("3"), Some("1"), Some("8"))
    );
    assert_eq!(vars[7].attr("variability"), Some("tunable"));
    assert_eq!(vars[8].child("Boolean").unwrap().attr("start"), Some("true"));
    assert_eq!(vars[9].child("String").unwrap().attr("start"), Some("a<b"));
}

#[test]
fn model_structure_indices() {
    let root = parse(&model_description_xml(&sample()));
    let ms = root.child("ModelStructure").unwrap();
    let idx = |tag: &str| -> Vec<String> {
        ms.child(tag)
            .unwrap()
            .children
            .iter()
            .map(|u| {
                assert_eq!(u.name, "Unknown");
                assert_eq!(u.attr("dependencies"), None);
                u.attr("index").unwrap().to_string()
            })
            .collect()
    };
    // Outputs: x (3), v (5), e (6), c (11).
    assert_eq!(idx("Outputs"), ["3", "5", "6", "11"]);
    // Initial unknowns: x calculated (3), kk calculated parameter (4), v approx (5).
    assert_eq!(idx("InitialUnknowns"), ["3", "4", "5"]);
}

#[test]
fn empty_lists_are_omitted() {
    let mut info = sample();
    info.units.clear();
    info.default_experiment = None;
    info.variables = vec![Variable::parameter("p", 1, Value::Boolean(false), "")];
    let root = parse(&model_description_xml(&info));
    assert_eq!(
        root.child_names(),
        [
            "CoSimulation",
            "LogCategories",
            "ModelVariables",
            "ModelStructure"
        ]
    );
    assert!(root.child("ModelStructure").unwrap().children.is_empty());
    // An empty description is not written.
    assert_eq!(
        root.child("ModelVariables").unwrap().children[0].attr("description"),
        None
    );
}

#[test]
fn guid_is_braced_uuid_v5_deterministic_and_content_dependent() {
    let info = sample();
    let g = guid(&info);
    assert_eq!(g.len(), 38);
    assert!(g.starts_with('{') && g.ends_with('}'));
    let inner = &g[1..37];
    let id = uuid::Uuid::parse_str(inner).unwrap();
    assert_eq!(id.get_version_num(), 5);
    assert_eq!(inner, inner.to_lowercase());
    assert_eq!(model_description_xml(&info), model_description_xml(&sample()));
    let mut other = sample();
    other.variables[0].start = Some(Value::Real(2e-5));
    assert_ne!(guid(&other), g);
}

#[test]
fn real_formatting_round_trips() {
    for x in [
        1e-5,
        0.5,
        0.1 + 0.2,
        1.0 / 3.0,
        -123456.789,
        6.02214076e23,
        f64::MIN_POSITIVE,
    ] {
        let s = format_real(x);
        assert_eq!(s.parse::<f64>().unwrap().to_bits(), x.to_bits(), "{s}");
    }
    assert_eq!(format_real(1e-5), "1e-5");
    assert_eq!(format_real(0.5), "0.5");
}

#[test]
fn escaping() {
    assert_eq!(xml_escape("a<b>&\"c'\n"), "a&lt;b&gt;&amp;&quot;c&apos;&#10;");
    assert_eq!(xml_escape("x\u{1}y"), "x\u{FFFD}y");
}

#[test]
fn sample_is_valid() {
    assert_eq!(validate(&sample()), Ok(()));
}

fn invalid_with(change: impl FnOnce(&mut ModelInfo), needle: &str) {
    let mut info = sample();
    change(&mut info);
    let err = validate(&info).expect_err("accepted an invalid model");
    assert!(err.contains(needle), "expected '{needle}' in: {err}");
}

#[test]
fn duplicate_names_and_vrs() {
    invalid_with(|m| m.variables[1].name = "k".into(), "name 'k' is used twice");
    // Value references are unique over all types, not per type.
    invalid_with(|m| m.variables[8].vr = 1, "value reference 1 is used twice");
}

#[test]
fn illegal_combinations() {
    use Causality as C;
    use Variability as V;
    for (c, v) in [
        (C::Parameter, V::Constant),
        (C::Parameter, V::Continuous),
        (C::Parameter, V::Discrete),
        (C::CalculatedParameter, V::Constant),
        (C::CalculatedParameter, V::Continuous),
        (C::Input, V::Constant),
        (C::Input, V::Fixed),
        (C::Input, V::Tunable),
        (C::Output, V::Fixed),
        (C::Output, V::Tunable),
    ] {
        invalid_with(
            |m| {
                m.variables[0].causality = c;
                m.variables[0].variability = v;
            },
            "is not allowed",
        );
    }
}

#[test]
fn illegal_initials() {
    // parameter: exact only.
    invalid_with(
        |m| m.variables[0].initial = Some(Initial::Approx),
        "initial=\"approx\"",
    );
    // input: no initial at all.
    invalid_with(
        |m| m.variables[1].initial = Some(Initial::Exact),
        "initial=\"exact\"",
    );
    // calculatedParameter: not exact.
    invalid_with(
        |m| {
            m.variables[3].initial = Some(Initial::Exact);
            m.variables[3].start = Some(Value::Real(1.0));
        },
        "initial=\"exact\"",
    );
    // constant output: exact only.
    invalid_with(
        |m| {
            m.variables[10].initial = Some(Initial::Calculated);
            m.variables[10].start = None;
        },
        "initial=\"calculated\"",
    );
}

#[test]
fn start_rules() {
    invalid_with(|m| m.variables[0].start = None, "start value is required");
    invalid_with(|m| m.variables[1].start = None, "start value is required");
    invalid_with(|m| m.variables[4].start = None, "start value is required");
    invalid_with(
        |m| m.variables[2].start = Some(Value::Real(0.0)),
        "not allowed (initial is calculated)",
    );
    invalid_with(
        |m| m.variables[3].start = Some(Value::Real(0.0)),
        "not allowed (initial is calculated)",
    );
    invalid_with(
        |m| m.variables[0].start = Some(Value::Integer(1)),
        "start value is Integer",
    );
    invalid_with(
        |m| m.variables[0].start = Some(Value::Real(f64::NAN)),
        "not finite",
    );
    invalid_with(
        |m| m.variables[7].start = Some(Value::Integer(9)),
        "outside [min, max]",
    );
}

#[test]
fn unit_and_type_rules() {
    invalid_with(
        |m| m.variables[0].unit = Some("kN".into()),
        "unit 'kN' is not defined",
    );
    invalid_with(
        |m| m.variables[7].unit = Some("m".into()),
        "on a non-Real variable",
    );
    invalid_with(
        |m| m.units.push(UnitDefinition::new("m", 0, 1, 0, 0)),
        "unit 'm' is defined twice",
    );
    invalid_with(
        |m| m.variables[8].variability = Variability::Continuous,
        "only Real",
    );
    invalid_with(|m| m.variables[8].min = Some(0.0), "min on a Boolean");
    invalid_with(|m| m.variables[7].max = Some(2.5), "not a 32-bit integer");
    invalid_with(|m| m.variables[7].min = Some(9.0), "min 9 exceeds max 8");
}

#[test]
fn model_level_rules() {
    invalid_with(|m| m.model_identifier = "my unit".into(), "not a C identifier");
    invalid_with(|m| m.model_name.clear(), "modelName is empty");
    invalid_with(
        |m| m.log_categories.push(("logEvents".into(), String::new())),
        "declared twice",
    );
    invalid_with(
        |m| {
            if let Some(d) = m.default_experiment.as_mut() {
                d.step_size = 0.0;
            }
        },
        "default experiment",
    );
}

#[test]
fn default_initials() {
    let p = Variable::parameter("p", 1, Value::Real(1.0), "");
    let mut p2 = p.clone();
    p2.initial = None;
    assert_eq!(effective_initial(&p2), Some(Initial::Exact));
    let mut o = Variable::output("o", 2, "m", "");
    o.initial = None;
    assert_eq!(effective_initial(&o), Some(Initial::Calculated));
    assert_eq!(effective_initial(&Variable::input("i", 3, 0.0, "m", "")), None);
    let c = real("c", 4, Causality::Local, Variability::Constant, None, Some(1.0));
    assert_eq!(effective_initial(&c), Some(Initial::Exact));
}
