//! `ladder validate`: replays a saved trace under the rules of a simulated
//! run, so that a motion planned outside `ladder` (for instance by OMPL, see
//! `peers/ompl/`) is judged exactly as a simulated run is: by the harness's
//! independent check [`check_run`] (its own geometry, exact to `1e-9`), the
//! one copy of the rules that also re-checks every success in
//! [`crate::bench::run::run_policies`].
//!
//! A trace (format in [`crate::output::trace`]) is valid when, in order:
//!
//! 1. its times are `0, 1, 2, ...` and its first state is the instance's
//!    start (to within [`ValidateParams::slack`]);
//! 2. in every unit step each robot moves at most its maximum speed (to
//!    within [`ValidateParams::slack`], for the rounding of coordinates, and
//!    the simulator's clamp of `max_speed (1 + 1e-12)`);
//! 3. the offset never exceeds the smaller robot radius (to within `1e-9`);
//! 4. no step collides: each robot's disk (an exact capsule against each
//!    convex obstacle) and the ladder's sweep (an adaptive bisection with a
//!    proven bound on its motion) stay out of the obstacles and inside the
//!    bounds, to within `1e-9` ([`CheckRunParams`]), however thin the wall;
//!    if [`ValidateParams::substeps`] is set, also by the simulator's own
//!    swept test ([`crate::world::World::check_step`]) with that many
//!    sub-steps, a cross-check of the simulator's geometry;
//! 5. it ends at its first finish: both robots within
//!    [`ValidateParams::finish_tolerance`] of their goals, or both in the
//!    finish region. A trace that goes on after it is invalid (the simulator
//!    stops there), and so is one that never gets there.
//!
//! The velocity and offset columns of the file are not trusted: speeds and
//! offsets are recomputed from the positions. The verdict also carries the
//! bounds a harness record holds ([`crate::bench::bounds`]), so that a
//! record can be written for the trace.
//!
//! ```
//! use ladder::model::{PairState, Point, Vector};
//! use ladder::sim::{Trace, TraceStep};
//! use ladder::output::validate::{validate, ValidateParams, ViolationKind};
//! let mut inst = ladder::scenario::file::named("fig8").unwrap().instance;
//! inst.goal = PairState::new(Point::new(102.0, 150.0), Point::new(102.0, 250.0));
//! let step = |t: u64, x: f64| TraceStep {
//!     t,
//!     pos: [Point::new(x, 150.0), Point::new(x, 250.0)],
//!     vel: [Vector::zeros(); 2],
//!     offset: 0.0,
//! };
//! let good = Trace { steps: vec![step(0, 100.0), step(1, 101.0), step(2, 102.0)] };
//! let v = validate(&inst, &good, &ValidateParams::default());
//! assert!(v.valid && v.finish_time == Some(2));
//! let fast = Trace { steps: vec![step(0, 100.0), step(1, 102.0)] };
//! let v = validate(&inst, &fast, &ValidateParams::default());
//! assert_eq!(v.violation.unwrap().kind, ViolationKind::Speed);
//! ```

use crate::model::{PairState, Point, Side, Vector};
use crate::sim::{Instance, SimConfig, Trace};
use crate::world::{Bounds, World};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Parameters of the replay.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ValidateParams {
    /// Absolute slack, in length units, allowed on each step's displacement
    /// over the robot's maximum speed and on the first state's distance from
    /// the start: coordinates near 1000 are exact only to about `1e-13`, so
    /// a step at full speed may measure a hair longer than it was meant to
    /// (default: `1e-9`).
    pub slack: f64,
    /// A robot within this distance of its goal has arrived (default: `0.1`,
    /// the simulator's [`SimConfig::finish_tolerance`]).
    pub finish_tolerance: f64,
    /// The run also finishes when both robot centres are in this region
    /// (default: `None`; `ladder validate --scenario` takes the scenario's).
    pub finish_region: Option<Bounds>,
    /// If set, every step is also checked by the simulator's own swept test
    /// ([`crate::world::World::check_step`]) with this many sub-steps, a
    /// cross-check beside the exact one (default: `None`).
    pub substeps: Option<u32>,
}

impl Default for ValidateParams {
    fn default() -> Self {
        ValidateParams {
            slack: 1e-9,
            finish_tolerance: SimConfig::default().finish_tolerance,
            finish_region: None,
            substeps: None,
        }
    }
}

/// What a trace breaks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ViolationKind {
    /// The times are not 0, 1, 2, ...
    Time,
    /// The first state is not the instance's start.
    Start,
    /// A robot moved farther than its maximum speed in one step.
    Speed,
    /// A robot or the ladder touched an obstacle or left the bounds.
    Collision,
    /// The offset exceeded the robot radius.
    Offset,
    /// The trace goes on after the pair has finished.
    AfterFinish,
    /// The trace ends before the pair has finished.
    NotAtGoal,
}

/// The first rule a trace breaks.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Violation {
    /// The time of the offending state (the end of the offending step).
    pub t: u64,
    /// Which rule.
    pub kind: ViolationKind,
    /// What happened, in words.
    pub message: String,
}

