//! A fault model of the robots, for the fault study (`ladder bench faults`,
//! docs/faults.md): what the paper's motivation, robots that cannot know
//! each other exactly, does to each policy. Seeded and deterministic; off by
//! default, and then the simulator draws nothing and runs exactly as
//! without it.
//!
//! The paper is silent on every detail; these are our choices, each a
//! parameter of [`Faults`]:
//!
//! - **Sensing noise**: each robot, at each step, senses its offset vector
//!   and its partner's position with independent Gaussian errors of
//!   standard deviation [`Faults::offset_sigma`] and
//!   [`Faults::partner_sigma`] on each coordinate (isotropic, unbiased,
//!   white: a fresh draw every step). Its own position and goal are exact;
//!   the simulator's true state is not touched.
//! - **Actuation slip**: each robot's executed velocity (after the
//!   simulator's clamp) is scaled by `1 + e`, `e` drawn uniformly from
//!   `[-slip, slip]` for each robot and step ([`Faults::slip`]); a robot may
//!   so move up to `1 + slip` times its maximum speed.
//! - **A stalled robot**: one robot, A or B with equal probability, stops
//!   (executes a zero velocity) for [`Faults::stall_steps`] consecutive
//!   steps, from a start drawn uniformly from `0..stall_window`
//!   ([`Faults::stall_window`]). Its policy still decides every step.
//! - **A partner slower than believed**: one robot, A or B with equal
//!   probability, executes at most [`Faults::speed_ratio`] times the
//!   maximum speed that both policies believe it has (its executed
//!   velocity is clamped to that length: a motor that saturates).
//!
//! The draws of the stall and the slow robot come first, from their own
//! stream; sensing and slip have a stream per robot. Each is a ChaCha8
//! stream derived from [`Faults::seed`], so a run is a pure function of its
//! seed on any number of threads.

use crate::model::{Side, Vector};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// The faults of a run (see the module docs); [`Faults::default`] is none.
///
/// ```
/// use ladder::sim::Faults;
/// assert!(!Faults::default().is_active());
/// assert!(Faults { slip: 0.1, ..Faults::default() }.is_active());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Faults {
    /// Standard deviation of the error on each coordinate of the sensed
    /// offset vector, in length units (default: `0`).
    pub offset_sigma: f64,
    /// Standard deviation of the error on each coordinate of the observed
    /// partner position, in length units (default: `0`).
    pub partner_sigma: f64,
    /// Largest relative actuation error `|e|`: the executed velocity is
    /// scaled by `1 + e`, `e` uniform in `[-slip, slip]` (default: `0`).
    pub slip: f64,
    /// How many steps the stalled robot stops for (default: `0`, no stall).
    pub stall_steps: u64,
    /// The stall starts at a time drawn uniformly from `0..stall_window`
    /// (default: `200`, within the first half of the shortest scene of the
    /// study, Fig. 3 at L = 200, which takes about 207 steps).
    pub stall_window: u64,
    /// The slow robot's true maximum speed over the one believed, in
    /// `(0, 1]` (default: `1`, no slow robot).
    pub speed_ratio: f64,
    /// Seed of the fault streams (default: `0`).
    pub seed: u64,
}

impl Default for Faults {
    fn default() -> Self {
        Faults {
            offset_sigma: 0.0,
            partner_sigma: 0.0,
            slip: 0.0,
            stall_steps: 0,
            stall_window: 200,
            speed_ratio: 1.0,
            seed: 0,
        }
    }
}

impl Faults {
    /// Whether any fault is active.
    pub fn is_active(&self) -> bool {
        self.offset_sigma > 0.0
            || self.partner_sigma > 0.0
            || self.slip > 0.0
            || self.stall_steps > 0
            || self.speed_ratio < 1.0
    }

    /// Whether the faults are the default (none): then they are not written
    /// into a serialized configuration.
    pub fn is_none(&self) -> bool {
        *self == Faults::default()
    }

