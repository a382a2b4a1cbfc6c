//! The moving window against the full-track solve.
//!
//! Both truncate the infinite rail: the paper's rail ends 25 m beyond the vehicle, the window
//! 25 m beyond the outer wheelsets. A long rail (ends 145 m beyond) is the reference for
//! both; the window must be about as faithful to it as the paper's own truncated rail.
//! (Flexural waves excited by the start and the sleeper passing travel at up to ~3 km/s and
//! decay only ~1/e per 20 m under the fastener damping, so neither truncation agrees with the
//! long rail to 1e-6: see the README's speed section.)

use railtwin_model::{FailedFastener, Scenario, Simulation};

struct History {
    force_n: Vec<[f64; 4]>,
    sensors_m: Vec<Vec<f64>>,
}

fn run(sc: &Scenario) -> History {
    let mut sim = Simulation::new(sc).unwrap();
    let n = sc.run.n_steps() as usize;
    let ns = sc.output.rail_sensors_x_m.len();
    let mut h = History {
        force_n: Vec::with_capacity(n),
        sensors_m: Vec::with_capacity(n),
    };
    for _ in 0..n {
        sim.step().unwrap();
        h.force_n.push(sim.contact_force_n());
        let mut u = vec![0.0; ns];
        sim.sensor_displacements_m(&mut u);
        h.sensors_m.push(u);
    }
    h
}

/// Largest relative difference of the contact forces, and of the sensor displacements
/// relative to each sensor's largest displacement.
fn difference(a: &History, reference: &History) -> (f64, f64) {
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

fn check(name: &str, sc: Scenario) {
    let mut long = sc.clone();
    long.track.x_start_m -= 120.0;
    long.track.x_end_m += 120.0;
    let mut win = sc.clone();
    win.run.moving_window = true;
    let (r_long, r_paper, r_win) = std::thread::scope(|s| {
        let a = s.spawn(|| run(&long));
        let b = s.spawn(|| run(&sc));
        (a.join().unwrap(), b.join().unwrap(), run(&win))
    });
    let (f_paper, u_paper) = difference(&r_paper, &r_long);
    let (f_win, u_win) = difference(&r_win, &r_long);
    let (f_wp, u_wp) = difference(&r_win, &r_paper);
    println!(
        "{name}: vs long rail: paper rail force {f_paper:.2e} sensors {u_paper:.2e}; window force {f_win:.2e} sensors {u_win:.2e}; window vs paper rail: force {f_wp:.2e} sensors {u_wp:.2e}"
    );
    assert!(f_paper > 0.0, "the truncation error cannot be exactly zero");
    assert!(
        f_win <= 3.0 * f_paper,
        "{name}: window contact-force error {f_win:e} exceeds 3x the paper rail's {f_paper:e}"
    );
    // Sensors: held outside the window, so they miss the faint waves that reach them there.
    // The allowed 1e-3 of the peak is 2 um on a 2 mm deflection, below the resolution of a
    // wayside displacement sensor.
    assert!(
        u_win <= 1e-3,
        "{name}: window sensor error {u_win:e} of the peak displacement"
    );
    assert!(f_wp.is_finite() && u_wp.is_finite());
}

#[test]
fn window_is_as_faithful_as_the_paper_rail_gamma_1() {
    let mut sc = Scenario::default();
    sc.output.rail_sensors_x_m = vec![10.0, 40.3, 65.2, 65.5, 80.0, 99.0];
    check("paper gamma 1", sc);
}

#[test]
fn window_is_as_faithful_as_the_paper_rail_with_ten_failed_fasteners() {
    let mut sc = Scenario::default();
    sc.track.failed_fasteners = (0..10)
        .map(|i| FailedFastener {
            x_m: -39.8 + 0.625 * f64::from(70 + 18 * i),
            gamma: 0.1 * f64::from(i + 1),
        })
        .collect();
    sc.output.rail_sensors_x_m = sc.track.failed_fasteners.iter().map(|f| f.x_m).collect();
    check("ten failed fasteners", sc);
}
