//! Immobilizing placements of three point robots on three edges of a grown
//! polygon (thesis §5.2.1–5.2.2).
//!
//! Three frictionless point contacts on straight edges immobilize a polygon
//! when the edge normals positively span the plane (the equilibrium weights λ
//! are positive) and the three normal lines meet in one point `c` lying on
//! the inner side of every edge: a rotation about `c` then moves each edge
//! line tangentially to the circle through its contact, which pushes the
//! contact into the part (second-order immobility; this is the minimum of
//! the contact curve of §5.2.2, the maximum being the unreachable
//! configuration with `c` outside).

use crate::error::RobotsError;
use ics_core::geometry::ConvexPolygon;
use ics_core::lp::{Cmp, LinearProgram};
use ics_core::math::{cross2, rotate2, Point2, Pose2, Real, Vector2};
use serde::{Deserialize, Serialize};

/// `v` rotated by `angle` (the core's [`rotate2`]).
pub fn rotate(v: &Vector2, angle: Real) -> Vector2 {
    rotate2(v, angle)
}

/// `p` rotated by `angle` about `center`.
pub fn rotate_about(p: &Point2, center: &Point2, angle: Real) -> Point2 {
    Point2::from(rotate(&(p - center), angle) + center.coords)
}

/// One grown edge in the polygon frame: the line `n·p = offset` with inward
/// unit normal `n` (the polygon grown by the robot radius lies on the side
/// `n·p ≥ offset`), its unit direction `e` (from vertex k to vertex k+1, so
/// `n = perp(e)`), and the interval `[eta_min, eta_max]` of `e·p` covered by
/// the edge (the straight part of the grown boundary: the original edge
/// translated outward by the radius).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GrownEdge {
    /// Index of the edge in the polygon.
    pub index: usize,
    /// Inward unit normal.
    pub normal: Vector2,
    /// Unit direction.
    pub direction: Vector2,
    /// Line offset (grown by the radius).
    pub offset: Real,
    /// Lowest `e·p` on the edge.
    pub eta_min: Real,
    /// Highest `e·p` on the edge.
    pub eta_max: Real,
}

impl GrownEdge {
    /// Edge `k` of `polygon` grown by `radius`.
    pub fn new(polygon: &ConvexPolygon, k: usize, radius: Real) -> Self {
        let (a, b) = polygon.edge(k);
        let e = (b - a).normalize();
        let n = Vector2::new(-e.y, e.x);
        GrownEdge {
            index: k,
            normal: n,
            direction: e,
            offset: n.dot(&a.coords) - radius,
            eta_min: e.dot(&a.coords),
            eta_max: e.dot(&b.coords),
        }
    }
    /// The polygon-frame point of the grown edge at parameter `eta`.
    pub fn point(&self, eta: Real) -> Point2 {
        Point2::from(self.normal * self.offset + self.direction * eta)
    }
}

/// An immobilizing grasp: robot `i` touches grown edge `edges[i]`; robot 0
/// is the one that moves in §5.2.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Grasp {
    /// The polygon (not grown), in its own frame.
    pub polygon: ConvexPolygon,
    /// Robot radius.
    pub robot_radius: Real,
    /// The edge of each robot.
    pub edges: [usize; 3],
    /// The grown edges, in robot order.
    pub lines: [GrownEdge; 3],
    /// The robot centres in the polygon frame (on the grown edges).
    pub contacts: [Point2; 3],
    /// The point where the three contact normals meet (polygon frame).
    pub concurrency: Point2,
    /// Equilibrium weights, positive and summing to 1.
    pub weights: [Real; 3],
    /// The smallest of the contacts' distances to their edge ends and of the
    /// concurrency point's distances to the edge lines: how robustly the
    /// contacts lie inside their edges.
    pub margin: Real,
    /// The pose of the polygon.
    pub pose: Pose2,
}

