//! Collision tests among convex polygonal obstacles (thesis §5.5): robot
//! discs along lines and arcs, and the polygon's footprint dilated by how
//! far it may move inside its cage.

use crate::grasp::rotate_about;
use crate::motion::{Motion, Step};
use ics_core::geometry::ConvexPolygon;
use ics_core::geometry::{polygon_polygon_distance_range2, segment_segment_distance2};
use ics_core::math::Pose2;
use ics_core::math::{Point2, Real};

/// Distance between two convex polygons (0 when they overlap).
pub fn convex_distance(a: &[Point2], b: &[Point2]) -> Real {
    polygon_polygon_distance_range2(a, b).min
}

/// Distance from a segment to a convex polygon (0 when they meet).
pub fn segment_polygon_distance(a: &Point2, b: &Point2, poly: &ConvexPolygon) -> Real {
    if poly.contains(a, 0.0) || poly.contains(b, 0.0) {
        return 0.0;
    }
    let n = poly.len();
    (0..n)
        .map(|k| {
            let (u, v) = poly.edge(k);
            segment_segment_distance2(a, b, &u, &v)
        })
        .fold(Real::INFINITY, Real::min)
}

/// A set of convex obstacles.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    /// The obstacles.
    pub obstacles: Vec<ConvexPolygon>,
}

impl Scene {
    /// Whether a disc of radius `r` at `p` stays `margin` clear.
    pub fn disc_clear(&self, p: &Point2, r: Real, margin: Real) -> bool {
        self.obstacles
            .iter()
            .all(|o| o.signed_distance(p) >= r + margin)
    }
    /// Whether a robot disc of radius `r` sweeping `step` stays `margin`
    /// clear (arcs are checked chord by chord, with the sagitta added).
    pub fn step_clear(&self, step: &Step, r: Real, margin: Real) -> bool {
        match step.motion {
            Motion::Line => self
                .obstacles
                .iter()
                .all(|o| segment_polygon_distance(&step.from, &step.to, o) >= r + margin),
            Motion::Arc { center, angle } => {
                let rad = (step.from - center).norm();
                let n =
                    ((angle.abs() * rad / (0.25 * r.max(1e-9))).ceil() as usize).clamp(1, 10_000);
                let dphi = angle / n as Real;
                let sag = rad * (1.0 - (0.5 * dphi).cos());
                (0..n).all(|k| {
                    let a = rotate_about(&step.from, &center, dphi * k as Real);
                    let b = rotate_about(&step.from, &center, dphi * (k + 1) as Real);
                    self.obstacles
                        .iter()
                        .all(|o| segment_polygon_distance(&a, &b, o) >= r + margin + sag)
                })
            }
        }
    }
    /// Distance from `polygon` at `pose` to each obstacle.
    pub fn footprint_distances<'a>(
        &'a self,
        polygon: &ConvexPolygon,
        pose: &Pose2,
    ) -> impl Iterator<Item = (&'a ConvexPolygon, Real)> + 'a {
        let v: Vec<Point2> = polygon.vertices().iter().map(|p| pose.apply(p)).collect();
        self.obstacles
            .iter()
            .map(move |o| (o, convex_distance(&v, o.vertices())))
    }
    /// Distance from `polygon` at `pose` to the nearest obstacle.
    pub fn footprint_distance(&self, polygon: &ConvexPolygon, pose: &Pose2) -> Real {
        self.footprint_distances(polygon, pose)
            .map(|(_, d)| d)
            .fold(Real::INFINITY, Real::min)
    }
    /// Whether `polygon` at `pose`, dilated by `rho`, is `margin` clear.
    pub fn footprint_clear(
        &self,
        polygon: &ConvexPolygon,
        pose: &Pose2,
        rho: Real,
        margin: Real,
    ) -> bool {
        self.footprint_distance(polygon, pose) >= rho + margin
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_of_unit_squares() {
        let sq = ConvexPolygon::regular(
            4,
            std::f64::consts::SQRT_2 / 2.0,
            std::f64::consts::FRAC_PI_4,
        );
        let moved = sq.transformed(&Pose2::new(3.0, 0.0, 0.0).iso());
        assert!((convex_distance(sq.vertices(), moved.vertices()) - 2.0).abs() < 1e-12);
        let near = sq.transformed(&Pose2::new(0.5, 0.5, 0.0).iso());
        assert_eq!(convex_distance(sq.vertices(), near.vertices()), 0.0);
        let scene = Scene {
            obstacles: vec![moved],
        };
        assert!(scene.disc_clear(&Point2::new(0.0, 0.0), 1.0, 0.0));
        assert!(!scene.disc_clear(&Point2::new(1.6, 0.0), 1.0, 0.0));
        let s = Step {
            robot: 0,
            motion: Motion::Arc {
                center: Point2::new(3.0, 0.0),
                angle: 1.0,
            },
            from: Point2::new(0.0, 0.0),
            to: rotate_about(&Point2::new(0.0, 0.0), &Point2::new(3.0, 0.0), 1.0),
            pose_after: None,
            group: 0,
            step_size: None,
        };
        assert!(scene.step_clear(&s, 1.0, 0.0));
        assert!(!scene.step_clear(&s, 2.6, 0.0));
    }
}
