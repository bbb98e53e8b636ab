//! [`PairLowerBound`]: an admissible lower bound on the pair's time to the
//! goal that knows that the two robots pass every obstacle on the same side
//! (issue 11, item 5).
//!
//! # Why the robots' paths are tied
//!
//! At every instant the segment between the two robot centres is free of
//! obstacles: where `D <= l` it is part of the ladder, and where `D > l` the
//! parts beyond the ladder's tips have length `(D - l) / 2 <= r` and lie in
//! the robot disks (the offset never exceeds the radius; `D` is convex along
//! a step, so its largest value is at a step's end). Moving a point from A
//! to B along that segment is therefore a homotopy in the free space between
//! A's path and B's path, with the start segment and the goal segment as its
//! other two sides: `gamma_A ~ [A B] * gamma_B * [B' A']`. With one puncture
//! inside every obstacle island ([`heuristics::Punctures`]) the words of the
//! paths obey the same relation, so in the keys of [`heuristics::ClassField`]
//! (the word of going back from the goal) A's key `omega` fixes B's as
//! `omega * word(A -> B)` and the midpoint's as `omega * word(A -> M)` (the
//! midpoint is on the segment too). The time is at least
//!
//! `min over omega of max(L_A(omega) / v_A, L_B(omega * word(A B)) / v_B,
//! L_M(omega * word(A M)) / ((v_A + v_B) / 2))`
//!
//! where `L_X(key)` lower-bounds the length of X's remaining path of that
//! key ([`heuristics::coupled_min_max`]). On `fig8` the decoupled bound lets
//! A pass below the square and B above it (about 400.7); tied, one of them
//! must go around two corners (about 472.9).
//!
//! # The per-point domains (why every true path is covered)
//!
//! - A robot's centre keeps distance more than `r` from every obstacle `O`
//!   and from the bounds. Extend its path by the segment (at most `tol`
//!   long) from where it stops to its exact goal `g`: the segment's points
//!   keep at least `max(r, c(g)) - tol` (`c` the clearance), so the
//!   extended path keeps at least `rho = min(r, max(r, c(g)) - tol)` (just
//!   `r` when the goal has a clearance of `r + tol`). The field's obstacles
//!   are `O + P(rho)`, `P(rho)` the regular polygon inscribed in the disk of
//!   radius `rho` (`4 * arc_segments` vertices), which lie inside
//!   `O + disk(rho)`, and its region is the bounds shrunk by `rho`: the
//!   extended path lies in the field's domain, and the robot's own path is
//!   at least the field's value minus `tol`.
//! - The midpoint lies on the ladder, so outside every obstacle; the same
//!   with radius 0 (`rho <= 0` erodes the obstacles by `-rho`), and speed at
//!   most `(v_A + v_B) / 2`.
//! - The punctures lie more than `2 tol` deep inside an obstacle, so the
//!   short segments joining where the robots stop to their goals (within
//!   `tol` of the goal segment, which is free) never pass one, and the
//!   relation of the words holds for the extended paths. The simulator
//!   checks the ladder's sweep with hulls per sub-step (a deviation below
//!   `1e-3`), far less than any puncture's depth.
//!
//! # Turning
//!
//! `D >= D_min = l - 2r - (v_A + v_B)^2 / (4 (l - 2r))` at every instant (the
//! offset is at most `r` at the steps, and inside a linear step `D` dips by
//! at most `|v_B - v_A|^2 / (4 D)` below its smaller end value). The
//! rotation bound of [`heuristics::rotation_time_bound`] is kept with that
//! lever arm: the direction turns at most `(v_A + v_B) / D_min` per unit
//! time. And the midpoint shares the speed budget with the turn: by the
//! parallelogram law `|v_M|^2 + |v_B - v_A|^2 / 4 = (|v_A|^2 + |v_B|^2) / 2
//! <= (V_A^2 + V_B^2) / 2 =: V^2`, and `|v_B - v_A| >= D |theta'|`, so
//! `hypot(|v_M|, D_min |theta'| / 2) <= V` at every instant; integrating
//! (Minkowski's inequality) gives `T >= hypot(L_M, D_min turn / 2) / V`,
//! with `L_M` the midpoint's path length (of its class) and `turn` the net
//! turn still to do. This part enters the tied minimum like the other three.
//! In the corridor it is what the bound gains from the corner: the ladder
//! must turn by 90 degrees while its midpoint goes round.

