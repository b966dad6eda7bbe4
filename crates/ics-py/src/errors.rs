//! Error mapping: bad input raises `ValueError` with the CLI's message (the
//! CLI prints `error: {message}` and exits 2); a planner that finds nothing
//! raises `NoPlanError` (the CLI exits 3); other failures raise `IcsError`
//! (the CLI exits 1).

use pyo3::exceptions::{PyException, PyValueError};
use pyo3::prelude::*;
use pyo3::PyErr;

pyo3::create_exception!(
    inescapable,
    IcsError,
    PyException,
    "A failure of the inescapable library that is not bad input."
);

pyo3::create_exception!(
    inescapable,
    NoPlanError,
    IcsError,
    "The input was valid but the planner found nothing (no plan, no capture discs, no jam-free placement): \
     the CLI's exit code 3. `report` holds the result computed on the way when the CLI prints one \
     (`jamming four-robots`), else None."
);

/// Bad input: `ValueError(message)`.
pub fn bad_input(message: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(message.to_string())
}

/// Anything else: `IcsError(message)`.
pub fn internal(message: impl std::fmt::Display) -> PyErr {
    IcsError::new_err(message.to_string())
}

/// "No plan / no solution found": `NoPlanError(message)` with its
/// `report` attribute set to `report` (or `None`).
pub fn no_plan(
    py: Python<'_>,
    message: impl std::fmt::Display,
    report: Option<Py<PyAny>>,
) -> PyErr {
    let e = NoPlanError::new_err(message.to_string());
    let value = e.value(py);
    let r = report.unwrap_or_else(|| py.None());
    if let Err(x) = value.setattr("report", r) {
        return x;
    }
    e
}

/// A robots error as the CLI maps it: "no plan" → `NoPlanError`, the rest
/// bad input.
pub fn robots(py: Python<'_>, e: ics_robots::RobotsError) -> PyErr {
    match e {
        ics_robots::RobotsError::NoPlan(_) => no_plan(py, e, None),
        // Only after the caller's own exception (Ctrl-C, a raising
        // `progress`), which `run_long` raises instead.
        ics_robots::RobotsError::Cancelled => internal(e),
        _ => bad_input(e),
    }
}
