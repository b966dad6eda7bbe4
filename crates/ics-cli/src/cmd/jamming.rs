//! `ics jamming POLYGON ...` and `ics jamming four-robots POLYGON ...`:
//! jamming of push grasps under Coulomb friction (thesis ch. 7).

use crate::bad_input;
use crate::error::InputError;
use crate::no_solution;
use crate::out::{print_json, write_stdout, OutDir};
use clap::{Args, Subcommand};
use ics_core::math::{Pose2, Real};
use ics_friction::four;
use ics_friction::report::{FourRobotReport, JammingReport};
use ics_friction::sweep::{self, SweepParameter};
use ics_friction::{FrictionError, JammingProblem, JammingSetting, Method, Parameter};
use std::path::PathBuf;
use std::time::Instant;

/// `ics jamming`: the jamming range of a push grasp (§7.3), sweeps (§7.4),
/// or the four-robot strategy (§7.5).
#[derive(Args, Debug)]
#[command(args_conflicts_with_subcommands = true, subcommand_negates_reqs = true)]
pub struct JammingArgs {
    #[command(subcommand)]
    command: Option<Box<JammingCommand>>,
    #[command(flatten)]
    range: Box<RangeArgs>,
}

#[derive(Subcommand, Debug)]
enum JammingCommand {
    /// Two pushers near the ends of the grasped edge: jam-free check, search over placements, plan (§7.5)
    FourRobots(FourArgs),
}

/// The push grasp (shared by both forms).
#[derive(Args, Debug)]
struct SettingArgs {
    /// A built-in polygon (see `ics part list`) or a JSON file {"vertices": [[x,y],...]} (counter-clockwise)
    #[arg(required = true)]
    polygon: Option<String>,
    /// Half-angle of the friction cones at the robot contacts, in degrees, in [0, 90)
    #[arg(long, required = true, allow_hyphen_values = true, value_name = "DEG")]
    friction_angle: Option<Real>,
    /// The three edges `a,b,c` of the ch. 5 grasp (edge k runs from vertex k to vertex k+1); robot 0 pushes edge a
    #[arg(long, default_value = "0,1,2")]
    edges: String,
    /// Push direction of robot 0 in degrees, absolute in the polygon frame; default: the inward normal of edge a (§7.3.1)
    #[arg(long, allow_hyphen_values = true, value_name = "DEG")]
    direction: Option<Real>,
    /// Robot radius, in the polygon's units (0: the point robots of §7.3)
    #[arg(
        long,
        default_value_t = 0.0,
        allow_hyphen_values = true,
        value_name = "r"
    )]
    robot_radius: Real,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    json: bool,
    /// Write pictures (and, with --sweep, the data as JSON and CSV) into the folder DIR
    #[arg(long, value_name = "DIR")]
    svg: Option<PathBuf>,
}

#[derive(Args, Debug)]
struct RangeArgs {
    #[command(flatten)]
    setting: SettingArgs,
    /// Friction against the supporting plane: the ratio F/W of the pushing force to the largest support friction (§7.3.3; LP)
    #[arg(long, value_name = "F/W", allow_hyphen_values = true)]
    force_ratio: Option<Real>,
    /// Sides of the n-gon replacing the support's friction disc (with --force-ratio)
    #[arg(long, value_name = "N")]
    polygon_sides: Option<usize>,
    /// Sweep a parameter (§7.4): direction (degrees), radius, or force-ratio
    #[arg(long, value_name = "direction|radius|force-ratio")]
    sweep: Option<SweepParameter>,
    /// Sweep start (default: direction −30° from the base, radius 0, F/W 0.25)
    #[arg(long, allow_hyphen_values = true, value_name = "A")]
    from: Option<Real>,
    /// Sweep end (default: direction +30°, radius 0.2 × the polygon's diameter, F/W 20)
    #[arg(long, allow_hyphen_values = true, value_name = "B")]
    to: Option<Real>,
    /// Sweep points
    #[arg(long, default_value_t = ics_friction::sweep::DEFAULT_STEPS, value_name = "N")]
    steps: usize,
    #[command(flatten)]
    quiet: crate::opts::QuietOpt,
}

