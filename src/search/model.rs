//! The action-discretized state model of the ladder pair (implements
//! [`planners::Domain`]).
//!
//! - **State**: the pair of robot centres ([`PairState`], continuous).
//! - **Action**: a pair of velocities `[v_A, v_B]`, one unit of time long,
//!   drawn from a discretized set of *leader-follower primitives* built
//!   around the current state (see [`ActionParams`]).
//! - **Transition**: the simulator's own kinematics ([`step_robot`], with the
//!   same goal landing rule), so a plan is exactly what the simulator does
//!   with the same velocities.
//! - **Validity**: no robot exceeds its (believed) speed, the offset stays
//!   within the radius less [`ModelParams::offset_margin`], and nothing
//!   collides along the step ([`World::check_step`]).
//! - **Cost**: one unit of time per step. **Goal**: both robots within
//!   [`ModelParams::finish_tolerance`] of their goals.
//! - **Key**: the state quantized to the cell size and angle resolution of
//!   [`KeyParams`], for the planners' tables.

use crate::model::{Pair, PairState, Point, Vector};
use crate::policy::clamp_length;
use crate::sim::step_robot;
use crate::world::World;
use planners::{Domain, Successor};
use serde::{Deserialize, Serialize};
use smallvec::SmallVec;

/// The discretized action set.
///
/// Every action has a *leader* (A or B) and a *follower*. The leader moves
/// with its maximum speed times a speed fraction in a heading given relative
/// to the direction to its own goal (so that "straight to the goal" is
/// always one of the actions, whatever the discretization). The follower
/// aims at the point at distance l from the leader's new position, along
/// the ladder's current direction turned by a turn level times the largest
/// turn it can make in one step (its speed over l), and moves there as far
/// as its speed allows. So the primitives translate the ladder, rotate it
/// about either robot, and restore its length, in the ladder's frame. Two
/// further actions send both robots straight to their goals, at full speed
/// and at half speed. (Standing still is never useful in a model whose cost
/// is time, and a self-loop is not a successor.)
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActionParams {
    /// Headings of the leader relative to the direction to its goal, degrees
    /// (default: `[0, 45, -45, 90, -90, 135, -135, 180]`).
    pub headings_deg: Vec<f64>,
    /// Fractions of the leader's maximum speed (default: `[1.0]`).
    pub speed_fractions: Vec<f64>,
    /// Turn levels of the follower, as fractions of its largest turn per step
    /// (default: `[0, 1, -1, 0.5, -0.5]`).
    pub turn_levels: Vec<f64>,
    /// Also offer pivots: the leader stands still while the follower turns
    /// the ladder about it, at every non-zero turn level (default: `true`).
    pub pivots: bool,
    /// Also offer the cost-to-go field's descent velocities when the model
    /// has a field ([`LadderModel::guide`], see
    /// [`super::ctg::CtgField::descent_actions`]): the leader-follower
    /// primitives offer headings relative to the leader's goal direction
    /// only, so a rigid motion along an arbitrary direction is otherwise
    /// missing (default: `true`).
    #[serde(default = "yes")]
    pub descent: bool,
    /// Also offer the field's pursuit velocities (see
    /// [`super::ctg::CtgField::pursuit_actions`]) when the model has a
    /// field (default: `false`).
    #[serde(default)]
    pub pursuit: bool,
    /// Also offer the field's tracking velocities (see
    /// [`super::ctg::CtgField::track_actions`]) when the model has a field
    /// (default: `false`).
    #[serde(default)]
    pub track: bool,
}

fn yes() -> bool {
    true
}

impl Default for ActionParams {
    fn default() -> Self {
        ActionParams {
            headings_deg: vec![0.0, 45.0, -45.0, 90.0, -90.0, 135.0, -135.0, 180.0],
            speed_fractions: vec![1.0],
            turn_levels: vec![0.0, 1.0, -1.0, 0.5, -0.5],
            pivots: true,
            descent: true,
            pursuit: false,
            track: false,
        }
    }
}

impl ActionParams {
    /// The number of actions per state: `2 * headings * speeds * turns + 2`,
    /// plus `2 * (non-zero turns)` with pivots (plus the field's 3 descent
    /// velocities when the model has a field).
    ///
    /// ```
    /// assert_eq!(ladder::search::ActionParams::default().len(), 90);
    /// ```
    pub fn len(&self) -> usize {
        let pivots = if self.pivots {
            2 * self.turn_levels.iter().filter(|t| **t != 0.0).count()
        } else {
            0
        };
        2 * self.headings_deg.len() * self.speed_fractions.len() * self.turn_levels.len()
            + 2
            + pivots
    }

    /// Whether the set is empty (it never is: the two joint actions are always there).
    pub fn is_empty(&self) -> bool {
        false
    }
}

/// How states are quantized into table keys.
///
/// The resolution must be finer than the smallest move of the pair: a
/// successor whose key equals its parent's is a duplicate and is dropped,
/// so a key coarser than a step would hide real progress (and a planner
/// would conclude that nothing is reachable). Lengths are therefore given
/// as fractions of the slower robot's maximum speed (its largest step).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct KeyParams {
    /// Cell size of the ladder midpoint, as a fraction of the slower robot's speed (default: `0.25`).
    pub cell: f64,
    /// Resolution of the ladder's direction, degrees (default: `0.5`).
    pub angle_deg: f64,
    /// Resolution of the robots' distance D, as a fraction of the slower robot's speed (default: `0.25`).
    pub stretch: f64,
}

