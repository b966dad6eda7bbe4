//! Pictures of the three disc robots (thesis ch. 5): a grasp with its
//! capture triangle (Fig. 5.5), the contact and critical curves (Fig. 5.2),
//! and manipulation plans (Figs. 5.11–5.13).

use crate::{Bounds, Plot, Series, Style, Svg, PALETTE};
use ics_core::geometry::ConvexPolygon;
use ics_core::math::Pose2;
use ics_core::math::{Point2, Real};
use ics_robots::motion::Motion;
use ics_robots::{CageAnalysis, RobotPlan};

fn placed(poly: &ConvexPolygon, pose: &Pose2) -> Vec<Point2> {
    poly.vertices().iter().map(|v| pose.apply(v)).collect()
}

/// A grasp: the polygon at the immobilizing pose, the robots (discs), the
/// polygon at the two extreme orientations of the maximum ICS region
/// (dashed), robot 0's opening segment to δ* and the capture triangle I.
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_robots::{analyze_cage, immobilizing_grasp};
/// use ics_core::math::Pose2;
/// let tri = equilateral_triangle(125.0);
/// let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::identity()).unwrap();
/// let a = analyze_cage(&g, -g.world_normal(0)).unwrap();
/// let svg = ics_viz::robots::grasp_svg(&a, "triangle");
/// assert!(svg.contains("<circle") && svg.contains("capture"));
/// ```
pub fn grasp_svg(a: &CageAnalysis, title: &str) -> String {
    let g = &a.grasp;
    let r = g.robot_radius;
    let q = g.robots();
    let body = placed(&g.polygon, &g.pose);
    let open = a.robot0_at(a.delta_star);
    let mut pts = body.clone();
    for c in q.iter().chain([open].iter()) {
        pts.push(*c + ics_core::math::Vector2::new(r, r));
        pts.push(*c - ics_core::math::Vector2::new(r, r));
    }
    pts.extend(a.capture.vertices);
    let mut svg = Svg::new(Bounds::around(pts, 0.08), 520.0);
    svg.set_title(title);
    // Extreme orientations: the polygon at the single free configuration of
    // T(θ') and T(θ'') (robot 0 at δ*), dashed.
    for th in a.theta_range {
        if let Some(p) = extreme_pose(a, th) {
            svg.polygon(
                &placed(&g.polygon, &p),
                &Style::stroke("#888", 1.0).dashed("5,4"),
            );
        }
    }
    svg.polygon(&body, &Style::filled("#cfe3f5", "#1d4f7a", 1.6));
    svg.polygon(
        &a.capture.vertices,
        &Style::filled("#f5d9a8", "#b36b00", 1.2).with_opacity(0.8),
    );
    svg.raw("<!-- capture triangle I -->");
    svg.circle(open, r, &Style::stroke(PALETTE[1], 1.0).dashed("3,3"));
    svg.arrow(q[0], open, PALETTE[1], 1.2);
    for (i, c) in q.iter().enumerate() {
        svg.circle(
            *c,
            r,
            &Style::filled("#ffffff", PALETTE[i], 1.8).with_opacity(0.9),
        );
        svg.text(*c, &format!("{i}"), 12.0, PALETTE[i]);
    }
    let (w, h) = svg.size();
    svg.text_px(
        w / 2.0,
        h - 6.0,
        &format!(
            "δ* = {:.2}, θ range [{:.1}°, {:.1}°], capture δ = {:.2}, γ = {:.1}°",
            a.delta_star,
            a.theta_range[0].to_degrees(),
            a.theta_range[1].to_degrees(),
            a.capture_delta,
            a.capture.gamma.to_degrees()
        ),
        11.0,
        "#333",
        "middle",
    );
    svg.render()
}

/// The pose at orientation θ where T(θ) is a single point with robot 0 at
/// δ* (the polygon touching all three robots), if the lines meet.
fn extreme_pose(a: &CageAnalysis, th: Real) -> Option<Pose2> {
    let v = ics_robots::cage::free_triangle(&a.grasp.lines, &a.robots_at(a.delta_star), th)?;
    Some(Pose2 {
        theta: th,
        translation: v[0].coords,
    })
}

