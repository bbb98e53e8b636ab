//! The `search-vs-vector` comparison (issue: "search against ALG1-ALG3"):
//! the paper's vector algorithms and real-time search on the same
//! scenarios, with finish times against the admissible lower bound
//! [`PairLowerBound`] (and the older [`PairBound`] as a column), and
//! planning time per move.
//!
//! The offline reference is not run here: plain A* on the search's own
//! discretization with an admissible heuristic does not finish within a
//! minute on these scenes, and the bounded-suboptimal plans with their
//! proven gaps `C / LB` come from `examples/offline_reference.rs`
//! (`docs/lower-bound.md`), too slow for `reproduce`. The lower bound is
//! the reference of every ratio: a ratio of 1.02 says the run is within 2 %
//! of every possible motion of the pair.
//!
//! All planners run with expansion budgets, so every outcome is
//! deterministic; the planning *times* are measured and vary from run to run.

use crate::bench::run::{run_policies, run_specs};
use crate::model::Side;
use crate::paper::sec3::{Bar, Claim, fig5_instances};
use crate::policy::PlanningSummary;
use crate::policy::spec::{PolicySpec, SearchSpec, VectorParams};
use crate::scenario::Fig2;
use crate::scenario::file;
use crate::search::bound::{BoundParams, PairLowerBound};
use crate::search::ctg::CtgField;
use crate::search::heuristic::PairBound;
use crate::search::policy::{OfflineParams, PlannerKind, SearchConfig, SearchPolicy};
use crate::search::stall::{StallParams, stalled_share};
use crate::sim::{Instance, NoObserver, SimConfig, SimError, Trace};
use rayon::prelude::*;
use serde::Serialize;

/// Who drives the pair in one run.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Driver {
    /// ALG1 on both robots (speeds known).
    Alg1,
    /// ALG2 on both robots with the given estimates of the partner's speed (A's, B's).
    Alg2 {
        /// A's estimate of B's speed and B's estimate of A's.
        estimates: [f64; 2],
    },
    /// Two distributed search robots; `beliefs` are their initial beliefs of the partner's speed.
    Search {
        /// The planner.
        planner: PlannerKind,
        /// Its budget.
        budget: u64,
        /// A's belief of B's speed and B's belief of A's.
        beliefs: [f64; 2],
    },
    /// One planner commanding both robots.
    Central {
        /// The planner.
        planner: PlannerKind,
        /// Its budget.
        budget: u64,
    },
    /// A default search robot on `search_side` and ALG1 (known speeds) on
    /// the other side.
    Mixed {
        /// The search robot's side.
        search_side: Side,
    },
}

impl Driver {
    /// The policy specs of the two robots (A's first), which the run
    /// pipeline ([`crate::bench::run::run_specs`]) builds and runs.
    ///
    /// ```
    /// use ladder::paper::sec5::Driver;
    /// use ladder::search::PlannerKind;
    /// let d = Driver::Central { planner: PlannerKind::Rtaa, budget: 8 };
    /// assert_eq!(d.specs().map(|s| s.to_string()), ["central:rtaa:budget=8", "central:rtaa:budget=8"]);
    /// let m = Driver::Mixed { search_side: ladder::model::Side::B };
    /// assert_eq!(m.specs().map(|s| s.to_string()), ["alg1", "lss-lrta"]);
    /// ```
    pub fn specs(&self) -> [PolicySpec; 2] {
        let search = |planner: PlannerKind, budget: Option<u64>, belief: Option<f64>| SearchSpec {
            budget,
            partner_speed: belief,
            ..SearchSpec::new(planner)
        };
        let alg1 = PolicySpec::Alg1(VectorParams::default());
        match self {
            Driver::Alg1 => [alg1.clone(), alg1],
            Driver::Alg2 { estimates } => estimates.map(|e| PolicySpec::Alg2 {
                params: VectorParams::default(),
                estimate: None,
                partner_speed: Some(e),
            }),
            Driver::Search {
                planner,
                budget,
                beliefs,
            } => beliefs.map(|b| PolicySpec::Search(search(*planner, Some(*budget), Some(b)))),
            Driver::Central { planner, budget } => {
                let c = PolicySpec::Central(search(*planner, Some(*budget), None));
                [c.clone(), c]
            }
            Driver::Mixed { search_side } => {
                let d = SearchConfig::default();
                let s = PolicySpec::Search(search(d.planner, None, None));
                match search_side {
                    Side::A => [s, alg1],
                    Side::B => [alg1, s],
                }
            }
        }
    }

