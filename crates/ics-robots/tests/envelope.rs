//! The envelope (thesis §6.4, Lemma 9, Appendix B) checked by other routes:
//! it contains every pose the flood fill reaches, its segment test agrees
//! with dense sampling of the cage, and Lemma 9's circle is tangent at
//! every orientation.

use ics_core::geometry::{segment_segment_distance2, ConvexPolygon};
use ics_core::math::{rotate2, Point2, Pose2, Real, Vector2};
use ics_core::rng::SplitMix64;
use ics_core::shapes::{equilateral_triangle, irregular_pentagon};
use ics_robots::cage::free_triangle;
use ics_robots::envelope::{lemma9_circle, Envelope};
use ics_robots::flood::{flood_fill_poses, FloodMode, FloodParams, FloodResult, Geometry};
use ics_robots::micad::{all_micads, Micad};

fn in_disc(rng: &mut SplitMix64, c: &Point2, r: Real) -> Point2 {
    let a = rng.uniform(0.0, std::f64::consts::TAU);
    c + Vector2::new(a.cos(), a.sin()) * (r * rng.next_f64().sqrt())
}

fn scenes() -> Vec<(Micad, Pose2, [Point2; 3])> {
    let mut rng = SplitMix64::new(17);
    let mut out = Vec::new();
    for (poly, radius) in [
        (equilateral_triangle(125.0), 31.0),
        (irregular_pentagon(100.0), 8.0),
    ] {
        for t in all_micads(&poly, radius).into_iter().take(2) {
            let Ok(m) = t.micad else { continue };
            for _ in 0..2 {
                let pose = Pose2::new(
                    rng.uniform(-30.0, 30.0),
                    rng.uniform(-30.0, 30.0),
                    rng.uniform(-3.0, 3.0),
                );
                let q: [Point2; 3] = std::array::from_fn(|i| {
                    let (c, r) = m.disc_at(&pose, i);
                    in_disc(&mut rng, &c, r)
                });
                out.push((m.clone(), pose, q));
            }
        }
    }
    out
}

fn placed(poly: &ConvexPolygon, p: &Pose2) -> Vec<Point2> {
    poly.vertices().iter().map(|v| p.apply(v)).collect()
}

#[test]
fn envelope_contains_every_flood_filled_pose() {
    let mut checked = 0;
    for (m, pose, q) in scenes() {
        let env = Envelope::new(&m.polygon, &m.lines, &q);
        let arm = m.polygon.diameter() + 4.0 * m.radius;
        let h = m.radius / 6.0;
        let fp = FloodParams {
            cell: h,
            dtheta: (h / arm).min(0.01),
            bound: 4.0 * m.polygon.diameter(),
            max_cells: 3_000_000,
        };
        let (res, poses) = flood_fill_poses(
            &Geometry::Model { lines: m.lines },
            &q,
            &pose,
            FloodMode::Definite,
            &fp,
        );
        assert!(matches!(res, FloodResult::Bounded { .. }), "{res:?}");
        // Every reached pose: in the ICS, and the body there inside the
        // envelope (a chord of the placed body meets it).
        let step = (poses.len() / 400).max(1);
        for p in poses.iter().step_by(step) {
            assert!(env.contains_pose(p, 1e-9), "{p:?} outside the ICS");
            assert!(env.in_arc(p.theta, 1e-9));
            let v = placed(&m.polygon, p);
            let c = Point2::from((v[0].coords + v[1].coords + v[2].coords) / 3.0);
            let a = c + (v[0] - c) * 0.3;
            let b = c + (v[1] - c) * 0.3;
            assert!(
                env.hits_segment(&a, &b),
                "a chord of the body at {p:?} misses the envelope"
            );
            checked += 1;
        }
    }
    assert!(checked > 500, "{checked}");
}

/// Brute force: the smallest distance from the segment to the body over a
/// dense sample of the cage (orientations in the arc, translations on a
/// barycentric grid of T(θ) computed by ch. 5's `free_triangle`).
fn sampled_distance(m: &Micad, q: &[Point2; 3], arc: [Real; 2], a: &Point2, b: &Point2) -> Real {
    let mut best = Real::INFINITY;
    let nt = 300;
    for k in 0..=nt {
        let th = arc[0] + (arc[1] - arc[0]) * k as Real / nt as Real;
        let Some(t) = free_triangle(&m.lines, q, th) else {
            continue;
        };
        let g = 12;
        for i in 0..=g {
            for j in 0..=(g - i) {
                let (u, v) = (i as Real / g as Real, j as Real / g as Real);
                let tr = t[0].coords + (t[1] - t[0]) * u + (t[2] - t[0]) * v;
                let p = Pose2 {
                    theta: th,
                    translation: tr,
                };
                let body = placed(&m.polygon, &p);
                let inside = ics_robots::envelope::point_in_convex(a, &body);
                if inside {
                    return 0.0;
                }
                for e in 0..body.len() {
                    let d = segment_segment_distance2(a, b, &body[e], &body[(e + 1) % body.len()]);
                    best = best.min(d);
                }
            }
        }
    }
    best
}

