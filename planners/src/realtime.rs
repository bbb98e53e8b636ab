//! The real-time planner interface and the learned-value table they share.

use crate::astar::Eval;
use crate::hash::FastMap;
use crate::{Budget, Domain, Heuristic, Outcome, SearchStats};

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
    ) -> Outcome<D::Action>;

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

/// Learned heuristic values, one per key, stored as the difference from the
/// base heuristic (HOG2's habit): the value of a state is
/// `base(s) + delta(key(s))`, with `delta = 0` for states never updated. The
/// difference keeps the table small (only updated states) and lets the base
/// heuristic be passed at every call. Values only ever rise.
#[derive(Clone, Debug)]
pub(crate) struct Learned<K> {
    delta: FastMap<K, f64>,
}

impl<K: Eq + std::hash::Hash + Clone> Learned<K> {
    pub(crate) fn new() -> Self {
        Learned {
            delta: FastMap::default(),
        }
    }

    pub(crate) fn clear(&mut self) {
        self.delta.clear();
    }

    /// The learned value of a state whose base estimate is `base`.
    #[inline]
    pub(crate) fn value(&self, key: &K, base: f64) -> f64 {
        match self.delta.get(key) {
            Some(d) => base + d,
            None => base,
        }
    }

    /// Raises the value of `key` to `new` if that is higher; counts it.
    pub(crate) fn raise(&mut self, key: &K, base: f64, new: f64, stats: &mut SearchStats) {
        if base == f64::INFINITY {
            return;
        }
        let old = self.value(key, base);
        if new > old {
            self.delta.insert(key.clone(), new - base);
            stats.heuristic_updates += 1;
            if new < f64::INFINITY {
                stats.learned += new - old;
            }
        }
    }
}

/// The base heuristic plus the learned values, as the engine's evaluator.
pub(crate) struct WithLearned<'a, D: Domain> {
    pub(crate) base: &'a dyn Heuristic<D::State>,
    pub(crate) table: &'a Learned<D::Key>,
}

impl<D: Domain> Eval<D> for WithLearned<'_, D> {
    #[inline]
    fn eval(&self, s: &D::State, k: &D::Key) -> f64 {
        self.table.value(k, self.base.estimate(s))
    }
}
