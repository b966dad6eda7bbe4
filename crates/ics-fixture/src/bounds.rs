//! Exact necessary conditions computed once per face assignment
//! (docs/theory.md, "Exact pruning rules"):
//!
//! * [`UpCone`] — rule O: the world's up direction seen from the part,
//!   `u = Rᵀ e_z`, must make every plate-1 face face down and every
//!   plate-2 face face up: `n_i · u > 0` on plate 1, `< 0` on plate 2. The
//!   set of such `u` on the unit sphere is a convex spherical polygon; an
//!   empty one rejects the whole assignment before any position is known.
//! * [`vertical_offsets`] — rule H: the world height difference of two
//!   locator centres is `u · (g_j − g_i)`, with `u` in the cone and
//!   `g_j − g_i` in the difference of the two (sub-)faces' centre loops, so
//!   it lies in an interval known before the scan. Same-plate pairs bound
//!   the relative heights, cross-plate pairs bound δ.
//! * [`margin_bound`] — an upper bound on the immobility margin of every
//!   fixture of a face quadruple (for `--limit`).

use ics_core::geometry::ConvexPolyhedron;
use ics_core::lp::{Cmp, LinearProgram};
use ics_core::math::{Point3, Real, Vector3};

/// The closed spherical polygon `{u : |u| = 1, a_k · u ≥ 0}` of an
/// assignment, `a_k = n_k` on plate 1 and `−n_k` on plate 2 (rule O).
#[derive(Clone, Debug, PartialEq)]
pub struct UpCone {
    /// The constraint directions `a_k` (unit).
    pub normals: Vec<Vector3>,
}

/// Slack on the constraints of points tested for membership: accepting
/// points slightly outside only enlarges the bounds (conservative).
const CONE_SLACK: Real = 1e-12;

impl UpCone {
    /// The cone of the faces' inward normals, with `plate2[i]` telling
    /// which plate face `i` is held by.
    pub fn new(normals: &[Vector3; 4], plate2: &[bool; 4]) -> Self {
        UpCone {
            normals: (0..4)
                .map(|i| if plate2[i] { -normals[i] } else { normals[i] })
                .collect(),
        }
    }

    fn contains(&self, u: &Vector3) -> bool {
        self.normals.iter().all(|a| a.dot(u) >= -CONE_SLACK)
    }

    /// The points where `u · w` can be largest on the polygon: `ŵ`, the
    /// critical point of each boundary great circle, and the vertices
    /// (pairwise intersections of the circles), each kept when it lies in
    /// the polygon.
    fn critical_points(&self, w: &Vector3, out: &mut Vec<Vector3>) {
        out.clear();
        let n = w.norm();
        if n > 0.0 {
            let d = w / n;
            if self.contains(&d) {
                out.push(d);
            }
        }
        for a in &self.normals {
            let v = w - a * a.dot(w);
            let m = v.norm();
            if m > 0.0 {
                let d = v / m;
                if self.contains(&d) {
                    out.push(d);
                }
            }
        }
        for i in 0..self.normals.len() {
            for j in (i + 1)..self.normals.len() {
                let c = self.normals[i].cross(&self.normals[j]);
                let m = c.norm();
                if m > 1e-15 {
                    for d in [c / m, -c / m] {
                        if self.contains(&d) {
                            out.push(d);
                        }
                    }
                }
            }
        }
    }

    /// Whether the open cone `{a_k · u > τ}` can be non-empty: the largest
    /// `min_k a_k · u` over the cube `|u|∞ ≤ 1` (which contains the unit
    /// sphere) is at least `τ/2` (by LP). `false` proves that no rotation
    /// makes every plate-1 face face down and every plate-2 face face up by
    /// more than `τ`.
    pub fn may_be_nonempty(&self, tau: Real) -> bool {
        let mut lp = LinearProgram::new(4);
        for k in 0..3 {
            lp.set_bounds(k, -1.0, 1.0);
        }
        lp.set_bounds(3, -2.0, 2.0);
        for a in &self.normals {
            lp.add(vec![(0, a.x), (1, a.y), (2, a.z), (3, -1.0)], Cmp::Ge, 0.0);
        }
        lp.maximize(vec![0.0, 0.0, 0.0, 1.0]);
        match lp.solve().value() {
            Some(t) => t >= 0.5 * tau,
            // An LP failure proves nothing: keep the assignment.
            None => true,
        }
    }

    /// `max u · w` over the polygon (exact: the maximum of a linear
    /// function on a compact region of the sphere bounded by great-circle
    /// arcs is at `ŵ`, at the critical point of an arc, or at a vertex).
    /// `None` when the polygon is empty.
    pub fn support(&self, w: &Vector3) -> Option<Real> {
        self.support_point(w).map(|(v, _)| v)
    }

