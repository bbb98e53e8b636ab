//! Issue 12's reliability checks, end to end: `bench` output is whole or
//! absent when the process is killed at any moment; `bench merge` refuses
//! records that do not belong to the sweep; a bad input of every class
//! below is exit 2 with a message naming the file and line, field or flag,
//! and nothing written. Each row of the input table is one class the issue
//! found getting through.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Duration;

mod common;
use common::ladder;

fn scratch(name: &str) -> PathBuf {
    common::scratch("rel", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn read(p: &Path) -> String {
    std::fs::read_to_string(p).unwrap_or_default()
}

/// Killed at several moments while it writes, `bench` leaves in `--out`
/// either the previous complete result or the new one, never a mix: the
/// records and the manifest always belong to one sweep.
#[test]
fn a_killed_bench_leaves_the_previous_or_the_new_result() {
    let d = scratch("kill");
    let out = d.join("out");
    // The previous result: one seed.
    let (code, _, err) = ladder(&["bench", "smoke", "--seeds", "1", "--out", s(&out)]);
    assert_eq!(code, 0, "{err}");
    let old = (
        read(&out.join("records.csv")),
        read(&out.join("manifest.json")),
    );
    // The new result, written whole once for reference.
    let fresh = d.join("fresh");
    let (code, _, err) = ladder(&["bench", "smoke", "--seeds", "2", "--out", s(&fresh)]);
    assert_eq!(code, 0, "{err}");
    let new = (
        read(&fresh.join("records.csv")),
        read(&fresh.join("manifest.json")),
    );
    assert_ne!(old, new);
    let mut saw = [false, false];
    // A pause of 40 ms before each of the 9 files makes the write phase
    // about 0.4 s long; kills land before, during and after it.
    for kill_ms in [0u64, 150, 250, 300, 350, 400, 450, 550, 700, 1500] {
        let mut child = Command::new(env!("CARGO_BIN_EXE_ladder"))
            .args([
                "bench",
                "smoke",
                "--seeds",
                "2",
                "--threads",
                "1",
                "--out",
                s(&out),
            ])
            .env("LADDER_TEST_WRITE_PAUSE_MS", "40")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(kill_ms));
        let _ = child.kill();
        let _ = child.wait();
        let now = (
            read(&out.join("records.csv")),
            read(&out.join("manifest.json")),
        );
        assert!(
            now == old || now == new,
            "after a kill at {kill_ms} ms, --out holds a mix: {} records lines, manifest {:?}",
            now.0.lines().count(),
            now.1
        );
        saw[usize::from(now == new)] = true;
        if now == new {
            // Put the previous result back for the next kill.
            let (code, _, err) = ladder(&["bench", "smoke", "--seeds", "1", "--out", s(&out)]);
            assert_eq!(code, 0, "{err}");
        }
    }
    assert!(
        saw[0],
        "no kill left the previous result: the kills came too late"
    );
}

/// Merging refuses a record outside the sweep's runs, records and
/// timings that disagree, and shards of a different sweep or version.
#[test]
fn merge_refuses_what_is_not_one_sweep() {
    let d = scratch("merge");
    let shard = |i: usize| {
        let dir = d.join(format!("s{i}"));
        let (code, _, err) = ladder(&[
            "bench",
            "smoke",
            "--shard",
            &format!("{i}/2"),
            "--out",
            s(&dir),
        ]);
        assert_eq!(code, 0, "{err}");
        dir
    };
    let (a, b) = (shard(1), shard(2));
    let merged = d.join("merged");
    let (code, _, err) = ladder(&["bench", "merge", s(&a), s(&b), "--out", s(&merged)]);
    assert_eq!(code, 0, "{err}");
    // A run index outside the sweep (12 runs).
    let bad = d.join("bad-index");
    copy_dir(&a, &bad);
    let rec = read(&bad.join("records.jsonl")).replacen("{\"run\":0,", "{\"run\":998,", 1);
    std::fs::write(bad.join("records.jsonl"), rec).unwrap();
    let tim = read(&bad.join("timings.csv")).replacen("\n0,", "\n998,", 1);
    std::fs::write(bad.join("timings.csv"), tim).unwrap();
    let (code, _, err) = ladder(&["bench", "merge", s(&bad), s(&b), "--out", s(&d.join("m1"))]);
    assert_eq!(code, 2);
    assert!(err.contains("run 998 is not a run of shard 1/2"), "{err}");
    // Records and timings that disagree.
    let bad = d.join("bad-timing");
    copy_dir(&a, &bad);
    let tim = read(&bad.join("timings.csv")).replacen("\n0,", "\n2,", 1);
    std::fs::write(bad.join("timings.csv"), tim).unwrap();
    let (code, _, err) = ladder(&["bench", "merge", s(&bad), s(&b), "--out", s(&d.join("m2"))]);
    assert_eq!(code, 2);
    assert!(err.contains("but its timing is run 2"), "{err}");
    // An edited manifest: another fingerprint.
    let bad = d.join("bad-manifest");
    copy_dir(&a, &bad);
    let m = read(&bad.join("manifest.json"));
    let edited = m.replacen("\"fingerprint\": \"", "\"fingerprint\": \"0", 1);
    assert_ne!(m, edited, "the manifest has a fingerprint");
    std::fs::write(bad.join("manifest.json"), edited).unwrap();
    let (code, _, err) = ladder(&["bench", "merge", s(&bad), s(&b), "--out", s(&d.join("m3"))]);
    assert_eq!(code, 2);
    assert!(
        err.contains("made from other scenarios, policies or another version"),
        "{err}"
    );
    for m in ["m1", "m2", "m3"] {
        assert!(!d.join(m).exists(), "{m} was written");
    }
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        std::fs::copy(&p, to.join(p.file_name().unwrap())).unwrap();
    }
}

