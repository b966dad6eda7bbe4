//! 3D merge dominance (Preparata and Shamos; thesis §4.4.2.2, Fig. 4.12):
//! given points `x` and "triangles" `y` in R³, report every pair with
//! `x_k ≥ y_k` for `k = 0, 1, 2`.
//!
//! A point `p` is inside a triangle whose edges have inward unit normals
//! `u_k` exactly when `u_k · p ≥ y_k`, `y_k` the signed distance of edge
//! `k` from the origin. All triangles of a layer at a fixed orientation are
//! homothetic with the same orientation, so one set of normals serves them
//! all and point-in-triangle reduces to dominance.
//!
//! The method is divide and conquer on the first coordinate; pairs split by
//! the median are found by a sweep on the second coordinate with the active
//! triangles kept sorted by the third, so that each query walks only the
//! triangles it reports: `O((n + m) log²(n + m) + output)`.

use ics_core::math::Real;

#[derive(Clone, Copy)]
struct Item {
    key: [Real; 3],
    /// Index into points (when `is_point`) or triangles.
    index: u32,
    is_point: bool,
}

/// Every `(point, triangle)` index pair with `points[p][k] ≥ tris[t][k]`
/// for all `k`, by divide and conquer. The pairs come in no particular
/// order.
///
/// ```
/// use ics_gripper::dominance_pairs;
/// let pts = [[1.0, 1.0, 1.0], [0.0, 2.0, 0.0]];
/// let tris = [[0.5, 0.5, 0.5], [0.0, 0.0, 0.0]];
/// let mut out = Vec::new();
/// dominance_pairs(&pts, &tris, &mut |p, t| out.push((p, t)));
/// out.sort();
/// assert_eq!(out, vec![(0, 0), (0, 1), (1, 1)]);
/// ```
pub fn dominance_pairs(
    points: &[[Real; 3]],
    tris: &[[Real; 3]],
    out: &mut impl FnMut(usize, usize),
) {
    let mut items: Vec<Item> = Vec::with_capacity(points.len() + tris.len());
    for (i, t) in tris.iter().enumerate() {
        items.push(Item {
            key: *t,
            index: i as u32,
            is_point: false,
        });
    }
    for (i, p) in points.iter().enumerate() {
        items.push(Item {
            key: *p,
            index: i as u32,
            is_point: true,
        });
    }
    // Sort by the first coordinate; at ties triangles come first, so every
    // triangle before a point has y₀ ≤ x₀.
    items.sort_by(|a, b| {
        a.key[0]
            .total_cmp(&b.key[0])
            .then(a.is_point.cmp(&b.is_point))
    });
    let mut scratch_t: Vec<Item> = Vec::new();
    let mut scratch_p: Vec<Item> = Vec::new();
    let mut active: Vec<(Real, u32)> = Vec::new();
    solve(&items, out, &mut scratch_t, &mut scratch_p, &mut active);
}

fn solve(
    items: &[Item],
    out: &mut impl FnMut(usize, usize),
    ts: &mut Vec<Item>,
    ps: &mut Vec<Item>,
    active: &mut Vec<(Real, u32)>,
) {
    let n = items.len();
    if n <= 24 {
        for (j, p) in items.iter().enumerate() {
            if !p.is_point {
                continue;
            }
            for t in &items[..j] {
                if !t.is_point && t.key[1] <= p.key[1] && t.key[2] <= p.key[2] {
                    out(p.index as usize, t.index as usize);
                }
            }
        }
        return;
    }
    let mid = n / 2;
    solve(&items[..mid], out, ts, ps, active);
    solve(&items[mid..], out, ts, ps, active);
    // Every triangle on the left is below every point on the right in the
    // first coordinate; match the other two coordinates by a sweep.
    ts.clear();
    ts.extend(items[..mid].iter().filter(|i| !i.is_point));
    ps.clear();
    ps.extend(items[mid..].iter().filter(|i| i.is_point));
    if ts.is_empty() || ps.is_empty() {
        return;
    }
    ts.sort_by(|a, b| a.key[1].total_cmp(&b.key[1]));
    ps.sort_by(|a, b| a.key[1].total_cmp(&b.key[1]));
    active.clear();
    let mut k = 0;
    for p in ps.iter() {
        while k < ts.len() && ts[k].key[1] <= p.key[1] {
            let v = (ts[k].key[2], ts[k].index);
            let at = active.partition_point(|a| a.0 <= v.0);
            active.insert(at, v);
            k += 1;
        }
        for &(y2, t) in active.iter() {
            if y2 > p.key[2] {
                break;
            }
            out(p.index as usize, t as usize);
        }
    }
}

/// The same pairs by testing every point against every triangle (the
/// reference for tests and benchmarks).
pub fn all_pairs(points: &[[Real; 3]], tris: &[[Real; 3]], out: &mut impl FnMut(usize, usize)) {
    for (i, p) in points.iter().enumerate() {
        for (j, t) in tris.iter().enumerate() {
            if t[0] <= p[0] && t[1] <= p[1] && t[2] <= p[2] {
                out(i, j);
            }
        }
    }
}
