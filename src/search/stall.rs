//! Stalls of a search robot and the escape from them.
//!
//! **Stalled**, precisely: the robot keeps the values of the cost-to-go
//! field ([`super::ctg::CtgField`]) at the states it observed; the pair is
//! stalled at time `t` when the field fell by less than
//! [`StallParams::progress`] units of time per step over the last
//! [`StallParams::window`] steps (one unit per step is full progress). A
//! window, not a single step: a fast robot that runs ahead and waits makes
//! lumpy progress without losing time.
//!
//! **Escape**: a stalled robot follows the field's own lattice path for
//! [`StallParams::escape_steps`] steps: from the lattice node near the
//! observed state that is best by its value plus the time to reach it, the
//! chain of best neighbours ([`super::ctg::CtgField::path_from`]), whose
//! configurations are free and whose edges are free motions; each robot
//! heads at full speed for its position in the farthest configuration of the
//! chain it can reach in one step (within [`StallParams::lookahead`] nodes)
//! that the robot's model accepts as a valid successor, else the nearest
//! one. Both robots of a pair with identical observations and beliefs
//! detect the same stall and compute the same escape, so the pair moves as
//! one. If no configuration of the chain is a valid successor, the planner's
//! action stands.

use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// Parameters of stall detection and escape.
///
/// ```
/// use ladder::search::stall::{StallDetector, StallParams};
/// let p = StallParams { escape: false, ..StallParams::default() };
/// let mut d = StallDetector::new(p);
/// // Without escape a stall is still detected, and stays detected.
/// let s: Vec<bool> = (0..12).map(|_| d.observe(50.0)).collect();
/// assert!(s[8] && s[11] && !d.escaping());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StallParams {
    /// Whether a stalled robot escapes along the lattice path (default: `true`).
    pub escape: bool,
    /// Steps over which progress is measured (default: `8`).
    pub window: usize,
    /// Least progress of the field per step, units of time, below which the
    /// pair is stalled (default: `0.25`).
    pub progress: f64,
    /// Steps an escape lasts once started (default: `8`).
    pub escape_steps: usize,
    /// How many nodes of the lattice path an escape step may aim ahead
    /// (default: `4`).
    pub lookahead: usize,
    /// Steps after a detected stall during which the robot reads the field
    /// at its nodes instead of along its paths (`along` of
    /// [`super::heuristic::HeuristicParams`] off; `0`: never) (default:
    /// `0`). The along-path reading does not test the straight motion to a
    /// nearby path point, so next to a door post it can promise a way
    /// through the post, and the pair jams there (docs/search.md, "What is
    /// weak"). 32 removes most of such jams where they were found (seeded
    /// scenes 302, 311 and 113: 1324, 1911 and 891 steps become 1232, 1854
    /// and 835) but was slightly worse on the calibration set (geometric
    /// mean over the field's start value 1.0250 against 1.0243) and on 30
    /// held-out scenes drawn afterwards (`unseen4`: finish over
    /// `PairLowerBound` 1.0249 against 1.0232, later on 17 of the 18 runs
    /// it changed), so it is not the default.
    #[serde(default = "default_plain_hold")]
    pub plain_hold: usize,
    /// Escapes in a row that end stalled (the field fell by less than
    /// [`StallParams::progress`] per step over the escape) after which the
    /// robot stops escaping until a whole window shows progress again: the
    /// planner's own moves and learning then act (`0`: never stops)
    /// (default: `TRIES`). The escape aims at the field's lattice path
    /// from the node near the observed state; where the ladder is wedged
    /// (a robot at one obstacle, the ladder on the corner of another) the
    /// node chosen from one state leads to a second state whose node leads
    /// back, and escapes in a row drive that 2-cycle for the rest of the run
    /// (seeded scene 513 of `unseen5`, docs/search.md). 4 was chosen among
    /// 0, 2 and 4 on the calibration set (`ctg_study --scenes tune`: the
    /// same finishes with each, fig8 479, fig8-rotate 476) and the seeded
    /// sets `unseen` to `unseen3` (geometric mean of the finish over the
    /// field's start value 1.0202 against 1.0206 with 0 and 1.0212 with 2;
    /// 4 of 90 runs change), and measured on `unseen4` (unchanged) and
    /// `unseen5` (rand-513 reaches at 1005 steps instead of the step limit,
    /// rand-519 675 instead of 703, the others unchanged).
    #[serde(default = "default_tries")]
    pub tries: usize,
}

fn default_plain_hold() -> usize {
    StallParams::default().plain_hold
}

fn default_tries() -> usize {
    StallParams::default().tries
}

impl Default for StallParams {
    fn default() -> Self {
        StallParams {
            escape: true,
            window: 8,
            progress: 0.25,
            escape_steps: 8,
            lookahead: 4,
            plain_hold: 0,
            tries: TRIES,
        }
    }
}

