//! A co-simulation system: components (instances of units; several may share one FMU), their parameter
//! values, and connections from outputs to inputs. Built in code ([`SystemBuilder`]) or read from an
//! SSP `.ssd` ([`crate::ssp`]); [`System::resolve`] opens the units and checks every name, type and
//! causality.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::fmi2::{BaseType, BaseUnit, Causality, Fmu, ImportError, ScalarVariable, Value, Variability};

/// One component: an instance of the unit in `source`.
#[derive(Debug, Clone, PartialEq)]
pub struct Component {
    /// The instance name, unique in the system (no dots).
    pub name: String,
    /// The `.fmu` archive or unpacked folder.
    pub source: PathBuf,
    /// Start values applied before initialization, by variable name, in order.
    pub parameters: Vec<(String, Value)>,
}

/// A variable of a component.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Endpoint {
    /// The component's name.
    pub component: String,
    /// The variable's name.
    pub variable: String,
}

impl Endpoint {
    /// `component.variable`: the component name is everything before the first dot.
    pub fn parse(text: &str) -> Option<Endpoint> {
        let (component, variable) = text.split_once('.')?;
        if component.is_empty() || variable.is_empty() {
            return None;
        }
        Some(Endpoint {
            component: component.to_string(),
            variable: variable.to_string(),
        })
    }
}

impl std::fmt::Display for Endpoint {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

/// A connection: the value of output `from` is passed to input `to` at every communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// The output (start of the connection).
    pub from: Endpoint,
    /// The input (end of the connection).
    pub to: Endpoint,
    /// How the value changes on the way (unit conversion, SSP linear transformation).
    pub transformation: Transformation,
}

/// A unit by name with its SI definition (value in SI = factor · value + offset), as a system file
/// or a unit's `<UnitDefinitions>` gives it.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedUnit {
    /// The unit's name, e.g. `mm`.
    pub name: String,
    /// Its `BaseUnit`, if defined.
    pub base: Option<BaseUnit>,
}

/// What a connection does to the value it moves: first conversion from the start's unit to the
/// end's (unless `convert_units` is false: SSP `suppressUnitConversion`), then
/// `target = factor · source + offset` (SSP `ssc:LinearTransformation`).
#[derive(Debug, Clone, PartialEq)]
pub struct Transformation {
    /// Linear factor, applied after unit conversion.
    pub factor: f64,
    /// Linear offset, in the end's unit.
    pub offset: f64,
    /// Convert between the two ends' units where they differ.
    pub convert_units: bool,
    /// The start connector's unit as the system file declares it (else the unit's own is used).
    pub from_unit: Option<NamedUnit>,
    /// The end connector's unit as the system file declares it (else the unit's own is used).
    pub to_unit: Option<NamedUnit>,
}

impl Default for Transformation {
    fn default() -> Transformation {
        Transformation {
            factor: 1.0,
            offset: 0.0,
            convert_units: true,
            from_unit: None,
            to_unit: None,
        }
    }
}

impl Transformation {
    /// Whether the SSP linear transformation is the identity.
    pub fn is_identity(&self) -> bool {
        self.factor == 1.0 && self.offset == 0.0
    }
}

impl Connection {
    /// A connection from `from` to `to` that passes the value on (units converted where they differ).
    pub fn new(from: Endpoint, to: Endpoint) -> Connection {
        Connection {
            from,
            to,
            transformation: Transformation::default(),
        }
    }
}

/// Start, stop and communication step of a run, where the system file gives them.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Experiment {
    /// Start time, s.
    pub start: Option<f64>,
    /// Stop time, s.
    pub stop: Option<f64>,
    /// Communication step, s (an annotation in `.ssd` files: SSP 1.0 has no step size).
    pub step: Option<f64>,
}

