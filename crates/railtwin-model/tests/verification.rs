//! Every analytic and convergence check of `railtwin_model::verify` must pass.

use railtwin_model::verify::{self, Check};

fn assert_all(checks: Vec<Check>) {
    assert!(!checks.is_empty());
    for c in &checks {
        println!(
            "{:<45} value {:<14.8e} reference {:<14.8e} error {:.2e} (tol {:.0e})  {}",
            c.name, c.value, c.reference, c.error, c.tolerance, c.what
        );
    }
    for c in &checks {
        assert!(c.passed(), "{} failed: {c:?}", c.name);
    }
}

#[test]
fn newmark_sdof_free_vibration_second_order() {
    assert_all(verify::newmark_sdof_free_vibration());
}

#[test]
fn newmark_sdof_forced_vibration_second_order() {
    assert_all(verify::newmark_sdof_forced_vibration());
}

#[test]
fn rail_element_matrices_rigid_modes() {
    assert_all(verify::rail_element_rigid_modes());
}

#[test]
fn rail_static_winkler_converges() {
    assert_all(verify::rail_static_winkler());
}

#[test]
fn rail_static_point_load_over_fastener_matches_transfer_matrix() {
    assert_all(verify::rail_static_discrete_support());
}

#[test]
fn vehicle_static_wheel_loads_are_weight_over_four() {
    assert_all(verify::vehicle_static_wheel_loads());
}

#[test]
fn vehicle_matrices_match_equations_1_to_10() {
    assert_all(verify::vehicle_matrices_match_paper());
}

#[test]
fn static_start_has_zero_acceleration() {
    assert_all(verify::static_start_zero_acceleration());
}

#[test]
fn coupled_model_converges_at_second_order_in_dt() {
    assert_all(verify::coupled_model_time_step_order());
}

#[test]
fn forced_sdof_closed_form_satisfies_initial_conditions() {
    // The closed form used as reference must start from rest: u(0) = 0, and u'(0) = 0 by a
    // central difference.
    let (m, c, k, f0, w) = (900.0, 3000.0, 3.5e6, 1.0e4, 44.0);
    let u0 = verify::forced_sdof_exact(m, c, k, f0, w, 0.0);
    let h = 1e-7;
    let v0 = (verify::forced_sdof_exact(m, c, k, f0, w, h)
        - verify::forced_sdof_exact(m, c, k, f0, w, -h))
        / (2.0 * h);
    assert!(u0.abs() < 1e-15, "u(0) = {u0}");
    assert!(v0.abs() < 1e-8, "u'(0) = {v0}");
}
