//! Reading the XML text into a [`ModelDescription`]: the well-formedness pre-pass, the serde pass into
//! the shapes the file has, and their conversion into the typed description.

use std::collections::HashMap;

use serde::Deserialize;

use super::description::{
    BaseType, BooleanVariable, Causality, CoSimulation, DefaultExperiment, DependencyKind, EnumerationType,
    EnumerationVariable, Initial, IntegerType, IntegerVariable, LogCategory, ModelDescription,
    ModelStructure, RealType, RealVariable, ScalarVariable, SimpleType, SimpleTypeKind, StringVariable, Unit,
    Unknown, Variability, VariableKind, VariableNamingConvention,
};
use super::error::{DescriptionError, Rule};
use super::locate::Locator;

/// Parses `xml` (named `origin` in errors) without checking the standard's rules.
pub(super) fn parse(xml: &str, origin: &str) -> Result<ModelDescription, DescriptionError> {
    let xml = xml.strip_prefix('\u{feff}').unwrap_or(xml);
    let locator = Locator::scan(xml).map_err(|e| DescriptionError::Invalid {
        file: origin.to_string(),
        line: Some(line_of_offset(xml, e.offset)),
        rule: Rule::Xml,
        message: e.message,
    })?;
    let raw: RawModelDescription = quick_xml::de::from_str(xml).map_err(|e| DescriptionError::Invalid {
        file: origin.to_string(),
        line: locate_schema_error(xml, &locator),
        rule: Rule::Schema,
        message: e.to_string(),
    })?;
    convert(raw, origin, &locator)
}

fn line_of_offset(xml: &str, offset: usize) -> usize {
    let end = offset.min(xml.len());
    xml.as_bytes()[..end].iter().filter(|&&b| b == b'\n').count() + 1
}

/// A serde error carries no position: find the first element that fails on its own.
fn locate_schema_error(xml: &str, locator: &Locator) -> Option<usize> {
    fn first_failing<T: serde::de::DeserializeOwned>(
        xml: &str,
        locator: &Locator,
        path: &str,
    ) -> Option<usize> {
        locator.spans(path).iter().find_map(|span| {
            let text = xml.get(span.start..span.end)?;
            quick_xml::de::from_str::<T>(text)
                .err()
                .map(|_| locator.line_of(span.start))
        })
    }
    first_failing::<RawScalarVariable>(xml, locator, "ModelVariables/ScalarVariable")
        .or_else(|| first_failing::<RawUnknown>(xml, locator, "ModelStructure/Outputs/Unknown"))
        .or_else(|| first_failing::<RawUnknown>(xml, locator, "ModelStructure/Derivatives/Unknown"))
        .or_else(|| first_failing::<RawUnknown>(xml, locator, "ModelStructure/InitialUnknowns/Unknown"))
        .or_else(|| first_failing::<Unit>(xml, locator, "UnitDefinitions/Unit"))
        .or_else(|| first_failing::<RawSimpleType>(xml, locator, "TypeDefinitions/SimpleType"))
        .or_else(|| first_failing::<LogCategory>(xml, locator, "LogCategories/Category"))
        .or_else(|| first_failing::<DefaultExperiment>(xml, locator, "DefaultExperiment"))
        .or_else(|| first_failing::<CoSimulation>(xml, locator, "CoSimulation"))
        .or_else(|| locator.line("", 0))
}

// ---- the shapes of the file where they differ from the public types ----

