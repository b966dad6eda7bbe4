//! Grasp enumeration (§4.3): every grasp re-verified independently, the
//! three pruning modes equal, a hand-checked tetrahedron grasp.

use ics_core::geometry::{convex_hull3, ConvexPolyhedron};
use ics_core::math::{Matrix3, Point3, Real, Vector3};
use ics_core::rng::SplitMix64;
use ics_core::{shapes, Tolerances};
use ics_gripper::{enumerate_grasps, verify_grasp, Grasp, GripperParams, Pruning};
use proptest::prelude::*;

fn run(part: &ConvexPolyhedron, p: &GripperParams, mode: Pruning) -> Vec<Grasp> {
    enumerate_grasps(part, p, mode, &|_| {})
        .expect("valid parameters")
        .grasps
}

/// The checks the issue lists, done here from the 3D geometry only.
fn check_all(part: &ConvexPolyhedron, grasps: &[Grasp], p: &GripperParams) {
    let scale = part.diameter();
    for g in grasps {
        let placed = part.placed(&g.pose);
        for i in 0..3 {
            let f = g.pin_faces[i];
            // Contacts lie inside their faces to within 1e-9.
            let c = g.contacts[i];
            assert!(
                placed.plane(f).signed_distance(&c).abs() < 1e-9 * scale,
                "contact off plane"
            );
            assert!(
                placed.face_contains(f, &c, 1e-9 * scale),
                "contact outside face {f}: {g:?}"
            );
            // No pin penetrates the part.
            let d = placed.signed_distance(&g.pin_tips[i]);
            assert!(
                d >= p.pin_radius - 1e-9 * scale,
                "pin penetrates: distance {d}"
            );
            // Tip clear of the bottom plate.
            assert!(g.pin_tips[i].z >= p.pin_radius - 1e-9);
        }
        // Resting on the bottom face.
        for v in placed.face_vertices(g.bottom_face) {
            assert!(v.z.abs() < 1e-9 * scale);
        }
        for v in placed.vertices() {
            assert!(v.z >= -1e-9 * scale);
        }
        // Equilibrium weights: positive on the pins, non-negative on the
        // bottom vertices, summing to 1, balancing the wrenches.
        let w = &g.equilibrium_weights;
        assert_eq!(w.len(), 3 + part.face(g.bottom_face).len());
        assert!((w.iter().sum::<Real>() - 1.0).abs() < 1e-9);
        assert!(w[..3].iter().all(|x| *x > 0.0));
        assert!(w[3..].iter().all(|x| *x >= 0.0));
        let mut f = Vector3::zeros();
        let mut t = Vector3::zeros();
        for i in 0..3 {
            let n = placed.normal(g.pin_faces[i]);
            f += n * w[i];
            t += g.contacts[i].coords.cross(&n) * w[i];
        }
        for (k, v) in placed.face_vertices(g.bottom_face).iter().enumerate() {
            f += Vector3::z() * w[3 + k];
            t += v.coords.cross(&Vector3::z()) * w[3 + k];
        }
        assert!(
            f.norm() < 1e-9 && t.norm() < 1e-8 * scale,
            "not in equilibrium: {f} {t}"
        );
        // K negative definite: nᵀKn < 0 (the plate blocks the other
        // rotations), recomputed from the contacts (eq. 4.6).
        let v = verify_grasp(part, g, p);
        assert!(
            v.margin < 0.0 && (v.margin + g.immobility_margin).abs() < 1e-9,
            "{v:?} vs {}",
            g.immobility_margin
        );
        assert!(v.ok(1e-8 * scale), "{v:?}");
        // One pin per hole; the prototype fits the plate.
        let cells = g.cells();
        assert!(cells[0] != cells[1] && cells[0] != cells[2] && cells[1] != cells[2]);
        for a in 0..2 {
            let vals = [cells[0][a], cells[1][a], cells[2][a]];
            assert!(vals.iter().max().unwrap() - vals.iter().min().unwrap() < p.grid as i64);
        }
        let hs = [g.pins[0][2], g.pins[1][2], g.pins[2][2]];
        assert!(hs.iter().max().unwrap() - hs.iter().min().unwrap() < p.heights as i64);
        assert_eq!(g.pins[0], [0, 0, 0]);
        assert!(g.pin_faces[0] < g.pin_faces[1] && g.pin_faces[1] < g.pin_faces[2]);
    }
}

