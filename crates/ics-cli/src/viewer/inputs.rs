//! The fields of each result that the viewer reads, as typed structs: a
//! result missing one of them is refused (exit 2) before anything is
//! written, instead of giving a page that cannot draw it. Field names follow
//! docs/json.md; unknown fields are ignored. Most fields are only
//! deserialized (that is the check); the page reads their values.
#![allow(dead_code)]

use ics_core::math::{Pose2, Pose3};
use serde::Deserialize;

/// A polyhedral part.
#[derive(Deserialize, Debug)]
pub struct PolyhedronIn {
    /// Vertices.
    pub vertices: Vec<[f64; 3]>,
    /// Faces (vertex loops).
    pub faces: Vec<Vec<usize>>,
}

/// A polygon.
#[derive(Deserialize, Debug)]
pub struct PolygonIn {
    /// Vertices, counter-clockwise.
    pub vertices: Vec<[f64; 2]>,
}

/// The `gripper` object.
#[derive(Deserialize, Debug)]
pub struct GripperIn {
    /// K.
    pub grid: usize,
    /// Hole spacing.
    pub pitch: f64,
    /// H.
    pub heights: usize,
    /// Height increment.
    pub height_step: f64,
    /// Pin tip radius.
    pub pin_radius: f64,
}

/// One grasp.
#[derive(Deserialize, Debug)]
pub struct GraspIn {
    /// Face on the bottom plate.
    pub bottom_face: usize,
    /// Faces touched by the pins.
    pub pin_faces: [usize; 3],
    /// `[column, row, height]` relative to pin 1.
    pub pins: [[i64; 3]; 3],
    /// Pin tip centres.
    pub pin_tips: [[f64; 3]; 3],
    /// δ₀.
    pub jaw_separation: f64,
    /// Part → gripper frame.
    pub pose: Pose3,
    /// Contact points.
    pub contacts: [[f64; 3]; 3],
    /// λ.
    pub equilibrium_weights: Vec<f64>,
    /// The margin (sign per docs/json.md).
    pub immobility_margin: f64,
}

/// `ics grasp --json`.
#[derive(Deserialize, Debug)]
pub struct GraspResultIn {
    /// The part.
    pub part: PolyhedronIn,
    /// The gripper.
    pub gripper: GripperIn,
    /// The grasps.
    pub grasps: Vec<GraspIn>,
}

/// A locator.
#[derive(Deserialize, Debug)]
pub struct LocatorIn {
    /// 1 or 2.
    pub plate: u8,
    /// `[column, row]`.
    pub cell: [i64; 2],
    /// Height index.
    pub height: i64,
}

/// One fixture.
#[derive(Deserialize, Debug)]
pub struct FixtureIn {
    /// The four locators.
    pub locators: [LocatorIn; 4],
    /// Their sphere centres.
    pub locator_centers: [[f64; 3]; 4],
    /// δ.
    pub plate_separation: f64,
    /// `[z₁, z₂]`.
    pub plate_levels: [f64; 2],
    /// Part → world.
    pub pose: Pose3,
    /// Contact points.
    pub contacts: [[f64; 3]; 4],
    /// λ.
    pub equilibrium_weights: [f64; 4],
    /// Positive when immobile.
    pub immobility_margin: f64,
}

/// The `fixture` (device) object.
#[derive(Deserialize, Debug)]
pub struct FixtureDeviceIn {
    /// K.
    pub grid: usize,
    /// Hole spacing.
    pub pitch: f64,
    /// H.
    pub heights: usize,
    /// Height increment.
    pub height_step: f64,
    /// Locator tip radius.
    pub locator_radius: f64,
}

/// `ics fixture --json` (not `--count-only`: that lists no fixture).
#[derive(Deserialize, Debug)]
pub struct FixtureResultIn {
    /// The part.
    pub part: PolyhedronIn,
    /// The device.
    pub fixture: FixtureDeviceIn,
    /// The fixtures.
    pub fixtures: Option<Vec<FixtureIn>>,
}

