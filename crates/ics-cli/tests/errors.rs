//! Exit codes and messages shared by every command (README, "Exit codes").

mod common;
use common::*;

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
        "schema",
    ] {
        assert!(
            s.lines().any(|l| l.trim_start().starts_with(c)),
            "--help does not list {c}:\n{s}"
        );
    }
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

/// Writing to a full disk is a one-line error with exit 1, never a panic;
/// a closed pipe ends quietly with exit 0.
#[test]
fn stdout_failures_are_clean() {
    if !std::path::Path::new("/dev/full").exists() {
        return;
    }
    for args in [
        vec!["part", "show", "tetrahedron", "--json"],
        vec!["part", "show", "tetrahedron"],
        vec!["grasp", "tetrahedron", "--grid", "3", "--json"],
        vec!["grasp", "tetrahedron", "--grid", "3"],
        vec!["mobility", "data/cases/ch2/triangle_midpoints.json"],
    ] {
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_ics"))
            .args(&args)
            .current_dir(repo())
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .output()
            .unwrap();
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {e}");
        assert!(
            e.contains("No space left on device") && !e.contains("panicked"),
            "{args:?}: {e}"
        );
        assert_eq!(e.trim().lines().count(), 1, "{args:?}: one line: {e}");
    }
    // A reader that goes away after the first bytes.
    use std::io::Read;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ics"))
        .args(["grasp", "decahedron", "--grid", "5", "--json"])
        .current_dir(repo())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut out = child.stdout.take().unwrap();
    let mut first = [0u8; 16];
    out.read_exact(&mut first).unwrap();
    drop(out);
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).trim().is_empty(), "{}", stderr(&o));
}

#[test]
fn bench_arguments_are_checked_before_anything_runs() {
    assert_fails(&["bench", "grasp", "--repeat", "0"], 2, &["--repeat"]);
    assert_fails(&["bench", "grasp", "--max-grid", "0"], 2, &["--max-grid"]);
    assert_fails(&["bench", "grasp", "--max-grid", "1"], 2, &["--max-grid"]);
    assert_fails(
        &["bench", "grasp", "--max-grid", "1000"],
        2,
        &["--max-grid", "between 3 and 20"],
    );
    assert_fails(&["bench", "load", "--repeat", "0"], 2, &["--repeat"]);
    assert_fails(&["bench", "output", "--lines", "0"], 2, &["--lines"]);
}
