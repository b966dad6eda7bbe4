//! 1-DOF and 2-DOF ICS regions of three point robots around a grown polygon
//! (thesis §5.2.3–5.3).
//!
//! Robots 1 and 2 stay at their immobilizing positions while robot 0 opens
//! along a unit `direction` v: robot 0 is at `q0 + δ v`, so δ is measured
//! from the immobilizing configuration (the thesis's δ − δ0).
//!
//! With `N_i(θ) = R(θ) n_i` the world inward normal of robot i's grown edge
//! and `g_i` its offset, robot i is outside the edge line when
//! `N_i·(q_i − t) ≤ g_i`; at fixed θ the three conditions bound the triangle
//! T(θ) of translations `t`. With the equilibrium weights λ (`Σλ_i n_i = 0`),
//! T(θ) is non-empty iff
//!
//! `F(θ, δ) = F0(θ) + δ G(θ) ≥ 0`, `F0 = Σ λ_i (g_i − N_i·q_i)`, `G = −λ_0 N_0·v`,
//!
//! which is the contact curve (5.3): `δ_c(θ) = −F0(θ)/G(θ)`, with its minimum
//! δ = 0 at the immobilizing orientation θ0 (eq. 5.4). The orientation range
//! at δ is the arc around θ0 where `F ≥ 0`.
//!
//! Critical curves (5.6): at the vertex `L_i ∩ L_j` of T(θ) the contact of
//! robot i is at edge parameter
//! `η_i = [g_j − g_i (n_i·n_j) − N_j·(q_j − q_i)] / (e_i·n_j)`, which is
//! `P(θ) + δ Q(θ)` with `P` a sinusoid with constant term and `Q` one
//! without (`Q ≡ 0` when neither robot is robot 0: a vertical curve). The
//! enclosure fails when `η_i` reaches an end of its edge. δ* is the smallest
//! δ at which the orientation range at δ meets a critical curve: either at
//! a range end (the critical curve crosses the contact curve: `P G − Q F0 = 0`,
//! a quartic in tan(θ/2)) or inside it (a minimum of `δ = −P/Q`:
//! `(p_s q_c − p_c q_s) + p_0 (q_c sin θ − q_s cos θ) = 0`).

use crate::error::RobotsError;
use crate::grasp::{rotate, Grasp, GrownEdge};
use ics_core::math::Pose2;
use ics_core::math::{cross2, wrap_angle, Point2, Real, Vector2};
use ics_core::roots::{solve_cos_sin, TrigQuadratic};
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, PI};

/// `k + c cos θ + s sin θ`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Sinusoid {
    /// Constant term.
    pub k: Real,
    /// Coefficient of cos θ.
    pub c: Real,
    /// Coefficient of sin θ.
    pub s: Real,
}

impl Sinusoid {
    /// Value at θ.
    pub fn eval(&self, theta: Real) -> Real {
        self.k + self.c * theta.cos() + self.s * theta.sin()
    }
    /// `N(θ)·w` for the unit vector `n` rotated by θ: `cos θ (n·w) + sin θ (n × w)`.
    fn rotated_dot(n: &Vector2, w: &Vector2) -> Sinusoid {
        Sinusoid {
            k: 0.0,
            c: n.dot(w),
            s: cross2(n, w),
        }
    }
    fn scale(self, a: Real) -> Sinusoid {
        Sinusoid {
            k: self.k * a,
            c: self.c * a,
            s: self.s * a,
        }
    }
    fn add(self, o: Sinusoid) -> Sinusoid {
        Sinusoid {
            k: self.k + o.k,
            c: self.c + o.c,
            s: self.s + o.s,
        }
    }
}

