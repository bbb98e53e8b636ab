//! ALG3 of paper Sec. 4: a robot follows its own intended path through the
//! corner, reacting to the ladder through its force sensor and to the walls.
//!
//! Every unit of time (paper Sec. 4, Steps 1-3):
//!
//! 1. `u = (1/10)(g + f(o) + c)`, where `g` has length 10 and points from the
//!    robot's centre to the *current target position*, `o` is the offset
//!    vector, `f` the robot's reaction and `c` a correction vector against
//!    collisions;
//! 2. `w = u` clamped to length 1;
//! 3. `v = V w`, V the robot's maximum speed (2 for high, 1 for low).
//!
//! What the paper omits and we chose (constants in [`Alg3Params`], the
//! calibration record in `docs/alg3-calibration.md`):
//!
//! * **Target position.** The robot projects its centre onto its path P (a
//!   [`Polyline`] sampled from the Kochanek-Bartels spline) and aims at the
//!   point of P a fixed arc length ahead of the projection: close ahead for
//!   high adherence, farther for low, and closer still for "even higher".
//!   At the end of P it aims at the end.
//! * **Reaction f.** high `f(o) = o`; low `f(o) = 0.5 o`; nonlinear
//!   `f(o) = 0` for `|o| <= 5` and `2 o - 10 o/|o|` beyond. The paper prints
//!   `2o - o/|o|`, which breaks its own bound `|f(o)| <= |o|` and jumps at
//!   `|o| = 5`; this reading is continuous and satisfies the bound.
//! * **Correction c.** Two pushes, each growing linearly from 0 at a margin
//!   to its gain times 10 at contact: away from the nearest wall when the
//!   robot's disk comes within [`Alg3Params::wall_margin`] of it, and away
//!   from the nearest wall when the ladder comes within
//!   [`Alg3Params::ladder_margin`] of it (at the corner that is the inner
//!   corner, so both robots, each computing this from the positions it
//!   knows, push outward). Their sum is clamped to length
//!   [`Alg3Params::max_correction`] (10).
//!
//! A robot knows nothing of its partner's type: it uses only its own type,
//! its own path and the [`Observation`].
//!
//! ```
//! use ladder::scenario::corridor::Corridor;
//! use ladder::policy::alg3::{Alg3, Alg3Params, RobotType};
//! use ladder::policy::Policy;
//! let ty: RobotType = "out-high-low-nonlinear".parse().unwrap();
//! let a = Alg3::for_corridor(ty, &Corridor::default(), &Alg3Params::default());
//! assert_eq!(a.name(), "ALG3(out-high-low-nonlinear)");
//! ```

use crate::model::{PairState, Robot, Vector};
use crate::policy::spline::{KbParams, KochanekBartels, Polyline};
use crate::policy::{Observation, Policy, clamp_length};
use crate::scenario::corridor::{Corridor, GuideParams, PathChoice};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Maximum speed class (paper Sec. 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Speed {
    /// V = 2.
    High,
    /// V = 1.
    Low,
}

/// How strongly a robot returns to its path (paper Sec. 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Adherence {
    /// Target close ahead on the path.
    High,
    /// Target farther ahead.
    Low,
}

/// How a robot reacts to its offset vector (paper Sec. 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Reaction {
    /// f(o) = o.
    High,
    /// f(o) = 0.5 o.
    Low,
    /// f(o) = 0 up to |o| = 5, then 2o - 10 o/|o|.
    Nonlinear,
}

/// One of the 36 robot types of paper Sec. 4, written
/// `path-speed-adherence-reaction`, e.g. `out-high-low-nonlinear`.
///
/// ```
/// use ladder::policy::alg3::RobotType;
/// let t: RobotType = "in-low-high-high".parse().unwrap();
/// assert_eq!(t.to_string(), "in-low-high-high");
/// assert_eq!(RobotType::all().len(), 36);
/// let err = "in-fast-high-high".parse::<RobotType>().unwrap_err();
/// assert!(err.to_string().contains("speed `fast`"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct RobotType {
    /// Path through the corner.
    pub path: PathChoice,
    /// Maximum speed.
    pub speed: Speed,
    /// Adherence to the path.
    pub adherence: Adherence,
    /// Reaction to the offset.
    pub reaction: Reaction,
}

impl RobotType {
    /// All 36 types: path (in, middle, out) x speed (high, low) x adherence
    /// (high, low) x reaction (high, low, nonlinear), in that nesting order.
    pub fn all() -> Vec<RobotType> {
        let mut v = Vec::with_capacity(36);
        for path in PathChoice::ALL {
            for speed in [Speed::High, Speed::Low] {
                for adherence in [Adherence::High, Adherence::Low] {
                    for reaction in [Reaction::High, Reaction::Low, Reaction::Nonlinear] {
                        v.push(RobotType {
                            path,
                            speed,
                            adherence,
                            reaction,
                        });
                    }
                }
            }
        }
        v
    }
}

