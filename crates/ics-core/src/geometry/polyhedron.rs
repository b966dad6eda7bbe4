//! Convex polyhedra (the parts of chapters 3 and 4).

use super::polygon::ConvexPolygon;
use crate::error::GeometryError;
use crate::math::{Matrix3, Point2, Point3, Real, Vector3};
use crate::tolerances::Tolerances;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// The plane `normal · p = offset`; `normal` is the inward unit normal of a
/// face, so the solid lies in `normal · p ≥ offset`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plane3 {
    /// Inward unit normal.
    pub normal: Vector3,
    /// Offset.
    pub offset: Real,
}

impl Plane3 {
    /// Signed distance of `p` from the plane, positive on the solid's side.
    pub fn signed_distance(&self, p: &Point3) -> Real {
        self.normal.dot(&p.coords) - self.offset
    }
    /// The plane moved outward (away from the solid) by `r`.
    pub fn grown(&self, r: Real) -> Plane3 {
        Plane3 {
            normal: self.normal,
            offset: self.offset - r,
        }
    }
}

/// An orthonormal frame attached to a face: `origin` is its first vertex,
/// `u` runs along its first edge, `v = outward × u`, and `normal` is the
/// inward normal. In `(u, v)` coordinates the face's vertices are
/// counter-clockwise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct FaceFrame {
    /// The face's first vertex.
    pub origin: Point3,
    /// First in-plane axis.
    pub u: Vector3,
    /// Second in-plane axis.
    pub v: Vector3,
    /// Inward unit normal.
    pub normal: Vector3,
}

impl FaceFrame {
    /// In-plane coordinates `(u, v)` of a point (its projection on the plane).
    pub fn to_local(&self, p: &Point3) -> Point2 {
        let d = p - self.origin;
        Point2::new(d.dot(&self.u), d.dot(&self.v))
    }
    /// The point of the plane with in-plane coordinates `q`.
    pub fn to_world(&self, q: &Point2) -> Point3 {
        self.origin + self.u * q.x + self.v * q.y
    }
}

/// A convex polyhedron: vertices, faces as vertex loops that are
/// counter-clockwise seen from outside, and for each face its inward unit
/// normal and plane offset (`normal · p = offset` on the face).
///
/// ```
/// use ics_core::shapes;
/// let cube = shapes::cube(2.0);
/// assert_eq!(cube.face_count(), 6);
/// assert!((cube.volume() - 8.0).abs() < 1e-12);
/// // Every face normal points into the solid.
/// let c = cube.centroid();
/// for f in 0..6 {
///     assert!(cube.plane(f).signed_distance(&c) > 0.0);
/// }
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ConvexPolyhedron {
    vertices: Vec<Point3>,
    faces: Vec<Vec<usize>>,
    normals: Vec<Vector3>,
    offsets: Vec<Real>,
}