/// Which critical configuration bounds δ*: the end `end` of robot `robot`'s
/// edge reaches the line of robot `against`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Critical {
    /// The robot whose contact reaches an edge end.
    pub robot: usize,
    /// The robot whose line the end reaches.
    pub against: usize,
    /// `0` for the edge's start vertex, `1` for its end vertex.
    pub end: usize,
    /// `true` when found inside the orientation range (minimum of the
    /// critical curve), `false` at a range end (crossing of the contact
    /// curve).
    pub interior: bool,
    /// The orientation (absolute) of the critical configuration.
    pub theta: Real,
}

/// One critical curve `σ(θ, δ) = P(θ) + δ Q(θ) = 0` (eq. 5.6).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CriticalCurve {
    /// Robot whose contact is tracked.
    pub robot: usize,
    /// Robot whose line it meets.
    pub against: usize,
    /// Edge end (0 start, 1 end).
    pub end: usize,
    /// Terms without δ.
    pub p: Sinusoid,
    /// Coefficient of δ.
    pub q: Sinusoid,
}

impl CriticalCurve {
    /// δ on the curve at θ (`None` where the curve is vertical or undefined).
    pub fn delta(&self, theta: Real) -> Option<Real> {
        let q = self.q.eval(theta);
        if q.abs() < 1e-14 {
            None
        } else {
            Some(-self.p.eval(theta) / q)
        }
    }
}

/// The region I of Lemma 1 (§5.3) for robot 0's centre, world frame: the
/// open triangle bounded by the line of robot 0's edge at the immobilized
/// pose and the lines of that edge at the two extreme orientations with
/// robot 0 at `apex = q0 + δ v`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CaptureTriangle {
    /// The opening δ it is built for.
    pub delta: Real,
    /// `[apex, X', X'']`: the apex `q0 + δ v`, then the corners on the
    /// immobilized edge line (on the extreme-orientation lines θ' and θ'').
    pub vertices: [Point2; 3],
    /// The angle γ at the apex (obtuse when Lemma 1 applies).
    pub gamma: Real,
    /// Inward unit normals of the three sides (a point `d` is inside when
    /// `normal·d > offset` for all three).
    pub normals: [Vector2; 3],
    /// Offsets of the three sides.
    pub offsets: [Real; 3],
}

impl CaptureTriangle {
    /// Whether `d` is inside, with `tol` slack (negative `tol` shrinks).
    pub fn contains(&self, d: &Point2, tol: Real) -> bool {
        (0..3).all(|k| self.normals[k].dot(&d.coords) >= self.offsets[k] - tol)
    }
    /// The smallest signed distance from `d` to the three side lines
    /// (positive inside).
    pub fn depth(&self, d: &Point2) -> Real {
        (0..3)
            .map(|k| self.normals[k].dot(&d.coords) - self.offsets[k])
            .fold(Real::INFINITY, Real::min)
    }
}

/// The ICS analysis of a grasp with robot 0 opening along `direction`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CageAnalysis {
    /// The grasp analyzed (robot 0 moves).
    pub grasp: Grasp,
    /// Unit opening direction of robot 0 (world).
    pub direction: Vector2,
    /// F0 of the contact curve.
    pub f0: Sinusoid,
    /// G of the contact curve.
    pub g: Sinusoid,
    /// The twelve critical curves (fewer when edges are parallel).
    pub curves: Vec<CriticalCurve>,
    /// The maximum opening δ* of §5.2.5.
    pub delta_star: Real,
    /// The critical configuration reached at δ*.
    pub critical: Critical,
    /// Orientation range `[θ', θ'']` at δ* (absolute).
    pub theta_range: [Real; 2],
    /// The opening at which the capture triangle is built (δ*, or less when
    /// γ would not be obtuse at δ*).
    pub capture_delta: Real,
    /// The capture triangle I at `capture_delta`.
    pub capture: CaptureTriangle,
}

