//! Pictures of physics runs (`ics simulate --svg`): trajectories of a few
//! runs over the planned region.

use crate::{Bounds, Plot, Series, Style, Svg, PALETTE};
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Pose2, Real};
use ics_sim::closing::TracePoint;
use ics_sim::gripper::PinSetting;
use ics_sim::navigation::NavigationInput;
use ics_sim::robot_plan::RobotPlanInput;
use ics_sim::sample::ics_slice;

/// The gripper: the slices T(δ*, θ) of the maximum ICS region (grey, in the
/// plate's x, y plane) and the paths of the object frame's origin of a few
/// runs (one colour each; a dot at the start, a ring at the end), with the
/// planned immobilized position (black cross).
pub fn gripper_paths(s: &PinSetting, runs: &[&[TracePoint]], title: &str) -> String {
    let ics = &s.ics;
    let (lo, hi) = ics.theta_range;
    let sh = s.shift;
    let mut pts = Vec::new();
    let mut slices = Vec::new();
    for k in 0..=8 {
        let th = lo + (hi - lo) * k as Real / 8.0;
        if let Some(t) = ics_slice(ics, ics.delta_star, th) {
            let t = t.map(|p| p + sh);
            pts.extend(t);
            slices.push(t);
        }
    }
    for r in runs {
        pts.extend(r.iter().map(|p| Point2::new(p.config.x, p.config.y)));
    }
    let b = Bounds::around(pts, 0.05);
    let mut svg = Svg::new(b, 520.0);
    svg.set_title(title);
    for t in &slices {
        svg.polygon(t, &Style::filled("#ddd", "#999", 0.6).with_opacity(0.35));
    }
    for (i, r) in runs.iter().enumerate() {
        let c = PALETTE[i % PALETTE.len()];
        let path: Vec<Point2> = r
            .iter()
            .map(|p| Point2::new(p.config.x, p.config.y))
            .collect();
        svg.polyline(&path, &Style::stroke(c, 1.5));
        if let (Some(a), Some(z)) = (path.first(), path.last()) {
            svg.dot(*a, 3.0, c);
            svg.circle(*z, 3.0 / svg.scale(), &Style::stroke(c, 1.0));
        }
    }
    let p0 = planned_xy(s);
    let d = 4.0 / svg.scale();
    svg.line(
        p0 + ics_core::math::Vector2::new(-d, -d),
        p0 + ics_core::math::Vector2::new(d, d),
        &Style::stroke("#000", 1.2),
    );
    svg.line(
        p0 + ics_core::math::Vector2::new(-d, d),
        p0 + ics_core::math::Vector2::new(d, -d),
        &Style::stroke("#000", 1.2),
    );
    svg.render()
}

fn planned_xy(s: &PinSetting) -> Point2 {
    // The immobilized configuration is the single point of T(δ₀, θ₀).
    let v = s.ics.vertices(s.ics.delta0, s.ics.theta0);
    Point2::from((v[0].coords + v[1].coords + v[2].coords) / 3.0 + s.shift)
}

/// The gripper runs in the (θ, δ) plane: the contact sinusoid (the lower
/// boundary of V, Fig. 4.8), the line δ = δ*, and each run's orientation
/// against the jaw separation as the jaws close.
pub fn gripper_sinusoid(s: &PinSetting, runs: &[&[TracePoint]], lift: Real, title: &str) -> String {
    let ics = &s.ics;
    let (lo, hi) = ics.theta_range;
    let pad = 0.15 * (hi - lo).max(0.02);
    let n = 200;
    let curve: Vec<(Real, Real)> = (0..=n)
        .map(|k| {
            let th = lo - pad + (hi - lo + 2.0 * pad) * k as Real / n as Real;
            (th, ics.sinusoid.delta_at(th) + lift)
        })
        .collect();
    let mut p = Plot::new(title, "θ (rad)", "jaw separation δ");
    p.add(Series::line("contact sinusoid E = 0", curve, "#555", 1.5));
    p.add(
        Series::line(
            "δ*",
            vec![
                (lo - pad, ics.delta_star + lift),
                (hi + pad, ics.delta_star + lift),
            ],
            "#D55E00",
            1.0,
        )
        .dashed(),
    );
    for (i, r) in runs.iter().enumerate() {
        let pts: Vec<(Real, Real)> = r.iter().map(|q| (q.config.theta, q.delta)).collect();
        p.add(Series::line(
            &format!("run {i}"),
            pts,
            PALETTE[i % PALETTE.len()],
            1.2,
        ));
    }
    p.render(560.0, 380.0)
}

