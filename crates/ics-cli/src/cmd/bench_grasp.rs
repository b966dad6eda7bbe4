//! `ics bench grasp`: Table 4.1 — grasps, candidates and run time per
//! pruning mode, K = 3..max-grid (thesis §4.3.3).

use crate::outln;
use clap::Args;
use ics_gripper::{enumerate_grasps, GripperParams, Pruning};
use std::time::Instant;

/// The largest `--max-grid`: the table enumerates every grid up to it in
/// all three pruning modes, and N grows as K⁴.
const MAX_GRID: usize = 20;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn rayon_threads() -> usize {
    rayon::current_num_threads()
}

/// Arguments of `ics bench grasp`.
#[derive(Args, Debug)]
pub struct GraspBench {
    /// Largest grid size (3 to 20)
    #[arg(long, default_value_t = 7)]
    pub max_grid: usize,
    /// Repetitions per measurement (the median is reported)
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// Scale the built-in parts by this factor (larger parts need larger grids)
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(a: GraspBench) -> anyhow::Result<()> {
    if !(a.scale.is_finite() && a.scale > 0.0) {
        crate::bad_input!("--scale must be positive, got {}", a.scale);
    }
    if a.repeat == 0 {
        crate::bad_input!("--repeat must be at least 1");
    }
    if !(3..=MAX_GRID).contains(&a.max_grid) {
        crate::bad_input!(
            "--max-grid must be between 3 and {MAX_GRID}, got {} (the table runs K = 3..max-grid, \
             all three pruning modes; for one large grid use `ics grasp PART --grid K --count-only`)",
            a.max_grid
        );
    }
    let steps = 2 * (a.max_grid - 2) as u64;
    let bar = crate::progress::Progress::new(steps, "bench grasp", a.quiet);
    let mut step = 0u64;
    outln!(
        "ics bench grasp: H = 10, default gripper (pitch 1, height step 1, pin radius 0.25), parts scaled by {}, median of {} runs, {} threads",
        a.scale,
        a.repeat,
        rayon_threads()
    )?;
    outln!()?;
    outln!("| part | K | solutions | cand. N | cand. S | cand. P+S | time N (ms) | time S (ms) | time P+S (ms) | N / P+S |")?;
    outln!("|---|---|---|---|---|---|---|---|---|---|")?;
    let mut last_ratio = 0.0;
    let mut last_full = 0.0;
    for name in ["tetrahedron", "decahedron"] {
        let (_, part) = ics_io::load_polyhedron(name)?;
        let part = part.scaled(a.scale);
        for k in 3..=a.max_grid {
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
            outln!(
                "| {name} | {k} | {} | {} | {} | {} | {:.2} | {:.2} | {:.2} | {:.1}× |",
                sets[2].len(),
                cands[0],
                cands[1],
                cands[2],
                times[0] * 1e3,
                times[1] * 1e3,
                times[2] * 1e3,
                ratio
            )?;
            last_ratio = ratio;
            last_full = times[2];
            step += 1;
            bar.set(step);
        }
    }
    outln!()?;
    outln!(
        "target (10-face part, K = {}, full pruning): {:.1} ms (< 500 ms: {}); pruned {:.1}× faster than none (≥ 5×: {})",
        a.max_grid,
        last_full * 1e3,
        if last_full < 0.5 { "met" } else { "NOT met" },
        last_ratio,
        if last_ratio >= 5.0 { "met" } else { "NOT met" }
    )?;
    outln!("All three modes returned identical grasp sets.")?;
    Ok(())
}
