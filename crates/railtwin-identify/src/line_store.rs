//! A line's finished segments kept on disk, so that a map that stopped (a killed process, a
//! reboot, a lost machine) resumes where it was instead of starting again from nothing.
//!
//! Each segment's outcome is written, the moment its fit ends, to
//! `DIR/segments/segment_NNNN.json`, and a pilot's fit of it (with the pass's nuisances; the
//! segment is then fitted again with the combined ones) to `DIR/segments/pilot_NNNN.json`
//! (through a temporary file: a file is whole or absent).
//! The file carries two fingerprints (SHA-256):
//! - `inputs`: of everything the line's fit depends on: the loaded experiment (scenario,
//!   sensors, every measured value, the search range, the nuisance switches), the line's
//!   settings and this program's version (not the files' paths);
//! - `nuisances_in`: of the pass's nuisances the segment was fitted with (a pilot: the start
//!   values; any other segment: those combined from the pilots).
//!
//! A run that finds a segment file with the same two fingerprints, fitted without error,
//! takes its outcome instead of fitting the segment again. Outcomes are stored with every
//! float as its shortest round-trip decimal, so a resumed run combines the same pilots into
//! the same nuisances and stitches the same map, bit for bit, as an uninterrupted run. A
//! segment that failed is fitted again. Files made from other inputs (another experiment,
//! other settings, another version) are removed when the store is opened: they describe a
//! map this run overwrites.
//!
//! `railtwin identify-line --follow` writes the same files with its timing. Its record grows
//! while it runs, so each file's `inputs` is that segment's own
//! ([`followed_inputs_fingerprint`]: the experiment as above, but of the record only the
//! rows up to the end of the segment's data); a restarted `--follow` over the same record
//! ([`FollowedStore`]) takes a stored outcome once that segment's data have arrived again
//! and match.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::error::IdentifyError;
use crate::experiment::ExperimentSet;
use crate::line::{LineSettings, SegmentCache, SegmentOutcome, SharedNuisances};

/// The directory of the segment files within a line's output directory.
pub const SEGMENTS_DIR: &str = "segments";

/// `segments/segment_NNNN.json` (or `pilot_NNNN.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SegmentFile {
    pub outcome: SegmentOutcome,
    pub pilot: bool,
    /// Fingerprint of the line's inputs (absent in a followed record's files).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inputs: Option<String>,
    /// Fingerprint of the pass's nuisances the segment was fitted with.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub nuisances_in: Option<String>,
    /// `--follow`: wall time since the start at which the record first covered the
    /// segment, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub data_arrived_s: Option<f64>,
    /// `--follow`: wall time since the start at which its result was written, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub written_s: Option<f64>,
    /// `--follow`: the lag from the arrival of its data to its result, s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lag_s: Option<f64>,
}

/// The path of segment `index`'s file in the segment directory `dir` (`pilot`: of its
/// pilot's fit).
pub fn segment_path(dir: &Path, index: usize, pilot: bool) -> PathBuf {
    let kind = if pilot { "pilot" } else { "segment" };
    dir.join(format!("{kind}_{index:04}.json"))
}

/// Writes `file` to its place in `dir` (whole or not at all).
pub fn write_segment(dir: &Path, file: &SegmentFile) -> Result<(), IdentifyError> {
    let j = file.outcome.plan.index;
    let text = serde_json::to_string_pretty(file)
        .map_err(|e| IdentifyError::Solver(format!("cannot encode segment {j}: {e}")))?;
    crate::synth::write_atomic(&segment_path(dir, j, file.pilot), text.as_bytes())
}

/// SHA-256 (hex) of the `Debug` text of `parts`, fed to the hash as it is formatted (a
/// long record is not held twice in memory). `Debug` prints every float as its shortest
/// round-trip decimal, so equal texts are equal values.
fn fingerprint(parts: &[&dyn std::fmt::Debug]) -> String {
    struct Feed(Sha256);
    impl std::fmt::Write for Feed {
        fn write_str(&mut self, s: &str) -> std::fmt::Result {
            self.0.update(s.as_bytes());
            Ok(())
        }
    }
    let mut feed = Feed(Sha256::new());
    for p in parts {
        // writing to a hash cannot fail
        let _ = write!(feed, "{p:?}\u{1f}");
    }
    feed.0
        .finalize()
        .iter()
        .fold(String::with_capacity(64), |mut s, b| {
            let _ = write!(s, "{b:02x}");
            s
        })
}

