//! What a search robot assumes its partner will do next
//! ([`PartnerModel`], a parameter of [`super::SearchConfig`]).
//!
//! The paper's Sec. 5 lets each robot plan the pair's motion; it says
//! nothing of a partner that runs another algorithm. A distributed search
//! robot plans pair actions and, under [`PartnerModel::Plan`], assumes the
//! partner executes the partner's half of that plan: true of a partner that
//! is an identical search robot, false of ALG1 (paper Sec. 3.1), which
//! computes its own velocity from the state and does not know the plan.
//!
//! The other models plan only this robot's own velocity against a
//! *prediction* of the partner's motion ([`OwnModel`], a
//! [`planners::Domain`] whose actions are own velocities and whose
//! transition moves the partner as predicted):
//!
//! - [`PartnerModel::Observed`]: the partner keeps the velocity it was
//!   observed to have (its displacement over the last step, optionally
//!   blended with the earlier estimate), over the whole lookahead;
//! - [`PartnerModel::Known`]: the partner runs a known policy
//!   ([`KnownPolicy`]); its velocity in every state of the lookahead is that
//!   policy's own output on the observation it would receive there
//!   ([`partner_observation`]);
//! - [`PartnerModel::Detect`]: `Plan` until the partner is seen not to
//!   follow the plans ([`FollowDetector`]: the mean distance between its
//!   planned and its observed step over a window), then `Observed` for the
//!   rest of the run. Two identical search robots follow each other's plans,
//!   so for them this is `Plan`, and their runs are exactly those of `Plan`.
//!
//! - [`PartnerModel::Identify`]: `Plan` until the partner is seen not to
//!   follow the plans; then, if over the same window its steps were those
//!   of a known policy (ALG1 with the paper's constants, evaluated on the
//!   observation the partner had), `Known(ALG1)` for the rest of the run,
//!   with the partner's speed back at the given belief (ALG1's speeds are
//!   known: paper Sec. 3.1); a partner that is neither is still planned for
//!   under `Plan`.
//!
//! Under a known policy the move is chosen by short rollouts of constant
//! own velocities against the policy's predicted motion
//! ([`RolloutParams`], a parameter of [`super::SearchConfig`]).
//!
//! **The default is `Identify`**, chosen by measurement (docs/search.md,
//! "Mixed pairs"; `cargo run --release --example mixed_pairs`). Two
//! identical search robots follow each other's plans exactly, so for them
//! it is `Plan`, run for run (every record of `ladder reproduce` and the
//! bench suites is unchanged). With an ALG1 partner, `Plan` collides on
//! fig8-rotate with the search robot as A (the any-angle field leads the
//! pair to the square's corner, where ALG1 drives into it) and `Identify`
//! reaches; `Observed` and `Detect` are worse than `Plan` (a partner that
//! keeps its velocity is a poor prediction of ALG1, whose velocity turns
//! with the ladder). An identification rather than `Known(ALG1)` as the
//! default, because a default cannot assume the partner's algorithm.

use super::model::{LadderModel, PairAction, StateKey};
use crate::model::{PairState, Point, Side, Vector};
use crate::policy::{Alg1, Alg1Params, Observation, Policy, clamp_length};
use crate::sim::step_robot;
use planners::{Domain, Successor};
use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// A policy a search robot may know its partner runs.
///
/// ```
/// use ladder::search::KnownPolicy;
/// let k = KnownPolicy::Alg1(Default::default());
/// assert_eq!(k.name(), "alg1");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum KnownPolicy {
    /// ALG1 of paper Sec. 3.1 with these constants; the partner's ALG1
    /// knows this robot's true speed (ALG1 assumes both speeds known).
    Alg1(Alg1Params),
}

impl KnownPolicy {
    /// The velocity the partner's policy outputs on `obs` (the partner's
    /// observation), computed by that policy's own code, clamped to
    /// `obs.max_speed` as the simulator does. `own_speed` is this robot's
    /// maximum speed (what the partner's policy knows of it).
    ///
    /// ```
    /// use ladder::search::partner::KnownPolicy;
    /// use ladder::policy::{Alg1, Observation, Policy};
    /// use ladder::model::{Point, Side, Vector};
    /// use ladder::world::World;
    /// let w = World::free();
    /// let obs = Observation { t: 0, side: Side::B, position: Point::new(0.0, 100.0),
    ///     goal: Point::new(200.0, 100.0), max_speed: 1.0, radius: 10.0, offset: Vector::zeros(),
    ///     partner_position: Point::new(0.0, 0.0), partner_goal: Point::new(200.0, 0.0),
    ///     ladder_length: 100.0, world: &w };
    /// let k = KnownPolicy::Alg1(Default::default());
    /// // Exactly what ALG1 itself does.
    /// assert_eq!(k.velocity(&obs, 1.0), Alg1::new(Default::default(), 1.0).decide(&obs));
    /// ```
    pub fn velocity(&self, obs: &Observation<'_>, own_speed: f64) -> Vector {
        let v = match self {
            KnownPolicy::Alg1(p) => Alg1::new(*p, own_speed).decide(obs),
        };
        clamp_length(v, obs.max_speed)
    }

