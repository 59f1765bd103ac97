//! `railcosim run`: a scenario, a system or a single unit; with no argument the main job.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use railcosim::algorithm::{
    run_cancellable as run_system, Algorithm, GaussSeidel, Iterative, IterativeOptions, Jacobi,
    NonConvergence, RunSettings, ToleranceScale,
};
use railcosim::fmi2::{DefaultExperiment, Fmu, Value};
use railcosim::record::Recorder;
use railcosim::system::System;

use super::{AlgorithmName, MixingName, PredictorName, RunArgs};
use crate::error_chain;

/// The scenarios the main job runs, in order (the first is the one with the barrier).
pub const MAIN_JOB: [&str; 2] = ["seed001", "seed001-nobarrier"];

/// What was run, and where its results are.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The system's name.
    pub name: String,
    /// The results CSV.
    pub csv: PathBuf,
    /// The folder of the report, for scenarios and systems that ask for one.
    pub dir: Option<PathBuf>,
    /// The report kind.
    pub report: Option<String>,
    /// What the run took.
    pub info: railcosim::report::train_bridge::RunInfo,
    /// The train–bridge report's summary, where the run wrote one.
    pub summary: Option<railcosim::report::train_bridge::TrainBridgeSummary>,
    /// The rows written to `csv`, kept in memory for the report (None: read the file).
    pub table: Option<railcosim::report::table::ResultTable>,
}

/// `railcosim run`.
pub fn run(args: &RunArgs) -> Result<(), String> {
    let level = match args.verbose {
        0 if args.fmu_logging => log::LevelFilter::Debug,
        0 => log::LevelFilter::Warn,
        1 => log::LevelFilter::Info,
        _ => log::LevelFilter::Debug,
    };
    railcosim::logging::init(level);
    let Some(target) = &args.system else {
        if args.output.is_some() || args.out_dir.is_some() {
            return Err("the main job writes results/<scenario>/ for each of its scenarios; give a scenario to use --output or --out-dir".into());
        }
        let mut outcomes = Vec::new();
        for name in MAIN_JOB {
            outcomes.push(run_one(name, args)?);
        }
        return super::export::compare_main_job(&outcomes);
    };
    run_one(target, args).map(|_| ())
}

/// A system to run: from a scenario, a system file or a unit.
struct Loaded {
    system: System,
    unit_experiment: Option<DefaultExperiment>,
    scenario: bool,
}

/// Whether `target` names a scenario (built in, unless a file of that name exists; or a `.toml` file).
fn scenario_of(target: &str) -> Option<Result<railcosim::scenario::Scenario, String>> {
    let path = Path::new(target);
    if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("toml")) {
        return Some(railcosim::scenario::read(path).map_err(|e| e.to_string()));
    }
    if !path.exists() && railcosim::scenario::BUILT_IN.iter().any(|(n, _)| *n == target) {
        return Some(railcosim::scenario::built_in(target).map_err(|e| e.to_string()));
    }
    None
}

/// The folder of packaged units for a scenario: `--fmu-dir`, or the workspace's units packaged now.
pub fn unit_folder(
    scenario: &railcosim::scenario::Scenario,
    fmu_dir: Option<&Path>,
) -> Result<PathBuf, String> {
    if let Some(dir) = fmu_dir {
        return Ok(dir.to_path_buf());
    }
    let mut units: Vec<String> = scenario.component.iter().filter_map(|c| c.unit.clone()).collect();
    units.sort();
    units.dedup();
    let mut options = railcosim::package::PackageOptions::default();
    if !options.root.join("modelDescription").is_dir() {
        return Err(format!(
            "the workspace railcosim was built in ({}) is not here to package the units from; give --fmu-dir with {}",
            options.root.display(),
            units.iter().map(|u| format!("{u}.fmu")).collect::<Vec<_>>().join(", ")
        ));
    }
    options.units = units;
    let written = railcosim::package::package_units(&options).map_err(|e| error_chain(&e))?;
    Ok(written
        .first()
        .and_then(|p| p.parent())
        .map_or(options.out.clone(), Path::to_path_buf))
}

/// The system `target` names, with its experiment.
pub fn load(
    target: &str,
    fmu_dir: Option<&Path>,
) -> Result<(System, bool, Option<DefaultExperiment>), String> {
    let loaded = load_target(target, fmu_dir)?;
    Ok((loaded.system, loaded.scenario, loaded.unit_experiment))
}