    /// Whether this is the default search: distributed, the default planner
    /// and budget ([`SearchConfig::default`]), whatever the beliefs.
    ///
    /// ```
    /// use ladder::paper::sec5::Driver;
    /// use ladder::search::PlannerKind;
    /// assert!(Driver::Search { planner: PlannerKind::LssLrta, budget: 16, beliefs: [1.0, 1.0] }.is_default_search());
    /// assert!(!Driver::Central { planner: PlannerKind::LssLrta, budget: 16 }.is_default_search());
    /// ```
    pub fn is_default_search(&self) -> bool {
        let d = SearchConfig::default();
        matches!(self, Driver::Search { planner, budget, .. } if *planner == d.planner && *budget == d.budget())
    }

    /// A short label, e.g. `LSS-LRTA*(16)`.
    pub fn label(&self) -> String {
        let short = |p: PlannerKind| match p {
            PlannerKind::Lrta => "LRTA*",
            PlannerKind::Rta => "RTA*",
            PlannerKind::LssLrta => "LSS-LRTA*",
            PlannerKind::Rtaa => "RTAA*",
            PlannerKind::Tba => "TBA*",
        };
        match self {
            Driver::Alg1 => "ALG1".into(),
            Driver::Alg2 { .. } => "ALG2".into(),
            Driver::Search {
                planner, budget, ..
            } => format!("{}({budget})", short(*planner)),
            Driver::Central { planner, budget } => format!("central {}({budget})", short(*planner)),
            Driver::Mixed {
                search_side: Side::A,
            } => "LSS-LRTA*(16) + ALG1".into(),
            Driver::Mixed {
                search_side: Side::B,
            } => "ALG1 + LSS-LRTA*(16)".into(),
        }
    }
}

/// One scenario of the comparison.
#[derive(Debug, Clone)]
pub struct Case {
    /// Name, e.g. `fig8` or `corridor-500`.
    pub name: String,
    /// The instance.
    pub instance: Instance,
    /// The simulator's settings.
    pub sim: SimConfig,
    /// The true speeds (A's, B's), for drivers that know them.
    pub speeds: [f64; 2],
    /// The default cost-to-go field of the instance (true speeds), built on
    /// first use: the instrument of the `stalled` column.
    field: std::sync::OnceLock<std::sync::Arc<CtgField>>,
    /// [`Case::lower_bound`] and [`Case::pair_bound`], computed once for
    /// all the drivers of the case.
    bounds: std::sync::OnceLock<(f64, f64)>,
}

impl Case {
    fn new(name: impl Into<String>, instance: Instance, step_limit: u64) -> Case {
        let speeds = [
            instance.pair.robots[0].max_speed,
            instance.pair.robots[1].max_speed,
        ];
        Case {
            name: name.into(),
            instance,
            sim: SimConfig {
                step_limit,
                ..SimConfig::default()
            },
            speeds,
            field: std::sync::OnceLock::new(),
            bounds: std::sync::OnceLock::new(),
        }
    }

    /// The field the stalled share of a run is measured with: the default
    /// [`CtgField`] of the instance with the true speeds; `None` in a world
    /// without obstacles (the default search does not use the field there).
    pub fn stall_field(&self) -> Option<&CtgField> {
        let i = &self.instance;
        if i.world.obstacles.is_empty() {
            return None;
        }
        Some(
            self.field
                .get_or_init(|| crate::search::stall::instrument(i)),
        )
    }

    /// The admissible lower bound on the finish time from the start that
    /// every ratio uses: [`PairLowerBound`] (both robots and the midpoint
    /// tied to one homotopy class, the midpoint sharing its speed budget
    /// with the turn; `docs/lower-bound.md`).
    pub fn lower_bound(&self) -> f64 {
        self.bounds().0
    }

    /// The older, decoupled bound [`PairBound`] (each robot alone on a
    /// rasterized field, the midpoint and the rotation), kept as a column.
    pub fn pair_bound(&self) -> f64 {
        self.bounds().1
    }

    fn bounds(&self) -> (f64, f64) {
        *self.bounds.get_or_init(|| {
            let lower = PairLowerBound::new(
                &self.instance,
                self.sim.finish_tolerance,
                &BoundParams::default(),
            )
            .estimate(&self.instance.start);
            let pair = {
                let i = &self.instance;
                PairBound::new(
                    &i.pair,
                    &i.world,
                    &i.goal,
                    self.sim.finish_tolerance,
                    5.0,
                    &i.start.pos,
                )
                .estimate(&i.start)
            };
            (lower, pair)
        })
    }
}

