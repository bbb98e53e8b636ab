//! The cost-to-go study: runs search configurations on the shipped scenes,
//! the corridor lengths and seeded calibration scenes, and prints one table.
//!
//! ```text
//! cargo run --release --example ctg_study -- [--scenes LIST] [--variants LIST] [--threads N] [--anatomy] [--repeat N]
//! ```
//!
//! - `LIST` of scenes, comma-separated: a built-in name (`fig8`, ...), a
//!   scenario file, `corridor-L`, `cal-N` (calibration scene of seed N), or
//!   the groups `shipped`, `corridors` (400..530 step 10), `cal` (seeds
//!   1..=16), `tune` (the calibration set: fig8, fig8-rotate, both den312d
//!   scenes, the corridors and `cal`), `unseen`, `unseen2`, `unseen3` and `unseen4` (30 seeded
//!   scenes each, never used to tune: rooms, bends and doors, seeds
//!   101..=130, 201..=230, 301..=330 and 401..=430), `unseen5` (30 seeded
//!   scenes of kinds the four others do not have: clutter of rotated
//!   rectangles, triangles and convex polygons, zig-zag corridors of 2 or 3
//!   bends, a chamber closed by slots 0.6..1.1 l wide; ladders 40..160,
//!   speeds (1, 3), (3, 1), (0.5, 1), (1, 1), goals turned 90..180 degrees;
//!   seeds 501..=530, step limit 12000); `rand-N` is one of the seeded
//!   scenes (default: `shipped,corridors`).
//! - `--write DIR` also writes the `rand-N` scenes as scenario files into
//!   `DIR` (for `peers/ompl/run.py`).
//! - `LIST` of variants: `default` (the default configuration), `old` (the
//!   configuration before the cost-to-go: the coarse lattice, no descent
//!   actions), or `default` with overrides joined by `+`, e.g.
//!   `default+budget=32+cell=8` (keys: `budget`, `cell`, `nodes` (the field's
//!   target nodes), `maxcell`, `reps`, `dirs`, `da`, `anyangle`, `seg`
//!   (any-angle segment cap), `along` (read the field along its paths),
//!   `descent`, `pursuit`, `track`, `fast`, `escape`, `hold` (steps read at the
//!   nodes after a stall), `tries` (failed escapes in a row before escapes
//!   stop), `kind`, `planner`,
//!   `gain`, `stretch`, `tie`). `lattice` is the default before the
//!   any-angle field: `default+anyangle=false+along=false`.
//! - `--threads N`: runs in parallel (default: 0, rayon's choice); the
//!   figures other than times do not depend on it.
//! - Environment: `CTG_INSTRUMENT=variant` measures the `/ctg` and `stall%`
//!   columns with the variant's own field instead of the default field.
//! - `--anatomy` prints, per run, where the steps above the field's start
//!   value went (see `docs/search.md`).
//! - `--repeat N` runs each job N times (the runs are deterministic) and
//!   reports for each move the least of its N wall times, and the least
//!   preparation: on a shared machine this removes the interruptions by
//!   other processes from the quantiles (default: 1).
//!
//! Columns: finish time; `lower`, `/lower`: the admissible
//! `PairLowerBound` at the start (docs/lower-bound.md) and the finish over
//! it; `bound`, `/bound`: the older admissible `PairBound` at the start; `/ctg`: over the cost-to-go field's value at the start (the
//! rigid ladder's optimum on the lattice, the best estimate of the optimum
//! available); `stall%`: share of stalled steps, those around which the
//! field progresses by less than a quarter of a unit of time per step over
//! a window of 8 steps; `prep`: the larger robot's
//! preparation (ms, wall); per-move planning time median and p99 over both
//! robots (ms, wall); `cpuprep`: the preparation's CPU time (ms, the
//! thread's CPU clock, Linux); `cpumean`: the mean CPU time of a move (ms);
//! expansions per move.

use ladder::model::{Pair, PairState, Point, Robot};
use ladder::policy::{Observation, PlanningStats, Policy};
use ladder::scenario::file;
use ladder::search::ctg::{CtgField, CtgParams};
use ladder::search::{
    HeuristicKind, PairAction, PairBound, PlannerKind, SearchConfig, SearchPolicy,
};
use ladder::sim::{Instance, SimConfig, simulate};
use ladder::world::{Bounds, Obstacle, World};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::sync::{Arc, Mutex};

struct Scene {
    name: String,
    instance: Instance,
    step_limit: u64,
}

fn shipped() -> Vec<String> {
    [
        "fig8",
        "fig8-rotate",
        "den312d-room",
        "den312d-passage",
        "corridor-460",
        "fig3-L200",
        "fig3-L400",
        "fig4-L200",
        "fig4-L400",
        "fig6",
    ]
    .map(String::from)
    .to_vec()
}

/// A seeded calibration scene: a room with random rectangles and circles, a
/// ladder of length 40..200, speeds from (1,1), (1,2), (2,1), (1,0.5); start
/// on the left, goal on the right, both free and connected.
fn calibration(seed: u64) -> Scene {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let speeds = [(1.0, 1.0), (1.0, 2.0), (2.0, 1.0), (1.0, 0.5)][(seed % 4) as usize];
    loop {
        let l = [40.0, 60.0, 80.0, 100.0, 120.0, 150.0, 200.0][rng.random_range(0..7)];
        let w = 600.0 + (l - 40.0) * 1.5;
        let h = 400.0 + (l - 40.0);
        let bounds = Bounds::new(Point::new(0.0, 0.0), Point::new(w, h)).expect("bounds");
        let mut world = World::bounded(bounds);
        let count = rng.random_range(4..12);
        for _ in 0..count {
            let c = Point::new(
                rng.random_range(0.2 * w..0.8 * w),
                rng.random_range(0.05 * h..0.95 * h),
            );
            if rng.random_bool(0.5) {
                let sx = rng.random_range(10.0..70.0);
                let sy = rng.random_range(10.0..70.0);
                world.obstacles.push(
                    Obstacle::rectangle(
                        c - ladder::model::Vector::new(sx, sy) / 2.0,
                        c + ladder::model::Vector::new(sx, sy) / 2.0,
                    )
                    .expect("rect"),
                );
            } else {
                let r = rng.random_range(8.0..35.0);
                let pts: Vec<Point> = (0..24)
                    .map(|i| {
                        let a = std::f64::consts::TAU * i as f64 / 24.0;
                        Point::new(c.x + r * a.cos(), c.y + r * a.sin())
                    })
                    .collect();
                world
                    .obstacles
                    .push(Obstacle::convex_hull(&pts).expect("circle"));
            }
        }
        let pair = Pair {
            robots: [
                Robot {
                    radius: 10.0,
                    max_speed: speeds.0,
                },
                Robot {
                    radius: 10.0,
                    max_speed: speeds.1,
                },
            ],
            ladder_length: l,
        };
        let mut pose = |x0: f64, x1: f64| -> Option<PairState> {
            for _ in 0..200 {
                let m = Point::new(
                    rng.random_range(x0..x1),
                    rng.random_range(0.15 * h..0.85 * h),
                );
                let a = rng.random_range(0.0..std::f64::consts::TAU);
                let u = ladder::model::Vector::new(a.cos(), a.sin()) * (l / 2.0);
                let s = PairState::new(m - u, m + u);
                if world.check_state(&pair, &s).is_none() {
                    return Some(s);
                }
            }
            None
        };
        let (Some(start), Some(goal)) = (pose(0.02 * w, 0.2 * w), pose(0.8 * w, 0.98 * w)) else {
            continue;
        };
        let instance = Instance {
            pair,
            world,
            start,
            goal,
        };
        if instance.validate().is_err() {
            continue;
        }
        let f = CtgField::shared(
            &pair,
            &instance.world,
            &goal,
            Some(&start),
            &CtgParams::default(),
        );
        if !f.estimate(&start).is_finite() {
            continue;
        }
        return Scene {
            name: format!("cal-{seed}"),
            instance,
            step_limit: 6000,
        };
    }
}

