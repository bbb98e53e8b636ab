//! `ladder run --scenario corridor` and the Sec. 4 part of `ladder reproduce`, end to end.

mod common;
use common::ladder;

#[test]
fn corridor_run_json_reports_the_outcome_and_draws_the_corner() {
    let dir = std::env::temp_dir().join(format!("ladder-corridor-run-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("corner.svg");
    let (code, out, err) = ladder(&[
        "run",
        "--scenario",
        "corridor",
        "--ladder",
        "460",
        "--front",
        "out-high-low-high",
        "--rear",
        "out-low-low-nonlinear",
        "--json",
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["outcome"], "reached", "{v}");
    assert!(v["max_offset"].as_f64().unwrap() <= 10.0);
    assert!(v["lower_bound"].is_null());
    assert_eq!(v["policies"][0], "ALG3(out-high-low-high)");
    let picture = std::fs::read_to_string(&svg).unwrap();
    assert!(picture.starts_with("<svg") && picture.contains("<polygon"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn corridor_run_reports_a_failure_as_an_outcome() {
    // At l = 490 this pair is squeezed in the corner (docs/alg3-calibration.md).
    let (code, out, err) = ladder(&[
        "run",
        "--scenario",
        "corridor",
        "--ladder",
        "490",
        "--front",
        "middle-low-high-high",
        "--rear",
        "out-high-high-low",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("outcome: offset"), "{out}");
}

#[test]
fn corridor_run_rejects_bad_types_with_clear_messages() {
    let (code, _, err) = ladder(&[
        "run",
        "--scenario",
        "corridor",
        "--front",
        "out-fast-low-high",
        "--rear",
        "out-low-low-high",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("speed `fast`: expected high or low"), "{err}");
    let (code, _, err) = ladder(&[
        "run",
        "--scenario",
        "corridor",
        "--front",
        "out-high-low-high",
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("--rear"), "{err}");
}
