//! `ics bench robots`: MICaD time per edge triple, navigation time for the
//! demo scene, and the same scene with 1,000 obstacle edges (thesis ch. 6).

use crate::{bad_input, outln};
use clap::Args;
use ics_core::math::Real;
use ics_robots::clearance::ObstacleSet;
use ics_robots::micad::all_micads;
use ics_robots::navigate::{navigate, NavigateOptions};
use ics_robots::scenes;
use std::time::Instant;

/// Arguments of `ics bench robots`.
#[derive(Args, Debug)]
pub struct RobotsBench {
    /// Repetitions per measurement (the median is reported)
    #[arg(long, default_value_t = 5)]
    pub repeat: usize,
    /// Obstacle edges of the cluttered scene
    #[arg(long, default_value_t = 1000)]
    pub edges: usize,
}

fn median(mut v: Vec<Real>) -> Real {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

pub fn robots(a: RobotsBench) -> anyhow::Result<()> {
    if a.repeat == 0 {
        bad_input!("--repeat must be at least 1");
    }
    if a.edges < 8 {
        bad_input!("--edges must be at least 8 (the demo scene's own)");
    }
    outln!("ics bench robots: median of {} runs", a.repeat)?;
    outln!()?;
    outln!("| polygon | robot radius | triples | with discs (double / triple) | time per triple (ms) |")?;
    outln!("|---|---|---|---|---|")?;
    let mut rng = ics_core::rng::SplitMix64::new(10);
    let ten = {
        let mut ang: Vec<Real> = (0..10).map(|k| 0.628 * k as Real + rng.uniform(-0.15, 0.15)).collect();
        ang.sort_by(|x, y| x.total_cmp(y));
        ics_core::geometry::ConvexPolygon::new(
            ang.iter().map(|t| ics_core::math::Point2::new(50.0 * t.cos(), 50.0 * t.sin())).collect(),
            &ics_core::Tolerances::default(),
        )?
    };
    for (name, poly, r) in [
        ("triangle", ics_core::shapes::equilateral_triangle(125.0), 31.0),
        ("pentagon", ics_core::shapes::irregular_pentagon(100.0), 10.0),
        ("10-gon", ten, 5.0),
    ] {
        let mut times = Vec::new();
        let mut last = Vec::new();
        for _ in 0..a.repeat {
            let t = Instant::now();
            last = all_micads(&poly, r);
            times.push(t.elapsed().as_secs_f64());
        }
        let n = last.len();
        let double = last.iter().filter(|t| matches!(&t.micad, Ok(m) if m.case == ics_robots::micad::MicadCase::Double)).count();
        let triple = last.iter().filter(|t| matches!(&t.micad, Ok(m) if m.case == ics_robots::micad::MicadCase::Triple)).count();
        outln!(
            "| {name} | {r} | {n} | {double} / {triple} | {:.3} |",
            1e3 * median(times) / n as Real
        )?;
    }
    outln!()?;
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let (demo, start, goal) = scenes::demo();
    let clutter = scenes::cluttered(a.edges, 7);
    outln!("| scene | obstacle edges | path poses | groups | halvings | global path (ms) | following (ms) | time (ms) | ratio to the demo |")?;
    outln!("|---|---|---|---|---|---|---|---|---|")?;
    let mut base = 0.0;
    for (label, obs) in [("demo (data/parts/obstacles.json)", demo), ("demo + clutter", clutter)] {
        let set = ObstacleSet::new(obs);
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..a.repeat {
            let t = Instant::now();
            let nav = navigate(&tri, 31.0, &set, start, goal, &NavigateOptions::default())
                .map_err(|e| anyhow::anyhow!("{label}: {e}"))?;
            times.push(t.elapsed().as_secs_f64());
            last = Some(nav);
        }
        let nav = last.expect("at least one run");
        let t = median(times);
        if base == 0.0 {
            base = t;
        }
        outln!(
            "| {label} | {} | {} | {} | {} | {:.1} | {:.1} | {:.1} | {:.2} |",
            set.edge_count(),
            nav.path.len(),
            nav.following.advances.len(),
            nav.following.halvings,
            1e3 * nav.seconds[0],
            1e3 * nav.seconds[1],
            1e3 * t,
            t / base
        )?;
    }
    Ok(())
}