/// How a system is meant to be run, where its file says so (a scenario; an annotation of type
/// `org.railcosim.run` in `.ssd` files): the command line overrides each setting.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RunDefaults {
    /// Coupling algorithm: `jacobi`, `gauss-seidel` or `iterative`.
    pub algorithm: Option<String>,
    /// Relative tolerance of the iterated values.
    pub rtol: Option<f64>,
    /// Absolute tolerance of the iterated values.
    pub atol: Option<f64>,
    /// What `rtol` is relative to: `value` (|x|) or `peak` (the largest |x| so far).
    pub tolerance_scale: Option<String>,
    /// Most iterations per macro step.
    pub max_iterations: Option<u32>,
    /// First guess of each step's iteration: `constant`, `linear` or `quadratic` extrapolation.
    pub predictor: Option<String>,
    /// Interface quasi-Newton (IQN-ILS) updates reusing the secant columns of this many past steps.
    pub quasi_newton: Option<u32>,
    /// Mixing of the residual the quasi-Newton columns do not explain: `plain` or `adaptive`.
    pub mixing: Option<String>,
    /// Stepping order, component names.
    pub order: Vec<String>,
    /// The strongly coupled group (iterative): component names; empty = every component.
    pub iterate: Vec<String>,
    /// Variables to record, patterns over `component.variable`; empty = every output.
    pub record: Vec<String>,
    /// The post-processing report to write after the run (`train-bridge`, `windshield`, `sprung-mass`).
    pub report: Option<String>,
}

impl RunDefaults {
    /// Whether nothing is set.
    pub fn is_empty(&self) -> bool {
        *self == RunDefaults::default()
    }
}

/// A system description.
#[derive(Debug, Clone, PartialEq)]
pub struct System {
    /// The system's name.
    pub name: String,
    /// The components, in order (the default Gauss–Seidel order).
    pub components: Vec<Component>,
    /// The connections.
    pub connections: Vec<Connection>,
    /// The default experiment.
    pub experiment: Experiment,
    /// How the system is meant to be run.
    pub run: RunDefaults,
    /// Where the system came from (a file, or "(built in code)"), for messages.
    pub origin: String,
    /// Parameter values given in a unit of their own (SSP `ssv:Real unit`): (component, parameter,
    /// unit); converted to the variable's unit when the system is resolved.
    pub parameter_units: Vec<(String, String, NamedUnit)>,
    /// Files that must live as long as the system (an unpacked `.ssp`).
    pub(crate) keep: Keep,
}

