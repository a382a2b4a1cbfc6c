//! One time step of the paper's gamma = 1 case at 80 km/h (dt = 1e-4 s, paper mesh).
//!
//! The model is stepped in place; when the vehicle nears the end of the 100 m run, the state
//! of t = 0 is restored (a copy of a few thousand numbers every 45,000 steps), so every
//! measured step is a step of the paper's run.

use criterion::{criterion_group, criterion_main, Criterion};
use railtwin_model::{Scenario, Simulation};

fn step(c: &mut Criterion) {
    let sc = Scenario::default();
    let mut sim = Simulation::new(&sc).expect("the paper scenario is valid");
    let start = sim.state().clone();
    let t_end_s = sc.run.n_steps() as f64 * sc.run.dt_s;
    let mut g = c.benchmark_group("paper_gamma1_80kmh");
    g.bench_function("step", |b| {
        b.iter(|| {
            if sim.time_s() >= t_end_s {
                sim.set_state(&start).expect("same model");
            }
            std::hint::black_box(sim.step().expect("the paper run converges"))
        })
    });
    g.finish();
}

criterion_group!(benches, step);
criterion_main!(benches);
