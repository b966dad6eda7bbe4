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

fn fixture_json(args: &[&str], env: Option<(&str, &str)>) -> serde_json::Value {
    let mut all = vec!["fixture", "tetrahedron"];
    all.extend_from_slice(args);
    all.push("--json");
    let mut c = Command::new(env!("CARGO_BIN_EXE_ics"));
    c.args(&all).current_dir(repo());
    if let Some((k, v)) = env {
        c.env(k, v);
    }
    let o = c.output().expect("runs");
    assert!(o.status.success(), "{all:?}: {}", stderr(&o));
    let mut v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    v.as_object_mut().unwrap().remove("seconds");
    v
}

#[test]
fn fixture_json_is_consistent() {
    let v = fixture_json(&["--grid", "2", "--heights", "3"], None);
    assert_eq!(v["fixture"]["grid"], 2);
    assert_eq!(v["fixture"]["type"], "both");
    let fx = v["fixtures"].as_array().unwrap();
    assert_eq!(v["counts"]["fixtures"].as_u64().unwrap() as usize, fx.len());
    assert!(!fx.is_empty());
    assert_eq!(v["listed"], "all");
    let f64s = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .unwrap()
            .iter()
            .map(|y| y.as_f64().unwrap())
            .collect()
    };
    for f in fx {
        let locs = f["locators"].as_array().unwrap();
        assert_eq!(locs[0]["plate"], 1);
        assert_eq!(locs[0]["cell"], serde_json::json!([0, 0]));
        assert_eq!(locs[0]["height"], 0);
        let first2 = locs.iter().find(|l| l["plate"] == 2).unwrap();
        assert_eq!(first2["height"], 0);
        let plate1 = locs.iter().filter(|l| l["plate"] == 1).count();
        assert_eq!(plate1, if f["type"] == "I" { 2 } else { 3 });
        let w = f64s(&f["equilibrium_weights"]);
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-9 && w.iter().all(|x| *x > 0.0));
        assert!(f["immobility_margin"].as_f64().unwrap() > 0.0);
        let delta = f["plate_separation"].as_f64().unwrap();
        for (l, c) in locs.iter().zip(f["locator_centers"].as_array().unwrap()) {
            let c = f64s(c);
            let cell = f64s(&l["cell"]);
            let h = l["height"].as_f64().unwrap();
            let z = if l["plate"] == 1 { h } else { delta - h };
            assert!(
                (c[0] - cell[0]).abs() < 1e-9
                    && (c[1] - cell[1]).abs() < 1e-9
                    && (c[2] - z).abs() < 1e-9
            );
        }
        let ph = f["physical_heights"].as_array().unwrap();
        assert!(ph.iter().all(|h| (0..3).contains(&h.as_i64().unwrap())));
        let lv = f64s(&f["plate_levels"]);
        assert!(lv[0] <= 1e-12 && lv[1] >= delta - 1e-12);
        let faces: Vec<u64> = f["faces"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .collect();
        assert!(
            faces[..plate1].windows(2).all(|p| p[0] < p[1])
                && faces[plate1..].windows(2).all(|p| p[0] < p[1])
        );
    }
}

#[test]
fn fixture_modes_threads_limit_and_count_only_agree() {
    let base = ["--grid", "2", "--heights", "2"];
    let full = fixture_json(&base, None);
    for mode in ["none", "shells"] {
        let mut a = base.to_vec();
        a.extend(["--pruning", mode]);
        let v = fixture_json(&a, None);
        assert_eq!(v["fixtures"], full["fixtures"], "pruning {mode}");
        assert_eq!(v["counts"]["fixtures"], full["counts"]["fixtures"]);
    }
    assert_eq!(fixture_json(&base, Some(("RAYON_NUM_THREADS", "1"))), full);
    // --limit keeps the best margins, best first.
    let mut a = base.to_vec();
    a.extend(["--limit", "5"]);
    let lim = fixture_json(&a, None);
    let m = |v: &serde_json::Value| -> Vec<f64> {
        v["fixtures"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f["immobility_margin"].as_f64().unwrap())
            .collect()
    };
    let got = m(&lim);
    let mut want = m(&full);
    want.sort_by(|a, b| b.total_cmp(a));
    assert_eq!(got, want[..5].to_vec());
    assert_eq!(lim["counts"], full["counts"]);
    let mut a = base.to_vec();
    a.push("--count-only");
    let c = fixture_json(&a, None);
    assert!(c.get("fixtures").is_none());
    assert_eq!(c["counts"], full["counts"]);
}

