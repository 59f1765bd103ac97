//! `ModelInfo` → modelDescription.xml, its GUID, and the FMI 2.0 consistency rules.

use std::collections::HashSet;
use std::fmt::Write as _;

use crate::variables::{
    Causality, Initial, ModelInfo, Value, VarType, Variability, Variable, CATEGORY_CALLS, CATEGORY_ERROR,
    CATEGORY_EVENTS, CATEGORY_FATAL, CATEGORY_WARNING,
};

/// The `generationTool` attribute written into every description.
pub const GENERATION_TOOL: &str = "railcosim fmi2-export";

/// The standard log categories every exported unit declares: (name, description).
pub const STANDARD_LOG_CATEGORIES: [(&str, &str); 5] = [
    (CATEGORY_EVENTS, "Events and informative traces of the model"),
    (CATEGORY_WARNING, "Calls that returned fmi2Warning"),
    (CATEGORY_ERROR, "Calls that returned fmi2Error"),
    (CATEGORY_FATAL, "Calls that returned fmi2Fatal"),
    (CATEGORY_CALLS, "Calls of FMI functions"),
];

/// All declared log categories of a model: the standard ones, then the model's own.
pub fn log_categories(info: &ModelInfo) -> Vec<String> {
    STANDARD_LOG_CATEGORIES
        .iter()
        .map(|(name, _)| (*name).to_string())
        .chain(info.log_categories.iter().map(|(name, _)| name.clone()))
        .collect()
}

/// The `initial` a variable has: the given one, or the standard's default for its combination.
pub fn effective_initial(v: &Variable) -> Option<Initial> {
    if v.initial.is_some() {
        return v.initial;
    }
    match (v.causality, v.variability) {
        (Causality::Input, _) => None,
        (_, Variability::Constant) | (Causality::Parameter, _) => Some(Initial::Exact),
        _ => Some(Initial::Calculated),
    }
}

/// The FMI string of a causality.
pub fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// The FMI string of a variability.
pub fn variability_name(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The FMI string of an `initial` value.
pub fn initial_name(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// The FMI element name of a base type.
pub fn type_name(t: VarType) -> &'static str {
    match t {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// The 1-based ModelVariables indices of the outputs.
pub fn output_indices(info: &ModelInfo) -> Vec<usize> {
    info.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, _)| i + 1)
        .collect()
}

/// The 1-based indices of the initial unknowns: outputs with initial approx/calculated and
/// calculated parameters, sorted.
pub fn initial_unknown_indices(info: &ModelInfo) -> Vec<usize> {
    info.variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            let guessed = matches!(effective_initial(v), Some(Initial::Approx | Initial::Calculated));
            match v.causality {
                Causality::Output => guessed,
                Causality::CalculatedParameter => true,
                _ => false,
            }
        })
        .map(|(i, _)| i + 1)
        .collect()
}

/// The GUID of a model: a UUID v5 of its description without the guid, as `{xxxxxxxx-…}`.
pub fn guid(info: &ModelInfo) -> String {
    let xml = write_xml(info, None);
    let id = uuid::Uuid::new_v5(&uuid::Uuid::NAMESPACE_OID, xml.as_bytes());
    format!("{{{}}}", id.hyphenated())
}

/// The modelDescription.xml of a model (deterministic; no generation date).
pub fn model_description_xml(info: &ModelInfo) -> String {
    let id = guid(info);
    write_xml(info, Some(&id))
}

/// A Real in the shortest representation that parses back to the same bits.
pub fn format_real(x: f64) -> String {
    format!("{x:?}")
}

/// Escape a string for use in an XML attribute value or text.
pub fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for ch in s.chars() {
        match ch {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            '\t' => out.push_str("&#9;"),
            '\n' => out.push_str("&#10;"),
            '\r' => out.push_str("&#13;"),
            // Other control characters are not allowed in XML 1.0 at all, not even as references.
            c if (c as u32) < 0x20 => out.push('\u{FFFD}'),
            c => out.push(c),
        }
    }
    out
}

