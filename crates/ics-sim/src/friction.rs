//! Push grasps with Coulomb friction between the robots and the polygon
//! (thesis ch. 7): robots 1 and 2 stay put, robot 0 is pushed along its
//! line by a bounded force and stops when it cannot go further. A run
//! *jams* when robot 0 stalls with the polygon away from the immobilizing
//! pose (case (c) of §7.1).
//!
//! The predicted jamming range ([`JamRange`]) is the friction library's
//! `ics_friction::jamming_range` (closed form for point robots, the
//! quartic of §7.3.2 for discs; [`predicted_range`]). Beside it,
//! [`lp_jamming_range`] computes the same range by brute force: on the
//! three-contact curve of the push (robot 0 on its line, the polygon
//! touching all three robots), an LP tells at each orientation whether
//! forces inside the three friction cones can balance (§7.3, no friction
//! with the plane); the range is the interval of such orientations around
//! θ₀, refined by bisection at its ends.

use crate::convert::d2;
use crate::robots::read_cage;
use crate::settings::EngineSettings;
use ics_core::geometry::ConvexPolygon;
use ics_core::lp::{Cmp, LinearProgram};
use ics_core::math::{wrap_angle, Point2, Pose2, Real, Vector2};
use ics_robots::grasp::{rotate, Grasp};
use rapier2d_f64::prelude::*;
use serde::{Deserialize, Serialize};

/// A predicted range of jamming orientations `[lo, hi]` (absolute, around
/// the immobilizing orientation), with where it came from.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct JamRange {
    /// Lowest orientation at which the push may jam.
    pub lo: Real,
    /// Highest.
    pub hi: Real,
    /// Who predicted it (e.g. `"lp scan (ics-sim)"`).
    pub source: String,
}

impl JamRange {
    /// Whether θ (any representative) is inside.
    pub fn contains(&self, theta: Real) -> bool {
        let c = 0.5 * (self.lo + self.hi);
        let t = c + wrap_angle(theta - c);
        t >= self.lo && t <= self.hi
    }
}

/// The push of §7: robot 0 of `grasp` moves along `-direction` (from
/// `grasp.robots()[0] + δ direction` to the immobilizing position), robots
/// 1 and 2 are fixed.
#[derive(Clone, Debug)]
pub struct PushSetup {
    /// The grasp (its pose is the planned immobilized pose).
    pub grasp: Grasp,
    /// Robot 0's opening direction (unit, world).
    pub direction: Vector2,
    /// Opening at the start of the push.
    pub delta: Real,
}

/// The three-contact configuration at orientation θ: the polygon's
/// translation touching robots 1 and 2, and robot 0's position on its line
/// where it touches too (`None` when the lines are parallel or robot 0
/// cannot reach).
pub fn contact_configuration(s: &PushSetup, theta: Real) -> Option<(Vector2, Point2)> {
    let g = &s.grasp;
    let q = g.robots();
    let n = g.lines.map(|l| rotate(&l.normal, theta));
    // N_i·t = N_i·q_i − g_i for i = 1, 2.
    let b1 = n[1].dot(&q[1].coords) - g.lines[1].offset;
    let b2 = n[2].dot(&q[2].coords) - g.lines[2].offset;
    let det = n[1].perp(&n[2]);
    if det.abs() < 1e-14 {
        return None;
    }
    let t = Vector2::new(
        (b1 * n[2].y - b2 * n[1].y) / det,
        (n[1].x * b2 - n[2].x * b1) / det,
    );
    // N_0·(q0 + δ v − t) = g_0.
    let nv = n[0].dot(&s.direction);
    if nv.abs() < 1e-14 {
        return None;
    }
    let d = (g.lines[0].offset - n[0].dot(&(q[0].coords - t))) / nv;
    Some((t, q[0] + s.direction * d))
}

