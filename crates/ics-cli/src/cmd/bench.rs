//! `ics bench`: time the planners on the thesis's test cases, measured as
//! ratios within one run (the machine is shared and noisy).

use clap::{Args, Subcommand};
use ics_gripper::{enumerate_grasps, GripperParams, Pruning};
use std::time::Instant;

/// Benchmarks.
#[derive(Subcommand, Debug)]
pub enum BenchCommand {
    /// Table 4.1: grasps, candidates and run time per pruning mode, K = 3..7
    Grasp(super::bench_grasp::GraspBench),
    /// §4.4.3: capture graph of the tetrahedron, dominance against all-pairs testing
    Manipulate(ManipulateBench),
    /// Table 3.1: fixture candidates per pruning mode, and complete enumerations, K = 3..6
    Fixture(super::bench_fixture::FixtureBench),
    /// §3.4.3: the eigen pose solver against homotopy continuation (and PHCpack with --phc)
    Pose(super::bench_fixture::PoseBench),
    /// Ch. 6: MICaD time per edge triple, navigation of the demo scene and of the same scene with 1,000 obstacle edges
    Robots(super::bench_robots::RobotsBench),
    /// Issue 11: physics checks at full sample counts (gripper closings, robot plans, jam table)
    Simulate(super::bench_simulate::SimulateBench),
    /// Loading real-size meshes: a 1M-triangle CAD-like STL (target < 5 s)
    Load(super::bench_load::LoadBench),
    /// Serialization throughput of the typed results (JSON and JSONL)
    Output(super::bench_output::OutputBench),
    /// Ch. 7: jamming ranges by closed form, quartic and LP, the sweeps of §7.4, the four-robot search
    Jamming(super::bench_jamming::JammingBench),
}

/// Arguments of `ics bench manipulate`.
#[derive(Args, Debug)]
pub struct ManipulateBench {
    /// Grid size
    #[arg(long, default_value_t = 5)]
    pub grid: usize,
    /// Pin heights
    #[arg(long, default_value_t = 10)]
    pub heights: usize,
    /// Repetitions of the dominance build (the median is reported)
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// Skip the all-pairs reference (slow)
    #[arg(long)]
    pub no_all_pairs: bool,
}

