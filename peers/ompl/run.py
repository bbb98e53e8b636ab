#!/usr/bin/env python3
"""The whole OMPL comparison: every scene x planner x seed, each planned by
plan_ladder.py in its own process (OMPL's seed is process-wide), validated
by `ladder validate`, written as a result directory in the harness's format
and summarized.

    cargo build --release
    python3 peers/ompl/run.py --out peers-out            # about 35 minutes on one core
    python3 peers/ompl/run.py --scenarios fig8 --seeds 3 --out peers-out/quick

Writes into --out:

- ompl/: manifest.json, records.jsonl (the harness's Record fields plus
  OMPL's own figures), timings.csv: a directory `ladder bench merge` reads;
- summary/: `ladder bench merge --combine ompl --out summary` (summary.md,
  records.csv, plots), with --ours DIR also our `ladder bench` rows;
- traces/: one trace per run (`ladder render` draws it);
- runs/: one record per run, reused by --resume;
- RESULTS.md: the table of medians and bests over the seeds.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
import plan_ladder  # noqa: E402

DEFAULT_SCENES = ["fig8", "fig8-rotate"] + [f"corridor-{l}" for l in range(400, 531, 10)] + ["den312d-room", "den312d-passage"]


def write_results(out: Path, records: list[dict], description: str) -> Path:
    d = out / "ompl"
    d.mkdir(parents=True, exist_ok=True)
    manifest = {"sweep": description, "runs": len(records), "shard": "1/1"}
    (d / "manifest.json").write_text(json.dumps(manifest, indent=2) + "\n")
    (d / "records.jsonl").write_text("".join(json.dumps(r) + "\n" for r in records))
    # OMPL plans once, offline: there is no per-move planning time.
    (d / "timings.csv").write_text("run,ms_per_move\n" + "".join(f"{r['run']},\n" for r in records))
    return d


def fmt(x, digits=0):
    return "-" if x is None else f"{x:.{digits}f}"


def results_table(records: list[dict], scenes: list[str], planners: list[str], ours: list[dict] | None = None) -> str:
    by = {}
    for r in records:
        by.setdefault((r["scenario"], r["planner"]), []).append(r)
    head = "| scene | pair bound |"
    rule = "|---|---|"
    pairs = []
    for r in ours or []:
        key = r["policy_a"] if r["policy_a"] == r["policy_b"] else f"{r['policy_a']}+{r['policy_b']}"
        key += "" if r["budget"] is None else f" ({r['budget']})"
        if key not in pairs:
            pairs.append(key)
    for key in pairs:
        head += f" `{key}` finish |"
        rule += "---|"
    for p in planners:
        name = "RRT-Connect" if p == "rrtconnect" else f"BIT* ({records[0]['bitstar_time']:g} s)" if records else "BIT*"
        head += f" {name} finish median / best | {name} planning s (median) | {name} valid |"
        rule += "---|---|---|"
    lines = [head, rule]
    for scn in scenes:
        name = plan_ladder.lm.load_scenario(scn).name
        rows = [r for p in planners for r in by.get((name, p), [])]
        bound = next((r["pair_bound"] for r in rows if r.get("pair_bound") is not None), None)
        line = f"| {name} | {fmt(bound, 1)} |"
        for key in pairs:
            mine = [
                r for r in ours
                if r["scenario"] == name
                and (r["policy_a"] if r["policy_a"] == r["policy_b"] else f"{r['policy_a']}+{r['policy_b']}")
                + ("" if r["budget"] is None else f" ({r['budget']})") == key
            ]
            cells = [str(r["finish_time"]) if r["finish_time"] is not None else f"{r['outcome']} at {r['steps']}" for r in mine]
            line += f" {', '.join(cells) if cells else '-'} |"
        for p in planners:
            rs = by.get((name, p), [])
            ok = [r["finish_time"] for r in rs if r.get("valid")]
            plan_s = [r["planning_time_s"] for r in rs if r.get("planning_time_s") is not None]
            why = {}
            for r in rs:
                if not r.get("valid"):
                    why[r["outcome"]] = why.get(r["outcome"], 0) + 1
            note = "" if not why else " (" + ", ".join(f"{n} {k}" for k, n in sorted(why.items())) + ")"
            line += (
                f" {fmt(statistics.median(ok)) if ok else '-'} / {min(ok) if ok else '-'} |"
                f" {fmt(statistics.median(plan_s), 3) if plan_s else '-'} |"
                f" {len(ok)} of {len(rs)}{note} |"
            )
        lines.append(line)
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenarios", nargs="+", default=DEFAULT_SCENES, help="scenario files, built-in names or corridor-L (default: fig8, fig8-rotate, corridor-400..530 step 10, den312d-room, den312d-passage)")
    ap.add_argument("--planners", default="rrtconnect,bitstar", help="comma-separated: rrtconnect, bitstar (default: both)")
    ap.add_argument("--seeds", type=int, default=20, help="seeds 1..N per scene and planner (default: 20)")
    ap.add_argument("--bitstar-time", type=float, default=5.0, help="BIT*'s budget in seconds (default: 5)")
    ap.add_argument("--rrt-time", type=float, default=10.0, help="RRT-Connect's time limit for its first solution (default: 10)")
    ap.add_argument("--out", type=Path, default=Path("peers-out"))
    ap.add_argument("--ours", type=Path, help="a `ladder bench` output directory whose rows the summary shows too")
    ap.add_argument("--resume", action="store_true", help="reuse the runs already in OUT/runs")
    ap.add_argument("--ladder", default=plan_ladder.default_ladder())
    a = ap.parse_args(argv)
    planners = [p.strip() for p in a.planners.split(",") if p.strip()]
    for p in planners:
        if p not in plan_ladder.PLANNERS:
            ap.error(f"--planners: unknown planner `{p}`, expected rrtconnect or bitstar")
    if a.seeds <= 0:
        ap.error("--seeds: expected an integer > 0")
    for s in a.scenarios:
        try:
            plan_ladder.lm.load_scenario(s)
        except plan_ladder.lm.ScenarioError as e:
            ap.error(f"--scenarios: {e}")
    (a.out / "runs").mkdir(parents=True, exist_ok=True)
    (a.out / "traces").mkdir(parents=True, exist_ok=True)
    jobs = [(s, p, seed) for s in a.scenarios for p in planners for seed in range(1, a.seeds + 1)]
    records = []
    t0 = time.time()
    for i, (scn, planner, seed) in enumerate(jobs):
        stem = f"{Path(scn).stem}-{planner}-{seed}"
        cache = a.out / "runs" / f"{stem}.json"
        if a.resume and cache.exists():
            rec = json.loads(cache.read_text())
        else:
            t = a.bitstar_time if planner == "bitstar" else a.rrt_time
            cmd = [sys.executable, str(HERE / "plan_ladder.py"), scn, "--planner", planner, "--time", str(t), "--seed", str(seed), "--trace", str(a.out / "traces" / f"{stem}.csv"), "--ladder", a.ladder]
            out = subprocess.run(cmd, capture_output=True, text=True)
            if out.returncode != 0:
                print(f"error: {' '.join(cmd)}: {out.stderr.strip()}", file=sys.stderr)
                return 2
            rec = json.loads(out.stdout.strip().splitlines()[-1])
            cache.write_text(json.dumps(rec) + "\n")
        rec["run"] = i
        rec["bitstar_time"] = a.bitstar_time
        records.append(rec)
        print(f"[{i + 1}/{len(jobs)} {time.time() - t0:.0f} s] {stem}: {rec['outcome']} {rec['finish_time']}", file=sys.stderr, flush=True)
    description = f"peers/ompl scenarios={','.join(a.scenarios)} planners={','.join(planners)} seeds=1..{a.seeds} bitstar_time={a.bitstar_time:g} rrt_time={a.rrt_time:g}"
    ompl_dir = write_results(a.out, records, description)
    parts = [str(a.ours)] if a.ours else []
    parts.append(str(ompl_dir))
    merged = subprocess.run([a.ladder, "bench", "merge", "--combine", *parts, "--out", str(a.out / "summary")], capture_output=True, text=True)
    if merged.returncode != 0:
        print(f"error: ladder bench merge: {merged.stderr.strip()}", file=sys.stderr)
        return 2
    ours = None
    if a.ours:
        ours = [json.loads(l) for l in (a.ours / "records.jsonl").read_text().splitlines() if l.strip()]
    table = results_table(records, a.scenarios, planners, ours)
    invalid = [r for r in records if r["outcome"].startswith("invalid")]
    unsolved = [r for r in records if r["outcome"] == "unsolved"]
    text = (
        "# OMPL beside `ladder`\n\n"
        f"`{' '.join(['python3', 'peers/ompl/run.py'] + (argv if argv is not None else sys.argv[1:]))}`\n\n"
        f"{description}; {len(records)} runs, {len(invalid)} invalid, {len(unsolved)} unsolved.\n"
        "Finish times are unit steps of the validated traces; planning times are wall-clock seconds of OMPL's solve "
        "(without simplification), median over all runs, an unsolved run counting its whole limit.\n"
        + (f"Columns in backticks: our records from `{a.ours}` (one per seed).\n" if a.ours else "")
        + "\n"
        + table
    )
    (a.out / "RESULTS.md").write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
