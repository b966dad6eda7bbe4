//! `simulate`: read a planner's result, run the matching scenario many
//! times, and summarise.

use crate::closing::{close_on, run_in_hand, Acceptance};
use crate::friction::{lp_jamming_range, predicted_range, push, JamRange, PushOutcome, PushSetup};
use crate::gripper::PinSetting;
use crate::input::{self, InputError, Kind};
use crate::navigation::NavigationInput;
use crate::report::{EngineReport, JamTable, Quantiles, RunRecord, Scenario, SimReport, Trace};
use crate::robot_plan::{execute, nominal, perturb, RobotPlanInput};
use crate::robots::{cage_slice, enclosure_margin};
use crate::sample::{ics_slice, SliceSampler};
use crate::settings::EngineSettings;
use ics_core::geometry::{ConvexPolygon, ConvexPolyhedron};
use ics_core::math::{Pose2, Real};
use ics_core::rng::SplitMix64;
use ics_gripper::GripperParams;
use rayon::prelude::*;
use serde_json::Value;
use std::time::Instant;

/// Options of a simulation.
#[derive(Clone, Debug)]
pub struct SimOptions {
    /// Runs (the first is the nominal execution for plans).
    pub samples: usize,
    /// Robot/pin–part Coulomb coefficient; `Some` on a robots plan runs the
    /// push grasps of ch. 7.
    pub friction: Option<Real>,
    /// Master seed.
    pub seed: u64,
    /// Run only the run with this run seed (from a report's `seed`).
    pub replay: Option<u64>,
    /// Engine settings.
    pub settings: EngineSettings,
    /// Success criteria.
    pub acceptance: Acceptance,
    /// Keep the trajectories of this many runs.
    pub traces: usize,
    /// Obstacles of a robots plan or navigation (their JSON does not list
    /// them).
    pub obstacles: Option<Vec<ConvexPolygon>>,
    /// A jamming range to classify the push grasps by instead of the
    /// friction library's prediction.
    pub jam_range: Option<JamRange>,
}

impl Default for SimOptions {
    fn default() -> Self {
        SimOptions {
            samples: 200,
            friction: None,
            seed: 1,
            replay: None,
            settings: EngineSettings::default(),
            acceptance: Acceptance::default(),
            traces: 4,
            obstacles: None,
            jam_range: None,
        }
    }
}

/// The seed of run `i` (SplitMix64 of the master seed and the index).
pub fn run_seed(seed: u64, i: usize) -> u64 {
    SplitMix64::new(seed ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15)).next_u64()
}

fn seeds(o: &SimOptions) -> Vec<(usize, u64)> {
    match o.replay {
        Some(s) => vec![(0, s)],
        None => (0..o.samples).map(|i| (i, run_seed(o.seed, i))).collect(),
    }
}

/// A planner's result, read and recomputed.
#[derive(Clone, Debug)]
pub enum Loaded {
    /// `ics grasp --with-ics`: `(index in the file, setting)` per grasp.
    Grasps {
        /// The part.
        part: ConvexPolyhedron,
        /// The gripper.
        params: GripperParams,
        /// The grasps with an ICS region.
        settings: Vec<(usize, PinSetting)>,
    },
    /// `ics manipulate`: one setting per plan entry.
    InHand {
        /// The part.
        part: ConvexPolyhedron,
        /// The gripper.
        params: GripperParams,
        /// The plan.
        plan: Vec<PinSetting>,
    },
    /// `ics robots plan`.
    Robots(Box<RobotPlanInput>),
    /// `ics robots navigate` or `ics robots follow`.
    Navigation(Box<NavigationInput>),
}

/// Read the planner result `v` (its JSON); `obstacles` are those of a
/// robots plan or navigation (their JSON does not list them).
pub fn load(
    v: &Value,
    obstacles: Option<Vec<ConvexPolygon>>,
) -> Result<(Kind, Loaded), InputError> {
    let kind = input::detect(v)?;
    let loaded = match kind {
        Kind::Grasp => {
            let (part, params, settings) = input::grasps(v)?;
            Loaded::Grasps {
                part,
                params,
                settings,
            }
        }
        Kind::Manipulate => {
            let (part, params, plan) = input::in_hand_plan(v)?;
            Loaded::InHand { part, params, plan }
        }
        Kind::RobotsPlan => Loaded::Robots(Box::new(input::robot_plan(v, obstacles)?)),
        Kind::RobotsNavigate | Kind::RobotsFollow => {
            Loaded::Navigation(Box::new(input::navigation(v, kind, obstacles)?))
        }
    };
    Ok((kind, loaded))
}

