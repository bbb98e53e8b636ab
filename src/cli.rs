//! The command line of the `ladder` binary: argument structs (clap) and their
//! validation into configurations that tests can build without a process.
//!
//! Exit codes: 0 on success, 2 on bad input (clap's own errors included),
//! 1 when `reproduce` finds a claim that does not hold.

use crate::experiments::{alg1_pair, alg2_pair};
use crate::model::{ModelError, require_non_negative, require_positive};
use crate::policy::alg3::RobotType;
use crate::policy::{Alg1Params, Policy};
use crate::render::{MotionFigure, motion_svg};
use crate::scenario::Fig2;
use crate::sim::{Perturbation, RunSummary, SimConfig, Trace, simulate};
use crate::study::{StudyParams, corner_run};
use clap::{Args, Parser, Subcommand, ValueEnum};
use serde::Serialize;
use std::path::PathBuf;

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
    /// Run one pair of policies on one instance of the paper's Fig. 2, or
    /// one ALG3 pair through the corridor's corner (paper Sec. 4).
    ///
    /// Examples: ladder run --alpha 30 --length 200 --k 3 --policy alg1 --svg run.svg
    ///           ladder run --scenario corridor --ladder 460 --front out-high-low-high --rear out-low-low-nonlinear
    Run(RunArgs),
    /// Run a planner on every row of a Moving AI scenario file.
    ///
    /// Example: ladder grid arena.map arena.map.scen --planner lss-lrta --lookahead 16 --json
    Grid(crate::grid::GridArgs),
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

/// The policies `ladder run` offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PolicyName {
    /// ALG1: both robots know both speeds (paper Sec. 3.1).
    Alg1,
    /// ALG2: each robot uses an estimate k* of the speed ratio (paper Sec. 3.1).
    Alg2,
}

/// The instances `ladder run` offers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ScenarioName {
    /// An obstacle-free instance of Fig. 2 (paper Sec. 3): --alpha, --length, --k, --policy.
    Fig2,
    /// The corridor with a 90-degree corner (paper Sec. 4), width 200: --front, --rear, --ladder; ALG3.
    Corridor,
}

