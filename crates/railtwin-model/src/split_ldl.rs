//! A banded LDL^T solve in two independent halves, for twice the instruction-level
//! parallelism of one sweep.
//!
//! A banded triangular sweep is a recurrence: each row waits for the previous one, so its
//! speed is set by the latency of one multiply-subtract, not by the arithmetic. Splitting the
//! DOFs into `A = 0 .. na`, a separator `S` of `BAND` DOFs and `B = na + BAND .. n` decouples A
//! from B (the band is `BAND` wide), so A is swept top-down and B bottom-up at the same time,
//! meeting at S:
//!
//! - `K_AA = L_A D_A L_A^T` (natural order), `K_BB = P L_B D_B L_B^T P` (reversed order, `P`
//!   the reversal), `E_A = L_A^{-1} K_AS`, `E_B = L_B^{-1} P K_BS` (non-zero only in their
//!   last `BAND` rows), and the Schur complement
//!   `Sigma = K_SS - E_A^T D_A^{-1} E_A - E_B^T D_B^{-1} E_B`.
//! - Solve: `y_A = L_A^{-1} b_A`, `y_B = L_B^{-1} P b_B` (interleaved);
//!   `x_S = Sigma^{-1} (b_S - E_A^T D_A^{-1} y_A - E_B^T D_B^{-1} y_B)`;
//!   `x_A = L_A^{-T} D_A^{-1} (y_A - E_A x_S)`, `P x_B = L_B^{-T} D_B^{-1} (y_B - E_B x_S)`
//!   (interleaved).

use nalgebra::Matrix3;

use crate::banded::{BandedLdl, SymBanded, BAND};

/// Below this order the matrix is solved in one sweep.
const MIN_SPLIT: usize = 8 * BAND;

/// The two-halves factor of a principal sub-matrix of a [`SymBanded`] matrix.
#[derive(Debug, Clone, Default)]
pub struct SplitLdl {
    /// Order of the factored matrix.
    n: usize,
    /// Size of the upper part A (0 when not split).
    na: usize,
    /// `K_AA` (or the whole matrix when not split).
    a: BandedLdl,
    /// `K_BB` in reversed order.
    b: BandedLdl,
    /// Last `BAND` rows of `E_A` (row i is row `na - BAND + i`), by separator column.
    e_a: [[f64; BAND]; BAND],
    /// Last `BAND` rows of `E_B` (reversed order), by separator column.
    e_b: [[f64; BAND]; BAND],
    /// `Sigma^{-1}`.
    sigma_inv: [[f64; BAND]; BAND],
    /// Scratch: the reversed `K_BB`, and a column.
    rev: SymBanded,
    col: Vec<f64>,
}

impl SplitLdl {
    /// Order of the factored matrix.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Factors the principal sub-matrix of rows and columns `lo .. hi` of `k`, reusing this
    /// factor's storage. Returns `false` if it is not positive definite.
    pub fn factor_window(&mut self, k: &SymBanded, lo: usize, hi: usize) -> bool {
        let m = hi - lo;
        self.n = m;
        if m < MIN_SPLIT {
            self.na = 0;
            return k.factor_window_into(lo, hi, &mut self.a);
        }
        let na = (m - BAND).div_ceil(2);
        let nb = m - BAND - na;
        self.na = na;
        if !k.factor_window_into(lo, lo + na, &mut self.a) {
            return false;
        }
        // Reversed K_BB: rev(i, i - d) = K(g(i), g(i) + d), g(i) = hi - 1 - i.
        self.rev.lower.clear();
        self.rev.lower.resize(nb, [0.0; BAND + 1]);
        for i in 0..nb {
            let g = hi - 1 - i;
            for d in 0..=BAND.min(i) {
                self.rev.lower[i][d] = k.get(g + d, g);
            }
        }
        if !self.rev.factor_window_into(0, nb, &mut self.b) {
            return false;
        }
        // E_A = L_A^{-1} K_AS and E_B = L_B^{-1} P K_BS, column by column.
        let s0 = lo + na;
        for s in 0..BAND {
            self.col.clear();
            self.col.resize(na, 0.0);
            for r in na.saturating_sub(BAND)..na {
                self.col[r] = k.get(lo + r, s0 + s);
            }
            self.a.forward_in_place(&mut self.col);
            for i in 0..BAND {
                self.e_a[i][s] = self.col[na - BAND + i];
            }
            self.col.clear();
            self.col.resize(nb, 0.0);
            for j in nb.saturating_sub(BAND)..nb {
                self.col[j] = k.get(hi - 1 - j, s0 + s);
            }
            self.b.forward_in_place(&mut self.col);
            for i in 0..BAND {
                self.e_b[i][s] = self.col[nb - BAND + i];
            }
        }
        let mut sigma = Matrix3::zeros();
        for s in 0..BAND {
            for t in 0..BAND {
                let mut v = k.get(s0 + s, s0 + t);
                for i in 0..BAND {
                    v -= self.e_a[i][s] * self.e_a[i][t] * self.a.inv_d(na - BAND + i);
                    v -= self.e_b[i][s] * self.e_b[i][t] * self.b.inv_d(nb - BAND + i);
                }
                sigma[(s, t)] = v;
            }
        }
        let Some(inv) = sigma.cholesky().map(|c| c.inverse()) else {
            return false;
        };
        for s in 0..BAND {
            for t in 0..BAND {
                self.sigma_inv[s][t] = inv[(s, t)];
            }
        }
        true
    }

