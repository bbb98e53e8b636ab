//! The command line of the `ladder` binary: argument structs (clap) and their
//! validation into configurations that tests can build without a process.
//!
//! Exit codes: 0 on success, 2 on bad input (clap's own errors included),
//! 1 when `reproduce` finds a claim that does not hold or a run that the
//! harness's independent check rejects, or when a run
//! completes without reaching its goal and `--fail-on-failure` is given.
//! Errors go to stderr as `error: FILE:LINE: what is wrong` (or
//! `error: FILE: FIELD: ...`, `error: --FLAG: ...` where no line applies).

use clap::{Args, Parser, Subcommand};
use ladder::error::FileError;
use ladder::model::ModelError;
use std::path::PathBuf;

mod run;
mod sweep;

pub use run::*;
pub use sweep::*;

/// Distributed motion generation for two robots carrying a ladder.
#[derive(Debug, Parser)]
#[command(name = "ladder", version, about, long_about = None)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run every experiment of the paper and check its claims.
    ///
    /// Prints a table (claim id, the paper's value, ours, the tolerance,
    /// whether it holds) and exits 1 if any claim does not hold.
    ///
    /// Example: ladder reproduce --out out/
    Reproduce(ReproduceArgs),
    /// Run one pair of policies on a scenario, or on an instance of the paper's Fig. 2.
    ///
    /// The pair may mix policies (--policy for robot A, --partner for B).
    /// Prints the outcome, the finish time against the lower bounds, and the
    /// planning time per move of search robots.
    ///
    /// Examples:
    ///   ladder run scenarios/fig8.toml --policy lss-lrta --svg fig8.svg
    ///   ladder run fig8 --policy alg1 --partner rtaa:budget=64 --html fig8.html
    ///   ladder run den312d-room --policy lss-lrta:budget=32 --trace run.csv --fail-on-failure
    ///   ladder run --alpha 30 --length 200 --k 3 --policy alg1 --json
    #[command(verbatim_doc_comment)]
    Run(RunArgs),
    /// Run a sweep: scenarios x policy pairs x budgets x seeds, in parallel.
    ///
    /// Writes records.csv and records.jsonl (one record per run, the same
    /// bytes for any --threads and for merged shards), timings.csv (planning
    /// wall-clock time, not deterministic), summary.md and SVG plots into --out.
    ///
    /// Examples:
    ///   ladder bench                                  (the default suite)
    ///   ladder bench fig8 fig8-rotate --policies lss-lrta,rtaa --budgets 8,32,128
    ///   ladder bench default --shard 1/2 --out out/1   (then --shard 2/2 --out out/2)
    ///   ladder bench merge out/1 out/2 --out out/all
    #[command(verbatim_doc_comment)]
    Bench(BenchArgs),
    /// Draw a run saved with `ladder run --trace`: SVG, or an animated HTML page.
    ///
    /// Examples:
    ///   ladder render run.csv --out run.svg
    ///   ladder render run.csv --out run.html
    #[command(verbatim_doc_comment)]
    Render(RenderArgs),
    /// List the built-in scenarios and benchmark suites.
    ///
    /// Example: ladder scenarios
    Scenarios(ScenariosArgs),
    /// Run a planner on every row of a Moving AI scenario file.
    ///
    /// Example: ladder grid arena.map arena.map.scen --planner lss-lrta --lookahead 16 --json
    Grid(ladder::bench::grid::GridArgs),
    /// Replay a saved trace under the simulator's rules (speed, offset,
    /// collision, finish), e.g. a motion planned by another tool.
    ///
    /// Collisions are judged by the harness's independent check (exact
    /// disk capsules and a bisected sweep of the ladder, to 1e-9), the one
    /// that re-checks every success of `run`, `bench` and `reproduce`.
    ///
    /// Exits 0 if the trace is valid, 1 if not (naming the first offending
    /// step and what), 2 on bad input.
    ///
    /// Examples:
    ///   ladder validate run.csv
    ///   ladder validate plan.csv --scenario fig8 --substeps 64 --json
    #[command(verbatim_doc_comment)]
    Validate(ladder::output::validate::ValidateArgs),
    /// Print a shell completion script for `ladder` on stdout.
    ///
    /// Examples:
    ///   ladder completions bash > ~/.local/share/bash-completion/completions/ladder
    ///   ladder completions zsh > ~/.zfunc/_ladder
    ///   ladder completions fish > ~/.config/fish/completions/ladder.fish
    #[command(verbatim_doc_comment)]
    Completions(CompletionsArgs),
    /// Print a manual page (roff, section 1) on stdout: `ladder`'s, or a
    /// command's (`ladder-run(1)`, ...).
    ///
    /// Examples:
    ///   ladder man > ladder.1 && man ./ladder.1
    ///   for c in reproduce run bench render scenarios grid validate completions; do ladder man $c > ladder-$c.1; done
    #[command(verbatim_doc_comment)]
    Man(ManArgs),
}

