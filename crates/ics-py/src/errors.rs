//! Error mapping: bad input raises `ValueError` with the CLI's message (the
//! CLI prints `error: {message}`); other failures raise `IcsError`.

use pyo3::exceptions::{PyException, PyValueError};
use pyo3::PyErr;

pyo3::create_exception!(
    inescapable,
    IcsError,
    PyException,
    "A failure of the inescapable library that is not bad input (an internal error)."
);

/// Bad input: `ValueError(message)`.
pub fn bad_input(message: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(message.to_string())
}

/// Anything else: `IcsError(message)`.
pub fn internal(message: impl std::fmt::Display) -> PyErr {
    IcsError::new_err(message.to_string())
}
