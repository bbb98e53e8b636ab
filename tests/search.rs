//! The ladder search model, its heuristic and the search policies.

use ladder::experiments::alg1_pair;
use ladder::model::{PairState, Point, Side};
use ladder::policy::{Alg1, Alg1Params};
use ladder::scenario::Fig2;
use ladder::search::{
    LadderModel, ModelParams, OpenLoop, PairBound, SearchConfig, SearchPolicy, central_pair,
    scenarios,
};
use ladder::sim::{Instance, Outcome, SimConfig, Trace, simulate};
use ladder::world::CheckParams;
use planners::{Domain, Successor};
use proptest::prelude::*;
use std::sync::Arc;

fn model_of(inst: &Instance) -> LadderModel {
    LadderModel {
        pair: inst.pair,
        world: inst.world.clone(),
        goal: inst.goal,
        params: ModelParams::default(),
        guide: None,
        clearance: None,
    }
}

fn search_run(inst: &Instance, partner_speeds: [f64; 2]) -> (ladder::sim::RunSummary, Trace) {
    let mut a = SearchPolicy::new(SearchConfig::default(), partner_speeds[0]);
    let mut b = SearchPolicy::new(SearchConfig::default(), partner_speeds[1]);
    let config = SimConfig {
        step_limit: 3_000,
        ..SimConfig::default()
    };
    simulate(inst, &config, [&mut a, &mut b]).unwrap()
}

/// An independent re-check of a successful run: offsets at every instant
/// and collisions on a substep four times finer than the simulator's.
fn validate(inst: &Instance, trace: &Trace) {
    let mut fine = inst.world.clone();
    fine.check = CheckParams {
        substeps: fine.check.substeps * 4,
    };
    for w in trace.steps.windows(2) {
        let (s0, s1) = (PairState { pos: w[0].pos }, PairState { pos: w[1].pos });
        assert!(
            s1.offset(inst.pair.ladder_length) <= 10.0,
            "offset at t = {}",
            w[1].t
        );
        assert!(
            fine.check_step(&inst.pair, &s0, &s1).is_none(),
            "collision at t = {}",
            w[1].t
        );
    }
}

#[test]
fn successors_are_replayed_by_the_simulator_step_for_step() {
    for inst in [
        scenarios::fig8(),
        scenarios::fig8_rotate(),
        Fig2::paper(30.0, 200.0, 3.0).instance().unwrap(),
    ] {
        let model = model_of(&inst);
        let mut out: Vec<Successor<PairState, [ladder::model::Vector; 2]>> = Vec::new();
        model.successors(&inst.start, &mut out);
        assert!(!out.is_empty());
        for s in &out {
            let plan = Arc::new(vec![s.action]);
            let mut a = OpenLoop {
                actions: plan.clone(),
                side: Side::A,
            };
            let mut b = OpenLoop {
                actions: plan,
                side: Side::B,
            };
            let config = SimConfig {
                step_limit: 1,
                ..SimConfig::default()
            };
            let (sum, trace) = simulate(&inst, &config, [&mut a, &mut b]).unwrap();
            assert_eq!(sum.clamps, [0, 0], "an action exceeds a speed");
            assert_eq!(
                trace.steps[1].pos, s.state.pos,
                "model and simulator disagree"
            );
            assert!(!matches!(
                sum.outcome,
                Outcome::Collision { .. } | Outcome::OffsetExceeded { .. }
            ));
        }
    }
}

#[test]
fn alg1_collides_on_both_fig8_scenarios() {
    for inst in [scenarios::fig8(), scenarios::fig8_rotate()] {
        let mut a = Alg1::new(Alg1Params::default(), 1.0);
        let mut b = Alg1::new(Alg1Params::default(), 1.0);
        let (sum, _) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
        assert!(
            matches!(sum.outcome, Outcome::Collision { .. }),
            "{:?}",
            sum.outcome
        );
    }
}

