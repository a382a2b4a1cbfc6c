//! Recorded contact forces and sensor displacements of a run, and how far two runs are apart.
//! Shared by tests/window_vs_full_track.rs and examples/window.rs.

use railtwin_model::Simulation;

/// Per step: the four contact forces (N) and the sensor displacements (m).
#[derive(Default)]
pub struct History {
    pub force_n: Vec<[f64; 4]>,
    pub sensors_m: Vec<Vec<f64>>,
}

impl History {
    /// Records the state of `sim` after a step.
    pub fn record(&mut self, sim: &Simulation) {
        self.force_n.push(sim.contact_force_n());
        let mut u = vec![0.0; sim.scenario().output.rail_sensors_x_m.len()];
        sim.sensor_displacements_m(&mut u);
        self.sensors_m.push(u);
    }
}

/// Largest relative difference of the contact forces, and of the sensor displacements
/// relative to each sensor's largest displacement.
pub fn difference(a: &History, reference: &History) -> (f64, f64) {
    let mut f: f64 = 0.0;
    for (x, y) in a.force_n.iter().zip(&reference.force_n) {
        for k in 0..4 {
            f = f.max((x[k] - y[k]).abs() / y[k].abs());
        }
    }
    let ns = reference.sensors_m[0].len();
    let mut u: f64 = 0.0;
    for k in 0..ns {
        let peak = reference
            .sensors_m
            .iter()
            .map(|s| s[k].abs())
            .fold(0.0, f64::max);
        let d = a
            .sensors_m
            .iter()
            .zip(&reference.sensors_m)
            .map(|(x, y)| (x[k] - y[k]).abs())
            .fold(0.0, f64::max);
        u = u.max(d / peak);
    }
    (f, u)
}
