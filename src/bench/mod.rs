//! The benchmark harness: one run of a policy pair on a scenario, and sweeps
//! (scenarios x policy pairs x budgets x seeds) run in parallel, with records,
//! a Markdown summary and plots.
//!
//! # Determinism and shards
//!
//! A sweep is enumerated in a fixed order (scenario, policy pair, budget,
//! seed) and each run gets its index in that order. Every run is a pure
//! function of its index: the simulator's perturbations are seeded by the
//! run's seed, and the search robots use expansion budgets, not deadlines.
//! Results are collected in index order whatever the number of threads, so
//! `records.csv` and `records.jsonl` are the same bytes for any `--threads`.
//! `--shard I/N` runs the indices `i` with `i mod N = I - 1`; merging shards
//! sorts their records by index and writes them exactly as a whole run does.
//!
//! Planning times are measured wall-clock and differ from run to run, so they
//! are kept out of the record files: they go to `timings.csv` (and into the
//! summary and the planning-time plot), which are not compared byte for byte.

pub mod grid;

use crate::error::FileError;
use crate::model::Side;
use crate::output::render::{LineChart, Series, line_chart_svg};
use crate::policy::spec::PolicySpec;
use crate::policy::{PlanningSummary, Policy};
use crate::scenario::file::Scenario;
use crate::search::{HeuristicParams, PairBound};
use crate::sim::{Instance, Observer, Perturbation, RunSummary, SimConfig, SimError, run};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The step limit of a run when neither the command nor the scenario gives one (default: `100000`).
pub const DEFAULT_STEP_LIMIT: u64 = 100_000;

/// The result of one run, with what is needed for reports.
#[derive(Debug, Clone)]
pub struct RunRecord {
    /// The simulator's summary.
    pub summary: RunSummary,
    /// The policies' names, A first.
    pub names: [String; 2],
    /// Planning statistics of the search robots.
    pub planning: [Option<PlanningSummary>; 2],
    /// Mean expansions per planning move over both robots (`None` without search).
    pub expansions_per_move: Option<f64>,
    /// Mean planning milliseconds per move over both robots (`None` without search).
    pub ms_per_move: Option<f64>,
    /// The straight-line bound max(|g_i - s_i| / v_i); `None` for a
    /// scenario that finishes in a region.
    pub lower_bound: Option<f64>,
    /// The workspace-aware pair bound ([`PairBound`]); `None` for a
    /// scenario that finishes in a region (the bound is to the goals).
    pub pair_bound: Option<f64>,
}

impl RunRecord {
    /// Finish time over the pair bound, for a reached run.
    pub fn ratio(&self) -> Option<f64> {
        let t = self.summary.outcome.finish_time()? as f64;
        let b = self.pair_bound?;
        (b > 0.0).then(|| t / b)
    }
}

/// The simulator settings of a scenario run.
pub fn sim_config(
    scn: &Scenario,
    step_limit: Option<u64>,
    perturbation: Perturbation,
) -> SimConfig {
    SimConfig {
        step_limit: step_limit
            .or(scn.run.step_limit)
            .unwrap_or(DEFAULT_STEP_LIMIT),
        perturbation,
        finish_region: scn.finish_region,
        ..SimConfig::default()
    }
}

/// Runs `specs` (A's first) on `scn`, pushing every step to `observer`.
pub fn run_pair(
    scn: &Scenario,
    specs: &[PolicySpec; 2],
    sim: &SimConfig,
    observer: &mut dyn Observer,
) -> Result<RunRecord, SimError> {
    let inst = &scn.instance;
    let mut a = specs[0].build(inst, Side::A);
    let mut b = specs[1].build(inst, Side::B);
    let names = [a.name(), b.name()];
    let summary = run(inst, sim, [&mut a, &mut b], observer)?;
    let robots: [&dyn Policy; 2] = [&a, &b];
    let planning = robots.map(|p| p.planning_stats().map(|s| s.summary()));
    let (mut moves, mut expansions, mut millis) = (0usize, 0u64, 0.0);
    for p in robots {
        if let Some(s) = p.planning_stats() {
            moves += s.moves();
            expansions += s.expansions().iter().sum::<u64>();
            millis += s.millis().iter().sum::<f64>();
        }
    }
    let searched = planning.iter().any(Option::is_some);
    let per = |x: f64| (searched && moves > 0).then(|| x / moves as f64);
    let (lower_bound, pair_bound) = bounds(inst, sim);
    Ok(RunRecord {
        summary,
        names,
        planning,
        expansions_per_move: per(expansions as f64),
        ms_per_move: per(millis),
        lower_bound,
        pair_bound,
    })
}

