//! Issue 12, "Long runs": every command that can run for more than a
//! second or two draws a progress bar with an ETA on stderr, `--quiet`
//! turns it off, and stdout carries only results. `ICS_PROGRESS=always`
//! draws the bar at once and on a non-terminal stderr, so the tests can
//! see it; without it a bar appears only on a terminal after a second.

mod common;
use common::repo;
use std::process::{Command, Output, Stdio};

fn run(args: &[&str], progress: &str) -> Output {
    Command::new(env!("CARGO_BIN_EXE_ics"))
        .args(args)
        .current_dir(repo())
        .env("ICS_PROGRESS", progress)
        .stdin(Stdio::null())
        .output()
        .expect("the ics binary runs")
}

/// The commands and the label their bar shows.
fn cases() -> Vec<(Vec<&'static str>, &'static str)> {
    vec![
        (common::NAVIGATE_DEMO.to_vec(), "navigation"),
        (common::PLAN_DEMO.to_vec(), "robot plan"),
        (
            vec![
                "jamming",
                "four-robots",
                "triangle",
                "--friction-angle",
                "10",
                "--grid",
                "3",
                "--json",
            ],
            "four-robot placements",
        ),
        (
            vec![
                "manipulate",
                "tetrahedron",
                "--grid",
                "3",
                "--heights",
                "3",
                "--from",
                "node:0",
                "--to",
                "node:0",
                "--json",
            ],
            "manipulation graph",
        ),
        (
            vec![
                "grasp",
                "tetrahedron",
                "--grid",
                "3",
                "--heights",
                "3",
                "--json",
            ],
            "grasps",
        ),
        (
            vec![
                "fixture",
                "tetrahedron",
                "--grid",
                "2",
                "--heights",
                "2",
                "--json",
            ],
            "fixtures",
        ),
        (vec!["bench", "jamming", "--repeat", "1"], "bench jamming"),
        (
            vec!["bench", "output", "--repeat", "1", "--lines", "1000"],
            "bench output",
        ),
        (
            vec!["bench", "load", "--triangles", "12", "--repeat", "1"],
            "bench load",
        ),
        (
            vec!["bench", "robots", "--repeat", "1", "--edges", "8"],
            "bench robots",
        ),
        (
            vec![
                "bench",
                "manipulate",
                "--grids",
                "3",
                "--heights",
                "3",
                "--parts",
                "tetrahedron",
                "--models",
                "thesis",
                "--samples",
                "5",
            ],
            "bench manipulate",
        ),
        (
            vec![
                "bench",
                "fixture",
                "--max-grid",
                "3",
                "--heights",
                "2",
                "--skip-old",
                "--block-max-grid",
                "0",
                "--shard-grid",
                "0",
                "--project-grid",
                "0",
            ],
            "tetrahedron K = 3",
        ),
        (
            vec!["bench", "pose", "--instances", "20", "--timed", "100"],
            "homotopy reference",
        ),
    ]
}

/// `v` without its wall-clock fields (`seconds`, `*_seconds`).
fn untimed(v: serde_json::Value) -> serde_json::Value {
    match v {
        serde_json::Value::Object(m) => m
            .into_iter()
            .filter(|(k, _)| !k.contains("seconds"))
            .map(|(k, x)| (k, untimed(x)))
            .collect(),
        serde_json::Value::Array(a) => a.into_iter().map(untimed).collect(),
        x => x,
    }
}

#[test]
fn long_commands_draw_a_bar_with_an_eta_unless_quiet() {
    for (args, label) in cases() {
        let o = run(&args, "always");
        let err = String::from_utf8_lossy(&o.stderr);
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(o.status.success(), "{args:?}: {err}");
        assert!(
            err.contains(label) && err.contains("eta"),
            "{args:?}: no bar labelled '{label}' with an ETA on stderr: {err}"
        );
        assert!(
            !out.contains("eta ") && !out.contains('\x1b'),
            "{args:?}: the bar leaked into stdout"
        );
        if args.contains(&"--json") {
            let v: serde_json::Value = serde_json::from_str(&out)
                .unwrap_or_else(|e| panic!("{args:?}: stdout is not one JSON document: {e}"));
            assert!(v.get("command").is_some(), "{args:?}");
        }
        let mut quiet = args.clone();
        quiet.push("--quiet");
        let q = run(&quiet, "always");
        let qerr = String::from_utf8_lossy(&q.stderr);
        assert!(q.status.success(), "{quiet:?}: {qerr}");
        assert!(
            !qerr.contains("eta") && !qerr.contains('\x1b'),
            "{quiet:?}: --quiet still draws a bar: {qerr}"
        );
        let qout = String::from_utf8_lossy(&q.stdout);
        if args.contains(&"--json") {
            let a: serde_json::Value = serde_json::from_str(&qout).expect("JSON");
            let b: serde_json::Value = serde_json::from_str(&out).expect("JSON");
            assert_eq!(
                untimed(a),
                untimed(b),
                "{args:?}: --quiet changed the result"
            );
        } else {
            assert_eq!(
                qout.lines().count(),
                out.lines().count(),
                "{args:?}: --quiet changed the table"
            );
        }
    }
}

#[test]
fn no_bar_on_a_non_terminal_by_default() {
    // Without ICS_PROGRESS, a bar is drawn only on a terminal: a pipe gets none.
    let (args, _) = &cases()[2];
    let o = run(args, "");
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!err.contains("eta"), "{err}");
}
