//! Demo section: mobility theory of chapter 2 and §3.3.

use crate::report::{figure, table, Report, Section};
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point3, Real, Vector3};
use ics_core::mobility::*;
use ics_core::{shapes, Tolerances};
use ics_viz::{Bounds, SolidView, Style, Svg, PALETTE};

fn planar_case(
    r: &Report,
    name: &str,
    poly: &ConvexPolygon,
    contacts: &[DiscContact],
) -> anyhow::Result<(String, Vec<String>)> {
    let tol = Tolerances::default();
    let m = classify2(contacts, &tol);
    let mut svg = Svg::new(Bounds::around(poly.vertices().iter().copied(), 0.35), 300.0);
    svg.set_title(name);
    svg.polygon(poly.vertices(), &Style::filled("#dde8f3", "#1d4f7a", 1.5));
    for c in contacts {
        let rr = c.radius.max(poly.diameter() * 0.03);
        let center = c.point - c.normal * rr;
        svg.circle(center, rr, &Style::filled("#333", "#000", 1.0));
    }
    let (verdict, detail) = match &m {
        Mobility2::SecondOrderImmobile { weights, margin } => {
            let st = stability2(contacts, weights, 1e-12);
            (
                "second-order immobile",
                format!(
                    "margin {margin:.4}; stiffness test: {}",
                    if st.is_stable() { "stable" } else { "unstable" }
                ),
            )
        }
        Mobility2::FormClosure { .. } => ("form closure", String::new()),
        Mobility2::Mobile {
            escape_twist,
            order,
        } => {
            // Draw the escape: the body's centroid moved along the twist.
            let c = poly.centroid();
            let v = escape_twist.velocity_at(&c);
            let s = poly.diameter() * 0.35 / v.norm().max(1e-9);
            svg.arrow(c, c + v * s, "#c0392b", 2.5);
            (
                "mobile",
                format!(
                    "escape twist ({:.3}, {:.3}, {:.3}), {order:?} order",
                    escape_twist.0.x, escape_twist.0.y, escape_twist.0.z
                ),
            )
        }
        Mobility2::Indeterminate { reason } => ("indeterminate", reason.clone()),
    };
    let file = format!("mobility/{name}.svg");
    r.write(&file, &svg.render())?;
    r.write_doc(
        &format!("mobility/{name}.json"),
        "mobility",
        &MobilityReport::planar(name, contacts, &m),
    )?;
    Ok((
        figure(&file, &format!("{name}: {verdict}")),
        vec![name.to_string(), verdict.into(), detail],
    ))
}

