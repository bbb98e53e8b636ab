//! Policies: what a robot does with what it observes.
//!
//! Every unit of time each robot receives an [`Observation`] holding only what
//! that robot may know and returns the velocity it wants for the next unit of
//! time (paper Sec. 2). The simulator owns the true state; a policy never sees
//! its partner's maximum speed. ALG1 is given the partner's speed when it is
//! built (it is "known", paper Sec. 3.1), ALG2 an estimate of it, ALG3
//! (paper Sec. 4) nothing about it.
//!
//! # Adding a policy
//!
//! Implement [`Policy`]:
//!
//! ```
//! use ladder::policy::{Observation, Policy};
//! use ladder::model::Vector;
//!
//! /// Drives straight to the goal at full speed, ignoring the ladder.
//! struct Greedy;
//!
//! impl Policy for Greedy {
//!     fn name(&self) -> String { "greedy".into() }
//!     fn decide(&mut self, obs: &Observation<'_>) -> Vector {
//!         let d = obs.goal - obs.position;
//!         if d.norm() == 0.0 { Vector::zeros() } else { d * (obs.max_speed / d.norm()) }
//!     }
//! }
//! ```

pub mod alg1;
pub mod alg2;
pub mod alg3;
pub mod spec;
pub mod spline;

pub use alg1::{Alg1, Alg1Params};
pub use alg2::Alg2;
pub use alg3::{Alg3, Alg3Params, RobotType};

use crate::model::{Point, Side, Vector};
use crate::world::World;

/// What one robot knows at one instant (paper Sec. 2 and 3.1).
///
/// It holds the robot's own position, goal and maximum speed, its offset
/// vector (read from its force sensor), its partner's position and goal, the
/// ladder length and the workspace geometry. It does not hold the partner's
/// maximum speed.
#[derive(Debug, Clone, Copy)]
pub struct Observation<'a> {
    /// Time step of the snapshot.
    pub t: u64,
    /// Which robot this is.
    pub side: Side,
    /// The robot's own centre.
    pub position: Point,
    /// The robot's own goal.
    pub goal: Point,
    /// The robot's own maximum speed V.
    pub max_speed: f64,
    /// The robot's own radius (the largest offset its sensor allows).
    pub radius: f64,
    /// The offset vector o measured by the force sensor (paper Sec. 2).
    pub offset: Vector,
    /// The partner's centre.
    pub partner_position: Point,
    /// The partner's goal.
    pub partner_goal: Point,
    /// Length of the ladder.
    pub ladder_length: f64,
    /// The workspace geometry.
    pub world: &'a World,
}

impl Observation<'_> {
    /// Positions of robots A and B, whichever this robot is.
    pub fn positions(&self) -> [Point; 2] {
        self.by_side(self.position, self.partner_position)
    }

    /// Goals of robots A and B, whichever this robot is.
    pub fn goals(&self) -> [Point; 2] {
        self.by_side(self.goal, self.partner_goal)
    }

    /// Orders a (mine, partner's) pair of values as (A's, B's).
    ///
    /// ```
    /// # use ladder::policy::Observation;
    /// # use ladder::model::{Point, Side, Vector};
    /// # use ladder::world::World;
    /// # let w = World::free();
    /// let obs = Observation { t: 0, side: Side::B, position: Point::new(1.0, 0.0),
    ///     goal: Point::new(1.0, 5.0), max_speed: 1.0, radius: 10.0, offset: Vector::zeros(),
    ///     partner_position: Point::new(0.0, 0.0), partner_goal: Point::new(0.0, 5.0),
    ///     ladder_length: 1.0, world: &w };
    /// assert_eq!(obs.by_side("mine", "theirs"), ["theirs", "mine"]);
    /// ```
    pub fn by_side<T>(&self, mine: T, partner: T) -> [T; 2] {
        match self.side {
            Side::A => [mine, partner],
            Side::B => [partner, mine],
        }
    }
}

/// A robot's controller: one velocity per unit of time.
pub trait Policy: Send {
    /// A name with the parameters that matter, e.g. `ALG1(c1=3,c2=0.5,s=0.1)`.
    fn name(&self) -> String;

