//! Jam-free push grasps with four robots (thesis §7.5, which only sketches
//! the idea; the design and its proof are in docs/theory.md).
//!
//! Robots 1 and 2 of the ch. 5 grasp stay fixed. Instead of one pusher at
//! the foot `c_0` of the concurrency point on the grasped edge, two pushers
//! B1, B2 sit on that edge on either side of `c_0` (edge parameters `η_1 <
//! η_c0 < η_2`) and translate *together* along the push direction u. At the
//! end the four contacts hold the polygon in form closure (the wrench of
//! `c_0` is a positive combination of the pushers').
//!
//! * **Orientation sides.** At orientation θ > 0 the pusher B1 lies deeper
//!   in the edge's half-plane than B2 (`N_0(θ)·b_j = N_0·c_0 − h_j sin θ`
//!   with `h_j = η_j − η_c0`), so a polygon touching the edge line touches
//!   B1 and not B2: the three-contact configurations are those of the triple
//!   (B1, R1, R2) for θ > 0 and (B2, R1, R2) for θ < 0. At θ = 0 the edge
//!   lies on both pushers; with a fixed robot that is a two-force
//!   equilibrium, impossible when the cones contain no opposite directions.
//! * **Cage.** At opening s (both pushers at `b_j + s v`) the free slice at
//!   θ > 0 is the triangle of triple 1, at θ < 0 that of triple 2; the
//!   four-robot cage holds while the slices are enclosed by the segments of
//!   the tight triple. [`cage_opening`] finds the largest such s (the ch. 5
//!   δ* argument on the two half-ranges).
//! * **Jam-free.** For every θ on each side of the orientation range at the
//!   start opening, the LP finds no equilibrium of the tight triple; the
//!   orientations where equilibrium existence can change are the roots of
//!   the vertex quartics ([`PushLine::breakpoints`]), so one LP per piece
//!   decides the whole side.

use crate::error::{FrictionError, Parameter};
use crate::problem::PushLine;
use crate::setting::JammingSetting;
use crate::trig::Trig;
use ics_core::math::{Point2, Pose2, Real, Vector2};
use ics_core::roots::{solve_cos_sin, TrigQuadratic};
use ics_core::watch::Watch;
use ics_robots::grasp::GrownEdge;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A four-robot push (thesis §7.5): the ch. 5 setting `base` (robots 1 and
/// 2 fixed, its push direction and friction angle) with two pushers at
/// fractions `pushers` of the grown edge `base.edges[0]` (0 at vertex k, 1
/// at vertex k+1), on either side of the foot of the concurrency point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FourRobotSetting {
    /// The three-robot setting (robot 0's position gives the foot `c_0`).
    pub base: JammingSetting,
    /// Pusher placements as fractions of the grasped edge, `t_1 < t_c < t_2`.
    pub pushers: [Real; 2],
    /// The start opening as a fraction of the four-robot cage opening, in
    /// (0, 1].
    pub start_fraction: Real,
}

impl FourRobotSetting {
    /// Pushers at `pushers` (fractions of the grasped edge), starting at
    /// the full cage opening.
    pub fn new(base: JammingSetting, pushers: [Real; 2]) -> Self {
        FourRobotSetting {
            base,
            pushers,
            start_fraction: 1.0,
        }
    }
}

/// The fraction of the grasped edge at the foot `c_0` of the ch. 5 grasp.
pub fn foot_fraction(base: &JammingSetting) -> Real {
    let l = GrownEdge::new(&base.polygon, base.edges[0], base.robot_radius);
    (l.direction.dot(&base.robots[0].coords) - l.eta_min) / (l.eta_max - l.eta_min)
}

/// The robot centres (polygon frame, immobilized pose): B1, B2 on the
/// grasped edge, then robots 1 and 2 of the base grasp.
pub fn robots(s: &FourRobotSetting) -> [Point2; 4] {
    let l = GrownEdge::new(&s.base.polygon, s.base.edges[0], s.base.robot_radius);
    let b = s
        .pushers
        .map(|t| l.point(l.eta_min + t * (l.eta_max - l.eta_min)));
    [b[0], b[1], s.base.robots[1], s.base.robots[2]]
}

/// What bounds the four-robot cage: the end `end` of robot `robot`'s edge
/// (0: B, the tight pusher of `side`; 1, 2: the fixed robots) reaches the
/// line of robot `against`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FourCritical {
    /// 0: θ > 0 (B1 tight), 1: θ < 0 (B2 tight).
    pub side: usize,
    /// Robot of the triple whose contact reaches an edge end.
    pub robot: usize,
    /// Robot of the triple whose line it reaches.
    pub against: usize,
    /// 0: start vertex of the edge, 1: end vertex.
    pub end: usize,
    /// Orientation.
    pub theta: Real,
}