/// The bounds a record holds for a run of `inst` under `sim`: the
/// straight-line bound max(|g_i - s_i| / v_i) and the workspace-aware
/// [`PairBound`], both `None` when `sim` finishes in a region (the bounds
/// are to the goals). `ladder validate` reports the same for a saved trace.
///
/// ```
/// use ladder::bench::bounds;
/// let fig8 = ladder::scenario::file::named("fig8").unwrap().instance;
/// let (straight, pair) = bounds(&fig8, &ladder::sim::SimConfig::default());
/// assert_eq!(straight, Some(400.0));
/// assert!(pair.unwrap() >= 400.0 - 0.1);
/// ```
pub fn bounds(inst: &Instance, sim: &SimConfig) -> (Option<f64>, Option<f64>) {
    let lower_bound = sim.finish_region.is_none().then(|| {
        (0..2)
            .map(|i| (inst.goal.pos[i] - inst.start.pos[i]).norm() / inst.pair.robots[i].max_speed)
            .fold(0.0, f64::max)
    });
    let pair_bound = sim.finish_region.is_none().then(|| {
        PairBound::new(
            &inst.pair,
            &inst.world,
            &inst.goal,
            sim.finish_tolerance,
            HeuristicParams::default().field_cell,
            &inst.start.pos,
        )
        .estimate(&inst.start)
    });
    (lower_bound, pair_bound)
}

/// Policy A, policy B and budget: one configuration of a sweep.
type PairKey = (String, String, Option<u64>);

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
}

/// The wall-clock planning time of a run (not deterministic).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Timing {
    /// Index of the run.
    pub run: usize,
    /// Mean planning milliseconds per move (both robots).
    pub ms_per_move: Option<f64>,
}

/// One run of a sweep, before it is run.
#[derive(Debug, Clone)]
pub struct Job {
    /// Index in the sweep.
    pub index: usize,
    /// Index into [`Sweep::scenarios`].
    pub scenario: usize,
    /// The pair's policies (budget applied).
    pub policies: [PolicySpec; 2],
    /// The budget swept.
    pub budget: Option<u64>,
    /// The seed.
    pub seed: u64,
}

/// A sweep: the product of its lists.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The scenarios.
    pub scenarios: Vec<Scenario>,
    /// The policy pairs.
    pub policies: Vec<[PolicySpec; 2]>,
    /// Budgets swept for pairs with a search robot (empty: each policy's own).
    pub budgets: Vec<u64>,
    /// Seeds `0..seeds`.
    pub seeds: u64,
    /// Velocity noise radius of every run.
    pub noise: f64,
    /// Step limit (default: each scenario's, or [`DEFAULT_STEP_LIMIT`]).
    pub step_limit: Option<u64>,
}

