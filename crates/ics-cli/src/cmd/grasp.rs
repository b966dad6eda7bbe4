//! `ics grasp`: every immobilizing grasp of the pin-array gripper (§4.3).

use crate::bad_input;
use crate::json::{num, p3};
use crate::progress::Progress;
use clap::{Args, ValueEnum};
use ics_core::geometry::ConvexPolyhedron;
use ics_gripper::{enumerate_grasps, Grasp, GraspSet, GripperParams, Pruning};
use serde_json::{json, Value};
use std::path::PathBuf;
use std::time::Instant;

/// Pruning mode names on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum PruningArg {
    /// N: every grid position (no pruning)
    None,
    /// S: circular shells from face distances
    Shells,
    /// P+S: equilibrium sub-faces (LP + projection), then shells
    Full,
}

impl From<PruningArg> for Pruning {
    fn from(p: PruningArg) -> Self {
        match p {
            PruningArg::None => Pruning::None,
            PruningArg::Shells => Pruning::Shells,
            PruningArg::Full => Pruning::Full,
        }
    }
}

/// Gripper options shared by `grasp` and `manipulate`.
#[derive(Args, Debug, Clone)]
pub struct GripperOpts {
    /// K: the top plate has K×K pin holes
    #[arg(long, default_value_t = 5)]
    pub grid: usize,
    /// H: number of discrete pin heights
    #[arg(long, default_value_t = 10)]
    pub heights: usize,
    /// Hole spacing, in the part's units
    #[arg(long, default_value_t = 1.0)]
    pub pitch: f64,
    /// Height increment of a pin, in the part's units
    #[arg(long, default_value_t = 1.0)]
    pub height_step: f64,
    /// Radius of the spherical pin tips, in the part's units
    #[arg(long, default_value_t = 0.25)]
    pub pin_radius: f64,
}

impl GripperOpts {
    /// Validated gripper parameters.
    pub fn params(&self) -> anyhow::Result<GripperParams> {
        let p = GripperParams {
            grid: self.grid,
            heights: self.heights,
            pitch: self.pitch,
            height_step: self.height_step,
            pin_radius: self.pin_radius,
            ..Default::default()
        };
        if let Err(e) = p.validate() {
            bad_input!("{e}");
        }
        Ok(p)
    }
}

