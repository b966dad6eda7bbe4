//! Lattice points in intersections of spherical shells.

use super::shells2::row_spans;
use super::{index_range, walk_row, IndexBox, Lattice3, ScanStats};
use crate::math::{Point2, Point3, Real, Vector3};
use serde::{Deserialize, Serialize};

/// The closed spherical shell `inner ≤ |p − center| ≤ outer`.
///
/// ```
/// use ics_core::lattice::{scan_shells3, SphericalShell, IndexBox, Lattice3};
/// use ics_core::math::Point3;
/// let s = SphericalShell::new(Point3::origin(), 0.0, 1.0);
/// let n = scan_shells3(&[s], &Lattice3::unit(), &IndexBox::symmetric(3), |_| {}).found;
/// assert_eq!(n, 7); // the origin and its six neighbours
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SphericalShell {
    /// Centre.
    pub center: Point3,
    /// Inner radius (0 for a ball).
    pub inner: Real,
    /// Outer radius.
    pub outer: Real,
}

impl SphericalShell {
    /// A shell; `inner` is clamped at 0.
    pub fn new(center: Point3, inner: Real, outer: Real) -> Self {
        SphericalShell {
            center,
            inner: inner.max(0.0),
            outer,
        }
    }
    /// The closed membership predicate `inner² ≤ |p − c|² ≤ outer²`.
    pub fn contains(&self, p: &Point3) -> bool {
        let d2 = (p - self.center).norm_squared();
        d2 >= self.inner * self.inner && d2 <= self.outer * self.outer
    }
    fn contains_loose(&self, p: &Point3, eps: Real) -> bool {
        let d = (p - self.center).norm();
        d >= self.inner - eps && d <= self.outer + eps
    }
    /// The z-intervals of the vertical line through `(x, y)` inside the
    /// shell (0, 1 or 2 intervals), each widened by `eps`.
    pub fn vertical_spans(&self, x: Real, y: Real, eps: Real) -> Vec<(Real, Real)> {
        let dx = x - self.center.x;
        let dy = y - self.center.y;
        let r2 = dx * dx + dy * dy;
        let ro2 = self.outer * self.outer;
        if r2 > (self.outer + eps) * (self.outer + eps) {
            return Vec::new();
        }
        let ho = (ro2 - r2).max(0.0).sqrt() + eps;
        let cz = self.center.z;
        let ri2 = self.inner * self.inner;
        if r2 < ri2 {
            let hi = ((ri2 - r2).sqrt() - eps).max(0.0);
            vec![(cz - ho, cz - hi), (cz + hi, cz + ho)]
        } else {
            vec![(cz - ho, cz + ho)]
        }
    }
}

/// Points where three spheres meet (0, 1 or 2).
fn three_spheres(s: [(Point3, Real); 3], out: &mut Vec<Point3>) {
    let (c1, r1) = s[0];
    let (c2, r2) = s[1];
    let (c3, r3) = s[2];
    let a = c2 - c1;
    let b = c3 - c1;
    let n = a.cross(&b);
    let n2 = n.norm_squared();
    if n2 < 1e-24 * a.norm_squared() * b.norm_squared() {
        return;
    }
    // Radical planes: 2 a·(p−c1) = r1² − r2² + |a|², 2 b·(p−c1) = r1² − r3² + |b|².
    let ka = 0.5 * (r1 * r1 - r2 * r2 + a.norm_squared());
    let kb = 0.5 * (r1 * r1 - r3 * r3 + b.norm_squared());
    // Point on the line: q = α a + β b with a·q = ka, b·q = kb.
    let aa = a.dot(&a);
    let ab = a.dot(&b);
    let bb = b.dot(&b);
    let det = aa * bb - ab * ab;
    let alpha = (ka * bb - kb * ab) / det;
    let beta = (kb * aa - ka * ab) / det;
    let q = a * alpha + b * beta;
    let h2 = r1 * r1 - q.norm_squared();
    if h2 < 0.0 {
        return;
    }
    let dir = n / n2.sqrt();
    let h = h2.sqrt();
    out.push(c1 + q + dir * h);
    if h > 0.0 {
        out.push(c1 + q - dir * h);
    }
}

