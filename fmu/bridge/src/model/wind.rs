//! The deck's wind loads: steady loads per length and quasi-steady buffeting (seed eq. 6), the
//! Gauss points that distribute them onto the deck elements, and a memo of the last time's loads.

use std::sync::Arc;

use dynamics::beam::point_weights;
use dynamics::wind::{StationPoint, WindField};
use serde::{Deserialize, Serialize};

use super::memo::LastValue;
use super::Parameters;
use crate::structure::{Location, TrackLine};

/// Deck wind: steady loads per length and the buffeting field (seed eq. 6, quasi-steady).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DeckWind {
    /// Steady (q_y, q_z, m_x) per length, N/m, N·m/m.
    pub(super) steady: [f64; 3],
    /// Mean wind speed U.
    pub(super) u_mean: f64,
    /// ½ρU·(B C_D', B C_L', B² C_M') for the w-terms.
    pub(super) w_coef: [f64; 3],
    /// The fluctuating field, if buffeting is on.
    pub(super) field: Option<WindField>,
    /// Where each Gauss point of the deck lies among the field's stations (empty without field).
    pub(super) stations: Vec<StationPoint>,
}

impl DeckWind {
    /// (q_y, q_z, m_x) per length at fluctuations (u, w), N/m and N·m/m: seed eq. 6 with V_R = U,
    /// F̄ + F̄·2u/U + ½ρU·(B C_D', B C_L', B² C_M')·w.
    pub fn per_length(&self, u: f64, w: f64) -> [f64; 3] {
        let r = 2.0 * u / self.u_mean;
        [0, 1, 2].map(|c| self.steady[c] * (1.0 + r) + self.w_coef[c] * w)
    }
}

/// Steady deck loads per length: seed Table 2 (with barrier) or derived from Table 1 (without),
/// scaled by (U/U_ref)²; buffeting coefficients; the wind field over the deck.
pub(super) fn deck_wind(
    p: &Parameters,
    track: &TrackLine,
    gauss: &[GaussPoint],
) -> Result<Option<DeckWind>, String> {
    let u = p.wind_speed;
    if !(u >= 0.0 && u.is_finite()) {
        return Err(format!("wind_speed must be ≥ 0 m/s, got {u}"));
    }
    if u == 0.0 {
        return Ok(None);
    }
    if !(p.wind_reference_speed > 0.0) {
        return Err(format!(
            "wind_reference_speed must be > 0 m/s, got {}",
            p.wind_reference_speed
        ));
    }
    let scale = (u / p.wind_reference_speed).powi(2);
    let table = if p.wind_barrier {
        [p.drag_barrier, p.lift_barrier, p.moment_barrier]
    } else {
        [p.drag_open, p.lift_open, p.moment_open]
    };
    let steady = [table[0] * scale, table[1] * scale, table[2] * scale];
    let q = 0.5 * p.air_density * u;
    let b = p.deck_width;
    let w_coef = [
        q * b * p.drag_slope,
        q * b * p.lift_slope,
        q * b * b * p.moment_slope,
    ];
    let field = if p.buffeting {
        let (x0, x1) = track
            .extent()
            .ok_or_else(|| "the model has no deck nodes".to_string())?;
        Some(WindField::generate(&p.wind_spec()?, x0, x1)?)
    } else {
        None
    };
    let stations = field
        .as_ref()
        .map_or_else(Vec::new, |f| gauss.iter().map(|g| f.station_point(g.x)).collect());
    Ok(Some(DeckWind {
        steady,
        u_mean: u,
        w_coef,
        field,
        stations,
    }))
}

/// A Gauss point of a deck element: its x, its share of the element length, the element's DOFs
/// and the shape-function weights of v, w and θx there.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub(super) struct GaussPoint {
    /// Position along the track, m.
    pub(super) x: f64,
    /// Integration weight (length), m.
    pub(super) weight: f64,
    /// The element's 10 equation numbers.
    pub(super) dofs: [Option<usize>; 10],
    /// Shape-function weights of v, w, θx at the point.
    pub(super) n: [[f64; 10]; 3],
}

/// 3-point Gauss–Legendre points of every deck element.
pub(super) fn gauss_points(track: &TrackLine) -> Vec<GaussPoint> {
    let gp = [
        (0.5 - 0.5 * (0.6f64).sqrt(), 5.0 / 18.0),
        (0.5, 8.0 / 18.0),
        (0.5 + 0.5 * (0.6f64).sqrt(), 5.0 / 18.0),
    ];
    let mut gauss = Vec::new();
    for (s, nodes) in track.spans.iter().enumerate() {
        for i in 0..nodes.len().saturating_sub(1) {
            let length = nodes[i + 1].x - nodes[i].x;
            for &(xi, w) in &gp {
                let loc = Location {
                    span: s,
                    node: i,
                    xi,
                    length,
                };
                let pw = point_weights(xi, length);
                gauss.push(GaussPoint {
                    x: nodes[i].x + xi * length,
                    weight: w * length,
                    dofs: track.element_dofs(&loc),
                    n: [pw.v, pw.w, pw.rx],
                });
            }
        }
    }
    gauss
}

/// The wind loads at one time: (F_y, F_z, M_x) per Gauss point and, for mode superposition, their
/// generalised forces.
#[derive(Debug)]
pub(super) struct WindAt {
    /// Weight × (q_y, q_z, m_x) per Gauss point, N, N·m.
    pub(super) loads: Vec<[f64; 3]>,
    /// φ_iᵀ·F_wind per mode (empty for the full FE model).
    pub(super) modal: Vec<f64>,
}

/// The last time's wind loads, shared by a model and its FMU-state snapshots: the loads are a
/// function of t alone, and the iterations of one macro step all evaluate the same t.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
pub(super) struct WindMemo(LastValue<u64, WindAt>);

impl WindMemo {
    /// The loads at `t`, from the memo if `t` was the last time asked, else from `make`.
    pub(super) fn get(&self, t: f64, make: impl FnOnce() -> WindAt) -> Arc<WindAt> {
        self.0.get(t.to_bits(), make)
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used, clippy::panic)]
    use super::*;

    fn at(value: f64) -> WindAt {
        WindAt {
            loads: vec![[value; 3]],
            modal: vec![value],
        }
    }

    /// The memo answers the time it holds and recomputes for any other.
    #[test]
    fn the_memo_recomputes_for_another_time() {
        let memo = WindMemo::default();
        assert_eq!(memo.get(0.5, || at(1.0)).loads, [[1.0; 3]]);
        assert_eq!(memo.get(0.5, || panic!("recomputed")).modal, [1.0]);
        assert_eq!(memo.get(0.501, || at(2.0)).loads, [[2.0; 3]]);
        assert_eq!(memo.get(0.5, || at(3.0)).loads, [[3.0; 3]]);
    }
}
