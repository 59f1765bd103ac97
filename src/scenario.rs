//! Scenarios: a system with the settings it is meant to run with, written as data (`scenarios/*.toml`).
//!
//! A scenario file is a compact notation of an SSP system: components (each an instance of a unit,
//! named by its model identifier or by a `source` path), parameter values, connections, the default
//! experiment and the run settings ([`RunDefaults`]). Repetition is written once with a `for` range:
//! `for = { k = [1, 64] }` repeats a component or a list of connections with `{k}` replaced by 1 … 64.
//! A scenario may start from another (`base`) and change parameters (`set`). [`Scenario::system`]
//! expands it into a [`System`]; `railcosim export` writes that as a portable `.ssp`.
//!
//! The master stays generic: what is specific to a study lives in these files and in `report/`.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use crate::fmi2::Value;
use crate::system::{Endpoint, Experiment, RunDefaults, System};

/// The scenarios built into the binary: (name, file text).
pub const BUILT_IN: &[(&str, &str)] = &[
    ("seed001", include_str!("../scenarios/seed001.toml")),
    (
        "seed001-nobarrier",
        include_str!("../scenarios/seed001-nobarrier.toml"),
    ),
    ("seed000", include_str!("../scenarios/seed000.toml")),
    ("sprung-mass", include_str!("../scenarios/sprung-mass.toml")),
];

/// A scenario as read from its file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scenario {
    /// Its name (the system's name, the results folder's name).
    pub name: String,
    /// One paragraph: what it studies.
    #[serde(default)]
    pub description: String,
    /// The scenario this one starts from (a built-in name).
    #[serde(default)]
    pub base: Option<String>,
    /// Parameter changes on top of the base: `"component.variable" = value`.
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
    /// The default experiment.
    #[serde(default)]
    pub experiment: Option<ExperimentSpec>,
    /// The run settings.
    #[serde(default)]
    pub run: Option<RunSpec>,
    /// The components.
    #[serde(default)]
    pub component: Vec<ComponentSpec>,
    /// The connections.
    #[serde(default)]
    pub connections: Vec<ConnectionSpec>,
}

/// `[experiment]`: times in s.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExperimentSpec {
    /// Start time, s.
    pub start: f64,
    /// Stop time, s.
    pub stop: f64,
    /// Communication step, s.
    pub step: f64,
}

/// `[run]`: how the system is run and post-processed.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSpec {
    /// `jacobi`, `gauss-seidel` or `iterative`.
    pub algorithm: Option<String>,
    /// Relative tolerance of the iterated values.
    pub rtol: Option<f64>,
    /// Absolute tolerance of the iterated values.
    pub atol: Option<f64>,
    /// What `rtol` is relative to: `value` (|x|) or `peak` (the largest |x| so far).
    pub tolerance_scale: Option<String>,
    /// Most iterations per step.
    pub max_iterations: Option<u32>,
    /// First guess of each step's iteration: `constant`, `linear` or `quadratic`.
    pub predictor: Option<String>,
    /// IQN-ILS updates reusing the secant columns of this many past steps (iterative).
    pub quasi_newton: Option<u32>,
    /// Mixing of the residual the quasi-Newton columns do not explain: `plain` or `adaptive`.
    pub mixing: Option<String>,
    /// Stepping order (component names).
    #[serde(default)]
    pub order: Vec<String>,
    /// The strongly coupled group (iterative).
    #[serde(default)]
    pub iterate: Vec<String>,
    /// Variables to record (patterns).
    #[serde(default)]
    pub record: Vec<String>,
    /// The report written after the run.
    pub report: Option<String>,
}

/// A `for` range: one variable name and its first and last value.
type Range = BTreeMap<String, [i32; 2]>;

/// `[[component]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ComponentSpec {
    /// Instance name (may hold `{var}`).
    pub name: String,
    /// The unit by model identifier: a packaged unit of the workspace.
    pub unit: Option<String>,
    /// The unit by path (relative to the scenario file's folder).
    pub source: Option<String>,
    /// Repeat for each value of one variable.
    #[serde(default, rename = "for")]
    pub range: Range,
    /// Parameter values (strings may hold `{var}`).
    #[serde(default)]
    pub parameters: BTreeMap<String, toml::Value>,
}

/// `[[connections]]`: links `"a.x -> b.u"`, repeated over a range.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConnectionSpec {
    /// Repeat for each value of one variable.
    #[serde(default, rename = "for")]
    pub range: Range,
    /// The links, `"component.output -> component.input"`.
    pub links: Vec<String>,
}