/// Simulate a loaded result; `pf` is told of each finished run.
pub fn run(kind: Kind, l: &Loaded, o: &SimOptions, pf: ProgressFn) -> SimReport {
    let t = Instant::now();
    let mut r = match l {
        Loaded::Grasps {
            part,
            params,
            settings,
        } => gripper_closing(part, params, settings, o, pf),
        Loaded::InHand { part, params, plan } => in_hand(part, params, plan, o, pf),
        Loaded::Robots(p) => match o.friction {
            Some(mu) if mu > 0.0 => push_grasps(p, mu, o, pf),
            _ => robots_plan(p, o, pf),
        },
        Loaded::Navigation(p) => robots_navigation(p, o, pf),
    };
    r.input = kind.name().into();
    r.seconds = t.elapsed().as_secs_f64();
    r
}

/// Simulate the planner result `v` (its JSON): [`load`] then [`run`].
pub fn simulate(v: &Value, o: &SimOptions) -> Result<SimReport, InputError> {
    let (kind, l) = load(v, o.obstacles.clone())?;
    Ok(run(kind, &l, o, &|_, _| {}))
}

/// Called after each finished run with (runs done, runs in total).
pub type ProgressFn<'a> = &'a (dyn Fn(usize, usize) + Sync);

fn tick(p: ProgressFn, done: &std::sync::atomic::AtomicUsize, total: usize) {
    let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
    p(n, total);
}

fn summarise(
    scenario: Scenario,
    engine: EngineReport,
    o: &SimOptions,
    records: Vec<RunRecord>,
) -> SimReport {
    let runs = records.len();
    let successes = records.iter().filter(|r| r.success).count();
    let pe: Vec<Real> = records.iter().map(|r| r.position_error).collect();
    let re: Vec<Real> = records.iter().map(|r| r.rotation_error).collect();
    SimReport {
        input: String::new(),
        scenario,
        seed: o.seed,
        samples: o.samples,
        friction: o.friction.unwrap_or(0.0),
        engine,
        acceptance: o.acceptance,
        runs,
        successes,
        success_rate: if runs > 0 {
            successes as Real / runs as Real
        } else {
            0.0
        },
        left_region: records.iter().filter(|r| !r.stayed).count(),
        touched_obstacle: records
            .iter()
            .filter(|r| r.obstacle_distance.is_some_and(|d| d <= 0.0))
            .count(),
        position_error: Quantiles::of(&pe),
        rotation_error: Quantiles::of(&re),
        jam_table: None,
        in_hand_steps: None,
        unstable_bottom: [
            records
                .iter()
                .filter(|r| r.bottom_stable == Some(false))
                .count(),
            records
                .iter()
                .filter(|r| r.bottom_stable == Some(false) && !(r.success && r.stayed))
                .count(),
        ],
        degenerate_grasps: 0,
        failures: records
            .iter()
            .filter(|r| !r.success || !r.stayed || r.obstacle_distance.is_some_and(|d| d <= 0.0))
            .cloned()
            .collect(),
        records,
        traces: Vec::new(),
        seconds: 0.0,
    }
}

fn engine3(settings: &EngineSettings, scale: Real, pen: Real) -> EngineReport {
    EngineReport {
        engine: "rapier3d-f64 0.36.1".into(),
        settings: *settings,
        scale,
        allowed_linear_error: settings.allowed_linear_error * scale,
        prediction_distance: settings.prediction_distance * scale,
        measured_penetration: pen,
    }
}

fn engine2(settings: &EngineSettings, scale: Real, pen: Real) -> EngineReport {
    EngineReport {
        engine: "rapier2d-f64 0.36.1".into(),
        ..engine3(settings, scale, pen)
    }
}

/// A uniform start in V(δ*) of `s`.
pub fn sample_start(s: &PinSetting, rng: &mut SplitMix64) -> Option<(Real, Real, Real)> {
    let ics = &s.ics;
    let (lo, hi) = ics.theta_range;
    let mut sm = SliceSampler::new(lo, hi, |th| ics_slice(ics, ics.delta_star, th));
    sm.sample(rng)
        .map(|(p, th)| (p.x + s.shift.x, p.y + s.shift.y, th))
}

