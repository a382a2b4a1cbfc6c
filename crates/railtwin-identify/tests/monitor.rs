//! Two maps of the same 2 km line with known changes: the comparison finds every injected
//! deterioration and flags nothing else; the work list's order and chainage; bad input.

use std::path::Path;

use railtwin_identify::monitor::{
    self, compare, format_chainage, read_map, worklist, Chainage, CompareSettings, WorklistSettings,
};
use rand::{rngs::StdRng, SeedableRng};
use rand_distr::{Distribution, Normal as RNormal};
use statrs::distribution::{ContinuousCDF, Normal};

const LS: f64 = 0.6;
const N: usize = 3334; // 2 km at 0.6 m
const X0: f64 = 0.2;

/// A map as identify-line writes it: per-fastener healthy scatter `h` (the same in both
/// campaigns), the campaign's own fit noise of std `std` (stated) plus an unstated
/// campaign error of std `extra`, and `gamma` per fastener.
fn write_map(
    path: &Path,
    h: &[f64],
    gamma: &[f64],
    std: f64,
    extra: f64,
    detected: &[usize],
    seed: u64,
) {
    let mut rng = StdRng::seed_from_u64(seed);
    let noise = RNormal::new(0.0, 1.0).unwrap();
    let mut out =
        String::from("x_m,segment,support,support_std,gamma,gamma_std,z,p_fail,detected\n");
    for i in 0..h.len() {
        let s =
            h[i] * (1.0 - gamma[i]) + std * noise.sample(&mut rng) + extra * noise.sample(&mut rng);
        let det = detected.contains(&i);
        out += &format!(
            "{},{},{},{},{},{},{},{},{}\n",
            X0 + i as f64 * LS,
            i / 84,
            s,
            std,
            (1.0 - s).clamp(0.0, 1.0),
            std,
            if det { -9.0 } else { noise.sample(&mut rng) },
            if det { 0.99 } else { 0.0 },
            det
        );
    }
    std::fs::write(path, out).unwrap();
}

struct Pair {
    _dir: tempfile::TempDir,
    base: std::path::PathBuf,
    cur: std::path::PathBuf,
    injected: Vec<(usize, f64)>,
    failed_both: usize,
}

fn pair() -> Pair {
    let dir = tempfile::tempdir().unwrap();
    let mut rng = StdRng::seed_from_u64(7);
    let scatter = RNormal::new(1.0, 0.1).unwrap();
    let h: Vec<f64> = (0..N).map(|_| scatter.sample(&mut rng)).collect();
    let mut g0 = vec![0.0; N];
    // A fastener already failed in the baseline (no change: on the work list, not deteriorated).
    let failed_both = 1500;
    g0[failed_both] = 1.0;
    let mut g1 = g0.clone();
    let injected = vec![
        (120, 0.25),
        (700, 0.3),
        (1333, 0.35),
        (2100, 0.4),
        (3000, 0.28),
    ];
    for &(i, dg) in &injected {
        g1[i] = dg;
    }
    let base = dir.path().join("base.csv");
    let cur = dir.path().join("cur.csv");
    // Stated std 0.02 per map, an unstated campaign error of 0.02 in the current one.
    write_map(&base, &h, &g0, 0.02, 0.0, &[failed_both], 1);
    write_map(&cur, &h, &g1, 0.02, 0.02, &[failed_both, 2100], 2);
    Pair {
        _dir: dir,
        base,
        cur,
        injected,
        failed_both,
    }
}

