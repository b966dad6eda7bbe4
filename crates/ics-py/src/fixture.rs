//! Modular fixtures (thesis ch. 3): `fixtures(...)` streams every
//! immobilizing fixture from a worker thread through a bounded channel
//! (the enumeration pauses while the channel is full, so memory stays
//! bounded whatever the grid), and `count_fixtures(...)` counts them.
//!
//! Both run the library's engine exactly as `ics fixture` does
//! (`ics_fixture::plan` + `execute`, every fixture re-verified, the
//! reductions on unless `pruning="none"`), so a `Fixture`'s `to_json()` is
//! one line of `ics fixture --jsonl`, `FixtureStream.collect().to_json()`
//! and `FixtureStream.write_json(file)` are `ics fixture --json`, and
//! `count_fixtures(...).to_json()` is `ics fixture --count-only --json`.

use crate::errors::{bad_input, internal};
use crate::part::solid_arg;
use crate::record::{line, to_py, value_of, Lazy};
use crate::run::{panic_message, report, run_long, Control, TICK};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::output::JsonArrayStream;
use ics_core::report::PartReport;
use ics_core::Pruning;
use ics_fixture::report::{FixtureHead, FixtureTail, SearchReport};
use ics_fixture::{
    execute, plan, DeviceReport, FixtureEntry, FixtureError, FixtureParams, FixtureReport, Plan,
    RunOptions, RunOutcome, SearchOptions, Shard, TypeSelection,
};
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use serde_json::Value;
use std::cell::RefCell;
use std::io::Write;
use std::sync::atomic::Ordering;
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::sync::{Arc, Mutex};
use std::thread::JoinHandle;
use std::time::Instant;

crate::typed_report!(
    PyFixtureReport,
    "FixtureReport",
    FixtureReport,
    "The result of `ics fixture` (thesis ch. 3): `part`, `fixture`, `pruning`, `listed`, `fixtures` \
     (records; absent from `count_fixtures`), `search`, `counts`, `seconds`."
);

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

/// A library error of a run, as the CLI maps it: a failed re-verification
/// is an internal failure (`IcsError`), the rest bad input naming the part.
fn run_error(name: &str, e: FixtureError) -> PyErr {
    match e {
        FixtureError::Verification(m) => internal(m),
        e => bad_input(format!("{name}: {e}")),
    }
}

/// One immobilizing fixture, as `ics fixture` lists it (docs/json.md,
/// "Each fixture"): `type`, `faces`, `locators`, `physical_heights`,
/// `locator_centers`, `plate_separation`, `plate_gap`, `plate_levels`,
/// `pose`, `contacts`, `equilibrium_weights`, `immobility_margin`,
/// `stable`; plus `residual` (the pose equations' residual, not in JSON).
#[pyclass(frozen, module = "inescapable", name = "Fixture")]
pub struct PyFixture {
    entry: FixtureEntry,
    residual: f64,
    value: Lazy,
}

impl PyFixture {
    fn value(&self) -> PyResult<&Value> {
        self.value.get(&self.entry)
    }
}

crate::record_methods!(PyFixture, "Fixture");

#[pymethods]
impl PyFixture {
    /// This fixture as one line of `ics fixture --jsonl` (no newline).
    fn to_json(&self) -> PyResult<String> {
        line(&self.entry)
    }
    /// Largest residual of the pose equations after polishing (the
    /// library's `Fixture.residual`; not part of the JSON).
    #[getter]
    fn residual(&self) -> f64 {
        self.residual
    }
}

/// What the worker hands back when it ends.
type Outcome = Result<RunOutcome, FixtureError>;

struct StreamState {
    rx: Option<Receiver<(FixtureEntry, f64)>>,
    worker: Option<JoinHandle<Outcome>>,
    tail: Option<FixtureTail>,
    yielded: u64,
}

/// The stream returned by `fixtures(...)`: iterate it for `Fixture`s in
/// enumeration order; `search`, `counts` and `seconds` are set once it is
/// exhausted. Dropping or `close()`-ing it stops the enumeration.
#[pyclass(frozen, module = "inescapable", name = "FixtureStream")]
pub struct FixtureStream {
    state: Mutex<StreamState>,
    ctl: Arc<Control>,
    progress: Option<Py<PyAny>>,
    name: String,
    part: PartReport,
    device: DeviceReport,
    pruning: Pruning,
    reductions: bool,
    estimated_candidates: u64,
    started: Instant,
}