fn hl(high: bool) -> &'static str {
    if high { "high" } else { "low" }
}

impl fmt::Display for RobotType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let reaction = match self.reaction {
            Reaction::High => "high",
            Reaction::Low => "low",
            Reaction::Nonlinear => "nonlinear",
        };
        write!(
            f,
            "{}-{}-{}-{}",
            self.path,
            hl(self.speed == Speed::High),
            hl(self.adherence == Adherence::High),
            reaction
        )
    }
}

/// Why a robot type did not parse.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ParseTypeError {
    /// Not four parts separated by `-`.
    #[error(
        "robot type `{0}`: expected path-speed-adherence-reaction, e.g. out-high-low-nonlinear"
    )]
    Shape(String),
    /// One part is not one of its words.
    #[error("robot type `{input}`: {part} `{value}`: expected {expected}")]
    Part {
        /// The whole input.
        input: String,
        /// Which part: path, speed, adherence or reaction.
        part: &'static str,
        /// The offending word.
        value: String,
        /// The accepted words.
        expected: &'static str,
    },
}

impl FromStr for RobotType {
    type Err = ParseTypeError;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        let parts: Vec<&str> = s.split('-').collect();
        let [p, sp, ad, re] = parts[..] else {
            return Err(ParseTypeError::Shape(s.into()));
        };
        let bad = |part, value: &str, expected| ParseTypeError::Part {
            input: s.into(),
            part,
            value: value.into(),
            expected,
        };
        let path = p
            .parse::<PathChoice>()
            .map_err(|_| bad("path", p, "in, middle or out"))?;
        let speed = match sp {
            "high" => Speed::High,
            "low" => Speed::Low,
            _ => return Err(bad("speed", sp, "high or low")),
        };
        let adherence = match ad {
            "high" => Adherence::High,
            "low" => Adherence::Low,
            _ => return Err(bad("adherence", ad, "high or low")),
        };
        let reaction = match re {
            "high" => Reaction::High,
            "low" => Reaction::Low,
            "nonlinear" => Reaction::Nonlinear,
            _ => return Err(bad("reaction", re, "high, low or nonlinear")),
        };
        Ok(RobotType {
            path,
            speed,
            adherence,
            reaction,
        })
    }
}

/// The constants of ALG3 and of its paths.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Alg3Params {
    /// Maximum speed of a high-speed robot (default: `2`, paper Sec. 4).
    pub high_speed: f64,
    /// Maximum speed of a low-speed robot (default: `1`, paper Sec. 4).
    pub low_speed: f64,
    /// Length of g (default: `10`, paper Sec. 4 Step 1).
    pub g_length: f64,
    /// The factor of Step 1 (default: `0.1`, paper Sec. 4 Step 1).
    pub scale: f64,
    /// Arc length from the projection to the target for high adherence
    /// (default: `60`; issue 3's prototype, kept by the calibration in `docs/alg3-calibration.md`).
    pub lookahead_high: f64,
    /// The same for low adherence (default: `100`; calibrated, the prototype's 200 let too many pairs through at l = 490).
    pub lookahead_low: f64,
    /// The same for the study's "even higher" adherence, which replaces
    /// high adherence in that variant (default: `3`; calibrated, the prototype's 20 barely differed from high).
    pub lookahead_even_higher: f64,
    /// Gain of the low reaction (default: `0.5`, paper Sec. 4).
    pub low_reaction: f64,
    /// Offset below which the nonlinear reaction is zero (default: `5`, paper Sec. 4).
    pub nonlinear_threshold: f64,
    /// Gap to a wall below which the robot's disk is pushed away (default: `24`; ours, calibrated).
    pub wall_margin: f64,
    /// Push at contact with a wall, in units of 10; the push reaches 10
    /// (and c is clamped there) at `wall_margin (1 - 1/wall_gain)` (default: `10`; ours, calibrated).
    pub wall_gain: f64,
    /// Gap between the ladder and a wall below which both robots push away (default: `11.5`; ours, calibrated).
    pub ladder_margin: f64,
    /// Push at ladder contact, in units of 10 (default: `10`; ours, calibrated).
    pub ladder_gain: f64,
    /// Offset above which c also pulls along the offset vector, so that the
    /// ladder's tip stays on the robot's disk (default: `7.5`; ours, calibrated:
    /// without it the "known trap" pairs fail at every length, see
    /// `docs/alg3-calibration.md`; `10` switches it off).
    pub offset_guard: f64,
    /// Pull along o at |o| = 10, in units of 10, growing linearly from the guard (default: `1`; ours).
    pub offset_guard_gain: f64,
    /// Largest length of c (default: `10`; issue 3: |c| <= 10).
    pub max_correction: f64,
    /// Polyline pieces per spline segment (default: `8`; ours).
    pub samples_per_segment: usize,
    /// The guides the paths' control points are sampled from (default: [`GuideParams::default`]).
    pub guide: GuideParams,
    /// Spline shape (default: tension = continuity = bias = 0, issue 3's prototype).
    pub spline: KbParams,
}