/// A scenario file from fig8's with one line replaced.
fn variant(d: &Path, name: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string("scenarios/fig8.toml").unwrap();
    assert!(text.contains(from), "{from}");
    let p = d.join(name);
    std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
    s(&p).to_string()
}

/// Every class of bad input the issue found getting through: exit 2, the
/// message names the place, and nothing is written.
#[test]
fn bad_inputs_are_located_errors_and_write_nothing() {
    let d = scratch("inputs");
    let trace = d.join("t.csv");
    let (code, _, err) = ladder(&["run", "fig8", "--step-limit", "20", "--trace", s(&trace)]);
    assert_eq!(code, 0, "{err}");
    let t = read(&trace);
    let trace_variant = |name: &str, text: String| {
        let p = d.join(name);
        std::fs::write(&p, text).unwrap();
        s(&p).to_string()
    };
    let huge_map = d.join("huge.map");
    std::fs::write(
        &huge_map,
        "type octile\nheight 1000000000\nwidth 1000000000\nmap\n...\n",
    )
    .unwrap();
    let bad_scen = d.join("v.scen");
    std::fs::write(&bad_scen, "version -3\n").unwrap();
    let big_bucket = d.join("b.scen");
    std::fs::write(
        &big_bucket,
        "version 1\n99999999999\tarena.map\t49\t49\t1\t11\t1\t12\t1\n",
    )
    .unwrap();
    let arena_map = "data/movingai/maps/arena.map";
    let arena_scen = "data/movingai/scen/arena.map.scen";
    let out_svg = d.join("out.svg");
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec![
                "run".into(),
                variant(
                    &d,
                    "p3.toml",
                    "a = [100.0, 150.0]",
                    "a = [100.0, 150.0, 3.0]",
                ),
            ],
            "p3.toml:18: invalid length 3, expected a point [x, y] of two numbers",
        ),
        (
            vec![
                "run".into(),
                variant(&d, "overlap.toml", "ladder = 100.0", "ladder = 5.0"),
            ],
            "overlap.toml: ladder: a ladder of 5 between robots of radii 10 and 10 puts them inside each other",
        ),
        (
            vec![
                "run".into(),
                variant(&d, "same.toml", "b = [100.0, 250.0]", "b = [100.0, 150.0]"),
            ],
            "same.toml: start: the robots' centres are 0.000 apart, so the robots overlap",
        ),
        (
            vec![
                "run".into(),
                variant(&d, "sl0.toml", "step_limit = 3000", "step_limit = 0"),
            ],
            "sl0.toml: run.step_limit: expected an integer >= 1",
        ),
        (
            vec![
                "run".into(),
                variant(&d, "huge.toml", "ladder = 100.0", "ladder = 1e308"),
            ],
            "huge.toml: ladder: expected a length of at most 1e9, got 1e308",
        ),
        (
            vec![
                "run".into(),
                variant(
                    &d,
                    "region.toml",
                    "step_limit = 3000",
                    "step_limit = 3000\nfinish_region = { min = [700.0, 0.0], max = [800.0, 400.0] }",
                ),
            ],
            "region.toml: run.finish_region: the region lies outside the workspace bounds",
        ),
        (
            vec![
                "run".into(),
                variant(
                    &d,
                    "wall.toml",
                    "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },",
                    "{ rectangle = { min = [250.0, 150.0], max = [350.0, 250.0] } },\n    { rectangle = { min = [400.0, 0.0], max = [420.0, 400.0] } },",
                ),
            ],
            "wall.toml: goal: unreachable",
        ),
        (
            vec![
                "grid".into(),
                s(&huge_map).into(),
                arena_scen.into(),
                "--planner".into(),
                "astar".into(),
            ],
            "huge.map:6: expected map row 2 of 1000000000 (the header's height), found \"end of file\"",
        ),
        (
            vec![
                "grid".into(),
                arena_map.into(),
                s(&bad_scen).into(),
                "--planner".into(),
                "astar".into(),
            ],
            "v.scen:1: expected `version 1`, found \"version -3\"",
        ),
        (
            vec![
                "grid".into(),
                arena_map.into(),
                s(&big_bucket).into(),
                "--planner".into(),
                "astar".into(),
            ],
            "b.scen:2: expected the bucket (an integer below 2^32) in field 1",
        ),
        (
            vec![
                "run".into(),
                "fig8".into(),
                "--policy".into(),
                "lss-lrta:budget=18446744073709551615".into(),
            ],
            "budget: expected an integer from 1 to 1000000",
        ),
        (
            vec![
                "run".into(),
                "fig8".into(),
                "--policy".into(),
                "lrta:depth=4294967296".into(),
            ],
            "depth: expected an integer from 1 to 1000000",
        ),
        (
            vec![
                "run".into(),
                "fig8".into(),
                "--policy".into(),
                "rtaa:budget=4:budget=8".into(),
            ],
            "parameter `budget` given twice",
        ),
        (
            vec!["run".into(), "--length".into(), "-5".into()],
            "--length: expected a finite number >= 0, got -5",
        ),
        (
            vec!["run".into(), "--ladder".into(), "1e308".into()],
            "--ladder: expected at most 1e9, got 1e308",
        ),
        (
            vec![
                "run".into(),
                "--scenario".into(),
                "corridor".into(),
                "--front".into(),
                "out-high-low-high".into(),
                "--rear".into(),
                "out-high-low-high".into(),
                "--ladder".into(),
                "5000".into(),
            ],
            "--ladder: a ladder of 5000 does not fit the corridor",
        ),
        (
            vec![
                "render".into(),
                trace_variant(
                    "cut.csv",
                    t.lines().take(15).map(|l| format!("{l}\n")).collect(),
                ),
                "--out".into(),
                s(&out_svg).into(),
            ],
            "cut.csv:15: expected `# end: 9 steps` as the last line: the trace is cut short",
        ),
        (
            vec![
                "render".into(),
                trace_variant(
                    "neg.csv",
                    t.replacen("\"ladder_length\":100.0", "\"ladder_length\":-5.0", 1),
                ),
                "--out".into(),
                s(&out_svg).into(),
            ],
            "neg.csv:5: instance: ladder_length: expected a finite number > 0, got -5",
        ),
        (
            vec![
                "render".into(),
                trace_variant(
                    "unknown.csv",
                    t.replacen(
                        "\"ladder_length\":100.0",
                        "\"ladder_length\":100.0,\"colour\":1",
                        1,
                    ),
                ),
                "--out".into(),
                s(&out_svg).into(),
            ],
            "unknown.csv:5: instance.pair.colour: unknown or malformed field",
        ),
        (
            vec![
                "render".into(),
                trace_variant("order.csv", t.replacen("\n5,", "\n7,", 1)),
                "--out".into(),
                s(&out_svg).into(),
            ],
            "order.csv:12: t: expected 5 (the times of a trace are 0, 1, 2, ...), found 7",
        ),
        (
            vec![
                "render".into(),
                trace_variant(
                    "far.csv",
                    t.lines()
                        .map(|l| {
                            if l.starts_with("5,") {
                                let mut v: Vec<&str> = l.split(',').collect();
                                v[1] = "1e300";
                                format!("{}\n", v.join(","))
                            } else {
                                format!("{l}\n")
                            }
                        })
                        .collect(),
                ),
                "--out".into(),
                s(&out_svg).into(),
            ],
            "far.csv:12: column 2: expected a finite number within +-1e9",
        ),
        (
            vec!["render".into(), trace_variant("run.svg", t.clone())],
            "--out: the picture would overwrite the trace",
        ),
        (
            vec![
                "bench".into(),
                "smoke".into(),
                "--out".into(),
                "/proc/ladder-no".into(),
            ],
            "/proc/ladder-no: cannot write the results there",
        ),
    ];
    for (args, message) in &cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, out, err) = ladder(&args);
        assert_eq!(code, 2, "{args:?}: exit {code}, {err}");
        assert!(
            err.contains(message),
            "{args:?}: expected {message:?} in {err:?}"
        );
        assert!(out.is_empty(), "{args:?} printed {out}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    assert!(!out_svg.exists(), "a bad input wrote the picture");
}

