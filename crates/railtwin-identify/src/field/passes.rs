//! Preparing the passes: each record's masks (missing values), its noise from the data
//! alone, a nominal run for the start values, the sensors flagged (dead, reversed) and left
//! out, the start values ([`super::start`]), and the samples that lie inside the model run
//! (the overlap). Then the rows of the residual vector ([`Rows`]).

use nalgebra::DVector;

use crate::error::IdentifyError;
use crate::experiment::{Experiment, ExperimentSet, Place, Sensor};
use crate::forward::{contributions, sample_run, Columns, ScenarioRunner};
use crate::settings::FieldSettings;
use railtwin_model::Scenario;

use super::signal::{best_lag, median, noise_from_data, resample};
use super::start::start_values;

/// Step of the grid of the nominal run and of the lags, s.
const GRID_S: f64 = 1e-3;

/// One pass, prepared.
pub(super) struct PassData {
    pub(super) scenario: Scenario,
    pub(super) sensors: Vec<Sensor>,
    /// Recorder times of the fitted samples, s.
    pub(super) times_s: Vec<f64>,
    /// Indices of the fitted samples in the file's rows.
    pub(super) keep: Vec<usize>,
    /// Measured value per sensor per fitted sample (0 where masked), in the sensor's unit.
    pub(super) meas: Vec<Vec<f64>>,
    /// Whether each value is present.
    pub(super) present: Vec<Vec<bool>>,
    /// Sensor used (not flagged).
    pub(super) active: Vec<bool>,
    /// Noise standard deviation from the data, per sensor, in the sensor's unit.
    pub(super) noise_data: Vec<f64>,
    /// Masked values per sensor (NaN, empty).
    pub(super) masked: Vec<usize>,
    /// Row offset in the residual vector.
    pub(super) offset: usize,
}

/// The passes of a set, prepared, with their start values and what was flagged.
pub(super) struct Prepared {
    pub(super) passes: Vec<PassData>,
    /// Start value of each pass's speed factor.
    pub(super) speed0: Vec<f64>,
    /// Start value of each pass's clock offset, s.
    pub(super) clock0: Vec<f64>,
    /// Nominal runs made for the start values.
    pub(super) init_runs: u64,
    /// Sensors left out, with the reason.
    pub(super) flagged: Vec<String>,
    /// What is fitted partially (masked samples, overlap, a clock not estimated).
    pub(super) warnings: Vec<String>,
    /// Rows of the residual vector (every pass's sensors x fitted samples).
    pub(super) n_rows: usize,
}

/// Prepares every pass of `set` ([`prepare_pass`]) and places their rows one after the
/// other; an error if every sensor was left out.
pub(super) fn prepare_passes(
    set: &ExperimentSet,
    settings: &FieldSettings,
    runner: Option<&dyn ScenarioRunner>,
    say: &dyn Fn(&str),
) -> Result<Prepared, IdentifyError> {
    let mut out = Prepared {
        passes: Vec::new(),
        speed0: Vec::new(),
        clock0: Vec::new(),
        init_runs: 0,
        flagged: Vec::new(),
        warnings: Vec::new(),
        n_rows: 0,
    };
    for (p, e) in set.experiments.iter().enumerate() {
        let (pd, vf, tau) = prepare_pass(
            p,
            e,
            settings,
            runner,
            say,
            &mut out.flagged,
            &mut out.warnings,
        )?;
        out.init_runs += 1;
        out.passes.push(pd);
        out.clock0.push(tau);
        out.speed0.push(vf);
    }
    for pd in &mut out.passes {
        pd.offset = out.n_rows;
        out.n_rows += pd.sensors.len() * pd.times_s.len();
    }
    if out.passes.iter().all(|p| p.active.iter().all(|a| !a)) {
        return Err(IdentifyError::Solver(format!(
            "every sensor was left out: {}",
            out.flagged.join("; ")
        )));
    }
    Ok(out)
}

