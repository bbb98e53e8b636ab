//! A* as a stepping engine, plus one-call functions (A*, weighted A*).
//!
//! The tie-break and pathmax rules are documented on [`AStar`].

use std::cmp::Ordering;
use std::collections::hash_map::Entry as MapEntry;

use crate::hash::FastMap;
use crate::{Budget, Domain, Heuristic, Plan, SearchStats, Status, Successor};

/// The index of a node in an [`AStar`] engine (valid until the next `init`;
/// the root is node 0).
///
/// # Example
///
/// ```
/// use planners::{AStar, NodeId, Zero};
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// let mut e = AStar::new();
/// e.init(&Line, 9, &Zero);
/// let root: NodeId = 0;
/// assert_eq!(e.node(root).state, 9);
/// ```
pub type NodeId = usize;

/// One search node: a state with its best known cost from the root.
///
/// # Example
///
/// ```
/// use planners::{AStar, Domain, Successor, Zero};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         out.push(Successor { state: s + 1, action: 1, cost: 1.0 });
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// let mut engine = AStar::new();
/// engine.init(&Line, 0, &Zero);
/// let root = engine.node(0);
/// assert_eq!((root.state, root.g, root.depth, root.closed), (0, 0.0, 0, false));
/// ```
#[derive(Clone, Debug)]
pub struct Node<S, A> {
    /// The state.
    pub state: S,
    /// The best known cost from the root.
    pub g: f64,
    /// The heuristic estimate, evaluated once when the node was generated
    /// (raised by pathmax, see [`AStar`]).
    pub h: f64,
    /// The node this one was best reached from (`None` for the root).
    pub parent: Option<NodeId>,
    /// The action from the parent (`None` for the root).
    pub action: Option<A>,
    /// The number of actions from the root on the best known path.
    pub depth: u32,
    /// Whether the node is closed (expanded and not re-opened since).
    pub closed: bool,
    /// Whether the state is a goal.
    pub goal: bool,
    /// The successors recorded at the last expansion (a range of the
    /// engine's edge list; empty unless edges are recorded).
    edges: (u32, u32),
}

/// An open-list entry; stale entries (closed node, or `g` improved since)
/// are skipped when popped.
///
/// Ordered by hand with [`f64::total_cmp`] rather than with
/// `ordered_float::OrderedFloat` keys: `benches/grid_search.rs` measured
/// the `OrderedFloat` tuple `(Reverse(f), g, Reverse(id))` about 13 %
/// slower (A* against the `pathfinding` crate, interleaved: ratio 1.02-1.03
/// against 0.905-0.907 with this order), since its comparisons branch on
/// NaN.
#[derive(Clone, Copy, Debug)]
struct OpenEntry {
    f: f64,
    g: f64,
    id: NodeId,
}

impl PartialEq for OpenEntry {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for OpenEntry {}
impl PartialOrd for OpenEntry {
    #[inline]
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for OpenEntry {
    /// The greatest entry is popped first: smallest f, then largest g, then
    /// smallest id (the tie-break documented on [`AStar`]).
    #[inline]
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .f
            .total_cmp(&self.f)
            .then_with(|| self.g.total_cmp(&other.g))
            .then_with(|| other.id.cmp(&self.id))
    }
}

/// The open list: a binary heap of [`OpenEntry`] whose greatest entry
/// (by its `Ord`) is on top.
///
/// Written here rather than with `std::collections::BinaryHeap`, whose
/// `push` reads the entry back from memory it has just written (a
/// store-forwarding stall, a third of `expand`'s own time on fig8) and
/// compares through a call to `partial_cmp`. The order is total and no two
/// entries are equal (a node is pushed again only at a smaller `g`), so
/// every heap pops the same sequence: the engine's results do not depend
/// on the heap.
#[derive(Clone, Debug, Default)]
struct OpenList {
    v: Vec<OpenEntry>,
}

impl OpenList {
    /// Whether `a` pops before `b`.
    #[inline(always)]
    fn before(a: &OpenEntry, b: &OpenEntry) -> bool {
        a.cmp(b) == Ordering::Greater
    }

