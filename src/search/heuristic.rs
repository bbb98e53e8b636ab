//! Time-to-goal estimates for the ladder pair.
//!
//! - [`PairBound`] is **admissible**: it never exceeds the true time the
//!   pair needs to reach the goal (within the finish tolerance) in the
//!   continuous model. It is the largest of
//!   - each robot's lower-bounded path length over its speed, `(d_i - tol) / v_i`,
//!     where `d_i` is a [`WorkspaceField`] (an obstacle-aware lower bound on
//!     the shortest path of the robot's disk centre; Euclidean in free space);
//!   - the ladder midpoint's lower-bounded path length over its largest speed
//!     `(v_A + v_B) / 2` (the midpoint is a point of the ladder, which must
//!     stay clear of obstacles, and it moves with the mean of the two velocities);
//!   - the rotation bound of [`heuristics::rotation_time_bound`]: the ladder's
//!     direction changes at most `(v_A + v_B) / (l - 2r)` per unit time,
//!     since the offset allowance lets the distance of the robots fall to `l - 2r`.
//! - [`Lattice`] is an informed, **inadmissible** estimate for cluttered
//!   workspaces: Dijkstra from the goal over a lattice of rigid-ladder
//!   configurations (midpoint cell x direction bin) that are collision-free,
//!   interpolated between nodes. It captures what no per-robot field can:
//!   that the ladder must turn or detour to get past an obstacle.
//! - [`PairHeuristic`] combines them as configured by [`HeuristicParams`],
//!   with an optional small tie-break weight (inadmissible, for speed) that
//!   prefers progress on every component when the largest one is tied.

use crate::model::{Pair, PairState, Point, Vector};
use crate::world::World;
use heuristics::{DiskField, OccupancyGrid};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// A lower bound on the shortest path of a disk centre to a goal point in
/// a [`World`], from a conservative rasterization and
/// [`heuristics::DiskField`].
///
/// A cell of side `cell` is blocked only if *every* point of it is closer
/// than `radius` to an obstacle or to the bounds (its centre is closer than
/// `radius - cell * sqrt(2) / 2`), so every position the disk centre can
/// take lies in a free cell, and the field's bound (proved in the
/// `heuristics` crate) applies. In an unbounded world the grid covers the
/// obstacles, the goal and the query region, padded by `pad`; paths that
/// leave the grid are not covered by the bound, and points outside it get
/// the Euclidean distance.
#[derive(Debug, Clone)]
pub struct WorkspaceField {
    origin: Point,
    cell: f64,
    size: (usize, usize),
    field: Option<DiskField>,
    goal: Point,
}

/// The rectangle a field or lattice covers.
fn extent(world: &World, points: &[Point], pad: f64) -> (Point, Point) {
    if let Some(b) = world.bounds {
        return (b.min, b.max);
    }
    let mut lo = Point::new(f64::INFINITY, f64::INFINITY);
    let mut hi = Point::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    for o in world.obstacle_outlines().iter().flatten().chain(points) {
        lo = lo.inf(o);
        hi = hi.sup(o);
    }
    (lo - Vector::repeat(pad), hi + Vector::repeat(pad))
}

/// Signed clearance of a point: its distance to the nearest obstacle or
/// bound (negative inside), up to `cap`.
fn clearance(world: &World, p: Point, cap: f64) -> f64 {
    let mut c = cap;
    if let Some(b) = world.bounds {
        c = c.min(
            (p.x - b.min.x)
                .min(b.max.x - p.x)
                .min(p.y - b.min.y)
                .min(b.max.y - p.y),
        );
    }
    const PROBE: f64 = 1e-6;
    if let Some(n) = world.nearest_to_disk(p, PROBE, cap) {
        c = c.min(n.distance + PROBE);
    }
    c
}

/// The cells of the [`WorkspaceField`] grid (`size.0 x size.1` cells of
/// side `cell` from `lo`, index `y w + x`) that are blocked for a disk of
/// radius `radius`: those whose centre's clearance (capped at `radius +
/// cell`) is below `radius - cell sqrt(2) / 2`. With `screened`, every
/// cell's clearance comes from one pass over the cells and one over each
/// obstacle's neighbourhood ([`super::clearance::cell_clearances`]: time
/// linear in the area, not cells times obstacles) and the world's own
/// query decides only the cells within the screen's margin of the
/// threshold; without, each cell asks the world. Both give the same cells.
fn blocked_cells(
    world: &World,
    lo: Point,
    cell: f64,
    size: (usize, usize),
    radius: f64,
    screened: bool,
) -> Vec<bool> {
    let (w, h) = size;
    let half_diag = cell * std::f64::consts::SQRT_2 / 2.0;
    let (cap, threshold) = (radius + cell, radius - half_diag);
    let centre = |k: usize| {
        Point::new(
            lo.x + ((k % w) as f64 + 0.5) * cell,
            lo.y + ((k / w) as f64 + 0.5) * cell,
        )
    };
    let exact = |k: usize| clearance(world, centre(k), cap) < threshold;
    if !screened {
        return (0..w * h).map(exact).collect();
    }
    let screen = super::clearance::cell_clearances(world, lo, cell, w, h, cap);
    let far = centre(w * h - 1);
    let scale = lo.x.abs().max(lo.y.abs()).max(far.x.abs()).max(far.y.abs());
    let margin = super::clearance::CELL_SCREEN_MARGIN * (1.0 + scale * 1e-3);
    screen
        .iter()
        .enumerate()
        .map(|(k, &s)| {
            if s < threshold - margin {
                true
            } else if s >= threshold + margin {
                false
            } else {
                exact(k)
            }
        })
        .collect()
}

