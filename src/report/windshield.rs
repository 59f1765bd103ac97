//! Summary of windshield results against the seed 000 findings (§5): which measuring points move
//! most, which gangway is livelier, how much mode 1 contributes.

use std::fmt::Write;

use nalgebra::{DMatrix, DVector};

use super::table::{peak, rms, ResultTable};

/// Response statistics of one measuring point of one windshield instance.
#[derive(Debug, Clone, PartialEq)]
pub struct PointStats {
    /// Measuring point 1…12 (1–6 left part, 7–12 right part).
    pub point: usize,
    /// Largest |w|, m.
    pub peak_w: f64,
    /// RMS of w, m.
    pub rms_w: f64,
    /// RMS of the normal velocity, m/s.
    pub rms_v: f64,
    /// Share of mode 1 in the displacement variance, cov(φ₁q₁, w)/var(w) (the shares of all modes add
    /// up to 1), with φ from a least-squares fit of the recorded w on the recorded modal coordinates
    /// (w = Σ φ_i q_i holds exactly).
    pub mode1_share: Option<f64>,
}

/// Statistics of one windshield instance.
#[derive(Debug, Clone, PartialEq)]
pub struct WindshieldStats {
    /// Component name in the results.
    pub component: String,
    /// The 12 measuring points.
    pub points: Vec<PointStats>,
}

/// Mode-1 share at one point: fit w on the side's modal coordinates.
fn mode1_share(table: &ResultTable, component: &str, side: &str, w: &[f64]) -> Option<f64> {
    let q: Vec<&[f64]> = (1..=12)
        .filter_map(|i| table.get(&format!("{component}.{side}.q[{i}]")))
        .map(|s| s.values.as_slice())
        .filter(|v| rms(v) > 0.0)
        .collect();
    if q.is_empty() || w.len() < q.len() + 2 {
        return None;
    }
    let a = DMatrix::from_fn(w.len(), q.len(), |r, c| q[c][r]);
    let phi = a
        .clone()
        .svd(true, true)
        .solve(&DVector::from_column_slice(w), 1e-14)
        .ok()?;
    let var: f64 = w.iter().map(|v| v * v).sum();
    let cov: f64 = q[0].iter().zip(w).map(|(q1, w)| phi[0] * q1 * w).sum();
    (var > 0.0).then(|| cov / var)
}

impl WindshieldStats {
    /// Statistics of `component` from a results table (columns `component.mp[j].w/v`, `.left.q[i]`…).
    pub fn from_table(table: &ResultTable, component: &str) -> Result<WindshieldStats, String> {
        let mut points = Vec::new();
        for j in 1..=12 {
            let col = |what: &str| {
                table
                    .get(&format!("{component}.mp[{j}].{what}"))
                    .map(|s| s.values.as_slice())
                    .ok_or_else(|| format!("the results have no column {component}.mp[{j}].{what}"))
            };
            let (w, v) = (col("w")?, col("v")?);
            let side = if j <= 6 { "left" } else { "right" };
            points.push(PointStats {
                point: j,
                peak_w: peak(w),
                rms_w: rms(w),
                rms_v: rms(v),
                mode1_share: mode1_share(table, component, side, w),
            });
        }
        Ok(WindshieldStats {
            component: component.to_string(),
            points,
        })
    }

    /// RMS displacement over all 12 points, m.
    pub fn overall_rms(&self) -> f64 {
        (self.points.iter().map(|p| p.rms_w * p.rms_w).sum::<f64>() / self.points.len() as f64).sqrt()
    }

    /// The measuring points ordered from the liveliest (by RMS displacement).
    pub fn ranking(&self) -> Vec<usize> {
        let mut r: Vec<&PointStats> = self.points.iter().collect();
        r.sort_by(|a, b| b.rms_w.total_cmp(&a.rms_w));
        r.iter().map(|p| p.point).collect()
    }
}

