//! The error every description reader returns: which file, which line, which rule.

use std::fmt;
use std::path::PathBuf;

/// The rule of the FMI 2.0 standard (or of XML itself) that a description breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Rule {
    /// The document is not well-formed XML.
    Xml,
    /// An element or attribute is missing or its value has the wrong type (fmi2ModelDescription.xsd).
    Schema,
    /// `fmiVersion` must be "2.0".
    FmiVersion,
    /// A co-simulation FMU needs a `<CoSimulation>` element.
    CoSimulation,
    /// `modelIdentifier` must be a C identifier (it names the binary).
    ModelIdentifier,
    /// Variable names are unique.
    UniqueName,
    /// Variables sharing a value reference within a base type are aliases and must agree.
    ValueReference,
    /// Every `ScalarVariable` has exactly one type element (Real, Integer, Boolean, String, Enumeration).
    VariableType,
    /// Causality and variability combine only as the standard's table allows.
    CausalityVariability,
    /// `initial` takes only the values the table allows for the causality/variability pair.
    Initial,
    /// `start` is required or forbidden depending on causality and initial.
    Start,
    /// `min <= start <= max` and `min <= max`.
    Bounds,
    /// `declaredType` names a `SimpleType` of the same kind.
    DeclaredType,
    /// Every `unit` and `displayUnit` used is defined in `<UnitDefinitions>`.
    Unit,
    /// Type definition names, unit names and enumeration items are unique.
    UniqueDefinition,
    /// `derivative` points at a Real variable.
    Derivative,
    /// `<ModelStructure>` indices are in range and point at the right variables.
    ModelStructure,
}

impl Rule {
    /// A short, stable name for the rule, used in messages.
    pub fn name(self) -> &'static str {
        match self {
            Rule::Xml => "well-formed XML",
            Rule::Schema => "schema",
            Rule::FmiVersion => "fmiVersion",
            Rule::CoSimulation => "CoSimulation element",
            Rule::ModelIdentifier => "modelIdentifier",
            Rule::UniqueName => "unique variable names",
            Rule::ValueReference => "value references",
            Rule::VariableType => "variable type element",
            Rule::CausalityVariability => "causality/variability combination",
            Rule::Initial => "initial attribute",
            Rule::Start => "start attribute",
            Rule::Bounds => "min/max bounds",
            Rule::DeclaredType => "declaredType",
            Rule::Unit => "unit definitions",
            Rule::UniqueDefinition => "unique definitions",
            Rule::Derivative => "derivative attribute",
            Rule::ModelStructure => "ModelStructure",
        }
    }
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a `modelDescription.xml` could not be read or was rejected.
#[derive(Debug, thiserror::Error)]
pub enum DescriptionError {
    /// The file could not be read.
    #[error("{}: cannot read: {source}", file.display())]
    Io {
        /// The file that was to be read.
        file: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// The document breaks a rule of XML or of the FMI 2.0 standard.
    #[error("{file}{}: {message} [rule: {rule}]", line.map(|l| format!(":{l}")).unwrap_or_default())]
    Invalid {
        /// The file (or origin name) of the document.
        file: String,
        /// The 1-based line of the offending element, where known.
        line: Option<usize>,
        /// The rule that is broken.
        rule: Rule,
        /// What is wrong, naming the element or variable.
        message: String,
    },
}

impl DescriptionError {
    /// The broken rule, if the document (rather than the file system) is at fault.
    pub fn rule(&self) -> Option<Rule> {
        match self {
            DescriptionError::Io { .. } => None,
            DescriptionError::Invalid { rule, .. } => Some(*rule),
        }
    }

    /// The 1-based line of the offending element, where known.
    pub fn line(&self) -> Option<usize> {
        match self {
            DescriptionError::Io { .. } => None,
            DescriptionError::Invalid { line, .. } => *line,
        }
    }
}
