//! The typed contents of an FMI 2.0 `modelDescription.xml`, and reading it.
//!
//! Reading is in three steps: a well-formedness pre-pass that remembers where every element is
//! ([`super::locate`]), a serde pass into the types below, and the standard's rules
//! ([`super::validate`]). Unknown attributes and elements (vendor annotations, `<ModelExchange>`, tool
//! extensions) are ignored.

use std::collections::HashMap;
use std::fmt;
use std::path::Path;

use serde::Deserialize;

use super::error::DescriptionError;
use super::{read, validate};

/// A parsed and validated FMI 2.0 model description.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    /// The file name (or other origin) the description was read from, used in messages.
    pub origin: String,
    /// `fmiVersion`, always "2.0".
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`, checked by `fmi2Instantiate`.
    pub guid: String,
    /// `description`.
    pub description: Option<String>,
    /// `author`.
    pub author: Option<String>,
    /// `version` of the model.
    pub version: Option<String>,
    /// `copyright`.
    pub copyright: Option<String>,
    /// `license`.
    pub license: Option<String>,
    /// `generationTool`.
    pub generation_tool: Option<String>,
    /// `generationDateAndTime`, as written.
    pub generation_date_and_time: Option<String>,
    /// `variableNamingConvention` (default flat).
    pub variable_naming_convention: VariableNamingConvention,
    /// `numberOfEventIndicators`.
    pub number_of_event_indicators: Option<u32>,
    /// The `<CoSimulation>` element.
    pub co_simulation: CoSimulation,
    /// `<UnitDefinitions>`.
    pub unit_definitions: Vec<Unit>,
    /// `<TypeDefinitions>`.
    pub type_definitions: Vec<SimpleType>,
    /// `<LogCategories>`.
    pub log_categories: Vec<LogCategory>,
    /// `<DefaultExperiment>`.
    pub default_experiment: Option<DefaultExperiment>,
    /// `<ModelVariables>`, in document order (ModelStructure indices are 1-based positions here).
    pub model_variables: Vec<ScalarVariable>,
    /// `<ModelStructure>`.
    pub model_structure: ModelStructure,
    pub(super) by_name: HashMap<String, usize>,
    pub(super) by_vr: HashMap<(BaseType, u32), Vec<usize>>,
}

/// `variableNamingConvention`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum VariableNamingConvention {
    /// Any string is a name.
    #[default]
    Flat,
    /// Hierarchical names `a.b[1].c`.
    Structured,
}

/// The `<CoSimulation>` element: the binary's name and its capability flags (all default false).
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct CoSimulation {
    /// `modelIdentifier`: the binary's file name and the (absent) function prefix.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// `needsExecutionTool`.
    #[serde(rename = "@needsExecutionTool", default)]
    pub needs_execution_tool: bool,
    /// `canHandleVariableCommunicationStepSize`.
    #[serde(rename = "@canHandleVariableCommunicationStepSize", default)]
    pub can_handle_variable_communication_step_size: bool,
    /// `canInterpolateInputs`.
    #[serde(rename = "@canInterpolateInputs", default)]
    pub can_interpolate_inputs: bool,
    /// `maxOutputDerivativeOrder` (default 0).
    #[serde(rename = "@maxOutputDerivativeOrder", default)]
    pub max_output_derivative_order: u32,
    /// `canRunAsynchronuously` (the standard's spelling).
    #[serde(rename = "@canRunAsynchronuously", default)]
    pub can_run_asynchronuously: bool,
    /// `canBeInstantiatedOnlyOncePerProcess`.
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess", default)]
    pub can_be_instantiated_only_once_per_process: bool,
    /// `canNotUseMemoryManagementFunctions`.
    #[serde(rename = "@canNotUseMemoryManagementFunctions", default)]
    pub can_not_use_memory_management_functions: bool,
    /// `canGetAndSetFMUstate`.
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    /// `canSerializeFMUstate`.
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
    /// `providesDirectionalDerivative`.
    #[serde(rename = "@providesDirectionalDerivative", default)]
    pub provides_directional_derivative: bool,
}

/// One `<Unit>` of `<UnitDefinitions>`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct Unit {
    /// `name`, as used by the variables' `unit` attributes.
    #[serde(rename = "@name")]
    pub name: String,
    /// `<BaseUnit>`: the SI exponents, factor and offset.
    #[serde(rename = "BaseUnit")]
    pub base_unit: Option<BaseUnit>,
    /// `<DisplayUnit>`s.
    #[serde(rename = "DisplayUnit", default)]
    pub display_units: Vec<DisplayUnit>,
}

/// `<BaseUnit>`: value in SI = factor · value + offset, unit = kg^kg · m^m · s^s · A^A · K^K · mol^mol ·
/// cd^cd · rad^rad.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct BaseUnit {
    /// Exponent of kilogram.
    #[serde(rename = "@kg", default)]
    pub kg: i32,
    /// Exponent of metre.
    #[serde(rename = "@m", default)]
    pub m: i32,
    /// Exponent of second.
    #[serde(rename = "@s", default)]
    pub s: i32,
    /// Exponent of ampere.
    #[serde(rename = "@A", default)]
    pub a: i32,
    /// Exponent of kelvin.
    #[serde(rename = "@K", default)]
    pub k: i32,
    /// Exponent of mole.
    #[serde(rename = "@mol", default)]
    pub mol: i32,
    /// Exponent of candela.
    #[serde(rename = "@cd", default)]
    pub cd: i32,
    /// Exponent of radian.
    #[serde(rename = "@rad", default)]
    pub rad: i32,
    /// `factor` (default 1).
    #[serde(rename = "@factor", default = "one")]
    pub factor: f64,
    /// `offset` (default 0).
    #[serde(rename = "@offset", default)]
    pub offset: f64,
}

impl BaseUnit {
    /// The exponents with their SI symbols, in the standard's order.
    pub fn exponents(&self) -> [(&'static str, i32); 8] {
        [
            ("kg", self.kg),
            ("m", self.m),
            ("s", self.s),
            ("A", self.a),
            ("K", self.k),
            ("mol", self.mol),
            ("cd", self.cd),
            ("rad", self.rad),
        ]
    }
}

/// `<DisplayUnit>`: value in display unit = factor · value in unit + offset.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct DisplayUnit {
    /// `name`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `factor` (default 1).
    #[serde(rename = "@factor", default = "one")]
    pub factor: f64,
    /// `offset` (default 0).
    #[serde(rename = "@offset", default)]
    pub offset: f64,
}

fn one() -> f64 {
    1.0
}

/// One `<SimpleType>` of `<TypeDefinitions>`.
#[derive(Debug, Clone, PartialEq)]
pub struct SimpleType {
    /// `name`, as used by `declaredType`.
    pub name: String,
    /// `description`.
    pub description: Option<String>,
    /// The type element and its defaults.
    pub kind: SimpleTypeKind,
}

/// The type element of a `<SimpleType>`.
#[derive(Debug, Clone, PartialEq)]
pub enum SimpleTypeKind {
    /// `<Real>` with its defaults.
    Real(RealType),
    /// `<Integer>` with its defaults.
    Integer(IntegerType),
    /// `<Boolean/>`.
    Boolean,
    /// `<String/>`.
    String,
    /// `<Enumeration>` with its items.
    Enumeration(EnumerationType),
}

impl SimpleTypeKind {
    /// "Real", "Integer", "Boolean", "String" or "Enumeration".
    pub fn type_name(&self) -> &'static str {
        match self {
            SimpleTypeKind::Real(_) => "Real",
            SimpleTypeKind::Integer(_) => "Integer",
            SimpleTypeKind::Boolean => "Boolean",
            SimpleTypeKind::String => "String",
            SimpleTypeKind::Enumeration(_) => "Enumeration",
        }
    }
}

/// The attributes of a Real `<SimpleType>`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct RealType {
    /// `quantity`.
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    /// `unit`.
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    /// `displayUnit`.
    #[serde(rename = "@displayUnit")]
    pub display_unit: Option<String>,
    /// `relativeQuantity` (default false).
    #[serde(rename = "@relativeQuantity", default)]
    pub relative_quantity: bool,
    /// `min`.
    #[serde(rename = "@min")]
    pub min: Option<f64>,
    /// `max`.
    #[serde(rename = "@max")]
    pub max: Option<f64>,
    /// `nominal`.
    #[serde(rename = "@nominal")]
    pub nominal: Option<f64>,
    /// `unbounded` (default false).
    #[serde(rename = "@unbounded", default)]
    pub unbounded: bool,
}

/// The attributes of an Integer `<SimpleType>`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct IntegerType {
    /// `quantity`.
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    /// `min`.
    #[serde(rename = "@min")]
    pub min: Option<i32>,
    /// `max`.
    #[serde(rename = "@max")]
    pub max: Option<i32>,
}

/// An Enumeration `<SimpleType>`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct EnumerationType {
    /// `quantity`.
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    /// The `<Item>`s.
    #[serde(rename = "Item", default)]
    pub items: Vec<EnumerationItem>,
}

/// One `<Item>` of an enumeration type.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct EnumerationItem {
    /// `name`.
    #[serde(rename = "@name")]
    pub name: String,
    /// `value`.
    #[serde(rename = "@value")]
    pub value: i32,
    /// `description`.
    #[serde(rename = "@description")]
    pub description: Option<String>,
}

/// One `<Category>` of `<LogCategories>`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct LogCategory {
    /// `name`, passed to the logger.
    #[serde(rename = "@name")]
    pub name: String,
    /// `description`.
    #[serde(rename = "@description")]
    pub description: Option<String>,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct DefaultExperiment {
    /// `startTime`.
    #[serde(rename = "@startTime")]
    pub start_time: Option<f64>,
    /// `stopTime`.
    #[serde(rename = "@stopTime")]
    pub stop_time: Option<f64>,
    /// `tolerance`.
    #[serde(rename = "@tolerance")]
    pub tolerance: Option<f64>,
    /// `stepSize`.
    #[serde(rename = "@stepSize")]
    pub step_size: Option<f64>,
}

/// `causality` (default local).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Causality {
    /// An independent parameter, set by the environment.
    Parameter,
    /// A parameter computed from other parameters.
    CalculatedParameter,
    /// An input, set by the environment.
    Input,
    /// An output, read by the environment.
    Output,
    /// A variable computed from other variables; not to be used in connections.
    #[default]
    Local,
    /// The independent variable (time).
    Independent,
}

impl Causality {
    /// The attribute value as written in XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

/// `variability` (default continuous).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Variability {
    /// Never changes.
    Constant,
    /// Fixed after initialization.
    Fixed,
    /// Constant between external events (may be changed between steps).
    Tunable,
    /// Constant between internal events.
    Discrete,
    /// No restriction.
    #[default]
    Continuous,
}

impl Variability {
    /// The attribute value as written in XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

/// `initial`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Deserialize)]
#[serde(rename_all = "camelCase")]
pub enum Initial {
    /// Initialized with the start value.
    Exact,
    /// An iteration variable that starts at the start value.
    Approx,
    /// Calculated from other variables.
    Calculated,
}

impl Initial {
    /// The attribute value as written in XML.
    pub fn as_str(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// The base type that selects the `fmi2Get*`/`fmi2Set*` functions (Enumeration uses Integer).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BaseType {
    /// `fmi2Real`.
    Real,
    /// `fmi2Integer` (also enumerations).
    Integer,
    /// `fmi2Boolean`.
    Boolean,
    /// `fmi2String`.
    String,
}

impl fmt::Display for BaseType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            BaseType::Real => "Real",
            BaseType::Integer => "Integer",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        })
    }
}

/// One `<ScalarVariable>`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    /// `name`, unique in the description.
    pub name: String,
    /// `valueReference`, unique per base type except for aliases.
    pub value_reference: u32,
    /// `description`.
    pub description: Option<String>,
    /// `causality` (default local).
    pub causality: Causality,
    /// `variability` (default continuous).
    pub variability: Variability,
    /// `initial` as written; see [`ScalarVariable::initial_or_default`].
    pub initial: Option<Initial>,
    /// `canHandleMultipleSetPerTimeInstant`.
    pub can_handle_multiple_set_per_time_instant: Option<bool>,
    /// The type element and its attributes.
    pub kind: VariableKind,
    /// The 1-based line of the element in its file, where known.
    pub line: Option<usize>,
}

/// The type element of a `<ScalarVariable>` with its attributes.
#[derive(Debug, Clone, PartialEq)]
pub enum VariableKind {
    /// `<Real>`.
    Real(RealVariable),
    /// `<Integer>`.
    Integer(IntegerVariable),
    /// `<Boolean>`.
    Boolean(BooleanVariable),
    /// `<String>`.
    String(StringVariable),
    /// `<Enumeration>`.
    Enumeration(EnumerationVariable),
}

/// The attributes of `<Real>` in a variable.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct RealVariable {
    /// `declaredType`.
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    /// `quantity`.
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    /// `unit`.
    #[serde(rename = "@unit")]
    pub unit: Option<String>,
    /// `displayUnit`.
    #[serde(rename = "@displayUnit")]
    pub display_unit: Option<String>,
    /// `relativeQuantity`.
    #[serde(rename = "@relativeQuantity")]
    pub relative_quantity: Option<bool>,
    /// `min`.
    #[serde(rename = "@min")]
    pub min: Option<f64>,
    /// `max`.
    #[serde(rename = "@max")]
    pub max: Option<f64>,
    /// `nominal`.
    #[serde(rename = "@nominal")]
    pub nominal: Option<f64>,
    /// `unbounded`.
    #[serde(rename = "@unbounded")]
    pub unbounded: Option<bool>,
    /// `start`.
    #[serde(rename = "@start")]
    pub start: Option<f64>,
    /// `derivative`: the 1-based index of the variable this one is the derivative of.
    #[serde(rename = "@derivative")]
    pub derivative: Option<u32>,
    /// `reinit` (Model Exchange only; default false).
    #[serde(rename = "@reinit", default)]
    pub reinit: bool,
}

/// The attributes of `<Integer>` in a variable.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct IntegerVariable {
    /// `declaredType`.
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    /// `quantity`.
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    /// `min`.
    #[serde(rename = "@min")]
    pub min: Option<i32>,
    /// `max`.
    #[serde(rename = "@max")]
    pub max: Option<i32>,
    /// `start`.
    #[serde(rename = "@start")]
    pub start: Option<i32>,
}

/// The attributes of `<Boolean>` in a variable.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct BooleanVariable {
    /// `declaredType`.
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    /// `start`.
    #[serde(rename = "@start")]
    pub start: Option<bool>,
}

/// The attributes of `<String>` in a variable.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct StringVariable {
    /// `declaredType`.
    #[serde(rename = "@declaredType")]
    pub declared_type: Option<String>,
    /// `start`.
    #[serde(rename = "@start")]
    pub start: Option<String>,
}

/// The attributes of `<Enumeration>` in a variable.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
pub struct EnumerationVariable {
    /// `declaredType` (required).
    #[serde(rename = "@declaredType")]
    pub declared_type: String,
    /// `quantity`.
    #[serde(rename = "@quantity")]
    pub quantity: Option<String>,
    /// `min`.
    #[serde(rename = "@min")]
    pub min: Option<i32>,
    /// `max`.
    #[serde(rename = "@max")]
    pub max: Option<i32>,
    /// `start`.
    #[serde(rename = "@start")]
    pub start: Option<i32>,
}

impl VariableKind {
    /// "Real", "Integer", "Boolean", "String" or "Enumeration".
    pub fn type_name(&self) -> &'static str {
        match self {
            VariableKind::Real(_) => "Real",
            VariableKind::Integer(_) => "Integer",
            VariableKind::Boolean(_) => "Boolean",
            VariableKind::String(_) => "String",
            VariableKind::Enumeration(_) => "Enumeration",
        }
    }

    /// The base type whose get/set functions access the variable.
    pub fn base_type(&self) -> BaseType {
        match self {
            VariableKind::Real(_) => BaseType::Real,
            VariableKind::Integer(_) | VariableKind::Enumeration(_) => BaseType::Integer,
            VariableKind::Boolean(_) => BaseType::Boolean,
            VariableKind::String(_) => BaseType::String,
        }
    }

    /// `declaredType`, if any.
    pub fn declared_type(&self) -> Option<&str> {
        match self {
            VariableKind::Real(v) => v.declared_type.as_deref(),
            VariableKind::Integer(v) => v.declared_type.as_deref(),
            VariableKind::Boolean(v) => v.declared_type.as_deref(),
            VariableKind::String(v) => v.declared_type.as_deref(),
            VariableKind::Enumeration(v) => Some(&v.declared_type),
        }
    }

    /// Whether a `start` attribute is present.
    pub fn has_start(&self) -> bool {
        self.start_text().is_some()
    }

    /// The `start` value formatted for display (`None` if absent).
    pub fn start_text(&self) -> Option<String> {
        match self {
            VariableKind::Real(v) => v.start.map(|s| s.to_string()),
            VariableKind::Integer(v) => v.start.map(|s| s.to_string()),
            VariableKind::Boolean(v) => v.start.map(|s| s.to_string()),
            VariableKind::String(v) => v.start.clone(),
            VariableKind::Enumeration(v) => v.start.map(|s| s.to_string()),
        }
    }
}

impl ScalarVariable {
    /// `initial`, or the default the standard's table gives for this causality and variability
    /// (`None` where `initial` is not allowed: inputs and the independent variable).
    pub fn initial_or_default(&self) -> Option<Initial> {
        self.initial
            .or_else(|| default_initial(self.causality, self.variability))
    }

    /// The base type whose get/set functions access the variable.
    pub fn base_type(&self) -> BaseType {
        self.kind.base_type()
    }
}

/// The default `initial` for a causality/variability pair (FMI 2.0 §2.2.7, table of `initial`).
pub(crate) fn default_initial(causality: Causality, variability: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (causality, variability) {
        (C::Input | C::Independent, _) => None,
        (C::Parameter, _) | (_, V::Constant) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

/// `<ModelStructure>`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ModelStructure {
    /// `<Outputs>`: exactly the outputs.
    pub outputs: Vec<Unknown>,
    /// `<Derivatives>`: the state derivatives.
    pub derivatives: Vec<Unknown>,
    /// `<InitialUnknowns>`.
    pub initial_unknowns: Vec<Unknown>,
}

/// One `<Unknown>` of `<ModelStructure>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Unknown {
    /// `index`: the 1-based position of the variable in `<ModelVariables>`.
    pub index: usize,
    /// `dependencies` (1-based indices); `None` means "depends on everything".
    pub dependencies: Option<Vec<usize>>,
    /// `dependenciesKind`, one per dependency.
    pub dependencies_kind: Option<Vec<DependencyKind>>,
    /// The 1-based line of the element in its file, where known.
    pub line: Option<usize>,
}