impl CageAnalysis {
    /// The immobilizing orientation θ0 (the grasp's pose).
    pub fn theta0(&self) -> Real {
        self.grasp.pose.theta
    }
    /// The contact curve δ_c(θ) (eq. 5.3), `None` where robot 0 cannot touch
    /// (its direction does not point away from the edge).
    pub fn contact_delta(&self, theta: Real) -> Option<Real> {
        let g = self.g.eval(theta);
        if g <= 1e-14 {
            None
        } else {
            Some(-self.f0.eval(theta) / g)
        }
    }
    /// The orientation range at opening δ (absolute angles around θ0), or
    /// `None` when δ < 0 or the range leaves the physical interval where
    /// robot 0 can touch its edge.
    pub fn range_at(&self, delta: Real) -> Option<[Real; 2]> {
        range_at(&self.f0, &self.g, self.theta0(), delta)
    }
    /// A pose strictly inside the cage at opening δ > 0: orientation θ0 and
    /// the centroid of the triangle T(θ0) of free translations.
    pub fn interior_pose(&self, delta: Real) -> Pose2 {
        let th = self.theta0();
        let c = free_triangle(&self.grasp.lines, &self.robots_at(delta), th)
            .map(|v| (v[0].coords + v[1].coords + v[2].coords) / 3.0)
            .unwrap_or(self.grasp.pose.translation);
        Pose2 {
            theta: th,
            translation: c,
        }
    }
    /// Robot 0's position at opening δ.
    pub fn robot0_at(&self, delta: Real) -> Point2 {
        self.grasp.robots()[0] + self.direction * delta
    }
    /// The three robots with robot 0 opened by δ.
    pub fn robots_at(&self, delta: Real) -> [Point2; 3] {
        let mut q = self.grasp.robots();
        q[0] += self.direction * delta;
        q
    }
    /// The capture triangle I at opening δ (Lemma 1), `None` when the range
    /// is undefined.
    pub fn triangle_at(&self, delta: Real) -> Option<CaptureTriangle> {
        let r = self.range_at(delta)?;
        triangle(&self.grasp, &self.direction, delta, r)
    }
}

fn range_at(f0: &Sinusoid, g: &Sinusoid, theta0: Real, delta: Real) -> Option<[Real; 2]> {
    if delta < 0.0 {
        return None;
    }
    let f = f0.add(g.scale(delta));
    let r = f.c.hypot(f.s);
    if r == 0.0 {
        return None;
    }
    let q = (-f.k / r).clamp(-1.0, 1.0);
    if -f.k / r < -1.0 {
        return None; // F > 0 everywhere: no bound
    }
    let w = q.acos();
    let m = theta0 + wrap_angle(f.s.atan2(f.c) - theta0);
    let lo = m - w;
    let hi = m + w;
    if !(lo <= theta0 + 1e-12 && theta0 <= hi + 1e-12) {
        return Some([theta0, theta0]);
    }
    // Robot 0 must be able to touch across the whole range.
    let gmin = g.eval(lo).min(g.eval(hi));
    let gm = g.c.hypot(g.s);
    let gmax_at = g.s.atan2(g.c);
    // G is a pure sinusoid: positive on an arc of width π around its max.
    let d_lo = wrap_angle(lo - gmax_at);
    let d_hi = d_lo + (hi - lo);
    if gmin <= 0.0 || d_lo <= -FRAC_PI_2 || d_hi >= FRAC_PI_2 || gm == 0.0 {
        return None;
    }
    Some([lo, hi])
}

fn in_arc(theta: Real, r: &[Real; 2], tol: Real) -> bool {
    let x = r[0] + (theta - r[0]).rem_euclid(2.0 * PI);
    x <= r[1] + tol || (theta - r[0]).rem_euclid(2.0 * PI) > 2.0 * PI - tol
}

