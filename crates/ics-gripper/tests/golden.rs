//! The ch. 4 golden cases (`data/cases/ch4`, format in `ics_core::golden`)
//! computed through the library directly, without the CLI: the grasp
//! enumeration's and the manipulation planner's counts (thesis §4.3–§4.5,
//! issue 14) must equal the values the command's JSON was checked against.

use ics_core::golden::GoldenCase;
use ics_gripper::{
    enumerate_grasps, GripperParams, IcsModel, ManipulationOptions, Planner, Planning, Pruning,
    Request,
};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../");

fn load(spec: &str) -> ics_core::geometry::ConvexPolyhedron {
    // Files are named relative to the workspace root, like the CLI's cases.
    let spec = if spec.contains('/') {
        format!("{ROOT}{spec}")
    } else {
        spec.to_string()
    };
    ics_io::load_polyhedron(&spec).unwrap().1
}

fn params(case: &GoldenCase) -> GripperParams {
    let d = GripperParams::default();
    let num = |flag: &str, v: f64| case.flag(flag).map_or(v, |s| s.parse().unwrap());
    GripperParams {
        grid: case.flag("--grid").map_or(d.grid, |s| s.parse().unwrap()),
        heights: case
            .flag("--heights")
            .map_or(d.heights, |s| s.parse().unwrap()),
        pitch: num("--pitch", d.pitch),
        height_step: num("--height-step", d.height_step),
        pin_radius: num("--pin-radius", d.pin_radius),
        ..d
    }
}

fn node(case: &GoldenCase, flag: &str) -> usize {
    let v = case.flag(flag).unwrap();
    v.strip_prefix("node:")
        .unwrap_or_else(|| panic!("{}: {flag} {v} is not node:ID", case.file.display()))
        .parse()
        .unwrap()
}

/// The library's counts of a `grasp` or `manipulate` case, as the JSON the
/// command prints them.
fn report(case: &GoldenCase) -> serde_json::Value {
    let part = load(case.positional(1).unwrap());
    let params = params(case);
    match case.positional(0) {
        Some("grasp") => {
            let set = enumerate_grasps(&part, &params, Pruning::Full, &|_| {}).unwrap();
            serde_json::json!({ "counts": ics_core::output::to_value(&set.counts).unwrap() })
        }
        Some("manipulate") => {
            let d = ManipulationOptions::default();
            let options = ManipulationOptions {
                planner: case
                    .flag("--planner")
                    .map_or(d.planner, |s| s.parse::<Planner>().unwrap()),
                ics: case
                    .flag("--ics")
                    .map_or(d.ics, |s| s.parse::<IcsModel>().unwrap()),
                margin: case
                    .flag("--margin")
                    .map_or(d.margin, |s| s.parse().unwrap()),
                cages: !case.has("--no-cages"),
            };
            let planning = Planning::build(&part, &params, &options, &|_| {}).unwrap();
            let from = planning
                .resolve(&Request::Node(node(case, "--from")), &part)
                .unwrap();
            let to = planning
                .resolve(&Request::Node(node(case, "--to")), &part)
                .unwrap();
            let steps = planning.plan(&from, &to).expect("a plan");
            let mut counts = planning.counts();
            counts.moves = steps.len().saturating_sub(1);
            serde_json::json!({ "counts": ics_core::output::to_value(&counts).unwrap() })
        }
        other => panic!("{}: no library route for {other:?}", case.file.display()),
    }
}

#[test]
fn chapter_4_cases_hold_in_the_library() {
    let cases = GoldenCase::load_dir(format!("{ROOT}data/cases/ch4")).unwrap();
    assert!(cases.len() >= 5, "{} cases", cases.len());
    let mut n = 0;
    for case in &cases {
        n += case.check(&report(case)).unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(n >= 15, "only {n} values checked");
}
