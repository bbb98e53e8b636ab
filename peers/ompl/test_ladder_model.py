"""Tests of the OMPL peer's geometry, scenario reading and time
parameterization; they need neither OMPL nor (but for one, skipped without
it) the `ladder` binary:

    python3 -m unittest discover -s peers/ompl -p 'test_*.py'
"""

import json
import math
import subprocess
import sys
import unittest
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import ladder_model as lm  # noqa: E402

SQUARE = lm.rectangle((0.0, 0.0), (10.0, 10.0))


def scenario(**kw):
    base = dict(
        name="t",
        ladder=100.0,
        radius=(10.0, 10.0),
        speed=(1.0, 1.0),
        start=((0.0, 0.0), (100.0, 0.0)),
        goal=((0.0, 50.0), (100.0, 50.0)),
        bounds=None,
        obstacles=[],
    )
    base.update(kw)
    return lm.Scenario(**base)


class Geometry(unittest.TestCase):
    def test_a_disk_touching_an_obstacle_collides(self):
        self.assertEqual(lm.disk_polygon_distance((15.0, 5.0), SQUARE), 5.0)
        self.assertEqual(lm.disk_polygon_distance((5.0, 5.0), SQUARE), 0.0)
        c = lm.Checker(scenario(obstacles=[SQUARE]))
        self.assertFalse(c.disk_clear((15.0, 5.0), 5.0))  # touching
        self.assertTrue(c.disk_clear((15.0 + 1e-9, 5.0), 5.0))
        # Near a corner the distance is to the vertex.
        self.assertAlmostEqual(lm.disk_polygon_distance((13.0, 14.0), SQUARE), 5.0)

    def test_segments_against_a_polygon(self):
        self.assertEqual(lm.segment_polygon_distance((-5.0, 5.0), (15.0, 5.0), SQUARE), 0.0)  # through
        self.assertEqual(lm.segment_polygon_distance((-5.0, 15.0), (5.0, 10.0), SQUARE), 0.0)  # ends on an edge
        self.assertEqual(lm.segment_polygon_distance((10.0, 20.0), (20.0, 10.0), SQUARE), math.sqrt(50.0))
        self.assertEqual(lm.segment_polygon_distance((2.0, 2.0), (3.0, 3.0), SQUARE), 0.0)  # inside
        self.assertAlmostEqual(lm.segment_polygon_distance((-3.0, -1.0), (20.0, -1.0), SQUARE), 1.0)
        c = lm.Checker(scenario(obstacles=[SQUARE]), margin=1.0)
        self.assertFalse(c.segment_clear((-3.0, -1.0), (20.0, -1.0)))  # within the margin
        self.assertTrue(c.segment_clear((-3.0, -1.5), (20.0, -1.5)))

    def test_a_pose_is_checked_with_both_disks_the_ladder_and_the_bounds(self):
        post = lm.rectangle((49.0, -1.0), (51.0, 1.0))  # under the middle of the ladder
        c = lm.Checker(scenario(obstacles=[post]))
        self.assertFalse(c.pose_clear(50.0, 0.0, 0.0))
        self.assertFalse(c.pose_clear(50.0, 50.0, math.pi / 2))  # upright, A on the post
        self.assertTrue(c.pose_clear(50.0, 62.0, math.pi / 2))  # A 11 above the post
        self.assertFalse(c.pose_clear(50.0, 61.0, math.pi / 2))  # A's disk touches it
        self.assertTrue(c.pose_clear(50.0, 5.0, 0.0))
        b = lm.Checker(scenario(bounds=(0.0, 0.0, 200.0, 100.0)))
        self.assertTrue(b.pose_clear(60.0, 10.0, 0.0))  # disk A touches x = 0 and y = 0: allowed
        self.assertFalse(b.pose_clear(60.0, 9.0, 0.0))
        self.assertFalse(b.pose_clear(59.0, 50.0, 0.0))

    def test_many_obstacles_use_the_bucket_grid_with_the_same_answers(self):
        posts = [lm.rectangle((x, y), (x + 3.0, y + 3.0)) for x in range(0, 200, 10) for y in range(0, 200, 10)]
        grid = lm.Checker(scenario(obstacles=posts))
        self.assertIsNotNone(grid.grid)
        flat = lm.Checker(scenario(obstacles=posts))
        flat.grid = None
        for k in range(400):
            x, y, t = (k * 7.3) % 200, (k * 13.1) % 200, k * 0.1
            self.assertEqual(grid.pose_clear(x, y, t), flat.pose_clear(x, y, t), (x, y, t))

    def test_a_circle_is_the_circumscribed_polygon(self):
        pts = lm.circle_polygon((1.0, 2.0), 5.0, 8)
        self.assertAlmostEqual(pts[0][0], 1.0 + 5.0 / math.cos(math.pi / 8))
        for i in range(8):  # every edge touches the circle
            a, b = pts[i], pts[(i + 1) % 8]
            self.assertAlmostEqual(lm.point_segment_distance((1.0, 2.0), a, b), 5.0)

    def test_hull_is_counter_clockwise(self):
        hull = lm.convex_hull([(1, 1), (0, 0), (1, 0), (0, 1), (0.5, 0.5)])
        self.assertEqual(len(hull), 4)
        area = sum(lm.cross((0, 0), hull[i], hull[(i + 1) % 4]) for i in range(4))
        self.assertGreater(area, 0)