impl ConvexPolyhedron {
    /// Validate and build a polyhedron.
    ///
    /// Checks, in order: counts, finite coordinates, indices, repeated
    /// vertices, degenerate and non-planar faces, duplicate faces, that the
    /// mesh is closed and consistently oriented (every directed edge once,
    /// with its reverse in another face), convexity (every vertex on the
    /// inner side of every face plane), coplanar faces, and unused vertices.
    pub fn new(
        vertices: Vec<Point3>,
        faces: Vec<Vec<usize>>,
        tol: &Tolerances,
    ) -> Result<Self, GeometryError> {
        let nv = vertices.len();
        if nv < 4 {
            return Err(GeometryError::TooFew {
                what: "vertices",
                found: nv,
                needed: 4,
            });
        }
        if faces.len() < 4 {
            return Err(GeometryError::TooFew {
                what: "faces",
                found: faces.len(),
                needed: 4,
            });
        }
        for (i, v) in vertices.iter().enumerate() {
            if !(v.x.is_finite() && v.y.is_finite() && v.z.is_finite()) {
                return Err(GeometryError::NonFinite { index: i });
            }
        }
        for (fi, f) in faces.iter().enumerate() {
            for &vi in f {
                if vi >= nv {
                    return Err(GeometryError::BadIndex {
                        face: fi,
                        vertex: vi,
                        count: nv,
                    });
                }
            }
        }
        let scale = diameter3(&vertices);
        let lt = tol.length_at(scale);
        for i in 0..nv {
            for j in (i + 1)..nv {
                if (vertices[i] - vertices[j]).norm() <= lt {
                    return Err(GeometryError::DuplicateVertex { a: i, b: j });
                }
            }
        }
        let mut normals = Vec::with_capacity(faces.len());
        let mut offsets = Vec::with_capacity(faces.len());
        for (fi, f) in faces.iter().enumerate() {
            if f.len() < 3 {
                return Err(GeometryError::DegenerateFace { face: fi });
            }
            let mut sorted = f.clone();
            sorted.sort_unstable();
            if sorted.windows(2).any(|w| w[0] == w[1]) {
                return Err(GeometryError::DegenerateFace { face: fi });
            }
            let newell = newell_normal(&vertices, f);
            let area = 0.5 * newell.norm();
            if area <= lt * scale {
                return Err(GeometryError::DegenerateFace { face: fi });
            }
            let inward = -newell / newell.norm();
            let centroid = f
                .iter()
                .fold(Vector3::zeros(), |acc, &i| acc + vertices[i].coords)
                / f.len() as Real;
            let offset = inward.dot(&centroid);
            let deviation = f
                .iter()
                .map(|&i| (inward.dot(&vertices[i].coords) - offset).abs())
                .fold(0.0, Real::max);
            if deviation > lt {
                return Err(GeometryError::NonPlanarFace {
                    face: fi,
                    deviation,
                });
            }
            normals.push(inward);
            offsets.push(offset);
        }
        // Duplicate faces (same vertex set).
        let mut seen: HashMap<Vec<usize>, usize> = HashMap::new();
        for (fi, f) in faces.iter().enumerate() {
            let mut key = f.clone();
            key.sort_unstable();
            if let Some(&prev) = seen.get(&key) {
                return Err(GeometryError::DuplicateFace { a: prev, b: fi });
            }
            seen.insert(key, fi);
        }
        // Closed, consistently oriented, manifold.
        let mut directed: HashMap<(usize, usize), usize> = HashMap::new();
        for (fi, f) in faces.iter().enumerate() {
            for k in 0..f.len() {
                let e = (f[k], f[(k + 1) % f.len()]);
                if directed.insert(e, fi).is_some() {
                    return Err(GeometryError::NonManifold { a: e.0, b: e.1 });
                }
            }
        }
        let mut edges: Vec<&(usize, usize)> = directed.keys().collect();
        edges.sort_unstable();
        for e in edges {
            if !directed.contains_key(&(e.1, e.0)) {
                return Err(GeometryError::OpenMesh { a: e.0, b: e.1 });
            }
        }
        // Convexity.
        for fi in 0..faces.len() {
            for (vi, v) in vertices.iter().enumerate() {
                let d = normals[fi].dot(&v.coords) - offsets[fi];
                if d < -lt {
                    return Err(GeometryError::NonConvex {
                        face: fi,
                        vertex: vi,
                        distance: -d,
                    });
                }
            }
        }
        // Each face polygon must itself be strictly convex.
        let poly = ConvexPolyhedron {
            vertices,
            faces,
            normals,
            offsets,
        };
        for fi in 0..poly.faces.len() {
            let frame = poly.face_frame(fi);
            let pts: Vec<Point2> = poly.faces[fi]
                .iter()
                .map(|&i| frame.to_local(&poly.vertices[i]))
                .collect();
            if let Err(e) = ConvexPolygon::new(pts, tol) {
                return Err(match e {
                    GeometryError::NonConvex {
                        vertex, distance, ..
                    } => GeometryError::NonConvex {
                        face: fi,
                        vertex: poly.faces[fi][vertex],
                        distance,
                    },
                    _ => GeometryError::DegenerateFace { face: fi },
                });
            }
        }
        // Coplanar faces.
        for a in 0..poly.faces.len() {
            for b in (a + 1)..poly.faces.len() {
                if (poly.normals[a] - poly.normals[b]).norm() <= tol.angle.max(1e-12) * 10.0
                    && (poly.offsets[a] - poly.offsets[b]).abs() <= lt
                {
                    return Err(GeometryError::CoplanarFaces { a, b });
                }
            }
        }
        let mut used = vec![false; poly.vertices.len()];
        for f in &poly.faces {
            for &i in f {
                used[i] = true;
            }
        }
        if let Some(i) = used.iter().position(|u| !u) {
            return Err(GeometryError::UnusedVertex { index: i });
        }
        Ok(poly)
    }

