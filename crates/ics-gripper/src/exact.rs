//! Inescapable regions from the part's full geometry (issue 14): every
//! face, edge and vertex against every pin tip, and the pin shafts.
//!
//! **The obstacles.** A pin is a vertical capsule: a sphere of radius `r`
//! (the tip) and a cylinder of the same radius above it up to the top plate
//! (the shaft). It meets the part `P` exactly when the vertical ray up from
//! the tip centre meets `P ⊕ B_r`, i.e. when the tip centre is in the
//! downward extrusion of `P ⊕ B_r`. At tip height `z` (above the bottom
//! plate) that is a horizontal convex set, the **shadow**
//! `S(z) = proj{x ∈ P ⊕ B_r : x_w ≥ z}` (in the object frame `(u, v)` of the
//! bottom face). The object at `(x, y, θ)` puts pin `i` at
//! `p_i = R(θ)ᵀ(q_i − t)`, and pin `i` blocks it when `p_i ∈ int S(z_i)`,
//! `z_i = δ − h_i`. So the configuration space is that of three points
//! against three convex sets that translate rigidly together.
//!
//! **Certified approximation.** `P ⊕ B_r` is replaced by the polytope
//! `G = conv{v + r u}` over the part's vertices `v` and a set of unit
//! directions `u` in `v`'s normal cone (the face normals, subdivided arcs
//! along every edge, and a Fibonacci sphere). `G ⊆ P ⊕ B_r`, so its
//! shadows are inside the true ones: *every inescapability claim made with
//! `G` holds for the real part* (its free space is larger than the real
//! one). Since the face normals are among the `u`, `G`'s faces include the
//! faces of `P` pushed out by `r`: the walls of the thesis model are exact.
//!
//! **Topology at fixed θ** (nerve theorem, Alexander duality). In the
//! plane of `a = p_1`, the obstacles are the translates `K_i = S_i − w_i(θ)`,
//! `w_i = R(θ)ᵀ(q_i − q_1)`. If the interiors pairwise meet and have no
//! common point, the free set has exactly one bounded component (the
//! *hole*), and a free point is in it exactly when the triangle of three
//! points `x_ij ∈ int K_i ∩ int K_j` winds around it. If the interiors have
//! a common point `x*`, their union is star-shaped about `x*` and the free
//! set is connected and unbounded: no hole.
//!
//! **Certificate C1 (bounded at δ).** Angles `θ⁻ < θ₀ < θ⁺` with
//! (i) every pair of interiors meeting for all θ in `[θ⁻, θ⁺]`, checked in
//! closed form (`w_j − w_i` runs on a circle, which must stay inside the
//! Minkowski sum `S_j ⊕ (−S_i)`: one sinusoid inequality per edge), and
//! (ii) a common interior point at `θ⁻` and at `θ⁺` (a witness point,
//! checked against every edge). On the strip `[θ⁻, θ⁺]` the winding number
//! of a continuously chosen witness triangle is locally constant on the
//! free set, hence so is "being in the hole"; it is zero at `θ±`. So the
//! component of the grasp never reaches `θ±` and stays inside the witness
//! triangles: it is bounded. C1 at δ implies C1 at every δ' < δ with the
//! same angles (the obstacles only grow as the jaws close).
//!
//! **Certificate C2 (closing lands on the grasp).** At δ₀, for every
//! `θ ≠ θ₀` in `[θ⁻, θ⁺]`, the three obstacles share an interior point:
//! the inverted triangle of the three contact lines (`E(δ₀, θ) < 0`) lies in
//! all three shadows — each vertex against each shadow edge is a sinusoid
//! inequality in θ, checked in closed form on the interval. Then while the
//! jaws close from δ to δ₀ the part stays in the strip and in a hole (C1 at
//! every opening), and at δ₀ the only such configuration is the grasp.
//!
//! **The exact opening** is the largest δ (by bisection above the thesis's
//! δ*) with both certificates; `V(δ)` — the thesis's triangle stack at that
//! opening — is free, connected and contains the grasp, so it lies in the
//! grasp's bounded component: the graph uses it as the region. When the
//! certificates fail the thesis's δ* (itself sound) is kept.

use crate::frame::Quadruple;
use crate::ics::GraspIcs;
use crate::params::GripperParams;
use ics_core::geometry::{convex_hull2, convex_hull3, ConvexPolyhedron};
use ics_core::math::{wrap_angle, Point2, Point3, Real, Vector2, Vector3};
use ics_core::Tolerances;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Which model of the part the ICS regions use.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "snake_case")]
pub enum IcsModel {
    /// The thesis's model (§4.4.1): only the three designated faces count.
    Thesis,
    /// The full geometry: every face, edge and vertex and the pin shafts
    /// (certified, this module).
    #[default]
    Exact,
}