/// The four-robot cage (docs/theory.md, §7.5).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FourCage {
    /// The largest opening s of the pushers (both at `b_j + s v`) for which
    /// every opening in (0, s] cages the polygon.
    pub opening: Real,
    /// The configuration reached at `opening`.
    pub critical: FourCritical,
}

/// The two triples: (B1, R1, R2) and (B2, R1, R2), pushers opening along
/// the base's outward direction.
pub fn triples(s: &FourRobotSetting) -> Result<[PushLine; 2], FrictionError> {
    let (_, w) = s.base.validate()?;
    let lines = s.base.lines();
    let q = robots(s);
    let scale = s.base.polygon.diameter().max(1e-12);
    let v = -s.base.push();
    Ok([0, 1].map(|j| PushLine::new(lines, w, [q[j], q[2], q[3]], v, s.base.robot_radius, scale)))
}

/// One critical curve `σ = P(θ) + s Q(θ)` (eq. 5.6, our form; see
/// ics_robots::cage): the contact of robot `i` at the vertex `L_i ∩ L_k`
/// minus the edge end.
struct Curve {
    robot: usize,
    against: usize,
    end: usize,
    p: Trig,
    q: Trig,
}

fn critical_curves(t: &PushLine) -> Vec<Curve> {
    let l = &t.lines;
    let q = &t.robots;
    let mut out = Vec::new();
    for i in 0..3 {
        for k in 0..3 {
            if i == k {
                continue;
            }
            let den = l[i].direction.dot(&l[k].normal);
            if den.abs() < 1e-9 {
                continue;
            }
            let base = l[k].offset - l[i].offset * l[i].normal.dot(&l[k].normal);
            let nw = Trig::rotated_dot(&l[k].normal, &(q[k] - q[i]));
            let nv = Trig::rotated_dot(&l[k].normal, &t.open);
            let qd = if i == 0 {
                nv.scale(1.0 / den)
            } else if k == 0 {
                nv.scale(-1.0 / den)
            } else {
                Trig::default()
            };
            for (end, eta) in [(0, l[i].eta_min), (1, l[i].eta_max)] {
                let p = Trig::constant(base / den - eta).plus(nw.scale(-1.0 / den));
                out.push(Curve {
                    robot: i,
                    against: k,
                    end,
                    p,
                    q: qd,
                });
            }
        }
    }
    out
}

/// The end of the half-range on side `sign` (+1: θ ≥ 0) at opening s: the
/// first root of `F0 + s G` away from 0, `None` if the contact becomes
/// impossible (G ≤ 0) first.
fn half_range(t: &PushLine, s: Real, sign: Real) -> Option<Real> {
    let f = t.f0.plus(t.g.scale(s));
    let roots = solve_cos_sin(f.c, f.s, -f.k);
    let end = roots
        .into_iter()
        .map(|r| {
            if r * sign < 0.0 {
                r + sign * std::f64::consts::TAU
            } else {
                r
            }
        })
        .filter(|r| r * sign > 0.0)
        .fold(Real::INFINITY, |m, r| m.min(r * sign))
        * sign;
    if !end.is_finite() {
        return None;
    }
    // G must stay positive on [0, end].
    let ok = (0..=32).all(|k| t.g.eval(end * k as Real / 32.0) > 0.0);
    ok.then_some(end)
}

