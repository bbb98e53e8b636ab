//! `ladder reproduce`: every experiment of the paper that exists so far, its
//! claims checked, and its figures and tables written on request.
//!
//! Everything is computed before anything is written, so a failure leaves no
//! partial output.

use crate::output::render::{LineChart, MotionFigure, Series, line_chart_svg, motion_svg};
use crate::paper::sec3::{
    Bar, Claim, Expected, Fig5Row, Section3, Tolerance, section3, short_number,
};
use crate::paper::sec4::{CornerFigure, Section4, StudyParams, SuccessRow, section4};
use crate::paper::sec5::{CaseRecord, Comparison, compare};
use crate::policy::Alg1Params;
use crate::sim::SimError;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A claim flattened for JSON and CSV: the stable record of `ladder
/// reproduce --json`, one object per claim, in this field order:
///
/// | field | type | what |
/// |---|---|---|
/// | `id` | string | stable identifier, e.g. `alg3.l480.all` |
/// | `paper` | number or `null` | the paper's value; `null` for our own bars |
/// | `measured` | number or `null` | our value, the mean over seeds where seeds are involved; `null` where a run it needs did not finish |
/// | `spread` | `[min, max]` or `null` | smallest and largest value over the seeds; `null` for claims that involve no seeds |
/// | `bar` | object | what is checked: `kind` (`relative`, `absolute`, `at_least`, `at_most`, `below`, `reached`, `not_reached`), `value` (the tolerance or the bar's number; `null` for `reached`, `not_reached`), `text` (as the table prints it: `2%`, `±0.15`, `>= 500`, `< ALG1's 1.0152`, `reached`) |
/// | `tolerance` | number or `null` | the tolerance of `relative` and `absolute` bars (kept from the first format) |
/// | `tolerance_kind` | string or `null` | `relative` or `absolute` for those bars |
/// | `expected` | string | `holds`, or `deviates` for a known deviation |
/// | `deviation_reason` | string or `null` | the one-line reason of a known deviation |
/// | `holds` | bool | whether `measured` passes the bar |
/// | `as_expected` | bool | `holds` equals (`expected` = `holds`); `reproduce` exits 1 if any is false |
/// | `description` | string | what is measured, in words |
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClaimRecord {
    /// Stable identifier.
    pub id: String,
    /// The paper's value, `null` when the paper gives none.
    pub paper: Option<f64>,
    /// Our value (`null` for NaN).
    pub measured: f64,
    /// `[min, max]` over seeds.
    pub spread: Option<[f64; 2]>,
    /// The bar.
    pub bar: BarRecord,
    /// The tolerance value, for tolerance bars.
    pub tolerance: Option<f64>,
    /// `relative` or `absolute`, for tolerance bars.
    pub tolerance_kind: Option<&'static str>,
    /// `holds` or `deviates`.
    pub expected: &'static str,
    /// The reason of a known deviation.
    pub deviation_reason: Option<String>,
    /// Whether the claim holds.
    pub holds: bool,
    /// Whether it came out as expected.
    pub as_expected: bool,
    /// What is measured.
    pub description: String,
}

/// The bar of a [`ClaimRecord`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BarRecord {
    /// `relative`, `absolute`, `at_least`, `at_most`, `below`, `reached` or `not_reached`.
    pub kind: &'static str,
    /// The tolerance or the bar's number.
    pub value: Option<f64>,
    /// The bar as the table prints it.
    pub text: String,
}

impl From<&Bar> for BarRecord {
    fn from(b: &Bar) -> Self {
        let (kind, value) = match b {
            Bar::Paper(Tolerance::Relative(v)) => ("relative", Some(*v)),
            Bar::Paper(Tolerance::Absolute(v)) => ("absolute", Some(*v)),
            Bar::AtLeast(v) => ("at_least", Some(*v)),
            Bar::AtMost(v) => ("at_most", Some(*v)),
            Bar::Below { value, .. } => ("below", Some(*value)),
            Bar::Reached => ("reached", None),
            Bar::NotReached => ("not_reached", None),
        };
        BarRecord {
            kind,
            value,
            text: b.to_string(),
        }
    }
}

