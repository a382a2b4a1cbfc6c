//! Box-constrained nonlinear least squares (gamma in [0, 1], or any box): the problem (argmin
//! `Operator` + `Jacobian` on weighted residuals) and a projected Levenberg-Marquardt solver
//! written as an argmin `Solver` (argmin has neither bounds nor Levenberg-Marquardt).
//!
//! How gamma stays in [0, 1]: every trial point is projected on the box,
//! `x1 = clamp(x + dx, 0, 1)`, and parameters that sit on a bound with the gradient pushing
//! outward are held this iteration (the binding set of projected Newton methods). The
//! step on the others solves `(H + lambda diag(H)) dx = -g` with `H = J^T J`, `g = J^T r`
//! (Marquardt's scaling). A trial is accepted when the actual decrease of
//! `0.5 |r|^2` is a positive fraction of the decrease the linear model predicts for the
//! projected step; lambda then shrinks by 3, else grows by 4 and the step is retried. A
//! trial whose predicted decrease is below the cost tolerance ends the fit unrun.

use std::cell::RefCell;

use argmin::core::{
    ArgminError, Error, IterState, Jacobian, Operator, Problem, Solver, State, TerminationReason,
    TerminationStatus, KV,
};
use nalgebra::{DMatrix, DVector};

use crate::error::IdentifyError;
use crate::forward::ForwardModel;

/// The argmin state of the fit.
pub type FitState = IterState<DVector<f64>, (), DMatrix<f64>, (), DVector<f64>, f64>;

/// Weighted residuals `r = (prediction - measured) / sigma` of a subset `free` of the
/// parameters, the others held at `base`.
pub struct LeastSquares<'a, M: ForwardModel + ?Sized> {
    pub model: &'a M,
    pub measured: &'a DVector<f64>,
    /// `1 / sigma` of every measured value.
    pub weights: &'a DVector<f64>,
    /// Value of every parameter; the free ones are overwritten by the optimisation variable.
    pub base: Vec<f64>,
    /// Indices of the optimised parameters.
    pub free: Vec<usize>,
    cache: RefCell<Option<(DVector<f64>, DVector<f64>)>>,
}

impl<'a, M: ForwardModel + ?Sized> LeastSquares<'a, M> {
    pub fn new(
        model: &'a M,
        measured: &'a DVector<f64>,
        weights: &'a DVector<f64>,
        base: Vec<f64>,
        free: Vec<usize>,
    ) -> Self {
        Self {
            model,
            measured,
            weights,
            base,
            free,
            cache: RefCell::new(None),
        }
    }

    /// All parameters with the free ones set to `x`.
    pub fn full(&self, x: &DVector<f64>) -> Vec<f64> {
        let mut g = self.base.clone();
        for (k, &i) in self.free.iter().enumerate() {
            g[i] = x[k].clamp(0.0, 1.0);
        }
        g
    }

    fn weigh(&self, pred: DVector<f64>) -> DVector<f64> {
        (pred - self.measured).component_mul(self.weights)
    }
}

fn to_argmin(e: IdentifyError) -> Error {
    Error::new(e)
}

impl<M: ForwardModel + ?Sized> Operator for LeastSquares<'_, M> {
    type Param = DVector<f64>;
    type Output = DVector<f64>;

    /// The weighted residuals at `x`.
    fn apply(&self, x: &DVector<f64>) -> Result<DVector<f64>, Error> {
        if let Some((cx, r)) = self.cache.borrow().as_ref() {
            if cx == x {
                return Ok(r.clone());
            }
        }
        let r = self.weigh(self.model.predict(&self.full(x)).map_err(to_argmin)?);
        *self.cache.borrow_mut() = Some((x.clone(), r.clone()));
        Ok(r)
    }
}

impl<M: ForwardModel + ?Sized> Jacobian for LeastSquares<'_, M> {
    type Param = DVector<f64>;
    type Jacobian = DMatrix<f64>;

    /// `d r / d x` (the weighted model Jacobian); the residuals are cached on the way.
    fn jacobian(&self, x: &DVector<f64>) -> Result<DMatrix<f64>, Error> {
        let (pred, mut jac) = self
            .model
            .predict_with_jacobian(&self.full(x), &self.free)
            .map_err(to_argmin)?;
        for mut c in jac.column_iter_mut() {
            c.component_mul_assign(self.weights);
        }
        *self.cache.borrow_mut() = Some((x.clone(), self.weigh(pred)));
        Ok(jac)
    }
}

/// Projected Levenberg-Marquardt on the box [0, 1]^n.
#[derive(Debug, Clone)]
pub struct ProjectedLevenbergMarquardt {
    /// Current damping.
    pub lambda: f64,
    /// Stop when no component of an accepted step exceeds this (gamma units).
    pub step_tolerance: f64,
    /// Stop when an accepted step lowers the cost by less than this fraction.
    pub cost_tolerance: f64,
    /// Trials (damping increases) per iteration before giving up.
    pub max_trials: u32,
    /// Lower and upper bound of every parameter (empty: the box [0, 1]).
    pub bounds: Vec<(f64, f64)>,
    converged: Option<&'static str>,
}

