//! End-to-end tests of the `ladder` binary.

mod common;
use common::ladder;

#[test]
fn reproduce_sec3_prints_every_claim_with_its_bar_and_they_hold() {
    let (code, out, _) = ladder(&["reproduce", "--sections", "sec3"]);
    assert_eq!(code, 0, "{out}");
    for (id, bar) in [
        ("alg1.a30.L200.k1", "2%"),
        ("alg1.a30.L200.k3", "2%"),
        ("alg1.a30.L400.k1", "2%"),
        ("alg1.a30.L400.k3", "2%"),
        ("alg2.fig6.ratio", "±0.08"),
        ("fig5.trend", "±0"),
    ] {
        let line = out
            .lines()
            .find(|l| l.starts_with(&format!("{id} ")))
            .unwrap_or_else(|| panic!("{id} missing:\n{out}"));
        assert!(line.ends_with(&format!(" {bar:<16} yes")), "{line}");
    }
    assert!(out.contains("not as expected: 0"), "{out}");
}

#[test]
fn reproduce_json_has_the_documented_fields() {
    let (code, out, _) = ladder(&["reproduce", "--json", "--sections", "sec3"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let claims = v.as_array().unwrap();
    assert_eq!(claims.len(), 6);
    for c in claims {
        for field in [
            "id",
            "paper",
            "measured",
            "spread",
            "bar",
            "tolerance",
            "tolerance_kind",
            "expected",
            "deviation_reason",
            "holds",
            "as_expected",
            "description",
        ] {
            assert!(c.get(field).is_some(), "{field} missing in {c}");
        }
        // Sec. 3 involves no seeds.
        assert!(c["spread"].is_null(), "{c}");
        assert_eq!(c["expected"], "holds");
        assert_eq!(c["as_expected"], true);
    }
    let trend = claims.iter().find(|c| c["id"] == "fig5.trend").unwrap();
    assert_eq!(trend["bar"]["kind"], "absolute");
    assert_eq!(trend["bar"]["text"], "±0");
    assert!(
        trend["description"].as_str().unwrap().contains("5 curves"),
        "{trend}"
    );
}

/// The claims of every section in `claims.json`, by id.
fn claims_by_id(dir: &std::path::Path) -> std::collections::HashMap<String, serde_json::Value> {
    let text = std::fs::read_to_string(dir.join("claims.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    v.as_array()
        .unwrap()
        .iter()
        .map(|c| (c["id"].as_str().unwrap().to_string(), c.clone()))
        .collect()
}

#[test]
/// The whole main job, once: every claim of every section comes out as
/// expected (the known deviation marked and shown), and the tables and
/// figures are written.
fn reproduce_out_writes_tables_and_figures() {
    let dir = std::env::temp_dir().join(format!("ladder-cli-test-{}", std::process::id()));
    let (code, out, err) = ladder(&["reproduce", "--out", dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}\n{out}");
    let line = |id: &str| {
        out.lines()
            .find(|l| l.starts_with(&format!("{id} ")))
            .unwrap_or_else(|| panic!("{id} missing:\n{out}"))
            .to_string()
    };
    for (id, bar) in [
        ("alg3.l400.all", "±0.15"),
        ("alg3.l480.all", "±0.15"),
        ("alg3.l480.noin", "±0.15"),
        ("alg3.l480.noin.higher", "±0.15"),
        ("alg3.l490.all", "±0.15"),
        ("search.fig8.finish", "<= 490"),
        ("search.fig8.alg1_fails", "not reached"),
        ("search.fig8.lrta_depths", ">= 3"),
        ("search.fig8-rotate.finish", "<= 480"),
        ("search.fig8-rotate.alg1_fails", "not reached"),
        ("search.corridor.max_ladder", ">= 530"),
        ("search.corridor.worst_ratio", "<= 1.25"),
        ("search.stalled.max_share", "<= 0.05"),
        ("search.fig6.unknown_speed", "reached"),
        ("search.fig5.mean_ratio", "<= 1.0126"),
        ("search.fig5.at_most_alg1", ">= 182"),
        ("search.fig8-rotate.mixed_alg1", "<= 1.2"),
    ] {
        let l = line(id);
        assert!(l.ends_with(&format!(" {bar:<16} yes")), "{l}");
    }
    for id in [
        "alg3.l480.noin_gain",
        "search.fig8-rotate.mixed_alg1_stalled",
    ] {
        let l = line(id);
        assert!(l.contains(" no (known deviation: "), "{l}");
    }
    assert!(line("alg3.l480.noin_gain").contains("±0.15"));
    assert!(
        out.contains("known deviations: 2, not as expected: 0"),
        "{out}"
    );
    // The README's claims block is what `reproduce` prints up to the Sec. 4 tables.
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    let start = readme
        .find("```text\nclaim ")
        .expect("the README's claims block")
        + 8;
    let block = &readme[start..start + readme[start..].find("```").unwrap()];
    let printed = &out[..out.find("\nSec. 4 study").expect("the Sec. 4 tables")];
    assert_eq!(
        block.trim_end(),
        printed.trim_end(),
        "README.md's claims block is stale"
    );
    let claims = claims_by_id(&dir);
    assert_eq!(claims.len(), 25);
    for (id, c) in &claims {
        assert_eq!(c["as_expected"], true, "{c}");
        // Seeds are involved in the Sec. 4 claims only: their spread is [min, max]
        // over the ten fresh seeds and contains the mean.
        if id.starts_with("alg3.") {
            let [lo, hi] = [0, 1].map(|i| c["spread"][i].as_f64().unwrap());
            let m = c["measured"].as_f64().unwrap();
            assert!(lo <= m && m <= hi, "{c}");
            assert!(
                c["description"]
                    .as_str()
                    .unwrap()
                    .contains("seeds 100..109"),
                "{c}"
            );
        } else {
            assert!(c["spread"].is_null(), "{c}");
        }
    }
    let gain = &claims["alg3.l480.noin_gain"];
    assert_eq!(gain["paper"], 0.25);
    assert_eq!(gain["expected"], "deviates");
    assert_eq!(gain["holds"], false);
    assert!(gain["deviation_reason"].as_str().unwrap().len() > 20);
    for f in [
        "search_vs_vector.jsonl",
        "search_fig5.csv",
        "search_fig8.svg",
        "search_fig8-rotate.svg",
        "search_corridor-500.svg",
        "claims.csv",
        "claims.json",
        "fig5.csv",
        "fig5_L200.svg",
        "fig3_L200.svg",
        "fig4_L400.svg",
        "fig6_alg2.svg",
        "alg3_success.csv",
        "alg3_claim_seeds.csv",
    ] {
        let content = std::fs::read_to_string(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(!content.is_empty());
    }
    let fig5 = std::fs::read_to_string(dir.join("fig5.csv")).unwrap();
    assert_eq!(fig5.lines().count(), 191);
    // The claim cells (5) on each of the ten claim seeds.
    let seeds = std::fs::read_to_string(dir.join("alg3_claim_seeds.csv")).unwrap();
    assert_eq!(seeds.lines().count(), 1 + 50);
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
            "error: --length: expected a finite number >= 0, got inf",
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
