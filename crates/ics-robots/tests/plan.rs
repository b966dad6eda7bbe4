//! Plans: they end at the goal, every step keeps the cage (brute-force
//! flood fill), and among obstacles every sweep is collision-free.

use ics_core::geometry::ConvexPolygon;
use ics_core::math::Pose2;
use ics_core::math::{wrap_angle, Point2, Real};
use ics_core::shapes::{equilateral_triangle, irregular_pentagon};
use ics_robots::flood::{flood_fill, FloodMode, FloodParams, FloodResult, Geometry};
use ics_robots::motion::Motion;
use ics_robots::{plan, PlanOptions, RobotPlan};

/// Replays the steps: continuity, arcs, and the poses they report.
fn replay(p: &RobotPlan) -> Vec<(usize, [Point2; 3], Pose2)> {
    let mut q = p.robots_start;
    let mut pose = p.grasp.pose;
    let mut out = Vec::new();
    for (k, s) in p.steps.iter().enumerate() {
        assert!(
            (q[s.robot] - s.from).norm() < 1e-9,
            "step {k} starts away from robot {}",
            s.robot
        );
        if let Motion::Arc { center, angle } = s.motion {
            let r = ics_robots::grasp::rotate_about(&s.from, &center, angle);
            assert!((r - s.to).norm() < 1e-9);
        }
        q[s.robot] = s.to;
        if let Some(a) = s.pose_after {
            pose = a;
            // An immobilized pose: the robots sit on the grasp's contacts.
            let want = p.capabilities.robots_at(&a);
            for i in 0..3 {
                assert!(
                    (want[i] - q[i]).norm() < 1e-6,
                    "step {k}: robot {i} not at its contact"
                );
            }
        }
        out.push((k, q, pose));
    }
    out
}

fn ends_at_goal(p: &RobotPlan, goal: &Pose2) {
    let f = p.final_pose;
    assert!(
        (f.translation - goal.translation).norm() < 1e-6,
        "{f:?} vs {goal:?}"
    );
    assert!(wrap_angle(f.theta - goal.theta).abs() < 1e-6);
    replay(p);
}

#[test]
fn plans_end_at_the_goal() {
    let tri = equilateral_triangle(125.0);
    let cases = [
        (Pose2::new(0.0, 0.0, 0.0), Pose2::new(300.0, 100.0, 1.0)),
        (
            Pose2::new(-50.0, 20.0, 2.0),
            Pose2::new(-400.0, -250.0, -2.5),
        ),
        (Pose2::new(10.0, 10.0, 0.0), Pose2::new(10.0, 10.0, 0.0)),
        (Pose2::new(0.0, 0.0, 0.3), Pose2::new(0.5, -0.25, 0.3)),
    ];
    for (s, g) in cases {
        let p = plan(&tri, 31.0, s, g, &PlanOptions::default()).unwrap();
        ends_at_goal(&p, &g);
    }
    let pent = irregular_pentagon(100.0);
    let g = Pose2::new(150.0, -80.0, -1.2);
    let p = plan(&pent, 10.0, Pose2::identity(), g, &PlanOptions::default()).unwrap();
    ends_at_goal(&p, &g);
}

fn caged(
    poly: &ConvexPolygon,
    radius: Real,
    q: &[Point2; 3],
    seed: &Pose2,
    cell: Real,
) -> FloodResult {
    let arm = q
        .iter()
        .map(|c| (c - Point2::from(seed.translation)).norm())
        .fold(0.0, Real::max);
    let p = FloodParams {
        cell,
        dtheta: (cell / arm).min(0.01),
        bound: 4.0 * poly.diameter(),
        max_cells: 20_000_000,
    };
    flood_fill(
        &Geometry::True {
            polygon: poly.clone(),
            radius,
        },
        q,
        seed,
        FloodMode::Possible,
        &p,
    )
}

/// Flood-fill every step of `p` at mid-step and at its end (true discs,
/// over-approximated free space): the polygon stays caged.
fn check_cage_along(p: &RobotPlan, poly: &ConvexPolygon, radius: Real) {
    let cell = p
        .capabilities
        .roles
        .iter()
        .map(|r| r.plan_delta)
        .fold(Real::INFINITY, Real::min)
        / 30.0;
    // Robots before each step, and the pose the cage is known to contain.
    let mut q = p.robots_start;
    let mut pose = p.grasp.pose;
    let r = caged(poly, radius, &q, &pose, cell);
    assert!(matches!(r, FloodResult::Bounded { .. }), "start: {r:?}");
    for (k, s) in p.steps.iter().enumerate() {
        for u in [0.5, 1.0] {
            let mut qq = q;
            qq[s.robot] = s.at(u);
            // During an arc the scene is the rotation of a configuration
            // whose cage contains the pose before the step.
            let seed = match s.motion {
                Motion::Arc { center, angle } => pose.rotated_about(&center, angle * u),
                Motion::Line => s.pose_after.filter(|_| u == 1.0).unwrap_or(pose),
            };
            let r = caged(poly, radius, &qq, &seed, cell);
            assert!(
                matches!(r, FloodResult::Bounded { .. }),
                "step {k} at {u}: {r:?}"
            );
        }
        q[s.robot] = s.to;
        if let Motion::Arc { center, angle } = s.motion {
            pose = pose.rotated_about(&center, angle);
        }
        if let Some(a) = s.pose_after {
            pose = a;
        }
    }
}

