//! Criterion benches of the manipulation graphs (issue 14), on the inputs
//! of the tests and of `ics bench manipulate`: the built-in tetrahedron on
//! the 5×5 gripper with 10 heights.

use criterion::{criterion_group, criterion_main, Criterion};
use ics_core::shapes;
use ics_gripper::{
    enumerate_grasps, CaptureGraph, EdgeMethod, GripperParams, IcsModel, IcsuGraph, Pruning,
    DEFAULT_MARGIN,
};

fn benches(c: &mut Criterion) {
    let tet = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    let grasps = enumerate_grasps(&tet, &p, Pruning::Full, &|_| {})
        .expect("valid")
        .grasps;
    let mut m = c.benchmark_group("manipulate");
    m.sample_size(10);
    // §4.4.3: the capture graph, thesis model (dominance).
    m.bench_function("capture graph tetrahedron K=5 H=10 thesis", |b| {
        b.iter(|| {
            CaptureGraph::build(
                &tet,
                &p,
                &grasps,
                EdgeMethod::Dominance,
                IcsModel::Thesis,
                0.0,
            )
        })
    });
    // The same with certified exact regions.
    m.bench_function("capture graph tetrahedron K=5 H=10 exact", |b| {
        b.iter(|| {
            CaptureGraph::build(
                &tet,
                &p,
                &grasps,
                EdgeMethod::Dominance,
                IcsModel::Exact,
                DEFAULT_MARGIN,
            )
        })
    });
    // §4.5: the graph over pin triples with continuous heights, exact
    // regions and caged moves (the default planner).
    m.bench_function("icsu graph tetrahedron K=5 H=10 exact+caged", |b| {
        b.iter(|| IcsuGraph::build(&tet, &p, IcsModel::Exact, DEFAULT_MARGIN, true, &|_| {}))
    });
    m.finish();
}

criterion_group!(manipulate, benches);
criterion_main!(manipulate);