/// Arguments of `ladder man`.
#[derive(Debug, Args)]
pub struct ManArgs {
    /// A command whose page to print (default: the page of `ladder`).
    #[arg(value_name = "COMMAND")]
    pub command: Option<String>,
}

/// Arguments of `ladder completions`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

/// Arguments of `ladder reproduce`.
#[derive(Debug, Args)]
pub struct ReproduceArgs {
    /// Also write CSV tables and SVG figures into this directory.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Print the claims as a JSON array instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Only these parts, comma-separated: `sec3` (ALG1/ALG2), `sec4` (the
    /// ALG3 study), `search` (search against the vector algorithms; the
    /// slow part). Default: all.
    #[arg(long, value_name = "LIST")]
    pub sections: Option<String>,
}

/// Bad input to a command: every message names the flag, or the file and
/// the line or field.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    /// A flag's value.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// A scenario file.
    #[error(transparent)]
    Scenario(#[from] FileError),
    /// A flag or field that is not a number.
    #[error("{0}")]
    Usage(String),
}

/// Fails unless `v <= max`, naming the flag.
fn require_at_most(flag: &str, v: f64, max: f64) -> Result<(), CliError> {
    if v <= max {
        Ok(())
    } else {
        Err(CliError::Usage(format!(
            "{flag}: expected at most {max:e}, got {v:e}"
        )))
    }
}

/// Fails on a step limit of 0 (a run must be allowed at least one step),
/// naming the flag, as a scenario file's `run.step_limit = 0` is refused.
fn require_step_limit(limit: Option<u64>) -> Result<(), CliError> {
    if limit == Some(0) {
        Err(CliError::Usage(
            "--step-limit: expected an integer >= 1 (the number of unit steps a run may take), got 0"
                .into(),
        ))
    } else {
        Ok(())
    }
}

pub use ladder::bench::MAX_THREADS;

/// Arguments of `ladder render`.
#[derive(Debug, Clone, Args)]
pub struct RenderArgs {
    /// A run saved with `ladder run --trace FILE.csv`.
    #[arg(value_name = "TRACE")]
    pub trace: PathBuf,
    /// Output file: `.svg` draws the motion, `.html` animates it; any other
    /// extension is refused (default: TRACE with the extension `.svg`).
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
}

/// Arguments of `ladder scenarios`.
#[derive(Debug, Clone, Args)]
pub struct ScenariosArgs {
    /// Print the list as JSON.
    #[arg(long)]
    pub json: bool,
    /// Instead of the list, print this scenario (a file, a built-in name or
    /// `corridor-L`) as the JSON of its instance, as the simulator sees it:
    /// `{"name", "instance", "finish_region"}`, the instance in the format of
    /// a trace's header.
    #[arg(long, value_name = "SCENARIO")]
    pub instance: Option<String>,
}
