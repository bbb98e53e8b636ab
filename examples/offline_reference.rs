//! The offline reference of the search comparison (issue 11, item 4): A* on
//! the search robots' own discretization (`LadderModel` with the true
//! speeds, the default actions and keys, keep-first merging) with an
//! *admissible* heuristic, and, where plain A* does not finish within the
//! time limit, bounded-suboptimal searches with the same heuristic:
//! weighted A* (`f = g + w h`) and focal search (A*_eps, Pearl and Kim
//! 1982: among the open nodes with `g + h <= w * min(g + h)`, expand the one
//! the search robots' own, inadmissible `PairHeuristic` likes best).
//!
//! ```text
//! cargo run --release --example offline_reference -- fig8 fig8-rotate
//! cargo run --release --example offline_reference -- --seconds 60 --weights 1.5,1.25,1.1 --focal 1.1,1.05 fig8
//! cargo run --release --example offline_reference -- --heuristic old fig8
//! cargo run --release --example offline_reference -- --cache-cell 5 den312d-room
//! ```
//!
//! `--cache-cell S` assembles the heuristic from cached exact bounds at the
//! corners of an `S` grid (for maps with many obstacles; `LB` stays exact).
//!
//! The last row of each scene is today's reference for comparison: weighted
//! A* (w = 1.5) over the search robots' inadmissible `PairHeuristic`
//! (`search::compare::offline_params`); its `C / LB` is proven all the same.
//!
//! Scenes are built-in scenario names or `corridor-L`. For every search the
//! table gives the plan's length `C` (replayed by the simulator), the
//! expansions, the time, the smallest `g + h` on the open list when the
//! search stopped (for plain A* that finished: `C`), and the proven gap
//! `C / LB` to the admissible lower bound `LB` of `PairLowerBound` at the
//! start (what the numbers prove is in `docs/lower-bound.md`).

use ladder::model::{PairState, Side, Vector};
use ladder::search::bound::{BoundParams, PairLowerBound};
use ladder::search::{
    HeuristicParams, LadderModel, ModelParams, OpenLoop, PairBound, PairHeuristic,
};
use ladder::sim::{Instance, SimConfig, simulate};
use planners::{AStar, Deadline, Domain, Either, Expansions, Heuristic, Stop, Successor};
use std::collections::{BTreeSet, BinaryHeap, HashMap};
use std::sync::Arc;
use std::time::{Duration, Instant};

struct Args {
    scenes: Vec<String>,
    seconds: f64,
    weights: Vec<f64>,
    focal: Vec<f64>,
    old: bool,
    max_nodes: u64,
    cache_cell: Option<f64>,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        scenes: Vec::new(),
        seconds: 60.0,
        weights: vec![1.5, 1.25, 1.1],
        focal: vec![1.1, 1.05],
        old: false,
        max_nodes: 30_000_000,
        cache_cell: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(x) = it.next() {
        let mut value = |flag: &str| it.next().ok_or(format!("{flag}: expected a value"));
        match x.as_str() {
            "--seconds" => {
                a.seconds = value("--seconds")?
                    .parse()
                    .map_err(|e| format!("--seconds: expected a number ({e})"))?
            }
            "--weights" => {
                a.weights = value("--weights")?
                    .split(',')
                    .filter(|w| !w.is_empty())
                    .map(|w| w.parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|e| format!("--weights: expected numbers like 1.5,1.1 ({e})"))?
            }
            "--focal" => {
                a.focal = value("--focal")?
                    .split(',')
                    .filter(|w| !w.is_empty())
                    .map(|w| w.parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|e| format!("--focal: expected numbers like 1.1,1.05 ({e})"))?
            }
            "--max-nodes" => {
                a.max_nodes = value("--max-nodes")?
                    .parse()
                    .map_err(|e| format!("--max-nodes: expected a count ({e})"))?
            }
            "--cache-cell" => {
                a.cache_cell = Some(
                    value("--cache-cell")?
                        .parse()
                        .map_err(|e| format!("--cache-cell: expected a length ({e})"))?,
                )
            }
            "--heuristic" => match value("--heuristic")?.as_str() {
                "new" => a.old = false,
                "old" => a.old = true,
                other => return Err(format!("--heuristic: expected new or old, got {other}")),
            },
            s if s.starts_with("--") => return Err(format!("unknown flag {s}")),
            s => a.scenes.push(s.to_string()),
        }
    }
    if a.scenes.is_empty() {
        a.scenes = vec!["fig8".into(), "fig8-rotate".into()];
    }
    Ok(a)
}

