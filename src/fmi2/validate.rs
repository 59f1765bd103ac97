//! The FMI 2.0 rules a parsed description must satisfy beyond the XML schema: names, value references,
//! the causality/variability/initial table, start values, bounds, types, units and ModelStructure.

use std::collections::{HashMap, HashSet};

use super::description::{
    default_initial, Causality, Initial, ModelDescription, ScalarVariable, SimpleTypeKind, Unknown,
    Variability, VariableKind,
};
use super::error::{DescriptionError, Rule};

/// Checks every rule; returns the first violation found, in document order within each rule group.
pub(crate) fn check(md: &ModelDescription) -> Result<(), DescriptionError> {
    let fail = |line: Option<usize>, rule: Rule, message: String| {
        Err(DescriptionError::Invalid {
            file: md.origin.clone(),
            line,
            rule,
            message,
        })
    };

    let id = &md.co_simulation.model_identifier;
    if !is_c_identifier(id) {
        return fail(
            None,
            Rule::ModelIdentifier,
            format!("modelIdentifier \"{id}\" is not a C identifier ([A-Za-z_][A-Za-z0-9_]*)"),
        );
    }

    check_definitions(md)?;

    let mut names: HashMap<&str, &ScalarVariable> = HashMap::new();
    for v in &md.model_variables {
        if let Some(first) = names.insert(&v.name, v) {
            return fail(
                v.line,
                Rule::UniqueName,
                format!("variable name \"{}\" is used twice{}", v.name, at(first.line)),
            );
        }
    }

    let mut independent: Option<&ScalarVariable> = None;
    for v in &md.model_variables {
        check_variable(md, v)?;
        if v.causality == Causality::Independent {
            if let Some(first) = independent {
                return fail(
                    v.line,
                    Rule::CausalityVariability,
                    format!(
                        "variable \"{}\" is a second independent variable{}",
                        v.name,
                        at(first.line).replace("first", "the other")
                    ),
                );
            }
            independent = Some(v);
        }
    }

    check_aliases(md)?;
    check_model_structure(md)
}

fn at(line: Option<usize>) -> String {
    line.map(|l| format!(" (first at line {l})")).unwrap_or_default()
}

fn is_c_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn check_definitions(md: &ModelDescription) -> Result<(), DescriptionError> {
    let fail = |rule: Rule, message: String| {
        Err(DescriptionError::Invalid {
            file: md.origin.clone(),
            line: None,
            rule,
            message,
        })
    };
    let mut units = HashSet::new();
    for u in &md.unit_definitions {
        if !units.insert(u.name.as_str()) {
            return fail(
                Rule::UniqueDefinition,
                format!("unit \"{}\" is defined twice", u.name),
            );
        }
        let mut display = HashSet::new();
        for d in &u.display_units {
            if !display.insert(d.name.as_str()) {
                return fail(
                    Rule::UniqueDefinition,
                    format!("unit \"{}\" defines display unit \"{}\" twice", u.name, d.name),
                );
            }
        }
    }
    let mut types = HashSet::new();
    for t in &md.type_definitions {
        if !types.insert(t.name.as_str()) {
            return fail(
                Rule::UniqueDefinition,
                format!("type \"{}\" is defined twice", t.name),
            );
        }
        match &t.kind {
            SimpleTypeKind::Real(r) => {
                check_unit_use(
                    md,
                    &format!("type \"{}\"", t.name),
                    r.unit.as_deref(),
                    r.display_unit.as_deref(),
                    None,
                )?;
                if let (Some(min), Some(max)) = (r.min, r.max) {
                    if min > max {
                        return fail(
                            Rule::Bounds,
                            format!("type \"{}\": min {min} > max {max}", t.name),
                        );
                    }
                }
            }
            SimpleTypeKind::Integer(i) => {
                if let (Some(min), Some(max)) = (i.min, i.max) {
                    if min > max {
                        return fail(
                            Rule::Bounds,
                            format!("type \"{}\": min {min} > max {max}", t.name),
                        );
                    }
                }
            }
            SimpleTypeKind::Enumeration(e) => {
                if e.items.is_empty() {
                    return fail(
                        Rule::UniqueDefinition,
                        format!("enumeration type \"{}\" has no <Item>", t.name),
                    );
                }
                let mut item_names = HashSet::new();
                let mut values = HashSet::new();
                for item in &e.items {
                    if !item_names.insert(item.name.as_str()) || !values.insert(item.value) {
                        return fail(
                            Rule::UniqueDefinition,
                            format!(
                                "enumeration type \"{}\": item \"{}\" = {} repeats a name or value",
                                t.name, item.name, item.value
                            ),
                        );
                    }
                }
            }
            SimpleTypeKind::Boolean | SimpleTypeKind::String => {}
        }
    }
    Ok(())
}