/// The largest opening of the four-robot cage (see the module docs), or
/// `None` when no critical configuration bounds it on either side.
pub fn cage_opening(s: &FourRobotSetting) -> Result<Option<FourCage>, FrictionError> {
    let tr = triples(s)?;
    let scale = s.base.polygon.diameter().max(1.0);
    let stol = 1e-12 * scale;
    let mut best: Option<FourCage> = None;
    for (side, t) in tr.iter().enumerate() {
        let sign = if side == 0 { 1.0 } else { -1.0 };
        let in_range = |theta: Real, open: Real| -> bool {
            if theta * sign < -1e-12 {
                return false;
            }
            half_range(t, open, sign).is_some_and(|e| theta * sign <= e * sign + 1e-9)
        };
        let mut consider = |open: Real, theta: Real, c: &Curve| {
            if open.is_finite()
                && open > stol
                && in_range(theta, open)
                && best.is_none_or(|b| open < b.opening)
            {
                best = Some(FourCage {
                    opening: open,
                    critical: FourCritical {
                        side,
                        robot: c.robot,
                        against: c.against,
                        end: c.end,
                        theta,
                    },
                });
            }
        };
        for c in critical_curves(t) {
            // (1) The boundary θ = 0.
            let q0 = c.q.eval(0.0);
            if q0.abs() > 1e-14 {
                consider(-c.p.eval(0.0) / q0, 0.0, &c);
            }
            // (2) Crossing of the contact curve: P G − Q F0 = 0.
            let tq: TrigQuadratic = crate::trig::sub(c.p.times(t.g), c.q.times(t.f0));
            for th in tq.solve() {
                let g = t.g.eval(th);
                if g > 1e-14 {
                    consider(-t.f0.eval(th) / g, th, &c);
                }
            }
            // (3) Interior minimum of s = −P/Q.
            if c.q.c != 0.0 || c.q.s != 0.0 {
                let (p, q) = (c.p, c.q);
                for th in solve_cos_sin(-p.k * q.s, p.k * q.c, -(p.s * q.c - p.c * q.s)) {
                    let qv = q.eval(th);
                    if qv.abs() > 1e-14 {
                        consider(-p.eval(th) / qv, th, &c);
                    }
                }
            }
        }
    }
    Ok(best)
}

/// An interval of orientations where the polygon can jam, and the pusher
/// it touches (0: B1, 1: B2).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct JamInterval {
    /// The pusher in contact.
    pub pusher: usize,
    /// `[θ_lo, θ_hi]`.
    pub theta: [Real; 2],
}

/// The check of §7.5 for one placement.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FourRobotCheck {
    /// Pusher placements (fractions of the grasped edge).
    pub pushers: [Real; 2],
    /// Robot centres at the end of the push (polygon frame, immobilized
    /// pose): B1, B2, then the two fixed robots.
    #[schemars(with = "[[f64; 2]; 4]")]
    pub robots: [Point2; 4],
    /// The four-robot cage, `None` when it could not be established.
    pub cage: Option<FourCage>,
    /// The pushers' start opening (`start_fraction × cage.opening`).
    pub start_opening: Real,
    /// The orientations reachable during the push, `[θ_b, θ_a]`: those at
    /// which the polygon fits in the cage at the start opening.
    pub orientation_range: [Real; 2],
    /// No two friction cones contain opposite directions (two-contact
    /// equilibria, and the edge lying on both pushers against one fixed
    /// robot, are impossible).
    pub two_contact_free: bool,
    /// Orientations with an equilibrium of three contacts, per pusher.
    pub jams: Vec<JamInterval>,
    /// Caged, no two-contact equilibrium and no jam interval.
    pub jam_free: bool,
    /// The largest friction angle at which this placement is jam-free
    /// (radians; 0 when it is not caged).
    pub max_friction_angle: Real,
}

/// The jam intervals of a placement at friction angle `alpha_f`, over the
/// orientation range at opening `start`; `None` when H1 fails.
fn jams_at(tr: &[PushLine; 2], alpha_f: Real, start: Real) -> Option<Vec<JamInterval>> {
    if !tr[0].no_two_contact_equilibrium(alpha_f) {
        return None;
    }
    let mut out = Vec::new();
    for (j, t) in tr.iter().enumerate() {
        let sign = if j == 0 { 1.0 } else { -1.0 };
        let end = half_range(t, start, sign)?;
        let (lo, hi) = if j == 0 { (0.0, end) } else { (end, 0.0) };
        // Exclude θ = 0 itself (four contacts: the final grasp).
        let eps = 1e-9 * (hi - lo).abs().max(1e-12);
        let (lo, hi) = if j == 0 {
            (lo + eps, hi)
        } else {
            (lo, hi - eps)
        };
        for iv in t.equilibrium_intervals(alpha_f, lo, hi) {
            out.push(JamInterval {
                pusher: j,
                theta: iv,
            });
        }
    }
    Some(out)
}

