//! The fault model of the simulator (`sim::Faults`) and the fault study's
//! machinery (`ladder bench faults`): each fault does what docs/faults.md
//! says, seeded and deterministic, off by default; the suite's sweep, its
//! records, tables and plots on a few seeds.

use ladder::bench::faults::{FaultCase, FaultKind};
use ladder::bench::run::run_specs;
use ladder::bench::{Manifest, Record, Results, Shard, Sweep, parse_pair};
use ladder::sim::{Faults, Outcome, SimConfig, Trace};

fn fig3() -> ladder::sim::Instance {
    ladder::scenario::file::named("fig3-L200").unwrap().instance
}

fn run(faults: Faults) -> (Outcome, Trace) {
    let sim = SimConfig {
        faults,
        ..SimConfig::default()
    };
    let mut trace = Trace::default();
    let r = run_specs(&fig3(), &parse_pair("alg1").unwrap(), &sim, &mut trace).unwrap();
    (r.summary.outcome, trace)
}

/// Per robot, the length of each step of the trace.
fn step_lengths(trace: &Trace) -> [Vec<f64>; 2] {
    [0, 1].map(|i| {
        trace
            .steps
            .windows(2)
            .map(|w| (w[1].pos[i] - w[0].pos[i]).norm())
            .collect()
    })
}

#[test]
fn faults_are_off_by_default_and_seeded() {
    let (base, base_trace) = run(Faults::default());
    // A seed alone is no fault: the run is the same.
    let (o, t) = run(Faults {
        seed: 9,
        ..Faults::default()
    });
    assert_eq!((o, t), (base.clone(), base_trace.clone()));
    let noisy = |seed| {
        run(Faults {
            offset_sigma: 1.0,
            partner_sigma: 1.0,
            seed,
            ..Faults::default()
        })
    };
    assert_eq!(noisy(1), noisy(1));
    assert_ne!(noisy(1).1, noisy(2).1);
    assert_ne!(noisy(1).1, base_trace);
}

#[test]
fn slip_scales_the_executed_velocity_both_ways() {
    let (o, trace) = run(Faults {
        slip: 0.2,
        seed: 4,
        ..Faults::default()
    });
    // A success with steps longer than the maximum speed (1): the
    // independent check allows 1 + slip, so the run is not invalid.
    assert!(o.finish_time().is_some(), "{o}");
    let lengths: Vec<f64> = step_lengths(&trace).concat();
    let longest = lengths.iter().copied().fold(0.0, f64::max);
    assert!(longest > 1.1 && longest <= 1.2 + 1e-9, "{longest}");
    assert!(lengths.iter().any(|&d| d > 0.1 && d < 0.9));
}

#[test]
fn a_stall_stops_one_robot_for_its_steps() {
    let (base, _) = run(Faults::default());
    for seed in 0..4 {
        let (o, trace) = run(Faults {
            stall_steps: 12,
            seed,
            ..Faults::default()
        });
        let lengths = step_lengths(&trace);
        // The longest run of zero steps of each robot.
        let still = lengths.each_ref().map(|l| {
            let (mut best, mut cur) = (0, 0);
            for &d in l {
                cur = if d == 0.0 { cur + 1 } else { 0 };
                best = best.max(cur);
            }
            best
        });
        assert!(still.contains(&12), "seed {seed}: {still:?}");
        assert!(still.iter().all(|&s| s <= 12), "seed {seed}: {still:?}");
        assert!(
            o.finish_time().unwrap() >= base.finish_time().unwrap(),
            "{o}"
        );
    }
}

#[test]
fn a_slow_partner_never_exceeds_its_true_speed() {
    let (o, trace) = run(Faults {
        speed_ratio: 0.5,
        seed: 1,
        ..Faults::default()
    });
    let lengths = step_lengths(&trace);
    let top = lengths
        .each_ref()
        .map(|l| l.iter().copied().fold(0.0, f64::max));
    // One robot is capped at 0.5 (up to the rounding of positions); the
    // other is not (ALG1 slows it to keep the offset, but not to 0.5).
    assert!(top.iter().any(|&m| m <= 0.5 + 1e-9), "{top:?}");
    assert!(top.iter().any(|&m| m > 0.55), "{top:?}");
    assert!(o.finish_time().is_some(), "{o}");
}

#[test]
fn bad_fault_levels_are_refused() {
    for f in [
        Faults {
            slip: 1.0,
            ..Faults::default()
        },
        Faults {
            speed_ratio: 1.5,
            ..Faults::default()
        },
        Faults {
            offset_sigma: -1.0,
            ..Faults::default()
        },
    ] {
        let sim = SimConfig {
            faults: f,
            ..SimConfig::default()
        };
        let e = run_specs(
            &fig3(),
            &parse_pair("alg1").unwrap(),
            &sim,
            &mut ladder::sim::NoObserver,
        )
        .unwrap_err();
        assert!(e.to_string().contains("expected"), "{e}");
    }
}