#[test]
fn builtin_grasps_verify() {
    let p = GripperParams::default();
    for part in [
        shapes::builtin_tetrahedron(),
        shapes::builtin_decahedron(),
        shapes::builtin_cube(),
    ] {
        let g = run(&part, &p, Pruning::Full);
        check_all(&part, &g, &p);
    }
    let g = run(&shapes::builtin_tetrahedron(), &p, Pruning::Full);
    assert_eq!(g.len(), 3312);
    // The cube has no grasp: its side faces are vertical (n · n_i = 0).
    assert!(run(&shapes::builtin_cube(), &p, Pruning::Full).is_empty());
}

/// A regular tetrahedron (edge a = 2.5) on face 0; pins on faces 1, 2, 3 at
/// cells (0,0), (−1,0), (1,0) with heights 0, 1, 1 (step 1, radius 0.25).
///
/// By hand: the upper faces have inward normals (a_i, b_i, −1)/3 with
/// (a_i, b_i) = −2√2 (cos φ_i, sin φ_i), φ = 60°, 180°, 300°; μ_i = 1,
/// l_i = 3, M = 1/4; the grown planes pass at height c = a√(2/3) + 3r over
/// the base centroid. Then C = (1/3) Σ (a_i q_i + b_i r_i) = −√2 and
/// S = (1/3) Σ (−b_i q_i + a_i r_i) = −√6/3, so A = √(8/3), α = −5π/6 and
/// θ₀ = α + π = π/6. B = c + (0 + 1 + 1)/3, δ₀ = B − A. Solving (4.7)
/// with the rotated gradients (0, −2√2), (√6, √2), (−√6, √2) gives x = 0,
/// y = (1 − √6)/(3√2), δ = c + 2√2 y (= δ₀), and nᵀKn = −A M.
#[test]
fn tetrahedron_grasp_checked_by_hand() {
    let a = 2.5;
    let r = 0.25;
    let p = GripperParams::default();
    let part = shapes::regular_tetrahedron(a);
    let grasps = run(&part, &p, Pruning::Full);
    let g = grasps
        .iter()
        .find(|g| g.bottom_face == 0 && g.pins == [[0, 0, 0], [-1, 0, 1], [1, 0, 1]])
        .expect("the hand-checked grasp is found");
    assert_eq!(g.pin_faces, [1, 2, 3]);
    let s2 = 2f64.sqrt();
    let s6 = 6f64.sqrt();
    let amp = (8.0f64 / 3.0).sqrt();
    let c = a * (2.0f64 / 3.0).sqrt() + 3.0 * r;
    let delta0 = c + 2.0 / 3.0 - amp;
    let y = (1.0 - s6) / (3.0 * s2);
    assert!(
        (g.theta - std::f64::consts::FRAC_PI_6).abs() < 1e-12,
        "θ₀ = {}",
        g.theta
    );
    assert!((g.jaw_separation - delta0).abs() < 1e-12);
    assert!(
        (c + 2.0 * s2 * y - delta0).abs() < 1e-12,
        "hand calculation is consistent"
    );
    assert!(g.object_xy[0].abs() < 1e-12 && (g.object_xy[1] - y).abs() < 1e-12);
    assert!((g.immobility_margin - amp / 4.0).abs() < 1e-12);
    for w in &g.equilibrium_weights[..3] {
        assert!((w - 0.25).abs() < 1e-12);
    }
    // Tips: pin 1 at z = δ₀, pins 2 and 3 one step lower.
    assert!((g.pin_tips[1].z - (delta0 - 1.0)).abs() < 1e-12);
}

