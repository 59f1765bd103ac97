//! The 27-DOF car model: car body and two bogies (lateral y, vertical z, roll φ, pitch θ, yaw ψ) and
//! four wheelsets (y, z, φ), coupled by linear spring–dampers with lever arms.
//!
//! Assembly rule (doc/model.html): every spring–damper joins a point r_a of body a to a point r_b of
//! body b along a global direction e ∈ {x, y, z}. The small-rotation kinematics of a point r = (r_x,
//! r_y, r_z) relative to a body's CG are u_x = θ r_z − ψ r_y, u_y = y + ψ r_x − φ r_z,
//! u_z = z + φ r_y − θ r_x, i.e. u_e = g_e(r)·q. The element's elongation is δ = (g_a − g_b)·q =: g·q,
//! and it adds k·g gᵀ to K and c·g gᵀ to C (its force −kδ acts on a, +kδ on b, transmitted through
//! the transposed kinematics gᵀ). M is diagonal. Degrees of freedom 0–4 body, 5–9 front bogie,
//! 10–14 rear bogie, 15–26 wheelsets 1–4 (front to rear) as (y, z, φ).

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::data::{CarType, General};

/// Free DOFs (body + bogies).
pub const NF: usize = 15;
/// Wheelset DOFs (4 × y, z, φ), prescribed under displacement compatibility.
pub const NW: usize = 12;
/// All DOFs of a car.
pub const N: usize = NF + NW;

/// 15 × 15.
pub type Mff = SMatrix<f64, NF, NF>;
/// 15 × 12.
pub type Mfw = SMatrix<f64, NF, NW>;
/// 12 × 15.
pub type Mwf = SMatrix<f64, NW, NF>;
/// 12 × 12.
pub type Mww = SMatrix<f64, NW, NW>;
/// A free-DOF vector.
pub type Vf = SVector<f64, NF>;
/// A wheelset-DOF vector.
pub type Vw = SVector<f64, NW>;

/// A rigid body's DOF layout: its first index and whether it has pitch and yaw.
#[derive(Clone, Copy)]
struct Body {
    first: usize,
    full: bool,
}

const BODY: Body = Body { first: 0, full: true };
const BOGIE: [Body; 2] = [
    Body { first: 5, full: true },
    Body {
        first: 10,
        full: true,
    },
];
const fn wheelset(i: usize) -> Body {
    Body {
        first: NF + 3 * i,
        full: false,
    }
}

/// Direction of an element.
#[derive(Clone, Copy)]
enum Dir {
    X,
    Y,
    Z,
}

/// Add the kinematic row g_e(r) of `body` times `sign` to `g`.
fn add_row(g: &mut [f64; N], body: Body, r: [f64; 3], dir: Dir, sign: f64) {
    let f = body.first;
    // Indices: y, z, φ, then θ, ψ for full bodies.
    let (y, z, phi) = (f, f + 1, f + 2);
    let (rx, ry, rz) = (r[0], r[1], r[2]);
    match dir {
        Dir::X => {
            if body.full {
                g[f + 3] += sign * rz; // θ r_z
                g[f + 4] -= sign * ry; // −ψ r_y
            }
        }
        Dir::Y => {
            g[y] += sign;
            g[phi] -= sign * rz; // −φ r_z
            if body.full {
                g[f + 4] += sign * rx; // ψ r_x
            }
        }
        Dir::Z => {
            g[z] += sign;
            g[phi] += sign * ry; // φ r_y
            if body.full {
                g[f + 3] -= sign * rx; // −θ r_x
            }
        }
    }
}

/// Full 27 × 27 matrices of one car.
pub type Full = SMatrix<f64, N, N>;

