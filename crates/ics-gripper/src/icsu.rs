//! In-hand manipulation with continuous pin heights (thesis §4.5): the ICS
//! union (ICSU) of a pin triple and planning over pin triples.
//!
//! The pins are driven by stepper motors, so their heights are continuous.
//! For a pin triple `t` (three plate holes on three faces, pin 1 at the
//! origin) the relative heights `η = (h₂ − h₁, h₃ − h₁)` are free; the
//! immobilizing orientation θ₀ does not depend on them (§4.3.1.2), and the
//! immobilizing position is affine in η (§4.3.2.3).
//!
//! **The polygon P(θ_g) of §4.5, in closed form.** Write each critical
//! sinusoid (4.9) of the triple as `σ_k = f_k(δ', θ) + g_k(η)` with
//! `δ' = δ − B(η)` the opening measured from the contact sinusoid's offset:
//! `f_k = K_c cos θ + K_s sin θ + K_δ δ'` does not depend on η and `g_k` is
//! affine in η. In `(θ, δ')` the contact sinusoid `δ' = −A cos(θ − θ₀)` is
//! fixed, and the opening span `δ* − δ₀` reaches `D` exactly when no σ_k is
//! negative on the region `R_D = {−A cos(θ − θ₀) ≤ δ' ≤ D − A}`, i.e. when
//! `g_k(η) ≥ γ_k(D) = −min_{R_D} f_k` for every k — one half-plane in η per
//! critical sinusoid (the thesis's "range monotonicity"). The orientation θ
//! lies in the orientation range at δ* exactly when the span is at least
//! `D(θ) = A (1 − cos(θ − θ₀))`. Hence
//!
//! `P(θ) = {η admissible : g_k(η) ≥ γ_k(D(θ)) for all k}`,
//!
//! a convex polygon, where *admissible* adds the checks of a grasp that do
//! not involve the faces' edges: the plate's reaction inside the bottom face
//! (affine in η), the tips above the plate (affine), and the pins' stroke
//! `max h − min h ≤ (H − 1)·step`. At θ = θ₀ (D = 0) the constraints say
//! that the contacts lie in their faces: `P(θ₀)` is the set of continuous
//! heights that immobilize, and its image under the affine map to `(x, y)`
//! is the polygon `Q` of immobilizing configurations of the triple.
//!
//! **P_xy(θ) ⊂ ICSU.** For η ∈ P(θ), the three-contact configuration of
//! the triple at orientation θ — `C_i(x, y, θ, δ) = 0` for the three pins, a
//! linear system in `(x, y, δ)` affine in η — lies in the maximum ICS of
//! `(t, η)`: it is in `V(δ_E(θ))` and `δ_E(θ) ≤ δ*(η)`. `P_xy(θ)` is its
//! image, a convex polygon inside the ICSU `𝒯_{θ,t}` of §4.5.
//!
//! **Planning (§4.5).** One node per pin triple placed on the plate. A
//! *switch* `A → B` exists when an immobilizing configuration of `A` lies in
//! `P_xy^B(θ_A)`: the part, immobilized there by `A`, is captured by `B`'s
//! pins at the heights of the witness and pushed to `B`'s immobilizing
//! configuration when the jaws close. Within a node the part is moved
//! between immobilizing configurations by small height changes, each step
//! captured by the next ([`IcsuGraph::translate`]). Every capture of a plan
//! is re-checked with [`GraspIcs::from_pins`] when the plan is expanded.

use crate::enumerate::for_each_candidate;
use crate::frame::Quadruple;
use crate::ics::{pin_geometry, GraspIcs};
use crate::params::{GripperParams, Pruning};
use crate::reach::Digraph;
use ics_core::geometry::HalfPlane2;
use ics_core::geometry::{clip_polygon, convex_hull2, polygon_from_halfplanes, ConvexPolyhedron};
use ics_core::math::{wrap_angle, Matrix2, Matrix3, Point2, Real, Vector2, Vector3};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// An affine function `c + a · η` of the relative heights.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Affine2 {
    /// Constant.
    pub c: Real,
    /// Gradient.
    pub a: [Real; 2],
}

impl Affine2 {
    /// Value at η.
    pub fn eval(&self, eta: &Point2) -> Real {
        self.c + self.a[0] * eta.x + self.a[1] * eta.y
    }
    pub(crate) fn from_samples(v0: Real, v2: Real, v3: Real) -> Self {
        Affine2 {
            c: v0,
            a: [v2 - v0, v3 - v0],
        }
    }
    /// The half-plane `self(η) ≥ lo`, `None` when it is all of R² (`Some`
    /// of an empty marker when it is empty).
    pub(crate) fn at_least(&self, lo: Real) -> Option<Result<HalfPlane2, ()>> {
        let n = Vector2::new(self.a[0], self.a[1]);
        let len = n.norm();
        if len <= 1e-13 * (1.0 + self.c.abs()) {
            return if self.c >= lo { None } else { Some(Err(())) };
        }
        Some(Ok(HalfPlane2::new(n, lo - self.c)))
    }
}

/// A critical sinusoid (4.9) split as `f(δ', θ) + g(η)`, `δ' = δ − B(η)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearCritical {
    /// Coefficient of cos θ.
    pub kc: Real,
    /// Coefficient of sin θ.
    pub ks: Real,
    /// Coefficient of δ'.
    pub kd: Real,
    /// The η-dependent constant.
    pub g: Affine2,
}

impl LinearCritical {
    /// `γ(D) = −min f` over `R_D = {−A cos(θ − θ₀) ≤ δ' ≤ D − A}`.
    pub fn gamma(&self, amplitude: Real, theta0: Real, d: Real) -> Real {
        let half = arc_half_width(amplitude, d);
        let m = if self.kd >= 0.0 {
            // Lower boundary: kc cos θ + ks sin θ − kd A cos(θ − θ₀).
            let (s0, c0) = theta0.sin_cos();
            let p = self.kc - self.kd * amplitude * c0;
            let q = self.ks - self.kd * amplitude * s0;
            min_sinusoid_on_arc(p, q, theta0, half)
        } else {
            min_sinusoid_on_arc(self.kc, self.ks, theta0, half) + self.kd * (d - amplitude)
        };
        -m
    }
}

/// Half-width of the arc `cos(θ − θ₀) ≥ 1 − D/A` (π: the whole circle).
fn arc_half_width(amplitude: Real, d: Real) -> Real {
    if amplitude <= 0.0 || d >= 2.0 * amplitude {
        return PI;
    }
    (1.0 - d.max(0.0) / amplitude).clamp(-1.0, 1.0).acos()
}

/// `min p cos θ + q sin θ` over `|θ − c| ≤ half`.
fn min_sinusoid_on_arc(p: Real, q: Real, c: Real, half: Real) -> Real {
    let r = p.hypot(q);
    let f = |t: Real| p * t.cos() + q * t.sin();
    if half >= PI {
        return -r;
    }
    let mut m = f(c - half).min(f(c + half));
    let at = q.atan2(p) + PI; // the unconstrained minimum
    if wrap_angle(at - c).abs() <= half {
        m = m.min(-r);
    }
    m
}

