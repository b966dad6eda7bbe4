//! Fixture enumeration: every fixture re-verified independently, the
//! pruning modes agree, brute-force motion probes, rigid-motion
//! invariance, thread-count independence, and solver completeness on
//! real candidates.

use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Matrix3, Point2, Point3, Pose3, Real, Vector3};
use ics_core::rng::SplitMix64;
use ics_core::shapes;
use ics_fixture::assignment::assignments;
use ics_fixture::candidates::{Candidate, CandidateScan, Grid};
use ics_fixture::enumerate::pose_problem;
use ics_fixture::pose::solve_pose;
use ics_fixture::system::reference_solutions;
use ics_fixture::verify::{probe_motions, reciprocal_twists, second_order_gap, verify_fixture};
use ics_fixture::*;
use proptest::prelude::*;

fn key(f: &Fixture) -> (FixtureType, [usize; 4], [Locator; 4], i64) {
    (
        f.kind,
        f.faces,
        f.locators,
        (f.plate_separation * 1e6).round() as i64,
    )
}

fn small() -> FixtureParams {
    FixtureParams {
        grid: 3,
        heights: 2,
        ..FixtureParams::default()
    }
}

#[test]
fn pruning_modes_give_identical_fixture_sets() {
    let part = shapes::builtin_tetrahedron();
    let p = small();
    let sets: Vec<FixtureSet> = Pruning::ALL
        .iter()
        .map(|&m| all_fixtures(&part, &p, TypeSelection::Both, m).unwrap())
        .collect();
    let keys: Vec<Vec<_>> = sets
        .iter()
        .map(|s| s.fixtures.iter().map(key).collect())
        .collect();
    assert!(!keys[0].is_empty());
    // Same fixtures, in the same order (all modes scan in the same order).
    assert_eq!(keys[0], keys[1], "N vs S");
    assert_eq!(keys[1], keys[2], "S vs P+S");
    let c = sets[0].counts;
    assert_eq!(c.systems_solved, c.candidates_none);
    assert!(c.candidates_shells <= c.candidates_none);
    assert!(c.candidates_full <= c.candidates_shells);
    for s in &sets[1..] {
        assert_eq!(s.counts.candidates_none, c.candidates_none);
        assert_eq!(s.counts.candidates_shells, c.candidates_shells);
        assert_eq!(s.counts.candidates_full, c.candidates_full);
    }
}

#[test]
fn pruning_modes_agree_on_the_decahedron() {
    let part = shapes::builtin_decahedron();
    let p = FixtureParams {
        grid: 2,
        heights: 2,
        ..FixtureParams::default()
    };
    let a: Vec<_> = all_fixtures(&part, &p, TypeSelection::Both, Pruning::None)
        .unwrap()
        .fixtures
        .iter()
        .map(key)
        .collect();
    let b: Vec<_> = all_fixtures(&part, &p, TypeSelection::Both, Pruning::Full)
        .unwrap()
        .fixtures
        .iter()
        .map(key)
        .collect();
    assert!(!a.is_empty());
    assert_eq!(a, b);
}

#[test]
fn every_fixture_verifies_and_resists_sampled_motions() {
    let part = shapes::builtin_tetrahedron();
    let p = FixtureParams {
        grid: 3,
        heights: 4,
        ..FixtureParams::default()
    };
    let set = all_fixtures(&part, &p, TypeSelection::Both, Pruning::Full).unwrap();
    assert!(set.fixtures.len() > 1000, "{} fixtures", set.fixtures.len());
    assert!(set.fixtures.iter().any(|f| f.kind == FixtureType::I));
    assert!(set.fixtures.iter().any(|f| f.kind == FixtureType::II));
    for f in &set.fixtures {
        verify_fixture(&part, &p, f)
            .unwrap_or_else(|e| panic!("{:?} {:?}: {e}", f.faces, f.locators));
        assert!(f.residual < 1e-9);
        assert!((f.equilibrium_weights.iter().sum::<Real>() - 1.0).abs() < 1e-12);
    }
    // Brute-force second-order immobility on a spread of fixtures: along
    // every sampled twist tangent to the contacts, the weighted
    // second-order gap of the actual distances is negative.
    let step = (set.fixtures.len() / 60).max(1);
    for f in set.fixtures.iter().step_by(step) {
        let g = probe_motions(&part, f, p.locator_radius, 64, 1e-4);
        assert!(
            g < 0.0,
            "free motion found for {:?} {:?}: gap {g:e}",
            f.faces,
            f.locators
        );
    }
}

