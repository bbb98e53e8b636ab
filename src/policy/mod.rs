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
}

impl<P: Policy + ?Sized> Policy for Box<P> {
    fn name(&self) -> String {
        (**self).name()
    }
    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        (**self).decide(obs)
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
