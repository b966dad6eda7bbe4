//! The built-in part library.
//!
//! | name | what | size |
//! |---|---|---|
//! | `tetrahedron` | regular tetrahedron | edge 4 |
//! | `decahedron` | the 10-face test solid: an irregular pentagonal bipyramid (7 vertices, 10 triangular faces) | about 4 across |
//! | `cube` | cube | edge 3 |
//! | `triangle` | equilateral triangle, the thesis's robot experiment (§5.5) | side 125 (cm) |
//! | `quadrilateral` | irregular convex quadrilateral | about 100 across |
//! | `pentagon` | irregular convex pentagon | about 100 across |
//!
//! Solids are sized in grid pitches (the default pitch is 1), so that the
//! gripper and fixture defaults make sense for them: on the default 5×5
//! gripper with 10 pin heights the tetrahedron has 34,368 shifted
//! immobilizing configurations, close to the 33,868 of the thesis's
//! manipulation test (§4.4.3), whose object size is not given. (A smaller
//! part has maximum ICS regions too small to contain the configurations of
//! other pin triples, so no in-hand manipulation is possible.)
//! Polygons are in centimetres, matching the thesis's robots (62 cm
//! diameter).

use crate::Part;
use ics_core::shapes;

/// A built-in part's name and description (an entry of `part list`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, schemars::JsonSchema)]
pub struct BuiltinInfo {
    /// The name to use on the command line.
    pub name: &'static str,
    /// "polyhedron" or "polygon".
    pub kind: &'static str,
    /// What it is.
    pub description: &'static str,
}

/// The result of `ics part list --json` (docs/json.md): every built-in part.
///
/// ```
/// let l = ics_io::library::PartList::builtins();
/// assert!(l.parts.iter().any(|b| b.name == "tetrahedron" && b.kind == "polyhedron"));
/// ```
#[derive(Clone, Debug, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct PartList {
    /// The built-in parts.
    pub parts: Vec<BuiltinInfo>,
}

impl PartList {
    /// The list of [`BUILTINS`].
    pub fn builtins() -> PartList {
        PartList {
            parts: BUILTINS.to_vec(),
        }
    }
}

/// All built-in parts.
pub const BUILTINS: &[BuiltinInfo] = &[
    BuiltinInfo {
        name: "tetrahedron",
        kind: "polyhedron",
        description: "regular tetrahedron, edge 4",
    },
    BuiltinInfo {
        name: "decahedron",
        kind: "polyhedron",
        description: "10-face test solid: irregular pentagonal bipyramid (7 vertices, 10 triangular faces), about 4 across",
    },
    BuiltinInfo {
        name: "cube",
        kind: "polyhedron",
        description: "cube, edge 3",
    },
    BuiltinInfo {
        name: "triangle",
        kind: "polygon",
        description: "equilateral triangle, side 125 (the robot experiment of thesis §5.5, in cm)",
    },
    BuiltinInfo {
        name: "quadrilateral",
        kind: "polygon",
        description: "irregular convex quadrilateral, about 100 across",
    },
    BuiltinInfo {
        name: "pentagon",
        kind: "polygon",
        description: "irregular convex pentagon, about 100 across",
    },
];

/// The built-in names.
pub fn names() -> Vec<&'static str> {
    BUILTINS.iter().map(|b| b.name).collect()
}

/// A built-in part by name.
///
/// ```
/// let cube = ics_io::library::builtin("cube").unwrap();
/// assert_eq!(cube.as_polyhedron().unwrap().face_count(), 6);
/// assert!(ics_io::library::builtin("dodecahedron").is_none());
/// ```
pub fn builtin(name: &str) -> Option<Part> {
    let solid = |s| {
        Some(Part::Polyhedron {
            name: name.to_string(),
            solid: s,
        })
    };
    let polygon = |p| {
        Some(Part::Polygon {
            name: name.to_string(),
            polygon: p,
        })
    };
    match name {
        "tetrahedron" => solid(shapes::builtin_tetrahedron()),
        "decahedron" => solid(shapes::builtin_decahedron()),
        "cube" => solid(shapes::builtin_cube()),
        "triangle" => polygon(shapes::equilateral_triangle(125.0)),
        "quadrilateral" => polygon(shapes::irregular_quadrilateral(100.0)),
        "pentagon" => polygon(shapes::irregular_pentagon(100.0)),
        _ => None,
    }
}
