//! The one rigid-motion type per dimension: [`Pose2`] for the plane and
//! [`Pose3`] for space.
//!
//! Every device of the thesis places a part by a rigid motion from part
//! coordinates to the device (world) frame, `p ↦ R p + t`: the fixture pose
//! of §3.4.3, the grasp pose of §4.3.1, the gripper configuration
//! `(x, y, θ)` of §4.4.1 and the polygon pose of §5.2. Both types serialize in
//! the shapes docs/json.md fixes for every command:
//! `{"theta": θ, "translation": [x, y]}` and
//! `{"rotation": [[r00, r01, r02], [r10, ..], [r20, ..]], "translation": [x, y, z]}`
//! (rotation row-major).

use crate::math::{Iso2, Iso3, Matrix3, Point2, Point3, Real, Rot2, Rot3, Vector2, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A planar pose `(θ, t)`: a point `p` of the part frame is at `R(θ) p + t`
/// in the world. `theta` is kept as given (not wrapped), so that a path of
/// poses can turn more than a full turn (thesis §5.4.1, §4.4.1).
///
/// ```
/// use ics_core::math::{Point2, Pose2};
/// let pose = Pose2::new(1.0, 0.0, std::f64::consts::FRAC_PI_2);
/// let p = pose.apply(&Point2::new(1.0, 0.0));
/// assert!((p - Point2::new(1.0, 1.0)).norm() < 1e-12);
/// assert!((pose.inverse_apply(&p) - Point2::new(1.0, 0.0)).norm() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Pose2 {
    /// Orientation (radians, counter-clockwise).
    pub theta: Real,
    /// Translation `[x, y]`.
    #[schemars(with = "[f64; 2]")]
    pub translation: Vector2,
}

impl Pose2 {
    /// The pose `(θ, (x, y))`.
    pub fn new(x: Real, y: Real, theta: Real) -> Self {
        Pose2 {
            theta,
            translation: Vector2::new(x, y),
        }
    }
    /// The identity pose.
    pub fn identity() -> Self {
        Pose2::new(0.0, 0.0, 0.0)
    }
    /// `x`, the first translation coordinate.
    pub fn x(&self) -> Real {
        self.translation.x
    }
    /// `y`, the second translation coordinate.
    pub fn y(&self) -> Real {
        self.translation.y
    }
    /// A part-frame point in the world.
    pub fn apply(&self, p: &Point2) -> Point2 {
        Point2::from(rotate2(&p.coords, self.theta) + self.translation)
    }
    /// A world point in the part frame.
    pub fn inverse_apply(&self, q: &Point2) -> Point2 {
        Point2::from(rotate2(&(q.coords - self.translation), -self.theta))
    }
    /// A part-frame vector in the world.
    pub fn apply_vector(&self, v: &Vector2) -> Vector2 {
        rotate2(v, self.theta)
    }
    /// The pose after rotating the whole scene by `angle` about `center`.
    ///
    /// ```
    /// use ics_core::math::{Point2, Pose2};
    /// let p = Pose2::new(2.0, 0.0, 0.0).rotated_about(&Point2::new(1.0, 0.0), std::f64::consts::PI);
    /// assert!((p.translation.x - 0.0).abs() < 1e-12 && (p.theta - std::f64::consts::PI).abs() < 1e-15);
    /// ```
    pub fn rotated_about(&self, center: &Point2, angle: Real) -> Pose2 {
        Pose2 {
            theta: self.theta + angle,
            translation: rotate2(&(self.translation - center.coords), angle) + center.coords,
        }
    }
    /// The pose translated by `v`.
    pub fn translated(&self, v: &Vector2) -> Pose2 {
        Pose2 {
            theta: self.theta,
            translation: self.translation + v,
        }
    }
    /// The composition `self ∘ other` (apply `other` first).
    ///
    /// ```
    /// use ics_core::math::{Point2, Pose2};
    /// let a = Pose2::new(1.0, 2.0, 0.3);
    /// let b = Pose2::new(-0.5, 0.1, 1.1);
    /// let p = Point2::new(0.7, -0.2);
    /// assert!((a.compose(&b).apply(&p) - a.apply(&b.apply(&p))).norm() < 1e-12);
    /// ```
    pub fn compose(&self, other: &Pose2) -> Pose2 {
        Pose2 {
            theta: self.theta + other.theta,
            translation: rotate2(&other.translation, self.theta) + self.translation,
        }
    }
    /// The inverse motion.
    pub fn inverse(&self) -> Pose2 {
        Pose2 {
            theta: -self.theta,
            translation: -rotate2(&self.translation, -self.theta),
        }
    }
    /// As an nalgebra isometry (the angle is wrapped).
    pub fn iso(&self) -> Iso2 {
        Iso2::from_parts(self.translation.into(), Rot2::new(self.theta))
    }
    /// From an nalgebra isometry (angle in `(−π, π]`).
    pub fn from_iso(iso: &Iso2) -> Self {
        Pose2 {
            theta: iso.rotation.angle(),
            translation: iso.translation.vector,
        }
    }
}

