//! Modular fixtures (thesis ch. 3): `fixtures(...)` streams every
//! immobilizing fixture from a worker thread through a bounded channel
//! (the enumeration pauses while the channel is full, so memory stays
//! bounded whatever the grid), and `count_fixtures(...)` counts them.

use crate::errors::bad_input;
use crate::part::solid_arg;
use crate::record::{to_py, value_of, Lazy};
use crate::run::{panic_message, report, run_long, Control, TICK};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::report::PartReport;
use ics_core::Pruning;
use ics_fixture::{
    enumerate_fixtures_cancellable, Fixture, FixtureCounts, FixtureParams, SearchOptions,
    TypeSelection,
};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use serde_json::Value;
use std::sync::atomic::Ordering;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::Instant;

/// Validated device parameters (the CLI's `FixtureOpts::params`).
fn fixture_params(
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    locator_radius: f64,
) -> PyResult<FixtureParams> {
    let p = FixtureParams {
        grid,
        heights,
        pitch,
        height_step,
        locator_radius,
        ..FixtureParams::default()
    };
    p.validate().map_err(bad_input)?;
    Ok(p)
}

/// `"I"`, `"II"` or `"both"` (the names of `TypeSelection::name`).
fn type_arg(s: &str) -> PyResult<TypeSelection> {
    [TypeSelection::I, TypeSelection::II, TypeSelection::Both]
        .into_iter()
        .find(|t| t.name().eq_ignore_ascii_case(s))
        .ok_or_else(|| {
            bad_input(format!(
                "unknown fixture type '{s}': expected I, II or both"
            ))
        })
}

/// One immobilizing fixture: `faces`, `locators`, `locator_centers`,
/// `plate_separation`, `pose`, `contacts`, `equilibrium_weights`,
/// `immobility_margin`, `stable`, ...
#[pyclass(frozen, module = "inescapable", name = "Fixture")]
pub struct PyFixture {
    fixture: Fixture,
    value: Lazy,
}

impl PyFixture {
    fn value(&self) -> PyResult<&Value> {
        self.value.get(&self.fixture)
    }
}

crate::record_methods!(PyFixture, "Fixture");

/// What the worker hands back when it ends.
type Outcome = (Result<FixtureCounts, String>, f64);

struct StreamState {
    rx: Option<Receiver<Fixture>>,
    worker: Option<JoinHandle<Outcome>>,
    counts: Option<FixtureCounts>,
    seconds: Option<f64>,
    yielded: u64,
}

/// The stream returned by `fixtures(...)`: iterate it for `Fixture`s in
/// enumeration order; `counts` and `seconds` are set once it is exhausted.
/// Dropping or `close()`-ing it stops the enumeration.
#[pyclass(frozen, module = "inescapable", name = "FixtureStream")]
pub struct FixtureStream {
    state: Mutex<StreamState>,
    ctl: Arc<Control>,
    progress: Option<Py<PyAny>>,
    part: PartReport,
    params: FixtureParams,
    types: TypeSelection,
    pruning: Pruning,
}

impl FixtureStream {
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, StreamState>> {
        self.state
            .try_lock()
            .map_err(|_| PyRuntimeError::new_err("the fixture stream is in use by another thread"))
    }
}

/// Stop the worker and collect its outcome (GIL released while joining).
fn finish(py: Python<'_>, st: &mut StreamState, ctl: &Control, cancel: bool) -> PyResult<()> {
    if cancel {
        ctl.cancel.store(true, Ordering::Relaxed);
    }
    st.rx = None;
    if let Some(h) = st.worker.take() {
        let (r, secs) = py.detach(move || h.join()).map_err(panic_message)?;
        if !cancel {
            st.counts = Some(r.map_err(bad_input)?);
            st.seconds = Some(secs);
        }
    }
    Ok(())
}

