//! The reconfigurable gripper (thesis ch. 4): `grasps`, `Grasp.ics()`
//! (in-hand manipulation is in `manipulate.rs`).

use crate::errors::bad_input;
use crate::part::solid_arg;
use crate::record::{document, line, Lazy};
use crate::run::{run_long, Control};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::Real;
use ics_core::Pruning;
use ics_gripper::{
    face_quadruples, for_each_grasp_cancellable, GraspEntry, GraspIcs, GraspIcsSummary,
    GraspReport, GripperParams,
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

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyGrasp>()?;
    m.add_class::<PyGraspIcs>()?;
    m.add_class::<PyGraspReport>()?;
    m.add_function(wrap_pyfunction!(grasps, m)?)?;
    m.add_function(wrap_pyfunction!(_time_grasps_rust, m)?)?;
    Ok(())
}
