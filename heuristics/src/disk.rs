//! A distance field admissible for the continuous motion of a disk.
//!
//! See [`DiskField`] for the bound and its proof.

use std::f64::consts::SQRT_2;

use crate::{OCTILE_STRETCH, OccupancyGrid, euclidean};

/// A lower bound on the length of the shortest path of a disk's centre to
/// a goal point among the blocked cells of a grid.
///
/// # The bound
///
/// The workspace is an [`OccupancyGrid`]: cell `(x, y)` is the closed unit
/// square `[x, x+1] x [y, y+1]`, blocked cells and everything outside the
/// grid are obstacles. A disk of radius `r` moves its centre along any
/// continuous curve keeping distance at least `r` from the obstacles (for
/// `r > 0` such a curve never enters a blocked square; for `r = 0` the
/// centre is taken to stay in the union of the closed free squares).
/// [`DiskField::estimate`] never exceeds the length of the shortest such
/// curve from the query point to the goal point. The argument:
///
/// 1. **Usable cells.** A free cell is *usable* unless one of two sound
///    rules proves that no point of it has clearance `r`: (a) `r > 1/2` and
///    the cell lies between two blocked cells of its row or of its column
///    (every point is within `1/2` of one of them); (b) `r > 1` and a
///    4-neighbour is blocked (every point is within `1` of it). Every point
///    the centre can occupy lies in some usable cell, so every centre path
///    lies in `U`, the union of the usable closed squares. Shortest paths in
///    `U` are therefore no longer than the disk's: it suffices to bound
///    geodesic distances `d_U` from below.
/// 2. **Lattice.** `L` is the graph on grid points with an edge between two
///    corners of a common usable cell: its four sides (cost 1) and its two
///    diagonals (cost `sqrt(2)`). `D(u, v)` is its shortest-path cost.
/// 3. **Segment lemma.** If a segment between grid points `a`, `b` lies in
///    `U`, then `D(a, b) <= octile(b - a)`. Proof for `0 <= dy <= dx` (the
///    other octants are symmetric): at each column `x_i = a.x + i` take the
///    grid point `(x_i, floor(y(x_i)))` under the segment. Consecutive points
///    differ by `(1, 0)` or `(1, 1)` because the slope is at most 1, and the
///    step is the bottom side or the diagonal of the cell
///    `[x_i, x_i+1] x [floor y(x_i), floor y(x_i) + 1]`. For slope `> 0` the
///    segment passes through the interior of that cell just right of `x_i`,
///    and interior points belong to no other square, so the cell is usable.
///    For slope `0` the segment runs along the grid line and each unit piece
///    is a side of a usable cell above or below it. The steps are `dx - dy`
///    straight and `dy` diagonal: cost `octile(b - a)`.
/// 4. **Geodesics between grid points.** The shortest path in the polygonal
///    domain `U` between two grid points is a polygonal line whose bends are
///    vertices of `U`, i.e. grid points (the taut-string property of
///    shortest paths among polygonal obstacles). Applying 3 to each segment
///    and `octile <= OCTILE_STRETCH * euclidean` gives
///    `D(u, v) <= OCTILE_STRETCH * d_U(u, v)`.
/// 5. **Arbitrary points.** For a query `p` in a usable cell with corner `u`
///    and the goal `g` in a usable cell with corner `u_g`, the segments
///    `p u` and `g u_g` lie in those (convex) cells, so by the triangle
///    inequality `d_U(p, g) >= d_U(u, u_g) - |p - u| - |g - u_g|
///    >= D(u, u_g) / OCTILE_STRETCH - |p - u| - |g - u_g|`.
///
/// The field stores `W(u) = D(u, u_g) / OCTILE_STRETCH - |g - u_g|` for
/// every grid point (one Dijkstra from the goal cell's corner `u_g` nearest
/// to `g`) and answers `max(|p - g|, max over corners u of the usable cells
/// containing p of W(u) - |p - u|)`. The worst-case loss against the true
/// geodesic is the 8.2 % stretch of step 4 plus at most a cell diagonal
/// and a half from step 5.
///
/// # Knight moves
///
/// [`DiskField::new_knight`] adds to `L` the moves `(+-2, +-1)` and
/// `(+-1, +-2)` (cost `sqrt(5)`) whose open segment crosses two usable
/// cells, and divides by [`KNIGHT_STRETCH`]. Step 3 becomes: for
/// `0 <= dy <= dx` the points under the segment make a digital line of
/// `dx - dy` straight steps and `dy` diagonal ones. For slope at most 1/2
/// no two diagonals are adjacent and the first step is straight, so every
/// diagonal follows a straight step; for slope at least 1/2 no two straight
/// steps are adjacent and the last step is diagonal, so every straight step
/// is followed by a diagonal. Such a pair (straight step from `p` along
/// the bottom of cell `c`, then the diagonal of the next cell `c'` of the
/// same row) is the knight move from `p`, whose open segment crosses
/// exactly `c` and `c'`, both usable (the segment passes through them).
/// Replacing the disjoint pairs gives `D(a, b) <= dx + (sqrt(5) - 2) dy`
/// below slope 1/2 and `(dx - dy) sqrt(5) + (2 dy - dx) sqrt(2)` above it,
/// at most `KNIGHT_STRETCH * euclidean(a, b)` (see the constant). Steps 4
/// and 5 are unchanged.
///
/// # Example
///
/// ```
/// use heuristics::{DiskField, OccupancyGrid};
/// // A wall with a one-cell gap in row 1.
/// let g = OccupancyGrid::from_rows(&["..#..", ".....", "..#..", "..#..", "..#.."]).unwrap();
/// let field = DiskField::new(&g, [4.5, 4.5], 0.3);
/// // Through the gap, even a point travels 1 + 2 * |(1.5, 2.5)| (about
/// // 6.83) from (0.5, 4.5); the estimate lies between that and the
/// // straight line, 4.
/// let e = field.estimate([0.5, 4.5]);
/// let through_gap = 1.0 + 2.0 * 1.5f64.hypot(2.5);
/// assert!(e > 4.0 && e <= through_gap);
/// // A disk too big for the gap cannot get through at all.
/// let big = DiskField::new(&g, [4.5, 4.5], 0.6);
/// assert_eq!(big.estimate([0.5, 4.5]), f64::INFINITY);
/// ```
#[derive(Clone, Debug)]
pub struct DiskField {
    width: usize,
    height: usize,
    usable: Vec<bool>,
    /// `W(u)` for every grid point, `(width + 1) * (height + 1)` of them.
    corner: Vec<f64>,
    goal: [f64; 2],
    radius: f64,
}