impl Default for KeyParams {
    fn default() -> Self {
        KeyParams {
            cell: 0.25,
            angle_deg: 0.5,
            stretch: 0.25,
        }
    }
}

/// A quantized state: midpoint cell, direction bin, distance bin, and
/// whether the state is a goal (so that quantization never merges a goal
/// state with a nearby non-goal state: the goal is smaller than a cell).
pub type StateKey = (i64, i64, i64, i64, bool);

/// Parameters of the model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ModelParams {
    /// The action set.
    pub actions: ActionParams,
    /// Successors must keep the offset at most the radius minus this margin (default: `1.0`).
    pub offset_margin: f64,
    /// Both robots within this distance of their goals is the goal (default: `0.1`, as the simulator).
    pub finish_tolerance: f64,
    /// Quantization of keys.
    pub key: KeyParams,
    /// Whether successors that the clearance grid proves free skip the
    /// exact swept test (see [`LadderModel::clearance`]); the successors are
    /// the same either way, only faster (default: `true`).
    #[serde(default = "yes")]
    pub fast_accept: bool,
}

impl Default for ModelParams {
    fn default() -> Self {
        ModelParams {
            actions: ActionParams::default(),
            offset_margin: 1.0,
            finish_tolerance: 0.1,
            key: KeyParams::default(),
            fast_accept: true,
        }
    }
}

/// One robot's (or a central planner's) model of the pair.
///
/// The speeds in `pair` are the planner's *beliefs*: a robot that does not
/// know its partner's speed puts its estimate there.
#[derive(Debug, Clone)]
pub struct LadderModel {
    /// The robots (with believed speeds) and the ladder.
    pub pair: Pair,
    /// The workspace.
    pub world: World,
    /// The goal configuration.
    pub goal: PairState,
    /// Model parameters.
    pub params: ModelParams,
    /// The cost-to-go field whose descent velocities are offered as actions
    /// (with [`ActionParams::descent`]); `None` offers none.
    pub guide: Option<std::sync::Arc<super::ctg::CtgField>>,
    /// A clearance grid of the world: successors it proves free skip the
    /// exact swept test ([`super::clearance::StepCertificate`]; the same
    /// successors, faster); `None` tests every successor exactly, and so
    /// does a grid that no longer describes [`LadderModel::world`] (built
    /// before an obstacle was added or edited:
    /// [`super::clearance::ClearanceGrid::describes`]).
    pub clearance: Option<std::sync::Arc<super::clearance::ClearanceGrid>>,
    /// The successor lists of the states expanded lately
    /// ([`SuccessorMemo`]; `SuccessorMemo::default()`, empty, in a new
    /// model).
    pub memo: SuccessorMemo,
}

/// The number of entries of a [`SuccessorMemo`] (a power of two).
const SUCCESSOR_SLOTS: usize = 1024;

/// The bits of an empty slot (a NaN no robot centre has).
const EMPTY: [u64; 4] = [u64::MAX; 4];

/// A direct-mapped memo of [`LadderModel`]'s successor lists by the exact
/// bits of the state (robot centres), of one model.
///
/// A robot's search at one move starts one step down the path of its
/// search at the last move, so most of the states it expands were
/// expanded a move earlier: generating a state's 90 actions, stepping and
/// testing each costs far more than copying the list. The list is a
/// function of the state and of the model's fields, so a hit returns
/// exactly the list the generation would; every entry is dropped when a
/// field changes (the signature, checked at every expansion): the pair,
/// the goal, the parameters and the world's bounds and check parameters
/// by value, the guide and the clearance grid as the same parts (held, so
/// that no other part can take the address of one compared), and the
/// obstacles by their list's [`crate::world::Obstacles::stamp`].
///
/// Why the stamp: the model's fields and the world's are public, so the
/// memo cannot see a write when it happens; it compares at the next
/// expansion. Comparing the obstacles themselves at every expansion costs
/// as much as the memo saves on maps of thousands of them, and the
/// address and length of the list miss an obstacle replaced in place
/// (`world.obstacles[i] = ...`). The list's fields are private and each of
/// its `&mut` paths (push, extend, an obstacle by index) takes a stamp no
/// list has had, as does every new list, so an equal stamp means the same
/// obstacles: an edit in place, a world replaced or appended to all drop
/// the memo by themselves. At most 1,024 states, each with up to two
/// lists made when first asked for: [`Domain::successors`]'s (about 6 kB
/// with the default 90 actions) and [`Domain::successors_keyed`]'s (the
/// first successor of each key, with the keys: about 8 kB). A cloned memo
/// is empty; one memo is never shared between threads (it is a
/// `RefCell`).
///
/// ```
/// use ladder::search::SuccessorMemo;
/// let memo = SuccessorMemo::default();
/// memo.clear();
/// ```
#[derive(Debug, Default)]
pub struct SuccessorMemo {
    inner: std::cell::RefCell<SuccessorInner>,
}

impl Clone for SuccessorMemo {
    fn clone(&self) -> Self {
        SuccessorMemo::default()
    }
}

impl SuccessorMemo {
    /// Drops every entry (not needed after a change of the model, which
    /// the memo sees by itself; see [`SuccessorMemo`]).
    pub fn clear(&self) {
        let mut m = self.inner.borrow_mut();
        m.signature = None;
        m.slots.clear();
    }
}

