//! Robots physics: the geometric cage reading agrees with the planner's
//! δ*, perturbations stay within the plan's guarantees, and perturbed
//! executions of the demo plan end at the goal without leaving the cage.

use ics_core::math::{Point2, Pose2, Real};
use ics_core::rng::SplitMix64;
use ics_robots::motion::{arc_exit, Motion};
use ics_robots::{analyze_cage, immobilizing_grasp, plan, PlanOptions};
use ics_sim::robot_plan::{execute, nominal, perturb, RobotPlanInput};
use ics_sim::robots::{cage_slice, enclosure_margin, read_cage};
use ics_sim::EngineSettings;

fn demo_plan() -> (ics_core::geometry::ConvexPolygon, RobotPlanInput) {
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let p = plan(
        &tri,
        31.0,
        Pose2::identity(),
        Pose2::new(300.0, 100.0, 1.0),
        &PlanOptions::default(),
    )
    .unwrap();
    let input = RobotPlanInput::from_plan(&tri, &p, &[]);
    (tri, input)
}

#[test]
fn enclosure_holds_below_delta_star_and_fails_above() {
    // The geometric enclosure test, scanned over orientations, against the
    // planner's closed-form δ* (§5.2.5).
    for (poly, r) in [
        (ics_core::shapes::equilateral_triangle(125.0), 31.0),
        (ics_core::shapes::irregular_pentagon(100.0), 10.0),
    ] {
        for g in ics_robots::grasp::immobilizable_triples(&poly, r)
            .into_iter()
            .take(4)
        {
            let Ok(a) = analyze_cage(&g, -g.world_normal(0)) else {
                continue;
            };
            let check = |d: Real| -> bool {
                let q = a.robots_at(d);
                let th0 = a.theta0();
                (0..=4000).all(|k| {
                    let th = th0 - 1.5 + 3.0 * k as Real / 4000.0;
                    cage_slice(&g.lines, &q, th).is_none()
                        || enclosure_margin(&g.lines, &q, th) >= -1e-9 * poly.diameter()
                })
            };
            assert!(
                check(0.97 * a.delta_star),
                "{:?}: enclosed below δ*",
                g.edges
            );
            assert!(!check(1.05 * a.delta_star), "{:?}: open above δ*", g.edges);
        }
    }
}

#[test]
fn cage_reading_at_the_immobilized_pose_is_zero_and_negative_when_penetrating() {
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::new(5.0, -3.0, 0.4)).unwrap();
    let q = g.robots();
    let c = read_cage(&g.lines, &q, &g.pose);
    assert!(c.clearance.abs() < 1e-9 && c.enclosure > 0.0);
    // Pushing robot 0 into its edge makes the clearance negative.
    let mut q2 = q;
    q2[0] += g.world_normal(0) * 0.5;
    assert!((read_cage(&g.lines, &q2, &g.pose).clearance + 0.5).abs() < 1e-9);
}

#[test]
fn perturbations_stay_within_the_guarantees() {
    let (_, input) = demo_plan();
    let mut rng = SplitMix64::new(3);
    for _ in 0..20 {
        let p = perturb(&input, &mut rng);
        // Robot 0 starts inside its capture triangle (world frame).
        let tri = &input.caps.roles[0].triangle;
        let local = input.grasp.pose.inverse_apply(&p.robot0);
        assert!(tri.depth(&local) > 0.0);
        // The polygon starts inside the cage of the perturbed robots.
        let mut q = input.robots_start;
        q[0] = p.robot0;
        let c = read_cage(&input.grasp.lines, &q, &p.start_pose);
        assert!(c.margin() >= -1e-9, "{c:?}");
        // Every park keeps the rotation's arc inside I.
        assert!(!p.parks.is_empty());
        let mut pose = input.grasp.pose;
        for (s, st) in input.steps.iter().enumerate() {
            if let Some((_, park)) = p.parks.iter().find(|(k, _)| *k == s) {
                let Motion::Arc { center, angle } = input.steps[s + 1].motion else {
                    panic!("a park is followed by an arc");
                };
                let tri = &input.caps.roles[st.robot].triangle;
                let local = pose.inverse_apply(park);
                let c = pose.inverse_apply(&center);
                assert!(arc_exit(&local, &c, angle.signum(), tri) >= angle.abs());
            }
            if let Some(pa) = st.pose_after {
                pose = pa;
            }
        }
    }
}

#[test]
fn perturbed_executions_of_the_demo_plan_reach_the_goal_caged() {
    let (_, input) = demo_plan();
    let settings = EngineSettings::default();
    let mut rng = SplitMix64::new(17);
    for k in 0..6 {
        let pert = if k == 0 {
            nominal(&input)
        } else {
            perturb(&input, &mut rng)
        };
        let r = execute(&input, &settings, 0.0, &pert, 0);
        assert!(
            r.position_error < 1e-3 && r.rotation_error < 1e-3,
            "run {k}: {r:?}"
        );
        for w in &r.waypoints {
            assert!(
                w.position_error < 1e-3 && w.rotation_error < 1e-3,
                "run {k}: {w:?}"
            );
        }
        assert!(
            r.min_cage_margin > -1e-3,
            "run {k} left the cage: {}",
            r.min_cage_margin
        );
        // Far from the start: the plan moved the polygon.
        assert!((r.final_pose.translation - pert.start_pose.translation).norm() > 100.0);
    }
}

#[test]
fn the_obstacle_plan_keeps_clear_of_the_obstacles() {
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let obstacles: Vec<ics_core::geometry::ConvexPolygon> = [
        [
            [200.0, -60.0],
            [260.0, -60.0],
            [260.0, 140.0],
            [200.0, 140.0],
        ],
        [[380.0, 60.0], [470.0, 60.0], [470.0, 260.0], [380.0, 260.0]],
    ]
    .iter()
    .map(|o| {
        ics_core::geometry::ConvexPolygon::new(
            o.iter().map(|p| Point2::new(p[0], p[1])).collect(),
            &ics_core::Tolerances::default(),
        )
        .unwrap()
    })
    .collect();
    let opts = PlanOptions {
        obstacles: obstacles.clone(),
        ..Default::default()
    };
    let p = plan(
        &tri,
        31.0,
        Pose2::identity(),
        Pose2::new(650.0, 120.0, 1.0),
        &opts,
    )
    .unwrap();
    let input = RobotPlanInput::from_plan(&tri, &p, &obstacles);
    let r = execute(&input, &EngineSettings::default(), 0.0, &nominal(&input), 0);
    assert!(r.min_obstacle_distance > 0.0, "{}", r.min_obstacle_distance);
    assert!(r.position_error < 1e-3 && r.rotation_error < 1e-3);
}
