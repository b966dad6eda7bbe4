//! The exact model (issue 14) against brute force from the real geometry:
//! a flood fill of the part's free space among the three pins — tip
//! spheres and shafts against every face, edge and vertex of the convex
//! part — must stay bounded at the certified opening and escape above the
//! estimated exact one.

mod common;

use common::{Pin, Scene};
use ics_core::geometry::{convex_hull3, ConvexPolyhedron};
use ics_core::math::{Point3, Real};
use ics_core::{shapes, Tolerances};
use ics_gripper::{
    enumerate_grasps, grasp_quadruple, ExactModel, Grasp, GraspIcs, GripperParams, Pruning,
};
use std::f64::consts::PI;

/// The irregular test parts of `data/parts` (same coordinates).
pub fn irregular_tetrahedron() -> ConvexPolyhedron {
    let p = [
        [0.0, 0.0, 0.0],
        [3.1, 0.4, 0.0],
        [0.9, 2.6, 0.0],
        [1.2, 0.9, 2.1],
    ];
    convex_hull3(
        &p.map(|v| Point3::new(v[0], v[1], v[2])),
        &Tolerances::default(),
    )
    .unwrap()
}

/// `data/parts/overhang.off`: overhanging sides when resting on face 0.
pub fn overhang() -> ConvexPolyhedron {
    let p = [
        [0.6, 0.3, 0.0],
        [2.0, 0.5, 0.0],
        [1.1, 1.7, 0.0],
        [-0.2, -0.4, 1.6],
        [2.9, -0.2, 1.9],
        [3.0, 2.2, 1.7],
        [0.1, 2.6, 2.0],
    ];
    convex_hull3(
        &p.map(|v| Point3::new(v[0], v[1], v[2])),
        &Tolerances::default(),
    )
    .unwrap()
}

fn scene(part: &ConvexPolyhedron, g: &Grasp, p: &GripperParams, delta: Real) -> Scene {
    let pins = g
        .pins
        .iter()
        .map(|pin| Pin {
            tip: Point3::new(
                pin[0] as Real * p.pitch,
                pin[1] as Real * p.pitch,
                delta - pin[2] as Real * p.height_step,
            ),
        })
        .collect();
    Scene::new(part, g.pose, pins, p.pin_radius)
}

/// The grasp itself is free and touching at δ₀, from the real geometry.
#[test]
fn grasps_touch_the_real_part() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    let grasps = enumerate_grasps(&part, &p, Pruning::Full, &|_| {})
        .unwrap()
        .grasps;
    for g in grasps.iter().step_by(50) {
        let s = scene(&part, g, &p, g.jaw_separation);
        let c = s.clearance(0.0, 0.0, 0.0);
        assert!(c.abs() < 1e-7, "clearance {c} at the grasp");
    }
}