/// The first seed of the unseen set (`rand-N`): seeds 101 and up, apart
/// from the calibration seeds 1..=16.
const UNSEEN_FIRST: u64 = 101;
/// The first seed of the second unseen set (`unseen2`).
const UNSEEN2_FIRST: u64 = 201;
/// The first seed of the third unseen set (`unseen3`), drawn after the
/// partner-model change of issue 11's last round.
const UNSEEN3_FIRST: u64 = 301;
/// The first seed of the fourth unseen set (`unseen4`), drawn to measure
/// `angle_steps` 2 after `unseen3` had shown the jams it removes.
const UNSEEN4_FIRST: u64 = 401;
/// How many scenes the `unseen`, `unseen2`, `unseen3` and `unseen4` groups have.
const UNSEEN_COUNT: u64 = 30;

/// Clips the convex polygon `poly` to the half-plane `n . p <= c`
/// (Sutherland-Hodgman against one edge).
fn clip(poly: &[Point], n: ladder::model::Vector, c: f64) -> Vec<Point> {
    let inside = |p: &Point| n.dot(&p.coords) <= c;
    let mut out = Vec::new();
    for k in 0..poly.len() {
        let (p, q) = (poly[k], poly[(k + 1) % poly.len()]);
        if inside(&p) {
            out.push(p);
        }
        if inside(&p) != inside(&q) {
            let (dp, dq) = (n.dot(&p.coords) - c, n.dot(&q.coords) - c);
            out.push(p + (q - p) * (dp / (dp - dq)));
        }
    }
    out
}

/// A TOML point.
fn pt(p: Point) -> String {
    format!("[{:.3}, {:.3}]", p.x, p.y)
}

/// A seeded scene the search was never tuned on, as the text of a scenario
/// file (so OMPL's `peers/ompl/run.py` can read the same scene; `--write
/// DIR` writes it). Three kinds by `seed % 3`:
///
/// - 0, a room: 6..14 random rectangles (sides 15..90) in a room of
///   `700 + 2 l` by `450 + l`, ladder 40..200, start pose in the left sixth,
///   goal pose in the right sixth (random directions, both free);
/// - 1, a bend: a corridor of width 110..250 whose second leg turns by
///   30..150 degrees (to the right or, mirrored, to the left), the ladder
///   0.45..0.8 of the rod limit `2 (w - 2 r) / sin(turn / 2)` (at most 520),
///   start at the first leg's end along it, goal at the second's;
/// - 2, doors: a room of `800 + 2 l` by `max(400, 2 l + 120)` crossed by 1
///   wall (at 0.45 of the width) or 2 (at 0.3 and 0.6), each within 0.03 of
///   the width of that, of thickness 10..30 with a door 40..110 wide at a
///   random height, ladder 60..200, random start and goal poses left and right.
///
/// Speeds by `seed / 3 % 4`: (1, 1), (1, 1.5), (2, 1), (1, 0.5). Nothing is
/// filtered by any planner: a scene is redrawn only when a start or goal
/// pose is not free.
fn unseen_text(seed: u64) -> String {
    use std::f64::consts::PI;
    type V = ladder::model::Vector;
    let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    let speeds = [(1.0, 1.0), (1.0, 1.5), (2.0, 1.0), (1.0, 0.5)][(seed / 3 % 4) as usize];
    let r = 10.0;
    loop {
        let mut polys: Vec<Vec<Point>> = Vec::new();
        let (lo, hi, l, start, goal, kind);
        match seed % 3 {
            0 => {
                kind = "room";
                l = [40.0, 60.0, 80.0, 100.0, 120.0, 150.0, 200.0][rng.random_range(0..7)];
                let (w, h) = (700.0 + 2.0 * l, 450.0 + l);
                (lo, hi) = (Point::new(0.0, 0.0), Point::new(w, h));
                for _ in 0..rng.random_range(6..15) {
                    let c =
                        Point::new(rng.random_range(0.2 * w..0.8 * w), rng.random_range(0.0..h));
                    let s = V::new(rng.random_range(15.0..90.0), rng.random_range(15.0..90.0));
                    let (a, b) = (c - s / 2.0, c + s / 2.0);
                    let (a, b) = (Point::new(a.x, a.y.max(0.0)), Point::new(b.x, b.y.min(h)));
                    polys.push(vec![a, Point::new(b.x, a.y), b, Point::new(a.x, b.y)]);
                }
                let mut pose = |x0: f64, x1: f64| {
                    let m = Point::new(
                        rng.random_range(x0..x1),
                        rng.random_range(0.15 * h..0.85 * h),
                    );
                    let a = rng.random_range(0.0..2.0 * PI);
                    (m, a)
                };
                start = pose(0.03 * w, 1.0 / 6.0 * w);
                goal = pose(5.0 / 6.0 * w, 0.97 * w);
            }
            1 => {
                kind = "bend";
                let w: f64 = rng.random_range(110.0..250.0);
                let turn: f64 = rng.random_range(30.0..150.0f64).to_radians();
                let limit = 2.0 * (w - 2.0 * r) / (turn / 2.0).sin();
                l = (rng.random_range(0.45..0.8) * limit)
                    .clamp(60.0, 520.0)
                    .round();
                let leg = l + rng.random_range(150.0..400.0);
                // Leg 1 up along x in [0, w] from y = -leg to the corner
                // section y = 0; leg 2 from that section along d2 (the
                // turn to the right of straight up).
                let d2 = V::new(turn.sin(), turn.cos());
                let n2 = V::new(d2.y, -d2.x); // to the right of d2 (the inner side)
                // The section at the corner: the outer corner o (x = 0) and
                // the inner corner i (x = w) on the bisector's normal.
                // Leg 2's inner line passes through I = (w, 0) along d2,
                // its outer line w to the left of it.
                let i = Point::new(w, 0.0);
                // Outer corner: intersection of x = 0 and the line
                // i - w n2 + t d2.
                let base = i - n2 * w;
                let t = -base.x / d2.x;
                let o = base + d2 * t;
                // Both of leg 2's walls run to leg + w past I's section.
                let far = o + d2 * (leg + w - t);
                let far_i = i + d2 * (leg + w);
                let pts = [Point::new(0.0, -leg), Point::new(w, -leg), o, i, far, far_i];
                let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
                for p in pts {
                    (x0, y0, x1, y1) = (x0.min(p.x), y0.min(p.y), x1.max(p.x), y1.max(p.y));
                }
                (lo, hi) = (Point::new(x0, y0), Point::new(x1, y1));
                let bx = vec![lo, Point::new(hi.x, lo.y), hi, Point::new(lo.x, hi.y)];
                // The bisector through o and i splits leg 1's side from leg 2's.
                let bis = i - o;
                let nb = V::new(-bis.y, bis.x);
                let nb = if nb.dot(&(Point::new(w / 2.0, -1.0) - o)) > 0.0 {
                    -nb
                } else {
                    nb
                };
                // nb . (p - o) <= 0 on leg 1's side.
                let side1 = |p: Vec<Point>| clip(&p, nb, nb.dot(&o.coords));
                let side2 = |p: Vec<Point>| clip(&p, -nb, -nb.dot(&o.coords));
                // Leg 1's walls: x <= 0 and x >= w on its side.
                polys.push(side1(clip(&bx, V::new(1.0, 0.0), 0.0)));
                polys.push(side1(clip(&bx, V::new(-1.0, 0.0), -w)));
                // Leg 2's walls: beyond the inner line (n2 . (p - i) >= 0)
                // and beyond the outer line (n2 . (p - o) <= 0, with o on it).
                polys.push(side2(clip(&bx, -n2, -n2.dot(&i.coords))));
                polys.push(side2(clip(&bx, n2, n2.dot(&o.coords))));
                let a1 = PI / 2.0;
                start = (Point::new(w / 2.0, -leg + l / 2.0 + r + 15.0), a1);
                let mid2 = i - n2 * (w / 2.0) + d2 * (leg - l / 2.0 - r - 15.0);
                goal = (mid2, d2.y.atan2(d2.x));
            }
            _ => {
                kind = "doors";
                l = [60.0, 80.0, 100.0, 120.0, 150.0, 200.0][rng.random_range(0..6)];
                let (w, h) = (800.0 + 2.0 * l, (2.0 * l + 120.0).max(400.0));
                (lo, hi) = (Point::new(0.0, 0.0), Point::new(w, h));
                let walls = rng.random_range(1..3);
                for k in 0..walls {
                    let x0 = if walls == 1 {
                        0.45
                    } else {
                        0.3 + 0.3 * k as f64
                    };
                    let x = w * (x0 + rng.random_range(-0.03..0.03));
                    let th = rng.random_range(10.0..30.0);
                    let g = rng.random_range(40.0..110.0);
                    let y = rng.random_range(0.05 * h..0.95 * h - g);
                    let rect = |y0: f64, y1: f64| {
                        vec![
                            Point::new(x, y0),
                            Point::new(x + th, y0),
                            Point::new(x + th, y1),
                            Point::new(x, y1),
                        ]
                    };
                    if y > 1.0 {
                        polys.push(rect(0.0, y));
                    }
                    polys.push(rect(y + g, h));
                }
                let mut pose = |x0: f64, x1: f64| {
                    let m =
                        Point::new(rng.random_range(x0..x1), rng.random_range(0.2 * h..0.8 * h));
                    (m, rng.random_range(0.0..2.0 * PI))
                };
                start = pose(0.05 * w, 0.2 * w);
                goal = pose(0.8 * w, 0.95 * w);
            }
        }
        // Mirror the bends half of the time (a turn to the left).
        let mirror = kind == "bend" && rng.random_bool(0.5);
        let fx = |p: Point| {
            if mirror {
                Point::new(lo.x + hi.x - p.x, p.y)
            } else {
                p
            }
        };
        let ends = |(m, a): (Point, f64)| {
            let u = V::new(a.cos(), a.sin()) * (l / 2.0);
            [fx(m - u), fx(m + u)]
        };
        let polys: Vec<Vec<Point>> = polys
            .iter()
            .map(|p| p.iter().map(|&q| fx(round3(q))).collect())
            .collect();
        let t = scene_text(&SceneText {
            generator: "unseen_text",
            seed,
            kind,
            l,
            bounds: (lo, hi),
            polys: &polys,
            radius: r,
            speeds,
            start: ends(start),
            goal: ends(goal),
            step_limit: 8000,
        });
        // Redraw when a pose is not free (or the file does not validate).
        if poses_free(&t) {
            return t;
        }
    }
}