/// Arguments of `ladder run`.
#[derive(Debug, Clone, Args)]
pub struct RunArgs {
    /// The instance: fig2 (paper Sec. 3) or corridor (paper Sec. 4).
    #[arg(long, value_enum, default_value_t = ScenarioName::Fig2)]
    pub scenario: ScenarioName,
    /// Corridor: the front robot's type, path-speed-adherence-reaction, e.g. out-high-low-nonlinear.
    #[arg(long, value_name = "TYPE")]
    pub front: Option<RobotType>,
    /// Corridor: the rear robot's type, e.g. out-low-low-nonlinear.
    #[arg(long, value_name = "TYPE")]
    pub rear: Option<RobotType>,
    /// Angle alpha of the ladder with the straight path at the start, degrees in [0, 180].
    #[arg(long, default_value_t = 30.0, allow_negative_numbers = true)]
    pub alpha: f64,
    /// Length L of robot A's straight path.
    #[arg(long, default_value_t = 200.0, allow_negative_numbers = true)]
    pub length: f64,
    /// Speed ratio k = v_B / v_A (robot A has speed 1).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true)]
    pub k: f64,
    /// Ladder length l (the corridor study uses 400..490).
    #[arg(long, default_value_t = 100.0, allow_negative_numbers = true)]
    pub ladder: f64,
    /// The policy both robots run.
    #[arg(long, value_enum, default_value_t = PolicyName::Alg1)]
    pub policy: PolicyName,
    /// ALG2's estimate k* of the speed ratio (default: the true k).
    #[arg(long, allow_negative_numbers = true)]
    pub estimate: Option<f64>,
    /// ALG1's exponent c1.
    #[arg(long, default_value_t = 3.0, allow_negative_numbers = true)]
    pub c1: f64,
    /// ALG1's rotation gain c2 (per radian).
    #[arg(long, default_value_t = 0.5, allow_negative_numbers = true)]
    pub c2: f64,
    /// ALG1's offset gain s.
    #[arg(long, default_value_t = 0.1, allow_negative_numbers = true)]
    pub s: f64,
    /// Stop after this many steps.
    #[arg(long, default_value_t = 100_000)]
    pub step_limit: u64,
    /// Radius of uniform additive velocity noise (0 = off).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub noise: f64,
    /// Largest fraction of a step lost to slip, in [0, 1] (0 = off).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub slip: f64,
    /// Seed of the perturbations.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Print the result as a JSON object.
    #[arg(long)]
    pub json: bool,
    /// Draw the motion into this SVG file.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// A validated `ladder run`.
#[derive(Debug, Clone, PartialEq)]
pub struct RunConfig {
    /// The instance.
    pub instance: Fig2,
    /// The policy.
    pub policy: PolicyName,
    /// ALG2's estimate of k.
    pub estimate: f64,
    /// ALG1's constants.
    pub params: Alg1Params,
    /// The simulator's settings.
    pub sim: SimConfig,
    /// For `--scenario corridor`: the front and rear robot types; the
    /// ladder length is `instance.ladder`, the step limit `sim.step_limit`.
    pub corridor: Option<[RobotType; 2]>,
}

fn flag(e: ModelError) -> ModelError {
    match e {
        ModelError::Invalid {
            field,
            expected,
            value,
        } => ModelError::Invalid {
            field: format!("--{}", field.to_lowercase().replace(' ', "-")),
            expected,
            value,
        },
    }
}

impl RunArgs {
    /// Validates the flags; errors name the flag and what was expected.
    ///
    /// ```
    /// use clap::Parser;
    /// use ladder::cli::{Cli, Command};
    /// let cli = Cli::parse_from(["ladder", "run", "--k", "-2"]);
    /// let Command::Run(args) = cli.command else { unreachable!() };
    /// let err = args.validate().unwrap_err();
    /// assert_eq!(err.to_string(), "--k: expected a finite number > 0, got -2");
    /// ```
    pub fn validate(&self) -> Result<RunConfig, ModelError> {
        let corridor = match self.scenario {
            ScenarioName::Fig2 => None,
            ScenarioName::Corridor => {
                let missing = |flag: &str| ModelError::Invalid {
                    field: format!("--{flag}"),
                    expected: "a robot type like out-high-low-nonlinear with --scenario corridor",
                    value: f64::NAN,
                };
                let front = self.front.ok_or_else(|| missing("front"))?;
                let rear = self.rear.ok_or_else(|| missing("rear"))?;
                Some([front, rear])
            }
        };
        let instance = Fig2 {
            alpha_deg: self.alpha,
            length: self.length,
            k: self.k,
            ladder: self.ladder,
        };
        instance.validate().map_err(flag)?;
        let estimate = match self.estimate {
            Some(e) => require_positive("--estimate", e)?,
            None => self.k,
        };
        let params = Alg1Params {
            c1: self.c1,
            c2: self.c2,
            s: self.s,
        };
        params.validate().map_err(flag)?;
        require_non_negative("--noise", self.noise)?;
        let sim = SimConfig {
            step_limit: self.step_limit,
            perturbation: Perturbation {
                velocity_noise: self.noise,
                slip: self.slip,
                seed: self.seed,
            },
            ..SimConfig::default()
        };
        sim.validate().map_err(flag)?;
        Ok(RunConfig {
            instance,
            policy: self.policy,
            estimate,
            params,
            sim,
            corridor,
        })
    }
}

/// The result of `ladder run`, as printed with `--json`.
#[derive(Debug, Clone, Serialize)]
pub struct RunReport {
    /// `reached`, `offset`, `collision` or `step-limit`.
    pub outcome: &'static str,
    /// The outcome in words.
    pub detail: String,
    /// The finish time, if reached (corridor: the first t with both robots past the corner).
    pub finish_time: Option<u64>,
    /// The largest offset.
    pub max_offset: f64,
    /// The number of steps simulated.
    pub steps: u64,
    /// The lower bound max(L_A / v_A, L_B / v_B) (Fig. 2; `null` for the corridor).
    pub lower_bound: Option<f64>,
    /// Names of the policies of A and B.
    pub policies: [String; 2],
    /// Velocity clamps of A and B (a correct policy needs none).
    pub clamps: [u64; 2],
}

impl RunConfig {
    /// Runs the configured pair; returns the report and the trace.
    ///
    /// ```
    /// use clap::Parser;
    /// use ladder::cli::{Cli, Command};
    /// let Command::Run(args) = Cli::parse_from(["ladder", "run", "--k", "3"]).command else { unreachable!() };
    /// let (report, _) = args.validate().unwrap().execute().unwrap();
    /// assert_eq!(report.finish_time, Some(204));
    /// ```
    pub fn execute(&self) -> Result<(RunReport, Trace), crate::sim::SimError> {
        if let Some([front, rear]) = self.corridor {
            let params = StudyParams {
                step_limit: self.sim.step_limit,
                ..StudyParams::default()
            };
            let run = corner_run(&params, front, rear, self.instance.ladder)?;
            let s = &run.summary;
            return Ok((
                RunReport {
                    outcome: s.outcome.label(),
                    detail: s.outcome.to_string(),
                    finish_time: s.outcome.finish_time(),
                    max_offset: s.max_offset,
                    steps: s.steps,
                    lower_bound: None,
                    policies: [format!("ALG3({front})"), format!("ALG3({rear})")],
                    clamps: s.clamps,
                },
                run.trace,
            ));
        }
        let inst = self.instance.instance()?;
        let (summary, trace, names): (RunSummary, Trace, [String; 2]) = match self.policy {
            PolicyName::Alg1 => {
                let (mut a, mut b) = alg1_pair(&self.instance, &self.params);
                let names = [a.name(), b.name()];
                let (s, t) = simulate(&inst, &self.sim, [&mut a, &mut b])?;
                (s, t, names)
            }
            PolicyName::Alg2 => {
                let (mut a, mut b) = alg2_pair(&self.instance, &self.params, self.estimate);
                let names = [a.name(), b.name()];
                let (s, t) = simulate(&inst, &self.sim, [&mut a, &mut b])?;
                (s, t, names)
            }
        };
        Ok((
            RunReport {
                outcome: summary.outcome.label(),
                detail: summary.outcome.to_string(),
                finish_time: summary.outcome.finish_time(),
                max_offset: summary.max_offset,
                steps: summary.steps,
                lower_bound: Some(self.instance.lower_bound()),
                policies: names,
                clamps: summary.clamps,
            },
            trace,
        ))
    }

    /// The SVG picture of a run of this configuration.
    pub fn svg(&self, report: &RunReport, trace: &Trace) -> Result<String, crate::sim::SimError> {
        if let Some([front, rear]) = self.corridor {
            let params = StudyParams {
                step_limit: self.sim.step_limit,
                ..StudyParams::default()
            };
            let run = corner_run(&params, front, rear, self.instance.ladder)?;
            return Ok(crate::reproduce::corner_svg(&run));
        }
        let inst = self.instance.instance()?;
        let f = &self.instance;
        Ok(motion_svg(&MotionFigure::new(
            format!(
                "{:?}, alpha = {}, L = {}, k = {}, l = {}: {}",
                self.policy, f.alpha_deg, f.length, f.k, f.ladder, report.detail
            ),
            &inst.pair,
            trace,
            inst.goal,
        )))
    }
}
