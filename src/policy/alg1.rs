//! ALG1 of paper Sec. 3.1: both robots know both maximum speeds.
//!
//! Where the paper is silent this module uses the reading that reproduces the
//! published finish times best (see `docs/reproduction.md`):
//!
//! - the rotation angle delta is in radians: the signed shortest rotation of
//!   the directed ladder vector (from A to B) between now and the goal, in
//!   (-pi, pi]; exactly pi turns counterclockwise (the paper's "favoring a
//!   counterclockwise rotation if delta = 180 degrees");
//! - r_A and r_B have length c2 |delta|, are perpendicular to the ladder and
//!   point in opposite directions so that the ladder turns the short way;
//! - h = s o, which pulls the robots together when D > l;
//! - a robot already at its goal (e = 0) has t = 0; if both e are 0 both t are 0.

use crate::model::{Point, Vector};
use crate::policy::{Observation, Policy};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The constants of ALG1 (and ALG2, which runs ALG1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Alg1Params {
    /// Exponent that slows the robot that would arrive first (default: `3`, paper Sec. 3.2).
    pub c1: f64,
    /// Gain of the rotational vectors per radian of remaining rotation
    /// (default: `0.5`, paper Sec. 3.2).
    pub c2: f64,
    /// Gain of the offset vector (default: `0.1`, paper Sec. 3.2).
    pub s: f64,
}

impl Default for Alg1Params {
    /// [`Alg1Params::PAPER`].
    fn default() -> Self {
        Alg1Params::PAPER
    }
}

impl Alg1Params {
    /// The paper's constants (Sec. 3.2): c1 = 3, c2 = 0.5, s = 0.1.
    ///
    /// ```
    /// use ladder::policy::Alg1Params;
    /// assert_eq!(Alg1Params::PAPER, Alg1Params::default());
    /// assert_eq!((Alg1Params::PAPER.c1, Alg1Params::PAPER.c2, Alg1Params::PAPER.s), (3.0, 0.5, 0.1));
    /// ```
    pub const PAPER: Alg1Params = Alg1Params {
        c1: 3.0,
        c2: 0.5,
        s: 0.1,
    };

    /// Checks that the constants are finite and not negative (the paper
    /// requires s >= 0; negative c1 or c2 would invert the algorithm's intent).
    ///
    /// ```
    /// use ladder::policy::Alg1Params;
    /// assert!(Alg1Params::default().validate().is_ok());
    /// assert!(Alg1Params { s: -1.0, ..Default::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), crate::model::ModelError> {
        crate::model::require_non_negative("c1", self.c1)?;
        crate::model::require_non_negative("c2", self.c2)?;
        crate::model::require_non_negative("s", self.s)?;
        Ok(())
    }
}

/// The signed shortest rotation (radians, in (-pi, pi]) that turns the
/// direction of `from` into that of `to`; exactly pi (a half turn) is
/// reported as +pi, a counterclockwise turn.
///
/// ```
/// use ladder::policy::alg1::signed_rotation;
/// use ladder::model::Vector;
/// use std::f64::consts::{FRAC_PI_2, PI};
/// let x = Vector::new(1.0, 0.0);
/// assert!((signed_rotation(x, Vector::new(0.0, 1.0)) - FRAC_PI_2).abs() < 1e-12);
/// assert!((signed_rotation(x, Vector::new(0.0, -1.0)) + FRAC_PI_2).abs() < 1e-12);
/// assert_eq!(signed_rotation(x, Vector::new(-1.0, 0.0)), PI);
/// assert_eq!(signed_rotation(x, Vector::new(-1.0, -0.0)), PI);
/// ```
pub fn signed_rotation(from: Vector, to: Vector) -> f64 {
    let cross = from.x * to.y - from.y * to.x;
    let dot = from.dot(&to);
    let a = cross.atan2(dot);
    if a <= -PI { PI } else { a }
}