#[derive(Args, Debug)]
struct FourArgs {
    #[command(flatten)]
    setting: SettingArgs,
    /// Check this placement `t1,t2` (fractions of edge a, on either side of the grasp's foot) and plan with it when jam-free
    #[arg(long, value_name = "t1,t2")]
    pushers: Option<String>,
    /// Placements searched per side of the foot
    #[arg(long, default_value_t = ics_friction::four::DEFAULT_GRID, value_name = "N")]
    grid: usize,
    /// Start opening of the pushers as a fraction of the four-robot cage opening, in (0, 1]
    #[arg(long, default_value_t = ics_friction::four::DEFAULT_START_FRACTION, value_name = "f")]
    start_fraction: Real,
    /// Pose `x,y,θ` (θ in radians) at which the plan leaves the polygon immobilized
    #[arg(long, default_value = "0,0,0", allow_hyphen_values = true)]
    pose: String,
    #[command(flatten)]
    quiet: crate::opts::QuietOpt,
}

/// Dispatch.
pub fn run(a: JammingArgs) -> anyhow::Result<()> {
    match a.command.map(|c| *c) {
        Some(JammingCommand::FourRobots(f)) => run_four(f),
        None => run_range(*a.range),
    }
}

fn flag(p: Parameter) -> &'static str {
    match p {
        Parameter::FrictionAngle => "--friction-angle",
        Parameter::Edges | Parameter::Robots => "--edges",
        Parameter::RobotRadius => "--robot-radius",
        Parameter::Direction => "--direction",
        Parameter::ForceRatio | Parameter::PressureCentre => "--force-ratio",
        Parameter::PolygonSides => "--polygon-sides",
        Parameter::Sweep => "--sweep/--from/--to/--steps",
        Parameter::Placement => "--pushers/--grid/--start-fraction",
        Parameter::Other => "input",
    }
}

