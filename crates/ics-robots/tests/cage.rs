//! δ*, the orientation range and the capture triangle I checked by brute
//! force: a flood fill of the discretized (x, y, θ) free space.

use ics_core::geometry::ConvexPolygon;
use ics_core::math::Pose2;
use ics_core::math::{Point2, Real};
use ics_core::rng::SplitMix64;
use ics_core::shapes::{equilateral_triangle, irregular_pentagon, irregular_quadrilateral};
use ics_core::Tolerances;
use ics_robots::flood::{flood_fill, FloodMode, FloodParams, FloodResult, Geometry};
use ics_robots::grasp::{immobilizable_triples, rotate};
use ics_robots::{analyze_cage, analyze_cage_with, immobilizing_grasp, CageAnalysis, CageOptions};

fn params(a: &CageAnalysis, cells: Real) -> FloodParams {
    let arm = a
        .grasp
        .robots()
        .iter()
        .map(|q| (q - Point2::from(a.grasp.pose.translation)).norm())
        .fold(0.0, Real::max);
    let h = a.delta_star / cells;
    // Keep the rotational part of the cell margin no larger than the translational one.
    FloodParams {
        cell: h,
        dtheta: (h / arm).min(0.01),
        bound: 4.0 * a.grasp.polygon.diameter(),
        max_cells: 30_000_000,
    }
}

fn robots_at(a: &CageAnalysis, delta: Real) -> [Point2; 3] {
    a.robots_at(delta)
}

/// Bounded below δ* (model and true geometry, over-approximated free
/// space) and escaping above it (model, under-approximated free space).
fn check_delta_star(a: &CageAnalysis, eps: Real, cells: Real) {
    let p = params(a, cells);
    let g = &a.grasp;
    let model = Geometry::Model { lines: g.lines };
    let truth = Geometry::True {
        polygon: g.polygon.clone(),
        radius: g.robot_radius,
    };
    let below = a.delta_star * (1.0 - eps);
    let above = a.delta_star * (1.0 + eps);
    let q = robots_at(a, below);
    for geo in [&model, &truth] {
        let r = flood_fill(geo, &q, &g.pose, FloodMode::Possible, &p);
        assert!(
            matches!(r, FloodResult::Bounded { .. }),
            "not bounded at δ*(1−ε) = {below}: {r:?} ({:?})",
            a.critical
        );
    }
    // The escape may pass through thin triangles T(θ) near a range end:
    // refine the grid before concluding.
    let q = robots_at(a, above);
    let mut r = FloodResult::SeedBlocked;
    for refine in [1.0, 2.5, 5.0] {
        r = flood_fill(
            &model,
            &q,
            &a.interior_pose(above),
            FloodMode::Definite,
            &params(a, cells * refine),
        );
        if matches!(r, FloodResult::Escaped { .. }) {
            break;
        }
    }
    assert!(
        matches!(r, FloodResult::Escaped { .. }),
        "no escape at δ*(1+ε) = {above}: {r:?} ({:?})",
        a.critical
    );
}

#[test]
fn thesis_triangle_delta_star_by_flood_fill() {
    let tri = equilateral_triangle(125.0);
    let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::new(20.0, -10.0, 0.4)).unwrap();
    let a = analyze_cage(&g, -g.world_normal(0)).unwrap();
    check_delta_star(&a, 0.1, 60.0);
    check_delta_star(&a, 0.05, 120.0);
    // The orientation range at δ: the contact curve's roots bracket θ0.
    let [lo, hi] = a.theta_range;
    assert!(lo < 0.4 && hi > 0.4);
    assert!(a.contact_delta(lo).unwrap() - a.delta_star < 1e-9);
    assert!(a.contact_delta(hi).unwrap() - a.delta_star < 1e-9);
}

