//! `ics robots navigate` (thesis §6.4).

use super::{load, load_obstacles, parse_edges, parse_pose, user};
use crate::opts::QuietOpt;
use crate::out::OutDir;
use crate::progress::with_watch;
use crate::{bad_input, outln};
use clap::Args;
use ics_core::math::Real;
use ics_robots::clearance::ObstacleSet;
use ics_robots::navigate::{navigate_watched, NavigateOptions};
use ics_robots::report::NavigationReport;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `ics robots navigate`.
#[derive(Args, Debug)]
pub struct NavigateArgs {
    /// A built-in polygon (see `ics part list`) or a JSON file {"vertices": [[x,y],...]}
    pub polygon: String,
    /// Robot radius, in the polygon's units
    #[arg(long)]
    pub robot_radius: Real,
    /// Obstacles: a JSON file {"obstacles": [{"vertices": [[x,y],...]}, ...]} of convex polygons
    #[arg(long, value_name = "FILE")]
    pub obstacles: PathBuf,
    /// Start pose `x,y,θ` (θ in radians)
    #[arg(long, allow_hyphen_values = true)]
    pub start: String,
    /// Goal pose `x,y,θ`
    #[arg(long, allow_hyphen_values = true)]
    pub goal: String,
    /// The three edges `a,b,c`; default: the triple with the largest capture discs
    #[arg(long)]
    pub edges: Option<String>,
    /// ε: the global path is planned for the polygon grown by the robot diameter plus ε × its diameter
    #[arg(long, default_value_t = NavigateOptions::default().epsilon)]
    pub epsilon: Real,
    /// Seed of the global planner (RRT-Connect)
    #[arg(long, default_value_t = NavigateOptions::default().global.seed)]
    pub seed: u64,
    /// Samples of the global planner before it reports no path
    #[arg(long, default_value_t = NavigateOptions::default().global.max_samples)]
    pub max_samples: usize,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write navigation.svg and micads.svg into the folder DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    #[command(flatten)]
    pub quiet: QuietOpt,
}

pub fn run(a: NavigateArgs) -> anyhow::Result<()> {
    let start = parse_pose(&a.start, "start")?;
    let goal = parse_pose(&a.goal, "goal")?;
    let edges = a.edges.as_deref().map(parse_edges).transpose()?;
    if !(a.epsilon.is_finite() && a.epsilon > 0.0) {
        bad_input!("--epsilon must be a positive number (got {})", a.epsilon);
    }
    if a.max_samples == 0 {
        bad_input!("--max-samples must be at least 1");
    }
    let (name, poly) = load(&a.polygon, a.robot_radius)?;
    let obstacles = load_obstacles(&a.obstacles)?;
    let svg = a.svg.as_deref().map(OutDir::prepare).transpose()?;
    let mut opts = NavigateOptions {
        edges,
        epsilon: a.epsilon,
        ..Default::default()
    };
    opts.global.seed = a.seed;
    opts.global.max_samples = a.max_samples;
    let t0 = Instant::now();
    let set = ObstacleSet::new(obstacles.clone());
    let nav = with_watch("navigation (path, then following)", a.quiet.quiet, |w| {
        navigate_watched(&poly, a.robot_radius, &set, start, goal, &opts, w)
    })
    .map_err(user)?;
    let report = NavigationReport::navigation(
        &name,
        &nav,
        (obstacles.len(), set.edge_count()),
        t0.elapsed().as_secs_f64(),
    );
    if let Some(dir) = svg {
        let title = format!(
            "{}: navigation among {} obstacles",
            crate::text::printable(&name),
            obstacles.len()
        );
        let f = &nav.following;
        dir.write(
            "navigation.svg",
            ics_viz::robots_ch6::navigation_svg(
                &nav.micad,
                &nav.path,
                &f.robots_start,
                &f.steps,
                &obstacles,
                &title,
            ),
        )?;
        dir.write(
            "micads.svg",
            ics_viz::robots_ch6::micad_svg(
                &nav.micad,
                &format!("MICaDs of edges {:?}", nav.micad.edges),
            ),
        )?;
        let p = dir.commit()?;
        if !a.json {
            outln!("wrote {}/navigation.svg and micads.svg", p.display())?;
        }
    }
    if a.json {
        return crate::out::print_json("robots navigate", &report);
    }
    outln!(
        "{}: {} groups of simultaneous robot motions, global path of {} poses among {} obstacles ({} edges), MICaD radius {:.4} on edges {:?}, {:.3} s",
        crate::text::printable(&name),
        report.counts.groups,
        report.counts.path_poses,
        report.counts.obstacles,
        report.counts.obstacle_edges,
        nav.micad.radius,
        nav.micad.edges,
        report.seconds
    )?;
    outln!(
        "  final pose ({:.6}, {:.6}, {:.6}), immobilized; {} steps halved by CLEAR, {} accepted by the disc envelope, {} corner envelopes",
        nav.following.final_pose.translation.x,
        nav.following.final_pose.translation.y,
        nav.following.final_pose.theta,
        report.counts.halvings,
        report.counts.disc_accepts,
        report.counts.corner_envelopes
    )?;
    Ok(())
}
