//! The `run`, `scenarios`, `export` and `info` subcommands.

mod export;
mod run;
mod sweep;

pub use export::{export, scenarios};
pub use run::run;
pub use sweep::{sweep, SweepArgs};

use std::io::Write;
use std::path::{Path, PathBuf};

use clap::{Args, ValueEnum};

use railcosim::algorithm::{OnFault, Predictor, ToleranceScale};
use railcosim::fmi2::Fmu;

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

/// The first guess of each macro step's iteration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum PredictorName {
    /// The values at t (what Jacobi would use).
    Constant,
    /// Linear extrapolation from the last two macro steps.
    Linear,
    /// Quadratic extrapolation from the last three macro steps.
    Quadratic,
}

impl From<PredictorName> for Predictor {
    fn from(name: PredictorName) -> Predictor {
        match name {
            PredictorName::Constant => Predictor::Constant,
            PredictorName::Linear => Predictor::Linear,
            PredictorName::Quadratic => Predictor::Quadratic,
        }
    }
}

/// How the quasi-Newton update mixes in the residual its columns do not explain.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum MixingName {
    /// Plain IQN-ILS: factor 1.
    Plain,
    /// At a step's first update, 1/(1 − μ) with μ the map's gain along the last step's first secant.
    Adaptive,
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
    /// A built-in scenario (`railcosim scenarios` lists them), a scenario file (.toml), a system (.ssd,
    /// .ssp, folder with SystemStructure.ssd) or a single unit (.fmu, unit folder) [default: the main
    /// job, seed001 and seed001-nobarrier with the comparison report].
    pub system: Option<String>,
    /// Folder for a scenario's results, summary, plots and report [default: results/<name>].
    #[arg(long, value_name = "DIR")]
    pub out_dir: Option<PathBuf>,
    /// Take the scenario's units from this folder (<id>.fmu) instead of packaging the workspace's.
    #[arg(long, value_name = "DIR")]
    pub fmu_dir: Option<PathBuf>,
    /// Start time, s [default: the system's, else 0].
    #[arg(long)]
    pub start: Option<f64>,
    /// Stop time, s [default: the system's or the unit's default experiment, else 1].
    #[arg(long)]
    pub stop: Option<f64>,
    /// Communication step, s [default: the system's or the unit's default experiment, else (stop-start)/1000].
    #[arg(long)]
    pub step: Option<f64>,
    /// Coupling algorithm [default: the system's, else jacobi].
    #[arg(long, value_enum)]
    pub algorithm: Option<AlgorithmName>,
    /// Relative tolerance of the iterated values (iterative) [default: the system's, else 1e-8].
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// Absolute tolerance of the iterated values (iterative) [default: the system's, else 1e-10].
    #[arg(long)]
    pub atol: Option<f64>,
    /// What the relative tolerance is relative to (iterative) [default: the system's, else value].
    #[arg(long, value_enum)]
    pub tolerance_scale: Option<ToleranceScale>,
    /// Most iterations per step (iterative) [default: the system's, else 50].
    #[arg(long)]
    pub max_iterations: Option<u32>,
    /// Aitken's dynamic relaxation (iterative).
    #[arg(long)]
    pub aitken: bool,
    /// Relaxation factor (iterative; Aitken's first factor with --aitken).
    #[arg(long, default_value_t = 1.0)]
    pub relaxation: f64,
    /// First guess of each step's iteration (iterative) [default: the system's, else constant].
    #[arg(long, value_enum)]
    pub predictor: Option<PredictorName>,
    /// Interface quasi-Newton (IQN-ILS) updates instead of relaxation, reusing the secant columns of
    /// the last STEPS macro steps (iterative; 0 = this step's only) [default: the system's].
    #[arg(long, value_name = "STEPS")]
    pub quasi_newton: Option<usize>,
    /// Relaxation updates even where the system asks for quasi-Newton ones (iterative).
    #[arg(long, conflicts_with = "quasi_newton")]
    pub no_quasi_newton: bool,
    /// Mixing of the residual the quasi-Newton columns do not explain (iterative) [default: the system's, else plain].
    #[arg(long, value_enum)]
    pub mixing: Option<MixingName>,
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
    /// Stepping order for gauss-seidel and iterative, comma-separated component names [default: the system's].
    #[arg(long, value_delimiter = ',')]
    pub order: Vec<String>,
    /// The strongly coupled group (iterative), comma-separated component names: only these are
    /// iterated; the others step once per macro step after them [default: the system's, else all].
    #[arg(long, value_delimiter = ',')]
    pub iterate: Vec<String>,
    /// Threads for jacobi, and for iterative's units outside the iterated group (0: sequential).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Results file (CSV) [default: <out-dir>/<name>.csv for scenarios, else <system name>.csv].
    #[arg(long, short)]
    pub output: Option<PathBuf>,
    /// Variables to record, as patterns over component.variable (`*`, `?`); repeatable [default: the
    /// system's, else every output]. For a system with a report, these add to the system's own.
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