/// A value of `dependenciesKind`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DependencyKind {
    /// Functional dependency of unknown form.
    Dependent,
    /// Constant factor.
    Constant,
    /// Factor fixed after initialization.
    Fixed,
    /// Factor constant between events.
    Tunable,
    /// Factor constant between internal events.
    Discrete,
}

impl DependencyKind {
    pub(super) fn parse(token: &str) -> Option<DependencyKind> {
        match token {
            "dependent" => Some(DependencyKind::Dependent),
            "constant" => Some(DependencyKind::Constant),
            "fixed" => Some(DependencyKind::Fixed),
            "tunable" => Some(DependencyKind::Tunable),
            "discrete" => Some(DependencyKind::Discrete),
            _ => None,
        }
    }
}

impl ModelDescription {
    /// Reads and validates the description in `path`.
    pub fn from_file(path: impl AsRef<Path>) -> Result<ModelDescription, DescriptionError> {
        let path = path.as_ref();
        let xml = std::fs::read_to_string(path).map_err(|source| DescriptionError::Io {
            file: path.to_path_buf(),
            source,
        })?;
        ModelDescription::from_str(&xml, &path.display().to_string())
    }

    /// Parses and validates the description text `xml`; `origin` names it in errors.
    #[allow(clippy::should_implement_trait)]
    pub fn from_str(xml: &str, origin: &str) -> Result<ModelDescription, DescriptionError> {
        let description = read::parse(xml, origin)?;
        validate::check(&description)?;
        Ok(description)
    }

