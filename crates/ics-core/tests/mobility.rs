//! Integration tests of the mobility theory (thesis ch. 2, §3.3).

use ics_core::math::{Matrix3, Point2, Point3, Real, Vector2, Vector3};
use ics_core::mobility::{
    classify2, classify3, closure, equilibrium, stability2, stability3, Closure, DiscContact,
    Equilibrium, EscapeOrder, Mobility2, Mobility3, SphereContact,
};
use ics_core::rng::SplitMix64;
use ics_core::{shapes, Tolerances};
use proptest::prelude::*;

/// A random essential-equilibrium fixture of four spherical fingers: the
/// normals positively span R³ with weights λ, and the points satisfy the
/// torque balance Σ λ_i p_i × n_i = 0.
fn random_equilibrium_fixture(seed: u64) -> (Vec<SphereContact>, Vec<Real>) {
    let mut rng = SplitMix64::new(seed);
    let (ns, lam, ps) = ics_core::mobility::random_equilibrium(&mut rng);
    let contacts: Vec<SphereContact> = (0..4)
        .map(|i| SphereContact {
            point: Point3::from(ps[i]),
            normal: ns[i],
            radius: rng.uniform(0.0, 0.5),
        })
        .collect();
    let total: Real = lam.iter().sum();
    (contacts, lam.iter().map(|l| l / total).collect())
}

