//! LRTA*'s best-first minimin (engine weight 1, stopping at the first
//! frontier node) computes the same value as the full-width uniform-cost
//! minimin (weight 0) for a consistent heuristic, with fewer expansions,
//! and its expansions grow with the depth.

mod common;

use common::{DEAD_END, Grid, MAZE, OPEN, SCATTERED, free_cells};

const GRIDS_FOR_MINIMIN: [&[&str]; 4] = [OPEN, DEAD_END, MAZE, SCATTERED];
use planners::{AStar, Learner, Minimin, SearchStats, Unlimited};

#[test]
fn best_first_minimin_is_the_full_width_value() {
    for rows in GRIDS_FOR_MINIMIN {
        let (g, _) = Grid::parse(rows);
        let h = |s: &(i32, i32)| g.octile(s);
        let mut best_first = Learner::new(AStar::new());
        let mut full = Learner::new(AStar::with_weight(0.0));
        for depth in [1, 2, 4, 9] {
            let (mut fewer, mut total_bf, mut total_full) = (0, 0, 0);
            for start in free_cells(&g) {
                if g.goal == start {
                    continue;
                }
                let run = |l: &mut Learner<Grid>| {
                    let found = l.minimin(
                        &g,
                        &start,
                        &h,
                        depth,
                        &mut Unlimited,
                        &SearchStats::default(),
                    );
                    (found, l.engine().stats().expanded)
                };
                let (a, eb) = run(&mut best_first);
                let (b, ef) = run(&mut full);
                let (va, vb) = (a.value().unwrap(), b.value().unwrap());
                assert!(
                    (va - vb).abs() < 1e-9,
                    "{start:?} depth {depth}: {va} vs {vb}"
                );
                assert!(eb <= ef, "{start:?} depth {depth}: {eb} > {ef}");
                fewer += usize::from(eb < ef);
                (total_bf, total_full) = (total_bf + eb, total_full + ef);
                assert!(matches!(a, Minimin::Best { .. }));
            }
            if depth > 2 {
                assert!(fewer > 0 && total_bf < total_full, "depth {depth}");
            }
        }
    }
}

#[test]
fn best_first_expansions_grow_with_the_depth() {
    let (g, start) = Grid::parse(DEAD_END);
    let h = |s: &(i32, i32)| g.octile(s);
    let mut l = Learner::new(AStar::new());
    let mut last = 0;
    for depth in [1, 2, 4, 8] {
        l.minimin(
            &g,
            &start,
            &h,
            depth,
            &mut Unlimited,
            &SearchStats::default(),
        );
        let e = l.engine().stats().expanded;
        assert!(e > last, "depth {depth}: {e} after {last}");
        last = e;
    }
}