/// `p` with both coordinates rounded to 0.001 (the files' precision).
fn round3(p: Point) -> Point {
    Point::new(
        (p.x * 1000.0).round() / 1000.0,
        (p.y * 1000.0).round() / 1000.0,
    )
}

/// What [`scene_text`] writes into a generated scenario file.
struct SceneText<'a> {
    /// The generating function's name, for the file's first line.
    generator: &'a str,
    seed: u64,
    kind: &'a str,
    l: f64,
    bounds: (Point, Point),
    /// The obstacles (each written as its convex hull; one without area
    /// is left out).
    polys: &'a [Vec<Point>],
    radius: f64,
    speeds: (f64, f64),
    start: [Point; 2],
    goal: [Point; 2],
    step_limit: u64,
}

/// The text of a generated scenario file `rand-{seed}`.
fn scene_text(s: &SceneText<'_>) -> String {
    use std::fmt::Write;
    let (seed, kind, l) = (s.seed, s.kind, s.l);
    let mut t = String::new();
    let _ = writeln!(
        t,
        "# Generated by examples/ctg_study.rs (`{}({seed})`): a {kind}; never used to tune.",
        s.generator
    );
    let _ = writeln!(t, "name = \"rand-{seed}\"");
    let _ = writeln!(
        t,
        "description = \"Seeded unseen scene {seed}: a {kind}, ladder {l}\""
    );
    let _ = writeln!(t, "ladder = {l:.1}\n\n[workspace]");
    let _ = writeln!(
        t,
        "bounds = {{ min = {}, max = {} }}\nobstacles = [",
        pt(s.bounds.0),
        pt(s.bounds.1)
    );
    for p in s.polys {
        let Some(o) = Obstacle::convex_hull(p) else {
            continue;
        };
        let v: Vec<String> = o.vertices().iter().map(|&q| pt(q)).collect();
        let _ = writeln!(t, "    {{ polygon = [{}] }},", v.join(", "));
    }
    let r = s.radius;
    let _ = writeln!(t, "]\n\n[robots]");
    let _ = writeln!(
        t,
        "a = {{ radius = {r:.1}, max_speed = {:.1} }}",
        s.speeds.0
    );
    let _ = writeln!(
        t,
        "b = {{ radius = {r:.1}, max_speed = {:.1} }}",
        s.speeds.1
    );
    let _ = writeln!(
        t,
        "\n[start]\na = {}\nb = {}",
        pt(s.start[0]),
        pt(s.start[1])
    );
    let _ = writeln!(t, "\n[goal]\na = {}\nb = {}", pt(s.goal[0]), pt(s.goal[1]));
    let _ = writeln!(
        t,
        "\n[run]\npolicy = \"lss-lrta:budget=16\"\nstep_limit = {}",
        s.step_limit
    );
    t
}

/// Whether the scenario text parses and its start and goal poses are free.
fn poses_free(t: &str) -> bool {
    file::parse_scenario(t, std::path::Path::new("rand.toml")).is_ok_and(|sc| {
        let i = &sc.instance;
        i.world.check_state(&i.pair, &i.start).is_none()
            && i.world.check_state(&i.pair, &i.goal).is_none()
    })
}

/// The first seed of the fifth unseen set (`unseen5`), of new kinds
/// ([`unseen5_text`]).
const UNSEEN5_FIRST: u64 = 501;

/// The rotation of `v` by `a` radians.
fn rot(v: ladder::model::Vector, a: f64) -> ladder::model::Vector {
    ladder::model::Vector::new(a.cos() * v.x - a.sin() * v.y, a.sin() * v.x + a.cos() * v.y)
}

/// The distance between the segments `a0 a1` and `b0 b1` (0 when they cross).
fn segment_distance(a0: Point, a1: Point, b0: Point, b1: Point) -> f64 {
    let cross = |o: Point, p: Point, q: Point| (p - o).perp(&(q - o));
    let (d1, d2) = (cross(b0, b1, a0), cross(b0, b1, a1));
    let (d3, d4) = (cross(a0, a1, b0), cross(a0, a1, b1));
    if d1 * d2 < 0.0 && d3 * d4 < 0.0 {
        return 0.0;
    }
    let to_seg = |p: Point, s0: Point, s1: Point| {
        let d = s1 - s0;
        let t = ((p - s0).dot(&d) / d.norm_squared()).clamp(0.0, 1.0);
        (p - (s0 + d * t)).norm()
    };
    to_seg(a0, b0, b1)
        .min(to_seg(a1, b0, b1))
        .min(to_seg(b0, a0, a1))
        .min(to_seg(b1, a0, a1))
}