    #[inline]
    fn clear(&mut self) {
        self.v.clear();
    }

    #[inline]
    fn peek(&self) -> Option<&OpenEntry> {
        self.v.first()
    }

    #[inline]
    fn push(&mut self, e: OpenEntry) {
        let mut i = self.v.len();
        self.v.push(e);
        while i > 0 {
            let p = (i - 1) / 2;
            if !Self::before(&e, &self.v[p]) {
                break;
            }
            self.v[i] = self.v[p];
            i = p;
        }
        self.v[i] = e;
    }

    #[inline]
    fn pop(&mut self) -> Option<OpenEntry> {
        let last = self.v.pop()?;
        let Some(&top) = self.v.first() else {
            return Some(last);
        };
        let n = self.v.len();
        let mut i = 0;
        loop {
            let l = 2 * i + 1;
            if l >= n {
                break;
            }
            let c = if l + 1 < n && Self::before(&self.v[l + 1], &self.v[l]) {
                l + 1
            } else {
                l
            };
            if !Self::before(&self.v[c], &last) {
                break;
            }
            self.v[i] = self.v[c];
            i = c;
        }
        self.v[i] = last;
        Some(top)
    }
}

/// The open-list entry of node `id` with cost `g` and `f = g + w h`.
#[inline]
fn open_entry(f: f64, g: f64, id: NodeId) -> OpenEntry {
    OpenEntry { f, g, id }
}

/// What one [`AStar::step`] did.
///
/// # Example
///
/// ```
/// use planners::{AStar, Step, Zero};
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         out.push(Successor { state: s + 1, action: 1, cost: 1.0 });
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 1 }
/// # }
/// let mut engine = AStar::new();
/// engine.init(&Line, 0, &Zero);
/// assert_eq!(engine.step(&Line, &Zero), Step::Expanded(0));
/// assert_eq!(engine.step(&Line, &Zero), Step::Goal(1));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// The best open node was expanded.
    Expanded(NodeId),
    /// The best open node is a goal (it stays open; search is done).
    Goal(NodeId),
    /// The best open node is at the depth limit (it stays open).
    DepthLimit(NodeId),
    /// The open list holds no node with a finite estimate.
    Empty,
}

/// Why [`AStar::run`] stopped.
///
/// # Example
///
/// ```
/// use planners::{AStar, Expansions, Stop, Zero};
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         out.push(Successor { state: s + 1, action: 1, cost: 1.0 });
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 9 }
/// # }
/// let mut engine = AStar::new();
/// engine.init(&Line, 0, &Zero);
/// assert_eq!(engine.run(&Line, &Zero, &mut Expansions(3)), Stop::Budget);
/// assert_eq!(engine.run(&Line, &Zero, &mut Expansions(100)), Stop::Goal(9));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stop {
    /// A goal is the best open node.
    Goal(NodeId),
    /// A node at the depth limit is the best open node.
    DepthLimit(NodeId),
    /// The budget was exhausted before the next expansion.
    Budget,
    /// No goal is reachable.
    Empty,
}

/// How a node is evaluated when generated: the public API passes a
/// [`Heuristic`]; the real-time planners add their learned values, which
/// need the key as well.
pub(crate) trait Eval<D: Domain> {
    fn eval(&self, s: &D::State, k: &D::Key) -> f64;
}

/// A plain heuristic as an [`Eval`].
pub(crate) struct Plain<'a, H: ?Sized>(pub &'a H);

impl<D: Domain, H: Heuristic<D::State> + ?Sized> Eval<D> for Plain<'_, H> {
    #[inline]
    fn eval(&self, s: &D::State, _k: &D::Key) -> f64 {
        self.0.estimate(s)
    }
}

