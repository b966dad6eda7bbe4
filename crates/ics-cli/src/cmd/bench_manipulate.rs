//! `ics bench manipulate`: how far in-hand manipulation reaches (issue 14)
//! per part, grid and planning model, and the capture graph's dominance
//! method against all-pairs testing (§4.4.2.2).

use crate::outln;
use clap::Args;
use ics_gripper::{
    enumerate_grasps, CaptureGraph, EdgeMethod, GripperParams, IcsModel, ManipulationOptions,
    Planner, Planning, Pruning, ReachStats,
};
use std::time::Instant;

/// Arguments of `ics bench manipulate`.
#[derive(Args, Debug)]
pub struct ManipulateBench {
    /// Grid sizes K (comma-separated)
    #[arg(long, default_value = "5,7")]
    pub grids: String,
    /// Pin heights H
    #[arg(long, default_value_t = 10)]
    pub heights: usize,
    /// Parts (built-in names or files, comma-separated)
    #[arg(
        long,
        default_value = "tetrahedron,decahedron,data/parts/irregular_tetrahedron.off,data/parts/overhang.off"
    )]
    pub parts: String,
    /// Models (comma-separated from thesis, exact, icsu-thesis, icsu-uncaged, icsu)
    #[arg(long, default_value = "thesis,exact,icsu-thesis,icsu")]
    pub models: String,
    /// Starts sampled for the distribution of shortest-plan lengths
    #[arg(long, default_value_t = 200)]
    pub samples: usize,
    /// Also time the capture graph's dominance method against all-pairs testing (built-in
    /// tetrahedron, first grid, thesis model)
    #[arg(long)]
    pub dominance: bool,
    /// Repetitions of the dominance build (the median is reported)
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    #[command(flatten)]
    pub quiet: crate::opts::QuietOpt,
}

/// A model of the table.
#[derive(Clone, Copy)]
struct Model {
    label: &'static str,
    options: ManipulationOptions,
}

fn model(name: &str) -> anyhow::Result<Model> {
    let d = ManipulationOptions::default();
    let m = |label, planner, ics, cages| Model {
        label,
        options: ManipulationOptions {
            planner,
            ics,
            cages,
            ..d
        },
    };
    Ok(match name.trim() {
        "thesis" => m(
            "thesis (discrete)",
            Planner::Discrete,
            IcsModel::Thesis,
            false,
        ),
        "exact" => m(
            "exact (discrete)",
            Planner::Discrete,
            IcsModel::Exact,
            false,
        ),
        "icsu-thesis" => m(
            "ICSU, thesis regions",
            Planner::Icsu,
            IcsModel::Thesis,
            false,
        ),
        "icsu" => m("ICSU, exact + caged", Planner::Icsu, IcsModel::Exact, true),
        "icsu-uncaged" => m("ICSU, exact, no cages", Planner::Icsu, IcsModel::Exact, false),
        other => crate::bad_input!(
            "--models: unknown model '{other}' (expected thesis, exact, icsu-thesis, icsu-uncaged or icsu)"
        ),
    })
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn threads() -> usize {
    std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1)
}

pub fn manipulate(a: ManipulateBench) -> anyhow::Result<()> {
    let mut grids = Vec::new();
    for g in a.grids.split(',') {
        match g.trim().parse::<usize>() {
            Ok(k) => grids.push(k),
            Err(_) => crate::bad_input!("--grids: '{g}' is not an integer"),
        }
    }
    let models: Vec<Model> = a
        .models
        .split(',')
        .map(model)
        .collect::<anyhow::Result<_>>()?;
    let mut parts = Vec::new();
    for p in a.parts.split(',') {
        parts.push(ics_io::load_polyhedron(p.trim())?);
    }
    for &k in &grids {
        let p = GripperParams {
            grid: k,
            heights: a.heights,
            ..Default::default()
        };
        if let Err(e) = p.validate() {
            crate::bad_input!("--grids: {e}");
        }
    }
    let d = ManipulationOptions::default();
    outln!(
        "ics bench manipulate: H = {}, default gripper (pitch 1, height step 1, pin radius 0.25), {:.0}% of every opening span in reserve, plan lengths from {} seeded starts, {} threads",
        a.heights,
        100.0 * d.margin,
        a.samples,
        threads()
    )?;
    outln!()?;
    outln!("| part | K | model | nodes | moves (edges) | graph build (s) | same-face pairs connected | plan length p10 / p50 / p90 / max | components |")?;
    outln!("|---|---|---|---|---|---|---|---|---|")?;
    outln!("| thesis tetrahedron (§4.4.3, SPARCstation 10) | 5 | discrete | 33,868 | 1,247,374 | 156 (+ 13 ICS) | not reported | plans of 4, 39 and 72 steps (§4.4.3, §4.6.4) | |")?;
    let mut worst_best: Option<(f64, String)> = None;
    let mut slowest_k5: Option<(f64, String)> = None;
    // Progress in table rows (graph builds).
    let bar = crate::progress::Progress::new(
        (parts.len() * grids.len() * models.len()) as u64,
        "bench manipulate (rows)",
        a.quiet.quiet,
    );
    let mut rows = 0u64;
    for (name, part) in &parts {
        for &k in &grids {
            let p = GripperParams {
                grid: k,
                heights: a.heights,
                ..Default::default()
            };
            for m in &models {
                let t = Instant::now();
                let planning = Planning::build(part, &p, &m.options, &|_| {})?;
                let build = t.elapsed().as_secs_f64();
                let r = planning.reach(a.samples, 1);
                row(name, k, m.label, &r, build)?;
                rows += 1;
                bar.set(rows);
                if m.options.planner == Planner::Icsu && m.options.ics == IcsModel::Exact {
                    if k == *grids.iter().max().expect("grids") {
                        let bad = worst_best.as_ref().is_none_or(|w| r.fraction < w.0);
                        if bad {
                            worst_best = Some((r.fraction, format!("{name} K = {k}")));
                        }
                    }
                    if k == 5 && slowest_k5.as_ref().is_none_or(|w| build > w.0) {
                        slowest_k5 = Some((build, name.clone()));
                    }
                }
            }
        }
    }
    bar.finish();
    outln!()?;
    if let Some((f, w)) = worst_best {
        outln!(
            "goal (≥ 90% of same-face pairs at the largest K with ICSU on exact regions): lowest {:.1}% ({w}): {}",
            100.0 * f,
            if f >= 0.9 { "met" } else { "NOT met" }
        )?;
    }
    if let Some((s, w)) = slowest_k5 {
        outln!(
            "goal (graph build under 1 s at K = 5, ICSU on exact regions): slowest {s:.2} s ({w}): {}",
            if s < 1.0 { "met" } else { "NOT met" }
        )?;
    }
    if a.dominance {
        dominance(grids.first().copied().unwrap_or(5), a.heights, a.repeat)?;
    }
    Ok(())
}

