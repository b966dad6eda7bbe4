//! Jamming of push grasps under Coulomb friction (thesis ch. 7), as `ics
//! jamming` and `ics jamming four-robots` compute it, with the typed
//! results of `ics_friction::report`: `jamming(...)` (the jamming range,
//! §7.3), `jamming_sweep(...)` (a parameter sweep, §7.4) and
//! `four_robots(...)` (jam-free pushing with four robots, §7.5).
//!
//! Angles given by the user are in degrees, as the CLI's flags
//! (`friction_angle`, `direction`); every result is in radians.

use crate::errors::{bad_input, internal, no_plan};
use crate::part::polygon_arg;
use crate::run::run_long;
use ics_core::math::{Pose2, Real};
use ics_core::watch::Watch;
use ics_friction::four;
use ics_friction::report::{FourRobotReport, JammingReport};
use ics_friction::sweep::{self, SweepParameter};
use ics_friction::{FrictionError, JammingProblem, JammingSetting, Parameter};
use pyo3::prelude::*;
use std::str::FromStr;
use std::time::Instant;

crate::typed_report!(
    PyJammingReport,
    "JammingReport",
    JammingReport,
    "The jamming range of a push grasp (`ics jamming --json`): `part`, `friction`, `edges`, `robots`, \
     `direction`, `theta_cw`, `theta_ccw`, `method`, `ics_range`, `saturated`, `cone_edges`, \
     `rule_bounds`, `rule`, `bracket`, `sweep_parameter`, `sweep`, `counts`, `seconds`."
);

crate::typed_report!(
    PyFourRobotReport,
    "FourRobotReport",
    FourRobotReport,
    "Jam-free pushing with four robots (`ics jamming four-robots --json`): `part`, `friction`, `edges`, \
     `robots`, `direction`, `foot_fraction`, `check`, `search`, `plan`, `counts`, `seconds`."
);

/// The keyword argument a library error is about (the CLI names its flag).
fn keyword(p: Parameter) -> &'static str {
    match p {
        Parameter::FrictionAngle => "friction_angle",
        Parameter::Edges | Parameter::Robots => "edges",
        Parameter::RobotRadius => "robot_radius",
        Parameter::Direction => "direction",
        Parameter::ForceRatio | Parameter::PressureCentre => "force_ratio",
        Parameter::PolygonSides => "polygon_sides",
        Parameter::Sweep => "parameter/from_/to/steps",
        Parameter::Placement => "pushers/grid/start_fraction",
        Parameter::Other => "input",
    }
}

/// Errors about a parameter are bad input naming the keyword; the others
/// (no cage along the push for the LP) are `IcsError`, as the CLI's exit 1.
fn user(e: FrictionError) -> PyErr {
    match e.parameter() {
        Some(p) => bad_input(format!("{}: {e}", keyword(p))),
        None => internal(e),
    }
}

/// The push grasp of both forms (the CLI's `SettingArgs`), validated.
fn setting(
    polygon: &Bound<'_, PyAny>,
    friction_angle: Real,
    edges: (usize, usize, usize),
    direction: Option<Real>,
    robot_radius: Real,
) -> PyResult<(String, JammingSetting)> {
    let fa = friction_angle;
    if !(fa.is_finite() && (0.0..90.0).contains(&fa)) {
        return Err(bad_input(format!(
            "friction_angle: must be in [0, 90) degrees (got {fa})"
        )));
    }
    if !(robot_radius.is_finite() && robot_radius >= 0.0) {
        return Err(bad_input(format!(
            "robot_radius: must be a finite non-negative number (got {robot_radius})"
        )));
    }
    if let Some(d) = direction {
        if !d.is_finite() {
            return Err(bad_input(format!(
                "direction: must be a finite angle in degrees (got {d})"
            )));
        }
    }
    let (name, poly, _) = polygon_arg(polygon)?;
    let edges = [edges.0, edges.1, edges.2];
    let mut s = JammingSetting::new(&poly, edges, robot_radius, fa.to_radians()).map_err(user)?;
    if let Some(d) = direction {
        s = s.with_direction(d.to_radians());
    }
    s.validate().map_err(user)?;
    Ok((name, s))
}