/// The A* engine. Reusable: `init` clears it but keeps its allocations.
///
/// The engine is the one A* of the crate: the real-time planners
/// ([`Lrta`](crate::Lrta), [`Rta`](crate::Rta), [`LssLrta`](crate::LssLrta),
/// [`Rtaa`](crate::Rtaa)) all drive it and only differ in where they stop,
/// what they learn and how far they move.
///
/// **Tie-break** (one, documented): the open list pops the smallest
/// `f = g + w * h` (compared with [`f64::total_cmp`]); among equal `f`, the
/// larger `g` first (the node closer to the goal by its estimate); among
/// equal `f` and `g`, the node generated first.
///
/// **Pathmax** (Mérő 1984): a successor's estimate is raised to at least
/// the parent's estimate minus the action cost, `h(s') >= h(s) - c(s, s')`.
/// This is admissible whenever `h` is, changes nothing for consistent
/// heuristics, and makes `f` non-decreasing along every search path, which
/// the real-time planners need for their learned (inconsistent) values:
/// LRTA* with lookahead relies on it to never learn less than
/// `c(s, s1) + h(s1)` for the state `s1` it moves to (the invariant of
/// Korf's completeness proof).
///
/// Nodes whose `g` improves are re-opened (also when closed), so the result
/// is optimal for admissible but inconsistent heuristics too, such as the
/// learned values of RTA*.
///
/// For domains whose states can be numbered densely (grids, lattices),
/// [`DenseAStar`](crate::DenseAStar) gives the same answers from array
/// tables, about twice as fast (`docs/performance.md`); this engine serves
/// every domain, continuous states included.
///
/// Drive it with [`init`](AStar::init) then [`step`](AStar::step) or
/// [`run`](AStar::run); read the lists with [`open`](AStar::open),
/// [`closed`](AStar::closed), [`best_open`](AStar::best_open) and
/// [`node`](AStar::node); extract a plan with [`path`](AStar::path).
///
/// # Example
///
/// ```
/// use planners::{AStar, Stop, Unlimited};
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
/// # }
/// let h = |s: &i64| (4 - s).abs() as f64;
/// let mut engine = AStar::new();
/// engine.init(&Line, 0, &h);
/// let Stop::Goal(goal) = engine.run(&Line, &h, &mut Unlimited) else { panic!() };
/// assert_eq!(engine.path(goal), vec![1, 1, 1, 1]);
/// assert_eq!(engine.stats().expanded, 4);
/// assert_eq!(engine.closed().count(), 4);
/// ```
pub struct AStar<D: Domain> {
    nodes: Vec<Node<D::State, D::Action>>,
    index: FastMap<D::Key, NodeId>,
    heap: OpenList,
    succ: Vec<Successor<D::State, D::Action>>,
    /// The successors' keys when the domain gives them
    /// ([`Domain::successors_keyed`]).
    succ_keys: Vec<D::Key>,
    edges: Vec<(NodeId, f64)>,
    weight: f64,
    depth_limit: u32,
    record_edges: bool,
    keep_first: bool,
    stats: SearchStats,
}

impl<D: Domain> Default for AStar<D> {
    fn default() -> Self {
        Self::new()
    }
}

impl<D: Domain> AStar<D> {
    /// An engine for plain A* (weight 1, no depth limit).
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{AStar, Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// let engine: AStar<Line> = AStar::new();
    /// assert_eq!(engine.weight(), 1.0);
    /// ```
    pub fn new() -> Self {
        AStar {
            nodes: Vec::new(),
            index: FastMap::default(),
            heap: OpenList::default(),
            succ: Vec::new(),
            succ_keys: Vec::new(),
            edges: Vec::new(),
            weight: 1.0,
            depth_limit: u32::MAX,
            record_edges: false,
            keep_first: false,
            stats: SearchStats::default(),
        }
    }

    /// An engine for weighted A*: `f = g + weight * h` (Pohl 1970). With an
    /// admissible `h` and `weight >= 1` the cost found is at most `weight`
    /// times the optimal cost.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{AStar, Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// let engine: AStar<Line> = AStar::with_weight(2.0);
    /// assert_eq!(engine.weight(), 2.0);
    /// ```
    pub fn with_weight(weight: f64) -> Self {
        AStar {
            weight,
            ..Self::new()
        }
    }

    /// The weight of the heuristic in `f`.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{AStar, Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// assert_eq!(AStar::<Line>::with_weight(1.5).weight(), 1.5);
    /// ```
    pub fn weight(&self) -> f64 {
        self.weight
    }

    /// Nodes at `depth >= limit` are never expanded: when such a node is the
    /// best open node the search stops with [`Stop::DepthLimit`]
    /// (`None`: no limit). This is how [`Lrta`](crate::Lrta) bounds its
    /// lookahead.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::{AStar, Stop, Unlimited, Zero};
    /// # use planners::{Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         out.push(Successor { state: s + 1, action: 1, cost: 1.0 });
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 9 }
    /// # }
    /// let mut engine = AStar::new();
    /// engine.set_depth_limit(Some(2));
    /// engine.init(&Line, 0, &Zero);
    /// assert_eq!(engine.run(&Line, &Zero, &mut Unlimited), Stop::DepthLimit(2));
    /// ```
    pub fn set_depth_limit(&mut self, limit: Option<u32>) {
        self.depth_limit = limit.unwrap_or(u32::MAX);
    }

