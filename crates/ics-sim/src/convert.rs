//! Conversions between the workspace's nalgebra types and rapier's glam
//! types, and planar readings of 3D poses.

use ics_core::math::{Matrix3, Point2, Point3, Pose2, Pose3, Real, Vector2, Vector3};

/// 3D: nalgebra → rapier.
pub(crate) mod d3 {
    use super::*;
    use rapier3d_f64::math::{Pose, Rotation, Vector};

    /// A point or vector.
    pub fn v(p: &Vector3) -> Vector {
        Vector::new(p.x, p.y, p.z)
    }
    /// A point.
    pub fn p(p: &Point3) -> Vector {
        Vector::new(p.x, p.y, p.z)
    }
    /// A rigid motion `p ↦ R p + t`.
    pub fn pose(pose: &Pose3) -> Pose {
        let m = &pose.rotation;
        let cols = rapier3d_f64::glamx::DMat3::from_cols_array(&[
            m[(0, 0)],
            m[(1, 0)],
            m[(2, 0)],
            m[(0, 1)],
            m[(1, 1)],
            m[(2, 1)],
            m[(0, 2)],
            m[(1, 2)],
            m[(2, 2)],
        ]);
        Pose::from_parts(v(&pose.translation), Rotation::from_mat3(&cols).normalize())
    }
    /// rapier → nalgebra.
    pub fn back(pose: &Pose) -> Pose3 {
        let m = rapier3d_f64::glamx::DMat3::from_quat(pose.rotation);
        let a = m.to_cols_array();
        let r = Matrix3::new(a[0], a[3], a[6], a[1], a[4], a[7], a[2], a[5], a[8]);
        let t = pose.translation;
        Pose3::new(r, Vector3::new(t.x, t.y, t.z))
    }
}

/// 2D: nalgebra → rapier.
pub(crate) mod d2 {
    use super::*;
    use rapier2d_f64::math::{Pose, Vector};

    /// A point.
    pub fn p(p: &Point2) -> Vector {
        Vector::new(p.x, p.y)
    }
    /// A vector.
    pub fn v(v: &Vector2) -> Vector {
        Vector::new(v.x, v.y)
    }
    /// A planar pose.
    pub fn pose(p: &Pose2) -> Pose {
        Pose::new(v(&p.translation), p.theta)
    }
    /// rapier → nalgebra, with θ unwrapped next to `near`.
    pub fn back(p: &Pose, near: Real) -> Pose2 {
        let th = p.rotation.angle();
        let th = near + ics_core::math::wrap_angle(th - near);
        Pose2 {
            theta: th,
            translation: Vector2::new(p.translation.x, p.translation.y),
        }
    }
}

/// The angle of the rotation `R_a R_bᵀ` (radians, in [0, π]).
pub fn rotation_angle_between(a: &Matrix3, b: &Matrix3) -> Real {
    let m = a * b.transpose();
    ((m.trace() - 1.0) * 0.5).clamp(-1.0, 1.0).acos()
}
