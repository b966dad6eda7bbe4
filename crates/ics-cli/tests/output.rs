//! Output files and folders: written as a unit, validated before any
//! computing, never destroying what ics did not write, cleaned up on
//! SIGINT/SIGTERM.

mod common;
use common::*;

#[test]
fn svg_folders_are_replaced_as_a_unit() {
    let dir = temp("svg-unit");
    let svg = dir.join("pics");
    let s = svg.to_str().unwrap();
    let o = ics(&["grasp", "tetrahedron", "--grid", "3", "--svg", s, "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let many = std::fs::read_dir(&svg).unwrap().count();
    assert!(svg.join(".ics-output").is_file());
    // A rerun with fewer results leaves none of the old files behind.
    let o = ics(&["grasp", "tetrahedron", "--grid", "2", "--svg", s, "--quiet"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let few = std::fs::read_dir(&svg).unwrap().count();
    assert!(
        few < many,
        "{few} files after the smaller run, {many} before"
    );
    let out = ics(&["grasp", "tetrahedron", "--grid", "2", "--json", "--quiet"]);
    let n = json_of(&out)["counts"]["grasps"].as_u64().unwrap() as usize;
    assert_eq!(few, 2 * n + 1, "two pictures per grasp and the marker");
    // No staging folders are left beside it.
    let leftovers: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .filter(|n| n != "pics")
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn output_paths_are_checked_before_computing() {
    let dir = temp("out-paths");
    let file = dir.join("a-file");
    std::fs::write(&file, "keep me").unwrap();
    let foreign = dir.join("foreign");
    std::fs::create_dir(&foreign).unwrap();
    std::fs::write(foreign.join("precious.txt"), "mine").unwrap();
    let f = file.to_str().unwrap();
    let fo = foreign.to_str().unwrap();
    let d = dir.to_str().unwrap();
    assert_fails(&["grasp", "tetrahedron", "--svg", "/proc/x"], 2, &["/proc"]);
    assert_fails(&["grasp", "tetrahedron", "--svg", f], 2, &["existing file"]);
    assert_fails(
        &["grasp", "tetrahedron", "--svg", fo],
        2,
        &["did not write"],
    );
    assert_fails(&["grasp", "tetrahedron", "--jsonl", d], 2, &["folder"]);
    assert_fails(&["demo", "--out", "/proc/x"], 2, &["/proc"]);
    assert_fails(&["demo", "--out", "."], 2, &["'.'"]);
    assert_fails(&["demo", "--out", ".."], 2, &["'..'"]);
    assert_fails(&["demo", "--out", f], 2, &["existing file"]);
    assert_fails(&["demo", "--out", fo], 2, &["did not write"]);
    // Nothing was touched.
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
    assert_eq!(
        std::fs::read_to_string(foreign.join("precious.txt")).unwrap(),
        "mine"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn jsonl_onto_a_device_is_written_in_place() {
    // /dev/null stays a device (it was once replaced by a regular file).
    let o = ics(&[
        "grasp",
        "tetrahedron",
        "--grid",
        "3",
        "--jsonl",
        "/dev/null",
        "--quiet",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let m = std::fs::metadata("/dev/null").unwrap();
    use std::os::unix::fs::FileTypeExt;
    assert!(m.file_type().is_char_device());
    // A FIFO is written in place, not replaced.
    let dir = temp("fifo");
    let fifo = dir.join("pipe");
    let ok = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .map(|s| s.success());
    if matches!(ok, Ok(true)) {
        let f2 = fifo.clone();
        let reader = std::thread::spawn(move || std::fs::read_to_string(&f2).unwrap());
        let o = ics(&[
            "grasp",
            "tetrahedron",
            "--grid",
            "3",
            "--jsonl",
            fifo.to_str().unwrap(),
            "--quiet",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let text = reader.join().unwrap();
        assert!(text.lines().count() > 0);
        assert!(std::fs::metadata(&fifo).unwrap().file_type().is_fifo());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// SIGINT or SIGTERM during `--jsonl F` removes the hidden partial file and
/// leaves an existing F untouched.
#[test]
fn interrupted_runs_leave_no_partial_files() {
    for signal in ["INT", "TERM"] {
        let dir = temp(&format!("signal-{signal}"));
        let f = dir.join("all.jsonl");
        std::fs::write(&f, "old\n").unwrap();
        let svg = dir.join("pics");
        let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ics"))
            .args([
                "grasp",
                "decahedron",
                "--grid",
                "12",
                "--heights",
                "40",
                "--quiet",
                "--jsonl",
                f.to_str().unwrap(),
                "--svg",
                svg.to_str().unwrap(),
            ])
            .current_dir(repo())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // Wait until the partial file exists, then interrupt.
        let t = std::time::Instant::now();
        while t.elapsed().as_secs_f64() < 20.0 {
            let partial = std::fs::read_dir(&dir).unwrap().any(|e| {
                e.unwrap()
                    .file_name()
                    .to_string_lossy()
                    .contains(".partial-")
            });
            if partial {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(20));
        }
        std::thread::sleep(std::time::Duration::from_millis(200));
        let _ = std::process::Command::new("kill")
            .args([&format!("-{signal}"), &child.id().to_string()])
            .status();
        let status = child.wait().unwrap();
        assert!(
            !status.success(),
            "{signal}: the run should have been interrupted"
        );
        let names: Vec<String> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
            .collect();
        assert_eq!(names, vec!["all.jsonl".to_string()], "{signal}: {names:?}");
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "old\n");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