fn gripper_closing(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    settings: &[(usize, PinSetting)],
    o: &SimOptions,
    pf: ProgressFn,
) -> SimReport {
    // A grasp whose δ* equals δ₀ has a single point for V(δ*): nothing to
    // sample.
    let all = settings.len();
    let settings: Vec<&(usize, PinSetting)> = settings
        .iter()
        .filter(|(_, s)| s.ics.delta_star - s.ics.delta0 > 1e-9 * part.diameter())
        .collect();
    let degenerate = all - settings.len();
    let jobs = seeds(o);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let mu = o.friction.unwrap_or(0.0);
    let acc = o.acceptance;
    let out: Vec<(RunRecord, Option<Trace>, Real)> = jobs
        .par_iter()
        .filter_map(|&(i, seed)| {
            let mut rng = SplitMix64::new(seed);
            let k = rng.int(0, settings.len() as i64 - 1) as usize;
            let (gi, s) = settings[k];
            let start = sample_start(s, &mut rng)?;
            let c = close_on(part, params, &o.settings, mu, s, start, 0);
            tick(pf, &done, jobs.len());
            let rec = RunRecord {
                run: i,
                seed,
                grasp: Some(*gi),
                start: [start.0, start.1, start.2],
                robot0: None,
                robots_start: None,
                position_error: c.position_error,
                rotation_error: c.rotation_error,
                region_margin: c.min_clearance,
                obstacle_distance: None,
                success: c.success(&acc),
                stayed: c.stayed(&acc),
                bottom_stable: Some(crate::gripper::rests_on(part, s.bottom_face)),
                max_tilt: Some(c.max_tilt),
                push: None,
                three_contact_theta: None,
                final_theta: Some(c.final_config.theta),
                sim_seconds: c.sim_seconds,
            };
            let pen = c.penetration.pins.max(c.penetration.plate);
            Some((rec, None, pen))
        })
        .collect();
    // Pictures: a few more closings on the grasp of the first run (not
    // counted in the statistics).
    let pictures: Vec<Trace> = match out.first() {
        Some((r0, _, _)) if o.traces > 0 => {
            let g = r0.grasp.unwrap_or(0);
            let s = settings.iter().find(|(i, _)| *i == g).map(|x| &x.1);
            (0..o.traces)
                .into_par_iter()
                .filter_map(|k| {
                    let s = s?;
                    let mut rng = SplitMix64::new(run_seed(o.seed ^ 0x5049_4354, k));
                    let start = sample_start(s, &mut rng)?;
                    let c = close_on(part, params, &o.settings, mu, s, start, 4);
                    Some(Trace::Gripper {
                        run: k,
                        grasp: g,
                        points: c.trace,
                    })
                })
                .collect()
        }
        _ => Vec::new(),
    };
    let pen = out.iter().map(|x| x.2).fold(0.0, Real::max);
    let mut traces = pictures;
    let mut records = Vec::new();
    for (r, t, _) in out {
        records.push(r);
        traces.extend(t);
    }
    let mut rep = summarise(
        Scenario::GripperClosing,
        engine3(&o.settings, part.diameter(), pen),
        o,
        records,
    );
    rep.traces = traces;
    rep.degenerate_grasps = degenerate;
    rep
}

