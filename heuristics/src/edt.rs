//! The exact Euclidean distance transform of a binary grid
//! (Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled
//! Functions", Theory of Computing 8, 2012): the distance to the nearest
//! seed of each column (for a binary grid, what the first pass of their
//! one-dimensional lower-envelope transform gives), then the
//! lower-envelope transform of each row; linear in the number of cells.

/// The squared distance transform of one row or column, in place:
/// `f[q] := min_p ((q - p)^2 + f[p])` (the lower envelope of parabolas
/// rooted at every `p`). `v` and `z` are scratch of length `n` and `n + 1`.
fn transform_1d(f: &mut [f64], v: &mut [usize], z: &mut [f64], out: &mut [f64]) {
    let n = f.len();
    if n == 0 {
        return;
    }
    // The envelope is over the finite entries only (an infinite f[p] roots
    // no parabola); with none, every output stays infinite.
    let mut k: usize = 0;
    let mut first = None;
    for (q, fq) in f.iter().enumerate() {
        if fq.is_finite() {
            first = Some(q);
            break;
        }
    }
    let Some(first) = first else {
        return;
    };
    v[0] = first;
    z[0] = f64::NEG_INFINITY;
    z[1] = f64::INFINITY;
    for q in first + 1..n {
        if !f[q].is_finite() {
            continue;
        }
        loop {
            let p = v[k];
            let qf = q as f64;
            let pf = p as f64;
            let s = ((f[q] + qf * qf) - (f[p] + pf * pf)) / (2.0 * (qf - pf));
            if s <= z[k] {
                // The parabola at p is hidden by the one at q.
                if k == 0 {
                    v[0] = q;
                    z[1] = f64::INFINITY;
                    break;
                }
                k -= 1;
            } else {
                k += 1;
                v[k] = q;
                z[k] = s;
                z[k + 1] = f64::INFINITY;
                break;
            }
        }
    }
    let mut j = 0;
    for (q, o) in out.iter_mut().enumerate() {
        let qf = q as f64;
        while z[j + 1] < qf {
            j += 1;
        }
        let p = v[j] as f64;
        *o = (qf - p) * (qf - p) + f[v[j]];
    }
    f.copy_from_slice(out);
}

/// Per cell, the distance in rows to the nearest seed of its column
/// (`u32::MAX` if the column has none): one sweep down and one up, row by
/// row (the first pass of the transform for a binary grid, in the order
/// the grid is stored).
fn column_distances(width: usize, height: usize, seeds: &[bool]) -> Vec<u32> {
    const NONE: u32 = u32::MAX;
    let mut g = vec![NONE; width * height];
    for y in 0..height {
        let (done, rest) = g.split_at_mut(y * width);
        let row = &mut rest[..width];
        let above = (y > 0).then(|| &done[(y - 1) * width..]);
        for x in 0..width {
            row[x] = if seeds[y * width + x] {
                0
            } else {
                above.map_or(NONE, |a| a[x].saturating_add(1))
            };
        }
    }
    for y in (0..height.saturating_sub(1)).rev() {
        let (head, below) = g.split_at_mut((y + 1) * width);
        let row = &mut head[y * width..];
        for x in 0..width {
            row[x] = row[x].min(below[x].saturating_add(1));
        }
    }
    g
}

/// The transform, row by row: `emit(index, squared distance)` for every
/// cell, in order.
fn transform(width: usize, height: usize, seeds: &[bool], mut emit: impl FnMut(usize, f64)) {
    assert_eq!(seeds.len(), width * height, "one seed flag per cell");
    let g = column_distances(width, height, seeds);
    let mut v = vec![0usize; width];
    let mut z = vec![0.0; width + 1];
    let mut out = vec![0.0; width];
    let mut line = vec![0.0; width];
    for y in 0..height {
        for (l, &c) in line.iter_mut().zip(&g[y * width..(y + 1) * width]) {
            *l = if c == u32::MAX {
                f64::INFINITY
            } else {
                let c = f64::from(c);
                c * c
            };
        }
        transform_1d(&mut line, &mut v, &mut z, &mut out);
        for (x, &d2) in line.iter().enumerate() {
            emit(y * width + x, d2);
        }
    }
}

