//! Executing `ics robots navigate` and `ics robots follow` plans with disc
//! robots (thesis §6.3–6.4), nominal or perturbed within the plan's
//! guarantees: robots anywhere in their capture discs Ω_i(p(s)) keep the
//! polygon caged (§6.2), and each group moves every robot in a straight
//! line inside Ω_i(p(s)) to a point of Ω_i(p(s)) ∩ Ω_i(p(s + δ)).

use crate::robot_plan::{PlanRun, Watcher, Waypoint};
use crate::robots::{cage_slice, enclosure_margin, RobotsWorld};
use crate::sample::SliceSampler;
use crate::settings::EngineSettings;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{wrap_angle, Point2, Pose2, Real, Vector2};
use ics_core::rng::SplitMix64;
use ics_robots::clearance::ObstacleSet;
use ics_robots::envelope::Envelope;
use ics_robots::follow::{Following, PosePath};
use ics_robots::micad::Micad;
use ics_robots::motion::Step;
use serde::{Deserialize, Serialize};
use std::f64::consts::{FRAC_PI_2, TAU};

/// One group of simultaneous motions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Group {
    /// The path parameter at its start.
    pub s: Real,
    /// The advance δ (0 for the last group, which closes onto the goal).
    pub delta: Real,
    /// `p(s)`: its discs hold the robots during the motion.
    pub pose: Pose2,
    /// `p(s + δ)`: the robots end in its discs.
    pub next: Pose2,
    /// The planned ends of the three robots.
    pub to: [Point2; 3],
    /// The planned immobilized pose after the group (the last one only).
    pub pose_after: Option<Pose2>,
    /// Whether the envelope of robots anywhere in the discs at `pose`
    /// (and the robots themselves anywhere there) is clear of the
    /// obstacles: only then does the plan guarantee clearance for robots
    /// elsewhere in the discs than planned (CLEAR may have accepted the
    /// planned motion by its corner envelopes alone).
    pub discs_clear: bool,
}

/// A navigation or path-following plan as the physics needs it.
#[derive(Clone, Debug)]
pub struct NavigationInput {
    /// The capture discs (polygon frame, recomputed).
    pub micad: Micad,
    /// The object path.
    pub path: PosePath,
    /// Robot centres before the first group (immobilizing `p(0)`).
    pub robots_start: [Point2; 3],
    /// The groups.
    pub groups: Vec<Group>,
    /// The planned final pose.
    pub final_pose: Pose2,
    /// Obstacles.
    pub obstacles: Vec<ConvexPolygon>,
}

/// Whether the discs at `pose` are clear: the disc envelope and each
/// robot's disc grown by the robot radius.
fn discs_clear(m: &Micad, set: &ObstacleSet, pose: &Pose2) -> bool {
    if set.is_empty() {
        return true;
    }
    let centers = m.centers.map(|c| pose.apply(&c));
    let env = Envelope::for_discs(&m.polygon, &m.lines, &centers, m.radius);
    set.envelope_clear(&env)
        && centers
            .iter()
            .all(|c| set.sweep_clear(c, c, m.radius + m.robot_radius, 0.0))
}

impl NavigationInput {
    /// The input of a plan whose `steps` come in groups of three (robots
    /// 0, 1, 2) with their `step_size`s, along `path`.
    pub fn new(
        micad: Micad,
        path: PosePath,
        robots_start: [Point2; 3],
        steps: &[Step],
        final_pose: Pose2,
        obstacles: Vec<ConvexPolygon>,
    ) -> Result<Self, String> {
        if steps.is_empty() || steps.len() % 3 != 0 {
            return Err("the steps do not come in groups of three".into());
        }
        let set = ObstacleSet::new(obstacles.clone());
        let end = path.length();
        let mut s = 0.0;
        let mut groups = Vec::new();
        for chunk in steps.chunks(3) {
            let delta = chunk[0].step_size.unwrap_or(0.0);
            let pose = path.at(s);
            let next = path.at(s + delta);
            groups.push(Group {
                s,
                delta,
                pose,
                next,
                to: [chunk[0].to, chunk[1].to, chunk[2].to],
                pose_after: chunk.iter().find_map(|x| x.pose_after),
                discs_clear: discs_clear(&micad, &set, &pose),
            });
            s += delta;
        }
        if (s - end).abs() > 1e-6 * end.max(micad.radius) {
            return Err(format!(
                "the step sizes add up to {s}, the path's length is {end}"
            ));
        }
        if groups.last().is_some_and(|g| g.pose_after.is_none()) {
            return Err("the last group does not immobilize the polygon (pose_after)".into());
        }
        Ok(NavigationInput {
            micad,
            path,
            robots_start,
            groups,
            final_pose,
            obstacles,
        })
    }

