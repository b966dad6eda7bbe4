//! `ics manipulate` plans on other models than the thesis's discrete one
//! (issue 14): ICSU plans with continuous heights and caged steps (§4.5),
//! and discrete plans on exact regions. The result is read with its typed
//! report ([`ics_gripper::ManipulationReport`]); the planner is rebuilt from
//! the file's part, gripper and model, and every step is recomputed from
//! its node and pins and checked against the file: the pins must sit on
//! the node's holes, `close_to` and `pose_after` must be the recomputed
//! closing and pose, and `open_to` must not exceed the recomputed
//! (certified, reserved) opening. The physics then replays it with the
//! pins' shafts when the regions are exact ([`PinSetting::shafts`]).

use super::{bad, polyhedron_of, GripperInput, InputError};
use crate::gripper::{FaceReader, PinSetting};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Point2, Pose3, Real, Vector2};
use ics_gripper::{
    ExactModel, GraspIcs, GripperParams, IcsModel, IcsuGraph, ManipulationReport, PlanStep,
    Planning, PlanningGraph, StepKind,
};

/// The settings of a plan of `r` (any model but the thesis's discrete).
pub fn planned(r: &ManipulationReport) -> Result<GripperInput<Vec<PinSetting>>, InputError> {
    let part = polyhedron_of(&r.part)?;
    let params = r.gripper;
    params
        .validate()
        .map_err(|e| InputError(format!("gripper: {e}")))?;
    r.model
        .validate()
        .map_err(|e| InputError(format!("model: {e}")))?;
    if r.steps.is_empty() {
        return bad("the plan is empty");
    }
    let pl = Planning::build(&part, &params, &r.model, &|_| {})
        .map_err(|e| InputError(format!("rebuilding the planner: {e}")))?;
    let shafts = r.model.ics == IcsModel::Exact;
    let exact = match (&pl.graph, shafts) {
        (PlanningGraph::Icsu(_), true) => ExactModel::new(&part, &params),
        _ => None,
    };
    let scale = part.diameter().max(1.0);
    let mut out = Vec::with_capacity(r.steps.len());
    for (k, st) in r.steps.iter().enumerate() {
        let ctx = format!("steps[{k}]");
        if st.node >= pl.node_count() {
            return bad(format!(
                "{ctx}: node {} does not exist ({} nodes)",
                st.node,
                pl.node_count()
            ));
        }
        let s = match &pl.graph {
            PlanningGraph::Discrete(g) => {
                let mut s = super::manipulate::graph_plan(&part, g, &[st.node])
                    .pop()
                    .expect("one node");
                let pins = g.pins(st.node).map(|p| (p[0], p[1], p[2] as Real));
                if pins != st.pins || st.kind != StepKind::Immobilize {
                    return bad(format!("{ctx}: the pins are not those of node {}", st.node));
                }
                s.shafts = shafts;
                s
            }
            PlanningGraph::Icsu(g) => icsu_setting(&part, &params, g, exact.as_ref(), st, &ctx)?,
        };
        let tol = 1e-6 * scale;
        let (d0, ds) = (s.delta0(&params), s.delta_star(&params));
        let close = s.caged_at.unwrap_or(d0);
        if (st.close_to - close).abs() > tol || st.open_to > ds + tol || st.open_to < close - tol {
            return bad(format!(
                "{ctx}: close_to/open_to differ from the values recomputed from the part and the pins (close_to {} for {close}, open_to {} for at most {ds})",
                st.close_to, st.open_to
            ));
        }
        let fp = &st.pose_after.part_pose;
        if st.kind == StepKind::Immobilize
            && ((fp.translation - s.planned.translation).norm() > tol
                || (fp.rotation - s.planned.rotation).norm() > 1e-6)
        {
            return bad(format!(
                "{ctx}: pose_after differs from the immobilizing pose recomputed from the part and the pins"
            ));
        }
        // The file's opening is the one the plan uses (`ics` is relative
        // to the setting's lift).
        let mut s = s;
        s.ics = s
            .ics
            .with_opening(st.open_to - s.lift as Real * params.height_step);
        if st.kind == StepKind::Cage {
            s.planned = *fp;
        }
        out.push(s);
    }
    Ok((part, params, out))
}

/// One ICSU step: the node's triple (or cage) with the file's continuous
/// heights.
fn icsu_setting(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    g: &IcsuGraph,
    exact: Option<&ExactModel>,
    st: &PlanStep,
    ctx: &str,
) -> Result<PinSetting, InputError> {
    let node = g.nodes[st.node];
    let cage = g.is_cage(st.node);
    if cage != (st.kind == StepKind::Cage) {
        return bad(format!(
            "{ctx}: a {:?} step on a {} node",
            st.kind,
            if cage { "cage" } else { "triple" }
        ));
    }
    let (qi, cells, bottom) = if cage {
        let c = &g.cages[node.triple as usize - g.triples.len()];
        (c.quadruple, c.cells, c.bottom_face)
    } else {
        let t = &g.triples[node.triple as usize];
        (t.quadruple, t.cells, t.bottom_face)
    };
    let cell = [node.cell[0] as i64, node.cell[1] as i64];
    for i in 0..3 {
        let (c, r, h) = st.pins[i];
        if c != cells[i][0] + cell[0] || r != cells[i][1] + cell[1] || !h.is_finite() {
            return bad(format!(
                "{ctx}: pin {i} is not on the holes of node {}",
                st.node
            ));
        }
    }
    let step = params.height_step;
    let offsets = st.pins.map(|p| p.2 * step);
    let pos = cells.map(|c| [c[0] as Real * params.pitch, c[1] as Real * params.pitch]);
    let q = &g.quadruples[qi];
    let ics = GraspIcs::from_pins(q, &pos, &offsets)
        .ok_or_else(|| InputError(format!("{ctx}: its ICS region cannot be computed")))?;
    // The largest opening the planner may use here: the thesis's δ* or the
    // certified exact opening, with the reserve (for a cage, its band).
    // Relative to pin 1, as the planner computes them.
    let lowest = offsets[0];
    let rel = offsets.map(|o| o - lowest);
    let top = if cage {
        let c = &g.cages[node.triple as usize - g.triples.len()];
        c.high + lowest
    } else {
        let thesis = ics.delta_star;
        let certified = match exact {
            Some(m) => {
                let r = GraspIcs::from_pins(q, &pos, &rel).ok_or_else(|| {
                    InputError(format!("{ctx}: its ICS region cannot be computed"))
                })?;
                m.certified_opening(q, &pos, &rel, &r, 4) + lowest
            }
            None => thesis,
        };
        g.reserve(ics.delta0, thesis.max(certified))
    };
    let shift = Vector2::new(cell[0] as Real, cell[1] as Real) * params.pitch;
    let reader = FaceReader::new(part, bottom);
    let v: Point2 = ics.vertices(ics.delta0, ics.theta0)[0];
    let planned: Pose3 = reader.pose(v.x + shift.x, v.y + shift.y, ics.theta0);
    let caged_at = if cage {
        let c = &g.cages[node.triple as usize - g.triples.len()];
        Some(c.low + lowest)
    } else {
        None
    };
    Ok(PinSetting {
        bottom_face: bottom,
        pins: [0, 1, 2].map(|i| [cells[i][0], cells[i][1], 0]),
        ics: ics.with_opening(top),
        shift,
        lift: 0,
        planned,
        offsets: Some(offsets),
        caged_at,
        shafts: g.model == IcsModel::Exact,
    })
}
