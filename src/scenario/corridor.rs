//! The corridor with a 90-degree corner of paper Sec. 4.
//!
//! Coordinates: the lower leg is the strip `0 <= x <= w` below the corner
//! square `[0, w] x [0, w]` and goes up (+y); the right leg is the strip
//! `0 <= y <= w` right of the square and goes right (+x). So the inner corner
//! is at `(w, 0)` and the outer corner at `(0, w)`. The walls are five convex
//! obstacles: the inner block (index [`INNER_BLOCK`]) right of the lower leg
//! and below the right leg, the outer left and top walls, and two end caps.
//!
//! The pair starts in the lower leg, aligned with it, robot A (the *front*
//! robot) ahead of robot B (the *rear* robot), each on its own intended path;
//! the goals lie far down the right leg, again on the robots' paths. The
//! study's success rule is the region [`Corridor::past_corner`] (both robot
//! centres out along the right leg), used as [`crate::sim::SimConfig::finish_region`].
//!
//! Each robot's intended path ([`PathChoice`] `in`, `middle` or `out`) is
//! generated from a *guide*: a line at a fixed distance from the inner walls
//! on each straight and a circular arc round the corner; control points are
//! sampled on the guide every [`GuideParams::spacing`] units and joined by a
//! Kochanek-Bartels spline ([`crate::policy::spline`]).
//!
//! ```
//! use ladder::scenario::corridor::{Corridor, PathChoice};
//! let c = Corridor::default();
//! let w = c.world();
//! assert_eq!(w.obstacles.len(), 5);
//! let pts = c.control_points(PathChoice::Out, &Default::default());
//! assert!(pts.windows(2).all(|p| (p[1] - p[0]).norm() <= 25.0 + 1e-9));
//! ```

use crate::model::{ModelError, Pair, PairState, Point, Robot, require_positive};
use crate::sim::Instance;
use crate::world::{Bounds, Obstacle, World};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// Index of the inner block (the wall the inner corner belongs to) in the corridor's obstacles.
pub const INNER_BLOCK: usize = 0;

/// The shape of the corridor and where the pair starts and ends.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Corridor {
    /// Width w of both legs (default: `200`, paper Sec. 4).
    pub width: f64,
    /// Length of the lower leg below the corner square (default: `700`; ours).
    pub lower_leg: f64,
    /// Length of the right leg right of the corner square (default: `900`; ours).
    pub right_leg: f64,
    /// Thickness of the walls (default: `10`; ours, only drawing depends on it).
    pub wall: f64,
    /// Distance of the front robot's start below the inner corner, `y = -start_depth`
    /// (default: `150`; ours: far enough that the pair starts on its straights).
    pub start_depth: f64,
    /// Distance of the front robot's goal from the end of the right leg (default: `50`; ours).
    pub goal_margin: f64,
    /// A robot centre counts as past the corner when `x >= w + clearance`
    /// (default: `20`; ours: the disk and the ladder tip, which lies at most
    /// the radius 10 beyond the centre, are then clear of the corner square).
    pub clearance: f64,
}

impl Default for Corridor {
    fn default() -> Self {
        Corridor {
            width: 200.0,
            lower_leg: 700.0,
            right_leg: 900.0,
            wall: 10.0,
            start_depth: 150.0,
            goal_margin: 50.0,
            clearance: 20.0,
        }
    }
}

/// Which path through the corner a robot intends (paper Sec. 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum PathChoice {
    /// Close to the inner walls.
    In,
    /// Between the walls.
    Middle,
    /// Close to the outer walls.
    Out,
}

impl PathChoice {
    /// All three, in the order in, middle, out.
    pub const ALL: [PathChoice; 3] = [PathChoice::In, PathChoice::Middle, PathChoice::Out];
}

impl std::fmt::Display for PathChoice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PathChoice::In => "in",
            PathChoice::Middle => "middle",
            PathChoice::Out => "out",
        })
    }
}

impl std::str::FromStr for PathChoice {
    type Err = String;

    /// Parses `in`, `middle` or `out`.
    ///
    /// ```
    /// use ladder::scenario::corridor::PathChoice;
    /// assert_eq!("middle".parse::<PathChoice>(), Ok(PathChoice::Middle));
    /// assert!("inner".parse::<PathChoice>().unwrap_err().contains("in, middle or out"));
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s {
            "in" => Ok(PathChoice::In),
            "middle" => Ok(PathChoice::Middle),
            "out" => Ok(PathChoice::Out),
            _ => Err(format!("path `{s}`: expected in, middle or out")),
        }
    }
}

