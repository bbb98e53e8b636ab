//! The paper's experiments and the claims `ladder reproduce` checks.
//!
//! Each claim ([`Claim`]) has a stable id, the paper's value (or `None`
//! where the claim is ours), the measured value, the [`Bar`] it is checked
//! against (a tolerance around the paper's value or a one-sided bar), the
//! spread over seeds where seeds are involved, whether it is expected to
//! hold or is a known deviation ([`Expected`]), and whether it holds.
//! Claims of paper Sec. 3.2 (no seeds: ALG1 and ALG2 are deterministic):
//!
//! | id | paper | tolerance |
//! |---|---|---|
//! | `alg1.a30.L200.k1` | 205 | 2 % |
//! | `alg1.a30.L200.k3` | 201 | 2 % |
//! | `alg1.a30.L400.k1` | 404 | 2 % |
//! | `alg1.a30.L400.k3` | 401 | 2 % |
//! | `alg2.fig6.ratio` | 1.26 ("almost 26 % greater") | 0.08 |
//! | `fig5.trend` | 1 (every curve with alpha <= 60 where the bound is not exact falls strictly somewhere and never rises as k grows; [`trend_curves`]) | 0 |

use crate::bench::run::run_policies;
use crate::model::ModelError;
use crate::policy::{Alg1, Alg1Params, Alg2, Policy};
use crate::scenario::Fig2;
use crate::sim::{NoObserver, RunSummary, SimConfig, SimError, Trace};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// How a measured value is compared with the paper's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", content = "value", rename_all = "lowercase")]
pub enum Tolerance {
    /// |measured - paper| <= value * |paper|.
    Relative(f64),
    /// |measured - paper| <= value.
    Absolute(f64),
}

impl Tolerance {
    /// Whether `measured` is within the tolerance of `paper`.
    ///
    /// ```
    /// use ladder::paper::sec3::Tolerance;
    /// assert!(Tolerance::Relative(0.02).accepts(205.0, 207.0));
    /// assert!(!Tolerance::Absolute(0.08).accepts(1.26, 1.40));
    /// ```
    pub fn accepts(&self, paper: f64, measured: f64) -> bool {
        match *self {
            Tolerance::Relative(r) => (measured - paper).abs() <= r * paper.abs(),
            Tolerance::Absolute(a) => (measured - paper).abs() <= a,
        }
    }

    /// The tolerance as a number (a fraction for relative tolerances).
    pub fn value(&self) -> f64 {
        match *self {
            Tolerance::Relative(v) | Tolerance::Absolute(v) => v,
        }
    }
}

impl std::fmt::Display for Tolerance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Tolerance::Relative(r) => write!(f, "{}%", r * 100.0),
            Tolerance::Absolute(a) => write!(f, "±{a}"),
        }
    }
}

/// What a claim's measured value is checked against: a tolerance around
/// the paper's value, or a one-sided bar where the paper gives no number.
/// Its `Display` is what the `bar` column of `ladder reproduce` prints.
///
/// ```
/// use ladder::paper::sec3::{Bar, Tolerance};
/// let t = Bar::Paper(Tolerance::Absolute(0.15));
/// assert!(t.accepts(Some(0.75), 0.88) && !t.accepts(None, 0.75));
/// assert_eq!(t.to_string(), "±0.15");
/// assert_eq!(Bar::AtLeast(500.0).to_string(), ">= 500");
/// assert!(Bar::AtLeast(500.0).accepts(None, 520.0) && !Bar::AtLeast(500.0).accepts(None, f64::NAN));
/// let below = Bar::Below { value: 1.01519, what: "ALG1's".into() };
/// assert_eq!(below.to_string(), "< ALG1's 1.0152");
/// assert!(below.accepts(None, 1.0126) && !below.accepts(None, 1.01519));
/// assert!(Bar::Reached.accepts(None, 258.0) && !Bar::Reached.accepts(None, f64::NAN));
/// assert!(Bar::NotReached.accepts(None, f64::NAN) && !Bar::NotReached.accepts(None, 258.0));
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", content = "value", rename_all = "snake_case")]
pub enum Bar {
    /// Within the tolerance of the paper's value (fails without one).
    Paper(Tolerance),
    /// measured >= the value.
    AtLeast(f64),
    /// measured <= the value.
    AtMost(f64),
    /// measured < the value, which is another measurement named by `what`
    /// (e.g. "ALG1's").
    Below {
        /// The value to stay below.
        value: f64,
        /// Whose value it is, printed before it.
        what: String,
    },
    /// A run reached its goal: measured is its finish time, NaN if it did not.
    Reached,
    /// A run did not reach its goal: measured is its finish time, NaN if it did not.
    NotReached,
}

