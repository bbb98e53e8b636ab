//! [`SearchPolicy`]: a robot that plans with real-time heuristic search
//! (paper Sec. 5), and the centralized and offline modes it is compared with.
//!
//! **Distributed** (the default): each robot owns its planner, its heuristic
//! and its own [`LadderModel`] with its own beliefs (its true speed; the
//! partner's speed known, as ALG1 assumes, or an estimate, as ALG2 does).
//! Every step it plans from the observed state within its budget and
//! outputs only its own velocity; the partner's real motion is seen next
//! step through the positions and the offset. The partner's radius is not
//! observed: a robot assumes it equals its own.
//!
//! **Centralized** ([`central_pair`]): one planner computes the pair action
//! once per step and both robots execute their part of it.
//!
//! **Offline** ([`offline_plan`]): A* on the same model from the start, the
//! plan executed open loop ([`OpenLoop`]): the reference of the discretization.

use super::heuristic::{HeuristicParams, PairHeuristic};
use super::model::{LadderModel, ModelParams, PairAction};
use crate::model::{Pair, PairState, Robot, Vector};
use crate::policy::{Observation, PlanningStats, Policy};
use planners::{
    Budget, Deadline, Either, Expansions, Lookahead, PlannerConfig, PlannerId, RealTimePlanner,
    Status,
};
use serde::{Deserialize, Serialize};
use std::time::{Duration, Instant};

/// Which real-time planner a robot runs: the real-time rows of the planner
/// registry ([`planners::PLANNERS`]), which gives their names and builds them.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PlannerKind {
    /// LRTA* with a lookahead depth (Korf 1990).
    Lrta,
    /// RTA* with a lookahead depth (Korf 1990).
    Rta,
    /// LSS-LRTA* with an expansion budget (Koenig & Sun 2009).
    LssLrta,
    /// RTAA* with an expansion budget (Koenig & Likhachev 2006).
    Rtaa,
    /// Time-Bounded A* with an expansion budget per move (Björnsson,
    /// Bulitko & Sturtevant 2009): one A* search spread over the moves.
    Tba,
}

impl PlannerKind {
    /// Every kind the search robots offer.
    pub const ALL: [PlannerKind; 5] = [
        PlannerKind::Lrta,
        PlannerKind::Rta,
        PlannerKind::LssLrta,
        PlannerKind::Rtaa,
        PlannerKind::Tba,
    ];

    /// The planner's row in the registry.
    ///
    /// ```
    /// use ladder::search::PlannerKind;
    /// assert_eq!(PlannerKind::LssLrta.id().name(), "LSS-LRTA*");
    /// ```
    pub fn id(self) -> PlannerId {
        match self {
            PlannerKind::Lrta => PlannerId::Lrta,
            PlannerKind::Rta => PlannerId::Rta,
            PlannerKind::LssLrta => PlannerId::LssLrta,
            PlannerKind::Rtaa => PlannerId::Rtaa,
            PlannerKind::Tba => PlannerId::Tba,
        }
    }

    /// The CLI name (the registry's): `lrta`, `rta`, `lss-lrta`, `rtaa`.
    pub fn cli_name(self) -> &'static str {
        self.id().cli_name()
    }

    /// Whether its lookahead is a depth (LRTA*, RTA*) rather than expansions.
    pub fn has_depth(self) -> bool {
        self.id().entry().lookahead == Lookahead::Depth
    }

    /// Parses a CLI name (the registry's).
    ///
    /// ```
    /// use ladder::search::PlannerKind;
    /// assert_eq!(PlannerKind::parse("lss-lrta"), Some(PlannerKind::LssLrta));
    /// assert_eq!(PlannerKind::parse("dijkstra"), None);
    /// ```
    pub fn parse(s: &str) -> Option<PlannerKind> {
        let id = PlannerId::parse(s)?;
        PlannerKind::ALL.into_iter().find(|k| k.id() == id)
    }

    /// A fresh planner with lookahead `lookahead` (a depth for LRTA* and
    /// RTA*, expansions per move otherwise).
    pub fn build(self, lookahead: u64) -> Box<dyn RealTimePlanner<LadderModel> + Send> {
        let lookahead = if self.has_depth() {
            lookahead.max(1)
        } else {
            lookahead
        };
        self.id().build(&PlannerConfig {
            lookahead,
            ..PlannerConfig::default()
        })
    }
}

