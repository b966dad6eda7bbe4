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
    for c in [
        "part",
        "mobility",
        "fixture",
        "grasp",
        "manipulate",
        "robots",
        "bench",
        "demo",
    ] {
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
    for id in [
        "parts",
        "mobility",
        "core",
        "fixture",
        "gripper",
        "manipulation",
        "robots",
    ] {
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

#[test]
fn grasp_json_is_consistent() {
    let o = ics(&[
        "grasp",
        "tetrahedron",
        "--grid",
        "4",
        "--heights",
        "8",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_eq!(v["gripper"]["grid"], 4);
    assert_eq!(v["gripper"]["heights"], 8);
    assert_eq!(v["part"]["name"], "tetrahedron");
    let grasps = v["grasps"].as_array().unwrap();
    assert_eq!(grasps.len() as u64, v["counts"]["grasps"].as_u64().unwrap());
    assert!(!grasps.is_empty());
    let pitch = v["gripper"]["pitch"].as_f64().unwrap();
    let step = v["gripper"]["height_step"].as_f64().unwrap();
    for g in grasps {
        let pins = g["pins"].as_array().unwrap();
        assert_eq!(pins[0], serde_json::json!([0, 0, 0]));
        let delta = g["jaw_separation"].as_f64().unwrap();
        for (pin, tip) in pins.iter().zip(g["pin_tips"].as_array().unwrap()) {
            let p: Vec<i64> = pin
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_i64().unwrap())
                .collect();
            let t: Vec<f64> = tip
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            assert!((t[0] - p[0] as f64 * pitch).abs() < 1e-9);
            assert!((t[1] - p[1] as f64 * pitch).abs() < 1e-9);
            assert!((t[2] - (delta - p[2] as f64 * step)).abs() < 1e-9);
        }
        let w: f64 = g["equilibrium_weights"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .sum();
        assert!((w - 1.0).abs() < 1e-9);
        assert!(g["immobility_margin"].as_f64().unwrap() > 0.0);
        let faces: Vec<u64> = g["pin_faces"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .collect();
        assert!(faces[0] < faces[1] && faces[1] < faces[2]);
    }
    // Every pruning mode reports the same grasps.
    let n = ics(&[
        "grasp",
        "tetrahedron",
        "--grid",
        "4",
        "--heights",
        "8",
        "--json",
        "--pruning",
        "none",
    ]);
    let vn: serde_json::Value = serde_json::from_str(&stdout(&n)).unwrap();
    assert_eq!(vn["grasps"], v["grasps"]);
}

#[test]
fn grasp_rejects_bad_input() {
    for args in [
        vec!["grasp", "tetrahedron", "--grid", "1"],
        vec!["grasp", "tetrahedron", "--pitch", "-1"],
        vec!["grasp", "triangle"],
        vec!["grasp", "data/bad-parts/nonconvex.off"],
        vec!["grasp", "tetrahedron", "--pruning", "some"],
    ] {
        let o = ics(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
}

#[test]
fn grasp_writes_pictures() {
    let dir = std::env::temp_dir().join(format!("ics-grasp-svg-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let o = ics(&[
        "grasp",
        "tetrahedron",
        "--grid",
        "3",
        "--svg",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let n = std::fs::read_dir(&dir).unwrap().count();
    assert!(n >= 2, "expected grasp pictures, found {n}");
    assert!(dir.join("grasp-0000.svg").exists() && dir.join("sinusoid-0000.svg").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn grasp_with_ics_reports_delta_star() {
    let o = ics(&[
        "grasp",
        "tetrahedron",
        "--grid",
        "4",
        "--with-ics",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    for g in v["grasps"].as_array().unwrap() {
        let d0 = g["jaw_separation"].as_f64().unwrap();
        let ds = g["delta_star"].as_f64().unwrap();
        assert!(ds >= d0 - 1e-12);
        let r = g["theta_range"].as_array().unwrap();
        assert!(r[0].as_f64().unwrap() <= r[1].as_f64().unwrap());
    }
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

/// Golden cases under data/cases/ch3..ch5: each file names an `ics`
/// command and the values its JSON must contain (dotted paths, array
/// indices as numbers).
#[test]
fn golden_cases_reproduce() {
    let mut n = 0;
    for ch in ["ch3", "ch4", "ch5"] {
        let dir = repo().join("data/cases").join(ch);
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
                let (got, want) = (v.as_f64(), want.as_f64().unwrap());
                let got = got.unwrap_or_else(|| panic!("{}: {path} missing", f.display()));
                assert!(
                    (got - want).abs() <= tol * want.abs().max(1.0),
                    "{}: {path} = {got}, expected {want}",
                    f.display()
                );
                n += 1;
            }
        }
    }
    assert!(n >= 20, "only {n} golden values checked");
}
