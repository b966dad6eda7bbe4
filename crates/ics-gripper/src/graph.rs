//! The capture graph of §4.4.2: its nodes are the immobilizing
//! configurations of all shifts of all immobilizing prototypes on the K×K
//! plate, and there is an edge `s → s'` when `s` lies in the maximum ICS
//! region of `s'` (closing the jaws of `s'` from δ*' brings an object at
//! `s` to `s'`).
//!
//! A shift moves the three pins together on the plate (§4.4.2.1).
//! Raising all three pin heights together only raises the jaw separations
//! and leaves the object configuration unchanged, so each node uses the
//! lowest heights (the lowest pin at height index 0).

use crate::dominance::{dominance_pairs_with, DominanceScratch};
use crate::exact::{ExactModel, ExactOpening, IcsModel};
use crate::grasp::Grasp;
use crate::ics::GraspIcs;
use crate::params::GripperParams;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Pose2, Real, Vector2};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::time::Instant;

/// How edges are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum EdgeMethod {
    /// Per pair of orientation layers, 3D dominance (Fig. 4.12); small
    /// layer pairs use its base case directly (see [`SMALL_PAIR`]).
    Dominance,
    /// As `Dominance`, but every layer pair goes through divide and
    /// conquer (for tests).
    DivideAndConquer,
    /// Test every pair of nodes directly (the reference).
    AllPairs,
}

/// A node: grasp `grasp` shifted so that pin 1 is at plate cell `cell`,
/// with every pin height raised by `lift` (and the jaw separations by
/// `lift · height_step`) so that the lowest pin has height index 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Node {
    /// Index into [`CaptureGraph::grasps`].
    pub grasp: u32,
    /// Plate cell `[column, row]` of pin 1.
    pub cell: [i32; 2],
    /// Height shift.
    pub lift: i32,
}

/// Sizes and timings of a capture graph.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct GraphStats {
    /// Distinct pin-position prototypes.
    pub prototypes: usize,
    /// Immobilizing grasps (prototypes with heights).
    pub grasps: usize,
    /// Nodes (shifted configurations).
    pub nodes: usize,
    /// Edges.
    pub edges: usize,
    /// Pairs of orientation layers examined (θ of the first inside the
    /// orientation ranges of the second).
    pub layer_pairs: usize,
    /// Of those, the pairs large enough (more than [`SMALL_PAIR`]
    /// point–triangle combinations) to be solved by the divide-and-conquer
    /// dominance method; smaller ones use its brute-force base case.
    pub dominance_solves: usize,
    /// Seconds spent computing δ* and the orientation ranges.
    pub ics_seconds: Real,
    /// Seconds spent finding the edges.
    pub edge_seconds: Real,
}

/// The capture graph.
#[derive(Clone, Debug)]
pub struct CaptureGraph {
    /// Gripper parameters.
    pub params: GripperParams,
    /// The grasps (prototypes with heights), pin 1 at the origin.
    pub grasps: Vec<Grasp>,
    /// Their ICS regions (with the model's opening as `delta_star`).
    pub ics: Vec<GraspIcs>,
    /// The model of the regions.
    pub model: IcsModel,
    /// The fraction of each opening span `δ* − δ₀` kept in reserve: the
    /// regions used are `V(δ₀ + (1 − margin)(δ* − δ₀))`.
    pub margin: Real,
    /// The exact model's analysis of each grasp (empty for the thesis model).
    pub openings: Vec<ExactOpening>,
    /// The nodes.
    pub nodes: Vec<Node>,
    offsets: Vec<usize>,
    targets: Vec<u32>,
    /// Sizes and timings.
    pub stats: GraphStats,
}

/// An object configuration (§4.4.1): the object frame of the bottom face
/// (see [`crate::BottomFrame`]) placed on the plate by the planar pose
/// `(x, y, θ)`, with the bottom face on the plate.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, schemars::JsonSchema)]
pub struct Config {
    /// The bottom face.
    pub bottom_face: usize,
    /// The pose of the object frame on the plate.
    pub pose: Pose2,
}