    /// For domains whose keys merge distinct states (continuous states
    /// quantized into keys): with `on`, a node keeps the state, parent and
    /// action of the first path that reached its key, and a later, cheaper
    /// path to the same key is dropped. Every path the engine returns is
    /// then a valid action sequence from the start, at the price of
    /// optimality relative to the first-found states (default: off, nodes
    /// are re-parented and re-opened when their g improves).
    ///
    /// # Example
    ///
    /// ```
    /// use planners::{AStar, Zero, Unlimited, Status};
    /// # use planners::{Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         out.push(Successor { state: s + 1, action: 1, cost: 1.0 });
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
    /// # }
    /// let mut engine = AStar::new();
    /// engine.set_keep_first_path(true);
    /// let out = engine.solve(&Line, 0, &Zero, &mut Unlimited);
    /// assert_eq!((out.status, out.actions), (Status::Reached, vec![1, 1, 1]));
    /// ```
    pub fn set_keep_first_path(&mut self, on: bool) {
        self.keep_first = on;
    }

    /// Records the successors of every expansion ([`AStar::edges`]), so
    /// that learning can walk the local search space backwards (LSS-LRTA*
    /// does; default: off).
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
    /// use planners::{AStar, Zero};
    /// let mut e = AStar::new();
    /// e.set_record_edges(true);
    /// e.init(&Line, 0, &Zero);
    /// e.step(&Line, &Zero);
    /// assert_eq!(e.edges(0), &[(1, 1.0), (2, 1.0)]);
    /// ```
    pub fn set_record_edges(&mut self, on: bool) {
        self.record_edges = on;
    }

    /// Clears the engine and opens `start` as the root (node 0).
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{AStar, Domain, Successor, Zero};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// let mut engine = AStar::new();
    /// engine.init(&Line, 7, &Zero);
    /// assert_eq!(engine.len(), 1);
    /// assert_eq!(engine.best_open(), Some(0));
    /// ```
    pub fn init<H: Heuristic<D::State> + ?Sized>(&mut self, d: &D, start: D::State, h: &H) {
        self.init_eval(d, start, &Plain(h));
    }

    pub(crate) fn init_eval<E: Eval<D>>(&mut self, d: &D, start: D::State, eval: &E) {
        self.nodes.clear();
        self.index.clear();
        self.heap.clear();
        self.edges.clear();
        self.stats = SearchStats::default();
        let key = d.key(&start);
        let h = eval.eval(&start, &key);
        let goal = d.is_goal(&start);
        self.index.insert(key, 0);
        self.nodes.push(Node {
            state: start,
            g: 0.0,
            h,
            parent: None,
            action: None,
            depth: 0,
            closed: false,
            goal,
            edges: (0, 0),
        });
        if h < f64::INFINITY {
            self.heap.push(open_entry(self.weight * h, 0.0, 0));
        }
    }

    /// The best open node (by the documented tie-break), if any has a finite
    /// estimate. Stale heap entries are dropped on the way.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{AStar, Domain, Successor, Zero};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         out.push(Successor { state: s + 1, action: 1, cost: 1.0 });
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// let mut engine = AStar::new();
    /// engine.init(&Line, 0, &Zero);
    /// engine.step(&Line, &Zero);
    /// assert_eq!(engine.best_open(), Some(1));
    /// ```
    pub fn best_open(&mut self) -> Option<NodeId> {
        while let Some(&OpenEntry { g, id, .. }) = self.heap.peek() {
            let node = &self.nodes[id];
            if node.closed || node.g.to_bits() != g.to_bits() {
                self.heap.pop();
            } else {
                return Some(id);
            }
        }
        None
    }