#[pymethods]
impl FixtureStream {
    fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }
    fn __next__(&self, py: Python<'_>) -> PyResult<Option<PyFixture>> {
        let mut st = self.lock()?;
        loop {
            let Some(rx) = st.rx.as_mut() else {
                return Ok(None);
            };
            match py.detach(move || rx.recv_timeout(TICK)) {
                Ok(f) => {
                    st.yielded += 1;
                    return Ok(Some(PyFixture {
                        fixture: f,
                        value: Lazy::new(),
                    }));
                }
                Err(RecvTimeoutError::Timeout) => {
                    let step = py.check_signals().and_then(|_| {
                        report(self.progress.as_ref().map(|p| p.bind(py)), &self.ctl)
                    });
                    if let Err(e) = step {
                        finish(py, &mut st, &self.ctl, true)?;
                        return Err(e);
                    }
                }
                Err(RecvTimeoutError::Disconnected) => {
                    finish(py, &mut st, &self.ctl, false)?;
                    report(self.progress.as_ref().map(|p| p.bind(py)), &self.ctl)?;
                    return Ok(None);
                }
            }
        }
    }
    /// Stop the enumeration (the stream then ends).
    fn close(&self, py: Python<'_>) -> PyResult<()> {
        let mut st = self.lock()?;
        finish(py, &mut st, &self.ctl, true)
    }
    /// The counts (docs/json.md), once the stream is exhausted; else `None`.
    #[getter]
    fn counts(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        let st = self.lock()?;
        st.counts.map(|c| to_py(py, &value_of(&c)?)).transpose()
    }
    /// Wall-clock seconds of the enumeration, once exhausted.
    #[getter]
    fn seconds(&self) -> PyResult<Option<f64>> {
        Ok(self.lock()?.seconds)
    }
    /// `(done, total)` units of enumeration work (locator-2 positions) so
    /// far; `done` stops growing while the stream's buffer is full.
    #[getter]
    fn work(&self) -> (u64, u64) {
        self.ctl.get()
    }
    /// Fixtures yielded so far.
    #[getter]
    fn yielded(&self) -> PyResult<u64> {
        Ok(self.lock()?.yielded)
    }
    /// The part as used.
    #[getter]
    fn part(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        to_py(py, &value_of(&self.part)?)
    }
    /// The device parameters.
    #[getter]
    fn fixture(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        let mut v = value_of(&self.params)?;
        if let Some(m) = v.as_object_mut() {
            m.remove("tol");
            m.insert("type".into(), Value::from(self.types.name()));
        }
        to_py(py, &v)
    }
    /// The pruning mode.
    #[getter]
    fn pruning(&self) -> String {
        self.pruning.to_string()
    }
    fn __enter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }
    #[pyo3(signature = (*_args))]
    fn __exit__(&self, py: Python<'_>, _args: &Bound<'_, pyo3::types::PyTuple>) -> PyResult<bool> {
        self.close(py)?;
        Ok(false)
    }
}

impl Drop for FixtureStream {
    fn drop(&mut self) {
        // Stop the worker; it ends at its next unit of work.
        self.ctl.cancel.store(true, Ordering::Relaxed);
        if let Ok(st) = self.state.get_mut() {
            st.rx = None;
        }
    }
}

/// Parsed arguments shared by `fixtures` and `count_fixtures`.
struct Job {
    solid: Arc<ConvexPolyhedron>,
    report: PartReport,
    params: FixtureParams,
    opts: SearchOptions,
}

#[allow(clippy::too_many_arguments)]
fn job(
    part: &Bound<'_, PyAny>,
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    locator_radius: f64,
    kind: &str,
    pruning: &str,
) -> PyResult<Job> {
    let params = fixture_params(grid, heights, pitch, height_step, locator_radius)?;
    let types = type_arg(kind)?;
    let pruning = crate::gripper::pruning_arg(pruning)?;
    let (name, solid, report) = solid_arg(part)?;
    if solid.face_count() < 4 {
        return Err(bad_input(format!(
            "{name}: invalid fixture parameter: the part has {} faces; a four-locator fixture needs at least 4",
            solid.face_count()
        )));
    }
    Ok(Job {
        solid,
        report,
        params,
        opts: SearchOptions {
            types,
            pruning,
            solve: true,
        },
    })
}

