//! The local search shared by the real-time planners: one bounded run of the
//! stepping A* from the agent's state, with the learned values.

use crate::astar::{AStar, NodeId, Stop};
use crate::realtime::{Learned, WithLearned};
use crate::{Budget, Domain, Either, Expansions, Heuristic, SearchStats};

/// How a local search ended.
pub(crate) enum Frontier {
    /// The best frontier node (a goal, a node at the depth limit, or the
    /// best open node when the budget ran out); never the root.
    Target(NodeId),
    /// The budget ran out before the root was expanded.
    NoExpansion,
    /// No goal is reachable from the root.
    Unreachable,
}

/// Runs A* from `at` until a goal or depth-limited node is best, the open
/// list is empty, or `budget` or `lookahead` expansions are spent.
#[expect(
    clippy::too_many_arguments,
    reason = "internal helper shared by four planners"
)]
pub(crate) fn search<D: Domain>(
    engine: &mut AStar<D>,
    table: &Learned<D::Key>,
    d: &D,
    at: &D::State,
    h: &dyn Heuristic<D::State>,
    budget: &mut dyn Budget,
    lookahead: u64,
    prior: &SearchStats,
) -> Frontier {
    let eval = WithLearned { base: h, table };
    engine.init_eval(d, at.clone(), &eval);
    let mut both = Either(budget, Expansions(lookahead.saturating_add(prior.expanded)));
    let target = match engine.run_eval(d, &eval, &mut both, prior) {
        Stop::Goal(id) | Stop::DepthLimit(id) => Some(id),
        Stop::Budget => engine.best_open(),
        Stop::Empty => return Frontier::Unreachable,
    };
    match target {
        Some(0) => Frontier::NoExpansion,
        Some(id) => Frontier::Target(id),
        None => Frontier::Unreachable,
    }
}

/// Formats a lookahead for planner names.
pub(crate) fn show(lookahead: u64) -> String {
    if lookahead == u64::MAX {
        "unbounded".to_string()
    } else {
        lookahead.to_string()
    }
}
