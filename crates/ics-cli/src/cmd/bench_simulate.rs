//! `ics bench simulate`: the physics checks of issue 11 at full sample
//! counts (gripper closings from V(δ*) on three parts, perturbed executions
//! of the demo robot plan, and the jam table with friction).

use crate::bad_input;
use crate::progress::Progress;
use clap::Args;
use ics_core::math::{Pose2, Real};
use ics_gripper::{enumerate_grasps, GripperParams, Pruning};
use ics_robots::{plan, PlanOptions};
use ics_sim::input::{grasp_settings, Kind};
use ics_sim::navigation::NavigationInput;
use ics_sim::report::SimReport;
use ics_sim::robot_plan::RobotPlanInput;
use ics_sim::run::{run, Loaded};
use ics_sim::SimOptions;

/// Arguments of `ics bench simulate`.
#[derive(Args, Debug)]
pub struct SimulateBench {
    /// Random starts in V(δ*) per part
    #[arg(long, default_value_t = 200)]
    pub samples: usize,
    /// Perturbed executions of the demo robot plan
    #[arg(long, default_value_t = 200)]
    pub robot_samples: usize,
    /// Perturbed executions of the demo navigation among obstacles (ch. 6)
    #[arg(long, default_value_t = 200)]
    pub navigation_samples: usize,
    /// Push grasps per friction coefficient
    #[arg(long, default_value_t = 200)]
    pub push_samples: usize,
    /// Friction coefficients of the jam table (comma-separated)
    #[arg(long, default_value = "0.1,0.3")]
    pub friction: String,
    /// The irregular test part (not in the built-in library)
    #[arg(long, default_value = "data/parts/irregular_heptahedron.off")]
    pub irregular: String,
    /// Master seed
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

fn row(name: &str, r: &SimReport) -> Vec<String> {
    vec![
        name.to_string(),
        r.runs.to_string(),
        format!("{} ({:.1}%)", r.successes, 100.0 * r.success_rate),
        r.left_region.to_string(),
        format!("{:.1e}", r.position_error.p99),
        format!("{:.1e}", r.position_error.max),
        format!("{:.1e}", r.rotation_error.p99),
        format!("{:.1e}", r.rotation_error.max),
        format!("{:.1e}", r.engine.measured_penetration / r.engine.scale),
        format!("{:.1}", r.seconds),
    ]
}

fn print_table(head: &[&str], rows: &[Vec<String>]) -> anyhow::Result<()> {
    let w: Vec<usize> = (0..head.len())
        .map(|k| {
            rows.iter()
                .map(|r| r[k].chars().count())
                .chain([head[k].chars().count()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |cells: Vec<String>| {
        cells
            .iter()
            .enumerate()
            .map(|(k, c)| format!("{c:<width$}", width = w[k]))
            .collect::<Vec<_>>()
            .join("  ")
    };
    crate::outln!("{}", line(head.iter().map(|s| s.to_string()).collect()))?;
    for r in rows {
        crate::outln!("{}", line(r.clone()))?;
    }
    Ok(())
}

pub fn simulate(a: SimulateBench) -> anyhow::Result<()> {
    if a.samples == 0 || a.robot_samples == 0 || a.navigation_samples == 0 || a.push_samples == 0 {
        bad_input!("sample counts must be positive");
    }
    let frictions: Vec<Real> = a
        .friction
        .split(',')
        .map(|s| s.trim().parse::<Real>())
        .collect::<Result<_, _>>()
        .map_err(|_| {
            anyhow::Error::new(crate::error::InputError(format!(
                "--friction: '{}' is not a list of numbers",
                a.friction
            )))
        })?;
    if frictions.iter().any(|m| !(m.is_finite() && *m > 0.0)) {
        bad_input!("--friction: coefficients must be positive");
    }
    let (iname, irregular) = ics_io::load_polyhedron(&a.irregular)?;
    let quiet = a.quiet;
    let opts = |samples: usize| SimOptions {
        samples,
        seed: a.seed,
        traces: 0,
        ..Default::default()
    };
    let head = [
        "scenario",
        "runs",
        "at the planned pose",
        "left region",
        "pos p99",
        "pos max",
        "rot p99",
        "rot max",
        "penetration/L",
        "s",
    ];
    let mut rows = Vec::new();
    let mut failures = Vec::new();
    let params = GripperParams::default();
    for (name, part) in [
        (
            "tetrahedron".to_string(),
            ics_core::shapes::builtin_tetrahedron(),
        ),
        (
            "decahedron".to_string(),
            ics_core::shapes::builtin_decahedron(),
        ),
        (iname.clone(), irregular),
    ] {
        let set = enumerate_grasps(&part, &params, Pruning::Full, &|_| {})?;
        let l = Loaded::Grasps {
            settings: grasp_settings(&part, &params, &set.grasps),
            part,
            params,
        };
        let bar = Progress::new(a.samples as u64, &format!("closing on {name}"), quiet);
        let r = run(Kind::Grasp, &l, &opts(a.samples), &|n, _| bar.set(n as u64));
        bar.finish();
        rows.push(row(&format!("gripper closing, {name}"), &r));
        if r.unstable_bottom[0] > 0 {
            rows.push(vec![
                format!("  of which on bottom faces it does not rest on"),
                r.unstable_bottom[0].to_string(),
                format!("{} failed", r.unstable_bottom[1]),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
                String::new(),
            ]);
        }
        failures.extend(r.failures.iter().map(|f| (name.clone(), f.clone())));
    }
    // The demo robot plan (ics demo, "three disc robots").
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let p = plan(
        &tri,
        31.0,
        Pose2::identity(),
        Pose2::new(300.0, 100.0, 1.0),
        &PlanOptions::default(),
    )?;
    let l = Loaded::Robots(Box::new(RobotPlanInput::from_plan(&tri, &p, &[])));
    let bar = Progress::new(a.robot_samples as u64, "robot plan executions", quiet);
    let r = run(Kind::RobotsPlan, &l, &opts(a.robot_samples), &|n, _| {
        bar.set(n as u64)
    });
    bar.finish();
    rows.push(row(
        &format!("robots plan (demo, {} steps), perturbed", p.steps.len()),
        &r,
    ));
    failures.extend(
        r.failures
            .iter()
            .map(|f| ("robots plan".to_string(), f.clone())),
    );
    // The demo navigation (ics demo, ch. 6): the triangle among the walls
    // of data/parts/obstacles.json.
    let (obstacles, start, goal) = ics_robots::scenes::demo();
    let set = ics_robots::clearance::ObstacleSet::new(obstacles.clone());
    let nav = ics_robots::navigate::navigate(
        &tri,
        31.0,
        &set,
        start,
        goal,
        &ics_robots::navigate::NavigateOptions::default(),
    )?;
    let input = NavigationInput::from_navigation(&nav, &obstacles).map_err(anyhow::Error::msg)?;
    let groups = input.groups.len();
    let perturbable = input
        .groups
        .windows(2)
        .filter(|w| w[0].discs_clear && w[1].discs_clear)
        .count();
    let l_nav = Loaded::Navigation(Box::new(input));
    let bar = Progress::new(a.navigation_samples as u64, "navigation executions", quiet);
    let r = run(
        Kind::RobotsNavigate,
        &l_nav,
        &opts(a.navigation_samples),
        &|n, _| bar.set(n as u64),
    );
    bar.finish();
    rows.push(row(
        &format!(
            "robots navigate (demo, {groups} groups, {perturbable} perturbed), {} touched an obstacle",
            r.touched_obstacle
        ),
        &r,
    ));
    failures.extend(
        r.failures
            .iter()
            .map(|f| ("robots navigate".to_string(), f.clone())),
    );
    crate::outln!("ics bench simulate (seed {}):", a.seed)?;
    print_table(&head, &rows)?;
    // The jam table.
    let mut jam_rows = Vec::new();
    for mu in frictions {
        let o = SimOptions {
            friction: Some(mu),
            ..opts(a.push_samples)
        };
        let bar = Progress::new(
            a.push_samples as u64,
            &format!("push grasps μ = {mu}"),
            quiet,
        );
        let r = run(Kind::RobotsPlan, &l, &o, &|n, _| bar.set(n as u64));
        bar.finish();
        if let Some(t) = &r.jam_table {
            let range = t
                .predicted
                .as_ref()
                .map(|p| format!("[{:.4}, {:.4}]", p.lo, p.hi))
                .unwrap_or_else(|| "none".into());
            let lp = t
                .lp_scan_difference
                .map(|d| format!("{d:.1e}"))
                .unwrap_or_else(|| "none".into());
            jam_rows.push(vec![
                format!("{mu}"),
                range,
                lp,
                format!("{}/{}", t.started_inside_jammed, t.started_inside),
                format!("{}/{}", t.started_outside_jammed, t.started_outside),
                format!("{:.1}%", 100.0 * t.jammed_started_inside),
                format!("{:.1}%", 100.0 * t.jammed_three_contact_inside),
                format!("{:.1}%", 100.0 * t.jammed_final_inside),
                t.unfinished.to_string(),
                format!("{:.1}", r.seconds),
            ]);
        }
    }
    crate::outln!()?;
    print_table(
        &[
            "μ",
            "predicted jam range (rad)",
            "LP scan differs by",
            "jammed/started inside",
            "jammed/started outside",
            "jams that started inside",
            "inside at 3 contacts",
            "stopped inside",
            "unfinished",
            "s",
        ],
        &jam_rows,
    )?;
    if !failures.is_empty() {
        crate::outln!()?;
        crate::outln!("failed runs (replay: ics simulate RESULT.json --replay SEED):")?;
        for (name, f) in &failures {
            crate::outln!(
                "  {name}: run {} seed {} grasp {:?} start [{:.6}, {:.6}, {:.6}] pos {:.1e} rot {:.1e} region {:.1e} tilt {:?} stable bottom {:?}",
                f.run, f.seed, f.grasp, f.start[0], f.start[1], f.start[2], f.position_error, f.rotation_error, f.region_margin, f.max_tilt, f.bottom_stable
            )?;
        }
    }
    Ok(())
}
