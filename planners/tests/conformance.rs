//! One conformance suite that every planner passes (in the style of OMPL's
//! `PlannerTest`): each test loops over the rows of the registry
//! ([`planners::PLANNERS`]) and runs its check on every row whose
//! [`Capabilities`] promise it, at the lookaheads [`variants`] picks for the
//! row's [`Lookahead`]. A planner added to the registry is tested here
//! without a change to this file.
//!
//! Every cost is checked against the optimum of an independent Dijkstra
//! (`common::dijkstra_cost`, not the crate's engine): A* reaches it,
//! weighted A* stays within its weight of it, and the real-time planners
//! that learn admissibly converge to it over repeated trials.

mod common;

use common::{DEAD_END, DIRS, Grid, MAZE, OPEN, SCATTERED, dijkstra_cost, free_cells};
use planners::{
    AgentStatus, Capabilities, Deadline, Either, Expansions, Lookahead, PLANNERS, PlannerConfig,
    PlannerEntry, RealTimePlanner, Status, Unlimited, run_agent,
};

/// Builds a fresh planner of one configuration.
type Make<'a> = &'a dyn Fn() -> Box<dyn RealTimePlanner<Grid> + Send>;

/// The configurations of every registry row whose capabilities satisfy
/// `pick`: depths 1 and 4 for a depth lookahead, 32 and unbounded
/// expansions for an expansion lookahead, and weights 1.5, 2 and 3 for an
/// offline planner that is not optimal (weighted A*).
fn variants(pick: impl Fn(&Capabilities) -> bool) -> Vec<(&'static PlannerEntry, PlannerConfig)> {
    let mut out = Vec::new();
    for e in PLANNERS.iter().filter(|e| pick(&e.capabilities)) {
        let base = PlannerConfig::default();
        let configs: Vec<PlannerConfig> = match e.lookahead {
            Lookahead::Depth => [1, 4]
                .map(|lookahead| PlannerConfig { lookahead, ..base })
                .to_vec(),
            Lookahead::Expansions => [32, u64::MAX]
                .map(|lookahead| PlannerConfig { lookahead, ..base })
                .to_vec(),
            Lookahead::None if e.capabilities.optimal_when_unbounded => vec![base],
            Lookahead::None => [1.5, 2.0, 3.0]
                .map(|weight| PlannerConfig { weight, ..base })
                .to_vec(),
        };
        out.extend(configs.into_iter().map(|c| (e, c)));
    }
    assert!(!out.is_empty(), "no registry row has these capabilities");
    out
}

/// Runs `check` on every configuration of the rows `pick` selects.
fn for_each(
    pick: impl Fn(&Capabilities) -> bool,
    check: impl Fn(Make<'_>, &PlannerEntry, &PlannerConfig),
) {
    for (entry, config) in variants(pick) {
        let make = || entry.id.build::<Grid>(&config);
        check(&make, entry, &config);
    }
}

const MOVE_LIMIT: usize = 5_000;

/// The conformance grids.
const GRIDS: [&[&str]; 4] = [OPEN, DEAD_END, MAZE, SCATTERED];

/// Dijkstra's optimal cost from the grid's `S`.
fn optimal(rows: &[&str]) -> f64 {
    let (g, start) = Grid::parse(rows);
    dijkstra_cost(&g, start).expect("the conformance grids are solvable")
}

/// Replays a plan of direction indices from `start`: the end cell and the
/// cost, `None` if a move is not a successor of the grid.
fn replay(g: &Grid, start: (i32, i32), actions: &[u8]) -> Option<((i32, i32), f64)> {
    use planners::Domain;
    let (mut at, mut cost) = (start, 0.0);
    let mut out = Vec::new();
    for &a in actions {
        out.clear();
        g.successors(&at, &mut out);
        let (dx, dy) = DIRS[a as usize];
        let next = out.iter().find(|s| s.state == (at.0 + dx, at.1 + dy))?;
        (at, cost) = (next.state, cost + next.cost);
    }
    Some((at, cost))
}

/// Offline search with weight `w` (1 is A*) from every free cell of every
/// conformance grid: it finds a plan exactly where Dijkstra does, the plan
/// is a path of the grid to the goal, and its cost is the optimum for
/// A* and within `w` times the optimum for weighted A* (Pohl 1970, with the
/// admissible octile heuristic; `AStar::with_weight` documents the bound).
fn offline_cost_is_bounded(make: Make<'_>, w: f64) {
    for rows in GRIDS {
        let (g, _) = Grid::parse(rows);
        let h = |s: &(i32, i32)| g.octile(s);
        let mut engine = make();
        let mut above = 0;
        for start in free_cells(&g) {
            let out = engine.next_action(&g, &start, &h, &mut Unlimited);
            let Some(opt) = dijkstra_cost(&g, start) else {
                assert_eq!(out.status, Status::Unreachable, "from {start:?}");
                continue;
            };
            assert_eq!(out.status, Status::Reached, "from {start:?}");
            let (end, cost) = replay(&g, start, &out.actions).expect("a path of the grid");
            assert_eq!(end, g.goal);
            assert!(
                (cost - out.cost).abs() < 1e-9,
                "reported {} vs {cost}",
                out.cost
            );
            assert!(
                cost >= opt - 1e-9,
                "from {start:?}: {cost} below the optimum {opt}"
            );
            assert!(
                cost <= w * opt + 1e-9,
                "from {start:?}: {cost} > {w} x {opt}"
            );
            above += usize::from(cost > opt + 1e-9);
        }
        if w == 1.0 {
            assert_eq!(above, 0);
        }
    }
}

#[test]
fn offline_cost_is_optimal_or_within_the_weight() {
    for_each(
        |c| !c.real_time,
        |make, e, c| {
            let w = if e.capabilities.optimal_when_unbounded {
                1.0
            } else {
                c.weight
            };
            offline_cost_is_bounded(make, w)
        },
    );
}

fn reaches(make: Make<'_>, rows: &[&str], budget: u64) -> f64 {
    let (g, start) = Grid::parse(rows);
    let mut p = make();
    let h = |s: &(i32, i32)| g.octile(s);
    let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(budget), MOVE_LIMIT);
    assert_eq!(run.status, AgentStatus::Reached, "{}", p.name());
    assert_eq!(run.states.last(), Some(&g.goal));
    assert_eq!(run.states.len(), run.actions.len() + 1);
    run.cost
}

