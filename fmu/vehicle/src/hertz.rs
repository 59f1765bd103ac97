//! The `contact = "hertz"` option: all 27 DOF of a car free, each wheel on its rail through a
//! Hertzian vertical contact P = (δ/G)^{3/2} (zero on lift-off), G = 4.57·R^−0.149·1e-8 m/N^{2/3}, and
//! laterally a linear Kalker creep force −f22·ξ_y (ξ_y = lateral slip velocity / V) plus a linearised
//! lateral rail/flange stiffness. The tangent Hertz stiffness k_H = (3/2)·P_s^{1/3}/G at the static
//! wheel load is built into K; the nonlinear remainder P(δ) − P_s − k_H(δ − δ_s) is iterated to
//! convergence inside each Newmark step.

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::car::{CarMatrices, N, NF};
use crate::data::{ContactData, General};

/// 27 × 27.
pub type M27 = SMatrix<f64, N, N>;
/// A 27-vector.
pub type V27 = SVector<f64, N>;

/// Hertz flexibility coefficient G = 4.57·R^−0.149·1e-8 m/N^{2/3} (R wheel radius, m).
pub fn hertz_g(radius: f64) -> f64 {
    4.57 * radius.powf(-0.149) * 1e-8
}

/// Static compression δ = G·P^{2/3} of a wheel carrying P (N), m.
pub fn static_compression(g: f64, p: f64) -> f64 {
    g * p.max(0.0).powf(2.0 / 3.0)
}

/// One car type's matrices with the contact springs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HertzCar {
    /// Diagonal of M.
    pub m: V27,
    /// Stiffness incl. the tangent Hertz and lateral contact springs.
    pub k: M27,
    /// Damping incl. the creep damping f22/V.
    pub c: M27,
    /// Gravity plus the static wheel loads on the wheelsets.
    pub f_const: V27,
    /// Static wheel load per wheelset (left = right), N.
    pub p_static: [f64; 4],
    /// Static compression per wheelset, m.
    pub delta_static: [f64; 4],
    /// Tangent Hertz stiffness per wheelset, N/m.
    pub k_h: [f64; 4],
    /// Lateral contact stiffness, N/m.
    pub k_y: f64,
    /// Creep damping f22/V, N·s/m.
    pub c_y: f64,
    /// G, m/N^{2/3}.
    pub g_hertz: f64,
    /// b, m.
    pub b: f64,
    /// r0, m.
    pub r0: f64,
}

/// Index of wheelset j's (y, z, φ).
pub fn ws(j: usize) -> (usize, usize, usize) {
    (NF + 3 * j, NF + 3 * j + 1, NF + 3 * j + 2)
}

/// Side sign: left (+y) = +1, right = −1.
pub const SIDES: [f64; 2] = [1.0, -1.0];

