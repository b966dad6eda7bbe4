//! The eigen pose solver against planted solutions and against the
//! thesis's degree-64 system solved by homotopy continuation.

use ics_core::homotopy::HomotopyOptions;
use ics_fixture::planted::planted_problem;
use ics_fixture::pose::solve_pose;
use ics_fixture::system::{reference_solutions, solve_by_homotopy};

#[test]
fn planted_poses_are_found() {
    for seed in 0..2000 {
        let (p, r, t, d) = planted_problem(seed);
        let sols = solve_pose(&p);
        assert!(sols.len() <= 4);
        for s in &sols {
            assert!(s.residual < 1e-9, "seed {seed}: residual {}", s.residual);
            assert!((s.pose.rotation.determinant() - 1.0).abs() < 1e-9);
        }
        let hit = sols.iter().any(|s| {
            (s.delta - d).abs() < 1e-8
                && (s.pose.rotation - r).amax() < 1e-7
                && (s.pose.translation - t).amax() < 1e-7
        });
        assert!(
            hit,
            "seed {seed}: planted pose δ = {d} not among {:?}",
            sols.iter().map(|s| s.delta).collect::<Vec<_>>()
        );
    }
}

/// The thesis's system has 8 finite solutions for generic problems: the
/// four of the eigenproblem (real or complex) and their four mirror
/// images. The reference collects them over independent homotopy runs
/// (different random γ and charts); the eigen solver must return exactly
/// the real proper ones.
#[test]
fn eigen_solver_matches_homotopy() {
    let mut real = 0;
    for seed in 0..60 {
        let (p, _, _, _) = planted_problem(seed);
        let eig = solve_pose(&p);
        let r = reference_solutions(&p, 3);
        assert_eq!(
            r.finite, 8,
            "seed {seed}: {} finite solutions found",
            r.finite
        );
        for h in &r.proper_real {
            assert!(
                eig.iter().any(|e| (e.delta - h.delta).abs() < 1e-7),
                "seed {seed}: homotopy δ = {} missed by eigen {:?}",
                h.delta,
                eig.iter().map(|e| e.delta).collect::<Vec<_>>()
            );
        }
        assert_eq!(eig.len(), r.proper_real.len(), "seed {seed}");
        real += eig.len();
    }
    assert!(real >= 60);
    // One run alone: paths may stall on their way to the singular
    // solutions at infinity, never on a finite one.
    let (p, _, _, _) = planted_problem(1);
    let (_, res) = solve_by_homotopy(&p, &HomotopyOptions::tight());
    assert_eq!(res.solutions.len(), 8);
}
