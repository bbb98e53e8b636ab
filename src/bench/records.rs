//! The record files of a sweep: `records.csv`, `records.jsonl` (the
//! deterministic part, the same bytes for any number of threads or shards),
//! `timings.csv` and the manifest; writing, reading and merging them.

use crate::error::FileError;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One record of a sweep: everything deterministic about a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Record {
    /// Index of the run in the sweep's order.
    pub run: usize,
    /// Scenario name.
    pub scenario: String,
    /// Ladder length of the scenario.
    pub ladder: f64,
    /// Robot A's policy string.
    pub policy_a: String,
    /// Robot B's policy string.
    pub policy_b: String,
    /// The budget swept (`None` for a pair without search).
    pub budget: Option<u64>,
    /// The perturbation seed.
    pub seed: u64,
    /// `reached`, `offset`, `collision`, `step-limit`.
    pub outcome: String,
    /// Finish time of a reached run.
    pub finish_time: Option<u64>,
    /// Steps simulated.
    pub steps: u64,
    /// The straight-line bound.
    pub lower_bound: Option<f64>,
    /// The pair bound.
    pub pair_bound: Option<f64>,
    /// Finish time / pair bound.
    pub ratio: Option<f64>,
    /// Largest offset.
    pub max_offset: f64,
    /// Mean expansions per planning move (both robots).
    pub expansions_per_move: Option<f64>,
    /// The fault kind of a fault study's run ([`crate::bench::faults`]:
    /// `sensing`, `slip`, `stall`, `slow-partner`); absent (and no column
    /// in `records.csv`) in sweeps without faults.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fault: Option<String>,
    /// The fault's level (sigma, |e|, steps or speed ratio); absent with `fault`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fault_level: Option<f64>,
    /// Whether the run is reproducible (a pure function of the sweep and
    /// its index): `false` exactly when a policy of the pair plans under a
    /// wall-clock deadline (`deadline_ms`), whose expansions depend on the
    /// machine. A record that does not say (the OMPL peer's, whose planners
    /// have time limits, or one written before the column) reads as `false`.
    #[serde(default)]
    pub deterministic: bool,
}

/// The wall-clock planning time of a run (not deterministic).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Index of the run.
    pub run: usize,
    /// Mean planning milliseconds per move (both robots).
    pub ms_per_move: Option<f64>,
}

/// What a sweep or shard is, written beside its records.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The sweep's description ([`Sweep::description`](super::Sweep::description)).
    pub sweep: String,
    /// Runs in the whole sweep.
    pub runs: usize,
    /// `I/N`.
    pub shard: String,
    /// A hash of what the sweep ran: its description, every scenario's
    /// instance and run settings, the policy specs and the program version
    /// (FNV-1a, 64 bits, hex). Shards merge only when it agrees, so shards
    /// made from different versions of a scenario file, or by different
    /// versions of `ladder`, are refused. `None` in directories written
    /// before it existed, and in the OMPL peer's (which nothing shards).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fingerprint: Option<String>,
}

/// FNV-1a over `bytes`, 64 bits, as 16 hex digits: a stable hash (the same
/// on every machine and run), for [`Manifest::fingerprint`].
///
/// ```
/// assert_eq!(ladder::bench::records::fnv1a_hex(b""), "cbf29ce484222325");
/// assert_ne!(ladder::bench::records::fnv1a_hex(b"a"), ladder::bench::records::fnv1a_hex(b"b"));
/// ```
pub fn fnv1a_hex(bytes: &[u8]) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

/// The records of a sweep or a shard, in index order.
#[derive(Debug, Clone, PartialEq)]
pub struct Results {
    /// What was run.
    pub manifest: Manifest,
    /// One per run.
    pub records: Vec<Record>,
    /// One per run, same order.
    pub timings: Vec<Timing>,
}

