//! Produces the tables of `docs/rths-benchmarks.md`: suboptimality and
//! expansions per move against the lookahead (1, 4, 16, 64, 256) for
//! LRTA*, LSS-LRTA* and RTAA* on all 1,422 rows of the bundled Moving AI
//! scenarios, as Markdown on stdout.
//!
//! Run: `cargo run --release --example rths_benchmarks`.
//! The data comes from `LADDER_MOVINGAI_DIR` or `data/movingai` in
//! the repository.

use ladder::bench::grid::{GridArgs, GridSummary, run_grid};
use ladder::scenario::movingai::{benchmark_pairs, data_dir};
use planners::PlannerId as PlannerKind;

const LOOKAHEADS: [u64; 5] = [1, 4, 16, 64, 256];
const PLANNERS: [PlannerKind; 3] = [PlannerKind::Lrta, PlannerKind::LssLrta, PlannerKind::Rtaa];

/// Totals over the five maps for one planner and lookahead.
#[derive(Default)]
struct Total {
    problems: usize,
    solved: usize,
    sub_sum: f64,
    sub_max: f64,
    moves: f64,
    actions: f64,
    expansions: f64,
    max_per_move: u64,
    ms: f64,
    per_map: Vec<(String, f64)>,
}

impl Total {
    fn add(&mut self, s: &GridSummary) {
        self.problems += s.problems;
        self.solved += s.solved;
        self.sub_sum += s.mean_suboptimality * s.solved as f64;
        self.sub_max = self.sub_max.max(s.max_suboptimality);
        self.moves += s.moves as f64;
        self.actions += s.actions as f64;
        self.expansions += s.mean_expansions_per_move * s.moves as f64;
        self.max_per_move = self.max_per_move.max(s.max_expansions_per_move);
        self.ms += s.total_ms;
        let name = ladder::scenario::movingai::basename(&s.map)
            .trim_end_matches(".map")
            .to_string();
        self.per_map.push((name, s.mean_suboptimality));
    }
}

fn main() {
    let dir = data_dir();
    let pairs = benchmark_pairs(&dir).expect("the Moving AI data in data/movingai");
    let mut results = Vec::new();
    for kind in PLANNERS {
        for lookahead in LOOKAHEADS {
            let mut t = Total::default();
            for (map, scen) in &pairs {
                let mut args = GridArgs::new(map.clone(), scen.clone(), kind);
                args.lookahead = lookahead;
                t.add(&run_grid(&args).expect("a valid benchmark"));
            }
            assert_eq!(t.solved, t.problems, "{kind:?} {lookahead}");
            eprintln!("{kind:?} lookahead {lookahead}: {:.0} ms", t.ms);
            results.push((kind, lookahead, t));
        }
    }
    let name = |k: PlannerKind| match k {
        PlannerKind::Lrta => "LRTA* (depth)",
        PlannerKind::LssLrta => "LSS-LRTA*",
        PlannerKind::Rtaa => "RTAA*",
        _ => unreachable!(),
    };
    let header = || {
        let mut h = String::from("| planner |");
        for l in LOOKAHEADS {
            h += &format!(" {l} |");
        }
        h += "\n|---|";
        h += &"---:|".repeat(LOOKAHEADS.len());
        h
    };
    let table = |title: &str, cell: &dyn Fn(&Total) -> String| {
        println!("### {title}\n\n{}", header());
        for kind in PLANNERS {
            let mut line = format!("| {} |", name(kind));
            for (_, _, t) in results.iter().filter(|(k, _, _)| *k == kind) {
                line += &format!(" {} |", cell(t));
            }
            println!("{line}");
        }
        println!();
    };
    let problems = results[0].2.problems;
    println!("All {problems} rows solved by every planner at every lookahead.\n");
    table("Mean suboptimality (cost / optimal)", &|t| {
        format!("{:.3}", t.sub_sum / t.solved as f64)
    });
    table("Max suboptimality", &|t| format!("{:.2}", t.sub_max));
    table("Mean expansions per move (planning call)", &|t| {
        format!("{:.1}", t.expansions / t.moves)
    });
    table("Max expansions in one move", &|t| {
        t.max_per_move.to_string()
    });
    table("Mean total expansions per problem", &|t| {
        format!("{:.0}", t.expansions / t.problems as f64)
    });
    table("Mean actions per move", &|t| {
        format!("{:.2}", t.actions / t.moves)
    });
    table("Planning time, all rows (ms)", &|t| format!("{:.0}", t.ms));
    println!("### Mean suboptimality per map\n");
    let maps: Vec<String> = results[0]
        .2
        .per_map
        .iter()
        .map(|(m, _)| m.clone())
        .collect();
    let mut h = String::from("| planner | lookahead |");
    for m in &maps {
        h += &format!(" {m} |");
    }
    println!("{h}\n|---|---:|{}", "---:|".repeat(maps.len()));
    for (kind, lookahead, t) in &results {
        let mut line = format!("| {} | {lookahead} |", name(*kind));
        for (_, s) in &t.per_map {
            line += &format!(" {s:.3} |");
        }
        println!("{line}");
    }
}