fn random_polygon(rng: &mut SplitMix64) -> ConvexPolygon {
    let n = 3 + (rng.next_u64() % 4) as usize;
    let mut ang: Vec<Real> = (0..n)
        .map(|_| rng.uniform(0.0, std::f64::consts::TAU))
        .collect();
    ang.sort_by(|a, b| a.total_cmp(b));
    let r = rng.uniform(40.0, 70.0);
    let v = ang
        .iter()
        .map(|t| Point2::new(r * t.cos(), r * t.sin()))
        .collect();
    ConvexPolygon::new(v, &Tolerances::default()).unwrap_or_else(|_| irregular_pentagon(100.0))
}

#[test]
fn random_grasps_delta_star_by_flood_fill() {
    let mut rng = SplitMix64::new(2024);
    let mut checked = 0;
    let mut shapes = vec![irregular_quadrilateral(100.0), irregular_pentagon(100.0)];
    while shapes.len() < 16 {
        shapes.push(random_polygon(&mut rng));
    }
    for poly in shapes {
        let r = rng.uniform(5.0, 25.0);
        let triples = immobilizable_triples(&poly, r);
        let Some(g) = triples.get((rng.next_u64() as usize) % triples.len().max(1)) else {
            continue;
        };
        let pose = Pose2::new(
            rng.uniform(-50.0, 50.0),
            rng.uniform(-50.0, 50.0),
            rng.uniform(-3.0, 3.0),
        );
        let g = g.at_pose(pose);
        // A direction within 50° of the outward normal.
        let dir = rotate(&(-g.world_normal(0)), rng.uniform(-0.9, 0.9));
        let Ok(a) = analyze_cage(&g, dir) else {
            continue;
        };
        if a.delta_star > 3.0 * poly.diameter() || a.delta_star < 0.1 * poly.diameter() {
            continue; // the grid would be too coarse (or too fine) for this cage
        }
        check_delta_star(&a, 0.1, 60.0);
        checked += 1;
    }
    assert!(checked >= 5, "only {checked} random grasps checked");
}

#[test]
fn capture_triangle_points_keep_the_cage() {
    let mut rng = SplitMix64::new(77);
    for (poly, radius, edges) in [
        (equilateral_triangle(125.0), 31.0, [0, 1, 2]),
        (irregular_pentagon(100.0), 12.0, [0, 2, 3]),
    ] {
        let Ok(g) = immobilizing_grasp(&poly, radius, edges, Pose2::new(5.0, 5.0, -0.3)) else {
            let t = immobilizable_triples(&poly, radius);
            panic!(
                "edges {edges:?} not immobilizable; these are: {:?}",
                t.iter().map(|g| g.edges).collect::<Vec<_>>()
            );
        };
        let a = analyze_cage(&g, -g.world_normal(0)).unwrap();
        assert!(a.capture.gamma > std::f64::consts::FRAC_PI_2);
        assert!(a.capture_delta <= a.delta_star);
        // Lemma 1 at 85% of capture_delta, so that the resolution-limited
        // flood fill has slack near the two sides through the apex (those
        // sides are critical at δ*).
        let tri = a.triangle_at(0.85 * a.capture_delta).unwrap();
        let p = params(&a, 60.0);
        let [c, x1, x2] = tri.vertices;
        for k in 0..6 {
            // Random interior point, including near the apex (k = 0).
            let (u, v) = if k == 0 {
                (0.02, 0.02)
            } else {
                (rng.uniform(0.0, 1.0), rng.uniform(0.0, 1.0))
            };
            let (u, v) = if u + v > 1.0 {
                (1.0 - u, 1.0 - v)
            } else {
                (u, v)
            };
            let d = c + (x1 - c) * u + (x2 - c) * v;
            assert!(tri.contains(&d, 1e-9));
            let mut q = g.robots();
            q[0] = d;
            for geo in [
                Geometry::Model { lines: g.lines },
                Geometry::True {
                    polygon: poly.clone(),
                    radius,
                },
            ] {
                let r = flood_fill(&geo, &q, &g.pose, FloodMode::Possible, &p);
                assert!(
                    matches!(r, FloodResult::Bounded { .. }),
                    "robot 0 at {d:?} in I: {r:?}"
                );
            }
        }
        // Outside I beyond the apex, along the opening direction: escapes (model).
        let mut q = g.robots();
        q[0] = a.robot0_at(a.delta_star * 1.08);
        let r = flood_fill(
            &Geometry::Model { lines: g.lines },
            &q,
            &a.interior_pose(a.delta_star * 1.08),
            FloodMode::Definite,
            &p,
        );
        assert!(matches!(r, FloodResult::Escaped { .. }), "{r:?}");
    }
}