/// Pass `p` (record `e`) prepared, with its start speed factor and clock offset (s): the
/// masks and the noise from the data, the nominal run on a 1 ms grid ([`nominal_run`]), the
/// sensors screened against it ([`screen_sensors`]), the start values ([`start_values`]),
/// the samples inside the run ([`fitted_samples`]).
fn prepare_pass(
    p: usize,
    e: &Experiment,
    settings: &FieldSettings,
    runner: Option<&dyn ScenarioRunner>,
    say: &dyn Fn(&str),
    flagged: &mut Vec<String>,
    warnings: &mut Vec<String>,
) -> Result<(PassData, f64, f64), IdentifyError> {
    let mut sc = e.scenario.clone();
    // the runs solve a moving window of rail only if the sensitivities do too
    sc.run.moving_window &= settings.sensitivity_row_margin_m.is_some();
    sc.track.failed_fasteners.clear();
    let present: Vec<Vec<bool>> = e
        .values
        .iter()
        .map(|v| v.iter().map(|x| x.is_finite()).collect())
        .collect();
    let noise_data: Vec<f64> = e
        .values
        .iter()
        .zip(&present)
        .map(|(v, pr)| noise_from_data(v, pr))
        .collect();
    let (grid, y0) = nominal_run(p, e, &sc, runner)?;
    let scr = screen_sensors(p, e, &present, &grid, &y0);
    flagged.extend(scr.flagged.iter().cloned());
    let (vf, tau) = start_values(p, e, &sc, &scr, &present, settings, GRID_S, say, warnings);
    let dur = sc.run.n_steps() as f64 * sc.run.dt_s;
    let fit = fitted_samples(p, e, &present, tau, dur / vf, warnings)?;
    let pd = PassData {
        scenario: sc,
        sensors: e.sensors.clone(),
        times_s: fit.keep.iter().map(|&i| e.times_s[i]).collect(),
        keep: fit.keep,
        meas: fit.meas,
        present: fit.present,
        active: scr.active,
        noise_data,
        masked: fit.masked,
        offset: 0,
    };
    Ok((pd, vf, tau))
}

/// The nominal run of pass `p` (scenario `sc`, no failure, the stated speed) on a grid of
/// step [`GRID_S`] over the whole run: `(grid s, values per sensor one after the other)`.
fn nominal_run(
    p: usize,
    e: &Experiment,
    sc: &Scenario,
    runner: Option<&dyn ScenarioRunner>,
) -> Result<(Vec<f64>, Vec<f64>), IdentifyError> {
    let dur = sc.run.n_steps() as f64 * sc.run.dt_s;
    let h = GRID_S;
    let grid: Vec<f64> = (0..=((dur / h).floor() as usize))
        .map(|k| k as f64 * h)
        .collect();
    let y0 = match runner {
        Some(r) => r.run_scenario(p, sc, &grid)?,
        None => {
            sample_run(
                sc,
                &e.sensors,
                grid.len(),
                &contributions(&grid, sc.run.dt_s),
                Columns::Support(&[]),
            )
            .map_err(|source| IdentifyError::Forward {
                experiment: p,
                source,
            })?
            .0
        }
    };
    Ok((grid, y0))
}

/// What the screening of a pass's sensors against the nominal run found.
pub(super) struct Screening {
    /// Sensor used (not flagged).
    pub(super) active: Vec<bool>,
    /// The sensors left out, with the reason.
    pub(super) flagged: Vec<String>,
    /// Wayside: `(x_m, lag_s, |correlation|)` of the data to the nominal run.
    pub(super) lags: Vec<(f64, f64, f64)>,
    /// On board: the de-meaned data and nominal run on the grid, per sensor.
    pub(super) on_board_series: Vec<(Vec<f64>, Vec<f64>)>,
}

