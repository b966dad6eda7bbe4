//! The typed result of `ics mobility` (docs/json.md).

use super::{stability2, stability3, DiscContact, Mobility2, Mobility3, SphereContact};
use crate::math::Real;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The mobility class (thesis ch. 2, §3.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub enum MobilityClass {
    /// First-order (form) closure.
    FormClosure,
    /// Immobilized at second order (eq. 3.2).
    SecondOrderImmobile,
    /// Free to move.
    Mobile,
    /// The tests were inconclusive.
    Indeterminate,
}

/// The result of `ics mobility FILE`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MobilityReport {
    /// The contact file.
    pub file: String,
    /// 2 (discs on a polygon) or 3 (spheres on a polyhedron).
    pub dimension: u8,
    /// The number of contacts.
    pub contacts: usize,
    /// The class.
    pub mobility: MobilityClass,
    /// (closure, immobile) equilibrium weights summing to 1, in contact
    /// order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weights: Option<Vec<Real>>,
    /// (3D immobile) K = Σ λᵢ Kᵢ of eq. (3.2), row-major.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub curvature: Option<[[Real; 3]; 3]>,
    /// (immobile) the immobility margin, positive when immobile: in 3D
    /// minus the largest eigenvalue of K on the rotations of the
    /// reciprocal twists, in 2D minus Σ λᵢ (nᵢ·pᵢ − rᵢ).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub immobility_margin: Option<Real>,
    /// (immobile) the stiffness test of §3.3.2.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stable: Option<bool>,
    /// (mobile) a twist along which the body escapes: `[vx, vy, ω]` in 2D,
    /// `[vx, vy, vz, ωx, ωy, ωz]` in 3D.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub escape_twist: Option<Vec<Real>>,
    /// (mobile) `"First"` or `"Second"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub order: Option<String>,
    /// (indeterminate) why.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

impl MobilityReport {
    fn empty(file: &str, dimension: u8, contacts: usize, mobility: MobilityClass) -> Self {
        MobilityReport {
            file: file.to_string(),
            dimension,
            contacts,
            mobility,
            weights: None,
            curvature: None,
            immobility_margin: None,
            stable: None,
            escape_twist: None,
            order: None,
            reason: None,
        }
    }

    /// The report of a planar classification.
    pub fn planar(file: &str, c: &[DiscContact], m: &Mobility2) -> Self {
        match m {
            Mobility2::FormClosure { weights } => MobilityReport {
                weights: Some(weights.clone()),
                ..Self::empty(file, 2, c.len(), MobilityClass::FormClosure)
            },
            Mobility2::SecondOrderImmobile { weights, margin } => MobilityReport {
                weights: Some(weights.clone()),
                immobility_margin: Some(-margin),
                stable: Some(stability2(c, weights, 1e-12).is_stable()),
                ..Self::empty(file, 2, c.len(), MobilityClass::SecondOrderImmobile)
            },
            Mobility2::Mobile {
                escape_twist,
                order,
            } => MobilityReport {
                escape_twist: Some(escape_twist.0.iter().copied().collect()),
                order: Some(format!("{order:?}")),
                ..Self::empty(file, 2, c.len(), MobilityClass::Mobile)
            },
            Mobility2::Indeterminate { reason } => MobilityReport {
                reason: Some(reason.clone()),
                ..Self::empty(file, 2, c.len(), MobilityClass::Indeterminate)
            },
        }
    }

    /// The report of a spatial classification.
    pub fn spatial(file: &str, c: &[SphereContact], m: &Mobility3) -> Self {
        match m {
            Mobility3::FormClosure { weights } => MobilityReport {
                weights: Some(weights.clone()),
                ..Self::empty(file, 3, c.len(), MobilityClass::FormClosure)
            },
            Mobility3::SecondOrderImmobile {
                weights,
                curvature,
                margin,
            } => MobilityReport {
                weights: Some(weights.clone()),
                curvature: Some(crate::wire::rows3(curvature)),
                immobility_margin: Some(-margin),
                stable: Some(stability3(c, weights, 1e-12).is_stable()),
                ..Self::empty(file, 3, c.len(), MobilityClass::SecondOrderImmobile)
            },
            Mobility3::Mobile {
                escape_twist,
                order,
            } => MobilityReport {
                escape_twist: Some(escape_twist.0.iter().copied().collect()),
                order: Some(format!("{order:?}")),
                ..Self::empty(file, 3, c.len(), MobilityClass::Mobile)
            },
            Mobility3::Indeterminate { reason } => MobilityReport {
                reason: Some(reason.clone()),
                ..Self::empty(file, 3, c.len(), MobilityClass::Indeterminate)
            },
        }
    }
}
