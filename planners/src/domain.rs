//! The search problem: states, keys, actions and successors.

use std::hash::Hash;

/// One edge out of a state: the state reached, the action that reaches it and
/// its cost.
///
/// Costs must be finite and non-negative; the planners rely on it.
///
/// # Example
///
/// ```
/// use planners::Successor;
/// let s = Successor { state: 3_i32, action: '+', cost: 1.0 };
/// assert_eq!(s.state, 3);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Successor<S, A> {
    /// The state the action leads to.
    pub state: S,
    /// The action taken.
    pub action: A,
    /// The cost of the action (finite, `>= 0`).
    pub cost: f64,
}

/// A search problem with a goal predicate, in the style of the `pathfinding`
/// crate but as a trait so that planners can keep state between calls.
///
/// States may be continuous: every table (closed list, learned heuristic
/// values) is keyed by [`Domain::key`], a quantized identity of the state.
/// Two states with the same key are treated as the same state.
///
/// # Example
///
/// A line of integers where the goal is `5`:
///
/// ```
/// use planners::{Domain, Successor};
///
/// struct Line;
/// impl Domain for Line {
///     type State = i64;
///     type Key = i64;
///     type Action = i64;
///     fn key(&self, s: &i64) -> i64 { *s }
///     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
///         for step in [-1, 1] {
///             out.push(Successor { state: s + step, action: step, cost: 1.0 });
///         }
///     }
///     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
/// }
///
/// let mut out = Vec::new();
/// Line.successors(&0, &mut out);
/// assert_eq!(out.len(), 2);
/// assert!(Line.is_goal(&5));
/// ```
pub trait Domain {
    /// A state of the problem (may be continuous).
    type State: Clone;
    /// The identity of a state in tables (quantized if states are continuous).
    type Key: Eq + Hash + Clone;
    /// An action leading from one state to a successor.
    type Action: Clone;

    /// The table key of `s`.
    fn key(&self, s: &Self::State) -> Self::Key;

    /// Appends the successors of `s` to `out` (which the caller has cleared).
    fn successors(&self, s: &Self::State, out: &mut Vec<Successor<Self::State, Self::Action>>);

    /// Whether `s` satisfies the goal.
    fn is_goal(&self, s: &Self::State) -> bool;

    /// [`Domain::successors`] for the A* engine, and the successors' keys
    /// where the domain has them at hand. Appends the successors of `s` to
    /// `out` as [`Domain::successors`] does, in its order, except that it
    /// may leave out a successor whose key an earlier successor of the
    /// list has, at no lower cost: the engine would ignore it (it reaches
    /// the node of the earlier one from the same parent at no lower cost;
    /// only the count of generated states and a repeated recorded edge
    /// would differ). A domain that can give the keys more cheaply than
    /// [`Domain::key`] one by one (for example from a memo of its
    /// successor lists, where the keys were computed once) also appends
    /// `key(&out[i].state)` for each to `keys`, in the same order, and
    /// returns `true`. The caller clears both buffers. The default calls
    /// [`Domain::successors`], leaves `keys` empty and returns `false`: the
    /// engine then calls [`Domain::key`] on each successor. The A* engine
    /// ([`crate::AStar`], and so every planner built on it) calls this;
    /// debug builds check that the keys given are those of
    /// [`Domain::key`].
    ///
    /// ```
    /// use planners::{Domain, Successor};
    /// struct Line;
    /// impl Domain for Line {
    ///     type State = i64;
    ///     type Key = i64;
    ///     type Action = i64;
    ///     fn key(&self, s: &i64) -> i64 { *s }
    ///     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    ///         out.push(Successor { state: s + 1, action: 1, cost: 1.0 });
    ///     }
    ///     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
    /// }
    /// let (mut out, mut keys) = (Vec::new(), Vec::new());
    /// // The default gives no keys: the caller computes them.
    /// assert!(!Line.successors_keyed(&0, &mut out, &mut keys));
    /// assert_eq!((out.len(), keys.len()), (1, 0));
    /// ```
    fn successors_keyed(
        &self,
        s: &Self::State,
        out: &mut Vec<Successor<Self::State, Self::Action>>,
        keys: &mut Vec<Self::Key>,
    ) -> bool {
        let _ = keys;
        self.successors(s, out);
        false
    }
}
