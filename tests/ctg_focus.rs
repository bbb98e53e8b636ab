//! The focused build of the cost-to-go field on large workspaces
//! (`CtgParams::focus`): a pair whose robots stand far off the band the
//! field settled still reaches the goal.

use ladder::model::{Pair, PairState, Point, Side};
use ladder::policy::Policy;
use ladder::search::ctg::{CtgField, CtgParams};
use ladder::search::{SearchConfig, SearchPolicy};
use ladder::sim::{Instance, Outcome, SimConfig, simulate};
use ladder::world::{Bounds, Obstacle, World};

/// A hall of 1000 x 600 split by a wall at x = 500 with a door 120 wide,
/// and a side room walled off in the north-west whose door faces east.
fn hall() -> World {
    let rect = |x0: f64, y0: f64, x1: f64, y1: f64| {
        Obstacle::rectangle(Point::new(x0, y0), Point::new(x1, y1)).unwrap()
    };
    let mut w = World::with_obstacles(vec![
        rect(490.0, 0.0, 510.0, 240.0),
        rect(490.0, 360.0, 510.0, 600.0),
        rect(0.0, 420.0, 300.0, 430.0),
        rect(290.0, 430.0, 300.0, 500.0),
    ]);
    w.bounds = Some(Bounds::new(Point::new(0.0, 0.0), Point::new(1000.0, 600.0)).unwrap());
    w
}

fn at(x: f64, y: f64) -> PairState {
    PairState::new(Point::new(x - 30.0, y), Point::new(x + 30.0, y))
}

/// The hall (free area about 590,000) is a large workspace under these
/// parameters, so the field is focused (and its lattice coarse, cell 10,
/// for time).
fn config() -> SearchConfig {
    SearchConfig {
        // A belief revision would rebuild the robot's field at the state
        // it finds itself in.
        adapt_partner_speed: false,
        heuristic: ladder::search::HeuristicParams {
            field: CtgParams {
                target_nodes: 2000.0,
                focus_area: 1e5,
                ..CtgParams::default()
            },
            ..Default::default()
        },
        ..SearchConfig::default()
    }
}

#[test]
fn robots_far_off_the_band_still_reach_the_goal() {
    let pair = Pair {
        ladder_length: 60.0,
        ..Pair::default()
    };
    let band_start = at(150.0, 250.0);
    let goal = at(850.0, 300.0);
    // Inside the side room, far from every route of the band.
    let off = at(100.0, 480.0);
    let params = config().heuristic.field;
    let field = CtgField::shared(&pair, &hall(), &goal, Some(&band_start), &params);
    let st = *field.stats();
    assert!(st.focus_bound > 0.0, "the field is focused");
    let full = CtgField::new(
        &pair,
        &hall(),
        &goal,
        Some(&band_start),
        &CtgParams {
            focus: f64::INFINITY,
            ..params
        },
    );
    // Its time to the goal plus the straight-line time from the start (a
    // lower bound of the focus's bound from the start) exceeds the band's
    // bound: no route through it is in the band.
    let from_start = (off.pos[0] - band_start.pos[0]).norm();
    assert!(
        full.estimate(&off) + from_start > st.focus_bound,
        "{} + {from_start} against {}",
        full.estimate(&off),
        st.focus_bound
    );
    // Robots that built their field at the band's start (their first
    // decision there), then find themselves in the side room.
    let at_start = Instance {
        pair,
        world: hall(),
        start: band_start,
        goal,
    };
    let mut a = SearchPolicy::new(config(), 1.0);
    let mut b = SearchPolicy::new(config(), 1.0);
    a.decide(&at_start.observe(Side::A, &band_start, 0));
    b.decide(&at_start.observe(Side::B, &band_start, 0));
    let pushed = Instance {
        start: off,
        ..at_start
    };
    let sim = SimConfig {
        step_limit: 20_000,
        ..SimConfig::default()
    };
    let (sum, _) = simulate(&pushed, &sim, [&mut a, &mut b]).unwrap();
    // The robots kept the field of the band's start.
    assert!(std::sync::Arc::ptr_eq(a.field().unwrap(), &field));
    assert!(std::sync::Arc::ptr_eq(b.field().unwrap(), &field));
    drop(field);
    let Outcome::Reached { finish_time } = sum.outcome else {
        panic!("{:?}", sum.outcome);
    };
    // Out of the side room and through the door, within a quarter of the
    // whole field's time from there (941 against 823.5).
    let best = full.estimate(&off);
    assert!(
        (finish_time as f64) < 1.25 * best && finish_time as f64 > best - 10.0,
        "{finish_time} against {best}"
    );
}