    /// The vertices.
    pub fn vertices(&self) -> &[Point3] {
        &self.vertices
    }
    /// Vertex `i`.
    pub fn vertex(&self, i: usize) -> Point3 {
        self.vertices[i]
    }
    /// The faces, as vertex loops counter-clockwise seen from outside.
    pub fn faces(&self) -> &[Vec<usize>] {
        &self.faces
    }
    /// Vertex indices of face `f`.
    pub fn face(&self, f: usize) -> &[usize] {
        &self.faces[f]
    }
    /// Number of faces.
    pub fn face_count(&self) -> usize {
        self.faces.len()
    }
    /// Inward unit normal of face `f`.
    pub fn normal(&self, f: usize) -> Vector3 {
        self.normals[f]
    }
    /// All inward unit normals.
    pub fn normals(&self) -> &[Vector3] {
        &self.normals
    }
    /// Plane offset of face `f` (`normal · p = offset` on the face).
    pub fn offset(&self, f: usize) -> Real {
        self.offsets[f]
    }
    /// The plane of face `f`.
    pub fn plane(&self, f: usize) -> Plane3 {
        Plane3 {
            normal: self.normals[f],
            offset: self.offsets[f],
        }
    }
    /// The vertex positions of face `f`, in loop order.
    pub fn face_vertices(&self, f: usize) -> Vec<Point3> {
        self.faces[f].iter().map(|&i| self.vertices[i]).collect()
    }
    /// The vertices of face `f` translated outward by `r`: the locus of the
    /// centre of a sphere of radius `r` touching the face ("growing the
    /// object by the radius and shrinking the sphere to its centre").
    pub fn grown_face_vertices(&self, f: usize, r: Real) -> Vec<Point3> {
        let shift = -self.normals[f] * r;
        self.faces[f]
            .iter()
            .map(|&i| self.vertices[i] + shift)
            .collect()
    }
    /// The planes of all faces moved outward by `r`.
    pub fn grown_planes(&self, r: Real) -> Vec<Plane3> {
        (0..self.face_count())
            .map(|f| self.plane(f).grown(r))
            .collect()
    }
    /// The frame of face `f` (see [`FaceFrame`]).
    pub fn face_frame(&self, f: usize) -> FaceFrame {
        let vs = &self.faces[f];
        let origin = self.vertices[vs[0]];
        let n = self.normals[f];
        let e = self.vertices[vs[1]] - origin;
        let u = (e - n * n.dot(&e)).normalize();
        let v = (-n).cross(&u);
        FaceFrame {
            origin,
            u,
            v,
            normal: n,
        }
    }
    /// Face `f` as a planar polygon in its [`FaceFrame`] coordinates.
    pub fn face_polygon(&self, f: usize) -> ConvexPolygon {
        let frame = self.face_frame(f);
        ConvexPolygon::from_valid(
            self.faces[f]
                .iter()
                .map(|&i| frame.to_local(&self.vertices[i]))
                .collect(),
        )
    }
    /// Area of face `f`.
    pub fn face_area(&self, f: usize) -> Real {
        0.5 * newell_normal(&self.vertices, &self.faces[f]).norm()
    }
    /// Vertex average of face `f`.
    pub fn face_center(&self, f: usize) -> Point3 {
        let vs = &self.faces[f];
        Point3::from(
            vs.iter()
                .fold(Vector3::zeros(), |acc, &i| acc + self.vertices[i].coords)
                / vs.len() as Real,
        )
    }
    /// Whether the point `p` of face `f`'s plane lies inside the face,
    /// allowing `tol` outside its edges ("edges count").
    pub fn face_contains(&self, f: usize, p: &Point3, tol: Real) -> bool {
        let n = self.normals[f];
        let vs = &self.faces[f];
        (0..vs.len()).all(|k| {
            let a = self.vertices[vs[k]];
            let b = self.vertices[vs[(k + 1) % vs.len()]];
            // Inward edge normal within the face plane: outward-face-normal × edge.
            let m = (-n).cross(&(b - a)).normalize();
            m.dot(&(p - a)) >= -tol
        })
    }
    /// Signed distance of `p` to the boundary: negative inside (minus the
    /// depth below the nearest face plane), positive outside (the Euclidean
    /// distance to the solid).
    pub fn signed_distance(&self, p: &Point3) -> Real {
        let depth = (0..self.face_count())
            .map(|f| self.plane(f).signed_distance(p))
            .fold(Real::INFINITY, Real::min);
        if depth >= 0.0 {
            return -depth;
        }
        (0..self.face_count())
            .map(|f| {
                super::distance::point_face_distance(p, &self.face_vertices(f), &self.normals[f])
            })
            .fold(Real::INFINITY, Real::min)
    }
    /// Whether `p` is inside or on the boundary, allowing `tol` outside.
    pub fn contains(&self, p: &Point3, tol: Real) -> bool {
        (0..self.face_count()).all(|f| self.plane(f).signed_distance(p) >= -tol)
    }
    /// Largest distance between two vertices.
    pub fn diameter(&self) -> Real {
        diameter3(&self.vertices)
    }
    /// Volume.
    pub fn volume(&self) -> Real {
        let mut v = 0.0;
        for f in &self.faces {
            let a = self.vertices[f[0]].coords;
            for k in 1..f.len() - 1 {
                let b = self.vertices[f[k]].coords;
                let c = self.vertices[f[k + 1]].coords;
                v += a.dot(&b.cross(&c));
            }
        }
        v / 6.0
    }
    /// The volume centroid.
    pub fn centroid(&self) -> Point3 {
        let mut v = 0.0;
        let mut c = Vector3::zeros();
        for f in &self.faces {
            let a = self.vertices[f[0]].coords;
            for k in 1..f.len() - 1 {
                let b = self.vertices[f[k]].coords;
                let d = self.vertices[f[k + 1]].coords;
                let w = a.dot(&b.cross(&d));
                v += w;
                c += (a + b + d) * w;
            }
        }
        Point3::from(c / (4.0 * v))
    }
    /// The undirected edges `(a, b)` with `a < b`, each with its two faces.
    pub fn edges(&self) -> Vec<((usize, usize), (usize, usize))> {
        let mut directed: HashMap<(usize, usize), usize> = HashMap::new();
        for (fi, f) in self.faces.iter().enumerate() {
            for k in 0..f.len() {
                directed.insert((f[k], f[(k + 1) % f.len()]), fi);
            }
        }
        let mut out: Vec<_> = directed
            .iter()
            .filter(|((a, b), _)| a < b)
            .map(|(&(a, b), &fa)| ((a, b), (fa, directed[&(b, a)])))
            .collect();
        out.sort_unstable();
        out
    }
    /// The polyhedron placed by `pose` (`p ↦ R p + t`). Faces keep their
    /// indices.
    pub fn placed(&self, pose: &crate::math::Pose3) -> ConvexPolyhedron {
        self.transformed(&pose.rotation, &pose.translation)
    }

