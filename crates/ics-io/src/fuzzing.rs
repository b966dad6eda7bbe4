//! Entry points for the fuzz targets in `fuzz/` and for their regression
//! test: each parses bytes like the CLI does and exercises what the CLI does
//! with an accepted input. None may panic, whatever the bytes.

use ics_core::mobility::{classify2, classify3};
use ics_core::Tolerances;

/// A part file in the format `ext`, then the part's derived quantities
/// (what `ics part show` prints).
pub fn part(data: &[u8], ext: &str) {
    if let Ok(p) = crate::parse_part(data, ext, "fuzz", "fuzz".into()) {
        match &p {
            crate::Part::Polyhedron { solid, .. } => {
                let _ = (solid.volume(), solid.centroid(), solid.edges().len());
                let _ = ics_core::report::PartReport::polyhedron("fuzz", solid);
                for f in 0..solid.face_count().min(64) {
                    let _ = solid.face_area(f);
                    let _ = solid.face_polygon(f);
                }
            }
            crate::Part::Polygon { polygon, .. } => {
                let _ = (polygon.area(), polygon.centroid(), polygon.diameter());
                let _ = ics_core::report::PartReport::polygon("fuzz", polygon);
            }
        }
    }
}

/// An obstacle file.
pub fn obstacles(data: &[u8]) {
    if let Ok(v) = crate::parse_obstacles(data, "fuzz") {
        for p in &v {
            let _ = p.area();
        }
    }
}

/// A mobility case, then its classification (`ics mobility`).
pub fn contact_case(data: &[u8]) {
    let tol = Tolerances::default();
    match crate::parse_contact_case(data, "fuzz") {
        Ok(crate::ContactCase::Planar(c)) if c.len() <= 16 => {
            let _ = classify2(&c, &tol);
        }
        Ok(crate::ContactCase::Spatial(c)) if c.len() <= 16 => {
            let _ = classify3(&c, &tol);
        }
        _ => {}
    }
}