/// The fingerprint of a line's inputs: the loaded experiment's content (each pass's
/// scenario, sensors, times and values; the search range and its fasteners; not where its
/// files are, so that the same files given by another path or from another directory are
/// the same inputs), the settings, the version.
pub fn inputs_fingerprint(set: &ExperimentSet, settings: &LineSettings) -> String {
    let mut parts: Vec<&dyn std::fmt::Debug> = vec![
        &env!("CARGO_PKG_VERSION"),
        settings,
        &set.search,
        &set.candidates,
    ];
    for e in &set.experiments {
        parts.extend([
            &e.scenario as &dyn std::fmt::Debug,
            &e.sensors,
            &e.times_s,
            &e.values,
            &e.time_column,
        ]);
    }
    fingerprint(&parts)
}

/// The fingerprint of one segment's inputs in a followed record (one pass): as
/// [`inputs_fingerprint`], but of the record only the rows at times up to `through_s` (the
/// end of the segment's data), so that rows appended later do not change it.
pub fn followed_inputs_fingerprint(
    set: &ExperimentSet,
    settings: &LineSettings,
    through_s: f64,
) -> String {
    let e = &set.experiments[0];
    let k = e.times_s.partition_point(|&t| t <= through_s);
    let times = &e.times_s[..k];
    let values: Vec<&[f64]> = e.values.iter().map(|v| &v[..k.min(v.len())]).collect();
    fingerprint(&[
        &env!("CARGO_PKG_VERSION"),
        &"followed",
        settings,
        &set.search,
        &set.candidates,
        &e.scenario,
        &e.sensors,
        &times,
        &values,
        &e.time_column,
    ])
}

/// The fingerprint of the pass's nuisances a segment is fitted with.
pub fn nuisances_fingerprint(shared: &SharedNuisances) -> String {
    fingerprint(&[shared])
}

/// The segment files of `dir` (created if absent), by name, each with its content where it
/// reads as a segment file stored at its own segment's path (else `None`: unreadable, or
/// another file renamed).
fn segment_files(dir: &Path) -> Result<Vec<(PathBuf, Option<SegmentFile>)>, IdentifyError> {
    let io = |source| IdentifyError::Io {
        path: dir.to_path_buf(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(io)?;
    let mut names: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(io)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.file_name().and_then(|n| n.to_str()).is_some_and(|n| {
                (n.starts_with("segment_") || n.starts_with("pilot_")) && n.ends_with(".json")
            })
        })
        .collect();
    names.sort();
    Ok(names
        .into_iter()
        .map(|path| {
            let file = std::fs::read_to_string(&path)
                .ok()
                .and_then(|t| serde_json::from_str::<SegmentFile>(&t).ok())
                .filter(|f| path == segment_path(dir, f.outcome.plan.index, f.pilot));
            (path, file)
        })
        .collect())
}