fn in_hand(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    plan: &[PinSetting],
    o: &SimOptions,
    pf: ProgressFn,
) -> SimReport {
    let jobs = seeds(o);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let mu = o.friction.unwrap_or(0.0);
    let acc = o.acceptance;
    let out: Vec<_> = jobs
        .par_iter()
        .map(|&(i, seed)| {
            let mut rng = SplitMix64::new(seed);
            // Run 0 starts immobilized at the first node; the others
            // anywhere in its maximum ICS region.
            let first = &plan[0];
            let start = if i == 0 && o.replay.is_none() {
                None
            } else {
                sample_start(first, &mut rng)
            };
            let every = if i < o.traces { 4 } else { 0 };
            let steps = run_in_hand(part, params, &o.settings, mu, plan, start, every);
            tick(pf, &done, jobs.len());
            let pe = steps
                .iter()
                .map(|s| s.closing.position_error)
                .fold(0.0, Real::max);
            let re = steps
                .iter()
                .map(|s| s.closing.rotation_error)
                .fold(0.0, Real::max);
            let margin = steps
                .iter()
                .map(|s| {
                    s.closing
                        .min_clearance
                        .min(s.entry_clearance.unwrap_or(Real::INFINITY))
                })
                .fold(Real::INFINITY, Real::min);
            let pen = steps
                .iter()
                .map(|s| s.closing.penetration.pins.max(s.closing.penetration.plate))
                .fold(0.0, Real::max);
            let ok = steps.iter().all(|s| s.success(&acc));
            let stayed = margin >= -acc.region;
            let s0 = start.unwrap_or_else(|| {
                let c = crate::gripper::FaceReader::new(part, first.bottom_face)
                    .read(&first.planned, first.ics.theta0);
                (c.x, c.y, c.theta)
            });
            let rec = RunRecord {
                run: i,
                seed,
                grasp: None,
                start: [s0.0, s0.1, s0.2],
                robot0: None,
                robots_start: None,
                position_error: pe,
                rotation_error: re,
                region_margin: margin,
                obstacle_distance: None,
                success: ok,
                stayed,
                bottom_stable: Some(
                    plan.iter()
                        .all(|s| crate::gripper::rests_on(part, s.bottom_face)),
                ),
                max_tilt: Some(
                    steps
                        .iter()
                        .map(|s| s.closing.max_tilt)
                        .fold(0.0, Real::max),
                ),
                push: None,
                three_contact_theta: None,
                final_theta: steps.last().map(|s| s.closing.final_config.theta),
                sim_seconds: steps.iter().map(|s| s.closing.sim_seconds).sum(),
            };
            (rec, steps, pen)
        })
        .collect();
    let pen = out.iter().map(|x| x.2).fold(0.0, Real::max);
    let mut records = Vec::new();
    let mut nominal_steps = None;
    let mut traces = Vec::new();
    for (r, mut steps, _) in out {
        if r.run < o.traces {
            traces.push(Trace::Gripper {
                run: r.run,
                grasp: 0,
                points: steps.iter().flat_map(|s| s.closing.trace.clone()).collect(),
            });
        }
        if r.run == 0 {
            for s in &mut steps {
                s.closing.trace.clear();
            }
            nominal_steps = Some(steps);
        }
        records.push(r);
    }
    let mut rep = summarise(
        Scenario::InHandPlan,
        engine3(&o.settings, part.diameter(), pen),
        o,
        records,
    );
    rep.in_hand_steps = nominal_steps;
    rep.traces = traces;
    rep
}

/// Where one robots run starts: the polygon's pose, robot 0's centre and,
/// when every robot starts away from its plan's position, all three.
struct RobotsStart {
    pose: Pose2,
    robot0: [Real; 2],
    robots: Option<[[Real; 2]; 3]>,
}