/// Why a scenario cannot be used.
#[derive(Debug, thiserror::Error)]
#[error("scenario {origin}: {message}")]
pub struct ScenarioError {
    /// The scenario's name or file.
    pub origin: String,
    /// What is wrong.
    pub message: String,
}

fn fail(origin: &str, message: impl Into<String>) -> ScenarioError {
    ScenarioError {
        origin: origin.to_string(),
        message: message.into(),
    }
}

/// The names of the built-in scenarios with their first description sentence.
pub fn list() -> Vec<(String, String)> {
    BUILT_IN
        .iter()
        .map(|(name, _)| {
            let text = built_in(name)
                .map(|s| s.description)
                .unwrap_or_else(|e| e.to_string());
            (name.to_string(), text)
        })
        .collect()
}

/// The built-in scenario `name`, with its base applied.
pub fn built_in(name: &str) -> Result<Scenario, ScenarioError> {
    let text = BUILT_IN
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .ok_or_else(|| {
            let names: Vec<&str> = BUILT_IN.iter().map(|(n, _)| *n).collect();
            fail(name, format!("no such scenario (built in: {})", names.join(", ")))
        })?;
    parse(text, name)
}

/// Reads a scenario file (its base, if any, is a built-in scenario).
pub fn read(path: &Path) -> Result<Scenario, ScenarioError> {
    let origin = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| fail(&origin, format!("cannot read: {e}")))?;
    parse(&text, &origin)
}

/// Parses scenario text and applies its base.
pub fn parse(text: &str, origin: &str) -> Result<Scenario, ScenarioError> {
    let scenario: Scenario = toml::from_str(text).map_err(|e| fail(origin, e.to_string()))?;
    let Some(base_name) = scenario.base.clone() else {
        return Ok(scenario);
    };
    if base_name == scenario.name {
        return Err(fail(origin, "a scenario cannot be its own base"));
    }
    let mut base = built_in(&base_name).map_err(|e| fail(origin, format!("base: {e}")))?;
    if !scenario.component.is_empty() || !scenario.connections.is_empty() {
        return Err(fail(
            origin,
            "a scenario with a base changes parameters (`set`), experiment and run settings; it adds no components or connections",
        ));
    }
    base.name = scenario.name;
    base.description = scenario.description;
    base.base = None;
    base.set.extend(scenario.set);
    if scenario.experiment.is_some() {
        base.experiment = scenario.experiment;
    }
    if let Some(run) = scenario.run {
        base.run = Some(merge_run(base.run.unwrap_or_default(), run));
    }
    Ok(base)
}

fn merge_run(base: RunSpec, over: RunSpec) -> RunSpec {
    let list = |b: Vec<String>, o: Vec<String>| if o.is_empty() { b } else { o };
    RunSpec {
        algorithm: over.algorithm.or(base.algorithm),
        rtol: over.rtol.or(base.rtol),
        atol: over.atol.or(base.atol),
        tolerance_scale: over.tolerance_scale.or(base.tolerance_scale),
        max_iterations: over.max_iterations.or(base.max_iterations),
        predictor: over.predictor.or(base.predictor),
        quasi_newton: over.quasi_newton.or(base.quasi_newton),
        mixing: over.mixing.or(base.mixing),
        order: list(base.order, over.order),
        iterate: list(base.iterate, over.iterate),
        record: list(base.record, over.record),
        report: over.report.or(base.report),
    }
}

/// The values a range stands for: `[("k", 1), ("k", 2), …]`, or one empty binding without a range.
fn bindings(origin: &str, range: &Range) -> Result<Vec<Option<(String, i32)>>, ScenarioError> {
    if range.len() > 1 {
        return Err(fail(origin, "a `for` range has one variable"));
    }
    let Some((var, [first, last])) = range.iter().next() else {
        return Ok(vec![None]);
    };
    if last < first || i64::from(*last) - i64::from(*first) > 100_000 {
        return Err(fail(
            origin,
            format!("for {var} = [{first}, {last}]: expected first ≤ last, at most 100 000 values"),
        ));
    }
    Ok((*first..=*last).map(|i| Some((var.clone(), i))).collect())
}

fn expand(text: &str, binding: &Option<(String, i32)>) -> String {
    match binding {
        Some((var, i)) => text.replace(&format!("{{{var}}}"), &i.to_string()),
        None => text.to_string(),
    }
}

