//! Clearance of the workspace: exact distances to the obstacles and bounds,
//! and a precomputed grid that answers most queries in O(1).
//!
//! - [`Geometry`]: the exact distance from a point or a segment to the
//!   world's convex obstacles and to the outside of its bounds (plain
//!   floating-point geometry on the obstacles' vertices, the same sets the
//!   simulator tests with parry).
//! - [`ClearanceGrid`]: the Euclidean distance transform
//!   ([`heuristics::distance_transform`], linear in the grid's area) of the
//!   samples of a regular grid that lie within half a sample diagonal of an
//!   obstacle or of the outside of the bounds. For every point `p` whose
//!   nearest sample is `q`, `grid(q) - |p - q| - h / sqrt(2)` is a **lower
//!   bound** on the true clearance of `p` (`h` the sample spacing; proof on
//!   [`ClearanceGrid::lower`]). The grid certifies what is clearly free;
//!   near contact, the callers use [`Geometry`], so every test built on the
//!   two is exact up to floating-point rounding.
//! - [`ladder_slack`]: how far every point of a rigid ladder configuration
//!   (two robot disks at the ends of the segment) is from touching
//!   anything, capped, from the two.

use crate::model::{Point, Vector};
use crate::world::{Bounds, World};
use parry2d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry2d_f64::partitioning::{Bvh, BvhBuildStrategy};
use serde::{Deserialize, Serialize};
use smallvec::SmallVec;

/// One convex obstacle as vertices, outward edge normals and a bounding box.
#[derive(Debug, Clone)]
struct Poly {
    verts: Vec<Point>,
    normals: Vec<Vector>,
    /// Per edge `i` (from vertex `i` to the next): its vector and squared
    /// length, as [`point_segment2`] computes them.
    edges: Vec<(Vector, f64)>,
    lo: Point,
    hi: Point,
    /// Whether it is an axis-aligned rectangle (its box).
    is_box: bool,
}

impl Poly {
    fn new(points: &[Point]) -> Poly {
        let mut verts = points.to_vec();
        let n = verts.len();
        let area2: f64 = (0..n)
            .map(|i| {
                let (a, b) = (verts[i], verts[(i + 1) % n]);
                a.x * b.y - a.y * b.x
            })
            .sum();
        if area2 < 0.0 {
            verts.reverse();
        }
        let normals: Vec<Vector> = (0..n)
            .map(|i| {
                let e = verts[(i + 1) % n] - verts[i];
                Vector::new(e.y, -e.x) / e.norm().max(1e-300)
            })
            .collect();
        let lo = verts.iter().fold(verts[0], |m, p| m.inf(p));
        let hi = verts.iter().fold(verts[0], |m, p| m.sup(p));
        let is_box = n == 4
            && normals
                .iter()
                .all(|v| (v.x == 0.0 && v.y.abs() == 1.0) || (v.y == 0.0 && v.x.abs() == 1.0));
        let edges = (0..n)
            .map(|i| {
                let d = verts[(i + 1) % n] - verts[i];
                (d, d.norm_squared())
            })
            .collect();
        Poly {
            verts,
            normals,
            edges,
            lo,
            hi,
            is_box,
        }
    }

    /// Gap between the boxes `[lo, hi]` and this polygon's box (0 if they overlap).
    fn box_gap(&self, lo: Point, hi: Point) -> f64 {
        let dx = (self.lo.x - hi.x).max(lo.x - self.hi.x).max(0.0);
        let dy = (self.lo.y - hi.y).max(lo.y - self.hi.y).max(0.0);
        (dx * dx + dy * dy).sqrt()
    }

    /// Signed distance of `p`: positive outside, negative inside.
    #[inline]
    fn signed_distance(&self, p: Point) -> f64 {
        let mut inside = f64::NEG_INFINITY;
        for (v, nrm) in self.verts.iter().zip(&self.normals) {
            inside = inside.max(nrm.dot(&(p - v)));
        }
        if inside <= 0.0 {
            return inside;
        }
        let mut best = f64::INFINITY;
        for (a, &(d, len2)) in self.verts.iter().zip(&self.edges) {
            best = best.min(point_segment2_along(p, *a, d, len2));
        }
        best.sqrt()
    }

    /// Whether the segment `a`-`b` meets the polygon (separating axes).
    fn meets_segment(&self, a: Point, b: Point) -> bool {
        for (v, nrm) in self.verts.iter().zip(&self.normals) {
            if nrm.dot(&(a - v)) > 0.0 && nrm.dot(&(b - v)) > 0.0 {
                return false;
            }
        }
        let d = b - a;
        let axis = Vector::new(-d.y, d.x);
        if axis.norm_squared() > 0.0 {
            let s0 = axis.dot(&a.coords);
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for v in &self.verts {
                let s = axis.dot(&v.coords);
                lo = lo.min(s);
                hi = hi.max(s);
            }
            if s0 < lo || s0 > hi {
                return false;
            }
        }
        true
    }

    /// Distance between the segment `a`-`b` and the polygon; `-1` if they meet.
    fn segment_distance(&self, a: Point, b: Point) -> f64 {
        if self.meets_segment(a, b) {
            return -1.0;
        }
        let mut best2 = f64::INFINITY;
        for v in &self.verts {
            best2 = best2.min(point_segment2(*v, a, b));
        }
        self.signed_distance(a)
            .min(self.signed_distance(b))
            .min(best2.sqrt())
    }
}

/// For `c`: squares certainly below `c^2` (`x < lo` implies `sqrt(x) < c`)
/// and certainly above it (`x > hi` implies `sqrt(x) >= c`); all of them
/// for `c <= 0` or a `c` that is not finite go to the root.
#[inline]
fn square_band(c: f64) -> (f64, f64) {
    if c > 0.0 && c.is_finite() {
        let c2 = c * c;
        (c2 * (1.0 - 1e-12), c2 * (1.0 + 1e-12))
    } else {
        (f64::NEG_INFINITY, f64::INFINITY)
    }
}

/// Squared distance from `p` to the segment `a`-`b`.
#[inline]
fn point_segment2(p: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    point_segment2_along(p, a, d, d.norm_squared())
}

/// [`point_segment2`] for the segment from `a` along `d` (`len2 = |d|^2`).
#[inline]
fn point_segment2_along(p: Point, a: Point, d: Vector, len2: f64) -> f64 {
    let t = if len2 > 0.0 {
        ((p - a).dot(&d) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + d * t)).norm_squared()
}

/// Signed distance of `p` to the outside of `b` (positive inside).
fn bounds_distance(b: &Bounds, p: Point) -> f64 {
    (p.x - b.min.x)
        .min(b.max.x - p.x)
        .min(p.y - b.min.y)
        .min(b.max.y - p.y)
}

/// Exact distances to the obstacles and bounds of a [`World`].
///
/// The *clearance* of a point is its distance to the nearest obstacle or to
/// the outside of the bounds (negative inside an obstacle or outside the
/// bounds). A robot disk of radius `r` centred at `p` is clear when the
/// clearance exceeds `r`; a segment is clear when it meets no obstacle and
/// both its ends are inside the bounds (the bounds are convex).
///
/// ```
/// use ladder::search::clearance::Geometry;
/// use ladder::model::Point;
/// let g = Geometry::new(&ladder::scenario::file::named("fig8").unwrap().instance.world);
/// // 50 from the square's left side, 150 from the floor.
/// assert!((g.point(Point::new(200.0, 200.0), 1e9) - 50.0).abs() < 1e-9);
/// assert!(g.point(Point::new(300.0, 200.0), 1e9) < 0.0); // inside the square
/// assert!(g.segment(Point::new(200.0, 200.0), Point::new(400.0, 200.0), 1e9) < 0.0);
/// ```
#[derive(Debug, Clone)]
pub struct Geometry {
    polys: Vec<Poly>,
    bounds: Option<Bounds>,
    buckets: Option<Buckets>,
    /// The point queries' buckets, one per reach of [`POINT_REACHES`],
    /// each built when first asked for.
    point_buckets: [std::sync::OnceLock<Buckets>; POINT_REACHES.len()],
    /// The polygons' boxes `[lo.x, lo.y, hi.x, hi.y]`, side by side for
    /// the point queries' box test.
    boxes: Vec<[f64; 4]>,
    /// A bounding-volume hierarchy over the polygons' boxes, for the
    /// queries no buckets answer (a larger cap, a point outside them, a
    /// segment or hull): with either those look at the polygons near the
    /// query instead of all, in the same order, so the answers are the same.
    index: Option<Bvh>,
}

