//! In-hand manipulation (thesis §4.4.2, §4.5): `capture_graph(...)`
//! builds an `ics_gripper::Planning` (the ICSU planner by default, or the
//! discrete capture graph) and `plan(...)` / `Planning.plan(...)` answer a
//! query with the typed `ics_gripper::ManipulationReport`, exactly as
//! `ics manipulate` does (`ManipulationReport::compute`).

use crate::errors::{bad_input, internal, no_plan};
use crate::gripper::gripper_params;
use crate::part::solid_arg;
use crate::record::{to_py, value_of, Lazy};
use crate::run::run_long;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::Real;
use ics_gripper::{
    face_quadruples, GripperParams, IcsModel, ManipulationOptions, ManipulationReport, PlanError,
    Planner, Planning, PlanningGraph, Request,
};
use pyo3::prelude::*;
use serde_json::Value;
use std::str::FromStr;
use std::sync::Arc;
use std::time::Instant;

crate::typed_report!(
    PyManipulationReport,
    "ManipulationReport",
    ManipulationReport,
    "The result of `ics manipulate` (thesis §4.4, §4.5; docs/json.md): `part`, `gripper`, `model`, \
     `from` (also `from_`, as `from` is a Python keyword), `to`, `steps`, `counts`, `seconds`."
);

#[pymethods]
impl PyManipulationReport {
    /// The start (`from` of docs/json.md): `requested`, `node`, `config`.
    #[getter]
    fn from_(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        to_py(py, &value_of(&self.report.from)?)
    }
    /// The nodes visited, start first (`node` of every step).
    #[getter]
    fn path(&self) -> Vec<usize> {
        self.report.steps.iter().map(|s| s.node).collect()
    }
    /// The number of moves (`counts.moves`).
    #[getter]
    fn moves(&self) -> usize {
        self.report.counts.moves
    }
}

/// The planning model from the keyword arguments (the CLI's `--planner`,
/// `--ics`, `--margin`, `--no-cages`), validated.
fn options(planner: &str, ics: &str, margin: f64, cages: bool) -> PyResult<ManipulationOptions> {
    let o = ManipulationOptions {
        planner: Planner::from_str(planner).map_err(|e| bad_input(format!("planner: {e}")))?,
        ics: IcsModel::from_str(ics).map_err(|e| bad_input(format!("ics: {e}")))?,
        margin,
        cages,
    };
    o.validate()
        .map_err(|e| bad_input(format!("margin: {e}")))?;
    Ok(o)
}

/// An endpoint: a node id (`node:ID`) or an `(x, y, θ)` configuration
/// (the nearest immobilizing configuration, on `bottom_face` if given).
fn request(arg: &Bound<'_, PyAny>, what: &str, bottom_face: Option<usize>) -> PyResult<Request> {
    if let Ok(n) = arg.extract::<usize>() {
        return Ok(Request::Node(n));
    }
    let Ok([x, y, theta]) = arg.extract::<[f64; 3]>() else {
        return Err(bad_input(format!(
            "{what}: expected a node id (an integer ≥ 0) or an (x, y, θ) configuration"
        )));
    };
    for v in [x, y, theta] {
        if !v.is_finite() {
            return Err(bad_input(format!("{what}: '{v}' is not a number")));
        }
    }
    Ok(Request::Pose {
        x,
        y,
        theta,
        bottom_face,
    })
}

/// A `PlanError` as the CLI maps it: a refused endpoint is bad input
/// (named `start`/`goal`), the rest "no plan" (`NoPlanError`).
fn plan_error(py: Python<'_>, e: PlanError) -> PyErr {
    match e {
        PlanError::Start(e) => bad_input(format!("start: {e}")),
        PlanError::Goal(e) => bad_input(format!("goal: {e}")),
        e => no_plan(py, e, None),
    }
}

/// A built planner (`capture_graph(...)`): query it with `plan(start,
/// goal)` as often as needed. Attributes: `gripper`, `model`, `counts`
/// (without `moves`), `grasp_seconds`, `graph_seconds`.
#[pyclass(frozen, module = "inescapable", name = "Planning")]
pub struct PyPlanning {
    planning: Arc<Planning>,
    name: String,
    part: Arc<ConvexPolyhedron>,
    /// Wall-clock seconds of the build (grasps and graph).
    build_seconds: f64,
    value: Lazy,
}

