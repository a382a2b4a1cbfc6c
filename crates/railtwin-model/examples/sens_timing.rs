use railtwin_model::{Scenario, Sensitivities, Simulation};
fn main() {
    let mut sc = Scenario::default();
    sc.track.failed_fasteners.clear();
    sc.run.x_front_start_m = 35.0;
    sc.run.distance_m = 70.0;
    let p: usize = std::env::args()
        .nth(1)
        .map(|v| v.parse().unwrap())
        .unwrap_or(40);
    let mut sim = Simulation::new(&sc).unwrap();
    let idx: Vec<usize> = (0..p).map(|k| 120 + k).collect();
    let mut s = Sensitivities::new(&sim, &idx).unwrap();
    let t0 = std::time::Instant::now();
    let n = 2000;
    for _ in 0..n {
        sim.step().unwrap();
    }
    let tp = t0.elapsed().as_secs_f64();
    let mut sim = Simulation::new(&sc).unwrap();
    let t0 = std::time::Instant::now();
    for _ in 0..n {
        sim.step().unwrap();
        s.step(&sim).unwrap();
    }
    let ts = t0.elapsed().as_secs_f64();
    println!(
        "dofs {} P {p}: primal {:.2} us/step, primal+sens {:.2} us/step, {:.3} us/step/param",
        sim.rail().n_dofs(),
        tp / n as f64 * 1e6,
        ts / n as f64 * 1e6,
        (ts - tp) / n as f64 * 1e6 / p as f64
    );
}
