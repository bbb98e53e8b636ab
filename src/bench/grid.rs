//! `ladder grid`: run a planner on every row of a Moving AI scenario file.
//!
//! The grid is 8-connected with straight cost 1, diagonal cost sqrt(2) and
//! no corner cutting, as the scenario files' optimal lengths assume; the
//! heuristic is the octile distance. Real-time planners start each row with
//! nothing learned (each row has its own goal).
//!
//! A "move" is one planning call: LRTA* and RTA* then execute one action,
//! LSS-LRTA* and RTAA* the whole path to the best frontier state. The
//! expansions per move are what the lookahead bounds. For the offline
//! planners (A*, weighted A*) a problem is one move.

use std::f64::consts::SQRT_2;
use std::fmt;

#[cfg(feature = "cli")]
use clap::builder::TypedValueParser as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use heuristics::{Connectivity, OccupancyGrid, octile};
use planners::{
    AgentStatus, DenseAStar, DenseDomain, Domain, PlannerConfig, PlannerId, RealTimePlanner,
    Status, Successor, Unlimited, run_agent,
};

use crate::error::FileError;
use crate::scenario::movingai::{self, ScenarioRow};

/// A cell `(x, y)` of the grid.
pub type Cell = (usize, usize);

/// An 8-connected [`OccupancyGrid`] as a [`planners::Domain`] with one goal
/// cell. Actions are the cells moved to.
///
/// The moves out of every cell are computed once, when the domain is built
/// (one byte per cell, from [`OccupancyGrid::for_each_neighbour`], in its
/// order), so that generating successors reads one byte instead of
/// testing up to 16 cells; the grid is therefore fixed once the domain
/// exists ([`GridDomain::grid`] reads it).
///
/// # Example
///
/// ```
/// use heuristics::OccupancyGrid;
/// use ladder::bench::grid::GridDomain;
/// use planners::{astar, Domain};
/// let d = GridDomain::new(OccupancyGrid::from_rows(&["...", ".#.", "..."]).unwrap(), (2, 2));
/// let out = astar(&d, (0, 0), &|c: &(usize, usize)| d.octile(c));
/// assert_eq!(out.cost, 4.0);
/// ```
#[derive(Clone, Debug)]
pub struct GridDomain {
    grid: OccupancyGrid,
    /// The goal cell.
    pub goal: Cell,
    /// Per cell (row by row), bit `k` set if move [`MOVES`]`[k]` is allowed.
    moves: Vec<u8>,
}

/// The moves out of one cell of a [`GridDomain`]
/// ([`GridDomain::neighbours`]).
///
/// # Example
///
/// See [`GridDomain::neighbours`].
#[derive(Clone, Copy, Debug)]
pub struct Neighbours {
    from: Cell,
    /// The moves not yet returned.
    mask: u8,
}

impl Iterator for Neighbours {
    type Item = (Cell, f64);
    #[inline]
    fn next(&mut self) -> Option<(Cell, f64)> {
        if self.mask == 0 {
            return None;
        }
        let (dx, dy, cost) = MOVES[self.mask.trailing_zeros() as usize];
        self.mask &= self.mask - 1;
        let c = (
            self.from.0.wrapping_add_signed(dx),
            self.from.1.wrapping_add_signed(dy),
        );
        Some((c, cost))
    }
}

/// The moves of [`OccupancyGrid::for_each_neighbour`], in its order (four
/// straight, then four diagonal), with their costs.
const MOVES: [(isize, isize, f64); 8] = [
    (1, 0, 1.0),
    (-1, 0, 1.0),
    (0, 1, 1.0),
    (0, -1, 1.0),
    (1, 1, SQRT_2),
    (-1, 1, SQRT_2),
    (1, -1, SQRT_2),
    (-1, -1, SQRT_2),
];

