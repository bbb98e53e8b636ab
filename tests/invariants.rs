//! Invariants of the policies and the simulator, as property tests.

use ladder::model::{Point, Side, Vector};
use ladder::paper::sec3::alg1_pair;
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

    /// ALG2's Step 2 (clamp to the own speed) never binds: Step 1 runs ALG1
    /// with the robot's own true speed, and ALG1's Step 5 already scales its
    /// output to at most that speed. So ALG2 is exactly ALG1 run with the
    /// believed partner speed, for any estimate, below or above the truth.
    #[test]
    fn alg2_step2_never_binds(
        a in point(), b in point(), ga in point(), gb in point(),
        own in 0.1..5.0f64, estimate in 0.01..50.0f64,
    ) {
        let w = World::free();
        for side in Side::BOTH {
            let obs = observation(&w, side, [a, b], [ga, gb], own);
            let alg1 = Alg1::new(Alg1Params::default(), estimate).decide(&obs);
            prop_assert!(alg1.norm() <= own * (1.0 + 1e-12));
            prop_assert_eq!(Alg2::new(Alg1Params::default(), estimate).decide(&obs), alg1);
        }
    }

    /// What is left of the paper's "ALG2 coincides with ALG1 if v' <= v" for
    /// one observation: a robot that underestimates its partner's speed and
    /// still believes it arrives no sooner than the partner (e = L / v at
    /// least the partner's L' / v') moves in exactly ALG1's direction (its
    /// t-vector is the unit vector to its goal in both); only the length
    /// may differ (`alg2_does_not_coincide_with_alg1_below_the_true_speeds`).
    #[test]
    fn alg2_below_the_true_speed_keeps_alg1s_direction_for_the_later_robot(
        a in point(), b in point(), ga in point(), gb in point(),
        own in 0.1..5.0f64, partner in 0.1..5.0f64, under in 0.05..=1.0f64,
    ) {
        let w = World::free();
        for side in Side::BOTH {
            let obs = observation(&w, side, [a, b], [ga, gb], own);
            let e_own = (obs.goal - obs.position).norm() / own;
            let e_partner = (obs.partner_goal - obs.partner_position).norm() / (under * partner);
            if e_own < e_partner || e_own == 0.0 {
                continue;
            }
            let v1 = Alg1::new(Alg1Params::default(), partner).decide(&obs);
            let v2 = Alg2::new(Alg1Params::default(), under * partner).decide(&obs);
            let cross = v1.x * v2.y - v1.y * v2.x;
            prop_assert!(cross.abs() <= 1e-9 * v1.norm() * v2.norm(), "{v1} vs {v2}");
            prop_assert!(v1.dot(&v2) >= 0.0, "{v1} vs {v2}");
        }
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

/// Paper Sec. 3.1 says the output of ALG2 coincides with that of ALG1 when
/// the estimates are at most the true speeds. In our reading of ALG2 (Step 1
/// runs ALG1 with the own true speed and the partner's estimate; see
/// `docs/reproduction.md`) that is false: at the start of Fig. 2's
/// alpha = 90, L = 400, k = 1 both robots need 400 time units; robot A,
/// believing v_B = 1/4 (below the true 1), thinks B needs 1600 and slows
/// itself to (400 / 1600)^3 = 1/64 of its speed, where ALG1 drives at full speed.
#[test]
fn alg2_does_not_coincide_with_alg1_below_the_true_speeds() {
    let f = Fig2::paper(90.0, 400.0, 1.0);
    let inst = f.instance().unwrap();
    let obs = inst.observe(Side::A, &inst.start, 0);
    let v1 = Alg1::new(Alg1Params::default(), 1.0).decide(&obs);
    let v2 = Alg2::new(Alg1Params::default(), 0.25).decide(&obs);
    assert!((v1.norm() - 1.0).abs() < 1e-12, "{v1}");
    assert!((v2.norm() - 1.0 / 64.0).abs() < 1e-12, "{v2}");
}

/// What holds for runs instead, on a grid of Fig. 2 instances (L = 200,
/// 400; alpha = 0..90 in steps of 15; k = 1/3, 1, 2, 3, 5) with each
/// robot's estimate of its partner's speed at 1/4, 1/2, 9/10 or 1 times
/// the truth: every ALG2 run reaches the goal, never before ALG1 does, and
/// with both estimates exact it is ALG1's run step for step. Below the
/// truth each robot believes its partner is the one that arrives later and
/// slows itself by (e / e')^3, so most runs are later, some by far (the
/// instance above takes 25,594 steps with both estimates at 1/4, ALG1 400).
/// (This is a measured property of the grid, not a theorem.)
#[test]
fn alg2_below_the_true_speeds_never_finishes_before_alg1() {
    let factors = [0.25, 0.5, 0.9, 1.0];
    let (mut runs, mut later) = (0, 0);
    for length in [200.0, 400.0] {
        for alpha in (0..=90).step_by(15) {
            for k in [1.0 / 3.0, 1.0, 2.0, 3.0, 5.0] {
                let f = Fig2::paper(f64::from(alpha), length, k);
                let inst = f.instance().unwrap();
                let (mut a1, mut b1) = alg1_pair(&f, &Alg1Params::default());
                let (alg1, alg1_trace) =
                    simulate(&inst, &SimConfig::default(), [&mut a1, &mut b1]).unwrap();
                let t1 = alg1.outcome.finish_time().expect("ALG1 reaches the goal");
                for fa in factors {
                    for fb in factors {
                        // A estimates v_B = k, B estimates v_A = 1.
                        let mut a2 = Alg2::new(Alg1Params::default(), fa * k);
                        let mut b2 = Alg2::new(Alg1Params::default(), fb);
                        let (alg2, alg2_trace) =
                            simulate(&inst, &SimConfig::default(), [&mut a2, &mut b2]).unwrap();
                        let at =
                            format!("L {length}, alpha {alpha}, k {k}, estimates x{fa}, x{fb}");
                        let t2 = alg2
                            .outcome
                            .finish_time()
                            .unwrap_or_else(|| panic!("{at}: {:?}", alg2.outcome));
                        assert!(t2 >= t1, "{at}: ALG2 {t2} before ALG1 {t1}");
                        if fa == 1.0 && fb == 1.0 {
                            assert_eq!((&alg2, &alg2_trace), (&alg1, &alg1_trace), "{at}");
                        }
                        runs += 1;
                        later += usize::from(t2 > t1);
                    }
                }
            }
        }
    }
    assert_eq!(runs, 2 * 7 * 5 * 16);
    // Coinciding (as the paper says) would make this 0.
    assert!(later > runs / 2, "{later} of {runs} later");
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
