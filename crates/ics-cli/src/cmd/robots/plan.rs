//! `ics robots plan` (thesis §5.4–5.5; among obstacles, the global path of
//! §6.4 by default).

use super::{load, load_obstacles, parse_edges, parse_pose, user};
use crate::bad_input;
use crate::out::OutDir;
use crate::outln;
use crate::progress::with_watch;
use clap::Args;
use ics_core::math::Real;
use ics_robots::motion::Motion;
use ics_robots::report::PlanReport;
use ics_robots::{ObstaclePlanner, PlanOptions};
use std::path::PathBuf;
use std::time::Instant;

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
    /// Among obstacles: `global` (the global path of §6.4, as `ics robots navigate`) or `potential` (the potential field of §5.5)
    #[arg(long, default_value_t = ObstaclePlanner::default())]
    pub planner: ObstaclePlanner,
    /// Planning opening as a fraction of each robot's capture δ, in (0, 1]
    #[arg(long, default_value_t = PlanOptions::default().safety)]
    pub safety: Real,
    /// Clearance kept from obstacles by the robots and every caged pose (polygon units); default 1% of the polygon's diameter
    #[arg(long)]
    pub clearance: Option<Real>,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write plan.svg (Figs. 5.12–5.13) into the folder DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    #[command(flatten)]
    pub quiet: crate::opts::QuietOpt,
}

pub fn run(a: PlanArgs) -> anyhow::Result<()> {
    let start = parse_pose(&a.start, "start")?;
    let goal = parse_pose(&a.goal, "goal")?;
    let edges = a.edges.as_deref().map(parse_edges).transpose()?;
    if !(a.safety > 0.0 && a.safety <= 1.0) {
        bad_input!("--safety must be in (0, 1] (got {})", a.safety);
    }
    if let Some(c) = a.clearance {
        if !(c.is_finite() && c >= 0.0) {
            bad_input!("--clearance must be a finite non-negative number (got {c})");
        }
    }
    let (name, poly) = load(&a.polygon, a.robot_radius)?;
    let obstacles = match &a.obstacles {
        Some(f) => load_obstacles(f)?,
        None => Vec::new(),
    };
    let svg = a.svg.as_deref().map(OutDir::prepare).transpose()?;
    let opts = PlanOptions {
        edges,
        safety: a.safety,
        obstacles: obstacles.clone(),
        clearance: a.clearance.unwrap_or(0.0),
        relative_clearance: if a.clearance.is_some() {
            0.0
        } else {
            PlanOptions::default().relative_clearance
        },
        obstacle_planner: a.planner,
        ..Default::default()
    };
    let t0 = Instant::now();
    let p = with_watch("robot plan", a.quiet.quiet, |w| {
        ics_robots::plan_watched(&poly, a.robot_radius, start, goal, &opts, w)
    })
    .map_err(user)?;
    let secs = t0.elapsed().as_secs_f64();
    let report = PlanReport::new(&name, &p, obstacles.len(), secs);
    if let Some(dir) = svg {
        let title = format!(
            "{}: plan of {} steps",
            crate::text::printable(&name),
            p.steps.len()
        );
        dir.write(
            "plan.svg",
            ics_viz::robots::plan_svg(&p, &obstacles, &title),
        )?;
        let path = dir.commit()?;
        if !a.json {
            outln!("wrote {}/plan.svg", path.display())?;
        }
    }
    if a.json {
        return crate::out::print_json("robots plan", &report);
    }
    let arcs = p
        .steps
        .iter()
        .filter(|s| matches!(s.motion, Motion::Arc { .. }))
        .count();
    outln!(
        "{}: {} steps ({} arcs, {} lines) with robots of radius {} on edges {:?}, {:.3} s",
        crate::text::printable(&name),
        p.steps.len(),
        arcs,
        p.steps.len() - arcs,
        a.robot_radius,
        p.grasp.edges,
        secs
    )?;
    outln!(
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
        } else if p.path.is_empty() {
            format!(
                ", {} obstacles, {} potential-field iterations",
                obstacles.len(),
                p.iterations
            )
        } else {
            format!(
                ", {} obstacles, global path of {} poses",
                obstacles.len(),
                p.path.len()
            )
        }
    )?;
    for r in &report.roles {
        outln!(
            "  robot {} as mover: δ* {:.3}, capture δ {:.3}, planning δ {:.3}, cage reach {:.3}",
            r.robot,
            r.delta_star,
            r.capture_delta,
            r.plan_delta,
            r.cage_displacement
        )?;
    }
    Ok(())
}
