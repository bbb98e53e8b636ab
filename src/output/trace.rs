//! Saved runs: a CSV trace with the instance in its header, so that
//! `ladder render` can draw a run without the scenario file.
//!
//! ```text
//! # ladder trace v1
//! # scenario: fig8
//! # policies: search[...] | search[...]
//! # outcome: reached at t = 420
//! # instance: {"pair":...,"world":...,"start":...,"goal":...}
//! t,ax,ay,bx,by,vax,vay,vbx,vby,offset
//! 0,100,150,100,250,1,0,1,0,0
//! ```

use crate::error::FileError;
use crate::model::{Point, Vector};
use crate::sim::{Instance, Trace, TraceStep};
use std::path::Path;

/// The first line of every trace file.
pub const MAGIC: &str = "# ladder trace v1";
const COLUMNS: &str = "t,ax,ay,bx,by,vax,vay,vbx,vby,offset";

/// A saved run.
#[derive(Debug, Clone, PartialEq)]
pub struct SavedRun {
    /// The scenario's name.
    pub scenario: String,
    /// The policies of A and B, as one line.
    pub policies: String,
    /// The outcome in words.
    pub outcome: String,
    /// The instance.
    pub instance: Instance,
    /// The steps.
    pub trace: Trace,
}

impl SavedRun {
    /// The file's text.
    pub fn to_csv(&self) -> String {
        let mut out = format!(
            "{MAGIC}\n# scenario: {}\n# policies: {}\n# outcome: {}\n# instance: {}\n{COLUMNS}\n",
            one_line(&self.scenario),
            one_line(&self.policies),
            one_line(&self.outcome),
            serde_json::to_string(&self.instance).expect("instances serialize"),
        );
        for s in &self.trace.steps {
            out.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{}\n",
                s.t,
                s.pos[0].x,
                s.pos[0].y,
                s.pos[1].x,
                s.pos[1].y,
                s.vel[0].x,
                s.vel[0].y,
                s.vel[1].x,
                s.vel[1].y,
                s.offset
            ));
        }
        out
    }

    /// Parses a trace file's text; `file` names it in errors.
    ///
    /// ```
    /// use ladder::output::trace::SavedRun;
    /// use std::path::Path;
    /// let err = SavedRun::parse("t,ax\n", Path::new("x.csv")).unwrap_err();
    /// assert!(err.to_string().starts_with("x.csv:1: expected `# ladder trace v1`"), "{err}");
    /// ```
    pub fn parse(text: &str, file: &Path) -> Result<SavedRun, FileError> {
        let err = |line: usize, message: String| FileError::line(file, line, message);
        let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l));
        let mut header = |key: &str| -> Result<(usize, String), FileError> {
            let (n, l) = lines
                .next()
                .ok_or_else(|| err(0, format!("expected `{key}`, found the end of the file")))?;
            l.strip_prefix(key)
                .map(|rest| (n, rest.trim().to_string()))
                .ok_or_else(|| err(n, format!("expected `{key}`, found {:?}", truncate(l))))
        };
        header(MAGIC)?;
        let (_, scenario) = header("# scenario:")?;
        let (_, policies) = header("# policies:")?;
        let (_, outcome) = header("# outcome:")?;
        let (n, json) = header("# instance:")?;
        let instance: Instance = serde_json::from_str(&json)
            .map_err(|e| err(n, format!("expected the instance as JSON: {e}")))?;
        header(COLUMNS)?;
        let mut trace = Trace::default();
        for (n, l) in lines {
            if l.trim().is_empty() {
                continue;
            }
            let v: Vec<&str> = l.split(',').collect();
            if v.len() != 10 {
                return Err(err(
                    n,
                    format!("expected 10 comma-separated values, found {}", v.len()),
                ));
            }
            let t = v[0]
                .parse::<u64>()
                .map_err(|_| err(n, format!("t: expected an integer >= 0, found {:?}", v[0])))?;
            let mut x = [0.0; 9];
            for (i, s) in v[1..].iter().enumerate() {
                x[i] = s
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite())
                    .ok_or_else(|| {
                        err(
                            n,
                            format!("column {}: expected a finite number, found {s:?}", i + 2),
                        )
                    })?;
            }
            trace.steps.push(TraceStep {
                t,
                pos: [Point::new(x[0], x[1]), Point::new(x[2], x[3])],
                vel: [Vector::new(x[4], x[5]), Vector::new(x[6], x[7])],
                offset: x[8],
            });
        }
        if trace.steps.is_empty() {
            return Err(err(
                text.lines().count(),
                "expected at least one step".into(),
            ));
        }
        Ok(SavedRun {
            scenario,
            policies,
            outcome,
            instance,
            trace,
        })
    }

    /// Reads and parses a trace file.
    pub fn load(path: &Path) -> Result<SavedRun, FileError> {
        let text = std::fs::read_to_string(path).map_err(|e| FileError::unreadable(path, e))?;
        SavedRun::parse(&text, path)
    }
}

fn one_line(s: &str) -> String {
    s.replace(['\n', '\r'], " ")
}

fn truncate(s: &str) -> String {
    s.chars().take(60).collect()
}
