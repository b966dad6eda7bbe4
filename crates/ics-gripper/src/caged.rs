//! Moves through caged, non-immobilized states (issue 14; the robots of
//! thesis ch. 5 keep a part caged while they move it).
//!
//! A **cage** is a pin triple with heights η that need not immobilize the
//! part (the plate's reaction may fall outside the bottom face, the tips may
//! hit the plate at δ₀, the contacts at δ₀ may lie outside the faces), used
//! only on a band of openings `[δ₀ + D_lo, δ₀ + D_hi]` on which the thesis's
//! enclosure condition holds (§4.4.1.2). On that band `V(δ)` is bounded by
//! real walls, so it is the part's whole free component: a cage.
//!
//! A **caged move** `A → C → B`: the part immobilized by `A` at `c` lies in
//! `V_C(δ₀ + D_hi)`; lowering `C`'s pins there and closing to `δ₀ + D_lo`
//! keeps it caged (the enclosure holds at every opening in between) and
//! leaves it somewhere in the small region `U = V_C(δ₀ + D_lo)` — not
//! immobilized. The jaws open (the part stays put) and `B`'s pins, set at
//! heights and an opening whose maximum ICS contains all of `U`, close on it
//! and immobilize it at `B`'s configuration.
//!
//! **Closed form.** Enclosure on the band is, exactly as for P(θ) in
//! [`crate::icsu`], one half-plane per critical sinusoid:
//! `g_k(η) ≥ −min f_k` over `{δ'_E(θ) ≤ δ' , D_lo − A ≤ δ' ≤ D_hi − A}`, plus
//! the tips above the plate at the low end and the stroke. The containment
//! `U ⊆ V_B` is, for each θ of `U`'s orientation range, the three vertices
//! of `T_C(δ_lo, θ)` inside the three half-planes of `T_B(δ_B, θ)`: nine
//! inequalities `a + b cos θ + c sin θ ≥ 0` on an interval (the vertices of
//! a triangle of lines rotating with θ are affine in `cos θ, sin θ` in the
//! rotating frame), checked in closed form, together with the inclusion of
//! the orientation ranges.

use crate::frame::Quadruple;
use crate::ics::{pin_geometry, PinLine};
use crate::icsu::{cells_pos, Affine2, TripleGeometry};
use crate::params::GripperParams;
use ics_core::geometry::{clip_polygon, polygon_from_halfplanes, HalfPlane2};
use ics_core::math::{wrap_angle, Point2, Real, Vector2};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Half-width of a cage's final orientation range (radians): `D_lo` is
/// chosen so that `U` spans at most θ₀ ± this.
pub const CAGE_SPREAD: Real = 0.03;

/// The narrowest band of openings (× the pitch) a cage may use.
pub const MIN_BAND: Real = 0.05;

/// A cage: a pin triple at fixed heights used on a band of openings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CageTriple {
    /// Index of the quadruple in [`crate::IcsuGraph::quadruples`].
    pub quadruple: usize,
    /// The bottom face.
    pub bottom_face: usize,
    /// The faces of pins 1, 2, 3.
    pub pin_faces: [usize; 3],
    /// `[column, row]` of the pins, pin 1 at the origin.
    pub cells: [[i64; 2]; 3],
    /// The contact sinusoid's minimum orientation θ₀.
    pub theta0: Real,
    /// Its amplitude A.
    pub amplitude: Real,
    /// The relative heights η.
    pub eta: Point2,
    /// δ₀(η) = B(η) − A (the minimum of the contact sinusoid; not an
    /// immobilizing opening for a cage).
    pub delta0: Real,
    /// `δ₀ + D_lo`: where the squeeze stops.
    pub low: Real,
    /// `δ₀ + D_hi`: where the pins are set.
    pub high: Real,
}