    /// The input of a plan computed in-process (tests, demo, bench).
    pub fn from_following(
        micad: &Micad,
        path: &PosePath,
        f: &Following,
        obstacles: &[ConvexPolygon],
    ) -> Result<Self, String> {
        NavigationInput::new(
            micad.clone(),
            path.clone(),
            f.robots_start,
            &f.steps,
            f.final_pose,
            obstacles.to_vec(),
        )
    }

    /// The input of a navigation computed in-process (tests, demo, bench)
    /// among `obstacles`.
    pub fn from_navigation(
        n: &ics_robots::navigate::Navigation,
        obstacles: &[ConvexPolygon],
    ) -> Result<Self, String> {
        let path = PosePath::new(
            n.path.clone(),
            ics_robots::report::polygon_radius(&n.micad.polygon),
        )
        .map_err(|e| e.to_string())?;
        NavigationInput::from_following(&n.micad, &path, &n.following, obstacles)
    }

    /// The size L used for speeds and tolerances (polygon diameter plus a
    /// robot diameter).
    pub fn scale(&self) -> Real {
        self.micad.polygon.diameter() + 2.0 * self.micad.robot_radius
    }
}

/// Where a perturbed execution starts and where its robots go.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct NavPerturbation {
    /// The polygon's start pose (uniform in the cage of the start robots).
    pub start_pose: Pose2,
    /// The robots' starts (uniform in the discs at the path's first pose).
    #[schemars(with = "[[f64; 2]; 3]")]
    pub robots_start: [Point2; 3],
    /// `(group, ends)`: the ends used instead of the plan's (each uniform
    /// in the lens of the robot's two consecutive discs).
    #[schemars(with = "Vec<(usize, [[f64; 2]; 3])>")]
    pub targets: Vec<(usize, [Point2; 3])>,
}

/// A uniform point of the disc `(c, r)`.
fn in_disc(c: &Point2, r: Real, rng: &mut SplitMix64) -> Point2 {
    let (u, a) = (rng.next_f64(), rng.uniform(0.0, TAU));
    c + Vector2::new(a.cos(), a.sin()) * (r * u.sqrt())
}

/// A uniform point of the lens `disc(a, r) ∩ disc(b, r)` (rejection in
/// its bounding box), `None` when the discs (nearly) miss each other.
fn in_lens(a: &Point2, b: &Point2, r: Real, rng: &mut SplitMix64) -> Option<Point2> {
    let d = (b - a).norm();
    if d >= 2.0 * r {
        return None;
    }
    let e = if d > 0.0 {
        (b - a) / d
    } else {
        Vector2::new(1.0, 0.0)
    };
    let n = Vector2::new(-e.y, e.x);
    let mid = Point2::from((a.coords + b.coords) * 0.5);
    let (hw, hh) = (r - 0.5 * d, (r * r - 0.25 * d * d).sqrt());
    for _ in 0..10_000 {
        let p = mid + e * rng.uniform(-hw, hw) + n * rng.uniform(-hh, hh);
        if (p - a).norm() < r && (p - b).norm() < r {
            return Some(p);
        }
    }
    None
}

/// The orientations around `th0` where the robots `q` cage the polygon
/// (slice non-empty and enclosed), as an interval found by scanning out
/// from `th0` and bisecting its ends.
fn cage_interval(m: &Micad, q: &[Point2; 3], th0: Real) -> [Real; 2] {
    let ok = |th: Real| {
        cage_slice(&m.lines, q, th).is_some() && enclosure_margin(&m.lines, q, th) >= 0.0
    };
    let side = |sign: Real| -> Real {
        let h = 2e-3;
        let mut inside = th0;
        let mut k = 1;
        while (k as Real) * h < FRAC_PI_2 {
            let t = th0 + sign * h * k as Real;
            if !ok(t) {
                let (mut a, mut b) = (inside, t);
                for _ in 0..40 {
                    let c = 0.5 * (a + b);
                    if ok(c) {
                        a = c;
                    } else {
                        b = c;
                    }
                }
                return a;
            }
            inside = t;
            k += 1;
        }
        inside
    };
    [side(-1.0), side(1.0)]
}