/// The reaches of the buckets for point queries: 12.5 times powers of
/// 1.25, so that a query's bucket lists the polygons within at most 1.25
/// times its cap (beyond the last, the hierarchy answers).
const POINT_REACHES: [f64; 17] = [
    12.5,
    15.625,
    19.53125,
    24.4140625,
    30.517578125,
    38.14697265625,
    47.6837158203125,
    59.604644775390625,
    74.50580596923828,
    93.13225746154785,
    116.41532182693481,
    145.51915228366852,
    181.89894035458565,
    227.37367544323206,
    284.2170943040401,
    355.2713678800501,
    444.0892098500626,
];

/// Polygon indices of one query, in increasing order.
type Near = SmallVec<[u32; 32]>;

/// A uniform grid of buckets, each listing (in increasing order) the
/// polygons whose box comes within `reach` of it: point queries with a cap
/// up to `reach` look at one bucket only.
#[derive(Debug, Clone)]
struct Buckets {
    origin: Point,
    size: f64,
    nx: usize,
    ny: usize,
    reach: f64,
    /// Bucket `b` lists `items[starts[b]..starts[b + 1]]`.
    starts: Vec<u32>,
    items: Vec<u32>,
}

/// Worlds with more obstacles than this get a bucket index.
const BUCKET_MIN_OBSTACLES: usize = 16;

/// The box of all polygons (not empty).
fn polys_box(polys: &[Poly]) -> (Point, Point) {
    let mut lo = polys[0].lo;
    let mut hi = polys[0].hi;
    for p in polys {
        lo = lo.inf(&p.lo);
        hi = hi.sup(&p.hi);
    }
    (lo, hi)
}

impl Buckets {
    /// The segment queries' buckets: about 64 x 64 over the polygons' box
    /// (at least 8 units a side), reaching 50 units.
    fn for_segments(polys: &[Poly]) -> Buckets {
        let (lo, hi) = polys_box(polys);
        let size = ((hi - lo).max() / 64.0).max(8.0);
        Buckets::new(polys, 50.0, size, 0.0)
    }

    /// The point queries' buckets of reach `reach`: a quarter of the reach
    /// a side, or larger for at most 1024 buckets along the longer side. Each range
    /// is widened by a rounding allowance, so that a bucket lists every
    /// polygon within `reach` of every point in it.
    fn for_points(polys: &[Poly], reach: f64) -> Buckets {
        let (lo, hi) = polys_box(polys);
        let extent = (hi - lo).max();
        let size = (reach / 4.0).max(extent / 1024.0).max(1.0);
        let scale = lo.x.abs().max(lo.y.abs()).max(hi.x.abs()).max(hi.y.abs());
        Buckets::new(polys, reach, size, 1e-9 * (1.0 + reach + scale))
    }

    /// Buckets of side `size` over the polygons' box, each listing the
    /// polygons whose box comes within `reach + pad` of it.
    fn new(polys: &[Poly], reach: f64, size: f64, pad: f64) -> Buckets {
        let (lo, hi) = polys_box(polys);
        let nx = ((hi.x - lo.x) / size).ceil() as usize + 1;
        let ny = ((hi.y - lo.y) / size).ceil() as usize + 1;
        let r = reach + pad;
        let range = |p: &Poly| {
            let i0 = (((p.lo.x - r - lo.x) / size).floor().max(0.0)) as usize;
            let j0 = (((p.lo.y - r - lo.y) / size).floor().max(0.0)) as usize;
            let i1 = ((((p.hi.x + r - lo.x) / size).floor()) as usize).min(nx - 1);
            let j1 = ((((p.hi.y + r - lo.y) / size).floor()) as usize).min(ny - 1);
            (i0, i1, j0, j1)
        };
        // Two passes (count, then fill) into one flat list per bucket.
        let mut starts = vec![0u32; nx * ny + 1];
        for p in polys {
            let (i0, i1, j0, j1) = range(p);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    starts[j * nx + i + 1] += 1;
                }
            }
        }
        for b in 0..nx * ny {
            starts[b + 1] += starts[b];
        }
        let mut fill = starts.clone();
        let mut items = vec![0u32; starts[nx * ny] as usize];
        for (k, p) in polys.iter().enumerate() {
            let (i0, i1, j0, j1) = range(p);
            for j in j0..=j1 {
                for i in i0..=i1 {
                    let b = j * nx + i;
                    items[fill[b] as usize] = k as u32;
                    fill[b] += 1;
                }
            }
        }
        Buckets {
            origin: lo,
            size,
            nx,
            ny,
            reach,
            starts,
            items,
        }
    }

    /// The polygons that may come within `cap` of `p`, if this grid can
    /// say (`cap` within its reach and `p` inside it).
    #[inline]
    fn near(&self, p: Point, cap: f64) -> Option<&[u32]> {
        if cap > self.reach {
            return None;
        }
        let fx = (p.x - self.origin.x) / self.size;
        let fy = (p.y - self.origin.y) / self.size;
        if fx < 0.0 || fy < 0.0 || fx >= self.nx as f64 || fy >= self.ny as f64 {
            // Outside the obstacles' box (plus a bucket): none is within
            // `reach` unless the box is nearer than that; fall back.
            return None;
        }
        let b = fy as usize * self.nx + fx as usize;
        Some(&self.items[self.starts[b] as usize..self.starts[b + 1] as usize])
    }
}

impl Geometry {
    /// The geometry of `world`.
    pub fn new(world: &World) -> Geometry {
        let polys: Vec<Poly> = world
            .obstacles
            .iter()
            .map(|o| Poly::new(o.vertices()))
            .collect();
        let buckets = (polys.len() > BUCKET_MIN_OBSTACLES).then(|| Buckets::for_segments(&polys));
        let index = (polys.len() > BUCKET_MIN_OBSTACLES).then(|| {
            Bvh::from_iter(
                BvhBuildStrategy::Binned,
                polys.iter().map(|p| Aabb::new(p.lo, p.hi)).enumerate(),
            )
        });
        Geometry {
            bounds: world.bounds,
            buckets,
            point_buckets: Default::default(),
            boxes: polys
                .iter()
                .map(|p| [p.lo.x, p.lo.y, p.hi.x, p.hi.y])
                .collect(),
            polys,
            index,
        }
    }

    /// The buckets for point queries with a cap up to `cap`: the first of
    /// [`POINT_REACHES`] that covers it, built on first use (none for a
    /// world with few obstacles, or a larger cap).
    fn point_buckets(&self, cap: f64) -> Option<&Buckets> {
        self.buckets.as_ref()?;
        let k = POINT_REACHES.iter().position(|&r| cap <= r)?;
        Some(
            self.point_buckets[k]
                .get_or_init(|| Buckets::for_points(&self.polys, POINT_REACHES[k])),
        )
    }

