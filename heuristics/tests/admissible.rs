//! Property tests: every estimate is a lower bound on the true cost.

use std::f64::consts::{PI, SQRT_2};

use heuristics::{
    Connectivity, DiskField, DistanceField, KNIGHT_STRETCH, OCTILE_STRETCH, OccupancyGrid,
    PairMotion, angle_between, euclidean, manhattan, octile, pair_time_lower_bound,
    rotation_time_bound,
};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const EPS: f64 = 1e-9;

fn random_grid(seed: u64, w: usize, h: usize, density: f64) -> OccupancyGrid {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut g = OccupancyGrid::new(w, h);
    for y in 0..h {
        for x in 0..w {
            g.set_blocked(x, y, rng.random_range(0.0..1.0) < density);
        }
    }
    g
}

fn free_cell(g: &OccupancyGrid, rng: &mut ChaCha8Rng) -> Option<(usize, usize)> {
    for _ in 0..200 {
        let (x, y) = (
            rng.random_range(0..g.width()),
            rng.random_range(0..g.height()),
        );
        if g.is_free(x as i64, y as i64) {
            return Some((x, y));
        }
    }
    None
}

/// Whether the segment `a b` lies in the union of the closed free squares
/// (exact: split at every grid-line crossing and test each open piece).
fn segment_free(g: &OccupancyGrid, a: [f64; 2], b: [f64; 2]) -> bool {
    let mut ts = vec![0.0, 1.0];
    for axis in 0..2 {
        let (lo, hi) = (a[axis].min(b[axis]), a[axis].max(b[axis]));
        let d = b[axis] - a[axis];
        if d != 0.0 {
            let mut k = lo.ceil();
            while k <= hi {
                ts.push((k - a[axis]) / d);
                k += 1.0;
            }
        }
    }
    ts.sort_by(f64::total_cmp);
    for w in ts.windows(2) {
        if w[1] - w[0] < 1e-12 {
            continue;
        }
        let t = 0.5 * (w[0] + w[1]);
        let m = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
        let on_x = m[0] == m[0].floor() && a[0] == b[0];
        let on_y = m[1] == m[1].floor() && a[1] == b[1];
        let (cx, cy) = (m[0].floor() as i64, m[1].floor() as i64);
        let ok = if on_x {
            g.is_free(cx - 1, cy) || g.is_free(cx, cy)
        } else if on_y {
            g.is_free(cx, cy - 1) || g.is_free(cx, cy)
        } else {
            g.is_free(cx, cy)
        };
        if !ok {
            return false;
        }
    }
    true
}

/// The exact shortest path of a point from `p` to `q` among the blocked
/// squares: Dijkstra on the visibility graph of all grid points plus `p`
/// and `q` (shortest paths bend only at grid points).
fn exact_point_distance(g: &OccupancyGrid, p: [f64; 2], q: [f64; 2]) -> f64 {
    let mut pts = vec![p, q];
    for y in 0..=g.height() {
        for x in 0..=g.width() {
            pts.push([x as f64, y as f64]);
        }
    }
    let n = pts.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[0] = 0.0;
    for _ in 0..n {
        let Some(u) = (0..n)
            .filter(|&i| !done[i] && dist[i] < f64::INFINITY)
            .min_by(|&i, &j| dist[i].total_cmp(&dist[j]))
        else {
            break;
        };
        done[u] = true;
        if u == 1 {
            break;
        }
        for v in 0..n {
            if !done[v] && segment_free(g, pts[u], pts[v]) {
                let d = dist[u] + euclidean(pts[u], pts[v]);
                if d < dist[v] {
                    dist[v] = d;
                }
            }
        }
    }
    dist[1]
}

