//! The linear-time convexity test of `ConvexPolyhedron::new` (local tests
//! at edges and vertices plus topology) against the direct definition:
//! every vertex on the inner side of every face plane.

use ics_core::geometry::{convex_hull3, ConvexPolyhedron};
use ics_core::math::{Point3, Vector3};
use ics_core::rng::SplitMix64;
use ics_core::{GeometryError, Tolerances};

/// The smallest signed distance of any vertex from any face plane, with
/// the face normals computed from the faces (inward for a CCW loop).
fn direct_min_distance(v: &[Point3], faces: &[Vec<usize>]) -> f64 {
    let mut worst = f64::INFINITY;
    for f in faces {
        let a = v[f[0]];
        let n = -(v[f[1]] - a).cross(&(v[f[2]] - a)).normalize();
        for (i, p) in v.iter().enumerate() {
            if !f.contains(&i) {
                worst = worst.min(n.dot(&(p - a)));
            }
        }
    }
    worst
}

fn random_sphere_points(rng: &mut SplitMix64, n: usize) -> Vec<Point3> {
    (0..n)
        .map(|_| {
            let z = rng.uniform(-1.0, 1.0);
            let t = rng.uniform(0.0, std::f64::consts::TAU);
            let r = (1.0 - z * z).sqrt();
            Point3::new(r * t.cos(), r * t.sin(), z) * rng.uniform(2.0, 3.0)
        })
        .collect()
}

#[test]
fn local_convexity_agrees_with_the_direct_test_on_random_meshes() {
    let tol = Tolerances::default();
    let mut rng = SplitMix64::new(20261215);
    let (mut convex, mut dented, mut skipped) = (0, 0, 0);
    for _ in 0..400 {
        let n = 8 + (rng.next_u64() % 40) as usize;
        let pts = random_sphere_points(&mut rng, n);
        let Ok(hull) = convex_hull3(&pts, &tol) else {
            continue;
        };
        // Triangulate the hull's faces (fans) so that moving one vertex
        // keeps every face planar.
        let mut faces: Vec<Vec<usize>> = Vec::new();
        for f in hull.faces() {
            for k in 1..f.len() - 1 {
                faces.push(vec![f[0], f[k], f[k + 1]]);
            }
        }
        let mut v = hull.vertices().to_vec();
        // Move one vertex along its direction from the centroid: inward
        // makes a dent (or not), outward keeps or breaks convexity.
        let c = hull.centroid();
        let i = (rng.next_u64() % v.len() as u64) as usize;
        let factor = rng.uniform(0.3, 1.4);
        v[i] = c + (v[i] - c) * factor;
        let scale = 6.0;
        let lt = tol.length * scale;
        let d = direct_min_distance(&v, &faces);
        if d.abs() < 1e3 * lt {
            skipped += 1;
            continue; // too close to the boundary to call
        }
        let r = ConvexPolyhedron::new(v.clone(), faces.clone(), &tol);
        if d > 0.0 {
            // Convex as a triangulation; it may still have coplanar
            // neighbours only by accident (probability zero here).
            assert!(r.is_ok(), "direct test says convex, local test says {r:?}");
            convex += 1;
        } else {
            assert!(
                matches!(
                    r,
                    Err(GeometryError::NonConvex { .. })
                        | Err(GeometryError::NotConvexSurface { .. })
                ),
                "direct test says not convex (min distance {d}), local test says {r:?}"
            );
            dented += 1;
        }
    }
    assert!(
        convex > 50 && dented > 50,
        "convex {convex}, dented {dented}, skipped {skipped}"
    );
}

#[test]
fn a_doubly_wound_vertex_is_rejected() {
    // An octahedron whose top vertex's fan winds twice cannot be built as a
    // closed manifold with convex edges; a torus-like surface is caught by
    // the Euler characteristic. Here: two tetrahedra sharing no edge form
    // two components.
    let tol = Tolerances::default();
    let mut v: Vec<Point3> = vec![
        Point3::new(0.0, 0.0, 0.0),
        Point3::new(1.0, 0.0, 0.0),
        Point3::new(0.0, 1.0, 0.0),
        Point3::new(0.0, 0.0, 1.0),
    ];
    let mut faces = vec![vec![0, 2, 1], vec![0, 1, 3], vec![1, 2, 3], vec![2, 0, 3]];
    let off = Vector3::new(5.0, 0.0, 0.0);
    for k in 0..4 {
        v.push(v[k] + off);
    }
    for f in faces.clone() {
        faces.push(f.iter().map(|i| i + 4).collect());
    }
    let r = ConvexPolyhedron::new(v, faces, &tol);
    assert!(
        matches!(
            r,
            Err(GeometryError::NonConvex { .. }) | Err(GeometryError::NotConvexSurface { .. })
        ),
        "{r:?}"
    );
}

#[test]
fn parts_at_every_scale_are_accepted() {
    let tol = Tolerances::default();
    for s in [1e-60, 2e-5, 1e-3, 1.0, 25.0, 1e6, 2e60] {
        let t = ics_core::shapes::regular_tetrahedron(1.0);
        let v: Vec<Point3> = t.vertices().iter().map(|p| p * s).collect();
        let t = ConvexPolyhedron::new(v, t.faces().to_vec(), &tol)
            .unwrap_or_else(|e| panic!("edge {s}: {e:?}"));
        let again = ConvexPolyhedron::new(t.vertices().to_vec(), t.faces().to_vec(), &tol);
        assert!(again.is_ok(), "edge {s}: {again:?}");
    }
}

#[test]
fn coordinates_outside_the_range_are_refused_by_name() {
    let tol = Tolerances::default();
    let t = ics_core::shapes::regular_tetrahedron(1.0);
    for s in [2e100, 1e-80] {
        let v: Vec<Point3> = t.vertices().iter().map(|p| p * s).collect();
        let r = ConvexPolyhedron::new(v, t.faces().to_vec(), &tol);
        assert!(
            matches!(
                r,
                Err(GeometryError::OutOfRange { .. }) | Err(GeometryError::SizeOutOfRange { .. })
            ),
            "edge {s}: {r:?}"
        );
    }
}
