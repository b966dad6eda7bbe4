//! Maximum independent capture discs, MICaDs (thesis §6.2).
//!
//! Three discs Ω_i of radius ρ touching the grown edges E_i of the polygon
//! from outside are *independent capture discs* when every robot triple
//! `q ∈ Ω_0 × Ω_1 × Ω_2` cages the polygon. Lemma 3: no critical
//! configuration exists while `|q_i − q_j| ≤ R_ij = min(d_ij, d_ji)`, with
//! `d_ij` the distance from the end `A_i` of `E_i` farthest from the line of
//! `E_j` to the segment `E_j`. With disc centres `u_i`, the farthest points
//! of Ω_i and Ω_j are `|u_i − u_j| + 2ρ` apart, so the discs are ICaDs when
//! `|u_i − u_j| + 2ρ ≤ R_ij` for the three pairs (Lemma 4) and the touching
//! points immobilize the polygon.
//!
//! **Double contact (Lemma 5).** With `c = (s, t)` the point where the three
//! contact normals meet and `ρ_i = n_i·c − g_i + ρ` the distance from `c` to
//! `u_i`, `|u_i − u_j|² = ρ_i² + ρ_j² − 2 ρ_i ρ_j cos(α_i − α_j)`: the
//! thesis's three quadratics in `(s, t, ρ)` say that all three pairs are
//! tight. They are solved by homotopy continuation (ics-core) and the
//! largest physically valid root is kept: `ρ > 0`, `R_ij − 2ρ ≥ 0`, `c` on
//! the inner side of the three edges and each touching point inside its
//! edge. Beyond the thesis: the constraints are convex in `(s, t, ρ)` (a
//! norm plus a linear term), so the root is the global maximum exactly when
//! the KKT multipliers are non-negative ([`Micad::lemma5_root`]). When no
//! root is valid, or the valid root is not the maximum, the convex problem
//! is solved directly (nested golden-section search of the concave maximal
//! radius over the valid concurrency points): there the optimum has an
//! edge-end or inner-side constraint active, a case Lemma 5 overlooks. The
//! tests compare both with a direct numerical search.
//!
//! **Triple contact (6.2).** When no double-contact root is valid, the
//! robots start at the immobilizing placement `q⁰` of ch. 5 and every
//! pairwise distance grows by the same δ until robot i reaches the end
//! `A_i` (farthest from `E_j`) while robots j and k stay on their edges:
//! three quadratics in `(δ, t_j, t_k)`. The smallest positive δ over the
//! six ordered pairs gives discs of radius δ/4 touching at `q⁰`.

use crate::error::RobotsError;
use crate::grasp::{equilibrium_weights, immobilizing_grasp, GrownEdge};
use ics_core::geometry::{
    point_segment_distance2, polygon_from_halfplanes, ConvexPolygon, HalfPlane2,
};
use ics_core::homotopy::{solve_total_degree, HomotopyOptions, PolySystem, Polynomial};
use ics_core::math::{Matrix3, Point2, Pose2, Real, Vector2, Vector3};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The pairs of robots in the order used by every `[_; 3]` of pair values:
/// `(0, 1)`, `(1, 2)`, `(2, 0)`.
pub const PAIRS: [(usize, usize); 3] = [(0, 1), (1, 2), (2, 0)];

/// How a MICaD triple was built.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MicadCase {
    /// Lemma 5: the double-contact construction.
    Double,
    /// (6.2): the triple-contact fallback, radius δ/4.
    Triple,
}

/// The distances of Lemma 3 for three grown edges (polygon frame).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaptureDistances {
    /// `d[i][j]`: distance from the end `A_i` of edge i farthest from the
    /// line of edge j to the segment of edge j (0 on the diagonal).
    pub d: [[Real; 3]; 3],
    /// `R_ij = min(d_ij, d_ji)` for the pairs of [`PAIRS`].
    pub r: [Real; 3],
}