/// The exact Euclidean distance from every cell centre of a
/// `width x height` grid to the nearest *seed* cell centre, in cell units
/// (`INFINITY` everywhere if there is no seed). Row-major: cell `(x, y)` is
/// entry `y * width + x`.
///
/// Runs in `O(width * height)` (a pass along the columns, done row by row
/// in storage order, then the one-dimensional lower-envelope transform of
/// every row), exact: the squared distances are integers, computed exactly
/// in `f64` below `2^53`, and each result is their correctly rounded root.
///
/// # Panics
///
/// If `seeds.len() != width * height`.
///
/// # Example
///
/// ```
/// use heuristics::distance_transform;
/// // One seed in the corner of a 4 x 3 grid.
/// let mut seeds = vec![false; 12];
/// seeds[0] = true;
/// let d = distance_transform(4, 3, &seeds);
/// assert_eq!(d[0], 0.0);
/// assert_eq!(d[3], 3.0); // (3, 0)
/// assert!((d[2 * 4 + 3] - 13f64.sqrt()).abs() < 1e-12); // (3, 2)
/// assert!(distance_transform(2, 1, &[false, false]).iter().all(|v| v.is_infinite()));
/// ```
pub fn distance_transform(width: usize, height: usize, seeds: &[bool]) -> Vec<f64> {
    let mut d = vec![0.0; width * height];
    transform(width, height, seeds, |i, d2| d[i] = d2.sqrt());
    d
}

/// [`distance_transform`] times `scale`, stored as `f32`: entry `i` is
/// `(distance_transform(..)[i] * scale) as f32`, bit for bit, without the
/// `f64` grid in between (half the memory of a large grid).
///
/// # Panics
///
/// If `seeds.len() != width * height`.
///
/// # Example
///
/// ```
/// use heuristics::{distance_transform, distance_transform_scaled};
/// let seeds = [true, false, false, false, false, true];
/// let d = distance_transform_scaled(3, 2, &seeds, 0.5);
/// let e: Vec<f32> = distance_transform(3, 2, &seeds).iter().map(|v| (v * 0.5) as f32).collect();
/// assert_eq!(d, e);
/// assert_eq!(d[2], 0.5); // (2, 0): one cell from the seed at (2, 1)
/// ```
pub fn distance_transform_scaled(
    width: usize,
    height: usize,
    seeds: &[bool],
    scale: f64,
) -> Vec<f32> {
    let mut d = vec![0.0f32; width * height];
    transform(width, height, seeds, |i, d2| {
        d[i] = (d2.sqrt() * scale) as f32
    });
    d
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};
    use rand_chacha::ChaCha8Rng;

    fn brute(width: usize, height: usize, seeds: &[bool]) -> Vec<f64> {
        let pts: Vec<(f64, f64)> = (0..width * height)
            .filter(|&i| seeds[i])
            .map(|i| ((i % width) as f64, (i / width) as f64))
            .collect();
        (0..width * height)
            .map(|i| {
                let (x, y) = ((i % width) as f64, (i / width) as f64);
                pts.iter()
                    .map(|(px, py)| (x - px).hypot(y - py))
                    .fold(f64::INFINITY, f64::min)
            })
            .collect()
    }

    #[test]
    fn matches_brute_force_on_random_grids() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        for case in 0..300 {
            let big = case % 3 == 0;
            let w = rng.random_range(1..if big { 70 } else { 14 });
            let h = rng.random_range(1..if big { 50 } else { 14 });
            let density = rng.random_range(0.0..0.3);
            let seeds: Vec<bool> = (0..w * h).map(|_| rng.random_bool(density)).collect();
            let fast = distance_transform(w, h, &seeds);
            let slow = brute(w, h, &seeds);
            for (a, b) in fast.iter().zip(&slow) {
                assert!(
                    (a.is_infinite() && b.is_infinite()) || (a - b).abs() < 1e-9,
                    "{a} vs {b} on {w} x {h}"
                );
            }
            let scaled = distance_transform_scaled(w, h, &seeds, 0.7);
            for (a, b) in fast.iter().zip(&scaled) {
                assert_eq!((a * 0.7) as f32, *b);
            }
        }
    }
}