    /// The velocity of the partner on side `partner` in state `s` when it
    /// runs this policy, from what this robot believes (`pair`: the robots'
    /// radii and speeds, the ladder; `goals`: A's and B's): the policy's
    /// output on the observation the partner receives there
    /// ([`partner_observation`]).
    ///
    /// ```
    /// use ladder::search::partner::KnownPolicy;
    /// use ladder::model::{Pair, PairState, Point, Side};
    /// use ladder::world::World;
    /// let pair = Pair::new(1.0, 1.0, 100.0).unwrap();
    /// let s = PairState::new(Point::new(0.0, 0.0), Point::new(0.0, 100.0));
    /// let goals = [Point::new(200.0, 0.0), Point::new(200.0, 100.0)];
    /// let k = KnownPolicy::Alg1(Default::default());
    /// // ALG1's B translates straight to its goal at full speed.
    /// let v = k.predict(&pair, Side::B, &s, &goals, &World::free());
    /// assert!((v.x - 1.0).abs() < 1e-12 && v.y.abs() < 1e-12);
    /// ```
    pub fn predict(
        &self,
        pair: &crate::model::Pair,
        partner: Side,
        s: &PairState,
        goals: &[Point; 2],
        world: &crate::world::World,
    ) -> Vector {
        let (j, i) = (partner.index(), partner.partner().index());
        let obs = partner_observation(
            partner,
            s,
            goals,
            pair.robots[j].max_speed,
            pair.robots[j].radius,
            pair.ladder_length,
            world,
        );
        self.velocity(&obs, pair.robots[i].max_speed)
    }

    /// A short name, e.g. `alg1`.
    ///
    /// ```
    /// use ladder::search::partner::KnownPolicy;
    /// assert_eq!(KnownPolicy::Alg1(Default::default()).name(), "alg1");
    /// ```
    pub fn name(&self) -> &'static str {
        match self {
            KnownPolicy::Alg1(_) => "alg1",
        }
    }
}

/// When a robot under [`PartnerModel::Detect`] stops trusting its plans
/// for the partner.
///
/// ```
/// let d = ladder::search::partner::DetectParams::default();
/// assert_eq!((d.window, d.threshold, d.blend), (8, 0.25, 1.0));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct DetectParams {
    /// Steps over which the prediction error of `Plan` is averaged
    /// (default: `8`).
    pub window: usize,
    /// Mean distance between the partner's planned and observed step over
    /// the window, as a fraction of the partner's believed speed, above
    /// which the partner is taken not to follow the plans (default:
    /// `0.25`: two identical search robots show no error at all on
    /// fig8-rotate, corridor-460 and den312d-room, ALG1 passes it within the
    /// first window on fig8-rotate).
    pub threshold: f64,
    /// The blend of [`PartnerModel::Observed`] used after the switch
    /// (default: `1`).
    pub blend: f64,
}

impl Default for DetectParams {
    fn default() -> Self {
        DetectParams {
            window: 8,
            threshold: 0.25,
            blend: 1.0,
        }
    }
}

/// When a robot under [`PartnerModel::Identify`] takes its partner to run
/// a known policy.
///
/// The paper is silent (its Sec. 5 pairs only search robots); the values
/// are chosen so that two identical search robots never switch (their plan
/// error is exactly 0) and an ALG1 partner is recognized within the first
/// window (its steps equal ALG1's output on the partner's observation, to
/// rounding, while they miss the plan by more than a quarter of its speed).
///
/// ```
/// let p = ladder::search::partner::IdentifyParams::default();
/// assert_eq!((p.window, p.threshold, p.tolerance, p.in_free_space), (8, 0.25, 0.05, false));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IdentifyParams {
    /// Steps over which both errors are averaged (default: `8`).
    pub window: usize,
    /// Mean distance between the partner's planned and observed step, as a
    /// fraction of its believed speed, above which the partner is taken not
    /// to follow the plans (default: `0.25`, as [`DetectParams`]).
    pub threshold: f64,
    /// Mean distance between the step a known policy would have taken and
    /// the observed step, as a fraction of the believed speed, at or below
    /// which the partner is taken to run that policy (default: `0.05`:
    /// sensing noise or slip of a few percent still matches, a partner that
    /// does something else does not).
    pub tolerance: f64,
    /// Whether to identify at all in a workspace with neither obstacles
    /// nor bounds (default: `false`). There the own half of the pair's plan
    /// was measured better with an ALG1 partner than planning against
    /// ALG1's predicted motion (ALG1 (A) + search (B), `ladder bench
    /// default`: fig3-L200 205/206 against 215, fig6 219 against 320), and
    /// there is nothing ALG1 could drive the pair into.
    pub in_free_space: bool,
}

impl Default for IdentifyParams {
    fn default() -> Self {
        IdentifyParams {
            window: 8,
            threshold: 0.25,
            tolerance: 0.05,
            in_free_space: false,
        }
    }
}

