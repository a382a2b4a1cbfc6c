//! The real `railtwin` binary on real scenario files that are wrong: each run must exit with
//! code 2, name the key, the value and the allowed range, and leave no output file behind
//! (and an existing output file untouched).

use std::path::Path;

mod common;
use common::railtwin;

/// Files and directories in `dir` other than the scenario itself, sorted.
fn outputs(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = walk(dir)
        .into_iter()
        .filter(|n| n != "scenario.toml")
        .collect();
    names.sort();
    names
}

fn walk(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let e = e.unwrap();
        let name = e.file_name().to_string_lossy().into_owned();
        if e.file_type().unwrap().is_dir() {
            // A directory counts too: bad input creates none (not even an empty one).
            out.push(format!("{name}/"));
            out.extend(walk(&e.path()).into_iter().map(|n| format!("{name}/{n}")));
        } else {
            out.push(name);
        }
    }
    out
}

/// Runs `simulate` on `toml` and checks exit code 2, one error message containing every
/// string of `expect`, and no file written (no CSV, no temporary file, no plot).
fn assert_bad_input(toml: &str, expect: &[&str]) {
    assert_bad_input_with(toml, &[], expect);
}

/// [`assert_bad_input`] with more input files `(name, text)` beside the scenario.
fn assert_bad_input_with(toml: &str, files: &[(&str, &str)], expect: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("scenario.toml"), toml).unwrap();
    for (name, text) in files {
        std::fs::write(dir.path().join(name), text).unwrap();
    }
    let out = railtwin(
        &[
            "simulate",
            "--scenario",
            "scenario.toml",
            "--out",
            "out/run.csv",
            "--plots",
            "plots",
        ],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "exit code; stderr: {stderr}");
    for e in expect {
        assert!(stderr.contains(e), "stderr lacks {e:?}: {stderr}");
    }
    assert!(stderr.contains("scenario.toml"), "names the file: {stderr}");
    assert_eq!(
        stderr.matches("error:").count(),
        1,
        "one error line: {stderr}"
    );
    assert_eq!(
        stderr.matches(expect[0]).count(),
        1,
        "the message is said once: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    let written: Vec<String> = outputs(dir.path())
        .into_iter()
        .filter(|n| !files.iter().any(|(f, _)| f == n))
        .collect();
    assert_eq!(written, Vec::<String>::new(), "no output file");
}

#[test]
fn unknown_key_is_named_with_the_keys_allowed() {
    assert_bad_input(
        "[run]\nspeed_kph = 80.0\n",
        &["speed_kph", "line 2, column 1", "speed_kmh"],
    );
}

#[test]
fn negative_mass_is_rejected() {
    assert_bad_input(
        "[vehicle]\ncarbody_mass_kg = -100.0\n",
        &["vehicle.carbody_mass_kg", "-100", "> 0"],
    );
}

#[test]
fn gamma_outside_zero_one_is_rejected() {
    assert_bad_input(
        "[[track.failed_fasteners]]\nx_m = 65.2\ngamma = 1.5\n",
        &["track.failed_fasteners[0].gamma", "1.5", "0 <= gamma <= 1"],
    );
    assert_bad_input(
        "[[track.failed_fasteners]]\nx_m = 65.2\ngamma = -0.1\n",
        &["track.failed_fasteners[0].gamma", "-0.1", "0 <= gamma <= 1"],
    );
}

#[test]
fn non_positive_time_step_is_rejected() {
    assert_bad_input("[run]\ndt_s = 0.0\n", &["run.dt_s", "= 0", "> 0"]);
    assert_bad_input("[run]\ndt_s = -1e-4\n", &["run.dt_s", "-0.0001", "> 0"]);
}

#[test]
fn failed_fastener_off_the_fastener_grid_is_rejected() {
    // Fasteners sit at -39.8 + k * 0.625 m: 65.3 is between 65.2 and 65.825.
    assert_bad_input(
        "[[track.failed_fasteners]]\nx_m = 65.3\ngamma = 1.0\n",
        &[
            "track.failed_fasteners[0].x_m",
            "65.3",
            "0.625",
            "65.2",
            "65.825",
        ],
    );
}