/// The record of one run.
#[derive(Debug, Clone, Serialize)]
pub struct CaseRecord {
    /// The scenario.
    pub scenario: String,
    /// Who drove.
    pub driver: String,
    /// The budget (expansions per move), for search drivers.
    pub budget: Option<u64>,
    /// `reached`, `offset`, `collision` or `step-limit`.
    pub outcome: String,
    /// The outcome in words.
    pub detail: String,
    /// The finish time, if reached.
    pub finish_time: Option<u64>,
    /// The admissible lower bound from the start ([`Case::lower_bound`]).
    pub lower_bound: f64,
    /// finish_time / lower_bound.
    pub ratio_to_bound: Option<f64>,
    /// The older, decoupled bound from the start ([`Case::pair_bound`]).
    pub pair_bound: f64,
    /// The largest offset.
    pub max_offset: f64,
    /// The share of stalled steps ([`stalled_share`], measured with
    /// [`Case::stall_field`]), for runs with a search robot in a world with
    /// obstacles.
    pub stalled: Option<f64>,
    /// Planning statistics over the moves of both robots (search drivers).
    pub planning: Option<PlanningSummary>,
}

/// A finished run: its record and trace.
#[derive(Debug, Clone)]
pub struct Run {
    /// Who drove: the typed key results are looked up by.
    pub driver: Driver,
    /// The record.
    pub record: CaseRecord,
    /// The trace.
    pub trace: Trace,
}

/// How the corridor of the search comparison ([`file::corridor`])
/// differs from the Sec. 4 study's ([`crate::paper::sec4`]), in the words the claim
/// and the documents use.
pub const SEARCH_CORRIDOR: &str = "not the Sec. 4 study's: both robots of speed 1 (ALG3: 2 or 1), each knowing its partner's speed (ALG3: nothing of it), start and goal on the middle path (ALG3: each on its own path), a right leg of l + 150 (ALG3: 900), success = both at their goals (ALG3: both past the corner)";

/// Why the mixed pair misses its bar (docs/search.md, "Mixed pairs"): in
/// the order search (A) + ALG1 (B), ALG1 slows B by its own rule and turns
/// the ladder the short way over the square; the default partner model
/// recognizes ALG1 and predicts it exactly, but the cost-to-go the search
/// robot follows is that of a cooperating pair at full speed, and it can
/// steer ALG1 only through the offset; the other order meets the bar.
const MIXED_STALL_DEVIATION: &str = "with ALG1 as B at least the first 35 steps are stalled in every run: a beam search over the search robot's velocities (examples/stall_oracle.rs: beams of 500 to 2000, 97 velocities per segment of 1 to 10 steps) found none below 0.082 (42 of 515 steps); ALG1's rule turns the ladder the short way from the start, so the pair goes above the square, a route 35.5 longer at the start than the one below that the cooperating pair's cost-to-go, the share's measure, follows; ALG1 (A) + search (B) has no stalled step";

fn finish_or_nan(t: Option<u64>) -> f64 {
    t.map_or(f64::NAN, |t| t as f64)
}

/// The offline plan that was the comparison's reference until the
/// admissible bound replaced it (kept for `examples/offline_reference.rs`,
/// which prints it beside the admissible searches): weighted A* (w = 1.5)
/// on the default model, over the default heuristic ([`PairHeuristic`](crate::search::heuristic::PairHeuristic)),
/// which is inadmissible (its rotation part is multiplied by
/// `rotation_gain`, and the lattice and tie-break terms can overestimate).
/// So the weight bounds nothing: the reference is neither the optimum of
/// the discretization nor within a factor 1.5 of it, and search runs can
/// finish below it (ratio under 1). Plain A* (w = 1) over the same
/// heuristic exhausts 400,000 expansions on `fig8` (the heuristic is nearly
/// flat along the detour).
pub fn offline_params() -> OfflineParams {
    OfflineParams {
        weight: 1.5,
        ..OfflineParams::default()
    }
}

/// Runs `driver` on `case` through the run pipeline.
pub fn run_case(case: &Case, driver: &Driver) -> Result<Run, SimError> {
    let mut trace = Trace::default();
    let run = run_specs(&case.instance, &driver.specs(), &case.sim, &mut trace)?.checked()?;
    let planning = run.planning_merged();
    let summary = run.summary;
    let lb = case.lower_bound();
    let ft = summary.outcome.finish_time();
    let stalled = match driver {
        Driver::Search { .. } | Driver::Central { .. } | Driver::Mixed { .. } => case
            .stall_field()
            .map(|f| stalled_share(f, &trace, &StallParams::default())),
        _ => None,
    };
    let budget = match driver {
        Driver::Search { budget, .. } | Driver::Central { budget, .. } => Some(*budget),
        _ => None,
    };
    Ok(Run {
        driver: driver.clone(),
        record: CaseRecord {
            scenario: case.name.clone(),
            driver: driver.label(),
            budget,
            outcome: summary.outcome.label().into(),
            detail: summary.outcome.to_string(),
            finish_time: ft,
            lower_bound: lb,
            ratio_to_bound: ft.map(|t| t as f64 / lb),
            pair_bound: case.pair_bound(),
            max_offset: summary.max_offset,
            stalled,
            planning,
        },
        trace,
    })
}