/// Removes the file `path`.
fn remove(path: &Path) -> Result<(), IdentifyError> {
    std::fs::remove_file(path).map_err(|source| IdentifyError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// What opening a store found in its directory.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct StoreFound {
    /// Segment files of these inputs, fitted without error (reused when their nuisances
    /// match).
    pub reusable: usize,
    /// Files of these inputs whose segment failed (fitted again).
    pub failed: usize,
    /// Files of other inputs, or unreadable ones: removed.
    pub removed: usize,
}

/// The finished segments of one line's run (see the module).
#[derive(Debug)]
pub struct SegmentStore {
    dir: PathBuf,
    inputs: String,
    /// Reusable outcomes by (segment index, pilot).
    kept: Mutex<BTreeMap<(usize, bool), SegmentFile>>,
    found: StoreFound,
}

impl SegmentStore {
    /// The store of `out`/segments for the line of `set` with `settings`: creates the
    /// directory; with `resume`, keeps the files of these inputs (the others are removed);
    /// without, removes every segment file (a fresh run).
    pub fn open(
        out: &Path,
        set: &ExperimentSet,
        settings: &LineSettings,
        resume: bool,
    ) -> Result<Self, IdentifyError> {
        let dir = out.join(SEGMENTS_DIR);
        let inputs = inputs_fingerprint(set, settings);
        let mut kept = BTreeMap::new();
        let mut found = StoreFound::default();
        for (path, file) in segment_files(&dir)? {
            let file = file.filter(|f| resume && f.inputs.as_deref() == Some(inputs.as_str()));
            match file {
                Some(f) if f.outcome.error.is_none() => {
                    found.reusable += 1;
                    kept.insert((f.outcome.plan.index, f.pilot), f);
                }
                Some(_) => found.failed += 1,
                None => {
                    remove(&path)?;
                    found.removed += 1;
                }
            }
        }
        Ok(Self {
            dir,
            inputs,
            kept: Mutex::new(kept),
            found,
        })
    }

    /// What the directory held when the store was opened.
    pub fn found(&self) -> StoreFound {
        self.found
    }

    /// The segment directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }
}

impl SegmentCache for SegmentStore {
    /// The stored outcome of segment `index` (a pilot or not) fitted with `shared`, if
    /// there is one (taken: asked again, it is not there).
    fn take(&self, index: usize, pilot: bool, shared: &SharedNuisances) -> Option<SegmentOutcome> {
        let mut kept = self.kept.lock().ok()?;
        let want = nuisances_fingerprint(shared);
        match kept.get(&(index, pilot)) {
            Some(f) if f.nuisances_in.as_deref() == Some(want.as_str()) => {
                kept.remove(&(index, pilot)).map(|f| f.outcome)
            }
            _ => None,
        }
    }

    /// Writes the outcome of a segment fitted with `shared`.
    fn save(
        &self,
        outcome: &SegmentOutcome,
        pilot: bool,
        shared: &SharedNuisances,
    ) -> Result<(), IdentifyError> {
        write_segment(
            &self.dir,
            &SegmentFile {
                outcome: outcome.clone(),
                pilot,
                inputs: Some(self.inputs.clone()),
                nuisances_in: Some(nuisances_fingerprint(shared)),
                data_arrived_s: None,
                written_s: None,
                lag_s: None,
            },
        )
    }
}

/// The segment files a restarted `identify-line --follow` found (see the module): each is
/// taken when its segment's own inputs and nuisances match those of this run.
#[derive(Debug, Default)]
pub struct FollowedStore {
    kept: BTreeMap<(usize, bool), SegmentFile>,
}

impl FollowedStore {
    /// The files of `out`/segments: with `resume`, each readable one that a followed run
    /// wrote (its own inputs and nuisances fingerprinted), fitted without error and of one
    /// of the `n_segments` segments is kept; every other segment file is removed (a fresh
    /// run removes them all). Creates the directory.
    pub fn open(out: &Path, n_segments: usize, resume: bool) -> Result<Self, IdentifyError> {
        let mut kept = BTreeMap::new();
        for (path, file) in segment_files(&out.join(SEGMENTS_DIR))? {
            let file = file.filter(|f| {
                resume
                    && f.inputs.is_some()
                    && f.nuisances_in.is_some()
                    && f.outcome.error.is_none()
                    && f.outcome.plan.index < n_segments
            });
            match file {
                Some(f) => {
                    kept.insert((f.outcome.plan.index, f.pilot), f);
                }
                None => remove(&path)?,
            }
        }
        Ok(Self { kept })
    }

    /// The stored outcome of segment `index` (a pilot or not) whose inputs fingerprint is
    /// `inputs` and which was fitted with the nuisances of fingerprint `nuisances_in`
    /// (taken: asked again, it is not there).
    pub fn take(
        &mut self,
        index: usize,
        pilot: bool,
        inputs: &str,
        nuisances_in: &str,
    ) -> Option<SegmentFile> {
        let f = self.kept.get(&(index, pilot))?;
        (f.inputs.as_deref() == Some(inputs) && f.nuisances_in.as_deref() == Some(nuisances_in))
            .then(|| self.kept.remove(&(index, pilot)))
            .flatten()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fingerprint is SHA-256 of the parts' Debug texts, each followed by a unit
    /// separator: that of ("x") is the digest of the bytes `"x"` and 0x1f; the separator
    /// makes ("ab", "c") differ from ("a", "bc"); one ulp changes it.
    #[test]
    fn fingerprints_are_sha256_of_the_debug_text() {
        let direct = Sha256::digest(b"\"x\"\x1f");
        let hex: String = direct.iter().map(|b| format!("{b:02x}")).collect();
        assert_eq!(fingerprint(&[&"x"]), hex);
        assert_ne!(fingerprint(&[&"ab", &"c"]), fingerprint(&[&"a", &"bc"]));
        assert_eq!(fingerprint(&[&1.0f64]), fingerprint(&[&1.0f64]));
        assert_ne!(
            fingerprint(&[&1.0f64]),
            fingerprint(&[&(1.0f64 + f64::EPSILON)])
        );
        assert_eq!(fingerprint(&[&1.0f64]).len(), 64);
    }
}