impl From<&Claim> for ClaimRecord {
    fn from(c: &Claim) -> Self {
        let bar = BarRecord::from(&c.bar);
        let is_tolerance = matches!(c.bar, Bar::Paper(_));
        ClaimRecord {
            id: c.id.clone(),
            paper: c.paper,
            measured: c.measured,
            spread: c.spread,
            tolerance: if is_tolerance { bar.value } else { None },
            tolerance_kind: is_tolerance.then_some(bar.kind),
            bar,
            expected: match c.expected {
                Expected::Holds => "holds",
                Expected::Deviates(_) => "deviates",
            },
            deviation_reason: match &c.expected {
                Expected::Holds => None,
                Expected::Deviates(r) => Some(r.clone()),
            },
            holds: c.holds,
            as_expected: c.as_expected(),
            description: c.description.clone(),
        }
    }
}

/// The exit code of `ladder reproduce` for `claims`: 0 when every claim
/// came out as expected, 1 when a claim expected to hold does not, or a
/// known deviation holds (then its mark must go).
///
/// ```
/// use ladder::paper::sec3::{Bar, Claim};
/// use ladder::paper::reproduce::exit_code;
/// let ok = Claim::new("a", "", None, 520.0, Bar::AtLeast(500.0));
/// let marked = Claim::new("b", "", None, 400.0, Bar::AtLeast(500.0)).known_deviation("too short");
/// assert_eq!(exit_code(&[&ok, &marked]), 0);
/// ```
pub fn exit_code(claims: &[&Claim]) -> u8 {
    u8::from(!claims.iter().all(|c| c.as_expected()))
}

/// Errors of `reproduce`.
#[derive(Debug, thiserror::Error)]
pub enum ReproduceError {
    /// An experiment could not be set up.
    #[error(transparent)]
    Sim(#[from] SimError),
    /// A shipped scenario does not load (a defect of the build, never of input).
    #[error("scenario {0}: {1}")]
    Scenario(String, String),
    /// An output file could not be written.
    #[error("{path}: {error}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The operating system's error (shown in the message, not chained
        /// as a source, so that it is printed once).
        error: std::io::Error,
    },
}

impl ReproduceError {
    /// Whether the error is a run that the harness's independent check
    /// rejected ([`SimError::InvalidRun`]): `ladder reproduce` then exits 1,
    /// as for a claim that does not hold, not 2 (bad input).
    ///
    /// ```
    /// use ladder::paper::reproduce::ReproduceError;
    /// use ladder::sim::SimError;
    /// assert!(ReproduceError::Sim(SimError::InvalidRun("x".into())).is_invalid_run());
    /// assert!(!ReproduceError::Scenario("fig8".into(), "x".into()).is_invalid_run());
    /// ```
    pub fn is_invalid_run(&self) -> bool {
        matches!(self, ReproduceError::Sim(SimError::InvalidRun(_)))
    }
}

/// The results of every experiment.
#[derive(Debug, Clone)]
pub struct Report {
    /// Paper Sec. 3: ALG1 and ALG2 in free space.
    pub section3: Option<Section3>,
    /// Paper Sec. 4: ALG3 through the corridor's corner.
    pub section4: Option<Section4>,
    /// Paper Sec. 5 made real: search against the vector algorithms.
    pub search: Option<Comparison>,
}

/// Which parts of the report to compute.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Sections {
    /// Paper Sec. 3 (ALG1, ALG2; about a second).
    pub sec3: bool,
    /// Paper Sec. 4 (the ALG3 study; seconds).
    pub sec4: bool,
    /// The search comparison (minutes).
    pub search: bool,
}

impl Sections {
    /// Everything (the default of `ladder reproduce`).
    pub const ALL: Sections = Sections {
        sec3: true,
        sec4: true,
        search: true,
    };

    /// Parses a comma-separated list of `sec3`, `sec4`, `search`.
    ///
    /// ```
    /// use ladder::paper::reproduce::Sections;
    /// assert_eq!(Sections::parse("sec3,search").unwrap(), Sections { sec3: true, sec4: false, search: true });
    /// assert!(Sections::parse("sec5").is_err());
    /// ```
    pub fn parse(list: &str) -> Result<Sections, String> {
        let mut s = Sections {
            sec3: false,
            sec4: false,
            search: false,
        };
        for part in list.split(',').map(str::trim) {
            match part {
                "sec3" => s.sec3 = true,
                "sec4" => s.sec4 = true,
                "search" => s.search = true,
                other => {
                    return Err(format!(
                        "unknown section `{other}`: expected sec3, sec4 or search"
                    ));
                }
            }
        }
        Ok(s)
    }
}

