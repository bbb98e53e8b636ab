//! The local-search kit of the real-time planners: a table of learned
//! heuristic values and the stepping A* engine in one struct, [`Learner`],
//! whose methods are the searches the planners of this crate are made of
//! (a bounded A* from the agent's state, Korf's minimin lookahead).
//!
//! Everything here is public so that a planner can be written outside the
//! crate: `examples/path_learning.rs` builds one from a [`Learner`] and a
//! [`LearningRule`](crate::LearningRule).

use crate::astar::{AStar, Eval, NodeId, Stop};
use crate::hash::FastMap;
use crate::{Budget, Domain, Either, Expansions, Heuristic, SearchStats};

/// How a bounded local search ([`Learner::search`]) ended.
///
/// # Example
///
/// ```
/// use planners::{Frontier, Learner};
/// # use planners::{AStar, Domain, Successor, Unlimited};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
/// # }
/// let h = |s: &i64| (5 - s).abs() as f64;
/// let mut l = Learner::new(AStar::new());
/// let Frontier::Target(id) = l.search(&Line, &0, &h, &mut Unlimited, 2) else { panic!() };
/// assert_eq!(l.engine().node(id).state, 2);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Frontier {
    /// The best frontier node (a goal, a node at the depth limit, or the
    /// best open node when the budget ran out); never the root.
    Target(NodeId),
    /// The budget ran out before the root was expanded.
    NoExpansion,
    /// No goal is reachable from the root.
    Unreachable,
}

/// What Korf's minimin lookahead ([`Learner::minimin`]) found.
///
/// # Example
///
/// ```
/// use planners::{Learner, Minimin};
/// # use planners::{AStar, Domain, Successor, Unlimited};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
/// # }
/// let h = |s: &i64| (5 - s).abs() as f64;
/// let mut l = Learner::new(AStar::with_weight(0.0));
/// let found = l.minimin(&Line, &0, &h, 3, &mut Unlimited, &Default::default());
/// let Minimin::Best { node, value } = found else { panic!() };
/// assert_eq!((l.engine().node(node).state, value), (3, 5.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Minimin {
    /// The budget ran out before the root was expanded.
    NoExpansion,
    /// No goal is reachable within the space searched.
    Unreachable,
    /// The best frontier node and its value `g + h`.
    Best {
        /// The frontier node.
        node: NodeId,
        /// Its value, a lower bound on the cost from the root if the
        /// learned values are admissible.
        value: f64,
    },
}

impl Minimin {
    /// The value: `INFINITY` if unreachable, `None` if nothing was expanded.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::Minimin;
    /// assert_eq!(Minimin::Unreachable.value(), Some(f64::INFINITY));
    /// assert_eq!(Minimin::NoExpansion.value(), None);
    /// ```
    pub fn value(&self) -> Option<f64> {
        match *self {
            Minimin::NoExpansion => None,
            Minimin::Unreachable => Some(f64::INFINITY),
            Minimin::Best { value, .. } => Some(value),
        }
    }
}

/// The learned heuristic values and the search engine of one real-time
/// planner.
///
/// Learned values are stored per [`Domain::key`] as the difference from the
/// base heuristic (HOG2's habit): a state's value is `h(s) + delta(key(s))`,
/// with `delta = 0` for states never updated, so the table holds only
/// updated states and the base heuristic can be passed at every call.
/// Values only ever rise ([`Learner::raise`]).
///
/// The engine evaluates every node it generates with the learned values
/// ([`Learner::search`], [`Learner::minimin`]); after a search, read its
/// lists with [`Learner::engine`] and learn with [`Learner::raise`].
///
/// # Example
///
/// A one-state learning rule by hand: search two expansions ahead, then
/// raise the root to the best frontier value.
///
/// ```
/// use planners::{AStar, Frontier, Learner, SearchStats, Unlimited};
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
/// # }
/// let h = |_: &i64| 0.0; // uninformed
/// let mut l = Learner::new(AStar::new());
/// let Frontier::Target(id) = l.search(&Line, &0, &h, &mut Unlimited, 2) else { panic!() };
/// let f = l.engine().f(id);
/// let mut stats = SearchStats::default();
/// l.raise(&0, h(&0), f, &mut stats);
/// assert_eq!((l.value(&0, 0.0), stats.heuristic_updates), (1.0, 1));
/// l.forget();
/// assert_eq!(l.value(&0, 0.0), 0.0);
/// ```
pub struct Learner<D: Domain> {
    engine: AStar<D>,
    values: LearnedValues<D::Key>,
}

/// Learned heuristic values, one per key, stored as the difference from the
/// base heuristic (see [`Learner`]). Values only ever rise.
///
/// # Example
///
/// ```
/// use planners::{LearnedValues, SearchStats};
/// let mut v = LearnedValues::default();
/// let mut stats = SearchStats::default();
/// v.raise(&'a', 1.0, 3.0, &mut stats);
/// assert_eq!((v.value(&'a', 1.0), v.value(&'b', 1.0), v.len()), (3.0, 1.0, 1));
/// ```
#[derive(Clone, Debug)]
pub struct LearnedValues<K> {
    delta: FastMap<K, f64>,
}

