//! What a sweep's records say: `summary.md` (one row per scenario, policy
//! pair and budget) and the plots.

use crate::output::render::{LineChart, Series, line_chart_svg};
use crate::policy::spec::PolicySpec;
use std::collections::BTreeMap;

use super::faults::FaultKind;
use super::records::{Record, Results};

/// A fault study's success rate below which a policy counts as broken by
/// a fault, for the threshold table of `summary.md` and docs/faults.md.
pub const FAULT_SUCCESS_BAR: f64 = 0.9;

/// Per fault kind, (scenario, pair) and level: the records' indices.
type FaultCells = BTreeMap<FaultKind, BTreeMap<(String, String), Vec<(f64, Vec<usize>)>>>;

/// Policy A, policy B and budget: one configuration of a sweep.
type PairKey = (String, String, Option<u64>);

/// Per budget: the ratios of reached runs and the planning times per move.
type RatiosAndTimes = (Vec<f64>, Vec<f64>);

/// A record's policy without its budget parameter (the series name of the
/// plots): parsed and shown without the budget where it is one of ours,
/// as recorded otherwise (the OMPL peer's records name their planners).
fn strip_budget(spec: &str) -> String {
    PolicySpec::parse(spec).map_or_else(|_| spec.to_string(), |p| p.without_budget().to_string())
}

impl Results {
    fn groups(&self) -> BTreeMap<(String, String, String, Option<u64>), Vec<usize>> {
        let mut g: BTreeMap<_, Vec<usize>> = BTreeMap::new();
        for (i, r) in self.records.iter().enumerate() {
            g.entry((
                r.scenario.clone(),
                r.policy_a.clone(),
                r.policy_b.clone(),
                r.budget,
            ))
            .or_default()
            .push(i);
        }
        g
    }

    /// `summary.md`: one row per scenario, pair and budget (for a fault
    /// study: [`Results::faults_md`] instead).
    pub fn summary_md(&self) -> String {
        if self.records.iter().any(|r| r.fault.is_some()) {
            return format!(
                "# Fault study\n\n{} runs of {} (shard {}).\n\n{}",
                self.records.len(),
                self.manifest.sweep,
                self.manifest.shard,
                self.faults_md()
            );
        }
        let mut out = format!(
            "# Benchmark summary\n\n{} runs of {} (shard {}).\nTimes are wall-clock and vary between runs.\n\n\
| scenario | policy A | policy B | budget | runs | success | mean finish time | mean ratio | max offset | expansions/move | ms/move |\n\
|---|---|---|---|---|---|---|---|---|---|---|\n",
            self.records.len(),
            self.manifest.sweep,
            self.manifest.shard
        );
        let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
        let f = |v: Option<f64>, d: usize| v.map_or("-".to_string(), |x| format!("{x:.d$}"));
        for ((scn, a, b, budget), idx) in self.groups() {
            let recs: Vec<&Record> = idx.iter().map(|&i| &self.records[i]).collect();
            let reached = recs.iter().filter(|r| r.finish_time.is_some()).count();
            let finish: Vec<f64> = recs
                .iter()
                .filter_map(|r| r.finish_time.map(|t| t as f64))
                .collect();
            let ratio: Vec<f64> = recs.iter().filter_map(|r| r.ratio).collect();
            let exp: Vec<f64> = recs.iter().filter_map(|r| r.expansions_per_move).collect();
            let ms: Vec<f64> = idx
                .iter()
                .filter_map(|&i| self.timings[i].ms_per_move)
                .collect();
            let max_off = recs.iter().map(|r| r.max_offset).fold(0.0, f64::max);
            out.push_str(&format!(
                "| {scn} | `{a}` | `{b}` | {} | {} | {:.0}% | {} | {} | {max_off:.3} | {} | {} |\n",
                budget.map_or("-".into(), |b| b.to_string()),
                recs.len(),
                100.0 * reached as f64 / recs.len() as f64,
                f(mean(&finish), 1),
                f(mean(&ratio), 3),
                f(mean(&exp), 1),
                f(mean(&ms), 3),
            ));
        }
        let invalid: Vec<String> = self
            .records
            .iter()
            .filter(|r| r.outcome == "invalid")
            .map(|r| {
                format!(
                    "{} (`{}`+`{}` on {})",
                    r.run, r.policy_a, r.policy_b, r.scenario
                )
            })
            .collect();
        if !invalid.is_empty() {
            out.push_str(&format!(
                "\n**{} invalid runs**: the simulator reported them reached, but the harness's independent check rejects them (a defect, not a result): runs {}.\n",
                invalid.len(),
                invalid.join(", ")
            ));
        }
        out.push_str(&self.largest_corridor_md());
        out
    }

