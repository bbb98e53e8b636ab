//! End-to-end tests of `ladder run SCENARIO`, `bench`, `render` and
//! `scenarios`: outputs, exit codes, and every class of bad input.

use std::path::{Path, PathBuf};

mod common;
use common::ladder;

/// A fresh directory for one test.
fn scratch(name: &str) -> PathBuf {
    common::scratch("cmd", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn run_scenario_file_draws_the_obstacles() {
    // The README's first search command, with a step limit to keep the test short.
    let d = scratch("run-svg");
    let svg = d.join("fig8.svg");
    let (code, out, err) = ladder(&[
        "run",
        "scenarios/fig8.toml",
        "--policy",
        "lss-lrta",
        "--svg",
        s(&svg),
        "--step-limit",
        "30",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("scenario: fig8"), "{out}");
    assert!(out.contains("planning A: 30 moves"), "{out}");
    let pic = std::fs::read_to_string(&svg).unwrap();
    assert!(
        pic.starts_with("<svg") && pic.contains("<polygon"),
        "no obstacle drawn"
    );
}

#[test]
fn run_mixed_pair_reports_both_policies_and_planning_of_the_search_robot() {
    let (code, out, err) = ladder(&[
        "run",
        "fig3-L200",
        "--policy",
        "alg1",
        "--partner",
        "rtaa:budget=4",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["scenario"], "fig3-L200");
    assert_eq!(v["specs"][0], "alg1");
    assert_eq!(v["specs"][1], "rtaa:budget=4");
    assert!(v["policies"][0].as_str().unwrap().starts_with("ALG1"));
    assert!(v["planning"][0].is_null());
    assert!(v["planning"][1]["moves"].as_u64().unwrap() > 0);
    assert!(v["ratio"].as_f64().unwrap() >= 1.0);
}

#[test]
fn fail_on_failure_turns_a_failed_run_into_exit_code_1() {
    // ALG1 drives the pair straight into the square of Fig. 8.
    let (code, out, _) = ladder(&["run", "fig8", "--policy", "alg1", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_ne!(v["outcome"], "reached");
    let (code, _, _) = ladder(&["run", "fig8", "--policy", "alg1", "--fail-on-failure"]);
    assert_eq!(code, 1);
    let (code, _, _) = ladder(&["run", "fig3-L200", "--fail-on-failure"]);
    assert_eq!(code, 0);
}

#[test]
fn trace_then_render_svg_and_html() {
    let d = scratch("render");
    let trace = d.join("run.csv");
    let (code, _, err) = ladder(&["run", "fig4-L200", "--trace", s(&trace)]);
    assert_eq!(code, 0, "{err}");
    let text = std::fs::read_to_string(&trace).unwrap();
    assert!(text.starts_with("# ladder trace v1\n# scenario: fig4-L200\n"));
    let mut last = text.lines().rev();
    assert_eq!(last.next(), Some("# end: 205 steps"));
    assert_eq!(last.next().unwrap().split(',').next(), Some("204"));
    let (code, _, err) = ladder(&["render", s(&trace)]);
    assert_eq!(code, 0, "{err}");
    assert!(
        std::fs::read_to_string(d.join("run.svg"))
            .unwrap()
            .starts_with("<svg")
    );
    let html = d.join("run.html");
    let (code, _, err) = ladder(&["render", s(&trace), "--out", s(&html)]);
    assert_eq!(code, 0, "{err}");
    assert!(
        std::fs::read_to_string(&html)
            .unwrap()
            .contains("\"steps\":")
    );
    // A damaged trace: the line and what was expected.
    let bad = d.join("bad.csv");
    let damaged: String = text
        .lines()
        .enumerate()
        .map(|(i, l)| {
            if i == 8 {
                "3,1,2\n".to_string()
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    std::fs::write(&bad, damaged).unwrap();
    let (code, out, err) = ladder(&["render", s(&bad)]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert_eq!(
        err.trim(),
        format!(
            "error: {}:9: expected 10 comma-separated values, found 3",
            bad.display()
        )
    );
}

#[test]
fn scenarios_lists_every_builtin_and_suite() {
    let (code, out, _) = ladder(&["scenarios"]);
    assert_eq!(code, 0);
    for (name, _) in ladder::scenario::file::BUILTIN {
        assert!(out.contains(name), "{name} missing");
    }
    for s in ladder::bench::SUITES {
        assert!(out.contains(s.name));
    }
    let (code, out, _) = ladder(&["scenarios", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(
        v["scenarios"].as_array().unwrap().len(),
        ladder::scenario::file::BUILTIN.len()
    );
}

const GOOD: &str = r#"
ladder = 100.0
[workspace]
bounds = { min = [0.0, 0.0], max = [600.0, 400.0] }
obstacles = [ { rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } } ]
[robots]
a = { radius = 10.0, max_speed = 1.0 }
b = { radius = 10.0, max_speed = 1.0 }
[start]
a = [100.0, 150.0]
b = [100.0, 250.0]
[goal]
a = [500.0, 150.0]
b = [500.0, 250.0]
"#;

#[test]
fn every_class_of_bad_scenario_is_an_error_naming_file_and_line_or_field() {
    let d = scratch("bad");
    std::fs::write(d.join("broken.map"), "type octile\nheight x\n").unwrap();
    let map_scn = |file: &str| {
        format!(
            "ladder = 60.0\n[workspace]\nmap = {{ file = \"{file}\", cell = 10.0 }}\n[start]\na = [220.0, 405.0]\nb = [280.0, 405.0]\n[goal]\na = [500.0, 405.0]\nb = [560.0, 405.0]\n"
        )
    };
    let cases: Vec<(&str, String, String)> = vec![
        (
            "syntax.toml",
            GOOD.replace("ladder = 100.0", "ladder = = 100.0"),
            ":2: ".into(),
        ),
        (
            "unknown-field.toml",
            GOOD.replace("[robots]", "colour = 3\n[robots]"),
            ":6: unknown field `colour`".into(),
        ),
        (
            "inside.toml",
            GOOD.replace("a = [100.0, 150.0]", "a = [300.0, 200.0]")
                .replace("b = [100.0, 250.0]", "b = [300.0, 300.0]"),
            ": start.a: robot A hit obstacle 0; expected a free configuration".into(),
        ),
        (
            "outside.toml",
            GOOD.replace("b = [500.0, 250.0]", "b = [500.0, 395.0]")
                .replace("a = [500.0, 150.0]", "a = [500.0, 295.0]"),
            ": goal.b: robot B left the workspace bounds; expected a free configuration".into(),
        ),
        (
            "offset.toml",
            GOOD.replace("b = [100.0, 250.0]", "b = [100.0, 290.0]"),
            ": start: the robots are 140.000 apart, so the offset |D - l| / 2 = 20.000 exceeds the robot radius 10".into(),
        ),
        (
            "negative.toml",
            GOOD.replace("a = { radius = 10.0,", "a = { radius = -1.0,"),
            ": robots.a.radius: expected a finite number > 0, got -1".into(),
        ),
        (
            "nan.toml",
            GOOD.replace("max_speed = 1.0 }\nb", "max_speed = nan }\nb"),
            ": robots.a.max_speed: expected a finite number > 0, got NaN".into(),
        ),
        (
            "policy.toml",
            format!("{GOOD}[run]\npolicy = \"dijkstra\"\n"),
            ": run.policy: dijkstra: unknown policy `dijkstra`; expected one of".into(),
        ),
        (
            "missing-map.toml",
            map_scn("nowhere.map"),
            ": workspace.map.file: cannot read ".into(),
        ),
        (
            "broken-map.toml",
            map_scn("broken.map"),
            format!(": workspace.map.file: {}:2: expected ", d.join("broken.map").display()),
        ),
        (
            "syntax.json",
            "{\n \"ladder\": 100,\n \"start\": [\n".into(),
            ":4: ".into(),
        ),
    ];
    for (name, text, message) in cases {
        let path = d.join(name);
        std::fs::write(&path, text).unwrap();
        let (code, out, err) = ladder(&["run", s(&path)]);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(out.is_empty(), "{name} printed {out}");
        let want = format!("error: {}{message}", path.display());
        assert!(err.starts_with(&want), "{name}:\n got  {err}\n want {want}");
        assert_eq!(err.lines().count(), 1, "{name}: one line: {err}");
    }
    let good = d.join("good.toml");
    std::fs::write(&good, GOOD).unwrap();
    for (args, message) in [
        (
            vec!["--policy", "alg2:estimate=-3"],
            "error: --policy: alg2:estimate=-3: estimate: expected a finite number > 0, got `-3`",
        ),
        (
            vec!["--partner", "rtaa:lookahead=4"],
            "error: --partner: rtaa:lookahead=4: unknown parameter `lookahead`: expected one of budget, partner_speed, adapt, deadline_ms, partner, rollout",
        ),
        (
            vec!["--policy", "lss-lrta", "--estimate", "2"],
            "error: --estimate: applies to alg2 only, not to `lss-lrta`",
        ),
    ] {
        let mut all = vec!["run", s(&good)];
        all.extend(args);
        let (code, out, err) = ladder(&all);
        assert_eq!(code, 2, "{all:?}");
        assert!(out.is_empty());
        assert_eq!(err.trim(), message);
    }
    let (code, _, err) = ladder(&["run", "fig8", "--alpha", "30"]);
    assert_eq!(code, 2);
    assert!(err.contains("cannot be used with"), "{err}");
    let (code, _, err) = ladder(&["run", "no-such-scenario"]);
    assert_eq!(code, 2);
    assert!(
        err.starts_with(
            "error: no-such-scenario: not a scenario file or a built-in scenario; expected a path to a TOML or JSON file, corridor-L, or one of fig3-L200"
        ),
        "{err}"
    );
}

fn bench(dir: &Path, extra: &[&str]) -> (i32, String, String) {
    let mut args = vec![
        "bench",
        "fig3-L200",
        "fig8",
        "--policies",
        "alg1,alg1+lss-lrta,rtaa",
        "--budgets",
        "2,4",
        "--seeds",
        "2",
        "--noise",
        "0.05",
        "--step-limit",
        "25",
        "--out",
        s(dir),
    ];
    args.extend(extra);
    ladder(&args)
}

fn read(dir: &Path, f: &str) -> String {
    std::fs::read_to_string(dir.join(f))
        .unwrap_or_else(|e| panic!("{}: {e}", dir.join(f).display()))
}

#[test]
fn bench_records_are_the_same_bytes_for_any_thread_count_and_for_merged_shards() {
    let d = scratch("bench");
    let (one, two) = (d.join("t1"), d.join("t2"));
    let (code, out, err) = bench(&one, &["--threads", "1"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("# Benchmark summary"), "{out}");
    assert!(err.contains("20 runs in"), "{err}");
    let (code, _, err) = bench(&two, &["--threads", "2"]);
    assert_eq!(code, 0, "{err}");
    for f in ["records.csv", "records.jsonl", "manifest.json"] {
        assert_eq!(read(&one, f), read(&two, f), "{f}");
    }
    let csv = read(&one, "records.csv");
    assert_eq!(csv.lines().count(), 21);
    assert!(
        csv.lines()
            .nth(1)
            .unwrap()
            .starts_with("0,fig3-L200,100,alg1,alg1,,0,")
    );
    for f in [
        "timings.csv",
        "summary.md",
        "finish_time_vs_budget.svg",
        "planning_ms_vs_budget.svg",
        "success_vs_ladder.svg",
    ] {
        assert!(!read(&one, f).is_empty(), "{f}");
    }
    // Shards: 3 slices, merged, equal the whole run.
    let shards: Vec<PathBuf> = (1..=3).map(|i| d.join(format!("shard{i}"))).collect();
    for (i, dir) in shards.iter().enumerate() {
        let shard = format!("{}/3", i + 1);
        let (code, _, err) = bench(dir, &["--shard", &shard, "--threads", "1"]);
        assert_eq!(code, 0, "{err}");
        assert_ne!(read(dir, "records.csv"), csv);
    }
    let merged = d.join("merged");
    let mut args = vec!["bench", "merge"];
    args.extend(shards.iter().map(|p| s(p)));
    args.extend(["--out", s(&merged)]);
    let (code, _, err) = ladder(&args);
    assert_eq!(code, 0, "{err}");
    for f in ["records.csv", "records.jsonl", "manifest.json"] {
        assert_eq!(read(&merged, f), read(&one, f), "{f}");
    }
    // A missing shard, a duplicated one, a different sweep.
    let (code, _, err) = ladder(&[
        "bench",
        "merge",
        s(&shards[0]),
        s(&shards[1]),
        "--out",
        s(&merged),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("is in none of the directories"), "{err}");
    let (code, _, err) = ladder(&[
        "bench",
        "merge",
        s(&shards[0]),
        s(&shards[0]),
        "--out",
        s(&merged),
    ]);
    assert_eq!(code, 2);
    assert!(err.contains("appears in both"), "{err}");
    let (code, _, err) = ladder(&[
        "bench",
        "merge",
        s(&one),
        s(&d.join("nothing")),
        "--out",
        s(&merged),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("no manifest.json: not a complete result directory"),
        "{err}"
    );
}

#[test]
fn bench_json_prints_one_record_per_line() {
    let d = scratch("bench-json");
    let (code, out, err) = ladder(&[
        "bench",
        "smoke",
        "--step-limit",
        "20",
        "--json",
        "--out",
        s(&d),
    ]);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 12);
    for l in lines {
        let v: serde_json::Value = serde_json::from_str(l).unwrap();
        for k in [
            "run",
            "scenario",
            "policy_a",
            "budget",
            "seed",
            "outcome",
            "ratio",
            "max_offset",
        ] {
            assert!(v.get(k).is_some(), "{k} missing in {l}");
        }
    }
}

#[test]
fn bench_bad_input_exits_2() {
    let d = scratch("bench-bad");
    for (args, message) in [
        (
            vec!["--shard", "3/2"],
            "expected I/N with 1 <= I <= N, got `3/2`",
        ),
        (
            vec!["--policies", "alg1,astar"],
            "error: --policies: astar: unknown policy `astar`",
        ),
        (
            vec!["--budgets", "0"],
            "error: --budgets: expected integers > 0, got 0",
        ),
        (
            vec!["--seeds", "0"],
            "error: --seeds: expected an integer > 0, got 0",
        ),
        (
            vec!["--threads", "0"],
            "error: --threads: expected an integer from 1 to 256, got 0",
        ),
        (
            vec!["--threads", "1000000"],
            "error: --threads: expected an integer from 1 to 256, got 1000000",
        ),
        (
            vec!["nosuchsuite"],
            "error: `nosuchsuite`: not a suite, a built-in scenario or a file; suites: default,",
        ),
        (
            vec!["fig8", "fig8"],
            "error: scenario name `fig8` given twice",
        ),
        (
            vec!["nosuch.toml"],
            "error: nosuch.toml: cannot read the file",
        ),
    ] {
        let mut all = vec!["bench", "smoke", "--out", s(&d)];
        all.extend(args);
        let (code, out, err) = ladder(&all);
        assert_eq!(code, 2, "{all:?}: {err}");
        assert!(out.is_empty());
        assert!(err.contains(message), "{all:?}: {err}");
    }
}

#[test]
fn every_command_has_help_with_examples() {
    for cmd in ["run", "bench", "render", "scenarios"] {
        let (code, out, _) = ladder(&[cmd, "--help"]);
        assert_eq!(code, 0);
        assert!(
            out.contains("Example"),
            "{cmd} --help has no example:\n{out}"
        );
    }
}

#[test]
fn alg3_runs_from_the_registry_in_a_corridor_scenario() {
    let (code, out, err) = ladder(&[
        "run",
        "corridor-460",
        "--policy",
        "alg3:out-high-low-high",
        "--partner",
        "alg3:out-low-low-nonlinear",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(
        v["policies"][0].as_str().unwrap().starts_with("ALG3"),
        "{v}"
    );
    assert!(v["planning"][0].is_null());
    let (code, _, err) = ladder(&["run", "fig8", "--policy", "alg3:out-fast-low-high"]);
    assert_eq!(code, 2);
    assert!(err.contains("speed `fast`: expected high or low"), "{err}");
}

/// `ladder completions SHELL` prints a script that knows every command, and
/// (for bash) parses; `ladder man [COMMAND]` prints roff pages of the
/// command tree; an unknown command is a located error.
#[test]
fn completions_and_man_pages_follow_the_command_tree() {
    let commands = [
        "reproduce",
        "run",
        "bench",
        "render",
        "scenarios",
        "grid",
        "validate",
    ];
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let (code, out, err) = ladder(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        for c in commands {
            assert!(out.contains(c), "{shell} completion lacks `{c}`");
        }
        assert!(out.contains("shard-count"), "{shell}: no flags of bench");
    }
    let (_, bash, _) = ladder(&["completions", "bash"]);
    let script = scratch("completions").join("ladder.bash");
    std::fs::write(&script, &bash).unwrap();
    if let Ok(o) = std::process::Command::new("bash")
        .arg("-n")
        .arg(&script)
        .output()
    {
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let (code, page, err) = ladder(&["man"]);
    assert_eq!(code, 0, "{err}");
    assert!(page.contains(".TH ladder 1"), "{page}");
    for c in commands {
        assert!(page.contains(&format!("ladder\\-{c}(1)")), "man lacks {c}");
    }
    let (code, page, err) = ladder(&["man", "bench"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        page.contains(".TH ladder-bench 1") && page.contains("\\-\\-shard"),
        "{page}"
    );
    let (code, _, err) = ladder(&["man", "nope"]);
    assert_eq!(code, 2);
    assert!(err.contains("man: unknown command `nope`"), "{err}");
}