/// A seeded scene of a kind that none of [`unseen_text`]'s sets has (the
/// fifth unseen set, `unseen5`, seeds 501..=530), as the text of a scenario
/// file. The ladder is 40..160 long in every kind, three kinds by
/// `seed % 3`:
///
/// - 0, clutter: a room of `700 + 2 l` by `450 + l` with 8..20 obstacles
///   that are not axis-aligned: rectangles (sides 15..90) at a random angle,
///   triangles (corners 20..60 from their centre) and convex polygons (the
///   hull of 5..8 points 10..55 from their centre); start pose in the left
///   sixth, goal pose in the right sixth turned 90..180 degrees (either way)
///   from the start's direction;
/// - 1, zig-zag: a corridor with 2 or 3 bends turning by 25..115 degrees,
///   alternately left and right, walls 20..40 thick, closed at both ends;
///   its width puts the ladder at 0.45..0.85 of the tightest bend's rod limit
///   `2 (w - 2 r) / sin(turn / 2)` (width at least `2 r + 25`); each leg long
///   enough for the ladder to straighten between bends, and a draw whose
///   legs come closer than the corridor's width plus its walls is repeated;
///   start at the first leg's end along it, goal at the last's;
/// - 2, slot: a chamber 1.1..1.5 times the pair's length `l + 2 r` wide
///   and 1.5..2.2 times it high (room to turn in place, not much more),
///   closed on the right by a
///   wall 10..40 thick with a slot `max(0.6..1.1 l, 2 r + 15)` wide, then a
///   room `1.5..3 (l + 2 r) + 200` long, crossed half of the time by a
///   second wall with a slot of the same range; start near the chamber's
///   centre in a random direction, goal in the room's last fifth turned
///   90..180 degrees from it.
///
/// Speeds by `seed / 3 % 4`: (1, 3), (3, 1), (0.5, 1), (1, 1). Step limit
/// 12000 (the slowest pair moves half a unit per step). Nothing is filtered
/// by any planner: a scene is redrawn only when a start or goal pose is not
/// free (and a zig-zag when its legs come too close).
fn unseen5_text(seed: u64) -> String {
    use std::f64::consts::PI;
    type V = ladder::model::Vector;
    let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ 0x5);
    let speeds = [(1.0, 3.0), (3.0, 1.0), (0.5, 1.0), (1.0, 1.0)][(seed / 3 % 4) as usize];
    let r = 10.0;
    loop {
        let mut polys: Vec<Vec<Point>> = Vec::new();
        let l: f64 = rng.random_range(40.0..160.0f64).round();
        let (lo, hi, start, goal, kind): (Point, Point, (Point, f64), (Point, f64), &str);
        match seed % 3 {
            0 => {
                kind = "clutter";
                let (w, h) = (700.0 + 2.0 * l, 450.0 + l);
                (lo, hi) = (Point::new(0.0, 0.0), Point::new(w, h));
                for _ in 0..rng.random_range(8..21) {
                    let c =
                        Point::new(rng.random_range(0.2 * w..0.8 * w), rng.random_range(0.0..h));
                    let pts: Vec<Point> = match rng.random_range(0..3) {
                        0 => {
                            let s =
                                V::new(rng.random_range(15.0..90.0), rng.random_range(15.0..90.0));
                            let a = rng.random_range(0.0..PI);
                            [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                                .map(|(x, y)| c + rot(V::new(x * s.x, y * s.y) / 2.0, a))
                                .to_vec()
                        }
                        k => {
                            let (n, r0, r1) = if k == 1 {
                                (3, 20.0, 60.0)
                            } else {
                                (rng.random_range(5..9), 10.0, 55.0)
                            };
                            (0..n)
                                .map(|_| {
                                    let a = rng.random_range(0.0..2.0 * PI);
                                    c + V::new(a.cos(), a.sin()) * rng.random_range(r0..r1)
                                })
                                .collect()
                        }
                    };
                    // Inside the room: clipped to 0 <= y <= h.
                    let pts = clip(&clip(&pts, V::new(0.0, -1.0), 0.0), V::new(0.0, 1.0), h);
                    if pts.len() >= 3 {
                        polys.push(pts);
                    }
                }
                let mut pose = |x0: f64, x1: f64| {
                    Point::new(
                        rng.random_range(x0..x1),
                        rng.random_range(0.15 * h..0.85 * h),
                    )
                };
                let (m0, m1) = (pose(0.03 * w, w / 6.0), pose(5.0 / 6.0 * w, 0.97 * w));
                let a = rng.random_range(0.0..2.0 * PI);
                start = (m0, a);
                goal = (m1, turned(&mut rng, a));
            }
            1 => {
                kind = "zig-zag";
                let bends = rng.random_range(2..4);
                let first = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
                let turns: Vec<f64> = (0..bends)
                    .map(|k| {
                        let sign = if k % 2 == 0 { first } else { -first };
                        sign * rng.random_range(25.0..115.0f64).to_radians()
                    })
                    .collect();
                let sharpest = turns.iter().map(|t| t.abs()).fold(0.0, f64::max);
                let frac = rng.random_range(0.45..0.85);
                let w = (2.0 * r + l * (sharpest / 2.0).sin() / (2.0 * frac)).max(2.0 * r + 25.0);
                let th = rng.random_range(20.0..40.0);
                // Headings, centred on the x axis.
                let mut cum = vec![0.0];
                for t in &turns {
                    cum.push(cum.last().unwrap() + t);
                }
                let (cmin, cmax) = cum
                    .iter()
                    .fold((f64::MAX, f64::MIN), |(a, b), &c| (a.min(c), b.max(c)));
                let heads: Vec<f64> = cum.iter().map(|c| c - (cmin + cmax) / 2.0).collect();
                let dirs: Vec<V> = heads.iter().map(|a| V::new(a.cos(), a.sin())).collect();
                // How far the walls' miter points reach along the legs at
                // each bend (the outer line's).
                let reach: Vec<f64> = turns
                    .iter()
                    .map(|t| (w / 2.0 + th) * (t.abs() / 2.0).tan())
                    .collect();
                let end = l / 2.0 + r + 30.0;
                let legs: Vec<f64> = (0..=bends)
                    .map(|k| {
                        let before = if k == 0 { end } else { reach[k - 1] };
                        let after = if k == bends { end } else { reach[k] };
                        let inner = if k == 0 || k == bends { 0.0 } else { l + 40.0 };
                        before + after + inner + rng.random_range(50.0..250.0)
                    })
                    .collect();
                let mut joints = vec![Point::new(0.0, 0.0)];
                for (d, len) in dirs.iter().zip(&legs) {
                    joints.push(joints.last().unwrap() + d * *len);
                }
                let normal = |d: &V| V::new(-d.y, d.x);
                // The point at offset `o` (along the left normal) at joint `j`.
                let at = |j: usize, o: f64| {
                    if j == 0 {
                        joints[0] + normal(&dirs[0]) * o
                    } else if j == bends + 1 {
                        joints[j] + normal(&dirs[bends]) * o
                    } else {
                        let (n0, n1) = (normal(&dirs[j - 1]), normal(&dirs[j]));
                        joints[j] + (n0 + n1) * (o / (1.0 + dirs[j - 1].dot(&dirs[j])))
                    }
                };
                for k in 0..=bends {
                    for side in [1.0, -1.0] {
                        let (o1, o2) = (side * w / 2.0, side * (w / 2.0 + th));
                        polys.push(vec![at(k, o1), at(k + 1, o1), at(k + 1, o2), at(k, o2)]);
                    }
                }
                // The end caps.
                let o = w / 2.0 + th;
                let (n0, nn) = (normal(&dirs[0]), normal(&dirs[bends]));
                let (p0, pn) = (joints[0], joints[bends + 1]);
                let (d0, dn) = (dirs[0], dirs[bends]);
                polys.push(vec![
                    p0 + n0 * o,
                    p0 - n0 * o,
                    p0 - n0 * o - d0 * th,
                    p0 + n0 * o - d0 * th,
                ]);
                polys.push(vec![
                    pn + nn * o,
                    pn - nn * o,
                    pn - nn * o + dn * th,
                    pn + nn * o + dn * th,
                ]);
                // Legs that are not neighbours must stay apart by more than
                // the corridor and its walls.
                let close = (0..=bends).any(|a| {
                    (a + 2..=bends).any(|b| {
                        segment_distance(joints[a], joints[a + 1], joints[b], joints[b + 1])
                            < 2.0 * (w + 2.0 * th)
                    })
                });
                if close {
                    continue;
                }
                let (mut x0, mut y0, mut x1, mut y1) = (f64::MAX, f64::MAX, f64::MIN, f64::MIN);
                for p in polys.iter().flatten() {
                    (x0, y0, x1, y1) = (x0.min(p.x), y0.min(p.y), x1.max(p.x), y1.max(p.y));
                }
                (lo, hi) = (
                    Point::new(x0.floor(), y0.floor()),
                    Point::new(x1.ceil(), y1.ceil()),
                );
                start = (p0 + d0 * end, heads[0]);
                goal = (pn - dn * end, heads[bends]);
            }
            _ => {
                kind = "slot";
                let d = l + 2.0 * r;
                let (cw, h) = (
                    rng.random_range(1.1..1.5) * d,
                    rng.random_range(1.5..2.2) * d,
                );
                let room = rng.random_range(1.5..3.0) * d + 200.0;
                let walls = if rng.random_bool(0.5) { 2 } else { 1 };
                let mut x = cw;
                let mut first_end = cw;
                for k in 0..walls {
                    let th = rng.random_range(10.0..40.0);
                    let g = (rng.random_range(0.6..1.1) * l)
                        .max(2.0 * r + 15.0)
                        .min(h - 10.0);
                    let y = rng.random_range(0.0..h - g);
                    let rect = |y0: f64, y1: f64| {
                        vec![
                            Point::new(x, y0),
                            Point::new(x + th, y0),
                            Point::new(x + th, y1),
                            Point::new(x, y1),
                        ]
                    };
                    if y > 1.0 {
                        polys.push(rect(0.0, y));
                    }
                    if y + g < h - 1.0 {
                        polys.push(rect(y + g, h));
                    }
                    if k == 0 {
                        first_end = x + th;
                        x = first_end + room * rng.random_range(0.35..0.55);
                    }
                }
                let w = first_end + room;
                (lo, hi) = (Point::new(0.0, 0.0), Point::new(w, h));
                let jitter = 0.05 * d;
                let m0 = Point::new(
                    cw / 2.0 + rng.random_range(-jitter..jitter),
                    h / 2.0 + rng.random_range(-jitter..jitter),
                );
                let a = rng.random_range(0.0..2.0 * PI);
                let m1 = Point::new(
                    rng.random_range(0.8 * w..0.95 * w),
                    rng.random_range(0.2 * h..0.8 * h),
                );
                start = (m0, a);
                goal = (m1, turned(&mut rng, a));
            }
        }
        let ends = |(m, a): (Point, f64)| {
            let u = V::new(a.cos(), a.sin()) * (l / 2.0);
            [round3(m - u), round3(m + u)]
        };
        let polys: Vec<Vec<Point>> = polys
            .iter()
            .map(|p| p.iter().map(|&q| round3(q)).collect())
            .collect();
        let t = scene_text(&SceneText {
            generator: "unseen5_text",
            seed,
            kind,
            l,
            bounds: (lo, hi),
            polys: &polys,
            radius: r,
            speeds,
            start: ends(start),
            goal: ends(goal),
            step_limit: 12000,
        });
        if poses_free(&t) {
            return t;
        }
    }
}

