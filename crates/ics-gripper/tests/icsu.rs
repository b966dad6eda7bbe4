//! ICSU planning (§4.5): the closed-form height polygons against sampled
//! heights, the switches' witnesses against the 3D geometry, and the
//! discrete grasps inside their triples' continuous heights.

mod common;

use common::{pin_clearance, Pin};
use ics_core::math::{Point2, Point3, Real, Vector2};
use ics_core::rng::SplitMix64;
use ics_core::shapes;
use ics_gripper::{
    enumerate_grasps, BottomFrame, Config, GraspIcs, GripperParams, IcsModel, IcsuGraph, Pruning,
};

/// Signed distances of `p` to the (non-degenerate) edge lines of a
/// counter-clockwise polygon, positive inside.
fn edge_distances(poly: &[Point2], p: &Point2) -> Vec<Real> {
    let n = poly.len();
    (0..n)
        .filter_map(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % n]);
            let l = (b - a).norm();
            (l > 1e-12).then(|| (b - a).perp(&(p - a)) / l)
        })
        .collect()
}

fn inside(poly: &[Point2], p: &Point2, margin: Real) -> bool {
    poly.len() >= 3 && edge_distances(poly, p).iter().all(|&d| d >= margin)
}

fn outside(poly: &[Point2], p: &Point2, margin: Real) -> bool {
    poly.len() < 3 || edge_distances(poly, p).iter().any(|&d| d <= -margin)
}

/// `P(D)` (heights with span ≥ D) from the closed form agrees with the span
/// of the maximum ICS computed height by height (Lemma 2, [`GraspIcs`]) on
/// random heights: inside ⇒ span ≥ D, outside (but admissible) ⇒ span < D.
#[test]
fn height_polygons_match_sampled_heights() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    let g = IcsuGraph::build(&part, &p, IcsModel::Thesis, 0.0, false, &|_| {});
    let mut rng = SplitMix64::new(7);
    let (mut ins, mut outs) = (0, 0);
    for t in g.triples.iter().step_by(17) {
        let q = &g.quadruples[t.quadruple];
        let pos = t
            .cells
            .map(|c| [c[0] as Real * p.pitch, c[1] as Real * p.pitch]);
        let (mut x0, mut x1, mut y0, mut y1) = (Real::MAX, Real::MIN, Real::MAX, Real::MIN);
        for v in &t.heights {
            x0 = x0.min(v.x);
            x1 = x1.max(v.x);
            y0 = y0.min(v.y);
            y1 = y1.max(v.y);
        }
        for &frac in &[0.2, 0.5, 0.8] {
            let d = frac * t.span_max;
            let poly = t.span_polygon(d);
            for _ in 0..40 {
                let e = Point2::new(rng.uniform(x0, x1), rng.uniform(y0, y1));
                if !inside(&t.heights, &e, 1e-9) {
                    continue;
                }
                let ics = GraspIcs::from_pins(q, &pos, &[0.0, e.x, e.y]).unwrap();
                let span = ics.delta_star - ics.delta0;
                if inside(&poly, &e, 1e-6) {
                    assert!(
                        span >= d - 1e-7,
                        "inside P({d}) but span {span}: {e:?} {:?}",
                        t.cells
                    );
                    ins += 1;
                } else if outside(&poly, &e, 1e-6) {
                    assert!(
                        span <= d + 1e-7,
                        "outside P({d}) but span {span}: {e:?} {:?}",
                        t.cells
                    );
                    outs += 1;
                }
            }
        }
    }
    assert!(ins > 200 && outs > 200, "{ins} inside, {outs} outside");
}

