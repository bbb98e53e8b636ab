//! The real-time planner interface.

use crate::{Budget, Domain, Heuristic, Plan};

/// A real-time heuristic search planner: plans within a budget from the
/// agent's current state, returns the next action (or a short prefix of
/// actions), and keeps what it learned across calls.
///
/// The planners of this crate store what they learn per
/// [`Domain::key`](crate::Domain::key), as the difference from the base
/// heuristic (HOG2's habit): a state's value is `h(s) + delta(key(s))`,
/// with `delta = 0` for states never updated, and values only rise. The
/// table holds only updated states, and the base heuristic is the one
/// passed at each call.
///
/// A new planner implements these three methods; the agent loop
/// ([`run_agent`](crate::run_agent)), the conformance suite and the benches
/// take any `RealTimePlanner`.
///
/// # Example
///
/// ```
/// use planners::{Domain, Expansions, LssLrta, RealTimePlanner, Status, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// let mut p = LssLrta::new(8);
/// assert_eq!(RealTimePlanner::<Line>::name(&p), "LSS-LRTA*(lookahead=8)");
/// let h = |s: &i64| (3 - s).abs() as f64;
/// let out = p.next_action(&Line, &0, &h, &mut Expansions(100));
/// assert_eq!((out.status, out.actions), (Status::Reached, vec![1, 1, 1]));
/// ```
pub trait RealTimePlanner<D: Domain> {
    /// The algorithm with its parameters, e.g. `"LSS-LRTA*(lookahead=32)"`.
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
    /// use planners::{LssLrta, RealTimePlanner};
    /// assert_eq!(RealTimePlanner::<Line>::name(&LssLrta::new(32)), "LSS-LRTA*(lookahead=32)");
    /// ```
    fn name(&self) -> String;

    /// Plans from `at` within `budget` (and the planner's own lookahead) and
    /// returns the actions to execute now. `h` is the base heuristic; the
    /// planner adds what it learned. The budget sees the statistics of this
    /// call only.
    ///
    /// A move needs at least one expansion (of `at`): a budget exhausted
    /// before it returns [`Status::BudgetExhausted`](crate::Status) with no
    /// action and learns nothing.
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
    /// use planners::{Expansions, Rtaa, RealTimePlanner, Status};
    /// let h = |s: &i64| (3 - s).abs() as f64;
    /// let mut p = Rtaa::new(8);
    /// let out = p.next_action(&Line, &0, &h, &mut Expansions(0));
    /// assert_eq!((out.status, out.actions.len()), (Status::BudgetExhausted, 0));
    /// let out = p.next_action(&Line, &0, &h, &mut Expansions(2));
    /// assert_eq!((out.status, out.actions), (Status::Partial, vec![1, 1]));
    /// ```
    fn next_action(
        &mut self,
        d: &D,
        at: &D::State,
        h: &dyn Heuristic<D::State>,
        budget: &mut dyn Budget,
    ) -> Plan<D::Action>;

    /// Forgets everything learned.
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
    /// use planners::{Expansions, Lrta, RealTimePlanner};
    /// // A heuristic that is too low at state 0 makes LRTA* learn there.
    /// let h = |s: &i64| if *s == 0 { 0.0 } else { (3 - s).abs() as f64 };
    /// let mut p = Lrta::new(1);
    /// let mut step = |p: &mut Lrta<Line>, at: i64| p.next_action(&Line, &at, &h, &mut Expansions(1)).actions;
    /// assert_eq!(step(&mut p, 1), vec![-1]); // misled towards 0
    /// step(&mut p, 0); // learns h(0) = 3
    /// assert_eq!(step(&mut p, 1), vec![1]);
    /// p.reset();
    /// assert_eq!(step(&mut p, 1), vec![-1]); // misled again
    /// ```
    fn reset(&mut self);
}
