//! Reading the planners' results: the one place that knows their formats.
//!
//! The kind is taken from the top-level `command` field when present, and
//! otherwise from the documented keys. Results that have a typed report in
//! their library are read through it with serde (`ics grasp`:
//! [`ics_gripper::GraspReport`]; `ics robots plan`:
//! [`ics_robots::report::PlanReport`]; `ics robots navigate|follow`:
//! [`ics_robots::report::NavigationReport`]), so a format change is a
//! compile error here rather than a silent misreading; `ics manipulate`,
//! which has no typed report on main yet, is read by hand in
//! [`manipulate`] alone. Only the inputs of each plan are trusted (the
//! part, the device parameters, the grasp's pins, the plan's steps);
//! everything else (ICS regions, capture triangles, discs, poses) is
//! recomputed with the libraries and checked against the file, so a file
//! that does not match its part is refused instead of simulated.

mod grasp;
pub mod manipulate;
mod planned;
mod robots;

pub use grasp::{grasp_settings, grasps};
pub use manipulate::{graph_plan, in_hand_plan};
pub use robots::{navigation, robot_plan};

use ics_core::geometry::{ConvexPolygon, ConvexPolyhedron};
use ics_core::math::{Point2, Point3};
use ics_core::report::{PartKind, PartReport};
use ics_core::Tolerances;
use serde::de::DeserializeOwned;
use serde_json::Value;

/// A gripper result read back: the part, the gripper and the settings.
pub type GripperInput<T> = (ConvexPolyhedron, ics_gripper::GripperParams, T);

/// A problem with the input file.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct InputError(pub String);

pub(crate) fn bad<T>(m: impl Into<String>) -> Result<T, InputError> {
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
    /// `ics robots navigate` (thesis §6.4).
    RobotsNavigate,
    /// `ics robots follow` (thesis §6.3).
    RobotsFollow,
}

impl Kind {
    /// The command name.
    pub fn name(self) -> &'static str {
        match self {
            Kind::Grasp => "grasp",
            Kind::Manipulate => "manipulate",
            Kind::RobotsPlan => "robots plan",
            Kind::RobotsNavigate => "robots navigate",
            Kind::RobotsFollow => "robots follow",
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
            "robots follow" => Ok(Kind::RobotsFollow),
            other => bad(format!(
                "the result of `ics {other}` cannot be simulated (expected grasp --with-ics, manipulate, robots plan, robots navigate or robots follow)"
            )),
        };
    }
    let has = |k: &str| v.get(k).is_some();
    if has("grasps") && has("gripper") {
        Ok(Kind::Grasp)
    } else if has("plan") && has("gripper") {
        Ok(Kind::Manipulate)
    } else if has("steps") && has("micad") {
        Ok(Kind::RobotsNavigate)
    } else if has("steps") && has("robots_start") {
        Ok(Kind::RobotsPlan)
    } else {
        bad("not the JSON of ics grasp --with-ics, ics manipulate or ics robots plan|navigate|follow (no \"command\" field, and neither \"grasps\", \"plan\" nor \"steps\")")
    }
}

/// `v` read as the typed report `T` of `kind` (unknown keys, such as
/// `schema_version` and `command`, are ignored).
pub(crate) fn typed<T: DeserializeOwned>(v: &Value, kind: Kind) -> Result<T, InputError> {
    T::deserialize(v).map_err(|e| {
        InputError(format!(
            "not the JSON of `ics {}` as documented in docs/json.md: {e}",
            kind.name()
        ))
    })
}

/// The solid of a `part` object (`kind` `polyhedron`).
pub fn polyhedron_of(p: &PartReport) -> Result<ConvexPolyhedron, InputError> {
    if p.kind != PartKind::Polyhedron {
        return bad("part: expected a polyhedron (\"kind\": \"polyhedron\")");
    }
    let verts = p
        .vertices
        .iter()
        .map(|v| match v.as_slice() {
            [x, y, z] if [x, y, z].iter().all(|c| c.is_finite()) => Ok(Point3::new(*x, *y, *z)),
            _ => bad("part.vertices: expected [x, y, z] with finite coordinates"),
        })
        .collect::<Result<Vec<_>, _>>()?;
    ConvexPolyhedron::new(verts, p.faces.clone(), &Tolerances::default())
        .map_err(|e| InputError(format!("part: {e}")))
}

/// The polygon of a `part` object (`kind` `polygon`).
pub fn polygon_of(p: &PartReport) -> Result<ConvexPolygon, InputError> {
    if p.kind != PartKind::Polygon {
        return bad("part: expected a polygon (\"kind\": \"polygon\")");
    }
    points2(&p.vertices, "part.vertices").and_then(|v| {
        ConvexPolygon::new(v, &Tolerances::default()).map_err(|e| InputError(format!("part: {e}")))
    })
}

fn points2(v: &[Vec<f64>], ctx: &str) -> Result<Vec<Point2>, InputError> {
    v.iter()
        .map(|p| match p.as_slice() {
            [x, y] if x.is_finite() && y.is_finite() => Ok(Point2::new(*x, *y)),
            _ => bad(format!("{ctx}: expected [x, y] with finite coordinates")),
        })
        .collect()
}

/// Robot centres `[[x, y]; 3]` as points, checked finite.
pub(crate) fn robots3(v: &[[f64; 2]; 3], ctx: &str) -> Result<[Point2; 3], InputError> {
    if v.iter().flatten().any(|c| !c.is_finite()) {
        return bad(format!("{ctx}: coordinates must be finite"));
    }
    Ok(v.map(|p| Point2::new(p[0], p[1])))
}