/// Fixed relative heights of a triple with the openings of their maximum
/// ICS (thesis, and the model's, which is certified by [`crate::exact`]
/// for the exact model).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeightSample {
    /// The relative heights η.
    pub eta: Point2,
    /// The contact sinusoid's offset B(η) (δ₀ = B − A).
    pub offset: Real,
    /// The thesis model's δ*.
    pub thesis: Real,
    /// The model's opening (≥ `thesis`).
    pub opening: Real,
}

/// The height-independent part of a triple's geometry: θ₀, the contact
/// sinusoid's amplitude and offset `B(η)`, and the critical sinusoids split
/// as `f_k(δ', θ) + g_k(η)`.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct TripleGeometry {
    pub theta0: Real,
    pub amplitude: Real,
    pub offset: Affine2,
    pub critical: Vec<LinearCritical>,
}

impl TripleGeometry {
    /// From three evaluations of [`pin_geometry`] (everything is affine in
    /// the heights); `None` for a degenerate triple.
    pub fn new(q: &Quadruple, pos: &[[Real; 2]; 3], params: &GripperParams) -> Option<Self> {
        let geo = |h: [Real; 3]| pin_geometry(q, pos, &h);
        let (_, _, s0, c0) = geo([0.0, 0.0, 0.0]);
        let (_, _, s2, c2) = geo([0.0, 1.0, 0.0]);
        let (_, _, s3, c3) = geo([0.0, 0.0, 1.0]);
        if s0.amplitude <= 1e-12 * params.pitch {
            return None;
        }
        let critical = (0..c0.len())
            .map(|k| {
                let kd = c0[k].kd;
                LinearCritical {
                    kc: c0[k].kc,
                    ks: c0[k].ks,
                    kd,
                    g: Affine2::from_samples(
                        c0[k].k0 + kd * s0.offset,
                        c2[k].k0 + kd * s2.offset,
                        c3[k].k0 + kd * s3.offset,
                    ),
                }
            })
            .collect();
        Some(TripleGeometry {
            theta0: s0.theta0(),
            amplitude: s0.amplitude,
            offset: Affine2::from_samples(s0.offset, s2.offset, s3.offset),
            critical,
        })
    }
}

/// The fraction of a triple's largest span below which heights are not
/// used to move the part ([`PinTriple::robust`]).
pub const ROBUST: Real = 0.0;

/// The smallest thesis span (× the pitch) of the heights a triple uses to
/// move the part: regions thinner than this are beyond an actuator's
/// precision, and triples that never reach it are not used.
pub const MIN_SPAN: Real = 0.02;

/// The grid of extra height samples of the triples that are hard to enter
/// ([`PinTriple::densify`], [`IcsuGraph::build`]): `DENSE_GRID ×
/// DENSE_GRID` cells over the robust heights.
pub const DENSE_GRID: usize = 12;

/// One pin triple with continuous heights (§4.5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PinTriple {
    /// Index of the quadruple in [`IcsuGraph::quadruples`].
    pub quadruple: usize,
    /// The bottom face.
    pub bottom_face: usize,
    /// The faces of pins 1, 2, 3.
    pub pin_faces: [usize; 3],
    /// `[column, row]` of the pins, pin 1 at the origin.
    pub cells: [[i64; 2]; 3],
    /// Immobilizing orientation θ₀ (independent of the heights).
    pub theta0: Real,
    /// Amplitude A of the contact sinusoid.
    pub amplitude: Real,
    /// The contact sinusoid's offset `B(η)` (δ₀ = B − A).
    pub offset: Affine2,
    /// The critical sinusoids.
    pub critical: Vec<LinearCritical>,
    /// Admissibility constraints in η (plate reaction, tips, stroke).
    pub admissible: Vec<HalfPlane2>,
    /// `P(θ₀)`: the immobilizing relative heights (counter-clockwise).
    pub heights: Vec<Point2>,
    /// The *robust* immobilizing heights: those of `heights` whose thesis
    /// span is at least [`ROBUST`] × `span_max` and [`MIN_SPAN`] × the
    /// pitch (counter-clockwise). The
    /// part is moved within a triple only through them, so that every step
    /// of a translation advances by a bounded amount.
    pub robust: Vec<Point2>,
    /// The image `Q` of `robust`: the immobilizing `(x, y)` at θ₀ used as
    /// the triple's configurations (pin 1 at the origin, counter-clockwise).
    pub configs: Vec<Point2>,
    /// The largest opening span `δ* − δ₀` over the immobilizing heights
    /// (capped at 2A, where the orientation range is the whole circle).
    pub span_max: Real,
    /// Half-width of the widest orientation range (π: whole circle).
    pub half_range: Real,
    /// Heights with whole-slice capture regions (the centre of `P(θ₀)` and
    /// points half-way to its vertices, then the [`PinTriple::densify`]
    /// grid for triples that are hard to enter).
    pub samples: Vec<HeightSample>,
    /// How many of the last `samples` were added by [`PinTriple::densify`].
    #[serde(default)]
    pub densified: usize,
}