/// `unit` and `displayUnit` must be defined; `displayUnit` must belong to the unit in force.
fn check_unit_use(
    md: &ModelDescription,
    what: &str,
    unit: Option<&str>,
    display_unit: Option<&str>,
    line: Option<usize>,
) -> Result<(), DescriptionError> {
    let fail = |message: String| {
        Err(DescriptionError::Invalid {
            file: md.origin.clone(),
            line,
            rule: Rule::Unit,
            message,
        })
    };
    let Some(unit) = unit else {
        if let Some(d) = display_unit {
            return fail(format!("{what}: displayUnit \"{d}\" without a unit"));
        }
        return Ok(());
    };
    let Some(definition) = md.unit(unit) else {
        return fail(format!(
            "{what}: unit \"{unit}\" is not defined in <UnitDefinitions>"
        ));
    };
    if let Some(d) = display_unit {
        if !definition.display_units.iter().any(|du| du.name == d) {
            return fail(format!(
                "{what}: displayUnit \"{d}\" is not a <DisplayUnit> of unit \"{unit}\""
            ));
        }
    }
    Ok(())
}

fn check_variable(md: &ModelDescription, v: &ScalarVariable) -> Result<(), DescriptionError> {
    use Causality as C;
    use Variability as V;
    let fail = |rule: Rule, message: String| {
        Err(DescriptionError::Invalid {
            file: md.origin.clone(),
            line: v.line,
            rule,
            message,
        })
    };
    let name = &v.name;
    let (causality, variability) = (v.causality.as_str(), v.variability.as_str());

    // The causality/variability table (FMI 2.0 §2.2.7).
    let combination = match (v.causality, v.variability) {
        (C::Parameter | C::CalculatedParameter, V::Fixed | V::Tunable) => Ok(()),
        (C::Parameter | C::CalculatedParameter, _) => Err("a parameter must be fixed or tunable"),
        (C::Input, V::Constant) => Err("a constant cannot be an input (it never changes)"),
        (C::Input | C::Output, V::Fixed | V::Tunable) => {
            Err("fixed/tunable inputs and outputs are parameters or calculatedParameters")
        }
        (C::Independent, V::Continuous) => Ok(()),
        (C::Independent, _) => Err("the independent variable must be continuous"),
        _ => Ok(()),
    };
    if let Err(why) = combination {
        return fail(
            Rule::CausalityVariability,
            format!("variable \"{name}\": causality=\"{causality}\" with variability=\"{variability}\" is not allowed: {why}"),
        );
    }
    let is_real = matches!(v.kind, VariableKind::Real(_));
    if v.variability == V::Continuous && !is_real {
        return fail(
            Rule::CausalityVariability,
            format!(
                "variable \"{name}\": a {} variable cannot be continuous (the default variability); \
                 declare variability=\"discrete\" or another",
                v.kind.type_name()
            ),
        );
    }
    if v.causality == C::Independent && !is_real {
        return fail(
            Rule::CausalityVariability,
            format!(
                "variable \"{name}\": the independent variable must be Real, not {}",
                v.kind.type_name()
            ),
        );
    }

    // The initial table.
    if let Some(initial) = v.initial {
        let allowed: &[Initial] = match (v.causality, v.variability) {
            (C::Input | C::Independent, _) => &[],
            (C::Parameter, _) | (_, V::Constant) => &[Initial::Exact],
            (C::CalculatedParameter, _) | (C::Local, V::Fixed | V::Tunable) => {
                &[Initial::Approx, Initial::Calculated]
            }
            _ => &[Initial::Exact, Initial::Approx, Initial::Calculated],
        };
        if !allowed.contains(&initial) {
            let allowed_text = if allowed.is_empty() {
                "no initial attribute".to_string()
            } else {
                allowed
                    .iter()
                    .map(|i| format!("\"{}\"", i.as_str()))
                    .collect::<Vec<_>>()
                    .join(" or ")
            };
            return fail(
                Rule::Initial,
                format!(
                    "variable \"{name}\": initial=\"{}\" is not allowed with causality=\"{causality}\", \
                     variability=\"{variability}\" (allowed: {allowed_text})",
                    initial.as_str()
                ),
            );
        }
    }

    // Start values.
    let has_start = v.kind.has_start();
    let effective = v.initial.or_else(|| default_initial(v.causality, v.variability));
    if v.causality == C::Independent && has_start {
        return fail(
            Rule::Start,
            format!("variable \"{name}\": the independent variable must not have a start value"),
        );
    }
    if v.causality == C::Input && !has_start {
        return fail(
            Rule::Start,
            format!("variable \"{name}\": an input needs a start value"),
        );
    }
    match effective {
        Some(i @ (Initial::Exact | Initial::Approx)) if !has_start => {
            let why = if v.initial.is_some() {
                ""
            } else {
                " (the default for its causality and variability)"
            };
            return fail(
                Rule::Start,
                format!(
                    "variable \"{name}\": initial=\"{}\"{why} needs a start value",
                    i.as_str()
                ),
            );
        }
        Some(Initial::Calculated) if has_start => {
            let why = if v.initial.is_some() {
                ""
            } else {
                " (the default for its causality and variability)"
            };
            return fail(
                Rule::Start,
                format!("variable \"{name}\": initial=\"calculated\"{why} must not have a start value"),
            );
        }
        _ => {}
    }

    // Declared type, units, bounds, derivative.
    let declared = match v.kind.declared_type() {
        None => None,
        Some(t) => {
            let Some(declared) = md.simple_type(t) else {
                return fail(
                    Rule::DeclaredType,
                    format!("variable \"{name}\": declaredType \"{t}\" is not defined in <TypeDefinitions>"),
                );
            };
            if declared.kind.type_name() != v.kind.type_name() {
                return fail(
                    Rule::DeclaredType,
                    format!(
                        "variable \"{name}\" is {} but its declaredType \"{t}\" is {}",
                        v.kind.type_name(),
                        declared.kind.type_name()
                    ),
                );
            }
            Some(&declared.kind)
        }
    };
    let what = format!("variable \"{name}\"");
    match &v.kind {
        VariableKind::Real(r) => {
            let inherited = match declared {
                Some(SimpleTypeKind::Real(t)) => Some(t),
                _ => None,
            };
            let unit = r.unit.as_deref().or(inherited.and_then(|t| t.unit.as_deref()));
            let display = r
                .display_unit
                .as_deref()
                .or(inherited.and_then(|t| t.display_unit.as_deref()));
            check_unit_use(md, &what, unit, display, v.line)?;
            let min = r.min.or(inherited.and_then(|t| t.min));
            let max = r.max.or(inherited.and_then(|t| t.max));
            check_bounds(md, v, min, max, r.start)?;
            if let Some(d) = r.derivative {
                let target = usize::try_from(d).ok().and_then(|d| md.by_index(d));
                match target {
                    Some(t) if matches!(t.kind, VariableKind::Real(_)) => {}
                    Some(t) => {
                        return fail(
                            Rule::Derivative,
                            format!(
                                "{what}: derivative=\"{d}\" points at \"{}\", which is not Real",
                                t.name
                            ),
                        );
                    }
                    None => {
                        return fail(
                            Rule::Derivative,
                            format!(
                                "{what}: derivative=\"{d}\" is not a variable index (1..={})",
                                md.model_variables.len()
                            ),
                        );
                    }
                }
            }
        }
        VariableKind::Integer(i) => {
            let inherited = match declared {
                Some(SimpleTypeKind::Integer(t)) => Some(t),
                _ => None,
            };
            let min = i.min.or(inherited.and_then(|t| t.min));
            let max = i.max.or(inherited.and_then(|t| t.max));
            check_bounds(
                md,
                v,
                min.map(f64::from),
                max.map(f64::from),
                i.start.map(f64::from),
            )?;
        }
        VariableKind::Enumeration(e) => {
            check_bounds(
                md,
                v,
                e.min.map(f64::from),
                e.max.map(f64::from),
                e.start.map(f64::from),
            )?;
        }
        VariableKind::Boolean(_) | VariableKind::String(_) => {}
    }
    Ok(())
}