/// What a search robot assumes its partner does (see the [module
/// docs](self)).
///
/// ```
/// use ladder::search::{PartnerModel, SearchConfig};
/// let c = SearchConfig { partner: PartnerModel::parse("alg1").unwrap(), ..SearchConfig::default() };
/// assert!(matches!(c.partner, PartnerModel::Known(_)));
/// assert!(matches!(SearchConfig::default().partner, PartnerModel::Identify(_)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PartnerModel {
    /// The partner executes its half of this robot's plan (the model of
    /// paper Sec. 5, right for a partner that is an identical search robot).
    Plan,
    /// The partner keeps its observed velocity: after each step the
    /// estimate becomes `blend * observed + (1 - blend) * estimate`
    /// (`blend` in (0, 1]; 1 is the last step's displacement).
    Observed {
        /// The weight of the newest observation.
        blend: f64,
    },
    /// The partner runs this policy, and its velocity is predicted from the
    /// state by the policy's own code.
    Known(KnownPolicy),
    /// `Plan` until the partner is seen not to follow it, then `Observed`.
    Detect(DetectParams),
    /// `Plan` until the partner is seen not to follow it; then, if its
    /// steps over the same window were those of a known policy
    /// ([`KnownPolicy`]: ALG1 with the paper's constants), `Known(that
    /// policy)` for the rest of the run, and otherwise `Plan` still (see
    /// [`IdentifyParams`]).
    Identify(IdentifyParams),
}

impl Default for PartnerModel {
    /// `Identify` with its default parameters (see the [module docs](self)
    /// for why).
    ///
    /// ```
    /// use ladder::search::partner::{IdentifyParams, PartnerModel};
    /// assert_eq!(PartnerModel::default(), PartnerModel::Identify(IdentifyParams::default()));
    /// ```
    fn default() -> Self {
        PartnerModel::Identify(IdentifyParams::default())
    }
}

impl PartnerModel {
    /// Parses the registry's form: `plan` (the default), `observed`
    /// (blend 1), `detect` (with [`DetectParams::default`]), `identify`
    /// (with [`IdentifyParams::default`]), `alg1` (known
    /// ALG1 with the paper's constants).
    ///
    /// ```
    /// use ladder::search::partner::{KnownPolicy, PartnerModel};
    /// assert_eq!(PartnerModel::parse("plan"), Some(PartnerModel::Plan));
    /// assert_eq!(PartnerModel::parse("alg1"), Some(PartnerModel::Known(KnownPolicy::Alg1(Default::default()))));
    /// assert_eq!(PartnerModel::parse("psychic"), None);
    /// ```
    pub fn parse(s: &str) -> Option<PartnerModel> {
        match s {
            "plan" => Some(PartnerModel::Plan),
            "observed" => Some(PartnerModel::Observed { blend: 1.0 }),
            "detect" => Some(PartnerModel::Detect(DetectParams::default())),
            "identify" => Some(PartnerModel::Identify(IdentifyParams::default())),
            "alg1" => Some(PartnerModel::Known(
                KnownPolicy::Alg1(Alg1Params::default()),
            )),
            _ => None,
        }
    }

    /// The names [`PartnerModel::parse`] knows.
    ///
    /// ```
    /// use ladder::search::partner::PartnerModel;
    /// assert!(PartnerModel::NAMES.iter().all(|n| PartnerModel::parse(n).is_some()));
    /// ```
    pub const NAMES: &'static [&'static str] = &["plan", "observed", "detect", "identify", "alg1"];
}

/// The observation the partner (on side `partner`) receives in state `s`,
/// as the simulator builds it ([`crate::sim::Instance::observe`]), from
/// what this robot believes: the partner's speed and radius.
///
/// ```
/// use ladder::search::partner::partner_observation;
/// use ladder::model::{PairState, Point, Side};
/// use ladder::world::World;
/// let w = World::free();
/// let s = PairState::new(Point::new(0.0, 0.0), Point::new(110.0, 0.0));
/// let goals = [Point::new(0.0, 50.0), Point::new(110.0, 50.0)];
/// let o = partner_observation(Side::B, &s, &goals, 2.0, 10.0, 100.0, &w);
/// assert_eq!((o.position, o.partner_position, o.max_speed), (s.pos[1], s.pos[0], 2.0));
/// assert_eq!(o.offset.x, -5.0); // B's tip points back to A: the ladder is too short
/// ```
pub fn partner_observation<'w>(
    partner: Side,
    s: &PairState,
    goals: &[Point; 2],
    speed: f64,
    radius: f64,
    ladder_length: f64,
    world: &'w crate::world::World,
) -> Observation<'w> {
    let (j, i) = (partner.index(), partner.partner().index());
    Observation {
        t: 0,
        side: partner,
        position: s.pos[j],
        goal: goals[j],
        max_speed: speed,
        radius,
        offset: s.offset_vector(partner, ladder_length),
        partner_position: s.pos[i],
        partner_goal: goals[i],
        ladder_length,
        world,
    }
}

