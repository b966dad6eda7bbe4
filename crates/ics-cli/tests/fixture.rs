//! `ics fixture` and `ics fixture merge` end to end: the documented JSON
//! (validated against docs/schema/fixture.json), every output stream,
//! `--limit`, `--time-limit`, shards and their merge, work and memory
//! estimates, and bad input (exit 2 before any output).

mod common;
use common::*;
use serde_json::Value;
use std::process::Command;

/// `ics fixture tetrahedron ARGS --json`, validated, without `seconds`.
fn fixture_json(args: &[&str], env: Option<(&str, &str)>) -> Value {
    let mut all = vec!["fixture", "tetrahedron"];
    all.extend_from_slice(args);
    all.extend(["--json", "--quiet"]);
    let mut c = Command::new(env!("CARGO_BIN_EXE_ics"));
    c.args(&all).current_dir(repo());
    if let Some((k, v)) = env {
        c.env(k, v);
    }
    let o = c.output().expect("runs");
    assert!(o.status.success(), "{all:?}: {}", stderr(&o));
    let mut v: Value = serde_json::from_str(&stdout(&o)).expect("valid JSON");
    assert_valid(&v);
    v.as_object_mut().unwrap().remove("seconds");
    v
}

fn f64s(x: &Value) -> Vec<f64> {
    x.as_array()
        .unwrap()
        .iter()
        .map(|y| y.as_f64().unwrap())
        .collect()
}