/// What a successor list depends on besides the state (see
/// [`SuccessorMemo`]).
#[derive(Debug, Clone)]
struct SuccessorSignature {
    pair: Pair,
    goal: PairState,
    params: ModelParams,
    bounds: Option<crate::world::Bounds>,
    check: crate::world::CheckParams,
    obstacles: u64,
    guide: Option<std::sync::Arc<super::ctg::CtgField>>,
    clearance: Option<std::sync::Arc<super::clearance::ClearanceGrid>>,
}

/// The memoized successor lists of one state, each made when first asked
/// for (the buffers are kept when the slot takes another state).
#[derive(Debug, Default)]
struct SuccessorList {
    /// Whether `full` is the state's [`Domain::successors`] list.
    full_made: bool,
    full: Vec<Successor<PairState, PairAction>>,
    /// Whether `keyed` and `keys` are the state's
    /// [`Domain::successors_keyed`] list (the first successor of each key)
    /// and its keys ([`LadderModel::state_key`], computed once).
    keyed_made: bool,
    keyed: Vec<Successor<PairState, PairAction>>,
    keys: Vec<StateKey>,
}

#[derive(Debug, Default)]
struct SuccessorInner {
    signature: Option<SuccessorSignature>,
    /// Whether the model's clearance grid describes its world
    /// ([`super::clearance::ClearanceGrid::describes`]), decided when the
    /// signature was taken.
    grid_ok: bool,
    /// `(state bits, successors)`; a slot whose state is [`EMPTY`] is empty.
    slots: Vec<([u64; 4], SuccessorList)>,
}

fn same_arc<T>(a: &Option<std::sync::Arc<T>>, b: &Option<std::sync::Arc<T>>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => std::sync::Arc::ptr_eq(a, b),
        _ => false,
    }
}

impl SuccessorInner {
    /// The slot of `bits` (multiply-rotate hashing of the four words).
    #[inline]
    fn slot(bits: &[u64; 4]) -> usize {
        let mut h = 0u64;
        for &w in bits {
            h = (h.rotate_left(5) ^ w).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        }
        ((h ^ (h >> 29)) as usize) & (SUCCESSOR_SLOTS - 1)
    }

    /// Drops every entry unless the memo was filled by `m` as it is.
    fn check(&mut self, m: &LadderModel) {
        let obstacles = m.world.obstacles.stamp();
        let same = self.signature.as_ref().is_some_and(|g| {
            g.pair == m.pair
                && g.goal == m.goal
                && g.bounds == m.world.bounds
                && g.check == m.world.check
                && g.obstacles == obstacles
                && same_arc(&g.guide, &m.guide)
                && same_arc(&g.clearance, &m.clearance)
                && g.params == m.params
        });
        if !same {
            self.signature = Some(SuccessorSignature {
                pair: m.pair,
                goal: m.goal,
                params: m.params.clone(),
                bounds: m.world.bounds,
                check: m.world.check,
                obstacles,
                guide: m.guide.clone(),
                clearance: m.clearance.clone(),
            });
            self.grid_ok = m.grid_describes_world();
            self.slots.clear();
        }
        if self.slots.is_empty() {
            self.slots
                .resize_with(SUCCESSOR_SLOTS, || (EMPTY, SuccessorList::default()));
        }
    }
}

/// A pair of velocities, A's first.
pub type PairAction = [Vector; 2];

fn unit_or(v: Vector, fallback: Vector) -> Vector {
    let n = v.norm();
    if n > 1e-12 { v / n } else { fallback }
}

/// `x.sin_cos()`, memoized by the bits of `x` in a small direct-mapped
/// table per thread: the actions turn by the same few angles at every
/// expansion (the headings, and the turn levels times the follower's
/// largest turn), 18 `sin_cos` calls per expansion otherwise. A hit is
/// the value computed for the same `x`, so the actions are the same.
#[inline]
fn sin_cos_memo(x: f64) -> (f64, f64) {
    const SLOTS: usize = 64;
    thread_local! {
        static MEMO: std::cell::RefCell<[(u64, (f64, f64)); SLOTS]> =
            const { std::cell::RefCell::new([(u64::MAX, (0.0, 0.0)); SLOTS]) };
    }
    let bits = x.to_bits();
    let slot = (bits.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 58) as usize;
    MEMO.with_borrow_mut(|m| {
        let (b, sc) = m[slot];
        // u64::MAX is a NaN's bits: never a hit for a stored NaN.
        if b == bits && bits != u64::MAX {
            sc
        } else {
            let sc = x.sin_cos();
            m[slot] = (bits, sc);
            sc
        }
    })
}

