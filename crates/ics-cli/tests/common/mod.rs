//! Shared helpers of the CLI tests: run the `ics` binary, read its output,
//! and validate documents against the committed schemas (docs/schema/).
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output, Stdio};

/// Run `ics` with `args` from the repository root.
pub fn ics(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ics"))
        .args(args)
        .current_dir(repo())
        .stdin(Stdio::null())
        .output()
        .expect("the ics binary runs")
}

/// The repository root.
pub fn repo() -> PathBuf {
    [env!("CARGO_MANIFEST_DIR"), "..", ".."].iter().collect()
}

/// Stdout as text.
pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string()
}

/// Stderr as text.
pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// Stdout parsed as JSON (panics with stderr when the run failed).
pub fn json_of(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", stderr(o));
    serde_json::from_str(&stdout(o)).expect("valid JSON")
}

/// Validate a document against `docs/schema/<stem>.json`, where the stem
/// is the document's `command` with spaces as dashes.
pub fn assert_valid(doc: &serde_json::Value) {
    let command = doc["command"]
        .as_str()
        .expect("every document has a command");
    let stem = command.replace(' ', "-");
    let path = repo().join("docs/schema").join(format!("{stem}.json"));
    let schema: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display())),
    )
    .expect("a schema is JSON");
    let v = jsonschema::validator_for(&schema).expect("a valid schema");
    let errors: Vec<String> = v
        .iter_errors(doc)
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .take(10)
        .collect();
    assert!(
        errors.is_empty(),
        "{command} output does not match {}:\n{}",
        path.display(),
        errors.join("\n")
    );
    assert_eq!(doc["schema_version"], 1);
}

/// Run, expect success, parse, validate against the schema.
pub fn doc(args: &[&str]) -> serde_json::Value {
    let v = json_of(&ics(args));
    assert_valid(&v);
    v
}

/// Expect exit code `code`, an error message containing each of `words`,
/// no panic and nothing on stdout.
pub fn assert_fails(args: &[&str], code: i32, words: &[&str]) {
    let o = ics(args);
    let e = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {e}");
    for w in words {
        assert!(e.contains(w), "{args:?}: expected '{w}' in: {e}");
    }
    assert!(
        !e.contains("panicked") && !e.contains("internal error"),
        "{args:?}: {e}"
    );
    assert!(stdout(&o).is_empty(), "{args:?}: stdout should be empty");
}

/// A fresh temporary folder for one test.
pub fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ics-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Whether this process runs as root (permission tests are skipped then).
pub fn is_root() -> bool {
    Command::new("id")
        .arg("-u")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim() == "0")
        .unwrap_or(false)
}

/// `ics robots navigate` on the demo scene (the triangle of §6.4 among
/// `data/parts/obstacles.json`), as JSON.
pub const NAVIGATE_DEMO: &[&str] = &[
    "robots",
    "navigate",
    "triangle",
    "--robot-radius",
    "31",
    "--obstacles",
    "data/parts/obstacles.json",
    "--start",
    "0,0,0",
    "--goal",
    "650,120,1",
    "--json",
];

/// `ics robots plan` on the same scene, as JSON.
pub const PLAN_DEMO: &[&str] = &[
    "robots",
    "plan",
    "triangle",
    "--robot-radius",
    "31",
    "--start",
    "0,0,0",
    "--goal",
    "650,120,1",
    "--obstacles",
    "data/parts/obstacles.json",
    "--json",
];