impl IcsModel {
    /// Both models.
    pub const ALL: [IcsModel; 2] = [IcsModel::Thesis, IcsModel::Exact];
    /// The name used on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            IcsModel::Thesis => "thesis",
            IcsModel::Exact => "exact",
        }
    }
}

impl std::fmt::Display for IcsModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for IcsModel {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "thesis" => Ok(IcsModel::Thesis),
            "exact" => Ok(IcsModel::Exact),
            _ => Err(format!(
                "unknown ICS model '{s}' (expected thesis or exact)"
            )),
        }
    }
}

/// The grown part `G ⊆ P ⊕ B_r` in the object frame of one bottom face.
#[derive(Clone, Debug)]
pub struct GrownPart {
    /// Vertices `(u, v, w)`.
    pub vertices: Vec<Point3>,
    /// Edges (vertex index pairs).
    pub edges: Vec<(usize, usize)>,
    /// Largest distance of a point of `P ⊕ B_r` outside `G` (an upper
    /// bound from the direction sampling: `r (1 − cos(γ/2))`, γ the largest
    /// angular gap).
    pub gap: Real,
}

/// Directions sampled on each vertex's normal cone; `spacing` radians.
fn ball_directions(part: &ConvexPolyhedron, spacing: Real) -> Vec<Vec<Vector3>> {
    let nv = part.vertices().len();
    let mut per: Vec<Vec<Vector3>> = vec![Vec::new(); nv];
    // Outward face normals at each face's vertices.
    for f in 0..part.face_count() {
        let n = -part.normal(f);
        for &v in part.face(f) {
            per[v].push(n);
        }
    }
    // Arcs between the two faces of each edge.
    for ((a, b), (fa, fb)) in part.edges() {
        let (n1, n2) = (-part.normal(fa), -part.normal(fb));
        let ang = n1.dot(&n2).clamp(-1.0, 1.0).acos();
        let k = (ang / spacing).ceil().max(1.0) as usize;
        for s in 1..k {
            let t = s as Real / k as Real;
            // Spherical interpolation.
            let so = ang.sin();
            let u = if so > 1e-12 {
                (n1 * ((1.0 - t) * ang).sin() + n2 * (t * ang).sin()) / so
            } else {
                n1
            };
            let u = u.normalize();
            per[a].push(u);
            per[b].push(u);
        }
    }
    // A Fibonacci sphere, each direction kept at the vertices it supports.
    let m = ((4.0 * PI) / (spacing * spacing)).ceil() as usize;
    let golden = PI * (3.0 - 5f64.sqrt());
    for i in 0..m {
        let z = 1.0 - 2.0 * (i as Real + 0.5) / m as Real;
        let rr = (1.0 - z * z).max(0.0).sqrt();
        let ph = golden * i as Real;
        let u = Vector3::new(rr * ph.cos(), rr * ph.sin(), z);
        let best = part
            .vertices()
            .iter()
            .map(|p| p.coords.dot(&u))
            .fold(Real::NEG_INFINITY, Real::max);
        for (vi, p) in part.vertices().iter().enumerate() {
            if p.coords.dot(&u) >= best - 1e-12 {
                per[vi].push(u);
            }
        }
    }
    per
}

impl GrownPart {
    /// `G` for `part` grown by `radius`, in part coordinates. `spacing` is
    /// the angular spacing of the sampled directions (radians).
    pub fn new(part: &ConvexPolyhedron, radius: Real, spacing: Real) -> Option<Self> {
        if radius <= 0.0 {
            let edges = part.edges().into_iter().map(|(e, _)| e).collect();
            return Some(GrownPart {
                vertices: part.vertices().to_vec(),
                edges,
                gap: 0.0,
            });
        }
        let dirs = ball_directions(part, spacing);
        let mut pts = Vec::new();
        for (vi, ds) in dirs.iter().enumerate() {
            let v = part.vertex(vi);
            for u in ds {
                pts.push(v + u * radius);
            }
        }
        let hull = convex_hull3(&pts, &Tolerances::default()).ok()?;
        let edges = hull.edges().into_iter().map(|(e, _)| e).collect();
        // Spacing of the Fibonacci sphere ≈ `spacing`; arcs are finer.
        let gap = radius * (1.0 - (0.75 * spacing).cos());
        Some(GrownPart {
            vertices: hull.vertices().to_vec(),
            edges,
            gap,
        })
    }

    /// The same polytope in the object frame of a bottom face.
    pub fn in_frame(&self, rotation: &ics_core::math::Matrix3, origin: &Point3) -> Self {
        GrownPart {
            vertices: self
                .vertices
                .iter()
                .map(|p| Point3::from(rotation * (p - origin)))
                .collect(),
            edges: self.edges.clone(),
            gap: self.gap,
        }
    }

