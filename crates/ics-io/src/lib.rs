//! # ics-io
//!
//! Parts from files and the built-in part library.
//!
//! * Polyhedra: OFF, OBJ (via `tobj`), STL (binary or ASCII, via
//!   `stl_io`) and JSON `{"vertices": [[x,y,z],...], "faces": [[i,j,k,...],...]}`.
//!   Triangulated meshes are welded and coplanar triangles merged into
//!   polygonal faces; inside-out meshes are reversed.
//! * Polygons: JSON `{"vertices": [[x,y],...]}`, counter-clockwise; edge
//!   `k` runs from vertex `k` to vertex `k + 1`.
//! * Obstacle sets: JSON `{"obstacles": [{"vertices": [[x,y],...]}, ...]}`.
//!
//! All parts must be convex. Bad input gives an [`IoError`] naming the file
//! and the problem; nothing here panics on input.
//!
//! ```
//! let part = ics_io::load_part("tetrahedron").unwrap();
//! assert_eq!(part.name(), "tetrahedron");
//! assert!(part.as_polyhedron().is_some());
//! ```

mod cases;
mod error;
pub mod fuzzing;
mod json;
pub mod library;
pub mod limits;
mod obj;
mod off;
mod stl;
pub mod synth;

pub use cases::{contact_case_from_value, load_contact_case, parse_contact_case, ContactCase};
pub use error::IoError;
pub use json::{load_obstacles_file, parse_obstacles};

use ics_core::geometry::{merge_coplanar_faces, ConvexPolygon, ConvexPolyhedron};
use ics_core::math::Point3;
use ics_core::Tolerances;
use std::path::Path;

/// A part: a convex polyhedron or a convex polygon, with its name.
#[derive(Clone, Debug, PartialEq)]
pub enum Part {
    /// A solid (chapters 3–4).
    Polyhedron {
        /// Name (the built-in name, or the file stem).
        name: String,
        /// The solid.
        solid: ConvexPolyhedron,
    },
    /// A planar part (chapters 5–7).
    Polygon {
        /// Name (the built-in name, or the file stem).
        name: String,
        /// The polygon.
        polygon: ConvexPolygon,
    },
}

impl Part {
    /// The part's name.
    pub fn name(&self) -> &str {
        match self {
            Part::Polyhedron { name, .. } | Part::Polygon { name, .. } => name,
        }
    }
    /// The solid, if this is a polyhedron.
    pub fn as_polyhedron(&self) -> Option<&ConvexPolyhedron> {
        match self {
            Part::Polyhedron { solid, .. } => Some(solid),
            _ => None,
        }
    }
    /// The polygon, if this is a polygon.
    pub fn as_polygon(&self) -> Option<&ConvexPolygon> {
        match self {
            Part::Polygon { polygon, .. } => Some(polygon),
            _ => None,
        }
    }
    /// "polyhedron" or "polygon".
    pub fn kind(&self) -> &'static str {
        match self {
            Part::Polyhedron { .. } => "polyhedron",
            Part::Polygon { .. } => "polygon",
        }
    }
}

/// Load a part from a file, or a built-in part by name. A path that exists
/// is read as a file; a built-in name is used when no such file exists;
/// any other failure to look at the path (permission denied, a
/// symbolic-link loop, a name too long) is reported as such.
pub fn load_part(spec: &str) -> Result<Part, IoError> {
    let path = Path::new(spec);
    match std::fs::metadata(path) {
        Ok(_) => return load_part_file(path),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            // A dangling symbolic link is a file problem, not a name.
            if std::fs::symlink_metadata(path).is_ok() {
                return Err(IoError::Read {
                    path: spec.to_string(),
                    error: e,
                });
            }
        }
        Err(e) if library::builtin(spec).is_none() => {
            return Err(IoError::Read {
                path: spec.to_string(),
                error: e,
            })
        }
        Err(_) => {}
    }
    if let Some(p) = library::builtin(spec) {
        return Ok(p);
    }
    let looks_like_file = spec.contains('/') || spec.contains('.');
    Err(IoError::UnknownPart {
        name: spec.to_string(),
        known: library::names().join(", "),
        looks_like_file,
    })
}

