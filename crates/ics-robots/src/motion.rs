//! Robot motions that keep the polygon caged (thesis §5.4): grasp
//! execution, rotation by arcs (Fig. 5.9) and translation by two opposite
//! rotations (Fig. 5.10).
//!
//! Everything is computed once for the grasp at the identity pose (the
//! polygon frame) and moved with the polygon: the robots' relative
//! configuration, hence the cage, is invariant under rigid motions of the
//! whole scene.
//!
//! **Rotation about robot j by φ (sense σ), moving robot k, with robot m
//! parked.** Robot m leaves its immobilizing position for a point `p` of its
//! capture triangle I such that the arc `Rot_{q_j}(−σ s) p`, `s ∈ [0, φ]`,
//! stays in I. Then robot k turns about robot j by σφ, and robot m returns
//! to its immobilizing position turned by σφ about robot j. During the arc,
//! the robots' triangle is the rotation by σs of the triangle with robot k
//! fixed and robot m at `Rot_{q_j}(−σ s) p ∈ I`, which cages by Lemma 1; the
//! last line, turned back by −σφ, joins two points of the convex I. The
//! polygon ends immobilized at its pose turned by σφ about robot j.
//!
//! **Translation.** A rotation by σφ about robot j (moving k) followed by
//! −σφ about robot k (moving j) translates the polygon by
//! `(R(σφ) − I)(q_k − q_j)`, of length `2 L sin(φ/2)`, at angle φ/2 to the
//! normal of `q_j q_k`.

use crate::cage::{analyze_cage, CageAnalysis, CaptureTriangle};
use crate::envelope::Envelope;
use crate::error::RobotsError;
use crate::grasp::{rotate, rotate_about, Grasp};
use ics_core::math::Pose2;
use ics_core::math::{Point2, Real, Vector2};
use ics_core::roots::solve_cos_sin;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// How a robot moves in one step (serialized as `"motion": "line"` or
/// `"motion": "arc"` with `center` and `angle` beside it).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(tag = "motion", rename_all = "snake_case")]
pub enum Motion {
    /// A straight segment from `from` to `to`.
    Line,
    /// `from` rotated about `center` by `angle` (radians, CCW positive)
    /// gives `to`.
    Arc {
        /// Centre of the arc.
        #[schemars(with = "[f64; 2]")]
        center: Point2,
        /// Signed angle.
        angle: Real,
    },
}

/// One motion of one robot. The same shape serves `ics robots plan` (one
/// robot at a time, each step its own `group`) and `ics robots navigate`
/// (the three robots of a `group` move together).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct Step {
    /// Which robot moves (0-based, the grasp's numbering).
    pub robot: usize,
    /// How it moves.
    #[serde(flatten)]
    pub motion: Motion,
    /// Start of the robot's centre.
    #[schemars(with = "[f64; 2]")]
    pub from: Point2,
    /// End of the robot's centre.
    #[schemars(with = "[f64; 2]")]
    pub to: Point2,
    /// The polygon's pose after the step when it is immobilized then
    /// (guaranteed), `None` when it is only caged.
    pub pose_after: Option<Pose2>,
    /// Steps of one group move simultaneously (0-based, increasing).
    pub group: usize,
    /// Path-following plans: the advance along the path of this group
    /// (thesis §6.3's δ, in the path's length); `None` for ch. 5 plans.
    pub step_size: Option<Real>,
}

impl Step {
    /// The robot's position at fraction `u ∈ [0, 1]` of the step.
    pub fn at(&self, u: Real) -> Point2 {
        match self.motion {
            Motion::Line => self.from + (self.to - self.from) * u,
            Motion::Arc { center, angle } => rotate_about(&self.from, &center, angle * u),
        }
    }
}

/// One way to rotate the polygon: about robot `pivot`, moving robot
/// `moving`, with robot `mover` parked at `park` (polygon frame).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RotationMove {
    /// The robot parked in its capture triangle.
    pub mover: usize,
    /// The robot the rotation is about.
    pub pivot: usize,
    /// The robot that moves on the arc.
    pub moving: usize,
    /// +1 counter-clockwise, −1 clockwise.
    pub sign: Real,
    /// Where the parked robot waits (polygon frame).
    pub park: Point2,
    /// The largest angle this move may turn (radians).
    pub max_angle: Real,
}

