//! # ics-robots
//!
//! Three disc-shaped robots of thesis chapters 5–6 (1-DOF and 2-DOF ICS regions, capture discs, motion planning). See the project README for the status.
