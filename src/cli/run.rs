//! `ladder run`: its flags, their validation into a [`RunConfig`], and the run.

use clap::Args;
use ladder::bench;
use ladder::error::FileError;
use ladder::model::{ModelError, require_non_negative, require_positive};
use ladder::output::render::{MotionFigure, motion_svg};
use ladder::output::trace::SavedRun;
use ladder::paper::sec4::{CornerFigure, StudyParams, corner_run};
use ladder::policy::PlanningSummary;
use ladder::policy::alg3::RobotType;
use ladder::policy::spec::PolicySpec;
use ladder::scenario::Fig2;
use ladder::scenario::file::MAX_COORDINATE;
use ladder::scenario::file::Scenario;
use ladder::sim::{Instance, Perturbation, SimConfig, Trace};
use serde::Serialize;
use std::path::PathBuf;

use super::{CliError, require_at_most};

/// The instance families of the flag form of `ladder run`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum, Serialize)]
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
    /// A scenario file (TOML, or JSON by extension) or a built-in name (see
    /// `ladder scenarios`). Without it, the Fig. 2 instance of the flags
    /// --alpha, --length, --k and --ladder is run in free space.
    #[arg(value_name = "SCENARIO", id = "scenario_file")]
    pub scenario: Option<String>,
    /// The flag form's instance: fig2 (paper Sec. 3, the default) or
    /// corridor (paper Sec. 4: an ALG3 pair of the study's robot types).
    #[arg(
        long = "scenario",
        value_enum,
        conflicts_with = "scenario_file",
        value_name = "FAMILY"
    )]
    pub family: Option<ScenarioName>,
    /// Corridor: the front robot's type, path-speed-adherence-reaction, e.g. out-high-low-nonlinear.
    #[arg(long, value_name = "TYPE", conflicts_with = "scenario_file")]
    pub front: Option<RobotType>,
    /// Corridor: the rear robot's type, e.g. out-low-low-nonlinear.
    #[arg(long, value_name = "TYPE", conflicts_with = "scenario_file")]
    pub rear: Option<RobotType>,
    /// Angle alpha of the ladder with the straight path at the start, degrees in [0, 180].
    #[arg(
        long,
        default_value_t = 30.0,
        allow_negative_numbers = true,
        conflicts_with = "scenario_file"
    )]
    pub alpha: f64,
    /// Length L of robot A's straight path.
    #[arg(
        long,
        default_value_t = 200.0,
        allow_negative_numbers = true,
        conflicts_with = "scenario_file"
    )]
    pub length: f64,
    /// Speed ratio k = v_B / v_A (robot A has speed 1).
    #[arg(
        long,
        default_value_t = 1.0,
        allow_negative_numbers = true,
        conflicts_with = "scenario_file"
    )]
    pub k: f64,
    /// Ladder length l.
    #[arg(
        long,
        default_value_t = 100.0,
        allow_negative_numbers = true,
        conflicts_with = "scenario_file"
    )]
    pub ladder: f64,
    /// Robot A's policy, NAME[:PARAM=VALUE]...: alg1, alg2[:estimate=K],
    /// alg3:TYPE, lss-lrta[:budget=N], rtaa[:budget=N], lrta[:depth=N],
    /// rta[:depth=N], greedy (default: the scenario's, else alg1).
    #[arg(long, value_name = "NAME[:PARAMS]")]
    pub policy: Option<String>,
    /// Robot B's policy (default: the scenario's partner, else the same as A's).
    #[arg(long, value_name = "NAME[:PARAMS]")]
    pub partner: Option<String>,
    /// ALG2's estimate k* of the speed ratio (same as `alg2:estimate=K`).
    #[arg(long, allow_negative_numbers = true)]
    pub estimate: Option<f64>,
    /// ALG1's and ALG2's exponent c1 (default: 3).
    #[arg(long, allow_negative_numbers = true)]
    pub c1: Option<f64>,
    /// ALG1's and ALG2's rotation gain c2 per radian (default: 0.5).
    #[arg(long, allow_negative_numbers = true)]
    pub c2: Option<f64>,
    /// ALG1's and ALG2's offset gain s (default: 0.1).
    #[arg(long, allow_negative_numbers = true)]
    pub s: Option<f64>,
    /// Stop after this many steps (default: the scenario's, else 100000).
    #[arg(long, allow_negative_numbers = true)]
    pub step_limit: Option<u64>,
    /// Radius of uniform additive velocity noise (0 = off).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub noise: f64,
    /// Largest fraction of a step lost to slip, in [0, 1] (0 = off).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub slip: f64,
    /// Seed of the perturbations.
    #[arg(long, default_value_t = 0, allow_negative_numbers = true)]
    pub seed: u64,
    /// Print the result as a JSON object.
    #[arg(long)]
    pub json: bool,
    /// Draw the motion into this SVG file.
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
    /// Write a self-contained HTML page animating the motion.
    #[arg(long, value_name = "FILE")]
    pub html: Option<PathBuf>,
    /// Save the run (instance and every step) as CSV, for `ladder render`.
    #[arg(long, value_name = "FILE.csv")]
    pub trace: Option<PathBuf>,
    /// Exit with code 1 if the run completes without reaching the goal.
    #[arg(long)]
    pub fail_on_failure: bool,
}

