//! The native half of the `ladder_py` Python package: each function takes
//! plain values, runs the library with the GIL released, and returns JSON
//! text that `ladder_py/__init__.py` turns into dicts and NumPy arrays.
//! Bad input raises `ValueError` with the library's own message (file, line
//! or field, and what was expected).

use ladder::bench::{self, Shard, Sweep, SweepError};
use ladder::policy::spec::PolicySpec;
use ladder::scenario::file::{Scenario, parse_scenario, resolve};
use ladder::sim::{Perturbation, Trace};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::path::Path;

fn bad(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A scenario from a file path or built-in name, or (with `json`) from the
/// JSON text of a scenario file's fields.
fn scenario(source: &str, json: bool) -> Result<Scenario, String> {
    if json {
        parse_scenario(source, Path::new("<dict>.json")).map_err(|e| e.to_string())
    } else {
        resolve(source).map_err(|e| e.to_string())
    }
}

/// The instance of a scenario as JSON: `{"name", "description",
/// "instance", "finish_region"}` (the instance as in a trace's header).
#[pyfunction]
#[pyo3(signature = (source, json = false))]
fn load_scenario(py: Python<'_>, source: String, json: bool) -> PyResult<String> {
    py.detach(|| {
        let s = scenario(&source, json)?;
        serde_json::to_string(&serde_json::json!({
            "name": s.name,
            "description": s.description,
            "instance": s.instance,
            "finish_region": s.finish_region,
            "policy": s.run.policy,
            "partner": s.run.partner,
            "step_limit": s.run.step_limit,
        }))
        .map_err(|e| e.to_string())
    })
    .map_err(bad)
}

/// Runs a pair of policies (spec strings; B defaults to A, A to the
/// scenario's policy) on a scenario: the outcome and the trace as JSON.
#[pyfunction]
#[pyo3(signature = (source, json = false, policy = None, partner = None, step_limit = None))]
fn run(
    py: Python<'_>,
    source: String,
    json: bool,
    policy: Option<String>,
    partner: Option<String>,
    step_limit: Option<u64>,
) -> PyResult<String> {
    py.detach(|| -> Result<String, String> {
        let s = scenario(&source, json)?;
        let a = policy
            .or_else(|| s.run.policy.clone())
            .unwrap_or_else(|| "lss-lrta".to_string());
        let b = partner
            .or_else(|| s.run.partner.clone())
            .unwrap_or_else(|| a.clone());
        let specs = [
            PolicySpec::parse(&a).map_err(|e| format!("policy: {e}"))?,
            PolicySpec::parse(&b).map_err(|e| format!("partner: {e}"))?,
        ];
        PolicySpec::check_pair(&specs).map_err(|e| e.to_string())?;
        if step_limit == Some(0) {
            return Err("step_limit: expected an integer > 0, got 0".into());
        }
        let sim = bench::sim_config(&s, step_limit, Perturbation::default());
        let mut trace = Trace::default();
        let rec = bench::run_pair(&s, &specs, &sim, &mut trace).map_err(|e| e.to_string())?;
        let steps = &trace.steps;
        serde_json::to_string(&serde_json::json!({
            "scenario": s.name,
            "policies": [a, b],
            "outcome": rec.summary.outcome.label(),
            "detail": rec.summary.outcome.to_string(),
            "finish_time": rec.summary.outcome.finish_time(),
            "steps": rec.summary.steps,
            "max_offset": rec.summary.max_offset,
            "lower_bound": rec.lower_bound,
            "pair_bound": rec.pair_bound,
            "expansions_per_move": rec.expansions_per_move,
            "ms_per_move": rec.ms_per_move,
            "t": steps.iter().map(|p| p.t).collect::<Vec<_>>(),
            "a": steps.iter().map(|p| [p.pos[0].x, p.pos[0].y]).collect::<Vec<_>>(),
            "b": steps.iter().map(|p| [p.pos[1].x, p.pos[1].y]).collect::<Vec<_>>(),
            "offset": steps.iter().map(|p| p.offset).collect::<Vec<_>>(),
        }))
        .map_err(|e| e.to_string())
    })
    .map_err(bad)
}

/// Runs a bench sweep (the arguments of `ladder bench`): the text of its
/// `records.jsonl` and `timings.csv`, the bytes `ladder bench` writes.
#[pyfunction]
#[pyo3(signature = (items, policies = None, budgets = None, seeds = None, noise = None, step_limit = None, threads = 1))]
#[allow(clippy::too_many_arguments)]
fn bench_sweep(
    py: Python<'_>,
    items: Vec<String>,
    policies: Option<String>,
    budgets: Option<Vec<u64>>,
    seeds: Option<u64>,
    noise: Option<f64>,
    step_limit: Option<u64>,
    threads: usize,
) -> PyResult<(String, String)> {
    py.detach(|| -> Result<(String, String), String> {
        let sweep = Sweep::from_items(
            &items,
            policies.as_deref(),
            budgets,
            seeds,
            noise,
            step_limit,
        )
        .map_err(|e| match e {
            SweepError::File(f) => f.to_string(),
            SweepError::Flag(m) => m,
        })?;
        if !(1..=256).contains(&threads) {
            return Err(format!(
                "threads: expected an integer from 1 to 256, got {threads}"
            ));
        }
        let results = sweep
            .run(Shard { index: 1, count: 1 }, threads, &|| {})
            .map_err(|e| e.to_string())?;
        Ok((results.records_jsonl(), results.timings_csv()))
    })
    .map_err(bad)
}

/// Runs a planner on every row of a Moving AI scenario file (`ladder
/// grid`): the summary as JSON.
#[pyfunction]
#[pyo3(signature = (map, scen, planner = "astar".to_string(), lookahead = 32, weight = 1.5))]
fn grid(
    py: Python<'_>,
    map: String,
    scen: String,
    planner: String,
    lookahead: u64,
    weight: f64,
) -> PyResult<String> {
    py.detach(|| -> Result<String, String> {
        let id = planners::PlannerId::parse(&planner).ok_or_else(|| {
            let names: Vec<&str> = planners::PlannerId::all(|_| true)
                .map(|p| p.cli_name())
                .collect();
            format!(
                "planner: unknown `{planner}`; expected one of {}",
                names.join(", ")
            )
        })?;
        let mut args = bench::grid::GridArgs::new(map.into(), scen.into(), id);
        args.lookahead = lookahead;
        args.weight = weight;
        bench::grid::run_grid(&args)
            .map(|s| s.to_json())
            .map_err(|e| e.to_string())
    })
    .map_err(bad)
}

/// The native module.
#[pymodule]
fn _ladder(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(load_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(bench_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(grid, m)?)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
