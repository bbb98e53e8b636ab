"""Python bindings of `ladder` (distributed motion generation and real-time
heuristic search for two robots carrying a ladder).

Every function runs the Rust library with the GIL released and raises
``ValueError`` with the library's own message (the file and the line or
field, or the argument, and what was expected) on bad input.

>>> import ladder_py
>>> r = ladder_py.run("fig3-L200", policy="alg1")
>>> r["outcome"], r["finish_time"]
('reached', 207)
"""

from __future__ import annotations

import json
import os
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np

from . import _ladder

__version__: str = _ladder.__version__

ScenarioSource = Union[str, "os.PathLike[str]", Dict[str, Any]]


def _source(scenario: ScenarioSource) -> "tuple[str, bool]":
    if isinstance(scenario, dict):
        return json.dumps(scenario), True
    return os.fspath(scenario), False


def load_scenario(scenario: ScenarioSource) -> Dict[str, Any]:
    """The scenario as the simulator sees it.

    ``scenario`` is a scenario file (TOML or JSON), a built-in name (see
    ``ladder scenarios``: ``fig8``, ``den312d-room``, ``corridor-460``...)
    or a dict with the fields of a scenario file. Returns ``{"name",
    "description", "instance", "finish_region", "policy", "partner",
    "step_limit"}``, the instance in the JSON of a trace's header.
    """
    text, is_json = _source(scenario)
    return json.loads(_ladder.load_scenario(text, is_json))


def run(
    scenario: ScenarioSource,
    policy: Optional[str] = None,
    partner: Optional[str] = None,
    step_limit: Optional[int] = None,
) -> Dict[str, Any]:
    """Runs a pair of policies on a scenario (``ladder run``).

    ``policy`` is robot A's spec (``alg1``, ``alg2:estimate=0.9``,
    ``lss-lrta:budget=16``, ...; default: the scenario's), ``partner``
    robot B's (default: A's). Returns the outcome (``outcome``,
    ``detail``, ``finish_time``, ``steps``, ``max_offset``, the bounds,
    planning figures) and the trace as NumPy arrays: ``t`` (n,), ``a`` and
    ``b`` (n, 2) the robots' centres, ``offset`` (n,).
    """
    text, is_json = _source(scenario)
    r = json.loads(_ladder.run(text, is_json, policy, partner, step_limit))
    r["t"] = np.asarray(r["t"], dtype=np.int64)
    for k in ("a", "b"):
        r[k] = np.asarray(r[k], dtype=np.float64).reshape(-1, 2)
    r["offset"] = np.asarray(r["offset"], dtype=np.float64)
    return r


class Sweep:
    """The result of :func:`bench`: ``records`` (a list of dicts, one per
    run, the fields of ``records.jsonl``), ``records_jsonl`` (its exact
    bytes as ``ladder bench`` writes them) and ``timings`` (planning
    milliseconds per move by run; wall-clock, not deterministic)."""

    def __init__(self, records_jsonl: str, timings_csv: str) -> None:
        self.records_jsonl = records_jsonl
        self.records: List[Dict[str, Any]] = [
            json.loads(line) for line in records_jsonl.splitlines() if line
        ]
        self.timings: Dict[int, Optional[float]] = {}
        for line in timings_csv.splitlines()[1:]:
            run, ms = line.split(",")
            self.timings[int(run)] = float(ms) if ms else None

    def dataframe(self):  # -> pandas.DataFrame
        """The records as a pandas DataFrame (requires pandas), with the
        planning time as a column ``ms_per_move``."""
        import pandas as pd

        df = pd.DataFrame(self.records)
        df["ms_per_move"] = [self.timings.get(r) for r in df["run"]]
        return df

    def __len__(self) -> int:
        return len(self.records)

    def __repr__(self) -> str:
        return f"Sweep({len(self.records)} runs)"


def bench(
    items: Sequence[str] = (),
    policies: Optional[str] = None,
    budgets: Optional[Sequence[int]] = None,
    seeds: Optional[int] = None,
    noise: Optional[float] = None,
    step_limit: Optional[int] = None,
    threads: int = 1,
) -> Sweep:
    """Runs a sweep (``ladder bench ITEMS --policies ... --budgets ...``):
    suites and scenarios, policy pairs ``A[+B]`` comma-separated, budgets,
    seeds ``0..seeds`` of the velocity noise. The records are the same
    bytes as the command's for the same arguments, on any ``threads``."""
    out = _ladder.bench_sweep(
        [os.fspath(i) for i in items],
        policies,
        None if budgets is None else [int(b) for b in budgets],
        seeds,
        noise,
        step_limit,
        threads,
    )
    return Sweep(*out)


def grid(
    map: Union[str, "os.PathLike[str]"],
    scen: Union[str, "os.PathLike[str]"],
    planner: str = "astar",
    lookahead: int = 32,
    weight: float = 1.5,
) -> Dict[str, Any]:
    """Runs a planner on every row of a Moving AI scenario file (``ladder
    grid``): the summary (problems, solved, suboptimality, expansions...)."""
    return json.loads(
        _ladder.grid(os.fspath(map), os.fspath(scen), planner, lookahead, weight)
    )


__all__ = ["Sweep", "bench", "grid", "load_scenario", "run", "__version__"]
