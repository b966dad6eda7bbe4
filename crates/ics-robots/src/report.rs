//! The typed results of `ics robots grasp|plan|micad|follow|navigate`
//! (docs/json.md). Every position is a robot centre (the polygon grown by
//! the robot radius, robots shrunk to points); lengths in the polygon's
//! units, angles in radians, indices 0-based.

use crate::cage::CageAnalysis;
use crate::error::RobotsError;
use crate::follow::Following;
use crate::micad::{Micad, MicadCase, TripleResult};
use crate::motion::{grasp_execution, Step};
use crate::navigate::Navigation;
use crate::planner::RobotPlan;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Pose2, Real, Vector2};
use ics_core::report::PartReport;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The device parameters object `robots`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct RobotsParams {
    /// The robots' radius.
    pub robot_radius: Real,
}

fn pts<const N: usize>(p: &[Point2; N]) -> [[Real; 2]; N] {
    p.map(|q| [q.x, q.y])
}

fn pt(p: &Point2) -> [Real; 2] {
    [p.x, p.y]
}

/// What bounds δ* (thesis §5.2.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum CriticalKind {
    /// At the minimum of a critical curve, inside the orientation range.
    CurveMinimum,
    /// Where a critical curve crosses the contact curve (a range end).
    ContactCurveCrossing,
}

/// The critical configuration reached at δ*.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct CriticalReport {
    /// The robot whose contact reaches an end of its edge.
    pub robot: usize,
    /// The robot whose line it reaches.
    pub against: usize,
    /// 0: the edge's start vertex, 1: its end vertex.
    pub edge_end: usize,
    /// Where on the curves.
    pub kind: CriticalKind,
    /// The orientation (absolute).
    pub theta: Real,
}

/// Grasp execution (§5.4).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ExecutionReport {
    /// Where the three robots are placed first.
    pub place: [[Real; 2]; 3],
    /// The push of robot 0.
    pub push: Step,
}

/// `counts` of `ics robots grasp`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct GraspCounts {
    /// Critical curves examined (12, fewer with parallel edges).
    pub critical_curves: usize,
}

/// The result of `ics robots grasp` (thesis §5.2–5.3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct GraspReport {
    /// The polygon.
    pub part: PartReport,
    /// The robots.
    pub robots: RobotsParams,
    /// The edge of each robot (robot 0 opens).
    pub edges: [usize; 3],
    /// The immobilizing robot centres (world).
    pub immobilizing: [[Real; 2]; 3],
    /// Contact force weights (positive, sum 1).
    pub equilibrium_weights: [Real; 3],
    /// Where the contact normals meet (world).
    pub concurrency_point: [Real; 2],
    /// The polygon's pose.
    pub pose: Pose2,
    /// Unit opening direction of robot 0.
    pub direction: [Real; 2],
    /// The maximum opening δ*.
    pub delta_star: Real,
    /// The critical configuration at δ*.
    pub critical: CriticalReport,
    /// `[θ', θ'']` at δ*.
    pub theta_range: [Real; 2],
    /// The opening at which the capture triangle is built.
    pub capture_delta: Real,
    /// Region I for robot 0: `[apex, X', X'']`.
    pub capture_triangle: [[Real; 2]; 3],
    /// The angle γ of I at the apex.
    pub capture_gamma: Real,
    /// Grasp execution.
    pub execution: ExecutionReport,
    /// Work counts.
    pub counts: GraspCounts,
    /// Wall time.
    pub seconds: Real,
}

