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
    /// The closed nodes, in generation order.
    closed: Vec<NodeId>,
    /// The position of each node in `closed` (`NOT_CLOSED` for open nodes).
    slot: Vec<u32>,
    /// The value of each closed node (by its position in `closed`).
    value: Vec<f64>,
    /// The recorded edges between closed nodes, reversed: `(tail, cost)`
    /// by head, heads' ranges in `pred_start` (positions in `closed`).
    preds: Vec<(u32, f64)>,
    pred_start: Vec<usize>,
    /// Smallest value first, then the smallest position.
    heap: BinaryHeap<Reverse<(OrderedFloat<f64>, u32)>>,
}

/// The slot of a node that is not closed.
const NOT_CLOSED: u32 = u32::MAX;

impl<D: Domain> LearningRule<D> for DijkstraLearning {
    fn name(&self) -> &str {
        "LSS-LRTA*"
    }

    fn records_edges(&self) -> bool {
        true
    }

    /// Dijkstra from the open list backwards into the closed list.
    ///
    /// The open nodes' values are their estimates and never change (every
    /// recorded edge leaves a closed node), so the sweep need not queue
    /// them: each closed node starts at the least `c + h` over its edges
    /// to open nodes, and Dijkstra runs over the closed nodes alone. This
    /// is the sweep seeded with every open node in the order of its value
    /// with the open nodes' relaxations done first; as the costs are not
    /// negative and `c + x` grows with `x`, both reach the least fixed
    /// point of `h(s) = min (c(s, s') + h(s'))`, the least over paths into
    /// the open list of the path's sum, bit for bit (the test
    /// `equals_the_sweep_from_every_open_node` compares them). The queue
    /// holds at most the closed nodes (a lookahead's worth) instead of
    /// every generated node.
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
        self.closed.clear();
        self.slot.clear();
        self.slot.resize(n, NOT_CLOSED);
        for id in 0..n {
            if engine.node(id).closed {
                self.slot[id] = self.closed.len() as u32;
                self.closed.push(id);
            }
        }
        let k = self.closed.len();
        // Each closed node's best edge into the open list, and the edges
        // between closed nodes reversed (counting sort by head).
        self.value.clear();
        self.pred_start.clear();
        self.pred_start.resize(k + 1, 0);
        for &u in &self.closed {
            let mut best = f64::INFINITY;
            for &(v, c) in engine.edges(u) {
                match self.slot[v] {
                    NOT_CLOSED => {
                        let hv = engine.node(v).h;
                        if hv < f64::INFINITY {
                            best = best.min(c + hv);
                        }
                    }
                    j => self.pred_start[j as usize + 1] += 1,
                }
            }
            self.value.push(best);
        }
        for i in 0..k {
            self.pred_start[i + 1] += self.pred_start[i];
        }
        self.preds.clear();
        self.preds.resize(self.pred_start[k], (0, 0.0));
        for (i, &u) in self.closed.iter().enumerate() {
            for &(v, c) in engine.edges(u) {
                let j = self.slot[v];
                if j != NOT_CLOSED {
                    // `pred_start[j]` is the next free place of head j
                    // (restored below).
                    let at = &mut self.pred_start[j as usize];
                    self.preds[*at] = (i as u32, c);
                    *at += 1;
                }
            }
        }
        // Each head's places were filled from its start to the next
        // head's start: shift the starts back.
        for i in (1..=k).rev() {
            self.pred_start[i] = self.pred_start[i - 1];
        }
        if k > 0 {
            self.pred_start[0] = 0;
        }
        let mut seeds = std::mem::take(&mut self.heap).into_vec();
        seeds.clear();
        seeds.extend(
            self.value
                .iter()
                .enumerate()
                .filter(|(_, v)| **v < f64::INFINITY)
                .map(|(i, &v)| Reverse((OrderedFloat(v), i as u32))),
        );
        self.heap = BinaryHeap::from(seeds);
        while let Some(Reverse((OrderedFloat(value), i))) = self.heap.pop() {
            let i = i as usize;
            if value > self.value[i] {
                continue;
            }
            for &(u, c) in &self.preds[self.pred_start[i]..self.pred_start[i + 1]] {
                let candidate = c + value;
                let u = u as usize;
                if candidate < self.value[u] {
                    self.value[u] = candidate;
                    self.heap.push(Reverse((OrderedFloat(candidate), u as u32)));
                }
            }
        }
        for (&u, &v) in self.closed.iter().zip(&self.value) {
            let s = &engine.node(u).state;
            values.raise(&d.key(s), h.estimate(s), v, stats);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Expansions, Plan, RealTimePlanner, Successor};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// A random directed graph with non-negative costs (zeros and ties
    /// included) and a random, inconsistent heuristic (some states
    /// infinite).
    struct Graph {
        edges: Vec<Vec<(u32, f64)>>,
        h: Vec<f64>,
        goal: u32,
    }