/// Read a whole input file under the size cap, with errors that name it.
pub(crate) fn read_file(path: &Path) -> Result<Vec<u8>, IoError> {
    let shown = path.display().to_string();
    limits::read_capped(path).map_err(|f| match f {
        limits::ReadFailure::Os(error) => IoError::Read { path: shown, error },
        limits::ReadFailure::Directory => IoError::Directory { path: shown },
        limits::ReadFailure::TooBig { size, cap } => IoError::TooBig {
            path: shown,
            size,
            cap,
        },
    })
}

/// Load a polyhedron (file or built-in); a polygon is an error.
pub fn load_polyhedron(spec: &str) -> Result<(String, ConvexPolyhedron), IoError> {
    match load_part(spec)? {
        Part::Polyhedron { name, solid } => Ok((name, solid)),
        Part::Polygon { name, .. } => Err(IoError::WrongKind {
            path: spec.to_string(),
            expected: "a polyhedron",
            found: format!("the polygon '{name}'"),
        }),
    }
}

/// Load a polygon (file or built-in); a polyhedron is an error.
pub fn load_polygon(spec: &str) -> Result<(String, ConvexPolygon), IoError> {
    match load_part(spec)? {
        Part::Polygon { name, polygon } => Ok((name, polygon)),
        Part::Polyhedron { name, .. } => Err(IoError::WrongKind {
            path: spec.to_string(),
            expected: "a polygon",
            found: format!("the polyhedron '{name}'"),
        }),
    }
}

/// Read a part file; the format comes from the extension.
pub fn load_part_file(path: &Path) -> Result<Part, IoError> {
    let shown = path.display().to_string();
    if path.is_dir() {
        return Err(IoError::Directory { path: shown });
    }
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .unwrap_or_default();
    if !matches!(ext.as_str(), "off" | "obj" | "stl" | "json") {
        return Err(IoError::UnknownFormat { path: shown, ext });
    }
    let bytes = read_file(path)?;
    let name = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or("part")
        .to_string();
    parse_part(&bytes, &ext, &shown, name)
}

/// Parse part file contents in the format named by `ext` (`off`, `obj`,
/// `stl` or `json`); `shown` names the source in errors and `name` is the
/// part's default name. Never panics on any input (fuzzed, see `fuzz/`).
///
/// ```
/// let off = b"OFF\n4 4 0\n1 1 1\n1 -1 -1\n-1 1 -1\n-1 -1 1\n3 0 1 2\n3 0 3 1\n3 0 2 3\n3 1 3 2\n";
/// let p = ics_io::parse_part(off, "off", "inline.off", "tet".into()).unwrap();
/// assert_eq!(p.as_polyhedron().unwrap().face_count(), 4);
/// assert!(ics_io::parse_part(b"OFF\n1 1 0\n", "off", "bad.off", "x".into()).is_err());
/// ```
pub fn parse_part(bytes: &[u8], ext: &str, shown: &str, name: String) -> Result<Part, IoError> {
    let shown = shown.to_string();
    if !matches!(ext, "off" | "obj" | "stl" | "json") {
        return Err(IoError::UnknownFormat {
            path: shown,
            ext: ext.to_string(),
        });
    }
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(IoError::Empty { path: shown });
    }
    match ext {
        "off" => {
            let (v, f) = off::parse(bytes, &shown)?;
            polyhedron_from_mesh(&shown, name, &v, &f, &Tolerances::default())
        }
        "obj" => {
            let (v, f) = obj::parse(bytes, &shown)?;
            polyhedron_from_mesh(&shown, name, &v, &f, &Tolerances::default())
        }
        "stl" => {
            let (v, f) = stl::parse(bytes, &shown)?;
            // STL stores single-precision floats: allow for their rounding.
            let tol = Tolerances {
                length: 1e-6,
                ..Default::default()
            };
            polyhedron_from_mesh(&shown, name, &v, &f, &tol)
        }
        _ => json::parse_part(bytes, &shown, name),
    }
}

pub(crate) fn polyhedron_from_mesh(
    shown: &str,
    name: String,
    v: &[Point3],
    f: &[Vec<usize>],
    tol: &Tolerances,
) -> Result<Part, IoError> {
    let m = merge_coplanar_faces(v, f, tol).map_err(|problem| IoError::Geometry {
        path: shown.to_string(),
        problem,
    })?;
    Ok(Part::Polyhedron {
        name,
        solid: m.polyhedron,
    })
}
