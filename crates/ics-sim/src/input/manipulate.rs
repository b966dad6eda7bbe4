//! `ics manipulate` results (thesis §4.4.3). `ics manipulate` has no
//! typed report on main yet, so this file is the only one that reads its
//! JSON by hand; the part and the gripper are read through the typed
//! `PartReport` and `GripperParams`.

use super::{bad, polyhedron_of, GripperInput, InputError};
use crate::gripper::{FaceReader, PinSetting};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Matrix3, Pose3, Real, Vector2, Vector3};
use ics_core::report::PartReport;
use ics_gripper::{enumerate_grasps, GraspIcs, GripperParams, Pruning};
use serde::Deserialize;
use serde_json::Value;

/// The typed head of a manipulate result: its part and gripper.
#[derive(Deserialize)]
struct Head {
    part: PartReport,
    gripper: GripperParams,
}

fn get<'a>(v: &'a Value, k: &str, ctx: &str) -> Result<&'a Value, InputError> {
    v.get(k)
        .ok_or_else(|| InputError(format!("{ctx}: missing \"{k}\"")))
}
fn real(v: &Value, ctx: &str) -> Result<Real, InputError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => bad(format!("{ctx}: expected a finite number, got {v}")),
    }
}
fn field(v: &Value, k: &str, ctx: &str) -> Result<Real, InputError> {
    real(get(v, k, ctx)?, &format!("{ctx}.{k}"))
}
fn uint(v: &Value, k: &str, ctx: &str) -> Result<usize, InputError> {
    get(v, k, ctx)?
        .as_u64()
        .map(|x| x as usize)
        .ok_or_else(|| InputError(format!("{ctx}.{k}: expected a non-negative integer")))
}
fn array<'a>(v: &'a Value, ctx: &str) -> Result<&'a Vec<Value>, InputError> {
    v.as_array()
        .ok_or_else(|| InputError(format!("{ctx}: expected an array")))
}
fn reals<const N: usize>(v: &Value, ctx: &str) -> Result<[Real; N], InputError> {
    let a = array(v, ctx)?;
    if a.len() != N {
        return bad(format!("{ctx}: expected {N} numbers, got {}", a.len()));
    }
    let mut out = [0.0; N];
    for (k, x) in a.iter().enumerate() {
        out[k] = real(x, ctx)?;
    }
    Ok(out)
}
fn pins(v: &Value, ctx: &str) -> Result<[[i64; 3]; 3], InputError> {
    let a = array(v, ctx)?;
    if a.len() != 3 {
        return bad(format!("{ctx}: expected three pins"));
    }
    let mut out = [[0i64; 3]; 3];
    for (i, p) in a.iter().enumerate() {
        let b = array(p, ctx)?;
        if b.len() != 3 {
            return bad(format!("{ctx}: a pin is [column, row, height]"));
        }
        for (k, x) in b.iter().enumerate() {
            // Integers, possibly written as integral reals (heights are
            // reals in `ics manipulate` since issue 14).
            out[i][k] = x
                .as_i64()
                .or_else(|| x.as_f64().filter(|f| f.fract() == 0.0).map(|f| f as i64))
                .ok_or_else(|| {
                    InputError(format!(
                        "{ctx}: pin entries are integers (discrete heights)"
                    ))
                })?;
        }
    }
    Ok(out)
}

fn pose3(v: &Value, ctx: &str) -> Result<Pose3, InputError> {
    let rows = array(get(v, "rotation", ctx)?, ctx)?;
    if rows.len() != 3 {
        return bad(format!("{ctx}.rotation: expected three rows"));
    }
    let mut m = Matrix3::zeros();
    for (i, r) in rows.iter().enumerate() {
        let [a, b, c] = reals::<3>(r, ctx)?;
        m[(i, 0)] = a;
        m[(i, 1)] = b;
        m[(i, 2)] = c;
    }
    let [x, y, z] = reals::<3>(get(v, "translation", ctx)?, ctx)?;
    Ok(Pose3::new(m, Vector3::new(x, y, z)))
}

