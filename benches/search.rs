//! Criterion benches of real-time search for the ladder pair: the planning
//! time of one move of the default configuration (distributed LSS-LRTA*,
//! 16 expansions) on `fig8`, over the states of a whole run, and a whole
//! `fig8` run.
//!
//! The per-move bench replays the recorded run to one robot, robot A, state
//! by state, as it saw them. Each replay starts with a fresh robot: a robot
//! that kept its memory across the wrap from the goal back to the start
//! would see its partner jump about 400 units, revise its belief of the
//! partner's speed to that (the default adapts the belief), and plan the
//! rest with it; and what it learned in one pass would change its plans in
//! the next. A fresh robot per replay makes exactly the decisions robot A
//! made in the run (checked before the timing). One iteration replays the
//! whole run; its first move, which also builds the robot's model,
//! heuristic and planner, is left out of the timing (as that construction
//! is of the harness's planning times), so the time per move is an
//! iteration's time over the other moves (criterion's throughput). Before
//! the timing the bench also prints each move's fastest of five replays,
//! averaged over the moves, which other jobs on the machine skew far less.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ladder::model::{PairState, Side};
use ladder::policy::Policy;
use ladder::scenario::file;
use ladder::search::{SearchConfig, SearchPolicy};
use ladder::sim::{SimConfig, simulate};
use std::hint::black_box;
use std::time::{Duration, Instant};

/// Replays of the fastest-per-move figure.
const FASTEST_OF: usize = 5;

fn per_move(c: &mut Criterion) {
    let inst = file::named("fig8").unwrap().instance;
    let config = SimConfig {
        step_limit: 3_000,
        ..SimConfig::default()
    };
    let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
    let (sum, trace) = simulate(&inst, &config, [&mut a, &mut b]).unwrap();
    assert!(sum.outcome.finish_time().is_some(), "{:?}", sum.outcome);
    // The instants at which the robots decided (not the final one).
    let steps = &trace.steps[..trace.steps.len() - 1];
    let states: Vec<(PairState, u64)> = steps
        .iter()
        .map(|s| (PairState { pos: s.pos }, s.t))
        .collect();
    // A fresh robot replaying the states decides exactly as robot A did.
    let mut check = SearchPolicy::new(SearchConfig::default(), 1.0);
    for (st, (s, t)) in steps.iter().zip(&states) {
        let v = check.decide(&inst.observe(Side::A, s, *t));
        assert_eq!(v, st.vel[0], "t = {t}: the replay differs from the run");
    }
    assert_eq!(check.belief_revisions(), a.belief_revisions());
    // Each move's fastest of a few replays (a preemption by another job only
    // slows a move down), averaged over the moves: a figure that other jobs
    // on the machine skew far less than criterion's.
    let mut fastest = vec![Duration::MAX; states.len()];
    for _ in 0..FASTEST_OF {
        let mut robot = SearchPolicy::new(SearchConfig::default(), 1.0);
        for (k, (s, t)) in states.iter().enumerate() {
            let obs = inst.observe(Side::A, s, *t);
            let t0 = Instant::now();
            black_box(robot.decide(&obs));
            fastest[k] = fastest[k].min(t0.elapsed());
        }
    }
    let mean =
        fastest[1..].iter().map(Duration::as_secs_f64).sum::<f64>() / (states.len() - 1) as f64;
    eprintln!(
        "fig8 per move: fastest of {FASTEST_OF} replays, mean over {} moves: {:.3} ms",
        states.len() - 1,
        mean * 1e3
    );
    // One iteration is one replay of the whole run by a fresh robot; the
    // throughput is its moves, so that the time per move is the time of an
    // iteration over `moves`, the mean over exactly the moves of the run.
    let moves = states.len() - 1;
    let mut g = c.benchmark_group("fig8_per_move");
    g.sample_size(10);
    g.throughput(Throughput::Elements(moves as u64));
    g.bench_function("fig8_default_search_replay", |bench| {
        bench.iter_custom(|iters| {
            let mut timed = Duration::ZERO;
            for _ in 0..iters {
                let mut robot = SearchPolicy::new(SearchConfig::default(), 1.0);
                let (s, t) = &states[0];
                black_box(robot.decide(&inst.observe(Side::A, s, *t)));
                for (s, t) in &states[1..] {
                    let obs = inst.observe(Side::A, s, *t);
                    let t0 = Instant::now();
                    black_box(robot.decide(&obs));
                    timed += t0.elapsed();
                }
            }
            timed
        })
    });
    g.finish();
}

fn whole_run(c: &mut Criterion) {
    let inst = file::named("fig8").unwrap().instance;
    let config = SimConfig {
        step_limit: 3_000,
        ..SimConfig::default()
    };
    let mut g = c.benchmark_group("fig8_run");
    g.sample_size(10);
    g.bench_function("fig8_default_search_whole_run", |bench| {
        bench.iter(|| {
            let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
            let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
            let (sum, _) = simulate(&inst, &config, [&mut a, &mut b]).unwrap();
            assert!(sum.outcome.finish_time().is_some());
            sum
        })
    });
    g.finish();
}

criterion_group!(benches, per_move, whole_run);
criterion_main!(benches);
