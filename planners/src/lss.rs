//! LSS-LRTA* (Koenig & Sun 2009).

use std::cmp::Ordering;
use std::collections::BinaryHeap;

use crate::astar::{AStar, NodeId};
use crate::local::{Frontier, search, show};
use crate::realtime::Learned;
use crate::{Budget, Domain, Heuristic, Outcome, RealTimePlanner, SearchStats, Status};

/// LSS-LRTA* (Koenig & Sun 2009, "Comparing real-time and incremental
/// heuristic search for real-time situated agents", JAAMAS 18): A* from the
/// current state builds the local search space, bounded by `lookahead`
/// expansions (and the budget); then every closed state learns, by a
/// Dijkstra-style sweep from the open list backwards over the recorded
/// edges, `h(s) := min over successors (c(s, s') + h(s'))`; then the agent
/// moves along the path to the best open state (all of it: the returned
/// prefix reaches that state, or the goal).
///
/// With an admissible and consistent base heuristic the learned values stay
/// admissible and consistent; with an unbounded lookahead the first call
/// returns an optimal plan.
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
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 10 }
/// # }
/// let mut p = LssLrta::new(3);
/// let out = p.next_action(&Line, &0, &|s: &i64| (10 - s).abs() as f64, &mut Expansions(100));
/// assert_eq!((out.status, out.actions), (Status::Partial, vec![1, 1, 1]));
/// assert_eq!(out.stats.expanded, 3);
/// ```
pub struct LssLrta<D: Domain> {
    lookahead: u64,
    engine: AStar<D>,
    table: Learned<D::Key>,
    value: Vec<f64>,
    preds: Vec<(NodeId, f64)>,
    pred_start: Vec<usize>,
    heap: BinaryHeap<Pending>,
}

/// A Dijkstra queue entry: the smallest value first.
#[derive(Clone, Copy, Debug)]
struct Pending {
    value: f64,
    id: NodeId,
}

impl PartialEq for Pending {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Pending {}
impl PartialOrd for Pending {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Pending {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .value
            .total_cmp(&self.value)
            .then_with(|| other.id.cmp(&self.id))
    }
}

impl<D: Domain> LssLrta<D> {
    /// LSS-LRTA* expanding at most `lookahead` states per call
    /// (`u64::MAX`: unbounded, the budget alone decides).
    ///
    /// # Example
    ///
    /// ```
    /// # use planners::{Domain, LssLrta, RealTimePlanner, Successor};
    /// # struct Line;
    /// # impl Domain for Line {
    /// #     type State = i64; type Key = i64; type Action = i64;
    /// #     fn key(&self, s: &i64) -> i64 { *s }
    /// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
    /// #     fn is_goal(&self, s: &i64) -> bool { *s == 4 }
    /// # }
    /// let p = LssLrta::new(u64::MAX);
    /// assert_eq!(RealTimePlanner::<Line>::name(&p), "LSS-LRTA*(lookahead=unbounded)");
    /// ```
    pub fn new(lookahead: u64) -> Self {
        let mut engine = AStar::new();
        engine.set_record_edges(true);
        LssLrta {
            lookahead,
            engine,
            table: Learned::new(),
            value: Vec::new(),
            preds: Vec::new(),
            pred_start: Vec::new(),
            heap: BinaryHeap::new(),
        }
    }

    /// Dijkstra from the open list backwards into the closed list.
    fn learn(&mut self, d: &D, h: &dyn Heuristic<D::State>, stats: &mut SearchStats) {
        let engine = &self.engine;
        let n = engine.len();
        self.value.clear();
        // The open nodes seed the queue (heapified in linear time).
        let mut seeds = std::mem::take(&mut self.heap).into_vec();
        seeds.clear();
        let mut closed_left = 0usize;
        for id in 0..n {
            let node = engine.node(id);
            if node.closed {
                self.value.push(f64::INFINITY);
                closed_left += 1;
            } else {
                self.value.push(node.h);
                if node.h < f64::INFINITY {
                    seeds.push(Pending { value: node.h, id });
                }
            }
        }
        self.heap = BinaryHeap::from(seeds);
        // Reverse the recorded edges of closed nodes (counting sort by target).
        self.pred_start.clear();
        self.pred_start.resize(n + 1, 0);
        for u in engine.closed() {
            for &(v, _) in engine.edges(u) {
                self.pred_start[v + 1] += 1;
            }
        }
        for i in 0..n {
            self.pred_start[i + 1] += self.pred_start[i];
        }
        self.preds.clear();
        self.preds.resize(self.pred_start[n], (0, 0.0));
        let mut fill = self.pred_start.clone();
        for u in engine.closed() {
            for &(v, c) in engine.edges(u) {
                self.preds[fill[v]] = (u, c);
                fill[v] += 1;
            }
        }
        // Only the closed nodes learn: once every one of them is settled the
        // remaining queue cannot change their values.
        while let Some(Pending { value, id }) = self.heap.pop() {
            if value > self.value[id] {
                continue;
            }
            if engine.node(id).closed {
                closed_left -= 1;
                if closed_left == 0 {
                    break;
                }
            }
            for &(u, c) in &self.preds[self.pred_start[id]..self.pred_start[id + 1]] {
                let candidate = c + value;
                if candidate < self.value[u] {
                    self.value[u] = candidate;
                    self.heap.push(Pending {
                        value: candidate,
                        id: u,
                    });
                }
            }
        }
        for u in engine.closed() {
            let s = &engine.node(u).state;
            self.table
                .raise(&d.key(s), h.estimate(s), self.value[u], stats);
        }
    }
}

impl<D: Domain> RealTimePlanner<D> for LssLrta<D> {
    fn name(&self) -> String {
        format!("LSS-LRTA*(lookahead={})", show(self.lookahead))
    }

    fn next_action(
        &mut self,
        d: &D,
        at: &D::State,
        h: &dyn Heuristic<D::State>,
        budget: &mut dyn Budget,
    ) -> Outcome<D::Action> {
        if d.is_goal(at) {
            return Outcome::empty(Status::Reached, SearchStats::default());
        }
        self.engine.set_depth_limit(None);
        let found = search(
            &mut self.engine,
            &self.table,
            d,
            at,
            h,
            budget,
            self.lookahead,
            &SearchStats::default(),
        );
        let mut stats = *self.engine.stats();
        match found {
            Frontier::NoExpansion => Outcome::empty(Status::BudgetExhausted, stats),
            Frontier::Unreachable => {
                self.learn(d, h, &mut stats);
                Outcome::empty(Status::Unreachable, stats)
            }
            Frontier::Target(target) => {
                self.learn(d, h, &mut stats);
                let node = self.engine.node(target);
                Outcome {
                    status: if node.goal {
                        Status::Reached
                    } else {
                        Status::Partial
                    },
                    actions: self.engine.path(target),
                    cost: node.g,
                    stats,
                }
            }
        }
    }

    fn reset(&mut self) {
        self.table.clear();
    }
}