fn load_target(target: &str, fmu_dir: Option<&Path>) -> Result<Loaded, String> {
    if let Some(scenario) = scenario_of(target) {
        let scenario = scenario?;
        let folder = Path::new(target)
            .parent()
            .filter(|_| target.ends_with(".toml"))
            .map(Path::to_path_buf)
            .unwrap_or_default();
        let units = unit_folder(&scenario, fmu_dir)?;
        let system = scenario
            .system(&railcosim::scenario::packaged(&units), &folder)
            .map_err(|e| e.to_string())?;
        return Ok(Loaded {
            system,
            unit_experiment: None,
            scenario: true,
        });
    }
    let path = Path::new(target);
    let is_unit = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("fmu"))
        || (path.is_dir() && path.join("modelDescription.xml").is_file());
    if is_unit {
        // Only the description is needed here; the run opens (and, unless isolated, loads) the unit.
        let fmu = Fmu::open_unloaded(path).map_err(|e| error_chain(&e))?;
        let md = fmu.description();
        let name = md.co_simulation.model_identifier.clone();
        let system = System::builder(&name)
            .component(&name, path)
            .build()
            .map_err(|e| error_chain(&e))?;
        return Ok(Loaded {
            system,
            unit_experiment: md.default_experiment.clone(),
            scenario: false,
        });
    }
    if !path.exists() {
        let names: Vec<&str> = railcosim::scenario::BUILT_IN.iter().map(|(n, _)| *n).collect();
        return Err(format!(
            "{target}: no such file or folder, and no built-in scenario of that name (built in: {})",
            names.join(", ")
        ));
    }
    Ok(Loaded {
        system: railcosim::ssp::read(path).map_err(|e| error_chain(&e))?,
        unit_experiment: None,
        scenario: false,
    })
}

/// Applies `--set component.variable=value`.
fn apply_sets(system: &mut System, sets: &[String]) -> Result<(), String> {
    for assignment in sets {
        let (target, value) = assignment
            .split_once('=')
            .ok_or_else(|| format!("--set {assignment}: expected component.variable=value"))?;
        railcosim::scenario::set(system, target, Value::String(value.trim().to_string()))
            .map_err(|m| format!("--set {m}"))?;
    }
    Ok(())
}

fn algorithm_of(args: &RunArgs, system: &System) -> Result<Box<dyn Algorithm>, String> {
    let defaults = &system.run;
    let kind = choice(args.algorithm, defaults.algorithm.as_deref(), "algorithm", system)?
        .unwrap_or(AlgorithmName::Jacobi);
    let names: Vec<String> = system.components.iter().map(|c| c.name.clone()).collect();
    let pick = |cli: &[String], sys: &[String]| -> Vec<String> {
        if cli.is_empty() {
            sys.to_vec()
        } else {
            cli.to_vec()
        }
    };
    let indices = |list: &[String], what: &str| -> Result<Vec<usize>, String> {
        let order: Vec<&str> = list.iter().map(String::as_str).collect();
        GaussSeidel::by_names(&names, &order)
            .map(|g| g.order)
            .map_err(|e| format!("{what}: {e}"))
    };
    let order = indices(&pick(&args.order, &defaults.order), "order")?;
    let iterate = pick(&args.iterate, &defaults.iterate);
    let group = if iterate.is_empty() {
        Vec::new()
    } else {
        let mut all = indices(&iterate, "iterate")?;
        all.truncate(iterate.len());
        all
    };
    Ok(match kind {
        AlgorithmName::Jacobi => Box::new(Jacobi::with_threads(args.threads)),
        AlgorithmName::GaussSeidel => Box::new(GaussSeidel { order }),
        AlgorithmName::Iterative => Box::new(iterative(args, system, order, group)?),
    })
}

/// A named setting: the command line's value, else the system's name for it read as the command
/// line reads it (an unknown name is refused with the choices), else None.
fn choice<T: clap::ValueEnum>(
    flag: Option<T>,
    file: Option<&str>,
    key: &str,
    system: &System,
) -> Result<Option<T>, String> {
    match (flag, file) {
        (Some(v), _) => Ok(Some(v)),
        (None, None) => Ok(None),
        (None, Some(name)) => T::from_str(name, false).map(Some).map_err(|_| {
            let names: Vec<String> = T::value_variants()
                .iter()
                .filter_map(|v| v.to_possible_value().map(|p| p.get_name().to_string()))
                .collect();
            let expected = match names.split_last() {
                Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
                _ => names.join(", "),
            };
            format!("{}: {key} \"{name}\": expected {expected}", system.origin)
        }),
    }
}

