//! End-to-end tests of the `ics` binary: output formats, exit codes and
//! error messages.

use std::path::PathBuf;
use std::process::{Command, Output};

fn ics(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ics"))
        .args(args)
        .current_dir(repo())
        .output()
        .expect("the ics binary runs")
}

fn repo() -> PathBuf {
    [env!("CARGO_MANIFEST_DIR"), "..", ".."].iter().collect()
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

#[test]
fn help_lists_every_subcommand() {
    let o = ics(&["--help"]);
    assert!(o.status.success());
    let s = stdout(&o);
    for c in ["part", "mobility", "demo"] {
        assert!(
            s.lines().any(|l| l.trim_start().starts_with(c)),
            "--help does not list {c}:\n{s}"
        );
    }
}

#[test]
fn part_show_json_has_the_documented_keys() {
    let o = ics(&["part", "show", "tetrahedron", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_eq!(v["name"], "tetrahedron");
    assert_eq!(v["vertices"].as_array().unwrap().len(), 4);
    assert_eq!(v["faces"].as_array().unwrap().len(), 4);
    let normals = v["normals"].as_array().unwrap();
    assert_eq!(normals.len(), 4);
    for n in normals {
        let n: Vec<f64> = n
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!((n.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-9);
    }
    let o = ics(&["part", "show", "data/parts/hexagon.json", "--json"]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_eq!(v["kind"], "polygon");
    assert_eq!(v["faces"].as_array().unwrap().len(), 6);
}

#[test]
fn bad_input_exits_2_with_a_message_naming_the_file() {
    let cases = [
        ("data/bad-parts/nonconvex.off", "not convex"),
        ("data/bad-parts/open.off", "open"),
        ("data/bad-parts/degenerate.off", "degenerate"),
        ("data/bad-parts/duplicate.off", "duplicate"),
        ("data/bad-parts/nan.off", "not a finite number"),
        ("data/bad-parts/empty.off", "empty"),
        ("data/bad-parts/part.xyz", "unknown part format"),
        ("data/bad-parts/truncated.off", "ends after"),
        ("data/bad-parts/nonconvex_polygon.json", "not convex"),
        ("data/bad-parts/clockwise_polygon.json", "counter-clockwise"),
        ("data/bad-parts/syntax.json", "invalid JSON"),
        ("data/no/such/file.off", "no such file"),
    ];
    for (file, what) in cases {
        let o = ics(&["part", "show", file]);
        assert_eq!(o.status.code(), Some(2), "{file}: {}", stderr(&o));
        let e = stderr(&o);
        let name = file.rsplit('/').next().unwrap();
        assert!(
            e.contains(name),
            "{file}: message does not name the file: {e}"
        );
        assert!(e.contains(what), "{file}: expected '{what}' in: {e}");
        assert!(
            !e.contains("panicked") && !e.contains("RUST_BACKTRACE"),
            "{file}: {e}"
        );
        assert!(stdout(&o).is_empty(), "{file}: nothing on stdout");
    }
    let o = ics(&["part", "show"]);
    assert_eq!(o.status.code(), Some(2));
    let o = ics(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn mobility_command_classifies_golden_cases() {
    let o = ics(&[
        "mobility",
        "data/cases/ch2/triangle_midpoints.json",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["mobility"], "SecondOrderImmobile");
    assert_eq!(v["stable"], true);
    let o = ics(&[
        "mobility",
        "data/cases/ch2/square_three_midpoints.json",
        "--json",
    ]);
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["mobility"], "Mobile");
    let o = ics(&["mobility", "data/bad-parts/syntax.json"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn demo_writes_a_report() {
    let dir = std::env::temp_dir().join(format!("ics-demo-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let o = ics(&["demo", "--quiet", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("index.html"));
    let html = std::fs::read_to_string(dir.join("index.html")).expect("index.html");
    for id in ["parts", "mobility", "core"] {
        assert!(
            html.contains(&format!("id=\"{id}\"")),
            "section {id} missing"
        );
    }
    // Every referenced file exists.
    for cap in html
        .split("src=\"")
        .skip(1)
        .chain(html.split("href=\"").skip(1))
    {
        let rel = cap.split('"').next().unwrap();
        if rel.starts_with('#') || rel.starts_with("http") {
            continue;
        }
        assert!(dir.join(rel).exists(), "missing {rel}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
