//! Physics through the FMU interface: sub-stepping, irregularity input, early stop.

mod common;

use railtwin_host::{InstantiateOptions, StepResult};

#[test]
fn communication_steps_of_any_length_land_on_the_communication_point() {
    // The vehicle moves at 80/3.6 m/s: x_front at each communication point tells the time
    // the model reached. Steps of 0.37 ms, 12.3 ms and 0.05 ms (shorter than dt = 0.1 ms).
    let fmu = common::open();
    let mut inst = common::initialized(&fmu, "land", 1.0, |_| {});
    let v = 80.0 / 3.6;
    let mut t = 0.0;
    for &h in [3.7e-4, 1.23e-2, 5e-5, 1e-3, 0.1].iter().cycle().take(25) {
        assert_eq!(inst.do_step(t, h).unwrap(), StepResult::Completed);
        t += h;
        let x = inst.get_real_by_name("x_front_m").unwrap();
        assert!(
            (x - v * t).abs() <= 1e-9,
            "t = {t}: x_front = {x}, expected {}",
            v * t
        );
    }
}

#[test]
fn uniform_irregularity_shifts_the_vehicle_rigidly_and_keeps_the_loads() {
    // A dip r under all four wheels, held from the start: the static equilibrium is the same
    // rail deflection and contact forces, with every vehicle body r lower.
    let r = 2e-3;
    let fmu = common::open();
    let mut flat = common::initialized(&fmu, "flat", 1.0, |_| {});
    let mut dip = common::initialized(&fmu, "dip", 1.0, |i| {
        for j in 1..=4 {
            i.set_real_by_name(&format!("rail_irregularity_m[{j}]"), r)
                .unwrap();
        }
    });
    for inst in [&mut flat, &mut dip] {
        for n in 0..50 {
            inst.do_step(n as f64 * 1e-3, 1e-3).unwrap();
        }
    }
    for j in 1..=4 {
        let f0 = flat
            .get_real_by_name(&format!("contact_force_n[{j}]"))
            .unwrap();
        let f1 = dip
            .get_real_by_name(&format!("contact_force_n[{j}]"))
            .unwrap();
        assert!(common::close(f0, f1, 1e-9), "wheelset {j}: {f0} vs {f1}");
        let z0 = flat
            .get_real_by_name(&format!("wheelset_displacement_m[{j}]"))
            .unwrap();
        let z1 = dip
            .get_real_by_name(&format!("wheelset_displacement_m[{j}]"))
            .unwrap();
        assert!(
            (z1 - z0 - r).abs() < 1e-9,
            "wheelset {j}: shift {} m",
            z1 - z0
        );
    }
    let c0 = flat.get_real_by_name("carbody_displacement_m").unwrap();
    let c1 = dip.get_real_by_name("carbody_displacement_m").unwrap();
    assert!((c1 - c0 - r).abs() < 1e-9);
}

#[test]
fn vehicle_at_the_rail_end_is_an_early_stop_with_discard() {
    // Front wheelset starts 5.2 m before the rail end at 125.2 m: it leaves the rail after
    // 5.2 / (80 / 3.6) = 0.234 s.
    let fmu = common::open();
    let opts = InstantiateOptions {
        logging_on: true,
        ..InstantiateOptions::new("end")
    };
    let mut inst = common::initialized_with(&fmu, opts, 1.0, |i| {
        i.set_real_by_name("run.x_front_start_m", 120.0).unwrap();
    });
    let h = 1e-2;
    let mut stopped_at = None;
    for n in 0..100 {
        match inst.do_step(n as f64 * h, h).unwrap() {
            StepResult::Completed => {}
            StepResult::Discarded => {
                stopped_at = Some(n as f64 * h);
                break;
            }
        }
    }
    let t_step = stopped_at.expect("the run must stop at the rail end");
    assert!(
        (t_step - 0.23).abs() < 1e-9,
        "stopped in the step from {t_step}"
    );
    assert!(inst.terminated().unwrap());
    let t_last = inst.last_successful_time().unwrap();
    let t_leave = 5.2 / (80.0 / 3.6);
    assert!(
        t_last <= t_leave && t_last > t_leave - 1e-4 - 1e-12,
        "last successful time {t_last}"
    );
    let log = inst.log_messages();
    assert!(
        log.iter()
            .any(|m| m.status == 2 && m.message.contains("left the rail")),
        "{log:?}"
    );
    // After the early stop the host terminates cleanly.
    inst.terminate().unwrap();
}

#[test]
fn logging_on_and_categories_are_respected() {
    // The same early stop with loggingOn = false: the Discard message is not passed on, while
    // errors always are. With logging on but only logStatusError enabled, neither is the
    // Discard message.
    let fmu = common::open();
    let near_end = |i: &mut railtwin_host::Instance| {
        i.set_real_by_name("run.x_front_start_m", 124.0).unwrap();
    };
    let mut quiet = common::initialized(&fmu, "quiet", 1.0, near_end);
    assert_eq!(quiet.do_step(0.0, 0.1).unwrap(), StepResult::Discarded);
    assert!(
        quiet.log_messages().is_empty(),
        "{:?}",
        quiet.log_messages()
    );
    let e = quiet.do_step(0.0, 0.1).unwrap_err();
    assert!(!e.log().is_empty(), "an error is always logged");

    let opts = InstantiateOptions {
        logging_on: true,
        ..InstantiateOptions::new("errors-only")
    };
    let mut inst = common::initialized_with(&fmu, opts, 1.0, near_end);
    inst.set_debug_logging(true, &["logStatusError"]).unwrap();
    assert_eq!(inst.do_step(0.0, 0.1).unwrap(), StepResult::Discarded);
    assert!(inst.log_messages().iter().all(|m| m.status != 2));
    inst.set_debug_logging(true, &[]).unwrap();
    inst.reset().unwrap();
    inst.enter_initialization_mode().unwrap();
    near_end(&mut inst);
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.do_step(0.0, 0.1).unwrap(), StepResult::Discarded);
    let discards: Vec<_> = inst
        .log_messages()
        .into_iter()
        .filter(|m| m.status == 2)
        .collect();
    assert_eq!(discards.len(), 1, "{discards:?}");
    assert_eq!(discards[0].category, "logStatusDiscard");
    assert_eq!(discards[0].instance_name, "errors-only");
}

#[test]
fn coupling_divergence_is_an_early_stop_at_the_last_good_time() {
    // One coupling iteration allowed and the smallest tolerance accepted (1e-15 m; the first
    // update is about 5e-7 m): the first internal
    // step of the second communication step cannot converge.
    let fmu = common::open();
    let opts = InstantiateOptions {
        logging_on: true,
        ..InstantiateOptions::new("diverge")
    };
    let mut inst = common::initialized_with(&fmu, opts, 1.0, |_| {});
    assert_eq!(inst.do_step(0.0, 1e-3).unwrap(), StepResult::Completed);
    inst.terminate().unwrap();
    inst.reset().unwrap();
    inst.setup_experiment(0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("run.max_iterations", 1.0).unwrap();
    inst.set_real_by_name("run.tolerance_m", 1e-15).unwrap();
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.do_step(0.0, 1e-3).unwrap(), StepResult::Discarded);
    assert!(inst.terminated().unwrap());
    assert_eq!(inst.last_successful_time().unwrap(), 0.0);
    assert!(inst
        .log_messages()
        .iter()
        .any(|m| m.status == 2 && m.message.contains("did not converge")));
    inst.terminate().unwrap();
}