/// Run a robots scenario (plan or navigation) `o.samples` times in
/// parallel: run 0 nominal (unless replaying), the others from `perturb`;
/// each run's record (success: every immobilized waypoint and the end
/// within the acceptance; stayed: the cage margin never below minus the
/// region tolerance), the kept traces and the deepest penetration.
fn robots_runs<P: Sync>(
    o: &SimOptions,
    pf: ProgressFn,
    has_obstacles: bool,
    nominal: &(dyn Fn() -> P + Sync),
    perturb: &(dyn Fn(&mut SplitMix64) -> P + Sync),
    start: &(dyn Fn(&P) -> RobotsStart + Sync),
    execute: &(dyn Fn(&P, usize) -> crate::robot_plan::PlanRun + Sync),
) -> (Vec<RunRecord>, Vec<Trace>, Real) {
    let jobs = seeds(o);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let acc = o.acceptance;
    let out: Vec<_> = jobs
        .par_iter()
        .map(|&(i, seed)| {
            let mut rng = SplitMix64::new(seed);
            let pert = if i == 0 && o.replay.is_none() {
                nominal()
            } else {
                perturb(&mut rng)
            };
            let every = if i < o.traces { 40 } else { 0 };
            let r = execute(&pert, every);
            tick(pf, &done, jobs.len());
            let pe = r
                .waypoints
                .iter()
                .map(|w| w.position_error)
                .fold(r.position_error, Real::max);
            let re = r
                .waypoints
                .iter()
                .map(|w| w.rotation_error)
                .fold(r.rotation_error, Real::max);
            let st = start(&pert);
            let rec = RunRecord {
                run: i,
                seed,
                grasp: None,
                start: [st.pose.translation.x, st.pose.translation.y, st.pose.theta],
                robot0: Some(st.robot0),
                robots_start: st.robots,
                position_error: pe,
                rotation_error: re,
                region_margin: r.min_cage_margin,
                obstacle_distance: has_obstacles.then_some(r.min_obstacle_distance),
                success: pe <= acc.position && re <= acc.rotation,
                stayed: r.min_cage_margin >= -acc.region,
                bottom_stable: None,
                max_tilt: None,
                push: None,
                three_contact_theta: None,
                final_theta: Some(r.final_pose.theta),
                sim_seconds: r.sim_seconds,
            };
            let tr = (every > 0).then_some(Trace::Robots {
                run: i,
                points: r.trace,
            });
            (rec, tr, r.max_penetration)
        })
        .collect();
    let pen = out.iter().map(|x| x.2).fold(0.0, Real::max);
    let mut traces = Vec::new();
    let mut records = Vec::new();
    for (r, t, _) in out {
        records.push(r);
        traces.extend(t);
    }
    (records, traces, pen)
}

fn robots_plan(p: &RobotPlanInput, o: &SimOptions, pf: ProgressFn) -> SimReport {
    let mu = o.friction.unwrap_or(0.0);
    let scale = p.polygon.diameter() + 2.0 * p.radius;
    let (records, traces, pen) = robots_runs(
        o,
        pf,
        !p.obstacles.is_empty(),
        &|| nominal(p),
        &|rng| perturb(p, rng),
        &|pert| RobotsStart {
            pose: pert.start_pose,
            robot0: [pert.robot0.x, pert.robot0.y],
            robots: None,
        },
        &|pert, every| execute(p, &o.settings, mu, pert, every),
    );
    let mut rep = summarise(
        Scenario::RobotsPlan,
        engine2(&o.settings, scale, pen),
        o,
        records,
    );
    rep.traces = traces;
    rep
}

fn robots_navigation(p: &NavigationInput, o: &SimOptions, pf: ProgressFn) -> SimReport {
    use crate::navigation::{execute, nominal, perturb};
    let mu = o.friction.unwrap_or(0.0);
    let (records, traces, pen) = robots_runs(
        o,
        pf,
        !p.obstacles.is_empty(),
        &|| nominal(p),
        &|rng| perturb(p, rng),
        &|pert| {
            let q = pert.robots_start;
            RobotsStart {
                pose: pert.start_pose,
                robot0: [q[0].x, q[0].y],
                robots: Some(q.map(|c| [c.x, c.y])),
            }
        },
        &|pert, every| execute(p, &o.settings, mu, pert, every),
    );
    let mut rep = summarise(
        Scenario::RobotsNavigation,
        engine2(&o.settings, p.scale(), pen),
        o,
        records,
    );
    rep.traces = traces;
    rep
}

/// The push of a robots plan: robot 0's first step, from its planning
/// opening.
pub fn push_setup(p: &RobotPlanInput) -> PushSetup {
    let a = &p.caps.roles[0].analysis;
    PushSetup {
        grasp: p.grasp.clone(),
        direction: p.grasp.pose.apply_vector(&a.direction),
        delta: p.caps.roles[0].plan_delta,
    }
}

