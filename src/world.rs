//! The workspace the pair moves in.
//!
//! The obstacle-free workspace of paper Sec. 3 is [`World::free`]. A world may
//! also be bounded by an axis-aligned rectangle that both robot disks and the
//! ladder must stay inside (the `fig8` workspace of the search scenarios is
//! `[0,600] x [0,400]`). Obstacles inside the workspace are added by the
//! corridor and obstacle-map workspaces.

use crate::model::{Pair, PairState, Point, Side};
use serde::{Deserialize, Serialize};

/// An axis-aligned rectangle `[min.x, max.x] x [min.y, max.y]`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bounds {
    /// Lower-left corner.
    pub min: Point,
    /// Upper-right corner.
    pub max: Point,
}

impl Bounds {
    /// A rectangle from its corners; `None` unless `min < max` in both axes
    /// and all coordinates are finite.
    ///
    /// ```
    /// use ladder::world::Bounds;
    /// use ladder::model::Point;
    /// assert!(Bounds::new(Point::new(0.0, 0.0), Point::new(600.0, 400.0)).is_some());
    /// assert!(Bounds::new(Point::new(1.0, 0.0), Point::new(0.0, 400.0)).is_none());
    /// ```
    pub fn new(min: Point, max: Point) -> Option<Bounds> {
        let ok =
            min.iter().chain(max.iter()).all(|c| c.is_finite()) && min.x < max.x && min.y < max.y;
        ok.then_some(Bounds { min, max })
    }

    /// Whether a disk of radius `r` centred at `p` lies inside (touching counts as inside).
    ///
    /// ```
    /// use ladder::world::Bounds;
    /// use ladder::model::Point;
    /// let b = Bounds::new(Point::new(0.0, 0.0), Point::new(100.0, 100.0)).unwrap();
    /// assert!(b.contains_disk(Point::new(10.0, 50.0), 10.0));
    /// assert!(!b.contains_disk(Point::new(9.0, 50.0), 10.0));
    /// ```
    pub fn contains_disk(&self, p: Point, r: f64) -> bool {
        p.x - r >= self.min.x
            && p.x + r <= self.max.x
            && p.y - r >= self.min.y
            && p.y + r <= self.max.y
    }

    /// Whether the point lies inside.
    pub fn contains_point(&self, p: Point) -> bool {
        self.contains_disk(p, 0.0)
    }
}

/// What touched what when a run collides.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Contact {
    /// A robot's disk left the workspace bounds.
    RobotBounds(Side),
    /// The ladder left the workspace bounds.
    LadderBounds,
}

impl std::fmt::Display for Contact {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Contact::RobotBounds(s) => write!(f, "robot {s:?} left the workspace bounds"),
            Contact::LadderBounds => write!(f, "the ladder left the workspace bounds"),
        }
    }
}

/// Parameters of the step check.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CheckParams {
    /// Number of equal sub-steps at which the pair is checked between two
    /// simulator steps, in addition to the step's end (default: `8`). The robots move
    /// on straight segments, so the disks' checks against a convex region are exact at
    /// the end points; the ladder turns within a step, so it is sampled.
    pub substeps: u32,
}

impl Default for CheckParams {
    fn default() -> Self {
        CheckParams { substeps: 8 }
    }
}

/// A workspace: optional bounds (and, in later workspaces, obstacles).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct World {
    /// The rectangle the pair must stay inside; `None` for the unbounded plane.
    pub bounds: Option<Bounds>,
    /// Parameters of the collision check.
    pub check: CheckParams,
}

impl World {
    /// The unbounded, obstacle-free plane of paper Sec. 3.
    ///
    /// ```
    /// use ladder::world::World;
    /// assert!(World::free().bounds.is_none());
    /// ```
    pub fn free() -> World {
        World::default()
    }

    /// A rectangle with no obstacles.
    pub fn bounded(bounds: Bounds) -> World {
        World {
            bounds: Some(bounds),
            ..World::default()
        }
    }

    /// Checks one configuration: robots and ladder inside the bounds.
    ///
    /// ```
    /// use ladder::world::{Bounds, World};
    /// use ladder::model::{Pair, PairState, Point};
    /// let w = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(600.0, 400.0)).unwrap());
    /// let s = PairState::new(Point::new(100.0, 150.0), Point::new(100.0, 250.0));
    /// assert!(w.check_state(&Pair::default(), &s).is_none());
    /// let out = PairState::new(Point::new(5.0, 150.0), Point::new(5.0, 250.0));
    /// assert!(w.check_state(&Pair::default(), &out).is_some());
    /// ```
    pub fn check_state(&self, pair: &Pair, s: &PairState) -> Option<Contact> {
        let b = self.bounds?;
        for side in Side::BOTH {
            if !b.contains_disk(s.pos[side.index()], pair.robot(side).radius) {
                return Some(Contact::RobotBounds(side));
            }
        }
        let [e0, e1] = s.ladder_ends(pair.ladder_length);
        if !b.contains_point(e0) || !b.contains_point(e1) {
            return Some(Contact::LadderBounds);
        }
        None
    }

    /// Checks the motion from `from` to `to` (both robots on straight
    /// segments in unit time) at [`CheckParams::substeps`] intermediate
    /// configurations and at `to`. The start is assumed valid.
    ///
    /// ```
    /// use ladder::world::World;
    /// use ladder::model::{Pair, PairState, Point};
    /// let s = PairState::new(Point::new(0.0, 0.0), Point::new(100.0, 0.0));
    /// assert!(World::free().check_step(&Pair::default(), &s, &s).is_none());
    /// ```
    pub fn check_step(&self, pair: &Pair, from: &PairState, to: &PairState) -> Option<Contact> {
        self.bounds?;
        let n = self.check.substeps.max(1);
        (1..=n).find_map(|i| {
            let t = f64::from(i) / f64::from(n);
            let s = PairState::new(
                from.pos[0].lerp(&to.pos[0], t),
                from.pos[1].lerp(&to.pos[1], t),
            );
            self.check_state(pair, &s)
        })
    }
}
