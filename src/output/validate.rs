//! `ladder validate`: replays a saved trace under the simulator's rules, so
//! that a motion planned outside `ladder` (for instance by OMPL, see
//! `peers/ompl/`) is judged exactly as a simulated run is.
//!
//! A trace (format in [`crate::output::trace`]) is valid when, in order:
//!
//! 1. its times are `0, 1, 2, ...` and its first state is the instance's
//!    start (to within [`ValidateParams::slack`]);
//! 2. in every unit step each robot moves at most its maximum speed (to
//!    within [`ValidateParams::slack`], for the rounding of coordinates: the
//!    simulator itself clamps at `max_speed (1 + 1e-12)`);
//! 3. no step collides, by the simulator's own swept test
//!    ([`crate::world::World::check_step`] with the instance's check
//!    parameters), and, if [`ValidateParams::substeps`] is set, also by the
//!    same test with that many sub-steps (a finer check of the ladder);
//! 4. the offset never exceeds the smaller robot radius (strictly, as in
//!    [`crate::sim::run`]);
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

use crate::model::{PairState, Side};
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
    /// If set, every step is also checked with this many sub-steps of the
    /// ladder's swept test, a finer check than the simulator's own
    /// (default: `None`).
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
    let radius = pair.robots[0].radius.min(pair.robots[1].radius);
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
    let arrived = |s: &PairState| {
        (0..2).all(|i| (instance.goal.pos[i] - s.pos[i]).norm() <= params.finish_tolerance)
            || params
                .finish_region
                .is_some_and(|r| s.pos.iter().all(|p| r.contains_point(*p)))
    };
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
    for side in Side::BOTH {
        let i = side.index();
        let d = (first.pos[i] - instance.start.pos[i]).norm();
        if d > params.slack {
            fail(
                &mut verdict,
                0,
                ViolationKind::Start,
                format!(
                    "robot {side:?} starts at ({}, {}), {d:.3e} from the instance's start ({}, {})",
                    first.pos[i].x,
                    first.pos[i].y,
                    instance.start.pos[i].x,
                    instance.start.pos[i].y
                ),
            );
            return verdict;
        }
    }
    verdict.max_offset = state(0).offset(l);
    for k in 0..trace.steps.len() {
        let t = k as u64;
        let s = state(k);
        if k > 0 {
            let prev = state(k - 1);
            for side in Side::BOTH {
                let i = side.index();
                let vmax = pair.robots[i].max_speed;
                let d = (s.pos[i] - prev.pos[i]).norm();
                verdict.max_speed_ratio[i] = verdict.max_speed_ratio[i].max(d / vmax);
                if d > vmax + params.slack {
                    fail(
                        &mut verdict,
                        t,
                        ViolationKind::Speed,
                        format!(
                            "robot {side:?} moved {d} in the step from t = {} to t = {t}, more than its maximum speed {vmax}",
                            t - 1
                        ),
                    );
                    return verdict;
                }
            }
            if let Some(c) = instance.world.check_step(pair, &prev, &s) {
                fail(
                    &mut verdict,
                    t,
                    ViolationKind::Collision,
                    format!("in the step from t = {} to t = {t}: {c}", t - 1),
                );
                return verdict;
            }
            if let Some(c) = finer.as_ref().and_then(|w| w.check_step(pair, &prev, &s)) {
                fail(
                    &mut verdict,
                    t,
                    ViolationKind::Collision,
                    format!(
                        "in the step from t = {} to t = {t} (the finer check, {} sub-steps): {c}",
                        t - 1,
                        params.substeps.unwrap_or(1)
                    ),
                );
                return verdict;
            }
            let offset = s.offset(l);
            verdict.max_offset = verdict.max_offset.max(offset);
            if offset > radius {
                fail(
                    &mut verdict,
                    t,
                    ViolationKind::Offset,
                    format!("the offset {offset} exceeds the robot radius {radius}"),
                );
                return verdict;
            }
        }
        if arrived(&s) {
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
    /// Also check every step with this many sub-steps of the ladder's swept
    /// test (finer than the simulator's own).
    #[cfg_attr(feature = "cli", arg(long, value_name = "N"))]
    pub substeps: Option<u32>,
    /// Slack in length units on each step's displacement over the maximum speed.
    #[cfg_attr(feature = "cli", arg(long, default_value_t = ValidateParams::default().slack))]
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
        // Offset: robots pulled apart by 1 per step for 21 steps.
        let mut inst2 = inst.clone();
        inst2.goal = PairState::new(Point::new(100.0, 129.0), Point::new(100.0, 250.0));
        let apart = Trace {
            steps: (0..=21)
                .map(|k| step(k, (100.0, 150.0 - k as f64), (100.0, 250.0)))
                .collect(),
        };
        assert_eq!(kind(&inst2, &apart), Some((21, ViolationKind::Offset)));
        // Collision: down to the bound y = 0 (touching a bound is allowed, so
        // robot A at y = 10 is inside and at y = 9 out).
        let mut inst3 = inst.clone();
        inst3.goal = PairState::new(Point::new(100.0, 5.0), Point::new(100.0, 105.0));
        let down = Trace {
            steps: (0..=145)
                .map(|k| step(k, (100.0, 150.0 - k as f64), (100.0, 250.0 - k as f64)))
                .collect(),
        };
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
    fn a_finer_check_catches_what_four_substeps_miss() {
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
        assert!(validate(&inst, &trace, &ValidateParams::default()).valid);
        let params = ValidateParams {
            substeps: Some(64),
            ..ValidateParams::default()
        };
        let v = validate(&inst, &trace, &params).violation.unwrap();
        assert_eq!((v.t, v.kind), (1, ViolationKind::Collision));
        assert!(v.message.contains("finer check"), "{}", v.message);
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