/// `v` rotated by `angle` (counter-clockwise).
///
/// ```
/// use ics_core::math::{rotate2, Vector2};
/// let v = rotate2(&Vector2::x(), std::f64::consts::FRAC_PI_2);
/// assert!((v - Vector2::y()).norm() < 1e-15);
/// ```
pub fn rotate2(v: &Vector2, angle: Real) -> Vector2 {
    let (s, c) = angle.sin_cos();
    Vector2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// A spatial pose `p ↦ R p + t` from part coordinates to the device frame
/// (thesis §3.4.3, §4.3.1). `rotation` is a proper orthonormal matrix.
///
/// ```
/// use ics_core::math::{rot_z, Point3, Pose3, Vector3};
/// let pose = Pose3::new(rot_z(std::f64::consts::FRAC_PI_2), Vector3::new(0.0, 0.0, 1.0));
/// let q = pose.apply(&Point3::new(1.0, 0.0, 0.0));
/// assert!((q - Point3::new(0.0, 1.0, 1.0)).norm() < 1e-12);
/// assert!((pose.inverse_apply(&q) - Point3::new(1.0, 0.0, 0.0)).norm() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose3 {
    /// The rotation `R`.
    pub rotation: Matrix3,
    /// The translation `t`.
    pub translation: Vector3,
}

impl Pose3 {
    /// The pose `p ↦ R p + t`.
    pub fn new(rotation: Matrix3, translation: Vector3) -> Self {
        Pose3 {
            rotation,
            translation,
        }
    }
    /// The identity pose.
    pub fn identity() -> Self {
        Pose3::new(Matrix3::identity(), Vector3::zeros())
    }
    /// A part-frame point in the device frame.
    pub fn apply(&self, p: &Point3) -> Point3 {
        Point3::from(self.rotation * p.coords + self.translation)
    }
    /// A part-frame vector (a direction or normal) in the device frame.
    pub fn apply_vector(&self, v: &Vector3) -> Vector3 {
        self.rotation * v
    }
    /// A device-frame point in the part frame.
    pub fn inverse_apply(&self, q: &Point3) -> Point3 {
        Point3::from(self.rotation.transpose() * (q.coords - self.translation))
    }
    /// The inverse motion.
    pub fn inverse(&self) -> Pose3 {
        let rt = self.rotation.transpose();
        Pose3::new(rt, -(rt * self.translation))
    }
    /// The composition `self ∘ other` (apply `other` first).
    pub fn compose(&self, other: &Pose3) -> Pose3 {
        Pose3::new(
            self.rotation * other.rotation,
            self.rotation * other.translation + self.translation,
        )
    }
    /// As an nalgebra isometry.
    pub fn iso(&self) -> Iso3 {
        let r = Rot3::from_matrix_unchecked(self.rotation);
        Iso3::from_parts(self.translation.into(), r.into())
    }
    /// From an nalgebra isometry.
    pub fn from_iso(iso: &Iso3) -> Self {
        Pose3::new(
            iso.rotation.to_rotation_matrix().into_inner(),
            iso.translation.vector,
        )
    }
}

/// The wire shape of [`Pose3`].
#[derive(Serialize, Deserialize, JsonSchema)]
#[schemars(rename = "Pose3")]
struct Pose3Wire {
    /// The rotation `R`, row-major: `rotation[i][j] = R_ij`.
    rotation: [[Real; 3]; 3],
    /// The translation `t = [x, y, z]`.
    translation: [Real; 3],
}

impl Serialize for Pose3 {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        Pose3Wire {
            rotation: crate::wire::rows3(&self.rotation),
            translation: [self.translation.x, self.translation.y, self.translation.z],
        }
        .serialize(s)
    }
}

impl<'de> Deserialize<'de> for Pose3 {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let w = Pose3Wire::deserialize(d)?;
        Ok(Pose3::new(
            crate::wire::from_rows3(&w.rotation),
            Vector3::from(w.translation),
        ))
    }
}

impl JsonSchema for Pose3 {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Pose3".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        Pose3Wire::json_schema(g)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::rot_z;

    #[test]
    fn pose3_round_trips_through_json_row_major() {
        let r = rot_z(0.3) * crate::math::rotation_between(&Vector3::z(), &Vector3::x());
        let p = Pose3::new(r, Vector3::new(1.0, -2.0, 3.5));
        let s = serde_json::to_string(&p).unwrap();
        let v: serde_json::Value = serde_json::from_str(&s).unwrap();
        assert_eq!(v["rotation"][0][1].as_f64().unwrap(), r[(0, 1)]);
        assert_eq!(v["rotation"][2][0].as_f64().unwrap(), r[(2, 0)]);
        assert_eq!(v["translation"][2].as_f64().unwrap(), 3.5);
        let back: Pose3 = serde_json::from_str(&s).unwrap();
        assert_eq!(back, p);
        let q = Point3::new(0.2, 0.4, -0.1);
        assert!((p.iso().transform_point(&q) - p.apply(&q)).norm() < 1e-12);
        assert!((Pose3::from_iso(&p.iso()).rotation - r).norm() < 1e-12);
        assert!((p.compose(&p.inverse()).apply(&q) - q).norm() < 1e-12);
    }

    #[test]
    fn pose2_json_shape_and_inverse() {
        let p = Pose2::new(1.0, 2.0, 0.5);
        let v: serde_json::Value = serde_json::to_value(p).unwrap();
        assert_eq!(v["theta"].as_f64().unwrap(), 0.5);
        assert_eq!(v["translation"][1].as_f64().unwrap(), 2.0);
        let q = Point2::new(-0.3, 0.8);
        assert!((p.inverse().apply(&p.apply(&q)) - q).norm() < 1e-12);
        assert!((p.iso().transform_point(&q) - p.apply(&q)).norm() < 1e-12);
        let back = Pose2::from_iso(&p.iso());
        assert!((back.theta - 0.5).abs() < 1e-15);
    }
}
