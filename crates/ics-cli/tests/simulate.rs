//! `ics simulate` end to end: planner JSON in, physics report out
//! (issue 11's acceptance runs for the gripper, smaller runs for the
//! others; `ics bench simulate` runs the full counts). Every report is
//! validated against docs/schema/simulate.json.

mod common;

use common::{assert_valid, ics};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ics-sim-test-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

fn write_output(args: &[&str], file: &Path) {
    let o = ics(args);
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::write(file, &o.stdout).unwrap();
}

/// `ics simulate FILE --json --quiet EXTRA...`, parsed and validated
/// against the committed schema.
fn simulate(file: &Path, extra: &[&str]) -> serde_json::Value {
    let f = file.to_str().unwrap();
    let mut args = vec!["simulate", f, "--json", "--quiet"];
    args.extend_from_slice(extra);
    let o = ics(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("valid JSON");
    assert_eq!(v["command"], "simulate");
    assert_valid(&v);
    v
}

fn gripper_acceptance(part: &str, file: &str) {
    let j = tmp(file);
    write_output(&["grasp", part, "--with-ics", "--json"], &j);
    let v = simulate(&j, &["--samples", "200", "--seed", "11"]);
    assert_eq!(v["input"], "grasp");
    assert_eq!(v["scenario"], "gripper_closing");
    assert_eq!(v["runs"], 200);
    let rate = v["success_rate"].as_f64().unwrap();
    assert!(
        rate >= 0.99,
        "{part}: success rate {rate}: {}",
        v["failures"]
    );
    // Every failure is reproducible: its seed replays it exactly.
    if let Some(f) = v["failures"].as_array().unwrap().first() {
        let seed = f["seed"].as_u64().unwrap().to_string();
        let r = simulate(&j, &["--replay", &seed]);
        assert_eq!(r["records"][0]["start"], f["start"]);
        assert_eq!(r["records"][0]["position_error"], f["position_error"]);
    }
    // The starts cover the region, not only its centre: spread in θ.
    let th: Vec<f64> = v["records"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| r["start"][2].as_f64().unwrap())
        .collect();
    assert!(th.iter().any(|t| (t - th[0]).abs() > 0.05));
}

#[test]
fn gripper_closing_acceptance_tetrahedron() {
    gripper_acceptance("tetrahedron", "tet.json");
}

#[test]
fn gripper_closing_acceptance_decahedron() {
    gripper_acceptance("decahedron", "dec.json");
}

#[test]
fn gripper_closing_acceptance_irregular_part() {
    gripper_acceptance("data/parts/irregular_heptahedron.off", "irr.json");
}

#[test]
fn in_hand_plan_every_step_ends_at_its_planned_pose() {
    let j = tmp("man.json");
    write_output(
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
            "node:11446",
            "--to",
            "node:14489",
            "--json",
            "--quiet",
        ],
        &j,
    );
    let plan: serde_json::Value = serde_json::from_slice(&std::fs::read(&j).unwrap()).unwrap();
    let n = plan["steps"].as_array().unwrap().len();
    assert!(n > 10);
    let v = simulate(&j, &["--samples", "2"]);
    assert_eq!(v["scenario"], "in_hand_plan");
    assert_eq!(v["successes"], 2);
    assert_eq!(v["left_region"], 0);
    let steps = v["in_hand_steps"].as_array().unwrap();
    assert_eq!(steps.len(), n);
    for s in &steps[1..] {
        // The part was in the next node's region when its pins were set.
        assert!(s["entry_clearance"].as_f64().unwrap() > -1e-3);
        assert!(s["closing"]["rotation_error"].as_f64().unwrap() < 1e-3);
    }
}

/// The default in-hand plans (ICSU, continuous heights, exact regions;
/// issue 14) are replayed too, pins with their shafts.
#[test]
fn icsu_plan_is_replayed() {
    let j = tmp("icsu.json");
    write_output(
        &[
            "manipulate",
            "tetrahedron",
            "--from",
            "1.5,1.5,0",
            "--to",
            "1.5,1.5,2",
            "--bottom-face",
            "1",
            "--json",
            "--quiet",
        ],
        &j,
    );
    let plan: serde_json::Value = serde_json::from_slice(&std::fs::read(&j).unwrap()).unwrap();
    assert_eq!(plan["model"]["planner"], "icsu");
    let n = plan["steps"].as_array().unwrap().len();
    assert!(n > 5);
    let v = simulate(&j, &["--samples", "1"]);
    assert_eq!(v["scenario"], "in_hand_plan");
    assert_eq!(v["successes"], 1);
    assert_eq!(v["left_region"], 0);
    let steps = v["in_hand_steps"].as_array().unwrap();
    assert_eq!(steps.len(), n);
    for s in &steps[1..] {
        assert!(s["entry_clearance"].as_f64().unwrap() > -1e-3);
        assert_eq!(s["caged"], false);
    }
}

