//! Calibrates `HeuristicParams::rotation_gain` apart from where its claims
//! are measured (docs/search.md, "Calibrating `rotation_gain`").
//!
//! For every gain it runs ALG1 and the default search (LSS-LRTA*, 16
//! expansions) on the calibration grid (L = 300, 500; alpha = 2.5, 7.5, ...,
//! 87.5; k = 1..5) and, for the record, on the paper's Fig. 5 grid the
//! `search.fig5.*` claims are measured on, and prints per grid the number of
//! instances at or below ALG1's finish time and the mean ratio to the lower
//! bound. The gain is chosen on the calibration grid alone: the most
//! instances at or below ALG1, ties broken by the lower mean ratio.
//!
//! `cargo run --release --example rotation_gain [-- GAIN...]`
//! (default gains: 1 1.5 2 2.4 2.5 2.6 2.75 3).

use ladder::paper::sec3::fig5_instances;
use ladder::paper::sec5::{GridScore, calibration_grid, fig5_pairs_on};
use ladder::search::SearchConfig;

fn main() {
    let gains: Vec<f64> = {
        let args: Vec<f64> = std::env::args()
            .skip(1)
            .map(|a| {
                a.parse()
                    .unwrap_or_else(|_| panic!("GAIN `{a}`: expected a number"))
            })
            .collect();
        if args.is_empty() {
            vec![1.0, 1.5, 2.0, 2.4, 2.5, 2.6, 2.75, 3.0]
        } else {
            args
        }
    };
    let grids = [
        ("calibration", calibration_grid()),
        ("fig5", fig5_instances()),
    ];
    let t0 = std::time::Instant::now();
    println!("| gain | grid | at or below ALG1 | mean ratio (ALG1) |");
    println!("|---|---|---|---|");
    let mut best: Option<(f64, GridScore)> = None;
    for &gain in &gains {
        let mut config = SearchConfig::default();
        config.heuristic.rotation_gain = gain;
        for (name, grid) in &grids {
            let rows = fig5_pairs_on(grid, &config).expect("the grids are valid instances");
            let s = GridScore::of(&rows);
            println!(
                "| {gain} | {name} | {} of {} | {:.4} ({:.4}) |",
                s.at_most_alg1, s.instances, s.mean_ratio, s.alg1_mean_ratio
            );
            if *name == "calibration" {
                let better = best.is_none_or(|(_, b)| {
                    (s.at_most_alg1, -s.mean_ratio) > (b.at_most_alg1, -b.mean_ratio)
                });
                if better {
                    best = Some((gain, s));
                }
            }
        }
    }
    if let Some((gain, s)) = best {
        println!(
            "chosen on the calibration grid: {gain} ({} of {} at or below ALG1, mean ratio {:.4})",
            s.at_most_alg1, s.instances, s.mean_ratio
        );
    }
    eprintln!("{:.1?}", t0.elapsed());
}
