//! `ics bench fixture` (Table 3.1 and complete enumerations) and
//! `ics bench pose` (the eigen pose solver against homotopy continuation
//! and PHCpack).

use crate::outln;
use clap::Args;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::homotopy::HomotopyOptions;
use ics_fixture::planted::planted_problem;
use ics_fixture::pose::{solve_pose, PoseProblem};
use ics_fixture::system::{reference_solutions, ThesisSystem};
use ics_fixture::{
    enumerate_fixtures, execute, plan, FixtureCounts, FixtureParams, FixtureType, Pruning,
    RunOptions, SearchOptions, Shard, TypeSelection,
};
use rayon::prelude::*;
use std::process::Command;
use std::time::Instant;

/// Arguments of `ics bench fixture`.
#[derive(Args, Debug)]
pub struct FixtureBench {
    /// Largest grid of the tetrahedron's rows (K = 3..max, 3 to 12)
    #[arg(long, default_value_t = 6)]
    pub max_grid: usize,
    /// Locator heights of the tetrahedron's rows
    #[arg(long, default_value_t = 10)]
    pub heights: usize,
    /// Scale the built-in tetrahedron by this factor
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// Only count candidates (Table 3.1; skip the enumerations)
    #[arg(long)]
    pub counts_only: bool,
    /// The machined block of issue 15 (25 mm pitch, 6 heights 10 mm apart, locator radius 6 mm)
    #[arg(long, default_value = "data/parts/block.stl")]
    pub block: String,
    /// Largest grid of the block's rows (K = 3..max; 0 skips the block, at most 12)
    #[arg(long, default_value_t = 6)]
    pub block_max_grid: usize,
    /// Also time the thesis's algorithm (no exact rules, no symmetry) on the block up to this grid (0: never)
    #[arg(long, default_value_t = 4)]
    pub block_old_grid: usize,
    /// Skip the thesis's algorithm on the tetrahedron (the old/new ratio)
    #[arg(long)]
    pub skip_old: bool,
    /// Block grid of the shard measurements (1 against 2 local shards, one thread each; 0 skips)
    #[arg(long, default_value_t = 5)]
    pub shard_grid: usize,
    /// Block grid of the projection to many cores (0 skips)
    #[arg(long, default_value_t = 8)]
    pub project_grid: usize,
    /// Number of shards (cores) of the projection
    #[arg(long, default_value_t = 100)]
    pub project_shards: usize,
    /// Shards actually run (one thread each) to measure the cost per estimated candidate
    #[arg(long, default_value_t = 3)]
    pub project_sample: usize,
    #[command(flatten)]
    pub quiet: crate::opts::QuietOpt,
}

/// Arguments of `ics bench pose`.
#[derive(Args, Debug)]
pub struct PoseBench {
    /// Random planted instances checked against the homotopy reference
    #[arg(long, default_value_t = 10_000)]
    pub instances: usize,
    /// Instances timed for the eigen solver (one core)
    #[arg(long, default_value_t = 100_000)]
    pub timed: usize,
    /// Also run PHCpack (`phc -b`) on the first 100 instances
    #[arg(long)]
    pub phc: bool,
    #[command(flatten)]
    pub quiet: crate::opts::QuietOpt,
}

fn threads() -> usize {
    rayon::current_num_threads()
}

/// The device of issue 15 for the block: 25 mm pitch, 6 heights 10 mm
/// apart, locator radius 6 mm.
pub fn block_params(grid: usize) -> FixtureParams {
    FixtureParams {
        grid,
        heights: 6,
        pitch: 25.0,
        height_step: 10.0,
        locator_radius: 6.0,
        ..FixtureParams::default()
    }
}

/// One complete enumeration: counts, fixtures by type, seconds, and the
/// time to the first fixture.
struct Timed {
    counts: FixtureCounts,
    by_type: (u64, u64),
    secs: f64,
    first: Option<f64>,
}

/// A progress bar for one enumeration: its label, and `--quiet`.
#[derive(Clone, Copy)]
struct Show<'a> {
    label: &'a str,
    quiet: bool,
}

