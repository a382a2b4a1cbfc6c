//! `railtwin synth` with model-form error: the data come from a richer model (Timoshenko rail
//! on pads, a heavier and differently sprung vehicle, a softer contact) while the experiment
//! file keeps the paper's model; and a rail profile given to the fit that differs from the
//! data's (noise, short-wave amplitude error, shift). The real binary on short runs.

use std::path::Path;

mod common;
use common::railtwin;

/// A 20 m pass over a 50 m rail (0.9 s, 9000 steps).
const SMALL: &str = "[run]\nx_front_start_m = 10.0\ndistance_m = 20.0\n\n[track]\nx_start_m = -9.8\nx_end_m = 40.2\nfailed_fasteners = []\n";

fn ok(out: std::process::Output) {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// `synth` of the small case (5 displacement sensors, no noise, healthy scatter CoV 10 %)
/// into `out` with the `extra` options.
fn synth_small(d: &Path, out: &str, extra: &[&str]) {
    std::fs::write(d.join("small.toml"), SMALL).unwrap();
    let mut args = vec![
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
        "--noise",
        "0",
        "--scatter-cov",
        "0.1",
        "--seed",
        "5",
        "--out",
        out,
    ];
    args.extend_from_slice(extra);
    ok(railtwin(&args, d));
}

/// The largest value of each column of a measurements file (the peak deflection, m).
fn column_peaks(path: &Path) -> Vec<f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let n = lines.next().unwrap().split(',').count() - 1;
    let mut peak = vec![f64::NEG_INFINITY; n];
    for l in lines {
        for (i, v) in l.split(',').skip(1).enumerate() {
            peak[i] = peak[i].max(v.parse::<f64>().unwrap());
        }
    }
    peak
}

/// Static deflection under a unit point load of an infinite Timoshenko beam (bending
/// stiffness `ei`, shear stiffness `kga`) on a Winkler foundation `k` N/m^2, at distance `x`
/// from the load, m/N: `w = (1/pi) int_0^inf (1 + s xi^2) cos(xi x) / (EI xi^4 + k s xi^2 +
/// k) dxi`, `s = EI / (kappa G A)` (the Fourier transform of `EI w'''' - k s w'' + k w = q -
/// s q''`); `kga = inf` is the Euler-Bernoulli beam. Simpson's rule to xi = 400 /m (the tail
/// is below 1e-3 of the value).
fn boef_deflection_m_per_n(ei: f64, kga: f64, k: f64, x: f64) -> f64 {
    let s = ei / kga;
    let (n, top) = (400_000, 400.0);
    let h = top / n as f64;
    let mut sum = 0.0;
    for i in 0..=n {
        let xi = i as f64 * h;
        let f = (1.0 + s * xi * xi) * (xi * x).cos() / (ei * xi.powi(4) + k * s * xi * xi + k);
        let c = if i == 0 || i == n {
            1.0
        } else if i % 2 == 1 {
            4.0
        } else {
            2.0
        };
        sum += c * f;
    }
    sum * h / 3.0 / std::f64::consts::PI
}

