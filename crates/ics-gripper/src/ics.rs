//! Inescapable configuration space regions of a grasp (§4.4.1, Lemma 2).
//!
//! With the pins fixed, pin `i` constrains the object configuration
//! `(x, y, θ)` by `C_i(x, y, θ, δ) = (x − q_i) cos(θ + α_i) + (y − r_i)
//! sin(θ + α_i) + d_i δ − e_i ≥ 0` (eq. 4.3). At orientation θ the three
//! lines `C_i = 0` bound the triangle `T(δ, θ)`; only the segment `E_i` of
//! line `i` where the pin actually touches face `i` is a wall. `T` is
//! enclosed when each vertex `L_i ∩ L_j` lies on both segments `E_i` and
//! `E_j` (Fig. 4.9). `δ*` is the smallest opening at which, for some
//! orientation θ with `T(δ, θ)` non-empty, a vertex reaches a segment end:
//! a zero of one of the critical sinusoids (4.9).
//!
//! Each critical sinusoid here comes from one edge of one face's polygon
//! (rather than from the piecewise-linear segment ends of the thesis): the
//! vertex `L_i ∩ L_j` is inside `E_i` exactly when it satisfies every edge
//! constraint of face `i`, so the first violation is the first zero of one
//! of them. Each constraint gives
//! `σ(δ, θ) = K_c cos θ + K_s sin θ + K_δ δ + K_0`, the form of (4.9).
//! Its smallest admissible zero is either the
//! minimum of the curve `σ = 0` (Fig. 4.10(a)) or an intersection with the
//! contact sinusoid (Fig. 4.10(b)), both in closed form.

use crate::frame::Quadruple;
use crate::grasp::Grasp;
use crate::params::GripperParams;
use crate::sinusoid::{grasp_quadruple, ContactSinusoid};
use ics_core::geometry::{ConvexPolyhedron, HalfPlane2};
use ics_core::math::{wrap_angle, Point2, Real, Vector2};
use ics_core::roots::solve_cos_sin;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The constraint line of one pin: `C(x, y, θ, δ) = (p − q) · u(θ + α) + d δ − e`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PinLine {
    /// Pin position `(q_i, r_i)` (world units).
    pub q: [Real; 2],
    /// `α_i = Arg(a_i, b_i)`.
    pub alpha: Real,
    /// `d_i = 1 / √(a_i² + b_i²)`.
    pub d: Real,
    /// `e_i = d_i (c_i + h_i)`, with `h_i` the tip offset (height index ×
    /// step).
    pub e: Real,
}

impl PinLine {
    /// `C_i(x, y, θ, δ)`; ≥ 0 when the pin is clear of the face plane.
    pub fn eval(&self, x: Real, y: Real, theta: Real, delta: Real) -> Real {
        let (s, c) = (theta + self.alpha).sin_cos();
        (x - self.q[0]) * c + (y - self.q[1]) * s + self.d * delta - self.e
    }
    /// The free half-plane `C_i ≥ 0` at `(δ, θ)` in the `(x, y)` plane.
    pub fn halfplane(&self, theta: Real, delta: Real) -> HalfPlane2 {
        let (s, c) = (theta + self.alpha).sin_cos();
        HalfPlane2 {
            normal: Vector2::new(c, s),
            offset: c * self.q[0] + s * self.q[1] - self.d * delta + self.e,
        }
    }
}

/// Which case of Fig. 4.10 determined δ*.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum CriticalKind {
    /// (a) the minimum of a critical sinusoid, inside the orientation range.
    Minimum,
    /// (b) an intersection of a critical sinusoid with the contact sinusoid.
    Intersection,
    /// A critical curve vertical in `(θ, δ)` (its δ coefficient vanishes),
    /// met at the contact sinusoid.
    Vertical,
}

/// The critical event at δ*.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriticalEvent {
    /// The case of Fig. 4.10.
    pub kind: CriticalKind,
    /// The segment `E_i` whose end is reached.
    pub segment: usize,
    /// The line `L_j` through the vertex `L_i ∩ L_j`.
    pub line: usize,
    /// The edge of face `i`'s polygon that bounds the segment there.
    pub edge: usize,
    /// The orientation of the critical configuration.
    pub theta: Real,
}

