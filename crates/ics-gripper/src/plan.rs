//! In-hand manipulation plans (§4.4.2, §4.5) and the typed result of
//! `ics manipulate` (docs/json.md).
//!
//! Two planners share one step format:
//! * [`Planner::Discrete`]: the capture graph of §4.4.2 over immobilizing
//!   configurations with discrete heights ([`CaptureGraph`]);
//! * [`Planner::Icsu`]: the graph over pin triples with continuous heights
//!   of §4.5 ([`IcsuGraph`]), optionally with caged moves
//!   ([`crate::caged`]).
//!
//! Either runs on the regions of the thesis model or of the full geometry
//! ([`IcsModel`]), keeping a fraction of every opening span in reserve.

use crate::caged::triangle;
use crate::enumerate::for_each_grasp_cancellable;
use crate::error::GripperError;
use crate::exact::IcsModel;
use crate::frame::BottomFrame;
use crate::graph::{CaptureGraph, Config, EdgeMethod};
use crate::icsu::IcsuGraph;
use crate::params::{GripperParams, Pruning};
use crate::reach::{reach, Digraph, ReachStats};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{wrap_angle, Point2, Pose3, Real, Vector2};
use ics_core::report::PartReport;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

/// Which planner (`ics manipulate --planner`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Planner {
    /// §4.4.2: one node per immobilizing configuration (discrete heights).
    Discrete,
    /// §4.5: one node per pin triple, continuous heights (stepper motors).
    #[default]
    Icsu,
}

impl Planner {
    /// The name on the command line and in JSON.
    pub fn name(self) -> &'static str {
        match self {
            Planner::Discrete => "discrete",
            Planner::Icsu => "icsu",
        }
    }
}

impl std::fmt::Display for Planner {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Planner {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "discrete" => Ok(Planner::Discrete),
            "icsu" => Ok(Planner::Icsu),
            _ => Err(format!("unknown planner '{s}' (expected discrete or icsu)")),
        }
    }
}

/// The planning model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ManipulationOptions {
    /// The planner.
    pub planner: Planner,
    /// The model of the ICS regions.
    pub ics: IcsModel,
    /// Fraction of every opening span `δ* − δ₀` kept in reserve (the jaws
    /// open to `δ₀ + (1 − margin)(δ* − δ₀)`), in `[0, 1)`.
    pub margin: Real,
    /// Caged moves (ICSU planner only).
    pub cages: bool,
}

/// Default reserve of the opening span.
pub const DEFAULT_MARGIN: Real = 0.1;

impl Default for ManipulationOptions {
    /// The best model measured (docs/results.md): ICSU on the exact regions
    /// with caged moves, 10% of every span in reserve.
    fn default() -> Self {
        ManipulationOptions {
            planner: Planner::Icsu,
            ics: IcsModel::Exact,
            margin: DEFAULT_MARGIN,
            cages: true,
        }
    }
}

impl ManipulationOptions {
    /// Check the options.
    pub fn validate(&self) -> Result<(), GripperError> {
        if !(self.margin.is_finite() && (0.0..1.0).contains(&self.margin)) {
            return Err(GripperError::InvalidParameter(format!(
                "margin must be in [0, 1), got {}",
                self.margin
            )));
        }
        Ok(())
    }
}

/// A built planning graph.
#[derive(Clone, Debug)]
pub enum PlanningGraph {
    /// The capture graph.
    Discrete(CaptureGraph),
    /// The graph over pin triples.
    Icsu(IcsuGraph),
}

/// A planner ready to answer queries.
#[derive(Clone, Debug)]
pub struct Planning {
    /// The options.
    pub options: ManipulationOptions,
    /// The gripper.
    pub params: GripperParams,
    /// The graph.
    pub graph: PlanningGraph,
    /// The moves as a directed graph (cage nodes included).
    pub digraph: Digraph,
    frames: Vec<BottomFrame>,
    /// Seconds spent enumerating grasps (discrete planner).
    pub grasp_seconds: Real,
    /// Seconds spent building the graph.
    pub graph_seconds: Real,
}