impl GridDomain {
    /// A domain with this grid and goal.
    ///
    /// # Example
    ///
    /// See [`GridDomain`].
    pub fn new(grid: OccupancyGrid, goal: Cell) -> Self {
        let (w, h) = (grid.width(), grid.height());
        let mut moves = vec![0_u8; w * h];
        for y in 0..h {
            for x in 0..w {
                let mask = &mut moves[y * w + x];
                grid.for_each_neighbour(x, y, Connectivity::Eight, |nx, ny, cost| {
                    let (dx, dy) = (nx as isize - x as isize, ny as isize - y as isize);
                    let k = MOVES
                        .iter()
                        .position(|&(mx, my, c)| (mx, my) == (dx, dy) && c == cost)
                        .expect("a move of the 8-connected grid");
                    *mask |= 1 << k;
                });
            }
        }
        GridDomain { grid, goal, moves }
    }

    /// The grid.
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::OccupancyGrid;
    /// let d = ladder::bench::grid::GridDomain::new(OccupancyGrid::new(4, 2), (0, 0));
    /// assert_eq!(d.grid().width(), 4);
    /// ```
    pub fn grid(&self) -> &OccupancyGrid {
        &self.grid
    }

    /// The moves out of cell `c` (none if `c` is outside the grid): the
    /// cells reached and the costs, those of
    /// [`OccupancyGrid::for_each_neighbour`] (8-connected, no corner
    /// cutting) in its order, read from the byte of `c` without
    /// allocating.
    ///
    /// # Example
    ///
    /// ```
    /// use heuristics::OccupancyGrid;
    /// use ladder::bench::grid::GridDomain;
    /// let d = GridDomain::new(OccupancyGrid::from_rows(&["..", "#."]).unwrap(), (1, 1));
    /// let n: Vec<_> = d.neighbours((0, 0)).collect();
    /// // (1, 1) is not reachable diagonally: (0, 1) is blocked.
    /// assert_eq!(n, vec![((1, 0), 1.0)]);
    /// assert_eq!(d.neighbours((5, 0)).count(), 0);
    /// ```
    #[inline]
    pub fn neighbours(&self, c: Cell) -> Neighbours {
        let w = self.grid.width();
        let mask = if c.0 < w {
            self.moves.get(c.1 * w + c.0).copied().unwrap_or(0)
        } else {
            0
        };
        Neighbours { from: c, mask }
    }

    /// The octile distance from `c` to the goal.
    ///
    /// # Example
    ///
    /// See [`GridDomain`].
    #[inline]
    pub fn octile(&self, c: &Cell) -> f64 {
        octile(
            [c.0 as f64, c.1 as f64],
            [self.goal.0 as f64, self.goal.1 as f64],
        )
    }
}

impl Domain for GridDomain {
    type State = Cell;
    type Key = Cell;
    type Action = Cell;
    #[inline]
    fn key(&self, s: &Cell) -> Cell {
        *s
    }
    /// [`GridDomain::neighbours`].
    #[inline]
    fn successors(&self, s: &Cell, out: &mut Vec<Successor<Cell, Cell>>) {
        for (c, cost) in self.neighbours(*s) {
            out.push(Successor {
                state: c,
                action: c,
                cost,
            });
        }
    }
    #[inline]
    fn is_goal(&self, s: &Cell) -> bool {
        *s == self.goal
    }
}

/// Cells are numbered row by row, `y * width + x`, for
/// [`planners::DenseAStar`].
///
/// # Example
///
/// ```
/// use heuristics::OccupancyGrid;
/// use ladder::bench::grid::GridDomain;
/// use planners::DenseDomain;
/// let d = GridDomain::new(OccupancyGrid::new(5, 3), (0, 0));
/// assert_eq!((d.index_bound(), d.index(&(2, 1)), d.state(7)), (15, 7, (2, 1)));
/// ```
impl DenseDomain for GridDomain {
    #[inline]
    fn index_bound(&self) -> usize {
        self.grid.width() * self.grid.height()
    }
    #[inline]
    fn index(&self, s: &Cell) -> usize {
        s.1 * self.grid.width() + s.0
    }
    #[inline]
    fn state(&self, index: usize) -> Cell {
        let w = self.grid.width();
        (index % w, index / w)
    }
}

