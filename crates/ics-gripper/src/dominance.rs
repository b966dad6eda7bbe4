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

/// Reusable buffers for [`dominance_pairs_with`].
#[derive(Default)]
pub struct DominanceScratch {
    items: Vec<Item>,
    merge: Vec<Item>,
    active: Vec<(Real, u32)>,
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
    dominance_pairs_with(points, tris, &mut DominanceScratch::default(), out);
}

/// [`dominance_pairs`] with caller-provided buffers.
///
/// Items are sorted by the first coordinate (triangles first at ties);
/// the recursion splits at the median, and on the way back merges each
/// half into order of the second coordinate (merge sort). During a merge
/// every triangle of the left half precedes every point of the right half
/// in the first coordinate, so sweeping the merge in order of the second
/// coordinate — inserting left triangles into a list sorted by the third,
/// and walking that list's prefix for each right point — reports exactly
/// the pairs split by the median, each query touching only its output.
pub fn dominance_pairs_with(
    points: &[[Real; 3]],
    tris: &[[Real; 3]],
    sc: &mut DominanceScratch,
    out: &mut impl FnMut(usize, usize),
) {
    sc.items.clear();
    for (i, t) in tris.iter().enumerate() {
        sc.items.push(Item {
            key: *t,
            index: i as u32,
            is_point: false,
        });
    }
    for (i, p) in points.iter().enumerate() {
        sc.items.push(Item {
            key: *p,
            index: i as u32,
            is_point: true,
        });
    }
    sc.items.sort_unstable_by(|a, b| {
        a.key[0]
            .total_cmp(&b.key[0])
            .then(a.is_point.cmp(&b.is_point))
    });
    let n = sc.items.len();
    sc.merge.clear();
    sc.merge.resize(
        n,
        Item {
            key: [0.0; 3],
            index: 0,
            is_point: false,
        },
    );
    solve(&mut sc.items, &mut sc.merge, &mut sc.active, out);
}

/// Ties in the second coordinate: triangles before points, so that a
/// triangle with `y₁ = x₁` is active when the point is queried.
fn before(a: &Item, b: &Item) -> bool {
    match a.key[1].total_cmp(&b.key[1]) {
        std::cmp::Ordering::Less => true,
        std::cmp::Ordering::Greater => false,
        std::cmp::Ordering::Equal => !a.is_point && b.is_point,
    }
}

fn solve(
    items: &mut [Item],
    buf: &mut [Item],
    active: &mut Vec<(Real, u32)>,
    out: &mut impl FnMut(usize, usize),
) {
    let n = items.len();
    if n <= 16 {
        for j in 0..n {
            let p = items[j];
            if !p.is_point {
                continue;
            }
            for t in &items[..j] {
                if !t.is_point && t.key[1] <= p.key[1] && t.key[2] <= p.key[2] {
                    out(p.index as usize, t.index as usize);
                }
            }
        }
        // Leave the slice sorted by the second coordinate for the merge.
        items.sort_unstable_by(|a, b| {
            if before(a, b) {
                std::cmp::Ordering::Less
            } else if before(b, a) {
                std::cmp::Ordering::Greater
            } else {
                std::cmp::Ordering::Equal
            }
        });
        return;
    }
    let mid = n / 2;
    {
        let (l, r) = items.split_at_mut(mid);
        let (bl, br) = buf.split_at_mut(mid);
        solve(l, bl, active, out);
        solve(r, br, active, out);
    }
    // Merge by the second coordinate; left triangles become active, right
    // points query.
    active.clear();
    let (mut i, mut j, mut k) = (0, mid, 0);
    while i < mid || j < n {
        let take_left = j >= n || (i < mid && !before(&items[j], &items[i]));
        let it = if take_left {
            i += 1;
            items[i - 1]
        } else {
            j += 1;
            items[j - 1]
        };
        if take_left {
            if !it.is_point {
                let at = active.partition_point(|a| a.0 <= it.key[2]);
                active.insert(at, (it.key[2], it.index));
            }
        } else if it.is_point {
            for &(y2, t) in active.iter() {
                if y2 > it.key[2] {
                    break;
                }
                out(it.index as usize, t as usize);
            }
        }
        buf[k] = it;
        k += 1;
    }
    items.copy_from_slice(&buf[..n]);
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
