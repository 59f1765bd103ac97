//! The main job: the seed 000 windshield case run through the master, with a readable report.
//!
//! A 3-car train at 400 km/h on open line has two gangways; each windshield (gangway 1 and 2) is
//! an instance of the packaged windshield FMU with 6 modes and the 12 measuring points of the seed's
//! Fig. 13, loaded by the synthetic (assumed) aerodynamic pressure, for 6 s.

use std::path::{Path, PathBuf};
use std::time::Instant;

use crate::algorithm::{run, Jacobi, OnFault, RunSettings};
use crate::package::{package_units, PackageOptions};
use crate::record::Recorder;
use crate::report::plot::{lines, Line};
use crate::report::table::ResultTable;
use crate::report::windshield::{markdown, WindshieldStats};
use crate::system::System;

/// What the demo wrote and measured.
#[derive(Debug, Clone)]
pub struct DemoReport {
    /// The results CSV.
    pub results: PathBuf,
    /// The markdown summary.
    pub summary: PathBuf,
    /// The SVG plots.
    pub plots: Vec<PathBuf>,
    /// Wall time of the co-simulation itself, s.
    pub run_seconds: f64,
    /// Per-gangway statistics.
    pub stats: Vec<WindshieldStats>,
}

/// Settings of the windshield seed case.
#[derive(Debug, Clone)]
pub struct DemoOptions {
    /// Folder for the results.
    pub out: PathBuf,
    /// Simulated time, s (the seed: 6 s).
    pub stop: f64,
    /// Communication step, s.
    pub step: f64,
    /// Packaging options (which workspace, where the .fmu files go).
    pub package: PackageOptions,
}

impl Default for DemoOptions {
    fn default() -> Self {
        DemoOptions {
            out: PathBuf::from("results"),
            stop: 6.0,
            step: 1e-3,
            package: PackageOptions {
                units: vec!["windshield".into()],
                ..PackageOptions::default()
            },
        }
    }
}

fn io(path: &Path) -> impl Fn(std::io::Error) -> String + '_ {
    move |e| format!("{}: {e}", path.display())
}

/// The two-gangway system of the seed case, built in code.
pub fn windshield_seed_system(fmu: &Path, stop: f64, step: f64) -> Result<System, String> {
    System::builder("windshield_seed")
        .component("gangway1", fmu)
        .component("gangway2", fmu)
        .parameter("gangway1.position", 1)
        .parameter("gangway2.position", 2)
        .parameter("gangway1.n_modes", 6)
        .parameter("gangway2.n_modes", 6)
        .parameter("gangway1.integrator", "rk45")
        .parameter("gangway2.integrator", "rk45")
        .experiment(0.0, stop, step)
        .build()
        .map_err(|e| e.to_string())
}

/// Package the windshield, run the seed case, write results, summary and plots.
pub fn windshield_seed(options: &DemoOptions) -> Result<DemoReport, String> {
    let fmus = package_units(&options.package).map_err(|e| e.to_string())?;
    let fmu = fmus
        .iter()
        .find(|p| p.file_stem().is_some_and(|s| s == "windshield"))
        .ok_or("packaging wrote no windshield.fmu")?;
    std::fs::create_dir_all(&options.out).map_err(io(&options.out))?;
    let system = windshield_seed_system(fmu, options.stop, options.step)?;
    crate::ssp::write_ssd(&system, &options.out.join("windshield_seed.ssd"), None)
        .map_err(|e| e.to_string())?;
    let resolved = system.resolve().map_err(|e| e.to_string())?;

    let results = options.out.join("windshield_seed.csv");
    let file = std::fs::File::create(&results).map_err(io(&results))?;
    let patterns = ["*.mp[*", "*.left.q[*", "*.right.q[*", "*.Fy", "*.steps"]
        .map(String::from)
        .to_vec();
    let mut recorder = Recorder::new(std::io::BufWriter::new(file), patterns, 1);
    let settings = RunSettings {
        start: 0.0,
        stop: options.stop,
        step: options.step,
        tolerance: None,
        logging: false,
        isolate: false,
        on_fault: OnFault::Stop,
    };
    let started = Instant::now();
    run(
        &resolved,
        &mut Jacobi::default(),
        &settings,
        &mut recorder,
        &mut |_, _| {},
    )
    .map_err(|e| e.to_string())?;
    let run_seconds = started.elapsed().as_secs_f64();
    drop(recorder);

    let table = ResultTable::read(&results).map_err(|e| e.to_string())?;
    let stats = ["gangway1", "gangway2"]
        .iter()
        .map(|c| WindshieldStats::from_table(&table, c))
        .collect::<Result<Vec<_>, _>>()?;
    let mut plots = Vec::new();
    for j in [6, 10, 1] {
        let path = options.out.join(format!("mp{j}_w.svg"));
        let series: Vec<(String, &[f64])> = stats
            .iter()
            .filter_map(|s| {
                let name = format!("{}.mp[{j}].w", s.component);
                table.get(&name).map(|col| (name, col.values.as_slice()))
            })
            .collect();
        let ls: Vec<Line> = series
            .iter()
            .map(|(label, y)| Line {
                label: label.clone(),
                x: &table.time,
                y,
            })
            .collect();
        lines(
            &path,
            &format!("Normal displacement at measuring point {j}"),
            "time [s]",
            "w [mm]",
            &ls,
            1e3,
        )?;
        plots.push(path);
    }
    let points: Vec<f64> = (1..=12).map(f64::from).collect();
    let rms: Vec<Vec<f64>> = stats
        .iter()
        .map(|s| s.points.iter().map(|p| p.rms_w).collect())
        .collect();
    let ls: Vec<Line> = stats
        .iter()
        .zip(&rms)
        .map(|(s, y)| Line {
            label: format!("{} RMS w", s.component),
            x: &points,
            y,
        })
        .collect();
    let path = options.out.join("rms_per_point.svg");
    lines(
        &path,
        "RMS normal displacement per measuring point",
        "measuring point",
        "RMS w [mm]",
        &ls,
        1e3,
    )?;
    plots.push(path);

    let summary = options.out.join("summary.md");
    let text = format!(
        "# Windshield seed case (seed 000 §5)\n\n\
         3-car train at 400 km/h on open line; windshields at gangway 1 and 2; 6 modes of the bundled \
         modal data (seed Table 1 frequencies and damping, synthesised shapes); the 12 measuring points \
         of Fig. 13; {stop} s with a {step} s communication step; Dormand–Prince 5(4) (rk45) in each unit. \
         Load: the synthetic pressure model (ASSUMED, not the seed's CFD), sampled every 5e-5 s.\n\n\
         Co-simulation wall time for both windshields: {run_seconds:.3} s (the seed reports 16.74 s \
         for its MATLAB computation on an i7-10750).\n\n{}\n\
         Files: `{}` (every recorded variable), `windshield_seed.ssd` (the system, for `railcosim run` or \
         FMPy's SSP reader), the SVG plots.\n",
        markdown(&stats),
        results.display(),
        stop = options.stop,
        step = options.step,
    );
    std::fs::write(&summary, &text).map_err(io(&summary))?;
    Ok(DemoReport {
        results,
        summary,
        plots,
        run_seconds,
        stats,
    })
}