/// Runs every experiment.
///
/// ```no_run
/// let report = ladder::paper::reproduce::reproduce().unwrap();
/// assert!(report.claims().iter().all(|c| c.as_expected()));
/// ```
pub fn reproduce() -> Result<Report, ReproduceError> {
    reproduce_sections(Sections::ALL)
}

/// Runs the chosen parts of the report.
pub fn reproduce_sections(which: Sections) -> Result<Report, ReproduceError> {
    // The sections are independent; running the search comparison beside
    // the others keeps both cores busy at the tails of each (the results do
    // not depend on it: every run is deterministic).
    let (vector, search) = rayon::join(
        || -> Result<_, SimError> {
            let s3 = which
                .sec3
                .then(|| section3(&Alg1Params::default()))
                .transpose()?;
            let s4 = which
                .sec4
                .then(|| section4(&StudyParams::default()))
                .transpose()?;
            Ok((s3, s4))
        },
        || which.search.then(compare).transpose(),
    );
    let (section3, section4) = vector?;
    Ok(Report {
        section3,
        section4,
        search: search?,
    })
}

impl Report {
    /// Every claim, in a stable order.
    pub fn claims(&self) -> Vec<&Claim> {
        let none: &[Claim] = &[];
        let c3 = self.section3.as_ref().map_or(none, |x| &x.claims);
        let c4 = self.section4.as_ref().map_or(none, |x| &x.claims);
        let c5 = self.search.as_ref().map_or(none, |x| &x.claims);
        c3.iter().chain(c4).chain(c5).collect()
    }

    /// The claims as records.
    pub fn records(&self) -> Vec<ClaimRecord> {
        self.claims().into_iter().map(ClaimRecord::from).collect()
    }

    /// Whether every claim came out as expected (see [`exit_code`]).
    pub fn as_expected(&self) -> bool {
        self.exit_code() == 0
    }

    /// The exit code of `ladder reproduce` (see [`exit_code`]).
    pub fn exit_code(&self) -> u8 {
        exit_code(&self.claims())
    }

