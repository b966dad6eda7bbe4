//! The pin-array gripper in rapier3d (thesis §4.3–4.4): a fixed bottom
//! plate, three kinematic pin tips (spheres; the rods and the top plate are
//! not modelled, as in the planner) that follow the jaw separation δ(t), and
//! the part, a dynamic convex polyhedron held on the plate by gravity.

use crate::convert::{d3, rotation_angle_between};
use crate::settings::EngineSettings;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Matrix3, Point3, Pose3, Real, Vector2, Vector3};
use ics_gripper::{BottomFrame, GraspIcs, GripperParams};
use rapier3d_f64::prelude::*;
use serde::{Deserialize, Serialize};

/// One gripper configuration as the physics sees it (a grasp, or a node of
/// an in-hand plan): the prototype's ICS (pin 1 at the origin) shifted on
/// the plate by `shift` and raised by `lift` height steps.
#[derive(Clone, Debug)]
pub struct PinSetting {
    /// The bottom face.
    pub bottom_face: usize,
    /// Pin tip offsets `[column, row, height]` of the prototype.
    pub pins: [[i64; 3]; 3],
    /// The prototype's maximum ICS region.
    pub ics: GraspIcs,
    /// Plate shift of the prototype (world units).
    pub shift: Vector2,
    /// Height shift (in height steps).
    pub lift: i64,
    /// The planned immobilized pose (part → gripper frame); for a cage,
    /// the centre of the squeezed region.
    pub planned: Pose3,
    /// Absolute tip offsets (lengths: the tip of pin `i` is at `δ −
    /// offsets[i]`) of continuous heights (ICSU plans, §4.5); `None` for
    /// the discrete heights `(pins[i][2] + lift) · height_step`. With
    /// offsets, `ics` is computed from them directly and `lift` is 0.
    pub offsets: Option<[Real; 3]>,
    /// A caged step (issue 14): the jaws stop at this opening, where the
    /// part is caged, not immobilized (no pose to reach).
    pub caged_at: Option<Real>,
    /// Model the pins' shafts (capsules up from the tips), which the exact
    /// regions rely on; the thesis's regions need only the tips.
    pub shafts: bool,
}

impl PinSetting {
    /// δ₀ of this setting.
    pub fn delta0(&self, p: &GripperParams) -> Real {
        self.ics.delta0 + self.lift as Real * p.height_step
    }
    /// δ* of this setting.
    pub fn delta_star(&self, p: &GripperParams) -> Real {
        self.ics.delta_star + self.lift as Real * p.height_step
    }
    /// The pin tip centres at jaw separation δ.
    pub fn tips(&self, p: &GripperParams, delta: Real) -> [Point3; 3] {
        [0, 1, 2].map(|i| {
            let q = self.pins[i];
            let off = match self.offsets {
                Some(o) => o[i],
                None => (q[2] + self.lift) as Real * p.height_step,
            };
            Point3::new(
                q[0] as Real * p.pitch + self.shift.x,
                q[1] as Real * p.pitch + self.shift.y,
                delta - off,
            )
        })
    }
    /// Where the closing onto this setting stops: δ₀ less the squeeze for
    /// an immobilizing setting, the cage's opening for a caged one.
    pub fn close_target(&self, p: &GripperParams, squeeze: Real) -> Real {
        match self.caged_at {
            Some(d) => d,
            None => self.delta0(p) - squeeze,
        }
    }
    /// `min_i C_i(x, y, θ, δ) / √(1 + d_i²)` (eq. 4.3) for a world
    /// configuration: the smallest distance of a pin tip centre from its
    /// grown face plane (`C_i` measures it horizontally, `d_i l_i` times
    /// larger), ≥ 0 inside V(δ), the free region of the three face planes.
    pub fn clearance(&self, c: &PlanarConfig, p: &GripperParams, delta: Real) -> Real {
        let d = delta - self.lift as Real * p.height_step;
        self.ics
            .lines
            .iter()
            .map(|l| {
                l.eval(c.x - self.shift.x, c.y - self.shift.y, c.theta, d)
                    / (1.0 + l.d * l.d).sqrt()
            })
            .fold(Real::INFINITY, Real::min)
    }
}

/// The planar reading `(x, y, θ)` of a part pose on its bottom face
/// (§4.3.1: the object frame of the bottom face at `(x, y)`, turned by θ),
/// with how far it is from lying flat.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PlanarConfig {
    /// x of the object frame's origin.
    pub x: Real,
    /// y.
    pub y: Real,
    /// θ: the rotation about z.
    pub theta: Real,
    /// Angle between the bottom face's inward normal and +z (radians).
    pub tilt: Real,
    /// Height of the object frame's origin above the plate.
    pub z: Real,
}

