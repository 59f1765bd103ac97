//! The report's figures: per-car safety and comfort bars, the B138 histories, the windshields' w.

use std::path::Path;

use crate::report::plot::{grouped_bars, history_zoom, Bars, Limit, Line};
use crate::report::safety::{
    lateral_force_limit_kn, CarSafety, DERAILMENT_LIMIT, OFFLOAD_LIMIT, OVERTURNING_LIMIT, SPERLING_LIMIT,
};
use crate::report::table::ResultTable;

use super::{column, TrainBridgeSummary, B138};

pub(in crate::report) fn car_labels(n: usize) -> Vec<String> {
    (1..=n).map(|i| i.to_string()).collect()
}

/// Dashed limits of the lateral force: one per car type present.
fn q_limits(cars: &[CarSafety]) -> Vec<Limit> {
    let mut out = Vec::new();
    for (t, name) in [('M', "motor"), ('T', "trailer")] {
        if cars.iter().any(|c| c.car_type == t) {
            let v = lateral_force_limit_kn(t);
            out.push(Limit {
                label: format!("limit {name} cars {v:.0} kN"),
                value: v,
            });
        }
    }
    out
}

/// The per-car index plots of one or more runs: (file stem, title, y label, getter, limits).
pub(in crate::report) type Getter = fn(&CarSafety) -> f64;
pub(in crate::report) fn car_plot_kinds(
    cars: &[CarSafety],
) -> Vec<(&'static str, &'static str, &'static str, Getter, Vec<Limit>)> {
    let lim = |label: &str, v: f64| {
        vec![Limit {
            label: format!("{label} {v}"),
            value: v,
        }]
    };
    vec![
        (
            "Q",
            "Largest wheelset lateral force per car",
            "Q [kN]",
            |c: &CarSafety| c.q_max_kn,
            q_limits(cars),
        ),
        (
            "derailment",
            "Largest derailment factor per car",
            "Q/P [–]",
            |c: &CarSafety| c.derailment,
            lim("limit", DERAILMENT_LIMIT),
        ),
        (
            "offload",
            "Largest offload factor per car",
            "ΔP/P [–]",
            |c: &CarSafety| c.offload,
            lim("limit", OFFLOAD_LIMIT),
        ),
        (
            "overturning",
            "Largest overturning factor per car",
            "D [–]",
            |c: &CarSafety| c.overturning,
            lim("limit", OVERTURNING_LIMIT),
        ),
    ]
}

/// Write the per-scenario plots; returns (file name, caption).
pub(super) fn scenario_plots(
    dir: &Path,
    s: &TrainBridgeSummary,
    table: &ResultTable,
) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    let cars = &s.cars;
    let cats = car_labels(cars.len());
    let label = if s.barrier {
        "with barrier"
    } else {
        "without barrier"
    };
    for (stem, title, y, get, limits) in car_plot_kinds(cars) {
        let v: Vec<f64> = cars.iter().map(get).collect();
        let file = format!("cars_{stem}.svg");
        grouped_bars(
            &dir.join(&file),
            title,
            "car (1 = head)",
            y,
            &cats,
            &[Bars {
                label: label.into(),
                values: &v,
            }],
            &limits,
            1.0,
        )?;
        out.push((file, format!("{title}, dashed: limit")));
    }
    let ay: Vec<f64> = cars.iter().map(|c| c.ay_max).collect();
    let az: Vec<f64> = cars.iter().map(|c| c.az_max).collect();
    let file = "cars_acceleration.svg".to_string();
    grouped_bars(
        &dir.join(&file),
        "Peak car-body acceleration per car",
        "car (1 = head)",
        "peak |a| [m/s²]",
        &cats,
        &[
            Bars {
                label: "lateral ay".into(),
                values: &ay,
            },
            Bars {
                label: "vertical az".into(),
                values: &az,
            },
        ],
        &[],
        1.0,
    )?;
    out.push((file, "Peak car-body floor acceleration per car".into()));
    let wl: Vec<f64> = cars.iter().map(|c| c.sperling_lateral).collect();
    let wv: Vec<f64> = cars.iter().map(|c| c.sperling_vertical).collect();
    let file = "cars_sperling.svg".to_string();
    grouped_bars(
        &dir.join(&file),
        "Sperling ride index per car",
        "car (1 = head)",
        "Sperling index W [–]",
        &cats,
        &[
            Bars {
                label: "lateral".into(),
                values: &wl,
            },
            Bars {
                label: "vertical".into(),
                values: &wv,
            },
        ],
        &[Limit {
            label: format!("limit {SPERLING_LIMIT}"),
            value: SPERLING_LIMIT,
        }],
        1.0,
    )?;
    out.push((
        file,
        "Sperling index per car (GB 5599, 0.5–40 Hz), dashed: limit 2.5".into(),
    ));
    for (what, title, y, scale) in b138_kinds() {
        let col = column(table, &format!("{B138}.{what}"))?;
        let file = format!("B138_{what}.svg");
        history_zoom(
            &dir.join(&file),
            title,
            "time [s]",
            y,
            &[Line {
                label: label.into(),
                x: &table.time,
                y: col,
            }],
            scale,
            None,
        )?;
        out.push((
            file,
            format!("{title} at B138, whole record and the second around its peak"),
        ));
    }
    out.extend(windshield_plots(dir, s, table)?);
    Ok(out)
}