/// Every four-locator immobilizing fixture (§3.4), streamed: returns a
/// `FixtureStream` at once; the enumeration runs on a worker thread and
/// waits whenever `buffer` fixtures are ready but not yet taken.
#[pyfunction]
#[pyo3(signature = (
    part, *,
    grid = FixtureParams::default().grid,
    heights = FixtureParams::default().heights,
    pitch = FixtureParams::default().pitch,
    height_step = FixtureParams::default().height_step,
    locator_radius = FixtureParams::default().locator_radius,
    r#type = "both",
    pruning = "full",
    progress = None,
    buffer = 256,
))]
#[allow(clippy::too_many_arguments)]
fn fixtures(
    part: &Bound<'_, PyAny>,
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    locator_radius: f64,
    r#type: &str,
    pruning: &str,
    progress: Option<Py<PyAny>>,
    buffer: usize,
) -> PyResult<FixtureStream> {
    let j = job(
        part,
        grid,
        heights,
        pitch,
        height_step,
        locator_radius,
        r#type,
        pruning,
    )?;
    if buffer == 0 {
        return Err(bad_input("buffer must be at least 1"));
    }
    let (tx, rx) = mpsc::sync_channel::<Fixture>(buffer);
    let ctl = Arc::new(Control::default());
    let (c, solid, params, opts) = (ctl.clone(), j.solid.clone(), j.params, j.opts);
    let worker = std::thread::Builder::new()
        .name("inescapable-fixtures".into())
        .spawn(move || {
            let t = Instant::now();
            let r = enumerate_fixtures_cancellable(
                &solid,
                &params,
                &opts,
                &mut |f| {
                    if tx.send(f).is_err() {
                        // The stream was dropped.
                        c.cancel.store(true, Ordering::Relaxed);
                    }
                },
                &|d, n| c.set(d, n),
                &c.cancel,
            );
            (r.map_err(|e| e.to_string()), t.elapsed().as_secs_f64())
        })
        .map_err(|e| crate::errors::internal(format!("cannot start a worker thread: {e}")))?;
    Ok(FixtureStream {
        state: Mutex::new(StreamState {
            rx: Some(rx),
            worker: Some(worker),
            counts: None,
            seconds: None,
            yielded: 0,
        }),
        ctl,
        progress,
        part: j.report,
        params: j.params,
        types: j.opts.types,
        pruning: j.opts.pruning,
    })
}

/// The counts of `fixtures(...)` without keeping any fixture (`ics
/// fixture --count-only`): a record with `counts` and `seconds`.
#[pyfunction]
#[pyo3(signature = (
    part, *,
    grid = FixtureParams::default().grid,
    heights = FixtureParams::default().heights,
    pitch = FixtureParams::default().pitch,
    height_step = FixtureParams::default().height_step,
    locator_radius = FixtureParams::default().locator_radius,
    r#type = "both",
    pruning = "full",
    progress = None,
))]
#[allow(clippy::too_many_arguments)]
fn count_fixtures(
    py: Python<'_>,
    part: &Bound<'_, PyAny>,
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    locator_radius: f64,
    r#type: &str,
    pruning: &str,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let j = job(
        part,
        grid,
        heights,
        pitch,
        height_step,
        locator_radius,
        r#type,
        pruning,
    )?;
    let (solid, params, opts) = (&*j.solid, &j.params, &j.opts);
    let (counts, seconds) = run_long(py, progress, |ctl| {
        let t = Instant::now();
        let r = enumerate_fixtures_cancellable(
            solid,
            params,
            opts,
            &mut |_| {},
            &|d, n| ctl.set(d, n),
            &ctl.cancel,
        );
        (r.map_err(|e| e.to_string()), t.elapsed().as_secs_f64())
    })?;
    let counts = counts.map_err(bad_input)?;
    let v = serde_json::json!({"counts": value_of(&counts)?, "seconds": seconds});
    to_py(py, &v)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyFixture>()?;
    m.add_class::<FixtureStream>()?;
    m.add_function(wrap_pyfunction!(fixtures, m)?)?;
    m.add_function(wrap_pyfunction!(count_fixtures, m)?)?;
    Ok(())
}
