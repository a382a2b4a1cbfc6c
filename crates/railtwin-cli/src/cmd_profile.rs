//! `railtwin profile`: write the rail profile a scenario describes (or one generated from a
//! spectrum) as the CSV that `irregularity.file`, `paper --profile` and the FMU's
//! `rail_profile_file` read back.

use std::io::Write;
use std::path::PathBuf;

use clap::Args;
use railtwin_model::{IrregularityParams, Spectrum};

use crate::{atomic_file, scenario_file, CliError};

/// Arguments of `railtwin profile`.
#[derive(Debug, Args)]
#[command(
    long_about = "Write a vertical rail profile as CSV (header x_m,z_m; m, downward positive), \
        sampled as the model sees it: a generated profile on its grid (the shortest \
        wavelength / 64) over the scenario's rail, a given one at its points. Read back \
        (irregularity.file, paper --profile, the FMU's rail_profile_file) it gives the same \
        run bit for bit: floats are written at full round-trip precision.",
    after_help = "Examples:\n  \
        railtwin profile --spectrum german-low --seed 3 --out profile.csv\n  \
        railtwin profile --scenario my.toml --out profile.csv   # the scenario's [irregularity]"
)]
pub struct ProfileArgs {
    /// Scenario file (TOML): its rail, and its [irregularity] unless --spectrum is given.
    #[arg(long, value_name = "FILE")]
    pub scenario: Option<PathBuf>,
    /// Generate from a standard spectrum: german-low, german-high, fra-4, fra-5, fra-6.
    #[arg(long, value_name = "NAME")]
    pub spectrum: Option<Spectrum>,
    /// Seed of the random phases (with --spectrum).
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Shortest wavelength, m (with --spectrum).
    #[arg(long, value_name = "M", default_value_t = 1.0)]
    pub wavelength_min_m: f64,
    /// Longest wavelength, m (with --spectrum).
    #[arg(long, value_name = "M", default_value_t = 80.0)]
    pub wavelength_max_m: f64,
    /// CSV to write.
    #[arg(long, value_name = "FILE", default_value = "profile.csv")]
    pub out: PathBuf,
}

/// Runs `railtwin profile`.
pub fn run(args: ProfileArgs) -> Result<(), CliError> {
    let mut sc = scenario_file::load(args.scenario.as_deref())?;
    if let Some(sp) = args.spectrum {
        sc.irregularity = Some(IrregularityParams {
            spectrum: Some(sp),
            seed: args.seed,
            wavelength_min_m: args.wavelength_min_m,
            wavelength_max_m: args.wavelength_max_m,
            ..Default::default()
        });
    }
    let context = if args.spectrum.is_some() {
        "--spectrum/--wavelength-min-m/--wavelength-max-m".to_string()
    } else {
        args.scenario
            .as_ref()
            .map_or("the default scenario".into(), |p| p.display().to_string())
    };
    sc.validate().map_err(|source| CliError::Model {
        context: context.clone(),
        source,
    })?;
    let Some(irr) = &sc.irregularity else {
        // Bad input (exit 2): nothing to write.
        return Err(CliError::BadFile {
            path: args
                .scenario
                .clone()
                .unwrap_or_else(|| PathBuf::from("command line")),
            message: "no rail profile: give --spectrum NAME or a scenario with [irregularity]"
                .into(),
        });
    };
    crate::outputs::check_file("--out", &args.out)?;
    let p = irr.profile(sc.track.x_start_m, sc.track.x_end_m);
    let tmp = atomic_file::temp_beside(&args.out, ".csv")?;
    let mut w = std::io::BufWriter::new(tmp.as_file());
    let io = |e| CliError::io(&args.out, e);
    writeln!(w, "x_m,z_m").map_err(io)?;
    let (mut bx, mut bz) = (ryu::Buffer::new(), ryu::Buffer::new());
    for (x, z) in p.x_m.iter().zip(&p.z_m) {
        writeln!(w, "{},{}", bx.format(*x), bz.format(*z)).map_err(io)?;
    }
    w.flush().map_err(io)?;
    drop(w);
    atomic_file::persist(tmp, &args.out)?;
    println!("wrote {} ({} points)", args.out.display(), p.x_m.len());
    Ok(())
}
