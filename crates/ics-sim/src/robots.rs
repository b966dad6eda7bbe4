//! Three disc robots pushing a polygon on a plane in rapier2d (thesis
//! ch. 5): the robots are kinematic discs that follow the planned lines and
//! arcs one at a time, the polygon is a dynamic body (no gravity, viscous
//! damping for the low-friction support), obstacles are fixed.

use crate::convert::d2;
use crate::settings::EngineSettings;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Pose2, Real, Vector2};
use ics_robots::grasp::{rotate, rotate_about, GrownEdge};
use rapier2d_f64::prelude::*;
use serde::{Deserialize, Serialize};

/// How a robot moves (the plan's step motions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Path {
    /// A segment to a point.
    Line(Point2),
    /// `from` turned about `center` by `angle`.
    Arc {
        /// Centre.
        center: Point2,
        /// Signed angle (radians).
        angle: Real,
    },
}

/// Where the polygon is relative to the cage of its three robots, from
/// the geometry alone (§5.2.3–5.2.4, not the planner's closed forms).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct CageReading {
    /// `min_i (g_i − N_i·(q_i − t))`: ≥ 0 when every robot is on the free
    /// side of its grown edge's line, i.e. the polygon's translation is in
    /// the triangle T(θ).
    pub clearance: Real,
    /// The smallest margin of the contact parameters at the vertices of
    /// T(θ) within their edges: ≥ 0 when the three segments enclose T(θ)
    /// (the enclosure condition of Fig. 6.1 at the polygon's orientation).
    pub enclosure: Real,
}

impl CageReading {
    /// The smaller of the two: ≥ 0 inside the caged region.
    pub fn margin(&self) -> Real {
        self.clearance.min(self.enclosure)
    }
}

/// The cage reading of the polygon at `pose` with robots at `q` on the
/// grown edges `lines` (robot i on `lines[i]`).
pub fn read_cage(lines: &[GrownEdge; 3], q: &[Point2; 3], pose: &Pose2) -> CageReading {
    let n = lines.map(|l| rotate(&l.normal, pose.theta));
    let clearance = (0..3)
        .map(|i| lines[i].offset - n[i].dot(&(q[i] - Point2::from(pose.translation))))
        .fold(Real::INFINITY, Real::min);
    CageReading {
        clearance,
        enclosure: enclosure_margin(lines, q, pose.theta),
    }
}

/// The vertex of T(θ) where robots i and j both touch their edge lines.
fn vertex(
    lines: &[GrownEdge; 3],
    q: &[Point2; 3],
    theta: Real,
    i: usize,
    j: usize,
) -> Option<Point2> {
    // N·(q − t) = g  ⇔  N·t = N·q − g.
    let (ni, nj) = (
        rotate(&lines[i].normal, theta),
        rotate(&lines[j].normal, theta),
    );
    let (bi, bj) = (
        ni.dot(&q[i].coords) - lines[i].offset,
        nj.dot(&q[j].coords) - lines[j].offset,
    );
    let det = ni.perp(&nj);
    if det.abs() < 1e-14 {
        return None;
    }
    Some(Point2::new(
        (bi * nj.y - bj * ni.y) / det,
        (ni.x * bj - nj.x * bi) / det,
    ))
}

/// The enclosure margin at orientation θ (negative when a vertex of T(θ)
/// puts a robot beyond an end of its edge).
pub fn enclosure_margin(lines: &[GrownEdge; 3], q: &[Point2; 3], theta: Real) -> Real {
    let mut m = Real::INFINITY;
    for (i, j) in [(0, 1), (1, 2), (0, 2)] {
        let Some(t) = vertex(lines, q, theta, i, j) else {
            return Real::NEG_INFINITY;
        };
        for k in [i, j] {
            let local = rotate(&(q[k] - t), -theta);
            let eta = lines[k].direction.dot(&local);
            m = m.min(eta - lines[k].eta_min).min(lines[k].eta_max - eta);
        }
    }
    m
}

/// The non-empty triangle T(θ) (its three vertices), or `None`.
pub fn cage_slice(lines: &[GrownEdge; 3], q: &[Point2; 3], theta: Real) -> Option<[Point2; 3]> {
    let v = [
        vertex(lines, q, theta, 0, 1)?,
        vertex(lines, q, theta, 1, 2)?,
        vertex(lines, q, theta, 0, 2)?,
    ];
    // Non-empty when each vertex is on the free side of the third line.
    let ok = [(0, 2), (1, 0), (2, 1)].iter().all(|&(k, third)| {
        let n = rotate(&lines[third].normal, theta);
        lines[third].offset - n.dot(&(q[third].coords - v[k].coords)) >= -1e-12
    });
    ok.then_some(v)
}

/// The rapier world of one robots run.
pub struct RobotsWorld {
    settings: EngineSettings,
    scale: Real,
    world: PhysicsWorld,
    body: RigidBodyHandle,
    robots: [RigidBodyHandle; 3],
    /// Current robot centres.
    pub q: [Point2; 3],
    /// Simulated time.
    pub time: Real,
    /// Engine steps.
    pub steps: usize,
    near: Real,
}

