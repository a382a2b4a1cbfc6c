//! Shared by the integration tests: where the packaged FMU is.

#![allow(dead_code)]

use std::path::PathBuf;

use railtwin_host::{Fmu, Instance, InstantiateOptions};

/// The packaged FMU: `$RAILTWIN_FMU`, else `<workspace>/dist/railtwin.fmu` (built by
/// `scripts/build-fmu.sh`, which `scripts/test.sh` runs before the tests).
pub fn fmu_path() -> PathBuf {
    let p = std::env::var_os("RAILTWIN_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../dist/railtwin.fmu")
        });
    assert!(
        p.is_file(),
        "{} does not exist: build it with scripts/build-fmu.sh (or set RAILTWIN_FMU)",
        p.display()
    );
    p
}

pub fn open() -> Fmu {
    Fmu::open(fmu_path()).expect("open the packaged FMU")
}

/// An initialized instance (start 0, stop `stop_s`) after `set` ran in initialization mode.
pub fn initialized(
    fmu: &Fmu,
    name: &str,
    stop_s: f64,
    set: impl FnOnce(&mut Instance),
) -> Instance {
    initialized_with(fmu, InstantiateOptions::new(name), stop_s, set)
}

/// As [`initialized`], with instantiation options (logging on, ...).
pub fn initialized_with(
    fmu: &Fmu,
    opts: InstantiateOptions,
    stop_s: f64,
    set: impl FnOnce(&mut Instance),
) -> Instance {
    let mut inst = fmu.instantiate_with(opts).expect("instantiate");
    inst.setup_experiment(0.0, Some(stop_s)).unwrap();
    inst.enter_initialization_mode().unwrap();
    set(&mut inst);
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Value references of the outputs the comparisons read.
pub fn output_vrs(inst: &Instance) -> Vec<u32> {
    let mut names: Vec<String> = (1..=4).map(|j| format!("contact_force_n[{j}]")).collect();
    names.extend((1..=4).map(|j| format!("rail_displacement_under_wheel_m[{j}]")));
    names.iter().map(|n| inst.vr(n).unwrap()).collect()
}

/// `|a - b| <= rel * max(|a|, |b|)`, with an absolute floor for values near zero.
pub fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * a.abs().max(b.abs()).max(1e-300)
}
