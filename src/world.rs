//! The workspace the pair moves in.
//!
//! The obstacle-free workspace of paper Sec. 3 is [`World::free`]. A world may
//! also be bounded by an axis-aligned rectangle that both robot disks and the
//! ladder must stay inside (the `fig8` workspace of the search scenarios is
//! `[0,600] x [0,400]`). Obstacles are convex polygons held as
//! `parry2d-f64` shapes (the corridor of paper Sec. 4 is built by
//! [`crate::scenario::corridor`]); [`World::check_step`] tests the motion between two
//! steps with swept shapes, and [`World::nearest_to_disk`] /
//! [`World::nearest_to_segment`] give policies the gap and direction to the
//! nearest wall.
//!
//! Every query first asks which obstacles' bounding boxes come near the
//! queried shape's box: a scan of the list for a few obstacles, and for
//! [`INDEX_MIN_OBSTACLES`] or more a bounding-volume hierarchy over the
//! boxes (`parry2d-f64`'s [`Bvh`], built on the first query and rebuilt
//! after any change of [`World::obstacles`]), so that a query costs
//! O(log n) plus the obstacles it comes near. Either way the candidates
//! are then tested in the order of the list, exactly as a scan of every
//! obstacle would test them: the answers (which obstacle, which distance)
//! are the same, only found sooner.

use crate::model::{Pair, PairState, Point, Side, Vector};
use nalgebra::Isometry2;
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use parry2d_f64::query;
use parry2d_f64::shape::{Ball, Capsule, ConvexPolygon, Segment, Shape};
use serde::{Deserialize, Serialize};
use smallvec::SmallVec;
use std::sync::OnceLock;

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
    /// A robot's disk touched an obstacle (a wall).
    RobotObstacle {
        /// The robot.
        side: Side,
        /// Index of the obstacle in [`World::obstacles`].
        obstacle: usize,
    },
    /// The ladder touched an obstacle (a wall).
    LadderObstacle {
        /// Index of the obstacle in [`World::obstacles`].
        obstacle: usize,
    },
}

impl Contact {
    /// Whether a robot disk (not the ladder) made the contact.
    ///
    /// ```
    /// use ladder::world::Contact;
    /// use ladder::model::Side;
    /// assert!(Contact::RobotObstacle { side: Side::A, obstacle: 0 }.is_robot());
    /// assert!(!Contact::LadderObstacle { obstacle: 0 }.is_robot());
    /// ```
    pub fn is_robot(&self) -> bool {
        matches!(
            self,
            Contact::RobotBounds(_) | Contact::RobotObstacle { .. }
        )
    }
}

impl std::fmt::Display for Contact {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Contact::RobotBounds(s) => write!(f, "robot {s:?} left the workspace bounds"),
            Contact::LadderBounds => write!(f, "the ladder left the workspace bounds"),
            Contact::RobotObstacle { side, obstacle } => {
                write!(f, "robot {side:?} hit obstacle {obstacle}")
            }
            Contact::LadderObstacle { obstacle } => write!(f, "the ladder hit obstacle {obstacle}"),
        }
    }
}

/// A convex polygonal obstacle (a wall), kept both as its vertices and as a
/// `parry2d-f64` [`ConvexPolygon`] for the queries.
///
/// Non-convex walls are unions of several convex obstacles (see
/// [`crate::scenario::corridor`]).
#[derive(Debug, Clone)]
pub struct Obstacle {
    shape: ConvexPolygon,
    aabb: Aabb,
    /// The edges' unit normals that are not axis-aligned (one of each
    /// parallel pair), with the obstacle's extent along each, for
    /// [`Obstacle::clearly_apart`] (the axis-aligned ones are the bounding
    /// box's, which [`Obstacle::near_box`] tests).
    slanted: Vec<Axis>,
}

