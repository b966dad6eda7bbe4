//! `ics bench`: time the planners on the thesis's test cases, measured as
//! ratios within one run (the machine is shared and noisy).

use clap::{Args, Subcommand};
use ics_gripper::{enumerate_grasps, GripperParams, Pruning};
use std::time::Instant;

/// Benchmarks.
#[derive(Subcommand, Debug)]
pub enum BenchCommand {
    /// Table 4.1: grasps, candidates and run time per pruning mode, K = 3..7
    Grasp(GraspBench),
    /// §4.4.3, §4.5: reach of in-hand manipulation per part, grid and model; capture-graph timing
    Manipulate(super::bench_manipulate::ManipulateBench),
    /// Table 3.1: fixture candidates per pruning mode, and complete enumerations, K = 3..6
    Fixture(super::bench_fixture::FixtureBench),
    /// §3.4.3: the eigen pose solver against homotopy continuation (and PHCpack with --phc)
    Pose(super::bench_fixture::PoseBench),
}

/// Arguments of `ics bench grasp`.
#[derive(Args, Debug)]
pub struct GraspBench {
    /// Largest grid size
    #[arg(long, default_value_t = 7)]
    pub max_grid: usize,
    /// Repetitions per measurement (the median is reported)
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// Scale the built-in parts by this factor (larger parts need larger grids)
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
}

pub fn run(c: BenchCommand) -> anyhow::Result<()> {
    match c {
        BenchCommand::Grasp(a) => grasp(a),
        BenchCommand::Manipulate(a) => super::bench_manipulate::manipulate(a),
        BenchCommand::Fixture(a) => super::bench_fixture::fixture(a),
        BenchCommand::Pose(a) => super::bench_fixture::pose(a),
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn grasp(a: GraspBench) -> anyhow::Result<()> {
    if !(a.scale.is_finite() && a.scale > 0.0) {
        crate::bad_input!("--scale must be positive");
    }
    println!(
        "ics bench grasp: H = 10, default gripper (pitch 1, height step 1, pin radius 0.25), parts scaled by {}, median of {} runs, {} threads",
        a.scale,
        a.repeat,
        rayon_threads()
    );
    println!();
    println!("| part | K | solutions | cand. N | cand. S | cand. P+S | time N (ms) | time S (ms) | time P+S (ms) | N / P+S |");
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut last_ratio = 0.0;
    let mut last_full = 0.0;
    for name in ["tetrahedron", "decahedron"] {
        let (_, part) = ics_io::load_polyhedron(name)?;
        let part = part.scaled(a.scale);
        for k in 3..=a.max_grid.max(3) {
            let p = GripperParams {
                grid: k,
                heights: 10,
                ..Default::default()
            };
            let mut times = Vec::new();
            let mut cands = Vec::new();
            let mut sets = Vec::new();
            for mode in Pruning::ALL {
                let mut t = Vec::new();
                let mut set = None;
                for _ in 0..a.repeat.max(1) {
                    let s = Instant::now();
                    set = Some(enumerate_grasps(&part, &p, mode, &|_| {})?);
                    t.push(s.elapsed().as_secs_f64());
                }
                let set = set.expect("at least one run");
                cands.push(set.counts.candidates);
                times.push(median(t));
                sets.push(set.grasps);
            }
            if sets[0] != sets[1] || sets[0] != sets[2] {
                anyhow::bail!("pruning modes disagree for {name} K={k}");
            }
            let ratio = times[0] / times[2];
            println!(
                "| {name} | {k} | {} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.1}× |",
                sets[2].len(),
                cands[0],
                cands[1],
                cands[2],
                times[0] * 1e3,
                times[1] * 1e3,
                times[2] * 1e3,
                ratio
            );
            last_ratio = ratio;
            last_full = times[2];
        }
    }
    println!();
    println!(
        "target (10-face part, K = {}, full pruning): {:.1} ms (< 500 ms: {}); pruned {:.1}× faster than none (≥ 5×: {})",
        a.max_grid.max(3),
        last_full * 1e3,
        if last_full < 0.5 { "met" } else { "NOT met" },
        last_ratio,
        if last_ratio >= 5.0 { "met" } else { "NOT met" }
    );
    println!("All three modes returned identical grasp sets.");
    Ok(())
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}
