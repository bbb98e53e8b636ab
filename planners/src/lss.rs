//! LSS-LRTA* (Koenig & Sun 2009): the local search of [`LocalSearch`] with
//! the Dijkstra-style learning rule [`DijkstraLearning`].

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use ordered_float::OrderedFloat;

use crate::astar::NodeId;
use crate::{Domain, Heuristic, Learner, LearningRule, LocalSearch, SearchStats};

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
pub type LssLrta<D> = LocalSearch<D, DijkstraLearning>;

/// The learning rule of LSS-LRTA*: every closed state of the local search
/// space learns, by a Dijkstra-style sweep from the open list backwards over
/// the recorded edges, `h(s) := min over successors (c(s, s') + h(s'))`.
///
/// The sweep is written here rather than with `heuristics::dijkstra`: the
/// `planners` crate depends on no other crate of the workspace, and the sweep
/// runs over the engine's recorded edges (reversed in place, no allocation
/// per call) rather than over an implicit graph.
///
/// # Example
///
/// ```
/// use planners::{DijkstraLearning, LearningRule};
/// # use planners::{Domain, Successor};
/// # struct Line;
/// # impl Domain for Line {
/// #     type State = i64; type Key = i64; type Action = i64;
/// #     fn key(&self, s: &i64) -> i64 { *s }
/// #     fn successors(&self, _: &i64, _: &mut Vec<Successor<i64, i64>>) {}
/// #     fn is_goal(&self, s: &i64) -> bool { *s == 3 }
/// # }
/// let rule = DijkstraLearning::default();
/// assert!(LearningRule::<Line>::records_edges(&rule));
/// ```
#[derive(Clone, Debug, Default)]
pub struct DijkstraLearning {
    value: Vec<f64>,
    preds: Vec<(NodeId, f64)>,
    pred_start: Vec<usize>,
    /// Smallest value first, then the smallest node id.
    heap: BinaryHeap<Reverse<(OrderedFloat<f64>, NodeId)>>,
}

impl<D: Domain> LearningRule<D> for DijkstraLearning {
    fn name(&self) -> &str {
        "LSS-LRTA*"
    }

    fn records_edges(&self) -> bool {
        true
    }

    /// Dijkstra from the open list backwards into the closed list.
    fn learn(
        &mut self,
        learner: &mut Learner<D>,
        d: &D,
        h: &dyn Heuristic<D::State>,
        _target: Option<NodeId>,
        stats: &mut SearchStats,
    ) {
        let (engine, values) = learner.split_mut();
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
                    seeds.push(Reverse((OrderedFloat(node.h), id)));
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
        while let Some(Reverse((OrderedFloat(value), id))) = self.heap.pop() {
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
                    self.heap.push(Reverse((OrderedFloat(candidate), u)));
                }
            }
        }
        for u in engine.closed() {
            let s = &engine.node(u).state;
            values.raise(&d.key(s), h.estimate(s), self.value[u], stats);
        }
    }
}