#[test]
fn random_fixtures_are_in_essential_equilibrium_with_both_outcomes() {
    let tol = Tolerances::default();
    let (mut immobile, mut mobile) = (0, 0);
    for seed in 0..1000 {
        let (c, lam) = random_equilibrium_fixture(seed);
        match classify3(&c, &tol) {
            Mobility3::SecondOrderImmobile { weights, .. } => {
                for (w, l) in weights.iter().zip(&lam) {
                    assert!((w - l).abs() < 1e-7, "weights {weights:?} vs {lam:?}");
                }
                immobile += 1;
            }
            Mobility3::Mobile { order, .. } => {
                assert_eq!(order, EscapeOrder::Second);
                mobile += 1;
            }
            m => panic!("seed {seed}: {m:?}"),
        }
    }
    assert!(
        immobile > 100 && mobile > 100,
        "immobile {immobile}, mobile {mobile}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1200))]

    /// §3.3.2: the stiffness F + S is positive definite exactly when K is
    /// negative definite.
    #[test]
    fn stability_agrees_with_second_order_test(seed in any::<u64>()) {
        let tol = Tolerances::default();
        let (c, lam) = random_equilibrium_fixture(seed);
        let k = ics_core::mobility::curvature_matrix3(&c, &lam);
        let kmax = nalgebra::SymmetricEigen::new(k).eigenvalues.max();
        // Skip the measure-zero boundary where both tests are ill-conditioned.
        prop_assume!(kmax.abs() > 1e-6);
        let immobile = classify3(&c, &tol).is_immobile();
        let stable = stability3(&c, &lam, 1e-12).is_stable();
        prop_assert_eq!(immobile, stable, "K max eigenvalue {}", kmax);
        prop_assert_eq!(immobile, kmax < 0.0);
    }

    /// A rigid motion does not change the verdict.
    #[test]
    fn rigid_motion_preserves_mobility(seed in any::<u64>(), ax in -3.0..3.0f64, ay in -3.0..3.0f64, az in -3.0..3.0f64,
                                      tx in -5.0..5.0f64, ty in -5.0..5.0f64, tz in -5.0..5.0f64) {
        let tol = Tolerances::default();
        let (c, lam) = random_equilibrium_fixture(seed);
        let kmax = nalgebra::SymmetricEigen::new(ics_core::mobility::curvature_matrix3(&c, &lam)).eigenvalues.max();
        prop_assume!(kmax.abs() > 1e-6);
        let r = nalgebra::Rotation3::from_scaled_axis(Vector3::new(ax, ay, az));
        let t = Vector3::new(tx, ty, tz);
        let moved: Vec<SphereContact> = c.iter().map(|s| SphereContact {
            point: Point3::from(r * s.point.coords + t),
            normal: r * s.normal,
            radius: s.radius,
        }).collect();
        prop_assert_eq!(classify3(&c, &tol).is_immobile(), classify3(&moved, &tol).is_immobile());
    }
}

#[test]
fn planar_stability_agrees_with_second_order_test() {
    let tol = Tolerances::default();
    let mut rng = SplitMix64::new(99);
    let mut seen = [0, 0];
    for _ in 0..1000 {
        // Three disc fingers with concurrent normals through a random point.
        let o = Point2::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        let angles = [
            rng.uniform(0.0, 2.1),
            rng.uniform(2.1, 4.2),
            rng.uniform(4.2, std::f64::consts::TAU),
        ];
        let c: Vec<DiscContact> = angles
            .iter()
            .map(|&a| {
                let n = Vector2::new(a.cos(), a.sin());
                DiscContact {
                    point: o - n * rng.uniform(-1.0, 2.0),
                    normal: n,
                    radius: rng.uniform(0.0, 0.5),
                }
            })
            .collect();
        match classify2(&c, &tol) {
            Mobility2::SecondOrderImmobile { weights, margin } => {
                assert!(margin < 0.0);
                assert!(stability2(&c, &weights, 1e-12).is_stable());
                seen[0] += 1;
            }
            Mobility2::Mobile {
                order: EscapeOrder::Second,
                ..
            } => {
                let ws: Vec<Vec<Real>> = c.iter().map(|d| d.wrench()).collect();
                let Equilibrium::InEquilibrium { weights } = equilibrium(&ws, &tol) else {
                    panic!()
                };
                assert!(!stability2(&c, &weights, 1e-12).is_stable());
                seen[1] += 1;
            }
            // Normals that do not positively span the plane.
            Mobility2::Mobile {
                order: EscapeOrder::First,
                ..
            } => {}
            m => panic!("{m:?}"),
        }
    }
    assert!(seen[0] > 50 && seen[1] > 50, "{seen:?}");
}

#[test]
fn equilateral_triangle_is_equilibrium_not_closure_but_immobile() {
    let tol = Tolerances::default();
    let t = shapes::equilateral_triangle(1.0);
    let c: Vec<DiscContact> = (0..3)
        .map(|k| {
            let (a, b) = t.edge(k);
            DiscContact {
                point: nalgebra::center(&a, &b),
                normal: t.edge_normal(k),
                radius: 0.0,
            }
        })
        .collect();
    let ws: Vec<Vec<Real>> = c.iter().map(|d| d.wrench()).collect();
    assert!(matches!(
        equilibrium(&ws, &tol),
        Equilibrium::InEquilibrium { .. }
    ));
    assert!(matches!(closure(&ws, &tol), Closure::NotClosure { .. }));
    assert!(matches!(
        classify2(&c, &tol),
        Mobility2::SecondOrderImmobile { .. }
    ));
}

#[test]
fn tetrahedron_concurrent_normals_sign_of_k() {
    // Hand calculation (see the unit test in second_order.rs):
    // K = −(2/3)(ρ + r) I for fingers at the face centroids of a regular
    // tetrahedron; here a = 2, r = 0, ρ = a / (2√6) ≈ 0.408, so every
    // eigenvalue is ≈ −0.2722 < 0.
    let t = shapes::regular_tetrahedron(2.0);
    let c: Vec<SphereContact> = (0..4)
        .map(|f| SphereContact {
            point: t.face_center(f),
            normal: t.normal(f),
            radius: 0.0,
        })
        .collect();
    let ws: Vec<Vec<Real>> = c.iter().map(|d| d.wrench()).collect();
    assert!(matches!(
        equilibrium(&ws, &Tolerances::default()),
        Equilibrium::InEquilibrium { .. }
    ));
    let Mobility3::SecondOrderImmobile { curvature, .. } = classify3(&c, &Tolerances::default())
    else {
        panic!("expected immobile")
    };
    let expected = -(2.0 / 3.0) * 2.0 / (2.0 * 6f64.sqrt());
    assert!((expected + 0.27216552697590868).abs() < 1e-12);
    assert!((curvature - Matrix3::identity() * expected).amax() < 1e-9);
}

/// Golden cases stored as data (`data/cases/ch2/*.json`).
#[test]
fn golden_cases_ch2() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/cases/ch2");
    let mut n = 0;
    for entry in std::fs::read_dir(dir).expect("case directory") {
        let path = entry.expect("entry").path();
        if path.extension().and_then(|e| e.to_str()) != Some("json") {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("readable");
        let v: serde_json::Value = serde_json::from_str(&text).expect("valid json");
        let expect = v["expect"].as_str().expect("expect field");
        let tol = Tolerances::default();
        let contacts = v["contacts"].as_array().expect("contacts");
        let got: String = if v["dimension"] == 2 {
            let c: Vec<DiscContact> = contacts
                .iter()
                .map(|c| DiscContact {
                    point: Point2::new(
                        c["point"][0].as_f64().unwrap(),
                        c["point"][1].as_f64().unwrap(),
                    ),
                    normal: Vector2::new(
                        c["normal"][0].as_f64().unwrap(),
                        c["normal"][1].as_f64().unwrap(),
                    )
                    .normalize(),
                    radius: c["radius"].as_f64().unwrap_or(0.0),
                })
                .collect();
            match classify2(&c, &tol) {
                Mobility2::FormClosure { .. } => "FormClosure".into(),
                Mobility2::SecondOrderImmobile { margin, .. } => {
                    if let Some(m) = v["margin"].as_f64() {
                        assert!(
                            (m - margin).abs() < 1e-9,
                            "{}: margin {margin} vs {m}",
                            path.display()
                        );
                    }
                    "SecondOrderImmobile".into()
                }
                Mobility2::Mobile { .. } => "Mobile".into(),
                Mobility2::Indeterminate { .. } => "Indeterminate".into(),
            }
        } else {
            let c: Vec<SphereContact> = contacts
                .iter()
                .map(|c| SphereContact {
                    point: Point3::new(
                        c["point"][0].as_f64().unwrap(),
                        c["point"][1].as_f64().unwrap(),
                        c["point"][2].as_f64().unwrap(),
                    ),
                    normal: Vector3::new(
                        c["normal"][0].as_f64().unwrap(),
                        c["normal"][1].as_f64().unwrap(),
                        c["normal"][2].as_f64().unwrap(),
                    )
                    .normalize(),
                    radius: c["radius"].as_f64().unwrap_or(0.0),
                })
                .collect();
            match classify3(&c, &tol) {
                Mobility3::FormClosure { .. } => "FormClosure".into(),
                Mobility3::SecondOrderImmobile { margin, .. } => {
                    if let Some(m) = v["margin"].as_f64() {
                        assert!(
                            (m - margin).abs() < 1e-9,
                            "{}: margin {margin} vs {m}",
                            path.display()
                        );
                    }
                    "SecondOrderImmobile".into()
                }
                Mobility3::Mobile { .. } => "Mobile".into(),
                Mobility3::Indeterminate { .. } => "Indeterminate".into(),
            }
        };
        assert_eq!(got, expect, "{}", path.display());
        n += 1;
    }
    assert!(n >= 4, "expected at least four golden cases, found {n}");
}
