//! The JSON Schemas of every command's output, generated from the typed
//! results (docs/schema/, docs/json.md). `ics schema --check docs/schema`
//! (run by the tests) fails when the committed files differ.

use ics_core::output::Document;
use schemars::{schema_for, Schema};

/// `(file stem, schema)` for every command that prints a document; the
/// stem is the command with spaces as dashes (`robots plan` →
/// `robots-plan`).
pub fn all() -> Vec<(&'static str, Schema)> {
    let mut v = vec![
        (
            "part-show",
            schema_for!(Document<'static, ics_core::report::PartShow>),
        ),
        (
            "part-list",
            schema_for!(Document<'static, ics_io::library::PartList>),
        ),
        (
            "mobility",
            schema_for!(Document<'static, ics_core::mobility::MobilityReport>),
        ),
        (
            "grasp",
            schema_for!(Document<'static, ics_gripper::GraspReport>),
        ),
        (
            "fixture",
            schema_for!(Document<'static, ics_fixture::FixtureReport>),
        ),
        (
            "manipulate",
            schema_for!(Document<'static, ics_gripper::ManipulationReport>),
        ),
        (
            "robots-grasp",
            schema_for!(Document<'static, ics_robots::report::GraspReport>),
        ),
        (
            "robots-plan",
            schema_for!(Document<'static, ics_robots::report::PlanReport>),
        ),
        (
            "robots-micad",
            schema_for!(Document<'static, ics_robots::report::MicadReport>),
        ),
        (
            "robots-follow",
            schema_for!(Document<'static, ics_robots::report::NavigationReport>),
        ),
        (
            "robots-navigate",
            schema_for!(Document<'static, ics_robots::report::NavigationReport>),
        ),
        (
            "jamming",
            schema_for!(Document<'static, ics_friction::report::JammingReport>),
        ),
        (
            "jamming-four-robots",
            schema_for!(Document<'static, ics_friction::report::FourRobotReport>),
        ),
        (
            "simulate",
            schema_for!(Document<'static, ics_sim::SimReport>),
        ),
    ];
    for (name, s) in v.iter_mut() {
        pin_command(name, s);
    }
    v
}

/// Fix `command` and `schema_version` to this command's values and title
/// the schema after it.
fn pin_command(stem: &str, s: &mut Schema) {
    let command = stem.replace('-', " ");
    let o = s.ensure_object();
    o.insert("title".into(), format!("ics {command} --json").into());
    o.insert(
        "description".into(),
        format!("The document printed by `ics {command} --json` (docs/json.md).").into(),
    );
    if let Some(p) = o.get_mut("properties").and_then(|p| p.as_object_mut()) {
        if let Some(c) = p.get_mut("command").and_then(|c| c.as_object_mut()) {
            c.insert("const".into(), command.into());
        }
        if let Some(c) = p.get_mut("schema_version").and_then(|c| c.as_object_mut()) {
            c.insert("const".into(), ics_core::output::SCHEMA_VERSION.into());
        }
    }
}

/// The pretty text of a schema file (with a final newline).
pub fn text(s: &Schema) -> String {
    let mut t = serde_json::to_string_pretty(s).expect("a schema serializes");
    t.push('\n');
    t
}
