//! Property tests of the homotopy classes and the class-constrained
//! shortest paths (`ClassField`) against an independent brute force.

use std::collections::BTreeMap;

use heuristics::{
    ClassBounds, ClassField, ClassKey, ClassParams, CoupledPart, Punctures, Word, convex_hull,
    coupled_min_max, erode, inscribed_disk_sum,
};
use proptest::prelude::*;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

const TOL: f64 = 1e-7;

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn rect(x0: f64, y0: f64, w: f64, h: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x0 + w, y0], [x0 + w, y0 + h], [x0, y0 + h]]
}

/// Strictly inside a counter-clockwise convex polygon (by more than 1e-9).
fn strictly_inside(m: [f64; 2], poly: &[[f64; 2]]) -> bool {
    let n = poly.len();
    (0..n).all(|i| {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let e = [b[0] - a[0], b[1] - a[1]];
        (e[0] * (m[1] - a[1]) - e[1] * (m[0] - a[0])) / e[0].hypot(e[1]) > 1e-9
    })
}

/// Whether the segment enters no polygon's interior: split it wherever it
/// crosses an edge's line and test the midpoint of every piece (independent
/// of the field's clipping test).
fn segment_free(a: [f64; 2], b: [f64; 2], polys: &[Vec<[f64; 2]>]) -> bool {
    for poly in polys {
        let n = poly.len();
        let mut ts = vec![0.0, 1.0];
        for i in 0..n {
            let (p, q) = (poly[i], poly[(i + 1) % n]);
            let e = [q[0] - p[0], q[1] - p[1]];
            let fa = e[0] * (a[1] - p[1]) - e[1] * (a[0] - p[0]);
            let fb = e[0] * (b[1] - p[1]) - e[1] * (b[0] - p[0]);
            if (fa - fb).abs() > 1e-300 {
                let t = fa / (fa - fb);
                if t > 0.0 && t < 1.0 {
                    ts.push(t);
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
            if strictly_inside(m, poly) {
                return false;
            }
        }
    }
    true
}

/// Brute force: every polygonal path p -> v1 -> ... -> vk -> g through at
/// most `max_bends` obstacle vertices (repeats allowed, not twice in a row)
/// with free segments and length at most `limit`; the shortest length of
/// each key (origin * word of the reversed path).
fn brute_force(
    polys: &[Vec<[f64; 2]>],
    holes: &Punctures,
    p: [f64; 2],
    g: [f64; 2],
    origin: &Word,
    max_bends: usize,
    limit: f64,
) -> BTreeMap<ClassKey, f64> {
    // Points: 0 = p, 1 = g, then every obstacle vertex.
    let mut pts = vec![p, g];
    pts.extend(polys.iter().flatten().copied());
    let n = pts.len();
    let vis: Vec<Vec<bool>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| i != j && segment_free(pts[i], pts[j], polys))
                .collect()
        })
        .collect();
    struct Search<'a> {
        pts: &'a [[f64; 2]],
        vis: &'a [Vec<bool>],
        holes: &'a Punctures,
        origin: &'a Word,
        max_bends: usize,
        limit: f64,
        best: BTreeMap<ClassKey, f64>,
    }
    impl Search<'_> {
        fn dfs(&mut self, path: &mut Vec<usize>, len: f64) {
            let last = *path.last().unwrap();
            let to_goal = len + dist(self.pts[last], self.pts[1]);
            if to_goal <= self.limit && (self.vis[last][1] || self.pts[last] == self.pts[1]) {
                let mut full: Vec<[f64; 2]> = path.iter().map(|&i| self.pts[i]).collect();
                full.push(self.pts[1]);
                full.reverse();
                let key = self.origin.mul(&self.holes.path_word(&full)).key();
                let e = self.best.entry(key).or_insert(f64::INFINITY);
                *e = e.min(to_goal);
            }
            if path.len() > self.max_bends {
                return;
            }
            for v in 2..self.pts.len() {
                if v == last || !self.vis[last][v] {
                    continue;
                }
                let l = len + dist(self.pts[last], self.pts[v]);
                if l + dist(self.pts[v], self.pts[1]) > self.limit {
                    continue;
                }
                path.push(v);
                self.dfs(path, l);
                path.pop();
            }
        }
    }
    let mut s = Search {
        pts: &pts,
        vis: &vis,
        holes,
        origin,
        max_bends,
        limit,
        best: BTreeMap::new(),
    };
    s.dfs(&mut vec![0], 0.0);
    s.best
}

