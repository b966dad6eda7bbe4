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
    let placed = part.placed(&g.pose);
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
    let placed = part.placed(&g.pose);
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

/// The maximum ICS region of a grasp as slices `T(δ*, θ)` over its
/// orientation range, stacked along θ (Fig. 4.13): x and y in the plane,
/// θ vertical (scaled for display). The immobilizing configuration is the
/// red dot.
pub fn ics_slices(ics: &ics_gripper::GraspIcs, title: &str) -> String {
    use ics_core::math::{Point3, Vector3};
    let (a, b) = ics.theta_range;
    let n = 15;
    let tri0 = ics.vertices(ics.delta_star, ics.theta0);
    let size = (tri0[0] - tri0[1])
        .norm()
        .max((tri0[1] - tri0[2]).norm())
        .max((tri0[0] - tri0[2]).norm())
        .max(1e-6);
    let zscale = 2.0 * size / (b - a).max(1e-6);
    let mut view = crate::SolidView::new(Vector3::new(-0.8, -1.0, -0.55), Vector3::z());
    for k in 0..=n {
        let th = a + (b - a) * k as Real / n as Real;
        let v = ics.vertices(ics.delta_star, th);
        let z = (th - ics.theta0) * zscale;
        let f = k as Real / n as Real;
        let col = format!(
            "#{:02x}{:02x}{:02x}",
            (40.0 + 200.0 * f) as u8,
            (110.0 + 60.0 * (1.0 - f)) as u8,
            (220.0 - 150.0 * f) as u8
        );
        view.add_polygon(
            v.iter().map(|p| Point3::new(p.x, p.y, z)).collect(),
            Style::filled(&col, "#333", 0.6).with_opacity(0.75),
        );
    }
    let (x0, y0) = {
        let v = ics.vertices(ics.delta0, ics.theta0);
        (v[0].x, v[0].y)
    };
    view.add_sphere(Point3::new(x0, y0, 0.0), size * 0.04, "#c00");
    view.add_label(
        Point3::new(x0, y0, (b - ics.theta0) * zscale),
        &format!("θ'' = {b:.3}"),
    );
    view.add_label(
        Point3::new(x0, y0, (a - ics.theta0) * zscale),
        &format!("θ' = {a:.3}"),
    );
    view.render(380.0, title)
}

/// The contact sinusoid and the critical sinusoids of a grasp (Fig. 4.10):
/// δ* is the lowest critical configuration with `E ≥ 0`, either the minimum
/// of a critical sinusoid (a) or its intersection with the contact
/// sinusoid (b).
pub fn ics_sinusoids(ics: &ics_gripper::GraspIcs, title: &str) -> String {
    let s = &ics.sinusoid;
    let t0 = s.theta0();
    let lo = s.delta0();
    let hi = ics.delta_star + 2.0 * (ics.delta_star - lo).max(0.05 * s.amplitude);
    let mut extra = Vec::new();
    for c in &ics.critical {
        let mut pts = Vec::new();
        let mut any = false;
        for k in 0..=300 {
            let th = t0 - PI + 2.0 * PI * k as Real / 300.0;
            match c.delta_at(th) {
                Some(d) if d >= lo - 0.2 * (hi - lo) && d <= hi => {
                    pts.push((th, d));
                    any = true;
                }
                _ => pts.push((th, Real::NAN)),
            }
        }
        if any {
            extra.push((
                if extra.is_empty() {
                    "critical sinusoids (4.9)".to_string()
                } else {
                    String::new()
                },
                pts,
            ));
        }
    }
    let mut plot = Plot::new(title, "θ (rad)", "jaw separation δ");
    let contact: Vec<(Real, Real)> = (0..=300)
        .map(|k| {
            let th = t0 - PI + 2.0 * PI * k as Real / 300.0;
            (th, s.delta_at(th))
        })
        .collect();
    plot.add(Series::line(
        "contact sinusoid (4.4)",
        contact,
        PALETTE[0],
        2.5,
    ));
    for (label, pts) in extra {
        plot.add(Series::line(&label, pts, PALETTE[1], 1.0).dashed());
    }
    plot.add(Series::markers(
        "immobilizing (θ₀, δ₀)",
        vec![(t0, lo)],
        "#c00",
    ));
    if let Some(e) = ics.event {
        plot.add(Series::markers(
            &format!("critical ({:?})", e.kind),
            vec![(e.theta, ics.delta_star)],
            "#000",
        ));
    }
    plot.hlines.push((ics.delta_star, "δ*".into()));
    plot.vlines.push((ics.theta_range.0, "θ'".into()));
    plot.vlines.push((ics.theta_range.1, "θ''".into()));
    plot.yrange = Some((lo - 0.1 * (hi - lo), hi));
    plot.xrange = Some((t0 - PI, t0 + PI));
    plot.render(560.0, 340.0)
}

