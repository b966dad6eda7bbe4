//! What the viewer needs beyond the results themselves, computed here in
//! Rust by the library (never in the page): the slices of each grasp's
//! maximum ICS V(δ*) (§4.4.1, Lemma 2) and the capture triangles of robot
//! plans (Lemma 1, §5.3).

use crate::progress::Progress;
use ics_core::geometry::{ConvexPolygon, ConvexPolyhedron};
use ics_core::math::{wrap_angle, Point2, Point3, Real};
use ics_core::report::{PartKind, PartReport};
use ics_core::Tolerances;
use ics_gripper::{Grasp, GraspIcs, GraspReport, GripperParams, Quadruple};
use ics_robots::report::PlanReport;
use serde::Serialize;

/// One slice `T(δ*, θ)` of an ICS region: the positions `(x, y)` of the
/// object frame's origin (gripper frame) that keep all three pins clear of
/// their faces at orientation θ.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct Slice {
    /// Orientation θ (radians, absolute).
    pub theta: Real,
    /// The triangle's vertices `L₁∩L₂, L₁∩L₃, L₂∩L₃`.
    pub triangle: [[Real; 2]; 3],
}

/// The maximum ICS V(δ*) of one grasp as a stack of slices over its
/// orientation range at δ*.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct IcsSlices {
    /// θ₀ of the immobilizing configuration.
    pub theta0: Real,
    /// δ₀.
    pub delta0: Real,
    /// δ*.
    pub delta_star: Real,
    /// `[θ', θ'']` at δ*.
    pub theta_range: [Real; 2],
    /// `(x₀, y₀)`: the object frame's origin in the immobilizing configuration.
    pub reference: [Real; 2],
    /// Slices at evenly spaced θ from θ' to θ'' (both included).
    pub slices: Vec<Slice>,
}

/// The capture triangle of one robot of a plan (polygon frame).
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct CaptureOut {
    /// The robot that parks in it.
    pub robot: usize,
    /// `[apex, X', X'']` at the plan's opening, in the polygon frame.
    pub triangle: [[Real; 2]; 3],
}

/// A polyhedron from a result's `part`, faces kept in their order (the
/// results' face numbers refer to it).
pub fn polyhedron(p: &PartReport) -> Result<ConvexPolyhedron, String> {
    if p.kind != PartKind::Polyhedron {
        return Err("part: expected a polyhedron (\"kind\": \"polyhedron\")".into());
    }
    let v = points::<3>(&p.vertices)?
        .into_iter()
        .map(|c| Point3::new(c[0], c[1], c[2]))
        .collect();
    ConvexPolyhedron::new(v, p.faces.clone(), &Tolerances::default())
        .map_err(|e| format!("part: {e}"))
}

/// A polygon from a result's `part`.
pub fn polygon(p: &PartReport) -> Result<ConvexPolygon, String> {
    if p.kind != PartKind::Polygon {
        return Err("part: expected a polygon (\"kind\": \"polygon\")".into());
    }
    let v = points::<2>(&p.vertices)?
        .into_iter()
        .map(|c| Point2::new(c[0], c[1]))
        .collect();
    ConvexPolygon::new(v, &Tolerances::default()).map_err(|e| format!("part: {e}"))
}

fn points<const N: usize>(v: &[Vec<f64>]) -> Result<Vec<[f64; N]>, String> {
    v.iter()
        .enumerate()
        .map(|(k, c)| {
            <[f64; N]>::try_from(c.as_slice()).map_err(|_| {
                format!(
                    "part.vertices[{k}]: expected {N} coordinates, got {}",
                    c.len()
                )
            })
        })
        .collect()
}