impl DiskField {
    /// Builds the field for a disk of radius `radius >= 0` and the goal
    /// point `goal` (in cell units). If no usable cell contains the goal,
    /// every estimate is `INFINITY` (the disk cannot stand there).
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::{DiskField, OccupancyGrid};
    /// let f = DiskField::new(&OccupancyGrid::new(3, 3), [0.5, 0.5], 0.4);
    /// assert!((f.estimate([2.5, 0.5]) - 2.0).abs() < 1e-12);
    /// assert_eq!(f.radius(), 0.4);
    /// ```
    pub fn new(grid: &OccupancyGrid, goal: [f64; 2], radius: f64) -> Self {
        Self::build(grid, goal, radius, false)
    }

    /// [`DiskField::new`] on the 16-connected lattice: also the knight
    /// moves `(+-2, +-1)` and `(+-1, +-2)` (cost `sqrt(5)`), each between
    /// two grid points whose open segment crosses exactly two cells, both
    /// usable. Its stretch is [`KNIGHT_STRETCH`] (about 1.0275) instead of
    /// 1.0824, so the bound is tighter, with the same proof and one more
    /// step in the segment lemma (see the type's docs, "Knight moves").
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::{DiskField, OccupancyGrid};
    /// // A wall in column 30 from row 0 to row 24: round its end.
    /// let mut g = OccupancyGrid::new(60, 30);
    /// for y in 0..25 {
    ///     g.set_blocked(30, y, true);
    /// }
    /// let (p, goal) = ([5.5, 2.5], [55.5, 2.5]);
    /// let truth = 2.0 * 24.5f64.hypot(22.5) + 1.0; // over (30, 25) and (31, 25)
    /// let eight = DiskField::new(&g, goal, 0.0).estimate(p);
    /// let sixteen = DiskField::new_knight(&g, goal, 0.0).estimate(p);
    /// assert!(eight < sixteen && sixteen <= truth, "{eight} {sixteen}");
    /// ```
    pub fn new_knight(grid: &OccupancyGrid, goal: [f64; 2], radius: f64) -> Self {
        Self::build(grid, goal, radius, true)
    }

