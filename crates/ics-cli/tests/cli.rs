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
