//! The claims of paper Sec. 3.2, checked with their tolerances.

use ladder::paper::sec3::{fig5_sweep, section3, summarize_fig5, trend_curves};
use ladder::policy::Alg1Params;

fn claim(id: &str) -> ladder::paper::sec3::Claim {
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
fn fig5_finish_time_falls_strictly_as_k_grows_where_the_bound_leaves_room() {
    // Paper Sec. 3.2: "the time decreases as k increases when alpha <= 60".
    let c = claim("fig5.trend");
    assert_eq!((c.paper, c.measured), (Some(1.0), 1.0));
    assert!(c.holds && c.as_expected());
    let rows = fig5_sweep(&Alg1Params::default()).unwrap();
    let curves = trend_curves(&rows);
    let keys: Vec<(f64, f64)> = curves
        .iter()
        .map(|c| (c[0].length, c[0].alpha_deg))
        .collect();
    assert_eq!(
        keys,
        [
            (200.0, 0.0),
            (200.0, 5.0),
            (200.0, 10.0),
            (200.0, 15.0),
            (400.0, 0.0)
        ]
    );
    for curve in &curves {
        let t: Vec<u64> = curve.iter().map(|r| r.finish_time.unwrap()).collect();
        assert_eq!(t.len(), 5);
        assert!(t.windows(2).all(|w| w[1] <= w[0]), "{t:?} rises");
        assert!(t[4] < t[0], "{t:?} never falls");
    }
    // The curves left out are exact-bound curves, some of them flat.
    let s = summarize_fig5(&rows);
    assert_eq!((s.trend_curves, s.trend_falling), (5, 5));
    assert_eq!(s.curves_60, 26);
    // alpha = 55 and 60 are flat at 201 (L = 200) and 401 (L = 400).
    assert_eq!(s.falling_60, 22);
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
