//! The success-rate study of paper Sec. 4.
//!
//! The dev profile is slow for 3000 runs, so the claims are tested on the
//! three lengths they name (100 pairs each, 900 runs) and the trend on a
//! 25-pair subset over all ten lengths; the whole study runs in
//! `cargo run --release --example study` and in the `study` bench.

use ladder::paper::sec4::{
    CLAIM_CELLS, StudyParams, Variant, fig7, run_study, section4, section4_claims, success_table,
    variant_pairs,
};

fn with_threads<T: Send>(n: usize, f: impl FnOnce() -> T + Send) -> T {
    rayon::ThreadPoolBuilder::new()
        .num_threads(n)
        .build()
        .unwrap()
        .install(f)
}

#[test]
fn study_is_deterministic_for_a_seed_on_any_thread_count() {
    let params = StudyParams {
        pairs: 12,
        lengths: vec![470.0, 480.0],
        ..StudyParams::default()
    };
    let one = with_threads(1, || run_study(&params, &Variant::ALL).unwrap());
    let two = with_threads(2, || run_study(&params, &Variant::ALL).unwrap());
    assert_eq!(one, two);
    assert_eq!(one, run_study(&params, &Variant::ALL).unwrap());
    let other = StudyParams {
        seed: 99,
        ..params.clone()
    };
    assert_ne!(
        variant_pairs(&params, Variant::All),
        variant_pairs(&other, Variant::All)
    );
}

#[test]
fn pairs_are_reused_across_lengths_and_noin_variants_share_them() {
    let p = StudyParams::default();
    let recs = run_study(
        &StudyParams {
            pairs: 5,
            lengths: vec![400.0, 490.0],
            ..p.clone()
        },
        &[Variant::NoIn, Variant::NoInEvenHigher],
    )
    .unwrap();
    let names = |v: Variant, l: f64| -> Vec<(String, String)> {
        recs.iter()
            .filter(|r| r.variant == v && r.ladder == l)
            .map(|r| (r.front.clone(), r.rear.clone()))
            .collect()
    };
    assert_eq!(names(Variant::NoIn, 400.0), names(Variant::NoIn, 490.0));
    assert_eq!(
        names(Variant::NoIn, 400.0),
        names(Variant::NoInEvenHigher, 490.0)
    );
    assert!(
        variant_pairs(&p, Variant::NoIn)
            .iter()
            .all(|(f, r)| f.to_string().split('-').next() != Some("in")
                && r.to_string().split('-').next() != Some("in"))
    );
}

#[test]
fn success_rates_fall_as_the_ladder_grows() {
    let params = StudyParams {
        pairs: 25,
        ..StudyParams::default()
    };
    let table = success_table(&run_study(&params, &Variant::ALL).unwrap());
    assert_eq!(table.len(), 30);
    for v in Variant::ALL {
        let rates: Vec<f64> = table
            .iter()
            .filter(|r| r.variant == v)
            .map(|r| r.rate)
            .collect();
        assert!(
            rates.windows(2).all(|w| w[1] <= w[0]),
            "{}: {rates:?}",
            v.id()
        );
        assert!(rates[0] > rates[9] + 0.5, "{}: {rates:?}", v.id());
    }
    for row in &table {
        let failures = row.offset + row.robot_wall + row.ladder_wall + row.step_limit;
        assert_eq!(
            failures as f64,
            ((1.0 - row.rate) * row.runs as f64).round()
        );
    }
}

#[test]
fn section4_claims_come_out_as_calibrated_on_the_calibration_seed() {
    // Seed 4 is where the constants were fitted (docs/alg3-calibration.md);
    // the claims themselves are measured on seeds 100..109 (`section4`,
    // checked end to end in tests/cli.rs).
    let params = StudyParams {
        lengths: vec![400.0, 480.0, 490.0],
        ..StudyParams::default()
    };
    assert_eq!(params.seed, 4);
    let table = success_table(&run_study(&params, &Variant::ALL).unwrap());
    let claims = section4_claims(&table, &[4]);
    let ids: Vec<&str> = claims.iter().map(|c| c.id.as_str()).collect();
    assert_eq!(
        ids,
        [
            "alg3.l400.all",
            "alg3.l480.all",
            "alg3.l480.noin",
            "alg3.l480.noin_gain",
            "alg3.l480.noin.higher",
            "alg3.l490.all"
        ]
    );
    for c in &claims {
        assert!(
            c.as_expected(),
            "{}: paper {:?}, measured {}, {}",
            c.id,
            c.paper,
            c.measured,
            c.verdict()
        );
    }
    let gain = &claims[3];
    assert!(!gain.holds && gain.measured < 0.1, "{gain:?}");
}

