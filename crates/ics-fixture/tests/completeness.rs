//! Completeness: the planner against a naive enumeration with no pruning
//! at all (`naive`), and the regression example of issue 9.

mod naive;

use ics_core::shapes;
use ics_fixture::*;
use naive::{differences, naive_fixtures};

fn check(part: &ics_core::geometry::ConvexPolyhedron, p: &FixtureParams, min: usize) {
    let want = naive_fixtures(part, p, TypeSelection::Both);
    assert!(want.len() >= min, "only {} naive fixtures", want.len());
    for pruning in Pruning::ALL {
        let got = all_fixtures(part, p, TypeSelection::Both, pruning).unwrap();
        let d = differences(&got.fixtures, &want);
        assert!(
            d.is_empty(),
            "{pruning:?}: {} differences, e.g. {:#?}",
            d.len(),
            &d[..d.len().min(5)]
        );
    }
}

#[test]
fn tetrahedron_matches_naive_enumeration() {
    let p = FixtureParams {
        grid: 3,
        heights: 3,
        ..FixtureParams::default()
    };
    check(&shapes::builtin_tetrahedron(), &p, 1000);
}

#[test]
fn decahedron_matches_naive_enumeration() {
    let p = FixtureParams {
        grid: 2,
        heights: 2,
        ..FixtureParams::default()
    };
    check(&shapes::builtin_decahedron(), &p, 10);
}

/// Issue 9: a type I fixture whose plate-2 reference locator hangs lower
/// than locator 1 (relative δ < 0) with a physical plate gap of ≈ 3.852.
#[test]
fn fixture_with_negative_relative_delta_is_found() {
    let part = shapes::builtin_tetrahedron();
    let p = FixtureParams {
        grid: 3,
        heights: 3,
        ..FixtureParams::default()
    };
    let set = all_fixtures(&part, &p, TypeSelection::Both, Pruning::Full).unwrap();
    let loc = |plate, cell, height| Locator {
        plate,
        cell,
        height,
    };
    // Physical: plate 1 at cells [1,2] (height 2) and [2,0] (height 1),
    // plate 2 at [2,1] (height 2) and [0,2] (height 1).
    let want = [
        loc(1, [0, 0], 0),
        loc(1, [1, -2], -1),
        loc(2, [1, -1], 0),
        loc(2, [-1, 0], -1),
    ];
    let f = set
        .fixtures
        .iter()
        .find(|f| f.faces == [1, 2, 0, 3] && f.locators == want)
        .expect("the issue-9 fixture is listed");
    assert!(f.plate_separation < 0.0);
    let [z1, z2] = enumerate::plate_levels(&f.locators, f.plate_separation, &p);
    assert!((z2 - z1 - 3.852).abs() < 1e-3, "gap {}", z2 - z1);
    assert_eq!(enumerate::physical_heights(&f.locators, &p), [2, 1, 2, 1]);
    verify::verify_fixture(&part, &p, f).unwrap();
}
