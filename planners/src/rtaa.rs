//! RTAA* (Koenig & Likhachev 2006): the local search of [`LocalSearch`]
//! with the learning rule [`RtaaLearning`].

use crate::astar::NodeId;
use crate::{Domain, Heuristic, Learner, LearningRule, LocalSearch, SearchStats};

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
pub type Rtaa<D> = LocalSearch<D, RtaaLearning>;

/// The learning rule of RTAA*: every closed state `s` of the local search
/// space learns `h(s) := f(target) - g(s)` (never lowering a value), where
/// `target` is the best frontier node (`f = INFINITY` if no goal is
/// reachable).
///
/// # Example
///
/// ```
/// use planners::{LearningRule, RtaaLearning};
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// assert_eq!(LearningRule::<Line>::name(&RtaaLearning), "RTAA*");
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct RtaaLearning;

impl<D: Domain> LearningRule<D> for RtaaLearning {
    fn name(&self) -> &str {
        "RTAA*"
    }

    fn learn(
        &mut self,
        learner: &mut Learner<D>,
        d: &D,
        h: &dyn Heuristic<D::State>,
        target: Option<NodeId>,
        stats: &mut SearchStats,
    ) {
        let (engine, values) = learner.split_mut();
        let best_f = target.map_or(f64::INFINITY, |id| engine.f(id));
        for u in engine.closed() {
            let node = engine.node(u);
            values.raise(
                &d.key(&node.state),
                h.estimate(&node.state),
                best_f - node.g,
                stats,
            );
        }
    }
}
