//! MICaDs (thesis §6.2) checked by other routes: the double-contact radius
//! against a direct numerical search over the three discs, and random robot
//! triples inside the discs against the (x, y, θ) flood fill.

use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Pose2, Real, Vector2};
use ics_core::rng::SplitMix64;
use ics_core::shapes::{equilateral_triangle, irregular_pentagon, irregular_quadrilateral};
use ics_core::Tolerances;
use ics_robots::flood::{flood_fill, FloodMode, FloodParams, FloodResult, Geometry};
use ics_robots::grasp::GrownEdge;
use ics_robots::micad::{all_micads, micad, Micad, MicadCase};

fn random_polygon(rng: &mut SplitMix64, n: usize) -> ConvexPolygon {
    loop {
        let mut ang: Vec<Real> = (0..n)
            .map(|_| rng.uniform(0.0, std::f64::consts::TAU))
            .collect();
        ang.sort_by(|a, b| a.total_cmp(b));
        let r = rng.uniform(40.0, 70.0);
        let v = ang
            .iter()
            .map(|t| {
                let rr = r * rng.uniform(0.8, 1.0);
                Point2::new(rr * t.cos(), rr * t.sin())
            })
            .collect();
        if let Ok(p) = ConvexPolygon::new(v, &Tolerances::default()) {
            if p.len() == n {
                return p;
            }
        }
    }
}

/// The test's own Lemma 3 distances: A_i is the end of grown edge i with
/// the larger depth behind the line of edge j; d_ij its distance to the
/// segment j (by sampling the segment densely, then refining).
fn lemma3(lines: &[GrownEdge; 3]) -> [[Real; 3]; 3] {
    let seg = |l: &GrownEdge| (l.point(l.eta_min), l.point(l.eta_max));
    let mut d = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            if i == j {
                continue;
            }
            let (a0, a1) = seg(&lines[i]);
            let depth = |p: &Point2| lines[j].normal.dot(&p.coords) - lines[j].offset;
            let a = if depth(&a0) >= depth(&a1) { a0 } else { a1 };
            let (b0, b1) = seg(&lines[j]);
            let mut best = Real::INFINITY;
            for k in 0..=2000 {
                let p = b0 + (b1 - b0) * (k as Real / 2000.0);
                best = best.min((p - a).norm());
            }
            // Exact foot if inside.
            let e = b1 - b0;
            let u = ((a - b0).dot(&e) / e.norm_squared()).clamp(0.0, 1.0);
            best = best.min((b0 + e * u - a).norm());
            d[i][j] = best;
        }
    }
    d
}

/// Largest ρ at concurrency point `c` by the direct definition: touching
/// points = feet of `c` on the edge lines (inside the edges), discs of
/// radius ρ outside each edge, farthest points of each pair at most R_ij.
fn direct_radius(lines: &[GrownEdge; 3], d: &[[Real; 3]; 3], c: &Point2) -> Option<Real> {
    let mut feet = [Point2::origin(); 3];
    for i in 0..3 {
        let l = &lines[i];
        let h = l.normal.dot(&c.coords) - l.offset;
        if h < 0.0 {
            return None;
        }
        let f = c - l.normal * h;
        let eta = l.direction.dot(&f.coords);
        if eta < l.eta_min || eta > l.eta_max {
            return None;
        }
        feet[i] = f;
    }
    let fits = |rho: Real| {
        [(0, 1), (1, 2), (2, 0)].iter().all(|&(i, j)| {
            let ui = feet[i] - lines[i].normal * rho;
            let uj = feet[j] - lines[j].normal * rho;
            (ui - uj).norm() + 2.0 * rho <= d[i][j].min(d[j][i])
        })
    };
    if !fits(0.0) {
        return None;
    }
    let (mut lo, mut hi) = (0.0, 1e4);
    for _ in 0..80 {
        let m = 0.5 * (lo + hi);
        if fits(m) {
            lo = m;
        } else {
            hi = m;
        }
    }
    Some(lo)
}

