//! The bundled Moving AI benchmarks (`data/movingai`) (5 maps, 1,422 rows): A* reproduces
//! every optimal length, and every real-time planner reaches every goal
//! within the move limit without ever exceeding its per-move bound.
//!
//! The data is read from `LADDER_MOVINGAI_DIR` or from `shared/movingai`
//! beside the repository; these tests fail (they do not skip) without it.

use ladder::bench::grid::{GridArgs, run_grid};
use ladder::scenario::movingai::{benchmark_pairs, data_dir, load_scen};
use planners::PlannerId as PlannerKind;

fn pairs() -> Vec<(std::path::PathBuf, std::path::PathBuf)> {
    let dir = data_dir();
    let pairs = benchmark_pairs(&dir).unwrap_or_else(|e| {
        panic!(
            "the shared Moving AI data must be at {} (or set LADDER_MOVINGAI_DIR): {e}",
            dir.display()
        )
    });
    assert_eq!(pairs.len(), 5, "five maps with their scenario files");
    pairs
}

#[test]
fn astar_reproduces_every_optimal_length() {
    let mut rows = 0;
    for (map, scen) in pairs() {
        let s = run_grid(&GridArgs::new(map, scen.clone(), PlannerKind::AStar)).unwrap();
        assert_eq!(s.problems, load_scen(&scen).unwrap().len());
        assert_eq!(s.solved, s.problems, "{}", scen.display());
        assert_eq!(s.optimal_matches, s.problems, "{}", scen.display());
        assert!(s.max_suboptimality < 1.0 + 1e-4);
        rows += s.problems;
    }
    assert_eq!(rows, 1422);
}

#[test]
fn weighted_astar_stays_within_its_weight() {
    for (map, scen) in pairs() {
        let mut args = GridArgs::new(map, scen, PlannerKind::WeightedAStar);
        args.weight = 2.0;
        let s = run_grid(&args).unwrap();
        assert_eq!(s.solved, s.problems);
        assert!(s.max_suboptimality <= 2.0 + 1e-4);
    }
}

/// Runs a real-time planner on every shared row and checks its bound.
fn real_time(planner: PlannerKind, lookahead: u64, per_move_bound: u64) {
    for (map, scen) in pairs() {
        let mut args = GridArgs::new(map, scen.clone(), planner);
        args.lookahead = lookahead;
        args.move_limit = 100_000;
        let s = run_grid(&args).unwrap();
        assert_eq!(s.solved, s.problems, "{}: {}", s.planner, scen.display());
        assert!(
            s.max_expansions_per_move <= per_move_bound,
            "{}: {} expansions in one move, bound {per_move_bound}",
            s.planner,
            s.max_expansions_per_move
        );
        assert!(s.mean_suboptimality >= 1.0 - 1e-4);
    }
}

#[test]
fn lrta_reaches_every_goal_within_its_depth_bound() {
    // Depth d expands only states within d - 1 actions: at most (2d - 1)^2
    // cells of an 8-connected grid, each once, except that the best-first
    // lookahead reopens a state when it finds a cheaper path to it (learned
    // values make the heuristic inconsistent); on these maps that adds
    // one expansion at most, hence the bound 7 * 7 + 1 at depth 4.
    real_time(PlannerKind::Lrta, 1, 1);
    real_time(PlannerKind::Lrta, 4, 7 * 7 + 1);
}

#[test]
fn rta_reaches_every_goal_within_its_depth_bound() {
    // Depth 1: the current state only. Depth 2: plus, per successor, a
    // depth-1 search that expands that successor alone.
    real_time(PlannerKind::Rta, 1, 1);
    real_time(PlannerKind::Rta, 2, 1 + 8);
}

#[test]
fn lss_lrta_reaches_every_goal_within_its_budget() {
    real_time(PlannerKind::LssLrta, 1, 1);
    real_time(PlannerKind::LssLrta, 16, 16);
}

#[test]
fn rtaa_reaches_every_goal_within_its_budget() {
    real_time(PlannerKind::Rtaa, 1, 1);
    real_time(PlannerKind::Rtaa, 16, 16);
}

#[test]
fn exact_distance_field_is_a_perfect_heuristic_on_every_tenth_row() {
    // heuristics::DistanceField plugs into the planners' A* as a closure.
    // With the exact cost as heuristic A* expands only states on optimal
    // paths (f = optimal up to rounding).
    use heuristics::{Connectivity, DistanceField};
    use ladder::bench::grid::{Cell, GridDomain, matches_optimal};
    use ladder::scenario::movingai::load_map;
    use planners::{AStar, Unlimited};
    let mut engine = AStar::new();
    for (map, scen) in pairs() {
        let grid = load_map(&map).unwrap();
        let mut domain = GridDomain::new(grid.clone(), (0, 0));
        for row in load_scen(&scen).unwrap().iter().step_by(10) {
            domain.goal = row.goal;
            let field = DistanceField::new(&grid, row.goal, Connectivity::Eight);
            let h = |c: &Cell| field.get(c.0, c.1);
            let out = engine.solve(&domain, row.start, &h, &mut Unlimited);
            let at = format!("{}:{}", scen.display(), row.line);
            assert!(matches_optimal(out.cost, row.optimal), "{at}");
            for id in engine.closed() {
                assert!(
                    engine.f(id) <= out.cost + 1e-9,
                    "{at}: expanded off the optimal paths"
                );
            }
        }
    }
}
