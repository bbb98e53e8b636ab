"""The ladder pair's model for the OMPL peer, without OMPL.

Everything here is the standard library only, so that it can be tested
without OMPL installed (``python3 -m unittest discover peers/ompl``):

- ``load_scenario``: a scenario of the project (a TOML file in the format
  of ``src/scenario/file.rs``, a built-in name, or ``corridor-L``) as a
  ``Scenario``: bounds, convex obstacles (counter-clockwise vertex lists),
  the robots, start and goal;
- ``Checker``: the exact test of a rigid ladder pose against the workspace
  (robot disks and the ladder segment inside the bounds and clear of every
  obstacle, touching counting as a collision, as in ``src/world.rs``), with
  an optional safety margin;
- ``time_parameterize``: a path of SE(2) poses to the unit-time samples
  of the simulator (``src/sim.rs``), each robot moving at most its speed
  per step;
- ``trace_text``: the samples in the trace format of ``src/output/trace.rs``.
"""

from __future__ import annotations

import json
import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

# Default number of sides of a circle's polygon (src/scenario/file.rs, CIRCLE_SIDES).
CIRCLE_SIDES = 24
# The simulator's finish tolerance (src/sim.rs, SimConfig::finish_tolerance).
FINISH_TOLERANCE = 0.1
# The first line of a trace file (src/output/trace.rs, MAGIC).
TRACE_MAGIC = "# ladder trace v1"
TRACE_COLUMNS = "t,ax,ay,bx,by,vax,vay,vbx,vby,offset"

REPO = Path(__file__).resolve().parents[2]
BUILTIN_DIR = REPO / "scenarios"


class ScenarioError(Exception):
    """A scenario that cannot be read: the message names the file and field."""


@dataclass
class Scenario:
    """A loaded scenario (the parts the planner needs)."""

    name: str
    ladder: float
    radius: tuple[float, float]
    speed: tuple[float, float]
    start: tuple[tuple[float, float], tuple[float, float]]
    goal: tuple[tuple[float, float], tuple[float, float]]
    bounds: tuple[float, float, float, float] | None  # (xmin, ymin, xmax, ymax)
    obstacles: list[list[tuple[float, float]]] = field(default_factory=list)
    finish_region: tuple[float, float, float, float] | None = None
    source: str = ""


# ---------------------------------------------------------------- geometry


def cross(o, a, b) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def convex_hull(points):
    """Counter-clockwise hull (Andrew's monotone chain), collinear points dropped."""
    pts = sorted(set((float(x), float(y)) for x, y in points))
    if len(pts) < 3:
        return pts
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def rectangle(lo, hi):
    return [(lo[0], lo[1]), (hi[0], lo[1]), (hi[0], hi[1]), (lo[0], hi[1])]


def circle_polygon(center, radius, n):
    """The regular n-gon circumscribing the circle, vertex i at angle 2 pi i / n
    (src/scenario/file.rs, circle_polygon)."""
    r = radius / math.cos(math.pi / n)
    return [
        (center[0] + r * math.cos(math.tau * i / n), center[1] + r * math.sin(math.tau * i / n))
        for i in range(n)
    ]


def point_segment_distance(p, a, b) -> float:
    dx, dy = b[0] - a[0], b[1] - a[1]
    den = dx * dx + dy * dy
    t = 0.0 if den == 0.0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / den))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def inside_convex(p, poly) -> bool:
    """Whether p lies in the closed counter-clockwise convex polygon."""
    n = len(poly)
    for i in range(n):
        if cross(poly[i], poly[(i + 1) % n], p) < 0.0:
            return False
    return True


def segments_intersect(a, b, c, d) -> bool:
    """Whether the closed segments ab and cd share a point."""
    d1, d2 = cross(c, d, a), cross(c, d, b)
    d3, d4 = cross(a, b, c), cross(a, b, d)
    if ((d1 > 0 and d2 < 0) or (d1 < 0 and d2 > 0)) and ((d3 > 0 and d4 < 0) or (d3 < 0 and d4 > 0)):
        return True

    def on(p, q, r):  # r on segment pq, given collinear
        return min(p[0], q[0]) <= r[0] <= max(p[0], q[0]) and min(p[1], q[1]) <= r[1] <= max(p[1], q[1])

    return (
        (d1 == 0 and on(c, d, a))
        or (d2 == 0 and on(c, d, b))
        or (d3 == 0 and on(a, b, c))
        or (d4 == 0 and on(a, b, d))
    )