#[test]
fn octile_stretch_is_the_closed_form() {
    assert!((OCTILE_STRETCH - (4.0 - 2.0 * SQRT_2).sqrt()).abs() < 1e-15);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Euclidean and octile never exceed the exact 8-connected cost;
    /// Manhattan never exceeds the exact 4-connected cost.
    #[test]
    fn point_heuristics_are_admissible(seed in any::<u64>(), density in 0.0..0.45_f64) {
        let g = random_grid(seed, 20, 15, density);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed);
        let Some(goal) = free_cell(&g, &mut rng) else { return Ok(()) };
        let eight = DistanceField::new(&g, goal, Connectivity::Eight);
        let four = DistanceField::new(&g, goal, Connectivity::Four);
        let gp = [goal.0 as f64, goal.1 as f64];
        for y in 0..g.height() {
            for x in 0..g.width() {
                let p = [x as f64, y as f64];
                prop_assert!(euclidean(p, gp) <= eight.get(x, y) + EPS);
                prop_assert!(octile(p, gp) <= eight.get(x, y) + EPS);
                prop_assert!(manhattan(p, gp) <= four.get(x, y) + EPS);
                prop_assert!(eight.get(x, y) <= four.get(x, y) + EPS);
            }
        }
    }

    /// The disk field (any radius) at cell centres never exceeds the exact
    /// 8-connected cost between centres: a grid path through centres is a
    /// curve the centre of a small enough disk can follow.
    #[test]
    fn disk_field_below_grid_paths(seed in any::<u64>(), density in 0.0..0.4_f64, r in 0.0..0.5_f64) {
        let g = random_grid(seed, 16, 12, density);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0xd15c);
        let Some(goal) = free_cell(&g, &mut rng) else { return Ok(()) };
        let exact = DistanceField::new(&g, goal, Connectivity::Eight);
        let field = DiskField::new(&g, [goal.0 as f64 + 0.5, goal.1 as f64 + 0.5], r);
        for y in 0..g.height() {
            for x in 0..g.width() {
                if g.is_free(x as i64, y as i64) {
                    let e = field.estimate([x as f64 + 0.5, y as f64 + 0.5]);
                    prop_assert!(e <= exact.get(x, y) + EPS, "({x},{y}): {e} > {}", exact.get(x, y));
                }
            }
        }
    }

    /// The disk field for a point (radius 0) never exceeds the exact
    /// continuous shortest path between arbitrary points, computed on the
    /// visibility graph.
    #[test]
    fn disk_field_below_exact_continuous_paths(seed in any::<u64>(), density in 0.05..0.35_f64) {
        let g = random_grid(seed, 8, 7, density);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0xc0ffee);
        let (Some(a), Some(b)) = (free_cell(&g, &mut rng), free_cell(&g, &mut rng)) else {
            return Ok(());
        };
        let mut jitter = || rng.random_range(0.0..1.0);
        let p = [a.0 as f64 + jitter(), a.1 as f64 + jitter()];
        let q = [b.0 as f64 + jitter(), b.1 as f64 + jitter()];
        let truth = exact_point_distance(&g, p, q);
        let e = DiskField::new(&g, q, 0.0).estimate(p);
        prop_assert!(e <= truth + EPS, "{e} > {truth}");
        prop_assert!(e >= euclidean(p, q) - EPS);
        prop_assert_eq!(e == f64::INFINITY, truth == f64::INFINITY);
    }

    /// The same for the 16-connected field ([`DiskField::new_knight`]), on
    /// grids large enough for knight moves to matter.
    #[test]
    fn knight_field_below_exact_continuous_paths(seed in any::<u64>(), density in 0.05..0.35_f64) {
        let g = random_grid(seed, 11, 9, density);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x6b6e);
        let (Some(a), Some(b)) = (free_cell(&g, &mut rng), free_cell(&g, &mut rng)) else {
            return Ok(());
        };
        let mut jitter = || rng.random_range(0.0..1.0);
        let p = [a.0 as f64 + jitter(), a.1 as f64 + jitter()];
        let q = [b.0 as f64 + jitter(), b.1 as f64 + jitter()];
        let truth = exact_point_distance(&g, p, q);
        let e = DiskField::new_knight(&g, q, 0.0).estimate(p);
        prop_assert!(e <= truth + EPS, "{e} > {truth}");
        prop_assert!(e >= euclidean(p, q) - EPS);
        prop_assert_eq!(e == f64::INFINITY, truth == f64::INFINITY);
    }

    /// The bound holds for motions that turn the ladder as fast as the
    /// robots allow: one to four pieces, each either a rigid turn about a
    /// point of the ladder (at the largest angular speed both speed limits
    /// allow, so at least one robot runs at its top speed) or a translation
    /// at the slower robot's top speed, with `|PQ|` anywhere in `[l - a, l]`.
    /// Each piece's time is exact (the robots move on circles or lines), so
    /// `time` is the duration of a feasible motion.
    #[test]
    fn rotation_bound_holds_for_top_speed_turns(
        l in 0.5..5.0_f64,
        allowance_frac in 0.0..0.9_f64,
        stretch in 0.0..=1.0_f64,
        vp in 0.1..3.0_f64,
        vq in 0.1..3.0_f64,
        theta0 in -PI..PI,
        pieces in prop::collection::vec(
            (any::<bool>(), 0.0..=1.0_f64, any::<bool>(), 0.01..=PI, 0.0..2.0 * PI),
            1..=4,
        ),
    ) {
        let allowance = allowance_frac * l;
        let rho = l - allowance * stretch;
        let (p0, q0) = ([0.3, -0.2], [0.3 + rho * theta0.cos(), -0.2 + rho * theta0.sin()]);
        let (mut p, mut q, mut time) = (p0, q0, 0.0);
        for (turn, lambda, ccw, amount, heading) in pieces {
            let (np, nq, dt) = if turn {
                let sign = if ccw { 1.0 } else { -1.0 };
                spin(p, q, lambda, sign * amount, vp, vq)
            } else {
                // A translation by `amount` (a length) at the slower speed.
                let d = [amount * heading.cos(), amount * heading.sin()];
                let add = |x: [f64; 2]| [x[0] + d[0], x[1] + d[1]];
                (add(p), add(q), amount / vp.min(vq))
            };
            (p, q) = (np, nq);
            time += dt;
            prop_assert!((euclidean(p, q) - rho).abs() < 1e-9);
            let m = PairMotion {
                p_start: p0, q_start: q0, p_goal: p, q_goal: q,
                v_p: vp, v_q: vq, length: l, allowance,
            };
            let bound = pair_time_lower_bound(&m, euclidean(p0, p), euclidean(q0, q));
            prop_assert!(bound <= time * (1.0 + 1e-9), "bound {bound} > time {time}");
        }
    }

    /// The fastest turn: `|PQ| = l - a` and the pivot dividing the ladder in
    /// the ratio of the speeds, so both robots run at their top speeds and
    /// the ladder turns at exactly `(v_P + v_Q) / (l - a)`. Simulated in
    /// small steps (each checked: `|PQ| >= l - a`, no step longer than the
    /// robot's speed allows), it turns by `angle` in the time the bound
    /// gives: the bound is tight.
    #[test]
    fn rotation_bound_is_tight_for_the_fastest_spin(
        l in 0.5..5.0_f64,
        allowance_frac in 0.0..0.9_f64,
        vp in 0.1..3.0_f64,
        vq in 0.1..3.0_f64,
        theta0 in -PI..PI,
        angle in 0.05..=PI,
        ccw in any::<bool>(),
    ) {
        let allowance = allowance_frac * l;
        let sign = if ccw { 1.0 } else { -1.0 };
        let (time, p0, q0, p, q) = simulate_fastest_spin(l, allowance, vp, vq, theta0, sign * angle);
        let m = PairMotion {
            p_start: p0, q_start: q0, p_goal: p, q_goal: q,
            v_p: vp, v_q: vq, length: l, allowance,
        };
        let bound = pair_time_lower_bound(&m, euclidean(p0, p), euclidean(q0, q));
        prop_assert!(bound <= time * (1.0 + 1e-9), "bound {bound} > time {time}");
        prop_assert!(bound >= time * (1.0 - 1e-9), "not tight: bound {bound}, time {time}");
    }
}