    /// The claims as a fixed-width text table, followed by summary lines.
    pub fn table(&self) -> String {
        let mut s = String::new();
        let claims = self.claims();
        let w = claims.iter().map(|c| c.id.len()).max().unwrap_or(0).max(5);
        let _ = writeln!(
            s,
            "{:<w$} {:>6} {:>9}  {:<12} {:<16} holds",
            "claim", "paper", "measured", "spread", "bar"
        );
        for c in &claims {
            let paper = c.paper.map_or("-".to_string(), short_number);
            // Spreads are of success rates over 100 pairs: two decimals are exact.
            let spread = c
                .spread
                .map_or("-".to_string(), |[lo, hi]| format!("{lo:.2}..{hi:.2}"));
            let _ = writeln!(
                s,
                "{:<w$} {:>6} {:>9}  {:<12} {:<16} {}",
                c.id,
                paper,
                format_measured(c.measured),
                spread,
                c.bar.to_string(),
                c.verdict()
            );
        }
        let unexpected = claims.iter().filter(|c| !c.as_expected()).count();
        let deviations = claims
            .iter()
            .filter(|c| matches!(c.expected, Expected::Deviates(_)))
            .count();
        let _ = writeln!(
            s,
            "\nclaims: {}, holding: {}, known deviations: {}, not as expected: {} (exit 1 if any)",
            claims.len(),
            claims.iter().filter(|c| c.holds).count(),
            deviations,
            unexpected
        );
        if let Some(sec3) = &self.section3 {
            let f = &sec3.fig5_summary;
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
        }
        if let Some(sec4) = &self.section4 {
            let table_runs: usize = sec4.table.iter().map(|r| r.runs).sum();
            let _ = writeln!(
                s,
                "\nSec. 4 study (ALG3) on seed {} ({table_runs} runs, 100 pairs per variant and length): success rate and failures\n\n{}",
                sec4.table_seed,
                crate::paper::sec4::table_markdown(&sec4.table),
            );
            let cells: Vec<String> = crate::paper::sec4::CLAIM_CELLS
                .iter()
                .map(|(v, l)| format!("{} {l}", v.id()))
                .collect();
            let _ = writeln!(
                s,
                "\nSec. 4 claims: success rates per seed (never used in calibration; {} runs in all), {}:",
                sec4.records.len(),
                cells.join(" / ")
            );
            for &seed in &sec4.claim_seeds {
                let rates: Vec<String> = crate::paper::sec4::CLAIM_CELLS
                    .iter()
                    .map(|&(v, l)| {
                        sec4.claim_rows
                            .iter()
                            .find(|r| r.seed == seed && r.variant == v && r.ladder == l)
                            .map_or("-".into(), |r| format!("{:.2}", r.rate))
                    })
                    .collect();
                let _ = writeln!(s, "  seed {seed}: {}", rates.join(" / "));
            }
        }
        if let Some(search) = &self.search {
            let (n, alg1, srch) = crate::paper::sec5::steps_above_exact(&search.fig5);
            let _ = writeln!(
                s,
                "\nFig. 5 grid, where the lower bound is the exact optimum ({n} instances): ALG1 {alg1:.2} steps above it on average, the default search {srch:.2}"
            );
            let _ = writeln!(
                s,
                "\nSearch against the vector algorithms (planning time per move over both robots, ms; expansions per move; /bound: over the admissible lower bound PairLowerBound, docs/lower-bound.md; /old: over the older, decoupled PairBound; stall: share of stalled steps):"
            );
            let _ = writeln!(
                s,
                "  {:<15} {:<26} {:<11} {:>6} {:>7} {:>7} {:>6} {:>8} {:>8} {:>8} {:>8}",
                "scenario",
                "driver",
                "outcome",
                "finish",
                "/bound",
                "/old",
                "stall",
                "median",
                "p99",
                "max",
                "exp/move"
            );
            for r in self.search_records() {
                let p = r.planning.unwrap_or_default();
                let opt = |x: Option<f64>| x.map_or("-".to_string(), |v| format!("{v:.3}"));
                let _ = writeln!(
                    s,
                    "  {:<15} {:<26} {:<11} {:>6} {:>7} {:>7} {:>6} {:>8} {:>8} {:>8} {:>8}",
                    r.scenario,
                    r.driver,
                    r.outcome,
                    r.finish_time.map_or("-".to_string(), |t| t.to_string()),
                    opt(r.ratio_to_bound),
                    opt(r.finish_time.map(|t| t as f64 / r.pair_bound)),
                    r.stalled
                        .map_or("-".to_string(), |x| format!("{:.1}%", 100.0 * x)),
                    if r.planning.is_some() {
                        format!("{:.3}", p.median_ms)
                    } else {
                        "-".into()
                    },
                    if r.planning.is_some() {
                        format!("{:.3}", p.p99_ms)
                    } else {
                        "-".into()
                    },
                    if r.planning.is_some() {
                        format!("{:.3}", p.max_ms)
                    } else {
                        "-".into()
                    },
                    if r.planning.is_some() {
                        format!("{:.1}", p.mean_expansions)
                    } else {
                        "-".into()
                    },
                );
            }
        }
        s
    }

    /// Every record of the search comparison, in a stable order.
    pub fn search_records(&self) -> Vec<&CaseRecord> {
        let Some(c) = &self.search else {
            return Vec::new();
        };
        c.obstacle_runs
            .iter()
            .chain(&c.corridor_runs)
            .chain(&c.map_runs)
            .chain(&c.fig6_runs)
            .map(|r| &r.record)
            .collect()
    }

    /// The claims as a JSON array.
    pub fn json(&self) -> String {
        serde_json::to_string_pretty(&self.records()).expect("claims serialize")
    }

