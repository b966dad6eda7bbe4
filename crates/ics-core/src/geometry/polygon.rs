//! Convex polygons (the parts of chapters 5–7 and the faces of polyhedra).

use super::halfplane::{signed_area, HalfPlane2};
use crate::error::GeometryError;
use crate::math::{cross2, Iso2, Point2, Real, Vector2};
use crate::tolerances::Tolerances;
use serde::{Deserialize, Serialize};

/// A strictly convex polygon with vertices in counter-clockwise order.
///
/// Edge `k` runs from vertex `k` to vertex `k + 1` (mod n). Its inward unit
/// normal is [`edge_normal`](Self::edge_normal) and its supporting line is
/// `normal · p = offset` ([`edge_halfplane`](Self::edge_halfplane)); the
/// polygon is the intersection of the half-planes `normal · p ≥ offset`.
///
/// ```
/// use ics_core::geometry::ConvexPolygon;
/// use ics_core::math::Point2;
/// use ics_core::Tolerances;
/// let sq = ConvexPolygon::new(
///     vec![Point2::new(0.0, 0.0), Point2::new(2.0, 0.0), Point2::new(2.0, 2.0), Point2::new(0.0, 2.0)],
///     &Tolerances::default(),
/// ).unwrap();
/// assert_eq!(sq.area(), 4.0);
/// assert_eq!(sq.edge_normal(0), nalgebra::Vector2::new(0.0, 1.0));
/// let big = sq.grown(1.0);
/// assert!((big.area() - 16.0).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConvexPolygon {
    vertices: Vec<Point2>,
}

impl ConvexPolygon {
    /// Validate and build a polygon, in O(n). Rejects fewer than three
    /// vertices, non-finite or out-of-range coordinates (docs/json.md),
    /// repeated vertices, zero area, self-intersection (a bowtie), clockwise
    /// order, collinear vertices and non-convexity, each with its own error
    /// naming the vertex or edges.
    ///
    /// A closed polygon whose every corner turns left and whose total
    /// turning is 2π is simple and convex (docs/theory.md, "Convexity in
    /// linear time"); only a failure costs more, to name the culprit.
    ///
    /// ```
    /// use ics_core::geometry::ConvexPolygon;
    /// use ics_core::math::Point2;
    /// use ics_core::{GeometryError, Tolerances};
    /// let p = |x, y| Point2::new(x, y);
    /// let bowtie = vec![p(0.0, 0.0), p(1.0, 1.0), p(1.0, 0.0), p(0.0, 1.0)];
    /// assert!(matches!(ConvexPolygon::new(bowtie, &Tolerances::default()), Err(GeometryError::SelfIntersecting { .. })));
    /// let flat = vec![p(0.0, 0.0), p(1.0, 0.0), p(2.0, 0.0), p(2.0, 1.0), p(0.0, 1.0)];
    /// assert!(matches!(ConvexPolygon::new(flat, &Tolerances::default()), Err(GeometryError::CollinearVertex { vertex: 1, .. })));
    /// ```
    pub fn new(vertices: Vec<Point2>, tol: &Tolerances) -> Result<Self, GeometryError> {
        let n = vertices.len();
        if n < 3 {
            return Err(GeometryError::TooFew {
                what: "vertices",
                found: n,
                needed: 3,
            });
        }
        let scale = super::scale::bbox_diagonal2(&vertices);
        super::scale::check_range(
            vertices
                .iter()
                .enumerate()
                .flat_map(|(i, v)| [(i, v.x), (i, v.y)]),
            scale,
        )?;
        let lt = tol.length_at(scale);
        if let Some((a, b)) = super::weld::first_coincident2(&vertices, lt) {
            return Err(GeometryError::DuplicateVertex { a, b });
        }
        // Corners: the distance of each vertex from the chord of its
        // neighbours (positive for a left turn) and the turning angle.
        let mut turning = 0.0;
        let mut all_left = true;
        for k in 0..n {
            let a = vertices[(k + n - 1) % n];
            let b = vertices[k];
            let c = vertices[(k + 1) % n];
            let (u, w) = (b - a, c - b);
            let cr = cross2(&u, &w);
            turning += cr.atan2(u.dot(&w));
            let chord = (c - a).norm();
            let d = if chord > 0.0 { cr / chord } else { 0.0 };
            if d <= lt {
                all_left = false;
            }
        }
        let area = signed_area(&vertices);
        if all_left && area > 0.0 && (turning - 2.0 * std::f64::consts::PI).abs() < 1e-6 {
            return Ok(ConvexPolygon { vertices });
        }
        Err(diagnose_polygon(&vertices, lt, area))
    }

    /// Build from vertices known to be valid (used internally after
    /// transformations that preserve validity).
    pub(crate) fn from_valid(vertices: Vec<Point2>) -> Self {
        ConvexPolygon { vertices }
    }

