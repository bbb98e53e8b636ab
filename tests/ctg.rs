//! The cost-to-go field of the rigid ladder (`search::ctg`) and the
//! clearance grid it is built on (`search::clearance`).

use ladder::model::{Pair, PairState, Point, Vector};
use ladder::scenario::corridor::Corridor;
use ladder::scenario::file;
use ladder::search::clearance::{ClearanceGrid, ClearanceParams, Geometry, StepCertificate};
use ladder::search::ctg::{CtgField, CtgParams};
use ladder::world::{Bounds, Obstacle, World};
use proptest::prelude::*;
use std::sync::Arc;

fn room() -> World {
    World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(600.0, 400.0)).unwrap())
}

fn rigid(m: Point, theta: f64, l: f64) -> PairState {
    let u = Vector::new(theta.cos(), theta.sin()) * (l / 2.0);
    PairState::new(m - u, m + u)
}

#[test]
fn in_free_space_the_field_is_within_a_few_percent_of_the_rigid_translation_time() {
    let pair = Pair::default();
    let goal = rigid(Point::new(450.0, 200.0), 1.2, 100.0);
    let f = CtgField::new(&pair, &room(), &goal, None, &CtgParams::default());
    let mut worst: f64 = 0.0;
    for (x, y) in [
        (100.0, 200.0),
        (150.0, 120.0),
        (120.0, 300.0),
        (300.0, 100.0),
        (400.0, 300.0),
        (250.0, 250.0),
    ] {
        // Same direction as the goal: a pure translation, |dm| / v.
        let m = Point::new(x, y);
        let exact = (Point::new(450.0, 200.0) - m).norm();
        let h = f.estimate(&rigid(m, 1.2, 100.0));
        // Never below the exact time (the lattice's paths are real
        // motions, interpolation aside), at most 3 % above it (16 midpoint
        // directions: at most 2.7 %, plus interpolation).
        assert!(h >= exact - 1.0, "{h} below {exact} from ({x}, {y})");
        worst = worst.max(h / exact - 1.0);
    }
    assert!(worst <= 0.03, "translation overestimated by {worst}");
}

#[test]
fn the_time_is_that_of_the_slower_robot_and_turning_costs_time() {
    let goal = rigid(Point::new(450.0, 200.0), 0.0, 100.0);
    let slow = Pair::new(0.5, 1.0, 100.0).unwrap();
    let f = CtgField::new(&slow, &room(), &goal, None, &CtgParams::default());
    let h = f.estimate(&rigid(Point::new(250.0, 200.0), 0.0, 100.0));
    assert!((h - 400.0).abs() <= 8.0, "{h}: 200 at speed 0.5");
    // Turning in place by 90 degrees: both tips move 50 pi / 2 along their
    // arcs; the slower robot (0.5) decides.
    let g = CtgField::new(
        &Pair::default(),
        &room(),
        &goal,
        None,
        &CtgParams::default(),
    );
    let turn = g.estimate(&rigid(
        Point::new(450.0, 200.0),
        std::f64::consts::FRAC_PI_2,
        100.0,
    ));
    let arc = 50.0 * std::f64::consts::FRAC_PI_2;
    assert!(turn >= arc * 0.95 && turn <= arc * 1.15, "{turn} vs {arc}");
}

#[test]
fn the_field_decreases_along_its_own_lattice_path_to_the_goal() {
    let inst = file::named("fig8").unwrap().instance;
    let f = CtgField::new(
        &inst.pair,
        &inst.world,
        &inst.goal,
        Some(&inst.start),
        &CtgParams::default(),
    );
    let mut s = inst.start;
    let mut last = f64::INFINITY;
    let mut steps = 0;
    loop {
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        let d = s.pos[1] - s.pos[0];
        let Some((v, next)) = f.next_on_path(m, d.y.atan2(d.x)) else {
            break;
        };
        assert!(
            v < last,
            "the value rose to {v} from {last} at step {steps}"
        );
        // Every configuration on the path is free.
        assert!(
            inst.world.check_state(&inst.pair, &next).is_none(),
            "{next:?}"
        );
        last = v;
        s = next;
        steps += 1;
        assert!(steps < 10_000, "no end");
    }
    // The path ends at the goal node (value 0), having passed the square.
    assert!(
        f.estimate(&s) < 1e-3,
        "ended at {} after {last}",
        f.estimate(&s)
    );
    assert!((s.pos[0] - inst.goal.pos[0]).norm() < 1e-6);
    assert!(steps > 40);
}