impl FixtureStream {
    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, StreamState>> {
        self.state
            .try_lock()
            .map_err(|_| PyRuntimeError::new_err("the fixture stream is in use by another thread"))
    }

    /// Stop the worker and collect its outcome (GIL released while
    /// joining). A finished run sets `tail`.
    fn finish(&self, py: Python<'_>, st: &mut StreamState, cancel: bool) -> PyResult<()> {
        if cancel {
            self.ctl.cancel.store(true, Ordering::Relaxed);
        }
        st.rx = None;
        if let Some(h) = st.worker.take() {
            let r = py.detach(move || h.join()).map_err(panic_message)?;
            if !cancel {
                let outcome = r.map_err(|e| run_error(&self.name, e))?;
                st.tail = Some(FixtureTail {
                    search: SearchReport::new(
                        &outcome,
                        self.reductions,
                        Shard::WHOLE,
                        self.estimated_candidates,
                    ),
                    counts: outcome.counts,
                    // Like the CLI: from before planning to the end.
                    seconds: self.started.elapsed().as_secs_f64(),
                });
            }
        }
        Ok(())
    }

    /// The next fixture entry, or `None` at the end (then `tail` is set).
    fn next_entry(
        &self,
        py: Python<'_>,
        st: &mut StreamState,
    ) -> PyResult<Option<(FixtureEntry, f64)>> {
        let progress = self.progress.as_ref().map(|p| p.bind(py));
        loop {
            let Some(rx) = st.rx.as_mut() else {
                return Ok(None);
            };
            match py.detach(move || rx.recv_timeout(TICK)) {
                Ok(f) => {
                    st.yielded += 1;
                    return Ok(Some(f));
                }
                Err(RecvTimeoutError::Timeout) => {
                    let step = py.check_signals().and_then(|_| report(progress, &self.ctl));
                    if let Err(e) = step {
                        self.finish(py, st, true)?;
                        return Err(e);
                    }
                }
                Err(RecvTimeoutError::Disconnected) => {
                    self.finish(py, st, false)?;
                    report(progress, &self.ctl)?;
                    return Ok(None);
                }
            }
        }
    }

    /// The document's keys before `fixtures`.
    fn head(&self) -> FixtureHead<'_> {
        FixtureHead {
            part: &self.part,
            fixture: self.device,
            pruning: self.pruning,
            listed: "all".into(),
        }
    }

    /// Refuse to make the whole document from a stream already consumed.
    fn fresh(&self, st: &StreamState, what: &str) -> PyResult<()> {
        if st.yielded > 0 || st.tail.is_some() || st.rx.is_none() {
            return Err(PyRuntimeError::new_err(format!(
                "{what} needs a fresh stream: {} fixtures were already taken{}",
                st.yielded,
                if st.rx.is_none() {
                    " and the stream has ended"
                } else {
                    ""
                }
            )));
        }
        Ok(())
    }
}

/// A text file object (`write(str)`), buffered: what `write_json` writes
/// into.
struct PyTextWriter<'py, 'e> {
    file: Bound<'py, PyAny>,
    buf: Vec<u8>,
    /// The exception a failed `write()` raised.
    error: &'e RefCell<Option<PyErr>>,
}

/// A write failure as the Python exception behind it, if any.
fn write_error(slot: &RefCell<Option<PyErr>>, e: std::io::Error) -> PyErr {
    slot.borrow_mut()
        .take()
        .unwrap_or_else(|| internal(format!("cannot write JSON: {e}")))
}

impl PyTextWriter<'_, '_> {
    fn push(&mut self) -> std::io::Result<()> {
        if self.buf.is_empty() {
            return Ok(());
        }
        let text = std::str::from_utf8(&self.buf).map_err(std::io::Error::other)?;
        let r = self.file.call_method1("write", (text,));
        self.buf.clear();
        match r {
            Ok(_) => Ok(()),
            Err(e) => {
                *self.error.borrow_mut() = Some(e);
                Err(std::io::Error::other("the file's write() failed"))
            }
        }
    }
}