#[test]
fn every_injected_deterioration_is_found_and_nothing_else() {
    let p = pair();
    let b = read_map(&p.base).unwrap();
    let c = read_map(&p.cur).unwrap();
    assert!((b.spacing_m - LS).abs() < 1e-9);
    let cmp = compare(&b, &c, &CompareSettings::default()).unwrap();
    // Threshold: Bonferroni over 1000 / 0.6 fasteners at 0.01 per km (the quantile from
    // statrs' normal; 4.378 by bisection of erfc).
    let alpha = 0.01 / (1000.0 / LS);
    let zt = Normal::new(0.0, 1.0).unwrap().inverse_cdf(1.0 - alpha);
    assert!((cmp.z_threshold - zt).abs() < 1e-12);
    assert!((zt - 4.3776).abs() < 0.001, "{zt}");
    // The unstated term: the current campaign's extra 0.02 (the robust spread's estimate).
    assert!(
        (cmp.s_model - 0.02).abs() < 0.005,
        "s_model {}",
        cmp.s_model
    );
    let found: Vec<usize> = cmp
        .changes
        .iter()
        .enumerate()
        .filter(|(_, ch)| ch.deteriorated)
        .map(|(i, _)| i)
        .collect();
    let want: Vec<usize> = p.injected.iter().map(|&(i, _)| i).collect();
    assert_eq!(found, want, "deteriorated fasteners");
    assert_eq!(cmp.deteriorated, 5);
    assert_eq!(cmp.matched, N);
    // The row columns: the change of an injected fastener is about -dg x its healthy support.
    let ch = &cmp.changes[2100];
    assert!(ch.change < -0.25 && (ch.change_std - 0.0346).abs() < 0.005 && ch.z < -cmp.z_threshold);
    assert!((ch.x_m - (X0 + 2100.0 * LS)).abs() < 1e-9);
    let csv = cmp.changes_csv();
    assert_eq!(csv.lines().count(), N + 1);
    assert!(csv.starts_with("x_m,presence,support_baseline,"));
}

#[test]
fn worklist_orders_failed_then_deteriorated_and_keeps_first_seen() {
    let p = pair();
    let b = read_map(&p.base).unwrap();
    let c = read_map(&p.cur).unwrap();
    let cmp = compare(&b, &c, &CompareSettings::default()).unwrap();
    let x_failed = X0 + p.failed_both as f64 * LS;
    let settings = WorklistSettings {
        chainage: Chainage {
            line_origin_m: X0,
            chainage_offset_m: 12_000.0,
        },
        campaign: "2026-12".into(),
        previous: vec![(x_failed, "2026-06".into())],
    };
    let items = worklist(&c, Some(&cmp), &settings);
    assert_eq!(
        items.len(),
        6,
        "1 failed in both, 5 deteriorated (one also detected)"
    );
    // The two detected (p_fail 0.99) first, by gamma: the one failed since the baseline
    // (gamma ~1) before the one at 2100 (gamma ~0.4).
    assert_eq!(items[0].fastener, p.failed_both as i64);
    assert_eq!(items[0].reason, "failed");
    assert_eq!(items[0].first_seen, "2026-06");
    assert_eq!(items[0].chainage, format_chainage(12_000.0 + 1500.0 * LS));
    assert_eq!(items[0].chainage, "12+900.0");
    assert_eq!(items[1].fastener, 2100);
    assert_eq!(items[1].reason, "failed, deteriorated");
    assert_eq!(items[1].first_seen, "2026-12");
    // Then the deteriorated ones by z, most negative first.
    let zs: Vec<f64> = items[2..].iter().map(|w| w.change_z).collect();
    assert!(zs.windows(2).all(|w| w[0] <= w[1]), "{zs:?}");
    assert!(items[2..].iter().all(|w| w.reason == "deteriorated"));
    assert_eq!(
        items.iter().map(|w| w.rank).collect::<Vec<_>>(),
        (1..=6).collect::<Vec<_>>()
    );
    // Without a baseline: only the detected ones, the change empty.
    let alone = worklist(&c, None, &settings);
    assert_eq!(alone.len(), 2);
    let csv = monitor::worklist_csv(&alone);
    let row: Vec<&str> = csv.lines().nth(1).unwrap().split(',').collect();
    assert_eq!(row.len(), 17, "{row:?}"); // the reason "failed" has no comma
    assert_eq!(
        &row[13..16],
        &["", "", ""],
        "change, change_std, change_z empty"
    );
}

