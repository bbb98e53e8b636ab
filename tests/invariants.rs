//! Invariants of the policies and the simulator, as property tests.

use ladder::experiments::{alg1_pair, alg2_pair};
use ladder::model::{Point, Side, Vector};
use ladder::policy::alg1::alg1_velocities;
use ladder::policy::{Alg1, Alg1Params, Alg2, Observation, Policy};
use ladder::scenario::Fig2;
use ladder::sim::{Perturbation, SimConfig, simulate};
use ladder::world::World;
use proptest::prelude::*;

fn point() -> impl Strategy<Value = Point> {
    (-500.0..500.0f64, -500.0..500.0f64).prop_map(|(x, y)| Point::new(x, y))
}

fn observation<'a>(
    w: &'a World,
    side: Side,
    pos: [Point; 2],
    goals: [Point; 2],
    speed: f64,
) -> Observation<'a> {
    let i = side.index();
    let j = side.partner().index();
    let state = ladder::model::PairState { pos };
    Observation {
        t: 0,
        side,
        position: pos[i],
        goal: goals[i],
        max_speed: speed,
        radius: 10.0,
        offset: state.offset_vector(side, 100.0),
        partner_position: pos[j],
        partner_goal: goals[j],
        ladder_length: 100.0,
        world: w,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn alg1_never_commands_more_than_the_max_speed(
        a in point(), b in point(), ga in point(), gb in point(),
        va in 0.01..10.0f64, vb in 0.01..10.0f64,
    ) {
        let v = alg1_velocities(&Alg1Params::default(), [a, b], [ga, gb], [va, vb], 100.0);
        prop_assert!(v[0].norm() <= va * (1.0 + 1e-12));
        prop_assert!(v[1].norm() <= vb * (1.0 + 1e-12));
        prop_assert!(v.iter().all(|x| x.iter().all(|c| c.is_finite())));
    }

    #[test]
    fn alg2_never_commands_more_than_the_own_speed(
        a in point(), b in point(), ga in point(), gb in point(),
        own in 0.01..10.0f64, estimate in 0.01..100.0f64,
    ) {
        let w = World::free();
        for side in Side::BOTH {
            let obs = observation(&w, side, [a, b], [ga, gb], own);
            let v = Alg2::new(Alg1Params::default(), estimate).decide(&obs);
            prop_assert!(v.norm() <= own * (1.0 + 1e-12));
        }
    }

    #[test]
    fn policies_are_memoryless(
        a in point(), b in point(), ga in point(), gb in point(),
        other in (point(), point()), speed in 0.1..5.0f64, partner in 0.1..5.0f64,
    ) {
        let w = World::free();
        let obs = observation(&w, Side::A, [a, b], [ga, gb], speed);
        let distraction = observation(&w, Side::B, [other.0, other.1], [gb, ga], partner);
        let mut p1 = Alg1::new(Alg1Params::default(), partner);
        let mut p2 = Alg2::new(Alg1Params::default(), partner);
        let first = (p1.decide(&obs), p2.decide(&obs));
        // Deciding on another state in between changes nothing.
        let _ = (p1.decide(&distraction), p2.decide(&distraction));
        prop_assert_eq!(first, (p1.decide(&obs), p2.decide(&obs)));
        // A fresh policy agrees.
        prop_assert_eq!(first.0, Alg1::new(Alg1Params::default(), partner).decide(&obs));
    }

    #[test]
    fn alg2_with_exact_estimates_equals_alg1(
        a in point(), b in point(), ga in point(), gb in point(),
        va in 0.1..5.0f64, vb in 0.1..5.0f64,
    ) {
        let w = World::free();
        let oa = observation(&w, Side::A, [a, b], [ga, gb], va);
        let ob = observation(&w, Side::B, [a, b], [ga, gb], vb);
        prop_assert_eq!(
            Alg1::new(Alg1Params::default(), vb).decide(&oa),
            Alg2::new(Alg1Params::default(), vb).decide(&oa)
        );
        prop_assert_eq!(
            Alg1::new(Alg1Params::default(), va).decide(&ob),
            Alg2::new(Alg1Params::default(), va).decide(&ob)
        );
    }

    #[test]
    fn the_same_seed_gives_the_same_run(
        alpha in 0.0..90.0f64, k in 0.5..5.0f64, noise in 0.0..0.3f64,
        slip in 0.0..0.3f64, seed in any::<u64>(),
    ) {
        let f = Fig2::paper(alpha, 200.0, k);
        let inst = f.instance().unwrap();
        let config = SimConfig {
            perturbation: Perturbation { velocity_noise: noise, slip, seed },
            step_limit: 2_000,
            ..SimConfig::default()
        };
        let go = || {
            let (mut a, mut b) = alg1_pair(&f, &Alg1Params::default());
            simulate(&inst, &config, [&mut a, &mut b]).unwrap()
        };
        prop_assert_eq!(go(), go());
    }
}

