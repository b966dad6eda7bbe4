//! Criterion benches of the jamming computations (thesis ch. 7), on the
//! seeded inputs of `ics_friction::cases` that the tests use.

use criterion::{criterion_group, criterion_main, Criterion};
use ics_core::rng::SplitMix64;
use ics_friction::cases::{random_setting, unit_triangle};
use ics_friction::four::{self, FourRobotSetting};
use ics_friction::sweep::{sweep, values, SweepParameter};
use ics_friction::{jamming_range, JammingProblem, JammingSetting};
use std::hint::black_box;

fn random_settings(n: usize) -> Vec<JammingSetting> {
    let mut rng = SplitMix64::new(1);
    let mut v = Vec::new();
    while v.len() < n {
        if let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.3) {
            if JammingProblem::new(&s).is_ok() {
                v.push(s);
            }
        }
    }
    v
}

fn benches(c: &mut Criterion) {
    let a = 20f64.to_radians();
    let closed = JammingProblem::new(&unit_triangle(0.0, a)).unwrap();
    c.bench_function("range closed form (prepared)", |b| {
        b.iter(|| black_box(closed.range().unwrap()))
    });
    let quartic = JammingProblem::new(&unit_triangle(0.1, a)).unwrap();
    c.bench_function("range quartic (prepared)", |b| {
        b.iter(|| black_box(quartic.range().unwrap()))
    });
    let s0 = unit_triangle(0.0, a);
    c.bench_function("range closed form (from the setting)", |b| {
        b.iter(|| black_box(jamming_range(&s0).unwrap()))
    });
    let lp = JammingProblem::new(&unit_triangle(0.0, a).with_force_ratio(2.0)).unwrap();
    c.bench_function("range LP + bisection 1e-6 (prepared)", |b| {
        b.iter(|| black_box(lp.range().unwrap()))
    });
    let random: Vec<JammingProblem> = random_settings(32)
        .iter()
        .map(|s| JammingProblem::new(s).unwrap())
        .collect();
    c.bench_function("range, 32 random settings (prepared)", |b| {
        b.iter(|| {
            for p in &random {
                black_box(p.range().unwrap());
            }
        })
    });
    let mut g = c.benchmark_group("sweeps");
    g.sample_size(10);
    let base = unit_triangle(0.0, a);
    let d = base.direction;
    g.bench_function("direction, 200 points", |b| {
        b.iter(|| {
            black_box(
                sweep(
                    &base,
                    SweepParameter::Direction,
                    &values(d - 0.5, d + 0.5, 200).unwrap(),
                )
                .unwrap(),
            )
        })
    });
    g.bench_function("radius, 200 points", |b| {
        b.iter(|| {
            black_box(
                sweep(
                    &base,
                    SweepParameter::Radius,
                    &values(0.0, 0.2, 200).unwrap(),
                )
                .unwrap(),
            )
        })
    });
    g.bench_function("force ratio, 200 points", |b| {
        b.iter(|| {
            black_box(
                sweep(
                    &base,
                    SweepParameter::ForceRatio,
                    &values(0.25, 20.0, 200).unwrap(),
                )
                .unwrap(),
            )
        })
    });
    g.bench_function("four-robot check", |b| {
        let s = FourRobotSetting::new(unit_triangle(0.0, 10f64.to_radians()), [0.2, 0.8]);
        b.iter(|| black_box(four::check(&s).unwrap()))
    });
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
