//! Mixed pairs: a search robot with an ALG1 partner, under each partner
//! model of the search robot (`search::partner`), beside the search pair.
//!
//! ```text
//! cargo run --release --example mixed_pairs -- [SCENE...]
//! ```
//!
//! Scenes are built-in names or scenario files (default: `fig8-rotate`
//! `corridor-460` `den312d-room`). Per run: the outcome, the finish time,
//! its ratio to the search pair's, the share of stalled steps (the
//! definition of the `ctg_study` example: the default cost-to-go field of
//! the instance falls by less than a quarter of a unit of time per step
//! over a window of 8 steps around the step), and when a `detect` robot
//! stopped trusting its plans for the partner. Runs are deterministic.

use ladder::policy::{Alg1, Alg1Params, Policy};
use ladder::scenario::file;
use ladder::search::stall::{StallParams, instrument, stalled_share};
use ladder::search::{PartnerModel, SearchConfig, SearchPolicy};
use ladder::sim::{SimConfig, simulate};
use rayon::prelude::*;

/// A robot of a run: search with a partner model, or ALG1.
#[derive(Clone, Copy)]
enum Robot {
    Search(&'static str),
    Alg1,
}

impl Robot {
    fn label(self) -> String {
        match self {
            Robot::Search(m) => format!("search({m})"),
            Robot::Alg1 => "ALG1".into(),
        }
    }
}

struct Row {
    scene: String,
    pair: String,
    outcome: String,
    finish: Option<u64>,
    stalled: f64,
    switched: String,
}

fn run(name: &str, robots: [Robot; 2]) -> Row {
    let s = file::resolve(name).unwrap_or_else(|e| panic!("{name}: {e}"));
    let inst = &s.instance;
    let sim = SimConfig {
        step_limit: s.run.step_limit.unwrap_or(5000),
        ..SimConfig::default()
    };
    let speeds = [inst.pair.robots[0].max_speed, inst.pair.robots[1].max_speed];
    let mut search: [Option<SearchPolicy>; 2] = [0, 1].map(|i| match robots[i] {
        Robot::Search(m) => Some(SearchPolicy::new(
            SearchConfig {
                partner: PartnerModel::parse(m).expect("a partner model"),
                ..SearchConfig::default()
            },
            speeds[1 - i],
        )),
        Robot::Alg1 => None,
    });
    let mut alg1 = [0, 1].map(|i| Alg1::new(Alg1Params::default(), speeds[1 - i]));
    let [s0, s1] = &mut search;
    let [a0, a1] = &mut alg1;
    let p0: &mut dyn Policy = match s0 {
        Some(p) => p,
        None => a0,
    };
    let p1: &mut dyn Policy = match s1 {
        Some(p) => p,
        None => a1,
    };
    let (sum, trace) = simulate(inst, &sim, [p0, p1]).expect("valid instance");
    let field = instrument(inst);
    let switched = search
        .iter()
        .flatten()
        .map(|p| {
            p.partner_switched_at().map_or_else(
                || format!("- ({:.3})", p.partner_plan_error()),
                |t| t.to_string(),
            )
        })
        .collect::<Vec<_>>()
        .join(" ");
    Row {
        scene: s.name,
        pair: format!("{} + {}", robots[0].label(), robots[1].label()),
        outcome: sum.outcome.label().to_string(),
        finish: sum.outcome.finish_time(),
        stalled: stalled_share(&field, &trace, &StallParams::default()),
        switched,
    }
}

fn main() {
    let mut scenes: Vec<String> = std::env::args().skip(1).collect();
    if scenes.is_empty() {
        scenes = ["fig8-rotate", "corridor-460", "den312d-room"]
            .map(String::from)
            .to_vec();
    }
    let models = ["plan", "observed", "detect", "identify", "alg1"];
    let mut jobs: Vec<(String, [Robot; 2])> = Vec::new();
    for s in &scenes {
        jobs.push((s.clone(), [Robot::Search("identify"); 2]));
        for m in models {
            jobs.push((s.clone(), [Robot::Alg1, Robot::Search(m)]));
            jobs.push((s.clone(), [Robot::Search(m), Robot::Alg1]));
        }
    }
    let rows: Vec<Row> = jobs.par_iter().map(|(s, r)| run(s, *r)).collect();
    println!(
        "{:<14} {:<34} {:>10} {:>6} {:>7} {:>7}  switched (A B; else the largest windowed plan error)",
        "scene", "pair (A + B)", "outcome", "finish", "/pair", "stall%"
    );
    let mut pair_finish = None;
    for r in &rows {
        if r.pair.starts_with("search(identify) + search") {
            pair_finish = r.finish;
        }
        let ratio = match (r.finish, pair_finish) {
            (Some(f), Some(p)) => format!("{:.3}", f as f64 / p as f64),
            _ => "-".into(),
        };
        println!(
            "{:<14} {:<34} {:>10} {:>6} {:>7} {:>6.1}%  {}",
            r.scene,
            r.pair,
            r.outcome,
            r.finish.map_or("-".into(), |f| f.to_string()),
            ratio,
            100.0 * r.stalled,
            r.switched
        );
    }
}
