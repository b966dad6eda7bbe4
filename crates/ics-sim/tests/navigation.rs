//! Navigation and path-following plans (ch. 6) in the physics engine:
//! perturbations stay within the plans' guarantees, executions end at the
//! goal caged and clear of the obstacles, and the cage check fires when
//! the robots start outside their capture discs (negative control).

use ics_core::math::{Point2, Pose2};
use ics_core::rng::SplitMix64;
use ics_robots::clearance::ObstacleSet;
use ics_robots::follow::{follow, FollowOptions, PosePath};
use ics_robots::micad::best_micad;
use ics_robots::navigate::{navigate, NavigateOptions};
use ics_robots::report::polygon_radius;
use ics_robots::scenes;
use ics_sim::navigation::{execute, nominal, perturb, NavigationInput};
use ics_sim::robots::read_cage;
use ics_sim::EngineSettings;

/// A short path-following plan of the triangle of the demos: a turn and a
/// translation.
fn follow_plan() -> NavigationInput {
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let m = best_micad(&tri, 31.0).unwrap();
    let path = PosePath::new(
        vec![Pose2::new(0.0, 0.0, 0.0), Pose2::new(60.0, 20.0, 0.4)],
        polygon_radius(&tri),
    )
    .unwrap();
    let f = follow(&m, &path, &FollowOptions::default(), &mut |_| true).unwrap();
    NavigationInput::from_following(&m, &path, &f, &[]).unwrap()
}

/// The demo navigation (ics demo): the triangle among the two walls of
/// data/parts/obstacles.json.
fn demo_navigation() -> NavigationInput {
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let (obstacles, start, goal) = scenes::demo();
    let set = ObstacleSet::new(obstacles.clone());
    let n = navigate(&tri, 31.0, &set, start, goal, &NavigateOptions::default()).unwrap();
    NavigationInput::from_navigation(&n, &obstacles).unwrap()
}

#[test]
fn perturbations_stay_within_the_guarantees() {
    for input in [follow_plan(), demo_navigation()] {
        let m = &input.micad;
        let mut rng = SplitMix64::new(5);
        let perturbable = input
            .groups
            .windows(2)
            .filter(|w| w[0].discs_clear && w[1].discs_clear)
            .count();
        assert!(perturbable > 0);
        for _ in 0..10 {
            let p = perturb(&input, &mut rng);
            let p0 = input.path.at(0.0);
            if input.groups[0].discs_clear {
                // The robots start in their discs, the polygon in their cage.
                assert!(m.contains(&p0, &p.robots_start, 0.0));
                let c = read_cage(&m.lines, &p.robots_start, &p.start_pose);
                assert!(c.margin() >= -1e-9, "{c:?}");
            }
            // Every perturbed end is in both discs of its robot, and only
            // where the discs are clear of the obstacles.
            assert_eq!(p.targets.len(), perturbable);
            // (A robot whose two discs only touch keeps its planned end,
            // the touching point.)
            let tol = 1e-9 * m.radius;
            let mut moved = 0;
            for (k, t) in &p.targets {
                let g = &input.groups[*k];
                assert!(g.discs_clear && input.groups[k + 1].discs_clear);
                assert!(m.contains(&g.pose, t, tol));
                assert!(m.contains(&g.next, t, tol));
                moved += (0..3).filter(|&i| (t[i] - g.to[i]).norm() > tol).count();
            }
            assert!(moved > 0, "no group end was perturbed");
            // The starts are spread, not the plan's own.
            if input.groups[0].discs_clear {
                assert!((p.robots_start[0] - input.robots_start[0]).norm() > 1e-6);
            }
        }
    }
}

#[test]
fn executions_of_a_path_following_plan_reach_the_goal_caged() {
    let input = follow_plan();
    let settings = EngineSettings::default();
    let mut rng = SplitMix64::new(23);
    for k in 0..4 {
        let pert = if k == 0 {
            nominal(&input)
        } else {
            perturb(&input, &mut rng)
        };
        let r = execute(&input, &settings, 0.0, &pert, 0);
        assert!(
            r.position_error < 1e-3 && r.rotation_error < 1e-3,
            "run {k}: {} {}",
            r.position_error,
            r.rotation_error
        );
        assert!(r.min_cage_margin > -1e-3, "run {k}: {}", r.min_cage_margin);
        assert!(r.min_obstacle_distance.is_infinite());
    }
}

#[test]
fn the_demo_navigation_keeps_clear_of_the_obstacles() {
    let input = demo_navigation();
    let settings = EngineSettings::default();
    let mut rng = SplitMix64::new(2);
    for pert in [nominal(&input), perturb(&input, &mut rng)] {
        let r = execute(&input, &settings, 0.0, &pert, 0);
        assert!(r.min_obstacle_distance > 0.0, "{}", r.min_obstacle_distance);
        assert!(r.min_cage_margin > -1e-3, "{}", r.min_cage_margin);
        assert!(r.position_error < 1e-3 && r.rotation_error < 1e-3);
        assert!((r.final_pose.translation - pert.start_pose.translation).norm() > 500.0);
    }
}

#[test]
fn robots_outside_their_discs_are_caught_by_the_cage_check() {
    // Negative control: the robots start three disc radii out from their
    // discs, along the edges' outward normals. The polygon is then not
    // caged at the start, and the run reports a negative cage margin.
    let input = follow_plan();
    let m = &input.micad;
    let p0 = input.path.at(0.0);
    let mut pert = nominal(&input);
    let q: [Point2; 3] = std::array::from_fn(|i| {
        input.robots_start[i] - p0.apply_vector(&m.lines[i].normal) * (4.0 * m.radius)
    });
    pert.robots_start = q;
    assert!(!m.contains(&p0, &q, 0.0));
    let r = execute(&input, &EngineSettings::default(), 0.0, &pert, 0);
    assert!(r.min_cage_margin < -1e-3, "{}", r.min_cage_margin);
}
