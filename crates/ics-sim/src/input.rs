//! Reading the planners' results (the one place that knows their JSON).
//!
//! The kind is taken from the top-level `command` field when present, and
//! otherwise from the documented keys. Only the documented inputs of each
//! plan are read (the part, the device parameters, the grasp's pins, the
//! plan's steps); everything else (ICS regions, capture triangles, poses)
//! is recomputed with the libraries and checked against the file, so a
//! file that does not match its part is refused instead of simulated.

use crate::gripper::{FaceReader, PinSetting};
use crate::robot_plan::RobotPlanInput;
use ics_core::geometry::{ConvexPolygon, ConvexPolyhedron};
use ics_core::math::{Matrix3, Point2, Point3, Pose2, Pose3, Real, Vector2, Vector3};
use ics_core::Tolerances;
use ics_gripper::{enumerate_grasps, GraspIcs, GripperParams, Pruning};
use ics_robots::motion::{capabilities, Motion, Step};
use ics_robots::{immobilizing_grasp, RobotsError};
use serde_json::Value;

/// A problem with the input file.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct InputError(pub String);

fn bad<T>(m: impl Into<String>) -> Result<T, InputError> {
    Err(InputError(m.into()))
}

/// The kind of result, as written in its `command` field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// `ics grasp --with-ics`.
    Grasp,
    /// `ics manipulate`.
    Manipulate,
    /// `ics robots plan`.
    RobotsPlan,
    /// `ics robots navigate`.
    RobotsNavigate,
}

impl Kind {
    /// The command name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Grasp => "grasp",
            Kind::Manipulate => "manipulate",
            Kind::RobotsPlan => "robots plan",
            Kind::RobotsNavigate => "robots navigate",
        }
    }
}

/// Which planner wrote `v`: its `command` field, else its keys.
pub fn detect(v: &Value) -> Result<Kind, InputError> {
    if let Some(c) = v.get("command").and_then(Value::as_str) {
        return match c {
            "grasp" => Ok(Kind::Grasp),
            "manipulate" => Ok(Kind::Manipulate),
            "robots plan" => Ok(Kind::RobotsPlan),
            "robots navigate" => Ok(Kind::RobotsNavigate),
            other => bad(format!(
                "the result of `ics {other}` cannot be simulated (expected grasp --with-ics, manipulate, robots plan or robots navigate)"
            )),
        };
    }
    let has = |k: &str| v.get(k).is_some();
    if has("grasps") && has("gripper") {
        Ok(Kind::Grasp)
    } else if has("plan") && has("gripper") {
        Ok(Kind::Manipulate)
    } else if has("steps") && has("robots_start") {
        Ok(Kind::RobotsPlan)
    } else {
        bad("not the JSON of ics grasp --with-ics, ics manipulate or ics robots plan (no \"command\" field, and neither \"grasps\", \"plan\" nor \"steps\")")
    }
}

fn get<'a>(v: &'a Value, k: &str, ctx: &str) -> Result<&'a Value, InputError> {
    v.get(k)
        .ok_or_else(|| InputError(format!("{ctx}: missing \"{k}\"")))
}
fn real(v: &Value, ctx: &str) -> Result<Real, InputError> {
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(x),
        _ => bad(format!("{ctx}: expected a finite number, got {v}")),
    }
}
fn field(v: &Value, k: &str, ctx: &str) -> Result<Real, InputError> {
    real(get(v, k, ctx)?, &format!("{ctx}.{k}"))
}
fn uint(v: &Value, k: &str, ctx: &str) -> Result<usize, InputError> {
    get(v, k, ctx)?
        .as_u64()
        .map(|x| x as usize)
        .ok_or_else(|| InputError(format!("{ctx}.{k}: expected a non-negative integer")))
}
fn array<'a>(v: &'a Value, ctx: &str) -> Result<&'a Vec<Value>, InputError> {
    v.as_array()
        .ok_or_else(|| InputError(format!("{ctx}: expected an array")))
}
fn reals<const N: usize>(v: &Value, ctx: &str) -> Result<[Real; N], InputError> {
    let a = array(v, ctx)?;
    if a.len() != N {
        return bad(format!("{ctx}: expected {N} numbers, got {}", a.len()));
    }
    let mut out = [0.0; N];
    for (k, x) in a.iter().enumerate() {
        out[k] = real(x, ctx)?;
    }
    Ok(out)
}
fn point2(v: &Value, ctx: &str) -> Result<Point2, InputError> {
    let [x, y] = reals::<2>(v, ctx)?;
    Ok(Point2::new(x, y))
}
fn pins(v: &Value, ctx: &str) -> Result<[[i64; 3]; 3], InputError> {
    let a = array(v, ctx)?;
    if a.len() != 3 {
        return bad(format!("{ctx}: expected three pins"));
    }
    let mut out = [[0i64; 3]; 3];
    for (i, p) in a.iter().enumerate() {
        let b = array(p, ctx)?;
        if b.len() != 3 {
            return bad(format!("{ctx}: a pin is [column, row, height]"));
        }
        for (k, x) in b.iter().enumerate() {
            // Integers, possibly written as integral reals (heights are
            // reals in `ics manipulate` since issue 14).
            out[i][k] = x
                .as_i64()
                .or_else(|| x.as_f64().filter(|f| f.fract() == 0.0).map(|f| f as i64))
                .ok_or_else(|| {
                    InputError(format!(
                        "{ctx}: pin entries are integers (discrete heights)"
                    ))
                })?;
        }
    }
    Ok(out)
}

