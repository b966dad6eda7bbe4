//! Scan conversion against brute force (§3.4.4).

use ics_core::geometry::HalfPlane2;
use ics_core::lattice::*;
use ics_core::math::{Point2, Point3, Vector2};
use proptest::prelude::*;

fn shell2() -> impl Strategy<Value = CircularShell> {
    (
        -6i32..6,
        -6i32..6,
        0u32..30,
        0u32..40,
        any::<bool>(),
        -0.5..0.5f64,
        -0.5..0.5f64,
    )
        .prop_map(|(cx, cy, ri2, dr2, exact, fx, fy)| {
            // Half of the cases use integer centres and radii that are square
            // roots of integers, so that lattice points fall exactly on the
            // boundary circles.
            if exact {
                CircularShell::new(
                    Point2::new(cx as f64, cy as f64),
                    (ri2 as f64).sqrt(),
                    ((ri2 + dr2) as f64).sqrt(),
                )
            } else {
                CircularShell::new(
                    Point2::new(cx as f64 + fx, cy as f64 + fy),
                    (ri2 as f64).sqrt() * 0.8,
                    ((ri2 + dr2) as f64).sqrt() * 1.1,
                )
            }
        })
}

fn shell3() -> impl Strategy<Value = SphericalShell> {
    (
        -4i32..4,
        -4i32..4,
        -4i32..4,
        0u32..20,
        0u32..30,
        any::<bool>(),
        -0.5..0.5f64,
    )
        .prop_map(|(cx, cy, cz, ri2, dr2, exact, f)| {
            if exact {
                SphericalShell::new(
                    Point3::new(cx as f64, cy as f64, cz as f64),
                    (ri2 as f64).sqrt(),
                    ((ri2 + dr2) as f64).sqrt(),
                )
            } else {
                SphericalShell::new(
                    Point3::new(cx as f64 + f, cy as f64 - f, cz as f64 + 0.5 * f),
                    (ri2 as f64).sqrt() * 0.9,
                    ((ri2 + dr2) as f64).sqrt() * 1.05,
                )
            }
        })
}

fn sorted2(mut v: Vec<[i64; 2]>) -> Vec<[i64; 2]> {
    v.sort();
    v
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn shells2_scan_equals_brute_force(shells in prop::collection::vec(shell2(), 1..4), sx in 0.5..1.5f64) {
        let lat = if sx > 1.2 { Lattice2::unit() } else { Lattice2 { spacing: [sx, 1.0 / sx], origin: [0.1, -0.2] } };
        let b = IndexBox::symmetric(14);
        let mut got = Vec::new();
        let st = scan_shells2(&shells, &lat, &b, |p| got.push(p));
        let want = brute_force_shells2(&shells, &lat, &b);
        prop_assert_eq!(sorted2(got.clone()), sorted2(want));
        prop_assert_eq!(st.found as usize, got.len());
        // Per-row work is the output plus a constant number of tests per
        // span (one of slack at each end, and lattice points lying exactly
        // on a boundary circle, which rounding may put on either side).
        prop_assert!(st.tested <= st.found + 8 * st.rows * shells.len() as u64 + 4);
    }

    #[test]
    fn shells3_scan_equals_brute_force(shells in prop::collection::vec(shell3(), 1..4)) {
        let lat = Lattice3::unit();
        let b = IndexBox::symmetric(9);
        let mut got = Vec::new();
        scan_shells3(&shells, &lat, &b, |p| got.push(p));
        let mut want = brute_force_shells3(&shells, &lat, &b);
        got.sort();
        want.sort();
        prop_assert_eq!(got, want);
    }

    #[test]
    fn polygon_scan_equals_brute_force(cx in -3.0..3.0f64, cy in -3.0..3.0f64, r in 0.0..6.0f64,
                                       angles in prop::collection::vec(0.0..std::f64::consts::TAU, 3..7), integral in any::<bool>()) {
        // A random convex polygon as half-planes tangent to a circle; with
        // `integral` the lines pass through lattice points exactly.
        let hs: Vec<HalfPlane2> = angles.iter().map(|&a| {
            let n = Vector2::new(a.cos(), a.sin());
            if integral {
                let n = Vector2::new(n.x.round(), n.y.round());
                let n = if n.norm() == 0.0 { Vector2::new(1.0, 0.0) } else { n };
                HalfPlane2 { normal: n / n.norm(), offset: (n.x * cx.round() + n.y * cy.round() - r.round()) / n.norm() }
            } else {
                HalfPlane2 { normal: n, offset: n.x * cx + n.y * cy - r }
            }
        }).collect();
        let lat = Lattice2::unit();
        let b = IndexBox::symmetric(12);
        let mut got = Vec::new();
        scan_halfplanes2(&hs, 1e-9, &lat, &b, |p| got.push(p));
        let want = brute_force_halfplanes2(&hs, 1e-9, &lat, &b);
        prop_assert_eq!(sorted2(got), sorted2(want));
    }
}

/// Work grows with the region, not the bounding box: a small lens formed
/// by two large annuli is scanned in a few rows whatever the box.
#[test]
fn scan_work_is_output_sensitive() {
    let r = 100.0;
    let shells = [
        CircularShell::new(Point2::new(0.0, 0.0), r - 1.5, r),
        CircularShell::new(Point2::new(2.0 * r - 3.0, 0.0), r - 1.5, r),
    ];
    let mut rows = Vec::new();
    for half in [150i64, 300, 1200] {
        let b = IndexBox::symmetric(half);
        let st = scan_shells2(&shells, &Lattice2::unit(), &b, |_| {});
        assert!(st.found > 0);
        rows.push(st.rows);
        // The lens spans about ±sqrt(r² − (r − 1.5)²)·… in y: a few dozen rows.
        assert!(st.rows < 60, "rows {}", st.rows);
        assert!(st.tested <= st.found + 8 * st.rows);
        // Brute force would test the whole box.
        assert!(st.tested * 100 < b.volume());
    }
    assert!(
        rows.iter().all(|&n| n == rows[0]),
        "rows depend on the box: {rows:?}"
    );
    // A thin spherical lens in 3D: planes visited track the lens, not the box.
    let s3 = [
        SphericalShell::new(Point3::origin(), 38.0, 40.0),
        SphericalShell::new(Point3::new(77.0, 0.0, 0.0), 38.0, 40.0),
    ];
    let b3 = IndexBox::symmetric(60);
    let st = scan_shells3(&s3, &Lattice3::unit(), &b3, |_| {});
    assert!(st.found > 0);
    assert!(st.planes < 35, "planes {}", st.planes);
    assert!(st.tested * 1000 < b3.volume());
    // Doubling a fat region's size roughly doubles the rows (∝ height) and
    // quadruples the points (∝ area).
    let grow = |k: f64| {
        let sh = [
            CircularShell::new(Point2::origin(), 0.0, 10.0 * k),
            CircularShell::new(Point2::new(8.0 * k, 0.0), 0.0, 10.0 * k),
        ];
        scan_shells2(&sh, &Lattice2::unit(), &IndexBox::symmetric(1000), |_| {})
    };
    let (a, b) = (grow(2.0), grow(4.0));
    let row_ratio = b.rows as f64 / a.rows as f64;
    let pt_ratio = b.found as f64 / a.found as f64;
    assert!((1.8..2.2).contains(&row_ratio), "{row_ratio}");
    assert!((3.6..4.4).contains(&pt_ratio), "{pt_ratio}");
}
