//! Face quadruples (thesis §3.4.1): essential equilibrium, the
//! equilibrium polytope (3.5)+(3.6) and its projections (sub-faces), and
//! the distance ranges between (sub-)faces used by the shell pruning
//! (§3.4.2).

use ics_core::geometry::{face_face_distance_range, ConvexPolyhedron, DistanceRange};
use ics_core::lp::{project_polytope, Cmp, LinearProgram, Projection2};
use ics_core::math::{Point2, Point3, Real, Vector3};

/// The equilibrium weights of four face normals (§3.4.1): the unique
/// `λ` with `Σ λ_i n_i = 0`, all positive and summing to 1. `None` when
/// some three normals are coplanar (`|det| ≤ coplanar_tol`), which makes
/// the weights non-unique, or when the weights do not share one sign.
///
/// By Cramer's rule `λ_i ∝ (−1)^i det(n_j, n_k, n_l)` over the other three
/// normals.
///
/// ```
/// use ics_fixture::faces::equilibrium_weights;
/// use ics_core::shapes::regular_tetrahedron;
/// let t = regular_tetrahedron(1.0);
/// let n = [t.normal(0), t.normal(1), t.normal(2), t.normal(3)];
/// let l = equilibrium_weights(&n, 1e-9).unwrap();
/// assert!(l.iter().all(|x| (x - 0.25).abs() < 1e-12));
/// ```
pub fn equilibrium_weights(n: &[Vector3; 4], coplanar_tol: Real) -> Option<[Real; 4]> {
    let det = |a: usize, b: usize, c: usize| n[a].dot(&n[b].cross(&n[c]));
    let raw = [det(1, 2, 3), -det(0, 2, 3), det(0, 1, 3), -det(0, 1, 2)];
    if raw.iter().any(|d| d.abs() <= coplanar_tol) {
        return None;
    }
    let pos = raw.iter().all(|&d| d > 0.0);
    let neg = raw.iter().all(|&d| d < 0.0);
    if !(pos || neg) {
        return None;
    }
    let s: Real = raw.iter().sum();
    Some(raw.map(|d| d / s))
}

/// The equilibrium polytope of four faces (3.5)+(3.6): variables are the
/// in-plane coordinates `(u_i, v_i)` of the four contacts in the faces'
/// [`FaceFrame`](ics_core::geometry::FaceFrame)s (variables `2i`, `2i+1`);
/// the torque balance `Σ λ_i p_i × n_i = 0` gives three equalities and
/// each face's edges give `f_ij(u_i, v_i) ≤ 0`, relaxed outward by
/// `slack` so that pruning stays conservative (contacts on an edge count).
pub fn equilibrium_polytope(
    part: &ConvexPolyhedron,
    faces: &[usize; 4],
    lambda: &[Real; 4],
    slack: Real,
) -> LinearProgram {
    let mut lp = LinearProgram::new(8);
    let frames = faces.map(|f| part.face_frame(f));
    for row in 0..3 {
        let mut coeffs = Vec::with_capacity(8);
        let mut rhs = 0.0;
        for i in 0..4 {
            let fr = &frames[i];
            let n = fr.normal * lambda[i];
            let du = fr.u.cross(&n);
            let dv = fr.v.cross(&n);
            let c0 = fr.origin.coords.cross(&n);
            coeffs.push((2 * i, du[row]));
            coeffs.push((2 * i + 1, dv[row]));
            rhs -= c0[row];
        }
        lp.add(coeffs, Cmp::Eq, rhs);
    }
    for (i, &f) in faces.iter().enumerate() {
        for h in part.face_polygon(f).halfplanes() {
            lp.add(
                vec![(2 * i, h.normal.x), (2 * i + 1, h.normal.y)],
                Cmp::Ge,
                h.offset - slack,
            );
        }
        // Free variables: bound them by the face's extent (the face
        // inequalities already do; explicit bounds help the simplex).
        let poly = part.face_polygon(f);
        let (mut lo, mut hi) = (
            Point2::new(Real::INFINITY, Real::INFINITY),
            Point2::new(Real::NEG_INFINITY, Real::NEG_INFINITY),
        );
        for v in poly.vertices() {
            lo = Point2::new(lo.x.min(v.x), lo.y.min(v.y));
            hi = Point2::new(hi.x.max(v.x), hi.y.max(v.y));
        }
        lp.set_bounds(2 * i, lo.x - 2.0 * slack, hi.x + 2.0 * slack);
        lp.set_bounds(2 * i + 1, lo.y - 2.0 * slack, hi.y + 2.0 * slack);
    }
    lp
}

