//! Symmetric banded matrices (lower band stored row by row), their products and their Cholesky
//! factorisation A = L·Lᵀ (stored by envelope, [`crate::envelope`]).

use serde::{Deserialize, Serialize};

use crate::envelope::EnvelopeCholesky;

/// A symmetric n×n matrix with A[i][j] = 0 for |i − j| > b; row i stores columns i−b … i.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SymBand {
    n: usize,
    b: usize,
    data: Vec<f64>,
}

/// Why a Cholesky factorisation failed.
#[derive(Clone, Debug, PartialEq)]
pub struct NotPositiveDefinite {
    /// The 0-based row whose pivot was not positive.
    pub row: usize,
    /// The pivot value found.
    pub pivot: f64,
}

impl std::fmt::Display for NotPositiveDefinite {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "matrix is not positive definite: pivot {} at row {} (1-based) — a mechanism, an unsupported rigid-body mode or a non-positive mass/stiffness",
            self.pivot,
            self.row + 1
        )
    }
}

impl SymBand {
    /// A zero matrix of order `n` and half-bandwidth `b`.
    pub fn zeros(n: usize, b: usize) -> Self {
        let b = b.min(n.saturating_sub(1));
        Self {
            n,
            b,
            data: vec![0.0; n * (b + 1)],
        }
    }

    /// Order n.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Half-bandwidth b.
    pub fn bandwidth(&self) -> usize {
        self.b
    }

    #[inline]
    fn idx(&self, i: usize, j: usize) -> usize {
        // Row i holds columns i−b … i at offsets 0 … b.
        i * (self.b + 1) + self.b + j - i
    }

    /// A[i][j] (0 outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i - j > self.b {
            0.0
        } else {
            self.data[self.idx(i, j)]
        }
    }

    /// A[i][j] += value (and its mirror); `false` if (i, j) lies outside the band.
    pub fn add(&mut self, i: usize, j: usize, value: f64) -> bool {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i - j > self.b {
            return false;
        }
        let k = self.idx(i, j);
        self.data[k] += value;
        true
    }

    /// a·self + c·other (same order and bandwidth).
    pub fn combine(&self, a: f64, other: &SymBand, c: f64) -> Option<SymBand> {
        if self.n != other.n || self.b != other.b {
            return None;
        }
        let data = self
            .data
            .iter()
            .zip(&other.data)
            .map(|(x, y)| a * x + c * y)
            .collect();
        Some(SymBand {
            n: self.n,
            b: self.b,
            data,
        })
    }

    /// y = A·x.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let (n, b) = (self.n, self.b);
        y[..n].iter_mut().for_each(|v| *v = 0.0);
        for i in 0..n {
            let j0 = i.saturating_sub(b);
            let row = &self.data[self.idx(i, j0)..=self.idx(i, i)];
            let (off, diag) = row.split_at(row.len() - 1);
            let xi = x[i];
            let (ys, yi) = y[j0..=i].split_at_mut(i - j0);
            let mut s = 0.0;
            for ((r, xj), yj) in off.iter().zip(&x[j0..i]).zip(ys.iter_mut()) {
                s += r * xj;
                *yj += r * xi;
            }
            yi[0] += s + diag[0] * xi;
        }
    }

    /// The Cholesky factor L (A = L·Lᵀ), stored by the envelope of A.
    pub fn cholesky(&self) -> Result<EnvelopeCholesky, NotPositiveDefinite> {
        EnvelopeCholesky::factor(self)
    }

    /// Row i's stored part: the first column j0 = max(0, i − b) and the entries j0 … i.
    pub fn lower_row(&self, i: usize) -> (usize, &[f64]) {
        let j0 = i.saturating_sub(self.b);
        (j0, &self.data[self.idx(i, j0)..=self.idx(i, i)])
    }

    /// The dense copy (for eigen-solutions and tests).
    pub fn to_dense(&self) -> nalgebra::DMatrix<f64> {
        nalgebra::DMatrix::from_fn(self.n, self.n, |i, j| self.get(i, j))
    }
}

/// The nonzeros of a [`SymBand`] row by row (columns below the diagonal, then the diagonal): the
/// same product as [`SymBand::mul_vec`], in the same order, without the band's stored zeros.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SparseSym {
    /// Row i's off-diagonal entries are `cols/vals[start[i]..start[i + 1]]`, columns increasing.
    start: Vec<usize>,
    cols: Vec<u32>,
    vals: Vec<f64>,
    diag: Vec<f64>,
}