    /// Expands the best open node, unless it is a goal or at the depth limit.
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
    /// use planners::{AStar, Step};
    /// let h = |s: &i64| (3 - s).abs() as f64;
    /// let mut e = AStar::new();
    /// e.init(&Line, 2, &h);
    /// assert_eq!(e.step(&Line, &h), Step::Expanded(0));
    /// assert!(matches!(e.step(&Line, &h), Step::Goal(_)));
    /// ```
    pub fn step<H: Heuristic<D::State> + ?Sized>(&mut self, d: &D, h: &H) -> Step {
        self.step_eval(d, &Plain(h))
    }

    pub(crate) fn step_eval<E: Eval<D>>(&mut self, d: &D, eval: &E) -> Step {
        let Some(id) = self.best_open() else {
            return Step::Empty;
        };
        let node = &self.nodes[id];
        if node.goal {
            return Step::Goal(id);
        }
        if node.depth >= self.depth_limit {
            return Step::DepthLimit(id);
        }
        self.heap.pop();
        self.expand(d, id, eval);
        Step::Expanded(id)
    }

    /// Steps until a goal or a depth-limited node is the best open node,
    /// the open list is empty, or `budget` is exhausted (checked before
    /// each expansion with the engine's statistics since `init`).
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
    /// use planners::{AStar, Stop, Unlimited};
    /// let h = |s: &i64| (3 - s).abs() as f64;
    /// let mut e = AStar::new();
    /// e.init(&Line, 0, &h);
    /// let Stop::Goal(id) = e.run(&Line, &h, &mut Unlimited) else { panic!() };
    /// assert_eq!(e.node(id).state, 3);
    /// ```
    pub fn run<H: Heuristic<D::State> + ?Sized>(
        &mut self,
        d: &D,
        h: &H,
        budget: &mut dyn Budget,
    ) -> Stop {
        self.run_eval(d, &Plain(h), budget, &SearchStats::default())
    }

    /// [`run`](AStar::run) where the budget sees `prior + stats()`, for
    /// planners that run several searches in one call.
    pub(crate) fn run_eval<E: Eval<D>>(
        &mut self,
        d: &D,
        eval: &E,
        budget: &mut dyn Budget,
        prior: &SearchStats,
    ) -> Stop {
        loop {
            let Some(id) = self.best_open() else {
                return Stop::Empty;
            };
            let node = &self.nodes[id];
            if node.goal {
                return Stop::Goal(id);
            }
            if node.depth >= self.depth_limit {
                return Stop::DepthLimit(id);
            }
            let mut seen = *prior;
            seen.add(&self.stats);
            if budget.exhausted(&seen) {
                return Stop::Budget;
            }
            self.heap.pop();
            self.expand(d, id, eval);
        }
    }

    /// Removes the best open node from the open list without expanding it
    /// (it stays marked open: a frontier node, as in Korf's minimin).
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
    /// use planners::{AStar, Zero};
    /// let mut e = AStar::new();
    /// e.init(&Line, 0, &Zero);
    /// e.discard_best();
    /// assert_eq!((e.best_open(), e.open().count()), (None, 1));
    /// ```
    pub fn discard_best(&mut self) {
        if self.best_open().is_some() {
            self.heap.pop();
        }
    }

    /// Expands the best open node regardless of goal or depth limit, with
    /// `h` for the new nodes.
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
    /// use planners::{AStar, Zero};
    /// let mut e = AStar::new();
    /// e.set_depth_limit(Some(0));
    /// e.init(&Line, 0, &Zero);
    /// e.expand_best(&Line, &Zero);
    /// assert_eq!(e.closed().count(), 1);
    /// ```
    pub fn expand_best<H: Heuristic<D::State> + ?Sized>(&mut self, d: &D, h: &H) {
        self.expand_best_eval(d, &Plain(h));
    }

