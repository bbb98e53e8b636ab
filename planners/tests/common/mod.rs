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
