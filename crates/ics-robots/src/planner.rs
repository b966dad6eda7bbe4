//! Start-to-goal manipulation plans (thesis §5.4–5.5): rotate to the goal
//! orientation, then translate; among obstacles, a potential-field planner
//! chains collision-checked local plans.

use crate::clearance::ObstacleSet;
use crate::envelope::Envelope;
use crate::error::RobotsError;
use crate::global::{global_path, GlobalOptions};
use crate::grasp::{immobilizable_triples, immobilizing_grasp, rotate, rotate_about, Grasp};
use crate::motion::{capabilities, Capabilities, Motion, Step};
use crate::obstacles::Scene;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::Pose2;
use ics_core::math::{perp, wrap_angle, Point2, Real, Vector2};
use ics_core::watch::Watch;
use serde::{Deserialize, Serialize};

/// Planner settings.
#[derive(Clone, Debug)]
pub struct PlanOptions {
    /// The three edges (robot 0's first); `None` picks the triple whose
    /// weakest rotation is largest.
    pub edges: Option<[usize; 3]>,
    /// Planning opening as a fraction of each `capture_delta`, in (0, 1].
    pub safety: Real,
    /// Each rotation uses at most this fraction of its largest angle.
    pub angle_fraction: Real,
    /// Obstacles (empty: plain rotate-then-translate).
    pub obstacles: Vec<ConvexPolygon>,
    /// Clearance kept from obstacles by the robots and by every caged pose
    /// of the polygon: the larger of this (absolute) and
    /// `relative_clearance` × the polygon's diameter.
    pub clearance: Real,
    /// The clearance as a fraction of the polygon's diameter (default 1%;
    /// the former default, an absolute 1, made small parts fail).
    pub relative_clearance: Real,
    /// How to move among obstacles.
    pub obstacle_planner: ObstaclePlanner,
    /// Potential-field iterations before giving up.
    pub max_iterations: usize,
    /// The global path (thesis §6.4) for [`ObstaclePlanner::Global`].
    pub global: GlobalOptions,
    /// ε of the global path, as a fraction of the polygon's diameter.
    pub epsilon: Real,
}

/// How `plan` moves among obstacles.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ObstaclePlanner {
    /// Follow the global path of §6.4 (the same as `navigate`) with the
    /// rotations and translations of §5.4.
    #[default]
    Global,
    /// The potential field of §5.5.
    PotentialField,
}

impl std::str::FromStr for ObstaclePlanner {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "global" => Ok(ObstaclePlanner::Global),
            "potential" | "potential-field" => Ok(ObstaclePlanner::PotentialField),
            _ => Err(format!("unknown planner '{s}' (global or potential)")),
        }
    }
}

impl std::fmt::Display for ObstaclePlanner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            ObstaclePlanner::Global => "global",
            ObstaclePlanner::PotentialField => "potential",
        })
    }
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            edges: None,
            safety: 0.8,
            angle_fraction: 0.9,
            obstacles: Vec::new(),
            clearance: 0.0,
            relative_clearance: 0.01,
            obstacle_planner: ObstaclePlanner::default(),
            max_iterations: 600,
            global: GlobalOptions::default(),
            epsilon: 0.02,
        }
    }
}

/// A manipulation plan.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct RobotPlan {
    /// The grasp used, at the start pose.
    pub grasp: Grasp,
    /// The capabilities (polygon frame).
    pub capabilities: Capabilities,
    /// Robot centres before the first step: a cage of the polygon at the
    /// start pose (robot 0 opened by its planning opening).
    pub robots_start: [Point2; 3],
    /// The steps, one robot motion each.
    pub steps: Vec<Step>,
    /// The immobilized poses visited (start, after each rotation, goal).
    pub waypoints: Vec<Pose2>,
    /// The final pose (equal to the goal up to rounding).
    pub final_pose: Pose2,
    /// Potential-field iterations used (0 without obstacles).
    pub iterations: usize,
    /// The global path followed among obstacles (empty otherwise).
    pub path: Vec<Pose2>,
}

