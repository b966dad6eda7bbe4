//! JSON parts and obstacle sets.

use crate::error::IoError;
use crate::Part;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Point3};
use ics_core::Tolerances;
use serde_json::Value;
use std::path::Path;

fn number(v: &Value, path: &str, what: &str) -> Result<f64, IoError> {
    v.as_f64()
        .ok_or_else(|| IoError::parse(path, None, format!("{what} is not a number: {v}")))
}

fn points2(v: &Value, path: &str, ctx: &str) -> Result<Vec<Point2>, IoError> {
    let arr = v.as_array().ok_or_else(|| {
        IoError::parse(
            path,
            None,
            format!("{ctx}: \"vertices\" must be an array of [x, y] pairs"),
        )
    })?;
    arr.iter()
        .enumerate()
        .map(|(i, p)| {
            let c = p.as_array().filter(|c| c.len() == 2).ok_or_else(|| {
                IoError::parse(
                    path,
                    None,
                    format!("{ctx}: vertex {i} must be a pair [x, y], found {p}"),
                )
            })?;
            Ok(Point2::new(
                number(&c[0], path, &format!("{ctx}: vertex {i} x"))?,
                number(&c[1], path, &format!("{ctx}: vertex {i} y"))?,
            ))
        })
        .collect()
}

fn polygon(v: &Value, path: &str, ctx: &str) -> Result<ConvexPolygon, IoError> {
    let pts = points2(&v["vertices"], path, ctx)?;
    ConvexPolygon::new(pts, &Tolerances::default()).map_err(|problem| IoError::Geometry {
        path: if ctx.is_empty() {
            path.to_string()
        } else {
            format!("{path}: {ctx}")
        },
        problem,
    })
}

fn parse_value(bytes: &[u8], path: &str) -> Result<Value, IoError> {
    serde_json::from_slice(bytes)
        .map_err(|e| IoError::parse(path, Some(e.line()), format!("invalid JSON: {e}")))
}

/// A JSON part: a polygon `{"vertices": [[x,y],...]}` or a polyhedron
/// `{"vertices": [[x,y,z],...], "faces": [[...],...]}`. An optional
/// `"name"` overrides the file stem.
pub(crate) fn parse_part(bytes: &[u8], path: &str, stem: String) -> Result<Part, IoError> {
    let v = parse_value(bytes, path)?;
    if !v.is_object() {
        return Err(IoError::parse(
            path,
            None,
            "expected a JSON object with \"vertices\"",
        ));
    }
    let name = v["name"].as_str().map(str::to_string).unwrap_or(stem);
    let verts = v["vertices"]
        .as_array()
        .ok_or_else(|| IoError::parse(path, None, "missing \"vertices\" array"))?;
    if verts.is_empty() {
        return Err(IoError::parse(path, None, "\"vertices\" is empty"));
    }
    let dim = verts[0].as_array().map(|a| a.len()).unwrap_or(0);
    if dim == 2 && v.get("faces").is_none() {
        return Ok(Part::Polygon {
            name,
            polygon: polygon(&v, path, "")?,
        });
    }
    if dim != 3 {
        return Err(IoError::parse(
            path,
            None,
            "vertices must be [x, y] pairs (polygon) or [x, y, z] triples (polyhedron)",
        ));
    }
    let mut pts = Vec::with_capacity(verts.len());
    for (i, p) in verts.iter().enumerate() {
        let c = p.as_array().filter(|c| c.len() == 3).ok_or_else(|| {
            IoError::parse(
                path,
                None,
                format!("vertex {i} must be [x, y, z], found {p}"),
            )
        })?;
        pts.push(Point3::new(
            number(&c[0], path, &format!("vertex {i} x"))?,
            number(&c[1], path, &format!("vertex {i} y"))?,
            number(&c[2], path, &format!("vertex {i} z"))?,
        ));
    }
    let faces_v = v["faces"]
        .as_array()
        .ok_or_else(|| IoError::parse(path, None, "a polyhedron needs a \"faces\" array"))?;
    let mut faces = Vec::with_capacity(faces_v.len());
    for (fi, f) in faces_v.iter().enumerate() {
        let idx = f.as_array().ok_or_else(|| {
            IoError::parse(
                path,
                None,
                format!("face {fi} must be an array of vertex indices"),
            )
        })?;
        let mut face = Vec::with_capacity(idx.len());
        for x in idx {
            face.push(x.as_u64().ok_or_else(|| {
                IoError::parse(
                    path,
                    None,
                    format!("face {fi}: '{x}' is not a vertex index"),
                )
            })? as usize);
        }
        faces.push(face);
    }
    crate::polyhedron_from_mesh(path, name, &pts, &faces, &Tolerances::default())
}

/// Parse an obstacle set: `{"obstacles": [{"vertices": [[x,y],...]}, ...]}`
/// or a bare array of such objects. Each obstacle must be a convex polygon
/// (counter-clockwise).
pub fn parse_obstacles(bytes: &[u8], path: &str) -> Result<Vec<ConvexPolygon>, IoError> {
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(IoError::Empty {
            path: path.to_string(),
        });
    }
    let v = parse_value(bytes, path)?;
    let list = if let Some(a) = v.as_array() {
        a.clone()
    } else {
        v["obstacles"]
            .as_array()
            .cloned()
            .ok_or_else(|| IoError::parse(path, None, "expected {\"obstacles\": [...]}"))?
    };
    list.iter()
        .enumerate()
        .map(|(i, o)| polygon(o, path, &format!("obstacle {i}")))
        .collect()
}

/// Read an obstacle file.
pub fn load_obstacles_file(path: &Path) -> Result<Vec<ConvexPolygon>, IoError> {
    let shown = path.display().to_string();
    let bytes = crate::read_file(path)?;
    parse_obstacles(&bytes, &shown)
}
