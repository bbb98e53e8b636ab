//! The offline search: optimality, the documented tie-break, weighted A*,
//! statuses, and the readable lists of the stepping engine.

mod common;

use common::{Grid, MAZE, OPEN};
use planners::{
    AStar, Expansions, Status, Step, Stop, Unlimited, Weighted, Zero, astar, weighted_astar,
};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn random_grid(seed: u64, density: f64) -> Grid {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (width, height) = (16, 12);
    let mut blocked: Vec<bool> = (0..width * height)
        .map(|_| rng.random_range(0.0..1.0) < density)
        .collect();
    blocked[0] = false;
    let goal = (width - 1, height - 1);
    blocked[(goal.1 * width + goal.0) as usize] = false;
    Grid {
        width,
        height,
        blocked,
        goal,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A* with the octile heuristic finds the cost Dijkstra finds.
    #[test]
    fn astar_matches_dijkstra(seed in any::<u64>(), density in 0.0..0.4_f64) {
        let g = random_grid(seed, density);
        let h = |s: &(i32, i32)| g.octile(s);
        let mut engine = AStar::new();
        let a = engine.solve(&g, (0, 0), &h, &mut Unlimited);
        // Dijkstra twice: the crate's engine with h = 0, and the tests' own.
        let d = astar(&g, (0, 0), &Zero);
        prop_assert_eq!(a.status, d.status);
        prop_assert_eq!(a.status == Status::Reached, common::dijkstra_cost(&g, (0, 0)).is_some());
        if a.status == Status::Reached {
            prop_assert!((a.cost - d.cost).abs() < 1e-9);
            prop_assert!((a.cost - common::dijkstra_cost(&g, (0, 0)).unwrap()).abs() < 1e-9);
            // A consistent heuristic never makes A* expand a node above the
            // optimum. (Comparing expansion counts with Dijkstra's is not a
            // theorem: ties at f = C* may be broken either way.)
            for id in engine.closed() {
                prop_assert!(engine.f(id) <= a.cost + 1e-9);
            }
        } else {
            prop_assert_eq!(a.status, Status::Unreachable);
        }
    }

    /// Weighted A* stays within its weight of the optimum.
    #[test]
    fn weighted_astar_is_bounded(seed in any::<u64>(), w in 1.0..3.0_f64) {
        let g = random_grid(seed, 0.25);
        let h = |s: &(i32, i32)| g.octile(s);
        let opt = astar(&g, (0, 0), &h);
        let wa = weighted_astar(&g, (0, 0), &h, w);
        prop_assert_eq!(opt.status, wa.status);
        if opt.status == Status::Reached {
            prop_assert!(wa.cost <= w * opt.cost + 1e-9);
            prop_assert!(wa.cost >= opt.cost - 1e-9);
        }
    }
}

#[test]
fn tie_break_prefers_larger_g_so_an_open_grid_costs_one_expansion_per_step() {
    let rows = [
        "S.........",
        "..........",
        "..........",
        "..........",
        ".........G",
    ];
    let (g, start) = Grid::parse(&rows);
    let out = astar(&g, start, &|s: &(i32, i32)| g.octile(s));
    assert_eq!(out.status, Status::Reached);
    assert_eq!(out.actions.len(), 9);
    assert_eq!(out.stats.expanded, 9);
}

#[test]
fn statuses_of_offline_search() {
    let (g, start) = Grid::parse(MAZE);
    let h = |s: &(i32, i32)| g.octile(s);
    let out = AStar::new().solve(&g, start, &h, &mut Expansions(3));
    assert_eq!(
        (out.status, out.stats.expanded),
        (Status::BudgetExhausted, 3)
    );
    assert!(out.actions.is_empty());
    let out = astar(&g, g.goal, &h);
    assert_eq!(
        (out.status, out.cost, out.actions.len()),
        (Status::Reached, 0.0, 0)
    );
    let mut walled = Grid::parse(OPEN).0;
    let (gx, gy) = walled.goal;
    for (dx, dy) in common::DIRS {
        let i = ((gy + dy) * walled.width + gx + dx) as usize;
        walled.blocked[i] = true;
    }
    let out = astar(&walled, (1, 1), &|s: &(i32, i32)| walled.octile(s));
    assert_eq!(out.status, Status::Unreachable);
}

#[test]
fn stepping_engine_exposes_its_lists() {
    let (g, start) = Grid::parse(MAZE);
    let h = |s: &(i32, i32)| g.octile(s);
    let mut e = AStar::new();
    e.init(&g, start, &h);
    let mut expanded = 0;
    loop {
        match e.step(&g, &h) {
            Step::Expanded(id) => {
                expanded += 1;
                assert!(e.node(id).closed);
                assert_eq!(
                    e.closed().count(),
                    expanded,
                    "consistent h: no re-expansion"
                );
                assert_eq!(e.open().count() + expanded, e.len());
                // Every open node's f is at least the f of the node expanded.
                let f = e.f(id);
                assert!(e.open().all(|o| e.f(o) >= f - 1e-9));
            }
            Step::Goal(id) => {
                assert!(e.node(id).goal);
                let path = e.path(id);
                assert_eq!(path.len(), e.node(id).depth as usize);
                assert_eq!(e.find(&g.goal), Some(id));
                break;
            }
            other => panic!("unexpected {other:?}"),
        }
    }
    assert_eq!(e.stats().expanded as usize, expanded);
    // run() from scratch agrees with stepping.
    e.init(&g, start, &h);
    let Stop::Goal(id) = e.run(&g, &h, &mut Unlimited) else {
        panic!("goal expected");
    };
    assert_eq!(e.stats().expanded as usize, expanded);
    assert_eq!(e.best_open(), Some(id));
}

#[test]
fn weighted_heuristic_combinator_gives_a_bounded_plan_too() {
    let (g, start) = Grid::parse(MAZE);
    let h = |s: &(i32, i32)| g.octile(s);
    let opt = astar(&g, start, &h).cost;
    let a = weighted_astar(&g, start, &h, 2.0);
    let b = astar(
        &g,
        start,
        &Weighted {
            heuristic: h,
            weight: 2.0,
        },
    );
    for out in [a, b] {
        assert_eq!(out.status, Status::Reached);
        assert!(out.cost <= 2.0 * opt + 1e-9 && out.cost >= opt - 1e-9);
    }
}
