//! The one pipeline: two policies on an instance under a [`SimConfig`],
//! one [`RunRecord`] out. The command line's `run`, the sweeps of `bench`
//! and the paper's sections all run pairs through it.

use crate::error::FileError;
use crate::output::validate::{CheckRunParams, check_run};
use crate::policy::spec::PolicySpec;
use crate::policy::{PlanningStats, PlanningSummary, Policy};
use crate::scenario::file::Scenario;
use crate::search::{HeuristicParams, PairBound};
use crate::sim::{
    Instance, Observer, Outcome, Perturbation, RunSummary, SimConfig, SimError, Trace, TraceStep,
    run,
};

/// The step limit of a run when neither the command nor the scenario gives one (default: `100000`).
pub const DEFAULT_STEP_LIMIT: u64 = 100_000;

/// The result of one run, with what is needed for reports: the one record
/// the pipeline gives. The bounds are filled by [`RunRecord::with_bounds`]
/// (the scenario runs of `ladder run` and `ladder bench` do; the paper's
/// sections compute their own bounds once per instance).
#[derive(Debug, Clone)]
pub struct RunRecord {
    /// The simulator's summary.
    pub summary: RunSummary,
    /// The policies' names, A first.
    pub names: [String; 2],
    /// Every planning move of each robot (planning robots only).
    pub stats: [Option<PlanningStats>; 2],
    /// Planning statistics of the search robots.
    pub planning: [Option<PlanningSummary>; 2],
    /// Mean expansions per planning move over both robots (`None` without search).
    pub expansions_per_move: Option<f64>,
    /// Mean planning milliseconds per move over both robots (`None` without search).
    pub ms_per_move: Option<f64>,
    /// The straight-line bound max(|g_i - s_i| / v_i); `None` for a
    /// scenario that finishes in a region, or before [`RunRecord::with_bounds`].
    pub lower_bound: Option<f64>,
    /// The workspace-aware pair bound ([`PairBound`]); `None` for a
    /// scenario that finishes in a region (the bound is to the goals), or
    /// before [`RunRecord::with_bounds`].
    pub pair_bound: Option<f64>,
    /// Whether a robot of the pair planned under a wall-clock deadline
    /// (see [`RunRecord::deterministic`]); set by [`run_specs`] from the
    /// specs (robots built elsewhere plan by budgets only).
    pub wall_clock: bool,
}

/// Pushes every step to the caller's observer and keeps the positions for
/// the independent check of a reported success.
struct Recorder<'a> {
    inner: &'a mut dyn Observer,
    trace: Trace,
}

impl Observer for Recorder<'_> {
    fn on_step(&mut self, step: &TraceStep) {
        self.inner.on_step(step);
        self.trace.steps.push(*step);
    }
    fn on_finish(&mut self, outcome: &Outcome) {
        self.inner.on_finish(outcome);
    }
}

impl RunRecord {
    /// Finish time over the pair bound, for a reached run.
    pub fn ratio(&self) -> Option<f64> {
        let t = self.summary.outcome.finish_time()? as f64;
        let b = self.pair_bound?;
        (b > 0.0).then(|| t / b)
    }

    /// The planning moves of both robots together (`None` if neither plans):
    /// a central pair's planner is counted once, since only the robot that
    /// plans at a step records the move.
    ///
    /// ```
    /// use ladder::bench::run::run_specs;
    /// let inst = ladder::scenario::file::named("fig3-L200").unwrap().instance;
    /// let sim = ladder::sim::SimConfig { step_limit: 5, ..Default::default() };
    /// let specs = ladder::bench::parse_pair("alg1+rtaa:budget=4").unwrap();
    /// let r = run_specs(&inst, &specs, &sim, &mut ladder::sim::NoObserver).unwrap();
    /// assert_eq!(r.planning_merged().unwrap().moves, 5);
    /// ```
    pub fn planning_merged(&self) -> Option<PlanningSummary> {
        let mut all = PlanningStats::default();
        let mut any = false;
        for s in self.stats.iter().flatten() {
            any = true;
            for (e, ms) in s.expansions().iter().zip(s.millis()) {
                all.record(*e, *ms);
            }
        }
        any.then(|| all.summary())
    }

    /// The record itself if its run is not [`Outcome::Invalid`], else
    /// [`SimError::InvalidRun`]: for results that must be valid (the
    /// paper's sections, so that `ladder reproduce` fails on an invalid run).
    pub fn checked(self) -> Result<RunRecord, SimError> {
        match &self.summary.outcome {
            Outcome::Invalid { .. } => Err(SimError::InvalidRun(format!(
                "{} + {}: {}",
                self.names[0], self.names[1], self.summary.outcome
            ))),
            _ => Ok(self),
        }
    }

