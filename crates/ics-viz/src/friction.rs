//! Pictures of jamming under friction (thesis ch. 7): the friction cones at
//! the two critical orientations (Figs. 7.3–7.4), the sweeps of §7.4
//! (Figs. 7.10–7.12) and the four-robot strategy (Fig. 7.13).

use crate::{Bounds, Plot, Series, Style, Svg, PALETTE};
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{rotate2, Point2, Pose2, Real, Vector2};
use ics_friction::four::{FourRobotCheck, FourRobotPlan};
use ics_friction::sweep::{SweepParameter, SweepRow};
use ics_friction::{JammingProblem, JammingRange, ThreeContact};

fn placed(poly: &ConvexPolygon, pose: &Pose2) -> Vec<Point2> {
    poly.vertices().iter().map(|v| pose.apply(v)).collect()
}

fn cone(svg: &mut Svg, p: Point2, n: Vector2, alpha: Real, len: Real, color: &str) {
    let a = p + rotate2(&n, alpha) * len;
    let b = p + rotate2(&n, -alpha) * len;
    svg.polygon(
        &[p, a, b],
        &Style::filled(color, color, 0.8).with_opacity(0.18),
    );
    svg.line(p, a, &Style::stroke(color, 1.0));
    svg.line(p, b, &Style::stroke(color, 1.0));
}

fn draw_configuration(
    svg: &mut Svg,
    poly: &ConvexPolygon,
    c: &ThreeContact,
    r: Real,
    alpha: Real,
    len: Real,
    color: &str,
) {
    let pose = Pose2 {
        theta: c.theta,
        translation: c.translation,
    };
    svg.polygon(
        &placed(poly, &pose),
        &Style::stroke(color, 1.4).dashed("6,4"),
    );
    for i in 0..3 {
        if r > 0.0 {
            svg.circle(c.robots[i], r, &Style::stroke(color, 1.0).with_opacity(0.8));
        }
        cone(svg, c.contacts[i], c.normals[i], alpha, len, color);
        svg.dot(c.contacts[i], 2.5, color);
    }
}

/// The polygon immobilized (filled) and at the two bounds θ′, θ″ of its
/// jamming range (dashed), each with its three friction cones: at a bound
/// the cone edges on one side meet in a point (Figs. 7.3–7.4).
///
/// ```
/// use ics_friction::cases::unit_triangle;
/// use ics_friction::JammingProblem;
/// let p = JammingProblem::new(&unit_triangle(0.05, 0.3)).unwrap();
/// let r = p.range().unwrap();
/// let svg = ics_viz::friction::range_svg(&p, &r, "unit triangle");
/// assert!(svg.contains("<polygon") && svg.contains("θ″"));
/// ```
pub fn range_svg(p: &JammingProblem, range: &JammingRange, title: &str) -> String {
    let s = &p.setting;
    let poly = &s.polygon;
    let d = poly.diameter();
    let len = 1.1 * d;
    let confs: Vec<ThreeContact> = [range.theta_cw, range.theta_ccw]
        .iter()
        .filter_map(|&t| p.configuration(t))
        .collect();
    let mut pts: Vec<Point2> = poly.vertices().to_vec();
    for c in &confs {
        pts.extend(
            c.robots
                .iter()
                .map(|q| q + Vector2::new(s.robot_radius, s.robot_radius)),
        );
        pts.extend(
            c.robots
                .iter()
                .map(|q| q - Vector2::new(s.robot_radius, s.robot_radius)),
        );
    }
    let mut svg = Svg::new(Bounds::around(pts, 0.15), 560.0);
    svg.set_title(title);
    svg.polygon(poly.vertices(), &Style::filled("#cfe3f5", "#1d4f7a", 1.6));
    for (k, c) in confs.iter().enumerate() {
        draw_configuration(
            &mut svg,
            poly,
            c,
            s.robot_radius,
            s.friction_angle,
            len,
            PALETTE[if k == 0 { 1 } else { 2 }],
        );
    }
    // Robots at the immobilized configuration and the push line.
    let u = s.push();
    svg.line(
        s.robots[0] - u * (0.6 * d),
        s.robots[0] + u * (0.2 * d),
        &Style::stroke("#555", 1.0).dashed("2,3"),
    );
    for (i, q) in s.robots.iter().enumerate() {
        if s.robot_radius > 0.0 {
            svg.circle(
                *q,
                s.robot_radius,
                &Style::filled("#ffffff", PALETTE[0], 1.6).with_opacity(0.7),
            );
        }
        svg.dot(*q, 3.0, PALETTE[0]);
        svg.text(*q, &format!("{i}"), 12.0, PALETTE[0]);
    }
    let (w, h) = svg.size();
    svg.text_px(
        w / 2.0,
        h - 6.0,
        &format!(
            "α_f = {:.1}°: θ′ = {:.2}° (orange), θ″ = {:.2}° (green), {}",
            s.friction_angle.to_degrees(),
            range.theta_cw.to_degrees(),
            range.theta_ccw.to_degrees(),
            match range.method {
                ics_friction::Method::ClosedForm => "closed form",
                ics_friction::Method::Quartic => "quartic",
                ics_friction::Method::Lp => "LP",
            }
        ),
        11.0,
        "#333",
        "middle",
    );
    svg.render()
}

fn axis(parameter: SweepParameter) -> (&'static str, fn(Real) -> Real) {
    match parameter {
        SweepParameter::Direction => ("push direction α (degrees)", Real::to_degrees),
        SweepParameter::Radius => ("robot radius", |x| x),
        SweepParameter::ForceRatio => ("F / W", |x| x),
    }
}

