//! `ladder bench` and `ladder bench merge`: their flags and the sweep they describe.

use clap::{Args, Subcommand};
use ladder::bench;
use std::path::PathBuf;

use super::{CliError, MAX_THREADS};

/// Arguments of `ladder bench`.
#[derive(Debug, Clone, Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct BenchArgs {
    /// `ladder bench merge DIR... --out DIR` combines the shards' results.
    #[command(subcommand)]
    pub action: Option<BenchAction>,
    /// Suites (see `ladder scenarios`) and scenarios (built-in names or
    /// files); default: the `default` suite. A suite also supplies the
    /// policies, budgets, seeds and noise that the flags do not.
    #[arg(value_name = "SUITE|SCENARIO")]
    pub items: Vec<String>,
    /// Policy pairs, comma-separated; each `A[+B]` with `NAME[:PARAMS]`
    /// (B defaults to A), e.g. `alg1,alg1+lss-lrta,rtaa:budget=8`.
    #[arg(long, value_name = "LIST")]
    pub policies: Option<String>,
    /// Search budgets to sweep, comma-separated (replace each search robot's
    /// budget); each from 1 to 1000000 (`ladder::policy::spec::MAX_BUDGET`).
    #[arg(
        long,
        value_name = "LIST",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub budgets: Option<Vec<u64>>,
    /// Seeds 0..N of the velocity noise.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub seeds: Option<u64>,
    /// Radius of uniform velocity noise in every run.
    #[arg(long, allow_negative_numbers = true)]
    pub noise: Option<f64>,
    /// Step limit of every run (default: each scenario's).
    #[arg(long, allow_negative_numbers = true)]
    pub step_limit: Option<u64>,
    /// Worker threads (default: the number of cores). Results do not depend on it.
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub threads: Option<usize>,
    /// Run only the slice I of N (1-based): runs i with i mod N = I - 1.
    /// `env` reads I and N from a Slurm job array (`SLURM_ARRAY_TASK_ID`,
    /// `SLURM_ARRAY_TASK_MIN`, `SLURM_ARRAY_TASK_COUNT`) or a Kubernetes
    /// Indexed Job (`JOB_COMPLETION_INDEX`, N from --shard-count); see
    /// docs/cluster.md.
    #[arg(long, value_name = "I/N|env")]
    pub shard: Option<ShardArg>,
    /// The number of shards with `--shard env` in a Kubernetes Indexed Job
    /// (its `completions`); in a Slurm array, if given, it must agree.
    #[arg(long, value_name = "N", requires = "shard")]
    pub shard_count: Option<usize>,
    /// Directory of the records, summary and plots.
    #[arg(long, value_name = "DIR", default_value = "bench-out")]
    pub out: PathBuf,
    /// Print the records as JSON lines on stdout instead of the summary.
    #[arg(long)]
    pub json: bool,
    /// `ompl` also writes OMPL's benchmark log format, one log per scenario
    /// into `--out`/ompl/ (for `ompl_benchmark_statistics` and Planner
    /// Arena; see `ladder::bench::ompl`).
    #[arg(long, value_enum, default_value_t = Format::Records)]
    pub format: Format,
}

/// What `ladder bench` and `ladder bench merge` write.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// The record files, the summary and the plots.
    Records,
    /// Those, and OMPL's benchmark logs in `ompl/`.
    Ompl,
}

impl Format {
    /// The extra files of this format for `results`.
    pub fn extra(self, results: &bench::Results) -> Vec<(String, String)> {
        match self {
            Format::Records => Vec::new(),
            Format::Ompl => bench::ompl::logs(results),
        }
    }
}

/// The value of `--shard`: a fixed slice, or the cluster's environment.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShardArg {
    /// `I/N`.
    Fixed(bench::Shard),
    /// `env`: [`bench::Shard::from_env`].
    Env,
}

impl std::str::FromStr for ShardArg {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s == "env" {
            Ok(ShardArg::Env)
        } else {
            s.parse()
                .map(ShardArg::Fixed)
                .map_err(|e| format!("{e}, or `env`"))
        }
    }
}

/// Subcommands of `ladder bench`.
#[derive(Debug, Clone, Subcommand)]
pub enum BenchAction {
    /// Merge the result directories of the shards of one sweep into the
    /// records, summary and plots of the whole sweep (the same record bytes
    /// as a run without shards).
    ///
    /// Example: ladder bench merge out/1 out/2 --out out/all
    Merge(MergeArgs),
}

