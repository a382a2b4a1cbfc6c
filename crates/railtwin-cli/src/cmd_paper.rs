//! `railtwin paper`: reproduce Section 5 of Wang, Mao & Hu (2015) — the three failure cases
//! at 80 km/h (gamma = 0, 0.5, 1) and the 62 km/h validation case — and compare with the
//! paper's numbers (docs/model.md).

use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};

use clap::Args;
use indicatif::{MultiProgress, ProgressDrawTarget};
use railtwin_model::{FailedFastener, IrregularityParams, Scenario};
use rayon::prelude::*;
use serde::Serialize;

use crate::atomic_file;
use crate::plots::{self, Chart, Curve, FinishedTraces};
use crate::runner::{self, RunOptions};
use crate::summary::RunSummary;
use crate::CliError;

/// Position of the failed fastener (FSF) of the paper, m (Section 5).
pub const FSF_X_M: f64 = 65.2;

/// The paper's numbers (Section 5; the table of docs/model.md).
pub mod reference {
    /// Wheelset-1 contact force range at gamma = 0, N.
    pub const CONTACT_FORCE_W1_GAMMA0_N: (f64, f64) = (67.52e3, 69.76e3);
    /// Largest wheelset-1 contact force at gamma = 0.5 and 1 (Fig. 6), N.
    pub const CONTACT_FORCE_MAX_GAMMA05_N: f64 = 70.15e3;
    /// See [`CONTACT_FORCE_MAX_GAMMA05_N`].
    pub const CONTACT_FORCE_MAX_GAMMA1_N: f64 = 70.71e3;
    /// Largest rail displacement at the FSF at gamma = 0, 0.5, 1 (Fig. 8), m.
    pub const RAIL_U_FSF_MAX_M: [f64; 3] = [1.37e-3, 1.63e-3, 2.01e-3];
    /// Largest car body acceleration at gamma = 0.5 and 1 over that at gamma = 0 (Fig. 7).
    pub const ACC_RATIO: [f64; 2] = [14.69, 36.56];
}

/// The long help of the command (also set on its subcommand in `main.rs`: clap lets the
/// subcommand's doc comment replace the long help of its arguments otherwise).
pub const LONG_ABOUT: &str = "Reproduce Section 5 of the paper (Wang, Mao & Hu 2015).\n\n\
    Runs four cases with the paper's data: gamma = 0, 0.5 and 1 for the fastener at \
    x = 65.2 m at 80 km/h (Cases three, one and two), and the 62 km/h validation case \
    (no failed fastener, rail displacement read at x = 65.2 m). Cases run in parallel. \
    Prints this model's numbers beside the paper's with their relative differences, and \
    writes into the output directory:\n  \
    - one time-history CSV per case (the columns of `railtwin simulate --help`),\n  \
    - fig5_rail_displacement_62kmh.png, fig6_contact_force_w1.png, \
    fig7_carbody_acceleration.png, fig8_rail_displacement_fsf.png (the paper's Figs. 5-8),\n  \
    - paper.json: {\"cases\": [{gamma, speed_kmh, contact_force_w1_min_N, \
    contact_force_w1_max_N, contact_force_max_N, rail_u_fsf_max_m, carbody_acc_max_m_s2, \
    wall_s}, ...]} (one entry per case, in the order above; contact_force_max_N is over \
    all four wheelsets, carbody_acc_max_m_s2 is the largest magnitude).\n\n\
    --dt and --elements-per-spacing change the time step and the mesh of every case, to \
    see how the results move with them.";

