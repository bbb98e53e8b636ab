//! The claims of paper Sec. 3.2, checked with their tolerances.

use ladder::experiments::{fig5_sweep, section3, summarize_fig5};
use ladder::policy::Alg1Params;

fn claim(id: &str) -> ladder::experiments::Claim {
    let s = section3(&Alg1Params::default()).unwrap();
    s.claims.into_iter().find(|c| c.id == id).unwrap()
}

#[test]
fn alg1_finish_times_match_the_paper_within_two_percent() {
    for (id, paper) in [
        ("alg1.a30.L200.k1", 205.0),
        ("alg1.a30.L200.k3", 201.0),
        ("alg1.a30.L400.k1", 404.0),
        ("alg1.a30.L400.k3", 401.0),
    ] {
        let c = claim(id);
        assert_eq!(c.paper, Some(paper));
        assert!(
            (c.measured - paper).abs() <= 0.02 * paper,
            "{id}: measured {} vs paper {paper}",
            c.measured
        );
        assert!(c.holds);
    }
}

#[test]
fn alg1_finish_times_are_the_documented_reading() {
    // The reading documented in docs/reproduction.md gives exactly these.
    assert_eq!(claim("alg1.a30.L200.k1").measured, 207.0);
    assert_eq!(claim("alg1.a30.L200.k3").measured, 204.0);
    assert_eq!(claim("alg1.a30.L400.k1").measured, 407.0);
    assert_eq!(claim("alg1.a30.L400.k3").measured, 404.0);
}

#[test]
fn alg2_with_a_wrong_estimate_is_about_26_percent_slower() {
    let c = claim("alg2.fig6.ratio");
    assert!((c.measured - 1.26).abs() <= 0.08, "ratio {}", c.measured);
    assert!(c.measured > 1.0);
}

#[test]
fn fig5_finish_time_falls_as_k_grows_for_small_alpha() {
    let c = claim("fig5.trend");
    assert_eq!(c.measured, 1.0);
}

#[test]
fn fig5_sweep_never_exceeds_the_offset_limit_and_stays_near_the_bound() {
    let rows = fig5_sweep(&Alg1Params::default()).unwrap();
    assert_eq!(rows.len(), 190);
    for r in &rows {
        assert_eq!(r.outcome, "reached", "{r:?}");
        assert!(r.max_offset <= 10.0, "{r:?}");
        let t = r.finish_time.unwrap() as f64;
        assert!(t >= r.lower_bound - 1e-9, "{r:?} beats the lower bound");
    }
    let s = summarize_fig5(&rows);
    assert!(s.mean_ratio > 1.0 && s.mean_ratio < 1.05, "{s:?}");
}

#[test]
fn fig5_sweep_is_the_same_on_one_and_two_threads() {
    let on = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
            .install(|| fig5_sweep(&Alg1Params::default()).unwrap())
    };
    assert_eq!(on(1), on(2));
}
