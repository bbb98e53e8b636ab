//! `ladder grid` end to end: the binary, its output, its errors and exit
//! codes.

use std::path::PathBuf;
use std::process::{Command, Output};

fn data() -> PathBuf {
    let dir = ladder::scenario::movingai::data_dir();
    assert!(
        dir.join("maps/arena.map").is_file(),
        "the Moving AI data must be at {} (or set LADDER_MOVINGAI_DIR)",
        dir.display()
    );
    dir
}

fn ladder(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ladder"))
        .args(args)
        .output()
        .expect("the ladder binary runs")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

#[test]
fn grid_astar_json_reports_every_row_optimal() {
    let d = data();
    let (map, scen) = (d.join("maps/arena.map"), d.join("scen/arena.map.scen"));
    let out = ladder(&[
        "grid",
        map.to_str().unwrap(),
        scen.to_str().unwrap(),
        "--planner",
        "astar",
        "--json",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).expect("one JSON object");
    for field in [
        "problems",
        "solved",
        "optimal_matches",
        "mean_suboptimality",
        "max_suboptimality",
        "mean_expansions_per_move",
        "max_expansions_per_move",
        "total_ms",
    ] {
        assert!(v.get(field).is_some(), "missing {field}");
    }
    assert_eq!(v["problems"], 160);
    assert_eq!(v["solved"], 160);
    assert_eq!(v["optimal_matches"], 160);
}

#[test]
fn grid_real_time_text_summary() {
    let d = data();
    let (map, scen) = (
        d.join("maps/maze-32-32-2.map"),
        d.join("scen/maze-32-32-2-even-1.scen"),
    );
    let out = ladder(&[
        "grid",
        map.to_str().unwrap(),
        scen.to_str().unwrap(),
        "--planner",
        "lss-lrta",
        "--lookahead",
        "8",
    ]);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let s = text(&out.stdout);
    assert!(s.contains("planner: LSS-LRTA*(lookahead=8)"), "{s}");
    assert!(s.contains("problems: 230, solved: 230"), "{s}");
    assert!(s.contains("expansions per move: mean"), "{s}");
    assert!(s.contains("max 8;"), "{s}");
}

#[test]
fn grid_malformed_map_is_a_clear_error_with_exit_code_2() {
    let d = data();
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let bad = dir.join("malformed.map");
    std::fs::write(&bad, "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n").unwrap();
    let scen = d.join("scen/arena.map.scen");
    let out = ladder(&[
        "grid",
        bad.to_str().unwrap(),
        scen.to_str().unwrap(),
        "--planner",
        "astar",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty(), "nothing partial on stdout");
    let err = text(&out.stderr);
    assert!(err.starts_with("error: "), "{err}");
    assert!(
        err.contains("malformed.map:6: expected a terrain character"),
        "{err}"
    );
}

#[test]
fn grid_scenario_for_another_map_is_rejected() {
    let d = data();
    let (map, scen) = (d.join("maps/arena.map"), d.join("scen/den312d.map.scen"));
    let out = ladder(&[
        "grid",
        map.to_str().unwrap(),
        scen.to_str().unwrap(),
        "--planner",
        "rtaa",
    ]);
    assert_eq!(out.status.code(), Some(2));
    let err = text(&out.stderr);
    assert!(
        err.contains("den312d.map.scen:2: expected a row for map arena.map"),
        "{err}"
    );
}

#[test]
fn grid_bad_arguments_exit_2() {
    let d = data();
    let (map, scen) = (d.join("maps/arena.map"), d.join("scen/arena.map.scen"));
    let (m, s) = (map.to_str().unwrap(), scen.to_str().unwrap());
    let out = ladder(&["grid", m, s, "--planner", "dfs"]);
    assert_eq!(out.status.code(), Some(2));
    let out = ladder(&["grid", m, s, "--planner", "lrta", "--lookahead", "0"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("--lookahead must be at least 1"));
    let out = ladder(&["grid", "no/such.map", s, "--planner", "astar"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(text(&out.stderr).contains("no/such.map: cannot read the file"));
}