    /// The polyhedron moved by `p ↦ r p + t` (`r` a rotation).
    pub fn transformed(&self, r: &Matrix3, t: &Vector3) -> ConvexPolyhedron {
        let vertices: Vec<Point3> = self
            .vertices
            .iter()
            .map(|p| Point3::from(r * p.coords + t))
            .collect();
        let normals: Vec<Vector3> = self.normals.iter().map(|n| r * n).collect();
        let offsets = (0..self.faces.len())
            .map(|f| normals[f].dot(&vertices[self.faces[f][0]].coords))
            .collect();
        ConvexPolyhedron {
            vertices,
            faces: self.faces.clone(),
            normals,
            offsets,
        }
    }
    /// The polyhedron scaled uniformly about the origin.
    pub fn scaled(&self, s: Real) -> ConvexPolyhedron {
        assert!(s > 0.0, "scale factor must be positive");
        ConvexPolyhedron {
            vertices: self.vertices.iter().map(|p| p * s).collect(),
            faces: self.faces.clone(),
            normals: self.normals.clone(),
            offsets: self.offsets.iter().map(|o| o * s).collect(),
        }
    }
}

/// Newell's normal of a vertex loop (length = twice the area; direction
/// outward for a loop counter-clockwise seen from outside).
pub(crate) fn newell_normal(vs: &[Point3], f: &[usize]) -> Vector3 {
    let mut n = Vector3::zeros();
    for k in 0..f.len() {
        let a = vs[f[k]];
        let b = vs[f[(k + 1) % f.len()]];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    n
}

pub(crate) fn diameter3(vs: &[Point3]) -> Real {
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
    use crate::shapes;

    fn t() -> Tolerances {
        Tolerances::default()
    }

    fn cube_data() -> (Vec<Point3>, Vec<Vec<usize>>) {
        let c = shapes::cube(1.0);
        (c.vertices().to_vec(), c.faces().to_vec())
    }

    #[test]
    fn detects_open_mesh() {
        let (v, mut f) = cube_data();
        f.pop();
        assert!(matches!(
            ConvexPolyhedron::new(v, f, &t()),
            Err(GeometryError::OpenMesh { .. })
        ));
    }

    #[test]
    fn detects_duplicate_face() {
        let (v, mut f) = cube_data();
        let dup = f[0].clone();
        f.push(dup);
        assert!(matches!(
            ConvexPolyhedron::new(v, f, &t()),
            Err(GeometryError::DuplicateFace { .. })
        ));
    }

    #[test]
    fn detects_nonconvex() {
        // An L-shaped prism.
        let l = [
            (0.0, 0.0),
            (2.0, 0.0),
            (2.0, 1.0),
            (1.0, 1.0),
            (1.0, 2.0),
            (0.0, 2.0),
        ];
        let mut vs = Vec::new();
        for z in [0.0, 1.0] {
            for &(x, y) in &l {
                vs.push(Point3::new(x, y, z));
            }
        }
        let mut fs: Vec<Vec<usize>> = vec![(0..6).rev().collect(), (6..12).collect()];
        for k in 0..6 {
            let k1 = (k + 1) % 6;
            fs.push(vec![k, k1, k1 + 6, k + 6]);
        }
        let e = ConvexPolyhedron::new(vs, fs, &t());
        assert!(matches!(e, Err(GeometryError::NonConvex { .. })), "{e:?}");
    }

    #[test]
    fn detects_inconsistent_winding() {
        let (v, mut f) = cube_data();
        f[2].reverse();
        assert!(matches!(
            ConvexPolyhedron::new(v, f, &t()),
            Err(GeometryError::NonManifold { .. })
        ));
    }

    #[test]
    fn detects_nan_and_degenerate() {
        let (mut v, f) = cube_data();
        v[3].y = f64::NAN;
        assert!(matches!(
            ConvexPolyhedron::new(v, f.clone(), &t()),
            Err(GeometryError::NonFinite { index: 3 })
        ));
        let (v, mut f) = cube_data();
        f[0] = vec![f[0][0], f[0][1], f[0][1]];
        assert!(matches!(
            ConvexPolyhedron::new(v, f, &t()),
            Err(GeometryError::DegenerateFace { face: 0 })
        ));
    }

    #[test]
    fn signed_distance_and_frames() {
        let c = shapes::cube(2.0);
        let p = Point3::new(2.0, 0.0, 0.0) + c.centroid().coords;
        assert!((c.signed_distance(&p) - 1.0).abs() < 1e-12);
        assert!((c.signed_distance(&c.centroid()) + 1.0).abs() < 1e-12);
        for f in 0..c.face_count() {
            let fr = c.face_frame(f);
            assert!(fr.u.cross(&fr.v).dot(&(-fr.normal)) > 0.999);
            let poly = c.face_polygon(f);
            assert!(poly.area() > 0.0, "face polygon must be counter-clockwise");
            assert!((poly.area() - c.face_area(f)).abs() < 1e-12);
        }
    }
}
