//! The envelope of a caged polygon: the region of the plane it can sweep
//! while its configuration varies in the ICS of fixed point robots (thesis
//! §6.4, Lemma 9, Appendices A.3 and B).
//!
//! Robot i at `q_i` (world) stays outside the line `n_i·p = g_i` of the
//! polygon frame, so at orientation θ the free translations form the
//! triangle `T(θ) = {t : N_i(θ)·t ≥ b_i(θ)}`, `b_i = N_i·q_i − g_i`,
//! non-empty on the arc `[θ_L, θ_H]` where `F = −Σ λ_i b_i ≥ 0`. The
//! envelope is `⋃_θ K(θ)` with `K(θ) = B(θ) ⊕ T(θ)`, the convex hull of the
//! body at the three vertices of T(θ) (double contacts).
//!
//! **Segment test.** A segment S meets the envelope iff some θ has
//! `S ∩ K(θ) ≠ ∅`. The set of such θ is closed; each of its components
//! starts at θ_L or θ_H (where K is the body at the triple-contact pose),
//! or where S first touches K(θ). ∂K(θ) consists of body edges at the
//! three vertex poses and of three "bridges" (body edge i swept along side
//! i of T), so a first touch is one of:
//!
//! * a body vertex at a double-contact pose on S: Appendix B's curve of
//!   the vertex meets the line of S (B.4), a quadratic form in
//!   `(cos θ, sin θ)`, i.e. a quartic in `tan(θ/2)`;
//! * an end of S on a body edge at a double-contact pose (the last line of
//!   the thesis's routine), `a cos θ + b sin θ = c`;
//! * an end of S on a bridge: `N_i(θ)·(s − q_i) = o_i − g_i`.
//!
//! Each root in the arc is checked for a real contact (the point inside S,
//! inside the edge), which is then a caged pose touching S: a witness. The
//! thesis's T1/T2 classification (Lemma 9) is the same geometry seen
//! through the swept edge lines: a contact of S with the circular part of
//! a T2 boundary is never a first touch, since the tangent lines at nearby
//! orientations cross S on both sides (see [`lemma9_circle`]).

use crate::grasp::GrownEdge;
use ics_core::geometry::{convex_hull2, ConvexPolygon};
use ics_core::math::{cross2, rotate2, Point2, Pose2, Real, Vector2};
use ics_core::roots::{solve_cos_sin, TrigQuadratic};
use std::f64::consts::PI;

/// `k + c cos θ + s sin θ`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Sin {
    k: Real,
    c: Real,
    s: Real,
}

impl Sin {
    fn eval(&self, th: Real) -> Real {
        self.k + self.c * th.cos() + self.s * th.sin()
    }
    /// `m·R(θ)u`.
    fn rot_dot(u: &Vector2, m: &Vector2) -> Sin {
        Sin {
            k: 0.0,
            c: m.dot(u),
            s: cross2(u, m),
        }
    }
    fn scale(self, a: Real) -> Sin {
        Sin {
            k: self.k * a,
            c: self.c * a,
            s: self.s * a,
        }
    }
    fn add(self, o: Sin) -> Sin {
        Sin {
            k: self.k + o.k,
            c: self.c + o.c,
            s: self.s + o.s,
        }
    }
    /// The product with a pure sinusoid `p cos θ + q sin θ` (no constant).
    fn times(self, o: &Sin) -> TrigQuadratic {
        TrigQuadratic {
            k0: self.k * o.k,
            kc: self.k * o.c + self.c * o.k,
            ks: self.k * o.s + self.s * o.k,
            kcc: self.c * o.c,
            kcs: self.c * o.s + self.s * o.c,
            kss: self.s * o.s,
        }
    }
}

fn tq_add(a: TrigQuadratic, b: TrigQuadratic) -> TrigQuadratic {
    TrigQuadratic {
        k0: a.k0 + b.k0,
        kc: a.kc + b.kc,
        ks: a.ks + b.ks,
        kcc: a.kcc + b.kcc,
        kcs: a.kcs + b.kcs,
        kss: a.kss + b.kss,
    }
}

fn tq_lin(s: Sin) -> TrigQuadratic {
    TrigQuadratic {
        k0: s.k,
        kc: s.c,
        ks: s.s,
        ..Default::default()
    }
}