/// The vertices `L_0 ∩ L_1`, `L_1 ∩ L_2`, `L_0 ∩ L_2` of the triangle T(θ)
/// of translations at which robot i (at `robots[i]`) touches the line of
/// its grown edge with the polygon at orientation θ (§5.2.3). `None` when
/// two lines are parallel. The triangle may be inverted (T(θ) empty).
pub fn free_triangle(
    lines: &[GrownEdge; 3],
    robots: &[Point2; 3],
    theta: Real,
) -> Option<[Point2; 3]> {
    let n = [0, 1, 2].map(|i| rotate(&lines[i].normal, theta));
    let b = [0, 1, 2].map(|i| n[i].dot(&robots[i].coords) - lines[i].offset);
    let v = |i: usize, j: usize| line_intersection(&n[i], b[i], &n[j], b[j]);
    Some([v(0, 1)?, v(1, 2)?, v(0, 2)?])
}

fn line_intersection(n1: &Vector2, b1: Real, n2: &Vector2, b2: Real) -> Option<Point2> {
    let det = cross2(n1, n2);
    if det.abs() < 1e-14 {
        return None;
    }
    Some(Point2::new(
        (b1 * n2.y - b2 * n1.y) / det,
        (n1.x * b2 - n2.x * b1) / det,
    ))
}

fn triangle(grasp: &Grasp, dir: &Vector2, delta: Real, r: [Real; 2]) -> Option<CaptureTriangle> {
    let q0 = grasp.robots()[0];
    let apex = q0 + dir * delta;
    let n0 = grasp.lines[0].normal;
    let n_imm = grasp.world_normal(0);
    let n1 = rotate(&n0, r[0]);
    let n2 = rotate(&n0, r[1]);
    let b_imm = n_imm.dot(&q0.coords);
    let x1 = line_intersection(&n1, n1.dot(&apex.coords), &n_imm, b_imm)?;
    let x2 = line_intersection(&n2, n2.dot(&apex.coords), &n_imm, b_imm)?;
    // Inside: toward the polygon from the apex lines, outside the immobilized line.
    let normals = [n1, n2, -n_imm];
    let offsets = [n1.dot(&apex.coords), n2.dot(&apex.coords), -b_imm];
    let gamma = PI - (r[1] - r[0]);
    Some(CaptureTriangle {
        delta,
        vertices: [apex, x1, x2],
        gamma,
        normals,
        offsets,
    })
}

/// The contact curve and critical curves of a grasp with robot 0 opening
/// along the unit `direction`.
fn curves(grasp: &Grasp, dir: &Vector2) -> (Sinusoid, Sinusoid, Vec<CriticalCurve>) {
    contact_and_critical(&grasp.lines, &grasp.weights, &grasp.robots(), dir)
}

/// The contact curve (5.3) as `F(θ, δ) = F0(θ) + δ G(θ)` for robots at `q`
/// (robot 0 opening along the unit `dir`).
fn contact_curve(
    lines: &[GrownEdge; 3],
    w: &[Real; 3],
    q: &[Point2; 3],
    dir: &Vector2,
) -> (Sinusoid, Sinusoid) {
    let l = lines;
    let mut f0 = Sinusoid::default();
    for i in 0..3 {
        f0 = f0.add(Sinusoid {
            k: w[i] * l[i].offset,
            ..Default::default()
        });
        f0 = f0.add(Sinusoid::rotated_dot(&l[i].normal, &q[i].coords).scale(-w[i]));
    }
    let g = Sinusoid::rotated_dot(&l[0].normal, dir).scale(-w[0]);
    (f0, g)
}

/// The stationary points of the contact curve `δ_c = −F0/G` (eq. 5.4):
/// `(s_F c_G − c_F s_G) + k_F (c_G sin θ − s_G cos θ) = 0`. Returns each
/// orientation with `true` when it is physically achievable (robot 0 can
/// touch: G > 0) and a minimum of the curve.
pub fn equilibrium_orientations(f0: &Sinusoid, g: &Sinusoid) -> Vec<(Real, bool)> {
    solve_cos_sin(-f0.k * g.s, f0.k * g.c, -(f0.s * g.c - f0.c * g.s))
        .into_iter()
        .map(|th| {
            let gv = g.eval(th);
            let ok = gv > 0.0 && {
                let h = 1e-4;
                let d = |t: Real| -f0.eval(t) / g.eval(t);
                d(th + h) >= d(th) && d(th - h) >= d(th)
            };
            (th, ok)
        })
        .collect()
}

