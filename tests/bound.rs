//! The tied lower bound (`PairLowerBound`) against analytic values and
//! against the truth: optimal plans of offline A*, ALG1 and search runs.

use ladder::model::{Pair, PairState, Point, Robot, Side};
use ladder::paper::sec3::alg1_pair;
use ladder::policy::Alg1Params;
use ladder::scenario::Fig2;
use ladder::scenario::file;
use ladder::search::bound::{BoundParams, PairLowerBound};
use ladder::search::{LadderModel, ModelParams, OpenLoop, PairBound, SearchConfig, SearchPolicy};
use ladder::sim::{Instance, Outcome, SimConfig, Trace, simulate};
use ladder::world::{Bounds, Obstacle, World};
use planners::{AStar, Expansions, Status};
use proptest::prelude::*;
use std::sync::Arc;

/// Along a run that reaches the goal at `finish`, the bound at the state of
/// step t never exceeds `finish - t`.
fn assert_below_trace(bound: &PairLowerBound, trace: &Trace, finish: u64) {
    for st in &trace.steps {
        let s = PairState { pos: st.pos };
        let b = bound.estimate(&s);
        assert!(
            b <= (finish - st.t) as f64 + 1e-9,
            "t = {}: bound {b} above the remaining {}",
            st.t,
            finish - st.t
        );
    }
}

/// The exact length of fig8's robot B below the square (or A above it):
/// tangent from (100, 250) to the disk of radius 10 round the corner
/// (250, 150), the arc, the bottom side, and back symmetrically.
fn fig8_detour() -> f64 {
    let d = 150f64.hypot(100.0);
    let tangent = (d * d - 100.0).sqrt();
    let turn = (100f64 / 150.0).atan() + (10.0 / d).asin();
    2.0 * tangent + 100.0 + 2.0 * 10.0 * turn
}

#[test]
fn fig8_ties_the_robots_to_one_side_of_the_square() {
    let inst = file::named("fig8").unwrap().instance;
    let exact = fig8_detour();
    assert!((exact - 472.870).abs() < 1e-3, "{exact}");
    // With exact goals the bound is the detour, less the loss of the
    // inscribed polygons (below 0.05 here).
    let b0 = PairLowerBound::new(&inst, 0.0, &BoundParams::default());
    let p = b0.parts(&inst.start);
    assert!(p.tied <= exact + 1e-9 && p.tied > exact - 0.05, "{p:?}");
    // Each robot alone: its own side, about 400.67.
    let alone = 2.0 * (150f64.powi(2) - 100.0).sqrt() + 100.0 + 20.0 * (10f64 / 150.0).asin();
    assert!(
        p.robot_a <= alone + 1e-9 && p.robot_a > alone - 0.05,
        "{p:?}"
    );
    assert!((p.robot_a - p.robot_b).abs() < 1e-9);
    // The midpoint (speed 1) goes round two corners of the square itself.
    let mid = 2.0 * 150f64.hypot(50.0) + 100.0;
    assert!(p.midpoint <= mid + 1e-9 && p.midpoint > mid - 1e-6, "{p:?}");
    assert_eq!(p.rotation, 0.0);
    // The simulator's tolerance (0.1): a robot may stop 0.1 short.
    let b = PairLowerBound::new(&inst, 0.1, &BoundParams::default());
    let t = b.estimate(&inst.start);
    assert!(t <= exact - 0.1 + 1e-9 && t > exact - 0.15, "{t}");
    // The old, decoupled bound stays below.
    let old = PairBound::new(
        &inst.pair,
        &inst.world,
        &inst.goal,
        0.1,
        5.0,
        &inst.start.pos,
    );
    assert!(old.estimate(&inst.start) < 410.0);
}

#[test]
fn with_a_faster_partner_the_tie_lets_the_fast_robot_detour() {
    // Speeds 1 and 2: both below costs max(400.67 / 1, 472.87 / 2), both
    // above max(472.87 / 1, 400.67 / 2); the tie takes the smaller, 400.67.
    let mut inst = file::named("fig8").unwrap().instance;
    inst.pair.robots[1].max_speed = 2.0;
    let p = PairLowerBound::new(&inst, 0.0, &BoundParams::default()).parts(&inst.start);
    let alone = 2.0 * (150f64.powi(2) - 100.0).sqrt() + 100.0 + 20.0 * (10f64 / 150.0).asin();
    assert!((p.tied - p.robot_a).abs() < 1e-9, "{p:?}");
    assert!(p.tied <= alone + 1e-9 && p.tied > alone - 0.05, "{p:?}");
    assert!(
        (p.robot_b - fig8_detour().min(alone) / 2.0).abs() < 0.05,
        "{p:?}"
    );
}

