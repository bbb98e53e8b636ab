#!/usr/bin/env python3
"""Plan the rigid ladder of a `ladder` scenario with OMPL, then check the
motion with `ladder validate` and print a record in the harness's format.

    python3 peers/ompl/plan_ladder.py fig8 --planner bitstar --time 5 --seed 1 \
        --trace fig8-bitstar-1.csv

The pair is planned as one rigid body in SE(2): the state is the ladder's
midpoint (x, y) and the direction of A -> B; robot A sits at m - (l/2) u and
B at m + (l/2) u. A state is valid when both robot disks and the ladder
segment are inside the bounds and at least --margin away from every
obstacle (exact disk/segment-versus-convex-polygon tests, ladder_model.py).
The path is time-parameterized for the two robots' speed limits and sampled
at unit time (the simulator's steps), written as a trace, and replayed by
`ladder validate`, whose verdict decides the record's outcome and finish
time. See README.md for the choices and their defaults.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import ladder_model as lm  # noqa: E402

PLANNERS = ("rrtconnect", "bitstar")
DEFAULTS = {
    # Clearance kept from every obstacle and bound while planning; covers the
    # corners the unit-time samples cut (at most half a step, 0.5 for speed 1).
    "margin": 0.5,
    # Largest motion (of the midpoint, and of a ladder end by turning) between
    # two states OMPL checks along an edge.
    "check_step": 0.5,
    # Largest turn of one piece of the executed path (radians): the robots'
    # chords then stay within l (1 - cos(turn / 2)) / 2 of the rigid arc
    # (3e-4 for l = 530).
    "max_turn": math.radians(0.25),
}


def default_ladder() -> str:
    built = lm.REPO / "target" / "release" / "ladder"
    return str(built) if built.exists() else "ladder"


def policy_name(planner: str, time_limit: float) -> str:
    return "ompl:rrtconnect" if planner == "rrtconnect" else f"ompl:bitstar:time={time_limit:g}"


def ladder_instance(ladder: str, scenario: str) -> dict:
    """The instance `ladder` builds for the scenario (the trace header's)."""
    out = subprocess.run([ladder, "scenarios", "--instance", scenario], capture_output=True, text=True)
    if out.returncode != 0:
        raise lm.ScenarioError(f"`{ladder} scenarios --instance {scenario}` failed: {out.stderr.strip()}")
    return json.loads(out.stdout)


def plan(scn: lm.Scenario, planner: str, seed: int, time_limit: float, margin: float, check_step: float, simplify: bool):
    """Runs OMPL; returns (poses or None, figures)."""
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LOG_ERROR)
    # OMPL seeds every random generator it creates from this seed; it must be
    # set before the first one exists (one process per run), and 0 is refused.
    ou.RNG.setSeed(seed)
    l = scn.ladder
    space = ob.SE2StateSpace()
    if scn.bounds is not None:
        x0, y0, x1, y1 = scn.bounds
    else:
        xs = [p[0] for poly in scn.obstacles for p in poly] + [p[0] for p in scn.start + scn.goal]
        ys = [p[1] for poly in scn.obstacles for p in poly] + [p[1] for p in scn.start + scn.goal]
        x0, y0, x1, y1 = min(xs), min(ys), max(xs), max(ys)
    b = ob.RealVectorBounds(2)
    b.setLow(0, x0)
    b.setHigh(0, x1)
    b.setLow(1, y0)
    b.setHigh(1, y1)
    space.setBounds(b)
    # Distance = |midpoint motion| + (l/2) |turn|: the turn weighs what it
    # moves the robots (OMPL's default weight 0.5 makes turning nearly free).
    space.setSubspaceWeight(1, l / 2.0)
    ss = og.SimpleSetup(space)
    checker = lm.Checker(scn, margin)
    calls = [0]

    def valid(s) -> bool:
        calls[0] += 1
        return checker.pose_clear(s.getX(), s.getY(), s.getYaw())

    ss.setStateValidityChecker(valid)
    si = ss.getSpaceInformation()
    si.setStateValidityCheckingResolution(check_step / space.getMaximumExtent())

    def pose(p):
        (ax, ay), (bx, by) = p
        st = space.allocState()
        st.setXY((ax + bx) / 2.0, (ay + by) / 2.0)
        yaw = math.atan2(by - ay, bx - ax)
        # OMPL's SO(2) is [-pi, pi): atan2's pi is out of its bounds.
        st.setYaw(-math.pi if yaw >= math.pi else yaw)
        return st

    start, goal = pose(scn.start), pose(scn.goal)
    figures = {"planner": planner, "time_limit": time_limit, "margin": margin, "check_step": check_step}
    for name, st in (("start", start), ("goal", goal)):
        if not valid(st):
            figures["error"] = f"the rigid {name} pose is not clear by the margin {margin}"
            return None, figures
    ss.setStartAndGoalStates(start, goal)
    ss.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    p = og.RRTConnect(si) if planner == "rrtconnect" else og.BITstar(si)
    ss.setPlanner(p)
    ss.solve(time_limit)
    figures["planning_time_s"] = ss.getLastPlanComputationTime()
    figures["validity_checks"] = calls[0]
    if planner == "bitstar":
        figures["iterations"] = p.numIterations()
        figures["batches"] = p.numBatches()
    if not ss.haveExactSolutionPath():
        figures["error"] = f"no exact solution within {time_limit:g} s"
        return None, figures
    path = ss.getSolutionPath()
    figures["raw_path_length"] = path.length()
    figures["raw_path_states"] = path.getStateCount()
    figures["simplified"] = simplify
    if simplify:
        ss.simplifySolution()  # duration 0: OMPL's PathSimplifier::simplifyMax
        figures["simplify_time_s"] = ss.getLastSimplificationTime()
        path = ss.getSolutionPath()
    figures["path_length"] = path.length()
    figures["path_states"] = path.getStateCount()
    poses = [(s.getX(), s.getY(), s.getYaw()) for s in path.getStates()]
    return poses, figures


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario", help="a scenario file, a built-in name, or corridor-L")
    ap.add_argument("--planner", choices=PLANNERS, default="rrtconnect")
    ap.add_argument("--time", type=float, default=None, help="time budget in seconds (default: 5 for BIT*, 10 for RRT-Connect, which stops at its first solution)")
    ap.add_argument("--seed", type=int, default=1, help="OMPL's random seed, > 0 (default: 1)")
    ap.add_argument("--margin", type=float, default=DEFAULTS["margin"])
    ap.add_argument("--check-step", type=float, default=DEFAULTS["check_step"])
    ap.add_argument("--max-turn-deg", type=float, default=math.degrees(DEFAULTS["max_turn"]))
    ap.add_argument("--no-simplify", action="store_true", help="keep the planner's raw path")
    ap.add_argument("--trace", type=Path, help="where to write the trace (default: none is kept)")
    ap.add_argument("--ladder", default=default_ladder(), help="the ladder binary (default: target/release/ladder)")
    ap.add_argument("--run", type=int, default=0, help="the record's run index")
    a = ap.parse_args(argv)
    if a.seed <= 0:
        ap.error("--seed: expected an integer > 0 (OMPL ignores the seed 0)")
    for flag, v in (("--margin", a.margin), ("--check-step", a.check_step), ("--max-turn-deg", a.max_turn_deg)):
        if not (math.isfinite(v) and v >= 0 and (flag == "--margin" or v > 0)):
            ap.error(f"{flag}: expected a finite number > 0 (>= 0 for --margin), got {v}")
    time_limit = a.time if a.time is not None else (5.0 if a.planner == "bitstar" else 10.0)
    try:
        scn = lm.load_scenario(a.scenario)
        header = ladder_instance(a.ladder, a.scenario)
    except lm.ScenarioError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    diffs = lm.compare_instance(scn, header["instance"])
    if diffs:
        print(f"error: {a.scenario}: our reading differs from ladder's: " + "; ".join(diffs[:5]), file=sys.stderr)
        return 2
    scn.finish_region = tuple(header["finish_region"]["min"] + header["finish_region"]["max"]) if header["finish_region"] else None
    poses, figures = plan(scn, a.planner, a.seed, time_limit, a.margin, a.check_step, not a.no_simplify)
    policy = policy_name(a.planner, time_limit)
    record = {
        "run": a.run,
        "scenario": scn.name,
        "ladder": scn.ladder,
        "policy_a": policy,
        "policy_b": policy,
        "budget": None,
        "seed": a.seed,
        "outcome": "unsolved",
        "finish_time": None,
        "steps": 0,
        "lower_bound": None,
        "pair_bound": None,
        "ratio": None,
        "max_offset": 0.0,
        "expansions_per_move": None,
    }
    record.update(figures)
    if poses is not None:
        dense = lm.densify(poses, math.radians(a.max_turn_deg))
        pts = lm.robot_points(dense, scn.ladder, scn.start, scn.goal)
        samples = lm.time_parameterize(pts, scn.speed, scn.goal)
        text = lm.trace_text(
            scn.name,
            f"{policy} | {policy}",
            f"planned by OMPL, {len(samples) - 1} unit steps",
            lm.instance_json(header["instance"]),
            samples,
            scn.ladder,
        )
        trace = a.trace
        tmp = None
        if trace is None:
            import tempfile

            fd, tmp = tempfile.mkstemp(suffix=".csv")
            os.close(fd)
            trace = Path(tmp)
        trace.parent.mkdir(parents=True, exist_ok=True)
        trace.write_text(text)
        out = subprocess.run([a.ladder, "validate", str(trace), "--scenario", a.scenario, "--json"], capture_output=True, text=True)
        if tmp:
            os.unlink(tmp)
        if out.returncode not in (0, 1):
            print(f"error: ladder validate: {out.stderr.strip()}", file=sys.stderr)
            return 2
        v = json.loads(out.stdout)
        record.update(
            {
                "outcome": "reached" if v["valid"] else f"invalid:{v['violation']['kind']}",
                "finish_time": v["finish_time"] if v["valid"] else None,
                "steps": v["steps"],
                "lower_bound": v["lower_bound"],
                "pair_bound": v["pair_bound"],
                "ratio": v["ratio"],
                "max_offset": v["max_offset"],
                "valid": v["valid"],
                "violation": v["violation"],
                "max_speed_ratio": v["max_speed_ratio"],
                "trace": str(a.trace) if a.trace else None,
            }
        )
    print(json.dumps(record), flush=True)
    sys.stderr.flush()
    # nanobind reports OMPL's objects alive at interpreter exit as leaks;
    # skip that teardown (everything is written and flushed).
    os._exit(0)


if __name__ == "__main__":
    sys.exit(main())