/// The default cap on the expansions of one LRTA* or RTA* move
/// ([`SearchConfig::expansions_per_move`] of those planners): their
/// lookahead is a depth-limited best-first search whose cost grows with the
/// depth, and this cap keeps a deep lookahead's move bounded. Set per
/// policy with `lrta:depth=D:expansions=N`.
///
/// Chosen on fig8 (distributed LRTA*, both robots): with this cap depths 4,
/// 16 and 64 expand 41, 139 and 186 states per move on average; with 1024,
/// 16 and 64 expand 430 and 622 at about 60 to 80 ms per move, which makes
/// one run take minutes. (Before this cap existed, the depth was also the
/// expansion cap, so every depth up to the branching factor expanded the
/// same states.)
pub const DEPTH_EXPANSION_CAP: u64 = 256;

/// How a search robot is configured.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SearchConfig {
    /// The planner (default: `LssLrta`).
    pub planner: PlannerKind,
    /// The lookahead depth of LRTA* and RTA*; ignored by the others
    /// (default: `16`).
    pub depth: u32,
    /// The most states a robot expands per move: the lookahead of LSS-LRTA*
    /// and RTAA*, a cap on the depth-limited lookahead of LRTA* and RTA*
    /// (default: `16`; [`SearchConfig::for_planner`] gives LRTA* and RTA*
    /// [`DEPTH_EXPANSION_CAP`]).
    pub expansions_per_move: u64,
    /// An optional wall-clock limit per move in milliseconds, on top of the
    /// expansion budget (default: none, so that runs are deterministic).
    pub deadline_ms: Option<f64>,
    /// The state model.
    pub model: ModelParams,
    /// The heuristic.
    pub heuristic: HeuristicParams,
    /// Whether a distributed robot revises its belief of the partner's
    /// maximum speed from what it observes (default: `true`; see [`SearchPolicy`]).
    pub adapt_partner_speed: bool,
    /// Stall detection and escape, for robots with a cost-to-go field
    /// ([`super::stall`]).
    #[serde(default)]
    pub stall: super::stall::StallParams,
    /// What a distributed robot assumes its partner does
    /// ([`super::partner`]; default: `Plan`, the partner executes its half
    /// of this robot's plan).
    #[serde(default)]
    pub partner: super::partner::PartnerModel,
    /// Rollouts of the own velocity against a partner that runs a known
    /// policy ([`super::partner::RolloutParams`]).
    #[serde(default)]
    pub rollout: super::partner::RolloutParams,
}

impl Default for SearchConfig {
    fn default() -> Self {
        SearchConfig {
            planner: PlannerKind::LssLrta,
            depth: 16,
            expansions_per_move: 16,
            deadline_ms: None,
            model: ModelParams::default(),
            heuristic: HeuristicParams::default(),
            adapt_partner_speed: true,
            stall: super::stall::StallParams::default(),
            partner: super::partner::PartnerModel::default(),
            rollout: super::partner::RolloutParams::default(),
        }
    }
}

