//! Canonical solids and polygons: the geometry behind the built-in part
//! library of `ics-io`, available here so that algorithm crates and their
//! tests need no I/O.

use crate::geometry::{convex_hull3, ConvexPolygon, ConvexPolyhedron};
use crate::math::{Point2, Point3, Real};
use crate::tolerances::Tolerances;

/// Edge length of the built-in tetrahedron (grid pitches).
pub const TETRAHEDRON_EDGE: Real = 4.0;
/// Size of the built-in 10-face solid (grid pitches).
pub const DECAHEDRON_SIZE: Real = 4.0;
/// Edge length of the built-in cube (grid pitches).
pub const CUBE_EDGE: Real = 3.0;

/// The built-in tetrahedron (`ics part show tetrahedron`): regular, edge
/// [`TETRAHEDRON_EDGE`].
pub fn builtin_tetrahedron() -> ConvexPolyhedron {
    regular_tetrahedron(TETRAHEDRON_EDGE)
}

/// The built-in 10-face solid (`ics part show decahedron`).
pub fn builtin_decahedron() -> ConvexPolyhedron {
    decahedron(DECAHEDRON_SIZE)
}

/// The built-in cube (`ics part show cube`).
pub fn builtin_cube() -> ConvexPolyhedron {
    cube(CUBE_EDGE)
}

/// A regular tetrahedron with the given edge length, resting on its face 0
/// (the face in the plane z = 0), centroid above the origin.
///
/// ```
/// use ics_core::shapes::regular_tetrahedron;
/// let t = regular_tetrahedron(2.0);
/// assert_eq!(t.face_count(), 4);
/// assert!((t.normal(0).z - 1.0).abs() < 1e-12); // face 0 is the bottom
/// ```
pub fn regular_tetrahedron(edge: Real) -> ConvexPolyhedron {
    let a = edge;
    let r = a / 3f64.sqrt(); // circumradius of the base triangle
    let h = a * (2.0f64 / 3.0).sqrt();
    let v = vec![
        Point3::new(r, 0.0, 0.0),
        Point3::new(-r / 2.0, a / 2.0, 0.0),
        Point3::new(-r / 2.0, -a / 2.0, 0.0),
        Point3::new(0.0, 0.0, h),
    ];
    // Counter-clockwise seen from outside.
    let f = vec![vec![0, 2, 1], vec![0, 1, 3], vec![1, 2, 3], vec![2, 0, 3]];
    ConvexPolyhedron::new(v, f, &Tolerances::default()).expect("regular tetrahedron is valid")
}

/// An axis-aligned cube with the given edge length, with one corner at the
/// origin. Faces: 0 bottom (z = 0), 1 top, 2 front (y = 0), 3 back,
/// 4 left (x = 0), 5 right.
pub fn cube(edge: Real) -> ConvexPolyhedron {
    let s = edge;
    let v: Vec<Point3> = (0..8)
        .map(|i| {
            Point3::new(
                s * (i & 1) as Real,
                s * ((i >> 1) & 1) as Real,
                s * ((i >> 2) & 1) as Real,
            )
        })
        .collect();
    let f = vec![
        vec![0, 2, 3, 1],
        vec![4, 5, 7, 6],
        vec![0, 1, 5, 4],
        vec![2, 6, 7, 3],
        vec![0, 4, 6, 2],
        vec![1, 3, 7, 5],
    ];
    ConvexPolyhedron::new(v, f, &Tolerances::default()).expect("cube is valid")
}

/// The 10-face test solid: an irregular pentagonal bipyramid (7 vertices,
/// 15 edges, 10 triangular faces), scaled so that its equator spans about
/// `size`. The vertices are fixed, so results are reproducible. The thesis
/// does not give its 10-face polyhedron (Fig. 4.6); this one is generic
/// (no two faces parallel, no three normals coplanar).
pub fn decahedron(size: Real) -> ConvexPolyhedron {
    let s = size / 2.0;
    let eq = [
        (1.00, 0.00, 0.05),
        (0.35, 0.92, -0.10),
        (-0.78, 0.66, 0.08),
        (-0.86, -0.52, -0.04),
        (0.22, -0.98, 0.12),
    ];
    let mut pts: Vec<Point3> = eq
        .iter()
        .map(|&(x, y, z)| Point3::new(s * x, s * y, s * z))
        .collect();
    pts.push(Point3::new(s * 0.12, s * -0.08, s * 0.95));
    pts.push(Point3::new(s * -0.10, s * 0.15, s * -0.82));
    let p = convex_hull3(&pts, &Tolerances::default()).expect("bipyramid is valid");
    // Translate so that it sits above z = 0 with its centroid over the origin.
    let c = p.centroid();
    let zmin = p
        .vertices()
        .iter()
        .map(|v| v.z)
        .fold(Real::INFINITY, Real::min);
    p.transformed(
        &crate::math::Matrix3::identity(),
        &crate::math::Vector3::new(-c.x, -c.y, -zmin),
    )
}

/// An equilateral triangle with the given side, centred at the origin,
/// one edge (edge 0) horizontal at the bottom.
pub fn equilateral_triangle(side: Real) -> ConvexPolygon {
    let r = side / 3f64.sqrt();
    ConvexPolygon::regular(3, r, -5.0 * std::f64::consts::PI / 6.0)
}

/// An irregular convex quadrilateral (a "kite-like" plate), about `size`
/// across, centred on its centroid.
pub fn irregular_quadrilateral(size: Real) -> ConvexPolygon {
    let s = size / 2.0;
    let v = [(-1.0, -0.7), (1.1, -0.45), (0.65, 0.85), (-0.8, 0.6)];
    ConvexPolygon::new(
        v.iter().map(|&(x, y)| Point2::new(s * x, s * y)).collect(),
        &Tolerances::default(),
    )
    .expect("quadrilateral is valid")
    .centered()
}

/// An irregular convex pentagon, about `size` across, centred on its
/// centroid.
pub fn irregular_pentagon(size: Real) -> ConvexPolygon {
    let s = size / 2.0;
    let v = [
        (-0.9, -0.6),
        (0.5, -0.95),
        (1.05, 0.1),
        (0.35, 0.9),
        (-0.75, 0.55),
    ];
    ConvexPolygon::new(
        v.iter().map(|&(x, y)| Point2::new(s * x, s * y)).collect(),
        &Tolerances::default(),
    )
    .expect("pentagon is valid")
    .centered()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn catalogue_solids_are_valid() {
        let t = regular_tetrahedron(1.0);
        assert!((t.volume() - 1.0 / (6.0 * 2f64.sqrt())).abs() < 1e-12);
        let d = decahedron(4.0);
        assert_eq!(d.face_count(), 10);
        assert_eq!(d.vertices().len(), 7);
        // No two faces parallel.
        for a in 0..10 {
            for b in (a + 1)..10 {
                assert!(d.normal(a).cross(&d.normal(b)).norm() > 1e-3);
            }
        }
        let tri = equilateral_triangle(1.0);
        assert!((tri.edge_length(0) - 1.0).abs() < 1e-12);
        assert!(tri.edge_normal(0).y > 0.999);
        assert!(irregular_quadrilateral(1.0).area() > 0.0);
        assert!(irregular_pentagon(1.0).area() > 0.0);
    }
}
