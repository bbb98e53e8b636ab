//! Scenario files: a workspace, the pair, start and goal, and optional run
//! defaults, in TOML (or JSON, chosen by the `.json` extension).
//!
//! ```toml
//! name = "fig8"
//! ladder = 100.0
//!
//! [workspace]
//! bounds = { min = [0.0, 0.0], max = [600.0, 400.0] }
//! obstacles = [
//!     { rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },
//!     { circle = { center = [450.0, 60.0], radius = 20.0 } },
//!     { polygon = [[0.0, 0.0], [30.0, 0.0], [0.0, 30.0]] },
//! ]
//! # or a Moving AI grid, `cell` world units per cell, its lower-left corner at `origin`:
//! # map = { file = "../data/movingai/maps/den312d.map", cell = 10.0, origin = [0.0, 0.0] }
//!
//! [robots]
//! a = { radius = 10.0, max_speed = 1.0 }
//! b = { radius = 10.0, max_speed = 1.0 }
//!
//! [start]
//! a = [100.0, 150.0]
//! b = [100.0, 250.0]
//!
//! [goal]
//! a = [500.0, 150.0]
//! b = [500.0, 250.0]
//!
//! [run]                      # all optional
//! policy = "lss-lrta:budget=16"
//! partner = "alg1"           # robot B's policy (default: the same as A's)
//! step_limit = 3000
//! finish_region = { min = [420.0, 0.0], max = [600.0, 400.0] }
//! ```
//!
//! Conventions:
//!
//! - Robot A's entries come first everywhere; omitted robots get the
//!   defaults of [`Robot`] (radius 10, speed 1).
//! - A circle is approximated by the regular polygon with `sides` vertices
//!   (default: `24`) circumscribing it (its edges touch the circle), so the
//!   obstacle is never smaller than the circle.
//! - A polygon must be convex: its convex hull is used, and a list of points
//!   that is not in convex position is an error rather than silently hulled.
//!   A polygon of more than [`MAX_HULL_VERTICES`](crate::world::MAX_HULL_VERTICES)
//!   (4096) vertices, a finely sampled circle say, is replaced by a
//!   circumscribing polygon of at most that many (it grows by about
//!   `2e-5 r`, never shrinks; [`Obstacle::convex_hull`](crate::world::Obstacle::convex_hull)).
//! - A Moving AI map's row 0 is its top row: cell `(x, y)` of a map of height
//!   `h` covers `[ox + x c, ox + (x + 1) c] x [oy + (h - 1 - y) c, oy + (h - y) c]`.
//!   Blocked cells (every character but `.`, `G` and `S`) become rectangles:
//!   runs of blocked cells in a row, merged with equal runs of the rows below.
//!   The map's outline is the workspace bounds unless `bounds` is given.
//!   The map path is relative to the scenario file.
//!
//! Everything is validated before anything runs ([`load`]):
//! each error names the file, and the line (syntax errors) or the field.

use crate::error::FileError;
use crate::model::{ModelError, Pair, PairState, Point, Robot, Side};
use crate::sim::Instance;
use crate::world::{Bounds, Obstacle, World};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The largest magnitude of a coordinate or length in a scenario file
/// (default limit: `1e9`): beyond it the geometry's arithmetic loses the
/// precision the collision checks need (a unit step of 1 beside 1e16 is
/// lost), so such a file is refused with the field named.
pub const MAX_COORDINATE: f64 = 1e9;

/// Default number of sides of a circle's polygon (default: `24`).
pub const CIRCLE_SIDES: usize = 24;

/// A point written `[x, y]`: exactly two numbers (a third or a missing
/// one is an error naming the field, in TOML as in JSON).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
#[serde(transparent)]
pub struct Xy(pub [f64; 2]);

impl std::ops::Deref for Xy {
    type Target = [f64; 2];
    fn deref(&self) -> &[f64; 2] {
        &self.0
    }
}

impl<'de> Deserialize<'de> for Xy {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Xy, D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        match v[..] {
            [x, y] => Ok(Xy([x, y])),
            _ => Err(serde::de::Error::invalid_length(
                v.len(),
                &"a point [x, y] of two numbers",
            )),
        }
    }
}