fn midpoints(p: &ConvexPolygon, edges: &[usize]) -> Vec<DiscContact> {
    edges
        .iter()
        .map(|&k| {
            let (a, b) = p.edge(k);
            DiscContact {
                point: nalgebra::center(&a, &b),
                normal: p.edge_normal(k),
                radius: 0.0,
            }
        })
        .collect()
}

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let mut figs = String::new();
    let mut rows = Vec::new();
    let tri = shapes::equilateral_triangle(1.0);
    let (f, row) = planar_case(r, "triangle-midpoints", &tri, &midpoints(&tri, &[0, 1, 2]))?;
    figs.push_str(&f);
    rows.push(row);
    let sq = ConvexPolygon::regular(
        4,
        std::f64::consts::FRAC_1_SQRT_2,
        std::f64::consts::FRAC_PI_4,
    );
    let (f, row) = planar_case(
        r,
        "square-three-midpoints",
        &sq,
        &midpoints(&sq, &[0, 1, 2]),
    )?;
    figs.push_str(&f);
    rows.push(row);
    // A triangle held off the midpoints: normals not concurrent, the body
    // rotates away at first order.
    let off: Vec<DiscContact> = (0..3)
        .map(|k| {
            let (a, b) = tri.edge(k);
            DiscContact {
                point: a + (b - a) * 0.3,
                normal: tri.edge_normal(k),
                radius: 0.0,
            }
        })
        .collect();
    let (f, row) = planar_case(r, "triangle-off-centre", &tri, &off)?;
    figs.push_str(&f);
    rows.push(row);

    // Tetrahedron with spherical fingers at the face centroids (§3.3).
    let tol = Tolerances::default();
    let t = shapes::regular_tetrahedron(2.0);
    let contacts: Vec<SphereContact> = (0..4)
        .map(|f| SphereContact {
            point: t.face_center(f),
            normal: t.normal(f),
            radius: 0.15,
        })
        .collect();
    let m = classify3(&contacts, &tol);
    let mut view = SolidView::new(Vector3::new(-1.0, -0.7, -0.5), Vector3::z());
    view.add_solid(&t, PALETTE[5], 0.85);
    for c in &contacts {
        view.add_sphere(c.point - c.normal * c.radius, c.radius, "#444");
    }
    r.write(
        "mobility/tetrahedron-centroids.svg",
        &view.render(320.0, "tetrahedron, 4 spherical fingers"),
    )?;
    figs.push_str(&figure(
        "mobility/tetrahedron-centroids.svg",
        "regular tetrahedron with four spherical fingers at its face centroids",
    ));
    let (verdict, detail) = match &m {
        Mobility3::SecondOrderImmobile {
            weights, curvature, ..
        } => {
            let st = stability3(&contacts, weights, 1e-12);
            (
                "second-order immobile",
                format!(
                    "K = {:.4}·I (hand calculation: −(2/3)(ρ + r) = {:.4}); stiffness test: {}",
                    curvature[(0, 0)],
                    -(2.0 / 3.0) * (2.0 / (2.0 * 6f64.sqrt()) + 0.15),
                    if st.is_stable() { "stable" } else { "unstable" }
                ),
            )
        }
        other => ("unexpected", format!("{other:?}")),
    };
    r.write_doc(
        "mobility/tetrahedron-centroids.json",
        "mobility",
        &MobilityReport::spatial("tetrahedron-centroids", &contacts, &m),
    )?;
    rows.push(vec!["tetrahedron-centroids".into(), verdict.into(), detail]);
    // Agreement of the two tests on random fixtures.
    let (agree, total) = random_agreement(500);
    rows.push(vec![
        "500 random 4-finger equilibrium fixtures".into(),
        format!("{agree}/{total} agree"),
        "second-order test (K negative definite) vs stiffness test (F + S positive definite), §3.3.2".into(),
    ]);
    let html = format!(
        "<p>Frictionless point and disc/sphere fingers, classified by <code>ics_core::mobility</code> (also available as <code>ics mobility FILE</code>). Three fingers at the edge midpoints of an equilateral triangle are in equilibrium, not in force closure, yet second-order immobile (§2.3); a square with three midpoint fingers slides away (red arrow: the escape twist applied to the centroid).</p>\n{}\n{figs}",
        table(&["case", "verdict", "details"], &rows)
    );
    r.add(Section {
        id: "mobility".into(),
        title: "Mobility theory (ch. 2, §3.3)".into(),
        html,
    });
    Ok(())
}

fn random_agreement(n: u64) -> (usize, usize) {
    use ics_core::rng::SplitMix64;
    let tol = Tolerances::default();
    let mut agree = 0;
    let mut total = 0;
    for seed in 0..n {
        let mut rng = SplitMix64::new(seed);
        let ns: Vec<Vector3> = (0..3).map(|_| rng.unit3()).collect();
        let l: Vec<Real> = (0..3).map(|_| rng.uniform(0.2, 1.0)).collect();
        let s = ns[0] * l[0] + ns[1] * l[1] + ns[2] * l[2];
        if s.norm() < 0.2 {
            continue;
        }
        let n4 = -s / s.norm();
        let pts: Vec<Vector3> = (0..3)
            .map(|_| {
                Vector3::new(
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                    rng.uniform(-1.0, 1.0),
                )
            })
            .collect();
        let tau =
            pts[0].cross(&ns[0]) * l[0] + pts[1].cross(&ns[1]) * l[1] + pts[2].cross(&ns[2]) * l[2];
        // Project the torque so that it is orthogonal to n4 (move p3).
        let d = Vector3::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        );
        let den = l[2] * d.cross(&ns[2]).dot(&n4);
        if den.abs() < 0.05 {
            continue;
        }
        let p3 = pts[2] + d * (-tau.dot(&n4) / den);
        let tau =
            pts[0].cross(&ns[0]) * l[0] + pts[1].cross(&ns[1]) * l[1] + p3.cross(&ns[2]) * l[2];
        let p4 = n4.cross(&(-tau / s.norm()));
        let all = [(pts[0], ns[0]), (pts[1], ns[1]), (p3, ns[2]), (p4, n4)];
        let c: Vec<SphereContact> = all
            .iter()
            .map(|(p, n)| SphereContact {
                point: Point3::from(*p),
                normal: *n,
                radius: 0.1,
            })
            .collect();
        let lam = [l[0], l[1], l[2], s.norm()];
        let tot: Real = lam.iter().sum();
        let w: Vec<Real> = lam.iter().map(|x| x / tot).collect();
        let kmax = nalgebra::SymmetricEigen::new(curvature_matrix3(&c, &w))
            .eigenvalues
            .max();
        if kmax.abs() < 1e-6 {
            continue;
        }
        total += 1;
        if classify3(&c, &tol).is_immobile() == stability3(&c, &w, 1e-12).is_stable() {
            agree += 1;
        }
    }
    (agree, total)
}