/// `min p cos θ + q sin θ` over `[lo, hi]` (`hi − lo ≤ 2π`).
pub(crate) fn min_sinusoid_interval(p: Real, q: Real, lo: Real, hi: Real) -> Real {
    let f = |t: Real| p * t.cos() + q * t.sin();
    let mut m = f(lo).min(f(hi));
    let at = q.atan2(p) + PI;
    let k = ((lo - at) / (2.0 * PI)).ceil();
    if at + k * 2.0 * PI <= hi {
        m = m.min(-p.hypot(q));
    }
    m
}

fn half_width(amplitude: Real, d: Real) -> Real {
    if amplitude <= 0.0 || d >= 2.0 * amplitude {
        return PI;
    }
    (1.0 - d.max(0.0) / amplitude).clamp(-1.0, 1.0).acos()
}

impl CageTriple {
    /// The cage of the pin positions `cells` on quadruple `q`, or `None`
    /// when no heights cage the part on any band above `D_lo`.
    pub fn new(
        qi: usize,
        q: &Quadruple,
        cells: [[i64; 2]; 3],
        params: &GripperParams,
    ) -> Option<Self> {
        let pos = cells_pos(&cells, params);
        let geo = TripleGeometry::new(q, &pos, params)?;
        let a = geo.amplitude;
        let d_lo = a * (1.0 - CAGE_SPREAD.cos());
        let stroke = (params.heights as Real - 1.0) * params.height_step;
        let polygon = |d_hi: Real| -> Vec<Point2> {
            let mut hs = Vec::new();
            for (n, o) in [
                (Vector2::new(-1.0, 0.0), -stroke),
                (Vector2::new(1.0, 0.0), -stroke),
                (Vector2::new(0.0, -1.0), -stroke),
                (Vector2::new(0.0, 1.0), -stroke),
                (Vector2::new(1.0, -1.0), -stroke),
                (Vector2::new(-1.0, 1.0), -stroke),
            ] {
                hs.push(HalfPlane2::new(n, o));
            }
            // Tips above the plate at the low end: δ₀(η) + D_lo − h_i ≥ r.
            let d0 = Affine2 {
                c: geo.offset.c - a + d_lo,
                a: geo.offset.a,
            };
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
                    Some(Ok(h)) => hs.push(h),
                    Some(Err(())) => return Vec::new(),
                }
            }
            let mut p = polygon_from_halfplanes(&hs, 2.0 * stroke + 1.0);
            for c in &geo.critical {
                let gamma = -band_min(c.kc, c.ks, c.kd, a, geo.theta0, d_lo, d_hi);
                match c.g.at_least(gamma) {
                    None => {}
                    Some(Ok(h)) => p = clip_polygon(&p, &h),
                    Some(Err(())) => return Vec::new(),
                }
                if p.len() < 3 {
                    return Vec::new();
                }
            }
            p
        };
        let area = |p: &[Point2]| -> Real {
            let n = p.len();
            if n < 3 {
                return 0.0;
            }
            0.5 * (0..n)
                .map(|i| p[i].x * p[(i + 1) % n].y - p[i].y * p[(i + 1) % n].x)
                .sum::<Real>()
        };
        let tiny = 1e-10 * (1.0 + stroke * stroke);
        if area(&polygon(d_lo * 2.0)) <= tiny {
            return None;
        }
        // The widest band with a non-empty polygon (bisection on D_hi).
        let (mut lo, mut hi) = (d_lo * 2.0, 2.0 * a);
        if area(&polygon(hi)) > tiny {
            lo = hi;
        } else {
            for _ in 0..30 {
                let mid = 0.5 * (lo + hi);
                if area(&polygon(mid)) > tiny {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        }
        // Bands thinner than this are beyond an actuator's precision.
        if lo - d_lo < MIN_BAND * params.pitch {
            return None;
        }
        // Use 90% of it, at the polygon's centroid (well inside).
        let d_hi = d_lo + 0.9 * (lo - d_lo);
        let p = polygon(d_hi);
        if p.len() < 3 {
            return None;
        }
        let eta =
            Point2::from(p.iter().fold(Vector2::zeros(), |s, v| s + v.coords) / p.len() as Real);
        let delta0 = geo.offset.eval(&eta) - a;
        Some(CageTriple {
            quadruple: qi,
            bottom_face: q.bottom_face(),
            pin_faces: q.pin_faces(),
            cells,
            theta0: geo.theta0,
            amplitude: a,
            eta,
            delta0,
            low: delta0 + d_lo,
            high: delta0 + d_hi,
        })
    }

    /// The pin lines at the cage's heights (pin 1 at the origin).
    pub fn lines(&self, q: &Quadruple, params: &GripperParams) -> [PinLine; 3] {
        pin_geometry(
            q,
            &cells_pos(&self.cells, params),
            &[0.0, self.eta.x, self.eta.y],
        )
        .0
    }

    /// Half-width of the orientation range at opening δ (π: whole circle).
    pub fn half_range(&self, delta: Real) -> Real {
        half_width(self.amplitude, delta - self.delta0)
    }
}