/// A configuration of `ics manipulate`: the planar pose of the bottom
/// face's frame and the part's pose.
#[derive(Deserialize, Debug)]
pub struct ConfigIn {
    /// The planar pose.
    pub pose: Pose2,
    /// The part's pose.
    pub part_pose: ics_core::math::Pose3,
}

/// One plan step of `ics manipulate`.
#[derive(Deserialize, Debug)]
pub struct ManipulateStepIn {
    /// Absolute pins `[column, row, height]` (heights may be fractional).
    pub pins: [[f64; 3]; 3],
    /// δ₀ of the step.
    pub close_to: f64,
    /// δ* of the step.
    pub open_to: f64,
    /// The configuration after the step.
    pub pose_after: ConfigIn,
}

/// The start of `ics manipulate`.
#[derive(Deserialize, Debug)]
pub struct EndpointIn {
    /// Its configuration.
    pub config: ConfigIn,
}

/// `ics manipulate --json`.
#[derive(Deserialize, Debug)]
pub struct ManipulateResultIn {
    /// The part.
    pub part: PolyhedronIn,
    /// The gripper.
    pub gripper: GripperIn,
    /// The start.
    pub from: EndpointIn,
    /// The plan.
    pub steps: Option<Vec<ManipulateStepIn>>,
}

/// One robot step.
#[derive(Deserialize, Debug)]
pub struct RobotStepIn {
    /// 0, 1 or 2.
    pub robot: usize,
    /// `"line"` or `"arc"`.
    pub motion: String,
    /// Start of the motion.
    pub from: [f64; 2],
    /// End of the motion.
    pub to: [f64; 2],
    /// Arc centre.
    pub center: Option<[f64; 2]>,
    /// Arc angle.
    pub angle: Option<f64>,
    /// The pose when immobilized after the step.
    pub pose_after: Option<Pose2>,
}

/// A role of `ics robots plan`.
#[derive(Deserialize, Debug)]
pub struct RoleIn {
    /// The opening robot.
    pub robot: usize,
    /// Its capture δ.
    pub capture_delta: f64,
    /// The planner's opening.
    pub plan_delta: f64,
}

/// `ics robots plan --json`.
#[derive(Deserialize, Debug)]
pub struct RobotPlanIn {
    /// The polygon (`part` in the typed output).
    #[serde(alias = "part")]
    pub polygon: PolygonIn,
    /// Robot radius.
    pub robot_radius: f64,
    /// The grasped edges.
    pub edges: [usize; 3],
    /// The start pose.
    pub start: Pose2,
    /// Robot centres before the first step.
    pub robots_start: [[f64; 2]; 3],
    /// One per robot.
    pub roles: Vec<RoleIn>,
    /// The steps.
    pub steps: Vec<RobotStepIn>,
    /// Counts (`obstacles`: how many obstacles the plan avoided).
    pub counts: Option<PlanCountsIn>,
}

/// The counts of `ics robots plan`.
#[derive(Deserialize, Debug)]
pub struct PlanCountsIn {
    /// Obstacles the plan avoided.
    pub obstacles: Option<usize>,
}

/// Grasp execution of `ics robots grasp`.
#[derive(Deserialize, Debug)]
pub struct ExecutionIn {
    /// Where the robots are placed.
    pub place: [[f64; 2]; 3],
    /// The closing push.
    pub push: RobotStepIn,
}

/// `ics robots grasp --json`.
#[derive(Deserialize, Debug)]
pub struct RobotGraspIn {
    /// The polygon.
    #[serde(alias = "part")]
    pub polygon: PolygonIn,
    /// Robot radius.
    pub robot_radius: f64,
    /// The pose.
    pub pose: Pose2,
    /// δ*.
    pub delta_star: f64,
    /// Region I.
    pub capture_triangle: [[f64; 2]; 3],
    /// Grasp execution.
    pub execution: ExecutionIn,
}
