//! STL (binary or ASCII) via `stl_io`.

use crate::error::IoError;
use ics_core::math::Point3;

pub(crate) fn parse(bytes: &[u8], path: &str) -> Result<(Vec<Point3>, Vec<Vec<usize>>), IoError> {
    let mut cur = std::io::Cursor::new(bytes);
    let mesh = stl_io::read_stl(&mut cur)
        .map_err(|e| IoError::parse(path, None, format!("invalid STL: {e}")))?;
    if mesh.faces.is_empty() {
        return Err(IoError::parse(path, None, "the STL file has no triangles"));
    }
    let v = mesh
        .vertices
        .iter()
        .map(|p| Point3::new(p.0[0] as f64, p.0[1] as f64, p.0[2] as f64))
        .collect();
    let f = mesh.faces.iter().map(|t| t.vertices.to_vec()).collect();
    Ok((v, f))
}
