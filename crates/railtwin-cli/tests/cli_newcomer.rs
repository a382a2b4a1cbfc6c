//! What a new user meets on the command line: outputs checked before the work, a closed
//! stdout, values no track or vehicle has, options the chosen mode would ignore, negative
//! values, a fit that reports while it runs without a terminal, and help that shows what it
//! promises. Each test runs the real binary.

use std::io::Read;
use std::path::Path;
use std::process::{Command, Stdio};

mod common;
use common::railtwin;

fn stderr_of(out: &std::process::Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Entries of `dir`, sorted.
fn entries(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// A small wayside experiment (sensors every 8th fastener of 60.2 .. 70.2 m), made by
/// `synth`.
fn small_experiment(dir: &Path) {
    let out = railtwin(
        &[
            "synth",
            "--failed",
            "65.2:1",
            "--wayside-every",
            "8",
            "--from",
            "60.2",
            "--to",
            "70.2",
            "--out",
            "synth",
        ],
        dir,
    );
    assert_eq!(out.status.code(), Some(0), "{}", stderr_of(&out));
}

#[test]
fn identify_checks_its_outputs_before_the_fit_and_reports_each_iteration_without_a_terminal() {
    let d = tempfile::tempdir().unwrap();
    small_experiment(d.path());
    std::fs::create_dir(d.path().join("adir")).unwrap();
    std::fs::write(d.path().join("afile"), "keep").unwrap();

    // A directory for --out: usage error before any fit (no progress line of the fit).
    let out = railtwin(
        &[
            "identify",
            "--experiment",
            "synth/experiment.toml",
            "--out",
            "adir",
        ],
        d.path(),
    );
    let err = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--out: adir is a directory"), "{err}");
    assert!(!err.contains("iteration"), "the fit started: {err}");
    assert_eq!(entries(&d.path().join("adir")), Vec::<String>::new());

    // A file for --plots: the same.
    let out = railtwin(
        &[
            "identify",
            "--experiment",
            "synth/experiment.toml",
            "--out",
            "r.json",
            "--plots",
            "afile",
        ],
        d.path(),
    );
    let err = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("--plots: afile exists and is not a directory"),
        "{err}"
    );
    assert!(!d.path().join("r.json").exists());
    assert_eq!(
        std::fs::read_to_string(d.path().join("afile")).unwrap(),
        "keep"
    );

    // With good outputs and stderr a pipe (not a terminal): a line per step of the fit (its
    // rounds and LM iterations), each with the elapsed time.
    let out = railtwin(
        &[
            "identify",
            "--experiment",
            "synth/experiment.toml",
            "--out",
            "r.json",
        ],
        d.path(),
    );
    let err = stderr_of(&out);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let lines: Vec<&str> = err.lines().filter(|l| l.contains("round")).collect();
    assert!(lines.len() >= 3, "a line per step: {err}");
    assert!(lines.iter().any(|l| l.contains("iteration")), "{err}");
    for l in &lines {
        let t = l.split_whitespace().next().unwrap_or("");
        assert!(
            t.parse::<f64>().is_ok() && l.contains(" s  "),
            "each line starts with the elapsed time: {l}"
        );
    }
}

#[test]
fn commands_that_write_a_directory_refuse_a_file_before_any_work() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("afile"), "keep").unwrap();
    for args in [
        vec!["paper", "--out-dir", "afile"],
        vec!["synth", "--wayside-every", "5", "--out", "afile"],
    ] {
        let out = railtwin(&args, d.path());
        let err = stderr_of(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("afile exists and is not a directory"),
            "{args:?}: {err}"
        );
        assert!(
            !err.contains("File exists"),
            "{args:?}: an OS error instead of the usage: {err}"
        );
        assert!(!err.contains("done:"), "{args:?}: a run happened: {err}");
    }
    assert_eq!(entries(d.path()), vec!["afile".to_string()]);
    assert_eq!(
        std::fs::read_to_string(d.path().join("afile")).unwrap(),
        "keep"
    );
}