/// Parses `--planner`: a command-line name of the planner registry
/// ([`planners::PLANNERS`]).
#[cfg(feature = "cli")]
fn planner_arg() -> impl clap::builder::TypedValueParser<Value = PlannerId> {
    clap::builder::PossibleValuesParser::new(planners::PLANNERS.iter().map(|e| e.cli_name))
        .map(|s: String| PlannerId::parse(&s).expect("a possible value"))
}

/// The arguments of `ladder grid`.
///
/// # Example
///
/// ```
/// use clap::Parser;
/// use ladder::bench::grid::GridArgs;
/// use planners::PlannerId;
/// #[derive(Parser)]
/// struct Cli {
///     #[command(flatten)]
///     grid: GridArgs,
/// }
/// let cli = Cli::parse_from(["x", "a.map", "a.scen", "--planner", "lss-lrta", "--lookahead", "8"]);
/// assert_eq!((cli.grid.planner, cli.grid.lookahead), (PlannerId::LssLrta, 8));
/// ```
#[derive(Clone, Debug)]
#[cfg_attr(feature = "cli", derive(clap::Args))]
pub struct GridArgs {
    /// The Moving AI map file (`.map`).
    pub map: PathBuf,
    /// The Moving AI scenario file (`.scen`); its rows must name MAP (by basename).
    pub scen: PathBuf,
    /// The planner (a command-line name of the planner registry).
    #[cfg_attr(feature = "cli", arg(long, value_parser = planner_arg()))]
    pub planner: PlannerId,
    /// Per-move expansion budget (LSS-LRTA*, RTAA*) or lookahead depth (LRTA*, RTA*).
    #[cfg_attr(feature = "cli", arg(long, default_value_t = 32))]
    pub lookahead: u64,
    /// The heuristic weight of weighted A* (at least 1).
    #[cfg_attr(feature = "cli", arg(long, default_value_t = 1.5))]
    pub weight: f64,
    /// The most actions a real-time agent may take per problem.
    #[cfg_attr(feature = "cli", arg(long, default_value_t = 100_000))]
    pub move_limit: usize,
    /// Print the summary as one JSON object.
    #[cfg_attr(feature = "cli", arg(long))]
    pub json: bool,
    /// The A* engine of the offline planners (`astar`, `wastar`): `dense`,
    /// array tables over the numbered cells, or `generic`, the hash-map
    /// engine every domain can use; both give the same answers and
    /// expansions, only the time differs. The real-time planners always
    /// use the generic engine.
    #[cfg_attr(feature = "cli", arg(long, value_enum, default_value_t = GridEngine::Dense))]
    pub engine: GridEngine,
}

/// Which A* engine `ladder grid` runs for the offline planners.
///
/// # Example
///
/// ```
/// use ladder::bench::grid::GridEngine;
/// assert_eq!(GridEngine::default(), GridEngine::Dense);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
#[cfg_attr(feature = "cli", derive(clap::ValueEnum))]
pub enum GridEngine {
    /// Array tables over the numbered cells: `planners::DenseAStar`
    /// (default).
    #[default]
    Dense,
    /// Hash-map tables: `planners::AStar`, the engine every domain can use.
    Generic,
}

impl GridArgs {
    /// Arguments with the defaults of the command line.
    ///
    /// # Example
    ///
    /// ```
    /// use ladder::bench::grid::{GridArgs, GridEngine};
    /// let a = GridArgs::new("a.map".into(), "a.scen".into(), planners::PlannerId::AStar);
    /// assert_eq!((a.lookahead, a.weight, a.json, a.engine), (32, 1.5, false, GridEngine::Dense));
    /// ```
    pub fn new(map: PathBuf, scen: PathBuf, planner: PlannerId) -> Self {
        GridArgs {
            map,
            scen,
            planner,
            lookahead: 32,
            weight: 1.5,
            move_limit: 100_000,
            json: false,
            engine: GridEngine::Dense,
        }
    }
}