/// Where robot 0, moving from `robots[0]` along `direction` with robots 1
/// and 2 fixed, immobilizes the polygon (thesis §5.2.2): the physically
/// achievable root of (5.4), the opening δ there (negative: robot 0 must
/// advance by −δ along `direction`), and the pose. `None` when no root is
/// physical.
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_robots::cage::immobilizing_pose;
/// use ics_robots::immobilizing_grasp;
/// use ics_core::math::Pose2;
/// let tri = equilateral_triangle(125.0);
/// let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::new(5.0, 2.0, 0.7)).unwrap();
/// let mut q = g.robots();
/// let out = -g.world_normal(0);
/// q[0] += out * 20.0; // robot 0 opened by 20
/// let (pose, delta) = immobilizing_pose(&g.lines, &g.weights, &q, out).unwrap();
/// assert!((pose.theta - 0.7).abs() < 1e-9 && (delta + 20.0).abs() < 1e-9);
/// assert!((pose.translation - g.pose.translation).norm() < 1e-9);
/// ```
pub fn immobilizing_pose(
    lines: &[GrownEdge; 3],
    weights: &[Real; 3],
    robots: &[Point2; 3],
    direction: Vector2,
) -> Option<(Pose2, Real)> {
    let dir = direction / direction.norm();
    let (f0, g) = contact_curve(lines, weights, robots, &dir);
    let (th, _) = equilibrium_orientations(&f0, &g)
        .into_iter()
        .find(|r| r.1)?;
    let delta = -f0.eval(th) / g.eval(th);
    let mut q = *robots;
    q[0] += dir * delta;
    let t = free_triangle(lines, &q, th)?[0];
    Some((
        Pose2 {
            theta: th,
            translation: t.coords,
        },
        delta,
    ))
}

fn contact_and_critical(
    l: &[GrownEdge; 3],
    w: &[Real; 3],
    q: &[Point2; 3],
    dir: &Vector2,
) -> (Sinusoid, Sinusoid, Vec<CriticalCurve>) {
    // World-frame normals N_i(θ) = R(θ) n_i with n_i in the polygon frame,
    // so θ is absolute.
    let (f0, g) = contact_curve(l, w, q, dir);
    let mut out = Vec::new();
    for i in 0..3 {
        for j in 0..3 {
            if i == j {
                continue;
            }
            let den = l[i].direction.dot(&l[j].normal);
            if den.abs() < 1e-9 {
                continue;
            }
            let base = l[j].offset - l[i].offset * l[i].normal.dot(&l[j].normal);
            let w0 = q[j] - q[i];
            let nw = Sinusoid::rotated_dot(&l[j].normal, &w0);
            let nv = Sinusoid::rotated_dot(&l[j].normal, dir);
            let qd = if i == 0 {
                nv.scale(1.0 / den)
            } else if j == 0 {
                nv.scale(-1.0 / den)
            } else {
                Sinusoid::default()
            };
            for (end, eta) in [(0, l[i].eta_min), (1, l[i].eta_max)] {
                let p = Sinusoid {
                    k: base / den - eta,
                    ..Default::default()
                }
                .add(nw.scale(-1.0 / den));
                out.push(CriticalCurve {
                    robot: i,
                    against: j,
                    end,
                    p,
                    q: qd,
                });
            }
        }
    }
    (f0, g, out)
}

