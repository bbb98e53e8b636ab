//! The lock-step simulator (paper Sec. 2).
//!
//! Time is discrete, t = 0, 1, ... At each t both robots decide on the same
//! snapshot, then both move with their velocities for unit time. The
//! simulator owns the true state: it clamps each commanded velocity to the
//! robot's maximum speed (counting such clamps; a correct policy never needs
//! one), applies optional seeded perturbations, moves both robots, and checks
//! the offset and the workspace.
//!
//! Goal handling (chosen because it reproduces the paper's numbers; the paper
//! is silent): a robot whose goal lies within its step (`0 < |goal - p| <= |v|`)
//! lands exactly on the goal; a robot standing on its goal still obeys its
//! policy; the run finishes at the first t at which both robots are within
//! [`SimConfig::finish_tolerance`] of their goals, or both lie in the
//! optional [`SimConfig::finish_region`].

use crate::model::{ModelError, Pair, PairState, Point, Side, Vector};
use crate::policy::{Observation, Policy};
use crate::world::{Bounds, Contact, World};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

mod faults;
use faults::FaultState;
pub use faults::Faults;

/// Seeded perturbations of the executed motion, for robustness studies (off by default).
///
/// For each robot and step, with its own random stream derived from `seed`:
/// the executed velocity is the commanded (clamped) velocity scaled by a
/// factor drawn uniformly from `[1 - slip, 1]`, plus a vector drawn uniformly
/// from the disk of radius `velocity_noise`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Perturbation {
    /// Radius of the uniform disk of additive velocity noise, in length per unit time (default: `0`).
    pub velocity_noise: f64,
    /// Largest fraction of the commanded motion lost to slip, in `[0, 1]` (default: `0`).
    pub slip: f64,
    /// Seed of the random streams (default: `0`).
    pub seed: u64,
}

impl Default for Perturbation {
    fn default() -> Self {
        Perturbation {
            velocity_noise: 0.0,
            slip: 0.0,
            seed: 0,
        }
    }
}

impl Perturbation {
    /// Whether any perturbation is active.
    pub fn is_active(&self) -> bool {
        self.velocity_noise > 0.0 || self.slip > 0.0
    }
}

/// Parameters of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SimConfig {
    /// A robot within this distance of its goal counts as arrived (default: `0.1`).
    pub finish_tolerance: f64,
    /// The run stops with [`Outcome::StepLimit`] after this many steps (default: `100000`).
    pub step_limit: u64,
    /// Perturbations of the executed motion (default: none).
    pub perturbation: Perturbation,
    /// If set, the run also finishes ([`Outcome::Reached`]) at the first t at
    /// which both robot centres lie in this region, e.g. "past the corner"
    /// in the corridor of paper Sec. 4 (default: `None`).
    #[serde(default)]
    pub finish_region: Option<Bounds>,
    /// The fault model of the fault study ([`Faults`]; default: none, and
    /// then the run is exactly as without it).
    #[serde(default, skip_serializing_if = "Faults::is_none")]
    pub faults: Faults,
}

impl Default for SimConfig {
    fn default() -> Self {
        SimConfig {
            finish_tolerance: 0.1,
            step_limit: 100_000,
            perturbation: Perturbation::default(),
            finish_region: None,
            faults: Faults::default(),
        }
    }
}

impl SimConfig {
    /// Checks every field.
    ///
    /// ```
    /// use ladder::sim::SimConfig;
    /// assert!(SimConfig::default().validate().is_ok());
    /// let mut c = SimConfig::default();
    /// c.perturbation.slip = 2.0;
    /// assert!(c.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), ModelError> {
        crate::model::require_non_negative("finish_tolerance", self.finish_tolerance)?;
        crate::model::require_non_negative("velocity_noise", self.perturbation.velocity_noise)?;
        let slip = self.perturbation.slip;
        if !(0.0..=1.0).contains(&slip) {
            return Err(ModelError::Invalid {
                field: "slip".into(),
                expected: "a number in [0, 1]",
                value: slip,
            });
        }
        self.faults.validate()
    }

    /// The largest factor by which a robot's executed velocity can exceed
    /// its commanded (clamped) one: that of the faults' slip
    /// ([`Faults::max_actuation_factor`]); the perturbation's slip only slows.
    pub fn max_actuation_factor(&self) -> f64 {
        self.faults.max_actuation_factor()
    }
}

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Outcome {
    /// Both robots reached their goals (or the finish region) at `finish_time`.
    Reached {
        /// The first t with both robots within the finish tolerance.
        finish_time: u64,
    },
    /// The offset exceeded a robot's radius (strictly) at time `t`.
    OffsetExceeded {
        /// Time of the first offending state.
        t: u64,
        /// The offset there.
        offset: f64,
    },
    /// Something collided during the step that ended at time `t`.
    Collision {
        /// End time of the step in which the collision happened.
        t: u64,
        /// What touched what.
        contact: Contact,
    },
    /// The step limit was reached first.
    StepLimit {
        /// The limit.
        t: u64,
    },
    /// The simulator reported [`Outcome::Reached`] at `finish_time`, but the
    /// harness's independent check of the run disagrees
    /// ([`crate::output::validate::check_run`], called by
    /// [`crate::bench::run::run_policies`]): a defect of the simulator,
    /// of the check, or a forged record, never a result.
    Invalid {
        /// The finish time the simulator reported.
        finish_time: u64,
        /// The time of the first state the check rejects.
        t: u64,
        /// What the check found, in words.
        reason: String,
    },
}