/// Why `ladder grid` could not run.
///
/// # Example
///
/// ```
/// use ladder::bench::grid::{run_grid, GridArgs, GridError};
/// let mut a = GridArgs::new("a.map".into(), "a.scen".into(), planners::PlannerId::Rtaa);
/// a.lookahead = 0;
/// assert!(matches!(run_grid(&a), Err(GridError::InvalidArgument(_))));
/// ```
#[derive(Debug, thiserror::Error)]
pub enum GridError {
    /// A malformed or unreadable map or scenario file.
    #[error(transparent)]
    MovingAi(#[from] FileError),
    /// A scenario row that does not fit the map.
    #[error("{}:{line}: {problem}", file.display())]
    Row {
        /// The scenario file.
        file: PathBuf,
        /// The row's line.
        line: usize,
        /// What does not fit.
        problem: String,
    },
    /// An argument out of range.
    #[error("invalid argument: {0}")]
    InvalidArgument(String),
}

/// What `ladder grid` reports.
///
/// # Example
///
/// ```
/// use ladder::bench::grid::{run_grid, GridArgs};
/// let dir = ladder::scenario::movingai::data_dir();
/// let args = GridArgs::new(dir.join("maps/maze-32-32-2.map"), dir.join("scen/maze-32-32-2-even-1.scen"), planners::PlannerId::AStar);
/// let s = run_grid(&args).unwrap();
/// assert_eq!((s.problems, s.solved, s.optimal_matches), (230, 230, 230));
/// assert!(s.to_string().contains("optimal: 230 of 230"));
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct GridSummary {
    /// The planner with its parameters.
    pub planner: String,
    /// The map file.
    pub map: String,
    /// Scenario rows run.
    pub problems: usize,
    /// Rows whose goal was reached.
    pub solved: usize,
    /// Solved rows whose cost matches the optimal length (relative
    /// tolerance 1e-4).
    pub optimal_matches: usize,
    /// Mean of cost / optimal over solved rows (1 when the optimum is 0).
    pub mean_suboptimality: f64,
    /// Largest cost / optimal over solved rows.
    pub max_suboptimality: f64,
    /// Expansions per move (planning call), averaged over all moves.
    pub mean_expansions_per_move: f64,
    /// The most expansions of any single move.
    pub max_expansions_per_move: u64,
    /// Expansions of the first move, averaged over rows.
    pub mean_first_move_expansions: f64,
    /// Planning calls, summed over rows.
    pub moves: u64,
    /// Actions executed, summed over rows.
    pub actions: u64,
    /// Wall-clock time of the planning (all rows).
    pub total_ms: f64,
}

impl GridSummary {
    /// The summary as one line of JSON.
    ///
    /// # Example
    ///
    /// ```
    /// use ladder::bench::grid::{run_grid, GridArgs};
    /// let dir = ladder::scenario::movingai::data_dir();
    /// let mut args = GridArgs::new(dir.join("maps/empty-32-32.map"), dir.join("scen/empty-32-32-even-1.scen"), planners::PlannerId::Lrta);
    /// args.lookahead = 1;
    /// let json = run_grid(&args).unwrap().to_json();
    /// assert!(json.starts_with('{') && json.contains("\"solved\":512"));
    /// ```
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("a summary always serializes")
    }
}

impl fmt::Display for GridSummary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "planner: {}", self.planner)?;
        writeln!(f, "map: {}", self.map)?;
        writeln!(f, "problems: {}, solved: {}", self.problems, self.solved)?;
        writeln!(
            f,
            "optimal: {} of {} (relative tolerance 1e-4)",
            self.optimal_matches, self.solved
        )?;
        writeln!(
            f,
            "suboptimality (cost / optimal): mean {:.4}, max {:.4}",
            self.mean_suboptimality, self.max_suboptimality
        )?;
        writeln!(
            f,
            "expansions per move: mean {:.1}, max {}; first move: mean {:.1}",
            self.mean_expansions_per_move,
            self.max_expansions_per_move,
            self.mean_first_move_expansions
        )?;
        writeln!(f, "moves: {}, actions: {}", self.moves, self.actions)?;
        writeln!(f, "total time: {:.1} ms", self.total_ms)
    }
}

