//! Fixture parameters and errors.

use ics_core::math::Real;
use ics_core::Tolerances;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use thiserror::Error;

/// Why a fixture query was rejected.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum FixtureError {
    /// A parameter is out of range.
    #[error("invalid fixture parameter: {0}")]
    InvalidParameter(String),
    /// A fixture failed the independent re-check (an internal error).
    #[error("internal error: {0}")]
    Verification(String),
}

/// Which locators go on which plate (Fig. 3.1).
#[derive(
    Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize, JsonSchema,
)]
pub enum FixtureType {
    /// Two locators on each plate.
    I,
    /// Three locators on the first plate, one on the second.
    II,
}

impl FixtureType {
    /// "I" or "II".
    pub fn name(&self) -> &'static str {
        match self {
            FixtureType::I => "I",
            FixtureType::II => "II",
        }
    }
    /// Number of locators on plate 1.
    pub fn plate1_count(&self) -> usize {
        match self {
            FixtureType::I => 2,
            FixtureType::II => 3,
        }
    }
}

/// The fixturing device: two plates with `grid × grid` holes `pitch`
/// apart, separated by a continuous δ; spherical locators of radius
/// `locator_radius` whose centres are `height_step` apart per height index
/// (`heights` values). Lengths are in the part's units.
///
/// Defaults (grid 4, heights 10, pitch 1, height step 1, radius 0.25)
/// suit the built-in solids, about 4 pitches across.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FixtureParams {
    /// K: each plate has K × K holes.
    pub grid: usize,
    /// H: number of locator heights.
    pub heights: usize,
    /// Hole spacing.
    pub pitch: Real,
    /// Height increment of a locator.
    pub height_step: Real,
    /// Radius of a locator's spherical tip.
    pub locator_radius: Real,
    /// Numerical tolerances (not part of the output).
    #[serde(skip, default)]
    #[schemars(skip)]
    pub tol: Tolerances,
}

impl Default for FixtureParams {
    fn default() -> Self {
        FixtureParams {
            grid: 4,
            heights: 10,
            pitch: 1.0,
            height_step: 1.0,
            locator_radius: 0.25,
            tol: Tolerances::default(),
        }
    }
}

impl FixtureParams {
    /// Check the parameters.
    pub fn validate(&self) -> Result<(), FixtureError> {
        let bad = |m: String| Err(FixtureError::InvalidParameter(m));
        if self.grid < 2 || self.grid > 100 {
            return bad(format!("grid must be between 2 and 100, got {}", self.grid));
        }
        if self.heights < 1 || self.heights > 1000 {
            return bad(format!(
                "heights must be between 1 and 1000, got {}",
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
        if !(self.locator_radius.is_finite() && self.locator_radius >= 0.0) {
            return bad(format!(
                "locator radius must be non-negative, got {}",
                self.locator_radius
            ));
        }
        if 2.0 * self.locator_radius >= self.pitch {
            return bad(format!(
                "locator radius {} does not fit the hole pitch {}: locators in neighbouring holes \
                 would overlap (the radius must be less than half the pitch)",
                self.locator_radius, self.pitch
            ));
        }
        Ok(())
    }
}
