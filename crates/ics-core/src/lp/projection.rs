//! Projection of a polytope onto a coordinate plane by support queries
//! (the "contour tracking" family of methods cited in §3.4.1): each new
//! hull edge of the projection is confirmed or split by one LP.

use super::{DenseSimplex, LinearProgram, LpOutcome};
use crate::math::{Point2, Real, Vector2};

/// The projection of a polytope onto a coordinate plane.
#[derive(Clone, Debug, PartialEq)]
pub enum Projection2 {
    /// The polytope is empty.
    Empty,
    /// The projection is a single point.
    Point(Point2),
    /// The projection is a segment.
    Segment(Point2, Point2),
    /// A convex polygon, vertices counter-clockwise.
    Polygon(Vec<Point2>),
}

impl Projection2 {
    /// The vertices (0 to n of them).
    pub fn vertices(&self) -> Vec<Point2> {
        match self {
            Projection2::Empty => vec![],
            Projection2::Point(p) => vec![*p],
            Projection2::Segment(a, b) => vec![*a, *b],
            Projection2::Polygon(v) => v.clone(),
        }
    }
}

/// Project the feasible set of `lp` (its objective is ignored) onto the
/// plane of variables `(i, j)`. `tol` is the length below which a support
/// point counts as already on the current hull. Returns `None` when the
/// projection is unbounded or the solver fails.
///
/// ```
/// use ics_core::lp::{project_polytope, Cmp, LinearProgram, Projection2};
/// // The unit cube in (x, y, z), cut by x + y + z ≤ 2, projected on (x, y):
/// // the square with the corner (1, 1) kept (z can be 0), so 4 vertices.
/// let mut lp = LinearProgram::new(3);
/// for i in 0..3 { lp.set_bounds(i, 0.0, 1.0); }
/// lp.add(vec![(0, 1.0), (1, 1.0), (2, 1.0)], Cmp::Le, 2.0);
/// let p = project_polytope(&lp, 0, 1, 1e-9).unwrap();
/// assert_eq!(p.vertices().len(), 4);
/// ```
pub fn project_polytope(lp: &LinearProgram, i: usize, j: usize, tol: Real) -> Option<Projection2> {
    let n = lp.num_vars();
    // One phase 1; every support query restarts from the last basis.
    let mut solver = DenseSimplex::new(lp);
    let mut support = |d: Vector2| -> Option<Option<Point2>> {
        let mut c = vec![0.0; n];
        c[i] = d.x;
        c[j] = d.y;
        match solver.optimize(&c, true) {
            LpOutcome::Optimal { x, .. } => Some(Some(Point2::new(x[i], x[j]))),
            LpOutcome::Infeasible => Some(None),
            _ => None,
        }
    };
    let first = match support(Vector2::x())? {
        None => return Some(Projection2::Empty),
        Some(p) => p,
    };
    let mut pts = vec![first];
    for d in [Vector2::y(), -Vector2::x(), -Vector2::y()] {
        if let Some(p) = support(d)? {
            if pts.iter().all(|q| (q - p).norm() > tol) {
                pts.push(p);
            }
        }
    }
    // Order counter-clockwise around the mean; drop collinear duplicates.
    let mut hull = crate::geometry::convex_hull2(&pts, tol);
    if hull.len() == 1 {
        // All four extremes coincide: check the diagonal directions too.
        for d in [Vector2::new(1.0, 1.0), Vector2::new(1.0, -1.0)] {
            let p = support(d.normalize())??;
            if (p - hull[0]).norm() > tol {
                hull.push(p);
            }
        }
        if hull.len() == 1 {
            return Some(Projection2::Point(hull[0]));
        }
        hull = crate::geometry::convex_hull2(&hull, tol);
    }
    if hull.len() == 2 {
        let (a, b) = (hull[0], hull[1]);
        let e = (b - a).normalize();
        let nrm = Vector2::new(-e.y, e.x);
        let p = support(nrm)??;
        let m = support(-nrm)??;
        let mut cand = vec![a, b];
        if nrm.dot(&(p - a)) > tol {
            cand.push(p);
        }
        if -nrm.dot(&(m - a)) > tol {
            cand.push(m);
        }
        if cand.len() == 2 {
            return Some(Projection2::Segment(a, b));
        }
        hull = crate::geometry::convex_hull2(&cand, tol);
    }
    // Refine edges until each is confirmed by a support query.
    let mut k = 0;
    let mut guard = 0;
    while k < hull.len() {
        guard += 1;
        if guard > 10_000 {
            return None;
        }
        let a = hull[k];
        let b = hull[(k + 1) % hull.len()];
        let e = b - a;
        let len = e.norm();
        if len <= tol {
            hull.remove((k + 1) % hull.len());
            continue;
        }
        let out = Vector2::new(e.y, -e.x) / len; // outward for a CCW hull
        let p = support(out)??;
        if out.dot(&(p - a)) > tol {
            hull.insert(k + 1, p);
        } else {
            k += 1;
        }
    }
    Some(Projection2::Polygon(hull))
}