impl Bar {
    /// Whether `measured` passes the bar (`paper` is used by [`Bar::Paper`] only).
    /// NaN passes only [`Bar::NotReached`].
    pub fn accepts(&self, paper: Option<f64>, measured: f64) -> bool {
        match self {
            Bar::Paper(t) => paper.is_some_and(|p| t.accepts(p, measured)),
            Bar::AtLeast(v) => measured >= *v,
            Bar::AtMost(v) => measured <= *v,
            Bar::Below { value, .. } => measured < *value,
            Bar::Reached => measured.is_finite(),
            Bar::NotReached => measured.is_nan(),
        }
    }
}

/// A number as the claims table prints it: integers without decimals, others
/// with at most four.
///
/// ```
/// use ladder::paper::sec3::short_number;
/// assert_eq!(short_number(500.0), "500");
/// assert_eq!(short_number(1.015193), "1.0152");
/// assert_eq!(short_number(0.25), "0.25");
/// assert_eq!(short_number(f64::NAN), "-");
/// ```
pub fn short_number(x: f64) -> String {
    if x.is_nan() {
        "-".into()
    } else if x.fract() == 0.0 {
        format!("{x}")
    } else {
        let s = format!("{x:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

impl std::fmt::Display for Bar {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Bar::Paper(t) => write!(f, "{t}"),
            Bar::AtLeast(v) => write!(f, ">= {}", short_number(*v)),
            Bar::AtMost(v) => write!(f, "<= {}", short_number(*v)),
            Bar::Below { value, what } => write!(f, "< {what} {}", short_number(*value)),
            Bar::Reached => f.write_str("reached"),
            Bar::NotReached => f.write_str("not reached"),
        }
    }
}

/// Whether a claim is expected to hold, or is a known deviation (like
/// pytest's `xfail`): a claim of the paper we measured and could not
/// reproduce, shown with its reason instead of hidden or tuned into a pass.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "expected", content = "reason", rename_all = "lowercase")]
pub enum Expected {
    /// The claim is expected to hold.
    Holds,
    /// The claim is known not to hold, for the one-line reason given.
    Deviates(String),
}

/// One checked claim.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Claim {
    /// Stable identifier, e.g. `alg1.a30.L200.k1`.
    pub id: String,
    /// What is measured, in words.
    pub description: String,
    /// The paper's value; `None` for claims the paper does not quantify.
    pub paper: Option<f64>,
    /// Our value (the mean over seeds where seeds are involved; NaN where a
    /// run it needs did not finish).
    pub measured: f64,
    /// What `measured` is checked against.
    pub bar: Bar,
    /// The smallest and largest value over the seeds `measured` is the mean
    /// of; `None` for claims that involve no seeds.
    pub spread: Option<[f64; 2]>,
    /// Whether the claim is expected to hold.
    pub expected: Expected,
    /// Whether `measured` passes the bar.
    pub holds: bool,
}

