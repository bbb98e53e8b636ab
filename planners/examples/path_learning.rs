//! A real-time planner written outside the crate with its public
//! local-search kit: the bounded A* of [`LocalSearch`] with a learning rule of
//! our own, "path learning": after each local search, only the states on the
//! path from the agent to the chosen frontier node learn, by a backward
//! Bellman pass along that path (`h(s) := c(s, s') + h(s')`, `s'` the next
//! state on the path; the target keeps its value). Cheaper than LSS-LRTA*'s
//! Dijkstra over the whole local space, better informed than LRTA*'s single
//! state.
//!
//! It asserts what such a planner must do: it reaches the goal of a maze
//! whose heuristic leads into a dead end, every move within the expansion
//! budget, and over repeated trials from the same start (keeping what it
//! learned) its cost falls to the optimum found by A*, because every value
//! it learns is a path cost plus an admissible estimate of a frontier state,
//! hence admissible itself.
//!
//! Run: `cargo run -p planners --example path_learning`; `cargo test -p
//! planners` runs it too (`test = true, harness = false` in the manifest).

use planners::{
    AgentStatus, Domain, Expansions, Heuristic, Learner, LearningRule, LocalSearch, NodeId,
    RealTimePlanner, SearchStats, Successor, astar, run_agent,
};

/// The path-learning rule (see the module docs).
#[derive(Default)]
struct PathLearning {
    path: Vec<NodeId>,
}

impl<D: Domain> LearningRule<D> for PathLearning {
    fn name(&self) -> &str {
        "path-learning"
    }

    fn learn(
        &mut self,
        learner: &mut Learner<D>,
        d: &D,
        h: &dyn Heuristic<D::State>,
        target: Option<NodeId>,
        stats: &mut SearchStats,
    ) {
        let Some(target) = target else {
            // No goal is reachable from the root: its value is infinite.
            let root = learner.engine().node(0).state.clone();
            learner.raise(&d.key(&root), h.estimate(&root), f64::INFINITY, stats);
            return;
        };
        // The path root .. target, by parent links.
        self.path.clear();
        let mut at = Some(target);
        while let Some(id) = at {
            self.path.push(id);
            at = learner.engine().node(id).parent;
        }
        // Backwards from the target: each state learns the cost of the next
        // step plus the next state's (learned) value.
        let last = learner.engine().node(target);
        let mut next_value = learner.value(&d.key(&last.state), h.estimate(&last.state));
        let mut next_g = last.g;
        for &id in &self.path[1..] {
            let node = learner.engine().node(id);
            let (state, g) = (node.state.clone(), node.g);
            let value = (next_g - g) + next_value;
            let base = h.estimate(&state);
            learner.raise(&d.key(&state), base, value, stats);
            next_value = learner.value(&d.key(&state), base);
            next_g = g;
        }
    }
}

/// A 4-connected maze (`#` blocked, `G` the goal).
struct Maze {
    rows: Vec<&'static [u8]>,
}

impl Domain for Maze {
    type State = (i32, i32);
    type Key = (i32, i32);
    type Action = (i32, i32);

    fn key(&self, s: &(i32, i32)) -> (i32, i32) {
        *s
    }

    fn successors(&self, &(x, y): &(i32, i32), out: &mut Vec<Successor<(i32, i32), (i32, i32)>>) {
        for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
            let (nx, ny) = (x + dx, y + dy);
            let free = self
                .rows
                .get(ny as usize)
                .and_then(|r| r.get(nx as usize))
                .is_some_and(|&c| c != b'#');
            if free {
                out.push(Successor {
                    state: (nx, ny),
                    action: (dx, dy),
                    cost: 1.0,
                });
            }
        }
    }

    fn is_goal(&self, &(x, y): &(i32, i32)) -> bool {
        self.rows[y as usize][x as usize] == b'G'
    }
}

fn main() {
    let maze = Maze {
        rows: vec![
            b"...........",
            b".#######...",
            b".#.....#...",
            b".#.S...#.G.",
            b".#.....#...",
            b".###.###...",
            b"...........",
        ],
    };
    let start = (3, 3);
    let goal = (9, 3);
    let h = |&(x, y): &(i32, i32)| f64::from((goal.0 - x).abs() + (goal.1 - y).abs());
    let optimal = astar(&maze, start, &h).cost;

    let budget = 4;
    let mut planner: LocalSearch<Maze, PathLearning> = LocalSearch::new(budget);
    assert_eq!(planner.name(), "path-learning(lookahead=4)");
    let mut costs = Vec::new();
    for trial in 1..=50 {
        let run = run_agent(
            &maze,
            &mut planner,
            start,
            &h,
            || Expansions(budget),
            10_000,
        );
        assert_eq!(run.status, AgentStatus::Reached, "trial {trial}");
        assert_eq!(run.states.last(), Some(&goal));
        assert!(run.max_expanded() <= budget, "trial {trial}");
        assert!(run.cost >= optimal, "trial {trial}: below the optimum");
        costs.push(run.cost);
        if run.cost == optimal && run.total().heuristic_updates == 0 {
            break;
        }
    }
    let first = costs[0];
    let last = *costs.last().expect("one trial at least");
    println!(
        "path learning, {budget} expansions per move: first trial cost {first}, \
         trial {} cost {last} (optimal {optimal}); {} states learned",
        costs.len(),
        planner.learner().learned()
    );
    assert!(first > optimal, "the dead end must cost the first trial");
    assert_eq!(last, optimal, "repeated trials converge to the optimum");
}
