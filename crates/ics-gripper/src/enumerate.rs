//! The grasp planning algorithm of §4.3.2.
//!
//! For each face quadruple (bottom face; pin faces in increasing order):
//! 1. keep it when the normals qualify ([`Quadruple::new`]);
//! 2. (P, `Pruning::Full`) prune by equilibrium LP and projection;
//! 3. (S) enumerate pin 2 in a circular shell around pin 1 and pin 3 in the
//!    intersection of two shells (scan conversion);
//! 4. orientation θ₀ = α + π (Lemma 1);
//! 5. pin heights by scan conversion of the affine image of F' (Fig. 4.4);
//! 6. solve (4.7) for `(x, y, δ)`, then check the contacts, the bottom-face
//!    weights, the tips and the margin.
//!
//! Every mode runs the same final checks, and the pruning steps only drop
//! candidates that cannot pass them, so all modes return the same grasps.

use crate::error::GripperError;
use crate::frame::Quadruple;
use crate::grasp::Grasp;
use crate::params::{GripperParams, Pruning};
use crate::prune::equilibrium_subfaces;
use crate::sinusoid::ContactSinusoid;
use ics_core::geometry::{
    polygon_polygon_distance_range2, ConvexPolyhedron, DistanceRange, HalfPlane2,
};
use ics_core::lattice::{scan_halfplanes2, scan_shells2, CircularShell, IndexBox, Lattice2};
use ics_core::math::{rot_z, Matrix2, Matrix3, Point2, Point3, Pose3, Real, Vector2, Vector3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};

/// Counts reported with a grasp enumeration.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema,
)]
pub struct GraspCounts {
    /// All (bottom face, pin-face triple) combinations.
    pub quadruples_total: u64,
    /// Those whose normals positively span R³ with `n · n_i < 0` (step 1).
    pub face_quadruples: u64,
    /// Pin-position triples (prototypes without heights) examined.
    pub candidates: u64,
    /// Pin-height pairs `(h2, h3)` examined.
    pub height_candidates: u64,
    /// Immobilizing grasps found.
    pub grasps: u64,
}

impl std::ops::AddAssign for GraspCounts {
    fn add_assign(&mut self, o: Self) {
        self.quadruples_total += o.quadruples_total;
        self.face_quadruples += o.face_quadruples;
        self.candidates += o.candidates;
        self.height_candidates += o.height_candidates;
        self.grasps += o.grasps;
    }
}

/// The result of [`enumerate_grasps`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraspSet {
    /// The parameters used.
    pub params: GripperParams,
    /// The pruning mode used.
    pub pruning: Pruning,
    /// Counts.
    pub counts: GraspCounts,
    /// The grasps, by quadruple (bottom face, then pin faces), then by pin
    /// offsets and heights.
    pub grasps: Vec<Grasp>,
}

/// Enumerate every immobilizing grasp of a convex polyhedron (§4.3). The
/// work is spread over face quadruples with rayon; the output order does not
/// depend on the number of threads. `progress` is called with the number of
/// quadruples done so far (out of `counts.face_quadruples`).
pub fn enumerate_grasps(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    pruning: Pruning,
    progress: &(dyn Fn(usize) + Sync),
) -> Result<GraspSet, GripperError> {
    let mut grasps = Vec::new();
    let counts = for_each_grasp(part, params, pruning, progress, &mut |g| grasps.push(g))?;
    Ok(GraspSet {
        params: *params,
        pruning,
        counts,
        grasps,
    })
}

/// The (bottom face, pin-face triple) combinations of step 1 of §4.3.2
/// whose normals positively span R³, and the number of all combinations.
pub fn face_quadruples(part: &ConvexPolyhedron, params: &GripperParams) -> (Vec<Quadruple>, u64) {
    let nf = part.face_count();
    let mut quads = Vec::new();
    let mut total = 0u64;
    for f in 0..nf {
        let others: Vec<usize> = (0..nf).filter(|&g| g != f).collect();
        for i in 0..others.len() {
            for j in (i + 1)..others.len() {
                for k in (j + 1)..others.len() {
                    total += 1;
                    if let Some(q) = Quadruple::new(
                        part,
                        f,
                        [others[i], others[j], others[k]],
                        params.pin_radius,
                    ) {
                        quads.push(q);
                    }
                }
            }
        }
    }
    (quads, total)
}