/// The ICS analysis of §5.2.3–5.3 for `grasp` with robot 0 opening along
/// `direction` (a unit vector is not required; it is normalized). Returns
/// δ*, the orientation range at δ*, and the capture triangle I with its
/// `capture_delta` (bisected below δ* when γ would be acute).
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_robots::{analyze_cage, immobilizing_grasp};
/// use ics_core::math::Pose2;
/// let tri = equilateral_triangle(125.0);
/// let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::identity()).unwrap();
/// let out = -g.world_normal(0); // robot 0 pushes straight in
/// let a = analyze_cage(&g, out).unwrap();
/// assert!(a.delta_star > 0.0);
/// let [lo, hi] = a.theta_range;
/// assert!(lo < 0.0 && hi > 0.0);
/// assert!(a.capture.gamma > std::f64::consts::FRAC_PI_2);
/// ```
pub fn analyze_cage(grasp: &Grasp, direction: Vector2) -> Result<CageAnalysis, RobotsError> {
    analyze_cage_with(grasp, direction, &CageOptions::default())
}

/// Options of [`analyze_cage_with`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct CageOptions {
    /// The smallest angle γ at the apex of the capture triangle. Lemma 1
    /// needs γ obtuse (the default, π/2); a larger value bisects
    /// `capture_delta` further down, for a smaller, more conservative I.
    pub gamma_min: Real,
}

impl Default for CageOptions {
    fn default() -> Self {
        CageOptions {
            gamma_min: FRAC_PI_2,
        }
    }
}