    /// Checks every field.
    ///
    /// ```
    /// use ladder::sim::Faults;
    /// assert!(Faults::default().validate().is_ok());
    /// assert!(Faults { speed_ratio: 0.0, ..Faults::default() }.validate().is_err());
    /// assert!(Faults { slip: 1.5, ..Faults::default() }.validate().is_err());
    /// ```
    pub fn validate(&self) -> Result<(), crate::model::ModelError> {
        use crate::model::{ModelError, require_non_negative};
        require_non_negative("offset_sigma", self.offset_sigma)?;
        require_non_negative("partner_sigma", self.partner_sigma)?;
        if !(0.0..1.0).contains(&self.slip) {
            return Err(ModelError::Invalid {
                field: "faults.slip".into(),
                expected: "a number in [0, 1)",
                value: self.slip,
            });
        }
        if !(self.speed_ratio > 0.0 && self.speed_ratio <= 1.0) {
            return Err(ModelError::Invalid {
                field: "faults.speed_ratio".into(),
                expected: "a number in (0, 1]",
                value: self.speed_ratio,
            });
        }
        if self.stall_steps > 0 && self.stall_window == 0 {
            return Err(ModelError::Invalid {
                field: "faults.stall_window".into(),
                expected: "an integer > 0 with a stall",
                value: 0.0,
            });
        }
        Ok(())
    }

    /// The largest factor by which an executed velocity can exceed the
    /// commanded one: `1 + slip`.
    pub fn max_actuation_factor(&self) -> f64 {
        1.0 + self.slip
    }
}

/// The faults' state during one run: the seeded draws made at the start
/// and the per-robot streams.
#[derive(Debug, Clone)]
pub(crate) struct FaultState {
    faults: Faults,
    /// The stalled robot and the times `start..start + stall_steps` of its stall.
    stall: Option<(usize, u64, u64)>,
    /// The slow robot, if any.
    slow: Option<usize>,
    sense: [ChaCha8Rng; 2],
    act: [ChaCha8Rng; 2],
}

/// A standard normal draw (Box-Muller, one of the pair).
fn normal(rng: &mut ChaCha8Rng) -> f64 {
    let u1: f64 = 1.0 - rng.random::<f64>(); // (0, 1]
    let u2: f64 = rng.random::<f64>();
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

impl FaultState {
    /// `None` when no fault is active (nothing is drawn).
    pub(crate) fn new(faults: &Faults) -> Option<FaultState> {
        if !faults.is_active() {
            return None;
        }
        let stream =
            |k: u64| ChaCha8Rng::seed_from_u64(faults.seed.wrapping_mul(8).wrapping_add(k));
        let mut setup = stream(0);
        let stall = (faults.stall_steps > 0).then(|| {
            let side = setup.random_range(0..2usize);
            let start = setup.random_range(0..faults.stall_window);
            (side, start, start.saturating_add(faults.stall_steps))
        });
        let slow = (faults.speed_ratio < 1.0).then(|| setup.random_range(0..2usize));
        Some(FaultState {
            faults: *faults,
            stall,
            slow,
            sense: [stream(1), stream(2)],
            act: [stream(3), stream(4)],
        })
    }

    /// The sensing errors of robot `side` at this step: on its offset
    /// vector and on its partner's position.
    pub(crate) fn sense(&mut self, side: Side) -> (Vector, Vector) {
        let rng = &mut self.sense[side.index()];
        let mut draw = |sigma: f64| {
            if sigma > 0.0 {
                let x = normal(rng);
                let y = normal(rng);
                Vector::new(sigma * x, sigma * y)
            } else {
                Vector::zeros()
            }
        };
        let o = draw(self.faults.offset_sigma);
        let p = draw(self.faults.partner_sigma);
        (o, p)
    }

    /// The velocity robot `i` executes at time `t` for the commanded
    /// (clamped) `v`, whose believed maximum speed is `vmax`.
    pub(crate) fn actuate(&mut self, i: usize, t: u64, mut v: Vector, vmax: f64) -> Vector {
        if self.faults.slip > 0.0 {
            let e = self.act[i].random_range(-self.faults.slip..=self.faults.slip);
            v *= 1.0 + e;
        }
        if let Some((side, start, end)) = self.stall
            && side == i
            && (start..end).contains(&t)
        {
            v = Vector::zeros();
        }
        if self.slow == Some(i) {
            let cap = self.faults.speed_ratio * vmax;
            if v.norm() > cap {
                v *= cap / v.norm();
            }
        }
        v
    }
}