#[test]
fn every_step_keeps_the_cage() {
    let tri = equilateral_triangle(125.0);
    let start = Pose2::new(0.0, 0.0, 0.2);
    let goal = Pose2::new(60.0, -30.0, 0.9);
    let p = plan(&tri, 31.0, start, goal, &PlanOptions::default()).unwrap();
    ends_at_goal(&p, &goal);
    // Negative control: the same check fails when robot 0 opens too far.
    let cell = p.capabilities.roles[0].plan_delta / 30.0;
    let a = &p.capabilities.roles[0].analysis;
    let mut open = p.grasp.robots();
    open[0] -= p.grasp.world_normal(0) * (3.0 * a.delta_star);
    let r = caged(&tri, 31.0, &open, &start, cell);
    assert!(matches!(r, FloodResult::Escaped { .. }), "control: {r:?}");
    check_cage_along(&p, &tri, 31.0);
    // An irregular polygon, clockwise rotation, translation both ways.
    let pent = irregular_pentagon(100.0);
    let goal = Pose2::new(-40.0, 25.0, -0.7);
    let p = plan(
        &pent,
        10.0,
        Pose2::new(5.0, 5.0, 0.1),
        goal,
        &PlanOptions::default(),
    )
    .unwrap();
    ends_at_goal(&p, &goal);
    check_cage_along(&p, &pent, 10.0);
}

#[test]
fn obstacle_plan_is_collision_free() {
    let tri = equilateral_triangle(125.0);
    let obstacles = vec![
        ConvexPolygon::new(
            vec![
                Point2::new(200.0, -60.0),
                Point2::new(260.0, -60.0),
                Point2::new(260.0, 140.0),
                Point2::new(200.0, 140.0),
            ],
            &Default::default(),
        )
        .unwrap(),
        ConvexPolygon::new(
            vec![
                Point2::new(380.0, 60.0),
                Point2::new(470.0, 60.0),
                Point2::new(470.0, 260.0),
                Point2::new(380.0, 260.0),
            ],
            &Default::default(),
        )
        .unwrap(),
    ];
    let start = Pose2::new(0.0, 0.0, 0.0);
    let goal = Pose2::new(650.0, 120.0, 1.0);
    let opts = PlanOptions {
        obstacles: obstacles.clone(),
        ..Default::default()
    };
    let p = plan(&tri, 31.0, start, goal, &opts).unwrap();
    ends_at_goal(&p, &goal);
    // Independent check: every robot position along every step, sampled
    // densely, keeps the disc off the obstacles.
    for s in &p.steps {
        let len = match s.motion {
            Motion::Line => (s.to - s.from).norm(),
            Motion::Arc { center, angle } => (s.from - center).norm() * angle.abs(),
        };
        let n = (len / 0.5).ceil().max(1.0) as usize;
        for k in 0..=n {
            let c = s.at(k as Real / n as Real);
            for o in &obstacles {
                assert!(
                    o.signed_distance(&c) >= 31.0,
                    "robot {} hits an obstacle at {c:?}",
                    s.robot
                );
            }
        }
    }
    // Every immobilized pose keeps the polygon off the obstacles.
    for w in &p.waypoints {
        let poly = tri.transformed(&w.iso());
        for o in &obstacles {
            for v in poly.vertices() {
                assert!(o.signed_distance(v) > 0.0);
            }
            for v in o.vertices() {
                assert!(poly.signed_distance(v) > 0.0);
            }
        }
    }
    check_cage_along(&p, &tri, 31.0);
}

fn rect(x0: Real, y0: Real, x1: Real, y1: Real) -> ConvexPolygon {
    ConvexPolygon::new(
        vec![
            Point2::new(x0, y0),
            Point2::new(x1, y0),
            Point2::new(x1, y1),
            Point2::new(x0, y1),
        ],
        &Default::default(),
    )
    .unwrap()
}

/// Issue 17's slalom: an irregular pentagon 1.6 across, robots of radius
/// 0.05, two offset walls between two long ones. The potential field
/// stalled from every start, and from a start 1.4 from the nearest wall it
/// reported a collision of the start cage (an absolute clearance of 1 and a
/// sampled cage bound). With the global path and the envelope bound it
/// plans from every start.
#[test]
fn slalom_plans_from_every_start() {
    let pent = irregular_pentagon(1.6);
    let obstacles = vec![
        rect(-2.0, -4.3, 12.0, -4.0),
        rect(-2.0, 4.0, 12.0, 4.3),
        rect(3.0, -4.0, 3.3, 1.0),
        rect(6.5, -1.0, 6.8, 4.0),
    ];
    let goal = Pose2::new(10.0, 0.0, 0.5);
    let opts = PlanOptions {
        obstacles: obstacles.clone(),
        ..Default::default()
    };
    for start in [
        Pose2::new(0.0, 0.0, 0.0),
        Pose2::new(0.8, -2.0, 1.0),
        Pose2::new(1.4, 2.5, -0.5),
        Pose2::new(0.8, 0.0, 0.0),
    ] {
        let p =
            plan(&pent, 0.05, start, goal, &opts).unwrap_or_else(|e| panic!("from {start:?}: {e}"));
        ends_at_goal(&p, &goal);
        assert!(p.path.len() >= 2);
        for s in &p.steps {
            let n = 20;
            for k in 0..=n {
                let c = s.at(k as Real / n as Real);
                for o in &obstacles {
                    assert!(
                        o.signed_distance(&c) >= 0.05,
                        "robot {} hits a wall at {c:?}",
                        s.robot
                    );
                }
            }
        }
        for w in &p.waypoints {
            let body = pent.transformed(&w.iso());
            for o in &obstacles {
                assert!(
                    ics_robots::obstacles::convex_distance(body.vertices(), o.vertices()) > 0.0
                );
            }
        }
    }
}
