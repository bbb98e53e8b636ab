//! LRTA* with a lookahead depth and RTA* (Korf 1990).

use crate::astar::AStar;
use crate::local::{Frontier, search};
use crate::realtime::Learned;
use crate::{Budget, Domain, Heuristic, Outcome, RealTimePlanner, SearchStats, Status, Successor};

/// LRTA* with lookahead depth `d` (Korf 1990, "Real-time heuristic
/// search", Artificial Intelligence 42).
///
/// Each call computes the minimin value of the current state `s` over the
/// search frontier at depth `d` (or the goal, if closer): the smallest
/// `g + h` of a frontier node. It is found by the stepping A* with a depth
/// limit, which is minimin search with alpha pruning and duplicate
/// detection. Then `h(s) := max(h(s), value)` and the agent takes the
/// first action towards the best frontier node. Only `s` learns; one action
/// per call.
///
/// The depth bounds the expansions (at most the states within `d - 1`
/// actions of `s`); the budget passed to
/// [`next_action`](RealTimePlanner::next_action) can stop it earlier, and
/// then the best open `f` (a lower bound on the minimin value) is used.
///
/// # Example
///
/// ```
/// use planners::{Domain, Lrta, RealTimePlanner, Status, Successor, Unlimited};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// let mut p = Lrta::new(2);
/// assert_eq!(RealTimePlanner::<Line>::name(&p), "LRTA*(depth=2)");
/// let out = p.next_action(&Line, &0, &|s: &i64| (3 - s).abs() as f64, &mut Unlimited);
/// assert_eq!((out.status, out.actions), (Status::Partial, vec![1]));
/// ```
pub struct Lrta<D: Domain> {
    depth: u32,
    engine: AStar<D>,
    table: Learned<D::Key>,
}

impl<D: Domain> Lrta<D> {
    /// LRTA* with lookahead depth `depth` (at least 1; 0 is taken as 1).
    ///
    /// # Example
    ///
    /// See [`Lrta`].
    pub fn new(depth: u32) -> Self {
        Lrta {
            depth: depth.max(1),
            engine: AStar::new(),
            table: Learned::new(),
        }
    }
}

impl<D: Domain> RealTimePlanner<D> for Lrta<D> {
    fn name(&self) -> String {
        format!("LRTA*(depth={})", self.depth)
    }

    fn next_action(
        &mut self,
        d: &D,
        at: &D::State,
        h: &dyn Heuristic<D::State>,
        budget: &mut dyn Budget,
    ) -> Outcome<D::Action> {
        if d.is_goal(at) {
            return Outcome::empty(Status::Reached, SearchStats::default());
        }
        self.engine.set_depth_limit(Some(self.depth));
        let found = search(
            &mut self.engine,
            &self.table,
            d,
            at,
            h,
            budget,
            u64::MAX,
            &SearchStats::default(),
        );
        let mut stats = *self.engine.stats();
        let key = d.key(at);
        let base = h.estimate(at);
        match found {
            Frontier::NoExpansion => Outcome::empty(Status::BudgetExhausted, stats),
            Frontier::Unreachable => {
                self.table.raise(&key, base, f64::INFINITY, &mut stats);
                Outcome::empty(Status::Unreachable, stats)
            }
            Frontier::Target(target) => {
                let value = self.engine.f(target);
                self.table.raise(&key, base, value, &mut stats);
                let first = self.engine.ancestor(target, 1);
                let node = self.engine.node(first);
                let status = if node.goal {
                    Status::Reached
                } else {
                    Status::Partial
                };
                Outcome {
                    status,
                    actions: node.action.clone().into_iter().collect(),
                    cost: node.g,
                    stats,
                }
            }
        }
    }

    fn reset(&mut self) {
        self.table.clear();
    }
}