use crate::model::{PairState, Point};
use crate::sim::Instance;
use crate::world::World;
use heuristics::{
    ClassBounds, ClassField, ClassKey, ClassParams, CoupledPart, Punctures, Word, convex_hull,
    coupled_min_max, erode, inscribed_disk_sum,
};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Parameters of [`PairLowerBound`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BoundParams {
    /// Vertices per quarter turn of the polygon inscribed in a robot's disk;
    /// more is tighter (the loss around a corner of angle `a` is at most
    /// about `r a (1 - cos(pi / (4 n)))`) and slower (default: `8`).
    pub arc_segments: usize,
    /// Classes are searched up to this factor times the length of the
    /// shortest path (of any class) from the start, per point; beyond it a
    /// class is bounded by the reach (default: `2.0`).
    pub reach_factor: f64,
    /// At most this many (vertex, word) states per point; the reach is then
    /// the cost of the first unsettled state (default: `200000`).
    pub max_states: usize,
    /// With `Some(s)`, an estimate is assembled from exact bounds at the
    /// corners of the `s`-grid cell around each point, computed once and
    /// cached ([`heuristics::ClassBounds::from_neighbours`]: still
    /// admissible, and per point at most twice the distance to the nearest
    /// corner used, so a cell diagonal, below the exact class bound): for
    /// worlds with many obstacles, where an exact query takes long
    /// (default: `None`, exact queries).
    pub cache_cell: Option<f64>,
}

impl Default for BoundParams {
    fn default() -> Self {
        BoundParams {
            arc_segments: 8,
            reach_factor: 2.0,
            max_states: 200_000,
            cache_cell: None,
        }
    }
}

/// The components of [`PairLowerBound`] at a state (all in time units).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LowerBoundParts {
    /// The tied bound: the minimum over common classes of the largest of
    /// the three points' times.
    pub tied: f64,
    /// Robot A alone, its best class.
    pub robot_a: f64,
    /// Robot B alone, its best class.
    pub robot_b: f64,
    /// The midpoint alone, its best class.
    pub midpoint: f64,
    /// The midpoint alone while the ladder turns: its best class's length
    /// and the turn's sweep share the robots' speed budget.
    pub midpoint_turning: f64,
    /// The rotation bound.
    pub rotation: f64,
}

impl LowerBoundParts {
    /// The bound: the larger of the tied and the rotation bounds (the
    /// decoupled components never exceed the tied one).
    pub fn max(&self) -> f64 {
        self.tied.max(self.rotation)
    }

    /// The decoupled bound (each point alone, and the rotation), for comparison.
    pub fn decoupled(&self) -> f64 {
        self.robot_a
            .max(self.robot_b)
            .max(self.midpoint)
            .max(self.midpoint_turning)
            .max(self.rotation)
    }
}

/// Statistics of the three fields (A, B, midpoint), for reports.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FieldStats {
    /// Obstacle vertices that can be bends.
    pub vertices: usize,
    /// Bitangent visibility edges.
    pub edges: usize,
    /// Settled (vertex, class) states.
    pub settled: usize,
    /// The reach (length units).
    pub reach: f64,
}

