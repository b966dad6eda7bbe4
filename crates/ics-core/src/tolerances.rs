//! Explicit numerical tolerances. No algorithm in the workspace uses a bare
//! epsilon: each takes a [`Tolerances`] (or a field of one).

use crate::math::Real;
use serde::{Deserialize, Serialize};

/// The numerical tolerances used by geometric predicates and solvers.
///
/// Lengths are *relative*: predicates multiply [`Tolerances::length`] by the
/// scale of the part (its size) via [`Tolerances::length_at`], so a part in
/// micrometres, millimetres or metres is treated the same.
///
/// ```
/// use ics_core::Tolerances;
/// let t = Tolerances::default();
/// assert_eq!(t.length_at(100.0), 100.0 * t.length);
/// assert_eq!(t.length_at(2e-5), 2e-5 * t.length);
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerances {
    /// Relative length tolerance: points this close (times the scale) to a
    /// plane or edge are on it. "Edges count": a contact exactly on a face's
    /// edge is inside the face.
    pub length: Real,
    /// Angular tolerance (radians) for parallel and coplanar tests.
    pub angle: Real,
    /// Tolerance on LP feasibility and optimal values.
    pub lp: Real,
    /// Eigenvalues with absolute value below this (times the matrix scale)
    /// count as zero in definiteness tests.
    pub eigen: Real,
    /// A root or solution is real when its imaginary part is below this.
    pub imaginary: Real,
    /// Residual a polished root or solution must reach.
    pub residual: Real,
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances {
            length: 1e-9,
            angle: 1e-9,
            lp: 1e-9,
            eigen: 1e-10,
            imaginary: 1e-8,
            residual: 1e-9,
        }
    }
}

impl Tolerances {
    /// The absolute length tolerance for a part of the given scale
    /// (`length × scale`).
    pub fn length_at(&self, scale: Real) -> Real {
        self.length * scale.abs()
    }
}