/// [`enumerate_grasps`] as a stream: every grasp is passed to `emit`, in
/// the same order, as soon as its chunk of pin-2 positions is done, so
/// memory stays bounded whatever the grid (thesis §4.3.2). `progress`
/// receives the number of face quadruples done.
///
/// ```
/// use ics_gripper::{for_each_grasp, GripperParams, Pruning};
/// let tet = ics_core::shapes::regular_tetrahedron(4.0);
/// let mut n = 0;
/// let c = for_each_grasp(&tet, &GripperParams::default(), Pruning::Full, &|_| {}, &mut |_| n += 1).unwrap();
/// assert_eq!(c.grasps, n as u64);
/// assert!(n > 0);
/// ```
pub fn for_each_grasp(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    pruning: Pruning,
    progress: &(dyn Fn(usize) + Sync),
    emit: &mut dyn FnMut(Grasp),
) -> Result<GraspCounts, GripperError> {
    let never = AtomicBool::new(false);
    for_each_grasp_cancellable(part, params, pruning, progress, emit, &never)
}

/// [`for_each_grasp`] that stops early once `cancel` is set (checked
/// before each face quadruple; used by the Python module to honour
/// Ctrl-C). After a cancellation the counts and the grasps emitted cover
/// only the quadruples done.
pub fn for_each_grasp_cancellable(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    pruning: Pruning,
    progress: &(dyn Fn(usize) + Sync),
    emit: &mut dyn FnMut(Grasp),
    cancel: &AtomicBool,
) -> Result<GraspCounts, GripperError> {
    params.validate()?;
    let (quads, total) = face_quadruples(part, params);
    let mut counts = GraspCounts {
        quadruples_total: total,
        face_quadruples: quads.len() as u64,
        ..Default::default()
    };
    let done = AtomicUsize::new(0);
    // Pin 2 positions are processed in chunks, in parallel, and emitted in
    // order: memory stays bounded by one chunk whatever the grid.
    let chunk = 16 * rayon::current_num_threads().max(1);
    for q in &quads {
        if cancel.load(Ordering::Relaxed) {
            break;
        }
        let Some(work) = QuadWork::new(part, q, params, pruning) else {
            progress(done.fetch_add(1, Ordering::Relaxed) + 1);
            continue;
        };
        let mut pin2s = work.pin2_candidates();
        pin2s.sort_unstable();
        for c in pin2s.chunks(chunk) {
            if cancel.load(Ordering::Relaxed) {
                break;
            }
            let results: Vec<(Vec<Grasp>, GraspCounts)> = c
                .par_iter()
                .map(|&p2| {
                    let mut out = Vec::new();
                    let mut cnt = GraspCounts::default();
                    work.grasps_for_pin2(p2, &mut out, &mut cnt);
                    // Grasp order: pin 2's cell, its height, then pin 3.
                    out.sort_by_key(|g| g.pins);
                    cnt.grasps = out.len() as u64;
                    (out, cnt)
                })
                .collect();
            for (g, cnt) in results {
                counts += cnt;
                g.into_iter().for_each(&mut *emit);
            }
        }
        progress(done.fetch_add(1, Ordering::Relaxed) + 1);
    }
    Ok(counts)
}

/// One face quadruple ready for the pin scans: the distance ranges of its
/// (sub-)faces, the lattice, and the tolerances.
struct QuadWork<'a> {
    q: &'a Quadruple,
    params: &'a GripperParams,
    ranges: Option<[DistanceRange; 3]>,
    tau: Real,
    r: i64,
    bounds: IndexBox<2>,
    lat: Lattice2,
}