fn row(name: &str, k: usize, label: &str, r: &ReachStats, build: f64) -> anyhow::Result<()> {
    outln!(
        "| {name} | {k} | {label} | {} | {} | {build:.2} | {:.1}% ({} of {}) | {} / {} / {} / {} | {} |",
        r.nodes,
        r.edges,
        100.0 * r.fraction,
        r.connected,
        r.pairs,
        r.length_quantile(0.1),
        r.length_quantile(0.5),
        r.length_quantile(0.9),
        r.max_length(),
        r.components
    )
}

/// §4.4.2.2: the capture graph by dominance against all-pairs testing.
fn dominance(grid: usize, heights: usize, repeat: usize) -> anyhow::Result<()> {
    let (_, part) = ics_io::load_polyhedron("tetrahedron")?;
    let p = GripperParams {
        grid,
        heights,
        ..Default::default()
    };
    let grasps = enumerate_grasps(&part, &p, Pruning::Full, &|_| {})?.grasps;
    let build = |method| CaptureGraph::build(&part, &p, &grasps, method, IcsModel::Thesis, 0.0);
    let mut times = Vec::new();
    let mut graph = None;
    for _ in 0..repeat.max(1) {
        let t = Instant::now();
        graph = Some(build(EdgeMethod::Dominance));
        times.push(t.elapsed().as_secs_f64());
    }
    let g = graph.expect("built");
    let dom = median(times);
    let st = g.stats;
    outln!()?;
    outln!(
        "capture graph of the built-in tetrahedron, thesis model, {grid}x{grid} grid, {heights} heights:"
    )?;
    outln!()?;
    outln!("| | prototypes | configurations (nodes) | edges | graph build |")?;
    outln!("|---|---|---|---|---|")?;
    outln!("| thesis (SPARCstation 10, §4.4.3) | 208 | 33,868 | 1,247,374 | 156 s (+ 13 s ICS) |")?;
    outln!(
        "| this run, dominance (median of {}) | {} | {} | {} | {:.3} s (ICS {:.3} s, edges {:.3} s) |",
        repeat.max(1),
        st.prototypes,
        st.nodes,
        st.edges,
        dom,
        st.ics_seconds,
        st.edge_seconds
    )?;
    let t = Instant::now();
    let h = build(EdgeMethod::AllPairs);
    let all = t.elapsed().as_secs_f64();
    let same = g.edges().eq(h.edges());
    outln!(
        "| this run, all pairs | {} | {} | {} | {:.3} s |",
        h.stats.prototypes,
        h.stats.nodes,
        h.stats.edges,
        all
    )?;
    outln!()?;
    outln!(
        "dominance is {:.1}× faster than all-pairs testing (target ≥ 20×: {}); identical edge sets: {same}",
        all / dom,
        if all / dom >= 20.0 { "met" } else { "NOT met" }
    )?;
    if !same {
        anyhow::bail!("the dominance and all-pairs edge sets differ");
    }
    outln!(
        "layer pairs examined: {} ({} solved by divide-and-conquer dominance, the rest small enough for its base case)",
        st.layer_pairs, st.dominance_solves
    )?;
    // Where divide and conquer overtakes direct testing within a layer pair
    // (random homothetic triangles and points, same seed every run).
    outln!()?;
    outln!("| points = triangles | dominance (µs) | all pairs (µs) | pairs reported |")?;
    outln!("|---|---|---|---|")?;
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
        outln!(
            "| {n} | {:.1} | {:.1} | {} |",
            td * 1e6,
            ta * 1e6,
            c1 / reps
        )?;
    }
    outln!(
        "(layer pairs with at most {} combinations use direct testing)",
        ics_gripper::SMALL_PAIR
    )?;
    Ok(())
}
