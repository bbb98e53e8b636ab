//! Grid search on the bundled Moving AI maps (`data/movingai`).
//!
//! * `astar/ours` vs `astar/pathfinding`: the same problems (every 4th row
//!   of every bundled scenario file), the same semantics (8-connected, no
//!   corner cutting, diagonal sqrt(2), octile heuristic, `f64` costs; the
//!   `pathfinding` crate needs `Ord` costs, so it gets `OrderedFloat<f64>`),
//!   and inside the timed loop every answer is checked against the
//!   scenario's optimal length. The ratio of the two times is the figure of
//!   merit (ours / theirs; below 1 means ours is faster).
//! * `first_move/<planner>/<lookahead>`: the planning time of one move
//!   (the first move of a row, nothing learned yet), averaged over 40 rows
//!   of den312d, for LRTA* (depth), LSS-LRTA* and RTAA* (expansions) at
//!   lookahead 1, 16 and 256.
//!
//! Run: `cargo bench --bench grid_search -- --warm-up-time 1 --measurement-time 3`.
//! Before the `astar` group it prints the number of problems and the nodes
//! each A* expands in one pass over them (counted outside the timing), from
//! which `docs/rths-benchmarks.md` derives expansions per second, and the
//! ratio of the two times measured problem by problem in alternation (each
//! problem's fastest of 21 passes, summed), which other jobs on the machine
//! skew far less than they skew the two criterion benchmarks run one after
//! the other.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use heuristics::{Connectivity, OccupancyGrid};
use ladder::bench::grid::{Cell, GridDomain, matches_optimal};
use ladder::scenario::movingai::{ScenarioRow, benchmark_pairs, data_dir, load_map, load_scen};
use ordered_float::OrderedFloat;
use planners::{AStar, PLANNERS, PlannerConfig, Status, Unlimited};

struct Problems {
    maps: Vec<(OccupancyGrid, Vec<ScenarioRow>)>,
}

fn problems(every: usize) -> Problems {
    let dir = data_dir();
    let pairs = benchmark_pairs(&dir)
        .unwrap_or_else(|e| panic!("the Moving AI data must be at {}: {e}", dir.display()));
    let maps = pairs
        .iter()
        .map(|(map, scen)| {
            let rows = load_scen(scen)
                .unwrap()
                .into_iter()
                .step_by(every)
                .collect();
            (load_map(map).unwrap(), rows)
        })
        .collect();
    Problems { maps }
}

/// The `pathfinding` crate's A* on one problem, counting in `expanded` the
/// calls of its successor function (one per expanded node).
fn pathfinding_cost(
    grid: &OccupancyGrid,
    start: Cell,
    goal: Cell,
    expanded: &mut u64,
) -> Option<f64> {
    let h = |c: &Cell| {
        OrderedFloat(heuristics::octile(
            [c.0 as f64, c.1 as f64],
            [goal.0 as f64, goal.1 as f64],
        ))
    };
    let succ = |c: &Cell| {
        *expanded += 1;
        let mut v = Vec::with_capacity(8);
        grid.for_each_neighbour(c.0, c.1, Connectivity::Eight, |x, y, cost| {
            v.push(((x, y), OrderedFloat(cost)));
        });
        v
    };
    pathfinding::directed::astar::astar(&start, succ, h, |c| *c == goal).map(|(_, c)| c.0)
}

/// Passes of the interleaved ratio measurement.
const RATIO_PASSES: usize = 21;

