//! `ics bench output`: serialization throughput of the typed results
//! (issue 10). Every command writes its JSON through `ics_core::output`;
//! this bench measures that path alone, on stored result sets, and as a
//! share of the whole run.

use crate::outln;
use clap::Args;
use cpu_time::ThreadTime as Instant;
use ics_core::output::{to_writer_line, to_writer_pretty, Document};
use ics_core::report::PartReport;
use ics_gripper::{enumerate_grasps, GraspEntry, GraspReport, GripperParams, Pruning};
use std::io::Write;

/// Arguments of `ics bench output`.
#[derive(Args, Debug)]
pub struct OutputBench {
    /// Repetitions per measurement (the median is reported)
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// Fixture lines to stream for the JSONL throughput
    #[arg(long, default_value_t = 1_000_000)]
    pub lines: usize,
    #[command(flatten)]
    pub quiet: crate::opts::QuietOpt,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

/// A writer that counts bytes and discards them (what a fast pipe costs).
struct Sink(u64);

impl Write for Sink {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0 += b.len() as u64;
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

pub fn run(a: OutputBench) -> anyhow::Result<()> {
    if a.repeat == 0 {
        crate::bad_input!("--repeat must be at least 1");
    }
    if a.lines == 0 {
        crate::bad_input!("--lines must be at least 1");
    }
    outln!(
        "ics bench output: serialization alone (into a discarding writer), median of {} runs; times are this thread's CPU time (robust to other load on the machine)",
        a.repeat
    )?;
    outln!()?;
    outln!("| result | items | bytes | compute, wall (ms) | serialize, CPU (ms) | serialize / whole run |")?;
    outln!("|---|---|---|---|---|---|")?;
    let (_, part) = ics_io::load_polyhedron("decahedron")?;
    let mut grasp_target = 0.0;
    // Progress in rows: two grasp rows, the JSONL row, the small results.
    let bar = crate::progress::Progress::new(4, "bench output", a.quiet.quiet);
    for (row, (k, step)) in [(5usize, 1.0), (7, 0.5)].into_iter().enumerate() {
        bar.set(row as u64);
        let params = GripperParams {
            grid: k,
            heights: 10,
            height_step: step,
            ..Default::default()
        };
        let mut compute = Vec::new();
        let mut set = None;
        for _ in 0..a.repeat {
            let t = std::time::Instant::now();
            set = Some(enumerate_grasps(&part, &params, Pruning::Full, &|_| {})?);
            compute.push(t.elapsed().as_secs_f64());
        }
        let set = set.expect("one run");
        let report = GraspReport {
            part: PartReport::polyhedron("decahedron", &part),
            gripper: params,
            pruning: Pruning::Full,
            grasps: Some(
                set.grasps
                    .iter()
                    .map(|g| GraspEntry {
                        grasp: g.clone(),
                        ics: None,
                    })
                    .collect(),
            ),
            counts: set.counts,
            seconds: 0.0,
        };
        let mut ser = Vec::new();
        let mut bytes = 0;
        for _ in 0..a.repeat {
            let mut sink = Sink(0);
            let t = Instant::now();
            to_writer_pretty(&mut sink, &Document::new("grasp", &report))?;
            ser.push(t.elapsed().as_secs_f64());
            bytes = sink.0;
        }
        let (c, s) = (median(compute), median(ser));
        if k == 7 {
            // Scaled to the 5,404 grasps of the example.
            grasp_target = s * 5404.0 / set.grasps.len() as f64;
        }
        outln!(
            "| ics grasp decahedron --grid {k} --height-step {step} --json | {} grasps | {bytes} | {:.1} | {:.2} | {:.0}% |",
            set.grasps.len(),
            c * 1e3,
            s * 1e3,
            100.0 * s / (s + c)
        )?;
    }
    bar.set(2);
    // Fixtures: a stored set, streamed as JSONL until `lines` are written.
    let (_, tet) = ics_io::load_polyhedron("tetrahedron")?;
    let fp = ics_fixture::FixtureParams {
        grid: 3,
        heights: 4,
        ..Default::default()
    };
    let t = std::time::Instant::now();
    let fixtures =
        ics_fixture::all_fixtures(&tet, &fp, ics_fixture::TypeSelection::Both, Pruning::Full)?
            .fixtures;
    let compute = t.elapsed().as_secs_f64();
    let mut rates = Vec::new();
    let mut bytes = 0;
    for _ in 0..a.repeat {
        let mut sink = std::io::BufWriter::with_capacity(1 << 16, Sink(0));
        let t = Instant::now();
        for i in 0..a.lines {
            to_writer_line(&mut sink, &fixtures[i % fixtures.len()])?;
            sink.write_all(b"\n")?;
        }
        sink.flush()?;
        rates.push(a.lines as f64 / t.elapsed().as_secs_f64());
        bytes = sink.get_ref().0;
    }
    let rate = median(rates);
    let per_set = fixtures.len() as f64 / rate;
    outln!(
        "| ics fixture tetrahedron --grid 3 --heights 4 --jsonl F | {} fixtures | {} per {} lines | {:.0} | {:.1} | {:.0}% |",
        fixtures.len(),
        bytes,
        a.lines,
        compute * 1e3,
        per_set * 1e3,
        100.0 * per_set / (per_set + compute)
    )?;
    // Commands with small results: the whole run against its serialization.
    bar.set(3);
    small_results(a.repeat)?;
    bar.finish();
    outln!()?;
    outln!(
        "targets: 5,404 grasps (scaled from the K = 7 row) written in {:.2} ms of CPU (< 10 ms: {}); JSONL {:.2} million fixtures per minute (>= 1: {})",
        grasp_target * 1e3,
        if grasp_target < 0.010 { "met" } else { "NOT met" },
        rate * 60.0 / 1e6,
        if rate * 60.0 >= 1e6 { "met" } else { "NOT met" }
    )?;
    Ok(())
}

/// Times the serialization of one typed result (median CPU seconds, bytes)
/// and prints its row beside the compute time.
fn row<T: serde::Serialize>(
    label: &str,
    command: &str,
    compute: f64,
    r: &T,
    repeat: usize,
) -> anyhow::Result<()> {
    let mut ser = Vec::new();
    let mut bytes = 0;
    for _ in 0..repeat {
        let mut sink = Sink(0);
        let t = Instant::now();
        to_writer_pretty(&mut sink, &Document::new(command, r))?;
        ser.push(t.elapsed().as_secs_f64());
        bytes = sink.0;
    }
    let s = median(ser);
    outln!(
        "| {label} | 1 result | {bytes} | {:.1} | {:.3} | {:.1}% |",
        compute * 1e3,
        s * 1e3,
        100.0 * s / (s + compute)
    )?;
    Ok(())
}

/// `ics robots plan` and `ics jamming --sweep` on the documented examples.
fn small_results(repeat: usize) -> anyhow::Result<()> {
    let (_, tri) = ics_io::load_polygon("triangle")?;
    let t = std::time::Instant::now();
    let p = ics_robots::plan(
        &tri,
        31.0,
        ics_core::math::Pose2::new(0.0, 0.0, 0.0),
        ics_core::math::Pose2::new(650.0, 120.0, 1.0),
        &ics_robots::PlanOptions::default(),
    )?;
    let c = t.elapsed().as_secs_f64();
    let r = ics_robots::report::PlanReport::new("triangle", &p, 0, c);
    row(
        "ics robots plan triangle --robot-radius 31 --start 0,0,0 --goal 650,120,1",
        "robots plan",
        c,
        &r,
        repeat,
    )?;
    let unit = ics_core::geometry::ConvexPolygon::new(
        vec![
            ics_core::math::Point2::new(0.0, 0.0),
            ics_core::math::Point2::new(1.0, 0.0),
            ics_core::math::Point2::new(0.5, 0.75f64.sqrt()),
        ],
        &ics_core::Tolerances::default(),
    )?;
    let t = std::time::Instant::now();
    let s = ics_friction::JammingSetting::new(&unit, [0, 1, 2], 0.0, 20f64.to_radians())?;
    let range = ics_friction::JammingProblem::new(&s)?.range()?;
    let mut r = ics_friction::report::JammingReport::new("unit-triangle", &s, range);
    let values = ics_friction::sweep::values(s.direction - 0.5, s.direction + 0.5, 200)?;
    r.sweep =
        ics_friction::sweep::sweep(&s, ics_friction::sweep::SweepParameter::Direction, &values)?;
    r.counts.sweep_rows = r.sweep.len();
    let c = t.elapsed().as_secs_f64();
    row(
        "ics jamming unit-triangle --friction-angle 20 --sweep direction --steps 200",
        "jamming",
        c,
        &r,
        repeat,
    )
}