impl<K> Default for LearnedValues<K> {
    fn default() -> Self {
        LearnedValues {
            delta: FastMap::default(),
        }
    }
}

impl<K: Eq + std::hash::Hash + Clone> LearnedValues<K> {
    /// The learned value of a state with key `key` whose base estimate is
    /// `base`.
    ///
    /// # Example
    ///
    /// See [`LearnedValues`].
    #[inline]
    pub fn value(&self, key: &K, base: f64) -> f64 {
        match self.delta.get(key) {
            Some(d) => base + d,
            None => base,
        }
    }

    /// Raises the value of `key` (base estimate `base`) to `new` if that is
    /// higher, and counts it in `stats` (`heuristic_updates`, and the
    /// increase in `learned` unless `new` is infinite). States whose base
    /// estimate is infinite are left alone (nothing can raise them).
    ///
    /// # Example
    ///
    /// ```
    /// use planners::{LearnedValues, SearchStats};
    /// let mut v = LearnedValues::default();
    /// let mut stats = SearchStats::default();
    /// v.raise(&3, 2.0, 4.5, &mut stats);
    /// v.raise(&3, 2.0, 1.0, &mut stats); // lower: ignored
    /// assert_eq!((v.value(&3, 2.0), stats.heuristic_updates, stats.learned), (4.5, 1, 2.5));
    /// ```
    pub fn raise(&mut self, key: &K, base: f64, new: f64, stats: &mut SearchStats) {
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

    /// The number of keys whose value was raised.
    ///
    /// # Example
    ///
    /// See [`LearnedValues`].
    pub fn len(&self) -> usize {
        self.delta.len()
    }

    /// Whether nothing was learned.
    ///
    /// # Example
    ///
    /// ```
    /// assert!(planners::LearnedValues::<u8>::default().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.delta.is_empty()
    }

    /// Forgets every learned value.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::{LearnedValues, SearchStats};
    /// let mut v = LearnedValues::default();
    /// v.raise(&1, 0.0, 1.0, &mut SearchStats::default());
    /// v.clear();
    /// assert!(v.is_empty());
    /// ```
    pub fn clear(&mut self) {
        self.delta.clear();
    }
}

/// The base heuristic plus the learned values, as the engine's evaluator.
struct WithLearned<'a, D: Domain> {
    base: &'a dyn Heuristic<D::State>,
    values: &'a LearnedValues<D::Key>,
}

impl<D: Domain> Eval<D> for WithLearned<'_, D> {
    #[inline]
    fn eval(&self, s: &D::State, k: &D::Key) -> f64 {
        self.values.value(k, self.base.estimate(s))
    }
}

impl<D: Domain> Learner<D> {
    /// A learner with nothing learned, searching with `engine` (its weight,
    /// depth limit and edge recording are the planner's choice).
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
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
    /// # }
    /// use planners::{AStar, Learner};
    /// let l: Learner<Line> = Learner::new(AStar::with_weight(0.0));
    /// assert_eq!((l.learned(), l.engine().weight()), (0, 0.0));
    /// ```
    pub fn new(engine: AStar<D>) -> Self {
        Learner {
            engine,
            values: LearnedValues::default(),
        }
    }

    /// The engine, holding the last search's nodes.
    ///
    /// # Example
    ///
    /// See [`Learner`].
    pub fn engine(&self) -> &AStar<D> {
        &self.engine
    }

    /// The engine, to configure it (depth limit, edge recording).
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
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
    /// # }
    /// use planners::{AStar, Learner};
    /// let mut l: Learner<Line> = Learner::new(AStar::new());
    /// l.engine_mut().set_record_edges(true);
    /// ```
    pub fn engine_mut(&mut self) -> &mut AStar<D> {
        &mut self.engine
    }

    /// The learned value of a state with key `key` whose base estimate is
    /// `base`.
    ///
    /// # Example
    ///
    /// See [`Learner`].
    #[inline]
    pub fn value(&self, key: &D::Key, base: f64) -> f64 {
        self.values.value(key, base)
    }

    /// Raises a learned value ([`LearnedValues::raise`]).
    ///
    /// # Example
    ///
    /// See [`Learner`].
    pub fn raise(&mut self, key: &D::Key, base: f64, new: f64, stats: &mut SearchStats) {
        self.values.raise(key, base, new, stats);
    }

    /// The learned values.
    ///
    /// # Example
    ///
    /// See [`Learner::new`].
    pub fn values(&self) -> &LearnedValues<D::Key> {
        &self.values
    }

