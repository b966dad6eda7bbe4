//! The push grasp whose jamming is analysed (thesis §7.3): a polygon, the
//! three edges, the immobilizing robot centres, the push direction, the
//! friction cone and, optionally, friction against the supporting plane.

use crate::error::{FrictionError, Parameter};
use ics_core::geometry::ConvexPolygon;
use ics_core::math::Pose2;
use ics_core::math::{cross2, Point2, Real, Vector2};
use ics_robots::grasp::{equilibrium_weights, GrownEdge};
use ics_robots::{immobilizing_grasp, Grasp};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// Default number of sides of the n-gon that replaces the support's
/// friction disc S_W (§7.3.3); the n-gon error is `1 − cos(π/n)` of W.
pub const DEFAULT_POLYGON_SIDES: usize = 32;

/// Default bisection tolerance on the LP bounds (radians).
pub const DEFAULT_TOLERANCE: Real = 1e-6;

/// Friction between the polygon and its supporting plane (thesis §7.3.3):
/// a force `f_f` with `|f_f| ≤ W` applied at the centre of pressure, while
/// the pushing robot's force has normal component `F`. Only `F/W` matters.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Support {
    /// `F / W` (positive).
    pub force_ratio: Real,
    /// The centre of the pressure distribution, in the polygon frame
    /// (default: the centroid, for a uniform pressure).
    pub pressure_centre: Point2,
    /// The disc S_W is replaced by the smallest enclosing regular n-gon with
    /// this many sides (at least 3).
    pub polygon_sides: usize,
}

/// A push grasp with Coulomb friction (thesis §7.3), everything in the
/// polygon frame. The polygon is immobilized at the identity pose (θ = 0):
/// robot i touches the grown edge `edges[i]` with its centre at `robots[i]`
/// and the three contact normals meet in one point. Robots 1 and 2 stay
/// fixed; robot 0 moves along the line through `robots[0]` with unit
/// direction `(cos direction, sin direction)` toward the polygon. (In the
/// same frame the thesis's line orientation α is `direction + π`; its
/// figures push the top edge, ours the bottom one, and the two scenes
/// differ by a rotation by π, so the figures' α equals our `direction`;
/// docs/theory.md.) The object orientation θ
/// is measured from the immobilized one, counter-clockwise positive.
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_friction::JammingSetting;
/// let s = JammingSetting::new(&equilateral_triangle(1.0), [0, 1, 2], 0.0, 20f64.to_radians()).unwrap();
/// // The ch. 5 grasp: robots at the edge midpoints, pushing along the inward normal of edge 0.
/// assert!((s.robots[0].y + 0.5 / 3f64.sqrt()).abs() < 1e-9 && s.robots[0].x.abs() < 1e-9);
/// assert!((s.direction - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct JammingSetting {
    /// The polygon (not grown), counter-clockwise, in its own frame.
    pub polygon: ConvexPolygon,
    /// The three edges; robot 0 pushes `edges[0]`.
    pub edges: [usize; 3],
    /// Robot radius (0 for the point robots of §7.3, positive for §7.3.2).
    pub robot_radius: Real,
    /// The immobilizing robot centres (polygon frame); by default the ch. 5
    /// grasp's ([`immobilizing_grasp`]).
    pub robots: [Point2; 3],
    /// Push direction of robot 0 (radians, absolute in the polygon frame);
    /// by default the inward normal of `edges[0]` (the case of §7.3.1).
    pub direction: Real,
    /// Half-angle α_f of the friction cones at the robot contacts (radians,
    /// in [0, π/2)).
    pub friction_angle: Real,
    /// Friction against the supporting plane (`None`: W = 0).
    pub support: Option<Support>,
    /// Bisection tolerance of the LP bounds (radians).
    pub tolerance: Real,
}