/// Whether `cost` matches `optimal` within the relative tolerance 1e-4
/// (the Dragon Age files round to about 6 significant digits, a relative
/// error below 1e-5).
///
/// # Example
///
/// ```
/// assert!(ladder::bench::grid::matches_optimal(3.414213, 3.41421));
/// assert!(!ladder::bench::grid::matches_optimal(3.5, 3.41421));
/// ```
pub fn matches_optimal(cost: f64, optimal: f64) -> bool {
    (cost - optimal).abs() <= 1e-4 * optimal.max(1.0)
}

/// Checks that a row fits the map: names it, has its size, and starts and
/// ends on free cells.
fn check_row(
    row: &ScenarioRow,
    grid: &OccupancyGrid,
    map: &Path,
    scen: &Path,
) -> Result<(), GridError> {
    let err = |problem: String| GridError::Row {
        file: scen.to_path_buf(),
        line: row.line,
        problem,
    };
    let map_name = map.file_name().and_then(|n| n.to_str()).unwrap_or("");
    if row.map_basename() != map_name {
        return Err(err(format!(
            "expected a row for map {map_name}, found one for {}",
            row.map
        )));
    }
    if (row.width, row.height) != (grid.width(), grid.height()) {
        return Err(err(format!(
            "expected map size {} x {}, found {} x {}",
            grid.width(),
            grid.height(),
            row.width,
            row.height
        )));
    }
    for (what, (x, y)) in [("start", row.start), ("goal", row.goal)] {
        if !grid.is_free(x as i64, y as i64) {
            return Err(err(format!(
                "expected a free {what} cell, found ({x}, {y}) blocked or outside"
            )));
        }
    }
    Ok(())
}

/// Runs `args.planner` on every row of `args.scen` over `args.map`.
///
/// # Errors
///
/// A malformed file, a row that does not fit the map, or an argument out
/// of range (`--lookahead 0`, `--weight` below 1, `--move-limit 0`).
///
/// # Example
///
/// See [`GridSummary`].
pub fn run_grid(args: &GridArgs) -> Result<GridSummary, GridError> {
    check_args(args)?;
    let grid = movingai::load_map(&args.map)?;
    let rows = movingai::load_scen(&args.scen)?;
    run_rows(args, &grid, &rows)
}

/// Checks the arguments that have a range.
fn check_args(args: &GridArgs) -> Result<(), GridError> {
    let real_time = args.planner.entry().capabilities.real_time;
    if real_time && args.lookahead == 0 {
        return Err(GridError::InvalidArgument(
            "--lookahead must be at least 1".into(),
        ));
    }
    // A depth (LRTA*, RTA*) is a u32 in the planners; a larger value
    // would be cut to u32::MAX without a word.
    if args.planner.entry().lookahead == planners::Lookahead::Depth
        && args.lookahead > u64::from(u32::MAX)
    {
        return Err(GridError::InvalidArgument(format!(
            "--lookahead is a depth for {}: expected at most {}, got {}",
            args.planner.entry().name,
            u32::MAX,
            args.lookahead
        )));
    }
    if !(args.weight >= 1.0 && args.weight.is_finite()) {
        return Err(GridError::InvalidArgument(format!(
            "--weight must be a number of at least 1, found {}",
            args.weight
        )));
    }
    if args.move_limit == 0 {
        return Err(GridError::InvalidArgument(
            "--move-limit must be at least 1".into(),
        ));
    }
    Ok(())
}