/// The suite's machinery on two seeds: the jobs (skips included), the
/// records' fault columns, the tables and one plot per kind.
#[test]
fn the_fault_suite_runs_on_two_seeds() {
    let suite = ladder::bench::SUITES
        .iter()
        .find(|s| s.name == "faults")
        .unwrap();
    assert!(suite.faults && suite.seeds >= 20);
    let cases = FaultCase::study();
    for kind in FaultKind::ALL {
        assert_eq!(cases.iter().filter(|c| c.kind == kind).count(), 4);
    }
    let sweep = Sweep {
        scenarios: vec![ladder::scenario::file::named("fig3-L200").unwrap()],
        policies: vec![parse_pair("alg1").unwrap(), parse_pair("greedy").unwrap()],
        budgets: vec![],
        seeds: 2,
        noise: 0.0,
        step_limit: Some(400),
        faults: vec![
            FaultCase {
                kind: FaultKind::None,
                level: 0.0,
            },
            FaultCase {
                kind: FaultKind::Slip,
                level: 0.2,
            },
            FaultCase {
                kind: FaultKind::Stall,
                level: 20.0,
            },
        ],
        skip: vec![("fig3-L200".into(), "greedy+greedy".into())],
    };
    let res = sweep.run(Shard { index: 1, count: 1 }, 2, &|| {}).unwrap();
    assert_eq!(res.records.len(), 6);
    let faults: Vec<(Option<&str>, Option<f64>, u64)> = res
        .records
        .iter()
        .map(|r| (r.fault.as_deref(), r.fault_level, r.seed))
        .collect();
    assert_eq!(
        faults,
        [
            (Some("none"), Some(0.0), 0),
            (Some("none"), Some(0.0), 1),
            (Some("slip"), Some(0.2), 0),
            (Some("slip"), Some(0.2), 1),
            (Some("stall"), Some(20.0), 0),
            (Some("stall"), Some(20.0), 1),
        ]
    );
    assert!(res.records.iter().all(|r| r.outcome == "reached"));
    assert!(
        res.records_csv()
            .starts_with("run,scenario,ladder,policy_a,policy_b,budget,seed,outcome,finish_time,steps,lower_bound,pair_bound,ratio,max_offset,expansions_per_move,fault,fault_level,deterministic\n")
    );
    let md = res.summary_md();
    assert!(md.contains("## slip (largest |e|)"), "{md}");
    assert!(md.contains("| fig3-L200 | `alg1` | - | - |"), "{md}");
    let plots: Vec<String> = res.plots().into_iter().map(|(n, _)| n).collect();
    assert!(plots.contains(&"faults_slip.svg".to_string()), "{plots:?}");
    assert!(plots.contains(&"faults_stall.svg".to_string()), "{plots:?}");
    // The records read back as written.
    let dir = std::env::temp_dir().join(format!("ladder-faults-{}", std::process::id()));
    res.write(&dir).unwrap();
    assert_eq!(Results::read(&dir).unwrap().records, res.records);
    std::fs::remove_dir_all(&dir).unwrap();
}

fn record(run: usize, kind: &str, level: f64, reached: bool) -> Record {
    Record {
        run,
        scenario: "s".into(),
        ladder: 100.0,
        policy_a: "p".into(),
        policy_b: "p".into(),
        budget: None,
        seed: run as u64,
        outcome: if reached { "reached" } else { "collision" }.into(),
        finish_time: reached.then_some(10),
        steps: 10,
        lower_bound: None,
        pair_bound: None,
        ratio: None,
        max_offset: 0.0,
        expansions_per_move: None,
        fault: Some(kind.into()),
        fault_level: Some(level),
        deterministic: true,
    }
}

/// The threshold table: the first level, in increasing severity, whose
/// success rate is below 90 % (9 of 10 is not below; 8 of 10 is).
#[test]
fn the_threshold_is_the_first_level_below_ninety_percent() {
    let mut records = Vec::new();
    let mut add = |kind: &str, level: f64, ok: usize| {
        for k in 0..10 {
            let n = records.len();
            records.push(record(n, kind, level, k < ok));
        }
    };
    add("none", 0.0, 10);
    add("sensing", 0.5, 9);
    add("sensing", 1.0, 8);
    add("sensing", 2.0, 10);
    add("slow-partner", 0.9, 10);
    add("slow-partner", 0.5, 5);
    add("slow-partner", 0.75, 8);
    add("slip", 0.2, 10);
    add("stall", 20.0, 10);
    let n = records.len();
    let res = Results {
        manifest: Manifest {
            sweep: "t".into(),
            runs: n,
            shard: "1/1".into(),
            fingerprint: None,
        },
        timings: (0..n)
            .map(|run| ladder::bench::Timing {
                run,
                ms_per_move: None,
            })
            .collect(),
        records,
    };
    let md = res.faults_md();
    // Columns: sensing, slip, stall, slow-partner.
    assert!(md.contains("| s | `p` | 1 | - | - | 0.75 |"), "{md}");
}