/// The derivative of a quadratic form in `(cos θ, sin θ)`, as another one.
fn tq_derivative(q: &TrigQuadratic) -> TrigQuadratic {
    TrigQuadratic {
        k0: 0.0,
        kc: q.ks,
        ks: -q.kc,
        kcc: q.kcs,
        kcs: 2.0 * (q.kss - q.kcc),
        kss: -q.kcs,
    }
}

/// One robot's line for an envelope: robot at `robot` (world) stays on the
/// side `n·p ≤ offset` of the polygon-frame line `n·p = offset`; `edge` is
/// the body edge with inward normal `n`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RobotLine {
    /// Inward unit normal (polygon frame).
    pub normal: Vector2,
    /// Line offset (the grown edge's, or larger for a robot anywhere in a
    /// disc: see [`Envelope::for_discs`]).
    pub offset: Real,
    /// The body edge with this normal.
    pub edge: usize,
    /// The robot (world).
    pub robot: Point2,
}

/// The envelope of the polygon caged by three fixed point robots.
#[derive(Clone, Debug)]
pub struct Envelope {
    /// The body (not grown), polygon frame, counter-clockwise.
    body: Vec<Point2>,
    /// Per body edge: inward normal and offset.
    edges: Vec<(Vector2, Real)>,
    lines: [RobotLine; 3],
    weights: [Real; 3],
    /// `b_i(θ)`.
    b: [Sin; 3],
    /// `F(θ) = −Σ λ_i b_i`.
    f: Sin,
    /// The orientation arc `[θ_L, θ_H]` where T(θ) is non-empty.
    arc: Option<[Real; 2]>,
    /// `vertex[k](θ) = R(θ) τ_k(θ)`, `τ_k = b_i a_k + b_j a'_k` for the
    /// vertex `L_i ∩ L_j` with `(i, j) = PAIRS[k]`.
    dual: [(usize, usize, Vector2, Vector2); 3],
    /// Length scale for tolerances.
    scale: Real,
}

/// Where a segment first meets an envelope: a caged pose touching it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Witness {
    /// The pose of the polygon.
    pub pose: Pose2,
    /// The contact point (world).
    pub point: Point2,
}

const VERTEX_PAIRS: [(usize, usize); 3] = [(0, 1), (1, 2), (2, 0)];

impl Envelope {
    /// The envelope of `polygon` caged by robots at `robots` (world) against
    /// the grown edges `lines` (the thesis's model: robot i blocked by the
    /// line of its grown edge).
    pub fn new(polygon: &ConvexPolygon, lines: &[GrownEdge; 3], robots: &[Point2; 3]) -> Envelope {
        let rl = [0, 1, 2].map(|i| RobotLine {
            normal: lines[i].normal,
            offset: lines[i].offset,
            edge: lines[i].index,
            robot: robots[i],
        });
        Envelope::from_lines(polygon, rl)
    }

    /// The envelope of every configuration compatible with robot i
    /// anywhere in the disc `(centers[i], radius)` (world): the union of
    /// the ICS over the disc product equals the ICS of robots at the
    /// centres with each line moved inward by the radius, because robot i
    /// enters only its own constraint, linearly.
    pub fn for_discs(
        polygon: &ConvexPolygon,
        lines: &[GrownEdge; 3],
        centers: &[Point2; 3],
        radius: Real,
    ) -> Envelope {
        let rl = [0, 1, 2].map(|i| RobotLine {
            normal: lines[i].normal,
            offset: lines[i].offset + radius,
            edge: lines[i].index,
            robot: centers[i],
        });
        Envelope::from_lines(polygon, rl)
    }