/// [`run_grid`] on a map and rows already loaded (`args.map` and
/// `args.scen` name them in the summary and in errors), without the
/// parsing of the files. The time reported is that of the rows' planning
/// (the domain and the planner are built before the clock starts).
///
/// # Errors
///
/// A row that does not fit `grid` or the map's name, or an argument out of
/// range, as [`run_grid`].
///
/// # Example
///
/// ```
/// use ladder::bench::grid::{run_rows, GridArgs, GridEngine};
/// use ladder::scenario::movingai::{data_dir, load_map, load_scen};
/// let dir = data_dir();
/// let mut args = GridArgs::new(dir.join("maps/arena.map"), dir.join("scen/arena.map.scen"), planners::PlannerId::AStar);
/// let (grid, rows) = (load_map(&args.map).unwrap(), load_scen(&args.scen).unwrap());
/// let dense = run_rows(&args, &grid, &rows[..20]).unwrap();
/// args.engine = GridEngine::Generic;
/// let generic = run_rows(&args, &grid, &rows[..20]).unwrap();
/// assert_eq!((dense.optimal_matches, dense.moves), (20, 20));
/// // Same answers, same expansions; only the time differs.
/// assert_eq!(dense.mean_expansions_per_move, generic.mean_expansions_per_move);
/// assert_eq!(dense.mean_suboptimality, generic.mean_suboptimality);
/// ```
pub fn run_rows(
    args: &GridArgs,
    grid: &OccupancyGrid,
    rows: &[ScenarioRow],
) -> Result<GridSummary, GridError> {
    let mut runner = GridRunner::new(args, grid)?;
    for row in rows {
        runner.check(row)?;
    }
    let mut tally = Tally::default();
    let t0 = Instant::now();
    for row in rows {
        let run = runner.run_checked(row);
        tally.problem(
            run.solved,
            run.cost,
            row.optimal,
            &run.expansions_per_move,
            run.actions,
        );
    }
    let total_ms = t0.elapsed().as_secs_f64() * 1e3;
    Ok(tally.summary(
        runner.name(),
        args.map.display().to_string(),
        rows.len(),
        total_ms,
    ))
}

/// What `ladder grid` did on one row ([`GridRunner::run`]).
///
/// # Example
///
/// See [`GridRunner`].
#[derive(Clone, Debug, PartialEq)]
pub struct RowRun {
    /// Whether the goal was reached.
    pub solved: bool,
    /// The cost of the actions executed (of the plan, for the offline
    /// planners).
    pub cost: f64,
    /// The expansions of each move (planning call); one move for the
    /// offline planners.
    pub expansions_per_move: Vec<u64>,
    /// The actions executed.
    pub actions: usize,
}

/// The planner of a [`GridArgs`] on one map, row by row: what
/// [`run_rows`] runs for each row, for callers that time rows one at a
/// time (the domain, the planner and the engines are built once).
///
/// # Example
///
/// ```
/// use ladder::bench::grid::{GridArgs, GridRunner};
/// use ladder::scenario::movingai::{data_dir, load_map, load_scen};
/// let dir = data_dir();
/// let args = GridArgs::new(dir.join("maps/arena.map"), dir.join("scen/arena.map.scen"), planners::PlannerId::AStar);
/// let (grid, rows) = (load_map(&args.map).unwrap(), load_scen(&args.scen).unwrap());
/// let mut runner = GridRunner::new(&args, &grid).unwrap();
/// assert_eq!(runner.name(), "A*");
/// let run = runner.run(&rows[3]).unwrap();
/// assert!(run.solved && ladder::bench::grid::matches_optimal(run.cost, rows[3].optimal));
/// assert_eq!(run.expansions_per_move.len(), 1);
/// ```
pub struct GridRunner {
    map: PathBuf,
    scen: PathBuf,
    domain: GridDomain,
    planner: Box<dyn RealTimePlanner<GridDomain> + Send>,
    /// The dense engine, for the offline planners when
    /// [`GridEngine::Dense`] is chosen.
    dense: Option<DenseAStar<GridDomain>>,
    real_time: bool,
    move_limit: usize,
}

