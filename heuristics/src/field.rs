//! Exact grid distance fields (Dijkstra from the goal).

use crate::{Connectivity, OccupancyGrid};

/// The exact cost from every cell to a goal cell on an [`OccupancyGrid`]
/// (Dijkstra from the goal; the grid's moves are symmetric). As a heuristic
/// it is perfect: A* guided by it expands only cells on an optimal path.
///
/// # Example
///
/// ```
/// use heuristics::{Connectivity, DistanceField, OccupancyGrid};
/// let g = OccupancyGrid::from_rows(&["...", ".#.", "..."]).unwrap();
/// let f = DistanceField::new(&g, (2, 2), Connectivity::Eight);
/// assert_eq!(f.get(2, 2), 0.0);
/// assert_eq!(f.get(0, 0), 4.0); // around the block: no corner cutting
/// assert_eq!(f.get(1, 1), f64::INFINITY); // blocked
/// ```
#[derive(Clone, Debug)]
pub struct DistanceField {
    width: usize,
    height: usize,
    goal: (usize, usize),
    dist: Vec<f64>,
}

impl DistanceField {
    /// Runs Dijkstra from `goal` (which must be a free cell for any cell to
    /// be reachable).
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::{Connectivity, DistanceField, OccupancyGrid};
    /// let f = DistanceField::new(&OccupancyGrid::new(4, 4), (0, 0), Connectivity::Four);
    /// assert_eq!(f.get(3, 3), 6.0);
    /// ```
    pub fn new(grid: &OccupancyGrid, goal: (usize, usize), connectivity: Connectivity) -> Self {
        let (w, h) = (grid.width(), grid.height());
        let mut dist = vec![f64::INFINITY; w * h];
        let seed = grid
            .is_free(goal.0 as i64, goal.1 as i64)
            .then_some((goal.1 * w + goal.0, 0.0));
        crate::dijkstra(&mut dist, seed, |i, out| {
            grid.for_each_neighbour(i % w, i / w, connectivity, |nx, ny, c| {
                out.push((ny * w + nx, c));
            });
        });
        DistanceField {
            width: w,
            height: h,
            goal,
            dist,
        }
    }

    /// The cost from cell `(x, y)` to the goal (`INFINITY` if blocked,
    /// unreachable or outside the grid).
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::{Connectivity, DistanceField, OccupancyGrid};
    /// let f = DistanceField::new(&OccupancyGrid::new(4, 4), (0, 0), Connectivity::Eight);
    /// assert!((f.get(3, 3) - 3.0 * 2f64.sqrt()).abs() < 1e-12);
    /// assert_eq!(f.get(9, 0), f64::INFINITY);
    /// ```
    #[inline]
    pub fn get(&self, x: usize, y: usize) -> f64 {
        if x < self.width && y < self.height {
            self.dist[y * self.width + x]
        } else {
            f64::INFINITY
        }
    }

    /// The goal cell.
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::{Connectivity, DistanceField, OccupancyGrid};
    /// let f = DistanceField::new(&OccupancyGrid::new(3, 3), (1, 2), Connectivity::Four);
    /// assert_eq!(f.goal(), (1, 2));
    /// ```
    pub fn goal(&self) -> (usize, usize) {
        self.goal
    }
}