/// The admissible, obstacle-, class- and rotation-aware lower bound on the
/// time from a state to the goal (see the module docs for the proof).
///
/// ```
/// use ladder::search::bound::{BoundParams, PairLowerBound};
/// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
/// let b = PairLowerBound::new(&inst, 0.1, &BoundParams::default());
/// let parts = b.parts(&inst.start);
/// assert!(parts.robot_a.max(parts.robot_b) < 401.0); // each robot on its own side
/// assert!(parts.tied > 472.5); // both on one side: one goes round two corners
/// ```
#[derive(Debug, Clone)]
pub struct PairLowerBound {
    fields: [ClassField; 3],
    /// Each field's region (lower-left, upper-right), if bounded.
    regions: [Option<[[f64; 2]; 2]>; 3],
    cache: Option<Arc<Cache>>,
    punctures: Punctures,
    speeds: [f64; 2],
    tolerance: f64,
    arm: f64,
    slack: f64,
    goal_angle: f64,
}

/// Exact class bounds at the grid corners visited so far, by corner index.
type CornerMap = Mutex<HashMap<(i64, i64), Arc<ClassBounds>>>;

/// Exact class bounds at grid corners, per field.
#[derive(Debug)]
struct Cache {
    cell: f64,
    maps: [CornerMap; 3],
}

/// A world's obstacles as point lists.
fn polygons(world: &World) -> Vec<Vec<[f64; 2]>> {
    world
        .obstacles
        .iter()
        .map(|o| convex_hull(&o.vertices().iter().map(|p| [p.x, p.y]).collect::<Vec<_>>()))
        .collect()
}

/// Whether two convex polygons (counter-clockwise) touch or overlap
/// (separating axes, with a small tolerance towards "touch").
fn touch(a: &[[f64; 2]], b: &[[f64; 2]], eps: f64) -> bool {
    for (p, q) in [(a, b), (b, a)] {
        let n = p.len();
        for i in 0..n {
            let (u, v) = (p[i], p[(i + 1) % n]);
            let nrm = [v[1] - u[1], u[0] - v[0]];
            let len = nrm[0].hypot(nrm[1]);
            let proj = |x: &[f64; 2]| (nrm[0] * x[0] + nrm[1] * x[1]) / len;
            let (pmax, qmin) = (
                p.iter().map(proj).fold(f64::NEG_INFINITY, f64::max),
                q.iter().map(proj).fold(f64::INFINITY, f64::min),
            );
            if qmin > pmax + eps {
                return false;
            }
        }
    }
    true
}

/// The depth of `x` inside the convex counter-clockwise polygon `p`.
fn depth(x: [f64; 2], p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|i| {
            let (u, v) = (p[i], p[(i + 1) % n]);
            let e = [v[0] - u[0], v[1] - u[1]];
            (e[0] * (x[1] - u[1]) - e[1] * (x[0] - u[0])) / e[0].hypot(e[1])
        })
        .fold(f64::INFINITY, f64::min)
}

/// The distance from `x` to the nearest obstacle or bound (0 inside one).
fn clearance(x: [f64; 2], polys: &[Vec<[f64; 2]>], world: &World) -> f64 {
    let mut c = f64::INFINITY;
    if let Some(b) = world.bounds {
        c = c.min(
            (x[0] - b.min.x)
                .min(b.max.x - x[0])
                .min(x[1] - b.min.y)
                .min(b.max.y - x[1])
                .max(0.0),
        );
    }
    for p in polys {
        if depth(x, p) >= 0.0 {
            return 0.0;
        }
        let n = p.len();
        for i in 0..n {
            let (u, v) = (p[i], p[(i + 1) % n]);
            let e = [v[0] - u[0], v[1] - u[1]];
            let t = (((x[0] - u[0]) * e[0] + (x[1] - u[1]) * e[1]) / (e[0] * e[0] + e[1] * e[1]))
                .clamp(0.0, 1.0);
            c = c.min((x[0] - u[0] - t * e[0]).hypot(x[1] - u[1] - t * e[1]));
        }
    }
    c
}