/// A plan's net effect: the pose after its steps and the steps.
struct Local {
    steps: Vec<Step>,
    poses: Vec<Pose2>,
    end: Pose2,
}

fn rotation_plan(caps: &Capabilities, pose: &Pose2, delta: Real, frac: Real) -> Local {
    let mut out = Local {
        steps: Vec::new(),
        poses: Vec::new(),
        end: *pose,
    };
    if delta.abs() < 1e-13 {
        return out;
    }
    let sign = delta.signum();
    let si = if sign > 0.0 { 0 } else { 1 };
    let mv = caps
        .roles
        .iter()
        .flat_map(|r| [r.rotations[0][si], r.rotations[1][si]])
        .max_by(|a, b| a.max_angle.total_cmp(&b.max_angle))
        .expect("three roles");
    let n = (delta.abs() / (frac * mv.max_angle)).ceil().max(1.0) as usize;
    let phi = delta.abs() / n as Real;
    let mut p = *pose;
    for _ in 0..n {
        let (s, after) = caps.rotation_steps(&p, &mv, phi);
        out.steps.extend(s);
        out.poses.push(after);
        p = after;
    }
    out.end = p;
    out
}

/// Solve `target = f_a(φa) + f_b(φb)` (families of roles a, b) by Newton's
/// method from the linearization; `None` when it fails or leaves the limits.
fn solve_pair(
    caps: &Capabilities,
    pose: &Pose2,
    a: usize,
    b: usize,
    target: &Vector2,
    frac: Real,
) -> Option<[Real; 2]> {
    let q = caps.robots_at(pose);
    let w = |m: usize| q[(m + 2) % 3] - q[(m + 1) % 3];
    let (wa, wb) = (w(a), w(b));
    let solve2 = |c1: Vector2, c2: Vector2, r: Vector2| -> Option<[Real; 2]> {
        let det = c1.x * c2.y - c1.y * c2.x;
        if det.abs() < 1e-14 * (c1.norm() * c2.norm()).max(1e-300) {
            return None;
        }
        Some([
            (r.x * c2.y - r.y * c2.x) / det,
            (c1.x * r.y - c1.y * r.x) / det,
        ])
    };
    let mut x = solve2(perp(&wa), perp(&wb), *target)?;
    let scale = target.norm().max(wa.norm()).max(1e-300);
    for _ in 0..50 {
        let f = rotate(&wa, x[0]) - wa + rotate(&wb, x[1]) - wb - target;
        if f.norm() < 1e-14 * scale {
            break;
        }
        let d = solve2(rotate(&perp(&wa), x[0]), rotate(&perp(&wb), x[1]), -f)?;
        x = [x[0] + d[0], x[1] + d[1]];
        if !x.iter().all(|v| v.is_finite() && v.abs() < 3.0) {
            return None;
        }
    }
    let f = rotate(&wa, x[0]) - wa + rotate(&wb, x[1]) - wb - target;
    if f.norm() > 1e-11 * scale {
        return None;
    }
    let ok = |m: usize, phi: Real| phi.abs() <= frac * caps.family_limit(m, phi >= 0.0);
    (ok(a, x[0]) && ok(b, x[1])).then_some(x)
}