/// The default search driver (distributed LSS-LRTA*, budget 16, true speeds as beliefs).
pub fn default_search(case: &Case) -> Driver {
    let d = SearchConfig::default();
    Driver::Search {
        planner: d.planner,
        budget: d.budget(),
        beliefs: [case.speeds[1], case.speeds[0]],
    }
}

/// The instance of a shipped scenario file (`scenarios/NAME.toml`, embedded
/// in the binary): the one source of every scene the comparison runs.
fn shipped(name: &str) -> Instance {
    file::named(name)
        .unwrap_or_else(|e| {
            panic!("the shipped scenario {name} parses (tests/scenario_files.rs): {e}")
        })
        .instance
}

/// The obstacle scenarios `fig8` and `fig8-rotate`.
pub fn obstacle_cases() -> Vec<Case> {
    vec![
        Case::new("fig8", shipped("fig8"), 3_000),
        Case::new("fig8-rotate", shipped("fig8-rotate"), 3_000),
    ]
}

/// The corridor with ladder lengths 400, 410, ..., 530 (the corner's
/// geometric limit is 537.4).
pub fn corridor_cases() -> Result<Vec<Case>, SimError> {
    (0..=13)
        .map(|i| {
            let l = 400.0 + 10.0 * f64::from(i);
            Ok(Case::new(
                format!("corridor-{l}"),
                file::corridor(l)
                    .map_err(|e| {
                        SimError::Model(crate::model::ModelError::Invalid {
                            field: e.to_string(),
                            expected: "a corridor that the ladder fits",
                            value: l,
                        })
                    })?
                    .instance,
                6_000,
            ))
        })
        .collect()
}

/// The shipped Moving AI scenes `den312d-room` and `den312d-passage`
/// (`scenarios/`, the map vendored in `data/movingai/`), with their step
/// limits.
pub fn map_cases() -> Vec<Case> {
    ["den312d-room", "den312d-passage"]
        .iter()
        .map(|name| {
            let s = crate::scenario::file::builtin(name)
                .expect("a shipped scenario")
                .expect("the shipped scenarios load (tests/self_contained.rs)");
            Case::new(*name, s.instance, s.run.step_limit.unwrap_or(3_000))
        })
        .collect()
}

/// The obstacle-free Fig. 2 case of Fig. 6 (k = 1/3, alpha = 30, L = 200).
pub fn fig6_case() -> Result<Case, SimError> {
    Ok(Case::new(
        "fig6",
        Fig2::paper(30.0, 200.0, 1.0 / 3.0).instance()?,
        3_000,
    ))
}

/// Every record of the comparison, and the claims drawn from it.
#[derive(Debug, Clone)]
pub struct Comparison {
    /// Runs on `fig8` and `fig8-rotate` (with traces, for the figures).
    pub obstacle_runs: Vec<Run>,
    /// Default search on the corridor lengths (with traces).
    pub corridor_runs: Vec<Run>,
    /// ALG1 and the default search on the den312d scenes ([`map_cases`]).
    pub map_runs: Vec<Run>,
    /// The Fig. 6 runs with an unknown partner speed (ALG2 and search).
    pub fig6_runs: Vec<Run>,
    /// The Fig. 5 grid: ALG1 and default search on every instance.
    pub fig5: Vec<Fig5Pair>,
    /// The claims.
    pub claims: Vec<Claim>,
}

/// ALG1 and the default search on one Fig. 5 instance.
#[derive(Debug, Clone, Serialize)]
pub struct Fig5Pair {
    /// L.
    pub length: f64,
    /// alpha, degrees.
    pub alpha_deg: f64,
    /// k.
    pub k: f64,
    /// ALG1's finish time.
    pub alg1: Option<u64>,
    /// The default search's finish time.
    pub search: Option<u64>,
    /// max(L_A / v_A, L_B / v_B).
    pub lower_bound: f64,
    /// Whether the bound is the exact optimum (tan(alpha/2) >= exp(-L/l)).
    pub bound_exact: bool,
}