/// The part of a gripper result (`part.vertices`, `part.faces`).
pub fn polyhedron(v: &Value) -> Result<ConvexPolyhedron, InputError> {
    let p = get(v, "part", "result")?;
    let verts = array(get(p, "vertices", "part")?, "part.vertices")?
        .iter()
        .map(|x| reals::<3>(x, "part.vertices").map(|[a, b, c]| Point3::new(a, b, c)))
        .collect::<Result<Vec<_>, _>>()?;
    let faces = array(get(p, "faces", "part")?, "part.faces")?
        .iter()
        .map(|f| {
            array(f, "part.faces")?
                .iter()
                .map(|i| {
                    i.as_u64()
                        .map(|i| i as usize)
                        .ok_or_else(|| InputError("part.faces: vertex indices are integers".into()))
                })
                .collect::<Result<Vec<_>, _>>()
        })
        .collect::<Result<Vec<_>, _>>()?;
    ConvexPolyhedron::new(verts, faces, &Tolerances::default())
        .map_err(|e| InputError(format!("part: {e}")))
}

/// The gripper parameters of a result.
pub fn gripper(v: &Value) -> Result<GripperParams, InputError> {
    let g = get(v, "gripper", "result")?;
    let p = GripperParams {
        grid: uint(g, "grid", "gripper")?,
        heights: uint(g, "heights", "gripper")?,
        pitch: field(g, "pitch", "gripper")?,
        height_step: field(g, "height_step", "gripper")?,
        pin_radius: field(g, "pin_radius", "gripper")?,
        ..Default::default()
    };
    p.validate()
        .map_err(|e| InputError(format!("gripper: {e}")))?;
    Ok(p)
}

fn pose3(v: &Value, ctx: &str) -> Result<Pose3, InputError> {
    let rows = array(get(v, "rotation", ctx)?, ctx)?;
    if rows.len() != 3 {
        return bad(format!("{ctx}.rotation: expected three rows"));
    }
    let mut m = Matrix3::zeros();
    for (i, r) in rows.iter().enumerate() {
        let [a, b, c] = reals::<3>(r, ctx)?;
        m[(i, 0)] = a;
        m[(i, 1)] = b;
        m[(i, 2)] = c;
    }
    let [x, y, z] = reals::<3>(get(v, "translation", ctx)?, ctx)?;
    Ok(Pose3::new(m, Vector3::new(x, y, z)))
}

/// A gripper result read back: the part, the gripper and the settings.
pub type GripperInput<T> = (ConvexPolyhedron, GripperParams, T);