impl Config {
    /// The configuration `(x, y, θ)` on `bottom_face`.
    pub fn new(bottom_face: usize, x: Real, y: Real, theta: Real) -> Self {
        Config {
            bottom_face,
            pose: Pose2::new(x, y, theta),
        }
    }
    /// x.
    pub fn x(&self) -> Real {
        self.pose.translation.x
    }
    /// y.
    pub fn y(&self) -> Real {
        self.pose.translation.y
    }
    /// θ.
    pub fn theta(&self) -> Real {
        self.pose.theta
    }
    /// The part's pose (part coordinates → gripper frame) for the part
    /// whose bottom-face frame is `frame`.
    pub fn part_pose(&self, frame: &crate::BottomFrame) -> ics_core::math::Pose3 {
        let rot = ics_core::math::rot_z(self.theta()) * frame.rotation;
        let t = ics_core::math::Vector3::new(self.x(), self.y(), 0.0) - rot * frame.origin.coords;
        ics_core::math::Pose3::new(rot, t)
    }
}

fn span(v: [i64; 3]) -> (i64, i64) {
    (*v.iter().min().expect("3"), *v.iter().max().expect("3"))
}

impl CaptureGraph {
    /// Build the graph from the grasps of `part` (as returned by
    /// [`enumerate_grasps`](crate::enumerate_grasps)).
    pub fn build(
        part: &ConvexPolyhedron,
        params: &GripperParams,
        grasps: &[Grasp],
        method: EdgeMethod,
        model: IcsModel,
        margin: Real,
    ) -> Self {
        let t0 = Instant::now();
        let exact = match model {
            IcsModel::Thesis => None,
            IcsModel::Exact => ExactModel::new(part, params),
        };
        type Item = (Grasp, GraspIcs, Option<ExactOpening>);
        let items: Vec<Item> = grasps
            .par_iter()
            .filter_map(|g| {
                let q = crate::sinusoid::grasp_quadruple(part, g, params)?;
                let ics = GraspIcs::from_quadruple(&q, g, params)?;
                let reserve = |i: GraspIcs| {
                    let d = i.delta0 + (1.0 - margin) * (i.delta_star - i.delta0);
                    i.with_opening(d)
                };
                match &exact {
                    None => Some((g.clone(), reserve(ics), None)),
                    Some(m) => {
                        let pos = g
                            .pins
                            .map(|p| [p[0] as Real * params.pitch, p[1] as Real * params.pitch]);
                        let h = g.pins.map(|p| p[2] as Real * params.height_step);
                        let o = m.opening(&q, &pos, &h, &ics);
                        Some((g.clone(), reserve(ics.with_opening(o.certified)), Some(o)))
                    }
                }
            })
            .collect();
        let mut grasps = Vec::with_capacity(items.len());
        let mut ics = Vec::with_capacity(items.len());
        let mut openings = Vec::new();
        for (g, i, o) in items {
            grasps.push(g);
            ics.push(i);
            openings.extend(o);
        }
        let ics_seconds = t0.elapsed().as_secs_f64();
        let k = params.grid as i64;
        let h = params.heights as i64;
        // Nodes, grouped per grasp.
        let mut nodes = Vec::new();
        let mut first_node = Vec::with_capacity(grasps.len() + 1);
        let mut cell_ranges = Vec::with_capacity(grasps.len());
        for (gi, g) in grasps.iter().enumerate() {
            first_node.push(nodes.len());
            let (c0, c1) = span([g.pins[0][0], g.pins[1][0], g.pins[2][0]]);
            let (r0, r1) = span([g.pins[0][1], g.pins[1][1], g.pins[2][1]]);
            let (h0, h1) = span([g.pins[0][2], g.pins[1][2], g.pins[2][2]]);
            debug_assert!(h1 - h0 < h);
            cell_ranges.push(([-c0, k - 1 - c1], [-r0, k - 1 - r1], [-h0, -h0]));
            for cy in -r0..=(k - 1 - r1) {
                for cx in -c0..=(k - 1 - c1) {
                    nodes.push(Node {
                        grasp: gi as u32,
                        cell: [cx as i32, cy as i32],
                        lift: -h0 as i32,
                    });
                }
            }
        }
        first_node.push(nodes.len());
        let mut g = CaptureGraph {
            params: *params,
            grasps,
            ics,
            model: if exact.is_some() {
                model
            } else {
                IcsModel::Thesis
            },
            margin,
            openings,
            nodes,
            offsets: Vec::new(),
            targets: Vec::new(),
            stats: GraphStats::default(),
        };
        let t1 = Instant::now();
        let (edges, layer_pairs, dominance_solves) = match method {
            EdgeMethod::Dominance => g.edges_by_dominance(&first_node, &cell_ranges, SMALL_PAIR),
            EdgeMethod::DivideAndConquer => g.edges_by_dominance(&first_node, &cell_ranges, 0),
            EdgeMethod::AllPairs => (g.edges_all_pairs(), 0, 0),
        };
        // CSR.
        let n = g.nodes.len();
        let mut count = vec![0usize; n + 1];
        for &(a, _) in &edges {
            count[a as usize + 1] += 1;
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let mut targets = vec![0u32; edges.len()];
        let mut fill = count.clone();
        for &(a, b) in &edges {
            targets[fill[a as usize]] = b;
            fill[a as usize] += 1;
        }
        for i in 0..n {
            targets[count[i]..count[i + 1]].sort_unstable();
        }
        g.offsets = count;
        g.targets = targets;
        let mut protos: Vec<_> = g
            .grasps
            .iter()
            .map(|x| (x.bottom_face, x.pin_faces, x.cells()))
            .collect();
        protos.sort();
        protos.dedup();
        g.stats = GraphStats {
            prototypes: protos.len(),
            grasps: g.grasps.len(),
            nodes: n,
            edges: edges.len(),
            layer_pairs,
            dominance_solves,
            ics_seconds,
            edge_seconds: t1.elapsed().as_secs_f64(),
        };
        g
    }

    /// The configuration of a node.
    pub fn config(&self, n: usize) -> Config {
        let nd = self.nodes[n];
        let g = &self.grasps[nd.grasp as usize];
        Config::new(
            g.bottom_face,
            g.object_xy[0] + nd.cell[0] as Real * self.params.pitch,
            g.object_xy[1] + nd.cell[1] as Real * self.params.pitch,
            g.theta,
        )
    }
    /// The jaw separation δ₀ that immobilizes the object at the node.
    pub fn delta0(&self, n: usize) -> Real {
        let nd = self.nodes[n];
        self.ics[nd.grasp as usize].delta0 + nd.lift as Real * self.params.height_step
    }
    /// The jaw separation δ* of the node's maximum ICS.
    pub fn delta_star(&self, n: usize) -> Real {
        let nd = self.nodes[n];
        self.ics[nd.grasp as usize].delta_star + nd.lift as Real * self.params.height_step
    }
    /// The absolute pins `[column, row, height]` of a node.
    pub fn pins(&self, n: usize) -> [[i64; 3]; 3] {
        let nd = self.nodes[n];
        let g = &self.grasps[nd.grasp as usize];
        g.pins.map(|p| {
            [
                p[0] + nd.cell[0] as i64,
                p[1] + nd.cell[1] as i64,
                p[2] + nd.lift as i64,
            ]
        })
    }
    /// Edges out of a node: the nodes whose maximum ICS contains it.
    pub fn successors(&self, n: usize) -> &[u32] {
        &self.targets[self.offsets[n]..self.offsets[n + 1]]
    }
    /// All edges `(from, to)`.
    pub fn edges(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.nodes.len())
            .flat_map(move |a| self.successors(a).iter().map(move |&b| (a, b as usize)))
    }