fn enumerate(
    part: &ConvexPolyhedron,
    p: &FixtureParams,
    reductions: bool,
    shard: Shard,
    show: Option<Show>,
) -> anyhow::Result<Timed> {
    let bar = show.map(|s| crate::progress::Progress::new(1, s.label, s.quiet));
    let opts = SearchOptions {
        types: TypeSelection::Both,
        pruning: Pruning::Full,
        solve: true,
    };
    let run = RunOptions {
        reductions,
        shard,
        ..RunOptions::for_pruning(Pruning::Full)
    };
    let t = Instant::now();
    let planned = plan(part, p, &opts, &run)?;
    let (mut n1, mut n2) = (0u64, 0u64);
    let mut first = None;
    let o = execute(
        part,
        p,
        &opts,
        &run,
        &planned,
        &mut |f| {
            if first.is_none() {
                first = Some(t.elapsed().as_secs_f64());
            }
            if f.kind == FixtureType::I {
                n1 += 1
            } else {
                n2 += 1
            }
        },
        &|done, total| {
            if let Some(b) = &bar {
                b.report(done, total.max(1));
            }
        },
    )?;
    drop(bar);
    Ok(Timed {
        counts: o.counts,
        by_type: (n1, n2),
        secs: t.elapsed().as_secs_f64(),
        first,
    })
}

fn per_fixture(c: &FixtureCounts) -> f64 {
    c.systems_solved as f64 / c.fixtures.max(1) as f64
}