/// The iterative algorithm from the command line and the system's run settings.
fn iterative(
    args: &RunArgs,
    system: &System,
    order: Vec<usize>,
    group: Vec<usize>,
) -> Result<Iterative, String> {
    let defaults = &system.run;
    let predictor = choice(args.predictor, defaults.predictor.as_deref(), "predictor", system)?
        .unwrap_or(PredictorName::Constant);
    let scale = choice(
        args.tolerance_scale,
        defaults.tolerance_scale.as_deref(),
        "tolerance_scale",
        system,
    )?
    .unwrap_or(ToleranceScale::Value);
    let quasi_newton = match (args.no_quasi_newton, args.quasi_newton) {
        (true, _) => None,
        (false, Some(reuse)) => Some(reuse),
        (false, None) => defaults.quasi_newton.map(|n| n as usize),
    };
    let mixing =
        choice(args.mixing, defaults.mixing.as_deref(), "mixing", system)?.unwrap_or(MixingName::Plain);
    if mixing == MixingName::Adaptive && quasi_newton.is_none() {
        let what = "mixing \"adaptive\" applies to quasi-Newton updates only";
        if args.mixing.is_some() {
            return Err(format!("{what}: add --quasi-newton STEPS"));
        }
        log::warn!("{}: {what}; without them it has no effect", system.origin);
    }
    let it = Iterative::new(IterativeOptions {
        atol: args.atol.or(defaults.atol).unwrap_or(1e-10),
        rtol: args.tolerance.or(defaults.rtol).unwrap_or(1e-8),
        scale,
        max_iterations: args.max_iterations.or(defaults.max_iterations).unwrap_or(50),
        aitken: args.aitken,
        relaxation: args.relaxation,
        on_non_convergence: if args.warn_non_convergence {
            NonConvergence::Warn
        } else {
            NonConvergence::Error
        },
        divergence: args.divergence,
        on_divergence: args.on_fault.into(),
        gauss_seidel: !args.jacobi_sweeps,
        order,
        group,
    })
    .with_predictor(predictor.into())
    .with_threads(args.threads);
    Ok(match quasi_newton {
        Some(reuse) => it.with_quasi_newton(reuse, mixing == MixingName::Adaptive),
        None => it,
    })
}

