//! Criterion benches of the fixture planner, on the same seeded inputs as
//! the tests and `ics bench fixture` / `ics bench pose`: the eigen pose
//! solver against the homotopy reference, candidate counting, and a
//! complete enumeration of the tetrahedron, and the machined block of
//! issue 15 (`data/parts/block.stl`, the device of `ics bench fixture`) with
//! the exact rules and the symmetry reduction against the thesis's
//! algorithm.

use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use ics_core::geometry::{convex_hull3, ConvexPolyhedron};
use ics_core::homotopy::HomotopyOptions;
use ics_core::math::Point3;
use ics_core::shapes;
use ics_fixture::planted::planted_problem;
use ics_fixture::pose::solve_pose;
use ics_fixture::system::solve_by_homotopy;
use ics_fixture::{
    all_fixtures, enumerate_fixtures, execute, plan, FixtureParams, Pruning, RunOptions,
    SearchOptions, TypeSelection,
};

/// The block of issue 15: the hull of the vertices of the binary STL
/// `data/parts/block.stl` (80-byte header, triangle count, 50 bytes per
/// triangle; ics-fixture does not depend on ics-io).
fn block() -> ConvexPolyhedron {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/parts/block.stl");
    let b = std::fs::read(path).expect("data/parts/block.stl");
    let n = u32::from_le_bytes([b[80], b[81], b[82], b[83]]) as usize;
    let f = |o: usize| f32::from_le_bytes([b[o], b[o + 1], b[o + 2], b[o + 3]]) as f64;
    let pts: Vec<Point3> = (0..n)
        .flat_map(|t| {
            let o = 84 + 50 * t + 12;
            (0..3).map(move |k| Point3::new(f(o + 12 * k), f(o + 12 * k + 4), f(o + 12 * k + 8)))
        })
        .collect();
    convex_hull3(&pts, &ics_core::Tolerances::default()).expect("a convex block")
}

/// A complete enumeration through the engine: the number of fixtures.
fn run(part: &ConvexPolyhedron, p: &FixtureParams, reductions: bool) -> u64 {
    let opts = SearchOptions {
        types: TypeSelection::Both,
        pruning: Pruning::Full,
        solve: true,
    };
    let r = RunOptions {
        reductions,
        ..RunOptions::for_pruning(Pruning::Full)
    };
    let planned = plan(part, p, &opts, &r).expect("valid");
    let mut n = 0;
    execute(part, p, &opts, &r, &planned, &mut |_| n += 1, &|_, _| {}).expect("runs");
    n
}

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
    let blk = block();
    assert_eq!(blk.face_count(), 11);
    let pb = FixtureParams {
        grid: 3,
        heights: 6,
        pitch: 25.0,
        height_step: 10.0,
        locator_radius: 6.0,
        ..FixtureParams::default()
    };
    e.bench_function("enumerate block K=3 exact rules and symmetry", |b| {
        b.iter(|| run(&blk, &pb, true))
    });
    e.bench_function("enumerate block K=3 thesis algorithm", |b| {
        b.iter(|| run(&blk, &pb, false))
    });
    e.finish();
}

criterion_group!(fixture, benches);
criterion_main!(fixture);
