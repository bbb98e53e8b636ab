//! Stalls of the default search pair at contact, and the reading of the
//! field at its nodes after a stall (`StallParams::plain_hold`).

use ladder::scenario::file;
use ladder::search::stall::{StallParams, instrument, stalled_share};
use ladder::search::{SearchConfig, SearchPolicy};
use ladder::sim::{SimConfig, simulate};

/// The default pair with `plain_hold` set: finish time and stalled share.
fn run(hold: usize) -> (u64, f64) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/door-jam.toml");
    let s = file::load(std::path::Path::new(path)).unwrap();
    let inst = &s.instance;
    let mut config = SearchConfig::default();
    config.stall.plain_hold = hold;
    let mut a = SearchPolicy::new(config.clone(), inst.pair.robots[1].max_speed);
    let mut b = SearchPolicy::new(config, inst.pair.robots[0].max_speed);
    let sim = SimConfig {
        step_limit: 4000,
        ..SimConfig::default()
    };
    let (sum, trace) = simulate(inst, &sim, [&mut a, &mut b]).unwrap();
    let field = instrument(inst);
    let share = stalled_share(&field, &trace, &StallParams::default());
    (sum.outcome.finish_time().expect("the pair reaches"), share)
}

/// At the door post the along-path reading promises a way through the post
/// and the pair jams (1324 steps, 11 % of them stalled, with `plain_hold`
/// 0, the default); read at the nodes for 32 steps after each stall, it
/// passes sooner (1232, 6 %). (Not the default: slightly worse on scenes
/// without such jams, see `StallParams::plain_hold`.)
#[test]
fn reading_at_the_nodes_after_a_stall_gets_the_pair_through_a_door_sooner() {
    assert_eq!(StallParams::default().plain_hold, 0);
    let (jam, jam_share) = run(0);
    let (hold, hold_share) = run(32);
    assert!(
        hold + 50 <= jam && hold_share < jam_share,
        "plain_hold 32: {hold} ({:.1} % stalled); 0: {jam} ({:.1} %)",
        100.0 * hold_share,
        100.0 * jam_share
    );
}