/// Direct search: a grid over the polygon, then a shrinking pattern search
/// from the best few cells.
fn search(poly: &ConvexPolygon, lines: &[GrownEdge; 3]) -> Option<(Real, Point2)> {
    let d = lemma3(lines);
    let vs = poly.vertices();
    let (mut lo, mut hi) = (vs[0], vs[0]);
    for v in vs {
        lo = Point2::new(lo.x.min(v.x), lo.y.min(v.y));
        hi = Point2::new(hi.x.max(v.x), hi.y.max(v.y));
    }
    let n = 150;
    let mut cells: Vec<(Real, Point2)> = Vec::new();
    for a in 0..=n {
        for b in 0..=n {
            let c = Point2::new(
                lo.x + (hi.x - lo.x) * a as Real / n as Real,
                lo.y + (hi.y - lo.y) * b as Real / n as Real,
            );
            if let Some(r) = direct_radius(lines, &d, &c) {
                cells.push((r, c));
            }
        }
    }
    cells.sort_by(|x, y| y.0.total_cmp(&x.0));
    let mut best: Option<(Real, Point2)> = None;
    // A pattern search along random directions: the feasible region can be
    // a thin sliver along an edge-end or inner-side constraint, so a fixed
    // direction set stalls; shrink the step only after many failed rounds.
    let mut rng = SplitMix64::new(99);
    for &(r0, c0) in cells.iter().take(8) {
        let (mut r, mut c) = (r0, c0);
        let mut h = (hi.x - lo.x).max(hi.y - lo.y) / n as Real;
        let mut fails = 0;
        while h > 1e-12 {
            let mut moved = false;
            for _ in 0..24 {
                let a = rng.uniform(0.0, std::f64::consts::TAU);
                let cand = c + Vector2::new(a.cos(), a.sin()) * (h * rng.uniform(0.1, 1.0));
                if let Some(rc) = direct_radius(lines, &d, &cand) {
                    if rc > r {
                        r = rc;
                        c = cand;
                        moved = true;
                    }
                }
            }
            if moved {
                fails = 0;
            } else {
                fails += 1;
                if fails >= 6 {
                    h *= 0.5;
                    fails = 0;
                }
            }
        }
        if best.is_none_or(|b| r > b.0) {
            best = Some((r, c));
        }
    }
    best
}

#[test]
fn double_contact_radius_matches_direct_search() {
    let mut rng = SplitMix64::new(61);
    let mut shapes = vec![
        equilateral_triangle(125.0),
        irregular_pentagon(100.0),
        irregular_quadrilateral(100.0),
    ];
    for k in 0..24 {
        shapes.push(random_polygon(&mut rng, if k % 2 == 0 { 3 } else { 5 }));
    }
    let (mut checked, mut triple, mut not_kkt, mut matched) = (0, 0, 0, 0);
    for poly in &shapes {
        let radius = rng.uniform(2.0, 12.0);
        for t in all_micads(poly, radius) {
            let Ok(m) = t.micad else { continue };
            if m.case == MicadCase::Triple {
                triple += 1;
                let found = search(poly, &m.lines);
                eprintln!(
                    "TRIPLE {:?} n={} ρ {:.6} search {:?}",
                    m.edges,
                    poly.len(),
                    m.radius,
                    found.map(|f| f.0)
                );
                continue;
            }
            let (r, c) = search(poly, &m.lines).expect("the MICaD centre is feasible");
            checked += 1;
            if !m.lemma5_root {
                not_kkt += 1;
            }
            eprintln!(
                "{:?} n={} formula {:.9} search {:.9} kkt {} c {:?} vs {:?}",
                m.edges,
                poly.len(),
                m.radius,
                r,
                m.lemma5_root,
                m.concurrency,
                c
            );
            // The formula's placement is feasible by the direct definition
            // (its radius fits at its concurrency point) ...
            let at = direct_radius(&m.lines, &lemma3(&m.lines), &m.concurrency)
                .expect("the formula's concurrency point is valid");
            assert!(
                (at - m.radius).abs() <= 1e-7 * (1.0 + at),
                "edges {:?}: formula {} but {} fits at its centre",
                m.edges,
                m.radius,
                at
            );
            // ... and the search finds nothing larger (it may stop short
            // where the feasible region is a thin sliver).
            assert!(
                r <= m.radius + 1e-7 * (1.0 + r),
                "edges {:?}: formula {} vs search {}",
                m.edges,
                m.radius,
                r
            );
            if (r - m.radius).abs() <= 1e-6 * (1.0 + r) {
                matched += 1;
            }
        }
    }
    eprintln!("checked {checked}, matched {matched}, triple {triple}, not kkt {not_kkt}");
    assert!(checked > 20);
    assert!(matched * 10 >= checked * 9, "{matched} of {checked}");
}

fn flood_params(m: &Micad, cells: Real) -> FloodParams {
    let arm = m
        .centers
        .iter()
        .map(|c| c.coords.norm() + m.radius)
        .fold(0.0, Real::max);
    let h = m.radius / cells;
    FloodParams {
        cell: h,
        dtheta: (h / arm).min(0.01),
        bound: 4.0 * m.polygon.diameter(),
        max_cells: 20_000_000,
    }
}

/// A uniform point of the disc (centre, radius).
fn in_disc(rng: &mut SplitMix64, c: &Point2, r: Real) -> Point2 {
    let a = rng.uniform(0.0, std::f64::consts::TAU);
    let s = r * rng.next_f64().sqrt();
    c + Vector2::new(a.cos(), a.sin()) * s
}