#[test]
fn a_fastener_in_one_map_only_is_reported() {
    let dir = tempfile::tempdir().unwrap();
    let head = "x_m,segment,support,support_std,gamma,gamma_std,z,p_fail,detected\n";
    let row = |x: f64, s: f64| format!("{x},0,{s},0.03,{},0.03,0,0,false\n", 1.0 - s);
    let b: String =
        head.to_string() + &(0..30).map(|i| row(i as f64 * LS, 1.0)).collect::<String>();
    let c: String =
        head.to_string() + &(1..31).map(|i| row(i as f64 * LS, 1.0)).collect::<String>();
    std::fs::write(dir.path().join("b.csv"), b).unwrap();
    std::fs::create_dir(dir.path().join("cur")).unwrap();
    std::fs::write(dir.path().join("cur/fasteners.csv"), c).unwrap();
    let cmp = compare(
        &read_map(&dir.path().join("b.csv")).unwrap(),
        &read_map(&dir.path().join("cur")).unwrap(),
        &CompareSettings::default(),
    )
    .unwrap();
    assert_eq!(
        (cmp.matched, cmp.baseline_only, cmp.current_only),
        (29, 1, 1)
    );
    assert_eq!(cmp.changes[0].presence.as_str(), "baseline_only");
    assert!(cmp.changes[0].change.is_nan() && !cmp.changes[0].deteriorated);
    assert_eq!(cmp.changes[30].presence.as_str(), "current_only");
}

#[test]
fn bad_input_names_the_file_line_and_value() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("f.csv");
    std::fs::write(
        &p,
        "x_m,segment,support,support_std,gamma,gamma_std,z,p_fail,detected\n0,0,1,0.1,0,0.1,0,0,false\n0.6,0,abc,0.1,0,0.1,0,0,false\n",
    )
    .unwrap();
    let e = read_map(&p).unwrap_err();
    assert!(e.is_bad_input());
    let msg = e.to_string();
    assert!(
        msg.contains("f.csv")
            && msg.contains("line 3")
            && msg.contains("'support'")
            && msg.contains("'abc'"),
        "{msg}"
    );
    std::fs::write(&p, "x_m,support\n0,1\n").unwrap();
    let msg = read_map(&p).unwrap_err().to_string();
    assert!(msg.contains("no column 'support_std'"), "{msg}");
    std::fs::write(
        &p,
        "x_m,segment,support,support_std,gamma,gamma_std,z,p_fail,detected\n0,0,1,0.1,0,0.1,0,0,false\n0.6,0,1,0.1,0,0.1,0,0,false\n0.6,0,1,0.1,0,0.1,0,0,false\n",
    )
    .unwrap();
    let msg = read_map(&p).unwrap_err().to_string();
    assert!(msg.contains("0.6 m is given twice"), "{msg}");
    // Different spacings: not the same line.
    let q = dir.path().join("g.csv");
    let head = "x_m,segment,support,support_std,gamma,gamma_std,z,p_fail,detected\n";
    std::fs::write(
        &p,
        format!("{head}0,0,1,0.1,0,0.1,0,0,false\n0.6,0,1,0.1,0,0.1,0,0,false\n"),
    )
    .unwrap();
    std::fs::write(
        &q,
        format!("{head}0,0,1,0.1,0,0.1,0,0,false\n0.625,0,1,0.1,0,0.1,0,0,false\n"),
    )
    .unwrap();
    let e = compare(
        &read_map(&p).unwrap(),
        &read_map(&q).unwrap(),
        &CompareSettings::default(),
    )
    .unwrap_err();
    assert!(
        e.is_bad_input() && e.to_string().contains("spacing 0.625 m"),
        "{e}"
    );
}
