//! Pictures of modular fixtures (Fig. 3.7): the placed part between the
//! two plates, with the spherical locators on their posts, from two
//! viewpoints side by side.

use crate::svg::Style;
use crate::{SolidView, PALETTE};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Point3, Real, Vector3};
use ics_fixture::enumerate::plate_levels;
use ics_fixture::{Fixture, FixtureParams};

/// One view of a fixture along `view` (from the eye into the scene).
pub fn fixture_view3d(
    part: &ConvexPolyhedron,
    f: &Fixture,
    p: &FixtureParams,
    view: Vector3,
    title: &str,
) -> String {
    let placed = part.placed(&f.pose);
    let [z1, z2] = plate_levels(&f.locators, f.plate_separation, p);
    let mut sv = SolidView::new(view, Vector3::z());
    let (mut x0, mut y0, mut x1, mut y1) = (
        Real::INFINITY,
        Real::INFINITY,
        Real::NEG_INFINITY,
        Real::NEG_INFINITY,
    );
    for v in placed.vertices().iter().chain(f.locator_centers.iter()) {
        x0 = x0.min(v.x);
        y0 = y0.min(v.y);
        x1 = x1.max(v.x);
        y1 = y1.max(v.y);
    }
    let m = 0.6 * p.pitch;
    let rect = |z: Real| {
        vec![
            Point3::new(x0 - m, y0 - m, z),
            Point3::new(x1 + m, y0 - m, z),
            Point3::new(x1 + m, y1 + m, z),
            Point3::new(x0 - m, y1 + m, z),
        ]
    };
    sv.add_polygon(
        rect(z1),
        Style::filled("#d8d8d8", "#999", 0.8).with_opacity(0.9),
    );
    sv.add_polygon(
        rect(z2),
        Style::filled("#d8d8d8", "#999", 0.8).with_opacity(0.35),
    );
    sv.add_solid(&placed, PALETTE[5], 0.82);
    for (i, c) in f.locator_centers.iter().enumerate() {
        let base = if f.locators[i].plate == 1 { z1 } else { z2 };
        sv.add_segment(*c, Point3::new(c.x, c.y, base), Style::stroke("#555", 2.5));
        let col = if f.locators[i].plate == 1 {
            PALETTE[1]
        } else {
            PALETTE[2]
        };
        sv.add_sphere(*c, p.locator_radius, col);
        sv.add_label(
            *c + Vector3::new(0.0, 0.0, 0.6 * p.locator_radius + 0.05),
            &format!("{}", i + 1),
        );
    }
    sv.render(340.0, title)
}

/// Two views of a fixture side by side in one SVG (as in Fig. 3.7).
///
/// ```
/// use ics_fixture::{all_fixtures, FixtureParams, Pruning, TypeSelection};
/// use ics_core::shapes;
/// let part = shapes::builtin_tetrahedron();
/// let p = FixtureParams { grid: 2, heights: 3, ..FixtureParams::default() };
/// let set = all_fixtures(&part, &p, TypeSelection::I, Pruning::Full).unwrap();
/// let svg = ics_viz::fixture::fixture_views(&part, &set.fixtures[0], &p, "fixture 0");
/// assert_eq!(svg.matches("<svg").count(), 3);
/// ```
pub fn fixture_views(
    part: &ConvexPolyhedron,
    f: &Fixture,
    p: &FixtureParams,
    title: &str,
) -> String {
    let a = fixture_view3d(part, f, p, Vector3::new(-0.9, -1.3, -0.55), title);
    let b = fixture_view3d(part, f, p, Vector3::new(1.2, -0.4, -0.25), "");
    let size = |s: &str| -> (Real, Real) {
        let grab = |key: &str| -> Real {
            let i = s.find(key).map(|i| i + key.len()).unwrap_or(0);
            s[i..]
                .split('"')
                .next()
                .and_then(|t| t.parse().ok())
                .unwrap_or(300.0)
        };
        (grab("width=\""), grab("height=\""))
    };
    let (wa, ha) = size(&a);
    let (wb, hb) = size(&b);
    let b = b.replacen("<svg ", &format!("<svg x=\"{wa:.0}\" "), 1);
    format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\">\n{a}{b}</svg>\n",
        w = wa + wb,
        h = ha.max(hb)
    )
}
