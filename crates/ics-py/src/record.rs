//! Results as Python objects: a serialized library type becomes an object
//! whose attributes are its JSON keys (so the names are those of
//! docs/json.md by construction), float arrays become numpy arrays, index
//! arrays stay lists, nested objects become [`Record`]s.
//!
//! Attribute values are the exact library values; only `to_json()` rounds
//! (through `ics_core::output`, like the CLI).

use crate::errors::internal;
use pyo3::exceptions::{PyAttributeError, PyKeyError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyList};
use serde::Serialize;
use serde_json::{Map, Value};

/// `serde_json::to_value` (unrounded) of a library result.
pub fn value_of<T: Serialize + ?Sized>(t: &T) -> PyResult<Value> {
    serde_json::to_value(t).map_err(|e| internal(format!("cannot convert a result: {e}")))
}

/// Exactly what the CLI prints for `command` with the typed result `t`:
/// the pretty document (`schema_version`, `command`, the result's keys)
/// and a newline.
pub fn document<T: Serialize>(command: &str, t: &T) -> PyResult<String> {
    let doc = ics_core::output::Document::new(command, t);
    let mut s = ics_core::output::to_string_pretty(&doc)
        .map_err(|e| internal(format!("cannot write JSON: {e}")))?;
    s.push('\n');
    Ok(s)
}

/// One compact JSON line (what the CLI writes per item with `--jsonl`),
/// without the newline.
pub fn line<T: Serialize + ?Sized>(t: &T) -> PyResult<String> {
    ics_core::output::to_line(t).map_err(|e| internal(format!("cannot write JSON: {e}")))
}

static NUMPY_ARRAY: PyOnceLock<Py<PyAny>> = PyOnceLock::new();

/// `numpy.array(obj, dtype=float64)`.
pub fn numpy_f64<'py>(py: Python<'py>, obj: Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    let array = NUMPY_ARRAY.get_or_try_init(py, || -> PyResult<Py<PyAny>> {
        Ok(py.import("numpy")?.getattr("array")?.unbind())
    })?;
    let kw = PyDict::new(py);
    kw.set_item("dtype", "float64")?;
    array.bind(py).call((obj,), Some(&kw))
}

fn is_float(v: &Value) -> bool {
    matches!(v, Value::Number(n) if n.is_f64())
}

/// A float array (`null` = a non-finite value): all floats or nulls, at
/// least one float.
fn float_row(a: &[Value]) -> bool {
    !a.is_empty() && a.iter().all(|x| is_float(x) || x.is_null()) && a.iter().any(is_float)
}

fn float_of(v: &Value) -> f64 {
    v.as_f64().unwrap_or(f64::NAN)
}

/// A value as a Python object (see the module doc).
pub fn to_py(py: Python<'_>, v: &Value) -> PyResult<Py<PyAny>> {
    Ok(match v {
        Value::Null => py.None(),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any().unbind(),
        Value::Number(n) => {
            if let Some(i) = n.as_u64() {
                i.into_pyobject(py)?.into_any().unbind()
            } else if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any().unbind()
            } else {
                n.as_f64()
                    .unwrap_or(f64::NAN)
                    .into_pyobject(py)?
                    .into_any()
                    .unbind()
            }
        }
        Value::String(s) => s.into_pyobject(py)?.into_any().unbind(),
        Value::Array(a) => {
            if float_row(a) {
                let l = PyList::new(py, a.iter().map(float_of))?;
                return Ok(numpy_f64(py, l.into_any())?.unbind());
            }
            let rows: Option<Vec<&Vec<Value>>> = a.iter().map(|x| x.as_array()).collect();
            if let Some(rows) = rows {
                let n = rows.first().map(|r| r.len()).unwrap_or(0);
                if n > 0 && rows.iter().all(|r| r.len() == n && float_row(r)) {
                    let l = PyList::empty(py);
                    for r in rows {
                        l.append(PyList::new(py, r.iter().map(float_of))?)?;
                    }
                    return Ok(numpy_f64(py, l.into_any())?.unbind());
                }
            }
            let l = PyList::empty(py);
            for x in a {
                l.append(to_py(py, x)?)?;
            }
            l.into_any().unbind()
        }
        Value::Object(m) => Py::new(py, Record { value: m.clone() })?.into_any(),
    })
}

/// A value as plain Python data (dicts, lists, floats; no numpy).
pub fn to_plain(py: Python<'_>, v: &Value) -> PyResult<Py<PyAny>> {
    Ok(match v {
        Value::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(to_plain(py, x)?)?;
            }
            l.into_any().unbind()
        }
        Value::Object(m) => {
            let d = PyDict::new(py);
            for (k, x) in m {
                d.set_item(k, to_plain(py, x)?)?;
            }
            d.into_any().unbind()
        }
        other => to_py(py, other)?,
    })
}