/// A strip of a manipulation plan (either planner): one panel per step
/// with the pins set for that step (their height in step units beside
/// them) and the part's outline after it (the previous outline dashed; a
/// caged step's outline, an estimate of where the part is, dotted).
pub fn plan_strip(
    part: &ConvexPolyhedron,
    p: &GripperParams,
    steps: &[ics_gripper::PlanStep],
    title: &str,
) -> String {
    let cols = 6usize.min(steps.len().max(1));
    let rows = steps.len().div_ceil(cols);
    let cell = 150.0;
    let k = p.grid as Real;
    let world = (k + 2.0) * p.pitch;
    let s = cell / world;
    let (w, h) = (cols as Real * cell, rows as Real * cell + 24.0);
    let mut out = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.1} {h:.1}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"6\" y=\"16\" font-family=\"sans-serif\" font-size=\"13\">{}</text>\n",
        crate::escape(title)
    );
    let outline = |st: &ics_gripper::PlanStep| -> Vec<Point2> {
        let placed = part.placed(&st.pose_after.part_pose);
        let pts: Vec<Point2> = placed
            .vertices()
            .iter()
            .map(|v| Point2::new(v.x, v.y))
            .collect();
        convex_hull2(&pts, 1e-12)
    };
    for (i, st) in steps.iter().enumerate() {
        let ox = (i % cols) as Real * cell;
        let oy = 24.0 + (i / cols) as Real * cell;
        let tx = |q: Point2| {
            (
                ox + (q.x + 1.5 * p.pitch) * s,
                oy + cell - (q.y + 1.5 * p.pitch) * s,
            )
        };
        out.push_str(&format!(
            "<clipPath id=\"panel{i}\"><rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\"/></clipPath><g clip-path=\"url(#panel{i})\">\n",
            ox + 2.0,
            oy + 2.0,
            cell - 4.0,
            cell - 4.0
        ));
        out.push_str(&format!("<rect x=\"{:.1}\" y=\"{:.1}\" width=\"{:.1}\" height=\"{:.1}\" fill=\"#f6f6f6\" stroke=\"#ccc\"/>\n", ox + 2.0, oy + 2.0, cell - 4.0, cell - 4.0));
        for a in 0..p.grid {
            for b in 0..p.grid {
                let (x, y) = tx(Point2::new(a as Real * p.pitch, b as Real * p.pitch));
                out.push_str(&format!(
                    "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"1.5\" fill=\"#bbb\"/>\n"
                ));
            }
        }
        let poly = |pts: &[Point2], style: &str| -> String {
            let d: Vec<String> = pts
                .iter()
                .map(|q| {
                    let (x, y) = tx(*q);
                    format!("{x:.1},{y:.1}")
                })
                .collect();
            format!("<polygon points=\"{}\" {style}/>\n", d.join(" "))
        };
        if i > 0 {
            out.push_str(&poly(
                &outline(&steps[i - 1]),
                "fill=\"none\" stroke=\"#888\" stroke-dasharray=\"3 2\"",
            ));
        }
        let style = match st.kind {
            ics_gripper::StepKind::Immobilize => {
                "fill=\"#cfe3f5\" fill-opacity=\"0.8\" stroke=\"#1d4f7a\" stroke-width=\"1.2\""
            }
            ics_gripper::StepKind::Cage => {
                "fill=\"#f5e6cf\" fill-opacity=\"0.6\" stroke=\"#7a4f1d\" stroke-width=\"1.2\" stroke-dasharray=\"1 2\""
            }
        };
        out.push_str(&poly(&outline(st), style));
        for &(c, r, hh) in &st.pins {
            let (x, y) = tx(Point2::new(c as Real * p.pitch, r as Real * p.pitch));
            out.push_str(&format!(
                "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"{:.1}\" fill=\"{}\"/>\n<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"8\" fill=\"#555\">{hh:.2}</text>\n",
                (p.pin_radius * s).max(2.5),
                PALETTE[1],
                x + 3.0,
                y - 3.0
            ));
        }
        let label = match st.kind {
            ics_gripper::StepKind::Immobilize => format!("step {i}"),
            ics_gripper::StepKind::Cage => format!("step {i} (caged)"),
        };
        out.push_str(&format!("<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"11\">{label}</text>\n</g>\n", ox + 6.0, oy + 14.0));
    }
    out.push_str("</svg>\n");
    out
}
