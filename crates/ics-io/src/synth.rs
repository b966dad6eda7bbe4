//! Synthetic CAD-like meshes for the load benchmark and tests: a convex
//! block whose faces are finely triangulated, as CAD exporters write them.

use ics_core::math::Point3;

/// A box `[0, a] × [0, b] × [0, c]` with each face split into an `n × n`
/// grid of quads, two triangles each: `12 n²` triangles on 6 true faces,
/// vertices shared (an indexed mesh), faces counter-clockwise from outside.
///
/// ```
/// let (v, f) = ics_io::synth::tessellated_box(120.0, 80.0, 46.0, 3);
/// assert_eq!(f.len(), 12 * 9);
/// assert_eq!(v.len(), 6 * 16);
/// ```
pub fn tessellated_box(a: f64, b: f64, c: f64, n: usize) -> (Vec<Point3>, Vec<[usize; 3]>) {
    let n = n.max(1);
    let mut v = Vec::with_capacity(6 * (n + 1) * (n + 1));
    let mut f = Vec::with_capacity(12 * n * n);
    // Each face: origin, two edge vectors (u × w points outward).
    let o = Point3::origin();
    let (x, y, z) = (
        Point3::new(a, 0.0, 0.0) - o,
        Point3::new(0.0, b, 0.0) - o,
        Point3::new(0.0, 0.0, c) - o,
    );
    let faces = [
        (o, y, x),     // z = 0, outward −z
        (o + z, x, y), // z = c
        (o, x, z),     // y = 0
        (o + y, z, x), // y = b
        (o, z, y),     // x = 0
        (o + x, y, z), // x = a
    ];
    for (origin, u, w) in faces {
        let base = v.len();
        for j in 0..=n {
            for i in 0..=n {
                v.push(origin + u * (i as f64 / n as f64) + w * (j as f64 / n as f64));
            }
        }
        let id = |i: usize, j: usize| base + j * (n + 1) + i;
        for j in 0..n {
            for i in 0..n {
                f.push([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                f.push([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    (v, f)
}

/// A binary STL file of the given triangles (normals computed).
pub fn binary_stl(v: &[Point3], f: &[[usize; 3]]) -> Vec<u8> {
    let mut out = Vec::with_capacity(84 + 50 * f.len());
    out.extend_from_slice(&[0u8; 80]);
    out.extend_from_slice(&(f.len() as u32).to_le_bytes());
    for t in f {
        let (p, q, r) = (v[t[0]], v[t[1]], v[t[2]]);
        let n = (q - p).cross(&(r - p)).normalize();
        for x in [n.x, n.y, n.z] {
            out.extend_from_slice(&(x as f32).to_le_bytes());
        }
        for p in [p, q, r] {
            for x in [p.x, p.y, p.z] {
                out.extend_from_slice(&(x as f32).to_le_bytes());
            }
        }
        out.extend_from_slice(&[0u8; 2]);
    }
    out
}