impl SearchConfig {
    /// The default configuration of `planner`: for LRTA* and RTA* the
    /// expansions per move are capped at [`DEPTH_EXPANSION_CAP`].
    ///
    /// ```
    /// use ladder::search::{DEPTH_EXPANSION_CAP, PlannerKind, SearchConfig};
    /// let c = SearchConfig::for_planner(PlannerKind::Rta);
    /// assert_eq!((c.depth, c.expansions_per_move), (16, DEPTH_EXPANSION_CAP));
    /// assert_eq!(SearchConfig::for_planner(PlannerKind::Rtaa).expansions_per_move, 16);
    /// ```
    pub fn for_planner(planner: PlannerKind) -> SearchConfig {
        let d = SearchConfig::default();
        SearchConfig {
            planner,
            expansions_per_move: if planner.has_depth() {
                DEPTH_EXPANSION_CAP
            } else {
                d.expansions_per_move
            },
            ..d
        }
    }

    /// The default configuration of `planner` with the one number of a
    /// policy spec: expansions per move for LSS-LRTA* and RTAA*, the depth
    /// for LRTA* and RTA* (whose expansions stay capped at
    /// [`DEPTH_EXPANSION_CAP`]).
    ///
    /// ```
    /// use ladder::search::{DEPTH_EXPANSION_CAP, PlannerKind, SearchConfig};
    /// let c = SearchConfig::with_budget(PlannerKind::Lrta, 8);
    /// assert_eq!((c.depth, c.expansions_per_move, c.budget()), (8, DEPTH_EXPANSION_CAP, 8));
    /// let c = SearchConfig::with_budget(PlannerKind::LssLrta, 8);
    /// assert_eq!((c.expansions_per_move, c.budget()), (8, 8));
    /// ```
    pub fn with_budget(planner: PlannerKind, budget: u64) -> SearchConfig {
        let mut c = SearchConfig::for_planner(planner);
        c.set_budget(budget);
        c
    }

    /// Sets the one number of a policy spec (see [`SearchConfig::with_budget`]).
    pub fn set_budget(&mut self, budget: u64) {
        if self.planner.has_depth() {
            self.depth = u32::try_from(budget).unwrap_or(u32::MAX);
        } else {
            self.expansions_per_move = budget;
        }
    }

    /// The one number of a policy spec: the depth for LRTA* and RTA*, the
    /// expansions per move for the others.
    pub fn budget(&self) -> u64 {
        if self.planner.has_depth() {
            u64::from(self.depth)
        } else {
            self.expansions_per_move
        }
    }

    /// The planner's lookahead, in the unit of its registry row.
    fn lookahead(&self) -> u64 {
        if self.planner.has_depth() {
            u64::from(self.depth)
        } else {
            self.expansions_per_move
        }
    }

    /// The planner's name with its lookahead, e.g. `LSS-LRTA*(lookahead=16)`.
    pub fn planner_name(&self) -> String {
        self.planner.build(self.lookahead()).name()
    }
}

/// What a planning robot builds at its first step.
pub(super) struct Mind {
    model: LadderModel,
    heuristic: PairHeuristic,
    planner: Box<dyn RealTimePlanner<LadderModel> + Send>,
    /// How often the planner forgot what it learned (see `plan`).
    resets: u32,
    /// Wall time of building the heuristic and the model, milliseconds.
    prepared_ms: f64,
}

pub(super) fn build_mind(
    config: &SearchConfig,
    pair: Pair,
    obs: &Observation<'_>,
    start: PairState,
) -> Mind {
    let goal = PairState { pos: obs.goals() };
    let t0 = Instant::now();
    let heuristic = PairHeuristic::new(
        &pair,
        obs.world,
        &goal,
        config.model.finish_tolerance,
        &start.pos,
        &config.heuristic,
    );
    let model = LadderModel {
        pair,
        world: obs.world.clone(),
        goal,
        params: config.model.clone(),
        guide: heuristic.field.clone(),
        clearance: heuristic
            .field
            .as_ref()
            .filter(|_| config.model.fast_accept)
            .map(|f| f.clearance().clone()),
        memo: Default::default(),
    };
    // A field shared with the partner (a cache hit) is charged its true
    // build time.
    let field_ms = heuristic.field.as_ref().map_or(0.0, |f| f.stats().build_ms);
    Mind {
        model,
        heuristic,
        planner: config.planner.build(config.lookahead()),
        resets: 0,
        prepared_ms: (t0.elapsed().as_secs_f64() * 1e3).max(field_ms),
    }
}