/// Runs one target; writes its results (and report, where it has one).
pub fn run_one(target: &str, args: &RunArgs) -> Result<Outcome, String> {
    let Loaded {
        mut system,
        unit_experiment,
        scenario,
    } = load_target(target, args.fmu_dir.as_deref())?;
    apply_sets(&mut system, &args.set)?;
    let resolved = if args.isolate {
        system.resolve_isolated()
    } else {
        system.resolve()
    }
    .map_err(|e| error_chain(&e))?;
    if let Some(seconds) = args.unit_timeout {
        let timeout = Duration::try_from_secs_f64(seconds)
            .ok()
            .filter(|t| !t.is_zero())
            .ok_or_else(|| format!("--unit-timeout {seconds}: expected a positive number of seconds"))?;
        railcosim::fmi2::isolate::set_call_timeout(Some(timeout));
    }
    let ue = unit_experiment.as_ref();
    let start = args
        .start
        .or(system.experiment.start)
        .or(ue.and_then(|e| e.start_time))
        .unwrap_or(0.0);
    let stop = args
        .stop
        .or(system.experiment.stop)
        .or(ue.and_then(|e| e.stop_time))
        .unwrap_or(start + 1.0);
    let step = args
        .step
        .or(system.experiment.step)
        .or(ue.and_then(|e| e.step_size))
        .unwrap_or((stop - start) / 1000.0);
    let settings = RunSettings {
        start,
        stop,
        step,
        tolerance: None,
        logging: args.fmu_logging,
        isolate: args.isolate,
        on_fault: args.on_fault.into(),
    };
    let mut algorithm = algorithm_of(args, &system)?;
    let report = system.run.report.clone();
    let dir = (scenario || report.is_some()).then(|| {
        args.out_dir
            .clone()
            .unwrap_or_else(|| Path::new("results").join(&system.name))
    });
    if let Some(d) = &dir {
        std::fs::create_dir_all(d).map_err(|e| format!("{}: cannot create: {e}", d.display()))?;
    }
    if let (true, Some(d)) = (scenario, &dir) {
        // The system as run (with --set), portable: the units inside, relative sources.
        let units: Vec<Fmu> = resolved.components.iter().map(|c| c.fmu.clone()).collect();
        let ssp = d.join(format!("{}.ssp", system.name));
        railcosim::ssp::write_ssp(&system, &ssp, Some(&units)).map_err(|e| error_chain(&e))?;
    }
    let output = args.output.clone().unwrap_or_else(|| match &dir {
        Some(d) => d.join(format!("{}.csv", system.name)),
        None => PathBuf::from(format!("{}.csv", system.name)),
    });
    // A report needs the columns its system records: --record adds to them rather than replacing.
    let patterns = match (args.record.is_empty(), report.is_some()) {
        (true, _) => system.run.record.clone(),
        (false, false) => args.record.clone(),
        (false, true) if system.run.record.is_empty() => Vec::new(),
        (false, true) => {
            let mut all = system.run.record.clone();
            all.extend(
                args.record
                    .iter()
                    .filter(|p| !system.run.record.contains(p))
                    .cloned(),
            );
            all
        }
    };
    let file =
        std::fs::File::create(&output).map_err(|e| format!("{}: cannot create: {e}", output.display()))?;
    let mut recorder = Recorder::new(std::io::BufWriter::new(file), patterns, args.every)
        .with_iterations(args.record_iterations)
        .keep_table(report.is_some());
    let began = Instant::now();
    let bar = progress_bar(&system.name);
    let mut shown = false;
    let quiet = args.quiet;
    let mut progress = |n: u64, total: u64| {
        if n == 1 {
            bar.set_length(total);
        }
        if !shown && !quiet && began.elapsed() > Duration::from_millis(500) {
            bar.set_draw_target(ProgressDrawTarget::stderr());
            shown = true;
        }
        if shown && (n.is_multiple_of(50) || n == total) {
            bar.set_position(n);
            // Display only: the simulated time of step n.
            #[allow(clippy::cast_precision_loss)]
            let t = start + (stop - start) * n as f64 / total.max(1) as f64;
            bar.set_message(format!("t = {t:.2} of {stop} s"));
        }
    };
    // Ctrl-C stops the run at the next communication point: rows flushed, units freed, time said.
    static INTERRUPTED: AtomicBool = AtomicBool::new(false);
    static HANDLER: std::sync::Once = std::sync::Once::new();
    HANDLER.call_once(|| {
        if let Err(e) = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed)) {
            log::warn!("Ctrl-C will end the run without a clean stop: {e}");
        }
    });
    let result = run_system(
        &resolved,
        algorithm.as_mut(),
        &settings,
        &mut recorder,
        &mut progress,
        &INTERRUPTED,
    );
    bar.finish_and_clear();
    let wall_s = began.elapsed().as_secs_f64();
    let rows = recorder.rows();
    let table = recorder.take_table();
    let mut out = recorder.into_inner();
    let _ = out.flush();
    drop(out);
    let summary =
        result.map_err(|e| format!("{} ({rows} rows kept in {})", error_chain(&e), output.display()))?;
    let total: u64 = summary.iterations.iter().map(|&i| u64::from(i)).sum();
    // Display only.
    #[allow(clippy::cast_precision_loss)]
    let iterations_mean = total as f64 / summary.iterations.len().max(1) as f64;
    let iterated = algorithm.name() == "iterative" && !summary.iterations.is_empty();
    let iterations = if iterated {
        let max = summary.iterations.iter().max().copied().unwrap_or(0);
        format!(
            ", iterations per step: mean {iterations_mean:.2}, max {max}{}",
            if summary.not_converged > 0 {
                format!(", {} steps not converged", summary.not_converged)
            } else {
                String::new()
            }
        )
    } else {
        String::new()
    };
    if summary.faults > 0 {
        log::warn!(
            "{} numerical faults were gone past (--on-fault continue); the results hold them as recorded",
            summary.faults
        );
    }
    if !quiet {
        eprintln!(
            "{}: {} steps of {} s with {} to t = {} s in {:.2} s; {rows} rows in {}{iterations}",
            system.name,
            summary.steps,
            step,
            algorithm.name(),
            summary.end_time,
            wall_s,
            output.display()
        );
    }
    let formation = system
        .components
        .iter()
        .flat_map(|c| c.parameters.iter())
        .find(|(n, _)| n == "formation")
        .map(|(_, v)| match v {
            Value::String(s) => s.clone(),
            other => format!("{other:?}"),
        })
        .unwrap_or_default();
    let outcome = Outcome {
        name: system.name.clone(),
        csv: output,
        dir,
        report,
        info: railcosim::report::train_bridge::RunInfo {
            scenario: system.name.clone(),
            formation,
            wall_s,
            steps: summary.steps,
            iterations_mean,
            algorithm: algorithm.name().to_string(),
        },
        summary: None,
        table,
    };
    let summary = super::export::write_report(&outcome, quiet)?;
    Ok(Outcome { summary, ..outcome })
}

fn progress_bar(name: &str) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    bar.set_style(
        ProgressStyle::with_template(&format!(
            "{name} {{elapsed_precise}} [{{bar:40}}] {{msg}}, {{percent}} %, about {{eta}} left"
        ))
        .unwrap_or_else(|_| ProgressStyle::default_bar())
        .progress_chars("=> "),
    );
    bar
}
