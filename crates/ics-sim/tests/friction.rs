//! Push grasps with friction (ch. 7): the LP-scan jamming range against the
//! thesis's special case, and the physics of jamming.

use ics_core::math::{Pose2, Real};
use ics_robots::{analyze_cage, immobilizing_grasp};
use ics_sim::closing::Acceptance;
use ics_sim::friction::{
    equilibrium_possible, lp_jamming_range, predicted_range, push, PushOutcome, PushSetup,
};
use ics_sim::robots::cage_slice;
use ics_sim::EngineSettings;

fn setup(radius: Real) -> PushSetup {
    let tri = ics_core::shapes::equilateral_triangle(1.0);
    let g = immobilizing_grasp(&tri, radius, [0, 1, 2], Pose2::identity()).unwrap();
    let a = analyze_cage(&g, -g.world_normal(0)).unwrap();
    PushSetup {
        grasp: g,
        direction: a.direction,
        delta: 0.8 * a.capture_delta,
    }
}

#[test]
fn point_robots_pushing_along_the_normal_jam_within_plus_minus_alpha_f() {
    // §7.3.1: the trajectory along the edge normal, zero radius: θ'' = −θ' = α_f.
    let s = setup(0.0);
    for mu in [0.1, 0.2, 0.36] {
        let r = lp_jamming_range(&s, mu, 1.2, 400).unwrap();
        let af = Real::atan(mu);
        assert!((r.hi - af).abs() < 1e-6, "μ {mu}: {} vs {af}", r.hi);
        assert!((r.lo + af).abs() < 1e-6, "μ {mu}: {} vs {}", r.lo, -af);
    }
}

#[test]
fn larger_robots_jam_over_a_smaller_range() {
    // §7.3.2, Fig. 7.11.
    let mu = 0.36;
    let widths: Vec<Real> = [0.0, 0.05, 0.1, 0.2]
        .iter()
        .map(|&r| {
            let j = lp_jamming_range(&setup(r), mu, 1.2, 400).unwrap();
            j.hi - j.lo
        })
        .collect();
    assert!(widths.windows(2).all(|w| w[1] < w[0]), "{widths:?}");
}

#[test]
fn without_friction_only_the_immobilizing_orientation_balances() {
    let s = setup(0.1);
    assert!(
        lp_jamming_range(&s, 0.0, 1.0, 200).is_none()
            || lp_jamming_range(&s, 0.0, 1.0, 200).is_some_and(|r| r.hi - r.lo < 1e-6)
    );
    assert!(!equilibrium_possible(&s, 0.0, 0.05));
}

#[test]
fn pushes_immobilize_without_friction_and_jam_inside_the_range_with_it() {
    let s = setup(0.25);
    let settings = EngineSettings::default();
    let acc = Acceptance::default();
    let a = analyze_cage(&s.grasp, s.direction).unwrap();
    let range = a.range_at(s.delta).unwrap();
    let mu = 0.3;
    let jr = lp_jamming_range(&s, mu, 1.0, 400).unwrap();
    let q = a.robots_at(s.delta);
    let mut jams = 0;
    for k in 0..6 {
        let th = range[0] + (range[1] - range[0]) * (k as Real + 0.5) / 6.0;
        let t = cage_slice(&s.grasp.lines, &q, th).unwrap();
        let start = Pose2 {
            theta: th,
            translation: (t[0].coords + t[1].coords + t[2].coords) / 3.0,
        };
        let free = push(&s, &settings, 0.0, &start, &acc);
        assert_eq!(free.outcome, PushOutcome::Immobilized, "θ {th}: {free:?}");
        let f = push(&s, &settings, mu, &start, &acc);
        assert!(f.min_cage_margin > -1e-3);
        if f.outcome == PushOutcome::Jammed {
            jams += 1;
            // A jam is an equilibrium: it lies in the predicted range.
            assert!(
                jr.contains(f.final_pose.theta),
                "θ {th}: jammed at {}",
                f.final_pose.theta
            );
        }
    }
    assert!(jams > 0, "μ = 0.3 jams some pushes of the symmetric grasp");
}

/// A push setup on `poly` with the polygon immobilized at `pose` (not the
/// identity, so that the frame change to the friction library's polygon
/// frame is exercised).
fn setup_at(
    poly: &ics_core::geometry::ConvexPolygon,
    edges: [usize; 3],
    radius: Real,
    pose: Pose2,
) -> Option<PushSetup> {
    let g0 = immobilizing_grasp(poly, radius, edges, Pose2::identity()).ok()?;
    let a = analyze_cage(&g0, -g0.world_normal(0)).ok()?;
    Some(PushSetup {
        grasp: g0.at_pose(pose),
        direction: pose.apply_vector(&a.direction),
        delta: 0.8 * a.capture_delta,
    })
}

#[test]
fn the_friction_librarys_prediction_matches_the_lp_scan() {
    // ics_friction::jamming_range (closed form for point robots, the
    // quartic of §7.3.2 for discs) against the brute-force LP scan of
    // ics-sim over the same push: two independent routes to [θ′, θ″].
    let pose = Pose2::new(3.0, -2.0, 0.7);
    let tri = ics_core::shapes::equilateral_triangle(1.0);
    let pent = ics_core::shapes::irregular_pentagon(1.0);
    let mut compared = 0;
    for (poly, edges) in [(&tri, [0, 1, 2]), (&pent, [0, 2, 3]), (&pent, [1, 2, 4])] {
        for radius in [0.0, 0.05, 0.15] {
            let Some(s) = setup_at(poly, edges, radius, pose) else {
                continue;
            };
            for mu in [0.1, 0.2, 0.36] {
                let (lib, full) = predicted_range(&s, mu).unwrap();
                let lp = lp_jamming_range(&s, mu, 1.5, 600).unwrap();
                // A side that reaches the ICS range is cut there by the
                // library, not by the scan.
                if !full.saturated.cw {
                    assert!(
                        (lib.lo - lp.lo).abs() < 1e-5,
                        "{edges:?} r {radius} μ {mu}: θ′ {} vs LP {} ({:?})",
                        lib.lo,
                        lp.lo,
                        full.method
                    );
                    compared += 1;
                }
                if !full.saturated.ccw {
                    assert!(
                        (lib.hi - lp.hi).abs() < 1e-5,
                        "{edges:?} r {radius} μ {mu}: θ″ {} vs LP {} ({:?})",
                        lib.hi,
                        lp.hi,
                        full.method
                    );
                    compared += 1;
                }
                assert!(lib.contains(pose.theta));
            }
        }
    }
    assert!(compared >= 30, "only {compared} unsaturated ends compared");
}