#[derive(Deserialize)]
struct RawModelDescription {
    #[serde(rename = "@fmiVersion")]
    fmi_version: String,
    #[serde(rename = "@modelName")]
    model_name: String,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@author")]
    author: Option<String>,
    #[serde(rename = "@version")]
    version: Option<String>,
    #[serde(rename = "@copyright")]
    copyright: Option<String>,
    #[serde(rename = "@license")]
    license: Option<String>,
    #[serde(rename = "@generationTool")]
    generation_tool: Option<String>,
    #[serde(rename = "@generationDateAndTime")]
    generation_date_and_time: Option<String>,
    #[serde(rename = "@variableNamingConvention", default)]
    variable_naming_convention: VariableNamingConvention,
    #[serde(rename = "@numberOfEventIndicators")]
    number_of_event_indicators: Option<u32>,
    #[serde(rename = "CoSimulation", default)]
    co_simulation: Vec<CoSimulation>,
    #[serde(rename = "UnitDefinitions")]
    unit_definitions: Option<RawUnitDefinitions>,
    #[serde(rename = "TypeDefinitions")]
    type_definitions: Option<RawTypeDefinitions>,
    #[serde(rename = "LogCategories")]
    log_categories: Option<RawLogCategories>,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables")]
    model_variables: Option<RawModelVariables>,
    #[serde(rename = "ModelStructure")]
    model_structure: Option<RawModelStructure>,
}

#[derive(Deserialize)]
struct RawUnitDefinitions {
    #[serde(rename = "Unit", default)]
    units: Vec<Unit>,
}

#[derive(Deserialize)]
struct RawTypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    simple_types: Vec<RawSimpleType>,
}

#[derive(Deserialize)]
struct RawSimpleType {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "Real", default)]
    real: Vec<RealType>,
    #[serde(rename = "Integer", default)]
    integer: Vec<IntegerType>,
    #[serde(rename = "Boolean", default)]
    boolean: Vec<serde::de::IgnoredAny>,
    #[serde(rename = "String", default)]
    string: Vec<serde::de::IgnoredAny>,
    #[serde(rename = "Enumeration", default)]
    enumeration: Vec<EnumerationType>,
}

#[derive(Deserialize)]
struct RawLogCategories {
    #[serde(rename = "Category", default)]
    categories: Vec<LogCategory>,
}

#[derive(Deserialize)]
struct RawModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    variables: Vec<RawScalarVariable>,
}

#[derive(Deserialize)]
struct RawScalarVariable {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@valueReference")]
    value_reference: u32,
    #[serde(rename = "@description")]
    description: Option<String>,
    #[serde(rename = "@causality", default)]
    causality: Causality,
    #[serde(rename = "@variability", default)]
    variability: Variability,
    #[serde(rename = "@initial")]
    initial: Option<Initial>,
    #[serde(rename = "@canHandleMultipleSetPerTimeInstant")]
    can_handle_multiple_set_per_time_instant: Option<bool>,
    #[serde(rename = "Real", default)]
    real: Vec<RealVariable>,
    #[serde(rename = "Integer", default)]
    integer: Vec<IntegerVariable>,
    #[serde(rename = "Boolean", default)]
    boolean: Vec<BooleanVariable>,
    #[serde(rename = "String", default)]
    string: Vec<StringVariable>,
    #[serde(rename = "Enumeration", default)]
    enumeration: Vec<EnumerationVariable>,
}

#[derive(Deserialize)]
struct RawModelStructure {
    #[serde(rename = "Outputs")]
    outputs: Option<RawUnknowns>,
    #[serde(rename = "Derivatives")]
    derivatives: Option<RawUnknowns>,
    #[serde(rename = "InitialUnknowns")]
    initial_unknowns: Option<RawUnknowns>,
}

#[derive(Deserialize)]
struct RawUnknowns {
    #[serde(rename = "Unknown", default)]
    unknowns: Vec<RawUnknown>,
}

#[derive(Deserialize)]
struct RawUnknown {
    #[serde(rename = "@index")]
    index: u32,
    #[serde(rename = "@dependencies")]
    dependencies: Option<String>,
    #[serde(rename = "@dependenciesKind")]
    dependencies_kind: Option<String>,
}