    /// A regular polygon with `n` vertices on a circle of radius `r`
    /// centred at the origin, the first vertex at angle `phase`.
    pub fn regular(n: usize, r: Real, phase: Real) -> Self {
        assert!(n >= 3 && r > 0.0, "regular polygon needs n >= 3 and r > 0");
        let vs = (0..n)
            .map(|k| {
                let t = phase + 2.0 * std::f64::consts::PI * k as Real / n as Real;
                Point2::new(r * t.cos(), r * t.sin())
            })
            .collect();
        ConvexPolygon { vertices: vs }
    }

    /// The vertices, counter-clockwise.
    pub fn vertices(&self) -> &[Point2] {
        &self.vertices
    }
    /// Number of vertices (= number of edges).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }
    /// Always false: a valid polygon has at least three vertices.
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }
    /// Vertex `k` (mod n).
    pub fn vertex(&self, k: usize) -> Point2 {
        self.vertices[k % self.len()]
    }
    /// The endpoints of edge `k`.
    pub fn edge(&self, k: usize) -> (Point2, Point2) {
        (self.vertex(k), self.vertex(k + 1))
    }
    /// Length of edge `k`.
    pub fn edge_length(&self, k: usize) -> Real {
        let (a, b) = self.edge(k);
        (b - a).norm()
    }
    /// The inward unit normal of edge `k`.
    pub fn edge_normal(&self, k: usize) -> Vector2 {
        let (a, b) = self.edge(k);
        let d = (b - a).normalize();
        Vector2::new(-d.y, d.x)
    }
    /// The supporting half-plane of edge `k` (containing the polygon).
    pub fn edge_halfplane(&self, k: usize) -> HalfPlane2 {
        let n = self.edge_normal(k);
        HalfPlane2 {
            normal: n,
            offset: n.dot(&self.vertex(k).coords),
        }
    }
    /// All edge half-planes.
    pub fn halfplanes(&self) -> Vec<HalfPlane2> {
        (0..self.len()).map(|k| self.edge_halfplane(k)).collect()
    }
    /// The area.
    pub fn area(&self) -> Real {
        signed_area(&self.vertices)
    }
    /// The area centroid.
    pub fn centroid(&self) -> Point2 {
        let n = self.len();
        let mut c = Vector2::zeros();
        let mut a = 0.0;
        for i in 0..n {
            let p = self.vertices[i].coords;
            let q = self.vertices[(i + 1) % n].coords;
            let w = cross2(&p, &q);
            a += w;
            c += (p + q) * w;
        }
        Point2::from(c / (3.0 * a))
    }
    /// The largest distance between two vertices.
    pub fn diameter(&self) -> Real {
        diameter2(&self.vertices)
    }
    /// Whether `p` is inside or on the boundary, allowing `tol` outside.
    pub fn contains(&self, p: &Point2, tol: Real) -> bool {
        (0..self.len()).all(|k| self.edge_halfplane(k).contains(p, tol))
    }
    /// Signed distance to the boundary: negative inside (minus the distance
    /// to the nearest edge line), positive outside (the Euclidean distance).
    pub fn signed_distance(&self, p: &Point2) -> Real {
        let inside = (0..self.len())
            .map(|k| self.edge_halfplane(k).signed_distance(p))
            .fold(Real::INFINITY, Real::min);
        if inside >= 0.0 {
            -inside
        } else {
            (0..self.len())
                .map(|k| {
                    let (a, b) = self.edge(k);
                    super::distance::point_segment_distance2(p, &a, &b)
                })
                .fold(Real::INFINITY, Real::min)
        }
    }
    /// The polygon with every edge line moved outward by `r` (the object
    /// "grown by the finger radius"; corners are mitred, which is exact for
    /// contacts on edges).
    pub fn grown(&self, r: Real) -> ConvexPolygon {
        let n = self.len();
        let vs = (0..n)
            .map(|k| {
                let a = -self.edge_normal((k + n - 1) % n);
                let b = -self.edge_normal(k);
                self.vertices[k] + (a + b) * (r / (1.0 + a.dot(&b)))
            })
            .collect();
        ConvexPolygon { vertices: vs }
    }
    /// The polygon moved by a rigid motion.
    pub fn transformed(&self, iso: &Iso2) -> ConvexPolygon {
        ConvexPolygon {
            vertices: self.vertices.iter().map(|v| iso * v).collect(),
        }
    }
    /// The polygon translated so that its area centroid is at the origin.
    pub fn centered(&self) -> ConvexPolygon {
        let c = self.centroid().coords;
        ConvexPolygon::from_valid(self.vertices.iter().map(|v| v - c).collect())
    }
}