pub fn fixture(a: FixtureBench) -> anyhow::Result<()> {
    // Every argument is checked before anything is printed.
    if !(a.scale.is_finite() && a.scale > 0.0) {
        crate::bad_input!("--scale must be positive, got {}", a.scale);
    }
    if !(3..=12).contains(&a.max_grid) {
        crate::bad_input!("--max-grid must be between 3 and 12, got {}", a.max_grid);
    }
    let tet_params = |k: usize| FixtureParams {
        grid: k,
        heights: a.heights,
        ..FixtureParams::default()
    };
    if let Err(e) = tet_params(a.max_grid).validate() {
        crate::bad_input!("{e}");
    }
    if a.block_max_grid == 1 || a.block_max_grid == 2 || a.block_max_grid > 12 {
        crate::bad_input!(
            "--block-max-grid must be 0 (skip) or between 3 and 12, got {}",
            a.block_max_grid
        );
    }
    if a.project_grid != 0 && (a.project_grid < 3 || a.project_grid > 20) {
        crate::bad_input!(
            "--project-grid must be 0 (skip) or between 3 and 20, got {}",
            a.project_grid
        );
    }
    if a.project_grid != 0
        && (a.project_shards < 2 || a.project_sample == 0 || a.project_sample > a.project_shards)
    {
        crate::bad_input!(
            "--project-shards must be at least 2 and --project-sample between 1 and --project-shards (got {} and {})",
            a.project_shards,
            a.project_sample
        );
    }
    if a.shard_grid != 0 && !(3..=12).contains(&a.shard_grid) {
        crate::bad_input!(
            "--shard-grid must be 0 (skip) or between 3 and 12, got {}",
            a.shard_grid
        );
    }
    let block = if a.block_max_grid > 0 || a.shard_grid > 0 || a.project_grid > 0 {
        Some(ics_io::load_polyhedron(&a.block)?.1)
    } else {
        None
    };
    let (_, part) = ics_io::load_polyhedron("tetrahedron")?;
    let part = part.scaled(a.scale);
    outln!(
        "ics bench fixture: built-in tetrahedron (edge {:.3}), H = {}, pitch 1, height step 1, locator radius 0.25, {} threads",
        4.0 * a.scale,
        a.heights,
        threads()
    )?;
    outln!()?;
    outln!("Table 3.1 (candidates per pruning mode):")?;
    outln!()?;
    outln!("| K | type | N | S | P+S | P+S and the exact rules | count time (s) |")?;
    outln!("|---|---|---|---|---|---|---|")?;
    let grids: Vec<usize> = (3..=a.max_grid).collect();
    let opt = |v: Option<u64>| v.map(|x| x.to_string()).unwrap_or_else(|| "-".into());
    for &k in &grids {
        let p = tet_params(k);
        for t in [TypeSelection::II, TypeSelection::Both] {
            let s = Instant::now();
            let opts = SearchOptions {
                types: t,
                pruning: Pruning::Full,
                solve: false,
            };
            let c = enumerate_fixtures(&part, &p, &opts, &mut |_| {}, &|_, _| {})?;
            outln!(
                "| {k} | {} | {} | {} | {} | {} | {:.2} |",
                t.name(),
                c.candidates_none,
                opt(c.candidates_shells),
                opt(c.candidates_full),
                c.candidates,
                s.elapsed().as_secs_f64()
            )?;
        }
    }
    outln!()?;
    outln!("Thesis Table 3.1 (type II, tetrahedron of unstated size): K=3 6,377,292 / 267,868 / 223,224; K=4 63,700,992 / 4,429,772 / 3,601,440; K=5 379,687,500 / 20,720,018 / 17,709,408; K=6 1,632,586,752 / 297,104,432 / 237,683,544.")?;
    if a.counts_only {
        return Ok(());
    }
    outln!()?;
    outln!("Complete enumerations of the tetrahedron (P+S, both types), the thesis's algorithm (every P+S candidate solved) against the exact rules and the symmetry reduction, in the same run:")?;
    outln!()?;
    outln!("| K | fixtures (type I / II) | old: systems solved | old: time (s) | new: systems solved | new: time (s) | speed-up | systems per fixture (old / new) |")?;
    outln!("|---|---|---|---|---|---|---|---|")?;
    for &k in &grids {
        let p = tet_params(k);
        let label = format!("tetrahedron K = {k}");
        let show = Some(Show {
            label: &label,
            quiet: a.quiet.quiet,
        });
        let new = enumerate(&part, &p, true, Shard::WHOLE, show)?;
        let old = if a.skip_old {
            None
        } else {
            Some(enumerate(&part, &p, false, Shard::WHOLE, show)?)
        };
        if let Some(o) = &old {
            if o.counts.fixtures != new.counts.fixtures {
                anyhow::bail!(
                    "K = {k}: the old and new algorithms disagree ({} against {} fixtures)",
                    o.counts.fixtures,
                    new.counts.fixtures
                );
            }
        }
        outln!(
            "| {k} | {} ({} / {}) | {} | {} | {} | {:.2} | {} | {} / {:.1} |",
            new.counts.fixtures,
            new.by_type.0,
            new.by_type.1,
            old.as_ref()
                .map_or("-".into(), |o| o.counts.systems_solved.to_string()),
            old.as_ref()
                .map_or("-".into(), |o| format!("{:.2}", o.secs)),
            new.counts.systems_solved,
            new.secs,
            old.as_ref()
                .map_or("-".into(), |o| format!("{:.2}×", o.secs / new.secs)),
            old.as_ref()
                .map_or("-".into(), |o| format!("{:.1}", per_fixture(&o.counts))),
            per_fixture(&new.counts)
        )?;
    }
    let Some(block) = block else {
        return Ok(());
    };
    if a.block_max_grid > 0 {
        outln!()?;
        outln!(
            "The machined block ({}: {} faces; 25 mm pitch, 6 heights 10 mm apart, locator radius 6 mm), both types, P+S and the exact rules (targets: at most 50 systems per fixture at K = 4, K = 6 in under 5 minutes on 2 cores, first fixtures within a second):",
            a.block,
            block.face_count()
        )?;
        outln!()?;
        outln!("| K | face quadruples | candidates after the rules | systems solved | fixtures | systems per fixture | first fixture (s) | time (s) | old: systems solved | old: systems per fixture | old: time (s) |")?;
        outln!("|---|---|---|---|---|---|---|---|---|---|---|")?;
        for k in 3..=a.block_max_grid {
            let p = block_params(k);
            let label = format!("block K = {k}");
            let show = Some(Show {
                label: &label,
                quiet: a.quiet.quiet,
            });
            let new = enumerate(&block, &p, true, Shard::WHOLE, show)?;
            let old = if k <= a.block_old_grid {
                Some(enumerate(&block, &p, false, Shard::WHOLE, show)?)
            } else {
                None
            };
            if let Some(o) = &old {
                if o.counts.fixtures != new.counts.fixtures {
                    anyhow::bail!(
                        "block K = {k}: the old and new algorithms disagree ({} against {} fixtures)",
                        o.counts.fixtures,
                        new.counts.fixtures
                    );
                }
            }
            outln!(
                "| {k} | {} | {} | {} | {} | {:.1} | {} | {:.1} | {} | {} | {} |",
                new.counts.face_quadruples,
                new.counts.candidates,
                new.counts.systems_solved,
                new.counts.fixtures,
                per_fixture(&new.counts),
                new.first.map_or("-".into(), |f| format!("{f:.2}")),
                new.secs,
                old.as_ref()
                    .map_or("-".into(), |o| o.counts.systems_solved.to_string()),
                old.as_ref()
                    .map_or("-".into(), |o| format!("{:.1}", per_fixture(&o.counts))),
                old.as_ref()
                    .map_or("-".into(), |o| format!("{:.1}", o.secs)),
            )?;
        }
    }
    if a.shard_grid > 0 {
        shards(&block, a.shard_grid, a.quiet.quiet)?;
    }
    if a.project_grid > 0 {
        project(
            &block,
            a.project_grid,
            a.project_shards,
            a.project_sample,
            a.quiet.quiet,
        )?;
    }
    Ok(())
}