fn pt(p: Xy) -> Point {
    Point::new(p[0], p[1])
}

/// An axis-aligned box.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoxSpec {
    /// The lower-left corner.
    pub min: Xy,
    /// The upper-right corner.
    pub max: Xy,
}

/// A circle, approximated by a circumscribed regular polygon.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CircleSpec {
    /// The centre.
    pub center: Xy,
    /// The radius.
    pub radius: f64,
    /// Number of polygon sides (default: [`CIRCLE_SIDES`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sides: Option<usize>,
}

/// One obstacle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
pub enum ObstacleSpec {
    /// An axis-aligned rectangle.
    Rectangle(BoxSpec),
    /// A circle.
    Circle(CircleSpec),
    /// A convex polygon given by its vertices (any order of a convex polygon's vertices).
    Polygon(Vec<Xy>),
}

/// A Moving AI grid as the workspace.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MapSpec {
    /// Path of the `.map` file, relative to the scenario file.
    pub file: PathBuf,
    /// Side of one cell in world units.
    pub cell: f64,
    /// World position of the map's lower-left corner (default: `[0, 0]`).
    #[serde(default)]
    pub origin: Xy,
}

/// The workspace.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceSpec {
    /// Bounds (default: none, or the map's outline).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounds: Option<BoxSpec>,
    /// A Moving AI map whose blocked cells are obstacles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map: Option<MapSpec>,
    /// Obstacles (after the map's, if any).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub obstacles: Vec<ObstacleSpec>,
}

/// One value per robot.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerRobot<T> {
    /// Robot A's.
    pub a: T,
    /// Robot B's.
    pub b: T,
}

/// A robot in a file (fields default to [`Robot::default`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    /// Radius (default: `10`).
    #[serde(default = "default_radius")]
    pub radius: f64,
    /// Maximum speed (default: `1`).
    #[serde(default = "default_speed")]
    pub max_speed: f64,
}

fn default_radius() -> f64 {
    Robot::default().radius
}
fn default_speed() -> f64 {
    Robot::default().max_speed
}

impl Default for RobotSpec {
    fn default() -> Self {
        RobotSpec {
            radius: default_radius(),
            max_speed: default_speed(),
        }
    }
}

fn default_robots() -> PerRobot<RobotSpec> {
    PerRobot {
        a: RobotSpec::default(),
        b: RobotSpec::default(),
    }
}

/// Optional defaults of `ladder run` and `ladder bench` for this scenario.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunDefaults {
    /// Robot A's policy, `NAME[:PARAMS]` (see [`crate::policy::spec`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub policy: Option<String>,
    /// Robot B's policy (default: the same as A's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub partner: Option<String>,
    /// The simulator's step limit.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step_limit: Option<u64>,
    /// The run also finishes when both robot centres are in this box.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub finish_region: Option<BoxSpec>,
}

/// The contents of a scenario file, as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    /// A short name (default: the file's stem).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// One line on what the scenario shows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Ladder length l.
    pub ladder: f64,
    /// The workspace (default: free space).
    #[serde(default)]
    pub workspace: WorkspaceSpec,
    /// The robots (default: radius 10, speed 1 each).
    #[serde(default = "default_robots")]
    pub robots: PerRobot<RobotSpec>,
    /// Start centres.
    pub start: PerRobot<Xy>,
    /// Goal centres.
    pub goal: PerRobot<Xy>,
    /// Run defaults.
    #[serde(default)]
    pub run: RunDefaults,
}

/// A loaded, validated scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Its name.
    pub name: String,
    /// One line on what it shows.
    pub description: Option<String>,
    /// Where it came from (a path, or the built-in's path), for messages.
    pub source: PathBuf,
    /// The instance.
    pub instance: Instance,
    /// The run defaults; policy names are checked by the registry.
    pub run: RunDefaults,
    /// The finish region, if any.
    pub finish_region: Option<Bounds>,
}