/// θ′ and θ″ (degrees) against the swept parameter (Figs. 7.10, 7.12),
/// with the friction angle marked.
///
/// ```
/// use ics_friction::cases::unit_triangle;
/// use ics_friction::sweep::{sweep, values, SweepParameter};
/// let rows = sweep(&unit_triangle(0.0, 0.3), SweepParameter::Direction, &values(1.2, 1.9, 8).unwrap()).unwrap();
/// let svg = ics_viz::friction::sweep_plot(&rows, SweepParameter::Direction, "Fig. 7.10", Some(0.3));
/// assert!(svg.contains("polyline"));
/// ```
pub fn sweep_plot(
    rows: &[SweepRow],
    parameter: SweepParameter,
    title: &str,
    friction_angle: Option<Real>,
) -> String {
    let (xlabel, fx) = axis(parameter);
    let mut plot = Plot::new(title, xlabel, "jamming orientation (degrees)");
    let ccw: Vec<(Real, Real)> = rows
        .iter()
        .map(|r| (fx(r.parameter), r.theta_ccw.to_degrees()))
        .collect();
    let cw: Vec<(Real, Real)> = rows
        .iter()
        .map(|r| (fx(r.parameter), r.theta_cw.to_degrees()))
        .collect();
    plot.add(Series::line("θ″ (counter-clockwise)", ccw, PALETTE[2], 2.0));
    plot.add(Series::line("θ′ (clockwise)", cw, PALETTE[1], 2.0));
    if let Some(a) = friction_angle {
        plot.hlines.push((a.to_degrees(), "α_f".into()));
        plot.hlines.push((-a.to_degrees(), "−α_f".into()));
    }
    plot.hlines.push((0.0, String::new()));
    plot.render(560.0, 340.0)
}

/// The counter-clockwise bound θ″ (degrees) against the robot radius, one
/// curve per friction angle (Fig. 7.11).
pub fn radius_family_plot(curves: &[(Real, Vec<SweepRow>)], title: &str) -> String {
    let mut plot = Plot::new(title, "robot radius", "θ″ (degrees)");
    for (k, (alpha, rows)) in curves.iter().enumerate() {
        plot.add(Series::line(
            &format!("α_f = {:.0}°", alpha.to_degrees()),
            rows.iter()
                .map(|r| (r.parameter, r.theta_ccw.to_degrees()))
                .collect(),
            PALETTE[k % PALETTE.len()],
            2.0,
        ));
    }
    plot.render(560.0, 340.0)
}

/// The four-robot strategy (Fig. 7.13): the polygon immobilized by the two
/// pushers and the two fixed robots, the pushers' start positions and
/// paths, and the friction cones at the final contacts.
pub fn four_svg(
    poly: &ConvexPolygon,
    radius: Real,
    alpha: Real,
    check: &FourRobotCheck,
    plan: &FourRobotPlan,
    title: &str,
) -> String {
    let pose = plan.final_pose;
    let body = placed(poly, &pose);
    let mut pts = body.clone();
    for q in plan.robots_start.iter().chain(plan.robots_final.iter()) {
        pts.push(q + Vector2::new(radius, radius));
        pts.push(q - Vector2::new(radius, radius));
    }
    let d = poly.diameter();
    let mut svg = Svg::new(Bounds::around(pts, 0.12), 560.0);
    svg.set_title(title);
    svg.polygon(&body, &Style::filled("#cfe3f5", "#1d4f7a", 1.6));
    for (i, q) in plan.robots_final.iter().enumerate() {
        let toward = (pose.apply(&poly.centroid()) - q).normalize();
        // The contact normal: the inward normal of the nearest edge.
        let n = nearest_inward(&body, q).unwrap_or(toward);
        let contact = q + n * radius;
        cone(
            &mut svg,
            contact,
            n,
            alpha,
            0.9 * d,
            PALETTE[(i + 1) % PALETTE.len()],
        );
        let style =
            Style::filled("#ffffff", PALETTE[(i + 1) % PALETTE.len()], 1.6).with_opacity(0.8);
        if radius > 0.0 {
            svg.circle(*q, radius, &style);
        }
        svg.dot(*q, 3.0, PALETTE[(i + 1) % PALETTE.len()]);
        svg.text(*q, &format!("{i}"), 12.0, "#222");
    }
    for st in &plan.steps {
        if radius > 0.0 {
            svg.circle(st.from, radius, &Style::stroke("#777", 1.0).dashed("3,3"));
        }
        svg.arrow(st.from, st.to, "#777", 1.2);
    }
    let (w, h) = svg.size();
    svg.text_px(
        w / 2.0,
        h - 6.0,
        &format!(
            "pushers at {:.2} and {:.2} of the edge, start opening {:.3}, jam-free up to α_f = {:.1}°",
            check.pushers[0],
            check.pushers[1],
            check.start_opening,
            check.max_friction_angle.to_degrees()
        ),
        11.0,
        "#333",
        "middle",
    );
    svg.render()
}

/// The inward normal of the polygon edge nearest to `q` (outside).
fn nearest_inward(body: &[Point2], q: &Point2) -> Option<Vector2> {
    let n = body.len();
    let mut best: Option<(Real, Vector2)> = None;
    for k in 0..n {
        let (a, b) = (body[k], body[(k + 1) % n]);
        let e = b - a;
        let len = e.norm();
        if len == 0.0 {
            continue;
        }
        let t = ((q - a).dot(&e) / (len * len)).clamp(0.0, 1.0);
        let f = a + e * t;
        let dist = (q - f).norm();
        if best.is_none_or(|x| dist < x.0) {
            best = Some((dist, Vector2::new(-e.y, e.x) / len));
        }
    }
    best.map(|b| b.1)
}
