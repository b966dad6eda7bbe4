//! End-to-end tests of `ics jamming` and `ics jamming four-robots`
//! (thesis ch. 7): golden cases, output shape, sweeps and pictures, exit
//! codes and error messages.

use serde_json::Value;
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

fn json(o: &Output) -> Value {
    serde_json::from_str(&stdout(o))
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}\n{}", stdout(o), stderr(o)))
}

const UNIT: &str = "data/cases/ch7/polygons/unit-triangle.json";

fn at<'a>(v: &'a Value, path: &str) -> &'a Value {
    let mut v = v;
    for key in path.split('.') {
        v = match key.parse::<usize>() {
            Ok(i) => &v[i],
            Err(_) => &v[key],
        };
    }
    v
}

/// Every file in data/cases/ch7 names a command and the values its JSON
/// must contain (numbers within `tolerance`, strings and booleans exactly).
#[test]
fn golden_cases_reproduce() {
    let dir = repo().join("data/cases/ch7");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "json"))
        .collect();
    files.sort();
    let mut n = 0;
    for f in &files {
        let case: Value = serde_json::from_str(&std::fs::read_to_string(f).unwrap()).unwrap();
        let args: Vec<String> = case["args"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_str().unwrap().to_string())
            .collect();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = ics(&args);
        assert!(o.status.success(), "{}: {}", f.display(), stderr(&o));
        let out = json(&o);
        let tol = case["tolerance"].as_f64().unwrap_or(0.0);
        for (path, want) in case["expect"].as_object().unwrap() {
            let got = at(&out, path)
                .as_f64()
                .unwrap_or_else(|| panic!("{}: {path} missing", f.display()));
            let want = want.as_f64().unwrap();
            assert!(
                (got - want).abs() <= tol * want.abs().max(1.0),
                "{}: {path} = {got}, expected {want}",
                f.display()
            );
            n += 1;
        }
        for key in ["expect_text", "expect_bool"] {
            if let Some(m) = case[key].as_object() {
                for (path, want) in m {
                    assert_eq!(at(&out, path), want, "{}: {path}", f.display());
                    n += 1;
                }
            }
        }
    }
    assert!(
        files.len() >= 5 && n >= 25,
        "{} files, {n} values",
        files.len()
    );
}