/// Where a plan starts or ends.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Endpoint {
    /// The node.
    pub node: usize,
    /// The relative heights `(h₂ − h₁, h₃ − h₁)` (ICSU; the discrete
    /// planner's heights are the node's).
    pub eta: Option<Point2>,
    /// The immobilizing configuration.
    pub config: Config,
}

/// What a step does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StepKind {
    /// Close to the immobilizing opening: the part ends immobilized at
    /// `pose_after`.
    Immobilize,
    /// A caged move: close only to `close_to`; the part ends caged near
    /// `pose_after` (within the cage's region), not immobilized.
    Cage,
}

/// A pin: `[column, row, height]` on the plate (0-based; the height in
/// height steps, fractional with continuous heights, the lowest pin at 0).
pub type PinSetting = (i64, i64, Real);

/// The part's configuration after a step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PlanPose {
    /// The bottom face.
    pub bottom_face: usize,
    /// The pose of the bottom face's object frame on the plate.
    pub pose: ics_core::math::Pose2,
    /// The part's pose (part coordinates → gripper frame).
    pub part_pose: Pose3,
}

/// One step of a plan: with the jaws at least at `open_to` set the pins,
/// close to `close_to`, then open to `open_to` again for the next step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PlanStep {
    /// Step number (0: the start configuration itself).
    pub step: usize,
    /// The node of the planning graph.
    pub node: usize,
    /// Immobilizing or caged.
    pub kind: StepKind,
    /// The three pins.
    pub pins: [PinSetting; 3],
    /// The opening at which the pins are lowered onto the part.
    pub open_to: Real,
    /// The opening the jaws close to.
    pub close_to: Real,
    /// The configuration after the step.
    pub pose_after: PlanPose,
}

/// A number for a message: plain when moderate, in scientific notation
/// otherwise.
fn short(x: Real) -> String {
    if x.abs() < 1e6 {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// A requested endpoint.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Request {
    /// `node:ID`.
    Node(usize),
    /// The nearest immobilizing configuration to `(x, y, θ)` (optionally on
    /// one bottom face).
    Pose {
        /// x of the object frame's origin on the plate.
        x: Real,
        /// y.
        y: Real,
        /// θ.
        theta: Real,
        /// Restrict to this bottom face.
        bottom_face: Option<usize>,
    },
}

/// Why a request was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RequestError {
    /// `node:ID` out of range.
    #[error("node {node} does not exist (the graph has {nodes} nodes, 0 to {})", nodes.saturating_sub(1))]
    NoSuchNode {
        /// Requested.
        node: usize,
        /// Count.
        nodes: usize,
    },
    /// A cage is not an immobilizing configuration.
    #[error("node {0} is a cage (a waypoint of caged moves), not an immobilizing configuration")]
    CageNode(usize),
    /// The position is off the plate.
    #[error("position ({}, {}) is off the plate (x and y must lie within [{lo}, {hi}])", short(*x), short(*y))]
    OffPlate {
        /// x.
        x: Real,
        /// y.
        y: Real,
        /// Plate extent.
        lo: Real,
        /// Plate extent.
        hi: Real,
    },
    /// The face does not exist.
    #[error("bottom face {face} does not exist (the part has {faces} faces)")]
    NoSuchFace {
        /// Requested.
        face: usize,
        /// Count.
        faces: usize,
    },
    /// No configuration on the requested face.
    #[error("no immobilizing configuration rests on face {0}")]
    EmptyFace(usize),
    /// The graph has no configuration at all.
    #[error("no immobilizing configuration exists on this gripper")]
    Empty,
}

/// The requested endpoint and what it resolved to.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct EndpointReport {
    /// `[x, y, θ]` as requested, `null` for `node:ID`.
    pub requested: Option<[Real; 3]>,
    /// The node.
    pub node: usize,
    /// Its configuration.
    pub config: PlanPose,
}

/// Counts of `ics manipulate`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ManipulationCounts {
    /// Immobilizing grasps enumerated (discrete planner).
    pub grasps: usize,
    /// Pin triples with immobilizing continuous heights (ICSU planner).
    pub triples: usize,
    /// Cages (ICSU planner with caged moves).
    pub cages: usize,
    /// Nodes: immobilizing configurations (discrete) or placed triples
    /// (ICSU), cages excluded.
    pub nodes: usize,
    /// Edges (moves; a caged move counts twice, in and out of its cage).
    pub edges: usize,
    /// Moves of the plan (`steps` minus the start).
    pub moves: usize,
}