impl Claim {
    /// A claim checked against `bar`; `holds` is computed, it is expected to
    /// hold and has no spread.
    ///
    /// ```
    /// use ladder::paper::sec3::{Bar, Claim};
    /// let c = Claim::new("x", "largest ladder", None, 520.0, Bar::AtLeast(500.0));
    /// assert!(c.holds && c.as_expected());
    /// ```
    pub fn new(id: &str, description: &str, paper: Option<f64>, measured: f64, bar: Bar) -> Claim {
        Claim {
            id: id.into(),
            description: description.into(),
            holds: bar.accepts(paper, measured),
            paper,
            measured,
            bar,
            spread: None,
            expected: Expected::Holds,
        }
    }

    /// A claim against a paper value; `holds` is computed from the tolerance.
    ///
    /// ```
    /// use ladder::paper::sec3::{Claim, Tolerance};
    /// let c = Claim::against_paper("x", "a value", 205.0, 207.0, Tolerance::Relative(0.02));
    /// assert!(c.holds);
    /// ```
    pub fn against_paper(
        id: &str,
        description: &str,
        paper: f64,
        measured: f64,
        tolerance: Tolerance,
    ) -> Claim {
        Claim::new(
            id,
            description,
            Some(paper),
            measured,
            Bar::Paper(tolerance),
        )
    }

    /// The claim with the spread `[min, max]` over its seeds.
    pub fn with_spread(mut self, spread: [f64; 2]) -> Claim {
        self.spread = Some(spread);
        self
    }

    /// The claim marked as a known deviation with a one-line reason.
    ///
    /// ```
    /// use ladder::paper::sec3::{Claim, Tolerance};
    /// let c = Claim::against_paper("gain", "a gain", 0.25, 0.03, Tolerance::Absolute(0.15))
    ///     .known_deviation("the paths barely matter in our dynamics");
    /// assert!(!c.holds && c.as_expected());
    /// assert_eq!(c.verdict(), "no (known deviation: the paths barely matter in our dynamics)");
    /// ```
    pub fn known_deviation(mut self, reason: &str) -> Claim {
        self.expected = Expected::Deviates(reason.into());
        self
    }

    /// Whether the claim came out as expected: it holds and is expected to,
    /// or it does not and is a known deviation. A known deviation that holds
    /// is *not* as expected: its mark must go.
    pub fn as_expected(&self) -> bool {
        self.holds == matches!(self.expected, Expected::Holds)
    }

    /// The `holds` column of the claims table: `yes`, `NO`,
    /// `no (known deviation: REASON)`, or `YES (known deviation holds: remove the mark)`.
    pub fn verdict(&self) -> String {
        match (&self.expected, self.holds) {
            (Expected::Holds, true) => "yes".into(),
            (Expected::Holds, false) => "NO".into(),
            (Expected::Deviates(reason), false) => format!("no (known deviation: {reason})"),
            (Expected::Deviates(_), true) => "YES (known deviation holds: remove the mark)".into(),
        }
    }
}

/// The mean of `values` and their `[min, max]`; NaN and `[NaN, NaN]` when empty.
///
/// ```
/// use ladder::paper::sec3::mean_and_spread;
/// assert_eq!(mean_and_spread(&[0.5, 1.0, 0.75]), (0.75, [0.5, 1.0]));
/// ```
pub fn mean_and_spread(values: &[f64]) -> (f64, [f64; 2]) {
    if values.is_empty() {
        return (f64::NAN, [f64::NAN; 2]);
    }
    let mean = values.iter().sum::<f64>() / values.len() as f64;
    let min = values.iter().copied().fold(f64::INFINITY, f64::min);
    let max = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (mean, [min, max])
}

