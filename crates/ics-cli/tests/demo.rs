//! `ics demo`.

mod common;
use common::*;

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
fn demo_replaces_only_its_own_report() {
    let dir = temp("demo-own");
    let target = dir.join("report");
    std::fs::create_dir(&target).unwrap();
    std::fs::write(target.join("notes.txt"), "mine").unwrap();
    assert_fails(
        &["demo", "--quiet", "--out", target.to_str().unwrap()],
        2,
        &["did not write"],
    );
    assert_eq!(
        std::fs::read_to_string(target.join("notes.txt")).unwrap(),
        "mine"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
