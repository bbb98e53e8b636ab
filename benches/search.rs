//! Criterion benches of real-time search for the ladder pair: the planning
//! time of one move of the default configuration (distributed LSS-LRTA*,
//! 16 expansions) on `fig8`, over the states of a whole run, and a whole
//! `fig8` run.

use criterion::{Criterion, criterion_group, criterion_main};
use ladder::model::{PairState, Side};
use ladder::policy::Policy;
use ladder::search::{SearchConfig, SearchPolicy, scenarios};
use ladder::sim::{SimConfig, simulate};
use std::hint::black_box;

fn per_move(c: &mut Criterion) {
    let inst = scenarios::fig8();
    let config = SimConfig {
        step_limit: 3_000,
        ..SimConfig::default()
    };
    let mut a = SearchPolicy::new(SearchConfig::default(), 1.0);
    let mut b = SearchPolicy::new(SearchConfig::default(), 1.0);
    let (sum, trace) = simulate(&inst, &config, [&mut a, &mut b]).unwrap();
    assert!(sum.outcome.finish_time().is_some(), "{:?}", sum.outcome);
    let states: Vec<PairState> = trace
        .steps
        .iter()
        .map(|s| PairState { pos: s.pos })
        .collect();
    // One robot planning along the states of the run, in order, as it would.
    let mut robot = SearchPolicy::new(SearchConfig::default(), 1.0);
    let mut i = 0usize;
    c.bench_function("fig8_default_search_one_move", |bench| {
        bench.iter(|| {
            let s = &states[i % states.len()];
            i += 1;
            let obs = inst.observe(Side::A, s, i as u64);
            black_box(robot.decide(&obs))
        })
    });
}

fn whole_run(c: &mut Criterion) {
    let inst = scenarios::fig8();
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