impl GraspReport {
    /// The report of a cage analysis done in the polygon frame (`a` at the
    /// identity pose, [`crate::cage::analyze_local`]), placed at `pose`.
    pub fn new(name: &str, a: &CageAnalysis, pose: &Pose2, seconds: Real) -> GraspReport {
        let g = &a.grasp;
        let ex = grasp_execution(a, a.delta_star);
        let at = |p: &Point2| pose.apply(p);
        let pl = |p: &[Point2; 3]| pts(&p.map(|q| pose.apply(&q)));
        let th = pose.theta;
        let mut push = ex.push;
        push.from = at(&push.from);
        push.to = at(&push.to);
        push.pose_after = push.pose_after.map(|p| pose.compose(&p));
        let dir = pose.apply_vector(&a.direction);
        GraspReport {
            part: PartReport::polygon(name, &g.polygon),
            robots: RobotsParams {
                robot_radius: g.robot_radius,
            },
            edges: g.edges,
            immobilizing: pl(&g.robots()),
            equilibrium_weights: g.weights,
            concurrency_point: pt(&at(&g.concurrency)),
            pose: *pose,
            direction: [dir.x, dir.y],
            delta_star: a.delta_star,
            critical: CriticalReport {
                robot: a.critical.robot,
                against: a.critical.against,
                edge_end: a.critical.end,
                kind: if a.critical.interior {
                    CriticalKind::CurveMinimum
                } else {
                    CriticalKind::ContactCurveCrossing
                },
                theta: a.critical.theta + th,
            },
            theta_range: [a.theta_range[0] + th, a.theta_range[1] + th],
            capture_delta: a.capture_delta,
            capture_triangle: pl(&a.capture.vertices),
            capture_gamma: a.capture.gamma,
            execution: ExecutionReport {
                place: pl(&ex.place),
                push,
            },
            counts: GraspCounts {
                critical_curves: a.curves.len(),
            },
            seconds,
        }
    }
}

/// The largest rotations of a role.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MaxRotation {
    /// Counter-clockwise.
    pub ccw: Real,
    /// Clockwise.
    pub cw: Real,
}

/// One robot as the opening robot of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct RoleReport {
    /// The robot.
    pub robot: usize,
    /// Its δ*.
    pub delta_star: Real,
    /// Its capture δ.
    pub capture_delta: Real,
    /// The opening the planner uses.
    pub plan_delta: Real,
    /// Largest rotation angles.
    pub max_rotation: MaxRotation,
    /// The exact largest distance any polygon point can be from its
    /// immobilized position while caged at `plan_delta` (envelope reach).
    pub cage_displacement: Real,
}

/// `counts` of `ics robots plan`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PlanCounts {
    /// Robot motions.
    pub steps: usize,
    /// Motions after which the polygon is immobilized.
    pub immobilized_steps: usize,
    /// Obstacles.
    pub obstacles: usize,
    /// Potential-field iterations (0 with the global path or no obstacles).
    pub iterations: usize,
    /// Poses of the global path (0 without obstacles or with the potential field).
    pub path_poses: usize,
}

/// The result of `ics robots plan` (thesis §5.4–5.5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PlanReport {
    /// The polygon.
    pub part: PartReport,
    /// The robots.
    pub robots: RobotsParams,
    /// The edges of the grasp.
    pub edges: [usize; 3],
    /// The start pose.
    pub start: Pose2,
    /// Robot centres before the first step (a cage at the start).
    pub robots_start: [[Real; 2]; 3],
    /// The three roles.
    pub roles: Vec<RoleReport>,
    /// The global path followed among obstacles (empty otherwise).
    pub path: Vec<Pose2>,
    /// The motions.
    pub steps: Vec<Step>,
    /// The pose after the last step.
    pub final_pose: Pose2,
    /// The final robot centres (immobilizing the goal).
    pub robots_final: [[Real; 2]; 3],
    /// Counts.
    pub counts: PlanCounts,
    /// Wall time.
    pub seconds: Real,
}

impl PlanReport {
    /// The report of a plan.
    pub fn new(name: &str, p: &RobotPlan, obstacles: usize, seconds: Real) -> PlanReport {
        let roles = p
            .capabilities
            .roles
            .iter()
            .map(|r| RoleReport {
                robot: r.mover,
                delta_star: r.analysis.delta_star,
                capture_delta: r.analysis.capture_delta,
                plan_delta: r.plan_delta,
                max_rotation: MaxRotation {
                    ccw: r.rotations[0][0].max_angle.max(r.rotations[1][0].max_angle),
                    cw: r.rotations[0][1].max_angle.max(r.rotations[1][1].max_angle),
                },
                cage_displacement: r.displacement,
            })
            .collect();
        PlanReport {
            part: PartReport::polygon(name, &p.grasp.polygon),
            robots: RobotsParams {
                robot_radius: p.grasp.robot_radius,
            },
            edges: p.grasp.edges,
            start: p.grasp.pose,
            robots_start: pts(&p.robots_start),
            roles,
            path: p.path.clone(),
            steps: p.steps.clone(),
            final_pose: p.final_pose,
            robots_final: pts(&p.capabilities.robots_at(&p.final_pose)),
            counts: PlanCounts {
                steps: p.steps.len(),
                immobilized_steps: p.steps.iter().filter(|s| s.pose_after.is_some()).count(),
                obstacles,
                iterations: p.iterations,
                path_poses: p.path.len(),
            },
            seconds,
        }
    }
}