#[test]
fn robots_plan_perturbed_executions_reach_the_goal() {
    let j = tmp("rp.json");
    write_output(
        &[
            "robots",
            "plan",
            "triangle",
            "--robot-radius",
            "31",
            "--start",
            "0,0,0",
            "--goal",
            "300,100,1",
            "--json",
        ],
        &j,
    );
    let d = tmp("rp-svg");
    let v = simulate(&j, &["--samples", "6", "--svg", d.to_str().unwrap()]);
    assert_eq!(v["scenario"], "robots_plan");
    assert_eq!(v["successes"], 6);
    assert_eq!(v["left_region"], 0);
    assert!(d.join("robots-paths.svg").is_file());
}

#[test]
fn robots_plan_among_obstacles_needs_and_avoids_them() {
    let j = tmp("rpo.json");
    write_output(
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
            "data/parts/obstacles.json",
            "--json",
        ],
        &j,
    );
    let o = ics(&["simulate", j.to_str().unwrap(), "--samples", "1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--obstacles"));
    let v = simulate(
        &j,
        &["--samples", "1", "--obstacles", "data/parts/obstacles.json"],
    );
    assert_eq!(v["touched_obstacle"], 0);
    assert!(v["records"][0]["obstacle_distance"].as_f64().unwrap() > 0.0);
    assert_eq!(v["successes"], 1);
}

#[test]
fn robots_navigate_perturbed_executions_reach_the_goal_clear_of_the_obstacles() {
    // The navigation of the demo (ch. 6): the nominal execution and one
    // perturbed one (robots anywhere in their discs, the polygon anywhere
    // in their cage, every group ending anywhere in the discs' lenses);
    // `ics bench simulate` runs 200.
    let j = tmp("nav.json");
    write_output(common::NAVIGATE_DEMO, &j);
    let o = ics(&["simulate", j.to_str().unwrap(), "--samples", "1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--obstacles"));
    let d = tmp("nav-svg");
    let v = simulate(
        &j,
        &[
            "--samples",
            "2",
            "--obstacles",
            "data/parts/obstacles.json",
            "--svg",
            d.to_str().unwrap(),
        ],
    );
    assert_eq!(v["input"], "robots navigate");
    assert_eq!(v["scenario"], "robots_navigation");
    assert_eq!(v["successes"], 2, "{}", v["failures"]);
    assert_eq!(v["left_region"], 0);
    assert_eq!(v["touched_obstacle"], 0);
    for r in v["records"].as_array().unwrap() {
        assert!(r["obstacle_distance"].as_f64().unwrap() > 0.0);
        assert_eq!(r["robots_start"].as_array().unwrap().len(), 3);
    }
    // The perturbed run did not start where the plan does.
    assert_ne!(
        v["records"][0]["robots_start"],
        v["records"][1]["robots_start"]
    );
    assert!(d.join("navigation-paths.svg").is_file());
    // Its seed replays it exactly.
    let seed = v["records"][1]["seed"].as_u64().unwrap().to_string();
    let r = simulate(
        &j,
        &[
            "--replay",
            &seed,
            "--obstacles",
            "data/parts/obstacles.json",
        ],
    );
    assert_eq!(r["records"][0]["start"], v["records"][1]["start"]);
    assert_eq!(
        r["records"][0]["position_error"],
        v["records"][1]["position_error"]
    );
}