/// The probe measures what eq. (3.2) predicts: along a reciprocal twist
/// `(v, ω)`, the weighted second-order gap of the actual distances equals
/// `ωᵀ K ω / 2`, on real fixtures and on random equilibria of random
/// tetrahedra (where it is always negative: see docs/theory.md).
#[test]
fn probe_matches_the_curvature_form() {
    let part = shapes::builtin_tetrahedron();
    let p = small();
    let set = all_fixtures(&part, &p, TypeSelection::Both, Pruning::Full).unwrap();
    let mut rng = SplitMix64::new(5);
    let mut checked = 0;
    for f in set
        .fixtures
        .iter()
        .step_by((set.fixtures.len() / 30).max(1))
    {
        let normals: Vec<Vector3> = (0..4)
            .map(|i| f.pose.rotation * part.normal(f.faces[i]))
            .collect();
        let sc: Vec<ics_core::mobility::SphereContact> = (0..4)
            .map(|i| ics_core::mobility::SphereContact {
                point: f.contacts[i],
                normal: normals[i],
                radius: p.locator_radius,
            })
            .collect();
        let k = ics_core::mobility::curvature_matrix3(&sc, &f.equilibrium_weights);
        let basis = reciprocal_twists(&part, f);
        for _ in 0..4 {
            let th = rng.uniform(0.0, std::f64::consts::PI);
            let xi: [Real; 6] =
                std::array::from_fn(|j| th.cos() * basis[0][j] + th.sin() * basis[1][j]);
            let w = Vector3::new(xi[3], xi[4], xi[5]);
            let predicted = 0.5 * (w.transpose() * k * w)[(0, 0)];
            let measured = second_order_gap(&part, f, p.locator_radius, &xi, 1e-4);
            assert!(
                (measured - predicted).abs() < 1e-4 * (1.0 + predicted.abs()),
                "measured {measured} predicted {predicted}"
            );
            assert!(measured < 0.0);
            checked += 1;
        }
    }
    assert!(checked >= 60);
}

/// An observation the enumeration relies on only for speed, checked here:
/// four point (or spherical) contacts in essential equilibrium on the
/// faces of a convex polyhedron give a negative definite `K`, so step 5's
/// immobility test never rejects a physical pose. Random tetrahedra
/// (flat ones included) with random interior equilibria; the brute-force
/// probe confirms a sample.
#[test]
fn equilibria_on_four_faces_are_always_immobile() {
    let mut rng = SplitMix64::new(1);
    let mut tested = 0;
    while tested < 2000 {
        let flat = rng.uniform(0.05, 3.0);
        let pts: Vec<Point3> = (0..4)
            .map(|_| {
                Point3::new(
                    rng.uniform(-3.0, 3.0),
                    rng.uniform(-3.0, 3.0),
                    rng.uniform(-flat, flat),
                )
            })
            .collect();
        let Ok(part) = ics_core::geometry::convex_hull3(&pts, &ics_core::Tolerances::default())
        else {
            continue;
        };
        if part.face_count() != 4 {
            continue;
        }
        let faces = [0, 1, 2, 3];
        let n = faces.map(|f| part.normal(f));
        let Some(lambda) = ics_fixture::faces::equilibrium_weights(&n, 1e-9) else {
            continue;
        };
        let lp = ics_fixture::faces::equilibrium_polytope(&part, &faces, &lambda, 0.0);
        // A random convex combination of random vertices of the polytope.
        let mut x = [0.0; 8];
        let mut wsum = 0.0;
        for _ in 0..10 {
            let mut l2 = lp.clone();
            l2.maximize((0..8).map(|_| rng.normal()).collect());
            if let Some(v) = l2.solve().point() {
                let w = rng.uniform(0.1, 1.0);
                x.iter_mut().zip(v).for_each(|(a, b)| *a += w * b);
                wsum += w;
            }
        }
        if wsum == 0.0 {
            continue;
        }
        x.iter_mut().for_each(|a| *a /= wsum);
        let contacts: [Point3; 4] = std::array::from_fn(|i| {
            part.face_frame(i)
                .to_world(&Point2::new(x[2 * i], x[2 * i + 1]))
        });
        let sc: Vec<ics_core::mobility::SphereContact> = (0..4)
            .map(|i| ics_core::mobility::SphereContact {
                point: contacts[i],
                normal: n[i],
                radius: 0.0,
            })
            .collect();
        let k = ics_core::mobility::curvature_matrix3(&sc, &lambda);
        assert!(
            k.symmetric_eigenvalues().max() < 0.0,
            "K not negative definite: {k}"
        );
        if tested % 100 == 0 {
            let f = Fixture {
                kind: FixtureType::II,
                faces,
                locators: [Locator {
                    plate: 1,
                    cell: [0, 0],
                    height: 0,
                }; 4],
                locator_centers: contacts,
                plate_separation: 1.0,
                pose: Pose3::identity(),
                contacts,
                equilibrium_weights: lambda,
                immobility_margin: 0.0,
                stable: false,
                residual: 0.0,
            };
            let interior = (0..4).all(|i| {
                part.face_polygon(i)
                    .signed_distance(&Point2::new(x[2 * i], x[2 * i + 1]))
                    < -1e-2
            });
            if interior {
                assert!(probe_motions(&part, &f, 0.0, 32, 1e-5) < 0.0);
            }
        }
        tested += 1;
    }
}