/// The result of `ics manipulate`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ManipulationReport {
    /// The part.
    pub part: PartReport,
    /// The gripper.
    pub gripper: GripperParams,
    /// The planning model.
    pub model: ManipulationOptions,
    /// The start.
    pub from: EndpointReport,
    /// The goal.
    pub to: EndpointReport,
    /// The plan: the start, then one entry per move.
    pub steps: Vec<PlanStep>,
    /// Counts.
    pub counts: ManipulationCounts,
    /// Wall-clock seconds (grasps, graph and search; not reproducible).
    pub seconds: Real,
}

/// Closest point of a convex counter-clockwise polygon to `p`.
fn closest_in_polygon(poly: &[Point2], p: &Point2) -> Point2 {
    let n = poly.len();
    let inside = (0..n).all(|k| {
        let (a, b) = (poly[k], poly[(k + 1) % n]);
        (b - a).perp(&(p - a)) >= 0.0
    });
    if inside {
        return *p;
    }
    let mut best = poly[0];
    let mut bd = Real::INFINITY;
    for k in 0..n {
        let (a, b) = (poly[k], poly[(k + 1) % n]);
        let ab = b - a;
        let t = ((p - a).dot(&ab) / ab.norm_squared().max(1e-300)).clamp(0.0, 1.0);
        let q = a + ab * t;
        let d = (p - q).norm();
        if d < bd {
            bd = d;
            best = q;
        }
    }
    best
}

impl Planning {
    /// Build the planner for `part`. `progress` is called with the number
    /// of face quadruples done (out of [`crate::face_quadruples`]'s count).
    pub fn build(
        part: &ConvexPolyhedron,
        params: &GripperParams,
        options: &ManipulationOptions,
        progress: &(dyn Fn(usize) + Sync),
    ) -> Result<Self, GripperError> {
        Self::build_cancellable(part, params, options, progress, &AtomicBool::new(false))
    }

    /// [`Planning::build`] that stops early with
    /// [`GripperError::Cancelled`] once `cancel` is set (used by the Python
    /// module to honour Ctrl-C during a build).
    pub fn build_cancellable(
        part: &ConvexPolyhedron,
        params: &GripperParams,
        options: &ManipulationOptions,
        progress: &(dyn Fn(usize) + Sync),
        cancel: &AtomicBool,
    ) -> Result<Self, GripperError> {
        params.validate()?;
        options.validate()?;
        let frames = (0..part.face_count())
            .map(|f| BottomFrame::new(part, f))
            .collect();
        let mut grasp_seconds = 0.0;
        let t = Instant::now();
        let (graph, digraph) = match options.planner {
            Planner::Discrete => {
                let mut grasps = Vec::new();
                for_each_grasp_cancellable(
                    part,
                    params,
                    Pruning::Full,
                    progress,
                    &mut |g| grasps.push(g),
                    cancel,
                )?;
                if cancel.load(Ordering::Relaxed) {
                    return Err(GripperError::Cancelled);
                }
                grasp_seconds = t.elapsed().as_secs_f64();
                let g = CaptureGraph::build(
                    part,
                    params,
                    &grasps,
                    EdgeMethod::Dominance,
                    options.ics,
                    options.margin,
                );
                let edges: Vec<(u32, u32)> = g.edges().map(|(a, b)| (a as u32, b as u32)).collect();
                let d = Digraph::from_edges(g.nodes.len(), &edges);
                (PlanningGraph::Discrete(g), d)
            }
            Planner::Icsu => {
                let g = IcsuGraph::build_cancellable(
                    part,
                    params,
                    options.ics,
                    options.margin,
                    options.cages,
                    progress,
                    cancel,
                )
                .ok_or(GripperError::Cancelled)?;
                let d = g.graph.clone();
                (PlanningGraph::Icsu(g), d)
            }
        };
        let graph_seconds = t.elapsed().as_secs_f64() - grasp_seconds;
        Ok(Planning {
            options: *options,
            params: *params,
            graph,
            digraph,
            frames,
            grasp_seconds,
            graph_seconds,
        })
    }

