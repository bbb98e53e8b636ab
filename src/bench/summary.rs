//! What a sweep's records say: `summary.md` (one row per scenario, policy
//! pair and budget) and the plots.

use crate::output::render::{LineChart, Series, line_chart_svg};
use crate::policy::spec::PolicySpec;
use std::collections::BTreeMap;

use super::records::{Record, Results};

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

    /// `summary.md`: one row per scenario, pair and budget.
    pub fn summary_md(&self) -> String {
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

    /// The plots: (file name, SVG).
    pub fn plots(&self) -> Vec<(String, String)> {
        let mut plots = Vec::new();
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
