//! The cost-to-go of the rigid ladder's configuration space
//! ([`CtgField`]): Dijkstra from the goal over a lattice of midpoint and
//! direction, with edge costs in time for the two robots' speed limits and
//! exact collision tests, queried by interpolation.
//!
//! # The model
//!
//! - **Configuration** `q = (m, theta)`: the ladder's midpoint `m` and the
//!   *directed* angle `theta` of the vector from robot A to robot B in
//!   `[0, 2 pi)` (A and B have their own goals, so `theta` and `theta + pi`
//!   differ). The robot centres are `m -/+ (l / 2) u(theta)`, as in the
//!   rigid ladder (distance `D = l`).
//! - **Lattice**: midpoints on a square grid of cell `c` aligned with the
//!   goal midpoint, directions in steps of `dtheta` starting at the goal's,
//!   so that the goal configuration is a node. `(l / 2) dtheta` (how far a
//!   robot moves in one angle step) is about `c`, and `c` is the finest cell
//!   whose lattice holds about 250,000 valid nodes (the rule is on
//!   [`CtgParams`]). Nodes are stored in blocks of 4 x 4 x 8 allocated when
//!   the search first touches one, so a corridor whose legs admit few
//!   directions costs only the nodes it has.
//! - **Validity** of a configuration: both robot disks (radius `r`) and the
//!   ladder segment clear of the obstacles and inside the bounds, tested with
//!   the [`ClearanceGrid`] where it proves clearance and exactly near contact
//!   (see [`super::clearance`]): exact up to floating-point rounding, with no
//!   margin added or relaxed. A lattice node stands for its cell (the box
//!   of half a cell and half an angle step around it): if the node's own
//!   configuration is not free but some configuration in its cell may be
//!   (its slack is above minus the largest body displacement within the
//!   cell), a short local search for a configuration of larger slack in the
//!   cell picks a *representative* (`CtgParams::representatives`), so that
//!   the lattice can thread passages thinner than a cell (the corridor's
//!   corner at l = 530 is a free region about 4 x 7 units wide at 45
//!   degrees; at the default cell rule it also connects without them).
//! - **Edges**: 32 midpoint directions (the 8 neighbours, the 8 knight
//!   moves, the moves by (3, 1) and (3, 2); `CtgParams::directions` = 16
//!   keeps the first 16) each combined with an angle step of -1, 0 or +1,
//!   and the two pure rotations: 98 per node. The cost is the time both
//!   robots need at their speed limits to move along the chords between
//!   the two configurations, `max(|dA| / v_A, |dB| / v_B)` (turning about
//!   either robot or the midpoint and translating are all covered). An edge
//!   is valid when both ends are and the motion between them (straight in
//!   `(m, theta)`) is free: proven when the two ends' slacks add up to more
//!   than the largest body displacement along the edge, else by bisection
//!   with exact tests of the intermediate configurations, down to body
//!   displacements of [`CtgParams::edge_tolerance`].
//! - **Values**: Dijkstra from the goal node (value 0), `f32`, over the
//!   valid nodes reachable from it (validity is evaluated lazily, when the
//!   search first touches a node; an edge is tested only when it would
//!   settle a node). Nodes never reached are infinite: no valid
//!   configuration of the lattice connects them to the goal.
//! - **Focus** (large workspaces only, [`CtgParams::focus`]): the robots
//!   only visit configurations near good routes from their start, so the
//!   build settles only the *band*, the nodes with `g + h <= B`, where `g`
//!   is the value, `h` a lower bound on the time from the start (per robot
//!   a [`WorkspaceField`] from its start centre, 16-connected), and
//!   `B = (1 + focus) C + margin`, `C` the start's value estimated by an A*
//!   towards the start first. The band is settled in Dijkstra's order, so
//!   every route from the start within `B` lies in it with its values; the
//!   nodes' evaluations and motion tests of the A* are reused. Valid nodes
//!   touched but outside the band, and queries far from every node, get
//!   lower bounds instead (at least `B - h`, so no
//!   route through them looks shorter than `B`, and the robots' own bounds
//!   to their goals, so a robot pushed off the band still goes round the
//!   walls).
//! - **Query** ([`CtgField::value_at`]): trilinear interpolation over the 8
//!   surrounding nodes when all are finite; otherwise the least over the
//!   finite ones of their value plus the time to move rigidly to them (the
//!   "best neighbour plus the distance to it"), over the 8 and if need be
//!   the 64 surrounding nodes; infinite only when none of those is finite.

use super::clearance::{ClearanceGrid, ClearanceParams, ladder_slack};
use super::heuristic::WorkspaceField;
use crate::model::{Pair, PairState, Point, Vector};
use crate::world::World;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Parameters of the [`CtgField`].
///
/// **The rule for the cell** (when [`CtgParams::cell`] is `None`): the
/// finest cell whose lattice holds about [`CtgParams::target_nodes`] valid
/// nodes, `c = (A pi l f / N)^(1/3)` clamped to `[min_cell, max_cell]`,
/// where `A` is the area of the free region around the goal's midpoint (the
/// clearance grid's samples with positive clearance connected to it), `f`
/// the share of valid configurations among 2000 seeded random ones with
/// the midpoint in that region, and `pi l / c` the number of angle steps
/// (see `angle_factor`). So the lattice is fine where the workspace is
/// small or the ladder tightly constrained (the corridor's legs admit few
/// directions: `f` is small) and coarse in large open rooms, at about the
/// same preparation time.
/// A workspace too large for `target_nodes` at `max_cell` (the rule's cell
/// above it) gets the cell for [`CtgParams::large_nodes`] instead of
/// `max_cell`: a coarser lattice, so that the preparation stays bounded.
///
/// ```
/// use ladder::search::ctg::CtgParams;
/// let p = CtgParams::default();
/// assert_eq!((p.cell, p.directions, p.min_cell, p.max_cell), (None, 32, 2.0, 10.0));
/// // The rule's cell for 250,000 nodes; a fixed cell bypasses the rule.
/// let fixed = CtgParams { cell: Some(5.0), ..p };
/// assert_eq!(fixed.target_nodes, 250_000.0);
/// assert_eq!(p.large_nodes, 150_000.0); // large workspaces only
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CtgParams {
    /// The midpoint cell `c`; `None` picks it by the rule above (default: `None`).
    pub cell: Option<f64>,
    /// The number of valid nodes the rule aims at (default: `250000`: about
    /// half a second of preparation with 32 directions).
    pub target_nodes: f64,
    /// Smallest cell of the rule (default: `2`).
    pub min_cell: f64,
    /// Largest cell of the rule (default: `10`), except on a large
    /// workspace (see [`CtgParams::large_nodes`]).
    pub max_cell: f64,
    /// The valid nodes a *large* workspace's lattice aims at: one whose
    /// lattice at `max_cell` would hold more than `target_nodes` valid nodes
    /// (the rule's cell is above `max_cell`). There the cell is not clamped
    /// to `max_cell` but is the rule's cell for `large_nodes` nodes,
    /// `(A pi l f / large_nodes)^(1/3)` (never below `max_cell`), so that
    /// the preparation stays bounded on large maps instead of growing with
    /// their area; `INFINITY` keeps the clamp. Every workspace whose rule
    /// cell is at most `max_cell` (all shipped scenes but the two large map
    /// crossings) is unaffected. The choice and its calibration (generated
    /// maps; measured on `den520d-crossing` and `brc202d-crossing`):
    /// docs/performance.md (default: `150000`).
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(200.0, 150.0)).unwrap());
    /// let goal = PairState::new(Point::new(60.0, 75.0), Point::new(160.0, 75.0));
    /// // A target the room exceeds at the largest cell: a "large" workspace.
    /// let p = CtgParams { target_nodes: 2000.0, large_nodes: 1000.0, ..CtgParams::default() };
    /// let f = CtgField::new(&Pair::default(), &room, &goal, None, &p);
    /// let st = f.stats();
    /// let rule = |n: f64| (st.free_area * std::f64::consts::PI * 100.0 * st.valid_share / n).cbrt();
    /// assert!(rule(2000.0) > 10.0);
    /// assert!((st.cell - rule(1000.0)).abs() < 1e-9, "{}", st.cell);
    /// // Without it the cell is clamped to `max_cell`.
    /// let clamped = CtgParams { large_nodes: f64::INFINITY, ..p };
    /// assert_eq!(CtgField::new(&Pair::default(), &room, &goal, None, &clamped).cell(), 10.0);
    /// ```
    #[serde(default = "large_nodes")]
    pub large_nodes: f64,
    /// The focus of a large workspace's build (free area at least
    /// [`CtgParams::focus_area`], in a bounded world, with a start):
    /// instead of the whole lattice, only the nodes on routes from the
    /// start to the goal within `(1 + focus) C + margin` are settled, `C`
    /// the start's value (see the module docs). `INFINITY` builds the
    /// whole lattice everywhere. The calibration (generated maps; measured
    /// on `den520d-crossing`, `brc202d-crossing` and a generated
    /// 2000 x 2000 map): docs/performance.md (default: `0.02`).
    #[serde(default = "focus")]
    pub focus: f64,
    /// The smallest free area `A` of the cell rule (square world units)
    /// whose build is focused ([`CtgParams::focus`]). Every small shipped
    /// scene has at most 532,709 (`sharp-bend-120`; fig8 228,800,
    /// den312d-room 239,507), den520d-crossing 2.8 M (default: `1e6`, a
    /// workspace of 1000 x 1000).
    #[serde(default = "focus_area")]
    pub focus_area: f64,
    /// The `margin` of [`CtgParams::focus`], in cells' time at the slower
    /// speed (default: `8`).
    #[serde(default = "focus_margin")]
    pub focus_margin: f64,
    /// The cell of the focus's lower bounds from the start (a
    /// [`WorkspaceField`] per robot), in world units (default: `5`, the
    /// cell of [`HeuristicParams::field_cell`](super::HeuristicParams)).
    #[serde(default = "focus_cell")]
    pub focus_cell: f64,
    /// How far a robot moves in one angle step, in cells: `dtheta` is the
    /// nearest divisor of a full turn to `angle_factor * 2 c / l`, and at
    /// least 16 steps make a turn (default: `1`).
    pub angle_factor: f64,
    /// Midpoint directions of the lattice's moves: 16 (the 8 neighbours and
    /// the knight moves; a straight line's length is overestimated by at
    /// most 2.7 %) or 32 (also the moves by (3, 1) and (3, 2): at most
    /// 0.7 %, twice the edges) (default: `32`).
    pub directions: usize,
    /// The largest angle change of a move with a midpoint move, in angle
    /// steps: each midpoint move is combined with every angle step from
    /// `-angle_steps` to `+angle_steps` (default: `1`).
    #[serde(default = "angle_steps")]
    pub angle_steps: i64,
    /// Any-angle values (Lazy Theta*, Nash, Koenig and Tovey 2010, in the
    /// configuration space): a node reached from a settled node may take
    /// that node's own parent as its parent instead, at the time of the
    /// straight motion in `(m, theta)` between them, tested for collision
    /// when the node is settled (a blocked one falls back to the lattice
    /// edges). The values are then those of paths whose segments are not
    /// restricted to the lattice's moves: on the corridor of Sec. 4 the
    /// lattice's value at the start is 1.3 to 2.7 % above OMPL's best
    /// motions, the any-angle value below them (docs/search.md) (default:
    /// `true`).
    #[serde(default = "any_angle")]
    pub any_angle: bool,
    /// With `any_angle`: the longest segment, as the largest body
    /// displacement along it in cells (default: `16`).
    #[serde(default = "max_segment")]
    pub max_segment: f64,
    /// Whether a node whose own configuration collides may stand for a free
    /// configuration in its cell (default: `true`).
    pub representatives: bool,
    /// Largest body displacement between two configurations an edge test
    /// accepts without testing between them (default: `0.5`).
    pub edge_tolerance: f64,
    /// Largest number of node slots a build may allocate; a larger lattice
    /// grows the cell by 30 % and starts again (default: `12000000`).
    pub max_nodes: usize,
    /// The clearance grid.
    pub clearance: ClearanceParams,
}

impl Default for CtgParams {
    fn default() -> Self {
        CtgParams {
            cell: None,
            target_nodes: 250_000.0,
            min_cell: 2.0,
            max_cell: 10.0,
            large_nodes: 150_000.0,
            focus: 0.02,
            focus_area: 1e6,
            focus_margin: 8.0,
            focus_cell: 5.0,
            angle_factor: 1.0,
            directions: 32,
            angle_steps: 1,
            any_angle: true,
            max_segment: 16.0,
            representatives: true,
            edge_tolerance: 0.5,
            max_nodes: 12_000_000,
            clearance: ClearanceParams::default(),
        }
    }
}

// Serde's defaults of the fields added after the first format: the
// values of `CtgParams::default`, stated there once.
fn large_nodes() -> f64 {
    CtgParams::default().large_nodes
}

fn focus() -> f64 {
    CtgParams::default().focus
}

fn focus_area() -> f64 {
    CtgParams::default().focus_area
}

fn focus_margin() -> f64 {
    CtgParams::default().focus_margin
}

fn focus_cell() -> f64 {
    CtgParams::default().focus_cell
}

fn angle_steps() -> i64 {
    CtgParams::default().angle_steps
}

fn any_angle() -> bool {
    CtgParams::default().any_angle
}

fn max_segment() -> f64 {
    CtgParams::default().max_segment
}

/// What a build did, for reports.
///
/// ```
/// use ladder::model::{Pair, PairState, Point};
/// use ladder::search::ctg::{CtgField, CtgParams};
/// use ladder::world::{Bounds, World};
/// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
/// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
/// let params = CtgParams { cell: Some(8.0), ..CtgParams::default() };
/// let f = CtgField::new(&Pair::default(), &room, &at(300.0, 150.0), None, &params);
/// let st = f.stats();
/// assert_eq!(st.cell, 8.0);
/// assert!(0 < st.reached && st.reached <= st.touched && st.touched <= st.allocated);
/// assert!(st.clearance_ms <= st.build_ms);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct CtgStats {
    /// Wall time of the build (clearance grid included), milliseconds.
    pub build_ms: f64,
    /// Of which the clearance grid, milliseconds.
    pub clearance_ms: f64,
    /// The midpoint cell.
    pub cell: f64,
    /// Angle steps per turn.
    pub angles: usize,
    /// Lattice nodes of the bounding box (most never allocated).
    pub nodes: usize,
    /// Node slots allocated (blocks of 128 nodes around the touched ones).
    pub allocated: usize,
    /// The free area `A` of the cell rule.
    pub free_area: f64,
    /// The share `f` of valid configurations of the cell rule.
    pub valid_share: f64,
    /// Nodes whose validity was evaluated.
    pub touched: usize,
    /// Nodes reached from the goal.
    pub reached: usize,
    /// Reached nodes that stand for a representative configuration.
    pub representatives: usize,
    /// Edges whose validity needed tests between the ends.
    pub bisected: usize,
    /// Slack evaluations of configurations (nodes, representatives, edges).
    pub slack_evals: usize,
    /// A focused build's estimate of the start's value (its first search,
    /// towards the start; 0 without a focus, see [`CtgParams::focus`]).
    #[serde(default)]
    pub focus_estimate: f64,
    /// A focused build's bound `B` on the routes it settles (0 without a
    /// focus: the whole lattice).
    #[serde(default)]
    pub focus_bound: f64,
    /// Nodes the focused build's first search settled.
    #[serde(default)]
    pub estimate_settled: usize,
}

/// A rigid configuration: midpoint and directed angle.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Conf {
    m: Point,
    theta: f64,
}

