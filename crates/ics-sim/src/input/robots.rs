//! `ics robots plan` (ch. 5) and `ics robots navigate|follow` (ch. 6)
//! results, read through [`PlanReport`] and [`NavigationReport`].

use super::{bad, polygon_of, robots3, typed, InputError, Kind};
use crate::navigation::NavigationInput;
use crate::robot_plan::RobotPlanInput;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::Point2;
use ics_robots::follow::PosePath;
use ics_robots::micad::micad;
use ics_robots::motion::{capabilities, Motion, Step};
use ics_robots::report::{polygon_radius, NavigationReport, PlanReport};
use ics_robots::{immobilizing_grasp, RobotsError};
use serde_json::Value;

fn recomputing(what: &str) -> impl Fn(RobotsError) -> InputError + '_ {
    move |e| InputError(format!("recomputing {what}: {e}"))
}

/// The obstacles of a plan made among `counted` obstacles: the report
/// does not list them, so they come from the plan's `--obstacles FILE`.
fn obstacles_for(
    counted: usize,
    extra: Option<Vec<ConvexPolygon>>,
) -> Result<Vec<ConvexPolygon>, InputError> {
    let obstacles = extra.unwrap_or_default();
    if obstacles.len() != counted {
        return bad(format!(
            "the plan was made among {counted} obstacles but {} are given (pass the plan's --obstacles FILE)",
            obstacles.len()
        ));
    }
    Ok(obstacles)
}

fn check_steps(steps: &[Step]) -> Result<(), InputError> {
    for (k, s) in steps.iter().enumerate() {
        if s.robot > 2 {
            return bad(format!("steps[{k}].robot: 0, 1 or 2"));
        }
        let finite = |p: &Point2| p.x.is_finite() && p.y.is_finite();
        if !finite(&s.from) || !finite(&s.to) {
            return bad(format!("steps[{k}]: coordinates must be finite"));
        }
    }
    Ok(())
}

/// An `ics robots plan` result; `extra` are the obstacles of the plan
/// (its `--obstacles FILE`), required when `counts.obstacles` is not 0.
/// The grasp and the capture triangles are recomputed from the polygon,
/// the radius, the edges, the start and the safety factor, and checked
/// against `robots_start`.
pub fn robot_plan(
    v: &Value,
    extra: Option<Vec<ConvexPolygon>>,
) -> Result<RobotPlanInput, InputError> {
    let r: PlanReport = typed(v, Kind::RobotsPlan)?;
    let polygon = polygon_of(&r.part)?;
    let radius = r.robots.robot_radius;
    let grasp =
        immobilizing_grasp(&polygon, radius, r.edges, r.start).map_err(recomputing("the grasp"))?;
    let Some(r0) = r.roles.first() else {
        return bad("roles: empty");
    };
    if !(r0.capture_delta > 0.0 && r0.plan_delta > 0.0) {
        return bad("roles[0]: capture_delta and plan_delta must be positive");
    }
    let safety = r0.plan_delta / r0.capture_delta;
    let caps = capabilities(&grasp, safety).map_err(recomputing("the grasp"))?;
    let robots_start = robots3(&r.robots_start, "robots_start")?;
    let scale = polygon.diameter().max(1.0);
    let q = grasp.robots();
    let apex = grasp.pose.apply(&caps.roles[0].triangle.vertices[0]);
    if (robots_start[0] - apex).norm() > 1e-6 * scale
        || (robots_start[1] - q[1]).norm() > 1e-6 * scale
        || (robots_start[2] - q[2]).norm() > 1e-6 * scale
    {
        return bad("robots_start differs from the grasp recomputed from the polygon, radius, edges and start");
    }
    check_steps(&r.steps)?;
    Ok(RobotPlanInput {
        polygon,
        radius,
        grasp,
        caps,
        robots_start,
        steps: r.steps,
        final_pose: r.final_pose,
        obstacles: obstacles_for(r.counts.obstacles, extra)?,
    })
}

/// An `ics robots navigate` or `ics robots follow` result; `extra` are
/// the obstacles of a navigation (its `--obstacles FILE`). The capture
/// discs are recomputed from the polygon, the radius and the edges and
/// checked against `micad`; the steps must come in groups of three
/// simultaneous line motions (robots 0, 1, 2), each starting where the
/// previous one ended, from `robots_start`, the last group ending at the
/// goal's immobilizing points.
pub fn navigation(
    v: &Value,
    kind: Kind,
    extra: Option<Vec<ConvexPolygon>>,
) -> Result<NavigationInput, InputError> {
    let r: NavigationReport = typed(v, kind)?;
    let polygon = polygon_of(&r.part)?;
    let radius = r.robots.robot_radius;
    let m = micad(&polygon, radius, r.micad.edges).map_err(recomputing("the capture discs"))?;
    let scale = polygon.diameter().max(1.0);
    let tol = 1e-6 * scale;
    let centers = robots3(&r.micad.centers, "micad.centers")?;
    if (m.radius - r.micad.radius).abs() > tol
        || (0..3).any(|i| (m.centers[i] - centers[i]).norm() > tol)
    {
        return bad(format!(
            "micad: radius {} and centres differ from the capture discs recomputed from the polygon, radius and edges {:?} (radius {})",
            r.micad.radius, r.micad.edges, m.radius
        ));
    }
    if r.path.is_empty() {
        return bad("path: empty");
    }
    let path = PosePath::new(r.path.clone(), polygon_radius(&polygon))
        .map_err(|e| InputError(format!("path: {e}")))?;
    let robots_start = robots3(&r.robots_start, "robots_start")?;
    let p0 = path.at(0.0);
    if (0..3).any(|i| (robots_start[i] - m.robots_at(&p0)[i]).norm() > tol) {
        return bad(
            "robots_start does not immobilize the path's first pose with the recomputed discs",
        );
    }
    check_steps(&r.steps)?;
    let mut q = robots_start;
    for (g, chunk) in r.steps.chunks(3).enumerate() {
        let ok = chunk.len() == 3
            && chunk.iter().enumerate().all(|(i, s)| {
                s.robot == i
                    && s.group == g
                    && s.motion == Motion::Line
                    && s.step_size.is_some_and(|d| d.is_finite() && d >= 0.0)
                    && (s.from - q[i]).norm() <= tol
            });
        if !ok {
            return bad(format!(
                "steps[{}..]: expected group {g}: three line motions of robots 0, 1, 2 from where the robots are, with a step_size",
                3 * g
            ));
        }
        for (i, s) in chunk.iter().enumerate() {
            q[i] = s.to;
        }
    }
    let goal = path.at(path.length());
    if (0..3).any(|i| (q[i] - m.robots_at(&goal)[i]).norm() > tol) {
        return bad(
            "the last group does not end at the immobilizing points of the path's last pose",
        );
    }
    let obstacles = obstacles_for(r.counts.obstacles, extra)?;
    NavigationInput::new(m, path, robots_start, &r.steps, r.final_pose, obstacles)
        .map_err(InputError)
}
