//! `Planning::build_cancellable`: a set flag stops either planner with
//! `Cancelled`, a flag set during the build (from its progress callback)
//! stops it too, and an unset flag gives the same planner as `build`.

use ics_gripper::{GripperError, GripperParams, IcsModel, ManipulationOptions, Planner, Planning};
use std::sync::atomic::{AtomicBool, Ordering};

fn params() -> GripperParams {
    GripperParams {
        grid: 4,
        heights: 6,
        ..GripperParams::default()
    }
}

#[test]
fn a_set_flag_cancels_both_planners() {
    let part = ics_core::shapes::builtin_tetrahedron();
    let stop = AtomicBool::new(true);
    for planner in [Planner::Icsu, Planner::Discrete] {
        let o = ManipulationOptions {
            planner,
            ..Default::default()
        };
        let r = Planning::build_cancellable(&part, &params(), &o, &|_| {}, &stop);
        assert_eq!(r.err(), Some(GripperError::Cancelled), "{planner}");
    }
}

#[test]
fn a_flag_set_during_the_build_cancels_it() {
    let part = ics_core::shapes::builtin_tetrahedron();
    let stop = AtomicBool::new(false);
    let o = ManipulationOptions {
        ics: IcsModel::Exact,
        ..Default::default()
    };
    let r = Planning::build_cancellable(
        &part,
        &params(),
        &o,
        &|done| {
            if done >= 1 {
                stop.store(true, Ordering::Relaxed)
            }
        },
        &stop,
    );
    assert_eq!(r.err(), Some(GripperError::Cancelled));
}

#[test]
fn an_unset_flag_builds_the_same_planner() {
    let part = ics_core::shapes::builtin_tetrahedron();
    let o = ManipulationOptions::default();
    let a = Planning::build_cancellable(&part, &params(), &o, &|_| {}, &AtomicBool::new(false))
        .unwrap();
    let b = Planning::build(&part, &params(), &o, &|_| {}).unwrap();
    assert_eq!(a.counts(), b.counts());
    for v in 0..a.node_count() {
        assert_eq!(a.digraph.successors(v), b.digraph.successors(v), "node {v}");
    }
}