/// The drivers of the obstacle scenarios: ALG1, the three planners at budgets 4, 16, 64,
/// centralized LSS-LRTA*(16), and the default search paired with ALG1 in
/// both orders.
pub fn obstacle_drivers(case: &Case) -> Vec<Driver> {
    let mut v = vec![Driver::Alg1];
    for planner in [PlannerKind::LssLrta, PlannerKind::Rtaa, PlannerKind::Lrta] {
        for budget in [4, 16, 64] {
            v.push(Driver::Search {
                planner,
                budget,
                beliefs: [case.speeds[1], case.speeds[0]],
            });
        }
    }
    v.push(Driver::Central {
        planner: PlannerKind::LssLrta,
        budget: 16,
    });
    v.push(Driver::Mixed {
        search_side: Side::A,
    });
    v.push(Driver::Mixed {
        search_side: Side::B,
    });
    v
}

/// ALG1 and the search configured by `search` on every instance of `grid`
/// (in parallel; the rows come back in the order of `grid`). The search
/// robots believe the true partner speeds, as [`default_search`] does.
///
/// ```no_run
/// use ladder::paper::sec3::fig5_instances;
/// use ladder::paper::sec5::fig5_pairs_on;
/// use ladder::search::SearchConfig;
/// let rows = fig5_pairs_on(&fig5_instances(), &SearchConfig::default()).unwrap();
/// assert_eq!(rows.len(), 190);
/// ```
pub fn fig5_pairs_on(grid: &[Fig2], search: &SearchConfig) -> Result<Vec<Fig5Pair>, SimError> {
    grid.par_iter()
        .map(|f| {
            let case = Case::new("fig5", f.instance()?, 3_000);
            let alg1 = run_specs(
                &case.instance,
                &Driver::Alg1.specs(),
                &case.sim,
                &mut NoObserver,
            )?
            .checked()?
            .summary
            .outcome
            .finish_time();
            let mut a = SearchPolicy::new(search.clone(), case.speeds[1]);
            let mut b = SearchPolicy::new(search.clone(), case.speeds[0]);
            let search =
                run_policies(&case.instance, &case.sim, [&mut a, &mut b], &mut NoObserver)?
                    .checked()?
                    .summary
                    .outcome
                    .finish_time();
            Ok(Fig5Pair {
                length: f.length,
                alpha_deg: f.alpha_deg,
                k: f.k,
                alg1,
                search,
                lower_bound: f.lower_bound(),
                bound_exact: f.bound_is_exact(),
            })
        })
        .collect()
}

fn fig5_pairs() -> Result<Vec<Fig5Pair>, SimError> {
    fig5_pairs_on(&fig5_instances(), &SearchConfig::default())
}

/// The grid `rotation_gain` is calibrated on, apart from the paper's Fig. 5
/// grid the `search.fig5.*` claims are measured on: L in {300, 500},
/// alpha = 2.5, 7.5, ..., 87.5, k = 1..5 (180 instances, none of them on
/// the Fig. 5 grid), in that nesting order.
///
/// ```
/// let g = ladder::paper::sec5::calibration_grid();
/// assert_eq!(g.len(), 2 * 18 * 5);
/// assert!(g.iter().all(|f| f.alpha_deg % 5.0 == 2.5 && f.length != 200.0 && f.length != 400.0));
/// ```
pub fn calibration_grid() -> Vec<Fig2> {
    offset_grid(&[300.0, 500.0])
}

/// The instances of the calibration grids: per L, alpha = 2.5, 7.5, ...,
/// 87.5 (between the Fig. 5 grid's angles), per alpha k = 1..5.
fn offset_grid(lengths: &[f64]) -> Vec<Fig2> {
    let mut v = Vec::new();
    for &length in lengths {
        for a in 0..18 {
            for k in 1..=5 {
                v.push(Fig2::paper(2.5 + 5.0 * f64::from(a), length, f64::from(k)));
            }
        }
    }
    v
}

/// The grid of short paths [`HeuristicParams::free_nodes`](crate::search::heuristic::HeuristicParams::free_nodes)
/// is calibrated on beside [`calibration_grid`]: L in {150, 250}, alpha =
/// 2.5, 7.5, ..., 87.5, k = 1..5 (180 instances, none on the Fig. 5 grid,
/// whose L are 200 and 400). [`calibration_grid`] has no path shorter than
/// 300, and the free-space heuristic's failure (the ladder turning far
/// within a short distance, docs/search.md) fades from L = 300 on; this grid
/// brackets the Fig. 5 grid's L = 200 from both sides.
///
/// ```
/// let g = ladder::paper::sec5::short_calibration_grid();
/// assert_eq!(g.len(), 2 * 18 * 5);
/// assert!(g.iter().all(|f| f.alpha_deg % 5.0 == 2.5 && (f.length == 150.0 || f.length == 250.0)));
/// ```
pub fn short_calibration_grid() -> Vec<Fig2> {
    offset_grid(&[150.0, 250.0])
}

