//! A sweep: scenarios x policy pairs x budgets x seeds, its jobs in a fixed
//! order, shards, and running them in parallel.

use crate::error::FileError;
use crate::policy::spec::PolicySpec;
use crate::scenario::file::Scenario;
use crate::sim::{Perturbation, SimError};
use rayon::prelude::*;

use super::faults::FaultCase;
use super::records::{Manifest, Record, Results, Timing};
use super::run::{run_pair, sim_config};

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
    /// The fault case, in a sweep with faults.
    pub fault: Option<FaultCase>,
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
    /// Step limit (default: each scenario's, or [`DEFAULT_STEP_LIMIT`](super::DEFAULT_STEP_LIMIT)).
    pub step_limit: Option<u64>,
    /// Fault cases, each run for every seed (empty: no faults, the runs
    /// and records of a sweep without them).
    pub faults: Vec<FaultCase>,
    /// (scenario name, pair `A+B`) combinations not run, e.g. ALG3 outside
    /// the corridor in the fault study (empty: the whole product).
    pub skip: Vec<(String, String)>,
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

/// The most worker threads a sweep takes (`ladder bench --threads`,
/// `ladder_py.bench(threads=...)`; default limit: `256`): more threads than
/// that only add memory and scheduling on any machine this runs on (each
/// run is single-threaded).
pub const MAX_THREADS: usize = 256;

/// Bad input to [`Sweep::from_items`].
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// A scenario file, or a scenario's field.
    #[error(transparent)]
    File(#[from] FileError),
    /// An item or a flag (the message names it).
    #[error("{0}")]
    Flag(String),
}

impl Shard {
    /// The shard of this process in a cluster job array, read from its
    /// environment through `var` (pass `|k| std::env::var(k).ok()`):
    ///
    /// - a **Slurm job array** (`sbatch --array=A-B`): the index is
    ///   `SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN + 1` and the count
    ///   `SLURM_ARRAY_TASK_COUNT`; the array must be contiguous (a
    ///   `SLURM_ARRAY_TASK_STEP` other than 1 is refused), `count`, if
    ///   given, must agree;
    /// - a **Kubernetes Indexed Job**: the index is one more than
    ///   `JOB_COMPLETION_INDEX`, the count is `count` (the Job's
    ///   `completions`, which Kubernetes does not put in the environment).
    ///
    /// `Ok(None)` when neither is set; an error names the variable and what
    /// was expected.
    ///
    /// ```
    /// use ladder::bench::Shard;
    /// let slurm = |k: &str| match k {
    ///     "SLURM_ARRAY_TASK_ID" => Some("3".to_string()),
    ///     "SLURM_ARRAY_TASK_MIN" => Some("0".to_string()),
    ///     "SLURM_ARRAY_TASK_COUNT" => Some("4".to_string()),
    ///     _ => None,
    /// };
    /// assert_eq!(Shard::from_env(slurm, None), Ok(Some(Shard { index: 4, count: 4 })));
    /// let k8s = |k: &str| (k == "JOB_COMPLETION_INDEX").then(|| "0".to_string());
    /// assert_eq!(Shard::from_env(k8s, Some(10)), Ok(Some(Shard { index: 1, count: 10 })));
    /// assert!(Shard::from_env(k8s, None).is_err()); // the count is missing
    /// assert_eq!(Shard::from_env(|_| None, None), Ok(None));
    /// ```
    pub fn from_env(
        var: impl Fn(&str) -> Option<String>,
        count: Option<usize>,
    ) -> Result<Option<Shard>, String> {
        let int = |k: &str| -> Result<Option<usize>, String> {
            var(k)
                .map(|v| {
                    v.trim()
                        .parse::<usize>()
                        .map_err(|_| format!("{k}: expected a non-negative integer, got `{v}`"))
                })
                .transpose()
        };
        let checked = |index: usize, count: usize, from: &str| {
            if (1..=count).contains(&index) {
                Ok(Some(Shard { index, count }))
            } else {
                Err(format!(
                    "{from}: shard {index} of {count} (expected 1 <= index <= count)"
                ))
            }
        };
        if let Some(id) = int("SLURM_ARRAY_TASK_ID")? {
            let n = int("SLURM_ARRAY_TASK_COUNT")?.ok_or(
                "SLURM_ARRAY_TASK_COUNT: not set (SLURM_ARRAY_TASK_ID is: a Slurm job array sets both)",
            )?;
            let min = int("SLURM_ARRAY_TASK_MIN")?.unwrap_or(0);
            if let Some(step) = int("SLURM_ARRAY_TASK_STEP")?
                && step != 1
            {
                return Err(format!(
                    "SLURM_ARRAY_TASK_STEP: expected 1 (a contiguous --array=A-B), got {step}"
                ));
            }
            if let Some(c) = count
                && c != n
            {
                return Err(format!(
                    "--shard-count {c} disagrees with SLURM_ARRAY_TASK_COUNT {n}"
                ));
            }
            let index = id.checked_sub(min).ok_or(format!(
                "SLURM_ARRAY_TASK_ID {id} is below SLURM_ARRAY_TASK_MIN {min}"
            ))? + 1;
            return checked(index, n, "SLURM_ARRAY_TASK_ID");
        }
        if let Some(i) = int("JOB_COMPLETION_INDEX")? {
            let n = count.ok_or(
                "JOB_COMPLETION_INDEX is set: give the Job's completions as --shard-count N",
            )?;
            return checked(i + 1, n, "JOB_COMPLETION_INDEX");
        }
        Ok(None)
    }
}