fn check_bounds(
    md: &ModelDescription,
    v: &ScalarVariable,
    min: Option<f64>,
    max: Option<f64>,
    start: Option<f64>,
) -> Result<(), DescriptionError> {
    let fail = |message: String| {
        Err(DescriptionError::Invalid {
            file: md.origin.clone(),
            line: v.line,
            rule: Rule::Bounds,
            message,
        })
    };
    if let (Some(min), Some(max)) = (min, max) {
        if min > max {
            return fail(format!("variable \"{}\": min {min} > max {max}", v.name));
        }
    }
    if let Some(start) = start {
        if min.is_some_and(|min| start < min) || max.is_some_and(|max| start > max) {
            return fail(format!(
                "variable \"{}\": start {start} is outside [{}, {}]",
                v.name,
                min.map_or("-inf".to_string(), |m| m.to_string()),
                max.map_or("inf".to_string(), |m| m.to_string())
            ));
        }
    }
    Ok(())
}

/// Variables of one base type sharing a value reference are aliases (FMI 2.0 allows this): they are
/// one value, so they cannot start from different values.
fn check_aliases(md: &ModelDescription) -> Result<(), DescriptionError> {
    let mut first_start: HashMap<(super::description::BaseType, u32), (&ScalarVariable, String)> =
        HashMap::new();
    for v in &md.model_variables {
        let Some(start) = v.kind.start_text() else {
            continue;
        };
        let key = (v.base_type(), v.value_reference);
        match first_start.get(&key) {
            Some((other, other_start)) if *other_start != start => {
                return Err(DescriptionError::Invalid {
                    file: md.origin.clone(),
                    line: v.line,
                    rule: Rule::ValueReference,
                    message: format!(
                        "variable \"{}\" (start {start}) shares {} valueReference {} with \"{}\" (start \
                         {other_start}): aliases are one value and cannot have different start values",
                        v.name, key.0, v.value_reference, other.name
                    ),
                });
            }
            Some(_) => {}
            None => {
                first_start.insert(key, (v, start));
            }
        }
    }
    Ok(())
}