impl Obstacle {
    /// The convex hull of `points`; `None` if it has no area or a coordinate
    /// is not finite. A hull of more than [`MAX_HULL_VERTICES`] vertices is
    /// replaced by a circumscribing polygon of at most that many
    /// (see that constant), which contains it.
    ///
    /// ```
    /// use ladder::world::Obstacle;
    /// use ladder::model::Point;
    /// let tri = Obstacle::convex_hull(&[Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(0.0, 1.0)]);
    /// assert_eq!(tri.unwrap().vertices().len(), 3);
    /// assert!(Obstacle::convex_hull(&[Point::new(0.0, 0.0), Point::new(1.0, 1.0)]).is_none());
    /// // Too small or too flat to be a wall (parry's hull would panic on these).
    /// assert!(Obstacle::rectangle(Point::new(0.0, 0.0), Point::new(1e-320, 1e-320)).is_none());
    /// assert!(Obstacle::convex_hull(&[Point::new(0.0, 0.0), Point::new(1.0, 1.0), Point::new(2.0, 2.0 + 1e-13)]).is_none());
    /// ```
    pub fn convex_hull(points: &[Point]) -> Option<Obstacle> {
        if !points.iter().all(|p| p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        // parry's hull panics (index out of bounds) on nearly flat or tiny
        // inputs, e.g. a rectangle of side 1e-320: require a spread that is
        // clearly two-dimensional first.
        let p0 = *points.first()?;
        let far = points.iter().max_by(|a, b| {
            (**a - p0)
                .norm_squared()
                .total_cmp(&(**b - p0).norm_squared())
        })?;
        let axis = far - p0;
        let spread = points
            .iter()
            .map(|p| (axis.x * (p.y - p0.y) - axis.y * (p.x - p0.x)).abs())
            .fold(0.0, f64::max);
        if !(axis.norm_squared() > 1e-18 && spread > 1e-9 * axis.norm_squared()) {
            return None;
        }
        let mut hull = parry2d_f64::transformation::convex_hull(points);
        if hull.len() > MAX_HULL_VERTICES {
            hull = circumscribe(&hull);
        }
        let shape = ConvexPolygon::from_convex_polyline(hull)?;
        let aabb = shape.local_aabb();
        let slanted = slanted_normals(shape.points());
        Some(Obstacle {
            shape,
            aabb,
            slanted,
        })
    }

    /// The axis-aligned rectangle `[min.x, max.x] x [min.y, max.y]`; `None`
    /// unless `min < max` in both axes.
    ///
    /// ```
    /// use ladder::world::Obstacle;
    /// use ladder::model::Point;
    /// let r = Obstacle::rectangle(Point::new(0.0, 0.0), Point::new(2.0, 1.0)).unwrap();
    /// assert_eq!(r.vertices().len(), 4);
    /// ```
    pub fn rectangle(min: Point, max: Point) -> Option<Obstacle> {
        Bounds::new(min, max)?;
        Obstacle::convex_hull(&[min, Point::new(max.x, min.y), max, Point::new(min.x, max.y)])
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[Point] {
        self.shape.points()
    }

    /// The parry shape (in world coordinates: its pose is the identity).
    pub fn shape(&self) -> &ConvexPolygon {
        &self.shape
    }

    /// Whether the obstacle's bounding box comes within `margin` of the box `[lo, hi]`.
    fn near_box(&self, lo: Point, hi: Point, margin: f64) -> bool {
        self.aabb.mins.x <= hi.x + margin
            && self.aabb.maxs.x >= lo.x - margin
            && self.aabb.mins.y <= hi.y + margin
            && self.aabb.maxs.y >= lo.y - margin
    }

    /// Whether a separating axis proves that the obstacle is more than
    /// `gap` + [`SEPARATION_SLACK`] away from the convex hull of `pts` grown
    /// by `radius`. The axes tried are the normals of the closed polygon
    /// through `pts` (in order, stopping at the first that separates) and
    /// the obstacle's slanted edge normals. A cheap, conservative filter
    /// before the exact parry query: `true` only where that query would find
    /// no contact within `gap`, so skipping the query changes no result;
    /// `false` decides nothing.
    fn clearly_apart(&self, pts: &[Point], radius: f64, gap: f64) -> bool {
        let need = gap + radius + SEPARATION_SLACK;
        let verts = self.vertices();
        let shape_axes = (0..pts.len()).any(|i| {
            let d = pts[(i + 1) % pts.len()] - pts[i];
            // The normal (-d.y, d.x) is not normalized: gaps along it are
            // |d| times the true ones, so they are compared squared with
            // need^2 |d|^2 (no square root).
            let n = Vector::new(-d.y, d.x);
            let len2 = n.norm_squared();
            if len2 == 0.0 {
                return false;
            }
            let (olo, ohi) = extent(verts, &n);
            let (slo, shi) = extent(pts, &n);
            let g = (slo - ohi).max(olo - shi);
            g > 0.0 && g * g > need * need * len2
        });
        shape_axes
            || self.slanted.iter().any(|a| {
                let (slo, shi) = extent(pts, &a.n);
                slo - a.hi > need || a.lo - shi > need
            })
    }
}

/// The margin by which [`Obstacle::clearly_apart`] must find the shapes
/// apart before the exact query is skipped: far above the rounding error of
/// the projections and of parry's GJK at the workspace's scale (coordinates
/// up to thousands), far below any gap the simulation resolves.
const SEPARATION_SLACK: f64 = 1e-6;

/// The smallest and largest projection of `pts` on `n`.
fn extent(pts: &[Point], n: &Vector) -> (f64, f64) {
    pts.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            let d = p.x * n.x + p.y * n.y;
            (lo.min(d), hi.max(d))
        })
}

/// A unit axis and the extent of an obstacle along it.
#[derive(Debug, Clone, Copy)]
struct Axis {
    n: Vector,
    lo: f64,
    hi: f64,
}

/// The unit normals of the convex polygon `verts` that are not
/// axis-aligned, one of each parallel pair, with the polygon's extent
/// along each.
/// How many of `points` are corners of their convex hull, before any
/// merging of nearly collinear edges (parry's hull): a list of vertices is
/// convex when this equals its length.
///
/// ```
/// use ladder::model::Point;
/// let square = [Point::new(0.0, 0.0), Point::new(1.0, 0.0), Point::new(1.0, 1.0), Point::new(0.0, 1.0)];
/// assert_eq!(ladder::world::hull_corners(&square), 4);
/// let dent = [square[0], square[1], Point::new(0.5, 0.2), square[2], square[3]];
/// assert_eq!(ladder::world::hull_corners(&dent), 4);
/// ```
pub fn hull_corners(points: &[Point]) -> usize {
    parry2d_f64::transformation::convex_hull(points).len()
}

/// The most vertices an obstacle keeps (default: `4096`). A convex hull
/// with more (a finely sampled circle, say) is replaced by the polygon that
/// the rule below builds: parry merges adjacent edges whose normals differ
/// by less than about `1.7e-4` rad, which leaves nothing of a regular polygon
/// of more than about 36,000 sides, and the separating-axis test of the
/// world costs the square of the edge count.
pub const MAX_HULL_VERTICES: usize = 4096;