/// The range (and the sweep, when `sweep` is given) as `ics jamming` does.
#[allow(clippy::too_many_arguments)]
fn run_range(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    friction_angle: Real,
    edges: (usize, usize, usize),
    direction: Option<Real>,
    robot_radius: Real,
    force_ratio: Option<Real>,
    polygon_sides: Option<usize>,
    sweep: Option<(SweepParameter, Option<Real>, Option<Real>, usize)>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyJammingReport> {
    let (name, mut s) = setting(polygon, friction_angle, edges, direction, robot_radius)?;
    if let Some(f) = force_ratio {
        if !(f.is_finite() && f > 0.0) {
            return Err(bad_input(format!(
                "force_ratio: must be a positive number (got {f})"
            )));
        }
        s = s.with_force_ratio(f);
    }
    if let Some(n) = polygon_sides {
        match s.support.as_mut() {
            Some(sup) => sup.polygon_sides = n,
            None => return Err(bad_input("polygon_sides: only used with force_ratio")),
        }
    }
    s.validate().map_err(user)?;
    let values = match sweep {
        None => None,
        Some((p, from, to, steps)) => {
            let (from, to) = match p {
                SweepParameter::Direction => (
                    from.map(Real::to_radians)
                        .unwrap_or(s.direction - 30f64.to_radians()),
                    to.map(Real::to_radians)
                        .unwrap_or(s.direction + 30f64.to_radians()),
                ),
                SweepParameter::Radius => (
                    from.unwrap_or(0.0),
                    to.unwrap_or(0.2 * s.polygon.diameter()),
                ),
                SweepParameter::ForceRatio => (from.unwrap_or(0.25), to.unwrap_or(20.0)),
            };
            if p == SweepParameter::Radius && from.min(to) < 0.0 {
                return Err(bad_input(format!(
                    "from_/to: a radius sweep needs non-negative radii (got {from} to {to})"
                )));
            }
            if p == SweepParameter::ForceRatio && from.min(to) <= 0.0 {
                return Err(bad_input(format!(
                    "from_/to: a force-ratio sweep needs positive ratios (got {from} to {to})"
                )));
            }
            Some((p, sweep::values(from, to, steps).map_err(user)?))
        }
    };
    let (st, name) = (&s, &name);
    let report = run_long(
        py,
        progress,
        move |ctl| -> Result<JammingReport, FrictionError> {
            let t0 = Instant::now();
            let problem = JammingProblem::new(st)?;
            let range = problem.range()?;
            let mut report = JammingReport::new(name, st, range);
            if let Some((p, v)) = &values {
                // Row by row (the rows are independent: `sweep::sweep` of one
                // value each), for progress and Ctrl-C between rows.
                let n = v.len() as u64;
                for (i, x) in v.iter().enumerate() {
                    if ctl.cancelled() {
                        break;
                    }
                    report
                        .sweep
                        .extend(sweep::sweep(st, *p, std::slice::from_ref(x))?);
                    ctl.set(i as u64 + 1, n);
                }
                report.sweep_parameter = Some(*p);
                report.counts.sweep_rows = report.sweep.len();
            }
            report.seconds = t0.elapsed().as_secs_f64();
            Ok(report)
        },
    )?
    .map_err(user)?;
    Ok(PyJammingReport::new("jamming", report))
}

/// The jamming range [θ′, θ″] of the ch. 5 push grasp of `polygon` on
/// `edges` (robot 0 pushes the first) with friction cones of half-angle
/// `friction_angle` degrees (§7.3), as `ics jamming` computes it: pushed
/// along `direction` degrees (default the inward normal of edge a), with
/// support friction at ratio `force_ratio` = F/W (LP, `polygon_sides`-gon).
#[pyfunction]
#[pyo3(signature = (
    polygon, *, friction_angle,
    edges = (0, 1, 2),
    direction = None,
    robot_radius = 0.0,
    force_ratio = None,
    polygon_sides = None,
))]
#[allow(clippy::too_many_arguments)]
fn jamming(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    friction_angle: Real,
    edges: (usize, usize, usize),
    direction: Option<Real>,
    robot_radius: Real,
    force_ratio: Option<Real>,
    polygon_sides: Option<usize>,
) -> PyResult<PyJammingReport> {
    run_range(
        py,
        polygon,
        friction_angle,
        edges,
        direction,
        robot_radius,
        force_ratio,
        polygon_sides,
        None,
        None,
    )
}

