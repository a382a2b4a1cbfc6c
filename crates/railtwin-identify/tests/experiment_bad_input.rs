//! Bad experiment files and measurement files: each is an error that names the file and the
//! line and column (CSV: the column's name; TOML: line, column and key), and is bad input.

use std::path::Path;

use railtwin_identify::{ExperimentSet, IdentifyError};

const EXPERIMENT: &str = r#"
[scenario.run]
x_front_start_m = 10.0
distance_m = 5.0

[scenario.track]
x_start_m = -9.8
x_end_m = 40.2

[measurements]
file = "m.csv"
time_column = "time_s"

[[sensors]]
column = "u1"
quantity = "rail_displacement"
x_m = 15.2

[[sensors]]
column = "f1"
quantity = "contact_force"
wheelset = 1

[search]
x_min_m = 12.7
x_max_m = 17.7
"#;

const CSV: &str = "time_s,u1,f1\n0,1e-3,68000\n0.001,1.1e-3,68100\n0.002,1.2e-3,68200\n";

fn load(dir: &Path, toml: &str, csv: &str) -> Result<ExperimentSet, IdentifyError> {
    std::fs::write(dir.join("e.toml"), toml).unwrap();
    std::fs::write(dir.join("m.csv"), csv).unwrap();
    ExperimentSet::load(&dir.join("e.toml"))
}

/// Loads, expects bad input whose message contains every one of `parts`.
fn bad(toml: &str, csv: &str, parts: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let e = load(dir.path(), toml, csv).expect_err("must be rejected");
    assert!(e.is_bad_input(), "not bad input: {e}");
    let msg = e.to_string();
    for p in parts {
        assert!(msg.contains(p), "message {msg:?} lacks {p:?}");
    }
}

#[test]
fn the_valid_file_loads() {
    let dir = tempfile::tempdir().unwrap();
    let set = load(dir.path(), EXPERIMENT, CSV).unwrap();
    assert_eq!(set.experiments[0].times_s, vec![0.0, 0.001, 0.002]);
    assert_eq!(set.experiments[0].values[1][2], 68200.0);
    // fasteners at -39.8 + 0.625 k: 12.7, 13.325, ..., 17.7
    assert_eq!(set.candidates.len(), 9);
    assert_eq!(set.search.threshold, 0.2);
}

#[test]
fn missing_column() {
    bad(
        EXPERIMENT,
        "time_s,u1\n0,1e-3\n",
        &["m.csv", "line 1", "column 'f1'", "missing column"],
    );
}

#[test]
fn non_numeric_cell() {
    bad(
        EXPERIMENT,
        "time_s,u1,f1\n0,1e-3,68000\n0.001,abc,68100\n",
        &["m.csv", "line 3", "column 'u1'", "'abc' is not a number"],
    );
}

#[test]
fn nan_cell() {
    bad(
        EXPERIMENT,
        "time_s,u1,f1\n0,1e-3,68000\n0.001,1e-3,NaN\n",
        &["m.csv", "line 3", "column 'f1'", "NaN", "finite"],
    );
}

#[test]
fn time_not_strictly_increasing() {
    bad(
        EXPERIMENT,
        "time_s,u1,f1\n0,1e-3,68000\n0.001,1e-3,68000\n0.001,1e-3,68000\n",
        &["m.csv", "line 4", "column 'time_s'", "strictly increasing"],
    );
}

#[test]
fn time_outside_the_run() {
    bad(
        EXPERIMENT,
        "time_s,u1,f1\n0,1e-3,68000\n5.0,1e-3,68000\n",
        &["m.csv", "line 3", "column 'time_s'", "outside the run"],
    );
}

#[test]
fn sensor_off_the_rail() {
    let t = EXPERIMENT.replace("x_m = 15.2", "x_m = 55.0");
    bad(
        &t,
        CSV,
        &[
            "e.toml",
            "line 17",
            "key sensors[0].x_m",
            "off the rail",
            "-9.8 <= x_m <= 40.2",
        ],
    );
}