/// Node flags of a build.
const TOUCHED: u8 = 1;
const VALID: u8 = 2;
const REP: u8 = 4;
const DONE: u8 = 8;

/// The cost-to-go of the rigid ladder (see the module docs).
///
/// ```
/// use ladder::search::ctg::{CtgField, CtgParams};
/// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
/// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, Some(&inst.start), &CtgParams::default());
/// let h = f.estimate(&inst.start);
/// // The straight translation (400) hits the square; both robots pass it
/// // on the same side, about 476 for the rigid translation.
/// assert!(h > 470.0 && h < 500.0, "{h}");
/// assert!(f.estimate(&inst.goal) < 1.0);
/// ```
#[derive(Debug, Clone)]
pub struct CtgField {
    origin: Point,
    cell: f64,
    nx: usize,
    ny: usize,
    na: usize,
    theta0: f64,
    dtheta: f64,
    half: f64,
    speeds: [f64; 2],
    /// The midpoint moves of the lattice.
    xy: &'static [(i64, i64)],
    /// The largest angle step of a move with a midpoint move.
    max_da: i64,
    /// Per angle step: half the ladder along its direction.
    units: Vec<Vector>,
    /// Blocks of `BX x BY x BA` nodes: the block grid's size and, per block
    /// of it, the index of its storage (`NONE` if never allocated).
    blocks: [usize; 3],
    table: Vec<u32>,
    /// Per allocated block: its place in the block grid.
    block_at: Vec<[u16; 3]>,
    /// Per node slot: the value (infinite if not reached).
    value: Vec<f32>,
    /// Per node slot: the representative's offset in 1/254 of a cell and of
    /// an angle step.
    rep: Vec<[i8; 3]>,
    /// Per node slot: the slot of the node's parent on its path to the goal
    /// (a lattice neighbour, or with `any_angle` the start of its straight
    /// segment); `NONE` for the goal's seeds and unreached nodes.
    anchor: Vec<u32>,
    /// Per node slot: a lower bound on the clearance of the motion from the
    /// anchor to the node (its slack for a seed; 0 if unreached; `-1` for a
    /// valid node outside a focused build's band, whose value is
    /// [`Focus::outside`]).
    reach: Vec<f32>,
    /// This field's identity for [`AlongCache`] (a process-wide count; a
    /// clone, the same values, keeps it).
    id: u64,
    grid: std::sync::Arc<ClearanceGrid>,
    /// The focus of a focused build (see [`CtgParams::focus`]), with its
    /// band's bound set; `None` for a whole build.
    focus: Option<std::sync::Arc<Focus>>,
    stats: CtgStats,
}

/// The focus of a build on a large workspace (see [`CtgParams::focus`]):
/// per robot a lower bound on its centre's path length from its start
/// position ([`WorkspaceField`], radius `r`), so that `h(q) = max(d_A /
/// v_A, d_B / v_B)` lower-bounds the time from the start to the
/// configuration `q`.
#[derive(Debug, Clone)]
struct Focus {
    fields: [std::sync::Arc<WorkspaceField>; 2],
    /// The same from the goal's robot centres.
    to_goal: [std::sync::Arc<WorkspaceField>; 2],
    speeds: [f64; 2],
    /// The start's midpoint and direction.
    start: Conf,
    /// The goal's midpoint and half-ladder vector.
    goal: (Point, Vector),
    eps: f64,
    /// The margin: in cells (the parameter) until a build sets it in time.
    margin: f64,
    /// The band's bound `B` once the build has found it.
    bound: f64,
}

impl Focus {
    fn new(
        pair: &Pair,
        world: &World,
        start: &PairState,
        goal: &PairState,
        params: &CtgParams,
    ) -> Option<Focus> {
        world.bounds?;
        let r = pair.robots[0].radius.min(pair.robots[1].radius);
        let pad = pair.ladder_length + 50.0;
        let region = [start.pos[0], start.pos[1], goal.pos[0], goal.pos[1]];
        let cell = params.focus_cell.max(1e-3);
        // The four fields share one rasterization (the world is bounded, so
        // they cover the same rectangle with the same radius) and are built
        // side by side.
        let specs = [start.pos[0], start.pos[1], goal.pos[0], goal.pos[1]].map(|p| (p, r));
        let mut fields = WorkspaceField::build_many(world, &specs, cell, &region, pad, true);
        let gb = fields.pop().expect("four fields");
        let ga = fields.pop().expect("four fields");
        let b = fields.pop().expect("four fields");
        let a = fields.pop().expect("four fields");
        let half = pair.ladder_length / 2.0;
        let sm = nalgebra::center(&start.pos[0], &start.pos[1]);
        let sab = start.pos[1] - start.pos[0];
        let gm = nalgebra::center(&goal.pos[0], &goal.pos[1]);
        let gab = goal.pos[1] - goal.pos[0];
        Some(Focus {
            fields: [std::sync::Arc::new(a), std::sync::Arc::new(b)],
            to_goal: [std::sync::Arc::new(ga), std::sync::Arc::new(gb)],
            speeds: [pair.robots[0].max_speed, pair.robots[1].max_speed],
            start: Conf {
                m: sm,
                theta: sab.y.atan2(sab.x),
            },
            goal: (gm, unit(gab.y.atan2(gab.x)) * half),
            eps: params.focus,
            margin: params.focus_margin,
            bound: f64::INFINITY,
        })
    }

    /// The lower bound on the time from the start to the rigid
    /// configuration with midpoint `m` and half-ladder vector `u`.
    #[inline]
    fn time_from_start(&self, m: Point, u: Vector) -> f64 {
        (self.fields[0].estimate(m - u) / self.speeds[0])
            .max(self.fields[1].estimate(m + u) / self.speeds[1])
    }

    /// The value outside the band at `(m, u)`: the largest of `B - h(q)`,
    /// the robots' lower bounds to their goals (the same fields towards
    /// the goal's centres, so obstacle-aware: off the band a robot follows
    /// its own way round the walls) and the rigid chord time to the goal.
    /// All three are lower bounds of the configuration's time to the goal,
    /// the first because every route through `q` within `B` is in the
    /// band (for a consistent `h`; the fields' is so up to about a cell).
    #[inline]
    fn outside(&self, m: Point, u: Vector) -> f64 {
        let (gm, gu) = self.goal;
        let dm = gm - m;
        let chord =
            ((dm - (gu - u)).norm() / self.speeds[0]).max((dm + (gu - u)).norm() / self.speeds[1]);
        let robots = (self.to_goal[0].estimate(m - u) / self.speeds[0])
            .max(self.to_goal[1].estimate(m + u) / self.speeds[1]);
        let robots = if robots.is_finite() { robots } else { 0.0 };
        (self.bound - self.time_from_start(m, u))
            .max(chord)
            .max(robots)
    }
}

/// Block sides: 4 x 4 midpoint cells x 8 angle steps.
const BX: usize = 4;
const BY: usize = 4;
const BA: usize = 8;
const BLOCK: usize = BX * BY * BA;
const NONE: u32 = u32::MAX;

/// The 16 midpoint moves: the 8 neighbours and the 8 knight moves.
const XY_MOVES: [(i64, i64); 16] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
    (2, 1),
    (2, -1),
    (-2, 1),
    (-2, -1),
    (1, 2),
    (1, -2),
    (-1, 2),
    (-1, -2),
];

/// The 32 midpoint moves: the 16 and the moves by (3, 1) and (3, 2).
const XY_MOVES_32: [(i64, i64); 32] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
    (2, 1),
    (2, -1),
    (-2, 1),
    (-2, -1),
    (1, 2),
    (1, -2),
    (-1, 2),
    (-1, -2),
    (3, 1),
    (3, -1),
    (-3, 1),
    (-3, -1),
    (1, 3),
    (1, -3),
    (-1, 3),
    (-1, -3),
    (3, 2),
    (3, -2),
    (-3, 2),
    (-3, -2),
    (2, 3),
    (2, -3),
    (-2, 3),
    (-2, -3),
];

/// A candidate of [`CtgField::estimate_along`]'s reading: a reached
/// node's anchor (or the node), its value and configuration.
#[derive(Debug, Clone, Copy, Default)]
struct AlongCand {
    slot: u32,
    value: f64,
    mt: Point,
    ut: Vector,
    /// The angle in angle steps from the lattice's first (with the
    /// representative's offset).
    steps: f64,
}

/// The candidates of the first ring (the 8 nodes around a state) are at
/// most 8.
const ALONG_FIRST: usize = 8;

/// Cells held by an [`AlongCache`] (a power of two).
const ALONG_SLOTS: usize = 512;

/// The next [`CtgField`]'s identity (from 1: an empty cache has read none).
static FIELD_IDS: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(1);

/// One cell's candidates in an [`AlongCache`].
#[derive(Debug, Clone, Copy, Default)]
struct AlongEntry {
    cell: (i64, i64, i64),
    filled: bool,
    n: u8,
    cands: [AlongCand; ALONG_FIRST],
}

/// A cache of [`CtgField::estimate_along_cached`]'s candidates by lattice
/// cell: a state's estimate reads the anchors of the 8 lattice nodes around
/// it, and the states a search reads cluster in few cells, so the
/// candidates (deduplicated, with their values and configurations: loads
/// scattered over the field's tables) are gathered once per cell and kept,
/// direct-mapped, 512 cells. The estimate computed from them is the same,
/// bit for bit. A cache holds one field's cells: read with another field
/// (a [`CtgField`] is never changed once built; each has its own
/// identity), it drops them first. [`super::heuristic::PairHeuristic`]'s
/// estimate memo keeps one, cleared with its estimates.
///
/// ```
/// use ladder::search::ctg::AlongCache;
/// let mut cache = AlongCache::default();
/// cache.clear();
/// ```
#[derive(Debug, Clone, Default)]
pub struct AlongCache {
    slots: Vec<AlongEntry>,
    /// The identity of the field whose cells it holds (0: none).
    field: u64,
}

impl AlongCache {
    /// Drops every cell.
    ///
    /// ```
    /// use ladder::search::ctg::{AlongCache, CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, None, &CtgParams::default());
    /// let mut cache = AlongCache::default();
    /// let h = f.estimate_along_cached(&inst.start, &mut cache);
    /// cache.clear();
    /// assert_eq!(f.estimate_along_cached(&inst.start, &mut cache).to_bits(), h.to_bits());
    /// ```
    pub fn clear(&mut self) {
        self.slots.clear();
        self.field = 0;
    }

    /// Holds cells of field `id` only: drops the others' first.
    #[inline]
    fn for_field(&mut self, id: u64) {
        if self.field != id {
            self.clear();
            self.field = id;
        }
    }

    /// The entry for `cell` (emptied if it held another cell).
    #[inline]
    fn entry(&mut self, cell: (i64, i64, i64)) -> &mut AlongEntry {
        if self.slots.is_empty() {
            self.slots.resize(ALONG_SLOTS, AlongEntry::default());
        }
        let h = (cell.0 as u64)
            .wrapping_mul(0x9e37_79b9_7f4a_7c15)
            .rotate_left(21)
            ^ (cell.1 as u64).wrapping_mul(0xc2b2_ae3d_27d4_eb4f)
            ^ (cell.2 as u64).wrapping_mul(0x1656_67b1_9e37_79f9);
        let e = &mut self.slots[((h ^ (h >> 29)) as usize) & (ALONG_SLOTS - 1)];
        if e.cell != cell {
            e.cell = cell;
            e.filled = false;
        }
        e
    }
}

fn unit(theta: f64) -> Vector {
    Vector::new(theta.cos(), theta.sin())
}

/// `x.rem_euclid(n)` for `n > 0`, bit for bit, without the division
/// where `x` is within one period of `[0, n)` (the remainder of such an
/// `x` is `x` itself, and `rem_euclid` adds `n` to a negative one).
#[inline]
fn rem_euclid_near(x: f64, n: f64) -> f64 {
    if (0.0..n).contains(&x) {
        x
    } else if x < 0.0 && x > -n {
        x + n
    } else {
        x.rem_euclid(n)
    }
}

/// `(a + d).rem_euclid(n)` for `a` in `0..=n` and a small `d`, without the
/// integer division where the sum is within one period of `0..n`.
#[inline]
fn wrap_index(a: i64, d: i64, n: i64) -> usize {
    let i = a + d;
    (if (0..n).contains(&i) {
        i
    } else if i < 0 && i >= -n {
        i + n
    } else {
        i.rem_euclid(n)
    }) as usize
}

/// The shortest signed angle from `a` to `b`.
fn angle_diff(a: f64, b: f64) -> f64 {
    let d = rem_euclid_near(b - a, std::f64::consts::TAU);
    if d > std::f64::consts::PI {
        d - std::f64::consts::TAU
    } else {
        d
    }
}