/// Stops at a node count (memory) as well as at the deadline.
struct Limit {
    deadline: Either<Expansions, Deadline>,
}

/// One search: its result and what it proved.
struct Found {
    method: &'static str,
    weight: f64,
    cost: Option<u64>,
    expanded: u64,
    seconds: f64,
    open_min_f: f64,
    why: &'static str,
}

fn search<H: Heuristic<PairState>>(
    model: &LadderModel,
    inst: &Instance,
    h: &H,
    weight: f64,
    limit: Limit,
) -> Found {
    let t0 = Instant::now();
    let mut engine = AStar::with_weight(weight);
    engine.set_keep_first_path(true);
    engine.init(model, inst.start, h);
    let mut budget = limit.deadline;
    let stop = engine.run(model, h, &mut budget);
    let seconds = t0.elapsed().as_secs_f64();
    let open_min_f = engine
        .open()
        .map(|id| {
            let n = engine.node(id);
            n.g + n.h
        })
        .fold(f64::INFINITY, f64::min);
    let (cost, why) = match stop {
        Stop::Goal(id) => {
            let plan = Arc::new(engine.path(id));
            (Some(replay(inst, plan)), "reached")
        }
        Stop::Budget => (None, "limit"),
        Stop::Empty => (None, "exhausted"),
        Stop::DepthLimit(_) => (None, "depth"),
    };
    Found {
        method: if weight == 1.0 { "A*" } else { "wA*" },
        weight,
        cost,
        expanded: engine.stats().expanded,
        seconds,
        open_min_f,
        why,
    }
}

/// A node of the focal search.
struct Node {
    state: PairState,
    g: f64,
    h: f64,
    guide: f64,
    parent: usize,
    action: Option<[Vector; 2]>,
}