/// Arguments of `railtwin paper`.
#[derive(Debug, Args)]
#[command(
    long_about = LONG_ABOUT,
    after_help = "Examples:\n  \
        railtwin paper                                   # paper settings, into out/paper\n  \
        railtwin paper --dt 5e-5 --elements-per-spacing 4 --out-dir out/paper-fine"
)]
pub struct PaperArgs {
    /// Output directory (created if missing).
    #[arg(long, value_name = "DIR", default_value = "out/paper")]
    pub out_dir: PathBuf,
    /// Time step of every case, s (the paper's: 1e-4).
    #[arg(long, value_name = "SECONDS", allow_hyphen_values = true)]
    pub dt: Option<f64>,
    /// Beam elements per fastener spacing (the paper's mesh: 1).
    #[arg(long, value_name = "N")]
    pub elements_per_spacing: Option<u32>,
    /// Write a CSV row every N steps (the summary uses every step whatever N).
    #[arg(long, value_name = "N", default_value_t = 10)]
    pub every_n_steps: u32,
    /// Leave the first M metres of travel out of the extremes (table and paper.json): the
    /// start-up transient from the static start; the CSVs and figures hold the whole run.
    #[arg(
        long,
        value_name = "M",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    pub settle_m: f64,
    /// Cases run at once (default: the number of cores).
    #[arg(long, value_name = "N")]
    pub jobs: Option<usize>,
    /// A rail profile CSV (header x_m,z_m; m, downward positive) under every case. The paper
    /// neglects the irregularity: off by default.
    #[arg(long, value_name = "CSV", conflicts_with = "spectrum")]
    pub profile: Option<PathBuf>,
    /// A rail profile generated from a standard spectrum under every case: german-low,
    /// german-high, fra-4, fra-5 or fra-6 (wavelengths 1 to 80 m). Off by default.
    #[arg(long, value_name = "NAME")]
    pub spectrum: Option<railtwin_model::Spectrum>,
    /// Seed of the phases of the profile generated with --spectrum.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
}

/// One case of Section 5.
#[derive(Debug, Clone, Copy)]
pub struct PaperCase {
    /// File stem of its CSV.
    pub name: &'static str,
    /// Invalidation factor of the fastener at x = 65.2 m (None: no failed fastener).
    pub gamma: Option<f64>,
    /// Speed, km/h.
    pub speed_kmh: f64,
}

/// The four cases, in the order of paper.json.
pub const CASES: [PaperCase; 4] = [
    PaperCase {
        name: "gamma0_80kmh",
        gamma: Some(0.0),
        speed_kmh: 80.0,
    },
    PaperCase {
        name: "gamma0.5_80kmh",
        gamma: Some(0.5),
        speed_kmh: 80.0,
    },
    PaperCase {
        name: "gamma1_80kmh",
        gamma: Some(1.0),
        speed_kmh: 80.0,
    },
    PaperCase {
        name: "validation_62kmh",
        gamma: None,
        speed_kmh: 62.0,
    },
];

impl PaperCase {
    /// The scenario of this case: the paper's defaults with its gamma and speed, and the
    /// time step and mesh given.
    pub fn scenario(&self, dt_s: Option<f64>, elements: Option<u32>, every: u32) -> Scenario {
        let mut sc = Scenario::default();
        sc.run.speed_kmh = self.speed_kmh;
        match self.gamma {
            Some(gamma) => {
                sc.track.failed_fasteners = vec![FailedFastener {
                    x_m: FSF_X_M,
                    gamma,
                }]
            }
            None => {
                sc.track.failed_fasteners.clear();
                sc.output.rail_sensors_x_m = vec![FSF_X_M];
            }
        }
        if let Some(dt) = dt_s {
            sc.run.dt_s = dt;
        }
        if let Some(n) = elements {
            sc.track.elements_per_spacing = n;
        }
        sc.output.every_n_steps = every;
        sc
    }

    /// Description for messages.
    pub fn label(&self) -> String {
        match self.gamma {
            Some(g) => format!("gamma = {g} at {} km/h", self.speed_kmh),
            None => format!("validation at {} km/h", self.speed_kmh),
        }
    }
}

/// One entry of paper.json.
#[derive(Debug, Clone, Serialize)]
pub struct CaseJson {
    pub gamma: f64,
    pub speed_kmh: f64,
    #[serde(rename = "contact_force_w1_min_N")]
    pub contact_force_w1_min_n: f64,
    #[serde(rename = "contact_force_w1_max_N")]
    pub contact_force_w1_max_n: f64,
    #[serde(rename = "contact_force_max_N")]
    pub contact_force_max_n: f64,
    pub rail_u_fsf_max_m: f64,
    pub carbody_acc_max_m_s2: f64,
    pub wall_s: f64,
}

/// paper.json.
#[derive(Debug, Clone, Serialize)]
pub struct PaperJson {
    /// Time step of every case, s.
    pub dt_s: f64,
    /// Beam elements per fastener spacing.
    pub elements_per_spacing: u32,
    /// Metres of travel left out of the extremes (`--settle-m`), m.
    pub settle_m: f64,
    pub cases: Vec<CaseJson>,
}

struct CaseResult {
    summary: RunSummary,
    traces: FinishedTraces,
    wall_s: f64,
}

