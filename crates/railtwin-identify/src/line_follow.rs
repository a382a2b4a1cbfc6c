//! A line's record that grows while the train runs, mapped segment by segment as its data
//! arrive (`railtwin identify-line --follow`).
//!
//! The recorder appends rows to the measurements CSV. The record is re-read from where it
//! was (up to its last complete line: a row being written is not read) every
//! [`FollowSettings::poll_s`]. The pilots are the first segments
//! ([`PilotPlacement::First`]): they are fitted once the record covers them (and the
//! [`line::SPEED_RECORD_S`] of record around their middle that the pass's speed is first
//! taken from), the pass's nuisances are combined from them, and every segment (the pilots'
//! again, with the combined nuisances, as in batch) is fitted once the record has a sample
//! after its last one ([`line::segment_data_end_s`]:
//! its span, the vehicle's length and the guards beyond). A segment's data are then those
//! of the finished record, so that the map of the finished record is, bit for bit, the batch
//! map with the same pilot placement (`railtwin identify-line --pilots first`).
//!
//! Each finished segment is written at once: `segments/segment_NNNN.json` (a pilot's fit:
//! `pilot_NNNN.json`; its outcome, the
//! wall time its data arrived and its result was written, s since the start) and the map so
//! far, fasteners.csv (rewritten whole through a temporary file). The record has ended when
//! the marker `<measurements file>.end` exists or it has not grown for
//! [`FollowSettings::timeout_s`]; what is left is fitted on the record as it is, and the
//! line's fasteners.csv, segments.csv and summary.json are written as in batch.
//!
//! A followed run that stopped (the process killed, the machine restarted) resumes when it is
//! started again on the same record and directory: each segment file carries the
//! fingerprints of its own inputs (the record up to the end of its data) and of the pass's
//! nuisances it was fitted with ([`line_store::FollowedStore`]); once the record covers a
//! segment again and both match, the stored outcome is taken instead of a fit, and the map is
//! the one an uninterrupted run makes.

use std::collections::BTreeMap;
use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use serde::Serialize;

use crate::error::IdentifyError;
use crate::experiment::ExperimentSet;
use crate::identify::Options;
use crate::line::{
    self, LineObserver, LineResult, LineSettings, PilotPlacement, SegmentOutcome, SharedNuisances,
};
use crate::line_store::{self, FollowedStore, SegmentFile};

/// How a growing record is followed.
#[derive(Debug, Clone, PartialEq)]
pub struct FollowSettings {
    /// The record has ended once it has not grown for this long, s.
    pub timeout_s: f64,
    /// Interval between two reads of the record, s.
    pub poll_s: f64,
}

impl Default for FollowSettings {
    fn default() -> Self {
        Self {
            timeout_s: 30.0,
            poll_s: 0.25,
        }
    }
}

/// The marker whose existence says that the record `csv` has ended: `<csv>.end`.
pub fn end_marker(csv: &Path) -> PathBuf {
    let mut s = csv.as_os_str().to_owned();
    s.push(".end");
    PathBuf::from(s)
}

/// Reads the rows appended to a measurements CSV since the last read, as
/// `ExperimentSet::load` reads them (trimmed cells, an empty or `nan` value missing).
struct RecordReader {
    path: PathBuf,
    /// Bytes read (up to the end of the last complete line).
    offset: u64,
    /// Lines read, the header's among them.
    lines: u64,
    /// Columns: the time's, then each sensor's.
    cols: Vec<usize>,
    len: u64,
}

impl RecordReader {
    fn new(path: &Path) -> Self {
        Self {
            path: path.to_path_buf(),
            offset: 0,
            lines: 0,
            cols: Vec::new(),
            len: 0,
        }
    }

