//! The JSON Schemas of every command's output, generated from the typed
//! results (docs/schema/, docs/json.md). `ics schema --check docs/schema`
//! (run by the tests) fails when the committed files differ.

use ics_core::output::Document;
use schemars::{schema_for, Schema};

/// `(file stem, schema)` for every command that prints a document; the
/// stem is the command with spaces as dashes (`robots plan` →
/// `robots-plan`).
pub fn all() -> Vec<(&'static str, Schema)> {
    vec![
        ("part-show", schema_for!(Document<'static, crate::cmd::part::PartShow>)),
        ("part-list", schema_for!(Document<'static, crate::cmd::part::PartList>)),
        (
            "mobility",
            schema_for!(Document<'static, ics_core::mobility::MobilityReport>),
        ),
        ("grasp", schema_for!(Document<'static, ics_gripper::GraspReport>)),
    ]
}

/// The pretty text of a schema file (with a final newline).
pub fn text(s: &Schema) -> String {
    let mut t = serde_json::to_string_pretty(s).expect("a schema serializes");
    t.push('\n');
    t
}