class Scenarios(unittest.TestCase):
    def test_map_rectangles_cover_exactly_the_blocked_cells(self):
        rows = ["#.##", "#.##", "####", "..#."]
        rects = lm.grid_rectangles(rows)
        covered = [[0] * 4 for _ in range(4)]
        for x0, x1, y0, y1 in rects:
            for y in range(y0, y1):
                for x in range(x0, x1):
                    covered[y][x] += 1
        for y, row in enumerate(rows):
            for x, ch in enumerate(row):
                self.assertEqual(covered[y][x], int(ch == "#"), (x, y))
        self.assertLessEqual(len(rects), 5)
        self.assertEqual(len(lm.grid_rectangles(["##.", "##.", "..#"])), 2)

    def test_row_zero_is_the_top_row(self):
        spec = {"ladder": 10.0, "start": {"a": [0, 0], "b": [10, 0]}, "goal": {"a": [0, 5], "b": [10, 5]},
                "workspace": {"map": {"file": "m.map", "cell": 10.0}}}
        text = "type octile\nheight 2\nwidth 3\nmap\n@..\n...\n"
        s = lm.scenario_from_spec(spec, Path("x/s.toml"), read_map=lambda p: text)
        self.assertEqual(s.bounds, (0.0, 0.0, 30.0, 20.0))
        self.assertEqual(sorted(s.obstacles[0]), sorted(lm.rectangle((0.0, 10.0), (10.0, 20.0))))

    def test_bad_fields_are_named(self):
        with self.assertRaisesRegex(lm.ScenarioError, r"s.toml: workspace.obstacles\[0\].polygon"):
            lm.scenario_from_spec({"ladder": 1.0, "start": {"a": [0, 0], "b": [1, 0]}, "goal": {"a": [0, 0], "b": [1, 0]},
                                   "workspace": {"obstacles": [{"polygon": [[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]]}]}},
                                  Path("s.toml"))
        with self.assertRaisesRegex(lm.ScenarioError, "ladder"):
            lm.scenario_from_spec({"ladder": -1.0}, Path("s.toml"))

    def test_every_scene_reads_as_ladder_builds_it(self):
        exe = lm.REPO / "target" / "release" / "ladder"
        if not exe.exists():
            self.skipTest("no target/release/ladder (cargo build --release)")
        names = [p.stem for p in sorted(lm.BUILTIN_DIR.glob("*.toml"))] + [f"corridor-{l}" for l in range(400, 531, 10)]
        for name in names:
            out = subprocess.run([str(exe), "scenarios", "--instance", name], capture_output=True, text=True, check=True)
            inst = json.loads(out.stdout)["instance"]
            self.assertEqual(lm.compare_instance(lm.load_scenario(name), inst), [], name)
        wrong = lm.load_scenario("corridor-400")
        wrong.obstacles[4] = lm.rectangle((750.0, 0.0), (760.0, 201.0))
        out = subprocess.run([str(exe), "scenarios", "--instance", "corridor-400"], capture_output=True, text=True, check=True)
        self.assertEqual(len(lm.compare_instance(wrong, json.loads(out.stdout)["instance"])), 1)


