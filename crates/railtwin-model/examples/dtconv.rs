use railtwin_model::{Scenario, Simulation};
fn main() {
    let t_end = 2.4;
    let mut vals = vec![];
    for dt in [8e-4, 4e-4, 2e-4, 1e-4, 5e-5, 2.5e-5] {
        let mut sc = Scenario::default();
        sc.run.dt_s = dt;
        sc.run.moving_window = true;
        let mut sim = Simulation::new(&sc).unwrap();
        let n = (t_end / dt).round() as usize;
        for _ in 0..n {
            sim.step().unwrap();
        }
        let f = sim.contact_force_n()[0];
        let u = sim.rail_displacement_under_wheels_m()[0];
        let a = sim.carbody_acceleration_m_s2();
        println!(
            "dt {dt:e}: t {} f1 {f:.9} u {u:.12e} acc {a:.9e}",
            sim.time_s()
        );
        vals.push((f, u, a));
    }
    for w in vals.windows(3) {
        let o = ((w[0].0 - w[1].0) / (w[1].0 - w[2].0)).abs().log2();
        let ou = ((w[0].1 - w[1].1) / (w[1].1 - w[2].1)).abs().log2();
        let oa = ((w[0].2 - w[1].2) / (w[1].2 - w[2].2)).abs().log2();
        println!("order f {o:.3} u {ou:.3} acc {oa:.3}");
    }
}
