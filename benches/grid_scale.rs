//! `ladder grid` on the two large Moving AI maps of `data/movingai-large`
//! (den520d, 256 x 257; brc202d, 530 x 481): how the time grows with the
//! map.
//!
//! `grid_scale/<map>/<planner>`: `ladder grid`'s code path
//! (`ladder::bench::grid::run_rows`, the files parsed outside the timing) on
//! every 20th row of the scenario file, from the first (den520d: 45 rows
//! of 888; brc202d: 126 of 2519), with A* (the dense engine, the
//! `ladder grid` default) and LSS-LRTA* (lookahead 32 and move limit
//! 100,000, the `ladder grid` defaults; each row from nothing learned).
//! One criterion iteration runs all the rows of a case; the throughput is
//! expansions per second. Every A* answer must match the scenario's
//! optimal length. Before the first sample of a case it prints its rows,
//! expansions and moves and, from one pass that times each row alone
//! (`ladder::bench::grid::GridRunner`, built beforehand), the mean, median and
//! largest time per problem.
//!
//! Run: `cargo bench --bench grid_scale -- --warm-up-time 1 --measurement-time 3`
//! (about three minutes: a pass of LSS-LRTA* on brc202d takes seconds, and
//! criterion takes at least ten).

use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Instant;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ladder::bench::grid::{GridArgs, GridRunner, run_rows};
use ladder::scenario::movingai::{ScenarioRow, load_map, load_scen};
use planners::PlannerId;

/// The large maps and the sample of their rows: every 20th, from the first.
fn large_maps() -> Vec<(PathBuf, PathBuf)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("data/movingai-large");
    ["den520d", "brc202d"]
        .iter()
        .map(|m| {
            (
                dir.join(format!("maps/{m}.map")),
                dir.join(format!("scen/{m}.map.scen")),
            )
        })
        .collect()
}

fn bench_grid_scale(c: &mut Criterion) {
    let mut group = c.benchmark_group("grid_scale");
    group.sample_size(10);
    for (map, scen) in large_maps() {
        let grid = load_map(&map).unwrap();
        let rows: Vec<ScenarioRow> = load_scen(&scen).unwrap().into_iter().step_by(20).collect();
        let name = map.file_stem().unwrap().to_string_lossy().into_owned();
        for planner in [PlannerId::AStar, PlannerId::LssLrta] {
            let args = GridArgs::new(map.clone(), scen.clone(), planner);
            // The work of a pass, for the throughput: the summary counts
            // the same expansions whatever the time.
            let summary = run_rows(&args, &grid, &rows).unwrap();
            if planner == PlannerId::AStar {
                assert_eq!(summary.solved, rows.len());
                assert_eq!(summary.optimal_matches, rows.len());
            }
            let expansions = (summary.mean_expansions_per_move * summary.moves as f64).round();
            group.throughput(Throughput::Elements(expansions as u64));
            let mut per_problem_done = false;
            group.bench_function(format!("{name}/{}", planner.cli_name()), |b| {
                // Selected by the filter: first, once, the time of each
                // row alone (one pass, the runner built beforehand).
                if !std::mem::replace(&mut per_problem_done, true) {
                    let mut runner = GridRunner::new(&args, &grid).unwrap();
                    let mut ms: Vec<f64> = rows
                        .iter()
                        .map(|r| {
                            let t0 = Instant::now();
                            black_box(runner.run(r).unwrap());
                            t0.elapsed().as_secs_f64() * 1e3
                        })
                        .collect();
                    let total: f64 = ms.iter().sum();
                    ms.sort_by(f64::total_cmp);
                    eprintln!(
                        "grid_scale: {name} {}: {} rows ({} solved within {} moves), \
                         {expansions} expansions, {} moves; one pass, per problem: mean \
                         {:.3} ms, median {:.3} ms, max {:.3} ms; {:.2} M expansions/s",
                        summary.planner,
                        rows.len(),
                        summary.solved,
                        args.move_limit,
                        summary.moves,
                        total / rows.len() as f64,
                        ms[ms.len() / 2],
                        ms[ms.len() - 1],
                        expansions / total / 1e3,
                    );
                }
                b.iter(|| {
                    let s = run_rows(&args, &grid, &rows).unwrap();
                    assert_eq!(s.solved, summary.solved);
                    black_box(s.moves)
                });
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_grid_scale);
criterion_main!(benches);