/// The car's matrices, partitioned into free (f) and wheelset (w) DOFs, and its static state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CarMatrices {
    /// Mass, free part (diagonal).
    pub m_ff: Mff,
    /// Wheelset masses/inertias (diagonal of the 12 wheelset DOFs).
    pub m_w: Vw,
    /// Stiffness blocks.
    pub k_ff: Mff,
    /// K_fw.
    pub k_fw: Mfw,
    /// K_wf.
    pub k_wf: Mwf,
    /// K_ww.
    pub k_ww: Mww,
    /// Damping blocks.
    pub c_ff: Mff,
    /// C_fw.
    pub c_fw: Mfw,
    /// C_wf.
    pub c_wf: Mwf,
    /// C_ww.
    pub c_ww: Mww,
    /// Gravity on the free DOFs (−m g on z of body and bogies), N.
    pub f_gravity: Vf,
    /// Static equilibrium of the free DOFs on perfect rigid track, K_ff u_s = f_gravity.
    pub u_static: Vf,
    /// Static wheel loads (left = right by symmetry) per wheelset, N.
    pub static_wheel_load: [f64; 4],
    /// Static axle loads per wheelset, N.
    pub static_axle_load: [f64; 4],
    /// x of the four wheelsets relative to the car centre (front first), m.
    pub wheelset_x: [f64; 4],
}

impl CarMatrices {
    /// Assemble M, C, K of one car type (physics.md §2; assembly rule in the module doc).
    pub fn assemble(c: &CarType, g: &General) -> Result<Self, String> {
        let mut k = Full::zeros();
        let mut cm = Full::zeros();
        let mut add = |a: Body, ra: [f64; 3], b: Body, rb: [f64; 3], dir: Dir, stiff: f64, damp: f64| {
            let mut row = [0.0; N];
            add_row(&mut row, a, ra, dir, 1.0);
            add_row(&mut row, b, rb, dir, -1.0);
            for i in 0..N {
                if row[i] == 0.0 {
                    continue;
                }
                for j in 0..N {
                    k[(i, j)] += stiff * row[i] * row[j];
                    cm[(i, j)] += damp * row[i] * row[j];
                }
            }
        };
        // Secondary: bogie j at x = ±l_s under the body, air springs at y = ±b_s, h_cs below the body
        // CG and h_sb above the bogie CG.
        for (j, bogie) in BOGIE.iter().enumerate() {
            let xj = if j == 0 {
                c.half_bogie_spacing
            } else {
                -c.half_bogie_spacing
            };
            for s in [1.0, -1.0] {
                let ra = [xj, s * c.secondary_half_span, -c.body_cg_above_secondary];
                let rb = [0.0, s * c.secondary_half_span, c.secondary_above_bogie_cg];
                add(
                    BODY,
                    ra,
                    *bogie,
                    rb,
                    Dir::Z,
                    c.secondary_vertical_stiffness,
                    c.secondary_vertical_damping,
                );
                add(
                    BODY,
                    ra,
                    *bogie,
                    rb,
                    Dir::Y,
                    c.secondary_lateral_stiffness,
                    c.secondary_lateral_damping,
                );
                add(
                    BODY,
                    ra,
                    *bogie,
                    rb,
                    Dir::X,
                    c.secondary_longitudinal_stiffness,
                    c.secondary_longitudinal_damping,
                );
            }
            // Primary: wheelsets at x = ±l_w on the bogie, axle boxes at y = ±b_p, at axle height
            // (−h_bw relative to the bogie CG).
            for (i, xi) in [c.half_wheelbase, -c.half_wheelbase].into_iter().enumerate() {
                let w = wheelset(2 * j + i);
                for s in [1.0, -1.0] {
                    let ra = [xi, s * c.primary_half_span, -c.bogie_cg_above_axle];
                    let rb = [0.0, s * c.primary_half_span, 0.0];
                    add(
                        *bogie,
                        ra,
                        w,
                        rb,
                        Dir::Z,
                        c.primary_vertical_stiffness,
                        c.primary_vertical_damping,
                    );
                    add(
                        *bogie,
                        ra,
                        w,
                        rb,
                        Dir::Y,
                        c.primary_lateral_stiffness,
                        c.primary_lateral_damping,
                    );
                    add(
                        *bogie,
                        ra,
                        w,
                        rb,
                        Dir::X,
                        c.primary_longitudinal_stiffness,
                        c.primary_longitudinal_damping,
                    );
                }
            }
        }
        let mut m = [0.0; N];
        m[..5].copy_from_slice(&[
            c.body_mass,
            c.body_mass,
            c.body_roll_inertia,
            c.body_pitch_inertia,
            c.body_yaw_inertia,
        ]);
        for bogie in BOGIE {
            m[bogie.first..bogie.first + 5].copy_from_slice(&[
                c.bogie_mass,
                c.bogie_mass,
                c.bogie_roll_inertia,
                c.bogie_pitch_inertia,
                c.bogie_yaw_inertia,
            ]);
        }
        for i in 0..4 {
            let f = wheelset(i).first;
            m[f..f + 3].copy_from_slice(&[c.wheelset_mass, c.wheelset_mass, c.wheelset_roll_inertia]);
        }
        let m_ff = Mff::from_fn(|i, j| if i == j { m[i] } else { 0.0 });
        let m_w = Vw::from_fn(|i, _| m[NF + i]);
        let k_ff: Mff = k.fixed_view::<NF, NF>(0, 0).into();
        let k_fw: Mfw = k.fixed_view::<NF, NW>(0, NF).into();
        let k_wf: Mwf = k.fixed_view::<NW, NF>(NF, 0).into();
        let k_ww: Mww = k.fixed_view::<NW, NW>(NF, NF).into();
        let c_ff: Mff = cm.fixed_view::<NF, NF>(0, 0).into();
        let c_fw: Mfw = cm.fixed_view::<NF, NW>(0, NF).into();
        let c_wf: Mwf = cm.fixed_view::<NW, NF>(NF, 0).into();
        let c_ww: Mww = cm.fixed_view::<NW, NW>(NF, NF).into();
        let mut f_gravity = Vf::zeros();
        f_gravity[1] = -c.body_mass * g.gravity;
        f_gravity[6] = -c.bogie_mass * g.gravity;
        f_gravity[11] = -c.bogie_mass * g.gravity;
        let chol = k_ff.cholesky().ok_or_else(|| {
            "the car's free stiffness matrix is not positive definite (check the suspension data)".to_string()
        })?;
        let u_static = chol.solve(&f_gravity);
        // Static rail reactions: R = −F_susp − F_gravity on each wheelset (no motion).
        let f_susp = -(k_wf * u_static);
        let mut static_wheel_load = [0.0; 4];
        let mut static_axle_load = [0.0; 4];
        for i in 0..4 {
            let rz = -f_susp[3 * i + 1] + c.wheelset_mass * g.gravity;
            static_axle_load[i] = rz;
            static_wheel_load[i] = 0.5 * rz;
        }
        let (ls, lw) = (c.half_bogie_spacing, c.half_wheelbase);
        Ok(Self {
            m_ff,
            m_w,
            k_ff,
            k_fw,
            k_wf,
            k_ww,
            c_ff,
            c_fw,
            c_wf,
            c_ww,
            f_gravity,
            u_static,
            static_wheel_load,
            static_axle_load,
            wheelset_x: [ls + lw, ls - lw, -ls + lw, -ls - lw],
        })
    }