/// One puncture per island: a group of touching obstacles that does not
/// touch the bounds, at the deepest vertex average of its obstacles, if
/// that lies more than `min_depth` inside.
fn punctures(world: &World, polys: &[Vec<[f64; 2]>], min_depth: f64) -> Punctures {
    let n = polys.len();
    let scale = polys
        .iter()
        .flatten()
        .map(|q| q[0].abs().max(q[1].abs()))
        .fold(1.0f64, f64::max);
    let eps = 1e-9 * scale;
    let mut parent: Vec<usize> = (0..n).collect();
    fn find(p: &mut [usize], i: usize) -> usize {
        let mut r = i;
        while p[r] != r {
            r = p[r];
        }
        let mut j = i;
        while p[j] != r {
            let next = p[j];
            p[j] = r;
            j = next;
        }
        r
    }
    for i in 0..n {
        for j in i + 1..n {
            if touch(&polys[i], &polys[j], eps) {
                let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                parent[ri] = rj;
            }
        }
    }
    let at_border = |p: &[[f64; 2]]| match world.bounds {
        None => false,
        Some(b) => p.iter().any(|q| {
            q[0] <= b.min.x + eps
                || q[0] >= b.max.x - eps
                || q[1] <= b.min.y + eps
                || q[1] >= b.max.y - eps
        }),
    };
    let mut border = vec![false; n];
    let mut best: Vec<Option<([f64; 2], f64)>> = vec![None; n];
    for (i, poly) in polys.iter().enumerate() {
        let r = find(&mut parent, i);
        if poly.len() < 3 {
            continue;
        }
        border[r] |= at_border(poly);
        let c = poly
            .iter()
            .fold([0.0, 0.0], |s, q| [s[0] + q[0], s[1] + q[1]]);
        let c = [c[0] / poly.len() as f64, c[1] / poly.len() as f64];
        let d = depth(c, poly);
        if d > min_depth && best[r].is_none_or(|(_, bd)| d > bd) {
            best[r] = Some((c, d));
        }
    }
    Punctures::new(
        (0..n)
            .filter(|&r| find(&mut parent, r) == r && !border[r])
            .filter_map(|r| best[r].map(|(c, _)| c))
            .collect(),
    )
}

