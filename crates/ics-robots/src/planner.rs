//! Start-to-goal manipulation plans (thesis §5.4–5.5): rotate to the goal
//! orientation, then translate; among obstacles, a potential-field planner
//! chains collision-checked local plans.

use crate::error::RobotsError;
use crate::grasp::{immobilizable_triples, immobilizing_grasp, rotate, Grasp};
use crate::motion::{capabilities, Capabilities, Motion, Step};
use crate::obstacles::Scene;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::Pose2;
use ics_core::math::{perp, wrap_angle, Point2, Real, Vector2};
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
    /// Clearance kept from obstacles, beyond the robot radius and the cage
    /// displacement bound.
    pub clearance: Real,
    /// Potential-field iterations before giving up.
    pub max_iterations: usize,
}

impl Default for PlanOptions {
    fn default() -> Self {
        PlanOptions {
            edges: None,
            safety: 0.8,
            angle_fraction: 0.9,
            obstacles: Vec::new(),
            clearance: 1.0,
            max_iterations: 600,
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

/// Whether every step of a local plan starting immobilized at `pose`
/// keeps the robots, their sweeps and the caged polygon clear.
fn local_clear(
    scene: &Scene,
    caps: &Capabilities,
    pose: &Pose2,
    steps: &[Step],
    opts: &PlanOptions,
) -> bool {
    let r = caps.grasp.robot_radius;
    let poly = &caps.grasp.polygon;
    let mut p = *pose;
    for chunk in steps.chunks(3) {
        // chunk = [park, arc, return] of one rotation with robot chunk[0].robot parked.
        let rho = caps.roles[chunk[0].robot].displacement;
        for s in chunk {
            if !scene.step_clear(s, r, opts.clearance) {
                return false;
            }
        }
        if let Motion::Arc { center, angle } = chunk[1].motion {
            let reach = poly
                .vertices()
                .iter()
                .map(|v| (p.apply(v) - center).norm())
                .fold(0.0, Real::max)
                + rho;
            let n =
                ((angle.abs() * reach / opts.clearance.max(1e-9)).ceil() as usize).clamp(1, 5000);
            let ds = angle / n as Real;
            let extra = reach * ds.abs();
            for k in 0..=n {
                let q = p.rotated_about(&center, ds * k as Real);
                if !scene.footprint_clear(poly, &q, rho + extra, opts.clearance) {
                    return false;
                }
            }
            p = p.rotated_about(&center, angle);
        }
    }
    true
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
    let mut steps = vec![Step {
        robot: 0,
        motion: Motion::Line,
        from: robots_start[0],
        to: q[0],
        pose_after: Some(start),
    }];
    if !scene.obstacles.is_empty() {
        if !robots_start
            .iter()
            .all(|c| scene.disc_clear(c, radius, opts.clearance))
            || !scene.footprint_clear(polygon, &start, role0.displacement, opts.clearance)
            || !scene.step_clear(&steps[0], radius, opts.clearance)
        {
            return Err(RobotsError::NoPlan(
                "the start cage collides with an obstacle".into(),
            ));
        }
        if !caps
            .robots_at(&goal)
            .iter()
            .all(|c| scene.disc_clear(c, radius, opts.clearance))
            || !scene.footprint_clear(polygon, &goal, 0.0, opts.clearance)
        {
            return Err(RobotsError::NoPlan(
                "the goal grasp collides with an obstacle".into(),
            ));
        }
    }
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
    } else {
        // Rotate at the start if clear; otherwise plan to a pre-goal pose
        // from which the same rotation lands on the goal.
        let rot = rotation_plan(&caps, &start, dtheta, frac);
        let rotate_first = local_clear(&scene, &caps, &start, &rot.steps, opts);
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
            if !local_clear(&scene, &caps, &pre_exact, &rot2.steps, opts) {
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
            if iterations > opts.max_iterations {
                return Err(RobotsError::NoPlan(format!(
                    "the potential field did not reach the goal in {} iterations",
                    opts.max_iterations
                )));
            }
            let rem = target - cur.translation;
            if rem.norm() <= step_len {
                if let Ok(tr) = translation_plan(&caps, &cur, &rem, frac) {
                    if local_clear(&scene, &caps, &cur, &tr.steps, opts) {
                        steps.extend(tr.steps);
                        waypoints.extend(tr.poses);
                        break;
                    }
                }
            }
            let f = potential_direction(&scene, polygon, &cur, &target, influence);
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
                if local_clear(&scene, &caps, &cur, &tr.steps, opts) {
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
    })
}