/// Whether forces inside the friction cones (half-angle `atan μ`) at the
/// three contacts can balance at orientation θ (§7.3, Fig. 7.3): an LP in
/// the six edge-of-cone magnitudes, with unit total.
pub fn equilibrium_possible(s: &PushSetup, mu: Real, theta: Real) -> bool {
    let Some((t, r0)) = contact_configuration(s, theta) else {
        return false;
    };
    let g = &s.grasp;
    let mut q = g.robots();
    q[0] = r0;
    let r = g.robot_radius;
    let a = mu.atan();
    let mut lp = LinearProgram::new(6);
    let mut fx = [0.0; 6];
    let mut fy = [0.0; 6];
    let mut mz = [0.0; 6];
    for i in 0..3 {
        let n = rotate(&g.lines[i].normal, theta);
        let c = q[i] + n * r; // the contact point on the polygon
        let arm = c.coords - t;
        for (k, side) in [a, -a].into_iter().enumerate() {
            let u = rotate(&n, side);
            let j = 2 * i + k;
            fx[j] = u.x;
            fy[j] = u.y;
            mz[j] = arm.perp(&u);
            lp.set_bounds(j, 0.0, Real::INFINITY);
        }
    }
    let scale = g.polygon.diameter() + r;
    lp.add_dense(&fx, Cmp::Eq, 0.0);
    lp.add_dense(&fy, Cmp::Eq, 0.0);
    lp.add_dense(
        &mz.iter().map(|m| m / scale).collect::<Vec<_>>(),
        Cmp::Eq,
        0.0,
    );
    lp.add_dense(&[1.0; 6], Cmp::Eq, 1.0);
    lp.is_feasible()
}

/// The brute-force jamming range: the interval around θ₀ of orientations
/// where [`equilibrium_possible`] holds, scanned over `θ₀ ± span` with
/// `samples` points and refined by bisection. `None` when even θ₀ has no
/// equilibrium (numerically).
pub fn lp_jamming_range(s: &PushSetup, mu: Real, span: Real, samples: usize) -> Option<JamRange> {
    let th0 = s.grasp.pose.theta;
    if !equilibrium_possible(s, mu, th0) {
        return None;
    }
    let h = span / samples as Real;
    let edge = |sign: Real| -> Real {
        let mut inside = th0;
        for k in 1..=samples {
            let t = th0 + sign * h * k as Real;
            if !equilibrium_possible(s, mu, t) {
                // Bisect between `inside` and t.
                let (mut a, mut b) = (inside, t);
                for _ in 0..40 {
                    let m = 0.5 * (a + b);
                    if equilibrium_possible(s, mu, m) {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                return a;
            }
            inside = t;
        }
        inside
    };
    Some(JamRange {
        lo: edge(-1.0),
        hi: edge(1.0),
        source: "lp scan (ics-sim)".into(),
    })
}

/// The jamming range of the push `s` with robot–polygon friction `mu`
/// predicted by the friction library (thesis §7.3, no friction against
/// the plane): the library works in the polygon frame with the polygon
/// immobilized at the identity, so the push direction is taken into that
/// frame and the range placed back around the grasp's orientation. Also
/// returns the library's full answer.
pub fn predicted_range(
    s: &PushSetup,
    mu: Real,
) -> Result<(JamRange, ics_friction::JammingRange), ics_friction::FrictionError> {
    let g = &s.grasp;
    let push = rotate(&-s.direction, -g.pose.theta);
    let mut setting =
        ics_friction::JammingSetting::new(&g.polygon, g.edges, g.robot_radius, mu.atan())?
            .with_direction(push.y.atan2(push.x));
    setting.robots = g.contacts;
    let r = ics_friction::jamming_range(&setting)?;
    let th0 = g.pose.theta;
    Ok((
        JamRange {
            lo: th0 + r.theta_cw,
            hi: th0 + r.theta_ccw,
            source: format!(
                "ics_friction::jamming_range ({})",
                match r.method {
                    ics_friction::Method::ClosedForm => "closed form, point robots",
                    ics_friction::Method::Quartic => "quartic of §7.3.2, disc robots",
                    ics_friction::Method::Lp => "LP and bisection",
                }
            ),
        },
        r,
    ))
}

/// How a push ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum PushOutcome {
    /// The polygon ended at the immobilizing pose.
    Immobilized,
    /// Robot 0 stalled with the polygon elsewhere (case (c) of §7.1).
    Jammed,
    /// Neither within the time limit.
    Unfinished,
}

/// One push.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct PushRun {
    /// The polygon's start pose.
    pub start: Pose2,
    /// Its orientation when it first touched all three robots (`None` if
    /// it never did).
    pub three_contact_theta: Option<Real>,
    /// The final pose.
    pub final_pose: Pose2,
    /// Translation error / L against the immobilizing pose.
    pub position_error: Real,
    /// |Δθ|.
    pub rotation_error: Real,
    /// The outcome.
    pub outcome: PushOutcome,
    /// The lowest cage margin met (fraction of L).
    pub min_cage_margin: Real,
    /// Simulated seconds.
    pub sim_seconds: Real,
}