impl WorkspaceField {
    /// The field of a disk of radius `radius` towards `goal`; `None` field
    /// (Euclidean distance) when the world has no obstacles and no bounds.
    ///
    /// ```
    /// use ladder::search::WorkspaceField;
    /// use ladder::world::{Obstacle, World};
    /// use ladder::model::Point;
    /// let wall = Obstacle::rectangle(Point::new(40.0, -100.0), Point::new(60.0, 100.0)).unwrap();
    /// let w = World::with_obstacles(vec![wall]);
    /// let f = WorkspaceField::new(&w, Point::new(100.0, 0.0), 5.0, 2.0, &[Point::new(0.0, 0.0)], 50.0);
    /// let d = f.estimate(Point::new(0.0, 0.0));
    /// assert!(d > 150.0 && d <= 2.0 * 105f64.hypot(50.0) + 20.0); // around the wall
    /// ```
    pub fn new(
        world: &World,
        goal: Point,
        radius: f64,
        cell: f64,
        region: &[Point],
        pad: f64,
    ) -> Self {
        Self::build(world, goal, radius, cell, region, pad, false)
    }

    /// [`WorkspaceField::new`] on the 16-connected lattice
    /// ([`heuristics::DiskField::new_knight`]): a tighter bound (the
    /// lattice's stretch 1.0275 instead of 1.0824) for about twice the
    /// build time.
    ///
    /// ```
    /// use ladder::search::WorkspaceField;
    /// use ladder::world::{Obstacle, World};
    /// use ladder::model::Point;
    /// let wall = Obstacle::rectangle(Point::new(40.0, -100.0), Point::new(60.0, 100.0)).unwrap();
    /// let w = World::with_obstacles(vec![wall]);
    /// let (goal, p) = (Point::new(100.0, 0.0), Point::new(0.0, 0.0));
    /// let eight = WorkspaceField::new(&w, goal, 5.0, 2.0, &[p], 50.0).estimate(p);
    /// let sixteen = WorkspaceField::new_knight(&w, goal, 5.0, 2.0, &[p], 50.0).estimate(p);
    /// assert!(sixteen > eight && sixteen <= 2.0 * 105f64.hypot(50.0) + 20.0);
    /// ```
    pub fn new_knight(
        world: &World,
        goal: Point,
        radius: f64,
        cell: f64,
        region: &[Point],
        pad: f64,
    ) -> Self {
        Self::build(world, goal, radius, cell, region, pad, true)
    }

    fn build(
        world: &World,
        goal: Point,
        radius: f64,
        cell: f64,
        region: &[Point],
        pad: f64,
        knight: bool,
    ) -> Self {
        Self::build_many(world, &[(goal, radius)], cell, region, pad, knight)
            .pop()
            .expect("one field per goal")
    }

    /// The fields of [`WorkspaceField::new`] (or
    /// [`WorkspaceField::new_knight`] with `knight`) for each `(goal,
    /// radius)` of `specs`, in order, with the same `cell`, `region` and
    /// `pad`. Fields whose grids cover the same rectangle with the same
    /// radius (in a bounded world, every field of one radius) share one
    /// rasterization of the world, and the fields' searches run side by
    /// side (`rayon`): each field is the one its own constructor gives, on
    /// any number of threads.
    pub(crate) fn build_many(
        world: &World,
        specs: &[(Point, f64)],
        cell: f64,
        region: &[Point],
        pad: f64,
        knight: bool,
    ) -> Vec<Self> {
        use rayon::prelude::*;
        if world.bounds.is_none() && world.obstacles.is_empty() {
            return specs
                .iter()
                .map(|&(goal, _)| WorkspaceField {
                    origin: Point::origin(),
                    cell,
                    size: (0, 0),
                    field: None,
                    goal,
                })
                .collect();
        }
        // Each field's rectangle and the distinct (rectangle, radius) grids.
        type Key = [u64; 5];
        let key =
            |lo: Point, hi: Point, r: f64| [lo.x, lo.y, hi.x, hi.y, r].map(f64::to_bits) as Key;
        let mut rasters: Vec<(Key, Point, (usize, usize), f64)> = Vec::new();
        let mut which = Vec::with_capacity(specs.len());
        for &(goal, radius) in specs {
            let mut pts = region.to_vec();
            pts.push(goal);
            let (lo, hi) = extent(world, &pts, pad);
            let k = key(lo, hi, radius);
            let i = match rasters.iter().position(|r| r.0 == k) {
                Some(i) => i,
                None => {
                    let w = ((hi.x - lo.x) / cell).ceil().max(1.0) as usize;
                    let h = ((hi.y - lo.y) / cell).ceil().max(1.0) as usize;
                    rasters.push((k, lo, (w, h), radius));
                    rasters.len() - 1
                }
            };
            which.push(i);
        }
        let grids: Vec<OccupancyGrid> = rasters
            .par_iter()
            .map(|&(_, lo, (w, h), radius)| {
                let mut grid = OccupancyGrid::new(w, h);
                for (k, b) in blocked_cells(world, lo, cell, (w, h), radius, true)
                    .into_iter()
                    .enumerate()
                {
                    if b {
                        grid.set_blocked(k % w, k / w, true);
                    }
                }
                grid
            })
            .collect();
        specs
            .par_iter()
            .zip(which.par_iter())
            .map(|(&(goal, _), &i)| {
                let (_, lo, size, _) = rasters[i];
                let grid = &grids[i];
                let g = (goal - lo) / cell;
                WorkspaceField {
                    origin: lo,
                    cell,
                    size,
                    field: Some(if knight {
                        DiskField::new_knight(grid, [g.x, g.y], 0.0)
                    } else {
                        DiskField::new(grid, [g.x, g.y], 0.0)
                    }),
                    goal,
                }
            })
            .collect()
    }

