//! Hand-built JSON pieces still used by commands that have not moved to
//! typed results yet (issue 10). Everything here goes away once the last
//! command prints a typed report; new code must not use it.

use crate::progress::Progress;
use ics_core::geometry::ConvexPolyhedron;
use ics_gripper::{enumerate_grasps, GraspSet, GripperParams, Pruning};
use serde_json::Value;
use std::time::Instant;

/// The pruning argument (now the library enum, parsed with `FromStr`).
pub type PruningArg = Pruning;

/// Enumerate grasps with a progress bar; returns the set and the seconds.
pub fn plan(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    pruning: Pruning,
    quiet: bool,
) -> anyhow::Result<(GraspSet, f64)> {
    let (quads, _) = ics_gripper::face_quadruples(part, params);
    let bar = Progress::new(quads.len() as u64, "grasps", quiet);
    let t = Instant::now();
    let set = enumerate_grasps(part, params, pruning, &|n| bar.set(n as u64))?;
    bar.finish();
    Ok((set, t.elapsed().as_secs_f64()))
}

/// The `part` object.
pub fn part_json(name: &str, s: &ConvexPolyhedron) -> Value {
    ics_core::output::to_value(&ics_core::report::PartReport::polyhedron(name, s))
        .expect("a part serializes")
}

/// The `gripper` object.
pub fn gripper_json(p: &GripperParams) -> Value {
    ics_core::output::to_value(p).expect("parameters serialize")
}
