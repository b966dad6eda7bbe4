//! An immobilizing grasp.

use ics_core::math::{Point3, Pose3, Real};
use serde::{Deserialize, Serialize};

/// An immobilizing grasp of the pin-array gripper (Lemma 1, with the
/// bottom-face weights checked). Lengths are in the part's units; the
/// gripper frame has x along grid columns, y along rows, z up from the
/// bottom plate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Grasp {
    /// The face resting on the bottom plate.
    pub bottom_face: usize,
    /// The faces touched by pins 1, 2, 3 (increasing).
    pub pin_faces: [usize; 3],
    /// `[column, row, height_index]` of each pin relative to pin 1 (a
    /// prototype, §4.4.2.1).
    pub pins: [[i64; 3]; 3],
    /// Pin tip (sphere centre) positions.
    #[schemars(with = "[[f64; 3]; 3]")]
    pub pin_tips: [Point3; 3],
    /// Jaw separation δ₀: the tip of a pin with height index 0 is at z = δ₀.
    pub jaw_separation: Real,
    /// The pose (part coordinates → gripper frame).
    pub pose: Pose3,
    /// θ₀ = α + π: the rotation about z of the object frame.
    pub theta: Real,
    /// `(x, y)`: the position of the object frame's origin.
    pub object_xy: [Real; 2],
    /// Contact points on the part's surface (gripper frame).
    #[schemars(with = "[[f64; 3]; 3]")]
    pub contacts: [Point3; 3],
    /// Equilibrium weights: the three pins, then one per bottom-face
    /// vertex (in the face's vertex order); they sum to 1.
    pub equilibrium_weights: Vec<Real>,
    /// The immobility margin `A M = −nᵀ K n` of eq. (4.6): positive for an
    /// immobilizing grasp, larger is more robust (docs/json.md conventions).
    pub immobility_margin: Real,
}

impl Grasp {
    /// Map a part point to the gripper frame.
    pub fn to_gripper(&self, p: &Point3) -> Point3 {
        self.pose.apply(p)
    }
    /// The grid cells used, as `(column, row)` relative to pin 1.
    pub fn cells(&self) -> [[i64; 2]; 3] {
        [
            [self.pins[0][0], self.pins[0][1]],
            [self.pins[1][0], self.pins[1][1]],
            [self.pins[2][0], self.pins[2][1]],
        ]
    }
}
