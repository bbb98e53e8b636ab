//! Offline A* on the search's own model and the open-loop robots that
//! execute its plan (`offline[:weight][:expansions]`).

use super::heuristic::PairHeuristic;
use super::model::{LadderModel, PairAction};
use super::policy::SearchConfig;
use crate::model::{Side, Vector};
use crate::policy::{Observation, Policy};
use crate::sim::Instance;
use planners::{Expansions, Status};
use serde::{Deserialize, Serialize};
use std::sync::Arc;
use std::time::Instant;

/// The result of offline A* on the model.
#[derive(Debug, Clone)]
pub struct OfflinePlan {
    /// The actions from the start, if a plan was found within the budget.
    pub actions: Option<Vec<PairAction>>,
    /// Nodes expanded.
    pub expanded: u64,
    /// Planning time in milliseconds.
    pub millis: f64,
}

/// Parameters of [`offline_plan`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct OfflineParams {
    /// Expansion limit (default: `400000`).
    pub max_expansions: u64,
    /// Weight of the heuristic: `1` is A*, larger is weighted A* (default: `1`).
    pub weight: f64,
    /// Key quantization of the offline search; A* keeps every node's first
    /// path (see [`planners::AStar::set_keep_first_path`]), so merging
    /// nearby states prunes without breaking the plan (default: as the
    /// real-time planners').
    pub key: super::model::KeyParams,
}

impl Default for OfflineParams {
    fn default() -> Self {
        OfflineParams {
            max_expansions: 400_000,
            weight: 1.0,
            key: super::model::KeyParams::default(),
        }
    }
}

/// A* on the same model as the search robots (true speeds, the same
/// actions, validity and heuristic), from the instance's start.
pub fn offline_plan(
    instance: &Instance,
    config: &SearchConfig,
    offline: &OfflineParams,
) -> OfflinePlan {
    let goal = instance.goal;
    let mut params = config.model.clone();
    params.key = offline.key;
    let max_expansions = offline.max_expansions;
    let t0 = Instant::now();
    let h = PairHeuristic::new(
        &instance.pair,
        &instance.world,
        &goal,
        config.model.finish_tolerance,
        &instance.start.pos,
        &config.heuristic,
    );
    let model = LadderModel {
        pair: instance.pair,
        world: instance.world.clone(),
        goal,
        params,
        guide: h.field.clone(),
        clearance: h
            .field
            .as_ref()
            .filter(|_| config.model.fast_accept)
            .map(|f| f.clearance().clone()),
        memo: Default::default(),
    };
    let mut engine = planners::AStar::with_weight(offline.weight);
    // Keys merge continuous states: keep every node's first path, so the
    // plan is a valid action sequence from the start.
    engine.set_keep_first_path(true);
    let out = engine.solve(&model, instance.start, &h, &mut Expansions(max_expansions));
    OfflinePlan {
        actions: (out.status == Status::Reached).then_some(out.actions),
        expanded: out.stats.expanded,
        millis: t0.elapsed().as_secs_f64() * 1e3,
    }
}

/// Executes a fixed plan open loop: at step t the robot on `side` outputs
/// its part of action t, and stands still after the plan.
#[derive(Debug, Clone)]
pub struct OpenLoop {
    /// The plan.
    pub actions: Arc<Vec<PairAction>>,
    /// Which robot.
    pub side: Side,
}

impl Policy for OpenLoop {
    fn name(&self) -> String {
        format!("offline-A*[{} steps]", self.actions.len())
    }

    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        usize::try_from(obs.t)
            .ok()
            .and_then(|t| self.actions.get(t))
            .map_or(Vector::zeros(), |a| a[self.side.index()])
    }
}