impl Sweep {
    /// The sweep of `ladder bench ITEMS... [--policies P] [--budgets B]
    /// [--seeds N] [--noise R] [--step-limit S]`: `items` are suites (see
    /// [`SUITES`](super::SUITES)) and scenarios (built-in names, `corridor-L`
    /// or files), none meaning the `default` suite; a suite supplies the
    /// policies, budgets, seeds and noise that are `None`. Errors name the
    /// file or the flag and what was expected; a scenario whose goal no
    /// motion reaches, and a scenario name given twice, are errors.
    ///
    /// ```
    /// use ladder::bench::Sweep;
    /// let s = Sweep::from_items(&["fig8".into()], Some("alg1,lss-lrta"), Some(vec![4, 16]), Some(2), None, None).unwrap();
    /// assert_eq!(s.jobs().len(), 2 + 2 * 2); // alg1 has no budget to sweep
    /// assert!(Sweep::from_items(&["nosuchsuite".into()], None, None, None, None, None).is_err());
    /// ```
    pub fn from_items(
        items: &[String],
        policies: Option<&str>,
        budgets: Option<Vec<u64>>,
        seeds: Option<u64>,
        noise: Option<f64>,
        step_limit: Option<u64>,
    ) -> Result<Sweep, SweepError> {
        let items = if items.is_empty() {
            vec!["default".to_string()]
        } else {
            items.to_vec()
        };
        let mut scenarios = Vec::new();
        let mut suite: Option<&super::Suite> = None;
        for item in &items {
            if let Some(s) = super::SUITES.iter().find(|s| s.name == item) {
                suite = suite.or(Some(s));
                for n in s.scenarios {
                    scenarios.push(crate::scenario::file::resolve(n)?);
                }
            } else if std::path::Path::new(item).exists()
                || item.contains(['/', '\\'])
                || item.ends_with(".toml")
                || item.ends_with(".json")
                || crate::scenario::file::named(item).is_ok()
            {
                scenarios.push(crate::scenario::file::resolve(item)?);
            } else {
                let suites: Vec<&str> = super::SUITES.iter().map(|s| s.name).collect();
                return Err(SweepError::Flag(format!(
                    "`{item}`: not a suite, a built-in scenario or a file; suites: {}; scenarios: {}, corridor-L, or a path to a scenario file",
                    suites.join(", "),
                    crate::scenario::file::builtin_names()
                )));
            }
        }
        let mut seen = std::collections::BTreeSet::new();
        for s in &scenarios {
            super::check_reachable(s, &super::sim_config(s, step_limit, Default::default()))?;
            if !seen.insert(s.name.clone()) {
                return Err(SweepError::Flag(format!(
                    "scenario name `{}` given twice ({}): the summary's rows are keyed by name; give each scenario once, or rename one (its `name` field)",
                    s.name,
                    s.source.display()
                )));
            }
        }
        let policies_text = match (policies, suite) {
            (Some(p), _) => p.to_string(),
            (None, Some(s)) => s.policies.join(","),
            (None, None) => "alg1,lss-lrta".into(),
        };
        let mut policies = Vec::new();
        for p in policies_text.split(',').filter(|p| !p.trim().is_empty()) {
            policies.push(
                super::parse_pair(p.trim())
                    .map_err(|e| SweepError::Flag(format!("--policies: {e}")))?,
            );
        }
        if policies.is_empty() {
            return Err(SweepError::Flag(
                "--policies: expected at least one policy".into(),
            ));
        }
        let budgets = match (budgets, suite) {
            (Some(b), _) => b,
            (None, Some(s)) => s.budgets.to_vec(),
            (None, None) => Vec::new(),
        };
        if budgets.contains(&0) {
            return Err(SweepError::Flag(
                "--budgets: expected integers > 0, got 0".into(),
            ));
        }
        let seeds = seeds.or(suite.map(|s| s.seeds)).unwrap_or(1);
        if seeds == 0 {
            return Err(SweepError::Flag(
                "--seeds: expected an integer > 0, got 0".into(),
            ));
        }
        let noise = noise.or(suite.map(|s| s.noise)).unwrap_or(0.0);
        crate::model::require_non_negative("--noise", noise)
            .map_err(|e| SweepError::Flag(e.to_string()))?;
        Ok(Sweep {
            scenarios,
            policies,
            budgets,
            seeds,
            noise,
            step_limit,
            faults: if suite.is_some_and(|s| s.faults) {
                super::faults::FaultCase::study()
            } else {
                Vec::new()
            },
            skip: suite
                .map(|s| {
                    s.skip
                        .iter()
                        .map(|(a, b)| (a.to_string(), b.to_string()))
                        .collect()
                })
                .unwrap_or_default(),
        })
    }

