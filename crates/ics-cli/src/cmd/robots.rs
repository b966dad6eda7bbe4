//! `ics robots grasp|plan`: three disc robots caging and manipulating a
//! polygon (thesis ch. 5).

use crate::bad_input;
use crate::error::InputError;
use crate::json::{num, p2, polygon as polygon_json, v2};
use clap::{Args, Subcommand};
use ics_core::geometry::ConvexPolygon;
use ics_core::math::Pose2;
use ics_core::math::{unit2, Real};
use ics_robots::motion::{grasp_execution, Motion, Step};
use ics_robots::{
    analyze_cage, immobilizing_grasp, CageAnalysis, PlanOptions, RobotPlan, RobotsError,
};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// `ics robots ...`
#[derive(Subcommand, Debug)]
pub enum RobotsCommand {
    /// Immobilizing placement on three edges, δ*, orientation range and capture triangle (§5.2–5.3)
    Grasp(GraspArgs),
    /// Plan a manipulation from a start pose to a goal pose, optionally among obstacles (§5.4–5.5)
    Plan(PlanArgs),
}

/// Arguments of `ics robots grasp`.
#[derive(Args, Debug)]
pub struct GraspArgs {
    /// A built-in polygon (see `ics part list`) or a JSON file {"vertices": [[x,y],...]} (counter-clockwise)
    pub polygon: String,
    /// The three edges `a,b,c` (edge k runs from vertex k to vertex k+1); robot 0 touches edge a
    #[arg(long, default_value = "0,1,2")]
    pub edges: String,
    /// Robot radius, in the polygon's units
    #[arg(long)]
    pub robot_radius: Real,
    /// Direction (degrees, CCW from +x) along which robot 0 opens; default: the outward normal of edge a
    #[arg(long, allow_hyphen_values = true)]
    pub direction: Option<Real>,
    /// Pose of the polygon `x,y,θ` (θ in radians) mapping polygon coordinates to the world
    #[arg(long, default_value = "0,0,0", allow_hyphen_values = true)]
    pub pose: String,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write grasp.svg (Fig. 5.5) and curves.svg (Fig. 5.2) into DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
}

/// Arguments of `ics robots plan`.
#[derive(Args, Debug)]
pub struct PlanArgs {
    /// A built-in polygon (see `ics part list`) or a JSON file {"vertices": [[x,y],...]}
    pub polygon: String,
    /// Robot radius, in the polygon's units
    #[arg(long)]
    pub robot_radius: Real,
    /// Start pose `x,y,θ` (θ in radians)
    #[arg(long, allow_hyphen_values = true)]
    pub start: String,
    /// Goal pose `x,y,θ`
    #[arg(long, allow_hyphen_values = true)]
    pub goal: String,
    /// The three edges `a,b,c`; default: the triple whose weakest rotation is largest
    #[arg(long)]
    pub edges: Option<String>,
    /// Obstacles: a JSON file {"obstacles": [{"vertices": [[x,y],...]}, ...]} of convex polygons
    #[arg(long, value_name = "FILE")]
    pub obstacles: Option<PathBuf>,
    /// Planning opening as a fraction of each robot's capture δ, in (0, 1]
    #[arg(long, default_value_t = 0.8)]
    pub safety: Real,
    /// Clearance kept from obstacles beyond the robot radius (polygon units)
    #[arg(long, default_value_t = 1.0)]
    pub clearance: Real,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write an SVG picture of the plan (Figs. 5.12–5.13) to FILE
    #[arg(long, value_name = "FILE")]
    pub svg: Option<PathBuf>,
}

/// Dispatch.
pub fn run(c: RobotsCommand) -> anyhow::Result<()> {
    match c {
        RobotsCommand::Grasp(a) => run_grasp(a),
        RobotsCommand::Plan(a) => run_plan(a),
    }
}

fn user(e: RobotsError) -> anyhow::Error {
    anyhow::Error::new(InputError(e.to_string()))
}

fn parse_edges(s: &str) -> anyhow::Result<[usize; 3]> {
    let v: Vec<&str> = s.split(',').map(str::trim).collect();
    if v.len() != 3 {
        bad_input!("--edges: expected three edge indices a,b,c, got '{s}'");
    }
    let mut e = [0usize; 3];
    for (k, x) in v.iter().enumerate() {
        e[k] = match x.parse() {
            Ok(n) => n,
            Err(_) => bad_input!("--edges: '{x}' is not an edge index"),
        };
    }
    Ok(e)
}

fn parse_pose(s: &str, what: &str) -> anyhow::Result<Pose2> {
    let [x, y, th] = crate::cmd::parse_reals::<3>(s, what, "x,y,θ")?;
    Ok(Pose2::new(x, y, th))
}

fn check_radius(r: Real) -> anyhow::Result<()> {
    if !(r.is_finite() && r >= 0.0) {
        bad_input!("--robot-radius must be a finite non-negative number (got {r})");
    }
    Ok(())
}

/// `{theta, translation}`
pub fn pose_json(p: &Pose2) -> Value {
    json!({"theta": num(p.theta), "translation": v2(&p.translation)})
}

