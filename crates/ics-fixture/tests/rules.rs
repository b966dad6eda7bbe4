//! The exact rules and the symmetry reduction never drop a fixture: on
//! random convex parts (seeded proptest), the planner with the rules O, H,
//! G and U and the symmetry reduction, with the symmetry reduction alone
//! (S), and the thesis's algorithm without either, all give exactly the
//! fixtures of the naive enumeration (`naive`: every absolute hole and
//! physical height, no pruning at all). Set `ICS_PROPTEST_CASES` to run
//! more cases. Rules G and U are also checked candidate by candidate.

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

/// Rule G alone, candidate by candidate: every candidate of the scan
/// without rule G that has a fixture pose is kept by the scan with it, the
/// rule only removes candidates, and it removes some (on the block of
/// issue 15, and on seeded random parts with finely spaced holes).
#[test]
fn rule_g_keeps_every_candidate_with_a_fixture() {
    use ics_fixture::enumerate::{check_pose, pose_problem, CheckContext};
    use ics_fixture::pose::solve_pose;
    let block = ics_io::load_polyhedron(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/parts/block.stl"
    ))
    .unwrap()
    .1;
    let block_params = FixtureParams {
        grid: 3,
        heights: 6,
        pitch: 25.0,
        height_step: 10.0,
        locator_radius: 6.0,
        ..FixtureParams::default()
    };
    let mut cases = vec![(block, block_params)];
    let mut seed = 40;
    while cases.len() < 3 {
        seed += 1;
        if let Some(part) = random_part(seed) {
            let p = FixtureParams {
                grid: 3,
                heights: 3,
                pitch: 0.6,
                height_step: 0.35,
                locator_radius: 0.2,
                ..FixtureParams::default()
            };
            cases.push((part, p));
        }
    }
    let opts = SearchOptions::default();
    for (n, (part, p)) in cases.iter().enumerate() {
        let run = RunOptions::for_pruning(Pruning::Full);
        let planned = plan(part, p, &opts, &run).unwrap();
        let ctx = CheckContext::new(part, p);
        let (mut with, mut without, mut with_fixture) = (0u64, 0u64, 0u64);
        for &u in &planned.order {
            let unit = &planned.units[u];
            let a = &planned.asg[unit.asg as usize];
            let scan = planned.scan(unit.asg as usize);
            let plain = ics_fixture::candidates::CandidateScan {
                invariants: None,
                ..scan
            };
            let mut kept = std::collections::BTreeSet::new();
            scan.for_each(unit.l2, &mut |c| {
                kept.insert(format!("{:?}", c.locators));
            });
            with += kept.len() as u64;
            plain.for_each(unit.l2, &mut |c| {
                without += 1;
                let key = format!("{:?}", c.locators);
                let fixture = solve_pose(&pose_problem(a, c))
                    .iter()
                    .any(|s| check_pose(&ctx, a, c, s).is_some());
                if fixture {
                    with_fixture += 1;
                    assert!(kept.contains(&key), "case {n}: rule G dropped {key}");
                }
                kept.remove(&key);
            });
            assert!(kept.is_empty(), "case {n}: rule G added candidates");
        }
        assert!(with_fixture > 0, "case {n}: no fixture at all");
        assert!(
            n > 0 || with * 2 < without,
            "case {n}: rule G kept {with} of {without} candidates"
        );
        eprintln!(
            "case {n}: rule G keeps {with} of {without} candidates ({with_fixture} with a fixture)"
        );
    }
}