/// Push from `start` with robot–polygon friction `mu`. Robot 0 is a
/// dynamic disc held on its line by a prismatic joint and driven by a
/// force that tracks the quasi-static speed, capped at `max_force` (in
/// units of the polygon's mass × L/s²).
pub fn push(
    s: &PushSetup,
    settings: &EngineSettings,
    mu: Real,
    start: &Pose2,
    acc: &crate::closing::Acceptance,
) -> PushRun {
    let g = &s.grasp;
    let poly: &ConvexPolygon = &g.polygon;
    let r = g.robot_radius;
    let scale = poly.diameter() + 2.0 * r;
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
    let pts: Vec<Vector> = poly.vertices().iter().map(d2::p).collect();
    let (body, _) = world.insert(
        RigidBodyBuilder::dynamic()
            .pose(d2::pose(start))
            .linear_damping(settings.damping)
            .angular_damping(settings.damping)
            .can_sleep(false),
        ColliderBuilder::convex_polyline(pts)
            .expect("a convex polygon")
            .density(1.0)
            .friction(mu)
            .friction_combine_rule(CoefficientCombineRule::Min)
            .restitution(0.0),
    );
    let mass = world.bodies[body].mass();
    let q = g.robots();
    let ball = |world: &mut PhysicsWorld, b: RigidBodyBuilder| {
        world
            .insert(
                b,
                ColliderBuilder::ball(r.max(1e-3 * scale))
                    .density(1.0)
                    .friction(mu)
                    .friction_combine_rule(CoefficientCombineRule::Min)
                    .restitution(0.0),
            )
            .0
    };
    for c in &q[1..] {
        ball(&mut world, RigidBodyBuilder::fixed().translation(d2::p(c)));
    }
    let p0 = q[0] + s.direction * s.delta;
    let pusher = ball(
        &mut world,
        RigidBodyBuilder::dynamic()
            .translation(d2::p(&p0))
            .lock_rotations()
            .can_sleep(false),
    );
    let anchor = world.insert_body(RigidBodyBuilder::fixed().translation(d2::p(&p0)));
    let axis = -s.direction;
    let joint = PrismaticJointBuilder::new(d2::v(&axis)).build();
    world.impulse_joints.insert(anchor, pusher, joint, true);
    let m0 = world.bodies[pusher].mass();
    let v_target = settings.speed * scale;
    // Enough to move the damped polygon at full speed ten times over.
    let f_max = 10.0 * settings.damping * mass * v_target;
    let dt = settings.dt;
    let limit = ((s.delta + 0.5 * scale) / v_target * 3.0 / dt) as usize + 1;
    let stall_steps = (0.3 / dt) as usize;
    let mut stalled = 0usize;
    let mut near = start.theta;
    let mut three: Option<Real> = None;
    let mut min_cage = Real::INFINITY;
    let lines = g.lines;
    let mut steps = 0usize;
    let mut outcome = PushOutcome::Unfinished;
    while steps < limit {
        let b = &mut world.bodies[pusher];
        let v_along = Vector2::new(b.linvel().x, b.linvel().y).dot(&axis);
        let f = (m0 / dt * 0.5 * (v_target - v_along)).clamp(0.0, f_max);
        b.reset_forces(true);
        b.add_force(d2::v(&(axis * f)), true);
        world.step();
        steps += 1;
        let pose = d2::back(world.bodies[body].position(), near);
        near = pose.theta;
        let pt = world.bodies[pusher].translation();
        let mut rq = q;
        rq[0] = Point2::new(pt.x, pt.y);
        min_cage = min_cage.min(read_cage(&lines, &rq, &pose).margin() / scale);
        if three.is_none() {
            let touching = rq
                .iter()
                .all(|c| r - poly.signed_distance(&pose.inverse_apply(c)) > -1e-4 * scale);
            if touching {
                three = Some(pose.theta);
            }
        }
        let speed = world.bodies[pusher].linvel().length();
        if speed < 0.01 * v_target && steps * 4 > stall_steps {
            stalled += 1;
        } else {
            stalled = 0;
        }
        if stalled >= stall_steps {
            outcome = PushOutcome::Jammed;
            break;
        }
    }
    let final_pose = d2::back(world.bodies[body].position(), near);
    let position_error = (final_pose.translation - g.pose.translation).norm() / scale;
    let rotation_error = wrap_angle(final_pose.theta - g.pose.theta).abs();
    if position_error <= acc.position && rotation_error <= acc.rotation {
        outcome = PushOutcome::Immobilized;
    }
    PushRun {
        start: *start,
        three_contact_theta: three,
        final_pose,
        position_error,
        rotation_error,
        outcome,
        min_cage_margin: min_cage,
        sim_seconds: steps as Real * dt,
    }
}