impl CtgField {
    /// Builds the field for `pair` (speeds as believed; the smaller radius
    /// for both robots) in `world` towards `goal`. With `start`, a start
    /// that does not connect shrinks the cell (by 0.7, twice at most)
    /// before giving up; and in a large bounded workspace the build is
    /// focused on the routes from `start` ([`CtgParams::focus`], the
    /// module docs).
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(900.0, 300.0)).unwrap());
    /// let at = |x: f64| PairState::new(Point::new(x - 50.0, 150.0), Point::new(x + 50.0, 150.0));
    /// // A room of 270,000 counts as large here (the default is 1e6).
    /// let p = CtgParams { focus_area: 1e5, ..CtgParams::default() };
    /// let focused = CtgField::new(&Pair::default(), &room, &at(800.0), Some(&at(100.0)), &p);
    /// let whole = CtgField::new(&Pair::default(), &room, &at(800.0), Some(&at(100.0)),
    ///     &CtgParams { focus: f64::INFINITY, ..p });
    /// assert!(focused.stats().focus_bound > 0.0 && whole.stats().focus_bound == 0.0);
    /// assert!(focused.stats().reached < whole.stats().reached);
    /// assert_eq!(focused.estimate(&at(100.0)), whole.estimate(&at(100.0)));
    /// ```
    pub fn new(
        pair: &Pair,
        world: &World,
        goal: &PairState,
        start: Option<&PairState>,
        params: &CtgParams,
    ) -> CtgField {
        let t0 = Instant::now();
        let mut region: Vec<Point> = goal.pos.to_vec();
        if let Some(s) = start {
            region.extend(s.pos);
        }
        let focused = params.focus >= 0.0 && params.focus.is_finite();
        // The focus's fields do not depend on the clearance grid: where the
        // world's bounds are large enough for the rule's free area to reach
        // `focus_area` (that area lies within them), they are built beside
        // the grid, and dropped if the rule then does not focus. Either way
        // the focus is the one built after the rule.
        let ahead = match (start, world.bounds) {
            (Some(_), Some(b)) if focused => {
                let size = b.max - b.min;
                size.x * size.y >= params.focus_area
            }
            _ => false,
        };
        let ((grid, clearance_ms), early) = rayon::join(
            || {
                let grid = ClearanceGrid::new(world, &region, &params.clearance);
                (std::sync::Arc::new(grid), t0.elapsed().as_secs_f64() * 1e3)
            },
            || match start {
                Some(s) if ahead => Focus::new(pair, world, s, goal, params),
                _ => None,
            },
        );
        let rule = cell_rule(pair, &grid, goal, params);
        // The focus (see `CtgParams::focus`): large workspaces only.
        let focus = match start {
            Some(s) if rule.1 >= params.focus_area && focused => {
                early.or_else(|| Focus::new(pair, world, s, goal, params))
            }
            _ => None,
        };
        let mut cell = params.cell.unwrap_or(rule.0);
        let mut field = CtgField::build(pair, &grid, goal, cell, params, focus.as_ref());
        for _ in 0..2 {
            match start {
                Some(s) if !field.connects(s) => {
                    cell *= 0.7;
                    field = CtgField::build(pair, &grid, goal, cell, params, focus.as_ref());
                }
                _ => break,
            }
        }
        field.stats.free_area = rule.1;
        field.stats.valid_share = rule.2;
        field.stats.clearance_ms = clearance_ms;
        field.stats.build_ms = t0.elapsed().as_secs_f64() * 1e3;
        field
    }

    /// [`CtgField::new`] through a process-wide cache keyed by all the
    /// inputs: two robots with identical observations and beliefs share one
    /// build (each still reports the build's own time, [`CtgStats::build_ms`]).
    /// The cache holds weak references: a field lives as long as a robot
    /// uses it.
    ///
    /// ```
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let p = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let a = CtgField::shared(&inst.pair, &inst.world, &inst.goal, None, &p);
    /// let b = CtgField::shared(&inst.pair, &inst.world, &inst.goal, None, &p);
    /// assert!(std::sync::Arc::ptr_eq(&a, &b));
    /// ```
    pub fn shared(
        pair: &Pair,
        world: &World,
        goal: &PairState,
        start: Option<&PairState>,
        params: &CtgParams,
    ) -> std::sync::Arc<CtgField> {
        use std::sync::{Arc, Mutex, OnceLock, Weak};
        static CACHE: OnceLock<Mutex<std::collections::HashMap<String, Weak<CtgField>>>> =
            OnceLock::new();
        let key = serde_json::to_string(&(pair, world, goal, start, params))
            .expect("the inputs serialize");
        let cache = CACHE.get_or_init(Default::default);
        if let Some(f) = cache
            .lock()
            .expect("cache lock")
            .get(&key)
            .and_then(Weak::upgrade)
        {
            return f;
        }
        let f = Arc::new(CtgField::new(pair, world, goal, start, params));
        let mut map = cache.lock().expect("cache lock");
        map.retain(|_, w| w.strong_count() > 0);
        map.insert(key, Arc::downgrade(&f));
        f
    }

    /// The clearance grid the field was built on (shared).
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
    /// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
    /// let params = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let f = CtgField::new(&Pair::default(), &room, &at(300.0, 150.0), None, &params);
    /// assert_eq!(f.clearance().resolution(), 1.0);
    /// ```
    pub fn clearance(&self) -> &std::sync::Arc<ClearanceGrid> {
        &self.grid
    }

    /// What the build did.
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
    /// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
    /// let params = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let f = CtgField::new(&Pair::default(), &room, &at(300.0, 150.0), None, &params);
    /// assert!(f.stats().reached > 1000);
    /// ```
    pub fn stats(&self) -> &CtgStats {
        &self.stats
    }

    /// The midpoint cell.
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
    /// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
    /// let params = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let f = CtgField::new(&Pair::default(), &room, &at(300.0, 150.0), None, &params);
    /// assert_eq!(f.cell(), 8.0);
    /// ```
    pub fn cell(&self) -> f64 {
        self.cell
    }

    /// Whether the field connects `s` to the goal: some node near `s` is
    /// reached (a focused field reached the start's nodes, or it would
    /// have built the whole lattice).
    fn connects(&self, s: &PairState) -> bool {
        self.focus.is_some() || self.estimate(s).is_finite()
    }

    fn build(
        pair: &Pair,
        grid: &std::sync::Arc<ClearanceGrid>,
        goal: &PairState,
        cell: f64,
        params: &CtgParams,
        focus: Option<&Focus>,
    ) -> CtgField {
        let mut cell = cell;
        loop {
            if let Some(f) = CtgField::try_build(pair, grid, goal, cell, params, focus) {
                return f;
            }
            cell *= 1.3;
        }
    }

    /// One build at cell `cell`; `None` if it would allocate more than
    /// [`CtgParams::max_nodes`] node slots.
    fn try_build(
        pair: &Pair,
        grid: &std::sync::Arc<ClearanceGrid>,
        goal: &PairState,
        cell: f64,
        params: &CtgParams,
        focus: Option<&Focus>,
    ) -> Option<CtgField> {
        let l = pair.ladder_length;
        let half = l / 2.0;
        let r = pair.robots[0].radius.min(pair.robots[1].radius);
        let speeds = [pair.robots[0].max_speed, pair.robots[1].max_speed];
        let gm = nalgebra::center(&goal.pos[0], &goal.pos[1]);
        let gab = goal.pos[1] - goal.pos[0];
        let theta0 = gab.y.atan2(gab.x).rem_euclid(std::f64::consts::TAU);
        let (lo, hi) = grid.extent();
        let target = (params.angle_factor * 2.0 * cell / l).max(1e-6);
        let na = ((std::f64::consts::TAU / target).round() as usize).clamp(16, 1 << 15);
        let kx = ((gm.x - lo.x) / cell).ceil().max(0.0);
        let ky = ((gm.y - lo.y) / cell).ceil().max(0.0);
        let origin = Point::new(gm.x - kx * cell, gm.y - ky * cell);
        let nx = ((hi.x - origin.x) / cell).ceil().max(0.0) as usize + 1;
        let ny = ((hi.y - origin.y) / cell).ceil().max(0.0) as usize + 1;
        if nx > (u16::MAX as usize) * BX || ny > (u16::MAX as usize) * BY {
            return None;
        }
        let dtheta = std::f64::consts::TAU / na as f64;
        let blocks = [nx.div_ceil(BX), ny.div_ceil(BY), na.div_ceil(BA)];
        let mut field = CtgField {
            origin,
            cell,
            nx,
            ny,
            na,
            theta0,
            dtheta,
            half,
            speeds,
            xy: match params.directions {
                32.. => &XY_MOVES_32,
                16..32 => &XY_MOVES,
                _ => &XY_MOVES[..8],
            },
            max_da: params.angle_steps.clamp(1, 3),
            units: (0..na)
                .map(|ia| unit(theta0 + ia as f64 * dtheta) * half)
                .collect(),
            blocks,
            table: vec![NONE; blocks[0] * blocks[1] * blocks[2]],
            block_at: Vec::new(),
            value: Vec::new(),
            rep: Vec::new(),
            anchor: Vec::new(),
            reach: Vec::new(),
            id: FIELD_IDS.fetch_add(1, std::sync::atomic::Ordering::Relaxed),
            grid: grid.clone(),
            focus: None,
            stats: CtgStats {
                cell,
                angles: na,
                nodes: nx * ny * na,
                ..CtgStats::default()
            },
        };
        let focus = focus.map(|f| {
            let mut f = f.clone();
            f.margin *= cell / speeds[0].min(speeds[1]);
            f
        });
        let mut b = Builder::new(&mut field, r, params, focus);
        if !b.run(gm, theta0) {
            return None;
        }
        field.stats.allocated = field.value.len();
        Some(field)
    }

    /// The index of the block of node `(ix, iy, ia)` in the block grid.
    #[inline]
    fn block_key(&self, ix: usize, iy: usize, ia: usize) -> usize {
        ((iy / BY) * self.blocks[0] + ix / BX) * self.blocks[2] + ia / BA
    }

    /// The slot of node `(ix, iy, ia)` within its block.
    #[inline]
    fn offset(ix: usize, iy: usize, ia: usize) -> usize {
        ((iy % BY) * BX + ix % BX) * BA + ia % BA
    }

    /// The storage slot of node `(ix, iy, ia)`, if its block is allocated.
    #[inline]
    fn slot(&self, ix: usize, iy: usize, ia: usize) -> Option<usize> {
        let b = self.table[self.block_key(ix, iy, ia)];
        (b != NONE).then(|| b as usize * BLOCK + Self::offset(ix, iy, ia))
    }

    /// The value of node `(ix, iy, ia)` (infinite if never reached).
    #[inline]
    fn node_value(&self, ix: usize, iy: usize, ia: usize) -> f32 {
        self.slot(ix, iy, ia)
            .map_or(f32::INFINITY, |i| self.value[i])
    }

    /// The lattice coordinates of a slot.
    #[inline]
    fn coords(&self, i: usize) -> (usize, usize, usize) {
        let [kx, ky, ka] = self.block_at[i / BLOCK];
        let o = i % BLOCK;
        (
            usize::from(kx) * BX + (o / BA) % BX,
            usize::from(ky) * BY + o / (BA * BX),
            usize::from(ka) * BA + o % BA,
        )
    }

    /// The configuration of node `(ix, iy, ia)` without its representative offset.
    #[inline]
    fn node_conf(&self, ix: usize, iy: usize, ia: usize) -> Conf {
        Conf {
            m: Point::new(
                self.origin.x + ix as f64 * self.cell,
                self.origin.y + iy as f64 * self.cell,
            ),
            theta: self.theta0 + ia as f64 * self.dtheta,
        }
    }

    /// The configuration slot `i` stands for (its representative, if any).
    #[inline]
    fn conf(&self, i: usize) -> Conf {
        let (ix, iy, ia) = self.coords(i);
        let mut q = self.node_conf(ix, iy, ia);
        let o = self.rep[i];
        if o != [0; 3] {
            q.m.x += f64::from(o[0]) / 254.0 * self.cell;
            q.m.y += f64::from(o[1]) / 254.0 * self.cell;
            q.theta += f64::from(o[2]) / 254.0 * self.dtheta;
        }
        q
    }

    /// The time both robots need to move rigidly from `a` to `b` along
    /// their chords at their speed limits.
    #[inline]
    fn time(&self, a: &Conf, b: &Conf) -> f64 {
        self.time_u(
            a.m,
            unit(a.theta) * self.half,
            b.m,
            unit(b.theta) * self.half,
        )
    }

    /// [`Self::time`] from midpoints and half-ladder vectors.
    #[inline]
    fn time_u(&self, am: Point, ua: Vector, bm: Point, ub: Vector) -> f64 {
        let dm = bm - am;
        let da = dm - (ub - ua);
        let db = dm + (ub - ua);
        (da.norm() / self.speeds[0]).max(db.norm() / self.speeds[1])
    }

    /// The midpoint and half-ladder vector of the configuration slot `i`
    /// stands for (the angle table for a node without representative).
    #[inline]
    fn conf_u(&self, i: usize) -> (Point, Vector) {
        if self.rep[i] == [0; 3] {
            let (ix, iy, ia) = self.coords(i);
            let q = self.node_conf(ix, iy, ia);
            (q.m, self.units[ia])
        } else {
            let q = self.conf(i);
            (q.m, unit(q.theta) * self.half)
        }
    }

    /// The field at midpoint `m` and direction `theta` (see the module docs).
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
    /// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
    /// let params = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let f = CtgField::new(&Pair::default(), &room, &at(300.0, 150.0), None, &params);
    /// // At the goal 0; 200 to the left, same direction: a translation of 200.
    /// assert!(f.value_at(Point::new(300.0, 150.0), 0.0).abs() < 1e-3);
    /// let h = f.value_at(Point::new(100.0, 150.0), 0.0);
    /// assert!((h - 200.0).abs() < 2.0, "{h}");
    /// ```
    pub fn value_at(&self, m: Point, theta: f64) -> f64 {
        let fx = ((m.x - self.origin.x) / self.cell).clamp(0.0, (self.nx - 1) as f64);
        let fy = ((m.y - self.origin.y) / self.cell).clamp(0.0, (self.ny - 1) as f64);
        let fa = rem_euclid_near(angle_diff(self.theta0, theta) / self.dtheta, self.na as f64);
        let x0 = (fx.floor() as usize).min(self.nx.saturating_sub(2));
        let y0 = (fy.floor() as usize).min(self.ny.saturating_sub(2));
        let a0 = (fa.floor() as usize) % self.na;
        let (tx, ty, ta) = (fx - x0 as f64, fy - y0 as f64, fa - fa.floor());
        let mut acc = 0.0;
        let mut all = true;
        for d in 0..8usize {
            let (dx, dy, da) = (d & 1, (d >> 1) & 1, d >> 2);
            let ix = (x0 + dx).min(self.nx - 1);
            let iy = (y0 + dy).min(self.ny - 1);
            // `a0 < na`, so the remainder is one subtraction at most.
            let ia = if a0 + da >= self.na {
                a0 + da - self.na
            } else {
                a0 + da
            };
            let v = self.node_value(ix, iy, ia);
            if !v.is_finite() {
                all = false;
                break;
            }
            let w = (if dx == 1 { tx } else { 1.0 - tx })
                * (if dy == 1 { ty } else { 1.0 - ty })
                * (if da == 1 { ta } else { 1.0 - ta });
            acc += w * f64::from(v);
        }
        if all {
            return acc;
        }
        let q = Conf { m, theta };
        let best = self.best_of(&q, x0 as i64, y0 as i64, a0 as i64, 0, 1);
        if best.is_finite() {
            return best;
        }
        let best = self.best_of(&q, x0 as i64, y0 as i64, a0 as i64, -1, 2);
        if best.is_finite() {
            return best;
        }
        self.outside(m, theta)
    }

    /// Where no node near `(m, theta)` has a value: a focused field's
    /// value outside its band ([`Focus::outside`]), else infinite.
    fn outside(&self, m: Point, theta: f64) -> f64 {
        self.focus
            .as_ref()
            .map_or(f64::INFINITY, |f| f.outside(m, unit(theta) * self.half))
    }

    /// Calls `f` with every stored node whose cell is `(x0, y0)` offset by
    /// `lo ..= hi` in each coordinate and whose angle step is `a0` offset
    /// the same (wrapping), in the order y, x, angle; cells outside the
    /// lattice are skipped.
    #[inline]
    fn for_each_near(&self, x0: i64, y0: i64, a0: i64, lo: i64, hi: i64, mut f: impl FnMut(usize)) {
        for dy in lo..=hi {
            let iy = y0 + dy;
            if iy < 0 || iy >= self.ny as i64 {
                continue;
            }
            for dx in lo..=hi {
                let ix = x0 + dx;
                if ix < 0 || ix >= self.nx as i64 {
                    continue;
                }
                for da in lo..=hi {
                    let ia = wrap_index(a0, da, self.na as i64);
                    if let Some(i) = self.slot(ix as usize, iy as usize, ia) {
                        f(i);
                    }
                }
            }
        }
    }

    /// The least `value + time to it` over the nodes `x0 + lo ..= x0 + hi` (and so on).
    fn best_of(&self, q: &Conf, x0: i64, y0: i64, a0: i64, lo: i64, hi: i64) -> f64 {
        let mut best = f64::INFINITY;
        let uq = unit(q.theta) * self.half;
        self.for_each_near(x0, y0, a0, lo, hi, |i| {
            let v = self.value[i];
            if v.is_finite() {
                let (m, u) = self.conf_u(i);
                best = best.min(f64::from(v) + self.time_u(q.m, uq, m, u));
            }
        });
        best
    }

    /// The field at the midpoint and direction of `s` (its distance may differ from l).
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
    /// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
    /// let params = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let f = CtgField::new(&Pair::default(), &room, &at(300.0, 150.0), None, &params);
    /// // The robots' distance (here 90) does not matter, only m and theta.
    /// let s = PairState::new(Point::new(55.0, 150.0), Point::new(145.0, 150.0));
    /// assert!((f.estimate(&s) - f.value_at(Point::new(100.0, 150.0), 0.0)).abs() < 1e-9);
    /// ```
    pub fn estimate(&self, s: &PairState) -> f64 {
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        let ab = s.pos[1] - s.pos[0];
        self.value_at(m, ab.y.atan2(ab.x))
    }

    /// The gradient of [`value_at`](Self::value_at) in `(x, y, theta)` by
    /// central differences over a quarter cell and a quarter angle step;
    /// `None` where the field is infinite nearby.
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
    /// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
    /// let params = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let f = CtgField::new(&Pair::default(), &room, &at(300.0, 150.0), None, &params);
    /// // Left of the goal the field falls towards +x at one unit of time per unit.
    /// let (g, _) = f.gradient(Point::new(100.0, 150.0), 0.0).unwrap();
    /// assert!((g.x + 1.0).abs() < 0.05 && g.y.abs() < 0.05, "{g:?}");
    /// ```
    pub fn gradient(&self, m: Point, theta: f64) -> Option<(Vector, f64)> {
        let hx = self.cell / 4.0;
        let ha = self.dtheta / 4.0;
        let f = |dx: f64, dy: f64, da: f64| self.value_at(m + Vector::new(dx, dy), theta + da);
        let gx = (f(hx, 0.0, 0.0) - f(-hx, 0.0, 0.0)) / (2.0 * hx);
        let gy = (f(0.0, hx, 0.0) - f(0.0, -hx, 0.0)) / (2.0 * hx);
        let ga = (f(0.0, 0.0, ha) - f(0.0, 0.0, -ha)) / (2.0 * ha);
        (gx.is_finite() && gy.is_finite() && ga.is_finite()).then(|| (Vector::new(gx, gy), ga))
    }

    /// The lattice value of the node nearest to `(m, theta)`, and the
    /// configuration of its best neighbour (the next node of its lattice
    /// path), as robot centres; `None` if that node is not reached.
    ///
    /// ```
    /// use ladder::model::{Pair, PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
    /// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
    /// let params = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let f = CtgField::new(&Pair::default(), &room, &at(300.0, 150.0), None, &params);
    /// let (v, next) = f.next_on_path(Point::new(100.0, 150.0), 0.0).unwrap();
    /// assert!(f.estimate(&next) < v);
    /// assert!(next.pos[0].x > 50.0); // one node towards the goal
    /// ```
    pub fn next_on_path(&self, m: Point, theta: f64) -> Option<(f64, PairState)> {
        let fx = ((m.x - self.origin.x) / self.cell).round();
        let fy = ((m.y - self.origin.y) / self.cell).round();
        if fx < 0.0 || fy < 0.0 || fx >= self.nx as f64 || fy >= self.ny as f64 {
            return None;
        }
        let fa = (angle_diff(self.theta0, theta) / self.dtheta)
            .round()
            .rem_euclid(self.na as f64) as usize
            % self.na;
        let i = self.slot(fx as usize, fy as usize, fa)?;
        let v = self.value[i];
        if !v.is_finite() {
            return None;
        }
        let here = self.conf(i);
        let (ix, iy, ia) = (fx as i64, fy as i64, fa as i64);
        let mut best: Option<(f64, usize)> = None;
        for (dx, dy, da) in moves(self.xy, self.max_da) {
            let (jx, jy) = (ix + dx, iy + dy);
            if jx < 0 || jy < 0 || jx >= self.nx as i64 || jy >= self.ny as i64 {
                continue;
            }
            let ja = (ia + da).rem_euclid(self.na as i64) as usize;
            let Some(j) = self.slot(jx as usize, jy as usize, ja) else {
                continue;
            };
            let vj = self.value[j];
            if vj.is_finite() && vj < v {
                let c = f64::from(vj) + self.time(&here, &self.conf(j));
                if best.is_none_or(|(b, _)| c < b) {
                    best = Some((c, j));
                }
            }
        }
        best.map(|(_, j)| {
            let q = self.conf(j);
            let u = unit(q.theta) * self.half;
            (f64::from(v), PairState::new(q.m - u, q.m + u))
        })
    }

    /// The field's lattice path from near `s`: the reached node among the
    /// 8 (else the 64) around `s` whose value plus the time to reach it is
    /// least, then the chain of best neighbours, at most `nodes` long
    /// (shorter at the goal), as configurations (robot centres); empty if no
    /// node near `s` is reached.
    ///
    /// ```
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, None, &CtgParams::default());
    /// let path = f.path_from(&inst.start, 5);
    /// assert_eq!(path.len(), 5);
    /// let h: Vec<f64> = path.iter().map(|s| f.estimate(s)).collect();
    /// assert!(h.windows(2).all(|w| w[1] < w[0]));
    /// ```
    pub fn path_from(&self, s: &PairState, nodes: usize) -> Vec<PairState> {
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        let ab = s.pos[1] - s.pos[0];
        let q = Conf {
            m,
            theta: ab.y.atan2(ab.x),
        };
        let fx = ((m.x - self.origin.x) / self.cell).clamp(0.0, (self.nx - 1) as f64);
        let fy = ((m.y - self.origin.y) / self.cell).clamp(0.0, (self.ny - 1) as f64);
        let fa = (angle_diff(self.theta0, q.theta) / self.dtheta).rem_euclid(self.na as f64);
        let (x0, y0, a0) = (fx.floor() as i64, fy.floor() as i64, fa.floor() as i64);
        let mut start = None;
        for (lo, hi) in [(0, 1), (-1, 2)] {
            let mut best = (f64::INFINITY, 0usize);
            self.for_each_near(x0, y0, a0, lo, hi, |i| {
                let v = self.value[i];
                if v.is_finite() {
                    let c = f64::from(v) + self.time(&q, &self.conf(i));
                    if c < best.0 {
                        best = (c, i);
                    }
                }
            });
            if best.0.is_finite() {
                start = Some(best.1);
                break;
            }
        }
        let Some(mut i) = start else {
            return Vec::new();
        };
        let rigid = |i: usize| {
            let q = self.conf(i);
            let u = unit(q.theta) * self.half;
            PairState::new(q.m - u, q.m + u)
        };
        let mut out = vec![rigid(i)];
        while out.len() < nodes {
            let (ix, iy, ia) = self.coords(i);
            let here = self.conf(i);
            let v = self.value[i];
            let mut best: Option<(f64, usize)> = None;
            for (dx, dy, da) in moves(self.xy, self.max_da) {
                let (jx, jy) = (ix as i64 + dx, iy as i64 + dy);
                if jx < 0 || jy < 0 || jx >= self.nx as i64 || jy >= self.ny as i64 {
                    continue;
                }
                let ja = (ia as i64 + da).rem_euclid(self.na as i64) as usize;
                let Some(j) = self.slot(jx as usize, jy as usize, ja) else {
                    continue;
                };
                let vj = self.value[j];
                if vj.is_finite() && vj < v {
                    let c = f64::from(vj) + self.time(&here, &self.conf(j));
                    if best.is_none_or(|(b, _)| c < b) {
                        best = Some((c, j));
                    }
                }
            }
            let Some((_, j)) = best else {
                break;
            };
            i = j;
            out.push(rigid(i));
        }
        out
    }

    /// Every node reached from the goal: its value and the configuration it
    /// stands for (its representative, if any) as robot centres (not the
    /// nodes outside a focused build's band).
    ///
    /// ```
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, None, &CtgParams::default());
    /// let (v, s) = f.reached().min_by(|a, b| a.0.total_cmp(&b.0)).unwrap();
    /// assert!(v < 1e-6 && (s.pos[0] - inst.goal.pos[0]).norm() < 1e-6);
    /// ```
    pub fn reached(&self) -> impl Iterator<Item = (f64, PairState)> + '_ {
        self.value
            .iter()
            .zip(&self.reach)
            .enumerate()
            .filter(|(_, (v, reach))| v.is_finite() && **reach >= 0.0)
            .map(|(i, (v, _))| (i, v))
            .map(|(i, v)| {
                let q = self.conf(i);
                let u = unit(q.theta) * self.half;
                (f64::from(*v), PairState::new(q.m - u, q.m + u))
            })
    }

    /// Whether the rigid configuration with centres `a`, `b` (distance l) is
    /// free, by the field's own test (exact up to rounding).
    ///
    /// ```
    /// use ladder::model::Point;
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let p = CtgParams { cell: Some(8.0), ..CtgParams::default() };
    /// let f = CtgField::shared(&inst.pair, &inst.world, &inst.goal, None, &p);
    /// // The start (vertical ladder at x = 100) is free; across the square it is not.
    /// assert!(f.is_free(Point::new(100.0, 200.0), std::f64::consts::FRAC_PI_2, 10.0));
    /// assert!(!f.is_free(Point::new(300.0, 200.0), 0.0, 10.0));
    /// ```
    pub fn is_free(&self, m: Point, theta: f64, radius: f64) -> bool {
        let u = unit(theta) * self.half;
        ladder_slack(&self.grid, m - u, m + u, radius, 1.0) > 0.0
    }
}

