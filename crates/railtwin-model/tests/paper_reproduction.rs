//! The paper's Section 5 numbers (Wang, Mao & Hu 2015, as tabulated in docs/model.md),
//! reproduced with the paper's mesh within 1 %, and the carbody acceleration bursts at the
//! times the bogies cross the failed fastener.

use railtwin_model::{Scenario, Simulation};

const FSF_X_M: f64 = 65.2;

struct Run {
    time_s: Vec<f64>,
    f1_n: Vec<f64>,
    acc_m_s2: Vec<f64>,
    u_fsf_max_m: f64,
}

fn run(gamma: f64, speed_kmh: f64) -> Run {
    let mut sc = Scenario::default();
    sc.track.failed_fasteners[0].gamma = gamma;
    sc.run.speed_kmh = speed_kmh;
    let mut sim = Simulation::new(&sc).expect("paper scenario is valid");
    let n = sc.run.n_steps() as usize;
    let mut r = Run {
        time_s: Vec::with_capacity(n),
        f1_n: Vec::with_capacity(n),
        acc_m_s2: Vec::with_capacity(n),
        u_fsf_max_m: 0.0,
    };
    for _ in 0..n {
        sim.step().expect("paper case runs");
        r.time_s.push(sim.time_s());
        r.f1_n.push(sim.contact_force_n()[0]);
        r.acc_m_s2.push(sim.carbody_acceleration_m_s2());
        r.u_fsf_max_m = r.u_fsf_max_m.max(sim.rail_displacement_at_m(FSF_X_M));
    }
    r
}

fn max(v: &[f64]) -> f64 {
    v.iter().cloned().fold(f64::MIN, f64::max)
}

fn min(v: &[f64]) -> f64 {
    v.iter().cloned().fold(f64::MAX, f64::min)
}

fn within(name: &str, value: f64, paper: f64, rel: f64) {
    let e = (value - paper).abs() / paper;
    println!(
        "{name:<40} model {value:<12.6} reference {paper:<10.6} rel. diff {:.3} %",
        100.0 * e
    );
    assert!(
        e <= rel,
        "{name}: model {value}, paper {paper}, relative difference {e}"
    );
}

