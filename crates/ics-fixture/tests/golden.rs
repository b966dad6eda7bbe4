//! The ch. 3 golden cases (`data/cases/ch3`, format in `ics_core::golden`)
//! computed through the library directly, without the CLI: the counts of
//! a `--count-only` run of `plan` + `execute` must hold the same values as
//! the command's JSON.

use ics_core::golden::GoldenCase;
use ics_core::Pruning;
use ics_fixture::{execute, plan, FixtureParams, RunOptions, SearchOptions, TypeSelection};

fn num(case: &GoldenCase, flag: &str) -> Option<f64> {
    case.flag(flag).map(|v| v.parse().unwrap())
}

/// The library's counts of a `fixture ... --count-only` case, as JSON.
fn counts(case: &GoldenCase) -> serde_json::Value {
    let spec = case.positional(1).unwrap();
    let spec = if spec.contains('/') {
        format!("{}/../../{spec}", env!("CARGO_MANIFEST_DIR"))
    } else {
        spec.to_string()
    };
    let (_, part) = ics_io::load_polyhedron(&spec).unwrap();
    let d = FixtureParams::default();
    let params = FixtureParams {
        grid: num(case, "--grid").map_or(d.grid, |v| v as usize),
        heights: num(case, "--heights").map_or(d.heights, |v| v as usize),
        pitch: num(case, "--pitch").unwrap_or(d.pitch),
        height_step: num(case, "--height-step").unwrap_or(d.height_step),
        locator_radius: num(case, "--locator-radius").unwrap_or(d.locator_radius),
        ..d
    };
    let types: TypeSelection = case.flag("--type").unwrap_or("both").parse().unwrap();
    let pruning: Pruning = case.flag("--pruning").unwrap_or("full").parse().unwrap();
    assert!(
        case.has("--count-only"),
        "{}: only --count-only cases",
        case.file.display()
    );
    let opts = SearchOptions {
        types,
        pruning,
        solve: true,
    };
    let run = RunOptions {
        table_counts: case.has("--table-counts"),
        reductions: !case.has("--no-reductions") && pruning != Pruning::None,
        ..RunOptions::for_pruning(pruning)
    };
    let planned = plan(&part, &params, &opts, &run).unwrap();
    let mut n = 0u64;
    let outcome = execute(
        &part,
        &params,
        &opts,
        &run,
        &planned,
        &mut |_| n += 1,
        &|_, _| {},
    )
    .unwrap();
    assert_eq!(n, outcome.counts.fixtures as u64);
    ics_core::output::to_value(&serde_json::json!({ "counts": outcome.counts })).unwrap()
}

#[test]
fn chapter_3_cases_hold_in_the_library() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/cases/ch3");
    let cases = GoldenCase::load_dir(dir).unwrap();
    assert!(!cases.is_empty());
    let mut n = 0;
    for case in cases {
        assert_eq!(
            case.positional(0),
            Some("fixture"),
            "{}",
            case.file.display()
        );
        n += case.check(&counts(&case)).unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(n >= 8, "only {n} values checked");
}