impl CtgField {
    /// The field's *descent* velocities at `s` for robots of maximum speeds
    /// `speeds` carrying a ladder of length `ladder`, appended to `out` (A's
    /// velocity first): the steepest descent of the field for the pair.
    ///
    /// The field is a function of the midpoint and direction; as a function
    /// of the robot centres its partial gradients are
    /// `G_A = g_m / 2 - g_theta n / D` and `G_B = g_m / 2 + g_theta n / D`
    /// (`n` the ladder's normal, `D` the robots' distance). The descent that
    /// lets each robot move at most its speed is each robot at full speed
    /// against its own partial gradient. Three velocities pairs are added:
    /// that one; the same with the robots' distance restored towards `l`
    /// (half the error each, within the speeds); and the restored one at
    /// half speed (for fine motion near contact). None where the field has
    /// no finite gradient.
    ///
    /// ```
    /// use ladder::model::{PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, None, &CtgParams::default());
    /// let mut out = Vec::new();
    /// f.descent_actions(&inst.start, [1.0, 1.0], 100.0, &mut out);
    /// assert_eq!(out.len(), 3);
    /// // The start is symmetric about the square: straight on, at full speed.
    /// assert!(out[0].iter().all(|v| (v.x - 1.0).abs() < 1e-6));
    /// // In front of the square and above its centre: right and up, round it.
    /// let s = PairState::new(Point::new(200.0, 170.0), Point::new(200.0, 270.0));
    /// out.clear();
    /// f.descent_actions(&s, [1.0, 1.0], 100.0, &mut out);
    /// assert!(out[0].iter().all(|v| v.x > 0.0 && v.y > 0.3 && (v.norm() - 1.0).abs() < 1e-9));
    /// ```
    pub fn descent_actions(
        &self,
        s: &PairState,
        speeds: [f64; 2],
        ladder: f64,
        out: &mut Vec<[Vector; 2]>,
    ) {
        let ab = s.pos[1] - s.pos[0];
        let d = ab.norm();
        if d < 1e-9 {
            return;
        }
        let u = ab / d;
        let n = Vector::new(-u.y, u.x);
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        let Some((gm, gt)) = self.gradient(m, ab.y.atan2(ab.x)) else {
            return;
        };
        let g = [gm / 2.0 - n * (gt / d), gm / 2.0 + n * (gt / d)];
        let dir = |i: usize| {
            let norm = g[i].norm();
            if norm > 1e-12 {
                -g[i] / norm * speeds[i]
            } else {
                Vector::zeros()
            }
        };
        let free = [dir(0), dir(1)];
        out.push(free);
        // Restore the distance: after the step it is about d + u.(b - a).
        let change = u.dot(&(free[1] - free[0]));
        let fix = (ladder - d) - change;
        let restored = [
            crate::policy::clamp_length(free[0] - u * (fix / 2.0), speeds[0]),
            crate::policy::clamp_length(free[1] + u * (fix / 2.0), speeds[1]),
        ];
        out.push(restored);
        out.push([restored[0] * 0.5, restored[1] * 0.5]);
    }

