//! Half-planes and convex clipping.

use crate::math::{cross2, Point2, Real, Vector2};
use serde::{Deserialize, Serialize};

/// The closed half-plane `normal · p ≥ offset`; `normal` is a unit vector
/// pointing into the half-plane.
///
/// ```
/// use ics_core::geometry::HalfPlane2;
/// use ics_core::math::{Point2, Vector2};
/// let h = HalfPlane2::new(Vector2::new(0.0, 1.0), 1.0); // y ≥ 1
/// assert!(h.contains(&Point2::new(5.0, 1.0), 0.0));
/// assert!(!h.contains(&Point2::new(5.0, 0.5), 1e-9));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HalfPlane2 {
    /// Inward unit normal.
    pub normal: Vector2,
    /// Offset: the boundary is `normal · p = offset`.
    pub offset: Real,
}

impl HalfPlane2 {
    /// A half-plane from a (not necessarily unit) normal and offset; both are
    /// scaled so that the normal is a unit vector.
    pub fn new(normal: Vector2, offset: Real) -> Self {
        let n = normal.norm();
        HalfPlane2 {
            normal: normal / n,
            offset: offset / n,
        }
    }
    /// The half-plane to the left of the directed line `a → b`.
    pub fn left_of(a: &Point2, b: &Point2) -> Self {
        let d = b - a;
        let n = Vector2::new(-d.y, d.x);
        HalfPlane2::new(n, n.dot(&a.coords))
    }
    /// Signed distance of `p` to the boundary, positive inside.
    pub fn signed_distance(&self, p: &Point2) -> Real {
        self.normal.dot(&p.coords) - self.offset
    }
    /// Whether `p` is inside, allowing `tol` outside.
    pub fn contains(&self, p: &Point2, tol: Real) -> bool {
        self.signed_distance(p) >= -tol
    }
    /// The same half-plane with its boundary moved outward by `d`.
    pub fn grown(&self, d: Real) -> Self {
        HalfPlane2 {
            normal: self.normal,
            offset: self.offset - d,
        }
    }
}

/// Clip a convex polygon (vertices in counter-clockwise order) by a
/// half-plane (Sutherland–Hodgman). The result may have fewer than three
/// vertices when the intersection is empty or degenerate.
pub fn clip_polygon(poly: &[Point2], h: &HalfPlane2) -> Vec<Point2> {
    let n = poly.len();
    let mut out = Vec::with_capacity(n + 1);
    for i in 0..n {
        let a = poly[i];
        let b = poly[(i + 1) % n];
        let da = h.signed_distance(&a);
        let db = h.signed_distance(&b);
        if da >= 0.0 {
            out.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            let t = da / (da - db);
            out.push(a + (b - a) * t);
        }
    }
    out
}

/// The vertices (counter-clockwise) of the intersection of half-planes
/// within the square `|x|, |y| ≤ bound`. Empty when the intersection is
/// empty; it may be a degenerate polygon (a point or a segment repeated)
/// when the intersection has no interior.
pub fn polygon_from_halfplanes(hs: &[HalfPlane2], bound: Real) -> Vec<Point2> {
    let mut poly = vec![
        Point2::new(-bound, -bound),
        Point2::new(bound, -bound),
        Point2::new(bound, bound),
        Point2::new(-bound, bound),
    ];
    for h in hs {
        poly = clip_polygon(&poly, h);
        if poly.is_empty() {
            break;
        }
    }
    poly
}

/// Signed area of a polygon (positive when counter-clockwise).
pub(crate) fn signed_area(poly: &[Point2]) -> Real {
    let n = poly.len();
    let mut a = 0.0;
    for i in 0..n {
        a += cross2(&poly[i].coords, &poly[(i + 1) % n].coords);
    }
    0.5 * a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_square_from_halfplanes() {
        let hs = [
            HalfPlane2::new(Vector2::new(1.0, 0.0), 0.0),
            HalfPlane2::new(Vector2::new(-1.0, 0.0), -1.0),
            HalfPlane2::new(Vector2::new(0.0, 1.0), 0.0),
            HalfPlane2::new(Vector2::new(0.0, -1.0), -1.0),
        ];
        let p = polygon_from_halfplanes(&hs, 10.0);
        assert!((signed_area(&p) - 1.0).abs() < 1e-12);
        let empty = polygon_from_halfplanes(
            &[hs[0], HalfPlane2::new(Vector2::new(-1.0, 0.0), 1.0)],
            10.0,
        );
        assert!(empty.is_empty());
    }
}