/// Certified openings against the flood fill, for grasps whose certified
/// span is at least 0.1: a loose flood fill (every cell that may hold a
/// free configuration) stays bounded at δ₀ + 0.6 (δ_c − δ₀) in a box a few
/// times the thesis triangle and the certificate's θ-strip; and above the
/// C1-only estimate δ_b of the exact opening, at δ₀ + 2 (δ_b − δ₀), a
/// strict fill (only cells entirely free) leaves a box of ± 0.6 × the
/// part's diameter — the part has left the pins. No strict fill may escape
/// below (that would refute the certificate); most brackets must be
/// confirmed both ways (a finite grid resolves walls and passages only so
/// finely).
#[test]
fn certified_openings_against_the_flood_fill() {
    let p = GripperParams::default();
    let parts = [
        ("tetrahedron", shapes::builtin_tetrahedron()),
        ("decahedron", shapes::builtin_decahedron()),
        ("irregular tetrahedron", irregular_tetrahedron()),
        ("overhang", overhang()),
    ];
    let (mut tested, mut bounded_ok, mut escape_ok, mut raised) = (0, 0, 0, 0);
    for (name, part) in &parts {
        let grasps = enumerate_grasps(part, &p, Pruning::Full, &|_| {})
            .unwrap()
            .grasps;
        let model = ExactModel::new(part, &p).unwrap();
        let mut here = 0;
        for g in grasps.iter().step_by((grasps.len() / 40).max(1)) {
            if here >= 3 {
                break;
            }
            let q = grasp_quadruple(part, g, &p).unwrap();
            let ics = GraspIcs::from_quadruple(&q, g, &p).unwrap();
            let pos = g
                .pins
                .map(|x| [x[0] as Real * p.pitch, x[1] as Real * p.pitch]);
            let h = g.pins.map(|x| x[2] as Real * p.height_step);
            let o = model.opening(&q, &pos, &h, &ics);
            assert!(o.certified >= o.thesis && o.bounded >= o.certified, "{o:?}");
            let span = o.certified - ics.delta0;
            if span < 0.1 {
                continue;
            }
            if o.certified > o.thesis + 1e-9 {
                raised += 1;
            }
            here += 1;
            tested += 1;
            // Bounded at 60% of the certified span, within the strip.
            let d_lo = ics.delta0 + 0.6 * span;
            let s = scene(part, g, &p, d_lo);
            let (a, b) = o
                .strip
                .or_else(|| ics.sinusoid.orientation_range(o.certified))
                .unwrap_or((ics.theta0 - PI, ics.theta0 + PI));
            let (a, b) = (a - ics.theta0, b - ics.theta0);
            let w = b - a;
            let theta = if w >= 2.0 * PI - 1e-9 {
                (-PI, PI)
            } else {
                (a - 0.15 * w, b + 0.15 * w)
            };
            // Box: 3 × the largest distance of a thesis-triangle vertex
            // from the grasp over the strip.
            let x0 = ics.vertices(ics.delta0, ics.theta0)[0];
            let mut rho: Real = 0.0;
            for k in 0..=20 {
                let t = ics.theta0 + a + (b - a) * k as Real / 20.0;
                for v in ics.vertices(d_lo, t) {
                    rho = rho.max((v - x0).norm());
                }
            }
            let half = (3.0 * rho).clamp(0.1, 0.6 * part.diameter());
            let mut lo_loose = None;
            let mut lo_strict = None;
            for (n, nt) in [(80usize, 160usize), (160, 320)] {
                lo_loose = s.escapes([0.0, 0.0, 0.0], half, theta, n, nt, false, 3_000_000);
                if lo_strict.is_none() {
                    lo_strict = s.escapes([0.0, 0.0, 0.0], half, theta, n, nt, true, 3_000_000);
                }
                if lo_loose == Some(false) {
                    break;
                }
            }
            assert_ne!(
                lo_strict,
                Some(true),
                "{name}: an entirely free path escapes at 60% of the certified opening: {g:?} {o:?}"
            );
            if lo_loose == Some(false) {
                bounded_ok += 1;
            }
            // Escapes at twice the estimated exact span (full circle).
            let d_hi = ics.delta0 + 2.0 * (o.bounded - ics.delta0);
            let s = scene(part, g, &p, d_hi);
            // Start strictly inside: the centre of the thesis triangle at θ₀.
            let v = ics.vertices(d_hi, ics.theta0);
            let c = (v[0].coords + v[1].coords + v[2].coords) / 3.0;
            let start = [c.x - x0.x, c.y - x0.y, 0.0];
            let big = 0.6 * part.diameter();
            let mut hi_strict = None;
            for (n, nt) in [(120usize, 180usize), (240, 360)] {
                hi_strict = s.escapes(start, big, (-PI, PI), n, nt, true, 3_000_000);
                if hi_strict == Some(true) {
                    break;
                }
            }
            if hi_strict == Some(true) {
                escape_ok += 1;
            }
            eprintln!(
                "{name} {:?}: span {span:.3} (thesis {:.3}, C1 {:.3}); box {half:.3}; below {lo_loose:?}/{lo_strict:?}; above {hi_strict:?}",
                g.pins,
                o.thesis - ics.delta0,
                o.bounded - ics.delta0
            );
        }
    }
    eprintln!(
        "exact openings: {tested} grasps ({raised} above the thesis's δ*), bounded confirmed {bounded_ok}, escape confirmed {escape_ok}"
    );
    assert!(tested >= 8, "only {tested} grasps tested");
    assert!(
        raised >= 4,
        "only {raised} certified openings above the thesis's"
    );
    assert!(
        bounded_ok * 4 >= tested * 3,
        "bounded confirmed for {bounded_ok} of {tested}"
    );
    assert!(
        escape_ok * 3 >= tested * 2,
        "escape confirmed for {escape_ok} of {tested}"
    );
}

/// The exact model never certifies less than the thesis's δ*, and its
/// analysis is deterministic.
#[test]
fn exact_openings_dominate_the_thesis() {
    let p = GripperParams::default();
    let part = irregular_tetrahedron();
    let grasps = enumerate_grasps(&part, &p, Pruning::Full, &|_| {})
        .unwrap()
        .grasps;
    assert!(!grasps.is_empty());
    let model = ExactModel::new(&part, &p).unwrap();
    for g in &grasps {
        let q = grasp_quadruple(&part, g, &p).unwrap();
        let ics = GraspIcs::from_quadruple(&q, g, &p).unwrap();
        let pos = g
            .pins
            .map(|x| [x[0] as Real * p.pitch, x[1] as Real * p.pitch]);
        let h = g.pins.map(|x| x[2] as Real * p.height_step);
        let a = model.opening(&q, &pos, &h, &ics);
        let b = model.opening(&q, &pos, &h, &ics);
        assert_eq!(a, b);
        assert!(a.certified >= ics.delta_star - 1e-12);
        if let Some((lo, hi)) = a.strip {
            assert!(lo < ics.theta0 && ics.theta0 < hi);
        }
    }
}