    /// The field's *pursuit* velocities at `s`: towards the configurations
    /// two and three nodes down the lattice path from `s`
    /// ([`CtgField::path_from`]), both robots scaled alike so that they
    /// arrive together and neither exceeds its speed (a rigid motion along
    /// the path, which goes round obstacles where the gradient of the
    /// interpolated field wavers).
    ///
    /// ```
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, None, &CtgParams::default());
    /// let mut out = Vec::new();
    /// f.pursuit_actions(&inst.start, [1.0, 1.0], &mut out);
    /// assert_eq!(out.len(), 2);
    /// assert!(out.iter().all(|a| a[0].norm() <= 1.0 + 1e-9 && a[0].x > 0.0));
    /// ```
    pub fn pursuit_actions(&self, s: &PairState, speeds: [f64; 2], out: &mut Vec<[Vector; 2]>) {
        let path = self.path_from(s, 4);
        for target in path.iter().skip(2) {
            let d = [target.pos[0] - s.pos[0], target.pos[1] - s.pos[1]];
            let k = (0..2)
                .map(|i| {
                    let n = d[i].norm();
                    if n > 1e-12 {
                        speeds[i] / n
                    } else {
                        f64::INFINITY
                    }
                })
                .fold(f64::INFINITY, f64::min)
                .min(1.0);
            if k.is_finite() {
                out.push([d[0] * k, d[1] * k]);
            }
        }
    }

    /// The field read along its paths at the robot centres of `s`: the
    /// least, over the reached nodes among the 8 (else the 64) around `s`,
    /// of the time to move from `s` straight to the node's anchor (the
    /// start of its path's next straight segment, see
    /// [`CtgField::track_actions`]) plus the anchor's value, and of the
    /// time to the node itself plus its value. The times are those of both
    /// robots at their speed limits from their present positions (so the
    /// robots' distance error is counted), along the straight motion in
    /// `(m, theta)` in pieces of at most four angle steps. Along the path's
    /// segments this falls by one unit per unit of time. The motion from
    /// `s` to an anchor is not tested for collision: next to an obstacle it
    /// can cut the corner, and the estimate is then too low there (a
    /// depression where the pair can jam; restricting anchors to states
    /// within the segment's proven clearance was tried and was worse:
    /// docs/search.md). Infinite where no node near `s` is reached.
    ///
    /// ```
    /// use ladder::model::{PairState, Point};
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// use ladder::world::{Bounds, World};
    /// let room = World::bounded(Bounds::new(Point::new(0.0, 0.0), Point::new(400.0, 300.0)).unwrap());
    /// let at = |x: f64, y: f64| PairState::new(Point::new(x - 50.0, y), Point::new(x + 50.0, y));
    /// let params = CtgParams { cell: Some(8.0), any_angle: true, ..CtgParams::default() };
    /// let f = CtgField::new(&ladder::model::Pair::default(), &room, &at(300.0, 150.0), None, &params);
    /// // 200 to the left and 30 below the goal, in free space: the straight line.
    /// let h = f.estimate_along(&at(100.0, 120.0));
    /// assert!((h - 200f64.hypot(30.0)).abs() < 0.5, "{h}");
    /// ```
    pub fn estimate_along(&self, s: &PairState) -> f64 {
        self.along_value(s, None)
    }

    /// [`CtgField::estimate_along`], read through `cache` if given; where
    /// no node near `s` is reached, the value outside the reached nodes.
    fn along_value(&self, s: &PairState, cache: Option<&mut AlongCache>) -> f64 {
        self.along_best_in(s, cache).map_or_else(
            || {
                let ab = s.pos[1] - s.pos[0];
                self.outside(nalgebra::center(&s.pos[0], &s.pos[1]), ab.y.atan2(ab.x))
            },
            |b| b.0,
        )
    }

    /// The field's path from near `s` as its chain of anchors: the
    /// configuration that achieves [`CtgField::estimate_along`] at `s`, then
    /// each one's anchor (the start of the next straight segment towards the
    /// goal: with `any_angle` the end of an any-angle segment, otherwise the
    /// next lattice node), up to the goal's node, as robot centres, with
    /// their values. At most `max` configurations; empty where no node near
    /// `s` is reached. Every straight motion in `(m, theta)` between two
    /// consecutive configurations was proven free when the field was built.
    ///
    /// ```
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let p = CtgParams { any_angle: true, ..CtgParams::default() };
    /// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, None, &p);
    /// let path = f.anchor_path(&inst.start, 10_000);
    /// // A few long segments round the square, the values falling to 0.
    /// assert!(path.len() > 1 && path.len() < 40, "{}", path.len());
    /// assert!(path.windows(2).all(|w| w[1].1 < w[0].1));
    /// assert_eq!(path.last().unwrap().1, 0.0);
    /// ```
    pub fn anchor_path(&self, s: &PairState, max: usize) -> Vec<(PairState, f64)> {
        let mut out = Vec::new();
        let Some((_, mut i)) = self.along_best(s) else {
            return out;
        };
        while out.len() < max {
            let (m, u) = self.conf_u(i);
            out.push((PairState::new(m - u, m + u), f64::from(self.value[i])));
            match self.anchor.get(i).copied() {
                Some(a) if a != NONE => i = a as usize,
                _ => break,
            }
        }
        out
    }

    /// [`CtgField::estimate_along`] and the slot whose configuration
    /// achieves it.
    fn along_best(&self, s: &PairState) -> Option<(f64, usize)> {
        self.along_best_in(s, None)
    }

    /// [`CtgField::estimate_along`] with a cache of the candidates of the
    /// lattice cells it reads ([`AlongCache`]; the same value as without).
    /// A cache filled by another field is emptied first.
    ///
    /// ```
    /// use ladder::search::ctg::{AlongCache, CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, None, &CtgParams::default());
    /// let mut cache = AlongCache::default();
    /// let h = f.estimate_along_cached(&inst.start, &mut cache);
    /// assert_eq!(h.to_bits(), f.estimate_along(&inst.start).to_bits());
    /// // Read again from the cache: the same bits.
    /// assert_eq!(f.estimate_along_cached(&inst.start, &mut cache).to_bits(), h.to_bits());
    /// ```
    pub fn estimate_along_cached(&self, s: &PairState, cache: &mut AlongCache) -> f64 {
        self.along_value(s, Some(cache))
    }

    /// The candidates of [`CtgField::along_best`] among the nodes
    /// `x0 + lo ..= x0 + hi` (and so on) into `out`: the anchors of the
    /// reached nodes (a node itself only without an anchor), each once, in
    /// the order met, with their values and configurations. Returns how
    /// many.
    fn near_candidates(
        &self,
        (x0, y0, a0): (i64, i64, i64),
        (lo, hi): (i64, i64),
        out: &mut [AlongCand],
    ) -> usize {
        let mut cands = [0u32; 64];
        let mut n = 0;
        self.for_each_near(x0, y0, a0, lo, hi, |i| {
            if !self.value[i].is_finite() {
                return;
            }
            let c = match self.anchor.get(i) {
                Some(&a) if a != NONE => a,
                _ => i as u32,
            };
            if !cands[..n].contains(&c) {
                cands[n] = c;
                n += 1;
            }
        });
        for (k, &c) in cands[..n].iter().enumerate() {
            // A candidate's configuration, as the anchors' own formula (its
            // angle offset added in angle steps before the scaling).
            let c = c as usize;
            let (cx, cy, ca) = self.coords(c);
            let o = self.rep[c];
            let mut mt = Point::new(
                self.origin.x + cx as f64 * self.cell,
                self.origin.y + cy as f64 * self.cell,
            );
            let ut = if o == [0; 3] {
                self.units[ca]
            } else {
                mt.x += f64::from(o[0]) / 254.0 * self.cell;
                mt.y += f64::from(o[1]) / 254.0 * self.cell;
                let t = self.theta0 + (ca as f64 + f64::from(o[2]) / 254.0) * self.dtheta;
                unit(t) * self.half
            };
            out[k] = AlongCand {
                slot: c as u32,
                value: f64::from(self.value[c]),
                mt,
                ut,
                steps: ca as f64 + f64::from(o[2]) / 254.0,
            };
        }
        n
    }

    /// [`CtgField::along_best`], the candidates of its first ring read from
    /// `cache` if given (and kept there).
    fn along_best_in(&self, s: &PairState, cache: Option<&mut AlongCache>) -> Option<(f64, usize)> {
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        let ab = s.pos[1] - s.pos[0];
        let theta = ab.y.atan2(ab.x);
        let fx = ((m.x - self.origin.x) / self.cell).clamp(0.0, (self.nx - 1) as f64);
        let fy = ((m.y - self.origin.y) / self.cell).clamp(0.0, (self.ny - 1) as f64);
        let fa = rem_euclid_near(angle_diff(self.theta0, theta) / self.dtheta, self.na as f64);
        let at = (fx.floor() as i64, fy.floor() as i64, fa.floor() as i64);
        // Candidates: the anchors of the reached nodes around s (a node is
        // a candidate itself only without an anchor: otherwise its anchor
        // is at least as good, by the triangle inequality of the times).
        // The straight motion from s to an anchor is not tested: next to an
        // obstacle it may cut the corner, which makes a depression at
        // contact (docs/search.md, rand-113).
        // The first ring: the 8 nodes around s.
        match cache {
            Some(cache) => {
                cache.for_field(self.id);
                let e = cache.entry(at);
                if !e.filled {
                    e.n = self.near_candidates(at, (0, 1), &mut e.cands) as u8;
                    e.filled = true;
                }
                if e.n > 0 {
                    let first = &e.cands[..usize::from(e.n)];
                    return Some(self.best_candidate(s, m, theta, fa, first));
                }
            }
            None => {
                let mut near = [AlongCand::default(); ALONG_FIRST];
                let n = self.near_candidates(at, (0, 1), &mut near);
                if n > 0 {
                    return Some(self.best_candidate(s, m, theta, fa, &near[..n]));
                }
            }
        }
        // None of them reached: the 64 nodes around.
        let mut wide = [AlongCand::default(); 64];
        let n = self.near_candidates(at, (-1, 2), &mut wide);
        (n > 0).then(|| self.best_candidate(s, m, theta, fa, &wide[..n]))
    }

    /// The least `value + time to it` from `s` (midpoint `m`, direction
    /// `theta`, angle steps `fa` from the lattice's first) over `cands`,
    /// and its slot; the first of equals.
    fn best_candidate(
        &self,
        s: &PairState,
        m: Point,
        theta: f64,
        fa: f64,
        cands: &[AlongCand],
    ) -> (f64, usize) {
        let mut best = (f64::INFINITY, cands[0].slot as usize);
        // The ladder's unit vector, for the pieces of a long turn only.
        let mut uq = None;
        for cand in cands {
            let v = cand.value;
            // `v + chord_time` is at least `v` and at least `v` plus
            // either robot's time (the sum grows with its term), so a
            // candidate that one of these already puts at or above the
            // best is skipped before the other square root: the same
            // candidates are kept as by the whole `chord >= best`.
            if v >= best.0 {
                continue;
            }
            let (mt, ut) = (cand.mt, cand.ut);
            let ta = (mt - ut - s.pos[0]).norm() / self.speeds[0];
            if v + ta >= best.0 {
                continue;
            }
            let chord = v + ta.max((mt + ut - s.pos[1]).norm() / self.speeds[1]);
            if chord >= best.0 {
                continue;
            }
            // The turn to it in angle steps decides the pieces.
            let na = self.na as f64;
            let mut steps = rem_euclid_near(cand.steps - fa, na);
            if steps > na / 2.0 {
                steps -= na;
            }
            let t = if steps.abs() <= 4.0 {
                chord
            } else {
                let uq =
                    *uq.get_or_insert_with(|| Vector::new(theta.cos(), theta.sin()) * self.half);
                v + self.time_pieces(s, m, uq, mt, ut, steps * self.dtheta)
            };
            if t < best.0 {
                best = (t, cand.slot as usize);
            }
        }
        best
    }

    /// The time both robots need from their positions in `s` to the rigid
    /// configuration with midpoint `mt` and half-ladder vector `ut`, each
    /// straight along its chord.
    #[inline]
    fn chord_time(&self, s: &PairState, mt: Point, ut: Vector) -> f64 {
        ((mt - ut - s.pos[0]).norm() / self.speeds[0])
            .max((mt + ut - s.pos[1]).norm() / self.speeds[1])
    }

    /// The time both robots need from their positions in `s` (midpoint
    /// `mq`, half-ladder vector `uq`) to the configuration `(mt, ut)`, a
    /// turn by `dt`, along the straight motion in `(m, theta)` in pieces
    /// of at most four angle steps.
    fn time_pieces(
        &self,
        s: &PairState,
        mq: Point,
        uq: Vector,
        mt: Point,
        ut: Vector,
        dt: f64,
    ) -> f64 {
        let n = ((dt.abs() / (4.0 * self.dtheta)).ceil() as usize).max(1);
        if n == 1 {
            return self.chord_time(s, mt, ut);
        }
        let (sn, cs) = (dt / n as f64).sin_cos();
        let mut total = 0.0;
        let (mut a, mut b) = (s.pos[0], s.pos[1]);
        let mut u = uq;
        for k in 1..=n {
            u = Vector::new(cs * u.x - sn * u.y, sn * u.x + cs * u.y);
            let mk = mq + (mt - mq) * (k as f64 / n as f64);
            let (a2, b2) = (mk - u, mk + u);
            total += ((a2 - a).norm() / self.speeds[0]).max((b2 - b).norm() / self.speeds[1]);
            (a, b) = (a2, b2);
        }
        total
    }

    /// The field's *tracking* velocities at `s`: a rigid motion straight
    /// towards the configuration the field's path leads to from near `s`
    /// (the anchor of the reached node among the 8 around `s` whose value
    /// plus the time to reach it is least; with `any_angle` the end of the
    /// path's straight segment, otherwise the next lattice node), skipping
    /// anchors less than `2` units of time away; at full speed (the robot
    /// that must move farther at its speed limit) and at half of it. The
    /// motion is the straight line in `(m, theta)`, so it turns the ladder
    /// and translates it together as the path does; the robots' present
    /// distance is restored towards `l` on the way. None where no node
    /// near `s` is reached.
    ///
    /// ```
    /// use ladder::search::ctg::{CtgField, CtgParams};
    /// let inst = ladder::scenario::file::named("fig8").unwrap().instance;
    /// let p = CtgParams { any_angle: true, ..CtgParams::default() };
    /// let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, None, &p);
    /// let mut out = Vec::new();
    /// f.track_actions(&inst.start, [1.0, 1.0], &mut out);
    /// assert_eq!(out.len(), 2);
    /// // Full speed for the robot that moves farther, forward, round the square.
    /// let fast = out[0][0].norm().max(out[0][1].norm());
    /// assert!((fast - 1.0).abs() < 1e-3 && out[0][0].x > 0.5, "{out:?}");
    /// ```
    pub fn track_actions(&self, s: &PairState, speeds: [f64; 2], out: &mut Vec<[Vector; 2]>) {
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        let ab = s.pos[1] - s.pos[0];
        let q = Conf {
            m,
            theta: ab.y.atan2(ab.x),
        };
        let Some((_, mut target)) = self.along_best(s) else {
            return;
        };
        // Follow the anchors until one is at least 2 units of time away.
        for _ in 0..64 {
            let (mt, ut) = self.conf_u(target);
            if self.chord_time(s, mt, ut) >= 2.0 {
                break;
            }
            match self.anchor.get(target).copied() {
                Some(a) if a != NONE => target = a as usize,
                _ => break,
            }
        }
        let t = self.conf(target);
        let dm = t.m - q.m;
        let dt = angle_diff(q.theta, t.theta);
        // The rigid configuration a fraction k of the way, as robot centres.
        let at = |k: f64| {
            let mk = q.m + dm * k;
            let u = unit(q.theta + dt * k) * self.half;
            [mk - u, mk + u]
        };
        let time_of = |k: f64| {
            let p = at(k);
            ((p[0] - s.pos[0]).norm() / speeds[0]).max((p[1] - s.pos[1]).norm() / speeds[1])
        };
        // The largest fraction whose step takes at most one unit of time
        // (bisection: the step's time grows with the fraction).
        let (mut lo, mut hi) = (0.0, 1.0);
        if time_of(1.0) > 1.0 {
            for _ in 0..16 {
                let mid = 0.5 * (lo + hi);
                if time_of(mid) <= 1.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        } else {
            lo = 1.0;
        }
        for k in [lo, lo / 2.0] {
            let p = at(k);
            out.push([
                crate::policy::clamp_length(p[0] - s.pos[0], speeds[0]),
                crate::policy::clamp_length(p[1] - s.pos[1], speeds[1]),
            ]);
        }
    }
}

/// All lattice moves `(dx, dy, dangle)` over the midpoint moves `xy`: each
/// combined with an angle step from `-max_da` to `max_da`, and the two pure
/// rotations.
fn moves(xy: &'static [(i64, i64)], max_da: i64) -> impl Iterator<Item = (i64, i64, i64)> {
    xy.iter()
        .flat_map(move |&(dx, dy)| (-max_da..=max_da).map(move |da| (dx, dy, da)))
        .chain([(0, 0, 1), (0, 0, -1)])
}

/// A monotone priority queue of `(f32 value, node)` (a radix heap on the
/// value's bits: non-negative floats order as their bit patterns). Pops
/// never go below the last popped value, as Dijkstra's pops do not.
struct RadixHeap {
    last: u32,
    buckets: Vec<Vec<(u32, u32)>>,
    len: usize,
}

impl RadixHeap {
    fn new() -> RadixHeap {
        RadixHeap {
            last: 0,
            buckets: (0..33).map(|_| Vec::new()).collect(),
            len: 0,
        }
    }

    #[inline]
    fn bucket(&self, key: u32) -> usize {
        (32 - (key ^ self.last).leading_zeros()) as usize
    }

    #[inline]
    fn push(&mut self, v: f32, i: usize) {
        let key = v.to_bits();
        debug_assert!(key >= self.last, "monotone");
        let b = self.bucket(key);
        self.buckets[b].push((key, i as u32));
        self.len += 1;
    }

    fn pop(&mut self) -> Option<(f32, usize)> {
        if self.len == 0 {
            return None;
        }
        if self.buckets[0].is_empty() {
            let b = (1..33)
                .find(|&b| !self.buckets[b].is_empty())
                .expect("len > 0");
            let items = std::mem::take(&mut self.buckets[b]);
            self.last = items.iter().map(|e| e.0).min().expect("non-empty");
            for e in &items {
                let nb = self.bucket(e.0);
                self.buckets[nb].push(*e);
            }
            // Keep the allocation.
            let mut items = items;
            items.clear();
            if self.buckets[b].is_empty() {
                self.buckets[b] = items;
            }
        }
        let (key, i) = self.buckets[0].pop().expect("bucket 0 holds the minimum");
        self.len -= 1;
        Some((f32::from_bits(key), i as usize))
    }
}