fn translation_plan(
    caps: &Capabilities,
    pose: &Pose2,
    t: &Vector2,
    frac: Real,
) -> Result<Local, RobotsError> {
    let mut out = Local {
        steps: Vec::new(),
        poses: Vec::new(),
        end: *pose,
    };
    if t.norm() < 1e-13 {
        return Ok(out);
    }
    let mut best: Option<(usize, usize, usize, [Real; 2])> = None;
    for (a, b) in [(0, 1), (1, 2), (0, 2)] {
        for n in 1..=4000usize {
            if best.is_some_and(|bb| n >= bb.0) {
                break;
            }
            if let Some(x) = solve_pair(caps, pose, a, b, &(t / n as Real), frac) {
                best = Some((n, a, b, x));
                break;
            }
        }
    }
    let (n, a, b, x) = best.ok_or_else(|| {
        RobotsError::NoPlan(format!(
            "translation by ({:.3}, {:.3}) cannot be decomposed into rotations",
            t.x, t.y
        ))
    })?;
    let mut p = *pose;
    let start = pose.translation;
    for i in 0..n {
        for (m, phi) in [(a, x[0]), (b, x[1])] {
            if phi.abs() < 1e-15 {
                continue;
            }
            let (s, mut after) = caps.translation_steps(&p, m, phi);
            out.steps.extend(s);
            if i + 1 == n && m == b {
                // Land exactly on the target (the chunks sum to t).
                after.translation = start + t;
            }
            // The last step of the family carries the pose.
            if let Some(last) = out.steps.last_mut() {
                last.pose_after = Some(after);
            }
            out.poses.push(after);
            p = after;
        }
    }
    p.translation = start + t;
    out.end = p;
    Ok(out)
}

fn choose_capabilities(
    polygon: &ConvexPolygon,
    radius: Real,
    start: &Pose2,
    opts: &PlanOptions,
) -> Result<(Grasp, Capabilities), RobotsError> {
    if let Some(e) = opts.edges {
        let g = immobilizing_grasp(polygon, radius, e, *start)?;
        let c = capabilities(&g, opts.safety)?;
        return Ok((g, c));
    }
    let mut best: Option<(Real, Grasp, Capabilities)> = None;
    for g in immobilizable_triples(polygon, radius) {
        let Ok(c) = capabilities(&g, opts.safety) else {
            continue;
        };
        let score = (0..3)
            .flat_map(|m| [c.family_limit(m, true), c.family_limit(m, false)])
            .fold(Real::INFINITY, Real::min);
        if best.as_ref().is_none_or(|b| score > b.0) {
            best = Some((score, g.at_pose(*start), c));
        }
    }
    best.map(|(_, g, c)| (g, c)).ok_or_else(|| {
        RobotsError::NoPlan(
            "no edge triple of the polygon admits a grasp that can be manipulated".into(),
        )
    })
}

/// The obstacle tests of a plan: robot sweeps (with the clearance) and
/// the envelope of every caged configuration against the obstacles grown
/// by the clearance.
struct Checker {
    scene: Scene,
    grown: ObstacleSet,
    clearance: Real,
}

/// A triangle containing the arc of `a` about `c` by `phi` (|φ| < π/2):
/// the chord's ends and the meeting point of the end tangents.
fn arc_cover(a: &Point2, c: &Point2, phi: Real) -> [Point2; 3] {
    let b = rotate_about(a, c, phi);
    let mid = rotate_about(a, c, 0.5 * phi);
    let apex = c + (mid - c) / (0.5 * phi).cos();
    [*a, b, apex]
}

impl Checker {
    fn envelope_clear(&self, caps: &Capabilities, robots: &[Point2; 3]) -> bool {
        let g = &caps.grasp;
        let env = Envelope::new(&g.polygon, &g.lines, robots);
        self.grown.envelope_clear(&env)
    }
    fn body_clear(&self, caps: &Capabilities, pose: &Pose2) -> bool {
        self.scene
            .footprint_clear(&caps.grasp.polygon, pose, 0.0, self.clearance)
    }
}