impl Write for PyTextWriter<'_, '_> {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.buf.extend_from_slice(b);
        // Only whole lines (so never a split UTF-8 sequence) go out.
        if self.buf.len() >= 1 << 16 {
            if let Some(cut) = self.buf.iter().rposition(|&c| c == b'\n') {
                let rest = self.buf.split_off(cut + 1);
                self.push()?;
                self.buf = rest;
            }
        }
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.push()
    }
}

#[pymethods]
impl FixtureStream {
    fn __iter__(slf: PyRef<'_, Self>) -> PyRef<'_, Self> {
        slf
    }
    fn __next__(&self, py: Python<'_>) -> PyResult<Option<PyFixture>> {
        let mut st = self.lock()?;
        Ok(self
            .next_entry(py, &mut st)?
            .map(|(entry, residual)| PyFixture {
                entry,
                residual,
                value: Lazy::new(),
            }))
    }
    /// Stop the enumeration (the stream then ends).
    fn close(&self, py: Python<'_>) -> PyResult<()> {
        let mut st = self.lock()?;
        self.finish(py, &mut st, true)
    }
    /// Run the whole enumeration and keep every fixture: the
    /// `FixtureReport` whose `to_json()` is `ics fixture --json`. Only on a
    /// fresh stream (no fixture taken yet); it holds all the fixtures in
    /// memory (see `write_json` for the streamed document).
    fn collect(&self, py: Python<'_>) -> PyResult<PyFixtureReport> {
        let mut st = self.lock()?;
        self.fresh(&st, "collect()")?;
        let mut all = Vec::new();
        while let Some((e, _)) = self.next_entry(py, &mut st)? {
            all.push(e);
        }
        let tail = st
            .tail
            .clone()
            .ok_or_else(|| internal("the enumeration ended early"))?;
        let head = self.head();
        Ok(PyFixtureReport::new(
            "fixture",
            FixtureReport {
                part: head.part.clone(),
                fixture: head.fixture,
                pruning: head.pruning,
                listed: head.listed,
                fixtures: Some(all),
                search: tail.search,
                counts: tail.counts,
                seconds: tail.seconds,
            },
        ))
    }
    /// Write `ics fixture --json`'s document into the text file `file`
    /// (anything with `write(str)`) as the fixtures are found, holding
    /// none of them: the head first, each fixture as it arrives, then
    /// `search`, `counts` and `seconds`. Only on a fresh stream; consumes
    /// it. Returns the number of fixtures written.
    fn write_json(&self, py: Python<'_>, file: Bound<'_, PyAny>) -> PyResult<u64> {
        let mut st = self.lock()?;
        self.fresh(&st, "write_json()")?;
        let slot = RefCell::new(None);
        let w = PyTextWriter {
            file,
            buf: Vec::with_capacity(1 << 16),
            error: &slot,
        };
        let head = self.head();
        let mut s = match JsonArrayStream::begin(w, "fixture", &head, "fixtures") {
            Ok(s) => s,
            Err(io) => {
                let err = write_error(&slot, io);
                self.finish(py, &mut st, true)?;
                return Err(err);
            }
        };
        let mut n = 0u64;
        while let Some((e, _)) = self.next_entry(py, &mut st)? {
            if let Err(io) = s.item(&e) {
                // A failed write stops the enumeration.
                let err = write_error(&slot, io);
                self.finish(py, &mut st, true)?;
                return Err(err);
            }
            n += 1;
        }
        let tail = st
            .tail
            .clone()
            .ok_or_else(|| internal("the enumeration ended early"))?;
        let mut w = s.end(&tail).map_err(|e| write_error(&slot, e))?;
        w.flush().map_err(|e| write_error(&slot, e))?;
        Ok(n)
    }
    /// The counts (docs/json.md), once the stream is exhausted; else `None`.
    #[getter]
    fn counts(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        let st = self.lock()?;
        st.tail
            .as_ref()
            .map(|t| to_py(py, &value_of(&t.counts)?))
            .transpose()
    }
    /// How the run went (`search` of docs/json.md), once exhausted.
    #[getter]
    fn search(&self, py: Python<'_>) -> PyResult<Option<Py<PyAny>>> {
        let st = self.lock()?;
        st.tail
            .as_ref()
            .map(|t| to_py(py, &value_of(&t.search)?))
            .transpose()
    }
    /// Wall-clock seconds of the run (planning included), once exhausted.
    #[getter]
    fn seconds(&self) -> PyResult<Option<f64>> {
        Ok(self.lock()?.tail.as_ref().map(|t| t.seconds))
    }
    /// `(done, total)` units of enumeration work (estimated pose systems)
    /// so far; `done` stops growing while the stream's buffer is full.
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
    /// The device parameters and fixture types (`fixture` of docs/json.md).
    #[getter]
    fn fixture(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        to_py(py, &value_of(&self.device)?)
    }
    /// The pruning mode.
    #[getter]
    fn pruning(&self) -> String {
        self.pruning.to_string()
    }
    /// Whether the exact rules and the symmetry reduction are used.
    #[getter]
    fn reductions(&self) -> bool {
        self.reductions
    }
    /// Always `"all"` (the stream lists every fixture in enumeration order).
    #[getter]
    fn listed(&self) -> &'static str {
        "all"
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

/// Parsed and planned arguments shared by `fixtures` and `count_fixtures`.
struct Job {
    name: String,
    solid: Arc<ConvexPolyhedron>,
    report: PartReport,
    params: FixtureParams,
    opts: SearchOptions,
    set: Settings,
    plan: Plan,
    started: Instant,
}

/// The run options of `ics fixture` (whole run, no limit, every fixture
/// re-verified).
fn run_options(set: Settings, cancel: &std::sync::atomic::AtomicBool) -> RunOptions<'_> {
    RunOptions {
        reductions: set.reductions,
        shard: Shard::WHOLE,
        limit: None,
        deadline: set.deadline,
        cancel: Some(cancel),
        verify: true,
        table_counts: set.table_counts,
    }
}

/// The run settings beyond the search options.
#[derive(Clone, Copy)]
struct Settings {
    /// The exact rules and the symmetry reduction (`--no-reductions`).
    reductions: bool,
    /// The thesis's S and P+S counts (`--table-counts`).
    table_counts: bool,
    /// `--time-limit`: stop cleanly at this instant.
    deadline: Option<Instant>,
}

/// The fixture keyword arguments.
struct Args<'a> {
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    locator_radius: f64,
    kind: &'a str,
    pruning: &'a str,
    reductions: bool,
    table_counts: bool,
    time_limit: Option<f64>,
}

