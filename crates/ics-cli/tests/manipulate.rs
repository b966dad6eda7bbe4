//! End-to-end tests of `ics manipulate`: the typed JSON (validated against
//! the schema of `ics_gripper::ManipulationReport`), the text output, the
//! pictures, bad input (exit 2) and no plan (exit 3).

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

fn json(args: &[&str]) -> serde_json::Value {
    let o = ics(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("valid JSON")
}

/// Small and quick: a 4×4 plate.
const SMALL: [&str; 6] = ["--grid", "4", "--heights", "6", "--quiet", "--json"];

fn manipulate(extra: &[&str]) -> serde_json::Value {
    let mut a = vec!["manipulate", "tetrahedron"];
    a.extend_from_slice(&SMALL);
    a.extend_from_slice(extra);
    json(&a)
}

/// Every document validates against the schema of the library type.
fn validate(v: &serde_json::Value) {
    let schema = serde_json::to_value(schemars::schema_for!(ics_gripper::ManipulationReport))
        .expect("schema");
    let validator = jsonschema::validator_for(&schema).expect("a valid schema");
    let errors: Vec<String> = validator.iter_errors(v).map(|e| e.to_string()).collect();
    assert!(errors.is_empty(), "schema errors: {errors:?}");
    assert_eq!(v["schema_version"], 1);
    assert_eq!(v["command"], "manipulate");
}

/// The documented step format, for either planner.
fn check_steps(v: &serde_json::Value) {
    let steps = v["steps"].as_array().unwrap();
    assert_eq!(
        v["counts"]["moves"].as_u64().unwrap() as usize + 1,
        steps.len()
    );
    let k = v["gripper"]["grid"].as_i64().unwrap();
    let hmax = v["gripper"]["heights"].as_f64().unwrap() - 1.0;
    for (i, s) in steps.iter().enumerate() {
        assert_eq!(s["step"].as_u64().unwrap() as usize, i);
        let open = s["open_to"].as_f64().unwrap();
        let close = s["close_to"].as_f64().unwrap();
        assert!(open >= close - 1e-9, "{s}");
        let pins = s["pins"].as_array().unwrap();
        assert_eq!(pins.len(), 3);
        let mut heights = Vec::new();
        for p in pins {
            let p = p.as_array().unwrap();
            assert!((0..k).contains(&p[0].as_i64().unwrap()));
            assert!((0..k).contains(&p[1].as_i64().unwrap()));
            let h = p[2].as_f64().unwrap();
            assert!((-1e-9..=hmax + 1e-9).contains(&h), "{h}");
            heights.push(h);
        }
        // The lowest pin is at height 0.
        assert!(heights.iter().copied().fold(f64::INFINITY, f64::min).abs() < 1e-9);
        let pose = &s["pose_after"];
        assert!(pose["pose"]["theta"].is_number());
        assert_eq!(pose["pose"]["translation"].as_array().unwrap().len(), 2);
        assert_eq!(pose["part_pose"]["rotation"].as_array().unwrap().len(), 3);
        assert!(["immobilize", "cage"].contains(&s["kind"].as_str().unwrap()));
    }
    let last = steps.last().unwrap();
    assert_eq!(last["kind"], "immobilize");
    assert_eq!(last["pose_after"], v["to"]["config"]);
    assert_eq!(steps[0]["pose_after"], v["from"]["config"]);
}

#[test]
fn plans_between_nodes_for_both_planners() {
    for planner in ["discrete", "icsu"] {
        let v = manipulate(&["--planner", planner, "--from", "node:0", "--to", "node:0"]);
        validate(&v);
        assert_eq!(v["model"]["planner"], planner);
        assert_eq!(v["model"]["ics"], "exact");
        assert_eq!(v["counts"]["moves"], 0);
        assert!(v["counts"]["nodes"].as_u64().unwrap() > 100);
        assert!(v["counts"]["edges"].as_u64().unwrap() > 0);
        check_steps(&v);
    }
}

#[test]
fn plans_between_poses_with_continuous_heights() {
    // Two poses on face 1, far apart in orientation: a plan of several
    // moves with fractional heights.
    let v = manipulate(&[
        "--from",
        "1.5,1.5,0",
        "--to",
        "1.5,1.5,2",
        "--bottom-face",
        "1",
    ]);
    validate(&v);
    assert_eq!(v["from"]["requested"], serde_json::json!([1.5, 1.5, 0.0]));
    assert_eq!(v["from"]["config"]["bottom_face"], 1);
    let moves = v["counts"]["moves"].as_u64().unwrap();
    assert!(moves >= 2, "{moves}");
    check_steps(&v);
    let fractional = v["steps"]
        .as_array()
        .unwrap()
        .iter()
        .flat_map(|s| s["pins"].as_array().unwrap().clone())
        .any(|p| p[2].as_f64().unwrap().fract().abs() > 1e-6);
    assert!(fractional, "continuous heights expected");
    // The orientation changes along the plan.
    let t0 = v["from"]["config"]["pose"]["theta"].as_f64().unwrap();
    let t1 = v["to"]["config"]["pose"]["theta"].as_f64().unwrap();
    assert!((t0 - t1).abs() > 0.5);
}

#[test]
fn thesis_model_discrete_plan_and_text_output() {
    let mut a = vec!["manipulate", "tetrahedron", "--grid", "4", "--heights", "6"];
    a.extend_from_slice(&[
        "--quiet",
        "--planner",
        "discrete",
        "--ics",
        "thesis",
        "--margin",
        "0",
        "--from",
        "node:0",
        "--to",
        "node:0",
    ]);
    let o = ics(&a);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = stdout(&o);
    assert!(s.contains("discrete planner, thesis ICS regions"), "{s}");
    assert!(s.contains("plan of 0 moves"), "{s}");
    a.push("--json");
    let v = json(&a);
    validate(&v);
    // No reserve: the step opens to the thesis's δ*.
    let st = &v["steps"][0];
    assert!(st["open_to"].as_f64().unwrap() >= st["close_to"].as_f64().unwrap());
    assert_eq!(v["model"]["margin"], 0.0);
}

#[test]
fn pictures_go_into_a_folder() {
    let dir = std::env::temp_dir().join(format!("ics-manipulate-svg-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let mut a = vec!["manipulate", "tetrahedron"];
    a.extend_from_slice(&SMALL);
    a.extend_from_slice(&["--from", "node:0", "--to", "node:0", "--svg", d]);
    let _ = json(&a);
    for f in ["plan.svg", "goal-ics.svg", "goal-sinusoids.svg"] {
        let s = std::fs::read_to_string(dir.join(f)).unwrap_or_else(|e| panic!("{f}: {e}"));
        assert!(s.starts_with("<svg"), "{f}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
    // A file where the folder should go is bad input, found before any
    // computing.
    let file = std::env::temp_dir().join(format!("ics-manipulate-file-{}", std::process::id()));
    std::fs::write(&file, "x").unwrap();
    let mut a = vec!["manipulate", "tetrahedron"];
    a.extend_from_slice(&SMALL);
    a.extend_from_slice(&[
        "--from",
        "node:0",
        "--to",
        "node:0",
        "--svg",
        file.to_str().unwrap(),
    ]);
    let o = ics(&a);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stdout(&o).is_empty());
    std::fs::remove_file(&file).unwrap();
}

#[test]
fn bad_requests_exit_2_naming_the_flag() {
    let cases: [(&[&str], &str); 11] = [
        (&["--from", "1,2", "--to", "node:0"], "--from"),
        (&["--from", "node:x", "--to", "node:0"], "--from"),
        (
            &["--from", "node:0", "--to", "node:99999999"],
            "--to: node 99999999 does not exist",
        ),
        (&["--from", "a,b,c", "--to", "node:0"], "--from"),
        // Issue 9: an arbitrary node was picked for a pose off the plate.
        (
            &["--from", "1e300,0,0", "--to", "node:0"],
            "--from: position (1e300, 0) is off the plate",
        ),
        (&["--from", "0,-7,0", "--to", "node:0"], "off the plate"),
        (&["--from", "nan,0,0", "--to", "node:0"], "--from"),
        (&["--from", "1,1,inf", "--to", "node:0"], "--from"),
        (
            &["--from", "node:0", "--to", "node:0", "--margin", "1.5"],
            "--margin",
        ),
        (
            &["--from", "1,1,0", "--to", "node:0", "--bottom-face", "9"],
            "--bottom-face 9",
        ),
        (
            &["--from", "node:0", "--to", "node:0", "--planner", "magic"],
            "magic",
        ),
    ];
    for (extra, msg) in cases {
        let mut a = vec![
            "manipulate",
            "tetrahedron",
            "--grid",
            "4",
            "--quiet",
            "--json",
        ];
        a.extend_from_slice(extra);
        let o = ics(&a);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(msg), "{extra:?}: {}", stderr(&o));
        assert!(stdout(&o).is_empty(), "{extra:?}: output on stdout");
        assert!(!stderr(&o).contains("panicked"));
    }
    // A missing part file.
    let o = ics(&[
        "manipulate",
        "no/such.off",
        "--from",
        "node:0",
        "--to",
        "node:0",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no/such.off"), "{}", stderr(&o));
}

#[test]
fn no_plan_exits_3() {
    // Different bottom faces: valid requests, but no move changes the face.
    let mut a = vec!["manipulate", "tetrahedron"];
    a.extend_from_slice(&SMALL);
    a.extend_from_slice(&["--from", "1.5,1.5,0", "--to", "1.5,1.5,0"]);
    let f0 = [a.clone(), vec!["--bottom-face", "0"]].concat();
    let v0 = json(&f0);
    let f1 = [a.clone(), vec!["--bottom-face", "1"]].concat();
    let v1 = json(&f1);
    let (n0, n1) = (
        v0["from"]["node"].as_u64().unwrap().to_string(),
        v1["from"]["node"].as_u64().unwrap().to_string(),
    );
    let mut b = vec!["manipulate", "tetrahedron"];
    b.extend_from_slice(&SMALL);
    let from = format!("node:{n0}");
    let to = format!("node:{n1}");
    b.extend_from_slice(&["--from", &from, "--to", &to]);
    let o = ics(&b);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    assert!(stderr(&o).contains("face"), "{}", stderr(&o));
    assert!(stdout(&o).is_empty());
    // A goal that the start cannot reach: find one from the thesis's
    // discrete graph, which is far from connected.
    let mut c = vec!["manipulate", "tetrahedron"];
    c.extend_from_slice(&SMALL);
    c.extend_from_slice(&["--planner", "discrete", "--ics", "thesis"]);
    let mut found = false;
    for goal in 1..40 {
        let to = format!("node:{goal}");
        let o = ics(&[c.clone(), vec!["--from", "node:0", "--to", &to]].concat());
        match o.status.code() {
            Some(3) => {
                assert!(stderr(&o).contains("not reachable"), "{}", stderr(&o));
                assert!(stdout(&o).is_empty());
                found = true;
                break;
            }
            Some(0) => {}
            other => panic!("{other:?}: {}", stderr(&o)),
        }
    }
    assert!(found, "every goal was reachable from node 0");
}