/// Whether every step of a local plan starting immobilized at `pose`
/// keeps the robots, their sweeps and every caged pose of the polygon
/// clear. Each rotation is [park, arc, return] with one robot parked: the
/// cage configurations of a line motion are covered by its two ends, those
/// of an arc by the corners of small triangles containing it (robot i
/// enters only its own constraint, linearly: the argument of Lemma 8), and
/// each corner's envelope is tested exactly (§6.4).
fn local_clear(chk: &Checker, caps: &Capabilities, pose: &Pose2, steps: &[Step]) -> bool {
    let r = caps.grasp.robot_radius;
    let mut p = *pose;
    for chunk in steps.chunks(3) {
        for s in chunk {
            if !chk.scene.step_clear(s, r, chk.clearance) {
                return false;
            }
        }
        let q = caps.robots_at(&p);
        let (park, arc, ret) = (&chunk[0], &chunk[1], &chunk[2]);
        let m = park.robot;
        let mut parked = q;
        parked[m] = park.to;
        if !chk.envelope_clear(caps, &parked) {
            return false;
        }
        if let Motion::Arc { center, angle } = arc.motion {
            let n = (angle.abs() / 0.1).ceil().max(1.0) as usize;
            let k = arc.robot;
            for i in 0..n {
                let a = rotate_about(&arc.from, &center, angle * i as Real / n as Real);
                for c in arc_cover(&a, &center, angle / n as Real) {
                    let mut qq = parked;
                    qq[k] = c;
                    if !chk.envelope_clear(caps, &qq) {
                        return false;
                    }
                }
            }
            let mut back = parked;
            back[k] = arc.to;
            if !chk.envelope_clear(caps, &back) {
                return false;
            }
            p = p.rotated_about(&center, angle);
        }
        let _ = ret;
        if !chk.body_clear(caps, &p) {
            return false;
        }
    }
    true
}

/// Follow the global path with rotations and translations (§5.4), each
/// chunk checked by [`local_clear`]. A chunk that collides is retried with
/// smaller capture openings (`levels`: the same grasp, so every level
/// starts and ends at the same immobilized poses), then halved.
fn follow_global(
    chk: &Checker,
    levels: &[Capabilities],
    path: &[Pose2],
    frac: Real,
) -> Result<(Vec<Step>, Pose2), RobotsError> {
    let caps = &levels[0];
    let mut steps = Vec::new();
    let mut cur = path[0];
    // Chunk limits: the smallest rotation and translation capabilities.
    let rot_cap = caps
        .roles
        .iter()
        .flat_map(|r| {
            [
                r.rotations[0][0].max_angle,
                r.rotations[0][1].max_angle,
                r.rotations[1][0].max_angle,
                r.rotations[1][1].max_angle,
            ]
        })
        .fold(Real::INFINITY, Real::min)
        * frac;
    let q0 = caps.robots_at(&Pose2::identity());
    let tr_cap = (0..3)
        .map(|m| {
            let l = (q0[(m + 2) % 3] - q0[(m + 1) % 3]).norm();
            2.0 * l
                * (0.5 * frac * caps.family_limit(m, true).min(caps.family_limit(m, false))).sin()
        })
        .fold(Real::INFINITY, Real::min);
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        let pieces = ((b.theta - a.theta).abs() / rot_cap)
            .max((b.translation - a.translation).norm() / tr_cap)
            .ceil()
            .max(1.0) as usize;
        let mut u = 0.0;
        let mut du = 1.0 / pieces as Real;
        while u < 1.0 - 1e-12 {
            let v = (u + du).min(1.0);
            let target = Pose2 {
                theta: a.theta + (b.theta - a.theta) * v,
                translation: a.translation + (b.translation - a.translation) * v,
            };
            let mut done = false;
            for lc in levels {
                let rot = rotation_plan(lc, &cur, target.theta - cur.theta, frac);
                if !local_clear(chk, lc, &cur, &rot.steps) {
                    continue;
                }
                let rest = target.translation - rot.end.translation;
                let Ok(tr) = translation_plan(lc, &rot.end, &rest, frac) else {
                    continue;
                };
                if local_clear(chk, lc, &rot.end, &tr.steps) {
                    steps.extend(rot.steps);
                    steps.extend(tr.steps);
                    cur = Pose2 {
                        theta: rot.end.theta,
                        translation: target.translation,
                    };
                    done = true;
                    break;
                }
            }
            if done {
                u = v;
                du = (du * 2.0).min(1.0 / pieces as Real);
            } else {
                du *= 0.5;
                if du < 1e-4 / pieces as Real {
                    return Err(RobotsError::NoPlan(format!(
                        "the ch. 5 motions cannot follow the global path near ({:.3}, {:.3}, {:.3}) without touching an obstacle",
                        cur.translation.x, cur.translation.y, cur.theta
                    )));
                }
            }
        }
    }
    Ok((steps, cur))
}

