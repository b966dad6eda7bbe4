//! Time the planning of a block run (issue 15): the face assignments with
//! their rules, then the whole plan, for K = 3..8. Run from the
//! repository root: `cargo run --release -p ics-fixture --example plan_time`.
use ics_fixture::engine::{plan, RunOptions};
use ics_fixture::{FixtureParams, Pruning, SearchOptions};
use std::time::Instant;

fn main() {
    let (_, part) = ics_io::load_polyhedron("data/parts/block.stl").unwrap();
    for k in 3..=8 {
        let params = FixtureParams {
            grid: k,
            heights: 6,
            pitch: 25.0,
            height_step: 10.0,
            locator_radius: 6.0,
            ..FixtureParams::default()
        };
        let t = Instant::now();
        let _ =
            ics_fixture::assignment::assignments(&part, &params, ics_fixture::TypeSelection::Both);
        println!("assignments {:.3} s", t.elapsed().as_secs_f64());
        let t = Instant::now();
        let p = plan(
            &part,
            &params,
            &SearchOptions::default(),
            &RunOptions::for_pruning(Pruning::Full),
        )
        .unwrap();
        let first: Vec<u64> = p.order.iter().take(16).map(|&u| p.units[u].cost).collect();
        println!(
            "K={k}: plan {:.3} s, {} units, first costs {first:?}",
            t.elapsed().as_secs_f64(),
            p.units.len()
        );
    }
}
