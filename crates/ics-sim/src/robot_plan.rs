//! Executing `ics robots plan` plans with disc robots (§5.4–5.5), nominal
//! or perturbed within the plan's guarantees.

use crate::robots::{cage_slice, enclosure_margin, read_cage, unit, Path, RobotsWorld};
use crate::sample::SliceSampler;
use crate::settings::EngineSettings;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{wrap_angle, Point2, Pose2, Real};
use ics_core::rng::SplitMix64;
use ics_robots::grasp::GrownEdge;
use ics_robots::motion::{arc_exit, Capabilities, Motion, Step};
use ics_robots::obstacles::convex_distance;
use ics_robots::Grasp;
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// A robots plan as the physics needs it.
#[derive(Clone, Debug)]
pub struct RobotPlanInput {
    /// The polygon (its own frame).
    pub polygon: ConvexPolygon,
    /// Robot radius.
    pub radius: Real,
    /// The grasp, at the start pose.
    pub grasp: Grasp,
    /// Its capabilities (polygon frame), recomputed.
    pub caps: Capabilities,
    /// Robot centres before the first step.
    pub robots_start: [Point2; 3],
    /// The steps.
    pub steps: Vec<Step>,
    /// The planned final pose.
    pub final_pose: Pose2,
    /// Obstacles.
    pub obstacles: Vec<ConvexPolygon>,
}

impl RobotPlanInput {
    /// The input of a plan computed in-process (tests, demo, bench).
    pub fn from_plan(
        polygon: &ConvexPolygon,
        p: &ics_robots::RobotPlan,
        obstacles: &[ConvexPolygon],
    ) -> Self {
        RobotPlanInput {
            polygon: polygon.clone(),
            radius: p.grasp.robot_radius,
            grasp: p.grasp.clone(),
            caps: p.capabilities.clone(),
            robots_start: p.robots_start,
            steps: p.steps.clone(),
            final_pose: p.final_pose,
            obstacles: obstacles.to_vec(),
        }
    }
}

/// Where a perturbed execution starts and parks.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Perturbation {
    /// The polygon's start pose (uniform in the start cage).
    pub start_pose: Pose2,
    /// Robot 0's start (uniform in its capture triangle I at the planning
    /// opening; the plan's own start is I's apex).
    #[schemars(with = "[f64; 2]")]
    pub robot0: Point2,
    /// `(step, park)`: the park point used instead of the plan's for that
    /// step (uniform over the points of I from which the rotation's arc
    /// stays in I, Fig. 5.7).
    #[schemars(with = "Vec<(usize, [f64; 2])>")]
    pub parks: Vec<(usize, Point2)>,
}

/// One immobilized pose of an execution, against the plan.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Waypoint {
    /// The step that ends immobilized.
    pub step: usize,
    /// Translation error / L.
    pub position_error: Real,
    /// |Δθ| (radians).
    pub rotation_error: Real,
}

/// One execution of a plan.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PlanRun {
    /// Every immobilized pose, in order.
    pub waypoints: Vec<Waypoint>,
    /// The final pose.
    pub final_pose: Pose2,
    /// Final translation error / L.
    pub position_error: Real,
    /// Final |Δθ|.
    pub rotation_error: Real,
    /// The lowest cage margin met (fraction of L): negative beyond the
    /// engine's contact error means the polygon left the caged region.
    pub min_cage_margin: Real,
    /// The step at which it was met.
    pub min_cage_step: usize,
    /// The smallest distance from the polygon to an obstacle (fraction of
    /// L; infinite without obstacles).
    pub min_obstacle_distance: Real,
    /// The deepest robot penetration seen at a settled pose (part units).
    pub max_penetration: Real,
    /// Simulated seconds.
    pub sim_seconds: Real,
    /// Engine steps.
    pub steps: usize,
    /// Polygon poses and robot centres, every `trace_every` engine steps.
    #[schemars(with = "Vec<(Pose2, [[f64; 2]; 3])>")]
    pub trace: Vec<(Pose2, [Point2; 3])>,
}

