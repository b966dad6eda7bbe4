//! Demo section: capture discs, path following and navigation among
//! obstacles (ch. 6).

use crate::report::{figure, table, Report, Section};
use ics_core::math::Pose2;
use ics_robots::clearance::ObstacleSet;
use ics_robots::follow::{follow, FollowOptions, PosePath};
use ics_robots::micad::{all_micads, micad};
use ics_robots::navigate::{navigate, NavigateOptions};
use ics_robots::report::{
    polygon_radius, MicadCounts, MicadReport, MicadSummary, NavigationReport, RobotsParams,
    TripleSummary,
};
use std::time::Instant;

const OBSTACLES: &[u8] = include_bytes!("../../../../../data/parts/obstacles.json");
const SLALOM: &[u8] = include_bytes!("../../../../../data/parts/slalom.json");

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let (name, tri) = ics_io::load_polygon("triangle")?;
    let radius = 31.0;
    let mut html = String::from("<p>Chapter 6: maximum independent capture discs (MICaDs), where the three robots may move independently while the polygon cannot escape (§6.2); following a path in steps whose discs overlap (§6.3); and navigation among obstacles (§6.4): a global path for the polygon grown by the robot diameter plus ε (RRT-Connect, exact collision), followed in steps that CLEAR accepts — the envelope of every caged pose, at the eight corner configurations of Lemma 8, tested against the obstacle edges an R-tree selects.</p>\n");
    let t = Instant::now();
    let m = micad(&tri, radius, [0, 1, 2])?;
    let secs = t.elapsed().as_secs_f64();
    let rep = MicadReport {
        part: ics_core::report::PartReport::polygon(&name, &tri),
        robots: RobotsParams {
            robot_radius: radius,
        },
        micad: MicadSummary::of(&m),
        triples: None,
        counts: MicadCounts {
            triples: 1,
            with_discs: 1,
        },
        seconds: secs,
    };
    r.write_doc("robots6/triangle-micad.json", "robots micad", &rep)?;
    r.write(
        "robots6/micads.svg",
        &ics_viz::robots_ch6::micad_svg(&m, "triangle, robots of radius 31: MICaDs"),
    )?;
    r.write(
        "robots6/envelope.svg",
        &ics_viz::robots_ch6::envelope_svg(&m, "the envelope of the MICaD triple"),
    )?;
    html.push_str(&format!("<p>The thesis's triangle (125 cm sides, robots of radius 31): MICaD radius {:.3} ({:?} contact, {}), R<sub>ij</sub> = {:.3}, in {:.2} ms (<a href=\"robots6/triangle-micad.json\">JSON</a>).</p>\n", m.radius, m.case, if m.lemma5_root { "the root of Lemma 5's three quadratics" } else { "found by the convex search" }, m.capture_distances[0], 1e3 * secs));
    html.push_str(&figure("robots6/micads.svg", "the three capture discs, touching the grown edges at an immobilizing placement (Fig. 6.13); grey: the envelope of every pose caged by robots anywhere in the discs"));
    html.push_str(&figure("robots6/envelope.svg", "the envelope of the MICaD triple: K(θ) over the orientation arc, the polygon at its two extreme orientations, and the bounding box the R-tree is queried with"));
    let (_, pent) = ics_io::load_polygon("pentagon")?;
    let rows: Vec<Vec<String>> = all_micads(&pent, 10.0)
        .iter()
        .map(|t| {
            let s = TripleSummary::of(t);
            vec![
                format!("{:?}", s.edges),
                s.radius.map_or("—".into(), |x| format!("{x:.4}")),
                s.case.map_or("none".into(), |c| format!("{c:?}")),
            ]
        })
        .collect();
    html.push_str("<h3>Every edge triple of the pentagon (robot radius 10), best first</h3>\n");
    html.push_str(&table(&["edges", "radius", "case"], &rows));
    // Following a path without obstacles.
    let path = PosePath::new(
        vec![
            Pose2::identity(),
            Pose2::new(150.0, 0.0, 0.5),
            Pose2::new(300.0, 100.0, 1.0),
        ],
        polygon_radius(&tri),
    )?;
    let t = Instant::now();
    let f = follow(&m, &path, &FollowOptions::default(), &mut |_| true)?;
    let fsecs = t.elapsed().as_secs_f64();
    r.write_doc(
        "robots6/follow.json",
        "robots follow",
        &NavigationReport::follow(&name, &m, &path.poses, &f, (0, 0), fsecs),
    )?;
    r.write(
        "robots6/follow.svg",
        &ics_viz::robots_ch6::navigation_svg(
            &m,
            &path.poses,
            &f.robots_start,
            &f.steps,
            &[],
            "following (0,0,0) → (150,0,0.5) → (300,100,1)",
        ),
    )?;
    html.push_str(&format!("<h3>Following a path (§6.3)</h3><p>{} groups of simultaneous robot motions in {:.2} ms, each as long as the helicoid bound allows; the robots close onto the goal only at the end (<a href=\"robots6/follow.json\">JSON</a>).</p>\n", f.advances.len(), 1e3 * fsecs));
    html.push_str(&figure(
        "robots6/follow.svg",
        "the robots' paths (coloured) and the envelopes swept along the path (blue)",
    ));
    // Navigation among obstacles.
    let mut nav_rows = Vec::new();
    for (label, bytes, file, poly_name, rad, start, goal) in [
        (
            "triangle among data/parts/obstacles.json",
            OBSTACLES,
            "data/parts/obstacles.json",
            "triangle",
            31.0,
            Pose2::identity(),
            Pose2::new(650.0, 120.0, 1.0),
        ),
        (
            "pentagon 1.6 across through the slalom of data/parts/slalom.json",
            SLALOM,
            "data/parts/slalom.json",
            "slalom-pentagon",
            0.05,
            Pose2::new(0.8, 0.0, 0.0),
            Pose2::new(10.0, 0.0, 0.5),
        ),
    ] {
        let obstacles = ics_io::parse_obstacles(bytes, file)?;
        let poly = if poly_name == "triangle" {
            tri.clone()
        } else {
            ics_core::shapes::irregular_pentagon(1.6)
        };
        let set = ObstacleSet::new(obstacles.clone());
        let t = Instant::now();
        let nav = navigate(&poly, rad, &set, start, goal, &NavigateOptions::default())?;
        let secs = t.elapsed().as_secs_f64();
        let stem = if poly_name == "triangle" {
            "navigate-triangle"
        } else {
            "navigate-slalom"
        };
        r.write_doc(
            &format!("robots6/{stem}.json"),
            "robots navigate",
            &NavigationReport::navigation(
                poly_name,
                &nav,
                (obstacles.len(), set.edge_count()),
                secs,
            ),
        )?;
        let fl = &nav.following;
        r.write(
            &format!("robots6/{stem}.svg"),
            &ics_viz::robots_ch6::navigation_svg(
                &nav.micad,
                &nav.path,
                &fl.robots_start,
                &fl.steps,
                &obstacles,
                label,
            ),
        )?;
        nav_rows.push(vec![
            label.to_string(),
            format!("{}", nav.path.len()),
            format!("{}", fl.advances.len()),
            format!("{}", fl.halvings),
            format!("{:.3}", secs),
        ]);
        html.push_str(&figure(&format!("robots6/{stem}.svg"), &format!("{label}: obstacles (grey), the object path, the robots' paths and the envelopes swept (<a href=\"robots6/{stem}.json\">JSON</a>)")));
    }
    html.push_str("<h3>Navigation among obstacles (§6.4)</h3>\n");
    html.push_str(&table(
        &["scene", "path poses", "groups", "halvings", "seconds"],
        &nav_rows,
    ));
    r.add(Section {
        id: "robots6".into(),
        title:
            "Three disc robots: capture discs, path following, navigation among obstacles (ch. 6)"
                .into(),
        html,
    });
    Ok(())
}
