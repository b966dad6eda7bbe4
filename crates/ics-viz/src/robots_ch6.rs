//! Pictures of thesis ch. 6: MICaDs (Fig. 6.13), the envelope of a MICaD
//! triple (Figs. 6.9–6.11), and navigation plans among obstacles with the
//! swept envelopes and the robots' paths.

use crate::{Bounds, Style, Svg, PALETTE};
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Pose2, Real, Vector2};
use ics_robots::envelope::Envelope;
use ics_robots::micad::Micad;
use ics_robots::motion::Step;

fn placed(poly: &ConvexPolygon, pose: &Pose2) -> Vec<Point2> {
    poly.vertices().iter().map(|v| pose.apply(v)).collect()
}

fn disc_pts(c: &Point2, r: Real, out: &mut Vec<Point2>) {
    out.push(c + Vector2::new(r, r));
    out.push(c - Vector2::new(r, r));
}

/// Outlines of `K(θ)` at `n` orientations of the envelope's arc.
fn envelope_outlines(svg: &mut Svg, env: &Envelope, n: usize, style: &Style) {
    if let Some([lo, hi]) = env.arc() {
        for k in 0..=n {
            let th = lo + (hi - lo) * k as Real / n as Real;
            svg.polygon(&env.swept_at(th), style);
        }
    }
}

/// The MICaDs of a triple (Fig. 6.13): the polygon, its grown edges, the
/// three discs, the immobilizing robots and the disc centres, and the
/// envelope of every pose compatible with robots anywhere in the discs.
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// let m = ics_robots::micad::micad(&equilateral_triangle(125.0), 31.0, [0, 1, 2]).unwrap();
/// let svg = ics_viz::robots_ch6::micad_svg(&m, "triangle");
/// assert!(svg.contains("<circle") && svg.contains("MICaD"));
/// ```
pub fn micad_svg(m: &Micad, title: &str) -> String {
    let pose = Pose2::identity();
    let env = Envelope::for_discs(&m.polygon, &m.lines, &m.centers, m.radius);
    let mut pts = placed(&m.polygon, &pose);
    for c in &m.centers {
        disc_pts(c, m.radius + m.robot_radius, &mut pts);
    }
    if let Some([lo, hi]) = env.bounding_box() {
        pts.push(lo);
        pts.push(hi);
    }
    let mut svg = Svg::new(Bounds::around(pts, 0.06), 560.0);
    svg.set_title(title);
    envelope_outlines(
        &mut svg,
        &env,
        24,
        &Style::stroke("#9ab", 0.6).with_opacity(0.5),
    );
    svg.polygon(
        &placed(&m.polygon, &pose),
        &Style::filled("#cfe3f5", "#1d4f7a", 1.6),
    );
    for i in 0..3 {
        let l = &m.lines[i];
        svg.line(
            l.point(l.eta_min),
            l.point(l.eta_max),
            &Style::stroke("#1d4f7a", 0.8).dashed("4,3"),
        );
        svg.circle(
            m.centers[i],
            m.radius,
            &Style::filled("#f5d9a8", PALETTE[i], 1.4).with_opacity(0.8),
        );
        svg.circle(
            m.immobilizing[i],
            m.robot_radius,
            &Style::stroke(PALETTE[i], 1.0).dashed("3,2"),
        );
        svg.circle(
            m.immobilizing[i],
            1.5 * svg_unit(m),
            &Style::filled(PALETTE[i], PALETTE[i], 0.5),
        );
        svg.text(m.centers[i], &format!("{i}"), 12.0, PALETTE[i]);
    }
    svg.raw("<!-- MICaD discs -->");
    let (w, h) = svg.size();
    svg.text_px(
        w / 2.0,
        h - 6.0,
        &format!(
            "MICaD radius {:.4} ({:?}), edges {:?}; grey: the envelope of every pose caged by robots in the discs",
            m.radius, m.case, m.edges
        ),
        11.0,
        "#333",
        "middle",
    );
    svg.render()
}

fn svg_unit(m: &Micad) -> Real {
    m.polygon.diameter() / 200.0
}