pub(super) fn plan_once(
    mind: &mut Mind,
    config: &SearchConfig,
    s: &PairState,
) -> planners::Plan<PairAction> {
    let mut expansions = Expansions(config.expansions_per_move);
    match config.deadline_ms {
        Some(ms) => {
            let mut b = Either(
                expansions,
                Deadline::after(Duration::from_secs_f64(ms / 1000.0)),
            );
            mind.planner
                .next_action(&mind.model, s, &mind.heuristic, &mut b as &mut dyn Budget)
        }
        None => mind
            .planner
            .next_action(&mind.model, s, &mind.heuristic, &mut expansions),
    }
}

/// Plans one move. If the planner finds nothing reachable, it has learned
/// that the observed state is a dead end of its model; in a distributed
/// pair that can be wrong (the partner did not move as the model
/// predicted, and quantized keys merge states), so the planner forgets what
/// it learned and plans once more before the robot stands still.
pub(super) fn plan(
    mind: &mut Mind,
    config: &SearchConfig,
    s: &PairState,
    stats: &mut PlanningStats,
) -> Option<PairAction> {
    let t0 = Instant::now();
    let mut outcome = plan_once(mind, config, s);
    let mut expanded = outcome.stats.expanded;
    if outcome.status == Status::Unreachable {
        mind.planner.reset();
        mind.resets += 1;
        outcome = plan_once(mind, config, s);
        expanded += outcome.stats.expanded;
    }
    stats.record(expanded, t0.elapsed().as_secs_f64() * 1e3);
    match outcome.status {
        Status::Reached | Status::Partial => outcome.actions.first().copied(),
        _ => None,
    }
}

/// The escape step from a stall (see [`super::stall`]): towards the
/// farthest configuration of the field's lattice path within the lookahead
/// that the model accepts as a valid successor.
fn escape_action(
    mind: &Mind,
    field: &super::ctg::CtgField,
    s: &PairState,
    params: &super::stall::StallParams,
) -> Option<PairAction> {
    let path = field.path_from(s, params.lookahead + 1);
    let speeds = [
        mind.model.pair.robots[0].max_speed,
        mind.model.pair.robots[1].max_speed,
    ];
    path.iter().rev().find_map(|target| {
        let a: PairAction =
            [0, 1].map(|i| crate::policy::clamp_length(target.pos[i] - s.pos[i], speeds[i]));
        let next = mind.model.apply(s, &a);
        (next != *s && mind.model.valid(s, &next)).then_some(a)
    })
}

/// The best successor (lowest `cost + h`) in which robot `me` moves.
fn own_move(mind: &Mind, s: &PairState, me: usize) -> Option<PairAction> {
    use planners::{Domain, Heuristic};
    let mut out = Vec::new();
    mind.model.successors(s, &mut out);
    out.into_iter()
        .filter(|x| x.action[me].norm() >= 1e-9)
        .map(|x| (x.cost + mind.heuristic.estimate(&x.state), x.action))
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .map(|(_, a)| a)
}

/// The pair as a robot believes it: its own radius and speed from the
/// observation, the partner of the same radius and of speed
/// `partner_speed`.
fn believed_pair(obs: &Observation<'_>, partner_speed: f64) -> Pair {
    let me = Robot {
        radius: obs.radius,
        max_speed: obs.max_speed,
    };
    let partner = Robot {
        radius: obs.radius,
        max_speed: partner_speed,
    };
    Pair {
        robots: obs.by_side(me, partner),
        ladder_length: obs.ladder_length,
    }
}