/// `--model-form-error`: truth.json states the data's physics (each the nominal times the
/// issue's factor); the experiment file is the one written without the flag, byte for byte;
/// the peak deflection at each sensor grows by what the statics predict.
#[test]
fn model_form_error_changes_the_data_not_the_experiment() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // the reference on the same mesh as the flag's data (8 elements per spacing), so that
    // the ratio below is the physics', not the mesh's
    synth_small(d, "paper", &["--data-elements-per-spacing", "8"]);
    synth_small(d, "mfe", &["--model-form-error"]);
    let exp = |o: &str| std::fs::read_to_string(d.join(o).join("experiment.toml")).unwrap();
    assert_eq!(
        exp("paper"),
        exp("mfe"),
        "the flag changed the experiment file"
    );
    // the experiment's scenario is the paper's model
    let e: toml::Table = toml::from_str(&exp("mfe")).unwrap();
    let sc = e["scenario"].as_table().unwrap();
    assert!(sc["track"].get("rail_beam").is_none());
    assert!(sc["track"].get("pad_length_m").is_none());
    assert_eq!(sc["track"]["elements_per_spacing"].as_integer(), Some(1));
    assert_eq!(
        sc["vehicle"]["primary_stiffness_n_per_m"].as_float(),
        Some(1.4e6)
    );
    assert_eq!(
        sc["contact"]["hertz_constant_n_per_m1_5"].as_float(),
        Some(9.37e10)
    );

    let truth: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("mfe/truth.json")).unwrap()).unwrap();
    let f = &truth["field"];
    let p = &f["physics"];
    assert_eq!(p["rail_beam"], "timoshenko");
    assert_eq!(p["pad_length_m"].as_f64(), Some(0.156));
    assert_eq!(f["elements_per_spacing"].as_u64(), Some(8));
    let close = |v: &serde_json::Value, want: f64| {
        let got = v.as_f64().unwrap();
        assert!((got - want).abs() <= 1e-12 * want, "{got} vs {want}");
    };
    // Table 1 and Eq. 11 times the factors
    close(&p["primary_stiffness_n_per_m"], 1.4e6 * 1.10);
    close(&p["primary_damping_n_s_per_m"], 3.0e4 * 0.80);
    close(&p["bogie_mass_kg"], 1300.0 * 1.08);
    close(&p["wheelset_mass_kg"], 900.0 * 1.05);
    close(&p["hertz_constant_n_per_m1_5"], 9.37e10 * 0.92);
    close(&f["carbody_mass_kg"], 21800.0 * 1.12);

    // Statics: the track is linear, so the peak deflection scales with the wheel load
    // (m_v/4 + m_t/2 + m_w) g, x (24416/4 + 702 + 945) / (21800/4 + 650 + 900) = 1.10729;
    // the Timoshenko rail's shear adds to the deflection under a bogie (two loads 2.2 m
    // apart) the ratio of the continuous Timoshenko and Euler-Bernoulli beams on the smeared
    // foundation k_f / l_s; the pads (0.156 m of 0.625 m) leave the smeared foundation as
    // it is; the suspension and contact factors change only the dynamics.
    let load = (24416.0 / 4.0 + 1404.0 / 2.0 + 945.0) / (21800.0 / 4.0 + 650.0 + 900.0);
    let (ei, k) = (2.06e11 * 3.217e-5, 1.6256e7 / 0.625);
    let kga = 0.4 * 7.92e10 * 7.67e-3;
    let pair = |kga: f64| {
        boef_deflection_m_per_n(ei, kga, k, 0.0) + boef_deflection_m_per_n(ei, kga, k, 2.2)
    };
    let shear = pair(kga) / pair(f64::INFINITY);
    let predicted = load * shear;
    assert!((1.145..1.150).contains(&predicted), "{predicted}");
    let (a, b) = (
        column_peaks(&d.join("paper/measurements.csv")),
        column_peaks(&d.join("mfe/measurements.csv")),
    );
    assert_eq!(a.len(), 5);
    for (i, (pa, pb)) in a.iter().zip(&b).enumerate() {
        let ratio = pb / pa;
        // 1.5 %: the dynamic part at 80 km/h, the discrete supports and the clamped ends
        // (measured 0.2-0.6 %)
        assert!(
            (ratio / predicted - 1.0).abs() < 0.015,
            "sensor {i}: peak {pb} m with the flag, {pa} m without: ratio {ratio}, statics {predicted}"
        );
    }
}

/// Out-of-range values exit 2 naming the option, the value and the range.
#[test]
fn model_form_options_are_checked() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (opt, val, range) in [
        ("--hertz-factor", "3", "0.5 ..= 2"),
        ("--primary-stiffness-factor", "0.1", "0.5 ..= 2"),
        ("--data-pad-length-m", "0.7", "0 ..= 0.625 m"),
        ("--data-rail-shear-coefficient", "1.5", "0.1 ..= 1"),
        ("--profile-noise-m", "0.5", "0 ..= 0.01 m"),
    ] {
        let out = railtwin(
            &["synth", "--wayside-every", "5", opt, val, "--out", "x"],
            d,
        );
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{opt}: {err}");
        assert!(
            err.contains(opt) && err.contains(val) && err.contains(range),
            "{opt}: {err}"
        );
        assert!(!d.join("x").exists());
    }
    let out = railtwin(
        &["synth", "--wayside-every", "5", "--data-rail-beam", "shear"],
        d,
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("timoshenko"));
}