/// The end of grown edge `i` farthest from the line of grown edge `j`
/// (the `A_i` of §6.2), polygon frame.
pub fn far_end(lines: &[GrownEdge; 3], i: usize, j: usize) -> Point2 {
    let l = &lines[i];
    let a = l.point(l.eta_min);
    let b = l.point(l.eta_max);
    let nj = lines[j].normal;
    if nj.dot(&a.coords) >= nj.dot(&b.coords) {
        a
    } else {
        b
    }
}

/// Lemma 3's distances `d_ij` and `R_ij` (thesis §6.2, Fig. 6.3).
pub fn capture_distances(lines: &[GrownEdge; 3]) -> CaptureDistances {
    let mut d = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            if i != j {
                let a = far_end(lines, i, j);
                let l = &lines[j];
                d[i][j] = point_segment_distance2(&a, &l.point(l.eta_min), &l.point(l.eta_max));
            }
        }
    }
    let r = PAIRS.map(|(i, j)| d[i][j].min(d[j][i]));
    CaptureDistances { d, r }
}

/// A triple of maximum independent capture discs (polygon frame).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Micad {
    /// The polygon (not grown).
    pub polygon: ConvexPolygon,
    /// Robot radius.
    pub robot_radius: Real,
    /// The three edges, robot i on `edges[i]`.
    pub edges: [usize; 3],
    /// The grown edges, in robot order.
    pub lines: [GrownEdge; 3],
    /// The common disc radius ρ.
    pub radius: Real,
    /// Which construction gave it.
    pub case: MicadCase,
    /// The robot centres where the discs touch the grown edges: they
    /// immobilize the polygon (its normals meet at `concurrency`).
    pub immobilizing: [Point2; 3],
    /// The disc centres: `immobilizing[i]` plus ρ times the outward normal.
    pub centers: [Point2; 3],
    /// Where the three contact normals meet.
    pub concurrency: Point2,
    /// Equilibrium weights of the three normals (positive, sum 1).
    pub weights: [Real; 3],
    /// Lemma 3's `R_ij` for the pairs of [`PAIRS`].
    pub capture_distances: [Real; 3],
    /// Whether the radius is the thesis's Lemma 5 root (the three pairs
    /// tight, KKT multipliers non-negative: the global maximum). `false`
    /// for a double-contact optimum found by the convex search (an edge-end
    /// or inner-side constraint active) and for the triple-contact case.
    pub lemma5_root: bool,
}

impl Micad {
    /// Disc i placed with the polygon at `pose`: (centre, radius).
    pub fn disc_at(&self, pose: &Pose2, i: usize) -> (Point2, Real) {
        (pose.apply(&self.centers[i]), self.radius)
    }
    /// The immobilizing robot centres with the polygon at `pose`.
    pub fn robots_at(&self, pose: &Pose2) -> [Point2; 3] {
        self.immobilizing.map(|c| pose.apply(&c))
    }
    /// Whether the robots `q` (world) lie in the discs placed at `pose`,
    /// with `tol` slack.
    pub fn contains(&self, pose: &Pose2, q: &[Point2; 3], tol: Real) -> bool {
        (0..3).all(|i| (q[i] - pose.apply(&self.centers[i])).norm() <= self.radius + tol)
    }
    /// The ch. 5 grasp of the immobilizing placement, at `pose` (robot i on
    /// `edges[i]`, contacts at `immobilizing`).
    pub fn grasp(&self, pose: Pose2) -> crate::Grasp {
        let scale = self.polygon.diameter().max(1.0);
        let margin = (0..3)
            .map(|i| {
                let l = &self.lines[i];
                let eta = l.direction.dot(&self.immobilizing[i].coords);
                (eta - l.eta_min)
                    .min(l.eta_max - eta)
                    .min(l.normal.dot(&self.concurrency.coords) - l.offset)
            })
            .fold(Real::INFINITY, Real::min)
            .max(1e-12 * scale);
        crate::Grasp {
            polygon: self.polygon.clone(),
            robot_radius: self.robot_radius,
            edges: self.edges,
            lines: self.lines,
            contacts: self.immobilizing,
            concurrency: self.concurrency,
            weights: self.weights,
            margin,
            pose,
        }
    }
}

