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
//! ...
//! # end: 421 steps
//! ```
//!
//! A trace is checked when it is read: its instance as a scenario's is
//! (known fields only, a valid pair and start, coordinates within
//! [`crate::scenario::file::MAX_COORDINATE`]), its times are `0, 1, 2,
//! ...`, and its last line is the end marker with the number of rows, so
//! that a trace cut short (even at a row boundary) is refused.

use crate::error::FileError;
use crate::model::{Point, Vector};
use crate::sim::{Instance, Trace, TraceStep};
use std::path::Path;

/// The first line of every trace file.
pub const MAGIC: &str = "# ladder trace v1";
const COLUMNS: &str = "t,ax,ay,bx,by,vax,vay,vbx,vby,offset";
/// The last line of a trace, `# end: N steps`: a trace cut anywhere (at a
/// row boundary too) lacks it or disagrees with it, and is refused.
pub const END: &str = "# end:";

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
        out.push_str(&format!("{END} {} steps\n", self.trace.steps.len()));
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
        // The number of the last line read: a header cut short is reported
        // at the line after it (line 1 of an empty file).
        let mut read = 0;
        let mut header = |key: &str| -> Result<(usize, String), FileError> {
            let (n, l) = lines.next().ok_or_else(|| {
                err(
                    read + 1,
                    format!("expected `{key}`, found the end of the file"),
                )
            })?;
            read = n;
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
        check_instance(&instance, &json).map_err(|m| err(n, m))?;
        let mut trace = Trace::default();
        let mut end: Option<(usize, &str)> = None;
        for (n, l) in lines {
            if l.trim().is_empty() {
                continue;
            }
            if let Some((at, _)) = end {
                return Err(err(
                    n,
                    format!(
                        "expected nothing after the end line (line {at}), found {:?}",
                        truncate(l)
                    ),
                ));
            }
            if let Some(rest) = l.strip_prefix(END) {
                end = Some((n, rest));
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
            let expected_t = trace.steps.len() as u64;
            if t != expected_t {
                return Err(err(
                    n,
                    format!(
                        "t: expected {expected_t} (the times of a trace are 0, 1, 2, ...), found {t}"
                    ),
                ));
            }
            let mut x = [0.0; 9];
            for (i, s) in v[1..].iter().enumerate() {
                x[i] = s
                    .parse::<f64>()
                    .ok()
                    .filter(|x| x.is_finite() && x.abs() <= crate::scenario::file::MAX_COORDINATE)
                    .ok_or_else(|| {
                        err(
                            n,
                            format!(
                                "column {}: expected a finite number within +-{:e}, found {s:?}",
                                i + 2,
                                crate::scenario::file::MAX_COORDINATE
                            ),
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
        let count = trace.steps.len();
        match end {
            None => {
                return Err(err(
                    text.lines().count(),
                    format!(
                        "expected `{END} {count} steps` as the last line: the trace is cut short"
                    ),
                ));
            }
            Some((n, rest)) => {
                let told = rest
                    .trim()
                    .strip_suffix("steps")
                    .map(str::trim)
                    .and_then(|c| c.parse::<usize>().ok());
                if told != Some(count) {
                    return Err(err(
                        n,
                        format!(
                            "expected `{END} {count} steps` (the rows above), found {:?}",
                            truncate(&format!("{END}{rest}"))
                        ),
                    ));
                }
            }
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

/// Checks a trace's instance as a scenario file's is checked: known fields
/// only (the JSON must be exactly what the instance serializes to), a
/// valid pair and start ([`Instance::validate`]), bounds with min below
/// max, and every coordinate within the scenario files' limit.
fn check_instance(instance: &Instance, json: &str) -> Result<(), String> {
    let given: serde_json::Value =
        serde_json::from_str(json).map_err(|e| format!("expected the instance as JSON: {e}"))?;
    let known = serde_json::to_value(instance).map_err(|e| e.to_string())?;
    if let Some(path) = first_difference(&given, &known, "instance") {
        return Err(format!(
            "{path}: unknown or malformed field; expected the instance as `ladder run --trace` writes it"
        ));
    }
    let limit = crate::scenario::file::MAX_COORDINATE;
    let mut points: Vec<(&str, crate::model::Point)> = vec![
        ("start.a", instance.start.pos[0]),
        ("start.b", instance.start.pos[1]),
        ("goal.a", instance.goal.pos[0]),
        ("goal.b", instance.goal.pos[1]),
    ];
    if let Some(b) = instance.world.bounds {
        if !(b.min.x < b.max.x && b.min.y < b.max.y) {
            return Err("instance.world.bounds: expected min below max on both axes".into());
        }
        points.push(("world.bounds.min", b.min));
        points.push(("world.bounds.max", b.max));
    }
    for outline in instance.world.obstacle_outlines() {
        for p in outline {
            points.push(("world.obstacles", p));
        }
    }
    for (what, p) in points {
        if !(p.x.abs() <= limit && p.y.abs() <= limit) {
            return Err(format!(
                "instance.{what}: expected coordinates within +-{limit:e}"
            ));
        }
    }
    if instance.pair.ladder_length > limit {
        return Err(format!(
            "instance.pair.ladder_length: expected at most {limit:e}"
        ));
    }
    instance.validate().map_err(|e| format!("instance: {e}"))
}

/// The first place where `given` is not `known` (a JSON path), if any.
fn first_difference(
    given: &serde_json::Value,
    known: &serde_json::Value,
    at: &str,
) -> Option<String> {
    use serde_json::Value;
    match (given, known) {
        (Value::Object(g), Value::Object(k)) => {
            if let Some(extra) = g.keys().find(|key| !k.contains_key(*key)) {
                return Some(format!("{at}.{extra}"));
            }
            k.iter().find_map(|(key, kv)| match g.get(key) {
                Some(gv) => first_difference(gv, kv, &format!("{at}.{key}")),
                None => Some(format!("{at}.{key}")),
            })
        }
        (Value::Array(g), Value::Array(k)) if g.len() == k.len() => g
            .iter()
            .zip(k)
            .enumerate()
            .find_map(|(i, (gv, kv))| first_difference(gv, kv, &format!("{at}[{i}]"))),
        (Value::Number(g), Value::Number(k)) => (g.as_f64() != k.as_f64()).then(|| at.to_string()),
        (g, k) => (g != k).then(|| at.to_string()),
    }
}