impl Default for Alg3Params {
    fn default() -> Self {
        Alg3Params {
            high_speed: 2.0,
            low_speed: 1.0,
            g_length: 10.0,
            scale: 0.1,
            lookahead_high: 60.0,
            lookahead_low: 100.0,
            lookahead_even_higher: 3.0,
            low_reaction: 0.5,
            nonlinear_threshold: 5.0,
            wall_margin: 24.0,
            wall_gain: 10.0,
            ladder_margin: 11.5,
            ladder_gain: 10.0,
            offset_guard: 7.5,
            offset_guard_gain: 1.0,
            max_correction: 10.0,
            samples_per_segment: 8,
            guide: GuideParams::default(),
            spline: KbParams::default(),
        }
    }
}

impl Alg3Params {
    /// The study's third variant: high adherence uses [`Alg3Params::lookahead_even_higher`].
    ///
    /// ```
    /// use ladder::policy::alg3::Alg3Params;
    /// let p = Alg3Params::default().with_even_higher_adherence();
    /// assert_eq!(p.lookahead_high, 3.0);
    /// ```
    pub fn with_even_higher_adherence(mut self) -> Alg3Params {
        self.lookahead_high = self.lookahead_even_higher;
        self
    }

    /// The maximum speed of a speed class.
    ///
    /// ```
    /// use ladder::policy::alg3::{Alg3Params, Speed};
    /// assert_eq!(Alg3Params::default().speed(Speed::High), 2.0);
    /// ```
    pub fn speed(&self, s: Speed) -> f64 {
        match s {
            Speed::High => self.high_speed,
            Speed::Low => self.low_speed,
        }
    }

    /// The robot (radius 10) of a type.
    ///
    /// ```
    /// use ladder::policy::alg3::Alg3Params;
    /// let r = Alg3Params::default().robot("in-low-high-high".parse().unwrap());
    /// assert_eq!((r.radius, r.max_speed), (10.0, 1.0));
    /// ```
    pub fn robot(&self, ty: RobotType) -> Robot {
        Robot {
            max_speed: self.speed(ty.speed),
            ..Robot::default()
        }
    }

    /// The look-ahead of an adherence level.
    ///
    /// ```
    /// use ladder::policy::alg3::{Adherence, Alg3Params};
    /// let p = Alg3Params::default();
    /// assert!(p.lookahead(Adherence::High) < p.lookahead(Adherence::Low));
    /// ```
    pub fn lookahead(&self, a: Adherence) -> f64 {
        match a {
            Adherence::High => self.lookahead_high,
            Adherence::Low => self.lookahead_low,
        }
    }

    /// The reaction f(o) of paper Sec. 4.
    ///
    /// ```
    /// use ladder::policy::alg3::{Alg3Params, Reaction};
    /// use ladder::model::Vector;
    /// let p = Alg3Params::default();
    /// let o = Vector::new(8.0, 0.0);
    /// assert_eq!(p.reaction(Reaction::High, o), o);
    /// assert_eq!(p.reaction(Reaction::Low, o), o * 0.5);
    /// assert_eq!(p.reaction(Reaction::Nonlinear, o), Vector::new(6.0, 0.0));
    /// assert_eq!(p.reaction(Reaction::Nonlinear, Vector::new(4.0, 0.0)), Vector::zeros());
    /// ```
    pub fn reaction(&self, r: Reaction, o: Vector) -> Vector {
        match r {
            Reaction::High => o,
            Reaction::Low => o * self.low_reaction,
            Reaction::Nonlinear => {
                let n = o.norm();
                let th = self.nonlinear_threshold;
                if n <= th {
                    Vector::zeros()
                } else {
                    o * 2.0 - o * (2.0 * th / n)
                }
            }
        }
    }

    /// The intended path of `choice` in `corridor`: the spline through the
    /// guide's control points, sampled as a polyline.
    ///
    /// ```
    /// use ladder::scenario::corridor::{Corridor, PathChoice};
    /// use ladder::policy::alg3::Alg3Params;
    /// let path = Alg3Params::default().path(&Corridor::default(), PathChoice::Middle);
    /// assert!(path.length() > 1500.0);
    /// ```
    pub fn path(&self, corridor: &Corridor, choice: PathChoice) -> Polyline {
        let pts = corridor.control_points(choice, &self.guide);
        let spline = KochanekBartels::new(pts, self.spline).expect("a guide has many points");
        Polyline::new(spline.sample(self.samples_per_segment))
    }
}

