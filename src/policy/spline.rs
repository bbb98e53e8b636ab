//! Kochanek-Bartels splines (paper Sec. 4, ref. \[6\]: Hearn and Baker,
//! *Computer Graphics*, 1996) and the arc-length polylines ALG3 follows.
//!
//! A Kochanek-Bartels spline is a cubic Hermite curve through control points
//! `P_0 .. P_n` whose tangents are set by three parameters: tension `t`,
//! continuity `c` and bias `b`. On the segment from `P_k` to `P_k+1` the
//! curve leaves `P_k` with the tangent
//!
//! ```text
//! D_k = (1-t)(1+b)(1+c)/2 (P_k - P_k-1) + (1-t)(1-b)(1-c)/2 (P_k+1 - P_k)
//! ```
//!
//! and arrives at `P_k+1` with
//!
//! ```text
//! S_k+1 = (1-t)(1+b)(1-c)/2 (P_k+1 - P_k) + (1-t)(1-b)(1+c)/2 (P_k+2 - P_k+1).
//! ```
//!
//! With `t = c = b = 0` both are `(P_k+1 - P_k-1) / 2` (a Catmull-Rom
//! spline), so the curve is C1. At the ends the missing neighbour is the end
//! point itself (`P_-1 = P_0`, `P_n+1 = P_n`).
//!
//! ```
//! use ladder::policy::spline::{KochanekBartels, KbParams};
//! use ladder::model::Point;
//! let pts = vec![Point::new(0.0, 0.0), Point::new(10.0, 0.0), Point::new(10.0, 10.0)];
//! let s = KochanekBartels::new(pts.clone(), KbParams::default()).unwrap();
//! assert_eq!(s.point(1, 0.0), pts[1]);
//! assert_eq!(s.point(1, 1.0), pts[2]);
//! ```

use crate::model::{Point, Vector};
use serde::{Deserialize, Serialize};

/// The three shape parameters of a Kochanek-Bartels spline.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct KbParams {
    /// Tension: 1 makes the tangents zero (sharp), -1 doubles them (loose) (default: `0`; issue 3's prototype).
    pub tension: f64,
    /// Continuity: 0 gives a C1 curve, other values a corner at each control point (default: `0`; issue 3's prototype).
    pub continuity: f64,
    /// Bias: positive leans the tangent towards the incoming chord, negative towards the outgoing one (default: `0`; issue 3's prototype).
    pub bias: f64,
}

impl Default for KbParams {
    fn default() -> Self {
        KbParams {
            tension: 0.0,
            continuity: 0.0,
            bias: 0.0,
        }
    }
}

/// A Kochanek-Bartels spline through its control points.
#[derive(Debug, Clone, PartialEq)]
pub struct KochanekBartels {
    points: Vec<Point>,
    /// Tangent leaving each control point (D_k).
    leave: Vec<Vector>,
    /// Tangent arriving at each control point (S_k).
    arrive: Vec<Vector>,
}

impl KochanekBartels {
    /// The spline through `points` (at least two, all finite); `None` otherwise.
    ///
    /// ```
    /// use ladder::policy::spline::{KochanekBartels, KbParams};
    /// use ladder::model::Point;
    /// assert!(KochanekBartels::new(vec![Point::new(0.0, 0.0)], KbParams::default()).is_none());
    /// ```
    pub fn new(points: Vec<Point>, params: KbParams) -> Option<KochanekBartels> {
        if points.len() < 2 || !points.iter().all(|p| p.x.is_finite() && p.y.is_finite()) {
            return None;
        }
        let KbParams {
            tension: t,
            continuity: c,
            bias: b,
        } = params;
        let n = points.len();
        let at = |i: isize| points[i.clamp(0, n as isize - 1) as usize];
        let mut leave = Vec::with_capacity(n);
        let mut arrive = Vec::with_capacity(n);
        for k in 0..n as isize {
            let back = at(k) - at(k - 1);
            let ahead = at(k + 1) - at(k);
            leave.push(
                back * ((1.0 - t) * (1.0 + b) * (1.0 + c) / 2.0)
                    + ahead * ((1.0 - t) * (1.0 - b) * (1.0 - c) / 2.0),
            );
            arrive.push(
                back * ((1.0 - t) * (1.0 + b) * (1.0 - c) / 2.0)
                    + ahead * ((1.0 - t) * (1.0 - b) * (1.0 + c) / 2.0),
            );
        }
        Some(KochanekBartels {
            points,
            leave,
            arrive,
        })
    }

    /// The control points.
    pub fn control_points(&self) -> &[Point] {
        &self.points
    }