/// The check of §7.5 for a placement (see the module docs).
///
/// ```
/// use ics_friction::cases::unit_triangle;
/// use ics_friction::four::{check, FourRobotSetting};
/// let base = unit_triangle(0.0, 8f64.to_radians());
/// // Pushers near the ends of the bottom edge: jam-free at 8°.
/// let c = check(&FourRobotSetting::new(base.clone(), [0.1, 0.9])).unwrap();
/// assert!(c.jam_free && c.max_friction_angle > 8f64.to_radians());
/// // Both close to the middle: they act like one pusher and can jam.
/// let c = check(&FourRobotSetting::new(base, [0.45, 0.55])).unwrap();
/// assert!(!c.jam_free && !c.jams.is_empty());
/// ```
pub fn check(s: &FourRobotSetting) -> Result<FourRobotCheck, FrictionError> {
    let tc = foot_fraction(&s.base);
    let [t1, t2] = s.pushers;
    if !(t1.is_finite() && t2.is_finite() && t1 > 0.0 && t2 < 1.0 && t1 < tc && tc < t2) {
        return Err(FrictionError::invalid(
            Parameter::Placement,
            format!(
                "pusher placements must satisfy 0 < t1 < {tc:.6} < t2 < 1 (fractions of edge {}; {tc:.6} is the foot of the grasp's concurrency point), got {t1}, {t2}",
                s.base.edges[0]
            ),
        ));
    }
    if !(s.start_fraction > 0.0 && s.start_fraction <= 1.0) {
        return Err(FrictionError::invalid(
            Parameter::Placement,
            format!(
                "the start fraction must be in (0, 1] (got {})",
                s.start_fraction
            ),
        ));
    }
    let tr = triples(s)?;
    let cage = cage_opening(s)?;
    let q = robots(s);
    let alpha = s.base.friction_angle;
    let Some(cg) = cage else {
        return Ok(FourRobotCheck {
            pushers: s.pushers,
            robots: q,
            cage: None,
            start_opening: 0.0,
            orientation_range: [0.0, 0.0],
            two_contact_free: tr[0].no_two_contact_equilibrium(alpha),
            jams: Vec::new(),
            jam_free: false,
            max_friction_angle: 0.0,
        });
    };
    let start = s.start_fraction * cg.opening;
    let range = [
        half_range(&tr[1], start, -1.0).unwrap_or(0.0),
        half_range(&tr[0], start, 1.0).unwrap_or(0.0),
    ];
    let jams = jams_at(&tr, alpha, start);
    let two_contact_free = jams.is_some();
    let jams = jams.unwrap_or_default();
    let jam_free = two_contact_free && jams.is_empty();
    // Largest friction angle: bisection (equilibria only grow with α_f).
    let free = |a: Real| jams_at(&tr, a, start).is_some_and(|j| j.is_empty());
    let (mut lo, mut hi) = (0.0, tr[0].two_contact_limit());
    if free(hi * (1.0 - 1e-12)) {
        lo = hi;
    } else {
        while hi - lo > 1e-7 {
            let mid = 0.5 * (lo + hi);
            if free(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
    }
    Ok(FourRobotCheck {
        pushers: s.pushers,
        robots: q,
        cage: Some(cg),
        start_opening: start,
        orientation_range: range,
        two_contact_free,
        jams,
        jam_free,
        max_friction_angle: lo,
    })
}

/// The placements searched (fractions of the grasped edge): `n` on each
/// side of the foot, at the middles of `n` equal parts.
pub fn placement_grid(base: &JammingSetting, n: usize) -> Vec<[Real; 2]> {
    let tc = foot_fraction(base);
    let mut out = Vec::new();
    for a in 0..n {
        for b in 0..n {
            let t1 = tc * (a as Real + 0.5) / n as Real;
            let t2 = tc + (1.0 - tc) * (b as Real + 0.5) / n as Real;
            out.push([t1, t2]);
        }
    }
    out
}

/// The search of §7.5: every placement of the grid, which are jam-free at
/// the base's friction angle, and the largest friction angle at which
/// some placement is.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FourRobotSearch {
    /// Every placement checked.
    pub placements: Vec<FourRobotCheck>,
    /// Indices into `placements` of the jam-free ones.
    pub jam_free: Vec<usize>,
    /// The jam-free placement with the largest start opening (the most
    /// tolerant of where the polygon starts), if any.
    pub best: Option<usize>,
    /// The placement with the largest `max_friction_angle`, if any is caged.
    pub most_friction_tolerant: Option<usize>,
    /// The largest friction angle at which some placement is jam-free.
    pub max_friction_angle: Real,
}

/// Placements per side of the foot searched by default (thesis §7.5:
/// `ics jamming four-robots --grid`, the Python module's `grid=`).
pub const DEFAULT_GRID: usize = 8;

/// Default start opening of the pushers, as a fraction of the four-robot
/// cage opening (§7.5: the whole opening).
pub const DEFAULT_START_FRACTION: Real = 1.0;

/// Check every placement of [`placement_grid`] (`n` per side; thesis §7.5).
pub fn search(
    base: &JammingSetting,
    n: usize,
    start_fraction: Real,
) -> Result<FourRobotSearch, FrictionError> {
    search_watched(base, n, start_fraction, &Watch::none())
}

/// [`search`] reporting the placements checked (out of `n²`) to `watch`
/// and stopping with [`FrictionError::Cancelled`] when asked to.
pub fn search_watched(
    base: &JammingSetting,
    n: usize,
    start_fraction: Real,
    watch: &Watch,
) -> Result<FourRobotSearch, FrictionError> {
    if !(1..=200).contains(&n) {
        return Err(FrictionError::invalid(
            Parameter::Placement,
            format!("the grid needs 1 to 200 placements per side (got {n})"),
        ));
    }
    let mut placements = Vec::new();
    let grid = placement_grid(base, n);
    let total = grid.len() as u64;
    for (k, p) in grid.into_iter().enumerate() {
        watch.check()?;
        watch.report(k as u64, total);
        let s = FourRobotSetting {
            base: base.clone(),
            pushers: p,
            start_fraction,
        };
        placements.push(check(&s)?);
    }
    watch.report(total, total);
    let jam_free: Vec<usize> = (0..placements.len())
        .filter(|&i| placements[i].jam_free)
        .collect();
    let best = jam_free.iter().copied().max_by(|&a, &b| {
        placements[a]
            .start_opening
            .total_cmp(&placements[b].start_opening)
    });
    let most = (0..placements.len())
        .filter(|&i| placements[i].cage.is_some())
        .max_by(|&a, &b| {
            let (x, y) = (&placements[a], &placements[b]);
            x.max_friction_angle
                .total_cmp(&y.max_friction_angle)
                .then(x.start_opening.total_cmp(&y.start_opening))
        });
    let max_friction_angle = most.map_or(0.0, |i| placements[i].max_friction_angle);
    Ok(FourRobotSearch {
        placements,
        jam_free,
        best,
        most_friction_tolerant: most,
        max_friction_angle,
    })
}

/// One atomic motion of one robot, in the step format of `ics robots plan`
/// (docs/json.md), plus `group`: the steps of one group run at the same
/// time.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PlanStep {
    /// Robot (0: B1, 1: B2, 2 and 3: the fixed robots).
    pub robot: usize,
    /// Always `"line"` here.
    pub motion: StepMotion,
    /// Start of the robot's centre (world).
    #[schemars(with = "[f64; 2]")]
    pub from: Point2,
    /// End of the robot's centre (world).
    #[schemars(with = "[f64; 2]")]
    pub to: Point2,
    /// The polygon's pose after the step when it is then immobilized.
    pub pose_after: Option<Pose2>,
    /// Steps with the same group move simultaneously.
    pub group: usize,
}

