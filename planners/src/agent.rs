//! The agent loop for discrete domains: plan, move, repeat.

use std::time::{Duration, Instant};

use crate::{Budget, Domain, Heuristic, RealTimePlanner, SearchStats, Status, Successor};

/// One planning call of the agent (a "move": LSS-LRTA* and RTAA* may
/// execute several actions per move, LRTA* and RTA* one).
///
/// # Example
///
/// ```
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// use planners::{run_agent, Expansions, LssLrta};
/// let h = |s: &i64| (3 - s).abs() as f64;
/// let run = run_agent(&Line, &mut LssLrta::new(2), 0, &h, || Expansions(2), 10);
/// let first = run.moves[0];
/// assert_eq!((first.stats.expanded, first.actions), (2, 2));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MoveRecord {
    /// What the planner did in this call.
    pub stats: SearchStats,
    /// How the call ended.
    pub status: Status,
    /// Actions executed after it.
    pub actions: usize,
    /// Wall-clock time of the planning call.
    pub elapsed: Duration,
}

/// How an agent run ended.
///
/// # Example
///
/// ```
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// use planners::{run_agent, AgentStatus, Expansions, Lrta};
/// let h = |s: &i64| (3 - s).abs() as f64;
/// let run = run_agent(&Line, &mut Lrta::new(1), 0, &h, || Expansions(1), 2);
/// assert_eq!(run.status, AgentStatus::MoveLimit);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AgentStatus {
    /// The agent stands on a goal.
    Reached,
    /// The move limit (number of actions) was hit first.
    MoveLimit,
    /// The planner returned no action (out of budget before any expansion,
    /// or the goal is unreachable).
    Stuck(Status),
}

/// The result of [`run_agent`].
///
/// # Example
///
/// ```
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// use planners::{run_agent, Expansions, Rtaa};
/// let h = |s: &i64| (3 - s).abs() as f64;
/// let run = run_agent(&Line, &mut Rtaa::new(8), -1, &h, || Expansions(8), 10);
/// assert_eq!((run.actions, run.cost), (vec![1, 1, 1, 1], 4.0));
/// ```
#[derive(Clone, Debug)]
pub struct AgentRun<S, A> {
    /// How the run ended.
    pub status: AgentStatus,
    /// The states visited, starting with the start.
    pub states: Vec<S>,
    /// The actions executed (`states.len() == actions.len() + 1`).
    pub actions: Vec<A>,
    /// The cost of the executed actions.
    pub cost: f64,
    /// One record per planning call.
    pub moves: Vec<MoveRecord>,
}

impl<S, A> AgentRun<S, A> {
    /// The statistics of all planning calls, summed.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
    /// # }
    /// use planners::{run_agent, Expansions, Lrta};
    /// let h = |s: &i64| (3 - s).abs() as f64;
    /// let run = run_agent(&Line, &mut Lrta::new(1), 0, &h, || Expansions(1), 10);
    /// assert_eq!(run.total().expanded, 3);
    /// ```
    pub fn total(&self) -> SearchStats {
        let mut t = SearchStats::default();
        for m in &self.moves {
            t.add(&m.stats);
        }
        t
    }

    /// The most expansions of any single planning call.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
    /// # }
    /// use planners::{run_agent, Expansions, LssLrta};
    /// let h = |s: &i64| (3 - s).abs() as f64;
    /// let run = run_agent(&Line, &mut LssLrta::new(2), 0, &h, || Expansions(5), 10);
    /// assert_eq!(run.max_expanded(), 2);
    /// ```
    pub fn max_expanded(&self) -> u64 {
        self.moves
            .iter()
            .map(|m| m.stats.expanded)
            .max()
            .unwrap_or(0)
    }
}

/// Runs `planner` from `start` until the agent stands on a goal, it has
/// executed `move_limit` actions, or the planner returns no action.
///
/// Each planning call gets a fresh budget from `budget` (so a
/// [`Deadline`](crate::Deadline) starts at each move). The agent executes
/// every returned action by finding it among the successors of its state
/// (the domain, not the planner, decides where an action leads).
///
/// # Panics
///
/// If the planner returns an action that is not among the successors of
/// the agent's state (a planner bug).
///
/// # Example
///
/// ```
/// use planners::{run_agent, AgentStatus, Domain, Expansions, Lrta, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// let h = |s: &i64| (3 - s).abs() as f64;
/// let run = run_agent(&Line, &mut Lrta::new(1), 0, &h, || Expansions(8), 100);
/// assert_eq!(run.status, AgentStatus::Reached);
/// assert_eq!((&run.states[..], run.cost), (&[0, 1, 2, 3][..], 3.0));
/// assert_eq!(run.moves.len(), 3);
/// assert_eq!((run.total().expanded, run.max_expanded()), (3, 1));
/// ```
pub fn run_agent<D, P, B, F>(
    d: &D,
    planner: &mut P,
    start: D::State,
    h: &dyn Heuristic<D::State>,
    mut budget: F,
    move_limit: usize,
) -> AgentRun<D::State, D::Action>
where
    D: Domain,
    D::Action: PartialEq,
    P: RealTimePlanner<D> + ?Sized,
    F: FnMut() -> B,
    B: Budget,
{
    let mut run = AgentRun {
        status: AgentStatus::Reached,
        states: vec![start],
        actions: Vec::new(),
        cost: 0.0,
        moves: Vec::new(),
    };
    let mut succ: Vec<Successor<D::State, D::Action>> = Vec::new();
    loop {
        let at = run
            .states
            .last()
            .expect("the start is always there")
            .clone();
        if d.is_goal(&at) {
            run.status = AgentStatus::Reached;
            return run;
        }
        if run.actions.len() >= move_limit {
            run.status = AgentStatus::MoveLimit;
            return run;
        }
        let mut b = budget();
        let t0 = Instant::now();
        let out = planner.next_action(d, &at, h, &mut b);
        let elapsed = t0.elapsed();
        let room = move_limit - run.actions.len();
        let taken = out.actions.len().min(room);
        run.moves.push(MoveRecord {
            stats: out.stats,
            status: out.status,
            actions: taken,
            elapsed,
        });
        if out.actions.is_empty() {
            run.status = AgentStatus::Stuck(out.status);
            return run;
        }
        let mut here = at;
        for action in out.actions.into_iter().take(taken) {
            succ.clear();
            d.successors(&here, &mut succ);
            let Some(i) = succ.iter().position(|s| s.action == action) else {
                panic!(
                    "{} returned an action that is not applicable",
                    planner.name()
                );
            };
            let s = succ.swap_remove(i);
            run.cost += s.cost;
            here = s.state;
            run.states.push(here.clone());
            run.actions.push(action);
        }
    }
}