#[test]
fn a_closed_stdout_ends_the_program_quietly() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("s.toml"), "[run]\ndistance_m = 1.0\n").unwrap();
    for args in [
        &["simulate", "--scenario", "s.toml", "--out", "run.csv"][..],
        &["verify"][..],
    ] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_railtwin"))
            .args(args)
            .current_dir(d.path())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The reader goes away at once, as `| head -0` would.
        drop(child.stdout.take());
        let mut err = String::new();
        child
            .stderr
            .take()
            .unwrap()
            .read_to_string(&mut err)
            .unwrap();
        let status = child.wait().unwrap();
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert!(!err.contains("Broken pipe"), "{args:?}: {err}");
        assert_eq!(status.code(), Some(0), "{args:?}: {err}");
    }
}

#[test]
fn values_no_track_or_vehicle_has_are_bad_input_in_check_too() {
    let d = tempfile::tempdir().unwrap();
    let cases = [
        ("[run]\nspeed_kmh = 1e9\n", "run.speed_kmh = 1000000000"),
        ("[run]\ntolerance_m = 1e-30\n", "run.tolerance_m = 1e-30"),
        (
            "[contact]\nhertz_constant_n_per_m1_5 = 1e-300\n",
            "contact.hertz_constant_n_per_m1_5 = 1e-300",
        ),
    ];
    for (toml, expect) in cases {
        std::fs::write(d.path().join("s.toml"), toml).unwrap();
        for cmd in ["check", "simulate"] {
            let out = railtwin(&[cmd, "--scenario", "s.toml"], d.path());
            let err = stderr_of(&out);
            assert_eq!(out.status.code(), Some(2), "{cmd} {toml}: {err}");
            assert!(err.contains(expect), "{cmd} {toml}: {err}");
            assert!(err.contains("allowed"), "{cmd} {toml}: {err}");
            assert!(err.len() < 400, "a short message: {err}");
        }
    }
    assert!(!d.path().join("run.csv").exists());
}

#[test]
fn a_profile_in_millimetres_is_bad_input_naming_the_line() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(
        d.path().join("profile.csv"),
        "x_m,z_m\n0.0,0.0\n10.0,1.0\n20.0,0.0\n",
    )
    .unwrap();
    std::fs::write(
        d.path().join("s.toml"),
        "[irregularity]\nfile = \"profile.csv\"\n",
    )
    .unwrap();
    let out = railtwin(&["check", "--scenario", "s.toml"], d.path());
    let err = stderr_of(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("profile.csv") && err.contains("line 3") && err.contains("z_m"),
        "{err}"
    );
    assert!(err.contains("0.05 m"), "{err}");
}

#[test]
fn a_run_beyond_physical_bounds_warns() {
    // A 40 mm dip 0.2 m long (the deepest profile accepted is 50 mm): the wheel drops into
    // it and the impact exceeds 10 x the static wheel load.
    let d = tempfile::tempdir().unwrap();
    std::fs::write(
        d.path().join("profile.csv"),
        "x_m,z_m\n0.0,0.0\n5.0,0.0\n5.1,0.04\n5.2,0.0\n",
    )
    .unwrap();
    std::fs::write(
        d.path().join("s.toml"),
        "[run]\ndistance_m = 8.0\n[irregularity]\nfile = \"profile.csv\"\n",
    )
    .unwrap();
    let out = railtwin(&["simulate", "--scenario", "s.toml"], d.path());
    let err = stderr_of(&out);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(
        err.contains("warning:") && err.contains("times the static wheel load"),
        "{err}"
    );
    // The paper's case does not warn.
    let out = railtwin(&["simulate", "--out", "p.csv"], d.path());
    assert!(!stderr_of(&out).contains("warning:"), "{}", stderr_of(&out));
}