/// Why a polygon that failed the linear-time test is invalid, in the order
/// a user can act on: self-intersection, zero area, collinear vertices,
/// clockwise order, then the first reflex corner.
fn diagnose_polygon(vs: &[Point2], lt: Real, area: Real) -> GeometryError {
    let n = vs.len();
    // Self-intersection: two non-adjacent edges that cross (O(n²), only on
    // this error path, and only for polygons a person could have typed).
    if n <= 5000 {
        for a in 0..n {
            for b in (a + 2)..n {
                if a == 0 && b == n - 1 {
                    continue;
                }
                let (p, q) = (vs[a], vs[(a + 1) % n]);
                let (r, s) = (vs[b], vs[(b + 1) % n]);
                if super::distance::segment_segment_distance2(&p, &q, &r, &s) <= lt {
                    return GeometryError::SelfIntersecting { a, b };
                }
            }
        }
    }
    let scale = super::scale::bbox_diagonal2(vs);
    if area.abs() <= lt * scale {
        return GeometryError::ZeroArea;
    }
    for k in 0..n {
        let a = vs[(k + n - 1) % n];
        let c = vs[(k + 1) % n];
        let chord = c - a;
        let d = cross2(&(vs[k] - a), &chord).abs() / chord.norm().max(Real::MIN_POSITIVE);
        if d <= lt {
            return GeometryError::CollinearVertex {
                vertex: k,
                distance: d,
            };
        }
    }
    if area < 0.0 {
        return GeometryError::Clockwise;
    }
    // A right turn at vertex k: vertex k + 1 lies outside the line of the
    // edge k − 1 (from vertex k − 1 to vertex k).
    for k in 0..n {
        let a = vs[(k + n - 1) % n];
        let b = vs[k];
        let c = vs[(k + 1) % n];
        let h = HalfPlane2::left_of(&a, &b);
        let d = h.signed_distance(&c);
        if d < 0.0 {
            return GeometryError::NonConvex {
                face: (k + n - 1) % n,
                vertex: (k + 1) % n,
                distance: -d,
            };
        }
    }
    // Left turns everywhere but turning 4π or more: it winds twice.
    GeometryError::SelfIntersecting { a: 0, b: 0 }
}

pub(crate) fn diameter2(vs: &[Point2]) -> Real {
    let mut d: Real = 0.0;
    for i in 0..vs.len() {
        for j in (i + 1)..vs.len() {
            d = d.max((vs[i] - vs[j]).norm());
        }
    }
    d
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tol() -> Tolerances {
        Tolerances::default()
    }

    #[test]
    fn rejects_bad_polygons() {
        let p = |x: f64, y: f64| Point2::new(x, y);
        assert!(matches!(
            ConvexPolygon::new(vec![p(0.0, 0.0), p(1.0, 0.0)], &tol()),
            Err(GeometryError::TooFew { .. })
        ));
        assert!(matches!(
            ConvexPolygon::new(vec![p(0.0, 0.0), p(0.0, 1.0), p(1.0, 0.0)], &tol()),
            Err(GeometryError::Clockwise)
        ));
        assert!(matches!(
            ConvexPolygon::new(vec![p(0.0, 0.0), p(1.0, 0.0), p(f64::NAN, 1.0)], &tol()),
            Err(GeometryError::NonFinite { index: 2 })
        ));
        assert!(matches!(
            ConvexPolygon::new(
                vec![
                    p(0.0, 0.0),
                    p(2.0, 0.0),
                    p(1.0, 0.5),
                    p(2.0, 2.0),
                    p(0.0, 2.0)
                ],
                &tol()
            ),
            Err(GeometryError::NonConvex { .. })
        ));
        assert!(matches!(
            ConvexPolygon::new(vec![p(0.0, 0.0), p(1.0, 0.0), p(2.0, 0.0)], &tol()),
            Err(GeometryError::ZeroArea)
        ));
        assert!(matches!(
            ConvexPolygon::new(
                vec![p(0.0, 0.0), p(1.0, 0.0), p(1.0, 0.0), p(0.0, 1.0)],
                &tol()
            ),
            Err(GeometryError::DuplicateVertex { .. })
        ));
    }

    #[test]
    fn grown_triangle_has_offset_edges() {
        let t = ConvexPolygon::regular(3, 1.0, 0.3);
        let g = t.grown(0.25);
        for k in 0..3 {
            let h0 = t.edge_halfplane(k);
            let h1 = g.edge_halfplane(k);
            assert!((h0.normal - h1.normal).norm() < 1e-12);
            assert!((h0.offset - h1.offset - 0.25).abs() < 1e-12);
        }
        let c = t.centroid();
        assert!(c.coords.norm() < 1e-12);
        assert!((t.signed_distance(&c) + 0.5).abs() < 1e-12);
    }
}