    impl Domain for Graph {
        type State = u32;
        type Key = u32;
        type Action = u32;
        fn key(&self, s: &u32) -> u32 {
            *s
        }
        fn successors(&self, s: &u32, out: &mut Vec<Successor<u32, u32>>) {
            for &(t, cost) in &self.edges[*s as usize] {
                out.push(Successor {
                    state: t,
                    action: t,
                    cost,
                });
            }
        }
        fn is_goal(&self, s: &u32) -> bool {
            *s == self.goal
        }
    }

    fn graph(rng: &mut ChaCha8Rng) -> Graph {
        let n = rng.random_range(2..60);
        let costs = [0.0, 0.5, 1.0, 1.0, 1.5, 2.0];
        let edges = (0..n)
            .map(|_| {
                (0..rng.random_range(0..6))
                    .map(|_| {
                        let c = if rng.random_range(0..4) == 0 {
                            rng.random_range(0.0..3.0)
                        } else {
                            costs[rng.random_range(0..costs.len())]
                        };
                        (rng.random_range(0..n), c)
                    })
                    .collect()
            })
            .collect();
        let h = (0..n)
            .map(|_| match rng.random_range(0..10) {
                0 => f64::INFINITY,
                1..=3 => f64::from(rng.random_range(0..8_u32)),
                _ => rng.random_range(0.0..10.0),
            })
            .collect();
        Graph {
            edges,
            h,
            goal: rng.random_range(0..n),
        }
    }

    /// The sweep as it was written first: every open node queued with its
    /// estimate, Dijkstra backwards over every recorded edge until the
    /// closed nodes are settled.
    #[derive(Default)]
    struct SweepAll;

    impl<D: Domain> LearningRule<D> for SweepAll {
        fn name(&self) -> &str {
            "sweep"
        }
        fn records_edges(&self) -> bool {
            true
        }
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
            let mut value = Vec::with_capacity(n);
            let mut heap = BinaryHeap::new();
            let mut closed_left = 0usize;
            for id in 0..n {
                let node = engine.node(id);
                if node.closed {
                    value.push(f64::INFINITY);
                    closed_left += 1;
                } else {
                    value.push(node.h);
                    if node.h < f64::INFINITY {
                        heap.push(Reverse((OrderedFloat(node.h), id)));
                    }
                }
            }
            let mut preds = vec![Vec::new(); n];
            for u in engine.closed() {
                for &(v, c) in engine.edges(u) {
                    preds[v].push((u, c));
                }
            }
            while let Some(Reverse((OrderedFloat(v), id))) = heap.pop() {
                if v > value[id] {
                    continue;
                }
                if engine.node(id).closed {
                    closed_left -= 1;
                    if closed_left == 0 {
                        break;
                    }
                }
                for &(u, c) in &preds[id] {
                    if c + v < value[u] {
                        value[u] = c + v;
                        heap.push(Reverse((OrderedFloat(c + v), u)));
                    }
                }
            }
            for u in engine.closed() {
                let s = &engine.node(u).state;
                values.raise(&d.key(s), h.estimate(s), value[u], stats);
            }
        }
    }

    fn same_plan(a: &Plan<u32>, b: &Plan<u32>) -> bool {
        a.status == b.status
            && a.actions == b.actions
            && a.cost.to_bits() == b.cost.to_bits()
            && a.stats.expanded == b.stats.expanded
            && a.stats.generated == b.stats.generated
            && a.stats.heuristic_updates == b.stats.heuristic_updates
            && a.stats.learned.to_bits() == b.stats.learned.to_bits()
    }

    #[test]
    fn equals_the_sweep_from_every_open_node() {
        let mut rng = ChaCha8Rng::seed_from_u64(13);
        let mut learned = 0;
        for _ in 0..400 {
            let g = graph(&mut rng);
            let h = |s: &u32| g.h[*s as usize];
            let lookahead = rng.random_range(1..25);
            let mut ours: LssLrta<Graph> = LocalSearch::new(lookahead);
            let mut sweep: LocalSearch<Graph, SweepAll> = LocalSearch::new(lookahead);
            let mut at = rng.random_range(0..g.h.len() as u32);
            for _ in 0..30 {
                let a = ours.next_action(&g, &at, &h, &mut Expansions(1_000));
                let b = sweep.next_action(&g, &at, &h, &mut Expansions(1_000));
                assert!(same_plan(&a, &b), "{a:?} against {b:?}");
                for s in 0..g.h.len() as u32 {
                    let (x, y) = (
                        ours.learner().value(&s, g.h[s as usize]),
                        sweep.learner().value(&s, g.h[s as usize]),
                    );
                    assert_eq!(x.to_bits(), y.to_bits(), "state {s}");
                }
                learned += a.stats.heuristic_updates;
                match a.actions.last() {
                    Some(&next) => at = next,
                    None => break,
                }
            }
        }
        // The comparison covers learning, not only plans.
        assert!(learned > 1_000, "{learned}");
    }
}
