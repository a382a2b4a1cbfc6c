use railtwin_model::{Scenario, Simulation};
fn main() {
    for (gamma, speed) in [(0.0, 80.0), (0.5, 80.0), (1.0, 80.0), (0.0, 62.0)] {
        let mut sc = Scenario::default();
        sc.run.moving_window = std::env::var("WIN").is_ok();
        sc.track.failed_fasteners[0].gamma = gamma;
        sc.run.speed_kmh = speed;
        if let Some(n) = std::env::args().nth(1) {
            sc.track.elements_per_spacing = n.parse().unwrap();
        }
        if let Some(dt) = std::env::args().nth(2) {
            sc.run.dt_s = dt.parse().unwrap();
        }
        let mut sim = Simulation::new(&sc).unwrap();
        let n = sc.run.n_steps();
        let (mut fmin, mut fmax, mut fall, mut umax, mut amax) = (f64::MAX, 0f64, 0f64, 0f64, 0f64);
        let t0 = std::time::Instant::now();
        let mut its = 0u64;
        println!(
            "t0: f={:?} u_fsf={:.4e} acc={:e}",
            sim.contact_force_n(),
            sim.rail_displacement_at_m(65.2),
            sim.carbody_acceleration_m_s2()
        );
        for _ in 0..n {
            let info = sim.step().unwrap();
            its += info.iterations as u64;
            let f = sim.contact_force_n();
            fmin = fmin.min(f[0]);
            fmax = fmax.max(f[0]);
            fall = fall.max(f.iter().cloned().fold(0.0, f64::max));
            umax = umax.max(sim.rail_displacement_at_m(65.2));
            amax = amax.max(sim.carbody_acceleration_m_s2().abs());
        }
        let el = t0.elapsed().as_secs_f64();
        println!("gamma={gamma} v={speed}: F1 {:.2}-{:.2} kN, Fmax {:.2} kN, u_fsf {:.4} mm, acc {:.4e} m/s2, {:.2} us/step, its/step {:.2}",
            fmin/1e3, fmax/1e3, fall/1e3, umax*1e3, amax, el/n as f64*1e6, its as f64/n as f64);
    }
}
