//! Demo section: modular fixtures (ch. 3).

use crate::cmd::fixture::{counts_json, device_json, fixture_json};
use crate::legacy::part_json;
use crate::report::{figure, table, Report, Section};
use ics_fixture::verify::{probe_motions, verify_fixture};
use ics_fixture::{
    all_fixtures, enumerate_fixtures, FixtureParams, FixtureType, Pruning, SearchOptions,
    TypeSelection,
};
use serde_json::json;
use std::time::Instant;

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let (name, part) = ics_io::load_polyhedron("tetrahedron")?;
    let mut html = String::from("<p>The fixturing device of chapter 3: two parallel plates with K×K hole grids, a continuous plate separation δ, and four spherical locators with H discrete heights, two per plate (type I) or three and one (type II). <code>ics fixture PART</code> enumerates every immobilizing fixture (§3.4): face quadruples in essential equilibrium, equilibrium pruning by LP and polytope projection (P), locator positions by scan conversion of spherical shells (S), then the pose and plate separation of each candidate by a 4×4 generalized eigenproblem (docs/theory.md), and the checks: contacts inside the faces, plate-1 faces facing down and plate-2 faces up, the part between the plates, K negative definite (eq. 3.2).</p>\n");
    // Table 3.1's comparison at K = 3 (counts only), and one complete run.
    let mut rows = Vec::new();
    for k in [3usize, 4] {
        let p = FixtureParams {
            grid: k,
            heights: 10,
            ..FixtureParams::default()
        };
        let opts = SearchOptions {
            types: TypeSelection::II,
            pruning: Pruning::Full,
            solve: false,
        };
        let c = enumerate_fixtures(&part, &p, &opts, &mut |_| {}, &|_, _| {})?;
        rows.push(vec![
            k.to_string(),
            c.candidates_none.to_string(),
            c.candidates_shells.to_string(),
            c.candidates_full.to_string(),
        ]);
    }
    html.push_str(&table(&["K (type II, H = 10)", "N", "S", "P+S"], &rows));
    html.push_str("<p>Candidates per pruning mode for the built-in tetrahedron (edge 4 pitches), the analogue of Table 3.1 (<code>ics bench fixture</code> prints K = 3..6 and times complete enumerations).</p>\n");
    let params = FixtureParams {
        grid: 3,
        heights: 4,
        ..FixtureParams::default()
    };
    let t = Instant::now();
    let set = all_fixtures(&part, &params, TypeSelection::Both, Pruning::Full)?;
    let secs = t.elapsed().as_secs_f64();
    let c = set.counts;
    let n1 = set
        .fixtures
        .iter()
        .filter(|f| f.kind == FixtureType::I)
        .count();
    // Independent re-verification of every fixture, and the brute-force
    // second-order probe on a sample.
    let mut bad = 0;
    for f in &set.fixtures {
        bad += verify_fixture(&part, &params, f).is_err() as usize;
    }
    let sample: Vec<_> = set
        .fixtures
        .iter()
        .step_by((set.fixtures.len() / 20).max(1))
        .collect();
    let probed = sample
        .iter()
        .filter(|f| probe_motions(&part, f, params.locator_radius, 32, 1e-4) < 0.0)
        .count();
    html.push_str(&format!(
        "<h3>A complete enumeration</h3><p>K = 3, H = 4: {} candidates solved in {:.2} s, {} real poses, <b>{} fixtures</b> ({n1} type I, {} type II). Every one was re-verified independently from its integer locators and pose (locators at distance r from the part, touching the named faces inside them, no penetration, the part between the plates, equilibrium, K ≺ 0): {} failures. A brute-force probe moving the part along the twists tangent to the contacts found every sampled fixture immobile at second order ({probed} of {}).</p>\n",
        c.systems_solved,
        secs,
        c.real_poses,
        c.fixtures,
        set.fixtures.len() - n1,
        bad,
        sample.len()
    ));
    let mut order: Vec<usize> = (0..set.fixtures.len()).collect();
    order.sort_by(|&a, &b| {
        set.fixtures[b]
            .immobility_margin
            .total_cmp(&set.fixtures[a].immobility_margin)
    });
    let mut shown = Vec::new();
    for kind in [FixtureType::I, FixtureType::II] {
        if let Some(&i) = order.iter().find(|&&i| set.fixtures[i].kind == kind) {
            shown.push(i);
        }
    }
    let mut figs = String::new();
    for i in shown {
        let f = &set.fixtures[i];
        let file = format!("fixture/{name}-fixture-{i}.svg");
        r.write(
            &file,
            &ics_viz::fixture::fixture_views(
                &part,
                f,
                &params,
                &format!("{name}: type {} fixture {i}", f.kind.name()),
            ),
        )?;
        figs.push_str(&figure(
            &file,
            &format!(
                "the type {} fixture with the largest immobility margin ({:.3}), from two viewpoints (Fig. 3.7): faces {:?}, δ = {:.3}; plate-1 locators orange, plate-2 green",
                f.kind.name(),
                f.immobility_margin,
                f.faces,
                f.plate_separation
            ),
        ));
    }
    html.push_str(&figs);
    let best: Vec<_> = order
        .iter()
        .take(50)
        .map(|&i| fixture_json(&set.fixtures[i], &params))
        .collect();
    let file = format!("fixture/{name}-fixtures.json");
    r.write_json(
        &file,
        &json!({
            "part": part_json(&name, &part),
            "fixture": device_json(&params, TypeSelection::Both),
            "pruning": "full",
            "counts": counts_json(&c),
            "listed": "best 50 by immobility margin",
            "fixtures": best,
        }),
    )?;
    html.push_str(&format!("<p>The 50 best fixtures: <a href=\"{file}\">{file}</a> (the output of <code>ics fixture {name} --grid 3 --heights 4 --limit 50 --json</code>).</p>\n"));
    if bad > 0 || probed < sample.len() {
        anyhow::bail!("fixture verification failed in the demo: {bad} re-verification failures, {} probe failures", sample.len() - probed);
    }
    r.add(Section {
        id: "fixture".into(),
        title: "Modular fixtures: four-locator immobilizing fixtures (ch. 3)".into(),
        html,
    });
    Ok(())
}
