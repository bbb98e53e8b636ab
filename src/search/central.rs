//! A centralized planner for both robots: one search over the pair's
//! model, shared by the two robots' handles (`central:PLANNER`).

use super::model::PairAction;
use super::policy::{Mind, SearchConfig, build_mind, plan};
use crate::model::{Pair, PairState, Robot, Vector};
use crate::policy::{Observation, PlanningStats, Policy};
use std::sync::{Arc, Mutex};

struct Central {
    config: SearchConfig,
    mind: Option<Mind>,
    last: Option<(u64, PairState, Option<PairAction>)>,
    stats: PlanningStats,
}

/// One robot's handle on a centralized planner (see [`central_pair`]).
pub struct CentralHandle {
    shared: Arc<Mutex<Central>>,
    speeds: [f64; 2],
    stats: PlanningStats,
}

/// Two handles on one planner that knows both true speeds: the first robot
/// to ask at a step plans the pair action, the other executes its half.
/// A changed workspace rebuilds the planner's model, heuristic and
/// learning, as for a search robot ([`super::SearchPolicy`], "A changing
/// workspace").
pub fn central_pair(config: SearchConfig, speeds: [f64; 2]) -> (CentralHandle, CentralHandle) {
    let shared = Arc::new(Mutex::new(Central {
        config,
        mind: None,
        last: None,
        stats: PlanningStats::default(),
    }));
    let h = |shared| CentralHandle {
        shared,
        speeds,
        stats: PlanningStats::default(),
    };
    (h(shared.clone()), h(shared))
}

impl Policy for CentralHandle {
    fn name(&self) -> String {
        let c = self.shared.lock().expect("planner lock");
        format!("central[{}]", c.config.planner_name())
    }

    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        let s = PairState {
            pos: obs.positions(),
        };
        let mut guard = self.shared.lock().expect("planner lock");
        let c = &mut *guard;
        let action = match &c.last {
            Some((t, st, a)) if *t == obs.t && *st == s => *a,
            _ => {
                let robots = [0, 1].map(|i| Robot {
                    radius: obs.radius,
                    max_speed: self.speeds[i],
                });
                let config = &c.config;
                // A changed workspace: built again for it (as a search robot does).
                if c.mind
                    .as_mut()
                    .is_some_and(|m| !m.keep_for_world(obs.world))
                {
                    c.mind = None;
                }
                let mind = c.mind.get_or_insert_with(|| {
                    build_mind(
                        config,
                        Pair {
                            robots,
                            ladder_length: obs.ladder_length,
                        },
                        obs,
                        s,
                    )
                });
                let before = c.stats.moves();
                let a = plan(mind, config, &s, &mut c.stats);
                if c.stats.moves() > before {
                    let (e, ms) = c.stats.last().expect("recorded");
                    self.stats.record(e, ms);
                }
                c.last = Some((obs.t, s, a));
                a
            }
        };
        action.map_or(Vector::zeros(), |a| a[obs.side.index()])
    }

    fn planning_stats(&self) -> Option<&PlanningStats> {
        Some(&self.stats)
    }
}
