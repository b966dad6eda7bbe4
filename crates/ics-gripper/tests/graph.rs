//! The capture graph (§4.4.2): dominance against all pairs, every edge by
//! the direct geometric test, and plans.

use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Point3, Real, Vector3};
use ics_core::shapes;
use ics_gripper::{
    all_pairs, dominance_pairs, enumerate_grasps, CaptureGraph, EdgeMethod, GripperParams,
    IcsModel, Pruning,
};
use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Homothetic triangles with the same orientation against points: the
    /// dominance method reports exactly the pairs that all-pairs testing
    /// finds.
    #[test]
    fn dominance_equals_all_pairs_on_random_layers(
        angles in (0.0..2.0f64, 2.1..4.1f64, 4.2..6.2f64),
        tris in prop::collection::vec((-3.0..3.0f64, -3.0..3.0f64, 0.0..2.0f64), 0..60),
        pts in prop::collection::vec((-4.0..4.0f64, -4.0..4.0f64), 0..120),
        grid in any::<bool>(),
    ) {
        let u = [angles.0, angles.1, angles.2].map(|a: f64| (a.cos(), a.sin()));
        // A triangle: centre c and size s, edges at distance s from c.
        let t3: Vec<[Real; 3]> = tris.iter().map(|&(cx, cy, s)| {
            [0, 1, 2].map(|k| u[k].0 * cx + u[k].1 * cy - s)
        }).collect();
        // Points, optionally on a coarse grid so that ties and boundary
        // cases occur.
        let p3: Vec<[Real; 3]> = pts.iter().map(|&(x, y)| {
            let (x, y) = if grid { (x.round(), y.round()) } else { (x, y) };
            [0, 1, 2].map(|k| u[k].0 * x + u[k].1 * y)
        }).collect();
        let mut a = Vec::new();
        dominance_pairs(&p3, &t3, &mut |p, t| a.push((p, t)));
        let mut b = Vec::new();
        all_pairs(&p3, &t3, &mut |p, t| b.push((p, t)));
        a.sort();
        b.sort();
        prop_assert_eq!(a, b);
    }
}

fn small_case() -> (ConvexPolyhedron, GripperParams, CaptureGraph) {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams {
        grid: 4,
        heights: 6,
        ..Default::default()
    };
    let grasps = enumerate_grasps(&part, &p, Pruning::Full, &|_| {})
        .unwrap()
        .grasps;
    let g = CaptureGraph::build(
        &part,
        &p,
        &grasps,
        EdgeMethod::Dominance,
        IcsModel::Thesis,
        0.0,
    );
    (part, p, g)
}

/// The part at a node's configuration: the grasp's pose shifted by the
/// node's cell.
fn placed(part: &ConvexPolyhedron, g: &CaptureGraph, n: usize) -> ConvexPolyhedron {
    let nd = g.nodes[n];
    let gr = &g.grasps[nd.grasp as usize];
    let t = gr.pose.translation
        + Vector3::new(nd.cell[0] as Real, nd.cell[1] as Real, 0.0) * g.params.pitch;
    part.transformed(&gr.pose.rotation, &t)
}

/// Configuration `a` lies in V(δ*) of node `b`, from the 3D geometry: with
/// the part at `a`, every pin tip of `b` (jaws at δ*_b) is on or above the
/// plane of its face grown by the pin radius.
fn in_free_space_3d(part: &ConvexPolyhedron, g: &CaptureGraph, a: usize, b: usize) -> bool {
    let pa = placed(part, g, a);
    let nb = g.nodes[b];
    let gb = &g.grasps[nb.grasp as usize];
    let pins = g.pins(b);
    let ds = g.delta_star(b);
    (0..3).all(|i| {
        let tip = Point3::new(
            pins[i][0] as Real * g.params.pitch,
            pins[i][1] as Real * g.params.pitch,
            ds - pins[i][2] as Real * g.params.height_step,
        );
        let plane = pa.plane(gb.pin_faces[i]).grown(g.params.pin_radius);
        plane.signed_distance(&tip) <= 1e-7
    }) && g.grasps[g.nodes[a].grasp as usize].bottom_face == gb.bottom_face
}

