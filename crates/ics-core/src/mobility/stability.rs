//! The stability test of §3.3.2: each finger is a unit linear spring along
//! the contact normal; the equilibrium is stable when the stiffness
//! (Hessian of the potential) `F + S` is positive definite, with
//! `F = Σ w_i w_iᵀ` and `S = −Σ λ_i [[0, 0], [0, K_i]]`.

use super::second_order::{DiscContact, SphereContact};
use crate::math::{Matrix3, Matrix6, Real, Vector6};
use serde::{Deserialize, Serialize};

/// The verdict of the stiffness test.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Stability {
    /// `F + S` is positive definite.
    Stable {
        /// Its smallest eigenvalue (positive).
        min_eigenvalue: Real,
    },
    /// `F + S` has a non-positive eigenvalue.
    Unstable {
        /// Its smallest eigenvalue.
        min_eigenvalue: Real,
        /// The corresponding eigenvector (a twist).
        twist: Vec<Real>,
    },
}

impl Stability {
    /// Whether the equilibrium is stable.
    pub fn is_stable(&self) -> bool {
        matches!(self, Stability::Stable { .. })
    }
}

/// `F + S` for spherical fingers on a polyhedron, with equilibrium weights
/// (spring compressions) `weights`.
pub fn stiffness_matrix3(contacts: &[SphereContact], weights: &[Real]) -> Matrix6 {
    let mut m = Matrix6::zeros();
    for (c, &l) in contacts.iter().zip(weights) {
        let w = Vector6::from_column_slice(&c.wrench());
        m += w * w.transpose();
        let k: Matrix3 = c.curvature();
        for i in 0..3 {
            for j in 0..3 {
                m[(3 + i, 3 + j)] -= l * k[(i, j)];
            }
        }
    }
    m
}

/// `F + S` for disc fingers on a polygon.
pub fn stiffness_matrix2(contacts: &[DiscContact], weights: &[Real]) -> Matrix3 {
    let mut m = Matrix3::zeros();
    for (c, &l) in contacts.iter().zip(weights) {
        let w = nalgebra::Vector3::from_column_slice(&c.wrench());
        m += w * w.transpose();
        m[(2, 2)] -= l * c.curvature();
    }
    m
}

fn verdict(eig: nalgebra::SymmetricEigen<Real, nalgebra::Dyn>, tol: Real) -> Stability {
    let (i, &l) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .min_by(|a, b| a.1.total_cmp(b.1))
        .expect("non-empty");
    if l > tol {
        Stability::Stable { min_eigenvalue: l }
    } else {
        Stability::Unstable {
            min_eigenvalue: l,
            twist: eig.eigenvectors.column(i).iter().copied().collect(),
        }
    }
}

/// The stiffness test for spherical fingers on a polyhedron (§3.3.2).
///
/// ```
/// use ics_core::mobility::{stability3, SphereContact};
/// use ics_core::shapes;
/// let t = shapes::regular_tetrahedron(1.0);
/// let c: Vec<SphereContact> = (0..4)
///     .map(|f| SphereContact { point: t.face_center(f), normal: t.normal(f), radius: 0.0 })
///     .collect();
/// assert!(stability3(&c, &[0.25; 4], 1e-12).is_stable());
/// ```
pub fn stability3(contacts: &[SphereContact], weights: &[Real], tol: Real) -> Stability {
    let m = stiffness_matrix3(contacts, weights);
    let d = nalgebra::DMatrix::from_fn(6, 6, |i, j| m[(i, j)]);
    verdict(nalgebra::SymmetricEigen::new(d), tol)
}

/// The stiffness test for disc fingers on a polygon.
pub fn stability2(contacts: &[DiscContact], weights: &[Real], tol: Real) -> Stability {
    let m = stiffness_matrix2(contacts, weights);
    let d = nalgebra::DMatrix::from_fn(3, 3, |i, j| m[(i, j)]);
    verdict(nalgebra::SymmetricEigen::new(d), tol)
}
