//! Bad calls get an error status and a clear log message, and the host process lives on.

mod common;

use railtwin_host::{
    status, Fmu, HostError, Instance, InstantiateOptions, ResourceLocation, StepResult,
};

fn logged(err: &HostError, words: &str) {
    let all: Vec<&str> = err.log().iter().map(|m| m.message.as_str()).collect();
    assert!(
        all.iter().any(|m| m.contains(words)),
        "expected a log message containing {words:?}, got {all:?}"
    );
}

fn expect_error<T: std::fmt::Debug>(r: Result<T, HostError>, words: &str) -> HostError {
    let e = r.expect_err("the call must fail");
    assert_eq!(e.status(), Some(status::ERROR), "{e}");
    logged(&e, words);
    e
}

fn fresh(fmu: &Fmu) -> Instance {
    fmu.instantiate("bad").unwrap()
}

fn stepping(fmu: &Fmu) -> Instance {
    common::initialized(fmu, "bad", 10.0, |_| {})
}

#[test]
fn null_pointers_are_errors() {
    let fmu = common::open();
    let mut inst = stepping(&fmu);
    let vr = inst.vr("contact_force_n[1]").unwrap();
    // SAFETY: the pointers are NULL on purpose, or valid for one element.
    let (a, b, c, d, e) = unsafe {
        inst.raw(|comp, api| {
            let mut x = 0.0;
            (
                api.get_real(comp, std::ptr::null(), 1, &mut x),
                api.get_real(comp, &vr, 1, std::ptr::null_mut()),
                api.get_fmu_state(comp, std::ptr::null_mut()),
                api.get_real_status(comp, 2, std::ptr::null_mut()),
                api.do_step(std::ptr::null_mut(), 0.0, 1e-3),
            )
        })
    };
    assert_eq!([a, b, c, d, e], [status::ERROR; 5]);
    let msgs: Vec<String> = inst.log_messages().into_iter().map(|m| m.message).collect();
    assert!(
        msgs.iter()
            .any(|m| m.contains("fmi2GetReal: vr or value is NULL")),
        "{msgs:?}"
    );
    // The process lives on, and the instance can be reset and used again.
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 1e-3).unwrap();
}

#[test]
fn unknown_value_reference_and_wrong_type() {
    let fmu = common::open();
    let mut inst = stepping(&fmu);
    expect_error(inst.get_real(&[999_999]), "unknown value reference 999999");
    inst.reset().unwrap();
    inst.enter_initialization_mode().unwrap();
    let vr = inst.vr("run.speed_kmh").unwrap();
    expect_error(
        inst.get_integer(&[vr]),
        "run.speed_kmh of type Real, not Integer",
    );
}

#[test]
fn fixed_parameter_after_initialization() {
    let fmu = common::open();
    let mut inst = stepping(&fmu);
    let e = expect_error(
        inst.set_real_by_name("run.speed_kmh", 60.0),
        "fixed parameter",
    );
    logged(&e, "run.speed_kmh");
    // Outputs are never settable.
    inst.reset().unwrap();
    expect_error(
        inst.set_real_by_name("contact_force_n[1]", 1.0),
        "it is an output",
    );
}

#[test]
fn bad_communication_steps() {
    let fmu = common::open();
    for (t, h, words) in [
        (0.0, -1e-3, "must be finite and > 0"),
        (0.0, f64::NAN, "must be finite and > 0"),
        (0.0, 0.0, "must be finite and > 0"),
        // A gap: the host skipped half a second.
        (
            0.5,
            1e-3,
            "is 5.0000e-1 s after the end of the previous step, 0 s: a gap in time",
        ),
        (11.0, 1e-3, "a gap in time"),
    ] {
        let mut inst = stepping(&fmu);
        expect_error(inst.do_step(t, h), words);
        // Error ends the instance: the next step is refused too (status escalation).
        expect_error(inst.do_step(0.0, 1e-3), "not allowed in phase Error");
        // The host may still terminate, reset and free it (hosts do all three after an error).
        inst.terminate().unwrap();
        inst.reset().unwrap();
    }
}