    /// The direct test: is configuration `c` inside the maximum ICS of
    /// node `b` (θ in its orientation range at δ*, and `(x, y)` inside the
    /// triangle `T(δ*, θ)`)? It uses the same arithmetic as the dominance
    /// method, so that both give identical edge sets.
    pub fn in_ics(&self, c: &Config, b: usize) -> bool {
        let nb = self.nodes[b];
        let gb = &self.grasps[nb.grasp as usize];
        if gb.bottom_face != c.bottom_face {
            return false;
        }
        let ics = &self.ics[nb.grasp as usize];
        if ics.in_range(c.theta()).is_none() {
            return false;
        }
        let (u, base) = triangle_base(ics, c.theta());
        let sh = Vector2::new(nb.cell[0] as Real, nb.cell[1] as Real) * self.params.pitch;
        let p = Vector2::new(c.x(), c.y());
        (0..3).all(|k| u[k].dot(&p) >= base[k] + u[k].dot(&sh))
    }

    /// The nearest node to a configuration (same bottom face when given),
    /// by `|Δx|² + |Δy|² + (ρ Δθ)²` with ρ = `radius`.
    pub fn nearest(
        &self,
        x: Real,
        y: Real,
        theta: Real,
        bottom_face: Option<usize>,
        radius: Real,
    ) -> Option<usize> {
        (0..self.nodes.len())
            .filter(|&n| bottom_face.is_none_or(|f| self.config(n).bottom_face == f))
            .min_by(|&a, &b| {
                let d = |n: usize| {
                    let c = self.config(n);
                    let dt = ics_core::math::wrap_angle(c.theta() - theta);
                    (c.x() - x).powi(2) + (c.y() - y).powi(2) + (radius * dt).powi(2)
                };
                d(a).total_cmp(&d(b))
                    .then(self.delta0(a).total_cmp(&self.delta0(b)))
            })
    }