class Motion(unittest.TestCase):
    def check_samples(self, samples, speed, start, goal):
        self.assertEqual(samples[0], (tuple(start[0]), tuple(start[1])))
        self.assertEqual(samples[-1], (tuple(goal[0]), tuple(goal[1])))
        for (a0, b0), (a1, b1) in zip(samples, samples[1:]):
            self.assertLessEqual(math.dist(a0, a1), speed[0] * (1 + 1e-12))
            self.assertLessEqual(math.dist(b0, b1), speed[1] * (1 + 1e-12))

    def test_a_translation_takes_its_length_at_full_speed(self):
        start, goal = ((0.0, 0.0), (100.0, 0.0)), ((0.0, 50.0), (100.0, 50.0))
        s = lm.time_parameterize([start, goal], (1.0, 1.0), goal)
        self.assertEqual(len(s) - 1, 50)
        self.check_samples(s, (1.0, 1.0), start, goal)
        s = lm.time_parameterize([start, ((0.0, 50.5), (100.0, 50.5))], (1.0, 1.0), ((0.0, 50.5), (100.0, 50.5)))
        self.assertEqual(len(s) - 1, 51)  # 50.5 rounds up

    def test_the_slower_robot_sets_each_segments_time(self):
        # A quarter turn about the midpoint: both robots move on arcs of radius 50.
        poses = [(50.0, 0.0, 0.0), (50.0, 0.0, math.pi / 2)]
        dense = lm.densify(poses, math.radians(1.0))
        self.assertEqual(len(dense), 91)
        start, goal = ((0.0, 0.0), (100.0, 0.0)), ((50.0, -50.0), (50.0, 50.0))
        pts = lm.robot_points(dense, 100.0, start, goal)
        for a, b in pts:
            self.assertAlmostEqual(math.dist(a, (50.0, 0.0)), 50.0, delta=1e-9)
            self.assertAlmostEqual(math.dist(a, b), 100.0, delta=1e-9)
        chords = sum(math.dist(a0, a1) for (a0, _), (a1, _) in zip(pts, pts[1:]))
        for speed in ((1.0, 1.0), (1.0, 2.0), (3.0, 0.5)):
            s = lm.time_parameterize(pts, speed, goal)
            self.check_samples(s, speed, start, goal)
            self.assertEqual(len(s) - 1, math.ceil(chords / min(speed)))

    def test_the_run_ends_at_the_first_finish(self):
        start = ((0.0, 0.0), (100.0, 0.0))
        near = ((0.0, 9.95), (100.0, 9.95))
        goal = ((0.0, 10.0), (100.0, 10.0))
        s = lm.time_parameterize([start, near, goal], (1.0, 1.0), goal)
        # 10 steps of 0.995: the ninth lands at 8.955, the tenth on the goal.
        self.assertEqual(len(s) - 1, 10)
        # A goal within the tolerance of the start: finished at t = 0, as in the simulator.
        close = ((0.0, 0.05), (100.0, 0.05))
        self.assertEqual(lm.time_parameterize([start, close], (1.0, 1.0), close), [start])

    def test_densify_turns_the_short_way(self):
        d = lm.densify([(0.0, 0.0, 3.1), (0.0, 0.0, -3.1)], math.radians(1.0))
        turn = sum(abs(lm.wrap(b[2] - a[2])) for a, b in zip(d, d[1:]))
        self.assertAlmostEqual(turn, 2 * math.pi - 6.2)
        self.assertTrue(all(abs(lm.wrap(b[2] - a[2])) <= math.radians(1.0) + 1e-12 for a, b in zip(d, d[1:])))

    def test_trace_text_has_the_header_and_ten_columns(self):
        samples = [((0.1, 0.2), (100.1, 0.2)), ((0.1, 1.2), (100.1, 1.2))]
        text = lm.trace_text("s", "p | p", "o", '{"x":1}', samples, 100.0)
        lines = text.splitlines()
        self.assertEqual(lines[0], lm.TRACE_MAGIC)
        self.assertEqual(lines[4], '# instance: {"x":1}')
        self.assertEqual(lines[5], lm.TRACE_COLUMNS)
        row = lines[6].split(",")
        self.assertEqual(len(row), 10)
        self.assertEqual(float(row[6]), 1.2 - 0.2)  # the step's velocity
        self.assertEqual(lines[7].split(",")[5:9], ["0.0"] * 4)


if __name__ == "__main__":
    unittest.main()