/// Focal search with keep-first merging: `OPEN` ordered by `f = g + h`
/// (`h` admissible), `FOCAL` the open nodes with `f <= w * f_min`, ordered
/// by `guide` (the search robots' estimate of the cost to go: greedy within
/// the focal list, as in A*_eps), then `f`, then age. A goal
/// is returned when it is selected from `FOCAL`: then `C <= w * f_min`.
fn focal<H: Heuristic<PairState>, G: Heuristic<PairState>>(
    model: &LadderModel,
    inst: &Instance,
    h: &H,
    guide: &G,
    w: f64,
    seconds: f64,
    max_nodes: u64,
) -> Found {
    use std::cmp::Reverse;
    let t0 = Instant::now();
    let bits = |x: f64| x.to_bits(); // f >= 0: bit order is numeric order
    let mut nodes: Vec<Node> = Vec::new();
    let mut index: HashMap<ladder::search::model::StateKey, usize> = HashMap::new();
    let mut open: BTreeSet<(u64, usize)> = BTreeSet::new();
    let mut focal: BinaryHeap<Reverse<(u64, u64, usize)>> = BinaryHeap::new();
    let mut in_focal: Vec<bool> = Vec::new();
    let mut closed: Vec<bool> = Vec::new();
    let push = |nodes: &mut Vec<Node>, n: Node| {
        nodes.push(n);
        nodes.len() - 1
    };
    let root = push(
        &mut nodes,
        Node {
            state: inst.start,
            g: 0.0,
            h: h.estimate(&inst.start),
            guide: guide.estimate(&inst.start),
            parent: usize::MAX,
            action: None,
        },
    );
    index.insert(model.key(&inst.start), root);
    in_focal.push(false);
    closed.push(false);
    open.insert((bits(nodes[root].g + nodes[root].h), root));
    let mut bound = 0.0f64; // w * f_min of the nodes already moved into FOCAL
    let mut expanded = 0u64;
    let mut succ: Vec<Successor<PairState, [Vector; 2]>> = Vec::new();
    let deadline = t0 + Duration::from_secs_f64(seconds);
    let result = loop {
        // Refill FOCAL up to w * f_min.
        let Some(&(fb, _)) = open.iter().next() else {
            break None;
        };
        let fmin = f64::from_bits(fb);
        if w * fmin > bound {
            // Open nodes with f in (bound, w * fmin] join FOCAL; later ones
            // join when they are generated.
            let from = bits(bound);
            bound = w * fmin;
            for &(f, id) in open.range((from, usize::MAX)..=(bits(bound), usize::MAX)) {
                if !in_focal[id] {
                    in_focal[id] = true;
                    let n = &nodes[id];
                    focal.push(Reverse((bits(n.guide), f, id)));
                }
            }
        }
        let Some(Reverse((_, f, id))) = focal.pop() else {
            break None;
        };
        if closed[id] {
            continue;
        }
        if model.is_goal(&nodes[id].state) {
            break Some(id);
        }
        if Instant::now() >= deadline || nodes.len() as u64 >= max_nodes {
            break None;
        }
        closed[id] = true;
        open.remove(&(f, id));
        expanded += 1;
        succ.clear();
        let s = nodes[id].state;
        model.successors(&s, &mut succ);
        for x in succ.drain(..) {
            let key = model.key(&x.state);
            if index.contains_key(&key) {
                continue; // keep-first: the key's first state stays
            }
            let g = nodes[id].g + x.cost;
            let hv = h.estimate(&x.state).max(nodes[id].h - x.cost);
            if !hv.is_finite() {
                continue;
            }
            let j = push(
                &mut nodes,
                Node {
                    state: x.state,
                    g,
                    h: hv,
                    guide: guide.estimate(&x.state),
                    parent: id,
                    action: Some(x.action),
                },
            );
            index.insert(key, j);
            in_focal.push(false);
            closed.push(false);
            let fj = bits(g + hv);
            open.insert((fj, j));
            if g + hv <= bound {
                in_focal[j] = true;
                focal.push(Reverse((bits(nodes[j].guide), fj, j)));
            }
        }
    };
    let seconds = t0.elapsed().as_secs_f64();
    let open_min_f = open
        .iter()
        .next()
        .map_or(f64::INFINITY, |&(f, _)| f64::from_bits(f));
    let (cost, why) = match result {
        Some(mut id) => {
            let mut plan = Vec::new();
            while let Some(a) = nodes[id].action {
                plan.push(a);
                id = nodes[id].parent;
            }
            plan.reverse();
            (Some(replay(inst, Arc::new(plan))), "reached")
        }
        None if open.is_empty() => (None, "exhausted"),
        None => (None, "limit"),
    };
    Found {
        method: "focal",
        weight: w,
        cost,
        expanded,
        seconds,
        open_min_f,
        why,
    }
}

/// The plan executed open loop by the simulator: its finish time.
fn replay(inst: &Instance, plan: Arc<Vec<[ladder::model::Vector; 2]>>) -> u64 {
    let mut a = OpenLoop {
        actions: plan.clone(),
        side: Side::A,
    };
    let mut b = OpenLoop {
        actions: plan.clone(),
        side: Side::B,
    };
    let config = SimConfig {
        step_limit: plan.len() as u64 + 1,
        ..SimConfig::default()
    };
    let (sum, _) = simulate(inst, &config, [&mut a, &mut b]).expect("a valid instance");
    let t = sum
        .outcome
        .finish_time()
        .unwrap_or_else(|| panic!("the plan does not replay: {}", sum.outcome));
    assert_eq!(
        t as usize,
        plan.len(),
        "the simulator finished at another step"
    );
    t
}