    /// The general constructor.
    pub fn from_lines(polygon: &ConvexPolygon, lines: [RobotLine; 3]) -> Envelope {
        let body: Vec<Point2> = polygon.vertices().to_vec();
        let edges: Vec<(Vector2, Real)> = (0..polygon.len())
            .map(|k| {
                let n = polygon.edge_normal(k);
                (n, n.dot(&polygon.vertex(k).coords))
            })
            .collect();
        let n = lines.map(|l| l.normal);
        let raw = [
            cross2(&n[1], &n[2]),
            cross2(&n[2], &n[0]),
            cross2(&n[0], &n[1]),
        ];
        let sum: Real = raw.iter().sum();
        let weights = raw.map(|x| x / sum);
        // N·q = cos θ (n·q) + sin θ (n × q): rot_dot(q, n) gives n·R(θ)q,
        // which is R(−θ); use the transpose form explicitly.
        let b = [0, 1, 2].map(|i| {
            let q = lines[i].robot.coords;
            Sin {
                k: -lines[i].offset,
                c: n[i].dot(&q),
                s: cross2(&n[i], &q),
            }
        });
        let f = b[0]
            .scale(-weights[0])
            .add(b[1].scale(-weights[1]))
            .add(b[2].scale(-weights[2]));
        let dual = VERTEX_PAIRS.map(|(i, j)| {
            let det = cross2(&n[i], &n[j]);
            (
                i,
                j,
                Vector2::new(n[j].y, -n[j].x) / det,
                Vector2::new(-n[i].y, n[i].x) / det,
            )
        });
        let scale = polygon.diameter().max(1e-300)
            + lines
                .iter()
                .map(|l| l.robot.coords.norm())
                .fold(0.0, Real::max);
        let arc = arc_of(&f);
        Envelope {
            body,
            edges,
            lines,
            weights,
            b,
            f,
            arc,
            dual,
            scale,
        }
    }

    /// The orientation arc `[θ_L, θ_H]` (absolute) where the ICS is not
    /// empty, `None` when it is empty. A full turn is `[−π, π]`.
    pub fn arc(&self) -> Option<[Real; 2]> {
        self.arc
    }

    /// The robot lines.
    pub fn lines(&self) -> &[RobotLine; 3] {
        &self.lines
    }

    /// The equilibrium weights of the three normals.
    pub fn weights(&self) -> [Real; 3] {
        self.weights
    }

    /// Whether θ is in the arc (with `tol` radians of slack).
    pub fn in_arc(&self, th: Real, tol: Real) -> bool {
        match self.arc {
            None => false,
            Some([lo, hi]) => {
                if hi - lo >= 2.0 * PI - 1e-12 {
                    return true;
                }
                let x = (th - lo).rem_euclid(2.0 * PI);
                x <= hi - lo + tol || x >= 2.0 * PI - tol
            }
        }
    }

    /// `F(θ)`: the ICS at θ is non-empty iff `F(θ) ≥ 0`.
    pub fn slack(&self, th: Real) -> Real {
        self.f.eval(th)
    }

    /// The three vertices of T(θ): translations where robots i and j of
    /// [`VERTEX_PAIRS`] touch their lines (a point at θ_L, θ_H).
    pub fn triangle(&self, th: Real) -> [Point2; 3] {
        [0, 1, 2].map(|k| {
            let (i, j, a, a2) = self.dual[k];
            let tau = a * self.b[i].eval(th) + a2 * self.b[j].eval(th);
            Point2::from(rotate2(&tau, th))
        })
    }

    /// Whether the pose is in the ICS (robots outside their lines), with
    /// `tol` length slack.
    pub fn contains_pose(&self, p: &Pose2, tol: Real) -> bool {
        (0..3).all(|i| {
            let l = &self.lines[i];
            l.normal.dot(&p.inverse_apply(&l.robot).coords) <= l.offset + tol
        })
    }

    /// The body at orientation θ translated by `t` (world vertices).
    fn placed(&self, th: Real, t: &Point2) -> Vec<Point2> {
        self.body
            .iter()
            .map(|w| t + rotate2(&w.coords, th))
            .collect()
    }

    /// `K(θ)`: the convex hull of the body at the three vertices of T(θ).
    pub fn swept_at(&self, th: Real) -> Vec<Point2> {
        let mut pts = Vec::with_capacity(3 * self.body.len());
        for v in self.triangle(th) {
            pts.extend(self.placed(th, &v));
        }
        convex_hull2(&pts, 1e-12 * self.scale)
    }

