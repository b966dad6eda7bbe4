//! Result pieces shared by every command's typed output (docs/json.md,
//! "Conventions"): the `part` object and the `counts`/`seconds` habit.

use crate::geometry::{ConvexPolygon, ConvexPolyhedron};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Whether a part is a solid or a planar polygon.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum PartKind {
    /// A convex polyhedron (chapters 3–4).
    Polyhedron,
    /// A convex polygon (chapters 5–7).
    Polygon,
}

/// The `part` object at the top of every result: the part as the command
/// used it (after coplanar triangles were merged into faces).
///
/// ```
/// let tet = ics_core::shapes::regular_tetrahedron(1.0);
/// let p = ics_core::report::PartReport::polyhedron("tetrahedron", &tet);
/// assert_eq!(p.faces.len(), 4);
/// assert_eq!(p.vertices[0].len(), 3);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PartReport {
    /// The built-in name, the file stem, or a JSON file's `"name"`.
    pub name: String,
    /// `"polyhedron"` or `"polygon"`.
    pub kind: PartKind,
    /// Vertex coordinates: `[x, y, z]`, or `[x, y]` for a polygon.
    pub vertices: Vec<Vec<f64>>,
    /// Vertex loops, counter-clockwise seen from outside; for a polygon its
    /// edges `[k, k + 1]` (edge k runs from vertex k to vertex k + 1).
    pub faces: Vec<Vec<usize>>,
    /// The inward unit normal of each face (or edge), in face order.
    pub normals: Vec<Vec<f64>>,
}

impl PartReport {
    /// The `part` object of a polyhedron.
    pub fn polyhedron(name: &str, s: &ConvexPolyhedron) -> Self {
        PartReport {
            name: name.to_string(),
            kind: PartKind::Polyhedron,
            vertices: s.vertices().iter().map(|p| vec![p.x, p.y, p.z]).collect(),
            faces: s.faces().to_vec(),
            normals: s.normals().iter().map(|n| vec![n.x, n.y, n.z]).collect(),
        }
    }
    /// The `part` object of a polygon.
    pub fn polygon(name: &str, p: &ConvexPolygon) -> Self {
        let n = p.len();
        PartReport {
            name: name.to_string(),
            kind: PartKind::Polygon,
            vertices: p.vertices().iter().map(|v| vec![v.x, v.y]).collect(),
            faces: (0..n).map(|k| vec![k, (k + 1) % n]).collect(),
            normals: (0..n)
                .map(|k| {
                    let e = p.edge_normal(k);
                    vec![e.x, e.y]
                })
                .collect(),
        }
    }
}

/// The result of `ics part show --json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PartShow {
    /// The part as loaded (coplanar triangles merged into faces).
    pub part: PartReport,
}
