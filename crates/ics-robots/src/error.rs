//! Invalid robot-manipulation queries.

use thiserror::Error;

/// Why a robot query was rejected.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum RobotsError {
    /// A parameter is out of range (negative radius, edge index too large, ...).
    #[error("invalid parameter: {0}")]
    InvalidParameter(String),
    /// The three edges admit no immobilizing placement of point robots.
    #[error("edges {edges:?} cannot be immobilized by three robots: {reason}")]
    NotImmobilizable {
        /// The edges asked for.
        edges: [usize; 3],
        /// Why not.
        reason: String,
    },
    /// The opening direction does not move robot 0 away from its edge.
    #[error("direction must move robot 0 away from edge {edge} (its outward normal has a negative component along it: {dot:.3})")]
    BadDirection {
        /// The edge of robot 0.
        edge: usize,
        /// `direction · outward normal` (must be positive).
        dot: f64,
    },
    /// No plan was found within the iteration budget.
    #[error("no plan found: {0}")]
    NoPlan(String),
    /// The caller stopped the computation through its
    /// [`ics_core::watch::Watch`].
    #[error("cancelled")]
    Cancelled,
}

impl From<ics_core::watch::Cancelled> for RobotsError {
    fn from(_: ics_core::watch::Cancelled) -> Self {
        RobotsError::Cancelled
    }
}