/// The profile points of an experiment file's `[scenario.irregularity]`.
fn profile_points(path: &Path) -> Vec<(f64, f64)> {
    let e: toml::Table = toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    e["scenario"]["irregularity"]["points"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| {
            let p = p.as_array().unwrap();
            (p[0].as_float().unwrap(), p[1].as_float().unwrap())
        })
        .collect()
}

/// The scenario of an experiment file (its `[scenario]` table).
fn experiment_scenario(path: &Path) -> railtwin_model::Scenario {
    let e: toml::Table = toml::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    toml::from_str(&toml::to_string(&e["scenario"]).unwrap()).unwrap()
}

/// The profile a scenario's `[irregularity]` gives over its rail.
fn rail_profile(sc: &railtwin_model::Scenario) -> railtwin_model::RailProfile {
    let irr = sc.irregularity.as_ref().expect("a profile");
    irr.profile(sc.track.x_start_m, sc.track.x_end_m)
}

/// `synth --line-m 10 --spectrum german-low` into `out` with the `extra` options.
fn synth_line(d: &Path, out: &str, extra: &[&str]) {
    let mut args = vec![
        "synth",
        "--line-m",
        "10",
        "--spectrum",
        "german-low",
        "--seed",
        "3",
        "--out",
        out,
    ];
    args.extend_from_slice(extra);
    ok(railtwin(&args, d));
}