/// Every point of `P_xy(θ)` (the ICSU approximation of §4.5) is captured
/// by the heights the affine map gives: θ in the orientation range at δ*
/// and the point in `T(δ*, θ)`, checked with [`GraspIcs`] on random points.
#[test]
fn icsu_membership_checked_by_sampling_heights() {
    let part = shapes::builtin_decahedron();
    let p = GripperParams::default();
    let g = IcsuGraph::build(&part, &p, IcsModel::Thesis, 0.0, false, &|_| {});
    let mut rng = SplitMix64::new(11);
    let mut checked = 0;
    for (ti, t) in g.triples.iter().enumerate().step_by(23) {
        let n = g.node_of(
            ti,
            [
                -t.cells.iter().map(|c| c[0]).min().unwrap(),
                -t.cells.iter().map(|c| c[1]).min().unwrap(),
            ],
        );
        let Some(n) = n else { continue };
        for _ in 0..6 {
            let th = t.theta0 + rng.uniform(-1.0, 1.0) * t.half_range.min(1.0);
            let Some((hs, xy)) = g.region_at(ti, th) else {
                continue;
            };
            // A random point of the polygon of heights and its image.
            let w: Vec<Real> = (0..hs.len()).map(|_| rng.uniform(0.0, 1.0)).collect();
            let sw: Real = w.iter().sum();
            let eta = Point2::from(
                hs.iter()
                    .zip(&w)
                    .fold(Vector2::zeros(), |a, (h, wi)| a + h.coords * *wi)
                    / sw,
            );
            let (x0, x1) = t
                .contact_map(
                    &g.quadruples[t.quadruple],
                    &t.cells.map(|c| [c[0] as Real, c[1] as Real]),
                    th,
                )
                .unwrap();
            let c = x0 + x1 * eta.coords;
            assert!(inside(&xy, &c, -1e-9), "image outside P_xy");
            let sh = g.shift(n);
            assert!(
                g.captures(n, &eta, &[c.x + sh.x, c.y + sh.y, th]),
                "a point of P_xy(θ) is not captured: triple {ti}, θ {th}"
            );
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
}

/// Every discrete grasp's relative heights lie in its triple's immobilizing
/// heights `P(θ₀)`, with the same immobilizing configuration — or its
/// triple is not used because no heights reach the smallest usable span
/// (`MIN_SPAN`), and then neither does the grasp's own span.
#[test]
fn discrete_grasps_lie_in_their_triples() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams {
        grid: 4,
        heights: 6,
        ..Default::default()
    };
    let g = IcsuGraph::build(&part, &p, IcsModel::Thesis, 0.0, false, &|_| {});
    let grasps = enumerate_grasps(&part, &p, Pruning::Full, &|_| {})
        .unwrap()
        .grasps;
    let mut n = 0;
    let mut unused = 0;
    for gr in &grasps {
        let Some((ti, t)) = g.triples.iter().enumerate().find(|(_, t)| {
            t.cells == gr.cells() && t.pin_faces == gr.pin_faces && t.bottom_face == gr.bottom_face
        }) else {
            let ics = GraspIcs::new(&part, gr, &p).unwrap();
            let span = ics.delta_star - ics.delta0;
            assert!(
                span < ics_gripper::MIN_SPAN * p.pitch + 1e-9,
                "grasp of an unused triple with span {span}: {gr:?}"
            );
            unused += 1;
            continue;
        };
        let s = p.height_step;
        let eta = Point2::new(
            (gr.pins[1][2] - gr.pins[0][2]) as Real * s,
            (gr.pins[2][2] - gr.pins[0][2]) as Real * s,
        );
        assert!(
            inside(&t.heights, &eta, -1e-6),
            "{gr:?} heights outside P(θ₀)"
        );
        let node = g.node_of(ti, [0, 0]).or_else(|| {
            let c = t.cells;
            g.node_of(
                ti,
                [
                    -c.iter().map(|v| v[0]).min().unwrap(),
                    -c.iter().map(|v| v[1]).min().unwrap(),
                ],
            )
        });
        let node = node.unwrap();
        let c = g.config(node, &eta).unwrap();
        let sh = g.shift(node);
        assert!(
            (c[0] - sh.x - gr.object_xy[0]).abs() < 1e-9
                && (c[1] - sh.y - gr.object_xy[1]).abs() < 1e-9
        );
        assert!((ics_core::math::wrap_angle(c[2] - gr.theta)).abs() < 1e-9);
        n += 1;
    }
    assert!(
        n > 1000 && unused * 5 < n,
        "{n} in triples, {unused} in unused ones"
    );
}

/// Switches from the 3D geometry: with the part at the witness (immobilized
/// by the first triple), the second triple's pins at the capture opening
/// penetrate neither it nor its shafts, and each tip is above the plane of
/// its face grown by the pin radius (the configuration lies in the thesis
/// region V(δ) of the capturing pins).
#[test]
fn switch_witnesses_from_the_3d_geometry() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    let g = IcsuGraph::build(&part, &p, IcsModel::Exact, 0.1, true, &|_| {});
    let frames: Vec<BottomFrame> = (0..part.face_count())
        .map(|f| BottomFrame::new(&part, f))
        .collect();
    let mut checked = 0;
    for a in (0..g.nodes.len()).step_by(97) {
        if g.is_cage(a) {
            continue;
        }
        for &b in g.graph.successors(a).iter().take(3) {
            let b = b as usize;
            if g.is_cage(b) {
                continue;
            }
            let (eta_a, cap) = g.switch(a, b).expect("every switch has a witness");
            // The witness is the first triple's immobilizing configuration.
            let ca = g.config(a, &eta_a).unwrap();
            assert!((ca[0] - cap.config[0]).abs() < 1e-9 && (ca[1] - cap.config[1]).abs() < 1e-9);
            let tb = &g.triples[g.nodes[b].triple as usize];
            let conf = Config::new(tb.bottom_face, cap.config[0], cap.config[1], cap.config[2]);
            let placed = part.placed(&conf.part_pose(&frames[tb.bottom_face]));
            let (h, lift) = tb.absolute(&cap.eta);
            let cell = g.nodes[b].cell;
            let z_top = placed.vertices().iter().map(|v| v.z).fold(0.0, Real::max) + 2.0;
            for i in 0..3 {
                let tip = Point3::new(
                    (tb.cells[i][0] + cell[0] as i64) as Real * p.pitch,
                    (tb.cells[i][1] + cell[1] as i64) as Real * p.pitch,
                    cap.opening + lift - h[i],
                );
                let c = pin_clearance(&placed, &Pin { tip }, p.pin_radius, z_top);
                assert!(c >= -1e-7, "pin {i} penetrates by {c}");
                let plane = placed.plane(tb.pin_faces[i]).grown(p.pin_radius);
                assert!(
                    plane.signed_distance(&tip) <= 1e-7,
                    "tip {i} below its face"
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 100, "{checked}");
}
