//! `ladder bench --shard env`: the shard index and count come from a Slurm
//! job array or a Kubernetes Indexed Job (docs/cluster.md), and the shards,
//! merged, are the unsharded sweep byte for byte.

mod common;
use std::path::{Path, PathBuf};
use std::process::Command;

const CLUSTER_VARS: [&str; 6] = [
    "SLURM_ARRAY_TASK_ID",
    "SLURM_ARRAY_TASK_MIN",
    "SLURM_ARRAY_TASK_COUNT",
    "SLURM_ARRAY_TASK_STEP",
    "JOB_COMPLETION_INDEX",
    "JOB_COMPLETION_COUNT",
];

/// Runs `ladder bench` on a small sweep into `out` with exactly the
/// environment variables `env` of the cluster set: exit code and stderr.
fn bench(out: &Path, extra: &[&str], env: &[(&str, &str)]) -> (i32, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_ladder"));
    cmd.args([
        "bench",
        "fig3-L200",
        "fig8",
        "--policies",
        "alg1,lss-lrta",
        "--budgets",
        "2,4",
        "--seeds",
        "2",
        "--step-limit",
        "20",
        "--threads",
        "1",
        "--out",
    ])
    .arg(out)
    .args(extra);
    for v in CLUSTER_VARS {
        cmd.env_remove(v);
    }
    for (k, v) in env {
        cmd.env(k, v);
    }
    let o = cmd.output().expect("the binary runs");
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

fn scratch(name: &str) -> PathBuf {
    common::scratch("cluster", name)
}

fn merge(dirs: &[PathBuf], out: &Path) {
    let o = Command::new(env!("CARGO_BIN_EXE_ladder"))
        .args(["bench", "merge"])
        .args(dirs)
        .arg("--out")
        .arg(out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn same_records(a: &Path, b: &Path) {
    for f in ["records.csv", "records.jsonl", "manifest.json"] {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(
            x == y,
            "{f} differs between {} and {}",
            a.display(),
            b.display()
        );
    }
}

#[test]
fn slurm_and_kubernetes_shards_merge_into_the_unsharded_sweep() {
    let d = scratch("merge");
    let whole = d.join("whole");
    let (code, err) = bench(&whole, &[], &[]);
    assert_eq!(code, 0, "{err}");
    // A Slurm array --array=1-3 (SLURM_ARRAY_TASK_MIN 1).
    let slurm: Vec<PathBuf> = (1..=3).map(|i| d.join(format!("slurm{i}"))).collect();
    for (i, dir) in slurm.iter().enumerate() {
        let id = (i + 1).to_string();
        let env = [
            ("SLURM_ARRAY_TASK_ID", id.as_str()),
            ("SLURM_ARRAY_TASK_MIN", "1"),
            ("SLURM_ARRAY_TASK_COUNT", "3"),
            ("SLURM_ARRAY_TASK_STEP", "1"),
        ];
        let (code, err) = bench(dir, &["--shard", "env"], &env);
        assert_eq!(code, 0, "{err}");
        assert!(err.contains(&format!("shard {}/3", i + 1)), "{err}");
    }
    merge(&slurm, &d.join("slurm"));
    same_records(&d.join("slurm"), &whole);
    // A Kubernetes Indexed Job with completions 2 (indices 0 and 1).
    let k8s: Vec<PathBuf> = (0..2).map(|i| d.join(format!("k8s{i}"))).collect();
    for (i, dir) in k8s.iter().enumerate() {
        let idx = i.to_string();
        let env = [("JOB_COMPLETION_INDEX", idx.as_str())];
        let (code, err) = bench(dir, &["--shard", "env", "--shard-count", "2"], &env);
        assert_eq!(code, 0, "{err}");
    }
    merge(&k8s, &d.join("k8s"));
    same_records(&d.join("k8s"), &whole);
}

/// A case: flags, environment, and the message expected.
type Case<'a> = (&'a [&'a str], &'a [(&'a str, &'a str)], &'a str);

#[test]
fn a_missing_or_inconsistent_cluster_environment_is_a_located_error() {
    let d = scratch("errors");
    let cases: [Case; 5] = [
        (
            &["--shard", "env"],
            &[],
            "neither SLURM_ARRAY_TASK_ID nor JOB_COMPLETION_INDEX",
        ),
        (
            &["--shard", "env"],
            &[("JOB_COMPLETION_INDEX", "0")],
            "give the Job's completions as --shard-count N",
        ),
        (
            &["--shard", "env", "--shard-count", "2"],
            &[("JOB_COMPLETION_INDEX", "2")],
            "JOB_COMPLETION_INDEX: shard 3 of 2",
        ),
        (
            &["--shard", "env"],
            &[
                ("SLURM_ARRAY_TASK_ID", "4"),
                ("SLURM_ARRAY_TASK_COUNT", "2"),
                ("SLURM_ARRAY_TASK_STEP", "2"),
            ],
            "SLURM_ARRAY_TASK_STEP: expected 1",
        ),
        (
            &["--shard", "env"],
            &[
                ("SLURM_ARRAY_TASK_ID", "x"),
                ("SLURM_ARRAY_TASK_COUNT", "2"),
            ],
            "SLURM_ARRAY_TASK_ID: expected a non-negative integer, got `x`",
        ),
    ];
    for (i, (flags, env, message)) in cases.iter().enumerate() {
        let out = d.join(format!("case{i}"));
        let (code, err) = bench(&out, flags, env);
        assert_eq!(code, 2, "case {i}: {err}");
        assert!(err.contains(message), "case {i}: {err}");
        assert!(!out.exists(), "case {i} wrote {}", out.display());
    }
}
