//! The Python module `inescapable` (issue 13): PyO3 bindings over the same
//! library crates as the `ics` CLI (ics-core, ics-io, ics-gripper,
//! ics-fixture, ics-robots, ics-friction). The module adds no logic of its own beyond
//! conversions: every result is a library type, exposed as a Python object
//! whose attributes are the keys of its documented JSON (docs/json.md),
//! with float arrays as numpy arrays, and whose `to_json()` writes what the
//! CLI prints (`ics_core::output`).
//!
//! Built with maturin from `crates/ics-py/pyproject.toml`; the Python side
//! (re-exports, `.pyi` stubs, `py.typed`) lives in `python/inescapable/`.

mod errors;
mod fixture;
mod friction;
mod gripper;
mod manipulate;
mod mobility;
mod part;
mod record;
mod report;
mod robots;
mod run;

use pyo3::prelude::*;

/// The keyword defaults, read from the library's `Default` impls (the
/// functions' signatures use the same expressions).
fn defaults(py: Python<'_>) -> PyResult<Py<PyAny>> {
    let mut fixture = record::value_of(&ics_fixture::FixtureParams::default())?;
    if let Some(m) = fixture.as_object_mut() {
        m.remove("tol");
    }
    let plan = ics_robots::PlanOptions::default();
    let nav = ics_robots::navigate::NavigateOptions::default();
    let v = serde_json::json!({
        "gripper": record::value_of(&ics_gripper::GripperParams::default())?,
        "fixture": fixture,
        "manipulate": record::value_of(&ics_gripper::ManipulationOptions::default())?,
        "robots_plan": {"safety": plan.safety, "planner": plan.obstacle_planner.to_string()},
        "robots_navigate": {
            "epsilon": nav.epsilon,
            "seed": nav.global.seed,
            "max_samples": nav.global.max_samples,
        },
        "jamming_sweep": {"steps": ics_friction::sweep::DEFAULT_STEPS},
        "four_robots": {
            "grid": ics_friction::four::DEFAULT_GRID,
            "start_fraction": ics_friction::four::DEFAULT_START_FRACTION,
        },
        "pruning": ics_core::Pruning::default().to_string(),
    });
    record::to_plain(py, &v)
}

/// The native module, imported by `inescapable/__init__.py`.
#[pymodule]
fn _inescapable(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("IcsError", py.get_type::<errors::IcsError>())?;
    m.add("NoPlanError", py.get_type::<errors::NoPlanError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add("SCHEMA_VERSION", ics_core::output::SCHEMA_VERSION)?;
    m.add("DEFAULTS", defaults(py)?)?;
    record::register(m)?;
    part::register(m)?;
    mobility::register(m)?;
    gripper::register(m)?;
    manipulate::register(m)?;
    fixture::register(m)?;
    robots::register(m)?;
    friction::register(m)?;
    Ok(())
}