/// A rigid turn by `angle` (signed) about the point `p + lambda (q - p)`,
/// at the largest angular speed that keeps both robots within their speeds;
/// the new positions and the time taken.
fn spin(
    p: [f64; 2],
    q: [f64; 2],
    lambda: f64,
    angle: f64,
    vp: f64,
    vq: f64,
) -> ([f64; 2], [f64; 2], f64) {
    let rho = euclidean(p, q);
    let c = [p[0] + lambda * (q[0] - p[0]), p[1] + lambda * (q[1] - p[1])];
    let (rp, rq) = (lambda * rho, (1.0 - lambda) * rho);
    // At least one radius is positive, so omega is finite.
    let omega = (vp / rp).min(vq / rq);
    let (s, co) = angle.sin_cos();
    let turn = |x: [f64; 2]| {
        let d = [x[0] - c[0], x[1] - c[1]];
        [c[0] + co * d[0] - s * d[1], c[1] + s * d[0] + co * d[1]]
    };
    (turn(p), turn(q), angle.abs() / omega)
}

/// The fastest spin of `rotation_bound_is_tight_for_the_fastest_spin`,
/// in 2,000 checked steps: (time, p0, q0, p, q).
fn simulate_fastest_spin(
    l: f64,
    allowance: f64,
    vp: f64,
    vq: f64,
    theta0: f64,
    angle: f64,
) -> (f64, [f64; 2], [f64; 2], [f64; 2], [f64; 2]) {
    let rho = l - allowance;
    let lambda = vp / (vp + vq);
    let (p0, q0) = (
        [1.0, 2.0],
        [1.0 + rho * theta0.cos(), 2.0 + rho * theta0.sin()],
    );
    let steps = 2_000;
    let (mut p, mut q, mut time) = (p0, q0, 0.0);
    for _ in 0..steps {
        let (np, nq, dt) = spin(p, q, lambda, angle / steps as f64, vp, vq);
        // Feasible: each robot moves at most its speed times dt (a chord is
        // shorter than its arc) and the ladder keeps the length l - a.
        assert!(euclidean(p, np) <= vp * dt * (1.0 + 1e-9));
        assert!(euclidean(q, nq) <= vq * dt * (1.0 + 1e-9));
        assert!(euclidean(np, nq) >= rho * (1.0 - 1e-9));
        (p, q) = (np, nq);
        time += dt;
    }
    // Both robots ran at their top speeds all along: arc = speed * time.
    let arc =
        |a: [f64; 2], b: [f64; 2], r: f64| 2.0 * r * (euclidean(a, b) / (2.0 * r)).min(1.0).asin();
    if angle.abs() < PI - 1e-3 {
        let (rp, rq) = (lambda * rho, (1.0 - lambda) * rho);
        assert!((arc(p0, p, rp) - vp * time).abs() < 1e-6 * (1.0 + vp * time));
        assert!((arc(q0, q, rq) - vq * time).abs() < 1e-6 * (1.0 + vq * time));
    }
    (time, p0, q0, p, q)
}