    /// Writes `claims.csv`, `claims.json` (what `--json` prints), `fig5.csv`, the motion figures (`fig3_L200.svg`, ...),
    /// the Fig. 5 curves (`fig5_L200.svg`, `fig5_L400.svg`), the Sec. 4
    /// success table (`alg3_success.csv`) and the Fig. 7-like run
    /// (`fig7_corner.svg`) into `dir`, creating it if needed. Returns the files written.
    pub fn write_out(&self, dir: &Path) -> Result<Vec<PathBuf>, ReproduceError> {
        let mut files: Vec<(PathBuf, String)> = Vec::new();
        let mut claims_csv = String::from(
            "id,paper,measured,spread_min,spread_max,bar_kind,bar_value,expected,holds,as_expected\n",
        );
        let num = |x: f64| {
            if x.is_nan() {
                String::new()
            } else {
                x.to_string()
            }
        };
        for r in self.records() {
            let _ = writeln!(
                claims_csv,
                "{},{},{},{},{},{},{},{},{},{}",
                r.id,
                r.paper.map_or(String::new(), num),
                num(r.measured),
                r.spread.map_or(String::new(), |[lo, _]| num(lo)),
                r.spread.map_or(String::new(), |[_, hi]| num(hi)),
                r.bar.kind,
                r.bar.value.map_or(String::new(), num),
                r.expected,
                r.holds,
                r.as_expected
            );
        }
        files.push((dir.join("claims.csv"), claims_csv));
        files.push((dir.join("claims.json"), self.json()));
        if let Some(sec3) = &self.section3 {
            files.push((dir.join("fig5.csv"), fig5_csv(&sec3.fig5)));
            for length in [200.0, 400.0] {
                files.push((
                    dir.join(format!("fig5_L{length}.svg")),
                    fig5_chart(&sec3.fig5, length),
                ));
            }
            for run in &sec3.figures {
                let inst = run.instance.instance().map_err(SimError::from)?;
                let svg = motion_svg(&MotionFigure::new(
                    format!("{}: {} ({})", run.name, run.title, run.summary.outcome),
                    &inst.pair,
                    &run.trace,
                    inst.goal,
                ));
                files.push((dir.join(format!("{}.svg", run.name)), svg));
            }
        }
        if let Some(search) = &self.search {
            let mut jsonl = String::new();
            for r in self.search_records() {
                let _ = writeln!(
                    jsonl,
                    "{}",
                    serde_json::to_string(r).expect("records serialize")
                );
            }
            files.push((dir.join("search_vs_vector.jsonl"), jsonl));
            files.push((dir.join("search_fig5.csv"), search_fig5_csv(&search.fig5)));
            for (name, runs) in [
                ("fig8", &search.obstacle_runs),
                ("fig8-rotate", &search.obstacle_runs),
                ("corridor-500", &search.corridor_runs),
            ] {
                let Some(run) = runs
                    .iter()
                    .find(|r| r.record.scenario == name && r.driver.is_default_search())
                else {
                    continue;
                };
                let inst = crate::scenario::file::named(name)
                    .map_err(|e| ReproduceError::Scenario(name.to_string(), e.to_string()))?
                    .instance;
                let mut fig = MotionFigure::new(
                    format!("{name}: distributed LSS-LRTA*(16), {}", run.record.detail),
                    &inst.pair,
                    &run.trace,
                    inst.goal,
                );
                fig.bounds = inst.world.bounds;
                fig.obstacles = inst.world.obstacle_outlines();
                fig.every = (run.trace.steps.len() / 24).max(1);
                files.push((dir.join(format!("search_{name}.svg")), motion_svg(&fig)));
            }
        }
        if let Some(sec4) = &self.section4 {
            files.push((dir.join("alg3_success.csv"), success_csv(&sec4.table)));
            files.push((
                dir.join("alg3_claim_seeds.csv"),
                success_csv(&sec4.claim_rows),
            ));
            files.push((
                dir.join(format!("{}.svg", sec4.figure.name)),
                corner_svg(&sec4.figure),
            ));
        }
        std::fs::create_dir_all(dir).map_err(|error| ReproduceError::Io {
            path: dir.to_path_buf(),
            error,
        })?;
        let mut written = Vec::new();
        for (path, content) in files {
            std::fs::write(&path, content).map_err(|error| ReproduceError::Io {
                path: path.clone(),
                error,
            })?;
            written.push(path);
        }
        Ok(written)
    }
}