    /// The polygons whose box may come within `margin` of the box `[lo,
    /// hi]`, in increasing order: every polygon with `box_gap(lo, hi) <=
    /// margin` is among them (the query box is widened by a rounding
    /// allowance), so a loop over them that skips the others by that test
    /// does what a loop over all polygons does. All polygons without the
    /// hierarchy or with an infinite margin.
    fn around(&self, lo: Point, hi: Point, margin: f64) -> Near {
        let all = || (0..self.polys.len() as u32).collect();
        let Some(index) = &self.index else {
            return all();
        };
        let scale = lo.x.abs().max(lo.y.abs()).max(hi.x.abs()).max(hi.y.abs());
        let m = margin + 1e-9 * (1.0 + margin.abs() + scale);
        if !m.is_finite() {
            return all();
        }
        let query = Aabb::new(lo - Vector::repeat(m), hi + Vector::repeat(m));
        let mut out: Near = index
            .leaves(|node| node.aabb().intersects(&query))
            .collect();
        out.sort_unstable();
        out
    }

    /// The obstacles that may come within `cap` of `p`, if the index can say.
    #[inline]
    fn near(&self, p: Point, cap: f64) -> Option<&[u32]> {
        self.buckets.as_ref()?.near(p, cap)
    }

    /// The clearance of `p`, exact where it is below `cap` (else at least `cap`).
    pub fn point(&self, p: Point, cap: f64) -> f64 {
        self.point_below(p, cap, f64::INFINITY)
    }

    /// [`Geometry::point`]`(p, cap)`, the same value, given `above`, a
    /// number that is believed to be at least the clearance of `p` (the
    /// [`ClearanceGrid`]'s upper bound): the polygons are first searched
    /// within `above` only, through the point buckets of that smaller
    /// reach. A search there that finds a polygon nearer than `above` has
    /// found the nearest one (every polygon skipped has a box, and so a
    /// distance, at least the running value); one that finds none falls
    /// back to the whole search, so a wrong `above` costs time, never the
    /// answer.
    fn point_below(&self, p: Point, cap: f64, above: f64) -> f64 {
        let mut c = cap;
        if let Some(b) = &self.bounds {
            c = c.min(bounds_distance(b, p));
        }
        if above < c
            && let Some(list) = self.point_buckets(above).and_then(|b| b.near(p, above))
        {
            let d = self.scan_points(list, p, above);
            if d < above {
                return d;
            }
        }
        if let Some(list) = self.point_buckets(cap).and_then(|b| b.near(p, cap)) {
            return self.scan_points(list, p, c);
        }
        for k in self.around(p, p, c) {
            let poly = &self.polys[k as usize];
            if poly.box_gap(p, p) < c {
                c = c.min(poly.signed_distance(p));
            }
        }
        c
    }

    /// The least of `c` and the signed distances of the polygons of
    /// `list` whose box is nearer to `p` than the running least.
    #[inline]
    fn scan_points(&self, list: &[u32], p: Point, mut c: f64) -> f64 {
        // `Poly::box_gap(p, p) < c`, from the side-by-side boxes, decided
        // on the squares away from the boundary (the root, correctly
        // rounded, is below `c` exactly when the square is below `c^2`
        // up to a few units in the last place) and by the root itself
        // near it: the same decisions, mostly without a root.
        let (mut lo2, mut hi2) = square_band(c);
        for &k in list {
            let [lx, ly, hx, hy] = self.boxes[k as usize];
            let dx = (lx - p.x).max(p.x - hx).max(0.0);
            let dy = (ly - p.y).max(p.y - hy).max(0.0);
            let g2 = dx * dx + dy * dy;
            let near = if g2 < lo2 {
                true
            } else if g2 > hi2 {
                false
            } else {
                g2.sqrt() < c
            };
            if near {
                let d = self.polys[k as usize].signed_distance(p);
                if d < c {
                    c = d;
                    (lo2, hi2) = square_band(c);
                }
            }
        }
        c
    }

    /// The distance from the segment `a`-`b` to the nearest obstacle or to
    /// the outside of the bounds, exact where it is below `cap` (else at
    /// least `cap`); negative (not a depth) when the segment meets an
    /// obstacle or leaves the bounds.
    pub fn segment(&self, a: Point, b: Point, cap: f64) -> f64 {
        let mut c = cap;
        if let Some(bd) = &self.bounds {
            c = c.min(bounds_distance(bd, a)).min(bounds_distance(bd, b));
        }
        let lo = a.inf(&b);
        let hi = a.sup(&b);
        if let Some(bk) = &self.buckets {
            // Pieces no longer than a bucket: each piece's obstacles within
            // `cap` are listed in the bucket of its midpoint when
            // `cap + piece / 2 <= reach`.
            let len = (b - a).norm();
            let pieces = (len / bk.size).ceil().max(1.0);
            if cap + len / pieces / 2.0 <= bk.reach {
                let n = pieces as usize;
                for i in 0..n {
                    let p0 = a + (b - a) * (i as f64 / pieces);
                    let p1 = a + (b - a) * ((i + 1) as f64 / pieces);
                    let Some(list) =
                        self.near(nalgebra::center(&p0, &p1), cap + len / pieces / 2.0)
                    else {
                        return self.segment_all(a, b, lo, hi, c);
                    };
                    let (plo, phi) = (p0.inf(&p1), p0.sup(&p1));
                    for &k in list {
                        let poly = &self.polys[k as usize];
                        if poly.box_gap(plo, phi) < c {
                            c = c.min(poly.segment_distance(p0, p1));
                        }
                    }
                }
                return c;
            }
        }
        self.segment_all(a, b, lo, hi, c)
    }

    fn segment_all(&self, a: Point, b: Point, lo: Point, hi: Point, cap: f64) -> f64 {
        let mut c = cap;
        for k in self.around(lo, hi, cap) {
            let poly = &self.polys[k as usize];
            if poly.box_gap(lo, hi) < c {
                c = c.min(poly.segment_distance(a, b));
            }
        }
        c
    }
}