/// The default of [`StallParams::tries`] (see there why 4).
const TRIES: usize = 4;

/// The field values of the last steps, and the escape in progress.
///
/// ```
/// use ladder::search::stall::{StallDetector, StallParams};
/// let mut d = StallDetector::new(StallParams::default());
/// // Full progress: never stalled.
/// for t in 0..20 {
///     assert!(!d.observe(100.0 - t as f64));
/// }
/// // Then no progress: stalled once the window has seen it (8 steps with
/// // less than 2 units of progress in all).
/// let stalled: Vec<bool> = (0..10).map(|_| d.observe(80.0)).collect();
/// assert_eq!(stalled.iter().position(|s| *s), Some(7));
/// assert!(d.escaping() && d.stalls() == 1);
/// ```
#[derive(Debug, Clone)]
pub struct StallDetector {
    params: StallParams,
    history: VecDeque<f64>,
    escape_left: usize,
    stalls: u32,
    /// Escapes in a row that ended stalled.
    failed: usize,
    /// No escapes until a window shows progress ([`StallParams::tries`]).
    suspended: bool,
}

impl StallDetector {
    /// A detector with no history.
    ///
    /// ```
    /// use ladder::search::stall::{StallDetector, StallParams};
    /// let mut d = StallDetector::new(StallParams::default());
    /// assert!(!d.observe(10.0) && d.stalls() == 0);
    /// ```
    pub fn new(params: StallParams) -> StallDetector {
        StallDetector {
            params,
            history: VecDeque::with_capacity(params.window + 1),
            escape_left: 0,
            stalls: 0,
            failed: 0,
            suspended: false,
        }
    }

    /// Records the field's value at the observed state; `true` if the pair
    /// is stalled (and an escape, if enabled, starts or continues).
    ///
    /// ```
    /// use ladder::search::stall::{StallDetector, StallParams};
    /// let mut d = StallDetector::new(StallParams::default());
    /// // Half a unit of progress per step is not stalled (the threshold is 0.25).
    /// assert!((0..30).all(|t| !d.observe(100.0 - 0.5 * t as f64)));
    /// // A fifth of a unit is.
    /// assert!((0..30).any(|t| d.observe(85.0 - 0.2 * t as f64)));
    /// ```
    pub fn observe(&mut self, h: f64) -> bool {
        let w = self.params.window.max(1);
        self.history.push_back(h);
        if self.history.len() > w + 1 {
            self.history.pop_front();
        }
        let full = self.history.len() == w + 1;
        let stalled = full
            && self.history.front().copied().unwrap_or(f64::NAN) - h
                < self.params.progress * w as f64;
        if full && !stalled {
            // Progress: escapes are allowed, and none has failed.
            self.failed = 0;
            self.suspended = false;
        }
        if stalled && self.escape_left == 0 {
            self.stalls += 1;
            let tries = self.params.tries;
            if self.params.escape && !self.suspended && tries > 0 && self.failed >= tries {
                self.suspended = true;
            }
            if self.params.escape && !self.suspended {
                // A stall right at an escape's end: that escape failed
                // (the history restarts at each escape's start, so no
                // earlier stall can be seen).
                self.failed += 1;
                self.escape_left = self.params.escape_steps;
                // Measure the escape's own progress afresh.
                self.history.clear();
                self.history.push_back(h);
            }
        }
        stalled
    }

    /// Whether escapes are suspended ([`StallParams::tries`] escapes in a
    /// row ended stalled, and no window has shown progress since).
    ///
    /// ```
    /// use ladder::search::stall::{StallDetector, StallParams};
    /// let mut d = StallDetector::new(StallParams { tries: 2, ..StallParams::default() });
    /// // No progress at all: two escapes of 8 steps, then none.
    /// let escaped = (0..60).filter(|_| { d.observe(5.0); d.escaping() }).count();
    /// assert_eq!(escaped, 16);
    /// assert!(d.suspended());
    /// // Progress again: escapes are allowed again.
    /// (0..9).for_each(|t| { d.observe(5.0 - t as f64); });
    /// assert!(!d.suspended());
    /// ```
    pub fn suspended(&self) -> bool {
        self.suspended
    }

    /// Whether an escape is under way; consumes one of its steps.
    ///
    /// ```
    /// use ladder::search::stall::{StallDetector, StallParams};
    /// let mut d = StallDetector::new(StallParams::default());
    /// (0..9).for_each(|_| { d.observe(5.0); });
    /// // The escape lasts 8 steps.
    /// assert_eq!((0..20).filter(|_| d.escaping()).count(), 8);
    /// ```
    pub fn escaping(&mut self) -> bool {
        if self.escape_left > 0 {
            self.escape_left -= 1;
            true
        } else {
            false
        }
    }

