//! Coincident points found in linear time with a hash grid.

use crate::math::{Point2, Point3, Real};
use std::collections::HashMap;

/// A multiply–rotate hasher for integer cell keys (no DoS concern here:
/// the keys come from the part's own coordinates).
#[derive(Default)]
struct CellHasher(u64);

impl std::hash::Hasher for CellHasher {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(b as u64);
        }
    }
    fn write_u64(&mut self, x: u64) {
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
    fn write_i64(&mut self, x: i64) {
        self.write_u64(x as u64);
    }
}

type CellMap = HashMap<[i64; 3], u32, std::hash::BuildHasherDefault<CellHasher>>;

/// Cells are this many tolerances wide, so that most points are far from
/// every cell wall and need one lookup.
const CELL_TOLS: Real = 64.0;

/// For each point, the index of the first earlier point within `tol` of it
/// (or itself). A hash grid makes this O(n) for points that are not all
/// crowded into a few cells; `tol = 0` matches exact copies.
///
/// ```
/// use ics_core::geometry::weld3;
/// use ics_core::math::Point3;
/// let p = [Point3::new(0.0, 0.0, 0.0), Point3::new(1.0, 0.0, 0.0), Point3::new(1e-12, 0.0, 0.0)];
/// assert_eq!(weld3(&p, 1e-9), vec![0, 1, 0]);
/// ```
pub fn weld3(points: &[Point3], tol: Real) -> Vec<usize> {
    let n = points.len();
    let mut rep: Vec<usize> = (0..n).collect();
    // Chains of the representatives in each cell: head in the map, then
    // `next` (u32::MAX ends a chain).
    let mut next: Vec<u32> = vec![u32::MAX; n];
    let mut grid: CellMap = CellMap::with_capacity_and_hasher(n, Default::default());
    let cell = tol * CELL_TOLS;
    for (i, p) in points.iter().enumerate() {
        let c = [p.x, p.y, p.z];
        let (key, lo, hi) = if tol > 0.0 {
            let mut key = [0i64; 3];
            let mut lo = [0i64; 3];
            let mut hi = [0i64; 3];
            for d in 0..3 {
                let q = c[d] / cell;
                let k = q.floor();
                key[d] = k as i64;
                let f = (q - k) * cell;
                lo[d] = if f <= tol { -1 } else { 0 };
                hi[d] = if cell - f <= tol { 1 } else { 0 };
            }
            (key, lo, hi)
        } else {
            (
                [
                    c[0].to_bits() as i64,
                    c[1].to_bits() as i64,
                    c[2].to_bits() as i64,
                ],
                [0; 3],
                [0; 3],
            )
        };
        let mut found = None;
        'search: for dx in lo[0]..=hi[0] {
            for dy in lo[1]..=hi[1] {
                for dz in lo[2]..=hi[2] {
                    let mut j = match grid.get(&[key[0] + dx, key[1] + dy, key[2] + dz]) {
                        Some(&h) => h,
                        None => continue,
                    };
                    while j != u32::MAX {
                        let q = &points[j as usize];
                        if (q - p).norm() <= tol || (tol == 0.0 && q == p) {
                            found = Some(j as usize);
                            break 'search;
                        }
                        j = next[j as usize];
                    }
                }
            }
        }
        match found {
            Some(j) => rep[i] = j,
            None => {
                let head = grid.entry(key).or_insert(u32::MAX);
                next[i] = *head;
                *head = i as u32;
            }
        }
    }
    rep
}

/// The first pair of planar points within `tol` of each other, if any
/// (O(n) with a hash grid).
pub fn first_coincident2(points: &[Point2], tol: Real) -> Option<(usize, usize)> {
    let lifted: Vec<Point3> = points.iter().map(|p| Point3::new(p.x, p.y, 0.0)).collect();
    first_coincident3(&lifted, tol)
}

/// The first pair of points within `tol` of each other, if any.
pub fn first_coincident3(points: &[Point3], tol: Real) -> Option<(usize, usize)> {
    weld3(points, tol)
        .iter()
        .enumerate()
        .find(|(i, r)| *r != i)
        .map(|(i, &r)| (r, i))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn weld_matches_brute_force() {
        let mut rng = SplitMix64::new(11);
        for _ in 0..50 {
            let n = 200;
            let tol = 0.05;
            let pts: Vec<Point3> = (0..n)
                .map(|_| {
                    Point3::new(
                        (rng.uniform(0.0, 1.0) * 10.0).round() / 10.0 + rng.uniform(-0.01, 0.01),
                        rng.uniform(0.0, 1.0).round(),
                        0.0,
                    )
                })
                .collect();
            let rep = weld3(&pts, tol);
            for i in 0..n {
                let brute = (0..i).find(|&j| rep[j] == j && (pts[j] - pts[i]).norm() <= tol);
                // Every welded point is within tol of its representative, and
                // an unwelded point has no earlier representative within tol.
                if rep[i] != i {
                    assert!((pts[rep[i]] - pts[i]).norm() <= tol);
                    assert_eq!(rep[rep[i]], rep[i]);
                } else {
                    assert_eq!(brute, None, "point {i}");
                }
            }
        }
    }
}
