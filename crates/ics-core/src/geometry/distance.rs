//! Distances between points, segments and faces (thesis §3.4.2, Fig. 3.4).
//!
//! The maximum distance between two convex faces is reached at a pair of
//! vertices. The minimum is zero when they intersect; otherwise it is
//! reached at a vertex–face, edge–edge or vertex–edge pair, and the
//! face–face and edge–face cases of Fig. 3.4 reduce to vertex–face.

use crate::math::{cross2, Point2, Point3, Real, Vector3};
use serde::{Deserialize, Serialize};

/// The range `[min, max]` of distances between a point of one set and a
/// point of another.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DistanceRange {
    /// Minimum distance (0 when the sets intersect).
    pub min: Real,
    /// Maximum distance.
    pub max: Real,
}

impl DistanceRange {
    /// The range widened by `eps` on both sides (min clamped at 0).
    pub fn widened(&self, eps: Real) -> DistanceRange {
        DistanceRange {
            min: (self.min - eps).max(0.0),
            max: self.max + eps,
        }
    }
}

/// Distance from `p` to the segment `[a, b]` in the plane.
pub fn point_segment_distance2(p: &Point2, a: &Point2, b: &Point2) -> Real {
    let ab = b - a;
    let l2 = ab.norm_squared();
    if l2 == 0.0 {
        return (p - a).norm();
    }
    let t = ((p - a).dot(&ab) / l2).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// Distance from `p` to the segment `[a, b]` in space.
pub fn point_segment_distance3(p: &Point3, a: &Point3, b: &Point3) -> Real {
    let ab = b - a;
    let l2 = ab.norm_squared();
    if l2 == 0.0 {
        return (p - a).norm();
    }
    let t = ((p - a).dot(&ab) / l2).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

/// Distance between the planar segments `[a, b]` and `[c, d]` (zero when
/// they intersect).
pub fn segment_segment_distance2(a: &Point2, b: &Point2, c: &Point2, d: &Point2) -> Real {
    let o = |p: &Point2, q: &Point2, r: &Point2| cross2(&(q - p), &(r - p));
    let d1 = o(a, b, c);
    let d2 = o(a, b, d);
    let d3 = o(c, d, a);
    let d4 = o(c, d, b);
    if ((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0))
        && ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0))
    {
        return 0.0;
    }
    point_segment_distance2(a, c, d)
        .min(point_segment_distance2(b, c, d))
        .min(point_segment_distance2(c, a, b))
        .min(point_segment_distance2(d, a, b))
}

