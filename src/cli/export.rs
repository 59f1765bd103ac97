//! `railcosim scenarios`, `railcosim export`, and the reports written after a scenario's run.

use std::path::{Path, PathBuf};

use railcosim::report::table::ResultTable;
use railcosim::report::train_bridge::TrainBridgeSummary;

use super::run::Outcome;
use crate::error_chain;

/// `railcosim scenarios`: the built-in scenarios, one per line.
pub fn scenarios() -> Result<(), String> {
    let list = railcosim::scenario::list();
    let width = list.iter().map(|(n, _)| n.chars().count()).max().unwrap_or(0);
    for (name, description) in list {
        println!("{name:<width$}  {description}");
    }
    Ok(())
}

/// `railcosim export <scenario> <dir>`: `<dir>/<name>.ssp` (or, with `folder`, `<dir>/<name>/` with
/// `SystemStructure.ssd` and `resources/*.fmu`) holding the units, with relative sources and the run
/// settings as an annotation, so `railcosim run` and FMPy's `simulate_ssp` run it anywhere.
pub fn export(
    target: &str,
    dir: &Path,
    folder: bool,
    fmu_dir: Option<&Path>,
    sets: &[String],
) -> Result<PathBuf, String> {
    railcosim::logging::init(log::LevelFilter::Warn);
    let (mut system, _, _) = super::run::load(target, fmu_dir)?;
    for assignment in sets {
        let (t, v) = assignment
            .split_once('=')
            .ok_or_else(|| format!("--set {assignment}: expected component.variable=value"))?;
        railcosim::scenario::set(
            &mut system,
            t,
            railcosim::fmi2::Value::String(v.trim().to_string()),
        )
        .map_err(|m| format!("--set {m}"))?;
    }
    // Resolving checks every name and gives the connectors their types.
    let resolved = system.resolve_isolated().map_err(|e| error_chain(&e))?;
    let units: Vec<railcosim::fmi2::Fmu> = resolved.components.iter().map(|c| c.fmu.clone()).collect();
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: cannot create: {e}", dir.display()))?;
    if folder {
        let root = dir.join(&system.name);
        railcosim::ssp::write_ssp_folder(&system, &root, Some(&units)).map_err(|e| error_chain(&e))?;
        Ok(root)
    } else {
        let path = dir.join(format!("{}.ssp", system.name));
        railcosim::ssp::write_ssp(&system, &path, Some(&units)).map_err(|e| error_chain(&e))?;
        Ok(path)
    }
}

/// The run's recorded rows: those it kept in memory, else its CSV read back.
fn table_of(outcome: &Outcome) -> Result<std::borrow::Cow<'_, ResultTable>, String> {
    match &outcome.table {
        Some(table) => Ok(std::borrow::Cow::Borrowed(table)),
        None => ResultTable::read(&outcome.csv)
            .map(std::borrow::Cow::Owned)
            .map_err(|e| e.to_string()),
    }
}

/// Writes the report the run asks for into its folder and says where it is; a train–bridge
/// report's summary is returned (the main job compares two).
pub fn write_report(outcome: &Outcome, quiet: bool) -> Result<Option<TrainBridgeSummary>, String> {
    let (Some(kind), Some(dir)) = (outcome.report.as_deref(), outcome.dir.as_deref()) else {
        return Ok(None);
    };
    let table = table_of(outcome)?;
    let mut summary = None;
    match kind {
        "train-bridge" => {
            summary = Some(railcosim::report::train_bridge::report(
                dir,
                &table,
                &outcome.info,
            )?);
        }
        "windshield" => {
            let components: Vec<String> = table
                .series
                .iter()
                .filter_map(|s| s.name.strip_suffix(".mp[1].w"))
                .map(String::from)
                .collect();
            let names: Vec<&str> = components.iter().map(String::as_str).collect();
            railcosim::report::windshield::windshield_report(dir, &table, &names, &outcome.info)?;
        }
        "sprung-mass" => {
            railcosim::report::benchmark::sprung_mass(dir, &table, &outcome.info)?;
        }
        other => {
            return Err(format!(
                "{}: report \"{other}\": expected train-bridge, windshield or sprung-mass",
                outcome.name
            ))
        }
    }
    if !quiet {
        eprintln!(
            "{}: report in {}",
            outcome.name,
            dir.join("report.html").display()
        );
    }
    Ok(summary)
}

/// After the main job: the with/without-barrier comparison in the barrier case's folder.
pub fn compare_main_job(outcomes: &[Outcome]) -> Result<(), String> {
    let [barrier, open] = outcomes else {
        return Err("the main job runs two scenarios".into());
    };
    let (Some(dir), Some(with), Some(without)) = (barrier.dir.as_deref(), &barrier.summary, &open.summary)
    else {
        return Err("the main job's scenarios write train–bridge reports".into());
    };
    let plots = railcosim::report::train_bridge::compare(
        dir,
        with,
        &*table_of(barrier)?,
        without,
        &*table_of(open)?,
    )?;
    for name in ["summary.md", "comparison.md"] {
        let md = dir.join(name);
        let text = std::fs::read_to_string(&md).map_err(|e| format!("{}: {e}", md.display()))?;
        println!("{text}");
    }
    for p in plots {
        println!("plot: {}", p.display());
    }
    println!("report: {}", dir.join("report.html").display());
    Ok(())
}
