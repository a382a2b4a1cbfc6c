//! Symmetric positive-definite banded matrices with half-bandwidth 3 and their LDL^T factor.
//!
//! The Hermite rail's DOFs are ordered `u1, th1, u2, th2, ...`: an element couples four
//! consecutive DOFs, so every matrix of the rail has half-bandwidth 3.

/// Half-bandwidth of every rail matrix.
pub const BAND: usize = 3;

/// A symmetric banded matrix stored by its lower band: `lower[i][k] = A(i, i - k)`.
#[derive(Debug, Clone, PartialEq, Default)]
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
        self.mul_vec_window(0, x, y);
    }

    /// `y = A_w x` for the principal sub-matrix `A_w` of rows and columns
    /// `lo .. lo + x.len()` (the DOFs outside the window count as zero).
    pub fn mul_vec_window(&self, lo: usize, x: &[f64], y: &mut [f64]) {
        let m = x.len();
        assert!(
            y.len() == m && lo + m <= self.n(),
            "mul_vec_window: length mismatch"
        );
        let rows = &self.lower[lo..lo + m];
        // y_i = sum_k A(i, i-k) x_{i-k} + sum_k A(i+k, i) x_{i+k}
        for (i, (yi, row)) in y.iter_mut().zip(rows).enumerate() {
            let mut s = row[0] * x[i];
            if i >= BAND && i + BAND < m {
                let w = &x[i - BAND..=i + BAND];
                let below = &rows[i + 1..=i + BAND];
                s += row[1] * w[2] + row[2] * w[1] + row[3] * w[0];
                s += below[0][1] * w[4] + below[1][2] * w[5] + below[2][3] * w[6];
            } else {
                for k in 1..=BAND.min(i) {
                    s += row[k] * x[i - k];
                }
                for k in 1..=BAND.min(m - 1 - i) {
                    s += rows[i + k][k] * x[i + k];
                }
            }
            *yi = s;
        }
    }

    /// Whether the principal sub-matrices of rows `lo_a ..` and `lo_b ..`, both of order `m`,
    /// are equal entry for entry.
    pub fn windows_equal(&self, lo_a: usize, lo_b: usize, m: usize) -> bool {
        (0..m).all(|i| {
            let (ra, rb) = (&self.lower[lo_a + i], &self.lower[lo_b + i]);
            (0..=BAND.min(i)).all(|k| ra[k] == rb[k])
        })
    }

    /// The LDL^T factor; `None` if the matrix is not positive definite.
    pub fn factor(&self) -> Option<BandedLdl> {
        let mut f = BandedLdl::default();
        self.factor_window_into(0, self.n(), &mut f).then_some(f)
    }

    /// Factors the principal sub-matrix of rows and columns `lo .. hi` into `out`, reusing its
    /// storage (no allocation once it has held a factor of that order). Returns `false` if
    /// the sub-matrix is not positive definite.
    pub fn factor_window_into(&self, lo: usize, hi: usize, out: &mut BandedLdl) -> bool {
        let m = hi - lo;
        for v in out.l.iter_mut().chain(out.u.iter_mut()) {
            v.clear();
            v.resize(m, 0.0);
        }
        out.inv_d.clear();
        out.inv_d.resize(m, 0.0);
        let a = &self.lower[lo..hi];
        // With L(i, i-k) = l[k-1][i] and D(i) = 1 / inv_d[i]:
        // L(i, j) D(j) = A(i, j) - sum_{p < j} L(i, p) D(p) L(j, p), j = i-BAND .. i-1
        // D(i) = A(i, i) - sum_{p < i} L(i, p)^2 D(p)
        for i in 0..m {
            let lik = |l: &[Vec<f64>; BAND], k: usize| l[k - 1][i];
            for k in (1..=BAND.min(i)).rev() {
                let j = i - k;
                let mut s = a[i][k];
                for p in i.saturating_sub(BAND)..j {
                    s -= lik(&out.l, i - p) * (1.0 / out.inv_d[p]) * out.l[j - p - 1][j];
                }
                out.l[k - 1][i] = s * out.inv_d[j];
            }
            let mut s = a[i][0];
            for p in i.saturating_sub(BAND)..i {
                let l = out.l[i - p - 1][i];
                s -= l * l / out.inv_d[p];
            }
            if s.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                return false;
            }
            out.inv_d[i] = 1.0 / s;
        }
        // The same entries indexed by column: u[k - 1][i] = L(i + k, i) (zero past the end).
        for k in 0..BAND {
            for i in 0..m.saturating_sub(k + 1) {
                out.u[k][i] = out.l[k][i + k + 1];
            }
        }
        true
    }
}

