//! Convex polyhedra (the parts of chapters 3 and 4).

use super::edges::EdgeIndex;
use super::polygon::ConvexPolygon;
use crate::error::GeometryError;
use crate::math::{Matrix3, Point2, Point3, Real, Vector3};
use crate::tolerances::Tolerances;
use serde::{Deserialize, Serialize};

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
    /// Validate and build a polyhedron, in O(n log n) for n vertex
    /// references.
    ///
    /// Checks, in order: counts, finite coordinates in the accepted range
    /// (docs/json.md), indices, repeated vertices, degenerate, non-planar
    /// and non-convex faces, duplicate faces, that the mesh is closed and
    /// consistently oriented (every directed edge once, with its reverse in
    /// another face), unused vertices, then convexity by local tests:
    /// every edge convex (and not folded), no two neighbouring faces
    /// coplanar, the face angles at every vertex summing to less than 2π,
    /// and the surface connected with Euler characteristic 2. A closed
    /// surface that is locally convex everywhere and strictly convex
    /// somewhere bounds a convex body (docs/theory.md, "Convexity in linear
    /// time"); the test suite checks this against the direct test (every
    /// vertex on the inner side of every face plane) on random meshes.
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
        let scale = super::scale::bbox_diagonal3(&vertices);
        super::scale::check_range(
            vertices
                .iter()
                .enumerate()
                .flat_map(|(i, v)| [(i, v.x), (i, v.y), (i, v.z)]),
            scale,
        )?;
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
        let lt = tol.length_at(scale);
        if let Some((a, b)) = super::weld::first_coincident3(&vertices, lt) {
            return Err(GeometryError::DuplicateVertex { a, b });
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
            if 2.0 * area <= lt * longest_edge(&vertices, f) {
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
        if let Some((a, b)) = first_duplicate_face(&faces) {
            return Err(GeometryError::DuplicateFace { a, b });
        }
        // Closed, consistently oriented, manifold.
        let directed =
            EdgeIndex::new(nv, &faces).map_err(|(a, b)| GeometryError::NonManifold { a, b })?;
        for (a, b, _) in directed.iter() {
            if directed.face(b, a).is_none() {
                return Err(GeometryError::OpenMesh { a, b });
            }
        }
        let mut used = vec![false; nv];
        for f in &faces {
            for &i in f {
                used[i] = true;
            }
        }
        if let Some(i) = used.iter().position(|u| !u) {
            return Err(GeometryError::UnusedVertex { index: i });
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
        poly.check_local_convexity(&directed, lt, scale, tol)?;
        Ok(poly)
    }

    /// The local convexity tests of [`ConvexPolyhedron::new`] (edges,
    /// vertices, topology), each O(1) per edge or face corner.
    fn check_local_convexity(
        &self,
        directed: &EdgeIndex,
        lt: Real,
        scale: Real,
        tol: &Tolerances,
    ) -> Result<(), GeometryError> {
        // Edges: for the edge a→b of face fa (inward normal n_a), face fb on
        // the other side extends from the edge along l_b = n_b × e; the
        // edge is convex when that direction goes to the inner side of fa's
        // plane, n_a · l_b > 0, measured over the part's size.
        for (a, b, fa) in directed.iter() {
            if a > b {
                continue;
            }
            let fb = directed.face(b, a).expect("closed mesh");
            let (na, nb) = (self.normals[fa], self.normals[fb]);
            let e = self.vertices[b] - self.vertices[a];
            let sine = na.dot(&nb.cross(&e)) / e.norm();
            if na.dot(&nb) > 1.0 - tol.angle.max(1e-12) * 10.0 && sine.abs() * scale <= lt {
                return Err(GeometryError::CoplanarFaces {
                    a: fa.min(fb),
                    b: fa.max(fb),
                });
            }
            if sine * scale < -lt || na.dot(&nb) < -1.0 + 1e-12 {
                // Name a vertex of fb beyond fa's plane (the farthest).
                let (vertex, d) = self.faces[fb]
                    .iter()
                    .map(|&i| (i, self.plane(fa).signed_distance(&self.vertices[i])))
                    .min_by(|x, y| x.1.total_cmp(&y.1))
                    .expect("a face has vertices");
                return Err(GeometryError::NonConvex {
                    face: fa,
                    vertex,
                    distance: (-d).max(0.0),
                });
            }
        }
        // Vertices: the face angles around each vertex sum to less than 2π.
        let mut angle = vec![0.0; self.vertices.len()];
        for f in &self.faces {
            let n = f.len();
            for k in 0..n {
                let p = self.vertices[f[(k + n - 1) % n]];
                let v = self.vertices[f[k]];
                let q = self.vertices[f[(k + 1) % n]];
                let (u, w) = (p - v, q - v);
                angle[f[k]] += u.cross(&w).norm().atan2(u.dot(&w));
            }
        }
        if let Some(v) = angle
            .iter()
            .position(|&s| s >= 2.0 * std::f64::consts::PI - 1e-9)
        {
            return Err(GeometryError::NotConvexSurface {
                reason: format!(
                    "the faces around vertex {v} turn through {:.1}° (a convex corner turns less than 360°)",
                    angle[v].to_degrees()
                ),
            });
        }
        // Topology: one component, Euler characteristic 2 (a sphere).
        let nf = self.faces.len();
        let mut parent: Vec<usize> = (0..nf).collect();
        fn find(p: &mut [usize], mut i: usize) -> usize {
            while p[i] != i {
                p[i] = p[p[i]];
                i = p[i];
            }
            i
        }
        for (a, b, x) in directed.iter() {
            let y = directed.face(b, a).expect("closed mesh");
            let (rx, ry) = (find(&mut parent, x), find(&mut parent, y));
            if rx != ry {
                parent[rx.max(ry)] = rx.min(ry);
            }
        }
        let components = (0..nf).filter(|&f| find(&mut parent, f) == f).count();
        if components != 1 {
            return Err(GeometryError::NotConvexSurface {
                reason: format!("the faces form {components} separate surfaces"),
            });
        }
        let euler = self.vertices.len() as i64 - (directed.len() / 2) as i64 + nf as i64;
        if euler != 2 {
            return Err(GeometryError::NotConvexSurface {
                reason: format!(
                    "the surface has Euler characteristic {euler}, not 2 (it has handles)"
                ),
            });
        }
        Ok(())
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
        let directed = EdgeIndex::new(self.vertices.len(), &self.faces)
            .expect("a valid polyhedron is manifold");
        let mut out: Vec<_> = directed
            .iter()
            .filter(|(a, b, _)| a < b)
            .map(|(a, b, fa)| ((a, b), (fa, directed.face(b, a).expect("closed"))))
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

/// The longest edge of a face loop.
pub(crate) fn longest_edge(vs: &[Point3], f: &[usize]) -> Real {
    (0..f.len())
        .map(|k| (vs[f[(k + 1) % f.len()]] - vs[f[k]]).norm())
        .fold(0.0, Real::max)
}

/// The first two faces with the same vertex set, by sorting (no hashing).
pub(crate) fn first_duplicate_face(faces: &[Vec<usize>]) -> Option<(usize, usize)> {
    let mut keys: Vec<(Vec<usize>, usize)> = faces
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let mut k = f.clone();
            k.sort_unstable();
            (k, i)
        })
        .collect();
    keys.sort_unstable();
    keys.windows(2)
        .filter(|w| w[0].0 == w[1].0)
        .map(|w| (w[0].1.min(w[1].1), w[0].1.max(w[1].1)))
        .min()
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