impl SparseSym {
    /// The nonzeros of `a`.
    pub fn from_band(a: &SymBand) -> Self {
        let (n, b) = (a.n, a.b);
        let mut m = SparseSym {
            start: Vec::with_capacity(n + 1),
            cols: Vec::new(),
            vals: Vec::new(),
            diag: Vec::with_capacity(n),
        };
        m.start.push(0);
        for i in 0..n {
            for j in i.saturating_sub(b)..i {
                let v = a.data[a.idx(i, j)];
                if v != 0.0 {
                    m.cols.push(j as u32);
                    m.vals.push(v);
                }
            }
            m.start.push(m.cols.len());
            m.diag.push(a.data[a.idx(i, i)]);
        }
        m
    }

    /// Stored off-diagonal nonzeros (of the lower triangle).
    pub fn nonzeros(&self) -> usize {
        self.vals.len()
    }

    /// y = A·x, equal to [`SymBand::mul_vec`] (the skipped terms are exact zeros).
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let n = self.diag.len();
        y[..n].iter_mut().for_each(|v| *v = 0.0);
        for i in 0..n {
            let (a, b) = (self.start[i], self.start[i + 1]);
            let xi = x[i];
            let mut s = 0.0;
            for (&j, &r) in self.cols[a..b].iter().zip(&self.vals[a..b]) {
                let j = j as usize;
                s += r * x[j];
                y[j] += r * xi;
            }
            y[i] += s + self.diag[i] * xi;
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn factor_and_solve_match_dense() {
        let (n, b) = (9, 3);
        let mut a = SymBand::zeros(n, b);
        for i in 0..n {
            a.add(i, i, 10.0 + i as f64);
            for j in i.saturating_sub(b)..i {
                a.add(i, j, 1.0 / (1.0 + (i + j) as f64));
            }
        }
        let x: Vec<f64> = (0..n).map(|i| (i as f64).sin() + 0.3).collect();
        let mut f = vec![0.0; n];
        a.mul_vec(&x, &mut f);
        let dense = a.to_dense() * nalgebra::DVector::from_vec(x.clone());
        for i in 0..n {
            assert!((dense[i] - f[i]).abs() < 1e-12);
        }
        a.cholesky().unwrap().solve_in_place(&mut f);
        for i in 0..n {
            assert!((f[i] - x[i]).abs() < 1e-12, "{i}: {} vs {}", f[i], x[i]);
        }
    }

    #[test]
    fn the_sparse_product_equals_the_band_product_bit_for_bit() {
        let (n, b) = (40, 9);
        let mut a = SymBand::zeros(n, b);
        for i in 0..n {
            a.add(i, i, 10.0 + i as f64);
            for j in i.saturating_sub(b)..i {
                if (i * 7 + j * 3) % 4 != 0 {
                    a.add(i, j, ((i * 31 + j * 17) as f64).sin());
                }
            }
        }
        let sp = SparseSym::from_band(&a);
        assert!(sp.nonzeros() < n * b);
        let x: Vec<f64> = (0..n).map(|i| (i as f64 * 0.7).cos() - 0.2).collect();
        let (mut y1, mut y2) = (vec![1.0; n], vec![2.0; n]);
        a.mul_vec(&x, &mut y1);
        sp.mul_vec(&x, &mut y2);
        assert_eq!(y1, y2);
    }

    #[test]
    fn indefinite_matrix_is_reported() {
        let mut a = SymBand::zeros(2, 1);
        a.add(0, 0, 1.0);
        a.add(1, 0, 2.0);
        a.add(1, 1, 1.0);
        assert_eq!(a.cholesky().unwrap_err().row, 1);
    }

    fn spd(n: usize, b: usize) -> SymBand {
        let mut a = SymBand::zeros(n, b);
        for i in 0..n {
            a.add(i, i, 4.0 * (b as f64 + 1.0) + (i as f64 * 0.3).sin());
            for j in i.saturating_sub(b)..i {
                a.add(i, j, ((i * 13 + j * 5) as f64).cos());
            }
        }
        a
    }

    /// Solve against nalgebra's dense LU (an independent solver) for several bandwidths, including
    /// the diagonal (b = 0) and a band wider than the matrix (clipped to n − 1).
    #[test]
    fn solve_matches_an_independent_dense_solver() {
        for (n, b) in [(12, 0), (12, 1), (15, 4), (6, 20)] {
            let a = spd(n, b);
            assert_eq!(a.bandwidth(), b.min(n - 1));
            assert_eq!(a.n(), n);
            let f: Vec<f64> = (0..n).map(|i| (i as f64 * 1.3).cos() + 0.1 * i as f64).collect();
            let want = a
                .to_dense()
                .lu()
                .solve(&nalgebra::DVector::from_vec(f.clone()))
                .unwrap();
            let mut x = f.clone();
            a.cholesky().unwrap().solve_in_place(&mut x);
            for i in 0..n {
                assert!(
                    (x[i] - want[i]).abs() < 1e-12 * want.amax(),
                    "n {n} b {b} row {i}: {} vs {}",
                    x[i],
                    want[i]
                );
            }
        }
    }

    #[test]
    fn entries_outside_the_band_are_zero_and_refused() {
        let mut a = SymBand::zeros(5, 1);
        assert!(a.add(2, 1, 3.0));
        assert!(a.add(1, 2, 0.5), "the mirror is the same entry");
        assert_eq!((a.get(2, 1), a.get(1, 2)), (3.5, 3.5));
        assert!(!a.add(3, 0, 1.0) && !a.add(0, 3, 1.0));
        assert_eq!(a.get(3, 0), 0.0);
        assert_eq!(a.get(0, 4), 0.0);
        let d = a.to_dense();
        assert_eq!((d[(2, 1)], d[(1, 2)], d[(3, 0)]), (3.5, 3.5, 0.0));
    }

    #[test]
    fn combine_is_the_linear_combination_entry_by_entry() {
        let (k, m) = (spd(8, 2), {
            let mut m = SymBand::zeros(8, 2);
            for i in 0..8 {
                m.add(i, i, 2.0 + i as f64);
                if i > 0 {
                    m.add(i, i - 1, 0.5);
                }
            }
            m
        });
        let c = k.combine(1.5, &m, -0.25).unwrap();
        for i in 0..8 {
            for j in 0..8 {
                let want = 1.5 * k.get(i, j) - 0.25 * m.get(i, j);
                assert!((c.get(i, j) - want).abs() < 1e-15, "{i},{j}");
            }
        }
        assert!(k.combine(1.0, &SymBand::zeros(8, 3), 1.0).is_none());
        assert!(k.combine(1.0, &SymBand::zeros(7, 2), 1.0).is_none());
    }

    #[test]
    fn the_failing_pivot_is_reported_with_its_value() {
        // [1 2; 2 1]: second pivot 1 − 2²/1 = −3 (hand elimination).
        let mut a = SymBand::zeros(2, 1);
        a.add(0, 0, 1.0);
        a.add(1, 0, 2.0);
        a.add(1, 1, 1.0);
        let e = a.cholesky().unwrap_err();
        assert_eq!((e.row, e.pivot), (1, -3.0));
        assert!(e.to_string().contains("row 2"), "{e}");
        // A zero pivot is refused too (a massless DOF), and so is NaN.
        assert_eq!(SymBand::zeros(3, 1).cholesky().unwrap_err().row, 0);
        let mut nan = SymBand::zeros(1, 0);
        nan.add(0, 0, f64::NAN);
        assert!(nan.cholesky().is_err());
    }

    #[test]
    fn the_sparse_form_keeps_exactly_the_nonzeros() {
        // Band 2 of order 5 with off-diagonal nonzeros at (1,0), (2,1), (4,3) and a stored zero at (4,2).
        let mut a = SymBand::zeros(5, 2);
        for (i, j, v) in [
            (0, 0, 4.0),
            (1, 1, 5.0),
            (2, 2, 6.0),
            (3, 3, 7.0),
            (4, 4, 8.0),
            (1, 0, 1.0),
            (2, 1, -2.0),
            (4, 3, 0.5),
        ] {
            a.add(i, j, v);
        }
        let sp = SparseSym::from_band(&a);
        assert_eq!(sp.nonzeros(), 3);
        let x = [1.0, -1.0, 2.0, 0.5, 3.0];
        let mut y = [9.0; 5];
        sp.mul_vec(&x, &mut y);
        // By hand: row 0 = 4·1 + 1·(−1); row 1 = 1·1 + 5·(−1) − 2·2; row 2 = −2·(−1) + 6·2;
        // row 3 = 7·0.5 + 0.5·3; row 4 = 0.5·0.5 + 8·3.
        assert_eq!(y, [3.0, -8.0, 14.0, 5.0, 24.25]);
    }
}