/// The MICaDs of a triple (thesis §6.2), polygon frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MicadSummary {
    /// The edges, robot i on `edges[i]`.
    pub edges: [usize; 3],
    /// The common radius ρ.
    pub radius: Real,
    /// `double` (Lemma 5) or `triple` (6.2).
    pub case: MicadCase,
    /// The robot centres that immobilize the polygon (the discs touch the
    /// grown edges there).
    pub immobilizing: [[Real; 2]; 3],
    /// The disc centres: `immobilizing[i]` + ρ × edge i's outward normal.
    pub centers: [[Real; 2]; 3],
    /// Where the three contact normals meet.
    pub concurrency_point: [Real; 2],
    /// Lemma 3's `R_01, R_12, R_20`.
    pub capture_distances: [Real; 3],
    /// Whether ρ is the root of the thesis's three quadratics (Lemma 5);
    /// `false` when the convex search found the optimum with an edge-end or
    /// inner-side constraint active, or in the triple case.
    pub lemma5_root: bool,
}

impl MicadSummary {
    /// The summary of a MICaD triple.
    pub fn of(m: &Micad) -> MicadSummary {
        MicadSummary {
            edges: m.edges,
            radius: m.radius,
            case: m.case,
            immobilizing: pts(&m.immobilizing),
            centers: pts(&m.centers),
            concurrency_point: pt(&m.concurrency),
            capture_distances: m.capture_distances,
            lemma5_root: m.lemma5_root,
        }
    }
}

/// One edge triple of `ics robots micad` without `--edges`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct TripleSummary {
    /// The edges.
    pub edges: [usize; 3],
    /// The radius, `null` when the triple has no capture discs.
    pub radius: Option<Real>,
    /// The case, `null` when none.
    pub case: Option<MicadCase>,
    /// Why there are none.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
}

impl TripleSummary {
    /// The summary of one triple's result.
    pub fn of(t: &TripleResult) -> TripleSummary {
        match &t.micad {
            Ok(m) => TripleSummary {
                edges: t.edges,
                radius: Some(m.radius),
                case: Some(m.case),
                reason: None,
            },
            Err(e) => TripleSummary {
                edges: t.edges,
                radius: None,
                case: None,
                reason: Some(e.clone()),
            },
        }
    }
}

/// `counts` of `ics robots micad`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MicadCounts {
    /// Edge triples examined.
    pub triples: usize,
    /// Triples with capture discs.
    pub with_discs: usize,
}

/// The result of `ics robots micad` (thesis §6.2).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct MicadReport {
    /// The polygon.
    pub part: PartReport,
    /// The robots.
    pub robots: RobotsParams,
    /// The chosen triple (the best one without `--edges`).
    #[serde(flatten)]
    pub micad: MicadSummary,
    /// Without `--edges`: every edge triple, best first.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub triples: Option<Vec<TripleSummary>>,
    /// Counts.
    pub counts: MicadCounts,
    /// Wall time.
    pub seconds: Real,
}

impl MicadReport {
    /// Computes the capture discs of `edges`, or without them of every edge
    /// triple (the best one reported in full), timed. Returns the report and
    /// the chosen triple's discs. Thesis §6.2; an error when the triple has
    /// no discs, [`RobotsError::NoPlan`] when no triple has any.
    pub fn compute(
        name: &str,
        polygon: &ConvexPolygon,
        robot_radius: Real,
        edges: Option<[usize; 3]>,
    ) -> Result<(MicadReport, Micad), RobotsError> {
        let t0 = std::time::Instant::now();
        let (m, triples) = match edges {
            Some(e) => (crate::micad::micad(polygon, robot_radius, e)?, None),
            None => {
                let all = crate::micad::all_micads(polygon, robot_radius);
                let best = all.iter().find_map(|t| t.micad.as_ref().ok()).cloned();
                let Some(best) = best else {
                    return Err(RobotsError::NoPlan(format!(
                        "no edge triple of {name} has capture discs for robots of radius {robot_radius}"
                    )));
                };
                (best, Some(all))
            }
        };
        let counts = match &triples {
            Some(t) => MicadCounts {
                triples: t.len(),
                with_discs: t.iter().filter(|x| x.micad.is_ok()).count(),
            },
            None => MicadCounts {
                triples: 1,
                with_discs: 1,
            },
        };
        let report = MicadReport {
            part: PartReport::polygon(name, polygon),
            robots: RobotsParams { robot_radius },
            micad: MicadSummary::of(&m),
            triples: triples
                .as_ref()
                .map(|t| t.iter().map(TripleSummary::of).collect()),
            counts,
            seconds: t0.elapsed().as_secs_f64(),
        };
        Ok((report, m))
    }
}