/// The contact curve δ_c(θ) and the critical curves over the physical
/// orientation interval, with δ* marked (Fig. 5.2). Angles in degrees
/// relative to θ0.
pub fn curves_plot(a: &CageAnalysis) -> String {
    let th0 = a.theta0();
    let span = ((a.theta_range[1] - a.theta_range[0]) * 1.6).clamp(0.2, 3.0);
    let n = 400;
    let top = 2.0 * a.delta_star;
    let xs: Vec<Real> = (0..=n)
        .map(|k| -span + 2.0 * span * k as Real / n as Real)
        .collect();
    let mut plot = Plot::new("contact and critical curves", "θ − θ0 (degrees)", "δ");
    let contact: Vec<(Real, Real)> = xs
        .iter()
        .filter_map(|&x| a.contact_delta(th0 + x).map(|d| (x.to_degrees(), d)))
        .filter(|p| p.1 <= top)
        .collect();
    plot.add(Series::line("contact curve", contact, PALETTE[0], 2.4));
    let mut labelled = false;
    for c in &a.curves {
        // Split the curve where it leaves the window (asymptotes).
        let mut seg: Vec<(Real, Real)> = Vec::new();
        let mut segments = Vec::new();
        for &x in &xs {
            match c.delta(th0 + x) {
                Some(d) if d >= -0.2 * top && d <= top => seg.push((x.to_degrees(), d)),
                _ => {
                    if seg.len() > 1 {
                        segments.push(std::mem::take(&mut seg));
                    }
                    seg.clear();
                }
            }
        }
        if seg.len() > 1 {
            segments.push(seg);
        }
        for pts in segments {
            let label = if labelled { "" } else { "critical curves" };
            labelled = true;
            plot.add(Series::line(label, pts, PALETTE[1], 1.0));
        }
    }
    plot.add(
        Series::line(
            "δ* and its orientation range",
            vec![
                ((a.theta_range[0] - th0).to_degrees(), a.delta_star),
                ((a.theta_range[1] - th0).to_degrees(), a.delta_star),
            ],
            PALETTE[2],
            2.0,
        )
        .dashed(),
    );
    plot.add(Series::markers(
        "critical configuration",
        vec![((a.critical.theta - th0).to_degrees(), a.delta_star)],
        PALETTE[3],
    ));
    plot.render(560.0, 360.0)
}

/// A plan: obstacles, the polygon at every immobilized pose (faded, the
/// start and goal solid), the robots at the start and the end, and every
/// robot path (lines and arcs).
pub fn plan_svg(p: &RobotPlan, obstacles: &[ConvexPolygon], title: &str) -> String {
    let poly = &p.grasp.polygon;
    let r = p.grasp.robot_radius;
    let mut pts: Vec<Point2> = Vec::new();
    for w in &p.waypoints {
        pts.extend(placed(poly, w));
    }
    for o in obstacles {
        pts.extend(o.vertices().iter().copied());
    }
    for s in &p.steps {
        pts.push(s.from);
        pts.push(s.to);
    }
    let end = p.capabilities.robots_at(&p.final_pose);
    for c in p.robots_start.iter().chain(end.iter()) {
        pts.push(*c + ics_core::math::Vector2::new(r, r));
        pts.push(*c - ics_core::math::Vector2::new(r, r));
    }
    let mut svg = Svg::new(Bounds::around(pts, 0.05), 760.0);
    svg.set_title(title);
    for o in obstacles {
        svg.polygon(o.vertices(), &Style::filled("#bbbbbb", "#555", 1.2));
    }
    let every = (p.waypoints.len() / 40).max(1);
    for (k, w) in p.waypoints.iter().enumerate() {
        if k % every == 0 {
            svg.polygon(
                &placed(poly, w),
                &Style::stroke("#1d4f7a", 0.6).with_opacity(0.35),
            );
        }
    }
    for s in &p.steps {
        let st = Style::stroke(PALETTE[s.robot], 0.8).with_opacity(0.7);
        match s.motion {
            Motion::Line => svg.line(s.from, s.to, &st),
            Motion::Arc { center, angle } => svg.arc(center, s.from, angle, &st),
        }
    }
    let path: Vec<Point2> = p
        .waypoints
        .iter()
        .map(|w| Point2::from(w.translation))
        .collect();
    svg.polyline(&path, &Style::stroke("#000", 1.2).dashed("4,3"));
    svg.polygon(
        &placed(poly, &p.grasp.pose),
        &Style::filled("#cfe3f5", "#1d4f7a", 1.5).with_opacity(0.9),
    );
    svg.polygon(
        &placed(poly, &p.final_pose),
        &Style::filled("#d7f0dc", "#1f6b35", 1.5).with_opacity(0.9),
    );
    for (i, c) in p.robots_start.iter().enumerate() {
        svg.circle(*c, r, &Style::stroke(PALETTE[i], 1.6));
    }
    for (i, c) in end.iter().enumerate() {
        svg.circle(
            *c,
            r,
            &Style::filled("#ffffff", PALETTE[i], 1.6).with_opacity(0.8),
        );
        svg.text(*c, &format!("{i}"), 11.0, PALETTE[i]);
    }
    let (w, h) = svg.size();
    svg.text_px(
        w / 2.0,
        h - 6.0,
        &format!(
            "{} steps, {} immobilized poses",
            p.steps.len(),
            p.waypoints.len()
        ),
        11.0,
        "#333",
        "middle",
    );
    svg.render()
}