    /// The lower bound on the path length from `p` to the goal (`INFINITY` where the disk cannot be).
    pub fn estimate(&self, p: Point) -> f64 {
        let euclid = (self.goal - p).norm();
        match &self.field {
            None => euclid,
            Some(f) => {
                let q = (p - self.origin) / self.cell;
                let in_grid = q.x >= 0.0
                    && q.y >= 0.0
                    && q.x <= self.size.0 as f64
                    && q.y <= self.size.1 as f64;
                if in_grid {
                    (f.estimate([q.x, q.y]) * self.cell).max(euclid)
                } else {
                    euclid
                }
            }
        }
    }
}

/// The admissible time-to-goal bound of the pair (see the module docs).
#[derive(Debug, Clone)]
pub struct PairBound {
    robots: [WorkspaceField; 2],
    midpoint: WorkspaceField,
    speeds: [f64; 2],
    ladder: f64,
    allowance: f64,
    goal: PairState,
    tolerance: f64,
}

/// The components of [`PairBound`], for inspection and tie-breaking.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundParts {
    /// `(d_A - tol) / v_A`.
    pub robot_a: f64,
    /// `(d_B - tol) / v_B`.
    pub robot_b: f64,
    /// The midpoint's bound.
    pub midpoint: f64,
    /// The rotation bound.
    pub rotation: f64,
}

impl BoundParts {
    /// The largest component: the bound itself.
    pub fn max(&self) -> f64 {
        self.robot_a
            .max(self.robot_b)
            .max(self.midpoint)
            .max(self.rotation)
    }
    /// The sum of the components.
    pub fn sum(&self) -> f64 {
        self.robot_a + self.robot_b + self.midpoint + self.rotation
    }
}

impl PairBound {
    /// The bound for `pair` (speeds as believed) towards `goal` in `world`.
    /// `region` lists points the queries will come near (the start), `cell`
    /// is the rasterization's cell size.
    pub fn new(
        pair: &Pair,
        world: &World,
        goal: &PairState,
        tolerance: f64,
        cell: f64,
        region: &[Point],
    ) -> Self {
        let pad = pair.ladder_length + 50.0;
        let mid_goal = nalgebra::center(&goal.pos[0], &goal.pos[1]);
        let radius = pair.robots[0].radius.min(pair.robots[1].radius);
        // The three fields (the robots' grids shared where their radii are
        // equal), built side by side.
        let specs = [
            (goal.pos[0], pair.robots[0].radius),
            (goal.pos[1], pair.robots[1].radius),
            (mid_goal, 0.0),
        ];
        let mut fields = WorkspaceField::build_many(world, &specs, cell, region, pad, false);
        let midpoint = fields.pop().expect("three fields");
        let b = fields.pop().expect("three fields");
        let a = fields.pop().expect("three fields");
        PairBound {
            robots: [a, b],
            midpoint,
            speeds: [pair.robots[0].max_speed, pair.robots[1].max_speed],
            ladder: pair.ladder_length,
            allowance: (2.0 * radius).min(pair.ladder_length),
            goal: *goal,
            tolerance,
        }
    }

    /// Each component of the bound at `s`.
    pub fn parts(&self, s: &PairState) -> BoundParts {
        let t = self.tolerance;
        let d = |i: usize| ((self.robots[i].estimate(s.pos[i]) - t).max(0.0)) / self.speeds[i];
        let mid = nalgebra::center(&s.pos[0], &s.pos[1]);
        let vm = (self.speeds[0] + self.speeds[1]) / 2.0;
        let midpoint = (self.midpoint.estimate(mid) - t).max(0.0) / vm;
        let theta = heuristics::ladder_angle([s.pos[0].x, s.pos[0].y], [s.pos[1].x, s.pos[1].y]);
        let theta_goal = heuristics::ladder_angle(
            [self.goal.pos[0].x, self.goal.pos[0].y],
            [self.goal.pos[1].x, self.goal.pos[1].y],
        );
        // Within the finish tolerance the direction may still differ by up
        // to asin(2 tol / (l - 2r)); subtract that much turn.
        let slack = (2.0 * t / (self.ladder - self.allowance).max(1e-9))
            .min(1.0)
            .asin();
        let turn = (heuristics::angle_between(theta, theta_goal) - slack).max(0.0);
        let rotation = heuristics::rotation_time_bound(
            0.0,
            turn,
            self.ladder,
            self.allowance,
            self.speeds[0],
            self.speeds[1],
        );
        BoundParts {
            robot_a: d(0),
            robot_b: d(1),
            midpoint,
            rotation,
        }
    }

    /// The bound at `s`.
    pub fn estimate(&self, s: &PairState) -> f64 {
        self.parts(s).max()
    }
}

/// Parameters of the [`Lattice`] heuristic.
///
/// The lattice checks its nodes, not the motions between them, so a node
/// must keep a clearance of about half a cell for the motion to a
/// neighbour to be free as well; and the direction bins must be fine
/// enough that the ladder's tips move at most a cell from one bin to the
/// next. If the start cannot be connected to the goal with the clearance,
/// the clearance is halved, then dropped, then the robots are shrunk to
/// points (the ladder alone must be free), before the lattice is used; if
/// even that fails, the estimate is the admissible bound alone.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LatticeParams {
    /// Cell size of the midpoint lattice; `None` picks `max(10, l / 25)` (default: `None`).
    pub cell: Option<f64>,
    /// Direction bins per full turn; `None` picks `max(72, ceil(2 pi l / cell))`,
    /// so that a tip moves at most half a cell per bin (default: `None`).
    pub angles: Option<usize>,
    /// Clearance the robots and the ladder keep at a lattice node, as a
    /// fraction of the cell (default: `0.5`).
    pub clearance: f64,
}

