//! The seed 001 study's report: running safety and comfort per car (seed Table 3, Figs. 12–13),
//! the bridge's span-6 midspan B138 (Figs. 11, 14, 15), the windshields' measuring points 6 and 10,
//! and the with/without wind barrier comparison (Table 4).
//!
//! Input columns: `train.car[i].Q_max` (N), `.derailment_max`, `.offload_max`, `.overturning_max`
//! (running maxima), `train.car[i].ay`, `.az` (m/s²); `bridge.span[6].mid.dy`, `.dz` (m), `.ay`,
//! `.az` (m/s²); `gangway{j}.mp[6].w`, `.mp[10].w` (m), optional.
//!
//! Whether a run has the barrier is read from its scenario name: a name containing `nobarrier`,
//! `no-barrier` or `no_barrier` is the run without; any other name is compared with the seed's
//! with-barrier numbers.

use std::path::Path;

use serde::Serialize;

use super::html::{self, Block};
use super::safety::{
    cars_from_table, CarSafety, DERAILMENT_LIMIT, OFFLOAD_LIMIT, OVERTURNING_LIMIT, SPERLING_LIMIT,
};
use super::table::{peak, ResultTable};

pub use super::comparison::{compare, reduction};

mod figures;
mod seed;
mod tables;

pub use seed::{SEED_B138_BARRIER, SEED_B138_OPEN, SEED_SPERLING_REDUCTION, SEED_TABLE3, SEED_TABLE4};

use figures::scenario_plots;
pub(super) use figures::{b138_kinds, car_labels, car_plot_kinds, Getter};
use tables::{all_cars_table, b138_table, limit_bullets, table3, windshield_table};
pub(super) use tables::{by_role, table3_values};

/// What the master knows about a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RunInfo {
    /// Scenario name, e.g. `seed001` or `seed001-nobarrier`.
    pub scenario: String,
    /// Car types from head to tail, `M` motor, `T` trailer, e.g. `MTMTTMTMMTMTTMTM`.
    pub formation: String,
    /// Wall time of the co-simulation, s.
    pub wall_s: f64,
    /// Communication steps taken.
    pub steps: u64,
    /// Mean coupling iterations per step (1 for non-iterative algorithms).
    pub iterations_mean: f64,
    /// Coupling algorithm.
    pub algorithm: String,
}

/// Peak responses of the bridge's span-6 midspan (the seed's node B138).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Node {
    /// Peak |lateral acceleration|, m/s².
    pub ay_max: f64,
    /// Peak |vertical acceleration|, m/s².
    pub az_max: f64,
    /// Peak |lateral displacement|, mm.
    pub dy_max_mm: f64,
    /// Peak |vertical displacement|, mm.
    pub dz_max_mm: f64,
}

/// The bridge's part of the summary.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BridgeSummary {
    /// Span 6 midspan.
    #[serde(rename = "B138")]
    pub b138: Node,
}

/// Peak |w| of one windshield at measuring points 6 and 10.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct GangwayPeak {
    /// Component name, e.g. `gangway3`.
    pub component: String,
    /// Peak |w| at measuring point 6, mm.
    pub mp6_w_max_mm: f64,
    /// Peak |w| at measuring point 10, mm.
    pub mp10_w_max_mm: f64,
}

/// Run figures.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunSummary {
    /// Wall time, s.
    pub wall_s: f64,
    /// Communication steps.
    pub steps: u64,
    /// Mean iterations per step.
    pub iterations_mean: f64,
    /// Coupling algorithm.
    pub algorithm: String,
}

impl From<&RunInfo> for RunSummary {
    fn from(i: &RunInfo) -> Self {
        RunSummary {
            wall_s: i.wall_s,
            steps: i.steps,
            iterations_mean: i.iterations_mean,
            algorithm: i.algorithm.clone(),
        }
    }
}

/// Everything `summary.json` holds (`cars`, `bridge`, `windshields`, `run`), plus the scenario.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrainBridgeSummary {
    /// Scenario name (not in the JSON).
    #[serde(skip)]
    pub scenario: String,
    /// Formation (not in the JSON).
    #[serde(skip)]
    pub formation: String,
    /// Whether the run has the wind barrier (from the scenario name; not in the JSON).
    #[serde(skip)]
    pub barrier: bool,
    /// Per car, head first.
    pub cars: Vec<CarSafety>,
    /// Bridge node B138.
    pub bridge: BridgeSummary,
    /// Per windshield present in the results.
    pub windshields: Vec<GangwayPeak>,
    /// Run figures.
    pub run: RunSummary,
}

/// Whether a scenario name denotes the run with the wind barrier.
pub fn has_barrier(scenario: &str) -> bool {
    let s = scenario.to_ascii_lowercase();
    !(s.contains("nobarrier") || s.contains("no-barrier") || s.contains("no_barrier"))
}

pub(super) fn io(path: &Path) -> impl Fn(std::io::Error) -> String + '_ {
    move |e| format!("{}: {e}", path.display())
}

pub(super) fn column<'a>(table: &'a ResultTable, name: &str) -> Result<&'a [f64], String> {
    table
        .get(name)
        .map(|s| s.values.as_slice())
        .ok_or_else(|| format!("the results have no column {name}"))
}

/// Names of the B138 columns.
pub(super) const B138: &str = "bridge.span[6].mid";