#[test]
fn vehicle_leaving_the_rail_is_rejected_before_the_run() {
    // The rail ends at 125.2 m; from x_front = 0 a 200 m run leaves it.
    assert_bad_input(
        "[run]\ndistance_m = 200.0\n",
        &["run.distance_m", "200", "125.2"],
    );
}

#[test]
fn sensor_off_the_rail_is_rejected() {
    assert_bad_input(
        "[output]\nrail_sensors_x_m = [10.0, 300.0]\n",
        &["output.rail_sensors_x_m[1]", "300", "-39.8", "125.2"],
    );
}

#[test]
fn two_sensors_at_one_position_are_rejected() {
    assert_bad_input(
        "[output]\nrail_sensors_x_m = [10.0, 10.0]\n",
        &["output.rail_sensors_x_m[1]", "10", "already listed"],
    );
}

#[test]
fn wrong_type_is_located() {
    assert_bad_input("[run]\n\ndt_s = \"fast\"\n", &["line 3", "fast", "f64"]);
}

#[test]
fn missing_scenario_file_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = railtwin(
        &["simulate", "--scenario", "nope.toml", "--out", "run.csv"],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(stderr.contains("nope.toml"), "{stderr}");
    assert_eq!(outputs(dir.path()), Vec::<String>::new());
}

#[test]
fn an_existing_output_survives_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("scenario.toml"), "[run]\ndt_s = -1.0\n").unwrap();
    std::fs::write(dir.path().join("run.csv"), "old,results\n1,2\n").unwrap();
    let out = railtwin(
        &[
            "simulate",
            "--scenario",
            "scenario.toml",
            "--out",
            "run.csv",
        ],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(dir.path().join("run.csv")).unwrap(),
        "old,results\n1,2\n"
    );
    assert_eq!(outputs(dir.path()), vec!["run.csv".to_string()]);
}

#[test]
fn a_run_that_fails_exits_1_with_time_and_residual_and_leaves_no_file() {
    // A tolerance two iterations cannot reach (the smallest tolerance accepted, 1e-15 m, takes
    // three at the first step): the coupling must report it, not return a result.
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("scenario.toml"),
        "[run]\ndistance_m = 1.0\ntolerance_m = 1e-15\nmax_iterations = 2\n",
    )
    .unwrap();
    let out = railtwin(
        &[
            "simulate",
            "--scenario",
            "scenario.toml",
            "--out",
            "run.csv",
        ],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("did not converge"), "{stderr}");
    assert!(
        stderr.contains("t = 0.0001 s"),
        "the time of the failure: {stderr}"
    );
    assert!(stderr.contains("2 iterations"), "{stderr}");
    assert_eq!(stderr.matches("error:").count(), 1, "said once: {stderr}");
    assert_eq!(outputs(dir.path()), Vec::<String>::new());
}

#[test]
fn paper_options_out_of_range_are_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = railtwin(&["paper", "--dt", "-1e-4", "--out-dir", "p"], dir.path());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("run.dt_s") && stderr.contains("--dt"),
        "{stderr}"
    );
    assert!(!dir.path().join("p").exists(), "nothing created");
}

#[test]
fn help_texts_show_examples() {
    let dir = tempfile::tempdir().unwrap();
    for cmd in ["simulate", "paper", "bench"] {
        let out = railtwin(&[cmd, "--help"], dir.path());
        assert!(out.status.success());
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(text.contains("Examples:"), "{cmd} --help: {text}");
        assert!(
            text.contains(&format!("railtwin {cmd}")),
            "{cmd} --help: {text}"
        );
    }
    let out = railtwin(&["--help"], dir.path());
    let text = String::from_utf8_lossy(&out.stdout);
    for cmd in ["simulate", "paper", "bench"] {
        assert!(text.contains(cmd), "{text}");
    }
}