impl JammingSetting {
    /// The ch. 5 grasp of `polygon` on `edges` with robots of radius
    /// `robot_radius`, pushed along the inward normal of `edges[0]`, with
    /// half friction-cone angle `friction_angle` (radians) and no support
    /// friction.
    pub fn new(
        polygon: &ConvexPolygon,
        edges: [usize; 3],
        robot_radius: Real,
        friction_angle: Real,
    ) -> Result<Self, FrictionError> {
        check_radius(robot_radius)?;
        check_friction_angle(friction_angle)?;
        let g = grasp(polygon, edges, robot_radius)?;
        let n = g.lines[0].normal;
        Ok(JammingSetting {
            polygon: polygon.clone(),
            edges,
            robot_radius,
            robots: g.contacts,
            direction: n.y.atan2(n.x),
            friction_angle,
            support: None,
            tolerance: DEFAULT_TOLERANCE,
        })
    }
    /// The same setting pushed along `direction` (radians, absolute).
    pub fn with_direction(mut self, direction: Real) -> Self {
        self.direction = direction;
        self
    }
    /// The same setting with support friction at ratio `F/W`, the centre of
    /// pressure at the centroid and the default n-gon.
    pub fn with_force_ratio(mut self, force_ratio: Real) -> Self {
        self.support = Some(Support {
            force_ratio,
            pressure_centre: self.polygon.centroid(),
            polygon_sides: DEFAULT_POLYGON_SIDES,
        });
        self
    }
    /// The same setting with explicit support friction.
    pub fn with_support(mut self, support: Option<Support>) -> Self {
        self.support = support;
        self
    }
    /// The same setting with robots of another radius, at the ch. 5 grasp
    /// for that radius (the grown edges move, so the robots do too).
    pub fn with_radius(mut self, robot_radius: Real) -> Result<Self, FrictionError> {
        check_radius(robot_radius)?;
        let g = grasp(&self.polygon, self.edges, robot_radius)?;
        self.robot_radius = robot_radius;
        self.robots = g.contacts;
        Ok(self)
    }
    /// The same setting with another friction angle.
    pub fn with_friction_angle(mut self, friction_angle: Real) -> Self {
        self.friction_angle = friction_angle;
        self
    }
    /// The unit push direction.
    pub fn push(&self) -> Vector2 {
        Vector2::new(self.direction.cos(), self.direction.sin())
    }
    /// The grown edges, in robot order.
    pub fn lines(&self) -> [GrownEdge; 3] {
        self.edges
            .map(|k| GrownEdge::new(&self.polygon, k, self.robot_radius))
    }

    /// Check every parameter; returns the concurrency point of the contact
    /// normals (polygon frame) and the equilibrium weights.
    pub fn validate(&self) -> Result<(Point2, [Real; 3]), FrictionError> {
        check_radius(self.robot_radius)?;
        check_friction_angle(self.friction_angle)?;
        let n = self.polygon.len();
        if let Some(&e) = self.edges.iter().find(|&&e| e >= n) {
            return Err(FrictionError::invalid(
                Parameter::Edges,
                format!(
                    "edge {e} does not exist (the polygon has {n} edges, numbered 0..{})",
                    n - 1
                ),
            ));
        }
        let [a, b, c] = self.edges;
        if a == b || b == c || a == c {
            return Err(FrictionError::invalid(
                Parameter::Edges,
                format!("the three edges must be distinct (got {:?})", self.edges),
            ));
        }
        if !(self.tolerance.is_finite() && self.tolerance > 0.0 && self.tolerance < 0.1) {
            return Err(FrictionError::invalid(
                Parameter::Other,
                format!(
                    "the bisection tolerance must be in (0, 0.1) rad (got {})",
                    self.tolerance
                ),
            ));
        }
        if !self.direction.is_finite() {
            return Err(FrictionError::invalid(
                Parameter::Direction,
                "the push direction must be a finite angle",
            ));
        }
        let lines = self.lines();
        let u = self.push();
        let dot = u.dot(&lines[0].normal);
        if dot <= 1e-9 {
            return Err(FrictionError::invalid(
                Parameter::Direction,
                format!(
                    "robot 0 must push into edge {a}: the push direction makes {:.2}° with the edge's inward normal (must be less than 90°)",
                    dot.clamp(-1.0, 1.0).acos().to_degrees()
                ),
            ));
        }
        if let Some(s) = &self.support {
            if !(s.force_ratio.is_finite() && s.force_ratio > 0.0) {
                return Err(FrictionError::invalid(
                    Parameter::ForceRatio,
                    format!(
                        "the force ratio F/W must be a positive number (got {})",
                        s.force_ratio
                    ),
                ));
            }
            if !(s.pressure_centre.x.is_finite() && s.pressure_centre.y.is_finite()) {
                return Err(FrictionError::invalid(
                    Parameter::PressureCentre,
                    "the centre of pressure must be finite",
                ));
            }
            if !(3..=4096).contains(&s.polygon_sides) {
                return Err(FrictionError::invalid(
                    Parameter::PolygonSides,
                    format!("the n-gon needs 3 to 4096 sides (got {})", s.polygon_sides),
                ));
            }
        }
        let normals = lines.map(|l| l.normal);
        let weights = equilibrium_weights(&normals).ok_or_else(|| {
            FrictionError::invalid(
                Parameter::Edges,
                format!(
                    "edges {:?}: their normals do not positively span the plane (no immobilizing grasp)",
                    self.edges
                ),
            )
        })?;
        let scale = self.polygon.diameter().max(1.0) + self.robot_radius;
        let tol = 1e-7 * scale;
        let q = self.robots;
        for i in 0..3 {
            let l = &lines[i];
            if !(q[i].x.is_finite() && q[i].y.is_finite()) {
                return Err(FrictionError::invalid(
                    Parameter::Robots,
                    "robot centres must be finite",
                ));
            }
            let off = l.normal.dot(&q[i].coords) - l.offset;
            let eta = l.direction.dot(&q[i].coords);
            if off.abs() > tol || eta < l.eta_min - tol || eta > l.eta_max + tol {
                return Err(FrictionError::invalid(
                    Parameter::Robots,
                    format!(
                        "robot {i} at ({:.6}, {:.6}) is not on grown edge {} (distance {off:.3e} from its line, edge parameter {eta:.6} outside [{:.6}, {:.6}])",
                        q[i].x, q[i].y, l.index, l.eta_min, l.eta_max
                    ),
                ));
            }
        }
        let c = normal_intersection(&q[1], &lines[1].normal, &q[2], &lines[2].normal).ok_or_else(
            || {
                FrictionError::invalid(
                    Parameter::Robots,
                    "the normals of robots 1 and 2 are parallel",
                )
            },
        )?;
        let miss = cross2(&lines[0].normal, &(c - q[0]));
        if miss.abs() > 1e-6 * scale {
            return Err(FrictionError::invalid(
                Parameter::Robots,
                format!(
                    "the robots do not immobilize the polygon at θ = 0: the normal line of robot 0 misses the meeting point of the other two by {miss:.3e}"
                ),
            ));
        }
        for i in 0..3 {
            if lines[i].normal.dot(&(c - q[i])) <= 0.0 {
                return Err(FrictionError::invalid(
                    Parameter::Robots,
                    format!("the contact normals meet behind robot {i} (the configuration is the unreachable maximum of the contact curve)"),
                ));
            }
        }
        Ok((c, weights))
    }

