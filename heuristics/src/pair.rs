//! Time lower bounds for a rigid pair of robots carrying a ladder.
//!
//! The argument is in the docs of [`pair_time_lower_bound`].

use std::f64::consts::{PI, TAU};

/// The ladder's direction, `atan2(q - p)`, in `(-pi, pi]`.
///
/// # Example
///
/// ```
/// let t = heuristics::ladder_angle([0.0, 0.0], [0.0, 2.0]);
/// assert!((t - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
pub fn ladder_angle(p: [f64; 2], q: [f64; 2]) -> f64 {
    (q[1] - p[1]).atan2(q[0] - p[0])
}

/// The smallest absolute rotation between two directions, in `[0, pi]`.
///
/// # Example
///
/// ```
/// use std::f64::consts::PI;
/// let d = heuristics::angle_between(0.9 * PI, -0.9 * PI);
/// assert!((d - 0.2 * PI).abs() < 1e-12);
/// ```
pub fn angle_between(a: f64, b: f64) -> f64 {
    let d = (b - a).rem_euclid(TAU);
    if d > PI { TAU - d } else { d }
}

/// The translation bound `max(d_p / v_p, d_q / v_q)`, where `d_p`, `d_q`
/// are lower bounds on the distances the robots must travel (Euclidean, or
/// a [`DiskField`](crate::DiskField) value) and `v_p`, `v_q > 0` their
/// maximum speeds.
///
/// # Example
///
/// ```
/// assert_eq!(heuristics::translation_time_bound(6.0, 2.0, 4.0, 1.0), 4.0);
/// ```
pub fn translation_time_bound(d_p: f64, v_p: f64, d_q: f64, v_q: f64) -> f64 {
    (d_p / v_p).max(d_q / v_q)
}

/// The rotation bound `angle_between(theta_start, theta_goal) * (l - a) /
/// (v_p + v_q)` (see [`pair_time_lower_bound`] for the argument); `0` when the
/// allowance `a` is not below `l`.
///
/// # Example
///
/// ```
/// use std::f64::consts::PI;
/// // A half turn of a 2 m ladder, each robot at 1 m/s, 0.2 m allowance.
/// let t = heuristics::rotation_time_bound(0.0, PI, 2.0, 0.2, 1.0, 1.0);
/// assert!((t - PI * 1.8 / 2.0).abs() < 1e-12);
/// ```
pub fn rotation_time_bound(
    theta_start: f64,
    theta_goal: f64,
    length: f64,
    allowance: f64,
    v_p: f64,
    v_q: f64,
) -> f64 {
    let arm = (length - allowance).max(0.0);
    angle_between(theta_start, theta_goal) * arm / (v_p + v_q)
}

/// A rigid pair's start and goal placement with its limits.
///
/// # Example
///
/// ```
/// use heuristics::{pair_time_lower_bound, PairMotion};
/// // Translate a 1 m ladder by 3 m: the slower robot (0.5 m/s) needs 6 s.
/// let m = PairMotion {
///     p_start: [0.0, 0.0], q_start: [1.0, 0.0],
///     p_goal: [3.0, 0.0], q_goal: [4.0, 0.0],
///     v_p: 1.0, v_q: 0.5, length: 1.0, allowance: 0.1,
/// };
/// assert_eq!(pair_time_lower_bound(&m, 3.0, 3.0), 6.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PairMotion {
    /// Robot P at the start.
    pub p_start: [f64; 2],
    /// Robot Q at the start.
    pub q_start: [f64; 2],
    /// Robot P at the goal.
    pub p_goal: [f64; 2],
    /// Robot Q at the goal.
    pub q_goal: [f64; 2],
    /// The maximum speed of P (`> 0`).
    pub v_p: f64,
    /// The maximum speed of Q (`> 0`).
    pub v_q: f64,
    /// The ladder length `l`.
    pub length: f64,
    /// How much `|PQ|` may fall below `l` (`>= 0`).
    pub allowance: f64,
}

/// The larger of the translation and rotation bounds, with the distances
/// `d_p`, `d_q` supplied by the caller (at least the Euclidean distances
/// from start to goal; a distance field around obstacles is tighter).
///
/// Robots `P` and `Q` move with speeds at most `v_P` and `v_Q`; the ladder
/// between them has length `l`; the "offset allowance" `a` (`0 <= a < l`) is
/// how much the distance `|PQ|` may deviate from `l` (the force sensors
/// tolerate `|PQ| >= l - a`). Two independent lower bounds on the time to
/// bring the pair from its start to its goal placement:
///
/// * **Translation**: each robot covers at least its own (lower-bounded)
///   distance `d_P`, `d_Q`, so `T >= max(d_P / v_P, d_Q / v_Q)`.
/// * **Rotation**: the ladder's direction `theta = atan2(Q - P)` changes at
///   rate `|dtheta/dt| = |(v_Q - v_P) x u| / |PQ|`, where `u` is the unit
///   vector along `PQ`: only the relative velocity perpendicular to the
///   ladder turns it. That is at most `|v_Q - v_P| / |PQ| <= (v_P + v_Q) /
///   (l - a)`, since `|PQ| >= l - a`. The ladder must turn by at least the
///   wrapped angle `|delta theta|` in `[0, pi]` between its start and goal
///   directions (any continuous turning function covers the net change
///   modulo `2 pi`), so `T >= |delta theta| (l - a) / (v_P + v_Q)`. The
///   allowance shortens the lever arm, which is what it "buys": with
///   `a = 0` the bound uses the full length `l`.
///
/// Both hold for every feasible motion, so their maximum is a lower bound
/// too ([`pair_time_lower_bound`]).
///
/// # Example
///
/// ```
/// use heuristics::{euclidean, pair_time_lower_bound, PairMotion};
/// // Swap the ends of a 1 m ladder in place: no translation bound helps
/// // much, the rotation bound does.
/// let m = PairMotion {
///     p_start: [0.0, 0.0], q_start: [1.0, 0.0],
///     p_goal: [1.0, 0.0], q_goal: [0.0, 0.0],
///     v_p: 1.0, v_q: 1.0, length: 1.0, allowance: 0.0,
/// };
/// let t = pair_time_lower_bound(&m, euclidean(m.p_start, m.p_goal), euclidean(m.q_start, m.q_goal));
/// assert!((t - std::f64::consts::PI / 2.0).abs() < 1e-12);
/// ```
pub fn pair_time_lower_bound(m: &PairMotion, d_p: f64, d_q: f64) -> f64 {
    let translation = translation_time_bound(d_p, m.v_p, d_q, m.v_q);
    let rotation = rotation_time_bound(
        ladder_angle(m.p_start, m.q_start),
        ladder_angle(m.p_goal, m.q_goal),
        m.length,
        m.allowance,
        m.v_p,
        m.v_q,
    );
    translation.max(rotation)
}