#[test]
fn steps_past_stop_time() {
    let fmu = common::open();
    let mut inst = common::initialized(&fmu, "stop", 2e-3, |_| {});
    inst.set_debug_logging(true, &[]).unwrap();
    assert_eq!(inst.do_step(0.0, 1e-3).unwrap(), StepResult::Completed);
    // A step that starts before stopTime may end after it (a host with a fixed output
    // interval): computed, with a logEvents message.
    assert_eq!(inst.do_step(1e-3, 1.5e-3).unwrap(), StepResult::Completed);
    let msgs = inst.log_messages();
    assert!(
        msgs.iter()
            .any(|m| m.status == status::OK
                && m.message.contains("after stopTime = 0.002 s; computed")),
        "{msgs:?}"
    );
    let x = inst.get_real_by_name("x_front_m").unwrap();
    let v = 80.0 / 3.6;
    assert!((x - 2.5e-3 * v).abs() < 1e-9, "x_front = {x}");
    // A step that starts after stopTime is an error.
    expect_error(
        inst.do_step(2.5e-3, 1e-3),
        "starts at or after stopTime = 0.002 s",
    );
    inst.terminate().unwrap();
}

#[test]
fn after_an_error_terminate_reset_and_free_work() {
    let fmu = common::open();
    let mut inst = stepping(&fmu);
    assert_eq!(inst.do_step(0.0, 1e-3).unwrap(), StepResult::Completed);
    expect_error(inst.do_step(5.0, 1e-3), "a gap in time");
    // Getters still answer (for debugging), then terminate, reset, and a fresh run.
    assert!(inst.get_real_by_name("contact_force_n[1]").unwrap() > 0.0);
    inst.terminate().unwrap();
    inst.reset().unwrap();
    inst.setup_experiment(0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    assert_eq!(inst.do_step(0.0, 1e-3).unwrap(), StepResult::Completed);
    // An error straight after instantiation: terminate is still refused in phase
    // Instantiated (nothing to terminate), and free (drop) works in every phase.
    let mut other = fresh(&fmu);
    expect_error(
        other.do_step(0.0, 1e-3),
        "not allowed in phase Instantiated",
    );
    inst.terminate().unwrap();
    other.terminate().unwrap();
    drop(other);
    drop(inst);
}

#[test]
fn error_messages_name_the_model_description_variables() {
    let fmu = common::open();
    let names: Vec<String> = fmu
        .description()
        .variables
        .iter()
        .map(|v| v.name.clone())
        .collect();
    // (variable, value, what the message must say). The front wheelset starting beyond the
    // rail end is named run.x_front_start_m (the scenario's own rule would name
    // run.distance_m, which the FMU does not have); a step so short that the effective
    // stiffness overflows is named run.dt_s (it used to be "vehicle"); a spacing that gives
    // astronomically many elements names the spacing.
    for (name, value, words) in [
        ("run.x_front_start_m", 200.0, "run.x_front_start_m = 200"),
        ("run.dt_s", 1e-300, "run.dt_s = 1e-300"),
        (
            "track.fastener_spacing_m",
            1e-300,
            "track.fastener_spacing_m = 1e-300 m",
        ),
    ] {
        let mut inst = fresh(&fmu);
        inst.set_real_by_name(name, value).unwrap();
        inst.enter_initialization_mode().unwrap();
        let e = expect_error(inst.exit_initialization_mode(), words);
        // Every scenario-like name a message mentions, and the key after "invalid
        // parameter", is a variable of the model description.
        for m in e.log().iter().map(|m| m.message.as_str()) {
            let words: Vec<&str> = m
                .split(|c: char| c.is_whitespace() || c == ',' || c == '(' || c == ')')
                .map(|w| {
                    w.trim_matches(|c: char| ":;[]".contains(c))
                        .trim_end_matches('.')
                })
                .collect();
            for (k, w) in words.iter().enumerate() {
                let after_key = k > 1 && words[k - 2] == "invalid" && words[k - 1] == "parameter";
                let scenario_like = ["run.", "track.", "vehicle.", "contact."]
                    .iter()
                    .any(|p| w.starts_with(p));
                if after_key || scenario_like {
                    assert!(
                        names.iter().any(|n| n == w),
                        "{w:?} in {m:?} is not a variable"
                    );
                }
            }
        }
    }
    // A spacing of 0 is outside the declared range (min > 0), so fmi2SetReal names it.
    let mut inst = fresh(&fmu);
    expect_error(
        inst.set_real_by_name("track.fastener_spacing_m", 0.0),
        "track.fastener_spacing_m = 0 is outside its allowed range",
    );
    // A damping of 0 is allowed (declared min 0, the model accepts it).
    let mut inst = fresh(&fmu);
    inst.set_real_by_name("track.fastener_damping_n_s_per_m", 0.0)
        .unwrap();
}

#[test]
fn gamma_outside_0_1_and_fastener_beyond_the_rail() {
    let fmu = common::open();
    for g in [1.5, -0.1, f64::NAN, f64::INFINITY] {
        let mut inst = fresh(&fmu);
        expect_error(
            inst.set_real_by_name("fastener_gamma[11]", g),
            "outside its allowed range [0, 1]",
        );
    }
    // fastener_gamma[401]: the default rail has 265 fasteners (fastener_gamma[1] .. [265]).
    let mut inst = fresh(&fmu);
    inst.enter_initialization_mode().unwrap();
    inst.set_real_by_name("fastener_gamma[401]", 0.5).unwrap();
    let e = expect_error(inst.exit_initialization_mode(), "fastener_gamma[401] = 0.5");
    logged(&e, "only 265 fasteners");
    // An invalid scenario value names its variable.
    let mut inst = fresh(&fmu);
    inst.set_real_by_name("sensor_x_m[3]", 500.0).unwrap();
    inst.enter_initialization_mode().unwrap();
    expect_error(inst.exit_initialization_mode(), "sensor_x_m[3]");
}

#[test]
fn wrong_guid_and_missing_resource_location() {
    let fmu = common::open();
    let e = fmu
        .instantiate_with(InstantiateOptions {
            guid_override: Some("{00000000-0000-0000-0000-000000000000}".into()),
            ..InstantiateOptions::new("g")
        })
        .err()
        .expect("wrong GUID must fail");
    assert!(
        e.log().iter().any(|m| m.message.contains("does not match")),
        "{e}"
    );
    let e = fmu
        .instantiate_with(InstantiateOptions {
            resource_location: ResourceLocation::Null,
            ..InstantiateOptions::new("r")
        })
        .err()
        .expect("NULL resource location must fail");
    assert!(
        e.log()
            .iter()
            .any(|m| m.message.contains("fmuResourceLocation is NULL")),
        "{e}"
    );
    let e = fmu
        .instantiate_with(InstantiateOptions {
            resource_location: ResourceLocation::Custom("http://example.org/r".into()),
            ..InstantiateOptions::new("r")
        })
        .err()
        .expect("a non-file URI must fail");
    assert!(
        e.log().iter().any(|m| m.message.contains("file: URI")),
        "{e}"
    );
    // Hosts' URI variants are accepted.
    for uri in [
        format!("{}/", fmu.resource_uri()),
        fmu.resource_uri().replacen("file://", "file:", 1),
    ] {
        fmu.instantiate_with(InstantiateOptions {
            resource_location: ResourceLocation::Custom(uri),
            ..InstantiateOptions::new("ok")
        })
        .unwrap();
    }
}

#[test]
fn calls_in_the_wrong_phase() {
    let fmu = common::open();
    let mut inst = fresh(&fmu);
    expect_error(
        inst.do_step(0.0, 1e-3),
        "fmi2DoStep: not allowed in phase Instantiated",
    );
    let mut inst = fresh(&fmu);
    expect_error(
        inst.exit_initialization_mode(),
        "not allowed in phase Instantiated",
    );
    let mut inst = stepping(&fmu);
    expect_error(
        inst.setup_experiment(0.0, None),
        "not allowed in phase StepComplete",
    );
    // Unsupported capabilities: an error naming the flag.
    let mut inst = stepping(&fmu);
    let bogus = inst.set_debug_logging(true, &["noSuchCategory"]);
    expect_error(bogus, "unknown log category");
}
