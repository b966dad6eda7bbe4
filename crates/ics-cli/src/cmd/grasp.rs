//! `ics grasp`: every immobilizing grasp of the pin-array gripper (§4.3).
//!
//! Grasps are streamed: the JSON document, the JSONL file and the SVG
//! folder are written while the enumeration runs, so memory stays bounded
//! whatever the grid.

use crate::opts::{GripperOpts, QuietOpt};
use crate::out::{stdout_error, JsonlSink, OutDir};
use crate::outln;
use crate::progress::Progress;
use clap::Args;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::output::JsonArrayStream;
use ics_core::report::PartReport;
use ics_core::Pruning;
use ics_gripper::{
    face_quadruples, for_each_grasp, Grasp, GraspCounts, GraspEntry, GraspIcs, GraspIcsSummary,
    GripperParams,
};
use serde::Serialize;
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// Arguments of `ics grasp`.
#[derive(Args, Debug)]
pub struct GraspArgs {
    /// A built-in solid (see `ics part list`) or a .off/.obj/.stl/.json file; it must be convex
    pub part: String,
    #[command(flatten)]
    pub gripper: GripperOpts,
    /// Candidate pruning: none (N), shells (S) or full (P+S); all give the same grasps
    #[arg(long, default_value_t = Pruning::default())]
    pub pruning: Pruning,
    /// Print JSON (documented in docs/json.md), streamed as grasps are found
    #[arg(long)]
    pub json: bool,
    /// Also write every grasp as one JSON object per line into FILE
    #[arg(long, value_name = "FILE")]
    pub jsonl: Option<PathBuf>,
    /// Only count the grasps (no list)
    #[arg(long)]
    pub count_only: bool,
    /// Write a top-view SVG and a contact-sinusoid plot per grasp into the folder DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    /// Add the maximum ICS opening δ* and its orientation range to each grasp (§4.4)
    #[arg(long)]
    pub with_ics: bool,
    #[command(flatten)]
    pub quiet: QuietOpt,
}

/// The keys before the `grasps` array.
#[derive(Serialize)]
struct Head<'a> {
    part: &'a PartReport,
    gripper: &'a GripperParams,
    pruning: Pruning,
}

/// The keys after it.
#[derive(Serialize)]
struct Tail {
    counts: GraspCounts,
    seconds: f64,
}

/// Text rows printed without `--json`.
const TEXT_ROWS: usize = 20;

pub fn run(a: GraspArgs) -> anyhow::Result<()> {
    let params = a.gripper.params()?;
    let (name, part) = ics_io::load_polyhedron(&a.part)?;
    // Output paths are checked before any computing.
    let mut svg = a.svg.as_deref().map(OutDir::prepare).transpose()?;
    let mut jsonl = a.jsonl.as_deref().map(JsonlSink::prepare).transpose()?;
    let report_part = PartReport::polyhedron(&name, &part);
    let (quads, _) = face_quadruples(&part, &params);
    let bar = Progress::new(quads.len() as u64, "grasps", a.quiet.quiet);

    let stdout = std::io::stdout();
    let mut stream = if a.json && !a.count_only {
        let head = Head {
            part: &report_part,
            gripper: &params,
            pruning: a.pruning,
        };
        let w = std::io::BufWriter::with_capacity(1 << 16, stdout.lock());
        Some(JsonArrayStream::begin(w, "grasp", &head, "grasps").map_err(stdout_error)?)
    } else {
        None
    };
    let mut rows: Vec<Grasp> = Vec::new();
    let mut failure: Option<anyhow::Error> = None;
    let mut index = 0usize;
    let t = Instant::now();
    let counts = for_each_grasp(
        &part,
        &params,
        a.pruning,
        &|n| bar.set(n as u64),
        &mut |g| {
            if failure.is_some() {
                return;
            }
            let r = emit(
                &part,
                &params,
                &g,
                index,
                a.with_ics,
                stream.as_mut(),
                jsonl.as_mut(),
                svg.as_mut(),
            );
            if let Err(e) = r {
                failure = Some(e);
            }
            if !a.json && rows.len() < TEXT_ROWS {
                rows.push(g);
            }
            index += 1;
        },
    )?;
    let secs = t.elapsed().as_secs_f64();
    bar.finish();
    if let Some(e) = failure {
        return Err(e);
    }
    if let Some(s) = jsonl.take() {
        s.commit()?;
    }
    if let Some(d) = svg.take() {
        d.commit()?;
    }
    let tail = Tail {
        counts,
        seconds: secs,
    };
    if let Some(s) = stream.take() {
        s.end(&tail).map_err(stdout_error)?;
        return Ok(());
    }
    if a.json {
        // --count-only --json: the document without the list.
        let report = ics_gripper::GraspReport {
            part: report_part,
            gripper: params,
            pruning: a.pruning,
            grasps: None,
            counts,
            seconds: secs,
        };
        return crate::out::print_json("grasp", &report);
    }
    print_text(&name, &params, a.pruning, &counts, secs, &rows)?;
    if let Some(dir) = &a.svg {
        outln!(
            "wrote {} grasp pictures to {}",
            2 * counts.grasps,
            dir.display()
        )?;
    }
    Ok(())
}

