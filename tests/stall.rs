//! Stalls of the default search pair at contact, the reading of the field
//! at its nodes after a stall (`StallParams::plain_hold`), and the end of
//! escapes that keep failing (`StallParams::tries`).

use ladder::scenario::file;
use ladder::search::stall::{StallParams, instrument, stalled_share};
use ladder::search::{SearchConfig, SearchPolicy};
use ladder::sim::{SimConfig, simulate};

/// The default pair with `stall` on the scene `tests/data/NAME.toml`:
/// finish time (`None`: the step limit) and stalled share.
fn run_with(name: &str, stall: StallParams, step_limit: u64) -> (Option<u64>, f64) {
    let path = format!("{}/tests/data/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let s = file::load(std::path::Path::new(&path)).unwrap();
    let inst = &s.instance;
    let config = SearchConfig {
        stall,
        ..SearchConfig::default()
    };
    let mut a = SearchPolicy::new(config.clone(), inst.pair.robots[1].max_speed);
    let mut b = SearchPolicy::new(config, inst.pair.robots[0].max_speed);
    let sim = SimConfig {
        step_limit,
        ..SimConfig::default()
    };
    let (sum, trace) = simulate(inst, &sim, [&mut a, &mut b]).unwrap();
    let field = instrument(inst);
    let share = stalled_share(&field, &trace, &StallParams::default());
    (sum.outcome.finish_time(), share)
}

/// The default pair with `plain_hold` set on the door scene, escapes never
/// stopped (`tries` 0, as `plain_hold` was measured; with the default 4
/// both holds pass the door at 1288): finish time and stalled share.
fn run(hold: usize) -> (u64, f64) {
    let stall = StallParams {
        plain_hold: hold,
        tries: 0,
        ..StallParams::default()
    };
    let (finish, share) = run_with("door-jam", stall, 4000);
    (finish.expect("the pair reaches"), share)
}

/// At the door post the along-path reading promises a way through the post
/// and the pair jams (1324 steps, 11 % of them stalled, with `plain_hold`
/// 0, the default, and `tries` 0); read at the nodes for 32 steps after each stall, it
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

/// Wedged with robot A on a triangle and the ladder on a rectangle's
/// corner (seeded scene 513 of `unseen5`), escapes that never stop
/// (`tries` 0) drive a 2-cycle: the pair is still there at the step limit,
/// almost every step stalled. Stopping them after 4 in a row that end
/// stalled (the default) leaves the planner's learning to get the pair
/// out, and it reaches (1005 steps, 5.2 % stalled, in `ctg_study`).
#[test]
fn escapes_stop_after_failing_in_a_row_and_the_wedged_pair_gets_out() {
    assert_eq!(StallParams::default().tries, 4);
    let never = StallParams {
        tries: 0,
        ..StallParams::default()
    };
    let (cycle, cycle_share) = run_with("escape-cycle", never, 1500);
    assert!(
        cycle.is_none() && cycle_share > 0.5,
        "tries 0: {cycle:?}, {:.1} % stalled",
        100.0 * cycle_share
    );
    let (out, share) = run_with("escape-cycle", StallParams::default(), 1500);
    assert!(
        out.is_some_and(|t| t < 1100) && share < 0.1,
        "tries 4: {out:?}, {:.1} % stalled",
        100.0 * share
    );
}