impl Grasp {
    /// The robot centres in the world.
    pub fn robots(&self) -> [Point2; 3] {
        self.contacts.map(|c| self.pose.apply(&c))
    }
    /// The inward normal of robot `i`'s edge in the world.
    pub fn world_normal(&self, i: usize) -> Vector2 {
        self.pose.apply_vector(&self.lines[i].normal)
    }
    /// The same grasp with the polygon at another pose.
    pub fn at_pose(&self, pose: Pose2) -> Grasp {
        Grasp {
            pose,
            ..self.clone()
        }
    }
    /// The same grasp with robot `m` listed first (the moving robot of
    /// §5.2), the other two keeping their cyclic order. Returns the grasp and
    /// the permutation `order` with `new robot i = old robot order[i]`.
    pub fn with_mover(&self, m: usize) -> (Grasp, [usize; 3]) {
        let order = [m, (m + 1) % 3, (m + 2) % 3];
        let g = Grasp {
            edges: order.map(|i| self.edges[i]),
            lines: order.map(|i| self.lines[i]),
            contacts: order.map(|i| self.contacts[i]),
            weights: order.map(|i| self.weights[i]),
            ..self.clone()
        };
        (g, order)
    }
}

/// Equilibrium weights of three inward normals, normalized to sum 1, when
/// they positively span the plane.
pub fn equilibrium_weights(n: &[Vector2; 3]) -> Option<[Real; 3]> {
    let l = [
        cross2(&n[1], &n[2]),
        cross2(&n[2], &n[0]),
        cross2(&n[0], &n[1]),
    ];
    let s: Real = l.iter().sum();
    if s.abs() < 1e-12 {
        return None;
    }
    let w = l.map(|x| x / s);
    if w.iter().all(|&x| x > 1e-9) {
        Some(w)
    } else {
        None
    }
}

/// The immobilizing placement of three robots of radius `robot_radius` on
/// `edges` of `polygon` at `pose` (thesis §5.2.1–5.2.2).
///
/// Among the concurrent placements it picks the one whose concurrency point
/// maximizes the smallest margin (contacts away from the edge ends, the
/// point away from the edge lines), by an LP.
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_robots::immobilizing_grasp;
/// use ics_core::math::Pose2;
/// let tri = equilateral_triangle(125.0);
/// let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::identity()).unwrap();
/// // The concurrency point is the centre, each contact at its edge's middle.
/// assert!(g.concurrency.coords.norm() < 1e-6);
/// assert!(g.weights.iter().all(|w| (w - 1.0 / 3.0).abs() < 1e-12));
/// ```
pub fn immobilizing_grasp(
    polygon: &ConvexPolygon,
    robot_radius: Real,
    edges: [usize; 3],
    pose: Pose2,
) -> Result<Grasp, RobotsError> {
    if !(robot_radius.is_finite() && robot_radius >= 0.0) {
        return Err(RobotsError::InvalidParameter(format!(
            "robot radius must be finite and non-negative (got {robot_radius})"
        )));
    }
    if !(pose.theta.is_finite() && pose.translation.iter().all(|v| v.is_finite())) {
        return Err(RobotsError::InvalidParameter("pose must be finite".into()));
    }
    let n = polygon.len();
    if let Some(&e) = edges.iter().find(|&&e| e >= n) {
        return Err(RobotsError::InvalidParameter(format!(
            "edge {e} does not exist (the polygon has {n} edges, numbered 0..{})",
            n - 1
        )));
    }
    if edges[0] == edges[1] || edges[1] == edges[2] || edges[0] == edges[2] {
        return Err(RobotsError::InvalidParameter(format!(
            "the three edges must be distinct (got {edges:?})"
        )));
    }
    let lines = edges.map(|k| GrownEdge::new(polygon, k, robot_radius));
    let normals = lines.map(|l| l.normal);
    let weights = equilibrium_weights(&normals).ok_or_else(|| RobotsError::NotImmobilizable {
        edges,
        reason:
            "their normals do not positively span the plane (no equilibrium with positive weights)"
                .into(),
    })?;
    // Variables (cx, cy, s): maximise s subject to
    // η_i(c) − η_min ≥ s, η_max − η_i(c) ≥ s, n_i·c − offset_i ≥ s.
    let mut lp = LinearProgram::new(3);
    for l in &lines {
        let e = l.direction;
        let m = l.normal;
        lp.add(vec![(0, e.x), (1, e.y), (2, -1.0)], Cmp::Ge, l.eta_min);
        lp.add(vec![(0, -e.x), (1, -e.y), (2, -1.0)], Cmp::Ge, -l.eta_max);
        lp.add(vec![(0, m.x), (1, m.y), (2, -1.0)], Cmp::Ge, l.offset);
    }
    lp.maximize(vec![0.0, 0.0, 1.0]);
    let out = lp.solve();
    let x = out.point().ok_or_else(|| RobotsError::NotImmobilizable {
        edges,
        reason: format!("the placement LP failed ({out:?})"),
    })?;
    let scale = polygon.diameter().max(1.0);
    let margin = x[2];
    if margin <= 1e-9 * scale {
        return Err(RobotsError::NotImmobilizable {
            edges,
            reason: "no point has its feet on all three edges and lies inside them (the normal lines through the edges never meet inside)"
                .into(),
        });
    }
    let c = Point2::new(x[0], x[1]);
    let contacts = lines.map(|l| l.point(l.direction.dot(&c.coords)));
    Ok(Grasp {
        polygon: polygon.clone(),
        robot_radius,
        edges,
        lines,
        contacts,
        concurrency: c,
        weights,
        margin,
        pose,
    })
}

