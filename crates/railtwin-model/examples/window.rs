//! The moving window and the paper's rail against a long rail (ends 145 m beyond the vehicle):
//! the relative contact-force and FSF-displacement differences per fifth of the run, as in the
//! README's speed section. `cargo run --release -p railtwin-model --example window`
use railtwin_model::{Scenario, Simulation};
fn run(sc: &Scenario) -> (Vec<f64>, Vec<f64>) {
    let mut s = Simulation::new(sc).unwrap();
    let mut f = Vec::new();
    let mut u = Vec::new();
    for _ in 0..sc.run.n_steps() {
        s.step().unwrap();
        f.push(s.contact_force_n()[0]);
        u.push(s.rail_displacement_at_m(65.2));
    }
    (f, u)
}
fn cmp(name: &str, a: &(Vec<f64>, Vec<f64>), b: &(Vec<f64>, Vec<f64>)) {
    let n = a.0.len();
    let mut ef = [0.0f64; 5];
    let mut eu = [0.0f64; 5];
    let umax = b.1.iter().cloned().fold(0.0, f64::max);
    for i in 0..n {
        let k = i * 5 / n;
        ef[k] = ef[k].max((a.0[i] - b.0[i]).abs() / b.0[i]);
        eu[k] = eu[k].max((a.1[i] - b.1[i]).abs() / umax);
    }
    println!(
        "{name}: force err per fifth {:?}  u_fsf err {:?}",
        ef.map(|e| format!("{e:.1e}")),
        eu.map(|e| format!("{e:.1e}"))
    );
}
fn main() {
    let base = Scenario::default();
    let mut long = base.clone();
    long.track.x_start_m = -39.8 - 40.0;
    long.track.x_end_m = 125.2 + 40.0;
    let mut vlong = base.clone();
    vlong.track.x_start_m = -39.8 - 120.0;
    vlong.track.x_end_m = 125.2 + 120.0;
    let rb = run(&base);
    let rl = run(&long);
    let rv = run(&vlong);
    cmp("full 25 m ends vs 145 m ends", &rb, &rv);
    cmp("full 65 m ends vs 145 m ends", &rl, &rv);
    for margin in [18.5, 25.0, 35.0] {
        let mut wl = vlong.clone();
        wl.run.moving_window = true;
        wl.run.window_margin_m = margin;
        let mut w = base.clone();
        w.run.moving_window = true;
        w.run.window_margin_m = margin;
        cmp(
            &format!("window {margin} m on 145 m ends vs 145 m ends"),
            &run(&wl),
            &rv,
        );
        cmp(
            &format!("window {margin} m on paper rail vs full paper rail"),
            &run(&w),
            &rb,
        );
        let t = std::time::Instant::now();
        run(&w);
        println!(
            "   {:.2} us/step",
            t.elapsed().as_secs_f64() / w.run.n_steps() as f64 * 1e6
        );
    }
}