/// A random scene: `n` axis-parallel rectangles in [0, 10]^2 with a
/// puncture at each centre, and two points outside all of them.
/// Obstacles, punctures, a query point and a goal.
type Scene = (Vec<Vec<[f64; 2]>>, Punctures, [f64; 2], [f64; 2]);

fn scene(seed: u64, n: usize) -> Scene {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut polys = Vec::new();
    let mut centres = Vec::new();
    for _ in 0..n {
        let (w, h) = (rng.random_range(0.5..3.0), rng.random_range(0.5..3.0));
        let (x, y) = (rng.random_range(0.0..8.0), rng.random_range(0.0..8.0));
        polys.push(rect(x, y, w, h));
        centres.push([x + w / 2.0, y + h / 2.0]);
    }
    let outside = |q: [f64; 2]| {
        polys.iter().all(|r: &Vec<[f64; 2]>| {
            let (lo, hi) = (r[0], r[2]);
            q[0] < lo[0] - 1e-3 || q[0] > hi[0] + 1e-3 || q[1] < lo[1] - 1e-3 || q[1] > hi[1] + 1e-3
        })
    };
    let mut pick = || loop {
        let q = [rng.random_range(-2.0..12.0), rng.random_range(-2.0..12.0)];
        if outside(q) {
            return q;
        }
    };
    let (p, g) = (pick(), pick());
    (polys, Punctures::new(centres), p, g)
}

fn field(
    polys: &[Vec<[f64; 2]>],
    holes: &Punctures,
    g: [f64; 2],
    origin: Word,
    reach: f64,
) -> ClassField {
    ClassField::new(
        polys,
        None,
        g,
        holes,
        origin,
        &ClassParams {
            reach,
            ..ClassParams::default()
        },
    )
    .expect("punctures at rectangle centres")
}