impl Outcome {
    /// The finish time of a successful run.
    ///
    /// ```
    /// use ladder::sim::Outcome;
    /// assert_eq!(Outcome::Reached { finish_time: 7 }.finish_time(), Some(7));
    /// assert_eq!(Outcome::StepLimit { t: 9 }.finish_time(), None);
    /// ```
    pub fn finish_time(&self) -> Option<u64> {
        match self {
            Outcome::Reached { finish_time } => Some(*finish_time),
            _ => None,
        }
    }

    /// A short lower-case label: `reached`, `offset`, `collision`,
    /// `step-limit` or `invalid`.
    pub fn label(&self) -> &'static str {
        match self {
            Outcome::Reached { .. } => "reached",
            Outcome::OffsetExceeded { .. } => "offset",
            Outcome::Collision { .. } => "collision",
            Outcome::StepLimit { .. } => "step-limit",
            Outcome::Invalid { .. } => "invalid",
        }
    }
}

impl std::fmt::Display for Outcome {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Outcome::Reached { finish_time } => write!(f, "reached at t = {finish_time}"),
            Outcome::OffsetExceeded { t, offset } => {
                write!(f, "offset {offset:.3} exceeded the radius at t = {t}")
            }
            Outcome::Collision { t, contact } => write!(f, "collision at t = {t}: {contact}"),
            Outcome::StepLimit { t } => write!(f, "step limit {t} reached"),
            Outcome::Invalid {
                finish_time,
                t,
                reason,
            } => write!(
                f,
                "invalid: the simulator reported reaching at t = {finish_time}, but the independent check rejects t = {t}: {reason}"
            ),
        }
    }
}

/// One recorded instant of a run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TraceStep {
    /// Time.
    pub t: u64,
    /// Centres of A and B at time t.
    pub pos: [Point; 2],
    /// Velocities (after clamping) that A and B commanded at t; zero at the final instant.
    pub vel: [Vector; 2],
    /// The offset at time t.
    pub offset: f64,
}

/// Receives every step of a run as it happens (a push observer with no-op defaults),
/// so the simulator's loop does no I/O.
pub trait Observer {
    /// Called once per instant, including t = 0 and the final one.
    fn on_step(&mut self, _step: &TraceStep) {}
    /// Called once at the end.
    fn on_finish(&mut self, _outcome: &Outcome) {}
}

/// An observer that records nothing.
pub struct NoObserver;
impl Observer for NoObserver {}

/// The full record of a run.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// Every instant, in order.
    pub steps: Vec<TraceStep>,
}

impl Observer for Trace {
    fn on_step(&mut self, step: &TraceStep) {
        self.steps.push(*step);
    }
}

/// A summary of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunSummary {
    /// How the run ended.
    pub outcome: Outcome,
    /// Number of unit-time steps simulated.
    pub steps: u64,
    /// The largest offset seen at any instant.
    pub max_offset: f64,
    /// How many commanded velocities of A and B were longer than the maximum speed.
    pub clamps: [u64; 2],
}

/// Errors in the set-up of a run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimError {
    /// A parameter is invalid.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The start configuration is already infeasible.
    #[error("start: offset {offset} exceeds the robot radius {radius}")]
    StartOffset {
        /// The offset at the start.
        offset: f64,
        /// The smaller robot radius.
        radius: f64,
    },
    /// The start collides with the workspace.
    #[error("start: {0}")]
    StartCollision(Contact),
    /// A run the simulator reported as reached failed the harness's
    /// independent check ([`Outcome::Invalid`]); raised by
    /// [`crate::bench::run::RunRecord::checked`] where a result must be
    /// valid (`ladder reproduce`).
    #[error("an invalid run: {0}")]
    InvalidRun(String),
}