/// A strip of the steps of one rotation or translation (Fig. 5.11): one
/// panel per step with the robots after it and the moving robot's path.
pub fn steps_strip(p: &RobotPlan, from: usize, count: usize, title: &str) -> String {
    let poly = &p.grasp.polygon;
    let r = p.grasp.robot_radius;
    let mut q = p.robots_start;
    let mut pose = p.grasp.pose;
    for s in &p.steps[..from.min(p.steps.len())] {
        q[s.robot] = s.to;
        if let Some(a) = s.pose_after {
            pose = a;
        }
    }
    let steps: Vec<_> = p.steps.iter().skip(from).take(count).collect();
    let mut pts = placed(poly, &pose);
    let mut qq = q;
    for s in &steps {
        qq[s.robot] = s.to;
        for c in qq {
            pts.push(c + ics_core::math::Vector2::new(r, r));
            pts.push(c - ics_core::math::Vector2::new(r, r));
        }
        if let Some(a) = s.pose_after {
            pts.extend(placed(poly, &a));
        }
    }
    let b = Bounds::around(pts, 0.06);
    let panel_w = 220.0;
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\">",
        panel_w * steps.len().max(1) as Real,
        panel_w * b.height() / b.width() + 24.0
    );
    out.push_str(&format!(
        "<text x=\"6\" y=\"14\" font-family=\"sans-serif\" font-size=\"12\">{}</text>",
        crate::escape(title)
    ));
    for (k, s) in steps.iter().enumerate() {
        let mut svg = Svg::new(b, panel_w);
        svg.polygon(
            &placed(poly, &pose),
            &Style::filled("#cfe3f5", "#1d4f7a", 1.2).with_opacity(0.8),
        );
        let st = Style::stroke(PALETTE[s.robot], 1.5);
        match s.motion {
            Motion::Line => svg.line(s.from, s.to, &st),
            Motion::Arc { center, angle } => svg.arc(center, s.from, angle, &st),
        }
        q[s.robot] = s.to;
        if let Some(a) = s.pose_after {
            pose = a;
            svg.polygon(&placed(poly, &pose), &Style::stroke("#1f6b35", 1.4));
        }
        for (i, c) in q.iter().enumerate() {
            svg.circle(
                *c,
                r,
                &Style::stroke(PALETTE[i], if i == s.robot { 2.0 } else { 1.0 }),
            );
        }
        let label = match s.motion {
            Motion::Line => format!("{}: robot {} line", from + k + 1, s.robot),
            Motion::Arc { angle, .. } => format!(
                "{}: robot {} arc {:.1}°",
                from + k + 1,
                s.robot,
                angle.to_degrees()
            ),
        };
        svg.text_px(panel_w / 2.0, 12.0, &label, 10.0, "#333", "middle");
        out.push_str(&format!(
            "<g transform=\"translate({},{})\">{}</g>",
            panel_w * k as Real,
            20.0,
            svg.render()
        ));
    }
    out.push_str("</svg>");
    out
}