/// Errors of reading or merging result directories.
#[derive(Debug, thiserror::Error)]
pub enum MergeError {
    /// A file cannot be read or written, or a line of it does not parse.
    #[error(transparent)]
    File(#[from] FileError),
    /// The shards do not make up one sweep.
    #[error("{0}")]
    Mismatch(String),
}

fn opt<T: std::fmt::Display>(v: &Option<T>) -> String {
    v.as_ref().map_or(String::new(), T::to_string)
}

/// CSV text of `rows` through the `csv` crate: a field is quoted only when
/// it holds a comma, a quote or a line break (quotes doubled), lines end
/// in `\n`. So a scenario or policy name with a comma or a quote reads back
/// as written (tests/records_csv.rs).
fn csv_text(header: &[&str], rows: impl IntoIterator<Item = Vec<String>>) -> String {
    let mut w = csv::WriterBuilder::new()
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    w.write_record(header).expect("writing to memory");
    for row in rows {
        w.write_record(&row).expect("writing to memory");
    }
    String::from_utf8(w.into_inner().expect("writing to memory")).expect("UTF-8 fields")
}

impl Results {
    /// `records.csv`.
    pub fn records_csv(&self) -> String {
        let mut header = vec![
            "run",
            "scenario",
            "ladder",
            "policy_a",
            "policy_b",
            "budget",
            "seed",
            "outcome",
            "finish_time",
            "steps",
            "lower_bound",
            "pair_bound",
            "ratio",
            "max_offset",
            "expansions_per_move",
        ];
        // The fault columns only in a sweep with faults (the fault study).
        let faults = self.records.iter().any(|r| r.fault.is_some());
        if faults {
            header.extend(["fault", "fault_level"]);
        }
        header.push("deterministic");
        let rows = self.records.iter().map(|r| {
            let mut row = vec![
                r.run.to_string(),
                r.scenario.clone(),
                r.ladder.to_string(),
                r.policy_a.clone(),
                r.policy_b.clone(),
                opt(&r.budget),
                r.seed.to_string(),
                r.outcome.clone(),
                opt(&r.finish_time),
                r.steps.to_string(),
                opt(&r.lower_bound),
                opt(&r.pair_bound),
                opt(&r.ratio),
                r.max_offset.to_string(),
                opt(&r.expansions_per_move),
            ];
            if faults {
                row.push(r.fault.clone().unwrap_or_default());
                row.push(opt(&r.fault_level));
            }
            row.push(r.deterministic.to_string());
            row
        });
        csv_text(&header, rows)
    }

    /// `records.jsonl`.
    pub fn records_jsonl(&self) -> String {
        self.records
            .iter()
            .map(|r| serde_json::to_string(r).expect("records serialize") + "\n")
            .collect()
    }

    /// `timings.csv`.
    pub fn timings_csv(&self) -> String {
        csv_text(
            &["run", "ms_per_move"],
            self.timings
                .iter()
                .map(|t| vec![t.run.to_string(), opt(&t.ms_per_move)]),
        )
    }

    /// Writes every file into `dir`, whole or not at all: through a
    /// [`Staging`] directory beside it ([`Staging::commit`]); returns
    /// their paths.
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, MergeError> {
        Staging::new(dir)?.commit(self)
    }

    /// The files of [`Results::write`], manifest last, and their text.
    fn files(&self) -> Vec<(String, String)> {
        let mut files = vec![
            ("records.csv".to_string(), self.records_csv()),
            ("records.jsonl".to_string(), self.records_jsonl()),
            ("timings.csv".to_string(), self.timings_csv()),
            ("summary.md".to_string(), self.summary_md()),
        ];
        files.extend(self.plots());
        files.push((
            "manifest.json".to_string(),
            serde_json::to_string_pretty(&self.manifest).expect("manifest") + "\n",
        ));
        files
    }