impl Geometry {
    /// The exact verdict of [`World::check_step`] on the motion `from` ->
    /// `to` of `pair` with `substeps` sub-steps (the world's
    /// [`crate::world::CheckParams::substeps`]): `Some(true)` if it is free,
    /// `Some(false)` if it collides, `None` when some shape comes within
    /// `1e-7` of touching (then only the simulator's own test decides).
    ///
    /// The same shapes as the simulator's: each robot disk swept along its
    /// segment (a capsule) against the obstacles; the ladder's convex hull
    /// between consecutive sub-steps against the obstacles (separating axes:
    /// the polygon's edge normals and the normals of the six lines through
    /// pairs of the hull's four points, a superset of the hull's edge
    /// normals); the disks and the ladder's ends inside the bounds at every
    /// sub-step.
    ///
    /// ```
    /// use ladder::search::clearance::Geometry;
    /// use ladder::model::{PairState, Point, Vector};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let g = Geometry::new(&inst.world);
    /// let s = inst.start;
    /// let right = Vector::new(1.0, 0.0);
    /// let next = PairState::new(s.pos[0] + right, s.pos[1] + right);
    /// assert_eq!(g.step_free(&inst.pair, &s, &next, 4), Some(true));
    /// // Into the square's side: robot A at (239, 150) steps to (241, 150).
    /// let a = PairState::new(Point::new(229.0, 150.0), Point::new(229.0, 50.0));
    /// let b = PairState::new(Point::new(241.0, 150.0), Point::new(241.0, 50.0));
    /// assert_eq!(g.step_free(&inst.pair, &a, &b, 4), Some(false));
    /// ```
    pub fn step_free(
        &self,
        pair: &crate::model::Pair,
        from: &crate::model::PairState,
        to: &crate::model::PairState,
        substeps: u32,
    ) -> Option<bool> {
        const EPS: f64 = 1e-7;
        let mut unsure = false;
        // Robot disks: capsules against the obstacles (the bounds below).
        for i in 0..2 {
            let r = pair.robots[i].radius;
            let d = self.segment_obstacles(from.pos[i], to.pos[i], r + 1.0);
            if d < r - EPS {
                return Some(false);
            }
            if d <= r + EPS {
                unsure = true;
            }
        }
        // The ladder, sub-step by sub-step.
        let l = pair.ladder_length;
        let n = if from == to { 1 } else { substeps.max(1) };
        let ends = |t: f64| {
            crate::model::PairState::new(
                from.pos[0].lerp(&to.pos[0], t),
                from.pos[1].lerp(&to.pos[1], t),
            )
            .ladder_ends(l)
        };
        let mut prev = ends(0.0);
        if let Some(b) = &self.bounds {
            for j in 1..=n {
                let t = f64::from(j) / f64::from(n);
                let e = ends(t);
                for p in e {
                    let c = bounds_distance(b, p);
                    if c < -EPS {
                        return Some(false);
                    }
                    if c <= EPS {
                        unsure = true;
                    }
                }
                let s = crate::model::PairState::new(
                    from.pos[0].lerp(&to.pos[0], t),
                    from.pos[1].lerp(&to.pos[1], t),
                );
                for i in 0..2 {
                    let c = bounds_distance(b, s.pos[i]) - pair.robots[i].radius;
                    if c < -EPS {
                        return Some(false);
                    }
                    if c <= EPS {
                        unsure = true;
                    }
                }
            }
        }
        for j in 1..=n {
            let next = ends(f64::from(j) / f64::from(n));
            let quad = [prev[0], prev[1], next[1], next[0]];
            match self.quad_clear(&quad, EPS) {
                Some(true) => {}
                Some(false) => return Some(false),
                None => unsure = true,
            }
            prev = next;
        }
        if unsure { None } else { Some(true) }
    }

    /// Distance from the segment to the obstacles only (not the bounds),
    /// at least `cap`.
    fn segment_obstacles(&self, a: Point, b: Point, cap: f64) -> f64 {
        let (lo, hi) = (a.inf(&b), a.sup(&b));
        let Some(list) = self.near_box(lo, hi, cap) else {
            return self.segment_all(a, b, lo, hi, cap);
        };
        let mut c = cap;
        for &k in list {
            let poly = &self.polys[k as usize];
            if poly.box_gap(lo, hi) < c {
                c = c.min(poly.segment_distance(a, b));
            }
        }
        c
    }

    /// The obstacles that may come within `margin` of the box `[lo, hi]`,
    /// if the index can say (the box is small enough).
    #[inline]
    fn near_box(&self, lo: Point, hi: Point, margin: f64) -> Option<&[u32]> {
        let half = (hi - lo).norm() / 2.0;
        self.near(nalgebra::center(&lo, &hi), half + margin)
    }

    /// Whether the convex hull of `quad` meets no obstacle: `Some(true)`
    /// separated by more than `eps`, `Some(false)` overlapping by more than
    /// `eps` on every candidate axis, `None` in between.
    fn quad_clear(&self, quad: &[Point; 4], eps: f64) -> Option<bool> {
        let lo = quad.iter().fold(quad[0], |m, p| m.inf(p));
        let hi = quad.iter().fold(quad[0], |m, p| m.sup(p));
        let mut axes: [Vector; 6] = [Vector::zeros(); 6];
        let mut k = 0;
        for i in 0..4 {
            for j in i + 1..4 {
                let d = quad[j] - quad[i];
                let n = Vector::new(-d.y, d.x);
                let len = n.norm();
                if len > 1e-12 {
                    axes[k] = n / len;
                    k += 1;
                }
            }
        }
        let mut unsure = false;
        let around: Near;
        let list = match self.near_box(lo, hi, eps) {
            Some(l) => l,
            None => {
                around = self.around(lo, hi, eps);
                &around
            }
        };
        // The quad's extent along each of its axes, once for all polygons.
        let extent = |axis: &Vector, pts: &[Point]| {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for p in pts {
                let v = axis.dot(&p.coords);
                lo = lo.min(v);
                hi = hi.max(v);
            }
            (lo, hi)
        };
        let mut quad_extents = [(0.0, 0.0); 6];
        for (e, a) in quad_extents.iter_mut().zip(&axes[..k]) {
            *e = extent(a, quad);
        }
        for &pk in list {
            let poly = &self.polys[pk as usize];
            if poly.box_gap(lo, hi) > eps {
                continue;
            }
            // The largest separation over the candidate axes; an axis that
            // separates by more than `eps` decides at once (the largest
            // would too).
            let mut sep = f64::NEG_INFINITY;
            for (a, &(a0, a1)) in axes[..k].iter().zip(&quad_extents) {
                let (b0, b1) = extent(a, &poly.verts);
                sep = sep.max((b0 - a1).max(a0 - b1));
                if sep > eps {
                    break;
                }
            }
            if sep <= eps {
                for nrm in &poly.normals {
                    let (a0, a1) = extent(nrm, quad);
                    let (b0, b1) = extent(nrm, &poly.verts);
                    sep = sep.max((b0 - a1).max(a0 - b1));
                    if sep > eps {
                        break;
                    }
                }
            }
            if sep > eps {
                continue;
            }
            if sep < -eps {
                return Some(false);
            }
            unsure = true;
        }
        if unsure { None } else { Some(true) }
    }
}

/// Parameters of the [`ClearanceGrid`].
///
/// ```
/// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
/// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
/// let coarse = ClearanceParams { resolution: 4.0 };
/// assert_eq!(ClearanceGrid::new(&w, &[], &coarse).resolution(), 4.0);
/// assert_eq!(ClearanceParams::default().resolution, 1.0);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ClearanceParams {
    /// Sample spacing h in world units; the grid's lower bound is at most
    /// `2 sqrt(2) h` below the clearance (the nearest sample is within
    /// `h / sqrt(2)` of the point, the seeds within `h / sqrt(2)` of the
    /// obstacles, and the bound allows for both twice) (default: `1`, so that a 900 x 900 workspace costs
    /// about 0.8 M samples and a few tens of milliseconds).
    pub resolution: f64,
}

impl Default for ClearanceParams {
    fn default() -> Self {
        ClearanceParams { resolution: 1.0 }
    }
}

/// The clearance of every sample of a grid over the workspace (see the
/// module docs), with the exact [`Geometry`] for queries near contact.
///
/// ```
/// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
/// use ladder::model::Point;
/// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
/// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
/// let p = Point::new(200.0, 200.0); // true clearance 50
/// assert!(g.lower(p) <= 50.0 && g.lower(p) >= 50.0 - 2f64.sqrt() - 1e-3);
/// assert!((g.exact(p, 1e9) - 50.0).abs() < 1e-9);
/// ```
#[derive(Debug, Clone)]
pub struct ClearanceGrid {
    origin: Point,
    h: f64,
    nx: usize,
    ny: usize,
    dist: Vec<f32>,
    /// `h / sqrt(2)` plus a rounding allowance for the `f32` storage.
    slack: f64,
    geometry: Geometry,
    /// The obstacles and bounds the grid was built from (a clone of the
    /// list keeps its [`crate::world::Obstacles::stamp`]): see
    /// [`ClearanceGrid::describes`].
    obstacles: crate::world::Obstacles,
    bounds: Option<Bounds>,
}