/// [`analyze_cage`] with explicit options.
pub fn analyze_cage_with(
    grasp: &Grasp,
    direction: Vector2,
    opts: &CageOptions,
) -> Result<CageAnalysis, RobotsError> {
    if !(opts.gamma_min >= FRAC_PI_2 && opts.gamma_min < PI) {
        return Err(RobotsError::InvalidParameter(format!(
            "gamma_min must be in [π/2, π) (got {})",
            opts.gamma_min
        )));
    }
    let dn = direction.norm();
    if !(dn.is_finite() && dn > 0.0) {
        return Err(RobotsError::InvalidParameter(
            "the opening direction must be a non-zero finite vector".into(),
        ));
    }
    let dir = direction / dn;
    let out = -grasp.world_normal(0);
    let dot = dir.dot(&out);
    if dot <= 1e-9 {
        return Err(RobotsError::BadDirection {
            edge: grasp.edges[0],
            dot,
        });
    }
    let (f0, g, curves) = curves(grasp, &dir);
    let theta0 = grasp.pose.theta;
    let scale = grasp.polygon.diameter().max(1.0) + grasp.robot_radius;
    let dtol = 1e-12 * scale;
    let mut best: Option<(Real, Critical)> = None;
    let mut consider = |delta: Real, theta: Real, c: &CriticalCurve, interior: bool| {
        if !(delta.is_finite() && delta > dtol) {
            return;
        }
        if let Some(r) = range_at(&f0, &g, theta0, delta) {
            if in_arc(theta, &r, 1e-9) && best.is_none_or(|(b, _)| delta < b) {
                best = Some((
                    delta,
                    Critical {
                        robot: c.robot,
                        against: c.against,
                        end: c.end,
                        interior,
                        theta: r[0] + (theta - r[0]).rem_euclid(2.0 * PI),
                    },
                ));
            }
        }
    };
    for c in &curves {
        // (a) crossing of the contact curve: P G − Q F0 = 0.
        let (p, q) = (c.p, c.q);
        let tq = TrigQuadratic {
            k0: p.k * g.k - q.k * f0.k,
            kc: p.k * g.c + p.c * g.k - q.k * f0.c - q.c * f0.k,
            ks: p.k * g.s + p.s * g.k - q.k * f0.s - q.s * f0.k,
            kcc: p.c * g.c - q.c * f0.c,
            kcs: p.c * g.s + p.s * g.c - q.c * f0.s - q.s * f0.c,
            kss: p.s * g.s - q.s * f0.s,
        };
        for th in tq.solve() {
            let gv = g.eval(th);
            if gv > 1e-14 {
                consider(-f0.eval(th) / gv, th, c, false);
            }
        }
        // (b) interior minimum of δ = −P/Q.
        if q.c != 0.0 || q.s != 0.0 {
            let a = -p.k * q.s;
            let b = p.k * q.c;
            let cc = -(p.s * q.c - p.c * q.s);
            for th in solve_cos_sin(a, b, cc) {
                let qv = q.eval(th);
                if qv.abs() < 1e-14 {
                    continue;
                }
                let d = -p.eval(th) / qv;
                if g.eval(th) > 0.0 && f0.eval(th) + d * g.eval(th) >= -1e-9 * scale {
                    consider(d, th, c, true);
                }
            }
        }
    }
    let (delta_star, critical) = best.ok_or_else(|| RobotsError::NotImmobilizable {
        edges: grasp.edges,
        reason: "no critical configuration found along this direction (the orientation range leaves the reachable interval first)".into(),
    })?;
    let theta_range = range_at(&f0, &g, theta0, delta_star)
        .ok_or_else(|| RobotsError::InvalidParameter("orientation range undefined at δ*".into()))?;
    // Lemma 1 needs γ = π − (θ'' − θ') obtuse; bisect the opening if not.
    let width = |d: Real| range_at(&f0, &g, theta0, d).map(|r| r[1] - r[0]);
    let limit = (PI - opts.gamma_min) * (1.0 - 1e-9);
    let capture_delta = if width(delta_star).is_some_and(|w| w < limit) {
        delta_star
    } else {
        let (mut lo, mut hi) = (0.0, delta_star);
        for _ in 0..80 {
            let mid = 0.5 * (lo + hi);
            if width(mid).is_some_and(|w| w < limit) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo
    };
    let cr = range_at(&f0, &g, theta0, capture_delta)
        .ok_or_else(|| RobotsError::InvalidParameter("orientation range undefined".into()))?;
    let capture = triangle(grasp, &dir, capture_delta, cr)
        .ok_or_else(|| RobotsError::InvalidParameter("degenerate capture triangle".into()))?;
    Ok(CageAnalysis {
        grasp: grasp.clone(),
        direction: dir,
        f0,
        g,
        curves,
        delta_star,
        critical,
        theta_range,
        capture_delta,
        capture,
    })
}

/// The cage analysis of `edges` of `polygon` with robots of radius
/// `radius`, computed in the polygon's own frame (issue 9: a far pose such
/// as `x = 1e300` must not cost accuracy): the analysis is equivariant
/// under rigid motions, so it is done at the identity and the caller maps
/// its points and angles with `pose` ([`crate::report::GraspReport::new`]
/// does). `direction` is robot 0's opening direction in the world (default:
/// the outward normal of its edge).
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_core::math::Pose2;
/// use ics_robots::cage::analyze_local;
/// let tri = equilateral_triangle(125.0);
/// let far = analyze_local(&tri, 31.0, [0, 1, 2], &Pose2::new(1e300, 0.0, 0.0), None).unwrap();
/// let near = analyze_local(&tri, 31.0, [0, 1, 2], &Pose2::identity(), None).unwrap();
/// assert!((far.delta_star - 42.8073991674).abs() < 1e-6);
/// assert_eq!(far.delta_star, near.delta_star);
/// ```
pub fn analyze_local(
    polygon: &ics_core::geometry::ConvexPolygon,
    radius: Real,
    edges: [usize; 3],
    pose: &Pose2,
    direction: Option<Vector2>,
) -> Result<CageAnalysis, RobotsError> {
    if !(pose.theta.is_finite() && pose.translation.iter().all(|v| v.is_finite())) {
        return Err(RobotsError::InvalidParameter("pose must be finite".into()));
    }
    let g = crate::grasp::immobilizing_grasp(polygon, radius, edges, Pose2::identity())?;
    let dir = match direction {
        Some(d) => rotate(&d, -pose.theta),
        None => -g.world_normal(0),
    };
    analyze_cage(&g, dir)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grasp::immobilizing_grasp;
    use ics_core::shapes::{equilateral_triangle, irregular_pentagon};

    #[test]
    fn contact_curve_minimum_is_the_grasp() {
        let p = irregular_pentagon(100.0);
        for g in crate::grasp::immobilizable_triples(&p, 8.0) {
            let g = g.at_pose(Pose2::new(3.0, -2.0, 0.7));
            let Ok(a) = analyze_cage(&g, -g.world_normal(0)) else {
                continue;
            };
            let th0 = g.pose.theta;
            assert!(a.contact_delta(th0).unwrap().abs() < 1e-9);
            for k in 1..20 {
                let d = 0.02 * k as Real;
                assert!(a.contact_delta(th0 + d).unwrap() > 0.0);
                assert!(a.contact_delta(th0 - d).unwrap() > 0.0);
            }
            // At δ*, the critical configuration lies on its curve.
            let c = &a.curves.iter().find(|c| {
                c.robot == a.critical.robot
                    && c.against == a.critical.against
                    && c.end == a.critical.end
            });
            let c = c.unwrap();
            let s = c.p.eval(a.critical.theta) + a.delta_star * c.q.eval(a.critical.theta);
            assert!(s.abs() < 1e-6, "σ = {s}");
        }
    }

    #[test]
    fn enclosure_holds_below_delta_star() {
        // Direct check: at sampled δ < δ* and θ in range, every vertex of
        // T(θ) has its contacts inside the edges.
        let tri = equilateral_triangle(125.0);
        let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::new(10.0, 5.0, 0.2)).unwrap();
        let a = analyze_cage(&g, -g.world_normal(0)).unwrap();
        for &frac in &[0.3, 0.7, 0.99] {
            let d = a.delta_star * frac;
            let r = a.range_at(d).unwrap();
            for k in 0..=50 {
                let th = r[0] + (r[1] - r[0]) * k as Real / 50.0;
                for c in &a.curves {
                    // σ keeps the sign it has at the immobilized pose.
                    let s0 = c.p.eval(g.pose.theta);
                    let s = c.p.eval(th) + d * c.q.eval(th);
                    assert!(s * s0 > 0.0, "δ {d} θ {th}: {c:?}");
                }
            }
        }
    }
}

