//! Every move of every plan in these tests replayed from the part's real
//! geometry (issue 14): from the previous pose, with the new pins lowered
//! at the step's opening, the part penetrates no pin (tip or shaft) and its
//! free component is bounded (a loose flood fill); after closing, the part
//! at the step's pose touches all three pins (immobilized) without
//! penetrating them. Caged moves are bounded at both of their openings.

mod common;

use common::{pins_at, Scene};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::Real;
use ics_core::shapes;
use ics_gripper::{
    GripperParams, IcsModel, ManipulationOptions, PlanStep, Planner, Planning, PlanningGraph,
    Request, StepKind,
};
use std::f64::consts::PI;

/// A loose flood fill from `pose` with these pins: `true` when the free
/// component is confirmed bounded. The box and the θ-window scale with the
/// step's span `open − close` (the region's size), refined twice; reaching
/// their boundary counts as not confirmed.
fn bounded(
    part: &ConvexPolyhedron,
    st: &PlanStep,
    pose: ics_core::math::Pose3,
    opening: Real,
    span: Real,
    p: &GripperParams,
) -> bool {
    let pins = pins_at(&st.pins, opening, p.pitch, p.height_step);
    let s = Scene::new(part, pose, pins, p.pin_radius);
    let half = (5.0 * span).clamp(0.05, 1.6);
    let window = (4.0 * span.sqrt()).clamp(0.1, PI);
    for (h, w, n, nt) in [
        (half, window, 60usize, 120usize),
        (half, window, 160, 400),
        (1.6, PI, 300, 1600),
    ] {
        let r = s.escapes([0.0, 0.0, 0.0], h, (-w, w), n, nt, false, 30_000_000);
        if r == Some(false) {
            return true;
        }
    }
    false
}

fn replay(part: &ConvexPolyhedron, p: &GripperParams, steps: &[PlanStep]) -> usize {
    let mut moves = 0;
    for k in 1..steps.len() {
        let (prev, st) = (&steps[k - 1], &steps[k]);
        let pose = prev.pose_after.part_pose;
        // No penetration with the new pins at the opening.
        let s = Scene::new(
            part,
            pose,
            pins_at(&st.pins, st.open_to, p.pitch, p.height_step),
            p.pin_radius,
        );
        let c = s.clearance(0.0, 0.0, 0.0);
        assert!(c >= -1e-7, "move {k}: a new pin penetrates the part by {c}");
        let span = (st.open_to - st.close_to).max(1e-3);
        assert!(
            bounded(part, st, pose, st.open_to, span, p),
            "move {k}: the free component is not confirmed bounded at {}: {prev:?} -> {st:?}",
            st.open_to
        );
        match st.kind {
            StepKind::Immobilize => {
                // After closing: three contacts, no penetration.
                let s = Scene::new(
                    part,
                    st.pose_after.part_pose,
                    pins_at(&st.pins, st.close_to, p.pitch, p.height_step),
                    p.pin_radius,
                );
                let placed = part.placed(&st.pose_after.part_pose);
                for pin in &s.pins {
                    let c = common::pin_clearance(&placed, pin, p.pin_radius, s.z_top);
                    assert!(
                        c.abs() < 1e-6,
                        "move {k}: after closing a pin is at clearance {c}"
                    );
                }
                // The plate under the part, the tips above it.
                assert!(placed.vertices().iter().all(|v| v.z >= -1e-9));
                assert!(s.pins.iter().all(|q| q.tip.z >= p.pin_radius - 1e-9));
            }
            StepKind::Cage => {
                // Still caged when squeezed (from the region's centre).
                assert!(
                    bounded(part, st, st.pose_after.part_pose, st.close_to, span, p),
                    "move {k}: squeezed cage not bounded"
                );
            }
        }
        moves += 1;
    }
    moves
}

fn plan_between(pl: &Planning, part: &ConvexPolyhedron, a: Request, b: Request) -> Vec<PlanStep> {
    let from = pl.resolve(&a, part).expect("valid start");
    let to = pl.resolve(&b, part).expect("valid goal");
    pl.plan(&from, &to).expect("a plan")
}

#[test]
fn icsu_plans_replayed() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    let pl = Planning::build(&part, &p, &ManipulationOptions::default(), &|_| {}).unwrap();
    let pose = |x, y, theta| Request::Pose {
        x,
        y,
        theta,
        bottom_face: Some(1),
    };
    let steps = plan_between(&pl, &part, pose(1.5, 1.5, 0.0), pose(1.5, 1.5, 2.0));
    assert!(steps.len() >= 3);
    let n = replay(&part, &p, &steps);
    eprintln!("ICSU tetrahedron: {n} moves replayed");
}

#[test]
fn discrete_plans_replayed() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    for ics in IcsModel::ALL {
        let o = ManipulationOptions {
            planner: Planner::Discrete,
            ics,
            ..Default::default()
        };
        let pl = Planning::build(&part, &p, &o, &|_| {}).unwrap();
        // A long plan: the farthest node from a start with moves.
        let start = (0..pl.node_count())
            .step_by(53)
            .max_by_key(|&s| {
                pl.digraph
                    .distances(s)
                    .iter()
                    .filter(|&&d| d != u32::MAX)
                    .count()
            })
            .unwrap();
        let d = pl.digraph.distances(start);
        let goal = (0..d.len())
            .filter(|&v| d[v] != u32::MAX)
            .max_by_key(|&v| d[v].min(6))
            .unwrap();
        let (a, b) = (
            pl.endpoint_of(start).unwrap(),
            pl.endpoint_of(goal).unwrap(),
        );
        let steps = pl.plan(&a, &b).expect("reachable");
        assert!(steps.len() >= 3, "{ics}: {} steps", steps.len());
        let n = replay(&part, &p, &steps);
        eprintln!("discrete {ics}: {n} moves replayed");
    }
}