    /// Number of nodes (cages included).
    pub fn node_count(&self) -> usize {
        self.digraph.len()
    }

    /// Whether node `n` is an immobilizing configuration (not a cage).
    pub fn is_configuration(&self, n: usize) -> bool {
        match &self.graph {
            PlanningGraph::Discrete(_) => true,
            PlanningGraph::Icsu(g) => !g.is_cage(n),
        }
    }

    /// The bottom face of node `n`.
    pub fn bottom_face(&self, n: usize) -> usize {
        match &self.graph {
            PlanningGraph::Discrete(g) => g.config(n).bottom_face,
            PlanningGraph::Icsu(g) => g.bottom_face(n),
        }
    }

    /// Counts (the plan's moves excluded).
    pub fn counts(&self) -> ManipulationCounts {
        match &self.graph {
            PlanningGraph::Discrete(g) => ManipulationCounts {
                grasps: g.grasps.len(),
                nodes: g.nodes.len(),
                edges: g.stats.edges,
                ..Default::default()
            },
            PlanningGraph::Icsu(g) => ManipulationCounts {
                triples: g.stats.triples,
                cages: g.stats.cages,
                nodes: g.stats.nodes,
                edges: g.stats.edges,
                ..Default::default()
            },
        }
    }

    /// The reach of the graph over its immobilizing configurations
    /// (issue 14), lengths sampled from `samples` seeded starts.
    pub fn reach(&self, samples: usize, seed: u64) -> ReachStats {
        let n = self.node_count();
        let face: Vec<u32> = (0..n).map(|v| self.bottom_face(v) as u32).collect();
        let w: Vec<u64> = (0..n).map(|v| self.is_configuration(v) as u64).collect();
        reach(&self.digraph, &face, &w, samples, seed)
    }

    /// The configuration with its part pose.
    pub fn pose(&self, c: &Config) -> PlanPose {
        PlanPose {
            bottom_face: c.bottom_face,
            pose: c.pose,
            part_pose: c.part_pose(&self.frames[c.bottom_face]),
        }
    }

    /// The representative immobilizing configuration of node `n` (its own
    /// for the discrete planner; the centre of the triple's immobilizing
    /// heights for ICSU).
    pub fn endpoint_of(&self, n: usize) -> Option<Endpoint> {
        match &self.graph {
            PlanningGraph::Discrete(g) => Some(Endpoint {
                node: n,
                eta: None,
                config: g.config(n),
            }),
            PlanningGraph::Icsu(g) => {
                if g.is_cage(n) {
                    return None;
                }
                let eta = g.centre_heights(n);
                let c = g.config(n, &eta)?;
                Some(Endpoint {
                    node: n,
                    eta: Some(eta),
                    config: Config::new(g.bottom_face(n), c[0], c[1], c[2]),
                })
            }
        }
    }

    /// Resolve a request (exit code 2 in the CLI when refused).
    pub fn resolve(&self, r: &Request, part: &ConvexPolyhedron) -> Result<Endpoint, RequestError> {
        let n = self.node_count();
        match *r {
            Request::Node(id) => {
                if id >= n {
                    return Err(RequestError::NoSuchNode { node: id, nodes: n });
                }
                self.endpoint_of(id).ok_or(RequestError::CageNode(id))
            }
            Request::Pose {
                x,
                y,
                theta,
                bottom_face,
            } => {
                let p = &self.params;
                let (lo, hi) = (-0.5 * p.pitch, (p.grid as Real - 0.5) * p.pitch);
                if !(x >= lo && x <= hi && y >= lo && y <= hi) {
                    return Err(RequestError::OffPlate { x, y, lo, hi });
                }
                if let Some(f) = bottom_face {
                    if f >= part.face_count() {
                        return Err(RequestError::NoSuchFace {
                            face: f,
                            faces: part.face_count(),
                        });
                    }
                }
                let rho = 0.5 * part.diameter();
                let cost = |c: &Config| {
                    let dt = wrap_angle(c.theta() - theta);
                    (c.x() - x).powi(2) + (c.y() - y).powi(2) + (rho * dt).powi(2)
                };
                let mut best: Option<(Real, Endpoint)> = None;
                for v in 0..n {
                    if !self.is_configuration(v)
                        || bottom_face.is_some_and(|f| self.bottom_face(v) != f)
                    {
                        continue;
                    }
                    let e = match &self.graph {
                        PlanningGraph::Discrete(g) => Endpoint {
                            node: v,
                            eta: None,
                            config: g.config(v),
                        },
                        PlanningGraph::Icsu(g) => {
                            // The nearest point of the triple's immobilizing
                            // region on the plate.
                            let t = &g.triples[g.nodes[v].triple as usize];
                            let sh = g.shift(v);
                            let poly: Vec<Point2> = t.configs.iter().map(|q| q + sh).collect();
                            let c = closest_in_polygon(&poly, &Point2::new(x, y));
                            let Some(eta) = g.heights_for(v, &c) else {
                                continue;
                            };
                            Endpoint {
                                node: v,
                                eta: Some(eta),
                                config: Config::new(t.bottom_face, c.x, c.y, t.theta0),
                            }
                        }
                    };
                    let d = cost(&e.config);
                    if best.as_ref().is_none_or(|b| d < b.0) {
                        best = Some((d, e));
                    }
                }
                match best {
                    Some((_, e)) => Ok(e),
                    None => Err(match bottom_face {
                        Some(f) => RequestError::EmptyFace(f),
                        None => RequestError::Empty,
                    }),
                }
            }
        }
    }