    /// For sweeps over `corridor-L` scenarios: the largest ladder length each
    /// policy pair and budget carried around the corner (every seed reached),
    /// as a Markdown table; empty without corridor scenarios.
    pub fn largest_corridor_md(&self) -> String {
        let mut best: BTreeMap<PairKey, (f64, usize, usize)> = BTreeMap::new();
        let mut by_run: BTreeMap<(PairKey, String), (f64, bool)> = BTreeMap::new();
        for r in &self.records {
            if !r.scenario.starts_with("corridor-") {
                continue;
            }
            let e = by_run
                .entry((
                    (r.policy_a.clone(), r.policy_b.clone(), r.budget),
                    r.scenario.clone(),
                ))
                .or_insert((r.ladder, true));
            e.1 &= r.finish_time.is_some();
        }
        if by_run.is_empty() {
            return String::new();
        }
        for ((key, _), (ladder, ok)) in by_run {
            let e = best.entry(key).or_insert((f64::NAN, 0, 0));
            e.2 += 1;
            if ok {
                e.1 += 1;
                e.0 = if e.0.is_nan() {
                    ladder
                } else {
                    e.0.max(ladder)
                };
            }
        }
        let mut out = String::from(
            "\n## Largest ladder carried around the corner\n\n| policy A | policy B | budget | largest ladder reached | lengths reached |\n|---|---|---|---|---|\n",
        );
        for ((a, b, budget), (ladder, ok, all)) in best {
            out.push_str(&format!(
                "| `{a}` | `{b}` | {} | {} | {ok} of {all} |\n",
                budget.map_or("-".into(), |b| b.to_string()),
                if ladder.is_nan() {
                    "none".to_string()
                } else {
                    format!("{ladder}")
                },
            ));
        }
        out
    }

    /// A fault study's records by kind, (scenario, pair) and level, in
    /// increasing severity (the baseline, `none`, is level 0 of every kind).
    fn fault_cells(&self) -> FaultCells {
        let mut cells: FaultCells = BTreeMap::new();
        let pair = |r: &Record| {
            if r.policy_a == r.policy_b {
                r.policy_a.clone()
            } else {
                format!("{}+{}", r.policy_a, r.policy_b)
            }
        };
        for (i, r) in self.records.iter().enumerate() {
            let Some(kind) = r.fault.as_deref().and_then(FaultKind::parse) else {
                continue;
            };
            let kinds: Vec<FaultKind> = if kind == FaultKind::None {
                FaultKind::ALL.to_vec()
            } else {
                vec![kind]
            };
            for k in kinds {
                let level = if kind == FaultKind::None {
                    k.baseline()
                } else {
                    r.fault_level.unwrap_or(f64::NAN)
                };
                let row = cells
                    .entry(k)
                    .or_default()
                    .entry((r.scenario.clone(), pair(r)))
                    .or_default();
                match row.iter_mut().find(|(l, _)| *l == level) {
                    Some((_, v)) => v.push(i),
                    None => row.push((level, vec![i])),
                }
            }
        }
        for (kind, rows) in cells.iter_mut() {
            // Slower is worse: the speed ratio's levels decrease.
            let decreasing = *kind == FaultKind::SlowPartner;
            for row in rows.values_mut() {
                row.sort_by(|a, b| {
                    if decreasing {
                        b.0.total_cmp(&a.0)
                    } else {
                        a.0.total_cmp(&b.0)
                    }
                });
            }
        }
        cells
    }