impl GridRunner {
    /// The planner of `args` on `grid` (`args.map` and `args.scen` name
    /// the files in errors).
    ///
    /// # Errors
    ///
    /// An argument out of range, as [`run_grid`].
    ///
    /// # Example
    ///
    /// See [`GridRunner`].
    pub fn new(args: &GridArgs, grid: &OccupancyGrid) -> Result<Self, GridError> {
        check_args(args)?;
        let real_time = args.planner.entry().capabilities.real_time;
        let planner = args.planner.build::<GridDomain>(&PlannerConfig {
            lookahead: args.lookahead,
            weight: args.weight,
            keep_first_path: false,
        });
        // The offline planners of the registry are A* (weight 1) and
        // weighted A*; the dense engine runs them with the same weight.
        let dense = (!real_time && args.engine == GridEngine::Dense).then(|| {
            DenseAStar::with_weight(match args.planner {
                PlannerId::WeightedAStar => args.weight,
                _ => 1.0,
            })
        });
        Ok(GridRunner {
            map: args.map.clone(),
            scen: args.scen.clone(),
            domain: GridDomain::new(grid.clone(), (0, 0)),
            planner,
            dense,
            real_time,
            move_limit: args.move_limit,
        })
    }

    /// The planner with its parameters, e.g. `LSS-LRTA*(lookahead=32)`.
    ///
    /// # Example
    ///
    /// See [`GridRunner`].
    pub fn name(&self) -> String {
        self.planner.name()
    }

    /// Checks that `row` fits the map (its name, its size, free start and
    /// goal cells).
    fn check(&self, row: &ScenarioRow) -> Result<(), GridError> {
        check_row(row, &self.domain.grid, &self.map, &self.scen)
    }

    /// Runs the planner on `row`: an offline planner plans once, a
    /// real-time planner moves from nothing learned until the goal or the
    /// move limit.
    ///
    /// # Errors
    ///
    /// A row that does not fit the map, as [`run_grid`].
    ///
    /// # Example
    ///
    /// See [`GridRunner`].
    pub fn run(&mut self, row: &ScenarioRow) -> Result<RowRun, GridError> {
        self.check(row)?;
        Ok(self.run_checked(row))
    }

    /// [`GridRunner::run`] on a row already checked.
    fn run_checked(&mut self, row: &ScenarioRow) -> RowRun {
        self.domain.goal = row.goal;
        let domain = &self.domain;
        let h = |c: &Cell| domain.octile(c);
        if !self.real_time {
            // An offline planner plans to the goal in one call.
            let out = match &mut self.dense {
                Some(dense) => dense.solve(domain, row.start, &h, &mut Unlimited),
                None => self
                    .planner
                    .next_action(domain, &row.start, &h, &mut Unlimited),
            };
            return RowRun {
                solved: out.status == Status::Reached,
                cost: out.cost,
                expansions_per_move: vec![out.stats.expanded],
                actions: out.actions.len(),
            };
        }
        self.planner.reset();
        let run = run_agent(
            domain,
            self.planner.as_mut(),
            row.start,
            &h,
            || Unlimited,
            self.move_limit,
        );
        RowRun {
            solved: run.status == AgentStatus::Reached,
            cost: run.cost,
            expansions_per_move: run.moves.iter().map(|m| m.stats.expanded).collect(),
            actions: run.actions.len(),
        }
    }
}

/// Running sums over the rows.
#[derive(Default)]
struct Tally {
    solved: usize,
    optimal: usize,
    sub_sum: f64,
    sub_max: f64,
    moves: u64,
    actions: u64,
    expansions: u64,
    max_expansions: u64,
    first: u64,
}