    /// The shadow `S(z)`: the projection of the part of `G` at heights
    /// `w ≥ z`, counter-clockwise (empty when `z` is above `G`).
    pub fn shadow(&self, z: Real) -> Vec<Point2> {
        let mut pts: Vec<Point2> = Vec::new();
        for p in &self.vertices {
            if p.z >= z {
                pts.push(Point2::new(p.x, p.y));
            }
        }
        if pts.is_empty() {
            return pts;
        }
        for &(a, b) in &self.edges {
            let (pa, pb) = (self.vertices[a], self.vertices[b]);
            if (pa.z - z) * (pb.z - z) < 0.0 {
                let t = (z - pa.z) / (pb.z - pa.z);
                pts.push(Point2::new(
                    pa.x + t * (pb.x - pa.x),
                    pa.y + t * (pb.y - pa.y),
                ));
            }
        }
        convex_hull2(&pts, 1e-12)
    }
}

/// Shadows of one bottom face at tip heights rounded *up* to a grid:
/// `S(z') ⊆ S(z)` for `z' ≥ z`, so a certificate with the rounded shadows
/// holds for the true ones. Computed on first use.
#[derive(Debug)]
pub struct ShadowCache {
    /// The grown part in the face's object frame.
    pub grown: GrownPart,
    /// Grid step of the tip heights.
    pub step: Real,
    levels: Vec<std::sync::OnceLock<std::sync::Arc<Poly>>>,
}

impl ShadowCache {
    fn new(grown: GrownPart, step: Real) -> Self {
        let top = grown.vertices.iter().map(|p| p.z).fold(0.0, Real::max);
        let n = (top / step).ceil() as usize + 2;
        ShadowCache {
            grown,
            step,
            levels: (0..n).map(|_| std::sync::OnceLock::new()).collect(),
        }
    }
    /// The shadow at the grid level at or above `z` (`None` when empty or
    /// degenerate).
    fn get(&self, z: Real) -> Option<std::sync::Arc<Poly>> {
        let k = (z.max(0.0) / self.step).ceil() as usize;
        let cell = self.levels.get(k)?;
        let p = cell.get_or_init(|| {
            std::sync::Arc::new(Poly::new(self.grown.shadow(k as Real * self.step)))
        });
        (p.v.len() >= 3).then(|| p.clone())
    }
}

/// The grown part for every bottom face of a part.
#[derive(Debug)]
pub struct ExactModel {
    /// Per face (indexed by face): the grown part and its shadows.
    pub frames: Vec<ShadowCache>,
    /// Half-size of the window around each contact to which the shadows
    /// are clipped ([`WINDOW`] × the larger of the pitch and a quarter of
    /// the part's diameter).
    pub window: Real,
}

/// Relative half-size of the windows around the contacts.
pub const WINDOW: Real = 1.25;

/// Grid step of the cached shadows' tip heights, relative to the part's
/// size.
pub const SHADOW_STEP: Real = 1e-3;

/// Default angular spacing of the ball's directions (radians): 15°, which
/// keeps `G` within `r (1 − cos 11.25°) ≈ 0.019 r` of `P ⊕ B_r`.
pub const DIRECTION_SPACING: Real = 15.0 * PI / 180.0;

impl ExactModel {
    /// The model of `part` for the gripper `params`.
    pub fn new(part: &ConvexPolyhedron, params: &GripperParams) -> Option<Self> {
        let g = GrownPart::new(part, params.pin_radius, DIRECTION_SPACING)?;
        let step = SHADOW_STEP * part.diameter().max(params.pitch);
        let frames = (0..part.face_count())
            .map(|f| {
                let fr = crate::frame::BottomFrame::new(part, f);
                ShadowCache::new(g.in_frame(&fr.rotation, &fr.origin), step)
            })
            .collect();
        let window = WINDOW * params.pitch.max(0.25 * part.diameter());
        Some(ExactModel { frames, window })
    }
}

/// The result of the exact analysis of one grasp.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct ExactOpening {
    /// The thesis model's δ*.
    pub thesis: Real,
    /// The certified opening (C1 and C2), at least `thesis`.
    pub certified: Real,
    /// The largest opening found with C1 alone (the free component is
    /// bounded there; an estimate of the true escape opening from above
    /// the certified one).
    pub bounded: Real,
    /// The strip `[θ⁻, θ⁺]` of the certificate at `certified` (absolute
    /// angles), when the certified opening exceeds the thesis's.
    pub strip: Option<(Real, Real)>,
}

/// One grasp's pins, for the exact analysis.
struct Pins<'a> {
    grown: &'a ShadowCache,
    ics: &'a GraspIcs,
    /// Pin positions (world, prototype placement).
    q: [Vector2; 3],
    /// Tip offsets: the tip of pin `i` is at `δ − h_i`.
    h: [Real; 3],
    theta0: Real,
    tol: Real,
    /// Windows `[min, max]` around each pin's contact point (object frame):
    /// the shadows are clipped to them, which only shrinks the obstacles.
    window: [(Point2, Point2); 3],
}