/// The fixtures' canonical keys (faces, locators, δ to 1e−6) and margins
/// (to 1e−9), sorted: the same fixture computed directly or as the image
/// of another under a symmetry of the device differs in the last digits.
fn sorted(v: &Value) -> Vec<(String, i64)> {
    let mut f: Vec<(String, i64)> = v["fixtures"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| {
            (
                format!(
                    "{} {} {}",
                    x["faces"],
                    x["locators"],
                    (x["plate_separation"].as_f64().unwrap() * 1e6).round() as i64
                ),
                (x["immobility_margin"].as_f64().unwrap() * 1e9).round() as i64,
            )
        })
        .collect();
    f.sort();
    f
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!("ics-fixture-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn fixture_json_is_consistent() {
    let v = fixture_json(&["--grid", "2", "--heights", "3"], None);
    assert_eq!(v["command"], "fixture");
    assert_eq!(v["fixture"]["grid"], 2);
    assert_eq!(v["fixture"]["type"], "both");
    let fx = v["fixtures"].as_array().unwrap();
    assert_eq!(v["counts"]["fixtures"].as_u64().unwrap() as usize, fx.len());
    assert!(!fx.is_empty());
    assert_eq!(v["listed"], "all");
    assert_eq!(v["search"]["complete"], true);
    assert!(v["search"]["stopped"].is_null());
    // Key order: the payload before counts and seconds.
    let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
    assert_eq!(
        keys,
        [
            "schema_version",
            "command",
            "part",
            "fixture",
            "pruning",
            "listed",
            "fixtures",
            "search",
            "counts"
        ]
    );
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
        let gap = f["plate_gap"].as_f64().unwrap();
        assert!(gap > 0.0 && (lv[1] - lv[0] - gap).abs() < 1e-9);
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
    for mode in [
        &["--pruning", "none"][..],
        &["--pruning", "shells"],
        &["--no-reductions"],
    ] {
        let mut a = base.to_vec();
        a.extend(mode);
        let v = fixture_json(&a, None);
        assert_eq!(sorted(&v), sorted(&full), "{mode:?}");
        assert_eq!(v["counts"]["fixtures"], full["counts"]["fixtures"]);
    }
    // The same document, in the same order, on one thread.
    assert_eq!(fixture_json(&base, Some(("RAYON_NUM_THREADS", "1"))), full);
    // --limit keeps the best margins, best first.
    let mut a = base.to_vec();
    a.extend(["--limit", "5"]);
    let lim = fixture_json(&a, None);
    let m = |v: &Value| -> Vec<f64> {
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
    assert_eq!(lim["listed"], "best 5 by immobility margin");
    let mut a = base.to_vec();
    a.push("--count-only");
    let c = fixture_json(&a, None);
    assert!(c.get("fixtures").is_none());
    assert_eq!(c["counts"], full["counts"]);
    assert_eq!(c["listed"], "none");
}

/// Issue 9: a type I fixture whose plate-2 reference locator hangs below
/// locator 1 (relative δ < 0) is listed, with its physical plate gap.
#[test]
fn fixture_with_negative_relative_separation_is_listed() {
    let v = fixture_json(&["--grid", "3", "--heights", "3", "--type", "both"], None);
    let want = serde_json::json!([
        {"plate": 1, "cell": [0, 0], "height": 0},
        {"plate": 1, "cell": [1, -2], "height": -1},
        {"plate": 2, "cell": [1, -1], "height": 0},
        {"plate": 2, "cell": [-1, 0], "height": -1}
    ]);
    let f = v["fixtures"]
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["faces"] == serde_json::json!([1, 2, 0, 3]) && f["locators"] == want)
        .expect("the fixture of issue 9");
    assert!(f["plate_separation"].as_f64().unwrap() < 0.0);
    assert!((f["plate_gap"].as_f64().unwrap() - 3.852).abs() < 1e-3);
    assert_eq!(f["physical_heights"], serde_json::json!([2, 1, 2, 1]));
}

#[test]
fn fixture_streams_jsonl_text_and_draws() {
    let dir = tmp("streams");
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
        "--quiet",
        "--jsonl",
        file.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let full = fixture_json(&["--grid", "2", "--heights", "2"], None);
    let lines: Vec<Value> = std::fs::read_to_string(&file)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(Value::Array(lines), full["fixtures"]);
    let pictures = std::fs::read_dir(&svg)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .file_name()
                .to_string_lossy()
                .ends_with(".svg")
        })
        .count();
    assert_eq!(pictures, 3);
    assert!(std::fs::read_to_string(svg.join("fixture-0000.svg"))
        .unwrap()
        .starts_with("<svg"));
    // Text without --limit streams one row per fixture, then the summary.
    let o = ics(&[
        "fixture",
        "tetrahedron",
        "--grid",
        "2",
        "--heights",
        "2",
        "--quiet",
    ]);
    assert!(o.status.success());
    let text = stdout(&o);
    let rows = text
        .lines()
        .filter(|l| {
            l.trim_start()
                .chars()
                .next()
                .is_some_and(|c| c.is_ascii_digit())
                && l.contains(':')
        })
        .count();
    assert!(rows as u64 >= full["counts"]["fixtures"].as_u64().unwrap());
    assert!(text.contains("immobilizing fixtures"));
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
    assert!(stdout(&o).is_empty());
    assert!(!bad.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn fixture_rejects_bad_input() {
    for (args, words) in [
        (vec!["fixture", "tetrahedron", "--grid", "1"], vec!["grid"]),
        (
            vec!["fixture", "tetrahedron", "--heights", "0"],
            vec!["heights"],
        ),
        (
            vec!["fixture", "tetrahedron", "--locator-radius=-1"],
            vec!["radius"],
        ),
        (
            vec!["fixture", "tetrahedron", "--pitch", "0"],
            vec!["pitch"],
        ),
        (
            vec![
                "fixture",
                "tetrahedron",
                "--locator-radius",
                "0.5",
                "--pitch",
                "1",
            ],
            vec!["locator radius 0.5", "pitch 1"],
        ),
        (vec!["fixture", "tetrahedron", "--type", "III"], vec!["III"]),
        (
            vec!["fixture", "tetrahedron", "--limit", "0"],
            vec!["--limit"],
        ),
        (
            vec!["fixture", "tetrahedron", "--time-limit", "0"],
            vec!["--time-limit"],
        ),
        (
            vec!["fixture", "tetrahedron", "--time-limit", "nan"],
            vec!["--time-limit"],
        ),
        (
            vec![
                "fixture",
                "tetrahedron",
                "--shard",
                "4/4",
                "--jsonl",
                "/dev/null",
            ],
            vec!["4/4"],
        ),
        (
            vec!["fixture", "tetrahedron", "--shard", "0/2"],
            vec!["--jsonl"],
        ),
        (vec!["fixture", "triangle"], vec!["triangle"]),
        (
            vec!["fixture", "data/bad-parts/nonconvex.off"],
            vec!["nonconvex.off"],
        ),
        (
            vec!["fixture", "data/parts/nonexistent.off"],
            vec!["nonexistent.off"],
        ),
        (vec!["bench", "fixture", "--heights", "0"], vec!["heights"]),
        (
            vec!["bench", "fixture", "--max-grid", "2"],
            vec!["--max-grid"],
        ),
    ] {
        let o = ics(&args);
        let e = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
        assert!(!e.contains("panicked"), "{args:?}: {e}");
        assert!(stdout(&o).is_empty(), "{args:?} printed: {}", stdout(&o));
        for w in words {
            assert!(e.contains(w), "{args:?}: expected '{w}' in: {e}");
        }
    }
}

/// Issue 9: work too big to finish is estimated before it starts, runs
/// with a bounded memory, and `--time-limit` stops it cleanly with what it
/// found, marked incomplete; a run that cannot fit in memory is refused.
#[test]
fn huge_runs_are_estimated_stopped_and_refused() {
    // The command of the issue: its default locator radius 0.25 cannot fit
    // the pitch 0.1 (issue 9, "physical validity"), named in the message.
    let issue = [
        "fixture",
        "tetrahedron",
        "--grid",
        "100",
        "--heights",
        "1000",
        "--pitch",
        "0.1",
        "--height-step",
        "0.1",
        "--count-only",
    ];
    assert_fails(&issue, 2, &["locator radius 0.25", "pitch 0.1"]);
    let huge = [
        "fixture",
        "tetrahedron",
        "--grid",
        "100",
        "--heights",
        "1000",
        "--pitch",
        "0.1",
        "--height-step",
        "0.1",
        "--locator-radius",
        "0.04",
        "--count-only",
    ];
    let mut args = huge.to_vec();
    args.extend(["--time-limit", "2", "--json"]);
    let t = std::time::Instant::now();
    let o = ics(&args);
    let took = t.elapsed().as_secs_f64();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(took < 60.0, "took {took} s");
    let e = stderr(&o);
    assert!(
        e.contains("candidate configurations") && e.contains("memory"),
        "{e}"
    );
    let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_valid(&v);
    assert_eq!(v["search"]["complete"], false);
    assert_eq!(v["search"]["stopped"], "time_limit");
    assert!(v["search"]["estimated_candidates"].as_u64().unwrap() > 1_000_000_000);
    assert!(v["search"]["units_done"].as_u64() < v["search"]["units_total"].as_u64());
    // The text says the list is incomplete.
    let mut args = huge.to_vec();
    args.extend(["--time-limit", "1", "--quiet"]);
    let o = ics(&args);
    assert!(o.status.success());
    assert!(stdout(&o).contains("INCOMPLETE"), "{}", stdout(&o));
    // Keeping 10^11 fixtures cannot fit: refused before starting.
    let mut args = huge.to_vec();
    args.pop();
    args.extend(["--limit", "100000000000"]);
    assert_fails(&args, 2, &["memory", "available"]);
}

#[test]
fn limit_stops_early_when_a_bound_proves_the_best() {
    let block = [
        "fixture",
        "data/parts/block.stl",
        "--grid",
        "3",
        "--heights",
        "6",
        "--pitch",
        "25",
        "--height-step",
        "10",
        "--locator-radius",
        "6",
        "--json",
        "--quiet",
    ];
    let all = doc(&block);
    let mut a = block.to_vec();
    a.extend(["--limit", "3"]);
    let lim = doc(&a);
    assert_eq!(
        lim["search"]["stopped"], "limit_proven",
        "{}",
        lim["search"]
    );
    assert_eq!(lim["search"]["complete"], true);
    assert!(lim["search"]["units_done"].as_u64() < lim["search"]["units_total"].as_u64());
    let mut m: Vec<f64> = all["fixtures"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["immobility_margin"].as_f64().unwrap())
        .collect();
    m.sort_by(|a, b| b.total_cmp(a));
    let got: Vec<f64> = lim["fixtures"]
        .as_array()
        .unwrap()
        .iter()
        .map(|f| f["immobility_margin"].as_f64().unwrap())
        .collect();
    assert_eq!(got, m[..3].to_vec());
}

/// `--shard I/N` files merged by `ics fixture merge` hold exactly the
/// lines of one run (after sorting); merge refuses missing, duplicated,
/// foreign and truncated shards.
#[test]
fn shards_merge_into_what_one_run_writes() {
    let dir = tmp("shards");
    let base = [
        "fixture",
        "tetrahedron",
        "--grid",
        "3",
        "--heights",
        "2",
        "--quiet",
    ];
    let single = dir.join("single.jsonl");
    let mut a = base.to_vec();
    a.extend(["--jsonl", single.to_str().unwrap()]);
    assert!(ics(&a).status.success());
    let n = 3;
    let mut shards = Vec::new();
    for i in 0..n {
        let f = dir.join(format!("shard-{i}.jsonl"));
        let spec = format!("{i}/{n}");
        let mut a = base.to_vec();
        a.extend(["--shard", &spec, "--jsonl", f.to_str().unwrap()]);
        let o = ics(&a);
        assert!(o.status.success(), "{}", stderr(&o));
        shards.push(f);
    }
    let merged = dir.join("merged.jsonl");
    let mut m = vec!["fixture", "merge"];
    m.extend(shards.iter().map(|p| p.to_str().unwrap()));
    let mut mm = m.clone();
    mm.extend(["--jsonl", merged.to_str().unwrap()]);
    let o = ics(&mm);
    assert!(o.status.success(), "{}", stderr(&o));
    let lines = |p: &std::path::Path| {
        let mut v: Vec<String> = std::fs::read_to_string(p)
            .unwrap()
            .lines()
            .map(str::to_string)
            .collect();
        v.sort();
        v
    };
    let want = lines(&single);
    assert!(want.len() > 100);
    assert_eq!(lines(&merged), want, "byte for byte after sorting");
    // The merged document has the single run's counts and fixtures.
    let mut mj = m.clone();
    mj.push("--json");
    let md = doc(&mj);
    let sd = fixture_json(&["--grid", "3", "--heights", "2"], None);
    assert_eq!(md["counts"], sd["counts"]);
    assert_eq!(sorted(&md), sorted(&sd));
    // Refusals.
    let s = |i: usize| shards[i].to_str().unwrap();
    assert_fails(
        &["fixture", "merge", s(0), s(1)],
        2,
        &["missing shards", "2/3"],
    );
    assert_fails(&["fixture", "merge", s(0), s(1), s(1), s(2)], 2, &["twice"]);
    assert_fails(
        &["fixture", "merge", single.to_str().unwrap()],
        2,
        &["single.jsonl", "not a shard file"],
    );
    let other = dir.join("other.jsonl");
    let o = ics(&[
        "fixture",
        "tetrahedron",
        "--grid",
        "3",
        "--heights",
        "3",
        "--quiet",
        "--shard",
        "0/3",
        "--jsonl",
        other.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    assert_fails(
        &["fixture", "merge", other.to_str().unwrap(), s(1), s(2)],
        2,
        &["different inputs"],
    );
    let text = std::fs::read_to_string(&shards[2]).unwrap();
    let cut = dir.join("cut.jsonl");
    std::fs::write(&cut, &text[..text.len() / 2]).unwrap();
    assert_fails(
        &["fixture", "merge", s(0), s(1), cut.to_str().unwrap()],
        2,
        &["cut.jsonl"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
