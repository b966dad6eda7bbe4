//! ICSU plans (continuous heights, caged steps; thesis §4.5, issue 14) and
//! discrete plans on exact regions replayed in the physics engine, with the
//! pins' shafts: every step's pins are set with the jaws open around the
//! part where the previous step left it, the jaws close, and the part must
//! end at the planned pose (immobilizing steps) or stay in the cage's
//! region (caged steps). Files that do not match their part are refused.

use ics_core::output::{to_value, Document};
use ics_core::shapes;
use ics_gripper::{
    GripperParams, IcsModel, ManipulationOptions, ManipulationReport, Planner, Planning, Request,
    StepKind,
};
use ics_sim::run::simulate;
use ics_sim::SimOptions;

fn options(samples: usize) -> SimOptions {
    SimOptions {
        samples,
        traces: 0,
        ..Default::default()
    }
}

fn json(r: &ManipulationReport) -> serde_json::Value {
    to_value(&Document::new("manipulate", r)).unwrap()
}

fn check_success(
    v: &serde_json::Value,
    samples: usize,
    steps: usize,
) -> Vec<ics_sim::closing::InHandStep> {
    let rep = simulate(v, &options(samples)).expect("the plan is accepted");
    assert_eq!(rep.successes, samples, "{:?}", rep.failures);
    assert_eq!(rep.left_region, 0);
    let st = rep.in_hand_steps.expect("steps");
    assert_eq!(st.len(), steps);
    for s in &st[1..] {
        assert!(s.entry_clearance.unwrap() > -1e-3, "{s:?}");
    }
    st
}

#[test]
fn icsu_plan_on_exact_regions_is_replayed() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    let pl = Planning::build(&part, &p, &ManipulationOptions::default(), &|_| {}).unwrap();
    let pose = |x, y, theta| Request::Pose {
        x,
        y,
        theta,
        bottom_face: Some(1),
    };
    let r = ManipulationReport::compute(
        "tetrahedron",
        &part,
        &pl,
        &pose(1.5, 1.5, 0.0),
        &pose(1.5, 1.5, 2.0),
        0.0,
    )
    .unwrap();
    assert!(r.steps.len() >= 5);
    // Continuous heights: some pin is off the height grid.
    assert!(r
        .steps
        .iter()
        .any(|s| s.pins.iter().any(|p| p.2.fract().abs() > 1e-6)));
    let v = json(&r);
    let st = check_success(&v, 2, r.steps.len());
    assert!(st.iter().all(|s| !s.caged));
    // A tampered step is refused before any simulation.
    let mut bad = r.clone();
    bad.steps[2].close_to += 0.05;
    assert!(simulate(&json(&bad), &options(1)).is_err());
    let mut bad = r.clone();
    bad.steps[1].open_to += 1.0;
    assert!(simulate(&json(&bad), &options(1)).is_err());
    let mut bad = r;
    bad.steps[1].pins[0].0 += 1;
    assert!(simulate(&json(&bad), &options(1)).is_err());
}

#[test]
fn caged_moves_are_replayed() {
    let part = shapes::builtin_decahedron();
    let p = GripperParams::default();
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
            let Some(&b) = pl.digraph.successors(c).first() else {
                continue;
            };
            let (ea, eb) = (
                pl.endpoint_of(a).unwrap(),
                pl.endpoint_of(b as usize).unwrap(),
            );
            let steps = pl.expand(&[a, c, b as usize], &ea, &eb).unwrap();
            let mut r = ManipulationReport::compute(
                "decahedron",
                &part,
                &pl,
                &Request::Node(a),
                &Request::Node(a),
                0.0,
            )
            .unwrap();
            r.steps = steps;
            let n = r.steps.len();
            let st = check_success(&json(&r), 1, n);
            assert!(st.iter().any(|s| s.caged));
            assert!(r.steps.iter().any(|s| s.kind == StepKind::Cage));
            done += 1;
            if done >= 2 {
                break 'outer;
            }
            continue 'outer;
        }
    }
    assert!(done > 0, "no caged move found");
}

#[test]
fn discrete_plan_on_exact_regions_is_replayed() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    let o = ManipulationOptions {
        planner: Planner::Discrete,
        ics: IcsModel::Exact,
        ..Default::default()
    };
    let pl = Planning::build(&part, &p, &o, &|_| {}).unwrap();
    let start = (0..pl.node_count())
        .step_by(97)
        .find(|&s| {
            pl.digraph
                .distances(s)
                .iter()
                .filter(|&&d| d != u32::MAX && d >= 3)
                .count()
                > 0
        })
        .unwrap();
    let d = pl.digraph.distances(start);
    let goal = (0..d.len())
        .find(|&v| d[v] != u32::MAX && d[v] >= 3)
        .unwrap();
    let r = ManipulationReport::compute(
        "tetrahedron",
        &part,
        &pl,
        &Request::Node(start),
        &Request::Node(goal),
        0.0,
    )
    .unwrap();
    check_success(&json(&r), 2, r.steps.len());
}
