//! The result of a planning call.

use crate::SearchStats;

/// How a planning call ended (OMPL's `PlannerStatus`).
///
/// # Example
///
/// ```
/// use planners::Status;
/// assert!(Status::Reached.has_plan());
/// assert!(!Status::BudgetExhausted.has_plan());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// The actions lead to a goal (an empty list if the state is a goal).
    Reached,
    /// Real-time planners: the actions are a prefix towards the goal chosen
    /// within the budget; call again from where they lead.
    Partial,
    /// The budget ran out before any action could be chosen (the actions are
    /// empty). Offline search: before a goal was found.
    BudgetExhausted,
    /// The search proved that no goal is reachable (the actions are empty).
    Unreachable,
}

impl Status {
    /// Whether the plan carries actions to execute (or is already there).
    ///
    /// # Example
    ///
    /// ```
    /// use planners::Status;
    /// assert!(Status::Partial.has_plan());
    /// assert!(!Status::Unreachable.has_plan());
    /// ```
    pub fn has_plan(self) -> bool {
        matches!(self, Status::Reached | Status::Partial)
    }
}

/// What a planning call returns: how it ended, the actions to execute and
/// what the search did (named `Plan` so that it does not collide with the
/// outcome of a simulated run, `ladder::sim::Outcome`).
///
/// # Example
///
/// ```
/// use planners::{Plan, SearchStats, Status};
/// let o: Plan<char> = Plan {
///     status: Status::Reached,
///     actions: vec!['a'],
///     cost: 1.0,
///     stats: SearchStats::default(),
/// };
/// assert_eq!(o.actions.len(), 1);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Plan<A> {
    /// How the call ended.
    pub status: Status,
    /// The actions to execute, in order.
    pub actions: Vec<A>,
    /// The cost of `actions`.
    pub cost: f64,
    /// What this call did.
    pub stats: SearchStats,
}

impl<A> Plan<A> {
    /// A plan without actions.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::{Plan, SearchStats, Status};
    /// let o = Plan::<u8>::empty(Status::Unreachable, SearchStats::default());
    /// assert!(o.actions.is_empty() && o.cost == 0.0);
    /// ```
    pub fn empty(status: Status, stats: SearchStats) -> Self {
        Plan {
            status,
            actions: Vec::new(),
            cost: 0.0,
            stats,
        }
    }
}