#[test]
fn segment_test_agrees_with_dense_sampling() {
    let mut rng = SplitMix64::new(5);
    let (mut hits, mut misses) = (0, 0);
    for (m, pose, q) in scenes() {
        let env = Envelope::new(&m.polygon, &m.lines, &q);
        let arc = env.arc().unwrap();
        let bb = env.bounding_box().unwrap();
        let size = m.polygon.diameter();
        for _ in 0..25 {
            // Short segments near the envelope's boundary.
            let c = Point2::new(rng.uniform(bb[0].x, bb[1].x), rng.uniform(bb[0].y, bb[1].y));
            let d = rotate2(
                &Vector2::new(rng.uniform(0.02, 0.3) * size, 0.0),
                rng.uniform(0.0, 6.3),
            );
            let (a, b) = (c - d * 0.5, c + d * 0.5);
            let hit = env.hits_segment(&a, &b);
            let dist = sampled_distance(&m, &q, arc, &a, &b);
            // The sampling's resolution: body points move at most this far
            // between neighbouring samples.
            let res = 0.02 * size;
            if dist == 0.0 {
                assert!(
                    hit,
                    "sampling finds a caged pose on the segment {a:?} {b:?}, the test misses it"
                );
            }
            if hit {
                assert!(
                    dist <= res,
                    "a hit but the samples stay {dist} away ({pose:?})"
                );
                hits += 1;
            } else {
                misses += 1;
            }
            // Every segment inside the bounding box test: a miss of the box
            // is a miss of the envelope.
        }
    }
    assert!(hits > 20 && misses > 20, "{hits} hits, {misses} misses");
}

#[test]
fn bounding_box_and_reach_contain_the_samples() {
    for (m, pose, q) in scenes() {
        let env = Envelope::new(&m.polygon, &m.lines, &q);
        let [lo, hi] = env.bounding_box().unwrap();
        let reach = env.reach(&pose).unwrap();
        let arc = env.arc().unwrap();
        let mut far: Real = 0.0;
        for k in 0..=200 {
            let th = arc[0] + (arc[1] - arc[0]) * k as Real / 200.0;
            let Some(t) = free_triangle(&m.lines, &q, th) else {
                continue;
            };
            for v in t {
                let p = Pose2 {
                    theta: th,
                    translation: v.coords,
                };
                for (w, x) in m.polygon.vertices().iter().zip(placed(&m.polygon, &p)) {
                    assert!(
                        x.x >= lo.x - 1e-9
                            && x.x <= hi.x + 1e-9
                            && x.y >= lo.y - 1e-9
                            && x.y <= hi.y + 1e-9
                    );
                    far = far.max((x - pose.apply(w)).norm());
                }
            }
        }
        assert!(far <= reach + 1e-9, "sampled {far} > exact reach {reach}");
        assert!(
            far >= reach * 0.98,
            "exact reach {reach} far above the samples {far}"
        );
    }
}

#[test]
fn lemma9_line_stays_tangent_to_its_circle() {
    let mut rng = SplitMix64::new(3);
    let p = irregular_pentagon(100.0);
    let lines: Vec<_> = (0..5)
        .map(|k| ics_robots::grasp::GrownEdge::new(&p, k, 4.0))
        .collect();
    for _ in 0..20 {
        let (i, j, a) = (0usize, 2usize, 4usize);
        let q1 = Point2::new(rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
        let q2 = q1 + Vector2::new(rng.uniform(50.0, 80.0), rng.uniform(-10.0, 10.0));
        let (c, rho) = lemma9_circle(
            &q1,
            (&lines[i].normal, lines[i].offset),
            &q2,
            (&lines[j].normal, lines[j].offset),
            (&lines[a].normal, lines[a].offset),
        )
        .unwrap();
        for k in 0..30 {
            let th = -1.0 + 2.0 * k as Real / 30.0;
            let n1 = rotate2(&lines[i].normal, th);
            let n2 = rotate2(&lines[j].normal, th);
            let det = n1.x * n2.y - n1.y * n2.x;
            let b1 = n1.dot(&q1.coords) - lines[i].offset;
            let b2 = n2.dot(&q2.coords) - lines[j].offset;
            let t = Vector2::new((b1 * n2.y - b2 * n1.y) / det, (n1.x * b2 - n2.x * b1) / det);
            let na = rotate2(&lines[a].normal, th);
            // Distance from the centre to L_a(θ): N_a·(C − t) − g_a.
            let d = na.dot(&(c.coords - t)) - lines[a].offset;
            assert!(
                (d.abs() - rho.abs()).abs() < 1e-7 * (1.0 + rho.abs()),
                "θ {th}: {d} vs {rho}"
            );
        }
    }
}
