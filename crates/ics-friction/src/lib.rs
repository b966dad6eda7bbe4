//! # ics-friction
//!
//! Jamming of push grasps under Coulomb friction (thesis chapter 7). See the project README for the status.