    /// An axis-aligned box containing the envelope: the centre of the
    /// body's enclosing circle (centroid, radius to the farthest vertex)
    /// traced at the three double contacts, its exact extremes over the arc
    /// (endpoints and stationary points of a quadratic form in
    /// `(cos θ, sin θ)`), grown by the radius. `None` when the ICS is empty.
    pub fn bounding_box(&self) -> Option<[Point2; 2]> {
        let [lo, hi] = self.arc?;
        let c = centroid(&self.body);
        let rad = self
            .body
            .iter()
            .map(|v| (v - c).norm())
            .fold(0.0, Real::max);
        let mut bmin = Point2::new(Real::INFINITY, Real::INFINITY);
        let mut bmax = Point2::new(Real::NEG_INFINITY, Real::NEG_INFINITY);
        for k in 0..3 {
            for (axis, m) in [(0, Vector2::new(1.0, 0.0)), (1, Vector2::new(0.0, 1.0))] {
                let q = self.point_curve(k, &c.coords, &m);
                let mut ths = vec![lo, hi];
                for r in tq_derivative(&q).solve() {
                    if self.in_arc(r, 1e-12) {
                        ths.push(r);
                    }
                }
                for th in ths {
                    let v = q.eval(th);
                    if axis == 0 {
                        bmin.x = bmin.x.min(v);
                        bmax.x = bmax.x.max(v);
                    } else {
                        bmin.y = bmin.y.min(v);
                        bmax.y = bmax.y.max(v);
                    }
                }
            }
        }
        let pad = rad + 1e-9 * self.scale;
        Some([
            Point2::new(bmin.x - pad, bmin.y - pad),
            Point2::new(bmax.x + pad, bmax.y + pad),
        ])
    }

    /// `m·x(θ)` for the body point `w` at the double-contact pose of
    /// vertex `k`: `m·R(θ)(w + b_i a + b_j a')` (Appendix B, B.2–B.3).
    fn point_curve(&self, k: usize, w: &Vector2, m: &Vector2) -> TrigQuadratic {
        let (i, j, a, a2) = self.dual[k];
        let lin = Sin::rot_dot(w, m);
        let q = tq_add(
            self.b[i].times(&Sin::rot_dot(&a, m)),
            self.b[j].times(&Sin::rot_dot(&a2, m)),
        );
        tq_add(q, tq_lin(lin))
    }

    /// The largest distance any body point can be from where it is at
    /// `pose` while caged: exact over the vertices of the body at the
    /// double contacts and the arc (squared distance is a quadratic form in
    /// `(cos θ, sin θ)`). `None` when the ICS is empty.
    pub fn reach(&self, pose: &Pose2) -> Option<Real> {
        let [lo, hi] = self.arc?;
        let mut best: Real = 0.0;
        for k in 0..3 {
            let (i, j, a, a2) = self.dual[k];
            for w in &self.body {
                let p0 = pose.apply(w).coords;
                // x(θ) = R(θ)(w + b_i a + b_j a'); |x − p0|² expanded.
                // u(θ) = w + b_i a + b_j a' (polygon-frame vector with
                // sinusoid coefficients): |u|² − 2 p0·R(θ)u + |p0|².
                let (bi, bj) = (self.b[i], self.b[j]);
                // |u|² = |w|² + 2 b_i (w·a) + 2 b_j (w·a') + b_i²|a|² + 2 b_i b_j (a·a') + b_j²|a'|².
                let sq = |s: Sin, t: Sin| -> TrigQuadratic {
                    TrigQuadratic {
                        k0: s.k * t.k,
                        kc: s.k * t.c + s.c * t.k,
                        ks: s.k * t.s + s.s * t.k,
                        kcc: s.c * t.c,
                        kcs: s.c * t.s + s.s * t.c,
                        kss: s.s * t.s,
                    }
                };
                let mut q = TrigQuadratic {
                    k0: w.coords.norm_squared() + p0.norm_squared(),
                    ..Default::default()
                };
                q = tq_add(q, tq_lin(bi.scale(2.0 * w.coords.dot(&a))));
                q = tq_add(q, tq_lin(bj.scale(2.0 * w.coords.dot(&a2))));
                let qa = sq(bi, bi);
                let qb = sq(bi, bj);
                let qc = sq(bj, bj);
                let sc = |t: TrigQuadratic, f: Real| TrigQuadratic {
                    k0: t.k0 * f,
                    kc: t.kc * f,
                    ks: t.ks * f,
                    kcc: t.kcc * f,
                    kcs: t.kcs * f,
                    kss: t.kss * f,
                };
                q = tq_add(q, sc(qa, a.norm_squared()));
                q = tq_add(q, sc(qb, 2.0 * a.dot(&a2)));
                q = tq_add(q, sc(qc, a2.norm_squared()));
                // −2 p0·R(θ)u = −2 [p0·R(θ)w + b_i p0·R(θ)a + b_j p0·R(θ)a'].
                let m = p0 * -2.0;
                q = tq_add(q, tq_lin(Sin::rot_dot(&w.coords, &m)));
                q = tq_add(q, bi.times(&Sin::rot_dot(&a, &m)));
                q = tq_add(q, bj.times(&Sin::rot_dot(&a2, &m)));
                let mut ths = vec![lo, hi];
                for r in tq_derivative(&q).solve() {
                    if self.in_arc(r, 1e-12) {
                        ths.push(r);
                    }
                }
                for th in ths {
                    best = best.max(q.eval(th).max(0.0).sqrt());
                }
            }
        }
        Some(best)
    }