    /// A shortest plan (fewest graph moves) from `from` to `to`, expanded
    /// into steps; `None` when the goal is not reachable (or, for ICSU, a
    /// move within a triple could not be expanded).
    pub fn plan(&self, from: &Endpoint, to: &Endpoint) -> Option<Vec<PlanStep>> {
        let path = self.digraph.shortest_path(from.node, to.node)?;
        self.expand(&path, from, to)
    }

    /// Expand a path of the graph (consecutive nodes joined by edges, from
    /// `from.node` to `to.node`) into steps.
    pub fn expand(&self, path: &[usize], from: &Endpoint, to: &Endpoint) -> Option<Vec<PlanStep>> {
        if path.first() != Some(&from.node) || path.last() != Some(&to.node) {
            return None;
        }
        if path
            .windows(2)
            .any(|w| !self.digraph.successors(w[0]).contains(&(w[1] as u32)))
        {
            return None;
        }
        match &self.graph {
            PlanningGraph::Discrete(g) => Some(
                path.iter()
                    .enumerate()
                    .map(|(k, &n)| {
                        let pins = g.pins(n).map(|p| (p[0], p[1], p[2] as Real));
                        PlanStep {
                            step: k,
                            node: n,
                            kind: StepKind::Immobilize,
                            pins,
                            open_to: g.delta_star(n),
                            close_to: g.delta0(n),
                            pose_after: self.pose(&g.config(n)),
                        }
                    })
                    .collect(),
            ),
            PlanningGraph::Icsu(g) => self.expand_icsu(g, path, from, to),
        }
    }

    fn icsu_step(
        &self,
        g: &IcsuGraph,
        k: usize,
        n: usize,
        eta: &Point2,
        opening: Option<Real>,
    ) -> Option<PlanStep> {
        let ti = g.nodes[n].triple as usize;
        let t = &g.triples[ti];
        let ics = g.region(n, eta, opening)?;
        let (h, lift) = t.absolute(eta);
        let cell = g.nodes[n].cell;
        let s = self.params.height_step;
        let pins = [0, 1, 2].map(|i| {
            (
                t.cells[i][0] + cell[0] as i64,
                t.cells[i][1] + cell[1] as i64,
                h[i] / s + 0.0,
            )
        });
        let c = g.config(n, eta)?;
        Some(PlanStep {
            step: k,
            node: n,
            kind: StepKind::Immobilize,
            pins,
            open_to: ics.delta_star + lift,
            close_to: ics.delta0 + lift,
            pose_after: self.pose(&Config::new(t.bottom_face, c[0], c[1], c[2])),
        })
    }