    /// Appends the new complete rows to `set`'s experiment; returns whether the file grew.
    fn read(&mut self, set: &mut ExperimentSet) -> Result<bool, IdentifyError> {
        let io = |source| IdentifyError::Io {
            path: self.path.clone(),
            source,
        };
        let mut f = std::fs::File::open(&self.path).map_err(io)?;
        let len = f.metadata().map_err(io)?.len();
        let grew = len != self.len;
        self.len = len;
        if !grew {
            return Ok(false);
        }
        f.seek(SeekFrom::Start(self.offset)).map_err(io)?;
        let mut buf = Vec::new();
        f.read_to_end(&mut buf).map_err(io)?;
        let Some(nl) = buf.iter().rposition(|&b| b == b'\n') else {
            return Ok(true);
        };
        let chunk = &buf[..=nl];
        let e = &mut set.experiments[0];
        let mut rd = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .has_headers(false)
            .from_reader(chunk);
        let bad =
            |line: u64, what: String| IdentifyError::bad(&self.path, format!("line {line}"), what);
        for rec in rd.records() {
            let rec = rec.map_err(|err| bad(self.lines + 1, err.to_string()))?;
            let line = self.lines + rec.position().map_or(1, |p| p.line());
            if self.cols.is_empty() {
                let find = |name: &str| {
                    rec.iter()
                        .position(|h| h == name)
                        .ok_or_else(|| bad(line, format!("missing column '{name}'")))
                };
                self.cols.push(find(&e.time_column)?);
                for s in &e.sensors {
                    self.cols.push(find(&s.column)?);
                }
                continue;
            }
            let cell = |c: usize, missing_ok: bool| -> Result<f64, IdentifyError> {
                let txt = rec.get(self.cols[c]).unwrap_or("");
                if missing_ok && (txt.is_empty() || txt.eq_ignore_ascii_case("nan")) {
                    return Ok(f64::NAN);
                }
                match txt.parse::<f64>() {
                    Ok(v) if v.is_finite() => Ok(v),
                    _ => Err(bad(line, format!("'{txt}' is not a number"))),
                }
            };
            let t = cell(0, false)?;
            if e.times_s.last().is_some_and(|&tp| t <= tp) {
                return Err(bad(
                    line,
                    format!("time {t} s: time must be strictly increasing"),
                ));
            }
            e.times_s.push(t);
            e.lines.push(line);
            for (s, v) in e.values.iter_mut().enumerate() {
                v.push(cell(s + 1, true)?);
            }
        }
        self.offset += chunk.len() as u64;
        self.lines += chunk.iter().filter(|&&b| b == b'\n').count() as u64;
        Ok(true)
    }
}

/// A finished segment: its lag from the arrival of its data to its result, s.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FollowedSegment {
    pub index: usize,
    pub pilot: bool,
    /// Taken from an earlier run's file (its timing then this run's, lag about 0).
    pub reused: bool,
    pub data_arrived_s: f64,
    pub written_s: f64,
    pub lag_s: f64,
}

/// What following a record gives: the line's result and each segment's timing.
#[derive(Debug, Clone)]
pub struct FollowResult {
    pub line: LineResult,
    pub segments: Vec<FollowedSegment>,
    /// Whether the record ended by its marker (false: it stopped growing).
    pub by_marker: bool,
}