/// `counts` of `ics robots follow` and `ics robots navigate`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FollowCounts {
    /// Robot motions (three per group).
    pub steps: usize,
    /// Groups of simultaneous motions.
    pub groups: usize,
    /// Proposed steps halved by CLEAR.
    pub halvings: usize,
    /// Poses of the object path.
    pub path_poses: usize,
    /// Obstacles.
    pub obstacles: usize,
    /// Obstacle edges.
    pub obstacle_edges: usize,
    /// Steps accepted by the single disc envelope.
    pub disc_accepts: usize,
    /// Corner envelopes (Lemma 8) tested.
    pub corner_envelopes: usize,
}

/// The result of `ics robots follow` (§6.3) and `ics robots navigate`
/// (§6.4).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct NavigationReport {
    /// The polygon.
    pub part: PartReport,
    /// The robots.
    pub robots: RobotsParams,
    /// The capture discs used.
    pub micad: MicadSummary,
    /// The polygon was grown by this for the global path (navigate; 0 for
    /// follow).
    pub grown_by: Real,
    /// The object path (θ continuous).
    pub path: Vec<Pose2>,
    /// Robot centres at the start: immobilizing the start pose.
    pub robots_start: [[Real; 2]; 3],
    /// The motions; those of a group move together.
    pub steps: Vec<Step>,
    /// The final pose (immobilized).
    pub final_pose: Pose2,
    /// The final robot centres.
    pub robots_final: [[Real; 2]; 3],
    /// Counts.
    pub counts: FollowCounts,
    /// Wall time.
    pub seconds: Real,
}

impl NavigationReport {
    /// The report of a path following.
    pub fn follow(
        name: &str,
        m: &Micad,
        path: &[Pose2],
        f: &Following,
        obstacles: (usize, usize),
        seconds: Real,
    ) -> NavigationReport {
        NavigationReport {
            part: PartReport::polygon(name, &m.polygon),
            robots: RobotsParams {
                robot_radius: m.robot_radius,
            },
            micad: MicadSummary::of(m),
            grown_by: 0.0,
            path: path.to_vec(),
            robots_start: pts(&f.robots_start),
            steps: f.steps.clone(),
            final_pose: f.final_pose,
            robots_final: pts(&m.robots_at(&f.final_pose)),
            counts: FollowCounts {
                steps: f.steps.len(),
                groups: f.advances.len(),
                halvings: f.halvings,
                path_poses: path.len(),
                obstacles: obstacles.0,
                obstacle_edges: obstacles.1,
                disc_accepts: 0,
                corner_envelopes: 0,
            },
            seconds,
        }
    }
    /// The report of a navigation.
    pub fn navigation(
        name: &str,
        n: &Navigation,
        obstacles: (usize, usize),
        seconds: Real,
    ) -> NavigationReport {
        let mut r =
            NavigationReport::follow(name, &n.micad, &n.path, &n.following, obstacles, seconds);
        r.grown_by = n.grown_by;
        r.counts.disc_accepts = n.stats.disc_accepts;
        r.counts.corner_envelopes = n.stats.corner_envelopes;
        r
    }
}

/// A path file for `ics robots follow`: `{"path": [pose, ...]}` (the
/// `path` of a navigation result works) or a bare array of poses.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(untagged)]
pub enum PathFile {
    /// `{"path": [...]}`.
    Object {
        /// The poses.
        path: Vec<Pose2>,
    },
    /// `[...]`.
    Bare(Vec<Pose2>),
}

impl PathFile {
    /// The poses.
    pub fn poses(self) -> Vec<Pose2> {
        match self {
            PathFile::Object { path } | PathFile::Bare(path) => path,
        }
    }
}

/// The polygon radius used as the path metric's `R` (largest vertex
/// distance from the reference point).
pub fn polygon_radius(p: &ConvexPolygon) -> Real {
    p.vertices()
        .iter()
        .map(|v| v.coords.norm())
        .fold(0.0, Real::max)
}

/// A unit vector as `[x, y]`.
pub fn vec2(v: &Vector2) -> [Real; 2] {
    [v.x, v.y]
}