impl ClearanceGrid {
    /// The grid over `world`: its bounds (plus two samples), or, when it is
    /// unbounded, the box of its obstacles and of `region`, padded by 10 %
    /// of its diagonal and 20 units.
    pub fn new(world: &World, region: &[Point], params: &ClearanceParams) -> ClearanceGrid {
        let h = params.resolution.max(1e-3);
        let geometry = Geometry::new(world);
        let (lo, hi) = match world.bounds {
            Some(b) => (
                b.min - Vector::repeat(2.0 * h),
                b.max + Vector::repeat(2.0 * h),
            ),
            None => {
                let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
                let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
                for p in geometry
                    .polys
                    .iter()
                    .flat_map(|p| [p.lo, p.hi])
                    .chain(region.iter().copied())
                {
                    lo = lo.inf(&p);
                    hi = hi.sup(&p);
                }
                if !lo.x.is_finite() {
                    lo = Point::origin();
                    hi = Point::origin();
                }
                let pad = 0.1 * (hi - lo).norm() + 20.0;
                (lo - Vector::repeat(pad), hi + Vector::repeat(pad))
            }
        };
        let nx = ((hi.x - lo.x) / h).ceil() as usize + 1;
        let ny = ((hi.y - lo.y) / h).ceil() as usize + 1;
        let mut seeds = vec![false; nx * ny];
        let touch = h * std::f64::consts::FRAC_1_SQRT_2 * (1.0 + 1e-9);
        let sample = |i: usize, j: usize| Point::new(lo.x + i as f64 * h, lo.y + j as f64 * h);
        // Each obstacle marks the samples of its own (padded) box: linear in
        // the obstacles' area, not samples x obstacles. A sample inside an
        // axis-aligned rectangle's closed box is inside it (its signed
        // distance, the largest of four exact coordinate differences, is at
        // most 0): marked without the distance.
        for poly in &geometry.polys {
            let i0 = (((poly.lo.x - touch - lo.x) / h).floor().max(0.0)) as usize;
            let j0 = (((poly.lo.y - touch - lo.y) / h).floor().max(0.0)) as usize;
            let i1 = ((((poly.hi.x + touch - lo.x) / h).ceil()) as usize).min(nx - 1);
            let j1 = ((((poly.hi.y + touch - lo.y) / h).ceil()) as usize).min(ny - 1);
            for j in j0..=j1 {
                let y = lo.y + j as f64 * h;
                let row_in = poly.is_box && y >= poly.lo.y && y <= poly.hi.y;
                for i in i0..=i1 {
                    let k = j * nx + i;
                    if seeds[k] {
                        continue;
                    }
                    let p = sample(i, j);
                    if (row_in && p.x >= poly.lo.x && p.x <= poly.hi.x)
                        || poly.signed_distance(p) <= touch
                    {
                        seeds[k] = true;
                    }
                }
            }
        }
        if let Some(b) = &world.bounds {
            // min(a, b, c, d) <= t exactly when one of them is: per column
            // and per row.
            let near_x: Vec<bool> = (0..nx)
                .map(|i| {
                    let x = sample(i, 0).x;
                    (x - b.min.x).min(b.max.x - x) <= touch
                })
                .collect();
            for j in 0..ny {
                let y = sample(0, j).y;
                let near_y = (y - b.min.y).min(b.max.y - y) <= touch;
                for (seed, &nx_) in seeds[j * nx..(j + 1) * nx].iter_mut().zip(&near_x) {
                    *seed |= near_y || nx_;
                }
            }
        }
        let dist = heuristics::distance_transform_scaled(nx, ny, &seeds, h);
        ClearanceGrid {
            origin: lo,
            h,
            nx,
            ny,
            dist,
            slack: touch + 1e-5 * (1.0 + (hi - lo).norm()),
            geometry,
            obstacles: world.obstacles.clone(),
            bounds: world.bounds,
        }
    }

    /// Whether the grid describes `world`: built from the same bounds and
    /// the same obstacles (the same list, by its
    /// [`crate::world::Obstacles::stamp`], in one comparison; or another
    /// list holding equal obstacles, compared one by one). A grid that does
    /// not describe a world proves nothing about it: [`LadderModel`](super::LadderModel)
    /// tests its successors exactly in a world that was changed after its
    /// grid was built (an obstacle added, moved or replaced in place).
    ///
    /// ```
    /// use ladder::model::Point;
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
    /// use ladder::world::Obstacle;
    /// let mut w = ladder::scenario::file::named("fig8").unwrap().instance.world;
    /// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    /// assert!(g.describes(&w));
    /// assert!(g.describes(&w.clone()));
    /// w.obstacles[0] = Obstacle::rectangle(Point::new(0.0, 0.0), Point::new(10.0, 10.0)).unwrap();
    /// assert!(!g.describes(&w));
    /// ```
    pub fn describes(&self, world: &World) -> bool {
        self.bounds == world.bounds
            && (self.obstacles.stamp() == world.obstacles.stamp()
                || self.obstacles == world.obstacles)
    }

    /// The exact geometry.
    ///
    /// ```
    /// use ladder::model::Point;
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
    /// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
    /// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    /// assert!((g.geometry().point(Point::new(200.0, 200.0), 1e9) - 50.0).abs() < 1e-9);
    /// ```
    pub fn geometry(&self) -> &Geometry {
        &self.geometry
    }

    /// The sample spacing.
    ///
    /// ```
    /// use ladder::model::Point;
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
    /// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
    /// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    /// assert_eq!(g.resolution(), 1.0);
    /// ```
    pub fn resolution(&self) -> f64 {
        self.h
    }

    /// The samples connected to the one nearest `from` (4-neighbours) whose
    /// grid value exceeds `above` (so, up to the grid's error, whose
    /// clearance does), as indices for [`ClearanceGrid::sample`]; empty if
    /// `from` is outside the grid or not above. Their number times `h^2`
    /// is the area of the free region around `from`.
    ///
    /// ```
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
    /// use ladder::model::Point;
    /// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
    /// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    /// let area = g.reachable(Point::new(100.0, 100.0), 0.0).len() as f64;
    /// // The room less the square, up to the grid's error at the edges.
    /// assert!((area - (600.0 * 400.0 - 100.0 * 100.0)).abs() < 0.02 * area);
    /// ```
    pub fn reachable(&self, from: Point, above: f64) -> Vec<u32> {
        let fx = ((from.x - self.origin.x) / self.h).round();
        let fy = ((from.y - self.origin.y) / self.h).round();
        if fx < 0.0 || fy < 0.0 || fx >= self.nx as f64 || fy >= self.ny as f64 {
            return Vec::new();
        }
        let ok = |i: usize| f64::from(self.dist[i]) > above;
        let start = fy as usize * self.nx + fx as usize;
        if !ok(start) {
            return Vec::new();
        }
        let mut seen = vec![false; self.dist.len()];
        let mut out = vec![start as u32];
        seen[start] = true;
        let mut k = 0;
        while k < out.len() {
            let i = out[k] as usize;
            k += 1;
            let (x, y) = (i % self.nx, i / self.nx);
            let mut visit = |j: usize| {
                if !seen[j] && ok(j) {
                    seen[j] = true;
                    out.push(j as u32);
                }
            };
            if x > 0 {
                visit(i - 1);
            }
            if x + 1 < self.nx {
                visit(i + 1);
            }
            if y > 0 {
                visit(i - self.nx);
            }
            if y + 1 < self.ny {
                visit(i + self.nx);
            }
        }
        out
    }

