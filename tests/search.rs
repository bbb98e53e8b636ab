//! The ladder search model, its heuristic and the search policies.

use ladder::model::{PairState, Point, Side, Vector};
use ladder::paper::sec3::alg1_pair;
use ladder::policy::{Alg1, Alg1Params};
use ladder::scenario::Fig2;
use ladder::scenario::file;
use ladder::search::{
    LadderModel, ModelParams, OpenLoop, PairBound, SearchConfig, SearchPolicy, central_pair,
};
use ladder::sim::{Instance, Outcome, SimConfig, Trace, simulate};
use ladder::world::CheckParams;
use planners::{Domain, Successor};
use proptest::prelude::*;
use std::sync::Arc;

fn model_of(inst: &Instance) -> LadderModel {
    LadderModel {
        pair: inst.pair,
        world: inst.world.clone(),
        goal: inst.goal,
        params: ModelParams::default(),
        guide: None,
        clearance: None,
        memo: Default::default(),
    }
}

fn search_run(inst: &Instance, partner_speeds: [f64; 2]) -> (ladder::sim::RunSummary, Trace) {
    let mut a = SearchPolicy::new(SearchConfig::default(), partner_speeds[0]);
    let mut b = SearchPolicy::new(SearchConfig::default(), partner_speeds[1]);
    let config = SimConfig {
        step_limit: 3_000,
        ..SimConfig::default()
    };
    simulate(inst, &config, [&mut a, &mut b]).unwrap()
}

/// An independent re-check of a successful run: offsets at every instant
/// and collisions on a substep four times finer than the simulator's.
fn validate(inst: &Instance, trace: &Trace) {
    let mut fine = inst.world.clone();
    fine.check = CheckParams {
        substeps: fine.check.substeps * 4,
    };
    for w in trace.steps.windows(2) {
        let (s0, s1) = (PairState { pos: w[0].pos }, PairState { pos: w[1].pos });
        assert!(
            s1.offset(inst.pair.ladder_length) <= 10.0,
            "offset at t = {}",
            w[1].t
        );
        assert!(
            fine.check_step(&inst.pair, &s0, &s1).is_none(),
            "collision at t = {}",
            w[1].t
        );
    }
}

#[test]
fn successors_are_replayed_by_the_simulator_step_for_step() {
    for inst in [
        file::named("fig8").unwrap().instance,
        file::named("fig8-rotate").unwrap().instance,
        Fig2::paper(30.0, 200.0, 3.0).instance().unwrap(),
    ] {
        let model = model_of(&inst);
        let mut out: Vec<Successor<PairState, [ladder::model::Vector; 2]>> = Vec::new();
        model.successors(&inst.start, &mut out);
        assert!(!out.is_empty());
        for s in &out {
            let plan = Arc::new(vec![s.action]);
            let mut a = OpenLoop {
                actions: plan.clone(),
                side: Side::A,
            };
            let mut b = OpenLoop {
                actions: plan,
                side: Side::B,
            };
            let config = SimConfig {
                step_limit: 1,
                ..SimConfig::default()
            };
            let (sum, trace) = simulate(&inst, &config, [&mut a, &mut b]).unwrap();
            assert_eq!(sum.clamps, [0, 0], "an action exceeds a speed");
            assert_eq!(
                trace.steps[1].pos, s.state.pos,
                "model and simulator disagree"
            );
            assert!(!matches!(
                sum.outcome,
                Outcome::Collision { .. } | Outcome::OffsetExceeded { .. }
            ));
        }
    }
}

#[test]
fn alg1_collides_on_both_fig8_scenarios() {
    for inst in [
        file::named("fig8").unwrap().instance,
        file::named("fig8-rotate").unwrap().instance,
    ] {
        let mut a = Alg1::new(Alg1Params::default(), 1.0);
        let mut b = Alg1::new(Alg1Params::default(), 1.0);
        let (sum, _) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
        assert!(
            matches!(sum.outcome, Outcome::Collision { .. }),
            "{:?}",
            sum.outcome
        );
    }
}

#[test]
fn distributed_search_reaches_the_goal_on_both_fig8_scenarios_and_the_run_validates() {
    for inst in [
        file::named("fig8").unwrap().instance,
        file::named("fig8-rotate").unwrap().instance,
    ] {
        let (sum, trace) = search_run(&inst, [1.0, 1.0]);
        let t = sum
            .outcome
            .finish_time()
            .unwrap_or_else(|| panic!("{:?}", sum.outcome));
        // Never faster than the admissible bound.
        let bound = PairBound::new(
            &inst.pair,
            &inst.world,
            &inst.goal,
            0.1,
            5.0,
            &inst.start.pos,
        );
        assert!(bound.estimate(&inst.start) <= t as f64);
        validate(&inst, &trace);
    }
}