/// One robot planning with real-time search (distributed mode).
///
/// # Beliefs about the partner's speed
///
/// The robot starts with the given belief of its partner's maximum speed.
/// With [`SearchConfig::adapt_partner_speed`] (the default) it revises the
/// belief from two observations, both available to a real robot through
/// positions: the partner's displacement over the last step is a sure lower
/// bound of its speed, so a belief below it is raised to it; and when the
/// partner moved less than this robot's own plan had it move, by more than
/// `1e-6`, while the plan asked for more than the partner has ever been seen
/// to do, the belief is lowered to the fastest step seen so far (the partner
/// showed that it could not, or would not, keep up). A changed belief
/// rebuilds the model, the heuristic and the planner (what was learned
/// depends on the speeds). With adaptation off the belief stays fixed, as
/// ALG2's estimate does.
///
/// # A changing workspace
///
/// The model, the heuristic and the planner are built for the workspace
/// of the first observation. When a later observation's workspace differs
/// (its bounds or check parameters, or its obstacles: one added, moved or
/// replaced in place), they are dropped and built again for it at that
/// decision (what was learned belongs to the old world); the build time is
/// added to [`SearchPolicy::preparation_ms`]. An equal workspace in another
/// list keeps them. The simulator's workspace never changes during a run.
///
/// # Stalls
///
/// Two robots whose models differ can each plan a pivot about itself and
/// wait for the other to turn the ladder; neither moves, the state stays
/// the same, and both plan the same again. A robot that observes an
/// unchanged state and whose plan keeps it still therefore takes, for this
/// step, the best successor of its model (lowest `1 + h`) in which it moves
/// itself.
///
/// ```
/// use ladder::search::{SearchConfig, SearchPolicy};
/// use ladder::scenario::Fig2;
/// use ladder::sim::{simulate, SimConfig};
/// let f = Fig2::paper(60.0, 200.0, 1.0);
/// let inst = f.instance().unwrap();
/// let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
/// let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
/// let (sum, _) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
/// assert!(sum.outcome.finish_time().unwrap() <= 205);
/// ```
pub struct SearchPolicy {
    config: SearchConfig,
    partner_speed: f64,
    /// The belief of the partner's speed given at construction (what a
    /// known policy's speeds are taken to be, see [`super::partner`]).
    initial_partner_speed: f64,
    mind: Option<Mind>,
    stats: PlanningStats,
    /// The partner's position and the planned partner velocity of the last step.
    last: Option<(crate::model::Point, Vector)>,
    /// The fastest partner step seen.
    fastest_seen: f64,
    /// How many times the belief was revised.
    revisions: u32,
    /// The observed state of the last step.
    last_state: Option<PairState>,
    /// How many stalls were broken.
    stall_breaks: u32,
    /// Preparation (heuristic and model builds), milliseconds, summed.
    preparation_ms: f64,
    /// The pair action this robot planned at its last step.
    last_plan: Option<PairAction>,
    /// Stall detection on the field's values.
    detector: super::stall::StallDetector,
    /// Steps taken on an escape from a stall.
    escape_steps: u32,
    /// The partner model's state ([`super::partner`]).
    partner: super::partner::PartnerTracker,
    /// The field is read at its nodes until this time (after a stall, see
    /// [`super::stall::StallParams::plain_hold`]).
    plain_until: u64,
}

impl SearchPolicy {
    /// A search robot that believes its partner's maximum speed is `partner_speed`.
    pub fn new(config: SearchConfig, partner_speed: f64) -> SearchPolicy {
        SearchPolicy {
            partner_speed,
            initial_partner_speed: partner_speed,
            mind: None,
            stats: PlanningStats::default(),
            last: None,
            fastest_seen: 0.0,
            revisions: 0,
            last_state: None,
            stall_breaks: 0,
            preparation_ms: 0.0,
            last_plan: None,
            detector: super::stall::StallDetector::new(config.stall),
            escape_steps: 0,
            partner: super::partner::PartnerTracker::new(config.partner),
            plain_until: 0,
            config,
        }
    }

