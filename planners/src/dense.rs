//! A* for domains whose states can be numbered densely ([`DenseDomain`]):
//! the fast path of the engine, with arrays instead of hash maps.
//!
//! [`DenseAStar`] answers exactly what [`AStar`](crate::AStar) answers on
//! the same domain (the same tie-break, the same pathmax, the same
//! re-opening, hence the same expansions, the same path and the same cost)
//! but keeps its tables in arrays indexed by [`DenseDomain::index`]:
//!
//! - one slot per index (`g`, `h`, parent, generation order, open/closed
//!   mark, place in the open list; 32 bytes), allocated once and reused by
//!   every later search: a generation counter tells this search's slots
//!   from stale ones, so a search never clears the arrays (they are wiped
//!   once every 2^31 searches, when the counter wraps);
//! - the open list is a 4-ary heap of 24-byte entries (`f` and `g` as
//!   integers in [`f64::total_cmp`]'s order, generation order, index) that
//!   knows each state's place in it, so an improved `g` moves the state's
//!   entry (decrease-key) instead of adding a stale one; it is kept and
//!   reused across searches (see [`DenseAStar`] for why this queue);
//! - successors go into one buffer owned by the engine
//!   ([`Domain::successors`] appends to it), so an expansion allocates
//!   nothing once the buffers have grown;
//! - no node list: the state of a slot is [`DenseDomain::state`] of its
//!   index, and the actions of the plan are recovered at the end by
//!   generating the successors of the states on the path once more.

use crate::{Budget, Domain, Heuristic, Plan, SearchStats, Status, Successor};

/// A [`Domain`] whose states can be numbered densely: every state has an
/// index below [`index_bound`](DenseDomain::index_bound), and the index
/// determines the state. [`DenseAStar`] keeps its tables in arrays of that
/// length.
///
/// The contract: `index(s) < index_bound()` for every state `s` the
/// search can reach; `index(a) == index(b)` exactly when
/// `key(a) == key(b)`; `state(index(s))` is a state with the key of `s`.
///
/// A second trait rather than an optional method of [`Domain`]: the
/// generic engine and the planners keep their signatures, a domain opts in
/// by implementing these three methods, and [`DenseAStar`] demands them at
/// compile time, so no domain reaches the dense path without a numbering
/// (continuous states, such as the ladder pair's, stay on
/// [`AStar`](crate::AStar)).
///
/// # Example
///
/// The integers `0..10` on a line, numbered by themselves:
///
/// ```
/// use planners::{DenseDomain, Domain, Successor};
///
/// struct Line;
/// impl Domain for Line {
///     type State = i64;
///     type Key = i64;
///     type Action = i64;
///     fn key(&self, s: &i64) -> i64 { *s }
///     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
///         for step in [-1, 1] {
///             if (0..10).contains(&(s + step)) {
///                 out.push(Successor { state: s + step, action: step, cost: 1.0 });
///             }
///         }
///     }
///     fn is_goal(&self, s: &i64) -> bool { *s == 7 }
/// }
/// impl DenseDomain for Line {
///     fn index_bound(&self) -> usize { 10 }
///     fn index(&self, s: &i64) -> usize { *s as usize }
///     fn state(&self, index: usize) -> i64 { index as i64 }
/// }
///
/// assert_eq!(Line.state(Line.index(&4)), 4);
/// ```
pub trait DenseDomain: Domain {
    /// An exclusive upper bound of the indices (the length of the engine's
    /// arrays; at most `u32::MAX`).
    fn index_bound(&self) -> usize;

    /// The index of `s`, below [`index_bound`](DenseDomain::index_bound).
    fn index(&self, s: &Self::State) -> usize;

    /// The state of index `index` (the inverse of
    /// [`index`](DenseDomain::index)).
    fn state(&self, index: usize) -> Self::State;
}

/// The table entry of one index: valid in the current search only if its
/// mark is the search's (open) or the search's plus one (closed).
#[derive(Clone, Copy, Debug, Default)]
struct Slot {
    /// The best known cost from the root.
    g: f64,
    /// The estimate, evaluated once when first generated (raised by
    /// pathmax).
    h: f64,
    /// `generation`: open; `generation + 1`: closed; anything else: not
    /// generated in this search.
    mark: u32,
    /// The rank of its first generation in this search (the root is 0):
    /// the last tie-break, as the node id of [`AStar`](crate::AStar).
    order: u32,
    /// The index it was best reached from (itself for the root).
    parent: u32,
    /// Where its entry is in the open list ([`NOWHERE`] if it has none).
    pos: u32,
}