/// Every edge triple (in increasing order) that admits an immobilizing grasp.
pub fn immobilizable_triples(polygon: &ConvexPolygon, robot_radius: Real) -> Vec<Grasp> {
    let n = polygon.len();
    let mut out = Vec::new();
    for a in 0..n {
        for b in (a + 1)..n {
            for c in (b + 1)..n {
                if let Ok(g) =
                    immobilizing_grasp(polygon, robot_radius, [a, b, c], Pose2::identity())
                {
                    out.push(g);
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::shapes::{equilateral_triangle, irregular_pentagon};

    #[test]
    fn contacts_are_on_their_edges_and_normals_concurrent() {
        let p = irregular_pentagon(100.0);
        let gs = immobilizable_triples(&p, 10.0);
        assert!(!gs.is_empty());
        for g in &gs {
            let mut f = Vector2::zeros();
            for i in 0..3 {
                let l = &g.lines[i];
                let c = g.contacts[i];
                assert!((l.normal.dot(&c.coords) - l.offset).abs() < 1e-9);
                let eta = l.direction.dot(&c.coords);
                assert!(eta > l.eta_min && eta < l.eta_max);
                // The normal line through the contact passes through c.
                assert!(cross2(&l.normal, &(g.concurrency - c)).abs() < 1e-7);
                assert!(l.normal.dot(&(g.concurrency - c)) > 0.0);
                f += l.normal * g.weights[i];
            }
            assert!(f.norm() < 1e-12);
        }
    }

    #[test]
    fn bad_edges_are_rejected() {
        let t = equilateral_triangle(1.0);
        assert!(matches!(
            immobilizing_grasp(&t, 0.1, [0, 1, 3], Pose2::identity()),
            Err(RobotsError::InvalidParameter(_))
        ));
        assert!(matches!(
            immobilizing_grasp(&t, 0.1, [0, 1, 1], Pose2::identity()),
            Err(RobotsError::InvalidParameter(_))
        ));
        let sq = ConvexPolygon::regular(4, 1.0, 0.0);
        assert!(matches!(
            immobilizing_grasp(&sq, 0.1, [0, 1, 2], Pose2::identity()),
            Err(RobotsError::NotImmobilizable { .. })
        ));
    }

    #[test]
    fn mover_permutation_keeps_the_grasp() {
        let t = equilateral_triangle(2.0);
        let g = immobilizing_grasp(&t, 0.2, [0, 1, 2], Pose2::new(1.0, 2.0, 0.3)).unwrap();
        let (h, order) = g.with_mover(2);
        assert_eq!(order, [2, 0, 1]);
        assert_eq!(h.robots()[0], g.robots()[2]);
        assert_eq!(h.edges, [2, 0, 1]);
    }
}