/// The rail profile of `--profile` or `--spectrum`, if any.
fn irregularity(args: &PaperArgs) -> Result<Option<IrregularityParams>, CliError> {
    if let Some(path) = &args.profile {
        let bytes = std::fs::read(path).map_err(|e| CliError::BadFile {
            path: path.clone(),
            message: format!("cannot read the rail profile (--profile): {e}"),
        })?;
        let mut sc = Scenario::default();
        sc.set_profile_csv(&bytes, &path.display().to_string())
            .map_err(|source| CliError::Model {
                context: "--profile".into(),
                source,
            })?;
        return Ok(sc.irregularity);
    }
    Ok(args.spectrum.map(|sp| IrregularityParams {
        spectrum: Some(sp),
        seed: args.seed,
        ..Default::default()
    }))
}

/// Runs `railtwin paper`.
pub fn run(args: PaperArgs) -> Result<(), CliError> {
    let mut scenarios: Vec<Scenario> = CASES
        .iter()
        .map(|c| c.scenario(args.dt, args.elements_per_spacing, args.every_n_steps))
        .collect();
    if let Some(irr) = irregularity(&args)? {
        eprintln!(
            "rail profile under every case ({}): the paper's numbers are for the smooth rail",
            if args.profile.is_some() {
                "--profile"
            } else {
                "--spectrum"
            }
        );
        for sc in &mut scenarios {
            sc.irregularity = Some(irr.clone());
        }
    }
    // Bad options are bad input: check every case before anything is written.
    for (c, sc) in CASES.iter().zip(&scenarios) {
        sc.validate().map_err(|source| CliError::Model {
            context: format!(
                "paper case {} (from --dt / --elements-per-spacing / --every-n-steps)",
                c.label()
            ),
            source,
        })?;
        runner::check(sc, args.settle_m, &format!("paper case {}", c.label()))?;
    }
    crate::outputs::check_dir("--out-dir", &args.out_dir)?;
    let jobs = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()))
        .clamp(1, CASES.len());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .build()
        .map_err(|e| CliError::Other(format!("cannot start {jobs} worker threads: {e}")))?;
    let terminal = std::io::stderr().is_terminal();
    let mp = MultiProgress::with_draw_target(if terminal {
        ProgressDrawTarget::stderr()
    } else {
        ProgressDrawTarget::hidden()
    });
    eprintln!(
        "running {} cases ({} at once), dt = {} s, {} element(s) per fastener spacing",
        CASES.len(),
        jobs,
        scenarios[0].run.dt_s,
        scenarios[0].track.elements_per_spacing
    );
    let results: Vec<Result<CaseResult, CliError>> = pool.install(|| {
        CASES
            .par_iter()
            .zip(scenarios.par_iter())
            .map(|(c, sc)| {
                let pb = mp.add(runner::progress_bar(sc.run.n_steps(), c.name));
                let csv = args.out_dir.join(format!("{}.csv", c.name));
                let context = format!("paper case {}", c.label());
                let out = runner::run(
                    sc,
                    RunOptions {
                        context: &context,
                        settle_m: args.settle_m,
                        csv: Some(&csv),
                        traces: true,
                        arrays: false,
                        progress: pb,
                    },
                )
                .map_err(|e| match e {
                    // Say which case failed; bad input already names its case.
                    CliError::RunFailed(m) => {
                        CliError::Other(format!("paper case {}: the run failed: {m}", c.label()))
                    }
                    other => other,
                })?;
                if !terminal {
                    eprintln!(
                        "  done: {} ({} steps) in {:.2} s -> {}",
                        c.label(),
                        out.summary.steps,
                        out.wall_s,
                        csv.display()
                    );
                }
                Ok(CaseResult {
                    summary: out.summary,
                    traces: out.traces.expect("traces were asked for"),
                    wall_s: out.wall_s,
                })
            })
            .collect()
    });
    let results: Vec<CaseResult> = results.into_iter().collect::<Result<_, _>>()?;

    let table = comparison_table(&results.iter().map(|r| &r.summary).collect::<Vec<_>>());
    println!(
        "\nrailtwin vs Wang, Mao & Hu (2015), Section 5 (dt = {} s, {} element(s) per fastener spacing, {})\n",
        scenarios[0].run.dt_s,
        scenarios[0].track.elements_per_spacing,
        if args.settle_m > 0.0 {
            format!("extremes after the first {} m of travel", args.settle_m)
        } else {
            "extremes over the whole run".to_string()
        }
    );
    print!("{table}");

    let json = PaperJson {
        dt_s: scenarios[0].run.dt_s,
        elements_per_spacing: scenarios[0].track.elements_per_spacing,
        settle_m: args.settle_m,
        cases: CASES
            .iter()
            .zip(&results)
            .map(|(c, r)| CaseJson {
                gamma: c.gamma.unwrap_or(0.0),
                speed_kmh: c.speed_kmh,
                contact_force_w1_min_n: r.summary.contact_force_w1_min_n,
                contact_force_w1_max_n: r.summary.contact_force_w1_max_n,
                contact_force_max_n: r.summary.contact_force_max_n,
                rail_u_fsf_max_m: r
                    .summary
                    .rail_u_max_at_m(FSF_X_M)
                    .expect("every paper case watches the FSF"),
                carbody_acc_max_m_s2: r.summary.carbody_acc_max_m_s2,
                wall_s: r.wall_s,
            })
            .collect(),
    };
    let json_path = args.out_dir.join("paper.json");
    write_json(&json_path, &json)?;
    let mut written = vec![json_path];
    written.extend(draw_figures(&args.out_dir, &results)?);
    println!();
    for p in written {
        println!("wrote {}", p.display());
    }
    for c in CASES {
        println!(
            "wrote {}",
            args.out_dir.join(format!("{}.csv", c.name)).display()
        );
    }
    Ok(())
}

