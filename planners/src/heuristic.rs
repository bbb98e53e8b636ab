//! Heuristic estimates of the cost to the goal, and combinators.

/// An estimate of the cost from a state to the goal.
///
/// Implemented for every closure `Fn(&S) -> f64`. Admissible heuristics
/// (never above the true cost) make A* optimal and keep the learned values of
/// LRTA*, LSS-LRTA* and RTAA* admissible. An estimate of `f64::INFINITY`
/// means "no goal is reachable from here".
///
/// # Example
///
/// ```
/// use planners::Heuristic;
/// let h = |s: &i64| (5 - s).abs() as f64;
/// assert_eq!(h.estimate(&2), 3.0);
/// ```
pub trait Heuristic<S: ?Sized> {
    /// The estimated cost from `s` to the goal (`>= 0`).
    fn estimate(&self, s: &S) -> f64;
}

impl<S: ?Sized, F: Fn(&S) -> f64> Heuristic<S> for F {
    fn estimate(&self, s: &S) -> f64 {
        self(s)
    }
}

/// The heuristic that always answers `0` (turns A* into Dijkstra's algorithm).
///
/// # Example
///
/// ```
/// use planners::{Heuristic, Zero};
/// assert_eq!(Heuristic::<i32>::estimate(&Zero, &7), 0.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Zero;

impl<S: ?Sized> Heuristic<S> for Zero {
    fn estimate(&self, _s: &S) -> f64 {
        0.0
    }
}

/// The larger of two heuristics (admissible if both are).
///
/// # Example
///
/// ```
/// use planners::{Heuristic, Max};
/// let h = Max(|s: &f64| *s, |s: &f64| 2.0 * s);
/// assert_eq!(h.estimate(&3.0), 6.0);
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct Max<A, B>(pub A, pub B);

impl<S: ?Sized, A: Heuristic<S>, B: Heuristic<S>> Heuristic<S> for Max<A, B> {
    fn estimate(&self, s: &S) -> f64 {
        self.0.estimate(s).max(self.1.estimate(s))
    }
}

/// A heuristic multiplied by a constant weight (`weight > 1` is inadmissible in
/// general, but a `weight`-suboptimal A* results).
///
/// # Example
///
/// ```
/// use planners::{Heuristic, Weighted};
/// let h = Weighted { heuristic: |s: &f64| *s, weight: 1.5 };
/// assert_eq!(h.estimate(&2.0), 3.0);
/// ```
#[derive(Clone, Copy, Debug, Default)]
pub struct Weighted<H> {
    /// The heuristic that is scaled.
    pub heuristic: H,
    /// The factor applied to every estimate.
    pub weight: f64,
}

impl<S: ?Sized, H: Heuristic<S>> Heuristic<S> for Weighted<H> {
    fn estimate(&self, s: &S) -> f64 {
        self.weight * self.heuristic.estimate(s)
    }
}
