//! Linear programs and polytope projection (§3.4.1).

use ics_core::lp::{project_polytope, Cmp, LinearProgram, LpBackend, LpOutcome, Projection2};
use ics_core::math::Point2;
use ics_core::rng::SplitMix64;

fn random_polytope(rng: &mut SplitMix64, n: usize) -> LinearProgram {
    let mut lp = LinearProgram::new(n);
    for i in 0..n {
        lp.set_bounds(i, -1.0, 1.0);
    }
    for _ in 0..5 {
        let a: Vec<f64> = (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect();
        lp.add_dense(&a, Cmp::Le, rng.uniform(0.1, 0.8));
    }
    // One equality, as in the equilibrium polytopes.
    let e: Vec<f64> = (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect();
    lp.add_dense(&e, Cmp::Eq, rng.uniform(-0.1, 0.1));
    lp
}

fn inside(poly: &[Point2], p: &Point2, tol: f64) -> bool {
    let n = poly.len();
    (0..n).all(|k| {
        let a = poly[k];
        let b = poly[(k + 1) % n];
        ics_core::math::cross2(&(b - a), &(p - a)) >= -tol * (b - a).norm()
    })
}

#[test]
fn projection_contains_every_feasible_point_and_vertices_are_feasible() {
    let mut rng = SplitMix64::new(77);
    let mut checked = 0;
    for _ in 0..40 {
        let lp = random_polytope(&mut rng, 4);
        let Some(proj) = project_polytope(&lp, 0, 1, 1e-9) else {
            panic!("projection failed")
        };
        let Projection2::Polygon(poly) = proj else {
            continue;
        };
        // Every vertex is the projection of a feasible point (checked with
        // the independent interior-point solver).
        for v in &poly {
            let mut q = lp.clone();
            q.set_bounds(0, v.x - 1e-7, v.x + 1e-7);
            q.set_bounds(1, v.y - 1e-7, v.y + 1e-7);
            assert!(
                matches!(q.solve_with(LpBackend::Clarabel), LpOutcome::Optimal { .. }),
                "vertex {v} not feasible"
            );
        }
        // Feasible points found by optimising random directions project inside.
        for _ in 0..20 {
            let mut q = lp.clone();
            q.maximize((0..4).map(|_| rng.uniform(-1.0, 1.0)).collect());
            if let LpOutcome::Optimal { x, .. } = q.solve_with(LpBackend::Clarabel) {
                assert!(inside(&poly, &Point2::new(x[0], x[1]), 1e-6));
                checked += 1;
            }
        }
    }
    assert!(checked > 100);
}

/// The built-in dense simplex against microlp (and clarabel for the
/// optimal value) on random LPs with equalities, free and bounded
/// variables: feasible, infeasible and unbounded cases.
#[test]
fn dense_simplex_agrees_with_good_lp() {
    let mut rng = SplitMix64::new(4242);
    let (mut opt, mut inf, mut unb) = (0, 0, 0);
    for trial in 0..600 {
        let n = 2 + (trial % 6);
        let mut lp = LinearProgram::new(n);
        for i in 0..n {
            match rng.int(0, 3) {
                0 => {}
                1 => lp.set_bounds(i, rng.uniform(-2.0, 0.0), f64::INFINITY),
                2 => lp.set_bounds(i, f64::NEG_INFINITY, rng.uniform(0.0, 2.0)),
                _ => {
                    let lo = rng.uniform(-2.0, 0.0);
                    lp.set_bounds(i, lo, lo + rng.uniform(0.0, 3.0));
                }
            }
        }
        for _ in 0..rng.int(1, 2 * n as i64) {
            let a: Vec<f64> = (0..n)
                .map(|_| {
                    if rng.next_f64() < 0.3 {
                        0.0
                    } else {
                        rng.uniform(-1.0, 1.0)
                    }
                })
                .collect();
            let cmp = match rng.int(0, 4) {
                0 => Cmp::Eq,
                1 | 2 => Cmp::Le,
                _ => Cmp::Ge,
            };
            lp.add_dense(&a, cmp, rng.uniform(-1.0, 1.0));
        }
        let c: Vec<f64> = (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect();
        if rng.next_f64() < 0.5 {
            lp.maximize(c);
        } else {
            lp.minimize(c);
        }
        let d = lp.solve_with(LpBackend::Dense);
        let m = lp.solve_with(LpBackend::MicroLp);
        match (&d, &m) {
            (LpOutcome::Optimal { x, value }, LpOutcome::Optimal { value: vm, .. }) => {
                assert!(
                    lp.violation(x) < 1e-8,
                    "trial {trial}: violation {}",
                    lp.violation(x)
                );
                assert!(
                    (value - vm).abs() < 1e-7 * (1.0 + vm.abs()),
                    "trial {trial}: {value} vs {vm}"
                );
                if let LpOutcome::Optimal { value: vc, .. } = lp.solve_with(LpBackend::Clarabel) {
                    assert!(
                        (value - vc).abs() < 1e-5 * (1.0 + vc.abs()),
                        "trial {trial}: clarabel {vc}"
                    );
                }
                opt += 1;
            }
            (LpOutcome::Infeasible, LpOutcome::Infeasible) => inf += 1,
            (LpOutcome::Unbounded, LpOutcome::Unbounded) => unb += 1,
            _ => panic!("trial {trial}: dense {d:?} vs microlp {m:?}"),
        }
    }
    assert!(
        opt > 50 && inf > 20 && unb > 20,
        "opt {opt} inf {inf} unb {unb}"
    );
}

/// Equilibrium LPs have dependent equality rows that agree only up to
/// round-off; the dense simplex must neither stall on them nor accept
/// genuinely inconsistent ones.
#[test]
fn dense_simplex_handles_dependent_equalities() {
    let mut rng = SplitMix64::new(9);
    for trial in 0..300 {
        let n = 6;
        // A feasible point with positive coordinates.
        let x0: Vec<f64> = (0..n).map(|_| rng.uniform(0.05, 1.0)).collect();
        let mut lp = LinearProgram::new(n);
        for i in 0..n {
            lp.set_bounds(i, 0.0, f64::INFINITY);
        }
        let base: Vec<Vec<f64>> = (0..3)
            .map(|_| (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect())
            .collect();
        let mut rows = base.clone();
        // Dependent rows: combinations of the base rows, perturbed at 1e-15.
        for _ in 0..3 {
            let c: Vec<f64> = (0..3).map(|_| rng.uniform(-2.0, 2.0)).collect();
            rows.push(
                (0..n)
                    .map(|j| {
                        (0..3).map(|k| c[k] * base[k][j]).sum::<f64>()
                            * (1.0 + 1e-15 * rng.normal())
                    })
                    .collect(),
            );
        }
        for r in &rows {
            let rhs: f64 = r.iter().zip(&x0).map(|(a, b)| a * b).sum();
            lp.add_dense(r, Cmp::Eq, rhs);
        }
        lp.minimize((0..n).map(|_| rng.uniform(-1.0, 1.0)).collect());
        let d = lp.solve_with(LpBackend::Dense);
        match &d {
            LpOutcome::Optimal { x, .. } => assert!(lp.violation(x) < 1e-8, "trial {trial}"),
            LpOutcome::Unbounded => {
                assert_eq!(
                    lp.solve_with(LpBackend::MicroLp),
                    LpOutcome::Unbounded,
                    "trial {trial}"
                )
            }
            LpOutcome::Infeasible | LpOutcome::Failed(_) => {
                panic!("trial {trial}: feasible LP reported {d:?}")
            }
        }
        // Make one dependent row inconsistent: infeasible.
        let last = lp.rows.len() - 1;
        lp.rows[last].rhs += 0.1;
        assert_eq!(
            lp.solve_with(LpBackend::Dense),
            LpOutcome::Infeasible,
            "trial {trial}"
        );
    }
}