#[cfg(test)]
mod equilibrium_tests {
    use super::*;
    use crate::grasp::immobilizable_triples;
    use ics_core::rng::SplitMix64;
    use ics_core::shapes::irregular_pentagon;

    /// From robot positions alone, (5.4) recovers the pose that the grasp
    /// was built at; the other root is the unreachable maximum.
    #[test]
    fn equilibrium_orientation_recovers_the_pose() {
        let mut rng = SplitMix64::new(5);
        let p = irregular_pentagon(100.0);
        for g in immobilizable_triples(&p, 7.0) {
            let pose = Pose2::new(
                rng.uniform(-9.0, 9.0),
                rng.uniform(-9.0, 9.0),
                rng.uniform(-3.0, 3.0),
            );
            let g = g.at_pose(pose);
            let out = -g.world_normal(0);
            let dir = rotate(&out, rng.uniform(-0.7, 0.7));
            let mut q = g.robots();
            let open = rng.uniform(0.0, 15.0);
            q[0] += dir * open;
            let (f0, gg) = contact_curve(&g.lines, &g.weights, &q, &dir);
            let roots = equilibrium_orientations(&f0, &gg);
            assert_eq!(roots.iter().filter(|r| r.1).count(), 1, "{roots:?}");
            let (found, delta) = immobilizing_pose(&g.lines, &g.weights, &q, dir).unwrap();
            assert!(wrap_angle(found.theta - pose.theta).abs() < 1e-9);
            assert!((found.translation - pose.translation).norm() < 1e-8);
            assert!((delta + open).abs() < 1e-8);
        }
    }
}