    pub(crate) fn expand_best_eval<E: Eval<D>>(&mut self, d: &D, eval: &E) {
        if let Some(id) = self.best_open() {
            self.heap.pop();
            self.expand(d, id, eval);
        }
    }

    fn expand<E: Eval<D>>(&mut self, d: &D, id: NodeId, eval: &E) {
        self.stats.expanded += 1;
        let (g0, h0, depth) = {
            let node = &mut self.nodes[id];
            node.closed = true;
            (node.g, node.h, node.depth + 1)
        };
        self.succ.clear();
        self.succ_keys.clear();
        let keyed = d.successors_keyed(&self.nodes[id].state, &mut self.succ, &mut self.succ_keys);
        debug_assert!(
            !keyed || self.succ_keys.len() == self.succ.len(),
            "Domain::successors_keyed gave {} keys for {} successors",
            self.succ_keys.len(),
            self.succ.len()
        );
        let edges_start = self.edges.len() as u32;
        let mut keys = self.succ_keys.drain(..);
        for s in self.succ.drain(..) {
            self.stats.generated += 1;
            let g = g0 + s.cost;
            let key = match keys.next() {
                Some(k) if keyed => {
                    debug_assert!(
                        k == d.key(&s.state),
                        "Domain::successors_keyed gave a key other than Domain::key's"
                    );
                    k
                }
                _ => d.key(&s.state),
            };
            match self.index.entry(key) {
                MapEntry::Occupied(e) => {
                    let j = *e.get();
                    if self.record_edges {
                        self.edges.push((j, s.cost));
                    }
                    let n = &mut self.nodes[j];
                    if g < n.g && !self.keep_first {
                        n.g = g;
                        n.h = n.h.max(h0 - s.cost);
                        n.parent = Some(id);
                        n.action = Some(s.action);
                        n.depth = depth;
                        n.closed = false;
                        if n.h < f64::INFINITY {
                            self.heap.push(open_entry(g + self.weight * n.h, g, j));
                        }
                    }
                }
                MapEntry::Vacant(e) => {
                    let h = eval.eval(&s.state, e.key()).max(h0 - s.cost);
                    let j = self.nodes.len();
                    e.insert(j);
                    if self.record_edges {
                        self.edges.push((j, s.cost));
                    }
                    let goal = d.is_goal(&s.state);
                    self.nodes.push(Node {
                        state: s.state,
                        g,
                        h,
                        parent: Some(id),
                        action: Some(s.action),
                        depth,
                        closed: false,
                        goal,
                        edges: (0, 0),
                    });
                    if h < f64::INFINITY {
                        self.heap.push(open_entry(g + self.weight * h, g, j));
                    }
                }
            }
        }
        self.nodes[id].edges = (edges_start, self.edges.len() as u32);
    }

    /// The node `id`.
    ///
    /// # Panics
    ///
    /// If `id` is not a node of the current search.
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
    /// use planners::{AStar, Zero};
    /// let mut e = AStar::new();
    /// e.init(&Line, 5, &Zero);
    /// assert_eq!(e.node(0).state, 5);
    /// ```
    pub fn node(&self, id: NodeId) -> &Node<D::State, D::Action> {
        &self.nodes[id]
    }

    /// The node of a state with this key, if it was generated.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{AStar, Domain, Successor, Zero};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// let mut engine = AStar::new();
    /// engine.init(&Line, 7, &Zero);
    /// assert_eq!(engine.find(&7), Some(0));
    /// assert_eq!(engine.find(&8), None);
    /// ```
    pub fn find(&self, key: &D::Key) -> Option<NodeId> {
        self.index.get(key).copied()
    }

    /// The number of nodes generated (open and closed).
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
    /// use planners::{AStar, Zero};
    /// let mut e = AStar::new();
    /// e.init(&Line, 0, &Zero);
    /// e.step(&Line, &Zero);
    /// assert_eq!(e.len(), 3); // the root and its two successors
    /// ```
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether no node exists (before the first `init`).
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{AStar, Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// assert!(AStar::<Line>::new().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// The open nodes, in generation order (including nodes with an infinite
    /// estimate, which are never expanded).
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
    /// use planners::{AStar, Zero};
    /// let mut e = AStar::new();
    /// e.init(&Line, 0, &Zero);
    /// e.step(&Line, &Zero);
    /// let open: Vec<i64> = e.open().map(|id| e.node(id).state).collect();
    /// assert_eq!(open, vec![-1, 1]);
    /// ```
    pub fn open(&self) -> impl Iterator<Item = NodeId> + '_ {
        (0..self.nodes.len()).filter(|&i| !self.nodes[i].closed)
    }

