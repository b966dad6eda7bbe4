//! Planar convex hull.

use crate::math::{cross2, Point2, Real};

/// The convex hull of planar points, counter-clockwise, without collinear
/// points (Andrew's monotone chain). Points within `tol` of a hull edge's
/// line are dropped. Returns fewer than three points when all points are
/// (nearly) collinear.
///
/// ```
/// use ics_core::geometry::convex_hull2;
/// use ics_core::math::Point2;
/// let pts = [
///     Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(0.5, 0.2),
///     Point2::new(1.0, 1.0), Point2::new(0.0, 1.0), Point2::new(0.5, 0.0),
/// ];
/// let h = convex_hull2(&pts, 1e-12);
/// assert_eq!(h.len(), 4);
/// ```
pub fn convex_hull2(points: &[Point2], tol: Real) -> Vec<Point2> {
    let mut pts: Vec<Point2> = points.to_vec();
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup_by(|a, b| (*a - *b).norm() <= tol);
    if pts.len() < 3 {
        return pts;
    }
    let turn = |o: &Point2, a: &Point2, b: &Point2| -> Real {
        let ab = b - a;
        let len = ab.norm().max((a - o).norm()).max(1e-300);
        cross2(&(a - o), &(b - o)) / len
    };
    let mut lower: Vec<Point2> = Vec::new();
    for p in &pts {
        while lower.len() >= 2 && turn(&lower[lower.len() - 2], &lower[lower.len() - 1], p) <= tol {
            lower.pop();
        }
        lower.push(*p);
    }
    let mut upper: Vec<Point2> = Vec::new();
    for p in pts.iter().rev() {
        while upper.len() >= 2 && turn(&upper[upper.len() - 2], &upper[upper.len() - 1], p) <= tol {
            upper.pop();
        }
        upper.push(*p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}
