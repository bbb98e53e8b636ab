//! `ladder bench --format ompl`: OMPL's own `ompl_benchmark_statistics`
//! (from the `ompl` Python package, `pip install ompl==2.0.1`, which
//! `.ci/run` installs) turns the logs into its SQLite database, and the
//! database's runs agree with our records: run count, solved count and
//! finish times, per scenario and planner. Set `LADDER_SKIP_OMPL=1` to skip
//! the database half where the package cannot be installed.

mod common;
use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::Command;

fn scratch(name: &str) -> PathBuf {
    common::scratch("ompl", name)
}

#[test]
fn ompl_logs_become_a_database_that_agrees_with_the_records() {
    let d = scratch("db");
    let out = d.join("bench");
    let o = Command::new(env!("CARGO_BIN_EXE_ladder"))
        .args([
            "bench",
            "fig3-L200",
            "fig8",
            "--policies",
            "alg1,alg1+lss-lrta",
            "--budgets",
            "4",
            "--seeds",
            "3",
            "--noise",
            "0.05",
            "--step-limit",
            "300",
            "--threads",
            "1",
            "--format",
            "ompl",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // Our records, by (scenario, planner): runs, solved, sum of finish times.
    let csv = std::fs::read_to_string(out.join("records.csv")).unwrap();
    let mut ours: BTreeMap<(String, String), (u64, u64, u64)> = BTreeMap::new();
    for line in csv.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        let planner = if f[3] == f[4] {
            f[3].to_string()
        } else {
            format!("{}+{}", f[3], f[4])
        };
        let e = ours.entry((f[1].to_string(), planner)).or_default();
        e.0 += 1;
        if f[7] == "reached" {
            e.1 += 1;
            e.2 += f[8].parse::<u64>().unwrap();
        }
    }
    assert_eq!(ours.values().map(|v| v.0).sum::<u64>(), 12);
    assert!(ours.values().any(|v| v.1 == 0) && ours.values().any(|v| v.1 == 3));
    let logs: Vec<PathBuf> = ["fig3-L200", "fig8"]
        .iter()
        .map(|s| out.join("ompl").join(format!("{s}.log")))
        .collect();
    for l in &logs {
        let text = std::fs::read_to_string(l).unwrap();
        assert!(text.starts_with("ladder version "), "{text}");
        assert!(text.contains("2 planners\n"), "{text}");
    }
    if std::env::var_os("LADDER_SKIP_OMPL").is_some() {
        return;
    }
    let db = d.join("bench.db");
    let o = Command::new("python3")
        .args(["-m", "ompl.ompl_benchmark_statistics"])
        .args(&logs)
        .arg("-d")
        .arg(&db)
        .output()
        .expect("python3 runs (or set LADDER_SKIP_OMPL=1)");
    assert!(
        o.status.success(),
        "ompl_benchmark_statistics failed (pip install ompl==2.0.1, or set LADDER_SKIP_OMPL=1): {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let query = "import sqlite3, sys\n\
        c = sqlite3.connect(sys.argv[1])\n\
        for row in c.execute('select e.name, p.name, count(*), sum(r.solved), coalesce(sum(r.finish_time), 0) \
        from runs r join experiments e on r.experimentid = e.id join plannerConfigs p on r.plannerid = p.id \
        group by e.name, p.name order by e.name, p.name'):\n    print('|'.join(str(x) for x in row))\n";
    let o = Command::new("python3")
        .args(["-c", query])
        .arg(&db)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let mut theirs = BTreeMap::new();
    for line in String::from_utf8_lossy(&o.stdout).lines() {
        let f: Vec<&str> = line.split('|').collect();
        theirs.insert(
            (f[0].to_string(), f[1].to_string()),
            (
                f[2].parse::<u64>().unwrap(),
                f[3].parse::<u64>().unwrap(),
                f[4].parse::<u64>().unwrap(),
            ),
        );
    }
    assert_eq!(theirs, ours);
}
