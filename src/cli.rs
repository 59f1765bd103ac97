//! The `run` and `info` subcommands.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use clap::{Args, ValueEnum};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

use railcosim::algorithm::{
    run_cancellable as run_system, Algorithm, GaussSeidel, Iterative, IterativeOptions, Jacobi,
    NonConvergence, OnFault, RunSettings,
};
use railcosim::fmi2::Fmu;
use railcosim::record::Recorder;
use railcosim::system::System;

use crate::error_chain;

/// The coupling algorithm.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum AlgorithmName {
    /// All units step from the previous communication point's values.
    Jacobi,
    /// Units step one after another with the newest values.
    GaussSeidel,
    /// Strong coupling: step, exchange, roll back and repeat until the coupled values converge.
    Iterative,
}

/// What a numerical fault does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OnFaultName {
    /// Stop the run, saying when, where and why.
    Stop,
    /// Warn (once per variable) and go on.
    Continue,
}

impl From<OnFaultName> for OnFault {
    fn from(name: OnFaultName) -> OnFault {
        match name {
            OnFaultName::Stop => OnFault::Stop,
            OnFaultName::Continue => OnFault::Continue,
        }
    }
}

/// Options of `railcosim run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The system (.ssd, .ssp, folder with SystemStructure.ssd) or a single unit (.fmu, unit folder).
    pub system: PathBuf,
    /// Start time, s [default: the system's, else 0].
    #[arg(long)]
    pub start: Option<f64>,
    /// Stop time, s [default: the system's or the unit's default experiment, else 1].
    #[arg(long)]
    pub stop: Option<f64>,
    /// Communication step, s [default: the system's or the unit's default experiment, else (stop-start)/1000].
    #[arg(long)]
    pub step: Option<f64>,
    /// Coupling algorithm.
    #[arg(long, value_enum, default_value = "jacobi")]
    pub algorithm: AlgorithmName,
    /// Relative tolerance of the iterated values (iterative).
    #[arg(long, default_value_t = 1e-8)]
    pub tolerance: f64,
    /// Absolute tolerance of the iterated values (iterative).
    #[arg(long, default_value_t = 1e-10)]
    pub atol: f64,
    /// Most iterations per step (iterative).
    #[arg(long, default_value_t = 50)]
    pub max_iterations: u32,
    /// Aitken's dynamic relaxation (iterative).
    #[arg(long)]
    pub aitken: bool,
    /// Relaxation factor (iterative; Aitken's first factor with --aitken).
    #[arg(long, default_value_t = 1.0)]
    pub relaxation: f64,
    /// Iterate with all units stepping from the same guesses instead of one after another (iterative).
    #[arg(long)]
    pub jacobi_sweeps: bool,
    /// Accept a step that does not converge with a warning instead of stopping (iterative).
    #[arg(long)]
    pub warn_non_convergence: bool,
    /// The iteration diverges once the largest change of a coupled value exceeds this multiple of the step's smallest (iterative).
    #[arg(long, default_value_t = 1e6)]
    pub divergence: f64,
    /// Numerical faults (a non-finite value from a unit, a diverging iteration): stop the run, or
    /// report them and go on (a diverging step is then taken explicitly).
    #[arg(long, value_enum, default_value = "stop")]
    pub on_fault: OnFaultName,
    /// Stepping order for gauss-seidel and iterative, comma-separated component names.
    #[arg(long, value_delimiter = ',')]
    pub order: Vec<String>,
    /// Threads for jacobi (0: sequential).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Results file (CSV) [default: <system name>.csv in the current folder].
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    /// Variables to record, as patterns over component.variable (`*`, `?`); repeatable [default: every output].
    #[arg(long = "record", value_name = "PATTERN")]
    pub record: Vec<String>,
    /// Record every N-th communication point (and the last).
    #[arg(long, default_value_t = 1)]
    pub every: u64,
    /// Add an `iterations` column.
    #[arg(long)]
    pub record_iterations: bool,
    /// Set a start value before initialization: component.variable=value (repeatable).
    #[arg(long = "set", value_name = "COMPONENT.VARIABLE=VALUE")]
    pub set: Vec<String>,
    /// Run every unit in a child process of its own: a unit that crashes (segfault, abort, exit) stops
    /// the run with an error naming it, the call and the time, instead of taking the master down.
    #[arg(long)]
    pub isolate: bool,
    /// With --isolate: kill a unit that takes longer than this to answer one call, s [default: no limit].
    #[arg(long, value_name = "SECONDS", requires = "isolate")]
    pub unit_timeout: Option<f64>,
    /// Turn on the units' debug logging and show their messages.
    #[arg(long)]
    pub fmu_logging: bool,
    /// Show informative messages (-v) and debug messages (-vv).
    #[arg(long, short, action = clap::ArgAction::Count)]
    pub verbose: u8,
    /// No progress bar.
    #[arg(long, short)]
    pub quiet: bool,
}

