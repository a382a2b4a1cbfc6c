//! FMU state and instances: two instances in parallel threads give independent, correct
//! results; get-state / step / set-state / step reproduces the trajectory bit for bit;
//! a serialized state restored in a fresh instance (of a separately unpacked copy of the FMU)
//! continues identically.

mod common;

use railtwin_host::{first_bit_difference, Instance, StepResult};
use railtwin_model::{FailedFastener, Scenario, Simulation};

/// Every Real output of the FMU.
fn all_real_outputs(inst: &Instance) -> Vec<u32> {
    inst.description()
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.ty == railtwin_host::VarType::Real)
        .map(|v| v.value_reference)
        .collect()
}

/// Steps from `t0` with step `h`, `n` times, and returns every output at every point.
fn run(inst: &mut Instance, t0: f64, h: f64, n: usize) -> Vec<f64> {
    let vrs = all_real_outputs(inst);
    let mut all = Vec::new();
    for k in 0..n {
        let t = t0 + k as f64 * h;
        assert_eq!(inst.do_step(t, h).unwrap(), StepResult::Completed);
        all.extend(inst.get_real(&vrs).unwrap());
    }
    all
}

#[test]
fn two_instances_in_parallel_threads_are_independent_and_correct() {
    let fmu = std::sync::Arc::new(common::open());
    let cases = [(1.0, 0.8), (0.0, 0.8), (0.5, 0.8)];
    let handles: Vec<_> = cases
        .iter()
        .enumerate()
        .map(|(k, &(gamma, stop))| {
            let fmu = fmu.clone();
            std::thread::spawn(move || {
                // Start 62 m from the failed fastener at 65.2 m, so it is passed in 0.8 s.
                let mut inst = common::initialized(&fmu, &format!("t{k}"), stop, |i| {
                    i.set_real_by_name("fastener_gamma[169]", gamma).unwrap();
                    i.set_real_by_name("run.x_front_start_m", 50.0).unwrap();
                });
                let vrs = common::output_vrs(&inst);
                let h = 2e-3;
                let mut out = Vec::new();
                for n in 0..(stop / h).round() as usize {
                    inst.do_step(n as f64 * h, h).unwrap();
                    out.push(inst.get_real(&vrs).unwrap());
                }
                out
            })
        })
        .collect();
    let results: Vec<Vec<Vec<f64>>> = handles.into_iter().map(|h| h.join().unwrap()).collect();
    for (&(gamma, stop), got) in cases.iter().zip(&results) {
        let mut sc = Scenario::default();
        sc.run.x_front_start_m = 50.0;
        sc.run.distance_m = 20.0;
        sc.track.failed_fasteners = if gamma > 0.0 {
            vec![FailedFastener { x_m: 65.2, gamma }]
        } else {
            vec![]
        };
        let mut sim = Simulation::new(&sc).unwrap();
        let h = 2e-3;
        for (n, row) in got.iter().enumerate() {
            sim.advance_to((n + 1) as f64 * h).unwrap();
            let f = sim.contact_force_n();
            let u = sim.rail_displacement_under_wheels_m();
            for (i, e) in f.iter().chain(u.iter()).enumerate() {
                assert!(
                    common::close(row[i], *e, 1e-12),
                    "gamma {gamma}, step {n}, output {i}: {} vs {e}",
                    row[i]
                );
            }
        }
        assert_eq!(got.len(), (stop / h).round() as usize);
    }
    // Different gammas give different trajectories: the instances did not share state.
    assert_ne!(results[0], results[1]);
    assert_ne!(results[1], results[2]);
}

#[test]
fn get_state_step_set_state_step_is_bit_identical() {
    let fmu = common::open();
    let mut inst = common::initialized(&fmu, "state", 2.0, |i| {
        i.set_real_by_name("run.x_front_start_m", 60.0).unwrap();
    });
    // A step that is not a whole number of internal steps (0.37 ms = 3.7 dt): sub-stepping
    // lands on each communication point with a shorter last step.
    let h = 3.7e-4;
    run(&mut inst, 0.0, h, 300);
    let t0 = 300.0 * h;
    let s = inst.get_state().unwrap();
    let first = run(&mut inst, t0, h, 400);
    inst.set_state(&s).unwrap();
    let second = run(&mut inst, t0, h, 400);
    assert_eq!(first_bit_difference(&first, &second), None);
    // And once more from the same state, after the state was overwritten in place.
    inst.set_state(&s).unwrap();
    inst.update_state(&s).unwrap();
    let third = run(&mut inst, t0, h, 400);
    assert_eq!(first_bit_difference(&first, &third), None);
    inst.free_state(s).unwrap();
}

#[test]
fn serialized_state_continues_identically_in_a_fresh_instance_of_another_copy() {
    let fmu_a = common::open();
    let mut a = common::initialized(&fmu_a, "a", 2.0, |i| {
        i.set_real_by_name("run.x_front_start_m", 60.0).unwrap();
        i.set_real_by_name("fastener_gamma[169]", 0.7).unwrap();
        i.set_real_by_name("sensor_x_m[4]", 65.5125).unwrap();
    });
    let h = 1e-3;
    run(&mut a, 0.0, h, 250);
    let s = a.get_state().unwrap();
    let bytes = a.serialize_state(&s).unwrap();
    let expected = run(&mut a, 0.25, h, 300);

    // A second, separately unpacked copy of the FMU: a fresh instance, never initialized.
    let fmu_b = common::open();
    assert_ne!(fmu_a.unpacked_dir(), fmu_b.unpacked_dir());
    let mut b = fmu_b.instantiate("b").unwrap();
    let sb = b.deserialize_state(&bytes).unwrap();
    b.set_state(&sb).unwrap();
    assert_eq!(b.get_real_by_name("fastener_gamma[169]").unwrap(), 0.7);
    let got = run(&mut b, 0.25, h, 300);
    assert_eq!(first_bit_difference(&expected, &got), None);

    // The serialized form is versioned, self-contained JSON.
    let text = String::from_utf8(bytes).unwrap();
    assert!(text.contains("\"format\":\"railtwin-fmu-state\""));
    assert!(text.contains("\"version\":1"));
}