/// Run `f` on a pool of `n` threads.
fn on_threads<T: Send>(n: usize, f: impl FnOnce() -> T + Send) -> anyhow::Result<T> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build()?;
    Ok(pool.install(f))
}

/// 1 against 2 local shards of the block, one thread per shard.
fn shards(block: &ConvexPolyhedron, k: usize, quiet: bool) -> anyhow::Result<()> {
    let p = block_params(k);
    let show = |label| Some(Show { label, quiet });
    let one = on_threads(1, || {
        enumerate(block, &p, true, Shard::WHOLE, show("1 shard"))
    })??;
    let t = Instant::now();
    let (a, b) = std::thread::scope(|s| {
        let h0 = s.spawn(|| {
            on_threads(1, || {
                enumerate(
                    block,
                    &p,
                    true,
                    Shard { index: 0, count: 2 },
                    show("2 shards (shard 0)"),
                )
            })
        });
        let h1 = s.spawn(|| {
            on_threads(1, || {
                enumerate(block, &p, true, Shard { index: 1, count: 2 }, None)
            })
        });
        (h0.join(), h1.join())
    });
    let wall = t.elapsed().as_secs_f64();
    let a = a.map_err(|_| anyhow::anyhow!("shard 0 panicked"))???;
    let b = b.map_err(|_| anyhow::anyhow!("shard 1 panicked"))???;
    let merged = a.counts.fixtures + b.counts.fixtures;
    if merged != one.counts.fixtures {
        anyhow::bail!(
            "the two shards found {merged} fixtures, one run {}",
            one.counts.fixtures
        );
    }
    outln!()?;
    outln!("Local shards of the block at K = {k} (each shard one thread; the 2 shards run at the same time):")?;
    outln!()?;
    outln!("| shards | fixtures | wall time (s) | shard times (s) | speed-up |")?;
    outln!("|---|---|---|---|---|")?;
    outln!(
        "| 1 | {} | {:.2} | {:.2} | 1× |",
        one.counts.fixtures,
        one.secs,
        one.secs
    )?;
    outln!(
        "| 2 | {} ({} + {}) | {:.2} | {:.2}, {:.2} | {:.2}× |",
        merged,
        a.counts.fixtures,
        b.counts.fixtures,
        wall,
        a.secs,
        b.secs,
        one.secs / wall
    )?;
    Ok(())
}