/// Screens the sensors of pass `p` against its nominal run `y0` (on `grid`, s): a sensor
/// with fewer than 10 values or a signal (99.5 % of its deviations from the median) below a
/// tenth of the model's range is dead, one whose best correlation with the model within
/// 0.45 s is below -0.5 is reversed; both are flagged and left out. The others give their
/// lag to the model (wayside) or their de-meaned series (on board).
pub(super) fn screen_sensors(
    p: usize,
    e: &Experiment,
    present: &[Vec<bool>],
    grid: &[f64],
    y0: &[f64],
) -> Screening {
    let ng = grid.len();
    let mut out = Screening {
        active: vec![true; e.sensors.len()],
        flagged: Vec::new(),
        lags: Vec::new(),
        on_board_series: Vec::new(),
    };
    for (s, sensor) in e.sensors.iter().enumerate() {
        let model: Vec<f64> = y0[s * ng..(s + 1) * ng].to_vec();
        let mut mm = model.clone();
        let model_med = median(&mut mm);
        let model_range = model
            .iter()
            .fold(0.0f64, |a, v| a.max((v - model_med).abs()));
        let mut vals: Vec<f64> = e.values[s]
            .iter()
            .zip(&present[s])
            .filter(|(_, p)| **p)
            .map(|(v, _)| *v)
            .collect();
        let n_present = vals.len();
        let med = median(&mut vals);
        let mut dev: Vec<f64> = vals.iter().map(|v| (v - med).abs()).collect();
        dev.sort_by(|a, b| a.total_cmp(b));
        let data_range = dev
            .get(((dev.len() as f64) * 0.995) as usize)
            .copied()
            .unwrap_or(0.0);
        if n_present < 10 || data_range < 0.1 * model_range.max(f64::MIN_POSITIVE) {
            out.active[s] = false;
            out.flagged.push(format!(
                "{} (pass {pass_no}): dead: its signal ({data_range:.3e} {u}) is below a tenth of the model's ({model_range:.3e} {u}); left out",
                sensor.column,
                u = sensor.quantity.unit(), pass_no = p + 1
            ));
            continue;
        }
        // measured on the grid at recorder times, de-meaned
        let a: Vec<f64> = grid
            .iter()
            .map(|&t| {
                let v = resample(&e.times_s, &e.values[s], &present[s], t);
                if v == 0.0 {
                    0.0
                } else {
                    v - med
                }
            })
            .collect();
        let b: Vec<f64> = model.iter().map(|v| v - model_med).collect();
        let (lag, c) = best_lag(&a, &b, GRID_S, 0.45);
        if c < -0.5 {
            out.active[s] = false;
            out.flagged.push(format!(
                "{} (pass {pass_no}): reversed: its correlation with the model is {c:.2} (a sign error in the wiring or the calibration?); left out",
                sensor.column, pass_no = p + 1
            ));
            continue;
        }
        match sensor.place {
            Place::Rail { x_m } => out.lags.push((x_m, lag, c.abs())),
            Place::Wheelset(_) => out.on_board_series.push((a, b)),
        }
    }
    out
}

/// The fitted samples of a pass, per sensor.
struct Fitted {
    /// Indices of the samples inside the run in the file's rows.
    keep: Vec<usize>,
    /// Measured values at them (0 where missing), in the sensor's unit.
    meas: Vec<Vec<f64>>,
    present: Vec<Vec<bool>>,
    /// Missing values in the whole record.
    masked: Vec<usize>,
}

/// The samples of pass `p` that lie inside the model run (recorder time + clock offset
/// `tau` s within 0 .. `dur_s` less a margin of 10 ms + 0.5 %; `dur_s` the run's length at
/// the start speed), and the missing values of each sensor, each with a warning; an error
/// if no sample lies inside.
// the sensors' values, masks and names are parallel vectors
#[allow(clippy::needless_range_loop)]
fn fitted_samples(
    p: usize,
    e: &Experiment,
    present: &[Vec<bool>],
    tau: f64,
    dur_s: f64,
    warnings: &mut Vec<String>,
) -> Result<Fitted, IdentifyError> {
    let dur_v = dur_s;
    let margin = 0.01 + 0.005 * dur_v;
    let keep: Vec<usize> = e
        .times_s
        .iter()
        .enumerate()
        .filter(|(_, &t)| t + tau >= 0.0 && t + tau <= dur_v - margin)
        .map(|(i, _)| i)
        .collect();
    if keep.len() < e.times_s.len() {
        warnings.push(format!(
            "pass {pass_no}: {} of {} samples lie outside the model run (recorder time + clock offset outside 0 .. {:.3} s): fitted the overlap, {} samples",
            e.times_s.len() - keep.len(),
            e.times_s.len(),
            dur_v - margin,
            keep.len(), pass_no = p + 1
        ));
    }
    let mut masked = Vec::new();
    let mut meas = Vec::new();
    let mut pres = Vec::new();
    for s in 0..e.sensors.len() {
        let m: Vec<f64> = keep
            .iter()
            .map(|&i| if present[s][i] { e.values[s][i] } else { 0.0 })
            .collect();
        let pr: Vec<bool> = keep.iter().map(|&i| present[s][i]).collect();
        let nm = present[s].iter().filter(|p| !**p).count();
        if nm > 0 {
            warnings.push(format!(
                "pass {pass_no}, {}: {nm} of {} values missing (NaN or empty): masked",
                e.sensors[s].column,
                present[s].len(),
                pass_no = p + 1
            ));
        }
        masked.push(nm);
        meas.push(m);
        pres.push(pr);
    }
    if keep.is_empty() {
        return Err(IdentifyError::bad(
            &e.file,
            "time column",
            "no sample lies inside the model run: check the clock (times from the static start, s) and run.distance_m",
        ));
    }
    Ok(Fitted {
        keep,
        meas,
        present: pres,
        masked,
    })
}