/// A shard `I/N`: the runs `i` with `i mod N = I - 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// 1-based index.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    /// ```
    /// use ladder::bench::Shard;
    /// assert_eq!("2/3".parse::<Shard>(), Ok(Shard { index: 2, count: 3 }));
    /// assert!("0/3".parse::<Shard>().is_err() && "4/3".parse::<Shard>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let bad = || format!("expected I/N with 1 <= I <= N, got `{s}`");
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let (index, count) = (
            i.trim().parse::<usize>().map_err(|_| bad())?,
            n.trim().parse::<usize>().map_err(|_| bad())?,
        );
        if index == 0 || index > count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl Sweep {
    /// Every run, in the sweep's order.
    pub fn jobs(&self) -> Vec<Job> {
        let mut out = Vec::new();
        for (si, _) in self.scenarios.iter().enumerate() {
            for pair in &self.policies {
                let budgets: Vec<Option<u64>> =
                    if self.budgets.is_empty() || !pair.iter().any(PolicySpec::has_budget) {
                        vec![pair.iter().find_map(PolicySpec::budget)]
                    } else {
                        self.budgets.iter().map(|b| Some(*b)).collect()
                    };
                for budget in budgets {
                    let policies = match (budget, self.budgets.is_empty()) {
                        (Some(b), false) => [pair[0].with_budget(b), pair[1].with_budget(b)],
                        _ => pair.clone(),
                    };
                    for seed in 0..self.seeds.max(1) {
                        out.push(Job {
                            index: out.len(),
                            scenario: si,
                            policies: policies.clone(),
                            budget,
                            seed,
                        });
                    }
                }
            }
        }
        out
    }

    /// A one-line description that shards of the same sweep share.
    pub fn description(&self) -> String {
        let scen: Vec<&str> = self.scenarios.iter().map(|s| s.name.as_str()).collect();
        let pol: Vec<String> = self
            .policies
            .iter()
            .map(|p| format!("{}+{}", p[0], p[1]))
            .collect();
        format!(
            "scenarios={} policies={} budgets={:?} seeds={} noise={} step_limit={:?}",
            scen.join(","),
            pol.join(","),
            self.budgets,
            self.seeds,
            self.noise,
            self.step_limit
        )
    }

    /// Runs one job.
    pub fn run_job(&self, job: &Job) -> Result<(Record, Timing), SimError> {
        let scn = &self.scenarios[job.scenario];
        let pert = Perturbation {
            velocity_noise: self.noise,
            slip: 0.0,
            seed: job.seed,
        };
        let sim = sim_config(scn, self.step_limit, pert);
        let r = run_pair(scn, &job.policies, &sim, &mut crate::sim::NoObserver)?;
        let record = Record {
            run: job.index,
            scenario: scn.name.clone(),
            ladder: scn.instance.pair.ladder_length,
            policy_a: job.policies[0].to_string(),
            policy_b: job.policies[1].to_string(),
            budget: job.budget,
            seed: job.seed,
            outcome: r.summary.outcome.label().to_string(),
            finish_time: r.summary.outcome.finish_time(),
            steps: r.summary.steps,
            lower_bound: r.lower_bound,
            pair_bound: r.pair_bound,
            ratio: r.ratio(),
            max_offset: r.summary.max_offset,
            expansions_per_move: r.expansions_per_move,
        };
        Ok((
            record,
            Timing {
                run: job.index,
                ms_per_move: r.ms_per_move,
            },
        ))
    }

    /// Runs the jobs of `shard` on `threads` threads, calling `progress`
    /// after each; results in index order.
    pub fn run(
        &self,
        shard: Shard,
        threads: usize,
        progress: &(dyn Fn() + Sync),
    ) -> Result<Results, SimError> {
        let jobs: Vec<Job> = self
            .jobs()
            .into_iter()
            .filter(|j| j.index % shard.count == shard.index - 1)
            .collect();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.max(1))
            .build()
            .expect("a thread pool");
        let out: Vec<Result<(Record, Timing), SimError>> = pool.install(|| {
            jobs.par_iter()
                .map(|j| {
                    let r = self.run_job(j);
                    progress();
                    r
                })
                .collect()
        });
        let mut results = Results {
            manifest: Manifest {
                sweep: self.description(),
                runs: self.jobs().len(),
                shard: format!("{}/{}", shard.index, shard.count),
            },
            records: Vec::new(),
            timings: Vec::new(),
        };
        for r in out {
            let (rec, tim) = r?;
            results.records.push(rec);
            results.timings.push(tim);
        }
        Ok(results)
    }

    /// The number of jobs in `shard`.
    pub fn shard_len(&self, shard: Shard) -> usize {
        self.jobs()
            .iter()
            .filter(|j| j.index % shard.count == shard.index - 1)
            .count()
    }
}

/// What a sweep or shard is, written beside its records.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Manifest {
    /// The sweep's description ([`Sweep::description`]).
    pub sweep: String,
    /// Runs in the whole sweep.
    pub runs: usize,
    /// `I/N`.
    pub shard: String,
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

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