impl Default for LatticeParams {
    fn default() -> Self {
        LatticeParams {
            cell: None,
            angles: None,
            clearance: 0.5,
        }
    }
}

/// Dijkstra from the goal over collision-free rigid-ladder configurations
/// (inadmissible; see the module docs). Shared between robots through [`Arc`].
#[derive(Debug)]
pub struct Lattice {
    origin: Point,
    cell: f64,
    nx: usize,
    ny: usize,
    na: usize,
    value: Vec<f32>,
}

impl Lattice {
    /// Builds the lattice for `pair` (speeds as believed) in `world` towards
    /// `goal`; `region` lists points that must be covered, its first two
    /// are the start configuration (A, B) that must connect (relaxing the
    /// clearance as described in [`LatticeParams`]).
    pub fn new(
        pair: &Pair,
        world: &World,
        goal: &PairState,
        region: &[Point],
        params: &LatticeParams,
    ) -> Lattice {
        let cell = params.cell.unwrap_or((pair.ladder_length / 25.0).max(10.0));
        let mut lattice = Lattice::build(
            pair,
            world,
            goal,
            region,
            params,
            cell,
            params.clearance * cell,
        );
        if let [a, b, ..] = region {
            let start = PairState::new(*a, *b);
            let shrink = -pair.robots[0].radius.min(pair.robots[1].radius);
            for c in [params.clearance * cell / 2.0, 0.0, shrink] {
                if lattice.estimate(&start).is_finite() {
                    break;
                }
                lattice = Lattice::build(pair, world, goal, region, params, cell, c);
            }
        }
        lattice
    }

    fn build(
        pair: &Pair,
        world: &World,
        goal: &PairState,
        region: &[Point],
        params: &LatticeParams,
        cell: f64,
        clearance: f64,
    ) -> Lattice {
        let l = pair.ladder_length;
        let mut pts = region.to_vec();
        pts.extend(goal.pos);
        let (lo, hi) = extent(world, &pts, l / 2.0 + 20.0);
        let nx = ((hi.x - lo.x) / cell).ceil() as usize + 1;
        let ny = ((hi.y - lo.y) / cell).ceil() as usize + 1;
        let na = params
            .angles
            .unwrap_or_else(|| ((std::f64::consts::TAU * l / cell).ceil() as usize).max(72))
            .max(4);
        let n = nx * ny * na;
        let da = std::f64::consts::TAU / na as f64;
        let mut probe = *pair;
        for r in &mut probe.robots {
            r.radius = (r.radius + clearance).max(1e-3);
        }
        let config = |ix: usize, iy: usize, ia: usize| {
            let m = Point::new(lo.x + ix as f64 * cell, lo.y + iy as f64 * cell);
            let a = ia as f64 * da;
            let u = Vector::new(a.cos(), a.sin()) * (l / 2.0);
            PairState::new(m - u, m + u)
        };
        let idx = |ix: usize, iy: usize, ia: usize| (iy * nx + ix) * na + ia;
        let mut free = vec![false; n];
        for iy in 0..ny {
            for ix in 0..nx {
                for ia in 0..na {
                    let s = config(ix, iy, ia);
                    let [e0, e1] = s.ladder_ends(l);
                    free[idx(ix, iy, ia)] = world.check_state(&probe, &s).is_none()
                        && (clearance <= 0.0
                            || world.nearest_to_segment(e0, e1, clearance).is_none());
                }
            }
        }
        let vmin = pair.robots[0].max_speed.min(pair.robots[1].max_speed);
        let vsum = pair.robots[0].max_speed + pair.robots[1].max_speed;
        let rot = l * da / vsum;
        let mut dist = vec![f64::INFINITY; n];
        let mut seeds = Vec::new();
        // Seed: the free nodes around the goal configuration, at their own cost to the goal.
        let gm = nalgebra::center(&goal.pos[0], &goal.pos[1]);
        let gab = goal.pos[1] - goal.pos[0];
        let ga = gab.y.atan2(gab.x).rem_euclid(std::f64::consts::TAU) / da;
        let gx = (gm.x - lo.x) / cell;
        let gy = (gm.y - lo.y) / cell;
        for dx in 0..=1 {
            for dy in 0..=1 {
                for dia in 0..=1 {
                    let ix = (gx.floor() as i64 + dx).clamp(0, nx as i64 - 1) as usize;
                    let iy = (gy.floor() as i64 + dy).clamp(0, ny as i64 - 1) as usize;
                    let ia = (ga.floor() as usize + dia) % na;
                    let i = idx(ix, iy, ia);
                    if free[i] {
                        let trans = (ix as f64 - gx).hypot(iy as f64 - gy) * cell / vmin;
                        let turn = angular(ia as f64, ga, na) * l * da / vsum;
                        seeds.push((i, trans.max(turn)));
                    }
                }
            }
        }
        let moves: Vec<(i64, i64, i64, f64)> = {
            let mut m = Vec::new();
            for dx in -1i64..=1 {
                for dy in -1i64..=1 {
                    for d in -1i64..=1 {
                        if dx == 0 && dy == 0 && d == 0 {
                            continue;
                        }
                        let trans = ((dx * dx + dy * dy) as f64).sqrt() * cell / vmin;
                        let turn = if d == 0 { 0.0 } else { rot };
                        m.push((dx, dy, d, trans.max(turn)));
                    }
                }
            }
            m
        };
        heuristics::dijkstra(&mut dist, seeds, |i, out| {
            let ia = i % na;
            let ix = (i / na) % nx;
            let iy = i / na / nx;
            for &(dx, dy, d, w) in &moves {
                let jx = ix as i64 + dx;
                let jy = iy as i64 + dy;
                if jx < 0 || jy < 0 || jx >= nx as i64 || jy >= ny as i64 {
                    continue;
                }
                let ja = (ia as i64 + d).rem_euclid(na as i64) as usize;
                let j = idx(jx as usize, jy as usize, ja);
                if free[j] {
                    out.push((j, w));
                }
            }
        });
        let value = dist.iter().map(|&d| d as f32).collect();
        Lattice {
            origin: lo,
            cell,
            nx,
            ny,
            na,
            value,
        }
    }

