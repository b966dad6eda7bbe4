//! Seeded inputs shared by the tests and the benches
//! (`ics_core::rng::SplitMix64`).

use crate::setting::JammingSetting;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Real};
use ics_core::rng::SplitMix64;
use ics_core::shapes::equilateral_triangle;
use ics_core::Tolerances;
use ics_robots::grasp::immobilizable_triples;

/// The sample object of thesis §7.4: the equilateral triangle with unit
/// edges, robots at the edge midpoints (edges 0, 1, 2; robot 0 on the
/// bottom edge, pushing up along its inward normal).
pub fn unit_triangle(robot_radius: Real, friction_angle: Real) -> JammingSetting {
    JammingSetting::new(
        &equilateral_triangle(1.0),
        [0, 1, 2],
        robot_radius,
        friction_angle,
    )
    .expect("the unit triangle is immobilizable")
}

/// A random convex polygon with 3 to 7 vertices on a circle of radius
/// 0.4 to 1.5 (sorted random angles, so always convex), or `None` when
/// two angles nearly coincide.
pub fn random_polygon(rng: &mut SplitMix64) -> Option<ConvexPolygon> {
    let n = 3 + (rng.next_u64() % 5) as usize;
    let mut ang: Vec<Real> = (0..n)
        .map(|_| rng.uniform(0.0, std::f64::consts::TAU))
        .collect();
    ang.sort_by(|a, b| a.total_cmp(b));
    let r = rng.uniform(0.4, 1.5);
    let v = ang
        .iter()
        .map(|t| Point2::new(r * t.cos(), r * t.sin()))
        .collect();
    ConvexPolygon::new(v, &Tolerances::default()).ok()
}

/// A random push grasp: a random polygon, one of its immobilizable edge
/// triples, robot radius in `[0, r_max]` (times the polygon's diameter;
/// exactly 0 with probability `p_zero`), a push direction within
/// `max_tilt` of the inward normal, and a friction angle in `[2°, 25°]`.
/// `None` when the draw has no immobilizable triple.
pub fn random_setting(
    rng: &mut SplitMix64,
    r_max: Real,
    p_zero: Real,
    max_tilt: Real,
) -> Option<JammingSetting> {
    let poly = random_polygon(rng)?;
    let d = poly.diameter();
    let r = if rng.next_f64() < p_zero {
        0.0
    } else {
        rng.uniform(0.0, r_max) * d
    };
    let triples = immobilizable_triples(&poly, r);
    if triples.is_empty() {
        return None;
    }
    let g = &triples[(rng.next_u64() as usize) % triples.len()];
    // Any robot may be the pusher: rotate the triple.
    let k = (rng.next_u64() % 3) as usize;
    let edges = [g.edges[k], g.edges[(k + 1) % 3], g.edges[(k + 2) % 3]];
    let af = rng.uniform(2.0, 25.0).to_radians();
    let s = JammingSetting::new(&poly, edges, r, af).ok()?;
    let tilt = rng.uniform(-max_tilt, max_tilt);
    Some(s.clone().with_direction(s.direction + tilt))
}
