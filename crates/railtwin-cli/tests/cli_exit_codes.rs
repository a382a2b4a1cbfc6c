//! One exit-code rule for every command, as `railtwin --help` states it: 0 success, 1 a
//! failure of the run, 2 bad input or usage (missing input files included). Each command is
//! run here with a missing input file or a bad option (2), and where it is cheap with good
//! input (0) and with a run that fails (1).

use std::path::Path;

mod common;
use common::railtwin;

/// Runs `args` in `dir` and checks the exit code and that stderr holds every `words`.
fn expect(dir: &Path, args: &[&str], code: i32, words: &[&str]) -> String {
    let out = railtwin(args, dir);
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(
        out.status.code(),
        Some(code),
        "railtwin {}: stderr: {stderr}",
        args.join(" ")
    );
    for w in words {
        assert!(
            stderr.contains(w),
            "railtwin {}: stderr lacks {w:?}: {stderr}",
            args.join(" ")
        );
    }
    stderr
}

#[test]
fn help_states_the_rule() {
    let dir = tempfile::tempdir().unwrap();
    let out = railtwin(&["--help"], dir.path());
    assert_eq!(out.status.code(), Some(0));
    let text = String::from_utf8_lossy(&out.stdout);
    for w in [
        "0 success",
        "1 a failure of the run",
        "2 bad input or usage",
    ] {
        assert!(text.contains(w), "--help lacks {w:?}: {text}");
    }
}

#[test]
fn usage_errors_exit_2_for_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    expect(d, &[], 2, &["Usage"]);
    expect(d, &["no-such-command"], 2, &["no-such-command"]);
    for cmd in [
        "check", "fmu", "simulate", "paper", "bench", "identify", "synth", "verify", "profile",
    ] {
        expect(d, &[cmd, "--no-such-option"], 2, &["--no-such-option"]);
    }
    expect(d, &["bench", "--runs", "0"], 2, &["--runs"]);
    expect(d, &["synth", "--noise=-1"], 2, &["--noise", "-1"]);
    expect(
        d,
        &["profile", "--spectrum", "german"],
        2,
        &["german", "german-low"],
    );
    expect(d, &["profile"], 2, &["no rail profile", "--spectrum"]);
    expect(
        d,
        &["profile", "--spectrum", "fra-5", "--wavelength-min-m", "0"],
        2,
        &["irregularity.wavelength_min_m", ">= 0.01"],
    );
    expect(
        d,
        &["paper", "--profile", "missing.csv"],
        2,
        &["missing.csv", "cannot read the rail profile"],
    );
}

#[test]
fn missing_input_files_exit_2_for_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for cmd in ["check", "simulate", "bench", "synth", "profile"] {
        expect(
            d,
            &[cmd, "--scenario", "missing.toml"],
            2,
            &["missing.toml", "cannot read"],
        );
    }
    expect(
        d,
        &["fmu", "--binary", "missing.so"],
        2,
        &["missing.so", "no such file"],
    );
    expect(
        d,
        &["identify", "--experiment", "missing.toml"],
        2,
        &["missing.toml", "cannot read"],
    );
    assert!(
        std::fs::read_dir(d).unwrap().next().is_none(),
        "nothing written"
    );
}

#[test]
fn bad_environment_value_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_railtwin"))
        .args(["bench", "--suite"])
        .env("RAILTWIN_BENCH_MAX_DISTANCE_M", "ten")
        .current_dir(dir.path())
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("RAILTWIN_BENCH_MAX_DISTANCE_M") && stderr.contains("'ten'"),
        "{stderr}"
    );
}

#[test]
fn good_input_exits_0_and_an_output_that_cannot_be_written_is_a_usage_error() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    expect(d, &["check"], 0, &[]);
    expect(d, &["verify"], 0, &[]);
    // A regular file where the output directory should be: found before the run starts, a
    // usage error (2) naming the option, not a failure at the end of the work (1).
    std::fs::write(d.join("file"), "not a directory").unwrap();
    expect(
        d,
        &["simulate", "--out", "file/run.csv"],
        2,
        &["--out", "file", "not a directory"],
    );
    expect(
        d,
        &["paper", "--out-dir", "file/paper"],
        2,
        &["--out-dir", "file"],
    );
    expect(
        d,
        &["synth", "--wayside-every", "10", "--out", "file/synth"],
        2,
        &["--out", "file"],
    );
}

