//! The report's tables: seed Table 3 beside ours, all cars, the use of each limit, B138, the windshields.

use crate::report::html::Table;
use crate::report::safety::{CarSafety, Role};

use super::seed::{seed_values, SEED_B138_BARRIER, SEED_B138_OPEN};
use super::{GangwayPeak, Node, TrainBridgeSummary};

/// The car playing `role` (head/middle/tail).
pub(in crate::report) fn by_role(cars: &[CarSafety], role: Role) -> Option<&CarSafety> {
    cars.iter().find(|c| c.role == role)
}

/// Values of a car in the order of Table 3.
pub(in crate::report) fn table3_values(c: &CarSafety) -> [f64; 8] {
    [
        c.q_max_kn,
        c.derailment,
        c.offload,
        c.overturning,
        c.ay_max,
        c.az_max,
        c.sperling_lateral,
        c.sperling_vertical,
    ]
}

/// Decimals shown per Table 3 column.
const T3_DECIMALS: [usize; 8] = [2, 3, 3, 3, 3, 3, 2, 2];
const T3_HEAD: [&str; 8] = [
    "lateral wheel force Q [kN]",
    "derailment factor Q/P",
    "offload factor ΔP/P",
    "overturning factor D",
    "lateral acc. [m/s²]",
    "vertical acc. [m/s²]",
    "lateral Sperling",
    "vertical Sperling",
];

fn cell(ours: f64, seed: Option<f64>, decimals: usize) -> String {
    match seed {
        Some(s) => format!("{ours:.decimals$} ({s:.decimals$})"),
        None => format!("{ours:.decimals$} (–)"),
    }
}

pub(super) fn table3(summary: &TrainBridgeSummary) -> Table {
    let mut head = vec!["car".to_string()];
    head.extend(T3_HEAD.iter().map(|h| h.to_string()));
    let mut rows = Vec::new();
    for role in [Role::Head, Role::Middle, Role::Tail] {
        let Some(c) = by_role(&summary.cars, role) else {
            continue;
        };
        let seed = seed_values(role, summary.barrier);
        let ours = table3_values(c);
        let mut row = vec![format!("{} (car {}, {})", role.name(), c.car, c.car_type)];
        row.extend((0..8).map(|k| cell(ours[k], seed[k], T3_DECIMALS[k])));
        rows.push(row);
    }
    Table { head, rows }
}

pub(super) fn all_cars_table(cars: &[CarSafety]) -> Table {
    let head = [
        "car",
        "type",
        "role",
        "Q [kN]",
        "Q limit [kN]",
        "Q/P",
        "ΔP/P",
        "D",
        "ay [m/s²]",
        "az [m/s²]",
        "W lateral",
        "W vertical",
        "within limits",
    ];
    Table {
        head: head.iter().map(|s| s.to_string()).collect(),
        rows: cars
            .iter()
            .map(|c| {
                vec![
                    c.car.to_string(),
                    c.car_type.to_string(),
                    c.role.name().to_string(),
                    format!("{:.2}", c.q_max_kn),
                    format!("{:.0}", c.q_limit_kn),
                    format!("{:.3}", c.derailment),
                    format!("{:.3}", c.offload),
                    format!("{:.3}", c.overturning),
                    format!("{:.3}", c.ay_max),
                    format!("{:.3}", c.az_max),
                    format!("{:.2}", c.sperling_lateral),
                    format!("{:.2}", c.sperling_vertical),
                    if c.within_limits() { "yes" } else { "NO" }.to_string(),
                ]
            })
            .collect(),
    }
}

pub(super) fn limit_bullets(cars: &[CarSafety]) -> Vec<String> {
    let mut out = Vec::new();
    let names = [
        "lateral wheel force",
        "derailment factor",
        "offload factor",
        "overturning factor",
        "lateral Sperling",
        "vertical Sperling",
    ];
    for (k, name) in names.iter().enumerate() {
        let worst = cars.iter().max_by(|a, b| {
            let (va, la) = (a.checks()[k].1, a.checks()[k].2);
            let (vb, lb) = (b.checks()[k].1, b.checks()[k].2);
            (va / la).total_cmp(&(vb / lb))
        });
        if let Some(c) = worst {
            let (_, v, l) = c.checks()[k];
            out.push(format!(
                "{name}: largest use of the limit at car {} — {:.3} against {:.3} ({:.0} % of the limit) — {}",
                c.car,
                v,
                l,
                100.0 * v / l,
                if v <= l { "within" } else { "EXCEEDED" }
            ));
        }
    }
    out
}

pub(super) fn b138_table(b: &Node, barrier: bool) -> Table {
    let seed = if barrier {
        SEED_B138_BARRIER
    } else {
        SEED_B138_OPEN
    };
    Table {
        head: vec!["B138 (span 6 midspan)".into(), "ours".into(), "seed".into()],
        rows: vec![
            vec![
                "peak lateral acceleration [m/s²]".into(),
                format!("{:.3}", b.ay_max),
                format!("{:.3}", seed[0]),
            ],
            vec![
                "peak vertical acceleration [m/s²]".into(),
                format!("{:.3}", b.az_max),
                format!("{:.3}", seed[1]),
            ],
            vec![
                "peak lateral displacement [mm]".into(),
                format!("{:.3}", b.dy_max_mm),
                format!("{:.3}", seed[2]),
            ],
            vec![
                "peak vertical displacement [mm]".into(),
                format!("{:.3}", b.dz_max_mm),
                "not given".into(),
            ],
        ],
    }
}

pub(super) fn windshield_table(w: &[GangwayPeak]) -> Table {
    Table {
        head: vec![
            "gangway".into(),
            "peak |w| point 6 [mm]".into(),
            "peak |w| point 10 [mm]".into(),
        ],
        rows: w
            .iter()
            .map(|g| {
                vec![
                    g.component.clone(),
                    format!("{:.3}", g.mp6_w_max_mm),
                    format!("{:.3}", g.mp10_w_max_mm),
                ]
            })
            .collect(),
    }
}
