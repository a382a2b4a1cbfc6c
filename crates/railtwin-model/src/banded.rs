//! Symmetric positive-definite banded matrices with half-bandwidth 3 and their LDL^T factor.
//!
//! The Hermite rail's DOFs are ordered `u1, th1, u2, th2, ...`: an element couples four
//! consecutive DOFs, so every matrix of the rail has half-bandwidth 3.

/// Half-bandwidth of every rail matrix.
pub const BAND: usize = 3;

/// A symmetric banded matrix stored by its lower band: `lower[i][k] = A(i, i - k)`.
#[derive(Debug, Clone, PartialEq)]
pub struct SymBanded {
    pub lower: Vec<[f64; BAND + 1]>,
}

impl SymBanded {
    /// The zero matrix of order `n`.
    pub fn zeros(n: usize) -> Self {
        Self {
            lower: vec![[0.0; BAND + 1]; n],
        }
    }

    /// Order of the matrix.
    pub fn n(&self) -> usize {
        self.lower.len()
    }

    /// `A(i, j)` (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        if i - j > BAND {
            0.0
        } else {
            self.lower[i][i - j]
        }
    }

    /// `A(i, j) += v` (and `A(j, i)`, by symmetry); `|i - j| <= BAND`.
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let (i, j) = if i >= j { (i, j) } else { (j, i) };
        debug_assert!(i - j <= BAND);
        self.lower[i][i - j] += v;
    }

    /// `self + s * other`.
    pub fn plus_scaled(&self, s: f64, other: &SymBanded) -> SymBanded {
        let mut out = self.clone();
        for (o, b) in out.lower.iter_mut().zip(&other.lower) {
            for k in 0..=BAND {
                o[k] += s * b[k];
            }
        }
        out
    }

    /// `y = A x`.
    pub fn mul_vec(&self, x: &[f64], y: &mut [f64]) {
        let n = self.n();
        debug_assert!(x.len() == n && y.len() == n);
        for i in 0..n {
            let row = &self.lower[i];
            let mut s = row[0] * x[i];
            for k in 1..=BAND.min(i) {
                s += row[k] * x[i - k];
            }
            for k in 1..=BAND.min(n - 1 - i) {
                s += self.lower[i + k][k] * x[i + k];
            }
            y[i] = s;
        }
    }

    /// The LDL^T factor; `None` if the matrix is not positive definite.
    pub fn factor(&self) -> Option<BandedLdl> {
        let n = self.n();
        let mut l = vec![[0.0; BAND + 1]; n];
        let mut d = vec![0.0; n];
        for i in 0..n {
            // L(i, j) D(j) = A(i, j) - sum_{p < j} L(i, p) D(p) L(j, p), for j in i-BAND..i
            for k in (1..=BAND.min(i)).rev() {
                let j = i - k;
                let mut s = self.lower[i][k];
                for p in i.saturating_sub(BAND)..j {
                    s -= l[i][i - p] * d[p] * l[j][j - p];
                }
                l[i][k] = s / d[j];
            }
            let mut s = self.lower[i][0];
            for p in i.saturating_sub(BAND)..i {
                s -= l[i][i - p] * l[i][i - p] * d[p];
            }
            if s.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return None;
            }
            d[i] = s;
            l[i][0] = 1.0;
        }
        let inv_d = d.iter().map(|x| 1.0 / x).collect();
        Some(BandedLdl { l, inv_d })
    }
}

/// `A = L D L^T` of a [`SymBanded`] matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct BandedLdl {
    l: Vec<[f64; BAND + 1]>,
    inv_d: Vec<f64>,
}

impl BandedLdl {
    /// Order of the factored matrix.
    pub fn n(&self) -> usize {
        self.l.len()
    }

    /// Solves `A x = b` in place (`b` becomes `x`). No allocation.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let n = self.n();
        debug_assert_eq!(b.len(), n);
        // y := L^{-1} b
        for i in 1..n {
            let row = &self.l[i];
            let mut s = b[i];
            for k in 1..=BAND.min(i) {
                s -= row[k] * b[i - k];
            }
            b[i] = s;
        }
        // z := D^{-1} y ; x := L^{-T} z
        for i in (0..n).rev() {
            let mut s = b[i] * self.inv_d[i];
            for k in 1..=BAND.min(n - 1 - i) {
                s -= self.l[i + k][k] * b[i + k];
            }
            b[i] = s;
        }
    }
}
