//! Per-fastener stiffness factors (`[[track.fastener_stiffness]]`): a point load over a
//! fastener of factor s gives the deflection of the transfer-matrix solution whose centre
//! spring is s k_f (an independent method), and s = 1 - gamma equals gamma in statics.

use railtwin_model::rail::RailBeam;
use railtwin_model::verify::discrete_beam_transfer_matrix;
use railtwin_model::{FailedFastener, FastenerStiffness, Scenario};

fn rail(factor: Option<f64>, gamma: Option<f64>) -> RailBeam {
    let mut sc = Scenario::default();
    sc.track.failed_fasteners.clear();
    sc.track.first_fastener_x_m = 0.0;
    sc.track.x_start_m = -15.0;
    sc.track.x_end_m = 15.0;
    sc.run.distance_m = 5.0;
    if let Some(f) = factor {
        sc.track.fastener_stiffness.push(FastenerStiffness {
            x_m: 0.0,
            factor: f,
            damping_factor: 1.0,
        });
    }
    if let Some(g) = gamma {
        sc.track
            .failed_fasteners
            .push(FailedFastener { x_m: 0.0, gamma: g });
    }
    sc.validate().unwrap();
    RailBeam::new(&sc)
}

fn deflection_under_load(r: &RailBeam, p: f64) -> f64 {
    let mut u = vec![0.0; r.n_dofs()];
    r.locate(0.0).spread(p, &mut u);
    r.stiffness.factor().unwrap().solve_in_place(&mut u);
    r.locate(0.0).interpolate(&u)
}

#[test]
fn stiffness_factor_matches_transfer_matrix() {
    let t = Scenario::default().track;
    let ei = t.rail_youngs_modulus_pa * t.rail_second_moment_m4;
    let p = 68.6e3;
    for s in [0.3, 1.0, 2.5] {
        let fe = deflection_under_load(&rail(Some(s), None), p);
        let tm = discrete_beam_transfer_matrix(
            p,
            ei,
            t.fastener_stiffness_n_per_m,
            s * t.fastener_stiffness_n_per_m,
            t.fastener_spacing_m,
            24,
            0,
        );
        assert!(
            (fe - tm).abs() <= 1e-9 * tm,
            "factor {s}: FE {fe} vs transfer matrix {tm}"
        );
    }
    // a stiffer fastener deflects less than a nominal one
    let nominal = deflection_under_load(&rail(None, None), p);
    assert!(deflection_under_load(&rail(Some(2.5), None), p) < nominal);
}

#[test]
fn stiffness_factor_one_minus_gamma_equals_gamma_in_statics() {
    let p = 68.6e3;
    let a = deflection_under_load(&rail(Some(0.4), None), p);
    let b = deflection_under_load(&rail(None, Some(0.6)), p);
    assert!((a - b).abs() <= 1e-14 * b, "{a} vs {b}");
}

#[test]
fn stiffness_factor_out_of_range_is_rejected() {
    let mut sc = Scenario::default();
    sc.track.fastener_stiffness.push(FastenerStiffness {
        x_m: 65.2,
        factor: -0.1,
        damping_factor: 1.0,
    });
    let e = sc.validate().unwrap_err().to_string();
    assert!(
        e.contains("track.fastener_stiffness[0].factor") && e.contains("-0.1"),
        "{e}"
    );
    let mut sc = Scenario::default();
    sc.track.fastener_stiffness.push(FastenerStiffness {
        x_m: 65.3,
        factor: 1.2,
        damping_factor: 1.0,
    });
    let e = sc.validate().unwrap_err().to_string();
    assert!(
        e.contains("track.fastener_stiffness[0].x_m") && e.contains("65.2"),
        "{e}"
    );
}