pub(in crate::report) fn b138_kinds() -> [(&'static str, &'static str, &'static str, f64); 4] {
    [
        ("ay", "B138 lateral acceleration", "ay [m/s²]", 1.0),
        ("az", "B138 vertical acceleration", "az [m/s²]", 1.0),
        ("dy", "B138 lateral displacement", "dy [mm]", 1e3),
        ("dz", "B138 vertical displacement", "dz [mm]", 1e3),
    ]
}

fn windshield_plots(
    dir: &Path,
    s: &TrainBridgeSummary,
    table: &ResultTable,
) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    if s.windshields.is_empty() {
        return Ok(out);
    }
    let cats: Vec<String> = s
        .windshields
        .iter()
        .map(|g| g.component.trim_start_matches("gangway").to_string())
        .collect();
    let p6: Vec<f64> = s.windshields.iter().map(|g| g.mp6_w_max_mm).collect();
    let p10: Vec<f64> = s.windshields.iter().map(|g| g.mp10_w_max_mm).collect();
    let file = "windshield_peaks.svg".to_string();
    grouped_bars(
        &dir.join(&file),
        "Windshields: peak normal displacement at measuring points 6 and 10",
        "gangway (1 = behind the head car)",
        "peak |w| [mm]",
        &cats,
        &[
            Bars {
                label: "point 6 (left, lower)".into(),
                values: &p6,
            },
            Bars {
                label: "point 10 (right, lower)".into(),
                values: &p10,
            },
        ],
        &[],
        1.0,
    )?;
    out.push((file, "Peak |w| per gangway at measuring points 6 and 10".into()));
    if let Some(g) = s.windshields.iter().max_by(|a, b| {
        a.mp6_w_max_mm
            .max(a.mp10_w_max_mm)
            .total_cmp(&b.mp6_w_max_mm.max(b.mp10_w_max_mm))
    }) {
        let w6 = column(table, &format!("{}.mp[6].w", g.component))?;
        let w10 = column(table, &format!("{}.mp[10].w", g.component))?;
        let file = "windshield_w.svg".to_string();
        history_zoom(
            &dir.join(&file),
            &format!("{} (the liveliest): normal displacement w", g.component),
            "time [s]",
            "w [mm]",
            &[
                Line {
                    label: "point 6".into(),
                    x: &table.time,
                    y: w6,
                },
                Line {
                    label: "point 10".into(),
                    x: &table.time,
                    y: w10,
                },
            ],
            1e3,
            None,
        )?;
        out.push((
            file,
            format!(
                "w at points 6 and 10 of {}, the gangway with the largest peak",
                g.component
            ),
        ));
    }
    Ok(out)
}