/// The grasps of an `ics grasp --with-ics` result, each with its ICS,
/// recomputed from the part and the gripper and matched by bottom face,
/// pin faces and pins. Returns `(index in the file, setting)`; grasps
/// whose δ* is null are skipped.
pub fn grasps(v: &Value) -> Result<GripperInput<Vec<(usize, PinSetting)>>, InputError> {
    let part = polyhedron(v)?;
    let params = gripper(v)?;
    let list = array(get(v, "grasps", "result")?, "grasps")?;
    if list.first().is_some_and(|g| g.get("delta_star").is_none()) {
        return bad("grasps have no \"delta_star\": run `ics grasp` with --with-ics");
    }
    let set = enumerate_grasps(&part, &params, Pruning::Full, &|_| {})
        .map_err(|e| InputError(format!("recomputing the grasps: {e}")))?;
    let scale = part.diameter();
    let mut out = Vec::new();
    for (i, g) in list.iter().enumerate() {
        let ctx = format!("grasps[{i}]");
        if get(g, "delta_star", &ctx)?.is_null() {
            continue;
        }
        let bottom = uint(g, "bottom_face", &ctx)?;
        let faces = array(get(g, "pin_faces", &ctx)?, &ctx)?
            .iter()
            .map(|x| x.as_u64().map(|x| x as usize))
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| InputError(format!("{ctx}.pin_faces: integers")))?;
        let p = pins(get(g, "pins", &ctx)?, &ctx)?;
        let Some(found) = set
            .grasps
            .iter()
            .find(|h| h.bottom_face == bottom && h.pin_faces.as_slice() == faces && h.pins == p)
        else {
            return bad(format!(
                "{ctx}: no immobilizing grasp of this part on this gripper has bottom face {bottom}, pin faces {faces:?} and pins {p:?}"
            ));
        };
        let ics = GraspIcs::new(&part, found, &params)
            .ok_or_else(|| InputError(format!("{ctx}: its ICS region cannot be computed")))?;
        let ds = field(g, "delta_star", &ctx)?;
        if (ds - ics.delta_star).abs() > 1e-6 * scale.max(1.0) {
            return bad(format!(
                "{ctx}: delta_star {ds} differs from the recomputed {}",
                ics.delta_star
            ));
        }
        let planned = found.pose;
        out.push((
            i,
            PinSetting {
                bottom_face: bottom,
                pins: found.pins,
                ics,
                shift: Vector2::zeros(),
                lift: 0,
                planned,
            },
        ));
    }
    if out.is_empty() {
        return bad("the result has no grasp with an ICS region (delta_star)");
    }
    Ok((part, params, out))
}

/// The plan of an `ics manipulate` result: one setting per entry, the
/// first being the start node.
pub fn in_hand_plan(v: &Value) -> Result<GripperInput<Vec<PinSetting>>, InputError> {
    let part = polyhedron(v)?;
    let params = gripper(v)?;
    // Since issue 14 the plan is `steps` and `model` names the planner; the
    // replay here is of discrete plans on the thesis's regions.
    let margin = match v.get("model") {
        Some(m) if !m.is_null() => {
            let planner = m.get("planner").and_then(Value::as_str).unwrap_or("");
            let ics = m.get("ics").and_then(Value::as_str).unwrap_or("");
            if planner != "discrete" || ics != "thesis" {
                return bad(format!(
                    "the plan uses the {planner} planner on {ics} regions; ics simulate replays plans of `ics manipulate --planner discrete --ics thesis`"
                ));
            }
            field(m, "margin", "model")?
        }
        _ => 0.0,
    };
    let plan = match v.get("steps").filter(|s| s.is_array()) {
        Some(s) => s,
        None => get(v, "plan", "result")?,
    };
    if plan.is_null() {
        return bad("the result has no plan (the goal was unreachable)");
    }
    let plan = array(plan, "steps")?;
    let set = enumerate_grasps(&part, &params, Pruning::Full, &|_| {})
        .map_err(|e| InputError(format!("recomputing the grasps: {e}")))?;
    let scale = part.diameter().max(1.0);
    let mut out = Vec::new();
    for (k, e) in plan.iter().enumerate() {
        let ctx = format!("steps[{k}]");
        let abs = pins(get(e, "pins", &ctx)?, &ctx)?;
        let after = get(e, "pose_after", &ctx)?;
        let bottom = uint(after, "bottom_face", &ctx)?;
        let (theta, part_pose) = match after.get("part_pose") {
            Some(pp) => (field(get(after, "pose", &ctx)?, "theta", &ctx)?, pp),
            None => (field(after, "theta", &ctx)?, after),
        };
        let rel = abs.map(|p| [p[0] - abs[0][0], p[1] - abs[0][1], p[2] - abs[0][2]]);
        let found = set.grasps.iter().find(|g| {
            g.bottom_face == bottom
                && g.pins == rel
                && ics_core::math::wrap_angle(g.theta - theta).abs() < 1e-6
        });
        let Some(g) = found else {
            return bad(format!(
                "{ctx}: no immobilizing grasp of this part has bottom face {bottom}, pins {rel:?} (relative to pin 1) and θ = {theta}"
            ));
        };
        let ics = GraspIcs::new(&part, g, &params)
            .ok_or_else(|| InputError(format!("{ctx}: its ICS region cannot be computed")))?;
        let shift = Vector2::new(abs[0][0] as Real, abs[0][1] as Real) * params.pitch;
        let reader = FaceReader::new(&part, bottom);
        let planned = reader.pose(g.object_xy[0] + shift.x, g.object_xy[1] + shift.y, g.theta);
        let s = PinSetting {
            bottom_face: bottom,
            pins: g.pins,
            ics,
            shift,
            lift: abs[0][2],
            planned,
        };
        let file_pose = pose3(part_pose, &ctx)?;
        let close = field(e, "close_to", &ctx)?;
        let open = field(e, "open_to", &ctx)?;
        let tol = 1e-6 * scale;
        let (d0, ds) = (s.delta0(&params), s.delta_star(&params));
        if (close - d0).abs() > tol
            || (open - (d0 + (1.0 - margin) * (ds - d0))).abs() > tol
            || (file_pose.translation - planned.translation).norm() > tol
            || (file_pose.rotation - planned.rotation).norm() > 1e-6
        {
            return bad(format!(
                "{ctx}: close_to/open_to/pose_after differ from the values recomputed from the part and the pins"
            ));
        }
        out.push(s);
    }
    if out.is_empty() {
        return bad("the plan is empty");
    }
    Ok((part, params, out))
}