/// Project the wall time of the block at grid `k` on `n` cores: run
/// `sample` of the `n` shards (one thread each), measure seconds per
/// estimated candidate, and apply it to every shard's estimate.
fn project(
    block: &ConvexPolyhedron,
    k: usize,
    n: usize,
    sample: usize,
    quiet: bool,
) -> anyhow::Result<()> {
    let p = block_params(k);
    let opts = SearchOptions {
        types: TypeSelection::Both,
        pruning: Pruning::Full,
        solve: true,
    };
    let t = Instant::now();
    let base = RunOptions::for_pruning(Pruning::Full);
    let whole = plan(block, &p, &opts, &base)?;
    let plan_secs = t.elapsed().as_secs_f64();
    let loads: Vec<u64> = (0..n)
        .map(|i| {
            let mine = ics_fixture::work::shard_units(&whole.units, Shard { index: i, count: n });
            mine.iter().map(|&u| whole.units[u].cost).sum()
        })
        .collect();
    let total: u64 = loads.iter().sum();
    let mut rates = Vec::new();
    let mut rows = Vec::new();
    // Shards spread over the list (0, n/sample, ...).
    for j in 0..sample {
        let i = j * n / sample;
        let shard = Shard { index: i, count: n };
        let label = format!("projection: shard {i}/{n}");
        let show = Some(Show {
            label: &label,
            quiet,
        });
        let r = on_threads(1, || enumerate(block, &p, true, shard, show))??;
        rates.push(r.secs / loads[i].max(1) as f64);
        rows.push((
            i,
            loads[i],
            r.secs,
            r.counts.fixtures,
            r.counts.systems_solved,
        ));
    }
    let rate_max = rates.iter().cloned().fold(0.0, f64::max);
    let rate_mean = rates.iter().sum::<f64>() / rates.len() as f64;
    let busiest = *loads.iter().max().unwrap_or(&0);
    outln!()?;
    outln!(
        "Projection of the block at K = {k} on {n} cores: {} units of work, {} estimated candidates in all (planning {:.2} s), split into {n} shards by estimated cost (busiest shard {} , lightest {}); measured shards (one thread each):",
        whole.units.len(),
        total,
        plan_secs,
        busiest,
        loads.iter().min().unwrap_or(&0)
    )?;
    outln!()?;
    outln!("| shard | estimated candidates | time (s) | fixtures | systems solved | µs per estimated candidate |")?;
    outln!("|---|---|---|---|---|---|")?;
    for (i, l, s, f, sys) in &rows {
        outln!(
            "| {i}/{n} | {l} | {s:.2} | {f} | {sys} | {:.3} |",
            s / (*l).max(1) as f64 * 1e6
        )?;
    }
    outln!()?;
    outln!(
        "projected wall time on {n} cores: {:.1} s (the busiest shard at the measured mean rate; {:.1} s at the slowest measured rate), plus about {:.1} s of planning per shard; one core would need about {:.0} s",
        busiest as f64 * rate_mean,
        busiest as f64 * rate_max,
        plan_secs,
        total as f64 * rate_mean
    )?;
    Ok(())
}

/// Mean eigen-solver time per system over `problems`, on this thread
/// (median of 5 passes).
fn eigen_time(problems: &[PoseProblem]) -> (f64, usize) {
    let mut times = Vec::new();
    let mut n = 0;
    for _ in 0..5 {
        let t = Instant::now();
        n = problems.iter().map(|p| solve_pose(p).len()).sum();
        times.push(t.elapsed().as_secs_f64() / problems.len() as f64);
    }
    times.sort_by(|a, b| a.total_cmp(b));
    (times[2], n)
}

pub fn pose(a: PoseBench) -> anyhow::Result<()> {
    if a.instances == 0 || a.timed == 0 {
        crate::bad_input!("--instances and --timed must be positive");
    }
    outln!(
        "ics bench pose: planted random instances (ics_fixture::planted, seeds 0..), {} threads",
        threads()
    )?;
    outln!()?;
    // 1. Speed of the eigen solver, one core.
    let timed: Vec<PoseProblem> = (0..a.timed as u64).map(|s| planted_problem(s).0).collect();
    let (eig, nsol) = eigen_time(&timed);
    outln!(
        "eigen solver: {:.2} µs per system on one core ({} systems, {:.2} real poses each; target ≤ 5 µs: {})",
        eig * 1e6,
        timed.len(),
        nsol as f64 / timed.len() as f64,
        if eig <= 5e-6 { "met" } else { "NOT met" }
    )?;
    // 2. Completeness against the tight homotopy reference.
    let t = Instant::now();
    let bar = crate::progress::Progress::new(
        a.instances as u64,
        "homotopy reference (instances)",
        a.quiet.quiet,
    );
    let done = std::sync::atomic::AtomicU64::new(0);
    let rows: Vec<(usize, usize, usize, usize, bool, usize)> = (0..a.instances as u64)
        .into_par_iter()
        .map(|s| {
            bar.set(done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1);
            let (p, _, _, delta) = planted_problem(s);
            let eig = solve_pose(&p);
            let r = reference_solutions(&p, 3);
            let close = |x: f64, y: f64| (x - y).abs() < 1e-6 * (1.0 + y.abs());
            let missed = r
                .proper_real
                .iter()
                .filter(|s| !eig.iter().any(|e| close(e.delta, s.delta)))
                .count();
            let extra = eig
                .iter()
                .filter(|e| !r.proper_real.iter().any(|s| close(e.delta, s.delta)))
                .count();
            let planted = eig.iter().any(|e| close(e.delta, delta));
            (
                r.finite,
                missed,
                extra,
                eig.len(),
                planted,
                r.proper_real.len() + r.mirror_real,
            )
        })
        .collect();
    bar.finish();
    let hom = t.elapsed().as_secs_f64() * threads() as f64 / a.instances as f64;
    let complete = rows.iter().filter(|r| r.0 == 8).count();
    let missed: usize = rows.iter().map(|r| r.1).sum();
    let extra: usize = rows.iter().filter(|r| r.0 == 8).map(|r| r.2).sum();
    let extra_incomplete: usize = rows.iter().filter(|r| r.0 != 8).map(|r| r.2).sum();
    let poses: usize = rows.iter().map(|r| r.3).sum();
    let planted = rows.iter().filter(|r| r.4).count();
    let worst = (0..a.instances as u64)
        .map(|s| {
            solve_pose(&planted_problem(s).0)
                .iter()
                .map(|x| x.residual)
                .fold(0.0, f64::max)
        })
        .fold(0.0, f64::max);
    outln!()?;
    outln!("| instances | reference with all 8 finite solutions | real poses (eigen) | missed by eigen | eigen not in a complete reference | eigen not in an incomplete reference | planted pose found | worst residual |")?;
    outln!("|---|---|---|---|---|---|---|---|")?;
    outln!("| {} | {complete} | {poses} | {missed} | {extra} | {extra_incomplete} | {planted} | {worst:.1e} |", a.instances)?;
    outln!()?;
    outln!(
        "homotopy reference (thesis system, Bézout 64, tight tolerances, up to 3 runs): {:.1} ms per system per thread; eigen solver {:.0}× faster",
        hom * 1e3,
        hom / eig
    )?;
    if missed > 0 || extra > 0 {
        anyhow::bail!(
            "the eigen solver and the complete references disagree: {missed} missed, {extra} extra"
        );
    }
    if a.phc {
        phc(&eig)?;
    }
    Ok(())
}