#[test]
fn empty_search_range() {
    let t = EXPERIMENT.replace("x_max_m = 17.7", "x_max_m = 12.0");
    bad(
        &t,
        CSV,
        &[
            "e.toml",
            "line 25",
            "key search.x_min_m",
            "empty search range",
        ],
    );
    // a range between two fasteners holds none
    let t = EXPERIMENT
        .replace("x_min_m = 12.7", "x_min_m = 12.8")
        .replace("x_max_m = 17.7", "x_max_m = 13.0");
    bad(
        &t,
        CSV,
        &[
            "e.toml",
            "key search.x_min_m",
            "empty search range",
            "no fastener",
        ],
    );
}

#[test]
fn search_range_wider_than_the_track() {
    let t = EXPERIMENT.replace("x_max_m = 17.7", "x_max_m = 60.0");
    bad(
        &t,
        CSV,
        &[
            "e.toml",
            "line 26",
            "key search.x_max_m",
            "wider than the track",
        ],
    );
    let t = EXPERIMENT.replace("x_min_m = 12.7", "x_min_m = -20.0");
    bad(
        &t,
        CSV,
        &["e.toml", "key search.x_min_m", "wider than the track"],
    );
}

#[test]
fn unknown_quantity_and_key() {
    let t = EXPERIMENT.replace("quantity = \"contact_force\"", "quantity = \"force\"");
    bad(&t, CSV, &["e.toml", "line 21", "force"]);
    let t = EXPERIMENT.replace("wheelset = 1", "wheelset = 1\nspeed = 3");
    bad(&t, CSV, &["e.toml", "line 23", "speed"]);
}

#[test]
fn wheelset_out_of_range_and_missing_place() {
    let t = EXPERIMENT.replace("wheelset = 1", "wheelset = 5");
    bad(
        &t,
        CSV,
        &["e.toml", "key sensors[1].wheelset", "1, 2, 3 or 4"],
    );
    let t = EXPERIMENT.replace("x_m = 15.2\n", "");
    bad(&t, CSV, &["e.toml", "key sensors[0]", "needs x_m"]);
}

#[test]
fn bad_scenario_value_names_the_key() {
    let t = EXPERIMENT.replace("distance_m = 5.0", "distance_m = 50.0");
    bad(&t, CSV, &["e.toml", "run.distance_m"]);
}

#[test]
fn unknown_nuisance_key_names_line_and_column() {
    let toml = format!("{EXPERIMENT}\n[nuisance]\nspeed = false\nwind = true\n");
    bad(&toml, CSV, &["e.toml", "line", "column", "wind"]);
}

/// The model-form options: `search.discrepancy` (default on) and `nuisance.rail_bending`
/// (default off) are read; a discrepancy that is not a boolean names its key.
#[test]
fn discrepancy_and_rail_bending_keys() {
    let dir = tempfile::tempdir().unwrap();
    let set = load(dir.path(), EXPERIMENT, CSV).unwrap();
    assert!(set.search.field.discrepancy && !set.search.field.switches.rail_bending);
    let toml = format!(
        "{}\n[nuisance]\nrail_bending = true\n",
        EXPERIMENT.replace("x_max_m = 17.7", "x_max_m = 17.7\ndiscrepancy = false")
    );
    let set = load(dir.path(), &toml, CSV).unwrap();
    assert!(!set.search.field.discrepancy && set.search.field.switches.rail_bending);
    assert!(set.search.field.switches.speed);
    let toml = EXPERIMENT.replace("x_max_m = 17.7", "x_max_m = 17.7\ndiscrepancy = 2");
    bad(&toml, CSV, &["e.toml", "discrepancy"]);
}

#[test]
fn false_alarm_rate_out_of_range() {
    let toml = EXPERIMENT.replace("x_max_m = 17.7", "x_max_m = 17.7\nfalse_alarm_rate = 1.5");
    bad(
        &toml,
        CSV,
        &[
            "e.toml",
            "search.false_alarm_rate",
            "1.5",
            "0 < false_alarm_rate < 1",
        ],
    );
}