impl<'a> QuadWork<'a> {
    /// `None` when the equilibrium LP (P+S pruning) rejects the quadruple.
    fn new(
        part: &ConvexPolyhedron,
        q: &'a Quadruple,
        params: &'a GripperParams,
        pruning: Pruning,
    ) -> Option<Self> {
        let scale = part.diameter().max(params.pitch);
        let tau = params.tol.length_at(scale);
        let widen = 1e-6 * scale;
        let ranges: Option<[DistanceRange; 3]> = match pruning {
            Pruning::None => None,
            Pruning::Shells => {
                let p = |i: usize| &q.pins[i].polygon;
                Some([
                    polygon_polygon_distance_range2(p(0), p(1)).widened(widen),
                    polygon_polygon_distance_range2(p(0), p(2)).widened(widen),
                    polygon_polygon_distance_range2(p(1), p(2)).widened(widen),
                ])
            }
            Pruning::Full => {
                let s = equilibrium_subfaces(q, 1e-7 * scale)?;
                Some([
                    polygon_polygon_distance_range2(&s[0], &s[1]).widened(widen),
                    polygon_polygon_distance_range2(&s[0], &s[2]).widened(widen),
                    polygon_polygon_distance_range2(&s[1], &s[2]).widened(widen),
                ])
            }
        };
        let r = params.grid as i64 - 1;
        Some(QuadWork {
            q,
            params,
            ranges,
            tau,
            r,
            bounds: IndexBox::<2>::symmetric(r),
            lat: Lattice2 {
                spacing: [params.pitch, params.pitch],
                origin: [0.0, 0.0],
            },
        })
    }

    /// Pin 2 positions relative to pin 1 (step 2 of §4.3.2).
    fn pin2_candidates(&self) -> Vec<[i64; 2]> {
        let r = self.r;
        let mut pin2s: Vec<[i64; 2]> = Vec::new();
        match &self.ranges {
            None => {
                for j in -r..=r {
                    for i in -r..=r {
                        pin2s.push([i, j]);
                    }
                }
            }
            Some(d) => {
                scan_shells2(
                    &[CircularShell::new(Point2::origin(), d[0].min, d[0].max)],
                    &self.lat,
                    &self.bounds,
                    |p| pin2s.push(p),
                );
            }
        }
        pin2s.retain(|p| *p != [0, 0]);
        pin2s
    }

    /// The pin-position triples with pin 2 at `p2` (step 3 of §4.3.2): pin
    /// 3 in the intersection of two shells, two pins never in one hole, the
    /// triple fitting on the plate.
    fn triples_for_pin2(&self, p2: [i64; 2]) -> Vec<[[i64; 2]; 3]> {
        let r = self.r;
        let mut pin3s: Vec<[i64; 2]> = Vec::new();
        match &self.ranges {
            None => {
                for j in -r..=r {
                    for i in -r..=r {
                        pin3s.push([i, j]);
                    }
                }
            }
            Some(d) => {
                let c2 = self.lat.point(p2);
                scan_shells2(
                    &[
                        CircularShell::new(Point2::origin(), d[1].min, d[1].max),
                        CircularShell::new(c2, d[2].min, d[2].max),
                    ],
                    &self.lat,
                    &self.bounds,
                    |p| pin3s.push(p),
                );
            }
        }
        pin3s
            .into_iter()
            .filter(|&p3| {
                let span = |a: usize| {
                    let v = [0, p2[a], p3[a]];
                    v.iter().max().expect("3") - v.iter().min().expect("3")
                };
                p3 != [0, 0] && p3 != p2 && span(0) <= r && span(1) <= r
            })
            .map(|p3| [[0, 0], p2, p3])
            .collect()
    }

    /// Every grasp with pin 2 at `p2`: pin 3 positions (step 3), then the
    /// heights (steps 4–6).
    fn grasps_for_pin2(&self, p2: [i64; 2], out: &mut Vec<Grasp>, counts: &mut GraspCounts) {
        for cells in self.triples_for_pin2(p2) {
            counts.candidates += 1;
            heights_for_positions(self.q, self.params, self.tau, cells, out, counts);
        }
    }
}

/// Steps 2–3 of §4.3.2 for one quadruple: every pin-position triple that
/// survives the pruning mode. Also the source of the pin triples of ICSU
/// planning (§4.5), since the pruning does not depend on the pin heights.
pub(crate) fn for_each_candidate(
    part: &ConvexPolyhedron,
    q: &Quadruple,
    params: &GripperParams,
    pruning: Pruning,
    mut f: impl FnMut([[i64; 2]; 3]),
) {
    let Some(w) = QuadWork::new(part, q, params, pruning) else {
        return;
    };
    for p2 in w.pin2_candidates() {
        for cells in w.triples_for_pin2(p2) {
            f(cells);
        }
    }
}

fn rot2(t: Real) -> Matrix2 {
    let (s, c) = t.sin_cos();
    Matrix2::new(c, -s, s, c)
}

