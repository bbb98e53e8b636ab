//! Benches of paper Sec. 4: one ALG3 step, and the whole success-rate study.
//!
//! `cargo bench --bench alg3` (the study bench takes about two minutes on
//! two cores: ten samples of 3000 runs, each checking the five claims).
//! Medians measured on the shared two-core machine: one ALG3 step 1.36 us,
//! the whole study 11.7 s.

use criterion::{Criterion, criterion_group, criterion_main};
use ladder::model::{PairState, Point, Side};
use ladder::paper::sec4::{StudyParams, Variant, run_study, section4_claims, success_table};
use ladder::policy::alg3::{Alg3, Alg3Params};
use ladder::policy::{Observation, Policy};
use ladder::scenario::corridor::Corridor;
use std::hint::black_box;

fn alg3_step(c: &mut Criterion) {
    let corridor = Corridor::default();
    let world = corridor.world();
    let params = Alg3Params::default();
    let mut policy = Alg3::for_corridor(
        "out-low-high-nonlinear".parse().unwrap(),
        &corridor,
        &params,
    );
    // The rear robot at the 45-degree moment: walls near the disk and the
    // ladder, so every term of c is computed.
    let s = PairState::new(Point::new(360.0, 176.0), Point::new(26.0, -158.0));
    let l = 470.0;
    let obs = Observation {
        t: 600,
        side: Side::B,
        position: s.pos[1],
        goal: Point::new(650.0, 160.0),
        max_speed: 1.0,
        radius: 10.0,
        offset: s.offset_vector(Side::B, l),
        partner_position: s.pos[0],
        partner_goal: Point::new(1050.0, 160.0),
        ladder_length: l,
        world: &world,
    };
    let v = policy.decide(&obs);
    assert!(v.norm() <= 1.0 + 1e-12);
    c.bench_function("alg3_step", |b| b.iter(|| policy.decide(black_box(&obs))));
}

fn study(c: &mut Criterion) {
    let params = StudyParams::default();
    let mut g = c.benchmark_group("study");
    g.sample_size(10);
    g.warm_up_time(std::time::Duration::from_millis(1));
    g.bench_function("section4_3000_runs", |b| {
        b.iter(|| {
            let records = run_study(&params, &Variant::ALL).unwrap();
            assert_eq!(records.len(), 3000);
            let claims = section4_claims(&success_table(&records), &[params.seed]);
            assert!(claims.iter().all(|c| c.as_expected()));
            claims
        })
    });
    g.finish();
}

criterion_group!(benches, alg3_step, study);
criterion_main!(benches);