/// An open-list entry; stale entries (closed, or `g` improved since) are
/// skipped when popped. The smallest entry is the best: smallest `f`, then
/// largest `g`, then smallest generation order (the tie-break of
/// [`AStar`](crate::AStar)).
///
/// `f` and `g` are stored as unsigned keys in the order of
/// [`f64::total_cmp`] (see [`key`]), `g` complemented, and the generation
/// order shares a word with the index, so that the order of entries is the
/// lexicographic order of three `u64`s.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Entry {
    f: u64,
    g: u64,
    order_index: u64,
}

/// The unsigned integer whose order is [`f64::total_cmp`]'s order of `x`.
#[inline]
fn key(x: f64) -> u64 {
    let bits = x.to_bits();
    // Negative values (sign bit set): all bits flipped; others: the sign
    // bit set. The same map total_cmp applies, shifted to unsigned.
    bits ^ ((((bits as i64) >> 63) as u64) | (1 << 63))
}

impl Entry {
    #[inline]
    fn new(f: f64, g: f64, order: u32, index: usize) -> Self {
        Entry {
            f: key(f),
            g: !key(g),
            order_index: (u64::from(order) << 32) | index as u64,
        }
    }

    #[inline]
    fn index(&self) -> usize {
        (self.order_index & 0xffff_ffff) as usize
    }

    /// Whether `self` pops before `other`.
    #[inline]
    fn before(&self, other: &Entry) -> bool {
        let a = (u128::from(self.f) << 64) | u128::from(self.g);
        let b = (u128::from(other.f) << 64) | u128::from(other.g);
        a < b || (a == b && self.order_index < other.order_index)
    }
}

/// The open list: a 4-ary min-heap of [`Entry`] (the best at the root)
/// that knows where each state's entry is ([`Slot::pos`]), so that an
/// improved `g` moves the state's entry instead of adding another; kept
/// across searches.
#[derive(Clone, Debug, Default)]
struct OpenList {
    heap: Vec<Entry>,
}

/// The arity of the heap.
const ARITY: usize = 4;

/// [`Slot::pos`] of a state without an entry.
const NOWHERE: u32 = u32::MAX;

impl OpenList {
    #[inline]
    fn clear(&mut self) {
        self.heap.clear();
    }

    #[inline]
    fn peek(&self) -> Option<&Entry> {
        self.heap.first()
    }

    /// Puts `e` at `at` or above, moving worse parents down.
    #[inline]
    fn sift_up(&mut self, slots: &mut [Slot], mut at: usize, e: Entry) {
        while at > 0 {
            let parent = (at - 1) / ARITY;
            let p = self.heap[parent];
            if !e.before(&p) {
                break;
            }
            self.heap[at] = p;
            slots[p.index()].pos = at as u32;
            at = parent;
        }
        self.heap[at] = e;
        slots[e.index()].pos = at as u32;
    }

    /// Puts `e` at `at` or below, moving better children up.
    #[inline]
    fn sift_down(&mut self, slots: &mut [Slot], mut at: usize, e: Entry) {
        let n = self.heap.len();
        loop {
            let first = at * ARITY + 1;
            if first >= n {
                break;
            }
            let end = (first + ARITY).min(n);
            let mut best = first;
            for c in first + 1..end {
                if self.heap[c].before(&self.heap[best]) {
                    best = c;
                }
            }
            let b = self.heap[best];
            if !b.before(&e) {
                break;
            }
            self.heap[at] = b;
            slots[b.index()].pos = at as u32;
            at = best;
        }
        self.heap[at] = e;
        slots[e.index()].pos = at as u32;
    }

    #[inline]
    fn push(&mut self, slots: &mut [Slot], e: Entry) {
        let at = self.heap.len();
        self.heap.push(e);
        self.sift_up(slots, at, e);
    }

    /// Replaces the entry at `at` (its state's) with `e`.
    #[inline]
    fn update(&mut self, slots: &mut [Slot], at: usize, e: Entry) {
        if at > 0 && e.before(&self.heap[(at - 1) / ARITY]) {
            self.sift_up(slots, at, e);
        } else {
            self.sift_down(slots, at, e);
        }
    }

    /// Removes the best entry.
    #[inline]
    fn pop(&mut self, slots: &mut [Slot]) {
        let Some(last) = self.heap.pop() else {
            return;
        };
        if let Some(&top) = self.heap.first() {
            slots[top.index()].pos = NOWHERE;
            self.sift_down(slots, 0, last);
        } else {
            slots[last.index()].pos = NOWHERE;
        }
    }
}

