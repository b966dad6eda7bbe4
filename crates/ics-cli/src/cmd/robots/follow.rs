//! `ics robots follow` (thesis §6.3).

use super::{load, parse_edges, user};
use crate::out::OutDir;
use crate::{bad_input, no_solution, outln};
use clap::Args;
use ics_core::math::Real;
use ics_robots::follow::{follow, FollowOptions, PosePath};
use ics_robots::micad::{best_micad, micad};
use ics_robots::report::{polygon_radius, NavigationReport, PathFile};
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `ics robots follow`.
#[derive(Args, Debug)]
pub struct FollowArgs {
    /// A built-in polygon (see `ics part list`) or a JSON file {"vertices": [[x,y],...]}
    pub polygon: String,
    /// Robot radius, in the polygon's units
    #[arg(long)]
    pub robot_radius: Real,
    /// The path: a JSON file {"path": [{"theta": θ, "translation": [x, y]}, ...]} (the `path` of `ics robots navigate --json` works) or a bare array of such poses
    #[arg(long, value_name = "FILE")]
    pub path: PathBuf,
    /// The three edges `a,b,c`; default: the triple with the largest capture discs
    #[arg(long)]
    pub edges: Option<String>,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write follow.svg and micads.svg into the folder DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
}

pub fn run(a: FollowArgs) -> anyhow::Result<()> {
    let edges = a.edges.as_deref().map(parse_edges).transpose()?;
    let (name, poly) = load(&a.polygon, a.robot_radius)?;
    let shown = a.path.display().to_string();
    let bytes = match std::fs::read(&a.path) {
        Ok(b) => b,
        Err(e) => bad_input!("{shown}: cannot read the path file: {e}"),
    };
    let poses = match serde_json::from_slice::<PathFile>(&bytes) {
        Ok(p) => p.poses(),
        Err(e) => bad_input!("{shown}: not a path of poses ({{\"path\": [{{\"theta\": θ, \"translation\": [x, y]}}, ...]}}): {e}"),
    };
    if poses.is_empty() {
        bad_input!("{shown}: the path has no pose");
    }
    let path = match PosePath::new(poses, polygon_radius(&poly)) {
        Ok(p) => p,
        Err(e) => bad_input!("{shown}: {e}"),
    };
    let svg = a.svg.as_deref().map(OutDir::prepare).transpose()?;
    let t0 = Instant::now();
    let m = match edges {
        Some(e) => micad(&poly, a.robot_radius, e).map_err(user)?,
        None => match best_micad(&poly, a.robot_radius) {
            Some(m) => m,
            None => no_solution!("no edge triple of {name} has capture discs"),
        },
    };
    let f = follow(&m, &path, &FollowOptions::default(), &mut |_| true).map_err(user)?;
    let report = NavigationReport::follow(
        &name,
        &m,
        &path.poses,
        &f,
        (0, 0),
        t0.elapsed().as_secs_f64(),
    );
    if let Some(dir) = svg {
        let title = format!(
            "{}: following a path of {} poses",
            crate::text::printable(&name),
            path.poses.len()
        );
        dir.write(
            "follow.svg",
            ics_viz::robots_ch6::navigation_svg(
                &m,
                &path.poses,
                &f.robots_start,
                &f.steps,
                &[],
                &title,
            ),
        )?;
        dir.write(
            "micads.svg",
            ics_viz::robots_ch6::micad_svg(&m, &format!("MICaDs of edges {:?}", m.edges)),
        )?;
        let p = dir.commit()?;
        if !a.json {
            outln!("wrote {}/follow.svg and micads.svg", p.display())?;
        }
    }
    if a.json {
        return crate::out::print_json("robots follow", &report);
    }
    outln!(
        "{}: {} groups of simultaneous robot motions along a path of {} poses (length {:.4}), MICaD radius {:.4} on edges {:?}, {:.3} s",
        crate::text::printable(&name),
        report.counts.groups,
        report.counts.path_poses,
        path.length(),
        m.radius,
        m.edges,
        report.seconds
    )?;
    outln!(
        "  final pose ({:.6}, {:.6}, {:.6}), immobilized",
        f.final_pose.translation.x,
        f.final_pose.translation.y,
        f.final_pose.theta
    )?;
    Ok(())
}