/// A validated `ladder run`.
#[derive(Debug, Clone)]
pub struct RunConfig {
    /// The scenario (the Fig. 2 instance is called `fig2`).
    pub scenario: Scenario,
    /// The Fig. 2 instance in the flag form.
    pub fig2: Option<Fig2>,
    /// The policies of A and B.
    pub policies: [PolicySpec; 2],
    /// The simulator's settings.
    pub sim: SimConfig,
    /// `--scenario corridor`: the front and rear ALG3 robot types and the
    /// ladder length, run as the Sec. 4 study runs them.
    pub corridor: Option<([RobotType; 2], f64)>,
}

fn flag(e: ModelError) -> ModelError {
    match e {
        ModelError::Invalid {
            field,
            expected,
            value,
        } => ModelError::Invalid {
            // Fig. 2's fields are named as in the paper; the flags are longer.
            field: match field.as_str() {
                "L" => "--length".to_string(),
                f => format!("--{}", f.to_lowercase().replace(' ', "-")),
            },
            expected,
            value,
        },
    }
}

/// Sets `--estimate` (ALG2) and `--c1`, `--c2`, `--s` (ALG1 and ALG2) on a
/// parsed policy, unless its string gave them already.
fn set_vector_flags(
    spec: &mut PolicySpec,
    estimate: Option<f64>,
    [c1, c2, s]: [Option<f64>; 3],
) -> Result<(), CliError> {
    let shown = spec.to_string();
    if let Some(e) = estimate {
        match spec {
            PolicySpec::Alg2 { estimate: own, .. } => {
                own.get_or_insert(e);
            }
            _ => {
                return Err(CliError::Usage(format!(
                    "--estimate: applies to alg2 only, not to `{shown}`"
                )));
            }
        }
    }
    for (key, v) in [("c1", c1), ("c2", c2), ("s", s)] {
        let Some(v) = v else { continue };
        let Some(p) = spec.vector_params_mut() else {
            return Err(CliError::Usage(format!(
                "--{key}: applies to alg1 and alg2 only, not to `{shown}`"
            )));
        };
        let field = match key {
            "c1" => &mut p.c1,
            "c2" => &mut p.c2,
            _ => &mut p.s,
        };
        field.get_or_insert(v);
    }
    Ok(())
}

