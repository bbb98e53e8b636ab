//! The paper's experiments and the claims `ladder reproduce` checks.
//!
//! Each claim has a stable id, the paper's value (or `None` where the claim
//! is ours), the measured value, a tolerance and whether it holds. Claims of
//! paper Sec. 3.2:
//!
//! | id | paper | tolerance |
//! |---|---|---|
//! | `alg1.a30.L200.k1` | 205 | 2 % |
//! | `alg1.a30.L200.k3` | 201 | 2 % |
//! | `alg1.a30.L400.k1` | 404 | 2 % |
//! | `alg1.a30.L400.k3` | 401 | 2 % |
//! | `alg2.fig6.ratio` | 1.26 ("almost 26 % greater") | 0.08 |
//! | `fig5.trend` | 1 (all curves with alpha <= 45 fall as k grows) | 0 |

use crate::model::ModelError;
use crate::policy::{Alg1, Alg1Params, Alg2, Policy};
use crate::scenario::Fig2;
use crate::sim::{NoObserver, RunSummary, SimConfig, SimError, Trace, run, simulate};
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
    /// use ladder::experiments::Tolerance;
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

/// One checked claim.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Claim {
    /// Stable identifier, e.g. `alg1.a30.L200.k1`.
    pub id: String,
    /// What is measured, in words.
    pub description: String,
    /// The paper's value; `None` for claims the paper does not quantify.
    pub paper: Option<f64>,
    /// Our value.
    pub measured: f64,
    /// The accepted deviation.
    pub tolerance: Tolerance,
    /// Whether the claim holds.
    pub holds: bool,
}

impl Claim {
    /// A claim against a paper value; `holds` is computed from the tolerance.
    ///
    /// ```
    /// use ladder::experiments::{Claim, Tolerance};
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
        Claim {
            id: id.into(),
            description: description.into(),
            paper: Some(paper),
            measured,
            tolerance,
            holds: tolerance.accepts(paper, measured),
        }
    }
}

/// Runs ALG1 on a Fig. 2 instance (both robots know both speeds).
///
/// ```
/// use ladder::experiments::run_alg1;
/// use ladder::scenario::Fig2;
/// let s = run_alg1(&Fig2::paper(30.0, 400.0, 3.0), &Default::default()).unwrap();
/// assert!(s.outcome.finish_time().is_some());
/// ```
pub fn run_alg1(inst: &Fig2, params: &Alg1Params) -> Result<RunSummary, SimError> {
    let (mut a, mut b) = alg1_pair(inst, params);
    run(
        &inst.instance()?,
        &SimConfig::default(),
        [&mut a, &mut b],
        &mut NoObserver,
    )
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
/// use ladder::experiments::alg2_pair;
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
/// assert_eq!(ladder::experiments::fig5_instances().len(), 2 * 19 * 5);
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
    /// Share of (L, alpha) curves with alpha <= 45 whose finish time does not grow from k to k+1.
    pub falling_share_45: f64,
    /// The same share for alpha <= 60 (the paper's wording).
    pub falling_share_60: f64,
}

/// Summarizes a sweep.
pub fn summarize_fig5(rows: &[Fig5Row]) -> Fig5Summary {
    let reached: Vec<&Fig5Row> = rows.iter().filter(|r| r.finish_time.is_some()).collect();
    let ratios: Vec<f64> = reached.iter().filter_map(|r| r.ratio).collect();
    let exact: Vec<&&Fig5Row> = reached.iter().filter(|r| r.bound_exact).collect();
    let falling = |max_alpha: f64| {
        let mut curves = 0usize;
        let mut falling = 0usize;
        for length in [200.0, 400.0] {
            let mut alphas: Vec<f64> = rows
                .iter()
                .filter(|r| r.length == length && r.alpha_deg <= max_alpha)
                .map(|r| r.alpha_deg)
                .collect();
            alphas.dedup();
            for a in alphas {
                let mut curve: Vec<&Fig5Row> = rows
                    .iter()
                    .filter(|r| r.length == length && r.alpha_deg == a)
                    .collect();
                curve.sort_by(|x, y| x.k.total_cmp(&y.k));
                curves += 1;
                let ok = curve
                    .windows(2)
                    .all(|w| match (w[0].finish_time, w[1].finish_time) {
                        (Some(t0), Some(t1)) => t1 <= t0,
                        _ => false,
                    });
                falling += usize::from(ok);
            }
        }
        if curves == 0 {
            0.0
        } else {
            falling as f64 / curves as f64
        }
    };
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
        falling_share_45: falling(45.0),
        falling_share_60: falling(60.0),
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
    let (summary, trace) = simulate(&inst.instance()?, &SimConfig::default(), [&mut a, &mut b])?;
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
        "share of Fig. 5 curves (alpha <= 45, both L) whose finish time falls as k grows 1..5",
        1.0,
        fig5_summary.falling_share_45,
        Tolerance::Absolute(0.0),
    ));
    Ok(Section3 {
        claims,
        fig5,
        fig5_summary,
        figures,
    })
}