/// Steps 4–6 for one pin-position triple.
fn heights_for_positions(
    q: &Quadruple,
    params: &GripperParams,
    tau: Real,
    cells: [[i64; 2]; 3],
    out: &mut Vec<Grasp>,
    counts: &mut GraspCounts,
) {
    let s = params.height_step;
    let pos: [Vector2; 3] =
        [0, 1, 2].map(|i| Vector2::new(cells[i][0] as Real, cells[i][1] as Real) * params.pitch);
    let sin = ContactSinusoid::new(q, &[0, 1, 2].map(|i| [pos[i].x, pos[i].y]), &[0.0; 3]);
    if sin.amplitude <= 1e-12 * params.pitch {
        return;
    }
    let theta = sin.theta0();
    let rot = rot2(theta);
    let g: [Vector2; 3] = [0, 1, 2].map(|i| rot * Vector2::new(q.pins[i].a, q.pins[i].b));
    // F' in t = (x, y): pin i's contact R⁻¹(q_i − t) lies in its face.
    let mut ft: Vec<HalfPlane2> = Vec::with_capacity(16);
    for i in 0..3 {
        for h in &q.pins[i].halfplanes {
            let m = rot * h.normal;
            ft.push(HalfPlane2 {
                normal: -m,
                offset: h.offset - m.dot(&pos[i]),
            });
        }
    }
    // (h2 s, h3 s) = A t + b.
    let a = Matrix2::new(
        g[1].x - g[0].x,
        g[1].y - g[0].y,
        g[2].x - g[0].x,
        g[2].y - g[0].y,
    );
    let bvec = Vector2::new(
        q.pins[0].c - (g[1].dot(&pos[1]) + q.pins[1].c),
        q.pins[0].c - (g[2].dot(&pos[2]) + q.pins[2].c),
    );
    let Some(ainv) = a.try_inverse() else { return };
    let mut hh: Vec<HalfPlane2> = Vec::with_capacity(ft.len());
    let mut htol: Real = 0.0;
    for h in &ft {
        let n = ainv.transpose() * h.normal * s;
        let off = h.offset + h.normal.dot(&(ainv * bvec));
        let len = n.norm();
        if len == 0.0 {
            continue;
        }
        htol = htol.max(tau / len);
        hh.push(HalfPlane2 {
            normal: n / len,
            offset: off / len,
        });
    }
    let hmax = params.heights as i64 - 1;
    // (4.7): [g_i, 1]·(x, y, δ) = g_i·q_i + c_i + h_i s.
    let m3 = Matrix3::new(
        g[0].x, g[0].y, 1.0, g[1].x, g[1].y, 1.0, g[2].x, g[2].y, 1.0,
    );
    let Some(m3inv) = m3.try_inverse() else {
        return;
    };
    let bounds = IndexBox {
        min: [-hmax, -hmax],
        max: [hmax, hmax],
    };
    let st = scan_halfplanes2(&hh, 2.0 * htol + 1e-12, &Lattice2::unit(), &bounds, |h| {
        let hs = [0, h[0], h[1]];
        let span = hs.iter().max().expect("3") - hs.iter().min().expect("3");
        if span > hmax {
            return;
        }
        let rhs = Vector3::new(
            g[0].dot(&pos[0]) + q.pins[0].c,
            g[1].dot(&pos[1]) + q.pins[1].c + h[0] as Real * s,
            g[2].dot(&pos[2]) + q.pins[2].c + h[1] as Real * s,
        );
        let sol = m3inv * rhs;
        if let Some(gr) = check_grasp(
            q,
            params,
            tau,
            &sin,
            theta,
            cells,
            hs,
            Vector2::new(sol.x, sol.y),
            sol.z,
        ) {
            out.push(gr);
        }
    });
    counts.height_candidates += st.found;
}

