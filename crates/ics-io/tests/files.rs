//! Part files: every good file loads, every built-in validates, and each
//! bad-input case gives its own clear error naming the file.

use ics_core::GeometryError;
use ics_io::{library, load_obstacles_file, load_part, IoError};
use std::path::PathBuf;

fn data(rel: &str) -> String {
    let p: PathBuf = [env!("CARGO_MANIFEST_DIR"), "..", "..", "data", rel]
        .iter()
        .collect();
    p.display().to_string()
}

#[test]
fn builtins_validate() {
    for b in library::BUILTINS {
        let p = library::builtin(b.name).expect("listed builtin exists");
        assert_eq!(p.kind(), b.kind);
        match &p {
            ics_io::Part::Polyhedron { solid, .. } => {
                // Re-validate from raw data through the strict constructor.
                let again = ics_core::geometry::ConvexPolyhedron::new(
                    solid.vertices().to_vec(),
                    solid.faces().to_vec(),
                    &ics_core::Tolerances::default(),
                );
                assert!(again.is_ok(), "{}: {again:?}", b.name);
                assert!(solid.volume() > 0.0);
            }
            ics_io::Part::Polygon { polygon, .. } => {
                let again = ics_core::geometry::ConvexPolygon::new(
                    polygon.vertices().to_vec(),
                    &ics_core::Tolerances::default(),
                );
                assert!(again.is_ok(), "{}: {again:?}", b.name);
            }
        }
    }
    assert_eq!(
        library::builtin("decahedron")
            .unwrap()
            .as_polyhedron()
            .unwrap()
            .face_count(),
        10
    );
}

#[test]
fn good_files_load() {
    let t = load_part(&data("parts/tetrahedron.off")).unwrap();
    assert_eq!(t.as_polyhedron().unwrap().face_count(), 4);
    let c = load_part(&data("parts/cube.obj")).unwrap();
    assert_eq!(c.as_polyhedron().unwrap().face_count(), 6);
    let s = load_part(&data("parts/cube_ascii.stl")).unwrap();
    assert_eq!(
        s.as_polyhedron().unwrap().face_count(),
        6,
        "12 triangles merge into 6 squares"
    );
    let w = load_part(&data("parts/wedge.stl")).unwrap();
    let w = w.as_polyhedron().unwrap();
    assert_eq!(w.face_count(), 5);
    assert!((w.volume() - 0.5 * 40.0 * 30.0 * 20.0).abs() < 1e-3);
    let h = load_part(&data("parts/hexagon.json")).unwrap();
    assert_eq!(h.name(), "hexagon");
    assert_eq!(h.as_polygon().unwrap().len(), 6);
    let obs = load_obstacles_file(std::path::Path::new(&data("parts/obstacles.json"))).unwrap();
    assert_eq!(obs.len(), 2);
}

fn err(rel: &str) -> IoError {
    load_part(&data(rel)).expect_err("bad input must be rejected")
}

#[test]
fn bad_inputs_give_their_errors() {
    type Check = Box<dyn Fn(&IoError) -> bool>;
    let cases: Vec<(&str, Check)> = vec![
        (
            "bad-parts/nonconvex.off",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::Geometry {
                        problem: GeometryError::NonConvex { .. },
                        ..
                    }
                )
            }),
        ),
        (
            "bad-parts/open.off",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::Geometry {
                        problem: GeometryError::OpenMesh { .. },
                        ..
                    }
                )
            }),
        ),
        (
            "bad-parts/degenerate.off",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::Geometry {
                        problem: GeometryError::DegenerateFace { .. },
                        ..
                    }
                )
            }),
        ),
        (
            "bad-parts/duplicate.off",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::Geometry {
                        problem: GeometryError::DuplicateFace { .. },
                        ..
                    }
                )
            }),
        ),
        (
            "bad-parts/nan.off",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::Geometry {
                        problem: GeometryError::NonFinite { index: 3 },
                        ..
                    }
                )
            }),
        ),
        (
            "bad-parts/empty.off",
            Box::new(|e| matches!(e, IoError::Empty { .. })),
        ),
        (
            "bad-parts/part.xyz",
            Box::new(|e| matches!(e, IoError::UnknownFormat { .. })),
        ),
        (
            "bad-parts/truncated.off",
            Box::new(|e| matches!(e, IoError::Parse { .. })),
        ),
        (
            "bad-parts/nonconvex_polygon.json",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::Geometry {
                        problem: GeometryError::NonConvex { .. },
                        ..
                    }
                )
            }),
        ),
        (
            "bad-parts/clockwise_polygon.json",
            Box::new(|e| {
                matches!(
                    e,
                    IoError::Geometry {
                        problem: GeometryError::Clockwise,
                        ..
                    }
                )
            }),
        ),
        (
            "bad-parts/syntax.json",
            Box::new(|e| matches!(e, IoError::Parse { .. })),
        ),
    ];
    for (rel, check) in cases {
        let e = err(rel);
        assert!(check(&e), "{rel}: wrong error {e:?}");
        let msg = e.to_string();
        let file = rel.rsplit('/').next().unwrap();
        assert!(
            msg.contains(file),
            "{rel}: message does not name the file: {msg}"
        );
    }
    let e = load_obstacles_file(std::path::Path::new(&data("bad-parts/bad_obstacles.json")))
        .unwrap_err();
    assert!(e.to_string().contains("obstacle 1"), "{e}");
    let e = load_part("no-such-part").unwrap_err();
    assert!(matches!(e, IoError::UnknownPart { .. }));
    assert!(
        e.to_string().contains("tetrahedron"),
        "lists the built-ins: {e}"
    );
    let e = load_part("missing/file.off").unwrap_err();
    assert!(e.to_string().contains("no such file"), "{e}");
}

#[test]
fn messages_are_readable() {
    let e = err("bad-parts/nonconvex.off");
    let m = e.to_string();
    assert!(m.contains("not convex"), "{m}");
    let e = err("bad-parts/open.off");
    assert!(e.to_string().contains("open"), "{e}");
}
