//! `ics mobility`.

mod common;
use common::*;

#[test]
fn mobility_command_classifies_golden_cases() {
    let v = doc(&[
        "mobility",
        "data/cases/ch2/triangle_midpoints.json",
        "--json",
    ]);
    assert_eq!(v["mobility"], "SecondOrderImmobile");
    assert_eq!(v["stable"], true);
    assert!(v["immobility_margin"].as_f64().unwrap() > 0.0);
    let v = doc(&[
        "mobility",
        "data/cases/ch2/square_three_midpoints.json",
        "--json",
    ]);
    assert_eq!(v["mobility"], "Mobile");
    let v = doc(&[
        "mobility",
        "data/cases/ch2/tetrahedron_centroids.json",
        "--json",
    ]);
    assert!(v["curvature"].as_array().unwrap().len() == 3);
    assert_fails(
        &["mobility", "data/bad-parts/syntax.json"],
        2,
        &["syntax.json"],
    );
}

/// Coordinates beyond the documented range are refused by name (once a
/// panic inside nalgebra).
#[test]
fn huge_coordinates_are_refused_not_a_panic() {
    let dir = temp("mobility-huge");
    let p = dir.join("huge.json");
    std::fs::write(
        &p,
        r#"{"dimension": 2, "contacts": [{"point": [1e155, 0], "normal": [0, 1]}, {"point": [1, 0], "normal": [0, 1]}, {"point": [-1, 0], "normal": [0, -1]}]}"#,
    )
    .unwrap();
    assert_fails(
        &["mobility", p.to_str().unwrap()],
        2,
        &["huge.json", "contact 0", "range"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