    /// Forgets the history and any escape under way (the field changed),
    /// keeping the count of stalls.
    ///
    /// ```
    /// use ladder::search::stall::{StallDetector, StallParams};
    /// let mut d = StallDetector::new(StallParams::default());
    /// (0..9).for_each(|_| { d.observe(5.0); });
    /// d.forget();
    /// assert!(!d.escaping() && d.stalls() == 1);
    /// ```
    pub fn forget(&mut self) {
        self.history.clear();
        self.escape_left = 0;
    }

    /// How many stalls were detected.
    ///
    /// ```
    /// use ladder::search::stall::{StallDetector, StallParams};
    /// let mut d = StallDetector::new(StallParams::default());
    /// assert_eq!(d.stalls(), 0);
    /// (0..9).for_each(|_| { d.observe(5.0); });
    /// assert_eq!(d.stalls(), 1);
    /// ```
    pub fn stalls(&self) -> u32 {
        self.stalls
    }

    /// The parameters.
    ///
    /// ```
    /// use ladder::search::stall::{StallDetector, StallParams};
    /// let d = StallDetector::new(StallParams::default());
    /// assert_eq!(d.params().window, 8);
    /// ```
    pub fn params(&self) -> &StallParams {
        &self.params
    }
}

/// Which steps `t -> t + 1` of a run are stalled, from the cost-to-go
/// values `hs` at its instants: the field fell by less than
/// `params.progress` units of time per step over a window of
/// `params.window` steps centred on the step (clipped at the ends of the
/// run). This is the measurement of a finished run (`ctg_study`, the
/// search comparison's `stalled` column); [`StallDetector`] is the robot's
/// own causal test, over the window that ends at the current step.
///
/// ```
/// use ladder::search::stall::{StallParams, stalled_steps};
/// // Full progress for 20 steps, then none for 20.
/// let hs: Vec<f64> = (0..=40).map(|t| 100.0 - f64::from(t.min(20))).collect();
/// let s = stalled_steps(&hs, &StallParams::default());
/// assert_eq!(s.len(), 40);
/// assert!(!s[10] && s[30]);
/// assert_eq!(s.iter().filter(|x| **x).count(), 17);
/// ```
pub fn stalled_steps(hs: &[f64], params: &StallParams) -> Vec<bool> {
    let w = params.window.max(1);
    let steps = hs.len().saturating_sub(1);
    (0..steps)
        .map(|t| {
            let lo = t.saturating_sub(w / 2);
            let hi = (lo + w).min(steps);
            let lo = hi.saturating_sub(w);
            (hs[lo] - hs[hi]) < params.progress * (hi - lo) as f64
        })
        .collect()
}

/// The field the stalled share of a run on `inst` is measured with: the
/// instance's default cost-to-go field (true speeds, from its start),
/// shared with any robot that built the same.
///
/// ```
/// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
/// let f = ladder::search::stall::instrument(&inst);
/// assert!(f.estimate(&inst.start).is_finite());
/// ```
pub fn instrument(inst: &crate::sim::Instance) -> std::sync::Arc<super::ctg::CtgField> {
    super::ctg::CtgField::shared(
        &inst.pair,
        &inst.world,
        &inst.goal,
        Some(&inst.start),
        &super::ctg::CtgParams::default(),
    )
}

/// The share of stalled steps ([`stalled_steps`]) of a run, measured with
/// `field` (the default field of the instance, true speeds:
/// [`instrument`]): 0 for a run without steps.
///
/// ```
/// use ladder::search::ctg::{CtgField, CtgParams};
/// use ladder::search::stall::{StallParams, stalled_share};
/// use ladder::search::{SearchConfig, SearchPolicy};
/// use ladder::sim::{SimConfig, simulate};
/// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
/// let field = CtgField::new(&inst.pair, &inst.world, &inst.goal, Some(&inst.start), &CtgParams::default());
/// let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
/// let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
/// let sim = SimConfig { step_limit: 3_000, ..SimConfig::default() };
/// let (_, trace) = simulate(&inst, &sim, [&mut a, &mut b]).unwrap();
/// assert!(stalled_share(&field, &trace, &StallParams::default()) < 0.05);
/// ```
pub fn stalled_share(
    field: &super::ctg::CtgField,
    trace: &crate::sim::Trace,
    params: &StallParams,
) -> f64 {
    let hs: Vec<f64> = trace
        .steps
        .iter()
        .map(|s| field.estimate(&crate::model::PairState { pos: s.pos }))
        .collect();
    let s = stalled_steps(&hs, params);
    if s.is_empty() {
        0.0
    } else {
        s.iter().filter(|x| **x).count() as f64 / s.len() as f64
    }
}
