//! The exact Euclidean distance transform of a binary grid
//! (Felzenszwalb and Huttenlocher, "Distance Transforms of Sampled
//! Functions", Theory of Computing 8, 2012): two passes of the
//! one-dimensional lower-envelope transform, linear in the number of cells.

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

/// The exact Euclidean distance from every cell centre of a
/// `width x height` grid to the nearest *seed* cell centre, in cell units
/// (`INFINITY` everywhere if there is no seed). Row-major: cell `(x, y)` is
/// entry `y * width + x`.
///
/// Runs in `O(width * height)` (two passes of the one-dimensional
/// transform), exact up to floating-point rounding.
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
    assert_eq!(seeds.len(), width * height, "one seed flag per cell");
    let mut d: Vec<f64> = seeds
        .iter()
        .map(|&s| if s { 0.0 } else { f64::INFINITY })
        .collect();
    let n = width.max(height);
    let mut v = vec![0usize; n];
    let mut z = vec![0.0; n + 1];
    let mut out = vec![0.0; n];
    let mut line = vec![0.0; n];
    // Columns first, then rows.
    for x in 0..width {
        for y in 0..height {
            line[y] = d[y * width + x];
        }
        transform_1d(&mut line[..height], &mut v, &mut z, &mut out[..height]);
        for y in 0..height {
            d[y * width + x] = line[y];
        }
    }
    for y in 0..height {
        let row = &mut d[y * width..(y + 1) * width];
        transform_1d(row, &mut v, &mut z, &mut out[..width]);
    }
    for e in &mut d {
        *e = e.sqrt();
    }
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
        for _ in 0..200 {
            let w = rng.random_range(1..14);
            let h = rng.random_range(1..14);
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
        }
    }
}
