//! End-to-end tests of `ladder validate` (a trace replayed under the
//! simulator's rules), `ladder scenarios --instance` and
//! `ladder bench merge --combine`, the three commands `peers/ompl` uses.

use ladder::output::trace::SavedRun;
use std::path::{Path, PathBuf};

mod common;
use common::ladder;

fn scratch(name: &str) -> PathBuf {
    common::scratch("validate", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// A simulated run of ALG1 on fig3-L200, saved as a trace.
fn simulated(d: &Path) -> (PathBuf, SavedRun) {
    let path = d.join("run.csv");
    let (code, _, err) = ladder(&["run", "fig3-L200", "--trace", s(&path)]);
    assert_eq!(code, 0, "{err}");
    let saved = SavedRun::load(&path).unwrap();
    (path, saved)
}

fn verdict(path: &Path) -> (i32, serde_json::Value) {
    let (code, out, err) = ladder(&["validate", s(path), "--json"]);
    let v = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out} {err}"));
    (code, v)
}

#[test]
fn a_simulated_run_is_valid_with_the_simulators_finish_time() {
    let d = scratch("sim");
    let (path, saved) = simulated(&d);
    let (code, v) = verdict(&path);
    assert_eq!(code, 0, "{v}");
    assert_eq!(v["valid"], true);
    assert_eq!(
        v["steps"].as_u64(),
        Some(saved.trace.steps.len() as u64 - 1)
    );
    assert_eq!(v["scenario"], "fig3-L200");
    assert!(v["violation"].is_null());
    // The same finish time and bounds as the run's own report.
    let (_, out, _) = ladder(&["run", "fig3-L200", "--json"]);
    let run: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["finish_time"], run["finish_time"]);
    assert_eq!(v["max_offset"], run["max_offset"]);
    assert_eq!(v["pair_bound"], run["pair_bound"]);
    assert_eq!(v["ratio"], run["ratio"]);
    // Text form, and the scenario check with a finer sweep.
    let (code, out, err) = ladder(&[
        "validate",
        s(&path),
        "--scenario",
        "fig3-L200",
        "--substeps",
        "32",
    ]);
    assert_eq!(code, 0, "{err}");
    let t = run["finish_time"].as_u64().unwrap();
    assert!(
        out.contains(&format!("valid: finished at t = {t}")),
        "{out}"
    );
}

#[test]
fn a_broken_trace_exits_1_naming_the_first_offending_step() {
    let d = scratch("broken");
    let (_, saved) = simulated(&d);
    let write = |name: &str, f: &dyn Fn(&mut SavedRun)| -> PathBuf {
        let mut run = saved.clone();
        f(&mut run);
        let p = d.join(name);
        std::fs::write(&p, run.to_csv()).unwrap();
        p
    };
    let cases: Vec<(PathBuf, u64, &str)> = vec![
        (
            write("speed.csv", &|r| r.trace.steps[50].pos[0].x += 1.5),
            50,
            "speed",
        ),
        (
            // B drifts away from A by 0.9 per step from t = 100 on: the
            // offset passes the radius 10 after 23 steps (speed stays <= 1).
            write("offset.csv", &|r| {
                for (k, st) in r.trace.steps.iter_mut().enumerate().skip(100) {
                    st.pos[1].y += 0.9 * (k - 99) as f64;
                }
            }),
            {
                // The first state past t = 100 whose offset exceeds 10.
                let mut r = saved.clone();
                for (k, st) in r.trace.steps.iter_mut().enumerate().skip(100) {
                    st.pos[1].y += 0.9 * (k - 99) as f64;
                }
                let l = r.instance.pair.ladder_length;
                r.trace
                    .steps
                    .iter()
                    .position(|st| ladder::model::PairState { pos: st.pos }.offset(l) > 10.0)
                    .unwrap() as u64
            },
            "offset",
        ),
        (
            // A post 9.7 ahead of robot A at t = 80 (inside its disk then,
            // more than 10 from its centre at t = 79).
            write("collision.csv", &|r| {
                let (p, q) = (r.trace.steps[79].pos[0], r.trace.steps[80].pos[0]);
                let c = q + (q - p).normalize() * 9.7;
                let h = ladder::model::Vector::new(0.05, 0.05);
                r.instance
                    .world
                    .obstacles
                    .push(ladder::world::Obstacle::rectangle(c - h, c + h).unwrap());
            }),
            80,
            "collision",
        ),
        (
            write("short.csv", &|r| {
                r.trace.steps.truncate(150);
            }),
            149,
            "not-at-goal",
        ),
        (
            write("start.csv", &|r| r.trace.steps[0].pos[1].y += 0.01),
            0,
            "start",
        ),
    ];
    for (path, t, kind) in cases {
        let (code, v) = verdict(&path);
        assert_eq!(code, 1, "{}: {v}", path.display());
        assert_eq!(v["valid"], false);
        assert_eq!(v["violation"]["kind"], kind, "{}: {v}", path.display());
        assert_eq!(v["violation"]["t"], t, "{}: {v}", path.display());
        let (code, out, _) = ladder(&["validate", s(&path)]);
        assert_eq!(code, 1);
        assert!(
            out.contains(&format!("invalid: t = {t}: {kind}: ")),
            "{out}"
        );
    }
}