    /// The velocity for the next unit of time. The simulator clamps it to the
    /// robot's maximum speed and counts such clamps; a correct policy never
    /// needs one.
    fn decide(&mut self, obs: &Observation<'_>) -> Vector;

    /// Per-move planning statistics, for policies that plan (default: none).
    fn planning_stats(&self) -> Option<&PlanningStats> {
        None
    }
}

impl<P: Policy + ?Sized> Policy for Box<P> {
    fn name(&self) -> String {
        (**self).name()
    }
    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        (**self).decide(obs)
    }
    fn planning_stats(&self) -> Option<&PlanningStats> {
        (**self).planning_stats()
    }
}

/// Expansions and wall-clock planning time of every move of a planning policy.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PlanningStats {
    expansions: Vec<u64>,
    millis: Vec<f64>,
}

/// A summary of [`PlanningStats`]: medians, 99th percentiles and maxima.
#[derive(Debug, Clone, Copy, Default, PartialEq, serde::Serialize)]
pub struct PlanningSummary {
    /// Number of moves planned.
    pub moves: usize,
    /// Median planning time per move, milliseconds.
    pub median_ms: f64,
    /// 99th percentile (nearest rank) of the planning time per move, milliseconds.
    pub p99_ms: f64,
    /// Largest planning time of a move, milliseconds.
    pub max_ms: f64,
    /// Mean expansions per move.
    pub mean_expansions: f64,
    /// Largest expansions of a move.
    pub max_expansions: u64,
}

/// The nearest-rank quantile `q` in `[0, 1]` of `v` (0 when empty).
///
/// ```
/// use ladder::policy::quantile;
/// assert_eq!(quantile(&[3.0, 1.0, 2.0], 0.5), 2.0);
/// assert_eq!(quantile(&[1.0, 2.0, 3.0, 4.0], 0.99), 4.0);
/// ```
pub fn quantile(v: &[f64], q: f64) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let rank = ((q * s.len() as f64).ceil() as usize).clamp(1, s.len());
    s[rank - 1]
}

impl PlanningStats {
    /// Records one move.
    pub fn record(&mut self, expansions: u64, millis: f64) {
        self.expansions.push(expansions);
        self.millis.push(millis);
    }
    /// Number of moves recorded.
    pub fn moves(&self) -> usize {
        self.expansions.len()
    }
    /// The last move recorded: expansions and milliseconds.
    pub fn last(&self) -> Option<(u64, f64)> {
        Some((*self.expansions.last()?, *self.millis.last()?))
    }
    /// Expansions of every move.
    pub fn expansions(&self) -> &[u64] {
        &self.expansions
    }
    /// Planning time of every move, milliseconds.
    pub fn millis(&self) -> &[f64] {
        &self.millis
    }
    /// Medians, percentiles, maxima.
    ///
    /// ```
    /// use ladder::policy::PlanningStats;
    /// let mut s = PlanningStats::default();
    /// s.record(4, 0.5);
    /// s.record(8, 1.5);
    /// let m = s.summary();
    /// assert_eq!((m.moves, m.max_expansions, m.mean_expansions), (2, 8, 6.0));
    /// ```
    pub fn summary(&self) -> PlanningSummary {
        let n = self.moves();
        PlanningSummary {
            moves: n,
            median_ms: quantile(&self.millis, 0.5),
            p99_ms: quantile(&self.millis, 0.99),
            max_ms: self.millis.iter().copied().fold(0.0, f64::max),
            mean_expansions: if n == 0 {
                0.0
            } else {
                self.expansions.iter().sum::<u64>() as f64 / n as f64
            },
            max_expansions: self.expansions.iter().copied().max().unwrap_or(0),
        }
    }
}

/// Relative slack of [`clamp_length`]: a vector at most this fraction longer
/// than the limit is left alone, so that rounding in the norm of a command
/// that is exactly at full speed does not perturb it (the simulator counts a
/// clamp with the same slack).
pub const CLAMP_SLACK: f64 = 1e-12;

/// Scales `v` down to length `max` if it is longer (paper ALG2 Step 2, ALG3
/// Step 2), up to a relative slack of [`CLAMP_SLACK`] for rounding.
///
/// ```
/// use ladder::policy::clamp_length;
/// use ladder::model::Vector;
/// let v = clamp_length(Vector::new(3.0, 4.0), 1.0);
/// assert!((v - Vector::new(0.6, 0.8)).norm() < 1e-15);
/// assert_eq!(clamp_length(Vector::new(0.3, 0.4), 1.0), Vector::new(0.3, 0.4));
/// ```
pub fn clamp_length(v: Vector, max: f64) -> Vector {
    let n = v.norm();
    if n > max * (1.0 + CLAMP_SLACK) {
        v * (max / n)
    } else {
        v
    }
}