/// A TOML value as a start value (strings with `{var}` expanded).
fn value(
    origin: &str,
    name: &str,
    v: &toml::Value,
    binding: &Option<(String, i32)>,
) -> Result<Value, ScenarioError> {
    match v {
        toml::Value::Float(x) => Ok(Value::Real(*x)),
        toml::Value::Integer(i) => i32::try_from(*i)
            .map(Value::Integer)
            .map_err(|_| fail(origin, format!("{name} = {i}: out of the Integer range"))),
        toml::Value::Boolean(b) => Ok(Value::Boolean(*b)),
        toml::Value::String(s) => Ok(Value::String(expand(s, binding))),
        other => Err(fail(
            origin,
            format!(
                "{name}: a {} is not a start value (number, boolean or string)",
                other.type_str()
            ),
        )),
    }
}

impl Scenario {
    /// The system: units named by `unit` are found by `unit_path` (a model identifier → a `.fmu`),
    /// `source` paths are relative to `folder`.
    pub fn system(
        &self,
        unit_path: &dyn Fn(&str) -> PathBuf,
        folder: &Path,
    ) -> Result<System, ScenarioError> {
        let origin = self.name.as_str();
        let mut builder = System::builder(&self.name);
        for spec in &self.component {
            for b in bindings(origin, &spec.range)? {
                let name = expand(&spec.name, &b);
                let source = match (&spec.unit, &spec.source) {
                    (Some(unit), None) => unit_path(&expand(unit, &b)),
                    (None, Some(source)) => folder.join(expand(source, &b)),
                    _ => {
                        return Err(fail(
                            origin,
                            format!("component \"{name}\": give exactly one of `unit` and `source`"),
                        ))
                    }
                };
                builder = builder.component(&name, source);
                for (parameter, v) in &spec.parameters {
                    let full = format!("{name}.{parameter}");
                    builder = builder.parameter(&full, value(origin, &full, v, &b)?);
                }
            }
        }
        for spec in &self.connections {
            for b in bindings(origin, &spec.range)? {
                for link in &spec.links {
                    let text = expand(link, &b);
                    let (from, to) = text.split_once("->").ok_or_else(|| {
                        fail(origin, format!("link \"{text}\": expected \"a.out -> b.in\""))
                    })?;
                    builder = builder.connect(from.trim(), to.trim());
                }
            }
        }
        if let Some(e) = self.experiment {
            builder = builder.experiment(e.start, e.stop, e.step);
        }
        let mut system = builder.build().map_err(|e| fail(origin, e.to_string()))?;
        system.origin = format!("scenario {origin}");
        for (target, v) in &self.set {
            set(&mut system, target, value(origin, target, v, &None)?).map_err(|m| fail(origin, m))?;
        }
        if let Some(run) = &self.run {
            system.run = RunDefaults {
                algorithm: run.algorithm.clone(),
                rtol: run.rtol,
                atol: run.atol,
                tolerance_scale: run.tolerance_scale.clone(),
                max_iterations: run.max_iterations,
                predictor: run.predictor.clone(),
                quasi_newton: run.quasi_newton,
                mixing: run.mixing.clone(),
                order: run.order.clone(),
                iterate: run.iterate.clone(),
                record: run.record.clone(),
                report: run.report.clone(),
            };
        }
        Ok(system)
    }

    /// The default experiment, if the scenario gives one.
    pub fn experiment(&self) -> Experiment {
        self.experiment.map_or_else(Experiment::default, |e| Experiment {
            start: Some(e.start),
            stop: Some(e.stop),
            step: Some(e.step),
        })
    }
}

/// Sets the start value of `component.variable` (replacing an earlier one); the component must exist
/// (the variable is checked against the unit when the system is resolved).
pub fn set(system: &mut System, target: &str, value: Value) -> Result<(), String> {
    let end =
        Endpoint::parse(target.trim()).ok_or_else(|| format!("{target}: expected component.variable"))?;
    let names: Vec<String> = system.components.iter().map(|c| c.name.clone()).collect();
    let more = if names.len() > 8 { ", …" } else { "" };
    let hint = names.iter().take(8).cloned().collect::<Vec<_>>().join(", ");
    let component = system
        .components
        .iter_mut()
        .find(|c| c.name == end.component)
        .ok_or_else(|| {
            format!(
                "{target}: no component \"{}\" (components: {hint}{more})",
                end.component
            )
        })?;
    component.parameters.retain(|(n, _)| n != &end.variable);
    component.parameters.push((end.variable, value));
    Ok(())
}