/// The erroneous profile given to the fit: with all three errors 0 the output is the one
/// without them; the noise has the rms asked; a shift is recovered by cross-correlation; the
/// short-wave error is 0.2 of the true profile at 2 m wavelength and nothing at 10 m.
#[test]
fn the_profile_given_to_the_fit_has_the_errors_asked() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    synth_line(d, "plain", &[]);
    synth_line(
        d,
        "zero",
        &[
            "--profile-noise-m",
            "0",
            "--profile-short-wave-error",
            "0",
            "--profile-shift-m",
            "0",
        ],
    );
    for f in ["experiment.toml", "measurements.csv", "truth.json"] {
        assert_eq!(
            std::fs::read(d.join("plain").join(f)).unwrap(),
            std::fs::read(d.join("zero").join(f)).unwrap(),
            "{f}"
        );
    }
    // the true profile, generated from the plain experiment's scenario
    let sc = experiment_scenario(&d.join("plain/experiment.toml"));
    let truth = rail_profile(&sc);

    // noise: given - true is the noise, rms within 10 % (about 260 points: the rms of the
    // estimate scatters by 1/sqrt(2 n) = 4.4 %)
    synth_line(d, "noise", &["--profile-noise-m", "5e-5"]);
    let pts = profile_points(&d.join("noise/experiment.toml"));
    assert!(pts.len() > 200);
    let ms = pts
        .iter()
        .map(|&(x, z)| (z - truth.at(x)).powi(2))
        .sum::<f64>()
        / pts.len() as f64;
    let rms = ms.sqrt();
    assert!((rms / 5e-5 - 1.0).abs() < 0.10, "noise rms {rms} m");
    // and the data are those of the true profile
    assert_eq!(
        std::fs::read(d.join("plain/measurements.csv")).unwrap(),
        std::fs::read(d.join("noise/measurements.csv")).unwrap()
    );

    // shift of 1 m = 4 samples of 0.25 m: the lag of the largest cross-correlation
    synth_line(d, "shift", &["--profile-shift-m", "1.0"]);
    let pts = profile_points(&d.join("shift/experiment.toml"));
    let dx = pts[1].0 - pts[0].0;
    let best = (-12i32..=12)
        .map(|lag| {
            let c: f64 = pts
                .iter()
                .map(|&(x, z)| z * truth.at(x - f64::from(lag) * dx))
                .sum();
            (lag, c)
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .unwrap()
        .0;
    assert!(
        (f64::from(best) * dx - 1.0).abs() <= dx,
        "lag {best} x {dx} m"
    );

    // short-wave error: the Hann-windowed Fourier coefficient of (given - true) is 0.2 of
    // the true profile's at 2 m (inside the 1-3 m band) and nothing at 10 m (outside)
    synth_line(d, "band", &["--profile-short-wave-error", "0.2"]);
    let pts = profile_points(&d.join("band/experiment.toml"));
    let (x0, x1) = (pts[0].0, pts[pts.len() - 1].0);
    let coef = |f: &dyn Fn(f64, f64) -> f64, lambda: f64| {
        let w = std::f64::consts::TAU / lambda;
        let (mut re, mut im) = (0.0, 0.0);
        for &(x, z) in &pts {
            let hann = 0.5 - 0.5 * (std::f64::consts::TAU * (x - x0) / (x1 - x0)).cos();
            let v = hann * f(x, z);
            re += v * (w * x).cos();
            im += v * (w * x).sin();
        }
        re.hypot(im)
    };
    let err = |x: f64, z: f64| z - truth.at(x);
    let tru = |x: f64, _z: f64| truth.at(x);
    let r2 = coef(&err, 2.0) / coef(&tru, 2.0);
    assert!((r2 / 0.2 - 1.0).abs() < 0.10, "at 2 m: {r2}");
    let r10 = coef(&err, 10.0) / coef(&tru, 10.0);
    assert!(r10 < 0.01, "at 10 m: {r10}");
}

/// `--profile-interpolation cubic` alone gives the fit the true profile as points every
/// 0.25 m, read through the cubic spline (the data unchanged); the spline of those points
/// is closer to the true profile than their linear reading. Without a profile the option
/// is an error naming it.
#[test]
fn the_profile_interpolation_gives_points_read_as_asked() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    synth_line(d, "plain", &[]);
    synth_line(d, "cubic", &["--profile-interpolation", "cubic"]);
    assert_eq!(
        std::fs::read(d.join("plain/measurements.csv")).unwrap(),
        std::fs::read(d.join("cubic/measurements.csv")).unwrap()
    );
    let sc = experiment_scenario(&d.join("plain/experiment.toml"));
    let truth = rail_profile(&sc);
    let irr = experiment_scenario(&d.join("cubic/experiment.toml"))
        .irregularity
        .unwrap();
    assert_eq!(irr.interpolation, railtwin_model::Interpolation::Cubic);
    assert!(irr.spectrum.is_none());
    let pts = &irr.points;
    assert!(pts.len() > 200);
    for p in pts.windows(2) {
        assert!((p[1][0] - p[0][0] - 0.25).abs() < 1e-9 || p[1][0] == sc.track.x_end_m);
    }
    for p in pts {
        assert_eq!(p[1], truth.at(p[0]), "at x = {} m", p[0]);
    }
    let (x0, x1) = (sc.track.x_start_m, sc.track.x_end_m);
    let cubic = irr.profile(x0, x1);
    let mut lin = irr.clone();
    lin.interpolation = railtwin_model::Interpolation::Linear;
    let linear = lin.profile(x0, x1);
    let rms = |p: &railtwin_model::RailProfile| {
        let n = 4_000;
        let s: f64 = (0..n)
            .map(|i| {
                let x = x0 + 1.0 + (x1 - x0 - 2.0) * f64::from(i) / f64::from(n);
                (p.at(x) - truth.at(x)).powi(2)
            })
            .sum();
        (s / f64::from(n)).sqrt()
    };
    let (rc, rl) = (rms(&cubic), rms(&linear));
    assert!(rc < rl / 3.0, "cubic {rc:e} m, linear {rl:e} m");

    let out = railtwin(
        &[
            "synth",
            "--wayside-every",
            "5",
            "--profile-interpolation",
            "cubic",
            "--out",
            "x",
        ],
        d,
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--profile-interpolation"), "{err}");
    assert!(!d.join("x").exists());
    let out = railtwin(
        &[
            "synth",
            "--wayside-every",
            "5",
            "--profile-interpolation",
            "spline",
        ],
        d,
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("linear, cubic"));
}
