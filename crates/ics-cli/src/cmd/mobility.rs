//! `ics mobility`: classify a body's mobility under finger contacts
//! (thesis ch. 2, §3.3) from a contact file.

use crate::bad_input;
use crate::json::{m3, num};
use clap::Args;
use ics_core::math::{Point2, Point3, Real, Vector2, Vector3};
use ics_core::mobility::{
    classify2, classify3, stability2, stability3, DiscContact, Mobility2, Mobility3, SphereContact,
};
use ics_core::Tolerances;
use serde_json::{json, Value};

/// Arguments of `ics mobility`.
#[derive(Args, Debug)]
pub struct MobilityArgs {
    /// A contact file: {"dimension": 2|3, "contacts": [{"point": [..], "normal": [..], "radius": r}, ...]};
    /// normals are the body's inward normals (see data/cases/ch2/)
    pub file: String,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
}

fn vec_of(v: &Value, n: usize, file: &str, what: &str) -> anyhow::Result<Vec<Real>> {
    let Some(a) = v.as_array() else {
        bad_input!("{file}: {what} must be an array of {n} numbers")
    };
    if a.len() != n {
        bad_input!("{file}: {what} must have {n} components, found {}", a.len());
    }
    a.iter()
        .map(|x| match x.as_f64() {
            Some(f) if f.is_finite() => Ok(f),
            _ => Err(anyhow::Error::new(crate::error::InputError(format!(
                "{file}: {what}: '{x}' is not a finite number"
            )))),
        })
        .collect()
}

pub fn run(a: MobilityArgs) -> anyhow::Result<()> {
    let file = a.file.as_str();
    let text = match std::fs::read_to_string(file) {
        Ok(t) => t,
        Err(e) => bad_input!("{file}: cannot read the file: {e}"),
    };
    if text.trim().is_empty() {
        bad_input!("{file}: the file is empty");
    }
    let v: Value = match serde_json::from_str(&text) {
        Ok(v) => v,
        Err(e) => bad_input!("{file}: invalid JSON: {e}"),
    };
    let dim = v["dimension"].as_u64().unwrap_or(3);
    if dim != 2 && dim != 3 {
        bad_input!("{file}: \"dimension\" must be 2 or 3");
    }
    let Some(cs) = v["contacts"].as_array() else {
        bad_input!("{file}: missing \"contacts\" array")
    };
    if cs.len() < 2 {
        bad_input!("{file}: at least two contacts are needed");
    }
    let tol = Tolerances::default();
    let mut out = json!({"file": file, "dimension": dim, "contacts": cs.len()});
    let d = dim as usize;
    let mut pts = Vec::new();
    for (i, c) in cs.iter().enumerate() {
        let p = vec_of(&c["point"], d, file, &format!("contact {i} point"))?;
        let n = vec_of(&c["normal"], d, file, &format!("contact {i} normal"))?;
        let r = c["radius"].as_f64().unwrap_or(0.0);
        if !(r.is_finite() && r >= 0.0) {
            bad_input!("{file}: contact {i} radius must be a non-negative number");
        }
        let nn: Real = n.iter().map(|x| x * x).sum::<Real>().sqrt();
        if nn < 1e-12 {
            bad_input!("{file}: contact {i} normal is zero");
        }
        pts.push((p, n.iter().map(|x| x / nn).collect::<Vec<_>>(), r));
    }
    let (label, detail) = if dim == 2 {
        let c: Vec<DiscContact> = pts
            .iter()
            .map(|(p, n, r)| DiscContact {
                point: Point2::new(p[0], p[1]),
                normal: Vector2::new(n[0], n[1]),
                radius: *r,
            })
            .collect();
        match classify2(&c, &tol) {
            Mobility2::FormClosure { weights } => (
                "FormClosure",
                json!({"weights": weights.iter().map(|w| num(*w)).collect::<Vec<_>>()}),
            ),
            Mobility2::SecondOrderImmobile { weights, margin } => {
                let st = stability2(&c, &weights, 1e-12);
                (
                    "SecondOrderImmobile",
                    json!({
                        "weights": weights.iter().map(|w| num(*w)).collect::<Vec<_>>(),
                        "margin": num(margin),
                        "stable": st.is_stable(),
                    }),
                )
            }
            Mobility2::Mobile {
                escape_twist,
                order,
            } => (
                "Mobile",
                json!({
                    "escape_twist": escape_twist.0.iter().map(|x| num(*x)).collect::<Vec<_>>(),
                    "order": format!("{order:?}"),
                }),
            ),
            Mobility2::Indeterminate { reason } => ("Indeterminate", json!({"reason": reason})),
        }
    } else {
        let c: Vec<SphereContact> = pts
            .iter()
            .map(|(p, n, r)| SphereContact {
                point: Point3::new(p[0], p[1], p[2]),
                normal: Vector3::new(n[0], n[1], n[2]),
                radius: *r,
            })
            .collect();
        match classify3(&c, &tol) {
            Mobility3::FormClosure { weights } => (
                "FormClosure",
                json!({"weights": weights.iter().map(|w| num(*w)).collect::<Vec<_>>()}),
            ),
            Mobility3::SecondOrderImmobile {
                weights,
                curvature,
                margin,
            } => {
                let st = stability3(&c, &weights, 1e-12);
                (
                    "SecondOrderImmobile",
                    json!({
                        "weights": weights.iter().map(|w| num(*w)).collect::<Vec<_>>(),
                        "curvature": m3(&curvature),
                        "margin": num(margin),
                        "stable": st.is_stable(),
                    }),
                )
            }
            Mobility3::Mobile {
                escape_twist,
                order,
            } => (
                "Mobile",
                json!({
                    "escape_twist": escape_twist.0.iter().map(|x| num(*x)).collect::<Vec<_>>(),
                    "order": format!("{order:?}"),
                }),
            ),
            Mobility3::Indeterminate { reason } => ("Indeterminate", json!({"reason": reason})),
        }
    };
    out["mobility"] = json!(label);
    if let (Some(o), Some(d)) = (out.as_object_mut(), detail.as_object()) {
        for (k, v) in d {
            o.insert(k.clone(), v.clone());
        }
    }
    if a.json {
        crate::json::print(&out);
    } else {
        println!("{file}: {label}");
        for (k, v) in out.as_object().expect("object") {
            if !matches!(k.as_str(), "file" | "mobility") {
                println!("  {k}: {v}");
            }
        }
    }
    Ok(())
}
