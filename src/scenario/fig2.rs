//! The paper's instance generators.
//!
//! # The instances of Fig. 2 (paper Sec. 3)
//!
//! The paper's labels contradict its numbers: its finish times (205, 201,
//! 404, 401) are reproduced when the robot of speed 1 drives the straight
//! path of length L (called L_B in the paper) and its partner has speed k.
//! So robot A (the paper's v_A = 1) starts at (0, 0) with goal (L, 0), and
//! robot B (speed k) starts at A + l (cos a, sin a) with goal
//! (L, 0) + l (-cos a, sin a). The ladder makes angle a with the straight path
//! at the start and beta = 180 - a at the goal, so it must turn by
//! delta = 180 - 2a degrees. See `docs/reproduction.md`.

use crate::model::{ModelError, Pair, PairState, Point};
use crate::sim::Instance;
use crate::world::World;
use serde::{Deserialize, Serialize};

/// An obstacle-free instance of Fig. 2.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fig2 {
    /// Angle alpha between the ladder and the straight path at the start, in
    /// degrees, in `[0, 180]` (so that beta = 180 - alpha lies in the paper's
    /// range `[-180, 180]`).
    pub alpha_deg: f64,
    /// Length L of robot A's straight path (the paper's L_B).
    pub length: f64,
    /// Speed ratio k = v_B / v_A, with v_A = 1.
    pub k: f64,
    /// Ladder length l (paper: 100).
    pub ladder: f64,
}

impl Fig2 {
    /// The instance with the paper's ladder length 100.
    ///
    /// ```
    /// use ladder::scenario::Fig2;
    /// let f = Fig2::paper(30.0, 200.0, 3.0);
    /// assert_eq!(f.ladder, 100.0);
    /// ```
    pub fn paper(alpha_deg: f64, length: f64, k: f64) -> Fig2 {
        Fig2 {
            alpha_deg,
            length,
            k,
            ladder: 100.0,
        }
    }

    /// Checks the parameters: alpha finite and in `[0, 180]`, L finite and >= 0, k and l finite and > 0.
    ///
    /// ```
    /// use ladder::scenario::Fig2;
    /// assert!(Fig2::paper(200.0, 200.0, 1.0).validate().is_err());
    /// assert!(Fig2::paper(30.0, 200.0, -1.0).validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), ModelError> {
        let a = crate::model::require_finite("alpha", self.alpha_deg)?;
        if !(0.0..=180.0).contains(&a) {
            return Err(ModelError::Invalid {
                field: "alpha".into(),
                expected: "degrees in [0, 180]",
                value: a,
            });
        }
        crate::model::require_non_negative("L", self.length)?;
        crate::model::require_positive("k", self.k)?;
        crate::model::require_positive("ladder", self.ladder)?;
        Ok(())
    }

    /// The start and goal states.
    ///
    /// ```
    /// use ladder::scenario::Fig2;
    /// let (s, g) = Fig2::paper(90.0, 200.0, 1.0).states();
    /// assert!((s.pos[1].y - 100.0).abs() < 1e-12 && (g.pos[1].x - 200.0).abs() < 1e-12);
    /// ```
    pub fn states(&self) -> (PairState, PairState) {
        let a = self.alpha_deg.to_radians();
        let (sin, cos) = a.sin_cos();
        let l = self.ladder;
        let start = PairState::new(Point::new(0.0, 0.0), Point::new(l * cos, l * sin));
        let goal = PairState::new(
            Point::new(self.length, 0.0),
            Point::new(self.length - l * cos, l * sin),
        );
        (start, goal)
    }

    /// The full instance: robots of radius 10 with speeds 1 and k, free workspace.
    ///
    /// ```
    /// use ladder::scenario::Fig2;
    /// let i = Fig2::paper(30.0, 200.0, 3.0).instance().unwrap();
    /// assert_eq!(i.pair.robots[1].max_speed, 3.0);
    /// ```
    pub fn instance(&self) -> Result<Instance, ModelError> {
        self.validate()?;
        let (start, goal) = self.states();
        Ok(Instance {
            pair: Pair::new(1.0, self.k, self.ladder)?,
            world: World::free(),
            start,
            goal,
        })
    }

    /// Path lengths L_A and L_B of the two robots (straight lines start to goal).
    ///
    /// ```
    /// use ladder::scenario::Fig2;
    /// let [la, lb] = Fig2::paper(60.0, 200.0, 1.0).path_lengths();
    /// assert!((la - 200.0).abs() < 1e-12 && (lb - 100.0).abs() < 1e-9);
    /// ```
    pub fn path_lengths(&self) -> [f64; 2] {
        let (s, g) = self.states();
        [(g.pos[0] - s.pos[0]).norm(), (g.pos[1] - s.pos[1]).norm()]
    }

    /// The lower bound max(L_A / v_A, L_B / v_B) on the finish time.
    ///
    /// ```
    /// use ladder::scenario::Fig2;
    /// assert!((Fig2::paper(30.0, 200.0, 1.0).lower_bound() - 200.0).abs() < 1e-9);
    /// ```
    pub fn lower_bound(&self) -> f64 {
        let [la, lb] = self.path_lengths();
        (la / 1.0).max(lb / self.k)
    }

    /// Whether the lower bound is the exact optimum: by Chen, Suzuki and
    /// Yamashita (1997, paper ref. \[5\]) it is when tan(alpha/2) >= exp(-L/l)
    /// for these instances.
    ///
    /// ```
    /// use ladder::scenario::Fig2;
    /// assert!(Fig2::paper(90.0, 200.0, 1.0).bound_is_exact());
    /// assert!(!Fig2::paper(0.0, 200.0, 1.0).bound_is_exact());
    /// ```
    pub fn bound_is_exact(&self) -> bool {
        (self.alpha_deg.to_radians() / 2.0).tan() >= (-self.length / self.ladder).exp()
    }
}