def disk_polygon_distance(c, poly) -> float:
    """Distance from the point c to the convex polygon (0 inside)."""
    if inside_convex(c, poly):
        return 0.0
    n = len(poly)
    return min(point_segment_distance(c, poly[i], poly[(i + 1) % n]) for i in range(n))


def segment_polygon_distance(a, b, poly) -> float:
    """Distance from the segment ab to the convex polygon (0 if they meet)."""
    if inside_convex(a, poly) or inside_convex(b, poly):
        return 0.0
    n = len(poly)
    best = math.inf
    for i in range(n):
        p, q = poly[i], poly[(i + 1) % n]
        if segments_intersect(a, b, p, q):
            return 0.0
        best = min(
            best,
            point_segment_distance(a, p, q),
            point_segment_distance(b, p, q),
            point_segment_distance(p, a, b),
        )
    return best


def ladder_ends(x, y, theta, length):
    """Robot A's and B's centres (the ladder's ends) of the rigid pose."""
    h = length / 2.0
    ux, uy = math.cos(theta), math.sin(theta)
    return (x - h * ux, y - h * uy), (x + h * ux, y + h * uy)


class Checker:
    """Exact validity of rigid poses: robot disks and ladder inside the bounds
    and clear of every obstacle, with ``margin`` of clearance (0: exactly the
    rule of src/world.rs, touching an obstacle is a collision, touching a
    bound is not)."""

    def __init__(self, scn: Scenario, margin: float = 0.0, cell: float = 0.0):
        self.scn = scn
        self.margin = margin
        self.polys = scn.obstacles
        self.boxes = [
            (min(p[0] for p in poly), min(p[1] for p in poly), max(p[0] for p in poly), max(p[1] for p in poly))
            for poly in self.polys
        ]
        # A bucket grid of the obstacles' boxes, for maps with many obstacles.
        self.grid = None
        if len(self.polys) > 16:
            xs = [b[0] for b in self.boxes] + [b[2] for b in self.boxes]
            ys = [b[1] for b in self.boxes] + [b[3] for b in self.boxes]
            self.origin = (min(xs), min(ys))
            span = max(max(xs) - min(xs), max(ys) - min(ys))
            self.cell = cell if cell > 0 else max(span / 64.0, 1e-9)
            self.grid = {}
            for k, (x0, y0, x1, y1) in enumerate(self.boxes):
                for i in range(self._ix(x0), self._ix(x1) + 1):
                    for j in range(self._iy(y0), self._iy(y1) + 1):
                        self.grid.setdefault((i, j), []).append(k)

    def _ix(self, x):
        return math.floor((x - self.origin[0]) / self.cell)

    def _iy(self, y):
        return math.floor((y - self.origin[1]) / self.cell)

    def candidates(self, x0, y0, x1, y1):
        """Obstacles whose boxes meet the box [x0, x1] x [y0, y1]."""
        if self.grid is None:
            ids = range(len(self.polys))
        else:
            found = set()
            for i in range(self._ix(x0), self._ix(x1) + 1):
                for j in range(self._iy(y0), self._iy(y1) + 1):
                    found.update(self.grid.get((i, j), ()))
            ids = sorted(found)
        for k in ids:
            b = self.boxes[k]
            if b[0] <= x1 and b[2] >= x0 and b[1] <= y1 and b[3] >= y0:
                yield k

    def disk_clear(self, c, r) -> bool:
        m = self.margin
        reach = r + m
        for k in self.candidates(c[0] - reach, c[1] - reach, c[0] + reach, c[1] + reach):
            if disk_polygon_distance(c, self.polys[k]) <= reach:
                return False
        return True

    def segment_clear(self, a, b) -> bool:
        m = self.margin
        lo = (min(a[0], b[0]) - m, min(a[1], b[1]) - m)
        hi = (max(a[0], b[0]) + m, max(a[1], b[1]) + m)
        for k in self.candidates(lo[0], lo[1], hi[0], hi[1]):
            if segment_polygon_distance(a, b, self.polys[k]) <= m:
                return False
        return True

    def robots_clear(self, a, b) -> bool:
        """Robot disks and the ladder between their centres (the ladder's
        ends of a rigid pose), inside the bounds and clear of the obstacles."""
        s, m = self.scn, self.margin
        if s.bounds is not None:
            x0, y0, x1, y1 = s.bounds
            for p, r in ((a, s.radius[0]), (b, s.radius[1])):
                e = r + m
                if not (p[0] - e >= x0 and p[0] + e <= x1 and p[1] - e >= y0 and p[1] + e <= y1):
                    return False
        return self.disk_clear(a, s.radius[0]) and self.disk_clear(b, s.radius[1]) and self.segment_clear(a, b)

    def pose_clear(self, x, y, theta) -> bool:
        """The rigid pose: midpoint (x, y), direction theta of A -> B."""
        a, b = ladder_ends(x, y, theta, self.scn.ladder)
        return self.robots_clear(a, b)