/// The library's grasp from its JSON, checked against the part: its faces
/// exist and form a grasp quadruple, and θ₀ and the object frame's origin
/// follow from the pose and the bottom face's frame exactly as the
/// enumeration defines them (R = Rz(θ₀)·B).
fn grasp_of(
    part: &ConvexPolyhedron,
    g: &Grasp,
    params: &GripperParams,
    k: usize,
) -> Result<Quadruple, String> {
    let nf = part.face_count();
    for f in std::iter::once(g.bottom_face).chain(g.pin_faces) {
        if f >= nf {
            return Err(format!(
                "grasps[{k}]: face {f} does not exist (the part has {nf} faces)"
            ));
        }
    }
    let q =
        Quadruple::new(part, g.bottom_face, g.pin_faces, params.pin_radius).ok_or_else(|| {
            format!(
                "grasps[{k}]: faces {} and {:?} do not form a grasp of this part",
                g.bottom_face, g.pin_faces
            )
        })?;
    let rz = g.pose.rotation * q.bottom.rotation.transpose();
    let theta = rz[(1, 0)].atan2(rz[(0, 0)]);
    let origin = g.pose.apply(&q.bottom.origin);
    let scale = part.diameter().max(1.0);
    if wrap_angle(theta - g.theta).abs() > 1e-6
        || (origin.x - g.object_xy[0]).abs() > 1e-6 * scale
        || (origin.y - g.object_xy[1]).abs() > 1e-6 * scale
    {
        return Err(format!(
            "grasps[{k}]: \"theta\" and \"object_xy\" do not follow from the pose and bottom face {} (is the JSON from another part?)",
            g.bottom_face
        ));
    }
    Ok(q)
}

/// The slices of one grasp's V(δ*), or `None` when its ICS is not found
/// (the library's numerical failure case). Errors when the grasp does not
/// fit the part (its pose does not rest on its bottom face, or θ₀ of the
/// contact sinusoid is not the pose's).
pub fn grasp_slices(
    part: &ConvexPolyhedron,
    grasp: &Grasp,
    params: &GripperParams,
    n: usize,
    k: usize,
) -> Result<Option<IcsSlices>, String> {
    let q = grasp_of(part, grasp, params, k)?;
    let tol = 1e-6;
    let rz = grasp.pose.rotation * q.bottom.rotation.transpose();
    if (rz[(2, 2)] - 1.0).abs() > tol {
        return Err(format!(
            "grasps[{k}]: the pose does not put face {} on the bottom plate",
            grasp.bottom_face
        ));
    }
    let Some(ics) = GraspIcs::from_quadruple(&q, grasp, params) else {
        return Ok(None);
    };
    if wrap_angle(ics.theta0 - grasp.theta).abs() > tol {
        return Err(format!(
            "grasps[{k}]: the pose's orientation {:.9} is not the grasp's θ₀ = {:.9} (is the JSON from another part or gripper?)",
            grasp.theta, ics.theta0
        ));
    }
    // θ₀ of the sinusoid is the pose's up to 2π: express the range around the pose's.
    let shift = grasp.theta - ics.theta0;
    let (a, b) = ics.theta_range;
    let slices = (0..n)
        .map(|i| {
            let th = a + (b - a) * i as Real / (n - 1) as Real;
            let v = ics.vertices(ics.delta_star, th);
            Slice {
                theta: th + shift,
                triangle: v.map(|p: Point2| [p.x, p.y]),
            }
        })
        .collect();
    Ok(Some(IcsSlices {
        theta0: ics.theta0 + shift,
        delta0: ics.delta0,
        delta_star: ics.delta_star,
        theta_range: [a + shift, b + shift],
        reference: grasp.object_xy,
        slices,
    }))
}

/// Slices of every grasp of a result, with a progress bar for long runs.
pub fn grasp_result_slices(
    r: &GraspReport,
    n: usize,
    quiet: bool,
) -> Result<Vec<Option<IcsSlices>>, String> {
    let part = polyhedron(&r.part)?;
    let params = r.gripper;
    params.validate().map_err(|e| format!("gripper: {e}"))?;
    let grasps = r.grasps.as_deref().unwrap_or_default();
    let bar = Progress::new(grasps.len() as u64, "ICS slices", quiet);
    let mut out = Vec::with_capacity(grasps.len());
    for (k, gr) in grasps.iter().enumerate() {
        out.push(grasp_slices(&part, &gr.grasp, &params, n, k)?);
        bar.set(k as u64 + 1);
    }
    bar.finish();
    Ok(out)
}