/// A convex counter-clockwise polygon with its outward edge normals and
/// offsets (`n · p ≤ o` inside).
#[derive(Debug)]
pub struct Poly {
    v: Vec<Point2>,
    e: Vec<(Vector2, Real)>,
}

impl Poly {
    fn new(v: Vec<Point2>) -> Self {
        let n = v.len();
        let e = (0..n)
            .filter_map(|k| {
                let d = v[(k + 1) % n] - v[k];
                let len = d.norm();
                (len > 0.0).then(|| {
                    let nrm = Vector2::new(d.y, -d.x) / len;
                    (nrm, nrm.dot(&v[k].coords))
                })
            })
            .collect();
        Poly { v, e }
    }
    /// Whether `p + s` is strictly inside (by more than `tol`).
    fn strictly_contains(&self, p: &Vector2, tol: Real) -> bool {
        self.e.iter().all(|(n, o)| n.dot(p) < o - tol)
    }
}

/// Clip a convex polygon by `n · p ≤ o` into `out`.
fn clip_into(poly: &[Point2], n: &Vector2, o: Real, out: &mut Vec<Point2>) {
    out.clear();
    let m = poly.len();
    for i in 0..m {
        let a = poly[i];
        let b = poly[(i + 1) % m];
        let da = o - n.dot(&a.coords);
        let db = o - n.dot(&b.coords);
        if da >= 0.0 {
            out.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            let t = da / (da - db);
            out.push(a + (b - a) * t);
        }
    }
}

/// Minkowski sum of two convex counter-clockwise polygons.
fn minkowski(a: &[Point2], b: &[Point2]) -> Vec<Point2> {
    let start = |p: &[Point2]| {
        (0..p.len())
            .min_by(|&i, &j| p[i].y.total_cmp(&p[j].y).then(p[i].x.total_cmp(&p[j].x)))
            .expect("non-empty")
    };
    let (ia, ib) = (start(a), start(b));
    let (na, nb) = (a.len(), b.len());
    let mut out = Vec::with_capacity(na + nb);
    let (mut i, mut j) = (0, 0);
    let edge = |p: &[Point2], s: usize, k: usize| {
        let n = p.len();
        p[(s + k + 1) % n] - p[(s + k) % n]
    };
    while i < na || j < nb {
        out.push(Point2::from(
            a[(ia + i) % na].coords + b[(ib + j) % nb].coords,
        ));
        if i >= na {
            j += 1;
            continue;
        }
        if j >= nb {
            i += 1;
            continue;
        }
        let (ea, eb) = (edge(a, ia, i), edge(b, ib, j));
        let c = ea.x * eb.y - ea.y * eb.x;
        if c > 0.0 {
            i += 1;
        } else if c < 0.0 {
            j += 1;
        } else {
            i += 1;
            j += 1;
        }
    }
    // Drop repeated and collinear vertices (the merge is already convex).
    let mut clean: Vec<Point2> = Vec::with_capacity(out.len());
    for p in out {
        if clean.last().is_some_and(|l| (p - l).norm() <= 1e-13) {
            continue;
        }
        while clean.len() >= 2 {
            let (a, b) = (clean[clean.len() - 2], clean[clean.len() - 1]);
            let (u, v) = (b - a, p - b);
            if (u.x * v.y - u.y * v.x).abs() <= 1e-14 * (u.norm() * v.norm()).max(1e-300)
                && u.dot(&v) > 0.0
            {
                clean.pop();
            } else {
                break;
            }
        }
        clean.push(p);
    }
    if clean.len() > 1 && (clean[0] - clean[clean.len() - 1]).norm() <= 1e-13 {
        clean.pop();
    }
    clean
}

/// Forward and backward angular clearances from θ₀ before the circle
/// point `ρ (cos(φ − θ), sin(φ − θ))` leaves the interior of the convex
/// polygon `m` (`(0, 0)` when θ₀ itself is not inside; `(2π, 2π)` when it
/// never leaves).
fn circle_clearance(m: &Poly, rho: Real, phi: Real, theta0: Real, tol: Real) -> (Real, Real) {
    let (mut fwd, mut back) = (2.0 * PI, 2.0 * PI);
    for (nrm, off) in &m.e {
        let b = off - tol;
        let ratio = b / rho;
        if ratio >= 1.0 {
            continue;
        }
        if ratio <= -1.0 {
            return (0.0, 0.0);
        }
        let kappa = ratio.acos();
        let psi = nrm.y.atan2(nrm.x);
        // Violated for |wrap(φ − θ − ψ)| ≤ κ, i.e. θ within κ of φ − ψ.
        let c = phi - psi;
        let d = wrap_angle(theta0 - c); // θ₀ − centre
        if d.abs() <= kappa {
            return (0.0, 0.0);
        }
        // Forward: next θ > θ₀ with θ − c ≡ −κ; backward: θ − c ≡ κ.
        fwd = fwd.min((-kappa - d).rem_euclid(2.0 * PI));
        back = back.min((d - kappa).rem_euclid(2.0 * PI));
    }
    (fwd, back)
}

