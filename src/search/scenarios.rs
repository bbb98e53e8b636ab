//! The built-in scenarios of the search comparison (all robots radius 10).
//!
//! - `fig8`: workspace [0,600] x [0,400], square obstacle [250,350] x [150,250],
//!   ladder 100; robots start at (100,150) and (100,250), goals (500,150) and
//!   (500,250). The straight translation collides (paper Fig. 8).
//! - `fig8-rotate`: same workspace and obstacle; start (50,200) and (150,200),
//!   goals (500,150) and (500,250): a 90-degree turn and a detour.
//! - `corridor`: the L-shaped corridor of paper Sec. 4 (width 200), both
//!   robots of speed 1 on the `middle` line, for a given ladder length.

use crate::model::{Pair, PairState, Point, Robot};
use crate::scenario::corridor::{Corridor, PathChoice};
use crate::sim::Instance;
use crate::world::{Bounds, Obstacle, World};

fn fig8_world() -> World {
    let mut w = World::bounded(
        Bounds::new(Point::new(0.0, 0.0), Point::new(600.0, 400.0)).expect("bounds"),
    );
    w.obstacles.push(
        Obstacle::rectangle(Point::new(250.0, 150.0), Point::new(350.0, 250.0)).expect("square"),
    );
    w
}

/// The `fig8` scenario.
///
/// ```
/// let i = ladder::search::scenarios::fig8();
/// assert!(i.validate().is_ok());
/// ```
pub fn fig8() -> Instance {
    Instance {
        pair: Pair::default(),
        world: fig8_world(),
        start: PairState::new(Point::new(100.0, 150.0), Point::new(100.0, 250.0)),
        goal: PairState::new(Point::new(500.0, 150.0), Point::new(500.0, 250.0)),
    }
}

/// The `fig8-rotate` scenario.
///
/// ```
/// let i = ladder::search::scenarios::fig8_rotate();
/// assert!(i.validate().is_ok());
/// ```
pub fn fig8_rotate() -> Instance {
    Instance {
        pair: Pair::default(),
        world: fig8_world(),
        start: PairState::new(Point::new(50.0, 200.0), Point::new(150.0, 200.0)),
        goal: PairState::new(Point::new(500.0, 150.0), Point::new(500.0, 250.0)),
    }
}

/// The corridor with a ladder of length `ladder`, both robots of speed 1
/// starting and ending on the middle line (A in front). The right leg is
/// `ladder + 150` long (ALG3's study uses 900), so that the goal lies just
/// past the corner for both robots: the search comparison is about the
/// corner, not the straight.
///
/// ```
/// let i = ladder::search::scenarios::corridor(450.0).unwrap();
/// assert!(i.validate().is_ok());
/// ```
pub fn corridor(ladder: f64) -> Result<Instance, crate::model::ModelError> {
    Corridor {
        right_leg: ladder + 150.0,
        ..Corridor::default()
    }
    .instance(
        (Robot::default(), PathChoice::Middle),
        (Robot::default(), PathChoice::Middle),
        &Default::default(),
        ladder,
    )
}