/// What the `rotation_gain` calibration scores on a grid: the number of
/// instances where the search finishes no later than ALG1, and the mean of
/// the search's finish time over the lower bound (infinite if a run fails).
///
/// ```
/// use ladder::paper::sec5::{Fig5Pair, GridScore};
/// let row = |alg1, search| Fig5Pair { length: 200.0, alpha_deg: 0.0, k: 1.0, alg1: Some(alg1),
///     search: Some(search), lower_bound: 200.0, bound_exact: false };
/// let s = GridScore::of(&[row(210, 205), row(210, 220)]);
/// assert_eq!((s.at_most_alg1, s.instances), (1, 2));
/// assert!((s.mean_ratio - 1.0625).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GridScore {
    /// Instances of the grid.
    pub instances: usize,
    /// Instances where the search reaches the goal no later than ALG1.
    pub at_most_alg1: usize,
    /// Mean of the search's finish time over the lower bound.
    pub mean_ratio: f64,
    /// The same for ALG1.
    pub alg1_mean_ratio: f64,
}

impl GridScore {
    /// Scores the rows of a grid.
    pub fn of(rows: &[Fig5Pair]) -> GridScore {
        GridScore {
            instances: rows.len(),
            at_most_alg1: rows
                .iter()
                .filter(|r| matches!((r.search, r.alg1), (Some(s), Some(a)) if s <= a))
                .count(),
            mean_ratio: mean_ratio(rows, |r| r.search),
            alg1_mean_ratio: mean_ratio(rows, |r| r.alg1),
        }
    }
}

/// On the instances where the lower bound is the exact optimum: their number
/// and the mean number of steps ALG1 and the default search finish above it.
///
/// ```
/// use ladder::paper::sec5::{Fig5Pair, steps_above_exact};
/// let row = Fig5Pair { length: 200.0, alpha_deg: 90.0, k: 1.0, alg1: Some(201), search: Some(200),
///     lower_bound: 200.0, bound_exact: true };
/// assert_eq!(steps_above_exact(&[row]), (1, 1.0, 0.0));
/// ```
pub fn steps_above_exact(rows: &[Fig5Pair]) -> (usize, f64, f64) {
    let exact: Vec<&Fig5Pair> = rows.iter().filter(|r| r.bound_exact).collect();
    let mean = |pick: &dyn Fn(&Fig5Pair) -> Option<u64>| {
        let v: Vec<f64> = exact
            .iter()
            .filter_map(|r| pick(r).map(|t| t as f64 - r.lower_bound))
            .collect();
        if v.is_empty() {
            f64::NAN
        } else {
            v.iter().sum::<f64>() / v.len() as f64
        }
    };
    (exact.len(), mean(&|r| r.alg1), mean(&|r| r.search))
}