/// The follower moves of [`OwnModel`] put this robot at the distance
/// `l + 2 k m` from the partner's predicted position, for each `k` here,
/// where `m` is the largest offset the model allows (the radius less the
/// offset margin): `k = 0` keeps the ladder's length, `k < 0` pushes the
/// partner through the ladder, `k > 0` pulls it. A partner such as ALG1
/// reacts to the offset (its vector `h = s o`, paper Sec. 3.1), so pushing
/// and pulling are how a robot steers it.
///
/// ```
/// assert_eq!(ladder::search::partner::STRETCH_LEVELS[0], 0.0);
/// ```
pub const STRETCH_LEVELS: [f64; 5] = [0.0, -0.9, 0.9, -0.5, 0.5];

/// How [`OwnModel`] moves the partner.
///
/// ```
/// use ladder::search::partner::Prediction;
/// use ladder::model::Vector;
/// let p = Prediction::Velocity(Vector::new(1.0, 0.0));
/// assert_ne!(p, Prediction::Velocity(Vector::zeros()));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Prediction {
    /// A fixed velocity in every state.
    Velocity(Vector),
    /// The known policy's output in each state.
    Policy(KnownPolicy),
}

/// The pair's model as seen by one robot that controls only its own
/// velocity: the partner moves as predicted.
///
/// - **State, key, goal, validity**: those of the pair model
///   ([`LadderModel`]).
/// - **Action**: a pair action whose partner half is the predicted partner
///   step. The own halves are: those of the pair model's action set (own
///   leader moves, pivots, descent velocities, ...), the follower moves
///   that put this robot at distance l from the partner's predicted
///   position along the ladder's direction turned by each of the model's
///   turn levels, and standing still (not a self-loop when the partner
///   moves).
/// - **Transition**: [`step_robot`] for both, as the simulator.
///
/// ```
/// use ladder::search::partner::{OwnModel, Prediction};
/// use ladder::search::{LadderModel, ModelParams};
/// use ladder::model::{Pair, PairState, Point, Vector};
/// use ladder::world::World;
/// use planners::Domain;
/// let pair = Pair::new(1.0, 1.0, 100.0).unwrap();
/// let base = LadderModel { pair, world: World::free(),
///     goal: PairState::new(Point::new(200.0, 0.0), Point::new(200.0, 100.0)),
///     params: ModelParams::default(), guide: None, clearance: None,
///     memo: Default::default() };
/// let m = OwnModel { base, me: 0, prediction: Prediction::Velocity(Vector::new(1.0, 0.0)) };
/// let s = PairState::new(Point::new(0.0, 0.0), Point::new(0.0, 100.0));
/// let mut out = Vec::new();
/// m.successors(&s, &mut out);
/// // The partner (B) moves as predicted in every successor.
/// assert!(!out.is_empty() && out.iter().all(|x| x.state.pos[1] == Point::new(1.0, 100.0)));
/// ```
#[derive(Debug, Clone)]
pub struct OwnModel {
    /// The pair model (this robot's beliefs).
    pub base: LadderModel,
    /// This robot's index (0 for A, 1 for B).
    pub me: usize,
    /// The partner's motion.
    pub prediction: Prediction,
}

impl OwnModel {
    /// The partner's predicted velocity in state `s`.
    ///
    /// ```
    /// use ladder::search::partner::{KnownPolicy, OwnModel, Prediction};
    /// use ladder::search::{LadderModel, ModelParams};
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::world::World;
    /// let pair = Pair::new(1.0, 1.0, 100.0).unwrap();
    /// let base = LadderModel { pair, world: World::free(),
    ///     goal: PairState::new(Point::new(200.0, 0.0), Point::new(200.0, 100.0)),
    ///     params: ModelParams::default(), guide: None, clearance: None,
    ///     memo: Default::default() };
    /// let m = OwnModel { base, me: 0, prediction: Prediction::Policy(KnownPolicy::Alg1(Default::default())) };
    /// let s = PairState::new(Point::new(0.0, 0.0), Point::new(0.0, 100.0));
    /// // ALG1's B translates straight to its goal at full speed.
    /// assert!((m.partner_velocity(&s).x - 1.0).abs() < 1e-12);
    /// ```
    pub fn partner_velocity(&self, s: &PairState) -> Vector {
        let j = 1 - self.me;
        let speed = self.base.pair.robots[j].max_speed;
        match self.prediction {
            Prediction::Velocity(v) => clamp_length(v, speed),
            Prediction::Policy(k) => {
                let side = if j == 0 { Side::A } else { Side::B };
                k.predict(
                    &self.base.pair,
                    side,
                    s,
                    &self.base.goal.pos,
                    &self.base.world,
                )
            }
        }
    }

    /// The partner's predicted position after one step from `s` (its
    /// predicted velocity, landing on its goal as the simulator does).
    fn partner_next(&self, s: &PairState) -> Point {
        let j = 1 - self.me;
        step_robot(s.pos[j], self.partner_velocity(s), self.base.goal.pos[j])
    }

