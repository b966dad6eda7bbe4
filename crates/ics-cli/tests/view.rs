//! End-to-end tests of `ics view`: the folder it writes from the JSON of
//! the other commands, and its refusals (exit 2, nothing written).

use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn ics(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ics"))
        .args(args)
        .current_dir(dir)
        .output()
        .expect("the ics binary runs")
}

fn repo() -> PathBuf {
    [env!("CARGO_MANIFEST_DIR"), "..", ".."].iter().collect()
}

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ics-view-test-{name}-{}", std::process::id()));
    std::fs::remove_dir_all(&d).ok();
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Run an ics command with --json and save its stdout as `file`.
fn result(dir: &Path, file: &str, args: &[&str]) -> PathBuf {
    let o = ics(args, &repo());
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let p = dir.join(file);
    std::fs::write(&p, &o.stdout).unwrap();
    p
}

/// The entries of a viewer folder's data scripts.
fn entries(out: &Path) -> Vec<Value> {
    let mut files: Vec<_> = std::fs::read_dir(out.join("data"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    files
        .iter()
        .map(|f| {
            let s = std::fs::read_to_string(f).unwrap();
            let json = s
                .strip_prefix("(window.ICS_DATA = window.ICS_DATA || []).push(")
                .and_then(|s| s.trim_end().strip_suffix(");"))
                .expect("a data script pushes one entry");
            serde_json::from_str(json).unwrap()
        })
        .collect()
}

fn listing(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    v.sort();
    v
}

#[test]
fn writes_a_self_contained_folder_for_every_kind() {
    let d = scratch("kinds");
    let obstacles = repo().join("data/parts/obstacles.json");
    let obstacles = obstacles.to_str().unwrap();
    let files = [
        result(
            &d,
            "fixture.json",
            &[
                "fixture",
                "tetrahedron",
                "--grid",
                "3",
                "--heights",
                "4",
                "--limit",
                "5",
                "--json",
                "--quiet",
            ],
        ),
        result(
            &d,
            "grasp.json",
            &[
                "grasp",
                "tetrahedron",
                "--grid",
                "4",
                "--heights",
                "6",
                "--json",
                "--with-ics",
                "--quiet",
            ],
        ),
        result(
            &d,
            "manipulate.json",
            &[
                "manipulate",
                "tetrahedron",
                "--planner",
                "discrete",
                "--ics",
                "thesis",
                "--margin",
                "0",
                "--from",
                "node:0",
                "--to",
                "node:100",
                "--json",
                "--quiet",
            ],
        ),
        result(
            &d,
            "rgrasp.json",
            &[
                "robots",
                "grasp",
                "triangle",
                "--robot-radius",
                "31",
                "--json",
            ],
        ),
        result(
            &d,
            "plan.json",
            &[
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
                obstacles,
                "--json",
            ],
        ),
    ];
    let mut args = vec!["view".to_string()];
    args.extend(
        files
            .iter()
            .map(|f| f.file_name().unwrap().to_string_lossy().to_string()),
    );
    args.extend([
        "--out".into(),
        "v".into(),
        "--obstacles".into(),
        obstacles.into(),
        "--slices".into(),
        "7".into(),
    ]);
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let o = ics(&args, &d);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(
        String::from_utf8_lossy(&o.stdout).trim(),
        format!("wrote {}", Path::new("v").join("index.html").display())
    );
    let out = d.join("v");
    assert_eq!(
        listing(&out),
        [
            ".ics-output",
            "data",
            "ics-viewer.css",
            "ics-viewer.js",
            "index.html"
        ]
    );
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    for k in 0..5 {
        assert!(
            html.contains(&format!("<script src=\"data/{k:03}.js\"></script>")),
            "{html}"
        );
    }
    // Offline: no module script, no remote URL anywhere in the page or the bundle.
    let js = std::fs::read_to_string(out.join("ics-viewer.js")).unwrap();
    assert!(!html.contains("type=\"module\"") && !html.contains("http"));
    assert!(!js.contains("https://cdn") && !js.contains("unpkg.com"));
    let e = entries(&out);
    let kinds: Vec<&str> = e.iter().map(|x| x["kind"].as_str().unwrap()).collect();
    assert_eq!(
        kinds,
        [
            "fixture",
            "grasp",
            "manipulate",
            "robots grasp",
            "robots plan"
        ]
    );
    // The results are passed through unchanged (up to the 12-digit rounding of every output).
    for (x, f) in e.iter().zip(&files) {
        let original: Value = serde_json::from_slice(&std::fs::read(f).unwrap()).unwrap();
        assert_eq!(x["result"], ics_core::output::to_value(&original).unwrap());
        assert_eq!(
            x["source"],
            f.file_name().unwrap().to_string_lossy().as_ref()
        );
    }
    // Grasps get their ICS slices, matching --with-ics's δ* and range.
    let grasps = e[1]["result"]["grasps"].as_array().unwrap();
    let slices = e[1]["extra"]["ics"].as_array().unwrap();
    assert_eq!(grasps.len(), slices.len());
    assert!(!grasps.is_empty());
    for (g, s) in grasps.iter().zip(slices) {
        if s.is_null() {
            assert!(g["delta_star"].is_null());
            continue;
        }
        let ds = s["delta_star"].as_f64().unwrap();
        assert!((ds - g["delta_star"].as_f64().unwrap()).abs() < 1e-9 * ds.max(1.0));
        let tr = s["theta_range"].as_array().unwrap();
        let gr = g["theta_range"].as_array().unwrap();
        let width = |a: &Vec<Value>| a[1].as_f64().unwrap() - a[0].as_f64().unwrap();
        // The half-width grows like √(δ* − δ₀): the 12-digit JSON moves it by ~1e-8.
        assert!((width(tr) - width(gr)).abs() < 1e-6, "{tr:?} {gr:?}");
        assert_eq!(s["slices"].as_array().unwrap().len(), 7);
    }
    // Robot plans get three capture triangles and the obstacles.
    assert_eq!(
        e[4]["extra"]["capture_triangles"].as_array().unwrap().len(),
        3
    );
    assert_eq!(e[4]["extra"]["obstacles"].as_array().unwrap().len(), 2);
    assert!(e[3]["extra"].as_object().unwrap().is_empty());

    // Writing again replaces the folder (it carries the marker).
    std::fs::write(out.join("stale.txt"), "old").unwrap();
    let o = ics(&["view", "rgrasp.json", "--out", "v"], &d);
    assert!(o.status.success());
    assert_eq!(entries(&out).len(), 1);
    assert!(!out.join("stale.txt").exists());
    // No temporary folder is left beside it.
    assert_eq!(
        listing(&d).iter().filter(|n| n.starts_with('.')).count(),
        0,
        "{:?}",
        listing(&d)
    );
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn bad_inputs_exit_2_naming_the_file_and_write_nothing() {
    let d = scratch("bad");
    let rg = result(
        &d,
        "rgrasp.json",
        &[
            "robots",
            "grasp",
            "triangle",
            "--robot-radius",
            "31",
            "--json",
        ],
    );
    let _ = rg;
    std::fs::write(d.join("broken.json"), "{\"polygon\": ").unwrap();
    std::fs::write(
        d.join("part.json"),
        "{\"name\": \"tetrahedron\", \"vertices\": []}",
    )
    .unwrap();
    result(
        &d,
        "count.json",
        &[
            "fixture",
            "tetrahedron",
            "--grid",
            "3",
            "--heights",
            "4",
            "--count-only",
            "--json",
            "--quiet",
        ],
    );
    // A manipulation result without a plan (what an unreachable goal gives).
    let mut unreachable: Value = serde_json::from_slice(
        &ics(
            &[
                "manipulate",
                "tetrahedron",
                "--planner",
                "discrete",
                "--ics",
                "thesis",
                "--margin",
                "0",
                "--from",
                "node:0",
                "--to",
                "node:100",
                "--json",
                "--quiet",
            ],
            &repo(),
        )
        .stdout,
    )
    .unwrap();
    unreachable["plan"] = Value::Null;
    unreachable["steps"] = Value::Null;
    std::fs::write(d.join("noplan.json"), unreachable.to_string()).unwrap();
    unreachable["command"] = Value::from("jamming four-robots");
    std::fs::write(d.join("four.json"), unreachable.to_string()).unwrap();
    // A manipulation result labelled as another command.
    unreachable["command"] = Value::from("jamming");
    std::fs::write(d.join("jamming.json"), unreachable.to_string()).unwrap();
    // A robot grasp whose push is not a line or arc.
    let mut bad_step: Value =
        serde_json::from_slice(&std::fs::read(d.join("rgrasp.json")).unwrap()).unwrap();
    bad_step["execution"]["push"]["motion"] = Value::from("teleport");
    std::fs::write(d.join("step.json"), bad_step.to_string()).unwrap();
    // A robot grasp of another polygon: its typed report still reads, but
    // the polygon is checked.
    let mut square = bad_step.clone();
    square["execution"]["push"]["motion"] = Value::from("line");
    square["part"]["kind"] = Value::from("polyhedron");
    std::fs::write(d.join("kind.json"), square.to_string()).unwrap();
    let cases: [(&[&str], &str); 10] = [
        (&["view", "missing.json"], "missing.json: cannot read"),
        (
            &["view", "rgrasp.json", "broken.json"],
            "broken.json: invalid JSON",
        ),
        (
            &["view", "part.json"],
            "part.json: not a result the viewer knows",
        ),
        (
            &["view", "count.json"],
            "count.json: a --count-only fixture result",
        ),
        (
            &["view", "noplan.json"],
            "noplan.json: the result has no plan",
        ),
        (
            &["view", "four.json"],
            "four.json: the viewer does not show \"jamming four-robots\" results",
        ),
        (
            &["view", "jamming.json"],
            "jamming.json: not a valid `ics jamming --json` result: ",
        ),
        (
            &["view", "step.json"],
            "step.json: not a valid `ics robots grasp --json` result: execution.push: unknown variant `teleport`",
        ),
        (
            &["view", "kind.json"],
            "kind.json: part: expected a polygon",
        ),
        (
            &["view", "rgrasp.json", "--slices", "1"],
            "--slices must be between 2 and 400",
        ),
    ];
    for (args, want) in cases {
        let o = ics(args, &d);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(want), "{args:?}: {err}");
        assert!(o.stdout.is_empty());
        assert!(
            !d.join("ics-view").exists(),
            "{args:?} wrote the default folder"
        );
    }
    assert_eq!(listing(&d).iter().filter(|n| n.starts_with('.')).count(), 0);
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn refuses_to_replace_a_folder_it_did_not_write() {
    let d = scratch("refuse");
    result(
        &d,
        "rgrasp.json",
        &[
            "robots",
            "grasp",
            "triangle",
            "--robot-radius",
            "31",
            "--json",
        ],
    );
    std::fs::create_dir_all(d.join("mine")).unwrap();
    std::fs::write(d.join("mine/notes.txt"), "keep me").unwrap();
    std::fs::write(d.join("file"), "x").unwrap();
    for (out, want) in [
        ("mine", "is a folder that ics did not write"),
        ("file", "is an existing file, not a folder"),
    ] {
        let o = ics(&["view", "rgrasp.json", "--out", out], &d);
        assert_eq!(o.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&o.stderr).contains(want));
    }
    assert_eq!(
        std::fs::read_to_string(d.join("mine/notes.txt")).unwrap(),
        "keep me"
    );
    // The default folder name.
    let o = ics(&["view", "rgrasp.json"], &d);
    assert!(o.status.success());
    assert!(d.join("ics-view/index.html").is_file() && d.join("ics-view/.ics-output").is_file());
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn obstacles_go_only_to_the_plans_that_avoided_them() {
    let d = scratch("obstacles");
    let obstacles = repo().join("data/parts/obstacles.json");
    let obstacles = obstacles.to_str().unwrap();
    let base = [
        "robots",
        "plan",
        "triangle",
        "--robot-radius",
        "31",
        "--start",
        "0,0,0",
    ];
    let free = [&base[..], &["--goal", "300,100,1", "--json"]].concat();
    let around = [
        &base[..],
        &["--goal", "650,120,1", "--obstacles", obstacles, "--json"],
    ]
    .concat();
    result(&d, "free.json", &free);
    result(&d, "around.json", &around);
    let o = ics(
        &[
            "view",
            "free.json",
            "around.json",
            "--obstacles",
            obstacles,
            "--out",
            "v",
        ],
        &d,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let e = entries(&d.join("v"));
    assert!(e[0]["extra"].get("obstacles").is_none());
    assert_eq!(e[1]["extra"]["obstacles"].as_array().unwrap().len(), 2);
    // Without --obstacles: a note, and the plan is drawn without them.
    let o = ics(&["view", "around.json", "--out", "v"], &d);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("pass --obstacles FILE"));
    // A file with another number of obstacles is refused.
    std::fs::write(
        d.join("one.json"),
        r#"{"obstacles": [{"vertices": [[0, 0], [1, 0], [0, 1]]}]}"#,
    )
    .unwrap();
    let o = ics(
        &[
            "view",
            "around.json",
            "--obstacles",
            "one.json",
            "--out",
            "w",
        ],
        &d,
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr)
        .contains("around.json: the plan avoided 2 obstacles but --obstacles gives 1"));
    assert!(!d.join("w").exists());
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn writes_the_capture_disc_navigation_and_jamming_kinds() {
    let d = scratch("ch6");
    let obstacles = repo().join("data/parts/obstacles.json");
    let obstacles = obstacles.to_str().unwrap();
    let micad = [
        "robots",
        "micad",
        "pentagon",
        "--robot-radius",
        "5",
        "--json",
    ];
    result(&d, "micad.json", &micad);
    let nav = [
        "robots",
        "navigate",
        "triangle",
        "--robot-radius",
        "31",
        "--start",
        "0,0,0",
        "--goal",
        "650,120,1",
        "--obstacles",
        obstacles,
        "--json",
    ];
    result(&d, "nav.json", &nav);
    let follow = [
        "robots",
        "follow",
        "triangle",
        "--robot-radius",
        "31",
        "--path",
        "nav.json",
        "--json",
    ];
    let o = ics(&follow, &d);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    std::fs::write(d.join("follow.json"), &o.stdout).unwrap();
    let jam = [
        "jamming",
        "triangle",
        "--friction-angle",
        "20",
        "--robot-radius",
        "5",
        "--sweep",
        "direction",
        "--steps",
        "9",
        "--json",
    ];
    result(&d, "jam.json", &jam);
    let o = ics(
        &[
            "view",
            "micad.json",
            "nav.json",
            "follow.json",
            "jam.json",
            "--obstacles",
            obstacles,
            "--out",
            "v",
        ],
        &d,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let e = entries(&d.join("v"));
    let kinds: Vec<&str> = e.iter().map(|x| x["kind"].as_str().unwrap()).collect();
    assert_eq!(
        kinds,
        [
            "robots micad",
            "robots navigate",
            "robots follow",
            "jamming"
        ]
    );
    // MICaD: one entry per triple with discs, the chosen one first, each with
    // its envelope.
    let m = &e[0];
    let micads = m["extra"]["micads"].as_array().unwrap();
    let with_discs = m["result"]["counts"]["with_discs"].as_u64().unwrap() as usize;
    assert_eq!(micads.len(), with_discs);
    assert_eq!(micads[0]["edges"], m["result"]["edges"]);
    assert_eq!(micads[0]["radius"], m["result"]["radius"]);
    assert!(micads
        .iter()
        .all(|x| !x["envelope"].as_array().unwrap().is_empty()));
    // Navigation: one group per three steps, each with the path pose that
    // holds it and its swept envelope; the obstacles go with it.
    let n = &e[1];
    let groups = n["extra"]["follow"]["groups"].as_array().unwrap();
    assert_eq!(
        groups.len(),
        n["result"]["counts"]["groups"].as_u64().unwrap() as usize
    );
    assert_eq!(
        3 * groups.len(),
        n["result"]["steps"].as_array().unwrap().len()
    );
    assert!(groups.iter().all(|g| g["envelope"]["outlines"]
        .as_array()
        .is_some_and(|o| !o.is_empty())));
    assert_eq!(n["extra"]["obstacles"].as_array().unwrap().len(), 2);
    // Path following avoided no obstacle: none are drawn with it.
    assert!(e[2]["extra"].get("obstacles").is_none());
    assert!(!e[2]["extra"]["follow"]["groups"]
        .as_array()
        .unwrap()
        .is_empty());
    // Jamming: configurations across the orientations, the ones in
    // [θ′, θ″] marked.
    let j = &e[3];
    let (cw, ccw) = (
        j["result"]["theta_cw"].as_f64().unwrap(),
        j["result"]["theta_ccw"].as_f64().unwrap(),
    );
    let contacts = j["extra"]["jamming"]["contacts"].as_array().unwrap();
    assert!(contacts.len() > 20);
    for c in contacts {
        let th = c["theta"].as_f64().unwrap();
        let inside = th >= cw - 1e-9 && th <= ccw + 1e-9;
        assert_eq!(c["jams"].as_bool().unwrap(), inside, "θ = {th}");
    }
    assert!(contacts.iter().any(|c| !c["jams"].as_bool().unwrap()));

    // A navigation read against another robot radius is refused, naming it.
    let mut other: Value =
        serde_json::from_slice(&std::fs::read(d.join("nav.json")).unwrap()).unwrap();
    other["robots"]["robot_radius"] = Value::from(20.0);
    std::fs::write(d.join("other.json"), other.to_string()).unwrap();
    let o = ics(
        &["view", "other.json", "--obstacles", obstacles, "--out", "w"],
        &d,
    );
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("other.json: micad: the discs of edges"),
        "{err}"
    );
    assert!(!d.join("w").exists());
    std::fs::remove_dir_all(&d).ok();
}