/// Direct enclosure test at (θ, δ), from the geometry: intersect the three
/// contact lines, and check that T(θ) is non-empty and that every vertex
/// has both its contacts inside their edges. `None` when T(θ) is empty.
fn enclosed(a: &CageAnalysis, theta: Real, delta: Real) -> Option<bool> {
    let g = &a.grasp;
    let q = robots_at(a, delta);
    let n: Vec<_> = (0..3).map(|i| rotate(&g.lines[i].normal, theta)).collect();
    let b: Vec<Real> = (0..3)
        .map(|i| n[i].dot(&q[i].coords) - g.lines[i].offset)
        .collect();
    let vertex = |i: usize, j: usize| {
        let det = n[i].x * n[j].y - n[i].y * n[j].x;
        ics_core::math::Vector2::new(
            (b[i] * n[j].y - b[j] * n[i].y) / det,
            (n[i].x * b[j] - n[j].x * b[i]) / det,
        )
    };
    let v01 = vertex(0, 1);
    if n[2].dot(&v01) < b[2] {
        return None;
    }
    let scale = g.polygon.diameter();
    for (i, j) in [(0, 1), (1, 0), (1, 2), (2, 1), (0, 2), (2, 0)] {
        let t = vertex(i, j);
        let pose = Pose2 {
            theta,
            translation: t,
        };
        let p = pose.inverse_apply(&q[i]);
        let eta = g.lines[i].direction.dot(&p.coords);
        if eta < g.lines[i].eta_min - 1e-12 * scale || eta > g.lines[i].eta_max + 1e-12 * scale {
            return Some(false);
        }
    }
    Some(true)
}

/// The orientation range at δ found directly: step out from θ0 while
/// T(θ) is non-empty, then bisect each end to machine precision.
fn direct_range(a: &CageAnalysis, delta: Real) -> [Real; 2] {
    let th0 = a.theta0();
    let mut ends = [th0, th0];
    for (k, sign) in [-1.0, 1.0].into_iter().enumerate() {
        let step = 1e-3;
        let mut inside = th0;
        let mut outside = None;
        for i in 1..=1600 {
            let th = th0 + sign * step * i as Real;
            if enclosed(a, th, delta).is_none() {
                outside = Some(th);
                break;
            }
            inside = th;
        }
        if let Some(mut out) = outside {
            let mut inn = inside;
            for _ in 0..80 {
                let mid = 0.5 * (inn + out);
                if enclosed(a, mid, delta).is_some() {
                    inn = mid;
                } else {
                    out = mid;
                }
            }
            inside = inn;
        }
        ends[k] = inside;
    }
    ends
}

/// `true` when every sampled orientation of the directly found range is
/// enclosed: a uniform grid plus points clustered geometrically at both
/// ends, where a crossing of the contact curve first shows.
fn scan_enclosed(a: &CageAnalysis, delta: Real, samples: usize) -> bool {
    let [lo, hi] = direct_range(a, delta);
    let w = hi - lo;
    let mut thetas: Vec<Real> = (0..=samples)
        .map(|k| lo + w * k as Real / samples as Real)
        .collect();
    for k in 1..=14 {
        let f = 10f64.powi(-k);
        thetas.push(lo + w * f);
        thetas.push(hi - w * f);
    }
    thetas
        .iter()
        .all(|&th| enclosed(a, th, delta) != Some(false))
}