/// The rule for the cell (see [`CtgParams`]): the cell, the free area `A`,
/// the valid share `f`, and whether the workspace is large (the rule's
/// cell for `target_nodes` exceeds `max_cell`).
fn cell_rule(
    pair: &Pair,
    grid: &ClearanceGrid,
    goal: &PairState,
    params: &CtgParams,
) -> (f64, f64, f64, bool) {
    use rand::{RngExt, SeedableRng};
    let l = pair.ladder_length;
    let r = pair.robots[0].radius.min(pair.robots[1].radius);
    let gm = nalgebra::center(&goal.pos[0], &goal.pos[1]);
    let free = grid.reachable(gm, 0.0);
    let h = grid.resolution();
    let area = free.len() as f64 * h * h;
    if free.is_empty() {
        return (params.max_cell, 0.0, 0.0, false);
    }
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x6c61_6464_6572);
    const SAMPLES: usize = 2000;
    let mut valid = 0usize;
    for _ in 0..SAMPLES {
        let m = grid.sample(free[rng.random_range(0..free.len())]);
        let u = unit(rng.random_range(0.0..std::f64::consts::TAU)) * (l / 2.0);
        if ladder_slack(grid, m - u, m + u, r, 1.0) > 0.0 {
            valid += 1;
        }
    }
    // At least one valid configuration in a hundred: a sampling that finds
    // (almost) none would otherwise ask for a needlessly fine cell.
    let share = (valid as f64 / SAMPLES as f64).max(0.01);
    let for_nodes = |n: f64| {
        (area * std::f64::consts::PI * l * share / n.max(1.0)).cbrt()
            / params.angle_factor.max(1e-9).cbrt()
    };
    let c = for_nodes(params.target_nodes);
    if c > params.max_cell && params.min_cell <= params.max_cell {
        // A large workspace (see `CtgParams::large_nodes`).
        return (
            for_nodes(params.large_nodes).max(params.max_cell),
            area,
            share,
            true,
        );
    }
    (
        c.clamp(params.min_cell, params.max_cell),
        area,
        share,
        false,
    )
}

/// The state of one build.
struct Builder<'a> {
    f: &'a mut CtgField,
    r: f64,
    /// Per node slot.
    flags: Vec<u8>,
    slack: Vec<f32>,
    parent: Vec<u8>,
    /// Per node slot: the slot of the parent (`NONE` for a seed).
    anchor: Vec<u32>,
    /// Per node slot with a representative: the index of its midpoint and
    /// half-ladder vector in `rep_mu` (computed once: the edge costs and
    /// segments of the search read them many times, each a `sin_cos`).
    rep_idx: Vec<u32>,
    rep_mu: Vec<(Point, Vector)>,
    any_angle: bool,
    /// The longest any-angle segment (largest body displacement).
    max_segment: f64,
    max_slots: usize,
    cap: f64,
    tolerance: f64,
    reps: bool,
    /// Per move: (dx, dy, da, largest body displacement).
    moves: Vec<(i64, i64, i64, f64)>,
    /// Per move and angle bin: the time of the node-to-node edge.
    cost: Vec<f32>,
    /// Per angle bin: half the ladder along its direction.
    units: Vec<Vector>,
    evals: std::cell::Cell<usize>,
    /// The focus of a focused build.
    focus: Option<Focus>,
    /// With a focus, per node slot: `h`, the lower bound on the time from
    /// the start (`NAN` until needed), and the key of its last heap entry.
    hs: Vec<f32>,
    key: Vec<f32>,
    /// With a focus: the motions tested, by (from, to, any-angle segment).
    motions: std::collections::HashMap<(u32, u32, bool), Option<f64>>,
}

/// What one search of a build does.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Pass {
    /// Dijkstra over the whole lattice.
    Whole,
    /// A* towards the start (key `g + h`), until the first of the 8 nodes
    /// around it is settled: returns its value plus its time to the start.
    Estimate,
    /// Dijkstra over the nodes with `g + h <= bound` (the band).
    Band(f64),
}

/// The most slack evaluations a representative search makes.
const REP_EVALS: usize = 12;

/// The parent move of a seed (and of nodes not yet reached).
const SEED: u8 = u8::MAX;
/// The parent "move" of a node whose parent is not a lattice neighbour (an
/// any-angle segment).
const SHORTCUT: u8 = u8::MAX - 1;

impl<'a> Builder<'a> {
    fn new(f: &'a mut CtgField, r: f64, params: &CtgParams, focus: Option<Focus>) -> Builder<'a> {
        let moves: Vec<(i64, i64, i64, f64)> = moves(f.xy, f.max_da)
            .map(|(dx, dy, da)| {
                let dm = ((dx * dx + dy * dy) as f64).sqrt() * f.cell;
                (dx, dy, da, dm + f.half * f.dtheta * da.abs() as f64)
            })
            .collect();
        let dmax = moves.iter().map(|m| m.3).fold(0.0, f64::max);
        let mut cost = Vec::with_capacity(moves.len() * f.na);
        for &(dx, dy, da, _) in &moves {
            for ia in 0..f.na {
                let a = f.node_conf(0, 0, ia);
                let mut b = a;
                b.m += Vector::new(dx as f64, dy as f64) * f.cell;
                b.theta += da as f64 * f.dtheta;
                cost.push(f.time(&a, &b) as f32);
            }
        }
        Builder {
            r,
            flags: Vec::new(),
            slack: Vec::new(),
            parent: Vec::new(),
            anchor: Vec::new(),
            rep_idx: Vec::new(),
            rep_mu: Vec::new(),
            any_angle: params.any_angle,
            max_segment: params.max_segment * f.cell,
            max_slots: params.max_nodes,
            cap: dmax,
            tolerance: params.edge_tolerance,
            reps: params.representatives,
            moves,
            cost,
            units: (0..f.na)
                .map(|ia| unit(f.theta0 + ia as f64 * f.dtheta) * f.half)
                .collect(),
            evals: std::cell::Cell::new(0),
            f,
            focus,
            hs: Vec::new(),
            key: Vec::new(),
            motions: Default::default(),
        }
    }

    /// `h` of slot `i` (see [`Builder::hs`]), computed once.
    #[inline]
    fn h(&mut self, i: usize) -> f64 {
        let h = self.hs[i];
        if !h.is_nan() {
            return f64::from(h);
        }
        let (m, u) = self.conf_u(i);
        let h = self.focus.as_ref().map_or(0.0, |f| f.time_from_start(m, u));
        self.hs[i] = h as f32;
        f64::from(h as f32)
    }

    /// The slot of node `(ix, iy, ia)`, allocating its block if need be.
    #[inline]
    fn slot_alloc(&mut self, ix: usize, iy: usize, ia: usize) -> usize {
        let key = self.f.block_key(ix, iy, ia);
        let mut b = self.f.table[key];
        if b == NONE {
            b = self.f.block_at.len() as u32;
            self.f.table[key] = b;
            self.f
                .block_at
                .push([(ix / BX) as u16, (iy / BY) as u16, (ia / BA) as u16]);
            let n = self.f.value.len() + BLOCK;
            self.f.value.resize(n, f32::INFINITY);
            self.f.rep.resize(n, [0; 3]);
            self.f.reach.resize(n, 0.0);
            self.flags.resize(n, 0);
            self.slack.resize(n, 0.0);
            self.parent.resize(n, SEED);
            self.anchor.resize(n, NONE);
            self.rep_idx.resize(n, NONE);
            if self.focus.is_some() {
                self.hs.resize(n, f32::NAN);
                self.key.resize(n, f32::INFINITY);
            }
        }
        b as usize * BLOCK + CtgField::offset(ix, iy, ia)
    }

    fn slack_of(&self, q: &Conf) -> f64 {
        self.slack_with(q.m, unit(q.theta) * self.f.half)
    }

    /// The slack of the configuration with midpoint `m` and half-ladder vector `u`.
    #[inline]
    fn slack_with(&self, m: Point, u: Vector) -> f64 {
        self.evals.set(self.evals.get() + 1);
        ladder_slack(&self.f.grid, m - u, m + u, self.r, self.cap)
    }

    /// Evaluates the node in slot `i` (validity, slack, representative) once.
    #[inline]
    fn touch(&mut self, i: usize) -> bool {
        let fl = self.flags[i];
        if fl & TOUCHED != 0 {
            return fl & VALID != 0;
        }
        self.evaluate(i)
    }

    fn evaluate(&mut self, i: usize) -> bool {
        self.f.stats.touched += 1;
        let (ix, iy, ia) = self.f.coords(i);
        let q = self.f.node_conf(ix, iy, ia);
        let s = self.slack_with(q.m, self.units[ia]);
        if s > 0.0 {
            self.flags[i] = TOUCHED | VALID;
            self.slack[i] = s as f32;
            return true;
        }
        // Every body point moves at most this far within the cell.
        let reach =
            self.f.cell * std::f64::consts::FRAC_1_SQRT_2 + self.f.half * self.f.dtheta / 2.0;
        if let Some((off, s)) = (self.reps && s > -reach)
            .then(|| self.representative(&q, s))
            .flatten()
        {
            self.flags[i] = TOUCHED | VALID | REP;
            self.slack[i] = s as f32;
            self.f.rep[i] = off;
            self.rep_idx[i] = self.rep_mu.len() as u32;
            self.rep_mu.push(self.f.conf_u(i));
            return true;
        }
        self.flags[i] = TOUCHED;
        false
    }

    /// Compass search for a configuration of larger slack in the cell of
    /// `q` (whose slack is `s0 <= 0`): steps of a quarter cell (and a
    /// quarter angle step) along each axis, halved when no step improves,
    /// at most [`REP_EVALS`] evaluations, stopping at a slack of a quarter cell.
    fn representative(&self, q: &Conf, s0: f64) -> Option<([i8; 3], f64)> {
        // Offsets in units of (cell, cell, dtheta), within [-0.5, 0.5].
        let mut best = [0.0f64; 3];
        let mut best_s = s0;
        let mut step = 0.25;
        let at = |o: &[f64; 3]| Conf {
            m: q.m + Vector::new(o[0], o[1]) * self.f.cell,
            theta: q.theta + o[2] * self.f.dtheta,
        };
        let mut evals = 0;
        let enough = 0.25 * self.f.cell;
        'search: while step >= 1.0 / 16.0 && best_s < enough {
            let mut improved = false;
            for axis in 0..3 {
                for sign in [1.0, -1.0] {
                    if evals >= REP_EVALS {
                        break 'search;
                    }
                    let mut o = best;
                    o[axis] = (o[axis] + sign * step).clamp(-0.5, 0.5);
                    if o == best {
                        continue;
                    }
                    evals += 1;
                    let s = self.slack_of(&at(&o));
                    if s > best_s {
                        best_s = s;
                        best = o;
                        improved = true;
                        break;
                    }
                }
            }
            if !improved {
                step /= 2.0;
            }
        }
        if best_s <= 0.0 {
            return None;
        }
        // Quantize, and re-test the quantized configuration.
        let off = best.map(|v| (v * 254.0).round().clamp(-127.0, 127.0) as i8);
        if off == [0; 3] {
            return None;
        }
        let qo = Conf {
            m: q.m + Vector::new(f64::from(off[0]), f64::from(off[1])) / 254.0 * self.f.cell,
            theta: q.theta + f64::from(off[2]) / 254.0 * self.f.dtheta,
        };
        let s = self.slack_of(&qo);
        (s > 0.0).then_some((off, s))
    }

    /// Whether the straight motion from `a` (slack `sa`) to `b` (slack `sb`)
    /// is free; `dmax` bounds every body point's displacement along it.
    /// `Some(margin)` if it is, with `margin >= 0` a lower bound on the
    /// clearance of every configuration of the motion (half of what the
    /// proving slacks exceed the displacement by, least over the pieces).
    fn motion_margin(
        &self,
        a: &Conf,
        sa: f64,
        b: &Conf,
        sb: f64,
        dmax: f64,
        depth: u32,
    ) -> Option<f64> {
        if sa + sb > dmax {
            return Some((sa + sb - dmax) / 2.0);
        }
        if dmax <= self.tolerance || depth == 0 {
            return (dmax <= self.tolerance).then_some(0.0);
        }
        let mid = Conf {
            m: nalgebra::center(&a.m, &b.m),
            theta: a.theta + angle_diff(a.theta, b.theta) / 2.0,
        };
        let sm = self.slack_of(&mid);
        if sm <= 0.0 {
            return None;
        }
        let left = self.motion_margin(a, sa, &mid, sm, dmax / 2.0, depth - 1)?;
        let right = self.motion_margin(&mid, sm, b, sb, dmax / 2.0, depth - 1)?;
        Some(left.min(right))
    }

    /// [`CtgField::conf_u`] of slot `i`, a representative's from `rep_mu`.
    #[inline]
    fn conf_u(&self, i: usize) -> (Point, Vector) {
        let r = self.rep_idx[i];
        if r == NONE {
            self.f.conf_u(i)
        } else {
            self.rep_mu[r as usize]
        }
    }

    /// The neighbour of slot `i` by move `k`, if inside the lattice
    /// (allocating its block).
    #[inline]
    fn neighbour(&mut self, i: usize, k: usize) -> Option<usize> {
        let (ix, iy, ia) = self.f.coords(i);
        let (dx, dy, da, _) = self.moves[k];
        let (jx, jy) = (ix as i64 + dx, iy as i64 + dy);
        if jx < 0 || jy < 0 || jx >= self.f.nx as i64 || jy >= self.f.ny as i64 {
            return None;
        }
        let ja = (ia as i64 + da).rem_euclid(self.f.na as i64) as usize;
        Some(self.slot_alloc(jx as usize, jy as usize, ja))
    }

    /// The time of the edge from slot `i` (angle bin `ia`) by move `k` to slot `j`.
    #[inline]
    fn edge_cost(&self, i: usize, ia: usize, k: usize, j: usize) -> f32 {
        if (self.flags[i] | self.flags[j]) & REP == 0 {
            self.cost[k * self.f.na + ia]
        } else {
            let (mi, ui) = self.conf_u(i);
            let (mj, uj) = self.conf_u(j);
            self.f.time_u(mi, ui, mj, uj) as f32
        }
    }

    /// Whether the edge between valid slots `i` and `j` (move `k` from `i`) is free.
    /// Whether the edge between valid slots `i` and `j` (move `k` from `i`)
    /// is free, with the margin of [`Self::motion_margin`].
    fn edge_margin(&mut self, i: usize, k: usize, j: usize) -> Option<f64> {
        let (si, sj) = (f64::from(self.slack[i]), f64::from(self.slack[j]));
        let plain = (self.flags[i] | self.flags[j]) & REP == 0;
        let d = if plain {
            self.moves[k].3
        } else {
            let (qi, qj) = (self.f.conf(i), self.f.conf(j));
            (qj.m - qi.m).norm() + self.f.half * angle_diff(qi.theta, qj.theta).abs()
        };
        if si + sj > d {
            return Some((si + sj - d) / 2.0);
        }
        self.f.stats.bisected += 1;
        let (qi, qj) = (self.f.conf(i), self.f.conf(j));
        self.motion_margin(&qi, si, &qj, sj, d, 8)
    }

