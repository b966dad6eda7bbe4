//! Demo section: scan conversion (§3.4.4) and the numerical solvers.

use crate::report::{figure, table, Report, Section};
use ics_core::homotopy::{solve_total_degree, HomotopyOptions, PolySystem, Polynomial};
use ics_core::lattice::*;
use ics_core::math::{Point2, Point3};
use ics_core::roots::TrigQuadratic;
use ics_viz::{Bounds, Style, Svg};
use std::time::Instant;

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    // Fig. 3.5: lattice points in the intersection of two circular shells.
    let shells = [
        CircularShell::new(Point2::new(0.0, 0.0), 7.5, 10.2),
        CircularShell::new(Point2::new(9.0, 4.0), 4.0, 8.3),
    ];
    let bounds = IndexBox::symmetric(14);
    let mut pts = Vec::new();
    let st = scan_shells2(&shells, &Lattice2::unit(), &bounds, |p| pts.push(p));
    let brute = brute_force_shells2(&shells, &Lattice2::unit(), &bounds);
    let mut svg = Svg::new(Bounds::new(-12.0, -12.0, 19.0, 15.0), 460.0);
    svg.set_title("Fig. 3.5: scan conversion of two circular shells");
    let mut rows_seen = std::collections::BTreeSet::new();
    for p in &pts {
        rows_seen.insert(p[1]);
    }
    for s in &shells {
        svg.circle(s.center, s.outer, &Style::stroke("#1d4f7a", 1.2));
        svg.circle(
            s.center,
            s.inner,
            &Style::stroke("#1d4f7a", 1.2).dashed("4 3"),
        );
    }
    for j in -12..=15 {
        for i in -12..=19 {
            svg.dot(Point2::new(i as f64, j as f64), 1.2, "#bbb");
        }
    }
    for p in &pts {
        svg.dot(Point2::new(p[0] as f64, p[1] as f64), 3.0, "#d55e00");
    }
    r.write("core/scan-conversion.svg", &svg.render())?;
    let shells3 = [
        SphericalShell::new(Point3::origin(), 6.0, 8.0),
        SphericalShell::new(Point3::new(7.0, 3.0, 1.0), 5.0, 7.5),
        SphericalShell::new(Point3::new(2.0, 7.0, -2.0), 4.0, 7.0),
    ];
    let b3 = IndexBox::symmetric(20);
    let t0 = Instant::now();
    let s3 = scan_shells3(&shells3, &Lattice3::unit(), &b3, |_| {});
    let t_scan = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    let n3 = brute_force_shells3(&shells3, &Lattice3::unit(), &b3).len();
    let t_brute = t0.elapsed().as_secs_f64();
    let scan = ScanDemo {
        shells2: ScanCounts {
            found: st.found as u64,
            rows: st.rows as u64,
            planes: None,
            tested: st.tested as u64,
            brute_force_found: brute.len() as u64,
            box_points: bounds.volume(),
            scan_seconds: None,
            brute_force_seconds: None,
        },
        shells3: ScanCounts {
            found: s3.found as u64,
            rows: s3.rows as u64,
            planes: Some(s3.planes as u64),
            tested: s3.tested as u64,
            brute_force_found: n3 as u64,
            box_points: b3.volume(),
            scan_seconds: Some(t_scan),
            brute_force_seconds: Some(t_brute),
        },
    };
    r.write(
        "core/scan-conversion.json",
        &(ics_core::output::to_string_pretty(&scan)? + "\n"),
    )?;

    // Homotopy continuation on a hand-made system with real and complex roots.
    let mut f = Polynomial::new(2);
    f.add_real(1.0, &[2, 0]);
    f.add_real(-1.0, &[0, 0]);
    let mut g = Polynomial::new(2);
    g.add_real(1.0, &[0, 2]);
    g.add_real(-1.0, &[1, 0]);
    let res = solve_total_degree(&PolySystem::new(vec![f, g]), &HomotopyOptions::default());
    let demo = HomotopyDemo {
        system: ["x^2 - 1", "y^2 - x"],
        paths: res.paths as u64,
        solutions: res
            .solutions
            .iter()
            .map(|s| HomotopySolution {
                x: s.x.iter().map(|c| [c.re, c.im]).collect(),
                real: s.is_real,
                residual: s.residual,
            })
            .collect(),
    };
    r.write(
        "core/homotopy.json",
        &(ics_core::output::to_string_pretty(&demo)? + "\n"),
    )?;
    let mut hrows = Vec::new();
    for s in &res.solutions {
        hrows.push(vec![
            s.x.iter()
                .map(|c| format!("{:.6}{:+.6}i", c.re, c.im))
                .collect::<Vec<_>>()
                .join(", "),
            if s.is_real {
                "real".into()
            } else {
                "complex".into()
            },
            format!("{:.1e}", s.residual),
        ]);
    }
    // A quartic in tan(θ/2).
    let q = TrigQuadratic {
        k0: 0.2,
        kc: -0.5,
        ks: 0.3,
        kcc: 0.4,
        kcs: -0.7,
        kss: 0.1,
    };
    let roots = q.solve();
    let html = format!(
        "<p>Integer lattice points inside intersections of shells are enumerated row by row between the exact extremes of the region (§3.4.4): the rows visited track the region, not its bounding box. In the plane: {} points found in {} rows with {} point tests (brute force over the {}-point box finds {}). In space (three spherical shells): {} points, {} planes, {} rows, {} tests in {:.2} ms; brute force over {} points finds {} in {:.2} ms.</p>{}\n<p>Homotopy continuation (total-degree start system, random γ, RK4 predictor, Newton corrector) on x² = 1, y² = x: {} paths, solutions:</p>{}\n<p>Trigonometric quadratic 0.2 − 0.5 cos θ + 0.3 sin θ + 0.4 cos²θ − 0.7 cos θ sin θ + 0.1 sin²θ = 0, solved as a quartic in tan(θ/2): θ = {}.</p>",
        st.found,
        st.rows,
        st.tested,
        bounds.volume(),
        brute.len(),
        s3.found,
        s3.planes,
        s3.rows,
        s3.tested,
        t_scan * 1e3,
        b3.volume(),
        n3,
        t_brute * 1e3,
        figure("core/scan-conversion.svg", "Lattice points (orange) in the intersection of two annuli; JSON: core/scan-conversion.json"),
        res.paths,
        table(&["solution (x, y)", "kind", "residual"], &hrows),
        roots.iter().map(|t| format!("{t:.6}")).collect::<Vec<_>>().join(", ")
    );
    r.add(Section {
        id: "core".into(),
        title: "Scan conversion and solvers (§3.4)".into(),
        html,
    });
    Ok(())
}

/// Scan-conversion counts against brute force (core/scan-conversion.json).
#[derive(serde::Serialize)]
struct ScanCounts {
    found: u64,
    rows: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    planes: Option<u64>,
    tested: u64,
    brute_force_found: u64,
    box_points: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    scan_seconds: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    brute_force_seconds: Option<f64>,
}

/// core/scan-conversion.json.
#[derive(serde::Serialize)]
struct ScanDemo {
    shells2: ScanCounts,
    shells3: ScanCounts,
}

/// One homotopy solution: `[re, im]` per unknown.
#[derive(serde::Serialize)]
struct HomotopySolution {
    x: Vec<[f64; 2]>,
    real: bool,
    residual: f64,
}

/// core/homotopy.json.
#[derive(serde::Serialize)]
struct HomotopyDemo {
    system: [&'static str; 2],
    paths: u64,
    solutions: Vec<HomotopySolution>,
}