/// `max g0 + gc cos θ + gs sin θ` over an interval shorter than π given by
/// the cosines and sines of its ends.
fn max_sinusoid(g0: Real, gc: Real, gs: Real, lo: (Real, Real), hi: (Real, Real)) -> Real {
    let f = |(c, s): (Real, Real)| g0 + gc * c + gs * s;
    let d = |(c, s): (Real, Real)| -gc * s + gs * c;
    let m = f(lo).max(f(hi));
    if d(lo) > 0.0 && d(hi) < 0.0 {
        m.max(g0 + gc.hypot(gs))
    } else {
        m
    }
}

/// C2's data at δ₀: the shadows and, for each vertex `k` of the inverted
/// contact triangle and pin `i`, `p_i(v_k(θ)) = A + B cos θ + C sin θ`.
struct Closing {
    shadows: [std::sync::Arc<Poly>; 3],
    coef: [[[Vector2; 3]; 3]; 3],
    /// `w_2`, `w_3` at θ = 0 (they rotate with −θ).
    arms: [Vector2; 2],
    /// Lipschitz constant of the obstacles' motion in θ: the largest
    /// distance of pins 2 and 3 from pin 1.
    lipschitz: Real,
    theta0: Real,
}

/// Barycentric weights of the interior points C2 tries.
const WEIGHTS: [[Real; 3]; 13] = [
    [1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0],
    [0.5, 0.25, 0.25],
    [0.25, 0.5, 0.25],
    [0.25, 0.25, 0.5],
    [0.7, 0.15, 0.15],
    [0.15, 0.7, 0.15],
    [0.15, 0.15, 0.7],
    [0.45, 0.45, 0.1],
    [0.45, 0.1, 0.45],
    [0.1, 0.45, 0.45],
    [0.9, 0.05, 0.05],
    [0.05, 0.9, 0.05],
    [0.05, 0.05, 0.9],
];

impl Closing {
    fn new(p: &Pins) -> Option<Self> {
        let ics = p.ics;
        // Exact shadows: at δ₀ the contacts lie on the shadows' edges, so
        // rounded heights would not do.
        let mk = |i: usize| {
            let v = p.grown.grown.shadow(ics.delta0 - p.h[i]);
            (v.len() >= 3).then(|| std::sync::Arc::new(Poly::new(v)))
        };
        let shadows = [mk(0)?, mk(1)?, mk(2)?];
        // p_i(v_k(θ)) is affine in (1, cos θ, sin θ): fit on three angles.
        let sample = |theta: Real| -> [[Vector2; 3]; 3] {
            let v = ics.vertices(ics.delta0, theta);
            let mut out = [[Vector2::zeros(); 3]; 3];
            for (k, vk) in v.iter().enumerate() {
                for i in 0..3 {
                    out[k][i] = ics.pin_in_object(i, vk.x, vk.y, theta).coords;
                }
            }
            out
        };
        let sm = [sample(0.0), sample(PI / 2.0), sample(PI)];
        let mut coef = [[[Vector2::zeros(); 3]; 3]; 3];
        for k in 0..3 {
            for i in 0..3 {
                let (f0, f1, f2) = (sm[0][k][i], sm[1][k][i], sm[2][k][i]);
                let a = (f0 + f2) * 0.5;
                coef[k][i] = [a, (f0 - f2) * 0.5, f1 - a];
            }
        }
        let arms = [p.q[1] - p.q[0], p.q[2] - p.q[0]];
        let lipschitz = arms[0].norm().max(arms[1].norm());
        Some(Closing {
            shadows,
            coef,
            arms,
            lipschitz,
            theta0: p.theta0,
        })
    }

    /// A common interior point at θ with its margin (the smallest distance
    /// to an edge line of the translated shadows), from the clipped
    /// intersection's centroid.
    fn depth_at(&self, theta: Real, buf: &mut [Vec<Point2>; 2]) -> Real {
        let (sn, cs) = theta.sin_cos();
        let rot = |d: &Vector2| Vector2::new(cs * d.x + sn * d.y, -sn * d.x + cs * d.y);
        let w = [Vector2::zeros(), rot(&self.arms[0]), rot(&self.arms[1])];
        let [b0, b1] = buf;
        b0.clear();
        b0.extend_from_slice(&self.shadows[0].v);
        for i in 1..3 {
            for (n, o) in &self.shadows[i].e {
                clip_into(b0, n, o - n.dot(&w[i]), b1);
                std::mem::swap(b0, b1);
                if b0.len() < 3 {
                    return Real::NEG_INFINITY;
                }
            }
        }
        let c = b0.iter().fold(Vector2::zeros(), |a, x| a + x.coords) / b0.len() as Real;
        (0..3)
            .flat_map(|i| {
                self.shadows[i]
                    .e
                    .iter()
                    .map(move |(n, o)| o - n.dot(&(c + w[i])))
            })
            .fold(Real::INFINITY, Real::min)
    }