#[test]
fn irregular_part_and_caged_moves_replayed() {
    let p = GripperParams::default();
    // A plan on the irregular tetrahedron.
    let part = common_parts::irregular_tetrahedron();
    let pl = Planning::build(&part, &p, &ManipulationOptions::default(), &|_| {}).unwrap();
    let start = (0..pl.node_count())
        .filter(|&v| pl.is_configuration(v))
        .max_by_key(|&s| {
            pl.digraph
                .distances(s)
                .iter()
                .filter(|&&d| d != u32::MAX)
                .count()
        })
        .unwrap();
    let d = pl.digraph.distances(start);
    let goal = (0..d.len())
        .filter(|&v| d[v] != u32::MAX && pl.is_configuration(v))
        .max_by_key(|&v| d[v].min(3))
        .unwrap();
    let steps = pl
        .plan(
            &pl.endpoint_of(start).unwrap(),
            &pl.endpoint_of(goal).unwrap(),
        )
        .unwrap();
    let n = replay(&part, &p, &steps);
    eprintln!("ICSU irregular tetrahedron: {n} moves replayed");
    // Caged moves on the decahedron: a path forced through a cage.
    let part = shapes::builtin_decahedron();
    let pl = Planning::build(&part, &p, &ManipulationOptions::default(), &|_| {}).unwrap();
    let mut done = 0;
    'outer: for a in 0..pl.node_count() {
        if !pl.is_configuration(a) {
            continue;
        }
        for &c in pl.digraph.successors(a) {
            let c = c as usize;
            if pl.is_configuration(c) {
                continue;
            }
            if let Some(&b) = pl.digraph.successors(c).first() {
                let (ea, eb) = (
                    pl.endpoint_of(a).unwrap(),
                    pl.endpoint_of(b as usize).unwrap(),
                );
                let steps = pl
                    .expand(&[a, c, b as usize], &ea, &eb)
                    .expect("caged move expands");
                assert!(steps.iter().any(|s| s.kind == StepKind::Cage));
                done += replay(&part, &p, &steps);
                if done >= 6 {
                    break 'outer;
                }
                continue 'outer;
            }
        }
    }
    assert!(done > 0, "no caged move found");
    eprintln!("caged moves: {done} moves replayed");
}

/// Switches found only thanks to the densified height samples (issue 14,
/// round 4): the capture uses one of the grid samples added to a triple
/// that was hard to enter. Each such switch, from the start triple's
/// centre heights, is expanded and replayed from the real geometry.
#[test]
fn densified_captures_replayed() {
    let p = GripperParams::default();
    let part = common_parts::irregular_tetrahedron();
    let pl = Planning::build(&part, &p, &ManipulationOptions::default(), &|_| {}).unwrap();
    let PlanningGraph::Icsu(g) = &pl.graph else {
        panic!("the default planner is ICSU")
    };
    let dense_triples = g.triples.iter().filter(|t| t.densified > 0).count();
    assert!(dense_triples > 0, "no triple was densified");
    let mut done = 0;
    let mut faces = std::collections::BTreeSet::new();
    'outer: for a in 0..pl.node_count() {
        if !pl.is_configuration(a) {
            continue;
        }
        for &b in pl.digraph.successors(a) {
            let b = b as usize;
            if !pl.is_configuration(b) || faces.contains(&g.bottom_face(b)) {
                continue;
            }
            let Some((_, cap)) = g.switch(a, b) else {
                continue;
            };
            let tb = &g.triples[g.nodes[b].triple as usize];
            let first_dense = tb.samples.len() - tb.densified;
            let dense = tb.samples[first_dense..]
                .iter()
                .any(|s| (s.eta - cap.eta).norm() < 1e-12);
            if !dense {
                continue;
            }
            let (ea, eb) = (pl.endpoint_of(a).unwrap(), pl.endpoint_of(b).unwrap());
            let steps = pl.expand(&[a, b], &ea, &eb).expect("the switch expands");
            done += replay(&part, &p, &steps);
            faces.insert(g.bottom_face(b));
            if faces.len() >= 3 {
                break 'outer;
            }
            continue 'outer;
        }
    }
    assert!(done > 0, "no switch uses a densified sample");
    eprintln!(
        "densified captures: {done} moves replayed on faces {faces:?} ({dense_triples} triples densified)"
    );
}

mod common_parts {
    use ics_core::geometry::{convex_hull3, ConvexPolyhedron};
    use ics_core::math::Point3;
    use ics_core::Tolerances;
    /// `data/parts/irregular_tetrahedron.off`.
    pub fn irregular_tetrahedron() -> ConvexPolyhedron {
        let p = [
            [0.0, 0.0, 0.0],
            [3.1, 0.4, 0.0],
            [0.9, 2.6, 0.0],
            [1.2, 0.9, 2.1],
        ];
        convex_hull3(
            &p.map(|v| Point3::new(v[0], v[1], v[2])),
            &Tolerances::default(),
        )
        .unwrap()
    }
}
