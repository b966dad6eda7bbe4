//! Spatial convex hull (incremental), used to build random and catalogue
//! polyhedra.

use super::mesh::merge_coplanar_faces;
use super::polyhedron::ConvexPolyhedron;
use crate::error::GeometryError;
use crate::math::{Point3, Real, Vector3};
use crate::tolerances::Tolerances;

/// The convex hull of points in space, with coplanar triangles merged into
/// polygonal faces. Fails when the points are (nearly) coplanar.
///
/// ```
/// use ics_core::geometry::convex_hull3;
/// use ics_core::math::Point3;
/// use ics_core::Tolerances;
/// let mut pts: Vec<Point3> = (0..8)
///     .map(|i| Point3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64))
///     .collect();
/// pts.push(Point3::new(0.5, 0.5, 0.5)); // interior, dropped
/// let cube = convex_hull3(&pts, &Tolerances::default()).unwrap();
/// assert_eq!(cube.face_count(), 6);
/// assert_eq!(cube.vertices().len(), 8);
/// ```
pub fn convex_hull3(
    points: &[Point3],
    tol: &Tolerances,
) -> Result<ConvexPolyhedron, GeometryError> {
    let n = points.len();
    if n < 4 {
        return Err(GeometryError::TooFew {
            what: "vertices",
            found: n,
            needed: 4,
        });
    }
    let scale = super::polyhedron::diameter3(points).max(1e-300);
    let eps = tol.length_at(scale) * 10.0;
    // Initial tetrahedron.
    let i0 = 0;
    let i1 = (0..n)
        .max_by(|&a, &b| {
            (points[a] - points[i0])
                .norm()
                .total_cmp(&(points[b] - points[i0]).norm())
        })
        .expect("n >= 4");
    let d01 = points[i1] - points[i0];
    let line_dist = |k: usize| d01.cross(&(points[k] - points[i0])).norm() / d01.norm();
    let i2 = (0..n)
        .max_by(|&a, &b| line_dist(a).total_cmp(&line_dist(b)))
        .expect("n >= 4");
    if line_dist(i2) <= eps {
        return Err(GeometryError::DegenerateFace { face: 0 });
    }
    let nrm = d01.cross(&(points[i2] - points[i0])).normalize();
    let plane_dist = |k: usize| nrm.dot(&(points[k] - points[i0]));
    let i3 = (0..n)
        .max_by(|&a, &b| plane_dist(a).abs().total_cmp(&plane_dist(b).abs()))
        .expect("n >= 4");
    if plane_dist(i3).abs() <= eps {
        return Err(GeometryError::DegenerateFace { face: 0 });
    }
    let mut faces: Vec<[usize; 3]> = if plane_dist(i3) < 0.0 {
        vec![[i0, i1, i2], [i0, i3, i1], [i1, i3, i2], [i2, i3, i0]]
    } else {
        vec![[i0, i2, i1], [i0, i1, i3], [i1, i2, i3], [i2, i0, i3]]
    };
    let outward = |f: &[usize; 3]| -> (Vector3, Real) {
        let a = points[f[0]];
        let nn = (points[f[1]] - a).cross(&(points[f[2]] - a));
        let nn = nn / nn.norm();
        (nn, nn.dot(&a.coords))
    };
    for k in 0..n {
        if k == i0 || k == i1 || k == i2 || k == i3 {
            continue;
        }
        let p = points[k];
        let visible: Vec<bool> = faces
            .iter()
            .map(|f| {
                let (nn, o) = outward(f);
                nn.dot(&p.coords) - o > eps
            })
            .collect();
        if !visible.iter().any(|&v| v) {
            continue;
        }
        // Horizon: directed edges of visible faces whose reverse belongs to
        // a hidden face.
        let mut edge_vis = std::collections::HashMap::new();
        for (fi, f) in faces.iter().enumerate() {
            for e in 0..3 {
                edge_vis.insert((f[e], f[(e + 1) % 3]), visible[fi]);
            }
        }
        let mut new_faces: Vec<[usize; 3]> = Vec::new();
        for (fi, f) in faces.iter().enumerate() {
            if !visible[fi] {
                new_faces.push(*f);
                continue;
            }
            for e in 0..3 {
                let (a, b) = (f[e], f[(e + 1) % 3]);
                if edge_vis.get(&(b, a)) == Some(&false) {
                    new_faces.push([a, b, k]);
                }
            }
        }
        faces = new_faces;
    }
    let tris: Vec<Vec<usize>> = faces.iter().map(|f| f.to_vec()).collect();
    Ok(merge_coplanar_faces(points, &tris, tol)?.polyhedron)
}