#[test]
fn section4_claims_are_means_over_the_claim_seeds_with_their_spread() {
    let params = StudyParams {
        pairs: 6,
        lengths: vec![480.0],
        claim_seeds: vec![100, 101, 102],
        ..StudyParams::default()
    };
    let s = section4(&params).unwrap();
    assert_eq!(s.table_seed, 100);
    // The table: every variant at the lengths asked for, on the first claim
    // seed, plus the claim cells it lacks.
    assert!(s.table.iter().all(|r| r.seed == 100 && r.runs == 6));
    assert_eq!(s.table.len(), 3 + 2);
    // The claim cells on every claim seed, drawn apart for each seed.
    assert_eq!(s.claim_rows.len(), 3 * CLAIM_CELLS.len());
    assert_eq!(s.records.len(), 6 * (5 + 2 * CLAIM_CELLS.len()));
    let seed_pairs = |seed| {
        variant_pairs(
            &StudyParams {
                seed,
                ..params.clone()
            },
            Variant::All,
        )
    };
    assert_ne!(seed_pairs(100), seed_pairs(101));
    for (id, v, l) in [
        ("alg3.l400.all", Variant::All, 400.0),
        ("alg3.l480.noin", Variant::NoIn, 480.0),
        ("alg3.l490.all", Variant::All, 490.0),
    ] {
        let per_seed: Vec<f64> = [100, 101, 102]
            .iter()
            .map(|&seed| {
                s.claim_rows
                    .iter()
                    .find(|r| r.seed == seed && r.variant == v && r.ladder == l)
                    .unwrap()
                    .rate
            })
            .collect();
        let c = s.claims.iter().find(|c| c.id == id).unwrap();
        let mean = per_seed.iter().sum::<f64>() / 3.0;
        assert!(
            (c.measured - mean).abs() < 1e-12,
            "{id}: {c:?} vs {per_seed:?}"
        );
        let lo = per_seed.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = per_seed.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        assert_eq!(c.spread, Some([lo, hi]), "{id}");
    }
    let rate = |seed, v| {
        s.claim_rows
            .iter()
            .find(|r| r.seed == seed && r.variant == v && r.ladder == 480.0)
            .unwrap()
            .rate
    };
    let gains: Vec<f64> = [100, 101, 102]
        .iter()
        .map(|&seed| rate(seed, Variant::NoIn) - rate(seed, Variant::All))
        .collect();
    let gain = s
        .claims
        .iter()
        .find(|c| c.id == "alg3.l480.noin_gain")
        .unwrap();
    assert!((gain.measured - gains.iter().sum::<f64>() / 3.0).abs() < 1e-12);
    assert_eq!(gain.paper, Some(0.25));
    assert!(matches!(
        gain.expected,
        ladder::paper::sec3::Expected::Deviates(_)
    ));
}

#[test]
fn fig7_run_goes_round_the_corner() {
    let f = fig7(&StudyParams::default(), 460.0).unwrap();
    assert!(
        f.summary.outcome.finish_time().is_some(),
        "{}",
        f.summary.outcome
    );
    assert!(f.summary.max_offset <= 10.0);
    assert_eq!(f.walls.len(), 5);
    assert!(f.paths.iter().all(|p| p.len() > 50));
    let last = f.trace.steps.last().unwrap();
    assert!(last.pos.iter().all(|p| p.x >= 220.0));
}

#[test]
fn known_trap_fast_low_reaction_leader_with_slow_partner() {
    // A fast robot with low reaction leading a slow one settles at |o| = 10
    // on a straight (2 (1 - 0.5 |o| / 10) = 1); in the turn the equilibrium
    // moves above 10. The offset guard of c keeps it below 10; without it
    // the pair fails by offset (docs/alg3-calibration.md, item 1).
    use ladder::paper::sec4::{Failure, study_run};
    use ladder::policy::alg3::Alg3Params;
    use ladder::scenario::corridor::Corridor;
    let front = "middle-high-high-low".parse().unwrap();
    let rear = "middle-low-high-high".parse().unwrap();
    let c = Corridor::default();
    let guarded = study_run(&c, &Alg3Params::default(), front, rear, 400.0, 6000).unwrap();
    assert!(
        guarded.outcome.finish_time().is_some(),
        "{}",
        guarded.outcome
    );
    assert!(guarded.max_offset <= 10.0);
    let off = Alg3Params {
        offset_guard: 10.0,
        ..Alg3Params::default()
    };
    let unguarded = study_run(&c, &off, front, rear, 400.0, 6000).unwrap();
    assert_eq!(Failure::of(&unguarded.outcome), Some(Failure::Offset));
    assert!(
        unguarded.max_offset < 10.2,
        "only just above 10: {}",
        unguarded.max_offset
    );
}