impl HertzCar {
    /// Build from the car's compatibility matrices (their static wheel loads define P_s).
    pub fn new(cm: &CarMatrices, g: &General, contact: &ContactData, speed: f64) -> Result<Self, String> {
        if speed.is_nan() || speed <= 0.0 {
            return Err(
                "contact = 'hertz' needs speed > 0 (the creepage is the slip velocity divided by V)".into(),
            );
        }
        let mut k = M27::zeros();
        let mut c = M27::zeros();
        let mut m = V27::zeros();
        for i in 0..NF {
            m[i] = cm.m_ff[(i, i)];
            for j in 0..NF {
                k[(i, j)] = cm.k_ff[(i, j)];
                c[(i, j)] = cm.c_ff[(i, j)];
            }
            for j in 0..12 {
                k[(i, NF + j)] = cm.k_fw[(i, j)];
                k[(NF + j, i)] = cm.k_wf[(j, i)];
                c[(i, NF + j)] = cm.c_fw[(i, j)];
                c[(NF + j, i)] = cm.c_wf[(j, i)];
            }
        }
        for i in 0..12 {
            m[NF + i] = cm.m_w[i];
            for j in 0..12 {
                k[(NF + i, NF + j)] = cm.k_ww[(i, j)];
                c[(NF + i, NF + j)] = cm.c_ww[(i, j)];
            }
        }
        let gh = hertz_g(g.wheel_radius);
        let (b, r0) = (g.contact_half_distance, g.wheel_radius);
        let c_y = contact.creep_coefficient / speed;
        let k_y = contact.lateral_stiffness;
        let mut f_const = V27::zeros();
        for i in 0..NF {
            f_const[i] = cm.f_gravity[i];
        }
        let mut p_static = [0.0; 4];
        let mut delta_static = [0.0; 4];
        let mut k_h = [0.0; 4];
        for j in 0..4 {
            let (y, z, phi) = ws(j);
            let ps = cm.static_wheel_load[j];
            if ps <= 0.0 {
                return Err(format!("wheelset {} carries no static load", j + 1));
            }
            p_static[j] = ps;
            delta_static[j] = static_compression(gh, ps);
            // dP/dδ = (3/2) δ^{1/2} / G^{3/2} = (3/2) P^{1/3} / G.
            k_h[j] = 1.5 * ps.powf(1.0 / 3.0) / gh;
            f_const[z] += -cm.m_w[3 * j + 1] * g.gravity + 2.0 * ps;
            for s in SIDES {
                // Vertical contact row g_z: z + s·b·φ; lateral row g_y: y + r0·φ (contact r0 below the axle).
                let gz = [(z, 1.0), (phi, s * b)];
                let gy = [(y, 1.0), (phi, r0)];
                for &(a, va) in &gz {
                    for &(bb, vb) in &gz {
                        k[(a, bb)] += k_h[j] * va * vb;
                    }
                }
                for &(a, va) in &gy {
                    for &(bb, vb) in &gy {
                        k[(a, bb)] += k_y * va * vb;
                        c[(a, bb)] += c_y * va * vb;
                    }
                }
            }
        }
        Ok(Self {
            m,
            k,
            c,
            f_const,
            p_static,
            delta_static,
            k_h,
            k_y,
            c_y,
            g_hertz: gh,
            b,
            r0,
        })
    }

    /// Vertical compression change z_r − z_wc of wheel (j, side) for state u and rail height z_r.
    pub fn approach(&self, u: &V27, j: usize, side: usize, z_rail: f64) -> f64 {
        let (_, z, phi) = ws(j);
        z_rail - (u[z] + SIDES[side] * self.b * u[phi])
    }

    /// Nonlinear Hertz load of wheel (j, side) at approach `a` (compression δ = δ_s + a), N.
    pub fn load(&self, j: usize, a: f64) -> f64 {
        let delta = self.delta_static[j] + a;
        if delta > 0.0 {
            (delta / self.g_hertz).powf(1.5)
        } else {
            0.0
        }
    }

    /// Lateral rail-on-wheel force of wheel (j, ·) for rail y_r, ẏ_r, N.
    pub fn lateral(&self, u: &V27, v: &V27, j: usize, y_rail: f64, vy_rail: f64) -> f64 {
        let (y, _, phi) = ws(j);
        let (yw, vw) = (u[y] + self.r0 * u[phi], v[y] + self.r0 * v[phi]);
        self.k_y * (y_rail - yw) + self.c_y * (vy_rail - vw)
    }

    /// Forces of the rail excitation through the linear contact springs plus the nonlinear remainder.
    /// `rails[j][side]` = (z_r, y_r, ẏ_r).
    pub fn contact_forces(&self, u: &V27, rails: &[[[f64; 3]; 2]; 4]) -> V27 {
        self.contact_forces_with(u, rails, true)
    }

    /// As [`Self::contact_forces`]; `nonlinear = false` leaves out the Hertz remainder.
    pub fn contact_forces_with(&self, u: &V27, rails: &[[[f64; 3]; 2]; 4], nonlinear: bool) -> V27 {
        let mut f = V27::zeros();
        for (j, wheel) in rails.iter().enumerate() {
            let (y, z, phi) = ws(j);
            for (side, r) in wheel.iter().enumerate() {
                let s = SIDES[side];
                let a = self.approach(u, j, side, r[0]);
                // Linear part k_H·z_r (the k_H·z_wc part is in K), remainder P − P_s − k_H·a.
                let remainder = if nonlinear {
                    self.load(j, a) - self.p_static[j] - self.k_h[j] * a
                } else {
                    0.0
                };
                let fz = self.k_h[j] * r[0] + remainder;
                f[z] += fz;
                f[phi] += s * self.b * fz;
                let fy = self.k_y * r[1] + self.c_y * r[2];
                f[y] += fy;
                f[phi] += self.r0 * fy;
            }
        }
        f
    }
}
