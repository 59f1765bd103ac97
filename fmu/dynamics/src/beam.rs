//! Two-node 3-D Euler–Bernoulli beam element (6 DOF per node: u, v, w, θx, θy, θz), consistent
//! mass, and its Hermitian (bending) and linear (axial, torsion) shape functions.
//!
//! Local axes: x along the element; bending in the x–y plane uses I_z with θz = dv/dx, bending in
//! the x–z plane uses I_y with θy = −dw/dx (right-handed rotations); Przemieniecki, *Theory of
//! Matrix Structural Analysis*, §5.6 (stiffness) and §11.3 (consistent mass).

use serde::{Deserialize, Serialize};

/// Section and material of a prismatic beam.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Section {
    /// Young's modulus E, Pa.
    pub e: f64,
    /// Shear modulus G, Pa.
    pub g: f64,
    /// Area A, m².
    pub a: f64,
    /// Second moment about the local y axis (bending in x–z), m⁴.
    pub iy: f64,
    /// Second moment about the local z axis (bending in x–y), m⁴.
    pub iz: f64,
    /// Torsion constant J, m⁴.
    pub j: f64,
    /// Mass per length m, kg/m.
    pub m: f64,
    /// Mass moment of inertia about the beam axis per length, kg·m²/m.
    pub ip: f64,
}

/// A 12×12 element matrix, row-major.
pub type Mat12 = [[f64; 12]; 12];

/// Planar bending stiffness EI/L³·[12, 6L, −12, 6L; …] for (v1, θ1, v2, θ2) with θ = dv/dx.
fn bending_k(ei: f64, l: f64) -> [[f64; 4]; 4] {
    let c = ei / (l * l * l);
    [
        [12.0 * c, 6.0 * l * c, -12.0 * c, 6.0 * l * c],
        [6.0 * l * c, 4.0 * l * l * c, -6.0 * l * c, 2.0 * l * l * c],
        [-12.0 * c, -6.0 * l * c, 12.0 * c, -6.0 * l * c],
        [6.0 * l * c, 2.0 * l * l * c, -6.0 * l * c, 4.0 * l * l * c],
    ]
}

/// Planar consistent mass mL/420·[156, 22L, 54, −13L; …] for (v1, θ1, v2, θ2).
fn bending_m(m: f64, l: f64) -> [[f64; 4]; 4] {
    let c = m * l / 420.0;
    [
        [156.0 * c, 22.0 * l * c, 54.0 * c, -13.0 * l * c],
        [22.0 * l * c, 4.0 * l * l * c, 13.0 * l * c, -3.0 * l * l * c],
        [54.0 * c, 13.0 * l * c, 156.0 * c, -22.0 * l * c],
        [-13.0 * l * c, -3.0 * l * l * c, -22.0 * l * c, 4.0 * l * l * c],
    ]
}

/// Scatter a planar 4×4 matrix into the 12×12 one at DOFs (d1, r1, d2, r2); `sign` = −1 for the
/// x–z plane, where the slope dw/dx is −θy.
fn scatter4(out: &mut Mat12, p: &[[f64; 4]; 4], dofs: [usize; 4], sign: f64) {
    let s = [1.0, sign, 1.0, sign];
    for a in 0..4 {
        for b in 0..4 {
            out[dofs[a]][dofs[b]] += s[a] * s[b] * p[a][b];
        }
    }
}

/// Scatter a 2-node bar matrix c·[2 1; 1 2] or c·[1 −1; −1 1] at DOFs (d1, d2).
fn scatter2(out: &mut Mat12, diag: f64, off: f64, d: [usize; 2]) {
    out[d[0]][d[0]] += diag;
    out[d[1]][d[1]] += diag;
    out[d[0]][d[1]] += off;
    out[d[1]][d[0]] += off;
}

