//! Pictures of the pin-array gripper (thesis ch. 4).

use crate::{Bounds, Plot, Series, Style, Svg, PALETTE};
use ics_core::geometry::{convex_hull2, ConvexPolyhedron};
use ics_core::math::{Point2, Real};
use ics_gripper::{ContactSinusoid, Grasp, GripperParams};
use std::f64::consts::PI;

/// A top view of a grasp: the K×K pin grid (the prototype shifted so that
/// its lowest column and row are 0), the three pins used with their height
/// indices, the part's outline at the grasp pose, its upper edges, the
/// bottom face (dashed) and the contact points.
pub fn grasp_top_view(
    part: &ConvexPolyhedron,
    g: &Grasp,
    p: &GripperParams,
    title: &str,
) -> String {
    let cells = g.cells();
    let minc = cells.iter().map(|c| c[0]).min().unwrap_or(0);
    let minr = cells.iter().map(|c| c[1]).min().unwrap_or(0);
    let shift = ics_core::math::Vector2::new(-minc as Real * p.pitch, -minr as Real * p.pitch);
    let placed = part.transformed(&g.rotation, &g.translation);
    let k = p.grid as Real;
    let mut pts: Vec<Point2> = placed
        .vertices()
        .iter()
        .map(|v| Point2::new(v.x, v.y) + shift)
        .collect();
    pts.push(Point2::new(-0.5 * p.pitch, -0.5 * p.pitch));
    pts.push(Point2::new((k - 0.5) * p.pitch, (k - 0.5) * p.pitch));
    let mut svg = Svg::new(Bounds::around(pts.iter().copied(), 0.05), 360.0);
    svg.set_title(title);
    // Plate.
    svg.polygon(
        &[
            Point2::new(-0.5 * p.pitch, -0.5 * p.pitch),
            Point2::new((k - 0.5) * p.pitch, -0.5 * p.pitch),
            Point2::new((k - 0.5) * p.pitch, (k - 0.5) * p.pitch),
            Point2::new(-0.5 * p.pitch, (k - 0.5) * p.pitch),
        ],
        &Style::filled("#f4f4f4", "#999", 1.0),
    );
    for i in 0..p.grid {
        for j in 0..p.grid {
            svg.circle(
                Point2::new(i as Real * p.pitch, j as Real * p.pitch),
                p.pitch * 0.08,
                &Style::fill("#c8c8c8"),
            );
        }
    }
    // Part outline and edges.
    let outline = convex_hull2(&pts[..placed.vertices().len()], 1e-12);
    svg.polygon(
        &outline,
        &Style::filled("#cfe3f5", "#1d4f7a", 1.5).with_opacity(0.85),
    );
    for ((a, b), _) in placed.edges() {
        let pa = Point2::new(placed.vertex(a).x, placed.vertex(a).y) + shift;
        let pb = Point2::new(placed.vertex(b).x, placed.vertex(b).y) + shift;
        svg.line(pa, pb, &Style::stroke("#1d4f7a", 0.8));
    }
    let bottom: Vec<Point2> = placed
        .face_vertices(g.bottom_face)
        .iter()
        .map(|v| Point2::new(v.x, v.y) + shift)
        .collect();
    svg.polygon(&bottom, &Style::stroke("#555", 1.0).dashed("5 3"));
    // Pins and contacts.
    for i in 0..3 {
        let c = Point2::new(g.pin_tips[i].x, g.pin_tips[i].y) + shift;
        svg.circle(
            c,
            p.pin_radius,
            &Style::filled(PALETTE[1], "#000", 1.0).with_opacity(0.8),
        );
        svg.text(
            c + ics_core::math::Vector2::new(p.pin_radius, p.pin_radius),
            &format!("{} (h{})", i + 1, g.pins[i][2]),
            11.0,
            "#000",
        );
        let q = Point2::new(g.contacts[i].x, g.contacts[i].y) + shift;
        svg.dot(q, 3.0, "#c00");
    }
    svg.render()
}

