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
fn manipulate_plans_between_nodes_and_poses() {
    let o = ics(&[
        "manipulate",
        "tetrahedron",
        "--grid",
        "4",
        "--heights",
        "6",
        "--from",
        "node:0",
        "--to",
        "node:0",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert!(v["graph"]["nodes"].as_u64().unwrap() > 1000);
    assert!(v["graph"]["edges"].as_u64().unwrap() > 0);
    assert_eq!(v["steps"], 0);
    let plan = v["plan"].as_array().unwrap();
    assert_eq!(plan.len(), 1);
    let step = &plan[0];
    assert!(step["open_to"].as_f64().unwrap() >= step["close_to"].as_f64().unwrap());
    assert_eq!(step["pins"].as_array().unwrap().len(), 3);
    // A pose: the nearest configuration is picked and reported.
    let o = ics(&[
        "manipulate",
        "tetrahedron",
        "--grid",
        "4",
        "--heights",
        "6",
        "--from",
        "1.5,1.5,0.3",
        "--to",
        "node:3",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["from"]["requested"], serde_json::json!([1.5, 1.5, 0.3]));
    assert!(v["from"]["node"].is_u64());
    // Bad poses are input errors.
    for bad in ["1,2", "node:x", "node:99999999", "a,b,c"] {
        let o = ics(&[
            "manipulate",
            "tetrahedron",
            "--grid",
            "4",
            "--from",
            bad,
            "--to",
            "node:0",
        ]);
        assert_eq!(o.status.code(), Some(2), "{bad}: {}", stderr(&o));
    }
}