fn letters() -> impl Strategy<Value = Vec<i32>> {
    prop::collection::vec(prop_oneof![-3i32..=-1, 1i32..=3], 0..12)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn words_form_a_group(a in letters(), b in letters(), c in letters()) {
        let (a, b, c) = (Word::from_letters(a), Word::from_letters(b), Word::from_letters(c));
        prop_assert_eq!(a.mul(&b).mul(&c), a.mul(&b.mul(&c)));
        prop_assert!(a.mul(&a.inverse()).is_empty());
        prop_assert_eq!(a.mul(&b).inverse(), b.inverse().mul(&a.inverse()));
        // Reduced: no letter next to its inverse.
        prop_assert!(a.letters().windows(2).all(|w| w[0] != -w[1]));
    }

    /// A segment replaced by a detour through a third point, where the
    /// triangle holds no puncture, keeps the word (a homotopy across the
    /// triangle); a closed loop around a set of punctures has exactly those
    /// letters.
    #[test]
    fn segment_words_are_homotopy_invariant(seed in 0u64..10_000) {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let holes = Punctures::new((0..4).map(|_| [rng.random_range(0.0..10.0), rng.random_range(0.0..10.0)]).collect());
        let mut pt = || [rng.random_range(-1.0..11.0), rng.random_range(-1.0..11.0)];
        let (a, b, c) = (pt(), pt(), pt());
        let in_triangle = |q: [f64; 2]| {
            let s = |u: [f64; 2], v: [f64; 2]| (v[0] - u[0]) * (q[1] - u[1]) - (v[1] - u[1]) * (q[0] - u[0]);
            let (d1, d2, d3) = (s(a, b), s(b, c), s(c, a));
            !((d1 < 0.0 || d2 < 0.0 || d3 < 0.0) && (d1 > 0.0 || d2 > 0.0 || d3 > 0.0))
        };
        if !holes.points().iter().any(|q| in_triangle(*q)) {
            prop_assert_eq!(holes.segment_word(a, b), holes.path_word(&[a, c, b]));
        }
        // A counter-clockwise rectangle loop winds once (negatively, in the
        // letters' sign) around every enclosed puncture and zero times
        // around the others: the exponent sums of its word.
        let (x0, x1) = (a[0].min(b[0]), a[0].max(b[0]));
        let (y0, y1) = (a[1].min(b[1]), a[1].max(b[1]));
        let lp = holes.path_word(&[[x1, y0], [x1, y1], [x0, y1], [x0, y0], [x1, y0]]);
        for (k, q) in holes.points().iter().enumerate() {
            let sum: i32 = lp.letters().iter().filter(|l| l.abs() == k as i32 + 1).map(|l| l.signum()).sum();
            let inside = q[0] > x0 && q[0] < x1 && q[1] > y0 && q[1] < y1;
            prop_assert_eq!(sum, if inside { -1 } else { 0 });
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    /// Against the brute force over vertex sequences: the field never
    /// exceeds the shortest path of a class (admissible), and every class
    /// it reports within the limit is realized by a path of that length
    /// (exact).
    #[test]
    fn class_field_is_the_exact_shortest_path_of_every_class(seed in 0u64..100_000, n in 1usize..=2) {
        let (polys, holes, p, g) = scene(seed, n);
        // The number of classes grows exponentially with the length: a
        // reach of a few windings keeps the search small.
        let f = field(&polys, &holes, g, Word::identity(), 1.5 * dist(p, g) + 12.0);
        let c = f.classes(p);
        let limit = c.min() + 6.0;
        let bf = brute_force(&polys, &holes, p, g, &Word::identity(), 6, limit);
        prop_assert!(!bf.is_empty(), "the brute force found no path");
        for (w, l) in &bf {
            prop_assert!(c.get(*w) <= l + TOL, "class {:?}: field {} > path {}", w, c.get(*w), l);
        }
        for (w, v) in c.entries() {
            if *v <= limit - 1.0 {
                let b = bf.get(w).copied().unwrap_or(f64::INFINITY);
                prop_assert!(b <= v + TOL, "class {:?}: field {} but shortest found {}", w, v, b);
            }
        }
        // The smallest class is the plain shortest path.
        let plain = bf.values().copied().fold(f64::INFINITY, f64::min);
        prop_assert!((c.min() - plain).abs() < TOL, "{} vs {}", c.min(), plain);
    }

    /// Three rectangles, fewer bends in the brute force: admissibility only.
    #[test]
    fn class_field_never_exceeds_a_path_of_its_class(seed in 0u64..100_000) {
        let (polys, holes, p, g) = scene(seed, 3);
        let f = field(&polys, &holes, g, Word::identity(), 1.5 * dist(p, g) + 10.0);
        let c = f.classes(p);
        let bf = brute_force(&polys, &holes, p, g, &Word::identity(), 4, c.min() + 8.0);
        for (w, l) in &bf {
            prop_assert!(c.get(*w) <= l + TOL, "class {:?}: field {} > path {}", w, c.get(*w), l);
        }
    }

    /// Random free polygonal paths (not taut) are never shorter than the
    /// bound of their class, also with an origin word and a small reach.
    #[test]
    fn random_paths_are_never_shorter_than_their_class_bound(seed in 0u64..100_000) {
        let (polys, holes, p, g) = scene(seed, 2);
        let origin = Word::from_letters([2, -1]);
        let f = field(&polys, &holes, g, origin.clone(), dist(p, g) + 5.0);
        let c = f.classes(p);
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed);
        let mut found = 0;
        for _ in 0..400 {
            let k = rng.random_range(1..5);
            let mut path = vec![p];
            for _ in 0..k {
                path.push([rng.random_range(-3.0..13.0), rng.random_range(-3.0..13.0)]);
            }
            path.push(g);
            if !path.windows(2).all(|s| segment_free(s[0], s[1], &polys)) {
                continue;
            }
            found += 1;
            let len: f64 = path.windows(2).map(|s| dist(s[0], s[1])).sum();
            let mut back = path.clone();
            back.reverse();
            let key = origin.mul(&holes.path_word(&back)).key();
            prop_assert!(c.get(key) <= len + TOL, "key {:?}: bound {} > length {}", key, c.get(key), len);
        }
        prop_assert!(found > 0);
    }

    /// Two points whose paths are tied through the segment between them:
    /// `coupled_min_max` equals the brute-force minimum over common classes.
    #[test]
    fn coupled_bound_is_the_brute_force_min_max(seed in 0u64..100_000) {
        let (polys, holes, pa, ga) = scene(seed, 1);
        let (_, _, pb, gb) = scene(seed ^ 0xb, 0);
        let reach = 2.0 * (dist(pa, ga) + dist(pb, gb)) + 20.0;
        let ob = holes.segment_word(ga, gb);
        let fa = field(&polys, &holes, ga, Word::identity(), reach);
        let fb = field(&polys, &holes, gb, ob.clone(), reach);
        if fb.classes(pb).min().is_infinite() {
            return Ok(()); // pb drawn inside the rectangle
        }
        let (ca, cb) = (fa.classes(pa), fb.classes(pb));
        let suffix = holes.segment_word(pa, pb).key();
        let got = coupled_min_max(&[
            CoupledPart { bounds: &ca, suffix: ClassKey::IDENTITY, scale: 1.0, offset: 0.0, quadrature: 0.0 },
            CoupledPart { bounds: &cb, suffix, scale: 1.0, offset: 0.0, quadrature: 0.0 },
        ]);
        let limit = ca.min().max(cb.min()) + 12.0;
        let ba = brute_force(&polys, &holes, pa, ga, &Word::identity(), 6, limit);
        let bb = brute_force(&polys, &holes, pb, gb, &ob, 6, limit);
        let mut want = f64::INFINITY;
        for (w, la) in &ba {
            if let Some(lb) = bb.get(&(*w * suffix)) {
                want = want.min(la.max(*lb));
            }
        }
        prop_assert!(got <= want + TOL, "coupled {} above a common class {}", got, want);
        if want <= limit - 1.0 {
            prop_assert!(got >= want - TOL, "coupled {} below the best common class {}", got, want);
        }
        prop_assert!(got >= ca.min().max(cb.min()) - TOL);
    }
}

/// The fig8 geometry in miniature: both points must pass the square on the
/// same side, which the tied bound sees and the points alone do not; with
/// the puncture dropped (no words) the tied bound falls back to the
/// decoupled one, so the class machinery is what makes the difference.
#[test]
fn the_tied_bound_sees_the_common_side_and_needs_the_puncture() {
    let sq = rect(250.0, 150.0, 100.0, 100.0);
    let grown = inscribed_disk_sum(&sq, 10.0, 64);
    let (pa, pb, ga, gb) = (
        [100.0, 150.0],
        [100.0, 250.0],
        [500.0, 150.0],
        [500.0, 250.0],
    );
    let tied = |holes: &Punctures| {
        let params = ClassParams {
            reach: 1500.0,
            ..ClassParams::default()
        };
        let fa = ClassField::new(
            std::slice::from_ref(&grown),
            None,
            ga,
            holes,
            Word::identity(),
            &params,
        )
        .unwrap();
        let ob = holes.segment_word(ga, gb);
        let fb =
            ClassField::new(std::slice::from_ref(&grown), None, gb, holes, ob, &params).unwrap();
        let (ca, cb): (ClassBounds, ClassBounds) = (fa.classes(pa), fb.classes(pb));
        let t = coupled_min_max(&[
            CoupledPart {
                bounds: &ca,
                suffix: ClassKey::IDENTITY,
                scale: 1.0,
                offset: 0.0,
                quadrature: 0.0,
            },
            CoupledPart {
                bounds: &cb,
                suffix: holes.segment_key(pa, pb),
                scale: 1.0,
                offset: 0.0,
                quadrature: 0.0,
            },
        ]);
        (ca.min().max(cb.min()), t)
    };
    let (alone, with) = tied(&Punctures::new(vec![[300.0, 200.0]]));
    let (alone2, without) = tied(&Punctures::default());
    // Each alone: along its own edge, about 400.7; tied: the far robot
    // around two corners, about 472.9 (the disk's arcs as a 256-gon).
    assert!((alone - 400.67).abs() < 0.05, "{alone}");
    assert!((with - 472.88).abs() < 0.05, "{with}");
    assert!(
        (alone2 - alone).abs() < 1e-9 && (without - alone).abs() < 1e-9,
        "{without}"
    );
}

#[test]
fn polygon_helpers_contain_and_erode() {
    let tri = [[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]];
    assert_eq!(convex_hull(&tri).len(), 3);
    let e = erode(&tri, 0.5);
    // The inradius of the 3-4-5 triangle is 1: a smaller triangle is left,
    // every point of it 0.5 or more inside.
    assert_eq!(e.len(), 3);
    for v in &e {
        assert!(v[0] >= 0.5 - 1e-12 && v[1] >= 0.5 - 1e-12);
        assert!(3.0 * v[0] + 4.0 * v[1] <= 12.0 - 2.5 + 1e-9);
    }
    assert!(erode(&tri, 1.0 + 1e-9).is_empty());
    let g = inscribed_disk_sum(&tri, 1.0, 8);
    for v in &g {
        // Within distance 1 of the triangle.
        let inside = v[0] >= 0.0 && v[1] >= 0.0 && 3.0 * v[0] + 4.0 * v[1] <= 12.0;
        let d = [
            dist(*v, [v[0].clamp(0.0, 4.0), 0.0]),
            dist(*v, [0.0, v[1].clamp(0.0, 3.0)]),
            {
                let t = ((16.0 - 4.0 * v[0] + 3.0 * v[1]) / 25.0).clamp(0.0, 1.0);
                dist(*v, [4.0 * (1.0 - t), 3.0 * t])
            },
        ];
        assert!(inside || d.iter().copied().fold(f64::INFINITY, f64::min) <= 1.0 + 1e-9);
    }
}
