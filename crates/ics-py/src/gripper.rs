//! The reconfigurable gripper (thesis ch. 4): `grasps`, `Grasp.ics()`,
//! `capture_graph`, `plan`.

use crate::errors::{bad_input, internal};
use crate::part::solid_arg;
use crate::record::{document, line, to_py, Lazy};
use crate::run::{run_long, Control};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::Real;
use ics_core::Pruning;
use ics_gripper::{
    face_quadruples, for_each_grasp_cancellable, CaptureGraph, EdgeMethod, GraspEntry, GraspIcs,
    GraspIcsSummary, GraspReport, GripperParams,
};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyList;
use serde_json::Value;
use std::str::FromStr;
use std::sync::Arc;
use std::time::Instant;

/// Validated gripper parameters (the CLI's `GripperOpts::params`).
pub fn gripper_params(
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    pin_radius: f64,
) -> PyResult<GripperParams> {
    let p = GripperParams {
        grid,
        heights,
        pitch,
        height_step,
        pin_radius,
        ..Default::default()
    };
    p.validate().map_err(bad_input)?;
    Ok(p)
}

/// A pruning mode by name (`none`/`N`, `shells`/`S`, `full`/`P+S`).
pub fn pruning_arg(s: &str) -> PyResult<Pruning> {
    Pruning::from_str(s).map_err(bad_input)
}

/// One immobilizing grasp (docs/json.md, `ics grasp`): `bottom_face`,
/// `pin_faces`, `pins`, `pin_tips`, `jaw_separation`, `pose`, `theta`,
/// `object_xy`, `contacts`, `equilibrium_weights`, `immobility_margin`
/// (and `delta_star`, `theta_range` with `with_ics=True`).
#[pyclass(frozen, module = "inescapable", name = "Grasp")]
pub struct PyGrasp {
    all: Arc<Vec<GraspEntry>>,
    index: usize,
    part: Arc<ConvexPolyhedron>,
    params: GripperParams,
    value: Lazy,
}

impl PyGrasp {
    fn entry(&self) -> &GraspEntry {
        &self.all[self.index]
    }
    fn value(&self) -> PyResult<&Value> {
        self.value.get(self.entry())
    }
}

crate::record_methods!(PyGrasp, "Grasp");

#[pymethods]
impl PyGrasp {
    /// The maximum inescapable configuration-space region of this grasp
    /// (§4.4.1), or `None` when there is none.
    fn ics(&self, py: Python<'_>) -> Option<PyGraspIcs> {
        let (part, g, params) = (&self.part, &self.entry().grasp, &self.params);
        py.detach(|| GraspIcs::new(part, g, params))
            .map(|ics| PyGraspIcs {
                ics,
                value: Lazy::new(),
            })
    }
    /// This grasp as one JSON line, as `ics grasp --jsonl` writes it.
    fn to_json(&self) -> PyResult<String> {
        line(self.entry())
    }
}

/// A grasp's maximum ICS region (§4.4.1.3): `delta_star`, `theta_range`,
/// the critical `event`, the pin `lines`, the `critical` sinusoids, ...
#[pyclass(frozen, module = "inescapable", name = "GraspIcs")]
pub struct PyGraspIcs {
    ics: GraspIcs,
    value: Lazy,
}

impl PyGraspIcs {
    fn value(&self) -> PyResult<&Value> {
        self.value.get(&self.ics)
    }
}

crate::record_methods!(PyGraspIcs, "GraspIcs");

#[pymethods]
impl PyGraspIcs {
    /// `[θ_min, θ_max]` of the slice at jaw opening `delta`, if not empty.
    fn range_at(&self, delta: Real) -> Option<(Real, Real)> {
        self.ics.range_at(delta)
    }
    /// Whether the object configuration `(x, y, θ)` at opening `delta` is
    /// inside the region.
    fn contains(&self, x: Real, y: Real, theta: Real, delta: Real) -> bool {
        self.ics.contains(x, y, theta, delta)
    }
    /// `{"delta_star", "theta_range"}` as `ics grasp --with-ics` adds them.
    fn to_json(&self) -> PyResult<String> {
        line(&GraspIcsSummary::of(Some(&self.ics)))
    }
}