/// Robot `mover` as the moving robot of §5.2: its cage analysis along its
/// edge's outward normal, the capture triangle used for planning, and the
/// rotations it allows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Role {
    /// Robot index (the grasp's numbering).
    pub mover: usize,
    /// The analysis with this robot listed first (polygon frame).
    pub analysis: CageAnalysis,
    /// The opening the planner uses: `safety × capture_delta`.
    pub plan_delta: Real,
    /// The capture triangle at `plan_delta` (polygon frame).
    pub triangle: CaptureTriangle,
    /// How far any point of the polygon can be from its immobilized
    /// position while caged with this robot anywhere in `triangle` (exact,
    /// from the envelope: [`cage_displacement`]).
    pub displacement: Real,
    /// Rotations: `[pivot (mover+1)%3, pivot (mover+2)%3] × [CCW, CW]`.
    pub rotations: [[RotationMove; 2]; 2],
}

/// The manipulation capabilities of a grasp (polygon frame).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Capabilities {
    /// The grasp at the identity pose.
    pub grasp: Grasp,
    /// One role per robot.
    pub roles: Vec<Role>,
    /// The safety factor applied to every `capture_delta`.
    pub safety: Real,
}

/// First `s > 0` at which `p` turned about `center` by `−sign·s` leaves the
/// triangle (π when it never does within half a turn).
pub fn arc_exit(p: &Point2, center: &Point2, sign: Real, tri: &CaptureTriangle) -> Real {
    let w = p - center;
    let mut best = PI;
    for k in 0..3 {
        let n = tri.normals[k];
        let h0 = n.dot(&center.coords) - tri.offsets[k];
        // h(s) = h0 + cos s (n·w) + sign sin s (n × w) after R(−sign s).
        let a = n.dot(&w);
        let b = sign * (n.x * w.y - n.y * w.x);
        if h0 + a <= 0.0 {
            return 0.0;
        }
        for r in solve_cos_sin(a, b, -h0) {
            let s = r.rem_euclid(2.0 * PI);
            if s > 1e-12 && s < best {
                best = s;
            }
        }
    }
    best
}

fn best_park(tri: &CaptureTriangle, center: &Point2, sign: Real, samples: usize) -> (Point2, Real) {
    let [a, b, c] = tri.vertices;
    let mut best = (Point2::from((a.coords + b.coords + c.coords) / 3.0), 0.0);
    for i in 1..samples {
        for j in 1..(samples - i) {
            let u = i as Real / samples as Real;
            let v = j as Real / samples as Real;
            let p = a + (b - a) * u + (c - a) * v;
            let s = arc_exit(&p, center, sign, tri);
            if s > best.1 {
                best = (p, s);
            }
        }
    }
    best
}

/// The exact largest distance of any polygon point from its immobilized
/// position while robot 0 of `a` is anywhere in the capture triangle `tri`
/// (the others immobilizing): robot 0 enters only its own constraint,
/// linearly, so the union of the cages over `tri` is the union over its
/// three vertices (the argument of Lemma 8), and each vertex's envelope
/// reach is exact ([`Envelope::reach`]). Infinite when a vertex has no
/// bounded cage.
pub fn cage_displacement(a: &CageAnalysis, tri: &CaptureTriangle) -> Real {
    let g = &a.grasp;
    let mut worst: Real = 0.0;
    for v in tri.vertices {
        let mut q = g.robots();
        q[0] = v;
        let env = Envelope::new(&g.polygon, &g.lines, &q);
        match env.reach(&g.pose) {
            Some(r) => worst = worst.max(r),
            None => continue,
        }
    }
    worst
}

/// The capabilities of `grasp` (any pose; it is moved to the identity):
/// one role per robot, each opening along its edge's outward normal, with
/// the planning opening `safety × capture_delta` (`0 < safety ≤ 1`).
pub fn capabilities(grasp: &Grasp, safety: Real) -> Result<Capabilities, RobotsError> {
    if !(safety > 0.0 && safety <= 1.0) {
        return Err(RobotsError::InvalidParameter(format!(
            "safety must be in (0, 1] (got {safety})"
        )));
    }
    let g0 = grasp.at_pose(Pose2::identity());
    let mut roles = Vec::new();
    for m in 0..3 {
        let (gm, order) = g0.with_mover(m);
        let a = analyze_cage(&gm, -gm.world_normal(0))?;
        let plan_delta = safety * a.capture_delta;
        let tri = a.triangle_at(plan_delta).ok_or_else(|| {
            RobotsError::InvalidParameter(
                "capture triangle undefined at the planning opening".into(),
            )
        })?;
        let q = g0.robots();
        let mut rotations = [[RotationMove {
            mover: m,
            pivot: 0,
            moving: 0,
            sign: 1.0,
            park: Point2::origin(),
            max_angle: 0.0,
        }; 2]; 2];
        for (slot, &pivot) in [order[1], order[2]].iter().enumerate() {
            let moving = if slot == 0 { order[2] } else { order[1] };
            for (si, sign) in [1.0, -1.0].into_iter().enumerate() {
                let (park, max_angle) = best_park(&tri, &q[pivot], sign, 40);
                rotations[slot][si] = RotationMove {
                    mover: m,
                    pivot,
                    moving,
                    sign,
                    park,
                    max_angle,
                };
            }
        }
        let displacement = cage_displacement(&a, &tri);
        roles.push(Role {
            mover: m,
            analysis: a,
            plan_delta,
            triangle: tri,
            displacement,
            rotations,
        });
    }
    Ok(Capabilities {
        grasp: g0,
        roles,
        safety,
    })
}