/// Runs ALG1 on a Fig. 2 instance (both robots know both speeds).
///
/// ```
/// use ladder::paper::sec3::run_alg1;
/// use ladder::scenario::Fig2;
/// let s = run_alg1(&Fig2::paper(30.0, 400.0, 3.0), &Default::default()).unwrap();
/// assert!(s.outcome.finish_time().is_some());
/// ```
pub fn run_alg1(inst: &Fig2, params: &Alg1Params) -> Result<RunSummary, SimError> {
    let (mut a, mut b) = alg1_pair(inst, params);
    let run = run_policies(
        &inst.instance()?,
        &SimConfig::default(),
        [&mut a, &mut b],
        &mut NoObserver,
    )?
    .checked()?;
    Ok(run.summary)
}

/// The two ALG1 robots of a Fig. 2 instance (A has speed 1, B speed k).
pub fn alg1_pair(inst: &Fig2, params: &Alg1Params) -> (Alg1, Alg1) {
    (Alg1::new(*params, inst.k), Alg1::new(*params, 1.0))
}

/// The two ALG2 robots of a Fig. 2 instance when both assume the speed
/// ratio `k_estimate` (paper Fig. 6: A believes v_B = k*, B believes
/// v_A = k / k*).
///
/// ```
/// use ladder::paper::sec3::alg2_pair;
/// use ladder::scenario::Fig2;
/// let (a, b) = alg2_pair(&Fig2::paper(30.0, 200.0, 1.0 / 3.0), &Default::default(), 3.0);
/// assert_eq!(a.partner_estimate, 3.0);
/// assert!((b.partner_estimate - 1.0 / 9.0).abs() < 1e-15);
/// ```
pub fn alg2_pair(inst: &Fig2, params: &Alg1Params, k_estimate: f64) -> (Alg2, Alg2) {
    (
        Alg2::new(*params, k_estimate),
        Alg2::new(*params, inst.k / k_estimate),
    )
}

/// One row of the Fig. 5 sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fig5Row {
    /// Straight-path length L.
    pub length: f64,
    /// Start angle alpha in degrees.
    pub alpha_deg: f64,
    /// Speed ratio k.
    pub k: f64,
    /// `reached`, `offset`, `collision` or `step-limit`.
    pub outcome: String,
    /// ALG1's finish time, if reached.
    pub finish_time: Option<u64>,
    /// The largest offset of the run.
    pub max_offset: f64,
    /// The lower bound max(L_A / v_A, L_B / v_B).
    pub lower_bound: f64,
    /// finish_time / lower_bound.
    pub ratio: Option<f64>,
    /// Whether the lower bound is the exact optimum (tan(alpha/2) >= exp(-L/l)).
    pub bound_exact: bool,
}

/// The instances of Fig. 5: L in {200, 400}, alpha = 0, 5, ..., 90, k = 1..5, in that nesting order.
///
/// ```
/// assert_eq!(ladder::paper::sec3::fig5_instances().len(), 2 * 19 * 5);
/// ```
pub fn fig5_instances() -> Vec<Fig2> {
    let mut v = Vec::new();
    for length in [200.0, 400.0] {
        for a in 0..=18 {
            for k in 1..=5 {
                v.push(Fig2::paper(f64::from(a) * 5.0, length, f64::from(k)));
            }
        }
    }
    v
}

/// Runs ALG1 on every Fig. 5 instance in parallel; the rows come back in
/// the order of [`fig5_instances`] whatever the number of threads.
pub fn fig5_sweep(params: &Alg1Params) -> Result<Vec<Fig5Row>, SimError> {
    fig5_instances()
        .par_iter()
        .map(|inst| {
            let s = run_alg1(inst, params)?;
            let lb = inst.lower_bound();
            let ft = s.outcome.finish_time();
            Ok(Fig5Row {
                length: inst.length,
                alpha_deg: inst.alpha_deg,
                k: inst.k,
                outcome: s.outcome.label().into(),
                finish_time: ft,
                max_offset: s.max_offset,
                lower_bound: lb,
                ratio: ft.map(|t| t as f64 / lb),
                bound_exact: inst.bound_is_exact(),
            })
        })
        .collect()
}