#[test]
fn every_reached_configuration_is_free_and_a_walled_off_half_is_infinite() {
    // A wall across the whole room: the right half cannot be reached.
    let mut w = room();
    w.obstacles
        .push(Obstacle::rectangle(Point::new(290.0, 0.0), Point::new(310.0, 400.0)).unwrap());
    let pair = Pair::default();
    let goal = rigid(Point::new(150.0, 200.0), 0.3, 100.0);
    let f = CtgField::new(&pair, &w, &goal, None, &CtgParams::default());
    let mut n = 0;
    for (v, s) in f.reached() {
        assert!(v.is_finite());
        assert!(
            w.check_state(&pair, &s).is_none(),
            "reached but not free: {s:?}"
        );
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        assert!(m.x < 300.0, "reached through the wall: {s:?}");
        n += 1;
    }
    assert!(n > 1000);
    assert!(
        f.estimate(&rigid(Point::new(450.0, 200.0), 0.3, 100.0))
            .is_infinite()
    );
    assert!(
        f.estimate(&rigid(Point::new(100.0, 150.0), 2.0, 100.0))
            .is_finite()
    );
}

/// The corridor of paper Sec. 4 with ladder `l`, the goal just past the
/// corner as in the search comparison, the start as high in the lower leg as
/// `l` allows.
fn corridor_field(l: f64) -> (CtgField, PairState) {
    let c = Corridor {
        right_leg: l + 150.0,
        ..Corridor::default()
    };
    let w = c.world();
    let pair = Pair::new(1.0, 1.0, l).unwrap();
    let start = PairState::new(Point::new(100.0, -130.0), Point::new(100.0, -130.0 - l));
    let goal = PairState::new(Point::new(l + 260.0, 100.0), Point::new(260.0, 100.0));
    assert!(w.check_state(&pair, &start).is_none() && w.check_state(&pair, &goal).is_none());
    (
        CtgField::new(&pair, &w, &goal, Some(&start), &CtgParams::default()),
        start,
    )
}

#[test]
fn the_corridor_connects_at_530_and_not_at_545() {
    // The corner admits a rigid ladder up to 2 * 190 * sqrt(2) = 537.4.
    let (f, start) = corridor_field(530.0);
    assert!(f.estimate(&start).is_finite(), "530 does not connect");
    let (f, start) = corridor_field(545.0);
    assert!(
        f.estimate(&start).is_infinite(),
        "545 connects: {}",
        f.estimate(&start)
    );
}

#[test]
fn two_robots_with_the_same_inputs_share_one_build() {
    let inst = file::named("fig8-rotate").unwrap().instance;
    let p = CtgParams::default();
    let a = CtgField::shared(&inst.pair, &inst.world, &inst.goal, Some(&inst.start), &p);
    let b = CtgField::shared(&inst.pair, &inst.world, &inst.goal, Some(&inst.start), &p);
    assert!(Arc::ptr_eq(&a, &b));
    let mut slower = inst.pair;
    slower.robots[1].max_speed = 0.5;
    let c = CtgField::shared(&slower, &inst.world, &inst.goal, Some(&inst.start), &p);
    assert!(!Arc::ptr_eq(&a, &c));
    assert!(c.estimate(&inst.start) > a.estimate(&inst.start));
}

fn clutter() -> World {
    let mut w = room();
    for (x, y, s) in [
        (150.0, 100.0, 40.0),
        (300.0, 250.0, 60.0),
        (450.0, 120.0, 30.0),
    ] {
        w.obstacles.push(
            Obstacle::rectangle(
                Point::new(x - s, y - s / 2.0),
                Point::new(x + s, y + s / 2.0),
            )
            .unwrap(),
        );
    }
    let tri = [
        Point::new(500.0, 300.0),
        Point::new(560.0, 330.0),
        Point::new(520.0, 380.0),
    ];
    w.obstacles.push(Obstacle::convex_hull(&tri).unwrap());
    w
}