/// Follows the growing record of the experiment file `experiment` on `pool`'s threads and
/// writes the map to `out` as it goes (see the module). `settings.pilot_placement` must be
/// [`PilotPlacement::First`] when pilots are needed. With `resume`, the segment files an
/// earlier run left in `out` are taken where they match (without, they are removed first).
#[allow(clippy::too_many_arguments)]
pub fn follow_line(
    experiment: &Path,
    prepare: &dyn Fn(&mut ExperimentSet),
    settings: &LineSettings,
    follow: &FollowSettings,
    out: &Path,
    resume: bool,
    pool: &rayon::ThreadPool,
    observer: &dyn LineObserver,
) -> Result<FollowResult, IdentifyError> {
    let t0 = Instant::now();
    let poll = Duration::from_secs_f64(follow.poll_s.max(0.01));
    let timeout = Duration::from_secs_f64(follow.timeout_s.max(0.0));
    // the file, once it parses (a header without rows, or a row being written, does not)
    let mut set = loop {
        match ExperimentSet::load(experiment) {
            Ok(s) => break s,
            Err(e) if t0.elapsed() > timeout => return Err(e),
            Err(_) => std::thread::sleep(poll),
        }
    };
    prepare(&mut set);
    if settings.pilot_placement != PilotPlacement::First && line::needs_pilots(&set, settings) {
        return Err(IdentifyError::bad(
            "line settings",
            "pilot_placement",
            "spread: pilots spread along the line need the whole record; a record that grows is followed with the first segments as pilots (first)",
        ));
    }
    let csv = set.experiments[0].file.clone();
    let marker = end_marker(&csv);
    {
        // the rows are read again here, up to the last complete line
        let e = &mut set.experiments[0];
        e.times_s.clear();
        e.lines.clear();
        e.values.iter_mut().for_each(Vec::clear);
    }
    let mut reader = RecordReader::new(&csv);
    let plans = line::plan(&set, settings)?;
    let n = plans.len();
    let seg_dir = out.join(line_store::SEGMENTS_DIR);
    let mut store = FollowedStore::open(out, n, resume)?;
    let opts = Options::from_set(&set);

    let mut last_growth = Instant::now();
    let mut ended = false;
    let mut by_marker = false;
    let mut pilots: Option<Vec<usize>> = None;
    let mut start: Option<SharedNuisances> = None;
    let mut shared: Option<SharedNuisances> = None;
    let mut started = vec![false; n];
    let mut pilot_started = vec![false; n];
    let mut arrived: Vec<Option<f64>> = vec![None; n];
    let mut outcomes: BTreeMap<usize, SegmentOutcome> = BTreeMap::new();
    let mut pilot_outcomes: Vec<SegmentOutcome> = Vec::new();
    let mut timing: Vec<FollowedSegment> = Vec::new();
    let mut running = 0usize;
    let (tx, rx) = mpsc::channel::<Finished>();

    pool.in_place_scope(|scope| -> Result<(), IdentifyError> {
        loop {
            // the record
            if !ended {
                if reader.read(&mut set)? {
                    last_growth = Instant::now();
                }
                if marker.exists() {
                    // what was written before the marker
                    reader.len = u64::MAX;
                    reader.read(&mut set)?;
                    ended = true;
                    by_marker = true;
                } else if last_growth.elapsed() >= timeout {
                    ended = true;
                }
            }
            let now_s = t0.elapsed().as_secs_f64();
            let t_rec = set.experiments[0].times_s.last().copied();
            let covers = |t: f64| ended || t_rec.is_some_and(|r| r > t);
            // the pilots' start (the speed from its window of record, once it is in), then
            // the pilots, once the record covers them
            if start.is_none() && t_rec.is_some() {
                let speed_to = line::speed_window_middle_s(&set, settings, &plans)
                    .map_or(f64::NEG_INFINITY, |m| m + 0.5 * line::SPEED_RECORD_S);
                if covers(speed_to) {
                    let (p, s) = line::pilots_start(&set, settings, n);
                    pilots = Some(p);
                    start = Some(s);
                }
            }
            if let (Some(p), Some(s), None) = (&pilots, &start, &shared) {
                let todo = p.iter().any(|&j| !pilot_started[j]);
                if todo
                    && p.iter()
                        .all(|&j| covers(line::segment_data_end_s(&set, &plans[j], s)))
                {
                    for &j in p {
                        arrived[j].get_or_insert(now_s);
                        pilot_started[j] = true;
                        running += 1;
                        let end_s = line::segment_data_end_s(&set, &plans[j], s);
                        let job = Job::new(&set, settings, &plans[j], s, true, end_s);
                        job.run(&mut store, scope, &set, settings, &opts, observer, &tx);
                    }
                }
                if p.is_empty() {
                    shared = Some(s.clone());
                }
            }
            // every segment (the pilots' again), once the pass's nuisances are known and the
            // record covers it
            if let Some(sh) = &shared {
                for j in 0..n {
                    if started[j] {
                        continue;
                    }
                    let end_s = line::segment_data_end_s(&set, &plans[j], sh);
                    if !covers(end_s) {
                        continue;
                    }
                    arrived[j].get_or_insert(now_s);
                    started[j] = true;
                    running += 1;
                    let job = Job::new(&set, settings, &plans[j], sh, false, end_s);
                    job.run(&mut store, scope, &set, settings, &opts, observer, &tx);
                }
            } else if let Some(st) = &start {
                // the arrival of a segment's data before the nuisances are known (at the
                // pilots' start values)
                for j in 0..n {
                    if arrived[j].is_none() && covers(line::segment_data_end_s(&set, &plans[j], st))
                    {
                        arrived[j] = Some(now_s);
                    }
                }
            }
            // the finished ones
            let mut got = rx.recv_timeout(poll).ok();
            while let Some(Finished {
                outcome: o,
                pilot,
                inputs,
                nuisances_in,
                reused,
            }) = got.take()
            {
                running -= 1;
                if !reused {
                    observer.done(&o, pilot);
                }
                let j = o.plan.index;
                let written_s = t0.elapsed().as_secs_f64();
                let data_arrived_s = arrived[j].unwrap_or(written_s);
                let f = FollowedSegment {
                    index: j,
                    pilot,
                    reused,
                    data_arrived_s,
                    written_s,
                    lag_s: written_s - data_arrived_s,
                };
                if !reused {
                    // (a reused segment's file is on disk as the earlier run wrote it)
                    line_store::write_segment(
                        &seg_dir,
                        &SegmentFile {
                            outcome: o.clone(),
                            pilot,
                            inputs: Some(inputs),
                            nuisances_in: Some(nuisances_in),
                            data_arrived_s: Some(data_arrived_s),
                            written_s: Some(written_s),
                            lag_s: Some(f.lag_s),
                        },
                    )?;
                }
                timing.push(f);
                if pilot {
                    pilot_outcomes.push(o);
                } else {
                    outcomes.insert(j, o);
                }
                // the pilots' nuisances once every pilot is in
                if shared.is_none() {
                    if let (Some(p), Some(st)) = (&pilots, &start) {
                        if pilot_outcomes.len() == p.len() {
                            shared = Some(line::combine_pilots_checked(&set, st, &pilot_outcomes)?);
                        }
                    }
                }
                // (a pilot's segment from its pilot's fit until it is fitted again)
                let so_far_segments = outcomes
                    .values()
                    .chain(
                        pilot_outcomes
                            .iter()
                            .filter(|o| !outcomes.contains_key(&o.plan.index)),
                    )
                    .cloned()
                    .collect();
                let so_far = line::stitch(
                    &set,
                    shared
                        .as_ref()
                        .or(start.as_ref())
                        .expect("started after the start"),
                    pilot_outcomes.clone(),
                    so_far_segments,
                    written_s,
                );
                crate::synth::write_atomic(
                    &out.join("fasteners.csv"),
                    so_far.fasteners_csv().as_bytes(),
                )?;
                got = rx.try_recv().ok();
            }
            if ended && running == 0 && outcomes.len() == n {
                return Ok(());
            }
            if ended && running == 0 && pilots.is_none() && set.experiments[0].times_s.is_empty() {
                return Err(IdentifyError::bad(
                    &csv,
                    "line 2",
                    "the record ended without a measurement row",
                ));
            }
        }
    })?;
    let shared = shared.expect("every segment fitted");
    let r = line::stitch(
        &set,
        &shared,
        pilot_outcomes,
        outcomes.into_values().collect(),
        t0.elapsed().as_secs_f64(),
    )
    .with_test(&set, settings);
    r.write(out)?;
    timing.sort_by_key(|f| f.index);
    Ok(FollowResult {
        line: r,
        segments: timing,
        by_marker,
    })
}