/// The z-extent of an intersection of shells, from its boundary elements
/// (sphere poles, extremes of sphere–sphere circles, triple points).
fn z_extent(shells: &[SphericalShell]) -> Option<(Real, Real)> {
    let scale = shells
        .iter()
        .map(|s| s.outer + s.center.coords.abs().max())
        .fold(1.0, Real::max);
    let eps = 1e-12 * scale;
    let mut spheres: Vec<(Point3, Real)> = Vec::new();
    for s in shells {
        spheres.push((s.center, s.outer));
        if s.inner > 0.0 {
            spheres.push((s.center, s.inner));
        }
    }
    let mut cands: Vec<Point3> = Vec::new();
    let ez = Vector3::z();
    for &(c, r) in &spheres {
        cands.push(c + ez * r);
        cands.push(c - ez * r);
    }
    let m = spheres.len();
    for i in 0..m {
        for j in (i + 1)..m {
            let (c1, r1) = spheres[i];
            let (c2, r2) = spheres[j];
            let d = c2 - c1;
            let dist = d.norm();
            if dist == 0.0 || dist > r1 + r2 || dist < (r1 - r2).abs() {
                continue;
            }
            let u = d / dist;
            let a = (r1 * r1 - r2 * r2 + dist * dist) / (2.0 * dist);
            let rho = (r1 * r1 - a * a).max(0.0).sqrt();
            let center = c1 + u * a;
            let w = ez - u * u.z;
            let wn = w.norm();
            if wn > 1e-12 {
                let w = w / wn;
                cands.push(center + w * rho);
                cands.push(center - w * rho);
            } else {
                let w = crate::math::orthogonal_unit(&u);
                cands.push(center + w * rho);
            }
            for k in (j + 1)..m {
                three_spheres([spheres[i], spheres[j], spheres[k]], &mut cands);
            }
        }
    }
    let mut lo = Real::INFINITY;
    let mut hi = Real::NEG_INFINITY;
    for p in &cands {
        if shells.iter().all(|s| s.contains_loose(p, eps)) {
            lo = lo.min(p.z);
            hi = hi.max(p.z);
        }
    }
    (lo <= hi).then_some((lo - eps, hi + eps))
}

/// Visit every lattice index inside all the shells and the bounds, plane by
/// plane (increasing z), then row by row. Returns the work done.
pub fn scan_shells3(
    shells: &[SphericalShell],
    lattice: &Lattice3,
    bounds: &IndexBox<3>,
    mut visit: impl FnMut([i64; 3]),
) -> ScanStats {
    let mut stats = ScanStats::default();
    let (zlo, zhi) = if shells.is_empty() {
        (Real::NEG_INFINITY, Real::INFINITY)
    } else {
        match z_extent(shells) {
            Some(e) => e,
            None => return stats,
        }
    };
    let (kmin, kmax) = index_range(
        zlo,
        zhi,
        lattice.spacing[2],
        lattice.origin[2],
        bounds.min[2],
        bounds.max[2],
    );
    let scale = shells
        .iter()
        .map(|s| s.outer + s.center.coords.abs().max())
        .fold(1.0, Real::max);
    let eps = 1e-12 * scale;
    let mut slice: Vec<super::CircularShell> = Vec::with_capacity(shells.len());
    let mut raw: Vec<(Point2, Real, Real)> = Vec::with_capacity(shells.len());
    let mut buf = Vec::with_capacity(8);
    let mut tmp = Vec::with_capacity(8);
    for k in kmin..=kmax {
        stats.planes += 1;
        let z = lattice.origin[2] + k as Real * lattice.spacing[2];
        slice.clear();
        let mut empty = false;
        for s in shells {
            let dz = z - s.center.z;
            let dz2 = dz * dz;
            let ro = s.outer + eps;
            if dz2 > ro * ro {
                empty = true;
                break;
            }
            let r_out = (ro * ro - dz2).sqrt();
            let r_in = if dz2 < s.inner * s.inner {
                (s.inner * s.inner - dz2).sqrt()
            } else {
                0.0
            };
            slice.push(super::CircularShell::new(
                Point2::new(s.center.x, s.center.y),
                r_in,
                r_out,
            ));
        }
        if empty {
            continue;
        }
        let Some((ylo, yhi)) = super::shells2::y_extent(&slice) else {
            continue;
        };
        raw.clear();
        raw.extend(slice.iter().map(|s| (s.center, s.inner, s.outer)));
        let (jmin, jmax) = index_range(
            ylo,
            yhi,
            lattice.spacing[1],
            lattice.origin[1],
            bounds.min[1],
            bounds.max[1],
        );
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
                    let p = lattice.point([i, j, k]);
                    if shells.iter().all(|s| s.contains(&p)) {
                        visit([i, j, k]);
                        true
                    } else {
                        false
                    }
                },
            );
            stats.tested += t;
            stats.found += f;
        }
    }
    stats
}

/// Brute force: test every index of the bounds.
pub fn brute_force_shells3(
    shells: &[SphericalShell],
    lattice: &Lattice3,
    bounds: &IndexBox<3>,
) -> Vec<[i64; 3]> {
    let mut out = Vec::new();
    for k in bounds.min[2]..=bounds.max[2] {
        for j in bounds.min[1]..=bounds.max[1] {
            for i in bounds.min[0]..=bounds.max[0] {
                let p = lattice.point([i, j, k]);
                if shells.iter().all(|s| s.contains(&p)) {
                    out.push([i, j, k]);
                }
            }
        }
    }
    out
}
