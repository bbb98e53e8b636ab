//! `Domain::successors_keyed`: a domain that gives its successors' keys
//! gets the same searches, and the A* engine uses the keys it gives instead
//! of calling `Domain::key` on each successor.

mod common;

use common::Grid;
use planners::{Domain, LssLrta, RealTimePlanner, Successor, Unlimited, astar};
use std::cell::Cell;

/// The grid, counting the calls of `key`, optionally giving the keys with
/// the successors (or, to check the engine's check, wrong ones).
struct Keyed<'a> {
    grid: &'a Grid,
    give: Give,
    key_calls: Cell<usize>,
}

#[derive(Clone, Copy, PartialEq)]
enum Give {
    Nothing,
    Keys,
    WrongKeys,
}

impl Domain for Keyed<'_> {
    type State = (i32, i32);
    type Key = (i32, i32);
    type Action = u8;
    fn key(&self, s: &(i32, i32)) -> (i32, i32) {
        self.key_calls.set(self.key_calls.get() + 1);
        self.grid.key(s)
    }
    fn successors(&self, s: &(i32, i32), out: &mut Vec<Successor<(i32, i32), u8>>) {
        self.grid.successors(s, out);
    }
    fn is_goal(&self, s: &(i32, i32)) -> bool {
        self.grid.is_goal(s)
    }
    fn successors_keyed(
        &self,
        s: &(i32, i32),
        out: &mut Vec<Successor<(i32, i32), u8>>,
        keys: &mut Vec<(i32, i32)>,
    ) -> bool {
        self.grid.successors(s, out);
        match self.give {
            Give::Nothing => return false,
            Give::Keys => keys.extend(out.iter().map(|x| self.grid.key(&x.state))),
            Give::WrongKeys => keys.extend(out.iter().map(|x| (x.state.0 + 1, x.state.1))),
        }
        true
    }
}

const ROWS: [&str; 7] = [
    "S.....#.....",
    ".####.#.###.",
    ".#....#...#.",
    ".#.######.#.",
    ".#........#.",
    ".##########.",
    "...........G",
];

#[test]
fn given_keys_give_the_same_searches_without_calls_of_key() {
    let (grid, start) = Grid::parse(&ROWS);
    let run = |give: Give| {
        let d = Keyed {
            grid: &grid,
            give,
            key_calls: Cell::new(0),
        };
        let plan = astar(&d, start, &|s: &(i32, i32)| grid.octile(s));
        let astar_calls = d.key_calls.get();
        let mut lss = LssLrta::new(4);
        let mut at = start;
        let mut moves = Vec::new();
        for _ in 0..200 {
            if d.is_goal(&at) {
                break;
            }
            let p = lss.next_action(&d, &at, &|s: &(i32, i32)| grid.octile(s), &mut Unlimited);
            let a = p.actions[0];
            let mut out = Vec::new();
            d.successors(&at, &mut out);
            at = out
                .iter()
                .find(|x| x.action == a)
                .expect("a successor")
                .state;
            moves.push(at);
        }
        (plan, moves, astar_calls)
    };
    let (plain, plain_moves, plain_calls) = run(Give::Nothing);
    let (keyed, keyed_moves, keyed_calls) = run(Give::Keys);
    assert_eq!(plain.actions, keyed.actions);
    assert_eq!(plain.cost, keyed.cost);
    assert_eq!(plain.stats, keyed.stats);
    assert!(!plain_moves.is_empty() && d_is_goal(&grid, plain_moves.last()));
    assert_eq!(plain_moves, keyed_moves);
    // In A*, without keys every generated successor is keyed by a call;
    // with them only the root is (and, in debug builds, the engine checks
    // each key given with a call). LSS-LRTA* also keys states itself, for
    // its learned values.
    assert!(
        plain_calls > 2 * plain.stats.expanded as usize,
        "{plain_calls}"
    );
    if cfg!(debug_assertions) {
        assert_eq!(keyed_calls, plain_calls);
    } else {
        assert!(
            keyed_calls * 10 < plain_calls,
            "{keyed_calls} of {plain_calls}"
        );
    }
}

fn d_is_goal(grid: &Grid, s: Option<&(i32, i32)>) -> bool {
    s.is_some_and(|s| grid.is_goal(s))
}

/// Debug builds (the tests' profile) check every key given against
/// `Domain::key`.
#[cfg(debug_assertions)]
#[test]
#[should_panic(expected = "a key other than Domain::key's")]
fn wrong_keys_are_caught_in_debug_builds() {
    let (grid, start) = Grid::parse(&ROWS);
    let d = Keyed {
        grid: &grid,
        give: Give::WrongKeys,
        key_calls: Cell::new(0),
    };
    astar(&d, start, &|s: &(i32, i32)| grid.octile(s));
}