/// Arguments of `ics grasp`.
#[derive(Args, Debug)]
pub struct GraspArgs {
    /// A built-in solid (see `ics part list`) or a .off/.obj/.stl/.json file; it must be convex
    pub part: String,
    #[command(flatten)]
    pub gripper: GripperOpts,
    /// Candidate pruning: none (N), shells (S) or full (P+S); all give the same grasps
    #[arg(long, value_enum, default_value = "full")]
    pub pruning: PruningArg,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write a top-view SVG and a contact-sinusoid plot per grasp into DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    /// Add the maximum ICS opening δ* and its orientation range to each grasp (§4.4)
    #[arg(long)]
    pub with_ics: bool,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

/// Run the planner with a progress bar.
pub fn plan(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    pruning: Pruning,
    quiet: bool,
) -> anyhow::Result<(GraspSet, f64)> {
    let bar = Progress::new(
        part.face_count() as u64 * part.face_count().saturating_sub(1).pow(3) as u64 / 6,
        "grasps",
        quiet,
    );
    let t = Instant::now();
    let set = enumerate_grasps(part, params, pruning, &|n| bar.set(n as u64))?;
    bar.finish();
    Ok((set, t.elapsed().as_secs_f64()))
}

/// The JSON of one grasp.
pub fn grasp_json(g: &Grasp) -> Value {
    json!({
        "bottom_face": g.bottom_face,
        "pin_faces": g.pin_faces,
        "pins": g.pins,
        "pin_tips": g.pin_tips.iter().map(p3).collect::<Vec<_>>(),
        "jaw_separation": num(g.jaw_separation),
        "pose": ics_core::output::to_value(&g.pose).expect("a pose serializes"),
        "contacts": g.contacts.iter().map(p3).collect::<Vec<_>>(),
        "equilibrium_weights": g.equilibrium_weights.iter().map(|w| num(*w)).collect::<Vec<_>>(),
        "immobility_margin": num(g.immobility_margin),
    })
}

/// The `part` object of the gripper and fixture JSON.
pub fn part_json(name: &str, s: &ConvexPolyhedron) -> Value {
    json!({
        "name": name,
        "vertices": s.vertices().iter().map(p3).collect::<Vec<_>>(),
        "faces": s.faces(),
    })
}

/// The `gripper` object.
pub fn gripper_json(p: &GripperParams) -> Value {
    json!({
        "grid": p.grid,
        "pitch": num(p.pitch),
        "heights": p.heights,
        "height_step": num(p.height_step),
        "pin_radius": num(p.pin_radius),
    })
}

pub fn run(a: GraspArgs) -> anyhow::Result<()> {
    let params = a.gripper.params()?;
    let (name, part) = ics_io::load_polyhedron(&a.part)?;
    let pruning: Pruning = a.pruning.into();
    let (set, secs) = plan(&part, &params, pruning, a.quiet || a.json)?;
    let ics = a.with_ics.then(|| {
        set.grasps
            .iter()
            .map(|g| ics_gripper::GraspIcs::new(&part, g, &params))
            .collect::<Vec<_>>()
    });
    if let Some(dir) = &a.svg {
        std::fs::create_dir_all(dir)
            .map_err(|e| anyhow::anyhow!("cannot create {}: {e}", dir.display()))?;
        for (i, g) in set.grasps.iter().enumerate() {
            let title = format!(
                "{name}: grasp {i} (bottom {}, pins on {:?})",
                g.bottom_face, g.pin_faces
            );
            std::fs::write(
                dir.join(format!("grasp-{i:04}.svg")),
                ics_viz::gripper::grasp_top_view(&part, g, &params, &title),
            )?;
            let sin = ics_gripper::grasp_sinusoid(&part, g, &params);
            let ds = ics
                .as_ref()
                .and_then(|v| v[i].as_ref().map(|r| r.delta_star));
            std::fs::write(
                dir.join(format!("sinusoid-{i:04}.svg")),
                ics_viz::gripper::sinusoid_plot(
                    &sin,
                    &[],
                    ds,
                    &format!("grasp {i}: contact sinusoid (Fig. 4.8)"),
                ),
            )?;
        }
    }
    let c = set.counts;
    if a.json {
        let grasps: Vec<Value> = set
            .grasps
            .iter()
            .enumerate()
            .map(|(i, g)| {
                let mut v = grasp_json(g);
                if let Some(ics) = &ics {
                    match &ics[i] {
                        Some(r) => {
                            v["delta_star"] = num(r.delta_star);
                            v["theta_range"] = json!([num(r.theta_range.0), num(r.theta_range.1)]);
                        }
                        None => {
                            v["delta_star"] = Value::Null;
                            v["theta_range"] = Value::Null;
                        }
                    }
                }
                v
            })
            .collect();
        crate::json::print(&json!({
            "part": part_json(&name, &part),
            "gripper": gripper_json(&params),
            "pruning": pruning.name(),
            "counts": {
                "face_quadruples": c.face_quadruples,
                "candidates": c.candidates,
                "grasps": c.grasps,
                "quadruples_total": c.quadruples_total,
                "height_candidates": c.height_candidates,
            },
            "seconds": num(secs),
            "grasps": grasps,
        }));
        return Ok(());
    }
    println!(
        "{name}: {} immobilizing grasps on a {}x{} grid with {} heights ({} pruning: {} face quadruples, {} candidates, {:.3} s)",
        c.grasps,
        params.grid,
        params.grid,
        params.heights,
        pruning.name(),
        c.face_quadruples,
        c.candidates,
        secs
    );
    if !set.grasps.is_empty() {
        println!("  #   bottom  pin faces    pins [col,row,height]                   jaw sep.    theta   margin");
        for (i, g) in set.grasps.iter().enumerate().take(20) {
            println!(
                "{i:>4}  {:>5}   {:<11}  {:<38}  {:>8.4}  {:>7.4}  {:>7.4}",
                g.bottom_face,
                format!("{:?}", g.pin_faces),
                format!("{:?}", g.pins),
                g.jaw_separation,
                g.theta,
                g.immobility_margin
            );
        }
        if set.grasps.len() > 20 {
            println!("  ... {} more (use --json for all)", set.grasps.len() - 20);
        }
    }
    if let Some(dir) = &a.svg {
        println!(
            "wrote {} grasp pictures to {}",
            set.grasps.len(),
            dir.display()
        );
    }
    Ok(())
}
