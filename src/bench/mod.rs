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
//!
//! | module | what |
//! |---|---|
//! | [`run`] | the one pipeline: a pair of policies on an instance, one [`RunRecord`] out |
//! | [`sweep`] | a sweep's jobs, shards, and running them in parallel |
//! | [`records`] | the record files (`records.csv`, `records.jsonl`, `timings.csv`, the manifest): write, read, merge |
//! | [`summary`] | `summary.md` and the plots of a sweep |
//! | [`suites`] | the built-in suites and policy pairs `A[+B]` |
//! | [`ompl`] | OMPL's benchmark log format (`--format ompl`), for Planner Arena |
//! | [`faults`] | the fault study's cases (`ladder bench faults`) |
//! | [`grid`] | `ladder grid`: planners on Moving AI grid problems |

pub mod faults;
pub mod grid;
pub mod ompl;
pub mod records;
pub mod run;
pub mod suites;
pub mod summary;
pub mod sweep;

pub use records::{Manifest, MergeError, Record, Results, Staging, Timing};
pub use run::{DEFAULT_STEP_LIMIT, RunRecord, bounds, check_reachable, run_pair, sim_config};
pub use suites::{SUITES, Suite, parse_pair};
pub use sweep::{Job, MAX_THREADS, Shard, Sweep, SweepError};