/// The verdict on a trace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Verdict {
    /// Whether every rule holds.
    pub valid: bool,
    /// The last time of the trace: the number of unit steps.
    pub steps: u64,
    /// The first time at which the pair has finished (`None` if it never does).
    pub finish_time: Option<u64>,
    /// The largest offset of any state replayed.
    pub max_offset: f64,
    /// Per robot (A first), the largest displacement of one step over the
    /// robot's maximum speed (at most 1 in a valid trace, up to the slack).
    pub max_speed_ratio: [f64; 2],
    /// The straight-line bound max(|g_i - s_i| / v_i) ([`crate::bench::bounds`]).
    pub lower_bound: Option<f64>,
    /// The workspace-aware pair bound ([`crate::bench::bounds`]).
    pub pair_bound: Option<f64>,
    /// Finish time over the pair bound, for a valid trace.
    pub ratio: Option<f64>,
    /// The first rule broken (`None` for a valid trace).
    pub violation: Option<Violation>,
}

/// Replays `trace` on `instance` (see the module docs for the rules). The
/// instance is assumed valid ([`Instance::validate`]); the replay stops at
/// the first violation.
pub fn validate(instance: &Instance, trace: &Trace, params: &ValidateParams) -> Verdict {
    let pair = &instance.pair;
    let l = pair.ladder_length;
    let sim = SimConfig {
        finish_tolerance: params.finish_tolerance,
        finish_region: params.finish_region,
        ..SimConfig::default()
    };
    let (lower_bound, pair_bound) = crate::bench::bounds(instance, &sim);
    let finer: Option<World> = params.substeps.map(|n| {
        let mut w = instance.world.clone();
        w.check.substeps = n.max(1);
        w
    });
    let mut verdict = Verdict {
        valid: false,
        steps: trace.steps.last().map_or(0, |s| s.t),
        finish_time: None,
        max_offset: 0.0,
        max_speed_ratio: [0.0; 2],
        lower_bound,
        pair_bound,
        ratio: None,
        violation: None,
    };
    let last_t = verdict.steps;
    let fail = |verdict: &mut Verdict, t: u64, kind: ViolationKind, message: String| {
        verdict.violation = Some(Violation { t, kind, message });
    };
    let Some(first) = trace.steps.first() else {
        fail(
            &mut verdict,
            0,
            ViolationKind::Time,
            "the trace has no state".into(),
        );
        return verdict;
    };
    let state = |k: usize| PairState {
        pos: trace.steps[k].pos,
    };
    for (k, s) in trace.steps.iter().enumerate() {
        if s.t != k as u64 {
            fail(
                &mut verdict,
                s.t,
                ViolationKind::Time,
                format!("state {k} of the trace has t = {}, expected t = {k}", s.t),
            );
            return verdict;
        }
    }
    let exact_params = CheckRunParams {
        slack: params.slack,
        ..CheckRunParams::default()
    };
    let check = ExactCheck::new(instance, &sim, &exact_params);
    if let Err(v) = check.start(&PairState { pos: first.pos }) {
        verdict.violation = Some(v);
        return verdict;
    }
    for k in 0..trace.steps.len() {
        let t = k as u64;
        let s = state(k);
        let prev = if k == 0 { s } else { state(k - 1) };
        for i in 0..2 {
            let d = (s.pos[i] - prev.pos[i]).norm();
            verdict.max_speed_ratio[i] =
                verdict.max_speed_ratio[i].max(d / pair.robots[i].max_speed);
        }
        verdict.max_offset = verdict.max_offset.max(s.offset(l));
        if let Err(v) = check.step(t, &prev, &s) {
            verdict.violation = Some(v);
            return verdict;
        }
        if k > 0
            && let Some(c) = finer.as_ref().and_then(|w| w.check_step(pair, &prev, &s))
        {
            fail(
                &mut verdict,
                t,
                ViolationKind::Collision,
                format!(
                    "in the step from t = {} to t = {t} (the simulator's swept test, {} sub-steps): {c}",
                    t - 1,
                    params.substeps.unwrap_or(1)
                ),
            );
            return verdict;
        }
        if check.arrived(&s) {
            verdict.finish_time = Some(t);
            if k + 1 < trace.steps.len() {
                fail(
                    &mut verdict,
                    t,
                    ViolationKind::AfterFinish,
                    format!(
                        "the pair has finished at t = {t}, but the trace goes on to t = {last_t} (the simulator stops at the finish)"
                    ),
                );
                return verdict;
            }
        }
    }
    if verdict.finish_time.is_none() {
        let last = state(trace.steps.len() - 1);
        let d = [0, 1].map(|i| (instance.goal.pos[i] - last.pos[i]).norm());
        fail(
            &mut verdict,
            last_t,
            ViolationKind::NotAtGoal,
            format!(
                "the trace ends with robot A {} and robot B {} from their goals (tolerance {}){}",
                d[0],
                d[1],
                params.finish_tolerance,
                if params.finish_region.is_some() {
                    ", outside the finish region"
                } else {
                    ""
                }
            ),
        );
        return verdict;
    }
    verdict.valid = true;
    verdict.ratio = match (verdict.finish_time, pair_bound) {
        (Some(t), Some(b)) if b > 0.0 => Some(t as f64 / b),
        _ => None,
    };
    verdict
}