/// Converts a byte offset into a 1-based line number.
fn line_of(text: &str, offset: usize) -> usize {
    let end = offset.min(text.len());
    text.as_bytes()[..end]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// Parses the text of a scenario file: TOML, or JSON if `file` ends in `.json`.
///
/// ```
/// use ladder::scenario::file::parse_spec;
/// use std::path::Path;
/// let err = parse_spec("ladder = 100\nstart = 3\n", Path::new("s.toml")).unwrap_err();
/// assert!(err.to_string().starts_with("s.toml:2: "), "{err}");
/// ```
pub fn parse_spec(text: &str, file: &Path) -> Result<ScenarioSpec, FileError> {
    let is_json = file
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    if is_json {
        serde_json::from_str(text)
            .map_err(|e| FileError::line(file, e.line().max(1), strip_position(&e.to_string())))
    } else {
        toml::from_str(text).map_err(|e| {
            FileError::line(
                file,
                e.span().map_or(1, |s| line_of(text, s.start)),
                e.message().trim(),
            )
        })
    }
}

/// serde_json appends " at line L column C"; the line is reported separately.
fn strip_position(m: &str) -> String {
    match m.rfind(" at line ") {
        Some(i) => m[..i].to_string(),
        None => m.to_string(),
    }
}

/// Loads the `.map` file and turns blocked cells into rectangles.
///
/// ```
/// use ladder::scenario::file::grid_rectangles;
/// let g = heuristics::OccupancyGrid::from_rows(&["##.", "##.", "..#"]).unwrap();
/// // The 2x2 block merges into one rectangle; the lone cell is another.
/// assert_eq!(grid_rectangles(&g).len(), 2);
/// ```
pub fn grid_rectangles(grid: &heuristics::OccupancyGrid) -> Vec<(usize, usize, usize, usize)> {
    // (x0, x1, y0, y1): cells x0..x1, rows y0..y1 (exclusive ends, row 0 on top).
    let mut done: Vec<(usize, usize, usize, usize)> = Vec::new();
    let mut open: Vec<(usize, usize, usize)> = Vec::new(); // (x0, x1, y0) of runs open in the previous row
    for y in 0..=grid.height() {
        let mut runs = Vec::new();
        if y < grid.height() {
            let mut x = 0;
            while x < grid.width() {
                if grid.is_free(x as i64, y as i64) {
                    x += 1;
                    continue;
                }
                let x0 = x;
                while x < grid.width() && !grid.is_free(x as i64, y as i64) {
                    x += 1;
                }
                runs.push((x0, x));
            }
        }
        let mut next = Vec::new();
        for &(x0, x1, y0) in &open {
            if let Some(i) = runs.iter().position(|&r| r == (x0, x1)) {
                runs.remove(i);
                next.push((x0, x1, y0));
            } else {
                done.push((x0, x1, y0, y));
            }
        }
        next.extend(runs.into_iter().map(|(x0, x1)| (x0, x1, y)));
        open = next;
    }
    done.sort_unstable();
    done
}

impl ScenarioSpec {
    /// Builds and validates the scenario; `file` names it in errors and
    /// anchors the map path, which is read from disk.
    pub fn into_scenario(self, file: &Path) -> Result<Scenario, FileError> {
        self.into_scenario_with(file, &|path: &Path| std::fs::read_to_string(path))
    }

    /// As [`ScenarioSpec::into_scenario`], with the map file's text given by
    /// `read_map` (called with the map path resolved against `file`): the
    /// built-in scenarios read their maps from the copies embedded in the
    /// binary ([`BUILTIN_MAPS`]).
    pub fn into_scenario_with(
        self,
        file: &Path,
        read_map: &dyn Fn(&Path) -> std::io::Result<String>,
    ) -> Result<Scenario, FileError> {
        let field = |field: &str, message: String| FileError::field(file, field, message);
        if let Some(name) = &self.name {
            // Records, summaries and file names are keyed by it.
            if name.trim().is_empty() {
                return Err(field(
                    "name",
                    format!("expected a non-empty name (or none: the file's stem), got {name:?}"),
                ));
            }
        }
        let model = |field_name: &str, e: ModelError| {
            let ModelError::Invalid {
                expected, value, ..
            } = e;
            field(field_name, format!("expected {expected}, got {value}"))
        };
        let finite = |name: &str, p: Xy| -> Result<Point, FileError> {
            for v in p.0 {
                crate::model::require_finite(name, v).map_err(|e| model(name, e))?;
                if v.abs() > MAX_COORDINATE {
                    return Err(field(
                        name,
                        format!("expected coordinates within +-{MAX_COORDINATE:e}, got {v:e}"),
                    ));
                }
            }
            Ok(pt(p))
        };
        let length = |name: &str, v: f64| -> Result<(), FileError> {
            crate::model::require_positive(name, v).map_err(|e| model(name, e))?;
            if v > MAX_COORDINATE {
                return Err(field(
                    name,
                    format!("expected a length of at most {MAX_COORDINATE:e}, got {v:e}"),
                ));
            }
            Ok(())
        };
        let boxed = |name: &str, b: BoxSpec| -> Result<Bounds, FileError> {
            let (lo, hi) = (
                finite(&format!("{name}.min"), b.min)?,
                finite(&format!("{name}.max"), b.max)?,
            );
            Bounds::new(lo, hi).ok_or_else(|| {
                field(
                    name,
                    format!(
                        "expected min < max in both axes, got min [{}, {}] max [{}, {}]",
                        b.min[0], b.min[1], b.max[0], b.max[1]
                    ),
                )
            })
        };

        length("ladder", self.ladder)?;
        let robots = [("a", self.robots.a), ("b", self.robots.b)].map(|(n, r)| (n, r));
        let mut pair_robots = [Robot::default(); 2];
        for (i, (n, r)) in robots.iter().enumerate() {
            length(&format!("robots.{n}.radius"), r.radius)?;
            length(&format!("robots.{n}.max_speed"), r.max_speed)?;
            pair_robots[i] = Robot {
                radius: r.radius,
                max_speed: r.max_speed,
            };
        }
        let pair = Pair {
            robots: pair_robots,
            ladder_length: self.ladder,
        };
        let radii = pair_robots[0].radius + pair_robots[1].radius;
        if self.ladder < radii {
            return Err(field(
                "ladder",
                format!(
                    "a ladder of {} between robots of radii {} and {} puts them inside each other; expected a length of at least {radii}",
                    self.ladder, pair_robots[0].radius, pair_robots[1].radius
                ),
            ));
        }

        let mut world = World::free();
        if let Some(map) = &self.workspace.map {
            length("workspace.map.cell", map.cell)?;
            let origin = finite("workspace.map.origin", map.origin)?;
            let base = file.parent().unwrap_or(Path::new(""));
            let path = base.join(&map.file);
            let text = read_map(&path).map_err(|source| {
                field(
                    "workspace.map.file",
                    format!("cannot read {}: {source}", path.display()),
                )
            })?;
            let grid = crate::scenario::movingai::parse_map(&text, &path)
                .map_err(|e| field("workspace.map.file", e.to_string()))?;
            let (c, h) = (map.cell, grid.height());
            let extent = c * grid.width().max(grid.height()) as f64;
            if extent > MAX_COORDINATE {
                return Err(field(
                    "workspace.map.cell",
                    format!(
                        "a cell of {c} makes the map {extent:e} wide; expected at most {MAX_COORDINATE:e}"
                    ),
                ));
            }
            for (x0, x1, y0, y1) in grid_rectangles(&grid) {
                let lo = Point::new(origin.x + x0 as f64 * c, origin.y + (h - y1) as f64 * c);
                let hi = Point::new(origin.x + x1 as f64 * c, origin.y + (h - y0) as f64 * c);
                let cell = Obstacle::rectangle(lo, hi).ok_or_else(|| {
                    field(
                        "workspace.map.cell",
                        format!("expected a cell size that gives cells of positive area, got {c}"),
                    )
                })?;
                world.obstacles.push(cell);
            }
            world.bounds = Bounds::new(
                origin,
                Point::new(
                    origin.x + grid.width() as f64 * c,
                    origin.y + grid.height() as f64 * c,
                ),
            );
        }
        if let Some(b) = self.workspace.bounds {
            world.bounds = Some(boxed("workspace.bounds", b)?);
        }
        for (i, o) in self.workspace.obstacles.iter().enumerate() {
            let name = format!("workspace.obstacles[{i}]");
            let obstacle = match o {
                ObstacleSpec::Rectangle(b) => {
                    let name = format!("{name}.rectangle");
                    let b = boxed(&name, *b)?;
                    Obstacle::rectangle(b.min, b.max).ok_or_else(|| {
                        field(&name, "expected a rectangle of positive area".into())
                    })?
                }
                ObstacleSpec::Circle(c) => {
                    let centre = finite(&format!("{name}.circle.center"), c.center)?;
                    length(&format!("{name}.circle.radius"), c.radius)?;
                    let n = c.sides.unwrap_or(CIRCLE_SIDES);
                    if !(3..=1024).contains(&n) {
                        return Err(field(
                            &format!("{name}.circle.sides"),
                            format!("expected an integer in [3, 1024], got {n}"),
                        ));
                    }
                    circle_polygon(centre, c.radius, n).ok_or_else(|| {
                        field(
                            &format!("{name}.circle"),
                            "expected a circle of positive area".into(),
                        )
                    })?
                }
                ObstacleSpec::Polygon(pts) => {
                    let name = format!("{name}.polygon");
                    let pts = pts
                        .iter()
                        .map(|p| finite(&name, *p))
                        .collect::<Result<Vec<_>, _>>()?;
                    let hull = Obstacle::convex_hull(&pts).ok_or_else(|| {
                        field(
                            &name,
                            "expected at least three points that are not collinear".into(),
                        )
                    })?;
                    // Past MAX_HULL_VERTICES the obstacle is circumscribed
                    // (world::circumscribe), so count the corners of the exact hull.
                    let corners = if pts.len() > crate::world::MAX_HULL_VERTICES {
                        crate::world::hull_corners(&pts)
                    } else {
                        hull.vertices().len()
                    };
                    if corners != pts.len() {
                        return Err(field(
                            &name,
                            format!(
                                "expected the vertices of a convex polygon, but {} of the {} points are not corners of their convex hull (split a non-convex wall into convex pieces)",
                                pts.len() - corners,
                                pts.len()
                            ),
                        ));
                    }
                    hull
                }
            };
            world.obstacles.push(obstacle);
        }

        let start = PairState::new(
            finite("start.a", self.start.a)?,
            finite("start.b", self.start.b)?,
        );
        let goal = PairState::new(
            finite("goal.a", self.goal.a)?,
            finite("goal.b", self.goal.b)?,
        );
        let radius = pair.robots[0].radius.min(pair.robots[1].radius);
        for (name, s) in [("start", &start), ("goal", &goal)] {
            if s.distance() < radii {
                return Err(field(
                    name,
                    format!(
                        "the robots' centres are {:.3} apart, so the robots overlap; expected at least the sum of the radii, {radii}",
                        s.distance()
                    ),
                ));
            }
            let offset = s.offset(pair.ladder_length);
            if offset > radius {
                return Err(field(
                    name,
                    format!(
                        "the robots are {:.3} apart, so the offset |D - l| / 2 = {offset:.3} exceeds the robot radius {radius}; expected a distance within 2 r of the ladder length {}",
                        s.distance(),
                        pair.ladder_length
                    ),
                ));
            }
            if let Some(contact) = world.check_state(&pair, s) {
                let at = match &contact {
                    crate::world::Contact::RobotBounds(side)
                    | crate::world::Contact::RobotObstacle { side, .. } => {
                        format!("{name}.{}", side_key(*side))
                    }
                    _ => name.to_string(),
                };
                return Err(field(
                    &at,
                    format!("{contact}; expected a free configuration"),
                ));
            }
        }
        let finish_region = match self.run.finish_region {
            Some(b) => {
                let r = boxed("run.finish_region", b)?;
                if let Some(w) = world.bounds
                    && (r.max.x < w.min.x
                        || r.min.x > w.max.x
                        || r.max.y < w.min.y
                        || r.min.y > w.max.y)
                {
                    return Err(field(
                        "run.finish_region",
                        "the region lies outside the workspace bounds, so no run can finish; expected a region that meets them".into(),
                    ));
                }
                Some(r)
            }
            None => None,
        };
        if self.run.step_limit == Some(0) {
            return Err(field(
                "run.step_limit",
                "expected an integer >= 1 (the number of unit steps a run may take), got 0".into(),
            ));
        }
        let instance = Instance {
            pair,
            world,
            start,
            goal,
        };
        instance
            .validate()
            .map_err(|e| field("start", e.to_string()))?;
        let name = self.name.clone().unwrap_or_else(|| {
            file.file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_default()
        });
        Ok(Scenario {
            name,
            description: self.description,
            source: file.to_path_buf(),
            instance,
            run: self.run,
            finish_region,
        })
    }
}

fn side_key(side: Side) -> &'static str {
    match side {
        Side::A => "a",
        Side::B => "b",
    }
}