fn check_model_structure(md: &ModelDescription) -> Result<(), DescriptionError> {
    let n = md.model_variables.len();
    let lists: [(&str, &[Unknown]); 3] = [
        ("Outputs", &md.model_structure.outputs),
        ("Derivatives", &md.model_structure.derivatives),
        ("InitialUnknowns", &md.model_structure.initial_unknowns),
    ];
    for (list, unknowns) in lists {
        let mut seen = HashSet::new();
        for u in unknowns {
            let fail = |message: String| {
                Err(DescriptionError::Invalid {
                    file: md.origin.clone(),
                    line: u.line,
                    rule: Rule::ModelStructure,
                    message: format!("<{list}> Unknown index=\"{}\": {message}", u.index),
                })
            };
            let Some(v) = md.by_index(u.index) else {
                return fail(format!("not a variable index (1..={n})"));
            };
            if !seen.insert(u.index) {
                return fail("listed twice".to_string());
            }
            if let Some(&d) = u.dependencies.iter().flatten().find(|&&d| d > n) {
                return fail(format!("dependency {d} is not a variable index (1..={n})"));
            }
            match list {
                "Outputs" if v.causality != Causality::Output => {
                    return fail(format!(
                        "points at \"{}\", whose causality is \"{}\", not \"output\"",
                        v.name,
                        v.causality.as_str()
                    ));
                }
                "Derivatives" => {
                    let is_derivative = matches!(&v.kind, VariableKind::Real(r) if r.derivative.is_some());
                    if !is_derivative {
                        return fail(format!(
                            "points at \"{}\", which is not a Real with a derivative attribute",
                            v.name
                        ));
                    }
                }
                _ => {}
            }
        }
    }
    let listed: HashSet<usize> = md.model_structure.outputs.iter().map(|u| u.index).collect();
    for (i, v) in md.model_variables.iter().enumerate() {
        if v.causality == Causality::Output && !listed.contains(&(i + 1)) {
            return Err(DescriptionError::Invalid {
                file: md.origin.clone(),
                line: v.line,
                rule: Rule::ModelStructure,
                message: format!(
                    "output \"{}\" (index {}) is missing from <ModelStructure><Outputs>, which must list every output",
                    v.name,
                    i + 1
                ),
            });
        }
    }
    Ok(())
}