/// Summary figures of a Fig. 5 sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Fig5Summary {
    /// Number of runs.
    pub runs: usize,
    /// Runs that reached the goal.
    pub reached: usize,
    /// The largest offset over all runs.
    pub max_offset: f64,
    /// Mean of finish time / lower bound over the reached runs.
    pub mean_ratio: f64,
    /// Largest ratio.
    pub max_ratio: f64,
    /// Number of instances where the bound is exact.
    pub exact_instances: usize,
    /// Mean steps above the bound where it is exact.
    pub mean_steps_above_exact: f64,
    /// The curves of the `fig5.trend` claim: one per (L, alpha) with
    /// alpha <= [`TREND_MAX_ALPHA`] where the lower bound is not exact
    /// (see [`trend_curves`]).
    pub trend_curves: usize,
    /// Those of them whose finish time falls strictly from some k to k + 1
    /// and never rises (every k reached).
    pub trend_falling: usize,
    /// `trend_falling / trend_curves` (NaN without curves): the measured
    /// value of `fig5.trend`.
    pub trend_share: f64,
    /// For the record: every curve with alpha <= 60, exact bound or not.
    pub curves_60: usize,
    /// Those of them that fall strictly somewhere and never rise (the rest
    /// are flat: the exact bound leaves nothing to fall).
    pub falling_60: usize,
}

/// The largest alpha (degrees) of the paper's trend: "the time decreases as
/// k increases when alpha <= 60" (paper Sec. 3.2, Fig. 5).
pub const TREND_MAX_ALPHA: f64 = 60.0;

/// The rows grouped into curves, one per (L, alpha) in the rows' order, each
/// sorted by k.
fn curves(rows: &[Fig5Row]) -> Vec<Vec<&Fig5Row>> {
    let mut out: Vec<Vec<&Fig5Row>> = Vec::new();
    for r in rows {
        match out
            .iter_mut()
            .find(|c| c[0].length == r.length && c[0].alpha_deg == r.alpha_deg)
        {
            Some(c) => c.push(r),
            None => out.push(vec![r]),
        }
    }
    for c in &mut out {
        c.sort_by(|x, y| x.k.total_cmp(&y.k));
    }
    out
}

/// The curves the `fig5.trend` claim is about: one per (L, alpha) with alpha
/// <= [`TREND_MAX_ALPHA`], leaving out the curves where the lower bound is
/// the exact optimum. On the Fig. 5 grid (L >= l, alpha in [0, 90]) the
/// bound is L for every k >= 1 and its exactness (tan(alpha/2) >= exp(-L/l))
/// does not depend on k, so a
/// curve is either exact at every k or at none; an exact curve has nothing
/// to fall to (ALG1 finishes one to a few steps above L whatever k), so it
/// cannot show the trend either way. On the Fig. 5 grid that leaves L = 200
/// with alpha = 0, 5, 10, 15 and L = 400 with alpha = 0.
///
/// ```
/// use ladder::paper::sec3::{fig5_sweep, trend_curves};
/// let rows = fig5_sweep(&Default::default()).unwrap();
/// let c = trend_curves(&rows);
/// assert_eq!(c.len(), 5);
/// assert!(c.iter().all(|c| c.len() == 5 && !c[0].bound_exact));
/// ```
pub fn trend_curves(rows: &[Fig5Row]) -> Vec<Vec<&Fig5Row>> {
    curves(rows)
        .into_iter()
        .filter(|c| c[0].alpha_deg <= TREND_MAX_ALPHA && c.iter().any(|r| !r.bound_exact))
        .collect()
}

