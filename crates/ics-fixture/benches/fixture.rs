//! Criterion benches of the fixture planner.

use criterion::{criterion_group, criterion_main, Criterion};

fn benches(_c: &mut Criterion) {}

criterion_group!(fixture, benches);
criterion_main!(fixture);
