//! The committed schemas (docs/schema/) are exactly what the types
//! generate.

mod common;
use common::*;

#[test]
fn committed_schemas_are_up_to_date() {
    let o = ics(&["schema", "--check", "docs/schema"]);
    assert!(
        o.status.success(),
        "{}\n(regenerate with `cargo run --release -p ics-cli -- schema --out docs/schema`)",
        stderr(&o)
    );
}

#[test]
fn schema_lists_and_prints() {
    let o = ics(&["schema"]);
    assert!(stdout(&o).lines().any(|l| l == "grasp"));
    let s: serde_json::Value = serde_json::from_str(&stdout(&ics(&["schema", "grasp"]))).unwrap();
    assert!(s["properties"]["grasps"].is_object(), "{s}");
    assert_fails(&["schema", "frobnicate"], 2, &["no schema"]);
}