fn phc(eig: &f64) -> anyhow::Result<()> {
    let probe = Command::new("phc").arg("--version").output();
    if probe.is_err() {
        crate::bad_input!("phc not found: install the Debian package `phcpack`");
    }
    let dir = std::env::temp_dir().join(format!("ics-phc-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let n = 100;
    let mut total = 0.0;
    let mut ours = 0.0;
    let mut agree = 0;
    let mut real_phc = 0usize;
    for s in 0..n as u64 {
        let (p, _, _, _) = planted_problem(s);
        let sys = ThesisSystem::new(&p);
        let input = dir.join(format!("sys{s}.phc"));
        let output = dir.join(format!("sys{s}.out"));
        std::fs::write(&input, sys.system.to_phc())?;
        let t = Instant::now();
        let st = Command::new("phc")
            .arg("-b")
            .arg(&input)
            .arg(&output)
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .status()?;
        total += t.elapsed().as_secs_f64();
        if !st.success() {
            anyhow::bail!("phc failed on system {s}");
        }
        let text = std::fs::read_to_string(&output)?;
        let count = text
            .lines()
            .rev()
            .find_map(|l| {
                l.trim().strip_prefix("Number of real solutions").map(|r| {
                    r.trim_start_matches([' ', ':'])
                        .trim_end_matches('.')
                        .trim()
                        .parse::<usize>()
                })
            })
            .transpose()?
            .unwrap_or(0);
        real_phc += count;
        let t = Instant::now();
        let r = ics_core::homotopy::solve_total_degree(&sys.system, &HomotopyOptions::default());
        ours += t.elapsed().as_secs_f64();
        let reference = reference_solutions(&p, 3);
        if count == reference.proper_real.len() + reference.mirror_real {
            agree += 1;
        }
        let _ = r;
    }
    let _ = std::fs::remove_dir_all(&dir);
    outln!()?;
    outln!("| on the same {n} systems | time per system | vs eigen |")?;
    outln!("|---|---|---|")?;
    outln!(
        "| PHCpack `phc -b` (blackbox, process included) | {:.1} ms | {:.0}× |",
        total / n as f64 * 1e3,
        total / n as f64 / eig
    )?;
    outln!(
        "| ics homotopy (default tolerances) | {:.1} ms | {:.0}× |",
        ours / n as f64 * 1e3,
        ours / n as f64 / eig
    )?;
    outln!("| ics eigen solver | {:.2} µs | 1× |", eig * 1e6)?;
    outln!()?;
    outln!("PHCpack real solutions (proper and mirror): {real_phc} in total; the count agrees with the ics reference on {agree} of {n} systems.")?;
    Ok(())
}
