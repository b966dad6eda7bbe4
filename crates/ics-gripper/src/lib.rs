//! # ics-gripper
//!
//! The reconfigurable gripper of thesis chapter 4 (a bare bottom plate and
//! a top plate with a K×K grid of pins). Grasp enumeration (§4.3) and
//! in-hand manipulation (§4.4) land here; see the project README for their
//! status.