/// A direction turned 90..180 degrees, either way, from `a` (radians).
fn turned(rng: &mut ChaCha8Rng, a: f64) -> f64 {
    let t = rng.random_range(90.0..180.0f64).to_radians();
    if rng.random_bool(0.5) { a + t } else { a - t }
}

/// The `unseen5` scene of `seed`, parsed from [`unseen5_text`] (with the
/// file's step limit).
fn unseen5(seed: u64) -> Scene {
    let text = unseen5_text(seed);
    let s = file::parse_scenario(&text, std::path::Path::new(&format!("rand-{seed}.toml")))
        .expect("a generated scene parses");
    Scene {
        name: s.name,
        instance: s.instance,
        step_limit: s.run.step_limit.unwrap_or(12000),
    }
}

/// The generated text of `rand-N`: [`unseen5_text`] for seeds 501..=530,
/// [`unseen_text`] otherwise.
fn rand_text(seed: u64) -> String {
    if (UNSEEN5_FIRST..UNSEEN5_FIRST + UNSEEN_COUNT).contains(&seed) {
        unseen5_text(seed)
    } else {
        unseen_text(seed)
    }
}

/// The unseen scene of `seed`, parsed from [`unseen_text`].
fn unseen(seed: u64) -> Scene {
    let text = unseen_text(seed);
    let s = file::parse_scenario(&text, std::path::Path::new(&format!("rand-{seed}.toml")))
        .expect("a generated scene parses");
    Scene {
        name: s.name,
        instance: s.instance,
        step_limit: 8000,
    }
}

fn scene(name: &str) -> Vec<Scene> {
    match name {
        "shipped" => shipped().iter().flat_map(|n| scene(n)).collect(),
        "corridors" => (400..=530)
            .step_by(10)
            .flat_map(|l| scene(&format!("corridor-{l}")))
            .collect(),
        "cal" => (1..=16).map(calibration).collect(),
        "unseen" => (UNSEEN_FIRST..UNSEEN_FIRST + UNSEEN_COUNT)
            .map(unseen)
            .collect(),
        // A second unseen set, drawn after the first had been used to find
        // a fault (docs/search.md): seeds 201..=230.
        "unseen2" => (UNSEEN2_FIRST..UNSEEN2_FIRST + UNSEEN_COUNT)
            .map(unseen)
            .collect(),
        // A third, drawn for the last round of issue 11: seeds 301..=330.
        "unseen3" => (UNSEEN3_FIRST..UNSEEN3_FIRST + UNSEEN_COUNT)
            .map(unseen)
            .collect(),
        // A fourth, drawn after `unseen3` had been used to find a fault:
        // seeds 401..=430.
        "unseen4" => (UNSEEN4_FIRST..UNSEEN4_FIRST + UNSEEN_COUNT)
            .map(unseen)
            .collect(),
        // A fifth, of kinds the four before have not (`unseen5_text`):
        // seeds 501..=530.
        "unseen5" => (UNSEEN5_FIRST..UNSEEN5_FIRST + UNSEEN_COUNT)
            .map(unseen5)
            .collect(),
        _ if name.starts_with("rand-") => {
            let seed = name[5..].parse().expect("rand-N: N a seed");
            if (UNSEEN5_FIRST..UNSEEN5_FIRST + UNSEEN_COUNT).contains(&seed) {
                vec![unseen5(seed)]
            } else {
                vec![unseen(seed)]
            }
        }
        "tune" => [
            "fig8",
            "fig8-rotate",
            "den312d-room",
            "den312d-passage",
            "corridors",
            "cal",
        ]
        .iter()
        .flat_map(|n| scene(n))
        .collect(),
        _ if name.starts_with("cal-") => {
            vec![calibration(name[4..].parse().expect("cal-N: N a seed"))]
        }
        _ => {
            let s = file::resolve(name).unwrap_or_else(|e| panic!("{name}: {e}"));
            let limit = if name.starts_with("corridor") {
                6000
            } else {
                s.run.step_limit.unwrap_or(3000).max(3000)
            };
            vec![Scene {
                name: s.name,
                instance: s.instance,
                step_limit: limit,
            }]
        }
    }
}

