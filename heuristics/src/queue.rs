//! The workspace's one Dijkstra: a min-priority queue keyed by
//! [`OrderedFloat`] and the label-setting loop over densely numbered nodes
//! that every grid and lattice field of the workspace runs.
//!
//! Ties between equal distances pop in increasing order of the item (the
//! node index, or whatever `Ord` the caller's item has), so a search's
//! settling order, and with it everything built in that order, is the same
//! on every run.

use std::cmp::Reverse;
use std::collections::BinaryHeap;

use ordered_float::OrderedFloat;

/// A min-priority queue of `(distance, item)`: [`pop`](MinQueue::pop)
/// returns the smallest distance, among equal distances the smallest item.
///
/// # Example
///
/// ```
/// use heuristics::MinQueue;
/// let mut q = MinQueue::new();
/// q.push(2.0, 'b');
/// q.push(1.0, 'z');
/// q.push(2.0, 'a');
/// assert_eq!(q.pop(), Some((1.0, 'z')));
/// assert_eq!(q.pop(), Some((2.0, 'a')));
/// assert_eq!(q.len(), 1);
/// ```
#[derive(Clone, Debug)]
pub struct MinQueue<T: Ord> {
    heap: BinaryHeap<Reverse<(OrderedFloat<f64>, T)>>,
}

impl<T: Ord> Default for MinQueue<T> {
    fn default() -> Self {
        MinQueue {
            heap: BinaryHeap::new(),
        }
    }
}

impl<T: Ord> MinQueue<T> {
    /// An empty queue.
    ///
    /// # Example
    ///
    /// ```
    /// let q = heuristics::MinQueue::<usize>::new();
    /// assert!(q.is_empty());
    /// ```
    pub fn new() -> Self {
        Self::default()
    }

    /// Queues `item` at `distance` (duplicates allowed: Dijkstra's lazy
    /// deletion skips the stale ones).
    ///
    /// # Example
    ///
    /// ```
    /// let mut q = heuristics::MinQueue::new();
    /// q.push(0.5, 7usize);
    /// assert_eq!(q.pop(), Some((0.5, 7)));
    /// ```
    pub fn push(&mut self, distance: f64, item: T) {
        self.heap.push(Reverse((OrderedFloat(distance), item)));
    }

    /// Removes and returns the entry of least distance (least item among
    /// ties).
    ///
    /// # Example
    ///
    /// ```
    /// let mut q = heuristics::MinQueue::new();
    /// q.push(3.0, 1u32);
    /// q.push(3.0, 0u32);
    /// assert_eq!(q.pop(), Some((3.0, 0)));
    /// ```
    pub fn pop(&mut self) -> Option<(f64, T)> {
        self.heap.pop().map(|Reverse((d, t))| (d.0, t))
    }

    /// The number of queued entries (stale ones included).
    ///
    /// # Example
    ///
    /// ```
    /// let mut q = heuristics::MinQueue::new();
    /// q.push(1.0, ());
    /// assert_eq!(q.len(), 1);
    /// ```
    pub fn len(&self) -> usize {
        self.heap.len()
    }

    /// Whether nothing is queued.
    ///
    /// # Example
    ///
    /// ```
    /// assert!(heuristics::MinQueue::<u8>::new().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.heap.is_empty()
    }
}

/// Dijkstra's algorithm over nodes numbered `0..dist.len()`.
///
/// `dist` holds each node's tentative distance on entry (`INFINITY` for
/// "not reached"; a node the caller wants to block may be left infinite and
/// never offered as a neighbour) and its shortest distance on return.
/// `seeds` are `(node, distance)` pairs: each lowers its node's distance if
/// it is smaller. `neighbours(i, out)` appends the edges `(j, cost)` (cost
/// `>= 0`) leaving settled node `i` to `out` (which arrives empty).
/// Returns the number of nodes settled.
///
/// # Example
///
/// ```
/// // A path 0 - 1 - 2 with a shortcut 0 - 2 of cost 5.
/// let edges = [vec![(1, 1.0), (2, 5.0)], vec![(0, 1.0), (2, 1.0)], vec![(0, 5.0), (1, 1.0)]];
/// let mut dist = vec![f64::INFINITY; 3];
/// let settled = heuristics::dijkstra(&mut dist, [(0, 0.0)], |i, out| out.extend(&edges[i]));
/// assert_eq!(dist, [0.0, 1.0, 2.0]);
/// assert_eq!(settled, 3);
/// ```
pub fn dijkstra<N>(
    dist: &mut [f64],
    seeds: impl IntoIterator<Item = (usize, f64)>,
    mut neighbours: N,
) -> usize
where
    N: FnMut(usize, &mut Vec<(usize, f64)>),
{
    let mut queue = MinQueue::new();
    for (i, d) in seeds {
        if d < dist[i] {
            dist[i] = d;
            queue.push(d, i);
        }
    }
    let mut out = Vec::new();
    let mut settled = 0;
    while let Some((d, i)) = queue.pop() {
        if d > dist[i] {
            continue; // a stale entry
        }
        settled += 1;
        out.clear();
        neighbours(i, &mut out);
        for &(j, c) in &out {
            if d + c < dist[j] {
                dist[j] = d + c;
                queue.push(d + c, j);
            }
        }
    }
    settled
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Against Bellman-Ford on seeded random graphs: the same distances.
    #[test]
    fn dijkstra_equals_bellman_ford_on_random_graphs() {
        use rand::{RngExt, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..200 {
            let n = rng.random_range(1..30);
            let m = rng.random_range(0..4 * n);
            let edges: Vec<(usize, usize, f64)> = (0..m)
                .map(|_| {
                    let c = f64::from(rng.random_range(0..10u8)) / 2.0;
                    (rng.random_range(0..n), rng.random_range(0..n), c)
                })
                .collect();
            let mut bf = vec![f64::INFINITY; n];
            bf[0] = 0.0;
            for _ in 0..n {
                for &(a, b, c) in &edges {
                    if bf[a] + c < bf[b] {
                        bf[b] = bf[a] + c;
                    }
                }
            }
            let mut dist = vec![f64::INFINITY; n];
            dijkstra(&mut dist, [(0, 0.0)], |i, out| {
                out.extend(edges.iter().filter(|e| e.0 == i).map(|e| (e.1, e.2)));
            });
            assert_eq!(dist, bf);
        }
    }
}