impl ProjectedLevenbergMarquardt {
    /// The solver on the box given by `bounds` (one `(lower, upper)` per parameter).
    pub fn with_bounds(bounds: Vec<(f64, f64)>) -> Self {
        Self {
            bounds,
            ..Self::default()
        }
    }

    fn bound(&self, i: usize) -> (f64, f64) {
        self.bounds.get(i).copied().unwrap_or((0.0, 1.0))
    }

    fn project(&self, x: &DVector<f64>) -> DVector<f64> {
        DVector::from_fn(x.len(), |i, _| {
            let (lo, hi) = self.bound(i);
            x[i].clamp(lo, hi)
        })
    }
}

impl Default for ProjectedLevenbergMarquardt {
    fn default() -> Self {
        Self {
            lambda: 1e-3,
            step_tolerance: 1e-4,
            cost_tolerance: 1e-7,
            max_trials: 12,
            bounds: Vec::new(),
            converged: None,
        }
    }
}

impl<O> Solver<O, FitState> for ProjectedLevenbergMarquardt
where
    O: Operator<Param = DVector<f64>, Output = DVector<f64>>
        + Jacobian<Param = DVector<f64>, Jacobian = DMatrix<f64>>,
{
    fn name(&self) -> &str {
        "projected Levenberg-Marquardt"
    }

    fn init(
        &mut self,
        problem: &mut Problem<O>,
        mut state: FitState,
    ) -> Result<(FitState, Option<KV>), Error> {
        let x0 = state
            .take_param()
            .ok_or_else(|| ArgminError::NotInitialized {
                text: "projected Levenberg-Marquardt needs an initial parameter vector".into(),
            })?;
        let x = self.project(&x0);
        let jac = problem.jacobian(&x)?;
        let r = problem.apply(&x)?;
        let cost = 0.5 * r.norm_squared();
        Ok((state.param(x).jacobian(jac).residuals(r).cost(cost), None))
    }

    fn next_iter(
        &mut self,
        problem: &mut Problem<O>,
        mut state: FitState,
    ) -> Result<(FitState, Option<KV>), Error> {
        let x = state.take_param().expect("set by init");
        let jac = state.take_jacobian().expect("set by init");
        let r = state.take_residuals().expect("set by init");
        let cost = state.get_cost();
        let g = jac.tr_mul(&r);
        let h = gram(&jac);
        let n = x.len();
        // held: on a bound with the gradient pushing outward
        let free: Vec<usize> = (0..n)
            .filter(|&i| {
                let (lo, hi) = self.bound(i);
                !((x[i] <= lo && g[i] > 0.0) || (x[i] >= hi && g[i] < 0.0))
            })
            .collect();
        if free.is_empty() {
            self.converged = Some("every parameter is held on a bound");
            return Ok((state.param(x).jacobian(jac).residuals(r).cost(cost), None));
        }
        let hf = DMatrix::from_fn(free.len(), free.len(), |a, b| h[(free[a], free[b])]);
        let gf = DVector::from_fn(free.len(), |a, _| g[free[a]]);
        let dmax = hf.diagonal().max().max(f64::MIN_POSITIVE);
        let mut trials = 0;
        loop {
            trials += 1;
            // (H + lambda diag(H)) dx = -g on the free set
            let mut a = hf.clone();
            for i in 0..free.len() {
                a[(i, i)] += self.lambda * hf[(i, i)].max(1e-12 * dmax);
            }
            let step = a
                .clone()
                .cholesky()
                .map(|c| c.solve(&(-&gf)))
                .or_else(|| a.lu().solve(&(-&gf)));
            let Some(step) = step else {
                self.lambda *= 4.0;
                continue;
            };
            let mut x1 = x.clone();
            for (k, &i) in free.iter().enumerate() {
                x1[i] += step[k];
            }
            let x1 = self.project(&x1);
            let dx = &x1 - &x;
            // predicted decrease of the linear model: -(g.dx + 0.5 dx^T H dx)
            let predicted = -(g.dot(&dx) + 0.5 * dx.dot(&(&h * &dx)));
            // the linear model promises a decrease below the cost tolerance: a step that
            // achieved it would end the fit by its small gain, and the steps of a larger
            // damping promise less still, so the fit ends here without running the model
            // (near an optimum the cost's own rounding, as the contact iterations leave it,
            // can reject a dozen such trials in a row)
            if predicted >= 0.0 && predicted <= self.cost_tolerance * cost {
                self.converged = Some("predicted decrease below tolerance");
                return Ok((state.param(x).jacobian(jac).residuals(r).cost(cost), None));
            }
            let r1 = problem.apply(&x1)?;
            let cost1 = 0.5 * r1.norm_squared();
            let rho = if predicted > 0.0 {
                (cost - cost1) / predicted
            } else {
                -1.0
            };
            if rho > 1e-4 && cost1 < cost {
                self.lambda = (self.lambda / 3.0).max(1e-9);
                let small_step = dx.amax() <= self.step_tolerance;
                let small_gain = cost - cost1 <= self.cost_tolerance * cost;
                if small_step || small_gain {
                    self.converged = Some(if small_step {
                        "step below tolerance"
                    } else {
                        "cost decrease below tolerance"
                    });
                }
                let jac1 = problem.jacobian(&x1)?;
                let kv = argmin::kv!("lambda" => self.lambda; "rho" => rho; "trials" => trials;);
                return Ok((
                    state.param(x1).jacobian(jac1).residuals(r1).cost(cost1),
                    Some(kv),
                ));
            }
            self.lambda *= 4.0;
            if trials >= self.max_trials || dx.amax() <= 1e-12 {
                self.converged = Some("no decrease along the damped step");
                return Ok((state.param(x).jacobian(jac).residuals(r).cost(cost), None));
            }
        }
    }

    fn terminate(&mut self, _state: &FitState) -> TerminationStatus {
        match self.converged {
            Some(why) => TerminationStatus::Terminated(TerminationReason::SolverExit(why.into())),
            None => TerminationStatus::NotTerminated,
        }
    }
}

