//! Point-to-point distances in the plane.

use std::f64::consts::SQRT_2;

/// The straight-line distance `|a - b|`: a lower bound on the length of any
/// path from `a` to `b`.
///
/// # Example
///
/// ```
/// assert_eq!(heuristics::euclidean([0.0, 0.0], [3.0, 4.0]), 5.0);
/// ```
pub fn euclidean(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// The octile distance `max + (sqrt(2) - 1) * min` of the coordinate
/// differences: the exact cost on an empty 8-connected grid with straight
/// cost 1 and diagonal cost sqrt(2), so a lower bound on any such grid.
///
/// # Example
///
/// ```
/// let d = heuristics::octile([0.0, 0.0], [3.0, 1.0]);
/// assert!((d - (2.0 + 2f64.sqrt())).abs() < 1e-12);
/// ```
pub fn octile(a: [f64; 2], b: [f64; 2]) -> f64 {
    let dx = (a[0] - b[0]).abs();
    let dy = (a[1] - b[1]).abs();
    dx.max(dy) + (SQRT_2 - 1.0) * dx.min(dy)
}

/// The Manhattan distance `|dx| + |dy|`: the exact cost on an empty
/// 4-connected grid (a lower bound there; *not* admissible with diagonal
/// moves).
///
/// # Example
///
/// ```
/// assert_eq!(heuristics::manhattan([1.0, 1.0], [4.0, -1.0]), 5.0);
/// ```
pub fn manhattan(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).abs() + (a[1] - b[1]).abs()
}

/// The largest ratio of [`octile`] to [`euclidean`], `sqrt(4 - 2 sqrt(2))`
/// (about 1.0824), reached at 22.5 degrees: `octile <= OCTILE_STRETCH *
/// euclidean` for every pair of points (Cauchy-Schwarz on
/// `dx + (sqrt(2) - 1) dy` with `dx >= dy >= 0`).
///
/// # Example
///
/// ```
/// use heuristics::{euclidean, octile, OCTILE_STRETCH};
/// let (a, b) = ([0.0, 0.0], [1.0, 2f64.sqrt() - 1.0]);
/// assert!((octile(a, b) / euclidean(a, b) - OCTILE_STRETCH).abs() < 1e-12);
/// ```
pub const OCTILE_STRETCH: f64 = 1.082_392_200_292_393_9;