/// Whether a curve (sorted by k) shows the paper's trend: every run reached,
/// the finish time never rises from k to k + 1 and falls strictly at least once.
///
/// ```
/// use ladder::paper::sec3::{falls_as_k_grows, Fig5Row};
/// let row = |k: f64, t: u64| Fig5Row { length: 200.0, alpha_deg: 0.0, k, outcome: "reached".into(),
///     finish_time: Some(t), max_offset: 0.0, lower_bound: 200.0, ratio: None, bound_exact: false };
/// assert!(falls_as_k_grows(&[&row(1.0, 226), &row(2.0, 216), &row(3.0, 216)]));
/// assert!(!falls_as_k_grows(&[&row(1.0, 201), &row(2.0, 201)]), "flat");
/// assert!(!falls_as_k_grows(&[&row(1.0, 226), &row(2.0, 216), &row(3.0, 217)]), "rises");
/// ```
pub fn falls_as_k_grows(curve: &[&Fig5Row]) -> bool {
    let times: Option<Vec<u64>> = curve.iter().map(|r| r.finish_time).collect();
    let Some(times) = times else {
        return false;
    };
    times.windows(2).all(|w| w[1] <= w[0]) && times.windows(2).any(|w| w[1] < w[0])
}

fn count_falling(curves: &[Vec<&Fig5Row>]) -> (usize, usize) {
    (
        curves.len(),
        curves.iter().filter(|c| falls_as_k_grows(c)).count(),
    )
}

/// Summarizes a sweep.
pub fn summarize_fig5(rows: &[Fig5Row]) -> Fig5Summary {
    let reached: Vec<&Fig5Row> = rows.iter().filter(|r| r.finish_time.is_some()).collect();
    let ratios: Vec<f64> = reached.iter().filter_map(|r| r.ratio).collect();
    let exact: Vec<&&Fig5Row> = reached.iter().filter(|r| r.bound_exact).collect();
    let (n_trend, n_falling) = count_falling(&trend_curves(rows));
    let all60: Vec<Vec<&Fig5Row>> = curves(rows)
        .into_iter()
        .filter(|c| c[0].alpha_deg <= TREND_MAX_ALPHA)
        .collect();
    let (curves_60, falling_60) = count_falling(&all60);
    Fig5Summary {
        runs: rows.len(),
        reached: reached.len(),
        max_offset: rows.iter().map(|r| r.max_offset).fold(0.0, f64::max),
        mean_ratio: mean(&ratios),
        max_ratio: ratios.iter().copied().fold(0.0, f64::max),
        exact_instances: exact.len(),
        mean_steps_above_exact: mean(
            &exact
                .iter()
                .map(|r| r.finish_time.unwrap_or(0) as f64 - r.lower_bound)
                .collect::<Vec<_>>(),
        ),
        trend_curves: n_trend,
        trend_falling: n_falling,
        trend_share: if n_trend == 0 {
            f64::NAN
        } else {
            n_falling as f64 / n_trend as f64
        },
        curves_60,
        falling_60,
    }
}

fn mean(v: &[f64]) -> f64 {
    if v.is_empty() {
        f64::NAN
    } else {
        v.iter().sum::<f64>() / v.len() as f64
    }
}

/// A figure's runs: the instance, the policies' names and the recorded traces.
#[derive(Debug, Clone)]
pub struct FigureRun {
    /// File stem, e.g. `fig3_L200`.
    pub name: String,
    /// Caption.
    pub title: String,
    /// The instance.
    pub instance: Fig2,
    /// The summary of the run.
    pub summary: RunSummary,
    /// Its trace.
    pub trace: Trace,
}

fn figure_run(
    name: &str,
    title: String,
    inst: Fig2,
    mut a: impl Policy,
    mut b: impl Policy,
) -> Result<FigureRun, SimError> {
    let mut trace = Trace::default();
    let summary = run_policies(
        &inst.instance()?,
        &SimConfig::default(),
        [&mut a, &mut b],
        &mut trace,
    )?
    .checked()?
    .summary;
    Ok(FigureRun {
        name: name.into(),
        title,
        instance: inst,
        summary,
        trace,
    })
}

