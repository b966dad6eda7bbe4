//! `f64` math aliases on nalgebra, and the dual quantities of screw theory
//! (thesis §2.1).
//!
//! The dimension is always part of the name: [`Point2`], [`Wrench3`],
//! [`convex_hull2`](crate::geometry::convex_hull2).

use nalgebra as na;
use serde::{Deserialize, Serialize};

pub use crate::pose::{rotate2, Pose2, Pose3};

/// The scalar type used everywhere.
pub type Real = f64;
/// A point in the plane.
pub type Point2 = na::Point2<Real>;
/// A point in space.
pub type Point3 = na::Point3<Real>;
/// A planar vector.
pub type Vector2 = na::Vector2<Real>;
/// A spatial vector.
pub type Vector3 = na::Vector3<Real>;
/// A 4-vector (quaternion coordinates `(w, x, y, z)`).
pub type Vector4 = na::Vector4<Real>;
/// A 6-vector (wrench or twist coordinates).
pub type Vector6 = na::Vector6<Real>;
/// A 2×2 matrix.
pub type Matrix2 = na::Matrix2<Real>;
/// A 3×3 matrix.
pub type Matrix3 = na::Matrix3<Real>;
/// A 4×4 matrix.
pub type Matrix4 = na::Matrix4<Real>;
/// A 6×6 matrix.
pub type Matrix6 = na::Matrix6<Real>;
/// A rigid motion of the plane.
pub type Iso2 = na::Isometry2<Real>;
/// A rigid motion of space.
pub type Iso3 = na::Isometry3<Real>;
/// A planar rotation.
pub type Rot2 = na::UnitComplex<Real>;
/// A spatial rotation as a matrix.
pub type Rot3 = na::Rotation3<Real>;

