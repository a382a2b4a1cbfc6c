//! Sensitivities carried only while the vehicle is within a reach of each fastener
//! ([`Sensitivities::set_reach`]) against the same sensitivities carried through the whole
//! run: the truncation error falls fast with the reach (the influence of a fastener decays
//! as `exp(-beta x)`, `beta` about 1 /m, and the vehicle's response to it decays after the
//! vehicle has passed), and a parameter on every fastener is carried throughout.
//!
//! The error of a read-out is `|s_reach - s|_inf / |s|_inf` over the run and the
//! parameters, for the on-board read-outs (contact force, wheelset acceleration, rail
//! deflection under the wheel, of the front and rear wheelsets) and a wayside one (rail
//! displacement at a point).

use railtwin_model::{FastenerTerm, Scenario, Sensitivities, Simulation, SupportParam};

fn case() -> Scenario {
    let mut sc = Scenario::default();
    // rail -9.8 .. 85.2 m (on the node grid), vehicle front from 30 m for 30 m
    sc.track.x_start_m = -9.8;
    sc.track.x_end_m = 85.2;
    sc.run.x_front_start_m = 30.0;
    sc.run.distance_m = 30.0;
    sc
}

/// Every read-out, per parameter, over the run: `[readout][step * m + p]`.
fn run(reach: Option<f64>, rows: Option<f64>) -> (Vec<Vec<f64>>, Vec<usize>) {
    let sc = case();
    let mut sim = Simulation::new(&sc).unwrap();
    let rail = sim.rail().clone();
    let kf = sc.track.fastener_stiffness_n_per_m;
    let cf = sc.track.fastener_damping_n_s_per_m;
    // the fasteners from 20 to 65 m, and a global stiffness factor
    let mut params: Vec<SupportParam> = rail
        .fasteners
        .iter()
        .enumerate()
        .filter(|(_, f)| f.x_m >= 20.0 && f.x_m <= 65.0)
        .map(|(i, _)| SupportParam {
            terms: vec![FastenerTerm {
                fastener: i,
                dk_n_per_m: -kf,
                dc_n_s_per_m: -cf,
            }],
            profile: None,
        })
        .collect();
    params.push(SupportParam::stiffness_scale(&rail, 1.0));
    let m = params.len();
    let mut sens = Sensitivities::of_support(&sim, &params).unwrap();
    if let Some(r) = reach {
        sens.set_reach(&sim, r);
    }
    if let Some(w) = rows {
        sens.set_row_window(&sim, w).unwrap();
    }
    let point = rail.locate(45.0);
    let mut out = vec![Vec::new(); 7];
    let mut active = Vec::new();
    let mut buf = vec![0.0; m];
    let steps = sc.run.n_steps();
    for k in 0..=steps {
        if k > 0 {
            sim.step().unwrap();
            sens.step(&sim).unwrap();
            active.push(sens.active_params());
        }
        if k % 10 != 0 {
            continue;
        }
        for (i, w) in [0usize, 3].into_iter().enumerate() {
            sens.contact_force(w, &mut buf);
            out[3 * i].extend_from_slice(&buf);
            sens.wheelset_acceleration(w, &mut buf);
            out[3 * i + 1].extend_from_slice(&buf);
            sens.rail_displacement_under_wheel(w, &mut buf);
            out[3 * i + 2].extend_from_slice(&buf);
        }
        sens.rail_displacement(&point, &mut buf);
        out[6].extend_from_slice(&buf);
    }
    (out, active)
}

fn error(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| {
            let scale = y.iter().fold(0.0f64, |s, v| s.max(v.abs()));
            x.iter()
                .zip(y)
                .fold(0.0f64, |s, (u, v)| s.max((u - v).abs()))
                / scale
        })
        .fold(0.0, f64::max)
}

/// The reach: a convergence argument (the error falls as the reach grows, and is small at
/// the 12 m the identification uses) and fewer columns carried.
#[test]
fn truncation_error_falls_with_the_reach() {
    let (full, _) = run(None, None);
    let mut errors = Vec::new();
    for reach in [4.0, 8.0, 12.0] {
        let (r, active) = run(Some(reach), None);
        let e = error(&r, &full);
        let mean_active = active.iter().sum::<usize>() as f64 / active.len() as f64;
        let per: Vec<String> = (0..7)
            .map(|i| format!("{:.1e}", error(&r[i..i + 1], &full[i..i + 1])))
            .collect();
        eprintln!(
            "reach {reach} m: error {e:.3e}, {mean_active:.1} of 74 parameters carried on average; per read-out (F w1, a w1, u w1, F w4, a w4, u w4, wayside u): {}",
            per.join(", ")
        );
        assert!(mean_active < 74.0, "the reach carries fewer parameters");
        errors.push(e);
    }
    assert!(
        errors.windows(2).all(|w| w[1] < w[0]),
        "the error falls with the reach: {errors:?}"
    );
    assert!(errors[2] < 5e-3, "12 m leaves {:.2e}", errors[2]);
}

/// The row window: the error falls as the margin grows, and is a few per cent at the 20 m a
/// line's segments use (waves reflected at the window's edges).
#[test]
fn truncation_error_falls_with_the_row_window() {
    let (full, _) = run(None, None);
    let mut errors = Vec::new();
    for margin in [10.0, 20.0, 30.0] {
        let (r, _) = run(None, Some(margin));
        let e = error(&r, &full);
        let per: Vec<String> = (0..7)
            .map(|i| format!("{:.1e}", error(&r[i..i + 1], &full[i..i + 1])))
            .collect();
        eprintln!(
            "row margin {margin} m: error {e:.3e}; per read-out {}",
            per.join(", ")
        );
        errors.push(e);
    }
    assert!(
        errors.windows(2).all(|w| w[1] < w[0]),
        "the error falls with the margin: {errors:?}"
    );
    assert!(errors[1] < 5e-2, "20 m leaves {:.2e}", errors[1]);
    // both truncations at once: no worse than the larger of the two alone
    let (r, _) = run(Some(12.0), Some(20.0));
    let both = error(&r, &full);
    eprintln!("reach 12 m and row margin 20 m: error {both:.3e}");
    assert!(both < 5e-2);
}