/// A markdown report of several windshield instances with the seed's qualitative checks.
pub fn markdown(stats: &[WindshieldStats]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "| mp | side | {} |",
        stats
            .iter()
            .map(|w| format!(
                "{0} peak w [mm] | {0} RMS w [mm] | {0} RMS v [mm/s] | {0} mode-1 share",
                w.component
            ))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(s, "|---|---|{}", "---|---|---|---|".repeat(stats.len()));
    for j in 0..12 {
        let side = if j < 6 { "left" } else { "right" };
        let cells: Vec<String> = stats
            .iter()
            .map(|w| {
                let p = &w.points[j];
                let share = p
                    .mode1_share
                    .map_or("–".into(), |v| format!("{:.0} %", 100.0 * v));
                format!(
                    "{:.3} | {:.3} | {:.1} | {share}",
                    1e3 * p.peak_w,
                    1e3 * p.rms_w,
                    1e3 * p.rms_v
                )
            })
            .collect();
        let _ = writeln!(s, "| {} | {side} | {} |", j + 1, cells.join(" | "));
    }
    let _ = writeln!(s);
    let _ = writeln!(s, "Checks against seed 000 §5 (qualitative findings):");
    for w in stats {
        let rank = w.ranking();
        let top4: Vec<usize> = rank[..4].to_vec();
        let bottom4: Vec<usize> = rank[8..].to_vec();
        let _ = writeln!(
            s,
            "- {}: liveliest points {:?} (seed: 6 and 10 move most) — {}; quietest {:?} (seed: 1, 4, 9, 12 least) — {}.",
            w.component,
            top4,
            if top4.contains(&6) && top4.contains(&10) { "6 and 10 among the four liveliest" } else { "differs" },
            bottom4,
            if [1, 4, 9, 12].iter().all(|p| bottom4.contains(p)) { "same four" } else { "differs" }
        );
        let shares: Vec<f64> = [6usize, 10]
            .iter()
            .filter_map(|&j| w.points[j - 1].mode1_share)
            .collect();
        if !shares.is_empty() {
            let _ = writeln!(
                s,
                "- {}: mode 1 carries {} of the displacement variance at points 6 and 10 (seed: mode 1 dominates).",
                w.component,
                shares.iter().map(|v| format!("{:.0} %", 100.0 * v)).collect::<Vec<_>>().join(" and ")
            );
        }
    }
    if stats.len() >= 2 {
        let (a, b) = (&stats[0], &stats[1]);
        let ratio = b.overall_rms() / a.overall_rms();
        let _ = writeln!(
            s,
            "- {} moves {:.2}× as much as {} (RMS over the 12 points; seed: windshield 2 moves more than windshield 1).",
            b.component, ratio, a.component
        );
    }
    s
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::report::table::Series;

    #[test]
    fn mode_share_is_recovered_from_the_records() {
        // w = 2·q1 + 0.5·q2 with uncorrelated q1, q2 of unit RMS: variance share 4/(4 + 0.25).
        let n = 2000;
        let t: Vec<f64> = (0..n).map(|i| i as f64 * 1e-3).collect();
        let q1: Vec<f64> = t
            .iter()
            .map(|t| (2.0 * std::f64::consts::PI * 12.0 * t).sin() * 2f64.sqrt())
            .collect();
        let q2: Vec<f64> = t
            .iter()
            .map(|t| (2.0 * std::f64::consts::PI * 31.0 * t).sin() * 2f64.sqrt())
            .collect();
        let mut series = vec![
            Series {
                name: "ws.left.q[1]".into(),
                unit: None,
                values: q1.clone(),
            },
            Series {
                name: "ws.left.q[2]".into(),
                unit: None,
                values: q2.clone(),
            },
        ];
        for j in 1..=12 {
            let w: Vec<f64> = q1
                .iter()
                .zip(&q2)
                .map(|(a, b)| 2.0 * a + 0.5 * b)
                .map(|v| v * j as f64)
                .collect();
            series.push(Series {
                name: format!("ws.mp[{j}].w"),
                unit: None,
                values: w.clone(),
            });
            series.push(Series {
                name: format!("ws.mp[{j}].v"),
                unit: None,
                values: w,
            });
        }
        let table = ResultTable { time: t, series };
        let stats = WindshieldStats::from_table(&table, "ws").unwrap();
        let share = stats.points[2].mode1_share.unwrap();
        assert!((share - 4.0 / 4.25).abs() < 1e-3, "{share}");
        assert!(
            stats.points[7].mode1_share.is_none(),
            "no right-side coordinates recorded"
        );
        assert_eq!(stats.ranking()[0], 12);
    }
}
