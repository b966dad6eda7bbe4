//! Criterion benches for the core solvers, on seeded inputs shared with the
//! tests (`ics_core::rng::SplitMix64`).

use criterion::{criterion_group, criterion_main, Criterion};
use ics_core::homotopy::{solve_total_degree, HomotopyOptions, PolySystem, Polynomial};
use ics_core::lattice::{
    scan_shells2, scan_shells3, CircularShell, IndexBox, Lattice2, Lattice3, SphericalShell,
};
use ics_core::math::{Point2, Point3};
use ics_core::mobility::{classify3, SphereContact};
use ics_core::rng::SplitMix64;
use ics_core::{shapes, Tolerances};
use std::hint::black_box;

fn random_quadratic_system(n: usize, seed: u64) -> PolySystem {
    let mut rng = SplitMix64::new(seed);
    let mut polys = Vec::new();
    for _ in 0..n {
        let mut p = Polynomial::new(n);
        let mut e = vec![0u32; n];
        p.add_real(rng.normal(), &e);
        for i in 0..n {
            e[i] = 1;
            p.add_real(rng.normal(), &e);
            for j in i..n {
                e[j] += 1;
                p.add_real(rng.normal(), &e);
                e[j] -= 1;
            }
            e[i] = 0;
        }
        polys.push(p);
    }
    PolySystem::new(polys)
}

fn benches(c: &mut Criterion) {
    let shells2 = [
        CircularShell::new(Point2::origin(), 5.0, 7.0),
        CircularShell::new(Point2::new(4.0, 3.0), 3.0, 6.0),
    ];
    c.bench_function("scan_shells2 two annuli", |b| {
        b.iter(|| {
            scan_shells2(
                black_box(&shells2),
                &Lattice2::unit(),
                &IndexBox::symmetric(20),
                |p| {
                    black_box(p);
                },
            )
        })
    });
    let shells3 = [
        SphericalShell::new(Point3::origin(), 4.0, 6.0),
        SphericalShell::new(Point3::new(3.0, 2.0, 1.0), 3.0, 5.0),
        SphericalShell::new(Point3::new(-1.0, 4.0, 2.0), 2.0, 5.0),
    ];
    c.bench_function("scan_shells3 three shells", |b| {
        b.iter(|| {
            scan_shells3(
                black_box(&shells3),
                &Lattice3::unit(),
                &IndexBox::symmetric(20),
                |p| {
                    black_box(p);
                },
            )
        })
    });
    let sys = random_quadratic_system(3, 42);
    c.bench_function("homotopy dense quadratic n=3", |b| {
        b.iter(|| solve_total_degree(black_box(&sys), &HomotopyOptions::default()))
    });
    let t = shapes::regular_tetrahedron(1.0);
    let contacts: Vec<SphereContact> = (0..4)
        .map(|f| SphereContact {
            point: t.face_center(f),
            normal: t.normal(f),
            radius: 0.1,
        })
        .collect();
    let tol = Tolerances::default();
    c.bench_function("classify3 tetrahedron", |b| {
        b.iter(|| classify3(black_box(&contacts), &tol))
    });
}

criterion_group!(core, benches);
criterion_main!(core);