fn variant(spec: &str) -> SearchConfig {
    let mut parts = spec.split('+');
    let base = parts.next().unwrap_or("default");
    let mut c = SearchConfig::default();
    match base {
        "default" => {}
        "old" => {
            c.heuristic.kind = HeuristicKind::Lattice;
            c.model.actions.descent = false;
        }
        "lattice" => {
            c.heuristic.field.any_angle = false;
            c.heuristic.along = false;
        }
        _ => panic!("variant `{base}`: expected default, old or lattice"),
    }
    for kv in parts {
        let (k, v) = kv
            .split_once('=')
            .unwrap_or_else(|| panic!("override `{kv}`: expected KEY=VALUE"));
        match k {
            "budget" => c.set_budget(v.parse().expect("budget")),
            "cell" => c.heuristic.field.cell = Some(v.parse().expect("cell")),
            "nodes" => c.heuristic.field.target_nodes = v.parse().expect("nodes"),
            "maxcell" => c.heuristic.field.max_cell = v.parse().expect("maxcell"),
            "reps" => c.heuristic.field.representatives = v.parse().expect("reps"),
            "dirs" => c.heuristic.field.directions = v.parse().expect("dirs"),
            "da" => c.heuristic.field.angle_steps = v.parse().expect("da"),
            "anyangle" => c.heuristic.field.any_angle = v.parse().expect("anyangle"),
            "seg" => c.heuristic.field.max_segment = v.parse().expect("seg"),
            "descent" => c.model.actions.descent = v.parse().expect("descent"),
            "fast" => c.model.fast_accept = v.parse().expect("fast"),
            "pursuit" => c.model.actions.pursuit = v.parse().expect("pursuit"),
            "track" => c.model.actions.track = v.parse().expect("track"),
            "along" => c.heuristic.along = v.parse().expect("along"),
            "gain" => c.heuristic.rotation_gain = v.parse().expect("gain"),
            "stretch" => c.heuristic.stretch_weight = v.parse().expect("stretch"),
            "tie" => c.heuristic.tie_break = v.parse().expect("tie"),
            "escape" => c.stall.escape = v.parse().expect("escape"),
            "hold" => c.stall.plain_hold = v.parse().expect("hold"),
            "tries" => c.stall.tries = v.parse().expect("tries"),
            "kind" => {
                c.heuristic.kind = match v {
                    "field" => HeuristicKind::Field,
                    "lattice" => HeuristicKind::Lattice,
                    "admissible" => HeuristicKind::Admissible,
                    "auto" => HeuristicKind::Auto,
                    _ => panic!("kind {v}"),
                }
            }
            "planner" => c.planner = PlannerKind::parse(v).expect("planner"),
            _ => panic!("override key `{k}`"),
        }
    }
    c
}

/// This thread's CPU time in nanoseconds (Linux; `None` elsewhere): the
/// planning times of a loaded machine are wall times inflated by other
/// processes, the CPU time is not.
fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

/// A search robot that also records the pair action it planned each step
/// and the CPU time of each decision (preparation apart).
struct Recorder {
    inner: SearchPolicy,
    plans: Arc<Mutex<Vec<Option<PairAction>>>>,
    cpu_ms: Vec<f64>,
    prep_cpu_ms: f64,
}

impl Policy for Recorder {
    fn name(&self) -> String {
        self.inner.name()
    }
    fn decide(&mut self, obs: &Observation<'_>) -> ladder::model::Vector {
        let prep = self.inner.preparation_ms();
        let t0 = thread_cpu_ns();
        let v = self.inner.decide(obs);
        if let (Some(t0), Some(t1)) = (t0, thread_cpu_ns()) {
            let ms = (t1 - t0) as f64 / 1e6;
            if self.inner.preparation_ms() != prep {
                // This decision built the heuristic: charge it to preparation
                // less the last move's planning time.
                let plan = self
                    .inner
                    .planning_stats()
                    .and_then(|p| p.last())
                    .map_or(0.0, |l| l.1);
                self.prep_cpu_ms += (ms - plan).max(0.0);
                self.cpu_ms.push(plan.min(ms));
            } else {
                self.cpu_ms.push(ms);
            }
        }
        self.plans.lock().unwrap().push(self.inner.last_plan());
        v
    }
    fn planning_stats(&self) -> Option<&PlanningStats> {
        self.inner.planning_stats()
    }
}

struct Row {
    scene: String,
    variant: String,
    outcome: String,
    finish: Option<u64>,
    bound: f64,
    lower: f64,
    ctg0: f64,
    stalled: f64,
    prep_ms: f64,
    median: f64,
    p99: f64,
    exp: f64,
    cpu_prep: f64,
    cpu_median: f64,
    /// Wall time of every move, A's then B's.
    millis: Vec<f64>,
    anatomy: String,
}

