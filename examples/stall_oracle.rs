//! An offline oracle for the stalled start of a mixed pair (issue 11): a
//! beam search over robot A's velocities for the first `T` steps against an
//! ALG1 partner B, then the default search robot for the rest of the run.
//!
//! ```text
//! cargo run --release --example stall_oracle -- [--scene NAME] [--steps T]
//!     [--segment S] [--headings H] [--speeds 1,0.6,0.3] [--beam W]
//!     [--cell C] [--lookahead K] [--top N]
//! ```
//!
//! **What is searched.** A's velocity is piecewise constant over segments
//! of `S` steps: standing, or one of `H` headings (evenly spaced from the x
//! axis) at each of the given fractions of its maximum speed. B runs ALG1
//! (paper Sec. 3.1, the paper's constants, knowing A's speed) on the
//! observation the simulator builds, and every step follows the
//! simulator's rules (`ladder::sim::run`: the clamp, the landing on the
//! goal, the workspace check of the step, the offset against the radius);
//! a sequence that fails one, or whose pair arrives before `T`, is dropped.
//!
//! **Score** (lexicographic, ties by the candidate's index, so the search is
//! deterministic on any thread count): the number of stalled steps whose
//! window is complete (`ladder::search::stall::stalled_steps`: the
//! instance's default cost-to-go field, `stall::instrument`, falls by less
//! than 0.25 per step over the 8 steps centred on the step), then the
//! field's value, now or (`--lookahead K`) after the segment's velocity is
//! held for `K` more steps. Of the sequences whose midpoint, robots'
//! distance (units) and direction (degrees) round to the same multiples of
//! `C`, only the best is kept; then the best `W`.
//!
//! **Handover.** The `N` best sequences are handed to the default search
//! robot (`SearchPolicy` with `SearchConfig::default()`, which decides on
//! every observation from t = 0, so that it identifies its partner as it
//! would, but whose output is replaced by the sequence until `T`), and the
//! run is simulated by `ladder::sim::simulate` (its first `T` steps are
//! checked to be the beam's). Per sequence: the finish time, the stalled
//! share of the run, the stalled steps among the first 45, the headings of
//! the segments and the field every 5 steps.
//!
//! **Result on fig8-rotate** (search A + ALG1 B): in every configuration
//! tried (`T` 60 to 200; segments of 1, 5 and 10 steps; 32 headings at
//! speeds 1, 0.6 and 0.3 plus standing; beams of 500 to 2000; cells 0.25 to
//! 4; lookaheads 0, 20 and 40) the least number of stalled steps among the
//! first 45 is 35 (steps 0 to 34; 36 with per-step velocities), and the
//! least stalled share of a whole run 0.0816 (42 of 515 steps; the fastest,
//! 504 steps, has 43). No sequence keeps even the first window from
//! stalling: the field falls by at most 1.6 in the first 8 steps (the bar is
//! 2). The reason is the field, not A's choice: ALG1's rotational term
//! turns the ladder counterclockwise, so the pair cannot take the route
//! below the square that the cooperating pair's field (468.8 at the start)
//! follows, and the field reads that route's value until the route above
//! the square, 504.3 at the start (the same field with the passage below
//! the square closed), has fallen below it at no more than one unit per
//! step: about 35 steps. Five per cent of a run of about 510 steps is 25.
//! The figures are in docs/search.md ("Mixed pairs").

use ladder::model::{PairState, Side, Vector};
use ladder::policy::{Alg1, Alg1Params, Observation, Policy, clamp_length};
use ladder::scenario::file;
use ladder::search::stall::{StallParams, instrument, stalled_steps};
use ladder::search::{SearchConfig, SearchPolicy};
use ladder::sim::{Instance, SimConfig, simulate, step_robot};
use rayon::prelude::*;

/// One sequence of the beam.
#[derive(Clone)]
struct Node {
    s: PairState,
    /// The field at times 0..=t.
    hs: Vec<f64>,
    /// A's velocity at times 0..t.
    script: Vec<Vector>,
    /// Stalled steps among those whose window is complete.
    stalled: usize,
    /// The field's value the node is ranked by (now, or after the lookahead).
    rank: f64,
}