    /// The closed nodes, in generation order.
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
    /// use planners::{AStar, Zero};
    /// let mut e = AStar::new();
    /// e.init(&Line, 0, &Zero);
    /// e.step(&Line, &Zero);
    /// assert_eq!(e.closed().collect::<Vec<_>>(), vec![0]);
    /// ```
    pub fn closed(&self) -> impl Iterator<Item = NodeId> + '_ {
        (0..self.nodes.len()).filter(|&i| self.nodes[i].closed)
    }

    /// The successors recorded at the last expansion of `id` (node, cost);
    /// empty unless [`AStar::set_record_edges`] is on.
    ///
    /// # Example
    ///
    /// See [`AStar::set_record_edges`].
    pub fn edges(&self, id: NodeId) -> &[(NodeId, f64)] {
        let (a, b) = self.nodes[id].edges;
        &self.edges[a as usize..b as usize]
    }

    /// `g + weight * h` of node `id`.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{AStar, Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// let mut engine = AStar::new();
    /// engine.init(&Line, 1, &|s: &i64| (4 - s) as f64);
    /// assert_eq!(engine.f(0), 3.0);
    /// ```
    pub fn f(&self, id: NodeId) -> f64 {
        let n = &self.nodes[id];
        n.g + self.weight * n.h
    }

    /// What the search did since `init`.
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
    /// use planners::{AStar, Zero};
    /// let mut e = AStar::new();
    /// e.init(&Line, 0, &Zero);
    /// e.step(&Line, &Zero);
    /// assert_eq!((e.stats().expanded, e.stats().generated), (1, 2));
    /// ```
    pub fn stats(&self) -> &SearchStats {
        &self.stats
    }

    /// The actions from the root to node `id` on its best known path.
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
    /// use planners::{AStar, Stop, Unlimited};
    /// let h = |s: &i64| (3 - s).abs() as f64;
    /// let mut e = AStar::new();
    /// e.init(&Line, 1, &h);
    /// let Stop::Goal(id) = e.run(&Line, &h, &mut Unlimited) else { panic!() };
    /// assert_eq!(e.path(id), vec![1, 1]);
    /// ```
    pub fn path(&self, id: NodeId) -> Vec<D::Action> {
        let mut actions = Vec::with_capacity(self.nodes[id].depth as usize);
        let mut at = id;
        while let (Some(parent), Some(action)) = (self.nodes[at].parent, &self.nodes[at].action) {
            actions.push(action.clone());
            at = parent;
        }
        actions.reverse();
        actions
    }

    /// The node on the best known path to `id` that is `depth` actions
    /// from the root (`id` itself if it is not deeper).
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
    /// use planners::{AStar, Stop, Unlimited};
    /// let h = |s: &i64| (3 - s).abs() as f64;
    /// let mut e = AStar::new();
    /// e.init(&Line, 0, &h);
    /// let Stop::Goal(id) = e.run(&Line, &h, &mut Unlimited) else { panic!() };
    /// assert_eq!(e.node(e.ancestor(id, 1)).state, 1);
    /// ```
    pub fn ancestor(&self, id: NodeId, depth: u32) -> NodeId {
        let mut at = id;
        while self.nodes[at].depth > depth {
            at = self.nodes[at].parent.unwrap_or(0);
        }
        at
    }

    /// Runs the search from `start` to a goal within `budget`.
    ///
    /// # Example
    ///
    /// ```
    /// use planners::{AStar, Status, Unlimited};
    /// # use planners::{Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == -2 }
    /// # }
    /// let h = |s: &i64| (s + 2).abs() as f64;
    /// let out = AStar::new().solve(&Line, 0, &h, &mut Unlimited);
    /// assert_eq!((out.status, out.cost), (Status::Reached, 2.0));
    /// ```
    pub fn solve<H: Heuristic<D::State> + ?Sized>(
        &mut self,
        d: &D,
        start: D::State,
        h: &H,
        budget: &mut dyn Budget,
    ) -> Plan<D::Action> {
        self.init(d, start, h);
        match self.run(d, h, budget) {
            Stop::Goal(id) => Plan {
                status: Status::Reached,
                actions: self.path(id),
                cost: self.nodes[id].g,
                stats: self.stats,
            },
            Stop::Budget | Stop::DepthLimit(_) => Plan::empty(Status::BudgetExhausted, self.stats),
            Stop::Empty => Plan::empty(Status::Unreachable, self.stats),
        }
    }
}