    /// [`UpCone::support`] and a point of the polygon where it is reached.
    pub fn support_point(&self, w: &Vector3) -> Option<(Real, Vector3)> {
        let mut pts = Vec::with_capacity(24);
        self.critical_points(w, &mut pts);
        pts.iter()
            .map(|u| (u.dot(w), *u))
            .reduce(|a, b| if b.0 > a.0 { b } else { a })
    }
}

/// [`UpCone::support`] with the polygon's vertices computed once: the same
/// candidate points (`ŵ`, the arcs' critical points, the vertices), so the
/// same values, without allocating per call (rule G evaluates it at every
/// vertex combination of the loops).
#[derive(Clone, Debug)]
pub struct ConeSupport<'a> {
    cone: &'a UpCone,
    vertices: Vec<Vector3>,
}

impl<'a> ConeSupport<'a> {
    /// Precompute the vertices of `cone` that lie in it.
    pub fn new(cone: &'a UpCone) -> Self {
        let a = &cone.normals;
        let mut vertices = Vec::new();
        for i in 0..a.len() {
            for j in (i + 1)..a.len() {
                let c = a[i].cross(&a[j]);
                let m = c.norm();
                if m > 1e-15 {
                    for d in [c / m, -c / m] {
                        if cone.contains(&d) {
                            vertices.push(d);
                        }
                    }
                }
            }
        }
        ConeSupport { cone, vertices }
    }

    /// `max u · w` over the polygon; `None` when no candidate lies in it.
    pub fn support(&self, w: &Vector3) -> Option<Real> {
        let mut best: Option<Real> = None;
        let mut take = |u: &Vector3| {
            let v = u.dot(w);
            best = Some(best.map_or(v, |b: Real| b.max(v)));
        };
        let n = w.norm();
        if n > 0.0 {
            let d = w / n;
            if self.cone.contains(&d) {
                take(&d);
            }
        }
        for a in &self.cone.normals {
            let v = w - a * a.dot(w);
            let m = v.norm();
            if m > 0.0 {
                let d = v / m;
                if self.cone.contains(&d) {
                    take(&d);
                }
            }
        }
        for d in &self.vertices {
            take(d);
        }
        best
    }
}

/// Rule H: for each ordered pair `(i, j)`, an interval `[lo, hi]` holding
/// the world height difference `z(c_j) − z(c_i) = u · (g_j − g_i)` of any
/// fixture, with `g_i` in the centre loop `loops[i]` of face `i` and `u`
/// in the cone; widened by `eps`. Directions where [`UpCone::support`]
/// finds no critical point fall back to the trivial bound `|w|`
/// (emptiness of the cone is decided by [`UpCone::may_be_nonempty`]).
///
/// The maximum of `u · w` over `u` in the cone and `w` in the convex
/// difference polytope `conv(loops[j]) − conv(loops[i])` is reached at a
/// vertex of that polytope (linear in `w`), i.e. at a difference of two
/// loop vertices, and for each such `w` [`UpCone::support`] is exact.
pub fn vertical_offsets(
    cone: &UpCone,
    loops: &[Vec<Point3>; 4],
    eps: Real,
) -> [[(Real, Real); 4]; 4] {
    let mut out = [[(0.0, 0.0); 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            if i == j {
                continue;
            }
            let mut hi = Real::NEG_INFINITY;
            let mut lo = Real::INFINITY;
            for a in &loops[i] {
                for b in &loops[j] {
                    let w = b - a;
                    let up = cone.support(&w).unwrap_or(w.norm());
                    let down = cone.support(&-w).unwrap_or(w.norm());
                    hi = hi.max(up);
                    lo = lo.min(-down);
                }
            }
            out[i][j] = (lo - eps, hi + eps);
        }
    }
    out
}

