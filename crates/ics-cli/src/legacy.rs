//! Hand-built JSON pieces still used by commands that have not moved to
//! typed results yet (issue 10). Everything here goes away once the last
//! command prints a typed report; new code must not use it.

use ics_core::geometry::ConvexPolyhedron;
use ics_gripper::Pruning;
use serde_json::Value;

/// The pruning argument (now the library enum, parsed with `FromStr`).
pub type PruningArg = Pruning;

/// The `part` object.
pub fn part_json(name: &str, s: &ConvexPolyhedron) -> Value {
    ics_core::output::to_value(&ics_core::report::PartReport::polyhedron(name, s))
        .expect("a part serializes")
}
