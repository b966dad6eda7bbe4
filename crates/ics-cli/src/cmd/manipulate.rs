//! `ics manipulate`: in-hand manipulation plans (thesis §4.4, §4.5).

use crate::opts::{parse_reals, GripperOpts, QuietOpt};
use crate::out::OutDir;
use crate::progress::Progress;
use crate::{bad_input, no_solution, outln};
use clap::Args;
use ics_gripper::{
    face_quadruples, EndpointReport, IcsModel, ManipulationOptions, ManipulationReport, PlanError,
    PlanStep, Planner, Planning, PlanningGraph, Request, StepKind,
};
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `ics manipulate`.
#[derive(Args, Debug)]
pub struct ManipulateArgs {
    /// A built-in solid (see `ics part list`) or a .off/.obj/.stl/.json file; it must be convex
    pub part: String,
    #[command(flatten)]
    pub gripper: GripperOpts,
    /// Start: `x,y,θ` (plate position of the bottom face's frame origin, below the centroid, and
    /// its rotation in radians; the nearest immobilizing configuration is used) or `node:ID`
    #[arg(long, allow_hyphen_values = true)]
    pub from: String,
    /// Goal, in the same form as --from
    #[arg(long, allow_hyphen_values = true)]
    pub to: String,
    /// Only consider configurations resting on this face (for `x,y,θ` poses)
    #[arg(long)]
    pub bottom_face: Option<usize>,
    /// Planner: icsu (pin triples with continuous heights, §4.5) or discrete (§4.4.2)
    #[arg(long, default_value_t = ManipulationOptions::default().planner)]
    pub planner: Planner,
    /// ICS regions: exact (the part's full geometry with pin shafts, certified) or thesis (§4.4.1)
    #[arg(long, default_value_t = ManipulationOptions::default().ics)]
    pub ics: IcsModel,
    /// Fraction of every opening span δ* − δ₀ kept in reserve, in [0, 1)
    #[arg(long, default_value_t = ManipulationOptions::default().margin)]
    pub margin: f64,
    /// No caged moves (ICSU planner)
    #[arg(long)]
    pub no_cages: bool,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write pictures of the plan (a strip of its steps, the goal's ICS) into the folder DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    #[command(flatten)]
    pub quiet: QuietOpt,
}

fn parse_request(s: &str, flag: &str, bottom_face: Option<usize>) -> anyhow::Result<Request> {
    if let Some(id) = s.strip_prefix("node:") {
        return match id.trim().parse::<usize>() {
            Ok(n) => Ok(Request::Node(n)),
            Err(_) => bad_input!("--{flag}: '{s}' is not node:ID with an integer ID"),
        };
    }
    let [x, y, theta] = parse_reals::<3>(s, flag, "x,y,θ or node:ID")?;
    Ok(Request::Pose {
        x,
        y,
        theta,
        bottom_face,
    })
}

pub fn run(a: ManipulateArgs) -> anyhow::Result<()> {
    let params = a.gripper.params()?;
    let options = ManipulationOptions {
        planner: a.planner,
        ics: a.ics,
        margin: a.margin,
        cages: !a.no_cages,
    };
    if let Err(e) = options.validate() {
        bad_input!("--margin: {e}");
    }
    let from = parse_request(&a.from, "from", a.bottom_face)?;
    let to = parse_request(&a.to, "to", a.bottom_face)?;
    let (name, part) = ics_io::load_polyhedron(&a.part)?;
    if let Some(f) = a.bottom_face {
        if f >= part.face_count() {
            bad_input!(
                "--bottom-face {f}: the part has {} faces",
                part.face_count()
            );
        }
    }
    let svg = a.svg.as_deref().map(OutDir::prepare).transpose()?;
    let t = Instant::now();
    let bar = Progress::new(
        face_quadruples(&part, &params).0.len() as u64,
        "manipulation graph",
        a.quiet.quiet,
    );
    let planning = Planning::build(&part, &params, &options, &|n| bar.set(n as u64))?;
    bar.finish();
    if planning.counts().nodes == 0 {
        no_solution!(
            "{}: no immobilizing configuration on a {}x{} grid with {} heights",
            crate::text::printable(&name),
            params.grid,
            params.grid,
            params.heights
        );
    }
    let report = match ManipulationReport::compute(
        &name,
        &part,
        &planning,
        &from,
        &to,
        t.elapsed().as_secs_f64(),
    ) {
        Ok(r) => r,
        Err(PlanError::Start(e)) => bad_input!("--from: {e}"),
        Err(PlanError::Goal(e)) => bad_input!("--to: {e}"),
        Err(e) => no_solution!("{e}"),
    };
    if let Some(dir) = svg {
        write_pictures(&dir, &part, &planning, &report, &name)?;
        dir.commit()?;
    }
    if a.json {
        return crate::out::print_json("manipulate", &report);
    }
    print_text(&name, &planning, &report)
}

fn write_pictures(
    dir: &OutDir,
    part: &ics_core::geometry::ConvexPolyhedron,
    planning: &Planning,
    report: &ManipulationReport,
    name: &str,
) -> anyhow::Result<()> {
    dir.write(
        "plan.svg",
        ics_viz::gripper::plan_strip(
            part,
            &planning.params,
            &report.steps,
            &format!("{name}: {} moves", report.counts.moves),
        ),
    )?;
    // The goal's maximum ICS region (thesis triangles at the opening used).
    let goal = report.to.node;
    let ics = match &planning.graph {
        PlanningGraph::Discrete(g) => Some(g.ics[g.nodes[goal].grasp as usize].clone()),
        PlanningGraph::Icsu(g) => planning
            .endpoint_of(goal)
            .and_then(|e| g.region(goal, &e.eta?, None)),
    };
    if let Some(ics) = ics {
        dir.write(
            "goal-ics.svg",
            ics_viz::gripper::ics_slices(&ics, "goal: maximum ICS, slices T(δ, θ)"),
        )?;
        dir.write(
            "goal-sinusoids.svg",
            ics_viz::gripper::ics_sinusoids(&ics, "goal: contact and critical sinusoids"),
        )?;
    }
    Ok(())
}

fn print_text(name: &str, planning: &Planning, r: &ManipulationReport) -> anyhow::Result<()> {
    let c = &r.counts;
    let size = match r.model.planner {
        Planner::Discrete => format!("{} configurations from {} grasps", c.nodes, c.grasps),
        Planner::Icsu => format!(
            "{} placed triples from {} pin triples, {} cages",
            c.nodes, c.triples, c.cages
        ),
    };
    outln!(
        "{}: {} planner, {} ICS regions: {size}, {} moves in the graph; built in {:.3} s",
        crate::text::printable(name),
        r.model.planner,
        r.model.ics,
        c.edges,
        planning.grasp_seconds + planning.graph_seconds
    )?;
    let show = |e: &EndpointReport| {
        let p = &e.config.pose;
        format!(
            "node {} (face {}, x {:.4}, y {:.4}, θ {:.4})",
            e.node, e.config.bottom_face, p.translation.x, p.translation.y, p.theta
        )
    };
    outln!("from {}", show(&r.from))?;
    outln!("to   {}", show(&r.to))?;
    outln!(
        "plan of {} moves (each: with the jaws at open_to set the pins, close to close_to):",
        c.moves
    )?;
    for st in &r.steps {
        print_step(st)?;
    }
    Ok(())
}

fn print_step(st: &PlanStep) -> anyhow::Result<()> {
    let pins: Vec<String> = st
        .pins
        .iter()
        .map(|&(col, row, h)| format!("[{col},{row},{h:.3}]"))
        .collect();
    let p = &st.pose_after.pose;
    let kind = match st.kind {
        StepKind::Immobilize => "",
        StepKind::Cage => " caged near",
    };
    outln!(
        "  {:>3}: pins {} open {:.4} close {:.4} ->{kind} x {:.4} y {:.4} θ {:.4}",
        st.step,
        pins.join(" "),
        st.open_to,
        st.close_to,
        p.translation.x,
        p.translation.y,
        p.theta
    )
}