/// Mean of finish / bound over the pairs where `pick` gives a time (unreached count as `None`).
fn mean_ratio(rows: &[Fig5Pair], pick: impl Fn(&Fig5Pair) -> Option<u64>) -> f64 {
    let v: Vec<f64> = rows
        .iter()
        .filter_map(|r| pick(r).map(|t| t as f64 / r.lower_bound))
        .collect();
    if v.len() < rows.len() {
        f64::INFINITY
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// Runs the whole comparison (in parallel; outcomes do not depend on the thread count).
pub fn compare() -> Result<Comparison, SimError> {
    let cases = obstacle_cases();
    let jobs: Vec<(usize, Driver)> = cases
        .iter()
        .enumerate()
        .flat_map(|(i, c)| obstacle_drivers(c).into_iter().map(move |d| (i, d)))
        .collect();
    let corridors = corridor_cases()?;
    let maps = map_cases();
    let map_jobs: Vec<(usize, Driver)> = maps
        .iter()
        .enumerate()
        .flat_map(|(i, c)| [(i, Driver::Alg1), (i, default_search(c))])
        .collect();
    let f6 = fig6_case()?;
    let fig6_drivers = [
        Driver::Alg1,
        Driver::Alg2 {
            estimates: [3.0, 1.0 / 9.0],
        },
        Driver::Search {
            planner: PlannerKind::LssLrta,
            budget: 16,
            beliefs: [3.0, 1.0 / 9.0],
        },
    ];
    // The parts are independent: run them side by side, so that no core
    // idles at the tail of one part (the longest corridor run) while the
    // next waits.
    type Runs = Result<Vec<Run>, SimError>;
    let ((obstacle, map), (corridor, (fig6, fig5))) = rayon::join(
        || {
            rayon::join(
                || {
                    jobs.par_iter()
                        .map(|(i, d)| run_case(&cases[*i], d))
                        .collect::<Runs>()
                },
                || {
                    map_jobs
                        .par_iter()
                        .map(|(i, d)| run_case(&maps[*i], d))
                        .collect::<Runs>()
                },
            )
        },
        || {
            rayon::join(
                || {
                    corridors
                        .par_iter()
                        .map(|c| run_case(c, &default_search(c)))
                        .collect::<Runs>()
                },
                || {
                    rayon::join(
                        || {
                            fig6_drivers
                                .par_iter()
                                .map(|d| run_case(&f6, d))
                                .collect::<Runs>()
                        },
                        fig5_pairs,
                    )
                },
            )
        },
    );
    let obstacle_runs = obstacle?;
    let corridor_runs = corridor?;
    let map_runs = map?;
    let fig6_runs = fig6?;
    let fig5 = fig5?;

    let mut claims = Vec::new();
    for (name, bar) in [("fig8", 490.0), ("fig8-rotate", 480.0)] {
        let find = |which: &dyn Fn(&Driver) -> bool| {
            obstacle_runs
                .iter()
                .find(|r| r.record.scenario == name && which(&r.driver))
        };
        let search = find(&Driver::is_default_search).expect("default search ran");
        let alg1 = find(&|d| *d == Driver::Alg1).expect("ALG1 ran");
        claims.push(Claim::new(
            &format!("search.{name}.finish"),
            &format!(
                "finish time of the default distributed search (LSS-LRTA*(16) over the cost-to-go) on {name} ({}; {:.3} x the lower bound {:.1})",
                search.record.detail,
                search.record.ratio_to_bound.unwrap_or(f64::NAN),
                search.record.lower_bound,
            ),
            None,
            finish_or_nan(search.record.finish_time),
            Bar::AtMost(bar),
        ));
        claims.push(Claim::new(
            &format!("search.{name}.alg1_fails"),
            &format!(
                "ALG1 with known speeds does not reach the goal on {name} ({}): the scenario is one the vector algorithm cannot do",
                alg1.record.detail
            ),
            None,
            finish_or_nan(alg1.record.finish_time),
            Bar::NotReached,
        ));
    }
    let lrta: Vec<(u64, f64)> = obstacle_runs
        .iter()
        .filter(|r| r.record.scenario == "fig8" && r.record.driver.starts_with("LRTA*("))
        .map(|r| {
            (
                r.record.budget.unwrap_or(0),
                r.record.planning.map_or(f64::NAN, |p| p.mean_expansions),
            )
        })
        .collect();
    let mut distinct: Vec<f64> = lrta.iter().map(|(_, e)| *e).collect();
    distinct.sort_by(f64::total_cmp);
    distinct.dedup();
    claims.push(Claim::new(
        "search.fig8.lrta_depths",
        &format!(
            "distinct mean expansions per move of LRTA* at depths 4, 16 and 64 on fig8 (a depth-limited lookahead, capped at {} expansions: {})",
            crate::search::DEPTH_EXPANSION_CAP,
            lrta.iter()
                .map(|(d, e)| format!("depth {d}: {e:.1}"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        None,
        distinct.len() as f64,
        Bar::AtLeast(3.0),
    ));
    let mixed: Vec<&Run> = obstacle_runs
        .iter()
        .filter(|r| r.record.scenario == "fig8-rotate" && matches!(r.driver, Driver::Mixed { .. }))
        .collect();
    let pair = obstacle_runs
        .iter()
        .find(|r| r.record.scenario == "fig8-rotate" && r.driver.is_default_search())
        .and_then(|r| r.record.finish_time);
    let worst_mixed = mixed
        .iter()
        .map(|r| {
            r.record
                .finish_time
                .zip(pair)
                .map_or(f64::INFINITY, |(t, p)| t as f64 / p as f64)
        })
        .fold(f64::NAN, f64::max);
    claims.push(Claim::new(
        "search.fig8-rotate.mixed_alg1",
        &format!(
            "a default search robot paired with ALG1 on fig8-rotate, the worse of the two orders, over the search pair's finish time ({})",
            mixed
                .iter()
                .map(|r| format!(
                    "{}: {}, {:.1} % of the steps stalled",
                    r.record.driver,
                    r.record.detail,
                    100.0 * r.record.stalled.unwrap_or(f64::NAN)
                ))
                .collect::<Vec<_>>()
                .join("; ")
        ),
        None,
        worst_mixed,
        Bar::AtMost(1.2),
    ));
    let worst_mixed_stall = mixed
        .iter()
        .map(|r| r.record.stalled.unwrap_or(f64::INFINITY))
        .fold(f64::NAN, f64::max);
    claims.push(
        Claim::new(
            "search.fig8-rotate.mixed_alg1_stalled",
            "the larger share of stalled steps of the two orders of a default search robot with ALG1 on fig8-rotate (the definition of search.stalled.max_share)",
            None,
            worst_mixed_stall,
            Bar::AtMost(0.05),
        )
        .known_deviation(MIXED_STALL_DEVIATION),
    );
    let max_ladder = corridor_runs
        .iter()
        .zip(&corridors)
        .filter(|(r, _)| r.record.finish_time.is_some())
        .map(|(_, c)| c.instance.pair.ladder_length)
        .fold(f64::NAN, f64::max);
    claims.push(Claim::new(
        "search.corridor.max_ladder",
        &format!("largest ladder (400..530 step 10) the default search carries around the corner of its corridor ({SEARCH_CORRIDOR})"),
        None,
        max_ladder,
        Bar::AtLeast(530.0),
    ));
    let worst = corridor_runs
        .iter()
        .map(|r| r.record.ratio_to_bound.unwrap_or(f64::INFINITY))
        .fold(f64::NAN, f64::max);
    let worst_at = corridor_runs
        .iter()
        .max_by(|a, b| {
            let k = |r: &Run| r.record.ratio_to_bound.unwrap_or(f64::INFINITY);
            k(a).total_cmp(&k(b))
        })
        .map_or(String::new(), |r| r.record.scenario.clone());
    claims.push(Claim::new(
        "search.corridor.worst_ratio",
        &format!(
            "largest finish time over the lower bound of the default search on the corridor lengths 400..530 (at {worst_at}; a length not reached counts as infinite)"
        ),
        None,
        worst,
        Bar::AtMost(1.25),
    ));
    let stalled: Vec<(&Run, f64)> = obstacle_runs
        .iter()
        .chain(&corridor_runs)
        .chain(&map_runs)
        .filter(|r| r.driver.is_default_search())
        .filter_map(|r| r.record.stalled.map(|s| (r, s)))
        .collect();
    let (worst_stall_at, worst_stall) = stalled
        .iter()
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map_or((String::new(), f64::NAN), |(r, s)| {
            (format!("{} {}", r.record.scenario, r.record.driver), *s)
        });
    claims.push(Claim::new(
        "search.stalled.max_share",
        &format!(
            "largest share of stalled steps (the cost-to-go fell by less than 0.25 per step over a centred window of 8) over {} runs of the default search pair: fig8, fig8-rotate, the corridors 400..530, the den312d scenes (at {worst_stall_at}; paired with ALG1: search.fig8-rotate.mixed_alg1)",
            stalled.len()
        ),
        None,
        worst_stall,
        Bar::AtMost(0.05),
    ));
    let score = GridScore::of(&fig5);
    claims.push(Claim::new(
        "search.fig5.mean_ratio",
        &format!(
            "mean finish time over the lower bound max(L_A / v_A, L_B / v_B) of the default search on the Fig. 5 grid (ALG1: {:.4}; the free-space field's free_nodes calibrated on two other grids, docs/search.md)",
            score.alg1_mean_ratio
        ),
        None,
        score.mean_ratio,
        // The figure issue 11 names as "today" (no worse than it); ALG1's
        // mean is in the detail.
        Bar::AtMost(1.0126),
    ));
    claims.push(Claim::new(
        "search.fig5.at_most_alg1",
        &format!(
            "Fig. 5 instances (of {}) where the default search finishes no later than ALG1 (the bar: the figure issue 11 measured, with rotation_gain 2.5 tuned on this grid)",
            score.instances
        ),
        None,
        score.at_most_alg1 as f64,
        Bar::AtLeast(182.0),
    ));
    let fig6_search = fig6_runs
        .iter()
        .find(|r| r.record.driver.starts_with("LSS"))
        .expect("search ran");
    claims.push(Claim::new(
        "search.fig6.unknown_speed",
        &format!(
            "finish time of two search robots with partner speeds off by a factor of 9 on the Fig. 6 instance ({}; ALG2: {})",
            fig6_search.record.detail, fig6_runs[1].record.detail
        ),
        None,
        finish_or_nan(fig6_search.record.finish_time),
        Bar::Reached,
    ));
    Ok(Comparison {
        obstacle_runs,
        corridor_runs,
        map_runs,
        fig6_runs,
        fig5,
        claims,
    })
}
