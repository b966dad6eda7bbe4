//! Rejected jamming queries.

use thiserror::Error;

/// The setting parameter a [`FrictionError::InvalidParameter`] is about, so
/// that a front end can name its own flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameter {
    /// The half friction-cone angle α_f.
    FrictionAngle,
    /// The three edges.
    Edges,
    /// The robot radius.
    RobotRadius,
    /// The push direction.
    Direction,
    /// The ratio F/W of the pushing force to the support friction.
    ForceRatio,
    /// The immobilizing robot centres.
    Robots,
    /// The centre of pressure on the support.
    PressureCentre,
    /// The number of sides of the n-gon replacing the friction disc.
    PolygonSides,
    /// A sweep's range or number of steps.
    Sweep,
    /// Pusher placements of the four-robot strategy.
    Placement,
    /// Anything else (tolerances, pose).
    Other,
}

/// Why a jamming query was rejected (thesis ch. 7).
#[derive(Clone, Debug, PartialEq, Error)]
pub enum FrictionError {
    /// A parameter is out of range.
    #[error("{message}")]
    InvalidParameter {
        /// Which parameter.
        parameter: Parameter,
        /// What is wrong with it.
        message: String,
    },
    /// The ch. 5 grasp or cage analysis failed for this setting.
    #[error("{0}")]
    Robots(#[from] ics_robots::RobotsError),
    /// The maximum ICS region of ch. 5 does not exist for this push, so the
    /// LP bisection has no outer bracket.
    #[error("no maximum ICS region along this push direction ({0}); the LP bisection needs its orientation range as the outer bracket")]
    NoCage(String),
    /// The caller stopped the computation through its
    /// [`ics_core::watch::Watch`].
    #[error("cancelled")]
    Cancelled,
}

impl From<ics_core::watch::Cancelled> for FrictionError {
    fn from(_: ics_core::watch::Cancelled) -> Self {
        FrictionError::Cancelled
    }
}

impl FrictionError {
    /// An [`FrictionError::InvalidParameter`].
    pub fn invalid(parameter: Parameter, message: impl Into<String>) -> Self {
        FrictionError::InvalidParameter {
            parameter,
            message: message.into(),
        }
    }
    /// The parameter at fault, when it is one.
    pub fn parameter(&self) -> Option<Parameter> {
        match self {
            FrictionError::InvalidParameter { parameter, .. } => Some(*parameter),
            FrictionError::Robots(ics_robots::RobotsError::InvalidParameter(_)) => {
                Some(Parameter::Other)
            }
            FrictionError::Robots(ics_robots::RobotsError::NotImmobilizable { .. }) => {
                Some(Parameter::Edges)
            }
            FrictionError::Robots(ics_robots::RobotsError::BadDirection { .. }) => {
                Some(Parameter::Direction)
            }
            _ => None,
        }
    }
}
