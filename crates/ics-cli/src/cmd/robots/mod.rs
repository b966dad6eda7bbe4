//! `ics robots grasp|plan|micad|follow|navigate`: three disc robots caging
//! and manipulating a polygon (thesis ch. 5–6). Each subcommand parses its
//! arguments, calls `ics_robots` and prints the typed result.

mod follow;
mod grasp;
mod micad;
mod navigate;
mod plan;

use crate::bad_input;
use crate::error::{InputError, NoSolution};
use clap::Subcommand;
use ics_core::math::{Pose2, Real};
use ics_robots::RobotsError;

/// `ics robots ...`
#[derive(Subcommand, Debug)]
pub enum RobotsCommand {
    /// Immobilizing placement on three edges, δ*, orientation range and capture triangle (§5.2–5.3)
    Grasp(grasp::GraspArgs),
    /// Plan a manipulation from a start pose to a goal pose, optionally among obstacles (§5.4–5.5)
    Plan(plan::PlanArgs),
    /// Maximum independent capture discs of three edges, or of every edge triple (§6.2)
    Micad(micad::MicadArgs),
    /// Follow a path of poses with the capture discs, the robots moving together (§6.3)
    Follow(follow::FollowArgs),
    /// Navigate among obstacles: global path of the grown polygon, followed with CLEAR (§6.4)
    Navigate(navigate::NavigateArgs),
}

/// Dispatch.
pub fn run(c: RobotsCommand) -> anyhow::Result<()> {
    match c {
        RobotsCommand::Grasp(a) => grasp::run(a),
        RobotsCommand::Plan(a) => plan::run(a),
        RobotsCommand::Micad(a) => micad::run(a),
        RobotsCommand::Follow(a) => follow::run(a),
        RobotsCommand::Navigate(a) => navigate::run(a),
    }
}

/// A library error as the CLI's: "no plan" exits 3, the rest are bad input
/// (exit 2).
fn user(e: RobotsError) -> anyhow::Error {
    match e {
        RobotsError::NoPlan(_) => anyhow::Error::new(NoSolution(e.to_string())),
        _ => anyhow::Error::new(InputError(e.to_string())),
    }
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

fn parse_pose(s: &str, flag: &str) -> anyhow::Result<Pose2> {
    let [x, y, th] = crate::opts::parse_reals::<3>(s, flag, "x,y,θ")?;
    Ok(Pose2::new(x, y, th))
}

fn check_radius(r: Real) -> anyhow::Result<()> {
    if !(r.is_finite() && r >= 0.0) {
        bad_input!("--robot-radius must be a finite non-negative number (got {r})");
    }
    Ok(())
}

/// The polygon of a command, with the robot radius checked against it.
fn load(spec: &str, radius: Real) -> anyhow::Result<(String, ics_core::geometry::ConvexPolygon)> {
    check_radius(radius)?;
    let (name, poly) = ics_io::load_polygon(spec)?;
    Ok((name, poly))
}

/// The obstacles of `--obstacles FILE` (exit 2 naming the file).
fn load_obstacles(f: &std::path::Path) -> anyhow::Result<Vec<ics_core::geometry::ConvexPolygon>> {
    Ok(ics_io::load_obstacles_file(f)?)
}