fn convert(
    raw: RawModelDescription,
    origin: &str,
    locator: &Locator,
) -> Result<ModelDescription, DescriptionError> {
    let invalid = |line: Option<usize>, rule: Rule, message: String| DescriptionError::Invalid {
        file: origin.to_string(),
        line,
        rule,
        message,
    };
    let root_line = locator.line("", 0);
    if raw.fmi_version != "2.0" {
        return Err(invalid(
            root_line,
            Rule::FmiVersion,
            format!(
                "fmiVersion is \"{}\", but this reader handles FMI 2.0 only (\"2.0\")",
                raw.fmi_version
            ),
        ));
    }
    let mut co_simulations = raw.co_simulation.into_iter();
    let Some(co_simulation) = co_simulations.next() else {
        return Err(invalid(
            root_line,
            Rule::CoSimulation,
            "no <CoSimulation> element: this is not a co-simulation FMU".to_string(),
        ));
    };
    if co_simulations.next().is_some() {
        return Err(invalid(
            locator.line("CoSimulation", 1),
            Rule::CoSimulation,
            "more than one <CoSimulation> element".to_string(),
        ));
    }

    let mut model_variables = Vec::new();
    for (i, v) in raw
        .model_variables
        .map(|m| m.variables)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let line = locator.line("ModelVariables/ScalarVariable", i);
        let count = v.real.len() + v.integer.len() + v.boolean.len() + v.string.len() + v.enumeration.len();
        let kind = if count != 1 {
            None
        } else if let Some(r) = v.real.into_iter().next() {
            Some(VariableKind::Real(r))
        } else if let Some(t) = v.integer.into_iter().next() {
            Some(VariableKind::Integer(t))
        } else if let Some(b) = v.boolean.into_iter().next() {
            Some(VariableKind::Boolean(b))
        } else if let Some(s) = v.string.into_iter().next() {
            Some(VariableKind::String(s))
        } else {
            v.enumeration.into_iter().next().map(VariableKind::Enumeration)
        };
        let Some(kind) = kind else {
            return Err(invalid(
                line,
                Rule::VariableType,
                format!(
                    "variable \"{}\" has {count} type elements; exactly one of Real, Integer, Boolean, \
                     String, Enumeration is required",
                    v.name
                ),
            ));
        };
        model_variables.push(ScalarVariable {
            name: v.name,
            value_reference: v.value_reference,
            description: v.description,
            causality: v.causality,
            variability: v.variability,
            initial: v.initial,
            can_handle_multiple_set_per_time_instant: v.can_handle_multiple_set_per_time_instant,
            kind,
            line,
        });
    }

    let mut type_definitions = Vec::new();
    for (i, t) in raw
        .type_definitions
        .map(|t| t.simple_types)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let count = t.real.len() + t.integer.len() + t.boolean.len() + t.string.len() + t.enumeration.len();
        let kind = if count != 1 {
            None
        } else if let Some(r) = t.real.into_iter().next() {
            Some(SimpleTypeKind::Real(r))
        } else if let Some(n) = t.integer.into_iter().next() {
            Some(SimpleTypeKind::Integer(n))
        } else if !t.boolean.is_empty() {
            Some(SimpleTypeKind::Boolean)
        } else if !t.string.is_empty() {
            Some(SimpleTypeKind::String)
        } else {
            t.enumeration.into_iter().next().map(SimpleTypeKind::Enumeration)
        };
        let Some(kind) = kind else {
            return Err(invalid(
                locator.line("TypeDefinitions/SimpleType", i),
                Rule::VariableType,
                format!(
                    "type definition \"{}\" has {count} type elements; exactly one is required",
                    t.name
                ),
            ));
        };
        type_definitions.push(SimpleType {
            name: t.name,
            description: t.description,
            kind,
        });
    }

    let structure = raw.model_structure;
    let (outputs, derivatives, initial_unknowns) = match structure {
        Some(s) => (s.outputs, s.derivatives, s.initial_unknowns),
        None => (None, None, None),
    };
    let model_structure = ModelStructure {
        outputs: convert_unknowns(outputs, "Outputs", origin, locator)?,
        derivatives: convert_unknowns(derivatives, "Derivatives", origin, locator)?,
        initial_unknowns: convert_unknowns(initial_unknowns, "InitialUnknowns", origin, locator)?,
    };

    let mut by_name = HashMap::new();
    let mut by_vr: HashMap<(BaseType, u32), Vec<usize>> = HashMap::new();
    for (i, v) in model_variables.iter().enumerate() {
        by_name.entry(v.name.clone()).or_insert(i);
        by_vr
            .entry((v.base_type(), v.value_reference))
            .or_default()
            .push(i);
    }

    Ok(ModelDescription {
        origin: origin.to_string(),
        fmi_version: raw.fmi_version,
        model_name: raw.model_name,
        guid: raw.guid,
        description: raw.description,
        author: raw.author,
        version: raw.version,
        copyright: raw.copyright,
        license: raw.license,
        generation_tool: raw.generation_tool,
        generation_date_and_time: raw.generation_date_and_time,
        variable_naming_convention: raw.variable_naming_convention,
        number_of_event_indicators: raw.number_of_event_indicators,
        co_simulation,
        unit_definitions: raw.unit_definitions.map(|u| u.units).unwrap_or_default(),
        type_definitions,
        log_categories: raw.log_categories.map(|c| c.categories).unwrap_or_default(),
        default_experiment: raw.default_experiment,
        model_variables,
        model_structure,
        by_name,
        by_vr,
    })
}