    /// Solves `K x = b` in place. No allocation.
    pub fn solve_in_place(&self, x: &mut [f64]) {
        assert_eq!(x.len(), self.n, "solve_in_place: length mismatch");
        if self.na == 0 {
            self.a.solve_in_place(x);
            return;
        }
        let na = self.na;
        let (xa, rest) = x.split_at_mut(na);
        let (xs, xb) = rest.split_at_mut(BAND);
        let nb = xb.len();
        // Reversed view of B: yb[j] lives at xb[nb - 1 - j].
        forward_two(&self.a, xa, &self.b, xb);
        let mut r = [0.0; BAND];
        for s in 0..BAND {
            r[s] = xs[s];
            for i in 0..BAND {
                r[s] -= self.e_a[i][s] * self.a.inv_d(na - BAND + i) * xa[na - BAND + i];
                let jb = nb - BAND + i;
                r[s] -= self.e_b[i][s] * self.b.inv_d(jb) * xb[nb - 1 - jb];
            }
        }
        let x_s: [f64; BAND] =
            std::array::from_fn(|s| (0..BAND).map(|t| self.sigma_inv[s][t] * r[t]).sum());
        for i in 0..BAND {
            let corr_a: f64 = (0..BAND).map(|s| self.e_a[i][s] * x_s[s]).sum();
            xa[na - BAND + i] -= corr_a;
            let jb = nb - BAND + i;
            let corr_b: f64 = (0..BAND).map(|s| self.e_b[i][s] * x_s[s]).sum();
            xb[nb - 1 - jb] -= corr_b;
        }
        backward_two(&self.a, xa, &self.b, xb);
        xs.copy_from_slice(&x_s);
    }
}

/// `ya := L_a^{-1} ya` and, in reversed order, `P yb := L_b^{-1} P yb`, interleaved.
fn forward_two(fa: &BandedLdl, ya: &mut [f64], fb: &BandedLdl, yb: &mut [f64]) {
    let (na, nb) = (ya.len(), yb.len());
    let [la1, la2, la3] = fa.sub_diagonals();
    let [lb1, lb2, lb3] = fb.sub_diagonals();
    let (la1, la2, la3) = (&la1[..na], &la2[..na], &la3[..na]);
    let (lb1, lb2, lb3) = (&lb1[..nb], &lb2[..nb], &lb3[..nb]);
    let (mut a1, mut a2, mut a3) = (0.0, 0.0, 0.0);
    let (mut b1, mut b2, mut b3) = (0.0, 0.0, 0.0);
    let common = na.min(nb);
    for i in 0..common {
        let ta = ya[i] - la3[i] * a3 - la2[i] * a2;
        let jb = nb - 1 - i;
        let tb = yb[jb] - lb3[i] * b3 - lb2[i] * b2;
        let va = ta - la1[i] * a1;
        let vb = tb - lb1[i] * b1;
        ya[i] = va;
        yb[jb] = vb;
        (a3, a2, a1) = (a2, a1, va);
        (b3, b2, b1) = (b2, b1, vb);
    }
    for i in common..na {
        let v = ya[i] - la3[i] * a3 - la2[i] * a2 - la1[i] * a1;
        ya[i] = v;
        (a3, a2, a1) = (a2, a1, v);
    }
    for i in common..nb {
        let jb = nb - 1 - i;
        let v = yb[jb] - lb3[i] * b3 - lb2[i] * b2 - lb1[i] * b1;
        yb[jb] = v;
        (b3, b2, b1) = (b2, b1, v);
    }
}

