//! Calibrates the free-space heuristic apart from where its claims are
//! measured (docs/search.md, "The heuristic in free space").
//!
//! Candidates: `old`, the heuristic of free space until issue 11's last
//! round (`HeuristicKind::Admissible`: `PairBound` with the rotation gain
//! 2.6), and the default `Auto` (the cost-to-go field) with
//! `HeuristicParams::free_nodes` = each given number. For every candidate
//! it runs ALG1 and the default search (LSS-LRTA*, 16 expansions) on the
//! two calibration grids (`calibration_grid`: L = 300, 500;
//! `short_calibration_grid`: L = 150, 250; both alpha = 2.5, 7.5, ..., 87.5
//! and k = 1..5) and, for the record, on the paper's Fig. 5 grid the
//! `search.fig5.*` claims are measured on, and prints per grid the number of
//! instances at or below ALG1's finish time, the mean ratio to the lower
//! bound and the wall time of the grid (all candidates in one run, so the
//! times compare). The choice is made on the calibration grids alone: the
//! most instances at or below ALG1 over both, ties broken by the lower mean
//! ratio.
//!
//! `cargo run --release --example free_nodes [-- CANDIDATE...]`
//! (default: old 25000 50000 100000 250000).

use ladder::paper::sec3::fig5_instances;
use ladder::paper::sec5::{GridScore, calibration_grid, fig5_pairs_on, short_calibration_grid};
use ladder::search::SearchConfig;
use ladder::search::heuristic::HeuristicKind;

fn config_of(candidate: &str) -> SearchConfig {
    let mut config = SearchConfig::default();
    if candidate == "old" {
        config.heuristic.kind = HeuristicKind::Admissible;
    } else {
        config.heuristic.free_nodes = candidate
            .parse()
            .unwrap_or_else(|_| panic!("CANDIDATE `{candidate}`: expected `old` or a number"));
    }
    config
}

fn main() {
    let candidates: Vec<String> = {
        let args: Vec<String> = std::env::args().skip(1).collect();
        if args.is_empty() {
            ["old", "25000", "50000", "100000", "250000"]
                .map(String::from)
                .to_vec()
        } else {
            args
        }
    };
    // Fail on a bad candidate before any run.
    let configs: Vec<SearchConfig> = candidates.iter().map(|c| config_of(c)).collect();
    let grids = [
        ("calibration (L 300, 500)", calibration_grid(), true),
        (
            "short calibration (L 150, 250)",
            short_calibration_grid(),
            true,
        ),
        ("fig5 (L 200, 400)", fig5_instances(), false),
    ];
    println!("| candidate | grid | at or below ALG1 | mean ratio (ALG1) | wall s |");
    println!("|---|---|---|---|---|");
    let mut best: Option<(String, usize, f64)> = None;
    for (candidate, config) in candidates.iter().zip(&configs) {
        let (mut at_most, mut ratio_sum, mut n) = (0usize, 0.0f64, 0usize);
        for (name, grid, calibrates) in &grids {
            let t0 = std::time::Instant::now();
            let rows = fig5_pairs_on(grid, config).expect("the grids are valid instances");
            let s = GridScore::of(&rows);
            println!(
                "| {candidate} | {name} | {} of {} | {:.4} ({:.4}) | {:.1} |",
                s.at_most_alg1,
                s.instances,
                s.mean_ratio,
                s.alg1_mean_ratio,
                t0.elapsed().as_secs_f64()
            );
            if *calibrates {
                at_most += s.at_most_alg1;
                ratio_sum += s.mean_ratio * s.instances as f64;
                n += s.instances;
            }
        }
        let mean = ratio_sum / n as f64;
        println!("| {candidate} | both calibration grids | {at_most} of {n} | {mean:.4} | |");
        let better = best
            .as_ref()
            .is_none_or(|(_, b, m)| (at_most, -mean) > (*b, -*m));
        if better {
            best = Some((candidate.clone(), at_most, mean));
        }
    }
    if let Some((c, at_most, mean)) = best {
        println!(
            "chosen on the calibration grids: {c} ({at_most} at or below ALG1, mean ratio {mean:.4})"
        );
    }
}