impl RobotsWorld {
    /// A world with `polygon` at `pose`, robots of `radius` at `q`, fixed
    /// `obstacles`, and robot–polygon Coulomb friction `friction`.
    pub fn new(
        polygon: &ConvexPolygon,
        radius: Real,
        settings: EngineSettings,
        friction: Real,
        pose: &Pose2,
        q: [Point2; 3],
        obstacles: &[ConvexPolygon],
    ) -> Self {
        let scale = polygon.diameter() + 2.0 * radius;
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        let ip = &mut world.integration_parameters;
        ip.dt = settings.dt;
        ip.length_unit = scale;
        ip.num_solver_iterations = settings.solver_iterations;
        ip.normalized_allowed_linear_error = settings.allowed_linear_error;
        ip.normalized_prediction_distance = settings.prediction_distance;
        ip.contact_recycling = false;
        ip.contact_softness.natural_frequency = settings.contact_frequency;
        ip.static_contact_softness.natural_frequency = 2.0 * settings.contact_frequency;
        ip.contact_softness.damping_ratio = settings.contact_damping;
        ip.static_contact_softness.damping_ratio = settings.contact_damping;
        let pts: Vec<Vector> = polygon.vertices().iter().map(d2::p).collect();
        let (body, _) = world.insert(
            RigidBodyBuilder::dynamic()
                .pose(d2::pose(pose))
                .linear_damping(settings.damping)
                .angular_damping(settings.damping)
                .can_sleep(false),
            ColliderBuilder::convex_polyline(pts)
                .expect("a convex polygon")
                .density(1.0)
                .friction(friction)
                .friction_combine_rule(CoefficientCombineRule::Min)
                .restitution(0.0),
        );
        let robots = q.map(|c| {
            world
                .insert(
                    RigidBodyBuilder::kinematic_position_based().translation(d2::p(&c)),
                    ColliderBuilder::ball(radius.max(1e-3 * scale))
                        .friction(friction)
                        .friction_combine_rule(CoefficientCombineRule::Min)
                        .restitution(0.0),
                )
                .0
        });
        for o in obstacles {
            let pts: Vec<Vector> = o.vertices().iter().map(d2::p).collect();
            if let Some(c) = ColliderBuilder::convex_polyline(pts) {
                world.insert(RigidBodyBuilder::fixed(), c.friction(0.0));
            }
        }
        RobotsWorld {
            settings,
            scale,
            world,
            body,
            robots,
            q,
            time: 0.0,
            steps: 0,
            near: pose.theta,
        }
    }

    /// The polygon's pose (θ unwrapped continuously).
    pub fn pose(&mut self) -> Pose2 {
        let p = d2::back(self.world.bodies[self.body].position(), self.near);
        self.near = p.theta;
        p
    }

    /// The size L used for speeds and tolerances (polygon diameter plus a
    /// robot diameter).
    pub fn scale(&self) -> Real {
        self.scale
    }

    fn place(&mut self, i: usize, c: Point2) {
        self.q[i] = c;
        self.world.bodies[self.robots[i]].set_next_kinematic_translation(d2::p(&c));
    }

    fn advance(&mut self) {
        self.world.step();
        self.time += self.settings.dt;
        self.steps += 1;
    }

    fn step_robot(&mut self, i: usize, c: Point2) {
        self.place(i, c);
        self.advance();
    }

    /// Move the three robots together along straight lines to `to` (a
    /// group of simultaneous motions, thesis §6.3), quasi-statically: the
    /// robot with the longest way moves at the set speed, the others in
    /// proportion, so that all arrive together; `observe` is called after
    /// every step.
    pub fn drive_all(&mut self, to: [Point2; 3], observe: &mut dyn FnMut(&mut Self)) {
        let from = self.q;
        let len = (0..3)
            .map(|i| (to[i] - from[i]).norm())
            .fold(0.0, Real::max);
        let v = self.settings.speed * self.scale * self.settings.dt;
        let n = (len / v).ceil().max(1.0) as usize;
        for k in 1..=n {
            let u = k as Real / n as Real;
            for i in 0..3 {
                self.place(i, from[i] + (to[i] - from[i]) * u);
            }
            self.advance();
            observe(self);
        }
    }

    /// Move robot `i` along `path` from where it is, quasi-statically;
    /// `observe` is called after every step.
    pub fn drive(&mut self, i: usize, path: Path, observe: &mut dyn FnMut(&mut Self)) {
        let from = self.q[i];
        let len = match path {
            Path::Line(to) => (to - from).norm(),
            Path::Arc { center, angle } => angle.abs() * (from - center).norm(),
        };
        let v = self.settings.speed * self.scale * self.settings.dt;
        let n = (len / v).ceil().max(1.0) as usize;
        for k in 1..=n {
            let u = k as Real / n as Real;
            let c = match path {
                Path::Line(to) => from + (to - from) * u,
                Path::Arc { center, angle } => rotate_about(&from, &center, angle * u),
            };
            self.step_robot(i, c);
            observe(self);
        }
    }

    /// Hold still for the settle time.
    pub fn settle(&mut self, observe: &mut dyn FnMut(&mut Self)) {
        let n = (self.settings.settle / self.settings.dt).ceil() as usize;
        for _ in 0..n {
            let c = self.q[0];
            self.step_robot(0, c);
            observe(self);
        }
    }

    /// Deepest robot disc inside the polygon (geometry, part units).
    pub fn penetration(&mut self, polygon: &ConvexPolygon, radius: Real) -> Real {
        let pose = self.pose();
        self.q
            .iter()
            .map(|c| radius - polygon.signed_distance(&pose.inverse_apply(c)))
            .fold(0.0, Real::max)
    }
}

/// Unit vector of a segment (zero when degenerate).
pub fn unit(a: &Point2, b: &Point2) -> Vector2 {
    let d = b - a;
    let n = d.norm();
    if n > 0.0 {
        d / n
    } else {
        Vector2::zeros()
    }
}