/// The attribute `name` of an object value.
pub fn attr(py: Python<'_>, v: &Value, name: &str, owner: &str) -> PyResult<Py<PyAny>> {
    match v.get(name) {
        Some(x) => to_py(py, x),
        None => Err(PyAttributeError::new_err(format!(
            "'{owner}' object has no attribute '{name}'"
        ))),
    }
}

/// The keys of an object value.
pub fn keys(v: &Value) -> Vec<String> {
    v.as_object()
        .map(|m| m.keys().cloned().collect())
        .unwrap_or_default()
}

/// A short `repr`: the scalar fields, then the names of the others.
pub fn repr(owner: &str, v: &Value) -> String {
    let Some(m) = v.as_object() else {
        return format!("{owner}()");
    };
    let mut parts = Vec::new();
    for (k, x) in m {
        match x {
            Value::Array(_) | Value::Object(_) => parts.push(format!("{k}=…")),
            _ => parts.push(format!("{k}={x}")),
        }
    }
    format!("{owner}({})", parts.join(", "))
}

/// A nested result object (for example `grasp.pose`, `report.counts`):
/// attributes are its JSON keys.
#[pyclass(frozen, module = "inescapable", name = "Record")]
pub struct Record {
    value: Map<String, Value>,
}

#[pymethods]
impl Record {
    fn __getattr__(&self, py: Python<'_>, name: &str) -> PyResult<Py<PyAny>> {
        match self.value.get(name) {
            Some(x) => to_py(py, x),
            None => Err(PyAttributeError::new_err(format!(
                "'Record' object has no attribute '{name}'"
            ))),
        }
    }
    fn __getitem__(&self, py: Python<'_>, key: &str) -> PyResult<Py<PyAny>> {
        match self.value.get(key) {
            Some(x) => to_py(py, x),
            None => Err(PyKeyError::new_err(key.to_string())),
        }
    }
    fn __dir__(&self) -> Vec<String> {
        self.value.keys().cloned().collect()
    }
    /// The keys (as in docs/json.md).
    fn keys(&self) -> Vec<String> {
        self.value.keys().cloned().collect()
    }
    /// Plain Python data (dicts and lists).
    fn to_dict(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        to_plain(py, &Value::Object(self.value.clone()))
    }
    /// Compact JSON, rounded like the CLI's output.
    fn to_json(&self) -> PyResult<String> {
        line(&self.value)
    }
    fn __repr__(&self) -> String {
        repr("Record", &Value::Object(self.value.clone()))
    }
    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        match other.cast::<Record>() {
            Ok(o) => o.get().value == self.value,
            Err(_) => false,
        }
    }
}

/// The common methods of a result class whose value is `self.value()?`
/// (a `serde_json::Value` object): attribute access by JSON key,
/// `keys()`, `to_dict()`, `__dir__`, `__repr__`.
#[macro_export]
macro_rules! record_methods {
    ($ty:ident, $name:literal) => {
        #[pyo3::pymethods]
        impl $ty {
            fn __getattr__(
                &self,
                py: pyo3::Python<'_>,
                name: &str,
            ) -> pyo3::PyResult<pyo3::Py<pyo3::PyAny>> {
                $crate::record::attr(py, self.value()?, name, $name)
            }
            fn __dir__(&self) -> pyo3::PyResult<Vec<String>> {
                Ok($crate::record::keys(self.value()?))
            }
            /// The attribute names (the keys of docs/json.md).
            fn keys(&self) -> pyo3::PyResult<Vec<String>> {
                Ok($crate::record::keys(self.value()?))
            }
            /// Plain Python data (dicts and lists, no numpy).
            fn to_dict(&self, py: pyo3::Python<'_>) -> pyo3::PyResult<pyo3::Py<pyo3::PyAny>> {
                $crate::record::to_plain(py, self.value()?)
            }
            fn __repr__(&self) -> pyo3::PyResult<String> {
                Ok($crate::record::repr($name, self.value()?))
            }
        }
    };
}

/// A lazily computed `serde_json::Value` of a typed result.
pub struct Lazy(std::sync::OnceLock<Value>);

impl Lazy {
    /// Empty.
    pub fn new() -> Self {
        Lazy(std::sync::OnceLock::new())
    }
    /// The value of `t`, computed on first use.
    pub fn get<T: Serialize + ?Sized>(&self, t: &T) -> PyResult<&Value> {
        if let Some(v) = self.0.get() {
            return Ok(v);
        }
        let v = value_of(t)?;
        Ok(self.0.get_or_init(|| v))
    }
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Record>()
}