/// The capture triangle of every robot of a plan, recomputed from the
/// polygon, radius, edges and start pose (the planner's own capabilities),
/// and checked against the plan's `roles`.
pub fn plan_capture_triangles(r: &PlanReport) -> Result<Vec<CaptureOut>, String> {
    let poly = polygon(&r.part)?;
    let radius = r.robots.robot_radius;
    let grasp = ics_robots::immobilizing_grasp(&poly, radius, r.edges, r.start)
        .map_err(|e| format!("the plan's grasp: {e}"))?;
    let safety = match r.roles.first() {
        Some(role) if role.capture_delta > 0.0 => role.plan_delta / role.capture_delta,
        _ => return Err("\"roles\" is empty".into()),
    };
    let caps = ics_robots::motion::capabilities(&grasp, safety.clamp(1e-9, 1.0))
        .map_err(|e| format!("the plan's grasp: {e}"))?;
    let mut out = Vec::new();
    for role in &caps.roles {
        if let Some(given) = r.roles.iter().find(|x| x.robot == role.mover) {
            let scale = role.plan_delta.abs().max(1.0);
            if (given.plan_delta - role.plan_delta).abs() > 1e-6 * scale {
                return Err(format!(
                    "roles: robot {}'s plan_delta is {} but its grasp gives {} (is the JSON from another polygon or radius?)",
                    role.mover, given.plan_delta, role.plan_delta
                ));
            }
        }
        out.push(CaptureOut {
            robot: role.mover,
            triangle: role.triangle.vertices.map(|p| [p.x, p.y]),
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::math::{rot_z, Pose2, Vector3};
    use ics_gripper::{enumerate_grasps, Pruning};

    /// A grasp through its JSON (12-digit rounding), as `ics view` reads it.
    fn grasp_in(g: &Grasp) -> Grasp {
        serde_json::from_value(ics_core::output::to_value(g).unwrap())
            .expect("documented grasp JSON")
    }

    /// Signed distances (positive inside the part) of the three pin tips
    /// from their faces' planes, with the part's object frame at (x, y, θ)
    /// and the jaws at δ: computed in 3D from the grasp's pose, not from the
    /// constraint lines the slices come from.
    fn pin_depths(
        part: &ConvexPolyhedron,
        g: &Grasp,
        p: &GripperParams,
        x: Real,
        y: Real,
        th: Real,
        delta: Real,
    ) -> [Real; 3] {
        let rz = rot_z(th - g.theta);
        let rot = rz * g.pose.rotation;
        let p0 = Vector3::new(g.object_xy[0], g.object_xy[1], 0.0);
        let t = Vector3::new(x, y, 0.0) - rz * (p0 - g.pose.translation);
        [0, 1, 2].map(|i| {
            let tip = Vector3::new(
                g.pins[i][0] as Real * p.pitch,
                g.pins[i][1] as Real * p.pitch,
                delta - g.pins[i][2] as Real * p.height_step,
            );
            let local = Point3::from(rot.transpose() * (tip - t));
            part.plane(g.pin_faces[i]).signed_distance(&local)
        })
    }

    #[test]
    fn slices_are_where_the_pins_clear_their_faces_checked_in_3d() {
        let part = ics_core::shapes::builtin_tetrahedron();
        let params = GripperParams::default();
        let set = enumerate_grasps(&part, &params, Pruning::Full, &|_| {}).unwrap();
        let r = params.pin_radius;
        let mut checked = 0;
        let mut outside_hits = 0;
        for g in set.grasps.iter().step_by(37) {
            let Some(s) = grasp_slices(&part, &grasp_in(g), &params, 9, 0).unwrap() else {
                continue;
            };
            assert!(
                (s.reference[0] - g.object_xy[0]).abs() < 1e-9
                    && (s.reference[1] - g.object_xy[1]).abs() < 1e-9
            );
            assert!(wrap_angle(s.theta0 - g.theta).abs() < 1e-9);
            assert!(s.theta_range[0] <= s.theta0 + 1e-9 && s.theta0 <= s.theta_range[1] + 1e-9);
            // At the immobilizing configuration and δ₀ every pin touches its face.
            for d in pin_depths(
                &part,
                g,
                &params,
                g.object_xy[0],
                g.object_xy[1],
                g.theta,
                s.delta0,
            ) {
                assert!((d + r).abs() < 1e-6, "touching at δ₀: {d}");
            }
            for sl in &s.slices {
                let c = sl
                    .triangle
                    .iter()
                    .fold([0.0, 0.0], |a, p| [a[0] + p[0] / 3.0, a[1] + p[1] / 3.0]);
                // Vertices and centroid: every pin clear (or touching).
                for q in sl.triangle.iter().chain(std::iter::once(&c)) {
                    for d in pin_depths(&part, g, &params, q[0], q[1], sl.theta, s.delta_star) {
                        assert!(
                            d <= -r + 1e-6,
                            "pin inside the grown face at a slice point: {d}"
                        );
                    }
                    checked += 1;
                }
                // Beyond each vertex, away from the centroid: some pin hits its face.
                for q in &sl.triangle {
                    let dx = q[0] - c[0];
                    let dy = q[1] - c[1];
                    let n = (dx * dx + dy * dy).sqrt();
                    if n < 1e-6 {
                        continue;
                    }
                    let out = [q[0] + 0.05 * dx / n, q[1] + 0.05 * dy / n];
                    let d = pin_depths(&part, g, &params, out[0], out[1], sl.theta, s.delta_star);
                    assert!(
                        d.iter().any(|&d| d > -r),
                        "outside the slice yet all pins clear: {d:?}"
                    );
                    outside_hits += 1;
                }
            }
        }
        assert!(
            checked > 100 && outside_hits > 50,
            "{checked} {outside_hits}"
        );
    }

    #[test]
    fn a_grasp_of_another_part_is_refused() {
        let tet = ics_core::shapes::builtin_tetrahedron();
        let params = GripperParams::default();
        let g = &enumerate_grasps(&tet, &params, Pruning::Full, &|_| {})
            .unwrap()
            .grasps[0];
        let mut gi = grasp_in(g);
        // Turn the pose about z: θ₀ and the origin no longer follow from it.
        let rz = rot_z(0.4);
        gi.pose.rotation = rz * g.pose.rotation;
        let e = grasp_slices(&tet, &gi, &params, 5, 7).unwrap_err();
        assert!(
            e.starts_with("grasps[7]:") && e.contains("object_xy"),
            "{e}"
        );
        // Turn the whole grasp: consistent, but the pins' contact sinusoid
        // (fixed by the pins) no longer has its θ₀ there.
        gi.pose.translation = rz * g.pose.translation;
        gi.theta = g.theta + 0.4;
        let o = rz * Vector3::new(g.object_xy[0], g.object_xy[1], 0.0);
        gi.object_xy = [o.x, o.y];
        let e = grasp_slices(&tet, &gi, &params, 5, 7).unwrap_err();
        assert!(e.starts_with("grasps[7]:") && e.contains("θ₀"), "{e}");
        gi.bottom_face = 9;
        assert!(grasp_slices(&tet, &gi, &params, 5, 7)
            .unwrap_err()
            .contains("face 9"));
    }

    #[test]
    fn capture_triangles_hold_the_opened_start_robot() {
        let (name, tri) = ics_io::load_polygon("triangle").unwrap();
        let start = Pose2::new(30.0, -10.0, 0.4);
        let goal = Pose2::new(200.0, 50.0, 1.0);
        let p =
            ics_robots::plan(&tri, 31.0, start, goal, &ics_robots::PlanOptions::default()).unwrap();
        let v = ics_core::output::to_value(&ics_core::output::Document::new(
            "robots plan",
            &ics_robots::report::PlanReport::new(&name, &p, 0, 0.0),
        ))
        .unwrap();
        let r: PlanReport = serde_json::from_value(v).unwrap();
        let caps = plan_capture_triangles(&r).unwrap();
        assert_eq!(
            caps.iter().map(|c| c.robot).collect::<Vec<_>>(),
            vec![0, 1, 2]
        );
        // Robot 0 starts opened by its plan δ: inside its capture triangle at the start pose.
        let t0 = &caps[0].triangle;
        let q = start.inverse_apply(&Point2::new(r.robots_start[0][0], r.robots_start[0][1]));
        let cross = |a: [f64; 2], b: [f64; 2], p: Point2| {
            (b[0] - a[0]) * (p.y - a[1]) - (b[1] - a[1]) * (p.x - a[0])
        };
        let s: Vec<f64> = (0..3).map(|k| cross(t0[k], t0[(k + 1) % 3], q)).collect();
        assert!(
            s.iter().all(|&x| x >= -1e-6) || s.iter().all(|&x| x <= 1e-6),
            "{s:?}"
        );
        // A plan JSON whose roles disagree with its polygon is refused.
        let mut bad = r;
        bad.robots.robot_radius = 20.0;
        assert!(plan_capture_triangles(&bad)
            .unwrap_err()
            .contains("plan_delta"));
    }
}