    /// Every own velocity considered in `s` (see the type docs), without
    /// duplicates, in a fixed order; `partner_next` is the partner's
    /// predicted position.
    fn own_velocities(&self, s: &PairState, partner_next: Point, out: &mut Vec<Vector>) {
        let (i, j) = (self.me, 1 - self.me);
        let l = self.base.pair.ladder_length;
        let speed = self.base.pair.robots[i].max_speed;
        let mut pairs = Vec::with_capacity(self.base.params.actions.len() + 3);
        self.base.actions(s, &mut pairs);
        out.clear();
        out.push(Vector::zeros());
        let d = s.pos[i] - s.pos[j];
        let n = d.norm();
        let dir = if n > 1e-12 { d / n } else { Vector::x() };
        let max_turn = (speed / l).min(std::f64::consts::FRAC_PI_2);
        let radius = self.base.pair.robots[0]
            .radius
            .min(self.base.pair.robots[1].radius);
        let slack = (radius - self.base.params.offset_margin).max(0.0);
        for &k in &STRETCH_LEVELS {
            for &t in &self.base.params.actions.turn_levels {
                let (sn, cs) = (t * max_turn).sin_cos();
                let r = Vector::new(cs * dir.x - sn * dir.y, sn * dir.x + cs * dir.y);
                let d = l + 2.0 * k * slack;
                out.push(clamp_length(partner_next + r * d - s.pos[i], speed));
            }
        }
        out.extend(pairs.iter().map(|a| a[i]));
        // Drop exact duplicates, keeping the first of each.
        let mut seen: Vec<Vector> = Vec::with_capacity(out.len());
        out.retain(|v| {
            let dup = seen.iter().any(|w| (w - v).norm() < 1e-12);
            if !dup {
                seen.push(*v);
            }
            !dup
        });
    }
}

impl Domain for OwnModel {
    type State = PairState;
    type Key = StateKey;
    type Action = PairAction;

    fn key(&self, s: &PairState) -> StateKey {
        self.base.state_key(s)
    }

    fn successors(&self, s: &PairState, out: &mut Vec<Successor<PairState, PairAction>>) {
        let (i, j) = (self.me, 1 - self.me);
        let goal = self.base.goal.pos;
        let partner_next = self.partner_next(s);
        let mut own = Vec::new();
        self.own_velocities(s, partner_next, &mut own);
        for v in own {
            let mut next = *s;
            next.pos[i] = step_robot(s.pos[i], v, goal[i]);
            next.pos[j] = partner_next;
            if next != *s && self.base.valid(s, &next) {
                let mut action = [Vector::zeros(); 2];
                action[i] = next.pos[i] - s.pos[i];
                action[j] = partner_next - s.pos[j];
                out.push(Successor {
                    state: next,
                    action,
                    cost: 1.0,
                });
            }
        }
    }

    fn is_goal(&self, s: &PairState) -> bool {
        self.base.at_goal(s)
    }
}

/// Whether a partner follows this robot's plans: the distance between the
/// step the plan gave the partner and the step it was observed to take,
/// averaged over a window.
///
/// ```
/// use ladder::search::partner::{DetectParams, FollowDetector};
/// use ladder::model::Vector;
/// let mut d = FollowDetector::new(DetectParams::default());
/// let v = Vector::new(1.0, 0.0);
/// for _ in 0..20 {
///     assert!(!d.observe(v, v, 1.0)); // follows exactly
/// }
/// // Moves half a unit off the plan each step: detected once the window's
/// // mean error passes a quarter of the speed (after 5 of 8 steps).
/// let hits: Vec<bool> = (0..8).map(|_| d.observe(v, Vector::new(0.5, 0.0), 1.0)).collect();
/// assert_eq!(hits.iter().position(|h| *h), Some(4));
/// ```
#[derive(Debug, Clone)]
pub struct FollowDetector {
    params: DetectParams,
    errors: VecDeque<f64>,
    largest_mean: f64,
}

impl FollowDetector {
    /// A detector with no history.
    ///
    /// ```
    /// use ladder::search::partner::FollowDetector;
    /// assert_eq!(FollowDetector::new(Default::default()).largest_mean(), 0.0);
    /// ```
    pub fn new(params: DetectParams) -> FollowDetector {
        FollowDetector {
            params,
            errors: VecDeque::with_capacity(params.window + 1),
            largest_mean: 0.0,
        }
    }

    /// Records one step: the partner's `planned` and `observed`
    /// displacement and its believed `speed`; `true` when the window is full
    /// and its mean error exceeds the threshold.
    ///
    /// ```
    /// use ladder::search::partner::{DetectParams, FollowDetector};
    /// use ladder::model::Vector;
    /// let mut d = FollowDetector::new(DetectParams { window: 1, ..Default::default() });
    /// assert!(d.observe(Vector::new(1.0, 0.0), Vector::zeros(), 1.0));
    /// ```
    pub fn observe(&mut self, planned: Vector, observed: Vector, speed: f64) -> bool {
        let w = self.params.window.max(1);
        self.errors.push_back((planned - observed).norm());
        if self.errors.len() > w {
            self.errors.pop_front();
        }
        let Some(mean) = self.window_mean(speed) else {
            return false;
        };
        self.largest_mean = self.largest_mean.max(mean);
        mean > self.params.threshold
    }

