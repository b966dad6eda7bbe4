//! Criterion benches of the fixture planner, on the same seeded inputs as
//! the tests and `ics bench fixture` / `ics bench pose`: the eigen pose
//! solver against the homotopy reference, candidate counting, and a
//! complete enumeration.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use ics_core::homotopy::HomotopyOptions;
use ics_core::shapes;
use ics_fixture::planted::planted_problem;
use ics_fixture::pose::solve_pose;
use ics_fixture::system::solve_by_homotopy;
use ics_fixture::{
    all_fixtures, enumerate_fixtures, FixtureParams, Pruning, SearchOptions, TypeSelection,
};

fn benches(c: &mut Criterion) {
    let problems: Vec<_> = (0..1000u64).map(|s| planted_problem(s).0).collect();
    let mut g = c.benchmark_group("pose");
    g.bench_function("eigen solve (1000 planted systems)", |b| {
        b.iter(|| problems.iter().map(|p| solve_pose(p).len()).sum::<usize>())
    });
    g.sample_size(10);
    g.bench_function("homotopy reference (1 planted system)", |b| {
        b.iter_batched(
            || problems[0],
            |p| solve_by_homotopy(&p, &HomotopyOptions::default()).0.len(),
            BatchSize::SmallInput,
        )
    });
    g.finish();
    let tet = shapes::builtin_tetrahedron();
    let mut e = c.benchmark_group("fixture");
    e.sample_size(10);
    let p4 = FixtureParams {
        grid: 4,
        heights: 10,
        ..FixtureParams::default()
    };
    e.bench_function("count candidates tetrahedron K=4 H=10", |b| {
        let opts = SearchOptions {
            types: TypeSelection::Both,
            pruning: Pruning::Full,
            solve: false,
        };
        b.iter(|| enumerate_fixtures(&tet, &p4, &opts, &mut |_| {}, &|_, _| {}).expect("valid"))
    });
    let p3 = FixtureParams {
        grid: 3,
        heights: 4,
        ..FixtureParams::default()
    };
    e.bench_function("enumerate tetrahedron K=3 H=4 full", |b| {
        b.iter(|| all_fixtures(&tet, &p3, TypeSelection::Both, Pruning::Full).expect("valid"))
    });
    e.finish();
}

criterion_group!(fixture, benches);
criterion_main!(fixture);