    /// How many stalls this robot detected (see [`super::stall`]).
    ///
    /// ```
    /// use ladder::scenario::file;
    /// use ladder::search::{SearchConfig, SearchPolicy};
    /// use ladder::sim::{SimConfig, simulate};
    /// let inst = file::named("fig8").unwrap().instance;
    /// let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let sim = SimConfig { step_limit: 20, ..SimConfig::default() };
    /// simulate(&inst, &sim, [&mut a, &mut b]).unwrap();
    /// // Free motion round the square: no stall in the first 20 steps.
    /// assert_eq!(a.stalls() + b.stalls(), 0);
    /// ```
    pub fn stalls(&self) -> u32 {
        self.detector.stalls()
    }

    /// How many steps this robot took on escapes from stalls.
    ///
    /// ```
    /// use ladder::scenario::file;
    /// use ladder::search::{SearchConfig, SearchPolicy};
    /// use ladder::sim::{SimConfig, simulate};
    /// let inst = file::named("fig8").unwrap().instance;
    /// let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let sim = SimConfig { step_limit: 20, ..SimConfig::default() };
    /// simulate(&inst, &sim, [&mut a, &mut b]).unwrap();
    /// assert_eq!(a.escape_steps(), 0);
    /// ```
    pub fn escape_steps(&self) -> u32 {
        self.escape_steps
    }

    /// Wall time this robot spent preparing (building its heuristic, the
    /// cost-to-go field included, and its model; again after each belief
    /// revision), milliseconds. A field shared with an identical partner
    /// through the cache is charged its true build time. Not part of the
    /// per-move planning times.
    ///
    /// ```
    /// use ladder::scenario::file;
    /// use ladder::search::{SearchConfig, SearchPolicy};
    /// use ladder::sim::{SimConfig, simulate};
    /// let inst = file::named("fig8").unwrap().instance;
    /// let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let sim = SimConfig { step_limit: 20, ..SimConfig::default() };
    /// simulate(&inst, &sim, [&mut a, &mut b]).unwrap();
    /// // Both robots built (or shared) the field: both report its build time.
    /// assert!(a.preparation_ms() > 0.0 && b.preparation_ms() > 0.0);
    /// ```
    pub fn preparation_ms(&self) -> f64 {
        self.preparation_ms
    }

    /// The pair action (A's velocity first) this robot planned at its last
    /// step, `None` before the first step or when it planned nothing.
    ///
    /// ```
    /// use ladder::scenario::file;
    /// use ladder::search::{SearchConfig, SearchPolicy};
    /// use ladder::sim::{SimConfig, simulate};
    /// let inst = file::named("fig8").unwrap().instance;
    /// let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let sim = SimConfig { step_limit: 20, ..SimConfig::default() };
    /// simulate(&inst, &sim, [&mut a, &mut b]).unwrap();
    /// // Identical robots plan the same pair action.
    /// assert!(a.last_plan().is_some());
    /// assert_eq!(a.last_plan(), b.last_plan());
    /// ```
    pub fn last_plan(&self) -> Option<PairAction> {
        self.last_plan
    }

    /// The cost-to-go field of this robot's current heuristic, if any.
    ///
    /// ```
    /// use ladder::scenario::file;
    /// use ladder::search::{SearchConfig, SearchPolicy};
    /// use ladder::sim::{SimConfig, simulate};
    /// let inst = file::named("fig8").unwrap().instance;
    /// let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
    /// let sim = SimConfig { step_limit: 20, ..SimConfig::default() };
    /// simulate(&inst, &sim, [&mut a, &mut b]).unwrap();
    /// // fig8 has an obstacle: the default heuristic uses the field, shared.
    /// assert!(std::sync::Arc::ptr_eq(a.field().unwrap(), b.field().unwrap()));
    /// ```
    pub fn field(&self) -> Option<&std::sync::Arc<super::ctg::CtgField>> {
        self.mind.as_ref().and_then(|m| m.heuristic.field.as_ref())
    }

