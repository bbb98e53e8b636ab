"""End-to-end test of plan_ladder.py: OMPL plans fig8, `ladder validate`
accepts the trace. Skipped without OMPL or without target/release/ladder."""

import importlib.util
import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
LADDER = HERE.parents[1] / "target" / "release" / "ladder"


@unittest.skipUnless(importlib.util.find_spec("ompl") and LADDER.exists(), "needs ompl and target/release/ladder")
class PlanLadder(unittest.TestCase):
    def plan(self, *args):
        out = subprocess.run([sys.executable, str(HERE / "plan_ladder.py"), *args], capture_output=True, text=True)
        return out.returncode, out.stdout, out.stderr

    def test_rrtconnect_on_fig8_gives_a_valid_reproducible_trace(self):
        with tempfile.TemporaryDirectory() as d:
            trace = Path(d) / "t.csv"
            code, out, err = self.plan("fig8", "--seed", "2", "--trace", str(trace))
            self.assertEqual(code, 0, err)
            r = json.loads(out)
            self.assertEqual(r["outcome"], "reached", r)
            self.assertTrue(r["valid"])
            self.assertEqual(r["policy_a"], "ompl:rrtconnect")
            # A valid motion cannot beat the straight-line bound (400 on fig8).
            self.assertGreaterEqual(r["finish_time"], r["lower_bound"])
            v = subprocess.run([str(LADDER), "validate", str(trace), "--json"], capture_output=True, text=True)
            self.assertEqual(v.returncode, 0, v.stdout)
            self.assertEqual(json.loads(v.stdout)["finish_time"], r["finish_time"])
            # The same seed, the same motion (RRT-Connect stops at its first solution).
            _, again, _ = self.plan("fig8", "--seed", "2")
            self.assertEqual(json.loads(again)["finish_time"], r["finish_time"])

    def test_bad_input_exits_2(self):
        self.assertEqual(self.plan("no-such-scene")[0], 2)
        self.assertEqual(self.plan("fig8", "--seed", "0")[0], 2)


if __name__ == "__main__":
    unittest.main()