impl Results {
    /// `records.csv`.
    pub fn records_csv(&self) -> String {
        let mut out = String::from(
            "run,scenario,ladder,policy_a,policy_b,budget,seed,outcome,finish_time,steps,lower_bound,pair_bound,ratio,max_offset,expansions_per_move\n",
        );
        for r in &self.records {
            out.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                r.run,
                csv_field(&r.scenario),
                r.ladder,
                csv_field(&r.policy_a),
                csv_field(&r.policy_b),
                opt(&r.budget),
                r.seed,
                r.outcome,
                opt(&r.finish_time),
                r.steps,
                opt(&r.lower_bound),
                opt(&r.pair_bound),
                opt(&r.ratio),
                r.max_offset,
                opt(&r.expansions_per_move),
            ));
        }
        out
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
        let mut out = String::from("run,ms_per_move\n");
        for t in &self.timings {
            out.push_str(&format!("{},{}\n", t.run, opt(&t.ms_per_move)));
        }
        out
    }

    fn groups(&self) -> BTreeMap<(String, String, String, Option<u64>), Vec<usize>> {
        let mut g: BTreeMap<_, Vec<usize>> = BTreeMap::new();
        for (i, r) in self.records.iter().enumerate() {
            g.entry((
                r.scenario.clone(),
                r.policy_a.clone(),
                r.policy_b.clone(),
                r.budget,
            ))
            .or_default()
            .push(i);
        }
        g
    }

    /// `summary.md`: one row per scenario, pair and budget.
    pub fn summary_md(&self) -> String {
        let mut out = format!(
            "# Benchmark summary\n\n{} runs of {} (shard {}).\nTimes are wall-clock and vary between runs.\n\n\
| scenario | policy A | policy B | budget | runs | success | mean finish time | mean ratio | max offset | expansions/move | ms/move |\n\
|---|---|---|---|---|---|---|---|---|---|---|\n",
            self.records.len(),
            self.manifest.sweep,
            self.manifest.shard
        );
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let f = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |x| format!("{x:.d$}"));
        for ((scn, a, b, budget), idx) in self.groups() {
            let recs: Vec<&Record> = idx.iter().map(|&i| &self.records[i]).collect();
            let reached = recs.iter().filter(|r| r.finish_time.is_some()).count();
            let finish: Vec<f64> = recs
                .iter()
                .filter_map(|r| r.finish_time.map(|t| t as f64))
                .collect();
            let ratio: Vec<f64> = recs.iter().filter_map(|r| r.ratio).collect();
            let exp: Vec<f64> = recs.iter().filter_map(|r| r.expansions_per_move).collect();
            let ms: Vec<f64> = idx
                .iter()
                .filter_map(|&i| self.timings[i].ms_per_move)
                .collect();
            let max_off = recs.iter().map(|r| r.max_offset).fold(0.0, f64::max);
            out.push_str(&format!(
                "| {scn} | `{a}` | `{b}` | {} | {} | {:.0}% | {} | {} | {max_off:.3} | {} | {} |\n",
                budget.map_or("-".into(), |b| b.to_string()),
                recs.len(),
                100.0 * reached as f64 / recs.len() as f64,
                f(mean(&finish), 1),
                f(mean(&ratio), 3),
                f(mean(&exp), 1),
                f(mean(&ms), 3),
            ));
        }
        out.push_str(&self.largest_corridor_md());
        out
    }

    /// For sweeps over `corridor-L` scenarios: the largest ladder length each
    /// policy pair and budget carried around the corner (every seed reached),
    /// as a Markdown table; empty without corridor scenarios.
    pub fn largest_corridor_md(&self) -> String {
        let mut best: BTreeMap<PairKey, (f64, usize, usize)> = BTreeMap::new();
        let mut by_run: BTreeMap<(PairKey, String), (f64, bool)> = BTreeMap::new();
        for r in &self.records {
            if !r.scenario.starts_with("corridor-") {
                continue;
            }
            let e = by_run
                .entry((
                    (r.policy_a.clone(), r.policy_b.clone(), r.budget),
                    r.scenario.clone(),
                ))
                .or_insert((r.ladder, true));
            e.1 &= r.finish_time.is_some();
        }
        if by_run.is_empty() {
            return String::new();
        }
        for ((key, _), (ladder, ok)) in by_run {
            let e = best.entry(key).or_insert((f64::NAN, 0, 0));
            e.2 += 1;
            if ok {
                e.1 += 1;
                e.0 = if e.0.is_nan() {
                    ladder
                } else {
                    e.0.max(ladder)
                };
            }
        }
        let mut out = String::from(
            "\n## Largest ladder carried around the corner\n\n| policy A | policy B | budget | largest ladder reached | lengths reached |\n|---|---|---|---|---|\n",
        );
        for ((a, b, budget), (ladder, ok, all)) in best {
            out.push_str(&format!(
                "| `{a}` | `{b}` | {} | {} | {ok} of {all} |\n",
                budget.map_or("-".into(), |b| b.to_string()),
                if ladder.is_nan() {
                    "none".to_string()
                } else {
                    format!("{ladder}")
                },
            ));
        }
        out
    }

    /// The plots: (file name, SVG).
    pub fn plots(&self) -> Vec<(String, String)> {
        let mut plots = Vec::new();
        // One series per policy pair (budget stripped), averaged over the
        // scenarios: the finish time relative to each scenario's pair bound,
        // and the planning time per move.
        let pair_name = |a: &str, b: &str| {
            let (a, b) = (strip_budget(a), strip_budget(b));
            if a == b { a } else { format!("{a}+{b}") }
        };
        let mut by_budget: BTreeMap<String, BTreeMap<u64, RatiosAndTimes>> = BTreeMap::new();
        for (r, t) in self.records.iter().zip(&self.timings) {
            let Some(budget) = r.budget else { continue };
            let e = by_budget
                .entry(pair_name(&r.policy_a, &r.policy_b))
                .or_default()
                .entry(budget)
                .or_default();
            e.0.extend(r.ratio);
            e.1.extend(t.ms_per_move);
        }
        if !by_budget.is_empty() {
            let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
            let series = |k: usize| -> Vec<Series> {
                by_budget
                    .iter()
                    .map(|(n, m)| Series {
                        name: n.clone(),
                        points: m
                            .iter()
                            .filter_map(|(b, (ratio, ms))| {
                                mean(if k == 0 { ratio } else { ms }).map(|y| (*b as f64, y))
                            })
                            .collect(),
                    })
                    .collect()
            };
            plots.push((
                "finish_time_vs_budget.svg".into(),
                line_chart_svg(&LineChart {
                    title:
                        "Finish time against the search budget (reached runs, mean over scenarios)"
                            .into(),
                    x_label: "budget (expansions per move)".into(),
                    y_label: "finish time / pair bound".into(),
                    series: series(0),
                }),
            ));
            plots.push((
                "planning_ms_vs_budget.svg".into(),
                line_chart_svg(&LineChart {
                    title: "Planning time per move against the budget (mean over runs)".into(),
                    x_label: "budget (expansions per move)".into(),
                    y_label: "ms per move".into(),
                    series: series(1),
                }),
            ));
        }
        // Success rate against ladder length, one series per policy pair and budget.
        let mut by_ladder: BTreeMap<String, BTreeMap<u64, (usize, usize)>> = BTreeMap::new();
        for r in &self.records {
            let name = if r.policy_a == r.policy_b {
                r.policy_a.clone()
            } else {
                format!("{}+{}", r.policy_a, r.policy_b)
            };
            let e = by_ladder
                .entry(name)
                .or_default()
                .entry(r.ladder.to_bits())
                .or_default();
            e.0 += usize::from(r.finish_time.is_some());
            e.1 += 1;
        }
        let series: Vec<Series> = by_ladder
            .into_iter()
            .map(|(name, m)| {
                let mut points: Vec<(f64, f64)> = m
                    .into_iter()
                    .map(|(l, (ok, n))| (f64::from_bits(l), 100.0 * ok as f64 / n as f64))
                    .collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                Series { name, points }
            })
            .collect();
        plots.push((
            "success_vs_ladder.svg".into(),
            line_chart_svg(&LineChart {
                title: "Success rate against ladder length".into(),
                x_label: "ladder length l".into(),
                y_label: "reached (%)".into(),
                series,
            }),
        ));
        plots
    }

    /// Writes every file into `dir`; returns their paths.
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, MergeError> {
        let io =
            |file: &Path, e: std::io::Error| MergeError::File(FileError::file(file, e.to_string()));
        std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
        let mut files = vec![
            (
                "manifest.json".to_string(),
                serde_json::to_string_pretty(&self.manifest).expect("manifest") + "\n",
            ),
            ("records.csv".to_string(), self.records_csv()),
            ("records.jsonl".to_string(), self.records_jsonl()),
            ("timings.csv".to_string(), self.timings_csv()),
            ("summary.md".to_string(), self.summary_md()),
        ];
        files.extend(self.plots());
        let mut out = Vec::new();
        for (name, text) in files {
            let p = dir.join(name);
            std::fs::write(&p, text).map_err(|e| io(&p, e))?;
            out.push(p);
        }
        Ok(out)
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
    ///     manifest: Manifest { sweep: sweep.into(), runs: 0, shard: "1/1".into() },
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

/// Per budget: the ratios of reached runs and the planning times per move.
type RatiosAndTimes = (Vec<f64>, Vec<f64>);

/// A record's policy without its budget parameter (the series name of the
/// plots): parsed and shown without the budget where it is one of ours,
/// as recorded otherwise (the OMPL peer's records name their planners).
fn strip_budget(spec: &str) -> String {
    PolicySpec::parse(spec).map_or_else(|_| spec.to_string(), |p| p.without_budget().to_string())
}

/// A built-in suite: scenario names, policy pairs, budgets, seeds, noise.
#[derive(Debug, Clone, Copy)]
pub struct Suite {
    /// Its name.
    pub name: &'static str,
    /// One line on what it measures.
    pub about: &'static str,
    /// Built-in scenario names.
    pub scenarios: &'static [&'static str],
    /// Policy pairs, `A[+B]`.
    pub policies: &'static [&'static str],
    /// Budgets for the search robots.
    pub budgets: &'static [u64],
    /// Seeds.
    pub seeds: u64,
    /// Velocity noise.
    pub noise: f64,
}