pub(super) fn windshield_peaks(table: &ResultTable) -> Vec<GangwayPeak> {
    (1..=64)
        .filter_map(|j| {
            let c = format!("gangway{j}");
            let w6 = table.get(&format!("{c}.mp[6].w"))?;
            let w10 = table.get(&format!("{c}.mp[10].w"))?;
            Some(GangwayPeak {
                component: c,
                mp6_w_max_mm: 1e3 * peak(&w6.values),
                mp10_w_max_mm: 1e3 * peak(&w10.values),
            })
        })
        .collect()
}

fn b138_of(table: &ResultTable) -> Result<Node, String> {
    Ok(Node {
        ay_max: peak(column(table, &format!("{B138}.ay"))?),
        az_max: peak(column(table, &format!("{B138}.az"))?),
        dy_max_mm: 1e3 * peak(column(table, &format!("{B138}.dy"))?),
        dz_max_mm: 1e3 * peak(column(table, &format!("{B138}.dz"))?),
    })
}

/// Writes into `dir`: summary.md, summary.json, the per-scenario plots, report.html.
pub fn report(dir: &Path, table: &ResultTable, info: &RunInfo) -> Result<TrainBridgeSummary, String> {
    std::fs::create_dir_all(dir).map_err(io(dir))?;
    let summary = TrainBridgeSummary {
        scenario: info.scenario.clone(),
        formation: info.formation.clone(),
        barrier: has_barrier(&info.scenario),
        cars: cars_from_table(table, "train", &info.formation)?,
        bridge: BridgeSummary {
            b138: b138_of(table)?,
        },
        windshields: windshield_peaks(table),
        run: info.into(),
    };
    let plots = scenario_plots(dir, &summary, table)?;
    let n = summary.cars.len();
    let t_end = table.time.last().copied().unwrap_or(0.0);
    let mut blocks = vec![
        Block::Heading(1, format!("{} — train–bridge co-simulation ({})", info.scenario, if summary.barrier { "with wind barrier" } else { "without wind barrier" })),
        Block::Para(format!(
            "{n}-car train, formation `{}` (M motor, T trailer), {t_end:.2} s simulated; {} coupling, {} steps, {:.2} iterations per step on average, wall time {:.1} s. \
             Seed: 001 (wind barrier–train–bridge, U = 20 m/s, V = 200 km/h).",
            info.formation, info.algorithm, info.steps, info.iterations_mean, info.wall_s
        )),
        Block::Heading(2, "Running safety and comfort (seed Table 3)".into()),
        Block::Para(format!(
            "Maxima over the run; each cell: ours (the seed's). Head = car 1, middle = car {} (n/2), tail = car {n}. {}",
            n / 2,
            if summary.barrier {
                "Seed values: Table 3 (with barrier)."
            } else {
                "The seed has no Table 3 without barrier: the bracketed values are derived from Table 3 and the reduction rates of Table 4 and §4.4.2 (value / (1 − reduction)); – where the seed gives no rate."
            }
        )),
        Block::Table(table3(&summary)),
        Block::Para(format!(
            "Limits: lateral wheel force 10 + P₀/3 kN with P₀ the static axle load (135 kN motor → 55 kN, 120 kN trailer → 50 kN); Q/P ≤ {DERAILMENT_LIMIT}; ΔP/P ≤ {OFFLOAD_LIMIT}; D ≤ {OVERTURNING_LIMIT}; Sperling ≤ {SPERLING_LIMIT}. \
             Sperling index per GB 5599 over 0.5–40 Hz from the FFT of the whole acceleration record (rectangular window, single-sided amplitudes 2|X|/N). Our vehicle data and irregularity sample differ from the seed's: expect the same order and trends, not the same digits."
        )),
        Block::Bullets(limit_bullets(&summary.cars)),
        Block::Heading(3, "All cars".into()),
        Block::Table(all_cars_table(&summary.cars)),
        Block::Heading(2, "Bridge: span 6 midspan (seed node B138)".into()),
        Block::Table(b138_table(&summary.bridge.b138, summary.barrier)),
    ];
    if summary.windshields.is_empty() {
        blocks.push(Block::Heading(2, "Windshields".into()));
        blocks.push(Block::Para(
            "This run records no windshield (no `gangway{j}.mp[6].w` columns).".into(),
        ));
    } else {
        blocks.push(Block::Heading(2, "Windshields: measuring points 6 and 10".into()));
        blocks.push(Block::Table(windshield_table(&summary.windshields)));
    }
    blocks.push(Block::Heading(2, "Figures".into()));
    blocks.extend(plots.iter().map(|(f, c)| Block::Figure(f.clone(), c.clone())));
    blocks.push(Block::Para(
        "Files: `summary.json` (the numbers above), `summary.md` (this text), the SVG figures.".into(),
    ));

    let md = dir.join("summary.md");
    std::fs::write(&md, html::markdown(&blocks)).map_err(io(&md))?;
    let json = dir.join("summary.json");
    let text = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    std::fs::write(&json, text).map_err(io(&json))?;
    let body = html::html(&blocks, dir)?;
    html::write_section(dir, &format!("railcosim — {}", info.scenario), "scenario", body)?;
    Ok(summary)
}

#[cfg(test)]
mod tests;