#[test]
fn output_does_not_depend_on_the_number_of_threads() {
    let part = shapes::builtin_tetrahedron();
    let p = small();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| all_fixtures(&part, &p, TypeSelection::Both, Pruning::Full).unwrap())
    };
    let a = run(1);
    let b = run(2);
    assert_eq!(a, b);
}

#[test]
fn solver_finds_every_pose_of_real_candidates() {
    // Real enumeration candidates of the (irregular) decahedron, solved by
    // the eigen method and by the thesis's degree-64 system with homotopy
    // continuation.
    let part = shapes::builtin_decahedron();
    let p = FixtureParams {
        grid: 3,
        heights: 3,
        ..FixtureParams::default()
    };
    let (_, asg) = assignments(&part, &p, TypeSelection::Both);
    let mut rng = SplitMix64::new(77);
    let (mut clean, mut singular, mut poses) = (0, 0, 0);
    // Candidates whose holes are collinear put the four centres in one
    // vertical plane for every δ: the distance equations (3.7) then
    // describe a flat tetrahedron, and the reference degenerates.
    let flat = |c: &Candidate| {
        let q: Vec<(i64, i64)> = c.locators.iter().map(|l| (l.cell[0], l.cell[1])).collect();
        (1..4).all(|i| {
            (1..4).all(|j| {
                (q[i].0 - q[0].0) * (q[j].1 - q[0].1) == (q[i].1 - q[0].1) * (q[j].0 - q[0].0)
            })
        })
    };
    for a in asg.iter().step_by((asg.len() / 20).max(1)).take(20) {
        let scan = CandidateScan {
            kind: a.kind,
            grid: Grid::new(&p),
            ranges: a.ranges(Pruning::Shells),
            eps: 1e-9,
        };
        let mut cands = Vec::new();
        for l2 in scan.second_locators() {
            scan.for_each(l2, &mut |c| cands.push(*c));
        }
        if cands.is_empty() {
            continue;
        }
        for _ in 0..3 {
            let c = cands[(rng.next_u64() % cands.len() as u64) as usize];
            let prob = pose_problem(a, &c);
            let eig = solve_pose(&prob);
            assert!(eig.iter().all(|s| s.residual < 1e-9));
            if flat(&c) {
                continue;
            }
            let reference = reference_solutions(&prob, 3);
            // Every regular real proper solution of the reference is found.
            for s in &reference.proper_real {
                assert!(
                    eig.iter()
                        .any(|e| (e.delta - s.delta).abs() < 1e-6 * (1.0 + s.delta.abs())),
                    "{:?} {:?}: pose at δ = {} missed ({:?})",
                    a.faces,
                    c.locators,
                    s.delta,
                    eig.iter().map(|e| e.delta).collect::<Vec<_>>()
                );
            }
            if reference.failed == 0 && reference.finite == 8 {
                // Complete reference: the same number of real poses.
                assert_eq!(
                    eig.len(),
                    reference.proper_real.len(),
                    "{:?} {:?}",
                    a.faces,
                    c.locators
                );
                clean += 1;
            } else {
                singular += 1;
            }
            poses += eig.len();
        }
    }
    assert!(
        clean >= 30,
        "{clean} complete references ({singular} singular)"
    );
    assert!(poses > 0);
}

fn rotated(part: &ConvexPolyhedron, r: &Matrix3, t: &Vector3) -> ConvexPolyhedron {
    part.transformed(r, t)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 6, .. ProptestConfig::default() })]
    /// Moving the part in its own frame changes only the poses: the same
    /// faces, locators and plate separations.
    #[test]
    fn rigid_motion_of_the_part_leaves_fixtures_unchanged(ax in -1.0..1.0f64, ay in -1.0..1.0f64, az in -1.0..1.0f64, tx in -3.0..3.0f64, ty in -3.0..3.0f64) {
        let part = shapes::builtin_tetrahedron();
        let q = nalgebra::Rotation3::from_scaled_axis(Vector3::new(ax, ay, az) * 2.0).into_inner();
        let t = Vector3::new(tx, ty, 0.5);
        let moved = rotated(&part, &q, &t);
        let p = FixtureParams { grid: 2, heights: 3, ..FixtureParams::default() };
        let a = all_fixtures(&part, &p, TypeSelection::Both, Pruning::Full).unwrap();
        let b = all_fixtures(&moved, &p, TypeSelection::Both, Pruning::Full).unwrap();
        let mut ka: Vec<_> = a.fixtures.iter().map(key).collect();
        let mut kb: Vec<_> = b.fixtures.iter().map(key).collect();
        ka.sort();
        kb.sort();
        prop_assert!(!ka.is_empty());
        prop_assert_eq!(ka, kb);
        // Poses compose: R' = R qᵀ.
        for (fa, fb) in a.fixtures.iter().zip(&b.fixtures) {
            if key(fa) == key(fb) {
                prop_assert!((fb.pose.rotation * q - fa.pose.rotation).amax() < 1e-6);
            }
        }
    }
}