/// A problem instance: who carries what from where to where.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Instance {
    /// The robots and the ladder.
    pub pair: Pair,
    /// The workspace.
    pub world: World,
    /// Start centres.
    pub start: PairState,
    /// Goal centres.
    pub goal: PairState,
}

impl Instance {
    /// Checks the pair, the finiteness of start and goal, the start's offset
    /// and the start's collision status.
    ///
    /// ```
    /// use ladder::sim::Instance;
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::world::World;
    /// let i = Instance { pair: Pair::default(), world: World::free(),
    ///     start: PairState::new(Point::new(0.0, 0.0), Point::new(150.0, 0.0)),
    ///     goal: PairState::new(Point::new(0.0, 9.0), Point::new(100.0, 9.0)) };
    /// assert!(i.validate().is_err()); // offset 25 > radius 10
    /// ```
    pub fn validate(&self) -> Result<(), SimError> {
        self.pair.validate()?;
        for (name, s) in [("start", &self.start), ("goal", &self.goal)] {
            for (side, p) in Side::BOTH.iter().zip(s.pos) {
                for (axis, c) in ["x", "y"].iter().zip(p.iter()) {
                    crate::model::require_finite(&format!("{name} {side:?} {axis}"), *c)?;
                }
            }
        }
        let radius = self.min_radius();
        let offset = self.start.offset(self.pair.ladder_length);
        if offset > radius {
            return Err(SimError::StartOffset { offset, radius });
        }
        if let Some(c) = self.world.check_state(&self.pair, &self.start) {
            return Err(SimError::StartCollision(c));
        }
        Ok(())
    }

    fn min_radius(&self) -> f64 {
        self.pair.robots[0].radius.min(self.pair.robots[1].radius)
    }

    /// The observation of robot `side` in state `s` at time `t`.
    pub fn observe(&self, side: Side, s: &PairState, t: u64) -> Observation<'_> {
        let i = side.index();
        let j = side.partner().index();
        let robot = self.pair.robot(side);
        Observation {
            t,
            side,
            position: s.pos[i],
            goal: self.goal.pos[i],
            max_speed: robot.max_speed,
            radius: robot.radius,
            offset: s.offset_vector(side, self.pair.ladder_length),
            partner_position: s.pos[j],
            partner_goal: self.goal.pos[j],
            ladder_length: self.pair.ladder_length,
            world: &self.world,
        }
    }
}

/// Moves a robot from `p` with velocity `v` for unit time, landing exactly
/// on `goal` if it lies within the step (`0 < |goal - p| <= |v|`).
///
/// ```
/// use ladder::sim::step_robot;
/// use ladder::model::{Point, Vector};
/// let g = Point::new(10.0, 0.0);
/// assert_eq!(step_robot(Point::new(9.5, 0.0), Vector::new(1.0, 0.0), g), g);
/// assert_eq!(step_robot(Point::new(0.0, 0.0), Vector::new(1.0, 0.0), g), Point::new(1.0, 0.0));
/// ```
pub fn step_robot(p: Point, v: Vector, goal: Point) -> Point {
    let d = (goal - p).norm();
    if d > 0.0 && d <= v.norm() {
        goal
    } else {
        p + v
    }
}