    /// Static solution K_ff u = f of the free DOFs (None if K_ff is singular).
    pub fn static_solve(&self, f: &Vf) -> Option<Vf> {
        self.k_ff.cholesky().map(|c| c.solve(f))
    }

    /// Natural frequencies (Hz, ascending) of the free DOFs on rigid track: K_ff φ = ω² M_ff φ.
    pub fn rigid_track_frequencies(&self) -> Vec<f64> {
        let s = Mff::from_fn(|i, j| self.k_ff[(i, j)] / (self.m_ff[(i, i)] * self.m_ff[(j, j)]).sqrt());
        let eig = s.symmetric_eigen();
        let mut f: Vec<f64> = eig
            .eigenvalues
            .iter()
            .map(|l| l.max(0.0).sqrt() / (2.0 * std::f64::consts::PI))
            .collect();
        f.sort_by(f64::total_cmp);
        f
    }
}

// The primary suspension joins each wheelset only to its own bogie and M is diagonal (assembly above),
// so K_fw, C_fw are zero outside the 5 × 6 blocks (bogie b's rows 5 + 5b …, its wheelsets' columns
// 6b …), K_wf, C_wf outside their transposes and K_ww, C_ww outside the wheelsets' 3 × 3 diagonal
// blocks. The products below take only those blocks, each summed in the column order of nalgebra's
// dense product, so they equal it bit for bit (up to the sign of an exact zero).