/// What every engine step of a robots execution records (plans and ch. 6
/// navigations alike): the lowest cage margin and its step, the nearest
/// obstacle and the sampled trace, all as fractions of `scale`.
pub(crate) struct Watcher<'a> {
    lines: &'a [GrownEdge; 3],
    poly: &'a ConvexPolygon,
    obstacles: &'a [ConvexPolygon],
    scale: Real,
    every: usize,
    min_cage: (Real, usize),
    min_obst: Real,
    trace: Vec<(Pose2, [Point2; 3])>,
    count: usize,
}

impl<'a> Watcher<'a> {
    /// A watcher of `poly` caged by `lines`, sampling the trace every
    /// `every` engine steps (never when 0).
    pub(crate) fn new(
        lines: &'a [GrownEdge; 3],
        poly: &'a ConvexPolygon,
        obstacles: &'a [ConvexPolygon],
        scale: Real,
        every: usize,
    ) -> Self {
        Watcher {
            lines,
            poly,
            obstacles,
            scale,
            every,
            min_cage: (Real::INFINITY, 0),
            min_obst: Real::INFINITY,
            trace: Vec::new(),
            count: 0,
        }
    }

    /// Record one engine step of `w`, attributed to plan step `step`.
    pub(crate) fn observe(&mut self, w: &mut RobotsWorld, step: usize) {
        let pose = w.pose();
        let m = read_cage(self.lines, &w.q, &pose).margin() / self.scale;
        if m < self.min_cage.0 {
            self.min_cage = (m, step);
        }
        if !self.obstacles.is_empty() {
            let placed: Vec<Point2> = self.poly.vertices().iter().map(|v| pose.apply(v)).collect();
            for o in self.obstacles {
                self.min_obst = self
                    .min_obst
                    .min(convex_distance(&placed, o.vertices()) / self.scale);
            }
        }
        if self.every > 0 && self.count % self.every == 0 {
            self.trace.push((pose, w.q));
        }
        self.count += 1;
    }

    /// The run: `w` at its end against the planned `goal`.
    pub(crate) fn finish(
        self,
        w: &mut RobotsWorld,
        goal: &Pose2,
        waypoints: Vec<Waypoint>,
        max_penetration: Real,
    ) -> PlanRun {
        let final_pose = w.pose();
        PlanRun {
            waypoints,
            final_pose,
            position_error: (final_pose.translation - goal.translation).norm() / self.scale,
            rotation_error: wrap_angle(final_pose.theta - goal.theta).abs(),
            min_cage_margin: self.min_cage.0,
            min_cage_step: self.min_cage.1,
            min_obstacle_distance: self.min_obst,
            max_penetration,
            sim_seconds: w.time,
            steps: w.steps,
            trace: self.trace,
        }
    }
}

/// The start cage's slices with robot 0 at `r0`.
fn start_sampler(
    input: &RobotPlanInput,
    q: [Point2; 3],
) -> SliceSampler<impl Fn(Real) -> Option<[Point2; 3]> + '_> {
    let th0 = input.grasp.pose.theta;
    let lines = input.grasp.lines;
    SliceSampler::new(th0 - FRAC_PI_2, th0 + FRAC_PI_2, move |th| {
        let t = cage_slice(&lines, &q, th)?;
        (enclosure_margin(&lines, &q, th) >= 0.0).then_some(t)
    })
}

/// A uniform point of the capture triangle (shrunk by a hair: I is open).
fn in_capture(tri: &ics_robots::CaptureTriangle, rng: &mut SplitMix64, eps: Real) -> Point2 {
    loop {
        let p = crate::sample::in_triangle(&tri.vertices, rng);
        if tri.depth(&p) > eps {
            return p;
        }
    }
}