/// `jamming(...)` with the range swept over `parameter` (§7.4:
/// `"direction"`, degrees, default ±30° around the push direction;
/// `"radius"`, default 0 to 0.2 × the polygon's diameter; `"force-ratio"`,
/// default 0.25 to 20) in `steps` values from `from_` to `to`, as `ics
/// jamming --sweep` does; the rows are the report's `sweep`. `progress(done,
/// total)` counts rows; Ctrl-C stops between rows.
#[pyfunction]
#[pyo3(signature = (
    polygon, parameter, *, friction_angle,
    edges = (0, 1, 2),
    direction = None,
    robot_radius = 0.0,
    force_ratio = None,
    polygon_sides = None,
    from_ = None,
    to = None,
    steps = sweep::DEFAULT_STEPS,
    progress = None,
))]
#[allow(clippy::too_many_arguments)]
fn jamming_sweep(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    parameter: &str,
    friction_angle: Real,
    edges: (usize, usize, usize),
    direction: Option<Real>,
    robot_radius: Real,
    force_ratio: Option<Real>,
    polygon_sides: Option<usize>,
    from_: Option<Real>,
    to: Option<Real>,
    steps: usize,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyJammingReport> {
    let p =
        SweepParameter::from_str(parameter).map_err(|e| bad_input(format!("parameter: {e}")))?;
    run_range(
        py,
        polygon,
        friction_angle,
        edges,
        direction,
        robot_radius,
        force_ratio,
        polygon_sides,
        Some((p, from_, to, steps)),
        progress,
    )
}

/// Jam-free pushing with four robots (§7.5), as `ics jamming four-robots`
/// does: two pushers on the first edge on either side of the grasp's foot,
/// checked at `pushers` = (t1, t2) (fractions of the edge) when given,
/// and searched over a `grid` × `grid` set of placements; the plan leaves
/// the polygon immobilized at `pose`. No jam-free placement raises
/// `NoPlanError`, whose `report` is the result (with `plan` None).
/// `progress(done, total)` counts the placements checked; Ctrl-C stops the
/// search.
#[pyfunction]
#[pyo3(signature = (
    polygon, *, friction_angle,
    edges = (0, 1, 2),
    direction = None,
    robot_radius = 0.0,
    pushers = None,
    grid = four::DEFAULT_GRID,
    start_fraction = four::DEFAULT_START_FRACTION,
    pose = (0.0, 0.0, 0.0),
    progress = None,
))]
#[allow(clippy::too_many_arguments)]
fn four_robots(
    py: Python<'_>,
    polygon: &Bound<'_, PyAny>,
    friction_angle: Real,
    edges: (usize, usize, usize),
    direction: Option<Real>,
    robot_radius: Real,
    pushers: Option<(Real, Real)>,
    grid: usize,
    start_fraction: Real,
    pose: (Real, Real, Real),
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyFourRobotReport> {
    let (name, s) = setting(polygon, friction_angle, edges, direction, robot_radius)?;
    if let Some((a, b)) = pushers {
        if !(a.is_finite() && b.is_finite()) {
            return Err(bad_input(format!(
                "pushers: expected finite t1, t2 (got {a}, {b})"
            )));
        }
    }
    if !(1..=200).contains(&grid) {
        return Err(bad_input(format!("grid: must be 1 to 200 (got {grid})")));
    }
    if !(start_fraction > 0.0 && start_fraction <= 1.0) {
        return Err(bad_input(format!(
            "start_fraction: must be in (0, 1] (got {start_fraction})"
        )));
    }
    if !(pose.0.is_finite() && pose.1.is_finite() && pose.2.is_finite()) {
        return Err(bad_input("pose: expected finite x, y, θ"));
    }
    let pose = Pose2::new(pose.0, pose.1, pose.2);
    if let Some((t1, t2)) = pushers {
        // Validated before anything is computed, as the CLI does.
        let tc = four::foot_fraction(&s);
        if !(t1 > 0.0 && t1 < tc && tc < t2 && t2 < 1.0) {
            return Err(bad_input(format!(
                "pushers: need 0 < t1 < {tc:.6} < t2 < 1 (fractions of edge {}, {tc:.6} being the grasp's foot), got {t1},{t2}",
                s.edges[0]
            )));
        }
    }
    let (st, name) = (&s, &name);
    let report = run_long(py, progress, move |ctl| {
        let report_to = |d: u64, t: u64| ctl.set(d, t);
        FourRobotReport::compute_watched(
            name,
            st,
            pushers.map(|(a, b)| [a, b]),
            grid,
            start_fraction,
            pose,
            &Watch::new(&report_to, Some(&ctl.cancel)),
        )
    })?
    .map_err(user)?;
    if report.plan.is_none() {
        let deg = |x: Real| format!("{:.3}°", x.to_degrees());
        let message = format!(
            "no jam-free placement for friction angle {} (the largest friction angle for which some placement is jam-free is {})",
            deg(s.friction_angle),
            deg(report.search.max_friction_angle)
        );
        let obj = Py::new(py, PyFourRobotReport::new("jamming four-robots", report))?;
        return Err(no_plan(py, message, Some(obj.into_any())));
    }
    Ok(PyFourRobotReport::new("jamming four-robots", report))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyJammingReport>()?;
    m.add_class::<PyFourRobotReport>()?;
    m.add_function(wrap_pyfunction!(jamming, m)?)?;
    m.add_function(wrap_pyfunction!(jamming_sweep, m)?)?;
    m.add_function(wrap_pyfunction!(four_robots, m)?)?;
    Ok(())
}
