//! ALG3, its robot types and the Kochanek-Bartels spline (paper Sec. 4).

use ladder::model::{Point, Side, Vector};
use ladder::policy::alg3::{Alg3, Alg3Params, Reaction, RobotType};
use ladder::policy::spline::{KbParams, KochanekBartels};
use ladder::policy::{Observation, Policy};
use ladder::scenario::corridor::{Corridor, PathChoice};
use ladder::world::World;
use proptest::prelude::*;

fn zigzag() -> Vec<Point> {
    vec![
        Point::new(0.0, 0.0),
        Point::new(25.0, 5.0),
        Point::new(40.0, 30.0),
        Point::new(42.0, 60.0),
        Point::new(80.0, 61.0),
        Point::new(100.0, 20.0),
    ]
}

#[test]
fn spline_passes_through_its_control_points() {
    for params in [
        KbParams::default(),
        KbParams {
            tension: 0.5,
            continuity: -0.3,
            bias: 0.2,
        },
    ] {
        let pts = zigzag();
        let s = KochanekBartels::new(pts.clone(), params).unwrap();
        for k in 0..s.segments() {
            assert!((s.point(k, 0.0) - pts[k]).norm() < 1e-12);
            assert!((s.point(k, 1.0) - pts[k + 1]).norm() < 1e-12);
        }
        let sampled = s.sample(8);
        for (k, p) in pts.iter().enumerate() {
            assert!((sampled[8 * k] - p).norm() < 1e-12);
        }
    }
}

#[test]
fn spline_with_zero_tension_continuity_bias_is_c1() {
    let s = KochanekBartels::new(zigzag(), KbParams::default()).unwrap();
    for k in 0..s.segments() - 1 {
        let left = s.derivative(k, 1.0);
        let right = s.derivative(k + 1, 0.0);
        assert!(
            (left - right).norm() < 1e-9,
            "segment {k}: {left} vs {right}"
        );
        // Catmull-Rom tangent (P_k+2 - P_k) / 2.
        let p = s.control_points();
        assert!((left - (p[k + 2] - p[k]) * 0.5).norm() < 1e-9);
    }
    // A finite-difference check that the derivative is the curve's.
    let h = 1e-6;
    let fd = (s.point(2, 0.3 + h) - s.point(2, 0.3 - h)) / (2.0 * h);
    assert!((fd - s.derivative(2, 0.3)).norm() < 1e-5);
}

#[test]
fn nonzero_continuity_breaks_c1() {
    // The C1 test above must be able to fail: continuity 0.5 makes corners.
    let s = KochanekBartels::new(
        zigzag(),
        KbParams {
            continuity: 0.5,
            ..KbParams::default()
        },
    )
    .unwrap();
    assert!((s.derivative(1, 1.0) - s.derivative(2, 0.0)).norm() > 1.0);
}

#[test]
fn corridor_paths_follow_their_guides() {
    let c = Corridor::default();
    let p = Alg3Params::default();
    for (choice, x) in [
        (PathChoice::In, 160.0),
        (PathChoice::Middle, 100.0),
        (PathChoice::Out, 40.0),
    ] {
        let path = p.path(&c, choice);
        // On the lower straight the path is the line x = w - d.
        let q = path.project(Point::new(x + 7.0, -300.0));
        assert!((q.point.x - x).abs() < 1e-9 && (q.distance - 7.0).abs() < 1e-9);
        // It ends on the right straight y = d.
        let end = *path.points().last().unwrap();
        assert!((end.y - (200.0 - x)).abs() < 1e-9);
    }
}

fn obs<'a>(world: &'a World, offset: Vector, max_speed: f64) -> Observation<'a> {
    Observation {
        t: 0,
        side: Side::A,
        position: Point::new(100.0, -200.0),
        goal: Point::new(1050.0, 100.0),
        max_speed,
        radius: 10.0,
        offset,
        partner_position: Point::new(100.0, -600.0),
        partner_goal: Point::new(650.0, 100.0),
        ladder_length: 400.0,
        world,
    }
}

fn alg3(s: &str) -> Alg3 {
    Alg3::for_corridor(
        s.parse().unwrap(),
        &Corridor::default(),
        &Alg3Params::default(),
    )
}