#[test]
fn distributed_search_reaches_the_goal_on_both_fig8_scenarios_and_the_run_validates() {
    for inst in [scenarios::fig8(), scenarios::fig8_rotate()] {
        let (sum, trace) = search_run(&inst, [1.0, 1.0]);
        let t = sum
            .outcome
            .finish_time()
            .unwrap_or_else(|| panic!("{:?}", sum.outcome));
        // Never faster than the admissible bound.
        let bound = PairBound::new(
            &inst.pair,
            &inst.world,
            &inst.goal,
            0.1,
            5.0,
            &inst.start.pos,
        );
        assert!(bound.estimate(&inst.start) <= t as f64);
        validate(&inst, &trace);
    }
}

#[test]
fn distributed_search_is_deterministic() {
    let inst = scenarios::fig8_rotate();
    assert_eq!(search_run(&inst, [1.0, 1.0]), search_run(&inst, [1.0, 1.0]));
}

#[test]
fn centralized_search_with_the_same_model_moves_like_two_identical_distributed_robots() {
    let inst = Fig2::paper(45.0, 200.0, 2.0).instance().unwrap();
    let (a, b) = central_pair(SearchConfig::default(), [1.0, 2.0]);
    let (mut a, mut b) = (a, b);
    let (central, ct) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
    let (distributed, dt) = search_run(&inst, [2.0, 1.0]);
    assert_eq!(central.outcome, distributed.outcome);
    assert_eq!(ct, dt);
}

#[test]
fn two_search_robots_finish_with_a_partner_speed_off_by_nine() {
    // Paper Fig. 6: k = 1/3, both believe k* = 3 (A: v_B = 3, B: v_A = 1/9).
    let f = Fig2::paper(30.0, 200.0, 1.0 / 3.0);
    let inst = f.instance().unwrap();
    let (sum, trace) = search_run(&inst, [3.0, 1.0 / 9.0]);
    assert!(sum.outcome.finish_time().is_some(), "{:?}", sum.outcome);
    validate(&inst, &trace);
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// The admissible bound never exceeds the time of a feasible motion
    /// (ALG1's, which reaches the goal on these instances).
    #[test]
    fn pair_bound_never_exceeds_a_feasible_finish_time(
        alpha in 0.0..=90.0f64, length in 0.0..300.0f64, k in 0.3..5.0f64,
    ) {
        let f = Fig2::paper(alpha, length, k);
        let inst = f.instance().unwrap();
        let (mut a, mut b) = alg1_pair(&f, &Alg1Params::default());
        let (sum, trace) = simulate(&inst, &SimConfig::default(), [&mut a, &mut b]).unwrap();
        let t = sum.outcome.finish_time().unwrap() as f64;
        let bound = PairBound::new(&inst.pair, &inst.world, &inst.goal, 0.1, 5.0, &inst.start.pos);
        // Along the whole run: from the state at t', the rest takes t - t'.
        for st in &trace.steps {
            let s = PairState { pos: st.pos };
            prop_assert!(bound.estimate(&s) <= t - st.t as f64 + 1e-9, "t' = {}", st.t);
        }
    }
}

#[test]
fn the_midpoint_field_sees_the_fig8_obstacle() {
    let inst = scenarios::fig8();
    let bound = PairBound::new(
        &inst.pair,
        &inst.world,
        &inst.goal,
        0.1,
        5.0,
        &inst.start.pos,
    );
    let parts = bound.parts(&inst.start);
    // The midpoint (100, 200) must go around the square [250,350] x [150,250]:
    // at least 2 * |(150, 50)| + 100 = 416.2, less the field's slack.
    assert!(parts.midpoint > 400.0, "{parts:?}");
    assert!(
        parts.midpoint <= 2.0 * 150f64.hypot(50.0) + 100.0,
        "{parts:?}"
    );
    let _ = Point::origin();
}
