//! The local-search loop that LSS-LRTA* and RTAA* share, with the learning
//! rule as a parameter.

use crate::astar::{AStar, NodeId};
use crate::learner::{Frontier, Learner, show};
use crate::{Budget, Domain, Heuristic, Plan, RealTimePlanner, SearchStats, Status};

/// How a [`LocalSearch`] planner learns after each bounded A* from the
/// agent's state: the one thing LSS-LRTA* ([`DijkstraLearning`](crate::DijkstraLearning))
/// and RTAA* ([`RtaaLearning`](crate::RtaaLearning)) do differently.
///
/// A rule reads the local search space in the learner's engine (its closed
/// and open nodes, and, if [`records_edges`](LearningRule::records_edges),
/// the successors of every expansion) and raises values with
/// [`Learner::raise`]. For the planner's learned values to stay admissible,
/// every value it learns must be a lower bound on the cost to the goal.
///
/// # Example
///
/// A rule that learns at the root only, `h(root) := f(target)`, used by a
/// [`LocalSearch`] planner:
///
/// ```
/// use planners::{Domain, Expansions, Heuristic, Learner, LearningRule, LocalSearch, NodeId,
///     RealTimePlanner, SearchStats, Status, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 10 }
/// # }
/// #[derive(Default)]
/// struct RootOnly;
/// impl<D: Domain> LearningRule<D> for RootOnly {
///     fn name(&self) -> &str { "root-only" }
///     fn learn(&mut self, l: &mut Learner<D>, d: &D, h: &dyn Heuristic<D::State>,
///              target: Option<NodeId>, stats: &mut SearchStats) {
///         let f = target.map_or(f64::INFINITY, |id| l.engine().f(id));
///         let root = l.engine().node(0).state.clone();
///         l.raise(&d.key(&root), h.estimate(&root), f, stats);
///     }
/// }
/// let mut p: LocalSearch<Line, RootOnly> = LocalSearch::new(3);
/// assert_eq!(RealTimePlanner::<Line>::name(&p), "root-only(lookahead=3)");
/// let out = p.next_action(&Line, &0, &|s: &i64| (10 - s).abs() as f64, &mut Expansions(100));
/// assert_eq!((out.status, out.actions), (Status::Partial, vec![1, 1, 1]));
/// ```
pub trait LearningRule<D: Domain> {
    /// The planner's name without parameters, e.g. `LSS-LRTA*`.
    fn name(&self) -> &str;

    /// Whether the engine must record the successors of every expansion
    /// (for rules that walk the local search space backwards; default: no).
    fn records_edges(&self) -> bool {
        false
    }

    /// Learns from the local search that just ended in `learner`'s engine.
    /// `target` is the best frontier node the agent will move to, `None` if
    /// the search proved that no goal is reachable. Updates go to `stats`.
    fn learn(
        &mut self,
        learner: &mut Learner<D>,
        d: &D,
        h: &dyn Heuristic<D::State>,
        target: Option<NodeId>,
        stats: &mut SearchStats,
    );
}

/// The real-time planner of the LSS-LRTA* family: at each call, A* from
/// the agent's state, bounded by `lookahead` expansions (and the budget)
/// and evaluated with the learned values; then the rule `R` learns; then
/// the agent moves along the path to the best frontier node (all of it: the
/// returned actions reach that node, or the goal).
///
/// [`LssLrta`](crate::LssLrta) and [`Rtaa`](crate::Rtaa) are this planner
/// with their rules; a new rule is a new planner (see [`LearningRule`]).
///
/// # Example
///
/// ```
/// use planners::{DijkstraLearning, LocalSearch, LssLrta, RealTimePlanner};
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// let p: LssLrta<Line> = LocalSearch::with_rule(8, DijkstraLearning::default());
/// assert_eq!(p.name(), "LSS-LRTA*(lookahead=8)");
/// assert_eq!(p.lookahead(), 8);
/// ```
pub struct LocalSearch<D: Domain, R> {
    lookahead: u64,
    learner: Learner<D>,
    rule: R,
}

impl<D: Domain, R: LearningRule<D> + Default> LocalSearch<D, R> {
    /// The planner expanding at most `lookahead` states per call
    /// (`u64::MAX`: unbounded, the budget alone decides), with the rule's
    /// default.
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
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// use planners::{LssLrta, RealTimePlanner};
    /// let p = LssLrta::new(u64::MAX);
    /// assert_eq!(RealTimePlanner::<Line>::name(&p), "LSS-LRTA*(lookahead=unbounded)");
    /// ```
    pub fn new(lookahead: u64) -> Self {
        Self::with_rule(lookahead, R::default())
    }
}

impl<D: Domain, R: LearningRule<D>> LocalSearch<D, R> {
    /// The planner with the rule `rule`.
    ///
    /// # Example
    ///
    /// See [`LocalSearch`].
    pub fn with_rule(lookahead: u64, rule: R) -> Self {
        let mut engine = AStar::new();
        engine.set_record_edges(rule.records_edges());
        LocalSearch {
            lookahead,
            learner: Learner::new(engine),
            rule,
        }
    }

    /// The lookahead (expansions per call).
    ///
    /// # Example
    ///
    /// See [`LocalSearch`].
    pub fn lookahead(&self) -> u64 {
        self.lookahead
    }

    /// What the planner has learned so far.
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
    /// use planners::{Expansions, RealTimePlanner, Rtaa};
    /// let mut p = Rtaa::new(2);
    /// let h = |s: &i64| if *s == 0 { 0.0 } else { (3 - s).abs() as f64 };
    /// p.next_action(&Line, &0, &h, &mut Expansions(2));
    /// assert!(p.learner().learned() > 0);
    /// ```
    pub fn learner(&self) -> &Learner<D> {
        &self.learner
    }
}

impl<D: Domain, R: LearningRule<D>> RealTimePlanner<D> for LocalSearch<D, R> {
    fn name(&self) -> String {
        format!("{}(lookahead={})", self.rule.name(), show(self.lookahead))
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
        self.learner.engine_mut().set_depth_limit(None);
        let found = self.learner.search(d, at, h, budget, self.lookahead);
        let mut stats = *self.learner.engine().stats();
        let target = match found {
            Frontier::NoExpansion => return Plan::empty(Status::BudgetExhausted, stats),
            Frontier::Unreachable => None,
            Frontier::Target(id) => Some(id),
        };
        self.rule.learn(&mut self.learner, d, h, target, &mut stats);
        let Some(target) = target else {
            return Plan::empty(Status::Unreachable, stats);
        };
        let engine = self.learner.engine();
        let node = engine.node(target);
        Plan {
            status: if node.goal {
                Status::Reached
            } else {
                Status::Partial
            },
            actions: engine.path(target),
            cost: node.g,
            stats,
        }
    }

    fn reset(&mut self) {
        self.learner.forget();
    }
}
