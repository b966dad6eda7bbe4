//! Criterion benches of the grasp planner on the built-in solids (the same
//! inputs as the tests and `ics bench grasp`).

use criterion::{criterion_group, criterion_main, Criterion};
use ics_core::shapes;
use ics_gripper::{enumerate_grasps, GripperParams, Pruning};

fn benches(c: &mut Criterion) {
    let deca = shapes::builtin_decahedron();
    let tet = shapes::builtin_tetrahedron();
    let mut g = c.benchmark_group("grasp");
    g.sample_size(10);
    for k in [5usize, 7] {
        let p = GripperParams {
            grid: k,
            heights: 10,
            ..Default::default()
        };
        for mode in [Pruning::Full, Pruning::Shells] {
            g.bench_function(format!("decahedron K={k} {}", mode.name()), |b| {
                b.iter(|| enumerate_grasps(&deca, &p, mode, &|_| {}).expect("valid"))
            });
        }
        g.bench_function(format!("tetrahedron K={k} full"), |b| {
            b.iter(|| enumerate_grasps(&tet, &p, Pruning::Full, &|_| {}).expect("valid"))
        });
    }
    g.finish();
}

criterion_group!(grasp, benches);
criterion_main!(grasp);
