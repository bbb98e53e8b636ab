//! Time-Bounded A* (Björnsson, Bulitko & Sturtevant 2009).

use crate::astar::{AStar, NodeId};
use crate::learner::show;
use crate::{Budget, Domain, Heuristic, Plan, RealTimePlanner, SearchStats, Status, Successor};

/// Time-Bounded A* (Björnsson, Bulitko & Sturtevant 2009, "TBA*:
/// time-bounded A*", IJCAI): one A* search from the agent's first state,
/// spread over the moves, at most `lookahead` expansions (and the budget)
/// per call. After each slice of the search the agent follows the best
/// partial path, the path in the search tree from the root to the best open
/// node (or to the goal, once found):
///
/// * if the agent stands on that path, it moves one step along it;
/// * if not, it backtracks one step along the way it came (towards the
///   root, which is on every path), until it stands on the path again.
///
/// Once the search has found the goal the agent follows the path to it; a
/// call then returns the whole rest of it ([`Status::Reached`]). The search
/// is kept across calls and across trials: a later trial from a state of
/// the search tree follows the optimal path (for an admissible heuristic)
/// from its first move. TBA* learns no heuristic values.
///
/// Choices where the paper is silent or differs from this interface, each
/// documented:
///
/// * The paper's time slice also pays for tracing the path back (a ratio
///   of expansions to trace-back steps); here only expansions count
///   against the lookahead and the budget, and the path is traced back in
///   full after each slice (its cost is the path's length, not a search).
/// * Backtracking needs an action from the agent's state back to the
///   previous state of its trail: TBA* generates the successors of the
///   current state and takes the one with the previous state's key
///   (counted in `generated`, not `expanded`). If there is none (a domain
///   with irreversible actions), or if the agent is found at a state
///   outside the search tree (the caller moved it), TBA* starts a new
///   search from where the agent is.
/// * An agent at the end of the path (on the best open node, which the
///   search has not expanded yet: the slice ended first) cannot move
///   forward; it steps back along its trail, as when it is off the path
///   (the interface has no "wait" action).
/// * A call with a budget that allows no expansion still moves the agent
///   along the path it already has; with no path yet, or at its end, it
///   returns [`Status::BudgetExhausted`].
///
/// # Example
///
/// ```
/// use planners::{run_agent, AgentStatus, Domain, Expansions, RealTimePlanner, Successor, Tba};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 6 }
/// # }
/// // A heuristic that misleads towards -1 at first.
/// let h = |s: &i64| if *s <= 0 { 0.0 } else { (6 - s) as f64 };
/// let mut p = Tba::new(2);
/// assert_eq!(RealTimePlanner::<Line>::name(&p), "TBA*(lookahead=2)");
/// let first = run_agent(&Line, &mut p, 0, &h, || Expansions(2), 100);
/// assert_eq!(first.status, AgentStatus::Reached);
/// assert!(first.max_expanded() <= 2);
/// // The search is complete now: a second trial is optimal from the start.
/// let second = run_agent(&Line, &mut p, 0, &h, || Expansions(2), 100);
/// assert_eq!((second.cost, second.moves.len()), (6.0, 1));
/// ```
pub struct Tba<D: Domain> {
    lookahead: u64,
    engine: AStar<D>,
    /// Whether the engine holds a search (rooted at node 0).
    started: bool,
    /// The goal node, once the search has found it.
    solved: Option<NodeId>,
    /// The search proved that no goal is reachable from the root.
    exhausted: bool,
    /// The best partial path, root first.
    path: Vec<NodeId>,
    /// The nodes the agent stood on since the root, its state last.
    trail: Vec<NodeId>,
    succ: Vec<Successor<D::State, D::Action>>,
}

impl<D: Domain> Tba<D> {
    /// TBA* expanding at most `lookahead` states per call (`u64::MAX`:
    /// unbounded, the budget alone decides).
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
    /// # }
    /// use planners::{RealTimePlanner, Tba};
    /// assert_eq!(RealTimePlanner::<Line>::name(&Tba::new(u64::MAX)), "TBA*(lookahead=unbounded)");
    /// ```
    pub fn new(lookahead: u64) -> Self {
        Tba {
            lookahead,
            engine: AStar::new(),
            started: false,
            solved: None,
            exhausted: false,
            path: Vec::new(),
            trail: Vec::new(),
            succ: Vec::new(),
        }
    }

    /// Starts a new search from `at`.
    fn restart(&mut self, d: &D, at: &D::State, h: &dyn Heuristic<D::State>) {
        self.engine.init(d, at.clone(), h);
        self.started = true;
        self.solved = None;
        self.exhausted = false;
        self.path.clear();
        self.path.push(0);
        self.trail.clear();
        self.trail.push(0);
    }

    /// Where the agent is in the search tree, restarting the search if it
    /// is not where TBA* left it and not on the current path.
    fn locate(&mut self, d: &D, at: &D::State, h: &dyn Heuristic<D::State>) {
        let here = self.started.then(|| self.engine.find(&d.key(at))).flatten();
        match here {
            Some(id) if self.trail.last() == Some(&id) => {}
            Some(id) => match self.path.iter().position(|&n| n == id) {
                Some(i) => {
                    self.trail.clear();
                    self.trail.extend_from_slice(&self.path[..=i]);
                }
                None => self.restart(d, at, h),
            },
            None => self.restart(d, at, h),
        }
    }

