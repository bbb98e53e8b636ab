//! Diagnosis of the search's action set along a run: replays the default
//! pair on a scene and, at the steps given, lists every action's validity
//! and the heuristic after it (the one-step view of the planner).
//! `cargo run --release --example ctg_actions -- SCENE T1,T2,... [KEY=VALUE ...]`
//! (keys: `anyangle`, `dirs`, `track`, `budget`).
use ladder::search::{LadderModel, PairHeuristic, SearchConfig, SearchPolicy};
use ladder::sim::{SimConfig, simulate};
use planners::{Domain, Heuristic};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let sc = ladder::scenario::file::resolve(&args[0]).expect("scene");
    let ts: Vec<usize> = args[1].split(',').map(|t| t.parse().unwrap()).collect();
    let inst = &sc.instance;
    let mut config = SearchConfig::default();
    for kv in args.iter().skip(2) {
        let (k, v) = kv.split_once('=').expect("KEY=VALUE");
        match k {
            "anyangle" => config.heuristic.field.any_angle = v.parse().unwrap(),
            "dirs" => config.heuristic.field.directions = v.parse().unwrap(),
            "track" => config.model.actions.track = v.parse().unwrap(),
            "along" => config.heuristic.along = v.parse().unwrap(),
            "budget" => config.set_budget(v.parse().unwrap()),
            _ => panic!("key {k}"),
        }
    }
    let speeds = [inst.pair.robots[0].max_speed, inst.pair.robots[1].max_speed];
    let mut a = SearchPolicy::new(config.clone(), speeds[1]);
    let mut b = SearchPolicy::new(config.clone(), speeds[0]);
    let sim = SimConfig {
        step_limit: 6000,
        ..SimConfig::default()
    };
    let (_, trace) = simulate(inst, &sim, [&mut a, &mut b]).expect("valid");
    let h = PairHeuristic::new(
        &inst.pair,
        &inst.world,
        &inst.goal,
        config.model.finish_tolerance,
        &inst.start.pos,
        &config.heuristic,
    );
    let model = LadderModel {
        pair: inst.pair,
        world: inst.world.clone(),
        goal: inst.goal,
        params: config.model.clone(),
        guide: h.field.clone(),
        clearance: h.field.as_ref().map(|f| f.clearance().clone()),
        memo: Default::default(),
    };
    for &t in &ts {
        let s = ladder::model::PairState {
            pos: trace.steps[t].pos,
        };
        let mut acts = Vec::new();
        model.actions(&s, &mut acts);
        let mut succ = Vec::new();
        model.successors(&s, &mut succ);
        let h0 = h.estimate(&s);
        println!(
            "t={t} h {h0:.2} executed vA {:?} vB {:?}",
            trace.steps[t].vel[0], trace.steps[t].vel[1]
        );
        let mut rows: Vec<(f64, usize, bool, [ladder::model::Vector; 2])> = acts
            .iter()
            .enumerate()
            .map(|(k, act)| {
                let next = model.apply(&s, act);
                let ok = succ.iter().any(|x| x.action == *act);
                (h0 - h.estimate(&next), k, ok, *act)
            })
            .collect();
        rows.sort_by(|x, y| y.0.total_cmp(&x.0));
        for (p, k, ok, act) in rows.iter().take(12) {
            // The best two-step progress through this action.
            let next = model.apply(&s, act);
            let mut s2 = Vec::new();
            model.successors(&next, &mut s2);
            let best2 = s2
                .iter()
                .map(|x| h0 - h.estimate(&x.state))
                .fold(f64::NEG_INFINITY, f64::max);
            let d = (next.pos[1] - next.pos[0]).norm();
            println!(
                "  #{k:>3} {} progress {p:.3} two-step {best2:.3} D {d:.2} vA ({:.2},{:.2}) vB ({:.2},{:.2})",
                if *ok { "ok " } else { "BAD" },
                act[0].x,
                act[0].y,
                act[1].x,
                act[1].y
            );
        }
        for (p, k, ok, act) in rows.iter().filter(|r| r.1 >= 90) {
            println!(
                "  field #{k} {} progress {p:.3} vA ({:.2},{:.2}) vB ({:.2},{:.2})",
                if *ok { "ok " } else { "BAD" },
                act[0].x,
                act[0].y,
                act[1].x,
                act[1].y
            );
        }
    }
}