/// Runs `policies` (A's first) on `instance` until it finishes, fails or hits
/// the step limit, pushing every instant to `observer`.
///
/// ```
/// use ladder::sim::{run, Instance, SimConfig, Trace};
/// use ladder::model::{Pair, PairState, Point};
/// use ladder::policy::{Alg1, Policy};
/// use ladder::world::World;
/// let inst = Instance { pair: Pair::default(), world: World::free(),
///     start: PairState::new(Point::new(0.0, 0.0), Point::new(0.0, 100.0)),
///     goal: PairState::new(Point::new(50.0, 0.0), Point::new(50.0, 100.0)) };
/// let mut a = Alg1::new(Default::default(), 1.0);
/// let mut b = Alg1::new(Default::default(), 1.0);
/// let mut trace = Trace::default();
/// let sum = run(&inst, &SimConfig::default(), [&mut a, &mut b], &mut trace).unwrap();
/// assert_eq!(sum.outcome.finish_time(), Some(50));
/// assert_eq!(trace.steps.len(), 51);
/// ```
pub fn run(
    instance: &Instance,
    config: &SimConfig,
    policies: [&mut dyn Policy; 2],
    observer: &mut dyn Observer,
) -> Result<RunSummary, SimError> {
    instance.validate()?;
    config.validate()?;
    let l = instance.pair.ladder_length;
    let radius = instance.min_radius();
    let pert = config.perturbation;
    let mut rngs =
        [0u64, 1].map(|i| ChaCha8Rng::seed_from_u64(pert.seed.wrapping_mul(2).wrapping_add(i)));
    let mut faults = FaultState::new(&config.faults);
    let mut s = instance.start;
    let mut clamps = [0u64; 2];
    let mut max_offset = s.offset(l);
    let arrived = |s: &PairState| {
        (0..2).all(|i| (instance.goal.pos[i] - s.pos[i]).norm() <= config.finish_tolerance)
            || config
                .finish_region
                .is_some_and(|r| s.pos.iter().all(|p| r.contains_point(*p)))
    };
    let mut t = 0u64;
    let outcome = loop {
        if arrived(&s) {
            observer.on_step(&TraceStep {
                t,
                pos: s.pos,
                vel: [Vector::zeros(); 2],
                offset: s.offset(l),
            });
            break Outcome::Reached { finish_time: t };
        }
        if t >= config.step_limit {
            observer.on_step(&TraceStep {
                t,
                pos: s.pos,
                vel: [Vector::zeros(); 2],
                offset: s.offset(l),
            });
            break Outcome::StepLimit { t };
        }
        let mut vel = [Vector::zeros(); 2];
        for side in Side::BOTH {
            let i = side.index();
            let mut obs = instance.observe(side, &s, t);
            if let Some(f) = faults.as_mut() {
                let (offset, partner) = f.sense(side);
                obs.offset += offset;
                obs.partner_position += partner;
            }
            let mut v = policies[i].decide(&obs);
            if !v.iter().all(|c| c.is_finite()) {
                v = Vector::zeros();
                clamps[i] += 1;
            }
            let vmax = instance.pair.robots[i].max_speed;
            if v.norm() > vmax * (1.0 + crate::policy::CLAMP_SLACK) {
                v *= vmax / v.norm();
                clamps[i] += 1;
            }
            vel[i] = v;
        }
        observer.on_step(&TraceStep {
            t,
            pos: s.pos,
            vel,
            offset: s.offset(l),
        });
        let mut next = s;
        for i in 0..2 {
            let mut v = vel[i];
            if pert.is_active() {
                let rng = &mut rngs[i];
                let slip: f64 = if pert.slip > 0.0 {
                    rng.random_range(0.0..=pert.slip)
                } else {
                    0.0
                };
                v *= 1.0 - slip;
                if pert.velocity_noise > 0.0 {
                    let r = pert.velocity_noise * rng.random::<f64>().sqrt();
                    let a = rng.random_range(0.0..std::f64::consts::TAU);
                    v += Vector::new(r * a.cos(), r * a.sin());
                }
            }
            if let Some(f) = faults.as_mut() {
                v = f.actuate(i, t, v, instance.pair.robots[i].max_speed);
            }
            next.pos[i] = step_robot(s.pos[i], v, instance.goal.pos[i]);
        }
        let prev = s;
        s = next;
        t += 1;
        let offset = s.offset(l);
        max_offset = max_offset.max(offset);
        if let Some(contact) = instance.world.check_step(&instance.pair, &prev, &s) {
            observer.on_step(&TraceStep {
                t,
                pos: s.pos,
                vel: [Vector::zeros(); 2],
                offset,
            });
            break Outcome::Collision { t, contact };
        }
        if offset > radius {
            observer.on_step(&TraceStep {
                t,
                pos: s.pos,
                vel: [Vector::zeros(); 2],
                offset,
            });
            break Outcome::OffsetExceeded { t, offset };
        }
    };
    observer.on_finish(&outcome);
    Ok(RunSummary {
        outcome,
        steps: t,
        max_offset,
        clamps,
    })
}

/// Runs and records the whole trace.
///
/// ```
/// use ladder::sim::{simulate, SimConfig};
/// use ladder::scenario::Fig2;
/// use ladder::policy::Alg1;
/// let inst = Fig2 { alpha_deg: 30.0, length: 200.0, k: 1.0, ladder: 100.0 }.instance().unwrap();
/// let (sum, trace) = simulate(&inst, &SimConfig::default(),
///     [&mut Alg1::new(Default::default(), 1.0), &mut Alg1::new(Default::default(), 1.0)]).unwrap();
/// assert!(sum.outcome.finish_time().is_some());
/// assert_eq!(trace.steps.len() as u64, sum.steps + 1);
/// ```
pub fn simulate(
    instance: &Instance,
    config: &SimConfig,
    policies: [&mut dyn Policy; 2],
) -> Result<(RunSummary, Trace), SimError> {
    let mut trace = Trace::default();
    let sum = run(instance, config, policies, &mut trace)?;
    Ok((sum, trace))
}