/// A* and weighted A* over a [`DenseDomain`], with array tables reused
/// across searches. Build one engine and call [`solve`](DenseAStar::solve)
/// for every problem: the arrays and buffers grow to the largest domain
/// and are never cleared.
///
/// **Same answers as [`AStar`](crate::AStar).** The open list pops the
/// smallest `f = g + w * h` ([`f64::total_cmp`]), then the larger `g`, then
/// the state generated first; a successor's estimate is raised by pathmax
/// to at least the parent's minus the action cost; a state whose `g`
/// improves is re-opened, closed or not. So on any domain both engines
/// expand the same states in the same order and return the same plan
/// (`tests/dense.rs` checks it, and `ladder`'s grid tests on every Moving
/// AI row).
///
/// **The open list** is a 4-ary heap with decrease-key. On the Moving AI
/// grids about 40 % of the pushes of a heap with lazy deletion are states
/// whose `g` improved (the octile heuristic reaches many cells first by a
/// detour), and each leaves a stale entry to pop later; moving the entry
/// instead took den312d from about 6.3 to 8.6 million expansions per
/// second, while the arity (2, 4 or 8) changed less than 2 %
/// (`docs/performance.md`). A bucketed (Dial) or radix queue needs integer
/// keys or a bucket width: with the real-valued costs of 8-connected grids
/// (`1` and `sqrt(2)`) it cannot keep the exact `f` order and the
/// tie-break above (which make the answers those of
/// [`AStar`](crate::AStar)) without ordering the entries inside each
/// bucket, so it was not tried.
///
/// **Plans.** The actions are recovered when the goal is found: for each
/// state on the path (the parents from the goal back to the start), its
/// successors are generated once more and the first of least cost that
/// leads to the next state's index is taken (the one that set its `g`).
/// The plan's cost is the goal's `g`, as [`AStar`](crate::AStar) reports
/// it: the cost of the actions whenever the heuristic is consistent. (With
/// an inconsistent heuristic, a state on the path may have been re-opened
/// with a lower `g` and not yet re-expanded when the goal is found; the
/// actions then cost less than the `g` reported, in both engines.)
///
/// # Panics
///
/// If the domain breaks the [`DenseDomain`] contract (an index at or
/// above the bound, or a bound above `u32::MAX`), or generates different
/// successors for the same state from one call to the next.
///
/// # Example
///
/// ```
/// use planners::{DenseAStar, DenseDomain, Domain, Status, Successor, Unlimited};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
/// #         for a in [-1, 1] {
/// #             if (0..10).contains(&(s + a)) { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
/// #         }
/// #     }
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 7 }
/// # }
/// # impl DenseDomain for Line {
/// #     fn index_bound(&self) -> usize { 10 }
/// #     fn index(&self, s: &i64) -> usize { *s as usize }
/// #     fn state(&self, i: usize) -> i64 { i as i64 }
/// # }
/// let h = |s: &i64| (7 - s).abs() as f64;
/// let mut engine = DenseAStar::new();
/// let plan = engine.solve(&Line, 4, &h, &mut Unlimited);
/// assert_eq!((plan.status, plan.actions, plan.cost), (Status::Reached, vec![1, 1, 1], 3.0));
/// assert_eq!(engine.stats().expanded, 3);
/// // The same engine, the next problem: nothing to clear.
/// let plan = engine.solve(&Line, 9, &h, &mut Unlimited);
/// assert_eq!(plan.actions, vec![-1, -1]);
/// ```
pub struct DenseAStar<D: Domain> {
    slots: Vec<Slot>,
    heap: OpenList,
    succ: Vec<Successor<D::State, D::Action>>,
    generation: u32,
    weight: f64,
    stats: SearchStats,
}

impl<D: DenseDomain> Default for DenseAStar<D> {
    fn default() -> Self {
        Self::new()
    }
}

impl<D: DenseDomain> DenseAStar<D> {
    /// An engine for plain A* (weight 1).
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{DenseAStar, DenseDomain, Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 7 }
    /// # }
    /// # impl DenseDomain for Line {
    /// #     fn index_bound(&self) -> usize { 10 }
    /// #     fn index(&self, s: &i64) -> usize { *s as usize }
    /// #     fn state(&self, i: usize) -> i64 { i as i64 }
    /// # }
    /// let engine: DenseAStar<Line> = DenseAStar::new();
    /// assert_eq!(engine.weight(), 1.0);
    /// ```
    pub fn new() -> Self {
        DenseAStar {
            slots: Vec::new(),
            heap: OpenList::default(),
            succ: Vec::new(),
            generation: 0,
            weight: 1.0,
            stats: SearchStats::default(),
        }
    }

