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

use std::fmt;

#[cfg(feature = "cli")]
use clap::builder::TypedValueParser as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

use heuristics::{Connectivity, OccupancyGrid, octile};
use planners::{
    AgentStatus, Domain, PlannerConfig, PlannerId, Status, Successor, Unlimited, run_agent,
};

use crate::error::FileError;
use crate::scenario::movingai::{self, ScenarioRow};

/// A cell `(x, y)` of the grid.
pub type Cell = (usize, usize);

/// An 8-connected [`OccupancyGrid`] as a [`planners::Domain`] with one goal
/// cell. Actions are the cells moved to.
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
    /// The grid.
    pub grid: OccupancyGrid,
    /// The goal cell.
    pub goal: Cell,
}

impl GridDomain {
    /// A domain with this grid and goal.
    ///
    /// # Example
    ///
    /// See [`GridDomain`].
    pub fn new(grid: OccupancyGrid, goal: Cell) -> Self {
        GridDomain { grid, goal }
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
    #[inline]
    fn successors(&self, s: &Cell, out: &mut Vec<Successor<Cell, Cell>>) {
        self.grid
            .for_each_neighbour(s.0, s.1, Connectivity::Eight, |x, y, cost| {
                out.push(Successor {
                    state: (x, y),
                    action: (x, y),
                    cost,
                });
            });
    }
    #[inline]
    fn is_goal(&self, s: &Cell) -> bool {
        *s == self.goal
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
}

impl GridArgs {
    /// Arguments with the defaults of the command line.
    ///
    /// # Example
    ///
    /// ```
    /// use ladder::bench::grid::GridArgs;
    /// let a = GridArgs::new("a.map".into(), "a.scen".into(), planners::PlannerId::AStar);
    /// assert_eq!((a.lookahead, a.weight, a.json), (32, 1.5, false));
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
    let real_time = args.planner.entry().capabilities.real_time;
    if real_time && args.lookahead == 0 {
        return Err(GridError::InvalidArgument(
            "--lookahead must be at least 1".into(),
        ));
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
    let grid = movingai::load_map(&args.map)?;
    let rows = movingai::load_scen(&args.scen)?;
    for row in &rows {
        check_row(row, &grid, &args.map, &args.scen)?;
    }
    let mut domain = GridDomain::new(grid, (0, 0));
    let mut planner = args.planner.build::<GridDomain>(&PlannerConfig {
        lookahead: args.lookahead,
        weight: args.weight,
        keep_first_path: false,
    });
    let name = planner.name();
    let mut tally = Tally::default();
    let t0 = Instant::now();
    for row in &rows {
        domain.goal = row.goal;
        let h = |c: &Cell| domain.octile(c);
        match real_time {
            false => {
                // An offline planner plans to the goal in one call.
                let out = planner.next_action(&domain, &row.start, &h, &mut Unlimited);
                let solved = out.status == Status::Reached;
                tally.problem(
                    solved,
                    out.cost,
                    row.optimal,
                    &[out.stats.expanded],
                    out.actions.len(),
                );
            }
            true => {
                planner.reset();
                let run = run_agent(
                    &domain,
                    planner.as_mut(),
                    row.start,
                    &h,
                    || Unlimited,
                    args.move_limit,
                );
                let per_move: Vec<u64> = run.moves.iter().map(|m| m.stats.expanded).collect();
                let solved = run.status == AgentStatus::Reached;
                tally.problem(solved, run.cost, row.optimal, &per_move, run.actions.len());
            }
        }
    }
    let total_ms = t0.elapsed().as_secs_f64() * 1e3;
    Ok(tally.summary(name, args.map.display().to_string(), rows.len(), total_ms))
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