impl RunArgs {
    /// Validates the flags and the scenario; errors name the flag, or the
    /// file and the field or line, and what was expected.
    pub fn validate(&self) -> Result<RunConfig, CliError> {
        super::require_step_limit(self.step_limit)?;
        // The pictures are written after the run: a file named for another
        // format is refused before anything runs or is written.
        require_extension("--svg", self.svg.as_deref(), &["svg"], "an SVG picture")?;
        require_extension(
            "--html",
            self.html.as_deref(),
            &["html", "htm"],
            "an HTML page",
        )?;
        if self.family == Some(ScenarioName::Corridor) {
            return self.validate_corridor();
        }
        let (scenario, fig2) = match &self.scenario {
            Some(s) => (ladder::scenario::file::resolve(s)?, None),
            None => {
                let f = Fig2 {
                    alpha_deg: self.alpha,
                    length: self.length,
                    k: self.k,
                    ladder: self.ladder,
                };
                f.validate().map_err(flag)?;
                require_at_most("--ladder", self.ladder, MAX_COORDINATE)?;
                require_at_most("--length", self.length, MAX_COORDINATE)?;
                let instance = f.instance().map_err(flag)?;
                instance.validate().map_err(|e| {
                    CliError::Usage(format!(
                        "--alpha/--length/--k/--ladder: the instance is not feasible: {e}"
                    ))
                })?;
                let scn = Scenario {
                    name: "fig2".into(),
                    description: None,
                    source: PathBuf::from("fig2"),
                    instance,
                    run: Default::default(),
                    finish_region: None,
                };
                (scn, Some(f))
            }
        };
        let from_file = |field: &str, spec: &str| -> Result<PolicySpec, CliError> {
            PolicySpec::parse(spec).map_err(|e| {
                CliError::Scenario(FileError::field(
                    scenario.source.clone(),
                    field,
                    e.to_string(),
                ))
            })
        };
        let mut texts = [
            self.policy.clone().or(scenario.run.policy.clone()),
            self.partner.clone().or(scenario.run.partner.clone()),
        ];
        // Check the file's policy strings even when flags override them.
        if let Some(p) = &scenario.run.policy {
            from_file("run.policy", p)?;
        }
        if let Some(p) = &scenario.run.partner {
            from_file("run.partner", p)?;
        }
        let a = texts[0].take().unwrap_or_else(|| "alg1".into());
        let b = texts[1].take().unwrap_or_else(|| a.clone());
        let texts = [a, b];
        if let Some(e) = self.estimate {
            require_positive("--estimate", e)?;
        }
        for (key, v) in [("c1", self.c1), ("c2", self.c2), ("s", self.s)] {
            if let Some(v) = v {
                require_non_negative(&format!("--{key}"), v)?;
            }
        }
        let parse = |flag: &str, t: &str| {
            PolicySpec::parse(t).map_err(|e| CliError::Usage(format!("{flag}: {e}")))
        };
        let mut policies = [
            parse("--policy", &texts[0])?,
            parse("--partner", &texts[1])?,
        ];
        for p in &mut policies {
            set_vector_flags(p, self.estimate, [self.c1, self.c2, self.s])?;
        }
        PolicySpec::check_pair(&policies)
            .map_err(|e| CliError::Usage(format!("--policy/--partner: {e}")))?;
        require_non_negative("--noise", self.noise)?;
        let sim = bench::sim_config(
            &scenario,
            self.step_limit,
            Perturbation {
                velocity_noise: self.noise,
                slip: self.slip,
                seed: self.seed,
            },
        );
        sim.validate().map_err(flag)?;
        bench::check_reachable(&scenario, &sim)?;
        Ok(RunConfig {
            scenario,
            fig2,
            policies,
            sim,
            corridor: None,
        })
    }