    /// The time of the straight motion in `(m, theta)` from slot `g` to
    /// slot `t`: the sum of the chord times over pieces that turn at most
    /// one angle step (the lattice's own edges are one piece).
    fn path_time(&self, g: usize, t: usize) -> f32 {
        let plain = (self.flags[g] | self.flags[t]) & REP == 0;
        let (ga, ta) = (self.f.coords(g).2, self.f.coords(t).2);
        let (ma, ua) = self.conf_u(g);
        let (mb, ub) = self.conf_u(t);
        let chord = self.f.time_u(ma, ua, mb, ub);
        if plain {
            // Lattice angles: the pieces end at the angle table's entries.
            let na = self.f.na as i64;
            let mut da = (ta as i64 - ga as i64).rem_euclid(na);
            if da > na / 2 {
                da -= na;
            }
            let n = da.unsigned_abs() as usize;
            if n <= 1 {
                return chord as f32;
            }
            let step = da.signum();
            let mut total = 0.0;
            let (mut m, mut u) = (ma, ua);
            for k in 1..=n {
                let m2 = ma + (mb - ma) * (k as f64 / n as f64);
                let ia = (ga as i64 + step * k as i64).rem_euclid(na) as usize;
                let u2 = self.units[ia];
                total += self.f.time_u(m, u, m2, u2);
                (m, u) = (m2, u2);
            }
            return total as f32;
        }
        let (a, b) = (self.f.conf(g), self.f.conf(t));
        let dt = angle_diff(a.theta, b.theta);
        let n = ((dt.abs() / self.f.dtheta).ceil() as usize).max(1);
        if n == 1 {
            return chord as f32;
        }
        let (mut m, mut u) = (ma, ua);
        let mut total = 0.0;
        for k in 1..=n {
            let m2 = ma + (mb - ma) * (k as f64 / n as f64);
            let u2 = unit(a.theta + dt * (k as f64 / n as f64)) * self.f.half;
            total += self.f.time_u(m, u, m2, u2);
            (m, u) = (m2, u2);
        }
        total as f32
    }

    /// Whether the straight motion in `(m, theta)` between valid slots `g`
    /// and `t` is free (an any-angle segment), with the margin of
    /// [`Self::motion_margin`].
    fn segment_margin(&mut self, g: usize, t: usize) -> Option<f64> {
        let (qa, qb) = (self.f.conf(g), self.f.conf(t));
        let (sa, sb) = (f64::from(self.slack[g]), f64::from(self.slack[t]));
        let d = (qb.m - qa.m).norm() + self.f.half * angle_diff(qa.theta, qb.theta).abs();
        if sa + sb > d {
            return Some((sa + sb - d) / 2.0);
        }
        self.f.stats.bisected += 1;
        let depth = ((d / self.tolerance).log2().ceil().max(0.0) as u32 + 1).min(24);
        self.motion_margin(&qa, sa, &qb, sb, d, depth)
    }

    /// Dijkstra from the goal with lazy edge tests: a node's best edge is
    /// tested when the node is about to be settled; if it is blocked, the
    /// next best edge from a settled neighbour is tried, and so on (each
    /// edge is tested at most once). With a focus, first an A* towards the
    /// start estimates its value `C`, then the Dijkstra admits only values
    /// `g` with `g + h <= B = (1 + focus) C + margin` (see
    /// [`CtgParams::focus`]); if that does not settle the start, the whole
    /// Dijkstra. `false` if the build would allocate more than the allowed
    /// slots.
    fn run(&mut self, gm: Point, theta0: f64) -> bool {
        let Some(focus) = &self.focus else {
            return self.search(gm, theta0, Pass::Whole).is_some() && self.finish();
        };
        let (eps, margin) = (focus.eps, focus.margin);
        let Some(c) = self.search(gm, theta0, Pass::Estimate) else {
            return false;
        };
        self.f.stats.focus_estimate = c;
        if c.is_finite() {
            let bound = (1.0 + eps) * c + margin;
            self.restart();
            if self.search(gm, theta0, Pass::Band(bound)).is_none() {
                return false;
            }
            if self.start_settled() {
                self.f.stats.focus_bound = bound;
                if let Some(f) = &mut self.focus {
                    f.bound = bound;
                }
                return self.finish();
            }
        }
        // The start is not reached within the band (or at all): the whole
        // lattice, as without the focus.
        self.restart();
        self.focus = None;
        self.search(gm, theta0, Pass::Whole).is_some() && self.finish()
    }

    /// Forgets a search's values (not the nodes' evaluations, which do not
    /// depend on the order of the search) before the next one.
    fn restart(&mut self) {
        self.f.value.fill(f32::INFINITY);
        self.f.reach.fill(0.0);
        self.parent.fill(SEED);
        self.anchor.fill(NONE);
        self.key.fill(f32::INFINITY);
        for fl in &mut self.flags {
            *fl &= !DONE;
        }
    }

    /// The 8 lattice nodes around the focus's start (those
    /// [`CtgField::value_at`] interpolates there).
    fn start_nodes(&self) -> Vec<(usize, usize, usize)> {
        let Some(focus) = &self.focus else {
            return Vec::new();
        };
        let f = &*self.f;
        let (m, theta) = (focus.start.m, focus.start.theta);
        let fx = ((m.x - f.origin.x) / f.cell).clamp(0.0, (f.nx - 1) as f64);
        let fy = ((m.y - f.origin.y) / f.cell).clamp(0.0, (f.ny - 1) as f64);
        let fa = (angle_diff(f.theta0, theta) / f.dtheta).rem_euclid(f.na as f64);
        let x0 = (fx.floor() as usize).min(f.nx.saturating_sub(2));
        let y0 = (fy.floor() as usize).min(f.ny.saturating_sub(2));
        let a0 = (fa.floor() as usize) % f.na;
        (0..8usize)
            .map(|d| {
                let (dx, dy, da) = (d & 1, (d >> 1) & 1, d >> 2);
                (
                    (x0 + dx).min(f.nx - 1),
                    (y0 + dy).min(f.ny - 1),
                    (a0 + da) % f.na,
                )
            })
            .collect()
    }

    /// Whether one of the start's nodes is settled.
    fn start_settled(&self) -> bool {
        self.start_nodes().iter().any(|&(x, y, a)| {
            self.f
                .slot(x, y, a)
                .is_some_and(|i| self.flags[i] & DONE != 0)
        })
    }

    /// The test of the motion from slot `from` to slot `to` (an any-angle
    /// segment or a lattice edge), by `test`; with a focus remembered, so
    /// that a later search of the build reuses it (the same answer: it
    /// depends on the two nodes only).
    #[inline]
    fn tested(
        &mut self,
        from: usize,
        to: usize,
        segment: bool,
        test: impl FnOnce(&mut Self) -> Option<f64>,
    ) -> Option<f64> {
        if self.focus.is_none() {
            return test(self);
        }
        let key = (from as u32, to as u32, segment);
        if let Some(&m) = self.motions.get(&key) {
            return m;
        }
        let m = test(self);
        self.motions.insert(key, m);
        m
    }

    /// Whether the band admits value `g` at slot `j` (always, but in a band).
    #[inline]
    fn admits(&mut self, pass: Pass, g: f32, j: usize) -> bool {
        match pass {
            Pass::Band(bound) => f64::from(g) + self.h(j) <= bound,
            _ => true,
        }
    }

    /// Queues slot `j` at value `g`: keyed by `g`, or by `g + h` (at least
    /// the last popped key) towards the start.
    #[inline]
    fn push(&mut self, heap: &mut RadixHeap, pass: Pass, g: f32, j: usize) {
        if pass == Pass::Estimate {
            let k = ((f64::from(g) + self.h(j)) as f32).max(f32::from_bits(heap.last));
            self.key[j] = k;
            heap.push(k, j);
        } else {
            heap.push(g, j);
        }
    }

    /// The end of a build: the values of the nodes never settled (infinite;
    /// with a focus, a valid node's value outside the band), the anchors
    /// and the statistics. `true`.
    fn finish(&mut self) -> bool {
        let focus = self.focus.take();
        for i in 0..self.flags.len() {
            let fl = self.flags[i];
            if fl & DONE != 0 {
                continue;
            }
            self.f.value[i] = match &focus {
                Some(fc) if fl & VALID != 0 => {
                    let (m, u) = self.conf_u(i);
                    self.f.reach[i] = -1.0;
                    fc.outside(m, u) as f32
                }
                _ => f32::INFINITY,
            };
        }
        self.f.focus = focus.map(std::sync::Arc::new);
        self.f.anchor = std::mem::take(&mut self.anchor);
        self.f.stats.slack_evals = self.evals.get();
        true
    }

    /// One search of the build (see [`Pass`]); `None` if the build would
    /// allocate more than the allowed slots. `Some(0)` after a whole or
    /// band search; towards the start, the start's estimate (infinite if
    /// the start's nodes are not reached).
    fn search(&mut self, gm: Point, theta0: f64, pass: Pass) -> Option<f64> {
        let gx = (((gm.x - self.f.origin.x) / self.f.cell).round() as usize).min(self.f.nx - 1);
        let gy = (((gm.y - self.f.origin.y) / self.f.cell).round() as usize).min(self.f.ny - 1);
        let goal = self.slot_alloc(gx, gy, 0);
        let goal_conf = Conf {
            m: gm,
            theta: theta0,
        };
        let mut heap = RadixHeap::new();
        // The moves known to be blocked, per slot (rare: a map).
        let mut blocked: std::collections::HashMap<usize, [u128; 2]> = Default::default();
        let mut seeds = Vec::new();
        if self.touch(goal) {
            seeds.push(goal);
        } else {
            // The goal's own node collides: seed its free neighbours at
            // their time to the goal.
            for k in 0..self.moves.len() {
                if let Some(j) = self.neighbour(goal, k) {
                    if !self.touch(j) {
                        continue;
                    }
                    seeds.push(j);
                }
            }
        }
        for &j in &seeds {
            let c = self.f.time(&goal_conf, &self.f.conf(j)) as f32;
            if c < self.f.value[j] && self.admits(pass, c, j) {
                self.f.value[j] = c;
                self.push(&mut heap, pass, c, j);
            }
        }
        let start_nodes = if pass == Pass::Estimate {
            self.start_nodes()
        } else {
            Vec::new()
        };
        let mut reached = 0usize;
        let mut reps = 0usize;
        let nm = self.moves.len();
        // The reverse of move k (the move from the neighbour back).
        let reverse: Vec<usize> = (0..nm)
            .map(|k| {
                let (dx, dy, da, _) = self.moves[k];
                (0..nm)
                    .find(|&r| {
                        let m = self.moves[r];
                        (m.0, m.1, m.2) == (-dx, -dy, -da)
                    })
                    .expect("the moves are symmetric")
            })
            .collect();
        let (nx, ny, na) = (self.f.nx as i64, self.f.ny as i64, self.f.na as i64);
        while let Some((key, j)) = heap.pop() {
            // A stale entry: a better one was pushed since, or the node's
            // value was raised when its parent's edge proved blocked (then
            // its new entry comes later).
            let stale = if pass == Pass::Estimate {
                key != self.key[j]
            } else {
                key != self.f.value[j]
            };
            if self.flags[j] & DONE != 0 || stale {
                continue;
            }
            let v = self.f.value[j];
            let pk = self.parent[j];
            if pk == SEED {
                self.f.reach[j] = self.slack[j];
            } else {
                let margin = if pk == SHORTCUT {
                    // An any-angle segment from the anchor reached j.
                    let g = self.anchor[j] as usize;
                    self.tested(g, j, true, |b| b.segment_margin(g, j))
                } else {
                    // The edge from the parent i by move pk reached j.
                    let k = usize::from(pk);
                    let i = self
                        .neighbour(j, reverse[k])
                        .expect("the parent is a neighbour");
                    self.tested(i, j, false, |b| b.edge_margin(i, k, j))
                };
                if let Some(m) = margin {
                    self.f.reach[j] = m as f32;
                } else {
                    let mask = blocked.entry(j).or_insert([0; 2]);
                    if pk != SHORTCUT {
                        let k = usize::from(pk);
                        mask[k / 128] |= 1u128 << (k % 128);
                    }
                    let mask = *mask;
                    // The best other edge from a settled neighbour.
                    let mut best = (f32::INFINITY, SEED);
                    let mut best_slot = NONE;
                    for (r, &kk) in reverse.iter().enumerate() {
                        if mask[kk / 128] & (1u128 << (kk % 128)) != 0 {
                            continue;
                        }
                        let Some(i2) = self.neighbour(j, r) else {
                            continue;
                        };
                        if self.flags[i2] & DONE == 0 {
                            continue;
                        }
                        let ia2 = self.f.coords(i2).2;
                        let c = self.f.value[i2] + self.edge_cost(i2, ia2, kk, j);
                        if c < best.0 {
                            best = (c, kk as u8);
                            best_slot = i2 as u32;
                        }
                    }
                    // Popped values never decrease (the radix heap's order).
                    let best = (
                        if best.0.is_finite() {
                            best.0.max(v)
                        } else {
                            best.0
                        },
                        best.1,
                    );
                    self.f.value[j] = best.0;
                    self.parent[j] = best.1;
                    self.anchor[j] = best_slot;
                    if best.0.is_finite() && self.admits(pass, best.0, j) {
                        self.push(&mut heap, pass, best.0, j);
                    }
                    continue;
                }
            }
            self.flags[j] |= DONE;
            reached += 1;
            if self.flags[j] & REP != 0 {
                reps += 1;
            }
            let (ix, iy, ia) = self.f.coords(j);
            if start_nodes.contains(&(ix, iy, ia)) {
                let start = self.focus.as_ref().expect("towards the start").start;
                self.f.stats.estimate_settled = reached;
                return Some(f64::from(v) + self.f.time(&self.f.conf(j), &start));
            }
            let (ix, iy, ia) = (ix as i64, iy as i64, ia as i64);
            // Lazy Theta*: the anchor a successor may take instead of j.
            let theta_anchor = (self.any_angle && self.anchor[j] != NONE).then(|| {
                let g = self.anchor[j] as usize;
                let (m, u) = self.conf_u(g);
                let plain = self.flags[g] & REP == 0;
                (g, m, u, self.f.value[g], self.f.coords(g).2 as i64, plain)
            });
            for k in 0..nm {
                let (dx, dy, da, _) = self.moves[k];
                let (tx, ty) = (ix + dx, iy + dy);
                if tx < 0 || ty < 0 || tx >= nx || ty >= ny {
                    continue;
                }
                let mut ta = ia + da;
                if ta < 0 {
                    ta += na;
                } else if ta >= na {
                    ta -= na;
                }
                let t = self.slot_alloc(tx as usize, ty as usize, ta as usize);
                if self.flags[t] & DONE != 0 || !self.touch(t) {
                    continue;
                }
                let mut nv = v + self.edge_cost(j, ia as usize, k, t);
                let (mut pk, mut anchor) = (k as u8, j as u32);
                if let Some((g, ma, ua, vg, ga, g_plain)) = theta_anchor {
                    // The segment from j's own parent, tested when t is
                    // settled. The chord time is a lower bound of its time.
                    let t_plain = self.flags[t] & REP == 0;
                    let (mb, ub) = if t_plain {
                        (
                            Point::new(
                                self.f.origin.x + tx as f64 * self.f.cell,
                                self.f.origin.y + ty as f64 * self.f.cell,
                            ),
                            self.units[ta as usize],
                        )
                    } else {
                        self.conf_u(t)
                    };
                    let chord_time = self.f.time_u(ma, ua, mb, ub);
                    let chord = vg + chord_time as f32;
                    if chord < nv
                        && chord < self.f.value[t]
                        && (mb - ma).norm() + (ub - ua).norm() <= self.max_segment
                    {
                        // Within one angle step between lattice angles the
                        // segment is one piece: its time is the chord's
                        // (what `path_time` returns then, computed here).
                        let mut dan = (ta - ga).rem_euclid(na);
                        if dan > na / 2 {
                            dan -= na;
                        }
                        let time = if g_plain && t_plain && dan.abs() <= 1 {
                            chord_time as f32
                        } else {
                            self.path_time(g, t)
                        };
                        let c = (self.f.value[g] + time).max(v);
                        if c < nv {
                            (nv, pk, anchor) = (c, SHORTCUT, g as u32);
                        }
                    }
                }
                if nv < self.f.value[t] && self.admits(pass, nv, t) {
                    self.f.value[t] = nv;
                    self.parent[t] = pk;
                    self.anchor[t] = anchor;
                    self.push(&mut heap, pass, nv, t);
                }
            }
            if self.f.value.len() > self.max_slots {
                return None;
            }
        }
        if pass == Pass::Estimate {
            self.f.stats.estimate_settled = reached;
            return Some(f64::INFINITY);
        }
        self.f.stats.reached = reached;
        self.f.stats.representatives = reps;
        Some(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::world::{Bounds, Obstacle};

    /// A hall of 1000 x 600 split by a wall at x = 500 with a door 120
    /// wide, a side room walled off in the north-west (its door facing
    /// east), and the start and goal in the west and east halves.
    fn hall() -> (World, PairState, PairState) {
        let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
            Obstacle::rectangle(Point::new(x0, y0), Point::new(x1, y1)).unwrap()
        };
        let mut w = World::with_obstacles(vec![
            rect(490.0, 0.0, 510.0, 240.0),
            rect(490.0, 360.0, 510.0, 600.0),
            rect(0.0, 420.0, 300.0, 430.0),
            rect(290.0, 430.0, 300.0, 500.0),
        ]);
        w.bounds = Some(Bounds::new(Point::new(0.0, 0.0), Point::new(1000.0, 600.0)).unwrap());
        let at = |x: f64, y: f64| PairState::new(Point::new(x - 30.0, y), Point::new(x + 30.0, y));
        (w, at(150.0, 250.0), at(850.0, 300.0))
    }

    /// Parameters under which the hall is a large workspace (and its
    /// lattice coarse, cell 10, for time), so the focus applies.
    fn large() -> CtgParams {
        CtgParams {
            target_nodes: 2000.0,
            focus_area: 1e5,
            focus: 0.02,
            ..CtgParams::default()
        }
    }

    fn pair() -> Pair {
        Pair {
            ladder_length: 60.0,
            ..Pair::default()
        }
    }

    /// The value of the node at `(x, y, a)` in `f`, if stored.
    fn value_of(f: &CtgField, (x, y, a): (usize, usize, usize)) -> Option<f32> {
        f.slot(x, y, a).map(|i| f.value[i])
    }

    /// `WorkspaceField::build_many` (one rasterization per rectangle and
    /// radius, the fields side by side) gives each field its own
    /// constructor's estimates, bit for bit, on one thread and on two; and
    /// a build with the focus's fields made beside the clearance grid
    /// gives the same field on one thread and on two.
    #[test]
    fn shared_rasterizations_and_parallel_builds_change_no_value() {
        let (w, start, goal) = hall();
        let pool = |n: usize| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .build()
                .unwrap()
        };
        let region = [start.pos[0], start.pos[1]];
        let specs = [
            (goal.pos[0], 10.0),
            (goal.pos[1], 10.0),
            (start.pos[0], 4.0),
            (Point::new(600.0, 100.0), 0.0),
        ];
        let probes: Vec<Point> = (0..40)
            .flat_map(|i| {
                (0..24).map(move |j| Point::new(12.5 + 25.0 * i as f64, 12.5 + 25.0 * j as f64))
            })
            .collect();
        for knight in [false, true] {
            let alone: Vec<Vec<u64>> = specs
                .iter()
                .map(|&(g, r)| {
                    let f = if knight {
                        WorkspaceField::new_knight(&w, g, r, 5.0, &region, 80.0)
                    } else {
                        WorkspaceField::new(&w, g, r, 5.0, &region, 80.0)
                    };
                    probes.iter().map(|&p| f.estimate(p).to_bits()).collect()
                })
                .collect();
            for n in [1, 2] {
                let many = pool(n)
                    .install(|| WorkspaceField::build_many(&w, &specs, 5.0, &region, 80.0, knight));
                let got: Vec<Vec<u64>> = many
                    .iter()
                    .map(|f| probes.iter().map(|&p| f.estimate(p).to_bits()).collect())
                    .collect();
                assert_eq!(got, alone, "knight {knight}, {n} threads");
            }
        }
        let build = |n: usize| {
            pool(n).install(|| CtgField::new(&pair(), &w, &goal, Some(&start), &large()))
        };
        let (one, two) = (build(1), build(2));
        assert!(one.focus.is_some());
        assert_eq!(one.value, two.value);
        assert_eq!(
            one.estimate(&start).to_bits(),
            two.estimate(&start).to_bits()
        );
    }