/// A polynomial in 3 variables from a list of `(coeff, exps)`.
fn poly(terms: &[(Real, [u32; 3])]) -> Polynomial {
    let mut p = Polynomial::new(3);
    for (c, e) in terms {
        p.add_real(*c, e);
    }
    p
}

/// `Σ_{a,b} A[a] B[b] x_a x_b` for affine forms `A = (a0, a1, a2, const)`:
/// the terms of the product of two affine forms in three variables.
fn affine_product(a: &[Real; 4], b: &[Real; 4], scale: Real, out: &mut Vec<(Real, [u32; 3])>) {
    for p in 0..4 {
        for q in 0..4 {
            let c = scale * a[p] * b[q];
            if c == 0.0 {
                continue;
            }
            let mut e = [0u32; 3];
            if p < 3 {
                e[p] += 1;
            }
            if q < 3 {
                e[q] += 1;
            }
            out.push((c, e));
        }
    }
}

/// Real roots of three quadratics in three unknowns, polished by Newton's
/// method in real arithmetic. `f` evaluates the residuals and Jacobian.
fn real_roots3(
    sys: &PolySystem,
    f: &dyn Fn(&Vector3) -> (Vector3, Matrix3),
    scale: Real,
) -> Vec<Vector3> {
    let res = solve_total_degree(sys, &HomotopyOptions::default());
    let mut out: Vec<Vector3> = Vec::new();
    for s in &res.solutions {
        let big = s.x.iter().fold(0.0, |m: Real, z| m.max(z.norm()));
        if s.x.iter().any(|z| z.im.abs() > 1e-6 * (1.0 + big)) {
            continue;
        }
        let mut x = Vector3::new(s.x[0].re, s.x[1].re, s.x[2].re);
        for _ in 0..8 {
            let (r, j) = f(&x);
            match j.lu().solve(&r) {
                Some(dx) if dx.iter().all(|v| v.is_finite()) => {
                    x -= dx;
                    if dx.norm() < 1e-15 * (1.0 + x.norm()) {
                        break;
                    }
                }
                _ => break,
            }
        }
        let (r, _) = f(&x);
        if r.norm() > 1e-9 * scale * scale || !x.iter().all(|v| v.is_finite()) {
            continue;
        }
        if !out.iter().any(|y| (y - x).norm() < 1e-9 * (1.0 + x.norm())) {
            out.push(x);
        }
    }
    out
}

/// The touching point and whether it lies inside its grown edge.
fn foot(l: &GrownEdge, c: &Point2) -> (Point2, Real) {
    let eta = l.direction.dot(&c.coords);
    (l.point(eta), (eta - l.eta_min).min(l.eta_max - eta))
}

/// One candidate of the double-contact system, checked.
#[derive(Clone, Copy, Debug)]
struct Candidate {
    c: Point2,
    rho: Real,
}