    /// The position of sample `i` (an index from [`ClearanceGrid::reachable`]).
    ///
    /// ```
    /// use ladder::model::Point;
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
    /// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
    /// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    /// let i = g.reachable(Point::new(100.0, 100.0), 0.0)[0];
    /// assert!((g.sample(i) - Point::new(100.0, 100.0)).norm() < 1.0);
    /// ```
    pub fn sample(&self, i: u32) -> Point {
        let i = i as usize;
        Point::new(
            self.origin.x + (i % self.nx) as f64 * self.h,
            self.origin.y + (i / self.nx) as f64 * self.h,
        )
    }

    /// The rectangle the grid covers (its first and last samples).
    ///
    /// ```
    /// use ladder::model::Point;
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
    /// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
    /// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    /// let (lo, hi) = g.extent();
    /// // The bounds (600 x 400) plus two samples on each side.
    /// assert!(lo.x <= -2.0 && hi.x >= 602.0 && hi.y >= 402.0);
    /// ```
    pub fn extent(&self) -> (Point, Point) {
        let span = Vector::new((self.nx - 1) as f64, (self.ny - 1) as f64) * self.h;
        (self.origin, self.origin + span)
    }

    /// A lower bound on the clearance of `p` where it is positive, at most
    /// 0 inside an obstacle (`-INFINITY` outside the grid).
    ///
    /// Proof: let `o` be the point of the obstacles or of the outside of the
    /// bounds nearest to `p` (it lies in the grid, which covers the
    /// obstacles and the bounds with a margin), and `b` the sample nearest to
    /// `o`; `|o - b| <= h / sqrt(2)`, so `b` is a seed. The grid's value at
    /// `q` is at most `|q - b| <= |q - p| + |p - o| + h / sqrt(2)`, so the
    /// clearance `|p - o|` is at least `grid(q) - |q - p| - h / sqrt(2)`.
    /// Conversely the nearest seed to `q` lies within `h / sqrt(2)` of an
    /// obstacle, so the bound is at most `2 |q - p| + sqrt(2) h <= 2 sqrt(2) h`
    /// below the clearance.
    #[inline]
    pub fn lower(&self, p: Point) -> f64 {
        let fx = (p.x - self.origin.x) / self.h;
        let fy = (p.y - self.origin.y) / self.h;
        if !(fx >= 0.0 && fy >= 0.0) {
            return f64::NEG_INFINITY;
        }
        let (i, j) = ((fx + 0.5) as usize, (fy + 0.5) as usize);
        if i >= self.nx || j >= self.ny {
            return f64::NEG_INFINITY;
        }
        let dx = fx - i as f64;
        let dy = fy - j as f64;
        f64::from(self.dist[j * self.nx + i]) - (dx * dx + dy * dy).sqrt() * self.h - self.slack
    }

    /// The clearance of `p`: from the grid when it proves at least `cap`,
    /// else exact (see [`Geometry::point`]).
    ///
    /// ```
    /// use ladder::model::Point;
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
    /// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
    /// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    /// // 50 from the square: the grid proves 10, the exact test gives 50.
    /// assert_eq!(g.exact(Point::new(200.0, 200.0), 10.0), 10.0);
    /// assert!((g.exact(Point::new(200.0, 200.0), 1e9) - 50.0).abs() < 1e-9);
    /// ```
    #[inline]
    pub fn exact(&self, p: Point, cap: f64) -> f64 {
        let (lower, upper) = self.enclose(p);
        if lower >= cap {
            cap
        } else {
            self.geometry.point_below(p, cap, upper)
        }
    }

    /// [`ClearanceGrid::lower`] and an upper bound on the clearance of `p`
    /// from the same sample (`INFINITY` outside the grid). The upper bound:
    /// the nearest sample `q` is within `grid(q)` of a seed `b`, which is
    /// within `h / sqrt(2)` of an obstacle or of the outside of the bounds,
    /// so the clearance of `p` (1-Lipschitz) is at most
    /// `|p - q| + grid(q) + h / sqrt(2)` (plus the `f32` storage's
    /// rounding, which the slack allows for, and a margin for the sums).
    #[inline]
    fn enclose(&self, p: Point) -> (f64, f64) {
        let fx = (p.x - self.origin.x) / self.h;
        let fy = (p.y - self.origin.y) / self.h;
        if !(fx >= 0.0 && fy >= 0.0) {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let (i, j) = ((fx + 0.5) as usize, (fy + 0.5) as usize);
        if i >= self.nx || j >= self.ny {
            return (f64::NEG_INFINITY, f64::INFINITY);
        }
        let dx = fx - i as f64;
        let dy = fy - j as f64;
        let g = f64::from(self.dist[j * self.nx + i]);
        let near = (dx * dx + dy * dy).sqrt() * self.h;
        let margin = 1e-9 * (1.0 + g + p.x.abs() + p.y.abs());
        (g - near - self.slack, g + near + self.slack + margin)
    }

    /// The clearance of the segment `a`-`b` (its distance to anything),
    /// capped at `cap`: sphere tracing along it with the grid's bound while
    /// that proves `cap`, the exact [`Geometry::segment`] otherwise.
    ///
    /// ```
    /// use ladder::model::Point;
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams};
    /// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
    /// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    /// // A vertical segment 50 left of the square, 150 above the floor: 50.
    /// let (a, b) = (Point::new(200.0, 160.0), Point::new(200.0, 240.0));
    /// assert!((g.segment(a, b, 1e9) - 50.0).abs() < 1e-9);
    /// assert_eq!(g.segment(a, b, 20.0), 20.0); // proven by the grid alone
    /// ```
    pub fn segment(&self, a: Point, b: Point, cap: f64) -> f64 {
        let d = b - a;
        let len = d.norm();
        if len <= 0.0 {
            return self.exact(a, cap);
        }
        let u = d / len;
        let mut t = 0.0;
        // The point at t covers [t, t + c - cap] with clearance >= cap. A
        // trace that would need many short steps (a segment running along a
        // wall a little farther than `cap`) goes to the exact test instead.
        let step_min = (2.0 * self.h).max(len / 8.0);
        loop {
            let c = self.lower(a + u * t);
            if c - cap < step_min && t + c - cap < len {
                return self.geometry.segment(a, b, cap);
            }
            t += c - cap;
            if t >= len {
                return cap;
            }
        }
    }
}