    /// Number of segments (one less than the control points).
    pub fn segments(&self) -> usize {
        self.points.len() - 1
    }

    /// The point at parameter `s` in `[0, 1]` of segment `k` (from control point `k` to `k + 1`).
    ///
    /// # Panics
    ///
    /// If `k >= self.segments()`.
    pub fn point(&self, k: usize, s: f64) -> Point {
        let (s2, s3) = (s * s, s * s * s);
        let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
        let h10 = s3 - 2.0 * s2 + s;
        let h01 = -2.0 * s3 + 3.0 * s2;
        let h11 = s3 - s2;
        let (p0, p1) = (self.points[k].coords, self.points[k + 1].coords);
        Point::from(p0 * h00 + self.leave[k] * h10 + p1 * h01 + self.arrive[k + 1] * h11)
    }

    /// The derivative d/ds at parameter `s` of segment `k`.
    ///
    /// ```
    /// use ladder::policy::spline::{KochanekBartels, KbParams};
    /// use ladder::model::Point;
    /// let pts = vec![Point::new(0.0, 0.0), Point::new(10.0, 0.0), Point::new(20.0, 0.0)];
    /// let s = KochanekBartels::new(pts, KbParams::default()).unwrap();
    /// assert_eq!(s.derivative(0, 1.0), s.derivative(1, 0.0));
    /// ```
    ///
    /// # Panics
    ///
    /// If `k >= self.segments()`.
    pub fn derivative(&self, k: usize, s: f64) -> Vector {
        let s2 = s * s;
        let d00 = 6.0 * s2 - 6.0 * s;
        let d10 = 3.0 * s2 - 4.0 * s + 1.0;
        let d01 = -6.0 * s2 + 6.0 * s;
        let d11 = 3.0 * s2 - 2.0 * s;
        let (p0, p1) = (self.points[k].coords, self.points[k + 1].coords);
        p0 * d00 + self.leave[k] * d10 + p1 * d01 + self.arrive[k + 1] * d11
    }

    /// The curve as a polyline with `per_segment` (at least 1) pieces per
    /// segment; it contains every control point.
    ///
    /// ```
    /// use ladder::policy::spline::{KochanekBartels, KbParams};
    /// use ladder::model::Point;
    /// let pts = vec![Point::new(0.0, 0.0), Point::new(10.0, 0.0), Point::new(10.0, 10.0)];
    /// let s = KochanekBartels::new(pts, KbParams::default()).unwrap();
    /// assert_eq!(s.sample(4).len(), 9);
    /// ```
    pub fn sample(&self, per_segment: usize) -> Vec<Point> {
        let m = per_segment.max(1);
        let mut out = Vec::with_capacity(self.segments() * m + 1);
        for k in 0..self.segments() {
            for j in 0..m {
                out.push(self.point(k, j as f64 / m as f64));
            }
        }
        out.push(*self.points.last().expect("at least two points"));
        out
    }
}

/// A polyline with arc-length parametrisation: what ALG3 projects onto and
/// looks ahead along.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    points: Vec<Point>,
    /// Arc length from the start to each point.
    cumulative: Vec<f64>,
    /// Runs of consecutive segments with their bounding boxes, for [`Polyline::project`].
    chunks: Vec<Chunk>,
}

/// Segments `start..end` of a polyline and their bounding box.
#[derive(Debug, Clone, PartialEq)]
struct Chunk {
    start: usize,
    end: usize,
    min: Point,
    max: Point,
}

/// Segments per chunk of [`Polyline::project`]'s search.
const CHUNK: usize = 8;

/// The projection of a point onto a [`Polyline`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Projection {
    /// Arc length of the nearest point of the polyline.
    pub arc_length: f64,
    /// The nearest point.
    pub point: Point,
    /// Its distance from the projected point.
    pub distance: f64,
}

impl Polyline {
    /// A polyline through `points` (at least one).
    ///
    /// ```
    /// use ladder::policy::spline::Polyline;
    /// use ladder::model::Point;
    /// let l = Polyline::new(vec![Point::new(0.0, 0.0), Point::new(3.0, 4.0)]);
    /// assert_eq!((l.length(), l.points().len()), (5.0, 2));
    /// ```
    ///
    /// # Panics
    ///
    /// If `points` is empty.
    pub fn new(points: Vec<Point>) -> Polyline {
        assert!(!points.is_empty(), "a polyline needs a point");
        let mut cumulative = Vec::with_capacity(points.len());
        let mut s = 0.0;
        cumulative.push(0.0);
        for w in points.windows(2) {
            s += (w[1] - w[0]).norm();
            cumulative.push(s);
        }
        let segments = points.len() - 1;
        let chunks = (0..segments)
            .step_by(CHUNK)
            .map(|start| {
                let end = (start + CHUNK).min(segments);
                let pts = &points[start..=end];
                let min = pts.iter().fold(pts[0], |m, q| m.inf(q));
                let max = pts.iter().fold(pts[0], |m, q| m.sup(q));
                Chunk {
                    start,
                    end,
                    min,
                    max,
                }
            })
            .collect();
        Polyline {
            points,
            cumulative,
            chunks,
        }
    }

