//! ICS regions (§4.4.1): δ* against brute force.

use ics_core::geometry::{convex_hull3, ConvexPolyhedron};
use ics_core::math::{Point3, Real, Vector3};
use ics_core::rng::SplitMix64;
use ics_core::{shapes, Tolerances};
use ics_gripper::{enumerate_grasps, Grasp, GraspIcs, GripperParams, Pruning};
use std::f64::consts::PI;

fn random_polyhedron(seed: u64) -> ConvexPolyhedron {
    let mut rng = SplitMix64::new(seed);
    loop {
        let n = rng.int(5, 9) as usize;
        let pts: Vec<Point3> = (0..n)
            .map(|_| {
                let u = rng.unit3();
                let rr = rng.uniform(1.0, 1.6);
                Point3::from(Vector3::new(u.x * rr, u.y * rr, u.z * rr * 0.8))
            })
            .collect();
        if let Ok(p) = convex_hull3(&pts, &Tolerances::default()) {
            if p.face_count() >= 5 {
                return p;
            }
        }
    }
}

fn cases() -> Vec<(ConvexPolyhedron, GripperParams, Vec<Grasp>)> {
    let mut out = Vec::new();
    let p = GripperParams::default();
    for part in [shapes::builtin_tetrahedron(), shapes::builtin_decahedron()] {
        let g = enumerate_grasps(&part, &p, Pruning::Full, &|_| {})
            .unwrap()
            .grasps;
        out.push((part, p, g));
    }
    let pr = GripperParams {
        grid: 4,
        heights: 5,
        height_step: 0.8,
        pin_radius: 0.15,
        ..Default::default()
    };
    for seed in 0..12 {
        let part = random_polyhedron(seed);
        let g = enumerate_grasps(&part, &pr, Pruning::Full, &|_| {})
            .unwrap()
            .grasps;
        out.push((part, pr, g));
    }
    out
}