/// The sub-faces of four faces that can take part in an equilibrium
/// (§3.4.1): the projections of the equilibrium polytope onto each face's
/// `(u_i, v_i)`, as loops of locator *centres* (the sub-face moved outward
/// by the locator radius `r`). `None` when the polytope is empty. A
/// projection that fails or degenerates to a segment or a point is
/// replaced by the whole face (pruning must never drop a fixture).
pub fn equilibrium_subfaces(
    part: &ConvexPolyhedron,
    faces: &[usize; 4],
    lambda: &[Real; 4],
    r: Real,
    slack: Real,
) -> Option<[Vec<Point3>; 4]> {
    let lp = equilibrium_polytope(part, faces, lambda, slack);
    if !lp.is_feasible() {
        return None;
    }
    let mut out: [Vec<Point3>; 4] = Default::default();
    for (i, o) in out.iter_mut().enumerate() {
        let f = faces[i];
        let frame = part.face_frame(f);
        let shift = -frame.normal * r;
        *o = match project_polytope(&lp, 2 * i, 2 * i + 1, slack * 1e-3) {
            Some(Projection2::Empty) => return None,
            Some(Projection2::Polygon(v)) if v.len() >= 3 => {
                v.iter().map(|q| frame.to_world(q) + shift).collect()
            }
            _ => part.grown_face_vertices(f, r),
        };
    }
    Some(out)
}

/// The distance ranges between the locator-centre loops of four faces,
/// each widened by `eps`: `[i][j]` bounds `|c_i − c_j|`.
pub fn distance_ranges(
    loops: &[Vec<Point3>; 4],
    normals: &[Vector3; 4],
    eps: Real,
) -> [[DistanceRange; 4]; 4] {
    let mut out = [[DistanceRange { min: 0.0, max: 0.0 }; 4]; 4];
    for i in 0..4 {
        for j in (i + 1)..4 {
            let d = face_face_distance_range(&loops[i], &normals[i], &loops[j], &normals[j])
                .widened(eps);
            out[i][j] = d;
            out[j][i] = d;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::rng::SplitMix64;
    use ics_core::shapes;

    #[test]
    fn weights_balance_the_normals() {
        let mut rng = SplitMix64::new(4);
        let mut found = 0;
        for _ in 0..500 {
            let n = [rng.unit3(), rng.unit3(), rng.unit3(), rng.unit3()];
            if let Some(l) = equilibrium_weights(&n, 1e-9) {
                found += 1;
                let s: Vector3 = (0..4).map(|i| n[i] * l[i]).sum();
                assert!(s.norm() < 1e-12);
                assert!(l.iter().all(|&x| x > 0.0));
                assert!((l.iter().sum::<Real>() - 1.0).abs() < 1e-12);
            } else {
                // Then no positive combination balances them: check by LP.
                let mut lp = LinearProgram::new(4);
                for k in 0..4 {
                    lp.set_bounds(k, 1e-3, Real::INFINITY);
                }
                for row in 0..3 {
                    lp.add((0..4).map(|k| (k, n[k][row])).collect(), Cmp::Eq, 0.0);
                }
                assert!(!lp.is_feasible());
            }
        }
        assert!(found > 20, "only {found} balanced quadruples");
    }

    #[test]
    fn subfaces_lie_in_their_faces_and_contain_planted_equilibria() {
        let part = shapes::builtin_tetrahedron();
        let faces = [0, 1, 2, 3];
        let n = faces.map(|f| part.normal(f));
        let l = equilibrium_weights(&n, 1e-9).unwrap();
        let r = 0.25;
        let subs = equilibrium_subfaces(&part, &faces, &l, r, 1e-9).unwrap();
        // Random equilibria: sample contacts on three faces, solve the
        // fourth by least squares, keep those inside.
        let lp = equilibrium_polytope(&part, &faces, &l, 0.0);
        let mut rng = SplitMix64::new(9);
        let mut hits = 0;
        for _ in 0..300 {
            let obj: Vec<Real> = (0..8).map(|_| rng.normal()).collect();
            let mut lp2 = lp.clone();
            lp2.maximize(obj);
            if let Some(x) = lp2.solve().point() {
                hits += 1;
                for i in 0..4 {
                    let fr = part.face_frame(faces[i]);
                    let p = fr.to_world(&Point2::new(x[2 * i], x[2 * i + 1])) - fr.normal * r;
                    // Inside the sub-face loop (convex, in the face plane).
                    let loop_ = &subs[i];
                    let inside = (0..loop_.len()).all(|k| {
                        let a = loop_[k];
                        let b = loop_[(k + 1) % loop_.len()];
                        let s = (b - a).cross(&(p - a)).dot(&(-fr.normal));
                        s >= -1e-7
                    });
                    assert!(inside, "equilibrium contact outside its sub-face");
                }
            }
        }
        assert!(hits > 200);
    }
}
