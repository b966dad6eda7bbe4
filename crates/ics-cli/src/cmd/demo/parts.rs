//! Demo section: the built-in parts.

use crate::report::{figure, table, Report, Section};
use ics_core::math::{Point2, Vector3};
use ics_core::report::{PartReport, PartShow};
use ics_io::{library, Part};
use ics_viz::{Bounds, SolidView, Style, Svg, PALETTE};

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let mut html = String::from("<p>The built-in part library (<code>ics part list</code>). Solids are drawn from two viewpoints with face numbers; polygons with edge numbers (edge k runs from vertex k to vertex k+1). Each part's JSON is what <code>ics part show NAME --json</code> prints.</p>\n");
    let mut rows = Vec::new();
    for b in library::BUILTINS {
        let part = library::builtin(b.name).expect("builtin");
        let (v, figs) = match &part {
            Part::Polyhedron { name, solid } => {
                let mut figs = String::new();
                for (k, dir) in [
                    Vector3::new(-1.0, -0.7, -0.55),
                    Vector3::new(0.8, -0.9, 0.35),
                ]
                .iter()
                .enumerate()
                {
                    let mut view = SolidView::new(*dir, Vector3::z());
                    view.add_solid(solid, PALETTE[5], 1.0);
                    for f in 0..solid.face_count() {
                        if (view_dot(dir, &solid.normal(f))) > 0.0 {
                            view.add_label(solid.face_center(f), &format!("{f}"));
                        }
                    }
                    let file = format!("parts/{name}-{k}.svg");
                    r.write(
                        &file,
                        &view.render(320.0, &format!("{name}, view {}", k + 1)),
                    )?;
                    figs.push_str(&figure(&file, &format!("{name}: view {}", k + 1)));
                }
                rows.push(vec![
                    format!("<code>{name}</code>"),
                    b.description.into(),
                    format!(
                        "{} vertices, {} faces, volume {:.4}",
                        solid.vertices().len(),
                        solid.face_count(),
                        solid.volume()
                    ),
                ]);
                (PartReport::polyhedron(name, solid), figs)
            }
            Part::Polygon { name, polygon } => {
                let mut svg = Svg::new(
                    Bounds::around(polygon.vertices().iter().copied(), 0.15),
                    320.0,
                );
                svg.set_title(name);
                svg.polygon(
                    polygon.vertices(),
                    &Style::filled("#cfe3f5", "#1d4f7a", 1.5),
                );
                for k in 0..polygon.len() {
                    let (a, b) = polygon.edge(k);
                    let m = nalgebra::center(&a, &b)
                        - polygon.edge_normal(k) * polygon.diameter() * 0.06;
                    svg.text(Point2::new(m.x, m.y), &format!("{k}"), 12.0, "#1d4f7a");
                }
                let file = format!("parts/{name}.svg");
                r.write(&file, &svg.render())?;
                rows.push(vec![
                    format!("<code>{name}</code>"),
                    b.description.into(),
                    format!("{} vertices, area {:.2}", polygon.len(), polygon.area()),
                ]);
                (PartReport::polygon(name, polygon), figure(&file, name))
            }
        };
        r.write_doc(
            &format!("parts/{}.json", part.name()),
            "part show",
            &PartShow { part: v },
        )?;
        html.push_str(&format!(
            "<h3>{}</h3>{figs}<p><a href=\"parts/{}.json\">{}.json</a></p>\n",
            part.name(),
            part.name(),
            part.name()
        ));
    }
    let t = table(&["name", "description", "size"], &rows);
    html.insert_str(html.find('\n').map(|i| i + 1).unwrap_or(0), &t);
    r.add(Section {
        id: "parts".into(),
        title: "Built-in parts".into(),
        html,
    });
    Ok(())
}

fn view_dot(dir: &Vector3, inward: &Vector3) -> f64 {
    // A face faces the camera when its outward normal points against the view.
    (-inward).dot(&-dir)
}
