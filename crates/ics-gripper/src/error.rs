//! Invalid gripper parameters.

use thiserror::Error;

/// Why a gripper query was rejected.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum GripperError {
    /// A parameter is out of range.
    #[error("invalid gripper parameter: {0}")]
    InvalidParameter(String),
    /// The caller stopped the computation (a set cancel flag).
    #[error("cancelled")]
    Cancelled,
}
