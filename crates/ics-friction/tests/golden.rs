//! The ch. 7 golden cases (`data/cases/ch7`, format in `ics_core::golden`)
//! computed through the library directly, without the CLI: the typed
//! reports must hold the same values as the command's JSON.

use ics_core::golden::GoldenCase;
use ics_core::math::Pose2;
use ics_friction::report::{FourRobotReport, JammingReport};
use ics_friction::{JammingProblem, JammingSetting};

fn num(case: &GoldenCase, flag: &str) -> Option<f64> {
    case.flag(flag).map(|v| v.parse().unwrap())
}

/// The library's report of a `jamming` or `jamming four-robots` case.
fn report(case: &GoldenCase) -> serde_json::Value {
    let four = case.positional(1) == Some("four-robots");
    let spec = case.positional(if four { 2 } else { 1 }).unwrap();
    let spec = format!("{}/../../{spec}", env!("CARGO_MANIFEST_DIR"));
    let (name, poly) = ics_io::load_polygon(&spec).unwrap();
    let name = name.rsplit('/').next().unwrap().to_string();
    let e: Vec<usize> = case
        .flag("--edges")
        .unwrap_or("0,1,2")
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    let fa = num(case, "--friction-angle").unwrap().to_radians();
    let r = num(case, "--robot-radius").unwrap_or(0.0);
    let mut s = JammingSetting::new(&poly, [e[0], e[1], e[2]], r, fa).unwrap();
    if let Some(d) = num(case, "--direction") {
        s = s.with_direction(d.to_radians());
    }
    if four {
        let pushers = case.flag("--pushers").map(|p| {
            let v: Vec<f64> = p.split(',').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1]]
        });
        let grid = num(case, "--grid").map_or(8, |g| g as usize);
        let rep =
            FourRobotReport::compute(&name, &s, pushers, grid, 1.0, Pose2::identity()).unwrap();
        return doc("jamming four-robots", &rep);
    }
    if let Some(f) = num(case, "--force-ratio") {
        s = s.with_force_ratio(f);
    }
    s.validate().unwrap();
    let range = JammingProblem::new(&s).unwrap().range().unwrap();
    doc("jamming", &JammingReport::new(&name, &s, range))
}

fn doc(command: &str, r: &impl serde::Serialize) -> serde_json::Value {
    ics_core::output::to_value(&ics_core::output::Document::new(command, r)).unwrap()
}

#[test]
fn chapter_7_cases_hold_in_the_library() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/cases/ch7");
    let cases = GoldenCase::load_dir(dir).unwrap();
    assert!(cases.len() >= 5);
    let mut n = 0;
    for case in cases {
        assert_eq!(
            case.positional(0),
            Some("jamming"),
            "{}",
            case.file.display()
        );
        n += case.check(&report(&case)).unwrap_or_else(|e| panic!("{e}"));
    }
    assert!(n >= 20, "only {n} values checked");
}