# ---------------------------------------------------------------- scenarios


def _xy(v, file, name):
    if not (isinstance(v, list) and len(v) == 2 and all(isinstance(c, (int, float)) for c in v)):
        raise ScenarioError(f"{file}: {name}: expected [x, y], got {v!r}")
    x, y = float(v[0]), float(v[1])
    if not (math.isfinite(x) and math.isfinite(y)):
        raise ScenarioError(f"{file}: {name}: expected finite numbers, got {v!r}")
    return (x, y)


def _box(v, file, name):
    if not isinstance(v, dict) or set(v) != {"min", "max"}:
        raise ScenarioError(f"{file}: {name}: expected {{ min = [x, y], max = [x, y] }}, got {v!r}")
    lo, hi = _xy(v["min"], file, f"{name}.min"), _xy(v["max"], file, f"{name}.max")
    if not (lo[0] < hi[0] and lo[1] < hi[1]):
        raise ScenarioError(f"{file}: {name}: expected min < max in both axes, got {v!r}")
    return lo, hi


def parse_map(text: str, file) -> list[str]:
    """The rows of a Moving AI map (row 0 on top), checked as src/scenario/movingai.rs does."""
    lines = text.splitlines()
    if len(lines) < 4 or lines[0].strip() != "type octile":
        raise ScenarioError(f"{file}:1: expected `type octile`")
    dims = {}
    for n, key in ((2, "height"), (3, "width")):
        words = lines[n - 1].split()
        if len(words) != 2 or words[0] != key or not words[1].isdigit() or int(words[1]) == 0:
            raise ScenarioError(f"{file}:{n}: expected `{key} N` with a positive integer N")
        dims[key] = int(words[1])
    if lines[3].strip() != "map":
        raise ScenarioError(f"{file}:4: expected `map`")
    h, w = dims["height"], dims["width"]
    rows = [l.rstrip("\r") for l in lines[4 : 4 + h]]
    if len(rows) != h:
        raise ScenarioError(f"{file}: expected {h} map rows, found {len(rows)}")
    for i, r in enumerate(rows):
        if len(r) != w or any(c not in ".GS@OTW" for c in r):
            raise ScenarioError(f"{file}:{i + 5}: map row {i + 1} of {h}: expected {w} characters of .GS@OTW")
    return rows


def grid_rectangles(rows: list[str]):
    """Blocked cells as rectangles (x0, x1, y0, y1), exclusive ends, row 0 on
    top: runs of blocked cells in a row, merged with equal runs of the rows
    below, sorted (src/scenario/file.rs, grid_rectangles)."""
    h = len(rows)
    w = len(rows[0]) if rows else 0
    done, open_ = [], []
    for y in range(h + 1):
        runs = []
        if y < h:
            x = 0
            while x < w:
                if rows[y][x] in ".GS":
                    x += 1
                    continue
                x0 = x
                while x < w and rows[y][x] not in ".GS":
                    x += 1
                runs.append((x0, x))
        nxt = []
        for x0, x1, y0 in open_:
            if (x0, x1) in runs:
                runs.remove((x0, x1))
                nxt.append((x0, x1, y0))
            else:
                done.append((x0, x1, y0, y))
        nxt.extend((x0, x1, y) for x0, x1 in runs)
        open_ = nxt
    done.sort()
    return done


