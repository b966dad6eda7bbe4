//! Turning a polygon mesh (for example a triangulated STL file) into the
//! vertex/face description of a convex polyhedron: welding coincident
//! vertices, orienting the faces outward and merging coplanar neighbours
//! into single polygonal faces.

use super::edges::EdgeIndex;
use super::polyhedron::{newell_normal, ConvexPolyhedron};
use crate::error::GeometryError;
use crate::math::{Point3, Vector3};
use crate::tolerances::Tolerances;
use std::collections::BTreeMap;

/// What [`merge_coplanar_faces`] did.
#[derive(Clone, Debug, PartialEq)]
pub struct MeshCleanup {
    /// The validated polyhedron.
    pub polyhedron: ConvexPolyhedron,
    /// Number of input vertices merged into others.
    pub welded_vertices: usize,
    /// Number of input faces absorbed by merging coplanar neighbours.
    pub merged_faces: usize,
    /// Whether every face was wound clockwise and had to be reversed.
    pub flipped: bool,
}

/// Weld, orient and merge a closed mesh, then validate it as a convex
/// polyhedron. Errors refer to the *input* face and vertex numbers where
/// they can.
///
/// ```
/// use ics_core::geometry::merge_coplanar_faces;
/// use ics_core::math::Point3;
/// use ics_core::Tolerances;
/// // A unit cube as 12 triangles.
/// let v: Vec<Point3> = (0..8).map(|i| Point3::new((i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64)).collect();
/// let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
/// let tris: Vec<Vec<usize>> = quads.iter().flat_map(|q| [vec![q[0], q[1], q[2]], vec![q[0], q[2], q[3]]]).collect();
/// let m = merge_coplanar_faces(&v, &tris, &Tolerances::default()).unwrap();
/// assert_eq!(m.polyhedron.face_count(), 6);
/// assert_eq!(m.merged_faces, 6);
/// ```
pub fn merge_coplanar_faces(
    vertices: &[Point3],
    faces: &[Vec<usize>],
    tol: &Tolerances,
) -> Result<MeshCleanup, GeometryError> {
    let nv = vertices.len();
    let scale = super::scale::bbox_diagonal3(vertices);
    super::scale::check_range(
        vertices
            .iter()
            .enumerate()
            .flat_map(|(i, v)| [(i, v.x), (i, v.y), (i, v.z)]),
        scale,
    )?;
    if faces.len() < 4 {
        return Err(GeometryError::TooFew {
            what: "faces",
            found: faces.len(),
            needed: 4,
        });
    }
    for (fi, f) in faces.iter().enumerate() {
        for &vi in f {
            if vi >= nv {
                return Err(GeometryError::BadIndex {
                    face: fi,
                    vertex: vi,
                    count: nv,
                });
            }
        }
    }
    let lt = tol.length_at(scale);

    // 1. Weld coincident vertices (hash grid, O(n)).
    let rep = super::weld::weld3(vertices, lt);
    let welded_vertices = (0..nv).filter(|&i| rep[i] != i).count();

    // 2. Remap faces; drop repeated consecutive indices.
    let mut fs: Vec<Vec<usize>> = Vec::with_capacity(faces.len());
    for (fi, f) in faces.iter().enumerate() {
        let mut g: Vec<usize> = Vec::with_capacity(f.len());
        for &vi in f {
            let r = rep[vi];
            if g.last() != Some(&r) {
                g.push(r);
            }
        }
        while g.len() > 1 && g.first() == g.last() {
            g.pop();
        }
        let mut s = g.clone();
        s.sort_unstable();
        s.dedup();
        if g.len() < 3 || s.len() != g.len() {
            return Err(GeometryError::DegenerateFace { face: fi });
        }
        // Degenerate when the face is thinner than the tolerance: twice its
        // area over its longest edge (a triangle's smallest height).
        let area = 0.5 * newell_normal(vertices, &g).norm();
        if 2.0 * area <= lt * super::polyhedron::longest_edge(vertices, &g) {
            return Err(GeometryError::DegenerateFace { face: fi });
        }
        fs.push(g);
    }

    // 3. Duplicate faces.
    if let Some((a, b)) = super::polyhedron::first_duplicate_face(&fs) {
        return Err(GeometryError::DuplicateFace { a, b });
    }

    // 4. Closed and consistently oriented.
    let mut directed =
        EdgeIndex::new(nv, &fs).map_err(|(a, b)| GeometryError::NonManifold { a, b })?;
    for (a, b, _) in directed.iter() {
        if directed.face(b, a).is_none() {
            return Err(GeometryError::OpenMesh { a, b });
        }
    }

    // 5. Orientation: outward when the signed volume is positive.
    let mut vol = 0.0;
    for f in &fs {
        let a = vertices[f[0]].coords;
        for k in 1..f.len() - 1 {
            vol += a.dot(&vertices[f[k]].coords.cross(&vertices[f[k + 1]].coords));
        }
    }
    let flipped = vol < 0.0;
    if flipped {
        for f in fs.iter_mut() {
            f.reverse();
        }
        directed = EdgeIndex::new(nv, &fs).map_err(|(a, b)| GeometryError::NonManifold { a, b })?;
    }

    // 6. Group coplanar neighbours (union–find).
    let normals: Vec<Vector3> = fs
        .iter()
        .map(|f| newell_normal(vertices, f).normalize())
        .collect();
    let mut parent: Vec<usize> = (0..fs.len()).collect();
    fn find(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    let coplanar = |a: usize, b: usize| -> bool {
        if normals[a].dot(&normals[b]) < 1.0 - 1e-9 {
            return false;
        }
        let n = normals[a];
        let o = n.dot(&vertices[fs[a][0]].coords);
        fs[b]
            .iter()
            .all(|&i| (n.dot(&vertices[i].coords) - o).abs() <= lt)
    };
    for (a, b, fa) in directed.iter() {
        let fb = directed.face(b, a).expect("closed mesh");
        if fa < fb && coplanar(fa, fb) {
            let ra = find(&mut parent, fa);
            let rb = find(&mut parent, fb);
            if ra != rb {
                parent[ra.max(rb)] = ra.min(rb);
            }
        }
    }
    let mut groups: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
    for fi in 0..fs.len() {
        let r = find(&mut parent, fi);
        groups.entry(r).or_default().push(fi);
    }
    let merged_faces = fs.len() - groups.len();

    // 7. Boundary loop of each group, collinear vertices removed.
    let mut loops: Vec<Vec<usize>> = Vec::with_capacity(groups.len());
    for (&root, members) in &groups {
        if members.len() == 1 {
            loops.push(fs[root].clone());
            continue;
        }
        let mut next: BTreeMap<usize, usize> = BTreeMap::new();
        for &fi in members {
            let f = &fs[fi];
            for k in 0..f.len() {
                let (a, b) = (f[k], f[(k + 1) % f.len()]);
                let other = directed.face(b, a).expect("closed mesh");
                if find(&mut parent, other) != root && next.insert(a, b).is_some() {
                    return Err(GeometryError::NonManifold { a, b });
                }
            }
        }
        let start = *next.keys().next().expect("a face group has a boundary");
        let mut lp = vec![start];
        let mut cur = next[&start];
        while cur != start {
            if lp.len() > next.len() {
                return Err(GeometryError::NonManifold { a: start, b: cur });
            }
            lp.push(cur);
            cur = match next.get(&cur) {
                Some(&n) => n,
                None => return Err(GeometryError::OpenMesh { a: cur, b: cur }),
            };
        }
        if lp.len() != next.len() {
            // More than one boundary loop: a face with a hole is not convex.
            return Err(GeometryError::NonConvex {
                face: root,
                vertex: lp[0],
                distance: 0.0,
            });
        }
        loops.push(lp);
    }
    // Remove vertices where a loop goes straight on.
    let straight = |lp: &[usize], k: usize| -> bool {
        let n = lp.len();
        let a = vertices[lp[(k + n - 1) % n]];
        let b = vertices[lp[k]];
        let c = vertices[lp[(k + 1) % n]];
        let u = b - a;
        let w = c - b;
        u.cross(&w).norm() <= 1e-9 * u.norm() * w.norm() && u.dot(&w) > 0.0
    };
    for lp in loops.iter_mut() {
        // One pass keeps the corners; removing a straight vertex never
        // makes a kept corner straight (its neighbours stay on the same
        // two lines), so one pass suffices.
        let keep: Vec<bool> = (0..lp.len()).map(|k| !straight(lp, k)).collect();
        if keep.iter().filter(|&&k| k).count() >= 3 {
            let kept: Vec<usize> = lp
                .iter()
                .zip(&keep)
                .filter(|(_, &k)| k)
                .map(|(&i, _)| i)
                .collect();
            *lp = kept;
        }
    }

    // 8. Drop unused vertices and re-index.
    let mut new_index: Vec<Option<usize>> = vec![None; nv];
    let mut new_vertices: Vec<Point3> = Vec::new();
    for lp in &loops {
        for &i in lp {
            if new_index[i].is_none() {
                new_index[i] = Some(new_vertices.len());
                new_vertices.push(vertices[i]);
            }
        }
    }
    let new_faces: Vec<Vec<usize>> = loops
        .iter()
        .map(|lp| {
            lp.iter()
                .map(|&i| new_index[i].expect("indexed above"))
                .collect()
        })
        .collect();
    let polyhedron = ConvexPolyhedron::new(new_vertices, new_faces, tol)?;
    Ok(MeshCleanup {
        polyhedron,
        welded_vertices,
        merged_faces,
        flipped,
    })
}
