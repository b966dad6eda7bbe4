//! Demo section: three disc robots (ch. 5).

use crate::report::{figure, table, Report, Section};
use ics_core::math::Pose2;
use ics_robots::flood::{flood_fill, FloodMode, FloodParams, FloodResult, Geometry};
use ics_robots::grasp::immobilizable_triples;
use ics_robots::{analyze_cage, plan, PlanOptions};
use std::time::Instant;

const OBSTACLES: &[u8] = include_bytes!("../../../../../data/parts/obstacles.json");

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let (name, tri) = ics_io::load_polygon("triangle")?;
    let radius = 31.0;
    let mut html = String::from("<p>Three disc robots cage and manipulate a polygon (chapter 5), here the thesis's experiment: an equilateral triangle with 125 cm sides and robots of 62 cm diameter. The polygon is grown by the robot radius and the robots become points. <code>ics robots grasp</code> computes the immobilizing placement on three edges (concurrent normals), the contact curve (5.3), the maximum opening δ* of robot 0 from the critical curves (5.6) in closed form, the orientation range at δ* and the capture triangle I of Lemma 1 (§5.3); <code>ics robots plan</code> rotates by arcs and translates by pairs of opposite rotations (§5.4), around obstacles by a potential field (§5.5).</p>\n");
    let a = ics_robots::cage::analyze_local(&tri, radius, [0, 1, 2], &Pose2::identity(), None)?;
    r.write_doc(
        "robots/triangle-grasp.json",
        "robots grasp",
        &ics_robots::report::GraspReport::new(&name, &a, &Pose2::identity(), 0.0),
    )?;
    r.write(
        "robots/triangle-grasp.svg",
        &ics_viz::robots::grasp_svg(&a, "triangle, robots of radius 31"),
    )?;
    r.write(
        "robots/triangle-curves.svg",
        &ics_viz::robots::curves_plot(&a),
    )?;
    // Brute force: flood fill of the discretized (x, y, θ) free space.
    let arm = a
        .grasp
        .robots()
        .iter()
        .map(|q| q.coords.norm())
        .fold(0.0, f64::max);
    let h = a.delta_star / 60.0;
    let fp = FloodParams {
        cell: h,
        dtheta: (h / arm).min(0.01),
        bound: 4.0 * tri.diameter(),
        max_cells: 30_000_000,
    };
    let model = Geometry::Model {
        lines: a.grasp.lines,
    };
    let truth = Geometry::True {
        polygon: tri.clone(),
        radius,
    };
    let at = |d: f64| a.robots_at(d);
    let t = Instant::now();
    let below_model = flood_fill(
        &model,
        &at(0.9 * a.delta_star),
        &a.grasp.pose,
        FloodMode::Possible,
        &fp,
    );
    let below_true = flood_fill(
        &truth,
        &at(0.9 * a.delta_star),
        &a.grasp.pose,
        FloodMode::Possible,
        &fp,
    );
    let above = flood_fill(
        &model,
        &at(1.1 * a.delta_star),
        &a.interior_pose(1.1 * a.delta_star),
        FloodMode::Definite,
        &fp,
    );
    let flood_secs = t.elapsed().as_secs_f64();
    let ok = matches!(below_model, FloodResult::Bounded { .. })
        && matches!(below_true, FloodResult::Bounded { .. })
        && matches!(above, FloodResult::Escaped { .. });
    html.push_str(&table(
        &["quantity", "value"],
        &[
            vec![
                "robots (centres)".into(),
                format!("{:?}", a.grasp.robots().map(|q| [round(q.x), round(q.y)])),
            ],
            vec![
                "δ* (robot 0 along its edge's outward normal)".into(),
                format!("{:.3}", a.delta_star),
            ],
            vec![
                "orientation range at δ*".into(),
                format!(
                    "[{:.2}°, {:.2}°]",
                    a.theta_range[0].to_degrees(),
                    a.theta_range[1].to_degrees()
                ),
            ],
            vec![
                "capture δ, angle γ of I".into(),
                format!(
                    "{:.3}, {:.2}° (obtuse: Lemma 1 applies at δ*)",
                    a.capture_delta,
                    a.capture.gamma.to_degrees()
                ),
            ],
            vec![
                "brute force at 0.9 δ* (model; true discs)".into(),
                format!("{below_model:?}; {below_true:?}"),
            ],
            vec!["brute force at 1.1 δ* (model)".into(), format!("{above:?}")],
        ],
    ));
    html.push_str(&format!("<p>The flood fills ({flood_secs:.2} s) discretize (x, y, θ) with cells of {h:.2} × {h:.2} × {:.4} rad and keep a cell when some configuration in it might be free (bounded test) or when all are (escape test); they share no code with the closed forms. <a href=\"robots/triangle-grasp.json\">robots/triangle-grasp.json</a> is the output of <code>ics robots grasp triangle --robot-radius 31 --json</code>.</p>\n", fp.dtheta));
    html.push_str(&figure("robots/triangle-grasp.svg", "the immobilizing grasp (robots 0, 1, 2), robot 0 opened to δ* (dashed disc), the polygon at the two extreme orientations of the maximum ICS region (dashed) and the capture triangle I (orange) where robot 0 may roam (Fig. 5.5)"));
    html.push_str(&figure("robots/triangle-curves.svg", "the contact curve and the twelve critical curves; δ* is the first opening whose orientation range (green) meets a critical curve, here at the minimum of one (Fig. 5.2)"));
    // Other polygons: every immobilizable edge triple.
    let mut rows = Vec::new();
    for (pname, rad) in [("quadrilateral", 10.0), ("pentagon", 10.0)] {
        let (_, poly) = ics_io::load_polygon(pname)?;
        for g in immobilizable_triples(&poly, rad) {
            if let Ok(c) = analyze_cage(&g, -g.world_normal(0)) {
                rows.push(vec![
                    pname.to_string(),
                    format!("{:?}", g.edges),
                    format!("{:.3}", c.delta_star),
                    format!("{:.2}°", (c.theta_range[1] - c.theta_range[0]).to_degrees()),
                    format!("{:.3}", c.capture_delta),
                    format!(
                        "robot {} end {} vs line of robot {}{}",
                        c.critical.robot,
                        c.critical.end,
                        c.critical.against,
                        if c.critical.interior {
                            " (curve minimum)"
                        } else {
                            " (range end)"
                        }
                    ),
                ]);
            }
        }
    }
    html.push_str("<h3>Other polygons</h3>\n");
    html.push_str(&table(
        &[
            "polygon (robot radius 10)",
            "edges",
            "δ*",
            "range width",
            "capture δ",
            "critical",
        ],
        &rows,
    ));
    // Rotations and a translation (Figs. 5.9–5.11).
    let opts = PlanOptions {
        edges: Some([0, 1, 2]),
        ..Default::default()
    };
    let ccw = plan(
        &tri,
        radius,
        Pose2::identity(),
        Pose2::new(0.0, 0.0, 0.3),
        &opts,
    )?;
    let cw = plan(
        &tri,
        radius,
        Pose2::identity(),
        Pose2::new(0.0, 0.0, -0.3),
        &opts,
    )?;
    let tr = plan(
        &tri,
        radius,
        Pose2::identity(),
        Pose2::new(0.0, 40.0, 0.0),
        &opts,
    )?;
    r.write(
        "robots/rotation-ccw.svg",
        &ics_viz::robots::steps_strip(
            &ccw,
            0,
            4,
            "grasp, then a counter-clockwise rotation (Fig. 5.11 top)",
        ),
    )?;
    r.write(
        "robots/rotation-cw.svg",
        &ics_viz::robots::steps_strip(
            &cw,
            0,
            4,
            "grasp, then a clockwise rotation (Fig. 5.11 bottom)",
        ),
    )?;
    r.write(
        "robots/translation.svg",
        &ics_viz::robots::steps_strip(
            &tr,
            1,
            6,
            "a translation by two opposite rotations (Fig. 5.10)",
        ),
    )?;
    html.push_str("<h3>Rotation and translation</h3>\n");
    let (m, k, j) = arc_roles(&ccw, 0);
    html.push_str(&figure("robots/rotation-ccw.svg", &format!("robot 0 closes (the grasp); robot {m} parks in its capture triangle, robot {k} turns about robot {j}, robot {m} closes again: the triangle turns counter-clockwise about robot {j}")));
    let (m, k, j) = arc_roles(&cw, 0);
    html.push_str(&figure(
        "robots/rotation-cw.svg",
        &format!("the clockwise rotation: robot {m} parks, robot {k} turns about robot {j}"),
    ));
    let (_, _, j1) = arc_roles(&tr, 0);
    let (_, _, j2) = arc_roles(&tr, 1);
    html.push_str(&figure("robots/translation.svg", &format!("a rotation about robot {j1} followed by the opposite rotation about robot {j2} translates the triangle")));
    // Start to goal, and among obstacles.
    let goal = Pose2::new(300.0, 100.0, 1.0);
    let t = Instant::now();
    let free = plan(
        &tri,
        radius,
        Pose2::identity(),
        goal,
        &PlanOptions::default(),
    )?;
    let free_secs = t.elapsed().as_secs_f64();
    r.write(
        "robots/plan.svg",
        &ics_viz::robots::plan_svg(&free, &[], "start (0, 0, 0) to goal (300, 100, 1 rad)"),
    )?;
    r.write_doc(
        "robots/plan.json",
        "robots plan",
        &ics_robots::report::PlanReport::new(&name, &free, 0, free_secs),
    )?;
    let obstacles = ics_io::parse_obstacles(OBSTACLES, "data/parts/obstacles.json")?;
    let ogoal = Pose2::new(650.0, 120.0, 1.0);
    let oopts = PlanOptions {
        obstacles: obstacles.clone(),
        ..Default::default()
    };
    let t = Instant::now();
    let op = plan(&tri, radius, Pose2::identity(), ogoal, &oopts)?;
    let osecs = t.elapsed().as_secs_f64();
    r.write(
        "robots/obstacles.svg",
        &ics_viz::robots::plan_svg(&op, &obstacles, "among obstacles (global path of §6.4)"),
    )?;
    r.write_doc(
        "robots/obstacles-plan.json",
        "robots plan",
        &ics_robots::report::PlanReport::new(&name, &op, obstacles.len(), osecs),
    )?;
    html.push_str("<h3>Plans</h3>\n");
    html.push_str(&format!("<p>Rotate, then translate: {} steps from (0, 0, 0) to (300, 100, 1 rad) in {:.3} s, ending at ({:.9}, {:.9}, {:.9}) (<a href=\"robots/plan.json\">plan.json</a>). Among the two obstacles of <code>data/parts/obstacles.json</code>: {} steps in {:.3} s along a global path of {} poses (the same as <code>ics robots navigate</code>), every local plan checked for robot sweeps and for the envelope of every caged configuration (§6.4) (<a href=\"robots/obstacles-plan.json\">obstacles-plan.json</a>). The thesis's experiment plan had 85 steps; ours uses smaller rotations (90% of the largest arc in I at 80% of the capture opening), so it has more.</p>\n",
        free.steps.len(), free_secs, free.final_pose.translation.x, free.final_pose.translation.y, free.final_pose.theta,
        op.steps.len(), osecs, op.path.len()));
    html.push_str(&figure("robots/plan.svg", "start (blue) to goal (green): every immobilized pose, the robots' lines and arcs (Fig. 5.12)"));
    html.push_str(&figure(
        "robots/obstacles.svg",
        "around obstacles (Fig. 5.13)",
    ));
    if !ok {
        anyhow::bail!("robots demo: the brute-force check disagrees with δ*: {below_model:?} {below_true:?} {above:?}");
    }
    r.add(Section {
        id: "robots".into(),
        title: "Three disc robots: grasp, ICS, rotations, translations, plans (ch. 5)".into(),
        html,
    });
    Ok(())
}

/// (parked robot, arc robot, pivot robot) of the `n`-th rotation of a plan.
fn arc_roles(p: &ics_robots::RobotPlan, n: usize) -> (usize, usize, usize) {
    let mut q = p.robots_start;
    let mut seen = 0;
    let mut parked = 0;
    for s in &p.steps {
        if let ics_robots::Motion::Arc { center, .. } = s.motion {
            if seen == n {
                let pivot = (0..3)
                    .find(|&i| (q[i] - center).norm() < 1e-9)
                    .unwrap_or(usize::MAX);
                return (parked, s.robot, pivot);
            }
            seen += 1;
        } else {
            parked = s.robot;
        }
        q[s.robot] = s.to;
    }
    (usize::MAX, usize::MAX, usize::MAX)
}

fn round(x: f64) -> f64 {
    (x * 1000.0).round() / 1000.0
}