impl Tally {
    fn problem(&mut self, solved: bool, cost: f64, optimal: f64, per_move: &[u64], actions: usize) {
        self.moves += per_move.len() as u64;
        self.actions += actions as u64;
        self.expansions += per_move.iter().sum::<u64>();
        self.max_expansions = self
            .max_expansions
            .max(per_move.iter().copied().max().unwrap_or(0));
        self.first += per_move.first().copied().unwrap_or(0);
        if solved {
            self.solved += 1;
            if matches_optimal(cost, optimal) {
                self.optimal += 1;
            }
            let sub = if optimal > 0.0 { cost / optimal } else { 1.0 };
            self.sub_sum += sub;
            self.sub_max = self.sub_max.max(sub);
        }
    }

    fn summary(&self, planner: String, map: String, problems: usize, total_ms: f64) -> GridSummary {
        let ratio = |a: f64, b: f64| if b > 0.0 { a / b } else { 0.0 };
        GridSummary {
            planner,
            map,
            problems,
            solved: self.solved,
            optimal_matches: self.optimal,
            mean_suboptimality: ratio(self.sub_sum, self.solved as f64),
            max_suboptimality: self.sub_max,
            mean_expansions_per_move: ratio(self.expansions as f64, self.moves as f64),
            max_expansions_per_move: self.max_expansions,
            mean_first_move_expansions: ratio(self.first as f64, problems as f64),
            moves: self.moves,
            actions: self.actions,
            total_ms,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scenario::movingai::{benchmark_pairs, data_dir, load_map, load_scen};

    /// The bundled maps with their scenario files, and the two large maps
    /// of `data/movingai-large` (this test reads them: every 25th row).
    fn cases() -> Vec<(PathBuf, PathBuf, usize)> {
        let mut cases: Vec<(PathBuf, PathBuf, usize)> = benchmark_pairs(&data_dir())
            .unwrap()
            .into_iter()
            .map(|(m, s)| (m, s, 1))
            .collect();
        let large = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/movingai-large");
        for m in ["den520d", "brc202d"] {
            cases.push((
                large.join(format!("maps/{m}.map")),
                large.join(format!("scen/{m}.map.scen")),
                25,
            ));
        }
        cases
    }

    #[test]
    fn the_precomputed_moves_are_those_of_the_grid() {
        for (map, _, _) in cases() {
            let grid = load_map(&map).unwrap();
            let d = GridDomain::new(grid.clone(), (0, 0));
            for y in 0..grid.height() {
                for x in 0..grid.width() {
                    let mut expected = Vec::new();
                    grid.for_each_neighbour(x, y, Connectivity::Eight, |nx, ny, c| {
                        expected.push(((nx, ny), c));
                    });
                    let got: Vec<(Cell, f64)> = d.neighbours((x, y)).collect();
                    assert_eq!(got, expected, "{}: cell ({x}, {y})", map.display());
                }
            }
            assert_eq!(d.neighbours((grid.width(), 0)).count(), 0);
            assert_eq!(d.neighbours((0, grid.height())).count(), 0);
        }
    }

    #[test]
    fn dense_and_generic_engines_report_the_same_summary() {
        // Everything but the time: the same costs, optimal matches and
        // expansions, row for row summed, for A* and weighted A*.
        for (map, scen, every) in cases() {
            let grid = load_map(&map).unwrap();
            let rows: Vec<ScenarioRow> = load_scen(&scen)
                .unwrap()
                .into_iter()
                .step_by(every)
                .collect();
            for planner in [PlannerId::AStar, PlannerId::WeightedAStar] {
                let mut args = GridArgs::new(map.clone(), scen.clone(), planner);
                let mut dense = run_rows(&args, &grid, &rows).unwrap();
                args.engine = GridEngine::Generic;
                let mut generic = run_rows(&args, &grid, &rows).unwrap();
                dense.total_ms = 0.0;
                generic.total_ms = 0.0;
                assert_eq!(dense, generic, "{} {planner}", map.display());
                assert_eq!(dense.solved, rows.len());
                if planner == PlannerId::AStar {
                    assert_eq!(dense.optimal_matches, rows.len(), "{}", map.display());
                }
            }
        }
    }
}