/// Reads poses in the frame of one bottom face.
#[derive(Clone, Debug)]
pub struct FaceReader {
    frame: BottomFrame,
}

/// Whether `part` rests stably on `face` under gravity alone: the
/// centroid projects strictly inside the face (the planner does not check
/// this; the thesis's closing assumes the part stays on its bottom face).
pub fn rests_on(part: &ConvexPolyhedron, face: usize) -> bool {
    let f = BottomFrame::new(part, face);
    let o = ics_core::math::Point2::origin();
    f.halfplanes.iter().all(|h| h.signed_distance(&o) > 0.0)
}

impl FaceReader {
    /// The reader of `face` of `part`.
    pub fn new(part: &ConvexPolyhedron, face: usize) -> Self {
        FaceReader {
            frame: BottomFrame::new(part, face),
        }
    }
    /// The pose of configuration `(x, y, θ)` (flat on the plate).
    pub fn pose(&self, x: Real, y: Real, theta: Real) -> Pose3 {
        let rz = Matrix3::new(
            theta.cos(),
            -theta.sin(),
            0.0,
            theta.sin(),
            theta.cos(),
            0.0,
            0.0,
            0.0,
            1.0,
        );
        let r = rz * self.frame.rotation;
        let t = Vector3::new(x, y, 0.0) - r * self.frame.origin.coords;
        Pose3::new(r, t)
    }
    /// The planar reading of a pose, θ unwrapped next to `near`.
    pub fn read(&self, pose: &Pose3, near: Real) -> PlanarConfig {
        // R = Rz(θ) F when flat: R Fᵀ is the rotation about z.
        let m = pose.rotation * self.frame.rotation.transpose();
        let th = m[(1, 0)].atan2(m[(0, 0)]);
        let theta = near + ics_core::math::wrap_angle(th - near);
        let n = pose.rotation * self.frame.rotation.row(2).transpose();
        let o = pose.apply(&self.frame.origin);
        PlanarConfig {
            x: o.x,
            y: o.y,
            theta,
            tilt: n.z.clamp(-1.0, 1.0).acos(),
            z: o.z,
        }
    }
}

/// The rapier world of one gripper run.
pub struct GripperWorld<'a> {
    part: &'a ConvexPolyhedron,
    params: &'a GripperParams,
    settings: EngineSettings,
    scale: Real,
    world: PhysicsWorld,
    body: RigidBodyHandle,
    pins: [RigidBodyHandle; 3],
    /// Simulated time (s).
    pub time: Real,
    /// Steps taken.
    pub steps: usize,
}

/// Deepest interpenetrations measured from the geometry (not from the
/// engine's contact data), in part units.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Penetration {
    /// Deepest pin tip inside the part.
    pub pins: Real,
    /// Deepest part vertex below the plate.
    pub plate: Real,
}

