//! `ics robots grasp` (thesis §5.2–5.3).

use super::{load, parse_edges, parse_pose, user};
use crate::bad_input;
use crate::out::OutDir;
use crate::outln;
use clap::Args;
use ics_core::math::{unit2, Real};
use ics_robots::cage::analyze_local;
use ics_robots::report::GraspReport;
use std::path::PathBuf;
use std::time::Instant;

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
    /// Write grasp.svg (Fig. 5.5) and curves.svg (Fig. 5.2) into the folder DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
}

pub fn run(a: GraspArgs) -> anyhow::Result<()> {
    let edges = parse_edges(&a.edges)?;
    let pose = parse_pose(&a.pose, "pose")?;
    if let Some(d) = a.direction {
        if !d.is_finite() {
            bad_input!("--direction must be a finite angle in degrees");
        }
    }
    let (name, poly) = load(&a.polygon, a.robot_radius)?;
    let svg = a.svg.as_deref().map(OutDir::prepare).transpose()?;
    let t0 = Instant::now();
    // In the polygon's frame (accurate at any pose), then placed.
    let an = analyze_local(
        &poly,
        a.robot_radius,
        edges,
        &pose,
        a.direction.map(|d| unit2(d.to_radians())),
    )
    .map_err(user)?;
    let report = GraspReport::new(&name, &an, &pose, t0.elapsed().as_secs_f64());
    if let Some(dir) = svg {
        let world =
            ics_robots::analyze_cage(&an.grasp.at_pose(pose), pose.apply_vector(&an.direction))
                .map_err(user)?;
        dir.write(
            "grasp.svg",
            ics_viz::robots::grasp_svg(&world, &format!("{name}: edges {edges:?}")),
        )?;
        dir.write("curves.svg", ics_viz::robots::curves_plot(&world))?;
        let path = dir.commit()?;
        if !a.json {
            outln!("wrote {}/grasp.svg and curves.svg", path.display())?;
        }
    }
    if a.json {
        return crate::out::print_json("robots grasp", &report);
    }
    let name = crate::text::printable(&name);
    outln!(
        "{name}: robots of radius {} on edges {:?} at pose ({:.3}, {:.3}, {:.4} rad)",
        a.robot_radius,
        edges,
        pose.translation.x,
        pose.translation.y,
        pose.theta
    )?;
    for (i, c) in report.immobilizing.iter().enumerate() {
        outln!("  robot {i}: ({:.4}, {:.4})", c[0], c[1])?;
    }
    outln!(
        "  robot 0 opens along ({:.4}, {:.4}); δ* = {:.4} ({} of robot {} reaches the line of robot {})",
        report.direction[0],
        report.direction[1],
        report.delta_star,
        if report.critical.edge_end == 0 { "the start of the edge" } else { "the end of the edge" },
        report.critical.robot,
        report.critical.against
    )?;
    outln!(
        "  orientation range at δ*: [{:.4}, {:.4}] rad ({:.2}° wide)",
        report.theta_range[0],
        report.theta_range[1],
        (report.theta_range[1] - report.theta_range[0]).to_degrees()
    )?;
    let [c, x1, x2] = report.capture_triangle;
    outln!(
        "  capture triangle I at δ = {:.4} (γ = {:.2}°): ({:.3}, {:.3}) ({:.3}, {:.3}) ({:.3}, {:.3})",
        report.capture_delta,
        report.capture_gamma.to_degrees(),
        c[0],
        c[1],
        x1[0],
        x1[1],
        x2[0],
        x2[1]
    )?;
    Ok(())
}
