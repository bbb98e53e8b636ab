//! Domain-free heuristic search: offline A* and weighted A*, and the
//! real-time planners LRTA*, RTA*, LSS-LRTA*, RTAA* and TBA*.
//!
//! A problem is a [`Domain`] (states, keys, actions, successors, a goal
//! predicate). A [`Heuristic`] estimates the cost to the goal (closures
//! work). A [`Budget`] says when a search must stop (expansions, a
//! deadline, or either); running out of it is a [`Status`] of the
//! [`Plan`] a call returns, never an error.
//!
//! The offline search is one stepping engine, [`AStar`] (init, step, read
//! the open and closed lists), with the one-call functions [`astar`] and
//! [`weighted_astar`]. Domains whose states can be numbered densely (a
//! [`DenseDomain`]: grids, lattices) have a fast path, [`DenseAStar`]: the
//! same answers from array tables reused across searches. The real-time planners implement
//! [`RealTimePlanner`] and all drive that engine; [`run_agent`] moves an
//! agent with any of them.
//!
//! | planner | learns | moves per call | reference |
//! |---|---|---|---|
//! | [`Lrta`] | current state, minimin value at depth `d` | 1 action | Korf 1990 |
//! | [`Rta`] | current state, second-best successor value | 1 action | Korf 1990 |
//! | [`LssLrta`] | every closed state, Dijkstra from the open list | to the best open state | Koenig & Sun 2009 |
//! | [`Rtaa`] | every closed state, `f(best open) - g(s)` | to the best open state | Koenig & Likhachev 2006 |
//! | [`Tba`] | nothing: one A* spread over the moves | 1 action along the best partial path (all of it once the goal is found) | Björnsson, Bulitko & Sturtevant 2009 |
//!
//! Every planner is a row of the registry ([`PLANNERS`], [`PlannerId`]):
//! its names, what its lookahead counts, its [`Capabilities`] and a `build`
//! for any domain. The command lines, the benches and the conformance suite
//! read the table.
//!
//! Adding a planner is one file and one row: implement [`RealTimePlanner`]
//! (usually on a [`Learner`], the learned values with the engine, or as a
//! [`LocalSearch`] with a new [`LearningRule`]) and add its row to the
//! registry (`src/policy/spec.rs`). Everything the planners of the crate are
//! made of is public, so a planner can also be written outside the crate:
//! `examples/path_learning.rs` does.
//!
//! # Example: a custom domain with LSS-LRTA*
//!
//! A robot on a 4-connected grid (`#` blocked) must reach `G`; the
//! Manhattan distance misleads it into a dead end, which it learns to leave.
//!
//! ```
//! use planners::{run_agent, AgentStatus, Domain, Expansions, LssLrta, Successor};
//!
//! struct Maze {
//!     rows: Vec<&'static [u8]>,
//! }
//!
//! impl Domain for Maze {
//!     type State = (i32, i32);
//!     type Key = (i32, i32);
//!     type Action = char;
//!     fn key(&self, s: &(i32, i32)) -> (i32, i32) {
//!         *s
//!     }
//!     fn successors(&self, &(x, y): &(i32, i32), out: &mut Vec<Successor<(i32, i32), char>>) {
//!         for (dx, dy, a) in [(1, 0, 'E'), (-1, 0, 'W'), (0, 1, 'S'), (0, -1, 'N')] {
//!             let (nx, ny) = (x + dx, y + dy);
//!             let free = self
//!                 .rows
//!                 .get(ny as usize)
//!                 .and_then(|r| r.get(nx as usize))
//!                 .is_some_and(|&c| c != b'#');
//!             if free {
//!                 out.push(Successor { state: (nx, ny), action: a, cost: 1.0 });
//!             }
//!         }
//!     }
//!     fn is_goal(&self, &(x, y): &(i32, i32)) -> bool {
//!         self.rows[y as usize][x as usize] == b'G'
//!     }
//! }
//!
//! let maze = Maze {
//!     rows: vec![
//!         b".......",
//!         b".####..",
//!         b"S...#.G",
//!         b".####..",
//!     ],
//! };
//! let h = |&(x, y): &(i32, i32)| ((6 - x).abs() + (2 - y).abs()) as f64;
//! let mut planner = LssLrta::new(2);
//! let run = run_agent(&maze, &mut planner, (0, 2), &h, || Expansions(2), 200);
//! assert_eq!(run.status, AgentStatus::Reached);
//! assert_eq!(run.states.last(), Some(&(6, 2)));
//! assert!(run.max_expanded() <= 2);
//! // The dead end costs detours, but the agent escapes it.
//! assert!(run.cost >= 10.0);
//! ```

#![forbid(missing_docs)]

mod agent;
mod astar;
mod budget;
mod dense;
mod domain;
mod hash;
mod heuristic;
mod learner;
mod local;
mod lrta;
mod lss;
mod offline;
mod plan;
mod realtime;
mod registry;
mod rtaa;
mod tba;

pub use agent::{AgentRun, AgentStatus, MoveRecord, run_agent};
pub use astar::{AStar, Node, NodeId, Step, Stop, astar, weighted_astar};
pub use budget::{Budget, Deadline, Either, Expansions, SearchStats, Unlimited};
pub use dense::{DenseAStar, DenseDomain};
pub use domain::{Domain, Successor};
pub use heuristic::{Heuristic, Max, Weighted, Zero};
pub use learner::{Frontier, LearnedValues, Learner, Minimin};
pub use local::{LearningRule, LocalSearch};
pub use lrta::{Lrta, Rta};
pub use lss::{DijkstraLearning, LssLrta};
pub use offline::Offline;
pub use plan::{Plan, Status};
pub use realtime::RealTimePlanner;
pub use registry::{Capabilities, Lookahead, PLANNERS, PlannerConfig, PlannerEntry, PlannerId};
pub use rtaa::{Rtaa, RtaaLearning};
pub use tba::Tba;

/// Everything a user of the crate needs, in one `use`.
///
/// # Example
///
/// ```
/// use planners::prelude::*;
/// let _b: Expansions = Expansions(3);
/// ```
pub mod prelude {
    pub use crate::{
        AStar, AgentRun, AgentStatus, Budget, Deadline, DenseAStar, DenseDomain, Domain, Either,
        Expansions, Heuristic, Learner, LearningRule, LocalSearch, Lrta, LssLrta, Max, Offline,
        Plan, PlannerConfig, PlannerId, RealTimePlanner, Rta, Rtaa, SearchStats, Status, Successor,
        Tba, Unlimited, Weighted, Zero, astar, run_agent, weighted_astar,
    };
}