/// The final checks of a configuration (shared by every pruning mode).
#[allow(clippy::too_many_arguments)]
fn check_grasp(
    q: &Quadruple,
    params: &GripperParams,
    tau: Real,
    sin: &ContactSinusoid,
    theta: Real,
    cells: [[i64; 2]; 3],
    hs: [i64; 3],
    t: Vector2,
    delta: Real,
) -> Option<Grasp> {
    let s = params.height_step;
    let rinv = rot2(-theta);
    let mut p_obj = [Point3::origin(); 3];
    for i in 0..3 {
        let qi = Vector2::new(cells[i][0] as Real, cells[i][1] as Real) * params.pitch;
        let uv = rinv * (qi - t);
        let pt = Point2::new(uv.x, uv.y);
        if !q.pins[i].halfplanes.iter().all(|h| h.contains(&pt, tau)) {
            return None;
        }
        let tip_z = delta - hs[i] as Real * s;
        if tip_z < params.pin_radius - tau {
            return None;
        }
        p_obj[i] = Point3::new(uv.x, uv.y, q.pins[i].height(uv.x, uv.y));
    }
    // Centre of pressure of the plate: c × n = −Σ μ_i p_i × n_i.
    let mut torque = Vector3::zeros();
    for i in 0..3 {
        torque += p_obj[i].coords.cross(&q.pins[i].normal) * q.mu[i];
    }
    let cop = Point2::new(torque.y, -torque.x);
    if !q.bottom.halfplanes.iter().all(|h| h.contains(&cop, tau)) {
        return None;
    }
    // The margin A M > 0 (positive when immobile, docs/json.md).
    let margin = sin.amplitude * q.m;
    if margin <= 0.0 {
        return None;
    }
    let bottom_w = barycentric_fan(&q.bottom.polygon, &cop);
    let mut weights: Vec<Real> = q.mu.iter().map(|m| m * q.m).collect();
    let mut in_face_order = vec![0.0; bottom_w.len()];
    for (k, w) in bottom_w.iter().enumerate() {
        in_face_order[q.bottom.vertex_index[k]] = w * q.m;
    }
    weights.extend(in_face_order);
    // Pose: part → object frame → rotate by θ about z → translate (x, y).
    let rz = rot_z(theta);
    let rotation = rz * q.bottom.rotation;
    let translation = Vector3::new(t.x, t.y, 0.0) - rotation * q.bottom.origin.coords;
    let mut pin_tips = [Point3::origin(); 3];
    let mut contacts = [Point3::origin(); 3];
    for i in 0..3 {
        let tip = Point3::new(
            cells[i][0] as Real * params.pitch,
            cells[i][1] as Real * params.pitch,
            delta - hs[i] as Real * s,
        );
        pin_tips[i] = tip;
        contacts[i] = tip + rz * q.pins[i].normal * params.pin_radius;
    }
    Some(Grasp {
        bottom_face: q.bottom_face(),
        pin_faces: q.pin_faces(),
        pins: [0, 1, 2].map(|i| [cells[i][0], cells[i][1], hs[i]]),
        pin_tips,
        jaw_separation: delta,
        pose: Pose3::new(rotation, translation),
        theta,
        object_xy: [t.x, t.y],
        contacts,
        equilibrium_weights: weights,
        immobility_margin: margin,
    })
}

/// Barycentric weights of `c` in a convex polygon, from the fan triangle
/// (vertex 0, k, k+1) containing it (non-negative when `c` is inside).
pub(crate) fn barycentric_fan(poly: &[Point2], c: &Point2) -> Vec<Real> {
    let n = poly.len();
    let mut w = vec![0.0; n];
    let cross = |a: Vector2, b: Vector2| a.x * b.y - a.y * b.x;
    let mut best: Option<(Real, usize, [Real; 3])> = None;
    for k in 1..n - 1 {
        let (a, b, d) = (poly[0], poly[k], poly[k + 1]);
        let area = cross(b - a, d - a);
        if area.abs() < 1e-300 {
            continue;
        }
        let l1 = cross(b - *c, d - *c) / area;
        let l2 = cross(d - *c, a - *c) / area;
        let l3 = 1.0 - l1 - l2;
        let worst = l1.min(l2).min(l3);
        if best.map(|b| worst > b.0).unwrap_or(true) {
            best = Some((worst, k, [l1, l2, l3]));
        }
    }
    if let Some((_, k, l)) = best {
        // Clamp rounding noise of a point on an edge.
        let l: [Real; 3] = l.map(|x| x.max(0.0));
        let sum: Real = l.iter().sum();
        w[0] = l[0] / sum;
        w[k] = l[1] / sum;
        w[k + 1] = l[2] / sum;
    }
    w
}
