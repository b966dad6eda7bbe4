//! The homotopy solver against systems with known solutions.

use ics_core::homotopy::{solve_total_degree, HomotopyOptions, PolySystem, Polynomial};
use ics_core::rng::SplitMix64;
use num_complex::Complex64 as C;

fn random_dense_quadratic(n: usize, rng: &mut SplitMix64) -> PolySystem {
    let mut polys = Vec::new();
    for _ in 0..n {
        let mut p = Polynomial::new(n);
        let mut e = vec![0u32; n];
        p.add(C::new(rng.normal(), rng.normal()), &e);
        for i in 0..n {
            e[i] += 1;
            p.add(C::new(rng.normal(), rng.normal()), &e);
            for j in i..n {
                e[j] += 1;
                p.add(C::new(rng.normal(), rng.normal()), &e);
                e[j] -= 1;
            }
            e[i] -= 1;
        }
        polys.push(p);
    }
    PolySystem::new(polys)
}

/// A random dense quadratic system in n variables has 2^n isolated
/// solutions; the solver must find all of them, each with a small residual.
#[test]
fn finds_all_solutions_of_random_dense_quadratics() {
    let mut rng = SplitMix64::new(2024);
    for n in 1..=4 {
        for trial in 0..10 {
            let sys = random_dense_quadratic(n, &mut rng);
            let opts = HomotopyOptions {
                seed: 1000 + trial,
                ..Default::default()
            };
            let r = solve_total_degree(&sys, &opts);
            assert_eq!(r.paths, 1 << n);
            assert_eq!(r.solutions.len(), 1 << n, "n = {n}, trial {trial}: {r:?}");
            assert_eq!(r.failed, 0);
            assert_eq!(r.duplicates, 0);
            for s in &r.solutions {
                assert!(s.residual < 1e-10, "residual {}", s.residual);
            }
            // The solutions are distinct.
            for a in 0..r.solutions.len() {
                for b in (a + 1)..r.solutions.len() {
                    let d: f64 = r.solutions[a]
                        .x
                        .iter()
                        .zip(&r.solutions[b].x)
                        .map(|(x, y)| (x - y).norm())
                        .sum();
                    assert!(d > 1e-6);
                }
            }
        }
    }
}

/// x² − 1 = 0, y² − x = 0: real solutions (1, ±1), complex (−1, ±i).
#[test]
fn hand_made_system_real_and_complex() {
    let mut f = Polynomial::new(2);
    f.add_real(1.0, &[2, 0]);
    f.add_real(-1.0, &[0, 0]);
    let mut g = Polynomial::new(2);
    g.add_real(1.0, &[0, 2]);
    g.add_real(-1.0, &[1, 0]);
    let r = solve_total_degree(&PolySystem::new(vec![f, g]), &HomotopyOptions::default());
    assert_eq!(r.solutions.len(), 4);
    let expect = [
        ([C::new(1.0, 0.0), C::new(1.0, 0.0)], true),
        ([C::new(1.0, 0.0), C::new(-1.0, 0.0)], true),
        ([C::new(-1.0, 0.0), C::new(0.0, 1.0)], false),
        ([C::new(-1.0, 0.0), C::new(0.0, -1.0)], false),
    ];
    for (x, real) in expect {
        let s = r
            .solutions
            .iter()
            .find(|s| (s.x[0] - x[0]).norm() + (s.x[1] - x[1]).norm() < 1e-9)
            .unwrap_or_else(|| panic!("missing {x:?}"));
        assert_eq!(s.is_real, real);
        assert!(s.residual < 1e-12);
    }
    assert_eq!(r.real_solutions().count(), 2);
}

/// Systems with solutions at infinity: x y = 1, x y = 2 has no finite
/// solution (all four paths diverge); x y = 1, x + y = 0 has the two
/// complex solutions (i, −i) and (−i, i) (Bézout number 2).
#[test]
fn paths_to_infinity_are_reported() {
    let mut f = Polynomial::new(2);
    f.add_real(1.0, &[1, 1]);
    f.add_real(-1.0, &[0, 0]);
    let mut g = Polynomial::new(2);
    g.add_real(1.0, &[1, 1]);
    g.add_real(-2.0, &[0, 0]);
    let r = solve_total_degree(
        &PolySystem::new(vec![f.clone(), g]),
        &HomotopyOptions::default(),
    );
    assert_eq!(r.solutions.len(), 0);
    assert_eq!(r.at_infinity + r.failed, 4);
    // x y = 1 and x + y = 0: (i, −i) and (−i, i), Bézout 2.
    let mut h = Polynomial::new(2);
    h.add_real(1.0, &[1, 0]);
    h.add_real(1.0, &[0, 1]);
    let r = solve_total_degree(&PolySystem::new(vec![f, h]), &HomotopyOptions::default());
    assert_eq!(r.solutions.len(), 2);
    assert!(r.solutions.iter().all(|s| !s.is_real));
}