#[test]
fn dominance_graph_equals_all_pairs_graph() {
    let (part, p, g) = small_case();
    let grasps = g.grasps.clone();
    let h = CaptureGraph::build(
        &part,
        &p,
        &grasps,
        EdgeMethod::AllPairs,
        IcsModel::Thesis,
        0.0,
    );
    let d = CaptureGraph::build(
        &part,
        &p,
        &grasps,
        EdgeMethod::DivideAndConquer,
        IcsModel::Thesis,
        0.0,
    );
    assert_eq!(g.nodes, h.nodes);
    let a: Vec<_> = g.edges().collect();
    let b: Vec<_> = h.edges().collect();
    let c: Vec<_> = d.edges().collect();
    assert!(!a.is_empty());
    assert!(d.stats.dominance_solves > 100, "{:?}", d.stats);
    assert_eq!(a, b);
    assert_eq!(c, b);
}

#[test]
fn every_edge_passes_the_direct_test() {
    let (part, _, g) = small_case();
    let mut n = 0;
    for (a, b) in g.edges() {
        assert!(
            in_free_space_3d(&part, &g, a, b),
            "edge {a} -> {b} fails the 3D test"
        );
        n += 1;
    }
    assert!(n > 1000, "{n} edges");
    // And nodes are not spuriously connected: a sample of non-edges fails
    // the direct test (same bottom face, θ in range or not).
    let mut checked = 0;
    for a in (0..g.nodes.len()).step_by(37) {
        let succ = g.successors(a);
        for b in (0..g.nodes.len()).step_by(41) {
            if a != b && !succ.contains(&(b as u32)) {
                assert!(!g.in_ics(&g.config(a), b));
                checked += 1;
            }
        }
    }
    assert!(checked > 1000);
}

#[test]
fn plans_are_valid_step_by_step() {
    let part = shapes::builtin_tetrahedron();
    let p = GripperParams::default();
    let grasps = enumerate_grasps(&part, &p, Pruning::Full, &|_| {})
        .unwrap()
        .grasps;
    let g = CaptureGraph::build(
        &part,
        &p,
        &grasps,
        EdgeMethod::Dominance,
        IcsModel::Thesis,
        0.0,
    );
    // The thesis's 5×5 test: 33,868 configurations; ours is comparable.
    assert!(
        g.stats.nodes > 30_000 && g.stats.edges > 100_000,
        "{:?}",
        g.stats
    );
    // A long plan: the farthest node from some start.
    let mut best = (0, 0, 0);
    for s in (0..g.nodes.len()).step_by(211) {
        let d = g.distances(s);
        if let Some((t, &dd)) = d
            .iter()
            .enumerate()
            .filter(|(_, &x)| x != u32::MAX)
            .max_by_key(|(_, &x)| x)
        {
            if dd > best.2 {
                best = (s, t, dd);
            }
        }
    }
    assert!(best.2 >= 20, "longest plan found has {} steps", best.2);
    let path = g.shortest_path(best.0, best.1).expect("reachable");
    assert_eq!(path.len() as u32, best.2 + 1);
    for w in path.windows(2) {
        let (a, b) = (w[0], w[1]);
        assert!(g.in_ics(&g.config(a), b));
        assert!(in_free_space_3d(&part, &g, a, b), "step {a} -> {b}");
        // Closing on b from δ* brings the part to b: b itself is immobile.
        let nb = g.nodes[b];
        assert!(g.grasps[nb.grasp as usize].immobility_margin > 0.0);
        assert!(g.delta_star(b) >= g.delta0(b));
    }
    // Pins of every node stay on the plate and within the heights.
    for n in path {
        for pin in g.pins(n) {
            assert!((0..p.grid as i64).contains(&pin[0]) && (0..p.grid as i64).contains(&pin[1]));
            assert!((0..p.heights as i64).contains(&pin[2]));
        }
    }
}