    /// Whether the interior point with barycentric weights `w` of the
    /// inverted triangle lies in all three shadows for θ in `[lo, hi]`.
    fn works(&self, w: &[Real; 3], cl: (Real, Real), ch: (Real, Real), tol: Real) -> bool {
        (0..3).all(|i| {
            let mut a = [Vector2::zeros(); 3];
            for k in 0..3 {
                for j in 0..3 {
                    a[j] += self.coef[k][i][j] * w[k];
                }
            }
            self.shadows[i].e.iter().all(|(n, o)| {
                max_sinusoid(n.dot(&a[0]) - o, n.dot(&a[1]), n.dot(&a[2]), cl, ch) <= tol
            })
        })
    }

    /// C2 on `[lo, hi]` (which contains no full half-turn), bisected up to
    /// `depth` times: by a point of the inverted contact triangle (closed
    /// form, also at θ₀), or, away from θ₀, by a common point at the middle
    /// whose margin `ρ` exceeds the obstacles' motion `L |θ − θ_m|` over the
    /// piece.
    fn covers(
        &self,
        lo: Real,
        hi: Real,
        depth: usize,
        tol: Real,
        buf: &mut [Vec<Point2>; 2],
    ) -> bool {
        // The closed form on the coarser pieces (it does not gain from
        // finer ones), the margin test on all.
        if depth >= 5 && hi - lo < PI {
            let (cl, ch) = ((lo.cos(), lo.sin()), (hi.cos(), hi.sin()));
            if WEIGHTS.iter().any(|w| self.works(w, cl, ch, tol)) {
                return true;
            }
        }
        let away = lo > self.theta0 || hi < self.theta0;
        if away && hi - lo < PI {
            let mid = 0.5 * (lo + hi);
            if self.depth_at(mid, buf) - tol > self.lipschitz * 0.5 * (hi - lo) {
                return true;
            }
        }
        if depth == 0 {
            return false;
        }
        let mid = 0.5 * (lo + hi);
        self.covers(lo, mid, depth - 1, tol, buf) && self.covers(mid, hi, depth - 1, tol, buf)
    }
}