/// ALG3 as one robot's policy.
#[derive(Debug, Clone)]
pub struct Alg3 {
    /// The robot's type.
    pub ty: RobotType,
    /// The constants.
    pub params: Alg3Params,
    /// Its intended path P.
    pub path: Polyline,
}

/// The terms of Step 1 for one observation, for inspection and tests.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Alg3Terms {
    /// g: length 10 towards the target (zero at the target).
    pub g: Vector,
    /// f(o).
    pub f: Vector,
    /// c.
    pub c: Vector,
    /// The velocity v = V clamp(u, 1).
    pub v: Vector,
}

impl Alg3 {
    /// ALG3 for a robot of type `ty` following `path`.
    ///
    /// ```
    /// use ladder::policy::alg3::Alg3;
    /// use ladder::policy::spline::Polyline;
    /// use ladder::model::Point;
    /// let line = Polyline::new(vec![Point::new(0.0, 0.0), Point::new(0.0, 1000.0)]);
    /// let a = Alg3::new("out-low-low-high".parse().unwrap(), line, Default::default());
    /// assert_eq!(a.path.length(), 1000.0);
    /// ```
    pub fn new(ty: RobotType, path: Polyline, params: Alg3Params) -> Alg3 {
        Alg3 { ty, params, path }
    }

    /// ALG3 with the path of its type in `corridor`.
    pub fn for_corridor(ty: RobotType, corridor: &Corridor, params: &Alg3Params) -> Alg3 {
        Alg3::new(ty, params.path(corridor, ty.path), *params)
    }

    /// Steps 1-3 with their terms.
    ///
    /// ```
    /// use ladder::scenario::corridor::Corridor;
    /// use ladder::model::{Point, Side, Vector};
    /// use ladder::policy::alg3::{Alg3, Alg3Params};
    /// use ladder::policy::Observation;
    /// let c = Corridor::default();
    /// let w = c.world();
    /// let a = Alg3::for_corridor("middle-low-high-high".parse().unwrap(), &c, &Alg3Params::default());
    /// let obs = Observation { t: 0, side: Side::A, position: Point::new(100.0, -200.0),
    ///     goal: Point::new(1050.0, 100.0), max_speed: 1.0, radius: 10.0, offset: Vector::zeros(),
    ///     partner_position: Point::new(100.0, -600.0), partner_goal: Point::new(650.0, 100.0),
    ///     ladder_length: 400.0, world: &w };
    /// let t = a.terms(&obs);
    /// // On its path, far from walls, at rest: straight up the leg at full speed.
    /// assert_eq!((t.c, t.f), (Vector::zeros(), Vector::zeros()));
    /// assert!((t.v - Vector::new(0.0, 1.0)).norm() < 1e-9);
    /// ```
    pub fn terms(&self, obs: &Observation<'_>) -> Alg3Terms {
        let p = &self.params;
        // g: towards the target on the path, `lookahead` ahead of the projection.
        let proj = self.path.project(obs.position);
        let target = self
            .path
            .point_at(proj.arc_length + p.lookahead(self.ty.adherence));
        let to = target - obs.position;
        let g = if to.norm() > 0.0 {
            to * (p.g_length / to.norm())
        } else {
            Vector::zeros()
        };
        let f = p.reaction(self.ty.reaction, obs.offset);
        // c: away from walls near the disk, and from walls near the ladder.
        let mut c = Vector::zeros();
        if let Some(w) = obs
            .world
            .nearest_to_disk(obs.position, obs.radius, p.wall_margin)
        {
            let depth = ((p.wall_margin - w.distance) / p.wall_margin).min(1.0);
            c += w.away * (p.wall_gain * 10.0 * depth);
        }
        let [e0, e1] =
            PairState::new(obs.position, obs.partner_position).ladder_ends(obs.ladder_length);
        if let Some(w) = obs.world.nearest_to_segment(e0, e1, p.ladder_margin) {
            let depth = ((p.ladder_margin - w.distance) / p.ladder_margin).min(1.0);
            c += w.away * (p.ladder_gain * 10.0 * depth);
        }
        let o = obs.offset.norm();
        if o > p.offset_guard && p.offset_guard < obs.radius {
            let depth = ((o - p.offset_guard) / (obs.radius - p.offset_guard)).min(1.0);
            c += obs.offset * (p.offset_guard_gain * 10.0 * depth / o);
        }
        let c = clamp_length(c, p.max_correction);
        let u = (g + f + c) * p.scale;
        let v = clamp_length(u, 1.0) * obs.max_speed;
        Alg3Terms { g, f, c, v }
    }
}

impl Policy for Alg3 {
    fn name(&self) -> String {
        format!("ALG3({})", self.ty)
    }

    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        self.terms(obs).v
    }
}