/// One critical sinusoid `σ(δ, θ) = kc cos θ + ks sin θ + kd δ + k0`
/// (≥ 0 while the vertex `L_i ∩ L_j` is inside the edge constraint).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriticalSinusoid {
    /// Segment index `i`.
    pub segment: usize,
    /// Line index `j`.
    pub line: usize,
    /// Edge of face `i`'s polygon.
    pub edge: usize,
    /// Coefficient of cos θ.
    pub kc: Real,
    /// Coefficient of sin θ.
    pub ks: Real,
    /// Coefficient of δ.
    pub kd: Real,
    /// Constant.
    pub k0: Real,
}

impl CriticalSinusoid {
    /// σ(δ, θ).
    pub fn eval(&self, delta: Real, theta: Real) -> Real {
        let (s, c) = theta.sin_cos();
        self.kc * c + self.ks * s + self.kd * delta + self.k0
    }
    /// The critical jaw separation at θ (`None` for a vertical curve).
    pub fn delta_at(&self, theta: Real) -> Option<Real> {
        if self.kd.abs() < 1e-14 {
            return None;
        }
        let (s, c) = theta.sin_cos();
        Some(-(self.kc * c + self.ks * s + self.k0) / self.kd)
    }
}

/// The maximum ICS region of a grasp (Lemma 2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraspIcs {
    /// The three pin constraint lines.
    pub lines: [PinLine; 3],
    /// The grown faces' polygons `P_i` in object coordinates `(u, v)`.
    pub faces: [Vec<HalfPlane2>; 3],
    /// The contact sinusoid.
    pub sinusoid: ContactSinusoid,
    /// The critical sinusoids (one per face edge and other line).
    pub critical: Vec<CriticalSinusoid>,
    /// Immobilizing orientation θ₀.
    pub theta0: Real,
    /// Immobilizing jaw separation δ₀.
    pub delta0: Real,
    /// δ*: `V(δ)` is inescapable for every δ in `[δ₀, δ*]`.
    pub delta_star: Real,
    /// The thesis model's δ* (Lemma 2); equal to `delta_star` unless the
    /// opening was replaced ([`GraspIcs::with_opening`]).
    pub thesis_delta_star: Real,
    /// The orientation range `[θ', θ'']` at δ* (absolute angles; the full
    /// circle `[θ₀ − π, θ₀ + π]` when δ* ≥ δ_max).
    pub theta_range: (Real, Real),
    /// What happens at δ*.
    pub event: Option<CriticalEvent>,
}

impl GraspIcs {
    /// The ICS of a grasp (in the grasp's own placement, pin 1 at the
    /// origin). `None` when no critical configuration is found (numerical
    /// failure).
    pub fn new(part: &ConvexPolyhedron, g: &Grasp, params: &GripperParams) -> Option<Self> {
        let q = grasp_quadruple(part, g, params)?;
        Self::from_quadruple(&q, g, params)
    }

    /// As [`GraspIcs::new`], from the grasp's quadruple.
    pub fn from_quadruple(q: &Quadruple, g: &Grasp, params: &GripperParams) -> Option<Self> {
        let pos = [0, 1, 2].map(|i| {
            [
                g.pins[i][0] as Real * params.pitch,
                g.pins[i][1] as Real * params.pitch,
            ]
        });
        let h = [0, 1, 2].map(|i| g.pins[i][2] as Real * params.height_step);
        Self::from_pins(q, &pos, &h)
    }

    /// The maximum ICS (thesis model, Lemma 2) of the pins at plate
    /// positions `pos` (world units, pin 1 usually at the origin) with tip
    /// offsets `h` (lengths: the tip of pin `i` is at `δ − h_i`), which need
    /// not be multiples of the height step (§4.5). `None` when no critical
    /// configuration is found (numerical failure).
    pub fn from_pins(q: &Quadruple, pos: &[[Real; 2]; 3], h: &[Real; 3]) -> Option<Self> {
        let (lines, faces, sinusoid, critical) = pin_geometry(q, pos, h);
        let theta0 = sinusoid.theta0();
        let delta0 = sinusoid.delta0();
        let (delta_star, event) = first_critical(&sinusoid, &critical)?;
        let delta_star = delta_star.max(delta0);
        let theta_range = sinusoid
            .orientation_range(delta_star)
            .unwrap_or((theta0 - PI, theta0 + PI));
        Some(GraspIcs {
            lines,
            faces,
            sinusoid,
            critical,
            theta0,
            delta0,
            delta_star,
            thesis_delta_star: delta_star,
            theta_range,
            event,
        })
    }