    /// The engine (to read the last search) and the learned values (to
    /// raise them) at once, for rules that learn while walking the search
    /// space.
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
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
    /// # }
    /// use planners::{AStar, Learner, SearchStats, Unlimited};
    /// let h = |_: &i64| 0.0;
    /// let mut l = Learner::new(AStar::new());
    /// l.search(&Line, &0, &h, &mut Unlimited, 3);
    /// let (engine, values) = l.split_mut();
    /// let mut stats = SearchStats::default();
    /// for id in engine.closed() {
    ///     values.raise(&engine.node(id).state, 0.0, 1.0, &mut stats);
    /// }
    /// assert_eq!(stats.heuristic_updates, 3);
    /// ```
    pub fn split_mut(&mut self) -> (&AStar<D>, &mut LearnedValues<D::Key>) {
        (&self.engine, &mut self.values)
    }

    /// The number of states whose value was raised.
    ///
    /// # Example
    ///
    /// See [`Learner::new`].
    pub fn learned(&self) -> usize {
        self.values.len()
    }

    /// Forgets every learned value.
    ///
    /// # Example
    ///
    /// See [`Learner`].
    pub fn forget(&mut self) {
        self.values.clear();
    }

    /// A* from `at`, every node evaluated with the learned values, until a
    /// goal or a node at the engine's depth limit is the best open node,
    /// the open list is empty, or `budget` or `lookahead` expansions are
    /// spent; the best frontier node.
    ///
    /// # Example
    ///
    /// See [`Frontier`].
    pub fn search(
        &mut self,
        d: &D,
        at: &D::State,
        h: &dyn Heuristic<D::State>,
        budget: &mut dyn Budget,
        lookahead: u64,
    ) -> Frontier {
        let eval = WithLearned {
            base: h,
            values: &self.values,
        };
        let engine = &mut self.engine;
        engine.init_eval(d, at.clone(), &eval);
        let mut both = Either(budget, Expansions(lookahead));
        let target = match engine.run_eval(d, &eval, &mut both, &SearchStats::default()) {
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

    /// The minimin lookahead of LRTA* and RTA* (Korf 1990): the smallest
    /// `g + h` over the frontier of the states within `depth` actions of
    /// `root` (nodes at depth `depth`, and goals), with `g` the cheapest cost
    /// inside that space and `h` the learned values.
    ///
    /// On an engine of weight 1 (best-first, `f = g + h` order, what LRTA*
    /// and RTA* use) it stops at the first frontier node popped: every open
    /// node has `f` at least its value, and with a consistent heuristic (or
    /// pathmax) so has every frontier node below them, so that value is the
    /// minimin value, and only states with a smaller `f` are expanded (the
    /// best case of Korf's alpha pruning). On an engine of weight 0
    /// (uniform-cost order) it stops as soon as the cheapest open `g`
    /// reaches the best frontier value (nothing cheaper can follow, since
    /// `h >= 0`). Either way only states at depth below `depth` are
    /// expanded, the states within `depth - 1` actions, and best-first fewer
    /// the better the heuristic; each once in uniform-cost order, while
    /// best-first reopens a state when it finds a cheaper path to it
    /// (learned values can make the heuristic inconsistent). The budget sees
    /// `prior` plus this call's statistics; if it stops the search first,
    /// the value is the smallest `g + h` over all open nodes, still a lower
    /// bound.
    ///
    /// # Example
    ///
    /// See [`Minimin`].
    pub fn minimin(
        &mut self,
        d: &D,
        root: &D::State,
        h: &dyn Heuristic<D::State>,
        depth: u32,
        budget: &mut dyn Budget,
        prior: &SearchStats,
    ) -> Minimin {
        let eval = WithLearned {
            base: h,
            values: &self.values,
        };
        let engine = &mut self.engine;
        engine.init_eval(d, root.clone(), &eval);
        let mut best: Option<(NodeId, f64)> = None;
        let mut stopped = false;
        let best_first = engine.weight() == 1.0;
        while let Some(id) = engine.best_open() {
            let node = engine.node(id);
            let (g, value) = (node.g, node.g + node.h);
            if best.is_some_and(|(_, b)| best_first || g >= b) {
                break;
            }
            if node.goal || node.depth >= depth {
                if best.is_none_or(|(_, b)| value < b) {
                    best = Some((id, value));
                }
                engine.discard_best();
                continue;
            }
            let mut seen = *prior;
            seen.add(engine.stats());
            if budget.exhausted(&seen) {
                stopped = true;
                break;
            }
            engine.expand_best_eval(d, &eval);
        }
        if engine.stats().expanded == 0 {
            return if stopped {
                Minimin::NoExpansion
            } else {
                Minimin::Unreachable
            };
        }
        if stopped {
            // Out of budget: the best of the frontier and of every open node.
            for id in engine.open() {
                let n = engine.node(id);
                let v = n.g + n.h;
                if best.is_none_or(|(_, b)| v < b) {
                    best = Some((id, v));
                }
            }
        }
        match best {
            Some((node, value)) if value < f64::INFINITY => Minimin::Best { node, value },
            _ => Minimin::Unreachable,
        }
    }
}

/// Formats a lookahead for planner names (`u64::MAX` is `unbounded`).
pub(crate) fn show(lookahead: u64) -> String {
    if lookahead == u64::MAX {
        "unbounded".to_string()
    } else {
        lookahead.to_string()
    }
}
