//! Three disc robots (thesis ch. 5–6), as `ics robots grasp|plan|micad|
//! follow|navigate` compute them, with the typed results of
//! `ics_robots::report`: `robots.grasp(...)` (immobilizing placement, δ*,
//! orientation range, capture triangle), `robots.plan(...)` (a manipulation
//! plan, optionally among obstacles), `robots.micad(...)` (maximum
//! independent capture discs), `robots.follow(...)` (a path of poses
//! followed with the discs) and `robots.navigate(...)` (a global path among
//! obstacles, followed with CLEAR).
//!
//! Each function takes the CLI's flags as keyword arguments (library
//! defaults) and does what the CLI's file does between parsing and
//! printing; "no plan" raises `NoPlanError` (the CLI's exit code 3).

use crate::errors::{bad_input, robots as robots_error};
use crate::part::{points, polygon_arg};
use crate::run::run_long;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{unit2, Point2, Pose2, Real};
use ics_core::watch::Watch;
use ics_core::Tolerances;
use ics_robots::cage::analyze_local;
use ics_robots::clearance::ObstacleSet;
use ics_robots::follow::{follow_watched, FollowOptions, PosePath};
use ics_robots::micad::{best_micad, micad};
use ics_robots::navigate::{navigate_watched, NavigateOptions};
use ics_robots::report::{
    polygon_radius, GraspReport, MicadReport, NavigationReport, PathFile, PlanReport,
};
use ics_robots::{ObstaclePlanner, PlanOptions};
use pyo3::prelude::*;
use pyo3::types::PyString;
use std::str::FromStr;
use std::time::Instant;

crate::typed_report!(
    PyRobotsGraspReport,
    "RobotsGraspReport",
    GraspReport,
    "An immobilizing grasp by three disc robots and its cage (`ics robots grasp --json`): `part`, \
     `robots`, `edges`, `immobilizing`, `equilibrium_weights`, `concurrency_point`, `pose`, \
     `direction`, `delta_star`, `critical`, `theta_range`, `capture_delta`, `capture_triangle`, \
     `capture_gamma`, `execution`, `counts`, `seconds`."
);

crate::typed_report!(
    PyRobotsPlanReport,
    "RobotsPlanReport",
    PlanReport,
    "A manipulation plan of three disc robots (`ics robots plan --json`): `part`, `robots`, \
     `edges`, `start`, `robots_start`, `roles`, `path`, `steps`, `final_pose`, `robots_final`, \
     `counts`, `seconds`."
);

crate::typed_report!(
    PyMicadReport,
    "MicadReport",
    MicadReport,
    "Maximum independent capture discs (`ics robots micad --json`): `part`, `robots`, `edges`, \
     `radius`, `case`, `immobilizing`, `centers`, `concurrency_point`, `capture_distances`, \
     `lemma5_root`, `triples` (without `edges`), `counts`, `seconds`."
);

crate::typed_report!(
    PyNavigationReport,
    "NavigationReport",
    NavigationReport,
    "A path followed by three disc robots with capture discs (`ics robots follow --json`, \
     `ics robots navigate --json`): `part`, `robots`, `micad`, `grown_by`, `path`, `robots_start`, \
     `steps`, `final_pose`, `robots_final`, `counts`, `seconds`."
);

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

fn edges_arg(e: (usize, usize, usize)) -> [usize; 3] {
    [e.0, e.1, e.2]
}

fn is_path(x: &Bound<'_, PyAny>) -> PyResult<bool> {
    Ok(x.is_instance_of::<PyString>() || x.hasattr("__fspath__")?)
}

/// The polygon and its `part` report, with the robot radius checked first
/// (the CLI's order).
fn polygon_and_radius(
    polygon: &Bound<'_, PyAny>,
    robot_radius: Real,
) -> PyResult<(String, std::sync::Arc<ConvexPolygon>, Real)> {
    let r = radius_arg(robot_radius)?;
    let (name, poly, _) = polygon_arg(polygon)?;
    Ok((name, poly, r))
}

