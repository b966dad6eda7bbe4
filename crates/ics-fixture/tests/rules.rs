//! The exact rules and the symmetry reduction never drop a fixture: on
//! random convex parts (seeded proptest), the planner with the rules O and
//! H and the symmetry reduction, with the symmetry reduction alone (S), and
//! the thesis's algorithm without either, all give exactly the fixtures of
//! the naive enumeration (`naive`: every absolute hole and physical height,
//! no pruning at all). Set `ICS_PROPTEST_CASES` to run more cases.

mod naive;

use ics_core::geometry::{convex_hull3, ConvexPolyhedron};
use ics_core::math::Point3;
use ics_core::rng::SplitMix64;
use ics_core::Tolerances;
use ics_fixture::*;
use naive::{differences, naive_fixtures};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

/// A random convex part with 5 to 8 faces, about 2.5 pitches across.
fn random_part(seed: u64) -> Option<ConvexPolyhedron> {
    let mut rng = SplitMix64::new(seed);
    let n = 5 + (rng.next_u64() % 4) as usize;
    let pts: Vec<Point3> = (0..n)
        .map(|_| {
            Point3::new(
                rng.uniform(-1.3, 1.3),
                rng.uniform(-1.3, 1.3),
                rng.uniform(-1.0, 1.0),
            )
        })
        .collect();
    let part = convex_hull3(&pts, &Tolerances::default()).ok()?;
    (part.face_count() >= 5 && part.face_count() <= 7).then_some(part)
}

fn run(
    part: &ConvexPolyhedron,
    p: &FixtureParams,
    pruning: Pruning,
    reductions: bool,
) -> Vec<Fixture> {
    let opts = SearchOptions {
        types: TypeSelection::Both,
        pruning,
        solve: true,
    };
    let r = RunOptions {
        reductions,
        verify: true,
        ..RunOptions::for_pruning(pruning)
    };
    let planned = plan(part, p, &opts, &r).unwrap();
    let mut out = Vec::new();
    execute(
        part,
        p,
        &opts,
        &r,
        &planned,
        &mut |f| out.push(f),
        &|_, _| {},
    )
    .unwrap();
    out
}

fn cases() -> u32 {
    std::env::var("ICS_PROPTEST_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(12)
}

#[test]
fn rules_and_symmetry_keep_every_fixture_of_random_parts() {
    let mut runner = TestRunner::new_with_rng(
        Config {
            cases: cases(),
            failure_persistence: None,
            ..Config::default()
        },
        TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]),
    );
    let nonempty = std::sync::atomic::AtomicUsize::new(0);
    runner
        .run(&(any::<u64>(), 2usize..=3, 1usize..=3), |(seed, grid, heights)| {
            let Some(part) = random_part(seed) else {
                return Ok(());
            };
            // Height steps finer than the part, so that the height and δ
            // windows of rule H matter.
            let p = FixtureParams {
                grid,
                heights: if grid == 3 { heights.min(2) + 1 } else { heights + 2 },
                height_step: 0.35,
                locator_radius: 0.2,
                ..FixtureParams::default()
            };
            let want = naive_fixtures(&part, &p, TypeSelection::Both);
            for (pruning, reductions) in [
                (Pruning::Full, true),
                (Pruning::Shells, true),
                (Pruning::Full, false),
            ] {
                let got = run(&part, &p, pruning, reductions);
                let d = differences(&got, &want);
                prop_assert!(
                    d.is_empty(),
                    "seed {seed} K={grid} {pruning:?} reductions {reductions}: {} differences, e.g. {:?}",
                    d.len(),
                    &d[..d.len().min(3)]
                );
            }
            if !want.is_empty() {
                nonempty.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            }
            Ok(())
        })
        .unwrap();
    let n = nonempty.into_inner();
    assert!(n >= 2, "only {n} random parts had fixtures");
}
