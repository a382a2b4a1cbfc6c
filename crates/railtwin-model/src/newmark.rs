//! Newmark-beta time integration constants (Bathe's notation a0..a7).
//!
//! For `M a + C v + K u = F`, the step from `t` to `t + dt` solves
//! `K_hat u1 = F1 + M (a0 u + a2 v + a3 a) + C (a1 u + a4 v + a5 a)` with
//! `K_hat = K + a0 M + a1 C`, then `a1_ = a0 (u1 - u) - a2 v - a3 a` and
//! `v1 = v + a6 a + a7 a1_`.

/// The constants of one Newmark-beta step of size `dt_s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Newmark {
    /// Time step, s.
    pub dt_s: f64,
    /// Newmark beta (1/4 for the average-acceleration rule).
    pub beta: f64,
    /// Newmark gamma (1/2 for the average-acceleration rule).
    pub gamma: f64,
    pub a0: f64,
    pub a1: f64,
    pub a2: f64,
    pub a3: f64,
    pub a4: f64,
    pub a5: f64,
    pub a6: f64,
    pub a7: f64,
}

impl Newmark {
    /// The average-acceleration rule (beta = 1/4, gamma = 1/2): unconditionally stable,
    /// second order, no numerical damping. This is the rule the model uses.
    pub fn average_acceleration(dt_s: f64) -> Self {
        Self::new(dt_s, 0.25, 0.5)
    }

    /// General Newmark-beta constants.
    pub fn new(dt_s: f64, beta: f64, gamma: f64) -> Self {
        let dt = dt_s;
        Self {
            dt_s,
            beta,
            gamma,
            a0: 1.0 / (beta * dt * dt),
            a1: gamma / (beta * dt),
            a2: 1.0 / (beta * dt),
            a3: 1.0 / (2.0 * beta) - 1.0,
            a4: gamma / beta - 1.0,
            a5: dt / 2.0 * (gamma / beta - 2.0),
            a6: dt * (1.0 - gamma),
            a7: gamma * dt,
        }
    }

    /// New acceleration from the new displacement: `a1 = a0 (u1 - u) - a2 v - a3 a`.
    #[inline]
    pub fn acceleration(&self, u1: f64, u: f64, v: f64, a: f64) -> f64 {
        self.a0 * (u1 - u) - self.a2 * v - self.a3 * a
    }

    /// New velocity: `v1 = v + a6 a + a7 a1`.
    #[inline]
    pub fn velocity(&self, v: f64, a: f64, a_new: f64) -> f64 {
        v + self.a6 * a + self.a7 * a_new
    }

    /// The effective-load contributions of the mass and damping: `(a0 u + a2 v + a3 a,
    /// a1 u + a4 v + a5 a)`.
    #[inline]
    pub fn history(&self, u: f64, v: f64, a: f64) -> (f64, f64) {
        (
            self.a0 * u + self.a2 * v + self.a3 * a,
            self.a1 * u + self.a4 * v + self.a5 * a,
        )
    }
}