/// Library errors about a parameter are bad input naming the flag (exit 2).
fn user(e: FrictionError) -> anyhow::Error {
    match e.parameter() {
        Some(p) => anyhow::Error::new(InputError(format!("{}: {e}", flag(p)))),
        None => anyhow::Error::new(e),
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

/// Parse and validate the setting flags; loads the polygon.
fn setting(a: &SettingArgs) -> anyhow::Result<(String, JammingSetting)> {
    let fa = a.friction_angle.expect("required by clap");
    if !(fa.is_finite() && (0.0..90.0).contains(&fa)) {
        bad_input!("--friction-angle: must be in [0, 90) degrees (got {fa})");
    }
    if !(a.robot_radius.is_finite() && a.robot_radius >= 0.0) {
        bad_input!(
            "--robot-radius: must be a finite non-negative number (got {})",
            a.robot_radius
        );
    }
    if let Some(d) = a.direction {
        if !d.is_finite() {
            bad_input!("--direction: must be a finite angle in degrees (got {d})");
        }
    }
    let edges = parse_edges(&a.edges)?;
    let (name, poly) = ics_io::load_polygon(a.polygon.as_deref().expect("required by clap"))?;
    let mut s = JammingSetting::new(&poly, edges, a.robot_radius, fa.to_radians()).map_err(user)?;
    if let Some(d) = a.direction {
        s = s.with_direction(d.to_radians());
    }
    s.validate().map_err(user)?;
    Ok((name, s))
}

fn deg(x: Real) -> String {
    format!("{:.3}°", x.to_degrees())
}

fn method_name(m: Method) -> &'static str {
    match m {
        Method::ClosedForm => "closed form",
        Method::Quartic => "quartic of §7.3.2",
        Method::Lp => "LP and bisection",
    }
}

fn run_range(a: RangeArgs) -> anyhow::Result<()> {
    let (name, mut s) = setting(&a.setting)?;
    if let Some(f) = a.force_ratio {
        if !(f.is_finite() && f > 0.0) {
            bad_input!("--force-ratio: must be a positive number (got {f})");
        }
        s = s.with_force_ratio(f);
    }
    if let Some(n) = a.polygon_sides {
        match s.support.as_mut() {
            Some(sup) => sup.polygon_sides = n,
            None => bad_input!("--polygon-sides: only used with --force-ratio"),
        }
    }
    s.validate().map_err(user)?;
    if a.sweep.is_none() && (a.from.is_some() || a.to.is_some()) {
        bad_input!("--from/--to: only used with --sweep");
    }
    let values = match a.sweep {
        None => None,
        Some(p) => {
            let (from, to) = match p {
                SweepParameter::Direction => (
                    a.from
                        .map(Real::to_radians)
                        .unwrap_or(s.direction - 30f64.to_radians()),
                    a.to.map(Real::to_radians)
                        .unwrap_or(s.direction + 30f64.to_radians()),
                ),
                SweepParameter::Radius => (
                    a.from.unwrap_or(0.0),
                    a.to.unwrap_or(0.2 * s.polygon.diameter()),
                ),
                SweepParameter::ForceRatio => (a.from.unwrap_or(0.25), a.to.unwrap_or(20.0)),
            };
            if p == SweepParameter::Radius && from.min(to) < 0.0 {
                bad_input!(
                    "--from/--to: a radius sweep needs non-negative radii (got {from} to {to})"
                );
            }
            if p == SweepParameter::ForceRatio && from.min(to) <= 0.0 {
                bad_input!(
                    "--from/--to: a force-ratio sweep needs positive ratios (got {from} to {to})"
                );
            }
            Some((p, sweep::values(from, to, a.steps).map_err(user)?))
        }
    };
    let dir = a.setting.svg.as_deref().map(OutDir::prepare).transpose()?;
    let t0 = Instant::now();
    let problem = JammingProblem::new(&s).map_err(user)?;
    let range = problem.range().map_err(user)?;
    let mut report = JammingReport::new(&name, &s, range);
    if let Some((p, v)) = &values {
        let bar = crate::progress::Progress::new(v.len() as u64, "sweep", a.quiet.quiet);
        report.sweep = sweep::sweep_with_progress(&s, *p, v, &mut |done, _| bar.set(done as u64))
            .map_err(user)?;
        bar.finish();
        report.sweep_parameter = Some(*p);
        report.counts.sweep_rows = report.sweep.len();
    }
    report.seconds = t0.elapsed().as_secs_f64();
    if let Some(dir) = dir {
        let title = format!("{name}: jamming range, edges {:?}", s.edges);
        dir.write(
            "jamming.svg",
            ics_viz::friction::range_svg(&problem, &range, &title).as_bytes(),
        )?;
        if let Some(p) = report.sweep_parameter {
            let title = format!("{name}: jamming range against {p}");
            let svg =
                ics_viz::friction::sweep_plot(&report.sweep, p, &title, Some(s.friction_angle));
            dir.write("sweep.svg", svg.as_bytes())?;
            dir.write("sweep.csv", sweep::csv(&report.sweep).as_bytes())?;
            let doc = ics_core::output::Document::new("jamming", &report);
            dir.write(
                "sweep.json",
                ics_core::output::to_string_pretty(&doc)?.as_bytes(),
            )?;
        }
        dir.commit()?;
    }
    if a.setting.json {
        return print_json("jamming", &report);
    }
    let q = s.robots;
    let shown = crate::text::printable(&name);
    let mut t = format!(
        "{shown}: edges {:?}, robots of radius {} at ({:.4}, {:.4}) ({:.4}, {:.4}) ({:.4}, {:.4}), push direction {}, α_f = {}\n",
        s.edges, s.robot_radius, q[0].x, q[0].y, q[1].x, q[1].y, q[2].x, q[2].y, deg(s.direction), deg(s.friction_angle)
    );
    t += &format!(
        "  jamming range [θ′, θ″] = [{}, {}] ({})\n",
        deg(range.theta_cw),
        deg(range.theta_ccw),
        method_name(range.method)
    );
    if let Some(r) = range.ics_range {
        t += &format!(
            "  maximum ICS orientation range [{}, {}]{}\n",
            deg(r[0]),
            deg(r[1]),
            if range.saturated.cw || range.saturated.ccw {
                " (reached: every reachable orientation on that side can jam)"
            } else {
                ""
            }
        );
    }
    if !(range.rule.side_exact(0) && range.rule.side_exact(1)) && s.friction_angle > 0.0 {
        t += &format!(
            "  the thesis's rule (cone edges on one side meet) gives [{}, {}], an inner bound here (docs/theory.md)\n",
            deg(range.rule_bounds[0]),
            deg(range.rule_bounds[1])
        );
    }
    if let Some(b) = range.bracket {
        t += &format!(
            "  bisection from the W = 0 range [{}, {}] toward the ICS range; inscribed {}-gon gives [{}, {}]; error bound {:.2e} rad; {} LPs\n",
            deg(b.inner[0]),
            deg(b.inner[1]),
            b.polygon_sides,
            deg(b.inscribed[0]),
            deg(b.inscribed[1]),
            b.error_bound,
            b.lp_solves
        );
    }
    if let Some(p) = report.sweep_parameter {
        t += &format!(
            "  sweep over {p}: {} rows (use --json or --svg for the data)\n",
            report.sweep.len()
        );
    }
    if let Some(d) = &a.setting.svg {
        t += &format!("wrote {}\n", d.display());
    }
    write_stdout(&t)
}

fn parse_pair(s: &str) -> anyhow::Result<[Real; 2]> {
    crate::opts::parse_reals::<2>(s, "pushers", "t1,t2")
}

fn run_four(a: FourArgs) -> anyhow::Result<()> {
    let (name, s) = setting(&a.setting)?;
    let pushers = a.pushers.as_deref().map(parse_pair).transpose()?;
    if !(1..=200).contains(&a.grid) {
        bad_input!("--grid: must be 1 to 200 (got {})", a.grid);
    }
    if !(a.start_fraction > 0.0 && a.start_fraction <= 1.0) {
        bad_input!(
            "--start-fraction: must be in (0, 1] (got {})",
            a.start_fraction
        );
    }
    let [x, y, th] = crate::opts::parse_reals::<3>(&a.pose, "pose", "x,y,θ")?;
    let pose = Pose2::new(x, y, th);
    if let Some([t1, t2]) = pushers {
        // Validate the placement before anything is computed or written.
        let tc = four::foot_fraction(&s);
        if !(t1 > 0.0 && t1 < tc && tc < t2 && t2 < 1.0) {
            bad_input!("--pushers: need 0 < t1 < {tc:.6} < t2 < 1 (fractions of edge {}, {tc:.6} being the grasp's foot), got {t1},{t2}", s.edges[0]);
        }
    }
    let dir = a.setting.svg.as_deref().map(OutDir::prepare).transpose()?;
    let report = crate::progress::with_watch("four-robot placements", a.quiet.quiet, |w| {
        FourRobotReport::compute_watched(&name, &s, pushers, a.grid, a.start_fraction, pose, w)
    })
    .map_err(user)?;
    if let Some(dir) = dir {
        if let (Some(c), Some(p)) = (report.chosen(), &report.plan) {
            let title = format!("{name}: four-robot push grasp, edges {:?}", s.edges);
            let svg = ics_viz::friction::four_svg(
                &s.polygon,
                s.robot_radius,
                s.friction_angle,
                c,
                p,
                &title,
            );
            dir.write("four-robots.svg", svg.as_bytes())?;
        }
        let doc = ics_core::output::Document::new("jamming four-robots", &report);
        dir.write(
            "four-robots.json",
            ics_core::output::to_string_pretty(&doc)?.as_bytes(),
        )?;
        dir.commit()?;
    }
    if a.setting.json {
        print_json("jamming four-robots", &report)?;
    } else {
        let shown = crate::text::printable(&name);
        let mut t = format!(
            "{shown}: four-robot push on edge {} (foot at {:.4} of the edge), α_f = {}: {} of {} placements jam-free; largest jam-free friction angle {}\n",
            s.edges[0],
            report.foot_fraction,
            deg(s.friction_angle),
            report.counts.jam_free,
            report.counts.placements,
            deg(report.search.max_friction_angle)
        );
        if let Some(c) = &report.check {
            t += &format!(
                "  placement {:.4},{:.4}: {} (cage opening {}, jam-free up to {}, {} jam intervals)\n",
                c.pushers[0],
                c.pushers[1],
                if c.jam_free { "jam-free" } else { "can jam" },
                c.cage.map_or("none".into(), |g| format!("{:.4}", g.opening)),
                deg(c.max_friction_angle),
                c.jams.len()
            );
        }
        if let Some(p) = &report.plan {
            t += &format!(
                "  plan: pushers at {:.4},{:.4} start {:.4} out and translate together; the polygon ends immobilized at ({:.3}, {:.3}, {:.4})\n",
                p.pushers[0], p.pushers[1], report.check.as_ref().map_or_else(|| report.search.best.map_or(0.0, |i| report.search.placements[i].start_opening), |c| c.start_opening),
                p.final_pose.translation.x, p.final_pose.translation.y, p.final_pose.theta
            );
        }
        if let Some(d) = &a.setting.svg {
            t += &format!("wrote {}\n", d.display());
        }
        write_stdout(&t)?;
    }
    if report.plan.is_none() {
        no_solution!(
            "no jam-free placement for friction angle {} (the largest friction angle for which some placement is jam-free is {})",
            deg(s.friction_angle),
            deg(report.search.max_friction_angle)
        );
    }
    Ok(())
}