/// The runs drawn in Fig. 3, 4 and 6 of the paper.
pub fn figure_runs(params: &Alg1Params) -> Result<Vec<FigureRun>, SimError> {
    let mut out = Vec::new();
    for (fig, k) in [("fig3", 1.0), ("fig4", 3.0)] {
        for length in [200.0, 400.0] {
            let inst = Fig2::paper(30.0, length, k);
            let (a, b) = alg1_pair(&inst, params);
            out.push(figure_run(
                &format!("{fig}_L{length}"),
                format!("ALG1, k = {k}, alpha = 30, L = {length}"),
                inst,
                a,
                b,
            )?);
        }
    }
    let inst = Fig2::paper(30.0, 200.0, 1.0 / 3.0);
    let (a, b) = alg1_pair(&inst, params);
    out.push(figure_run(
        "fig6_alg1",
        "ALG1, k = 1/3, alpha = 30, L = 200".into(),
        inst,
        a,
        b,
    )?);
    let (a, b) = alg2_pair(&inst, params, 3.0);
    out.push(figure_run(
        "fig6_alg2",
        "ALG2 with k* = 3, k = 1/3, alpha = 30, L = 200".into(),
        inst,
        a,
        b,
    )?);
    Ok(out)
}

/// Everything `ladder reproduce` computes for paper Sec. 3.
#[derive(Debug, Clone)]
pub struct Section3 {
    /// The checked claims.
    pub claims: Vec<Claim>,
    /// The Fig. 5 sweep.
    pub fig5: Vec<Fig5Row>,
    /// Its summary.
    pub fig5_summary: Fig5Summary,
    /// The runs of Fig. 3, 4 and 6.
    pub figures: Vec<FigureRun>,
}

fn finish(run: &FigureRun) -> Result<f64, SimError> {
    run.summary
        .outcome
        .finish_time()
        .map(|t| t as f64)
        .ok_or_else(|| {
            SimError::Model(ModelError::Invalid {
                field: format!("{} outcome ({})", run.name, run.summary.outcome),
                expected: "a run that reaches the goal",
                value: f64::NAN,
            })
        })
}

/// Runs the experiments of paper Sec. 3.2 and checks its claims.
pub fn section3(params: &Alg1Params) -> Result<Section3, SimError> {
    let figures = figure_runs(params)?;
    let by_name = |n: &str| {
        figures
            .iter()
            .find(|f| f.name == n)
            .expect("figure run exists")
    };
    let mut claims = Vec::new();
    for (id, name, paper) in [
        ("alg1.a30.L200.k1", "fig3_L200", 205.0),
        ("alg1.a30.L200.k3", "fig4_L200", 201.0),
        ("alg1.a30.L400.k1", "fig3_L400", 404.0),
        ("alg1.a30.L400.k3", "fig4_L400", 401.0),
    ] {
        let run = by_name(name);
        claims.push(Claim::against_paper(
            id,
            &format!("finish time of {}", run.title),
            paper,
            finish(run)?,
            Tolerance::Relative(0.02),
        ));
    }
    let ratio = finish(by_name("fig6_alg2"))? / finish(by_name("fig6_alg1"))?;
    claims.push(Claim::against_paper(
        "alg2.fig6.ratio",
        "finish time of ALG2 (k* = 3) over ALG1, k = 1/3, alpha = 30, L = 200",
        1.26,
        ratio,
        Tolerance::Absolute(0.08),
    ));
    let fig5 = fig5_sweep(params)?;
    let fig5_summary = summarize_fig5(&fig5);
    claims.push(Claim::against_paper(
        "fig5.trend",
        &format!(
            "share of Fig. 5 curves (alpha <= 60, both L, bound not exact: {} curves) whose finish time falls strictly somewhere and never rises as k grows 1..5",
            fig5_summary.trend_curves
        ),
        1.0,
        fig5_summary.trend_share,
        Tolerance::Absolute(0.0),
    ));
    Ok(Section3 {
        claims,
        fig5,
        fig5_summary,
        figures,
    })
}