proptest! {
    #[test]
    fn the_grid_bound_is_below_the_exact_clearance_and_close_to_it(
        x in -5.0f64..605.0, y in -5.0f64..405.0
    ) {
        let w = clutter();
        let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
        let p = Point::new(x, y);
        let exact = Geometry::new(&w).point(p, 1e9);
        let lower = g.lower(p);
        // A lower bound of the clearance where it is positive, at most 0 inside.
        prop_assert!(lower <= exact.max(0.0) + 1e-9, "{lower} above {exact}");
        if exact > 0.0 {
            prop_assert!(lower >= exact - 2.0 * 2f64.sqrt() - 1e-3, "{lower} far below {exact}");
        }
    }

    /// Next to a tilted edge at fractional coordinates, where the samples
    /// nearest to the obstacle's nearest point do not lie on its edge, the
    /// bound still holds: the allowance for the seeds' distance to the
    /// obstacle (`h / sqrt 2`) is needed (the axis-aligned boxes above,
    /// with edges on sample lines, do not need it).
    #[test]
    fn the_grid_bound_holds_next_to_a_tilted_edge(
        t in 0.0f64..1.0, d in 0.0f64..4.0, angle in 0.0f64..1.5
    ) {
        let c = Point::new(300.37, 200.61);
        let corners: Vec<Point> = (0..4)
            .map(|k| {
                let a = angle + k as f64 * std::f64::consts::FRAC_PI_2;
                c + Vector::new(a.cos(), a.sin()) * 41.3
            })
            .collect();
        let mut w = room();
        w.obstacles.push(Obstacle::convex_hull(&corners).unwrap());
        let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
        // A point at distance d outside the middle part of the first edge.
        let (a, b) = (corners[0], corners[1]);
        let e = b - a;
        let n = Vector::new(e.y, -e.x) / e.norm();
        let n = if n.dot(&(a - c)) > 0.0 { n } else { -n };
        let p = a + e * (0.2 + 0.6 * t) + n * d;
        let exact = Geometry::new(&w).point(p, 1e9);
        prop_assert!((exact - d).abs() < 1e-6, "{exact} vs {d}");
        let lower = g.lower(p);
        prop_assert!(lower <= exact + 1e-9, "{lower} above {exact}");
        prop_assert!(lower >= exact - 2.0 * 2f64.sqrt() - 1e-3, "{lower} far below {exact}");
    }

    #[test]
    fn the_exact_segment_test_agrees_with_parry(
        x in 0.0f64..600.0, y in 0.0f64..400.0, a in 0.0f64..6.3, len in 1.0f64..200.0
    ) {
        let w = clutter();
        let geo = Geometry::new(&w);
        let p = Point::new(x, y);
        let q = p + Vector::new(a.cos(), a.sin()) * len;
        let c = geo.segment(p, q, 1e9);
        let hit = w.nearest_to_segment(p, q, 0.0).is_some_and(|n| n.distance <= 0.0)
            || !w.bounds.unwrap().contains_point(p)
            || !w.bounds.unwrap().contains_point(q);
        if c.abs() > 1e-7 {
            prop_assert_eq!(c <= 0.0, hit, "clearance {} vs parry", c);
        }
        if !hit {
            let d = w.nearest_to_segment(p, q, 1e9).map_or(f64::INFINITY, |n| n.distance);
            let b = w.bounds.unwrap();
            let inside = [p, q].iter().map(|e| (e.x - b.min.x).min(b.max.x - e.x).min(e.y - b.min.y).min(b.max.y - e.y)).fold(f64::INFINITY, f64::min);
            prop_assert!((c - d.min(inside)).abs() < 1e-6, "{} vs {}", c, d.min(inside));
        }
    }

    #[test]
    fn a_certified_step_passes_the_simulators_check(
        x in 20.0f64..580.0, y in 20.0f64..380.0, a in 0.0f64..6.3,
        dl in -15.0f64..15.0, va in 0.0f64..6.3, vb in 0.0f64..6.3, sa in 0.0f64..2.0, sb in 0.0f64..2.0
    ) {
        let w = clutter();
        let pair = Pair::new(2.0, 2.0, 100.0).unwrap();
        let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
        let m = Point::new(x, y);
        let u = Vector::new(a.cos(), a.sin()) * ((100.0 + dl) / 2.0);
        let s = PairState::new(m - u, m + u);
        prop_assume!(w.check_state(&pair, &s).is_none());
        let next = PairState::new(
            s.pos[0] + Vector::new(va.cos(), va.sin()) * sa,
            s.pos[1] + Vector::new(vb.cos(), vb.sin()) * sb,
        );
        let cert = StepCertificate::new(&g, &pair, &s, 12.0);
        if cert.certifies(&s, &next, 100.0) {
            prop_assert!(w.check_step(&pair, &s, &next).is_none(), "certified a colliding step");
        }
    }
}