/// The envelope of a MICaD triple (robots anywhere in the discs): K(θ) at
/// sampled orientations of the arc, the polygon at the two extreme
/// orientations, the discs and the bounding box used by the R-tree.
pub fn envelope_svg(m: &Micad, title: &str) -> String {
    let env = Envelope::for_discs(&m.polygon, &m.lines, &m.centers, m.radius);
    let mut pts = placed(&m.polygon, &Pose2::identity());
    let bb = env.bounding_box();
    if let Some([lo, hi]) = bb {
        pts.push(lo);
        pts.push(hi);
    }
    for c in &m.centers {
        disc_pts(c, m.radius, &mut pts);
    }
    let mut svg = Svg::new(Bounds::around(pts, 0.06), 560.0);
    svg.set_title(title);
    if let Some([lo, hi]) = bb {
        svg.polygon(
            &[lo, Point2::new(hi.x, lo.y), hi, Point2::new(lo.x, hi.y)],
            &Style::stroke("#b36b00", 1.0).dashed("6,4"),
        );
    }
    envelope_outlines(
        &mut svg,
        &env,
        40,
        &Style::filled("#e6eef5", "#7a9bb5", 0.5).with_opacity(0.25),
    );
    if let Some(arc) = env.arc() {
        for th in arc {
            let t = env.triangle(th)[0];
            let p = Pose2 {
                theta: th,
                translation: t.coords,
            };
            svg.polygon(
                &placed(&m.polygon, &p),
                &Style::stroke("#1d4f7a", 1.2).dashed("5,3"),
            );
        }
    }
    svg.polygon(
        &placed(&m.polygon, &Pose2::identity()),
        &Style::filled("#cfe3f5", "#1d4f7a", 1.5).with_opacity(0.9),
    );
    for i in 0..3 {
        svg.circle(
            m.centers[i],
            m.radius,
            &Style::filled("#f5d9a8", PALETTE[i], 1.2).with_opacity(0.8),
        );
    }
    svg.raw("<!-- envelope -->");
    let (w, h) = svg.size();
    let arc = env.arc().unwrap_or([0.0, 0.0]);
    svg.text_px(
        w / 2.0,
        h - 6.0,
        &format!(
            "envelope over θ ∈ [{:.1}°, {:.1}°]; dashed box: its bounding rectangle",
            arc[0].to_degrees(),
            arc[1].to_degrees()
        ),
        11.0,
        "#333",
        "middle",
    );
    svg.render()
}

/// A navigation (or path-following) plan: obstacles, the object path, the
/// polygon along it, the disc envelope swept at every few groups, and the
/// three robots' paths.
pub fn navigation_svg(
    m: &Micad,
    path: &[Pose2],
    robots_start: &[Point2; 3],
    steps: &[Step],
    obstacles: &[ConvexPolygon],
    title: &str,
) -> String {
    let mut pts: Vec<Point2> = Vec::new();
    for p in path {
        pts.extend(placed(&m.polygon, p));
    }
    for o in obstacles {
        pts.extend(o.vertices().iter().copied());
    }
    for s in steps {
        pts.push(s.from);
        pts.push(s.to);
    }
    let mut svg = Svg::new(Bounds::around(pts, 0.05), 780.0);
    svg.set_title(title);
    for o in obstacles {
        svg.polygon(o.vertices(), &Style::filled("#bbbbbb", "#555", 1.0));
    }
    // Swept envelopes: the discs' envelope at the start of every few groups.
    let groups = steps.iter().map(|s| s.group).max().map_or(0, |g| g + 1);
    let every = (groups / 30).max(1);
    let mut trails: [Vec<Point2>; 3] = [
        vec![robots_start[0]],
        vec![robots_start[1]],
        vec![robots_start[2]],
    ];
    for s in steps {
        trails[s.robot].push(s.to);
    }
    // Envelopes at the robots' positions before each sampled group.
    let mut q = *robots_start;
    for gi in 0..groups {
        if gi % every == 0 {
            let env = Envelope::new(&m.polygon, &m.lines, &q);
            envelope_outlines(
                &mut svg,
                &env,
                6,
                &Style::stroke("#7a9bb5", 0.4).with_opacity(0.5),
            );
        }
        for s in steps.iter().filter(|s| s.group == gi) {
            q[s.robot] = s.to;
        }
    }
    let every_pose = (path.len() / 25).max(1);
    for (k, p) in path.iter().enumerate() {
        if k % every_pose == 0 {
            svg.polygon(
                &placed(&m.polygon, p),
                &Style::stroke("#1d4f7a", 0.6).with_opacity(0.4),
            );
        }
    }
    let centre: Vec<Point2> = path.iter().map(|p| Point2::from(p.translation)).collect();
    svg.polyline(&centre, &Style::stroke("#000", 1.2).dashed("4,3"));
    for i in 0..3 {
        svg.polyline(&trails[i], &Style::stroke(PALETTE[i], 1.0));
    }
    if let (Some(a), Some(b)) = (path.first(), path.last()) {
        svg.polygon(
            &placed(&m.polygon, a),
            &Style::filled("#cfe3f5", "#1d4f7a", 1.5).with_opacity(0.9),
        );
        svg.polygon(
            &placed(&m.polygon, b),
            &Style::filled("#d7f0dc", "#1f6b35", 1.5).with_opacity(0.9),
        );
    }
    for i in 0..3 {
        svg.circle(
            robots_start[i],
            m.robot_radius,
            &Style::stroke(PALETTE[i], 1.4),
        );
        svg.circle(
            q[i],
            m.robot_radius,
            &Style::filled("#ffffff", PALETTE[i], 1.4).with_opacity(0.8),
        );
    }
    svg.raw("<!-- navigation -->");
    let (w, h) = svg.size();
    svg.text_px(
        w / 2.0,
        h - 6.0,
        &format!("{groups} groups of simultaneous robot motions along a path of {} poses; blue outlines: the envelopes swept", path.len()),
        11.0,
        "#333",
        "middle",
    );
    svg.render()
}