#[test]
fn alg2_with_exact_estimates_runs_exactly_like_alg1() {
    for (alpha, k) in [(0.0, 1.0), (30.0, 3.0), (60.0, 1.0 / 3.0), (90.0, 5.0)] {
        let f = Fig2::paper(alpha, 200.0, k);
        let inst = f.instance().unwrap();
        let (mut a1, mut b1) = alg1_pair(&f, &Alg1Params::default());
        let (mut a2, mut b2) = alg2_pair(&f, &Alg1Params::default(), k);
        let r1 = simulate(&inst, &SimConfig::default(), [&mut a1, &mut b1]).unwrap();
        let r2 = simulate(&inst, &SimConfig::default(), [&mut a2, &mut b2]).unwrap();
        assert_eq!(r1, r2, "alpha {alpha}, k {k}");
    }
}

#[test]
fn perturbations_change_the_run_and_different_seeds_differ() {
    let f = Fig2::paper(30.0, 200.0, 1.0);
    let inst = f.instance().unwrap();
    let go = |seed| {
        let config = SimConfig {
            perturbation: Perturbation {
                velocity_noise: 0.2,
                slip: 0.2,
                seed,
            },
            ..SimConfig::default()
        };
        let (mut a, mut b) = alg1_pair(&f, &Alg1Params::default());
        simulate(&inst, &config, [&mut a, &mut b]).unwrap().1
    };
    let (mut a, mut b) = alg1_pair(&f, &Alg1Params::default());
    let clean = simulate(&inst, &SimConfig::default(), [&mut a, &mut b])
        .unwrap()
        .1;
    assert_ne!(go(1), clean);
    assert_ne!(go(1), go(2));
}

#[test]
fn a_clamped_command_is_counted() {
    struct TooFast;
    impl Policy for TooFast {
        fn name(&self) -> String {
            "too-fast".into()
        }
        fn decide(&mut self, obs: &Observation<'_>) -> Vector {
            (obs.goal - obs.position).normalize() * 2.0 * obs.max_speed
        }
    }
    let inst = Fig2::paper(90.0, 50.0, 1.0).instance().unwrap();
    let (sum, trace) =
        simulate(&inst, &SimConfig::default(), [&mut TooFast, &mut TooFast]).unwrap();
    assert_eq!(sum.outcome.finish_time(), Some(50));
    assert_eq!(sum.clamps, [50, 50]);
    assert!(
        trace
            .steps
            .iter()
            .all(|s| s.vel.iter().all(|v| v.norm() <= 1.0 + 1e-12))
    );
}

#[test]
fn offset_above_the_radius_fails_the_run() {
    // Robot B stands still while A drives away at full speed: the offset grows past 10.
    struct Greedy;
    impl Policy for Greedy {
        fn name(&self) -> String {
            "greedy".into()
        }
        fn decide(&mut self, obs: &Observation<'_>) -> Vector {
            (obs.goal - obs.position).normalize() * obs.max_speed
        }
    }
    struct Still;
    impl Policy for Still {
        fn name(&self) -> String {
            "still".into()
        }
        fn decide(&mut self, _: &Observation<'_>) -> Vector {
            Vector::zeros()
        }
    }
    let inst = Fig2::paper(180.0, 200.0, 1.0).instance().unwrap();
    let (sum, _) = simulate(&inst, &SimConfig::default(), [&mut Greedy, &mut Still]).unwrap();
    match sum.outcome {
        // 0 -> 1 -> ... : the distance grows by 1 per step from 100, so the
        // offset first exceeds 10 when D = 121, at t = 21.
        ladder::sim::Outcome::OffsetExceeded { t, offset } => {
            assert_eq!(t, 21);
            assert!(offset > 10.0 && offset <= 10.5 + 1e-9);
        }
        o => panic!("expected an offset failure, got {o:?}"),
    }
}