/// The rows of the residual vector: pass by pass, sensor by sensor, sample by sample.
pub(super) struct Rows {
    /// Measured value of each row (0 where missing), in its sensor's unit.
    pub(super) measured: DVector<f64>,
    /// Whether each row is fitted (present, its sensor used).
    pub(super) present: Vec<bool>,
    /// (pass, sensor) of every row.
    pub(super) sensor_of_row: Vec<(usize, usize)>,
}

impl Rows {
    /// The rows of `passes` (`n_rows` of them, as [`prepare_passes`] placed them).
    pub(super) fn new(passes: &[PassData], n_rows: usize) -> Self {
        let mut measured = DVector::zeros(n_rows);
        let mut present = vec![false; n_rows];
        let mut sensor_of_row = vec![(0usize, 0usize); n_rows];
        for (p, pd) in passes.iter().enumerate() {
            let nu = pd.times_s.len();
            for s in 0..pd.sensors.len() {
                for j in 0..nu {
                    let row = pd.offset + s * nu + j;
                    measured[row] = pd.meas[s][j];
                    present[row] = pd.present[s][j] && pd.active[s];
                    sensor_of_row[row] = (p, s);
                }
            }
        }
        Self {
            measured,
            present,
            sensor_of_row,
        }
    }

    /// The fitted rows of sensor `s` of pass `pd`.
    pub(super) fn of_sensor(&self, pd: &PassData, s: usize) -> Vec<usize> {
        let nu = pd.times_s.len();
        (0..nu)
            .map(|j| pd.offset + s * nu + j)
            .filter(|&r| self.present[r])
            .collect()
    }
}

/// Hand-made passes and records for the stages' tests.
#[cfg(test)]
pub(super) mod testing {
    use super::*;
    use crate::experiment::Quantity;

    /// A wayside rail displacement sensor at `x_m`.
    pub(in crate::field) fn rail_sensor(x_m: f64) -> Sensor {
        Sensor {
            column: format!("u_{x_m}"),
            quantity: Quantity::RailDisplacement,
            place: Place::Rail { x_m },
            noise_sigma: None,
            offset_sd: None,
        }
    }

    /// A record of the default scenario with these sensors and values at `times_s`.
    pub(in crate::field) fn record(
        sensors: Vec<Sensor>,
        times_s: Vec<f64>,
        values: Vec<Vec<f64>>,
    ) -> Experiment {
        Experiment {
            scenario: Scenario::default(),
            sensors,
            times_s,
            values,
            file: "test.csv".into(),
            lines: Vec::new(),
            time_column: "time_s".into(),
        }
    }

    /// A set of these records with these candidates (method field, default settings).
    pub(in crate::field) fn set(
        experiments: Vec<Experiment>,
        candidates: Vec<crate::experiment::Candidate>,
    ) -> ExperimentSet {
        ExperimentSet {
            path: "experiment.toml".into(),
            experiments,
            search: crate::experiment::Search {
                x_min_m: 40.0,
                x_max_m: 41.0,
                threshold: 0.2,
                method: crate::experiment::Method::Field,
                field: FieldSettings::default(),
            },
            candidates,
        }
    }