/// The guides the intended paths are sampled from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GuideParams {
    /// Distance of the straights from the inner walls for in, middle and out
    /// (default: `[40, 100, 160]`; issue 3's prototype, the paper gives none).
    pub distance: [f64; 3],
    /// Radius of the arc round the corner for in, middle and out (default:
    /// `[40, 100, 40]`: centred on the inner corner for in and middle, near
    /// the outer corner for out; issue 3's prototype).
    pub radius: [f64; 3],
    /// Arc length between consecutive control points (default: `25`; issue 3's prototype).
    pub spacing: f64,
}

impl Default for GuideParams {
    fn default() -> Self {
        GuideParams {
            distance: [40.0, 100.0, 160.0],
            radius: [40.0, 100.0, 40.0],
            spacing: 25.0,
        }
    }
}

fn index(choice: PathChoice) -> usize {
    match choice {
        PathChoice::In => 0,
        PathChoice::Middle => 1,
        PathChoice::Out => 2,
    }
}

impl Corridor {
    /// Checks that every length is finite and positive and the start fits.
    ///
    /// ```
    /// use ladder::scenario::corridor::Corridor;
    /// assert!(Corridor::default().validate().is_ok());
    /// assert!(Corridor { width: -1.0, ..Default::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), ModelError> {
        require_positive("corridor width", self.width)?;
        require_positive("corridor lower_leg", self.lower_leg)?;
        require_positive("corridor right_leg", self.right_leg)?;
        require_positive("corridor wall", self.wall)?;
        require_positive("corridor start_depth", self.start_depth)?;
        require_positive("corridor goal_margin", self.goal_margin)?;
        require_positive("corridor clearance", self.clearance)?;
        Ok(())
    }

    /// The inner corner `(w, 0)`.
    ///
    /// ```
    /// use ladder::scenario::corridor::Corridor;
    /// assert_eq!(Corridor::default().inner_corner().x, 200.0);
    /// ```
    pub fn inner_corner(&self) -> Point {
        Point::new(self.width, 0.0)
    }

    /// The walls as a world without bounds: the inner block first
    /// ([`INNER_BLOCK`]), then the outer left wall, the outer top wall, the
    /// bottom cap and the right cap.
    ///
    /// ```
    /// use ladder::scenario::corridor::{Corridor, INNER_BLOCK};
    /// use ladder::model::Point;
    /// let w = Corridor::default().world();
    /// let p = w.nearest_to_disk(Point::new(150.0, -50.0), 10.0, 100.0).unwrap();
    /// assert_eq!(p.obstacle, INNER_BLOCK);
    /// ```
    pub fn world(&self) -> World {
        let (w, t) = (self.width, self.wall);
        let (bottom, right) = (-self.lower_leg, w + self.right_leg);
        let rect = |x0, y0, x1, y1| {
            Obstacle::rectangle(Point::new(x0, y0), Point::new(x1, y1))
                .expect("corridor walls have positive size")
        };
        World::with_obstacles(vec![
            rect(w, bottom - t, right + t, 0.0),
            rect(-t, bottom - t, 0.0, w + t),
            rect(-t, w, right + t, w + t),
            rect(0.0, bottom - t, w, bottom),
            rect(right, 0.0, right + t, w),
        ])
    }

    /// The region both robot centres must reach: out along the right leg,
    /// `x >= w + clearance`.
    ///
    /// ```
    /// use ladder::scenario::corridor::Corridor;
    /// use ladder::model::Point;
    /// let r = Corridor::default().past_corner();
    /// assert!(r.contains_point(Point::new(300.0, 100.0)));
    /// assert!(!r.contains_point(Point::new(150.0, 100.0)));
    /// ```
    pub fn past_corner(&self) -> Bounds {
        let w = self.width;
        Bounds::new(
            Point::new(w + self.clearance, 0.0),
            Point::new(w + self.right_leg, w),
        )
        .expect("the right leg has positive size")
    }

    /// Control points of the intended path `choice`: on its guide (a
    /// vertical line at distance `d` from the inner wall `x = w`, an arc of
    /// radius `r` turning right, a horizontal line at distance `d` from the
    /// inner wall `y = 0`), every [`GuideParams::spacing`] units of arc length from
    /// the bottom of the lower leg (`y = -lower_leg`) to the end of the right leg.
    /// The last point is the end of the guide.
    ///
    /// ```
    /// use ladder::scenario::corridor::{Corridor, PathChoice};
    /// let pts = Corridor::default().control_points(PathChoice::In, &Default::default());
    /// assert_eq!(pts[0].x, 160.0); // 40 from the inner wall x = 200
    /// assert_eq!(pts.last().unwrap().y, 40.0); // 40 from the inner wall y = 0
    /// ```
    pub fn control_points(&self, choice: PathChoice, guide: &GuideParams) -> Vec<Point> {
        let (d, r) = (guide.distance[index(choice)], guide.radius[index(choice)]);
        let w = self.width;
        let x = w - d; // the lower straight
        let y = d; // the right straight
        // Arc centre: r right of the lower straight, r below the right straight.
        let c = Point::new(x + r, y - r);
        let up = c.y + self.lower_leg; // length of the lower straight
        let arc = FRAC_PI_2 * r;
        let across = w + self.right_leg - c.x; // length of the right straight
        let total = up + arc + across;
        let at = |s: f64| -> Point {
            if s <= up {
                Point::new(x, -self.lower_leg + s)
            } else if s <= up + arc {
                let phi = (s - up) / r; // 0 at the left of the centre, pi/2 on top
                Point::new(c.x - r * phi.cos(), c.y + r * phi.sin())
            } else {
                Point::new(c.x + (s - up - arc), y)
            }
        };
        let n = (total / guide.spacing).ceil() as usize;
        (0..=n)
            .map(|i| at((i as f64 * guide.spacing).min(total)))
            .collect()
    }

    /// Where the pair starts and ends for a front robot on `front` and a rear
    /// robot on `rear`: both with zero offset, the front robot at
    /// `y = -start_depth` on its path's lower straight and the rear one
    /// `l` behind it on its own; the goals `goal_margin` from the right leg's
    /// end, on the paths' right straights, the rear `l` behind the front.
    ///
    /// ```
    /// use ladder::scenario::corridor::{Corridor, PathChoice};
    /// let (s, g) = Corridor::default().start_goal(PathChoice::In, PathChoice::Out,
    ///     &Default::default(), 450.0);
    /// assert!((s.distance() - 450.0).abs() < 1e-9 && (g.distance() - 450.0).abs() < 1e-9);
    /// ```
    pub fn start_goal(
        &self,
        front: PathChoice,
        rear: PathChoice,
        guide: &GuideParams,
        ladder: f64,
    ) -> (PairState, PairState) {
        let w = self.width;
        let (df, dr) = (guide.distance[index(front)], guide.distance[index(rear)]);
        let dd = df - dr;
        let along = (ladder * ladder - dd * dd).max(0.0).sqrt();
        let sf = Point::new(w - df, -self.start_depth);
        let sr = Point::new(w - dr, -self.start_depth - along);
        let gf = Point::new(w + self.right_leg - self.goal_margin, df);
        let gr = Point::new(gf.x - along, dr);
        (PairState::new(sf, sr), PairState::new(gf, gr))
    }

    /// The instance: robot A in front on `front`, robot B behind on `rear`.
    ///
    /// ```
    /// use ladder::scenario::corridor::{Corridor, PathChoice};
    /// use ladder::model::Robot;
    /// let i = Corridor::default().instance(
    ///     (Robot::with_speed(2.0).unwrap(), PathChoice::Out),
    ///     (Robot::with_speed(1.0).unwrap(), PathChoice::Out),
    ///     &Default::default(), 460.0).unwrap();
    /// assert!(i.validate().is_ok());
    /// ```
    pub fn instance(
        &self,
        front: (Robot, PathChoice),
        rear: (Robot, PathChoice),
        guide: &GuideParams,
        ladder: f64,
    ) -> Result<Instance, ModelError> {
        self.validate()?;
        let pair = Pair {
            robots: [front.0, rear.0],
            ladder_length: ladder,
        };
        pair.validate()?;
        let (start, goal) = self.start_goal(front.1, rear.1, guide, ladder);
        Ok(Instance {
            pair,
            world: self.world(),
            start,
            goal,
        })
    }
}
