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
        assert!(x.len() == n && y.len() == n, "mul_vec: length mismatch");
        // y_i = sum_k A(i, i-k) x_{i-k} + sum_k A(i+k, i) x_{i+k}
        for (i, (yi, row)) in y.iter_mut().zip(&self.lower).enumerate() {
            let mut s = row[0] * x[i];
            if i >= BAND && i + BAND < n {
                let w = &x[i - BAND..=i + BAND];
                let below = &self.lower[i + 1..=i + BAND];
                s += row[1] * w[2] + row[2] * w[1] + row[3] * w[0];
                s += below[0][1] * w[4] + below[1][2] * w[5] + below[2][3] * w[6];
            } else {
                for k in 1..=BAND.min(i) {
                    s += row[k] * x[i - k];
                }
                for k in 1..=BAND.min(n - 1 - i) {
                    s += self.lower[i + k][k] * x[i + k];
                }
            }
            *yi = s;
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
        let col = |k: usize| l.iter().map(|r| r[k]).collect::<Vec<f64>>();
        let mut l_below = [col(1), col(2), col(3)];
        for (k, lk) in l_below.iter_mut().enumerate() {
            // zero the entries that point above the first row
            for v in lk.iter_mut().take(k + 1) {
                *v = 0.0;
            }
        }
        // The same entries indexed by column: u[k - 1][i] = L(i + k, i) (zero past the end).
        let mut l_right = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        for (k, lk) in l_below.iter().enumerate() {
            for i in 0..n.saturating_sub(k + 1) {
                l_right[k][i] = lk[i + k + 1];
            }
        }
        let inv_d = d.iter().map(|x| 1.0 / x).collect();
        Some(BandedLdl {
            l: l_below,
            u: l_right,
            inv_d,
        })
    }
}

/// `A = L D L^T` of a [`SymBanded`] matrix, stored by sub-diagonals:
/// `l[k - 1][i] = L(i, i - k)` (zero where `i < k`).
#[derive(Debug, Clone, PartialEq)]
pub struct BandedLdl {
    l: [Vec<f64>; BAND],
    /// `u[k - 1][i] = L(i + k, i)` (zero where `i + k >= n`).
    u: [Vec<f64>; BAND],
    inv_d: Vec<f64>,
}

impl BandedLdl {
    /// Order of the factored matrix.
    pub fn n(&self) -> usize {
        self.inv_d.len()
    }

    /// Solves `A x = b` in place (`b` becomes `x`). No allocation.
    ///
    /// Both sweeps are recurrences; the three previous values are kept in registers and the
    /// term of the nearest one is subtracted last, so that only one multiply-subtract per row
    /// lies on the critical path.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        assert_eq!(b.len(), self.n(), "solve_in_place: length mismatch");
        let [l1, l2, l3] = &self.l;
        // y := L^{-1} b :  y_i = b_i - L(i,i-3) y_{i-3} - L(i,i-2) y_{i-2} - L(i,i-1) y_{i-1}
        let (mut y1, mut y2, mut y3) = (0.0, 0.0, 0.0);
        for (((bi, a1), a2), a3) in b.iter_mut().zip(l1).zip(l2).zip(l3) {
            let t = *bi - a3 * y3 - a2 * y2;
            let y = t - a1 * y1;
            *bi = y;
            (y3, y2, y1) = (y2, y1, y);
        }
        // x := L^{-T} D^{-1} y :  x_i = y_i / D_i - L(i+1,i) x_{i+1} - L(i+2,i) x_{i+2} - L(i+3,i) x_{i+3}
        let [u1, u2, u3] = &self.u;
        let (mut x1, mut x2, mut x3) = (0.0, 0.0, 0.0);
        let rows = b.iter_mut().zip(&self.inv_d).zip(u1).zip(u2).zip(u3);
        for ((((bi, di), c1), c2), c3) in rows.rev() {
            let t = *bi * di - c3 * x3 - c2 * x2;
            let x = t - c1 * x1;
            *bi = x;
            (x3, x2, x1) = (x2, x1, x);
        }
    }
}

impl BandedLdl {
    /// Solves `A X = B` in place for `m` right-hand sides at once (`B` becomes `X`).
    ///
    /// `b` holds the `n x m` matrix row by row (`b[i * m + p]` = row `i`, column `p`), so each
    /// row operation runs over `m` contiguous values. Used by the forward sensitivities, which
    /// carry one column per parameter.
    pub fn solve_many_in_place(&self, b: &mut [f64], m: usize) {
        let n = self.n();
        assert_eq!(b.len(), n * m, "solve_many_in_place: length mismatch");
        if m == 0 {
            return;
        }
        // Y := L^{-1} B : row_i -= L(i,i-k) row_{i-k}, k = 1..3
        for i in 1..n {
            let (before, rest) = b.split_at_mut(i * m);
            let row = &mut rest[..m];
            for k in 1..=BAND.min(i) {
                let lik = self.l[k - 1][i];
                if lik != 0.0 {
                    let prev = &before[(i - k) * m..(i - k + 1) * m];
                    for (r, p) in row.iter_mut().zip(prev) {
                        *r -= lik * p;
                    }
                }
            }
        }
        // X := L^{-T} D^{-1} Y : row_i = row_i / D_i - L(i+k,i) row_{i+k}, k = 1..3
        for i in (0..n).rev() {
            let (head, after) = b.split_at_mut((i + 1) * m);
            let row = &mut head[i * m..];
            let di = self.inv_d[i];
            row.iter_mut().for_each(|r| *r *= di);
            for k in 1..=BAND.min(n - 1 - i) {
                let lki = self.u[k - 1][i];
                if lki != 0.0 {
                    let next = &after[(k - 1) * m..k * m];
                    for (r, x) in row.iter_mut().zip(next) {
                        *r -= lki * x;
                    }
                }
            }
        }
    }
}
