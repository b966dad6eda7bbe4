//! # ics-sim
//!
//! Physics checks of the planners' guarantees with rapier (rapier3d-f64 for
//! the gripper, rapier2d-f64 for the disc robots): the driven elements are
//! kinematic bodies that follow the planned motions, the part is dynamic,
//! contacts are frictionless unless a coefficient is given, and everything
//! moves quasi-statically ([`EngineSettings`]). See docs/theory.md,
//! "Physics checks".
//!
//! Scenarios: gripper closings from V(δ*) ([`gripper`], [`closing`]),
//! in-hand plans ([`closing`]), ch. 5 robot plans ([`robot_plan`]), ch. 6
//! navigation and path-following plans ([`navigation`]) and push grasps
//! with friction ([`friction`]), run and summarised by [`run`].

pub mod closing;
mod convert;
pub mod friction;
pub mod gripper;
pub mod input;
pub mod navigation;
pub mod report;
pub mod robot_plan;
pub mod robots;
pub mod run;
pub mod sample;
pub mod settings;

pub use report::SimReport;
pub use run::{simulate, SimOptions};

pub use settings::EngineSettings;
