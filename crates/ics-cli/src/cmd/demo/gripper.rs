//! Demo section: the pin-array gripper (§4.3).

use crate::report::{figure, table, Report, Section};
use ics_core::report::PartReport;
use ics_gripper::{
    enumerate_grasps, grasp_sinusoid, GraspEntry, GraspReport, GripperParams, Pruning,
};
use std::time::Instant;

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let params = GripperParams::default();
    let mut html = String::from("<p>The reconfigurable gripper of chapter 4: a bare bottom plate, a top plate with a K×K grid of pins of H discrete heights, and a continuous jaw separation δ. <code>ics grasp PART</code> enumerates every immobilizing grasp (§4.3.2): face quadruples whose normals positively span R³, equilibrium pruning by LP and polytope projection, pin positions by scan conversion of circular shells, θ₀ = α + π (Lemma 1), pin heights by scan conversion of the affine image of F′, then (4.7). Every grasp is checked for contacts inside the faces, a plate reaction inside the bottom face (non-negative bottom-vertex weights, which Lemma 1 as printed omits), tips above the plate, and nᵀKn &lt; 0. Default gripper: 5×5 grid, 10 heights, pitch 1, height step 1, pin radius 0.25.</p>\n");
    let mut rows = Vec::new();
    for name in ["tetrahedron", "decahedron"] {
        let (_, part) = ics_io::load_polyhedron(name)?;
        let mut cells = vec![name.to_string()];
        let mut counts = Vec::new();
        for mode in Pruning::ALL {
            let t = Instant::now();
            let s = enumerate_grasps(&part, &params, mode, &|_| {})?;
            let secs = t.elapsed().as_secs_f64();
            counts.push((s.counts, secs));
            if mode == Pruning::Full {
                let best = s
                    .grasps
                    .iter()
                    .enumerate()
                    .max_by(|a, b| a.1.immobility_margin.total_cmp(&b.1.immobility_margin))
                    .map(|(i, _)| i)
                    .unwrap_or(0);
                let mut figs = String::new();
                for &i in [0usize, best].iter().take(if best == 0 { 1 } else { 2 }) {
                    let Some(g) = s.grasps.get(i) else { continue };
                    let f1 = format!("gripper/{name}-grasp-{i}.svg");
                    r.write(
                        &f1,
                        &ics_viz::gripper::grasp_top_view(
                            &part,
                            g,
                            &params,
                            &format!("{name} grasp {i}: top view"),
                        ),
                    )?;
                    let f2 = format!("gripper/{name}-grasp-{i}-3d.svg");
                    r.write(
                        &f2,
                        &ics_viz::gripper::grasp_view3d(
                            &part,
                            g,
                            &params,
                            &format!("{name} grasp {i}"),
                        ),
                    )?;
                    let f3 = format!("gripper/{name}-grasp-{i}-sinusoid.svg");
                    let sin = grasp_sinusoid(&part, g, &params);
                    r.write(
                        &f3,
                        &ics_viz::gripper::sinusoid_plot(
                            &sin,
                            &[],
                            None,
                            &format!("{name} grasp {i}: contact sinusoid"),
                        ),
                    )?;
                    figs.push_str(&figure(&f1, &format!("grasp {i}: pins (orange, with height index), contacts (red), bottom face (dashed)")));
                    figs.push_str(&figure(&f2, &format!("grasp {i} in 3D")));
                    figs.push_str(&figure(&f3, &format!("grasp {i}: contact sinusoid δ = A cos(θ − α) + B; the minimum is the immobilizing configuration (Fig. 4.8)")));
                }
                let file = format!("gripper/{name}-grasps.json");
                let report = GraspReport {
                    part: PartReport::polyhedron(name, &part),
                    gripper: params,
                    pruning: mode,
                    grasps: Some(
                        s.grasps
                            .iter()
                            .map(|g| GraspEntry {
                                grasp: g.clone(),
                                ics: None,
                            })
                            .collect(),
                    ),
                    counts: s.counts,
                    seconds: secs,
                };
                r.write_doc(&file, "grasp", &report)?;
                html.push_str(&format!("<h3>{name}</h3><p>{} grasps (<a href=\"{file}\">{file}</a>, the output of <code>ics grasp {name} --json</code>).</p>{figs}\n", s.grasps.len()));
            }
        }
        cells.push(format!("{}", counts[2].0.grasps));
        for (c, t) in &counts {
            cells.push(format!("{} / {:.1} ms", c.candidates, t * 1e3));
        }
        rows.push(cells);
    }
    let t = table(
        &[
            "part",
            "grasps",
            "N: candidates / time",
            "S: candidates / time",
            "P+S: candidates / time",
        ],
        &rows,
    );
    html.insert_str(html.find('\n').map(|i| i + 1).unwrap_or(0), &format!("{t}<p>Table 4.1's comparison at K = 5, H = 10 (<code>ics bench grasp</code> prints K = 3..7). All three modes return the same grasps.</p>\n"));
    r.add(Section {
        id: "gripper".into(),
        title: "Pin-array gripper: immobilizing grasps (§4.3)".into(),
        html,
    });
    Ok(())
}