/// `min kc cos θ + ks sin θ + kd δ'` over the band
/// `{−A cos(θ − θ₀) ≤ δ', D_lo − A ≤ δ' ≤ D_hi − A}`.
fn band_min(kc: Real, ks: Real, kd: Real, a: Real, theta0: Real, d_lo: Real, d_hi: Real) -> Real {
    let (b_lo, b_hi) = (half_width(a, d_lo), half_width(a, d_hi));
    if kd >= 0.0 {
        // Lower boundary: the line δ' = D_lo − A where it is above the
        // contact sinusoid, the sinusoid elsewhere.
        let inner = min_sinusoid_interval(kc, ks, theta0 - b_lo, theta0 + b_lo) + kd * (d_lo - a);
        let (s0, c0) = theta0.sin_cos();
        let (p, q) = (kc - kd * a * c0, ks - kd * a * s0);
        let mut m = inner;
        if b_hi > b_lo {
            m = m
                .min(min_sinusoid_interval(p, q, theta0 + b_lo, theta0 + b_hi))
                .min(min_sinusoid_interval(p, q, theta0 - b_hi, theta0 - b_lo));
        }
        m
    } else {
        min_sinusoid_interval(kc, ks, theta0 - b_hi, theta0 + b_hi) + kd * (d_hi - a)
    }
}

/// `g(θ) = c0 + c1 cos θ + c2 sin θ`, fitted exactly from three angles.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Trig(pub Real, pub Real, pub Real);

impl Trig {
    fn fit(f: impl Fn(Real) -> Real) -> Self {
        let (f0, f1, f2) = (f(0.0), f(PI / 2.0), f(PI));
        let c0 = 0.5 * (f0 + f2);
        Trig(c0, 0.5 * (f0 - f2), f1 - c0)
    }
    fn min_on(&self, lo: Real, hi: Real) -> Real {
        self.0 + min_sinusoid_interval(self.1, self.2, lo, hi)
    }
}

