//! Grid search on the bundled Moving AI maps (`data/movingai`).
//!
//! * `astar/dense`, `astar/generic`, `astar/pathfinding`: the same problems
//!   (every 4th row of every bundled scenario file, 356 problems), the same
//!   semantics (8-connected, no corner cutting, diagonal sqrt(2), octile
//!   heuristic, `f64` costs; the `pathfinding` crate needs `Ord` costs, so
//!   it gets `OrderedFloat<f64>`), solved by `planners::DenseAStar` (the
//!   dense path, over `GridDomain`'s cell numbering), `planners::AStar`
//!   (the generic hash-map path) and the `pathfinding` crate. Inside the
//!   timed loop every answer is checked: the cost must match the
//!   scenario's optimal length and equal the `pathfinding` crate's cost on
//!   the same problem (computed before the timing). Criterion reports the
//!   time of one pass over the 356 and, as throughput, expansions per
//!   second (each solver's own expansions in a pass).
//! * `astar_map/<map>/<solver>`: the same, one map at a time.
//! * (`benches/grid_scale.rs` runs `ladder grid` on the two large maps.)
//! * `first_move/<planner>/<lookahead>`: the planning time of one move
//!   (the first move of a row, nothing learned yet), averaged over 40 rows
//!   of den312d, for every real-time planner of the registry at lookahead
//!   1, 16 and 256.
//!
//! Run: `cargo bench --bench grid_search -- --warm-up-time 1 --measurement-time 3`.
//! Before the `astar` group it prints the number of problems, the nodes each
//! solver expands in one pass over them (counted outside the timing), and
//! the ratios of the three solvers' times measured problem by problem in
//! alternation (each problem's fastest of 21 passes, summed; the order of
//! the three rotates from problem to problem), which other jobs on the
//! machine skew far less than they skew criterion benchmarks run one after
//! the other, with the expansions per second at those times, map by map.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use ladder::bench::grid::{Cell, GridDomain, matches_optimal};
use ladder::scenario::movingai::{ScenarioRow, benchmark_pairs, data_dir, load_map, load_scen};
use ordered_float::OrderedFloat;
use planners::{AStar, DenseAStar, PLANNERS, PlannerConfig, Status, Unlimited};

/// One map with the rows of its scenario file that the bench solves, and
/// the `pathfinding` crate's cost of each row.
struct MapSet {
    name: String,
    domain: GridDomain,
    rows: Vec<ScenarioRow>,
    reference: Vec<f64>,
}

fn problems(every: usize) -> Vec<MapSet> {
    let dir = data_dir();
    let pairs = benchmark_pairs(&dir)
        .unwrap_or_else(|e| panic!("the Moving AI data must be at {}: {e}", dir.display()));
    pairs
        .iter()
        .map(|(map, scen)| {
            let rows: Vec<ScenarioRow> = load_scen(scen)
                .unwrap()
                .into_iter()
                .step_by(every)
                .collect();
            let domain = GridDomain::new(load_map(map).unwrap(), (0, 0));
            let reference = rows
                .iter()
                .map(|r| pathfinding_cost(&domain, r.start, r.goal, &mut 0).expect("reachable"))
                .collect();
            let name = map.file_stem().unwrap().to_string_lossy().into_owned();
            MapSet {
                name,
                domain,
                rows,
                reference,
            }
        })
        .collect()
}

/// The `pathfinding` crate's A* on one problem, counting in `expanded` the
/// calls of its successor function (one per expanded node). It gets the
/// moves the way its API wants them, an iterator, and the fastest one the
/// domain has: `GridDomain::neighbours`, the same precomputed moves the
/// two engines of `planners` read, without allocating.
fn pathfinding_cost(d: &GridDomain, start: Cell, goal: Cell, expanded: &mut u64) -> Option<f64> {
    let h = |c: &Cell| {
        OrderedFloat(heuristics::octile(
            [c.0 as f64, c.1 as f64],
            [goal.0 as f64, goal.1 as f64],
        ))
    };
    let succ = |c: &Cell| {
        *expanded += 1;
        d.neighbours(*c).map(|(n, cost)| (n, OrderedFloat(cost)))
    };
    pathfinding::directed::astar::astar(&start, succ, h, |c| *c == goal).map(|(_, c)| c.0)
}