    /// The largest windowed mean error seen, as a fraction of the speed
    /// (0 before the first full window).
    ///
    /// ```
    /// use ladder::search::partner::{DetectParams, FollowDetector};
    /// use ladder::model::Vector;
    /// let mut d = FollowDetector::new(DetectParams { window: 2, ..Default::default() });
    /// d.observe(Vector::zeros(), Vector::new(0.2, 0.0), 1.0);
    /// d.observe(Vector::zeros(), Vector::zeros(), 1.0);
    /// assert!((d.largest_mean() - 0.1).abs() < 1e-12);
    /// ```
    pub fn largest_mean(&self) -> f64 {
        self.largest_mean
    }

    /// The mean error of the last full window, as a fraction of `speed`
    /// (`None` before the window is full).
    ///
    /// ```
    /// use ladder::search::partner::{DetectParams, FollowDetector};
    /// use ladder::model::Vector;
    /// let mut d = FollowDetector::new(DetectParams { window: 2, ..Default::default() });
    /// d.observe(Vector::zeros(), Vector::new(0.2, 0.0), 1.0);
    /// assert_eq!(d.window_mean(1.0), None);
    /// d.observe(Vector::zeros(), Vector::zeros(), 1.0);
    /// assert!((d.window_mean(2.0).unwrap() - 0.05).abs() < 1e-12);
    /// ```
    pub fn window_mean(&self, speed: f64) -> Option<f64> {
        let w = self.params.window.max(1);
        (self.errors.len() >= w)
            .then(|| self.errors.iter().sum::<f64>() / w as f64 / speed.max(1e-12))
    }
}

/// A search robot's state of its partner model: the detector, the
/// velocity estimate, and the own-velocity planner once it plans alone.
pub(crate) struct PartnerTracker {
    pub(crate) model: PartnerModel,
    pub(crate) detector: Option<FollowDetector>,
    /// Under `Identify`: the errors of the known policy's predicted steps.
    pub(crate) known_errors: Option<FollowDetector>,
    /// The time of the switch from `Plan` (under `Detect` and `Identify`).
    pub(crate) switched_at: Option<u64>,
    /// The partner's estimated velocity (for `Observed`).
    pub(crate) estimate: Option<Vector>,
    /// The own-velocity model and planner, built on first use.
    pub(crate) own: Option<(
        OwnModel,
        Box<dyn planners::RealTimePlanner<OwnModel> + Send>,
    )>,
}

impl PartnerTracker {
    pub(crate) fn new(model: PartnerModel) -> PartnerTracker {
        PartnerTracker {
            model,
            detector: match model {
                PartnerModel::Detect(p) => Some(FollowDetector::new(p)),
                PartnerModel::Identify(p) => Some(FollowDetector::new(DetectParams {
                    window: p.window,
                    threshold: p.threshold,
                    blend: 1.0,
                })),
                _ => None,
            },
            known_errors: match model {
                PartnerModel::Identify(p) => Some(FollowDetector::new(DetectParams {
                    window: p.window,
                    threshold: p.tolerance,
                    blend: 1.0,
                })),
                _ => None,
            },
            switched_at: None,
            estimate: None,
            own: None,
        }
    }

    /// The known policy `Identify` tests the partner against.
    const CANDIDATE: KnownPolicy = KnownPolicy::Alg1(Alg1Params::PAPER);

    /// The known policy whose step [`PartnerTracker::observe`] wants
    /// (under `Identify`, until the partner is identified).
    /// `free_space`: the workspace has neither obstacles nor bounds.
    pub(crate) fn wants_known_step(&self, free_space: bool) -> Option<KnownPolicy> {
        match self.model {
            PartnerModel::Identify(p)
                if self.switched_at.is_none() && (p.in_free_space || !free_space) =>
            {
                Some(Self::CANDIDATE)
            }
            _ => None,
        }
    }

    /// Records the partner's last step (`planned`: what this robot's model
    /// predicted; `observed`: what it did; `known`: the step the known
    /// policy of [`PartnerTracker::wants_known_step`] would have taken);
    /// `true` if by this step the partner was identified as running it.
    pub(crate) fn observe(
        &mut self,
        t: u64,
        planned: Vector,
        observed: Vector,
        known: Option<Vector>,
        speed: f64,
    ) -> bool {
        let blend = match self.model {
            PartnerModel::Observed { blend } => blend,
            PartnerModel::Detect(p) => p.blend,
            _ => 1.0,
        };
        self.estimate = Some(match self.estimate {
            Some(e) => observed * blend + e * (1.0 - blend),
            None => observed,
        });
        if let (Some(k), Some(e)) = (known, &mut self.known_errors) {
            e.observe(k, observed, speed);
        }
        if self.switched_at.is_none()
            && let Some(d) = &mut self.detector
            && d.observe(planned, observed, speed)
        {
            match (self.model, &self.known_errors) {
                (PartnerModel::Identify(p), Some(e)) => {
                    // Identified only if the known policy explains the same window.
                    if e.window_mean(speed).is_some_and(|m| m <= p.tolerance) {
                        self.switched_at = Some(t);
                        return true;
                    }
                }
                _ => self.switched_at = Some(t),
            }
        }
        false
    }