    /// The variable called `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.by_name.get(name).and_then(|&i| self.model_variables.get(i))
    }

    /// The variable with value reference `vr` among those of base type `base` (the first of an alias
    /// set, in document order).
    pub fn by_vr(&self, base: BaseType, vr: u32) -> Option<&ScalarVariable> {
        self.aliases(base, vr).next()
    }

    /// All variables of base type `base` sharing value reference `vr` (an alias set), in document order.
    pub fn aliases(&self, base: BaseType, vr: u32) -> impl Iterator<Item = &ScalarVariable> {
        self.by_vr
            .get(&(base, vr))
            .map(Vec::as_slice)
            .unwrap_or(&[])
            .iter()
            .filter_map(|&i| self.model_variables.get(i))
    }

    /// The variable at a 1-based ModelStructure index.
    pub fn by_index(&self, index: usize) -> Option<&ScalarVariable> {
        index.checked_sub(1).and_then(|i| self.model_variables.get(i))
    }

    /// The variables with causality output, in document order.
    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.model_variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    /// The unit definition called `name`.
    pub fn unit(&self, name: &str) -> Option<&Unit> {
        self.unit_definitions.iter().find(|u| u.name == name)
    }

    /// The type definition called `name`.
    pub fn simple_type(&self, name: &str) -> Option<&SimpleType> {
        self.type_definitions.iter().find(|t| t.name == name)
    }

    /// The unit of a Real variable: its own `unit`, else its declared type's.
    pub fn effective_unit<'a>(&'a self, variable: &'a ScalarVariable) -> Option<&'a str> {
        let VariableKind::Real(real) = &variable.kind else {
            return None;
        };
        real.unit.as_deref().or_else(|| {
            let declared = self.simple_type(real.declared_type.as_deref()?)?;
            match &declared.kind {
                SimpleTypeKind::Real(t) => t.unit.as_deref(),
                _ => None,
            }
        })
    }
}
