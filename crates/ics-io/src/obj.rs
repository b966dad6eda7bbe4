//! Wavefront OBJ via `tobj` (all objects of the file are merged into one
//! mesh; polygons are kept, not triangulated).

use crate::error::IoError;
use ics_core::math::Point3;

pub(crate) fn parse(bytes: &[u8], path: &str) -> Result<(Vec<Point3>, Vec<Vec<usize>>), IoError> {
    let opts = tobj::LoadOptions {
        single_index: false,
        triangulate: false,
        ignore_points: true,
        ignore_lines: true,
    };
    let mut reader = std::io::BufReader::new(bytes);
    let (models, _) =
        tobj::load_obj_buf(&mut reader, &opts, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| IoError::parse(path, None, format!("invalid OBJ: {e}")))?;
    let mut vertices: Vec<Point3> = Vec::new();
    let mut faces: Vec<Vec<usize>> = Vec::new();
    for m in &models {
        let mesh = &m.mesh;
        let base = vertices.len();
        for c in mesh.positions.chunks(3) {
            vertices.push(Point3::new(c[0], c[1], c[2]));
        }
        let mut at = 0usize;
        if mesh.face_arities.is_empty() {
            for tri in mesh.indices.chunks(3) {
                faces.push(tri.iter().map(|&i| base + i as usize).collect());
            }
        } else {
            for &k in &mesh.face_arities {
                let k = k as usize;
                faces.push(
                    mesh.indices[at..at + k]
                        .iter()
                        .map(|&i| base + i as usize)
                        .collect(),
                );
                at += k;
            }
        }
    }
    if vertices.is_empty() || faces.is_empty() {
        return Err(IoError::parse(path, None, "the OBJ file has no faces"));
    }
    Ok((vertices, faces))
}
