//! Cholesky factorisation A = L·Lᵀ of a symmetric positive definite banded matrix, stored by its
//! envelope (profile, "skyline"): row i of L keeps only the columns from the first nonzero of row i
//! of A to the diagonal. Fill-in never reaches left of that column, so the skipped entries are exact
//! zeros and the factor and solves equal the full-band ones, at a work of the envelope's size.

use serde::{Deserialize, Serialize};

use crate::banded::{NotPositiveDefinite, SymBand};

/// The unrolling of the solves' inner loops (rows are padded to a multiple of it).
const LANES: usize = 4;

/// A Cholesky factor L in envelope storage.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct EnvelopeCholesky {
    /// Row i of L holds columns `first[i] ..= i`.
    first: Vec<usize>,
    /// Row i's entries are `data[start[i] .. start[i + 1]]`, the diagonal last.
    start: Vec<usize>,
    data: Vec<f64>,
    /// 1/L_ii: the solves multiply by it (a division's latency sits on their critical path).
    inv_diag: Vec<f64>,
}

impl EnvelopeCholesky {
    /// Factorise `a` (Cholesky–Crout by rows within the envelope).
    pub fn factor(a: &SymBand) -> Result<Self, NotPositiveDefinite> {
        let n = a.n();
        let mut first = Vec::with_capacity(n);
        let mut start = Vec::with_capacity(n + 1);
        let mut data = Vec::new();
        start.push(0);
        for i in 0..n {
            let (j0, row) = a.lower_row(i);
            let lead = row[..row.len() - 1].iter().take_while(|v| **v == 0.0).count();
            // Rows padded with (exact) zeros to a multiple of LANES left of the diagonal where the
            // band allows: the solves' inner loops then run without a remainder.
            let off = (i - j0 - lead).next_multiple_of(LANES).min(i - j0);
            first.push(i - off);
            data.extend_from_slice(&row[row.len() - 1 - off..]);
            start.push(data.len());
        }
        let mut l = EnvelopeCholesky {
            first,
            start,
            data,
            inv_diag: Vec::with_capacity(n),
        };
        for i in 0..n {
            l.factor_row(i)?;
            l.inv_diag.push(1.0 / l.data[l.start[i + 1] - 1]);
        }
        Ok(l)
    }

    /// Row i of L: L_ij = (A_ij − Σ_k L_ik·L_jk)/L_jj for j < i, L_ii = √(A_ii − Σ_k L_ik²).
    fn factor_row(&mut self, i: usize) -> Result<(), NotPositiveDefinite> {
        let (fi, si) = (self.first[i], self.start[i]);
        for j in fi..=i {
            let (fj, sj) = (self.first[j], self.start[j]);
            let k0 = fi.max(fj);
            let mut s = self.data[si + j - fi];
            let (ri, rj) = (si + k0 - fi, sj + k0 - fj);
            for k in 0..(j - k0) {
                s -= self.data[ri + k] * self.data[rj + k];
            }
            if i == j {
                if !(s > 0.0 && s.is_finite()) {
                    return Err(NotPositiveDefinite { row: i, pivot: s });
                }
                self.data[si + i - fi] = s.sqrt();
            } else {
                self.data[si + j - fi] = s / self.data[self.start[j + 1] - 1];
            }
        }
        Ok(())
    }

    /// Order n.
    pub fn n(&self) -> usize {
        self.first.len()
    }

    /// Stored entries of L (the envelope with the diagonal).
    pub fn stored(&self) -> usize {
        self.data.len()
    }

    /// Solve A·x = f in place (x overwrites f): L·y = f, then Lᵀ·x = y.
    pub fn solve_in_place(&self, f: &mut [f64]) {
        let n = self.n();
        let f = &mut f[..n];
        for i in 0..n {
            let (y, fi) = f.split_at_mut(i);
            // y_i = (f_i − Σ_j L_ij·y_j)/L_ii over row i's stored columns.
            fi[0] = sub_dot(fi[0], self.off_diagonal(i), &y[self.first[i]..]) * self.inv_diag[i];
        }
        for i in (0..n).rev() {
            let (y, fi) = f.split_at_mut(i);
            // x_i = y_i/L_ii, then y_j −= L_ij·x_i (column i of Lᵀ).
            let xi = fi[0] * self.inv_diag[i];
            fi[0] = xi;
            for (y, r) in y[self.first[i]..].iter_mut().zip(self.off_diagonal(i)) {
                *y -= r * xi;
            }
        }
    }

    /// Row i of L left of the diagonal (columns `first[i] .. i`).
    #[inline(always)]
    fn off_diagonal(&self, i: usize) -> &[f64] {
        &self.data[self.start[i]..self.start[i + 1] - 1]
    }
}

