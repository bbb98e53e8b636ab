//! A* and weighted A* behind the real-time interface: a planner that plans
//! to the goal in one call, so that registries and agent loops treat every
//! planner alike.

use crate::{AStar, Budget, Domain, Heuristic, Plan, RealTimePlanner};

/// Offline A* (`weight = 1`) or weighted A* as a [`RealTimePlanner`]: each
/// call searches from the agent's state to the goal within the budget and
/// returns the whole plan ([`Status::Reached`](crate::Status)), or no
/// action if the budget ran out first or no goal is reachable. It learns
/// nothing, so [`reset`](RealTimePlanner::reset) does nothing.
///
/// # Example
///
/// ```
/// use planners::{Offline, RealTimePlanner, Status, Unlimited};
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
/// let mut p = Offline::new(1.0);
/// assert_eq!(RealTimePlanner::<Line>::name(&p), "A*");
/// let out = p.next_action(&Line, &0, &|s: &i64| (3 - s).abs() as f64, &mut Unlimited);
/// assert_eq!((out.status, out.actions), (Status::Reached, vec![1, 1, 1]));
/// ```
pub struct Offline<D: Domain> {
    engine: AStar<D>,
}

impl<D: Domain> Offline<D> {
    /// A* for `weight = 1`, weighted A* (`f = g + weight * h`) otherwise.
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
    /// use planners::{Offline, RealTimePlanner};
    /// assert_eq!(RealTimePlanner::<Line>::name(&Offline::new(2.0)), "wA*(weight=2)");
    /// ```
    pub fn new(weight: f64) -> Self {
        Offline {
            engine: AStar::with_weight(weight),
        }
    }

    /// The same planner keeping every node's first path
    /// ([`AStar::set_keep_first_path`]).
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
    /// let p: planners::Offline<Line> = planners::Offline::new(1.0).keep_first_path(true);
    /// # let _ = p;
    /// ```
    pub fn keep_first_path(mut self, on: bool) -> Self {
        self.engine.set_keep_first_path(on);
        self
    }
}

impl<D: Domain> RealTimePlanner<D> for Offline<D> {
    fn name(&self) -> String {
        let w = self.engine.weight();
        if w == 1.0 {
            "A*".to_string()
        } else {
            format!("wA*(weight={w})")
        }
    }

    fn next_action(
        &mut self,
        d: &D,
        at: &D::State,
        h: &dyn Heuristic<D::State>,
        budget: &mut dyn Budget,
    ) -> Plan<D::Action> {
        self.engine.solve(d, at.clone(), h, budget)
    }

    fn reset(&mut self) {}
}
