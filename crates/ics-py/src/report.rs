//! Typed results: a library report type (`ics_core::mobility::MobilityReport`,
//! `ics_robots::report::PlanReport`, ...) wrapped as a Python object whose
//! attributes are its JSON keys and whose `to_json()` is exactly what the
//! CLI prints for the command (`ics_core::output::Document` + newline).

/// Define a frozen Python class `$py` (Rust name `$ty`) around the library
/// report `$rust`, printed by the CLI under `command`.
#[macro_export]
macro_rules! typed_report {
    ($ty:ident, $py:literal, $rust:ty, $doc:literal) => {
        #[doc = $doc]
        #[pyo3::pyclass(frozen, module = "inescapable", name = $py)]
        pub struct $ty {
            /// The CLI subcommand (`"robots plan"`, `"jamming"`, ...).
            pub command: &'static str,
            /// The library's typed result.
            pub report: $rust,
            value: $crate::record::Lazy,
        }

        impl $ty {
            /// Wrap a report printed by the CLI as `command`.
            pub fn new(command: &'static str, report: $rust) -> Self {
                $ty {
                    command,
                    report,
                    value: $crate::record::Lazy::new(),
                }
            }
            fn value(&self) -> pyo3::PyResult<&serde_json::Value> {
                self.value.get(&self.report)
            }
        }

        $crate::record_methods!($ty, $py);

        #[pyo3::pymethods]
        impl $ty {
            /// Exactly what `ics COMMAND ... --json` prints (pretty, with
            /// `schema_version` and `command`, a final newline).
            fn to_json(&self) -> pyo3::PyResult<String> {
                $crate::record::document(self.command, &self.report)
            }
            /// The CLI subcommand whose output this is.
            #[getter]
            fn command(&self) -> &'static str {
                self.command
            }
            /// The document's `schema_version`.
            #[getter]
            fn schema_version(&self) -> u32 {
                ics_core::output::SCHEMA_VERSION
            }
        }
    };
}