/// One plan step in the documented form.
pub fn step_json(s: &Step) -> Value {
    let mut v = json!({
        "robot": s.robot,
        "from": p2(&s.from),
        "to": p2(&s.to),
        "pose_after": s.pose_after.as_ref().map(pose_json),
    });
    match s.motion {
        Motion::Line => v["motion"] = json!("line"),
        Motion::Arc { center, angle } => {
            v["motion"] = json!("arc");
            v["center"] = p2(&center);
            v["angle"] = num(angle);
        }
    }
    v
}

/// The documented JSON of a grasp analysis.
pub fn grasp_json(name: &str, a: &CageAnalysis) -> Value {
    let g = &a.grasp;
    let ex = grasp_execution(a, a.delta_star);
    json!({
        "polygon": polygon_json(name, &g.polygon),
        "robot_radius": num(g.robot_radius),
        "edges": g.edges,
        "robots": g.robots().iter().map(p2).collect::<Vec<_>>(),
        "equilibrium_weights": g.weights.iter().map(|&w| num(w)).collect::<Vec<_>>(),
        "concurrency_point": p2(&g.pose.apply(&g.concurrency)),
        "pose": pose_json(&g.pose),
        "direction": v2(&a.direction),
        "delta_star": num(a.delta_star),
        "critical": {
            "robot": a.critical.robot,
            "against": a.critical.against,
            "edge_end": a.critical.end,
            "kind": if a.critical.interior { "curve_minimum" } else { "contact_curve_crossing" },
            "theta": num(a.critical.theta),
        },
        "theta_range": a.theta_range.iter().map(|&t| num(t)).collect::<Vec<_>>(),
        "capture_delta": num(a.capture_delta),
        "capture_triangle": a.capture.vertices.iter().map(p2).collect::<Vec<_>>(),
        "capture_gamma": num(a.capture.gamma),
        "execution": {
            "place": ex.place.iter().map(p2).collect::<Vec<_>>(),
            "push": step_json(&ex.push),
        },
    })
}

fn write_atomic(path: &Path, text: &str) -> anyhow::Result<()> {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "out.svg".into());
    let tmp = path.with_file_name(format!(".{name}.partial"));
    std::fs::write(&tmp, text)
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            anyhow::Error::new(InputError(format!("cannot write {}: {e}", path.display())))
        })
}

/// Analyze a grasp from CLI-style inputs (shared with the demo).
pub fn analyze(
    polygon: &ConvexPolygon,
    radius: Real,
    edges: [usize; 3],
    pose: Pose2,
    direction_deg: Option<Real>,
) -> Result<CageAnalysis, RobotsError> {
    let g = immobilizing_grasp(polygon, radius, edges, pose)?;
    let dir = match direction_deg {
        Some(d) => unit2(d.to_radians()),
        None => -g.world_normal(0),
    };
    analyze_cage(&g, dir)
}

fn run_grasp(a: GraspArgs) -> anyhow::Result<()> {
    check_radius(a.robot_radius)?;
    let edges = parse_edges(&a.edges)?;
    let pose = parse_pose(&a.pose, "pose")?;
    if let Some(d) = a.direction {
        if !d.is_finite() {
            bad_input!("--direction must be a finite angle in degrees");
        }
    }
    let (name, poly) = ics_io::load_polygon(&a.polygon)?;
    let an = analyze(&poly, a.robot_radius, edges, pose, a.direction).map_err(user)?;
    if let Some(dir) = &a.svg {
        std::fs::create_dir_all(dir).map_err(|e| {
            anyhow::Error::new(InputError(format!("cannot create {}: {e}", dir.display())))
        })?;
        write_atomic(
            &dir.join("grasp.svg"),
            &ics_viz::robots::grasp_svg(&an, &format!("{name}: edges {edges:?}")),
        )?;
        write_atomic(&dir.join("curves.svg"), &ics_viz::robots::curves_plot(&an))?;
    }
    if a.json {
        crate::json::print(&grasp_json(&name, &an));
        return Ok(());
    }
    let q = an.grasp.robots();
    println!(
        "{name}: robots of radius {} on edges {:?} at pose ({:.3}, {:.3}, {:.4} rad)",
        a.robot_radius, edges, pose.translation.x, pose.translation.y, pose.theta
    );
    for (i, c) in q.iter().enumerate() {
        println!("  robot {i}: ({:.4}, {:.4})", c.x, c.y);
    }
    println!(
        "  robot 0 opens along ({:.4}, {:.4}); δ* = {:.4} ({} of robot {} reaches the line of robot {})",
        an.direction.x,
        an.direction.y,
        an.delta_star,
        if an.critical.end == 0 { "the start of the edge" } else { "the end of the edge" },
        an.critical.robot,
        an.critical.against
    );
    println!(
        "  orientation range at δ*: [{:.4}, {:.4}] rad ({:.2}° wide)",
        an.theta_range[0],
        an.theta_range[1],
        (an.theta_range[1] - an.theta_range[0]).to_degrees()
    );
    let [c, x1, x2] = an.capture.vertices;
    println!(
        "  capture triangle I at δ = {:.4} (γ = {:.2}°): ({:.3}, {:.3}) ({:.3}, {:.3}) ({:.3}, {:.3})",
        an.capture_delta,
        an.capture.gamma.to_degrees(),
        c.x,
        c.y,
        x1.x,
        x1.y,
        x2.x,
        x2.y
    );
    if let Some(dir) = &a.svg {
        println!(
            "wrote {}/grasp.svg and {}/curves.svg",
            dir.display(),
            dir.display()
        );
    }
    Ok(())
}

