//! The typed result of `ics grasp` (docs/json.md).

use crate::grasp::Grasp;
use crate::{GraspCounts, GraspIcs, GripperParams, Pruning};
use ics_core::report::PartReport;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// δ* and the orientation range of a grasp's maximum ICS region (thesis
/// §4.4.1.3), added by `ics grasp --with-ics`. Both are `null` when no
/// inescapable region was found.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct GraspIcsSummary {
    /// δ*: the largest jaw opening (above the immobilizing separation) from
    /// which the part cannot escape.
    pub delta_star: Option<f64>,
    /// `[θ_min, θ_max]` of V(δ*) (radians).
    pub theta_range: Option<[f64; 2]>,
}

impl GraspIcsSummary {
    /// The summary of an optional region.
    pub fn of(ics: Option<&GraspIcs>) -> Self {
        match ics {
            Some(r) => GraspIcsSummary {
                delta_star: Some(r.delta_star),
                theta_range: Some([r.theta_range.0, r.theta_range.1]),
            },
            None => GraspIcsSummary {
                delta_star: None,
                theta_range: None,
            },
        }
    }
}

/// One listed grasp: the [`Grasp`] and, with `--with-ics`, its ICS summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct GraspEntry {
    /// The grasp.
    #[serde(flatten)]
    pub grasp: Grasp,
    /// With `--with-ics`: `delta_star` and `theta_range`.
    #[serde(flatten, default, skip_serializing_if = "Option::is_none")]
    pub ics: Option<GraspIcsSummary>,
}

/// The result of `ics grasp` (thesis §4.3): every immobilizing grasp.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct GraspReport {
    /// The part as used.
    pub part: PartReport,
    /// The gripper.
    pub gripper: GripperParams,
    /// The pruning mode used (every mode gives the same grasps).
    pub pruning: Pruning,
    /// The grasps (absent with `--count-only`), by quadruple (bottom face,
    /// then pin faces), then by pin offsets and heights.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub grasps: Option<Vec<GraspEntry>>,
    /// Counts.
    pub counts: GraspCounts,
    /// Wall-clock seconds of the enumeration (not reproducible).
    pub seconds: f64,
}