/// A convex polygon containing the counter-clockwise convex polygon `hull`
/// with at most about [`MAX_HULL_VERTICES`] edges: walking the edges, an
/// edge is kept when its direction has turned by at least `2 pi /
/// MAX_HULL_VERTICES` from the last kept edge, and the lines of consecutive
/// kept edges are intersected. Every kept line supports `hull`, so the
/// result contains it (the obstacle grows, never shrinks: a circle of
/// radius `r` by at most about `r delta^2 / 8`, `2e-5 r` here).
fn circumscribe(hull: &[Point]) -> Vec<Point> {
    let n = hull.len();
    let delta = std::f64::consts::TAU / MAX_HULL_VERTICES as f64;
    let dir = |i: usize| hull[(i + 1) % n] - hull[i];
    let angle = |i: usize| {
        let d = dir(i);
        d.y.atan2(d.x)
    };
    let turn = |from: f64, to: f64| (to - from).rem_euclid(std::f64::consts::TAU);
    let mut kept = vec![0];
    let mut last = angle(0);
    for i in 1..n {
        let a = angle(i);
        if turn(last, a) >= delta {
            kept.push(i);
            last = a;
        }
    }
    // Close the loop: the last kept edge must turn by delta into the first.
    while kept.len() > 3 && turn(angle(kept[kept.len() - 1]), angle(0)) < delta {
        kept.pop();
    }
    let m = kept.len();
    (0..m)
        .map(|j| {
            let (i, k) = (kept[j], kept[(j + 1) % m]);
            let (p, d, q, e) = (hull[i], dir(i), hull[k], dir(k));
            let t = (q - p).perp(&e) / d.perp(&e);
            p + d * t
        })
        .collect()
}

fn slanted_normals(verts: &[Point]) -> Vec<Axis> {
    let mut out: Vec<Axis> = Vec::new();
    for (i, a) in verts.iter().enumerate() {
        let d = verts[(i + 1) % verts.len()] - a;
        let len = d.norm();
        if len <= 0.0 || d.x == 0.0 || d.y == 0.0 {
            continue;
        }
        let n = Vector::new(-d.y / len, d.x / len);
        if out.iter().any(|b| n.perp(&b.n).abs() < 1e-12) {
            continue;
        }
        let (lo, hi) = extent(verts, &n);
        out.push(Axis { n, lo, hi });
    }
    out
}

impl PartialEq for Obstacle {
    fn eq(&self, other: &Self) -> bool {
        self.vertices() == other.vertices()
    }
}

impl Serialize for Obstacle {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.vertices().serialize(s)
    }
}

impl<'de> Deserialize<'de> for Obstacle {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let pts = Vec::<Point>::deserialize(d)?;
        Obstacle::convex_hull(&pts).ok_or_else(|| {
            serde::de::Error::custom("an obstacle needs three finite, not collinear vertices")
        })
    }
}

/// Worlds with at least this many obstacles answer queries through a
/// bounding-volume hierarchy over the obstacles' boxes; below it a scan of
/// the list is as fast. Both give the same answers.
///
/// ```
/// assert_eq!(ladder::world::INDEX_MIN_OBSTACLES, 8);
/// ```
pub const INDEX_MIN_OBSTACLES: usize = 8;

/// The obstacles of a [`World`]: a list (read it as a slice, change it with
/// [`Obstacles::push`], [`Extend`] or by index) and, built on the first
/// query and dropped by any change, a bounding-volume hierarchy over the
/// obstacles' boxes ([`INDEX_MIN_OBSTACLES`]). Serialized as the list.
/// Every list made or changed takes a new [`Obstacles::stamp`], so that
/// what was computed from a list can be kept while its stamp stays.
///
/// ```
/// use ladder::world::{Obstacle, Obstacles};
/// use ladder::model::Point;
/// let mut o = Obstacles::default();
/// o.push(Obstacle::rectangle(Point::new(0.0, 0.0), Point::new(1.0, 1.0)).unwrap());
/// o[0] = Obstacle::rectangle(Point::new(5.0, 0.0), Point::new(6.0, 1.0)).unwrap();
/// assert_eq!(o.len(), 1);
/// assert_eq!(o[0].vertices()[0].x, 5.0);
/// ```
#[derive(Clone)]
pub struct Obstacles {
    list: Vec<Obstacle>,
    index: OnceLock<Bvh>,
    /// From how many obstacles on the hierarchy answers (the tests set it
    /// to compare the hierarchy with the scan).
    index_min: usize,
    /// See [`Obstacles::stamp`].
    stamp: u64,
}

/// The next [`Obstacles::stamp`] to give out (starts at 1; a `u64` does not
/// wrap in any run).
static NEXT_STAMP: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

fn fresh_stamp() -> u64 {
    NEXT_STAMP.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
}

impl Default for Obstacles {
    fn default() -> Obstacles {
        Obstacles::from(Vec::new())
    }
}

impl Obstacles {
    /// Appends an obstacle (its index is the old length).
    pub fn push(&mut self, o: Obstacle) {
        self.changed();
        self.list.push(o);
    }

