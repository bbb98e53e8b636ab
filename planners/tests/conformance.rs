//! One conformance suite that every real-time planner passes (in the style
//! of OMPL's `PlannerTest`), instantiated per planner by a macro. Adding a
//! planner is one line in the `conformance!` invocation at the bottom.

mod common;

use common::{DEAD_END, Grid, MAZE, OPEN};
use planners::{
    AgentStatus, Deadline, Either, Expansions, Lrta, LssLrta, RealTimePlanner, Rta, Rtaa, Status,
    Unlimited, astar, run_agent,
};

type Make = fn() -> Box<dyn RealTimePlanner<Grid>>;

const MOVE_LIMIT: usize = 5_000;

fn reaches(make: Make, rows: &[&str], budget: u64) -> f64 {
    let (g, start) = Grid::parse(rows);
    let mut p = make();
    let h = |s: &(i32, i32)| g.octile(s);
    let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(budget), MOVE_LIMIT);
    assert_eq!(run.status, AgentStatus::Reached, "{}", p.name());
    assert_eq!(run.states.last(), Some(&g.goal));
    assert_eq!(run.states.len(), run.actions.len() + 1);
    run.cost
}

fn reaches_goal_on_open_grid(make: Make) {
    let optimal = astar(&Grid::parse(OPEN).0, Grid::parse(OPEN).1, &|s: &(
        i32,
        i32,
    )| {
        Grid::parse(OPEN).0.octile(s)
    })
    .cost;
    for budget in [1, 4, 64] {
        let cost = reaches(make, OPEN, budget);
        assert!(cost >= optimal - 1e-9);
    }
}

fn escapes_dead_end(make: Make) {
    for budget in [1, 3, 16] {
        reaches(make, DEAD_END, budget);
    }
    // The agent learns: on the second trial (same planner, values kept) it
    // does not pay more than on the first.
    let (g, start) = Grid::parse(DEAD_END);
    let h = |s: &(i32, i32)| g.octile(s);
    let mut p = make();
    let first = run_agent(&g, p.as_mut(), start, &h, || Expansions(2), MOVE_LIMIT);
    let second = run_agent(&g, p.as_mut(), start, &h, || Expansions(2), MOVE_LIMIT);
    assert_eq!(second.status, AgentStatus::Reached);
    assert!(
        second.cost <= first.cost + 1e-9,
        "{}: {} then {}",
        p.name(),
        first.cost,
        second.cost
    );
    assert!(first.total().heuristic_updates > 0);
}

fn respects_budget(make: Make) {
    let (g, start) = Grid::parse(MAZE);
    let h = |s: &(i32, i32)| g.octile(s);
    for budget in [1, 2, 5, 13, 40] {
        let mut p = make();
        let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(budget), MOVE_LIMIT);
        assert_eq!(
            run.status,
            AgentStatus::Reached,
            "{} budget {budget}",
            p.name()
        );
        for m in &run.moves {
            assert!(
                m.stats.expanded <= budget,
                "{}: {} > {budget}",
                p.name(),
                m.stats.expanded
            );
            assert!(m.status.has_plan());
        }
    }
}

fn zero_budget_returns_status(make: Make) {
    let (g, start) = Grid::parse(OPEN);
    let h = |s: &(i32, i32)| g.octile(s);
    let mut p = make();
    let out = p.next_action(&g, &start, &h, &mut Expansions(0));
    assert_eq!(out.status, Status::BudgetExhausted);
    assert!(out.actions.is_empty());
    assert_eq!(out.stats.expanded, 0);
    assert_eq!(out.stats.heuristic_updates, 0);
    // The smallest useful budget still gives a legal move.
    let out = p.next_action(&g, &start, &h, &mut Expansions(1));
    assert!(out.status.has_plan());
    assert!(!out.actions.is_empty());
    assert_eq!(out.stats.expanded, 1);
    // At the goal: reached, nothing to do, nothing spent.
    let out = p.next_action(&g, &g.goal, &h, &mut Expansions(0));
    assert_eq!((out.status, out.actions.len()), (Status::Reached, 0));
    // The agent loop reports a zero budget as being stuck, not an error.
    let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(0), 10);
    assert_eq!(run.status, AgentStatus::Stuck(Status::BudgetExhausted));
}

fn reaches_goal_with_a_deadline(make: Make) {
    // A generous wall-clock budget combined with an expansion cap: the cap
    // decides (deterministic), the deadline is checked at every expansion.
    let (g, start) = Grid::parse(MAZE);
    let h = |s: &(i32, i32)| g.octile(s);
    let mut p = make();
    let budget = || {
        Either(
            Deadline::after(std::time::Duration::from_secs(5)),
            Expansions(8),
        )
    };
    let run = run_agent(&g, p.as_mut(), start, &h, budget, MOVE_LIMIT);
    assert_eq!(run.status, AgentStatus::Reached, "{}", p.name());
    assert!(run.max_expanded() <= 8);
}