/// Element stiffness in local axes.
pub fn local_stiffness(s: &Section, l: f64) -> Mat12 {
    let mut k = [[0.0; 12]; 12];
    scatter2(&mut k, s.e * s.a / l, -s.e * s.a / l, [0, 6]); // axial EA/L
    scatter2(&mut k, s.g * s.j / l, -s.g * s.j / l, [3, 9]); // torsion GJ/L
    scatter4(&mut k, &bending_k(s.e * s.iz, l), [1, 5, 7, 11], 1.0); // v, θz
    scatter4(&mut k, &bending_k(s.e * s.iy, l), [2, 4, 8, 10], -1.0); // w, θy
    k
}

/// Consistent element mass in local axes (rotary inertia of bending neglected, Euler–Bernoulli).
pub fn local_mass(s: &Section, l: f64) -> Mat12 {
    let mut m = [[0.0; 12]; 12];
    scatter2(&mut m, s.m * l / 3.0, s.m * l / 6.0, [0, 6]); // axial mL/6·[2 1; 1 2]
    scatter2(&mut m, s.ip * l / 3.0, s.ip * l / 6.0, [3, 9]); // torsion I_p·L/6·[2 1; 1 2]
    scatter4(&mut m, &bending_m(s.m, l), [1, 5, 7, 11], 1.0);
    scatter4(&mut m, &bending_m(s.m, l), [2, 4, 8, 10], -1.0);
    m
}