/// A small synthetic experiment in `d/s` (20 m of travel over a 50 m rail).
fn small_synth(d: &Path) {
    std::fs::write(
        d.join("small.toml"),
        "[run]\nx_front_start_m = 10.0\ndistance_m = 20.0\n\n[track]\nx_start_m = -9.8\nx_end_m = 40.2\nfailed_fasteners = []\n",
    )
    .unwrap();
    expect(
        d,
        &[
            "synth",
            "--scenario",
            "small.toml",
            "--failed",
            "13.325:0.6",
            "--wayside-every",
            "4",
            "--from",
            "10.2",
            "--to",
            "20.2",
            "--out",
            "s",
        ],
        0,
        &[],
    );
}

#[test]
fn identify_with_a_missing_or_empty_measurements_csv_or_fmu_exits_2() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    small_synth(d);
    let csv = d.join("s/measurements.csv");
    let id = [
        "identify",
        "--experiment",
        "s/experiment.toml",
        "--out",
        "r.json",
    ];

    std::fs::rename(&csv, d.join("kept.csv")).unwrap();
    expect(
        d,
        &id,
        2,
        &[
            "experiment.toml",
            "key measurements.file",
            "cannot read measurements file",
            "measurements.csv",
        ],
    );

    std::fs::write(&csv, "").unwrap();
    let err = expect(
        d,
        &id,
        2,
        &[
            "measurements.csv",
            "line 1",
            "the file is empty",
            "'time_s'",
        ],
    );
    assert!(!err.contains("the header has: )"), "{err}");

    std::fs::rename(d.join("kept.csv"), &csv).unwrap();
    let mut with_fmu = id.to_vec();
    with_fmu.extend(["--fmu", "missing.fmu"]);
    expect(d, &with_fmu, 2, &["missing.fmu", "no such file"]);
    std::fs::write(d.join("bad.fmu"), "not a zip").unwrap();
    let last = with_fmu.len() - 1;
    with_fmu[last] = "bad.fmu";
    expect(d, &with_fmu, 2, &["bad.fmu", "cannot open the FMU"]);
    assert!(!d.join("r.json").exists(), "no result left behind");
}

#[test]
fn identify_that_runs_exits_0() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    small_synth(d);
    let out = railtwin(
        &[
            "identify",
            "--experiment",
            "s/experiment.toml",
            "--out",
            "r.json",
        ],
        d,
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("r.json")).unwrap()).unwrap();
    assert_eq!(r["detections"].as_array().unwrap().len(), 1, "{r}");
}

#[test]
fn check_says_element_or_elements() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let out = railtwin(&["check"], d);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains(", 1 element per fastener spacing"), "{text}");
    std::fs::write(d.join("fine.toml"), "[track]\nelements_per_spacing = 4\n").unwrap();
    let out = railtwin(&["check", "--scenario", "fine.toml"], d);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains(", 4 elements per fastener spacing"), "{text}");
}

#[test]
fn simulate_help_lists_every_csv_column() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("short.toml"),
        "[run]\ndistance_m = 0.5\n[output]\nrail_sensors_x_m = [60.2]\n",
    )
    .unwrap();
    expect(
        d,
        &["simulate", "--scenario", "short.toml", "--out", "run.csv"],
        0,
        &[],
    );
    let csv = std::fs::read_to_string(d.join("run.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    let help = String::from_utf8_lossy(&railtwin(&["simulate", "--help"], d).stdout).into_owned();
    for col in header.split(',') {
        // Sensor and failed-fastener columns are listed by their pattern.
        let listed = if col.starts_with("rail_u_ff_x") {
            help.contains("rail_u_ff_x<pos>_m")
        } else if col.starts_with("rail_u_x") {
            help.contains("rail_u_x<pos>_m")
        } else if let Some(n) = col.strip_prefix("contact_force_w") {
            n.len() == 3 && help.contains("contact_force_w1_n..contact_force_w4_n")
        } else if col.starts_with("wheelset") {
            help.contains("wheelset1_z_m..wheelset4_z_m")
        } else if col.starts_with("rail_u_w") {
            help.contains("rail_u_w1_m..rail_u_w4_m")
        } else {
            help.contains(col)
        };
        assert!(listed, "simulate --help does not list column {col}: {help}");
    }
}