    /// An identity of the list's contents: two lists with the same stamp
    /// hold the same obstacles. A new list (made, deserialized) takes a
    /// stamp no other list has had in this process, and so does a list at
    /// every change ([`Obstacles::push`], [`Extend`], an obstacle reached
    /// by index for writing: the list's only `&mut` paths, its fields being
    /// private and an [`Obstacle`] unchangeable but by replacing it); a
    /// clone keeps its original's stamp until one of them changes. A memo
    /// of results computed from a world's obstacles (such as
    /// [`crate::search::SuccessorMemo`]) compares this one word instead of
    /// every obstacle.
    ///
    /// ```
    /// use ladder::world::{Obstacle, Obstacles};
    /// use ladder::model::Point;
    /// let square = |x: f64| Obstacle::rectangle(Point::new(x, 0.0), Point::new(x + 1.0, 1.0)).unwrap();
    /// let mut o = Obstacles::from(vec![square(0.0)]);
    /// let copy = o.clone();
    /// assert_eq!(copy.stamp(), o.stamp());
    /// let before = o.stamp();
    /// o[0] = square(5.0);
    /// assert_ne!(o.stamp(), before);
    /// assert_ne!(o.stamp(), copy.stamp());
    /// // Another list with the same obstacles has its own stamp.
    /// assert_ne!(Obstacles::from(vec![square(5.0)]).stamp(), o.stamp());
    /// ```
    pub fn stamp(&self) -> u64 {
        self.stamp
    }

    /// Drops what was derived from the list (before a change).
    fn changed(&mut self) {
        self.index = OnceLock::new();
        self.stamp = fresh_stamp();
    }

    /// The obstacles as a list.
    pub fn as_slice(&self) -> &[Obstacle] {
        &self.list
    }

    /// The hierarchy over the boxes, built on first use.
    fn index(&self) -> &Bvh {
        self.index.get_or_init(|| {
            Bvh::from_iter(
                BvhBuildStrategy::Binned,
                self.list.iter().map(|o| o.aabb).enumerate(),
            )
        })
    }

    /// The indices, in increasing order, of the obstacles whose bounding
    /// box comes within `margin` of the box `[lo, hi]` (the test of
    /// [`Obstacle::near_box`]).
    fn near(&self, lo: Point, hi: Point, margin: f64) -> Candidates {
        let mut out = Candidates::new();
        if self.list.len() < self.index_min {
            out.extend(
                (0..self.list.len() as u32)
                    .filter(|&i| self.list[i as usize].near_box(lo, hi, margin)),
            );
            return out;
        }
        // The leaves' boxes are the obstacles' own and an inner node's box
        // holds its leaves' (minima and maxima, exact), so the hierarchy
        // yields every obstacle that `near_box` accepts; `near_box` then
        // decides with the very same comparisons as a scan.
        let query = Aabb::new(
            Point::new(lo.x - margin, lo.y - margin),
            Point::new(hi.x + margin, hi.y + margin),
        );
        out.extend(
            self.index()
                .leaves(|node| node.aabb().intersects(&query))
                .filter(|&i| self.list[i as usize].near_box(lo, hi, margin)),
        );
        out.sort_unstable();
        out
    }
}

/// Obstacle indices of one query.
type Candidates = SmallVec<[u32; 16]>;

impl std::ops::Deref for Obstacles {
    type Target = [Obstacle];
    fn deref(&self) -> &[Obstacle] {
        &self.list
    }
}

impl std::ops::Index<usize> for Obstacles {
    type Output = Obstacle;
    fn index(&self, i: usize) -> &Obstacle {
        &self.list[i]
    }
}

impl std::ops::IndexMut<usize> for Obstacles {
    fn index_mut(&mut self, i: usize) -> &mut Obstacle {
        self.changed();
        &mut self.list[i]
    }
}

impl<'a> IntoIterator for &'a Obstacles {
    type Item = &'a Obstacle;
    type IntoIter = std::slice::Iter<'a, Obstacle>;
    fn into_iter(self) -> Self::IntoIter {
        self.list.iter()
    }
}

impl From<Vec<Obstacle>> for Obstacles {
    fn from(list: Vec<Obstacle>) -> Obstacles {
        Obstacles {
            list,
            index: OnceLock::new(),
            index_min: INDEX_MIN_OBSTACLES,
            stamp: fresh_stamp(),
        }
    }
}

impl FromIterator<Obstacle> for Obstacles {
    fn from_iter<I: IntoIterator<Item = Obstacle>>(iter: I) -> Obstacles {
        Obstacles::from(iter.into_iter().collect::<Vec<_>>())
    }
}

impl Extend<Obstacle> for Obstacles {
    fn extend<I: IntoIterator<Item = Obstacle>>(&mut self, iter: I) {
        self.changed();
        self.list.extend(iter);
    }
}

impl PartialEq for Obstacles {
    fn eq(&self, other: &Self) -> bool {
        self.list == other.list
    }
}

impl std::fmt::Debug for Obstacles {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.list.fmt(f)
    }
}

impl Serialize for Obstacles {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.list.serialize(s)
    }
}

impl<'de> Deserialize<'de> for Obstacles {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        Vec::<Obstacle>::deserialize(d).map(Obstacles::from)
    }
}

/// The nearest obstacle to a robot disk or to the ladder (see
/// [`World::nearest_to_disk`] and [`World::nearest_to_segment`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Proximity {
    /// Index of the obstacle in [`World::obstacles`].
    pub obstacle: usize,
    /// Signed gap between the shape and the obstacle: positive when apart,
    /// zero when touching, negative when overlapping.
    pub distance: f64,
    /// The closest point on the queried shape (for a disk: on its rim).
    pub on_shape: Point,
    /// The closest point on the obstacle.
    pub on_obstacle: Point,
    /// Unit normal pointing from the obstacle towards the shape: the
    /// direction in which moving the shape increases the gap.
    pub away: Vector,
}

