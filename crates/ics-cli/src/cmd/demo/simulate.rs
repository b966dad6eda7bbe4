//! Demo section: the plans checked in a physics engine (issue 11).

use crate::report::{figure, table, Report, Section};
use ics_core::math::{Pose2, Real};
use ics_gripper::{enumerate_grasps, CaptureGraph, EdgeMethod, GripperParams, Pruning};
use ics_robots::{plan, PlanOptions};
use ics_sim::closing::TracePoint;
use ics_sim::input::{graph_plan, grasp_settings, Kind};
use ics_sim::navigation::NavigationInput;
use ics_sim::report::{SimReport, Trace};
use ics_sim::robot_plan::RobotPlanInput;
use ics_sim::run::{run, Loaded};
use ics_sim::SimOptions;

fn summary(name: &str, r: &SimReport) -> Vec<String> {
    vec![
        name.to_string(),
        r.runs.to_string(),
        format!("{:.1}%", 100.0 * r.success_rate),
        r.left_region.to_string(),
        format!("{:.1e}", r.position_error.max),
        format!("{:.1e}", r.rotation_error.max),
        format!("{:.2}", r.seconds),
    ]
}

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let quiet = |_: usize, _: usize| {};
    let mut rows = Vec::new();
    // Gripper closings on the tetrahedron.
    let part = ics_core::shapes::builtin_tetrahedron();
    let params = GripperParams::default();
    let grasps = enumerate_grasps(&part, &params, Pruning::Full, &|_| {})?.grasps;
    let settings = grasp_settings(&part, &params, &grasps);
    let l = Loaded::Grasps {
        part: part.clone(),
        params,
        settings: settings.clone(),
    };
    let o = SimOptions {
        samples: 40,
        traces: 4,
        ..Default::default()
    };
    let g = run(Kind::Grasp, &l, &o, &quiet);
    r.write_doc("simulate/gripper.json", "simulate", &g)?;
    rows.push(summary("gripper closings, tetrahedron", &g));
    let runs: Vec<&[TracePoint]> = g
        .traces
        .iter()
        .filter_map(|t| match t {
            Trace::Gripper { points, .. } => Some(points.as_slice()),
            _ => None,
        })
        .collect();
    let gi = g.traces.iter().find_map(|t| match t {
        Trace::Gripper { grasp, .. } => Some(*grasp),
        _ => None,
    });
    let mut figs = String::new();
    if let Some((_, s)) = gi.and_then(|gi| settings.iter().find(|(i, _)| *i == gi)) {
        r.write(
            "simulate/gripper-paths.svg",
            &ics_viz::sim::gripper_paths(s, &runs, "four closings over the slices T(δ*, θ)"),
        )?;
        r.write(
            "simulate/gripper-sinusoid.svg",
            &ics_viz::sim::gripper_sinusoid(s, &runs, 0.0, "θ while the jaws close from δ* to δ₀"),
        )?;
        figs.push_str(&figure("simulate/gripper-paths.svg", "the object frame's origin during four closings from random starts in V(δ*) of one grasp (grey: slices T(δ*, θ); cross: the planned immobilized position)"));
        figs.push_str(&figure("simulate/gripper-sinusoid.svg", "the same runs in the (θ, δ) plane: each run comes down to the minimum of the contact sinusoid (Fig. 4.8) as the jaws close"));
    }
    // A whole in-hand plan.
    let graph = CaptureGraph::build(
        &part,
        &params,
        &grasps,
        EdgeMethod::Dominance,
        ics_gripper::IcsModel::Thesis,
        0.0,
    );
    let d = graph.distances(0);
    let far = (0..d.len())
        .filter(|&i| d[i] != u32::MAX)
        .max_by_key(|&i| d[i])
        .unwrap_or(0);
    let path = graph.shortest_path(0, far).unwrap_or_else(|| vec![0]);
    let l = Loaded::InHand {
        part: part.clone(),
        params,
        plan: graph_plan(&part, &graph, &path),
    };
    let h = run(
        Kind::Manipulate,
        &l,
        &SimOptions {
            samples: 1,
            traces: 0,
            ..Default::default()
        },
        &quiet,
    );
    r.write_doc("simulate/in-hand.json", "simulate", &h)?;
    rows.push(summary(
        &format!("in-hand plan, {} steps", path.len() - 1),
        &h,
    ));
    // The demo robot plan, nominal and perturbed.
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let p = plan(
        &tri,
        31.0,
        Pose2::identity(),
        Pose2::new(300.0, 100.0, 1.0),
        &PlanOptions::default(),
    )?;
    let input = RobotPlanInput::from_plan(&tri, &p, &[]);
    let l = Loaded::Robots(Box::new(input.clone()));
    let rp = run(
        Kind::RobotsPlan,
        &l,
        &SimOptions {
            samples: 4,
            traces: 4,
            ..Default::default()
        },
        &quiet,
    );
    r.write_doc("simulate/robots.json", "simulate", &rp)?;
    rows.push(summary(
        &format!(
            "robots plan, {} steps (1 nominal + 3 perturbed)",
            p.steps.len()
        ),
        &rp,
    ));
    let runs: Vec<&[(Pose2, [ics_core::math::Point2; 3])]> = rp
        .traces
        .iter()
        .filter_map(|t| match t {
            Trace::Robots { points, .. } => Some(points.as_slice()),
            _ => None,
        })
        .collect();
    r.write(
        "simulate/robots-paths.svg",
        &ics_viz::sim::robots_paths(&input, &runs, "four executions of the demo plan"),
    )?;
    figs.push_str(&figure("simulate/robots-paths.svg", "the polygon's reference point during one nominal and three perturbed executions (robot 0 started anywhere in its capture triangle, every park anywhere its arc stays in I), over the planned immobilized poses (grey)"));
    // The demo navigation among obstacles (ch. 6), nominal and perturbed.
    let (obstacles, start, goal) = ics_robots::scenes::demo();
    let set = ics_robots::clearance::ObstacleSet::new(obstacles.clone());
    let nav = ics_robots::navigate::navigate(
        &tri,
        31.0,
        &set,
        start,
        goal,
        &ics_robots::navigate::NavigateOptions::default(),
    )?;
    let ninput = NavigationInput::from_navigation(&nav, &obstacles).map_err(anyhow::Error::msg)?;
    let groups = ninput.groups.len();
    let ln = Loaded::Navigation(Box::new(ninput.clone()));
    let np = run(
        Kind::RobotsNavigate,
        &ln,
        &SimOptions {
            samples: 2,
            traces: 2,
            ..Default::default()
        },
        &quiet,
    );
    r.write_doc("simulate/navigation.json", "simulate", &np)?;
    rows.push(summary(
        &format!(
            "robots navigate among obstacles, {groups} groups (1 nominal + 1 perturbed; {} touched an obstacle)",
            np.touched_obstacle
        ),
        &np,
    ));
    let nruns: Vec<&[(Pose2, [ics_core::math::Point2; 3])]> = np
        .traces
        .iter()
        .filter_map(|t| match t {
            Trace::Robots { points, .. } => Some(points.as_slice()),
            _ => None,
        })
        .collect();
    r.write(
        "simulate/navigation-paths.svg",
        &ics_viz::sim::navigation_paths(&ninput, &nruns, "two executions of the demo navigation"),
    )?;
    figs.push_str(&figure("simulate/navigation-paths.svg", "the polygon's reference point during the nominal and one perturbed execution of the demo navigation (ch. 6): the perturbed robots start anywhere in their capture discs (dashed) and end every group anywhere in the lens of their two discs; grey: the obstacles and the polygon at the start of every group"));
    // Push grasps with friction.
    let mu: Real = 0.3;
    let f = run(
        Kind::RobotsPlan,
        &l,
        &SimOptions {
            samples: 24,
            friction: Some(mu),
            traces: 0,
            ..Default::default()
        },
        &quiet,
    );
    r.write_doc("simulate/push-friction.json", "simulate", &f)?;
    let mut jam = String::new();
    if let Some(t) = &f.jam_table {
        let range = t
            .predicted
            .as_ref()
            .map(|p| format!("[{:.4}, {:.4}] rad ({})", p.lo, p.hi, p.source))
            .unwrap_or_else(|| "none".into());
        jam = table(
            &[
                "μ",
                "predicted jamming range",
                "jammed / started inside",
                "jammed / started outside",
                "jams inside at three contacts",
                "jams stopped inside",
            ],
            &[vec![
                format!("{mu}"),
                range,
                format!("{}/{}", t.started_inside_jammed, t.started_inside),
                format!("{}/{}", t.started_outside_jammed, t.started_outside),
                format!("{:.0}%", 100.0 * t.jammed_three_contact_inside),
                format!("{:.0}%", 100.0 * t.jammed_final_inside),
            ]],
        );
    }
    let html = format!(
        "<p><code>ics simulate RESULT.json</code> replays a planner's result in rapier (rapier3d for the gripper, rapier2d for the robots): pins, plates and robots are kinematic bodies that follow the plan, the part is dynamic, contacts are frictionless unless <code>--friction</code> is given, and everything moves quasi-statically (docs/theory.md, \"Physics checks\"). Starts are drawn uniformly from the planned region itself. Small runs here; <code>ics bench simulate</code> runs the full counts of docs/results.md.</p>\n{}\n{}\n<h3>Push grasps with friction (ch. 7)</h3><p>Robots 1 and 2 fixed, robot 0 pushed along its line by a bounded force from its planning opening; a run jams when robot 0 stalls with the triangle away from the immobilizing pose. Starts alternate inside and outside the predicted range. JSON: <a href=\"simulate/gripper.json\">gripper</a>, <a href=\"simulate/in-hand.json\">in-hand</a>, <a href=\"simulate/robots.json\">robots</a>, <a href=\"simulate/navigation.json\">navigation</a>, <a href=\"simulate/push-friction.json\">push grasps</a>.</p>{}",
        table(&["scenario", "runs", "at the planned pose", "left the region", "position error max / L", "rotation error max (rad)", "s"], &rows),
        figs,
        jam
    );
    if g.success_rate < 0.9
        || h.success_rate < 1.0
        || rp.success_rate < 1.0
        || np.success_rate < 1.0
        || np.touched_obstacle > 0
    {
        anyhow::bail!(
            "simulate demo: a planned motion failed in the physics engine ({:.2}, {:.2}, {:.2}, {:.2})",
            g.success_rate,
            h.success_rate,
            rp.success_rate,
            np.success_rate
        );
    }
    r.add(Section {
        id: "simulate".into(),
        title: "The plans in a physics engine (issue 11)".into(),
        html,
    });
    Ok(())
}