/// An upper bound on the immobility margin `−λ_max(K)` of every fixture
/// touching four faces with weights `λ` (eq. 3.2), for locators of radius
/// `r`.
///
/// For a unit `ω`, `ωᵀ(−K)ω = Σ λ_i (r(1 − (n_i·ω)²) − o_i + (n_i·ω)(ω·p_i))`
/// (using `n_i · p_i = o_i` on face `i`), linear in the contacts, and
/// `margin ≤ ωᵀ(−K)ω` for every `ω`; its maximum over the equilibrium
/// polytope (contacts inside the faces, torque balance) is an LP. The
/// trace gives `margin ≤ tr(−K)/3 = (2/3) Σ λ_i (r − o_i)`, a constant.
/// The bound is the smallest over the coordinate axes, the cube diagonals
/// and a few refinement directions (the least eigenvector of `−K` at the
/// last LP optimum). `None` when the polytope is empty.
pub fn margin_bound(
    part: &ConvexPolyhedron,
    faces: &[usize; 4],
    lambda: &[Real; 4],
    r: Real,
    slack: Real,
) -> Option<Real> {
    let lp0 = crate::faces::equilibrium_polytope(part, faces, lambda, slack);
    if !lp0.is_feasible() {
        return None;
    }
    let frames = faces.map(|f| part.face_frame(f));
    let n = faces.map(|f| part.normal(f));
    let o = faces.map(|f| part.offset(f));
    let trace: Real = (0..4).map(|i| lambda[i] * (r - o[i])).sum::<Real>() * 2.0 / 3.0;
    let mut best = trace;
    let mut dirs: Vec<Vector3> = Vec::new();
    for x in [-1.0, 0.0, 1.0] {
        for y in [-1.0, 0.0, 1.0] {
            for z in [0.0, 1.0] {
                let v = Vector3::new(x, y, z);
                // One of ±ω suffices (the form is even in ω).
                if v.norm() > 0.0 && (z > 0.0 || y > 0.0 || (y == 0.0 && x > 0.0)) {
                    dirs.push(v.normalize());
                }
            }
        }
    }
    let eval = |w: &Vector3| -> Option<(Real, Vec<Real>)> {
        let mut lp = lp0.clone();
        let mut c = vec![0.0; 8];
        let mut konst = 0.0;
        for i in 0..4 {
            let nw = n[i].dot(w);
            konst += lambda[i] * (r * (1.0 - nw * nw) - o[i]);
            let g = w * (lambda[i] * nw);
            // p_i = origin + u·e_u + v·e_v.
            konst += g.dot(&frames[i].origin.coords);
            c[2 * i] = g.dot(&frames[i].u);
            c[2 * i + 1] = g.dot(&frames[i].v);
        }
        lp.maximize(c);
        let out = lp.solve();
        let x = out.point()?.to_vec();
        Some((out.value()? + konst + slack, x))
    };
    let mut last: Option<Vec<Real>> = None;
    for d in &dirs {
        if let Some((v, x)) = eval(d) {
            if v < best {
                best = v;
                last = Some(x);
            }
        }
    }
    // Refine with the least eigenvector of −K at the current optimum.
    for _ in 0..6 {
        let Some(x) = last.take() else { break };
        let contacts: Vec<ics_core::mobility::SphereContact> = (0..4)
            .map(|i| ics_core::mobility::SphereContact {
                point: frames[i].to_world(&ics_core::math::Point2::new(x[2 * i], x[2 * i + 1])),
                normal: n[i],
                radius: r,
            })
            .collect();
        let k = -ics_core::mobility::curvature_matrix3(&contacts, lambda);
        let e = k.symmetric_eigen();
        let (imin, _) = e
            .eigenvalues
            .iter()
            .enumerate()
            .min_by(|a, b| a.1.total_cmp(b.1))
            .expect("three eigenvalues");
        let w: Vector3 = e.eigenvectors.column(imin).into_owned();
        if let Some((v, x2)) = eval(&w) {
            if v < best - 1e-12 * best.abs().max(1.0) {
                best = v;
                last = Some(x2);
            }
        }
    }
    Some(best)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::rng::SplitMix64;

    /// The support over the cone against dense sampling of the sphere.
    #[test]
    fn support_matches_sampling() {
        let mut rng = SplitMix64::new(3);
        let mut checked = 0;
        for _ in 0..200 {
            let n = [rng.unit3(), rng.unit3(), rng.unit3(), rng.unit3()];
            let plate2 = [false, rng.next_f64() < 0.5, true, rng.next_f64() < 0.5];
            let cone = UpCone::new(&n, &plate2);
            let w = rng.unit3() * rng.uniform(0.5, 3.0);
            assert_eq!(
                ConeSupport::new(&cone).support(&w),
                cone.support(&w),
                "the precomputed support agrees"
            );
            let exact = cone.support_point(&w).map(|(v, u)| {
                // Attained inside the polygon: so it is not an overestimate.
                assert!(cone.normals.iter().all(|a| a.dot(&u) >= -1e-9));
                assert!((u.norm() - 1.0).abs() < 1e-12 && (u.dot(&w) - v).abs() < 1e-12);
                v
            });
            let mut sampled: Option<Real> = None;
            for _ in 0..20000 {
                let u = rng.unit3();
                if cone.normals.iter().all(|a| a.dot(&u) >= 0.0) {
                    let v = u.dot(&w);
                    sampled = Some(sampled.map_or(v, |s: Real| s.max(v)));
                }
            }
            match (exact, sampled) {
                (Some(e), Some(s)) => {
                    assert!(e >= s - 1e-12, "support {e} below a sampled {s}");
                    checked += 1;
                }
                (None, Some(s)) => panic!("empty cone but sample {s}"),
                _ => {}
            }
            if exact.is_some() {
                assert!(cone.may_be_nonempty(0.0));
            }
        }
        assert!(checked > 50);
    }
}