impl PinTriple {
    /// The triple of `cells` on quadruple `q`, or `None` when no continuous
    /// heights immobilize the part (or the triple is degenerate).
    pub fn new(
        qi: usize,
        q: &Quadruple,
        cells: [[i64; 2]; 3],
        params: &GripperParams,
    ) -> Option<Self> {
        let pos = cells_pos(&cells, params);
        let TripleGeometry {
            theta0,
            amplitude,
            offset,
            critical,
        } = TripleGeometry::new(q, &pos, params)?;
        let s0_offset = offset.c;
        let (s2_offset, s3_offset) = (offset.c + offset.a[0], offset.c + offset.a[1]);
        // Admissibility: plate reaction, tips, stroke.
        let mut admissible = Vec::new();
        let stroke = (params.heights as Real - 1.0) * params.height_step;
        for (n, o) in [
            (Vector2::new(-1.0, 0.0), -stroke),
            (Vector2::new(1.0, 0.0), -stroke),
            (Vector2::new(0.0, -1.0), -stroke),
            (Vector2::new(0.0, 1.0), -stroke),
            (Vector2::new(1.0, -1.0), -stroke),
            (Vector2::new(-1.0, 1.0), -stroke),
        ] {
            admissible.push(HalfPlane2::new(n, o));
        }
        // δ₀(η) − h_i ≥ r for the three tips (h = (0, η₂, η₃)).
        let d0 = Affine2::from_samples(
            s0_offset - amplitude,
            s2_offset - amplitude,
            s3_offset - amplitude,
        );
        for g in [
            d0,
            Affine2 {
                c: d0.c,
                a: [d0.a[0] - 1.0, d0.a[1]],
            },
            Affine2 {
                c: d0.c,
                a: [d0.a[0], d0.a[1] - 1.0],
            },
        ] {
            match g.at_least(params.pin_radius) {
                None => {}
                Some(Ok(h)) => admissible.push(h),
                Some(Err(())) => return None,
            }
        }
        // Plate reaction (centre of pressure) inside the bottom face.
        let cop = |h: [Real; 3]| -> Option<Point2> {
            let ics = GraspIcs::from_pins(q, &pos, &h)?;
            let v = ics.vertices(ics.delta0, ics.theta0)[0];
            let (s, c) = theta0.sin_cos();
            let mut torque = Vector3::zeros();
            for i in 0..3 {
                let d = Vector2::new(pos[i][0] - v.x, pos[i][1] - v.y);
                let uv = Vector2::new(c * d.x + s * d.y, -s * d.x + c * d.y);
                let p = Vector3::new(uv.x, uv.y, q.pins[i].height(uv.x, uv.y));
                torque += p.cross(&q.pins[i].normal) * q.mu[i];
            }
            Some(Point2::new(torque.y, -torque.x))
        };
        let (p0, p2, p3) = (
            cop([0.0, 0.0, 0.0])?,
            cop([0.0, 1.0, 0.0])?,
            cop([0.0, 0.0, 1.0])?,
        );
        for h in &q.bottom.halfplanes {
            let f = |p: &Point2| h.signed_distance(p);
            let g = Affine2::from_samples(f(&p0), f(&p2), f(&p3));
            match g.at_least(0.0) {
                None => {}
                Some(Ok(hp)) => admissible.push(hp),
                Some(Err(())) => return None,
            }
        }
        let mut t = PinTriple {
            quadruple: qi,
            bottom_face: q.bottom_face(),
            pin_faces: q.pin_faces(),
            cells,
            theta0,
            amplitude,
            offset,
            critical,
            admissible,
            heights: Vec::new(),
            robust: Vec::new(),
            configs: Vec::new(),
            span_max: 0.0,
            half_range: 0.0,
            samples: Vec::new(),
            densified: 0,
        };
        let base = polygon_from_halfplanes(&t.admissible, 2.0 * stroke + 1.0);
        if base.len() < 3 {
            return None;
        }
        let heights = t.clip_span(&base, 0.0);
        if polygon_area(&heights) <= 1e-12 * (1.0 + stroke * stroke) {
            return None;
        }
        t.heights = heights;
        // Largest span with a non-empty P(D), D ≤ 2A, by bisection.
        let nonempty = |d: Real| t.clip_span(&t.heights, d).len() >= 3;
        let (mut lo, mut hi) = (0.0, 2.0 * amplitude);
        if nonempty(hi) {
            lo = hi;
        } else {
            for _ in 0..40 {
                let mid = 0.5 * (lo + hi);
                if nonempty(mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        }
        t.span_max = lo;
        t.half_range = arc_half_width(amplitude, hi.min(2.0 * amplitude).max(lo));
        t.robust = t.clip_span(
            &t.heights,
            (ROBUST * t.span_max).max(MIN_SPAN * params.pitch),
        );
        if t.robust.len() < 3 {
            return None;
        }
        let (x0, x1) = t.contact_map(q, &pos, theta0)?;
        // Counter-clockwise whatever the sign of the map's determinant.
        let mapped: Vec<Point2> = t.robust.iter().map(|e| x0 + x1 * e.coords).collect();
        t.configs = convex_hull2(&mapped, 0.0);
        if t.configs.len() < 3 {
            return None;
        }
        let c = Point2::from(
            t.robust.iter().fold(Vector2::zeros(), |a, p| a + p.coords) / t.robust.len() as Real,
        );
        let mut etas = vec![c];
        etas.extend(
            t.robust
                .iter()
                .map(|v| Point2::from((v.coords + c.coords) * 0.5)),
        );
        for eta in etas {
            if let Some(ics) = GraspIcs::from_pins(q, &pos, &[0.0, eta.x, eta.y]) {
                t.samples.push(HeightSample {
                    eta,
                    offset: ics.sinusoid.offset,
                    thesis: ics.delta_star,
                    opening: ics.delta_star,
                });
            }
        }
        Some(t)
    }

    /// Raise the samples' openings with the exact model and widen the
    /// orientation range accordingly.
    pub fn certify_samples(
        &mut self,
        q: &Quadruple,
        params: &GripperParams,
        exact: &crate::exact::ExactModel,
    ) {
        let pos = cells_pos(&self.cells, params);
        for s in &mut self.samples {
            let h = [0.0, s.eta.x, s.eta.y];
            if let Some(ics) = GraspIcs::from_pins(q, &pos, &h) {
                s.opening = exact.certified_opening(q, &pos, &h, &ics, 4);
                let span = s.opening - (s.offset - self.amplitude);
                self.half_range = self.half_range.max(arc_half_width(self.amplitude, span));
            }
        }
    }

    /// Add height samples on an `n × n` grid over the robust heights
    /// (the grid's cell centres inside them), with openings certified by
    /// the exact model, and widen the orientation range accordingly: more
    /// whole slices `T(δ, θ)` of the ICSU to capture the part with
    /// (issue 14, [`DENSE_GRID`]). The existing samples are kept.
    pub fn densify(
        &mut self,
        q: &Quadruple,
        params: &GripperParams,
        exact: &crate::exact::ExactModel,
        n: usize,
    ) {
        let pos = cells_pos(&self.cells, params);
        let (mut x0, mut x1, mut y0, mut y1) = (
            Real::INFINITY,
            Real::NEG_INFINITY,
            Real::INFINITY,
            Real::NEG_INFINITY,
        );
        for p in &self.robust {
            x0 = x0.min(p.x);
            x1 = x1.max(p.x);
            y0 = y0.min(p.y);
            y1 = y1.max(p.y);
        }
        let m = self.robust.len();
        for i in 0..n {
            for j in 0..n {
                let eta = Point2::new(
                    x0 + (x1 - x0) * (i as Real + 0.5) / n as Real,
                    y0 + (y1 - y0) * (j as Real + 0.5) / n as Real,
                );
                let inside = (0..m).all(|k| {
                    let (a, b) = (self.robust[k], self.robust[(k + 1) % m]);
                    (b - a).perp(&(eta - a)) > 0.0
                });
                if !inside {
                    continue;
                }
                let h = [0.0, eta.x, eta.y];
                let Some(ics) = GraspIcs::from_pins(q, &pos, &h) else {
                    continue;
                };
                let opening = exact.certified_opening(q, &pos, &h, &ics, 4);
                let span = opening - ics.delta0;
                self.half_range = self.half_range.max(arc_half_width(self.amplitude, span));
                self.samples.push(HeightSample {
                    eta,
                    offset: ics.sinusoid.offset,
                    thesis: ics.delta_star,
                    opening,
                });
                self.densified += 1;
            }
        }
    }

    /// `D(θ) = A (1 − cos(θ − θ₀))`: the span that puts θ in the
    /// orientation range.
    pub fn span_needed(&self, theta: Real) -> Real {
        self.amplitude * (1.0 - (theta - self.theta0).cos())
    }

    /// The immobilizing heights whose thesis span `δ* − δ₀` is at least
    /// `d`: `P(θ₀)` clipped by `g_k(η) ≥ γ_k(d)` (the closed form of the
    /// module documentation).
    pub fn span_polygon(&self, d: Real) -> Vec<Point2> {
        self.clip_span(&self.heights, d)
    }

    /// Clip a polygon of η by the critical constraints `g_k ≥ γ_k(D)`.
    fn clip_span(&self, poly: &[Point2], d: Real) -> Vec<Point2> {
        let mut p = poly.to_vec();
        for c in &self.critical {
            match c.g.at_least(c.gamma(self.amplitude, self.theta0, d)) {
                None => {}
                Some(Ok(h)) => p = clip_polygon(&p, &h),
                Some(Err(())) => return Vec::new(),
            }
            if p.len() < 3 {
                return Vec::new();
            }
        }
        dedup_polygon(p)
    }

    /// `P(θ)`: the relative heights whose maximum ICS, with the fraction
    /// `margin` of its span kept in reserve, contains orientation θ (empty
    /// when none).
    pub fn heights_at(&self, theta: Real, margin: Real) -> Vec<Point2> {
        let d = self.span_needed(theta) / (1.0 - margin);
        if d > self.span_max + 1e-12 {
            return Vec::new();
        }
        // Within the robust heights, so that the part can move on.
        self.clip_span(&self.robust, d)
    }

    /// The affine map η ↦ `(x, y)` of the three-contact configuration at
    /// orientation θ: `(x0, X1)` with `(x, y) = x0 + X1 η`.
    pub fn contact_map(
        &self,
        q: &Quadruple,
        pos: &[[Real; 2]; 3],
        theta: Real,
    ) -> Option<(Point2, Matrix2)> {
        let mut m = Matrix3::zeros();
        let mut b0 = Vector3::zeros();
        for i in 0..3 {
            let p = &q.pins[i];
            let (s, c) = (theta + p.alpha).sin_cos();
            m[(i, 0)] = c;
            m[(i, 1)] = s;
            m[(i, 2)] = p.d;
            b0[i] = c * pos[i][0] + s * pos[i][1] + p.d * p.c;
        }
        let inv = m.try_inverse()?;
        let x = inv * b0;
        let c2 = inv * Vector3::new(0.0, q.pins[1].d, 0.0);
        let c3 = inv * Vector3::new(0.0, 0.0, q.pins[2].d);
        Some((Point2::new(x.x, x.y), Matrix2::new(c2.x, c3.x, c2.y, c3.y)))
    }

    /// The absolute tip offsets (lengths; the lowest pin at 0) and the lift
    /// added to the relative solution (`h = (0, η₂, η₃) + lift`).
    pub fn absolute(&self, eta: &Point2) -> ([Real; 3], Real) {
        let lift = -(0.0f64.min(eta.x).min(eta.y));
        ([lift, eta.x + lift, eta.y + lift], lift)
    }
}

/// A polygon without repeated consecutive vertices (clipping leaves them).
pub(crate) fn dedup_polygon(p: Vec<Point2>) -> Vec<Point2> {
    let scale = 1.0 + p.iter().map(|v| v.coords.norm()).fold(0.0, Real::max);
    let mut out: Vec<Point2> = Vec::with_capacity(p.len());
    for v in p {
        if out.last().is_none_or(|l| (v - l).norm() > 1e-12 * scale) {
            out.push(v);
        }
    }
    while out.len() > 1 && (out[0] - out[out.len() - 1]).norm() <= 1e-12 * scale {
        out.pop();
    }
    out
}

/// Plate positions (world units) of a triple's pins.
pub(crate) fn cells_pos(cells: &[[i64; 2]; 3], params: &GripperParams) -> [[Real; 2]; 3] {
    cells.map(|c| [c[0] as Real * params.pitch, c[1] as Real * params.pitch])
}

fn polygon_area(p: &[Point2]) -> Real {
    let n = p.len();
    if n < 3 {
        return 0.0;
    }
    (0..n)
        .map(|i| {
            let (a, b) = (p[i], p[(i + 1) % n]);
            a.x * b.y - a.y * b.x
        })
        .sum::<Real>()
        * 0.5
}

/// How a capture piece's heights are found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PieceHeights {
    /// `P_xy(θ)`: the heights are the affine preimage of the point; the
    /// opening is the thesis's δ* for them.
    Map,
    /// A slice `T(δ, θ)` at fixed heights η and opening δ.
    Fixed(Point2, Real),
}

/// The vertices of `T(δ, θ)` for three pin lines.
fn triangle_vertices(lines: &[crate::ics::PinLine; 3], delta: Real, theta: Real) -> [Point2; 3] {
    let hp = [0, 1, 2].map(|i| lines[i].halfplane(theta, delta));
    let meet = |a: &HalfPlane2, b: &HalfPlane2| {
        let det = a.normal.x * b.normal.y - a.normal.y * b.normal.x;
        Point2::new(
            (a.offset * b.normal.y - b.offset * a.normal.y) / det,
            (a.normal.x * b.offset - b.normal.x * a.offset) / det,
        )
    };
    [
        meet(&hp[0], &hp[1]),
        meet(&hp[0], &hp[2]),
        meet(&hp[1], &hp[2]),
    ]
}

/// A node of the ICSU graph: a pin triple with pin 1 at plate cell `cell`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct IcsuNode {
    /// Index into [`IcsuGraph::triples`], or, from `triples.len()` on, into
    /// [`IcsuGraph::cages`] (offset by `triples.len()`).
    pub triple: u32,
    /// Plate cell `[column, row]` of pin 1.
    pub cell: [i32; 2],
}