fn potential_direction(
    scene: &Scene,
    poly: &ConvexPolygon,
    pose: &Pose2,
    goal: &Vector2,
    influence: Real,
) -> Vector2 {
    let x = pose.translation;
    let to_goal = goal - x;
    let mut f = if to_goal.norm() > 0.0 {
        to_goal / to_goal.norm()
    } else {
        Vector2::zeros()
    };
    for (o, d) in scene.footprint_distances(poly, pose) {
        let d = d.max(1e-6);
        if d < influence {
            // Push away from the obstacle's nearest vertex-or-edge point to x.
            let c = nearest_point(o, &Point2::from(x));
            let away = x - c.coords;
            if away.norm() > 0.0 {
                let k = (1.0 / d - 1.0 / influence) * influence * influence / (d * d).max(1e-12);
                f += away / away.norm() * k.min(50.0);
            }
        }
    }
    f
}

fn nearest_point(o: &ConvexPolygon, p: &Point2) -> Point2 {
    let mut best = (Real::INFINITY, *p);
    for k in 0..o.len() {
        let (a, b) = o.edge(k);
        let ab = b - a;
        let u = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
        let c = a + ab * u;
        let d = (p - c).norm();
        if d < best.0 {
            best = (d, c);
        }
    }
    best.1
}

/// Plan from `start` to `goal` with three robots of radius `radius`
/// (thesis §5.4–5.5). Without obstacles: grasp (robot 0 closes from its
/// planning opening), rotate to the goal orientation, translate. With
/// obstacles: rotate where it is collision-free (start, else goal), and move
/// between by a potential field whose local plans are checked for
/// collisions of the robots, their sweeps, and the polygon dilated by its
/// cage displacement bound.
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_robots::{plan, PlanOptions};
/// use ics_core::math::Pose2;
/// let tri = equilateral_triangle(125.0);
/// let p = plan(&tri, 31.0, Pose2::new(0.0, 0.0, 0.0), Pose2::new(100.0, 50.0, 1.0), &PlanOptions::default()).unwrap();
/// let f = p.final_pose;
/// assert!((f.translation - nalgebra::Vector2::new(100.0, 50.0)).norm() < 1e-6);
/// assert!((f.theta - 1.0).abs() < 1e-9);
/// ```
pub fn plan(
    polygon: &ConvexPolygon,
    radius: Real,
    start: Pose2,
    goal: Pose2,
    opts: &PlanOptions,
) -> Result<RobotPlan, RobotsError> {
    plan_watched(polygon, radius, start, goal, opts, &Watch::none())
}