#[test]
fn paper_section5_numbers_within_one_percent() {
    let cases: Vec<(f64, Run)> = std::thread::scope(|s| {
        let h: Vec<_> = [0.0, 0.5, 1.0]
            .into_iter()
            .map(|g| s.spawn(move || (g, run(g, 80.0))))
            .collect();
        h.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let (r0, r05, r1) = (&cases[0].1, &cases[1].1, &cases[2].1);
    within(
        "contact force w1 min, gamma 0 [kN]",
        min(&r0.f1_n) / 1e3,
        67.52,
        0.01,
    );
    within(
        "contact force w1 max, gamma 0 [kN]",
        max(&r0.f1_n) / 1e3,
        69.76,
        0.01,
    );
    within(
        "contact force w1 max, gamma 0.5 [kN]",
        max(&r05.f1_n) / 1e3,
        70.15,
        0.01,
    );
    within(
        "contact force w1 max, gamma 1 [kN]",
        max(&r1.f1_n) / 1e3,
        70.71,
        0.01,
    );
    within(
        "rail displacement at FSF, gamma 0 [mm]",
        r0.u_fsf_max_m * 1e3,
        1.37,
        0.01,
    );
    within(
        "rail displacement at FSF, gamma 0.5 [mm]",
        r05.u_fsf_max_m * 1e3,
        1.63,
        0.01,
    );
    within(
        "rail displacement at FSF, gamma 1 [mm]",
        r1.u_fsf_max_m * 1e3,
        2.01,
        0.01,
    );
    // The failure makes every response grow monotonically with gamma (the paper's conclusion).
    assert!(max(&r0.f1_n) < max(&r05.f1_n) && max(&r05.f1_n) < max(&r1.f1_n));
    let a = |r: &Run| max(&r.acc_m_s2.iter().map(|a| a.abs()).collect::<Vec<_>>());
    assert!(a(r0) < a(r05) && a(r05) < a(r1));

    // One burst of carbody acceleration per bogie crossing the failed fastener. The bogie
    // centres pass it when x_front - lw = 65.2 m and x_front - 2 lt - lw = 65.2 m.
    let sc = Scenario::default();
    let v = sc.run.speed_m_s();
    let (lt, lw) = (
        sc.vehicle.bogie_half_spacing_m,
        sc.vehicle.axle_half_spacing_m,
    );
    let t_bogie = [(FSF_X_M + lw) / v, (FSF_X_M + 2.0 * lt + lw) / v];
    let diff: Vec<f64> = r1
        .acc_m_s2
        .iter()
        .zip(&r0.acc_m_s2)
        .map(|(a, b)| (a - b).abs())
        .collect();
    let peak = max(&diff);
    // The window: the time a wheel needs to travel the bogie's wheelbase plus ~3 m of rail
    // decay on each side.
    let half_window_s = (lw + 3.0) / v;
    for (k, tb) in t_bogie.iter().enumerate() {
        let in_burst: Vec<f64> = r1
            .time_s
            .iter()
            .zip(&diff)
            .filter(|(t, _)| (*t - tb).abs() <= half_window_s)
            .map(|(_, d)| *d)
            .collect();
        let burst = max(&in_burst);
        println!(
            "bogie {} burst at t = {tb:.3} s: {burst:.3e} m/s^2 (overall peak {peak:.3e})",
            k + 1
        );
        assert!(
            burst >= 0.5 * peak,
            "bogie {} crossing shows no burst",
            k + 1
        );
    }
    // Away from the crossings the failure changes the acceleration only a little: the carbody
    // response decays between the bursts (the secondary suspension is heavily damped).
    let quiet = r1
        .time_s
        .iter()
        .zip(&diff)
        .filter(|(t, _)| {
            t_bogie
                .iter()
                .all(|tb| (*t - tb).abs() > 3.0 * half_window_s)
                && **t < t_bogie[0]
        })
        .map(|(_, d)| *d)
        .fold(0.0, f64::max);
    println!("before the first crossing: {quiet:.3e} m/s^2");
    assert!(
        quiet < 0.01 * peak,
        "a burst before the vehicle reaches the failed fastener"
    );
}

#[test]
fn validation_case_62_kmh_four_peaks_at_the_wheel_passages() {
    let mut sc = Scenario::default();
    sc.track.failed_fasteners.clear();
    sc.run.speed_kmh = 62.0;
    let mut sim = Simulation::new(&sc).unwrap();
    let mut u = Vec::new();
    let mut t = Vec::new();
    for _ in 0..sc.run.n_steps() {
        sim.step().unwrap();
        t.push(sim.time_s());
        u.push(sim.rail_displacement_at_m(FSF_X_M));
    }
    // Local maxima above half the largest: one per wheelset, each when that wheel is over
    // the point.
    let top = max(&u);
    let peaks: Vec<f64> = (1..u.len() - 1)
        .filter(|&i| u[i] >= u[i - 1] && u[i] > u[i + 1] && u[i] > 0.5 * top)
        .map(|i| t[i])
        .collect();
    // Second method: quasi-static superposition of the four wheel loads on the Winkler beam
    // (continuous foundation k = kf / ls). Neighbouring wheels shift each peak, so the peaks
    // are not exactly at the wheel passages; the superposition predicts where they are.
    let v = sc.run.speed_m_s();
    let tr = &sc.track;
    let k = tr.fastener_stiffness_n_per_m / tr.fastener_spacing_m;
    let beta = (k / (4.0 * tr.rail_youngs_modulus_pa * tr.rail_second_moment_m4)).powf(0.25);
    let influence = |x: f64| {
        let b = beta * x.abs();
        (-b).exp() * (b.cos() + b.sin())
    };
    let offsets = sc.vehicle.wheelset_offsets_m();
    let quasi_static = |t: f64| -> f64 {
        offsets
            .iter()
            .map(|o| influence(sc.run.x_front_start_m + v * t + o - FSF_X_M))
            .sum()
    };
    let w: Vec<f64> = t.iter().map(|&ti| quasi_static(ti)).collect();
    let expected: Vec<f64> = (1..w.len() - 1)
        .filter(|&i| w[i] >= w[i - 1] && w[i] > w[i + 1] && w[i] > 0.5)
        .map(|i| t[i])
        .collect();
    println!("peaks at {peaks:?}, Winkler superposition peaks at {expected:?}");
    assert_eq!(expected.len(), 4);
    assert_eq!(peaks.len(), 4, "peaks at {peaks:?}");
    for (p, e) in peaks.iter().zip(&expected) {
        // within 5 cm of travel (the wheelbase is 2.2 m)
        assert!(
            (p - e).abs() * v < 0.05,
            "peak at {p} s, quasi-static peak at {e} s"
        );
    }
    // The peak deflection: the quasi-static Winkler superposition times P beta / (2k); the
    // discrete support and the dynamics at 62 km/h move it by about 1 %.
    let p = sc.vehicle.total_mass_kg() * sc.run.gravity_m_s2 / 4.0;
    let winkler_peak = p * beta / (2.0 * k) * w.iter().cloned().fold(0.0, f64::max);
    within(
        "rail displacement at 65.2 m, 62 km/h [mm]",
        top * 1e3,
        winkler_peak * 1e3,
        0.03,
    );
}