/// The result of `grasps(...)` (`ics grasp`): `part`, `gripper`,
/// `pruning`, `grasps` (a list of `Grasp`), `counts`, `seconds`. The
/// `Grasp` objects are made when first asked for.
#[pyclass(frozen, module = "inescapable", name = "GraspReport")]
pub struct PyGraspReport {
    head: GraspReport,
    entries: Arc<Vec<GraspEntry>>,
    /// Whether the grasps were listed (not `count_only`).
    listed: bool,
    part: Arc<ConvexPolyhedron>,
    objects: PyOnceLock<Vec<Py<PyGrasp>>>,
    value: Lazy,
}

impl PyGraspReport {
    fn value(&self) -> PyResult<&Value> {
        self.value.get(&self.head)
    }
    fn objects(&self, py: Python<'_>) -> PyResult<&Vec<Py<PyGrasp>>> {
        self.objects.get_or_try_init(py, || {
            (0..self.entries.len())
                .map(|index| {
                    Py::new(
                        py,
                        PyGrasp {
                            all: self.entries.clone(),
                            index,
                            part: self.part.clone(),
                            params: self.head.gripper,
                            value: Lazy::new(),
                        },
                    )
                })
                .collect()
        })
    }
}

crate::record_methods!(PyGraspReport, "GraspReport");

#[pymethods]
impl PyGraspReport {
    /// The grasps (empty with `count_only=True`).
    #[getter]
    fn grasps<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        PyList::new(py, self.objects(py)?.iter().map(|g| g.clone_ref(py)))
    }
    fn __len__(&self) -> usize {
        self.entries.len()
    }
    fn __getitem__(&self, py: Python<'_>, i: isize) -> PyResult<Py<PyGrasp>> {
        let n = self.entries.len() as isize;
        let k = if i < 0 { i + n } else { i };
        if k < 0 || k >= n {
            return Err(pyo3::exceptions::PyIndexError::new_err(format!(
                "grasp index {i} out of range ({n} grasps)"
            )));
        }
        Ok(self.objects(py)?[k as usize].clone_ref(py))
    }
    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(self.grasps(py)?.into_any().try_iter()?.into_any())
    }
    /// Exactly what `ics grasp --json` prints (`--count-only --json` for a
    /// count-only report).
    fn to_json(&self) -> PyResult<String> {
        let mut r = self.head.clone();
        if self.listed {
            r.grasps = Some(self.entries.to_vec());
        }
        document("grasp", &r)
    }
}

/// The enumeration of `grasps`: the entries, the counts and the seconds.
fn enumerate(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    pruning: Pruning,
    with_ics: bool,
    keep: bool,
    want_total: bool,
    ctl: &Control,
) -> Result<(Vec<GraspEntry>, ics_gripper::GraspCounts, f64), String> {
    let total = if want_total {
        face_quadruples(part, params).0.len() as u64
    } else {
        0
    };
    let mut out = Vec::new();
    let t = Instant::now();
    let counts = for_each_grasp_cancellable(
        part,
        params,
        pruning,
        &|n| ctl.set(n as u64, total),
        &mut |g| {
            if keep {
                let ics =
                    with_ics.then(|| GraspIcsSummary::of(GraspIcs::new(part, &g, params).as_ref()));
                out.push(GraspEntry { grasp: g, ics });
            }
        },
        &ctl.cancel,
    )
    .map_err(|e| e.to_string())?;
    Ok((out, counts, t.elapsed().as_secs_f64()))
}