    /// A shortest plan from node `from` to node `to` (breadth-first
    /// search): the list of nodes visited, `from` first.
    pub fn shortest_path(&self, from: usize, to: usize) -> Option<Vec<usize>> {
        crate::reach::bfs_path(self.nodes.len(), from, to, |a| self.successors(a))
    }

    /// Breadth-first distances from `from` (`u32::MAX` when unreachable).
    pub fn distances(&self, from: usize) -> Vec<u32> {
        crate::reach::bfs_distances(self.nodes.len(), from, |a| self.successors(a))
    }

    fn edges_all_pairs(&self) -> Vec<(u32, u32)> {
        let n = self.nodes.len();
        (0..n)
            .into_par_iter()
            .flat_map_iter(|a| {
                let c = self.config(a);
                (0..n)
                    .filter(move |&b| b != a && self.in_ics(&c, b))
                    .map(move |b| (a as u32, b as u32))
            })
            .collect()
    }

    /// Per pair of orientation layers (prototypes with the same bottom
    /// face), points of layer A against triangles of layer B.
    fn edges_by_dominance(
        &self,
        first_node: &[usize],
        cells: &[([i64; 2], [i64; 2], [i64; 2])],
        small_pair: usize,
    ) -> (Vec<(u32, u32)>, usize, usize) {
        // Layers: grasps with the same (bottom face, pin faces, cells).
        type LayerKey = (usize, [usize; 3], [[i64; 2]; 3]);
        let mut layers: BTreeMap<LayerKey, Vec<usize>> = BTreeMap::new();
        for (gi, g) in self.grasps.iter().enumerate() {
            layers
                .entry((g.bottom_face, g.pin_faces, g.cells()))
                .or_default()
                .push(gi);
        }
        let layers: Vec<(usize, Vec<usize>)> = layers.into_iter().map(|(k, v)| (k.0, v)).collect();
        // Only layer pairs (A, B) with θ_A inside the union of B's
        // orientation ranges can have edges: find them by binary search in
        // the layers sorted by θ, per bottom face.
        let mut by_theta: BTreeMap<usize, Vec<(Real, usize)>> = BTreeMap::new();
        for (i, (f, gs)) in layers.iter().enumerate() {
            by_theta
                .entry(*f)
                .or_default()
                .push((self.grasps[gs[0]].theta, i));
        }
        for v in by_theta.values_mut() {
            v.sort_by(|a, b| a.0.total_cmp(&b.0));
        }
        let mut pairs = Vec::new();
        for (ib, (fb, gs)) in layers.iter().enumerate() {
            let lo = gs
                .iter()
                .map(|&g| self.ics[g].theta_range.0)
                .fold(Real::INFINITY, Real::min);
            let hi = gs
                .iter()
                .map(|&g| self.ics[g].theta_range.1)
                .fold(Real::NEG_INFINITY, Real::max);
            let sorted = &by_theta[fb];
            let mut found: Vec<usize> = Vec::new();
            if hi - lo >= 2.0 * std::f64::consts::PI {
                found.extend(sorted.iter().map(|&(_, i)| i));
            } else {
                for shift in [-2.0 * std::f64::consts::PI, 0.0, 2.0 * std::f64::consts::PI] {
                    let (a, b) = (lo + shift - 1e-9, hi + shift + 1e-9);
                    let start = sorted.partition_point(|e| e.0 < a);
                    for e in &sorted[start..] {
                        if e.0 > b {
                            break;
                        }
                        found.push(e.1);
                    }
                }
                found.sort_unstable();
                found.dedup();
            }
            pairs.extend(found.into_iter().map(|ia| (ia, ib)));
        }
        let pitch = self.params.pitch;
        // The configurations of each layer (all grasps, all shifts).
        let layer_points: Vec<Vec<(Vector2, usize, [i64; 2])>> = layers
            .iter()
            .map(|(_, gs)| {
                let mut v = Vec::new();
                for &ga in gs {
                    let g = &self.grasps[ga];
                    let (cx, cy, _) = cells[ga];
                    for sy in cy[0]..=cy[1] {
                        for sx in cx[0]..=cx[1] {
                            let p = Vector2::new(
                                g.object_xy[0] + sx as Real * pitch,
                                g.object_xy[1] + sy as Real * pitch,
                            );
                            v.push((p, ga, [sx, sy]));
                        }
                    }
                }
                v
            })
            .collect();
        struct Scratch {
            tris: Vec<[Real; 3]>,
            owner: Vec<(usize, [i64; 2])>,
            pts: Vec<[Real; 3]>,
            dom: DominanceScratch,
        }
        let solves = std::sync::atomic::AtomicUsize::new(0);
        let chunks: Vec<Vec<(u32, u32)>> = pairs
            .par_iter()
            .map_init(
                || Scratch {
                    tris: Vec::new(),
                    owner: Vec::new(),
                    pts: Vec::new(),
                    dom: DominanceScratch::default(),
                },
                |sc, &(ia, ib)| {
                    let mut out = Vec::new();
                    let la = &layers[ia].1;
                    let lb = &layers[ib].1;
                    let theta_a = self.grasps[la[0]].theta;
                    let mut u = [Vector2::zeros(); 3];
                    sc.tris.clear();
                    sc.owner.clear();
                    for &gb in lb {
                        let ics = &self.ics[gb];
                        if ics.in_range(theta_a).is_none() {
                            continue;
                        }
                        // All grasps of a layer share their faces, so the
                        // edge normals u (at θ_A) are the same for all.
                        let (uu, base) = triangle_base(ics, theta_a);
                        u = uu;
                        let (cx, cy, _) = cells[gb];
                        for sy in cy[0]..=cy[1] {
                            for sx in cx[0]..=cx[1] {
                                let sh = Vector2::new(sx as Real, sy as Real) * pitch;
                                sc.tris.push([0, 1, 2].map(|k| base[k] + u[k].dot(&sh)));
                                sc.owner.push((gb, [sx, sy]));
                            }
                        }
                    }
                    if sc.tris.is_empty() {
                        return out;
                    }
                    let pa = &layer_points[ia];
                    sc.pts.clear();
                    sc.pts.extend(
                        pa.iter()
                            .map(|(p, _, _)| [u[0].dot(p), u[1].dot(p), u[2].dot(p)]),
                    );
                    let mut emit = |p: usize, t: usize| {
                        let (_, ga, ca) = pa[p];
                        let (gb, cb) = sc.owner[t];
                        self.expand(first_node, cells, ga, ca, gb, cb, &mut out);
                    };
                    if sc.pts.len() * sc.tris.len() <= small_pair {
                        // Tiny layer pairs: the base case of the dominance
                        // method, without its sorting.
                        for (pi, x) in sc.pts.iter().enumerate() {
                            for (ti, y) in sc.tris.iter().enumerate() {
                                if y[0] <= x[0] && y[1] <= x[1] && y[2] <= x[2] {
                                    emit(pi, ti);
                                }
                            }
                        }
                    } else {
                        solves.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        dominance_pairs_with(&sc.pts, &sc.tris, &mut sc.dom, &mut emit);
                    }
                    out
                },
            )
            .collect();
        let total: usize = chunks.iter().map(|c| c.len()).sum();
        let mut edges = Vec::with_capacity(total);
        for c in chunks {
            edges.extend(c);
        }
        (edges, pairs.len(), solves.into_inner())
    }

