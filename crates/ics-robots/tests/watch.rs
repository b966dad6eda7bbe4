//! The progress and cancellation hook of the long robot planners
//! (`navigate_watched`, `plan_watched`): reports rise to the end, a set
//! cancel flag stops them with `Cancelled`, and watching changes nothing.

use ics_core::math::Pose2;
use ics_core::watch::Watch;
use ics_robots::clearance::ObstacleSet;
use ics_robots::navigate::NavigateOptions;
use ics_robots::{navigate, navigate_watched, plan, plan_watched, PlanOptions, RobotsError};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

fn scene() -> (ObstacleSet, Pose2, Pose2) {
    let (obs, start, goal) = ics_robots::scenes::demo();
    (ObstacleSet::new(obs), start, goal)
}

#[test]
fn navigation_reports_progress_to_the_end_and_matches_the_unwatched_run() {
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let (set, start, goal) = scene();
    let opts = NavigateOptions::default();
    let seen = Mutex::new(Vec::new());
    let report = |d: u64, t: u64| seen.lock().unwrap().push((d, t));
    let watched = navigate_watched(
        &tri,
        31.0,
        &set,
        start,
        goal,
        &opts,
        &Watch::new(&report, None),
    )
    .unwrap();
    let plain = navigate(&tri, 31.0, &set, start, goal, &opts).unwrap();
    assert_eq!(watched.path, plain.path);
    assert_eq!(watched.following.steps, plain.following.steps);
    let seen = seen.into_inner().unwrap();
    assert!(seen.len() > 2, "{seen:?}");
    assert!(seen.iter().all(|&(d, t)| t == 1000 && d <= 1000));
    assert!(
        seen.windows(2).all(|w| w[0].0 <= w[1].0),
        "not monotone: {seen:?}"
    );
    assert_eq!(seen.last(), Some(&(1000, 1000)));
}

#[test]
fn a_set_cancel_flag_stops_navigation_and_planning() {
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let (set, start, goal) = scene();
    let stop = AtomicBool::new(true);
    let w = Watch::cancellable(&stop);
    let r = navigate_watched(
        &tri,
        31.0,
        &set,
        start,
        goal,
        &NavigateOptions::default(),
        &w,
    );
    assert_eq!(r.err(), Some(RobotsError::Cancelled));
    let opts = PlanOptions {
        obstacles: ics_robots::scenes::demo().0,
        ..Default::default()
    };
    let r = plan_watched(&tri, 31.0, start, goal, &opts, &w);
    assert_eq!(r.err(), Some(RobotsError::Cancelled));
    // Not cancelled: the same plan as without a watch.
    stop.store(false, Ordering::Relaxed);
    let a = plan_watched(&tri, 31.0, start, goal, &opts, &w).unwrap();
    let b = plan(&tri, 31.0, start, goal, &opts).unwrap();
    assert_eq!(a.steps, b.steps);
}