fn double_contact(lines: &[GrownEdge; 3], r: &[Real; 3], scale: Real) -> Vec<Candidate> {
    // Unknowns x = (s, t, ρ) / scale; ρ_i = n_i·c − g_i + ρ.
    let aff = |i: usize| -> [Real; 4] {
        let n = lines[i].normal;
        [n.x, n.y, 1.0, -lines[i].offset / scale]
    };
    let mut polys = Vec::new();
    for (k, &(i, j)) in PAIRS.iter().enumerate() {
        let cos = lines[i].normal.dot(&lines[j].normal);
        let (ai, aj) = (aff(i), aff(j));
        let rr: [Real; 4] = [0.0, 0.0, -2.0, r[k] / scale];
        let mut t = Vec::new();
        affine_product(&ai, &ai, 1.0, &mut t);
        affine_product(&aj, &aj, 1.0, &mut t);
        affine_product(&ai, &aj, -2.0 * cos, &mut t);
        affine_product(&rr, &rr, -1.0, &mut t);
        polys.push(poly(&t));
    }
    let sys = PolySystem::new(polys);
    let f = |x: &Vector3| -> (Vector3, Matrix3) {
        let rho: Vec<Real> = (0..3)
            .map(|i| {
                let a = aff(i);
                a[0] * x[0] + a[1] * x[1] + a[2] * x[2] + a[3]
            })
            .collect();
        let mut v = Vector3::zeros();
        let mut jm = Matrix3::zeros();
        for (k, &(i, j)) in PAIRS.iter().enumerate() {
            let cos = lines[i].normal.dot(&lines[j].normal);
            let w = r[k] / scale - 2.0 * x[2];
            v[k] = rho[i] * rho[i] + rho[j] * rho[j] - 2.0 * cos * rho[i] * rho[j] - w * w;
            let (ai, aj) = (aff(i), aff(j));
            let di = 2.0 * rho[i] - 2.0 * cos * rho[j];
            let dj = 2.0 * rho[j] - 2.0 * cos * rho[i];
            for a in 0..3 {
                jm[(k, a)] = di * ai[a] + dj * aj[a];
            }
            jm[(k, 2)] += 4.0 * w;
        }
        (v, jm)
    };
    real_roots3(&sys, &f, 1.0)
        .into_iter()
        .map(|x| Candidate {
            c: Point2::new(x[0] * scale, x[1] * scale),
            rho: x[2] * scale,
        })
        .collect()
}

/// Physical validity of a double-contact candidate: ρ > 0, `R_ij ≥ 2ρ`,
/// `c` strictly inside the three edge lines, touching points inside the
/// edges. Returns the smallest margin (positive when valid).
fn validity(lines: &[GrownEdge; 3], r: &[Real; 3], cand: &Candidate) -> Real {
    let mut m = cand.rho;
    for k in 0..3 {
        m = m.min(r[k] - 2.0 * cand.rho);
    }
    for l in lines {
        m = m.min(l.normal.dot(&cand.c.coords) - l.offset);
        m = m.min(foot(l, &cand.c).1);
    }
    m
}

/// `|u_i − u_j| + 2ρ − R_ij` for each pair, and the gradients in `(s, t, ρ)`.
fn pair_constraints(
    lines: &[GrownEdge; 3],
    r: &[Real; 3],
    c: &Point2,
    rho: Real,
) -> ([Real; 3], [Vector3; 3]) {
    let u: Vec<Point2> = lines
        .iter()
        .map(|l| c - l.normal * (l.normal.dot(&c.coords) - l.offset + rho))
        .collect();
    let mut val = [0.0; 3];
    let mut grad = [Vector3::zeros(); 3];
    for (k, &(i, j)) in PAIRS.iter().enumerate() {
        let w = u[i] - u[j];
        let len = w.norm();
        val[k] = len + 2.0 * rho - r[k];
        let wh = if len > 0.0 { w / len } else { Vector2::zeros() };
        // u_i = c − ρ_i n_i: ∂u_i/∂c = I − n_i n_iᵀ, ∂u_i/∂ρ = −n_i.
        let (ni, nj) = (lines[i].normal, lines[j].normal);
        let gc = (wh - ni * ni.dot(&wh)) - (wh - nj * nj.dot(&wh));
        let gr = -ni.dot(&wh) + nj.dot(&wh) + 2.0;
        grad[k] = Vector3::new(gc.x, gc.y, gr);
    }
    (val, grad)
}

/// Whether `(0, 0, 1) = Σ μ_k ∇f_k` with `μ ≥ 0` (KKT of max ρ subject to
/// the three pair constraints, all active).
fn kkt(lines: &[GrownEdge; 3], r: &[Real; 3], cand: &Candidate) -> bool {
    let (_, g) = pair_constraints(lines, r, &cand.c, cand.rho);
    let m = Matrix3::from_columns(&g);
    match m.lu().solve(&Vector3::new(0.0, 0.0, 1.0)) {
        Some(mu) => mu.iter().all(|&x| x >= -1e-9),
        None => false,
    }
}

