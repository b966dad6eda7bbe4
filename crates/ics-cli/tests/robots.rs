//! CLI tests of `ics robots grasp|plan|micad|follow|navigate`: output
//! shapes (validated against the schemas of the typed results), exit codes
//! (2 bad input, 3 no plan), files, and the golden cases of ch. 5–6.

mod common;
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

fn json_of(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", stderr(o));
    serde_json::from_str(&stdout(o)).expect("valid JSON")
}

fn pt(v: &serde_json::Value) -> [f64; 2] {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
}

/// Validate a document against the schema of its typed result (the
/// envelope's `schema_version` and `command` removed first).
fn validate<T: schemars::JsonSchema>(doc: &serde_json::Value) {
    let schema = serde_json::to_value(schemars::schema_for!(T)).unwrap();
    let mut body = doc.clone();
    let obj = body.as_object_mut().unwrap();
    assert_eq!(
        obj.remove("schema_version").and_then(|v| v.as_u64()),
        Some(1)
    );
    assert!(obj.remove("command").is_some());
    let v = jsonschema::validator_for(&schema).expect("a valid schema");
    let errors: Vec<String> = v
        .iter_errors(&body)
        .map(|e| format!("{e} at {}", e.instance_path()))
        .collect();
    assert!(errors.is_empty(), "{errors:?}");
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("ics-robots-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn robots_grasp_json_is_consistent() {
    let j = json_of(&ics(&[
        "robots",
        "grasp",
        "triangle",
        "--edges",
        "0,1,2",
        "--robot-radius",
        "31",
        "--pose",
        "10,-5,0.3",
        "--json",
    ]));
    // Shape (CHANGELOG): `polygon` is `part`, `robot_radius` moved into the
    // `robots` object, the immobilizing centres are `immobilizing`.
    assert_eq!(j["command"], "robots grasp");
    assert_eq!(j["robots"]["robot_radius"].as_f64(), Some(31.0));
    for k in [
        "part",
        "edges",
        "immobilizing",
        "pose",
        "delta_star",
        "direction",
        "theta_range",
        "capture_delta",
        "capture_triangle",
    ] {
        assert!(j.get(k).is_some(), "missing {k}");
    }
    let ds = j["delta_star"].as_f64().unwrap();
    assert!(ds > 40.0 && ds < 46.0, "δ* {ds}");
    let th = j["pose"]["theta"].as_f64().unwrap();
    let r = &j["theta_range"];
    assert!(r[0].as_f64().unwrap() < th && r[1].as_f64().unwrap() > th);
    // Default direction: the outward normal of edge a, i.e. −R(θ) n_inward(0).
    let d = pt(&j["direction"]);
    let n = pt(&j["part"]["normals"][0]);
    let (s, c) = th.sin_cos();
    let out = [-(c * n[0] - s * n[1]), -(s * n[0] + c * n[1])];
    assert!((d[0] - out[0]).abs() < 1e-9 && (d[1] - out[1]).abs() < 1e-9);
    // The capture triangle's apex is robot 0 opened by capture_delta.
    let q0 = pt(&j["immobilizing"][0]);
    let cd = j["capture_delta"].as_f64().unwrap();
    let apex = pt(&j["capture_triangle"][0]);
    assert!(
        (apex[0] - q0[0] - cd * d[0]).abs() < 1e-6 && (apex[1] - q0[1] - cd * d[1]).abs() < 1e-6
    );
    // A direction opposite to the outward normal is rejected.
    let o = ics(&[
        "robots",
        "grasp",
        "triangle",
        "--robot-radius",
        "31",
        "--direction",
        "90",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(stderr(&o).contains("direction"));
    let o = ics(&[
        "robots",
        "grasp",
        "triangle",
        "--robot-radius",
        "31",
        "--direction",
        "-60",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn robots_reject_bad_input() {
    let p = "robots plan triangle --robot-radius 31 --start 0,0,0";
    for (args, needle) in [
        (
            "robots grasp triangle --robot-radius 31 --edges 0,1".to_string(),
            "three edge",
        ),
        (
            "robots grasp triangle --robot-radius 31 --edges 0,1,5".into(),
            "edge 5",
        ),
        ("robots grasp triangle --robot-radius -1".into(), "radius"),
        ("robots grasp cube --robot-radius 1".into(), "cube"),
        (
            "robots grasp no-such-file.json --robot-radius 1".into(),
            "no-such-file.json",
        ),
        (
            "robots plan triangle --robot-radius 31 --start 0,0 --goal 1,1,1".into(),
            "--start",
        ),
        (format!("{p} --goal 1,x,1"), "--goal"),
        (
            format!("{p} --goal 1,1,1 --obstacles missing-obstacles.json"),
            "missing-obstacles.json",
        ),
        (format!("{p} --goal 1,1,1 --safety 1.5"), "safety"),
    ] {
        let args: Vec<&str> = args.split_whitespace().collect();
        let o = ics(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(needle), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
    // A square has no immobilizable edge triple with parallel edges 0, 2.
    let dir = std::env::temp_dir().join(format!("ics-robots-bad-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let sq = dir.join("square.json");
    std::fs::write(&sq, r#"{"vertices": [[0,0],[1,0],[1,1],[0,1]]}"#).unwrap();
    let o = ics(&[
        "robots",
        "grasp",
        sq.to_str().unwrap(),
        "--robot-radius",
        "0.1",
        "--edges",
        "0,1,2",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("cannot be immobilized"),
        "{}",
        stderr(&o)
    );
    // An unwritable SVG path: exit 2, nothing half-written.
    let o = ics(&[
        "robots",
        "plan",
        "triangle",
        "--robot-radius",
        "31",
        "--start",
        "0,0,0",
        "--goal",
        "10,0,0",
        "--svg",
        "/proc/ics-robots-svg",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    // `--svg` names a folder: an existing file is refused before computing.
    let file = dir.join("a-file");
    std::fs::write(&file, "keep").unwrap();
    let o = ics(&[
        "robots",
        "plan",
        "triangle",
        "--robot-radius",
        "31",
        "--start",
        "0,0,0",
        "--goal",
        "10,0,0",
        "--svg",
        file.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn robots_plan_json_replays_to_the_goal() {
    let dir = std::env::temp_dir().join(format!("ics-robots-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg_dir = dir.join("svg");
    let svg = svg_dir.join("plan.svg");
    let mut args = common::PLAN_DEMO.to_vec();
    args.extend(["--svg", svg_dir.to_str().unwrap()]);
    let j = json_of(&ics(&args));
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
    let mut q: Vec<[f64; 2]> = j["robots_start"]
        .as_array()
        .unwrap()
        .iter()
        .map(pt)
        .collect();
    let steps = j["steps"].as_array().unwrap();
    assert!(steps.len() > 10);
    assert_eq!(j["counts"]["steps"].as_u64().unwrap() as usize, steps.len());
    let mut last = None;
    for s in steps {
        let r = s["robot"].as_u64().unwrap() as usize;
        let from = pt(&s["from"]);
        assert!((from[0] - q[r][0]).abs() < 1e-6 && (from[1] - q[r][1]).abs() < 1e-6);
        let to = pt(&s["to"]);
        match s["motion"].as_str().unwrap() {
            "line" => {}
            "arc" => {
                let c = pt(&s["center"]);
                let a = s["angle"].as_f64().unwrap();
                let (sn, cs) = a.sin_cos();
                let (dx, dy) = (from[0] - c[0], from[1] - c[1]);
                let rot = [c[0] + cs * dx - sn * dy, c[1] + sn * dx + cs * dy];
                assert!((rot[0] - to[0]).abs() < 1e-6 && (rot[1] - to[1]).abs() < 1e-6);
            }
            m => panic!("unknown motion {m}"),
        }
        q[r] = to;
        if !s["pose_after"].is_null() {
            last = Some(s["pose_after"].clone());
        }
    }
    let last = last.unwrap();
    let t = pt(&last["translation"]);
    assert!((t[0] - 650.0).abs() < 1e-6 && (t[1] - 120.0).abs() < 1e-6);
    let dth = last["theta"].as_f64().unwrap() - 1.0;
    assert!((dth - (dth / std::f64::consts::TAU).round() * std::f64::consts::TAU).abs() < 1e-6);
    // The final robots are the ones the JSON reports.
    for (i, f) in j["robots_final"].as_array().unwrap().iter().enumerate() {
        let f = pt(f);
        assert!((f[0] - q[i][0]).abs() < 1e-6 && (f[1] - q[i][1]).abs() < 1e-6);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn every_robots_command_validates_against_its_schema() {
    use ics_robots::report::{GraspReport, MicadReport, NavigationReport, PlanReport};
    let j = json_of(&ics(&[
        "robots",
        "grasp",
        "triangle",
        "--robot-radius",
        "31",
        "--json",
    ]));
    validate::<GraspReport>(&j);
    let j = json_of(&ics(&[
        "robots",
        "plan",
        "triangle",
        "--robot-radius",
        "31",
        "--start",
        "0,0,0",
        "--goal",
        "100,50,1",
        "--json",
    ]));
    validate::<PlanReport>(&j);
    let j = json_of(&ics(&[
        "robots",
        "micad",
        "pentagon",
        "--robot-radius",
        "10",
        "--json",
    ]));
    validate::<MicadReport>(&j);
    assert_eq!(j["triples"].as_array().unwrap().len(), 10);
    let j = json_of(&ics(common::NAVIGATE_DEMO));
    validate::<NavigationReport>(&j);
}

/// Issue 9: a far pose must not cost accuracy (δ* was 201.27 instead of
/// 42.81 at x = 1e300; the drift started near 1e8).
#[test]
fn far_poses_keep_delta_star() {
    for x in ["0", "1e8", "1e12", "1e300"] {
        let j = json_of(&ics(&[
            "robots",
            "grasp",
            "triangle",
            "--robot-radius",
            "31",
            "--pose",
            &format!("{x},0,0"),
            "--json",
        ]));
        let d = j["delta_star"].as_f64().unwrap();
        assert!((d - 42.8073991674).abs() < 1e-6, "x = {x}: δ* {d}");
    }
}

#[test]
fn micad_reports_discs_outside_the_edges() {
    let dir = tmp("micad");
    let j = json_of(&ics(&[
        "robots",
        "micad",
        "triangle",
        "--robot-radius",
        "31",
        "--edges",
        "0,1,2",
        "--json",
        "--svg",
        dir.join("svg").to_str().unwrap(),
    ]));
    assert_eq!(j["case"], "double");
    let r = j["radius"].as_f64().unwrap();
    assert!(r > 0.0);
    for i in 0..3 {
        let c = pt(&j["centers"][i]);
        let q = pt(&j["immobilizing"][i]);
        let n = pt(&j["part"]["normals"][j["edges"][i].as_u64().unwrap() as usize]);
        // centre = immobilizing point + radius × outward normal (= −inward).
        assert!((c[0] - (q[0] - r * n[0])).abs() < 1e-9 && (c[1] - (q[1] - r * n[1])).abs() < 1e-9);
    }
    assert!(j.get("triples").is_none());
    for f in ["micads.svg", "envelope.svg"] {
        assert!(std::fs::read_to_string(dir.join("svg").join(f))
            .unwrap()
            .starts_with("<svg"));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn navigate_and_follow_replay_to_the_goal() {
    let dir = tmp("nav");
    let out = ics(&[
        "robots",
        "navigate",
        "pentagon",
        "--robot-radius",
        "0.05",
        "--obstacles",
        "data/parts/slalom.json",
        "--start",
        "0,0,0",
        "--goal",
        "10,0,0.5",
        "--json",
        "--svg",
        dir.join("svg").to_str().unwrap(),
    ]);
    // The built-in pentagon is 100 across: it does not fit the slalom.
    assert_eq!(out.status.code(), Some(3), "{}", stderr(&out));
    assert!(stderr(&out).contains("no plan"), "{}", stderr(&out));
    assert!(
        !dir.join("svg").exists(),
        "nothing written when there is no plan"
    );
    let pent = dir.join("pent.json");
    std::fs::write(
        &pent,
        r#"{"vertices": [[-0.72,-0.48],[0.4,-0.76],[0.84,0.08],[0.28,0.72],[-0.6,0.44]]}"#,
    )
    .unwrap();
    let j = json_of(&ics(&[
        "robots",
        "navigate",
        pent.to_str().unwrap(),
        "--robot-radius",
        "0.05",
        "--obstacles",
        "data/parts/slalom.json",
        "--start",
        "0,0,0",
        "--goal",
        "10,0,0.5",
        "--json",
        "--svg",
        dir.join("svg").to_str().unwrap(),
    ]));
    assert!(std::fs::read_to_string(dir.join("svg/navigation.svg"))
        .unwrap()
        .starts_with("<svg"));
    let check = |j: &serde_json::Value, goal: [f64; 3]| {
        let mut q: Vec<[f64; 2]> = j["robots_start"]
            .as_array()
            .unwrap()
            .iter()
            .map(pt)
            .collect();
        let steps = j["steps"].as_array().unwrap();
        assert_eq!(j["counts"]["steps"].as_u64().unwrap() as usize, steps.len());
        let mut last = None;
        for s in steps {
            let r = s["robot"].as_u64().unwrap() as usize;
            let from = pt(&s["from"]);
            assert!((from[0] - q[r][0]).abs() < 1e-6 && (from[1] - q[r][1]).abs() < 1e-6);
            assert_eq!(s["motion"], "line");
            assert!(s["step_size"].as_f64().is_some());
            q[r] = pt(&s["to"]);
            if !s["pose_after"].is_null() {
                last = Some(s["pose_after"].clone());
            }
        }
        let last = last.expect("immobilized at the end");
        let t = pt(&last["translation"]);
        assert!((t[0] - goal[0]).abs() < 1e-6 && (t[1] - goal[1]).abs() < 1e-6);
        for (i, f) in j["robots_final"].as_array().unwrap().iter().enumerate() {
            let f = pt(f);
            assert!((f[0] - q[i][0]).abs() < 1e-6 && (f[1] - q[i][1]).abs() < 1e-6);
        }
    };
    check(&j, [10.0, 0.0, 0.5]);
    // The navigation's path, followed without obstacles by `follow`.
    let nav = dir.join("nav.json");
    std::fs::write(
        &nav,
        stdout(&ics(&[
            "robots",
            "navigate",
            pent.to_str().unwrap(),
            "--robot-radius",
            "0.05",
            "--obstacles",
            "data/parts/slalom.json",
            "--start",
            "0,0,0",
            "--goal",
            "10,0,0.5",
            "--json",
        ])),
    )
    .unwrap();
    let f = json_of(&ics(&[
        "robots",
        "follow",
        pent.to_str().unwrap(),
        "--robot-radius",
        "0.05",
        "--path",
        nav.to_str().unwrap(),
        "--json",
    ]));
    assert_eq!(f["command"], "robots follow");
    check(&f, [10.0, 0.0, 0.5]);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn ch6_commands_reject_bad_input() {
    let dir = tmp("bad6");
    let bad_obs = dir.join("bad-obstacles.json");
    std::fs::write(&bad_obs, r#"{"obstacles": [{"vertices": [[0,0],[1,1]]}]}"#).unwrap();
    let bad_path = dir.join("bad-path.json");
    std::fs::write(&bad_path, r#"{"path": [{"theta": 0}]}"#).unwrap();
    let nav = "robots navigate triangle --robot-radius 31 --start 0,0,0 --goal 1,1,1";
    for (args, needle) in [
        (format!("{nav} --obstacles {}", bad_obs.display()), "bad-obstacles.json".to_string()),
        (format!("{nav} --obstacles missing.json"), "missing.json".into()),
        ("robots navigate triangle --robot-radius -3 --obstacles data/parts/obstacles.json --start 0,0,0 --goal 1,1,1".into(), "--robot-radius".into()),
        ("robots navigate triangle --robot-radius nan --obstacles data/parts/obstacles.json --start 0,0,0 --goal 1,1,1".into(), "--robot-radius".into()),
        (format!("robots follow triangle --robot-radius 31 --path {}", bad_path.display()), "bad-path.json".into()),
        ("robots follow triangle --robot-radius 31 --path no-such-path.json".into(), "no-such-path.json".into()),
        ("robots micad triangle --robot-radius 31 --edges 0,1".into(), "three edge".into()),
        ("robots micad triangle --robot-radius 31 --edges 0,1,7".into(), "edge 7".into()),
        (format!("{nav} --obstacles data/parts/obstacles.json --epsilon 0"), "--epsilon".into()),
    ] {
        let a: Vec<&str> = args.split_whitespace().collect();
        let o = ics(&a);
        assert_eq!(o.status.code(), Some(2), "{a:?}: {}", stderr(&o));
        assert!(stderr(&o).contains(&needle), "{a:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
    // No plan is exit 3, not bad input: the start inside a box.
    let boxed = dir.join("box.json");
    std::fs::write(
        &boxed,
        r#"{"obstacles": [{"vertices": [[-100,-100],[100,-100],[100,100],[-100,100]]}]}"#,
    )
    .unwrap();
    for cmd in ["navigate", "plan"] {
        let o = ics(&[
            "robots",
            cmd,
            "triangle",
            "--robot-radius",
            "31",
            "--obstacles",
            boxed.to_str().unwrap(),
            "--start",
            "0,0,0",
            "--goal",
            "650,120,1",
        ]);
        assert_eq!(o.status.code(), Some(3), "{cmd}: {}", stderr(&o));
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Golden cases under data/cases/ch6 (snapshots of this implementation:
/// the thesis gives no numbers for ch. 6).
#[test]
fn ch6_golden_cases_reproduce() {
    let mut n = 0;
    let dir = repo().join("data/cases/ch6");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    for f in files {
        let case: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&f).unwrap()).unwrap();
        let args: Vec<String> = case["args"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_str().unwrap().to_string())
            .collect();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = json_of(&ics(&args));
        let tol = case["tolerance"].as_f64().unwrap_or(0.0);
        for (path, want) in case["expect"].as_object().unwrap() {
            let mut v = &out;
            for key in path.split('.') {
                v = match key.parse::<usize>() {
                    Ok(i) => &v[i],
                    Err(_) => &v[key],
                };
            }
            if let Some(w) = want.as_str() {
                assert_eq!(v.as_str(), Some(w), "{}: {path}", f.display());
            } else {
                let (got, want) = (
                    v.as_f64()
                        .unwrap_or_else(|| panic!("{}: {path} missing", f.display())),
                    want.as_f64().unwrap(),
                );
                assert!(
                    (got - want).abs() <= tol * want.abs().max(1.0),
                    "{}: {path} = {got}, expected {want}",
                    f.display()
                );
            }
            n += 1;
        }
    }
    assert!(n >= 5);
}
