//! The dense fast path, `DenseAStar`, against the generic engine, `AStar`:
//! the same plan (status, actions, cost, expansions, generated successors)
//! on every problem, with consistent, inconsistent and inadmissible
//! heuristics, weights, budgets, and one engine reused across problems of
//! different sizes.

mod common;

use common::{Grid, MAZE, OPEN};
use planners::{
    AStar, DenseAStar, DenseDomain, Expansions, Heuristic, Plan, Status, Unlimited, Zero,
};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

impl DenseDomain for Grid {
    fn index_bound(&self) -> usize {
        (self.width * self.height) as usize
    }
    fn index(&self, &(x, y): &(i32, i32)) -> usize {
        (y * self.width + x) as usize
    }
    fn state(&self, index: usize) -> (i32, i32) {
        let i = index as i32;
        (i % self.width, i / self.width)
    }
}

/// A random grid of `width x height` with start and goal on free cells.
fn random_problem(
    rng: &mut ChaCha8Rng,
    width: i32,
    height: i32,
    density: f64,
) -> (Grid, (i32, i32)) {
    let blocked: Vec<bool> = (0..width * height)
        .map(|_| rng.random_range(0.0..1.0) < density)
        .collect();
    let mut g = Grid {
        width,
        height,
        blocked,
        goal: (0, 0),
    };
    let mut cell = |g: &mut Grid| {
        let c = (rng.random_range(0..width), rng.random_range(0..height));
        g.blocked[(c.1 * width + c.0) as usize] = false;
        c
    };
    let start = cell(&mut g);
    g.goal = cell(&mut g);
    (g, start)
}

/// Per-cell factors drawn once: `octile * factor` is admissible and
/// inconsistent for factors in `[0, 1]`, inadmissible above.
fn factors(rng: &mut ChaCha8Rng, g: &Grid, max: f64) -> Vec<f64> {
    (0..g.index_bound())
        .map(|_| rng.random_range(0.0..max))
        .collect()
}