    /// The edge between the nodes of two shifted grasps.
    #[allow(clippy::too_many_arguments)]
    fn expand(
        &self,
        first_node: &[usize],
        cells: &[([i64; 2], [i64; 2], [i64; 2])],
        ga: usize,
        ca: [i64; 2],
        gb: usize,
        cb: [i64; 2],
        out: &mut Vec<(u32, u32)>,
    ) {
        let index = |g: usize, c: [i64; 2]| -> (usize, usize) {
            let (cx, _, lh) = cells[g];
            let nl = (lh[1] - lh[0] + 1) as usize;
            let ncx = (cx[1] - cx[0] + 1) as usize;
            let (_, cy, _) = cells[g];
            let row = (c[1] - cy[0]) as usize;
            let col = (c[0] - cx[0]) as usize;
            (first_node[g] + (row * ncx + col) * nl, nl)
        };
        let (a, _) = index(ga, ca);
        let (b, _) = index(gb, cb);
        if a != b {
            out.push((a as u32, b as u32));
        }
    }
}

/// Layer pairs with at most this many point–triangle combinations are
/// checked directly (the base case of the dominance method). Measured
/// crossover (`ics bench manipulate`): divide and conquer overtakes direct
/// testing at about 150 points against 150 triangles.
pub const SMALL_PAIR: usize = 16_384;

/// The inward unit normals `u_k` of `T(δ*, θ)` and the offsets `y_k` with
/// `T = {p : u_k · p ≥ y_k}` for the grasp's own placement (pin 1 at the
/// origin), boundary included with a 1e-9 tolerance.
fn triangle_base(ics: &GraspIcs, th: Real) -> ([Vector2; 3], [Real; 3]) {
    let u = [0, 1, 2].map(|k| {
        let (s, c) = (th + ics.lines[k].alpha).sin_cos();
        Vector2::new(c, s)
    });
    let base = [0, 1, 2].map(|k| {
        let l = &ics.lines[k];
        u[k].x * l.q[0] + u[k].y * l.q[1] - l.d * ics.delta_star + l.e - 1e-9
    });
    (u, base)
}
