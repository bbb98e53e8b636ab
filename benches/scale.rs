//! Criterion benches of the ladder on large maps (issue 13): how long the
//! default search robot takes to prepare (its heuristic, field and model,
//! built at its first decision) and to plan each move, on
//!
//! - `den520d-crossing` and `brc202d-crossing`, the shipped scenes on the
//!   two larger Moving AI maps (cell 10, ladder 60);
//! - `generated-2000`, a 2000 x 2000 cell map generated here (seeded, see
//!   [`generated_map`]; cell 1, so a 2000 x 2000 workspace whose corridors
//!   and doors a ladder of 60 between robots of radius 10 can pass), with
//!   about 10,000 rectangles.
//!
//! Groups:
//!
//! - `prepare/SCENE`: one iteration is a fresh robot's first decision
//!   (nothing else alive, so the cost-to-go field is built, not shared).
//! - `pair_bound/SCENE`: the bound a record of the harness holds
//!   (`ladder run SCENE --policy alg1 --step-limit 0` computes nothing else
//!   of substance).
//! - `per_move/SCENE`: the run of two default robots is recorded once and
//!   replayed to robot A by a fresh robot (which makes exactly robot A's
//!   decisions: checked) while another robot keeps the field alive, so the
//!   replay's first move shares it; that move is left out. Before the
//!   timing it prints each move's fastest of five replays (which other jobs
//!   on the machine skew far less than the mean): median, 99th percentile
//!   and maximum over the moves, and per expansion. One criterion iteration
//!   is a whole replay (the printed number of moves divides it).
//!
//! `cargo bench --bench scale`; one group: `cargo bench --bench scale -- prepare`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ladder::model::{PairState, Side};
use ladder::policy::Policy;
use ladder::scenario::file::{Scenario, builtin, parse_spec};
use ladder::search::{SearchConfig, SearchPolicy};
use ladder::sim::{SimConfig, simulate};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::path::Path;
use std::time::{Duration, Instant};

/// Replays of the fastest-per-move figures.
const FASTEST_OF: usize = 5;

/// A seeded `n x n` Moving AI map of square rooms and doors (`n` a
/// multiple of 200): rooms of 200 cells between walls 4 cells thick, one
/// door 40 cells wide in every wall between two rooms (at a seeded place),
/// six blocks of 8 to 24 cells a side in every room, and along every wall
/// debris of 1 to 3 cells a side every 4 to 10 cells, touching the wall or
/// up to 3 cells from it (none within 10 cells of a door). The centre of
/// the south-west room and of the north-east room stay clear (the start
/// and the goal of [`generated`]).
fn generated_map(n: usize, seed: u64) -> String {
    const ROOM: usize = 200;
    const WALL: usize = 4;
    const DOOR: usize = 40;
    assert!(n.is_multiple_of(ROOM) && n >= 2 * ROOM);
    let rooms = n / ROOM;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // Cell (x, y), y = 0 at the bottom (the map's last row).
    let mut blocked = vec![false; n * n];
    let fill = |x0: usize, x1: usize, y0: usize, y1: usize, b: &mut Vec<bool>| {
        for y in y0..y1.min(n) {
            for x in x0..x1.min(n) {
                b[y * n + x] = true;
            }
        }
    };
    // Doors: per wall line and room span, the door's first cell.
    let mut doors_v = vec![vec![0usize; rooms]; rooms]; // wall x = k * ROOM, span j
    let mut doors_h = vec![vec![0usize; rooms]; rooms]; // wall y = k * ROOM, span i
    for k in 1..rooms {
        for j in 0..rooms {
            doors_v[k][j] = j * ROOM + rng.random_range(30..ROOM - 30 - DOOR);
            doors_h[k][j] = j * ROOM + rng.random_range(30..ROOM - 30 - DOOR);
        }
    }
    for k in 1..rooms {
        let w0 = k * ROOM - WALL / 2;
        for j in 0..rooms {
            let (s0, s1) = (j * ROOM, (j + 1) * ROOM);
            let (d0, d1) = (doors_v[k][j], doors_v[k][j] + DOOR);
            fill(w0, w0 + WALL, s0, d0, &mut blocked);
            fill(w0, w0 + WALL, d1, s1, &mut blocked);
            let (d0, d1) = (doors_h[k][j], doors_h[k][j] + DOOR);
            fill(s0, d0, w0, w0 + WALL, &mut blocked);
            fill(d1, s1, w0, w0 + WALL, &mut blocked);
        }
    }
    let clear = |x: usize, y: usize| {
        let far = |cx: usize, cy: usize| x.abs_diff(cx) > 80 || y.abs_diff(cy) > 50;
        far(ROOM / 2, ROOM / 2) && far(n - ROOM / 2, n - ROOM / 2)
    };
    for ri in 0..rooms {
        for rj in 0..rooms {
            let (x0, y0) = (ri * ROOM + WALL, rj * ROOM + WALL);
            let inner = ROOM - 2 * WALL;
            // Six blocks, clear of the walls by 30 cells.
            for _ in 0..6 {
                let (w, h) = (rng.random_range(8..25), rng.random_range(8..25));
                let x = x0 + rng.random_range(30..inner - 30 - w);
                let y = y0 + rng.random_range(30..inner - 30 - h);
                if clear(x, y) && clear(x + w, y + h) {
                    fill(x, x + w, y, y + h, &mut blocked);
                }
            }
            // Debris along the four walls of the room.
            for side in 0..4 {
                let mut t = rng.random_range(0..8);
                while t < ROOM {
                    let (w, h) = (rng.random_range(1..4), rng.random_range(1..4));
                    let gap = rng.random_range(0..4);
                    let (x, y) = match side {
                        0 => (ri * ROOM + t, rj * ROOM + WALL / 2 + gap),
                        1 => (ri * ROOM + t, (rj + 1) * ROOM - WALL / 2 - gap - h),
                        2 => (ri * ROOM + WALL / 2 + gap, rj * ROOM + t),
                        _ => ((ri + 1) * ROOM - WALL / 2 - gap - w, rj * ROOM + t),
                    };
                    // Not within 10 cells of a door of this wall.
                    let near_door = match side {
                        0 if rj > 0 => doors_h[rj][ri],
                        1 if rj + 1 < rooms => doors_h[rj + 1][ri],
                        2 if ri > 0 => doors_v[ri][rj],
                        3 if ri + 1 < rooms => doors_v[ri + 1][rj],
                        _ => usize::MAX / 2,
                    };
                    let along = if side < 2 { x } else { y };
                    let off = along + 10 < near_door || along > near_door + DOOR + 10;
                    if off && clear(x, y) && x + w < n && y + h < n {
                        fill(x, x + w, y, y + h, &mut blocked);
                    }
                    t += rng.random_range(4..11);
                }
            }
        }
    }
    let mut text = format!("type octile\nheight {n}\nwidth {n}\nmap\n");
    for row in 0..n {
        let y = n - 1 - row;
        text.extend(
            blocked[y * n..(y + 1) * n]
                .iter()
                .map(|&b| if b { '@' } else { '.' }),
        );
        text.push('\n');
    }
    text
}