/// The table of this model's numbers beside the paper's. `s` is in the order of [`CASES`].
fn comparison_table(s: &[&RunSummary]) -> String {
    use reference as r;
    let fsf = |i: usize| s[i].rail_u_max_at_m(FSF_X_M).unwrap_or(f64::NAN);
    let acc = |i: usize| s[i].carbody_acc_max_m_s2;
    let mut rows: Vec<(String, Option<f64>, f64, &str)> = vec![
        (
            "wheelset-1 contact force min, gamma 0".into(),
            Some(r::CONTACT_FORCE_W1_GAMMA0_N.0 * 1e-3),
            s[0].contact_force_w1_min_n * 1e-3,
            "kN",
        ),
        (
            "wheelset-1 contact force max, gamma 0".into(),
            Some(r::CONTACT_FORCE_W1_GAMMA0_N.1 * 1e-3),
            s[0].contact_force_w1_max_n * 1e-3,
            "kN",
        ),
        (
            "wheelset-1 contact force max, gamma 0.5".into(),
            Some(r::CONTACT_FORCE_MAX_GAMMA05_N * 1e-3),
            s[1].contact_force_w1_max_n * 1e-3,
            "kN",
        ),
        (
            "wheelset-1 contact force max, gamma 1".into(),
            Some(r::CONTACT_FORCE_MAX_GAMMA1_N * 1e-3),
            s[2].contact_force_w1_max_n * 1e-3,
            "kN",
        ),
    ];
    for (i, g) in ["0", "0.5", "1"].iter().enumerate() {
        rows.push((
            format!("all-wheelset contact force max, gamma {g}"),
            None,
            s[i].contact_force_max_n * 1e-3,
            "kN",
        ));
    }
    for (i, g) in ["0", "0.5", "1"].iter().enumerate() {
        rows.push((
            format!("max rail displacement at FSF, gamma {g}"),
            Some(r::RAIL_U_FSF_MAX_M[i] * 1e3),
            fsf(i) * 1e3,
            "mm",
        ));
    }
    for (i, g) in ["0", "0.5", "1"].iter().enumerate() {
        rows.push((
            format!("max |car body acceleration|, gamma {g}"),
            None,
            acc(i),
            "m/s^2",
        ));
    }
    rows.push((
        "car body acc. ratio gamma 0.5 / gamma 0".into(),
        Some(r::ACC_RATIO[0]),
        acc(1) / acc(0),
        "x",
    ));
    rows.push((
        "car body acc. ratio gamma 1 / gamma 0".into(),
        Some(r::ACC_RATIO[1]),
        acc(2) / acc(0),
        "x",
    ));
    rows.push((
        "62 km/h: max rail displacement at x = 65.2 m".into(),
        None,
        fsf(3) * 1e3,
        "mm",
    ));
    rows.push((
        "62 km/h: wheelset-1 contact force min".into(),
        None,
        s[3].contact_force_w1_min_n * 1e-3,
        "kN",
    ));
    rows.push((
        "62 km/h: wheelset-1 contact force max".into(),
        None,
        s[3].contact_force_w1_max_n * 1e-3,
        "kN",
    ));
    rows.push((
        "62 km/h: max |car body acceleration|".into(),
        None,
        acc(3),
        "m/s^2",
    ));

    let mut out = String::new();
    let w = rows.iter().map(|r| r.0.len()).max().unwrap_or(10);
    out.push_str(&format!(
        "{:<w$}  {:>10}  {:>12}  {:>9}  {}\n",
        "quantity", "paper", "railtwin", "rel.diff", "unit"
    ));
    out.push_str(&format!(
        "{}\n",
        "-".repeat(w + 2 + 10 + 2 + 12 + 2 + 9 + 2 + 5)
    ));
    for (name, paper, model, unit) in rows {
        let fmt = |v: f64| {
            if v != 0.0 && v.abs() < 0.1 {
                format!("{v:.4e}")
            } else {
                format!("{v:.4}")
            }
        };
        let (p, d) = match paper {
            Some(p) => (fmt(p), format!("{:+.2} %", 100.0 * (model - p) / p)),
            None => ("-".into(), "".into()),
        };
        out.push_str(&format!(
            "{name:<w$}  {p:>10}  {:>12}  {d:>9}  {unit}\n",
            fmt(model)
        ));
    }
    out
}