#[test]
fn profile_sd_out_of_range() {
    for v in ["0", "0.01", "-5e-5"] {
        let toml = EXPERIMENT.replace(
            "x_max_m = 17.7",
            &format!("x_max_m = 17.7\nprofile_sd_m = {v}"),
        );
        bad(
            &toml,
            CSV,
            &[
                "e.toml",
                "search.profile_sd_m",
                "0 < profile_sd_m <= 0.001 m",
                "column",
            ],
        );
    }
}

/// `search.profile_basis`: cubic B-splines by default, linear hats when asked; another
/// value is an error naming the key, its line and the values allowed.
#[test]
fn profile_basis_is_read_and_checked() {
    use railtwin_identify::ProfileBasis;
    let dir = tempfile::tempdir().unwrap();
    let set = load(dir.path(), EXPERIMENT, CSV).unwrap();
    assert_eq!(set.search.field.profile_basis, ProfileBasis::Cubic);
    let with = |v: &str| {
        EXPERIMENT.replace(
            "x_max_m = 17.7",
            &format!("x_max_m = 17.7\nprofile_sd_m = 5e-5\nprofile_basis = {v}"),
        )
    };
    let set = load(dir.path(), &with("\"linear\""), CSV).unwrap();
    assert_eq!(set.search.field.profile_basis, ProfileBasis::Linear);
    assert_eq!(set.search.field.profile_sd_m, Some(5e-5));
    bad(
        &with("\"quintic\""),
        CSV,
        &[
            "e.toml",
            "line 28, column 17",
            "profile_basis",
            "quintic",
            "linear",
            "cubic",
        ],
    );
}

/// A sensor's `offset_sd` (how well its zero is known) must be a positive number in the
/// quantity's unit; a valid one is read.
#[test]
fn offset_sd_out_of_range() {
    for v in ["0", "-700.0", "nan"] {
        let toml = EXPERIMENT.replace("wheelset = 1", &format!("wheelset = 1\noffset_sd = {v}"));
        bad(
            &toml,
            CSV,
            &[
                "e.toml",
                "sensors[1].offset_sd",
                "allowed a finite number > 0",
                "contact_force (N)",
                "line 23",
            ],
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let toml = EXPERIMENT.replace("wheelset = 1", "wheelset = 1\noffset_sd = 700.0");
    let set = load(dir.path(), &toml, CSV).unwrap();
    let sensors = &set.experiments[0].sensors;
    assert_eq!(
        (sensors[0].offset_sd, sensors[1].offset_sd),
        (None, Some(700.0))
    );
}

/// The field method fits what it can: a missing value is masked and a record longer than
/// the run is fitted where it overlaps (both reported by the identification), not refused.
#[test]
fn field_method_accepts_missing_values_and_a_longer_record() {
    let dir = tempfile::tempdir().unwrap();
    let toml = EXPERIMENT.replace("x_max_m = 17.7", "x_max_m = 17.7\nmethod = \"field\"");
    let csv = "time_s,u1,f1\n0,1e-3,68000\n0.001,NaN,68100\n0.002,,68200\n99,1e-3,68000\n";
    let set = load(dir.path(), &toml, csv).unwrap();
    assert_eq!(set.search.method, railtwin_identify::Method::Field);
    let e = &set.experiments[0];
    assert_eq!(e.times_s, vec![0.0, 0.001, 0.002, 99.0]);
    assert!(e.values[0][1].is_nan() && e.values[0][2].is_nan());
    assert_eq!(e.values[1][3], 68000.0);
    // the same file with the default method is refused at the first problem
    let csv_long = "time_s,u1,f1\n0,1e-3,68000\n99,1e-3,68000\n";
    bad(
        EXPERIMENT,
        csv_long,
        &[
            "m.csv",
            "line 3",
            "column 'time_s'",
            "outside the run",
            "method = \"field\"",
        ],
    );
}

#[test]
fn nuisance_switches_are_read() {
    let dir = tempfile::tempdir().unwrap();
    let toml = format!("{EXPERIMENT}\n[nuisance]\nclock = false\ngains = false\n");
    let set = load(dir.path(), &toml, CSV).unwrap();
    let sw = set.search.field.switches;
    assert!(!sw.clock && !sw.gains);
    assert!(
        sw.speed && sw.carbody_mass && sw.offsets && sw.fastener_stiffness && sw.fastener_damping
    );
}