/// s − Σ r_k·y_k, subtracted in order of k (the sequential sum, in blocks of [`LANES`]).
#[inline(always)]
fn sub_dot(mut s: f64, r: &[f64], y: &[f64]) -> f64 {
    let (r_blocks, r_rest) = r.as_chunks::<LANES>();
    let (y_blocks, y_rest) = y.as_chunks::<LANES>();
    for (r, y) in r_blocks.iter().zip(y_blocks) {
        for k in 0..LANES {
            s -= r[k] * y[k];
        }
    }
    for (r, y) in r_rest.iter().zip(y_rest) {
        s -= r * y;
    }
    s
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// The full-band Cholesky factor (every stored band entry, zeros included): the reference.
    fn band_factor(a: &SymBand) -> nalgebra::DMatrix<f64> {
        let (n, b) = (a.n(), a.bandwidth());
        let mut l = nalgebra::DMatrix::<f64>::zeros(n, n);
        for i in 0..n {
            let j0 = i.saturating_sub(b);
            for j in j0..=i {
                let mut s = a.get(i, j);
                for k in j0.max(j.saturating_sub(b))..j {
                    s -= l[(i, k)] * l[(j, k)];
                }
                l[(i, j)] = if i == j { s.sqrt() } else { s / l[(j, j)] };
            }
        }
        l
    }

    /// Forward and back substitution with the full band of `l`, dividing by the diagonal or (the
    /// envelope's operations) multiplying by its reciprocal.
    fn band_solve(l: &nalgebra::DMatrix<f64>, b: usize, f: &mut [f64], reciprocal: bool) {
        let n = f.len();
        let pivot = |s: f64, d: f64| if reciprocal { s * (1.0 / d) } else { s / d };
        for i in 0..n {
            let mut s = f[i];
            for j in i.saturating_sub(b)..i {
                s -= l[(i, j)] * f[j];
            }
            f[i] = pivot(s, l[(i, i)]);
        }
        for i in (0..n).rev() {
            let xi = pivot(f[i], l[(i, i)]);
            f[i] = xi;
            for j in i.saturating_sub(b)..i {
                f[j] -= l[(i, j)] * xi;
            }
        }
    }

    /// A matrix whose rows start at varying columns inside a band of 7, like a threaded FE model.
    fn ragged(n: usize) -> SymBand {
        let b = 7;
        let mut a = SymBand::zeros(n, b);
        for i in 0..n {
            a.add(i, i, 20.0 + (i as f64 * 0.7).sin());
            let reach = (i * 5 + 3) % (b + 1);
            for j in i.saturating_sub(reach)..i {
                if (i + 2 * j) % 5 != 0 {
                    a.add(i, j, ((i * 13 + j * 7) as f64).cos());
                }
            }
        }
        a
    }

    #[test]
    fn the_envelope_is_smaller_than_the_band_factors_bit_for_bit_and_solves_as_the_band_does() {
        let a = ragged(60);
        let l = EnvelopeCholesky::factor(&a).unwrap();
        assert!(l.stored() < 60 * 8 * 3 / 4, "envelope {} entries", l.stored());
        let full = band_factor(&a);
        for i in 0..60 {
            for j in 0..=i {
                let stored = if j >= l.first[i] {
                    l.data[l.start[i] + j - l.first[i]]
                } else {
                    0.0
                };
                assert_eq!(stored, full[(i, j)], "L[{i},{j}]");
            }
        }
        let f: Vec<f64> = (0..60).map(|i| (i as f64 * 1.1).cos() - 0.2).collect();
        let (mut x, mut want) = (f.clone(), f.clone());
        l.solve_in_place(&mut x);
        band_solve(&full, a.bandwidth(), &mut want, false);
        // The same operations over the full band (its extra entries exact zeros): the same bits.
        let mut same = f.clone();
        band_solve(&full, a.bandwidth(), &mut same, true);
        assert_eq!(x, same);
        // Multiplying by 1/L_ii instead of dividing rounds differently: a few ulps of the largest x.
        let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (xi, wi) in x.iter().zip(&want) {
            assert!((xi - wi).abs() <= 1e-14 * scale, "{xi} vs {wi}");
        }
        let mut back = vec![0.0; 60];
        a.mul_vec(&x, &mut back);
        for (r, fi) in back.iter().zip(&f) {
            assert!((r - fi).abs() < 1e-12, "residual {r} vs {fi}");
        }
    }

    #[test]
    fn a_not_positive_definite_row_is_reported_at_its_row() {
        let mut a = ragged(10);
        a.add(6, 6, -40.0);
        let e = EnvelopeCholesky::factor(&a).unwrap_err();
        assert_eq!(e.row, 6);
        assert!(e.pivot < 0.0);
    }
}