def scenario_from_spec(spec: dict, file: Path, read_map=None) -> Scenario:
    """A scenario from the parsed TOML (the format of src/scenario/file.rs)."""
    known = {"name", "description", "ladder", "workspace", "robots", "start", "goal", "run"}
    for k in spec:
        if k not in known:
            raise ScenarioError(f"{file}: {k}: unknown field, expected one of {sorted(known)}")
    l = spec.get("ladder")
    if not isinstance(l, (int, float)) or not l > 0 or not math.isfinite(l):
        raise ScenarioError(f"{file}: ladder: expected a finite number > 0, got {l!r}")
    robots = spec.get("robots", {})
    radius, speed = [], []
    for side in ("a", "b"):
        r = robots.get(side, {})
        radius.append(float(r.get("radius", 10.0)))
        speed.append(float(r.get("max_speed", 1.0)))
        for key, v in (("radius", radius[-1]), ("max_speed", speed[-1])):
            if not (v > 0 and math.isfinite(v)):
                raise ScenarioError(f"{file}: robots.{side}.{key}: expected a finite number > 0, got {v}")
    ends = {}
    for key in ("start", "goal"):
        v = spec.get(key)
        if not isinstance(v, dict) or "a" not in v or "b" not in v:
            raise ScenarioError(f"{file}: {key}: expected {{ a = [x, y], b = [x, y] }}")
        ends[key] = (_xy(v["a"], file, f"{key}.a"), _xy(v["b"], file, f"{key}.b"))
    ws = spec.get("workspace", {})
    bounds = None
    obstacles = []
    if "map" in ws:
        m = ws["map"]
        cell = float(m["cell"])
        origin = _xy(m.get("origin", [0.0, 0.0]), file, "workspace.map.origin")
        path = Path(file).parent / m["file"]
        try:
            text = read_map(path) if read_map else path.read_text()
        except OSError as e:
            raise ScenarioError(f"{file}: workspace.map.file: cannot read {path}: {e}") from e
        rows = parse_map(text, path)
        h, w = len(rows), len(rows[0])
        for x0, x1, y0, y1 in grid_rectangles(rows):
            lo = (origin[0] + x0 * cell, origin[1] + (h - y1) * cell)
            hi = (origin[0] + x1 * cell, origin[1] + (h - y0) * cell)
            obstacles.append(rectangle(lo, hi))
        bounds = (origin[0], origin[1], origin[0] + w * cell, origin[1] + h * cell)
    if "bounds" in ws:
        lo, hi = _box(ws["bounds"], file, "workspace.bounds")
        bounds = (lo[0], lo[1], hi[0], hi[1])
    for i, o in enumerate(ws.get("obstacles", [])):
        name = f"workspace.obstacles[{i}]"
        if not isinstance(o, dict) or len(o) != 1:
            raise ScenarioError(f"{file}: {name}: expected one of rectangle, circle, polygon")
        (kind, v), = o.items()
        if kind == "rectangle":
            lo, hi = _box(v, file, f"{name}.rectangle")
            obstacles.append(rectangle(lo, hi))
        elif kind == "circle":
            c = _xy(v["center"], file, f"{name}.circle.center")
            r = float(v["radius"])
            n = int(v.get("sides", CIRCLE_SIDES))
            if not 3 <= n <= 1024:
                raise ScenarioError(f"{file}: {name}.circle.sides: expected an integer in [3, 1024], got {n}")
            obstacles.append(convex_hull(circle_polygon(c, r, n)))
        elif kind == "polygon":
            pts = [_xy(p, file, f"{name}.polygon") for p in v]
            hull = convex_hull(pts)
            if len(hull) != len(pts):
                raise ScenarioError(f"{file}: {name}.polygon: expected the vertices of a convex polygon")
            obstacles.append(hull)
        else:
            raise ScenarioError(f"{file}: {name}: unknown obstacle `{kind}`, expected rectangle, circle or polygon")
    region = None
    run = spec.get("run", {})
    if "finish_region" in run:
        lo, hi = _box(run["finish_region"], file, "run.finish_region")
        region = (lo[0], lo[1], hi[0], hi[1])
    name = spec.get("name") or Path(file).stem
    return Scenario(
        name=name,
        ladder=float(l),
        radius=(radius[0], radius[1]),
        speed=(speed[0], speed[1]),
        start=ends["start"],
        goal=ends["goal"],
        bounds=bounds,
        obstacles=[convex_hull(p) for p in obstacles],
        finish_region=region,
        source=str(file),
    )


