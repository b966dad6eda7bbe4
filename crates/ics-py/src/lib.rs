//! The Python module `inescapable` (issue 13): PyO3 bindings over the same
//! library crates as the `ics` CLI (ics-core, ics-io, ics-gripper,
//! ics-fixture, ics-robots). The module adds no logic of its own beyond
//! conversions: every result is a library type, exposed as a Python object
//! whose attributes are the keys of its documented JSON (docs/json.md),
//! with float arrays as numpy arrays, and whose `to_json()` writes what the
//! CLI prints (`ics_core::output`).
//!
//! Built with maturin from `crates/ics-py/pyproject.toml`; the Python side
//! (re-exports, `.pyi` stubs, `py.typed`) lives in `python/inescapable/`.

mod errors;
mod fixture;
mod gripper;
mod mobility;
mod part;
mod record;
mod robots;
mod run;

use pyo3::prelude::*;

/// The native module, imported by `inescapable/__init__.py`.
#[pymodule]
fn _inescapable(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("IcsError", py.get_type::<errors::IcsError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("SCHEMA_VERSION", ics_core::output::SCHEMA_VERSION)?;
    record::register(m)?;
    part::register(m)?;
    mobility::register(m)?;
    gripper::register(m)?;
    fixture::register(m)?;
    robots::register(m)?;
    Ok(())
}