    /// A prepared pass: `meas` per sensor (every value present), `active` sensors, noise
    /// 0.01 from the data, its rows from `offset`.
    pub(in crate::field) fn pass(
        meas: Vec<Vec<f64>>,
        active: Vec<bool>,
        offset: usize,
    ) -> PassData {
        let n = meas[0].len();
        let sensors: Vec<Sensor> = (0..meas.len())
            .map(|s| rail_sensor(40.0 + s as f64))
            .collect();
        PassData {
            scenario: Scenario::default(),
            times_s: (0..n).map(|k| k as f64 * 1e-3).collect(),
            keep: (0..n).collect(),
            present: vec![vec![true; n]; meas.len()],
            noise_data: vec![0.01; meas.len()],
            masked: vec![0; meas.len()],
            sensors,
            meas,
            active,
            offset,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::testing::*;
    use super::*;

    /// Against a nominal pulse: a sensor that reads it 5 ms late gives the lag 5 ms; a
    /// constant one is flagged dead, a sign-reversed one reversed; both are left out.
    #[test]
    fn screening_flags_dead_and_reversed_sensors() {
        let grid: Vec<f64> = (0..=1000).map(|k| k as f64 * GRID_S).collect();
        let pulse = |t: f64| (-((t - 0.5) / 0.05).powi(2)).exp();
        let model: Vec<f64> = grid.iter().map(|&t| pulse(t)).collect();
        let y0: Vec<f64> = [&model[..], &model[..], &model[..]].concat();
        let values = vec![
            grid.iter().map(|&t| pulse(t - 0.005)).collect(),
            vec![1.0; grid.len()],
            grid.iter().map(|&t| -pulse(t)).collect(),
        ];
        let sensors = vec![rail_sensor(40.0), rail_sensor(45.0), rail_sensor(50.0)];
        let e = record(sensors, grid.clone(), values);
        let present = vec![vec![true; grid.len()]; 3];
        let scr = screen_sensors(0, &e, &present, &grid, &y0);
        assert_eq!(scr.active, [true, false, false]);
        assert_eq!(scr.flagged.len(), 2);
        assert!(
            scr.flagged[0].starts_with("u_45 (pass 1): dead"),
            "{:?}",
            scr.flagged
        );
        assert!(
            scr.flagged[1].starts_with("u_50 (pass 1): reversed"),
            "{:?}",
            scr.flagged
        );
        assert_eq!(scr.lags.len(), 1);
        let (x, lag, c) = scr.lags[0];
        assert_eq!(x, 40.0);
        assert!(
            (lag - 0.005).abs() < 2e-4 && c > 0.99,
            "lag {lag} s, correlation {c}"
        );
        assert!(scr.on_board_series.is_empty());
    }

    /// The samples whose time plus the clock offset lies inside the run (less its margin)
    /// are kept, a missing value is masked, each with a warning; none inside is an error.
    #[test]
    fn the_overlap_with_the_run_is_fitted() {
        let times: Vec<f64> = (0..=10).map(|k| k as f64 * 0.1).collect();
        let mut v: Vec<f64> = times.iter().map(|t| 2.0 * t).collect();
        v[5] = f64::NAN;
        let e = record(vec![rail_sensor(40.0)], times.clone(), vec![v.clone()]);
        let present = vec![v.iter().map(|x| x.is_finite()).collect::<Vec<bool>>()];
        let mut warnings = Vec::new();
        // inside: 0 <= t - 0.25 <= 1 - (0.01 + 0.005)
        let fit = fitted_samples(0, &e, &present, -0.25, 1.0, &mut warnings).unwrap();
        assert_eq!(fit.keep, (3..=10).collect::<Vec<usize>>());
        assert_eq!(fit.masked, [1]);
        assert!(!fit.present[0][2]);
        assert_eq!(fit.meas[0][2], 0.0);
        assert_eq!(fit.meas[0][0], v[3]);
        assert_eq!(warnings.len(), 2, "{warnings:?}");
        assert!(warnings[0].contains("3 of 11 samples lie outside the model run"));
        assert!(fitted_samples(0, &e, &present, 5.0, 1.0, &mut warnings).is_err());
    }

    /// Rows run pass by pass, sensor by sensor, sample by sample; a flagged sensor's rows
    /// are not fitted.
    #[test]
    fn rows_are_placed_pass_by_pass() {
        let passes = [
            pass(vec![vec![1.0, 2.0], vec![3.0, 4.0]], vec![true, false], 0),
            pass(vec![vec![5.0, 6.0, 7.0]], vec![true], 4),
        ];
        let rows = Rows::new(&passes, 7);
        assert_eq!(
            rows.measured.as_slice(),
            [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
        );
        assert_eq!(rows.present, [true, true, false, false, true, true, true]);
        assert_eq!(rows.sensor_of_row[3], (0, 1));
        assert_eq!(rows.sensor_of_row[6], (1, 0));
        assert_eq!(rows.of_sensor(&passes[1], 0), [4, 5, 6]);
        assert!(rows.of_sensor(&passes[0], 1).is_empty());
    }
}
