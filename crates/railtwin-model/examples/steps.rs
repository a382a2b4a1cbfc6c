//! Runs the paper gamma = 1 case (45,000 steps) several times and prints the fastest, or
//! N steps once (for instruction counting under callgrind).
use railtwin_model::{Scenario, Simulation};
fn main() {
    let mut sc = Scenario::default();
    sc.run.moving_window = std::env::var("WIN").is_ok();
    if let Some(n) = std::env::args().nth(1) {
        let n: usize = n.parse().unwrap();
        let mut sim = Simulation::new(&sc).unwrap();
        for _ in 0..n {
            sim.step().unwrap();
        }
        println!("{:?}", sim.contact_force_n());
        return;
    }
    let mut best = f64::MAX;
    for _ in 0..7 {
        let mut sim = Simulation::new(&sc).unwrap();
        let t = std::time::Instant::now();
        for _ in 0..sc.run.n_steps() {
            sim.step().unwrap();
        }
        best = best.min(t.elapsed().as_secs_f64());
    }
    println!(
        "window {}: best {:.1} ms, {:.3} us/step, window {} of {} DOFs",
        sc.run.moving_window,
        best * 1e3,
        best / sc.run.n_steps() as f64 * 1e6,
        0,
        0
    );
}