/// The clearance of the centres of a grid of `w x h` square cells of side
/// `cell` whose lower-left corner is `lo`, capped at `cap` (cell `(x, y)`
/// has its centre at `lo + cell (x + 1/2, y + 1/2)`, index `y w + x`): the
/// least of `cap`, the signed distance to the outside of the world's
/// bounds and the signed distance to each obstacle (negative inside), in
/// plain floating point on the obstacles' vertices.
///
/// Each obstacle visits only the cells within `cap` of its box, so the
/// cost is the grid's area plus the obstacles' (padded) areas, not cells
/// times obstacles. The values are those of a per-point query up to
/// floating-point rounding (far below [`CELL_SCREEN_MARGIN`]); callers that
/// need the simulator's exact answer near a threshold ask it there.
///
/// ```
/// use ladder::model::Point;
/// use ladder::search::clearance::cell_clearances;
/// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
/// // 60 x 40 cells of 10 over the room; the square is [250, 350] x [150, 250].
/// let c = cell_clearances(&w, Point::new(0.0, 0.0), 10.0, 60, 40, 1e3);
/// assert_eq!(c[15 * 60 + 20], 45.0); // centre (205, 155): 45 left of the square
/// assert_eq!(c[20 * 60 + 30], -45.0); // centre (305, 205): 45 deep inside it
/// assert_eq!(c[0], 5.0); // centre (5, 5): 5 from the walls
/// ```
pub fn cell_clearances(
    world: &World,
    lo: Point,
    cell: f64,
    w: usize,
    h: usize,
    cap: f64,
) -> Vec<f64> {
    let centre = |x: usize, y: usize| {
        Point::new(
            lo.x + (x as f64 + 0.5) * cell,
            lo.y + (y as f64 + 0.5) * cell,
        )
    };
    let mut out = vec![cap; w * h];
    if let Some(b) = world.bounds {
        for y in 0..h {
            for x in 0..w {
                let p = centre(x, y);
                let c = &mut out[y * w + x];
                *c = c.min(bounds_distance(&b, p));
            }
        }
    }
    if w == 0 || h == 0 {
        return out;
    }
    // The cells whose centre lies in [a, b] (clamped to the grid).
    let span = |a: f64, b: f64, n: usize| {
        let i0 = ((a - 0.5 * cell) / cell).ceil().max(0.0);
        let i1 = ((b - 0.5 * cell) / cell).floor().min(n as f64 - 1.0);
        (i0 <= i1).then_some((i0 as usize, i1 as usize))
    };
    for o in world.obstacles.iter() {
        let poly = Poly::new(o.vertices());
        // One cell of slack on each side against rounding in the spans.
        let pad = cap + cell;
        let (Some((x0, x1)), Some((y0, y1))) = (
            span(poly.lo.x - pad - lo.x, poly.hi.x + pad - lo.x, w),
            span(poly.lo.y - pad - lo.y, poly.hi.y + pad - lo.y, h),
        ) else {
            continue;
        };
        for y in y0..=y1 {
            for x in x0..=x1 {
                let c = &mut out[y * w + x];
                *c = c.min(poly.signed_distance(centre(x, y)));
            }
        }
    }
    out
}

/// How far from a threshold a value of [`cell_clearances`] must be to
/// decide a comparison without the exact query (world units; the values'
/// rounding error is about `1e-13` at the workspace's scale).
///
/// ```
/// assert_eq!(ladder::search::clearance::CELL_SCREEN_MARGIN, 1e-6);
/// ```
pub const CELL_SCREEN_MARGIN: f64 = 1e-6;

/// The slack of a rigid ladder configuration: how far every part of it is
/// from touching an obstacle or leaving the bounds, capped at `cap`. The
/// robot disks of radius `r` are centred at the segment's ends `a` and `b`;
/// the slack is the least of `clearance(a) - r`, `clearance(b) - r` and the
/// segment's clearance. It is positive exactly when the configuration is
/// free, and a motion that moves no point of the ladder or the disks farther
/// than the slack stays free.
///
/// ```
/// use ladder::search::clearance::{ClearanceGrid, ClearanceParams, ladder_slack};
/// use ladder::model::Point;
/// let w = ladder::scenario::file::named("fig8").unwrap().instance.world;
/// let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
/// // The fig8 start: A 150 above the floor, 100 from the left wall, 150 from the square.
/// let s = ladder_slack(&g, Point::new(100.0, 150.0), Point::new(100.0, 250.0), 10.0, 1e3);
/// assert!((s - 90.0).abs() < 1e-9); // A and B are 100 from the left wall
/// let hit = ladder_slack(&g, Point::new(240.0, 150.0), Point::new(340.0, 150.0), 10.0, 1e3);
/// assert!(hit <= 0.0);
/// ```
pub fn ladder_slack(grid: &ClearanceGrid, a: Point, b: Point, r: f64, cap: f64) -> f64 {
    let sa = grid.exact(a, cap + r) - r;
    if sa <= 0.0 {
        return sa;
    }
    let sb = grid.exact(b, cap + r) - r;
    if sb <= 0.0 {
        return sb;
    }
    let s = sa.min(sb);
    // The parts of the segment within r of an end lie in that end's disk,
    // whose slack bounds them; trace the rest only.
    let d = b - a;
    let len = d.norm();
    if len <= 2.0 * r {
        return s;
    }
    let u = d / len;
    s.min(grid.segment(a + u * r, b - u * r, s))
}

/// What the clearance grid proves about a state's surroundings, computed once
/// per expansion and used for every successor ([`StepCertificate::certifies`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepCertificate {
    /// Lower bounds on the clearance of the robot centres.
    centre: [f64; 2],
    /// Lower bound on the clearance of the ladder segment (capped).
    ladder: f64,
    radius: [f64; 2],
}

