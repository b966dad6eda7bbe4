//! `ics grasp`.

mod common;
use common::*;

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
    let v = json_of(&o);
    assert_valid(&v);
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
    let v = json_of(&o);
    assert_valid(&v);
    for g in v["grasps"].as_array().unwrap() {
        let d0 = g["jaw_separation"].as_f64().unwrap();
        let ds = g["delta_star"].as_f64().unwrap();
        assert!(ds >= d0 - 1e-12);
        let r = g["theta_range"].as_array().unwrap();
        assert!(r[0].as_f64().unwrap() <= r[1].as_f64().unwrap());
    }
}

#[test]
fn grasp_streams_jsonl_and_count_only_agree_with_json() {
    let dir = temp("grasp-jsonl");
    let f = dir.join("g.jsonl");
    let full = doc(&["grasp", "decahedron", "--grid", "4", "--json"]);
    let o = ics(&[
        "grasp",
        "decahedron",
        "--grid",
        "4",
        "--jsonl",
        f.to_str().unwrap(),
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&f)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(&serde_json::Value::Array(lines), &full["grasps"]);
    let c = doc(&[
        "grasp",
        "decahedron",
        "--grid",
        "4",
        "--count-only",
        "--json",
    ]);
    assert!(c.get("grasps").is_none());
    assert_eq!(c["counts"], full["counts"]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// Pins that cannot fit their holes are refused, naming both values.
#[test]
fn a_pin_radius_that_does_not_fit_the_pitch_is_refused() {
    assert_fails(
        &["grasp", "tetrahedron", "--pin-radius", "2", "--pitch", "1"],
        2,
        &["pin radius 2", "pitch 1"],
    );
}

/// A huge enumeration is bounded in memory and starts its document at
/// once (it used to hold every grasp, growing by about 170 MB/s).
#[test]
fn a_huge_grasp_run_streams_in_bounded_memory() {
    use std::io::Read;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ics"))
        .args([
            "grasp",
            "tetrahedron",
            "--grid",
            "200",
            "--heights",
            "10000",
            "--pitch",
            "0.05",
            "--height-step",
            "0.05",
            "--pin-radius",
            "0.02",
            "--json",
            "--quiet",
        ])
        .current_dir(repo())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let pid = child.id();
    let mut out = child.stdout.take().unwrap();
    // Drain stdout in the background, as a consumer would.
    let reader = std::thread::spawn(move || {
        let mut head = Vec::new();
        let mut buf = [0u8; 65536];
        let t = std::time::Instant::now();
        let mut first = None;
        while let Ok(n) = out.read(&mut buf) {
            if n == 0 {
                break;
            }
            if head.len() < 4096 {
                head.extend_from_slice(&buf[..n]);
            }
            if first.is_none() && String::from_utf8_lossy(&head).contains("\"grasps\": [") {
                first = Some(t.elapsed().as_secs_f64());
            }
        }
        (String::from_utf8_lossy(&head).to_string(), first)
    });
    std::thread::sleep(std::time::Duration::from_secs(8));
    let status = std::fs::read_to_string(format!("/proc/{pid}/status")).unwrap_or_default();
    let rss_kb: u64 = status
        .lines()
        .find(|l| l.starts_with("VmRSS:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|x| x.parse().ok())
        .unwrap_or(0);
    child.kill().ok();
    child.wait().ok();
    let (head, first) = reader.join().unwrap();
    assert!(head.contains("\"schema_version\": 1"), "{head}");
    assert!(
        first.is_some_and(|t| t < 8.0),
        "the document did not start: {head}"
    );
    assert!(
        rss_kb > 0 && rss_kb < 1_000_000,
        "resident memory {rss_kb} kB after 8 s"
    );
}