/// Both engines on one problem; the plans must be equal.
fn both<H: Heuristic<(i32, i32)>>(
    dense: &mut DenseAStar<Grid>,
    weight: f64,
    g: &Grid,
    start: (i32, i32),
    h: &H,
    budget: Option<u64>,
) -> Plan<u8> {
    let mut generic = AStar::with_weight(weight);
    let (a, b) = match budget {
        None => (
            dense.solve(g, start, h, &mut Unlimited),
            generic.solve(g, start, h, &mut Unlimited),
        ),
        Some(n) => (
            dense.solve(g, start, h, &mut Expansions(n)),
            generic.solve(g, start, h, &mut Expansions(n)),
        ),
    };
    assert_eq!(a, b, "dense and generic differ");
    assert_eq!(a.cost.to_bits(), b.cost.to_bits());
    a
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// The octile heuristic (consistent), plain and weighted, with and
    /// without a budget; one dense engine for several grids of different
    /// sizes (the arrays grow and are reused, never cleared).
    #[test]
    fn dense_plans_equal_generic_plans(
        seed in any::<u64>(),
        density in 0.0..0.45_f64,
        weight in prop::sample::select(vec![1.0, 1.5, 3.0]),
        budget in prop::option::of(0_u64..60),
    ) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut dense = DenseAStar::with_weight(weight);
        for _ in 0..4 {
            let (w, hgt) = (rng.random_range(1..24), rng.random_range(1..18));
            let (g, start) = random_problem(&mut rng, w, hgt, density);
            let h = |s: &(i32, i32)| g.octile(s);
            let plan = both(&mut dense, weight, &g, start, &h, budget);
            if budget.is_none() && plan.status == Status::Reached && weight == 1.0 {
                let exact = common::dijkstra_cost(&g, start).unwrap();
                prop_assert!((plan.cost - exact).abs() < 1e-9);
            }
            let reachable = common::dijkstra_cost(&g, start).is_some();
            if plan.status == Status::Unreachable || budget.is_none() {
                prop_assert_eq!(plan.status == Status::Unreachable, !reachable);
            }
        }
    }

    /// Inconsistent (admissible) and inadmissible heuristics: pathmax
    /// raises estimates and closed states are re-opened, in both engines
    /// alike.
    #[test]
    fn dense_reopens_as_generic_does(
        seed in any::<u64>(),
        density in 0.0..0.35_f64,
        max_factor in prop::sample::select(vec![1.0, 3.0]),
    ) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let mut dense = DenseAStar::new();
        for _ in 0..3 {
            let (g, start) = random_problem(&mut rng, 20, 14, density);
            let f = factors(&mut rng, &g, max_factor);
            let h = |s: &(i32, i32)| g.octile(s) * f[g.index(s)];
            let plan = both(&mut dense, 1.0, &g, start, &h, None);
            if plan.status == Status::Reached && max_factor <= 1.0 {
                let exact = common::dijkstra_cost(&g, start).unwrap();
                prop_assert!((plan.cost - exact).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn inconsistent_heuristics_do_reopen_states() {
    // The property above must exercise re-opening: on these seeds the
    // generic engine expands some state twice.
    let mut reexpanded = 0;
    for seed in 0..40 {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let (g, start) = random_problem(&mut rng, 20, 14, 0.2);
        let f = factors(&mut rng, &g, 3.0);
        let h = |s: &(i32, i32)| g.octile(s) * f[g.index(s)];
        let mut generic = AStar::new();
        generic.solve(&g, start, &h, &mut Unlimited);
        if generic.stats().expanded as usize > generic.closed().count() {
            reexpanded += 1;
        }
        both(&mut DenseAStar::new(), 1.0, &g, start, &h, None);
    }
    assert!(reexpanded >= 5, "only {reexpanded} of 40 re-expand");
}

#[test]
fn statuses_and_lists_of_the_dense_engine() {
    let (g, start) = Grid::parse(MAZE);
    let h = |s: &(i32, i32)| g.octile(s);
    let mut dense = DenseAStar::new();
    let out = both(&mut dense, 1.0, &g, start, &h, Some(3));
    assert_eq!(
        (out.status, out.stats.expanded),
        (Status::BudgetExhausted, 3)
    );
    let out = both(&mut dense, 1.0, &g, start, &h, None);
    assert_eq!(out.status, Status::Reached);
    assert_eq!(out.cost, common::dijkstra_cost(&g, start).unwrap());
    // The tables of the last search: the start expanded, the goal reached
    // and not expanded.
    assert!(dense.is_closed(&g, &start) && !dense.is_closed(&g, &g.goal));
    assert_eq!(dense.g(&g, &g.goal), Some(out.cost));
    assert_eq!(dense.g(&g, &start), Some(0.0));
    // Start on the goal: no expansion, no action.
    let out = both(&mut dense, 1.0, &g, g.goal, &h, None);
    assert_eq!(
        (out.status, out.cost, out.stats.expanded),
        (Status::Reached, 0.0, 0)
    );
    assert!(out.actions.is_empty());
    // A walled-in goal: unreachable, after every reachable state.
    let mut walled = Grid::parse(OPEN).0;
    let (gx, gy) = walled.goal;
    for (dx, dy) in common::DIRS {
        walled.blocked[((gy + dy) * walled.width + gx + dx) as usize] = true;
    }
    let out = both(&mut dense, 1.0, &walled, (1, 1), &Zero, None);
    assert_eq!(out.status, Status::Unreachable);
    assert_eq!(
        out.stats.expanded as usize,
        common::free_cells(&walled).len() - 1
    );
    // The earlier search's tables are gone.
    assert_eq!(dense.g(&walled, &walled.goal), None);
}

#[test]
fn plans_are_the_actions_of_a_path_of_their_cost() {
    let (g, start) = Grid::parse(MAZE);
    let h = |s: &(i32, i32)| g.octile(s);
    let out = DenseAStar::new().solve(&g, start, &h, &mut Unlimited);
    let (mut at, mut cost) = (start, 0.0);
    for &a in &out.actions {
        let (dx, dy) = common::DIRS[a as usize];
        at = (at.0 + dx, at.1 + dy);
        assert!(g.free(at.0, at.1));
        cost += if dx != 0 && dy != 0 {
            std::f64::consts::SQRT_2
        } else {
            1.0
        };
    }
    assert_eq!(at, g.goal);
    assert!((cost - out.cost).abs() < 1e-9);
}