/// Write one grasp to every requested output.
#[allow(clippy::too_many_arguments)]
fn emit<W: Write>(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    g: &Grasp,
    index: usize,
    with_ics: bool,
    stream: Option<&mut JsonArrayStream<W>>,
    jsonl: Option<&mut JsonlSink>,
    svg: Option<&mut OutDir>,
) -> anyhow::Result<()> {
    let ics = (with_ics || svg.is_some())
        .then(|| GraspIcs::new(part, g, params))
        .flatten();
    let entry = GraspEntry {
        grasp: g.clone(),
        ics: with_ics.then(|| GraspIcsSummary::of(ics.as_ref())),
    };
    if let Some(s) = stream {
        s.item(&entry).map_err(stdout_error)?;
    }
    if let Some(s) = jsonl {
        s.write(&entry)?;
    }
    if let Some(dir) = svg {
        let title = format!(
            "grasp {index} (bottom {}, pins on {:?})",
            g.bottom_face, g.pin_faces
        );
        dir.write(
            &format!("grasp-{index:04}.svg"),
            ics_viz::gripper::grasp_top_view(part, g, params, &title),
        )?;
        let sin = ics_gripper::grasp_sinusoid(part, g, params);
        dir.write(
            &format!("sinusoid-{index:04}.svg"),
            ics_viz::gripper::sinusoid_plot(
                &sin,
                &[],
                ics.as_ref().map(|r| r.delta_star),
                &format!("grasp {index}: contact sinusoid (Fig. 4.8)"),
            ),
        )?;
    }
    Ok(())
}

fn print_text(
    name: &str,
    params: &GripperParams,
    pruning: Pruning,
    c: &GraspCounts,
    secs: f64,
    rows: &[Grasp],
) -> anyhow::Result<()> {
    outln!(
        "{}: {} immobilizing grasps on a {}x{} grid with {} heights ({} pruning: {} face quadruples, {} candidates, {:.3} s)",
        crate::text::printable(name),
        c.grasps,
        params.grid,
        params.grid,
        params.heights,
        pruning,
        c.face_quadruples,
        c.candidates,
        secs
    )?;
    if rows.is_empty() {
        return Ok(());
    }
    outln!("  #   bottom  pin faces    pins [col,row,height]                   jaw sep.    theta   margin")?;
    for (i, g) in rows.iter().enumerate() {
        outln!(
            "{i:>4}  {:>5}   {:<11}  {:<38}  {:>8.4}  {:>7.4}  {:>7.4}",
            g.bottom_face,
            format!("{:?}", g.pin_faces),
            format!("{:?}", g.pins),
            g.jaw_separation,
            g.theta,
            g.immobility_margin
        )?;
    }
    if c.grasps as usize > rows.len() {
        outln!(
            "  ... {} more (use --json or --jsonl FILE for all)",
            c.grasps as usize - rows.len()
        )?;
    }
    Ok(())
}
