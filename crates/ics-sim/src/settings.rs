//! Engine settings: what "quasi-static" means here (docs/theory.md,
//! "Physics checks").

use ics_core::math::Real;
use serde::{Deserialize, Serialize};

/// Settings of the rapier worlds. Every length is a multiple of the part's
/// size `L` (its diameter), every time is in seconds, so that the same
/// settings fit parts of any scale: rapier's `length_unit` is set to `L`.
///
/// Quasi-static driving: the driven elements (pins, plates, robots) move at
/// `jaw_speed · L` (gripper) or `speed · L` (robots) per second, slowly enough that the part's kinetic energy is
/// negligible — with the viscous `damping` a part left alone stops within
/// `speed / damping · L` (2 mm for a 20 cm part with the defaults), far
/// below the size of any ICS region — and every closing ends with a
/// `settle` hold before the pose is read.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct EngineSettings {
    /// Time step (s).
    pub dt: Real,
    /// Solver iterations per step (rapier's `num_solver_iterations`).
    pub solver_iterations: usize,
    /// Natural frequency of the soft contact constraints (Hz; rapier's
    /// default is 30 for dynamic–kinematic and 60 for dynamic–fixed pairs).
    pub contact_frequency: Real,
    /// Damping ratio of the soft contact constraints (rapier's default is 10).
    pub contact_damping: Real,
    /// rapier's `normalized_allowed_linear_error` (× L): its geometric slop.
    pub allowed_linear_error: Real,
    /// rapier's `normalized_prediction_distance` (× L): contacts are created
    /// this far apart (speculative contacts).
    pub prediction_distance: Real,
    /// Speed of the robots (L per second).
    pub speed: Real,
    /// Speed of the gripper's jaws (L per second; slower than the robots:
    /// at 0.1 L/s the first pin contact can tip a part by a few mrad).
    pub jaw_speed: Real,
    /// Linear and angular damping of the part (1/s): the stand-in for the
    /// beads under the gripper's part and the passive wheels under the
    /// robots' triangle (§4.6.1, §5.5).
    pub damping: Real,
    /// Hold at the end of each closing before the pose is read (s).
    pub settle: Real,
    /// Squeeze: the jaws close to δ₀ − `squeeze`·L (the gripper) and the
    /// closing robot goes `squeeze`·L past its immobilizing position (the
    /// robots), so that the soft contacts hold the part firmly at the
    /// immobilizing configuration instead of leaving it in the tiny region
    /// that their compliance opens (that region's orientation width grows as
    /// the square root of the opening).
    pub squeeze: Real,
    /// Gravity (L/s², the gripper only: it keeps the part on the plate).
    pub gravity: Real,
}

impl Default for EngineSettings {
    fn default() -> Self {
        EngineSettings {
            dt: 1.0 / 400.0,
            solver_iterations: 8,
            contact_frequency: 500.0,
            contact_damping: 1.0,
            allowed_linear_error: 1e-4,
            prediction_distance: 2e-3,
            speed: 0.1,
            jaw_speed: 0.025,
            damping: 20.0,
            settle: 1.0,
            squeeze: 3e-5,
            gravity: 50.0,
        }
    }
}
