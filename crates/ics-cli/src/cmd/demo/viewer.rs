//! Demo section: the interactive viewer (`ics view`) of the results the
//! other sections wrote, in the report's `viewer/` folder.

use crate::report::{Report, Section};
use crate::viewer::{self, Options};

const OBSTACLES: &[u8] = include_bytes!("../../../../../data/parts/obstacles.json");
const SLALOM: &[u8] = include_bytes!("../../../../../data/parts/slalom.json");

/// The obstacles a result avoided (the results do not list them).
#[derive(Clone, Copy)]
enum Obstacles {
    None,
    Course,
    Slalom,
}

/// The results shown, as written by the earlier sections, with what each
/// is and the obstacles they avoided.
const RESULTS: [(&str, &str, Obstacles); 14] = [
    (
        "fixture/tetrahedron-fixtures.json",
        "the 50 best fixtures of the tetrahedron",
        Obstacles::None,
    ),
    (
        "gripper/tetrahedron-grasps.json",
        "every grasp of the tetrahedron, with the slices of its ICS",
        Obstacles::None,
    ),
    (
        "gripper/decahedron-grasps.json",
        "every grasp of the decahedron",
        Obstacles::None,
    ),
    (
        "manipulation/plan-discrete.json",
        "the in-hand manipulation plan (discrete planner), animated in 3D",
        Obstacles::None,
    ),
    (
        "manipulation/plan-icsu.json",
        "the in-hand manipulation plan (ICSU planner, continuous heights), animated in 3D",
        Obstacles::None,
    ),
    (
        "robots/triangle-grasp.json",
        "the robots' grasp execution (place, push)",
        Obstacles::None,
    ),
    (
        "robots/plan.json",
        "the robot plan from start to goal",
        Obstacles::None,
    ),
    (
        "robots/obstacles-plan.json",
        "the robot plan among obstacles",
        Obstacles::Course,
    ),
    (
        "robots6/triangle-micad.json",
        "the capture discs (MICaD) of the triangle's edge triples",
        Obstacles::None,
    ),
    (
        "robots6/follow.json",
        "following a path with the capture discs, the robots moving together",
        Obstacles::None,
    ),
    (
        "robots6/navigate-triangle.json",
        "navigation of the triangle among obstacles (ch. 6)",
        Obstacles::Course,
    ),
    (
        "robots6/navigate-slalom.json",
        "navigation of a pentagon through a slalom (ch. 6)",
        Obstacles::Slalom,
    ),
    (
        "friction/critical.json",
        "where a push grasp can jam: the polygon across its orientations with the friction cones",
        Obstacles::None,
    ),
    (
        "friction/fig-7-10.json",
        "the jamming range against the push direction (Fig. 7.10)",
        Obstacles::None,
    ),
];

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let course = ics_io::parse_obstacles(OBSTACLES, "data/parts/obstacles.json")?;
    let slalom = ics_io::parse_obstacles(SLALOM, "data/parts/slalom.json")?;
    let mut entries = Vec::new();
    let mut items = String::new();
    for (k, (rel, what, avoided)) in RESULTS.iter().enumerate() {
        let opts = Options {
            obstacles: match avoided {
                Obstacles::None => None,
                Obstacles::Course => Some(course.clone()),
                Obstacles::Slalom => Some(slalom.clone()),
            },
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
        "<p><a href=\"viewer/index.html\"><strong>Open the interactive viewer</strong></a>: turn the parts in 3D (drag to rotate, scroll to zoom, click to pick a locator, pin or plate), pick a fixture or grasp from the list to see its numbers (immobility margin, equilibrium weights, stability), scrub through the slices of a grasp's ICS region V(δ*), play the plans step by step (the in-hand plan in 3D; the robots' plans in 2D with the capture triangles or discs and the obstacles), pick a triple's capture discs, and turn a pushed polygon through its orientations to see where it can jam. It works offline from this folder (three.js is bundled). The same viewer is written for any results by <code>ics view RESULT.json... --out DIR</code>.</p>\n<ul>\n{items}</ul>\n"
    );
    r.add(Section {
        id: "viewer".into(),
        title: "Interactive viewer".into(),
        html,
    });
    Ok(())
}