#[test]
fn robots_inside_micads_cage_the_polygon() {
    let mut rng = SplitMix64::new(7);
    let mut shapes = vec![
        (equilateral_triangle(125.0), 31.0),
        (irregular_pentagon(100.0), 8.0),
    ];
    for k in 0..3 {
        shapes.push((random_polygon(&mut rng, 3 + k % 3), rng.uniform(3.0, 10.0)));
    }
    let mut n = 0;
    for (poly, radius) in &shapes {
        for t in all_micads(poly, *radius).into_iter().take(2) {
            let Ok(m) = t.micad else { continue };
            let pose = Pose2::new(
                rng.uniform(-20.0, 20.0),
                rng.uniform(-20.0, 20.0),
                rng.uniform(-3.0, 3.0),
            );
            for trial in 1..3 {
                // Robots in the discs shrunk to 85% (the last trial on that rim, far
                // out): at the rim itself the cage is critical and the
                // over-approximating flood fill needs a finer grid than a
                // test can afford (it leaks through the closing gap).
                let q: [Point2; 3] = std::array::from_fn(|i| {
                    let (c, r) = m.disc_at(&pose, i);
                    if trial == 2 {
                        let out = pose.apply_vector(&(-m.lines[i].normal));
                        let side = ics_core::math::perp(&out) * rng.uniform(-0.7, 0.7);
                        c + (out + side).normalize() * r * 0.85
                    } else {
                        in_disc(&mut rng, &c, 0.85 * r)
                    }
                });
                for geo in [
                    Geometry::Model { lines: m.lines },
                    Geometry::True {
                        polygon: poly.clone(),
                        radius: *radius,
                    },
                ] {
                    let res = flood_fill(
                        &geo,
                        &q,
                        &pose,
                        FloodMode::Possible,
                        &flood_params(&m, 16.0),
                    );
                    assert!(
                        matches!(res, FloodResult::Bounded { .. }),
                        "trial {trial} {:?} {:?} {:?} ρ {}: {res:?}",
                        poly.vertices(),
                        m.edges,
                        m.case,
                        m.radius
                    );
                    n += 1;
                }
            }
        }
    }
    assert!(n >= 16, "{n}");
}

#[test]
fn bigger_discs_let_the_polygon_escape() {
    // Negative control: discs twice as large, robots pulled out to their
    // far rims, and the same flood fill (under-approximated) finds an escape.
    let tri = equilateral_triangle(125.0);
    let m = micad(&tri, 31.0, [0, 1, 2]).unwrap();
    let pose = Pose2::identity();
    let q: [Point2; 3] =
        std::array::from_fn(|i| m.immobilizing[i] - m.lines[i].normal * (6.0 * m.radius));
    let start = {
        let a = ics_robots::cage::free_triangle(&m.lines, &q, 0.0).unwrap();
        Pose2 {
            theta: 0.0,
            translation: (a[0].coords + a[1].coords + a[2].coords) / 3.0,
        }
    };
    let res = flood_fill(
        &Geometry::Model { lines: m.lines },
        &q,
        &start,
        FloodMode::Definite,
        &flood_params(&m, 10.0),
    );
    assert!(matches!(res, FloodResult::Escaped { .. }), "{res:?}");
    let _ = pose;
}

/// The triple-contact fallback (6.2), whose justification in the thesis is
/// informal: robots inside its discs (radius δ/4 around the immobilizing
/// placement) keep the polygon caged too.
#[test]
fn triple_contact_discs_cage_the_polygon() {
    let mut rng = SplitMix64::new(61);
    let mut found = 0;
    for k in 0..40 {
        if found >= 4 {
            break;
        }
        let poly = random_polygon(&mut rng, if k % 2 == 0 { 3 } else { 5 });
        let radius = rng.uniform(2.0, 12.0);
        for t in all_micads(&poly, radius) {
            let Ok(m) = t.micad else { continue };
            if m.case != MicadCase::Triple || m.radius < 1e-3 * poly.diameter() {
                continue;
            }
            found += 1;
            let pose = Pose2::identity();
            for _ in 0..2 {
                let q: [Point2; 3] = std::array::from_fn(|i| {
                    let (c, r) = m.disc_at(&pose, i);
                    in_disc(&mut rng, &c, 0.85 * r)
                });
                let res = flood_fill(
                    &Geometry::Model { lines: m.lines },
                    &q,
                    &pose,
                    FloodMode::Possible,
                    &flood_params(&m, 12.0),
                );
                assert!(
                    matches!(res, FloodResult::Bounded { .. }),
                    "{:?} ρ {}: {res:?}",
                    m.edges,
                    m.radius
                );
            }
            break;
        }
    }
    assert!(found >= 2, "{found} triple-contact cases");
}