/// The generated map as a scenario: cell 1, ladder 60, from the centre of
/// the south-west room to the centre of the north-east room (18 doors at
/// least), the default search.
fn generated() -> Scenario {
    let map = generated_map(2000, 2026);
    let toml = r#"
name = "generated-2000"
description = "a generated 2000 x 2000 map of rooms and doors, cell 1, ladder 60"
ladder = 60.0
[workspace]
map = { file = "generated-2000.map", cell = 1.0 }
[start]
a = [70.0, 100.0]
b = [130.0, 100.0]
[goal]
a = [1870.0, 1900.0]
b = [1930.0, 1900.0]
[run]
policy = "lss-lrta:budget=16"
step_limit = 20000
"#;
    let file = Path::new("generated-2000.toml");
    parse_spec(toml, file)
        .and_then(|spec| spec.into_scenario_with(file, &|_| Ok(map.clone())))
        .expect("the generated scenario is valid")
}

fn scenes() -> Vec<Scenario> {
    let mut v: Vec<Scenario> = ["den520d-crossing", "brc202d-crossing"]
        .iter()
        .map(|n| builtin(n).expect("shipped").expect("valid"))
        .collect();
    v.push(generated());
    v
}

fn prepare(c: &mut Criterion) {
    let mut g = c.benchmark_group("prepare");
    g.sample_size(10);
    for s in scenes() {
        let inst = s.instance.clone();
        let obs_state = inst.start;
        g.bench_with_input(BenchmarkId::from_parameter(&s.name), &s.name, |bench, _| {
            bench.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    let mut robot = SearchPolicy::new(SearchConfig::default(), 1.0);
                    let obs = inst.observe(Side::A, &obs_state, 0);
                    let t0 = Instant::now();
                    black_box(robot.decide(&obs));
                    total += t0.elapsed();
                }
                total
            })
        });
        eprintln!(
            "{}: {} obstacles, workspace {:?}",
            s.name,
            inst.world.obstacles.len(),
            inst.world.bounds.map(|b| b.max - b.min)
        );
        // What the field's build did (a focused build settles only the
        // band of routes from the start, `CtgParams::focus`).
        let mut robot = SearchPolicy::new(SearchConfig::default(), 1.0);
        robot.decide(&inst.observe(Side::A, &obs_state, 0));
        if let Some(st) = robot.field().map(|f| *f.stats()) {
            eprintln!(
                "{}: field cell {:.2}, {} nodes reached ({} by the estimate towards the start), \
                 band bound {:.1} (0: the whole lattice), {} slack evaluations",
                s.name, st.cell, st.reached, st.estimate_settled, st.focus_bound, st.slack_evals
            );
        }
    }
    g.finish();
}