fn run(scene: &Scene, vname: &str) -> Row {
    let inst = &scene.instance;
    let config = variant(vname);
    let speeds = [inst.pair.robots[0].max_speed, inst.pair.robots[1].max_speed];
    let plans = [0, 1].map(|_| Arc::new(Mutex::new(Vec::new())));
    let mut a = Recorder {
        inner: SearchPolicy::new(config.clone(), speeds[1]),
        plans: plans[0].clone(),
        cpu_ms: Vec::new(),
        prep_cpu_ms: 0.0,
    };
    let mut b = Recorder {
        inner: SearchPolicy::new(config.clone(), speeds[0]),
        plans: plans[1].clone(),
        cpu_ms: Vec::new(),
        prep_cpu_ms: 0.0,
    };
    let sim = SimConfig {
        step_limit: scene.step_limit,
        ..SimConfig::default()
    };
    let (sum, trace) = simulate(inst, &sim, [&mut a, &mut b]).expect("valid instance");
    let bound = PairBound::new(
        &inst.pair,
        &inst.world,
        &inst.goal,
        sim.finish_tolerance,
        5.0,
        &inst.start.pos,
    )
    .estimate(&inst.start);
    let lower = ladder::search::bound::PairLowerBound::new(
        inst,
        sim.finish_tolerance,
        &ladder::search::bound::BoundParams::default(),
    )
    .estimate(&inst.start);
    // The instrument: the default field (`CTG_INSTRUMENT=variant`: the
    // variant's own field parameters, for diagnosis).
    let iparams = if std::env::var("CTG_INSTRUMENT").is_ok_and(|v| v == "variant") {
        config.heuristic.field
    } else {
        CtgParams::default()
    };
    let instrument = CtgField::shared(
        &inst.pair,
        &inst.world,
        &inst.goal,
        Some(&inst.start),
        &iparams,
    );
    let states: Vec<PairState> = trace
        .steps
        .iter()
        .map(|s| PairState { pos: s.pos })
        .collect();
    let hs: Vec<f64> = states.iter().map(|s| instrument.estimate(s)).collect();
    let steps = states.len().saturating_sub(1);
    let mut stalled = 0usize;
    let (mut loss_stall, mut loss_move) = (0.0, 0.0);
    if std::env::var("CTG_PROGRESS").is_ok() {
        for t in 0..steps {
            let p = hs[t] - hs[t + 1];
            if !(0.9..=1.1).contains(&p) {
                let s = &states[t];
                let d = s.pos[1] - s.pos[0];
                eprintln!(
                    "{} t={t} progress {p:.3} h {:.1} m ({:.1},{:.1}) angle {:.1} D {:.2} vA ({:.2},{:.2}) vB ({:.2},{:.2})",
                    scene.name,
                    hs[t],
                    (s.pos[0].x + s.pos[1].x) / 2.0,
                    (s.pos[0].y + s.pos[1].y) / 2.0,
                    d.y.atan2(d.x).to_degrees(),
                    d.norm(),
                    trace.steps[t].vel[0].x,
                    trace.steps[t].vel[0].y,
                    trace.steps[t].vel[1].x,
                    trace.steps[t].vel[1].y
                );
            }
        }
    }
    if std::env::var("CTG_LOSS").is_ok() {
        // The cumulative loss against the instrument every 25 steps.
        let every: usize = std::env::var("CTG_LOSS")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(25);
        let line: Vec<String> = (0..=steps)
            .step_by(every)
            .map(|t| {
                let s = &states[t];
                let d = s.pos[1] - s.pos[0];
                format!(
                    "t={t} loss {:.1} m ({:.0},{:.0}) angle {:.0}",
                    t as f64 - (hs[0] - hs[t]),
                    (s.pos[0].x + s.pos[1].x) / 2.0,
                    (s.pos[0].y + s.pos[1].y) / 2.0,
                    d.y.atan2(d.x).to_degrees()
                )
            })
            .collect();
        eprintln!("{} {vname}\n  {}", scene.name, line.join("\n  "));
    }
    let verbose = std::env::var("CTG_STALLS").is_ok();
    let stall_flags =
        ladder::search::stall::stalled_steps(&hs, &ladder::search::stall::StallParams::default());
    for t in 0..steps {
        let p = hs[t] - hs[t + 1];
        if stall_flags[t] {
            if verbose {
                let s = &states[t];
                let d = s.pos[1] - s.pos[0];
                eprintln!(
                    "{} stalled t={t} progress {p:.2} h {:.1} A ({:.1},{:.1}) B ({:.1},{:.1}) angle {:.1} D {:.2} vA ({:.2},{:.2}) vB ({:.2},{:.2})",
                    scene.name,
                    hs[t],
                    s.pos[0].x,
                    s.pos[0].y,
                    s.pos[1].x,
                    s.pos[1].y,
                    d.y.atan2(d.x).to_degrees(),
                    d.norm(),
                    trace.steps[t].vel[0].x,
                    trace.steps[t].vel[0].y,
                    trace.steps[t].vel[1].x,
                    trace.steps[t].vel[1].y
                );
            }
            stalled += 1;
            loss_stall += 1.0 - p;
        } else {
            loss_move += 1.0 - p;
        }
    }
    let mut all = PlanningStats::default();
    for p in [a.planning_stats(), b.planning_stats()]
        .into_iter()
        .flatten()
    {
        for (e, ms) in p.expansions().iter().zip(p.millis()) {
            all.record(*e, *ms);
        }
    }
    let summary = all.summary();
    // The kernel's thread CPU clock ticks coarsely: report the mean CPU
    // time per move (sum over the run over the moves), and the wall-time
    // quantiles.
    let cpu: Vec<f64> = a.cpu_ms.iter().chain(&b.cpu_ms).copied().collect();
    let cpu_median = cpu.iter().sum::<f64>() / cpu.len().max(1) as f64;
    let pa = plans[0].lock().unwrap();
    let pb = plans[1].lock().unwrap();
    let disagree = pa.iter().zip(pb.iter()).filter(|(x, y)| x != y).count();
    // Revisited keys: steps whose state shares the key of an earlier state.
    let model_key = |s: &PairState| {
        let k = &config.model.key;
        let unit = speeds[0].min(speeds[1]);
        let mid = nalgebra::center(&s.pos[0], &s.pos[1]);
        let ab = s.pos[1] - s.pos[0];
        (
            (mid.x / (k.cell * unit)).round() as i64,
            (mid.y / (k.cell * unit)).round() as i64,
            (ab.y.atan2(ab.x).to_degrees() / k.angle_deg).round() as i64,
            (ab.norm() / (k.stretch * unit)).round() as i64,
        )
    };
    // The variant's own heuristic along the executed path against the field
    // (the best estimate of the true cost-to-go), and against the time the
    // run actually took from each state.
    let used = ladder::search::PairHeuristic::new(
        &inst.pair,
        &inst.world,
        &inst.goal,
        config.model.finish_tolerance,
        &inst.start.pos,
        &config.heuristic,
    );
    let hu: Vec<f64> = states
        .iter()
        .map(|s| planners::Heuristic::estimate(&used, s))
        .collect();
    let under: f64 = hu.iter().zip(&hs).map(|(u, f)| f - u).sum::<f64>() / hu.len().max(1) as f64;
    let rest: f64 = hs
        .iter()
        .enumerate()
        .map(|(t, f)| (steps - t) as f64 - f)
        .sum::<f64>()
        / hs.len().max(1) as f64;
    let mut seen = std::collections::HashSet::new();
    let revisits = states.iter().filter(|s| !seen.insert(model_key(s))).count();
    if std::env::var("CTG_SLOW").is_ok() {
        let m = a.inner.planning_stats().expect("stats").millis();
        let mut idx: Vec<usize> = (0..m.len()).collect();
        idx.sort_by(|x, y| m[*y].total_cmp(&m[*x]));
        let top: Vec<String> = idx
            .iter()
            .take(12)
            .map(|i| format!("{i}:{:.1}", m[*i]))
            .collect();
        eprintln!("{} slowest A moves: {}", scene.name, top.join(" "));
    }
    let anatomy = format!(
        "loss {:.1} = stalled {} steps ({:.1}) + moving ({:.1}); end h {:.1}; h below field {:.1} (start {:.1}); time left above field {:.1}; plans differ {}; key revisits {}; detected stalls {} / {}, escape steps {} / {}",
        steps as f64 - hs[0],
        stalled,
        loss_stall,
        loss_move,
        hs.last().copied().unwrap_or(f64::NAN),
        under,
        hs[0] - hu[0],
        rest,
        disagree,
        revisits,
        a.inner.stalls(),
        b.inner.stalls(),
        a.inner.escape_steps(),
        b.inner.escape_steps()
    );
    Row {
        scene: scene.name.clone(),
        variant: vname.to_string(),
        outcome: sum.outcome.label().to_string(),
        finish: sum.outcome.finish_time(),
        bound,
        lower,
        ctg0: hs[0],
        stalled: stalled as f64 / steps.max(1) as f64,
        prep_ms: a.inner.preparation_ms().max(b.inner.preparation_ms()),
        millis: [a.planning_stats(), b.planning_stats()]
            .into_iter()
            .flatten()
            .flat_map(|p| p.millis().iter().copied())
            .collect(),
        median: summary.median_ms,
        p99: summary.p99_ms,
        exp: summary.mean_expansions,
        cpu_prep: a.prep_cpu_ms.max(b.prep_cpu_ms),
        cpu_median,
        anatomy,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut scenes = "shipped,corridors".to_string();
    let mut variants = "default".to_string();
    let mut threads = 0usize;
    let mut anatomy = false;
    let mut repeat = 1usize;
    let mut probe = false;
    let mut write: Option<String> = None;
    let mut i = 0;
    while i < args.len() {
        match args[i].as_str() {
            "--scenes" => {
                scenes = args[i + 1].clone();
                i += 1;
            }
            "--variants" => {
                variants = args[i + 1].clone();
                i += 1;
            }
            "--threads" => {
                threads = args[i + 1].parse().expect("--threads N");
                i += 1;
            }
            "--anatomy" => anatomy = true,
            "--repeat" => {
                repeat = args[i + 1].parse().expect("--repeat N");
                i += 1;
            }
            "--probe" => probe = true,
            "--write" => {
                write = Some(args[i + 1].clone());
                i += 1;
            }
            other => panic!("unknown argument `{other}`"),
        }
        i += 1;
    }
    if threads > 0 {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build_global()
            .expect("pool");
    }
    let scenes: Vec<Scene> = scenes.split(',').flat_map(scene).collect();
    let scenes: Vec<Scene> = {
        // Scenes named twice (groups overlap) run once.
        let mut seen = std::collections::HashSet::new();
        scenes
            .into_iter()
            .filter(|s| seen.insert(s.name.clone()))
            .collect()
    };
    if let Some(dir) = &write {
        // The generated scenes as scenario files (for OMPL's run.py).
        std::fs::create_dir_all(dir).expect("--write DIR: a directory");
        for sc in scenes.iter().filter(|s| s.name.starts_with("rand-")) {
            let seed: u64 = sc.name[5..].parse().expect("rand-N");
            let path = std::path::Path::new(dir).join(format!("{}.toml", sc.name));
            std::fs::write(&path, rand_text(seed)).expect("write the scene");
        }
    }
    if probe {
        for sc in &scenes {
            let i = &sc.instance;
            let f = CtgField::new(
                &i.pair,
                &i.world,
                &i.goal,
                Some(&i.start),
                &variant(&variants).heuristic.field,
            );
            println!(
                "{}: l {} obstacles {} h(start) {:.1} {:?}",
                sc.name,
                i.pair.ladder_length,
                i.world.obstacles.len(),
                f.estimate(&i.start),
                f.stats()
            );
        }
        return;
    }
    let variants: Vec<String> = variants.split(',').map(String::from).collect();
    let jobs: Vec<(usize, &String)> = (0..scenes.len())
        .flat_map(|s| variants.iter().map(move |v| (s, v)))
        .collect();
    let rows: Vec<Row> = jobs
        .par_iter()
        .map(|(s, v)| {
            let mut row = run(&scenes[*s], v);
            // The runs are deterministic: the same moves each time. The
            // least of each move's wall times over the repeats removes the
            // interruptions by other processes.
            for _ in 1..repeat {
                let again = run(&scenes[*s], v);
                assert_eq!(again.finish, row.finish, "runs are deterministic");
                for (m, x) in row.millis.iter_mut().zip(&again.millis) {
                    *m = m.min(*x);
                }
                row.prep_ms = row.prep_ms.min(again.prep_ms);
            }
            if repeat > 1 {
                row.median = ladder::policy::quantile(&row.millis, 0.5);
                row.p99 = ladder::policy::quantile(&row.millis, 0.99);
            }
            row
        })
        .collect();
    println!(
        "{:<16} {:<28} {:<10} {:>6} {:>8} {:>6} {:>8} {:>6} {:>8} {:>6} {:>7} {:>8} {:>8} {:>6} | {:>7} {:>7} {:>5}",
        "scene",
        "variant",
        "outcome",
        "finish",
        "lower",
        "/lower",
        "bound",
        "/bound",
        "ctg",
        "/ctg",
        "stall%",
        "prep",
        "median",
        "p99",
        "cpuprep",
        "cpumean",
        "exp"
    );
    for r in &rows {
        let f = r.finish.map_or("-".into(), |t| t.to_string());
        let ratio = |x: f64| {
            r.finish
                .map_or("-".into(), |t| format!("{:.3}", t as f64 / x))
        };
        println!(
            "{:<16} {:<28} {:<10} {:>6} {:>8.1} {:>6} {:>8.1} {:>6} {:>8.1} {:>6} {:>6.1}% {:>8.0} {:>8.3} {:>6.2} | {:>7.0} {:>7.3} {:>5.1}",
            r.scene,
            r.variant,
            r.outcome,
            f,
            r.lower,
            ratio(r.lower),
            r.bound,
            ratio(r.bound),
            r.ctg0,
            ratio(r.ctg0),
            100.0 * r.stalled,
            r.prep_ms,
            r.median,
            r.p99,
            r.cpu_prep,
            r.cpu_median,
            r.exp
        );
        if anatomy {
            println!("    {}", r.anatomy);
        }
    }
    if variants.len() > 1 || scenes.len() > 1 {
        println!(
            "\nsummary over {} scenes (ratios to the field's start value; stall% over all steps):",
            scenes.len()
        );
        for v in &variants {
            let rs: Vec<&Row> = rows.iter().filter(|r| &r.variant == v).collect();
            let ratios: Vec<f64> = rs
                .iter()
                .filter_map(|r| r.finish.map(|t| t as f64 / r.ctg0))
                .collect();
            let gmean =
                (ratios.iter().map(|x| x.ln()).sum::<f64>() / ratios.len().max(1) as f64).exp();
            let worst = ratios.iter().copied().fold(f64::NAN, f64::max);
            let stall = rs.iter().map(|r| r.stalled).fold(0.0, f64::max);
            let cpu = rs.iter().map(|r| r.cpu_median).sum::<f64>() / rs.len().max(1) as f64;
            println!(
                "  {:<36} reached {:>3}/{:<3} gmean {:.4} worst {:.3} max stall {:>5.1}% mean cpu/move {:.3} ms",
                v,
                ratios.len(),
                rs.len(),
                gmean,
                worst,
                100.0 * stall,
                cpu
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FNV-1a, 64 bits: a fingerprint of generated texts.
    fn fnv(text: &str) -> u64 {
        text.bytes().fold(0xcbf2_9ce4_8422_2325, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
        })
    }

    /// The four earlier unseen sets (seeds 101..=130, ..., 401..=430) are
    /// the scenes docs/search.md reports: their texts must not change when
    /// generators are added (the fingerprint is that of the files main's
    /// `ctg_study --write` wrote for them, 120 files compared with `cmp`).
    #[test]
    fn earlier_unseen_sets_are_unchanged() {
        let text: String = [UNSEEN_FIRST, UNSEEN2_FIRST, UNSEEN3_FIRST, UNSEEN4_FIRST]
            .iter()
            .flat_map(|&f| f..f + UNSEEN_COUNT)
            .map(rand_text)
            .collect();
        assert_eq!(
            fnv(&text),
            0xc173_67c3_cf26_ab90,
            "fingerprint {:#x}",
            fnv(&text)
        );
    }

    /// The fifth set: every scene parses, its start and goal poses are free,
    /// it is the same text each time, and the kinds, lengths, speeds and
    /// goal turns are those `unseen5_text` documents.
    #[test]
    fn unseen5_scenes_parse_with_free_poses() {
        let mut kinds = std::collections::BTreeMap::new();
        let mut speeds = std::collections::BTreeSet::new();
        for seed in UNSEEN5_FIRST..UNSEEN5_FIRST + UNSEEN_COUNT {
            let text = unseen5_text(seed);
            assert_eq!(text, unseen5_text(seed), "seed {seed}: deterministic");
            assert_eq!(text, rand_text(seed));
            let sc = file::parse_scenario(&text, std::path::Path::new("rand.toml"))
                .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
            let i = &sc.instance;
            assert!(i.validate().is_ok(), "seed {seed}");
            assert_eq!(i.world.check_state(&i.pair, &i.start), None, "seed {seed}");
            assert_eq!(i.world.check_state(&i.pair, &i.goal), None, "seed {seed}");
            let l = i.pair.ladder_length;
            assert!((40.0..=160.0).contains(&l), "seed {seed}: ladder {l}");
            assert_eq!(sc.run.step_limit, Some(12000));
            speeds.insert((
                (i.pair.robots[0].max_speed * 10.0) as u32,
                (i.pair.robots[1].max_speed * 10.0) as u32,
            ));
            let kind = ["clutter", "zig-zag", "slot"][(seed % 3) as usize];
            assert!(text.contains(&format!("a {kind}, ladder")), "seed {seed}");
            *kinds.entry(kind).or_insert(0) += 1;
            // The goal turned 90..180 degrees from the start (clutter,
            // slot), up to the files' rounding.
            if kind != "zig-zag" {
                let dir = |s: &PairState| {
                    let d = s.pos[1] - s.pos[0];
                    d.y.atan2(d.x)
                };
                let turn = (dir(&i.goal) - dir(&i.start)).rem_euclid(std::f64::consts::TAU);
                let turn = turn.min(std::f64::consts::TAU - turn).to_degrees();
                assert!((89.9..=180.0).contains(&turn), "seed {seed}: turn {turn}");
            }
            // Every obstacle inside the bounds.
            let b = i.world.bounds.expect("bounded");
            for o in i.world.obstacles.as_slice() {
                assert!(
                    o.vertices().iter().all(|p| b.contains_point(*p)),
                    "seed {seed}"
                );
            }
        }
        assert_eq!(
            kinds.values().copied().collect::<Vec<_>>(),
            [10, 10, 10],
            "{kinds:?}"
        );
        assert_eq!(
            speeds,
            [(5, 10), (10, 10), (10, 30), (30, 10)]
                .into_iter()
                .collect(),
            "every speed pair drawn"
        );
    }
}
