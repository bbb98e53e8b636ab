"""ladder_py against the `ladder` binary on the same inputs: the same
outcomes and traces, records byte for byte, errors with the same message."""

import json
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np
import pytest

import ladder_py

ROOT = Path(__file__).resolve().parents[2]


def ladder_bin() -> str:
    exe = os.environ.get("LADDER_BIN") or shutil.which("ladder")
    if exe is None:
        # The binary cargo built: release if there is one, else the test build.
        for profile in ("release", "debug"):
            exe = str(ROOT / "target" / profile / "ladder")
            if Path(exe).exists():
                break
    assert Path(exe).exists(), "build the binary (cargo build) or set LADDER_BIN"
    return exe


def cli(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([ladder_bin(), *args], capture_output=True, text=True)


def test_run_equals_the_command_and_returns_arrays():
    r = ladder_py.run("fig3-L200", policy="alg1")
    report = json.loads(cli("run", "fig3-L200", "--policy", "alg1", "--json").stdout)
    assert (r["outcome"], r["finish_time"], r["steps"]) == (
        report["outcome"],
        report["finish_time"],
        report["steps"],
    )
    assert r["max_offset"] == report["max_offset"]
    n = r["steps"] + 1
    assert r["t"].shape == (n,) and r["a"].shape == (n, 2) and r["b"].shape == (n, 2)
    assert r["t"][0] == 0 and r["t"][-1] == r["steps"]
    assert np.all(r["offset"] <= 10.0)
    # The trace the command saves, row by row.
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "run.csv"
        cli("run", "fig3-L200", "--policy", "alg1", "--trace", str(path))
        rows = [l for l in path.read_text().splitlines() if l and not l.startswith("#")]
        header = rows[0].split(",")
        data = [dict(zip(header, l.split(","))) for l in rows[1:]]
    assert len(data) == n
    last = data[-1]
    assert float(last["ax"]) == pytest.approx(r["a"][-1][0], abs=1e-9)
    assert float(last["by"]) == pytest.approx(r["b"][-1][1], abs=1e-9)


def test_a_dict_scenario_equals_its_file():
    text = (ROOT / "scenarios" / "fig8.toml").read_text()
    import tomllib

    spec = tomllib.loads(text)
    a = ladder_py.load_scenario(spec)
    b = ladder_py.load_scenario("fig8")
    assert a["instance"] == b["instance"]
    r = ladder_py.run(spec, policy="alg1", step_limit=50)
    assert r["steps"] == 50 and r["outcome"] == "step-limit"


def test_bench_records_are_the_commands_bytes():
    args = dict(
        items=["fig3-L200", "fig8"],
        policies="alg1,alg1+lss-lrta",
        budgets=[4],
        seeds=2,
        noise=0.05,
        step_limit=40,
    )
    sweep = ladder_py.bench(**args, threads=2)
    with tempfile.TemporaryDirectory() as d:
        out = cli(
            "bench", "fig3-L200", "fig8", "--policies", "alg1,alg1+lss-lrta",
            "--budgets", "4", "--seeds", "2", "--noise", "0.05", "--step-limit", "40",
            "--threads", "1", "--out", d,
        )
        assert out.returncode == 0, out.stderr
        assert sweep.records_jsonl == (Path(d) / "records.jsonl").read_text()
    assert len(sweep) == 8  # per scene: alg1 x 2 seeds, alg1+lss-lrta x 1 budget x 2 seeds
    assert {r["scenario"] for r in sweep.records} == {"fig3-L200", "fig8"}
    assert set(sweep.timings) == {r["run"] for r in sweep.records}
    pd = pytest.importorskip("pandas")
    df = sweep.dataframe()
    assert isinstance(df, pd.DataFrame) and len(df) == 8 and "ms_per_move" in df


def test_grid_equals_the_command():
    maps = ROOT / "data" / "movingai"
    m, s = maps / "maps" / "empty-32-32.map", maps / "scen" / "empty-32-32-even-1.scen"
    ours = ladder_py.grid(m, s, planner="lrta", lookahead=1)
    theirs = json.loads(
        cli("grid", str(m), str(s), "--planner", "lrta", "--lookahead", "1", "--json").stdout
    )
    for k in ("problems", "solved", "optimal_matches", "mean_suboptimality", "moves"):
        assert ours[k] == theirs[k], k


def test_errors_carry_the_librarys_message():
    with tempfile.TemporaryDirectory() as d:
        bad = Path(d) / "bad.toml"
        bad.write_text("name = \"x\"\nladder = -5.0\n")
        with pytest.raises(ValueError) as e:
            ladder_py.run(bad)
        message = str(e.value)
        assert message.startswith(str(bad)), message
        assert message in cli("run", str(bad)).stderr
    with pytest.raises(ValueError, match="unknown"):
        ladder_py.run("fig8", policy="nosuchpolicy")
    with pytest.raises(ValueError, match="not a suite"):
        ladder_py.bench(["nosuchsuite"])
    with pytest.raises(ValueError, match="planner"):
        ladder_py.grid("a.map", "a.scen", planner="nope")
