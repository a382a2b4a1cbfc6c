//! Output files honour the umask like those of any other tool: under umask 022 every file
//! that `simulate`, `paper`, `synth`, `identify` and `fmu` write is readable by group and
//! others (0644), under umask 027 it is 0640. (The Python commands are tested in
//! tests/python/test_exit_codes_and_modes.py.)
#![cfg(unix)]

use std::os::unix::fs::PermissionsExt;
use std::path::Path;
use std::process::Command;

/// Runs `railtwin args` in `dir` under `umask` (through sh, so the test process's own umask
/// is left alone) and checks that it succeeds.
fn railtwin_under_umask(umask: &str, args: &[&str], dir: &Path) {
    let out = Command::new("sh")
        .arg("-c")
        .arg(format!("umask {umask} && exec \"$0\" \"$@\""))
        .arg(env!("CARGO_BIN_EXE_railtwin"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("sh runs");
    assert!(
        out.status.success(),
        "railtwin {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Every regular file under `dir` with its mode bits, sorted.
fn modes(dir: &Path) -> Vec<(String, u32)> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let e = e.unwrap();
        let p = e.path();
        if p.is_dir() {
            out.extend(modes(&p));
        } else {
            let m = e.metadata().unwrap().permissions().mode() & 0o777;
            out.push((p.display().to_string(), m));
        }
    }
    out.sort();
    out
}

/// Writes every kind of output under `umask` into a fresh directory; returns it.
fn write_everything(umask: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    std::fs::write(
        d.join("small.toml"),
        "[run]\nx_front_start_m = 10.0\ndistance_m = 20.0\n\n[track]\nx_start_m = -9.8\nx_end_m = 40.2\nfailed_fasteners = []\n",
    )
    .unwrap();
    let mut fake = b"\x7fELF".to_vec();
    fake.extend_from_slice(&[0u8; 60]);
    std::fs::write(d.join("lib.so"), &fake).unwrap();

    let out = d.join("out");
    let o = |p: &str| out.join(p).display().to_string();
    let runs: Vec<Vec<String>> = vec![
        vec![
            "simulate".into(),
            "--scenario".into(),
            "small.toml".into(),
            "--out".into(),
            o("sim/run.csv"),
            "--plots".into(),
            o("sim/plots"),
        ],
        vec!["paper".into(), "--out-dir".into(), o("paper")],
        vec![
            "synth".into(),
            "--scenario".into(),
            "small.toml".into(),
            "--failed".into(),
            "13.325:0.6".into(),
            "--wayside-every".into(),
            "4".into(),
            "--from".into(),
            "10.2".into(),
            "--to".into(),
            "20.2".into(),
            "--out".into(),
            o("synth"),
        ],
        vec![
            "identify".into(),
            "--experiment".into(),
            o("synth/experiment.toml"),
            "--out".into(),
            o("id/result.json"),
            "--plots".into(),
            o("id/plots"),
        ],
        vec![
            "fmu".into(),
            "--binary".into(),
            "lib.so".into(),
            "--out".into(),
            o("dist/x.fmu"),
        ],
        vec![
            "fmu".into(),
            "--write-model-description".into(),
            o("md/modelDescription.xml"),
        ],
    ];
    for args in &runs {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        railtwin_under_umask(umask, &args, d);
    }
    dir
}

#[test]
fn outputs_are_0644_under_umask_022_and_0640_under_027() {
    for (umask, want) in [("022", 0o644), ("027", 0o640)] {
        let dir = write_everything(umask);
        let files = modes(&dir.path().join("out"));
        // Every command's outputs are there: CSV, PNG, JSON, TOML, FMU, XML.
        for ext in [".csv", ".png", ".json", ".toml", ".fmu", ".xml"] {
            assert!(
                files.iter().any(|(p, _)| p.ends_with(ext)),
                "no {ext} file written: {files:?}"
            );
        }
        assert!(files.len() >= 20, "{} files: {files:?}", files.len());
        let wrong: Vec<String> = files
            .iter()
            .filter(|(_, m)| *m != want)
            .map(|(p, m)| format!("{p}: {m:o}"))
            .collect();
        assert!(
            wrong.is_empty(),
            "under umask {umask} files must be {want:o}: {wrong:?}"
        );
    }
}