#[test]
fn rotation_bound_is_tight_for_a_spin_about_the_midpoint() {
    // Both robots at speed v on the circle of diameter l - a, stepped: the
    // half turn takes pi (l - a) / (2 v), which is what the bound says, and
    // swaps the robots.
    let (l, a, v) = (2.0, 0.4, 0.5);
    let (time, p0, q0, p, q) = simulate_fastest_spin(l, a, v, v, 0.0, PI);
    assert!((time - PI * (l - a) / (2.0 * v)).abs() < 1e-9);
    assert!(euclidean(p, q0) < 1e-9 && euclidean(q, p0) < 1e-9);
    let bound = rotation_time_bound(0.0, PI, l, a, v, v);
    assert!((bound - time).abs() < 1e-9, "{bound} vs {time}");
    // Without the allowance the arm is the full length: slower, still bounded.
    let (slow, ..) = simulate_fastest_spin(l, 0.0, v, v, 0.0, PI);
    assert!(bound < slow && rotation_time_bound(0.0, PI, l, 0.0, v, v) <= slow + 1e-9);
    assert_eq!(angle_between(0.25, 0.25 + 2.0 * PI), 0.0);
    assert_eq!(rotation_time_bound(0.0, PI, 1.0, 2.0, 1.0, 1.0), 0.0);
}

