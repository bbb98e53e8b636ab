//! RTAA* (Koenig & Likhachev 2006).

use crate::astar::AStar;
use crate::local::{Frontier, search, show};
use crate::realtime::Learned;
use crate::{Budget, Domain, Heuristic, Outcome, RealTimePlanner, SearchStats, Status};

/// Real-Time Adaptive A* (Koenig & Likhachev 2006, "Real-time adaptive A*",
/// AAMAS): A* from the current state bounded by `lookahead` expansions (and
/// the budget), then every closed state learns `h(s) := f(best open) - g(s)`
/// (never lowering a value), then the agent moves along the path to the best
/// open state. Cheaper learning than LSS-LRTA* (one pass, no queue), values
/// a little less informed.
///
/// # Example
///
/// ```
/// use planners::{Domain, Expansions, RealTimePlanner, Rtaa, Status, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 10 }
/// # }
/// let mut p = Rtaa::new(4);
/// assert_eq!(RealTimePlanner::<Line>::name(&p), "RTAA*(lookahead=4)");
/// let out = p.next_action(&Line, &0, &|s: &i64| (10 - s).abs() as f64, &mut Expansions(100));
/// assert_eq!((out.status, out.actions.len()), (Status::Partial, 4));
/// ```
pub struct Rtaa<D: Domain> {
    lookahead: u64,
    engine: AStar<D>,
    table: Learned<D::Key>,
}

impl<D: Domain> Rtaa<D> {
    /// RTAA* expanding at most `lookahead` states per call (`u64::MAX`:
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
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
    /// # }
    /// use planners::{RealTimePlanner, Rtaa};
    /// let p = Rtaa::new(u64::MAX);
    /// assert_eq!(RealTimePlanner::<Line>::name(&p), "RTAA*(lookahead=unbounded)");
    /// ```
    pub fn new(lookahead: u64) -> Self {
        Rtaa {
            lookahead,
            engine: AStar::new(),
            table: Learned::new(),
        }
    }
}

impl<D: Domain> RealTimePlanner<D> for Rtaa<D> {
    fn name(&self) -> String {
        format!("RTAA*(lookahead={})", show(self.lookahead))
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
        self.engine.set_depth_limit(None);
        let found = search(
            &mut self.engine,
            &self.table,
            d,
            at,
            h,
            budget,
            self.lookahead,
            &SearchStats::default(),
        );
        let mut stats = *self.engine.stats();
        let (target, best_f) = match found {
            Frontier::NoExpansion => return Outcome::empty(Status::BudgetExhausted, stats),
            Frontier::Unreachable => (None, f64::INFINITY),
            Frontier::Target(id) => (Some(id), self.engine.f(id)),
        };
        for u in self.engine.closed() {
            let node = self.engine.node(u);
            self.table.raise(
                &d.key(&node.state),
                h.estimate(&node.state),
                best_f - node.g,
                &mut stats,
            );
        }
        let Some(target) = target else {
            return Outcome::empty(Status::Unreachable, stats);
        };
        let node = self.engine.node(target);
        Outcome {
            status: if node.goal {
                Status::Reached
            } else {
                Status::Partial
            },
            actions: self.engine.path(target),
            cost: node.g,
            stats,
        }
    }

    fn reset(&mut self) {
        self.table.clear();
    }
}