    /// Reads the records, timings and manifest a [`Results::write`] wrote.
    pub fn read(dir: &Path) -> Result<Results, MergeError> {
        let read = |name: &str| {
            let p = dir.join(name);
            std::fs::read_to_string(&p)
                .map(|t| (p.clone(), t))
                .map_err(|e| MergeError::File(FileError::unreadable(p, e)))
        };
        let syntax = |file: &Path, line: usize, message: String| {
            MergeError::File(FileError::line(file, line, message))
        };
        if !dir.join("manifest.json").is_file() {
            return Err(MergeError::File(FileError::file(
                dir,
                "no manifest.json: not a complete result directory of `ladder bench` (a run that was stopped leaves none)",
            )));
        }
        let (mp, mt) = read("manifest.json")?;
        let manifest: Manifest = serde_json::from_str(&mt)
            .map_err(|e| syntax(&mp, e.line().max(1), format!("expected a manifest: {e}")))?;
        let (rp, rt) = read("records.jsonl")?;
        let mut records = Vec::new();
        for (i, l) in rt.lines().enumerate().filter(|(_, l)| !l.trim().is_empty()) {
            records.push(
                serde_json::from_str::<Record>(l)
                    .map_err(|e| syntax(&rp, i + 1, format!("expected a record: {e}")))?,
            );
        }
        let (tp, tt) = read("timings.csv")?;
        let mut timings = Vec::new();
        for (i, l) in tt
            .lines()
            .enumerate()
            .skip(1)
            .filter(|(_, l)| !l.trim().is_empty())
        {
            let bad = || syntax(&tp, i + 1, format!("expected RUN,MS_PER_MOVE, found {l:?}"));
            let (run, ms) = l.split_once(',').ok_or_else(bad)?;
            timings.push(Timing {
                run: run.parse().map_err(|_| bad())?,
                ms_per_move: if ms.is_empty() {
                    None
                } else {
                    Some(ms.parse().map_err(|_| bad())?)
                },
            });
        }
        if timings.len() != records.len() {
            return Err(MergeError::Mismatch(format!(
                "{}: {} records but {} timings",
                dir.display(),
                records.len(),
                timings.len()
            )));
        }
        let shard = manifest
            .shard
            .parse::<crate::bench::Shard>()
            .map_err(|e| syntax(&mp, 1, format!("shard: {e}")))?;
        for (i, (r, t)) in records.iter().zip(&timings).enumerate() {
            if r.run != t.run {
                return Err(MergeError::Mismatch(format!(
                    "{}: record {} is run {} but its timing is run {}",
                    dir.display(),
                    i + 1,
                    r.run,
                    t.run
                )));
            }
            if r.run >= manifest.runs || r.run % shard.count != shard.index - 1 {
                return Err(MergeError::Mismatch(format!(
                    "{}: run {} is not a run of shard {} of a {}-run sweep (runs i < {} with i mod {} = {})",
                    rp.display(),
                    r.run,
                    manifest.shard,
                    manifest.runs,
                    manifest.runs,
                    shard.count,
                    shard.index - 1
                )));
            }
            if i > 0 && records[i - 1].run >= r.run {
                return Err(MergeError::Mismatch(format!(
                    "{}: run {} follows run {}; expected the runs in increasing order",
                    rp.display(),
                    r.run,
                    records[i - 1].run
                )));
            }
        }
        let expected = (0..manifest.runs)
            .filter(|i| i % shard.count == shard.index - 1)
            .count();
        if records.len() != expected && manifest.fingerprint.is_some() {
            return Err(MergeError::Mismatch(format!(
                "{}: {} records, but shard {} of a {}-run sweep has {expected}",
                rp.display(),
                records.len(),
                manifest.shard,
                manifest.runs
            )));
        }
        Ok(Results {
            manifest,
            records,
            timings,
        })
    }