/// Random states near the clutter and random steps from them (seeded).
fn random_steps(n: usize) -> Vec<(Pair, PairState, PairState)> {
    use rand::{RngExt, SeedableRng};
    let w = clutter();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
    let mut out = Vec::new();
    while out.len() < n {
        let pair = Pair::new(2.0, 2.0, rng.random_range(40.0..200.0)).unwrap();
        let l = pair.ladder_length;
        let m = Point::new(rng.random_range(0.0..600.0), rng.random_range(0.0..400.0));
        let a = rng.random_range(0.0..std::f64::consts::TAU);
        let u = Vector::new(a.cos(), a.sin()) * ((l + rng.random_range(-18.0..18.0)) / 2.0);
        let s = PairState::new(m - u, m + u);
        if w.check_state(&pair, &s).is_some() {
            continue;
        }
        let step = |rng: &mut rand_chacha::ChaCha8Rng| {
            let b = rng.random_range(0.0..std::f64::consts::TAU);
            Vector::new(b.cos(), b.sin()) * rng.random_range(0.0..8.0)
        };
        let next = PairState::new(s.pos[0] + step(&mut rng), s.pos[1] + step(&mut rng));
        out.push((pair, s, next));
    }
    out
}

#[test]
fn the_exact_step_test_agrees_with_the_simulators() {
    let w = clutter();
    let geo = Geometry::new(&w);
    let (mut free, mut hit, mut unsure) = (0, 0, 0);
    for (pair, s, next) in random_steps(20_000) {
        let truth = w.check_step(&pair, &s, &next).is_none();
        match geo.step_free(&pair, &s, &next, w.check.substeps) {
            Some(v) => {
                assert_eq!(v, truth, "{s:?} -> {next:?} (l = {})", pair.ladder_length);
                if v { free += 1 } else { hit += 1 }
            }
            None => unsure += 1,
        }
    }
    // Both verdicts are common, and the test rarely declines to decide.
    assert!(
        free > 5000 && hit > 500 && unsure < 50,
        "{free} free, {hit} hit, {unsure} unsure"
    );
}

#[test]
fn a_certified_step_passes_the_simulators_check_and_most_free_steps_are_certified() {
    let w = clutter();
    let g = ClearanceGrid::new(&w, &[], &ClearanceParams::default());
    let (mut certified, mut free) = (0, 0);
    for (pair, s, next) in random_steps(20_000) {
        let truth = w.check_step(&pair, &s, &next).is_none();
        let cert = StepCertificate::new(&g, &pair, &s, 12.0);
        if cert.certifies(&s, &next, pair.ladder_length) {
            assert!(truth, "certified a colliding step {s:?} -> {next:?}");
            certified += 1;
        }
        free += usize::from(truth);
    }
    assert!(
        certified * 10 > free * 7,
        "{certified} of {free} free steps certified"
    );
}

mod search_with_the_field {
    use ladder::scenario::file;
    use ladder::search::{HeuristicKind, SearchConfig, SearchPolicy};
    use ladder::sim::{SimConfig, simulate};

    fn run(
        config: &SearchConfig,
        inst: &ladder::sim::Instance,
        limit: u64,
    ) -> (ladder::sim::RunSummary, ladder::sim::Trace) {
        let speeds = [inst.pair.robots[0].max_speed, inst.pair.robots[1].max_speed];
        let mut a = SearchPolicy::new(config.clone(), speeds[1]);
        let mut b = SearchPolicy::new(config.clone(), speeds[0]);
        let sim = SimConfig {
            step_limit: limit,
            ..SimConfig::default()
        };
        simulate(inst, &sim, [&mut a, &mut b]).unwrap()
    }

    #[test]
    fn the_default_search_uses_the_field_and_is_near_optimal_on_fig8() {
        let config = SearchConfig::default();
        assert_eq!(config.heuristic.kind, HeuristicKind::Auto);
        let inst = file::named("fig8").unwrap().instance;
        let (sum, _) = run(&config, &inst, 3000);
        // The rigid translation round the square takes about 476.
        let t = sum.outcome.finish_time().expect("reached");
        assert!(t <= 490, "fig8 finished at {t}");
    }

    #[test]
    fn the_fast_accept_changes_no_plan() {
        let inst = file::named("fig8-rotate").unwrap().instance;
        let fast = SearchConfig::default();
        let mut slow = SearchConfig::default();
        slow.model.fast_accept = false;
        let (_, a) = run(&fast, &inst, 150);
        let (_, b) = run(&slow, &inst, 150);
        assert_eq!(a, b);
    }
}