fn pair_bound(c: &mut Criterion) {
    let mut g = c.benchmark_group("pair_bound");
    g.sample_size(10);
    for s in scenes() {
        let inst = s.instance.clone();
        g.bench_with_input(BenchmarkId::from_parameter(&s.name), &s.name, |bench, _| {
            bench.iter(|| ladder::bench::bounds(&inst, &SimConfig::default()))
        });
    }
    g.finish();
}

/// What the per-move bench of one scene prepares once: the recorded
/// states, and the robot of the run, kept alive so that every replay
/// shares its cost-to-go field.
struct Replay {
    states: Vec<(PairState, u64)>,
    _alive: SearchPolicy,
}

/// Runs the scene with two default robots, checks that a fresh robot
/// replaying robot A's observations decides as robot A did, and prints the
/// fastest-of-[`FASTEST_OF`] figures per move.
fn record(name: &str, inst: &ladder::sim::Instance, step_limit: u64) -> Replay {
    let config = SimConfig {
        step_limit,
        ..SimConfig::default()
    };
    let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
    let (sum, trace) = simulate(inst, &config, [&mut a, &mut b]).unwrap();
    let steps = &trace.steps[..trace.steps.len() - 1];
    let states: Vec<(PairState, u64)> = steps
        .iter()
        .map(|s| (PairState { pos: s.pos }, s.t))
        .collect();
    let expansions: u64 = a
        .planning_stats()
        .map_or(0, |p| p.expansions()[1..].iter().sum());
    let mut fastest = vec![Duration::MAX; states.len()];
    for rep in 0..FASTEST_OF {
        let mut robot = SearchPolicy::new(SearchConfig::default(), 1.0);
        for (k, ((s, t), st)) in states.iter().zip(steps).enumerate() {
            let obs = inst.observe(Side::A, s, *t);
            let t0 = Instant::now();
            let v = robot.decide(&obs);
            fastest[k] = fastest[k].min(t0.elapsed());
            if rep == 0 {
                assert_eq!(v, st.vel[0], "t = {t}: the replay differs from the run");
            }
        }
    }
    let mut ms: Vec<f64> = fastest[1..].iter().map(|d| d.as_secs_f64() * 1e3).collect();
    let total: f64 = ms.iter().sum();
    ms.sort_by(f64::total_cmp);
    let n = ms.len();
    eprintln!(
        "{name}: {:?} ({n} moves, {expansions} expansions after the first); fastest of \
         {FASTEST_OF} per move: median {:.3} ms, 99th percentile {:.3} ms, max {:.3} ms, \
         mean {:.3} ms, {:.2} us per expansion",
        sum.outcome,
        ms[n / 2],
        ms[(n * 99).div_ceil(100) - 1],
        ms[n - 1],
        total / n as f64,
        total * 1e3 / expansions.max(1) as f64,
    );
    Replay { states, _alive: a }
}

fn per_move(c: &mut Criterion) {
    let mut g = c.benchmark_group("per_move");
    g.sample_size(10);
    for s in scenes() {
        let inst = s.instance.clone();
        let step_limit = s.run.step_limit.unwrap_or(20_000);
        // Recorded on the first call only (criterion calls the routine
        // again for the warm-up and the samples), and only for a scene
        // the filter selects.
        let mut replay: Option<Replay> = None;
        g.bench_function(BenchmarkId::from_parameter(&s.name), |bench| {
            let states = &replay
                .get_or_insert_with(|| record(&s.name, &inst, step_limit))
                .states;
            bench.iter_custom(|iters| {
                let mut timed = Duration::ZERO;
                for _ in 0..iters {
                    let mut robot = SearchPolicy::new(SearchConfig::default(), 1.0);
                    let (s0, t0) = &states[0];
                    black_box(robot.decide(&inst.observe(Side::A, s0, *t0)));
                    for (s, t) in &states[1..] {
                        let obs = inst.observe(Side::A, s, *t);
                        let start = Instant::now();
                        black_box(robot.decide(&obs));
                        timed += start.elapsed();
                    }
                }
                timed
            });
        });
    }
    g.finish();
}

criterion_group!(benches, prepare, pair_bound, per_move);
criterion_main!(benches);
