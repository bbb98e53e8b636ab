//! The lower bounds of the pair's finish time from the start, old and new,
//! on the search comparison's scenes (issue 11, item 5).
//!
//! ```text
//! cargo run --release --example lower_bound
//! ```
//!
//! For each scene: the old bound (`PairBound`: each robot alone on a
//! rasterized field, the midpoint, the rotation), the new one
//! (`PairLowerBound`: the robots and the midpoint tied to one homotopy
//! class, exact shortest paths among the obstacles, the midpoint sharing
//! the speed budget with the turn), the new one decoupled (each point
//! alone), its components, the time to build it and the mean time of one
//! estimate, exact and with the corner cache of 5 units (warm).

use ladder::search::PairBound;
use ladder::search::bound::{BoundParams, PairLowerBound};
use ladder::sim::Instance;
use std::time::Instant;

fn scenes() -> Vec<(String, Instance)> {
    let mut v = vec![
        (
            "fig8".to_string(),
            ladder::scenario::file::named("fig8").unwrap().instance,
        ),
        (
            "fig8-rotate".to_string(),
            ladder::scenario::file::named("fig8-rotate")
                .unwrap()
                .instance,
        ),
    ];
    for name in ["den312d-room", "den312d-passage"] {
        let s = ladder::scenario::file::builtin(name)
            .expect("a built-in scenario")
            .expect("it loads");
        v.push((name.to_string(), s.instance));
    }
    for i in 0..=13 {
        let l = 400.0 + 10.0 * f64::from(i);
        let inst = ladder::scenario::file::corridor(l)
            .expect("the corridor builds")
            .instance;
        v.push((format!("corridor-{l}"), inst));
    }
    v
}

fn main() {
    let tol = 0.1;
    let params = BoundParams::default();
    println!(
        "{:<16} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>7} {:>6} {:>5} {:>8} {:>8} {:>8}",
        "scene",
        "old",
        "new",
        "decoup",
        "A",
        "B",
        "mid",
        "mid+rot",
        "rot",
        "holes",
        "build ms",
        "query us",
        "cached"
    );
    for (name, inst) in scenes() {
        let old = PairBound::new(
            &inst.pair,
            &inst.world,
            &inst.goal,
            tol,
            5.0,
            &inst.start.pos,
        )
        .estimate(&inst.start);
        let t0 = Instant::now();
        let b = PairLowerBound::new(&inst, tol, &params);
        let build = t0.elapsed().as_secs_f64() * 1e3;
        let p = b.parts(&inst.start);
        // Query time: the start and small displacements of it.
        let n = 200;
        let t1 = Instant::now();
        let mut acc = 0.0;
        for k in 0..n {
            let mut s = inst.start;
            s.pos[0].x += f64::from(k) * 0.01;
            acc += b.estimate(&s);
        }
        let query = t1.elapsed().as_secs_f64() * 1e6 / f64::from(n);
        assert!(acc.is_finite());
        // The same with the corner cache (5 units), warmed by one pass.
        let cached = PairLowerBound::new(
            &inst,
            tol,
            &BoundParams {
                cache_cell: Some(5.0),
                ..params
            },
        );
        let states: Vec<_> = (0..n)
            .map(|k| {
                let mut s = inst.start;
                s.pos[0].x += f64::from(k) * 0.01;
                s
            })
            .collect();
        for s in &states {
            acc += cached.estimate(s);
        }
        let t2 = Instant::now();
        for s in &states {
            acc += cached.estimate(s);
        }
        let query_cached = t2.elapsed().as_secs_f64() * 1e6 / f64::from(n);
        assert!(acc.is_finite());
        println!(
            "{:<16} {:>7.1} {:>7.1} {:>7.1} {:>7.1} {:>7.1} {:>7.1} {:>7.1} {:>6.1} {:>5} {:>8.1} {:>8.1} {:>8.1}",
            name,
            old,
            p.max(),
            p.decoupled(),
            p.robot_a,
            p.robot_b,
            p.midpoint,
            p.midpoint_turning,
            p.rotation,
            b.punctures().len(),
            build,
            query,
            query_cached
        );
        for (who, s) in ["A", "B", "mid"].iter().zip(b.field_stats()) {
            println!(
                "    {who:<3} vertices {:>5} edges {:>7} settled {:>7} reach {:>8.1}",
                s.vertices, s.edges, s.settled, s.reach
            );
        }
    }
}