    /// The interpolated estimate at `s` (`INFINITY` far from any reachable node).
    pub fn estimate(&self, s: &PairState) -> f64 {
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        let ab = s.pos[1] - s.pos[0];
        let da = std::f64::consts::TAU / self.na as f64;
        let a = ab.y.atan2(ab.x).rem_euclid(std::f64::consts::TAU) / da;
        let x = ((m.x - self.origin.x) / self.cell).clamp(0.0, (self.nx - 1) as f64);
        let y = ((m.y - self.origin.y) / self.cell).clamp(0.0, (self.ny - 1) as f64);
        let (x0, y0, a0) = (x.floor(), y.floor(), a.floor());
        let (fx, fy, fa) = (x - x0, y - y0, a - a0);
        let mut acc = 0.0;
        let mut wsum = 0.0;
        let mut best = f64::INFINITY;
        for dx in 0..=1usize {
            for dy in 0..=1usize {
                for d in 0..=1usize {
                    let ix = (x0 as usize + dx).min(self.nx - 1);
                    let iy = (y0 as usize + dy).min(self.ny - 1);
                    let ia = (a0 as usize + d) % self.na;
                    let v = f64::from(self.value[(iy * self.nx + ix) * self.na + ia]);
                    let w = (if dx == 1 { fx } else { 1.0 - fx })
                        * (if dy == 1 { fy } else { 1.0 - fy })
                        * (if d == 1 { fa } else { 1.0 - fa });
                    if v.is_finite() {
                        acc += w * v;
                        wsum += w;
                        best = best.min(v);
                    }
                }
            }
        }
        if wsum > 1e-9 { acc / wsum } else { best }
    }
}

fn angular(a: f64, b: f64, n: usize) -> f64 {
    let d = (a - b).rem_euclid(n as f64);
    d.min(n as f64 - d)
}

/// Which estimate a search robot uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HeuristicKind {
    /// [`PairBound`] alone (admissible).
    Admissible,
    /// The larger of [`PairBound`] and [`Lattice`] (inadmissible).
    Lattice,
    /// The larger of the configuration-space cost-to-go
    /// ([`super::ctg::CtgField`]) and [`PairBound`] without the rotation
    /// gain (the field models turning itself), the field built with
    /// [`HeuristicParams::field`] as given in every workspace.
    Field,
    /// `Field`, but in a workspace with neither obstacles nor bounds the
    /// field aims at [`HeuristicParams::free_nodes`] nodes instead of
    /// [`super::ctg::CtgParams::target_nodes`]. Until issue 11's last round
    /// it was `Admissible` (with the rotation gain) in a world without
    /// obstacles; that lost to ALG1 by up to 2.1x where the ladder turns
    /// far within a short distance (docs/search.md, "The heuristic in free
    /// space").
    Auto,
}

/// Parameters of the pair heuristic.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct HeuristicParams {
    /// Which estimate (default: `Auto`).
    pub kind: HeuristicKind,
    /// Weight of the tie-break term `sum(parts) - max(parts)` added to the
    /// estimate (default: `0.001`; `0` keeps [`PairBound`] admissible).
    pub tie_break: f64,
    /// Factor on the rotation bound inside the estimate (default: `2.6`;
    /// `1` is admissible). The rotation bound assumes both robots turn the
    /// ladder at full speed while it also translates; real motions turn
    /// slower, and a search that learns this only at the goal pays for it in
    /// long detours. The default is calibrated apart from the Fig. 5 grid its
    /// claims are measured on: on the grid of
    /// [`crate::paper::sec5::calibration_grid`] (L = 300, 500; alpha =
    /// 2.5, 7.5, ..., 87.5) the most instances at or below ALG1's finish
    /// time, ties broken by the lower mean ratio to the bound, among 1, 1.5,
    /// 2, 2.4, 2.5, 2.6, 2.75, 3: 2.6 with 179 of 180 (2.5: 178, 3: 175).
    /// `cargo run --release --example rotation_gain`; the record is in
    /// `docs/search.md`. Only `Admissible` and `Lattice` apply it: with the
    /// field (`Auto`, `Field`) the bound is consulted without it.
    pub rotation_gain: f64,
    /// Cell size of the per-robot and midpoint fields (default: `5`).
    pub field_cell: f64,
    /// The lattice, when used.
    pub lattice: LatticeParams,
    /// The configuration-space cost-to-go, when used.
    #[serde(default)]
    pub field: super::ctg::CtgParams,
    /// With the field: the weight of the robots' distance error,
    /// `|D - D_goal| / (2 min(v_A, v_B))`, added to the field, which sees
    /// only the midpoint and the direction. A robot that runs ahead by `d`
    /// moves the midpoint by `d / 2`, which the field credits; the slower
    /// robot has to make it up, so the credit is withdrawn here. Without it
    /// the descent velocities stretch the ladder to the offset limit and
    /// the pair stalls when it must contract (default: `1`).
    #[serde(default = "one")]
    pub stretch_weight: f64,
    /// With the field: read it along its paths
    /// ([`super::ctg::CtgField::estimate_along`]: the time to the anchor of
    /// a nearby node plus the anchor's value, which counts the robots'
    /// distance error itself) instead of interpolating it
    /// ([`super::ctg::CtgField::estimate`], plus `stretch_weight` times the
    /// distance error) (default: `true`: with the any-angle field it gave
    /// a geometric mean of 1.0028 over the field's start value on the
    /// calibration scenes of docs/search.md, interpolated 1.0118).
    #[serde(default = "yes")]
    pub along: bool,
    /// Under `Auto`, in a workspace with neither obstacles nor bounds: the
    /// number of valid nodes the field's cell rule aims at (there the rule's
    /// workspace is the start's and the goal's box with a margin, which a
    /// coarser lattice covers well: a fifth of the nodes costs about a
    /// tenth of the preparation). Calibrated on
    /// [`crate::paper::sec5::calibration_grid`], measured on the Fig. 5
    /// grid (docs/search.md) (default: `50000`).
    #[serde(default = "free_nodes")]
    pub free_nodes: f64,
}