/// Sizes and timings of an ICSU graph.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct IcsuStats {
    /// Pin-position triples examined (from the grasp planner's pruning).
    pub candidates: usize,
    /// Triples with immobilizing continuous heights.
    pub triples: usize,
    /// Nodes (triples placed on the plate).
    pub nodes: usize,
    /// Switches (edges), caged moves' halves included.
    pub edges: usize,
    /// Cages (pin triples without immobilizing heights, used only to cage).
    pub cages: usize,
    /// Cage nodes (cages placed on the plate; waypoints of caged moves).
    pub cage_nodes: usize,
    /// Ordered pairs of triples examined (θ of the first inside the widest
    /// orientation range of the second).
    pub triple_pairs: usize,
    /// Seconds spent building the triples.
    pub triple_seconds: Real,
    /// Seconds spent finding the switches.
    pub edge_seconds: Real,
}

/// The graph over pin triples of §4.5.
#[derive(Clone, Debug)]
pub struct IcsuGraph {
    /// Gripper parameters.
    pub params: GripperParams,
    /// The face quadruples.
    pub quadruples: Vec<Quadruple>,
    /// The triples.
    pub triples: Vec<PinTriple>,
    /// The cages (caged moves, [`crate::caged`]); empty unless requested.
    pub cages: Vec<crate::caged::CageTriple>,
    /// The nodes.
    pub nodes: Vec<IcsuNode>,
    pub(crate) first_node: Vec<usize>,
    pub(crate) shifts: Vec<([i64; 2], [i64; 2])>,
    /// The model of the regions of the height samples.
    pub model: crate::exact::IcsModel,
    /// The fraction of every opening span kept in reserve (as in
    /// [`crate::CaptureGraph::margin`]).
    pub margin: Real,
    /// Switches.
    pub graph: Digraph,
    /// Sizes and timings.
    pub stats: IcsuStats,
}