/// The same answer: the cost of an optimal path, up to the rounding of
/// sums taken in another order.
fn same_cost(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * b.max(1.0)
}

/// The three solvers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Solver {
    Dense,
    Generic,
    Pathfinding,
}

const SOLVERS: [Solver; 3] = [Solver::Dense, Solver::Generic, Solver::Pathfinding];

impl Solver {
    fn name(self) -> &'static str {
        match self {
            Solver::Dense => "dense",
            Solver::Generic => "generic",
            Solver::Pathfinding => "pathfinding",
        }
    }
}

/// Reused engines, so that a pass measures searching, not allocating.
struct Engines {
    dense: DenseAStar<GridDomain>,
    generic: AStar<GridDomain>,
}

impl Engines {
    fn new() -> Self {
        Engines {
            dense: DenseAStar::new(),
            generic: AStar::new(),
        }
    }

    /// Solves row `k` of `set` with `who`: the cost and the expansions.
    fn solve(&mut self, who: Solver, set: &mut MapSet, k: usize) -> (f64, u64) {
        let row = &set.rows[k];
        let d = &mut set.domain;
        d.goal = row.goal;
        let d = &*d;
        let h = |c: &Cell| d.octile(c);
        match who {
            Solver::Dense => {
                let out = self.dense.solve(d, row.start, &h, &mut Unlimited);
                assert_eq!(out.status, Status::Reached);
                (out.cost, out.stats.expanded)
            }
            Solver::Generic => {
                let out = self.generic.solve(d, row.start, &h, &mut Unlimited);
                assert_eq!(out.status, Status::Reached);
                (out.cost, out.stats.expanded)
            }
            Solver::Pathfinding => {
                let mut expanded = 0;
                let cost =
                    pathfinding_cost(d, row.start, row.goal, &mut expanded).expect("reachable");
                (cost, expanded)
            }
        }
    }

    /// Solves every row of `sets` with `who`, checking every answer; the
    /// expansions.
    fn pass(&mut self, who: Solver, sets: &mut [MapSet]) -> u64 {
        let mut expanded = 0;
        for set in sets.iter_mut() {
            for k in 0..set.rows.len() {
                let (cost, e) = self.solve(who, set, k);
                let row = &set.rows[k];
                assert!(
                    matches_optimal(cost, row.optimal),
                    "{}: line {}",
                    set.name,
                    row.line
                );
                assert!(same_cost(cost, set.reference[k]), "line {}", row.line);
                expanded += e;
            }
        }
        black_box(expanded)
    }
}

/// Passes of the interleaved ratio measurement.
const RATIO_PASSES: usize = 21;

