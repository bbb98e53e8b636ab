//! The one pipeline: two policies on an instance under a [`SimConfig`],
//! one [`RunRecord`] out. The command line's `run`, the sweeps of `bench`
//! and the paper's sections all run pairs through it.

use crate::model::Side;
use crate::policy::spec::PolicySpec;
use crate::policy::{PlanningSummary, Policy};
use crate::scenario::file::Scenario;
use crate::search::{HeuristicParams, PairBound};
use crate::sim::{Instance, Observer, Perturbation, RunSummary, SimConfig, SimError, run};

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
