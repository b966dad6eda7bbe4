//! # ics-robots
//!
//! Three disc robots caging and manipulating a convex polygon (thesis ch. 5).
//! The polygon is grown by the robot radius and the robots are shrunk to
//! points, so every robot position here is a robot centre.
//!
//! * [`grasp`]: immobilizing placements on three edges (§5.2.1–5.2.2);
//! * [`cage`]: the contact curve (5.3), the maximum opening δ* from the
//!   critical curves (5.6), the orientation range and the 2-DOF capture
//!   triangle I of Lemma 1 (§5.2.3–5.3);
//! * [`motion`]: grasp execution, rotations by arcs and translations by two
//!   opposite rotations (§5.4);
//! * [`planner`]: start-to-goal plans (rotate, then translate) and the
//!   potential-field planner among obstacles (§5.5);
//! * [`flood`]: a brute-force (x, y, θ) flood fill that checks cages
//!   independently of the closed forms.

pub mod cage;
pub mod clearance;
pub mod envelope;
pub mod error;
pub mod flood;
pub mod follow;
pub mod global;
pub mod grasp;
pub mod micad;
pub mod motion;
pub mod navigate;
pub mod obstacles;
pub mod planner;
pub mod report;
pub mod scenes;

pub use cage::{analyze_cage, analyze_cage_with, CageAnalysis, CageOptions, CaptureTriangle};
pub use error::RobotsError;
pub use grasp::{immobilizing_grasp, Grasp};
pub use motion::{Motion, Step};
pub use navigate::{navigate, navigate_watched};
pub use planner::{plan, plan_watched, ObstaclePlanner, PlanOptions, RobotPlan};