    /// Whether the segment `a b` meets the envelope (see the module doc).
    pub fn hits_segment(&self, a: &Point2, b: &Point2) -> bool {
        self.segment_witness(a, b).is_some()
    }

    /// A caged pose touching the segment `a b`, if any.
    pub fn segment_witness(&self, a: &Point2, b: &Point2) -> Option<Witness> {
        let [lo, hi] = self.arc?;
        let tol = 1e-9 * self.scale;
        let ab = b - a;
        let len = ab.norm();
        // Ends of the arc (the whole K(θ) there).
        let ends: &[Real] = if hi - lo >= 2.0 * PI - 1e-12 {
            &[0.0]
        } else {
            &[lo, hi]
        };
        for &th in ends {
            let k = self.swept_at(th);
            if let Some(p) = segment_hits_convex(a, b, &k, tol) {
                let t = self.triangle(th)[0];
                return Some(Witness {
                    pose: Pose2 {
                        theta: th,
                        translation: t.coords,
                    },
                    point: p,
                });
            }
        }
        let arc_tol = 1e-10;
        // (1) Body vertices at double contacts on the line of S (B.4).
        if len > 0.0 {
            let m = Vector2::new(-ab.y, ab.x) / len;
            let cs = m.dot(&a.coords);
            for k in 0..3 {
                for w in &self.body {
                    let mut q = self.point_curve(k, &w.coords, &m);
                    q.k0 -= cs;
                    for th in q.solve() {
                        if !self.in_arc(th, arc_tol) {
                            continue;
                        }
                        let v = self.triangle(th)[k];
                        let x = v + rotate2(&w.coords, th);
                        let u = (x - a).dot(&ab) / (len * len);
                        if u >= -tol / len && u <= 1.0 + tol / len {
                            return Some(Witness {
                                pose: Pose2 {
                                    theta: th,
                                    translation: v.coords,
                                },
                                point: x,
                            });
                        }
                    }
                }
            }
        }
        // (2) Ends of S on body edges at double contacts, and (3) on bridges.
        for s in [a, b] {
            for k in 0..3 {
                let (i, j, da, da2) = self.dual[k];
                for (e, &(nu, off)) in self.edges.iter().enumerate() {
                    // ν·R(θ)ᵀ s − ν·τ(θ) = o: (R ν)·s = cos (ν·s) + sin (ν × s).
                    let lhs = Sin {
                        k: 0.0,
                        c: nu.dot(&s.coords),
                        s: cross2(&nu, &s.coords),
                    }
                    .add(self.b[i].scale(-nu.dot(&da)))
                    .add(self.b[j].scale(-nu.dot(&da2)));
                    for th in solve_cos_sin(lhs.c, lhs.s, off - lhs.k) {
                        if !self.in_arc(th, arc_tol) {
                            continue;
                        }
                        let v = self.triangle(th)[k];
                        let local = rotate2(&(s - v), -th);
                        let (p0, p1) = (self.body[e], self.body[(e + 1) % self.body.len()]);
                        let d = p1 - p0;
                        let u = (Point2::from(local) - p0).dot(&d) / d.norm_squared();
                        if u >= -tol / d.norm() && u <= 1.0 + tol / d.norm() {
                            return Some(Witness {
                                pose: Pose2 {
                                    theta: th,
                                    translation: v.coords,
                                },
                                point: *s,
                            });
                        }
                    }
                }
            }
            for i in 0..3 {
                let l = &self.lines[i];
                let (nu, off) = self.edges[l.edge];
                let w = s - l.robot;
                // N_i(θ)·(s − q_i) = o_i − g_i.
                for th in solve_cos_sin(nu.dot(&w), cross2(&nu, &w), off - l.offset) {
                    if !self.in_arc(th, arc_tol) {
                        continue;
                    }
                    let tri = self.triangle(th);
                    // Side i joins the vertices of pairs containing i.
                    let ks: Vec<usize> = (0..3)
                        .filter(|&k| self.dual[k].0 == i || self.dual[k].1 == i)
                        .collect();
                    let (p0, p1) = (self.body[l.edge], self.body[(l.edge + 1) % self.body.len()]);
                    let d = p1 - p0;
                    let eta = |t: &Point2| {
                        (Point2::from(rotate2(&(s - t), -th)) - p0).dot(&d) / d.norm_squared()
                    };
                    let (e0, e1) = (eta(&tri[ks[0]]), eta(&tri[ks[1]]));
                    let (emin, emax) = (e0.min(e1), e0.max(e1));
                    let slack = tol / d.norm();
                    if emax >= -slack && emin <= 1.0 + slack {
                        // The translation on the side putting s on the edge.
                        let u = if (e1 - e0).abs() > 1e-15 {
                            ((0.5f64.clamp(emin, emax) - e0) / (e1 - e0)).clamp(0.0, 1.0)
                        } else {
                            0.0
                        };
                        let t = tri[ks[0]] + (tri[ks[1]] - tri[ks[0]]) * u;
                        return Some(Witness {
                            pose: Pose2 {
                                theta: th,
                                translation: t.coords,
                            },
                            point: *s,
                        });
                    }
                }
            }
        }
        None
    }