/// RTA* (Korf 1990): like LRTA*, but the current state learns the
/// *second-best* successor value, so that returning to it is judged by the
/// cost of the alternative. The value of each successor `s'` is
/// `c(s, s') + minimin(s', depth - 1)` (with `depth = 1`: `c + h(s')`).
///
/// RTA*'s learned values may be inadmissible (that is the point: they
/// price backtracking), but it reaches a reachable goal in a finite state
/// space (Korf 1990).
///
/// # Example
///
/// ```
/// use planners::{Domain, Rta, RealTimePlanner, Status, Successor, Unlimited};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 1 }
/// # }
/// let mut p = Rta::new(1);
/// assert_eq!(RealTimePlanner::<Line>::name(&p), "RTA*(depth=1)");
/// let out = p.next_action(&Line, &0, &|s: &i64| (1 - s).abs() as f64, &mut Unlimited);
/// assert_eq!((out.status, out.actions), (Status::Reached, vec![1]));
/// ```
pub struct Rta<D: Domain> {
    depth: u32,
    engine: AStar<D>,
    table: Learned<D::Key>,
    succ: Vec<Successor<D::State, D::Action>>,
}

impl<D: Domain> Rta<D> {
    /// RTA* with lookahead depth `depth` (at least 1; 0 is taken as 1).
    ///
    /// # Example
    ///
    /// See [`Rta`].
    pub fn new(depth: u32) -> Self {
        Rta {
            depth: depth.max(1),
            engine: AStar::new(),
            table: Learned::new(),
            succ: Vec::new(),
        }
    }
}

impl<D: Domain> RealTimePlanner<D> for Rta<D> {
    fn name(&self) -> String {
        format!("RTA*(depth={})", self.depth)
    }

    fn next_action(
        &mut self,
        d: &D,
        at: &D::State,
        h: &dyn Heuristic<D::State>,
        budget: &mut dyn Budget,
    ) -> Outcome<D::Action> {
        let mut stats = SearchStats::default();
        if d.is_goal(at) {
            return Outcome::empty(Status::Reached, stats);
        }
        if budget.exhausted(&stats) {
            return Outcome::empty(Status::BudgetExhausted, stats);
        }
        // Expand the current state ourselves: RTA* needs every successor's
        // value, not only the best one.
        self.succ.clear();
        d.successors(at, &mut self.succ);
        stats.expanded += 1;
        stats.generated += self.succ.len() as u64;
        let mut best: Option<(usize, f64)> = None;
        let mut second = f64::INFINITY;
        self.engine.set_depth_limit(Some(self.depth - 1));
        for (i, s) in self.succ.iter().enumerate() {
            let value = if d.is_goal(&s.state) {
                s.cost
            } else if self.depth == 1 {
                s.cost + self.table.value(&d.key(&s.state), h.estimate(&s.state))
            } else {
                let found = search(
                    &mut self.engine,
                    &self.table,
                    d,
                    &s.state,
                    h,
                    budget,
                    u64::MAX,
                    &stats,
                );
                stats.add(self.engine.stats());
                match found {
                    // Out of budget before expanding s': its own estimate.
                    Frontier::Target(id) => s.cost + self.engine.f(id),
                    Frontier::NoExpansion => s.cost + self.engine.f(0),
                    Frontier::Unreachable => f64::INFINITY,
                }
            };
            match best {
                Some((_, b)) if value >= b => second = second.min(value),
                Some((_, b)) => {
                    second = b;
                    best = Some((i, value));
                }
                None => best = Some((i, value)),
            }
        }
        let key = d.key(at);
        let base = h.estimate(at);
        let Some((i, value)) = best.filter(|&(_, v)| v < f64::INFINITY) else {
            self.table.raise(&key, base, f64::INFINITY, &mut stats);
            return Outcome::empty(Status::Unreachable, stats);
        };
        // With a single successor there is no alternative: learn its value.
        let learn = if self.succ.len() == 1 { value } else { second };
        self.table.raise(&key, base, learn, &mut stats);
        let s = &self.succ[i];
        let status = if d.is_goal(&s.state) {
            Status::Reached
        } else {
            Status::Partial
        };
        Outcome {
            status,
            actions: vec![s.action.clone()],
            cost: s.cost,
            stats,
        }
    }

    fn reset(&mut self) {
        self.table.clear();
    }
}
