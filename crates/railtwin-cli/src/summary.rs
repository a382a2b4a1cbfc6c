//! The extremes of a run (the numbers the paper reports), accumulated over every time step.
//! `simulate` prints them and `paper` compares them with the paper: this is the one place
//! where they are computed.

use crate::sample::Sample;

/// Minima and maxima over the time points of a run at which the vehicle has travelled at
/// least `settle_m` (0: every time point, the static start included), every step counted
/// whether or not it is written to the CSV.
///
/// The static start is the equilibrium under a standing vehicle; once moving, the system
/// settles to its moving-load state within a few metres. On refined meshes that start-up
/// transient, not the sleeper-passing ripple, sets the gamma = 0 extremes of the whole run:
/// `settle_m` leaves it out.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    /// Distance travelled before time points count, m.
    pub settle_m: f64,
    /// Position of the leading wheelset at the start, m.
    pub x_front_start_m: f64,
    /// Smallest contact force of wheelset 1, N.
    pub contact_force_w1_min_n: f64,
    /// Largest contact force of wheelset 1, N.
    pub contact_force_w1_max_n: f64,
    /// Smallest contact force of any wheelset, N (0 means a wheel lost contact).
    pub contact_force_min_n: f64,
    /// Largest contact force of any wheelset, N.
    pub contact_force_max_n: f64,
    /// Largest magnitude of the car body vertical acceleration, m/s^2.
    pub carbody_acc_max_m_s2: f64,
    /// Time of the largest car body acceleration magnitude, s.
    pub carbody_acc_max_time_s: f64,
    /// Largest rail displacement (downward +) at each sensor: (x, max), m.
    pub rail_u_sensor_max_m: Vec<(f64, f64)>,
    /// Largest rail displacement (downward +) at each failed fastener: (x, max), m.
    pub rail_u_failed_max_m: Vec<(f64, f64)>,
    /// Most coupling iterations in one step.
    pub iterations_max: u32,
    /// Coupling iterations summed over the steps.
    pub iterations_total: u64,
    /// Time steps taken.
    pub steps: u64,
}

impl RunSummary {
    /// An empty summary for the watch points of `first` (sensors and failed fasteners), the
    /// static start, which is then observed (counted only if `settle_m` is 0).
    pub fn new(first: &Sample, settle_m: f64) -> Self {
        let mut s = Self {
            settle_m,
            x_front_start_m: first.x_front_m,
            contact_force_w1_min_n: f64::INFINITY,
            contact_force_w1_max_n: f64::NEG_INFINITY,
            contact_force_min_n: f64::INFINITY,
            contact_force_max_n: f64::NEG_INFINITY,
            carbody_acc_max_m_s2: f64::NEG_INFINITY,
            carbody_acc_max_time_s: 0.0,
            rail_u_sensor_max_m: first
                .sensor_x_m
                .iter()
                .map(|&x| (x, f64::NEG_INFINITY))
                .collect(),
            rail_u_failed_max_m: first
                .failed_fastener_x_m
                .iter()
                .map(|&x| (x, f64::NEG_INFINITY))
                .collect(),
            iterations_max: 0,
            iterations_total: 0,
            steps: 0,
        };
        s.observe(first);
        s
    }

    /// Takes one time point into account (if the vehicle has travelled `settle_m`).
    pub fn observe(&mut self, s: &Sample) {
        if s.x_front_m - self.x_front_start_m < self.settle_m {
            return;
        }
        let f = s.contact_force_n;
        self.contact_force_w1_min_n = self.contact_force_w1_min_n.min(f[0]);
        self.contact_force_w1_max_n = self.contact_force_w1_max_n.max(f[0]);
        for fj in f {
            self.contact_force_min_n = self.contact_force_min_n.min(fj);
            self.contact_force_max_n = self.contact_force_max_n.max(fj);
        }
        let a = s.carbody_acc_m_s2.abs();
        if a > self.carbody_acc_max_m_s2 {
            self.carbody_acc_max_m_s2 = a;
            self.carbody_acc_max_time_s = s.time_s;
        }
        for (m, &u) in self.rail_u_sensor_max_m.iter_mut().zip(&s.rail_u_sensors_m) {
            m.1 = m.1.max(u);
        }
        for (m, &u) in self.rail_u_failed_max_m.iter_mut().zip(&s.rail_u_failed_m) {
            m.1 = m.1.max(u);
        }
    }

    /// Counts one time step and its coupling iterations.
    pub fn count_step(&mut self, iterations: u32) {
        self.steps += 1;
        self.iterations_total += u64::from(iterations);
        self.iterations_max = self.iterations_max.max(iterations);
    }

    /// Largest rail displacement at `x_m`: at a failed fastener there, else at a sensor there
    /// (positions equal within 1 micrometre), m.
    pub fn rail_u_max_at_m(&self, x_m: f64) -> Option<f64> {
        let near = |p: &&(f64, f64)| (p.0 - x_m).abs() <= 1e-6;
        self.rail_u_failed_max_m
            .iter()
            .find(near)
            .or_else(|| self.rail_u_sensor_max_m.iter().find(near))
            .map(|p| p.1)
    }

    /// Mean coupling iterations per step.
    pub fn iterations_mean(&self) -> f64 {
        if self.steps == 0 {
            0.0
        } else {
            self.iterations_total as f64 / self.steps as f64
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use railtwin_model::Scenario;

    fn sample(t: f64, f: [f64; 4], acc: f64, u_ff: f64) -> Sample {
        let mut s = Sample::new(&Scenario::default());
        s.time_s = t;
        s.contact_force_n = f;
        s.carbody_acc_m_s2 = acc;
        s.rail_u_failed_m[0] = u_ff;
        s
    }

    #[test]
    fn extremes_over_observed_points() {
        let mut sum = RunSummary::new(&sample(0.0, [5.0, 6.0, 7.0, 8.0], 0.1, 1e-3), 0.0);
        sum.observe(&sample(1.0, [4.0, 9.0, 7.0, 8.0], -0.3, 2e-3));
        sum.observe(&sample(2.0, [6.0, 6.0, 0.0, 8.0], 0.2, 1.5e-3));
        assert_eq!(sum.contact_force_w1_min_n, 4.0);
        assert_eq!(sum.contact_force_w1_max_n, 6.0);
        assert_eq!(sum.contact_force_min_n, 0.0);
        assert_eq!(sum.contact_force_max_n, 9.0);
        assert_eq!(sum.carbody_acc_max_m_s2, 0.3);
        assert_eq!(sum.carbody_acc_max_time_s, 1.0);
        assert_eq!(sum.rail_u_max_at_m(65.2), Some(2e-3));
        assert_eq!(sum.rail_u_max_at_m(10.0), None);
    }

    #[test]
    fn settling_distance_leaves_the_start_out() {
        let at = |x: f64, f: f64| {
            let mut s = sample(x, [f; 4], f * 1e-5, 0.0);
            s.x_front_m = x;
            s
        };
        let mut sum = RunSummary::new(&at(2.0, 80.0), 5.0);
        sum.observe(&at(6.9, 90.0));
        sum.observe(&at(7.0, 70.0));
        sum.observe(&at(8.0, 72.0));
        assert_eq!(sum.contact_force_w1_min_n, 70.0);
        assert_eq!(sum.contact_force_w1_max_n, 72.0);
    }
}