    /// Merges the shards of one sweep into the whole sweep's results; every
    /// run must appear exactly once.
    pub fn merge(parts: Vec<(PathBuf, Results)>) -> Result<Results, MergeError> {
        let Some((first_dir, first)) = parts.first() else {
            return Err(MergeError::Mismatch("no result directories given".into()));
        };
        let manifest = Manifest {
            shard: "1/1".into(),
            ..first.manifest.clone()
        };
        let mut seen: BTreeMap<usize, (Record, Timing, PathBuf)> = BTreeMap::new();
        for (dir, r) in &parts {
            if r.manifest.fingerprint != manifest.fingerprint {
                return Err(MergeError::Mismatch(format!(
                    "{}: manifest.json: made from other scenarios, policies or another version of ladder than {} (fingerprint {} vs {})",
                    dir.display(),
                    first_dir.display(),
                    r.manifest.fingerprint.as_deref().unwrap_or("none"),
                    manifest.fingerprint.as_deref().unwrap_or("none"),
                )));
            }
            if r.manifest.sweep != manifest.sweep || r.manifest.runs != manifest.runs {
                return Err(MergeError::Mismatch(format!(
                    "{}: manifest.json: a different sweep than {} ({} vs {})",
                    dir.display(),
                    first_dir.display(),
                    r.manifest.sweep,
                    manifest.sweep
                )));
            }
            for (rec, tim) in r.records.iter().zip(&r.timings) {
                if let Some((_, _, other)) = seen.get(&rec.run) {
                    return Err(MergeError::Mismatch(format!(
                        "run {} appears in both {} and {}",
                        rec.run,
                        other.display(),
                        dir.display()
                    )));
                }
                seen.insert(rec.run, (rec.clone(), tim.clone(), dir.clone()));
            }
        }
        if let Some(missing) = (0..manifest.runs).find(|i| !seen.contains_key(i)) {
            return Err(MergeError::Mismatch(format!(
                "run {missing} of {} is in none of the directories (a shard is missing?)",
                manifest.runs
            )));
        }
        let (records, timings) = seen.into_values().map(|(r, t, _)| (r, t)).unzip();
        Ok(Results {
            manifest,
            records,
            timings,
        })
    }
}

impl Results {
    /// Combines the results of different sweeps (say `ladder bench` and the
    /// OMPL peer's records) into one set whose summary shows all their rows:
    /// the records in the order of `parts`, renumbered `0, 1, ...`; the
    /// manifest names every part's sweep. Unlike [`Results::merge`] nothing
    /// is required of the parts' manifests.
    ///
    /// ```
    /// use ladder::bench::{Manifest, Results};
    /// let empty = |sweep: &str| Results {
    ///     manifest: Manifest { sweep: sweep.into(), runs: 0, shard: "1/1".into(), fingerprint: None },
    ///     records: vec![], timings: vec![],
    /// };
    /// let both = Results::combine(vec![("a".into(), empty("ours")), ("b".into(), empty("ompl"))]).unwrap();
    /// assert_eq!(both.manifest.sweep, "combined: ours | ompl");
    /// assert!(Results::combine(vec![]).is_err());
    /// ```
    pub fn combine(parts: Vec<(PathBuf, Results)>) -> Result<Results, MergeError> {
        if parts.is_empty() {
            return Err(MergeError::Mismatch("no result directories given".into()));
        }
        let sweeps: Vec<&str> = parts
            .iter()
            .map(|(_, r)| r.manifest.sweep.as_str())
            .collect();
        let mut out = Results {
            manifest: Manifest {
                sweep: format!("combined: {}", sweeps.join(" | ")),
                runs: 0,
                shard: "1/1".into(),
                fingerprint: None,
            },
            records: Vec::new(),
            timings: Vec::new(),
        };
        for (_, r) in &parts {
            for (rec, tim) in r.records.iter().zip(&r.timings) {
                let run = out.records.len();
                out.records.push(Record { run, ..rec.clone() });
                out.timings.push(Timing { run, ..tim.clone() });
            }
        }
        out.manifest.runs = out.records.len();
        Ok(out)
    }
}

/// Where a result directory is written before it is put in place, so that
/// the directory a command names holds a whole result or none: a new
/// directory beside the target (`.NAME.partial-PID` in the same parent, so
/// that renames stay on one file system), created when the staging begins
/// (before a sweep runs, so that an unwritable `--out` fails first), filled
/// with the manifest last, then renamed into place. A previous result in
/// the target is moved aside (`.NAME.previous-PID`) for the instant of the
/// swap and removed after it. A staging that is dropped without
/// [`Staging::commit`] (an error, or a panic) removes its directory; one
/// killed by a signal leaves it beside the target, where nothing reads it.
///
/// ```
/// use ladder::bench::records::{Manifest, Results, Staging};
/// let dir = std::env::temp_dir().join(format!("ladder-staging-doc-{}", std::process::id()));
/// let r = Results {
///     manifest: Manifest { sweep: "doc".into(), runs: 0, shard: "1/1".into(), fingerprint: None },
///     records: vec![], timings: vec![],
/// };
/// let files = Staging::new(&dir).unwrap().commit(&r).unwrap();
/// assert!(files.iter().any(|f| f.ends_with("manifest.json")));
/// assert_eq!(Results::read(&dir).unwrap().manifest.sweep, "doc");
/// std::fs::remove_dir_all(&dir).unwrap();
/// ```
#[derive(Debug)]
pub struct Staging {
    target: PathBuf,
    partial: PathBuf,
    done: bool,
}

impl Staging {
    /// Begins writing the result directory `target`.
    pub fn new(target: &Path) -> Result<Staging, MergeError> {
        let io =
            |file: &Path, e: std::io::Error| MergeError::File(FileError::file(file, e.to_string()));
        if target.exists() && !target.is_dir() {
            return Err(MergeError::File(FileError::file(
                target,
                "exists and is not a directory; expected a directory for the results",
            )));
        }
        let name = target
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .ok_or_else(|| {
                MergeError::File(FileError::file(
                    target,
                    "expected a directory name, not a root",
                ))
            })?;
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| io(&parent, e))?;
        let partial = parent.join(format!(".{name}.partial-{}", std::process::id()));
        if partial.exists() {
            std::fs::remove_dir_all(&partial).map_err(|e| io(&partial, e))?;
        }
        std::fs::create_dir(&partial).map_err(|e| {
            MergeError::File(FileError::file(
                target,
                format!(
                    "cannot write the results there: {e} (creating {})",
                    partial.display()
                ),
            ))
        })?;
        Ok(Staging {
            target: target.to_path_buf(),
            partial,
            done: false,
        })
    }

