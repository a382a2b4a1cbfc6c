//! How far the moving window is from the full-track solve, and why: the numbers of the README's
//! speed section. `cargo run --release -p railtwin-model --example window`
//!
//! 1. The paper's rail (ends 25 m beyond the vehicle) against a long rail (ends 145 m beyond):
//!    the reference itself is a truncation.
//! 2. The window against the full paper rail for margins of 25 to 130 m: the largest relative
//!    contact-force difference and the largest sensor difference relative to the sensor's peak.
//! 3. The full rail for the start-up, then the window: what is left once the start-up waves
//!    have gone (the rail outside the window is put at rest at the switch, as the window
//!    assumes).
use railtwin_model::{Scenario, Simulation};

#[path = "../tests/common/history.rs"]
mod history;
use history::{difference, History};

/// Runs `sc`; with `full_until_step`, the whole rail is solved up to that step and the
/// scenario's own (windowed) solve continues from its state. Also returns us per step.
fn run(sc: &Scenario, full_until_step: u64) -> (History, f64) {
    let mut full = sc.clone();
    full.run.moving_window = false;
    let mut sim = Simulation::new(if full_until_step > 0 { &full } else { sc }).unwrap();
    let mut h = History::default();
    let t = std::time::Instant::now();
    for i in 0..sc.run.n_steps() {
        if i == full_until_step && full_until_step > 0 {
            sim = switch_to_window(sc, &sim);
        }
        sim.step().unwrap();
        h.record(&sim);
    }
    (h, t.elapsed().as_secs_f64() / sc.run.n_steps() as f64 * 1e6)
}

/// A windowed model of `sc` that continues the full-rail run `from`, with the rail beyond the
/// window's margins at rest.
fn switch_to_window(sc: &Scenario, from: &Simulation) -> Simulation {
    let mut st = from.state().clone();
    let xw = from.wheelset_x_m();
    // The window's margin and the slack it keeps ahead (four fastener spacings).
    let reach = sc.run.window_margin_m + 4.0 * sc.track.fastener_spacing_m;
    for i in 0..st.rail_q.len() {
        // DOFs are `u, th` per interior node: DOF i belongs to node i / 2 + 1.
        let x = from.rail().node_x_m(i / 2 + 1);
        if x > xw[0] + reach || x < xw[3] - reach {
            (st.rail_q[i], st.rail_v[i], st.rail_a[i]) = (0.0, 0.0, 0.0);
        }
    }
    let mut sim = Simulation::new(sc).unwrap();
    sim.set_state(&st).unwrap();
    sim
}

fn main() {
    let mut paper = Scenario::default();
    paper.output.rail_sensors_x_m = vec![10.0, 25.0, 40.3, 55.0, 65.2, 65.5, 80.0, 90.0, 99.0];
    let (full, full_us) = run(&paper, 0);
    let mut long = paper.clone();
    long.track.x_start_m -= 120.0;
    long.track.x_end_m += 120.0;
    let (f, u) = difference(&full, &run(&long, 0).0);
    println!("1. paper rail vs rail with ends 145 m beyond: force {f:.1e}, sensors {u:.1e}");
    println!("2. window vs full paper rail ({:.2} us/step):", full_us);
    for margin in [25.0, 40.0, 60.0, 80.0, 100.0, 130.0] {
        let mut w = paper.clone();
        w.run.moving_window = true;
        w.run.window_margin_m = margin;
        let (h, us) = run(&w, 0);
        let (f, u) = difference(&h, &full);
        println!(
            "   margin {margin:5.1} m: force {f:.1e}, sensors {u:.1e}, {:.2} us/step",
            us
        );
    }
    println!("3. full paper rail until t0, then the window, vs the full paper rail:");
    let dt = paper.run.dt_s;
    for t0_s in [0.05, 0.2] {
        for margin in [25.0, 40.0, 60.0] {
            let mut w = paper.clone();
            w.run.moving_window = true;
            w.run.window_margin_m = margin;
            let (f, u) = difference(&run(&w, (t0_s / dt).round() as u64).0, &full);
            println!("   t0 {t0_s} s, margin {margin:4.1} m: force {f:.1e}, sensors {u:.1e}");
        }
    }
}