/// Arguments of `ladder validate`.
#[derive(Debug, Clone)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
pub struct ValidateArgs {
    /// A trace in the format of `ladder run --trace` (its header holds the instance).
    #[cfg_attr(feature = "cli", arg(value_name = "TRACE"))]
    pub trace: PathBuf,
    /// The scenario the trace claims to solve (a file or a built-in name):
    /// its instance must equal the trace's, and its finish region, if any, counts.
    #[cfg_attr(feature = "cli", arg(long, value_name = "SCENARIO"))]
    pub scenario: Option<String>,
    /// Also check every step by the simulator's own swept test with this
    /// many sub-steps (a cross-check; the verdict's collision rule is the
    /// harness's exact check either way).
    #[cfg_attr(
        feature = "cli",
        arg(long, value_name = "N", allow_negative_numbers = true)
    )]
    pub substeps: Option<u32>,
    /// Slack in length units on each step's displacement over the maximum speed.
    #[cfg_attr(
        feature = "cli",
        arg(long, default_value_t = ValidateParams::default().slack, allow_negative_numbers = true)
    )]
    pub slack: f64,
    /// Print the verdict as JSON.
    #[cfg_attr(feature = "cli", arg(long))]
    pub json: bool,
}

/// Bad input to `ladder validate`.
#[derive(Debug, thiserror::Error)]
pub enum ValidateError {
    /// The trace does not parse, or the scenario does not load.
    #[error(transparent)]
    File(#[from] crate::error::FileError),
    /// A flag or the trace's instance is not acceptable.
    #[error("{0}")]
    Input(String),
}

/// The outcome of `ladder validate`: the verdict, and the trace's header.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ValidateReport {
    /// The trace file.
    pub file: PathBuf,
    /// The scenario named in the trace's header.
    pub scenario: String,
    /// The policies named in the trace's header.
    pub policies: String,
    /// The verdict.
    #[serde(flatten)]
    pub verdict: Verdict,
}

impl ValidateArgs {
    /// Loads the trace (and the scenario) and replays it.
    pub fn execute(&self) -> Result<ValidateReport, ValidateError> {
        if !(self.slack.is_finite() && self.slack >= 0.0) {
            return Err(ValidateError::Input(format!(
                "--slack: expected a finite number >= 0, got {}",
                self.slack
            )));
        }
        if self.substeps == Some(0) {
            return Err(ValidateError::Input(
                "--substeps: expected an integer > 0, got 0".into(),
            ));
        }
        let saved = crate::output::trace::SavedRun::load(&self.trace)?;
        saved.instance.validate().map_err(|e| {
            ValidateError::Input(format!(
                "{}: the instance in the header is not a valid problem: {e}",
                self.trace.display()
            ))
        })?;
        let mut params = ValidateParams {
            slack: self.slack,
            substeps: self.substeps,
            ..ValidateParams::default()
        };
        if let Some(name) = &self.scenario {
            let scn = crate::scenario::file::resolve(name)?;
            if scn.instance != saved.instance {
                return Err(ValidateError::Input(format!(
                    "--scenario {name}: the trace's instance ({}) is not this scenario's",
                    self.trace.display()
                )));
            }
            params.finish_region = scn.finish_region;
        }
        let verdict = validate(&saved.instance, &saved.trace, &params);
        Ok(ValidateReport {
            file: self.trace.clone(),
            scenario: saved.scenario,
            policies: saved.policies,
            verdict,
        })
    }
}

impl std::fmt::Display for ValidateReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = &self.verdict;
        writeln!(f, "trace: {}", self.file.display())?;
        writeln!(f, "scenario: {}", self.scenario)?;
        writeln!(f, "policies: {}", self.policies)?;
        match &v.violation {
            None => writeln!(
                f,
                "valid: finished at t = {}",
                v.finish_time.unwrap_or(v.steps)
            )?,
            Some(x) => writeln!(
                f,
                "invalid: t = {}: {}: {}",
                x.t,
                serde_json::to_value(x.kind)
                    .ok()
                    .and_then(|k| k.as_str().map(str::to_string))
                    .unwrap_or_default(),
                x.message
            )?,
        }
        write!(
            f,
            "steps: {}, max offset: {:.3}, largest step / max speed: A {:.6}, B {:.6}",
            v.steps, v.max_offset, v.max_speed_ratio[0], v.max_speed_ratio[1]
        )?;
        if let Some(b) = v.pair_bound {
            write!(f, ", pair bound: {b:.3}")?;
        }
        if let Some(r) = v.ratio {
            write!(f, ", finish time / bound: {r:.4}")?;
        }
        writeln!(f)
    }
}

/// Parameters of [`check_run`], the harness's independent check.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CheckRunParams {
    /// Geometric tolerance in length units: a disk or the ladder may go at
    /// most about twice this far into an obstacle or out of the bounds,
    /// and the offset this far over the radius, before the check calls it
    /// a violation, so that the rounding of coordinates near 1000 (about
    /// `1e-13`) never makes a valid run invalid (default: `1e-9`).
    pub tolerance: f64,
    /// Absolute slack on each step's displacement over the largest the
    /// simulator can execute (default: `1e-9`, as [`ValidateParams::slack`]).
    pub slack: f64,
    /// The deepest bisection of one step for the ladder's sweep; the
    /// bisection stops earlier, as soon as nothing can move by more than
    /// [`CheckRunParams::tolerance`] within a piece (default: `60`).
    pub max_depth: u32,
}

impl Default for CheckRunParams {
    fn default() -> Self {
        CheckRunParams {
            tolerance: 1e-9,
            slack: 1e-9,
            max_depth: 60,
        }
    }
}

/// A convex obstacle as the check sees it: its vertices (counter-clockwise)
/// and their bounding box.
struct Poly {
    v: Vec<Point>,
    lo: Point,
    hi: Point,
}

