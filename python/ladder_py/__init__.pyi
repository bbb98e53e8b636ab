"""Type stubs of ladder_py (see its docstrings)."""

import os
from typing import Any, Dict, List, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

ScenarioSource = Union[str, os.PathLike[str], Dict[str, Any]]

def load_scenario(scenario: ScenarioSource) -> Dict[str, Any]: ...
def run(
    scenario: ScenarioSource,
    policy: Optional[str] = ...,
    partner: Optional[str] = ...,
    step_limit: Optional[int] = ...,
) -> Dict[str, Any]:
    """Keys include outcome, detail, finish_time, steps, max_offset,
    lower_bound, pair_bound, expansions_per_move, ms_per_move, and the
    arrays t: (n,) int64, a: (n, 2) float64, b: (n, 2) float64,
    offset: (n,) float64."""
    ...

class Sweep:
    records_jsonl: str
    records: List[Dict[str, Any]]
    timings: Dict[int, Optional[float]]
    def __init__(self, records_jsonl: str, timings_csv: str) -> None: ...
    def dataframe(self) -> Any: ...
    def __len__(self) -> int: ...

def bench(
    items: Sequence[str] = ...,
    policies: Optional[str] = ...,
    budgets: Optional[Sequence[int]] = ...,
    seeds: Optional[int] = ...,
    noise: Optional[float] = ...,
    step_limit: Optional[int] = ...,
    threads: int = ...,
) -> Sweep: ...
def grid(
    map: Union[str, os.PathLike[str]],
    scen: Union[str, os.PathLike[str]],
    planner: str = ...,
    lookahead: int = ...,
    weight: float = ...,
) -> Dict[str, Any]: ...