#[test]
fn both_forms_parse() {
    let o = ics(&["jamming", "--help"]);
    assert!(o.status.success());
    assert!(stdout(&o).contains("four-robots") && stdout(&o).contains("--friction-angle"));
    let o = ics(&["--help"]);
    assert!(stdout(&o).contains("jamming"));
    let o = ics(&["jamming", "triangle", "--friction-angle", "15"]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("jamming range") && stdout(&o).contains("closed form"));
    let o = ics(&[
        "jamming",
        "four-robots",
        "triangle",
        "--friction-angle",
        "10",
        "--grid",
        "3",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stdout(&o).contains("jam-free"));
    // Flags before the polygon.
    let o = ics(&[
        "jamming",
        "--friction-angle",
        "15",
        "--robot-radius",
        "5",
        "triangle",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert_eq!(json(&o)["method"], "quartic");
}

#[test]
fn document_shape_and_key_order() {
    let o = ics(&[
        "jamming",
        UNIT,
        "--friction-angle",
        "20",
        "--force-ratio",
        "3",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let v: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(v["schema_version"], 1);
    assert_eq!(v["command"], "jamming");
    assert_eq!(v["part"]["kind"], "polygon");
    assert_eq!(v["friction"]["force_ratio"], 3.0);
    assert_eq!(v["friction"]["polygon_sides"], 32);
    assert_eq!(v["edges"], serde_json::json!([0, 1, 2]));
    assert!(v["bracket"]["error_bound"].as_f64().unwrap() < 1e-3);
    let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
    assert_eq!(
        &keys[..7],
        &[
            "schema_version",
            "command",
            "part",
            "friction",
            "edges",
            "robots",
            "direction"
        ]
    );
    assert_eq!(&keys[keys.len() - 2..], &["counts", "seconds"]);
    // Numbers are rounded to 12 significant digits.
    assert!(!text.contains("0.34906585039886"));
}

#[test]
fn sweeps_give_rows_and_files() {
    let dir = std::env::temp_dir().join(format!("ics-jamming-sweep-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let o = ics(&[
        "jamming",
        UNIT,
        "--friction-angle",
        "20",
        "--sweep",
        "direction",
        "--steps",
        "11",
        "--json",
        "--svg",
        d,
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["sweep_parameter"], "direction");
    let rows = v["sweep"].as_array().unwrap();
    assert_eq!(rows.len(), 11);
    let p0 = rows[0]["parameter"].as_f64().unwrap();
    let p1 = rows[10]["parameter"].as_f64().unwrap();
    assert!((p0 - 60f64.to_radians()).abs() < 1e-9 && (p1 - 120f64.to_radians()).abs() < 1e-9);
    for w in rows.windows(2) {
        assert!(w[1]["theta_ccw"].as_f64().unwrap() > w[0]["theta_ccw"].as_f64().unwrap());
    }
    for f in ["jamming.svg", "sweep.svg", "sweep.csv", "sweep.json"] {
        assert!(dir.join(f).is_file(), "{f} missing");
    }
    let csv = std::fs::read_to_string(dir.join("sweep.csv")).unwrap();
    assert_eq!(csv.lines().count(), 12);
    assert!(csv.starts_with("parameter,theta_cw,theta_ccw,method"));
    let file: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("sweep.json")).unwrap()).unwrap();
    assert_eq!(file["sweep"], v["sweep"]);
    assert!(std::fs::read_to_string(dir.join("sweep.svg"))
        .unwrap()
        .contains("<svg"));
    // Radius and force-ratio sweeps.
    let o = ics(&[
        "jamming",
        UNIT,
        "--friction-angle",
        "20",
        "--sweep",
        "radius",
        "--from",
        "0",
        "--to",
        "0.2",
        "--steps",
        "5",
        "--json",
    ]);
    let v = json(&o);
    let rows = v["sweep"].as_array().unwrap();
    assert_eq!(rows[0]["method"], "closed_form");
    assert_eq!(rows[1]["method"], "quartic");
    let o = ics(&[
        "jamming",
        UNIT,
        "--friction-angle",
        "20",
        "--sweep",
        "force-ratio",
        "--from",
        "1",
        "--to",
        "50",
        "--steps",
        "4",
        "--json",
    ]);
    let v = json(&o);
    let rows = v["sweep"].as_array().unwrap();
    assert!(rows.iter().all(|r| r["method"] == "lp"));
    assert!(rows[3]["theta_ccw"].as_f64().unwrap() < rows[0]["theta_ccw"].as_f64().unwrap());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn four_robots_plan_uses_the_robots_plan_steps() {
    let o = ics(&[
        "jamming",
        "four-robots",
        UNIT,
        "--friction-angle",
        "10",
        "--pushers",
        "0.2,0.8",
        "--pose",
        "1,2,0.5",
        "--grid",
        "3",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["check"]["jam_free"], true);
    let steps = v["plan"]["steps"].as_array().unwrap();
    assert_eq!(steps.len(), 2);
    for (j, s) in steps.iter().enumerate() {
        assert_eq!(s["robot"], j);
        assert_eq!(s["motion"], "line");
        assert_eq!(s["group"], 0);
        assert!(s["from"].is_array() && s["to"].is_array());
    }
    assert!(steps[0]["pose_after"].is_null());
    assert_eq!(steps[1]["pose_after"]["theta"], 0.5);
    assert_eq!(
        v["plan"]["final_pose"]["translation"],
        serde_json::json!([1.0, 2.0])
    );
    assert_eq!(v["plan"]["robots_start"].as_array().unwrap().len(), 4);
}

#[test]
fn no_jam_free_placement_exits_3_with_the_result() {
    let o = ics(&[
        "jamming",
        "four-robots",
        "triangle",
        "--friction-angle",
        "29",
        "--grid",
        "3",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(3), "{}", stderr(&o));
    let v = json(&o);
    assert!(v["plan"].is_null());
    assert!(v["search"]["jam_free"].as_array().unwrap().is_empty());
    assert!(stderr(&o).contains("largest friction angle"));
}

#[test]
fn bad_input_names_the_flag_and_writes_nothing() {
    let dir = std::env::temp_dir().join(format!("ics-jamming-bad-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["jamming", "triangle", "--friction-angle", "90"],
            "--friction-angle",
        ),
        (
            vec!["jamming", "triangle", "--friction-angle", "-3"],
            "--friction-angle",
        ),
        (
            vec!["jamming", "triangle", "--friction-angle", "nan"],
            "--friction-angle",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--edges",
                "0,1,7",
            ],
            "--edges",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--edges",
                "0,1",
            ],
            "--edges",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--robot-radius",
                "-1",
            ],
            "--robot-radius",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--force-ratio",
                "0",
            ],
            "--force-ratio",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--direction",
                "270",
            ],
            "--direction",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--polygon-sides",
                "16",
            ],
            "--polygon-sides",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--force-ratio",
                "1",
                "--polygon-sides",
                "2",
            ],
            "--polygon-sides",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--sweep",
                "radius",
                "--steps",
                "1",
            ],
            "--steps",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--sweep",
                "radius",
                "--from",
                "-1",
            ],
            "--from",
        ),
        (
            vec![
                "jamming",
                "triangle",
                "--friction-angle",
                "10",
                "--from",
                "1",
            ],
            "--from",
        ),
        (
            vec![
                "jamming",
                "four-robots",
                "triangle",
                "--friction-angle",
                "10",
                "--pushers",
                "0.7,0.9",
            ],
            "--pushers",
        ),
        (
            vec![
                "jamming",
                "four-robots",
                "triangle",
                "--friction-angle",
                "10",
                "--pushers",
                "0.2",
            ],
            "--pushers",
        ),
        (
            vec![
                "jamming",
                "four-robots",
                "triangle",
                "--friction-angle",
                "10",
                "--start-fraction",
                "0",
            ],
            "--start-fraction",
        ),
        (
            vec!["jamming", "no-such-polygon.json", "--friction-angle", "10"],
            "no-such-polygon",
        ),
    ];
    for (mut args, flag) in cases {
        args.extend(["--svg", d]);
        let o = ics(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
        assert!(
            stderr(&o).contains(flag),
            "{args:?}: message does not name {flag}: {}",
            stderr(&o)
        );
        assert!(!stderr(&o).contains("panicked"));
        assert!(!dir.exists(), "{args:?} wrote {d}");
    }
    // An unknown sweep is rejected by the parser (exit 2).
    let o = ics(&[
        "jamming",
        "triangle",
        "--friction-angle",
        "10",
        "--sweep",
        "speed",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("speed"));
    // --svg onto a file.
    let file = std::env::temp_dir().join(format!("ics-jamming-file-{}", std::process::id()));
    std::fs::write(&file, "x").unwrap();
    let o = ics(&[
        "jamming",
        "triangle",
        "--friction-angle",
        "10",
        "--svg",
        file.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "x");
    let _ = std::fs::remove_file(&file);
}
