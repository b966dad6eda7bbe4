//! `ics grasp --with-ics` results, read through
//! [`ics_gripper::GraspReport`] (thesis §4.3–4.4).

use super::{bad, polyhedron_of, typed, GripperInput, InputError, Kind};
use crate::gripper::PinSetting;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::Vector2;
use ics_gripper::{enumerate_grasps, GraspIcs, GraspReport, GripperParams, Pruning};
use serde_json::Value;

/// The grasps of an `ics grasp --with-ics` result, each with its ICS,
/// recomputed from the part and the gripper and matched by bottom face,
/// pin faces and pins. Returns `(index in the file, setting)`; grasps
/// whose δ* is null are skipped.
pub fn grasps(v: &Value) -> Result<GripperInput<Vec<(usize, PinSetting)>>, InputError> {
    // `delta_star` is an optional field of an optional (flattened) summary:
    // only the raw keys tell "not run with --with-ics" from "no region".
    let first = v
        .get("grasps")
        .and_then(Value::as_array)
        .and_then(|g| g.first());
    if first.is_some_and(|g| g.get("delta_star").is_none()) {
        return bad("grasps have no \"delta_star\": run `ics grasp` with --with-ics");
    }
    let r: GraspReport = typed(v, Kind::Grasp)?;
    let part = polyhedron_of(&r.part)?;
    let params = r.gripper;
    params
        .validate()
        .map_err(|e| InputError(format!("gripper: {e}")))?;
    let Some(list) = r.grasps else {
        return bad("the result lists no grasps (made with --count-only?)");
    };
    let set = enumerate_grasps(&part, &params, Pruning::Full, &|_| {})
        .map_err(|e| InputError(format!("recomputing the grasps: {e}")))?;
    let scale = part.diameter();
    let mut out = Vec::new();
    for (i, e) in list.iter().enumerate() {
        let ctx = format!("grasps[{i}]");
        let Some(ds) = e.ics.and_then(|s| s.delta_star) else {
            continue;
        };
        let g = &e.grasp;
        let Some(found) = set.grasps.iter().find(|h| {
            h.bottom_face == g.bottom_face && h.pin_faces == g.pin_faces && h.pins == g.pins
        }) else {
            return bad(format!(
                "{ctx}: no immobilizing grasp of this part on this gripper has bottom face {}, pin faces {:?} and pins {:?}",
                g.bottom_face, g.pin_faces, g.pins
            ));
        };
        let ics = GraspIcs::new(&part, found, &params)
            .ok_or_else(|| InputError(format!("{ctx}: its ICS region cannot be computed")))?;
        if !ds.is_finite() || (ds - ics.delta_star).abs() > 1e-6 * scale.max(1.0) {
            return bad(format!(
                "{ctx}: delta_star {ds} differs from the recomputed {}",
                ics.delta_star
            ));
        }
        out.push((
            i,
            PinSetting {
                bottom_face: found.bottom_face,
                pins: found.pins,
                ics,
                shift: Vector2::zeros(),
                lift: 0,
                planned: found.pose,
                offsets: None,
                caged_at: None,
                shafts: false,
            },
        ));
    }
    if out.is_empty() {
        return bad("the result has no grasp with an ICS region (delta_star)");
    }
    Ok((part, params, out))
}

/// The settings of grasps computed in-process (tests, demo, bench): each
/// grasp with its ICS, `(index, setting)`.
pub fn grasp_settings(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    grasps: &[ics_gripper::Grasp],
) -> Vec<(usize, PinSetting)> {
    grasps
        .iter()
        .enumerate()
        .filter_map(|(i, g)| {
            let ics = GraspIcs::new(part, g, params)?;
            Some((
                i,
                PinSetting {
                    bottom_face: g.bottom_face,
                    pins: g.pins,
                    ics,
                    shift: Vector2::zeros(),
                    lift: 0,
                    planned: g.pose,
                    offsets: None,
                    caged_at: None,
                    shafts: false,
                },
            ))
        })
        .collect()
}