fn reaches_goal_on_open_grid(make: Make<'_>) {
    let optimal = optimal(OPEN);
    for budget in [1, 4, 64] {
        let cost = reaches(make, OPEN, budget);
        assert!(cost >= optimal - 1e-9);
    }
}

fn reaches_goal_from_many_starts(make: Make<'_>) {
    // A larger open grid, where many nodes tie on f (these pairs once left
    // TBA* standing at the end of its path): every start reaches its goal
    // at 4 expansions per move.
    let w = 32;
    let pairs = [
        ((3, 5), (28, 24)),
        ((3, 25), (21, 8)),
        ((3, 30), (14, 0)),
        ((16, 16), (0, 0)),
        ((30, 1), (9, 24)),
    ];
    let mut p = make();
    for (start, goal) in pairs {
        let g = Grid {
            width: w,
            height: w,
            blocked: vec![false; (w * w) as usize],
            goal,
        };
        let h = |s: &(i32, i32)| g.octile(s);
        p.reset();
        let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(4), 20_000);
        assert_eq!(
            run.status,
            AgentStatus::Reached,
            "{}: {start:?} to {goal:?}",
            p.name()
        );
    }
}

fn escapes_dead_end(make: Make<'_>, learns: bool) {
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
    assert_eq!(first.total().heuristic_updates > 0, learns, "{}", p.name());
}