impl PairLowerBound {
    /// The bound for `instance` (the pair with its speeds, the world, the
    /// goal; the start sets the reach) when a robot within `tolerance` of its
    /// goal has arrived.
    pub fn new(instance: &Instance, tolerance: f64, params: &BoundParams) -> PairLowerBound {
        let pair = &instance.pair;
        let world = &instance.world;
        let tol = tolerance.max(0.0);
        let obstacles = polygons(world);
        let scale = obstacles
            .iter()
            .flatten()
            .map(|q| q[0].abs().max(q[1].abs()))
            .fold(1.0f64, f64::max);
        let holes = punctures(world, &obstacles, 2.0 * tol + 1e-6 * scale);
        let goal = instance.goal;
        let mid = |s: &PairState| nalgebra::center(&s.pos[0], &s.pos[1]);
        let (ga, gb, gm) = (goal.pos[0], goal.pos[1], mid(&goal));
        let xy = |p: Point| [p.x, p.y];
        // How far each point's obstacles are grown (eroded if negative): a
        // path keeps more than its radius (robots) or more than 0 (the
        // midpoint) from every obstacle, and the last piece to the exact
        // goal, at most `tol` long, keeps `clearance(goal) - tol` as well,
        // so `rho = min(radius, max(radius, clearance(goal)) - tol)`.
        let rho = |radius: f64, g: Point| {
            radius.min(radius.max(clearance(xy(g), &obstacles, world)) - tol)
        };
        // (goal, start point, rho, origin word) of A, B, midpoint.
        let points = [
            (
                ga,
                instance.start.pos[0],
                rho(pair.robots[0].radius, ga),
                Word::identity(),
            ),
            (
                gb,
                instance.start.pos[1],
                rho(pair.robots[1].radius, gb),
                holes.segment_word(xy(ga), xy(gb)),
            ),
            (
                gm,
                mid(&instance.start),
                rho(0.0, gm),
                holes.segment_word(xy(ga), xy(gm)),
            ),
        ];
        let regions = points.clone().map(|(_, _, rho, _)| {
            world.bounds.map(|b| {
                [
                    [b.min.x + rho, b.min.y + rho],
                    [b.max.x - rho, b.max.y - rho],
                ]
            })
        });
        let fields = points.map(|(g, start, rho, origin)| {
            let polys: Vec<Vec<[f64; 2]>> = obstacles
                .iter()
                .map(|o| {
                    if rho >= 0.0 {
                        inscribed_disk_sum(o, rho, params.arc_segments)
                    } else {
                        erode(o, -rho)
                    }
                })
                .filter(|p| p.len() >= 3)
                .collect();
            let region = world.bounds.map(|b| {
                [
                    [b.min.x + rho, b.min.y + rho],
                    [b.max.x - rho, b.max.y - rho],
                ]
            });
            // The reach: a factor times the shortest path of any class.
            let plain = ClassField::new(
                &polys,
                region,
                xy(g),
                &Punctures::default(),
                Word::identity(),
                &ClassParams::default(),
            )
            .expect("no punctures, nothing to check");
            let shortest = plain.classes(xy(start)).min();
            let reach = if shortest.is_finite() {
                params.reach_factor * shortest
            } else {
                0.0
            };
            let class_params = ClassParams {
                reach,
                max_states: params.max_states,
            };
            // The punctures lie deep inside obstacles that every field
            // keeps (grown or eroded by less than their depth), so this does
            // not fail; should it, the field without classes is still a
            // valid bound.
            ClassField::new(&polys, region, xy(g), &holes, origin, &class_params).unwrap_or(plain)
        });
        let r = pair.robots[0].radius.min(pair.robots[1].radius);
        let l = pair.ladder_length;
        let speeds = [pair.robots[0].max_speed, pair.robots[1].max_speed];
        let short = (l - 2.0 * r).max(0.0);
        let dip = if short > 0.0 {
            (speeds[0] + speeds[1]).powi(2) / (4.0 * short)
        } else {
            0.0
        };
        let arm = (short - dip).max(0.0);
        let slack = if arm > 0.0 {
            (2.0 * tol / arm).min(1.0).asin()
        } else {
            std::f64::consts::PI
        };
        PairLowerBound {
            fields,
            regions,
            cache: params.cache_cell.filter(|c| *c > 0.0).map(|cell| {
                Arc::new(Cache {
                    cell,
                    maps: Default::default(),
                })
            }),
            punctures: holes,
            speeds,
            tolerance: tol,
            arm,
            slack,
            goal_angle: heuristics::ladder_angle(xy(ga), xy(gb)),
        }
    }

    /// The punctures (one per obstacle island).
    pub fn punctures(&self) -> &Punctures {
        &self.punctures
    }

    /// The fields' statistics: A, B, midpoint.
    pub fn field_stats(&self) -> [FieldStats; 3] {
        self.fields.each_ref().map(|f| FieldStats {
            vertices: f.bend_vertices(),
            edges: f.edges(),
            settled: f.settled(),
            reach: f.reach(),
        })
    }