fn random_polyhedron(seed: u64) -> ConvexPolyhedron {
    let mut rng = SplitMix64::new(seed);
    loop {
        let n = rng.int(5, 9) as usize;
        let pts: Vec<Point3> = (0..n)
            .map(|_| {
                let u = rng.unit3();
                let rr = rng.uniform(1.0, 1.6);
                Point3::from(Vector3::new(u.x * rr, u.y * rr, u.z * rr * 0.8))
            })
            .collect();
        if let Ok(p) = convex_hull3(&pts, &Tolerances::default()) {
            if p.face_count() >= 5 {
                return p;
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(40))]

    /// N, S and P+S return the identical set of grasps, each verified.
    #[test]
    fn pruning_modes_agree_on_random_polyhedra(seed in any::<u64>(), k in 3usize..5, h in 3usize..7, step in 0.4..1.2f64) {
        let part = random_polyhedron(seed);
        let p = GripperParams { grid: k, heights: h, height_step: step, pin_radius: 0.15, ..Default::default() };
        let none = enumerate_grasps(&part, &p, Pruning::None, &|_| {}).unwrap();
        let shells = enumerate_grasps(&part, &p, Pruning::Shells, &|_| {}).unwrap();
        let full = enumerate_grasps(&part, &p, Pruning::Full, &|_| {}).unwrap();
        prop_assert_eq!(&none.grasps, &shells.grasps);
        prop_assert_eq!(&none.grasps, &full.grasps);
        prop_assert!(shells.counts.candidates <= none.counts.candidates);
        prop_assert!(full.counts.candidates <= shells.counts.candidates);
        check_all(&part, &full.grasps, &p);
    }

    /// Moving the part rigidly does not change which grasps exist.
    #[test]
    fn rigid_motion_preserves_grasps(seed in any::<u64>(), ax in -3.0..3.0f64, ay in -3.0..3.0f64, az in -3.0..3.0f64, tx in -4.0..4.0f64) {
        let part = random_polyhedron(seed);
        let rot: Matrix3 = nalgebra::Rotation3::from_scaled_axis(Vector3::new(ax, ay, az)).into_inner();
        let moved = part.transformed(&rot, &Vector3::new(tx, -tx, 2.0 * tx));
        let p = GripperParams { grid: 4, heights: 5, pin_radius: 0.15, ..Default::default() };
        let key = |g: &Grasp| (g.bottom_face, g.pin_faces, g.pins);
        let a: Vec<_> = run(&part, &p, Pruning::Full).iter().map(key).collect();
        let b: Vec<_> = run(&moved, &p, Pruning::Full).iter().map(key).collect();
        prop_assert_eq!(a, b);
    }
}

#[test]
fn output_order_does_not_depend_on_threads() {
    let part = shapes::builtin_decahedron();
    let p = GripperParams {
        grid: 6,
        ..Default::default()
    };
    let one = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    let a = one.install(|| run(&part, &p, Pruning::Full));
    let many = rayon::ThreadPoolBuilder::new()
        .num_threads(4)
        .build()
        .unwrap();
    let b = many.install(|| run(&part, &p, Pruning::Full));
    assert!(!a.is_empty());
    assert_eq!(a, b);
}

#[test]
fn invalid_parameters_are_rejected() {
    let part = shapes::builtin_tetrahedron();
    for p in [
        GripperParams {
            grid: 1,
            ..Default::default()
        },
        GripperParams {
            heights: 0,
            ..Default::default()
        },
        GripperParams {
            pitch: -1.0,
            ..Default::default()
        },
        GripperParams {
            height_step: 0.0,
            ..Default::default()
        },
        GripperParams {
            pin_radius: f64::NAN,
            ..Default::default()
        },
    ] {
        assert!(enumerate_grasps(&part, &p, Pruning::Full, &|_| {}).is_err());
    }
}

/// The random polyhedra of the property tests do have grasps (so that the
/// equality of the pruning modes is not vacuous).
#[test]
fn random_polyhedra_have_grasps() {
    let p = GripperParams {
        grid: 4,
        heights: 5,
        height_step: 0.8,
        pin_radius: 0.15,
        ..Default::default()
    };
    let mut with = 0;
    let mut total = 0;
    for seed in 0..30 {
        let n = run(&random_polyhedron(seed), &p, Pruning::Full).len();
        total += n;
        if n > 0 {
            with += 1;
        }
    }
    assert!(
        with >= 15 && total >= 300,
        "{with} polyhedra with grasps, {total} grasps"
    );
}

/// The streamed order is the documented one: by quadruple, then by the pin
/// triple `[[0, 0, 0], pin 2, pin 3]` (column, row, height) within it.
#[test]
fn streamed_grasps_come_in_the_documented_order() {
    for (name, part) in [
        ("tetrahedron", ics_core::shapes::builtin_tetrahedron()),
        ("decahedron", ics_core::shapes::builtin_decahedron()),
    ] {
        let p = ics_gripper::GripperParams::default();
        let set =
            ics_gripper::enumerate_grasps(&part, &p, ics_gripper::Pruning::Full, &|_| {}).unwrap();
        assert!(!set.grasps.is_empty());
        for w in set.grasps.windows(2) {
            let ka = (w[0].bottom_face, w[0].pin_faces);
            let kb = (w[1].bottom_face, w[1].pin_faces);
            if ka == kb {
                assert!(
                    w[0].pins < w[1].pins,
                    "{name}: {:?} then {:?}",
                    w[0].pins,
                    w[1].pins
                );
            }
        }
    }
}