/// A q for a free × wheelset block A (K_fw or C_fw).
pub fn fw_mul(a: &Mfw, q: &Vw) -> Vf {
    let mut y = Vf::zeros();
    for b in 0..2 {
        let block = a.fixed_view::<5, 6>(5 + 5 * b, 6 * b) * q.fixed_rows::<6>(6 * b);
        y.fixed_rows_mut::<5>(5 + 5 * b).copy_from(&block);
    }
    y
}

/// A u for a wheelset × free block A (K_wf or C_wf).
pub fn wf_mul(a: &Mwf, u: &Vf) -> Vw {
    let mut y = Vw::zeros();
    for b in 0..2 {
        let block = a.fixed_view::<6, 5>(6 * b, 5 + 5 * b) * u.fixed_rows::<5>(5 + 5 * b);
        y.fixed_rows_mut::<6>(6 * b).copy_from(&block);
    }
    y
}

/// A q for a wheelset × wheelset block A (K_ww or C_ww).
pub fn ww_mul(a: &Mww, q: &Vw) -> Vw {
    let mut y = Vw::zeros();
    for w in 0..4 {
        let block = a.fixed_view::<3, 3>(3 * w, 3 * w) * q.fixed_rows::<3>(3 * w);
        y.fixed_rows_mut::<3>(3 * w).copy_from(&block);
    }
    y
}

/// M x for the diagonal mass matrix M_ff.
pub fn diagonal_mul(m: &Mff, x: &Vf) -> Vf {
    Vf::from_fn(|i, _| m[(i, i)] * x[i])
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::data::{VehicleData, BUNDLED};

    /// The blocks hold every nonzero of the bundled car types' matrices, and the block products equal
    /// the dense ones bit for bit on vectors of mixed signs and magnitudes.
    #[test]
    fn block_products_equal_the_dense_products() {
        let data = VehicleData::parse(BUNDLED, "crh2.toml").unwrap();
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for ct in data.car.values() {
            let km = CarMatrices::assemble(ct, &data.general).unwrap();
            for a in [&km.k_fw, &km.c_fw] {
                let nonzero = a.iter().filter(|v| **v != 0.0).count();
                assert!(
                    nonzero > 0 && nonzero <= 60,
                    "{nonzero} nonzeros in a free × wheelset block"
                );
            }
            for _ in 0..200 {
                let scale = 10f64.powi((next() * 12.0) as i32);
                let q = Vw::from_fn(|_, _| next() * scale);
                let u = Vf::from_fn(|_, _| next() * scale);
                for (a, at) in [(&km.k_fw, &km.k_wf), (&km.c_fw, &km.c_wf)] {
                    assert_eq!(fw_mul(a, &q), a * q);
                    assert_eq!(wf_mul(at, &u), at * u);
                }
                for a in [&km.k_ww, &km.c_ww] {
                    assert_eq!(ww_mul(a, &q), a * q);
                }
                assert_eq!(diagonal_mul(&km.m_ff, &u), km.m_ff * u);
            }
            // Outside the blocks: zero.
            for (i, j) in (0..NF).flat_map(|i| (0..NW).map(move |j| (i, j))) {
                let inside = i >= 5 && (i - 5) / 5 == j / 6;
                if !inside {
                    assert_eq!(
                        (km.k_fw[(i, j)], km.c_fw[(i, j)], km.k_wf[(j, i)], km.c_wf[(j, i)]),
                        (0.0, 0.0, 0.0, 0.0)
                    );
                }
            }
            for (i, j) in (0..NW).flat_map(|i| (0..NW).map(move |j| (i, j))) {
                if i / 3 != j / 3 {
                    assert_eq!((km.k_ww[(i, j)], km.c_ww[(i, j)]), (0.0, 0.0));
                }
            }
            for (i, j) in (0..NF).flat_map(|i| (0..NF).map(move |j| (i, j))) {
                if i != j {
                    assert_eq!(km.m_ff[(i, j)], 0.0);
                }
            }
        }
    }
}