/// Parameters of the step check.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CheckParams {
    /// Number of equal sub-steps into which a simulator step is cut for the
    /// ladder's swept test and the bounds test (default: `4`).
    ///
    /// Robot disks move on straight segments within a step, so their swept
    /// test against obstacles is exact (a capsule) and needs no sub-steps. The
    /// ladder's ends do not move on straight lines (the ladder stays centred
    /// between the robots and turns), so each sub-step is tested with the
    /// convex hull of the ladder at both of its ends, which contains the area
    /// swept by a segment whose ends move linearly; the true ends stray from
    /// those lines by about `l theta^2 / 16` for a turn `theta` per sub-step,
    /// below `1e-3` for the paper's speeds (|v| <= 2) and ladders (l <= 490).
    pub substeps: u32,
}

impl Default for CheckParams {
    fn default() -> Self {
        CheckParams { substeps: 4 }
    }
}

/// A workspace: optional bounds and convex obstacles (walls).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct World {
    /// The rectangle the pair must stay inside; `None` for the unbounded plane.
    pub bounds: Option<Bounds>,
    /// Parameters of the collision check.
    pub check: CheckParams,
    /// Convex obstacles; robot disks and the ladder must not touch them.
    #[serde(default)]
    pub obstacles: Obstacles,
}

