//! Lattice points in convex polygons given by half-planes (used for pin
//! heights, Fig. 4.4).

use super::{index_range, walk_row, IndexBox, Lattice2, ScanStats};
use crate::geometry::{polygon_from_halfplanes, HalfPlane2};
use crate::math::Real;

/// Visit every lattice index `p` inside the bounds with
/// `h.contains(p, tol)` for every half-plane `h` (a convex polygon, possibly
/// degenerate), row by row. Returns the work done.
///
/// ```
/// use ics_core::geometry::HalfPlane2;
/// use ics_core::lattice::{scan_halfplanes2, IndexBox, Lattice2};
/// use ics_core::math::{Point2, Vector2};
/// // The triangle x ≥ 0, y ≥ 0, x + y ≤ 2: six lattice points.
/// let hs = [
///     HalfPlane2::new(Vector2::new(1.0, 0.0), 0.0),
///     HalfPlane2::new(Vector2::new(0.0, 1.0), 0.0),
///     HalfPlane2::new(Vector2::new(-1.0, -1.0), -2.0),
/// ];
/// let st = scan_halfplanes2(&hs, 1e-9, &Lattice2::unit(), &IndexBox::symmetric(10), |_| {});
/// assert_eq!(st.found, 6);
/// assert_eq!(st.rows, 3 + 2); // three rows inside, one of slack at each end
/// ```
pub fn scan_halfplanes2(
    hs: &[HalfPlane2],
    tol: Real,
    lattice: &Lattice2,
    bounds: &IndexBox<2>,
    mut visit: impl FnMut([i64; 2]),
) -> ScanStats {
    let mut stats = ScanStats::default();
    let bx = |a: usize, v: i64| lattice.origin[a] + v as Real * lattice.spacing[a];
    let bound = [
        bx(0, bounds.min[0]),
        bx(0, bounds.max[0]),
        bx(1, bounds.min[1]),
        bx(1, bounds.max[1]),
    ]
    .iter()
    .fold(1.0, |m: Real, v| m.max(v.abs()))
        * 2.0
        + 1.0;
    let grown: Vec<HalfPlane2> = hs.iter().map(|h| h.grown(tol)).collect();
    let poly = polygon_from_halfplanes(&grown, bound);
    if poly.is_empty() {
        return stats;
    }
    let ylo = poly.iter().map(|p| p.y).fold(Real::INFINITY, Real::min);
    let yhi = poly.iter().map(|p| p.y).fold(Real::NEG_INFINITY, Real::max);
    let (jmin, jmax) = index_range(
        ylo,
        yhi,
        lattice.spacing[1],
        lattice.origin[1],
        bounds.min[1],
        bounds.max[1],
    );
    let mut span = Vec::with_capacity(1);
    for j in jmin..=jmax {
        stats.rows += 1;
        let y = bx(1, j);
        let mut lo = Real::NEG_INFINITY;
        let mut hi = Real::INFINITY;
        let mut empty = false;
        for h in &grown {
            let nx = h.normal.x;
            let rhs = h.offset - h.normal.y * y;
            if nx.abs() < 1e-15 {
                if rhs > 1e-12 * (1.0 + h.offset.abs()) {
                    empty = true;
                    break;
                }
            } else if nx > 0.0 {
                lo = lo.max(rhs / nx);
            } else {
                hi = hi.min(rhs / nx);
            }
        }
        if empty || lo > hi + 1e-9 * (1.0 + lo.abs()) {
            continue;
        }
        let lo = if lo.is_finite() {
            lo
        } else {
            bx(0, bounds.min[0])
        };
        let hi = if hi.is_finite() {
            hi
        } else {
            bx(0, bounds.max[0])
        };
        span.clear();
        span.push((lo, hi.max(lo)));
        let (t, f) = walk_row(
            &span,
            lattice.spacing[0],
            lattice.origin[0],
            bounds.min[0],
            bounds.max[0],
            |i| {
                let p = lattice.point([i, j]);
                if hs.iter().all(|h| h.contains(&p, tol)) {
                    visit([i, j]);
                    true
                } else {
                    false
                }
            },
        );
        stats.tested += t;
        stats.found += f;
    }
    stats
}

/// Brute force: test every index of the bounds.
pub fn brute_force_halfplanes2(
    hs: &[HalfPlane2],
    tol: Real,
    lattice: &Lattice2,
    bounds: &IndexBox<2>,
) -> Vec<[i64; 2]> {
    let mut out = Vec::new();
    for j in bounds.min[1]..=bounds.max[1] {
        for i in bounds.min[0]..=bounds.max[0] {
            let p = lattice.point([i, j]);
            if hs.iter().all(|h| h.contains(&p, tol)) {
                out.push([i, j]);
            }
        }
    }
    out
}