/// The regular `n`-gon circumscribing the circle (edges tangent to it).
fn circle_polygon(centre: Point, radius: f64, n: usize) -> Option<Obstacle> {
    let r = radius / (std::f64::consts::PI / n as f64).cos();
    let pts: Vec<Point> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            Point::new(centre.x + r * a.cos(), centre.y + r * a.sin())
        })
        .collect();
    Obstacle::convex_hull(&pts)
}

/// Parses and validates a scenario from its text; `file` is used for
/// messages and to resolve the map path.
///
/// ```
/// use ladder::scenario::file::parse_scenario;
/// use std::path::Path;
/// let text = "ladder = 100\nstart = { a = [0, 0], b = [100, 0] }\ngoal = { a = [0, 50], b = [100, 50] }\n";
/// let s = parse_scenario(text, Path::new("free.toml")).unwrap();
/// assert_eq!(s.name, "free");
/// let bad = text.replace("[100, 0]", "[150, 0]");
/// let err = parse_scenario(&bad, Path::new("free.toml")).unwrap_err();
/// assert!(err.to_string().starts_with("free.toml: start: "), "{err}");
/// ```
pub fn parse_scenario(text: &str, file: &Path) -> Result<Scenario, FileError> {
    parse_spec(text, file)?.into_scenario(file)
}