impl PyPlanning {
    fn value(&self) -> PyResult<&Value> {
        let p = &self.planning;
        self.value.get(&serde_json::json!({
            "gripper": p.params,
            "model": p.options,
            "counts": p.counts(),
            "grasp_seconds": p.grasp_seconds,
            "graph_seconds": p.graph_seconds,
        }))
    }
    fn node(&self, n: usize) -> PyResult<usize> {
        let count = self.planning.node_count();
        if n < count {
            Ok(n)
        } else {
            Err(bad_input(format!(
                "node {n} does not exist (the graph has {count} nodes, 0 to {})",
                count.saturating_sub(1)
            )))
        }
    }
    /// The discrete capture graph, for the per-node queries only it has.
    fn discrete(&self, what: &str) -> PyResult<&ics_gripper::CaptureGraph> {
        match &self.planning.graph {
            PlanningGraph::Discrete(g) => Ok(g),
            PlanningGraph::Icsu(_) => Err(bad_input(format!(
                "{what}() needs the discrete planner (capture_graph(..., planner=\"discrete\")); \
                 with the ICSU planner the pins and openings are in plan(...).steps"
            ))),
        }
    }
    /// `ManipulationReport::compute` with `seconds` = the build's seconds
    /// plus this query's.
    fn report(
        &self,
        py: Python<'_>,
        start: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        bottom_face: Option<usize>,
    ) -> PyResult<PyManipulationReport> {
        if let Some(f) = bottom_face {
            if f >= self.part.face_count() {
                return Err(bad_input(format!(
                    "bottom_face {f}: the part has {} faces",
                    self.part.face_count()
                )));
            }
        }
        let from = request(start, "start", bottom_face)?;
        let to = request(goal, "goal", bottom_face)?;
        let (name, part, planning) = (&self.name, &*self.part, &*self.planning);
        let t = Instant::now();
        let build = self.build_seconds;
        let r = py.detach(|| {
            let mut r = ManipulationReport::compute(name, part, planning, &from, &to, 0.0)?;
            r.seconds = build + t.elapsed().as_secs_f64();
            Ok(r)
        });
        Ok(PyManipulationReport::new(
            "manipulate",
            r.map_err(|e| plan_error(py, e))?,
        ))
    }
}

crate::record_methods!(PyPlanning, "Planning");

#[pymethods]
impl PyPlanning {
    /// A shortest plan between two endpoints (node ids or `(x, y, θ)`),
    /// as `ics manipulate --from ... --to ...` finds it.
    #[pyo3(signature = (start, goal, *, bottom_face = None))]
    fn plan(
        &self,
        py: Python<'_>,
        start: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        bottom_face: Option<usize>,
    ) -> PyResult<PyManipulationReport> {
        self.report(py, start, goal, bottom_face)
    }
    /// The node an endpoint resolves to (as `plan` resolves it).
    #[pyo3(signature = (endpoint, *, bottom_face = None))]
    fn resolve(&self, endpoint: &Bound<'_, PyAny>, bottom_face: Option<usize>) -> PyResult<usize> {
        let r = request(endpoint, "endpoint", bottom_face)?;
        self.planning
            .resolve(&r, &self.part)
            .map(|e| e.node)
            .map_err(|e| bad_input(format!("endpoint: {e}")))
    }
    /// Number of nodes (cages included).
    #[getter]
    fn node_count(&self) -> usize {
        self.planning.node_count()
    }
    /// Number of edges (moves; a caged move counts twice).
    #[getter]
    fn edge_count(&self) -> usize {
        self.planning.digraph.edge_count()
    }
    /// The part's name.
    #[getter]
    fn part_name(&self) -> &str {
        &self.name
    }
    fn __len__(&self) -> usize {
        self.planning.node_count()
    }
    /// Whether node `n` is an immobilizing configuration (not a cage).
    fn is_configuration(&self, n: usize) -> PyResult<bool> {
        Ok(self.planning.is_configuration(self.node(n)?))
    }
    /// The representative configuration of node `n` (`{pose}` of
    /// docs/json.md: `bottom_face`, `pose`, `part_pose`); a cage raises.
    fn config(&self, py: Python<'_>, n: usize) -> PyResult<Py<PyAny>> {
        let n = self.node(n)?;
        let e = self.planning.endpoint_of(n).ok_or_else(|| {
            bad_input(format!(
                "node {n} is a cage (a waypoint of caged moves), not an immobilizing configuration"
            ))
        })?;
        to_py(py, &value_of(&self.planning.pose(&e.config))?)
    }
    /// The nodes reachable from `n` in one move.
    fn successors(&self, n: usize) -> PyResult<Vec<u32>> {
        Ok(self.planning.digraph.successors(self.node(n)?).to_vec())
    }
    /// Breadth-first move counts from `n` (`None`: unreachable).
    fn distances(&self, py: Python<'_>, n: usize) -> PyResult<Vec<Option<u32>>> {
        let n = self.node(n)?;
        let g = &self.planning.digraph;
        Ok(py
            .detach(|| g.distances(n))
            .into_iter()
            .map(|d| (d != u32::MAX).then_some(d))
            .collect())
    }
    /// A shortest node path (`start` first), or `None`.
    fn shortest_path(
        &self,
        py: Python<'_>,
        start: usize,
        goal: usize,
    ) -> PyResult<Option<Vec<usize>>> {
        let (s, g) = (self.node(start)?, self.node(goal)?);
        let d = &self.planning.digraph;
        Ok(py.detach(|| d.shortest_path(s, g)))
    }
    /// Discrete planner only: the absolute `[column, row, height]` of node
    /// `n`'s three pins.
    fn pins(&self, n: usize) -> PyResult<[[i64; 3]; 3]> {
        let n = self.node(n)?;
        Ok(self.discrete("pins")?.pins(n))
    }
    /// Discrete planner only: the jaw separation δ₀ of node `n`.
    fn delta0(&self, n: usize) -> PyResult<Real> {
        let n = self.node(n)?;
        Ok(self.discrete("delta0")?.delta0(n))
    }
    /// Discrete planner only: δ* of node `n`'s region.
    fn delta_star(&self, n: usize) -> PyResult<Real> {
        let n = self.node(n)?;
        Ok(self.discrete("delta_star")?.delta_star(n))
    }
}