fn load_system(path: &Path) -> Result<(System, Option<railcosim::fmi2::DefaultExperiment>), String> {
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
        return Ok((system, md.default_experiment.clone()));
    }
    if !path.exists() {
        return Err(format!("{}: no such file or folder", path.display()));
    }
    Ok((railcosim::ssp::read(path).map_err(|e| error_chain(&e))?, None))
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
    let (mut system, unit_experiment) = load_system(&args.system)?;
    for assignment in &args.set {
        let (target, value) = assignment
            .split_once('=')
            .ok_or_else(|| format!("--set {assignment}: expected component.variable=value"))?;
        let end = railcosim::system::Endpoint::parse(target.trim())
            .ok_or_else(|| format!("--set {assignment}: expected component.variable=value"))?;
        let component = system
            .components
            .iter_mut()
            .find(|c| c.name == end.component)
            .ok_or_else(|| format!("--set {assignment}: no component \"{}\"", end.component))?;
        component.parameters.retain(|(n, _)| n != &end.variable);
        component.parameters.push((
            end.variable,
            railcosim::fmi2::Value::String(value.trim().to_string()),
        ));
    }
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
    let start = args
        .start
        .or(system.experiment.start)
        .or(unit_experiment.as_ref().and_then(|e| e.start_time))
        .unwrap_or(0.0);
    let stop = args
        .stop
        .or(system.experiment.stop)
        .or(unit_experiment.as_ref().and_then(|e| e.stop_time))
        .unwrap_or(start + 1.0);
    let step = args
        .step
        .or(system.experiment.step)
        .or(unit_experiment.as_ref().and_then(|e| e.step_size))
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
    let names: Vec<String> = system.components.iter().map(|c| c.name.clone()).collect();
    let order: Vec<&str> = args.order.iter().map(String::as_str).collect();
    let indices = GaussSeidel::by_names(&names, &order)
        .map_err(|e| e.to_string())?
        .order;
    let mut algorithm: Box<dyn Algorithm> = match args.algorithm {
        AlgorithmName::Jacobi => Box::new(Jacobi::with_threads(args.threads)),
        AlgorithmName::GaussSeidel => Box::new(GaussSeidel { order: indices }),
        AlgorithmName::Iterative => Box::new(Iterative::new(IterativeOptions {
            atol: args.atol,
            rtol: args.tolerance,
            max_iterations: args.max_iterations,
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
            order: indices,
        })),
    };
    let output = args
        .output
        .clone()
        .unwrap_or_else(|| PathBuf::from(format!("{}.csv", system.name)));
    let file =
        std::fs::File::create(&output).map_err(|e| format!("{}: cannot create: {e}", output.display()))?;
    let mut recorder = Recorder::new(std::io::BufWriter::new(file), args.record.clone(), args.every)
        .with_iterations(args.record_iterations);
    let began = Instant::now();
    let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::hidden());
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} steps, eta {eta}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    let mut shown = false;
    let quiet = args.quiet;
    let mut progress = |n: u64, total: u64| {
        if n == 1 {
            bar.set_length(total);
        }
        if !shown && !quiet && began.elapsed() > Duration::from_secs(1) {
            bar.set_draw_target(ProgressDrawTarget::stderr());
            shown = true;
        }
        if shown && (n.is_multiple_of(64) || n == total) {
            bar.set_position(n);
        }
    };
    // Ctrl-C stops the run at the next communication point: rows flushed, units freed, time said.
    static INTERRUPTED: AtomicBool = AtomicBool::new(false);
    if let Err(e) = ctrlc::set_handler(|| INTERRUPTED.store(true, Ordering::Relaxed)) {
        log::warn!("Ctrl-C will end the run without a clean stop: {e}");
    }
    let result = run_system(
        &resolved,
        algorithm.as_mut(),
        &settings,
        &mut recorder,
        &mut progress,
        &INTERRUPTED,
    );
    bar.finish_and_clear();
    let rows = recorder.rows();
    let mut out = recorder.into_inner();
    let _ = out.flush();
    match result {
        Ok(summary) => {
            let iterations = if args.algorithm == AlgorithmName::Iterative && !summary.iterations.is_empty() {
                let total: u64 = summary.iterations.iter().map(|&i| u64::from(i)).sum();
                let max = summary.iterations.iter().max().copied().unwrap_or(0);
                // Display only.
                #[allow(clippy::cast_precision_loss)]
                let mean = total as f64 / summary.iterations.len() as f64;
                format!(
                    ", iterations per step: mean {mean:.2}, max {max}{}",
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
                    began.elapsed().as_secs_f64(),
                    output.display()
                );
            }
            Ok(())
        }
        Err(e) => Err(format!(
            "{} ({rows} rows kept in {})",
            error_chain(&e),
            output.display()
        )),
    }
}