#[test]
fn fig8_rotate_bound_and_the_rotation_part() {
    let inst = file::named("fig8-rotate").unwrap().instance;
    let b = PairLowerBound::new(&inst, 0.1, &BoundParams::default());
    let p = b.parts(&inst.start);
    // A quarter turn of a 100 ladder, lever arm 80 less the in-step dip
    // (2^2 / 320), at a combined speed of 2: about 62.7.
    let rot = (std::f64::consts::FRAC_PI_2 - (0.2f64 / (80.0 - 4.0 / 320.0)).asin())
        * (80.0 - 4.0 / 320.0)
        / 2.0;
    assert!((p.rotation - rot).abs() < 1e-9, "{p:?}");
    assert!(p.max() > 459.0 && p.max() < 459.2, "{p:?}");
}

#[test]
fn in_free_space_it_is_the_straight_line_bound() {
    let f = Fig2::paper(30.0, 200.0, 2.0);
    let inst = f.instance().unwrap();
    let b = PairLowerBound::new(&inst, 0.0, &BoundParams::default());
    let p = b.parts(&inst.start);
    assert!(
        (p.tied - f.lower_bound()).abs() < 1e-9,
        "{p:?} vs {}",
        f.lower_bound()
    );
    assert!(b.punctures().is_empty());
}

/// On the Fig. 5 grid's instances whose optimum is known (Chen, Suzuki and
/// Yamashita 1997: `max(L_A / v_A, L_B / v_B)` when `tan(alpha / 2) >=
/// exp(-L / l)`), the bound with exact goals never exceeds it, although the
/// turning part adds the ladder's rotation to the midpoint's path; and it is
/// the straight-line bound there, or above it where the pair turns.
#[test]
fn the_bound_never_exceeds_the_known_optimum_of_the_fig5_instances() {
    let mut exact = 0;
    for f in ladder::paper::sec3::fig5_instances() {
        let inst = f.instance().unwrap();
        let p = PairLowerBound::new(&inst, 0.0, &BoundParams::default()).parts(&inst.start);
        let straight = p.robot_a.max(p.robot_b);
        assert!((straight - f.lower_bound()).abs() < 1e-9, "{f:?}: {p:?}");
        assert!(p.max() >= straight);
        if f.bound_is_exact() {
            exact += 1;
            assert!(p.max() <= f.lower_bound() + 1e-9, "{f:?}: {p:?}");
        }
    }
    assert!(exact > 100);
}

/// Turning in place by a quarter: the midpoint stays, so the turning part
/// is the sweep `D_min * (pi / 2) / 2` at speed 1, which is the rotation
/// bound for equal speeds; while translating as well it exceeds both.
#[test]
fn the_turning_part_adds_the_sweep_to_the_midpoint_path() {
    let (a, b) = (Point::new(0.0, 0.0), Point::new(100.0, 0.0));
    let turn_in_place = Instance {
        pair: Pair::default(),
        world: World::free(),
        start: PairState::new(a, b),
        goal: PairState::new(Point::new(50.0, -50.0), Point::new(50.0, 50.0)),
    };
    let p = PairLowerBound::new(&turn_in_place, 0.0, &BoundParams::default())
        .parts(&turn_in_place.start);
    assert!((p.midpoint_turning - p.rotation).abs() < 1e-9, "{p:?}");
    let arm = 80.0 - 4.0 / 320.0;
    assert!((p.rotation - arm * std::f64::consts::FRAC_PI_2 / 2.0).abs() < 1e-9);
    let mut moving = turn_in_place.clone();
    for g in &mut moving.goal.pos {
        g.x += 300.0;
    }
    let q = PairLowerBound::new(&moving, 0.0, &BoundParams::default()).parts(&moving.start);
    let sweep = arm * std::f64::consts::FRAC_PI_4;
    assert!(
        (q.midpoint_turning - 300f64.hypot(sweep)).abs() < 1e-9,
        "{q:?}"
    );
    // In the corridor the midpoint goes round the corner while the ladder
    // turns a quarter: that is the bound, well above each robot's path.
    let inst = file::corridor(500.0).unwrap().instance;
    let c = PairLowerBound::new(&inst, 0.1, &BoundParams::default()).parts(&inst.start);
    assert!((c.max() - c.midpoint_turning).abs() < 1e-9, "{c:?}");
    assert!(c.max() > c.robot_a.max(c.robot_b) + 50.0, "{c:?}");
}