fn push_grasps(p: &RobotPlanInput, mu: Real, o: &SimOptions, pf: ProgressFn) -> SimReport {
    let setup = push_setup(p);
    let role = &p.caps.roles[0];
    let th0 = p.grasp.pose.theta;
    let range = role
        .analysis
        .range_at(setup.delta)
        .map(|r| {
            [
                r[0] - role.analysis.theta0() + th0,
                r[1] - role.analysis.theta0() + th0,
            ]
        })
        .unwrap_or([th0 - 0.5, th0 + 0.5]);
    let lp_scan = lp_jamming_range(&setup, mu, (range[1] - range[0]).max(0.1), 400);
    let library = predicted_range(&setup, mu).ok().map(|x| x.0);
    let predicted = o.jam_range.clone().or(library).or_else(|| lp_scan.clone());
    let lp_scan_difference = match (&predicted, &lp_scan) {
        (Some(a), Some(b)) => Some((a.lo - b.lo).abs().max((a.hi - b.hi).abs())),
        _ => None,
    };
    let mut q = p.grasp.robots();
    q[0] += setup.direction * setup.delta;
    let lines = p.grasp.lines;
    let slice = |th: Real| {
        let t = cage_slice(&lines, &q, th)?;
        (enclosure_margin(&lines, &q, th) >= 0.0).then_some(t)
    };
    let jobs = seeds(o);
    let done = std::sync::atomic::AtomicUsize::new(0);
    let acc = o.acceptance;
    let scale = p.polygon.diameter() + 2.0 * p.radius;
    let pr = predicted.clone();
    let out: Vec<RunRecord> = jobs
        .par_iter()
        .filter_map(|&(i, seed)| {
            let mut rng = SplitMix64::new(seed);
            // Alternate starts inside and outside the predicted range.
            let inside = i % 2 == 0;
            let (lo, hi) = match (&pr, inside) {
                (Some(r), true) => (r.lo.max(range[0]), r.hi.min(range[1])),
                _ => (range[0], range[1]),
            };
            let mut start = None;
            for _ in 0..1000 {
                let th = rng.uniform(lo, hi);
                if !inside && pr.as_ref().is_some_and(|r| r.contains(th)) {
                    continue;
                }
                if let Some(t) = slice(th) {
                    let c = crate::sample::in_triangle(&t, &mut rng);
                    start = Some(Pose2 {
                        theta: th,
                        translation: c.coords,
                    });
                    break;
                }
            }
            let start = start?;
            let r = push(&setup, &o.settings, mu, &start, &acc);
            tick(pf, &done, jobs.len());
            Some(RunRecord {
                run: i,
                seed,
                grasp: None,
                start: [start.translation.x, start.translation.y, start.theta],
                robot0: Some([q[0].x, q[0].y]),
                robots_start: None,
                position_error: r.position_error,
                rotation_error: r.rotation_error,
                region_margin: r.min_cage_margin,
                obstacle_distance: None,
                success: r.outcome == PushOutcome::Immobilized,
                stayed: r.min_cage_margin >= -acc.region,
                bottom_stable: None,
                max_tilt: None,
                push: Some(r.outcome),
                three_contact_theta: r.three_contact_theta,
                final_theta: Some(r.final_pose.theta),
                sim_seconds: r.sim_seconds,
            })
        })
        .collect();
    let inside =
        |t: Option<Real>| t.is_some_and(|t| predicted.as_ref().is_some_and(|r| r.contains(t)));
    let jam: Vec<&RunRecord> = out
        .iter()
        .filter(|r| r.push == Some(PushOutcome::Jammed))
        .collect();
    let frac = |n: usize| {
        if jam.is_empty() {
            0.0
        } else {
            n as Real / jam.len() as Real
        }
    };
    let si = out.iter().filter(|r| inside(Some(r.start[2]))).count();
    let sij = jam.iter().filter(|r| inside(Some(r.start[2]))).count();
    let table = JamTable {
        friction: mu,
        predicted: predicted.clone(),
        lp_scan,
        lp_scan_difference,
        started_inside: si,
        started_inside_jammed: sij,
        started_outside: out.len() - si,
        started_outside_jammed: jam.len() - sij,
        jammed: jam.len(),
        jammed_started_inside: frac(sij),
        jammed_three_contact_inside: frac(
            jam.iter().filter(|r| inside(r.three_contact_theta)).count(),
        ),
        jammed_final_inside: frac(jam.iter().filter(|r| inside(r.final_theta)).count()),
        unfinished: out
            .iter()
            .filter(|r| r.push == Some(PushOutcome::Unfinished))
            .count(),
    };
    let mut rep = summarise(
        Scenario::PushGrasps,
        engine2(&o.settings, scale, 0.0),
        o,
        out,
    );
    // A jam is the expected outcome of friction, not a simulation failure:
    // keep only runs that left the cage or did not finish as failures.
    rep.failures
        .retain(|r| !r.stayed || r.push == Some(PushOutcome::Unfinished));
    rep.jam_table = Some(table);
    rep
}