/// The largest radius ρ at concurrency point `c` for which the three pair
/// constraints hold, by bisection (the constraints grow with ρ); `None`
/// when `c` is not a valid concurrency point (outside an edge line, a
/// touching point off its edge) or no ρ > 0 fits. A direct check of
/// Lemma 4 used by the tests' numerical search.
pub fn radius_at(lines: &[GrownEdge; 3], r: &[Real; 3], c: &Point2) -> Option<Real> {
    for l in lines {
        if l.normal.dot(&c.coords) - l.offset < 0.0 || foot(l, c).1 < 0.0 {
            return None;
        }
    }
    let ok = |rho: Real| {
        pair_constraints(lines, r, c, rho)
            .0
            .iter()
            .all(|&v| v <= 0.0)
    };
    if !ok(0.0) {
        return None;
    }
    let mut lo = 0.0;
    let mut hi = r.iter().fold(Real::INFINITY, |a, &b| a.min(b)) / 2.0;
    if ok(hi) {
        return Some(hi);
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if ok(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(lo)
}

/// The valid concurrency points as half-planes `normal·c ≥ offset`: `c` on
/// the inner side of each edge line, its foot inside each edge.
fn domain(lines: &[GrownEdge; 3]) -> Vec<HalfPlane2> {
    let mut hs = Vec::new();
    for l in lines {
        hs.push(HalfPlane2::new(l.normal, l.offset));
        hs.push(HalfPlane2::new(l.direction, l.eta_min));
        hs.push(HalfPlane2::new(-l.direction, -l.eta_max));
    }
    hs
}

/// The largest ρ (possibly negative) with `|u_i − u_j| + 2ρ ≤ R_ij` for
/// the three pairs at concurrency point `c`, in closed form: with
/// `u_i − u_j = w + ρ m`, `w = h_j n_j − h_i n_i`, `m = n_j − n_i`, the
/// left side grows strictly with ρ (`|m| < 2`), and its root solves
/// `(|m|² − 4) ρ² + (2 w·m + 4R) ρ + |w|² − R² = 0` with `R − 2ρ ≥ 0`.
fn max_radius_closed(lines: &[GrownEdge; 3], r: &[Real; 3], c: &Point2) -> Real {
    let h = lines.map(|l| l.normal.dot(&c.coords) - l.offset);
    let mut best = Real::INFINITY;
    for (k, &(i, j)) in PAIRS.iter().enumerate() {
        let (ni, nj) = (lines[i].normal, lines[j].normal);
        let w = nj * h[j] - ni * h[i];
        let m = nj - ni;
        let a = m.norm_squared() - 4.0;
        let b = 2.0 * w.dot(&m) + 4.0 * r[k];
        let cc = w.norm_squared() - r[k] * r[k];
        let disc = (b * b - 4.0 * a * cc).max(0.0).sqrt();
        let g = |x: Real| (w + m * x).norm() + 2.0 * x - r[k];
        let roots = [(-b + disc) / (2.0 * a), (-b - disc) / (2.0 * a)];
        let root = roots
            .into_iter()
            .filter(|x| r[k] - 2.0 * x >= -1e-12 * r[k].abs().max(1.0))
            .min_by(|x, y| g(*x).abs().total_cmp(&g(*y).abs()))
            .unwrap_or(Real::NEG_INFINITY);
        best = best.min(root);
    }
    best
}

/// Maximum of a concave function on `[a, b]` by golden-section search.
fn golden_max(a: Real, b: Real, iters: usize, f: &mut dyn FnMut(Real) -> Real) -> (Real, Real) {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut a, mut b) = (a, b);
    let mut x1 = b - g * (b - a);
    let mut x2 = a + g * (b - a);
    let (mut f1, mut f2) = (f(x1), f(x2));
    for _ in 0..iters {
        if f1 >= f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = f(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = f(x2);
        }
    }
    if f1 >= f2 {
        (x1, f1)
    } else {
        (x2, f2)
    }
}

/// The maximum of ρ over every valid concurrency point (the convex problem
/// behind Lemma 5, all its constraints): nested golden-section search of
/// the concave `max_t ρ*(s, t)` over the valid polygon, exact up to the
/// search's resolution. `None` when no valid point exists.
fn convex_optimum(lines: &[GrownEdge; 3], r: &[Real; 3], scale: Real) -> Option<Candidate> {
    let hs = domain(lines);
    let poly = polygon_from_halfplanes(&hs, 10.0 * scale);
    if poly.len() < 3 {
        return None;
    }
    let (smin, smax) = poly
        .iter()
        .fold((Real::INFINITY, Real::NEG_INFINITY), |(a, b), p| {
            (a.min(p.x), b.max(p.x))
        });
    let t_range = |s: Real| -> Option<(Real, Real)> {
        let (mut lo, mut hi) = (Real::NEG_INFINITY, Real::INFINITY);
        for h in &hs {
            let rest = h.offset - h.normal.x * s;
            if h.normal.y.abs() < 1e-15 {
                if rest > 1e-12 * scale {
                    return None;
                }
            } else if h.normal.y > 0.0 {
                lo = lo.max(rest / h.normal.y);
            } else {
                hi = hi.min(rest / h.normal.y);
            }
        }
        (lo <= hi).then_some((lo, hi))
    };
    let inner = |s: Real| -> (Real, Real) {
        match t_range(s) {
            Some((lo, hi)) => golden_max(lo, hi, 90, &mut |t| {
                max_radius_closed(lines, r, &Point2::new(s, t))
            }),
            None => (0.0, Real::NEG_INFINITY),
        }
    };
    let (s, rho) = golden_max(smin, smax, 90, &mut |s| inner(s).1);
    let t = inner(s).0;
    Some(Candidate {
        c: Point2::new(s, t),
        rho,
    })
}

/// One ordered pair `(i, j)` of the triple-contact system (6.2): robot i
/// at `A_i`, robots j and k on their edges, every distance of `q⁰` grown
/// by δ. Returns the smallest valid δ > 0.
fn triple_contact_pair(
    lines: &[GrownEdge; 3],
    q0: &[Point2; 3],
    i: usize,
    j: usize,
) -> Option<Real> {
    let k = 3 - i - j;
    let a = far_end(lines, i, j);
    let d = |x: usize, y: usize| (q0[x] - q0[y]).norm();
    let (dij, dik, djk) = (d(i, j), d(i, k), d(j, k));
    let scale = dij.max(dik).max(djk).max(1e-300);
    // Unknowns x = (δ, t_j, t_k) / scale, p_j = P_j + t_j e_j.
    let (lj, lk) = (&lines[j], &lines[k]);
    let pj0 = lj.point(lj.eta_min) - a;
    let pk0 = lk.point(lk.eta_min) - a;
    let (ej, ek) = (lj.direction, lk.direction);
    // Affine forms of the coordinates of p_j − A, p_k − A, p_j − p_k.
    let vx = |p0: Vector2, e: Vector2, var: usize| -> ([Real; 4], [Real; 4]) {
        let mut fx = [0.0, 0.0, 0.0, p0.x / scale];
        let mut fy = [0.0, 0.0, 0.0, p0.y / scale];
        fx[var] = e.x;
        fy[var] = e.y;
        (fx, fy)
    };
    let (jx, jy) = vx(pj0, ej, 1);
    let (kx, ky) = vx(pk0, ek, 2);
    let sub = |a: [Real; 4], b: [Real; 4]| -> [Real; 4] {
        [a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]
    };
    let (jkx, jky) = (sub(jx, kx), sub(jy, ky));
    let dist = |dd: Real| -> [Real; 4] { [1.0, 0.0, 0.0, dd / scale] };
    let eqs: [([Real; 4], [Real; 4], [Real; 4]); 3] = [
        (jx, jy, dist(dij)),
        (kx, ky, dist(dik)),
        (jkx, jky, dist(djk)),
    ];
    let polys: Vec<Polynomial> = eqs
        .iter()
        .map(|(x, y, w)| {
            let mut t = Vec::new();
            affine_product(x, x, 1.0, &mut t);
            affine_product(y, y, 1.0, &mut t);
            affine_product(w, w, -1.0, &mut t);
            poly(&t)
        })
        .collect();
    let sys = PolySystem::new(polys);
    let eval = |f: &[Real; 4], x: &Vector3| f[0] * x[0] + f[1] * x[1] + f[2] * x[2] + f[3];
    let fun = |x: &Vector3| -> (Vector3, Matrix3) {
        let mut v = Vector3::zeros();
        let mut jm = Matrix3::zeros();
        for (r, (fx, fy, w)) in eqs.iter().enumerate() {
            let (ex, ey, ew) = (eval(fx, x), eval(fy, x), eval(w, x));
            v[r] = ex * ex + ey * ey - ew * ew;
            for c in 0..3 {
                jm[(r, c)] = 2.0 * ex * fx[c] + 2.0 * ey * fy[c] - 2.0 * ew * w[c];
            }
        }
        (v, jm)
    };
    let len_j = (lj.eta_max - lj.eta_min) / scale;
    let len_k = (lk.eta_max - lk.eta_min) / scale;
    real_roots3(&sys, &fun, 1.0)
        .into_iter()
        .filter(|x| {
            let tol = 1e-12;
            x[0] > tol && x[1] >= -tol && x[1] <= len_j + tol && x[2] >= -tol && x[2] <= len_k + tol
        })
        .map(|x| x[0] * scale)
        .fold(None, |m: Option<Real>, d| Some(m.map_or(d, |m| m.min(d))))
}

/// The MICaDs of `edges` of `polygon` for robots of radius `robot_radius`
/// (thesis §6.2): the double-contact construction of Lemma 5, else the
/// triple-contact fallback (6.2).
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_robots::micad::{micad, MicadCase};
/// let tri = equilateral_triangle(125.0);
/// let m = micad(&tri, 31.0, [0, 1, 2]).unwrap();
/// assert_eq!(m.case, MicadCase::Double);
/// assert!(m.radius > 0.0);
/// // Each centre is its touching point moved out by the radius.
/// let out = -m.lines[0].normal;
/// assert!((m.centers[0] - (m.immobilizing[0] + out * m.radius)).norm() < 1e-9);
/// ```
pub fn micad(
    polygon: &ConvexPolygon,
    robot_radius: Real,
    edges: [usize; 3],
) -> Result<Micad, RobotsError> {
    // Validates the radius and the edges, and gives q⁰ for the fallback.
    let g = immobilizing_grasp(polygon, robot_radius, edges, Pose2::identity())?;
    let lines = g.lines;
    let caps = capture_distances(&lines);
    let weights = equilibrium_weights(&lines.map(|l| l.normal)).unwrap_or(g.weights);
    let scale = polygon.diameter().max(1e-300) + robot_radius;
    let tol = 1e-10 * scale;
    let best = double_contact(&lines, &caps.r, scale)
        .into_iter()
        .filter(|c| validity(&lines, &caps.r, c) > tol)
        .max_by(|a, b| a.rho.total_cmp(&b.rho));
    let out = |c: Point2, rho: Real, case: MicadCase, lemma5_root: bool| {
        let immobilizing = lines.map(|l| foot(&l, &c).0);
        let centers = [0, 1, 2].map(|i| immobilizing[i] - lines[i].normal * rho);
        Micad {
            polygon: polygon.clone(),
            robot_radius,
            edges,
            lines,
            radius: rho,
            case,
            immobilizing,
            centers,
            concurrency: c,
            weights,
            capture_distances: caps.r,
            lemma5_root,
        }
    };
    if let Some(c) = best {
        if kkt(&lines, &caps.r, &c) {
            return Ok(out(c.c, c.rho, MicadCase::Double, true));
        }
    }
    // No valid root, or one that is not the maximum: the convex problem
    // directly (its optimum has an edge-end or inner-side constraint
    // active, which Lemma 5 overlooks).
    if let Some(c) = convex_optimum(&lines, &caps.r, scale).filter(|c| c.rho > tol) {
        let better = best.is_none_or(|b| c.rho > b.rho);
        let c = if better { c } else { best.unwrap_or(c) };
        return Ok(out(c.c, c.rho, MicadCase::Double, false));
    }
    let q0 = g.contacts;
    let mut delta: Option<Real> = None;
    for i in 0..3 {
        for j in 0..3 {
            if i != j {
                if let Some(d) = triple_contact_pair(&lines, &q0, i, j) {
                    delta = Some(delta.map_or(d, |m: Real| m.min(d)));
                }
            }
        }
    }
    let delta = delta.filter(|d| *d > tol).ok_or_else(|| RobotsError::NotImmobilizable {
        edges,
        reason: "neither the double-contact system (Lemma 5) nor the triple-contact system (6.2) has a valid solution".into(),
    })?;
    Ok(out(g.concurrency, delta / 4.0, MicadCase::Triple, false))
}

/// The MICaDs of one edge triple, or why there are none.
#[derive(Clone, Debug, PartialEq)]
pub struct TripleResult {
    /// The edges (increasing).
    pub edges: [usize; 3],
    /// The MICaDs, or the reason the triple has none.
    pub micad: Result<Micad, String>,
}

/// Every edge triple `a < b < c` of `polygon`, best radius first (beyond the
/// thesis, which used three given edges): triples without MICaDs last.
pub fn all_micads(polygon: &ConvexPolygon, robot_radius: Real) -> Vec<TripleResult> {
    let n = polygon.len();
    let mut out = Vec::new();
    for a in 0..n {
        for b in (a + 1)..n {
            for c in (b + 1)..n {
                out.push(TripleResult {
                    edges: [a, b, c],
                    micad: micad(polygon, robot_radius, [a, b, c]).map_err(|e| e.to_string()),
                });
            }
        }
    }
    let key = |t: &TripleResult| t.micad.as_ref().map_or(-1.0, |m| m.radius);
    out.sort_by(|x, y| key(y).total_cmp(&key(x)).then(x.edges.cmp(&y.edges)));
    out
}

/// The triple with the largest radius, `None` when no triple has MICaDs.
pub fn best_micad(polygon: &ConvexPolygon, robot_radius: Real) -> Option<Micad> {
    all_micads(polygon, robot_radius)
        .into_iter()
        .find_map(|t| t.micad.ok())
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::shapes::{equilateral_triangle, irregular_pentagon};

    #[test]
    fn equilateral_triangle_is_symmetric() {
        let tri = equilateral_triangle(125.0);
        let m = micad(&tri, 31.0, [0, 1, 2]).unwrap();
        assert!(m.concurrency.coords.norm() < 1e-7, "{:?}", m.concurrency);
        let r = m.capture_distances;
        assert!((r[0] - r[1]).abs() < 1e-9 && (r[1] - r[2]).abs() < 1e-9);
        // All three pairs tight.
        for (k, &(i, j)) in PAIRS.iter().enumerate() {
            let d = (m.centers[i] - m.centers[j]).norm() + 2.0 * m.radius;
            assert!((d - r[k]).abs() < 1e-7, "{d} vs {}", r[k]);
        }
        assert!(m.lemma5_root);
    }

    #[test]
    fn pentagon_triples_are_sorted() {
        let p = irregular_pentagon(100.0);
        let all = all_micads(&p, 5.0);
        assert_eq!(all.len(), 10);
        let radii: Vec<Real> = all
            .iter()
            .map(|t| t.micad.as_ref().map_or(-1.0, |m| m.radius))
            .collect();
        assert!(radii.windows(2).all(|w| w[0] >= w[1]));
        assert!(radii[0] > 0.0);
    }
}
