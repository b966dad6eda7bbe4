//! `mobility(contacts, normals, radii=None)` (or `mobility(path)`): the
//! mobility of a body under finger contacts (thesis ch. 2, §3.3) as `ics
//! mobility FILE` classifies it, with the typed result
//! `ics_core::mobility::MobilityReport`.

use crate::errors::bad_input;
use crate::part::rows;
use ics_core::mobility::{classify2, classify3, MobilityReport};
use ics_core::Tolerances;
use ics_io::ContactCase;
use pyo3::prelude::*;
use pyo3::types::PyString;
use serde_json::{json, Value};

/// The `file` of a report computed from arrays.
pub const ARRAYS: &str = "<arrays>";

crate::typed_report!(
    PyMobilityReport,
    "MobilityReport",
    MobilityReport,
    "The mobility of a body under contacts (`ics mobility --json`): `file`, `dimension`, `contacts`, \
     `mobility`, and by class `weights`, `curvature`, `immobility_margin`, `stable`, `escape_twist`, \
     `order`, `reason`."
);

/// `radii`: `None` (point fingers), one number, or one per contact.
fn radii_arg(radii: Option<&Bound<'_, PyAny>>, n: usize) -> PyResult<Vec<f64>> {
    let Some(x) = radii else {
        return Ok(vec![0.0; n]);
    };
    let plain = if x.hasattr("tolist")? {
        x.call_method0("tolist")?
    } else {
        x.clone()
    };
    let r: Vec<f64> = if let Ok(v) = plain.extract::<f64>() {
        vec![v; n]
    } else {
        plain
            .extract()
            .map_err(|_| bad_input("radii must be a number or one number per contact"))?
    };
    if r.len() != n {
        return Err(bad_input(format!("{n} contacts but {} radii", r.len())));
    }
    Ok(r)
}

/// The contact case of `ics mobility`'s file format, built from arrays and
/// validated by the same parser (`ics_io::parse_contact_case`).
fn case_from_arrays(
    contacts: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    radii: Option<&Bound<'_, PyAny>>,
) -> PyResult<ContactCase> {
    let p = rows(contacts, "contacts")?;
    let n = rows(normals, "normals")?;
    let dim = p.first().map(|r| r.len()).unwrap_or(3);
    if dim != 2 && dim != 3 {
        return Err(bad_input("contacts must be points [x, y] or [x, y, z]"));
    }
    if p.len() != n.len() {
        return Err(bad_input(format!(
            "{} contacts but {} normals",
            p.len(),
            n.len()
        )));
    }
    let r = radii_arg(radii, p.len())?;
    let cs: Vec<Value> = (0..p.len())
        .map(|i| json!({"point": p[i], "normal": n[i], "radius": r[i]}))
        .collect();
    let doc = json!({"dimension": dim, "contacts": cs});
    ics_io::contact_case_from_value(&doc, ARRAYS).map_err(bad_input)
}

/// Classify the mobility of a rigid body touched at `contacts` (N×2 or
/// N×3 points on its surface) with the body's inward `normals` there (not
/// necessarily unit), by fingers of the given `radii` (0: point fingers);
/// or, given only a path, the contact file `ics mobility FILE` reads.
#[pyfunction]
#[pyo3(signature = (contacts, normals = None, radii = None))]
fn mobility(
    py: Python<'_>,
    contacts: &Bound<'_, PyAny>,
    normals: Option<&Bound<'_, PyAny>>,
    radii: Option<&Bound<'_, PyAny>>,
) -> PyResult<PyMobilityReport> {
    let is_path = contacts.is_instance_of::<PyString>() || contacts.hasattr("__fspath__")?;
    let (file, case) = match (is_path, normals) {
        (true, None) => {
            if radii.is_some() {
                return Err(bad_input(
                    "radii: given with a contact file (the file has them)",
                ));
            }
            let path = std::path::PathBuf::from(contacts.str()?.to_string());
            let case = ics_io::load_contact_case(&path).map_err(bad_input)?;
            (path.display().to_string(), case)
        }
        (true, Some(_)) => {
            return Err(bad_input(
                "contacts: a file path, or an array of points with normals",
            ))
        }
        (false, None) => {
            return Err(bad_input("normals: needed with an array of contacts"));
        }
        (false, Some(n)) => (ARRAYS.to_string(), case_from_arrays(contacts, n, radii)?),
    };
    let tol = Tolerances::default();
    let report = py.detach(|| match &case {
        ContactCase::Planar(c) => MobilityReport::planar(&file, c, &classify2(c, &tol)),
        ContactCase::Spatial(c) => MobilityReport::spatial(&file, c, &classify3(c, &tol)),
    });
    Ok(PyMobilityReport::new("mobility", report))
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyMobilityReport>()?;
    m.add_function(wrap_pyfunction!(mobility, m)?)
}