/// The vertices of `T(δ, θ)` for three pin lines.
pub(crate) fn triangle(lines: &[PinLine; 3], delta: Real, theta: Real) -> [Point2; 3] {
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

/// The containment test `U_C + Δ ⊆ V_B(δ_B)` over `U`'s orientation range:
/// for a translation `Δ` (world) of the cage relative to `B`.
pub(crate) struct Containment {
    /// `C_B,k(v_j(θ), θ, δ_B)` without the translation, per (vertex j, line k).
    base: [[Trig; 3]; 3],
    /// The translation's contributions `u_k(θ)·e_x`, `u_k(θ)·e_y`.
    unit: [[Trig; 2]; 3],
    lo: Real,
    hi: Real,
}

impl Containment {
    /// `None` when `U`'s orientation range is not inside `B`'s range at
    /// `delta_b`.
    pub fn new(
        cage: &CageTriple,
        cage_lines: &[PinLine; 3],
        b_lines: &[PinLine; 3],
        b_theta0: Real,
        b_half: Real,
        delta_b: Real,
    ) -> Option<Self> {
        let spread = cage.half_range(cage.low);
        if b_half < PI && wrap_angle(cage.theta0 - b_theta0).abs() + spread > b_half {
            return None;
        }
        let (lo, hi) = (cage.theta0 - spread, cage.theta0 + spread);
        let mut base = [[Trig(0.0, 0.0, 0.0); 3]; 3];
        for j in 0..3 {
            for k in 0..3 {
                base[j][k] = Trig::fit(|t| {
                    let v = triangle(cage_lines, cage.low, t)[j];
                    b_lines[k].eval(v.x, v.y, t, delta_b)
                });
            }
        }
        let mut unit = [[Trig(0.0, 0.0, 0.0); 2]; 3];
        for k in 0..3 {
            let al = b_lines[k].alpha;
            unit[k][0] = Trig::fit(|t| (t + al).cos());
            unit[k][1] = Trig::fit(|t| (t + al).sin());
        }
        Some(Containment { base, unit, lo, hi })
    }

    /// Whether `U + Δ ⊆ V_B` (with a relative margin `tol`).
    pub fn holds(&self, d: Vector2, tol: Real) -> bool {
        (0..3).all(|j| {
            (0..3).all(|k| {
                let (b, ux, uy) = (self.base[j][k], self.unit[k][0], self.unit[k][1]);
                let g = Trig(
                    b.0 + d.x * ux.0 + d.y * uy.0,
                    b.1 + d.x * ux.1 + d.y * uy.1,
                    b.2 + d.x * ux.2 + d.y * uy.2,
                );
                g.min_on(self.lo, self.hi) >= tol
            })
        })
    }
}

impl crate::icsu::IcsuGraph {
    fn cage_unit(&self, c: usize) -> usize {
        self.triples.len() + c
    }

    /// The cage's pin lines.
    pub fn cage_lines(&self, c: usize) -> [PinLine; 3] {
        let cg = &self.cages[c];
        cg.lines(&self.quadruples[cg.quadruple], &self.params)
    }

    /// The exit of a caged move: the height sample of regular node `b`
    /// (heights, reserved opening) whose region contains the squeezed
    /// region of cage `c` placed as node `cage_node`.
    pub fn cage_exit(&self, c: usize, cage_node: usize, b: usize) -> Option<(Point2, Real)> {
        let cg = &self.cages[c];
        let lines = self.cage_lines(c);
        let tb = &self.triples[self.nodes[b].triple as usize];
        let qb = &self.quadruples[tb.quadruple];
        let posb = cells_pos(&tb.cells, &self.params);
        let d = self.shift(cage_node) - self.shift(b);
        let tol = 1e-9 * self.params.pitch;
        for smp in &tb.samples {
            let bl = pin_geometry(qb, &posb, &[0.0, smp.eta.x, smp.eta.y]).0;
            let opening = self.reserve(smp.offset - tb.amplitude, smp.opening);
            let b_half = half_width(tb.amplitude, opening - (smp.offset - tb.amplitude));
            if let Some(cont) = Containment::new(cg, &lines, &bl, tb.theta0, b_half, opening) {
                if cont.holds(d, tol) {
                    return Some((smp.eta, opening));
                }
            }
        }
        None
    }

    /// The halves of caged moves: triple → cage (the immobilized part lies
    /// in the cage at its upper opening) and cage → triple (the squeezed
    /// cage's region lies in the maximum ICS of a height sample).
    pub(crate) fn cage_edges(&self) -> Vec<(u32, u32)> {
        use rayon::prelude::*;
        let pitch = self.params.pitch;
        let tol = 1e-9 * pitch;
        let chunks: Vec<Vec<(u32, u32)>> = (0..self.cages.len())
            .into_par_iter()
            .map(|c| {
                let mut out = Vec::new();
                let cg = &self.cages[c];
                let lines = self.cage_lines(c);
                let cu = self.cage_unit(c);
                let entry_half = cg.half_range(cg.high);
                for (ia, ta) in self.triples.iter().enumerate() {
                    if ta.bottom_face != cg.bottom_face {
                        continue;
                    }
                    // Entry: Q_A ∩ T_C(δ_hi, θ_A).
                    if entry_half >= PI || wrap_angle(ta.theta0 - cg.theta0).abs() < entry_half {
                        let tri = triangle(&lines, cg.high, ta.theta0);
                        let hull = ics_core::geometry::convex_hull2(&tri, 1e-12);
                        if hull.len() == 3 {
                            self.lattice_switches(ia, cu, &hull, &mut out);
                        }
                    }
                    // Exit: U_C + Δ ⊆ V_B at one of B's height samples.
                    if ta.half_range < PI
                        && wrap_angle(cg.theta0 - ta.theta0).abs() > ta.half_range + CAGE_SPREAD
                    {
                        continue;
                    }
                    let qb = &self.quadruples[ta.quadruple];
                    let posb = cells_pos(&ta.cells, &self.params);
                    let mut deltas: Vec<[i64; 2]> = Vec::new();
                    for smp in &ta.samples {
                        let bl = pin_geometry(qb, &posb, &[0.0, smp.eta.x, smp.eta.y]).0;
                        let opening = self.reserve(smp.offset - ta.amplitude, smp.opening);
                        let b_half =
                            half_width(ta.amplitude, opening - (smp.offset - ta.amplitude));
                        let Some(cont) =
                            Containment::new(cg, &lines, &bl, ta.theta0, b_half, opening)
                        else {
                            continue;
                        };
                        // Candidates: U's centre at θ₀ inside T_B (necessary).
                        let u = triangle(&lines, cg.low, cg.theta0);
                        let u0 = Point2::from((u[0].coords + u[1].coords + u[2].coords) / 3.0);
                        let tb = triangle(&bl, opening, cg.theta0);
                        let (mut x0, mut x1, mut y0, mut y1) = (
                            Real::INFINITY,
                            Real::NEG_INFINITY,
                            Real::INFINITY,
                            Real::NEG_INFINITY,
                        );
                        for v in &tb {
                            x0 = x0.min(v.x - u0.x);
                            x1 = x1.max(v.x - u0.x);
                            y0 = y0.min(v.y - u0.y);
                            y1 = y1.max(v.y - u0.y);
                        }
                        if !(x1 - x0).is_finite()
                            || x1 - x0 > 100.0 * pitch
                            || y1 - y0 > 100.0 * pitch
                        {
                            continue;
                        }
                        for dy in (y0 / pitch).ceil() as i64..=(y1 / pitch).floor() as i64 {
                            for dx in (x0 / pitch).ceil() as i64..=(x1 / pitch).floor() as i64 {
                                // Δ = s_C − s_B (the cage's region seen from B).
                                let d = Vector2::new(dx as Real, dy as Real) * pitch;
                                if !deltas.contains(&[dx, dy]) && cont.holds(d, tol) {
                                    deltas.push([dx, dy]);
                                }
                            }
                        }
                    }
                    let (sc, sb) = (self.shifts[cu], self.shifts[ia]);
                    for [dx, dy] in deltas {
                        // s_B = s_C − Δ.
                        let lx = sc.0[0].max(sb.0[0] + dx);
                        let hx = sc.0[1].min(sb.0[1] + dx);
                        let ly = sc.1[0].max(sb.1[0] + dy);
                        let hy = sc.1[1].min(sb.1[1] + dy);
                        for y in ly..=hy {
                            for x in lx..=hx {
                                let a = self.node_of(cu, [x, y]).expect("in range");
                                let b = self.node_of(ia, [x - dx, y - dy]).expect("in range");
                                out.push((a as u32, b as u32));
                            }
                        }
                    }
                }
                out
            })
            .collect();
        chunks.into_iter().flatten().collect()
    }
}