    fn validate_corridor(&self) -> Result<RunConfig, CliError> {
        let missing = |flag: &str| {
            CliError::Usage(format!(
                "--{flag}: expected a robot type like out-high-low-nonlinear with --scenario corridor"
            ))
        };
        let front = self.front.ok_or_else(|| missing("front"))?;
        let rear = self.rear.ok_or_else(|| missing("rear"))?;
        require_positive("--ladder", self.ladder)?;
        let params = StudyParams::default();
        let step_limit = self.step_limit.unwrap_or(params.step_limit);
        let (instance, _, sim) = ladder::paper::sec4::corridor_setup(
            &params.corridor,
            &params.alg3,
            front,
            rear,
            self.ladder,
            step_limit,
        )
        .map_err(|e| CliError::Usage(format!("--ladder: {e}")))?;
        instance.validate().map_err(|e| {
            CliError::Usage(format!(
                "--ladder: a ladder of {} does not fit the corridor: {e}",
                self.ladder
            ))
        })?;
        let policies = [front, rear].map(|t| {
            PolicySpec::parse(&format!("alg3:{t}")).expect("a parsed type is a valid alg3 policy")
        });
        Ok(RunConfig {
            scenario: Scenario {
                name: "corridor".into(),
                description: None,
                source: PathBuf::from("corridor"),
                instance,
                run: Default::default(),
                finish_region: sim.finish_region,
            },
            fig2: None,
            policies,
            sim,
            corridor: Some(([front, rear], self.ladder)),
        })
    }
}

/// The result of `ladder run`, as printed with `--json`.
#[derive(Debug, Clone, Serialize)]
pub struct RunReport {
    /// The scenario's name (`fig2` for the flag form).
    pub scenario: String,
    /// `reached`, `offset`, `collision` or `step-limit`.
    pub outcome: &'static str,
    /// The outcome in words.
    pub detail: String,
    /// The finish time, if reached.
    pub finish_time: Option<u64>,
    /// The largest offset.
    pub max_offset: f64,
    /// The number of steps simulated.
    pub steps: u64,
    /// The lower bound max(L_A / v_A, L_B / v_B) of the straight paths;
    /// none when the scenario finishes in a region (the corridor).
    pub lower_bound: Option<f64>,
    /// The workspace-aware bound of the pair (`search::PairBound`), none when
    /// the scenario finishes in a region.
    pub pair_bound: Option<f64>,
    /// Finish time over the pair bound.
    pub ratio: Option<f64>,
    /// Names of the policies of A and B.
    pub policies: [String; 2],
    /// The policy strings of A and B.
    pub specs: [String; 2],
    /// Velocity clamps of A and B (a correct policy needs none).
    pub clamps: [u64; 2],
    /// Planning statistics per robot (search robots only).
    pub planning: [Option<PlanningSummary>; 2],
    /// Whether the run is reproducible: `false` exactly when a robot plans
    /// under a wall-clock deadline (`deadline_ms`).
    pub deterministic: bool,
}

impl RunConfig {
    /// Runs the configured pair once; returns the report and the trace
    /// (and, for the Sec. 4 study's corridor, the study's figure, which
    /// `svg` draws without simulating again).
    pub fn execute(
        &self,
    ) -> Result<(RunReport, Trace, Option<CornerFigure>), ladder::sim::SimError> {
        if let Some(([front, rear], ladder)) = self.corridor {
            let params = StudyParams {
                step_limit: self.sim.step_limit,
                ..StudyParams::default()
            };
            let run = corner_run(&params, front, rear, ladder)?;
            let s = &run.summary;
            return Ok((
                RunReport {
                    scenario: self.scenario.name.clone(),
                    outcome: s.outcome.label(),
                    detail: s.outcome.to_string(),
                    finish_time: s.outcome.finish_time(),
                    max_offset: s.max_offset,
                    steps: s.steps,
                    lower_bound: None,
                    pair_bound: None,
                    ratio: None,
                    policies: [format!("ALG3({front})"), format!("ALG3({rear})")],
                    specs: self.policies.clone().map(|p| p.to_string()),
                    clamps: s.clamps,
                    planning: [None, None],
                    deterministic: true,
                },
                run.trace.clone(),
                Some(run),
            ));
        }
        let mut trace = Trace::default();
        let r = bench::run_pair(&self.scenario, &self.policies, &self.sim, &mut trace)?;
        let ratio = r.ratio();
        let deterministic = r.deterministic();
        Ok((
            RunReport {
                scenario: self.scenario.name.clone(),
                outcome: r.summary.outcome.label(),
                detail: r.summary.outcome.to_string(),
                finish_time: r.summary.outcome.finish_time(),
                max_offset: r.summary.max_offset,
                steps: r.summary.steps,
                lower_bound: r.lower_bound,
                pair_bound: r.pair_bound,
                ratio,
                policies: r.names,
                specs: self.policies.clone().map(|p| p.to_string()),
                clamps: r.summary.clamps,
                planning: r.planning,
                deterministic,
            },
            trace,
            None,
        ))
    }