use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: std::env::var("ICS_PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(32), rng_seed: proptest::test_runner::RngSeed::Fixed(5), .. ProptestConfig::default() })]

    /// δ* is where the directly computed enclosure first fails.
    #[test]
    fn delta_star_matches_a_direct_scan(seed in 0u64..1_000_000) {
        let mut rng = SplitMix64::new(seed);
        let poly = random_polygon(&mut rng);
        let radius = rng.uniform(2.0, 20.0);
        let triples = immobilizable_triples(&poly, radius);
        prop_assume!(!triples.is_empty());
        let g = triples[(rng.next_u64() as usize) % triples.len()]
            .at_pose(Pose2::new(rng.uniform(-30.0, 30.0), rng.uniform(-30.0, 30.0), rng.uniform(-3.0, 3.0)));
        let dir = rotate(&(-g.world_normal(0)), rng.uniform(-0.8, 0.8));
        let a = analyze_cage(&g, dir);
        prop_assume!(a.is_ok());
        let a = a.unwrap();
        prop_assert!(scan_enclosed(&a, a.delta_star * 0.99, 20_000), "enclosure fails below δ* {}", a.delta_star);
        prop_assert!(!scan_enclosed(&a, a.delta_star * 1.01, 20_000), "enclosure holds above δ* {} ({:?})", a.delta_star, a.critical);
    }

    /// A rigid motion of the whole scene moves δ*, the orientation range
    /// and the capture triangle with the part.
    #[test]
    fn cage_moves_with_the_part(x in -100.0..100.0f64, y in -100.0..100.0f64, th in -3.0..3.0f64) {
        let poly = irregular_pentagon(100.0);
        let g0 = immobilizable_triples(&poly, 10.0).remove(0);
        let a0 = analyze_cage(&g0, -g0.world_normal(0)).unwrap();
        let pose = Pose2::new(x, y, th);
        let g1 = g0.at_pose(pose);
        let a1 = analyze_cage(&g1, -g1.world_normal(0)).unwrap();
        prop_assert!((a1.delta_star - a0.delta_star).abs() < 1e-9 * a0.delta_star);
        prop_assert!((a1.theta_range[0] - a0.theta_range[0] - th).abs() < 1e-9);
        prop_assert!((a1.theta_range[1] - a0.theta_range[1] - th).abs() < 1e-9);
        for k in 0..3 {
            let moved = pose.apply(&a0.capture.vertices[k]);
            prop_assert!((moved - a1.capture.vertices[k]).norm() < 1e-8);
        }
    }
}

/// When γ would be acute at δ*, `capture_delta` is bisected down to where
/// γ is (just) obtuse, and the triangle is built there. Random grasps
/// rarely need it (the widest range seen in 3,000 random polygons was 80°),
/// so the test raises `gamma_min` to force the bisection, and checks the
/// resulting triangle by flood fill.
#[test]
fn capture_delta_bisection() {
    let tri = equilateral_triangle(125.0);
    let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::new(3.0, 4.0, 0.5)).unwrap();
    let plain = analyze_cage(&g, -g.world_normal(0)).unwrap();
    assert_eq!(plain.capture_delta, plain.delta_star);
    let gamma_min = 150f64.to_radians();
    let a = analyze_cage_with(&g, -g.world_normal(0), &CageOptions { gamma_min }).unwrap();
    assert_eq!(a.delta_star, plain.delta_star);
    assert!(a.capture_delta < a.delta_star);
    assert!(a.capture.gamma >= gamma_min && a.capture.gamma < gamma_min + 1e-6);
    let r = a.range_at(a.capture_delta).unwrap();
    assert!((std::f64::consts::PI - (r[1] - r[0]) - a.capture.gamma).abs() < 1e-12);
    // Points of the smaller triangle keep the cage.
    let p = params(&a, 60.0);
    let [c, x1, x2] = a.capture.vertices;
    for (u, v) in [(0.01, 0.01), (0.3, 0.3), (0.9, 0.05), (0.05, 0.9)] {
        let mut q = g.robots();
        q[0] = c + (x1 - c) * u + (x2 - c) * v;
        let res = flood_fill(
            &Geometry::Model { lines: g.lines },
            &q,
            &g.pose,
            FloodMode::Possible,
            &p,
        );
        assert!(matches!(res, FloodResult::Bounded { .. }), "{res:?}");
    }
    assert!(analyze_cage_with(&g, -g.world_normal(0), &CageOptions { gamma_min: 1.0 }).is_err());
}
