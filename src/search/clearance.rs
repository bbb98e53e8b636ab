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
use serde::{Deserialize, Serialize};

/// One convex obstacle as vertices, outward edge normals and a bounding box.
#[derive(Debug, Clone)]
struct Poly {
    verts: Vec<Point>,
    normals: Vec<Vector>,
    lo: Point,
    hi: Point,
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
        let normals = (0..n)
            .map(|i| {
                let e = verts[(i + 1) % n] - verts[i];
                Vector::new(e.y, -e.x) / e.norm().max(1e-300)
            })
            .collect();
        let lo = verts.iter().fold(verts[0], |m, p| m.inf(p));
        let hi = verts.iter().fold(verts[0], |m, p| m.sup(p));
        Poly {
            verts,
            normals,
            lo,
            hi,
        }
    }

    /// Gap between the boxes `[lo, hi]` and this polygon's box (0 if they overlap).
    fn box_gap(&self, lo: Point, hi: Point) -> f64 {
        let dx = (self.lo.x - hi.x).max(lo.x - self.hi.x).max(0.0);
        let dy = (self.lo.y - hi.y).max(lo.y - self.hi.y).max(0.0);
        (dx * dx + dy * dy).sqrt()
    }

    /// Signed distance of `p`: positive outside, negative inside.
    fn signed_distance(&self, p: Point) -> f64 {
        let n = self.verts.len();
        let mut inside = f64::NEG_INFINITY;
        for i in 0..n {
            inside = inside.max(self.normals[i].dot(&(p - self.verts[i])));
        }
        if inside <= 0.0 {
            return inside;
        }
        let mut best = f64::INFINITY;
        for i in 0..n {
            best = best.min(point_segment2(p, self.verts[i], self.verts[(i + 1) % n]));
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

/// Squared distance from `p` to the segment `a`-`b`.
#[inline]
fn point_segment2(p: Point, a: Point, b: Point) -> f64 {
    let d = b - a;
    let len2 = d.norm_squared();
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
}

/// A uniform grid of buckets, each listing the obstacles whose box comes
/// within `reach` of it: point queries with a cap up to `reach` look at one
/// bucket only.
#[derive(Debug, Clone)]
struct Buckets {
    origin: Point,
    size: f64,
    nx: usize,
    ny: usize,
    reach: f64,
    lists: Vec<Vec<u32>>,
}

/// Worlds with more obstacles than this get a bucket index.
const BUCKET_MIN_OBSTACLES: usize = 16;

impl Geometry {
    /// The geometry of `world`.
    pub fn new(world: &World) -> Geometry {
        let polys: Vec<Poly> = world
            .obstacles
            .iter()
            .map(|o| Poly::new(o.vertices()))
            .collect();
        let buckets = (polys.len() > BUCKET_MIN_OBSTACLES).then(|| {
            let mut lo = polys[0].lo;
            let mut hi = polys[0].hi;
            for p in &polys {
                lo = lo.inf(&p.lo);
                hi = hi.sup(&p.hi);
            }
            // About 64 x 64 buckets over the obstacles, each reaching 50 units.
            let size = ((hi - lo).max() / 64.0).max(8.0);
            let reach = 50.0;
            let nx = ((hi.x - lo.x) / size).ceil() as usize + 1;
            let ny = ((hi.y - lo.y) / size).ceil() as usize + 1;
            let mut lists = vec![Vec::new(); nx * ny];
            for (k, p) in polys.iter().enumerate() {
                let i0 = (((p.lo.x - reach - lo.x) / size).floor().max(0.0)) as usize;
                let j0 = (((p.lo.y - reach - lo.y) / size).floor().max(0.0)) as usize;
                let i1 = ((((p.hi.x + reach - lo.x) / size).floor()) as usize).min(nx - 1);
                let j1 = ((((p.hi.y + reach - lo.y) / size).floor()) as usize).min(ny - 1);
                for j in j0..=j1 {
                    for i in i0..=i1 {
                        lists[j * nx + i].push(k as u32);
                    }
                }
            }
            Buckets {
                origin: lo,
                size,
                nx,
                ny,
                reach,
                lists,
            }
        });
        Geometry {
            polys,
            bounds: world.bounds,
            buckets,
        }
    }

    /// The obstacles that may come within `cap` of `p`, if the index can say.
    #[inline]
    fn near(&self, p: Point, cap: f64) -> Option<&[u32]> {
        let b = self.buckets.as_ref()?;
        if cap > b.reach {
            return None;
        }
        let fx = (p.x - b.origin.x) / b.size;
        let fy = (p.y - b.origin.y) / b.size;
        if fx < 0.0 || fy < 0.0 || fx >= b.nx as f64 || fy >= b.ny as f64 {
            // Outside the obstacles' box (plus a bucket): none is within
            // `reach` unless the box is nearer than that; fall back.
            return None;
        }
        Some(&b.lists[fy as usize * b.nx + fx as usize])
    }

    /// The clearance of `p`, exact where it is below `cap` (else at least `cap`).
    pub fn point(&self, p: Point, cap: f64) -> f64 {
        let mut c = cap;
        if let Some(b) = &self.bounds {
            c = c.min(bounds_distance(b, p));
        }
        if let Some(list) = self.near(p, cap) {
            for &k in list {
                let poly = &self.polys[k as usize];
                if poly.box_gap(p, p) < c {
                    c = c.min(poly.signed_distance(p));
                }
            }
            return c;
        }
        for poly in &self.polys {
            if poly.box_gap(p, p) < c {
                c = c.min(poly.signed_distance(p));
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
        for poly in &self.polys {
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
        let all: Vec<u32>;
        let list = match self.near_box(lo, hi, eps) {
            Some(l) => l,
            None => {
                all = (0..self.polys.len() as u32).collect();
                &all
            }
        };
        for &pk in list {
            let poly = &self.polys[pk as usize];
            if poly.box_gap(lo, hi) > eps {
                continue;
            }
            // The largest separation over the candidate axes.
            let mut sep = f64::NEG_INFINITY;
            let mut check = |axis: &Vector| {
                let (mut a0, mut a1) = (f64::INFINITY, f64::NEG_INFINITY);
                for p in quad {
                    let v = axis.dot(&p.coords);
                    a0 = a0.min(v);
                    a1 = a1.max(v);
                }
                let (mut b0, mut b1) = (f64::INFINITY, f64::NEG_INFINITY);
                for p in &poly.verts {
                    let v = axis.dot(&p.coords);
                    b0 = b0.min(v);
                    b1 = b1.max(v);
                }
                sep = sep.max((b0 - a1).max(a0 - b1));
            };
            for a in &axes[..k] {
                check(a);
            }
            for nrm in &poly.normals {
                check(nrm);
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
        // the obstacles' area, not samples x obstacles.
        for poly in &geometry.polys {
            let i0 = (((poly.lo.x - touch - lo.x) / h).floor().max(0.0)) as usize;
            let j0 = (((poly.lo.y - touch - lo.y) / h).floor().max(0.0)) as usize;
            let i1 = ((((poly.hi.x + touch - lo.x) / h).ceil()) as usize).min(nx - 1);
            let j1 = ((((poly.hi.y + touch - lo.y) / h).ceil()) as usize).min(ny - 1);
            for j in j0..=j1 {
                for i in i0..=i1 {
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
        let dist = heuristics::distance_transform(nx, ny, &seeds)
            .into_iter()
            .map(|d| (d * h) as f32)
            .collect();
        ClearanceGrid {
            origin: lo,
            h,
            nx,
            ny,
            dist,
            slack: touch + 1e-5 * (1.0 + (hi - lo).norm()),
            geometry,
        }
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
        if self.lower(p) >= cap {
            cap
        } else {
            self.geometry.point(p, cap)
        }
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
    /// between linearly moving robots turns monotonically). `false` means
    /// "not proven": the caller runs the exact test.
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
        let turn = u0.y.atan2(u0.x) - u1.y.atan2(u1.x);
        let turn = turn.rem_euclid(std::f64::consts::TAU);
        let turn = turn.min(std::f64::consts::TAU - turn);
        self.ladder > dm + ladder / 2.0 * turn + MARGIN
    }
}