    /// A title for pictures of a run.
    pub fn title(&self, report: &RunReport) -> String {
        let who = format!("{} | {}", self.policies[0], self.policies[1]);
        match &self.fig2 {
            Some(f) => format!(
                "{who}, alpha = {}, L = {}, k = {}, l = {}: {}",
                f.alpha_deg, f.length, f.k, f.ladder, report.detail
            ),
            None => format!("{}: {who}: {}", self.scenario.name, report.detail),
        }
    }

    /// The SVG picture of a run of this configuration: the study's
    /// picture with the intended paths where [`RunConfig::execute`] gave
    /// one, else the motion.
    pub fn svg(&self, report: &RunReport, trace: &Trace, corner: Option<&CornerFigure>) -> String {
        match corner {
            Some(run) => ladder::paper::reproduce::corner_svg(run),
            None => motion_picture(&self.title(report), &self.scenario.instance, trace),
        }
    }

    /// The saved run, for `--trace`.
    pub fn saved(&self, report: &RunReport, trace: &Trace) -> SavedRun {
        SavedRun {
            scenario: self.scenario.name.clone(),
            policies: format!("{} | {}", self.policies[0], self.policies[1]),
            outcome: report.detail.clone(),
            instance: self.scenario.instance.clone(),
            trace: trace.clone(),
        }
    }
}

/// The motion SVG of `trace` in `instance`'s workspace.
pub fn motion_picture(title: &str, instance: &Instance, trace: &Trace) -> String {
    let mut fig = MotionFigure::new(title, &instance.pair, trace, instance.goal);
    fig.bounds = instance.world.bounds;
    fig.obstacles = instance.world.obstacle_outlines();
    motion_svg(&fig)
}

/// `Ok` if `path` is absent or ends in one of `extensions` (any case);
/// otherwise a usage error naming `flag`, the file and what was expected.
fn require_extension(
    flag: &str,
    path: Option<&std::path::Path>,
    extensions: &[&str],
    what: &str,
) -> Result<(), CliError> {
    let Some(path) = path else {
        return Ok(());
    };
    let ext = path
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    if ext.is_some_and(|e| extensions.contains(&e.as_str())) {
        return Ok(());
    }
    let names: Vec<String> = extensions.iter().map(|e| format!(".{e}")).collect();
    Err(CliError::Usage(format!(
        "{flag}: {}: expected a file ending in {} ({what})",
        path.display(),
        names.join(" or ")
    )))
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_bad_flag_is_named_in_the_error() {
        use crate::cli::{Cli, Command};
        use clap::Parser;
        let cli = Cli::parse_from(["ladder", "run", "--k", "-2"]);
        let Command::Run(args) = cli.command else {
            unreachable!()
        };
        let err = args.validate().unwrap_err();
        assert_eq!(err.to_string(), "--k: expected a finite number > 0, got -2");
    }

    #[test]
    fn run_executes_the_configured_pair() {
        use crate::cli::{Cli, Command};
        use clap::Parser;
        let Command::Run(args) = Cli::parse_from(["ladder", "run", "--k", "3"]).command else {
            unreachable!()
        };
        let (report, _, _) = args.validate().unwrap().execute().unwrap();
        assert_eq!(report.finish_time, Some(204));
    }
}