fn free_nodes() -> f64 {
    HeuristicParams::default().free_nodes
}

fn yes() -> bool {
    true
}

fn one() -> f64 {
    1.0
}

impl Default for HeuristicParams {
    fn default() -> Self {
        HeuristicParams {
            kind: HeuristicKind::Auto,
            tie_break: 0.001,
            rotation_gain: 2.6,
            field_cell: 5.0,
            lattice: LatticeParams::default(),
            field: super::ctg::CtgParams::default(),
            stretch_weight: 1.0,
            along: true,
            free_nodes: 50_000.0,
        }
    }
}

/// The estimate a search robot plans with.
#[derive(Debug, Clone)]
pub struct PairHeuristic {
    /// The admissible part.
    pub bound: Arc<PairBound>,
    /// The lattice, if used.
    pub lattice: Option<Arc<Lattice>>,
    /// The configuration-space cost-to-go, if used (shared between robots
    /// with identical inputs, see [`super::ctg::CtgField::shared`]).
    pub field: Option<Arc<super::ctg::CtgField>>,
    /// The tie-break weight.
    pub tie_break: f64,
    /// The factor on the rotation bound.
    pub rotation_gain: f64,
    /// With a field: the field value below which [`PairBound`] is also
    /// consulted ([`FIELD_NEAR`] cells' time at the slower speed).
    pub field_near: f64,
    /// With a field: the weight of the robots' distance error
    /// `|D - D_goal| / (2 min(v_A, v_B))` added to the field.
    pub stretch_weight: f64,
    /// The robots' distance at the goal.
    pub goal_distance: f64,
    /// With a field: read it along its paths
    /// ([`super::ctg::CtgField::estimate_along`]).
    pub along: bool,
    /// `2 min(v_A, v_B)`.
    pub speed_sum: f64,
    /// The estimates of the states evaluated lately ([`EstimateMemo`]).
    memo: EstimateMemo,
}

/// The number of entries of an [`EstimateMemo`] (a power of two).
const MEMO_SLOTS: usize = 4096;

/// What an estimate depends on besides the state: the heuristic's fields
/// (public, so they may change between calls: `SearchPolicy` switches
/// `along` after a stall), the scalars as bits and the parts themselves
/// (held, so that no other part can take the address of one compared).
#[derive(Debug, Clone)]
struct MemoSignature {
    scalars: [u64; 7],
    bound: Arc<PairBound>,
    lattice: Option<Arc<Lattice>>,
    field: Option<Arc<super::ctg::CtgField>>,
}

/// A direct-mapped memo of [`PairHeuristic::estimate`] by the exact bits
/// of the state (robot centres), for one heuristic.
///
/// A robot's search at one move starts one step down the path of its
/// search at the last move (when the pair moved as planned, the root is
/// bit for bit a state that search generated), so most states it
/// evaluates were evaluated a move earlier: reading the field along its
/// paths costs far more than a lookup. The estimate is a function of the
/// state and of the heuristic's fields, so a hit returns exactly what the
/// reading would; every entry is dropped when a field changes (the
/// signature). A cloned heuristic starts with an empty memo; one memo is
/// never shared between threads (it is a `RefCell`).
#[derive(Debug)]
struct EstimateMemo {
    inner: std::cell::RefCell<MemoInner>,
}

#[derive(Debug)]
struct MemoInner {
    signature: Option<MemoSignature>,
    /// `(state bits, estimate)`; a slot whose state is NaN bits is empty.
    slots: Vec<([u64; 4], f64)>,
    /// The field's candidates by lattice cell, for the estimates missed
    /// (cleared with the slots: it belongs to the signature's field).
    along: super::ctg::AlongCache,
}

/// The bits of an empty slot (a NaN no robot centre has).
const EMPTY: [u64; 4] = [u64::MAX; 4];

impl Default for EstimateMemo {
    fn default() -> Self {
        EstimateMemo {
            inner: std::cell::RefCell::new(MemoInner {
                signature: None,
                slots: Vec::new(),
                along: Default::default(),
            }),
        }
    }
}

impl Clone for EstimateMemo {
    fn clone(&self) -> Self {
        EstimateMemo::default()
    }
}

impl MemoInner {
    /// The slot of `bits` (multiply-rotate hashing of the four words).
    #[inline]
    fn slot(bits: &[u64; 4]) -> usize {
        let mut h = 0u64;
        for &w in bits {
            h = (h.rotate_left(5) ^ w).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        }
        ((h ^ (h >> 29)) as usize) & (MEMO_SLOTS - 1)
    }
}

/// Whether two words are alike, compared inline (`==` on arrays calls
/// `memcmp`, which cost 2 % of a fig8 replay).
#[inline]
fn same_words<const N: usize>(a: &[u64; N], b: &[u64; N]) -> bool {
    a.iter().zip(b).fold(0, |d, (x, y)| d | (x ^ y)) == 0
}