    /// One slice of the search: expansions until the goal is the best open
    /// node, the open list is empty, or the lookahead or the budget is
    /// spent (the budget and the lookahead see `prior` plus this slice);
    /// then the best partial path. Returns this slice's statistics.
    fn search(
        &mut self,
        d: &D,
        h: &dyn Heuristic<D::State>,
        budget: &mut dyn Budget,
        prior: &SearchStats,
    ) -> SearchStats {
        let before = *self.engine.stats();
        let spent = |e: &AStar<D>| SearchStats {
            expanded: e.stats().expanded - before.expanded,
            generated: e.stats().generated - before.generated,
            ..SearchStats::default()
        };
        if self.solved.is_some() || self.exhausted {
            return SearchStats::default();
        }
        loop {
            let Some(best) = self.engine.best_open() else {
                self.exhausted = true;
                break;
            };
            if self.engine.node(best).goal {
                self.solved = Some(best);
                break;
            }
            let mut seen = spent(&self.engine);
            seen.add(prior);
            if seen.expanded >= self.lookahead || budget.exhausted(&seen) {
                break;
            }
            self.engine.step(d, h);
        }
        let slice = spent(&self.engine);
        let target = self.solved.or_else(|| self.engine.best_open());
        if let Some(target) = target.filter(|_| slice.expanded > 0 || self.solved.is_some()) {
            self.path.clear();
            let mut at = Some(target);
            while let Some(id) = at {
                self.path.push(id);
                at = self.engine.node(id).parent;
            }
            self.path.reverse();
        }
        slice
    }

    /// The action from the agent's state `at` to `to`'s state, if any.
    fn action_to(&mut self, d: &D, at: &D::State, to: NodeId) -> Option<(D::Action, f64)> {
        self.succ.clear();
        d.successors(at, &mut self.succ);
        let key = d.key(&self.engine.node(to).state);
        self.succ
            .iter()
            .find(|s| d.key(&s.state) == key)
            .map(|s| (s.action.clone(), s.cost))
    }
}

impl<D: Domain> RealTimePlanner<D> for Tba<D> {
    fn name(&self) -> String {
        format!("TBA*(lookahead={})", show(self.lookahead))
    }

    fn next_action(
        &mut self,
        d: &D,
        at: &D::State,
        h: &dyn Heuristic<D::State>,
        budget: &mut dyn Budget,
    ) -> Plan<D::Action> {
        if d.is_goal(at) {
            return Plan::empty(Status::Reached, SearchStats::default());
        }
        self.locate(d, at, h);
        let mut stats = self.search(d, h, budget, &SearchStats::default());
        let i = loop {
            if self.exhausted {
                return Plan::empty(Status::Unreachable, stats);
            }
            let here = *self.trail.last().expect("the root is on the trail");
            match self.path.iter().position(|&n| n == here) {
                Some(i) if i + 1 < self.path.len() => break i,
                // At the root with no path yet, or at the end of the path
                // with nothing expanded (the search cannot progress).
                Some(_) if self.trail.len() == 1 || stats.expanded == 0 => {
                    return Plan::empty(Status::BudgetExhausted, stats);
                }
                // Off the path, or at its end (the best open node, which
                // the search will expand next): one step back along the trail.
                _ => {}
            }
            let back = self.trail[self.trail.len() - 2];
            let found = self.action_to(d, at, back);
            stats.generated += self.succ.len() as u64;
            if let Some((action, cost)) = found {
                self.trail.pop();
                return Plan {
                    status: Status::Partial,
                    actions: vec![action],
                    cost,
                    stats,
                };
            }
            // Irreversible: search anew from here (the root is on the path).
            self.restart(d, at, h);
            let more = self.search(d, h, budget, &stats);
            stats.add(&more);
        };
        let here = self.path[i];
        let g0 = self.engine.node(here).g;
        let end = if self.solved.is_some() {
            self.path.len()
        } else {
            i + 2
        };
        // The first action is found again from the agent's own state: where
        // keys merge nearby continuous states, the node's stored action left
        // the node's representative, which may differ from `at`, and the
        // stored action taken from `at` may be invalid (a collision). In a
        // discrete domain this finds the stored action.
        let Some((first, _)) = self.action_to(d, at, self.path[i + 1]) else {
            // No successor of `at` reaches the next node: search anew from
            // here next move.
            stats.generated += self.succ.len() as u64;
            self.restart(d, at, h);
            return Plan::empty(Status::BudgetExhausted, stats);
        };
        stats.generated += self.succ.len() as u64;
        let actions: Vec<D::Action> = std::iter::once(first)
            .chain(
                self.path[i + 2..end]
                    .iter()
                    .map(|&n| self.engine.node(n).action.clone().expect("a child node")),
            )
            .collect();
        let last = self.path[end - 1];
        self.trail.extend_from_slice(&self.path[i + 1..end]);
        Plan {
            status: if self.solved.is_some() {
                Status::Reached
            } else {
                Status::Partial
            },
            actions,
            cost: self.engine.node(last).g - g0,
            stats,
        }
    }

    fn reset(&mut self) {
        self.started = false;
        self.solved = None;
        self.exhausted = false;
        self.path.clear();
        self.trail.clear();
    }
}