/// `A = L D L^T` of a [`SymBanded`] matrix, stored by sub-diagonals:
/// `l[k - 1][i] = L(i, i - k)` (zero where `i < k`).
#[derive(Debug, Clone, PartialEq, Default)]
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

    /// `1 / D(i)`.
    #[inline]
    pub fn inv_d(&self, i: usize) -> f64 {
        self.inv_d[i]
    }

    /// The sub-diagonals of L by row: `[L(i, i-1), L(i, i-2), L(i, i-3)]`.
    pub fn sub_diagonals(&self) -> [&[f64]; BAND] {
        [&self.l[0], &self.l[1], &self.l[2]]
    }

    /// The sub-diagonals of L by column, `[L(i+1, i), L(i+2, i), L(i+3, i)]`, and `1 / D`.
    pub fn super_diagonals(&self) -> ([&[f64]; BAND], &[f64]) {
        ([&self.u[0], &self.u[1], &self.u[2]], &self.inv_d)
    }

    /// Solves `A x = b` in place (`b` becomes `x`). No allocation.
    ///
    /// Both sweeps are recurrences; the three previous values are kept in registers and the
    /// term of the nearest one is subtracted last, so that only one multiply-subtract per row
    /// lies on the critical path.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        self.forward_in_place(b);
        self.backward_in_place(b);
    }

    /// `b := L^{-1} b`:  `y_i = b_i - L(i,i-3) y_{i-3} - L(i,i-2) y_{i-2} - L(i,i-1) y_{i-1}`.
    pub fn forward_in_place(&self, b: &mut [f64]) {
        assert_eq!(b.len(), self.n(), "forward_in_place: length mismatch");
        let n = b.len();
        let (l1, l2, l3) = (&self.l[0][..n], &self.l[1][..n], &self.l[2][..n]);
        let (mut y1, mut y2, mut y3) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let t = b[i] - l3[i] * y3 - l2[i] * y2;
            let y = t - l1[i] * y1;
            b[i] = y;
            (y3, y2, y1) = (y2, y1, y);
        }
    }

    /// `b := L^{-T} D^{-1} b`:
    /// `x_i = y_i / D_i - L(i+1,i) x_{i+1} - L(i+2,i) x_{i+2} - L(i+3,i) x_{i+3}`.
    pub fn backward_in_place(&self, b: &mut [f64]) {
        assert_eq!(b.len(), self.n(), "backward_in_place: length mismatch");
        let n = b.len();
        let (u1, u2, u3) = (&self.u[0][..n], &self.u[1][..n], &self.u[2][..n]);
        let inv_d = &self.inv_d[..n];
        let (mut x1, mut x2, mut x3) = (0.0, 0.0, 0.0);
        for i in (0..n).rev() {
            let t = b[i] * inv_d[i] - u3[i] * x3 - u2[i] * x2;
            let x = t - u1[i] * x1;
            b[i] = x;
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
        self.solve_many_in_place_cols(b, m, std::slice::from_ref(&(0..m)));
    }

    /// [`Self::solve_many_in_place`] for the columns in `cols` only (ranges within `0..m`);
    /// the other columns of `b` are left as they are.
    pub fn solve_many_in_place_cols(
        &self,
        b: &mut [f64],
        m: usize,
        cols: &[std::ops::Range<usize>],
    ) {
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
                    for c in cols {
                        for (r, p) in row[c.clone()].iter_mut().zip(&prev[c.clone()]) {
                            *r -= lik * p;
                        }
                    }
                }
            }
        }
        // X := L^{-T} D^{-1} Y : row_i = row_i / D_i - L(i+k,i) row_{i+k}, k = 1..3
        for i in (0..n).rev() {
            let (head, after) = b.split_at_mut((i + 1) * m);
            let row = &mut head[i * m..];
            let di = self.inv_d[i];
            for c in cols {
                row[c.clone()].iter_mut().for_each(|r| *r *= di);
            }
            for k in 1..=BAND.min(n - 1 - i) {
                let lki = self.u[k - 1][i];
                if lki != 0.0 {
                    let next = &after[(k - 1) * m..k * m];
                    for c in cols {
                        for (r, x) in row[c.clone()].iter_mut().zip(&next[c.clone()]) {
                            *r -= lki * x;
                        }
                    }
                }
            }
        }
    }
}