fn at(p: Point) -> Isometry2<f64> {
    Isometry2::translation(p.x, p.y)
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

    /// An unbounded plane with the given obstacles.
    ///
    /// ```
    /// use ladder::world::{Obstacle, World};
    /// use ladder::model::Point;
    /// let wall = Obstacle::rectangle(Point::new(0.0, 0.0), Point::new(1.0, 100.0)).unwrap();
    /// assert_eq!(World::with_obstacles(vec![wall]).obstacles.len(), 1);
    /// ```
    pub fn with_obstacles(obstacles: Vec<Obstacle>) -> World {
        World {
            obstacles: obstacles.into(),
            ..World::default()
        }
    }

    /// The outlines of all obstacles (counter-clockwise vertex lists), for drawing.
    ///
    /// ```
    /// use ladder::world::{Obstacle, World};
    /// use ladder::model::Point;
    /// let wall = Obstacle::rectangle(Point::new(0.0, 0.0), Point::new(1.0, 100.0)).unwrap();
    /// assert_eq!(World::with_obstacles(vec![wall]).obstacle_outlines()[0].len(), 4);
    /// ```
    pub fn obstacle_outlines(&self) -> Vec<Vec<Point>> {
        self.obstacles
            .iter()
            .map(|o| o.vertices().to_vec())
            .collect()
    }

    /// The obstacle nearest to the disk of radius `radius` centred at
    /// `center`, among those whose gap is at most `max_gap`; `None` if there is
    /// none that close.
    ///
    /// ```
    /// use ladder::world::{Obstacle, World};
    /// use ladder::model::Point;
    /// let w = World::with_obstacles(vec![
    ///     Obstacle::rectangle(Point::new(-10.0, 0.0), Point::new(0.0, 100.0)).unwrap()]);
    /// let p = w.nearest_to_disk(Point::new(15.0, 50.0), 10.0, 20.0).unwrap();
    /// assert!((p.distance - 5.0).abs() < 1e-9 && (p.away.x - 1.0).abs() < 1e-9);
    /// assert!(w.nearest_to_disk(Point::new(50.0, 50.0), 10.0, 20.0).is_none());
    /// ```
    pub fn nearest_to_disk(&self, center: Point, radius: f64, max_gap: f64) -> Option<Proximity> {
        let ball = Ball::new(radius);
        let r = Vector::new(radius, radius);
        self.nearest(
            (center - r, center + r),
            (&[center], radius),
            max_gap,
            &at(center),
            &ball,
        )
    }

    /// The obstacle nearest to the segment `a`-`b` (the ladder), among those
    /// whose gap is at most `max_gap`; `None` if there is none that close.
    ///
    /// ```
    /// use ladder::world::{Obstacle, World};
    /// use ladder::model::Point;
    /// let w = World::with_obstacles(vec![
    ///     Obstacle::rectangle(Point::new(0.0, 0.0), Point::new(10.0, 10.0)).unwrap()]);
    /// let p = w.nearest_to_segment(Point::new(-5.0, 13.0), Point::new(20.0, 13.0), 5.0).unwrap();
    /// assert!((p.distance - 3.0).abs() < 1e-9 && (p.away.y - 1.0).abs() < 1e-9);
    /// ```
    pub fn nearest_to_segment(&self, a: Point, b: Point, max_gap: f64) -> Option<Proximity> {
        let seg = Segment::new(a, b);
        let lo = Point::new(a.x.min(b.x), a.y.min(b.y));
        let hi = Point::new(a.x.max(b.x), a.y.max(b.y));
        self.nearest(
            (lo, hi),
            (&[a, b], 0.0),
            max_gap,
            &Isometry2::identity(),
            &seg,
        )
    }

    /// The nearest obstacle within `max_gap` of `shape` at `pose`; `bbox`
    /// is its bounding box and `hull` the same shape for the filter (the
    /// convex hull of the points grown by the radius).
    fn nearest(
        &self,
        bbox: (Point, Point),
        hull: (&[Point], f64),
        max_gap: f64,
        pose: &Isometry2<f64>,
        shape: &dyn Shape,
    ) -> Option<Proximity> {
        let id = Isometry2::identity();
        let mut best: Option<Proximity> = None;
        for i in self.obstacles.near(bbox.0, bbox.1, max_gap) {
            let i = i as usize;
            let o = &self.obstacles[i];
            if o.clearly_apart(hull.0, hull.1, max_gap) {
                continue;
            }
            let Ok(Some(c)) = query::contact(&id, &o.shape, pose, shape, max_gap) else {
                continue;
            };
            if c.dist <= max_gap && best.is_none_or(|b| c.dist < b.distance) {
                best = Some(Proximity {
                    obstacle: i,
                    distance: c.dist,
                    on_shape: c.point2,
                    on_obstacle: c.point1,
                    away: c.normal1.into_inner(),
                });
            }
        }
        best
    }

    /// The first obstacle (in order, among `near`) that the disk of
    /// `radius` touches while its centre moves from `from` to `to`.
    fn disk_hit(&self, near: &[u32], from: Point, to: Point, radius: f64) -> Option<usize> {
        let (lo, hi) = disk_box(from, to, radius);
        near.iter().map(|&i| i as usize).find(|&i| {
            let o = &self.obstacles[i];
            o.near_box(lo, hi, 0.0) && Self::disk_hits(o, from, to, radius)
        })
    }

    fn disk_hits(o: &Obstacle, from: Point, to: Point, radius: f64) -> bool {
        if o.clearly_apart(&[from, to], radius, 0.0) {
            return false;
        }
        let id = Isometry2::identity();
        // The area swept by a disk moving on a segment is a capsule (exact).
        let hit = if from == to {
            query::intersection_test(&id, &o.shape, &at(from), &Ball::new(radius))
        } else {
            query::intersection_test(&id, &o.shape, &id, &Capsule::new(from, to, radius))
        };
        hit.unwrap_or(true)
    }

    /// The first obstacle (in order, among `near`) that the ladder's sweep
    /// over one sub-step, the convex hull of `ends`, touches. Obstacles whose
    /// box misses the sweep's box, or that a separating axis proves apart,
    /// are skipped; the hull is built once, for the first that is not.
    fn ladder_hit(&self, near: &[u32], ends: &[Point; 4]) -> Option<usize> {
        let (lo, hi) = points_box(ends);
        let id = Isometry2::identity();
        let mut sweep: Option<Result<ConvexPolygon, Segment>> = None;
        near.iter().map(|&i| i as usize).find(|&i| {
            let o = &self.obstacles[i];
            if !o.near_box(lo, hi, 0.0) || o.clearly_apart(ends, 0.0, 0.0) {
                return false;
            }
            let sweep = sweep.get_or_insert_with(|| {
                ConvexPolygon::from_convex_hull(ends).ok_or_else(|| {
                    // Collinear ends: the ladder slid along itself; its sweep is a segment.
                    let (a, b) = farthest_pair(ends);
                    Segment::new(a, b)
                })
            });
            let hit = match sweep {
                Ok(hull) => query::intersection_test(&id, &o.shape, &id, hull),
                Err(seg) => query::intersection_test(&id, &o.shape, &id, seg),
            };
            hit.unwrap_or(true)
        })
    }

    /// Checks one configuration: robots and ladder inside the bounds and
    /// clear of every obstacle (touching counts as a collision). Robots are
    /// checked before the ladder, A before B, obstacles in order.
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
        self.check_bounds(pair, s)
            .or_else(|| self.check_obstacles(pair, s, s))
    }

    fn check_bounds(&self, pair: &Pair, s: &PairState) -> Option<Contact> {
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

    /// Swept test of the motion `from` -> `to` against the obstacles: exact
    /// capsules for the disks, hulls per sub-step for the ladder.
    ///
    /// The obstacles near the whole step (the box of every shape tested)
    /// are looked up once; each shape's test then keeps those near its own
    /// box, in order, as a scan of every obstacle would.
    fn check_obstacles(&self, pair: &Pair, from: &PairState, to: &PairState) -> Option<Contact> {
        if self.obstacles.is_empty() {
            return None;
        }
        let l = pair.ladder_length;
        let n = if from == to {
            1
        } else {
            self.check.substeps.max(1)
        };
        let lerp = |t: f64| {
            PairState::new(
                from.pos[0].lerp(&to.pos[0], t),
                from.pos[1].lerp(&to.pos[1], t),
            )
            .ladder_ends(l)
        };
        let ends: SmallVec<[[Point; 2]; 8]> =
            (0..=n).map(|j| lerp(f64::from(j) / f64::from(n))).collect();
        let disks = Side::BOTH.map(|side| {
            let i = side.index();
            disk_box(from.pos[i], to.pos[i], pair.robot(side).radius)
        });
        let (lo, hi) = ends
            .iter()
            .flatten()
            .fold(disks[0], |(lo, hi), p| (lo.inf(p), hi.sup(p)));
        let (lo, hi) = (lo.inf(&disks[1].0), hi.sup(&disks[1].1));
        let near = self.obstacles.near(lo, hi, 0.0);
        for side in Side::BOTH {
            let i = side.index();
            let r = pair.robot(side).radius;
            if let Some(k) = self.disk_hit(&near, from.pos[i], to.pos[i], r) {
                return Some(Contact::RobotObstacle { side, obstacle: k });
            }
        }
        for w in ends.windows(2) {
            let (prev, next) = (w[0], w[1]);
            let quad = [prev[0], prev[1], next[1], next[0]];
            if let Some(k) = self.ladder_hit(&near, &quad) {
                return Some(Contact::LadderObstacle { obstacle: k });
            }
        }
        None
    }

    /// Checks the motion from `from` to `to` (both robots on straight
    /// segments in unit time). Obstacles: a swept test, so nothing passes
    /// through a thin wall within a step (see [`CheckParams::substeps`]).
    /// Bounds: checked at [`CheckParams::substeps`] intermediate
    /// configurations and at `to`. The start is assumed valid.
    ///
    /// ```
    /// use ladder::world::{Obstacle, World};
    /// use ladder::model::{Pair, PairState, Point};
    /// let s = PairState::new(Point::new(0.0, 0.0), Point::new(100.0, 0.0));
    /// assert!(World::free().check_step(&Pair::default(), &s, &s).is_none());
    /// // A wall 0.1 thick between two positions 30 apart: caught although
    /// // neither end of the step touches it.
    /// let w = World::with_obstacles(vec![
    ///     Obstacle::rectangle(Point::new(50.0, 20.0), Point::new(50.1, 40.0)).unwrap()]);
    /// let a = PairState::new(Point::new(35.0, 30.0), Point::new(35.0, 130.0));
    /// let b = PairState::new(Point::new(65.0, 30.0), Point::new(65.0, 130.0));
    /// assert!(w.check_state(&Pair::default(), &b).is_none());
    /// assert!(w.check_step(&Pair::default(), &a, &b).is_some());
    /// ```
    pub fn check_step(&self, pair: &Pair, from: &PairState, to: &PairState) -> Option<Contact> {
        if self.bounds.is_some() {
            let n = self.check.substeps.max(1);
            let hit = (1..=n).find_map(|i| {
                let t = f64::from(i) / f64::from(n);
                let s = PairState::new(
                    from.pos[0].lerp(&to.pos[0], t),
                    from.pos[1].lerp(&to.pos[1], t),
                );
                self.check_bounds(pair, &s)
            });
            if hit.is_some() {
                return hit;
            }
        }
        self.check_obstacles(pair, from, to)
    }
}

