//! The fields that the viewer reads from the two results that are not
//! typed reports of their library yet (`ics fixture`, `ics manipulate`):
//! a result missing one of them is refused (exit 2) before anything is
//! written, instead of giving a page that cannot draw it. Field names follow
//! docs/json.md; unknown fields are ignored. Most fields are only
//! deserialized (that is the check); the page reads their values. Every
//! other kind is read through its library's report type (see `mod.rs`).
#![allow(dead_code)]

use ics_core::math::{Pose2, Pose3};
use ics_core::report::PartReport;
use ics_gripper::GripperParams;
use serde::Deserialize;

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
    pub part: PartReport,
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
    pub part: PartReport,
    /// The gripper.
    pub gripper: GripperParams,
    /// The start.
    pub from: EndpointIn,
    /// The plan.
    pub steps: Option<Vec<ManipulateStepIn>>,
}