    /// Whether the partner is predicted by a known policy (under `Known`,
    /// or under `Identify` once identified): its speeds are then known.
    pub(crate) fn by_known_policy(&self) -> bool {
        matches!(self.prediction(), Some(Prediction::Policy(_)))
    }

    /// How the partner is predicted now; `None` under `Plan`.
    pub(crate) fn prediction(&self) -> Option<Prediction> {
        match self.model {
            PartnerModel::Plan => None,
            PartnerModel::Known(k) => Some(Prediction::Policy(k)),
            PartnerModel::Observed { .. } => Some(Prediction::Velocity(
                self.estimate.unwrap_or_else(Vector::zeros),
            )),
            PartnerModel::Detect(_) => self
                .switched_at
                .map(|_| Prediction::Velocity(self.estimate.unwrap_or_else(Vector::zeros))),
            PartnerModel::Identify(_) => self
                .switched_at
                .map(|_| Prediction::Policy(Self::CANDIDATE)),
        }
    }
}

/// A fresh planner of kind `kind` for [`OwnModel`] (as
/// [`super::PlannerKind::build`] for the pair model).
pub(crate) fn own_planner(
    kind: super::PlannerKind,
    budget: u64,
) -> Box<dyn planners::RealTimePlanner<OwnModel> + Send> {
    use super::PlannerKind;
    let depth = u32::try_from(budget).unwrap_or(u32::MAX).max(1);
    match kind {
        PlannerKind::Lrta => Box::new(planners::Lrta::new(depth)),
        PlannerKind::Rta => Box::new(planners::Rta::new(depth)),
        PlannerKind::LssLrta => Box::new(planners::LssLrta::new(budget)),
        PlannerKind::Rtaa => Box::new(planners::Rtaa::new(budget)),
        PlannerKind::Tba => Box::new(planners::Tba::new(budget)),
    }
}

impl OwnModel {
    /// The follower move that keeps the ladder's length towards the
    /// partner's predicted position (the fallback when the planner finds
    /// nothing), or standing still if that move collides.
    fn keep_ladder(&self, s: &PairState) -> PairAction {
        let (i, j) = (self.me, 1 - self.me);
        let goal = self.base.goal.pos;
        let partner_next = self.partner_next(s);
        let d = s.pos[i] - s.pos[j];
        let dir = if d.norm() > 1e-12 {
            d / d.norm()
        } else {
            Vector::x()
        };
        let v = clamp_length(
            partner_next + dir * self.base.pair.ladder_length - s.pos[i],
            self.base.pair.robots[i].max_speed,
        );
        let mut next = *s;
        next.pos[i] = step_robot(s.pos[i], v, goal[i]);
        next.pos[j] = partner_next;
        let mut a = [Vector::zeros(); 2];
        a[j] = partner_next - s.pos[j];
        if self
            .base
            .world
            .check_step(&self.base.pair, s, &next)
            .is_none()
        {
            a[i] = next.pos[i] - s.pos[i];
        }
        a
    }
}

/// Plans this robot's own velocity against `prediction` (see [`OwnModel`])
/// with the configured planner and budget; as the pair planner, a planner
/// that finds nothing reachable forgets what it learned and plans once
/// more, and then the robot keeps the ladder's length
/// ([`OwnModel::keep_ladder`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn plan_own(
    tracker: &mut PartnerTracker,
    base: &LadderModel,
    heuristic: &super::PairHeuristic,
    config: &super::SearchConfig,
    s: &PairState,
    me: usize,
    prediction: Prediction,
    stats: &mut crate::policy::PlanningStats,
) -> PairAction {
    use planners::{Budget, Deadline, Either, Expansions, Status};
    let t0 = std::time::Instant::now();
    let (model, planner) = tracker.own.get_or_insert_with(|| {
        (
            OwnModel {
                base: base.clone(),
                me,
                prediction,
            },
            own_planner(config.planner, config.budget()),
        )
    });
    model.prediction = prediction;
    let once = |planner: &mut Box<dyn planners::RealTimePlanner<OwnModel> + Send>| {
        let mut expansions = Expansions(config.expansions_per_move);
        match config.deadline_ms {
            Some(ms) => {
                let mut b = Either(
                    expansions,
                    Deadline::after(std::time::Duration::from_secs_f64(ms / 1000.0)),
                );
                planner.next_action(model, s, heuristic, &mut b as &mut dyn Budget)
            }
            None => planner.next_action(model, s, heuristic, &mut expansions),
        }
    };
    let mut outcome = once(planner);
    let mut expanded = outcome.stats.expanded;
    if outcome.status == Status::Unreachable {
        planner.reset();
        outcome = once(planner);
        expanded += outcome.stats.expanded;
    }
    let planned = match outcome.status {
        Status::Reached | Status::Partial => outcome.actions.first().copied(),
        _ => None,
    };
    let action = match prediction {
        Prediction::Policy(_) if config.rollout.horizon > 0 => {
            model.rollout_choice(heuristic, s, planned, &config.rollout)
        }
        _ => planned,
    };
    stats.record(expanded, t0.elapsed().as_secs_f64() * 1e3);
    action.unwrap_or_else(|| model.keep_ladder(s))
}