/// Build the planner on a worker thread (GIL released; `progress(done,
/// total)` in face quadruples); Ctrl-C stops it through
/// `Planning::build_cancellable`.
fn build(
    py: Python<'_>,
    part: &Bound<'_, PyAny>,
    params: GripperParams,
    opts: ManipulationOptions,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyPlanning> {
    let (name, solid, _) = solid_arg(part)?;
    let s = &*solid;
    let t = Instant::now();
    let planning = run_long(py, progress, |ctl| {
        let total = face_quadruples(s, &params).0.len() as u64;
        ctl.set(0, total);
        Planning::build_cancellable(
            s,
            &params,
            &opts,
            &|n| ctl.set(n as u64, total),
            &ctl.cancel,
        )
    })?
    .map_err(|e| internal(e.to_string()))?;
    if planning.counts().nodes == 0 {
        return Err(no_plan(
            py,
            format!(
                "{name}: no immobilizing configuration on a {}x{} grid with {} heights",
                params.grid, params.grid, params.heights
            ),
            None,
        ));
    }
    Ok(PyPlanning {
        planning: Arc::new(planning),
        name,
        part: solid,
        build_seconds: t.elapsed().as_secs_f64(),
        value: Lazy::new(),
    })
}

/// The in-hand manipulation planner of a part, as `ics manipulate` builds
/// it: the ICSU graph over pin triples (§4.5) by default, or the discrete
/// capture graph (§4.4.2) with `planner="discrete"`.
#[pyfunction]
#[pyo3(signature = (
    part, *,
    planner = ManipulationOptions::default().planner.name(),
    ics = ManipulationOptions::default().ics.name(),
    margin = ManipulationOptions::default().margin,
    cages = ManipulationOptions::default().cages,
    grid = GripperParams::default().grid,
    heights = GripperParams::default().heights,
    pitch = GripperParams::default().pitch,
    height_step = GripperParams::default().height_step,
    pin_radius = GripperParams::default().pin_radius,
    progress = None,
))]
#[allow(clippy::too_many_arguments)]
fn capture_graph(
    py: Python<'_>,
    part: &Bound<'_, PyAny>,
    planner: &str,
    ics: &str,
    margin: f64,
    cages: bool,
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    pin_radius: f64,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyPlanning> {
    let params = gripper_params(grid, heights, pitch, height_step, pin_radius)?;
    let opts = options(planner, ics, margin, cages)?;
    build(py, part, params, opts, progress)
}

/// Plan in-hand manipulation (`ics manipulate --json`): build the planner
/// and find a shortest plan from `start` to `goal` (node ids, or `(x, y,
/// θ)` configurations: the nearest immobilizing configuration, on
/// `bottom_face` when given).
#[pyfunction]
#[pyo3(signature = (
    part, start, goal, *,
    planner = ManipulationOptions::default().planner.name(),
    ics = ManipulationOptions::default().ics.name(),
    margin = ManipulationOptions::default().margin,
    cages = ManipulationOptions::default().cages,
    bottom_face = None,
    grid = GripperParams::default().grid,
    heights = GripperParams::default().heights,
    pitch = GripperParams::default().pitch,
    height_step = GripperParams::default().height_step,
    pin_radius = GripperParams::default().pin_radius,
    progress = None,
))]
#[allow(clippy::too_many_arguments)]
fn plan(
    py: Python<'_>,
    part: &Bound<'_, PyAny>,
    start: &Bound<'_, PyAny>,
    goal: &Bound<'_, PyAny>,
    planner: &str,
    ics: &str,
    margin: f64,
    cages: bool,
    bottom_face: Option<usize>,
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    pin_radius: f64,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyManipulationReport> {
    let params = gripper_params(grid, heights, pitch, height_step, pin_radius)?;
    let opts = options(planner, ics, margin, cages)?;
    // The endpoints are checked before the (long) build, as the CLI does.
    request(start, "start", bottom_face)?;
    request(goal, "goal", bottom_face)?;
    let (_, solid, _) = solid_arg(part)?;
    if let Some(f) = bottom_face {
        if f >= solid.face_count() {
            return Err(bad_input(format!(
                "bottom_face {f}: the part has {} faces",
                solid.face_count()
            )));
        }
    }
    build(py, part, params, opts, progress)?.report(py, start, goal, bottom_face)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyPlanning>()?;
    m.add_class::<PyManipulationReport>()?;
    m.add_function(wrap_pyfunction!(capture_graph, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    Ok(())
}