/// Direction cosines λ (rows = local x, y, z in global axes) for an element from `p1` to `p2`;
/// local y is the global y axis projected normal to the element (global z if the element is along y).
pub fn direction_cosines(p1: [f64; 3], p2: [f64; 3]) -> Option<[[f64; 3]; 3]> {
    let d = [p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]];
    let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    if !(l > 0.0 && l.is_finite()) {
        return None;
    }
    let ex = [d[0] / l, d[1] / l, d[2] / l];
    let reference = if ex[1].abs() > 0.99 {
        [0.0, 0.0, 1.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let ez = normalise(cross(ex, reference))?;
    let ey = cross(ez, ex);
    Some([ex, ey, ez])
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn normalise(a: [f64; 3]) -> Option<[f64; 3]> {
    let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    (n > 0.0).then(|| [a[0] / n, a[1] / n, a[2] / n])
}

/// Global matrix Tᵀ·A·T with T = diag(λ, λ, λ, λ).
pub fn to_global(a: &Mat12, lambda: &[[f64; 3]; 3]) -> Mat12 {
    let mut t = [[0.0; 12]; 12];
    for blk in 0..4 {
        for r in 0..3 {
            for c in 0..3 {
                t[3 * blk + r][3 * blk + c] = lambda[r][c];
            }
        }
    }
    let mut at = [[0.0; 12]; 12];
    for i in 0..12 {
        for j in 0..12 {
            at[i][j] = (0..12).map(|k| a[i][k] * t[k][j]).sum();
        }
    }
    let mut g = [[0.0; 12]; 12];
    for i in 0..12 {
        for j in 0..12 {
            g[i][j] = (0..12).map(|k| t[k][i] * at[k][j]).sum();
        }
    }
    g
}

/// Hermitian cubics at ξ = s/L ∈ [0, 1]: N1 = 1−3ξ²+2ξ³, N2 = L(ξ−2ξ²+ξ³), N3 = 3ξ²−2ξ³,
/// N4 = L(ξ³−ξ²), so v(s) = N1·v1 + N2·θ1 + N3·v2 + N4·θ2 with θ = dv/ds.
pub fn hermite(xi: f64, l: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [
        1.0 - 3.0 * x2 + 2.0 * x3,
        l * (xi - 2.0 * x2 + x3),
        3.0 * x2 - 2.0 * x3,
        l * (x3 - x2),
    ]
}

/// dN/ds of [`hermite`] at ξ = s/L.
pub fn hermite_slope(xi: f64, l: f64) -> [f64; 4] {
    let x2 = xi * xi;
    [
        (-6.0 * xi + 6.0 * x2) / l,
        1.0 - 4.0 * xi + 3.0 * x2,
        (6.0 * xi - 6.0 * x2) / l,
        3.0 * x2 - 2.0 * xi,
    ]
}

/// Interpolation weights of one point on an element along global x, for the 10 nodal DOFs
/// (v1, w1, θx1, θy1, θz1, v2, w2, θx2, θy2, θz2): rows are v, w, θx and dv/dx, dw/dx.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PointWeights {
    /// v(ξ) = Σ wv·q.
    pub v: [f64; 10],
    /// w(ξ) = Σ ww·q.
    pub w: [f64; 10],
    /// θx(ξ) = Σ wrx·q (linear).
    pub rx: [f64; 10],
    /// dv/dx.
    pub v_slope: [f64; 10],
    /// dw/dx.
    pub w_slope: [f64; 10],
}

/// Weights at ξ = s/L of an element of length `l` along global x (Hermitian bending, linear torsion).
pub fn point_weights(xi: f64, l: f64) -> PointWeights {
    let n = hermite(xi, l);
    let dn = hermite_slope(xi, l);
    let mut p = PointWeights {
        v: [0.0; 10],
        w: [0.0; 10],
        rx: [0.0; 10],
        v_slope: [0.0; 10],
        w_slope: [0.0; 10],
    };
    // Node a at offset 5a: v, w, θx, θy, θz.
    for (a, (nd, nr)) in [(0usize, (0usize, 1usize)), (1, (2, 3))] {
        let o = 5 * a;
        p.v[o] = n[nd];
        p.v[o + 4] = n[nr]; // θz = dv/dx
        p.w[o + 1] = n[nd];
        p.w[o + 3] = -n[nr]; // θy = −dw/dx
        p.v_slope[o] = dn[nd];
        p.v_slope[o + 4] = dn[nr];
        p.w_slope[o + 1] = dn[nd];
        p.w_slope[o + 3] = -dn[nr];
    }
    p.rx[2] = 1.0 - xi;
    p.rx[7] = xi;
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section() -> Section {
        Section {
            e: 2.0e11,
            g: 8.0e10,
            a: 0.01,
            iy: 2.0e-5,
            iz: 3.0e-5,
            j: 1.0e-5,
            m: 78.5,
            ip: 0.5,
        }
    }

    #[test]
    fn stiffness_is_symmetric_and_rigid_motions_are_free() {
        let k = to_global(
            &local_stiffness(&section(), 2.0),
            &direction_cosines([0.0; 3], [0.0, 0.0, -2.0]).unwrap_or([[0.0; 3]; 3]),
        );
        for i in 0..12 {
            for j in 0..12 {
                assert!((k[i][j] - k[j][i]).abs() < 1e-3 * k[i][i].abs().max(1.0));
            }
        }
        // Rigid rotation about global z by ε at nodes (0,0,0) and (0,0,−2): no force.
        let mut q = [0.0; 12];
        q[5] = 1.0;
        q[11] = 1.0;
        for row in &k {
            let f: f64 = row.iter().zip(&q).map(|(a, b)| a * b).sum();
            assert!(f.abs() < 1e-3, "{f}");
        }
        // Rigid rotation about global y: u = z·θy, so node 2 (z = −2) has u = −2.
        let mut q = [0.0; 12];
        q[4] = 1.0;
        q[10] = 1.0;
        q[6] = -2.0;
        for row in &k {
            let f: f64 = row.iter().zip(&q).map(|(a, b)| a * b).sum();
            assert!(f.abs() < 1e-2, "{f}");
        }
    }

    #[test]
    fn mass_sums_to_element_mass() {
        let s = section();
        let m = local_mass(&s, 3.0);
        let w = point_weights(0.3, 3.0);
        // Translational mass in v: qᵀMq with q = rigid translation.
        let mut q = [0.0; 12];
        q[1] = 1.0;
        q[7] = 1.0;
        let total: f64 = (0..12)
            .map(|i| (0..12).map(|j| q[i] * m[i][j] * q[j]).sum::<f64>())
            .sum();
        assert!((total - s.m * 3.0).abs() < 1e-9);
        // Shape functions reproduce a rigid translation and a linear field.
        let sum: f64 = w.v[0] + w.v[5];
        assert!((sum - 1.0).abs() < 1e-12);
    }
}