/// The built-in suites.
pub const SUITES: &[Suite] = &[
    Suite {
        name: "default",
        about: "the paper's free-space instances, Fig. 8 and a room of den312d; ALG1, ALG2, a mixed pair and two search planners",
        scenarios: &["fig3-L200", "fig4-L200", "fig6", "fig8", "den312d-room"],
        policies: &[
            "alg1",
            "alg2:estimate=3",
            "alg1+lss-lrta",
            "lss-lrta",
            "rtaa",
        ],
        budgets: &[8, 32],
        seeds: 1,
        noise: 0.0,
    },
    Suite {
        name: "corridor",
        about: "paper Sec. 4: the corner of the corridor for ladder lengths 400 to 490 (slow: about a minute)",
        scenarios: &[
            "corridor-400",
            "corridor-430",
            "corridor-460",
            "corridor-490",
        ],
        policies: &["alg1", "lss-lrta:budget=8", "rtaa:budget=8"],
        budgets: &[],
        seeds: 1,
        noise: 0.0,
    },
    Suite {
        name: "search-vs-vector",
        about: "search against the vector algorithms: fig8, fig8-rotate, Fig. 6 and the corridor 400..520; ALG1, ALG2 and three planners at budgets 4, 16, 64 (slow: tens of minutes on 2 cores)",
        scenarios: &[
            "fig8",
            "fig8-rotate",
            "fig6",
            "corridor-400",
            "corridor-420",
            "corridor-440",
            "corridor-460",
            "corridor-480",
            "corridor-500",
            "corridor-520",
        ],
        policies: &["alg1", "alg2:estimate=3", "lss-lrta", "rtaa", "lrta"],
        budgets: &[4, 16, 64],
        seeds: 1,
        noise: 0.0,
    },
    Suite {
        name: "smoke",
        about: "a quick check: two free-space instances, ALG1 and LSS-LRTA*, two seeds with velocity noise",
        scenarios: &["fig3-L200", "fig4-L200"],
        policies: &["alg1", "lss-lrta"],
        budgets: &[4, 8],
        seeds: 2,
        noise: 0.05,
    },
];

/// Parses a policy pair `A[+B]` (B defaults to A).
///
/// ```
/// let [a, b] = ladder::bench::parse_pair("alg1+rtaa:budget=8").unwrap();
/// assert_eq!((a.to_string(), b.to_string()), ("alg1".into(), "rtaa:budget=8".into()));
/// ```
pub fn parse_pair(s: &str) -> Result<[PolicySpec; 2], crate::policy::spec::RegistryError> {
    match s.split_once('+') {
        Some((a, b)) => Ok([PolicySpec::parse(a)?, PolicySpec::parse(b)?]),
        None => {
            let a = PolicySpec::parse(s)?;
            Ok([a.clone(), a])
        }
    }
}