fn cross(a: Vector, b: Vector) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Distance from `p` to the segment `a b`.
fn point_segment(p: Point, a: Point, b: Point) -> f64 {
    let ab = b - a;
    let len2 = ab.norm_squared();
    let s = if len2 > 0.0 {
        ((p - a).dot(&ab) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - (a + ab * s)).norm()
}

/// Whether the closed segments `a b` and `c d` meet (orientation tests,
/// collinear overlaps included).
fn segments_meet(a: Point, b: Point, c: Point, d: Point) -> bool {
    let o = |p: Point, q: Point, r: Point| cross(q - p, r - p);
    let on = |p: Point, q: Point, r: Point| {
        r.x >= p.x.min(q.x) && r.x <= p.x.max(q.x) && r.y >= p.y.min(q.y) && r.y <= p.y.max(q.y)
    };
    let (d1, d2, d3, d4) = (o(c, d, a), o(c, d, b), o(a, b, c), o(a, b, d));
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return true;
    }
    (d1 == 0.0 && on(c, d, a))
        || (d2 == 0.0 && on(c, d, b))
        || (d3 == 0.0 && on(a, b, c))
        || (d4 == 0.0 && on(a, b, d))
}

impl Poly {
    fn edges(&self) -> impl Iterator<Item = (Point, Point)> + '_ {
        let n = self.v.len();
        (0..n).map(move |i| (self.v[i], self.v[(i + 1) % n]))
    }

    /// How deep `p` lies inside: the least distance to an edge's line,
    /// positive inside, negative outside (in front of some edge).
    fn depth(&self, p: Point) -> f64 {
        self.edges()
            .map(|(a, b)| {
                let e = b - a;
                cross(e, p - a) / e.norm()
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// Signed clearance of the segment `a b` from the polygon: its distance
    /// when they are apart, minus its deepest point's depth when they meet.
    fn segment_clearance(&self, a: Point, b: Point) -> f64 {
        let meets = self.depth(a) >= 0.0
            || self.depth(b) >= 0.0
            || self.edges().any(|(c, d)| segments_meet(a, b, c, d));
        if !meets {
            return self
                .edges()
                .map(|(c, d)| {
                    point_segment(a, c, d)
                        .min(point_segment(b, c, d))
                        .min(point_segment(c, a, b))
                        .min(point_segment(d, a, b))
                })
                .fold(f64::INFINITY, f64::min);
        }
        // The depth along the segment is concave (a minimum of linear
        // functions): a ternary search finds its maximum.
        let at = |s: f64| self.depth(a + (b - a) * s);
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for _ in 0..100 {
            let m1 = lo + (hi - lo) / 3.0;
            let m2 = hi - (hi - lo) / 3.0;
            if at(m1) < at(m2) {
                lo = m1;
            } else {
                hi = m2;
            }
        }
        -at(0.0).max(at(1.0)).max(at((lo + hi) / 2.0)).max(0.0)
    }

    fn near(&self, lo: Point, hi: Point) -> bool {
        self.lo.x <= hi.x && lo.x <= self.hi.x && self.lo.y <= hi.y && lo.y <= self.hi.y
    }
}

/// The ladder's ends for the robot centres `a`, `b` (centred between them,
/// on their line), computed here rather than by [`PairState::ladder_ends`].
fn ends(a: Point, b: Point, l: f64) -> [Point; 2] {
    let d = b - a;
    let n = d.norm();
    let u = if n > 0.0 {
        d / n
    } else {
        Vector::new(1.0, 0.0)
    };
    let mid = Point::new((a.x + b.x) / 2.0, (a.y + b.y) / 2.0);
    [mid - u * (l / 2.0), mid + u * (l / 2.0)]
}

/// The largest distance any point of the ladder can move from where it is
/// at `t0` during `[t0, t1]` of a step from `from` to `to` (robots on
/// straight lines): the midpoint moves on a line, and the ladder's
/// direction `B - A` moves on a line too, so it turns monotonically; a
/// point at distance at most `l / 2` from the midpoint moves at most the
/// midpoint's displacement plus `l / 2` times the angle turned.
fn ladder_motion(from: &PairState, to: &PairState, l: f64, t0: f64, t1: f64) -> f64 {
    let at = |t: f64| [0, 1].map(|i| from.pos[i] + (to.pos[i] - from.pos[i]) * t);
    let (p, q) = (at(t0), at(t1));
    let mid = |s: [Point; 2]| (s[0].coords + s[1].coords) / 2.0;
    let (d0, d1) = (p[1] - p[0], q[1] - q[0]);
    let angle = cross(d0, d1).abs().atan2(d0.dot(&d1));
    (mid(q) - mid(p)).norm() + l / 2.0 * angle
}

/// Bisects `[t0, t1]` until the clearance at each piece's start exceeds how
/// far the ladder can move within it (clear), or a sampled clearance is
/// below `-tolerance` (the time of that sample: a violation).
#[allow(clippy::too_many_arguments)]
fn sweep_ladder(
    clearance: &dyn Fn(f64) -> f64,
    from: &PairState,
    to: &PairState,
    l: f64,
    t0: f64,
    t1: f64,
    depth: u32,
    params: &CheckRunParams,
) -> Option<f64> {
    let c = clearance(t0);
    if c < -params.tolerance {
        return Some(t0);
    }
    let m = ladder_motion(from, to, l, t0, t1);
    if c + params.tolerance >= m || m <= params.tolerance || depth == 0 {
        return None;
    }
    let mid = (t0 + t1) / 2.0;
    sweep_ladder(clearance, from, to, l, t0, mid, depth - 1, params)
        .or_else(|| sweep_ladder(clearance, from, to, l, mid, t1, depth - 1, params))
}

/// The largest displacement of robot `i` in one step that the simulator
/// can execute under `sim`: the maximum speed with the clamp's slack,
/// scaled by the largest actuation factor of the faults, plus the radius of
/// the velocity noise.
fn max_step(instance: &Instance, sim: &SimConfig, i: usize) -> f64 {
    let vmax = instance.pair.robots[i].max_speed;
    vmax * (1.0 + crate::policy::CLAMP_SLACK) * sim.max_actuation_factor()
        + sim.perturbation.velocity_noise
}

/// The harness's independent check of a run that the simulator reports as
/// reached at `finish_time`: `bench::run::run_policies` calls it on every
/// such run and records a disagreement as [`crate::sim::Outcome::Invalid`].
///
/// It shares no geometry with the simulator ([`World::check_step`] and its
/// sub-steps are not used): from the positions of `trace` alone it checks
/// that the times are `0..=finish_time` and the first state is the start;
/// that each robot moves at most what the simulator can execute in a step
/// (`max_speed (1 + 1e-12)`, times the largest slip factor of
/// [`SimConfig::faults`], plus the velocity noise's radius); that the
/// offset never exceeds the smaller radius; that no robot disk (an exact
/// capsule against each convex obstacle) nor the ladder touches an obstacle
/// or leaves the bounds, the ladder's sweep by an adaptive bisection of each
/// step with a proven bound on its motion ([`CheckRunParams`]: exact to
/// within the tolerance, however thin the wall); and that the pair arrives
/// (goal tolerance or finish region) first at the last state. The first
/// broken rule is returned.
///
/// ```
/// use ladder::bench::run::run_specs;
/// use ladder::output::validate::{check_run, CheckRunParams};
/// use ladder::sim::{SimConfig, Trace};
/// let inst = ladder::scenario::file::named("fig3-L200").unwrap().instance;
/// let sim = SimConfig::default();
/// let mut trace = Trace::default();
/// let r = run_specs(&inst, &ladder::bench::parse_pair("alg1").unwrap(), &sim, &mut trace).unwrap();
/// let t = r.summary.outcome.finish_time().unwrap();
/// assert!(check_run(&inst, &sim, &trace, t, &CheckRunParams::default()).is_ok());
/// // A forged trace: robot B jumps 5 in one step.
/// trace.steps[10].pos[1].x += 5.0;
/// let v = check_run(&inst, &sim, &trace, t, &CheckRunParams::default()).unwrap_err();
/// assert_eq!((v.t, v.kind), (10, ladder::output::validate::ViolationKind::Speed));
/// ```
pub fn check_run(
    instance: &Instance,
    sim: &SimConfig,
    trace: &Trace,
    finish_time: u64,
    params: &CheckRunParams,
) -> Result<(), Violation> {
    let fail = |t: u64, kind: ViolationKind, message: String| Err(Violation { t, kind, message });
    let steps = &trace.steps;
    if steps.len() as u64 != finish_time + 1 {
        return fail(
            steps.last().map_or(0, |s| s.t),
            ViolationKind::Time,
            format!(
                "the run reports reaching at t = {finish_time}, but its trace has {} states",
                steps.len()
            ),
        );
    }
    if let Some((k, s)) = steps.iter().enumerate().find(|(k, s)| s.t != *k as u64) {
        return fail(
            s.t,
            ViolationKind::Time,
            format!("state {k} has t = {}", s.t),
        );
    }
    let check = ExactCheck::new(instance, sim, params);
    check.start(&PairState { pos: steps[0].pos })?;
    let state = |k: usize| PairState { pos: steps[k].pos };
    for k in 0..steps.len() {
        let t = k as u64;
        let to = state(k);
        let from = if k == 0 { to } else { state(k - 1) };
        check.step(t, &from, &to)?;
        let done = check.arrived(&to);
        if done && k + 1 < steps.len() {
            return fail(
                t,
                ViolationKind::AfterFinish,
                format!("the pair has finished at t = {t}, before the reported t = {finish_time}"),
            );
        }
        if !done && k + 1 == steps.len() {
            return fail(
                t,
                ViolationKind::NotAtGoal,
                format!(
                    "the run reports reaching at t = {t}, but the robots are {} and {} from their goals",
                    (instance.goal.pos[0] - to.pos[0]).norm(),
                    (instance.goal.pos[1] - to.pos[1]).norm()
                ),
            );
        }
    }
    Ok(())
}

/// The rules of one step of [`check_run`], with its own geometry: the one
/// copy of the independent check, used by the harness ([`check_run`]) and by
/// `ladder validate` ([`validate`]).
struct ExactCheck<'a> {
    instance: &'a Instance,
    sim: &'a SimConfig,
    params: &'a CheckRunParams,
    polys: Vec<Poly>,
    /// Per robot, the largest displacement of one step the simulator can
    /// execute, plus the slack.
    allowed: [f64; 2],
}

impl<'a> ExactCheck<'a> {
    fn new(instance: &'a Instance, sim: &'a SimConfig, params: &'a CheckRunParams) -> Self {
        let polys: Vec<Poly> = instance
            .world
            .obstacles
            .as_slice()
            .iter()
            .map(|o| {
                let v = o.vertices().to_vec();
                let lo = v
                    .iter()
                    .fold(v[0], |m, p| Point::new(m.x.min(p.x), m.y.min(p.y)));
                let hi = v
                    .iter()
                    .fold(v[0], |m, p| Point::new(m.x.max(p.x), m.y.max(p.y)));
                Poly { v, lo, hi }
            })
            .collect();
        let allowed = [0, 1].map(|i| max_step(instance, sim, i) + params.slack);
        ExactCheck {
            instance,
            sim,
            params,
            polys,
            allowed,
        }
    }

    /// The first state must be the start, to within the slack.
    fn start(&self, s: &PairState) -> Result<(), Violation> {
        for side in Side::BOTH {
            let i = side.index();
            let st = self.instance.start.pos[i];
            let d = (s.pos[i] - st).norm();
            if d > self.params.slack {
                return Err(Violation {
                    t: 0,
                    kind: ViolationKind::Start,
                    message: format!(
                        "robot {side:?} starts at ({}, {}), {d:.3e} from the instance's start ({}, {})",
                        s.pos[i].x, s.pos[i].y, st.x, st.y
                    ),
                });
            }
        }
        Ok(())
    }

    /// Whether the pair has finished in `s`: both robots within the finish
    /// tolerance of their goals, or both in the finish region.
    fn arrived(&self, s: &PairState) -> bool {
        (0..2).all(|i| (self.instance.goal.pos[i] - s.pos[i]).norm() <= self.sim.finish_tolerance)
            || self
                .sim
                .finish_region
                .is_some_and(|r| s.pos.iter().all(|p| r.contains_point(*p)))
    }

    /// The step from `from` to `to`, ending at time `t` (`from == to` for
    /// the first state): speed, offset, robot disks and the ladder's sweep.
    fn step(&self, t: u64, from: &PairState, to: &PairState) -> Result<(), Violation> {
        let fail = |kind: ViolationKind, message: String| Err(Violation { t, kind, message });
        let instance = self.instance;
        let params = self.params;
        let pair = &instance.pair;
        let l = pair.ladder_length;
        let radius = pair.robots[0].radius.min(pair.robots[1].radius);
        let tol = params.tolerance;
        let bounds = instance.world.bounds;
        let ladder_out = |e: &[Point; 2]| -> f64 {
            let b = bounds.expect("only called with bounds");
            e.iter()
                .map(|p| {
                    (p.x - b.min.x)
                        .min(b.max.x - p.x)
                        .min(p.y - b.min.y)
                        .min(b.max.y - p.y)
                })
                .fold(f64::INFINITY, f64::min)
        };
        for side in Side::BOTH {
            let i = side.index();
            let d = (to.pos[i] - from.pos[i]).norm();
            if d > self.allowed[i] {
                return fail(
                    ViolationKind::Speed,
                    format!(
                        "robot {side:?} moved {d} in the step to t = {t}, more than the {} the simulator can execute",
                        self.allowed[i] - params.slack
                    ),
                );
            }
        }
        let offset = ((to.pos[1] - to.pos[0]).norm() - l).abs() / 2.0;
        if offset > radius + tol {
            return fail(
                ViolationKind::Offset,
                format!("the offset {offset} exceeds the robot radius {radius}"),
            );
        }
        // Robot disks: the bounds at the step's end (a disk moving on a
        // line stays in a box that holds both ends), obstacles by capsule.
        for side in Side::BOTH {
            let i = side.index();
            let r = pair.robots[i].radius;
            let (a, b) = (from.pos[i], to.pos[i]);
            if let Some(bx) = bounds {
                let c = (b.x - r - bx.min.x)
                    .min(bx.max.x - b.x - r)
                    .min(b.y - r - bx.min.y)
                    .min(bx.max.y - b.y - r);
                if c < -tol {
                    return fail(
                        ViolationKind::Collision,
                        format!("robot {side:?}'s disk is {} outside the bounds", -c),
                    );
                }
            }
            let lo = Point::new(a.x.min(b.x) - r, a.y.min(b.y) - r);
            let hi = Point::new(a.x.max(b.x) + r, a.y.max(b.y) + r);
            for (j, p) in self
                .polys
                .iter()
                .enumerate()
                .filter(|(_, p)| p.near(lo, hi))
            {
                let c = p.segment_clearance(a, b);
                if c < r - tol {
                    return fail(
                        ViolationKind::Collision,
                        format!(
                            "robot {side:?}'s disk (radius {r}) comes within {c} of obstacle {j} in the step to t = {t}"
                        ),
                    );
                }
            }
        }
        // The ladder: bisected sweeps against the bounds and each obstacle near the step.
        let lad = |s: f64| {
            ends(
                from.pos[0] + (to.pos[0] - from.pos[0]) * s,
                from.pos[1] + (to.pos[1] - from.pos[1]) * s,
                l,
            )
        };
        let m = ladder_motion(from, to, l, 0.0, 1.0);
        let e0 = lad(0.0);
        let lo = Point::new(e0[0].x.min(e0[1].x) - m, e0[0].y.min(e0[1].y) - m);
        let hi = Point::new(e0[0].x.max(e0[1].x) + m, e0[0].y.max(e0[1].y) + m);
        let depth = params.max_depth;
        if bounds.is_some() {
            let c = |s: f64| ladder_out(&lad(s));
            if let Some(s) = sweep_ladder(&c, from, to, l, 0.0, 1.0, depth, params) {
                return fail(
                    ViolationKind::Collision,
                    format!(
                        "the ladder leaves the bounds at {s:.6} of the step to t = {t}, by {}",
                        -c(s)
                    ),
                );
            }
        }
        for (j, p) in self
            .polys
            .iter()
            .enumerate()
            .filter(|(_, p)| p.near(lo, hi))
        {
            let c = |s: f64| {
                let [a, b] = lad(s);
                p.segment_clearance(a, b)
            };
            if let Some(s) = sweep_ladder(&c, from, to, l, 0.0, 1.0, depth, params) {
                return fail(
                    ViolationKind::Collision,
                    format!(
                        "the ladder goes {} into obstacle {j} at {s:.6} of the step to t = {t}",
                        -c(s)
                    ),
                );
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{Point, Vector};
    use crate::sim::TraceStep;

    fn step(t: u64, a: (f64, f64), b: (f64, f64)) -> TraceStep {
        TraceStep {
            t,
            pos: [Point::new(a.0, a.1), Point::new(b.0, b.1)],
            vel: [Vector::zeros(); 2],
            offset: 0.0,
        }
    }

    /// fig8 with the goal 3 to the right: a trace of three unit steps.
    fn short() -> (Instance, Trace) {
        let mut inst = crate::scenario::file::named("fig8").unwrap().instance;
        inst.goal = PairState::new(Point::new(103.0, 150.0), Point::new(103.0, 250.0));
        let steps = (0..=3)
            .map(|t| {
                let x = 100.0 + t as f64;
                step(t, (x, 150.0), (x, 250.0))
            })
            .collect();
        (inst, Trace { steps })
    }

    /// `short`'s instance with the robots pulled apart by 1 per step for 21
    /// steps (the offset is exceeded at t = 21).
    fn pulled_apart() -> (Instance, Trace) {
        let (mut inst, _) = short();
        inst.goal = PairState::new(Point::new(100.0, 129.0), Point::new(100.0, 250.0));
        let steps = (0..=21)
            .map(|k| step(k, (100.0, 150.0 - k as f64), (100.0, 250.0)))
            .collect();
        (inst, Trace { steps })
    }

    /// `short`'s instance driven down through the bound y = 0 (touching a
    /// bound is allowed, so robot A at y = 10 is inside and at y = 9 out:
    /// the collision is at t = 141).
    fn through_the_bound() -> (Instance, Trace) {
        let (mut inst, _) = short();
        inst.goal = PairState::new(Point::new(100.0, 5.0), Point::new(100.0, 105.0));
        let steps = (0..=145)
            .map(|k| step(k, (100.0, 150.0 - k as f64), (100.0, 250.0 - k as f64)))
            .collect();
        (inst, Trace { steps })
    }

    fn kind(inst: &Instance, trace: &Trace) -> Option<(u64, ViolationKind)> {
        validate(inst, trace, &ValidateParams::default())
            .violation
            .map(|v| (v.t, v.kind))
    }

    #[test]
    fn a_straight_trace_at_full_speed_is_valid() {
        let (inst, trace) = short();
        let v = validate(&inst, &trace, &ValidateParams::default());
        assert!(v.valid, "{v:?}");
        assert_eq!((v.finish_time, v.steps), (Some(3), 3));
        assert!((v.max_speed_ratio[0] - 1.0).abs() < 1e-12);
        assert!(v.ratio.is_some());
    }

    #[test]
    fn each_rule_is_caught_at_its_step() {
        let (inst, trace) = short();
        let mut t = trace.clone();
        t.steps[2].t = 5;
        assert_eq!(kind(&inst, &t), Some((5, ViolationKind::Time)));
        let mut t = trace.clone();
        t.steps[0].pos[1].x += 1e-6;
        assert_eq!(kind(&inst, &t), Some((0, ViolationKind::Start)));
        let mut t = trace.clone();
        t.steps[2].pos[1].x += 0.5; // B: 1.5 in step 2, then 0.5
        assert_eq!(kind(&inst, &t), Some((2, ViolationKind::Speed)));
        let (inst2, apart) = pulled_apart();
        assert_eq!(kind(&inst2, &apart), Some((21, ViolationKind::Offset)));
        let (inst3, down) = through_the_bound();
        assert_eq!(kind(&inst3, &down), Some((141, ViolationKind::Collision)));
        // Not at the goal, and past the finish.
        let mut t = trace.clone();
        t.steps.pop();
        assert_eq!(kind(&inst, &t), Some((2, ViolationKind::NotAtGoal)));
        let mut t = trace.clone();
        t.steps.push(step(4, (103.0, 150.0), (103.0, 250.0)));
        assert_eq!(kind(&inst, &t), Some((3, ViolationKind::AfterFinish)));
    }

    #[test]
    fn the_slack_covers_rounding_only() {
        let (inst, mut trace) = short();
        trace.steps[1].pos[0].x += 5e-10;
        assert!(validate(&inst, &trace, &ValidateParams::default()).valid);
        trace.steps[1].pos[0].x += 1e-9;
        assert_eq!(kind(&inst, &trace), Some((1, ViolationKind::Speed)));
    }

    #[test]
    fn the_exact_check_catches_what_four_substeps_miss() {
        // Fast robots of radius 1 turn a ladder of 100 by 90 degrees about
        // its midpoint in one step. The ladder's end sweeps an arc of radius
        // 50; the simulator's test (the hull of the ends at 4 sub-steps) cuts
        // the arc's chords, about 0.6 inside it near 9 degrees, where a
        // small post stands at radius 49.8 (robot B's capsule passes 5 away).
        let robot = crate::model::Robot {
            radius: 1.0,
            max_speed: 100.0,
        };
        let inst = Instance {
            pair: crate::model::Pair {
                robots: [robot; 2],
                ladder_length: 100.0,
            },
            world: World::with_obstacles(vec![
                crate::world::Obstacle::rectangle(Point::new(49.1, 7.9), Point::new(49.2, 8.0))
                    .unwrap(),
            ]),
            start: PairState::new(Point::new(-50.0, 0.0), Point::new(50.0, 0.0)),
            goal: PairState::new(Point::new(0.0, -50.0), Point::new(0.0, 50.0)),
        };
        let trace = Trace {
            steps: vec![
                step(0, (-50.0, 0.0), (50.0, 0.0)),
                step(1, (0.0, -50.0), (0.0, 50.0)),
            ],
        };
        // The simulator's own test at its 4 sub-steps lets the step through.
        let pair = &inst.pair;
        let s = |k: usize| PairState {
            pos: trace.steps[k].pos,
        };
        assert!(inst.world.check_step(pair, &s(0), &s(1)).is_none());
        // The replay uses the harness's exact check and refuses it.
        let v = validate(&inst, &trace, &ValidateParams::default())
            .violation
            .unwrap();
        assert_eq!((v.t, v.kind), (1, ViolationKind::Collision));
        assert!(v.message.contains("ladder goes"), "{}", v.message);
        // The simulator's test with 64 sub-steps, as a cross-check, finds it
        // too; without the post, neither does.
        let mut finer = inst.world.clone();
        finer.check.substeps = 64;
        assert!(finer.check_step(pair, &s(0), &s(1)).is_some());
        let mut free = inst.clone();
        free.world = World::with_obstacles(vec![
            crate::world::Obstacle::rectangle(Point::new(500.0, 500.0), Point::new(501.0, 501.0))
                .unwrap(),
        ]);
        let params = ValidateParams {
            substeps: Some(64),
            ..ValidateParams::default()
        };
        assert!(validate(&free, &trace, &params).valid);
    }

    fn checked(inst: &Instance, trace: &Trace) -> Option<(u64, ViolationKind)> {
        let t = trace.steps.last().unwrap().t;
        check_run(
            inst,
            &SimConfig::default(),
            trace,
            t,
            &CheckRunParams::default(),
        )
        .err()
        .map(|v| (v.t, v.kind))
    }

    #[test]
    fn the_independent_check_catches_each_forgery_at_its_step() {
        let (inst, trace) = short();
        assert_eq!(checked(&inst, &trace), None);
        // A teleport of robot B.
        let mut t = trace.clone();
        t.steps[2].pos[1].x += 0.5;
        assert_eq!(checked(&inst, &t), Some((2, ViolationKind::Speed)));
        // Ended early, or gone on past the finish.
        let mut t = trace.clone();
        t.steps.pop();
        assert_eq!(checked(&inst, &t), Some((2, ViolationKind::NotAtGoal)));
        let mut t = trace.clone();
        t.steps.push(step(4, (103.0, 150.0), (103.0, 250.0)));
        assert_eq!(checked(&inst, &t), Some((3, ViolationKind::AfterFinish)));
        let (inst2, apart) = pulled_apart();
        assert_eq!(checked(&inst2, &apart), Some((21, ViolationKind::Offset)));
        let (inst3, down) = through_the_bound();
        assert_eq!(
            checked(&inst3, &down),
            Some((141, ViolationKind::Collision))
        );
    }

    #[test]
    fn the_ladder_sweep_is_exact_to_the_tolerance() {
        // The ladder (100 long, robots of radius 1) slides sideways by 30 in
        // one step across a wall 1e-6 thick that both robots' paths miss:
        // caught wherever the wall stands along the ladder; a wall 1e-6
        // beyond where the ladder stops is not hit.
        let robot = crate::model::Robot {
            radius: 1.0,
            max_speed: 40.0,
        };
        let case = |lo: Point, hi: Point| {
            let inst = Instance {
                pair: crate::model::Pair {
                    robots: [robot; 2],
                    ladder_length: 100.0,
                },
                world: World::with_obstacles(vec![
                    crate::world::Obstacle::rectangle(lo, hi).unwrap(),
                ]),
                start: PairState::new(Point::new(0.0, 0.0), Point::new(0.0, 100.0)),
                goal: PairState::new(Point::new(30.0, 0.0), Point::new(30.0, 100.0)),
            };
            let trace = Trace {
                steps: vec![
                    step(0, (0.0, 0.0), (0.0, 100.0)),
                    step(1, (30.0, 0.0), (30.0, 100.0)),
                ],
            };
            checked(&inst, &trace)
        };
        for y0 in [2.0, 37.3, 97.0] {
            let wall = case(Point::new(15.0, y0), Point::new(15.000001, y0 + 0.5));
            assert_eq!(wall, Some((1, ViolationKind::Collision)), "y0 = {y0}");
        }
        let beside = case(Point::new(30.000001, 40.0), Point::new(30.5, 60.0));
        assert_eq!(beside, None);
    }

    #[test]
    fn a_finish_region_ends_the_run() {
        let (inst, mut trace) = short();
        trace.steps.truncate(3);
        let params = ValidateParams {
            finish_region: Bounds::new(Point::new(101.5, 0.0), Point::new(600.0, 400.0)),
            ..ValidateParams::default()
        };
        let v = validate(&inst, &trace, &params);
        assert!(v.valid, "{v:?}");
        assert_eq!(v.finish_time, Some(2));
        assert_eq!((v.lower_bound, v.pair_bound), (None, None));
    }
}
