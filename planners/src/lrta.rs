//! LRTA* with a lookahead depth and RTA* (Korf 1990).

use crate::astar::AStar;
use crate::{
    Budget, Domain, Heuristic, Learner, Minimin, Plan, RealTimePlanner, SearchStats, Status,
    Successor,
};

/// LRTA* with lookahead depth `d` (Korf 1990, "Real-time heuristic
/// search", Artificial Intelligence 42).
///
/// Each call computes the minimin value of the current state `s`: the
/// smallest `g + h` over the frontier of the states within `d` actions of
/// `s` (the states at depth `d`, and goals), with duplicate detection. The
/// stepping engine runs it best-first (`f = g + h`), stopping at the first
/// frontier node it pops ([`Learner::minimin`]): the same value as a
/// full-width search for a consistent heuristic (pathmax otherwise), with
/// only the states of smaller `f` expanded (Korf's alpha pruning at its
/// best), so the expansions of a call grow with the depth and with the
/// heuristic's error, not with the full width. Then `h(s) := max(h(s), value)` and the agent
/// takes the first action towards the best frontier node. Only `s` learns;
/// one action per call. Pathmax (see [`AStar`]) keeps `value >= c(s, s1) +
/// h(s1)` for the state `s1` moved to, the invariant of Korf's
/// completeness argument, and the learned values stay admissible.
///
/// Only states at depth below `d` are expanded: the states within `d - 1`
/// actions of `s` (on an 8-connected grid, `(2d - 1)^2`), each once unless
/// a cheaper path to it reopens it (learned values can make the heuristic
/// inconsistent). The budget passed to
/// [`next_action`](RealTimePlanner::next_action) can stop it earlier; then
/// the smallest `g + h` over the open nodes (still a lower bound) is used.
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
    learner: Learner<D>,
}

impl<D: Domain> Lrta<D> {
    /// LRTA* with lookahead depth `depth` (at least 1; 0 is taken as 1).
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
    /// use planners::{Lrta, RealTimePlanner};
    /// assert_eq!(RealTimePlanner::<Line>::name(&Lrta::new(0)), "LRTA*(depth=1)");
    /// ```
    pub fn new(depth: u32) -> Self {
        Lrta {
            depth: depth.max(1),
            learner: Learner::new(AStar::new()),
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
    ) -> Plan<D::Action> {
        if d.is_goal(at) {
            return Plan::empty(Status::Reached, SearchStats::default());
        }
        let found = self
            .learner
            .minimin(d, at, h, self.depth, budget, &SearchStats::default());
        let mut stats = *self.learner.engine().stats();
        let key = d.key(at);
        let base = h.estimate(at);
        match found {
            Minimin::NoExpansion => Plan::empty(Status::BudgetExhausted, stats),
            Minimin::Unreachable => {
                self.learner.raise(&key, base, f64::INFINITY, &mut stats);
                Plan::empty(Status::Unreachable, stats)
            }
            Minimin::Best {
                node: target,
                value,
            } => {
                self.learner.raise(&key, base, value, &mut stats);
                let engine = self.learner.engine();
                let node = engine.node(engine.ancestor(target, 1));
                let status = if node.goal {
                    Status::Reached
                } else {
                    Status::Partial
                };
                Plan {
                    status,
                    actions: node.action.clone().into_iter().collect(),
                    cost: node.g,
                    stats,
                }
            }
        }
    }

    fn reset(&mut self) {
        self.learner.forget();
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
    learner: Learner<D>,
    succ: Vec<Successor<D::State, D::Action>>,
}

impl<D: Domain> Rta<D> {
    /// RTA* with lookahead depth `depth` (at least 1; 0 is taken as 1).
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
    /// use planners::{Rta, RealTimePlanner};
    /// assert_eq!(RealTimePlanner::<Line>::name(&Rta::new(5)), "RTA*(depth=5)");
    /// ```
    pub fn new(depth: u32) -> Self {
        Rta {
            depth: depth.max(1),
            learner: Learner::new(AStar::new()),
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
    ) -> Plan<D::Action> {
        let mut stats = SearchStats::default();
        if d.is_goal(at) {
            return Plan::empty(Status::Reached, stats);
        }
        if budget.exhausted(&stats) {
            return Plan::empty(Status::BudgetExhausted, stats);
        }
        // Expand the current state ourselves: RTA* needs every successor's
        // value, not only the best one.
        self.succ.clear();
        d.successors(at, &mut self.succ);
        stats.expanded += 1;
        stats.generated += self.succ.len() as u64;
        let mut best: Option<(usize, f64)> = None;
        let mut second = f64::INFINITY;
        for (i, s) in self.succ.iter().enumerate() {
            let value = if d.is_goal(&s.state) {
                s.cost
            } else if self.depth == 1 {
                s.cost + self.learner.value(&d.key(&s.state), h.estimate(&s.state))
            } else {
                let found = self
                    .learner
                    .minimin(d, &s.state, h, self.depth - 1, budget, &stats);
                stats.add(self.learner.engine().stats());
                match found.value() {
                    Some(value) => s.cost + value,
                    // Out of budget before expanding s': its own estimate.
                    None => s.cost + self.learner.value(&d.key(&s.state), h.estimate(&s.state)),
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
            self.learner.raise(&key, base, f64::INFINITY, &mut stats);
            return Plan::empty(Status::Unreachable, stats);
        };
        // With a single successor there is no alternative: learn its value.
        let learn = if self.succ.len() == 1 { value } else { second };
        self.learner.raise(&key, base, learn, &mut stats);
        let s = &self.succ[i];
        let status = if d.is_goal(&s.state) {
            Status::Reached
        } else {
            Status::Partial
        };
        Plan {
            status,
            actions: vec![s.action.clone()],
            cost: s.cost,
            stats,
        }
    }

    fn reset(&mut self) {
        self.learner.forget();
    }
}
