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
    #[command(flatten)]
    pub quiet: crate::opts::QuietOpt,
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
    // Progress in runs: three polygons and two scenes, `repeat` runs each,
    // then the cage bounds.
    let bar =
        crate::progress::Progress::new(5 * a.repeat as u64 + 1, "bench robots", a.quiet.quiet);
    let mut runs = 0u64;
    let mut ran = || {
        runs += 1;
        bar.set(runs);
    };
    let mut rng = ics_core::rng::SplitMix64::new(10);
    let ten = {
        let mut ang: Vec<Real> = (0..10)
            .map(|k| 0.628 * k as Real + rng.uniform(-0.15, 0.15))
            .collect();
        ang.sort_by(|x, y| x.total_cmp(y));
        ics_core::geometry::ConvexPolygon::new(
            ang.iter()
                .map(|t| ics_core::math::Point2::new(50.0 * t.cos(), 50.0 * t.sin()))
                .collect(),
            &ics_core::Tolerances::default(),
        )?
    };
    for (name, poly, r) in [
        (
            "triangle",
            ics_core::shapes::equilateral_triangle(125.0),
            31.0,
        ),
        (
            "pentagon",
            ics_core::shapes::irregular_pentagon(100.0),
            10.0,
        ),
        ("10-gon", ten, 5.0),
    ] {
        let mut times = Vec::new();
        let mut last = Vec::new();
        for _ in 0..a.repeat {
            let t = Instant::now();
            last = all_micads(&poly, r);
            times.push(t.elapsed().as_secs_f64());
            ran();
        }
        let n = last.len();
        let double = last
            .iter()
            .filter(|t| matches!(&t.micad, Ok(m) if m.case == ics_robots::micad::MicadCase::Double))
            .count();
        let triple = last
            .iter()
            .filter(|t| matches!(&t.micad, Ok(m) if m.case == ics_robots::micad::MicadCase::Triple))
            .count();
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
    for (label, obs) in [
        ("demo (data/parts/obstacles.json)", demo),
        ("demo + clutter", clutter),
    ] {
        let set = ObstacleSet::new(obs);
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..a.repeat {
            let t = Instant::now();
            let nav = navigate(&tri, 31.0, &set, start, goal, &NavigateOptions::default())
                .map_err(|e| anyhow::anyhow!("{label}: {e}"))?;
            times.push(t.elapsed().as_secs_f64());
            last = Some(nav);
            ran();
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
    let r = cage_bound(a.repeat);
    bar.finish();
    r
}

/// The ch. 5 cage bound (the largest distance any polygon point can move
/// while robot m is anywhere in its capture triangle at the planning
/// opening) against the flood fill's reach: the exact envelope bound of
/// this version, the former estimate (64 orientations of T(θ) at robot m's
/// apex, plus 10%), and the largest displacement over the cells a
/// flood fill of the model reaches with robot m at each corner of I (a
/// lower bound of the true reach).
fn cage_bound(_repeat: usize) -> anyhow::Result<()> {
    use ics_robots::envelope::Envelope;
    use ics_robots::flood::{flood_fill_poses, FloodMode, FloodParams, FloodResult, Geometry};
    outln!()?;
    outln!("| polygon | robot | exact bound (envelope) | former estimate (64 θ + 10%) | flood-fill reach | exact / flood | former / flood |")?;
    outln!("|---|---|---|---|---|---|---|")?;
    for (name, poly, r) in [
        (
            "triangle",
            ics_core::shapes::equilateral_triangle(125.0),
            31.0,
        ),
        (
            "pentagon",
            ics_core::shapes::irregular_pentagon(100.0),
            10.0,
        ),
    ] {
        let g = ics_robots::grasp::immobilizable_triples(&poly, r)
            .into_iter()
            .next()
            .expect("an immobilizable triple");
        let caps = ics_robots::motion::capabilities(&g, ics_robots::PlanOptions::default().safety)?;
        for role in &caps.roles {
            let a = &role.analysis;
            let tri = &role.triangle;
            // Former estimate.
            let rng = a
                .range_at(role.plan_delta)
                .unwrap_or([a.theta0(), a.theta0()]);
            let q = a.robots_at(role.plan_delta);
            let reach_v = poly
                .vertices()
                .iter()
                .map(|v| v.coords.norm())
                .fold(0.0, f64::max);
            let mut former: f64 = 0.0;
            for k in 0..=64 {
                let th = rng[0] + (rng[1] - rng[0]) * k as f64 / 64.0;
                for t in ics_robots::cage::free_triangle(&a.grasp.lines, &q, th)
                    .into_iter()
                    .flatten()
                {
                    former = former.max(
                        (t.coords - a.grasp.pose.translation).norm()
                            + (th - a.theta0()).abs() * reach_v,
                    );
                }
            }
            former *= 1.1;
            // Flood fill with robot m at each corner of I.
            let mut flood: f64 = 0.0;
            for v in tri.vertices {
                let mut qq = a.grasp.robots();
                qq[0] = v;
                let env = Envelope::new(&poly, &a.grasp.lines, &qq);
                let Some([lo, hi]) = env.arc() else { continue };
                let th = 0.5 * (lo + hi);
                let t = env.triangle(th);
                let seed = ics_core::math::Pose2 {
                    theta: th,
                    translation: (t[0].coords + t[1].coords + t[2].coords) / 3.0,
                };
                let h = role.plan_delta / 40.0;
                let fp = FloodParams {
                    cell: h,
                    dtheta: (h / (poly.diameter() + 2.0 * r)).min(0.01),
                    bound: 4.0 * poly.diameter(),
                    max_cells: 6_000_000,
                };
                let (res, poses) = flood_fill_poses(
                    &Geometry::Model {
                        lines: a.grasp.lines,
                    },
                    &qq,
                    &seed,
                    FloodMode::Definite,
                    &fp,
                );
                if !matches!(res, FloodResult::Bounded { .. }) {
                    continue;
                }
                for p in poses {
                    for w in poly.vertices() {
                        flood = flood.max((p.apply(w) - a.grasp.pose.apply(w)).norm());
                    }
                }
            }
            outln!(
                "| {name} | {} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |",
                role.mover,
                role.displacement,
                former,
                flood,
                role.displacement / flood,
                former / flood
            )?;
        }
    }
    Ok(())
}
