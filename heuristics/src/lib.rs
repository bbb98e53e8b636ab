//! Admissible estimates for motion planning in 2-D workspaces, free of any
//! search framework and of geometry libraries: plain `f64` and `[f64; 2]`.
//!
//! * point-to-point distances: [`euclidean`], [`octile`], [`manhattan`];
//! * an [`OccupancyGrid`] and its exact [`DistanceField`] (Dijkstra from a
//!   goal, 4- or 8-connected without corner cutting, the Moving AI rules);
//! * a [`DiskField`]: a lower bound on the continuous shortest path of a
//!   disk's centre among the grid's blocked cells, with its proof;
//! * a [`ClassField`]: for a goal among convex polygons, the shortest path
//!   of every homotopy class ([`Punctures`], [`Word`]) from any point, and
//!   [`coupled_min_max`] for points whose paths are tied to one class;
//! * the exact Euclidean [`distance_transform`] of a binary grid, linear in
//!   its size (Felzenszwalb and Huttenlocher 2012), for clearance maps;
//! * time lower bounds for a rigid pair of robots carrying a ladder:
//!   [`translation_time_bound`], [`rotation_time_bound`] and their maximum
//!   [`pair_time_lower_bound`];
//! * the one Dijkstra every field of the workspace runs, [`dijkstra`], over
//!   an [`OrderedFloat`](ordered_float::OrderedFloat)-keyed [`MinQueue`].
//!
//! The crate does not depend on `planners`: a field becomes a planner
//! heuristic with a one-line closure (`|s: &Cell| field.get(s.x, s.y)`),
//! and geometry users need not build the search framework.
//!
//! # Example
//!
//! ```
//! use heuristics::{octile, Connectivity, DistanceField, OccupancyGrid};
//!
//! let grid = OccupancyGrid::from_rows(&[
//!     ".....",
//!     ".###.",
//!     ".....",
//! ]).unwrap();
//! let exact = DistanceField::new(&grid, (2, 2), Connectivity::Eight);
//! // Octile distance is admissible: never above the exact cost.
//! for (x, y) in [(0, 0), (2, 0), (4, 1)] {
//!     let h = octile([x as f64, y as f64], [2.0, 2.0]);
//!     assert!(h <= exact.get(x, y) + 1e-12);
//! }
//! // Around the wall without cutting its corners: six straight moves.
//! assert_eq!(exact.get(2, 0), 6.0);
//! ```

#![forbid(missing_docs)]

mod disk;
mod distance;
mod edt;
mod field;
mod grid;
mod homotopy;
mod pair;
mod queue;

pub use disk::{DiskField, KNIGHT_STRETCH};
pub use distance::{OCTILE_STRETCH, euclidean, manhattan, octile};
pub use edt::{distance_transform, distance_transform_scaled};
pub use field::DistanceField;
pub use grid::{Connectivity, OccupancyGrid};
pub use homotopy::{
    ClassBounds, ClassError, ClassField, ClassKey, ClassParams, CoupledPart, Letter, Punctures,
    Word, convex_hull, coupled_min_max, erode, inscribed_disk_sum,
};
pub use pair::{
    PairMotion, angle_between, ladder_angle, pair_time_lower_bound, rotation_time_bound,
    translation_time_bound,
};
pub use queue::{MinQueue, dijkstra};