#[test]
fn settling_distance_beyond_the_run_is_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = railtwin(
        &["simulate", "--settle-m", "200", "--out", "run.csv"],
        dir.path(),
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    for e in ["--settle-m", "200", "run.distance_m = 100 m"] {
        assert!(stderr.contains(e), "lacks {e:?}: {stderr}");
    }
    assert_eq!(outputs(dir.path()), Vec::<String>::new());
}

/// A rail profile CSV with a bad row: exit 2, the scenario, the profile file, the line and
/// the column named, nothing written.
#[test]
fn bad_rail_profile_rows_name_the_file_line_and_column() {
    for (csv, expect) in [
        (
            "x_m,z_m\n0,0\n1,abc\n",
            vec!["bad.csv", "line 3", "column 2 (z_m)", "\"abc\""],
        ),
        (
            "x_m,z_m\n0,0\n1,NaN\n",
            vec!["bad.csv", "line 3", "column 2 (z_m)"],
        ),
        (
            "x_m,z_m\n0,0\n2,0\n1,0\n",
            vec!["bad.csv", "line 4", "column 1 (x_m)", "increase"],
        ),
        (
            "x_m,z_m\n0,0\n1,0,3\n",
            vec!["bad.csv", "line 3", "3 fields"],
        ),
        ("x,z\n0,0\n1,0\n", vec!["bad.csv", "line 1", "x_m,z_m"]),
    ] {
        assert_bad_input_with(
            "[irregularity]\nfile = \"bad.csv\"\n",
            &[("bad.csv", csv)],
            &expect,
        );
    }
}

#[test]
fn irregularity_keys_are_checked() {
    assert_bad_input(
        "[irregularity]\nspectrum = \"german-low\"\npoints = [[0.0, 0.0], [1.0, 0.0]]\n",
        &[
            "irregularity.spectrum",
            "exactly one of file, points and spectrum",
        ],
    );
    assert_bad_input(
        "[irregularity]\nspectrum = \"german\"\n",
        &["unknown variant `german`", "german-low"],
    );
    assert_bad_input(
        "[irregularity]\nspectrum = \"fra-5\"\nwavelength_min_m = 5.0\nwavelength_max_m = 2.0\n",
        &["irregularity.wavelength_max_m = 2", "> wavelength_min_m"],
    );
    assert_bad_input(
        "[irregularity]\npoints = [[0.0, 0.0], [0.0, 1.0]]\n",
        &["irregularity.points[1]", "strictly increasing"],
    );
    assert_bad_input(
        "[irregularity]\nfile = \"missing.csv\"\n",
        &["missing.csv", "cannot read the rail profile"],
    );
}

#[test]
fn track_option_keys_are_checked() {
    assert_bad_input(
        "[track]\nrail_beam = \"timoshenko-beam\"\n",
        &[
            "unknown variant `timoshenko-beam`",
            "euler-bernoulli",
            "timoshenko",
            "line 2",
        ],
    );
    assert_bad_input(
        "[track]\nrail_beam = \"timoshenko\"\nrail_shear_coefficient = 2.0\n",
        &["track.rail_shear_coefficient", "2", "0.1 <= kappa <= 1"],
    );
    assert_bad_input(
        "[track]\nrail_area_m2 = 0.5\n",
        &["track.rail_area_m2", "0.5", "1e-4 <= area <= 5e-2 m^2"],
    );
    assert_bad_input(
        "[track]\nrail_beam = \"timoshenko\"\nrail_shear_modulus_pa = 1.5e11\n",
        &[
            "track.rail_shear_modulus_pa",
            "150000000000",
            "E / 3 <= G <= E / 2",
        ],
    );
    assert_bad_input(
        "[track]\npad_length_m = 0.8\n",
        &[
            "track.pad_length_m",
            "0.8",
            "0 <= pad_length_m <= track.fastener_spacing_m",
        ],
    );
}