    fn build(grid: &OccupancyGrid, goal: [f64; 2], radius: f64, knight: bool) -> Self {
        let (w, h) = (grid.width(), grid.height());
        let mut usable = vec![false; w * h];
        for y in 0..h {
            for x in 0..w {
                usable[y * w + x] = cell_usable(grid, x as i64, y as i64, radius);
            }
        }
        let mut field = DiskField {
            width: w,
            height: h,
            usable,
            corner: vec![f64::INFINITY; (w + 1) * (h + 1)],
            goal,
            radius,
        };
        let source = field
            .cells_containing(goal)
            .flat_map(corners)
            .min_by(|a, b| dist(*a, goal).total_cmp(&dist(*b, goal)));
        if let Some(u_g) = source {
            field.lattice_dijkstra(u_g, knight);
            let offset = dist(u_g, goal);
            let stretch = if knight {
                KNIGHT_STRETCH
            } else {
                OCTILE_STRETCH
            };
            for v in &mut field.corner {
                *v = *v / stretch - offset;
            }
        }
        field
    }

    /// The radius the field was built for.
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::{DiskField, OccupancyGrid};
    /// assert_eq!(DiskField::new(&OccupancyGrid::new(2, 2), [0.5, 0.5], 0.25).radius(), 0.25);
    /// ```
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// A lower bound on the shortest path length of the disk's centre from
    /// `p` to the goal; `INFINITY` if `p` is in no usable cell (the disk
    /// cannot be there) or the goal is unreachable.
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::{DiskField, OccupancyGrid};
    /// let g = OccupancyGrid::from_rows(&["..", "#."]).unwrap();
    /// let f = DiskField::new(&g, [1.5, 1.5], 0.0);
    /// assert!((f.estimate([0.5, 0.5]) - 2f64.sqrt()).abs() < 1e-12);
    /// assert_eq!(f.estimate([0.5, 1.5]), f64::INFINITY); // inside the blocked cell
    /// ```
    pub fn estimate(&self, p: [f64; 2]) -> f64 {
        let mut best = f64::NEG_INFINITY;
        let mut inside = false;
        for c in self.cells_containing(p) {
            inside = true;
            for u in corners(c) {
                let w = self.corner[u.1 * (self.width + 1) + u.0];
                best = best.max(w - dist(u, p));
            }
        }
        if !inside {
            return f64::INFINITY;
        }
        best.max(euclidean(p, self.goal))
    }