#[test]
fn bad_input_exits_2() {
    let d = scratch("bad");
    let (path, _) = simulated(&d);
    let garbage = d.join("garbage.csv");
    std::fs::write(&garbage, "t,ax\n1,2\n").unwrap();
    for args in [
        vec!["validate", s(&garbage)],
        vec!["validate", "no-such-trace.csv"],
        vec!["validate", s(&path), "--scenario", "fig8"],
        vec!["validate", s(&path), "--substeps", "0"],
        vec!["validate", s(&path), "--slack", "-1"],
    ] {
        let (code, _, err) = ladder(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.starts_with("error: "), "{args:?}: {err}");
    }
    let (_, _, err) = ladder(&["validate", s(&path), "--scenario", "fig8"]);
    assert!(err.contains("--scenario fig8"), "{err}");
}

#[test]
fn scenarios_instance_prints_the_instance_the_simulator_runs() {
    let (code, out, err) = ladder(&["scenarios", "--instance", "corridor-430"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["name"], "corridor-430");
    let inst: ladder::sim::Instance = serde_json::from_value(v["instance"].clone()).unwrap();
    assert_eq!(
        inst,
        ladder::scenario::file::corridor(430.0).unwrap().instance
    );
    assert!(v["finish_region"].is_null());
    let (code, _, err) = ladder(&["scenarios", "--instance", "no-such-scenario"]);
    assert_eq!(code, 2);
    assert!(err.contains("no-such-scenario"), "{err}");
}

#[test]
fn bench_merge_combine_puts_two_sweeps_in_one_summary() {
    let d = scratch("combine");
    let (one, two, both) = (d.join("one"), d.join("two"), d.join("both"));
    for (dir, policy) in [(&one, "alg1"), (&two, "alg2:estimate=3")] {
        let (code, _, err) = ladder(&[
            "bench",
            "fig3-L200",
            "--policies",
            policy,
            "--out",
            s(dir),
            "--threads",
            "1",
        ]);
        assert_eq!(code, 0, "{err}");
    }
    // Different sweeps: a plain merge refuses, --combine takes both.
    let (code, _, err) = ladder(&["bench", "merge", s(&one), s(&two), "--out", s(&both)]);
    assert_eq!(code, 2, "{err}");
    let (code, _, err) = ladder(&[
        "bench",
        "merge",
        "--combine",
        s(&one),
        s(&two),
        "--out",
        s(&both),
    ]);
    assert_eq!(code, 0, "{err}");
    let summary = std::fs::read_to_string(both.join("summary.md")).unwrap();
    assert!(summary.contains("| fig3-L200 | `alg1` |"), "{summary}");
    assert!(
        summary.contains("| fig3-L200 | `alg2:estimate=3` |"),
        "{summary}"
    );
    let records = std::fs::read_to_string(both.join("records.jsonl")).unwrap();
    let runs: Vec<u64> = records
        .lines()
        .map(|l| {
            serde_json::from_str::<serde_json::Value>(l).unwrap()["run"]
                .as_u64()
                .unwrap()
        })
        .collect();
    assert_eq!(runs, vec![0, 1]);
}