/// Whether a state's best parameters exist (helper for callers).
/// `a^T a`, exactly symmetric. The product is taken as a blocked matrix product of the
/// transposed copy (`matrixmultiply`'s kernel) rather than nalgebra's `tr_mul`, which forms
/// each entry as a dot product of two whole columns and, for the tall Jacobians of a field
/// fit (tens of thousands of rows, hundreds of columns), streams the matrix from memory once
/// per column: on the line benchmark it was a quarter of the fit's time.
pub(crate) fn gram(a: &DMatrix<f64>) -> DMatrix<f64> {
    let mut h = a.transpose() * a;
    let n = h.nrows();
    for j in 0..n {
        for i in j + 1..n {
            h[(j, i)] = h[(i, j)];
        }
    }
    h
}

pub fn best_param(state: &FitState) -> Option<DVector<f64>> {
    state
        .get_best_param()
        .cloned()
        .or_else(|| state.get_param().cloned())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The blocked product gives nalgebra's column-by-column `tr_mul` to rounding, and is
    /// exactly symmetric.
    #[test]
    fn gram_is_the_symmetric_tr_mul() {
        let a = DMatrix::from_fn(3001, 37, |i, j| {
            ((i * 31 + j * 17) % 97) as f64 / 97.0 - 0.4
        });
        let (g, want) = (gram(&a), a.tr_mul(&a));
        assert!(
            (&g - &want).amax() <= 1e-12 * want.amax(),
            "{}",
            (&g - &want).amax()
        );
        assert_eq!(g, g.transpose());
    }

    /// A linear least-squares problem (3 equations, 2 unknowns, inconsistent) whose cost
    /// carries a rounding-like ripple of 1e-5 of its value, as a model with iterative
    /// contact leaves it; evaluations are counted.
    struct Rippled {
        applies: std::cell::Cell<u32>,
    }

    impl Rippled {
        const A: [[f64; 2]; 3] = [[1.0, 0.0], [0.0, 1.0], [1.0, 1.0]];
        const B: [f64; 3] = [1.0, 2.0, 4.0];
    }

    impl Operator for Rippled {
        type Param = DVector<f64>;
        type Output = DVector<f64>;
        fn apply(&self, x: &DVector<f64>) -> Result<DVector<f64>, Error> {
            self.applies.set(self.applies.get() + 1);
            let ripple = 1.0 + 1e-5 * (1e9 * (x[0] + 2.0 * x[1])).sin();
            Ok(DVector::from_fn(3, |i, _| {
                (Self::A[i][0] * x[0] + Self::A[i][1] * x[1] - Self::B[i]) * ripple
            }))
        }
    }

    impl Jacobian for Rippled {
        type Param = DVector<f64>;
        type Jacobian = DMatrix<f64>;
        fn jacobian(&self, _: &DVector<f64>) -> Result<DMatrix<f64>, Error> {
            Ok(DMatrix::from_fn(3, 2, |i, j| Self::A[i][j]))
        }
    }

    /// Near the optimum the linear model promises less than the cost tolerance: the fit
    /// ends there without the dozen model runs of trials that the ripple would reject, at
    /// the least-squares solution (normal equations: x = (4/3, 7/3)).
    #[test]
    fn the_fit_ends_when_the_model_promises_less_than_the_tolerance() {
        let problem = Rippled {
            applies: std::cell::Cell::new(0),
        };
        let mut solver = ProjectedLevenbergMarquardt::with_bounds(vec![(-10.0, 10.0); 2]);
        solver.cost_tolerance = 1e-5;
        let res = argmin::core::Executor::new(problem, solver)
            .configure(|s| s.param(DVector::zeros(2)).max_iters(50))
            .run()
            .expect("fits");
        let x = best_param(res.state()).expect("a result");
        assert!(
            (x[0] - 4.0 / 3.0).abs() < 1e-3 && (x[1] - 7.0 / 3.0).abs() < 1e-3,
            "{x}"
        );
        // one per accepted step and one at the start; a rejected trial costs one more
        let iters = res.state().get_iter() as u32;
        let applies = res.problem.problem.expect("kept").applies.get();
        assert!(
            applies <= iters + 2,
            "{applies} evaluations in {iters} iterations"
        );
    }
}
