//! Demo section: the interactive viewer (`ics view`) of the results the
//! other sections wrote, in the report's `viewer/` folder.

use crate::report::{Report, Section};
use crate::viewer::{self, Options};

const OBSTACLES: &[u8] = include_bytes!("../../../../../data/parts/obstacles.json");

/// The results shown, as written by the earlier sections, with what each is.
const RESULTS: [(&str, &str); 7] = [
    (
        "fixture/tetrahedron-fixtures.json",
        "the 50 best fixtures of the tetrahedron",
    ),
    (
        "gripper/tetrahedron-grasps.json",
        "every grasp of the tetrahedron, with the slices of its ICS",
    ),
    (
        "gripper/decahedron-grasps.json",
        "every grasp of the decahedron",
    ),
    (
        "manipulation/plan.json",
        "the in-hand manipulation plan, animated in 3D",
    ),
    (
        "robots/triangle-grasp.json",
        "the robots' grasp execution (place, push)",
    ),
    ("robots/plan.json", "the robot plan from start to goal"),
    (
        "robots/obstacles-plan.json",
        "the robot plan among obstacles",
    ),
];

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let obstacles = ics_io::parse_obstacles(OBSTACLES, "data/parts/obstacles.json")?;
    let mut entries = Vec::new();
    let mut items = String::new();
    for (k, (rel, what)) in RESULTS.iter().enumerate() {
        let opts = Options {
            obstacles: rel.contains("obstacles").then(|| Vec::clone(&obstacles)),
            // Fewer slices than `ics view`'s default keep the report small
            // (thousands of grasps).
            slices: 12,
            ..Options::default()
        };
        entries.push(viewer::prepare(rel, &r.read(rel)?, &opts)?);
        items.push_str(&format!(
            "<li><a href=\"viewer/result-{k}.html\">{what}</a> (<a href=\"{rel}\">{rel}</a>)</li>\n"
        ));
    }
    for (rel, text) in viewer::files(&entries)? {
        if rel == "index.html" {
            // One page per result, opening on it (links with ?result=K
            // would not name files).
            for k in 0..entries.len() {
                let page = text.replacen("<body>", &format!("<body data-result=\"{k}\">"), 1);
                r.write(&format!("viewer/result-{k}.html"), &page)?;
            }
        }
        r.write(&format!("viewer/{rel}"), &text)?;
    }
    let html = format!(
        "<p><a href=\"viewer/index.html\"><strong>Open the interactive viewer</strong></a>: turn the parts in 3D (drag to rotate, scroll to zoom, click to pick a locator, pin or plate), pick a fixture or grasp from the list to see its numbers (immobility margin, equilibrium weights, stability), scrub through the slices of a grasp's ICS region V(δ*), and play the plans step by step. It works offline from this folder (three.js is bundled). The same viewer is written for any results by <code>ics view RESULT.json... --out DIR</code>.</p>\n<ul>\n{items}</ul>\n"
    );
    r.add(Section {
        id: "viewer".into(),
        title: "Interactive viewer".into(),
        html,
    });
    Ok(())
}
