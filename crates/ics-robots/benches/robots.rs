//! Criterion benches of thesis ch. 6, on the seeded scenes of
//! `ics_robots::scenes` (shared with the tests and `ics bench robots`):
//! MICaDs of one triple, navigation of the demo scene, and the same scene
//! with 1,000 obstacle edges.

use criterion::{criterion_group, criterion_main, Criterion};
use ics_core::shapes::{equilateral_triangle, irregular_pentagon};
use ics_robots::clearance::ObstacleSet;
use ics_robots::micad::{all_micads, micad};
use ics_robots::navigate::{navigate, NavigateOptions};
use ics_robots::scenes;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let tri = equilateral_triangle(125.0);
    let pent = irregular_pentagon(100.0);
    c.bench_function("micad triangle [0,1,2]", |b| {
        b.iter(|| micad(black_box(&tri), 31.0, [0, 1, 2]).unwrap())
    });
    c.bench_function("micad pentagon, all 10 triples", |b| {
        b.iter(|| all_micads(black_box(&pent), 10.0))
    });
    let (demo, start, goal) = scenes::demo();
    let demo = ObstacleSet::new(demo);
    let clutter = ObstacleSet::new(scenes::cluttered(1000, 7));
    let opts = NavigateOptions::default();
    c.bench_function("navigate demo scene", |b| {
        b.iter(|| navigate(&tri, 31.0, &demo, start, goal, &opts).unwrap())
    });
    c.bench_function("navigate demo scene + 1000 edges", |b| {
        b.iter(|| navigate(&tri, 31.0, &clutter, start, goal, &opts).unwrap())
    });
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(10);
    targets = bench
}
criterion_main!(benches);