    #[test]
    fn a_focused_build_settles_the_whole_builds_values() {
        let (w, start, goal) = hall();
        let focused = CtgField::new(&pair(), &w, &goal, Some(&start), &large());
        let whole = CtgField::new(
            &pair(),
            &w,
            &goal,
            Some(&start),
            &CtgParams {
                focus: f64::INFINITY,
                ..large()
            },
        );
        assert!(whole.focus.is_none());
        let focus = focused.focus.as_ref().expect("focused");
        assert_eq!(focused.cell, whole.cell);
        let (fs, ws) = (focused.stats(), whole.stats());
        assert!(
            fs.reached * 2 < ws.reached,
            "{} of {}",
            fs.reached,
            ws.reached
        );
        assert!(fs.focus_bound > fs.focus_estimate && fs.estimate_settled > 0);
        // The start's value, bit for bit.
        assert_eq!(focused.estimate(&start), whole.estimate(&start));
        let (mut same, mut settled) = (0, 0);
        for i in 0..focused.value.len() {
            let v = focused.value[i];
            if !v.is_finite() || focused.reach[i] < 0.0 {
                continue;
            }
            settled += 1;
            let w = value_of(&whole, focused.coords(i)).expect("reached in the whole build");
            if w == v {
                same += 1;
                continue;
            }
            // Only near the band's edge, where a route of the whole build
            // (its any-angle segments reach 16 cells) may leave the band.
            let (m, u) = focused.conf_u(i);
            let f = f64::from(v) + focus.time_from_start(m, u);
            assert!(f > fs.focus_bound - focus.margin, "{v} against {w}, {f}");
            assert!((v - w).abs() <= 1e-2 * w, "{v} against {w}");
        }
        assert_eq!(settled, fs.reached);
        assert!(same as f64 >= 0.95 * settled as f64, "{same} of {settled}");
    }

    #[test]
    fn outside_the_band_values_are_lower_bounds_and_unattractive() {
        let (w, start, goal) = hall();
        let p = large();
        let focused = CtgField::new(&pair(), &w, &goal, Some(&start), &p);
        let whole = CtgField::new(
            &pair(),
            &w,
            &goal,
            Some(&start),
            &CtgParams {
                focus: f64::INFINITY,
                ..p
            },
        );
        let focus = focused.focus.as_ref().expect("focused");
        let bound = focused.stats().focus_bound;
        // The lower bound from the start is consistent up to about a cell
        // of its grid (the bound's cells are read one at a time).
        let slack = (p.focus_cell * std::f64::consts::SQRT_2) as f32;
        let mut outside = 0;
        for i in 0..focused.value.len() {
            if focused.reach[i] >= 0.0 || !focused.value[i].is_finite() {
                continue;
            }
            outside += 1;
            let v = focused.value[i];
            let (m, u) = focused.conf_u(i);
            // A route through it looks no shorter than the band's bound.
            assert!(f64::from(v) + focus.time_from_start(m, u) >= bound - 1e-3);
            if let Some(w) = value_of(&whole, focused.coords(i)).filter(|w| w.is_finite()) {
                assert!(v <= w + slack, "{v} above the whole build's {w}");
            }
        }
        assert!(outside > 100, "{outside}");
        // Far from every node of the band (the side room) the field still
        // has a value: the band's bound less the bound from the start.
        let far = PairState::new(Point::new(60.0, 560.0), Point::new(120.0, 560.0));
        let h = focused.estimate(&far);
        assert!(h.is_finite() && h >= focused.estimate(&start), "{h}");
        assert!(focused.estimate_along(&far).is_finite());
    }

    /// The focus's bound never exceeds the lattice's time from the start:
    /// the whole field *towards the start* (the motions reversed) is the
    /// lattice time from the start, at least the true time.
    #[test]
    fn the_focus_bound_is_below_the_lattice_time_from_the_start() {
        let (w, start, goal) = hall();
        let p = large();
        let focused = CtgField::new(&pair(), &w, &goal, Some(&start), &p);
        let focus = focused.focus.as_ref().expect("focused");
        let back = CtgField::new(
            &pair(),
            &w,
            &start,
            None,
            &CtgParams {
                focus: f64::INFINITY,
                ..p
            },
        );
        let mut checked = 0;
        for i in 0..back.value.len() {
            let v = back.value[i];
            if !v.is_finite() {
                continue;
            }
            let (m, u) = back.conf_u(i);
            let h = focus.time_from_start(m, u);
            assert!(h <= f64::from(v) + 1e-3, "{h} above {v}");
            checked += 1;
        }
        assert!(checked > 10_000, "{checked}");
    }
}

#[cfg(test)]
mod read_tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// [`CtgField::along_best`] as it was written before its candidates
    /// were pruned before the square roots (the field's reading to compare
    /// with, bit for bit).
    #[allow(clippy::all)]
    fn along_best_reference(f: &CtgField, s: &PairState) -> Option<(f64, usize)> {
        let m = nalgebra::center(&s.pos[0], &s.pos[1]);
        let ab = s.pos[1] - s.pos[0];
        let theta = ab.y.atan2(ab.x);
        let fx = ((m.x - f.origin.x) / f.cell).clamp(0.0, (f.nx - 1) as f64);
        let fy = ((m.y - f.origin.y) / f.cell).clamp(0.0, (f.ny - 1) as f64);
        let fa = (angle_diff(f.theta0, theta) / f.dtheta).rem_euclid(f.na as f64);
        let (x0, y0, a0) = (fx.floor() as i64, fy.floor() as i64, fa.floor() as i64);
        let uq = Vector::new(theta.cos(), theta.sin()) * f.half;
        // Candidates: the anchors of the reached nodes around s (a node is
        // a candidate itself only without an anchor: otherwise its anchor
        // is at least as good, by the triangle inequality of the times).
        // The straight motion from s to an anchor is not tested: next to an
        // obstacle it may cut the corner, which makes a depression at
        // contact (docs/search.md, rand-113).
        let mut cands = [0u32; 64];
        for (lo, hi) in [(0, 1), (-1, 2)] {
            let mut n = 0;
            f.for_each_near(x0, y0, a0, lo, hi, |i| {
                if !f.value[i].is_finite() {
                    return;
                }
                let c = match f.anchor.get(i) {
                    Some(&a) if a != NONE => a,
                    _ => i as u32,
                };
                if !cands[..n].contains(&c) {
                    cands[n] = c;
                    n += 1;
                }
            });
            if n == 0 {
                continue;
            }
            let mut best = (f64::INFINITY, cands[0] as usize);
            for &c in &cands[..n] {
                let c = c as usize;
                let (cx, cy, ca) = f.coords(c);
                let o = f.rep[c];
                let mut mt = Point::new(
                    f.origin.x + cx as f64 * f.cell,
                    f.origin.y + cy as f64 * f.cell,
                );
                let ut = if o == [0; 3] {
                    f.units[ca]
                } else {
                    mt.x += f64::from(o[0]) / 254.0 * f.cell;
                    mt.y += f64::from(o[1]) / 254.0 * f.cell;
                    let t = f.theta0 + (ca as f64 + f64::from(o[2]) / 254.0) * f.dtheta;
                    unit(t) * f.half
                };
                let v = f64::from(f.value[c]);
                let chord = v + f.chord_time(s, mt, ut);
                if chord >= best.0 {
                    continue;
                }
                // The turn to it in angle steps decides the pieces.
                let na = f.na as f64;
                let mut steps = (ca as f64 + f64::from(o[2]) / 254.0 - fa).rem_euclid(na);
                if steps > na / 2.0 {
                    steps -= na;
                }
                let t = if steps.abs() <= 4.0 {
                    chord
                } else {
                    v + f.time_pieces(s, m, uq, mt, ut, steps * f.dtheta)
                };
                if t < best.0 {
                    best = (t, c);
                }
            }
            return Some(best);
        }
        None
    }

    #[test]
    fn remainders_equal_rem_euclid() {
        let n = 72.0;
        let tau = std::f64::consts::TAU;
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        let mut xs = vec![
            0.0,
            -0.0,
            n,
            -n,
            2.0 * n,
            -2.0 * n,
            f64::EPSILON,
            -1e-300,
            -1e-17,
        ];
        xs.extend([
            n - 1e-13,
            -n + 1e-13,
            n + 1e-13,
            -n - 1e-13,
            tau,
            -tau,
            f64::NAN,
        ]);
        xs.extend((0..10_000).map(|_| rng.random_range(-3.0 * n..3.0 * n)));
        for &x in &xs {
            for m in [n, tau] {
                assert_eq!(
                    rem_euclid_near(x, m).to_bits(),
                    x.rem_euclid(m).to_bits(),
                    "{x} {m}"
                );
            }
        }
        for a in 0..=9 {
            for d in -12..=12 {
                assert_eq!(wrap_index(a, d, 4), (a + d).rem_euclid(4) as usize);
            }
        }
    }

    #[test]
    fn along_best_equals_the_reference() {
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        let mut pieces = 0;
        // One cache for both fields: the second reads it filled by the
        // first (which it must not use).
        let mut cache = AlongCache::default();
        for name in ["fig8", "den312d-room"] {
            let inst = crate::scenario::file::named(name).unwrap().instance;
            let p = CtgParams::default();
            let f = CtgField::new(&inst.pair, &inst.world, &inst.goal, Some(&inst.start), &p);
            let (lo, hi) = (
                f.origin,
                f.origin + Vector::new(f.nx as f64, f.ny as f64) * f.cell,
            );
            for _ in 0..20_000 {
                let m = Point::new(rng.random_range(lo.x..hi.x), rng.random_range(lo.y..hi.y));
                let t = rng.random_range(-4.0..4.0);
                let d = f.half * rng.random_range(1.8..2.2);
                let u = Vector::new(f64::cos(t), f64::sin(t)) * (d / 2.0);
                let s = PairState::new(m - u, m + u);
                let (a, b) = (f.along_best(&s), along_best_reference(&f, &s));
                assert_eq!(
                    a.map(|x| (x.0.to_bits(), x.1)),
                    b.map(|x| (x.0.to_bits(), x.1))
                );
                // Through the cache of cells: the state, then states near
                // it (mostly in the same cells, read from the cache; the
                // random states between them replace its entries).
                for k in 0..4 {
                    let j = Vector::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
                    let s2 = if k == 0 {
                        s
                    } else {
                        PairState::new(s.pos[0] + j, s.pos[1] + j * 0.5)
                    };
                    let c = f.along_best_in(&s2, Some(&mut cache));
                    let r = along_best_reference(&f, &s2);
                    assert_eq!(
                        c.map(|x| (x.0.to_bits(), x.1)),
                        r.map(|x| (x.0.to_bits(), x.1))
                    );
                }
                if let Some((_, c)) = a {
                    let fa = (angle_diff(f.theta0, t) / f.dtheta).rem_euclid(f.na as f64);
                    let (_, _, ca) = f.coords(c);
                    let steps = (ca as f64 - fa).rem_euclid(f.na as f64);
                    pieces += usize::from(steps > 4.5 && steps < f.na as f64 - 4.5);
                }
            }
        }
        // Long turns (read in pieces) are among the cases compared.
        assert!(pieces > 100, "{pieces}");
    }
}
