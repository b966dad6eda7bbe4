//! `ics bench fixture` (Table 3.1 and complete enumerations) and
//! `ics bench pose` (the eigen pose solver against homotopy continuation
//! and PHCpack).

use clap::Args;
use ics_core::homotopy::HomotopyOptions;
use ics_fixture::planted::planted_problem;
use ics_fixture::pose::{solve_pose, PoseProblem};
use ics_fixture::system::{reference_solutions, ThesisSystem};
use ics_fixture::{enumerate_fixtures, FixtureParams, Pruning, SearchOptions, TypeSelection};
use rayon::prelude::*;
use std::process::Command;
use std::time::Instant;

/// Arguments of `ics bench fixture`.
#[derive(Args, Debug)]
pub struct FixtureBench {
    /// Largest grid size (the rows run K = 3..max)
    #[arg(long, default_value_t = 6)]
    pub max_grid: usize,
    /// Locator heights
    #[arg(long, default_value_t = 10)]
    pub heights: usize,
    /// Scale the built-in tetrahedron by this factor
    #[arg(long, default_value_t = 1.0)]
    pub scale: f64,
    /// Only count candidates (skip the complete enumerations)
    #[arg(long)]
    pub counts_only: bool,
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
}

fn threads() -> usize {
    rayon::current_num_threads()
}

pub fn fixture(a: FixtureBench) -> anyhow::Result<()> {
    if !(a.scale.is_finite() && a.scale > 0.0) {
        crate::bad_input!("--scale must be positive");
    }
    let (_, part) = ics_io::load_polyhedron("tetrahedron")?;
    let part = part.scaled(a.scale);
    println!(
        "ics bench fixture: built-in tetrahedron (edge {:.3}), H = {}, pitch 1, height step 1, locator radius 0.25, {} threads",
        4.0 * a.scale,
        a.heights,
        threads()
    );
    println!();
    println!("Table 3.1 (candidates per pruning mode):");
    println!();
    println!("| K | type | N | S | P+S | count time (s) |");
    println!("|---|---|---|---|---|---|");
    let grids: Vec<usize> = (3..=a.max_grid.max(3)).collect();
    for &k in &grids {
        let p = FixtureParams {
            grid: k,
            heights: a.heights,
            ..FixtureParams::default()
        };
        for t in [TypeSelection::II, TypeSelection::Both] {
            let s = Instant::now();
            let opts = SearchOptions {
                types: t,
                pruning: Pruning::Full,
                solve: false,
            };
            let c = enumerate_fixtures(&part, &p, &opts, &mut |_| {}, &|_, _| {})?;
            println!(
                "| {k} | {} | {} | {} | {} | {:.2} |",
                t.name(),
                c.candidates_none,
                c.candidates_shells,
                c.candidates_full,
                s.elapsed().as_secs_f64()
            );
        }
    }
    println!();
    println!("Thesis Table 3.1 (type II, tetrahedron of unstated size): K=3 6,377,292 / 267,868 / 223,224; K=4 63,700,992 / 4,429,772 / 3,601,440; K=5 379,687,500 / 20,720,018 / 17,709,408; K=6 1,632,586,752 / 297,104,432 / 237,683,544.");
    if a.counts_only {
        return Ok(());
    }
    println!();
    println!("Complete enumerations (P+S, both types; every candidate solved):");
    println!();
    println!("| K | systems solved | real poses | fixtures (type I / II) | time (s) | µs per system per thread |");
    println!("|---|---|---|---|---|---|");
    for &k in &grids {
        let p = FixtureParams {
            grid: k,
            heights: a.heights,
            ..FixtureParams::default()
        };
        let opts = SearchOptions {
            types: TypeSelection::Both,
            pruning: Pruning::Full,
            solve: true,
        };
        let (mut n1, mut n2) = (0u64, 0u64);
        let s = Instant::now();
        let c = enumerate_fixtures(
            &part,
            &p,
            &opts,
            &mut |f| {
                if f.kind == ics_fixture::FixtureType::I {
                    n1 += 1
                } else {
                    n2 += 1
                }
            },
            &|_, _| {},
        )?;
        let secs = s.elapsed().as_secs_f64();
        println!(
            "| {k} | {} | {} | {} ({n1} / {n2}) | {:.1} | {:.2} |",
            c.systems_solved,
            c.real_poses,
            c.fixtures,
            secs,
            secs * threads() as f64 / c.systems_solved.max(1) as f64 * 1e6
        );
    }
    println!();
    println!("Thesis: 2.5 s per system (homotopy on two networked SPARCstation 10s); no complete enumeration was run.");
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
    println!(
        "ics bench pose: planted random instances (ics_fixture::planted, seeds 0..), {} threads",
        threads()
    );
    println!();
    // 1. Speed of the eigen solver, one core.
    let timed: Vec<PoseProblem> = (0..a.timed as u64).map(|s| planted_problem(s).0).collect();
    let (eig, nsol) = eigen_time(&timed);
    println!(
        "eigen solver: {:.2} µs per system on one core ({} systems, {:.2} real poses each; target ≤ 5 µs: {})",
        eig * 1e6,
        timed.len(),
        nsol as f64 / timed.len() as f64,
        if eig <= 5e-6 { "met" } else { "NOT met" }
    );
    // 2. Completeness against the tight homotopy reference.
    let t = Instant::now();
    let rows: Vec<(usize, usize, usize, usize, bool, usize)> = (0..a.instances as u64)
        .into_par_iter()
        .map(|s| {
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
    println!();
    println!("| instances | reference with all 8 finite solutions | real poses (eigen) | missed by eigen | eigen not in a complete reference | eigen not in an incomplete reference | planted pose found | worst residual |");
    println!("|---|---|---|---|---|---|---|---|");
    println!("| {} | {complete} | {poses} | {missed} | {extra} | {extra_incomplete} | {planted} | {worst:.1e} |", a.instances);
    println!();
    println!(
        "homotopy reference (thesis system, Bézout 64, tight tolerances, up to 3 runs): {:.1} ms per system per thread; eigen solver {:.0}× faster",
        hom * 1e3,
        hom / eig
    );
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
    println!();
    println!("| on the same {n} systems | time per system | vs eigen |");
    println!("|---|---|---|");
    println!(
        "| PHCpack `phc -b` (blackbox, process included) | {:.1} ms | {:.0}× |",
        total / n as f64 * 1e3,
        total / n as f64 / eig
    );
    println!(
        "| ics homotopy (default tolerances) | {:.1} ms | {:.0}× |",
        ours / n as f64 * 1e3,
        ours / n as f64 / eig
    );
    println!("| ics eigen solver | {:.2} µs | 1× |", eig * 1e6);
    println!();
    println!("PHCpack real solutions (proper and mirror): {real_phc} in total; the count agrees with the ics reference on {agree} of {n} systems.");
    Ok(())
}