#[test]
fn options_the_mode_would_ignore_are_usage_errors() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("a.toml"), "[run]\ndistance_m = 1.0\n").unwrap();
    std::fs::write(d.path().join("b.toml"), "[run]\ndistance_m = 1.0\n").unwrap();
    let cases: [(&[&str], &str); 5] = [
        (
            &[
                "simulate",
                "--scenario",
                "a.toml",
                "--scenario",
                "b.toml",
                "--out",
                "x.csv",
            ],
            "--out: is for one scenario",
        ),
        (
            &["simulate", "--scenario", "a.toml", "--out-dir", "zz"],
            "--out-dir: is for a batch",
        ),
        (
            &["simulate", "--scenario", "a.toml", "--jobs", "2"],
            "--jobs: is for a batch",
        ),
        (
            &["synth", "--wayside-every", "0"],
            "--wayside-every: 0: allowed an integer >= 1",
        ),
        (
            &["synth", "--wayside-every", "5", "--rate-hz", "1e7"],
            "--rate-hz: 10000000: allowed 0 < rate <= 10000 Hz",
        ),
    ];
    for (args, expect) in cases {
        let out = railtwin(args, d.path());
        let err = stderr_of(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(expect), "{args:?}: {err}");
    }
    assert_eq!(entries(d.path()), vec!["a.toml", "b.toml"]);
}

#[test]
fn negative_numbers_reach_the_range_check() {
    let d = tempfile::tempdir().unwrap();
    let cases: [(&[&str], &str); 3] = [
        (&["synth", "--noise", "-1"], "--noise: -1: allowed"),
        (&["paper", "--dt", "-1e-4"], "run.dt_s"),
        (
            &[
                "identify-line",
                "--experiment",
                "e.toml",
                "--segment-m",
                "-5",
            ],
            "e.toml",
        ),
    ];
    for (args, expect) in cases {
        let out = railtwin(args, d.path());
        let err = stderr_of(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(!err.contains("unexpected argument"), "{args:?}: {err}");
        assert!(err.contains(expect), "{args:?}: {err}");
    }
}

#[test]
fn the_bench_suite_names_the_travel_it_ran() {
    let d = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_railtwin"))
        .args(["bench", "--suite"])
        .env("RAILTWIN_BENCH_MAX_DISTANCE_M", "0.5")
        .current_dir(d.path())
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{}", stderr_of(&out));
    assert!(text.contains("1 km rail, whole rail (0.5 m run)"), "{text}");
    assert!(
        text.contains("10 km rail, whole rail (0.5 m run)"),
        "{text}"
    );
    assert!(
        !text.contains("(10 m run)") && !text.contains("(1 m run)"),
        "{text}"
    );
}

#[test]
fn the_scenario_of_simulate_help_shows_the_failure() {
    let d = tempfile::tempdir().unwrap();
    let out = railtwin(&["simulate", "--help"], d.path());
    let help = String::from_utf8_lossy(&out.stdout).into_owned();
    let start = help
        .find("A scenario file")
        .expect("the help has a scenario example");
    let end = help[start..].find("Load the CSV").unwrap() + start;
    let toml: String = help[start..end]
        .lines()
        .skip(1)
        .map(|l| format!("{}\n", l.trim()))
        .collect();
    std::fs::write(d.path().join("example.toml"), &toml).unwrap();
    let out = railtwin(
        &["simulate", "--scenario", "example.toml", "--out", "run.csv"],
        d.path(),
    );
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    assert_eq!(out.status.code(), Some(0), "{toml}\n{}", stderr_of(&out));
    let max_mm = |label: &str| -> f64 {
        let line = text
            .lines()
            .find(|l| l.contains(label))
            .unwrap_or_else(|| panic!("no line with {label}: {text}"));
        line.rsplit(':')
            .next()
            .unwrap()
            .trim()
            .trim_end_matches(" mm")
            .parse()
            .unwrap()
    };
    // The failed fastener (gamma 0.5) deflects more than a healthy one: the paper's 1.37 mm
    // healthy and 1.63 mm at gamma 0.5 (Section 5), so both well above zero.
    let failed = max_mm("at failed fastener x = 65.2 m");
    let healthy = max_mm("at sensor x = 60.2 m");
    assert!(healthy > 1.0, "{text}");
    assert!(failed > 1.1 * healthy, "{text}");
}