/// `v` turned by the angle whose sine and cosine are `(s, c)`.
fn rotate_by(v: Vector, (s, c): (f64, f64)) -> Vector {
    Vector::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// `x.round() as i64` (half away from zero, saturating, NaN to 0) without
/// the call to `round` (an x86-64 target without SSE 4.1 has no rounding
/// instruction, and the keys round four times per successor): below 2^52
/// the truncation `t` and the fraction `x - t` are exact, so comparing the
/// fraction with one half decides as `round` does; from 2^52 on every
/// `f64` is an integer.
#[inline]
fn round_i64(x: f64) -> i64 {
    if x.abs() < 4_503_599_627_370_496.0 {
        let t = x as i64;
        let r = x - t as f64;
        // Without branches: the fraction's side of one half is data, not
        // a pattern a predictor learns.
        t + i64::from(r >= 0.5) - i64::from(r <= -0.5)
    } else {
        x as i64
    }
}

impl LadderModel {
    /// The next state under `action`, by the simulator's kinematics.
    pub fn apply(&self, s: &PairState, action: &PairAction) -> PairState {
        PairState::new(
            step_robot(s.pos[0], action[0], self.goal.pos[0]),
            step_robot(s.pos[1], action[1], self.goal.pos[1]),
        )
    }

    /// Whether `next` is a valid successor of `s`: offset within the radius
    /// less the margin, and no collision along the step.
    pub fn valid(&self, s: &PairState, next: &PairState) -> bool {
        let limit =
            self.pair.robots[0].radius.min(self.pair.robots[1].radius) - self.params.offset_margin;
        next.offset(self.pair.ladder_length) <= limit
            && self.world.check_step(&self.pair, s, next).is_none()
    }

    /// Every action of the discretized set in state `s`, valid or not, in a fixed order.
    pub fn actions(&self, s: &PairState, out: &mut Vec<PairAction>) {
        out.clear();
        let p = &self.params.actions;
        let l = self.pair.ladder_length;
        let speeds = [self.pair.robots[0].max_speed, self.pair.robots[1].max_speed];
        let to_goal = [self.goal.pos[0] - s.pos[0], self.goal.pos[1] - s.pos[1]];
        // Joint actions: both straight to their goals, at full and half speed.
        for f in [1.0, 0.5] {
            out.push([0, 1].map(|i| clamp_length(to_goal[i], speeds[i] * f)));
        }
        let ab = s.pos[1] - s.pos[0];
        // Every rotation's sine and cosine once per call (the headings'
        // and, per leader, the turn levels'), not once per action.
        let headings: SmallVec<[(f64, f64); 16]> = p
            .headings_deg
            .iter()
            .map(|h| sin_cos_memo(h.to_radians()))
            .collect();
        for leader in [0usize, 1] {
            let follower = 1 - leader;
            // Direction from leader to follower.
            let dir = if leader == 0 { ab } else { -ab };
            let dir = unit_or(dir, Vector::x());
            let goal_dir = unit_or(to_goal[leader], dir);
            let max_turn = (speeds[follower] / l).min(std::f64::consts::FRAC_PI_2);
            let turns: SmallVec<[(f64, f64); 8]> = p
                .turn_levels
                .iter()
                .map(|t| sin_cos_memo(t * max_turn))
                .collect();
            if p.pivots {
                for (_, &sc) in p.turn_levels.iter().zip(&turns).filter(|(t, _)| **t != 0.0) {
                    let target: Point = s.pos[leader] + rotate_by(dir, sc) * l;
                    let mut a = [Vector::zeros(); 2];
                    a[follower] = clamp_length(target - s.pos[follower], speeds[follower]);
                    out.push(a);
                }
            }
            for &hsc in &headings {
                let heading = rotate_by(goal_dir, hsc);
                for &f in &p.speed_fractions {
                    let v_lead = heading * (speeds[leader] * f);
                    let lead_next = step_robot(s.pos[leader], v_lead, self.goal.pos[leader]);
                    let v_lead = lead_next - s.pos[leader];
                    for &tsc in &turns {
                        let target: Point = lead_next + rotate_by(dir, tsc) * l;
                        let v_follow = clamp_length(target - s.pos[follower], speeds[follower]);
                        let mut a = [Vector::zeros(); 2];
                        a[leader] = v_lead;
                        a[follower] = v_follow;
                        out.push(a);
                    }
                }
            }
        }
        if let (true, Some(g)) = (p.descent, &self.guide) {
            g.descent_actions(s, speeds, l, out);
        }
        if let (true, Some(g)) = (p.pursuit, &self.guide) {
            g.pursuit_actions(s, speeds, out);
        }
        if let (true, Some(g)) = (p.track, &self.guide) {
            g.track_actions(s, speeds, out);
        }
    }

    /// Whether both robots are within the finish tolerance of their goals.
    pub fn at_goal(&self, s: &PairState) -> bool {
        (0..2).all(|i| (self.goal.pos[i] - s.pos[i]).norm() <= self.params.finish_tolerance)
    }

    /// The quantized key of a state.
    pub fn state_key(&self, s: &PairState) -> StateKey {
        let k = &self.params.key;
        let unit = self.pair.robots[0]
            .max_speed
            .min(self.pair.robots[1].max_speed);
        let (cell, stretch) = (k.cell * unit, k.stretch * unit);
        let mid = nalgebra::center(&s.pos[0], &s.pos[1]);
        let ab = s.pos[1] - s.pos[0];
        let angle = ab.y.atan2(ab.x).to_degrees();
        (
            round_i64(mid.x / cell),
            round_i64(mid.y / cell),
            round_i64(angle / k.angle_deg),
            round_i64(ab.norm() / stretch),
            self.at_goal(s),
        )
    }
}

impl Domain for LadderModel {
    type State = PairState;
    type Key = StateKey;
    type Action = PairAction;

    fn key(&self, s: &PairState) -> StateKey {
        self.state_key(s)
    }

    fn successors(&self, s: &PairState, out: &mut Vec<Successor<PairState, PairAction>>) {
        self.memoized(s, |list, grid_ok| {
            if !list.full_made {
                list.full.clear();
                ACTIONS.with_borrow_mut(|actions| {
                    self.successors_with(s, actions, &mut list.full, grid_ok)
                });
                list.full_made = true;
            }
            out.extend_from_slice(&list.full);
        });
    }

    fn is_goal(&self, s: &PairState) -> bool {
        self.at_goal(s)
    }

    /// The successors whose keys no earlier successor has, and their keys
    /// (see [`LadderModel::successors_unique`]), memoized: on a hit no key
    /// is computed again.
    fn successors_keyed(
        &self,
        s: &PairState,
        out: &mut Vec<Successor<PairState, PairAction>>,
        keys: &mut Vec<StateKey>,
    ) -> bool {
        self.memoized(s, |list, grid_ok| {
            if !list.keyed_made {
                list.keyed.clear();
                list.keys.clear();
                ACTIONS.with_borrow_mut(|actions| {
                    self.successors_unique(s, actions, &mut list.keyed, &mut list.keys, grid_ok)
                });
                list.keyed_made = true;
            }
            out.extend_from_slice(&list.keyed);
            keys.extend_from_slice(&list.keys);
        });
        true
    }
}

impl LadderModel {
    /// Gives the memo's lists of `s` ([`SuccessorMemo`]; none made yet if
    /// the slot held another state) and whether the clearance grid
    /// describes the world to `read`.
    fn memoized(&self, s: &PairState, read: impl FnOnce(&mut SuccessorList, bool)) {
        let bits = [
            s.pos[0].x.to_bits(),
            s.pos[0].y.to_bits(),
            s.pos[1].x.to_bits(),
            s.pos[1].y.to_bits(),
        ];
        let mut memo = self.memo.inner.borrow_mut();
        memo.check(self);
        let grid_ok = memo.grid_ok;
        let k = SuccessorInner::slot(&bits);
        let (b, list) = &mut memo.slots[k];
        if *b != bits || bits == EMPTY {
            *b = bits;
            list.full_made = false;
            list.keyed_made = false;
        }
        read(list, grid_ok);
    }
}

// The actions' buffer of this thread, reused (no allocation per
// expansion).
thread_local! {
    static ACTIONS: std::cell::RefCell<Vec<PairAction>> =
        const { std::cell::RefCell::new(Vec::new()) };
}

impl LadderModel {
    /// [`Domain::successors`] generated (not memoized).
    pub fn successors_fresh(&self, s: &PairState, out: &mut Vec<Successor<PairState, PairAction>>) {
        let grid_ok = self.grid_describes_world();
        ACTIONS.with_borrow_mut(|actions| self.successors_with(s, actions, out, grid_ok));
    }

    /// Whether the clearance grid, if any, describes the model's world
    /// ([`super::clearance::ClearanceGrid::describes`]): a grid built
    /// before the world was changed (an obstacle added or edited in place)
    /// is not used, and every successor is tested exactly.
    fn grid_describes_world(&self) -> bool {
        self.clearance
            .as_ref()
            .is_some_and(|g| g.describes(&self.world))
    }

    /// [`Domain::successors`] with `actions` as the buffer of the actions;
    /// the clearance grid is used only if `grid_ok` (it describes the
    /// world).
    fn successors_with(
        &self,
        s: &PairState,
        actions: &mut Vec<PairAction>,
        out: &mut Vec<Successor<PairState, PairAction>>,
        grid_ok: bool,
    ) {
        self.actions(s, actions);
        let test = self.step_test(s, grid_ok);
        for &a in actions.iter() {
            let next = self.apply(s, &a);
            // A self-loop is no successor: rejected before the step tests.
            if next != *s && test.free(self, s, &next) {
                out.push(Successor {
                    state: next,
                    action: a,
                    cost: 1.0,
                });
            }
        }
    }

    /// The successors of [`Self::successors_with`] less every one whose
    /// key an earlier one has, into `out`, and their keys into `keys`: the
    /// list of [`Domain::successors_keyed`]. Every step costs 1, so such a
    /// successor reaches the node of the earlier one at the same cost from
    /// the same parent, which the A* engine ignores (it updates a node only
    /// for a lower cost); and it is not tested, which is most of the time a
    /// successor costs (about a fifth of the successors on fig8 share an
    /// earlier one's key). Which successors are kept, and in which order, is
    /// as in the whole list: the first valid one of each key.
    fn successors_unique(
        &self,
        s: &PairState,
        actions: &mut Vec<PairAction>,
        out: &mut Vec<Successor<PairState, PairAction>>,
        keys: &mut Vec<StateKey>,
        grid_ok: bool,
    ) {
        self.actions(s, actions);
        let test = self.step_test(s, grid_ok);
        let mut seen = KeySet::new();
        for &a in actions.iter() {
            let next = self.apply(s, &a);
            if next == *s {
                continue;
            }
            let key = self.state_key(&next);
            if seen.contains(&key, keys) || !test.free(self, s, &next) {
                continue;
            }
            seen.insert(&key, keys.len());
            keys.push(key);
            out.push(Successor {
                state: next,
                action: a,
                cost: 1.0,
            });
        }
    }

    /// What the step test from `s` needs, computed once for all its
    /// successors: the clearance grid's certificate (if the grid is used:
    /// `grid_ok`) and the offset limit.
    fn step_test(&self, s: &PairState, grid_ok: bool) -> StepTest {
        // The largest displacement of a ladder point in one step bounds
        // what the certificate must prove.
        let vmax = self.pair.robots[0]
            .max_speed
            .max(self.pair.robots[1].max_speed);
        let cert = self.clearance.as_ref().filter(|_| grid_ok).map(|g| {
            let turn =
                2.0 * vmax / (self.pair.ladder_length - 2.0 * self.pair.robots[0].radius).max(1.0);
            super::clearance::StepCertificate::new(
                g,
                &self.pair,
                s,
                2.0 * (vmax + self.pair.ladder_length / 2.0 * turn),
            )
        });
        let limit =
            self.pair.robots[0].radius.min(self.pair.robots[1].radius) - self.params.offset_margin;
        StepTest { cert, limit }
    }
}

/// The step test of one state's successors ([`LadderModel::step_test`]).
struct StepTest {
    cert: Option<super::clearance::StepCertificate>,
    limit: f64,
}

impl StepTest {
    /// Whether the step from `s` to `next` is valid in `m`: the
    /// certificate, then the exact test; [`LadderModel::valid`] without a
    /// grid.
    #[inline]
    fn free(&self, m: &LadderModel, s: &PairState, next: &PairState) -> bool {
        match &self.cert {
            Some(c) => {
                next.offset(m.pair.ladder_length) <= self.limit
                    && (c.certifies(s, next, m.pair.ladder_length)
                        || m.clearance
                            .as_ref()
                            .and_then(|g| {
                                g.geometry()
                                    .step_free(&m.pair, s, next, m.world.check.substeps)
                            })
                            .unwrap_or_else(|| m.world.check_step(&m.pair, s, next).is_none()))
            }
            None => m.valid(s, next),
        }
    }
}

/// A small set of state keys by their place in a list of keys: open
/// addressing over 256 slots (an expansion has about 90 successors; a
/// list of 192 keys or more is searched linearly).
struct KeySet {
    slots: [u8; 256],
}

impl KeySet {
    fn new() -> Self {
        KeySet {
            slots: [u8::MAX; 256],
        }
    }

    #[inline]
    fn slot(key: &StateKey) -> usize {
        let mut h = (key.0 as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        h = (h.rotate_left(17) ^ key.1 as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        h = (h.rotate_left(17) ^ key.2 as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        h = (h.rotate_left(17) ^ key.3 as u64 ^ u64::from(key.4))
            .wrapping_mul(0x9e37_79b9_7f4a_7c15);
        (h >> 56) as usize
    }

    /// Whether `key` is among `keys` (the list this set indexes).
    #[inline]
    fn contains(&self, key: &StateKey, keys: &[StateKey]) -> bool {
        if keys.len() >= 192 {
            return keys.contains(key);
        }
        let mut i = Self::slot(key);
        loop {
            match self.slots[i] {
                u8::MAX => return false,
                j if keys[usize::from(j)] == *key => return true,
                _ => i = (i + 1) & 255,
            }
        }
    }

    /// Notes that `keys[at]` is `key` (not yet in the set).
    #[inline]
    fn insert(&mut self, key: &StateKey, at: usize) {
        if at >= 192 {
            return;
        }
        let mut i = Self::slot(key);
        while self.slots[i] != u8::MAX {
            i = (i + 1) & 255;
        }
        self.slots[i] = at as u8;
    }
}

#[cfg(test)]
mod tests {
    use super::{LadderModel, ModelParams, PairAction, SuccessorMemo, round_i64};
    use crate::model::{PairState, Point, Vector};
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    /// The bits of a successor list (states, actions, costs).
    fn bits_of(list: &[planners::Successor<PairState, PairAction>]) -> Vec<u64> {
        list.iter()
            .flat_map(|x| {
                [
                    x.state.pos[0].x,
                    x.state.pos[0].y,
                    x.state.pos[1].x,
                    x.state.pos[1].y,
                    x.action[0].x,
                    x.action[0].y,
                    x.action[1].x,
                    x.action[1].y,
                    x.cost,
                ]
            })
            .map(f64::to_bits)
            .collect()
    }

    /// fig8's instance, the default heuristic of its pair and a model of
    /// it: guided by that heuristic's field and its clearance grid if
    /// `guided`, else with neither.
    fn fig8_model(
        guided: bool,
    ) -> (
        crate::sim::Instance,
        crate::search::PairHeuristic,
        LadderModel,
    ) {
        let inst = crate::scenario::file::named("fig8").unwrap().instance;
        let h = crate::search::PairHeuristic::new(
            &inst.pair,
            &inst.world,
            &inst.goal,
            0.1,
            &inst.start.pos,
            &crate::search::HeuristicParams::default(),
        );
        let field = h.field.clone().filter(|_| guided);
        let m = LadderModel {
            pair: inst.pair,
            world: inst.world.clone(),
            goal: inst.goal,
            params: ModelParams::default(),
            clearance: field.as_ref().map(|f| f.clearance().clone()),
            guide: field,
            memo: SuccessorMemo::default(),
        };
        (inst, h, m)
    }

    #[test]
    fn memoized_successors_equal_the_generated_ones() {
        use planners::Domain;
        let (_, _, mut m) = fig8_model(true);
        let mut rng = ChaCha8Rng::seed_from_u64(11);
        // Random states (more than the memo's slots: collisions replace
        // entries), and the successors of the first ones (expanded again
        // and again in a search).
        let mut states: Vec<PairState> = (0..1_500)
            .map(|_| {
                let c = Point::new(rng.random_range(0.0..700.0), rng.random_range(0.0..500.0));
                let t: f64 = rng.random_range(-4.0..4.0);
                let u = Vector::new(t.cos(), t.sin()) * (m.pair.ladder_length / 2.0);
                PairState::new(c - u, c + u)
            })
            .collect();
        let mut out = Vec::new();
        for k in 0..20 {
            out.clear();
            m.successors_fresh(&states[k], &mut out);
            states.extend(out.iter().map(|x| x.state));
        }
        let check = |m: &LadderModel, states: &[PairState]| {
            let (mut a, mut b, mut keys) = (Vec::new(), Vec::new(), Vec::new());
            let (mut nonempty, mut dropped) = (0, 0);
            for _ in 0..2 {
                for s in states {
                    // Appended after what the buffer holds, as the planners' buffers.
                    a.clear();
                    a.push(planners::Successor {
                        state: *s,
                        action: [Vector::zeros(); 2],
                        cost: 7.0,
                    });
                    m.successors(s, &mut a);
                    b.clear();
                    m.successors_fresh(s, &mut b);
                    assert_eq!(bits_of(&a[1..]), bits_of(&b), "{s:?}");
                    nonempty += usize::from(!b.is_empty());
                    // With the keys: the first successor of each key of
                    // the whole list, in its order, and their keys as
                    // computed.
                    a.clear();
                    keys.clear();
                    assert!(m.successors_keyed(s, &mut a, &mut keys));
                    let mut want_keys: Vec<super::StateKey> = Vec::new();
                    let mut want = Vec::new();
                    for x in &b {
                        let k = m.state_key(&x.state);
                        if !want_keys.contains(&k) {
                            want_keys.push(k);
                            want.push(x.clone());
                        }
                    }
                    assert_eq!(bits_of(&a), bits_of(&want), "{s:?}");
                    assert_eq!(keys, want_keys, "{s:?}");
                    dropped += b.len() - want.len();
                }
            }
            assert!(nonempty > states.len() / 2, "{nonempty}");
            // Successors sharing an earlier one's key are among them.
            assert!(dropped > states.len(), "{dropped}");
        };
        check(&m, &states);
        // The fields are public: a change of any drops what was memoized.
        m.pair.robots[1].max_speed = 1.5;
        check(&m, &states);
        m.goal = PairState::new(Point::new(300.0, 250.0), Point::new(350.0, 250.0));
        check(&m, &states);
        m.params.actions.turn_levels = vec![0.0, 1.0];
        check(&m, &states);
        m.params.offset_margin = 3.0;
        check(&m, &states);
        // The keys' quantization changes the keys, not the lists.
        m.params.key.angle_deg *= 2.0;
        check(&m, &states);
        m.clearance = None;
        check(&m, &states);
        m.guide = None;
        check(&m, &states);
        m.world = crate::world::World::free();
        check(&m, &states);
        m.world.obstacles.push(
            crate::world::Obstacle::rectangle(Point::new(200.0, 200.0), Point::new(400.0, 300.0))
                .unwrap(),
        );
        check(&m, &states);
        // An obstacle replaced in place (the list's address and length stay).
        m.world.obstacles[0] =
            crate::world::Obstacle::rectangle(Point::new(0.0, 0.0), Point::new(300.0, 240.0))
                .unwrap();
        check(&m, &states);
        m.world.obstacles.extend([crate::world::Obstacle::rectangle(
            Point::new(500.0, 100.0),
            Point::new(520.0, 400.0),
        )
        .unwrap()]);
        check(&m, &states);
        m.world.check.substeps = 9;
        check(&m, &states);
        m.memo.clear();
        check(&m, &states);
        check(&m.clone(), &states);
    }

    /// A robot's model whose world gets an obstacle, edited in place,
    /// right ahead of the move it just planned: the next search from the
    /// same state respects it (the memoized successors of that state are
    /// dropped).
    #[test]
    fn an_obstacle_edited_between_moves_is_respected() {
        edited_between_moves(false);
    }

    /// The model with `Domain::successors_keyed`'s default: the engine
    /// gets the whole list and keys every successor itself.
    struct WholeList<'a>(&'a LadderModel);

    impl planners::Domain for WholeList<'_> {
        type State = PairState;
        type Key = super::StateKey;
        type Action = PairAction;
        fn key(&self, s: &PairState) -> super::StateKey {
            self.0.state_key(s)
        }
        fn successors(
            &self,
            s: &PairState,
            out: &mut Vec<planners::Successor<PairState, PairAction>>,
        ) {
            self.0.successors_fresh(s, out);
        }
        fn is_goal(&self, s: &PairState) -> bool {
            self.0.at_goal(s)
        }
    }

    /// LSS-LRTA* over the keyed list (keys from the memo, successors that
    /// share an earlier one's key left out) makes the same moves, and
    /// learns the same values, as over the whole list keyed by the engine.
    #[test]
    fn the_keyed_list_gives_the_searches_of_the_whole_list() {
        let (inst, h, m) = fig8_model(true);
        let (a, la, na) = lss_run(&m, &m, &inst.start, &h);
        let (b, lb, nb) = lss_run(&WholeList(&m), &m, &inst.start, &h);
        assert_eq!(a, b);
        assert!(la.len() > 100, "{}", la.len());
        assert_eq!(la, lb);
        assert!(na > 50, "{na}");
        assert_eq!(na, nb);
    }

    /// 120 moves of LSS-LRTA* (16 expansions) over `d` from `start`, the
    /// moves applied by `m`: the actions' bits, the learned values' bits at
    /// the states reached and at their successors, and how many values
    /// were learned.
    fn lss_run<D>(
        d: &D,
        m: &LadderModel,
        start: &PairState,
        h: &crate::search::PairHeuristic,
    ) -> (Vec<[u64; 4]>, Vec<(super::StateKey, u64)>, usize)
    where
        D: planners::Domain<State = PairState, Key = super::StateKey, Action = PairAction>,
    {
        use planners::{Expansions, Heuristic, LssLrta, RealTimePlanner};
        let mut planner = LssLrta::new(16);
        let mut s = *start;
        let (mut moves, mut seen) = (Vec::new(), Vec::new());
        for _ in 0..120 {
            let plan = planner.next_action(d, &s, h, &mut Expansions(16));
            let a = plan.actions[0];
            seen.push(s);
            let mut out = Vec::new();
            m.successors_fresh(&s, &mut out);
            seen.extend(out.iter().map(|x| x.state));
            s = m.apply(&s, &a);
            moves.push([a[0].x, a[0].y, a[1].x, a[1].y].map(f64::to_bits));
        }
        let values = planner.learner().values();
        let mut learned: Vec<(super::StateKey, u64)> = seen
            .iter()
            .map(|x| {
                let k = d.key(x);
                (k, values.value(&k, h.estimate(x)).to_bits())
            })
            .collect();
        learned.sort();
        learned.dedup();
        (moves, learned, values.len())
    }

    /// The same with the guide and the clearance grid, built from the world
    /// before the edit: the grid no longer describes the world, so it
    /// proves nothing and every successor is tested exactly (the guide's
    /// descent velocities are still offered, as proposals the test judges).
    #[test]
    fn an_obstacle_edited_between_moves_is_respected_with_a_stale_grid() {
        edited_between_moves(true);
    }

    fn edited_between_moves(guided: bool) {
        use planners::{Domain, Expansions, LssLrta, RealTimePlanner};
        let (inst, h, mut m) = fig8_model(guided);
        assert_eq!(m.clearance.is_some(), guided);
        let s = inst.start;
        let mut planner = LssLrta::new(16);
        let first = planner.next_action(&m, &s, &h, &mut Expansions(16));
        let a = first.actions[0];
        let next = m.apply(&s, &a);
        assert!(m.valid(&s, &next));
        let mut before = Vec::new();
        m.successors(&s, &mut before);
        // A wall across robot A's motion, 0.4 ahead of its disk: the planned
        // step (about 1 long) now hits it, a step back does not.
        let (p, r) = (s.pos[0], m.pair.robots[0].radius);
        let d = (next.pos[0] - p).normalize();
        let n = Vector::new(-d.y, d.x);
        let near = p + d * (r + 0.4);
        let far = near + d * 20.0;
        let wall = crate::world::Obstacle::convex_hull(&[
            near - n * 30.0,
            near + n * 30.0,
            far + n * 30.0,
            far - n * 30.0,
        ])
        .unwrap();
        m.world.obstacles[0] = wall;
        assert!(m.world.check_step(&m.pair, &s, &s).is_none());
        assert!(m.world.check_step(&m.pair, &s, &next).is_some());
        let mut after = Vec::new();
        m.successors(&s, &mut after);
        let mut fresh = Vec::new();
        m.successors_fresh(&s, &mut fresh);
        assert_eq!(bits_of(&after), bits_of(&fresh));
        assert!(!after.is_empty() && after.len() < before.len());
        for x in &after {
            assert!(m.world.check_step(&m.pair, &s, &x.state).is_none());
        }
        // The next move, planned by the same planner from the same state.
        let second = planner.next_action(&m, &s, &h, &mut Expansions(16));
        let b = second.actions[0];
        assert!(m.world.check_step(&m.pair, &s, &m.apply(&s, &b)).is_none());
        assert_ne!(b, a);
    }

    #[test]
    fn sin_cos_memo_equals_sin_cos() {
        let mut rng = ChaCha8Rng::seed_from_u64(4);
        // A few angles again and again (hits) among many (collisions).
        let few: Vec<f64> = (0..20).map(|_| rng.random_range(-4.0..4.0)).collect();
        for k in 0..50_000 {
            let x = if k % 2 == 0 {
                few[rng.random_range(0..few.len())]
            } else {
                rng.random_range(-4.0..4.0)
            };
            let (a, b) = (super::sin_cos_memo(x), x.sin_cos());
            assert_eq!(
                (a.0.to_bits(), a.1.to_bits()),
                (b.0.to_bits(), b.1.to_bits())
            );
        }
    }

    #[test]
    fn round_i64_equals_round() {
        let two52 = 4_503_599_627_370_496.0_f64;
        let mut xs = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            -2.5,
            0.499_999_999_999_999_94,
            -0.499_999_999_999_999_94,
            two52 - 0.5,
            -(two52 - 0.5),
            two52,
            two52 + 1.0,
            1e300,
            -1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MIN_POSITIVE,
        ];
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        for _ in 0..100_000 {
            let x: f64 = rng.random_range(-1e4..1e4);
            xs.extend([x, (x * 2.0).round() / 2.0, x.next_up(), x * 1e12]);
        }
        for x in xs {
            assert_eq!(round_i64(x), x.round() as i64, "{x:e}");
            for y in [x.next_up(), x.next_down()] {
                assert_eq!(round_i64(y), y.round() as i64, "{y:e}");
            }
        }
    }
}
