//! `ladder reproduce`: every experiment of the paper that exists so far, its
//! claims checked, and its figures and tables written on request.
//!
//! Everything is computed before anything is written, so a failure leaves no
//! partial output.

use crate::experiments::{Claim, Fig5Row, Section3, section3};
use crate::policy::Alg1Params;
use crate::render::{LineChart, MotionFigure, Series, line_chart_svg, motion_svg};
use crate::sim::SimError;
use crate::study::{CornerFigure, Section4, StudyParams, SuccessRow, section4};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A claim flattened for JSON and CSV: the tolerance as a number and its kind.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimRecord {
    /// Stable identifier.
    pub id: String,
    /// The paper's value, `null` when the paper gives none.
    pub paper: Option<f64>,
    /// Our value.
    pub measured: f64,
    /// The tolerance value.
    pub tolerance: f64,
    /// `relative` or `absolute`.
    pub tolerance_kind: &'static str,
    /// Whether the claim holds.
    pub holds: bool,
    /// What is measured.
    pub description: String,
}

impl From<&Claim> for ClaimRecord {
    fn from(c: &Claim) -> Self {
        ClaimRecord {
            id: c.id.clone(),
            paper: c.paper,
            measured: c.measured,
            tolerance: c.tolerance.value(),
            tolerance_kind: match c.tolerance {
                crate::experiments::Tolerance::Relative(_) => "relative",
                crate::experiments::Tolerance::Absolute(_) => "absolute",
            },
            holds: c.holds,
            description: c.description.clone(),
        }
    }
}

/// Errors of `reproduce`.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// An experiment could not be set up.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// An output file could not be written.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
}

/// The results of every experiment.
#[derive(Debug, Clone)]
pub struct Report {
    /// Paper Sec. 3: ALG1 and ALG2 in free space.
    pub section3: Section3,
    /// Paper Sec. 4: ALG3 through the corridor's corner.
    pub section4: Section4,
}

/// Runs every experiment.
///
/// ```no_run
/// let report = ladder::reproduce::reproduce().unwrap();
/// assert!(report.claims().iter().all(|c| c.holds));
/// ```
pub fn reproduce() -> Result<Report, ReproduceError> {
    Ok(Report {
        section3: section3(&Alg1Params::default())?,
        section4: section4(&StudyParams::default())?,
    })
}

impl Report {
    /// Every claim, in a stable order.
    pub fn claims(&self) -> Vec<&Claim> {
        self.section3
            .claims
            .iter()
            .chain(&self.section4.claims)
            .collect()
    }

    /// The claims as records.
    pub fn records(&self) -> Vec<ClaimRecord> {
        self.claims().into_iter().map(ClaimRecord::from).collect()
    }

    /// Whether every claim holds.
    pub fn all_hold(&self) -> bool {
        self.claims().iter().all(|c| c.holds)
    }

    /// The claims as a fixed-width text table, followed by summary lines.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(
            s,
            "{:<24} {:>9} {:>11} {:>9}  holds",
            "claim", "paper", "measured", "tolerance"
        );
        for c in self.claims() {
            let paper = c.paper.map_or("-".to_string(), |p| format!("{p}"));
            let _ = writeln!(
                s,
                "{:<24} {:>9} {:>11} {:>9}  {}",
                c.id,
                paper,
                format_measured(c.measured),
                c.tolerance.to_string(),
                if c.holds { "yes" } else { "NO" }
            );
        }
        let f = &self.section3.fig5_summary;
        let _ = writeln!(
            s,
            "\nFig. 5 sweep (ALG1, {} runs): {} reached, max offset {:.3}, mean ratio to the lower bound {:.4} (max {:.4}); \
             bound exact on {} instances, ALG1 {:.2} steps above it on average",
            f.runs,
            f.reached,
            f.max_offset,
            f.mean_ratio,
            f.max_ratio,
            f.exact_instances,
            f.mean_steps_above_exact
        );
        let _ = writeln!(
            s,
            "\nSec. 4 study (ALG3, {} runs, 100 pairs per variant and length): success rate and failures (offset / robot-wall / ladder-wall / step-limit)",
            self.section4.records.len()
        );
        for r in &self.section4.table {
            let _ = writeln!(
                s,
                "  {:<12} l = {}: {:.2}  ({} / {} / {} / {})",
                r.variant.id(),
                r.ladder,
                r.rate,
                r.offset,
                r.robot_wall,
                r.ladder_wall,
                r.step_limit
            );
        }
        s
    }

    /// The claims as a JSON array.
    pub fn json(&self) -> String {
        serde_json::to_string_pretty(&self.records()).expect("claims serialize")
    }

    /// Writes `claims.csv`, `fig5.csv`, the motion figures (`fig3_L200.svg`, ...),
    /// the Fig. 5 curves (`fig5_L200.svg`, `fig5_L400.svg`), the Sec. 4
    /// success table (`alg3_success.csv`) and the Fig. 7-like run
    /// (`fig7_corner.svg`) into `dir`, creating it if needed. Returns the files written.
    pub fn write_out(&self, dir: &Path) -> Result<Vec<PathBuf>, ReproduceError> {
        let mut files: Vec<(PathBuf, String)> = Vec::new();
        let mut claims_csv = String::from("id,paper,measured,tolerance,tolerance_kind,holds\n");
        for r in self.records() {
            let _ = writeln!(
                claims_csv,
                "{},{},{},{},{},{}",
                r.id,
                r.paper.map_or(String::new(), |p| p.to_string()),
                r.measured,
                r.tolerance,
                r.tolerance_kind,
                r.holds
            );
        }
        files.push((dir.join("claims.csv"), claims_csv));
        files.push((dir.join("fig5.csv"), fig5_csv(&self.section3.fig5)));
        for length in [200.0, 400.0] {
            files.push((
                dir.join(format!("fig5_L{length}.svg")),
                fig5_chart(&self.section3.fig5, length),
            ));
        }
        for run in &self.section3.figures {
            let inst = run.instance.instance().map_err(SimError::from)?;
            let svg = motion_svg(&MotionFigure::new(
                format!("{}: {} ({})", run.name, run.title, run.summary.outcome),
                &inst.pair,
                &run.trace,
                inst.goal,
            ));
            files.push((dir.join(format!("{}.svg", run.name)), svg));
        }
        files.push((
            dir.join("alg3_success.csv"),
            success_csv(&self.section4.table),
        ));
        files.push((
            dir.join(format!("{}.svg", self.section4.figure.name)),
            corner_svg(&self.section4.figure),
        ));
        std::fs::create_dir_all(dir).map_err(|source| ReproduceError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
        let mut written = Vec::new();
        for (path, content) in files {
            std::fs::write(&path, content).map_err(|source| ReproduceError::Io {
                path: path.clone(),
                source,
            })?;
            written.push(path);
        }
        Ok(written)
    }
}