def corridor_scenario(l: float) -> Scenario:
    """``corridor-L``: the corridor of paper Sec. 4 as the search comparison
    builds it (src/scenario/file.rs, corridor; src/scenario/corridor.rs): width
    200, walls 10, lower leg 700, right leg l + 150, both robots on the
    middle line (100 from the inner walls), A in front at y = -150, the
    goals 50 from the right leg's end."""
    w, t, lower, right_leg = 200.0, 10.0, 700.0, l + 150.0
    bottom, right = -lower, w + right_leg
    walls = [
        rectangle((w, bottom - t), (right + t, 0.0)),
        rectangle((-t, bottom - t), (0.0, w + t)),
        rectangle((-t, w), (right + t, w + t)),
        rectangle((0.0, bottom - t), (w, bottom)),
        rectangle((right, 0.0), (right + t, w)),
    ]
    d = 100.0
    gf = (w + right_leg - 50.0, d)
    return Scenario(
        name=f"corridor-{l:g}",
        ladder=l,
        radius=(10.0, 10.0),
        speed=(1.0, 1.0),
        start=((w - d, -150.0), (w - d, -150.0 - l)),
        goal=(gf, (gf[0] - l, d)),
        bounds=None,
        obstacles=[convex_hull(p) for p in walls],
        source=f"corridor-{l:g}",
    )


def load_scenario(arg: str) -> Scenario:
    """A scenario file, a built-in name (scenarios/NAME.toml) or corridor-L,
    resolved as src/scenario/file.rs, resolve does."""
    path = Path(arg)
    if not path.exists():
        builtin = BUILTIN_DIR / f"{arg}.toml"
        if builtin.exists():
            path = builtin
        elif arg.startswith("corridor-"):
            try:
                l = float(arg[len("corridor-"):])
            except ValueError:
                raise ScenarioError(f"{arg}: expected a file, a built-in name or corridor-L") from None
            return corridor_scenario(l)
        else:
            raise ScenarioError(f"{arg}: cannot read the file (not a built-in name either)")
    try:
        spec = tomllib.loads(path.read_text())
    except tomllib.TOMLDecodeError as e:
        raise ScenarioError(f"{path}: {e}") from e
    except OSError as e:
        raise ScenarioError(f"{path}: cannot read the file: {e}") from e
    return scenario_from_spec(spec, path)


def compare_instance(scn: Scenario, inst: dict, tol: float = 1e-9) -> list[str]:
    """Differences between our scenario and the instance JSON `ladder`
    builds for it (``ladder scenarios --instance``); empty if they agree."""
    diffs = []

    def close(a, b):
        return abs(a - b) <= tol * max(1.0, abs(a), abs(b))

    pair = inst["pair"]
    if not close(pair["ladder_length"], scn.ladder):
        diffs.append(f"ladder: {scn.ladder} vs {pair['ladder_length']}")
    for i, side in enumerate("AB"):
        r = pair["robots"][i]
        if not (close(r["radius"], scn.radius[i]) and close(r["max_speed"], scn.speed[i])):
            diffs.append(f"robot {side}: {scn.radius[i]}, {scn.speed[i]} vs {r}")
        for key, ours in (("start", scn.start), ("goal", scn.goal)):
            p = inst[key]["pos"][i]
            if not (close(p[0], ours[i][0]) and close(p[1], ours[i][1])):
                diffs.append(f"{key} {side}: {ours[i]} vs {p}")
    b = inst["world"]["bounds"]
    if (b is None) != (scn.bounds is None) or (
        b is not None and not all(close(x, y) for x, y in zip(b["min"] + b["max"], scn.bounds))
    ):
        diffs.append(f"bounds: {scn.bounds} vs {b}")
    theirs = inst["world"]["obstacles"]
    if len(theirs) != len(scn.obstacles):
        diffs.append(f"obstacles: {len(scn.obstacles)} vs {len(theirs)}")
    else:
        for k, (ours, other) in enumerate(zip(scn.obstacles, theirs)):
            a, o = sorted(ours), sorted(tuple(p) for p in other)
            if len(a) != len(o) or not all(close(p[0], q[0]) and close(p[1], q[1]) for p, q in zip(a, o)):
                diffs.append(f"obstacle {k}: {ours} vs {other}")
    return diffs


# ---------------------------------------------------------------- motion


def wrap(a: float) -> float:
    """An angle difference in (-pi, pi]."""
    a = math.fmod(a, math.tau)
    if a > math.pi:
        a -= math.tau
    elif a <= -math.pi:
        a += math.tau
    return a