/// The enclosure condition, sampled densely over the orientation range:
/// it holds everywhere below δ*, and fails somewhere just above it.
#[test]
fn delta_star_matches_direct_enclosure_scan() {
    let mut checked = 0;
    for (part, p, grasps) in cases() {
        for g in grasps.iter().step_by(3) {
            let ics = GraspIcs::new(&part, g, &p).expect("δ* exists");
            assert!(ics.delta_star >= ics.delta0);
            let span = ics.delta_star - ics.delta0;
            if span < 1e-6 {
                continue;
            }
            for f in [0.3, 0.7, 0.97] {
                let d = ics.delta0 + f * span;
                let (a, b) = ics.range_at(d).unwrap();
                for k in 0..=400 {
                    let th = a + (b - a) * k as Real / 400.0;
                    assert!(
                        ics.enclosed(d, th, 1e-9),
                        "enclosure fails below δ* (f = {f}, θ = {th}): {g:?}"
                    );
                }
            }
            let d = ics.delta0 + 1.03 * span;
            let (a, b) = ics.range_at(d).unwrap();
            let ev = ics.event.expect("an event");
            let mut broken = !ics.enclosed(d, ev.theta, 1e-12);
            for k in 0..=4000 {
                if broken {
                    break;
                }
                broken = !ics.enclosed(d, a + (b - a) * k as Real / 4000.0, 1e-12);
            }
            assert!(broken, "enclosure still holds above δ*: {g:?}");
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
}

/// The range of orientations at δ* is where E(δ*, θ) ≥ 0, and δ* lies in
/// [δ₀, δ_max] or beyond with the full circle.
#[test]
fn theta_range_is_the_contact_sinusoid_arc() {
    let (part, p, grasps) = cases().remove(1);
    for g in &grasps {
        let ics = GraspIcs::new(&part, g, &p).unwrap();
        let (a, b) = ics.theta_range;
        assert!(a <= ics.theta0 + 1e-12 && ics.theta0 <= b + 1e-12);
        assert!(
            (g.theta - ics.theta0).abs() < 1e-9
                || ((g.theta - ics.theta0).abs() - 2.0 * PI).abs() < 1e-9
        );
        if b - a < 2.0 * PI - 1e-9 {
            assert!(ics.sinusoid.eval(ics.delta_star, a).abs() < 1e-9);
            assert!(ics.sinusoid.eval(ics.delta_star, b).abs() < 1e-9);
        }
    }
}

/// The brute-force model of §4.4.1.2, built from the 3D part only. Pin `i`
/// blocks the configurations behind the face segment: its tip is below the
/// grown plane of face `i`, and sliding the part horizontally (the pin
/// moving straight down the face's slope) until the tip reaches the plane
/// puts it inside the face — the half-space bounded by the segment `E_i`.
/// Configurations are `(x, y, θ)` with the part's pose
/// `Rz(θ) · pose₀ + (x, y, 0)`; the grasp itself is `(0, 0, 0)`.
struct FloodModel {
    rot0: ics_core::math::Matrix3,
    t0: Vector3,
    tips: Vec<([Real; 2], Real)>,
    planes: Vec<(Vector3, Real)>,
    /// Unit horizontal direction of the face's outward normal, and its length |h|.
    down: Vec<(Vector3, Real)>,
    prisms: Vec<Vec<(Vector3, Real)>>,
}

impl FloodModel {
    fn new(part: &ConvexPolyhedron, g: &Grasp, p: &GripperParams) -> Self {
        let up = g.pose.rotation.transpose() * Vector3::z();
        let mut planes = Vec::new();
        let mut prisms = Vec::new();
        let mut down = Vec::new();
        for i in 0..3 {
            let f = g.pin_faces[i];
            let n = part.normal(f);
            planes.push((n, part.offset(f) - p.pin_radius));
            let h = -n - up * (-n).dot(&up);
            down.push((h / h.norm(), h.norm()));
            let vs = part.grown_face_vertices(f, p.pin_radius);
            let c = vs.iter().fold(Vector3::zeros(), |a, v| a + v.coords) / vs.len() as Real;
            let mut pr = Vec::new();
            for k in 0..vs.len() {
                let a = vs[k];
                let b = vs[(k + 1) % vs.len()];
                let mut m = up.cross(&(b - a)).normalize();
                if m.dot(&(c - a.coords)) < 0.0 {
                    m = -m;
                }
                pr.push((m, m.dot(&a.coords)));
            }
            prisms.push(pr);
        }
        let tips = g
            .pins
            .iter()
            .map(|pin| {
                (
                    [pin[0] as Real * p.pitch, pin[1] as Real * p.pitch],
                    pin[2] as Real * p.height_step,
                )
            })
            .collect();
        FloodModel {
            rot0: g.pose.rotation,
            t0: g.pose.translation,
            tips,
            planes,
            down,
            prisms,
        }
    }

    /// (definitely free, possibly free) for the cell centred at (x, y, θ)
    /// with half-sizes (hr in the plane, hθ), at jaw separation δ.
    fn cell(&self, x: Real, y: Real, th: Real, hr: Real, hth: Real, delta: Real) -> (bool, bool) {
        let (s, c) = th.sin_cos();
        let mut definitely = true;
        let mut possibly = true;
        for i in 0..3 {
            let (q, h) = self.tips[i];
            let tip = Vector3::new(q[0] - x, q[1] - y, delta - h);
            // Rz(−θ)(tip − t), then back to part coordinates.
            let r = Vector3::new(c * tip.x + s * tip.y, -s * tip.x + c * tip.y, tip.z);
            let xp = self.rot0.transpose() * (r - self.t0);
            let arm = (tip.x * tip.x + tip.y * tip.y).sqrt() + hr;
            let m = hr + hth * arm + 0.5 * hth * hth * arm;
            let (n, o) = self.planes[i];
            let clear = o - n.dot(&xp);
            // Slide down the slope onto the plane: X' = X − (clear / |h|) ĥ.
            // The tip moves horizontally relative to the part, by at most m
            // over the cell; `clear` then changes by at most |h| m, and the
            // slid point by at most m (the slide removes the ĥ component).
            let (hd, hn) = self.down[i];
            let onto = xp - hd * (clear / hn);
            let mc = m * hn;
            let out = self.prisms[i]
                .iter()
                .map(|(mm, cc)| mm.dot(&onto) - cc)
                .fold(Real::INFINITY, Real::min);
            definitely &= clear >= mc || out <= -m;
            possibly &= clear > -mc || out < m;
        }
        (definitely, possibly)
    }

    /// Flood fill from the cell of `(start, θ = 0)` over the box; `true`
    /// when the filled region reaches the box boundary (escape). `strict`
    /// uses only cells that are entirely free (an escape then is certain);
    /// otherwise cells that may contain a free point (staying inside is then
    /// certain). `layers` are the θ cell boundaries (any spacing: finer
    /// where the free space is thin). Cells are classified lazily.
    fn escapes(
        &self,
        delta: Real,
        start: [Real; 2],
        bx: [Real; 4],
        layers: &[Real],
        n: usize,
        strict: bool,
    ) -> Option<bool> {
        let (nx, ny, nt) = (n, n, layers.len() - 1);
        let dx = (bx[1] - bx[0]) / nx as Real;
        let dy = (bx[3] - bx[2]) / ny as Real;
        let hr = 0.5 * dx.hypot(dy);
        let idx = |i: usize, j: usize, k: usize| (k * ny + j) * nx + i;
        let mut seen: std::collections::HashSet<usize> = std::collections::HashSet::new();
        let free = |i: usize, j: usize, k: usize| {
            let x = bx[0] + (i as Real + 0.5) * dx;
            let y = bx[2] + (j as Real + 0.5) * dy;
            let t = 0.5 * (layers[k] + layers[k + 1]);
            let hth = 0.5 * (layers[k + 1] - layers[k]);
            let (def, pos) = self.cell(x, y, t, hr, hth, delta);
            if strict {
                def
            } else {
                pos
            }
        };
        let si = ((start[0] - bx[0]) / dx) as usize;
        let sj = ((start[1] - bx[2]) / dy) as usize;
        let sk = layers.iter().position(|&t| t > 0.0)? - 1;
        if !free(si, sj, sk) {
            return None;
        }
        let mut stack = vec![(si, sj, sk)];
        seen.insert(idx(si, sj, sk));
        while let Some((i, j, k)) = stack.pop() {
            if i == 0 || j == 0 || k == 0 || i + 1 == nx || j + 1 == ny || k + 1 == nt {
                return Some(true);
            }
            for (a, b, c) in [
                (i - 1, j, k),
                (i + 1, j, k),
                (i, j - 1, k),
                (i, j + 1, k),
                (i, j, k - 1),
                (i, j, k + 1),
            ] {
                if seen.insert(idx(a, b, c)) && free(a, b, c) {
                    stack.push((a, b, c));
                }
            }
        }
        Some(false)
    }
}

/// θ cell boundaries over `[t0, t1]`: spacing `h`, refined geometrically
/// (down to `h / 256`) towards the points `ends`.
fn theta_layers(t0: Real, t1: Real, h: Real, ends: &[Real]) -> Vec<Real> {
    let mut out = vec![t0];
    let mut t = t0;
    while t < t1 {
        let dist = ends
            .iter()
            .map(|e| (t - e).abs())
            .fold(Real::INFINITY, Real::min);
        let step = (0.25 * dist).clamp(h / 256.0, h);
        t = (t + step).min(t1);
        out.push(t);
    }
    out
}

/// The brute force: discretize (x, y, θ) and flood-fill the free
/// space of the three pins. With Δ = δ* − δ₀ the free space is bounded at
/// δ₀ + (1 − ε)Δ and escapes at δ₀ + (1 + ε)Δ (ε = 0.25).
///
/// Each fill is conservative in one direction: a "loose" fill floods every
/// cell that may contain a free configuration (Lipschitz margins over the
/// cell), so a bounded loose fill proves the free space bounded; a
/// "strict" fill floods only cells that are entirely free, so an escaping
/// strict fill proves an escape path. Hence, for every grasp:
///
/// * δ* must not be too large: the strict fill below δ* never escapes;
/// * δ* must not be too small: the loose fill above δ* always escapes;
///
/// and the bracket is *confirmed* when the loose fill below stays bounded
/// and the strict fill above escapes. Near δ* the free space has thin
/// walls and narrow passages at the ends of the orientation range, which a
/// grid resolves only so finely (up to 900 × 900 cells, θ refined towards
/// the range ends), so confirmation is required for most, not all, grasps.
#[test]
fn delta_star_bounds_the_flood_filled_free_space() {
    let eps = 0.25;
    let mut tested = 0;
    let mut confirmed = 0;
    for (part, p, grasps) in cases() {
        let mut here = 0;
        for g in &grasps {
            if here >= 2 || tested >= 10 {
                break;
            }
            let ics = GraspIcs::new(&part, g, &p).unwrap();
            let span = ics.delta_star - ics.delta0;
            let d_hi = ics.delta0 + (1.0 + eps) * span;
            let d_lo = ics.delta0 + (1.0 - eps) * span;
            let Some((a, b)) = ics.sinusoid.orientation_range(d_hi) else {
                continue;
            };
            if span < 0.02 || b - a > 1.5 {
                continue;
            }
            // The box: the triangles T(δ, θ) over the range, in the test's
            // parametrization, doubled.
            let (x0, y0) = (g.object_xy[0], g.object_xy[1]);
            let to_test = |th: Real, v: ics_core::math::Point2| {
                let (s, c) = (th - ics.theta0).sin_cos();
                [v.x - (c * x0 - s * y0), v.y - (s * x0 + c * y0)]
            };
            let mut bx = [
                Real::INFINITY,
                Real::NEG_INFINITY,
                Real::INFINITY,
                Real::NEG_INFINITY,
            ];
            for k in 0..=40 {
                let th = a + (b - a) * k as Real / 40.0;
                for v in ics.vertices(d_hi, th) {
                    let q = to_test(th, v);
                    bx[0] = bx[0].min(q[0]);
                    bx[1] = bx[1].max(q[0]);
                    bx[2] = bx[2].min(q[1]);
                    bx[3] = bx[3].max(q[1]);
                }
            }
            let (cx, cy) = (0.5 * (bx[0] + bx[1]), 0.5 * (bx[2] + bx[3]));
            let half = (bx[1] - bx[0]).max(bx[3] - bx[2]).max(1e-3);
            let bx = [cx - half, cx + half, cy - half, cy + half];
            let dth0 = a - ics.theta0;
            let dth1 = b - ics.theta0;
            let w = dth1 - dth0;
            let m = FloodModel::new(&part, g, &p);
            // Strict fills start at the incentre of T(δ, θ₀) (the grasp
            // configuration itself is only just free).
            let incentre = |d: Real| {
                let v = ics.vertices(d, ics.theta0);
                let (la, lb, lc) = (
                    (v[1] - v[2]).norm(),
                    (v[0] - v[2]).norm(),
                    (v[0] - v[1]).norm(),
                );
                let c = (v[0].coords * la + v[1].coords * lb + v[2].coords * lc) / (la + lb + lc);
                [c.x - x0, c.y - y0]
            };
            // θ layers refined towards the ends of the orientation ranges.
            let (la, lb) = ics.sinusoid.orientation_range(d_lo).unwrap();
            let ends = [la - ics.theta0, lb - ics.theta0, dth0, dth1];
            let (mut lo_loose, mut lo_strict, mut hi_loose, mut hi_strict) =
                (None, None, None, None);
            for (n, nt) in [(100usize, 48usize), (300, 144), (900, 432)] {
                let layers =
                    theta_layers(dth0 - 0.3 * w, dth1 + 0.3 * w, 1.6 * w / nt as Real, &ends);
                if lo_loose != Some(false) {
                    lo_loose = m.escapes(d_lo, [0.0, 0.0], bx, &layers, n, false);
                }
                if hi_strict != Some(true) {
                    hi_strict = m.escapes(d_hi, incentre(d_hi), bx, &layers, n, true);
                }
                if n <= 300 {
                    lo_strict = lo_strict.or(m.escapes(d_lo, incentre(d_lo), bx, &layers, n, true));
                    hi_loose = hi_loose.or(m.escapes(d_hi, [0.0, 0.0], bx, &layers, n, false));
                }
            }
            assert_ne!(lo_strict, Some(true), "a free path escapes below δ*: {g:?}");
            assert_ne!(
                hi_loose,
                Some(false),
                "the free space is bounded above δ*: {g:?}"
            );
            if lo_loose == Some(false) && hi_strict == Some(true) {
                confirmed += 1;
            }
            tested += 1;
            here += 1;
        }
    }
    assert!(tested >= 8, "only {tested} grasps tested");
    assert!(
        confirmed * 4 >= tested * 3,
        "only {confirmed} of {tested} brackets confirmed"
    );
}
