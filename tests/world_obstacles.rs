//! Obstacles, swept collision checks and distance queries of `ladder::world`.

use ladder::model::{Pair, PairState, Point, Side, Vector};
use ladder::policy::{Observation, Policy};
use ladder::scenario::corridor::{Corridor, INNER_BLOCK, PathChoice};
use ladder::sim::{Instance, NoObserver, Outcome, SimConfig, run};
use ladder::world::{Contact, Obstacle, World};

fn thin_wall(x0: f64, y0: f64, y1: f64) -> World {
    World::with_obstacles(vec![
        Obstacle::rectangle(Point::new(x0, y0), Point::new(x0 + 0.05, y1)).unwrap(),
    ])
}

#[test]
fn disk_that_would_tunnel_through_a_thin_wall_in_one_step_collides() {
    let w = thin_wall(50.0, 20.0, 40.0);
    let pair = Pair::default();
    // B stays far above the wall, so only A's disk can touch it.
    let from = PairState::new(Point::new(35.0, 30.0), Point::new(35.0, 330.0));
    let to = PairState::new(Point::new(65.0, 30.0), Point::new(35.0, 330.0));
    let mut far = pair;
    far.ladder_length = 300.0;
    assert!(w.check_state(&far, &from).is_none());
    assert!(w.check_state(&far, &to).is_none());
    assert_eq!(
        w.check_step(&far, &from, &to),
        Some(Contact::RobotObstacle {
            side: Side::A,
            obstacle: 0
        })
    );
}

#[test]
fn ladder_that_would_tunnel_through_a_thin_wall_in_one_step_collides() {
    // A short wall between the robots: the disks pass above and below it,
    // the ladder sweeps across it.
    let w = thin_wall(15.0, 45.0, 55.0);
    let pair = Pair::default();
    let from = PairState::new(Point::new(0.0, 0.0), Point::new(0.0, 100.0));
    let to = PairState::new(Point::new(30.0, 0.0), Point::new(30.0, 100.0));
    assert!(w.check_state(&pair, &from).is_none());
    assert!(w.check_state(&pair, &to).is_none());
    assert_eq!(
        w.check_step(&pair, &from, &to),
        Some(Contact::LadderObstacle { obstacle: 0 })
    );
}

#[test]
fn ladder_that_turns_through_a_thin_wall_collides() {
    // B swings round A by 90 degrees in one step; a thin wall at 45 degrees.
    let w = World::with_obstacles(vec![
        Obstacle::convex_hull(&[
            Point::new(60.0, 60.0),
            Point::new(60.05, 59.95),
            Point::new(65.0, 65.0),
            Point::new(64.95, 65.05),
        ])
        .unwrap(),
    ]);
    let pair = Pair::default();
    let from = PairState::new(Point::new(0.0, 0.0), Point::new(100.0, 0.0));
    let to = PairState::new(Point::new(0.0, 0.0), Point::new(0.0, 100.0));
    assert!(w.check_state(&pair, &to).is_none());
    assert_eq!(
        w.check_step(&pair, &from, &to),
        Some(Contact::LadderObstacle { obstacle: 0 })
    );
}

#[test]
fn clear_motion_past_a_wall_is_not_a_collision() {
    let w = thin_wall(50.0, 20.0, 40.0);
    let pair = Pair::default();
    let from = PairState::new(Point::new(35.0, 60.0), Point::new(35.0, 160.0));
    let to = PairState::new(Point::new(65.0, 60.0), Point::new(65.0, 160.0));
    assert!(w.check_step(&pair, &from, &to).is_none());
}

struct Straight(Vector);
impl Policy for Straight {
    fn name(&self) -> String {
        "straight".into()
    }
    fn decide(&mut self, _obs: &Observation<'_>) -> Vector {
        self.0
    }
}

#[test]
fn simulator_reports_a_wall_hit_as_a_collision_outcome() {
    let inst = Instance {
        pair: Pair::new(2.0, 2.0, 100.0).unwrap(),
        world: thin_wall(49.0, -200.0, 200.0),
        start: PairState::new(Point::new(0.0, 0.0), Point::new(0.0, 100.0)),
        goal: PairState::new(Point::new(100.0, 0.0), Point::new(100.0, 100.0)),
    };
    let v = Vector::new(2.0, 0.0);
    let s = run(
        &inst,
        &SimConfig::default(),
        [&mut Straight(v), &mut Straight(v)],
        &mut NoObserver,
    )
    .unwrap();
    match s.outcome {
        Outcome::Collision { t, contact } => {
            assert!(contact.is_robot(), "{contact}");
            assert_eq!(t, 20); // the rim passes x = 49 in the step ending at t = 20
        }
        o => panic!("expected a collision, got {o}"),
    }
}

#[test]
fn nearest_queries_give_gap_and_direction() {
    let c = Corridor::default();
    let w = c.world();
    // A robot in the lower leg, 30 from the inner wall x = 200.
    let p = w
        .nearest_to_disk(Point::new(160.0, -300.0), 10.0, 50.0)
        .unwrap();
    assert_eq!(p.obstacle, INNER_BLOCK);
    assert!((p.distance - 30.0).abs() < 1e-9);
    assert!((p.away - Vector::new(-1.0, 0.0)).norm() < 1e-9);
    // A ladder cutting the corner, passing 5 up-left of the inner corner (200, 0).
    let d = 5.0 / 2f64.sqrt();
    let a = Point::new(200.0 - d - 100.0, d - 100.0);
    let b = Point::new(200.0 - d + 100.0, d + 100.0);
    let q = w.nearest_to_segment(a, b, 20.0).unwrap();
    assert_eq!(q.obstacle, INNER_BLOCK);
    assert!((q.distance - 5.0).abs() < 1e-6, "{q:?}");
    assert!((q.on_obstacle - Point::new(200.0, 0.0)).norm() < 1e-6);
    assert!(q.away.x < 0.0 && q.away.y > 0.0);
    assert!(
        w.nearest_to_disk(Point::new(100.0, -300.0), 10.0, 50.0)
            .is_none()
    );
}

#[test]
fn corridor_starts_are_valid_for_every_path_pair_and_length() {
    let c = Corridor::default();
    for f in PathChoice::ALL {
        for r in PathChoice::ALL {
            for l in [400.0, 490.0] {
                let inst = c
                    .instance(
                        (Default::default(), f),
                        (Default::default(), r),
                        &Default::default(),
                        l,
                    )
                    .unwrap();
                inst.validate().unwrap();
                assert!(inst.world.check_state(&inst.pair, &inst.goal).is_none());
            }
        }
    }
}

#[test]
fn worlds_round_trip_through_json_and_outlines_match() {
    let w = Corridor::default().world();
    let json = serde_json::to_string(&w).unwrap();
    let back: World = serde_json::from_str(&json).unwrap();
    assert_eq!(back, w);
    let outlines = w.obstacle_outlines();
    assert_eq!(outlines.len(), 5);
    assert!(outlines.iter().all(|o| o.len() == 4));
    assert!(
        serde_json::from_str::<World>(
            r#"{"bounds":null,"check":{"substeps":4},"obstacles":[[{"x":0,"y":0}]]}"#
        )
        .is_err()
    );
}
