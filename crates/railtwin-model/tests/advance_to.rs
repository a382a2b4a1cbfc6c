//! `Simulation::advance_to` never takes an internal step shorter than 1 % of dt (issue 10: a
//! communication point 2e-13 s past a whole number of steps used to give a 2e-13 s Newmark
//! step, which blows up), and a target a whole number of steps away within rounding gives
//! exactly the full steps.

use railtwin_model::simulation::{MIN_STEP_FRACTION, TIME_SNAP_FRACTION};
use railtwin_model::{Scenario, Simulation};

fn sim() -> Simulation {
    Simulation::new(&Scenario::default()).unwrap()
}

/// `n` plain full steps.
fn stepped(n: u64) -> Simulation {
    let mut s = sim();
    for _ in 0..n {
        s.step().unwrap();
    }
    s
}

#[test]
fn rounding_noise_on_the_target_gives_exactly_the_full_steps() {
    let dt = Scenario::default().run.dt_s;
    let n = 2000;
    let reference = stepped(n);
    for noise in [2e-13, -2e-13, 0.5 * TIME_SNAP_FRACTION * dt] {
        let mut s = sim();
        let taken = s.advance_to(n as f64 * dt + noise).unwrap();
        assert_eq!(taken as u64, n, "noise {noise:e}");
        // The same states to the last bit: no sliver of a step was taken.
        assert_eq!(s.state(), reference.state(), "noise {noise:e}");
    }
}

#[test]
fn a_short_rest_is_folded_into_the_last_full_step() {
    let dt = Scenario::default().run.dt_s;
    let n = 2000;
    for frac in [1e-5, 1e-3, 0.5 * MIN_STEP_FRACTION] {
        let target = n as f64 * dt + frac * dt;
        let mut s = sim();
        let taken = s.advance_to(target).unwrap();
        // n - 1 full steps and one of dt + rest.
        assert_eq!(taken as u64, n, "rest {frac} dt");
        assert_eq!(s.time_s(), target, "lands on the target");
        // After the rest the run goes on like the plain one, shifted in time by the rest: the
        // difference is about the force's rate of change (1e6 N/s at most, at the failed
        // fastener) times the rest, under 1e-5 relative at 1 % of dt (a 1e-13 s step gave
        // orders of magnitude more).
        let mut plain = stepped(n);
        for k in 1..=500 {
            s.advance_to(target + k as f64 * dt).unwrap();
            plain.step().unwrap();
            let (a, b) = (s.contact_force_n()[0], plain.contact_force_n()[0]);
            assert!(
                (a - b).abs() <= 2e-5 * b.abs(),
                "rest {frac} dt, step {k}: {a} vs {b}"
            );
        }
        assert!(s.carbody_acceleration_m_s2().abs() < 1.0);
    }
}

#[test]
fn a_target_less_than_the_shortest_step_ahead_waits() {
    let dt = Scenario::default().run.dt_s;
    let mut s = stepped(100);
    let t0 = s.time_s();
    let before = s.state().clone();
    assert_eq!(s.advance_to(t0 + 0.5 * MIN_STEP_FRACTION * dt).unwrap(), 0);
    assert_eq!(s.state(), &before);
    // The next target, 1.5 % of dt ahead: one partial step that lands on it.
    let t1 = t0 + 1.5 * MIN_STEP_FRACTION * dt;
    assert_eq!(s.advance_to(t1).unwrap(), 1);
    assert_eq!(s.time_s(), t1);
}

#[test]
fn a_rest_of_one_percent_or_more_is_one_partial_step_as_before() {
    let dt = Scenario::default().run.dt_s;
    for frac in [MIN_STEP_FRACTION, 0.3, 0.99] {
        let mut s = sim();
        let target = 20.0 * dt + frac * dt;
        assert_eq!(s.advance_to(target).unwrap(), 21, "rest {frac} dt");
        assert_eq!(s.time_s(), target);
    }
}
