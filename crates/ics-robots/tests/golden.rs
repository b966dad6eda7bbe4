//! The ch. 5 and ch. 6 golden cases (`data/cases/ch5`, `data/cases/ch6`,
//! format in `ics_core::golden`) computed through the library directly,
//! without the CLI: the typed reports must hold the same values as the
//! command's JSON.

use ics_core::golden::GoldenCase;
use ics_core::math::{unit2, Pose2};
use ics_robots::cage::analyze_local;
use ics_robots::report::{GraspReport, MicadReport};

fn cases(ch: &str) -> Vec<GoldenCase> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/cases/").to_string() + ch;
    GoldenCase::load_dir(dir).unwrap()
}

fn edges(case: &GoldenCase) -> Option<[usize; 3]> {
    let v: Vec<usize> = case
        .flag("--edges")?
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    Some([v[0], v[1], v[2]])
}

fn pose(case: &GoldenCase) -> Pose2 {
    let p: Vec<f64> = case
        .flag("--pose")
        .unwrap_or("0,0,0")
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    Pose2::new(p[0], p[1], p[2])
}

/// The library's report of a `robots grasp` or `robots micad` case, as JSON.
fn report(case: &GoldenCase) -> serde_json::Value {
    let (name, poly) = ics_io::load_polygon(case.positional(2).unwrap()).unwrap();
    let r: f64 = case.flag("--robot-radius").unwrap().parse().unwrap();
    match case.positional(1) {
        Some("grasp") => {
            let pose = pose(case);
            let dir = case
                .flag("--direction")
                .map(|d| unit2(d.parse::<f64>().unwrap().to_radians()));
            let a = analyze_local(&poly, r, edges(case).unwrap_or([0, 1, 2]), &pose, dir).unwrap();
            doc("robots grasp", &GraspReport::new(&name, &a, &pose, 0.0))
        }
        Some("micad") => {
            let (rep, _) = MicadReport::compute(&name, &poly, r, edges(case)).unwrap();
            doc("robots micad", &rep)
        }
        other => panic!(
            "{}: no library route for robots {other:?}",
            case.file.display()
        ),
    }
}

fn doc(command: &str, r: &impl serde::Serialize) -> serde_json::Value {
    ics_core::output::to_value(&ics_core::output::Document::new(command, r)).unwrap()
}

#[test]
fn chapter_5_and_6_cases_hold_in_the_library() {
    let mut n = 0;
    for ch in ["ch5", "ch6"] {
        let cs = cases(ch);
        assert!(!cs.is_empty());
        for case in cs {
            assert_eq!(
                case.positional(0),
                Some("robots"),
                "{}",
                case.file.display()
            );
            n += case.check(&report(&case)).unwrap_or_else(|e| panic!("{e}"));
        }
    }
    assert!(n >= 15, "only {n} values checked");
}
