//! Criterion benches of the world's collision and clearance queries against
//! the number of obstacles (issue 13): `World::check_step` and
//! `World::nearest_to_disk` on worlds of 10, 100, 1,000 and 10,000 random
//! (seeded) rectangles.
//!
//! The rectangles keep one density whatever their number: the square they
//! lie in has side `200 sqrt(n)` (one rectangle per 200 x 200 on average,
//! sides 5 to 50), as a larger map has more walls rather than more walls
//! per room. So each query comes near about as many obstacles at every
//! size, and what grows with `n` is the cost of finding them: a scan of
//! every obstacle grows linearly, the bounding-volume hierarchy
//! logarithmically. The queries are the search robots' kind: 1,000 seeded
//! states of the default pair (ladder 100, radius 10) anywhere in the
//! square, each stepped by at most one unit per robot; some collide, most
//! do not. One iteration runs all 1,000 (criterion's throughput: time per
//! query).
//!
//! `cargo bench --bench world`

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use ladder::model::{Pair, PairState, Point, Vector};
use ladder::world::{Obstacle, World};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;

/// The obstacle counts.
const SIZES: [usize; 4] = [10, 100, 1_000, 10_000];
/// Queries per iteration.
const QUERIES: usize = 1_000;

/// `n` random rectangles in the square of side `200 sqrt(n)`, and that side.
fn world(n: usize, seed: u64) -> (World, f64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let side = 200.0 * (n as f64).sqrt();
    let obstacles = (0..n)
        .map(|_| {
            let lo = Point::new(rng.random_range(0.0..side), rng.random_range(0.0..side));
            let size = Vector::new(rng.random_range(5.0..50.0), rng.random_range(5.0..50.0));
            Obstacle::rectangle(lo, lo + size).expect("positive sides")
        })
        .collect();
    (World::with_obstacles(obstacles), side)
}

/// Seeded steps of the default pair in the square: (from, to).
fn steps(side: f64, seed: u64) -> Vec<(PairState, PairState)> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let unit = |rng: &mut ChaCha8Rng| {
        let a = rng.random_range(0.0..std::f64::consts::TAU);
        Vector::new(a.cos(), a.sin())
    };
    (0..QUERIES)
        .map(|_| {
            let a = Point::new(rng.random_range(0.0..side), rng.random_range(0.0..side));
            let b = a + unit(&mut rng) * 100.0;
            let from = PairState::new(a, b);
            let to = PairState::new(a + unit(&mut rng), b + unit(&mut rng));
            (from, to)
        })
        .collect()
}

fn check_step(c: &mut Criterion) {
    let pair = Pair::default();
    let mut g = c.benchmark_group("check_step");
    g.throughput(Throughput::Elements(QUERIES as u64));
    for n in SIZES {
        let (w, side) = world(n, 1);
        let queries = steps(side, 2);
        let hits = queries
            .iter()
            .filter(|(a, b)| w.check_step(&pair, a, b).is_some())
            .count();
        eprintln!("check_step, {n} obstacles: {hits} of {QUERIES} steps collide");
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |bench, _| {
            bench.iter(|| {
                queries
                    .iter()
                    .filter(|(a, b)| black_box(w.check_step(&pair, a, b)).is_some())
                    .count()
            })
        });
    }
    g.finish();
}

fn nearest_to_disk(c: &mut Criterion) {
    let mut g = c.benchmark_group("nearest_to_disk");
    g.throughput(Throughput::Elements(QUERIES as u64));
    for n in SIZES {
        let (w, side) = world(n, 1);
        let queries = steps(side, 3);
        g.bench_with_input(BenchmarkId::from_parameter(n), &n, |bench, _| {
            bench.iter(|| {
                queries
                    .iter()
                    .filter(|(a, _)| black_box(w.nearest_to_disk(a.pos[0], 10.0, 20.0)).is_some())
                    .count()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, check_step, nearest_to_disk);
criterion_main!(benches);