/// ALG1 Steps 1-5 for both robots at once: the velocities of A and B given
/// the positions, goals and maximum speeds of both (paper Sec. 3.1).
///
/// The output of each robot depends only on these inputs, so the algorithm
/// is memoryless. Every returned velocity has length at most the robot's
/// maximum speed.
///
/// ```
/// use ladder::policy::alg1::{alg1_velocities, Alg1Params};
/// use ladder::model::Point;
/// let pos = [Point::new(0.0, 0.0), Point::new(0.0, 100.0)];
/// let goals = [Point::new(200.0, 0.0), Point::new(200.0, 100.0)];
/// let v = alg1_velocities(&Alg1Params::default(), pos, goals, [1.0, 1.0], 100.0);
/// // a pure translation: both drive straight at full speed
/// assert!((v[0].x - 1.0).abs() < 1e-12 && (v[1].x - 1.0).abs() < 1e-12);
/// ```
pub fn alg1_velocities(
    params: &Alg1Params,
    pos: [Point; 2],
    goals: [Point; 2],
    speeds: [f64; 2],
    ladder_length: f64,
) -> [Vector; 2] {
    // Step 1: the robot that would arrive first according to e = L / v is slowed.
    let to_goal = [goals[0] - pos[0], goals[1] - pos[1]];
    let e = [to_goal[0].norm() / speeds[0], to_goal[1].norm() / speeds[1]];
    let (big, small) = if e[0] >= e[1] { (0, 1) } else { (1, 0) };
    let mut len = [0.0; 2];
    if e[big] > 0.0 {
        len[big] = 1.0;
        len[small] = (e[small] / e[big]).powf(params.c1);
    }
    let t = [0, 1].map(|i| {
        let n = to_goal[i].norm();
        if n > 0.0 {
            to_goal[i] * (len[i] / n)
        } else {
            Vector::zeros()
        }
    });

    // Step 2: rotational vectors perpendicular to the ladder, turning it the short way.
    let ab = pos[1] - pos[0];
    let d = ab.norm();
    let r_b = if d > 0.0 {
        let delta = signed_rotation(ab, goals[1] - goals[0]);
        let normal = Vector::new(-ab.y, ab.x) / d; // B moves along it in a CCW turn
        normal * (params.c2 * delta)
    } else {
        Vector::zeros()
    };
    let r = [-r_b, r_b];

    // Step 3: offset vectors o_A = ((D - l)/2) unit(B - A), o_B = -o_A.
    let o_a = if d > 0.0 {
        ab * ((d - ladder_length) / 2.0 / d)
    } else {
        Vector::zeros()
    };
    let h = [o_a * params.s, -o_a * params.s];

    // Steps 4 and 5.
    let big_t = [t[0] + r[0] + h[0], t[1] + r[1] + h[1]];
    let m = big_t[0].norm().max(big_t[1].norm());
    if m > 0.0 {
        [big_t[0] * (speeds[0] / m), big_t[1] * (speeds[1] / m)]
    } else {
        [Vector::zeros(); 2]
    }
}

/// ALG1 as one robot's policy: it knows its own speed from the observation
/// and its partner's from construction.
///
/// ```
/// use ladder::policy::{Alg1, Policy};
/// let p = Alg1::new(Default::default(), 3.0);
/// assert_eq!(p.name(), "ALG1(c1=3,c2=0.5,s=0.1)");
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Alg1 {
    /// The constants c1, c2, s.
    pub params: Alg1Params,
    /// The partner's maximum speed, known to this robot.
    pub partner_speed: f64,
}

impl Alg1 {
    /// ALG1 for a robot whose partner has maximum speed `partner_speed`.
    pub fn new(params: Alg1Params, partner_speed: f64) -> Alg1 {
        Alg1 {
            params,
            partner_speed,
        }
    }
}

impl Policy for Alg1 {
    fn name(&self) -> String {
        let p = &self.params;
        format!("ALG1(c1={},c2={},s={})", p.c1, p.c2, p.s)
    }

    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        let speeds = obs.by_side(obs.max_speed, self.partner_speed);
        let v = alg1_velocities(
            &self.params,
            obs.positions(),
            obs.goals(),
            speeds,
            obs.ladder_length,
        );
        v[obs.side.index()]
    }
}