/// `ladder ... | head` closes the pipe early: the program stops quietly
/// with exit 0 instead of panicking.
#[test]
fn a_closed_pipe_is_not_a_panic() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_ladder"))
        .args(["run", "fig8", "--step-limit", "200"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(out.status.code(), Some(0), "{err}");
}

/// Fast robots of radius 1 turn a ladder of 100 by 90 degrees about its
/// midpoint in one step. The simulator's swept test of the ladder (the
/// hull of its ends at 4 sub-steps) cuts the arc its ends sweep, and misses
/// a small post standing at radius 49.8 near 9 degrees: the simulator
/// reports a success. Without the post the same motion is a true success.
fn turn_past_a_post(post: bool) -> ladder::scenario::file::Scenario {
    use ladder::model::{Pair, PairState, Point, Robot};
    use ladder::world::{Obstacle, World};
    let robot = Robot {
        radius: 1.0,
        max_speed: 100.0,
    };
    let obstacles = if post {
        vec![Obstacle::rectangle(Point::new(49.1, 7.9), Point::new(49.2, 8.0)).unwrap()]
    } else {
        // Far away, so that the world has an obstacle either way.
        vec![Obstacle::rectangle(Point::new(500.0, 500.0), Point::new(501.0, 501.0)).unwrap()]
    };
    ladder::scenario::file::Scenario {
        name: if post { "turn-post" } else { "turn-free" }.into(),
        description: None,
        source: "turn".into(),
        instance: ladder::sim::Instance {
            pair: Pair {
                robots: [robot; 2],
                ladder_length: 100.0,
            },
            world: World::with_obstacles(obstacles),
            start: PairState::new(Point::new(-50.0, 0.0), Point::new(50.0, 0.0)),
            goal: PairState::new(Point::new(0.0, -50.0), Point::new(0.0, 50.0)),
        },
        run: Default::default(),
        finish_region: None,
    }
}

/// Every reported success is checked again by the independent check inside
/// the harness: the success the simulator wrongly reports (the post above)
/// is recorded as `invalid` by the pipeline, in a sweep's records and
/// summary, and is the error that makes `reproduce` exit 1; the true
/// success stays `reached`, unchanged.
#[test]
fn a_success_the_simulator_gets_wrong_is_recorded_invalid() {
    use ladder::bench::run::run_specs;
    use ladder::sim::{NoObserver, Outcome, SimConfig, SimError};
    let greedy = ladder::bench::parse_pair("greedy").unwrap();
    let sim = SimConfig::default();
    let free = run_specs(
        &turn_past_a_post(false).instance,
        &greedy,
        &sim,
        &mut NoObserver,
    )
    .unwrap();
    assert_eq!(free.summary.outcome, Outcome::Reached { finish_time: 1 });
    assert!(free.clone().checked().is_ok());

    let scn = turn_past_a_post(true);
    // The simulator's own rules let the step through (the outcome it reports).
    let mut plain_trace = ladder::sim::Trace::default();
    let mut a = ladder::policy::spec::Greedy;
    let mut b = ladder::policy::spec::Greedy;
    let sim_says =
        ladder::sim::run(&scn.instance, &sim, [&mut a, &mut b], &mut plain_trace).unwrap();
    assert_eq!(sim_says.outcome, Outcome::Reached { finish_time: 1 });
    // The pipeline re-checks it.
    let r = run_specs(&scn.instance, &greedy, &sim, &mut NoObserver).unwrap();
    match &r.summary.outcome {
        Outcome::Invalid {
            finish_time,
            t,
            reason,
        } => {
            assert_eq!((*finish_time, *t), (1, 1));
            assert!(
                reason.contains("ladder goes") && reason.contains("obstacle 0"),
                "{reason}"
            );
        }
        other => panic!("expected an invalid run, got {other:?}"),
    }
    assert_eq!(r.summary.outcome.label(), "invalid");
    assert_eq!(r.summary.outcome.finish_time(), None);
    let err = r.checked().unwrap_err();
    assert!(matches!(err, SimError::InvalidRun(_)), "{err}");
    let err = ladder::paper::reproduce::ReproduceError::Sim(err);
    assert!(err.is_invalid_run());

    // In a sweep: the record and the summary say so; the true success does not.
    let sweep = ladder::bench::Sweep {
        scenarios: vec![turn_past_a_post(false), scn],
        policies: vec![greedy],
        budgets: vec![],
        seeds: 1,
        noise: 0.0,
        step_limit: None,
        faults: vec![],
        skip: vec![],
    };
    let res = sweep
        .run(ladder::bench::Shard { index: 1, count: 1 }, 1, &|| {})
        .unwrap();
    let outcomes: Vec<(&str, Option<u64>)> = res
        .records
        .iter()
        .map(|r| (r.outcome.as_str(), r.finish_time))
        .collect();
    assert_eq!(outcomes, [("reached", Some(1)), ("invalid", None)]);
    assert!(
        res.records_csv()
            .lines()
            .nth(2)
            .unwrap()
            .contains(",invalid,")
    );
    let summary = res.summary_md();
    assert!(summary.contains("**1 invalid runs**"), "{summary}");
}

/// The `deterministic` column: `false` exactly when a policy of the pair
/// plans under a wall-clock deadline, in a sweep's records (both files) and
/// in the JSON of `ladder run`.
#[test]
fn records_say_whether_a_run_is_deterministic() {
    let pairs = [
        "alg1",
        "rtaa:budget=4",
        "rtaa:deadline_ms=1",
        "alg1+lss-lrta:deadline_ms=2",
        "central:rtaa:deadline_ms=1",
    ];
    let sweep = ladder::bench::Sweep {
        scenarios: vec![ladder::scenario::file::named("fig3-L200").unwrap()],
        policies: pairs
            .iter()
            .map(|p| ladder::bench::parse_pair(p).unwrap())
            .collect(),
        budgets: vec![],
        seeds: 1,
        noise: 0.0,
        step_limit: Some(20),
        faults: vec![],
        skip: vec![],
    };
    let res = sweep
        .run(ladder::bench::Shard { index: 1, count: 1 }, 2, &|| {})
        .unwrap();
    let det: Vec<bool> = res.records.iter().map(|r| r.deterministic).collect();
    assert_eq!(det, [true, true, false, false, false]);
    let csv = res.records_csv();
    let mut lines = csv.lines();
    assert!(
        lines
            .next()
            .unwrap()
            .ends_with(",expansions_per_move,deterministic")
    );
    let last: Vec<&str> = lines.map(|l| l.rsplit(',').next().unwrap()).collect();
    assert_eq!(last, ["true", "true", "false", "false", "false"]);
    for (line, d) in res.records_jsonl().lines().zip(det) {
        assert!(
            line.ends_with(&format!(",\"deterministic\":{d}}}")),
            "{line}"
        );
    }
    for (policy, d) in [("alg1", true), ("rtaa:deadline_ms=1", false)] {
        let (code, out, err) = ladder(&[
            "run",
            "fig3-L200",
            "--policy",
            policy,
            "--step-limit",
            "5",
            "--json",
        ]);
        assert_eq!(code, 0, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(
            v["deterministic"],
            serde_json::Value::Bool(d),
            "{policy}: {out}"
        );
    }
}

/// `ladder validate` judges a trace by the harness's independent check, the
/// same code that re-checks every success in the pipeline: the simulator's
/// own run past the post (a success by its rules) saved as a trace is
/// reported invalid (exit 1, a collision of the ladder at t = 1); the same
/// motion without the post is valid.
#[test]
fn validate_refuses_a_success_the_simulator_gets_wrong() {
    use ladder::sim::{Outcome, SimConfig};
    let d = scratch("validate-exact");
    for post in [true, false] {
        let scn = turn_past_a_post(post);
        let mut trace = ladder::sim::Trace::default();
        let mut a = ladder::policy::spec::Greedy;
        let mut b = ladder::policy::spec::Greedy;
        let sim_says = ladder::sim::run(
            &scn.instance,
            &SimConfig::default(),
            [&mut a, &mut b],
            &mut trace,
        )
        .unwrap();
        assert_eq!(sim_says.outcome, Outcome::Reached { finish_time: 1 });
        let saved = ladder::output::trace::SavedRun {
            scenario: scn.name.clone(),
            policies: "greedy + greedy".into(),
            outcome: sim_says.outcome.to_string(),
            instance: scn.instance.clone(),
            trace,
        };
        let path = d.join(format!("{}.csv", scn.name));
        std::fs::write(&path, saved.to_csv()).unwrap();
        let (code, out, err) = ladder(&["validate", s(&path), "--json"]);
        let v: serde_json::Value =
            serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out} {err}"));
        if post {
            assert_eq!(code, 1, "{v}");
            assert_eq!(v["valid"], false);
            assert_eq!(v["violation"]["kind"], "collision", "{v}");
            assert_eq!(v["violation"]["t"], 1, "{v}");
            let msg = v["violation"]["message"].as_str().unwrap();
            assert!(
                msg.contains("the ladder goes") && msg.contains("obstacle 0"),
                "{msg}"
            );
        } else {
            assert_eq!(code, 0, "{v}");
            assert_eq!(v["valid"], true);
            assert_eq!(v["finish_time"], 1);
        }
    }
}