/// Reads, parses and validates a scenario file.
pub fn load(path: &Path) -> Result<Scenario, FileError> {
    let text = std::fs::read_to_string(path).map_err(|e| FileError::unreadable(path, e))?;
    parse_scenario(&text, path)
}

// The built-in scenarios live in `super::builtin`; their names stay
// reachable from here, where the format's users look for them.
pub use super::builtin::{
    BUILTIN, BUILTIN_MAPS, builtin, builtin_dir, builtin_names, corridor, named, resolve,
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn merged_rectangles_cover_exactly_the_blocked_cells() {
        let rows = ["#.##", "#.##", "####", "..#."];
        let g = heuristics::OccupancyGrid::from_rows(&rows).unwrap();
        let rects = grid_rectangles(&g);
        let mut covered = vec![vec![0; 4]; 4];
        for (x0, x1, y0, y1) in &rects {
            for row in covered.iter_mut().take(*y1).skip(*y0) {
                for c in row.iter_mut().take(*x1).skip(*x0) {
                    *c += 1;
                }
            }
        }
        for (y, row) in rows.iter().enumerate() {
            for (x, ch) in row.chars().enumerate() {
                assert_eq!(covered[y][x], usize::from(ch == '#'), "cell ({x}, {y})");
            }
        }
        assert!(rects.len() <= 5, "{rects:?}");
    }

    #[test]
    fn a_circle_polygon_contains_the_circle() {
        let o = circle_polygon(Point::new(1.0, 2.0), 5.0, 8).unwrap();
        let w = World::with_obstacles(vec![o]);
        let near = w.nearest_to_disk(Point::new(1.0, 2.0 + 5.0 + 1e-9), 0.0, 1.0);
        assert!(near.is_some_and(|p| p.distance <= 0.0));
    }
}