/// Every immobilizing grasp of a convex polyhedron on the pin-array
/// gripper (§4.3), as `ics grasp` finds them.
#[pyfunction]
#[pyo3(signature = (
    part, *,
    grid = GripperParams::default().grid,
    heights = GripperParams::default().heights,
    pitch = GripperParams::default().pitch,
    height_step = GripperParams::default().height_step,
    pin_radius = GripperParams::default().pin_radius,
    pruning = "full",
    with_ics = false,
    count_only = false,
    progress = None,
))]
#[allow(clippy::too_many_arguments)]
fn grasps(
    py: Python<'_>,
    part: &Bound<'_, PyAny>,
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    pin_radius: f64,
    pruning: &str,
    with_ics: bool,
    count_only: bool,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyGraspReport> {
    let params = gripper_params(grid, heights, pitch, height_step, pin_radius)?;
    let pruning = pruning_arg(pruning)?;
    let (_name, solid, report) = solid_arg(part)?;
    let want_total = progress.is_some();
    let s = &solid;
    let (entries, counts, seconds) = run_long(py, progress, |ctl| {
        enumerate(s, &params, pruning, with_ics, !count_only, want_total, ctl)
    })?
    .map_err(bad_input)?;
    Ok(PyGraspReport {
        head: GraspReport {
            part: report,
            gripper: params,
            pruning,
            grasps: None,
            counts,
            seconds,
        },
        entries: Arc::new(entries),
        listed: !count_only,
        part: solid,
        objects: PyOnceLock::new(),
        value: Lazy::new(),
    })
}

/// Benchmark helper: seconds of each of `repeat` runs of the bare Rust
/// enumeration (`ics_gripper::for_each_grasp` collecting the grasps, as the
/// CLI does), on the calling thread with the GIL released. Compare with
/// the wall time of `grasps(...)` for the cost of the Python layer.
#[pyfunction]
#[pyo3(signature = (part, *, grid, heights, pruning = "full", repeat = 1))]
fn _time_grasps_rust(
    py: Python<'_>,
    part: &Bound<'_, PyAny>,
    grid: usize,
    heights: usize,
    pruning: &str,
    repeat: usize,
) -> PyResult<Vec<f64>> {
    let params = gripper_params(
        grid,
        heights,
        GripperParams::default().pitch,
        GripperParams::default().height_step,
        GripperParams::default().pin_radius,
    )?;
    let pruning = pruning_arg(pruning)?;
    let (_, solid, _) = solid_arg(part)?;
    let s = &*solid;
    py.detach(|| {
        (0..repeat)
            .map(|_| {
                let t = Instant::now();
                let mut v = Vec::new();
                ics_gripper::for_each_grasp(s, &params, pruning, &|_| {}, &mut |g| v.push(g))
                    .map_err(|e| e.to_string())?;
                std::hint::black_box(&v);
                Ok(t.elapsed().as_secs_f64())
            })
            .collect::<Result<Vec<f64>, String>>()
    })
    .map_err(bad_input)
}

/// The capture graph of in-hand manipulation (§4.4.2): nodes are
/// immobilizing configurations on the grid, edges the moves whose goal
/// lies in the start's inescapable region.
#[pyclass(frozen, module = "inescapable", name = "CaptureGraph")]
pub struct PyCaptureGraph {
    graph: Arc<CaptureGraph>,
    name: String,
    radius: Real,
    grasp_seconds: f64,
    build_seconds: f64,
    value: Lazy,
}

impl PyCaptureGraph {
    fn value(&self) -> PyResult<&Value> {
        self.value.get(&serde_json::json!({
            "gripper": self.graph.params,
            "stats": self.graph.stats,
            "grasp_seconds": self.grasp_seconds,
            "build_seconds": self.build_seconds,
        }))
    }
    fn node(&self, n: usize) -> PyResult<usize> {
        if n < self.graph.nodes.len() {
            Ok(n)
        } else {
            Err(bad_input(format!(
                "node {n}: there are only {} nodes",
                self.graph.nodes.len()
            )))
        }
    }
    /// A node from a node id or an `(x, y, θ)` configuration (the nearest
    /// node, on `bottom_face` when given), as `ics manipulate` resolves
    /// `--from`/`--to`.
    fn resolve(
        &self,
        pose: &Bound<'_, PyAny>,
        bottom_face: Option<usize>,
        what: &str,
    ) -> PyResult<usize> {
        if let Ok(n) = pose.extract::<usize>() {
            return self.node(n).map_err(|_| {
                bad_input(format!(
                    "{what} node:{n}: there are only {} nodes",
                    self.graph.nodes.len()
                ))
            });
        }
        let [x, y, th]: [f64; 3] = pose.extract().map_err(|_| {
            bad_input(format!(
                "{what}: expected a node id or an (x, y, θ) configuration"
            ))
        })?;
        if !(x.is_finite() && y.is_finite() && th.is_finite()) {
            return Err(bad_input(format!(
                "{what}: the configuration must be finite"
            )));
        }
        self.graph
            .nearest(x, y, th, bottom_face, self.radius)
            .ok_or_else(|| {
                bad_input(format!(
                    "{what}: no configuration rests on face {bottom_face:?}"
                ))
            })
    }
}

crate::record_methods!(PyCaptureGraph, "CaptureGraph");

#[pymethods]
impl PyCaptureGraph {
    /// Number of nodes.
    #[getter]
    fn node_count(&self) -> usize {
        self.graph.nodes.len()
    }
    /// Number of edges.
    #[getter]
    fn edge_count(&self) -> usize {
        self.graph.stats.edges
    }
    /// The part's name.
    #[getter]
    fn part_name(&self) -> &str {
        &self.name
    }
    fn __len__(&self) -> usize {
        self.graph.nodes.len()
    }
    /// The configuration of node `n`: `bottom_face`, `x`, `y`, `theta`.
    fn config(&self, py: Python<'_>, n: usize) -> PyResult<Py<PyAny>> {
        let c = self.graph.config(self.node(n)?);
        let flat = serde_json::json!({
            "bottom_face": c.bottom_face,
            "x": c.x(),
            "y": c.y(),
            "theta": c.theta(),
        });
        to_py(py, &flat)
    }
    /// The jaw separation δ₀ of node `n`.
    fn delta0(&self, n: usize) -> PyResult<Real> {
        Ok(self.graph.delta0(self.node(n)?))
    }
    /// δ* of node `n`'s region.
    fn delta_star(&self, n: usize) -> PyResult<Real> {
        Ok(self.graph.delta_star(self.node(n)?))
    }
    /// The absolute `[column, row, height]` of node `n`'s three pins.
    fn pins(&self, n: usize) -> PyResult<[[i64; 3]; 3]> {
        Ok(self.graph.pins(self.node(n)?))
    }
    /// The nodes reachable from `n` in one step.
    fn successors(&self, n: usize) -> PyResult<Vec<u32>> {
        Ok(self.graph.successors(self.node(n)?).to_vec())
    }
    /// Breadth-first step counts from `n` (`None`: unreachable).
    fn distances(&self, py: Python<'_>, n: usize) -> PyResult<Vec<Option<u32>>> {
        let n = self.node(n)?;
        let g = &self.graph;
        Ok(py
            .detach(|| g.distances(n))
            .into_iter()
            .map(|d| (d != u32::MAX).then_some(d))
            .collect())
    }
    /// The nearest node to `(x, y, θ)` (on `bottom_face` when given).
    #[pyo3(signature = (x, y, theta, bottom_face = None))]
    fn nearest(&self, x: Real, y: Real, theta: Real, bottom_face: Option<usize>) -> Option<usize> {
        self.graph.nearest(x, y, theta, bottom_face, self.radius)
    }
    /// A shortest plan (list of nodes, `start` first), or `None`.
    fn shortest_path(
        &self,
        py: Python<'_>,
        start: usize,
        goal: usize,
    ) -> PyResult<Option<Vec<usize>>> {
        let (s, g) = (self.node(start)?, self.node(goal)?);
        let graph = &self.graph;
        Ok(py.detach(|| graph.shortest_path(s, g)))
    }
    /// A plan between two node ids or `(x, y, θ)` configurations.
    #[pyo3(signature = (start, goal, *, bottom_face = None))]
    fn plan(
        slf: &Bound<'_, Self>,
        start: &Bound<'_, PyAny>,
        goal: &Bound<'_, PyAny>,
        bottom_face: Option<usize>,
    ) -> PyResult<PyPlan> {
        let me = slf.get();
        let s = me.resolve(start, bottom_face, "start")?;
        let g = me.resolve(goal, bottom_face, "goal")?;
        let graph = &me.graph;
        let path = slf.py().detach(|| graph.shortest_path(s, g));
        Ok(PyPlan {
            graph: slf.clone().unbind(),
            start: s,
            goal: g,
            path,
        })
    }
}

/// An in-hand manipulation plan over a capture graph (§4.4.3): the
/// `start` and `goal` nodes and the `path` of nodes visited (`None` when
/// the goal is not reachable).
#[pyclass(frozen, module = "inescapable", name = "ManipulationPlan")]
pub struct PyPlan {
    #[pyo3(get)]
    graph: Py<PyCaptureGraph>,
    #[pyo3(get)]
    start: usize,
    #[pyo3(get)]
    goal: usize,
    #[pyo3(get)]
    path: Option<Vec<usize>>,
}

#[pymethods]
impl PyPlan {
    /// The number of steps (`None` when there is no plan).
    #[getter]
    fn steps(&self) -> Option<usize> {
        self.path.as_ref().map(|p| p.len() - 1)
    }
    fn __repr__(&self) -> String {
        format!(
            "ManipulationPlan(start={}, goal={}, steps={:?})",
            self.start,
            self.goal,
            self.steps()
        )
    }
}

fn build_graph(
    py: Python<'_>,
    part: &Bound<'_, PyAny>,
    params: GripperParams,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyCaptureGraph> {
    let (name, solid, _) = solid_arg(part)?;
    let s = &*solid;
    let want_total = progress.is_some();
    let built = run_long(
        py,
        progress,
        |ctl| -> Result<Option<(CaptureGraph, f64, f64)>, String> {
            let (entries, _, grasp_seconds) =
                enumerate(s, &params, Pruning::Full, false, true, want_total, ctl)?;
            if ctl.cancelled() {
                return Ok(None);
            }
            let grasps: Vec<_> = entries.into_iter().map(|e| e.grasp).collect();
            let t = Instant::now();
            let g = CaptureGraph::build(
                s,
                &params,
                &grasps,
                EdgeMethod::Dominance,
                ics_gripper::IcsModel::Thesis,
                0.0,
            );
            Ok(Some((g, grasp_seconds, t.elapsed().as_secs_f64())))
        },
    )?
    .map_err(bad_input)?;
    let (graph, grasp_seconds, build_seconds) =
        built.ok_or_else(|| internal("the capture graph build was cancelled"))?;
    if graph.nodes.is_empty() {
        return Err(bad_input(format!(
            "{name} has no immobilizing grasp on a {}x{} grid with {} heights",
            params.grid, params.grid, params.heights
        )));
    }
    Ok(PyCaptureGraph {
        graph: Arc::new(graph),
        radius: 0.5 * s.diameter(),
        name,
        grasp_seconds,
        build_seconds,
        value: Lazy::new(),
    })
}

/// The capture graph of a part (as `ics manipulate` builds it: every
/// grasp with full pruning, edges by dominance).
#[pyfunction]
#[pyo3(signature = (
    part, *,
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
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    pin_radius: f64,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyCaptureGraph> {
    let params = gripper_params(grid, heights, pitch, height_step, pin_radius)?;
    build_graph(py, part, params, progress)
}

/// Plan in-hand manipulation (`ics manipulate`): build the capture graph
/// and search a shortest plan between `start` and `goal` (node ids or
/// `(x, y, θ)` configurations; the nearest node is used).
#[pyfunction]
#[pyo3(signature = (
    part, start, goal, *,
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
    bottom_face: Option<usize>,
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    pin_radius: f64,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyPlan> {
    let params = gripper_params(grid, heights, pitch, height_step, pin_radius)?;
    let (_, solid, _) = solid_arg(part)?;
    if let Some(f) = bottom_face {
        if f >= solid.face_count() {
            return Err(bad_input(format!(
                "bottom_face {f}: the part has {} faces",
                solid.face_count()
            )));
        }
    }
    let g = Bound::new(py, build_graph(py, part, params, progress)?)?;
    PyCaptureGraph::plan(&g, start, goal, bottom_face)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyGrasp>()?;
    m.add_class::<PyGraspIcs>()?;
    m.add_class::<PyGraspReport>()?;
    m.add_class::<PyCaptureGraph>()?;
    m.add_class::<PyPlan>()?;
    m.add_function(wrap_pyfunction!(grasps, m)?)?;
    m.add_function(wrap_pyfunction!(_time_grasps_rust, m)?)?;
    m.add_function(wrap_pyfunction!(capture_graph, m)?)?;
    m.add_function(wrap_pyfunction!(plan, m)?)?;
    Ok(())
}