/// Distance between the segments `[p1, q1]` and `[p2, q2]` in space
/// (closest points of two segments, clamped parametrization).
pub fn segment_segment_distance3(p1: &Point3, q1: &Point3, p2: &Point3, q2: &Point3) -> Real {
    let d1 = q1 - p1;
    let d2 = q2 - p2;
    let r = p1 - p2;
    let a = d1.norm_squared();
    let e = d2.norm_squared();
    let f = d2.dot(&r);
    let eps = 1e-300;
    let (s, t);
    if a <= eps && e <= eps {
        return r.norm();
    }
    if a <= eps {
        s = 0.0;
        t = (f / e).clamp(0.0, 1.0);
    } else {
        let c = d1.dot(&r);
        if e <= eps {
            t = 0.0;
            s = (-c / a).clamp(0.0, 1.0);
        } else {
            let b = d1.dot(&d2);
            let denom = a * e - b * b;
            let mut s0 = if denom > 1e-14 * a * e {
                ((b * f - c * e) / denom).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let mut t0 = (b * s0 + f) / e;
            if t0 < 0.0 {
                t0 = 0.0;
                s0 = (-c / a).clamp(0.0, 1.0);
            } else if t0 > 1.0 {
                t0 = 1.0;
                s0 = ((b - c) / a).clamp(0.0, 1.0);
            }
            s = s0;
            t = t0;
        }
    }
    let c1 = p1 + d1 * s;
    let c2 = p2 + d2 * t;
    let mut best = (c1 - c2).norm();
    // Guard against the parallel case: endpoint distances are exact.
    best = best
        .min(point_segment_distance3(p1, p2, q2))
        .min(point_segment_distance3(q1, p2, q2))
        .min(point_segment_distance3(p2, p1, q1))
        .min(point_segment_distance3(q2, p1, q1));
    best
}

/// Distance from `p` to a convex planar face given by its vertex loop and
/// unit normal (either orientation).
pub fn point_face_distance(p: &Point3, face: &[Point3], normal: &Vector3) -> Real {
    let h = normal.dot(&(p - face[0]));
    let q = p - normal * h;
    if inside_face(&q, face, normal) {
        return h.abs();
    }
    (0..face.len())
        .map(|k| point_segment_distance3(p, &face[k], &face[(k + 1) % face.len()]))
        .fold(Real::INFINITY, Real::min)
}

/// Whether the point `q` of the face plane is inside the convex loop
/// (either orientation of the loop relative to `normal`).
fn inside_face(q: &Point3, face: &[Point3], normal: &Vector3) -> bool {
    let n = face.len();
    let mut pos = false;
    let mut neg = false;
    for k in 0..n {
        let a = face[k];
        let b = face[(k + 1) % n];
        let s = (b - a).cross(&(q - a)).dot(normal);
        let scale = (b - a).norm() * 1e-12 * (1.0 + (q - a).norm());
        if s > scale {
            pos = true;
        } else if s < -scale {
            neg = true;
        }
    }
    !(pos && neg)
}

/// Whether the segment `[a, b]` meets the convex face.
fn segment_hits_face(a: &Point3, b: &Point3, face: &[Point3], normal: &Vector3) -> bool {
    let da = normal.dot(&(a - face[0]));
    let db = normal.dot(&(b - face[0]));
    if (da > 0.0 && db > 0.0) || (da < 0.0 && db < 0.0) || da == db {
        return false;
    }
    let t = da / (da - db);
    let q = a + (b - a) * t;
    inside_face(&q, face, normal)
}

/// The range of distances between a point of face `a` and a point of face
/// `b` (convex planar vertex loops with unit normals `na`, `nb`), as in
/// §3.4.2. The maximum is attained at a pair of vertices; the minimum at a
/// vertex–face or edge–edge pair, or is zero when the faces intersect.
///
/// ```
/// use ics_core::geometry::face_face_distance_range;
/// use ics_core::math::{Point3, Vector3};
/// let sq = |z: f64| vec![
///     Point3::new(0.0, 0.0, z), Point3::new(1.0, 0.0, z),
///     Point3::new(1.0, 1.0, z), Point3::new(0.0, 1.0, z),
/// ];
/// let r = face_face_distance_range(&sq(0.0), &Vector3::z(), &sq(2.0), &Vector3::z());
/// assert!((r.min - 2.0).abs() < 1e-12);
/// assert!((r.max - 6f64.sqrt()).abs() < 1e-12);
/// ```
pub fn face_face_distance_range(
    a: &[Point3],
    na: &Vector3,
    b: &[Point3],
    nb: &Vector3,
) -> DistanceRange {
    let mut max: Real = 0.0;
    for p in a {
        for q in b {
            max = max.max((p - q).norm());
        }
    }
    let mut min = Real::INFINITY;
    for p in a {
        min = min.min(point_face_distance(p, b, nb));
    }
    for q in b {
        min = min.min(point_face_distance(q, a, na));
    }
    for i in 0..a.len() {
        let (p1, q1) = (a[i], a[(i + 1) % a.len()]);
        if segment_hits_face(&p1, &q1, b, nb) {
            min = 0.0;
        }
        for j in 0..b.len() {
            let (p2, q2) = (b[j], b[(j + 1) % b.len()]);
            min = min.min(segment_segment_distance3(&p1, &q1, &p2, &q2));
        }
    }
    for j in 0..b.len() {
        if segment_hits_face(&b[j], &b[(j + 1) % b.len()], a, na) {
            min = 0.0;
        }
    }
    DistanceRange { min, max }
}

/// The range of distances between two convex polygons in the plane
/// (vertex loops of either orientation): zero minimum when they overlap.
pub fn polygon_polygon_distance_range2(a: &[Point2], b: &[Point2]) -> DistanceRange {
    let mut max: Real = 0.0;
    for p in a {
        for q in b {
            max = max.max((p - q).norm());
        }
    }
    let inside = |p: &Point2, poly: &[Point2]| -> bool {
        if poly.len() < 3 {
            return false;
        }
        let mut pos = false;
        let mut neg = false;
        for k in 0..poly.len() {
            let s = cross2(&(poly[(k + 1) % poly.len()] - poly[k]), &(p - poly[k]));
            if s > 0.0 {
                pos = true;
            } else if s < 0.0 {
                neg = true;
            }
        }
        !(pos && neg)
    };
    if a.iter().any(|p| inside(p, b)) || b.iter().any(|q| inside(q, a)) {
        return DistanceRange { min: 0.0, max };
    }
    let mut min = Real::INFINITY;
    for i in 0..a.len() {
        for j in 0..b.len() {
            min = min.min(segment_segment_distance2(
                &a[i],
                &a[(i + 1) % a.len()],
                &b[j],
                &b[(j + 1) % b.len()],
            ));
        }
    }
    DistanceRange { min, max }
}

/// The range of distances between the projections of faces `a` and `b`
/// onto the plane orthogonal to the unit vector `dir` (for the gripper,
/// the vertical projections: §4.3.2.2).
pub fn projected_face_distance_range(a: &[Point3], b: &[Point3], dir: &Vector3) -> DistanceRange {
    let u = crate::math::orthogonal_unit(dir);
    let v = dir.cross(&u);
    let proj = |ps: &[Point3]| -> Vec<Point2> {
        ps.iter()
            .map(|p| Point2::new(p.coords.dot(&u), p.coords.dot(&v)))
            .collect()
    };
    polygon_polygon_distance_range2(&proj(a), &proj(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    fn sample_face(face: &[Point3], rng: &mut SplitMix64) -> Point3 {
        // Random convex combination of the vertices.
        let w: Vec<f64> = face.iter().map(|_| rng.next_f64().powi(3)).collect();
        let s: f64 = w.iter().sum();
        let mut p = Vector3::zeros();
        for (q, wi) in face.iter().zip(&w) {
            p += q.coords * (*wi / s);
        }
        Point3::from(p)
    }

    fn random_triangle(rng: &mut SplitMix64, c: Vector3) -> (Vec<Point3>, Vector3) {
        let pts: Vec<Point3> = (0..3)
            .map(|_| {
                Point3::from(
                    c + Vector3::new(
                        rng.uniform(-1.0, 1.0),
                        rng.uniform(-1.0, 1.0),
                        rng.uniform(-1.0, 1.0),
                    ),
                )
            })
            .collect();
        let n = (pts[1] - pts[0]).cross(&(pts[2] - pts[0])).normalize();
        (pts, n)
    }

    #[test]
    fn face_distance_range_bounds_samples() {
        let mut rng = SplitMix64::new(11);
        for _ in 0..200 {
            let off = Vector3::new(
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
            );
            let (a, na) = random_triangle(&mut rng, Vector3::zeros());
            let (b, nb) = random_triangle(&mut rng, off);
            let r = face_face_distance_range(&a, &na, &b, &nb);
            let mut lo = f64::INFINITY;
            let mut hi: f64 = 0.0;
            for _ in 0..4000 {
                let p = sample_face(&a, &mut rng);
                let q = sample_face(&b, &mut rng);
                let d = (p - q).norm();
                lo = lo.min(d);
                hi = hi.max(d);
                assert!(d >= r.min - 1e-9 && d <= r.max + 1e-9);
            }
            // The sampled extremes approach the computed ones.
            assert!(lo - r.min < 0.25, "min {} vs sampled {}", r.min, lo);
            assert!(r.max - hi < 0.25);
        }
    }

    #[test]
    fn crossing_faces_have_zero_min() {
        let a = vec![
            Point3::new(-1.0, -1.0, 0.0),
            Point3::new(1.0, -1.0, 0.0),
            Point3::new(0.0, 1.0, 0.0),
        ];
        let b = vec![
            Point3::new(0.0, 0.0, -1.0),
            Point3::new(0.0, 0.2, 1.0),
            Point3::new(0.0, -0.2, 1.0),
        ];
        let r = face_face_distance_range(&a, &Vector3::z(), &b, &Vector3::x());
        assert_eq!(r.min, 0.0);
    }

    #[test]
    fn segment_distance_known_cases() {
        let d = segment_segment_distance3(
            &Point3::new(0.0, 0.0, 0.0),
            &Point3::new(1.0, 0.0, 0.0),
            &Point3::new(0.5, 1.0, 1.0),
            &Point3::new(0.5, -1.0, 1.0),
        );
        assert!((d - 1.0).abs() < 1e-12);
        let d2 = segment_segment_distance3(
            &Point3::new(0.0, 0.0, 0.0),
            &Point3::new(1.0, 0.0, 0.0),
            &Point3::new(2.0, 0.0, 0.0),
            &Point3::new(3.0, 0.0, 0.0),
        );
        assert!((d2 - 1.0).abs() < 1e-12);
    }
}
