//! Demo section: in-hand manipulation with the gripper (§4.4).

use crate::cmd::manipulate::{config_json, step_json};
use crate::json::num;
use crate::legacy::{gripper_json, part_json};
use crate::report::{figure, table, Report, Section};
use ics_gripper::{
    enumerate_grasps, CaptureGraph, CriticalKind, EdgeMethod, GripperParams, Pruning,
};
use serde_json::json;
use std::time::Instant;

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let (name, part) = ics_io::load_polyhedron("tetrahedron")?;
    let params = GripperParams::default();
    let grasps = enumerate_grasps(&part, &params, Pruning::Full, &|_| {})?.grasps;
    let t = Instant::now();
    let g = CaptureGraph::build(&part, &params, &grasps, EdgeMethod::Dominance);
    let build = t.elapsed().as_secs_f64();
    let st = g.stats;
    // The longest shortest plan from a sample of starts.
    let mut best = (0usize, 0usize, 0u32);
    for s in (0..g.nodes.len()).step_by(97) {
        let d = g.distances(s);
        if let Some((t, &dd)) = d
            .iter()
            .enumerate()
            .filter(|(_, &x)| x != u32::MAX)
            .max_by_key(|(_, &x)| x)
        {
            if dd > best.2 {
                best = (s, t, dd);
            }
        }
    }
    let path = g
        .shortest_path(best.0, best.1)
        .unwrap_or_else(|| vec![best.0]);
    r.write(
        "manipulation/plan.svg",
        &ics_viz::gripper::plan_strip(
            &part,
            &g,
            &path,
            &format!("{name}: a {}-step plan on the 5×5 gripper", path.len() - 1),
        ),
    )?;
    r.write_json(
        "manipulation/plan.json",
        &json!({
            "part": part_json(&name, &part),
            "gripper": gripper_json(&params),
            "graph": {"prototypes": st.prototypes, "grasps": st.grasps, "nodes": st.nodes, "edges": st.edges, "build_seconds": num(build)},
            "from": {"requested": null, "node": best.0, "config": config_json(&g, best.0)},
            "to": {"requested": null, "node": best.1, "config": config_json(&g, best.1)},
            "steps": path.len() - 1,
            "plan": path.iter().enumerate().map(|(k, &n)| step_json(&g, k, n)).collect::<Vec<_>>(),
        }),
    )?;
    // One grasp of each critical case of Fig. 4.10, with the largest ICS.
    let mut figs = String::new();
    for (kind, label) in [
        (CriticalKind::Minimum, "a"),
        (CriticalKind::Intersection, "b"),
    ] {
        let pick = (0..g.grasps.len())
            .filter(|&i| g.ics[i].event.map(|e| e.kind) == Some(kind))
            .max_by(|&a, &b| {
                let w = |i: usize| g.ics[i].delta_star - g.ics[i].delta0;
                w(a).total_cmp(&w(b))
            });
        if let Some(i) = pick {
            let ics = &g.ics[i];
            let f1 = format!("manipulation/sinusoids-{label}.svg");
            r.write(
                &f1,
                &ics_viz::gripper::ics_sinusoids(
                    ics,
                    &format!("Fig. 4.10({label}): grasp {i}, δ* from the {kind:?} case"),
                ),
            )?;
            let f2 = format!("manipulation/ics-{label}.svg");
            r.write(
                &f2,
                &ics_viz::gripper::ics_slices(ics, &format!("Fig. 4.13: maximum ICS of grasp {i}")),
            )?;
            figs.push_str(&figure(&f1, &format!("Contact sinusoid (blue) and critical sinusoids (dashed); δ* = {:.4} is the {kind:?} case of Fig. 4.10({label}) (δ₀ = {:.4})", ics.delta_star, ics.delta0)));
            figs.push_str(&figure(&f2, &format!("The maximum ICS region V(δ*) of the same grasp as slices T(δ*, θ) for θ in [{:.3}, {:.3}]", ics.theta_range.0, ics.theta_range.1)));
        }
    }
    let rows = vec![
        vec![
            "thesis (SPARCstation 10)".into(),
            "208".into(),
            "33,868".into(),
            "1,247,374".into(),
            "156 s".into(),
        ],
        vec![
            "this run".into(),
            st.prototypes.to_string(),
            st.nodes.to_string(),
            st.edges.to_string(),
            format!("{:.3} s", build),
        ],
    ];
    let html = format!(
        "<p>In-hand manipulation (§4.4): from an immobilizing grasp, opening the jaws to δ* leaves the part inside an inescapable region V(δ*) (Lemma 2); setting other pins and closing brings it to their immobilizing configuration. <code>ics manipulate</code> builds the capture graph — nodes: every shift of every immobilizing grasp on the 5×5 plate; edges s → s′ when s lies in the maximum ICS of s′, found per pair of orientation layers by point-in-homothetic-triangle tests reduced to 3D dominance (Fig. 4.12) — and plans by breadth-first search. Every step: set the pins, close to δ₀, open to δ*.</p>{}\n<h3>A {}-step plan</h3><p>From node {} to node {} (the longest shortest plan found; <a href=\"manipulation/plan.json\">plan.json</a> is the output of <code>ics manipulate tetrahedron --from node:{} --to node:{} --json</code>). Each panel shows the pins set for the step and the part after it (dashed: before).</p>{}\n<h3>ICS regions</h3>{figs}",
        table(&["", "prototypes", "configurations (nodes)", "edges", "graph build"], &rows),
        path.len() - 1,
        best.0,
        best.1,
        best.0,
        best.1,
        figure("manipulation/plan.svg", "plan steps")
    );
    r.add(Section {
        id: "manipulation".into(),
        title: "Pin-array gripper: in-hand manipulation (§4.4)".into(),
        html,
    });
    Ok(())
}
