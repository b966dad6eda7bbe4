//! Navigation among obstacles (thesis §6.4) checked by other routes: the
//! flood fill at intermediate robot positions (the cage holds), dense
//! sampling of the caged poses (no obstacle is touched), and the end
//! (immobilized at the goal within 1e-6).

use ics_core::geometry::ConvexPolygon;
use ics_core::math::{wrap_angle, Point2, Pose2, Real};
use ics_core::shapes::{equilateral_triangle, irregular_pentagon};
use ics_core::Tolerances;
use ics_robots::clearance::ObstacleSet;
use ics_robots::flood::{flood_fill_poses, FloodMode, FloodParams, FloodResult, Geometry};
use ics_robots::navigate::{navigate, NavigateOptions, Navigation};
use std::time::Instant;

fn rect(x0: Real, y0: Real, x1: Real, y1: Real) -> ConvexPolygon {
    ConvexPolygon::new(
        vec![
            Point2::new(x0, y0),
            Point2::new(x1, y0),
            Point2::new(x1, y1),
            Point2::new(x0, y1),
        ],
        &Tolerances::default(),
    )
    .unwrap()
}

/// The demo scene: data/parts/obstacles.json.
fn demo_obstacles() -> Vec<ConvexPolygon> {
    vec![
        rect(200.0, -60.0, 260.0, 140.0),
        rect(380.0, 60.0, 470.0, 260.0),
    ]
}

/// The slalom of issue 17: two offset walls between two long ones.
pub fn slalom() -> Vec<ConvexPolygon> {
    vec![
        rect(-2.0, -4.3, 12.0, -4.0),
        rect(-2.0, 4.0, 12.0, 4.3),
        rect(3.0, -4.0, 3.3, 1.0),
        rect(6.5, -1.0, 6.8, 4.0),
    ]
}

/// Replays the groups: continuity, simultaneous motion, end at the goal.
fn check_replay(nav: &Navigation, goal: &Pose2) {
    let f = &nav.following;
    let mut q = f.robots_start;
    let mut group = 0;
    for s in &f.steps {
        assert!(s.group == group || s.group == group + 1);
        group = s.group;
        assert!((q[s.robot] - s.from).norm() < 1e-9);
        q[s.robot] = s.to;
    }
    let end = nav.micad.robots_at(goal);
    let last = f.steps.last().unwrap().pose_after.unwrap();
    assert!((last.translation - goal.translation).norm() < 1e-6);
    assert!(wrap_angle(last.theta - goal.theta).abs() < 1e-6);
    for i in 0..3 {
        // The robots immobilize the goal (up to a full turn of the goal pose).
        let want = nav.micad.robots_at(&last);
        assert!((q[i] - want[i]).norm() < 1e-6, "robot {i}");
        assert!((want[i] - end[i]).norm() < 1e-6);
    }
}

/// The cage at the start of each group and halfway through it, by flood
/// fill (true discs, over-approximated free space), and every reached pose
/// whose centre is truly free kept off the obstacles.
fn check_cage_and_obstacles(nav: &Navigation, obstacles: &[ConvexPolygon], every: usize) {
    let m = &nav.micad;
    let f = &nav.following;
    let geo = Geometry::True {
        polygon: m.polygon.clone(),
        radius: m.robot_radius,
    };
    let mut q = f.robots_start;
    let groups = f.advances.len();
    let mut s = 0.0;
    let path = ics_robots::follow::PosePath::new(
        nav.path.clone(),
        m.polygon
            .vertices()
            .iter()
            .map(|v| v.coords.norm())
            .fold(0.0, Real::max),
    )
    .unwrap();
    let mut checked = 0;
    for g in 0..groups {
        let moves: Vec<_> = f.steps.iter().filter(|st| st.group == g).collect();
        if g % every == 0 || g + 1 == groups {
            let seed = path.at(s);
            for u in [0.0, 0.5] {
                let mut qq = q;
                for st in &moves {
                    qq[st.robot] = st.from + (st.to - st.from) * u;
                }
                let h = m.radius / 5.0;
                let arm = m.polygon.diameter() + 4.0 * m.radius;
                let fp = FloodParams {
                    cell: h,
                    dtheta: (h / arm).min(0.01),
                    bound: 3.0 * m.polygon.diameter(),
                    max_cells: 4_000_000,
                };
                let (res, poses) = flood_fill_poses(&geo, &qq, &seed, FloodMode::Possible, &fp);
                assert!(
                    matches!(res, FloodResult::Bounded { .. }),
                    "group {g} at {u}: {res:?}"
                );
                for p in poses.iter().step_by(7) {
                    // Only poses that are truly free (the flood fill keeps
                    // cells that might be).
                    let free = (0..3).all(|i| {
                        m.polygon.signed_distance(&p.inverse_apply(&qq[i])) >= m.robot_radius
                    });
                    if !free {
                        continue;
                    }
                    let body: Vec<Point2> =
                        m.polygon.vertices().iter().map(|v| p.apply(v)).collect();
                    for o in obstacles {
                        let d = ics_robots::obstacles::convex_distance(&body, o.vertices());
                        assert!(d > 0.0, "group {g}: caged pose {p:?} touches an obstacle");
                    }
                    checked += 1;
                }
            }
        }
        for st in &moves {
            q[st.robot] = st.to;
        }
        s += f.advances[g];
    }
    assert!(checked > 100, "{checked}");
}

#[test]
fn demo_scene_navigation() {
    let tri = equilateral_triangle(125.0);
    let obstacles = demo_obstacles();
    let set = ObstacleSet::new(obstacles.clone());
    let start = Pose2::new(0.0, 0.0, 0.0);
    let goal = Pose2::new(650.0, 120.0, 1.0);
    let t = Instant::now();
    let nav = navigate(&tri, 31.0, &set, start, goal, &NavigateOptions::default()).unwrap();
    eprintln!(
        "demo navigation: {:.3} s, path {} poses, {} groups, {} halvings, ρ {:.3}, stats {:?}",
        t.elapsed().as_secs_f64(),
        nav.path.len(),
        nav.following.advances.len(),
        nav.following.halvings,
        nav.micad.radius,
        nav.stats
    );
    check_replay(&nav, &goal);
    check_cage_and_obstacles(&nav, &obstacles, 1);
}

#[test]
fn slalom_navigation_from_several_starts() {
    let pent = irregular_pentagon(1.6);
    let obstacles = slalom();
    let set = ObstacleSet::new(obstacles.clone());
    let goal = Pose2::new(10.0, 0.0, 0.5);
    for start in [
        Pose2::new(0.0, 0.0, 0.0),
        Pose2::new(0.8, -2.0, 1.0),
        Pose2::new(1.4, 2.5, -0.5),
    ] {
        let t = Instant::now();
        let nav = navigate(&pent, 0.05, &set, start, goal, &NavigateOptions::default()).unwrap();
        eprintln!(
            "slalom from {start:?}: {:.3} s, {} groups, {} halvings",
            t.elapsed().as_secs_f64(),
            nav.following.advances.len(),
            nav.following.halvings
        );
        check_replay(&nav, &goal);
        check_cage_and_obstacles(&nav, &obstacles, 4);
    }
}