#[test]
fn distributed_search_is_deterministic() {
    let inst = file::named("fig8-rotate").unwrap().instance;
    assert_eq!(search_run(&inst, [1.0, 1.0]), search_run(&inst, [1.0, 1.0]));
}

#[test]
fn centralized_search_with_the_same_model_moves_like_two_identical_distributed_robots() {
    let inst = Fig2::paper(45.0, 200.0, 2.0).instance().unwrap();
    let (a, b) = central_pair(SearchConfig::default(), [1.0, 2.0]);
    let (mut a, mut b) = (a, b);
    let (central, ct) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
    let (distributed, dt) = search_run(&inst, [2.0, 1.0]);
    assert_eq!(central.outcome, distributed.outcome);
    assert_eq!(ct, dt);
}

#[test]
fn two_search_robots_finish_with_a_partner_speed_off_by_nine() {
    // Paper Fig. 6: k = 1/3, both believe k* = 3 (A: v_B = 3, B: v_A = 1/9).
    let f = Fig2::paper(30.0, 200.0, 1.0 / 3.0);
    let inst = f.instance().unwrap();
    let (sum, trace) = search_run(&inst, [3.0, 1.0 / 9.0]);
    assert!(sum.outcome.finish_time().is_some(), "{:?}", sum.outcome);
    validate(&inst, &trace);
}