fn convert_unknowns(
    raw: Option<RawUnknowns>,
    list: &str,
    origin: &str,
    locator: &Locator,
) -> Result<Vec<Unknown>, DescriptionError> {
    let path = format!("ModelStructure/{list}/Unknown");
    let mut unknowns = Vec::new();
    for (i, u) in raw
        .map(|r| r.unknowns)
        .unwrap_or_default()
        .into_iter()
        .enumerate()
    {
        let line = locator.line(&path, i);
        let invalid = |message: String| DescriptionError::Invalid {
            file: origin.to_string(),
            line,
            rule: Rule::ModelStructure,
            message,
        };
        let dependencies = match &u.dependencies {
            None => None,
            Some(text) => Some(
                text.split_whitespace()
                    .map(|t| t.parse::<usize>().ok().filter(|&d| d >= 1))
                    .collect::<Option<Vec<usize>>>()
                    .ok_or_else(|| {
                        invalid(format!(
                            "<{list}> Unknown index={}: dependencies=\"{text}\" is not a list of 1-based \
                             variable indices",
                            u.index
                        ))
                    })?,
            ),
        };
        let dependencies_kind = match &u.dependencies_kind {
            None => None,
            Some(text) => Some(
                text.split_whitespace()
                    .map(DependencyKind::parse)
                    .collect::<Option<Vec<DependencyKind>>>()
                    .ok_or_else(|| {
                        invalid(format!(
                            "<{list}> Unknown index={}: dependenciesKind=\"{text}\" holds a value other \
                             than dependent, constant, fixed, tunable, discrete",
                            u.index
                        ))
                    })?,
            ),
        };
        match (&dependencies, &dependencies_kind) {
            (None, Some(_)) => {
                return Err(invalid(format!(
                    "<{list}> Unknown index={}: dependenciesKind without dependencies",
                    u.index
                )))
            }
            (Some(d), Some(k)) if d.len() != k.len() => {
                return Err(invalid(format!(
                    "<{list}> Unknown index={}: {} dependencies but {} dependenciesKind values",
                    u.index,
                    d.len(),
                    k.len()
                )))
            }
            _ => {}
        }
        unknowns.push(Unknown {
            index: usize::try_from(u.index).unwrap_or(usize::MAX),
            dependencies,
            dependencies_kind,
            line,
        });
    }
    Ok(unknowns)
}
