//! Contact case files for `ics mobility` (docs/json.md):
//! `{"dimension": 2|3, "contacts": [{"point": [...], "normal": [...], "radius": r}, ...]}`.

use crate::error::IoError;
use ics_core::math::{Point2, Point3, Real, Vector2, Vector3};
use ics_core::mobility::{DiscContact, SphereContact};
use serde_json::Value;
use std::path::Path;

/// A validated contact case.
#[derive(Clone, Debug, PartialEq)]
pub enum ContactCase {
    /// Disc fingers on a polygon.
    Planar(Vec<DiscContact>),
    /// Sphere fingers on a polyhedron.
    Spatial(Vec<SphereContact>),
}

fn bad(path: &str, message: String) -> IoError {
    IoError::parse(path, None, message)
}

fn numbers(v: &Value, n: usize, path: &str, what: &str) -> Result<Vec<Real>, IoError> {
    let Some(a) = v.as_array() else {
        return Err(bad(path, format!("{what} must be an array of {n} numbers")));
    };
    if a.len() != n {
        return Err(bad(
            path,
            format!("{what} must have {n} components, found {}", a.len()),
        ));
    }
    a.iter()
        .map(|x| match x.as_f64() {
            Some(f) if f.is_finite() => Ok(f),
            _ => Err(bad(path, format!("{what}: '{x}' is not a finite number"))),
        })
        .collect()
}

/// Parse a contact case. Points must lie in the accepted coordinate range
/// (|x| ≤ 1e70, see docs/json.md); normals must be non-zero (they are
/// normalized) and radii non-negative.
pub fn parse_contact_case(bytes: &[u8], path: &str) -> Result<ContactCase, IoError> {
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(IoError::Empty {
            path: path.to_string(),
        });
    }
    let v: Value =
        serde_json::from_slice(bytes).map_err(|e| bad(path, format!("invalid JSON: {e}")))?;
    contact_case_from_value(&v, path)
}

/// Validate a contact case already parsed as JSON (the Python module
/// builds one from arrays); `path` names it in errors.
pub fn contact_case_from_value(v: &Value, path: &str) -> Result<ContactCase, IoError> {
    let dim = match &v["dimension"] {
        Value::Null => 3,
        d => match d.as_u64() {
            Some(2) => 2,
            Some(3) => 3,
            _ => return Err(bad(path, "\"dimension\" must be 2 or 3".into())),
        },
    };
    let Some(cs) = v["contacts"].as_array() else {
        return Err(bad(path, "missing \"contacts\" array".into()));
    };
    if cs.len() < 2 {
        return Err(bad(path, "at least two contacts are needed".into()));
    }
    let mut pts = Vec::with_capacity(cs.len());
    for (i, c) in cs.iter().enumerate() {
        let p = numbers(&c["point"], dim, path, &format!("contact {i} point"))?;
        let n = numbers(&c["normal"], dim, path, &format!("contact {i} normal"))?;
        let r = match &c["radius"] {
            Value::Null => 0.0,
            x => match x.as_f64() {
                Some(r) if r.is_finite() && r >= 0.0 => r,
                _ => {
                    return Err(bad(
                        path,
                        format!("contact {i} radius must be a non-negative number"),
                    ))
                }
            },
        };
        let big = n.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if big == 0.0 {
            return Err(bad(path, format!("contact {i} normal is zero")));
        }
        // Scale before squaring so that huge components cannot overflow.
        let scaled: Vec<Real> = n.iter().map(|x| x / big).collect();
        let nn = scaled.iter().map(|x| x * x).sum::<Real>().sqrt();
        pts.push((p, scaled.iter().map(|x| x / nn).collect::<Vec<_>>(), r));
    }
    // The coordinate range of docs/json.md, over points and radii.
    let max = ics_core::geometry::MAX_COORDINATE;
    for (i, (p, _, r)) in pts.iter().enumerate() {
        if let Some(x) = p.iter().chain([r]).find(|x| x.abs() > max) {
            return Err(bad(
                path,
                format!("contact {i}: the value {x:e} is outside the accepted coordinate range |x| ≤ {max:e}"),
            ));
        }
    }
    Ok(if dim == 2 {
        ContactCase::Planar(
            pts.iter()
                .map(|(p, n, r)| DiscContact {
                    point: Point2::new(p[0], p[1]),
                    normal: Vector2::new(n[0], n[1]),
                    radius: *r,
                })
                .collect(),
        )
    } else {
        ContactCase::Spatial(
            pts.iter()
                .map(|(p, n, r)| SphereContact {
                    point: Point3::new(p[0], p[1], p[2]),
                    normal: Vector3::new(n[0], n[1], n[2]),
                    radius: *r,
                })
                .collect(),
        )
    })
}

/// Read and parse a contact case file (under the size cap).
pub fn load_contact_case(path: &Path) -> Result<ContactCase, IoError> {
    let bytes = crate::read_file(path)?;
    parse_contact_case(&bytes, &path.display().to_string())
}
