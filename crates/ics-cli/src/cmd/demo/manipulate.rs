//! Demo section: in-hand manipulation with the gripper (§4.4, §4.5).

use crate::report::{figure, table, Report, Section};
use ics_gripper::{
    CriticalKind, GripperParams, ManipulationOptions, ManipulationReport, Planner, Planning,
    PlanningGraph, Request,
};
use std::time::Instant;

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let (name, part) = ics_io::load_polyhedron("tetrahedron")?;
    let params = GripperParams::default();
    let mut rows = Vec::new();
    let mut plan_html = String::new();
    let mut figs = String::new();
    for options in [
        ManipulationOptions {
            planner: Planner::Discrete,
            ..Default::default()
        },
        ManipulationOptions::default(),
    ] {
        let t = Instant::now();
        let planning = Planning::build(&part, &params, &options, &|_| {})?;
        let build = t.elapsed().as_secs_f64();
        let reach = planning.reach(100, 1);
        let c = planning.counts();
        rows.push(vec![
            format!("{} planner, {} regions", options.planner, options.ics),
            c.nodes.to_string(),
            c.edges.to_string(),
            format!("{:.3} s", build),
            format!("{:.1}%", 100.0 * reach.fraction),
        ]);
        // The longest shortest plan from a sample of starts.
        let mut best = (0usize, 0usize, 0u32);
        let n = planning.node_count();
        for s in (0..n).step_by(97).filter(|&s| planning.is_configuration(s)) {
            let d = planning.digraph.distances(s);
            if let Some((t, &dd)) = d
                .iter()
                .enumerate()
                .filter(|&(v, &x)| x != u32::MAX && planning.is_configuration(v))
                .max_by_key(|(_, &x)| x)
            {
                if dd > best.2 {
                    best = (s, t, dd);
                }
            }
        }
        let Ok(report) = ManipulationReport::compute(
            &name,
            &part,
            &planning,
            &Request::Node(best.0),
            &Request::Node(best.1),
            build,
        ) else {
            continue;
        };
        let (from, to, steps) = (&report.from, &report.to, &report.steps);
        let tag = options.planner.name();
        let moves = report.counts.moves;
        r.write(
            &format!("manipulation/plan-{tag}.svg"),
            &ics_viz::gripper::plan_strip(
                &part,
                &params,
                steps,
                &format!(
                    "{name}: a {moves}-move plan ({tag} planner, {} regions)",
                    options.ics
                ),
            ),
        )?;
        r.write_doc(
            &format!("manipulation/plan-{tag}.json"),
            "manipulate",
            &report,
        )?;
        plan_html.push_str(&format!(
            "<h3>A {moves}-move plan, {tag} planner</h3><p>From node {} to node {} (the longest shortest plan found; <a href=\"manipulation/plan-{tag}.json\">plan-{tag}.json</a> is the output of <code>ics manipulate tetrahedron --planner {tag} --from node:{} --to node:{} --json</code>). Each panel shows the pins set for the step (heights in steps) and the part after it (dashed: before).</p>{}\n",
            from.node,
            to.node,
            from.node,
            to.node,
            figure(&format!("manipulation/plan-{tag}.svg"), "plan steps")
        ));
        // One grasp of each critical case of Fig. 4.10 (discrete graph).
        if let PlanningGraph::Discrete(g) = &planning.graph {
            for (kind, label) in [
                (CriticalKind::Minimum, "a"),
                (CriticalKind::Intersection, "b"),
            ] {
                let pick = (0..g.grasps.len())
                    .filter(|&i| g.ics[i].event.map(|e| e.kind) == Some(kind))
                    .max_by(|&a, &b| {
                        let w = |i: usize| g.ics[i].thesis_delta_star - g.ics[i].delta0;
                        w(a).total_cmp(&w(b))
                    });
                let Some(i) = pick else { continue };
                let ics = g.ics[i].with_opening(g.ics[i].thesis_delta_star);
                let f1 = format!("manipulation/sinusoids-{label}.svg");
                r.write(
                    &f1,
                    &ics_viz::gripper::ics_sinusoids(
                        &ics,
                        &format!("Fig. 4.10({label}): grasp {i}, δ* from the {kind:?} case"),
                    ),
                )?;
                let f2 = format!("manipulation/ics-{label}.svg");
                r.write(
                    &f2,
                    &ics_viz::gripper::ics_slices(
                        &ics,
                        &format!("Fig. 4.13: maximum ICS of grasp {i}"),
                    ),
                )?;
                let exact = g
                    .openings
                    .get(i)
                    .map(|o| o.certified)
                    .unwrap_or(ics.delta_star);
                figs.push_str(&figure(&f1, &format!("Contact sinusoid (blue) and critical sinusoids (dashed); the thesis's δ* = {:.4} is the {kind:?} case of Fig. 4.10({label}) (δ₀ = {:.4}); from the full geometry the certified opening is {exact:.4}", ics.delta_star, ics.delta0)));
                figs.push_str(&figure(&f2, &format!("The thesis's maximum ICS region V(δ*) of the same grasp as slices T(δ*, θ) for θ in [{:.3}, {:.3}]", ics.theta_range.0, ics.theta_range.1)));
            }
        }
    }
    let html = format!(
        "<p>In-hand manipulation (§4.4): from an immobilizing grasp, opening the jaws leaves the part inside an inescapable region (Lemma 2); setting other pins and closing brings it to their immobilizing configuration. <code>ics manipulate</code> plans either over the capture graph of §4.4.2 (one node per shifted immobilizing grasp, edges by point-in-homothetic-triangle tests reduced to 3D dominance, Fig. 4.12) or, by default, over pin triples with continuous heights (§4.5: one node per triple, switches where the immobilizing configurations of one triple lie in the ICS union of another). Regions are computed from the part's full geometry with the pin shafts (certified; docs/theory.md), 10% of every opening span kept in reserve.</p>{}\n{plan_html}<h3>ICS regions</h3>{figs}",
        table(
            &["planner", "nodes", "moves (edges)", "graph build", "same-face pairs connected"],
            &rows
        ),
    );
    r.add(Section {
        id: "manipulation".into(),
        title: "Pin-array gripper: in-hand manipulation (§4.4, §4.5)".into(),
        html,
    });
    Ok(())
}
