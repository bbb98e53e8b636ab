//! End-to-end tests of the `ladder` binary.

mod common;
use common::ladder;

#[test]
fn reproduce_prints_every_claim_and_they_hold() {
    let (code, out, _) = ladder(&["reproduce", "--sections", "sec3,sec4"]);
    assert_eq!(code, 0, "{out}");
    for id in [
        "alg1.a30.L200.k1",
        "alg1.a30.L200.k3",
        "alg1.a30.L400.k1",
        "alg1.a30.L400.k3",
        "alg2.fig6.ratio",
        "fig5.trend",
    ] {
        let line = out
            .lines()
            .find(|l| l.starts_with(id))
            .unwrap_or_else(|| panic!("{id} missing:\n{out}"));
        assert!(line.ends_with("yes"), "{line}");
    }
}

#[test]
fn reproduce_json_has_the_documented_fields() {
    let (code, out, _) = ladder(&["reproduce", "--json", "--sections", "sec3"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let claims = v.as_array().unwrap();
    assert!(claims.len() >= 6);
    for c in claims {
        for field in ["id", "paper", "measured", "tolerance", "holds"] {
            assert!(c.get(field).is_some(), "{field} missing in {c}");
        }
    }
}

#[test]
/// The whole main job, once: every claim of every section holds, and the
/// tables and figures are written.
fn reproduce_out_writes_tables_and_figures() {
    let dir = std::env::temp_dir().join(format!("ladder-cli-test-{}", std::process::id()));
    let (code, out, err) = ladder(&["reproduce", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}\n{out}");
    for id in [
        "search.fig8.success",
        "search.fig8-rotate.success",
        "search.corridor.max_ladder",
        "search.fig5.mean_ratio",
        "search.fig5.at_most_alg1",
        "search.fig6.unknown_speed",
    ] {
        let line = out
            .lines()
            .find(|l| l.starts_with(id))
            .unwrap_or_else(|| panic!("{id} missing:\n{out}"));
        assert!(line.ends_with("yes"), "{line}");
    }
    for f in [
        "search_vs_vector.jsonl",
        "search_fig5.csv",
        "search_fig8.svg",
        "search_fig8-rotate.svg",
        "search_corridor-500.svg",
        "claims.csv",
        "fig5.csv",
        "fig5_L200.svg",
        "fig3_L200.svg",
        "fig4_L400.svg",
        "fig6_alg2.svg",
    ] {
        let content = std::fs::read_to_string(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(!content.is_empty());
    }
    let fig5 = std::fs::read_to_string(dir.join("fig5.csv")).unwrap();
    assert_eq!(fig5.lines().count(), 191);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn run_json_reports_the_outcome() {
    let dir = std::env::temp_dir().join(format!("ladder-cli-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("run.svg");
    let (code, out, err) = ladder(&[
        "run",
        "--alpha",
        "30",
        "--length",
        "400",
        "--k",
        "3",
        "--json",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["outcome"], "reached");
    assert_eq!(v["finish_time"], 404);
    assert_eq!(v["steps"], 404);
    assert!(v["max_offset"].as_f64().unwrap() < 10.0);
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn run_alg2_with_a_wrong_estimate_is_slower() {
    let (_, out1, _) = ladder(&["run", "--k", "0.3333333333333333", "--json"]);
    let (_, out2, _) = ladder(&[
        "run",
        "--k",
        "0.3333333333333333",
        "--policy",
        "alg2",
        "--estimate",
        "3",
        "--json",
    ]);
    let t1 = serde_json::from_str::<serde_json::Value>(&out1).unwrap()["finish_time"]
        .as_u64()
        .unwrap();
    let t2 = serde_json::from_str::<serde_json::Value>(&out2).unwrap()["finish_time"]
        .as_u64()
        .unwrap();
    assert!(t2 > t1, "{t2} <= {t1}");
}

#[test]
fn bad_input_is_a_clear_error_with_exit_code_2() {
    for (args, message) in [
        (
            vec!["run", "--k", "-1"],
            "error: --k: expected a finite number > 0, got -1",
        ),
        (
            vec!["run", "--k", "NaN"],
            "error: --k: expected a finite number > 0, got NaN",
        ),
        (
            vec!["run", "--alpha", "200"],
            "error: --alpha: expected degrees in [0, 180], got 200",
        ),
        (
            vec!["run", "--alpha", "-5"],
            "error: --alpha: expected degrees in [0, 180], got -5",
        ),
        (
            vec!["run", "--ladder", "0"],
            "error: --ladder: expected a finite number > 0, got 0",
        ),
        (
            vec!["run", "--length", "inf"],
            "error: --l: expected a finite number >= 0, got inf",
        ),
        (
            vec!["run", "--policy", "alg2", "--estimate", "0"],
            "error: --estimate: expected a finite number > 0, got 0",
        ),
        (
            vec!["run", "--slip", "1.5"],
            "error: --slip: expected a number in [0, 1], got 1.5",
        ),
        (
            vec!["run", "--s", "-0.1"],
            "error: --s: expected a finite number >= 0, got -0.1",
        ),
    ] {
        let (code, out, err) = ladder(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?} printed {out}");
        assert_eq!(err.trim(), message, "{args:?}");
    }
    let (code, _, err) = ladder(&["run", "--k", "abc"]);
    assert_eq!(code, 2);
    assert!(err.contains("--k"), "{err}");
}
