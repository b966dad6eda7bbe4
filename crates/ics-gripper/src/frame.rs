//! The object frame of §4.3.1 and the per-face quantities of eqs. (4.1)–(4.4).

use ics_core::geometry::{ConvexPolyhedron, HalfPlane2};
use ics_core::math::{orthogonal_unit, Matrix3, Point2, Point3, Real, Vector3};
use serde::{Deserialize, Serialize};

/// The object frame `(u, v, w)` attached to the bottom face: `w` along the
/// bottom face's inward normal `n`, origin on the bottom face plane (below
/// the part's centroid). The part rests on the bottom plate with this face.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct BottomFrame {
    /// The bottom face.
    pub face: usize,
    /// Rotation from part coordinates to the object frame (rows: e_u, e_v, n).
    pub rotation: Matrix3,
    /// The frame origin, in part coordinates.
    pub origin: Point3,
    /// The bottom face in `(u, v)`, counter-clockwise seen from above.
    pub polygon: Vec<Point2>,
    /// `polygon[k]` is vertex `vertex_index[k]` of the face's loop.
    pub vertex_index: Vec<usize>,
    /// Its half-planes.
    pub halfplanes: Vec<HalfPlane2>,
}

impl BottomFrame {
    /// The frame of `face` of `part`.
    pub fn new(part: &ConvexPolyhedron, face: usize) -> Self {
        let n = part.normal(face);
        let eu = orthogonal_unit(&n);
        let ev = n.cross(&eu);
        let rotation = Matrix3::from_rows(&[eu.transpose(), ev.transpose(), n.transpose()]);
        let c = part.centroid();
        let origin = c - n * part.plane(face).signed_distance(&c);
        let mut polygon: Vec<Point2> = part
            .face_vertices(face)
            .iter()
            .map(|p| {
                let q = rotation * (p - origin);
                Point2::new(q.x, q.y)
            })
            .collect();
        let mut vertex_index: Vec<usize> = (0..polygon.len()).collect();
        if signed_area(&polygon) < 0.0 {
            polygon.reverse();
            vertex_index.reverse();
        }
        let halfplanes = halfplanes_of(&polygon);
        BottomFrame {
            face,
            rotation,
            origin,
            polygon,
            vertex_index,
            halfplanes,
        }
    }
    /// A part point in the object frame.
    pub fn to_object(&self, p: &Point3) -> Point3 {
        Point3::from(self.rotation * (p - self.origin))
    }
    /// A part direction in the object frame.
    pub fn dir_to_object(&self, v: &Vector3) -> Vector3 {
        self.rotation * v
    }
}

/// A face touched by a pin, in the object frame of a bottom face: the plane
/// of the face *grown by the pin radius* is `w = a u + b v + c`, the face's
/// inward normal is `(a, b, −1)/l`, and (eq. 4.3) `α = Arg(a, b)`,
/// `d = 1/√(a² + b²)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PinFace {
    /// The face.
    pub face: usize,
    /// Slope along u.
    pub a: Real,
    /// Slope along v.
    pub b: Real,
    /// Height of the grown plane at the origin.
    pub c: Real,
    /// `√(1 + a² + b²)`.
    pub l: Real,
    /// `Arg(a, b)`.
    pub alpha: Real,
    /// `1/√(a² + b²)`.
    pub d: Real,
    /// Inward unit normal in the object frame.
    pub normal: Vector3,
    /// The grown face projected on `(u, v)`, counter-clockwise.
    pub polygon: Vec<Point2>,
    /// Its half-planes (eq. 4.1).
    pub halfplanes: Vec<HalfPlane2>,
}

impl PinFace {
    /// The pin face `face` in the frame `frame`, grown by `radius`. `None`
    /// when the face cannot be touched from above (`n · n_i ≥ 0`).
    pub fn new(
        part: &ConvexPolyhedron,
        frame: &BottomFrame,
        face: usize,
        radius: Real,
    ) -> Option<Self> {
        let n = frame.dir_to_object(&part.normal(face));
        if n.z >= -1e-12 {
            return None;
        }
        let pts: Vec<Point3> = part
            .grown_face_vertices(face, radius)
            .iter()
            .map(|p| frame.to_object(p))
            .collect();
        let offset = n.dot(&pts[0].coords);
        let a = -n.x / n.z;
        let b = -n.y / n.z;
        let c = offset / n.z;
        let l = -1.0 / n.z;
        let rho = a.hypot(b);
        let mut polygon: Vec<Point2> = pts.iter().map(|p| Point2::new(p.x, p.y)).collect();
        if signed_area(&polygon) < 0.0 {
            polygon.reverse();
        }
        let halfplanes = halfplanes_of(&polygon);
        Some(PinFace {
            face,
            a,
            b,
            c,
            l,
            alpha: b.atan2(a),
            d: if rho > 0.0 { 1.0 / rho } else { Real::INFINITY },
            normal: n,
            polygon,
            halfplanes,
        })
    }
    /// Height of the grown plane above `(u, v)`.
    pub fn height(&self, u: Real, v: Real) -> Real {
        self.a * u + self.b * v + self.c
    }
}

/// A bottom face with three pin faces whose normals positively span R³
/// with `n · n_i < 0` (§4.3.1, step 1 of §4.3.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Quadruple {
    /// The bottom face and its frame.
    pub bottom: BottomFrame,
    /// The pin faces, in increasing face order.
    pub pins: [PinFace; 3],
    /// `μ` with `n = −Σ μ_i n_i` (all positive).
    pub mu: [Real; 3],
    /// `M = 1 / (1 + Σ μ_i)` (eq. 4.6).
    pub m: Real,
}

impl Quadruple {
    /// Build the quadruple, or `None` when the normals do not qualify.
    pub fn new(
        part: &ConvexPolyhedron,
        bottom: usize,
        faces: [usize; 3],
        radius: Real,
    ) -> Option<Self> {
        let frame = BottomFrame::new(part, bottom);
        let p0 = PinFace::new(part, &frame, faces[0], radius)?;
        let p1 = PinFace::new(part, &frame, faces[1], radius)?;
        let p2 = PinFace::new(part, &frame, faces[2], radius)?;
        let m = Matrix3::from_columns(&[p0.normal, p1.normal, p2.normal]);
        let det = m.determinant();
        if det.abs() < 1e-9 {
            return None;
        }
        let mu = m.try_inverse()? * -Vector3::z();
        if mu.iter().any(|&x| x <= 1e-9) {
            return None;
        }
        let mm = 1.0 / (1.0 + mu.sum());
        Some(Quadruple {
            bottom: frame,
            pins: [p0, p1, p2],
            mu: [mu.x, mu.y, mu.z],
            m: mm,
        })
    }
    /// The bottom face index.
    pub fn bottom_face(&self) -> usize {
        self.bottom.face
    }
    /// The pin face indices.
    pub fn pin_faces(&self) -> [usize; 3] {
        [self.pins[0].face, self.pins[1].face, self.pins[2].face]
    }
}

pub(crate) fn signed_area(p: &[Point2]) -> Real {
    let n = p.len();
    (0..n)
        .map(|i| {
            let a = p[i];
            let b = p[(i + 1) % n];
            a.x * b.y - a.y * b.x
        })
        .sum::<Real>()
        * 0.5
}

pub(crate) fn halfplanes_of(poly: &[Point2]) -> Vec<HalfPlane2> {
    let n = poly.len();
    (0..n)
        .map(|k| HalfPlane2::left_of(&poly[k], &poly[(k + 1) % n]))
        .collect()
}