    /// A point of the body at a caged pose (vertex 0 at θ_L), `None` when
    /// the ICS is empty.
    pub fn witness_point(&self) -> Option<Point2> {
        let [lo, _] = self.arc?;
        let t = self.triangle(lo)[0];
        Some(t + rotate2(&self.body[0].coords, lo))
    }

    /// Whether the convex polygon `poly` (world, counter-clockwise) meets
    /// the envelope: an edge meets it, or the envelope lies inside `poly`.
    pub fn hits_polygon(&self, poly: &[Point2]) -> bool {
        let Some([lo, _]) = self.arc else {
            return false;
        };
        let n = poly.len();
        if (0..n).any(|k| self.hits_segment(&poly[k], &poly[(k + 1) % n])) {
            return true;
        }
        let t = self.triangle(lo)[0];
        let p = t + rotate2(&self.body[0].coords, lo);
        point_in_convex(&p, poly)
    }
}

fn centroid(pts: &[Point2]) -> Point2 {
    let mut c = Vector2::zeros();
    for p in pts {
        c += p.coords;
    }
    Point2::from(c / pts.len() as Real)
}

/// The arc where `F ≥ 0`.
fn arc_of(f: &Sin) -> Option<[Real; 2]> {
    let r = f.c.hypot(f.s);
    if r == 0.0 {
        return (f.k >= 0.0).then_some([-PI, PI]);
    }
    let q = -f.k / r;
    if q > 1.0 {
        return None;
    }
    if q <= -1.0 {
        return Some([-PI, PI]);
    }
    let w = q.acos();
    let m = f.s.atan2(f.c);
    Some([m - w, m + w])
}

/// Whether `p` is inside the convex polygon (counter-clockwise).
pub fn point_in_convex(p: &Point2, poly: &[Point2]) -> bool {
    let n = poly.len();
    if n < 3 {
        return false;
    }
    (0..n).all(|k| cross2(&(poly[(k + 1) % n] - poly[k]), &(p - poly[k])) >= 0.0)
}