fn reset_forgets(make: Make) {
    let (g, start) = Grid::parse(DEAD_END);
    let h = |s: &(i32, i32)| g.octile(s);
    let mut fresh = make();
    let first = fresh.next_action(&g, &start, &h, &mut Expansions(3));
    let mut p = make();
    let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(3), MOVE_LIMIT);
    assert!(run.total().heuristic_updates > 0);
    let learned = p.next_action(&g, &start, &h, &mut Expansions(3));
    p.reset();
    let after = p.next_action(&g, &start, &h, &mut Expansions(3));
    assert_eq!(after, first, "{}: reset must forget", p.name());
    // (and what was learned did change the decision or the values)
    assert!(learned != first || run.total().learned > 0.0);
}

fn unbounded_follows_optimal_path(make: Make) {
    for rows in [OPEN, DEAD_END, MAZE] {
        let (g, start) = Grid::parse(rows);
        let h = |s: &(i32, i32)| g.octile(s);
        let optimal = astar(&g, start, &h).cost;
        let mut p = make();
        let run = run_agent(&g, p.as_mut(), start, &h, || Unlimited, MOVE_LIMIT);
        assert_eq!(run.status, AgentStatus::Reached);
        assert!(
            (run.cost - optimal).abs() < 1e-9,
            "{}: {} vs {optimal}",
            p.name(),
            run.cost
        );
        assert_eq!(run.moves.len(), 1, "one search reaches the goal");
    }
}

fn repeated_trials_converge_to_optimal(make: Make) {
    // Admissible learning (LRTA*, LSS-LRTA*, RTAA*): trial after trial from
    // the same start, keeping what was learned, the agent's cost reaches
    // the optimum (Korf 1990; Koenig & Sun 2009; Koenig & Likhachev 2006).
    for rows in [DEAD_END, MAZE] {
        let (g, start) = Grid::parse(rows);
        let h = |s: &(i32, i32)| g.octile(s);
        let optimal = astar(&g, start, &h).cost;
        let mut p = make();
        let mut last = f64::INFINITY;
        for _ in 0..300 {
            let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(4), MOVE_LIMIT);
            assert_eq!(run.status, AgentStatus::Reached);
            assert!(
                run.cost >= optimal - 1e-9,
                "{}: below the optimum",
                p.name()
            );
            last = run.cost;
            if (run.cost - optimal).abs() < 1e-9 && run.total().heuristic_updates == 0 {
                break;
            }
        }
        assert!(
            (last - optimal).abs() < 1e-9,
            "{}: {last} vs {optimal}",
            p.name()
        );
    }
}

macro_rules! conformance {
    ($($module:ident => $make:expr $(, also: [$($extra:ident),*])?;)*) => {$(
        mod $module {
            use super::*;
            fn make() -> Box<dyn RealTimePlanner<Grid>> {
                Box::new($make)
            }
            #[test]
            fn reaches_goal_on_open_grid() { super::reaches_goal_on_open_grid(make) }
            #[test]
            fn escapes_dead_end() { super::escapes_dead_end(make) }
            #[test]
            fn respects_budget() { super::respects_budget(make) }
            #[test]
            fn zero_budget_returns_status() { super::zero_budget_returns_status(make) }
            #[test]
            fn reaches_goal_with_a_deadline() { super::reaches_goal_with_a_deadline(make) }
            #[test]
            fn reset_forgets() { super::reset_forgets(make) }
            $($(
                #[test]
                fn $extra() { super::$extra(make) }
            )*)?
        }
    )*};
}

// Every planner passes the common checks; `also` adds the checks that hold
// only for some: convergence over repeated trials needs admissible learning
// (not RTA*), an optimal first plan needs an unbounded lookahead.
conformance! {
    lrta_depth1 => Lrta::new(1), also: [repeated_trials_converge_to_optimal];
    lrta_depth4 => Lrta::new(4), also: [repeated_trials_converge_to_optimal];
    rta_depth1 => Rta::new(1);
    rta_depth3 => Rta::new(3);
    lss_lrta_32 => LssLrta::new(32), also: [repeated_trials_converge_to_optimal];
    lss_lrta_unbounded => LssLrta::new(u64::MAX),
        also: [repeated_trials_converge_to_optimal, unbounded_follows_optimal_path];
    rtaa_32 => Rtaa::new(32), also: [repeated_trials_converge_to_optimal];
    rtaa_unbounded => Rtaa::new(u64::MAX),
        also: [repeated_trials_converge_to_optimal, unbounded_follows_optimal_path];
}
