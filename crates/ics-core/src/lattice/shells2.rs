//! Lattice points in intersections of circular shells (annuli).

use super::{index_range, intersect_intervals, walk_row, IndexBox, Lattice2, ScanStats};
use crate::math::{Point2, Real};
use serde::{Deserialize, Serialize};

/// The closed annulus `inner ≤ |p − center| ≤ outer`.
///
/// ```
/// use ics_core::lattice::{scan_shells2, CircularShell, IndexBox, Lattice2};
/// use ics_core::math::Point2;
/// let ring = CircularShell::new(Point2::origin(), 1.0, 1.0);
/// let mut pts = Vec::new();
/// scan_shells2(&[ring], &Lattice2::unit(), &IndexBox::symmetric(5), |p| pts.push(p));
/// pts.sort();
/// assert_eq!(pts, vec![[-1, 0], [0, -1], [0, 1], [1, 0]]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CircularShell {
    /// Centre.
    pub center: Point2,
    /// Inner radius (0 for a disc).
    pub inner: Real,
    /// Outer radius.
    pub outer: Real,
}

impl CircularShell {
    /// An annulus; `inner` is clamped at 0.
    pub fn new(center: Point2, inner: Real, outer: Real) -> Self {
        CircularShell {
            center,
            inner: inner.max(0.0),
            outer,
        }
    }
    /// The closed membership predicate `inner² ≤ |p − c|² ≤ outer²`.
    pub fn contains(&self, p: &Point2) -> bool {
        let d2 = (p - self.center).norm_squared();
        d2 >= self.inner * self.inner && d2 <= self.outer * self.outer
    }
    fn contains_loose(&self, p: &Point2, eps: Real) -> bool {
        let d = (p - self.center).norm();
        d >= self.inner - eps && d <= self.outer + eps
    }
}

/// Points where two circles meet (0, 1 or 2 of them).
pub(crate) fn circle_circle(c1: Point2, r1: Real, c2: Point2, r2: Real, out: &mut Vec<Point2>) {
    let d = c2 - c1;
    let dist = d.norm();
    if dist == 0.0 || dist > r1 + r2 || dist < (r1 - r2).abs() {
        return;
    }
    let a = (r1 * r1 - r2 * r2 + dist * dist) / (2.0 * dist);
    let h = (r1 * r1 - a * a).max(0.0).sqrt();
    let m = c1 + d * (a / dist);
    let perp = crate::math::Vector2::new(-d.y, d.x) / dist;
    out.push(m + perp * h);
    if h > 0.0 {
        out.push(m - perp * h);
    }
}

/// The y-extent of an intersection of annuli, from its boundary elements;
/// `None` when it is empty.
pub(crate) fn y_extent(shells: &[CircularShell]) -> Option<(Real, Real)> {
    let scale = shells
        .iter()
        .map(|s| s.outer + s.center.coords.abs().max())
        .fold(1.0, Real::max);
    let eps = 1e-12 * scale;
    let mut circles: Vec<(Point2, Real)> = Vec::with_capacity(2 * shells.len());
    for s in shells {
        circles.push((s.center, s.outer));
        if s.inner > 0.0 {
            circles.push((s.center, s.inner));
        }
    }
    let mut cands: Vec<Point2> =
        Vec::with_capacity(2 * circles.len() + circles.len() * circles.len());
    for &(c, r) in &circles {
        cands.push(Point2::new(c.x, c.y + r));
        cands.push(Point2::new(c.x, c.y - r));
    }
    for i in 0..circles.len() {
        for j in (i + 1)..circles.len() {
            circle_circle(
                circles[i].0,
                circles[i].1,
                circles[j].0,
                circles[j].1,
                &mut cands,
            );
        }
    }
    let mut lo = Real::INFINITY;
    let mut hi = Real::NEG_INFINITY;
    for p in &cands {
        if shells.iter().all(|s| s.contains_loose(p, eps)) {
            lo = lo.min(p.y);
            hi = hi.max(p.y);
        }
    }
    (lo <= hi).then_some((lo - eps, hi + eps))
}

/// The x-spans of row `y` inside all annuli, each widened by `eps`.
pub(crate) fn row_spans(
    shells: &[(Point2, Real, Real)],
    y: Real,
    eps: Real,
    buf: &mut Vec<(Real, Real)>,
    tmp: &mut Vec<(Real, Real)>,
) {
    buf.clear();
    buf.push((Real::NEG_INFINITY, Real::INFINITY));
    for &(c, ri, ro) in shells {
        let dy = y - c.y;
        let dy2 = dy * dy;
        if dy2 > (ro + eps) * (ro + eps) {
            buf.clear();
            return;
        }
        let wo = (ro * ro - dy2).max(0.0).sqrt() + eps;
        let mine: [(Real, Real); 2];
        let n;
        if ri > 0.0 && dy2 < ri * ri {
            let wi = ((ri * ri - dy2).sqrt() - eps).max(0.0);
            mine = [(c.x - wo, c.x - wi), (c.x + wi, c.x + wo)];
            n = 2;
        } else {
            mine = [(c.x - wo, c.x + wo), (0.0, 0.0)];
            n = 1;
        }
        intersect_intervals(buf, &mine[..n], tmp);
        std::mem::swap(buf, tmp);
        if buf.is_empty() {
            return;
        }
    }
}

/// Visit every lattice index inside all the annuli and the bounds, row by
/// row (increasing y, then x). Returns the work done.
pub fn scan_shells2(
    shells: &[CircularShell],
    lattice: &Lattice2,
    bounds: &IndexBox<2>,
    mut visit: impl FnMut([i64; 2]),
) -> ScanStats {
    let mut stats = ScanStats::default();
    let (ylo, yhi) = if shells.is_empty() {
        (Real::NEG_INFINITY, Real::INFINITY)
    } else {
        match y_extent(shells) {
            Some(e) => e,
            None => return stats,
        }
    };
    let (jmin, jmax) = index_range(
        ylo,
        yhi,
        lattice.spacing[1],
        lattice.origin[1],
        bounds.min[1],
        bounds.max[1],
    );
    let raw: Vec<(Point2, Real, Real)> = shells
        .iter()
        .map(|s| (s.center, s.inner, s.outer))
        .collect();
    let scale = shells
        .iter()
        .map(|s| s.outer + s.center.coords.abs().max())
        .fold(1.0, Real::max);
    let eps = 1e-12 * scale;
    let mut buf = Vec::with_capacity(8);
    let mut tmp = Vec::with_capacity(8);
    for j in jmin..=jmax {
        stats.rows += 1;
        let y = lattice.origin[1] + j as Real * lattice.spacing[1];
        row_spans(&raw, y, eps, &mut buf, &mut tmp);
        let (t, f) = walk_row(
            &buf,
            lattice.spacing[0],
            lattice.origin[0],
            bounds.min[0],
            bounds.max[0],
            |i| {
                let p = lattice.point([i, j]);
                if shells.iter().all(|s| s.contains(&p)) {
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

/// Brute force: test every index of the bounds (the reference for tests,
/// and the "no pruning" mode of the planners).
pub fn brute_force_shells2(
    shells: &[CircularShell],
    lattice: &Lattice2,
    bounds: &IndexBox<2>,
) -> Vec<[i64; 2]> {
    let mut out = Vec::new();
    for j in bounds.min[1]..=bounds.max[1] {
        for i in bounds.min[0]..=bounds.max[0] {
            let p = lattice.point([i, j]);
            if shells.iter().all(|s| s.contains(&p)) {
                out.push([i, j]);
            }
        }
    }
    out
}