fn bench_astar(c: &mut Criterion) {
    let p = problems(4);
    let count: usize = p.maps.iter().map(|(_, r)| r.len()).sum();
    let mut group = c.benchmark_group("astar");
    group.throughput(Throughput::Elements(count as u64));
    let domains: Vec<(GridDomain, &Vec<ScenarioRow>)> = p
        .maps
        .iter()
        .map(|(g, rows)| (GridDomain::new(g.clone(), (0, 0)), rows))
        .collect();
    // The work of one pass over the set, counted once outside the timing:
    // expansions per second = these counts / the median time of a pass.
    let mut ours_expanded = 0;
    let mut engine = AStar::new();
    for (d, rows) in &domains {
        let mut d = d.clone();
        for row in rows.iter() {
            d.goal = row.goal;
            let h = |c: &Cell| d.octile(c);
            ours_expanded += engine
                .solve(&d, row.start, &h, &mut Unlimited)
                .stats
                .expanded;
        }
    }
    let mut theirs_expanded = 0;
    for (g, rows) in &p.maps {
        for row in rows {
            pathfinding_cost(g, row.start, row.goal, &mut theirs_expanded);
        }
    }
    eprintln!(
        "astar: {count} problems per pass; expansions per pass: ours {ours_expanded}, \
         pathfinding {theirs_expanded}"
    );
    // The ratio in one run, robust to other jobs on the machine: both solve
    // each problem in turn (alternating who goes first), RATIO_PASSES times;
    // each problem's time is its fastest pass (a preemption only slows a
    // pass down), and the ratio is of the sums of those times.
    let mut best = vec![[Duration::MAX; 2]; count];
    for pass in 0..RATIO_PASSES {
        let mut j = 0;
        for ((d, rows), (g, _)) in domains.iter().zip(&p.maps) {
            let mut d = d.clone();
            for row in rows.iter() {
                d.goal = row.goal;
                let h = |c: &Cell| d.octile(c);
                let order = if (pass + j) % 2 == 0 { [0, 1] } else { [1, 0] };
                for who in order {
                    let t0 = Instant::now();
                    if who == 0 {
                        black_box(engine.solve(&d, row.start, &h, &mut Unlimited).cost);
                    } else {
                        black_box(pathfinding_cost(g, row.start, row.goal, &mut 0));
                    }
                    best[j][who] = best[j][who].min(t0.elapsed());
                }
                j += 1;
            }
        }
    }
    let sum = |who: usize| best.iter().map(|b| b[who].as_secs_f64()).sum::<f64>();
    eprintln!(
        "astar: fastest of {RATIO_PASSES} interleaved passes per problem, summed: ours {:.2} ms, \
         pathfinding {:.2} ms, ratio {:.3}",
        sum(0) * 1e3,
        sum(1) * 1e3,
        sum(0) / sum(1)
    );
    group.bench_function("ours", |b| {
        let mut engine = AStar::new();
        let mut domains: Vec<(GridDomain, &Vec<ScenarioRow>)> =
            domains.iter().map(|(d, r)| (d.clone(), *r)).collect();
        b.iter(|| {
            for (d, rows) in &mut domains {
                for row in rows.iter() {
                    d.goal = row.goal;
                    let h = |c: &Cell| d.octile(c);
                    let out = engine.solve(d, row.start, &h, &mut Unlimited);
                    assert_eq!(out.status, Status::Reached);
                    assert!(matches_optimal(out.cost, row.optimal), "line {}", row.line);
                    black_box(out.cost);
                }
            }
        });
    });
    group.bench_function("pathfinding", |b| {
        b.iter(|| {
            for (g, rows) in &p.maps {
                for row in rows {
                    let cost = pathfinding_cost(g, row.start, row.goal, &mut 0).expect("reachable");
                    assert!(matches_optimal(cost, row.optimal), "line {}", row.line);
                    black_box(cost);
                }
            }
        });
    });
    group.finish();
}

fn bench_first_move(c: &mut Criterion) {
    let dir = data_dir();
    let grid = load_map(&dir.join("maps/den312d.map")).unwrap();
    let rows: Vec<ScenarioRow> = load_scen(&dir.join("scen/den312d.map.scen"))
        .unwrap()
        .into_iter()
        .step_by(8)
        .collect();
    let mut domain = GridDomain::new(grid, (0, 0));
    let mut group = c.benchmark_group("first_move");
    group.throughput(Throughput::Elements(rows.len() as u64));
    // Every real-time planner of the registry.
    for entry in PLANNERS.iter().filter(|e| e.capabilities.real_time) {
        for lookahead in [1, 16, 256] {
            let config = PlannerConfig {
                lookahead,
                ..PlannerConfig::default()
            };
            let mut planner = entry.id.build::<GridDomain>(&config);
            let id = format!("{}/{lookahead}", entry.cli_name);
            group.bench_function(id, |b| {
                b.iter(|| {
                    for row in &rows {
                        domain.goal = row.goal;
                        let h = |c: &Cell| domain.octile(c);
                        planner.reset();
                        let out = planner.next_action(&domain, &row.start, &h, &mut Unlimited);
                        assert!(out.status.has_plan());
                        black_box(out.actions.len());
                    }
                });
            });
        }
    }
    group.finish();
}

criterion_group!(benches, bench_astar, bench_first_move);
criterion_main!(benches);
