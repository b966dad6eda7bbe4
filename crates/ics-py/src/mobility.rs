//! `mobility(contacts, normals, radii=None)`: the mobility of a body under
//! finger contacts (thesis ch. 2, §3.3), by `ics_core::mobility`.

use crate::errors::bad_input;
use crate::part::points;
use crate::record::{to_py, value_of};
use ics_core::math::{Point2, Point3, Real, Vector2, Vector3};
use ics_core::mobility::{
    classify2, classify3, stability2, stability3, DiscContact, Mobility2, Mobility3, SphereContact,
};
use ics_core::Tolerances;
use pyo3::prelude::*;
use serde_json::{json, Value};

/// The stability tolerance the CLI uses.
const STABILITY_TOL: Real = 1e-12;

/// `{"mobility": variant, ...its fields}` from an externally tagged enum.
fn flatten(v: Value) -> Value {
    match v {
        Value::Object(m) if m.len() == 1 => {
            let (k, inner) = m.into_iter().next().expect("one key");
            let mut out = serde_json::Map::new();
            out.insert("mobility".into(), Value::String(k));
            if let Value::Object(f) = inner {
                out.extend(f);
            }
            Value::Object(out)
        }
        Value::String(k) => json!({ "mobility": k }),
        other => other,
    }
}

/// Classify the mobility of a rigid body touched at `contacts` (N×2 or
/// N×3 points on its surface) with the body's inward `normals` there (not
/// necessarily unit), by fingers of the given `radii` (0: point fingers).
/// Returns a record: `dimension`, `contacts`, `mobility` (`FormClosure`,
/// `SecondOrderImmobile`, `Mobile` or `Indeterminate`) and the variant's
/// fields (`weights`, `margin`, `curvature`, `stable`, `escape_twist`,
/// `order`, `reason`).
#[pyfunction]
#[pyo3(signature = (contacts, normals, radii = None))]
fn mobility(
    py: Python<'_>,
    contacts: &Bound<'_, PyAny>,
    normals: &Bound<'_, PyAny>,
    radii: Option<&Bound<'_, PyAny>>,
) -> PyResult<Py<PyAny>> {
    let dim = crate::part::rows(contacts, "contacts")?
        .first()
        .map(|r| r.len())
        .unwrap_or(3);
    if dim != 2 && dim != 3 {
        return Err(bad_input("contacts must be points [x, y] or [x, y, z]"));
    }
    let p = points(contacts, dim, "contacts")?;
    let n = points(normals, dim, "normals")?;
    if p.len() != n.len() {
        return Err(bad_input(format!(
            "{} contacts but {} normals",
            p.len(),
            n.len()
        )));
    }
    if p.len() < 2 {
        return Err(bad_input("at least two contacts are needed"));
    }
    let r: Vec<f64> = match radii {
        None => vec![0.0; p.len()],
        Some(x) => {
            let plain = if x.hasattr("tolist")? {
                x.call_method0("tolist")?
            } else {
                x.clone()
            };
            if let Ok(v) = plain.extract::<f64>() {
                vec![v; p.len()]
            } else {
                plain
                    .extract()
                    .map_err(|_| bad_input("radii must be a number or one number per contact"))?
            }
        }
    };
    if r.len() != p.len() {
        return Err(bad_input(format!(
            "{} contacts but {} radii",
            p.len(),
            r.len()
        )));
    }
    for (i, x) in p.iter().chain(n.iter()).flatten().enumerate() {
        if !x.is_finite() {
            return Err(bad_input(format!(
                "{} {}: not a finite number",
                if i < p.len() * dim {
                    "contacts"
                } else {
                    "normals"
                },
                (i % (p.len() * dim)) / dim
            )));
        }
    }
    let mut unit = Vec::with_capacity(n.len());
    for (i, v) in n.iter().enumerate() {
        let nn: Real = v.iter().map(|x| x * x).sum::<Real>().sqrt();
        if nn < 1e-12 {
            return Err(bad_input(format!("contact {i} normal is zero")));
        }
        unit.push(v.iter().map(|x| x / nn).collect::<Vec<_>>());
        if !(r[i].is_finite() && r[i] >= 0.0) {
            return Err(bad_input(format!(
                "contact {i} radius must be a non-negative number"
            )));
        }
    }
    let tol = Tolerances::default();
    let mut v = if dim == 2 {
        let c: Vec<DiscContact> = (0..p.len())
            .map(|i| DiscContact {
                point: Point2::new(p[i][0], p[i][1]),
                normal: Vector2::new(unit[i][0], unit[i][1]),
                radius: r[i],
            })
            .collect();
        let m = py.detach(|| classify2(&c, &tol));
        let stable = match &m {
            Mobility2::SecondOrderImmobile { weights, .. } => {
                Some(stability2(&c, weights, STABILITY_TOL).is_stable())
            }
            _ => None,
        };
        let mut v = flatten(value_of(&m)?);
        if let Mobility2::Mobile { escape_twist, .. } = &m {
            v["escape_twist"] = json!(escape_twist.0.iter().collect::<Vec<_>>());
        }
        if let Some(s) = stable {
            v["stable"] = json!(s);
        }
        v
    } else {
        let c: Vec<SphereContact> = (0..p.len())
            .map(|i| SphereContact {
                point: Point3::new(p[i][0], p[i][1], p[i][2]),
                normal: Vector3::new(unit[i][0], unit[i][1], unit[i][2]),
                radius: r[i],
            })
            .collect();
        let m = py.detach(|| classify3(&c, &tol));
        let mut v = flatten(value_of(&m)?);
        match &m {
            Mobility3::SecondOrderImmobile {
                weights, curvature, ..
            } => {
                let rows: Vec<Vec<f64>> = (0..3)
                    .map(|i| (0..3).map(|j| curvature[(i, j)]).collect())
                    .collect();
                v["curvature"] = json!(rows);
                v["stable"] = json!(stability3(&c, weights, STABILITY_TOL).is_stable());
            }
            Mobility3::Mobile { escape_twist, .. } => {
                v["escape_twist"] = json!(escape_twist.0.iter().collect::<Vec<_>>());
            }
            _ => {}
        }
        v
    };
    if let Some(m) = v.as_object_mut() {
        let mut head = serde_json::Map::new();
        head.insert("dimension".into(), json!(dim));
        head.insert("contacts".into(), json!(p.len()));
        head.extend(std::mem::take(m));
        *m = head;
    }
    to_py(py, &v)
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(mobility, m)?)
}