    /// The fault study's tables: for each kind, per (scenario, pair) and
    /// level, the success rate, the mean finish time of the reached runs
    /// and the causes of failure; then the level at which each success
    /// rate first drops below [`FAULT_SUCCESS_BAR`].
    pub fn faults_md(&self) -> String {
        let cells = self.fault_cells();
        let mut out = String::from(
            "Each cell: success rate over the seeds, mean finish time of the reached runs, and the failures by cause (o offset, c collision, s step limit, i invalid).\n",
        );
        let rate = |idx: &[usize]| {
            idx.iter()
                .filter(|&&i| self.records[i].finish_time.is_some())
                .count() as f64
                / idx.len().max(1) as f64
        };
        for (kind, rows) in &cells {
            let levels: Vec<f64> = rows
                .values()
                .next()
                .map(|r| r.iter().map(|(l, _)| *l).collect())
                .unwrap_or_default();
            out.push_str(&format!(
                "\n## {} ({})\n\n| scenario | policy |",
                kind.name(),
                kind.level_label()
            ));
            for l in &levels {
                out.push_str(&format!(" {l} |"));
            }
            out.push_str("\n|---|---|");
            out.push_str(&"---|".repeat(levels.len()));
            out.push('\n');
            for ((scn, pair), row) in rows {
                out.push_str(&format!("| {scn} | `{pair}` |"));
                for (_, idx) in row {
                    let recs: Vec<&Record> = idx.iter().map(|&i| &self.records[i]).collect();
                    let t: Vec<f64> = recs
                        .iter()
                        .filter_map(|r| r.finish_time.map(|t| t as f64))
                        .collect();
                    let mut cell = format!("{:.0}%", 100.0 * rate(idx));
                    if !t.is_empty() {
                        cell.push_str(&format!(" {:.0}", t.iter().sum::<f64>() / t.len() as f64));
                    }
                    let causes: Vec<String> = [
                        ("offset", "o"),
                        ("collision", "c"),
                        ("step-limit", "s"),
                        ("invalid", "i"),
                    ]
                    .iter()
                    .filter_map(|(label, short)| {
                        let n = recs.iter().filter(|r| r.outcome == *label).count();
                        (n > 0).then(|| format!("{n}{short}"))
                    })
                    .collect();
                    if !causes.is_empty() {
                        cell.push_str(&format!(" ({})", causes.join(" ")));
                    }
                    out.push_str(&format!(" {cell} |"));
                }
                out.push('\n');
            }
        }
        out.push_str(&format!(
            "\n## Where the success rate drops below {:.0}%\n\nThe first level (in increasing severity) at which the rate is below {:.0}%: `baseline` if it already is without faults, `-` if it never is up to the largest level.\n\n| scenario | policy |",
            100.0 * FAULT_SUCCESS_BAR,
            100.0 * FAULT_SUCCESS_BAR
        ));
        for kind in cells.keys() {
            out.push_str(&format!(" {} |", kind.name()));
        }
        out.push_str("\n|---|---|");
        out.push_str(&"---|".repeat(cells.len()));
        out.push('\n');
        let keys: Vec<&(String, String)> = cells
            .values()
            .next()
            .map_or(Vec::new(), |r| r.keys().collect());
        for key in keys {
            out.push_str(&format!("| {} | `{}` |", key.0, key.1));
            for rows in cells.values() {
                let cell = rows.get(key).map_or("?".to_string(), |row| {
                    match row
                        .iter()
                        .position(|(_, idx)| rate(idx) < FAULT_SUCCESS_BAR)
                    {
                        Some(0) => "baseline".to_string(),
                        Some(k) => format!("{}", row[k].0),
                        None => "-".to_string(),
                    }
                });
                out.push_str(&format!(" {cell} |"));
            }
            out.push('\n');
        }
        out
    }

