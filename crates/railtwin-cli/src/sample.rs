//! One time point of a run, read from the model once and shared by the CSV writer, the run
//! summary and the plot traces (so each quantity is read and named in one place).

use railtwin_model::vehicle::VEHICLE_DOFS;
use railtwin_model::{Scenario, Simulation};

/// The outputs of the model at one time point. Buffers are sized once from the scenario, so
/// reading a sample does not allocate.
#[derive(Debug, Clone)]
pub struct Sample {
    /// Time, s.
    pub time_s: f64,
    /// Position of the leading wheelset, m.
    pub x_front_m: f64,
    /// Offsets of the four wheelsets from the leading one, m.
    pub wheelset_offsets_m: [f64; 4],
    /// Wheel/rail contact force of each wheelset, N.
    pub contact_force_n: [f64; 4],
    /// Vehicle displacements `[Zv, thv, Zt1, tht1, Zt2, tht2, Zw1..Zw4]`, m and rad
    /// (named by `vehicle::VEHICLE_DOF_NAMES`).
    pub vehicle_z: [f64; VEHICLE_DOFS],
    /// Vertical acceleration of the car body at its centre of mass, m/s^2.
    pub carbody_acc_m_s2: f64,
    /// Rail displacement under each wheelset, m.
    pub rail_u_wheels_m: [f64; 4],
    /// Positions of the rail sensors (`output.rail_sensors_x_m`), m.
    pub sensor_x_m: Vec<f64>,
    /// Rail displacement at each sensor, m.
    pub rail_u_sensors_m: Vec<f64>,
    /// Positions of the failed fasteners (`track.failed_fasteners[i].x_m`), m.
    pub failed_fastener_x_m: Vec<f64>,
    /// Rail displacement at each failed fastener, m.
    pub rail_u_failed_m: Vec<f64>,
    /// Coupling iterations of the step that ended at this time (0 at the static start).
    pub iterations: u32,
}

impl Sample {
    /// An empty sample with buffers sized for `sc`.
    pub fn new(sc: &Scenario) -> Self {
        let sensor_x_m = sc.output.rail_sensors_x_m.clone();
        let failed_fastener_x_m: Vec<f64> =
            sc.track.failed_fasteners.iter().map(|f| f.x_m).collect();
        Self {
            time_s: 0.0,
            x_front_m: 0.0,
            wheelset_offsets_m: sc.vehicle.wheelset_offsets_m(),
            contact_force_n: [0.0; 4],
            vehicle_z: [0.0; VEHICLE_DOFS],
            carbody_acc_m_s2: 0.0,
            rail_u_wheels_m: [0.0; 4],
            rail_u_sensors_m: vec![0.0; sensor_x_m.len()],
            sensor_x_m,
            rail_u_failed_m: vec![0.0; failed_fastener_x_m.len()],
            failed_fastener_x_m,
            iterations: 0,
        }
    }

    /// Reads the current outputs of `sim`.
    pub fn read(&mut self, sim: &Simulation) {
        self.time_s = sim.time_s();
        self.x_front_m = sim.x_front_m();
        self.contact_force_n = sim.contact_force_n();
        self.vehicle_z = sim.vehicle_displacement();
        self.carbody_acc_m_s2 = sim.carbody_acceleration_m_s2();
        self.rail_u_wheels_m = sim.rail_displacement_under_wheels_m();
        sim.sensor_displacements_m(&mut self.rail_u_sensors_m);
        for (u, &x) in self
            .rail_u_failed_m
            .iter_mut()
            .zip(&self.failed_fastener_x_m)
        {
            *u = sim.rail_displacement_at_m(x);
        }
        self.iterations = sim.iterations();
    }

    /// Position of wheelset `j` (0-based), m.
    pub fn wheelset_x_m(&self, j: usize) -> f64 {
        self.x_front_m + self.wheelset_offsets_m[j]
    }
}
