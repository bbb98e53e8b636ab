//! An occupancy grid of unit cells.

use std::f64::consts::SQRT_2;

/// Which moves a grid path may make.
///
/// # Example
///
/// ```
/// use heuristics::Connectivity;
/// assert_ne!(Connectivity::Four, Connectivity::Eight);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Connectivity {
    /// Straight moves only, cost 1.
    Four,
    /// Straight moves (cost 1) and diagonal moves (cost sqrt(2)); a diagonal
    /// move needs both orthogonal neighbours free (no corner cutting), as the
    /// Moving AI benchmarks assume.
    Eight,
}

/// The eight moves: four straight, then four diagonal.
const MOVES: [(i64, i64); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (-1, 1),
    (1, -1),
    (-1, -1),
];

/// A grid of `width x height` unit cells, each free or blocked. Cell
/// `(x, y)` is the closed square `[x, x + 1] x [y, y + 1]` of the plane;
/// everything outside the grid counts as blocked.
///
/// # Example
///
/// ```
/// use heuristics::OccupancyGrid;
/// let g = OccupancyGrid::from_rows(&["..#", "..."]).unwrap();
/// assert_eq!((g.width(), g.height()), (3, 2));
/// assert!(g.is_free(0, 0) && !g.is_free(2, 0) && !g.is_free(-1, 0));
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct OccupancyGrid {
    width: usize,
    height: usize,
    blocked: Vec<bool>,
}

impl OccupancyGrid {
    /// A grid with every cell free.
    ///
    /// # Example
    ///
    /// ```
    /// let g = heuristics::OccupancyGrid::new(4, 2);
    /// assert!(g.is_free(3, 1));
    /// ```
    pub fn new(width: usize, height: usize) -> Self {
        OccupancyGrid {
            width,
            height,
            blocked: vec![false; width * height],
        }
    }

    /// A grid from rows of text: `#` blocked, anything else free. `None` if
    /// the rows have different lengths.
    ///
    /// # Example
    ///
    /// ```
    /// let g = heuristics::OccupancyGrid::from_rows(&["#.", ".#"]).unwrap();
    /// assert!(!g.is_free(1, 1));
    /// assert!(heuristics::OccupancyGrid::from_rows(&["#.", "."]).is_none());
    /// ```
    pub fn from_rows(rows: &[&str]) -> Option<Self> {
        let width = rows.first().map_or(0, |r| r.chars().count());
        let mut g = OccupancyGrid::new(width, rows.len());
        for (y, row) in rows.iter().enumerate() {
            if row.chars().count() != width {
                return None;
            }
            for (x, c) in row.chars().enumerate() {
                g.set_blocked(x, y, c == '#');
            }
        }
        Some(g)
    }

    /// The number of columns.
    ///
    /// # Example
    ///
    /// ```
    /// assert_eq!(heuristics::OccupancyGrid::new(4, 2).width(), 4);
    /// ```
    pub fn width(&self) -> usize {
        self.width
    }

    /// The number of rows.
    ///
    /// # Example
    ///
    /// ```
    /// assert_eq!(heuristics::OccupancyGrid::new(4, 2).height(), 2);
    /// ```
    pub fn height(&self) -> usize {
        self.height
    }

    /// Marks cell `(x, y)` blocked or free.
    ///
    /// # Panics
    ///
    /// If the cell is outside the grid.
    ///
    /// # Example
    ///
    /// ```
    /// let mut g = heuristics::OccupancyGrid::new(2, 2);
    /// g.set_blocked(1, 0, true);
    /// assert!(!g.is_free(1, 0));
    /// ```
    pub fn set_blocked(&mut self, x: usize, y: usize, blocked: bool) {
        assert!(
            x < self.width && y < self.height,
            "cell ({x}, {y}) outside the grid"
        );
        self.blocked[y * self.width + x] = blocked;
    }

    /// Whether cell `(x, y)` is inside the grid and free.
    ///
    /// # Example
    ///
    /// ```
    /// let g = heuristics::OccupancyGrid::new(2, 2);
    /// assert!(g.is_free(1, 1) && !g.is_free(2, 1));
    /// ```
    #[inline]
    pub fn is_free(&self, x: i64, y: i64) -> bool {
        x >= 0
            && y >= 0
            && (x as usize) < self.width
            && (y as usize) < self.height
            && !self.blocked[y as usize * self.width + x as usize]
    }

    /// The number of free cells.
    ///
    /// # Example
    ///
    /// ```
    /// let g = heuristics::OccupancyGrid::from_rows(&["#.", ".."]).unwrap();
    /// assert_eq!(g.free_cells(), 3);
    /// ```
    pub fn free_cells(&self) -> usize {
        self.blocked.iter().filter(|b| !**b).count()
    }

    /// Calls `f(nx, ny, cost)` for every move from free cell `(x, y)` to a
    /// free neighbour.
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::{Connectivity, OccupancyGrid};
    /// let g = OccupancyGrid::from_rows(&["..", "#."]).unwrap();
    /// let mut n = Vec::new();
    /// g.for_each_neighbour(0, 0, Connectivity::Eight, |x, y, _| n.push((x, y)));
    /// // (1, 1) is not reachable diagonally: (0, 1) is blocked.
    /// assert_eq!(n, vec![(1, 0)]);
    /// ```
    #[inline]
    pub fn for_each_neighbour(
        &self,
        x: usize,
        y: usize,
        connectivity: Connectivity,
        mut f: impl FnMut(usize, usize, f64),
    ) {
        let (x, y) = (x as i64, y as i64);
        let moves = match connectivity {
            Connectivity::Four => &MOVES[..4],
            Connectivity::Eight => &MOVES[..],
        };
        for &(dx, dy) in moves {
            let (nx, ny) = (x + dx, y + dy);
            if !self.is_free(nx, ny) {
                continue;
            }
            let cost = if dx != 0 && dy != 0 {
                if !self.is_free(x + dx, y) || !self.is_free(x, y + dy) {
                    continue;
                }
                SQRT_2
            } else {
                1.0
            };
            f(nx as usize, ny as usize, cost);
        }
    }
}