    /// One plot per fault kind: the success rate against the level, a
    /// series per scenario and pair.
    fn fault_plots(&self) -> Vec<(String, String)> {
        self.fault_cells()
            .into_iter()
            .map(|(kind, rows)| {
                let series = rows
                    .into_iter()
                    .map(|((scn, pair), row)| Series {
                        name: format!("{pair} on {scn}"),
                        points: row
                            .iter()
                            .map(|(l, idx)| {
                                let ok = idx
                                    .iter()
                                    .filter(|&&i| self.records[i].finish_time.is_some())
                                    .count();
                                (*l, 100.0 * ok as f64 / idx.len().max(1) as f64)
                            })
                            .collect(),
                    })
                    .collect();
                (
                    format!("faults_{}.svg", kind.name()),
                    line_chart_svg(&LineChart {
                        title: format!("Success rate under {} faults", kind.name()),
                        x_label: kind.level_label().into(),
                        y_label: "reached (%)".into(),
                        series,
                    }),
                )
            })
            .collect()
    }

    /// The plots: (file name, SVG).
    pub fn plots(&self) -> Vec<(String, String)> {
        let mut plots = self.fault_plots();
        // One series per policy pair (budget stripped), averaged over the
        // scenarios: the finish time relative to each scenario's pair bound,
        // and the planning time per move.
        let pair_name = |a: &str, b: &str| {
            let (a, b) = (strip_budget(a), strip_budget(b));
            if a == b { a } else { format!("{a}+{b}") }
        };
        let mut by_budget: BTreeMap<String, BTreeMap<u64, RatiosAndTimes>> = BTreeMap::new();
        for (r, t) in self.records.iter().zip(&self.timings) {
            let Some(budget) = r.budget else { continue };
            let e = by_budget
                .entry(pair_name(&r.policy_a, &r.policy_b))
                .or_default()
                .entry(budget)
                .or_default();
            e.0.extend(r.ratio);
            e.1.extend(t.ms_per_move);
        }
        if !by_budget.is_empty() {
            let mean = |v: &[f64]| (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
            let series = |k: usize| -> Vec<Series> {
                by_budget
                    .iter()
                    .map(|(n, m)| Series {
                        name: n.clone(),
                        points: m
                            .iter()
                            .filter_map(|(b, (ratio, ms))| {
                                mean(if k == 0 { ratio } else { ms }).map(|y| (*b as f64, y))
                            })
                            .collect(),
                    })
                    .collect()
            };
            plots.push((
                "finish_time_vs_budget.svg".into(),
                line_chart_svg(&LineChart {
                    title:
                        "Finish time against the search budget (reached runs, mean over scenarios)"
                            .into(),
                    x_label: "budget (expansions per move)".into(),
                    y_label: "finish time / pair bound".into(),
                    series: series(0),
                }),
            ));
            plots.push((
                "planning_ms_vs_budget.svg".into(),
                line_chart_svg(&LineChart {
                    title: "Planning time per move against the budget (mean over runs)".into(),
                    x_label: "budget (expansions per move)".into(),
                    y_label: "ms per move".into(),
                    series: series(1),
                }),
            ));
        }
        // Success rate against ladder length, one series per policy pair and budget.
        let mut by_ladder: BTreeMap<String, BTreeMap<u64, (usize, usize)>> = BTreeMap::new();
        for r in &self.records {
            let name = if r.policy_a == r.policy_b {
                r.policy_a.clone()
            } else {
                format!("{}+{}", r.policy_a, r.policy_b)
            };
            let e = by_ladder
                .entry(name)
                .or_default()
                .entry(r.ladder.to_bits())
                .or_default();
            e.0 += usize::from(r.finish_time.is_some());
            e.1 += 1;
        }
        let series: Vec<Series> = by_ladder
            .into_iter()
            .map(|(name, m)| {
                let mut points: Vec<(f64, f64)> = m
                    .into_iter()
                    .map(|(l, (ok, n))| (f64::from_bits(l), 100.0 * ok as f64 / n as f64))
                    .collect();
                points.sort_by(|a, b| a.0.total_cmp(&b.0));
                Series { name, points }
            })
            .collect();
        plots.push((
            "success_vs_ladder.svg".into(),
            line_chart_svg(&LineChart {
                title: "Success rate against ladder length".into(),
                x_label: "ladder length l".into(),
                y_label: "reached (%)".into(),
                series,
            }),
        ));
        plots
    }
}