/// The box swept by a disk of radius `radius` whose centre moves from `from` to `to`.
fn disk_box(from: Point, to: Point, radius: f64) -> (Point, Point) {
    let r = Vector::new(radius, radius);
    (
        Point::new(from.x.min(to.x), from.y.min(to.y)) - r,
        Point::new(from.x.max(to.x), from.y.max(to.y)) + r,
    )
}

/// The bounding box of `pts` (not empty).
fn points_box(pts: &[Point]) -> (Point, Point) {
    let lo = pts
        .iter()
        .fold(pts[0], |m, p| Point::new(m.x.min(p.x), m.y.min(p.y)));
    let hi = pts
        .iter()
        .fold(pts[0], |m, p| Point::new(m.x.max(p.x), m.y.max(p.y)));
    (lo, hi)
}

fn farthest_pair(p: &[Point; 4]) -> (Point, Point) {
    let mut best = (p[0], p[1], -1.0);
    for i in 0..4 {
        for j in i + 1..4 {
            let d = (p[i] - p[j]).norm_squared();
            if d > best.2 {
                best = (p[i], p[j], d);
            }
        }
    }
    (best.0, best.1)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn point(rng: &mut ChaCha8Rng, span: f64) -> Point {
        Point::new(rng.random_range(-span..span), rng.random_range(-span..span))
    }

    /// A regular 100,000-gon (which parry alone refuses as flat: its edges
    /// turn by 6.3e-5 rad) becomes an obstacle of at most
    /// MAX_HULL_VERTICES vertices that contains every input point and
    /// grows the circle by less than 1e-4; a small polygon keeps its
    /// vertices exactly.
    #[test]
    fn a_finely_sampled_circle_is_circumscribed() {
        let (c, r, n) = (Point::new(300.0, 200.0), 50.0, 100_000);
        let pts: Vec<Point> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                c + Vector::new(a.cos(), a.sin()) * r
            })
            .collect();
        assert!(ConvexPolygon::from_convex_hull(&pts).is_none());
        let o = Obstacle::convex_hull(&pts).expect("accepted");
        let v = o.vertices();
        assert!(v.len() >= 3 && v.len() <= MAX_HULL_VERTICES, "{}", v.len());
        for q in v {
            let d = (*q - c).norm();
            assert!(d >= r - 1e-9 && d < r + 1e-4, "vertex at {d}");
        }
        let id = Isometry2::identity();
        for p in pts.iter().step_by(97) {
            let inside = c + (p - c) * (1.0 - 1e-9);
            assert!(parry2d_f64::query::PointQuery::contains_point(
                &o.shape, &id, &inside
            ));
        }
        let tri = [
            Point::new(0.0, 0.0),
            Point::new(4.0, 0.0),
            Point::new(0.0, 3.0),
        ];
        assert_eq!(Obstacle::convex_hull(&tri).unwrap().vertices().len(), 3);
    }

    /// Random convex obstacles (rectangles and slanted hulls) and random
    /// hulls of 1, 2 or 4 points grown by a radius: wherever the filter
    /// says "clearly apart", parry's exact query finds no contact within the
    /// gap, so skipping it cannot change a result. The filter must also
    /// skip a good share of the far pairs, or it would be useless.
    #[test]
    fn clearly_apart_never_skips_a_contact() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let id = Isometry2::identity();
        let (mut skipped, mut far) = (0, 0);
        for case in 0..20_000 {
            let o = if case % 2 == 0 {
                let a = point(&mut rng, 50.0);
                let b = a + Vector::new(rng.random_range(1.0..60.0), rng.random_range(1.0..60.0));
                Obstacle::rectangle(a, b).unwrap()
            } else {
                let c = point(&mut rng, 50.0);
                let pts: Vec<Point> = (0..5).map(|_| c + point(&mut rng, 30.0).coords).collect();
                match Obstacle::convex_hull(&pts) {
                    Some(o) => o,
                    None => continue,
                }
            };
            let n = [1, 2, 4][case % 3];
            let base = point(&mut rng, 80.0);
            let pts: Vec<Point> = (0..n)
                .map(|_| base + point(&mut rng, 40.0).coords)
                .collect();
            let radius = if n == 4 {
                0.0
            } else {
                rng.random_range(0.0..10.0)
            };
            let gap = [0.0, 5.0, 24.0][case % 3];
            let apart = o.clearly_apart(&pts, radius, gap);
            let dist = match pts[..] {
                [a] => query::distance(&id, &o.shape, &at(a), &Ball::new(radius)),
                [a, b] => query::distance(&id, &o.shape, &id, &Capsule::new(a, b, radius)),
                _ => {
                    let hull = ConvexPolygon::from_convex_hull(&pts).unwrap();
                    query::distance(&id, &o.shape, &id, &hull)
                }
            }
            .unwrap();
            if apart {
                assert!(
                    dist > gap,
                    "case {case}: skipped at distance {dist} <= gap {gap}"
                );
                skipped += 1;
            }
            if dist > gap + 1.0 {
                far += 1;
            }
        }
        assert!(
            skipped * 2 > far,
            "the filter skipped {skipped} of {far} far pairs"
        );
    }
    /// A random world of `n` convex obstacles (rectangles and slanted
    /// hulls of 3 to 6 points) in a 600 x 600 square, and its twin that
    /// answers every query by scanning the whole list.
    fn random_worlds(rng: &mut ChaCha8Rng, n: usize) -> (World, World) {
        let mut obstacles = Vec::new();
        while obstacles.len() < n {
            let c = Point::new(rng.random_range(0.0..600.0), rng.random_range(0.0..600.0));
            let o = if rng.random_range(0..3) == 0 {
                let pts: Vec<Point> = (0..rng.random_range(3..7))
                    .map(|_| c + point(rng, 25.0).coords)
                    .collect();
                Obstacle::convex_hull(&pts)
            } else {
                let d = Vector::new(rng.random_range(1.0..50.0), rng.random_range(1.0..50.0));
                Obstacle::rectangle(c, c + d)
            };
            obstacles.extend(o);
        }
        let mut indexed = World::with_obstacles(obstacles);
        indexed.bounds = Bounds::new(Point::new(-20.0, -20.0), Point::new(620.0, 620.0));
        indexed.obstacles.index_min = 0;
        let mut scan = indexed.clone();
        scan.obstacles.index_min = usize::MAX;
        (indexed, scan)
    }

    /// Counts of queries that found something, over all the cases of
    /// [`answers_equal_the_scan`]'s generator for one seed.
    fn compare_queries(seed: u64, n: usize) -> [usize; 4] {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (indexed, scan) = random_worlds(&mut rng, n);
        let mut found = [0; 4];
        for q in 0..200 {
            let pair = Pair::new(1.0, 1.0, rng.random_range(20.0..200.0)).unwrap();
            let a = Point::new(rng.random_range(0.0..600.0), rng.random_range(0.0..600.0));
            let dir = rng.random_range(0.0..std::f64::consts::TAU);
            let d = pair.ladder_length + rng.random_range(-5.0..5.0);
            let b = a + Vector::new(dir.cos(), dir.sin()) * d;
            let from = PairState::new(a, b);
            let to = match q % 3 {
                0 => from,
                k => {
                    let step = [2.0, 30.0][k - 1];
                    PairState::new(
                        a + point(&mut rng, step).coords,
                        b + point(&mut rng, step).coords,
                    )
                }
            };
            let step_hit = indexed.check_step(&pair, &from, &to);
            assert_eq!(
                step_hit,
                scan.check_step(&pair, &from, &to),
                "seed {seed} n {n} query {q}"
            );
            assert_eq!(
                indexed.check_state(&pair, &to),
                scan.check_state(&pair, &to)
            );
            let (r, gap) = (rng.random_range(0.0..15.0), rng.random_range(0.0..40.0));
            let disk = indexed.nearest_to_disk(a, r, gap);
            assert_eq!(
                disk,
                scan.nearest_to_disk(a, r, gap),
                "seed {seed} n {n} query {q}"
            );
            let seg = indexed.nearest_to_segment(a, b, gap);
            assert_eq!(
                seg,
                scan.nearest_to_segment(a, b, gap),
                "seed {seed} n {n} query {q}"
            );
            let (lo, hi) = (a.inf(&b), a.sup(&b));
            let near = indexed.obstacles.near(lo, hi, gap);
            assert_eq!(
                near,
                scan.obstacles.near(lo, hi, gap),
                "seed {seed} n {n} query {q}"
            );
            for (k, hit) in [
                matches!(step_hit, Some(Contact::RobotObstacle { .. })),
                matches!(step_hit, Some(Contact::LadderObstacle { .. })),
                disk.is_some(),
                seg.is_some(),
            ]
            .into_iter()
            .enumerate()
            {
                found[k] += usize::from(hit);
            }
        }
        found
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(48))]
        /// The hierarchy changes no answer: on random worlds of up to 400
        /// obstacles, every query (the step check, the state check, the
        /// nearest obstacle to a disk and to a segment, and the candidate
        /// list itself) gives exactly what the scan of every obstacle gives.
        #[test]
        fn answers_equal_the_scan(seed in proptest::prelude::any::<u64>(), n in 0usize..400) {
            compare_queries(seed, n);
        }
    }

    /// The generator of [`answers_equal_the_scan`] makes queries that hit
    /// robots, ladders and nearby obstacles as well as queries that miss:
    /// the comparison covers both.
    #[test]
    fn the_comparison_sees_hits_and_misses() {
        let found = compare_queries(5, 150);
        assert!(found.iter().all(|&f| f > 5 && f < 195), "{found:?}");
    }
}