/// The search's parameters, from the command line.
struct Args {
    scene: String,
    steps: usize,
    segment: usize,
    headings: usize,
    speeds: Vec<f64>,
    beam: usize,
    cell: f64,
    lookahead: usize,
    top: usize,
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        scene: "fig8-rotate".into(),
        steps: 120,
        segment: 5,
        headings: 32,
        speeds: vec![1.0, 0.6, 0.3],
        beam: 500,
        cell: 0.5,
        lookahead: 0,
        top: 5,
    };
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let mut it = argv.iter();
    while let Some(k) = it.next() {
        let v = it.next().ok_or(format!("{k}: a value is expected"))?;
        let count = |least: usize| -> Result<usize, String> {
            match v.parse::<usize>() {
                Ok(n) if n >= least => Ok(n),
                _ => Err(format!("{k}: expected an integer >= {least}, got {v:?}")),
            }
        };
        match k.as_str() {
            "--scene" => a.scene = v.clone(),
            "--steps" => a.steps = count(1)?,
            "--segment" => a.segment = count(1)?,
            "--headings" => a.headings = count(1)?,
            "--beam" => a.beam = count(1)?,
            "--lookahead" => a.lookahead = count(0)?,
            "--top" => a.top = count(0)?,
            "--cell" => {
                a.cell = match v.parse::<f64>() {
                    Ok(c) if c > 0.0 && c.is_finite() => c,
                    _ => return Err(format!("--cell: expected a positive number, got {v:?}")),
                }
            }
            "--speeds" => {
                a.speeds = v
                    .split(',')
                    .map(|x| match x.parse::<f64>() {
                        Ok(f) if f > 0.0 && f <= 1.0 => Ok(f),
                        _ => Err(format!(
                            "--speeds: expected fractions of the maximum speed in (0, 1], got {x:?}"
                        )),
                    })
                    .collect::<Result<_, _>>()?
            }
            _ => return Err(format!("unknown option {k:?}")),
        }
    }
    Ok(a)
}

/// The state after one step from `s` at time `t` with A's velocity `v`
/// and B's by ALG1, under the simulator's rules; `None` if the step
/// collides, exceeds the offset, or starts where the pair has arrived.
fn step(inst: &Instance, sim: &SimConfig, s: &PairState, v: Vector, t: u64) -> Option<PairState> {
    let arrived = (0..2).all(|i| (inst.goal.pos[i] - s.pos[i]).norm() <= sim.finish_tolerance);
    if arrived {
        return None;
    }
    let obs = inst.observe(Side::B, s, t);
    let mut vb = Alg1::new(Alg1Params::PAPER, inst.pair.robots[0].max_speed).decide(&obs);
    if !vb.iter().all(|c| c.is_finite()) {
        vb = Vector::zeros();
    }
    let vb = clamp_length(vb, inst.pair.robots[1].max_speed);
    let mut next = *s;
    next.pos[0] = step_robot(s.pos[0], v, inst.goal.pos[0]);
    next.pos[1] = step_robot(s.pos[1], vb, inst.goal.pos[1]);
    let radius = inst.pair.robots[0].radius.min(inst.pair.robots[1].radius);
    let ok = inst.world.check_step(&inst.pair, s, &next).is_none()
        && next.offset(inst.pair.ladder_length) <= radius;
    ok.then_some(next)
}

/// The stalled steps of `hs` whose window is complete.
fn determined_stalls(hs: &[f64], p: &StallParams) -> usize {
    let w = p.window.max(1);
    let now = hs.len() - 1;
    stalled_steps(hs, p)
        .iter()
        .enumerate()
        .filter(|(t, s)| **s && t.saturating_sub(w / 2) + w <= now)
        .count()
}

/// A robot that follows `script` until it ends, then the search robot
/// `inner` (which decides on every observation from t = 0).
struct Scripted {
    script: Vec<Vector>,
    inner: SearchPolicy,
}

impl Policy for Scripted {
    fn name(&self) -> String {
        format!("scripted({}) then {}", self.script.len(), self.inner.name())
    }
    fn decide(&mut self, obs: &Observation<'_>) -> Vector {
        let v = self.inner.decide(obs);
        self.script.get(obs.t as usize).copied().unwrap_or(v)
    }
}

fn main() {
    if let Err(e) = run() {
        eprintln!("stall_oracle: {e}");
        std::process::exit(2);
    }
}

