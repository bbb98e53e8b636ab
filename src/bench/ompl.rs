//! OMPL's benchmark log format, so that `ompl_benchmark_statistics` (OMPL's
//! script: `python3 -m ompl.ompl_benchmark_statistics LOG... -d DB`) turns a
//! sweep into the SQLite database that Planner Arena and
//! `ompl-benchmark-plotter` read (`ladder bench --format ompl`).
//!
//! The mapping (where OMPL's notions and ours differ, the choice is stated):
//!
//! | OMPL | ours |
//! |---|---|
//! | experiment (one log file) | a scenario of the sweep: `ompl/SCENARIO.log` |
//! | planner | a policy pair (with its budget): `A+B` as `--policies` writes it, `A` when both robots run `A`; its settings are `policy_a`, `policy_b`, `budget` |
//! | run | one seed of that pair (the records' order) |
//! | `time REAL` | the run's planning wall-clock in seconds: mean planning time per move (both robots) times the steps, `0` for pairs that do not search (not deterministic, as in OMPL) |
//! | `solved BOOLEAN` | the run reached its goal |
//! | `solution length REAL` | the finish time in unit steps: the length of the motion in the metric the robots optimize (time), empty when not reached |
//! | `status ENUM` | our outcome: `reached`, `offset`, `collision`, `step-limit`, `invalid` (then any other, as it appears) |
//!
//! Ours, beside them: `finish time INTEGER`, `steps INTEGER`, `max offset
//! REAL`, `expansions per move REAL`, `pair bound REAL`, `ratio REAL`,
//! `seed INTEGER`, `run INTEGER` (the run's index in the sweep, which
//! joins the database's rows to `records.csv`). The header's time limit is
//! `0` (the runs have a step limit, not a time limit) and its memory limit
//! `0`; the host name is `ladder` and the date the Unix epoch, so that the
//! logs of one sweep are the same bytes on every machine apart from `time`.

use super::records::{Record, Results};

/// The outcomes in the order of the `status` enum's values (fixed, so that
/// every log of a database agrees: OMPL's reader keeps the first log's
/// definition of an enum); an outcome not listed is appended.
const OUTCOMES: [&str; 5] = ["reached", "offset", "collision", "step-limit", "invalid"];

/// One OMPL benchmark log per scenario of `results`, in the order the
/// scenarios first appear: `(file name, text)`, the file name
/// `ompl/SCENARIO.log` with the scenario's name made safe for a path.
///
/// # Example
///
/// ```
/// use ladder::bench::{Manifest, Record, Results, Timing};
/// let record = |run, seed, outcome: &str| Record {
///     run, scenario: "fig8".into(), ladder: 100.0, policy_a: "alg1".into(),
///     policy_b: "alg1".into(), budget: None, seed, outcome: outcome.into(),
///     finish_time: (outcome == "reached").then_some(500), steps: 500,
///     lower_bound: Some(400.0), pair_bound: Some(472.8), ratio: Some(1.06),
///     max_offset: 0.5, expansions_per_move: None, fault: None, fault_level: None,
///     deterministic: true,
/// };
/// let results = Results {
///     manifest: Manifest { sweep: "fig8".into(), runs: 2, shard: "1/1".into(), fingerprint: None },
///     records: vec![record(0, 0, "reached"), record(1, 1, "collision")],
///     timings: vec![Timing { run: 0, ms_per_move: None }, Timing { run: 1, ms_per_move: None }],
/// };
/// let logs = ladder::bench::ompl::logs(&results);
/// assert_eq!(logs[0].0, "ompl/fig8.log");
/// assert!(logs[0].1.contains("Experiment fig8\n"));
/// assert!(logs[0].1.contains("2 runs\n0; 1; 500; "));
/// ```
pub fn logs(results: &Results) -> Vec<(String, String)> {
    let mut scenarios: Vec<&str> = Vec::new();
    for r in &results.records {
        if !scenarios.contains(&r.scenario.as_str()) {
            scenarios.push(&r.scenario);
        }
    }
    let ms: std::collections::HashMap<usize, Option<f64>> = results
        .timings
        .iter()
        .map(|t| (t.run, t.ms_per_move))
        .collect();
    scenarios
        .into_iter()
        .map(|name| {
            let rows: Vec<&Record> = results
                .records
                .iter()
                .filter(|r| r.scenario == name)
                .collect();
            let file = format!("ompl/{}.log", safe(name));
            (file, log(name, &results.manifest.sweep, &rows, &ms))
        })
        .collect()
}