impl StepCertificate {
    /// The certificate of state `s` of `pair`; `cap` bounds the largest
    /// step it will be asked about (every point's displacement), so the
    /// ladder's trace stops once it proves that much.
    ///
    /// ```
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams, StepCertificate};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let g = ClearanceGrid::new(&inst.world, &[], &ClearanceParams::default());
    /// let c = StepCertificate::new(&g, &inst.pair, &inst.start, 4.0);
    /// // Nothing moves: certified (the start is 90 from everything).
    /// assert!(c.certifies(&inst.start, &inst.start, 100.0));
    /// ```
    pub fn new(
        grid: &ClearanceGrid,
        pair: &crate::model::Pair,
        s: &crate::model::PairState,
        cap: f64,
    ) -> Self {
        let [e0, e1] = s.ladder_ends(pair.ladder_length);
        let radius = [pair.robots[0].radius, pair.robots[1].radius];
        StepCertificate {
            centre: [0, 1].map(|i| grid.exact(s.pos[i], radius[i] + cap)),
            ladder: grid.segment(e0, e1, cap),
            radius,
        }
    }

    /// Whether the step from `from` (the certificate's state) to `to`
    /// certainly passes [`World::check_step`]: every point a robot disk
    /// sweeps lies within `r + |dA|` of its start, and every point of the
    /// ladder's swept hulls (and every ladder end checked against the
    /// bounds) within `|dm| + (l / 2) |dtheta|` of the start segment (the
    /// distance to a segment is convex, and the direction of the vector
    /// between linearly moving robots turns monotonically). The turn
    /// `|dtheta|` is bounded by its tangent `|u0 x u1| / (u0 . u1)` below a
    /// right angle (no arc tangent; `tan x >= x`), by the angle itself
    /// beyond. `false` means "not proven": the caller runs the exact test.
    ///
    /// ```
    /// use ladder::search::clearance::{ClearanceGrid, ClearanceParams, StepCertificate};
    /// use ladder::model::{Pair, PairState, Point};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let g = ClearanceGrid::new(&inst.world, &[], &ClearanceParams::default());
    /// let s = inst.start;
    /// let c = StepCertificate::new(&g, &inst.pair, &s, 4.0);
    /// let next = PairState::new(s.pos[0] + ladder::model::Vector::new(1.0, 0.0), s.pos[1] + ladder::model::Vector::new(1.0, 0.0));
    /// assert!(c.certifies(&s, &next, 100.0));
    /// assert!(inst.world.check_step(&inst.pair, &s, &next).is_none());
    /// ```
    pub fn certifies(
        &self,
        from: &crate::model::PairState,
        to: &crate::model::PairState,
        ladder: f64,
    ) -> bool {
        const MARGIN: f64 = 1e-6;
        for i in 0..2 {
            if self.centre[i] <= self.radius[i] + (to.pos[i] - from.pos[i]).norm() + MARGIN {
                return false;
            }
        }
        let dm = (nalgebra::center(&to.pos[0], &to.pos[1])
            - nalgebra::center(&from.pos[0], &from.pos[1]))
        .norm();
        let (u0, u1) = (from.pos[1] - from.pos[0], to.pos[1] - to.pos[0]);
        let dot = u0.dot(&u1);
        let turn = if dot > 0.0 {
            u0.perp(&u1).abs() / dot
        } else {
            let turn = u0.y.atan2(u0.x) - u1.y.atan2(u1.x);
            let turn = turn.rem_euclid(std::f64::consts::TAU);
            turn.min(std::f64::consts::TAU - turn)
        };
        self.ladder > dm + ladder / 2.0 * turn + MARGIN
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Pair, PairState};
    use crate::world::Obstacle;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A random bounded world of `n` obstacles in a square room of side
    /// `side`.
    fn random_world(rng: &mut ChaCha8Rng, n: usize, side: f64) -> World {
        let mut w = World::bounded(
            Bounds::new(
                Point::new(-50.0, -50.0),
                Point::new(side + 50.0, side + 50.0),
            )
            .unwrap(),
        );
        while w.obstacles.len() < n {
            let c = Point::new(rng.random_range(0.0..side), rng.random_range(0.0..side));
            let o = if rng.random_range(0..3) == 0 {
                let pts: Vec<Point> = (0..5)
                    .map(|_| {
                        c + Vector::new(
                            rng.random_range(-20.0..20.0),
                            rng.random_range(-20.0..20.0),
                        )
                    })
                    .collect();
                Obstacle::convex_hull(&pts)
            } else {
                let d = Vector::new(rng.random_range(1.0..40.0), rng.random_range(1.0..40.0));
                Obstacle::rectangle(c, c + d)
            };
            w.obstacles.extend(o);
        }
        w
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(32))]
        /// The hierarchy changes no answer: the clearance of points and
        /// segments (caps below and above the buckets' reach, points inside
        /// and outside the obstacles' box) and the exact step test equal,
        /// bit for bit, those of the same geometry without it (where the
        /// buckets cannot answer, a scan of every polygon).
        #[test]
        fn answers_equal_the_scan(
            seed in proptest::prelude::any::<u64>(),
            n in 17usize..300,
            side in proptest::prop_oneof![proptest::prelude::Just(600.0), proptest::prelude::Just(4000.0)],
        ) {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let w = random_world(&mut rng, n, side);
            let g = Geometry::new(&w);
            // The geometry without the hierarchy and the point buckets:
            // point queries scan every polygon, segment queries use the
            // segment buckets where they answer and scan every polygon
            // elsewhere, as before either existed.
            let none = || {
                let cell = std::sync::OnceLock::new();
                let mut b = Buckets::for_points(&g.polys, 0.0);
                b.reach = f64::NEG_INFINITY;
                cell.set(b).unwrap();
                cell
            };
            let scan = Geometry { index: None, point_buckets: std::array::from_fn(|_| none()), ..g.clone() };
            let pair = Pair::new(1.0, 1.0, 100.0).unwrap();
            for q in 0..100 {
                let p = Point::new(rng.random_range(-100.0..side + 100.0), rng.random_range(-100.0..side + 100.0));
                let d = Vector::new(rng.random_range(-60.0..60.0), rng.random_range(-60.0..60.0));
                let cap = [5.0, 30.0, 49.0, 80.0, 150.0, 400.0, 900.0][q % 7];
                proptest::prop_assert_eq!(g.point(p, cap), scan.point(p, cap));
                proptest::prop_assert_eq!(g.segment(p, p + d, cap), scan.segment(p, p + d, cap));
                let from = PairState::new(p, p + Vector::new(100.0, 0.0));
                let step = Vector::new(rng.random_range(-2.0..2.0), rng.random_range(-2.0..2.0));
                let to = PairState::new(from.pos[0] + step, from.pos[1] - step);
                proptest::prop_assert_eq!(
                    g.step_free(&pair, &from, &to, 4),
                    scan.step_free(&pair, &from, &to, 4)
                );
            }
        }

        /// The grid's exact point query (which first searches within the
        /// grid's upper bound on the clearance) equals, bit for bit, a scan
        /// of every polygon from the cap: points anywhere, most of them near
        /// an obstacle (where the grid cannot answer), on worlds with and
        /// without the buckets, the grid fine and coarse.
        #[test]
        fn exact_points_equal_the_scan(
            seed in proptest::prelude::any::<u64>(),
            n in 1usize..200,
            resolution in proptest::prop_oneof![proptest::prelude::Just(1.0), proptest::prelude::Just(4.0)],
        ) {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let w = random_world(&mut rng, n, 1000.0);
            let grid = ClearanceGrid::new(&w, &[], &ClearanceParams { resolution });
            let g = grid.geometry();
            let none = || {
                let cell = std::sync::OnceLock::new();
                let mut b = Buckets::for_points(&g.polys, 0.0);
                b.reach = f64::NEG_INFINITY;
                cell.set(b).unwrap();
                cell
            };
            let scan = Geometry { index: None, point_buckets: std::array::from_fn(|_| none()), ..g.clone() };
            let mut asked = 0;
            for q in 0..300 {
                let p = if q % 4 == 0 {
                    Point::new(rng.random_range(-80.0..1080.0), rng.random_range(-80.0..1080.0))
                } else {
                    // Near a vertex of a random obstacle.
                    let o = &w.obstacles[rng.random_range(0..w.obstacles.len())];
                    let v = o.vertices()[rng.random_range(0..o.vertices().len())];
                    v + Vector::new(rng.random_range(-30.0..30.0), rng.random_range(-30.0..30.0))
                };
                let cap = [3.0, 12.0, 30.0, 60.0, 150.0, 600.0][q % 6];
                if grid.lower(p) < cap {
                    asked += 1;
                    proptest::prop_assert_eq!(grid.exact(p, cap).to_bits(), scan.point(p, cap).to_bits());
                }
            }
            proptest::prop_assert!(asked > 100);
        }
    }

    /// The grid as first built: every sample of each obstacle's padded box
    /// and of the whole grid tested by its signed distance.
    fn reference_dist(g: &ClearanceGrid, world: &World) -> Vec<f32> {
        let (lo, h, nx, ny) = (g.origin, g.h, g.nx, g.ny);
        let touch = h * std::f64::consts::FRAC_1_SQRT_2 * (1.0 + 1e-9);
        let sample = |i: usize, j: usize| Point::new(lo.x + i as f64 * h, lo.y + j as f64 * h);
        let mut seeds = vec![false; nx * ny];
        for poly in &g.geometry.polys {
            for j in 0..ny {
                for i in 0..nx {
                    if poly.signed_distance(sample(i, j)) <= touch {
                        seeds[j * nx + i] = true;
                    }
                }
            }
        }
        if let Some(b) = &world.bounds {
            for j in 0..ny {
                for i in 0..nx {
                    if bounds_distance(b, sample(i, j)) <= touch {
                        seeds[j * nx + i] = true;
                    }
                }
            }
        }
        heuristics::distance_transform(nx, ny, &seeds)
            .into_iter()
            .map(|d| (d * h) as f32)
            .collect()
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(24))]
        /// The grid's values are, bit for bit, those of testing every
        /// sample against every obstacle and the bounds, for rectangles
        /// (marked inside without the distance) and slanted obstacles,
        /// bounded and unbounded worlds, at several resolutions.
        #[test]
        fn the_grid_equals_the_per_sample_construction(
            seed in proptest::prelude::any::<u64>(),
            n in 0usize..40,
            h in proptest::prop_oneof![proptest::prelude::Just(1.0), proptest::prelude::Just(2.5), proptest::prelude::Just(0.7)],
            bounded in proptest::prelude::any::<bool>(),
        ) {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut w = random_world(&mut rng, n, 150.0);
            if !bounded {
                w.bounds = None;
            }
            let g = ClearanceGrid::new(&w, &[Point::new(0.0, 0.0)], &ClearanceParams { resolution: h });
            proptest::prop_assert!(g.dist == reference_dist(&g, &w));
        }
    }
}