/// A segment's result as it comes back to the following loop.
struct Finished {
    outcome: SegmentOutcome,
    pilot: bool,
    /// The fingerprint of its own inputs and of the nuisances it was fitted with.
    inputs: String,
    nuisances_in: String,
    /// Taken from an earlier run's file.
    reused: bool,
}

/// A segment whose data have arrived: fitted on the pool, or taken from the store.
struct Job<'p> {
    plan: &'p line::SegmentPlan,
    shared: SharedNuisances,
    pilot: bool,
    inputs: String,
}

impl<'p> Job<'p> {
    /// Segment `plan` (a pilot or not) fitted with `shared`, its data ending at `end_s`.
    fn new(
        set: &ExperimentSet,
        settings: &LineSettings,
        plan: &'p line::SegmentPlan,
        shared: &SharedNuisances,
        pilot: bool,
        end_s: f64,
    ) -> Self {
        Self {
            plan,
            shared: shared.clone(),
            pilot,
            inputs: line_store::followed_inputs_fingerprint(set, settings, end_s),
        }
    }

    /// Takes the segment's stored outcome if the store has one of the same inputs and
    /// nuisances (the observer told), else fits it on the pool; the result goes to `tx`.
    #[allow(clippy::too_many_arguments)]
    fn run<'s>(
        self,
        store: &mut FollowedStore,
        scope: &rayon::Scope<'s>,
        set: &ExperimentSet,
        settings: &'s LineSettings,
        opts: &Options,
        observer: &dyn LineObserver,
        tx: &mpsc::Sender<Finished>,
    ) where
        'p: 's,
    {
        let nuisances_in = line_store::nuisances_fingerprint(&self.shared);
        let (pilot, tx) = (self.pilot, tx.clone());
        if let Some(f) = store.take(self.plan.index, pilot, &self.inputs, &nuisances_in) {
            observer.reused(&f.outcome, pilot);
            let _ = tx.send(Finished {
                outcome: f.outcome,
                pilot,
                inputs: self.inputs,
                nuisances_in,
                reused: true,
            });
            return;
        }
        let mut o = opts.clone();
        observer.started(self.plan, pilot, &mut o);
        let set_now = set.clone();
        let Job {
            plan,
            shared,
            inputs,
            ..
        } = self;
        scope.spawn(move |_| {
            let outcome = line::fit_segment(&set_now, plan, &shared, settings, &o, pilot);
            let _ = tx.send(Finished {
                outcome,
                pilot,
                inputs,
                nuisances_in,
                reused: false,
            });
        });
    }
}