/// A* from `start` to the nearest goal (Hart, Nilsson & Raphael 1968): an
/// optimal plan if `h` is admissible.
///
/// # Example
///
/// ```
/// use planners::{astar, Domain, Status, Successor};
///
/// struct Line;
/// impl Domain for Line {
///     type State = i64;
///     type Key = i64;
///     type Action = i64;
///     fn key(&self, s: &i64) -> i64 { *s }
///     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
///         out.push(Successor { state: s + 1, action: 1, cost: 1.0 });
///         out.push(Successor { state: s + 3, action: 3, cost: 2.5 });
///     }
///     fn is_goal(&self, s: &i64) -> bool { *s == 6 }
/// }
///
/// let out = astar(&Line, 0, &|s: &i64| (6 - s).max(0) as f64 * 2.5 / 3.0);
/// assert_eq!(out.status, Status::Reached);
/// assert_eq!(out.actions, vec![3, 3]);
/// assert_eq!(out.cost, 5.0);
/// ```
pub fn astar<D: Domain, H: Heuristic<D::State> + ?Sized>(
    d: &D,
    start: D::State,
    h: &H,
) -> Plan<D::Action> {
    AStar::new().solve(d, start, h, &mut crate::Unlimited)
}

/// Weighted A* (Pohl 1970): `f = g + weight * h`; with an admissible `h`
/// the cost is at most `weight` times the optimum.
///
/// # Example
///
/// ```
/// use planners::{weighted_astar, Domain, Status, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 5 }
/// # }
/// let out = weighted_astar(&Line, 0, &|s: &i64| (5 - s).abs() as f64, 2.0);
/// assert_eq!((out.status, out.cost), (Status::Reached, 5.0));
/// ```
pub fn weighted_astar<D: Domain, H: Heuristic<D::State> + ?Sized>(
    d: &D,
    start: D::State,
    h: &H,
    weight: f64,
) -> Plan<D::Action> {
    AStar::with_weight(weight).solve(d, start, h, &mut crate::Unlimited)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;
    use std::collections::BinaryHeap;

    #[test]
    fn open_list_pops_as_the_standard_heap() {
        let mut rng = ChaCha8Rng::seed_from_u64(17);
        let mut ours = OpenList::default();
        let mut std_heap: BinaryHeap<OpenEntry> = BinaryHeap::new();
        let mut id = 0;
        for _ in 0..200_000 {
            if rng.random_range(0..3) == 0 {
                assert_eq!(ours.pop().map(|e| e.id), std_heap.pop().map(|e| e.id));
            } else {
                // Few distinct f and g: ties on f, on f and g, and equal
                // f of different signs of zero.
                let f = f64::from(rng.random_range(-2..12_i32)) * 0.5;
                let f = if f == 0.0 && rng.random_range(0..2) == 0 {
                    -0.0
                } else {
                    f
                };
                let g = f64::from(rng.random_range(0..4_i32));
                id += 1;
                ours.push(open_entry(f, g, id));
                std_heap.push(open_entry(f, g, id));
            }
            assert_eq!(ours.peek().map(|e| e.id), std_heap.peek().map(|e| e.id));
        }
        while let Some(e) = std_heap.pop() {
            assert_eq!(ours.pop().map(|e| e.id), Some(e.id));
        }
        assert!(ours.pop().is_none());
    }
}