impl<'a> GripperWorld<'a> {
    /// A world with the part at `pose` and the pins of `setting` at jaw
    /// separation `delta`; `friction` is the pin–part Coulomb coefficient
    /// (the plate is always frictionless).
    pub fn new(
        part: &'a ConvexPolyhedron,
        params: &'a GripperParams,
        settings: EngineSettings,
        friction: Real,
        pose: &Pose3,
        setting: &PinSetting,
        delta: Real,
    ) -> Self {
        let scale = part.diameter();
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::new(0.0, 0.0, -settings.gravity * scale);
        let ip = &mut world.integration_parameters;
        ip.dt = settings.dt;
        ip.length_unit = scale;
        ip.num_solver_iterations = settings.solver_iterations;
        ip.normalized_allowed_linear_error = settings.allowed_linear_error;
        ip.normalized_prediction_distance = settings.prediction_distance;
        ip.contact_recycling = false;
        ip.friction_model = FrictionModel::Coulomb;
        ip.contact_softness.natural_frequency = settings.contact_frequency;
        ip.static_contact_softness.natural_frequency = 2.0 * settings.contact_frequency;
        ip.contact_softness.damping_ratio = settings.contact_damping;
        ip.static_contact_softness.damping_ratio = settings.contact_damping;
        // The plate: a fixed slab whose top is z = 0.
        let h = 20.0 * scale + params.grid as Real * params.pitch;
        world.insert(
            RigidBodyBuilder::fixed().translation(Vector::new(0.0, 0.0, -scale)),
            ColliderBuilder::cuboid(h, h, scale)
                .friction(0.0)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0),
        );
        let pts: Vec<Vector> = part.vertices().iter().map(d3::p).collect();
        let collider = ColliderBuilder::convex_hull(&pts)
            .expect("a valid convex polyhedron has a hull")
            .density(1.0)
            .friction(friction)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0);
        let (body, _) = world.insert(
            RigidBodyBuilder::dynamic()
                .pose(d3::pose(pose))
                .linear_damping(settings.damping)
                .angular_damping(settings.damping)
                .can_sleep(false),
            collider,
        );
        let tips = setting.tips(params, delta);
        let radius = params.pin_radius.max(1e-3 * scale);
        let pins = tips.map(|t| {
            // A tip sphere, or a capsule from the tip up past the part's
            // top (the shaft) when the regions rely on the shafts.
            let c = if setting.shafts {
                ColliderBuilder::capsule_z(scale, radius).translation(Vector::new(0.0, 0.0, scale))
            } else {
                ColliderBuilder::ball(radius)
            };
            world
                .insert(
                    RigidBodyBuilder::kinematic_position_based().translation(d3::p(&t)),
                    c.friction(friction)
                        .friction_combine_rule(CoefficientCombineRule::Min)
                        .restitution(0.0),
                )
                .0
        });
        GripperWorld {
            part,
            params,
            settings,
            scale,
            world,
            body,
            pins,
            time: 0.0,
            steps: 0,
        }
    }

    /// The part's pose.
    pub fn pose(&self) -> Pose3 {
        d3::back(self.world.bodies[self.body].position())
    }

    /// Move the pins of `setting` to jaw separation `delta` at once (no
    /// contact may be made: used when the pins are changed with the jaws
    /// open).
    pub fn teleport_pins(&mut self, setting: &PinSetting, delta: Real) {
        for (h, t) in self.pins.iter().zip(setting.tips(self.params, delta)) {
            let b = &mut self.world.bodies[*h];
            b.set_position(Pose::from_translation(d3::p(&t)), true);
        }
    }

    fn step_pins(&mut self, tips: &[Point3; 3]) {
        for (h, t) in self.pins.iter().zip(tips) {
            self.world.bodies[*h].set_next_kinematic_translation(d3::p(t));
        }
        self.world.step();
        self.time += self.settings.dt;
        self.steps += 1;
    }

    /// The part's speed: that of its fastest point, bounded by
    /// `|v| + |ω| L`.
    pub fn part_speed(&self) -> Real {
        let b = &self.world.bodies[self.body];
        b.linvel().length() + b.angvel().length() * self.scale
    }

    /// Drive the jaws of `setting` from `from` to `to` quasi-statically:
    /// the jaws move at `jaw_speed · L` per second, slowed down in proportion
    /// whenever the part moves faster than that (a narrow ICS region turns
    /// a small change of δ into a large motion of the part);
    /// `observe(world, δ)` is called after every step.
    pub fn drive(
        &mut self,
        setting: &PinSetting,
        from: Real,
        to: Real,
        observe: &mut dyn FnMut(&Self, Real),
    ) {
        let limit = self.settings.jaw_speed * self.scale;
        let v = limit * self.settings.dt;
        let total = (to - from).abs();
        let dir = (to - from).signum();
        let mut done = 0.0;
        while done < total {
            let slow = (limit / self.part_speed().max(1e-300)).clamp(0.01, 1.0);
            done = (done + v * slow).min(total);
            let d = from + dir * done;
            let tips = setting.tips(self.params, d);
            self.step_pins(&tips);
            observe(self, d);
        }
    }

    /// Hold the jaws of `setting` at `delta` for the settle time.
    pub fn settle(
        &mut self,
        setting: &PinSetting,
        delta: Real,
        observe: &mut dyn FnMut(&Self, Real),
    ) {
        let n = (self.settings.settle / self.settings.dt).ceil() as usize;
        let tips = setting.tips(self.params, delta);
        for _ in 0..n {
            self.step_pins(&tips);
            observe(self, delta);
        }
    }

    /// Geometric interpenetrations now (pins of `setting` at `delta`).
    pub fn penetration(&self, setting: &PinSetting, delta: Real) -> Penetration {
        let pose = self.pose();
        let placed = self.part.transformed(&pose.rotation, &pose.translation);
        let pins = setting
            .tips(self.params, delta)
            .iter()
            .map(|t| self.params.pin_radius - placed.signed_distance(t))
            .fold(0.0, Real::max);
        let plate = placed.vertices().iter().map(|v| -v.z).fold(0.0, Real::max);
        Penetration { pins, plate }
    }

    /// The part's size L (its diameter).
    pub fn scale(&self) -> Real {
        self.scale
    }
}

/// Position and orientation errors of `pose` against `planned`: the
/// displacement of the centroid divided by the part's size, and the angle
/// of the relative rotation.
pub fn pose_error(part: &ConvexPolyhedron, pose: &Pose3, planned: &Pose3) -> (Real, Real) {
    let c = part.centroid();
    let d = (pose.apply(&c) - planned.apply(&c)).norm() / part.diameter();
    (d, rotation_angle_between(&pose.rotation, &planned.rotation))
}