fn pose2(v: &Value, ctx: &str) -> Result<Pose2, InputError> {
    let th = field(v, "theta", ctx)?;
    let [x, y] = reals::<2>(get(v, "translation", ctx)?, ctx)?;
    Ok(Pose2::new(x, y, th))
}

fn polygon_of(v: &Value, ctx: &str) -> Result<ConvexPolygon, InputError> {
    let verts = array(get(v, "vertices", ctx)?, ctx)?
        .iter()
        .map(|x| point2(x, ctx))
        .collect::<Result<Vec<_>, _>>()?;
    ConvexPolygon::new(verts, &Tolerances::default()).map_err(|e| InputError(format!("{ctx}: {e}")))
}

fn robots_err(e: RobotsError) -> InputError {
    InputError(format!("recomputing the grasp: {e}"))
}

/// An `ics robots plan` result. Obstacles are read from its `obstacles`
/// (an array of `{"vertices": [...]}`) when present, else from `extra`
/// (the `--obstacles` file of the plan); a plan that counts obstacles but
/// comes with none is refused.
pub fn robot_plan(
    v: &Value,
    extra: Option<Vec<ConvexPolygon>>,
) -> Result<RobotPlanInput, InputError> {
    let polygon = polygon_of(get(v, "polygon", "result")?, "polygon")?;
    let radius = field(v, "robot_radius", "result")?;
    let e = array(get(v, "edges", "result")?, "edges")?;
    let edges: Vec<usize> = e
        .iter()
        .map(|x| x.as_u64().map(|x| x as usize))
        .collect::<Option<_>>()
        .ok_or_else(|| InputError("edges: integers".into()))?;
    if edges.len() != 3 {
        return bad("edges: expected three");
    }
    let start = pose2(get(v, "start", "result")?, "start")?;
    let grasp = immobilizing_grasp(&polygon, radius, [edges[0], edges[1], edges[2]], start)
        .map_err(robots_err)?;
    let roles = array(get(v, "roles", "result")?, "roles")?;
    let r0 = roles
        .first()
        .ok_or_else(|| InputError("roles: empty".into()))?;
    let safety = field(r0, "plan_delta", "roles[0]")? / field(r0, "capture_delta", "roles[0]")?;
    let caps = capabilities(&grasp, safety).map_err(robots_err)?;
    let rs = array(get(v, "robots_start", "result")?, "robots_start")?;
    if rs.len() != 3 {
        return bad("robots_start: expected three robots");
    }
    let robots_start = [
        point2(&rs[0], "robots_start")?,
        point2(&rs[1], "robots_start")?,
        point2(&rs[2], "robots_start")?,
    ];
    let scale = polygon.diameter().max(1.0);
    let q = grasp.robots();
    let apex = grasp.pose.apply(&caps.roles[0].triangle.vertices[0]);
    if (robots_start[0] - apex).norm() > 1e-6 * scale
        || (robots_start[1] - q[1]).norm() > 1e-6 * scale
        || (robots_start[2] - q[2]).norm() > 1e-6 * scale
    {
        return bad("robots_start differs from the grasp recomputed from the polygon, radius, edges and start");
    }
    let mut steps = Vec::new();
    for (k, s) in array(get(v, "steps", "result")?, "steps")?
        .iter()
        .enumerate()
    {
        let ctx = format!("steps[{k}]");
        let robot = uint(s, "robot", &ctx)?;
        if robot > 2 {
            return bad(format!("{ctx}.robot: 0, 1 or 2"));
        }
        let motion = match get(s, "motion", &ctx)?.as_str() {
            Some("line") => Motion::Line,
            Some("arc") => Motion::Arc {
                center: point2(get(s, "center", &ctx)?, &ctx)?,
                angle: field(s, "angle", &ctx)?,
            },
            _ => return bad(format!("{ctx}.motion: \"line\" or \"arc\"")),
        };
        let pa = get(s, "pose_after", &ctx)?;
        steps.push(Step {
            robot,
            motion,
            from: point2(get(s, "from", &ctx)?, &ctx)?,
            to: point2(get(s, "to", &ctx)?, &ctx)?,
            pose_after: if pa.is_null() {
                None
            } else {
                Some(pose2(pa, &ctx)?)
            },
            group: s.get("group").and_then(Value::as_u64).unwrap_or(0) as usize,
            step_size: s.get("step_size").and_then(Value::as_f64),
        });
    }
    let final_pose = pose2(get(v, "final_pose", "result")?, "final_pose")?;
    let counted = v
        .get("counts")
        .and_then(|c| c.get("obstacles"))
        .and_then(Value::as_u64)
        .unwrap_or(0) as usize;
    let obstacles = match v.get("obstacles") {
        Some(o) => array(o, "obstacles")?
            .iter()
            .enumerate()
            .map(|(i, x)| polygon_of(x, &format!("obstacles[{i}]")))
            .collect::<Result<Vec<_>, _>>()?,
        None => extra.unwrap_or_default(),
    };
    if obstacles.len() != counted {
        return bad(format!(
            "the plan was made among {counted} obstacles but {} are given (pass the plan's --obstacles FILE)",
            obstacles.len()
        ));
    }
    Ok(RobotPlanInput {
        polygon,
        radius,
        grasp,
        caps,
        robots_start,
        steps,
        final_pose,
        obstacles,
    })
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

/// The settings of grasps computed in-process (tests, demo, bench): each
/// grasp with its ICS, `(index, setting)`.
pub fn grasp_settings(
    part: &ConvexPolyhedron,
    params: &GripperParams,
    grasps: &[ics_gripper::Grasp],
) -> Vec<(usize, PinSetting)> {
    grasps
        .iter()
        .enumerate()
        .filter_map(|(i, g)| {
            let ics = GraspIcs::new(part, g, params)?;
            Some((
                i,
                PinSetting {
                    bottom_face: g.bottom_face,
                    pins: g.pins,
                    ics,
                    shift: Vector2::zeros(),
                    lift: 0,
                    planned: g.pose,
                },
            ))
        })
        .collect()
}

/// The settings of a capture-graph path computed in-process.
pub fn graph_plan(
    part: &ConvexPolyhedron,
    g: &ics_gripper::CaptureGraph,
    path: &[usize],
) -> Vec<PinSetting> {
    path.iter()
        .map(|&n| {
            let nd = g.nodes[n];
            let gr = &g.grasps[nd.grasp as usize];
            let shift = Vector2::new(nd.cell[0] as Real, nd.cell[1] as Real) * g.params.pitch;
            let c = g.config(n);
            let (cx, cy, ct) = (c.x(), c.y(), c.theta());
            PinSetting {
                bottom_face: gr.bottom_face,
                pins: gr.pins,
                ics: g.ics[nd.grasp as usize].clone(),
                shift,
                lift: nd.lift as i64,
                planned: FaceReader::new(part, gr.bottom_face).pose(cx, cy, ct),
            }
        })
        .collect()
}