    /// Writes `results` (manifest last) and puts the directory in place;
    /// returns the paths of the files in the target.
    pub fn commit(self, results: &Results) -> Result<Vec<PathBuf>, MergeError> {
        self.commit_with(results, Vec::new())
    }

    /// [`Staging::commit`] with `extra` files (`(relative path, text)`,
    /// e.g. [`super::ompl::logs`]) written before the manifest, in
    /// subdirectories as their paths say.
    pub fn commit_with(
        mut self,
        results: &Results,
        extra: Vec<(String, String)>,
    ) -> Result<Vec<PathBuf>, MergeError> {
        let io =
            |file: &Path, e: std::io::Error| MergeError::File(FileError::file(file, e.to_string()));
        // For the kill test (tests/cli_commands.rs): a pause before each file.
        let pause = std::env::var("LADDER_TEST_WRITE_PAUSE_MS")
            .ok()
            .and_then(|v| v.parse::<u64>().ok());
        let mut names = Vec::new();
        let mut files = results.files();
        let manifest = files.pop().expect("the manifest is last");
        files.extend(extra);
        files.push(manifest);
        for (name, text) in files {
            if let Some(ms) = pause {
                std::thread::sleep(std::time::Duration::from_millis(ms));
            }
            let p = self.partial.join(&name);
            if let Some(dir) = p.parent() {
                std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
            }
            std::fs::write(&p, text).map_err(|e| io(&p, e))?;
            names.push(name);
        }
        let aside = self.partial.with_file_name(format!(
            ".{}.previous-{}",
            self.target
                .file_name()
                .map(|n| n.to_string_lossy())
                .unwrap_or_default(),
            std::process::id()
        ));
        let had_previous = self.target.exists();
        if had_previous {
            std::fs::rename(&self.target, &aside).map_err(|e| io(&self.target, e))?;
        }
        if let Err(e) = std::fs::rename(&self.partial, &self.target) {
            if had_previous {
                // Put the previous result back; the new one stays aside.
                let _ = std::fs::rename(&aside, &self.target);
            }
            return Err(io(&self.target, e));
        }
        self.done = true;
        if had_previous {
            std::fs::remove_dir_all(&aside).map_err(|e| io(&aside, e))?;
        }
        Ok(names.into_iter().map(|n| self.target.join(n)).collect())
    }
}

impl Drop for Staging {
    fn drop(&mut self) {
        if !self.done {
            let _ = std::fs::remove_dir_all(&self.partial);
        }
    }
}
