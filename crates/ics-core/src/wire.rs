//! Serde shapes shared by every result type (docs/json.md, "Conventions"):
//! matrices are written row-major as arrays of rows.
//!
//! Use [`mat3_rows`] as `#[serde(with = "ics_core::wire::mat3_rows")]` with
//! `#[schemars(with = "[[f64; 3]; 3]")]` on a [`Matrix3`] field.

use crate::math::{Matrix3, Real};

/// The rows of a 3×3 matrix: `rows[i][j] = m_ij`.
///
/// ```
/// use ics_core::math::Matrix3;
/// let m = Matrix3::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0);
/// assert_eq!(ics_core::wire::rows3(&m)[1], [4.0, 5.0, 6.0]);
/// assert_eq!(ics_core::wire::from_rows3(&ics_core::wire::rows3(&m)), m);
/// ```
pub fn rows3(m: &Matrix3) -> [[Real; 3]; 3] {
    [
        [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
        [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
        [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
    ]
}

/// The matrix with the given rows.
pub fn from_rows3(r: &[[Real; 3]; 3]) -> Matrix3 {
    Matrix3::new(
        r[0][0], r[0][1], r[0][2], r[1][0], r[1][1], r[1][2], r[2][0], r[2][1], r[2][2],
    )
}

/// `#[serde(with = "ics_core::wire::mat3_rows")]`: a [`Matrix3`] as three rows.
pub mod mat3_rows {
    use super::*;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Serialize row-major.
    pub fn serialize<S: Serializer>(m: &Matrix3, s: S) -> Result<S::Ok, S::Error> {
        rows3(m).serialize(s)
    }
    /// Deserialize row-major.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Matrix3, D::Error> {
        Ok(from_rows3(&<[[Real; 3]; 3]>::deserialize(d)?))
    }
}