fn run() -> Result<(), String> {
    let args = parse()?;
    let sc = file::resolve(&args.scene).map_err(|e| format!("{}: {e}", args.scene))?;
    let inst = sc.instance;
    let sim = SimConfig {
        step_limit: sc.run.step_limit.unwrap_or(5000),
        ..SimConfig::default()
    };
    let field = instrument(&inst);
    let sp = StallParams::default();
    let vmax_a = inst.pair.robots[0].max_speed;
    let mut cands = vec![Vector::zeros()];
    for &f in &args.speeds {
        for k in 0..args.headings {
            let th = std::f64::consts::TAU * k as f64 / args.headings as f64;
            cands.push(Vector::new(th.cos(), th.sin()) * (f * vmax_a));
        }
    }
    let h0 = field.estimate(&inst.start);
    let mut beam = vec![Node {
        s: inst.start,
        hs: vec![h0],
        script: vec![],
        stalled: 0,
        rank: h0,
    }];
    let t0 = std::time::Instant::now();
    let mut t = 0usize;
    while t < args.steps {
        let seg = args.segment.min(args.steps - t);
        let expand = |ni: usize, node: &Node| -> Vec<(usize, Node)> {
            let mut out = Vec::new();
            'cand: for (ci, &v) in cands.iter().enumerate() {
                let mut n = node.clone();
                for k in 0..seg {
                    let Some(next) = step(&inst, &sim, &n.s, v, (t + k) as u64) else {
                        continue 'cand;
                    };
                    n.s = next;
                    n.script.push(v);
                    n.hs.push(field.estimate(&next));
                }
                n.stalled = determined_stalls(&n.hs, &sp);
                n.rank = n.hs[n.hs.len() - 1];
                let mut x = n.s;
                for k in 0..args.lookahead {
                    match step(&inst, &sim, &x, v, (t + seg + k) as u64) {
                        Some(next) => {
                            x = next;
                            n.rank = field.estimate(&x);
                        }
                        None => {
                            // Held against what stops it: no progress for the rest.
                            n.rank += (args.lookahead - k) as f64;
                            break;
                        }
                    }
                }
                out.push((ni * cands.len() + ci, n));
            }
            out
        };
        let mut children: Vec<(usize, Node)> = beam
            .par_iter()
            .enumerate()
            .flat_map_iter(|(ni, node)| expand(ni, node))
            .collect();
        children.sort_by(|(i, a), (j, b)| {
            a.stalled
                .cmp(&b.stalled)
                .then(a.rank.total_cmp(&b.rank))
                .then(i.cmp(j))
        });
        let mut seen = std::collections::HashSet::new();
        let c = args.cell;
        beam = children
            .into_iter()
            .filter(|(_, n)| {
                let m = nalgebra::center(&n.s.pos[0], &n.s.pos[1]);
                let ab = n.s.pos[1] - n.s.pos[0];
                seen.insert((
                    (m.x / c).round() as i64,
                    (m.y / c).round() as i64,
                    (ab.y.atan2(ab.x).to_degrees() / c).round() as i64,
                    (ab.norm() / c).round() as i64,
                ))
            })
            .map(|(_, n)| n)
            .take(args.beam)
            .collect();
        t += seg;
        let Some(b) = beam.first() else {
            return Err(format!("every sequence failed or arrived by t = {t}"));
        };
        eprintln!(
            "t {t}: beam {}, best: stalled {}, field {:.1} (start {h0:.1})",
            beam.len(),
            b.stalled,
            b.hs[t],
        );
    }
    println!(
        "scene {}, T {}, segments of {}, {} candidates ({} headings x speeds {:?}, and standing), beam {}, cell {}, lookahead {}: {:.1} s",
        args.scene,
        args.steps,
        args.segment,
        cands.len(),
        args.headings,
        args.speeds,
        args.beam,
        args.cell,
        args.lookahead,
        t0.elapsed().as_secs_f64()
    );
    let runs: Vec<_> = beam
        .par_iter()
        .take(args.top)
        .map(|n| {
            let mut a = Scripted {
                script: n.script.clone(),
                inner: SearchPolicy::new(SearchConfig::default(), inst.pair.robots[1].max_speed),
            };
            let mut b = Alg1::new(Alg1Params::PAPER, vmax_a);
            simulate(&inst, &sim, [&mut a, &mut b])
        })
        .collect();
    let early = 45;
    for (rank, (n, run)) in beam.iter().zip(runs).enumerate() {
        let (sum, trace) = run.map_err(|e| format!("{}: {e}", args.scene))?;
        let at_t = trace.steps.get(args.steps).map(|s| s.pos);
        if at_t != Some(n.s.pos) {
            return Err(format!(
                "sequence {rank}: the simulator's state at t = {} is {at_t:?}, the beam's {:?}",
                args.steps, n.s.pos
            ));
        }
        let hs: Vec<f64> = trace
            .steps
            .iter()
            .map(|s| field.estimate(&PairState { pos: s.pos }))
            .collect();
        let flags = stalled_steps(&hs, &sp);
        let total = flags.iter().filter(|x| **x).count();
        let in_early = flags.iter().take(early).filter(|x| **x).count();
        println!(
            "#{rank}: {} finish {:?}, stalled {total} of {} steps = {:.4}, of the first {early}: {in_early}, first stalled step {:?}",
            sum.outcome.label(),
            sum.outcome.finish_time(),
            flags.len(),
            total as f64 / flags.len().max(1) as f64,
            flags.iter().position(|x| *x),
        );
        let segments: Vec<String> = n
            .script
            .chunks(args.segment)
            .map(|c| {
                let v = c[0];
                if v.norm() == 0.0 {
                    "stand".into()
                } else {
                    format!("{:.0}deg@{:.1}", v.y.atan2(v.x).to_degrees(), v.norm())
                }
            })
            .collect();
        println!("    A: {}", segments.join(" "));
        let every5: Vec<String> = hs
            .iter()
            .step_by(5)
            .take(args.steps / 5 + 1)
            .map(|h| format!("{h:.0}"))
            .collect();
        println!("    field every 5 steps: {}", every5.join(" "));
    }
    Ok(())
}