fn main() {
    let args = match parse() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("offline_reference: {e}");
            std::process::exit(2);
        }
    };
    let tol = SimConfig::default().finish_tolerance;
    println!(
        "{:<16} {:>6} {:>5} {:>6} {:>9} {:>7} {:>9} {:>8} {:>7} {:>9}",
        "scene", "method", "w", "C", "expanded", "s", "open f", "LB", "C/LB", "stopped"
    );
    for name in &args.scenes {
        let inst = match ladder::scenario::file::resolve(name) {
            Ok(s) => s.instance,
            Err(e) => {
                eprintln!("offline_reference: {name}: {e}");
                std::process::exit(2);
            }
        };
        let model = LadderModel {
            pair: inst.pair,
            world: inst.world.clone(),
            goal: inst.goal,
            params: ModelParams::default(),
            // The 90 leader-follower actions without the cost-to-go's
            // descent actions (the figures of docs/lower-bound.md were
            // measured on this model, before the cost-to-go joined it).
            guide: None,
            clearance: None,
            memo: Default::default(),
        };
        let lb = PairLowerBound::new(&inst, tol, &BoundParams::default()).estimate(&inst.start);
        let new = PairLowerBound::new(
            &inst,
            tol,
            &BoundParams {
                cache_cell: args.cache_cell,
                ..BoundParams::default()
            },
        );
        let old = PairBound::new(
            &inst.pair,
            &inst.world,
            &inst.goal,
            tol,
            5.0,
            &inst.start.pos,
        );
        let old_h = |s: &PairState| old.estimate(s);
        let limit = || Limit {
            deadline: Either(
                Expansions(args.max_nodes),
                Deadline::after(Duration::from_secs_f64(args.seconds)),
            ),
        };
        let run = |w: f64| {
            if args.old {
                search(&model, &inst, &old_h, w, limit())
            } else {
                search(&model, &inst, &new, w, limit())
            }
        };
        let mut results = vec![run(1.0)];
        if results[0].cost.is_none() {
            for &w in &args.weights {
                results.push(run(w));
            }
            let guide = PairHeuristic::new(
                &inst.pair,
                &inst.world,
                &inst.goal,
                tol,
                &inst.start.pos,
                &HeuristicParams::default(),
            );
            for &w in &args.focal {
                results.push(if args.old {
                    focal(
                        &model,
                        &inst,
                        &old_h,
                        &guide,
                        w,
                        args.seconds,
                        args.max_nodes,
                    )
                } else {
                    focal(&model, &inst, &new, &guide, w, args.seconds, args.max_nodes)
                });
            }
        }
        {
            let t0 = Instant::now();
            let plan = ladder::search::offline_plan(
                &inst,
                &ladder::search::SearchConfig::default(),
                &ladder::paper::sec5::offline_params(),
            );
            let cost = plan.actions.map(|a| replay(&inst, Arc::new(a)));
            results.push(Found {
                method: "today",
                weight: ladder::paper::sec5::offline_params().weight,
                cost,
                expanded: plan.expanded,
                seconds: t0.elapsed().as_secs_f64(),
                open_min_f: f64::NAN,
                why: if cost.is_some() { "reached" } else { "limit" },
            });
        }
        for f in &results {
            println!(
                "{:<16} {:>6} {:>5} {:>6} {:>9} {:>7.1} {:>9.2} {:>8.2} {:>7} {:>9}",
                name,
                f.method,
                f.weight,
                f.cost.map_or("-".into(), |c| c.to_string()),
                f.expanded,
                f.seconds,
                f.open_min_f,
                lb,
                f.cost
                    .map_or("-".into(), |c| format!("{:.4}", c as f64 / lb)),
                f.why
            );
        }
    }
}