impl Capabilities {
    /// The robot centres with the polygon at `pose`.
    pub fn robots_at(&self, pose: &Pose2) -> [Point2; 3] {
        self.grasp.at_pose(*pose).robots()
    }

    /// The three steps of one rotation by `angle` (`0 < angle ≤
    /// mv.max_angle`) with the polygon immobilized at `pose`, and the pose
    /// after them.
    pub fn rotation_steps(
        &self,
        pose: &Pose2,
        mv: &RotationMove,
        angle: Real,
    ) -> (Vec<Step>, Pose2) {
        let q = self.robots_at(pose);
        let pivot = q[mv.pivot];
        let park = pose.apply(&mv.park);
        let phi = mv.sign * angle;
        let after = pose.rotated_about(&pivot, phi);
        let steps = vec![
            Step {
                robot: mv.mover,
                motion: Motion::Line,
                from: q[mv.mover],
                to: park,
                pose_after: None,
                group: 0,
                step_size: None,
            },
            Step {
                robot: mv.moving,
                motion: Motion::Arc {
                    center: pivot,
                    angle: phi,
                },
                from: q[mv.moving],
                to: rotate_about(&q[mv.moving], &pivot, phi),
                pose_after: None,
                group: 0,
                step_size: None,
            },
            Step {
                robot: mv.mover,
                motion: Motion::Line,
                from: park,
                to: rotate_about(&q[mv.mover], &pivot, phi),
                pose_after: Some(after),
                group: 0,
                step_size: None,
            },
        ];
        (steps, after)
    }

    /// The largest |φ| of a translation family of role `m` with sign of φ.
    pub fn family_limit(&self, m: usize, positive: bool) -> Real {
        let r = &self.roles[m].rotations;
        if positive {
            r[0][0].max_angle.min(r[1][1].max_angle)
        } else {
            r[0][1].max_angle.min(r[1][0].max_angle)
        }
    }

    /// The translation `(R(φ) − I)(q_k − q_j)` of family `m` at `pose`
    /// (`j = (m+1)%3`, `k = (m+2)%3`).
    pub fn family_vector(&self, pose: &Pose2, m: usize, phi: Real) -> Vector2 {
        let q = self.robots_at(pose);
        let w = q[(m + 2) % 3] - q[(m + 1) % 3];
        rotate(&w, phi) - w
    }

    /// The six steps of family `m` with signed angle φ: rotate by φ about
    /// robot (m+1)%3, then by −φ about robot (m+2)%3. A pure translation.
    pub fn translation_steps(&self, pose: &Pose2, m: usize, phi: Real) -> (Vec<Step>, Pose2) {
        let r = &self.roles[m].rotations;
        let (first, second) = if phi >= 0.0 {
            (r[0][0], r[1][1])
        } else {
            (r[0][1], r[1][0])
        };
        let (mut s1, p1) = self.rotation_steps(pose, &first, phi.abs());
        let (s2, p2) = self.rotation_steps(&p1, &second, phi.abs());
        s1.extend(s2);
        // Remove the rounding of the two rotations: the net motion is a
        // translation by construction.
        let mut p2 = p2;
        p2.theta = pose.theta;
        (s1, p2)
    }
}

/// Grasp execution (§5.4): the robots go to `a + δ v/2`, `b − δ v/2`,
/// `c − δ v/2` (a cage of the polygon anywhere in the maximum ICS region
/// around the planned pose), then robot 0 moves by `−δ v` and the polygon
/// ends immobilized at the planned pose shifted by `−δ v/2`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraspExecution {
    /// Where the three robots are placed first.
    pub place: [Point2; 3],
    /// The push of robot 0.
    pub push: Step,
}

/// The grasp execution of an analysis at opening `delta` (δ* or less).
pub fn grasp_execution(a: &CageAnalysis, delta: Real) -> GraspExecution {
    let q = a.grasp.robots();
    let h = a.direction * (0.5 * delta);
    let place = [q[0] + h, q[1] - h, q[2] - h];
    let after = a.grasp.pose.translated(&(-h));
    GraspExecution {
        place,
        push: Step {
            robot: 0,
            motion: Motion::Line,
            from: place[0],
            to: q[0] - h,
            pose_after: Some(after),
            group: 0,
            step_size: None,
        },
    }
}