/// A point where the segment `a b` meets the convex polygon `k` (within
/// `tol`), if any.
pub fn segment_hits_convex(a: &Point2, b: &Point2, k: &[Point2], tol: Real) -> Option<Point2> {
    if point_in_convex(a, k) {
        return Some(*a);
    }
    if point_in_convex(b, k) {
        return Some(*b);
    }
    let n = k.len();
    for e in 0..n {
        let (c, d) = (k[e], k[(e + 1) % n]);
        if ics_core::geometry::segment_segment_distance2(a, b, &c, &d) <= tol {
            return Some(closest_on_segment(a, b, &c, &d));
        }
    }
    None
}

fn closest_on_segment(a: &Point2, b: &Point2, c: &Point2, d: &Point2) -> Point2 {
    // The point of a b nearest to the segment c d (sampled at the ends and
    // the feet, enough for a witness).
    let foot = |p: &Point2, s: &Point2, t: &Point2| {
        let e = t - s;
        let u = ((p - s).dot(&e) / e.norm_squared().max(1e-300)).clamp(0.0, 1.0);
        s + e * u
    };
    let cands = [*a, *b, foot(c, a, b), foot(d, a, b)];
    *cands
        .iter()
        .min_by(|x, y| {
            let dx = (foot(x, c, d) - *x).norm();
            let dy = (foot(y, c, d) - *y).norm();
            dx.total_cmp(&dy)
        })
        .unwrap_or(a)
}

/// Lemma 9 (Appendix A.3): with robots at `q1`, `q2` (world) touching the
/// polygon-frame lines `l1`, `l2` (`n·p = g`), the line `n_a·p = g_a` of the
/// rotating polygon stays tangent to a fixed circle. Returns its centre and
/// radius. The proof: the point `X = L_1 ∩ L_2` of the polygon runs on the
/// circle through `q1, q2` seen under the constant angle between the lines
/// (inscribed angle), turning by 2θ when the polygon turns by θ; the
/// distance from the line `L_a` to the reflection of that motion is then
/// constant.
pub fn lemma9_circle(
    q1: &Point2,
    l1: (&Vector2, Real),
    q2: &Point2,
    l2: (&Vector2, Real),
    la: (&Vector2, Real),
) -> Option<(Point2, Real)> {
    // The line L_a at orientation θ under the double contact: polygon pose
    // (θ, t(θ)) with N_1·(q1 − t) = g1, N_2·(q2 − t) = g2. Sample three
    // orientations and fit the circle tangent to the three lines, which is
    // then checked to be the same at any θ by the caller (the tests do).
    let line_at = |th: Real| -> Option<(Vector2, Real)> {
        let n1 = rotate2(l1.0, th);
        let n2 = rotate2(l2.0, th);
        let det = cross2(&n1, &n2);
        if det.abs() < 1e-14 {
            return None;
        }
        let b1 = n1.dot(&q1.coords) - l1.1;
        let b2 = n2.dot(&q2.coords) - l2.1;
        let t = Vector2::new((b1 * n2.y - b2 * n1.y) / det, (n1.x * b2 - n2.x * b1) / det);
        let na = rotate2(la.0, th);
        // World line: N_a·(x − t) = g_a.
        Some((na, la.1 + na.dot(&t)))
    };
    // A line N(θ)·x = c(θ) tangent to circle (C, ρ) has c(θ) = N(θ)·C + ρ;
    // c(θ) − N(θ)·C is constant: three samples give C and ρ linearly.
    let ths = [-0.3, 0.1, 0.45];
    let mut rows = Vec::new();
    for th in ths {
        rows.push(line_at(th)?);
    }
    // Unknowns (Cx, Cy, ρ): N·C + ρ = c.
    let m = ics_core::math::Matrix3::new(
        rows[0].0.x,
        rows[0].0.y,
        1.0,
        rows[1].0.x,
        rows[1].0.y,
        1.0,
        rows[2].0.x,
        rows[2].0.y,
        1.0,
    );
    let rhs = ics_core::math::Vector3::new(rows[0].1, rows[1].1, rows[2].1);
    let x = m.lu().solve(&rhs)?;
    Some((Point2::new(x[0], x[1]), x[2]))
}