/// A file name of `name`: characters other than letters, digits, `-`, `_`
/// and `.` become `_`.
fn safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "-_.".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// A planner's name: the pair as `--policies` writes it (`A+B`, or `A`
/// when both robots run the same policy; a swept budget is in the policy
/// strings).
fn planner(r: &Record) -> String {
    let p = if r.policy_a == r.policy_b {
        r.policy_a.clone()
    } else {
        format!("{}+{}", r.policy_a, r.policy_b)
    };
    p.replace(char::is_whitespace, "_")
}

/// A value in a run line: OMPL's reader takes an empty field as NULL.
fn opt<T: std::fmt::Display>(v: Option<T>) -> String {
    v.map_or(String::new(), |v| v.to_string())
}

fn log(
    name: &str,
    sweep: &str,
    rows: &[&Record],
    ms: &std::collections::HashMap<usize, Option<f64>>,
) -> String {
    let mut planners: Vec<(String, Vec<&Record>)> = Vec::new();
    for r in rows {
        let p = planner(r);
        match planners.iter_mut().find(|(q, _)| *q == p) {
            Some((_, v)) => v.push(r),
            None => planners.push((p, vec![r])),
        }
    }
    let seconds = |r: &Record| {
        ms.get(&r.run)
            .copied()
            .flatten()
            .map_or(0.0, |m| m * r.steps as f64 / 1000.0)
    };
    let total: f64 = rows.iter().map(|r| seconds(r)).sum();
    let runs_per_planner = planners.iter().map(|(_, v)| v.len()).max().unwrap_or(0);
    let mut statuses: Vec<String> = OUTCOMES.iter().map(|s| s.to_string()).collect();
    for r in rows {
        if !statuses.contains(&r.outcome) {
            statuses.push(r.outcome.clone());
        }
    }
    let mut out = String::new();
    out.push_str(&format!(
        "ladder version {}\nExperiment {}\n",
        env!("CARGO_PKG_VERSION"),
        name.replace(char::is_whitespace, "_")
    ));
    out.push_str("Running on ladder\nStarting at 1970-01-01 00:00:00\n");
    out.push_str(&format!(
        "<<<|\nladder bench: {}\n|>>>\n",
        sweep.replace("|>>>", "| >>>")
    ));
    out.push_str("0 is the random seed\n0 seconds per run\n0 MB per run\n");
    out.push_str(&format!("{runs_per_planner} runs per planner\n"));
    out.push_str(&format!("{total} seconds spent to collect the data\n"));
    out.push_str(&format!("1 enum types\nstatus|{}\n", statuses.join("|")));
    out.push_str(&format!("{} planners\n", planners.len()));
    for (p, runs) in &planners {
        let first = runs[0];
        out.push_str(&format!("{p}\n3 common properties\n"));
        out.push_str(&format!(
            "policy_a = {}\npolicy_b = {}\nbudget = {}\n",
            first.policy_a,
            first.policy_b,
            opt(first.budget)
        ));
        let props = [
            "time REAL",
            "solved BOOLEAN",
            "solution length REAL",
            "status ENUM",
            "finish time INTEGER",
            "steps INTEGER",
            "max offset REAL",
            "expansions per move REAL",
            "pair bound REAL",
            "ratio REAL",
            "seed INTEGER",
            "run INTEGER",
        ];
        out.push_str(&format!("{} properties for each run\n", props.len()));
        for prop in props {
            out.push_str(prop);
            out.push('\n');
        }
        out.push_str(&format!("{} runs\n", runs.len()));
        for r in runs {
            let status = statuses
                .iter()
                .position(|s| *s == r.outcome)
                .expect("every outcome is listed");
            let values = [
                seconds(r).to_string(),
                u8::from(r.outcome == "reached").to_string(),
                opt(r.finish_time),
                status.to_string(),
                opt(r.finish_time),
                r.steps.to_string(),
                r.max_offset.to_string(),
                opt(r.expansions_per_move),
                opt(r.pair_bound.filter(|b| b.is_finite())),
                opt(r.ratio.filter(|b| b.is_finite())),
                r.seed.to_string(),
                r.run.to_string(),
            ];
            for v in values {
                out.push_str(&v);
                out.push_str("; ");
            }
            out.push('\n');
        }
        out.push_str(".\n");
    }
    out
}
