//! The README's table of how the paper's numbers move with the time step and the mesh:
//! `railtwin paper` for dt in {2e-4, 1e-4, 5e-5} s x {1, 2, 4} elements per fastener
//! spacing, over the whole run and after the first 10 m of travel (`--settle-m 10`, without
//! the start-up transient). Ignored (about two minutes); print it with
//!
//! ```text
//! cargo test --release -p railtwin-cli --test sweep_dt_mesh -- --ignored --nocapture
//! ```

use std::process::Command;

#[test]
#[ignore = "about two minutes; prints the README's dt x mesh table"]
fn sweep_dt_and_mesh() {
    let dir = tempfile::tempdir().unwrap();
    for settle in ["0", "10"] {
        println!(
            "\nExtremes {}:\n",
            if settle == "0" {
                "over the whole run".to_string()
            } else {
                format!("after the first {settle} m of travel")
            }
        );
        println!(
            "| dt (s) | elements per spacing | F_w1 range, gamma 0 (kN) | F_w1 max, gamma 0.5 / 1 (kN) \
             | u_FSF max, gamma 0 / 0.5 / 1 (mm) | max abs carbody acc, gamma 0 / 0.5 / 1 (m/s^2) \
             | acc ratio 0.5/0, 1/0 | u(65.2 m) max at 62 km/h (mm) |"
        );
        println!("|---|---|---|---|---|---|---|---|");
        for dt in ["2e-4", "1e-4", "5e-5"] {
            for n in ["1", "2", "4"] {
                let out_dir = dir.path().join(format!("dt{dt}_n{n}_s{settle}"));
                let out = Command::new(env!("CARGO_BIN_EXE_railtwin"))
                    .args(["paper", "--dt", dt, "--elements-per-spacing", n])
                    .args(["--settle-m", settle, "--every-n-steps", "1000"])
                    .arg("--out-dir")
                    .arg(&out_dir)
                    .output()
                    .unwrap();
                assert!(
                    out.status.success(),
                    "{}",
                    String::from_utf8_lossy(&out.stderr)
                );
                let text = std::fs::read_to_string(out_dir.join("paper.json")).unwrap();
                let json: serde_json::Value = serde_json::from_str(&text).unwrap();
                let c = json["cases"].as_array().unwrap();
                let v = |i: usize, k: &str| c[i][k].as_f64().unwrap();
                let a: Vec<f64> = (0..4).map(|i| v(i, "carbody_acc_max_m_s2")).collect();
                println!(
                    "| {dt} | {n} | {:.2} - {:.2} | {:.2} / {:.2} | {:.4} / {:.4} / {:.4} \
                     | {:.3e} / {:.3e} / {:.3e} | {:.2}x / {:.2}x | {:.4} |",
                    v(0, "contact_force_w1_min_N") * 1e-3,
                    v(0, "contact_force_w1_max_N") * 1e-3,
                    v(1, "contact_force_w1_max_N") * 1e-3,
                    v(2, "contact_force_w1_max_N") * 1e-3,
                    v(0, "rail_u_fsf_max_m") * 1e3,
                    v(1, "rail_u_fsf_max_m") * 1e3,
                    v(2, "rail_u_fsf_max_m") * 1e3,
                    a[0],
                    a[1],
                    a[2],
                    a[1] / a[0],
                    a[2] / a[0],
                    v(3, "rail_u_fsf_max_m") * 1e3,
                );
            }
        }
    }
}