/// The motion kind of a [`PlanStep`] (serialized `"line"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StepMotion {
    /// A straight segment.
    Line,
}

/// The ch. 5 push grasp executed with the four-robot strategy.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FourRobotPlan {
    /// The placement used.
    pub pushers: [Real; 2],
    /// Robot centres before the first step (world): a cage of the polygon
    /// anywhere in the four-robot ICS region around `final_pose`.
    #[schemars(with = "[[f64; 2]; 4]")]
    pub robots_start: [Point2; 4],
    /// The steps: both pushers translate along the push direction by the
    /// start opening, simultaneously (group 0).
    pub steps: Vec<PlanStep>,
    /// The pose at which the polygon ends immobilized (form closure).
    pub final_pose: Pose2,
    /// Robot centres at the end (world).
    #[schemars(with = "[[f64; 2]; 4]")]
    pub robots_final: [Point2; 4],
}

/// The plan for a checked placement with the polygon ending at `pose`.
pub fn plan(s: &FourRobotSetting, c: &FourRobotCheck, pose: Pose2) -> FourRobotPlan {
    let v = -s.base.push();
    let fin = c.robots.map(|p| pose.apply(&p));
    let mut start = fin;
    let shift: Vector2 = pose.apply_vector(&(v * c.start_opening));
    start[0] += shift;
    start[1] += shift;
    let steps = (0..2)
        .map(|j| PlanStep {
            robot: j,
            motion: StepMotion::Line,
            from: start[j],
            to: fin[j],
            pose_after: (j == 1).then_some(pose),
            group: 0,
        })
        .collect();
    FourRobotPlan {
        pushers: c.pushers,
        robots_start: start,
        steps,
        final_pose: pose,
        robots_final: fin,
    }
}
