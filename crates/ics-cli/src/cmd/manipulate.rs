//! `ics manipulate`: in-hand manipulation plans over the capture graph
//! (thesis §4.4).

use crate::bad_input;
use crate::json::{m3, num, v3};
use crate::legacy::{gripper_json, part_json, plan};
use crate::opts::GripperOpts;
use clap::Args;
use ics_core::math::{Real, Vector3};
use ics_gripper::{CaptureGraph, EdgeMethod, Pruning};
use serde_json::{json, Value};
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `ics manipulate`.
#[derive(Args, Debug)]
pub struct ManipulateArgs {
    /// A built-in solid (see `ics part list`) or a .off/.obj/.stl/.json file; it must be convex
    pub part: String,
    #[command(flatten)]
    pub gripper: GripperOpts,
    /// Start: `x,y,θ` (plate position of the part's centroid and rotation in radians; the nearest
    /// immobilizing configuration is used) or `node:ID`
    #[arg(long, allow_hyphen_values = true)]
    pub from: String,
    /// Goal, in the same form as --from
    #[arg(long, allow_hyphen_values = true)]
    pub to: String,
    /// Only consider configurations resting on this face (for `x,y,θ` poses)
    #[arg(long)]
    pub bottom_face: Option<usize>,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write pictures of the plan (a strip of its steps, the first step's ICS) into DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

/// A parsed POSE argument.
enum Pose {
    Node(usize),
    Config(Real, Real, Real),
}

fn parse_pose(s: &str, what: &str) -> anyhow::Result<Pose> {
    if let Some(id) = s.strip_prefix("node:") {
        return match id.trim().parse::<usize>() {
            Ok(n) => Ok(Pose::Node(n)),
            Err(_) => bad_input!("--{what}: '{s}' is not node:ID with an integer ID"),
        };
    }
    let [x, y, th] = crate::cmd::parse_reals::<3>(s, what, "x,y,θ or node:ID")?;
    Ok(Pose::Config(x, y, th))
}

/// The JSON of a node's configuration.
pub fn config_json(g: &CaptureGraph, n: usize) -> Value {
    let c = g.config(n);
    let nd = g.nodes[n];
    let gr = &g.grasps[nd.grasp as usize];
    let t = gr.pose.translation
        + Vector3::new(nd.cell[0] as Real, nd.cell[1] as Real, 0.0) * g.params.pitch;
    json!({
        "bottom_face": c.bottom_face,
        "x": num(c.x),
        "y": num(c.y),
        "theta": num(c.theta),
        "rotation": m3(&gr.pose.rotation),
        "translation": v3(&t),
    })
}

pub fn step_json(g: &CaptureGraph, k: usize, n: usize) -> Value {
    json!({
        "step": k,
        "node": n,
        "pins": g.pins(n),
        "close_to": num(g.delta0(n)),
        "open_to": num(g.delta_star(n)),
        "pose_after": config_json(g, n),
    })
}

pub fn run(a: ManipulateArgs) -> anyhow::Result<()> {
    let params = a.gripper.params()?;
    let from = parse_pose(&a.from, "from")?;
    let to = parse_pose(&a.to, "to")?;
    let (name, part) = ics_io::load_polyhedron(&a.part)?;
    if let Some(f) = a.bottom_face {
        if f >= part.face_count() {
            bad_input!(
                "--bottom-face {f}: the part has {} faces",
                part.face_count()
            );
        }
    }
    let (set, grasp_secs) = plan(&part, &params, Pruning::Full, a.quiet || a.json)?;
    let t = Instant::now();
    let graph = CaptureGraph::build(&part, &params, &set.grasps, EdgeMethod::Dominance);
    let build = t.elapsed().as_secs_f64();
    if graph.nodes.is_empty() {
        bad_input!(
            "{name} has no immobilizing grasp on a {}x{} grid with {} heights",
            params.grid,
            params.grid,
            params.heights
        );
    }
    let radius = 0.5 * part.diameter();
    let resolve = |p: &Pose, what: &str| -> anyhow::Result<usize> {
        match p {
            Pose::Node(n) if *n < graph.nodes.len() => Ok(*n),
            Pose::Node(n) => bad_input!(
                "--{what} node:{n}: there are only {} nodes",
                graph.nodes.len()
            ),
            Pose::Config(x, y, th) => match graph.nearest(*x, *y, *th, a.bottom_face, radius) {
                Some(n) => Ok(n),
                None => bad_input!(
                    "--{what}: no configuration rests on face {:?}",
                    a.bottom_face
                ),
            },
        }
    };
    let s = resolve(&from, "from")?;
    let g = resolve(&to, "to")?;
    let path = graph.shortest_path(s, g);
    let st = graph.stats;
    if let Some(dir) = &a.svg {
        std::fs::create_dir_all(dir)
            .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", dir.display()))?;
        if let Some(p) = &path {
            std::fs::write(
                dir.join("plan.svg"),
                ics_viz::gripper::plan_strip(
                    &part,
                    &graph,
                    p,
                    &format!("{name}: {} steps", p.len().saturating_sub(1)),
                ),
            )?;
        }
        let ics = &graph.ics[graph.nodes[g].grasp as usize];
        std::fs::write(
            dir.join("goal-ics.svg"),
            ics_viz::gripper::ics_slices(ics, "goal: maximum ICS, slices T(δ*, θ)"),
        )?;
        std::fs::write(
            dir.join("goal-sinusoids.svg"),
            ics_viz::gripper::ics_sinusoids(ics, "goal: contact and critical sinusoids"),
        )?;
    }
    let requested = |p: &Pose| match p {
        Pose::Node(_) => Value::Null,
        Pose::Config(x, y, t) => json!([num(*x), num(*y), num(*t)]),
    };
    if a.json {
        crate::json::print(&json!({
            "part": part_json(&name, &part),
            "gripper": gripper_json(&params),
            "graph": {
                "prototypes": st.prototypes,
                "grasps": st.grasps,
                "nodes": st.nodes,
                "edges": st.edges,
                "grasp_seconds": num(grasp_secs),
                "ics_seconds": num(st.ics_seconds),
                "edge_seconds": num(st.edge_seconds),
                "build_seconds": num(build),
            },
            "from": {"requested": requested(&from), "node": s, "config": config_json(&graph, s)},
            "to": {"requested": requested(&to), "node": g, "config": config_json(&graph, g)},
            "steps": path.as_ref().map(|p| p.len() - 1),
            "plan": path.as_ref().map(|p| p.iter().enumerate().map(|(k, &n)| step_json(&graph, k, n)).collect::<Vec<_>>()),
        }));
        return Ok(());
    }
    println!(
        "{name}: capture graph with {} nodes and {} edges ({} prototypes, {} grasps) built in {:.3} s (grasps {:.3} s)",
        st.nodes, st.edges, st.prototypes, st.grasps, build, grasp_secs
    );
    let show = |n: usize| {
        let c = graph.config(n);
        format!(
            "node {n} (face {}, x {:.4}, y {:.4}, θ {:.4})",
            c.bottom_face, c.x, c.y, c.theta
        )
    };
    println!("from {}", show(s));
    println!("to   {}", show(g));
    match &path {
        None => {
            let reach = graph
                .distances(s)
                .iter()
                .filter(|&&d| d != u32::MAX)
                .count();
            println!("no plan: the goal is not reachable from the start ({reach} nodes are)");
        }
        Some(p) => {
            println!(
                "plan of {} steps (each: set the pins, close the jaws to δ0, open them to δ*):",
                p.len() - 1
            );
            for (k, &n) in p.iter().enumerate() {
                let pins = graph.pins(n);
                let c = graph.config(n);
                println!(
                    "  {k:>3}: pins {:?} close to {:.4} open to {:.4} -> x {:.4} y {:.4} θ {:.4}",
                    pins,
                    graph.delta0(n),
                    graph.delta_star(n),
                    c.x,
                    c.y,
                    c.theta
                );
            }
        }
    }
    Ok(())
}