/// In free space the default heuristic is the cost-to-go field
/// (`HeuristicKind::Auto`, `free_nodes` 50,000): on instances of the short
/// calibration grid where the ladder turns by 175 and 165 degrees within
/// a path of 150 and 250 (k = 1), the default search finishes no later
/// than ALG1. The heuristic of free space before (`PairBound` with the
/// rotation gain) took 319 and 301 steps there (ALG1: 178 and 269), and
/// does so here too.
#[test]
fn default_search_turns_the_ladder_within_a_short_path_no_later_than_alg1() {
    use ladder::paper::sec5::fig5_pairs_on;
    use ladder::search::heuristic::HeuristicKind;
    let grid = [Fig2::paper(2.5, 150.0, 1.0), Fig2::paper(7.5, 250.0, 1.0)];
    let rows = fig5_pairs_on(&grid, &SearchConfig::default()).unwrap();
    let mut old = SearchConfig::default();
    old.heuristic.kind = HeuristicKind::Admissible;
    let old_rows = fig5_pairs_on(&grid, &old).unwrap();
    for (r, o) in rows.iter().zip(&old_rows) {
        let (alg1, search) = (r.alg1.unwrap(), r.search.unwrap());
        assert!(
            search <= alg1,
            "L {} alpha {}: search {search}, ALG1 {alg1}",
            r.length,
            r.alpha_deg
        );
        assert!(
            o.search.unwrap() > alg1 + 15,
            "the old heuristic: {:?}",
            o.search
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// The admissible bound never exceeds the time of a feasible motion
    /// (ALG1's, which reaches the goal on these instances). Free space only;
    /// obstacles: `pair_bound_never_exceeds_the_optimal_plan_around_an_obstacle`.
    #[test]
    fn pair_bound_never_exceeds_a_feasible_finish_time(
        alpha in 0.0..=90.0f64, length in 0.0..300.0f64, k in 0.3..5.0f64,
    ) {
        let f = Fig2::paper(alpha, length, k);
        let inst = f.instance().unwrap();
        let (mut a, mut b) = alg1_pair(&f, &Alg1Params::default());
        let (sum, trace) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
        let t = sum.outcome.finish_time().unwrap() as f64;
        let bound = PairBound::new(&inst.pair, &inst.world, &inst.goal, 0.1, 5.0, &inst.start.pos);
        // Along the whole run: from the state at t', the rest takes t - t'.
        for st in &trace.steps {
            let s = PairState { pos: st.pos };
            prop_assert!(bound.estimate(&s) <= t - st.t as f64 + 1e-9, "t' = {}", st.t);
        }
    }
}

/// Whether the segment `p q` passes through the open box `(lo, hi)`.
fn crosses_box(p: Point, q: Point, lo: Point, hi: Point) -> bool {
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    let d = q - p;
    for (pc, dc, l, h) in [(p.x, d.x, lo.x, hi.x), (p.y, d.y, lo.y, hi.y)] {
        if dc.abs() < 1e-15 {
            if pc <= l || pc >= h {
                return false;
            }
        } else {
            let (a, b) = ((l - pc) / dc, (h - pc) / dc);
            t0 = t0.max(a.min(b));
            t1 = t1.min(a.max(b));
            if t0 >= t1 {
                return false;
            }
        }
    }
    t1 - t0 > 1e-12
}

/// The shortest path of a point from `p` to `q` around the box `(lo, hi)`:
/// Dijkstra on the visibility graph of `p`, `q` and the four corners.
fn around_box(p: Point, q: Point, lo: Point, hi: Point) -> f64 {
    let pts = [p, q, lo, Point::new(hi.x, lo.y), hi, Point::new(lo.x, hi.y)];
    let mut dist = [f64::INFINITY; 6];
    let mut done = [false; 6];
    dist[0] = 0.0;
    while let Some(u) = (0..6)
        .filter(|&i| !done[i])
        .min_by(|&a, &b| dist[a].total_cmp(&dist[b]))
    {
        done[u] = true;
        for v in 0..6 {
            if !done[v] && !crosses_box(pts[u], pts[v], lo, hi) {
                dist[v] = dist[v].min(dist[u] + (pts[v] - pts[u]).norm());
            }
        }
    }
    dist[1]
}

/// A small instance with one square post `post` (min, max) in a bounded box.
fn post_instance(
    ladder: f64,
    radius: f64,
    start: PairState,
    goal: PairState,
    post: (Point, Point),
) -> Instance {
    let mut world = ladder::world::World::bounded(
        ladder::world::Bounds::new(Point::new(-60.0, -60.0), Point::new(60.0, 60.0)).unwrap(),
    );
    world
        .obstacles
        .push(ladder::world::Obstacle::rectangle(post.0, post.1).unwrap());
    let robot = ladder::model::Robot {
        radius,
        max_speed: 1.0,
    };
    let inst = Instance {
        pair: ladder::model::Pair {
            robots: [robot; 2],
            ladder_length: ladder,
        },
        world,
        start,
        goal,
    };
    inst.validate().unwrap();
    inst
}

/// The optimal plan of the search model on `inst` (one post, both robots of
/// speed 1), by offline A* (`planners::AStar`, keeping each key's first
/// path as `offline_plan` does) with an estimate written here, independent
/// of `PairBound`: the larger of each robot's shortest path around the post
/// grown by `r / sqrt 2` (a square inside the region the disk centre cannot
/// enter) less the finish tolerance, and the wrapped turn (less the turn the
/// tolerance allows) times `(l - 2r) / 2`. Both are admissible and
/// consistent (each changes by at most one per step of the model), so A*
/// is optimal over the keys.
///
/// "Optimal" means: over the model's 90 actions per step, with states
/// merged when their keys agree at cell 1 (midpoint cell 1, direction 2
/// degrees, stretch 1) and each key represented by the first state A*
/// reached it with. On `post` the same length comes out at cell 0.5.
fn optimal_plan(inst: &Instance, post: Option<(Point, Point)>) -> Vec<ladder::search::PairAction> {
    let tol = ModelParams::default().finish_tolerance;
    let mut model = model_of(inst);
    model.params.key = ladder::search::KeyParams {
        cell: 1.0,
        angle_deg: 2.0,
        stretch: 1.0,
    };
    let r = inst.pair.robots[0].radius;
    let grow = Vector::new(1.0, 1.0) * (r / 2f64.sqrt());
    // Without a post, a box far away that no straight line crosses.
    let far = (Point::new(1e6, 1e6), Point::new(1e6 + 1.0, 1e6 + 1.0));
    let (lo, hi) = post.map_or(far, |(lo, hi)| (lo - grow, hi + grow));
    let arm = inst.pair.ladder_length - 2.0 * r;
    let slack = (2.0 * tol / arm).asin();
    let goal = inst.goal;
    let h = move |s: &PairState| {
        let walk = (0..2)
            .map(|i| (around_box(s.pos[i], goal.pos[i], lo, hi) - tol).max(0.0))
            .fold(0.0, f64::max);
        let (ab, gab) = (s.pos[1] - s.pos[0], goal.pos[1] - goal.pos[0]);
        let turn = (ab.x * gab.y - ab.y * gab.x).atan2(ab.dot(&gab)).abs();
        walk.max((turn - slack).max(0.0) * arm / 2.0)
    };
    let mut engine = planners::AStar::new();
    engine.set_keep_first_path(true);
    let out = engine.solve(&model, inst.start, &h, &mut planners::Expansions(200_000));
    assert_eq!(out.status, planners::Status::Reached, "{:?}", out.stats);
    out.actions
}

/// The admissible bound never exceeds the remaining length of the optimal
/// plan at any state along it, on small instances where a post forces the
/// plan around it: `post` (the ladder translates along its axis, the post on
/// that line: 34 steps, 30 without the post) and `turn-past-post` (from the
/// left of the post to a vertical ladder just right of it: 28 steps, 25
/// without). The plan is replayed in the simulator, so its remaining length
/// is the time of a feasible motion from each of its states; the bound is
/// built with field cells 1 and 5 (the robots' default).
#[test]
fn pair_bound_never_exceeds_the_optimal_plan_around_an_obstacle() {
    let p = Point::new;
    let post = (p(-2.0, -2.0), p(2.0, 2.0));
    let cases = [
        (
            "post",
            post_instance(
                10.0,
                3.0,
                PairState::new(p(-20.0, 0.0), p(-10.0, 0.0)),
                PairState::new(p(10.0, 0.0), p(20.0, 0.0)),
                post,
            ),
        ),
        (
            "turn-past-post",
            post_instance(
                12.0,
                3.0,
                PairState::new(p(-20.0, 0.0), p(-8.0, 0.0)),
                PairState::new(p(4.0, -6.0), p(4.0, 6.0)),
                post,
            ),
        ),
    ];
    for (name, inst) in cases {
        let plan = optimal_plan(&inst, Some(post));
        let n = plan.len();
        // The post matters: without it the optimal plan is shorter.
        let free = Instance {
            world: ladder::world::World::bounded(inst.world.bounds.unwrap()),
            ..inst.clone()
        };
        let free_n = optimal_plan(&free, None).len();
        assert!(n > free_n, "{name}: {n} steps, {free_n} without the post");
        // Replay: the plan is a feasible motion that ends at the goal at t = n.
        let actions = Arc::new(plan);
        let mut a = OpenLoop {
            actions: actions.clone(),
            side: Side::A,
        };
        let mut b = OpenLoop {
            actions: actions.clone(),
            side: Side::B,
        };
        let config = SimConfig {
            step_limit: n as u64 + 1,
            ..SimConfig::default()
        };
        let (sum, trace) = simulate(&inst, &config, [&mut a, &mut b]).unwrap();
        assert_eq!(
            sum.outcome,
            Outcome::Reached {
                finish_time: n as u64
            },
            "{name}"
        );
        validate(&inst, &trace);
        for cell in [1.0, 5.0] {
            let bound = PairBound::new(
                &inst.pair,
                &inst.world,
                &inst.goal,
                0.1,
                cell,
                &inst.start.pos,
            );
            let mut tightest: f64 = 0.0;
            for st in &trace.steps {
                let s = PairState { pos: st.pos };
                let (b, rest) = (bound.estimate(&s), (n as u64 - st.t) as f64);
                assert!(
                    b <= rest + 1e-9,
                    "{name}, cell {cell}, t = {}: bound {b} > {rest}",
                    st.t
                );
                if rest > 0.0 {
                    tightest = tightest.max(b / rest);
                }
            }
            // And the check has teeth: somewhere the bound is nearly the rest.
            assert!(
                tightest > 0.9,
                "{name}, cell {cell}: at most {tightest} of the rest"
            );
        }
    }
}

#[test]
fn the_midpoint_field_sees_the_fig8_obstacle() {
    let inst = file::named("fig8").unwrap().instance;
    let bound = PairBound::new(
        &inst.pair,
        &inst.world,
        &inst.goal,
        0.1,
        5.0,
        &inst.start.pos,
    );
    let parts = bound.parts(&inst.start);
    // The midpoint (100, 200) must go around the square [250,350] x [150,250]:
    // at least 2 * |(150, 50)| + 100 = 416.2, less the field's slack.
    assert!(parts.midpoint > 400.0, "{parts:?}");
    assert!(
        parts.midpoint <= 2.0 * 150f64.hypot(50.0) + 100.0,
        "{parts:?}"
    );
    let _ = Point::origin();
}

/// TBA* on the ladder model, where keys merge nearby continuous states: the
/// agent follows the best partial path from its own state, not from the
/// representative of the path node it is on. Taking the node's stored
/// action from the agent's state collided in this corridor at t = 663.
#[test]
fn tba_robots_take_the_corridor_without_a_collision() {
    let inst = file::corridor(460.0).unwrap().instance;
    let config = SearchConfig::with_budget(ladder::search::PlannerKind::Tba, 16);
    let mut a = SearchPolicy::new(config.clone(), 1.0);
    let mut b = SearchPolicy::new(config, 1.0);
    let sim = SimConfig {
        step_limit: 4_000,
        ..SimConfig::default()
    };
    let (summary, trace) = simulate(&inst, &sim, [&mut a, &mut b]).unwrap();
    assert!(
        matches!(summary.outcome, Outcome::Reached { .. }),
        "{}",
        summary.outcome
    );
    validate(&inst, &trace);
}

/// `inst` with a wall 60 wide and 20 deep 0.4 ahead of robot `i`'s disk at
/// the start, across its step `v`.
fn with_wall_ahead(inst: &Instance, i: usize, v: Vector) -> Instance {
    let (p, r) = (inst.start.pos[i], inst.pair.robots[i].radius);
    let d = v.normalize();
    let n = Vector::new(-d.y, d.x);
    let near = p + d * (r + 0.4);
    let far = near + d * 20.0;
    let mut walled = inst.clone();
    walled.world.obstacles.push(
        ladder::world::Obstacle::convex_hull(&[
            near - n * 30.0,
            near + n * 30.0,
            far + n * 30.0,
            far - n * 30.0,
        ])
        .unwrap(),
    );
    walled
}

/// A search robot whose workspace changes between two decisions (a wall
/// put right across the step it just planned) plans for the world as it is
/// at the next decision, and keeps what it built when only the list, not
/// the obstacles, is new.
#[test]
fn a_search_robot_rebuilds_for_a_changed_workspace_and_only_then() {
    use ladder::policy::Policy;
    use ladder::world::Obstacles;
    let inst = file::named("fig8").unwrap().instance;
    let s = inst.start;
    let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    a.decide(&inst.observe(Side::A, &s, 0));
    let prep = a.preparation_ms();
    assert!(prep > 0.0);
    // The same obstacles in a new list: nothing rebuilt.
    let mut same = inst.clone();
    same.world.obstacles = Obstacles::from(inst.world.obstacles.as_slice().to_vec());
    assert_ne!(same.world.obstacles.stamp(), inst.world.obstacles.stamp());
    a.decide(&same.observe(Side::A, &s, 0));
    assert_eq!(a.preparation_ms(), prep);
    // A wall 0.4 ahead of robot B's disk (in front), across its planned step.
    let planned = a.last_plan().expect("a plan");
    let next = PairState::new(s.pos[0] + planned[0], s.pos[1] + planned[1]);
    let walled = with_wall_ahead(&inst, 1, planned[1]);
    assert!(walled.world.check_state(&inst.pair, &s).is_none());
    assert!(walled.world.check_step(&inst.pair, &s, &next).is_some());
    a.decide(&walled.observe(Side::A, &s, 0));
    let second = a.last_plan().expect("a plan");
    let after = PairState::new(s.pos[0] + second[0], s.pos[1] + second[1]);
    assert!(walled.world.check_step(&inst.pair, &s, &after).is_none());
    assert!(a.preparation_ms() > prep, "rebuilt for the new world");
}

/// The centralized planner, too, plans for the workspace as it is: a wall
/// put across the step it just planned is respected in the steps that
/// follow.
#[test]
fn a_central_planner_follows_a_changed_workspace() {
    use ladder::policy::Policy;
    let inst = file::named("fig8").unwrap().instance;
    let s = inst.start;
    let (mut a, mut b) = central_pair(SearchConfig::default(), [1.0, 1.0]);
    let va = a.decide(&inst.observe(Side::A, &s, 0));
    let vb = b.decide(&inst.observe(Side::B, &s, 0));
    let next = PairState::new(s.pos[0] + va, s.pos[1] + vb);
    // A wall 0.4 ahead of a robot's disk, across its step: of the robot
    // whose wall leaves the ladder free.
    let walled = [(1, vb), (0, va)]
        .into_iter()
        .map(|(i, v)| with_wall_ahead(&inst, i, v))
        .find(|w| w.world.check_state(&inst.pair, &s).is_none())
        .expect("a wall beside the ladder");
    assert!(walled.world.check_step(&inst.pair, &s, &next).is_some());
    // The next 40 steps in the walled world: none collides.
    let mut s = s;
    for t in 1..=40 {
        let wa = a.decide(&walled.observe(Side::A, &s, t));
        let wb = b.decide(&walled.observe(Side::B, &s, t));
        let after = PairState::new(
            ladder::sim::step_robot(s.pos[0], wa, inst.goal.pos[0]),
            ladder::sim::step_robot(s.pos[1], wb, inst.goal.pos[1]),
        );
        assert!(
            walled.world.check_step(&inst.pair, &s, &after).is_none(),
            "step {t}"
        );
        s = after;
    }
}