fn job(py: Python<'_>, part: &Bound<'_, PyAny>, a: Args<'_>) -> PyResult<Job> {
    let params = fixture_params(a.grid, a.heights, a.pitch, a.height_step, a.locator_radius)?;
    let types = type_arg(a.kind)?;
    let pruning = crate::gripper::pruning_arg(a.pruning)?;
    let (name, solid, report) = solid_arg(part)?;
    let opts = SearchOptions {
        types,
        pruning,
        solve: true,
    };
    let started = Instant::now();
    let deadline = match a.time_limit {
        Some(t) if !(t.is_finite() && t > 0.0) => {
            return Err(bad_input(format!(
                "time_limit must be a positive number of seconds, got {t}"
            )))
        }
        Some(t) => Some(started + std::time::Duration::from_secs_f64(t.min(1e9))),
        None => None,
    };
    let set = Settings {
        // As the CLI: `--no-reductions` or `--pruning none` turn them off.
        reductions: a.reductions && pruning != Pruning::None,
        table_counts: a.table_counts,
        deadline,
    };
    let never = std::sync::atomic::AtomicBool::new(false);
    let run = run_options(set, &never);
    let s = &*solid;
    let planned = py
        .detach(|| plan(s, &params, &opts, &run))
        .map_err(|e| run_error(&name, e))?;
    Ok(Job {
        name,
        solid,
        report,
        params,
        opts,
        set,
        plan: planned,
        started,
    })
}