#[test]
fn robots_follow_plans_are_simulated_and_tampered_discs_refused() {
    let path = tmp("follow-path.json");
    std::fs::write(
        &path,
        r#"{"path": [{"theta": 0.0, "translation": [0.0, 0.0]}, {"theta": 0.4, "translation": [60.0, 20.0]}]}"#,
    )
    .unwrap();
    let j = tmp("follow.json");
    write_output(
        &[
            "robots",
            "follow",
            "triangle",
            "--robot-radius",
            "31",
            "--path",
            path.to_str().unwrap(),
            "--json",
        ],
        &j,
    );
    let v = simulate(&j, &["--samples", "3"]);
    assert_eq!(v["input"], "robots follow");
    assert_eq!(v["scenario"], "robots_navigation");
    assert_eq!(v["successes"], 3, "{}", v["failures"]);
    assert_eq!(v["left_region"], 0);
    // Discs that do not match the polygon are refused, not simulated.
    let mut t: serde_json::Value = serde_json::from_slice(&std::fs::read(&j).unwrap()).unwrap();
    let rho = t["micad"]["radius"].as_f64().unwrap();
    t["micad"]["radius"] = serde_json::json!(2.0 * rho);
    let bad = tmp("follow-tampered.json");
    std::fs::write(&bad, serde_json::to_vec(&t).unwrap()).unwrap();
    let o = ics(&["simulate", bad.to_str().unwrap(), "--samples", "1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("micad"));
    // A report of another shape is a format error naming the command.
    t["steps"] = serde_json::json!("none");
    std::fs::write(&bad, serde_json::to_vec(&t).unwrap()).unwrap();
    let o = ics(&["simulate", bad.to_str().unwrap(), "--samples", "1"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("ics robots follow"));
}

#[test]
fn friction_jam_table() {
    let j = tmp("rpf.json");
    write_output(
        &[
            "robots",
            "plan",
            "triangle",
            "--robot-radius",
            "31",
            "--start",
            "0,0,0",
            "--goal",
            "0,0,0.3",
            "--json",
        ],
        &j,
    );
    let v = simulate(&j, &["--samples", "10", "--friction", "0.3"]);
    assert_eq!(v["scenario"], "push_grasps");
    let t = &v["jam_table"];
    let p = &t["predicted"];
    assert!(p["lo"].as_f64().unwrap() < 0.0 && p["hi"].as_f64().unwrap() > 0.0);
    // The friction library's prediction (the quartic of §7.3.2 for disc
    // robots), checked against the brute-force LP scan of the same push.
    assert!(p["source"].as_str().unwrap().contains("ics_friction"));
    assert!(t["lp_scan_difference"].as_f64().unwrap() < 1e-5, "{t}");
    let si = t["started_inside"].as_u64().unwrap();
    let so = t["started_outside"].as_u64().unwrap();
    assert_eq!(si + so, 10);
    assert!(si > 0 && so > 0);
    assert_eq!(
        t["jammed"].as_u64().unwrap(),
        t["started_inside_jammed"].as_u64().unwrap()
            + t["started_outside_jammed"].as_u64().unwrap()
    );
    // Without friction nothing jams.
    let f = simulate(&j, &["--samples", "4", "--friction", "0"]);
    assert_eq!(f["scenario"], "robots_plan");
}

#[test]
fn bad_inputs_exit_2_with_a_message() {
    let notjson = tmp("not.json");
    std::fs::write(&notjson, "{ nope").unwrap();
    let unknown = tmp("unknown.json");
    std::fs::write(&unknown, r#"{"foo": 1}"#).unwrap();
    let other = tmp("part.json");
    write_output(&["part", "show", "tetrahedron", "--json"], &other);
    let noics = tmp("noics.json");
    write_output(&["grasp", "tetrahedron", "--json"], &noics);
    let grasp = tmp("g.json");
    write_output(&["grasp", "tetrahedron", "--with-ics", "--json"], &grasp);
    // A tampered grasp: pins that are not an immobilizing grasp.
    let mut g: serde_json::Value = serde_json::from_slice(&std::fs::read(&grasp).unwrap()).unwrap();
    g["grasps"][0]["pins"][1][0] = serde_json::json!(4);
    let tampered = tmp("tampered.json");
    std::fs::write(&tampered, serde_json::to_vec(&g).unwrap()).unwrap();
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["/nonexistent/x.json".into()], "cannot read"),
        (vec![notjson.display().to_string()], "not JSON"),
        (vec![other.display().to_string()], "cannot be simulated"),
        (vec![noics.display().to_string()], "--with-ics"),
        (vec![tampered.display().to_string()], "grasps[0]"),
        (
            vec![grasp.display().to_string(), "--samples".into(), "0".into()],
            "--samples",
        ),
        (
            vec![
                grasp.display().to_string(),
                "--friction".into(),
                "-1".into(),
            ],
            "--friction",
        ),
        (
            vec![
                grasp.display().to_string(),
                "--svg".into(),
                other.display().to_string(),
            ],
            "not a folder",
        ),
        (vec![unknown.display().to_string()], "not the JSON"),
    ];
    for (args, msg) in cases {
        let mut a = vec!["simulate"];
        a.extend(args.iter().map(|s| s.as_str()));
        let o = ics(&a);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{a:?}: {err}");
        assert!(err.contains(msg), "{a:?}: {err}");
        assert!(o.stdout.is_empty());
    }
}