#[test]
fn high_reaction_reacts_more_than_low_to_the_same_offset() {
    let w = Corridor::default().world();
    let o = Vector::new(6.0, 0.0); // across the path (g points up the leg)
    for speed in ["high", "low"] {
        let mut hi = alg3(&format!("middle-{speed}-high-high"));
        let mut lo = alg3(&format!("middle-{speed}-high-low"));
        let v = if speed == "high" { 2.0 } else { 1.0 };
        let (vh, vl) = (hi.decide(&obs(&w, o, v)), lo.decide(&obs(&w, o, v)));
        let (h0, l0) = (
            hi.decide(&obs(&w, Vector::zeros(), v)),
            lo.decide(&obs(&w, Vector::zeros(), v)),
        );
        assert_eq!(h0, l0, "no offset: the reactions do not matter");
        assert!(vh.x > vl.x && vl.x > 0.0, "{speed}: high {vh}, low {vl}");
        assert!((vh - h0).norm() > (vl - l0).norm());
    }
}

#[test]
fn nonlinear_reaction_ignores_small_offsets() {
    let w = Corridor::default().world();
    let mut nl = alg3("middle-low-high-nonlinear");
    let v0 = nl.decide(&obs(&w, Vector::zeros(), 1.0));
    assert_eq!(nl.decide(&obs(&w, Vector::new(4.9, 0.0), 1.0)), v0);
    assert_ne!(nl.decide(&obs(&w, Vector::new(7.0, 0.0), 1.0)), v0);
}

proptest! {
    #[test]
    fn nonlinear_reaction_is_bounded_by_the_offset(angle in 0.0..std::f64::consts::TAU, m in 0.0..=10.0f64) {
        // The paper's domain: |o| <= 10 (beyond it the run has failed).
        let p = Alg3Params::default();
        let o = Vector::new(angle.cos(), angle.sin()) * m;
        for r in [Reaction::High, Reaction::Low, Reaction::Nonlinear] {
            prop_assert!(p.reaction(r, o).norm() <= o.norm() + 1e-12);
        }
    }

    /// No jump at the threshold |o| = 5: points on both sides of it, any
    /// direction, at most 1 away, differ by at most twice their distance
    /// (the slope of `2 o - 10 o / |o|` in |o|), and the inner one gets no reaction.
    #[test]
    fn nonlinear_reaction_is_continuous_across_the_threshold(
        angle in 0.0..std::f64::consts::TAU,
        below in 0.0..=1.0f64,
        above in 1e-9..=1.0f64,
    ) {
        let p = Alg3Params::default();
        let u = Vector::new(angle.cos(), angle.sin());
        let inner = p.reaction(Reaction::Nonlinear, u * (5.0 - below));
        let outer = p.reaction(Reaction::Nonlinear, u * (5.0 + above));
        prop_assert_eq!(inner, Vector::zeros());
        prop_assert!(
            (outer - inner).norm() <= 2.0 * (below + above) + 1e-12,
            "|f(5 + {above}) - f(5 - {below})| = {}",
            (outer - inner).norm()
        );
    }

    #[test]
    fn alg3_speed_and_correction_are_bounded(
        x in 12.0..188.0f64, y in -250.0..180.0f64, ox in -10.0..10.0f64, oy in -10.0..10.0f64,
        ty in 0usize..36,
    ) {
        let w = Corridor::default().world();
        let types = RobotType::all();
        let t = types[ty];
        let a = Alg3::for_corridor(t, &Corridor::default(), &Alg3Params::default());
        let v = Alg3Params::default().speed(t.speed);
        let mut o = obs(&w, Vector::new(ox, oy), v);
        o.position = Point::new(x, y);
        o.partner_position = Point::new(x, y - 400.0);
        let terms = a.terms(&o);
        prop_assert!(terms.c.norm() <= 10.0 + 1e-9);
        prop_assert!((terms.g.norm() - 10.0).abs() < 1e-9);
        prop_assert!(terms.v.norm() <= v + 1e-9);
    }
}

#[test]
fn robot_types_round_trip_and_parse_errors_are_clear() {
    let all = RobotType::all();
    assert_eq!(all.len(), 36);
    for t in &all {
        assert_eq!(t.to_string().parse::<RobotType>().unwrap(), *t);
    }
    let distinct: std::collections::HashSet<_> = all.iter().collect();
    assert_eq!(distinct.len(), 36);
    let e = |s: &str| s.parse::<RobotType>().unwrap_err().to_string();
    assert!(e("out-high-low").contains("path-speed-adherence-reaction"));
    assert!(e("side-high-low-high").contains("path `side`: expected in, middle or out"));
    assert!(e("out-high-max-high").contains("adherence `max`: expected high or low"));
    assert!(
        e("out-high-low-linear").contains("reaction `linear`: expected high, low or nonlinear")
    );
}