pub fn run(c: BenchCommand) -> anyhow::Result<()> {
    match c {
        BenchCommand::Grasp(a) => super::bench_grasp::run(a),
        BenchCommand::Manipulate(a) => manipulate(a),
        BenchCommand::Fixture(a) => super::bench_fixture::fixture(a),
        BenchCommand::Pose(a) => super::bench_fixture::pose(a),
        BenchCommand::Robots(a) => super::bench_robots::robots(a),
        BenchCommand::Simulate(a) => super::bench_simulate::simulate(a),
        BenchCommand::Load(a) => super::bench_load::run(a),
        BenchCommand::Output(a) => super::bench_output::run(a),
        BenchCommand::Jamming(a) => super::bench_jamming::jamming(a),
    }
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn manipulate(a: ManipulateBench) -> anyhow::Result<()> {
    use ics_gripper::{CaptureGraph, EdgeMethod};
    let (_, part) = ics_io::load_polyhedron("tetrahedron")?;
    let p = GripperParams {
        grid: a.grid,
        heights: a.heights,
        ..Default::default()
    };
    if let Err(e) = p.validate() {
        crate::bad_input!("{e}");
    }
    let grasps = enumerate_grasps(&part, &p, Pruning::Full, &|_| {})?.grasps;
    let mut times = Vec::new();
    let mut graph = None;
    for _ in 0..a.repeat.max(1) {
        let t = Instant::now();
        graph = Some(CaptureGraph::build(
            &part,
            &p,
            &grasps,
            EdgeMethod::Dominance,
        ));
        times.push(t.elapsed().as_secs_f64());
    }
    let g = graph.expect("built");
    let dom = median(times);
    let st = g.stats;
    println!(
        "ics bench manipulate: built-in tetrahedron, {}x{} grid, {} heights, {} threads",
        a.grid,
        a.grid,
        a.heights,
        rayon_threads()
    );
    println!();
    println!("| | prototypes | configurations (nodes) | edges | graph build |");
    println!("|---|---|---|---|---|");
    println!(
        "| thesis (SPARCstation 10, §4.4.3) | 208 | 33,868 | 1,247,374 | 156 s (+ 13 s ICS) |"
    );
    println!(
        "| this run, dominance (median of {}) | {} | {} | {} | {:.3} s (ICS {:.3} s, edges {:.3} s) |",
        a.repeat.max(1),
        st.prototypes,
        st.nodes,
        st.edges,
        dom,
        st.ics_seconds,
        st.edge_seconds
    );
    if !a.no_all_pairs {
        let t = Instant::now();
        let h = CaptureGraph::build(&part, &p, &grasps, EdgeMethod::AllPairs);
        let all = t.elapsed().as_secs_f64();
        let same = g.edges().eq(h.edges());
        println!(
            "| this run, all pairs | {} | {} | {} | {:.3} s |",
            h.stats.prototypes, h.stats.nodes, h.stats.edges, all
        );
        println!();
        println!(
            "dominance is {:.1}× faster than all-pairs testing (target ≥ 20×: {}); identical edge sets: {same}",
            all / dom,
            if all / dom >= 20.0 { "met" } else { "NOT met" }
        );
        if !same {
            anyhow::bail!("the dominance and all-pairs edge sets differ");
        }
    }
    println!(
        "layer pairs examined: {} ({} solved by divide-and-conquer dominance, the rest small enough for its base case)",
        st.layer_pairs, st.dominance_solves
    );
    println!(
        "graph build under 1 s: {}",
        if dom < 1.0 { "met" } else { "NOT met" }
    );
    // Where divide and conquer overtakes direct testing within a layer pair
    // (random homothetic triangles and points, same seed every run).
    println!();
    println!("| points = triangles | dominance (µs) | all pairs (µs) | pairs reported |");
    println!("|---|---|---|---|");
    let mut rng = ics_core::rng::SplitMix64::new(1);
    let mut sc = ics_gripper::DominanceScratch::default();
    let u = [0.3f64, 2.4, 4.4].map(|a: f64| (a.cos(), a.sin()));
    for n in [16usize, 64, 128, 256, 1024] {
        let pts: Vec<[f64; 3]> = (0..n)
            .map(|_| {
                let (x, y) = (rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0));
                [0, 1, 2].map(|k| u[k].0 * x + u[k].1 * y)
            })
            .collect();
        let tris: Vec<[f64; 3]> = (0..n)
            .map(|_| {
                let (x, y, s) = (
                    rng.uniform(-3.0, 3.0),
                    rng.uniform(-3.0, 3.0),
                    rng.uniform(0.0, 0.3),
                );
                [0, 1, 2].map(|k| u[k].0 * x + u[k].1 * y - s)
            })
            .collect();
        let reps = (100_000 / n).max(3);
        let (mut c1, mut c2) = (0usize, 0usize);
        let t = Instant::now();
        for _ in 0..reps {
            ics_gripper::dominance_pairs_with(&pts, &tris, &mut sc, &mut |_, _| c1 += 1);
        }
        let td = t.elapsed().as_secs_f64() / reps as f64;
        let t = Instant::now();
        for _ in 0..reps {
            ics_gripper::all_pairs(&pts, &tris, &mut |_, _| c2 += 1);
        }
        let ta = t.elapsed().as_secs_f64() / reps as f64;
        if c1 != c2 {
            anyhow::bail!("dominance and all-pairs disagree at n = {n}");
        }
        println!(
            "| {n} | {:.1} | {:.1} | {} |",
            td * 1e6,
            ta * 1e6,
            c1 / reps
        );
    }
    println!(
        "(layer pairs with at most {} combinations use direct testing)",
        ics_gripper::SMALL_PAIR
    );
    Ok(())
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}