    fn expand_icsu(
        &self,
        g: &IcsuGraph,
        path: &[usize],
        from: &Endpoint,
        to: &Endpoint,
    ) -> Option<Vec<PlanStep>> {
        const MAX_STEPS: usize = 400;
        let mut steps: Vec<PlanStep> = Vec::new();
        let mut eta = from.eta?;
        steps.push(self.icsu_step(g, 0, path[0], &eta, None)?);
        let within = |steps: &mut Vec<PlanStep>, n: usize, a: &Point2, b: &Point2| -> Option<()> {
            let tr = g.translate(n, a, b, MAX_STEPS);
            for e in tr? {
                let k = steps.len();
                steps.push(self.icsu_step(g, k, n, &e, None)?);
            }
            Some(())
        };
        let mut i = 0;
        while i + 1 < path.len() {
            let (a, b) = (path[i], path[i + 1]);
            if g.is_cage(b) {
                // Caged move a → b → c.
                let c = *path.get(i + 2)?;
                let (eta_a, cage_step, cap) = self.cage_move(g, a, b, c)?;
                within(&mut steps, a, &eta, &eta_a)?;
                let k = steps.len();
                steps.push(PlanStep {
                    step: k,
                    ..cage_step
                });
                let k = steps.len();
                steps.push(self.icsu_step(g, k, c, &cap.0, Some(cap.1))?);
                eta = cap.0;
                i += 2;
            } else {
                let (eta_a, capture) = g.switch(a, b)?;
                within(&mut steps, a, &eta, &eta_a)?;
                let k = steps.len();
                steps.push(self.icsu_step(g, k, b, &capture.eta, Some(capture.opening))?);
                eta = capture.eta;
                i += 1;
            }
        }
        within(&mut steps, to.node, &eta, &to.eta?)?;
        Some(steps)
    }

    /// The caged move `a → cage → c`: the heights of `a` where the part is
    /// immobilized before the cage takes it, the cage's step, and the
    /// heights and opening of `c` that capture the squeezed cage's region.
    fn cage_move(
        &self,
        g: &IcsuGraph,
        a: usize,
        cage: usize,
        c: usize,
    ) -> Option<(Point2, PlanStep, (Point2, Real))> {
        let ci = g.nodes[cage].triple as usize - g.triples.len();
        let cg = &g.cages[ci];
        let lines = g.cage_lines(ci);
        let (sa, sc) = (g.shift(a), g.shift(cage));
        let ta = &g.triples[g.nodes[a].triple as usize];
        // Entry witness: Q_A ∩ T_cage(δ_hi, θ_A).
        let tri = triangle(&lines, cg.high, ta.theta0);
        let mut inter: Vec<Point2> = ta.configs.iter().map(|p| p + sa).collect();
        let tw: Vec<Point2> = ics_core::geometry::convex_hull2(&tri.map(|p| p + sc), 1e-12);
        if tw.len() < 3 {
            return None;
        }
        for k in 0..3 {
            inter = ics_core::geometry::clip_polygon(
                &inter,
                &ics_core::geometry::HalfPlane2::left_of(&tw[k], &tw[(k + 1) % 3]),
            );
            if inter.len() < 3 {
                return None;
            }
        }
        let w = Point2::from(
            inter.iter().fold(Vector2::zeros(), |s, p| s + p.coords) / inter.len() as Real,
        );
        let eta_a = g.heights_for(a, &w)?;
        // Exit: a height sample of c whose region contains the cage's.
        let exit = g.cage_exit(ci, cage, c)?;
        let (h, lift) = {
            let lift = -(0.0f64.min(cg.eta.x).min(cg.eta.y));
            ([lift, cg.eta.x + lift, cg.eta.y + lift], lift)
        };
        let cell = g.nodes[cage].cell;
        let s = self.params.height_step;
        let pins = [0, 1, 2].map(|i| {
            (
                cg.cells[i][0] + cell[0] as i64,
                cg.cells[i][1] + cell[1] as i64,
                h[i] / s + 0.0,
            )
        });
        let u = triangle(&lines, cg.low, cg.theta0);
        let uc = Point2::from((u[0].coords + u[1].coords + u[2].coords) / 3.0) + sc;
        let step = PlanStep {
            step: 0,
            node: cage,
            kind: StepKind::Cage,
            pins,
            open_to: cg.high + lift,
            close_to: cg.low + lift,
            pose_after: self.pose(&Config::new(cg.bottom_face, uc.x, uc.y, cg.theta0)),
        };
        Some((eta_a, step, exit))
    }
}