/// `xa := L_a^{-T} D_a^{-1} xa` and, in reversed order, the same for `xb`, interleaved.
fn backward_two(fa: &BandedLdl, xa: &mut [f64], fb: &BandedLdl, xb: &mut [f64]) {
    let (na, nb) = (xa.len(), xb.len());
    let ([ua1, ua2, ua3], da) = fa.super_diagonals();
    let ([ub1, ub2, ub3], db) = fb.super_diagonals();
    let (mut a1, mut a2, mut a3) = (0.0, 0.0, 0.0);
    let (mut b1, mut b2, mut b3) = (0.0, 0.0, 0.0);
    // Rows are taken from the last one up; the longer half starts alone.
    let mut ia = na;
    let mut ib = nb;
    while ia > ib {
        ia -= 1;
        let v = xa[ia] * da[ia] - ua3[ia] * a3 - ua2[ia] * a2 - ua1[ia] * a1;
        xa[ia] = v;
        (a3, a2, a1) = (a2, a1, v);
    }
    while ib > ia {
        ib -= 1;
        let jb = nb - 1 - ib;
        let v = xb[jb] * db[ib] - ub3[ib] * b3 - ub2[ib] * b2 - ub1[ib] * b1;
        xb[jb] = v;
        (b3, b2, b1) = (b2, b1, v);
    }
    while ia > 0 {
        ia -= 1;
        ib -= 1;
        let jb = nb - 1 - ib;
        let ta = xa[ia] * da[ia] - ua3[ia] * a3 - ua2[ia] * a2;
        let tb = xb[jb] * db[ib] - ub3[ib] * b3 - ub2[ib] * b2;
        let va = ta - ua1[ia] * a1;
        let vb = tb - ub1[ib] * b1;
        xa[ia] = va;
        xb[jb] = vb;
        (a3, a2, a1) = (a2, a1, va);
        (b3, b2, b1) = (b2, b1, vb);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A random symmetric, diagonally dominant banded matrix of order `n`.
    fn matrix(n: usize, seed: u64) -> SymBanded {
        let mut s = seed;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let mut k = SymBanded::zeros(n);
        for i in 0..n {
            for d in 1..=BAND.min(i) {
                k.lower[i][d] = next();
            }
        }
        for i in 0..n {
            k.lower[i][0] = 7.0 + next();
        }
        k
    }

    #[test]
    fn split_solve_matches_one_sweep_solve() {
        for (n, lo, hi) in [
            (200, 0, 200),
            (300, 37, 250),
            (40, 0, 40),
            (30, 3, 26),
            (12, 0, 12),
        ] {
            let k = matrix(n, n as u64);
            let mut one = BandedLdl::default();
            assert!(k.factor_window_into(lo, hi, &mut one));
            let mut split = SplitLdl::default();
            assert!(split.factor_window(&k, lo, hi));
            let b: Vec<f64> = (0..hi - lo).map(|i| (i as f64 * 0.37).sin()).collect();
            let (mut x1, mut x2) = (b.clone(), b.clone());
            one.solve_in_place(&mut x1);
            split.solve_in_place(&mut x2);
            // and the residual of the split solution: K_w x - b
            let mut kx = vec![0.0; hi - lo];
            k.mul_vec_window(lo, &x2, &mut kx);
            for i in 0..hi - lo {
                assert!(
                    (x1[i] - x2[i]).abs() <= 1e-13,
                    "n {n} row {i}: {} vs {}",
                    x1[i],
                    x2[i]
                );
                assert!((kx[i] - b[i]).abs() <= 1e-12, "n {n} residual row {i}");
            }
        }
    }
}