/// Runs `main` and hands every observation to `twin` as well, counting the
/// steps and those on which the two decide differently.
struct Twin {
    main: Alg3,
    twin: Alg3,
    steps: u32,
    differ: u32,
}

impl Policy for Twin {
    fn name(&self) -> String {
        self.main.name()
    }
    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        let v = self.main.decide(obs);
        self.steps += 1;
        if self.twin.decide(obs) != v {
            self.differ += 1;
        }
        v
    }
}

#[test]
fn alg3_uses_no_partner_type() {
    // A robot set up (by the study's `corridor_setup`) with a partner of one
    // type decides exactly as the same robot set up with a partner that
    // differs in every part of its type, on every observation of real runs
    // with either partner, in front and behind, for each of the 36 types:
    // nothing of the partner's type reaches it.
    use ladder::paper::sec4::corridor_setup;
    use ladder::sim::{NoObserver, run};
    let c = Corridor::default();
    let p = Alg3Params::default();
    let ty = |s: &str| s.parse::<RobotType>().unwrap();
    let partners = [ty("in-high-high-high"), ty("out-low-low-nonlinear")];
    for (me, run_with, other) in RobotType::all()
        .into_iter()
        .flat_map(|me| [(me, 0, 1), (me, 1, 0)])
    {
        for me_in_front in [true, false] {
            let setup = |partner| {
                let (front, rear) = if me_in_front {
                    (me, partner)
                } else {
                    (partner, me)
                };
                corridor_setup(&c, &p, front, rear, 450.0, 1_500).unwrap()
            };
            let (inst, [a, b], config) = setup(partners[run_with]);
            let (_, [a2, b2], _) = setup(partners[other]);
            let (sum, twin) = if me_in_front {
                let mut t = Twin {
                    main: a,
                    twin: a2,
                    steps: 0,
                    differ: 0,
                };
                let mut b = b;
                (
                    run(&inst, &config, [&mut t, &mut b], &mut NoObserver).unwrap(),
                    t,
                )
            } else {
                let mut t = Twin {
                    main: b,
                    twin: b2,
                    steps: 0,
                    differ: 0,
                };
                let mut a = a;
                (
                    run(&inst, &config, [&mut a, &mut t], &mut NoObserver).unwrap(),
                    t,
                )
            };
            // The run exercises the reaction: the ladder pulls on the robot.
            assert!(
                twin.steps > 100 && sum.max_offset > 1.0,
                "{} steps, {sum:?}",
                twin.steps
            );
            assert_eq!(
                twin.differ, 0,
                "{me} (in front: {me_in_front}) with {} vs {}",
                partners[run_with], partners[other]
            );
        }
    }
    assert_eq!(alg3("out-high-low-high").name(), "ALG3(out-high-low-high)");
}

/// The plain scan `Polyline::project` must agree with: the first nearest segment point.
fn brute_force_projection(pts: &[Point], p: Point) -> (f64, f64) {
    let mut best = ((p - pts[0]).norm(), 0.0);
    let mut s = 0.0;
    for w in pts.windows(2) {
        let d = w[1] - w[0];
        let len2 = d.norm_squared();
        let u = if len2 > 0.0 {
            ((p - w[0]).dot(&d) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let dist = (p - (w[0] + d * u)).norm();
        if dist < best.0 {
            best = (dist, s + u * len2.sqrt());
        }
        s += len2.sqrt();
    }
    best
}

proptest! {
    #[test]
    fn chunked_projection_equals_a_plain_scan(x in -50.0..1200.0f64, y in -750.0..250.0f64, path in 0usize..3) {
        let c = Corridor::default();
        let poly = Alg3Params::default().path(&c, PathChoice::ALL[path]);
        let pr = poly.project(Point::new(x, y));
        let (d, s) = brute_force_projection(poly.points(), Point::new(x, y));
        prop_assert_eq!(pr.distance, d);
        prop_assert_eq!(pr.arc_length, s);
    }
}
