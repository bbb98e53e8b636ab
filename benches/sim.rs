//! Criterion benches of the simulator and ALG1 (issue 2): one step, and the
//! whole Fig. 5 sweep (run in parallel with rayon).

use criterion::{Criterion, criterion_group, criterion_main};
use ladder::model::Side;
use ladder::paper::sec3::{alg1_pair, fig5_sweep};
use ladder::policy::{Alg1Params, Policy};
use ladder::scenario::Fig2;
use ladder::sim::{NoObserver, SimConfig, run};
use std::hint::black_box;

fn one_step(c: &mut Criterion) {
    let f = Fig2::paper(30.0, 200.0, 3.0);
    let inst = f.instance().unwrap();
    let (mut a, mut b) = alg1_pair(&f, &Alg1Params::default());
    c.bench_function("alg1_decide_both_robots", |bench| {
        bench.iter(|| {
            let oa = inst.observe(Side::A, black_box(&inst.start), 0);
            let ob = inst.observe(Side::B, black_box(&inst.start), 0);
            black_box((a.decide(&oa), b.decide(&ob)))
        })
    });
    let one = SimConfig {
        step_limit: 1,
        ..SimConfig::default()
    };
    c.bench_function("sim_one_step_alg1", |bench| {
        bench.iter(|| {
            let sum = run(black_box(&inst), &one, [&mut a, &mut b], &mut NoObserver).unwrap();
            assert_eq!(sum.steps, 1);
            sum
        })
    });
}

fn sweep(c: &mut Criterion) {
    let mut g = c.benchmark_group("fig5");
    g.sample_size(10);
    g.bench_function("fig5_sweep_190_runs", |bench| {
        bench.iter(|| {
            let rows = fig5_sweep(&Alg1Params::default()).unwrap();
            assert_eq!(rows.len(), 190);
            rows
        })
    });
    g.finish();
}

criterion_group!(benches, one_step, sweep);
criterion_main!(benches);
