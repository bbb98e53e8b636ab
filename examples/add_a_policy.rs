//! Adding a policy from outside the crate, as ARCHITECTURE.md describes:
//! one type implementing `ladder::policy::Policy`, run through the one
//! pipeline (`bench::run::run_policies`) on a shipped scenario, and its
//! record compared with ALG1's.
//!
//! The policy here, `Patient`, is ALG1 that waits: when the force sensor
//! reports an offset above a quarter of the robot's radius, it stands still for
//! that step and lets the partner pull the ladder back. It is a
//! deliberately naive idea, to show the seams, and the run shows what is
//! wrong with it: on `fig3-L200` both robots see the offset at once, both
//! wait, and the pair never moves again (the step limit), while ALG1
//! finishes at 207; on `fig4-L400` the offset stays low and nothing changes.
//!
//! ```sh
//! cargo run --release --example add_a_policy
//! ```

use ladder::bench::run::run_policies;
use ladder::model::Vector;
use ladder::policy::{Alg1, Observation, Policy};
use ladder::scenario::file::named;
use ladder::sim::{NoObserver, SimConfig};

/// ALG1, except that it stands still while the offset is above a quarter of its radius.
struct Patient {
    inner: Alg1,
    waited: u64,
}

impl Policy for Patient {
    fn name(&self) -> String {
        format!("patient[{}]", self.inner.name())
    }

    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        if obs.offset.norm() > 0.25 * obs.radius {
            self.waited += 1;
            return Vector::zeros();
        }
        self.inner.decide(obs)
    }
}

fn main() {
    for name in ["fig3-L200", "fig4-L400"] {
        let scn = named(name).expect("a shipped scenario");
        let inst = &scn.instance;
        let speeds = inst.pair.robots.map(|r| r.max_speed);
        let sim = SimConfig {
            step_limit: 5_000,
            ..SimConfig::default()
        };
        // Each robot knows its partner's speed, as ALG1 does (paper Sec. 3.1).
        let alg1 = |partner: f64| Alg1::new(Default::default(), partner);
        let mut a = Patient {
            inner: alg1(speeds[1]),
            waited: 0,
        };
        let mut b = Patient {
            inner: alg1(speeds[0]),
            waited: 0,
        };
        let ours = run_policies(inst, &sim, [&mut a, &mut b], &mut NoObserver)
            .expect("the scenario is valid");
        let (mut c, mut d) = (alg1(speeds[1]), alg1(speeds[0]));
        let base = run_policies(inst, &sim, [&mut c, &mut d], &mut NoObserver)
            .expect("the scenario is valid");
        println!(
            "{name}: {} {} (waited {} + {} steps, max offset {:.2}); ALG1 {} (max offset {:.2})",
            ours.names[0],
            ours.summary.outcome,
            a.waited,
            b.waited,
            ours.summary.max_offset,
            base.summary.outcome,
            base.summary.max_offset,
        );
    }
}