    /// The same region with the jaw opening set to `delta` (≥ δ₀): the
    /// orientation range is recomputed for it. Used by the exact model
    /// ([`crate::exact`]), whose certified opening is at least the thesis's.
    pub fn with_opening(&self, delta: Real) -> Self {
        let mut out = self.clone();
        out.delta_star = delta.max(self.delta0);
        out.theta_range = self
            .sinusoid
            .orientation_range(out.delta_star)
            .unwrap_or((self.theta0 - PI, self.theta0 + PI));
        out
    }

    /// The orientation range at jaw separation δ (absolute), or `None`
    /// below δ₀.
    pub fn range_at(&self, delta: Real) -> Option<(Real, Real)> {
        if delta < self.delta0 {
            return None;
        }
        Some(
            self.sinusoid
                .orientation_range(delta)
                .unwrap_or((self.theta0 - PI, self.theta0 + PI)),
        )
    }

    /// Whether θ (any representative) is in `[θ', θ'']` at δ*; returns the
    /// representative in that interval.
    pub fn in_range(&self, theta: Real) -> Option<Real> {
        let (a, b) = self.theta_range;
        let t = a + (theta - a).rem_euclid(2.0 * PI);
        (t <= b + 1e-12).then_some(t)
    }

    /// The free half-planes bounding `T(δ, θ)`.
    pub fn halfplanes(&self, delta: Real, theta: Real) -> [HalfPlane2; 3] {
        [0, 1, 2].map(|i| self.lines[i].halfplane(theta, delta))
    }