/// A perturbed execution, within the plan's guarantees: robot 0 starts
/// anywhere in its capture triangle, the polygon anywhere in the resulting
/// cage, and every rotation parks its robot anywhere in I from where the
/// arc stays in I.
pub fn perturb(input: &RobotPlanInput, rng: &mut SplitMix64) -> Perturbation {
    let eps = 1e-9 * input.caps.grasp.polygon.diameter();
    let start = input.grasp.pose;
    let role0 = &input.caps.roles[0];
    let robot0 = start.apply(&in_capture(&role0.triangle, rng, eps));
    let mut q = input.robots_start;
    q[0] = robot0;
    let start_pose = match start_sampler(input, q).sample(rng) {
        Some((t, th)) => Pose2 {
            theta: th,
            translation: t.coords,
        },
        None => start,
    };
    let mut parks = Vec::new();
    let mut pose = start;
    let steps = &input.steps;
    for s in 0..steps.len() {
        if let Some(p) = steps[s].pose_after {
            pose = p;
            continue;
        }
        // A rotation: [park (line, no pose), arc, return (line, pose)].
        let Some(next) = steps.get(s + 1) else { break };
        let Motion::Arc { center, angle } = next.motion else {
            continue;
        };
        if steps[s].motion != Motion::Line {
            continue;
        }
        let m = steps[s].robot;
        let tri = &input.caps.roles[m].triangle;
        let c = pose.inverse_apply(&center);
        let sign = angle.signum();
        for _ in 0..2000 {
            let p = in_capture(tri, rng, eps);
            if arc_exit(&p, &c, sign, tri) >= angle.abs() * (1.0 + 1e-9) {
                parks.push((s, pose.apply(&p)));
                break;
            }
        }
    }
    Perturbation {
        start_pose,
        robot0,
        parks,
    }
}

/// The nominal execution: the plan's own start (the polygon at its start
/// pose, robot 0 at the apex) and parks.
pub fn nominal(input: &RobotPlanInput) -> Perturbation {
    Perturbation {
        start_pose: input.grasp.pose,
        robot0: input.robots_start[0],
        parks: Vec::new(),
    }
}

/// Execute the plan from `pert`. Every step moves one robot from where it
/// is along the planned line or arc at the quasi-static speed; a step that
/// ends immobilized goes `squeeze` past its end along its direction,
/// settles, is compared with the plan, and backs off to the planned end.
pub fn execute(
    input: &RobotPlanInput,
    settings: &EngineSettings,
    friction: Real,
    pert: &Perturbation,
    trace_every: usize,
) -> PlanRun {
    let mut q = input.robots_start;
    q[0] = pert.robot0;
    let r = input.radius;
    let lines = input.grasp.lines;
    let mut w = RobotsWorld::new(
        &input.polygon,
        r,
        *settings,
        friction,
        &pert.start_pose,
        q,
        &input.obstacles,
    );
    let scale = w.scale();
    let poly = &input.polygon;
    let mut watcher = Watcher::new(&lines, poly, &input.obstacles, scale, trace_every);
    let mut watch = |w: &mut RobotsWorld, step: usize| watcher.observe(w, step);
    let mut waypoints = Vec::new();
    let mut max_pen: Real = 0.0;
    let squeeze = settings.squeeze * scale;
    for (s, st) in input.steps.iter().enumerate() {
        let target = pert
            .parks
            .iter()
            .find(|(k, _)| *k == s)
            .map(|(_, p)| *p)
            .unwrap_or(st.to);
        let path = match st.motion {
            Motion::Line => Path::Line(target),
            Motion::Arc { center, angle } => Path::Arc { center, angle },
        };
        let from = w.q[st.robot];
        w.drive(st.robot, path, &mut |w| watch(w, s));
        if let Some(planned) = st.pose_after {
            let dir = unit(&from, &st.to);
            let end = w.q[st.robot];
            w.drive(st.robot, Path::Line(end + dir * squeeze), &mut |w| {
                watch(w, s)
            });
            w.settle(&mut |w| watch(w, s));
            let p = w.pose();
            max_pen = max_pen.max(w.penetration(poly, r));
            waypoints.push(Waypoint {
                step: s,
                position_error: (p.translation - planned.translation).norm() / scale,
                rotation_error: wrap_angle(p.theta - planned.theta).abs(),
            });
            w.drive(st.robot, Path::Line(st.to), &mut |w| watch(w, s));
        }
    }
    watcher.finish(&mut w, &input.final_pose, waypoints, max_pen)
}