    /// Every run, in the sweep's order.
    pub fn jobs(&self) -> Vec<Job> {
        let mut out = Vec::new();
        let cases: Vec<Option<FaultCase>> = if self.faults.is_empty() {
            vec![None]
        } else {
            self.faults.iter().copied().map(Some).collect()
        };
        for (si, scn) in self.scenarios.iter().enumerate() {
            for pair in &self.policies {
                let name = format!("{}+{}", pair[0], pair[1]);
                if self.skip.iter().any(|(s, p)| *s == scn.name && *p == name) {
                    continue;
                }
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
                    for fault in &cases {
                        for seed in 0..self.seeds.max(1) {
                            out.push(Job {
                                index: out.len(),
                                scenario: si,
                                policies: policies.clone(),
                                budget,
                                seed,
                                fault: *fault,
                            });
                        }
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
        let mut text = format!(
            "scenarios={} policies={} budgets={:?} seeds={} noise={} step_limit={:?}",
            scen.join(","),
            pol.join(","),
            self.budgets,
            self.seeds,
            self.noise,
            self.step_limit
        );
        if !self.faults.is_empty() {
            let f: Vec<String> = self
                .faults
                .iter()
                .map(|c| format!("{}:{}", c.kind.name(), c.level))
                .collect();
            text.push_str(&format!(" faults={}", f.join(",")));
        }
        if !self.skip.is_empty() {
            let s: Vec<String> = self.skip.iter().map(|(s, p)| format!("{s}/{p}")).collect();
            text.push_str(&format!(" skip={}", s.join(",")));
        }
        text
    }

    /// Runs one job.
    pub fn run_job(&self, job: &Job) -> Result<(Record, Timing), SimError> {
        let scn = &self.scenarios[job.scenario];
        let pert = Perturbation {
            velocity_noise: self.noise,
            slip: 0.0,
            seed: job.seed,
        };
        let mut sim = sim_config(scn, self.step_limit, pert);
        if let Some(case) = job.fault {
            sim.faults = case.faults(job.seed);
        }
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
            fault: job.fault.map(|c| c.kind.name().to_string()),
            fault_level: job.fault.map(|c| c.level),
            deterministic: r.deterministic(),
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
                fingerprint: Some(self.fingerprint()),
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

    /// [`Manifest::fingerprint`]: a hash of the description, every
    /// scenario's instance, finish region and run defaults, the policy
    /// specs and the program's version.
    pub fn fingerprint(&self) -> String {
        let mut text = format!(
            "ladder {}\n{}\n",
            env!("CARGO_PKG_VERSION"),
            self.description()
        );
        for s in &self.scenarios {
            text.push_str(&serde_json::to_string(&s.instance).expect("an instance serializes"));
            text.push_str(&format!("\n{:?}\n{:?}\n", s.finish_region, s.run));
        }
        super::records::fnv1a_hex(text.as_bytes())
    }

    /// The number of jobs in `shard`.
    pub fn shard_len(&self, shard: Shard) -> usize {
        self.jobs()
            .iter()
            .filter(|j| j.index % shard.count == shard.index - 1)
            .count()
    }
}