/// The documented JSON of a plan.
pub fn plan_json(name: &str, p: &RobotPlan, obstacles: usize, seconds: Real) -> Value {
    let roles: Vec<Value> = p
        .capabilities
        .roles
        .iter()
        .map(|r| {
            json!({
                "robot": r.mover,
                "delta_star": num(r.analysis.delta_star),
                "capture_delta": num(r.analysis.capture_delta),
                "plan_delta": num(r.plan_delta),
                "max_rotation": {
                    "ccw": num(r.rotations[0][0].max_angle.max(r.rotations[1][0].max_angle)),
                    "cw": num(r.rotations[0][1].max_angle.max(r.rotations[1][1].max_angle)),
                },
                "cage_displacement": num(r.displacement),
            })
        })
        .collect();
    let immobilized = p.steps.iter().filter(|s| s.pose_after.is_some()).count();
    json!({
        "polygon": polygon_json(name, &p.grasp.polygon),
        "robot_radius": num(p.grasp.robot_radius),
        "edges": p.grasp.edges,
        "start": pose_json(&p.grasp.pose),
        "robots_start": p.robots_start.iter().map(p2).collect::<Vec<_>>(),
        "roles": roles,
        "steps": p.steps.iter().map(step_json).collect::<Vec<_>>(),
        "final_pose": pose_json(&p.final_pose),
        "robots_final": p.capabilities.robots_at(&p.final_pose).iter().map(p2).collect::<Vec<_>>(),
        "counts": {"steps": p.steps.len(), "immobilized_steps": immobilized, "obstacles": obstacles, "iterations": p.iterations},
        "seconds": num(seconds),
    })
}

fn run_plan(a: PlanArgs) -> anyhow::Result<()> {
    check_radius(a.robot_radius)?;
    let start = parse_pose(&a.start, "start")?;
    let goal = parse_pose(&a.goal, "goal")?;
    let edges = a.edges.as_deref().map(parse_edges).transpose()?;
    if !(a.safety > 0.0 && a.safety <= 1.0) {
        bad_input!("--safety must be in (0, 1] (got {})", a.safety);
    }
    if !(a.clearance.is_finite() && a.clearance >= 0.0) {
        bad_input!("--clearance must be a finite non-negative number");
    }
    let (name, poly) = ics_io::load_polygon(&a.polygon)?;
    let obstacles = match &a.obstacles {
        Some(f) => ics_io::load_obstacles_file(f)?,
        None => Vec::new(),
    };
    let opts = PlanOptions {
        edges,
        safety: a.safety,
        obstacles: obstacles.clone(),
        clearance: a.clearance,
        ..Default::default()
    };
    let t0 = Instant::now();
    let p = ics_robots::plan(&poly, a.robot_radius, start, goal, &opts).map_err(user)?;
    let secs = t0.elapsed().as_secs_f64();
    if let Some(f) = &a.svg {
        let title = format!("{name}: plan of {} steps", p.steps.len());
        write_atomic(f, &ics_viz::robots::plan_svg(&p, &obstacles, &title))?;
    }
    if a.json {
        crate::json::print(&plan_json(&name, &p, obstacles.len(), secs));
        return Ok(());
    }
    let arcs = p
        .steps
        .iter()
        .filter(|s| matches!(s.motion, Motion::Arc { .. }))
        .count();
    println!(
        "{name}: {} steps ({} arcs, {} lines) with robots of radius {} on edges {:?}, {:.3} s",
        p.steps.len(),
        arcs,
        p.steps.len() - arcs,
        a.robot_radius,
        p.grasp.edges,
        secs
    );
    println!(
        "  start ({:.3}, {:.3}, {:.4}) -> final ({:.6}, {:.6}, {:.6}); {} immobilized poses{}",
        start.translation.x,
        start.translation.y,
        start.theta,
        p.final_pose.translation.x,
        p.final_pose.translation.y,
        p.final_pose.theta,
        p.waypoints.len(),
        if obstacles.is_empty() {
            String::new()
        } else {
            format!(
                ", {} obstacles, {} potential-field iterations",
                obstacles.len(),
                p.iterations
            )
        }
    );
    for r in &p.capabilities.roles {
        println!(
            "  robot {} as mover: δ* {:.3}, capture δ {:.3}, planning δ {:.3}",
            r.mover, r.analysis.delta_star, r.analysis.capture_delta, r.plan_delta
        );
    }
    if let Some(f) = &a.svg {
        println!("wrote {}", f.display());
    }
    Ok(())
}