/// [`plan`] reporting its progress to `watch` (the global planner's
/// samples out of its budget, or the potential field's iterations out of
/// `max_iterations`) and stopping with [`RobotsError::Cancelled`] when
/// asked to (thesis §5.5, §6.4).
pub fn plan_watched(
    polygon: &ConvexPolygon,
    radius: Real,
    start: Pose2,
    goal: Pose2,
    opts: &PlanOptions,
    watch: &Watch,
) -> Result<RobotPlan, RobotsError> {
    for (name, p) in [("start", &start), ("goal", &goal)] {
        if !(p.theta.is_finite() && p.translation.iter().all(|v| v.is_finite())) {
            return Err(RobotsError::InvalidParameter(format!(
                "{name} pose must be finite"
            )));
        }
    }
    if !(opts.angle_fraction > 0.0 && opts.angle_fraction < 1.0) {
        return Err(RobotsError::InvalidParameter(
            "angle fraction must be in (0, 1)".into(),
        ));
    }
    let (grasp, caps) = choose_capabilities(polygon, radius, &start, opts)?;
    let role0 = &caps.roles[0];
    let q = grasp.robots();
    let open_dir = -grasp.world_normal(0);
    let robots_start = [q[0] + open_dir * role0.plan_delta, q[1], q[2]];
    let scene = Scene {
        obstacles: opts.obstacles.clone(),
    };
    let clearance = opts
        .clearance
        .max(opts.relative_clearance * polygon.diameter());
    if !(clearance.is_finite() && clearance >= 0.0) {
        return Err(RobotsError::InvalidParameter(
            "clearance must be finite and non-negative".into(),
        ));
    }
    let chk = Checker {
        grown: ObstacleSet::new(
            opts.obstacles
                .iter()
                .map(|o| crate::clearance::offset_polygon(o, clearance))
                .collect(),
        ),
        scene,
        clearance,
    };
    let scene = &chk.scene;
    let mut steps = vec![Step {
        robot: 0,
        motion: Motion::Line,
        from: robots_start[0],
        to: q[0],
        pose_after: Some(start),
        group: 0,
        step_size: None,
    }];
    if !scene.obstacles.is_empty() {
        if !robots_start
            .iter()
            .all(|c| scene.disc_clear(c, radius, clearance))
            || !chk.envelope_clear(&caps, &robots_start)
            || !scene.step_clear(&steps[0], radius, clearance)
        {
            return Err(RobotsError::NoPlan(
                "the start cage (robot 0 opened by its planning opening) lets the polygon touch an obstacle".into(),
            ));
        }
        if !caps
            .robots_at(&goal)
            .iter()
            .all(|c| scene.disc_clear(c, radius, clearance))
            || !scene.footprint_clear(polygon, &goal, 0.0, clearance)
        {
            return Err(RobotsError::NoPlan(
                "the goal grasp collides with an obstacle".into(),
            ));
        }
    }
    let mut path = Vec::new();
    let mut waypoints = vec![start];
    let dtheta = wrap_angle(goal.theta - start.theta);
    let frac = opts.angle_fraction;
    let mut iterations = 0;
    if scene.obstacles.is_empty() {
        let rot = rotation_plan(&caps, &start, dtheta, frac);
        steps.extend(rot.steps);
        waypoints.extend(rot.poses);
        let tr = translation_plan(
            &caps,
            &rot.end,
            &(goal.translation - rot.end.translation),
            frac,
        )?;
        steps.extend(tr.steps);
        waypoints.extend(tr.poses);
    } else if opts.obstacle_planner == ObstaclePlanner::Global {
        let grow = 2.0 * radius + opts.epsilon * polygon.diameter();
        let set = ObstacleSet::new(opts.obstacles.clone());
        let bounds = crate::navigate::sampling_bounds(polygon, grow, &set, &start, &goal);
        path = global_path(
            polygon,
            grow,
            &set,
            &start,
            &goal,
            bounds,
            &opts.global,
            watch,
        )?;
        let mut levels = vec![caps.clone()];
        for k in 1..5 {
            let safety = opts.safety / (1 << (2 * k)) as Real;
            if let Ok(c) = capabilities(&grasp, safety) {
                levels.push(c);
            }
        }
        let (s, _) = follow_global(&chk, &levels, &path, frac)?;
        steps.extend(s);
    } else {
        // Rotate at the start if clear; otherwise plan to a pre-goal pose
        // from which the same rotation lands on the goal.
        let rot = rotation_plan(&caps, &start, dtheta, frac);
        let rotate_first = local_clear(&chk, &caps, &start, &rot.steps);
        let mut cur = start;
        let mut target = goal.translation;
        let mut tail = None;
        if rotate_first {
            steps.extend(rot.steps);
            waypoints.extend(rot.poses);
            cur = rot.end;
        } else {
            // pre ∘ M = goal with M the rotation's effect in the polygon frame.
            let probe = rotation_plan(&caps, &Pose2::identity(), dtheta, frac);
            let m = probe.end;
            let pre_theta = goal.theta - m.theta;
            let pre_t = goal.translation - rotate(&m.translation, pre_theta);
            let pre = Pose2 {
                theta: start.theta,
                translation: pre_t,
            };
            // The rotation is planned from `pre` (orientation start.theta ≡ pre_theta).
            let pre_exact = Pose2 {
                theta: pre_theta,
                translation: pre_t,
            };
            let rot2 = rotation_plan(&caps, &pre_exact, dtheta, frac);
            if !local_clear(&chk, &caps, &pre_exact, &rot2.steps) {
                return Err(RobotsError::NoPlan(
                    "rotating to the goal orientation collides both at the start and at the goal"
                        .into(),
                ));
            }
            target = pre.translation;
            tail = Some(rot2);
        }
        // Potential field over translations.
        let cap = (0..3)
            .map(|m| {
                let q = caps.robots_at(&Pose2::identity());
                let l = (q[(m + 2) % 3] - q[(m + 1) % 3]).norm();
                2.0 * l
                    * (0.5 * frac * caps.family_limit(m, true).min(caps.family_limit(m, false)))
                        .sin()
            })
            .fold(Real::INFINITY, Real::min);
        let step_len = cap.max(1e-6);
        let influence = 1.5 * polygon.diameter();
        let mut rng = ics_core::rng::SplitMix64::new(7);
        loop {
            iterations += 1;
            watch.check()?;
            watch.report(iterations as u64, opts.max_iterations as u64);
            if iterations > opts.max_iterations {
                return Err(RobotsError::NoPlan(format!(
                    "the potential field did not reach the goal in {} iterations",
                    opts.max_iterations
                )));
            }
            let rem = target - cur.translation;
            if rem.norm() <= step_len {
                if let Ok(tr) = translation_plan(&caps, &cur, &rem, frac) {
                    if local_clear(&chk, &caps, &cur, &tr.steps) {
                        steps.extend(tr.steps);
                        waypoints.extend(tr.poses);
                        break;
                    }
                }
            }
            let f = potential_direction(scene, polygon, &cur, &target, influence);
            let base = if f.norm() > 0.0 {
                f / f.norm()
            } else {
                rem / rem.norm()
            };
            let mut moved = false;
            for attempt in 0..24usize {
                let ang = if attempt == 0 {
                    0.0
                } else {
                    let k = attempt.div_ceil(2) as Real;
                    let s = if attempt % 2 == 1 { 1.0 } else { -1.0 };
                    s * k * 0.26 + 0.1 * (rng.next_f64() - 0.5)
                };
                let len = step_len.min(rem.norm()) * if attempt > 12 { 0.5 } else { 1.0 };
                let d = rotate(&base, ang) * len;
                let Ok(tr) = translation_plan(&caps, &cur, &d, frac) else {
                    continue;
                };
                if local_clear(&chk, &caps, &cur, &tr.steps) {
                    steps.extend(tr.steps);
                    waypoints.extend(tr.poses);
                    cur = tr.end;
                    moved = true;
                    break;
                }
            }
            if !moved {
                return Err(RobotsError::NoPlan(
                    "the potential field is stuck (no collision-free local plan)".into(),
                ));
            }
        }
        if let Some(rot2) = tail {
            steps.extend(rot2.steps);
            waypoints.extend(rot2.poses);
        }
    }
    for (k, s) in steps.iter_mut().enumerate() {
        s.group = k;
    }
    let final_pose = steps
        .iter()
        .rev()
        .find_map(|s| s.pose_after)
        .unwrap_or(start);
    // Every immobilized pose, in order (the first step's is the start).
    let waypoints: Vec<Pose2> = steps.iter().filter_map(|s| s.pose_after).collect();
    Ok(RobotPlan {
        grasp,
        capabilities: caps,
        robots_start,
        steps,
        waypoints,
        final_pose,
        iterations,
        path,
    })
}