    /// The current belief of the partner's maximum speed.
    pub fn partner_speed_belief(&self) -> f64 {
        self.partner_speed
    }

    /// The time at which this robot stopped assuming that its partner
    /// follows its plans (under [`super::partner::PartnerModel::Detect`],
    /// and under [`super::partner::PartnerModel::Identify`] the time the
    /// partner was identified; `None` while it still does, and under the
    /// other models).
    ///
    /// ```
    /// use ladder::search::{SearchConfig, SearchPolicy};
    /// assert_eq!(SearchPolicy::new(SearchConfig::default(), 1.0).partner_switched_at(), None);
    /// ```
    pub fn partner_switched_at(&self) -> Option<u64> {
        self.partner.switched_at
    }

    /// The largest windowed mean error of the plans' partner steps seen so
    /// far, as a fraction of the partner's believed speed (under
    /// [`super::partner::PartnerModel::Detect`], until the switch; else 0).
    ///
    /// ```
    /// use ladder::search::{SearchConfig, SearchPolicy};
    /// assert_eq!(SearchPolicy::new(SearchConfig::default(), 1.0).partner_plan_error(), 0.0);
    /// ```
    pub fn partner_plan_error(&self) -> f64 {
        self.partner
            .detector
            .as_ref()
            .map_or(0.0, |d| d.largest_mean())
    }

    /// How many times the belief was revised.
    pub fn belief_revisions(&self) -> u32 {
        self.revisions
    }

    /// How many times this robot broke a stall (see the type docs).
    pub fn stall_breaks(&self) -> u32 {
        self.stall_breaks
    }

    fn revise_belief(&mut self, obs: &Observation<'_>) {
        let Some((prev, planned)) = self.last else {
            return;
        };
        let moved = (obs.partner_position - prev).norm();
        self.fastest_seen = self.fastest_seen.max(moved);
        let mut belief = self.partner_speed;
        if moved > belief * (1.0 + 1e-9) {
            belief = moved;
        } else if planned.norm() > moved + 1e-6
            && planned.norm() > self.fastest_seen + 1e-6
            && self.fastest_seen > 0.0
        {
            belief = self.fastest_seen;
        }
        if belief != self.partner_speed {
            self.partner_speed = belief;
            self.mind = None;
            self.detector.forget();
            self.revisions += 1;
        }
    }
}

impl SearchPolicy {
    /// Drops the model, the heuristic and the planner when the observed
    /// workspace is not the one they were built for (its bounds, check
    /// parameters or obstacles changed: an obstacle added, moved or
    /// replaced), so that the next decision rebuilds them for the world as
    /// it is. The same obstacles in another list (another stamp, equal
    /// contents) keep them; the model then takes the observed list, so the
    /// next comparison is one word again.
    fn follow_world(&mut self, world: &crate::world::World) {
        if self.mind.as_mut().is_some_and(|m| !m.keep_for_world(world)) {
            self.mind = None;
            self.detector.forget();
        }
    }
}

impl Mind {
    /// Whether this mind may plan in `world`: built for the same
    /// workspace (the same obstacle list by its stamp, or equal obstacles
    /// in another list, which the model then takes so that the next
    /// comparison is one word; the same bounds and check parameters).
    /// `false`: the workspace changed, and the mind must be built again.
    pub(super) fn keep_for_world(&mut self, world: &crate::world::World) -> bool {
        let w = &self.model.world;
        if w.obstacles.stamp() == world.obstacles.stamp()
            && w.bounds == world.bounds
            && w.check == world.check
        {
            return true;
        }
        if w == world {
            self.model.world = world.clone();
            true
        } else {
            false
        }
    }
}

