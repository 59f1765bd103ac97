//! Mapping CFD pressure points to the modal test points' area units (seed 000, §2.3, eqs. 1–2).
//!
//! The lateral part is covered by a fine grid; every grid point belongs to the area unit of its
//! nearest modal test point and takes the pressure of its nearest aerodynamic point (nearest-point
//! interpolation). The mean pressure of unit k is then P̄_k = (1/n_k) Σ p_i (eq. 1), a fixed linear
//! combination P̄_k = Σ_j W_kj p_j of the aerodynamic points, and the unit's force is F_k = S_k·P̄_k
//! (eq. 2).

use crate::modal::TestPoint;

/// The rectangle of one lateral part in local coordinates: 0 ≤ s ≤ width, 0 ≤ h ≤ height (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Width across the gap, m.
    pub width: f64,
    /// Height, m.
    pub height: f64,
}

impl Surface {
    /// Whether (s, h) lies on the surface (edges included, with a 1 µm allowance for rounding).
    pub fn contains(&self, s: f64, h: f64) -> bool {
        let eps = 1e-6;
        s >= -eps && s <= self.width + eps && h >= -eps && h <= self.height + eps
    }
}

/// Target spacing of the interpolation grid, m.
pub const GRID_SPACING: f64 = 0.005;

fn nearest(points: impl Iterator<Item = (f64, f64)>, s: f64, h: f64) -> usize {
    let mut best = (f64::INFINITY, 0);
    for (i, (ps, ph)) in points.enumerate() {
        let d = (ps - s).powi(2) + (ph - h).powi(2);
        if d < best.0 {
            best = (d, i);
        }
    }
    best.1
}

/// Weights W (one row per test point, one column per aerodynamic point) with P̄_k = Σ_j W_kj p_j.
pub fn area_unit_weights(
    surface: Surface,
    units: &[TestPoint],
    aero: &[(f64, f64)],
    spacing: f64,
) -> Result<Vec<Vec<f64>>, String> {
    let mut w = vec![vec![0.0; aero.len()]; units.len()];
    if aero.is_empty() {
        return Ok(w);
    }
    let ns = (surface.width / spacing).ceil().max(1.0) as usize;
    let nh = (surface.height / spacing).ceil().max(1.0) as usize;
    let ds = surface.width / ns as f64;
    let dh = surface.height / nh as f64;
    let mut count = vec![0usize; units.len()];
    for a in 0..ns {
        let s = (a as f64 + 0.5) * ds;
        for b in 0..nh {
            let h = (b as f64 + 0.5) * dh;
            let k = nearest(units.iter().map(|p| (p.s, p.h)), s, h);
            let j = nearest(aero.iter().copied(), s, h);
            w[k][j] += 1.0;
            count[k] += 1;
        }
    }
    for (k, row) in w.iter_mut().enumerate() {
        if count[k] == 0 {
            return Err(format!(
                "area unit of test point {} (s = {} m, h = {} m) holds no point of the {spacing} m \
                 interpolation grid: test points too close together",
                k + 1,
                units[k].s,
                units[k].h
            ));
        }
        row.iter_mut().for_each(|v| *v /= count[k] as f64);
    }
    Ok(w)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn unit(s: f64, h: f64) -> TestPoint {
        TestPoint {
            s,
            h,
            area: 1.0,
            phi: vec![],
        }
    }

    #[test]
    fn hand_computable_layout() {
        // A 1 m × 2 m surface, two test points owning the lower and the upper half; four aerodynamic
        // points at the centres of the four quarters (two per half, left and right).
        let surface = Surface {
            width: 1.0,
            height: 2.0,
        };
        let units = [unit(0.5, 0.5), unit(0.5, 1.5)];
        let aero = [(0.25, 0.5), (0.75, 0.5), (0.25, 1.5), (0.75, 1.5)];
        let w = area_unit_weights(surface, &units, &aero, 0.01).unwrap();
        let p = [100.0, 300.0, -50.0, -150.0];
        let pbar: Vec<f64> = w
            .iter()
            .map(|row| row.iter().zip(&p).map(|(a, b)| a * b).sum())
            .collect();
        // Eq. 1 by hand: each half averages its two equal quarters.
        assert!((pbar[0] - 200.0).abs() < 1e-9, "{pbar:?}");
        assert!((pbar[1] + 100.0).abs() < 1e-9, "{pbar:?}");
    }

    #[test]
    fn uneven_units_average_by_area() {
        // Test points at h = 0.25 and 1.25 split a 2 m high strip at h = 0.75: the lower unit holds
        // 0.75 m, the upper 1.25 m. One aerodynamic point at h = 0.5 (p = 10) and one at 1.5 (p = 30):
        // their nearest-point regions meet at h = 1. Lower unit: all of it is nearer to h = 0.5
        // → P̄ = 10. Upper unit (0.75…2): 0.25 m at 10 and 1 m at 30 → P̄ = (0.25·10 + 30)/1.25 = 26.
        let surface = Surface {
            width: 0.1,
            height: 2.0,
        };
        let units = [unit(0.05, 0.25), unit(0.05, 1.25)];
        let aero = [(0.05, 0.5), (0.05, 1.5)];
        let w = area_unit_weights(surface, &units, &aero, 0.001).unwrap();
        let pbar: Vec<f64> = w.iter().map(|r| r[0] * 10.0 + r[1] * 30.0).collect();
        assert!((pbar[0] - 10.0).abs() < 1e-9, "{pbar:?}");
        assert!((pbar[1] - 26.0).abs() < 0.02, "{pbar:?}");
    }

    #[test]
    fn uniform_pressure_is_preserved() {
        let surface = Surface {
            width: 0.24,
            height: 3.5,
        };
        let units: Vec<TestPoint> = (0..20)
            .map(|k| unit(0.03 + 0.06 * (k % 4) as f64, 0.35 + 0.7 * (k / 4) as f64))
            .collect();
        let aero: Vec<(f64, f64)> = (0..37)
            .map(|j| (0.24 * ((j * 7) % 37) as f64 / 37.0, 3.5 * j as f64 / 37.0))
            .collect();
        let w = area_unit_weights(surface, &units, &aero, GRID_SPACING).unwrap();
        for row in &w {
            assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }
}