fn format_measured(x: f64) -> String {
    if x.fract() == 0.0 {
        format!("{x}")
    } else {
        format!("{x:.4}")
    }
}

/// The Sec. 4 success table as CSV.
///
/// ```
/// let csv = ladder::reproduce::success_csv(&[]);
/// assert_eq!(csv, "variant,ladder,runs,rate,offset,robot_wall,ladder_wall,step_limit\n");
/// ```
pub fn success_csv(rows: &[SuccessRow]) -> String {
    let mut s = String::from("variant,ladder,runs,rate,offset,robot_wall,ladder_wall,step_limit\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{}",
            r.variant.id(),
            r.ladder,
            r.runs,
            r.rate,
            r.offset,
            r.robot_wall,
            r.ladder_wall,
            r.step_limit
        );
    }
    s
}

/// A corridor run drawn like the paper's Fig. 7: the walls, the robots and
/// the ladder every few steps, and the intended paths as small circles. The
/// dashed pose is the last one of the run (the goals lie far down the right
/// leg; the run ends when both robots are past the corner).
///
/// ```
/// use ladder::study::{corner_run, StudyParams};
/// let run = corner_run(&StudyParams::default(), "out-high-low-high".parse().unwrap(),
///     "out-low-low-nonlinear".parse().unwrap(), 400.0).unwrap();
/// let svg = ladder::reproduce::corner_svg(&run);
/// assert!(svg.starts_with("<svg") && svg.contains("corner"));
/// ```
pub fn corner_svg(fig: &CornerFigure) -> String {
    let mut m = MotionFigure::new(
        format!("{} ({})", fig.title, fig.summary.outcome),
        &fig.instance.pair,
        &fig.trace,
        fig.trace
            .steps
            .last()
            .map_or(fig.instance.goal, |s| crate::model::PairState {
                pos: s.pos,
            }),
    );
    m.obstacles = fig.walls.clone();
    m.paths = fig.paths.to_vec();
    m.every = (fig.trace.steps.len() / 16).max(1);
    motion_svg(&m)
}

/// The Fig. 5 sweep as CSV.
pub fn fig5_csv(rows: &[Fig5Row]) -> String {
    let mut s =
        String::from("L,alpha,k,outcome,finish_time,max_offset,lower_bound,ratio,bound_exact\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{:.6},{:.6},{},{}",
            r.length,
            r.alpha_deg,
            r.k,
            r.outcome,
            r.finish_time.map_or(String::new(), |t| t.to_string()),
            r.max_offset,
            r.lower_bound,
            r.ratio.map_or(String::new(), |x| format!("{x:.6}")),
            r.bound_exact
        );
    }
    s
}

/// The finish-time curves of Fig. 5 for one L, one series per k.
pub fn fig5_chart(rows: &[Fig5Row], length: f64) -> String {
    let mut series = Vec::new();
    for k in 1..=5 {
        let k = f64::from(k);
        series.push(Series {
            name: format!("k = {k}"),
            points: rows
                .iter()
                .filter(|r| r.length == length && r.k == k)
                .map(|r| (r.alpha_deg, r.finish_time.map_or(f64::NAN, |t| t as f64)))
                .collect(),
        });
    }
    series.push(Series {
        name: "lower bound".into(),
        points: rows
            .iter()
            .filter(|r| r.length == length && r.k == 1.0)
            .map(|r| (r.alpha_deg, r.lower_bound))
            .collect(),
    });
    line_chart_svg(&LineChart {
        title: format!("Fig. 5: finish times of ALG1, L = {length}"),
        x_label: "alpha (degrees)".into(),
        y_label: "finish time".into(),
        series,
    })
}