/// The interleaved measurement: each problem solved by the three in
/// turn (rotating who goes first), RATIO_PASSES times; a problem's time
/// is its fastest pass (a preemption only slows a pass down). Prints the
/// sums, the ratios and the expansions per second at those times.
fn interleaved(sets: &mut [MapSet], engines: &mut Engines) {
    let mut best: Vec<Vec<[Duration; 3]>> = sets
        .iter()
        .map(|s| vec![[Duration::MAX; 3]; s.rows.len()])
        .collect();
    let mut expanded = vec![[0_u64; 3]; sets.len()];
    let mut j = 0;
    for pass in 0..RATIO_PASSES {
        for (m, set) in sets.iter_mut().enumerate() {
            for (k, fastest) in best[m].iter_mut().enumerate() {
                let mut costs = [0.0; 3];
                for r in 0..3 {
                    let who = (pass + j + r) % 3;
                    let t0 = Instant::now();
                    let (cost, e) = engines.solve(SOLVERS[who], set, k);
                    fastest[who] = fastest[who].min(t0.elapsed());
                    costs[who] = cost;
                    if pass == 0 {
                        expanded[m][who] += e;
                    }
                }
                // The same answers from the three.
                assert!(
                    costs.iter().all(|&c| same_cost(c, costs[2])),
                    "{}: line {}: costs {costs:?}",
                    set.name,
                    set.rows[k].line
                );
                j += 1;
            }
        }
    }
    let secs = |m: usize, who: usize| best[m].iter().map(|b| b[who].as_secs_f64()).sum::<f64>();
    let mut total = [0.0; 3];
    let mut total_expanded = [0; 3];
    for (m, set) in sets.iter().enumerate() {
        let t: Vec<f64> = (0..3).map(|w| secs(m, w)).collect();
        eprintln!(
            "astar: {:>16} ({:>3} problems): {}; dense / pathfinding {:.3}, generic / pathfinding {:.3}",
            set.name,
            set.rows.len(),
            (0..3)
                .map(|w| format!(
                    "{} {:.2} ms, {} exp, {:.2} M exp/s",
                    SOLVERS[w].name(),
                    t[w] * 1e3,
                    expanded[m][w],
                    expanded[m][w] as f64 / t[w] / 1e6
                ))
                .collect::<Vec<_>>()
                .join("; "),
            t[0] / t[2],
            t[1] / t[2],
        );
        for w in 0..3 {
            total[w] += t[w];
            total_expanded[w] += expanded[m][w];
        }
    }
    eprintln!(
        "astar: all maps, fastest of {RATIO_PASSES} interleaved passes per problem, summed: {}",
        (0..3)
            .map(|w| format!(
                "{} {:.2} ms ({:.2} M exp/s)",
                SOLVERS[w].name(),
                total[w] * 1e3,
                total_expanded[w] as f64 / total[w] / 1e6
            ))
            .collect::<Vec<_>>()
            .join(", ")
    );
    eprintln!(
        "astar: ratios: dense / pathfinding {:.3} (pathfinding / dense {:.2}x), \
         generic / pathfinding {:.3}, dense / generic {:.3}",
        total[0] / total[2],
        total[2] / total[0],
        total[1] / total[2],
        total[0] / total[1],
    );
}

fn bench_astar(c: &mut Criterion) {
    let mut sets = problems(4);
    let count: usize = sets.iter().map(|s| s.rows.len()).sum();
    let mut engines = Engines::new();
    // The work of one pass over the set, counted once outside the timing.
    let expanded: Vec<u64> = SOLVERS
        .iter()
        .map(|&who| engines.pass(who, &mut sets))
        .collect();
    eprintln!(
        "astar: {count} problems per pass; expansions per pass: dense {}, generic {}, \
         pathfinding {}",
        expanded[0], expanded[1], expanded[2]
    );
    // Criterion calls a closure only for a benchmark its filter selects:
    // the interleaved measurement runs before the first selected one.
    let mut ratios_done = false;
    let mut ratios = |sets: &mut [MapSet], engines: &mut Engines| {
        if !std::mem::replace(&mut ratios_done, true) {
            interleaved(sets, engines);
        }
    };
    let mut group = c.benchmark_group("astar");
    for (w, &who) in SOLVERS.iter().enumerate() {
        group.throughput(Throughput::Elements(expanded[w]));
        group.bench_function(who.name(), |b| {
            ratios(&mut sets, &mut engines);
            b.iter(|| engines.pass(who, &mut sets));
        });
    }
    group.finish();
    let mut group = c.benchmark_group("astar_map");
    for m in 0..sets.len() {
        for &who in &SOLVERS {
            let e = engines.pass(who, &mut sets[m..=m]);
            group.throughput(Throughput::Elements(e));
            let id = format!("{}/{}", sets[m].name, who.name());
            group.bench_function(id, |b| {
                ratios(&mut sets, &mut engines);
                b.iter(|| engines.pass(who, &mut sets[m..=m]));
            });
        }
    }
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