fn attr(out: &mut String, name: &str, value: &str) {
    let _ = write!(out, " {name}=\"{}\"", xml_escape(value));
}

fn start_string(v: &Value) -> String {
    match v {
        Value::Real(x) => format_real(*x),
        Value::Integer(i) => i.to_string(),
        Value::Boolean(b) => b.to_string(),
        Value::String(s) => s.clone(),
    }
}

fn bound_string(t: VarType, x: f64) -> String {
    if t == VarType::Integer && x.fract() == 0.0 && x.abs() < 1e15 {
        // Integral by validation; print without a fractional part.
        format!("{}", x as i64)
    } else {
        format_real(x)
    }
}

fn write_xml(info: &ModelInfo, guid: Option<&str>) -> String {
    let mut o = String::new();
    o.push_str("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    o.push_str("<fmiModelDescription");
    attr(&mut o, "fmiVersion", "2.0");
    attr(&mut o, "modelName", &info.model_name);
    if let Some(g) = guid {
        attr(&mut o, "guid", g);
    }
    attr(&mut o, "description", &info.description);
    attr(&mut o, "version", &info.version);
    attr(&mut o, "generationTool", GENERATION_TOOL);
    attr(&mut o, "variableNamingConvention", "structured");
    o.push_str(">\n");

    o.push_str("  <CoSimulation");
    attr(&mut o, "modelIdentifier", &info.model_identifier);
    attr(&mut o, "canHandleVariableCommunicationStepSize", "true");
    attr(&mut o, "canInterpolateInputs", "false");
    attr(&mut o, "canNotUseMemoryManagementFunctions", "true");
    attr(&mut o, "canGetAndSetFMUstate", "true");
    attr(&mut o, "canSerializeFMUstate", "true");
    attr(&mut o, "providesDirectionalDerivative", "false");
    o.push_str("/>\n");

    if !info.units.is_empty() {
        o.push_str("  <UnitDefinitions>\n");
        const BASE: [&str; 8] = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
        for u in &info.units {
            o.push_str("    <Unit");
            attr(&mut o, "name", &u.name);
            if u.exponents.iter().all(|&e| e == 0) {
                o.push_str("/>\n");
            } else {
                o.push_str(">\n      <BaseUnit");
                for (name, e) in BASE.iter().zip(u.exponents) {
                    if e != 0 {
                        attr(&mut o, name, &e.to_string());
                    }
                }
                o.push_str("/>\n    </Unit>\n");
            }
        }
        o.push_str("  </UnitDefinitions>\n");
    }

    o.push_str("  <LogCategories>\n");
    let extra = info.log_categories.iter().map(|(n, d)| (n.as_str(), d.as_str()));
    for (name, description) in STANDARD_LOG_CATEGORIES.iter().copied().chain(extra) {
        o.push_str("    <Category");
        attr(&mut o, "name", name);
        if !description.is_empty() {
            attr(&mut o, "description", description);
        }
        o.push_str("/>\n");
    }
    o.push_str("  </LogCategories>\n");

    if let Some(d) = &info.default_experiment {
        o.push_str("  <DefaultExperiment");
        attr(&mut o, "startTime", &format_real(d.start_time));
        attr(&mut o, "stopTime", &format_real(d.stop_time));
        attr(&mut o, "tolerance", &format_real(d.tolerance));
        attr(&mut o, "stepSize", &format_real(d.step_size));
        o.push_str("/>\n");
    }

    if info.variables.is_empty() {
        o.push_str("  <ModelVariables/>\n");
    } else {
        o.push_str("  <ModelVariables>\n");
        for (i, v) in info.variables.iter().enumerate() {
            let _ = writeln!(o, "    <!-- index {} -->", i + 1);
            o.push_str("    <ScalarVariable");
            attr(&mut o, "name", &v.name);
            attr(&mut o, "valueReference", &v.vr.to_string());
            if !v.description.is_empty() {
                attr(&mut o, "description", &v.description);
            }
            attr(&mut o, "causality", causality_name(v.causality));
            attr(&mut o, "variability", variability_name(v.variability));
            if let Some(init) = v.initial {
                attr(&mut o, "initial", initial_name(init));
            }
            o.push_str(">\n      <");
            o.push_str(type_name(v.var_type));
            if let Some(s) = &v.start {
                attr(&mut o, "start", &start_string(s));
            }
            if let Some(u) = &v.unit {
                attr(&mut o, "unit", u);
            }
            if let Some(m) = v.min {
                attr(&mut o, "min", &bound_string(v.var_type, m));
            }
            if let Some(m) = v.max {
                attr(&mut o, "max", &bound_string(v.var_type, m));
            }
            o.push_str("/>\n    </ScalarVariable>\n");
        }
        o.push_str("  </ModelVariables>\n");
    }

    let outputs = output_indices(info);
    let unknowns = initial_unknown_indices(info);
    if outputs.is_empty() && unknowns.is_empty() {
        o.push_str("  <ModelStructure/>\n");
    } else {
        o.push_str("  <ModelStructure>\n");
        for (tag, list) in [("Outputs", &outputs), ("InitialUnknowns", &unknowns)] {
            if list.is_empty() {
                continue;
            }
            let _ = writeln!(o, "    <{tag}>");
            for i in list {
                let _ = writeln!(o, "      <Unknown index=\"{i}\"/>");
            }
            let _ = writeln!(o, "    </{tag}>");
        }
        o.push_str("  </ModelStructure>\n");
    }
    o.push_str("</fmiModelDescription>\n");
    o
}

/// The `initial` values the FMI 2.0 table allows for a combination, or `None` if it is illegal.
fn allowed_initials(c: Causality, v: Variability) -> Option<&'static [Initial]> {
    use Causality as C;
    use Initial::*;
    use Variability as V;
    match (c, v) {
        (C::Parameter, V::Fixed | V::Tunable) => Some(&[Exact]),
        (C::CalculatedParameter, V::Fixed | V::Tunable) => Some(&[Calculated, Approx]),
        (C::Input, V::Discrete | V::Continuous) => Some(&[]),
        (C::Output | C::Local, V::Constant) => Some(&[Exact]),
        (C::Output | C::Local, V::Discrete | V::Continuous) => Some(&[Calculated, Exact, Approx]),
        (C::Local, V::Fixed | V::Tunable) => Some(&[Calculated, Approx]),
        _ => None,
    }
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn check_variable(info: &ModelInfo, v: &Variable, problems: &mut Vec<String>) {
    let what = format!("variable '{}' (vr {})", v.name, v.vr);
    let mut bad = |msg: String| problems.push(format!("{what}: {msg}"));
    if v.name.is_empty() || v.name.chars().any(char::is_control) {
        bad("name is empty or contains control characters".into());
    }
    let Some(allowed) = allowed_initials(v.causality, v.variability) else {
        bad(format!(
            "causality {} with variability {} is not allowed",
            causality_name(v.causality),
            variability_name(v.variability)
        ));
        return;
    };
    if let Some(init) = v.initial {
        if !allowed.contains(&init) {
            bad(format!(
                "initial=\"{}\" is not allowed for causality {} with variability {}",
                initial_name(init),
                causality_name(v.causality),
                variability_name(v.variability)
            ));
        }
    }
    if v.variability == Variability::Continuous && v.var_type != VarType::Real {
        bad("only Real variables can be continuous".into());
    }
    let needs_start = v.causality == Causality::Input
        || matches!(effective_initial(v), Some(Initial::Exact | Initial::Approx));
    match (&v.start, needs_start) {
        (None, true) => bad("a start value is required".into()),
        (Some(_), false) => bad("a start value is not allowed (initial is calculated)".into()),
        _ => {}
    }
    if let Some(start) = &v.start {
        if start.var_type() != v.var_type {
            bad(format!(
                "start value is {} but the variable is {}",
                type_name(start.var_type()),
                type_name(v.var_type)
            ));
        }
        if let Value::Real(x) = start {
            if !x.is_finite() {
                bad(format!("start value {x} is not finite"));
            }
        }
    }
    if let Some(u) = &v.unit {
        if v.var_type != VarType::Real {
            bad(format!("unit '{u}' on a non-Real variable"));
        }
        if !info.units.iter().any(|d| &d.name == u) {
            bad(format!("unit '{u}' is not defined"));
        }
    }
    let numeric = matches!(v.var_type, VarType::Real | VarType::Integer);
    for (label, bound) in [("min", v.min), ("max", v.max)] {
        let Some(b) = bound else { continue };
        if !numeric {
            bad(format!("{label} on a {} variable", type_name(v.var_type)));
        } else if !b.is_finite() {
            bad(format!("{label} {b} is not finite"));
        } else if v.var_type == VarType::Integer
            && (b.fract() != 0.0 || b < f64::from(i32::MIN) || b > f64::from(i32::MAX))
        {
            bad(format!("{label} {b} is not a 32-bit integer"));
        }
    }
    if let (Some(lo), Some(hi)) = (v.min, v.max) {
        if lo > hi {
            bad(format!("min {lo} exceeds max {hi}"));
        }
    }
    let start_num = match &v.start {
        Some(Value::Real(x)) => Some(*x),
        Some(Value::Integer(i)) => Some(f64::from(*i)),
        _ => None,
    };
    if let Some(x) = start_num {
        if v.min.is_some_and(|lo| x < lo) || v.max.is_some_and(|hi| x > hi) {
            bad(format!("start value {x} is outside [min, max]"));
        }
    }
}

/// Check a model against the FMI 2.0 rules; `Err` lists every problem found, separated by "; ".
pub fn validate(info: &ModelInfo) -> Result<(), String> {
    let mut problems = Vec::new();
    if info.model_name.is_empty() {
        problems.push("modelName is empty".to_string());
    }
    if !is_identifier(&info.model_identifier) {
        problems.push(format!(
            "modelIdentifier '{}' is not a C identifier",
            info.model_identifier
        ));
    }
    let mut unit_names = HashSet::new();
    for u in &info.units {
        if u.name.is_empty() {
            problems.push("a unit definition has an empty name".to_string());
        }
        if !unit_names.insert(u.name.as_str()) {
            problems.push(format!("unit '{}' is defined twice", u.name));
        }
    }
    let mut categories: HashSet<&str> = STANDARD_LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
    for (name, _) in &info.log_categories {
        if name.is_empty() {
            problems.push("a log category has an empty name".to_string());
        }
        if !categories.insert(name.as_str()) {
            problems.push(format!("log category '{name}' is declared twice"));
        }
    }
    if let Some(d) = &info.default_experiment {
        let finite = [d.start_time, d.stop_time, d.tolerance, d.step_size]
            .iter()
            .all(|x| x.is_finite());
        if !finite || d.stop_time <= d.start_time || d.tolerance <= 0.0 || d.step_size <= 0.0 {
            problems.push(format!(
                "default experiment {d:?} needs finite values, startTime < stopTime, tolerance > 0, stepSize > 0"
            ));
        }
    }
    let mut names = HashSet::new();
    let mut vrs = HashSet::new();
    for v in &info.variables {
        if !names.insert(v.name.as_str()) {
            problems.push(format!("variable name '{}' is used twice", v.name));
        }
        if !vrs.insert(v.vr) {
            problems.push(format!("value reference {} is used twice", v.vr));
        }
        check_variable(info, v, &mut problems);
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(problems.join("; "))
    }
}

#[cfg(test)]
#[path = "description_tests.rs"]
mod tests;