    /// An engine for weighted A*, `f = g + weight * h` (Pohl 1970), as
    /// [`AStar::with_weight`](crate::AStar::with_weight).
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{DenseAStar, DenseDomain, Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 7 }
    /// # }
    /// # impl DenseDomain for Line {
    /// #     fn index_bound(&self) -> usize { 10 }
    /// #     fn index(&self, s: &i64) -> usize { *s as usize }
    /// #     fn state(&self, i: usize) -> i64 { i as i64 }
    /// # }
    /// let engine: DenseAStar<Line> = DenseAStar::with_weight(2.0);
    /// assert_eq!(engine.weight(), 2.0);
    /// ```
    pub fn with_weight(weight: f64) -> Self {
        DenseAStar {
            weight,
            ..Self::new()
        }
    }

    /// The weight of the heuristic in `f`.
    ///
    /// # Example
    ///
    /// See [`DenseAStar::with_weight`].
    pub fn weight(&self) -> f64 {
        self.weight
    }

    /// What the last search did.
    ///
    /// # Example
    ///
    /// See [`DenseAStar`].
    pub fn stats(&self) -> &SearchStats {
        &self.stats
    }

    /// The best known cost from the start of the last search to `s`, if
    /// that search generated it.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{DenseAStar, DenseDomain, Domain, Successor, Unlimited, Zero};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         for a in [-1, 1] {
    /// #             if (0..10).contains(&(s + a)) { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
    /// #         }
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 7 }
    /// # }
    /// # impl DenseDomain for Line {
    /// #     fn index_bound(&self) -> usize { 10 }
    /// #     fn index(&self, s: &i64) -> usize { *s as usize }
    /// #     fn state(&self, i: usize) -> i64 { i as i64 }
    /// # }
    /// let mut engine = DenseAStar::new();
    /// engine.solve(&Line, 5, &Zero, &mut Unlimited);
    /// assert_eq!(engine.g(&Line, &6), Some(1.0));
    /// assert_eq!(engine.g(&Line, &0), None); // never reached: 7 was found first
    /// ```
    pub fn g(&self, d: &D, s: &D::State) -> Option<f64> {
        let slot = self.slots.get(d.index(s))?;
        self.live(slot).then_some(slot.g)
    }

    /// Whether the last search expanded `s` (and did not re-open it since).
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{DenseAStar, DenseDomain, Domain, Successor, Unlimited};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         for a in [-1, 1] {
    /// #             if (0..10).contains(&(s + a)) { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
    /// #         }
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 7 }
    /// # }
    /// # impl DenseDomain for Line {
    /// #     fn index_bound(&self) -> usize { 10 }
    /// #     fn index(&self, s: &i64) -> usize { *s as usize }
    /// #     fn state(&self, i: usize) -> i64 { i as i64 }
    /// # }
    /// let mut engine = DenseAStar::new();
    /// engine.solve(&Line, 5, &|s: &i64| (7 - s).abs() as f64, &mut Unlimited);
    /// assert!(engine.is_closed(&Line, &5) && engine.is_closed(&Line, &6));
    /// assert!(!engine.is_closed(&Line, &7) && !engine.is_closed(&Line, &4));
    /// ```
    pub fn is_closed(&self, d: &D, s: &D::State) -> bool {
        self.slots
            .get(d.index(s))
            .is_some_and(|slot| slot.mark == self.generation.wrapping_add(1))
    }

    /// Whether `slot` belongs to the current search.
    #[inline]
    fn live(&self, slot: &Slot) -> bool {
        slot.mark == self.generation || slot.mark == self.generation.wrapping_add(1)
    }

    /// Starts a new search on `d`: a fresh generation, arrays long enough.
    fn begin(&mut self, d: &D) {
        let bound = d.index_bound();
        assert!(
            u32::try_from(bound).is_ok(),
            "DenseDomain::index_bound {bound} is above u32::MAX"
        );
        if self.slots.len() < bound {
            self.slots.resize(bound, Slot::default());
        }
        // Marks 0 and 1 are never live (generations start at 2), so slots
        // fresh from `resize` and slots of older searches are both stale.
        if self.generation >= u32::MAX - 2 {
            self.slots.iter_mut().for_each(|s| s.mark = 0);
            self.generation = 0;
        }
        self.generation += 2;
        self.heap.clear();
        self.stats = SearchStats::default();
    }

    /// Runs A* from `start` to a goal within `budget` (checked before each
    /// expansion, after the goal test, as [`AStar::run`](crate::AStar::run)
    /// does).
    ///
    /// [`Status::Reached`] with the actions and their cost;
    /// [`Status::BudgetExhausted`] or [`Status::Unreachable`] with no
    /// action otherwise.
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{DenseAStar, DenseDomain, Domain, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, s: &i64, out: &mut Vec<Successor<i64, i64>>) {
    /// #         for a in [-1, 1] {
    /// #             if (0..10).contains(&(s + a)) { out.push(Successor { state: s + a, action: a, cost: 1.0 }); }
    /// #         }
    /// #     }
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 7 }
    /// # }
    /// # impl DenseDomain for Line {
    /// #     fn index_bound(&self) -> usize { 10 }
    /// #     fn index(&self, s: &i64) -> usize { *s as usize }
    /// #     fn state(&self, i: usize) -> i64 { i as i64 }
    /// # }
    /// use planners::{Expansions, Status, Zero};
    /// let mut engine = DenseAStar::new();
    /// let plan = engine.solve(&Line, 0, &Zero, &mut Expansions(3));
    /// assert_eq!(plan.status, Status::BudgetExhausted);
    /// let plan = engine.solve(&Line, 0, &Zero, &mut Expansions(100));
    /// assert_eq!((plan.status, plan.cost), (Status::Reached, 7.0));
    /// ```
    pub fn solve<H, B>(&mut self, d: &D, start: D::State, h: &H, budget: &mut B) -> Plan<D::Action>
    where
        H: Heuristic<D::State> + ?Sized,
        B: Budget + ?Sized,
    {
        self.begin(d);
        let open = self.generation;
        let closed = open + 1;
        let w = self.weight;
        let root = d.index(&start);
        let h0 = h.estimate(&start);
        self.slots[root] = Slot {
            g: 0.0,
            h: h0,
            mark: open,
            order: 0,
            parent: root as u32,
            pos: NOWHERE,
        };
        let mut next_order: u32 = 1;
        if h0 < f64::INFINITY {
            self.heap
                .push(&mut self.slots, Entry::new(w * h0, 0.0, 0, root));
        }
        // Reuse the buffer without borrowing `self` in the loop.
        let mut succ = std::mem::take(&mut self.succ);
        let status = loop {
            let Some(&top) = self.heap.peek() else {
                break Status::Unreachable;
            };
            let i = top.index();
            let slot = self.slots[i];
            let state = d.state(i);
            if d.is_goal(&state) {
                break Status::Reached;
            }
            if budget.exhausted(&self.stats) {
                break Status::BudgetExhausted;
            }
            self.heap.pop(&mut self.slots);
            self.stats.expanded += 1;
            self.slots[i].mark = closed;
            let (g0, hp) = (slot.g, slot.h);
            succ.clear();
            d.successors(&state, &mut succ);
            self.stats.generated += succ.len() as u64;
            for s in &succ {
                let j = d.index(&s.state);
                let g = g0 + s.cost;
                let n = &mut self.slots[j];
                if n.mark == open || n.mark == closed {
                    if g < n.g {
                        n.g = g;
                        n.h = n.h.max(hp - s.cost);
                        n.parent = i as u32;
                        n.mark = open;
                        if n.h < f64::INFINITY {
                            let e = Entry::new(g + w * n.h, g, n.order, j);
                            match n.pos {
                                NOWHERE => self.heap.push(&mut self.slots, e),
                                at => self.heap.update(&mut self.slots, at as usize, e),
                            }
                        }
                    }
                } else {
                    let hv = h.estimate(&s.state).max(hp - s.cost);
                    *n = Slot {
                        g,
                        h: hv,
                        mark: open,
                        order: next_order,
                        parent: i as u32,
                        pos: NOWHERE,
                    };
                    if hv < f64::INFINITY {
                        let e = Entry::new(g + w * hv, g, next_order, j);
                        self.heap.push(&mut self.slots, e);
                    }
                    next_order += 1;
                }
            }
        };
        let plan = match status {
            Status::Reached => {
                let goal = self.heap.peek().map_or(root, Entry::index);
                self.plan_to(d, goal, &mut succ)
            }
            other => Plan::empty(other, self.stats),
        };
        self.succ = succ;
        plan
    }

    /// The plan from the root to `goal` along the parents.
    fn plan_to(
        &self,
        d: &D,
        goal: usize,
        succ: &mut Vec<Successor<D::State, D::Action>>,
    ) -> Plan<D::Action> {
        let mut chain = vec![goal];
        let mut at = goal;
        loop {
            let parent = self.slots[at].parent as usize;
            if parent == at {
                break;
            }
            chain.push(parent);
            at = parent;
        }
        chain.reverse();
        let mut actions = Vec::with_capacity(chain.len() - 1);
        for pair in chain.windows(2) {
            let (p, c) = (pair[0], pair[1]);
            succ.clear();
            d.successors(&d.state(p), succ);
            let best = succ
                .iter()
                .filter(|s| d.index(&s.state) == c)
                .min_by(|a, b| a.cost.total_cmp(&b.cost))
                .expect("a parent generates its child");
            actions.push(best.action.clone());
        }
        Plan {
            status: Status::Reached,
            actions,
            cost: self.slots[goal].g,
            stats: self.stats,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{AStar, Unlimited};

    /// An open `n x n` 8-connected grid whose goal is the far corner, with
    /// a wall in the middle column but for its last cell.
    struct Open(i64);

    impl Domain for Open {
        type State = (i64, i64);
        type Key = (i64, i64);
        type Action = (i64, i64);
        fn key(&self, s: &(i64, i64)) -> (i64, i64) {
            *s
        }
        fn successors(
            &self,
            &(x, y): &(i64, i64),
            out: &mut Vec<Successor<(i64, i64), (i64, i64)>>,
        ) {
            let n = self.0;
            let free = |x: i64, y: i64| {
                (0..n).contains(&x) && (0..n).contains(&y) && !(x == n / 2 && y < n - 1)
            };
            for dx in -1..=1 {
                for dy in -1..=1 {
                    let (nx, ny) = (x + dx, y + dy);
                    if (dx, dy) != (0, 0) && free(nx, ny) && free(x, ny) && free(nx, y) {
                        let cost = if dx != 0 && dy != 0 {
                            std::f64::consts::SQRT_2
                        } else {
                            1.0
                        };
                        out.push(Successor {
                            state: (nx, ny),
                            action: (dx, dy),
                            cost,
                        });
                    }
                }
            }
        }
        fn is_goal(&self, s: &(i64, i64)) -> bool {
            *s == (self.0 - 1, 0)
        }
    }

    impl DenseDomain for Open {
        fn index_bound(&self) -> usize {
            (self.0 * self.0) as usize
        }
        fn index(&self, &(x, y): &(i64, i64)) -> usize {
            (y * self.0 + x) as usize
        }
        fn state(&self, i: usize) -> (i64, i64) {
            (i as i64 % self.0, i as i64 / self.0)
        }
    }

    #[test]
    fn the_generation_counter_wraps_without_stale_slots() {
        // A first search (generation 2) leaves marks 2 and 3 on the large
        // grid; then the counter is moved near u32::MAX and searches on a
        // small grid (which leave the large grid's other slots alone) make
        // it wrap back to 2. Searches on the large grid after that must not
        // take the first search's slots for theirs: their plans and tables
        // stay the generic engine's.
        let (large, small) = (Open(9), Open(6));
        fn h(d: &Open) -> impl Fn(&(i64, i64)) -> f64 + '_ {
            move |&(x, y)| (d.0 - 1 - x).abs().max(y.abs()) as f64
        }
        let mut dense = DenseAStar::new();
        dense.solve(&large, (0, 8), &h(&large), &mut Unlimited);
        dense.generation = u32::MAX - 5;
        let mut wrapped = false;
        for (k, d) in [&small, &small, &small, &large, &small, &large]
            .into_iter()
            .enumerate()
        {
            let before = dense.generation;
            let a = dense.solve(d, (0, 0), &h(d), &mut Unlimited);
            wrapped |= dense.generation < before;
            let mut generic = AStar::new();
            let b = generic.solve(d, (0, 0), &h(d), &mut Unlimited);
            assert_eq!(a, b, "search {k}");
            assert_eq!(a.status, Status::Reached);
            for i in 0..d.index_bound() {
                let s = d.state(i);
                let g = generic.find(&s).map(|id| generic.node(id).g);
                assert_eq!(dense.g(d, &s), g, "search {k}, state {s:?}");
            }
        }
        assert!(wrapped, "the counter must have wrapped");
    }
}