/// The packaged unit `<id>.fmu` in `dir`.
pub fn packaged(dir: &Path) -> impl Fn(&str) -> PathBuf + '_ {
    move |id: &str| dir.join(format!("{id}.fmu"))
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::panic)]
mod tests {
    use super::*;

    fn unit(id: &str) -> PathBuf {
        PathBuf::from(format!("/units/{id}.fmu"))
    }

    #[test]
    fn ranges_expand_components_connections_and_strings() {
        let text = r#"
            name = "t"
            [[component]]
            name = "a"
            unit = "vehicle"
            parameters = { n = 3, speed = 55.5, on = true }
            [[component]]
            name = "w{j}"
            unit = "windshield"
            for = { j = [1, 3] }
            parameters = { position = "{j}" }
            [[connections]]
            for = { j = [1, 3] }
            links = ["a.g[{j}].dy -> w{j}.base.dy", "w{j}.Fy -> a.g[{j}].Fy"]
        "#;
        let s = parse(text, "t").unwrap();
        let system = s.system(&unit, Path::new("/")).unwrap();
        let names: Vec<&str> = system.components.iter().map(|c| c.name.as_str()).collect();
        assert_eq!(names, ["a", "w1", "w2", "w3"]);
        assert_eq!(
            system.components[3].source,
            PathBuf::from("/units/windshield.fmu")
        );
        assert_eq!(
            system.components[2].parameters,
            [("position".to_string(), Value::String("2".into()))]
        );
        assert_eq!(system.connections.len(), 6);
        assert_eq!(system.connections[4].from.to_string(), "a.g[3].dy");
        assert_eq!(system.connections[5].to.to_string(), "a.g[3].Fy");
        let a = &system.components[0].parameters;
        assert!(a.contains(&("n".to_string(), Value::Integer(3))));
        assert!(a.contains(&("on".to_string(), Value::Boolean(true))));
    }

    #[test]
    fn built_in_scenarios_parse_and_expand() {
        for (name, _) in BUILT_IN {
            let s = built_in(name).unwrap_or_else(|e| panic!("{e}"));
            let system = s.system(&unit, Path::new("/")).unwrap_or_else(|e| panic!("{e}"));
            assert_eq!(system.name, *name);
            assert!(!s.description.is_empty(), "{name} has no description");
        }
        let with = built_in("seed001")
            .unwrap()
            .system(&unit, Path::new("/"))
            .unwrap();
        let without = built_in("seed001-nobarrier")
            .unwrap()
            .system(&unit, Path::new("/"))
            .unwrap();
        // 64 wheelsets × 12 signals, 15 gangways × 7.
        assert_eq!(with.connections.len(), 768 + 105);
        assert_eq!(with.connections, without.connections);
        for c in ["train", "bridge"] {
            let barrier = |s: &System| {
                s.component(c)
                    .unwrap()
                    .parameters
                    .iter()
                    .find(|(n, _)| n == "wind_barrier")
                    .map(|(_, v)| v.clone())
            };
            assert_eq!(barrier(&with), Some(Value::Boolean(true)), "{c}");
            assert_eq!(barrier(&without), Some(Value::Boolean(false)), "{c}");
        }
    }

    #[test]
    fn errors_name_what_is_wrong() {
        let e = |text: &str| {
            parse(text, "x")
                .and_then(|s| s.system(&unit, Path::new("/")))
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default()
        };
        assert!(e("name = \"x\"\nbogus = 1").contains("bogus"));
        assert!(e("name = \"x\"\n[[component]]\nname = \"a\"").contains("exactly one of"));
        assert!(e("name = \"x\"\nbase = \"nope\"").contains("no such scenario"));
        assert!(
            e("name = \"x\"\n[[connections]]\nlinks = [\"a.x b.y\"]").contains("expected \"a.out -> b.in\"")
        );
        assert!(e("name = \"x\"\nbase = \"seed000\"\nset = { \"nobody.x\" = 1 }")
            .contains("no component \"nobody\""));
        assert!(
            e("name = \"x\"\n[[component]]\nname = \"a{k}\"\nunit = \"u\"\nfor = { k = [3, 1] }")
                .contains("first ≤ last")
        );
    }
}