/// Robots (ch. 5): the obstacles (grey), the planned immobilized poses
/// (light outlines) and, per traced run, the path of the polygon's
/// reference point, its final pose and the final robots.
pub fn robots_paths(
    input: &RobotPlanInput,
    runs: &[&[(Pose2, [Point2; 3])]],
    title: &str,
) -> String {
    let mut planned: Vec<Pose2> = vec![input.grasp.pose];
    planned.extend(input.steps.iter().filter_map(|s| s.pose_after));
    paths(
        &input.polygon,
        input.radius,
        &planned,
        &input.obstacles,
        &[],
        runs,
        title,
    )
}

/// Navigation and path following (ch. 6): the obstacles (grey), the
/// polygon at the start of every group (light outlines), the capture discs
/// at the path's first pose (dashed: the perturbed robots start anywhere in
/// them) and, per traced run, the path of the polygon's reference point,
/// its final pose and the final robots.
pub fn navigation_paths(
    input: &NavigationInput,
    runs: &[&[(Pose2, [Point2; 3])]],
    title: &str,
) -> String {
    let m = &input.micad;
    let mut planned: Vec<Pose2> = input.groups.iter().map(|g| g.pose).collect();
    planned.push(input.final_pose);
    let p0 = input.path.at(0.0);
    let discs: Vec<(Point2, Real)> = m.centers.iter().map(|c| (p0.apply(c), m.radius)).collect();
    paths(
        &m.polygon,
        m.robot_radius,
        &planned,
        &input.obstacles,
        &discs,
        runs,
        title,
    )
}

fn paths(
    poly: &ConvexPolygon,
    radius: Real,
    planned: &[Pose2],
    obstacles: &[ConvexPolygon],
    discs: &[(Point2, Real)],
    runs: &[&[(Pose2, [Point2; 3])]],
    title: &str,
) -> String {
    let place = |p: &Pose2| -> Vec<Point2> { poly.vertices().iter().map(|v| p.apply(v)).collect() };
    let mut pts: Vec<Point2> = planned.iter().flat_map(&place).collect();
    for o in obstacles {
        pts.extend(o.vertices().iter().copied());
    }
    for r in runs {
        pts.extend(r.iter().map(|(p, _)| Point2::from(p.translation)));
    }
    let b = Bounds::around(pts, 0.08);
    let mut svg = Svg::new(b, 640.0);
    svg.set_title(title);
    for o in obstacles {
        svg.polygon(o.vertices(), &Style::filled("#bbb", "#666", 1.0));
    }
    for p in planned {
        svg.polygon(&place(p), &Style::stroke("#aaa", 0.6));
    }
    for (c, r) in discs {
        svg.circle(*c, *r, &Style::stroke("#333", 0.8).dashed("2,2"));
    }
    for (i, r) in runs.iter().enumerate() {
        let c = PALETTE[i % PALETTE.len()];
        let path: Vec<Point2> = r.iter().map(|(p, _)| Point2::from(p.translation)).collect();
        svg.polyline(&path, &Style::stroke(c, 1.4));
        if let Some((p, q)) = r.last() {
            svg.polygon(&place(p), &Style::stroke(c, 1.2));
            for c2 in q {
                svg.circle(*c2, radius, &Style::stroke(c, 0.6).dashed("3,3"));
            }
        }
        if let Some(a) = path.first() {
            svg.dot(*a, 3.0, c);
        }
    }
    svg.render()
}
