//! Gripper parameters and pruning modes.

use crate::error::GripperError;
use ics_core::math::Real;
use ics_core::Tolerances;
use serde::{Deserialize, Serialize};

/// The gripper: a `grid × grid` array of pin holes `pitch` apart; each pin
/// takes one of `heights` integer heights, `height_step` apart; pin tips are
/// spheres of radius `pin_radius`. Lengths are in the part's units.
///
/// Defaults (grid 5, heights 10, pitch 1, height step 1, pin radius 0.25)
/// suit the built-in solids, which are about 4 pitches across; heights are
/// integer multiples of the pitch, as in the thesis.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct GripperParams {
    /// K: the plate has K × K holes.
    pub grid: usize,
    /// H: the number of pin heights.
    pub heights: usize,
    /// Hole spacing.
    pub pitch: Real,
    /// Height increment of a pin.
    pub height_step: Real,
    /// Radius of a pin's spherical tip.
    pub pin_radius: Real,
    /// Numerical tolerances (not part of the output).
    #[serde(skip, default)]
    #[schemars(skip)]
    pub tol: Tolerances,
}

impl Default for GripperParams {
    fn default() -> Self {
        GripperParams {
            grid: 5,
            heights: 10,
            pitch: 1.0,
            height_step: 1.0,
            pin_radius: 0.25,
            tol: Tolerances::default(),
        }
    }
}

impl GripperParams {
    /// Check the parameters.
    pub fn validate(&self) -> Result<(), GripperError> {
        let bad = |m: String| Err(GripperError::InvalidParameter(m));
        if self.grid < 2 || self.grid > 200 {
            return bad(format!("grid must be between 2 and 200, got {}", self.grid));
        }
        if self.heights < 1 || self.heights > 10_000 {
            return bad(format!(
                "heights must be between 1 and 10000, got {}",
                self.heights
            ));
        }
        if !(self.pitch.is_finite() && self.pitch > 0.0) {
            return bad(format!("pitch must be positive, got {}", self.pitch));
        }
        if !(self.height_step.is_finite() && self.height_step > 0.0) {
            return bad(format!(
                "height step must be positive, got {}",
                self.height_step
            ));
        }
        if !(self.pin_radius.is_finite() && self.pin_radius >= 0.0) {
            return bad(format!(
                "pin radius must be non-negative, got {}",
                self.pin_radius
            ));
        }
        if 2.0 * self.pin_radius >= self.pitch {
            return bad(format!(
                "pin radius {} does not fit the hole pitch {}: pins in neighbouring holes would overlap \
                 (the radius must be less than half the pitch)",
                self.pin_radius, self.pitch
            ));
        }
        Ok(())
    }
}

pub use ics_core::Pruning;