/// The immobilizing grasp of a polygon by three disc robots on `edges`
/// at `pose` (x, y, θ), and its cage analysis with robot 0 opening along
/// `direction` (degrees, as `--direction`; default: the outward normal of
/// its edge). The analysis is done in the polygon's frame and placed.
#[pyfunction]
#[pyo3(signature = (polygon, *, robot_radius, edges = (0, 1, 2), pose = (0.0, 0.0, 0.0), direction = None))]
fn robots_grasp(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    robot_radius: Real,
    edges: (usize, usize, usize),
    pose: (Real, Real, Real),
    direction: Option<Real>,
) -> PyResult<PyRobotsGraspReport> {
    let pose = pose_arg(pose, "pose")?;
    if let Some(d) = direction {
        if !d.is_finite() {
            return Err(bad_input("direction must be a finite angle in degrees"));
        }
    }
    let (name, poly, r) = polygon_and_radius(polygon, robot_radius)?;
    let edges = edges_arg(edges);
    let p = &*poly;
    let report = py
        .detach(|| {
            let t0 = Instant::now();
            let an = analyze_local(p, r, edges, &pose, direction.map(|d| unit2(d.to_radians())))?;
            Ok(GraspReport::new(
                &name,
                &an,
                &pose,
                t0.elapsed().as_secs_f64(),
            ))
        })
        .map_err(|e| robots_error(py, e))?;
    Ok(PyRobotsGraspReport::new("robots grasp", report))
}