    /// The vertices.
    pub fn points(&self) -> &[Point] {
        &self.points
    }

    /// Total arc length.
    pub fn length(&self) -> f64 {
        *self.cumulative.last().expect("non-empty")
    }

    /// The nearest point of the polyline to `p` (the first one on ties).
    ///
    /// ```
    /// use ladder::policy::spline::Polyline;
    /// use ladder::model::Point;
    /// let l = Polyline::new(vec![Point::new(0.0, 0.0), Point::new(10.0, 0.0), Point::new(10.0, 10.0)]);
    /// let pr = l.project(Point::new(12.0, 4.0));
    /// assert_eq!((pr.arc_length, pr.distance), (14.0, 2.0));
    /// ```
    pub fn project(&self, p: Point) -> Projection {
        // Exact first nearest point, found chunk by chunk: a chunk whose
        // bounding box is farther than the best distance so far is skipped.
        // Candidates are ordered by (distance, segment index), so the result
        // is the one a plain scan in order would give.
        let mut best = (
            (p - self.points[0]).norm(),
            -1isize,
            Projection {
                arc_length: 0.0,
                point: self.points[0],
                distance: (p - self.points[0]).norm(),
            },
        );
        // Squared distances from p to the chunks' boxes (no square roots).
        // A chunk is skipped only when its box is clearly farther than the
        // best distance so far (the factor keeps every chunk a rounding
        // error could make equal), so the scanned set is never smaller than
        // with exact comparisons and the result is the same.
        let bound2 = |c: &Chunk| {
            let dx = (c.min.x - p.x).max(0.0).max(p.x - c.max.x);
            let dy = (c.min.y - p.y).max(0.0).max(p.y - c.max.y);
            dx * dx + dy * dy
        };
        let nearest = (0..self.chunks.len())
            .min_by(|&a, &b| bound2(&self.chunks[a]).total_cmp(&bound2(&self.chunks[b])));
        let Some(first) = nearest else {
            return best.2;
        };
        self.scan(p, &self.chunks[first], &mut best);
        for (i, c) in self.chunks.iter().enumerate() {
            if i != first && bound2(c) <= best.0 * best.0 * (1.0 + 1e-9) {
                self.scan(p, c, &mut best);
            }
        }
        best.2
    }

    fn scan(&self, p: Point, c: &Chunk, best: &mut (f64, isize, Projection)) {
        for k in c.start..c.end {
            let (a, b) = (self.points[k], self.points[k + 1]);
            let d = b - a;
            let len2 = d.norm_squared();
            let u = if len2 > 0.0 {
                ((p - a).dot(&d) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let q = a + d * u;
            let dist = (p - q).norm();
            let k = k as isize;
            if dist < best.0 || (dist == best.0 && k < best.1) {
                *best = (
                    dist,
                    k,
                    Projection {
                        arc_length: self.cumulative[k as usize] + u * len2.sqrt(),
                        point: q,
                        distance: dist,
                    },
                );
            }
        }
    }

    /// The point at arc length `s`, clamped to the ends.
    ///
    /// ```
    /// use ladder::policy::spline::Polyline;
    /// use ladder::model::Point;
    /// let l = Polyline::new(vec![Point::new(0.0, 0.0), Point::new(10.0, 0.0), Point::new(10.0, 10.0)]);
    /// assert_eq!(l.point_at(15.0), Point::new(10.0, 5.0));
    /// assert_eq!(l.point_at(99.0), Point::new(10.0, 10.0));
    /// ```
    pub fn point_at(&self, s: f64) -> Point {
        if s <= 0.0 {
            return self.points[0];
        }
        let k = self.cumulative.partition_point(|&c| c <= s);
        if k >= self.points.len() {
            return *self.points.last().expect("non-empty");
        }
        let (a, b) = (self.points[k - 1], self.points[k]);
        let seg = self.cumulative[k] - self.cumulative[k - 1];
        let u = if seg > 0.0 {
            (s - self.cumulative[k - 1]) / seg
        } else {
            0.0
        };
        a + (b - a) * u
    }
}