/// The plan of an `ics manipulate` result: one setting per entry, the
/// first being the start node.
pub fn in_hand_plan(v: &Value) -> Result<GripperInput<Vec<PinSetting>>, InputError> {
    let h = Head::deserialize(v).map_err(|e| {
        InputError(format!(
            "not the JSON of `ics manipulate` as documented in docs/json.md: {e}"
        ))
    })?;
    let part = polyhedron_of(&h.part)?;
    let params = h.gripper;
    params
        .validate()
        .map_err(|e| InputError(format!("gripper: {e}")))?;
    // Since issue 14 the plan is `steps` and `model` names the planner; the
    // replay here is of discrete plans on the thesis's regions.
    let margin = match v.get("model") {
        Some(m) if !m.is_null() => {
            let planner = m.get("planner").and_then(Value::as_str).unwrap_or("");
            let ics = m.get("ics").and_then(Value::as_str).unwrap_or("");
            if planner != "discrete" || ics != "thesis" {
                let r = ics_gripper::ManipulationReport::deserialize(v).map_err(|e| {
                    InputError(format!(
                        "not the JSON of `ics manipulate` as documented in docs/json.md: {e}"
                    ))
                })?;
                return super::planned::planned(&r);
            }
            field(m, "margin", "model")?
        }
        _ => 0.0,
    };
    let plan = match v.get("steps").filter(|s| s.is_array()) {
        Some(s) => s,
        None => get(v, "plan", "result")?,
    };
    if plan.is_null() {
        return bad("the result has no plan (the goal was unreachable)");
    }
    let plan = array(plan, "steps")?;
    let set = enumerate_grasps(&part, &params, Pruning::Full, &|_| {})
        .map_err(|e| InputError(format!("recomputing the grasps: {e}")))?;
    let scale = part.diameter().max(1.0);
    let mut out = Vec::new();
    for (k, e) in plan.iter().enumerate() {
        let ctx = format!("steps[{k}]");
        let abs = pins(get(e, "pins", &ctx)?, &ctx)?;
        let after = get(e, "pose_after", &ctx)?;
        let bottom = uint(after, "bottom_face", &ctx)?;
        let (theta, part_pose) = match after.get("part_pose") {
            Some(pp) => (field(get(after, "pose", &ctx)?, "theta", &ctx)?, pp),
            None => (field(after, "theta", &ctx)?, after),
        };
        let rel = abs.map(|p| [p[0] - abs[0][0], p[1] - abs[0][1], p[2] - abs[0][2]]);
        let found = set.grasps.iter().find(|g| {
            g.bottom_face == bottom
                && g.pins == rel
                && ics_core::math::wrap_angle(g.theta - theta).abs() < 1e-6
        });
        let Some(g) = found else {
            return bad(format!(
                "{ctx}: no immobilizing grasp of this part has bottom face {bottom}, pins {rel:?} (relative to pin 1) and θ = {theta}"
            ));
        };
        let ics = GraspIcs::new(&part, g, &params)
            .ok_or_else(|| InputError(format!("{ctx}: its ICS region cannot be computed")))?;
        let shift = Vector2::new(abs[0][0] as Real, abs[0][1] as Real) * params.pitch;
        let reader = FaceReader::new(&part, bottom);
        let planned = reader.pose(g.object_xy[0] + shift.x, g.object_xy[1] + shift.y, g.theta);
        let s = PinSetting {
            bottom_face: bottom,
            pins: g.pins,
            ics,
            shift,
            lift: abs[0][2],
            planned,
            offsets: None,
            caged_at: None,
            shafts: false,
        };
        let file_pose = pose3(part_pose, &ctx)?;
        let close = field(e, "close_to", &ctx)?;
        let open = field(e, "open_to", &ctx)?;
        let tol = 1e-6 * scale;
        let (d0, ds) = (s.delta0(&params), s.delta_star(&params));
        if (close - d0).abs() > tol
            || (open - (d0 + (1.0 - margin) * (ds - d0))).abs() > tol
            || (file_pose.translation - planned.translation).norm() > tol
            || (file_pose.rotation - planned.rotation).norm() > 1e-6
        {
            return bad(format!(
                "{ctx}: close_to/open_to/pose_after differ from the values recomputed from the part and the pins"
            ));
        }
        out.push(s);
    }
    if out.is_empty() {
        return bad("the plan is empty");
    }
    Ok((part, params, out))
}

/// The settings of a capture-graph path computed in-process.
pub fn graph_plan(
    part: &ConvexPolyhedron,
    g: &ics_gripper::CaptureGraph,
    path: &[usize],
) -> Vec<PinSetting> {
    path.iter()
        .map(|&n| {
            let nd = g.nodes[n];
            let gr = &g.grasps[nd.grasp as usize];
            let shift = Vector2::new(nd.cell[0] as Real, nd.cell[1] as Real) * g.params.pitch;
            let c = g.config(n);
            let (cx, cy, ct) = (c.x(), c.y(), c.theta());
            PinSetting {
                bottom_face: gr.bottom_face,
                pins: gr.pins,
                ics: g.ics[nd.grasp as usize].clone(),
                shift,
                lift: nd.lift as i64,
                planned: FaceReader::new(part, gr.bottom_face).pose(cx, cy, ct),
                offsets: None,
                caged_at: None,
                shafts: false,
            }
        })
        .collect()
}