fn write_json(path: &Path, value: &PaperJson) -> Result<(), CliError> {
    let mut tmp = atomic_file::temp_beside(path, ".json.part")?;
    serde_json::to_writer_pretty(&mut tmp, value)
        .map_err(|e| CliError::io(path, std::io::Error::other(e)))?;
    tmp.write_all(b"\n").map_err(|e| CliError::io(path, e))?;
    atomic_file::persist(tmp, path)?;
    Ok(())
}

/// Figs. 5-8 of the paper. `r` is in the order of [`CASES`].
fn draw_figures(dir: &Path, r: &[CaseResult]) -> Result<Vec<PathBuf>, CliError> {
    let failure = &r[..3];
    let label = |i: usize| format!("gamma = {}", CASES[i].gamma.unwrap_or(0.0));
    let charts = [
        (
            "fig5_rail_displacement_62kmh.png",
            Chart {
                title: "Fig. 5: rail displacement at x = 65.2 m, 62 km/h, no failed fastener"
                    .into(),
                x_label: "time (s)",
                y_label: "rail displacement, downward + (mm)",
                curves: vec![Curve {
                    label: String::new(),
                    points: &r[3].traces.rail_u_sensor_mm_vs_t[0],
                }],
            },
        ),
        (
            "fig6_contact_force_w1.png",
            Chart {
                title: "Fig. 6: contact force of wheelset 1, 80 km/h, FSF at x = 65.2 m".into(),
                x_label: "position of wheelset 1 x (m)",
                y_label: "contact force (kN)",
                curves: failure
                    .iter()
                    .enumerate()
                    .map(|(i, c)| Curve {
                        label: label(i),
                        points: &c.traces.contact_force_kn_vs_x[0],
                    })
                    .collect(),
            },
        ),
        (
            "fig7_carbody_acceleration.png",
            Chart {
                title: "Fig. 7: car body vertical acceleration, 80 km/h".into(),
                x_label: "time (s)",
                y_label: "acceleration (m/s^2)",
                curves: failure
                    .iter()
                    .enumerate()
                    .map(|(i, c)| Curve {
                        label: label(i),
                        points: &c.traces.carbody_acc_vs_t,
                    })
                    .collect(),
            },
        ),
        (
            "fig8_rail_displacement_fsf.png",
            Chart {
                title: "Fig. 8: rail displacement at the FSF (x = 65.2 m), 80 km/h".into(),
                x_label: "time (s)",
                y_label: "rail displacement, downward + (mm)",
                curves: failure
                    .iter()
                    .enumerate()
                    .map(|(i, c)| Curve {
                        label: label(i),
                        points: &c.traces.rail_u_failed_mm_vs_t[0],
                    })
                    .collect(),
            },
        ),
    ];
    charts
        .iter()
        .map(|(name, chart)| {
            // Fig. 6 overplots 160 sleeper cycles: its cases come apart only near the failed
            // fastener, which a second panel shows (62 .. 70 m).
            let zoom = name.starts_with("fig6").then_some((62.0, 70.0));
            plots::draw_with_zoom(&dir.join(name), chart, zoom)
        })
        .collect()
}