    /// Whether the run is deterministic: a pure function of the instance,
    /// the settings and the seed. `false` exactly when a robot of the pair
    /// plans under a wall-clock deadline (`deadline_ms`), whose expansions
    /// depend on the machine's speed and load.
    pub fn deterministic(&self) -> bool {
        !self.wall_clock
    }

    /// The record with its bounds ([`bounds`]) for `inst` under `sim`.
    pub fn with_bounds(self, inst: &Instance, sim: &SimConfig) -> RunRecord {
        let (lower_bound, pair_bound) = bounds(inst, sim);
        RunRecord {
            lower_bound,
            pair_bound,
            ..self
        }
    }
}

/// The one pipeline: runs two built robots (A's first) on `instance` under
/// `sim`, pushing every step to `observer`; the record has no bounds yet.
///
/// Every run the simulator reports as reached is checked again by the
/// independent check [`check_run`] (its own geometry, exact to `1e-9`, on
/// the recorded positions); if the check disagrees, the record's outcome
/// is [`Outcome::Invalid`], with the check's reason.
/// [`run_specs`] builds the robots from policy specs; the Sec. 4 study
/// builds its ALG3 robots with the study's parameters and comes here.
pub fn run_policies(
    instance: &Instance,
    sim: &SimConfig,
    robots: [&mut dyn Policy; 2],
    observer: &mut dyn Observer,
) -> Result<RunRecord, SimError> {
    let names = [robots[0].name(), robots[1].name()];
    let [a, b] = robots;
    let mut recorder = Recorder {
        inner: observer,
        trace: Trace::default(),
    };
    let mut summary = run(instance, sim, [&mut *a, &mut *b], &mut recorder)?;
    if let Outcome::Reached { finish_time } = summary.outcome
        && let Err(v) = check_run(
            instance,
            sim,
            &recorder.trace,
            finish_time,
            &CheckRunParams::default(),
        )
    {
        summary.outcome = Outcome::Invalid {
            finish_time,
            t: v.t,
            reason: v.message,
        };
    }
    let robots: [&dyn Policy; 2] = [a, b];
    let stats = robots.map(|p| p.planning_stats().cloned());
    let planning = stats
        .each_ref()
        .map(|s| s.as_ref().map(PlanningStats::summary));
    let (mut moves, mut expansions, mut millis) = (0usize, 0u64, 0.0);
    for s in stats.iter().flatten() {
        moves += s.moves();
        expansions += s.expansions().iter().sum::<u64>();
        millis += s.millis().iter().sum::<f64>();
    }
    let searched = planning.iter().any(Option::is_some);
    let per = |x: f64| (searched && moves > 0).then(|| x / moves as f64);
    Ok(RunRecord {
        summary,
        names,
        stats,
        planning,
        expansions_per_move: per(expansions as f64),
        ms_per_move: per(millis),
        lower_bound: None,
        pair_bound: None,
        wall_clock: false,
    })
}

/// Builds the pair of `specs` ([`PolicySpec::build_pair`]) and runs it
/// through [`run_policies`].
pub fn run_specs(
    instance: &Instance,
    specs: &[PolicySpec; 2],
    sim: &SimConfig,
    observer: &mut dyn Observer,
) -> Result<RunRecord, SimError> {
    let [mut a, mut b] = PolicySpec::build_pair(specs, instance);
    let r = run_policies(instance, sim, [a.as_mut(), b.as_mut()], observer)?;
    Ok(RunRecord {
        wall_clock: specs.iter().any(PolicySpec::has_deadline),
        ..r
    })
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

/// Runs `specs` (A's first) on the scenario `scn`, pushing every step to
/// `observer`: [`run_specs`] with the record's bounds.
pub fn run_pair(
    scn: &Scenario,
    specs: &[PolicySpec; 2],
    sim: &SimConfig,
    observer: &mut dyn Observer,
) -> Result<RunRecord, SimError> {
    Ok(run_specs(&scn.instance, specs, sim, observer)?.with_bounds(&scn.instance, sim))
}

/// Fails when no motion of the pair reaches the goal of `scn` under `sim`
/// (its pair bound is infinite: the workspace separates a robot's start
/// from its goal), so that a run or a sweep refuses it before anything
/// runs; the error names the scenario's file and its `goal` field.
pub fn check_reachable(scn: &Scenario, sim: &SimConfig) -> Result<(), FileError> {
    match bounds(&scn.instance, sim).1 {
        Some(b) if b.is_infinite() => Err(FileError::field(
            scn.source.clone(),
            "goal",
            "unreachable: no path of the robots' disks joins the start to the goal in this workspace",
        )),
        _ => Ok(()),
    }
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