    /// The ch. 5 grasp object of this setting (identity pose, the setting's
    /// robots), for the cage analysis.
    pub fn grasp(&self) -> Result<Grasp, FrictionError> {
        let (c, weights) = self.validate()?;
        let lines = self.lines();
        let mut margin = Real::INFINITY;
        for i in 0..3 {
            let l = &lines[i];
            let eta = l.direction.dot(&self.robots[i].coords);
            margin = margin
                .min(eta - l.eta_min)
                .min(l.eta_max - eta)
                .min(l.normal.dot(&c.coords) - l.offset);
        }
        Ok(Grasp {
            polygon: self.polygon.clone(),
            robot_radius: self.robot_radius,
            edges: self.edges,
            lines,
            contacts: self.robots,
            concurrency: c,
            weights,
            margin,
            pose: Pose2::identity(),
        })
    }
}

/// The point where the lines through `p` along `n` and through `q` along
/// `m` meet.
pub fn normal_intersection(p: &Point2, n: &Vector2, q: &Point2, m: &Vector2) -> Option<Point2> {
    let det = cross2(n, m);
    if det.abs() < 1e-14 {
        return None;
    }
    let s = cross2(&(q - p), m) / det;
    Some(p + n * s)
}

fn grasp(polygon: &ConvexPolygon, edges: [usize; 3], r: Real) -> Result<Grasp, FrictionError> {
    let n = polygon.len();
    if let Some(&e) = edges.iter().find(|&&e| e >= n) {
        return Err(FrictionError::invalid(
            Parameter::Edges,
            format!(
                "edge {e} does not exist (the polygon has {n} edges, numbered 0..{})",
                n - 1
            ),
        ));
    }
    immobilizing_grasp(polygon, r, edges, Pose2::identity()).map_err(|e| match e {
        ics_robots::RobotsError::InvalidParameter(m) => FrictionError::invalid(Parameter::Edges, m),
        ics_robots::RobotsError::NotImmobilizable { edges, reason } => FrictionError::invalid(
            Parameter::Edges,
            format!("edges {edges:?} cannot be immobilized by three robots: {reason}"),
        ),
        other => FrictionError::Robots(other),
    })
}

fn check_radius(r: Real) -> Result<(), FrictionError> {
    if !(r.is_finite() && r >= 0.0) {
        return Err(FrictionError::invalid(
            Parameter::RobotRadius,
            format!("the robot radius must be a finite non-negative number (got {r})"),
        ));
    }
    Ok(())
}

fn check_friction_angle(a: Real) -> Result<(), FrictionError> {
    if !(a.is_finite() && (0.0..FRAC_PI_2).contains(&a)) {
        return Err(FrictionError::invalid(
            Parameter::FrictionAngle,
            format!(
                "the friction angle must be in [0°, 90°) (got {:.4}°)",
                a.to_degrees()
            ),
        ));
    }
    Ok(())
}