fn respects_budget(make: Make<'_>) {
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

fn zero_budget_returns_status(make: Make<'_>) {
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

fn reaches_goal_with_a_deadline(make: Make<'_>) {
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

fn reset_forgets(make: Make<'_>, learns: bool) {
    let (g, start) = Grid::parse(DEAD_END);
    let h = |s: &(i32, i32)| g.octile(s);
    let mut fresh = make();
    let first = fresh.next_action(&g, &start, &h, &mut Expansions(3));
    let mut p = make();
    let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(3), MOVE_LIMIT);
    assert_eq!(run.total().heuristic_updates > 0, learns, "{}", p.name());
    let learned = p.next_action(&g, &start, &h, &mut Expansions(3));
    p.reset();
    let after = p.next_action(&g, &start, &h, &mut Expansions(3));
    assert_eq!(after, first, "{}: reset must forget", p.name());
    // (and what was learned did change the decision or the values)
    if learns {
        assert!(learned != first || run.total().learned > 0.0);
    }
}

fn unbounded_follows_optimal_path(make: Make<'_>) {
    for rows in GRIDS {
        let (g, start) = Grid::parse(rows);
        let h = |s: &(i32, i32)| g.octile(s);
        let optimal = optimal(rows);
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

/// At most this many trials for the real-time planners to converge.
const TRIALS: usize = 300;

/// Consecutive optimal trials that count as convergence.
const STABLE: usize = 10;

/// Repeated trials from the same start, keeping what was learned: the first
/// trial of the first run of [`STABLE`] consecutive trials that each cost the
/// optimum and together raise the learned values by at most `1e-9` (values
/// that differ only by rounding, from sums of costs taken in different
/// orders, are still raised by an ulp now and then, which can flip a tie), or
/// `None` if that run has not ended within [`TRIALS`] trials. Every trial
/// must reach the goal and none may cost less than the optimum.
fn trials_to_converge(make: Make<'_>, rows: &[&str], budget: u64) -> Option<usize> {
    let (g, start) = Grid::parse(rows);
    let h = |s: &(i32, i32)| g.octile(s);
    let optimal = optimal(rows);
    let mut p = make();
    let (mut streak, mut learned) = (0, 0.0);
    for trial in 1..=TRIALS {
        let run = run_agent(&g, p.as_mut(), start, &h, || Expansions(budget), MOVE_LIMIT);
        assert_eq!(
            run.status,
            AgentStatus::Reached,
            "{} trial {trial}",
            p.name()
        );
        assert!(
            run.cost >= optimal - 1e-9,
            "{}: below the optimum",
            p.name()
        );
        if (run.cost - optimal).abs() < 1e-9 {
            (streak, learned) = (streak + 1, learned + run.total().learned);
        } else {
            (streak, learned) = (0, 0.0);
        }
        if streak == STABLE && learned <= 1e-9 {
            return Some(trial + 1 - STABLE);
        }
        if learned > 1e-9 {
            (streak, learned) = (0, 0.0);
        }
    }
    None
}

fn repeated_trials_converge_to_optimal(make: Make<'_>) {
    // Admissible learning (LRTA*, LSS-LRTA*, RTAA*) with a consistent
    // heuristic (octile): trial after trial from the same start, the cost
    // reaches the optimum and stays there (Korf 1990; Koenig & Sun 2009;
    // Koenig & Likhachev 2006). The theorems bound the number of trials only
    // by the size of the space; on these grids, at lookaheads (expansions per
    // move) 1, 4 and 16, it takes 2 to 48 trials, within TRIALS = 300.
    for rows in GRIDS {
        for budget in [1, 4, 16] {
            let trials = trials_to_converge(make, rows, budget);
            assert!(
                trials.is_some(),
                "{}: no convergence within {TRIALS} trials at lookahead {budget}",
                make().name()
            );
        }
    }
}

fn repeated_trials_stay_complete(make: Make<'_>) {
    // RTA* (Korf 1990) is complete: in a finite space with positive costs
    // where the goal is reachable from every state, every trial reaches it.
    // Convergence over repeated trials is not guaranteed: RTA* stores the
    // second-best value, which may exceed the true cost, so what it learns
    // is not admissible. So only completeness and "never below the optimum"
    // are asserted, for TRIALS trials. (It does not converge here: at depth 1
    // on MAZE it alternates between costs 73 and 189 forever, the optimum
    // being 55.)
    for rows in GRIDS {
        for budget in [1, 4, 16] {
            let _ = trials_to_converge(make, rows, budget);
        }
    }
}

/// The checks every real-time planner passes.
#[test]
fn real_time_reaches_goal_on_open_grid() {
    for_each(
        |c| c.real_time,
        |make, _, _| reaches_goal_on_open_grid(make),
    );
}

#[test]
fn real_time_reaches_goal_from_many_starts() {
    for_each(
        |c| c.real_time,
        |make, _, _| reaches_goal_from_many_starts(make),
    );
}

#[test]
fn real_time_escapes_dead_end() {
    for_each(
        |c| c.real_time,
        |make, e, _| escapes_dead_end(make, e.capabilities.learns),
    );
}

#[test]
fn real_time_respects_budget() {
    for_each(|c| c.real_time, |make, _, _| respects_budget(make));
}

#[test]
fn real_time_zero_budget_returns_status() {
    for_each(
        |c| c.real_time,
        |make, _, _| zero_budget_returns_status(make),
    );
}

#[test]
fn real_time_reaches_goal_with_a_deadline() {
    for_each(
        |c| c.real_time,
        |make, _, _| reaches_goal_with_a_deadline(make),
    );
}

#[test]
fn real_time_reset_forgets() {
    for_each(
        |c| c.real_time,
        |make, e, _| reset_forgets(make, e.capabilities.learns),
    );
}

/// An optimal first plan needs an unbounded lookahead (the rows whose
/// lookahead counts expansions, at `u64::MAX`).
#[test]
fn unbounded_lookahead_follows_optimal_path() {
    for_each(
        |c| c.real_time && c.optimal_when_unbounded,
        |make, _, c| {
            if c.lookahead == u64::MAX {
                unbounded_follows_optimal_path(make)
            }
        },
    );
}

/// Convergence over repeated trials (admissible learning, or a search kept
/// across trials).
#[test]
fn converging_planners_converge_to_optimal() {
    for_each(
        |c| c.real_time && c.converges,
        |make, _, _| repeated_trials_converge_to_optimal(make),
    );
}

/// The real-time planners that do not converge (RTA*) are still complete.
#[test]
fn other_planners_stay_complete() {
    for_each(
        |c| c.real_time && !c.converges,
        |make, _, _| repeated_trials_stay_complete(make),
    );
}