/// Keeps a temporary folder alive (it is only dropped); compares equal to any other.
#[derive(Debug, Clone, Default)]
pub(crate) struct Keep(#[allow(dead_code)] pub Option<std::sync::Arc<tempfile::TempDir>>);

impl PartialEq for Keep {
    fn eq(&self, _other: &Keep) -> bool {
        true
    }
}

/// Why a system is invalid.
#[derive(Debug, thiserror::Error)]
pub enum SystemError {
    /// A rule about names, types or causalities is broken.
    #[error("{file}: {element}: {message}")]
    Invalid {
        /// The system file (or "(built in code)").
        file: String,
        /// The element at fault (with its line in a file, where known).
        element: String,
        /// What is wrong.
        message: String,
    },
    /// A component's unit could not be opened.
    #[error("{file}: component \"{component}\": {source}")]
    Import {
        /// The system file.
        file: String,
        /// The component.
        component: String,
        /// Why the unit could not be opened.
        #[source]
        source: Box<ImportError>,
    },
    /// The system file could not be read or written.
    #[error("{}: {action}: {source}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What was being done.
        action: &'static str,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
}

/// Builds a [`System`] in code.
#[derive(Debug, Clone)]
pub struct SystemBuilder {
    system: System,
    errors: Vec<String>,
}

impl System {
    /// A builder for a system called `name`.
    pub fn builder(name: &str) -> SystemBuilder {
        SystemBuilder {
            system: System {
                name: name.to_string(),
                components: Vec::new(),
                connections: Vec::new(),
                experiment: Experiment::default(),
                run: RunDefaults::default(),
                origin: "(built in code)".to_string(),
                parameter_units: Vec::new(),
                keep: Keep::default(),
            },
            errors: Vec::new(),
        }
    }

    /// The component called `name`.
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    fn invalid(&self, element: impl Into<String>, message: impl Into<String>) -> SystemError {
        SystemError::Invalid {
            file: self.origin.clone(),
            element: element.into(),
            message: message.into(),
        }
    }

    /// Checks what can be checked without the units: component names unique and without dots,
    /// connections between known components.
    pub fn check_names(&self) -> Result<(), SystemError> {
        let mut seen = HashMap::new();
        for c in &self.components {
            let element = format!("component \"{}\"", c.name);
            if c.name.is_empty() || c.name.contains('.') {
                return Err(self.invalid(element, "component names are non-empty and contain no dot"));
            }
            if seen.insert(c.name.as_str(), ()).is_some() {
                return Err(self.invalid(element, "duplicate component name"));
            }
        }
        for k in &self.connections {
            for end in [&k.from, &k.to] {
                if !seen.contains_key(end.component.as_str()) {
                    return Err(self.invalid(
                        connection_element(k),
                        format!("unknown component \"{}\"", end.component),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Opens every component's unit (each distinct source once) and checks the parameters and
    /// connections against the descriptions.
    pub fn resolve(&self) -> Result<Resolved, SystemError> {
        self.resolve_with(true)
    }

    /// [`System::resolve`] for isolated runs: the units' binaries are not loaded into this process
    /// ([`Fmu::open_unloaded`]), so one that crashes while loading fails in its own process.
    pub fn resolve_isolated(&self) -> Result<Resolved, SystemError> {
        self.resolve_with(false)
    }

    fn resolve_with(&self, load: bool) -> Result<Resolved, SystemError> {
        self.check_names()?;
        let mut opened: HashMap<PathBuf, Fmu> = HashMap::new();
        let mut components = Vec::new();
        for c in &self.components {
            let key = c.source.canonicalize().unwrap_or_else(|_| c.source.clone());
            let fmu = match opened.get(&key) {
                Some(f) => f.clone(),
                None => {
                    let opened_fmu = if load {
                        Fmu::open(&c.source)
                    } else {
                        Fmu::open_unloaded(&c.source)
                    };
                    let f = opened_fmu.map_err(|source| SystemError::Import {
                        file: self.origin.clone(),
                        component: c.name.clone(),
                        source: Box::new(source),
                    })?;
                    opened.insert(key, f.clone());
                    f
                }
            };
            let mut parameters = Vec::new();
            for (name, value) in &c.parameters {
                let element = format!("parameter \"{}.{name}\"", c.name);
                let Some(v) = fmu.description().variable(name) else {
                    return Err(self.invalid(element, unknown_variable(&fmu, name)));
                };
                settable_before_initialization(v).map_err(|m| self.invalid(element.clone(), m))?;
                let given_unit = self
                    .parameter_units
                    .iter()
                    .find(|(comp, p, _)| *comp == c.name && p == name)
                    .map(|(_, _, u)| u);
                let value = match (given_unit, value) {
                    (Some(unit), Value::Real(x)) => {
                        let (factor, offset) = conversion(unit, end_unit(None, &fmu, v).as_ref())
                            .map_err(|m| self.invalid(element.clone(), m))?;
                        Value::Real(factor * x + offset)
                    }
                    _ => value.clone(),
                };
                let value = coerce(&value, v.base_type()).ok_or_else(|| {
                    self.invalid(
                        element.clone(),
                        format!(
                            "a {} value cannot be given to the {} variable",
                            value.base_type(),
                            v.base_type()
                        ),
                    )
                })?;
                parameters.push((v.base_type(), v.value_reference, value));
            }
            components.push(ResolvedComponent {
                name: c.name.clone(),
                fmu,
                parameters,
            });
        }
        let index: HashMap<&str, usize> = self
            .components
            .iter()
            .enumerate()
            .map(|(i, c)| (c.name.as_str(), i))
            .collect();
        let mut fed: HashMap<(usize, BaseType, u32), &Connection> = HashMap::new();
        let mut links = Vec::new();
        for k in &self.connections {
            let element = connection_element(k);
            let find = |end: &Endpoint| -> Result<(usize, &ScalarVariable), SystemError> {
                let i = index.get(end.component.as_str()).copied().unwrap_or(0);
                let fmu = &components[i].fmu;
                fmu.description()
                    .variable(&end.variable)
                    .map(|v| (i, v))
                    .ok_or_else(|| self.invalid(element.clone(), unknown_variable(fmu, &end.variable)))
            };
            let (from_unit, from) = find(&k.from)?;
            let (to_unit, to) = find(&k.to)?;
            if !matches!(
                from.causality,
                Causality::Output | Causality::Parameter | Causality::CalculatedParameter
            ) {
                return Err(self.invalid(
                    element,
                    format!(
                        "the start \"{}\" has causality {}; a connection starts at an output (or parameter)",
                        k.from,
                        from.causality.as_str()
                    ),
                ));
            }
            if to.causality != Causality::Input {
                return Err(self.invalid(
                    element,
                    format!(
                        "the end \"{}\" has causality {}; a connection ends at an input",
                        k.to,
                        to.causality.as_str()
                    ),
                ));
            }
            if from.kind.type_name() != to.kind.type_name() && from.base_type() != to.base_type() {
                return Err(self.invalid(
                    element,
                    format!(
                        "type mismatch: \"{}\" is {} but \"{}\" is {}",
                        k.from,
                        from.kind.type_name(),
                        k.to,
                        to.kind.type_name()
                    ),
                ));
            }
            if from.base_type() == BaseType::String {
                return Err(self.invalid(element, "String connections are not supported by the master"));
            }
            if let Some(other) = fed.insert((to_unit, to.base_type(), to.value_reference), k) {
                return Err(self.invalid(
                    element,
                    format!("the input \"{}\" is already fed by \"{}\"", k.to, other.from),
                ));
            }
            let linear = linear_map(
                k,
                (&components[from_unit].fmu, from),
                (&components[to_unit].fmu, to),
            )
            .map_err(|m| self.invalid(element.clone(), m))?;
            links.push(Link {
                from_unit,
                from_vr: from.value_reference,
                to_unit,
                to_vr: to.value_reference,
                base: from.base_type(),
                name: format!("{} → {}", k.from, k.to),
                linear,
            });
        }
        Ok(Resolved {
            system: self.clone(),
            components,
            links,
        })
    }
}

/// The unit of one end: as the system file declares it, else the unit's own (with its definition).
fn end_unit(declared: Option<&NamedUnit>, fmu: &Fmu, v: &ScalarVariable) -> Option<NamedUnit> {
    declared.cloned().or_else(|| {
        let md = fmu.description();
        let name = md.effective_unit(v)?;
        Some(NamedUnit {
            name: name.to_string(),
            base: md.unit(name).and_then(|u| u.base_unit.clone()),
        })
    })
}

/// `(factor, offset)` converting values in unit `from` to unit `to` (identity if `to` is not known or
/// the names agree); an error if the units measure different quantities or one is undefined.
fn conversion(from: &NamedUnit, to: Option<&NamedUnit>) -> Result<(f64, f64), String> {
    let Some(to) = to else {
        return match &from.base {
            Some(b) if b.factor == 1.0 && b.offset == 0.0 => Ok((1.0, 0.0)),
            _ => Err(format!(
                "the value is given in \"{}\" but the variable states no unit to convert it to",
                from.name
            )),
        };
    };
    if from.name == to.name {
        return Ok((1.0, 0.0));
    }
    match (&from.base, &to.base) {
        (Some(x), Some(y)) if x.exponents() == y.exponents() => {
            Ok((x.factor / y.factor, (x.offset - y.offset) / y.factor))
        }
        (Some(_), Some(_)) => Err(format!(
            "\"{}\" and \"{}\" measure different quantities (their SI exponents differ)",
            from.name, to.name
        )),
        _ => Err(format!(
            "cannot convert \"{}\" to \"{}\": {} no BaseUnit definition",
            from.name,
            to.name,
            if from.base.is_none() { &from.name } else { &to.name }
        )),
    }
}

/// The connection's whole change of the value as `(factor, offset)`, `None` for the identity: unit
/// conversion (where the ends' units differ and conversion is not suppressed), then the linear
/// transformation.
fn linear_map(
    k: &Connection,
    (from_fmu, from): (&Fmu, &ScalarVariable),
    (to_fmu, to): (&Fmu, &ScalarVariable),
) -> Result<Option<(f64, f64)>, String> {
    let t = &k.transformation;
    let real = from.base_type() == BaseType::Real && to.base_type() == BaseType::Real;
    if !t.is_identity() && !real {
        return Err(format!(
            "a linear transformation (factor {}, offset {}) applies to Real connections only",
            t.factor, t.offset
        ));
    }
    let (mut factor, mut offset) = (1.0, 0.0);
    if t.convert_units && real {
        let a = end_unit(t.from_unit.as_ref(), from_fmu, from);
        let b = end_unit(t.to_unit.as_ref(), to_fmu, to);
        if let (Some(a), Some(b)) = (a, b) {
            if a.name != b.name {
                match (&a.base, &b.base) {
                    (Some(x), Some(y)) if x.exponents() == y.exponents() => {
                        factor = x.factor / y.factor;
                        offset = (x.offset - y.offset) / y.factor;
                    }
                    // The units' own declarations (not the system file's): connected as before, said with -v.
                    (Some(_), Some(_)) if t.from_unit.is_none() || t.to_unit.is_none() => log::info!(
                        "connection {} → {}: the units \"{}\" and \"{}\" measure different quantities; the \
                         value is passed on unconverted",
                        k.from,
                        k.to,
                        a.name,
                        b.name
                    ),
                    (Some(_), Some(_)) => {
                        // Both units declared by the system file: a modelling error SSP refuses.
                        return Err(format!(
                        "the units \"{}\" of {} and \"{}\" of {} measure different quantities (SI exponents \
                             differ); give suppressUnitConversion=\"true\" to connect them unconverted",
                        a.name, k.from, b.name, k.to
                    ));
                    }
                    _ => log::warn!(
                        "connection {} → {}: the units \"{}\" and \"{}\" differ but {} no BaseUnit \
                         definition; the value is passed on unconverted",
                        k.from,
                        k.to,
                        a.name,
                        b.name,
                        if a.base.is_none() {
                            format!("\"{}\" has", a.name)
                        } else {
                            format!("\"{}\" has", b.name)
                        }
                    ),
                }
            }
        }
    }
    let (factor, offset) = (t.factor * factor, t.factor * offset + t.offset);
    Ok((factor != 1.0 || offset != 0.0).then_some((factor, offset)))
}

fn connection_element(k: &Connection) -> String {
    format!("connection {} → {}", k.from, k.to)
}

fn unknown_variable(fmu: &Fmu, name: &str) -> String {
    let md = fmu.description();
    let mut close: Vec<&str> = md
        .model_variables
        .iter()
        .map(|v| v.name.as_str())
        .filter(|n| n.starts_with(name.get(..2).unwrap_or(name)))
        .take(5)
        .collect();
    close.sort_unstable();
    let hint = if close.is_empty() {
        String::new()
    } else {
        format!(" (similar: {})", close.join(", "))
    };
    format!(
        "unknown variable \"{name}\" in {} (model {}){hint}",
        fmu.origin().display(),
        md.model_name
    )
}

fn settable_before_initialization(v: &ScalarVariable) -> Result<(), String> {
    let ok = v.variability != Variability::Constant
        && match v.causality {
            Causality::Parameter | Causality::Input => true,
            Causality::Local => v.kind.has_start(),
            _ => false,
        };
    if ok {
        Ok(())
    } else {
        Err(format!(
            "\"{}\" ({} {}) cannot be given a start value",
            v.name,
            v.variability.as_str(),
            v.causality.as_str()
        ))
    }
}

/// The value as the base type `base` (Integer → Real widening and exact Real → Integer allowed).
fn coerce(value: &Value, base: BaseType) -> Option<Value> {
    match (value, base) {
        (v, b) if v.base_type() == b => Some(v.clone()),
        (Value::Integer(i), BaseType::Real) => Some(Value::Real(f64::from(*i))),
        (Value::Real(x), BaseType::Integer) if x.fract() == 0.0 && x.abs() <= f64::from(i32::MAX) => {
            // Checked exact and in range just above.
            #[allow(clippy::cast_possible_truncation)]
            Some(Value::Integer(*x as i32))
        }
        (Value::String(s), b) => Value::parse(b, s),
        _ => None,
    }
}

impl SystemBuilder {
    /// Adds a component `name`, an instance of the unit in `source`.
    pub fn component(mut self, name: &str, source: impl AsRef<Path>) -> SystemBuilder {
        self.system.components.push(Component {
            name: name.to_string(),
            source: source.as_ref().to_path_buf(),
            parameters: Vec::new(),
        });
        self
    }

    /// Gives `component.variable` (e.g. `"m1.k"`) a start value.
    pub fn parameter(mut self, variable: &str, value: impl Into<Value>) -> SystemBuilder {
        let value = value.into();
        match Endpoint::parse(variable) {
            Some(end) => match self
                .system
                .components
                .iter_mut()
                .find(|c| c.name == end.component)
            {
                Some(c) => c.parameters.push((end.variable, value)),
                None => self
                    .errors
                    .push(format!("parameter \"{variable}\": unknown component")),
            },
            None => self
                .errors
                .push(format!("parameter \"{variable}\": expected component.variable")),
        }
        self
    }

    /// Connects output `from` to input `to`, both `component.variable`.
    pub fn connect(mut self, from: &str, to: &str) -> SystemBuilder {
        match (Endpoint::parse(from), Endpoint::parse(to)) {
            (Some(from), Some(to)) => self.system.connections.push(Connection::new(from, to)),
            _ => self
                .errors
                .push(format!("connection {from} → {to}: expected component.variable")),
        }
        self
    }

    /// Sets the default experiment.
    pub fn experiment(mut self, start: f64, stop: f64, step: f64) -> SystemBuilder {
        self.system.experiment = Experiment {
            start: Some(start),
            stop: Some(stop),
            step: Some(step),
        };
        self
    }

    /// The system, after the checks that need no units ([`System::check_names`]).
    pub fn build(self) -> Result<System, SystemError> {
        if let Some(message) = self.errors.first() {
            return Err(self.system.invalid("builder", message.clone()));
        }
        self.system.check_names()?;
        Ok(self.system)
    }
}

impl From<f64> for Value {
    fn from(x: f64) -> Value {
        Value::Real(x)
    }
}

impl From<i32> for Value {
    fn from(i: i32) -> Value {
        Value::Integer(i)
    }
}

impl From<bool> for Value {
    fn from(b: bool) -> Value {
        Value::Boolean(b)
    }
}

impl From<&str> for Value {
    fn from(s: &str) -> Value {
        Value::String(s.to_string())
    }
}

/// A component with its opened unit and its parameters as (type, value reference, value).
#[derive(Debug, Clone)]
pub struct ResolvedComponent {
    /// The instance name.
    pub name: String,
    /// The opened unit.
    pub fmu: Fmu,
    /// Start values to set before initialization.
    pub parameters: Vec<(BaseType, u32, Value)>,
}

/// A checked connection by unit index and value reference.
#[derive(Debug, Clone, PartialEq)]
pub struct Link {
    /// The index of the component the value comes from.
    pub from_unit: usize,
    /// Its value reference.
    pub from_vr: u32,
    /// The index of the component the value goes to.
    pub to_unit: usize,
    /// Its value reference.
    pub to_vr: u32,
    /// The base type of both ends.
    pub base: BaseType,
    /// `a.y → b.u`, for messages.
    pub name: String,
    /// `(factor, offset)`: the value arrives as `factor · value + offset` (unit conversion and SSP
    /// linear transformation); `None` passes it on unchanged.
    pub linear: Option<(f64, f64)>,
}

/// A system whose units are open and whose connections are checked.
#[derive(Debug, Clone)]
pub struct Resolved {
    /// The system as described.
    pub system: System,
    /// The components, in the system's order.
    pub components: Vec<ResolvedComponent>,
    /// The connections.
    pub links: Vec<Link>,
}
