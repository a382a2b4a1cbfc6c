//! The `rail_profile_file` String parameter: a profile CSV read at
//! fmi2ExitInitializationMode. Through the packaged FMU, a run over a profile equals an
//! in-process run of railtwin-model with the same profile (to 1e-12 relative), and a bad row
//! is fmi2Error with a log message naming the file and the line.

mod common;

use std::path::PathBuf;

use railtwin_host::StepResult;
use railtwin_model::{Scenario, Simulation};

/// A profile CSV in the temporary directory: two harmonics (5 m and 0.7 m, 0.3 mm and
/// 0.05 mm) over the whole default rail, sampled every 5 cm.
fn profile_file(name: &str, bad_row: bool) -> PathBuf {
    let mut text = String::from("x_m,z_m\n");
    for i in 0..=3300 {
        let x = -39.8 + 0.05 * i as f64;
        let tau = std::f64::consts::TAU;
        let z = 3e-4 * (tau * x / 5.0).sin() + 5e-5 * (tau * x / 0.7 + 1.0).cos();
        if bad_row && i == 41 {
            text.push_str(&format!("{x},not-a-number\n"));
        } else {
            text.push_str(&format!("{x},{z:e}\n"));
        }
    }
    let p = std::env::temp_dir().join(format!("railtwin-host-{}-{name}.csv", std::process::id()));
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn fmu_with_a_profile_file_equals_the_in_process_model() {
    let path = profile_file("good", false);
    let fmu = common::open();
    let stop = 1.0;
    let h = 1e-3;
    let mut inst = common::initialized(&fmu, "profile", stop, |i| {
        i.set_string_by_name("rail_profile_file", path.to_str().unwrap())
            .unwrap();
    });
    let vr = inst.vr("rail_profile_file").unwrap();
    assert_eq!(inst.get_string(&[vr]).unwrap(), [path.to_str().unwrap()]);
    let vrs = common::output_vrs(&inst);
    let mut sc = Scenario::default();
    sc.set_profile_csv(&std::fs::read(&path).unwrap(), "profile")
        .unwrap();
    let mut sim = Simulation::new(&sc).unwrap();
    let mut smooth = Simulation::new(&Scenario::default()).unwrap();
    let mut out = vec![0.0; vrs.len()];
    let (mut worst, mut effect) = (0.0f64, 0.0f64);
    for k in 0..(stop / h).round() as usize {
        let t = k as f64 * h;
        assert_eq!(inst.do_step(t, h).unwrap(), StepResult::Completed);
        sim.advance_to(t + h).unwrap();
        smooth.advance_to(t + h).unwrap();
        inst.get_real_into(&vrs, &mut out).unwrap();
        let f = sim.contact_force_n();
        for j in 0..4 {
            assert!(
                common::close(out[j], f[j], 1e-12),
                "t = {} s, wheelset {}: FMU {} vs in-process {}",
                t + h,
                j + 1,
                out[j],
                f[j]
            );
            worst = worst.max((out[j] - f[j]).abs() / f[j].abs());
            effect = effect.max((f[j] - smooth.contact_force_n()[j]).abs());
        }
    }
    // The profile does act: the forces differ from the smooth rail's by far more than noise.
    assert!(
        effect > 100.0,
        "profile changes the forces by only {effect} N"
    );
    eprintln!("FMU vs in-process over a profile: largest relative difference {worst:e}; profile effect {effect:.0} N");
    std::fs::remove_file(&path).ok();
}

/// An instance of `fmu` in initialization mode (start 0, stop 1 s).
fn in_initialization(fmu: &railtwin_host::Fmu, name: &str) -> railtwin_host::Instance {
    let mut inst = fmu.instantiate(name).unwrap();
    inst.setup_experiment(0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst
}

#[test]
fn a_bad_row_is_an_error_naming_the_file_and_the_line() {
    let path = profile_file("bad", true);
    let fmu = common::open();
    let mut inst = in_initialization(&fmu, "bad-profile");
    inst.set_string_by_name("rail_profile_file", path.to_str().unwrap())
        .unwrap();
    let e = inst.exit_initialization_mode().unwrap_err();
    assert_eq!(e.status(), Some(3), "fmi2Error expected: {e}");
    let log: Vec<String> = e.log().iter().map(|m| m.message.clone()).collect();
    // Row 41 of the data is line 43 of the file (the header is line 1).
    assert!(
        log.iter()
            .any(|m| m.contains(path.to_str().unwrap()) && m.contains("line 43")),
        "log: {log:?}"
    );
    std::fs::remove_file(&path).ok();
}

#[test]
fn a_missing_profile_file_is_an_error_naming_it() {
    let fmu = common::open();
    let mut inst = in_initialization(&fmu, "missing-profile");
    inst.set_string_by_name("rail_profile_file", "/nonexistent/profile.csv")
        .unwrap();
    let e = inst.exit_initialization_mode().unwrap_err();
    let log: Vec<String> = e.log().iter().map(|m| m.message.clone()).collect();
    assert!(
        log.iter().any(|m| m.contains("/nonexistent/profile.csv")),
        "log: {log:?}"
    );
}

/// `rail_profile_interpolation = 1` reads the file's points through the natural cubic
/// spline, as the in-process model does with `interpolation = "cubic"`: the same forces to
/// 1e-12 relative, and off the linear reading's by far more (points every 0.25 m, the
/// spacing of a recording car's, where the two readings differ).
#[test]
fn a_cubic_reading_of_the_file_equals_the_in_process_model() {
    let tau = std::f64::consts::TAU;
    let mut text = String::from("x_m,z_m\n");
    for i in 0..=660 {
        let x = -39.8 + 0.25 * i as f64;
        let z = 3e-4 * (tau * x / 5.0).sin() + 5e-5 * (tau * x / 1.3 + 1.0).cos();
        text.push_str(&format!("{x},{z:e}\n"));
    }
    let path = std::env::temp_dir().join(format!("railtwin-host-{}-cubic.csv", std::process::id()));
    std::fs::write(&path, &text).unwrap();
    let fmu = common::open();
    let (stop, h) = (0.5, 1e-3);
    let mut inst = common::initialized(&fmu, "cubic-profile", stop, |i| {
        i.set_string_by_name("rail_profile_file", path.to_str().unwrap())
            .unwrap();
        let vr = i.vr("rail_profile_interpolation").unwrap();
        i.set_integer(&[vr], &[1]).unwrap();
    });
    let vrs = common::output_vrs(&inst);
    let mut sc = Scenario::default();
    sc.set_profile_csv(text.as_bytes(), "profile").unwrap();
    let mut linear = Simulation::new(&sc).unwrap();
    sc.irregularity.as_mut().unwrap().interpolation = railtwin_model::Interpolation::Cubic;
    let mut cubic = Simulation::new(&sc).unwrap();
    let mut out = vec![0.0; vrs.len()];
    let mut apart = 0.0f64;
    for k in 0..(stop / h).round() as usize {
        let t = k as f64 * h;
        assert_eq!(inst.do_step(t, h).unwrap(), StepResult::Completed);
        cubic.advance_to(t + h).unwrap();
        linear.advance_to(t + h).unwrap();
        inst.get_real_into(&vrs, &mut out).unwrap();
        let (f, g) = (cubic.contact_force_n(), linear.contact_force_n());
        for j in 0..4 {
            assert!(
                common::close(out[j], f[j], 1e-12),
                "t = {} s, wheelset {}: FMU {} vs in-process cubic {}",
                t + h,
                j + 1,
                out[j],
                f[j]
            );
            apart = apart.max((f[j] - g[j]).abs());
        }
    }
    assert!(
        apart > 100.0,
        "cubic and linear readings differ by only {apart} N"
    );
    std::fs::remove_file(&path).ok();
}

#[test]
fn a_cubic_reading_without_a_file_is_an_error_naming_both() {
    let fmu = common::open();
    let mut inst = in_initialization(&fmu, "cubic-no-file");
    let vr = inst.vr("rail_profile_interpolation").unwrap();
    inst.set_integer(&[vr], &[1]).unwrap();
    let e = inst.exit_initialization_mode().unwrap_err();
    assert_eq!(e.status(), Some(3), "fmi2Error expected: {e}");
    let log: Vec<String> = e.log().iter().map(|m| m.message.clone()).collect();
    assert!(
        log.iter()
            .any(|m| m.contains("rail_profile_interpolation") && m.contains("rail_profile_file")),
        "log: {log:?}"
    );
}