/// The contact sinusoid `δ = A cos(θ − α) + B` of a grasp (Fig. 4.8):
/// below it at least one pin penetrates its face plane; above it the
/// triangle `T(δ, θ)` of free positions is non-empty. Its minimum is the
/// immobilizing configuration `(θ₀, δ₀)`; optional extra curves (for example
/// critical sinusoids) and the level `delta_star` are drawn when given.
pub fn sinusoid_plot(
    s: &ContactSinusoid,
    extra: &[(String, Vec<(Real, Real)>)],
    delta_star: Option<Real>,
    title: &str,
) -> String {
    let t0 = s.theta0();
    let n = 400;
    let pts: Vec<(Real, Real)> = (0..=n)
        .map(|k| {
            let th = t0 - PI + 2.0 * PI * k as Real / n as Real;
            (th, s.delta_at(th))
        })
        .collect();
    let mut plot = Plot::new(title, "θ (rad)", "jaw separation δ");
    plot.add(Series::line(
        "contact sinusoid E(δ, θ) = 0",
        pts,
        PALETTE[0],
        2.5,
    ));
    for (i, (label, curve)) in extra.iter().enumerate() {
        plot.add(
            Series::line(label, curve.clone(), PALETTE[(i + 1) % PALETTE.len()], 1.2).dashed(),
        );
    }
    plot.add(Series::markers(
        "immobilizing (θ₀, δ₀)",
        vec![(t0, s.delta0())],
        "#c00",
    ));
    plot.hlines.push((s.delta0(), "δ₀".into()));
    plot.hlines.push((s.offset + s.amplitude, "δ_max".into()));
    if let Some(d) = delta_star {
        plot.hlines.push((d, "δ*".into()));
        if let Some((a, b)) = s.orientation_range(d) {
            plot.vlines.push((a, "θ'".into()));
            plot.vlines.push((b, "θ''".into()));
        }
    }
    plot.notes.push((
        t0,
        s.delta0() + 1.1 * s.amplitude,
        "T(δ, θ) non-empty".into(),
    ));
    plot.notes.push((
        t0 + 0.75 * PI,
        s.delta0() + 0.35 * s.amplitude,
        "a pin penetrates".into(),
    ));
    plot.xrange = Some((t0 - PI, t0 + PI));
    plot.render(560.0, 340.0)
}

/// A 3D view of a grasp: the part at its pose on the bottom plate, the
/// three pin tips (spheres) with their rods.
pub fn grasp_view3d(part: &ConvexPolyhedron, g: &Grasp, p: &GripperParams, title: &str) -> String {
    use ics_core::math::{Point3, Vector3};
    let placed = part.transformed(&g.rotation, &g.translation);
    let mut view = crate::SolidView::new(Vector3::new(-0.9, -1.3, -0.8), Vector3::z());
    let (mut x0, mut y0, mut x1, mut y1) = (
        Real::INFINITY,
        Real::INFINITY,
        Real::NEG_INFINITY,
        Real::NEG_INFINITY,
    );
    for v in placed.vertices().iter().chain(g.pin_tips.iter()) {
        x0 = x0.min(v.x);
        y0 = y0.min(v.y);
        x1 = x1.max(v.x);
        y1 = y1.max(v.y);
    }
    let m = 0.6 * p.pitch;
    view.add_polygon(
        vec![
            Point3::new(x0 - m, y0 - m, 0.0),
            Point3::new(x1 + m, y0 - m, 0.0),
            Point3::new(x1 + m, y1 + m, 0.0),
            Point3::new(x0 - m, y1 + m, 0.0),
        ],
        Style::filled("#e9e9e9", "#aaa", 0.8),
    );
    view.add_solid(&placed, PALETTE[5], 1.0);
    let top = g.pin_tips.iter().map(|t| t.z).fold(0.0, Real::max) + 1.5 * p.pitch;
    for t in &g.pin_tips {
        view.add_segment(*t, Point3::new(t.x, t.y, top), Style::stroke("#555", 2.0));
        view.add_sphere(*t, p.pin_radius, PALETTE[1]);
    }
    view.render(360.0, title)
}
