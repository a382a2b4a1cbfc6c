//! Nonlinear Hertz wheel/rail contact (Eq. 11) with loss of contact.

/// `f = C_H max(delta, 0)^1.5`, delta = wheel displacement - rail displacement - irregularity.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HertzContact {
    /// Hertz constant C_H, N/m^1.5.
    pub constant_n_per_m1_5: f64,
}

impl HertzContact {
    /// Contact force for an approach `delta_m` (m, positive = compression), N.
    #[inline]
    pub fn force_n(&self, delta_m: f64) -> f64 {
        if delta_m > 0.0 {
            self.constant_n_per_m1_5 * delta_m * delta_m.sqrt()
        } else {
            0.0
        }
    }

    /// Tangent stiffness `df/ddelta = 1.5 C_H sqrt(delta)`, N/m (0 out of contact).
    #[inline]
    pub fn stiffness_n_per_m(&self, delta_m: f64) -> f64 {
        if delta_m > 0.0 {
            1.5 * self.constant_n_per_m1_5 * delta_m.sqrt()
        } else {
            0.0
        }
    }

    /// The approach that carries a force `force_n` (N), m: `(f / C_H)^(2/3)`.
    pub fn approach_m(&self, force_n: f64) -> f64 {
        if force_n > 0.0 {
            (force_n / self.constant_n_per_m1_5).powf(2.0 / 3.0)
        } else {
            0.0
        }
    }
}