/// A uniform pose of the cage of the robots `q` around `around`.
fn in_cage(m: &Micad, q: &[Point2; 3], around: &Pose2, rng: &mut SplitMix64) -> Pose2 {
    let [lo, hi] = cage_interval(m, q, around.theta);
    let lines = m.lines;
    let mut sm = SliceSampler::new(lo, hi, |th| {
        let t = cage_slice(&lines, q, th)?;
        (enclosure_margin(&lines, q, th) >= 0.0).then_some(t)
    });
    match sm.sample(rng) {
        Some((t, th)) => Pose2 {
            theta: th,
            translation: t.coords,
        },
        None => *around,
    }
}

/// A perturbed execution within the plan's guarantees: the robots start
/// anywhere in their discs at the path's first pose and the polygon
/// anywhere in their cage; every group ends each robot anywhere in the
/// lens of its two discs. Where the discs are not clear of the obstacles
/// ([`Group::discs_clear`]) the plan only covers its own motions, so the
/// robots keep the planned ends there (and into such a group).
pub fn perturb(input: &NavigationInput, rng: &mut SplitMix64) -> NavPerturbation {
    let m = &input.micad;
    let rho = m.radius * (1.0 - 1e-9);
    let g = &input.groups;
    let p0 = input.path.at(0.0);
    let (robots_start, start_pose) = if g[0].discs_clear {
        let q = m.centers.map(|c| in_disc(&p0.apply(&c), rho, rng));
        (q, in_cage(m, &q, &p0, rng))
    } else {
        (input.robots_start, p0)
    };
    let mut targets = Vec::new();
    for k in 0..g.len().saturating_sub(1) {
        if !(g[k].discs_clear && g[k + 1].discs_clear) {
            continue;
        }
        // The follow planner takes the largest δ for which the lens is
        // not empty, so a robot's lens is often a single point (its two
        // discs touch): that robot keeps its planned end.
        let ends: [Point2; 3] = std::array::from_fn(|i| {
            let a = g[k].pose.apply(&m.centers[i]);
            let b = g[k].next.apply(&m.centers[i]);
            in_lens(&a, &b, rho, rng).unwrap_or(g[k].to[i])
        });
        targets.push((k, ends));
    }
    NavPerturbation {
        start_pose,
        robots_start,
        targets,
    }
}

/// The nominal execution: the plan's own start and ends.
pub fn nominal(input: &NavigationInput) -> NavPerturbation {
    NavPerturbation {
        start_pose: input.path.at(0.0),
        robots_start: input.robots_start,
        targets: Vec::new(),
    }
}

/// Execute the plan from `pert`: every group moves the three robots
/// together in straight lines at the quasi-static speed; after the group
/// that immobilizes the goal robot 0 goes `squeeze` further along its
/// edge's inward normal, the polygon settles and is compared with the
/// plan, and robot 0 backs off to the planned end.
pub fn execute(
    input: &NavigationInput,
    settings: &EngineSettings,
    friction: Real,
    pert: &NavPerturbation,
    trace_every: usize,
) -> PlanRun {
    let m = &input.micad;
    let r = m.robot_radius;
    let poly = &m.polygon;
    let lines = m.lines;
    let mut w = RobotsWorld::new(
        poly,
        r,
        *settings,
        friction,
        &pert.start_pose,
        pert.robots_start,
        &input.obstacles,
    );
    let scale = w.scale();
    let mut watcher = Watcher::new(&lines, poly, &input.obstacles, scale, trace_every);
    let mut watch = |w: &mut RobotsWorld, group: usize| watcher.observe(w, 3 * group);
    let mut waypoints = Vec::new();
    let mut max_pen: Real = 0.0;
    let squeeze = settings.squeeze * scale;
    for (k, g) in input.groups.iter().enumerate() {
        let to = pert
            .targets
            .iter()
            .find(|(j, _)| *j == k)
            .map(|(_, t)| *t)
            .unwrap_or(g.to);
        w.drive_all(to, &mut |w| watch(w, k));
        if let Some(planned) = g.pose_after {
            let n = planned.apply_vector(&lines[0].normal);
            let mut pushed = to;
            pushed[0] += n * squeeze;
            w.drive_all(pushed, &mut |w| watch(w, k));
            w.settle(&mut |w| watch(w, k));
            let p = w.pose();
            max_pen = max_pen.max(w.penetration(poly, r));
            waypoints.push(Waypoint {
                step: 3 * k + 2,
                position_error: (p.translation - planned.translation).norm() / scale,
                rotation_error: wrap_angle(p.theta - planned.theta).abs(),
            });
            w.drive_all(to, &mut |w| watch(w, k));
        }
    }
    watcher.finish(&mut w, &input.final_pose, waypoints, max_pen)
}
