//! A sweep: scenarios x policy pairs x budgets x seeds, its jobs in a fixed
//! order, shards, and running them in parallel.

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
    /// Step limit (default: each scenario's, or [`DEFAULT_STEP_LIMIT`]).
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

impl Sweep {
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