/// The Fig. 5 grid of the search comparison as CSV.
pub fn search_fig5_csv(rows: &[crate::paper::sec5::Fig5Pair]) -> String {
    let mut s = String::from("L,alpha,k,alg1,search,lower_bound,bound_exact\n");
    for r in rows {
        let t = |x: Option<u64>| x.map_or(String::new(), |v| v.to_string());
        let _ = writeln!(
            s,
            "{},{},{},{},{},{:.6},{}",
            r.length,
            r.alpha_deg,
            r.k,
            t(r.alg1),
            t(r.search),
            r.lower_bound,
            r.bound_exact
        );
    }
    s
}

fn format_measured(x: f64) -> String {
    if x.is_nan() {
        "-".into()
    } else if x.fract() == 0.0 {
        format!("{x}")
    } else {
        format!("{x:.4}")
    }
}

/// The Sec. 4 success table as CSV.
///
/// ```
/// let csv = ladder::paper::reproduce::success_csv(&[]);
/// assert_eq!(csv, "seed,variant,ladder,runs,rate,offset,robot_wall,ladder_wall,step_limit\n");
/// ```
pub fn success_csv(rows: &[SuccessRow]) -> String {
    let mut s =
        String::from("seed,variant,ladder,runs,rate,offset,robot_wall,ladder_wall,step_limit\n");
    for r in rows {
        let _ = writeln!(
            s,
            "{},{},{},{},{},{},{},{},{}",
            r.seed,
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
/// use ladder::paper::sec4::{corner_run, StudyParams};
/// let run = corner_run(&StudyParams::default(), "out-high-low-high".parse().unwrap(),
///     "out-low-low-nonlinear".parse().unwrap(), 400.0).unwrap();
/// let svg = ladder::paper::reproduce::corner_svg(&run);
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

#[cfg(test)]
mod tests {
    use super::*;

    fn holding() -> Claim {
        Claim::new("a", "holds", None, 520.0, Bar::AtLeast(500.0))
    }

    fn failing() -> Claim {
        Claim::new("b", "fails", None, 480.0, Bar::AtLeast(500.0))
    }

    #[test]
    fn exit_code_is_0_when_every_claim_comes_out_as_expected() {
        let marked = failing().known_deviation("known");
        assert_eq!(exit_code(&[&holding(), &marked]), 0);
        assert_eq!(exit_code(&[]), 0);
        assert_eq!(marked.verdict(), "no (known deviation: known)");
    }

    #[test]
    fn exit_code_is_1_when_a_claim_expected_to_hold_fails() {
        let marked = failing().known_deviation("known");
        assert_eq!(exit_code(&[&holding(), &failing(), &marked]), 1);
        assert_eq!(failing().verdict(), "NO");
    }

    #[test]
    fn exit_code_is_1_when_a_known_deviation_holds() {
        let stale = holding().known_deviation("no longer true");
        assert!(stale.holds && !stale.as_expected());
        assert_eq!(exit_code(&[&holding(), &stale]), 1);
        assert!(
            stale.verdict().contains("remove the mark"),
            "{}",
            stale.verdict()
        );
    }

    #[test]
    fn json_records_carry_bar_spread_and_expectation() {
        let c = Claim::against_paper("g", "gain", 0.25, 0.05, Tolerance::Absolute(0.15))
            .with_spread([-0.02, 0.11])
            .known_deviation("why");
        let v = serde_json::to_value(ClaimRecord::from(&c)).unwrap();
        assert_eq!(v["spread"], serde_json::json!([-0.02, 0.11]));
        assert_eq!(
            v["bar"],
            serde_json::json!({"kind": "absolute", "value": 0.15, "text": "±0.15"})
        );
        assert_eq!(v["tolerance"], 0.15);
        assert_eq!(v["expected"], "deviates");
        assert_eq!(v["deviation_reason"], "why");
        assert_eq!(
            (v["holds"].clone(), v["as_expected"].clone()),
            (false.into(), true.into())
        );
        let r = Claim::new("r", "run", None, f64::NAN, Bar::Reached);
        let v = serde_json::to_value(ClaimRecord::from(&r)).unwrap();
        assert!(v["measured"].is_null() && v["tolerance"].is_null() && v["spread"].is_null());
        assert_eq!(v["bar"]["kind"], "reached");
        assert_eq!(v["expected"], "holds");
        assert_eq!(v["holds"], false);
    }
}
