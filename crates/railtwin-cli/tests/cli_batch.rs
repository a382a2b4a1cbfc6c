//! `railtwin simulate` with several scenarios: a parallel batch whose CSVs are byte for byte
//! those of the same scenarios run one at a time, checked before anything is written.

mod common;
use common::railtwin;

fn scenario(gamma: f64) -> String {
    format!("[run]\ndistance_m = 3.0\n[output]\nevery_n_steps = 5\n[[track.failed_fasteners]]\nx_m = 2.7\ngamma = {gamma}\n")
}

#[test]
fn batch_csvs_equal_single_runs() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (name, g) in [("a", 0.0), ("b", 0.5), ("c", 1.0)] {
        std::fs::write(d.join(format!("{name}.toml")), scenario(g)).unwrap();
    }
    let out = railtwin(
        &[
            "simulate",
            "--scenario",
            "a.toml",
            "--scenario",
            "b.toml",
            "--scenario",
            "c.toml",
            "--out-dir",
            "batch",
            "--jobs",
            "2",
        ],
        d,
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    for name in ["a", "b", "c"] {
        let single = railtwin(
            &[
                "simulate",
                "--scenario",
                &format!("{name}.toml"),
                "--out",
                &format!("{name}.csv"),
            ],
            d,
        );
        assert!(single.status.success());
        let batch = std::fs::read(d.join("batch").join(format!("{name}.csv"))).unwrap();
        let one = std::fs::read(d.join(format!("{name}.csv"))).unwrap();
        assert!(!one.is_empty());
        assert_eq!(batch, one, "{name}: batch CSV differs from the single run");
    }
}

#[test]
fn batch_with_a_bad_scenario_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(d.join("good.toml"), scenario(0.5)).unwrap();
    std::fs::write(d.join("bad.toml"), scenario(1.5)).unwrap();
    let out = railtwin(
        &[
            "simulate",
            "--scenario",
            "good.toml",
            "--scenario",
            "bad.toml",
            "--out-dir",
            "batch",
        ],
        d,
    );
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.toml") && err.contains("gamma") && err.contains("1.5"),
        "{err}"
    );
    assert!(
        !d.join("batch").exists(),
        "a directory was made for a batch that did not run"
    );
}