/// Rollouts of constant own velocities against a partner that runs a
/// known policy.
///
/// Under a known partner policy (`Known`, or `Identify` once it has
/// identified ALG1) the robot's move is the planner's action or another
/// own velocity, whichever scores best over a short rollout: for each
/// candidate (the planner's action, standing still, and `headings`
/// full-speed headings) the pair is simulated for `horizon` steps, the
/// robot holding the candidate velocity (standing once the model rejects
/// it) and the partner moving by the known policy's rule; the score is the
/// horizon plus the heuristic at the end (the time to the goal where it is
/// reached first). The move is re-chosen every step. This is a rollout in
/// the sense of Bertsekas, Tsitsiklis and Wu (1997, "Rollout algorithms for
/// combinatorial optimization"), with constant velocities as the base
/// policy and the cooperating pair's cost-to-go as the terminal cost.
///
/// Why: the planner's lookahead of 16 expansions reaches about one step,
/// and one step of a partner that follows its own rule (ALG1 turns the
/// ladder the short way from the start) raises the cooperating pair's
/// cost-to-go whatever this robot does; the planner then holds still to
/// slow the partner down (ALG1 slows the robot nearer its goal). Over 20
/// steps the rollout sees that moving with the partner's turn pays. The
/// paper is silent (its Sec. 5 pairs only search robots). A search pair
/// never predicts by a known policy, so its runs do not change.
///
/// Chosen on fig8, corridor-460 and den312d-room and on 17 seeded scenes
/// of `unseen3` (both orders with ALG1) among horizons 0, 10, 20 and 40;
/// measured on fig8-rotate (docs/search.md, "Mixed pairs").
///
/// ```
/// let r = ladder::search::partner::RolloutParams::default();
/// assert_eq!((r.horizon, r.headings), (20, 16));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RolloutParams {
    /// Steps of each rollout; 0 turns rollouts off (default: `20`).
    pub horizon: u32,
    /// Full-speed headings tried, evenly spaced from the x axis (default:
    /// `16`).
    pub headings: u32,
}

impl Default for RolloutParams {
    fn default() -> Self {
        RolloutParams {
            horizon: 20,
            headings: 16,
        }
    }
}

impl OwnModel {
    /// The score of holding own velocity `v` from `s` for `horizon` steps
    /// while the partner moves as predicted: `horizon` plus the heuristic
    /// at the end (the time to the goal if it is reached first). A step
    /// the model rejects ends the own motion (the robot then stands); a
    /// standing step it rejects ends the rollout there. `None` if the
    /// first step is rejected.
    fn rollout(
        &self,
        heuristic: &super::PairHeuristic,
        s: &PairState,
        v: Vector,
        horizon: u32,
    ) -> Option<f64> {
        use planners::Heuristic;
        let (i, j) = (self.me, 1 - self.me);
        let goal = self.base.goal.pos;
        let mut x = *s;
        let mut own = v;
        for step in 0..horizon {
            if self.base.at_goal(&x) {
                return Some(f64::from(step));
            }
            let mut next = x;
            next.pos[j] = self.partner_next(&x);
            next.pos[i] = step_robot(x.pos[i], own, goal[i]);
            if !self.base.valid(&x, &next) {
                if step == 0 {
                    return None;
                }
                own = Vector::zeros();
                next.pos[i] = x.pos[i];
                if !self.base.valid(&x, &next) {
                    break;
                }
            }
            x = next;
        }
        Some(f64::from(horizon) + heuristic.estimate(&x))
    }

    /// The own action of the best rollout: among the planner's action
    /// (`planned`, kept on ties), standing still and `headings` full-speed
    /// headings, the one whose [`rollout`](Self::rollout) scores lowest.
    fn rollout_choice(
        &self,
        heuristic: &super::PairHeuristic,
        s: &PairState,
        planned: Option<PairAction>,
        params: &RolloutParams,
    ) -> Option<PairAction> {
        let (i, j) = (self.me, 1 - self.me);
        let goal = self.base.goal.pos;
        let speed = self.base.pair.robots[i].max_speed;
        let partner_next = self.partner_next(s);
        let mut candidates: Vec<Vector> = Vec::with_capacity(params.headings as usize + 2);
        if let Some(a) = planned {
            candidates.push(a[i]);
        }
        candidates.push(Vector::zeros());
        for k in 0..params.headings {
            let th = std::f64::consts::TAU * f64::from(k) / f64::from(params.headings);
            candidates.push(Vector::new(th.cos(), th.sin()) * speed);
        }
        let mut best: Option<(f64, Vector)> = None;
        for v in candidates {
            if let Some(score) = self.rollout(heuristic, s, v, params.horizon)
                && best.is_none_or(|(b, _)| score < b)
            {
                best = Some((score, v));
            }
        }
        let (_, v) = best?;
        let mut a = [Vector::zeros(); 2];
        a[i] = step_robot(s.pos[i], v, goal[i]) - s.pos[i];
        a[j] = partner_next - s.pos[j];
        Some(a)
    }
}