/// A capture witnessed by continuous heights: the part at `config`
/// (orientation θ of the previous triple) is inside the maximum ICS of
/// `node` with relative heights `eta`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Capture {
    /// The capturing node.
    pub node: usize,
    /// Its relative heights.
    pub eta: Point2,
    /// The opening (relative to pin 1's height 0) at which the pins are set.
    pub opening: Real,
    /// The captured configuration `(x, y, θ)`.
    pub config: [Real; 3],
}

impl IcsuGraph {
    /// Build the triples of `part` and the switches between them.
    pub fn build(
        part: &ConvexPolyhedron,
        params: &GripperParams,
        model: crate::exact::IcsModel,
        margin: Real,
        cages: bool,
        progress: &(dyn Fn(usize) + Sync),
    ) -> Self {
        let never = AtomicBool::new(false);
        match Self::build_cancellable(part, params, model, margin, cages, progress, &never) {
            Some(g) => g,
            None => unreachable!("a build whose cancel flag is never set completes"),
        }
    }

    /// [`IcsuGraph::build`] that stops early, returning `None`, once
    /// `cancel` is set (checked by every parallel work item of each stage:
    /// the triples of a face quadruple, a triple's certificates, a pair of
    /// triples' switches).
    #[allow(clippy::too_many_arguments)]
    pub fn build_cancellable(
        part: &ConvexPolyhedron,
        params: &GripperParams,
        model: crate::exact::IcsModel,
        margin: Real,
        cages: bool,
        progress: &(dyn Fn(usize) + Sync),
        cancel: &AtomicBool,
    ) -> Option<Self> {
        let stop = || cancel.load(Ordering::Relaxed);
        let t0 = Instant::now();
        let nf = part.face_count();
        let mut quads = Vec::new();
        for f in 0..nf {
            let others: Vec<usize> = (0..nf).filter(|&g| g != f).collect();
            for i in 0..others.len() {
                for j in (i + 1)..others.len() {
                    for k in (j + 1)..others.len() {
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
        type Found = (Vec<PinTriple>, Vec<crate::caged::CageTriple>, usize);
        let done = std::sync::atomic::AtomicUsize::new(0);
        let per: Vec<Found> = quads
            .par_iter()
            .enumerate()
            .map(|(qi, q)| {
                let mut out = Vec::new();
                let mut cg = Vec::new();
                let mut n = 0;
                if stop() {
                    return (out, cg, n);
                }
                for_each_candidate(part, q, params, Pruning::Full, |cells| {
                    n += 1;
                    if let Some(t) = PinTriple::new(qi, q, cells, params) {
                        out.push(t);
                    } else if cages {
                        cg.extend(crate::caged::CageTriple::new(qi, q, cells, params));
                    }
                });
                progress(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
                (out, cg, n)
            })
            .collect();
        if stop() {
            return None;
        }
        let candidates = per.iter().map(|p| p.2).sum();
        let mut triples: Vec<PinTriple> = Vec::new();
        let mut cage_list: Vec<crate::caged::CageTriple> = Vec::new();
        for (t, c, _) in per {
            triples.extend(t);
            cage_list.extend(c);
        }
        let exact = match model {
            crate::exact::IcsModel::Thesis => None,
            crate::exact::IcsModel::Exact => crate::exact::ExactModel::new(part, params),
        };
        if let Some(m) = &exact {
            triples.par_iter_mut().for_each(|t| {
                if !stop() {
                    t.certify_samples(&quads[t.quadruple], params, m)
                }
            });
        }
        if stop() {
            return None;
        }
        let triple_seconds = t0.elapsed().as_secs_f64();
        let k = params.grid as i64;
        let mut nodes = Vec::new();
        let mut first_node = Vec::new();
        let mut shifts = Vec::new();
        let unit_cells: Vec<[[i64; 2]; 3]> = triples
            .iter()
            .map(|t| t.cells)
            .chain(cage_list.iter().map(|c| c.cells))
            .collect();
        for (ti, &c) in unit_cells.iter().enumerate() {
            first_node.push(nodes.len());
            let (c0, c1) = (
                c.iter().map(|v| v[0]).min().expect("3"),
                c.iter().map(|v| v[0]).max().expect("3"),
            );
            let (r0, r1) = (
                c.iter().map(|v| v[1]).min().expect("3"),
                c.iter().map(|v| v[1]).max().expect("3"),
            );
            let sx = [-c0, k - 1 - c1];
            let sy = [-r0, k - 1 - r1];
            shifts.push((sx, sy));
            for y in sy[0]..=sy[1] {
                for x in sx[0]..=sx[1] {
                    nodes.push(IcsuNode {
                        triple: ti as u32,
                        cell: [x as i32, y as i32],
                    });
                }
            }
        }
        first_node.push(nodes.len());
        let mut g = IcsuGraph {
            params: *params,
            quadruples: quads,
            triples,
            cages: cage_list,
            nodes,
            first_node,
            shifts,
            model: if exact.is_some() {
                model
            } else {
                crate::exact::IcsModel::Thesis
            },
            margin,
            graph: Digraph::default(),
            stats: IcsuStats::default(),
        };
        let t1 = Instant::now();
        let (mut edges, mut pairs) = g.switches(None, cancel);
        if stop() {
            return None;
        }
        if let Some(m) = &exact {
            // Triples that are hard to enter get more certified samples,
            // and the switches into them are sought again.
            let weak = g.weak_triples(&edges);
            if !weak.is_empty() {
                let quads = &g.quadruples;
                let mut densified: Vec<(usize, PinTriple)> = weak
                    .par_iter()
                    .map(|&t| {
                        let mut tr = g.triples[t].clone();
                        if !stop() {
                            tr.densify(&quads[tr.quadruple], params, m, DENSE_GRID);
                        }
                        (t, tr)
                    })
                    .collect();
                for (t, tr) in densified.drain(..) {
                    g.triples[t] = tr;
                }
                let mut is_weak = vec![false; g.triples.len()];
                for &t in &weak {
                    is_weak[t] = true;
                }
                let (more, n) = g.switches(Some(&is_weak), cancel);
                if stop() {
                    return None;
                }
                edges.extend(more);
                edges.sort_unstable();
                edges.dedup();
                pairs += n;
            }
        }
        if !g.cages.is_empty() {
            edges.extend(g.cage_edges());
        }
        g.graph = Digraph::from_edges(g.nodes.len(), &edges);
        let cage_nodes = g.nodes.len() - g.first_node[g.triples.len()];
        g.stats = IcsuStats {
            candidates,
            triples: g.triples.len(),
            nodes: g.nodes.len() - cage_nodes,
            edges: g.graph.edge_count(),
            cages: g.cages.len(),
            cage_nodes,
            triple_pairs: pairs,
            triple_seconds,
            edge_seconds: t1.elapsed().as_secs_f64(),
        };
        Some(g)
    }

    fn pos(&self, t: usize) -> [[Real; 2]; 3] {
        cells_pos(&self.triples[t].cells, &self.params)
    }

    /// Whether node `n` is a cage (a waypoint of a caged move).
    pub fn is_cage(&self, n: usize) -> bool {
        self.nodes[n].triple as usize >= self.triples.len()
    }

    /// The bottom face of node `n`.
    pub fn bottom_face(&self, n: usize) -> usize {
        let u = self.nodes[n].triple as usize;
        match u.checked_sub(self.triples.len()) {
            None => self.triples[u].bottom_face,
            Some(c) => self.cages[c].bottom_face,
        }
    }

    /// The node index of triple `t` at shift `s`.
    pub fn node_of(&self, t: usize, s: [i64; 2]) -> Option<usize> {
        let (sx, sy) = self.shifts[t];
        if s[0] < sx[0] || s[0] > sx[1] || s[1] < sy[0] || s[1] > sy[1] {
            return None;
        }
        let ncx = (sx[1] - sx[0] + 1) as usize;
        Some(self.first_node[t] + (s[1] - sy[0]) as usize * ncx + (s[0] - sx[0]) as usize)
    }

    /// `P_xy^B(θ)` of triple `b` (pin 1 at the origin), with its heights.
    pub fn region_at(&self, b: usize, theta: Real) -> Option<(Vec<Point2>, Vec<Point2>)> {
        let tb = &self.triples[b];
        let hs = tb.heights_at(theta, self.margin);
        if hs.len() < 3 {
            return None;
        }
        let q = &self.quadruples[tb.quadruple];
        let (x0, x1) = tb.contact_map(q, &self.pos(b), theta)?;
        let xy: Vec<Point2> = hs.iter().map(|e| x0 + x1 * e.coords).collect();
        Some((hs, convex_hull2(&xy, 0.0)))
    }

    /// The capture pieces of triple `b` at orientation θ (pin 1 at the
    /// origin): convex polygons of `(x, y)` inside its ICSU `𝒯_{θ,b}`, each
    /// with the relative heights (and opening) that capture it. The first
    /// is `P_xy(θ)` (heights from the affine map, thesis openings); the
    /// others are whole slices `T(δ, θ)` of the maximum ICS regions of the
    /// triple's height samples at their model openings.
    pub fn capture_pieces(&self, b: usize, theta: Real) -> Vec<(Vec<Point2>, PieceHeights)> {
        self.capture_pieces_from(b, theta, 0, true)
    }

    /// [`Self::capture_pieces`] from the height sample `first` on, with or
    /// without `P_xy(θ)` (`map`).
    fn capture_pieces_from(
        &self,
        b: usize,
        theta: Real,
        first: usize,
        map: bool,
    ) -> Vec<(Vec<Point2>, PieceHeights)> {
        let tb = &self.triples[b];
        let mut out = Vec::with_capacity(tb.samples.len() + 1);
        if map {
            if let Some((_, xy)) = self.region_at(b, theta) {
                out.push((xy, PieceHeights::Map));
            }
        }
        let q = &self.quadruples[tb.quadruple];
        let pos = self.pos(b);
        for s in &tb.samples[first.min(tb.samples.len())..] {
            let opening = self.reserve(s.offset - tb.amplitude, s.opening);
            let span = opening - (s.offset - tb.amplitude);
            if tb.span_needed(theta) >= span {
                continue;
            }
            let h = [0.0, s.eta.x, s.eta.y];
            let lines = crate::ics::pin_geometry(q, &pos, &h).0;
            let v = triangle_vertices(&lines, opening, theta);
            let tri = convex_hull2(&v, 1e-12);
            if tri.len() == 3 {
                out.push((tri, PieceHeights::Fixed(s.eta, opening)));
            }
        }
        out
    }

    /// The triples with a node outside the largest strongly connected
    /// component of its bottom face (over the immobilizing nodes), for the
    /// switches `edges` found so far.
    fn weak_triples(&self, edges: &[(u32, u32)]) -> Vec<usize> {
        let d = Digraph::from_edges(self.nodes.len(), edges);
        let (comp, ncomp) = crate::reach::strongly_connected_components(&d);
        let nt = self.triples.len();
        let end = self.first_node[nt];
        let mut size = vec![0usize; ncomp];
        for &c in &comp[..end] {
            size[c as usize] += 1;
        }
        let mut best: BTreeMap<usize, (usize, u32)> = BTreeMap::new();
        for (v, &c) in comp[..end].iter().enumerate() {
            let f = self.bottom_face(v);
            let e = best.entry(f).or_insert((0, c));
            if size[c as usize] > e.0 {
                *e = (size[c as usize], c);
            }
        }
        (0..nt)
            .filter(|&t| {
                let f = self.triples[t].bottom_face;
                (self.first_node[t]..self.first_node[t + 1]).any(|v| comp[v] != best[&f].1)
            })
            .collect()
    }

    /// The switches between triples, into the triples flagged in `only`
    /// (all when `None`), and the number of pairs of triples examined.
    fn switches(&self, only: Option<&[bool]>, cancel: &AtomicBool) -> (Vec<(u32, u32)>, usize) {
        // Candidate pairs: same bottom face, θ_A within B's widest range.
        let mut by_face: BTreeMap<usize, Vec<(Real, usize)>> = BTreeMap::new();
        for (i, t) in self.triples.iter().enumerate() {
            by_face
                .entry(t.bottom_face)
                .or_default()
                .push((t.theta0, i));
        }
        for v in by_face.values_mut() {
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        let mut pairs = Vec::new();
        for (ib, tb) in self.triples.iter().enumerate() {
            if only.is_some_and(|w| !w[ib]) {
                continue;
            }
            let sorted = &by_face[&tb.bottom_face];
            if tb.half_range >= PI {
                pairs.extend(sorted.iter().filter(|e| e.1 != ib).map(|e| (e.1, ib)));
                continue;
            }
            let mut found = Vec::new();
            for shift in [-2.0 * PI, 0.0, 2.0 * PI] {
                let (lo, hi) = (
                    tb.theta0 - tb.half_range + shift - 1e-9,
                    tb.theta0 + tb.half_range + shift + 1e-9,
                );
                let start = sorted.partition_point(|e| e.0 < lo);
                for e in &sorted[start..] {
                    if e.0 > hi {
                        break;
                    }
                    if e.1 != ib {
                        found.push(e.1);
                    }
                }
            }
            found.sort_unstable();
            found.dedup();
            pairs.extend(found.into_iter().map(|ia| (ia, ib)));
        }
        let chunks: Vec<Vec<(u32, u32)>> = pairs
            .par_iter()
            .map(|&(ia, ib)| {
                let mut out = Vec::new();
                if cancel.load(Ordering::Relaxed) {
                    return out;
                }
                let ta = &self.triples[ia];
                // Into a densified triple, only its new samples: the pieces
                // it had are empty outside its former orientation range and
                // were examined inside it (the graph is the same as with
                // every piece, `densify_pass_keeps_the_graph`).
                let tb = &self.triples[ib];
                let pieces = match only {
                    Some(_) => self.capture_pieces_from(
                        ib,
                        ta.theta0,
                        tb.samples.len() - tb.densified,
                        false,
                    ),
                    None => self.capture_pieces(ib, ta.theta0),
                };
                for (piece, _) in pieces {
                    self.lattice_switches(ia, ib, &piece, &mut out);
                }
                out.sort_unstable();
                out.dedup();
                out
            })
            .collect();
        let n = pairs.len();
        (chunks.into_iter().flatten().collect(), n)
    }

    /// Switches from the shifts of triple `ia` to those of `ib` whose
    /// capture piece `pb` (pin 1 at the origin) strictly overlaps `Q_A`:
    /// `Δ = s_B − s_A` with `Δ·pitch ∈ Q_A ⊕ (−P_B)`.
    pub(crate) fn lattice_switches(
        &self,
        ia: usize,
        ib: usize,
        pb: &[Point2],
        out: &mut Vec<(u32, u32)>,
    ) {
        let pitch = self.params.pitch;
        let tol = 1e-9 * pitch;
        let ta = &self.triples[ia];
        let mut diff = Vec::with_capacity(ta.configs.len() * pb.len());
        for a in &ta.configs {
            for b in pb {
                diff.push(Point2::from(a - b));
            }
        }
        let z = convex_hull2(&diff, 1e-12);
        if z.len() < 3 {
            return;
        }
        let hs: Vec<HalfPlane2> = (0..z.len())
            .map(|k| HalfPlane2::left_of(&z[k], &z[(k + 1) % z.len()]))
            .collect();
        let (mut x0, mut x1, mut y0, mut y1) = (
            Real::INFINITY,
            Real::NEG_INFINITY,
            Real::INFINITY,
            Real::NEG_INFINITY,
        );
        for p in &z {
            x0 = x0.min(p.x);
            x1 = x1.max(p.x);
            y0 = y0.min(p.y);
            y1 = y1.max(p.y);
        }
        let (sa, sb) = (self.shifts[ia], self.shifts[ib]);
        for dy in (y0 / pitch).ceil() as i64..=(y1 / pitch).floor() as i64 {
            for dx in (x0 / pitch).ceil() as i64..=(x1 / pitch).floor() as i64 {
                let p = Point2::new(dx as Real * pitch, dy as Real * pitch);
                // Strictly inside, so that the intersection has an
                // interior point to use as the witness.
                if !hs.iter().all(|h| h.signed_distance(&p) > tol) {
                    continue;
                }
                let lx = sa.0[0].max(sb.0[0] - dx);
                let hx = sa.0[1].min(sb.0[1] - dx);
                let ly = sa.1[0].max(sb.1[0] - dy);
                let hy = sa.1[1].min(sb.1[1] - dy);
                for y in ly..=hy {
                    for x in lx..=hx {
                        let a = self.node_of(ia, [x, y]).expect("in range");
                        let b = self.node_of(ib, [x + dx, y + dy]).expect("in range");
                        out.push((a as u32, b as u32));
                    }
                }
            }
        }
    }

    /// The maximum ICS of node `n` with relative heights `eta` (pin 1 at
    /// the origin; the node's shift is applied by [`Self::captures`]).
    pub fn ics(&self, n: usize, eta: &Point2) -> Option<GraspIcs> {
        let t = &self.triples[self.nodes[n].triple as usize];
        let q = &self.quadruples[t.quadruple];
        GraspIcs::from_pins(
            q,
            &self.pos(self.nodes[n].triple as usize),
            &[0.0, eta.x, eta.y],
        )
    }

    /// The opening `δ₀ + (1 − margin)(δ − δ₀)` actually used for a region
    /// of opening δ.
    pub fn reserve(&self, delta0: Real, delta: Real) -> Real {
        delta0 + (1.0 - self.margin) * (delta - delta0).max(0.0)
    }

    /// The region used for node `n` at heights `eta`: opening `delta` (as
    /// given: already reserved), or the thesis's δ* with the reserve.
    pub fn region(&self, n: usize, eta: &Point2, delta: Option<Real>) -> Option<GraspIcs> {
        let ics = self.ics(n, eta)?;
        let d = match delta {
            Some(d) => d,
            None => self.reserve(ics.delta0, ics.delta_star),
        };
        Some(ics.with_opening(d))
    }

    /// The node's shift in world units.
    pub fn shift(&self, n: usize) -> Vector2 {
        let c = self.nodes[n].cell;
        Vector2::new(c[0] as Real, c[1] as Real) * self.params.pitch
    }

    /// Whether the part at `config` (world `(x, y, θ)`) is inside the
    /// maximum ICS of node `n` at heights `eta`: θ in the orientation range
    /// at δ* and `(x, y)` in `T(δ*, θ)`, recomputed by [`GraspIcs`].
    pub fn captures(&self, n: usize, eta: &Point2, config: &[Real; 3]) -> bool {
        self.captures_at(n, eta, None, config)
    }

    /// [`Self::captures`] at the opening `delta` (the thesis δ* when `None`).
    pub fn captures_at(
        &self,
        n: usize,
        eta: &Point2,
        delta: Option<Real>,
        config: &[Real; 3],
    ) -> bool {
        let Some(ics) = self.region(n, eta, delta) else {
            return false;
        };
        let sh = self.shift(n);
        let Some(t) = ics.in_range(config[2]) else {
            return false;
        };
        let scale = 1.0 + ics.delta_star.abs();
        ics.lines
            .iter()
            .all(|l| l.eval(config[0] - sh.x, config[1] - sh.y, t, ics.delta_star) >= -1e-9 * scale)
    }

    /// The immobilizing configuration `(x, y, θ₀)` of node `n` at heights
    /// `eta` (world).
    pub fn config(&self, n: usize, eta: &Point2) -> Option<[Real; 3]> {
        let ti = self.nodes[n].triple as usize;
        let t = &self.triples[ti];
        let q = &self.quadruples[t.quadruple];
        let (x0, x1) = t.contact_map(q, &self.pos(ti), t.theta0)?;
        let p = x0 + x1 * eta.coords + self.shift(n);
        Some([p.x, p.y, t.theta0])
    }

    /// The relative heights at which node `n` immobilizes the part at the
    /// world position `c` (orientation θ₀), `None` when they are not among
    /// its robust heights (with a small tolerance).
    pub fn heights_for(&self, n: usize, c: &Point2) -> Option<Point2> {
        let ti = self.nodes[n].triple as usize;
        let t = self.triples.get(ti)?;
        let (x0, x1) = t.contact_map(&self.quadruples[t.quadruple], &self.pos(ti), t.theta0)?;
        let eta = Point2::from(x1.try_inverse()? * (c - self.shift(n) - x0.coords).coords);
        let scale = 1.0 + eta.coords.norm();
        let m = t.robust.len();
        let inside = (0..m).all(|k| {
            let (a, b) = (t.robust[k], t.robust[(k + 1) % m]);
            (b - a).perp(&(eta - a)) >= -1e-9 * scale * (b - a).norm()
        });
        inside.then_some(eta)
    }

    /// A point of `Q` well inside (the centroid of its vertices).
    pub fn centre_heights(&self, n: usize) -> Point2 {
        let h = &self.triples[self.nodes[n].triple as usize].robust;
        Point2::from(h.iter().fold(Vector2::zeros(), |a, p| a + p.coords) / h.len() as Real)
    }

    /// The switch `a → b` with its witness: relative heights of `a` (where
    /// the part is immobilized) and of `b` (which captures it there).
    pub fn switch(&self, a: usize, b: usize) -> Option<(Point2, Capture)> {
        let (ta, tb) = (self.nodes[a].triple as usize, self.nodes[b].triple as usize);
        let theta = self.triples[ta].theta0;
        let sa = self.shift(a);
        let sb = self.shift(b);
        let ta_t = &self.triples[ta];
        let (xa0, xa1) =
            ta_t.contact_map(&self.quadruples[ta_t.quadruple], &self.pos(ta), theta)?;
        let xa1inv = xa1.try_inverse()?;
        for (piece, heights) in self.capture_pieces(tb, theta) {
            // (Q_A + s_A) ∩ (piece + s_B), by clipping.
            let mut inter: Vec<Point2> = ta_t.configs.iter().map(|p| p + sa).collect();
            let pw: Vec<Point2> = piece.iter().map(|p| p + sb).collect();
            for k in 0..pw.len() {
                inter = clip_polygon(
                    &inter,
                    &HalfPlane2::left_of(&pw[k], &pw[(k + 1) % pw.len()]),
                );
                if inter.len() < 3 {
                    break;
                }
            }
            if inter.len() < 3 {
                continue;
            }
            let c = Point2::from(
                inter.iter().fold(Vector2::zeros(), |s, p| s + p.coords) / inter.len() as Real,
            );
            let eta_a = Point2::from(xa1inv * (c - sa - xa0.coords).coords);
            let (eta_b, opening) = match heights {
                PieceHeights::Fixed(e, d) => (e, Some(d)),
                PieceHeights::Map => {
                    let tb_t = &self.triples[tb];
                    let (xb0, xb1) =
                        tb_t.contact_map(&self.quadruples[tb_t.quadruple], &self.pos(tb), theta)?;
                    (
                        Point2::from(xb1.try_inverse()? * (c - sb - xb0.coords).coords),
                        None,
                    )
                }
            };
            let config = [c.x, c.y, theta];
            if self.captures_at(b, &eta_b, opening, &config) {
                let opening = match opening {
                    Some(d) => d,
                    None => self.region(b, &eta_b, None)?.delta_star,
                };
                return Some((
                    eta_a,
                    Capture {
                        node: b,
                        eta: eta_b,
                        opening,
                        config,
                    },
                ));
            }
        }
        None
    }

    /// Move the part within node `n` from its immobilizing configuration at
    /// heights `from` to the one at `to`: a sequence of heights, each of
    /// whose maximum ICS contains the previous configuration (`from`
    /// excluded, `to` last). `None` when no such sequence of at most
    /// `max_steps` steps is found along the segment (or through the
    /// triple's centre).
    pub fn translate(
        &self,
        n: usize,
        from: &Point2,
        to: &Point2,
        max_steps: usize,
    ) -> Option<Vec<Point2>> {
        let direct = self.translate_segment(n, from, to, max_steps);
        if direct.is_some() {
            return direct;
        }
        let c = self.centre_heights(n);
        let mut a = self.translate_segment(n, from, &c, max_steps)?;
        let b = self.translate_segment(n, &c, to, max_steps)?;
        a.extend(b);
        Some(a)
    }

    fn translate_segment(
        &self,
        n: usize,
        from: &Point2,
        to: &Point2,
        max_steps: usize,
    ) -> Option<Vec<Point2>> {
        let mut out = Vec::new();
        let mut cur = *from;
        if (to - from).norm() <= 1e-12 {
            return Some(out);
        }
        for _ in 0..max_steps {
            let c = self.config(n, &cur)?;
            if self.captures(n, to, &c) {
                out.push(*to);
                return Some(out);
            }
            // The farthest point along cur → to that still captures.
            let (mut lo, mut hi) = (0.0, 1.0);
            for _ in 0..30 {
                let mid = 0.5 * (lo + hi);
                let e = cur + (to - cur) * mid;
                if self.captures(n, &e, &c) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            if lo <= 1e-6 {
                return None;
            }
            // Keep part of the step in reserve so that the configuration
            // being captured is well inside the new region, not on a wall.
            let step = 0.7 * lo;
            let next = cur + (to - cur) * step;
            if !self.captures(n, &next, &c) {
                return None;
            }
            cur = next;
            out.push(cur);
        }
        None
    }
}

#[cfg(test)]
mod densify_tests {
    use super::*;
    use ics_core::math::Point3;
    use ics_core::Tolerances;

    /// The second pass (switches into densified triples from their new
    /// samples only) gives the same graph as examining every piece of every
    /// pair of the final triples.
    #[test]
    fn densify_pass_keeps_the_graph() {
        let p = [
            [0.0, 0.0, 0.0],
            [3.1, 0.4, 0.0],
            [0.9, 2.6, 0.0],
            [1.2, 0.9, 2.1],
        ];
        let part = ics_core::geometry::convex_hull3(
            &p.map(|v| Point3::new(v[0], v[1], v[2])),
            &Tolerances::default(),
        )
        .unwrap();
        let params = GripperParams {
            grid: 5,
            ..Default::default()
        };
        let g = IcsuGraph::build(
            &part,
            &params,
            crate::exact::IcsModel::Exact,
            0.1,
            true,
            &|_| {},
        );
        assert!(g.triples.iter().any(|t| t.densified > 0));
        let (mut edges, _) = g.switches(None, &AtomicBool::new(false));
        edges.extend(g.cage_edges());
        let full = Digraph::from_edges(g.nodes.len(), &edges);
        assert_eq!(full.edge_count(), g.graph.edge_count());
        for v in 0..g.nodes.len() {
            let mut a = full.successors(v).to_vec();
            let mut b = g.graph.successors(v).to_vec();
            a.sort_unstable();
            b.sort_unstable();
            assert_eq!(a, b, "node {v}");
        }
    }
}