def densify(poses, max_turn: float):
    """SE(2) poses with every edge cut into pieces that turn at most
    ``max_turn`` radians, interpolated as OMPL's SE(2) space does (the
    midpoint linearly, the angle the short way round)."""
    out = [poses[0]]
    for (x0, y0, t0), (x1, y1, t1) in zip(poses, poses[1:]):
        dt = wrap(t1 - t0)
        k = max(1, math.ceil(abs(dt) / max_turn))
        for j in range(1, k + 1):
            f = j / k
            out.append((x0 + f * (x1 - x0), y0 + f * (y1 - y0), t0 + f * dt))
    return out


def robot_points(poses, length, start, goal):
    """Robot centres (A, B) along the poses; the actual start and goal
    centres replace the first and last pose's where they differ from the
    rigid pose (a start or goal whose distance is not exactly l)."""
    pts = [ladder_ends(x, y, t, length) for x, y, t in poses]
    if pts[0] != tuple(start):
        pts.insert(0, (tuple(start[0]), tuple(start[1])))
    if pts[-1] != tuple(goal):
        pts.append((tuple(goal[0]), tuple(goal[1])))
    return pts


def time_parameterize(pts, speed, goal, tolerance=FINISH_TOLERANCE):
    """Unit-time samples of the motion through the robot-centre pairs ``pts``.

    Between consecutive pairs each robot moves along its chord, both
    starting and stopping together; the segment takes
    max(|dA| / v_A, |dB| / v_B). The whole motion of duration T is sampled
    at N = ceil(T) unit steps (path time k T / N at step k, so no robot
    moves farther than its speed in a step: its chord is at most its path
    length), the last sample exactly the goal. As in the simulator, the
    run ends at the first sample with both robots within ``tolerance`` of
    their goals. Returns the samples [(A, B), ...], t = 0, 1, ..."""
    times = [0.0]
    for (a0, b0), (a1, b1) in zip(pts, pts[1:]):
        d = max(math.dist(a0, a1) / speed[0], math.dist(b0, b1) / speed[1])
        times.append(times[-1] + d)
    total = times[-1]
    n = max(1, math.ceil(total - 1e-9))
    samples = []
    i = 0
    for k in range(n + 1):
        if k == n:
            s = (tuple(goal[0]), tuple(goal[1]))
        else:
            tau = k * total / n
            while i + 1 < len(times) - 1 and times[i + 1] <= tau:
                i += 1
            seg = times[i + 1] - times[i]
            f = 0.0 if seg <= 0.0 else min(1.0, (tau - times[i]) / seg)
            (a0, b0), (a1, b1) = pts[i], pts[i + 1]
            s = (
                (a0[0] + f * (a1[0] - a0[0]), a0[1] + f * (a1[1] - a0[1])),
                (b0[0] + f * (b1[0] - b0[0]), b0[1] + f * (b1[1] - b0[1])),
            )
        samples.append(s)
        if all(math.dist(s[j], goal[j]) <= tolerance for j in range(2)):
            break
    return samples


def trace_text(scenario: str, policies: str, outcome: str, instance_json: str, samples, ladder: float) -> str:
    """The trace file (src/output/trace.rs): header with the instance, then
    t, positions, the velocity of each step (zero at the last instant) and
    the offset |D - l| / 2. Floats are written as Python's repr, which
    reads back to the same double."""
    lines = [
        TRACE_MAGIC,
        f"# scenario: {scenario}",
        f"# policies: {policies}",
        f"# outcome: {outcome}",
        f"# instance: {instance_json}",
        TRACE_COLUMNS,
    ]
    for t, (a, b) in enumerate(samples):
        if t + 1 < len(samples):
            na, nb = samples[t + 1]
            va, vb = (na[0] - a[0], na[1] - a[1]), (nb[0] - b[0], nb[1] - b[1])
        else:
            va = vb = (0.0, 0.0)
        offset = abs(math.dist(a, b) - ladder) / 2.0
        row = [t, a[0], a[1], b[0], b[1], va[0], va[1], vb[0], vb[1], offset]
        lines.append(",".join(repr(float(v)) if i else str(v) for i, v in enumerate(row)))
    lines.append(f"# end: {len(samples)} steps")  # the end marker (src/output/trace.rs, END)
    return "\n".join(lines) + "\n"


def instance_json(inst: dict) -> str:
    """The instance as one line of JSON (floats round-trip exactly)."""
    return json.dumps(inst, separators=(",", ":"))