    /// Every component of the bound at `s`.
    pub fn parts(&self, s: &PairState) -> LowerBoundParts {
        let [a, b] = s.pos.map(|p| [p.x, p.y]);
        let m = [(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0];
        let mut bounds: [ClassBounds; 3] = Default::default();
        for (i, (p, out)) in [a, b, m].into_iter().zip(&mut bounds).enumerate() {
            match &self.cache {
                Some(cache) => *out = self.cached(cache, i, p),
                None => self.fields[i].classes_into(p, out),
            }
        }
        let scales = [
            1.0 / self.speeds[0],
            1.0 / self.speeds[1],
            2.0 / (self.speeds[0] + self.speeds[1]),
        ];
        let suffixes = [
            ClassKey::IDENTITY,
            self.punctures.segment_key(a, b),
            self.punctures.segment_key(a, m),
        ];
        let tol = self.tolerance;
        let alone = |i: usize| scales[i] * (bounds[i].min() - tol).max(0.0);
        let theta = heuristics::ladder_angle(a, b);
        let turn = (heuristics::angle_between(theta, self.goal_angle) - self.slack).max(0.0);
        let rotation = turn * self.arm / (self.speeds[0] + self.speeds[1]);
        // The midpoint while the ladder turns: |v_M|^2 + (D theta' / 2)^2 <=
        // (v_A^2 + v_B^2) / 2 at every instant, so the time is at least
        // hypot(L_M, D_min turn / 2) / sqrt((v_A^2 + v_B^2) / 2).
        let sweep = self.arm * turn / 2.0;
        let budget = ((self.speeds[0].powi(2) + self.speeds[1].powi(2)) / 2.0).sqrt();
        let mut parts: [CoupledPart<'_>; 4] = std::array::from_fn(|i| {
            let j = i.min(2);
            CoupledPart {
                bounds: &bounds[j],
                suffix: suffixes[j],
                scale: scales[j],
                offset: tol,
                quadrature: 0.0,
            }
        });
        parts[3].scale = 1.0 / budget;
        parts[3].quadrature = sweep;
        let tied = coupled_min_max(&parts);
        LowerBoundParts {
            tied,
            robot_a: alone(0),
            robot_b: alone(1),
            midpoint: alone(2),
            midpoint_turning: (bounds[2].min() - tol).max(0.0).hypot(sweep) / budget,
            rotation,
        }
    }

    /// Field `i`'s bounds at `p` from the cached exact bounds at the
    /// corners of `p`'s grid cell that are joined to `p` by a free segment
    /// and lie in the field's region (exact at `p` if there is none).
    fn cached(&self, cache: &Cache, i: usize, p: [f64; 2]) -> ClassBounds {
        let field = &self.fields[i];
        let (ix, iy) = (
            (p[0] / cache.cell).floor() as i64,
            (p[1] / cache.cell).floor() as i64,
        );
        let in_region = |q: [f64; 2]| match self.regions[i] {
            None => true,
            Some([lo, hi]) => q[0] >= lo[0] && q[0] <= hi[0] && q[1] >= lo[1] && q[1] <= hi[1],
        };
        let mut near: Vec<(Arc<ClassBounds>, heuristics::ClassKey, f64)> = Vec::new();
        for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            let c = (ix + dx, iy + dy);
            let q = [c.0 as f64 * cache.cell, c.1 as f64 * cache.cell];
            if !in_region(q) || !field.segment_free(p, q) {
                continue;
            }
            let at_q = {
                let mut map = cache.maps[i].lock().expect("cache lock");
                map.entry(c)
                    .or_insert_with(|| Arc::new(field.classes(q)))
                    .clone()
            };
            let d = (p[0] - q[0]).hypot(p[1] - q[1]);
            near.push((at_q, self.punctures.segment_key(p, q), d));
        }
        if near.is_empty() {
            return field.classes(p);
        }
        let refs: Vec<(&ClassBounds, heuristics::ClassKey, f64)> =
            near.iter().map(|(b, k, d)| (b.as_ref(), *k, *d)).collect();
        let g = field.goal();
        ClassBounds::from_neighbours((p[0] - g[0]).hypot(p[1] - g[1]), &refs)
    }

    /// The bound at `s`.
    pub fn estimate(&self, s: &PairState) -> f64 {
        self.parts(s).max()
    }
}

impl planners::Heuristic<PairState> for PairLowerBound {
    fn estimate(&self, s: &PairState) -> f64 {
        PairLowerBound::estimate(self, s)
    }
}