/// Every four-locator immobilizing fixture (§3.4), streamed: returns a
/// `FixtureStream` at once (after planning the run, so bad input raises
/// here); the enumeration runs on a worker thread and waits whenever
/// `buffer` fixtures are ready but not yet taken.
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
    reductions = true,
    table_counts = false,
    time_limit = None,
    progress = None,
    buffer = 256,
))]
#[allow(clippy::too_many_arguments)]
fn fixtures(
    py: Python<'_>,
    part: &Bound<'_, PyAny>,
    grid: usize,
    heights: usize,
    pitch: f64,
    height_step: f64,
    locator_radius: f64,
    r#type: &str,
    pruning: &str,
    reductions: bool,
    table_counts: bool,
    time_limit: Option<f64>,
    progress: Option<Py<PyAny>>,
    buffer: usize,
) -> PyResult<FixtureStream> {
    if buffer == 0 {
        return Err(bad_input("buffer must be at least 1"));
    }
    let j = job(
        py,
        part,
        Args {
            grid,
            heights,
            pitch,
            height_step,
            locator_radius,
            kind: r#type,
            pruning,
            reductions,
            table_counts,
            time_limit,
        },
    )?;
    let (tx, rx) = mpsc::sync_channel::<(FixtureEntry, f64)>(buffer);
    let ctl = Arc::new(Control::default());
    let device = DeviceReport::new(&j.params, j.opts.types);
    let estimated_candidates = j.plan.estimated_candidates();
    let Job {
        name,
        solid,
        report: part_report,
        params,
        opts,
        set,
        plan: planned,
        started,
    } = j;
    let c = ctl.clone();
    let worker = std::thread::Builder::new()
        .name("inescapable-fixtures".into())
        .spawn(move || {
            let run = run_options(set, &c.cancel);
            execute(
                &solid,
                &params,
                &opts,
                &run,
                &planned,
                &mut |f| {
                    let e = FixtureEntry::new(&f, &params);
                    if tx.send((e, f.residual)).is_err() {
                        // The stream was dropped.
                        c.cancel.store(true, Ordering::Relaxed);
                    }
                },
                &|d, n| c.set(d, n),
            )
        })
        .map_err(|e| internal(format!("cannot start a worker thread: {e}")))?;
    Ok(FixtureStream {
        state: Mutex::new(StreamState {
            rx: Some(rx),
            worker: Some(worker),
            tail: None,
            yielded: 0,
        }),
        ctl,
        progress,
        name,
        part: part_report,
        device,
        pruning: opts.pruning,
        reductions: set.reductions,
        estimated_candidates,
        started,
    })
}

/// The counts of `fixtures(...)` without keeping any fixture (`ics
/// fixture --count-only`): a `FixtureReport` with `listed == "none"`, no
/// `fixtures`, and `search`, `counts`, `seconds`.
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
    reductions = true,
    table_counts = false,
    time_limit = None,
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
    reductions: bool,
    table_counts: bool,
    time_limit: Option<f64>,
    progress: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyFixtureReport> {
    let j = job(
        py,
        part,
        Args {
            grid,
            heights,
            pitch,
            height_step,
            locator_radius,
            kind: r#type,
            pruning,
            reductions,
            table_counts,
            time_limit,
        },
    )?;
    let jr = &j;
    let outcome = run_long(py, progress, |ctl| {
        let run = run_options(jr.set, &ctl.cancel);
        execute(
            &jr.solid,
            &jr.params,
            &jr.opts,
            &run,
            &jr.plan,
            &mut |_| {},
            &|d, n| ctl.set(d, n),
        )
    })?
    .map_err(|e| run_error(&j.name, e))?;
    let seconds = j.started.elapsed().as_secs_f64();
    Ok(PyFixtureReport::new(
        "fixture",
        FixtureReport {
            part: j.report.clone(),
            fixture: DeviceReport::new(&j.params, j.opts.types),
            pruning: j.opts.pruning,
            listed: "none".into(),
            fixtures: None,
            search: SearchReport::new(
                &outcome,
                j.set.reductions,
                Shard::WHOLE,
                j.plan.estimated_candidates(),
            ),
            counts: outcome.counts,
            seconds,
        },
    ))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyFixture>()?;
    m.add_class::<FixtureStream>()?;
    m.add_class::<PyFixtureReport>()?;
    m.add_function(wrap_pyfunction!(fixtures, m)?)?;
    m.add_function(wrap_pyfunction!(count_fixtures, m)?)?;
    Ok(())
}
