//! The moving window against the full-track solve.
//!
//! Both truncate the infinite rail: the paper's rail ends 25 m beyond the vehicle, the window
//! 25 m beyond the outer wheelsets. A long rail (ends 145 m beyond) is the reference for
//! both; the window must be about as faithful to it as the paper's own truncated rail.
//! (Two rotation modes of the paper mesh, the pinned-pinned mode at 1.38 kHz and the mode with
//! equal rotations at every node, aliased to 3.6 kHz, have zero displacement at every fastener
//! node. The fastener dashpots, the only damping of the track, cannot damp them, so they cross the
//! whole rail and neither truncation agrees with the long rail to 1e-6: see the README's speed
//! section and `examples/window.rs`.)

use railtwin_model::{FailedFastener, Scenario, Simulation};

#[path = "common/history.rs"]
mod history;
use history::{difference, History};

fn run(sc: &Scenario) -> History {
    let mut sim = Simulation::new(sc).unwrap();
    let mut h = History::default();
    for _ in 0..sc.run.n_steps() {
        sim.step().unwrap();
        h.record(&sim);
    }
    h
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

/// The two modes named above are exact eigenmodes of the paper mesh away from its ends, with
/// zero displacement at every node, so the fastener springs and dashpots do not act on them.
/// Analytic values from the Hermite element matrices with `u = 0` at the nodes: per node, the
/// stiffness row is `(E I / ls) (2 th_{k-1} + 8 th_k + 2 th_{k+1})` and the consistent-mass row
/// `(m ls^3 / 420) (-3 th_{k-1} + 8 th_k - 3 th_{k+1})`; alternating rotations give
/// `omega^2 = 4 / (14 / 420) E I / (m ls^4) = 120 E I / (m ls^4)` (the pinned-pinned mode),
/// equal rotations `12 / (2 / 420) = 2520`.
#[test]
fn rotation_modes_of_the_paper_mesh_are_undamped_eigenmodes() {
    let sc = Scenario::default();
    let rail = railtwin_model::rail::RailBeam::new(&sc);
    let t = &sc.track;
    let ls = t.fastener_spacing_m;
    let unit =
        t.rail_youngs_modulus_pa * t.rail_second_moment_m4 / (t.rail_mass_kg_per_m * ls.powi(4));
    let n = rail.n_dofs();
    for (sign, factor) in [(-1.0_f64, 120.0), (1.0, 2520.0)] {
        // DOFs u, th per interior node: u = 0, th = sign^node.
        let phi: Vec<f64> = (0..n)
            .map(|i| {
                if i % 2 == 1 {
                    sign.powi((i / 2) as i32)
                } else {
                    0.0
                }
            })
            .collect();
        let (mut k_phi, mut m_phi) = (vec![0.0; n], vec![0.0; n]);
        rail.stiffness.mul_vec(&phi, &mut k_phi);
        rail.mass.mul_vec(&phi, &mut m_phi);
        let omega2 = factor * unit;
        let scale = k_phi.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
        // Rows away from the clamped ends (two nodes in from each).
        for i in 4..n - 4 {
            let r = (k_phi[i] - omega2 * m_phi[i]).abs() / scale;
            assert!(r < 1e-12, "mode {factor}: row {i}: residual {r:e}");
            assert!(
                rail.damping_diag[i] * phi[i] == 0.0,
                "mode {factor}: a dashpot acts on DOF {i}"
            );
        }
        let f_hz = omega2.sqrt() / (2.0 * std::f64::consts::PI);
        // The frequencies the README quotes (1.48 kHz and 6.8 kHz before Newmark's period
        // elongation).
        let quoted = if factor == 120.0 { 1476.0 } else { 6761.0 };
        assert!((f_hz - quoted).abs() < 1.0, "mode {factor}: {f_hz} Hz");
    }
}
