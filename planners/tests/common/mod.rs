//! A small 8-connected grid domain for the tests (the Moving AI rules:
//! straight cost 1, diagonal sqrt(2), no corner cutting).

#![allow(dead_code, reason = "each test file uses a part of this module")]

use planners::{Domain, Successor};

/// Directions: E, W, S, N, SE, SW, NE, NW.
pub const DIRS: [(i32, i32); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (-1, 1),
    (1, -1),
    (-1, -1),
];

pub struct Grid {
    pub width: i32,
    pub height: i32,
    pub blocked: Vec<bool>,
    pub goal: (i32, i32),
}

impl Grid {
    /// Parses rows of `.` (free), `#` (blocked), `S` (start), `G` (goal).
    pub fn parse(rows: &[&str]) -> (Grid, (i32, i32)) {
        let mut start = (0, 0);
        let mut goal = (0, 0);
        let mut blocked = Vec::new();
        for (y, row) in rows.iter().enumerate() {
            for (x, c) in row.chars().enumerate() {
                blocked.push(c == '#');
                if c == 'S' {
                    start = (x as i32, y as i32);
                }
                if c == 'G' {
                    goal = (x as i32, y as i32);
                }
            }
        }
        let g = Grid {
            width: rows[0].len() as i32,
            height: rows.len() as i32,
            blocked,
            goal,
        };
        (g, start)
    }

    pub fn free(&self, x: i32, y: i32) -> bool {
        x >= 0
            && y >= 0
            && x < self.width
            && y < self.height
            && !self.blocked[(y * self.width + x) as usize]
    }

    pub fn octile(&self, &(x, y): &(i32, i32)) -> f64 {
        let dx = (x - self.goal.0).abs() as f64;
        let dy = (y - self.goal.1).abs() as f64;
        dx.max(dy) + (std::f64::consts::SQRT_2 - 1.0) * dx.min(dy)
    }
}

impl Domain for Grid {
    type State = (i32, i32);
    type Key = (i32, i32);
    type Action = u8;
    fn key(&self, s: &(i32, i32)) -> (i32, i32) {
        *s
    }
    fn successors(&self, &(x, y): &(i32, i32), out: &mut Vec<Successor<(i32, i32), u8>>) {
        for (i, &(dx, dy)) in DIRS.iter().enumerate() {
            let (nx, ny) = (x + dx, y + dy);
            if !self.free(nx, ny) {
                continue;
            }
            let cost = if dx != 0 && dy != 0 {
                if !self.free(x + dx, y) || !self.free(x, y + dy) {
                    continue;
                }
                std::f64::consts::SQRT_2
            } else {
                1.0
            };
            out.push(Successor {
                state: (nx, ny),
                action: i as u8,
                cost,
            });
        }
    }
    fn is_goal(&self, s: &(i32, i32)) -> bool {
        *s == self.goal
    }
}

/// An open 12 x 8 grid with a few pillars.
pub const OPEN: &[&str] = &[
    "............",
    ".S....#.....",
    "......#.....",
    "..###.......",
    "..........#.",
    "....#.....#.",
    "....#.....G.",
    "............",
];

/// A dead end facing the goal: the octile heuristic pulls the agent into
/// the pocket, which it has to learn to leave.
pub const DEAD_END: &[&str] = &[
    "..............",
    "..#########...",
    "..........#...",
    "...S......#.G.",
    "..........#...",
    "..#########...",
    "..............",
];

/// Larger: a maze-like grid for budget tests.
pub const MAZE: &[&str] = &[
    "S.........#...........",
    "#########.#.#########.",
    "..........#.#.........",
    ".##########.#.#######.",
    "............#.#.....#.",
    "#############.#.###.#.",
    "..............#...#...",
    ".################.###.",
    "..................#..G",
];

/// The optimal cost from `start` to the grid's goal by a plain Dijkstra
/// (a binary heap over the grid's own successors), written apart from the
/// crate's search engine so that the tests can check the engine against it;
/// `None` if the goal is unreachable.
pub fn dijkstra_cost(g: &Grid, start: (i32, i32)) -> Option<f64> {
    use std::cmp::Ordering;
    use std::collections::BinaryHeap;
    struct Entry(f64, (i32, i32));
    impl PartialEq for Entry {
        fn eq(&self, o: &Self) -> bool {
            self.cmp(o) == Ordering::Equal
        }
    }
    impl Eq for Entry {}
    impl PartialOrd for Entry {
        fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
            Some(self.cmp(o))
        }
    }
    impl Ord for Entry {
        fn cmp(&self, o: &Self) -> Ordering {
            o.0.total_cmp(&self.0).then_with(|| o.1.cmp(&self.1))
        }
    }
    let index = |(x, y): (i32, i32)| (y * g.width + x) as usize;
    let mut dist = vec![f64::INFINITY; (g.width * g.height) as usize];
    let mut heap = BinaryHeap::new();
    dist[index(start)] = 0.0;
    heap.push(Entry(0.0, start));
    let mut out = Vec::new();
    while let Some(Entry(d, s)) = heap.pop() {
        if d > dist[index(s)] {
            continue;
        }
        if s == g.goal {
            return Some(d);
        }
        out.clear();
        g.successors(&s, &mut out);
        for n in &out {
            let nd = d + n.cost;
            if nd < dist[index(n.state)] {
                dist[index(n.state)] = nd;
                heap.push(Entry(nd, n.state));
            }
        }
    }
    None
}

/// Every free cell of the grid, row by row.
pub fn free_cells(g: &Grid) -> Vec<(i32, i32)> {
    (0..g.height)
        .flat_map(|y| (0..g.width).map(move |x| (x, y)))
        .filter(|&(x, y)| g.free(x, y))
        .collect()
}

/// Scattered blocks (a 14 x 9 grid drawn at random once, ChaCha8 seed 1960,
/// density 0.18, kept for what it shows): a large weight costs here.
/// Weighted A* with the octile heuristic pays up to 1.12 times the optimum
/// at w = 1.5, 1.32 at w = 2, 1.77 at w = 3 and 2.30 as greedy search
/// (w = 8 and above), over all free starts, so the bound `cost <= w * optimal`
/// is nearly reached for small w and is broken by a search that weights more
/// than it says.
pub const SCATTERED: &[&str] = &[
    "#.............",
    "....#..S......",
    "........#..#..",
    "..#..#.#......",
    "#.......##..#.",
    "...#.....#....",
    ".##......#G#..",
    "......#...#...",
    "....#.........",
];