/// The skew-symmetric matrix `[a×]` with `[a×] x = a × x` (thesis §2.3).
///
/// ```
/// use ics_core::math::{skew, Vector3};
/// let a = Vector3::new(1.0, 2.0, 3.0);
/// let x = Vector3::new(-2.0, 0.5, 4.0);
/// assert!((skew(&a) * x - a.cross(&x)).norm() < 1e-15);
/// ```
pub fn skew(a: &Vector3) -> Matrix3 {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// The scalar cross product `a.x b.y − a.y b.x` of two planar vectors.
///
/// ```
/// use ics_core::math::{cross2, Vector2};
/// assert_eq!(cross2(&Vector2::x(), &Vector2::y()), 1.0);
/// ```
pub fn cross2(a: &Vector2, b: &Vector2) -> Real {
    a.x * b.y - a.y * b.x
}

/// `v` rotated by +90° (counter-clockwise).
///
/// ```
/// use ics_core::math::{perp, Vector2};
/// assert_eq!(perp(&Vector2::x()), Vector2::y());
/// ```
pub fn perp(v: &Vector2) -> Vector2 {
    Vector2::new(-v.y, v.x)
}

/// The unit vector `(cos θ, sin θ)`.
pub fn unit2(theta: Real) -> Vector2 {
    Vector2::new(theta.cos(), theta.sin())
}

/// An angle wrapped into `(−π, π]`.
///
/// ```
/// use ics_core::math::wrap_angle;
/// use std::f64::consts::PI;
/// assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-12);
/// assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-15);
/// ```
pub fn wrap_angle(theta: Real) -> Real {
    use std::f64::consts::PI;
    let mut t = theta % (2.0 * PI);
    if t <= -PI {
        t += 2.0 * PI;
    } else if t > PI {
        t -= 2.0 * PI;
    }
    t
}

/// A planar wrench: components `(f_x, f_y, τ)` — force first, then the
/// torque about the origin.
///
/// ```
/// use ics_core::math::{Point2, Vector2, Wrench2};
/// let w = Wrench2::from_contact(&Point2::new(1.0, 0.0), &Vector2::new(0.0, 1.0));
/// assert_eq!(w.0, nalgebra::Vector3::new(0.0, 1.0, 1.0));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wrench2(pub na::Vector3<Real>);

/// A planar twist: components `(v_x, v_y, ω)` — the velocity of the point at
/// the origin, then the angular velocity.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Twist2(pub na::Vector3<Real>);

/// A spatial wrench: components `(f_x, f_y, f_z, τ_x, τ_y, τ_z)` — force
/// first, then the torque about the origin.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wrench3(pub Vector6);

/// A spatial twist: components `(v_x, v_y, v_z, ω_x, ω_y, ω_z)` — the
/// velocity of the point at the origin, then the angular velocity.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Twist3(pub Vector6);

impl Wrench2 {
    /// The wrench `(n, p × n)` of a unit force `n` applied at `p`.
    pub fn from_contact(p: &Point2, n: &Vector2) -> Self {
        Wrench2(na::Vector3::new(n.x, n.y, cross2(&p.coords, n)))
    }
    /// The force part.
    pub fn force(&self) -> Vector2 {
        Vector2::new(self.0.x, self.0.y)
    }
    /// The torque about the origin.
    pub fn torque(&self) -> Real {
        self.0.z
    }
    /// The reciprocal product (power) with a twist: `v·f + ω τ`.
    pub fn power(&self, t: &Twist2) -> Real {
        self.0.dot(&t.0)
    }
}

impl Twist2 {
    /// A twist from its linear and angular parts.
    pub fn new(v: Vector2, omega: Real) -> Self {
        Twist2(na::Vector3::new(v.x, v.y, omega))
    }
    /// The velocity of the point at the origin.
    pub fn linear(&self) -> Vector2 {
        Vector2::new(self.0.x, self.0.y)
    }
    /// The angular velocity.
    pub fn angular(&self) -> Real {
        self.0.z
    }
    /// The velocity of point `p` under this twist.
    pub fn velocity_at(&self, p: &Point2) -> Vector2 {
        self.linear() + self.angular() * perp(&p.coords)
    }
}

impl Wrench3 {
    /// The wrench `(n, p × n)` of a unit force `n` applied at `p`.
    ///
    /// ```
    /// use ics_core::math::{Point3, Vector3, Wrench3, Twist3};
    /// let w = Wrench3::from_contact(&Point3::new(1.0, 0.0, 0.0), &Vector3::z());
    /// let spin = Twist3::new(Vector3::zeros(), Vector3::y());
    /// // Turning about y moves the point (1,0,0) along −z: power −1.
    /// assert_eq!(w.power(&spin), -1.0);
    /// ```
    pub fn from_contact(p: &Point3, n: &Vector3) -> Self {
        let t = p.coords.cross(n);
        Wrench3(Vector6::new(n.x, n.y, n.z, t.x, t.y, t.z))
    }
    /// The force part.
    pub fn force(&self) -> Vector3 {
        self.0.fixed_rows::<3>(0).into_owned()
    }
    /// The torque about the origin.
    pub fn torque(&self) -> Vector3 {
        self.0.fixed_rows::<3>(3).into_owned()
    }
    /// The reciprocal product (power) with a twist: `v·f + ω·τ`.
    pub fn power(&self, t: &Twist3) -> Real {
        self.0.dot(&t.0)
    }
}

impl Twist3 {
    /// A twist from its linear and angular parts.
    pub fn new(v: Vector3, omega: Vector3) -> Self {
        Twist3(Vector6::new(v.x, v.y, v.z, omega.x, omega.y, omega.z))
    }
    /// The velocity of the point at the origin.
    pub fn linear(&self) -> Vector3 {
        self.0.fixed_rows::<3>(0).into_owned()
    }
    /// The angular velocity.
    pub fn angular(&self) -> Vector3 {
        self.0.fixed_rows::<3>(3).into_owned()
    }
    /// The velocity of point `p` under this twist.
    pub fn velocity_at(&self, p: &Point3) -> Vector3 {
        self.linear() + self.angular().cross(&p.coords)
    }
}

/// A rotation about the z axis by `theta`, as a 3×3 matrix.
pub fn rot_z(theta: Real) -> Matrix3 {
    let (s, c) = theta.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

/// A rotation taking unit vector `from` onto unit vector `to` (the shortest
/// arc; a half turn about an axis orthogonal to `from` when they are
/// opposite).
///
/// ```
/// use ics_core::math::{rotation_between, Vector3};
/// let r = rotation_between(&Vector3::z(), &-Vector3::z());
/// assert!((r * Vector3::z() + Vector3::z()).norm() < 1e-12);
/// ```
pub fn rotation_between(from: &Vector3, to: &Vector3) -> Matrix3 {
    let c = from.dot(to);
    if c < -1.0 + 1e-12 {
        // Opposite: rotate by π about any axis orthogonal to `from`.
        let axis = orthogonal_unit(from);
        return 2.0 * axis * axis.transpose() - Matrix3::identity();
    }
    let v = from.cross(to);
    let k = skew(&v);
    Matrix3::identity() + k + k * k * (1.0 / (1.0 + c))
}

/// Some unit vector orthogonal to `v` (which must be non-zero).
pub fn orthogonal_unit(v: &Vector3) -> Vector3 {
    let a = if v.x.abs() < 0.6 {
        Vector3::x()
    } else if v.y.abs() < 0.6 {
        Vector3::y()
    } else {
        Vector3::z()
    };
    let w = a - v * (a.dot(v) / v.norm_squared());
    w.normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_between_maps_vectors() {
        let pairs = [
            (
                Vector3::new(1.0, 2.0, 3.0).normalize(),
                Vector3::new(-1.0, 0.5, 0.2).normalize(),
            ),
            (Vector3::x(), Vector3::x()),
            (Vector3::y(), -Vector3::y()),
        ];
        for (a, b) in pairs {
            let r = rotation_between(&a, &b);
            assert!((r * a - b).norm() < 1e-12);
            assert!((r.transpose() * r - Matrix3::identity()).norm() < 1e-12);
            assert!((r.determinant() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn twist_power_is_normal_velocity() {
        let p = Point3::new(0.3, -1.0, 2.0);
        let n = Vector3::new(0.2, 0.3, -0.9).normalize();
        let t = Twist3::new(Vector3::new(0.1, 0.2, 0.3), Vector3::new(-0.5, 0.4, 0.7));
        let w = Wrench3::from_contact(&p, &n);
        assert!((w.power(&t) - n.dot(&t.velocity_at(&p))).abs() < 1e-14);
        let p2 = Point2::new(0.3, -1.0);
        let n2 = Vector2::new(0.6, 0.8);
        let t2 = Twist2::new(Vector2::new(0.1, -0.4), 0.7);
        let w2 = Wrench2::from_contact(&p2, &n2);
        assert!((w2.power(&t2) - n2.dot(&t2.velocity_at(&p2))).abs() < 1e-14);
    }
}