/// Arguments of `ladder bench merge`.
#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// The shards' `--out` directories.
    #[arg(required = true, value_name = "DIR")]
    pub dirs: Vec<PathBuf>,
    /// Where to write the merged results.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Combine the records of different sweeps (e.g. `ladder bench` and
    /// `peers/ompl`) into one summary: runs are renumbered in the order of
    /// the directories, and the shards of one sweep are not checked.
    #[arg(long)]
    pub combine: bool,
    /// `ompl` also writes OMPL's benchmark logs of the merged sweep.
    #[arg(long, value_enum, default_value_t = Format::Records)]
    pub format: Format,
}

/// Checks the shape of `--policies`: comma-separated pairs, none empty,
/// each one policy or two joined by `+` (the policies themselves are
/// parsed by [`bench::parse_pair`]).
fn check_policy_list(list: &str) -> Result<(), CliError> {
    if list.trim().is_empty() {
        return Ok(()); // "expected at least one policy", from the sweep
    }
    for (i, p) in list.split(',').enumerate() {
        if p.trim().is_empty() {
            return Err(CliError::Usage(format!(
                "--policies: item {} of `{list}` is empty; expected comma-separated pairs A[+B]",
                i + 1
            )));
        }
        if p.split('+').any(|x| x.trim().is_empty()) {
            return Err(CliError::Usage(format!(
                "--policies: `{}` has an empty policy; expected a pair A[+B] with both named",
                p.trim()
            )));
        }
        let n = p.split('+').count();
        if n > 2 {
            return Err(CliError::Usage(format!(
                "--policies: `{}` names {n} policies; expected a pair A[+B] (robot A's policy, then robot B's)",
                p.trim()
            )));
        }
    }
    Ok(())
}

impl MergeArgs {
    /// Fails if `--out` is one of the directories to merge: the merged
    /// result would replace a shard's own (the same path, or the same
    /// directory by another name).
    pub fn check_out(&self) -> Result<(), CliError> {
        let same = |d: &PathBuf| {
            d == &self.out
                || matches!(
                    (d.canonicalize(), self.out.canonicalize()),
                    (Ok(a), Ok(b)) if a == b
                )
        };
        if let Some(d) = self.dirs.iter().find(|d| same(d)) {
            return Err(CliError::Usage(format!(
                "--out: {} is one of the directories to merge, and the merged result would replace it; give --out another directory",
                d.display()
            )));
        }
        Ok(())
    }
}

impl BenchArgs {
    /// The shard to run (`1/1` without `--shard`), from the flag or, with
    /// `--shard env`, from the environment read through `var`.
    pub fn shard(&self, var: impl Fn(&str) -> Option<String>) -> Result<bench::Shard, CliError> {
        let whole = bench::Shard { index: 1, count: 1 };
        match self.shard {
            None => Ok(whole),
            Some(ShardArg::Fixed(s)) => {
                if self.shard_count.is_some_and(|c| c != s.count) {
                    return Err(CliError::Usage(format!(
                        "--shard-count: disagrees with --shard {}/{}",
                        s.index, s.count
                    )));
                }
                Ok(s)
            }
            Some(ShardArg::Env) => bench::Shard::from_env(var, self.shard_count)
                .map_err(|e| CliError::Usage(format!("--shard env: {e}")))?
                .ok_or_else(|| {
                    CliError::Usage(
                        "--shard env: neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX is set (run it as a Slurm job array task or a Kubernetes Indexed Job, or give --shard I/N)".into(),
                    )
                }),
        }
    }

    /// Validates the items and flags into a sweep
    /// ([`bench::Sweep::from_items`], then the thread count).
    pub fn sweep(&self) -> Result<bench::Sweep, CliError> {
        super::require_step_limit(self.step_limit)?;
        let max = ladder::policy::spec::MAX_BUDGET;
        if let Some(b) = self.budgets.iter().flatten().find(|b| **b > max) {
            return Err(CliError::Usage(format!(
                "--budgets: expected integers from 1 to {max}, got {b}"
            )));
        }
        if let Some(p) = &self.policies {
            check_policy_list(p)?;
        }
        let sweep = bench::Sweep::from_items(
            &self.items,
            self.policies.as_deref(),
            self.budgets.clone(),
            self.seeds,
            self.noise,
            self.step_limit,
        )
        .map_err(|e| match e {
            bench::SweepError::File(f) => CliError::Scenario(f),
            bench::SweepError::Flag(m) => CliError::Usage(m),
        })?;
        if let Some(t) = self.threads
            && !(1..=MAX_THREADS).contains(&t)
        {
            return Err(CliError::Usage(format!(
                "--threads: expected an integer from 1 to {MAX_THREADS}, got {t}"
            )));
        }
        Ok(sweep)
    }
}