    /// The usable cells whose closed squares contain `p` (up to four).
    fn cells_containing(&self, p: [f64; 2]) -> impl Iterator<Item = (usize, usize)> + '_ {
        let xs = candidates(p[0]);
        let ys = candidates(p[1]);
        xs.into_iter()
            .flatten()
            .flat_map(move |x| ys.into_iter().flatten().map(move |y| (x, y)))
            .filter(|&(x, y)| {
                x >= 0
                    && y >= 0
                    && (x as usize) < self.width
                    && (y as usize) < self.height
                    && self.usable[y as usize * self.width + x as usize]
            })
            .map(|(x, y)| (x as usize, y as usize))
    }

    /// Dijkstra over the lattice from grid point `source` (with the knight
    /// moves if `knight`).
    fn lattice_dijkstra(&mut self, source: (usize, usize), knight: bool) {
        let stride = self.width + 1;
        let (width, height, usable) = (self.width, self.height, &self.usable);
        let s = source.1 * stride + source.0;
        let cell_usable = |cx: i64, cy: i64| {
            cx >= 0
                && cy >= 0
                && (cx as usize) < width
                && (cy as usize) < height
                && usable[cy as usize * width + cx as usize]
        };
        crate::dijkstra(&mut self.corner, [(s, 0.0)], |index, out| {
            let (vx, vy) = ((index % stride) as i64, (index / stride) as i64);
            if knight {
                for (dx, dy) in KNIGHT_MOVES {
                    let (ux, uy) = (vx + dx, vy + dy);
                    if ux < 0 || uy < 0 || ux as usize > width || uy as usize > height {
                        continue;
                    }
                    // The two cells the open segment crosses: those of its
                    // points at a quarter and three quarters of the way.
                    let crossed = |t: f64| {
                        let x = vx as f64 + t * dx as f64;
                        let y = vy as f64 + t * dy as f64;
                        cell_usable(x.floor() as i64, y.floor() as i64)
                    };
                    if crossed(0.25) && crossed(0.75) {
                        out.push((uy as usize * stride + ux as usize, KNIGHT_COST));
                    }
                }
            }
            for (cx, cy) in [(vx - 1, vy - 1), (vx, vy - 1), (vx - 1, vy), (vx, vy)] {
                if cx < 0
                    || cy < 0
                    || cx as usize >= width
                    || cy as usize >= height
                    || !usable[cy as usize * width + cx as usize]
                {
                    continue;
                }
                for (ux, uy) in corners((cx as usize, cy as usize)) {
                    let (dx, dy) = (ux as i64 - vx, uy as i64 - vy);
                    let cost = match (dx.abs(), dy.abs()) {
                        (0, 0) => continue,
                        (1, 1) => SQRT_2,
                        _ => 1.0,
                    };
                    out.push((uy * stride + ux, cost));
                }
            }
        });
    }
}

/// The knight moves of [`DiskField::new_knight`].
const KNIGHT_MOVES: [(i64, i64); 8] = [
    (2, 1),
    (2, -1),
    (-2, 1),
    (-2, -1),
    (1, 2),
    (1, -2),
    (-1, 2),
    (-1, -2),
];

/// The cost of a knight move, `sqrt(5)`.
const KNIGHT_COST: f64 = 2.236_067_977_499_79;

/// The largest ratio of the 16-connected lattice's distance to the
/// Euclidean one, `sqrt(1 + (sqrt(5) - 2)^2)` (at slope `sqrt(5) - 2`):
/// between slopes 0 and 1/2 a path of `n_k` knight moves and `dx - 2 n_k`
/// straight ones costs `dx + (sqrt(5) - 2) dy`, and
/// `(1 + a s) / sqrt(1 + s^2) <= sqrt(1 + a^2)` (Cauchy-Schwarz); between
/// 1/2 and 1 the cost `(dx - dy) sqrt(5) + (2 dy - dx) sqrt(2)` is below
/// that (checked in the tests).
///
/// ```
/// assert!((heuristics::KNIGHT_STRETCH - 1.027_486_3).abs() < 1e-7);
/// ```
pub const KNIGHT_STRETCH: f64 = 1.027_486_296_746_015_7;

/// The cell indices whose closed interval `[i, i + 1]` contains `t`.
fn candidates(t: f64) -> [Option<i64>; 2] {
    let f = t.floor();
    let i = f as i64;
    if t == f {
        [Some(i - 1), Some(i)]
    } else {
        [Some(i), None]
    }
}

/// The four corners of cell `c`.
fn corners(c: (usize, usize)) -> [(usize, usize); 4] {
    let (x, y) = c;
    [(x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1)]
}

/// The distance from grid point `u` to `p`.
fn dist(u: (usize, usize), p: [f64; 2]) -> f64 {
    euclidean([u.0 as f64, u.1 as f64], p)
}

/// Whether free cell `(x, y)` may contain a point with clearance `r` (the
/// two sound rules of the [`DiskField`] docs; `false` for blocked cells).
fn cell_usable(grid: &OccupancyGrid, x: i64, y: i64, r: f64) -> bool {
    if !grid.is_free(x, y) {
        return false;
    }
    let blocked = |dx: i64, dy: i64| !grid.is_free(x + dx, y + dy);
    if r > 0.5 && ((blocked(-1, 0) && blocked(1, 0)) || (blocked(0, -1) && blocked(0, 1))) {
        return false;
    }
    if r > 1.0 && (blocked(-1, 0) || blocked(1, 0) || blocked(0, -1) || blocked(0, 1)) {
        return false;
    }
    true
}