impl Pins<'_> {
    fn w(&self, i: usize, theta: Real) -> Vector2 {
        let d = self.q[i] - self.q[0];
        let (s, c) = theta.sin_cos();
        Vector2::new(c * d.x + s * d.y, -s * d.x + c * d.y)
    }

    fn shadows(&self, delta: Real) -> Option<[std::sync::Arc<Poly>; 3]> {
        let mk = |i: usize| -> Option<std::sync::Arc<Poly>> {
            let full = self.grown.get(delta - self.h[i])?;
            let (lo, hi) = self.window[i];
            if full
                .v
                .iter()
                .all(|p| p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y)
            {
                return Some(full);
            }
            let mut a = full.v.clone();
            let mut b = Vec::with_capacity(a.len() + 4);
            for (n, o) in [
                (Vector2::new(1.0, 0.0), hi.x),
                (Vector2::new(-1.0, 0.0), -lo.x),
                (Vector2::new(0.0, 1.0), hi.y),
                (Vector2::new(0.0, -1.0), -lo.y),
            ] {
                clip_into(&a, &n, o, &mut b);
                std::mem::swap(&mut a, &mut b);
                if a.len() < 3 {
                    return None;
                }
            }
            Some(std::sync::Arc::new(Poly::new(a)))
        };
        Some([mk(0)?, mk(1)?, mk(2)?])
    }

    /// A common interior point of the three obstacles at θ (in the plane of
    /// `a = p_1`) among points of the inverted contact triangle (cheap), or
    /// (`clip`) from the clipped intersection. Checked strictly against
    /// every edge.
    fn common_point(
        &self,
        s: &[std::sync::Arc<Poly>; 3],
        delta: Real,
        theta: Real,
        clip: bool,
        buf: &mut [Vec<Point2>; 2],
    ) -> bool {
        let tol = self.tol;
        let w = [Vector2::zeros(), self.w(1, theta), self.w(2, theta)];
        let inside = |a: &Vector2| (0..3).all(|i| s[i].strictly_contains(&(a + w[i]), tol));
        if !clip {
            if self.ics.sinusoid.eval(delta, theta) >= 0.0 {
                return false;
            }
            let v = self.ics.vertices(delta, theta);
            return WEIGHTS[..4].iter().any(|wt| {
                let x = v[0].coords * wt[0] + v[1].coords * wt[1] + v[2].coords * wt[2];
                inside(&self.ics.pin_in_object(0, x.x, x.y, theta).coords)
            });
        }
        let [b0, b1] = buf;
        b0.clear();
        b0.extend_from_slice(&s[0].v);
        for i in 1..3 {
            for (n, o) in &s[i].e {
                clip_into(b0, n, o - n.dot(&w[i]), b1);
                std::mem::swap(b0, b1);
                if b0.len() < 3 {
                    return false;
                }
            }
        }
        let c = b0.iter().fold(Vector2::zeros(), |a, x| a + x.coords) / b0.len() as Real;
        inside(&c)
    }

    /// C1 at δ: the strip `[θ⁻, θ⁺]`, or `None`. The strip ends are the
    /// first closings found among candidates near the thesis's closing
    /// angles (`hint`, the half-width of the thesis orientation range).
    fn certify(
        &self,
        delta: Real,
        hint: Option<Real>,
        warm: Option<(Real, Real)>,
        buf: &mut [Vec<Point2>; 2],
    ) -> Option<(Real, Real)> {
        let s = self.shadows(delta)?;
        let (mut fwd, mut back) = (2.0 * PI, 2.0 * PI);
        for (i, j) in [(0, 1), (0, 2), (1, 2)] {
            let neg: Vec<Point2> = s[i].v.iter().map(|p| Point2::from(-p.coords)).collect();
            let m = minkowski(&s[j].v, &neg);
            if m.len() < 3 {
                return None;
            }
            let u = self.q[j] - self.q[i];
            let (f, b) = circle_clearance(
                &Poly::new(m),
                u.norm(),
                u.y.atan2(u.x),
                self.theta0,
                self.tol,
            );
            fwd = fwd.min(f);
            back = back.min(b);
            if fwd <= 0.0 || back <= 0.0 {
                return None;
            }
        }
        // When the pairs overlap at every orientation the hole never opens;
        // the strip still ends at the nearest closings found (so that C2 is
        // checked on as little as possible), at most half a turn away.
        let never_opens = fwd + back >= 2.0 * PI - 1e-9;
        if never_opens {
            fwd = PI;
            back = PI;
        }
        let mut side = |room: Real, sign: Real, warm: Option<Real>| -> Option<Real> {
            let at = |c: Real| self.theta0 + sign * c;
            // The previous certificate's closing angle first.
            if let Some(c) = warm.filter(|&c| c > 0.0 && c < room) {
                if self.common_point(&s, delta, at(c), false, buf)
                    || self.common_point(&s, delta, at(c), true, buf)
                {
                    return Some(c);
                }
            }
            // Cheap witnesses (points of the inverted contact triangle) on
            // candidates from the thesis's closing angle outwards.
            let start = hint.filter(|&hw| hw < room).unwrap_or(0.0);
            let cheap = [0.0, 1e-4, 1e-2, 0.05, 0.15, 0.3, 0.5, 0.7, 0.9];
            if let Some(c) = cheap
                .iter()
                .map(|f| start + f * (room - start))
                .filter(|&c| c > 0.0 && c < room)
                .find(|&c| self.common_point(&s, delta, at(c), false, buf))
            {
                return Some(c);
            }
            // Clipped intersections: from the middle outwards, then a short
            // bisection towards the nearest closing.
            let order = [0.5, 0.2, 0.8];
            let mut found = None;
            for f in order {
                let c = start + f * (room - start);
                if c > 0.0 && c < room && self.common_point(&s, delta, at(c), true, buf) {
                    found = Some((c, f));
                    break;
                }
            }
            let (mut hi, f) = found?;
            let mut lo = start
                + order
                    .iter()
                    .copied()
                    .filter(|&g| g < f)
                    .fold(0.0, Real::max)
                    * (room - start);
            for _ in 0..2 {
                let mid = 0.5 * (lo + hi);
                if self.common_point(&s, delta, at(mid), true, buf) {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            Some(hi)
        };
        let (wp, wm) = match warm {
            Some((a, b)) => (Some(b - self.theta0), Some(self.theta0 - a)),
            None => (None, None),
        };
        match (side(fwd, 1.0, wp), side(back, -1.0, wm)) {
            (Some(plus), Some(minus)) => Some((self.theta0 - minus, self.theta0 + plus)),
            _ if never_opens => Some((self.theta0 - PI, self.theta0 + PI)),
            _ => None,
        }
    }
}

impl ExactModel {
    /// The exact opening of the grasp with pins at `pos` (world, pin 1 at
    /// the origin), tip offsets `h` and thesis region `ics` on quadruple `q`.
    pub fn opening(
        &self,
        q: &Quadruple,
        pos: &[[Real; 2]; 3],
        h: &[Real; 3],
        ics: &GraspIcs,
    ) -> ExactOpening {
        self.opening_with(q, pos, h, ics, 7)
    }

    /// [`Self::opening`] with `steps` bisection steps after the
    /// exponential search (the result is certified either way; more steps
    /// find a larger opening).
    pub fn opening_with(
        &self,
        q: &Quadruple,
        pos: &[[Real; 2]; 3],
        h: &[Real; 3],
        ics: &GraspIcs,
        steps: usize,
    ) -> ExactOpening {
        self.search(q, pos, h, ics, steps, true)
    }

    /// Only the certified opening of [`Self::opening_with`] (the same
    /// value): the search for the C1-only estimate `bounded` is skipped,
    /// which is what the ICSU height samples need (§4.5).
    pub fn certified_opening(
        &self,
        q: &Quadruple,
        pos: &[[Real; 2]; 3],
        h: &[Real; 3],
        ics: &GraspIcs,
        steps: usize,
    ) -> Real {
        self.search(q, pos, h, ics, steps, false).certified
    }

    fn search(
        &self,
        q: &Quadruple,
        pos: &[[Real; 2]; 3],
        h: &[Real; 3],
        ics: &GraspIcs,
        steps: usize,
        want_bounded: bool,
    ) -> ExactOpening {
        let scale = 1.0 + pos.iter().map(|p| p[0].abs() + p[1].abs()).sum::<Real>();
        let t0 = ics.vertices(ics.delta0, ics.theta0)[0];
        let w = self.window;
        let window = [0, 1, 2].map(|i| {
            let c = ics.pin_in_object(i, t0.x, t0.y, ics.theta0);
            (c - Vector2::new(w, w), c + Vector2::new(w, w))
        });
        let pins = Pins {
            grown: &self.frames[q.bottom_face()],
            ics,
            q: pos.map(|p| Vector2::new(p[0], p[1])),
            h: *h,
            theta0: ics.theta0,
            tol: 1e-9 * scale,
            window,
        };
        let thesis = ics.thesis_delta_star;
        let span = (thesis - ics.delta0).max(0.0);
        let hint = |d: Real| {
            ics.sinusoid
                .orientation_range(d)
                .map(|(a, _)| ics.theta0 - a)
        };
        let mut buf = [Vec::new(), Vec::new()];
        let mut cbuf = [Vec::new(), Vec::new()];
        let closing = Closing::new(&pins);
        // C2 holds on sub-strips of a strip where it holds.
        let mut c2_ok: Option<(Real, Real)> = None;
        let mut c2_bad: Option<(Real, Real)> = None;
        let c2_failed = std::cell::Cell::new(false);
        let mut warm: Option<(Real, Real)> = None;
        let mut test = |d: Real| -> (bool, bool, Option<(Real, Real)>) {
            let Some(strip) = pins.certify(d, hint(d), warm, &mut buf) else {
                return (false, false, None);
            };
            warm = Some(strip);
            let c2 = if c2_ok.is_some_and(|(a, b)| a <= strip.0 && strip.1 <= b) {
                true
            } else if c2_bad.is_some_and(|(a, b)| strip.0 <= a && b <= strip.1) {
                false
            } else {
                let ok = closing.as_ref().is_some_and(|c| {
                    c.covers(ics.theta0, strip.1, 11, pins.tol, &mut cbuf)
                        && c.covers(strip.0, ics.theta0, 11, pins.tol, &mut cbuf)
                });
                if ok {
                    c2_ok = Some(strip);
                } else {
                    c2_bad = Some(strip);
                    c2_failed.set(true);
                }
                ok
            };
            (true, c2, Some(strip))
        };
        // Exponential search above the thesis's δ*, then bisection: first
        // for C1 + C2 (the certified opening), then for C1 alone from there.
        let step0 = (0.25 * span).max(0.02 * scale.min(10.0));
        let mut search = |from: Real, need_c2: bool| -> (Real, Option<(Real, Real)>) {
            let mut lo = from;
            let mut lo_strip = None;
            let mut stepd = step0;
            let mut hi = None;
            for _ in 0..12 {
                let d = lo + stepd;
                let (c1, c2, strip) = test(d);
                if c1 && (c2 || !need_c2) {
                    lo = d;
                    lo_strip = strip;
                    stepd *= 2.0;
                } else {
                    hi = Some(d);
                    break;
                }
            }
            let Some(mut hi) = hi else {
                return (lo, lo_strip);
            };
            for _ in 0..steps {
                let mid = 0.5 * (lo + hi);
                let (c1, c2, strip) = test(mid);
                if c1 && (c2 || !need_c2) {
                    lo = mid;
                    lo_strip = strip;
                } else {
                    hi = mid;
                }
            }
            (lo, lo_strip)
        };
        let (certified, strip) = search(thesis, true);
        let bounded = if want_bounded && c2_failed.get() {
            search(certified, false).0
        } else {
            certified
        };
        ExactOpening {
            thesis,
            certified,
            bounded: bounded.max(certified),
            strip,
        }
    }
}