/// `railcosim info`.
pub fn info(path: &Path) -> Result<(), String> {
    railcosim::logging::init(log::LevelFilter::Warn);
    let fmu = Fmu::open(path).map_err(|e| error_chain(&e))?;
    let md = fmu.description();
    let mut out = String::new();
    out.push_str(&format!("{} ({})\n", md.model_name, path.display()));
    if let Some(d) = &md.description {
        out.push_str(&format!("  {d}\n"));
    }
    let cs = &md.co_simulation;
    out.push_str(&format!(
        "  FMI {}, co-simulation, modelIdentifier {}, GUID {}\n  generated by {}; variable step: {}; FMU state: {}; \
         serialize: {}\n",
        md.fmi_version,
        cs.model_identifier,
        md.guid,
        md.generation_tool.as_deref().unwrap_or("?"),
        cs.can_handle_variable_communication_step_size,
        cs.can_get_and_set_fmu_state,
        cs.can_serialize_fmu_state
    ));
    if let Some(e) = &md.default_experiment {
        let show = |x: Option<f64>| x.map_or("-".to_string(), |v| v.to_string());
        out.push_str(&format!(
            "  default experiment: start {}, stop {}, step {}, tolerance {}\n",
            show(e.start_time),
            show(e.stop_time),
            show(e.step_size),
            show(e.tolerance)
        ));
    }
    let header = [
        "name",
        "causality",
        "variability",
        "type",
        "unit",
        "start",
        "description",
    ];
    let rows: Vec<[String; 7]> = md
        .model_variables
        .iter()
        .map(|v| {
            [
                v.name.clone(),
                v.causality.as_str().to_string(),
                v.variability.as_str().to_string(),
                v.kind.type_name().to_string(),
                md.effective_unit(v).unwrap_or("").to_string(),
                v.kind.start_text().unwrap_or_default(),
                v.description.clone().unwrap_or_default(),
            ]
        })
        .collect();
    let mut widths = header.map(|h| h.chars().count());
    for r in &rows {
        for (w, c) in widths.iter_mut().zip(r.iter()).take(6) {
            *w = (*w).max(c.chars().count());
        }
    }
    let line = |cells: &[String]| {
        let mut s = String::new();
        for (i, c) in cells.iter().enumerate() {
            if i < 6 {
                s.push_str(&format!("{c:<w$}  ", w = widths[i]));
            } else {
                s.push_str(c);
            }
        }
        s.trim_end().to_string() + "\n"
    };
    out.push_str(&format!("\n{} variables\n", rows.len()));
    out.push_str(&line(&header.map(String::from)));
    for r in &rows {
        out.push_str(&line(r));
    }
    let mut stdout = std::io::stdout().lock();
    // A closed pipe (e.g. `| head`) is not an error worth reporting.
    let _ = stdout.write_all(out.as_bytes());
    Ok(())
}