/// Whether `a` and `b` are the same part (or both absent).
fn same_part<T>(a: &Option<Arc<T>>, b: &Option<Arc<T>>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => Arc::ptr_eq(a, b),
        _ => false,
    }
}

impl MemoInner {
    /// Drops every entry unless the memo was filled by `h` as it is.
    #[inline]
    fn check(&mut self, h: &PairHeuristic) {
        let scalars = h.scalars();
        let same = self.signature.as_ref().is_some_and(|g| {
            same_words(&g.scalars, &scalars)
                && Arc::ptr_eq(&g.bound, &h.bound)
                && same_part(&g.lattice, &h.lattice)
                && same_part(&g.field, &h.field)
        });
        if !same {
            self.signature = Some(MemoSignature {
                scalars,
                bound: h.bound.clone(),
                lattice: h.lattice.clone(),
                field: h.field.clone(),
            });
            self.slots.clear();
            self.slots.resize(MEMO_SLOTS, (EMPTY, 0.0));
            self.along.clear();
        }
    }
}

/// With a field, [`PairBound`] is consulted where the field is below this
/// many cells' time at the slower speed: near the goal, where the
/// interpolated field is least accurate and the bound nearly exact.
///
/// ```
/// assert_eq!(ladder::search::heuristic::FIELD_NEAR, 4.0);
/// ```
pub const FIELD_NEAR: f64 = 4.0;

impl PairHeuristic {
    /// Builds the heuristic for `pair` (with believed speeds).
    pub fn new(
        pair: &Pair,
        world: &World,
        goal: &PairState,
        tolerance: f64,
        region: &[Point],
        params: &HeuristicParams,
    ) -> Self {
        let bound = Arc::new(PairBound::new(
            pair,
            world,
            goal,
            tolerance,
            params.field_cell,
            region,
        ));
        let use_lattice = params.kind == HeuristicKind::Lattice;
        let use_field = matches!(params.kind, HeuristicKind::Field | HeuristicKind::Auto);
        let free = world.obstacles.is_empty() && world.bounds.is_none();
        let field_params = super::ctg::CtgParams {
            target_nodes: if free && params.kind == HeuristicKind::Auto {
                params.free_nodes
            } else {
                params.field.target_nodes
            },
            ..params.field
        };
        let field = match (use_field, region) {
            (true, [a, b, ..]) => Some(super::ctg::CtgField::shared(
                pair,
                world,
                goal,
                Some(&PairState::new(*a, *b)),
                &field_params,
            )),
            (true, _) => Some(super::ctg::CtgField::shared(
                pair,
                world,
                goal,
                None,
                &field_params,
            )),
            _ => None,
        };
        let lattice = use_lattice
            .then(|| Lattice::new(pair, world, goal, region, &params.lattice))
            .filter(|l| match region {
                [a, b, ..] => l.estimate(&PairState::new(*a, *b)).is_finite(),
                _ => true,
            })
            .map(Arc::new);
        let vmin = pair.robots[0].max_speed.min(pair.robots[1].max_speed);
        let field_near = field.as_ref().map_or(0.0, |f| FIELD_NEAR * f.cell() / vmin);
        PairHeuristic {
            bound,
            lattice,
            field,
            field_near,
            stretch_weight: params.stretch_weight,
            goal_distance: goal.distance(),
            along: params.along,
            speed_sum: 2.0 * vmin,
            tie_break: params.tie_break,
            rotation_gain: params.rotation_gain,
            memo: EstimateMemo::default(),
        }
    }

    /// The scalar fields [`Self::estimate_uncached`] reads, as bits.
    #[inline]
    fn scalars(&self) -> [u64; 7] {
        [
            u64::from(self.along),
            self.tie_break.to_bits(),
            self.rotation_gain.to_bits(),
            self.field_near.to_bits(),
            self.stretch_weight.to_bits(),
            self.goal_distance.to_bits(),
            self.speed_sum.to_bits(),
        ]
    }

    /// The estimate, computed (not memoized).
    #[cfg(test)]
    fn estimate_uncached(&self, s: &PairState) -> f64 {
        self.estimate_with(s, None)
    }

    /// [`Self::estimate_uncached`], the field read through `along` if given
    /// (the same value: [`super::ctg::CtgField::estimate_along_cached`]).
    fn estimate_with(&self, s: &PairState, along: Option<&mut super::ctg::AlongCache>) -> f64 {
        if let Some(f) = &self.field {
            // The field is the time of a rigid motion on the lattice, above
            // the admissible bound wherever interpolation is not what
            // decides: the bound (and its tie-break) is consulted only
            // within `FIELD_NEAR` cells' time of the goal.
            let h = if self.along {
                match along {
                    Some(cache) => f.estimate_along_cached(s, cache),
                    None => f.estimate_along(s),
                }
            } else {
                let d = (s.pos[1] - s.pos[0]).norm();
                f.estimate(s)
                    + self.stretch_weight * (d - self.goal_distance).abs() / self.speed_sum
            };
            if h > self.field_near {
                return h;
            }
            let parts = self.bound.parts(s);
            let h = h.max(parts.max());
            return if self.tie_break > 0.0 && h.is_finite() {
                h + self.tie_break * (parts.sum() - parts.max())
            } else {
                h
            };
        }
        let mut parts = self.bound.parts(s);
        parts.rotation *= self.rotation_gain;
        let mut h = parts.max();
        if let Some(l) = &self.lattice {
            h = h.max(l.estimate(s));
        }
        if self.tie_break > 0.0 && h.is_finite() {
            h += self.tie_break * (parts.sum() - parts.max());
        }
        h
    }
}