#[test]
fn known_scene_gap_in_a_wall() {
    // A wall at column 6 with a one-cell gap in row 3.
    let mut rows = vec!["......#.....".to_string(); 7];
    rows[3] = "............".to_string();
    let rows: Vec<&str> = rows.iter().map(String::as_str).collect();
    let g = OccupancyGrid::from_rows(&rows).unwrap();
    let (p, q) = ([2.5, 3.5], [9.5, 3.5]);
    // Straight through the gap's middle: clearance 0.5, length 7.
    for r in [0.0, 0.3, 0.5] {
        let e = DiskField::new(&g, q, r).estimate(p);
        assert!((e - 7.0).abs() < 1e-12, "r = {r}: {e}");
    }
    // A disk of radius 0.6 does not fit through a gap of width 1.
    assert_eq!(DiskField::new(&g, q, 0.6).estimate(p), f64::INFINITY);
    // Around a corner: from below-left to above-right of the wall's end.
    let g = OccupancyGrid::from_rows(&["......", "......", "..##..", "..##..", "..##..", "..##.."])
        .unwrap();
    let (p, q) = ([1.0, 5.5], [4.5, 5.5]);
    // The point's shortest path: to corner (2, 2), over to (4, 2), down.
    let truth = 1.0f64.hypot(3.5) + 2.0 + 0.5f64.hypot(3.5);
    assert!((exact_point_distance(&g, p, q) - truth).abs() < 1e-9);
    let e = DiskField::new(&g, q, 0.0).estimate(p);
    assert!(e <= truth + EPS && e > 0.75 * truth, "{e} vs {truth}");
}

/// `KNIGHT_STRETCH` is the largest ratio of the empty 16-connected
/// lattice's distance to the Euclidean one (over slopes 0 to 1, the other
/// octants being symmetric), and the knight field on an empty grid reaches
/// it only there.
#[test]
fn knight_stretch_is_the_largest_ratio() {
    let a = 5f64.sqrt() - 2.0;
    let mut worst: f64 = 0.0;
    for i in 0..=10_000 {
        let s = i as f64 / 10_000.0;
        let cost = if s <= 0.5 {
            1.0 + a * s
        } else {
            (1.0 - s) * 5f64.sqrt() + (2.0 * s - 1.0) * SQRT_2
        };
        worst = worst.max(cost / (1.0 + s * s).sqrt());
    }
    assert!((worst - KNIGHT_STRETCH).abs() < 1e-9, "{worst}");
    // On an empty grid the lattice's distance over the stretch is at most
    // the straight line, which the field then returns; round a wall the
    // knight field exceeds the 8-connected one.
    let g = OccupancyGrid::new(60, 30);
    let (p, q) = ([0.0, 0.0], [50.0, 10.0]);
    let e = DiskField::new_knight(&g, q, 0.0).estimate(p);
    assert!((30.0 + 10.0 * 5f64.sqrt()) / KNIGHT_STRETCH < euclidean(p, q));
    assert_eq!(e, euclidean(p, q));
    let mut g = OccupancyGrid::new(60, 30);
    for y in 0..25 {
        g.set_blocked(30, y, true);
    }
    let (p, q) = ([5.5, 2.5], [55.5, 2.5]);
    let eight = DiskField::new(&g, q, 0.0).estimate(p);
    let knight = DiskField::new_knight(&g, q, 0.0).estimate(p);
    let truth = 2.0 * 24.5f64.hypot(22.5) + 1.0; // over the corners (30, 25), (31, 25)
    assert!(
        eight < knight && knight <= truth,
        "{eight} {knight} {truth}"
    );
}