impl Policy for SearchPolicy {
    fn name(&self) -> String {
        format!(
            "search[{}, partner_speed={}]",
            self.config.planner_name(),
            self.partner_speed
        )
    }

    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        if let Some((prev, planned)) = self.last {
            let observed = obs.partner_position - prev;
            // The step a known policy would have taken from the last state
            // (under `PartnerModel::Identify`), from this robot's beliefs
            // with the partner's speed as given.
            let known = self
                .partner
                .wants_known_step(
                    obs.world.obstacles.as_slice().is_empty() && obs.world.bounds.is_none(),
                )
                .zip(self.last_state)
                .map(|(k, last)| {
                    let side = obs.side.partner();
                    let j = side.index();
                    let v = k.predict(
                        &believed_pair(obs, self.initial_partner_speed),
                        side,
                        &last,
                        &obs.goals(),
                        obs.world,
                    );
                    crate::sim::step_robot(last.pos[j], v, obs.partner_goal) - last.pos[j]
                });
            let identified =
                self.partner
                    .observe(obs.t, planned, observed, known, self.partner_speed);
            if identified && self.partner_speed != self.initial_partner_speed {
                // Identified as a known policy, whose speeds are known:
                // back to the given belief, with a model built for it.
                self.partner_speed = self.initial_partner_speed;
                self.mind = None;
            }
        }
        // A known policy's speeds are known: no revision under it.
        if self.config.adapt_partner_speed && !self.partner.by_known_policy() {
            self.revise_belief(obs);
        }
        self.follow_world(obs.world);
        let s = PairState {
            pos: obs.positions(),
        };
        let pair = believed_pair(obs, self.partner_speed);
        let config = &self.config;
        let prep = &mut self.preparation_ms;
        if self.mind.is_none() {
            // A rebuilt model (new beliefs) needs a new own-velocity planner.
            self.partner.own = None;
        }
        let mind = self.mind.get_or_insert_with(|| {
            let m = build_mind(config, pair, obs, s);
            *prep += m.prepared_ms;
            m
        });
        let me_i = obs.side.index();
        if let Some(prediction) = self.partner.prediction() {
            // The partner does not follow the plans: plan the own velocity
            // against its predicted motion ([`super::partner`]).
            let a = super::partner::plan_own(
                &mut self.partner,
                &mind.model,
                &mind.heuristic,
                config,
                &s,
                me_i,
                prediction,
                &mut self.stats,
            );
            self.last_plan = Some(a);
            self.last_state = Some(s);
            self.last = Some((obs.partner_position, a[1 - me_i]));
            return a[me_i];
        }
        // After a stall, read the field at its nodes for a while.
        mind.heuristic.along = config.heuristic.along && obs.t >= self.plain_until;
        let mut action = plan(mind, config, &s, &mut self.stats);
        if let Some(field) = &mind.heuristic.field {
            if self.detector.observe(field.estimate(&s)) && config.stall.plain_hold > 0 {
                self.plain_until = obs.t + 1 + config.stall.plain_hold as u64;
            }
            let escape = self
                .detector
                .escaping()
                .then(|| escape_action(mind, field, &s, &config.stall))
                .flatten();
            if let Some(a) = escape {
                action = Some(a);
                self.escape_steps += 1;
            }
        }
        self.last_plan = action;
        let stalled = self.last_state == Some(s);
        if stalled && action.is_none_or(|a| a[me_i].norm() < 1e-9) {
            action = own_move(mind, &s, me_i).or(action);
            self.stall_breaks += 1;
        }
        self.last_state = Some(s);
        let planned_partner = action.map_or(Vector::zeros(), |a| {
            // What the partner will actually move if it executes the plan (goal landing included).
            let j = obs.side.partner().index();
            crate::sim::step_robot(s.pos[j], a[j], obs.partner_goal) - s.pos[j]
        });
        self.last = Some((obs.partner_position, planned_partner));
        action.map_or(Vector::zeros(), |a| a[obs.side.index()])
    }

    fn planning_stats(&self) -> Option<&PlanningStats> {
        Some(&self.stats)
    }
}

pub use super::central::{CentralHandle, central_pair};
pub use super::offline::{OfflineParams, OfflinePlan, OpenLoop, offline_plan};
