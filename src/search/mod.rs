//! Real-time heuristic search for the ladder pair (paper Sec. 5).
//!
//! [`LadderModel`] discretizes the pair's actions and implements
//! [`planners::Domain`]; [`PairHeuristic`] estimates the time to the goal;
//! [`SearchPolicy`] is a robot that plans with any
//! [`planners::RealTimePlanner`] every step.

pub mod bound;
pub mod central;
pub mod clearance;
pub mod ctg;
pub mod heuristic;
pub mod model;
pub mod offline;
pub mod partner;
pub mod policy;
pub mod stall;

pub use heuristic::{
    HeuristicKind, HeuristicParams, Lattice, LatticeParams, PairBound, PairHeuristic,
    WorkspaceField,
};
pub use model::{ActionParams, KeyParams, LadderModel, ModelParams, PairAction, SuccessorMemo};
pub use partner::{KnownPolicy, PartnerModel};
pub use policy::{
    CentralHandle, DEPTH_EXPANSION_CAP, OfflineParams, OfflinePlan, OpenLoop, PlannerKind,
    SearchConfig, SearchPolicy, central_pair, offline_plan,
};