#[test]
fn fixture_streams_jsonl_and_draws() {
    let dir = std::env::temp_dir().join(format!("ics-fixture-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("all.jsonl");
    let svg = dir.join("svg");
    let o = ics(&[
        "fixture",
        "tetrahedron",
        "--grid",
        "2",
        "--heights",
        "2",
        "--limit",
        "3",
        "--jsonl",
        file.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let full = fixture_json(&["--grid", "2", "--heights", "2"], None);
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&file)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(serde_json::Value::Array(lines), full["fixtures"]);
    assert_eq!(std::fs::read_dir(&svg).unwrap().count(), 3);
    assert!(std::fs::read_to_string(svg.join("fixture-0000.svg"))
        .unwrap()
        .starts_with("<svg"));
    // An unwritable stream fails with exit 2 and leaves nothing behind.
    let bad = dir.join("missing").join("x.jsonl");
    let o = ics(&[
        "fixture",
        "tetrahedron",
        "--grid",
        "2",
        "--heights",
        "2",
        "--jsonl",
        bad.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("x.jsonl"));
    assert!(!bad.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fixture_rejects_bad_input() {
    for args in [
        vec!["fixture", "tetrahedron", "--grid", "1"],
        vec!["fixture", "tetrahedron", "--heights", "0"],
        vec!["fixture", "tetrahedron", "--locator-radius", "-1"],
        vec!["fixture", "tetrahedron", "--pitch", "0"],
        vec!["fixture", "tetrahedron", "--type", "III"],
        vec!["fixture", "tetrahedron", "--limit", "0"],
        vec!["fixture", "triangle"],
        vec!["fixture", "data/bad-parts/nonconvex.off"],
        vec!["fixture", "data/parts/nonexistent.off"],
    ] {
        let o = ics(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
        assert!(!stderr(&o).is_empty());
    }
}

fn json_of(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", stderr(o));
    serde_json::from_str(&stdout(o)).expect("valid JSON")
}

fn pt(v: &serde_json::Value) -> [f64; 2] {
    [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()]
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
    for k in [
        "polygon",
        "robot_radius",
        "edges",
        "robots",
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
    let n = pt(&j["polygon"]["normals"][0]);
    let (s, c) = th.sin_cos();
    let out = [-(c * n[0] - s * n[1]), -(s * n[0] + c * n[1])];
    assert!((d[0] - out[0]).abs() < 1e-9 && (d[1] - out[1]).abs() < 1e-9);
    // The capture triangle's apex is robot 0 opened by capture_delta.
    let q0 = pt(&j["robots"][0]);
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
        "/nonexistent-dir/plan.svg",
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn robots_plan_json_replays_to_the_goal() {
    let dir = std::env::temp_dir().join(format!("ics-robots-plan-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("plan.svg");
    let j = json_of(&ics(&[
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
        "--svg",
        svg.to_str().unwrap(),
    ]));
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
    assert!((last["theta"].as_f64().unwrap() - 1.0).abs() < 1e-6);
    // The final robots are the ones the JSON reports.
    for (i, f) in j["robots_final"].as_array().unwrap().iter().enumerate() {
        let f = pt(f);
        assert!((f[0] - q[i][0]).abs() < 1e-6 && (f[1] - q[i][1]).abs() < 1e-6);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
