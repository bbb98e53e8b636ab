//! A reduced fault study of the default search robot (LSS-LRTA*, budget 16)
//! on fig8, which `ladder bench faults` leaves out for time (docs/faults.md).
//!
//! ```text
//! cargo run --release --example faults_search_fig8 -- [SEEDS] [THREADS]
//! ```
//!
//! The same machinery as the suite (`Sweep` with fault cases, the same
//! records and tables), reduced to the baseline and two of the suite's four
//! levels of each kind, fixed before the run: sensing sigma 0.25 (the
//! lowest) and 2 (the highest); slip 10 % and 20 %, stalls of 5 and 20
//! steps, speed ratios 0.75 and 0.5 (the second and the highest); and to
//! SEEDS seeds (default 10; seeds 0..SEEDS, as the suite's). Prints the
//! per-level tables and the 90 % threshold table on stdout, and the run
//! count and wall time on stderr.
//! Runs are deterministic: the same seeds give the same tables on any
//! number of threads.

use ladder::bench::faults::{FaultCase, FaultKind};
use ladder::bench::{Shard, Sweep, parse_pair};

fn main() {
    let arg = |i: usize, default: usize| -> usize {
        std::env::args().nth(i).map_or(default, |s| {
            s.parse()
                .unwrap_or_else(|_| panic!("argument {i}: expected an integer, got {s:?}"))
        })
    };
    let seeds = arg(1, 10) as u64;
    let threads = arg(
        2,
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get),
    );
    let levels: [(FaultKind, [f64; 2]); 4] = [
        (FaultKind::Sensing, [0.25, 2.0]),
        (FaultKind::Slip, [0.1, 0.2]),
        (FaultKind::Stall, [5.0, 20.0]),
        (FaultKind::SlowPartner, [0.75, 0.5]),
    ];
    let mut faults = vec![FaultCase {
        kind: FaultKind::None,
        level: 0.0,
    }];
    for (kind, ls) in levels {
        for level in ls {
            faults.push(FaultCase { kind, level });
        }
    }
    let sweep = Sweep {
        scenarios: vec![ladder::scenario::file::named("fig8").expect("fig8 is built in")],
        policies: vec![parse_pair("lss-lrta").expect("a valid policy")],
        budgets: vec![],
        seeds,
        noise: 0.0,
        step_limit: None,
        faults,
        skip: vec![],
    };
    let t0 = std::time::Instant::now();
    let res = sweep
        .run(Shard { index: 1, count: 1 }, threads, &|| {})
        .expect("the sweep runs");
    println!("{}", res.faults_md());
    eprintln!(
        "{} runs in {:.1} s wall on {threads} threads",
        res.records.len(),
        t0.elapsed().as_secs_f64()
    );
}