/// A small bounded room with a square in the middle that the pair must
/// pass: robots of radius 3 and speed `speed`, a ladder of 20.
fn small_room(speed: [f64; 2], turn: bool) -> Instance {
    let mut world =
        World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(120.0, 80.0)).unwrap());
    world
        .obstacles
        .push(Obstacle::rectangle(Point::new(50.0, 32.0), Point::new(70.0, 48.0)).unwrap());
    let robot = |v| Robot {
        radius: 3.0,
        max_speed: v,
    };
    let start = if turn {
        PairState::new(Point::new(10.0, 40.0), Point::new(30.0, 40.0))
    } else {
        PairState::new(Point::new(20.0, 30.0), Point::new(20.0, 50.0))
    };
    Instance {
        pair: Pair {
            robots: [robot(speed[0]), robot(speed[1])],
            ladder_length: 20.0,
        },
        world,
        start,
        goal: PairState::new(Point::new(100.0, 30.0), Point::new(100.0, 50.0)),
    }
}

/// Offline A* (keep-first merging, default model and keys) with the bound
/// as its heuristic: the plan, replayed by the simulator.
fn optimal_plan(
    inst: &Instance,
    bound: &PairLowerBound,
) -> (Vec<[ladder::model::Vector; 2]>, Trace, u64) {
    let model = LadderModel {
        pair: inst.pair,
        world: inst.world.clone(),
        goal: inst.goal,
        params: ModelParams::default(),
        // The leader-follower actions only: the bound must hold below
        // every plan, and these small rooms need no descent actions.
        guide: None,
        clearance: None,
        memo: Default::default(),
    };
    let mut engine = AStar::new();
    engine.set_keep_first_path(true);
    let out = engine.solve(&model, inst.start, bound, &mut Expansions(200_000));
    assert_eq!(out.status, Status::Reached);
    let actions = Arc::new(out.actions.clone());
    let mut a = OpenLoop {
        actions: actions.clone(),
        side: Side::A,
    };
    let mut b = OpenLoop {
        actions,
        side: Side::B,
    };
    let (sum, trace) = simulate(inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
    let finish = sum
        .outcome
        .finish_time()
        .expect("the plan reaches the goal");
    assert_eq!(finish as usize, out.actions.len());
    (out.actions, trace, finish)
}

/// On these instances A*'s plan takes exactly `ceil(bound)` steps: no
/// motion at all (continuous, any velocities) finishes in fewer whole steps,
/// so the plan is optimal whatever the key merging pruned, and the bound
/// is checked against the true optimum at every state of the plan.
#[test]
fn the_bound_is_below_the_rest_of_a_provably_optimal_plan() {
    for (speed, turn) in [([8.0, 8.0], false), ([8.0, 8.0], true)] {
        let inst = small_room(speed, turn);
        inst.validate().unwrap();
        let bound = PairLowerBound::new(&inst, 0.1, &BoundParams::default());
        let lb = bound.estimate(&inst.start);
        let (_, trace, finish) = optimal_plan(&inst, &bound);
        assert_eq!(
            finish,
            lb.ceil() as u64,
            "speed {speed:?} turn {turn}: bound {lb}"
        );
        assert_below_trace(&bound, &trace, finish);
        if !turn {
            // Here the tie is what makes the bound meet the optimum: the
            // robots alone would allow a shorter time.
            let p = bound.parts(&inst.start);
            assert!(p.decoupled().ceil() < finish as f64, "{p:?}");
        }
    }
}

/// With the corner cache (`BoundParams::cache_cell`) the bound stays below
/// the truth (the optimal plans and a search run) and close to the exact one.
#[test]
fn the_cached_bound_is_admissible_and_close_to_the_exact_one() {
    let cached = BoundParams {
        cache_cell: Some(5.0),
        ..BoundParams::default()
    };
    for turn in [false, true] {
        let inst = small_room([8.0, 8.0], turn);
        let exact = PairLowerBound::new(&inst, 0.1, &BoundParams::default());
        let (_, trace, finish) = optimal_plan(&inst, &exact);
        let with_cache = PairLowerBound::new(&inst, 0.1, &cached);
        assert_below_trace(&with_cache, &trace, finish);
    }
    let inst = file::named("fig8").unwrap().instance;
    let exact = PairLowerBound::new(&inst, 0.1, &BoundParams::default());
    let with_cache = PairLowerBound::new(&inst, 0.1, &cached);
    let mut n = 0;
    for i in 0..40 {
        for j in 0..30 {
            let m = Point::new(20.0 + 14.0 * f64::from(i), 20.0 + 12.0 * f64::from(j));
            let a = 0.3 * f64::from(i + 40 * j);
            let u = ladder::model::Vector::new(a.cos(), a.sin()) * 50.0;
            let s = PairState::new(m - u, m + u);
            if inst.world.check_state(&inst.pair, &s).is_some() {
                continue;
            }
            n += 1;
            let (e, c) = (exact.estimate(&s), with_cache.estimate(&s));
            assert!(
                c >= e - 3.5 && c <= e + 1e-6,
                "{s:?}: cached {c}, exact {e}"
            );
        }
    }
    assert!(n > 300);
}

#[test]
fn the_bound_is_below_the_rest_of_the_default_search_run() {
    {
        let inst = file::named("fig8-rotate").unwrap().instance;
        let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
        let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
        let config = SimConfig {
            step_limit: 3_000,
            ..SimConfig::default()
        };
        let (sum, trace) = simulate(&inst, &config, [&mut a, &mut b]).unwrap();
        let finish = sum.outcome.finish_time().expect("the search reaches");
        let bound = PairLowerBound::new(&inst, 0.1, &BoundParams::default());
        assert_below_trace(&bound, &trace, finish);
    }
}

/// The scene turned by `quarters` quarter turns about the origin.
fn turned(inst: &Instance, quarters: u32) -> Instance {
    let t = |p: Point| (0..quarters).fold(p, |q, _| Point::new(-q.y, q.x));
    let mut world = World::free();
    if let Some(b) = inst.world.bounds {
        let (u, v) = (t(b.min), t(b.max));
        world.bounds = Bounds::new(u.inf(&v), u.sup(&v));
    }
    for o in &inst.world.obstacles {
        let pts: Vec<Point> = o.vertices().iter().map(|p| t(*p)).collect();
        world.obstacles.push(Obstacle::convex_hull(&pts).unwrap());
    }
    Instance {
        pair: inst.pair,
        world,
        start: PairState::new(t(inst.start.pos[0]), t(inst.start.pos[1])),
        goal: PairState::new(t(inst.goal.pos[0]), t(inst.goal.pos[1])),
    }
}

/// The bound does not depend on how the scene is turned, although the
/// punctures' rays (always vertical) then cross other segments: the start
/// and goal segments' words, which tie the robots' classes together, must
/// be right for the values to agree. Checked at the start and at states
/// spread over the room, in fig8 and in a scene with two islands.
#[test]
fn the_bound_does_not_depend_on_the_direction_of_the_rays() {
    let mut two = file::named("fig8").unwrap().instance;
    two.world.obstacles[0] =
        Obstacle::rectangle(Point::new(250.0, 250.0), Point::new(330.0, 330.0)).unwrap();
    two.world
        .obstacles
        .push(Obstacle::rectangle(Point::new(270.0, 60.0), Point::new(340.0, 140.0)).unwrap());
    two.start = PairState::new(Point::new(100.0, 250.0), Point::new(180.0, 190.0));
    two.goal = PairState::new(Point::new(500.0, 120.0), Point::new(440.0, 200.0));
    for inst in [
        file::named("fig8").unwrap().instance,
        file::named("fig8-rotate").unwrap().instance,
        two,
    ] {
        inst.validate().unwrap();
        let bounds: Vec<PairLowerBound> = (0..4)
            .map(|q| PairLowerBound::new(&turned(&inst, q), 0.1, &BoundParams::default()))
            .collect();
        let mut states = vec![inst.start];
        for i in 0..12 {
            for j in 0..8 {
                let m = Point::new(60.0 + 40.0 * f64::from(i), 40.0 + 45.0 * f64::from(j));
                let a = 0.4 * f64::from(i * 8 + j);
                let u = ladder::model::Vector::new(a.cos(), a.sin()) * 50.0;
                let s = PairState::new(m - u, m + u);
                if inst.world.check_state(&inst.pair, &s).is_none() {
                    states.push(s);
                }
            }
        }
        assert!(states.len() > 40);
        for s in &states {
            let want = bounds[0].estimate(s);
            for q in 1..4 {
                let t = turned(
                    &Instance {
                        start: *s,
                        ..inst.clone()
                    },
                    q,
                )
                .start;
                let got = bounds[q as usize].estimate(&t);
                assert!(
                    (got - want).abs() < 1e-6 * want.max(1.0),
                    "{} quarter turns, state {s:?}: {got} vs {want}",
                    q
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// In free space, along ALG1's runs (which reach the goal on the paper's
    /// Fig. 2 instances), the bound never exceeds the rest of the run.
    #[test]
    fn the_bound_never_exceeds_the_rest_of_an_alg1_run(
        alpha in 0.0..=90.0f64, length in 0.0..300.0f64, k in 0.3..5.0f64,
    ) {
        let f = Fig2::paper(alpha, length, k);
        let inst = f.instance().unwrap();
        let (mut a, mut b) = alg1_pair(&f, &Alg1Params::default());
        let (sum, trace) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
        prop_assume!(matches!(sum.outcome, Outcome::Reached { .. }));
        let finish = sum.outcome.finish_time().unwrap();
        let bound = PairLowerBound::new(&inst, 0.1, &BoundParams::default());
        for st in &trace.steps {
            let s = PairState { pos: st.pos };
            prop_assert!(bound.estimate(&s) <= (finish - st.t) as f64 + 1e-9, "t = {}", st.t);
        }
    }
}