/// Obstacles: a JSON file (`--obstacles FILE`'s format), or a list of N×2
/// vertex arrays or `Polygon`s, each convex.
fn obstacles_arg(obs: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<ConvexPolygon>> {
    let Some(list) = obs else {
        return Ok(Vec::new());
    };
    if is_path(list)? {
        let path = std::path::PathBuf::from(list.str()?.to_string());
        return ics_io::load_obstacles_file(&path).map_err(bad_input);
    }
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
/// robots plan` computes it: among `obstacles` with the global path
/// (`planner="global"`) or the potential field (`"potential"`);
/// `clearance` defaults to 1% of the polygon's diameter.
#[pyfunction]
#[pyo3(signature = (
    polygon, *, robot_radius, start, goal,
    edges = None,
    obstacles = None,
    planner = "global",
    safety = PlanOptions::default().safety,
    clearance = None,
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
    planner: &str,
    safety: Real,
    clearance: Option<Real>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyRobotsPlanReport> {
    let start = pose_arg(start, "start")?;
    let goal = pose_arg(goal, "goal")?;
    let planner = ObstaclePlanner::from_str(planner).map_err(bad_input)?;
    if !(safety > 0.0 && safety <= 1.0) {
        return Err(bad_input(format!(
            "safety must be in (0, 1] (got {safety})"
        )));
    }
    if let Some(c) = clearance {
        if !(c.is_finite() && c >= 0.0) {
            return Err(bad_input(format!(
                "clearance must be a finite non-negative number (got {c})"
            )));
        }
    }
    let (name, poly, r) = polygon_and_radius(polygon, robot_radius)?;
    let obstacles = obstacles_arg(obstacles)?;
    let n_obstacles = obstacles.len();
    let opts = PlanOptions {
        edges: edges.map(edges_arg),
        safety,
        obstacles,
        clearance: clearance.unwrap_or(0.0),
        relative_clearance: if clearance.is_some() {
            0.0
        } else {
            PlanOptions::default().relative_clearance
        },
        obstacle_planner: planner,
        ..Default::default()
    };
    let (p, o, name) = (&*poly, &opts, &name);
    let report = run_long(py, progress, |ctl| {
        let t0 = Instant::now();
        let report_to = |d: u64, t: u64| ctl.set(d, t);
        ics_robots::plan_watched(
            p,
            r,
            start,
            goal,
            o,
            &Watch::new(&report_to, Some(&ctl.cancel)),
        )
        .map(|plan| PlanReport::new(name, &plan, n_obstacles, t0.elapsed().as_secs_f64()))
    })?
    .map_err(|e| robots_error(py, e))?;
    Ok(PyRobotsPlanReport::new("robots plan", report))
}

/// The maximum independent capture discs (§6.2) of `edges`, or without
/// `edges` of every edge triple (the best one reported in full, `triples`
/// listing all), as `ics robots micad` computes them.
#[pyfunction]
#[pyo3(signature = (polygon, *, robot_radius, edges = None))]
fn robots_micad(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    robot_radius: Real,
    edges: Option<(usize, usize, usize)>,
) -> PyResult<PyMicadReport> {
    let (name, poly, r) = polygon_and_radius(polygon, robot_radius)?;
    let (p, n) = (&*poly, &name);
    let (report, _) = py
        .detach(|| MicadReport::compute(n, p, r, edges.map(edges_arg)))
        .map_err(|e| robots_error(py, e))?;
    Ok(PyMicadReport::new("robots micad", report))
}

/// One pose of a path: `(x, y, θ)` or an object/dict with `theta` and
/// `translation` (the poses of a result).
fn pose_item(item: &Bound<'_, PyAny>, i: usize) -> PyResult<Pose2> {
    let bad = || {
        bad_input(format!(
            "path: pose {i} must be (x, y, θ) or {{\"theta\": θ, \"translation\": [x, y]}}"
        ))
    };
    let get = |k: &str| -> PyResult<Option<Bound<'_, PyAny>>> {
        if let Ok(v) = item.get_item(k) {
            return Ok(Some(v));
        }
        if !item.is_instance_of::<PyString>() && item.hasattr(k)? {
            return Ok(Some(item.getattr(k)?));
        }
        Ok(None)
    };
    let (x, y, th) = match (get("theta")?, get("translation")?) {
        (Some(th), Some(t)) => {
            let t = if t.hasattr("tolist")? {
                t.call_method0("tolist")?
            } else {
                t
            };
            let [x, y]: [Real; 2] = t.extract().map_err(|_| bad())?;
            (x, y, th.extract::<Real>().map_err(|_| bad())?)
        }
        _ => {
            let plain = if item.hasattr("tolist")? {
                item.call_method0("tolist")?
            } else {
                item.clone()
            };
            let [x, y, th]: [Real; 3] = plain.extract().map_err(|_| bad())?;
            (x, y, th)
        }
    };
    if !(x.is_finite() && y.is_finite() && th.is_finite()) {
        return Err(bad_input(format!("path: pose {i} is not finite")));
    }
    Ok(Pose2::new(x, y, th))
}

/// A path of poses: a file (`--path FILE`'s format), a `NavigationReport`
/// (its `path`), or a sequence (or N×3 array) of poses. `shown` names it
/// in errors.
fn path_arg(path: &Bound<'_, PyAny>) -> PyResult<(String, Vec<Pose2>)> {
    if is_path(path)? {
        let p = std::path::PathBuf::from(path.str()?.to_string());
        let shown = p.display().to_string();
        let bytes = std::fs::read(&p)
            .map_err(|e| bad_input(format!("{shown}: cannot read the path file: {e}")))?;
        let poses = serde_json::from_slice::<PathFile>(&bytes)
            .map_err(|e| {
                bad_input(format!(
                    "{shown}: not a path of poses ({{\"path\": [{{\"theta\": θ, \"translation\": [x, y]}}, ...]}}): {e}"
                ))
            })?
            .poses();
        return Ok((shown, poses));
    }
    if let Ok(n) = path.cast::<PyNavigationReport>() {
        return Ok(("path".into(), n.get().report.path.clone()));
    }
    let seq = if path.hasattr("tolist")? {
        path.call_method0("tolist")?
    } else {
        path.clone()
    };
    let mut poses = Vec::new();
    for (i, item) in seq
        .try_iter()
        .map_err(|_| bad_input("path: expected a file, a NavigationReport or a sequence of poses"))?
        .enumerate()
    {
        poses.push(pose_item(&item?, i)?);
    }
    Ok(("path".into(), poses))
}

/// Follow a path of poses with the maximum independent capture discs of
/// `edges` (default: the triple with the largest discs), the three robots
/// moving together (§6.3), as `ics robots follow` does.
#[pyfunction]
#[pyo3(signature = (polygon, *, robot_radius, path, edges = None, progress = None))]
fn robots_follow(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    robot_radius: Real,
    path: &Bound<'_, PyAny>,
    edges: Option<(usize, usize, usize)>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyNavigationReport> {
    let (name, poly, r) = polygon_and_radius(polygon, robot_radius)?;
    let (shown, poses) = path_arg(path)?;
    if poses.is_empty() {
        return Err(bad_input(format!("{shown}: the path has no pose")));
    }
    let path = PosePath::new(poses, polygon_radius(&poly))
        .map_err(|e| bad_input(format!("{shown}: {e}")))?;
    let (p, pp) = (&*poly, &path);
    let t0 = Instant::now();
    let m = match edges.map(edges_arg) {
        Some(e) => py
            .detach(|| micad(p, r, e))
            .map_err(|e| robots_error(py, e))?,
        None => match py.detach(|| best_micad(p, r)) {
            Some(m) => m,
            None => {
                return Err(crate::errors::no_plan(
                    py,
                    format!("no edge triple of {name} has capture discs"),
                    None,
                ))
            }
        },
    };
    let mm = &m;
    let f = run_long(py, progress, |ctl| {
        let report_to = |d: u64, t: u64| ctl.set(d, t);
        let watch = Watch::new(&report_to, Some(&ctl.cancel));
        follow_watched(mm, pp, &FollowOptions::default(), &mut |_| true, &watch)
    })?
    .map_err(|e| robots_error(py, e))?;
    let report = NavigationReport::follow(
        &name,
        &m,
        &path.poses,
        &f,
        (0, 0),
        t0.elapsed().as_secs_f64(),
    );
    Ok(PyNavigationReport::new("robots follow", report))
}

/// Navigate among `obstacles` from `start` to `goal` (§6.4): the global
/// path of the grown polygon (RRT-Connect with `seed`, at most
/// `max_samples` samples), followed with the capture discs and CLEAR, as
/// `ics robots navigate` does.
#[pyfunction]
#[pyo3(signature = (
    polygon, *, robot_radius, obstacles, start, goal,
    edges = None,
    epsilon = NavigateOptions::default().epsilon,
    seed = NavigateOptions::default().global.seed,
    max_samples = NavigateOptions::default().global.max_samples,
    progress = None,
))]
#[allow(clippy::too_many_arguments)]
fn robots_navigate(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    robot_radius: Real,
    obstacles: &Bound<'_, PyAny>,
    start: (Real, Real, Real),
    goal: (Real, Real, Real),
    edges: Option<(usize, usize, usize)>,
    epsilon: Real,
    seed: u64,
    max_samples: usize,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyNavigationReport> {
    let start = pose_arg(start, "start")?;
    let goal = pose_arg(goal, "goal")?;
    if !(epsilon.is_finite() && epsilon > 0.0) {
        return Err(bad_input(format!(
            "epsilon must be a positive number (got {epsilon})"
        )));
    }
    if max_samples == 0 {
        return Err(bad_input("max_samples must be at least 1"));
    }
    let (name, poly, r) = polygon_and_radius(polygon, robot_radius)?;
    let obstacles = obstacles_arg(Some(obstacles))?;
    let mut opts = NavigateOptions {
        edges: edges.map(edges_arg),
        epsilon,
        ..Default::default()
    };
    opts.global.seed = seed;
    opts.global.max_samples = max_samples;
    let (p, o, name) = (&*poly, &opts, &name);
    let report = run_long(py, progress, move |ctl| {
        let t0 = Instant::now();
        let n = obstacles.len();
        let set = ObstacleSet::new(obstacles);
        let report_to = |d: u64, t: u64| ctl.set(d, t);
        let watch = Watch::new(&report_to, Some(&ctl.cancel));
        navigate_watched(p, r, &set, start, goal, o, &watch).map(|nav| {
            NavigationReport::navigation(
                name,
                &nav,
                (n, set.edge_count()),
                t0.elapsed().as_secs_f64(),
            )
        })
    })?
    .map_err(|e| robots_error(py, e))?;
    Ok(PyNavigationReport::new("robots navigate", report))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyRobotsGraspReport>()?;
    m.add_class::<PyRobotsPlanReport>()?;
    m.add_class::<PyMicadReport>()?;
    m.add_class::<PyNavigationReport>()?;
    m.add_function(wrap_pyfunction!(robots_grasp, m)?)?;
    m.add_function(wrap_pyfunction!(robots_plan, m)?)?;
    m.add_function(wrap_pyfunction!(robots_micad, m)?)?;
    m.add_function(wrap_pyfunction!(robots_follow, m)?)?;
    m.add_function(wrap_pyfunction!(robots_navigate, m)?)?;
    Ok(())
}