    /// The vertices of the triangle `T(δ, θ)` (`L_1∩L_2`, `L_1∩L_3`,
    /// `L_2∩L_3`) — they exist whenever the lines are not parallel, even if
    /// the triangle is "inverted" (`E(δ, θ) < 0`).
    pub fn vertices(&self, delta: Real, theta: Real) -> [Point2; 3] {
        let hp = self.halfplanes(delta, theta);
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

    /// Whether `(x, y, θ)` is in `V(δ)` (all three pins clear of their face
    /// planes) with θ in the orientation range at δ.
    pub fn contains(&self, x: Real, y: Real, theta: Real, delta: Real) -> bool {
        self.lines
            .iter()
            .all(|l| l.eval(x, y, theta, delta) >= -1e-12)
    }

    /// The object coordinates of pin `i` when the object is at `(x, y, θ)`.
    pub fn pin_in_object(&self, i: usize, x: Real, y: Real, theta: Real) -> Point2 {
        let (s, c) = theta.sin_cos();
        let d = Vector2::new(self.lines[i].q[0] - x, self.lines[i].q[1] - y);
        Point2::new(c * d.x + s * d.y, -s * d.x + c * d.y)
    }

    /// The enclosure condition (Fig. 4.9) checked directly: every vertex of
    /// `T(δ, θ)` puts both of its pins inside their faces.
    pub fn enclosed(&self, delta: Real, theta: Real, tol: Real) -> bool {
        let v = self.vertices(delta, theta);
        let pairs = [(0, 1, 0), (0, 2, 1), (1, 2, 2)];
        pairs.iter().all(|&(i, j, k)| {
            [i, j].iter().all(|&m| {
                let p = self.pin_in_object(m, v[k].x, v[k].y, theta);
                self.faces[m].iter().all(|h| h.contains(&p, tol))
            })
        })
    }
}

/// The lines, face half-planes, contact sinusoid and critical sinusoids of
/// pins at `pos` with tip offsets `h` (§4.4.1.2–4.4.1.3).
pub(crate) fn pin_geometry(
    q: &Quadruple,
    pos: &[[Real; 2]; 3],
    h: &[Real; 3],
) -> (
    [PinLine; 3],
    [Vec<HalfPlane2>; 3],
    ContactSinusoid,
    Vec<CriticalSinusoid>,
) {
    let sinusoid = ContactSinusoid::new(q, pos, h);
    let lines = [0, 1, 2].map(|i| {
        let p = &q.pins[i];
        PinLine {
            q: pos[i],
            alpha: p.alpha,
            d: p.d,
            e: p.d * (p.c + h[i]),
        }
    });
    let faces = [0, 1, 2].map(|i| q.pins[i].halfplanes.clone());
    let mut critical = Vec::new();
    for i in 0..3 {
        for j in 0..3 {
            if i == j {
                continue;
            }
            for (k, hp) in faces[i].iter().enumerate() {
                critical.push(critical_sinusoid(&lines, i, j, k, hp));
            }
        }
    }
    (lines, faces, sinusoid, critical)
}

/// σ for vertex `L_i ∩ L_j` against edge constraint `hp` of face `i`.
fn critical_sinusoid(
    lines: &[PinLine; 3],
    i: usize,
    j: usize,
    k: usize,
    hp: &HalfPlane2,
) -> CriticalSinusoid {
    let (li, lj) = (&lines[i], &lines[j]);
    let dij = lj.alpha - li.alpha;
    let (sij, cij) = dij.sin_cos();
    // η_ij = −[Δ·u_j(θ) + D δ + G] / S, Δ = q_i − q_j.
    let dx = li.q[0] - lj.q[0];
    let dy = li.q[1] - lj.q[1];
    let (sa, ca) = lj.alpha.sin_cos();
    let pc = dx * ca + dy * sa;
    let ps = -dx * sa + dy * ca;
    let dd = lj.d - li.d * cij;
    let gg = li.e * cij - lj.e;
    // Contact in object frame: (dδ − e) w + η w', w = (cos α, sin α), w' = (sin α, −cos α).
    let (sai, cai) = li.alpha.sin_cos();
    let w = Vector2::new(cai, sai);
    let wp = Vector2::new(sai, -cai);
    let a = hp.normal.dot(&wp);
    let b = li.d * hp.normal.dot(&w);
    let c = hp.offset + li.e * hp.normal.dot(&w);
    // σ = a η + b δ − c.
    let f = -a / sij;
    CriticalSinusoid {
        segment: i,
        line: j,
        edge: k,
        kc: f * pc,
        ks: f * ps,
        kd: f * dd + b,
        k0: f * gg - c,
    }
}

/// The smallest δ ≥ δ₀ at which some critical sinusoid vanishes for an
/// orientation where `E(δ, θ) ≥ 0`.
fn first_critical(
    s: &ContactSinusoid,
    crit: &[CriticalSinusoid],
) -> Option<(Real, Option<CriticalEvent>)> {
    let (ae, alpha, be) = (s.amplitude, s.alpha, s.offset);
    let delta0 = s.delta0();
    let scale = 1.0 + ae.abs() + be.abs();
    let tol = 1e-9 * scale;
    let mut best: Option<(Real, CriticalEvent)> = None;
    let consider = |d: Real,
                    th: Real,
                    kind: CriticalKind,
                    c: &CriticalSinusoid,
                    best: &mut Option<(Real, CriticalEvent)>| {
        if !d.is_finite() || d < delta0 - tol || s.eval(d, th) < -tol {
            return;
        }
        if best.as_ref().is_none_or(|b| d < b.0) {
            *best = Some((
                d,
                CriticalEvent {
                    kind,
                    segment: c.segment,
                    line: c.line,
                    edge: c.edge,
                    theta: wrap_angle(th),
                },
            ));
        }
    };
    for c in crit {
        if c.kd.abs() > 1e-12 * (1.0 + c.kc.abs() + c.ks.abs()) {
            // δ_c(θ) = −(kc cos θ + ks sin θ + k0)/kd.
            let r = c.kc.hypot(c.ks);
            let phi = c.ks.atan2(c.kc);
            // Its minimum: cos(θ − φ) = sign(kd).
            let th_min = if c.kd > 0.0 { phi } else { phi + PI };
            let d_min = -(r * (th_min - phi).cos() + c.k0) / c.kd;
            consider(d_min, th_min, CriticalKind::Minimum, c, &mut best);
            // Intersections with the contact sinusoid δ_E(θ) = A cos(θ − α) + B:
            // (kc + kd A cos α) cos θ + (ks + kd A sin α) sin θ = −k0 − kd B.
            let (sa, ca) = alpha.sin_cos();
            for th in solve_cos_sin(
                c.kc + c.kd * ae * ca,
                c.ks + c.kd * ae * sa,
                -c.k0 - c.kd * be,
            ) {
                if let Some(d) = c.delta_at(th) {
                    consider(d, th, CriticalKind::Intersection, c, &mut best);
                }
            }
        } else {
            // Vertical curve: kc cos θ + ks sin θ = −k0; first met on the
            // contact sinusoid.
            for th in solve_cos_sin(c.kc, c.ks, -c.k0) {
                consider(s.delta_at(th), th, CriticalKind::Vertical, c, &mut best);
            }
        }
    }
    best.map(|(d, e)| (d, Some(e)))
}
