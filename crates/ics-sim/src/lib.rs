//! # ics-sim
//!
//! Physics-based checks of the planners' guarantees (simulation of grasps and pushes). See the project README for the status.