/// The rigid configurations of the straight motion in `(m, theta)` from `a`
/// to `b` (the short way round), about every `step` of body displacement.
fn straight_motion(a: &PairState, b: &PairState, step: f64) -> Vec<PairState> {
    let conf = |s: &PairState| {
        let d = s.pos[1] - s.pos[0];
        (
            nalgebra::center(&s.pos[0], &s.pos[1]),
            d.y.atan2(d.x),
            d.norm(),
        )
    };
    let ((ma, ta, l), (mb, tb, _)) = (conf(a), conf(b));
    let mut dt = (tb - ta).rem_euclid(std::f64::consts::TAU);
    if dt > std::f64::consts::PI {
        dt -= std::f64::consts::TAU;
    }
    let disp = (mb - ma).norm() + l / 2.0 * dt.abs();
    let n = (disp / step).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| {
            let x = k as f64 / n as f64;
            rigid(ma + (mb - ma) * x, ta + dt * x, l)
        })
        .collect()
}

#[test]
fn in_free_space_any_angle_values_are_the_straight_line_and_below_the_lattices() {
    // A translation in a direction no lattice move has (atan(0.3)).
    let pair = Pair::default();
    let goal = rigid(Point::new(500.0, 250.0), 0.4, 100.0);
    let start = rigid(Point::new(100.0, 130.0), 0.4, 100.0);
    let exact = (Point::new(500.0, 250.0) - Point::new(100.0, 130.0)).norm();
    let lattice_params = CtgParams {
        any_angle: false,
        ..CtgParams::default()
    };
    let lattice = CtgField::new(&pair, &room(), &goal, None, &lattice_params);
    let p = CtgParams {
        any_angle: true,
        ..CtgParams::default()
    };
    assert_eq!(p, CtgParams::default(), "any-angle is the default");
    let any = CtgField::new(&pair, &room(), &goal, None, &p);
    let (hl, ha) = (lattice.estimate(&start), any.estimate(&start));
    assert!(ha <= hl, "any-angle {ha} above the lattice's {hl}");
    assert!(ha >= exact - 1.0, "{ha} below the straight line {exact}");
    assert!(
        ha <= exact * 1.002 + 1.0,
        "{ha} not the straight line {exact}"
    );
    assert!(hl > exact * 1.002 + 1.0, "the lattice is exact here: {hl}");
    // Read along the paths, too.
    let along = any.estimate_along(&start);
    assert!((along - exact).abs() <= exact * 0.002 + 1.0, "{along}");
}

#[test]
fn any_angle_segments_are_free_and_their_values_fall_by_at_least_their_time() {
    let inst = file::named("fig8").unwrap().instance;
    let clut = clutter();
    let pair = Pair::default();
    let cases = [
        (inst.pair, inst.world.clone(), inst.goal, inst.start),
        (
            pair,
            clut.clone(),
            rigid(Point::new(540.0, 200.0), 1.3, 100.0),
            rigid(Point::new(70.0, 220.0), 0.2, 100.0),
        ),
    ];
    let p = CtgParams {
        any_angle: true,
        edge_tolerance: 0.05,
        ..CtgParams::default()
    };
    for (pair, world, goal, start) in cases {
        let f = CtgField::new(&pair, &world, &goal, Some(&start), &p);
        let lattice_params = CtgParams {
            any_angle: false,
            ..CtgParams::default()
        };
        let lattice = CtgField::new(&pair, &world, &goal, Some(&start), &lattice_params);
        assert!(f.estimate(&start) <= lattice.estimate(&start) + 1e-3);
        let path = f.anchor_path(&start, 100_000);
        assert!(path.len() >= 2, "no path");
        assert_eq!(path.last().unwrap().1, 0.0, "the path ends at the goal");
        let mut long = 0;
        for w in path.windows(2) {
            let ((a, va), (b, vb)) = (w[0], w[1]);
            let motion = straight_motion(&a, &b, 0.5);
            long += usize::from(motion.len() > 40);
            for s in &motion {
                assert!(
                    world.check_state(&pair, s).is_none(),
                    "the segment {a:?} -> {b:?} collides at {s:?}"
                );
            }
            // The value falls by at least the time of the segment's chords.
            let chord = (0..2)
                .map(|r| (b.pos[r] - a.pos[r]).norm() / pair.robots[r].max_speed)
                .fold(0.0, f64::max);
            assert!(va - vb >= chord - 0.05, "{va} -> {vb} over {chord}");
        }
        assert!(long > 0, "no segment longer than the lattice's edges");
    }
}