impl planners::Heuristic<PairState> for PairHeuristic {
    /// The estimate of `s` (memoized by the exact bits of `s`, see
    /// [`EstimateMemo`]: the same value as computing it).
    fn estimate(&self, s: &PairState) -> f64 {
        let bits = [
            s.pos[0].x.to_bits(),
            s.pos[0].y.to_bits(),
            s.pos[1].x.to_bits(),
            s.pos[1].y.to_bits(),
        ];
        let k = MemoInner::slot(&bits);
        let mut m = self.memo.inner.borrow_mut();
        m.check(self);
        let (b, h) = m.slots[k];
        if same_words(&b, &bits) && !same_words(&bits, &EMPTY) {
            return h;
        }
        let h = self.estimate_with(s, Some(&mut m.along));
        m.slots[k] = (bits, h);
        h
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::{Bounds, Obstacle};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A random workspace: a blocky map (its blocked cells merged into
    /// rectangles that share sides, as a Moving AI map becomes), and
    /// slanted hulls, with or without bounds.
    fn random_world(rng: &mut ChaCha8Rng) -> World {
        let (w, h) = (rng.random_range(5..40), rng.random_range(5..30));
        let rows: Vec<String> = (0..h)
            .map(|_| {
                (0..w)
                    .map(|_| {
                        if rng.random_range(0..4) == 0 {
                            '@'
                        } else {
                            '.'
                        }
                    })
                    .collect()
            })
            .collect();
        let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
        let grid = OccupancyGrid::from_rows(&refs).unwrap();
        let mut world = World::free();
        let c = 10.0;
        for (x0, x1, y0, y1) in crate::scenario::file::grid_rectangles(&grid) {
            let lo = Point::new(x0 as f64 * c, (h - y1) as f64 * c);
            let hi = Point::new(x1 as f64 * c, (h - y0) as f64 * c);
            world.obstacles.push(Obstacle::rectangle(lo, hi).unwrap());
        }
        for _ in 0..rng.random_range(0..6) {
            let m = Point::new(
                rng.random_range(0.0..w as f64 * c),
                rng.random_range(0.0..h as f64 * c),
            );
            let pts: Vec<Point> = (0..5)
                .map(|_| {
                    m + Vector::new(rng.random_range(-30.0..30.0), rng.random_range(-30.0..30.0))
                })
                .collect();
            world.obstacles.extend(Obstacle::convex_hull(&pts));
        }
        if rng.random_range(0..2) == 0 {
            world.bounds = Bounds::new(Point::origin(), Point::new(w as f64 * c, h as f64 * c));
        }
        world
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(64))]
        /// The screened rasterization blocks exactly the cells that a
        /// world query per cell blocks, for robots (radius 10, 3) and the
        /// midpoint (radius 0) at the default cell and others, including
        /// cells whose centre lies on the seam of two rectangles.
        #[test]
        fn screened_cells_equal_the_per_cell_query(seed in proptest::prelude::any::<u64>()) {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let world = random_world(&mut rng);
            let lo = Point::new(rng.random_range(-30.0..0.0), rng.random_range(-30.0..0.0));
            for (radius, cell) in [(10.0, 5.0), (0.0, 5.0), (3.0, 2.5), (10.0, 7.0)] {
                let size = ((450.0 / cell) as usize, (350.0 / cell) as usize);
                let screened = blocked_cells(&world, lo, cell, size, radius, true);
                let exact = blocked_cells(&world, lo, cell, size, radius, false);
                proptest::prop_assert_eq!(screened, exact, "radius {} cell {}", radius, cell);
            }
        }
    }

    /// The screen's values are the per-point query's up to rounding, inside
    /// obstacles, on their seams and around them alike.
    #[test]
    fn memoized_estimates_equal_the_computed_ones() {
        use planners::Heuristic;
        let inst = crate::scenario::file::named("fig8").unwrap().instance;
        let mut h = PairHeuristic::new(
            &inst.pair,
            &inst.world,
            &inst.goal,
            0.1,
            &inst.start.pos,
            &HeuristicParams::default(),
        );
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        let states: Vec<PairState> = (0..3_000)
            .map(|_| {
                let m = Point::new(rng.random_range(0.0..700.0), rng.random_range(0.0..500.0));
                let t: f64 = rng.random_range(-4.0..4.0);
                let u = Vector::new(t.cos(), t.sin()) * rng.random_range(45.0..55.0);
                PairState::new(m - u, m + u)
            })
            .collect();
        let check = |h: &PairHeuristic| {
            // Twice each (the second reads the memo), and the memo's
            // collisions replace entries.
            for _ in 0..2 {
                for s in &states {
                    let (a, b) = (h.estimate(s), h.estimate_uncached(s));
                    assert_eq!(a.to_bits(), b.to_bits(), "{s:?}");
                }
            }
        };
        check(&h);
        // The fields are public: a change of any drops what was memoized.
        h.along = false;
        check(&h);
        h.stretch_weight = 3.0;
        check(&h);
        h.field = None;
        check(&h);
        check(&h.clone());
    }

    #[test]
    fn cell_clearances_equal_the_world_query() {
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let mut worst: f64 = 0.0;
        for _ in 0..20 {
            let world = random_world(&mut rng);
            let (lo, cell, (w, h), cap) = (Point::new(-12.5, -7.5), 2.5, (160, 120), 15.0);
            let screen = super::super::clearance::cell_clearances(&world, lo, cell, w, h, cap);
            for (k, s) in screen.iter().enumerate() {
                let p = Point::new(
                    lo.x + ((k % w) as f64 + 0.5) * cell,
                    lo.y + ((k / w) as f64 + 0.5) * cell,
                );
                worst = worst.max((s - clearance(&world, p, cap)).abs());
            }
        }
        assert!(worst < 1e-9, "largest difference {worst}");
    }
}
