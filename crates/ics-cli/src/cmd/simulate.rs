//! `ics simulate RESULT.json`: check a planner's result in a physics engine
//! (rapier): gripper closings from V(δ*), whole in-hand plans, perturbed
//! robot plans and navigations, push grasps with friction.

use crate::bad_input;
use crate::error::InputError;
use crate::out::OutDir;
use crate::progress::Progress;
use clap::Args;
use ics_core::math::Real;
use ics_sim::report::{SimReport, Trace};
use ics_sim::run::{load, run, Loaded};
use ics_sim::SimOptions;
use std::path::PathBuf;

/// Arguments of `ics simulate`.
#[derive(Args, Debug)]
pub struct SimulateArgs {
    /// The JSON printed by `ics grasp --with-ics`, `ics manipulate`, `ics robots plan`, `ics robots navigate` or `ics robots follow`
    pub result: PathBuf,
    /// Number of runs (random starts in the planned region; for plans the first run is the nominal one)
    #[arg(long, default_value_t = 200)]
    pub samples: usize,
    /// Coulomb friction μ = tan α_f between the pins/robots and the part; on a robots plan it runs
    /// the push grasps of ch. 7 and tabulates the jams
    #[arg(long, allow_hyphen_values = true)]
    pub friction: Option<Real>,
    /// Master seed (run i uses its own seed derived from it, printed with each run)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Run only the run whose seed is given (from a report's `failures[k].seed`)
    #[arg(long, value_name = "SEED")]
    pub replay: Option<u64>,
    /// Obstacles of a robots plan or navigation made with --obstacles (their JSON does not list them)
    #[arg(long, value_name = "FILE")]
    pub obstacles: Option<PathBuf>,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write pictures of a few runs' trajectories over the planned region into DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

fn pictures(l: &Loaded, r: &SimReport) -> Vec<(String, String)> {
    let mut out = Vec::new();
    match l {
        Loaded::Grasps {
            settings, params, ..
        } => {
            // One picture pair per grasp that has traced runs.
            let mut by_grasp: std::collections::BTreeMap<
                usize,
                Vec<&[ics_sim::closing::TracePoint]>,
            > = Default::default();
            for t in &r.traces {
                if let Trace::Gripper { grasp, points, .. } = t {
                    by_grasp.entry(*grasp).or_default().push(points);
                }
            }
            for (g, runs) in by_grasp {
                let Some((_, s)) = settings.iter().find(|(i, _)| *i == g) else {
                    continue;
                };
                let lift = s.lift as Real * params.height_step;
                out.push((
                    format!("grasp-{g:04}-paths.svg"),
                    ics_viz::sim::gripper_paths(
                        s,
                        &runs,
                        &format!("grasp {g}: runs over the slices T(δ*, θ)"),
                    ),
                ));
                out.push((
                    format!("grasp-{g:04}-sinusoid.svg"),
                    ics_viz::sim::gripper_sinusoid(
                        s,
                        &runs,
                        lift,
                        &format!("grasp {g}: θ while the jaws close"),
                    ),
                ));
            }
        }
        Loaded::InHand { plan, .. } => {
            let runs: Vec<&[ics_sim::closing::TracePoint]> = r
                .traces
                .iter()
                .filter_map(|t| match t {
                    Trace::Gripper { points, .. } => Some(points.as_slice()),
                    _ => None,
                })
                .collect();
            if let Some(first) = plan.first() {
                out.push((
                    "in-hand-first-step.svg".into(),
                    ics_viz::sim::gripper_paths(
                        first,
                        &runs,
                        "in-hand plan: paths over the first node's V(δ*)",
                    ),
                ));
            }
        }
        Loaded::Robots(p) => {
            out.push((
                "robots-paths.svg".into(),
                ics_viz::sim::robots_paths(
                    p,
                    &robot_runs(r),
                    "simulated runs over the planned immobilized poses",
                ),
            ));
        }
        Loaded::Navigation(p) => {
            out.push((
                "navigation-paths.svg".into(),
                ics_viz::sim::navigation_paths(
                    p,
                    &robot_runs(r),
                    "simulated runs over the plan's poses (start discs dashed)",
                ),
            ));
        }
    }
    out
}

type RobotTrace = [(ics_core::math::Pose2, [ics_core::math::Point2; 3])];

fn robot_runs(r: &SimReport) -> Vec<&RobotTrace> {
    r.traces
        .iter()
        .filter_map(|t| match t {
            Trace::Robots { points, .. } => Some(points.as_slice()),
            _ => None,
        })
        .collect()
}

fn print_text(r: &SimReport) -> anyhow::Result<()> {
    crate::outln!(
        "{} ({:?}): {} runs, {} at the planned pose ({:.1}%), {} left the planned region{}, {:.2} s",
        r.input,
        r.scenario,
        r.runs,
        r.successes,
        100.0 * r.success_rate,
        r.left_region,
        if r.touched_obstacle > 0 {
            format!(", {} touched an obstacle", r.touched_obstacle)
        } else {
            String::new()
        },
        r.seconds
    )?;
    crate::outln!(
        "  position error / L: median {:.2e}, p99 {:.2e}, max {:.2e}; rotation error (rad): median {:.2e}, p99 {:.2e}, max {:.2e}",
        r.position_error.median,
        r.position_error.p99,
        r.position_error.max,
        r.rotation_error.median,
        r.rotation_error.p99,
        r.rotation_error.max
    )?;
    crate::outln!(
        "  engine {}: slop {:.2e}, prediction distance {:.2e}, deepest settled penetration {:.2e} (L = {:.4})",
        r.engine.engine,
        r.engine.allowed_linear_error,
        r.engine.prediction_distance,
        r.engine.measured_penetration,
        r.engine.scale
    )?;
    if r.unstable_bottom[0] > 0 {
        crate::outln!(
            "  {} runs on bottom faces the part does not rest on under gravity alone (its centroid projects outside them); {} of them failed",
            r.unstable_bottom[0], r.unstable_bottom[1]
        )?;
    }
    if r.degenerate_grasps > 0 {
        crate::outln!(
            "  {} grasps left out: their V(δ*) is a single point (δ* = δ₀)",
            r.degenerate_grasps
        )?;
    }
    if let Some(j) = &r.jam_table {
        if let Some(p) = &j.predicted {
            crate::outln!(
                "  predicted jamming range [{:.4}, {:.4}] rad ({})",
                p.lo,
                p.hi,
                p.source
            )?;
        }
        if let (Some(l), Some(d)) = (&j.lp_scan, j.lp_scan_difference) {
            crate::outln!(
                "  brute-force LP scan of the same push [{:.4}, {:.4}] rad (ends differ by {:.1e})",
                l.lo,
                l.hi,
                d
            )?;
        }
        crate::outln!("  μ = {}: started inside the range: {} runs, {} jammed; outside: {} runs, {} jammed; unfinished {}", j.friction, j.started_inside, j.started_inside_jammed, j.started_outside, j.started_outside_jammed, j.unfinished)?;
        crate::outln!(
            "  of the {} jammed runs: {:.1}% started inside, {:.1}% were inside at three contacts, {:.1}% stopped inside",
            j.jammed,
            100.0 * j.jammed_started_inside,
            100.0 * j.jammed_three_contact_inside,
            100.0 * j.jammed_final_inside
        )?;
    }
    for f in r.failures.iter().take(10) {
        crate::outln!(
            "  failed run {} (seed {}, replay with --replay {}): start [{:.6}, {:.6}, {:.6}], position error {:.2e}, rotation error {:.2e}, region margin {:.2e}",
            f.run, f.seed, f.seed, f.start[0], f.start[1], f.start[2], f.position_error, f.rotation_error, f.region_margin
        )?;
    }
    Ok(())
}

pub fn run_cmd(a: SimulateArgs) -> anyhow::Result<()> {
    if a.samples == 0 || a.samples > 1_000_000 {
        bad_input!(
            "--samples must be between 1 and 1000000 (got {})",
            a.samples
        );
    }
    if let Some(mu) = a.friction {
        if !(mu.is_finite() && mu >= 0.0) {
            bad_input!("--friction must be a finite non-negative coefficient (got {mu})");
        }
    }
    let svg = a.svg.as_deref().map(OutDir::prepare).transpose()?;
    let shown = a.result.display().to_string();
    let text = match std::fs::read_to_string(&a.result) {
        Ok(t) => t,
        Err(e) => bad_input!("{shown}: cannot read: {e}"),
    };
    let v: serde_json::Value = match serde_json::from_str(&text) {
        Ok(v) => v,
        Err(e) => bad_input!("{shown}: not JSON: {e}"),
    };
    let obstacles = match &a.obstacles {
        Some(f) => Some(ics_io::load_obstacles_file(f)?),
        None => None,
    };
    let (kind, loaded) =
        load(&v, obstacles).map_err(|e| anyhow::Error::new(InputError(format!("{shown}: {e}"))))?;
    let o = SimOptions {
        samples: a.samples,
        friction: a.friction,
        seed: a.seed,
        replay: a.replay,
        ..Default::default()
    };
    let total = if a.replay.is_some() { 1 } else { a.samples };
    let bar = Progress::new(total as u64, "runs", a.quiet);
    let report = run(kind, &loaded, &o, &|n, _| bar.set(n as u64));
    bar.finish();
    if let Some(d) = svg {
        for (f, text) in pictures(&loaded, &report) {
            d.write(&f, text)?;
        }
        d.commit()?;
    }
    if a.json {
        return crate::out::print_json("simulate", &report);
    }
    print_text(&report)?;
    if let Some(d) = &a.svg {
        crate::outln!("wrote pictures to {}", d.display())?;
    }
    Ok(())
}
