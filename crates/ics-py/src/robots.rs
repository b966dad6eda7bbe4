//! Three disc robots (thesis ch. 5): `robots.grasp(...)` (immobilizing
//! placement, δ*, orientation range, capture triangle) and
//! `robots.plan(...)` (a manipulation plan among optional obstacles).

use crate::errors::bad_input;
use crate::part::{points, polygon_arg};
use crate::record::{to_py, value_of};
use crate::run::run_long;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{unit2, Point2, Pose2, Real};
use ics_core::Tolerances;
use ics_robots::{analyze_cage, immobilizing_grasp, PlanOptions};
use pyo3::prelude::*;
use serde_json::json;
use std::time::Instant;

fn pose_arg(p: (Real, Real, Real), what: &str) -> PyResult<Pose2> {
    if !(p.0.is_finite() && p.1.is_finite() && p.2.is_finite()) {
        return Err(bad_input(format!("{what}: expected finite x, y, θ")));
    }
    Ok(Pose2::new(p.0, p.1, p.2))
}

fn radius_arg(r: Real) -> PyResult<Real> {
    if !(r.is_finite() && r >= 0.0) {
        return Err(bad_input(format!(
            "robot_radius must be a finite non-negative number (got {r})"
        )));
    }
    Ok(r)
}

/// The immobilizing grasp of a polygon by three disc robots on `edges`
/// at `pose` (x, y, θ), and its cage analysis with robot 0 opening along
/// `direction` (degrees; default: the outward normal of its edge).
#[pyfunction]
#[pyo3(signature = (polygon, *, robot_radius, edges = (0, 1, 2), pose = (0.0, 0.0, 0.0), direction = None))]
fn robots_grasp(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    robot_radius: Real,
    edges: (usize, usize, usize),
    pose: (Real, Real, Real),
    direction: Option<Real>,
) -> PyResult<Py<PyAny>> {
    let r = radius_arg(robot_radius)?;
    let pose = pose_arg(pose, "pose")?;
    if let Some(d) = direction {
        if !d.is_finite() {
            return Err(bad_input("direction must be a finite angle in degrees"));
        }
    }
    let (_, poly, report) = polygon_arg(polygon)?;
    let edges = [edges.0, edges.1, edges.2];
    let p = &*poly;
    let an = py
        .detach(|| {
            let g = immobilizing_grasp(p, r, edges, pose)?;
            let dir = match direction {
                Some(d) => unit2(d.to_radians()),
                None => -g.world_normal(0),
            };
            analyze_cage(&g, dir)
        })
        .map_err(bad_input)?;
    let mut v = value_of(&an)?;
    v["part"] = value_of(&report)?;
    v["robots"] = value_of(&an.grasp.robots())?;
    to_py(py, &v)
}

/// Obstacles: a list of N×2 vertex arrays (or `Polygon`s), each convex.
fn obstacles_arg(obs: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<ConvexPolygon>> {
    let Some(list) = obs else {
        return Ok(Vec::new());
    };
    let mut out = Vec::new();
    for (i, o) in list.try_iter()?.enumerate() {
        let o = o?;
        if let Ok((_, p, _)) = polygon_arg(&o) {
            out.push((*p).clone());
            continue;
        }
        let v: Vec<Point2> = points(&o, 2, &format!("obstacle {i}"))?
            .iter()
            .map(|r| Point2::new(r[0], r[1]))
            .collect();
        out.push(
            ConvexPolygon::new(v, &Tolerances::default())
                .map_err(|e| bad_input(format!("obstacle {i}: {e}")))?,
        );
    }
    Ok(out)
}

/// A manipulation plan from `start` to `goal` poses (x, y, θ), as `ics
/// robots plan` computes it.
#[pyfunction]
#[pyo3(signature = (
    polygon, *, robot_radius, start, goal,
    edges = None,
    obstacles = None,
    safety = PlanOptions::default().safety,
    clearance = PlanOptions::default().clearance,
    progress = None,
))]
#[allow(clippy::too_many_arguments)]
fn robots_plan(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    robot_radius: Real,
    start: (Real, Real, Real),
    goal: (Real, Real, Real),
    edges: Option<(usize, usize, usize)>,
    obstacles: Option<&Bound<'_, PyAny>>,
    safety: Real,
    clearance: Real,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let r = radius_arg(robot_radius)?;
    let start = pose_arg(start, "start")?;
    let goal = pose_arg(goal, "goal")?;
    if !(safety > 0.0 && safety <= 1.0) {
        return Err(bad_input(format!(
            "safety must be in (0, 1] (got {safety})"
        )));
    }
    if !(clearance.is_finite() && clearance >= 0.0) {
        return Err(bad_input("clearance must be a finite non-negative number"));
    }
    let (_, poly, report) = polygon_arg(polygon)?;
    let opts = PlanOptions {
        edges: edges.map(|e| [e.0, e.1, e.2]),
        safety,
        obstacles: obstacles_arg(obstacles)?,
        clearance,
        ..Default::default()
    };
    let p = &*poly;
    let o = &opts;
    let (plan, secs) = run_long(py, progress, |_| {
        let t = Instant::now();
        let r = ics_robots::plan(p, r, start, goal, o);
        (r, t.elapsed().as_secs_f64())
    })?;
    let plan = plan.map_err(bad_input)?;
    let mut v = value_of(&plan)?;
    v["part"] = value_of(&report)?;
    v["seconds"] = json!(secs);
    to_py(py, &v)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(robots_grasp, m)?)?;
    m.add_function(wrap_pyfunction!(robots_plan, m)?)?;
    Ok(())
}
